//! The object catalog from JS: `objects()` (the CLI's `objects` listing), `objectIds()`, and what a "what
//! if" may change of an object (`objectOverrideTable()`).

use super::input;
use crate::objects::{self, ObjectOverride, ObjectSummary, MASS_FACTOR_MEANING, MASS_FACTOR_RANGE};
use serde::Serialize;
use tsify::{Ts, Tsify};
use wasm_bindgen::prelude::*;

/// The 30 objects of Table 1, as `grasp-bandit objects --json` lists them.
#[wasm_bindgen]
pub fn objects() -> Result<Vec<Ts<ObjectSummary>>, JsError> {
    objects::summaries().iter().map(|s| Ok(s.into_ts()?)).collect()
}

/// The ids every object argument takes (`clear-pitcher`, ...).
#[wasm_bindgen(js_name = objectIds)]
pub fn object_ids() -> Vec<String> {
    objects::ids().into_iter().map(str::to_owned).collect()
}

/// The full description of object `id`: its rigid parts (shape, pose, mass, friction, transparency), for
/// drawing it.
#[wasm_bindgen(js_name = objectSpec)]
pub fn object_spec(
    #[wasm_bindgen(unchecked_param_type = "string")] id: JsValue,
) -> Result<Ts<objects::ObjectSpec>, JsError> {
    Ok(input::object("id", &id)?.into_ts()?)
}

/// One field of `config.object_override`: its default (no change), the range the core allows and what it
/// does.
#[derive(Clone, Debug, PartialEq, Serialize, Tsify)]
pub struct OverrideRow {
    /// The field of `config.object_override`.
    pub name: &'static str,
    /// Unit of the value (empty for a factor).
    pub unit: &'static str,
    /// Its default: the catalog's object unchanged.
    pub default: f32,
    /// The smallest value allowed.
    pub lo: f32,
    /// The largest value allowed.
    pub hi: f32,
    /// What it changes, in one line.
    pub meaning: &'static str,
}

/// Every field of `config.object_override`, with its default and range (today: the mass factor).
#[wasm_bindgen(js_name = objectOverrideTable)]
pub fn object_override_table() -> Result<Vec<Ts<OverrideRow>>, JsError> {
    let row = OverrideRow {
        name: "mass_factor",
        unit: "",
        default: ObjectOverride::default().mass_factor,
        lo: *MASS_FACTOR_RANGE.start(),
        hi: *MASS_FACTOR_RANGE.end(),
        meaning: MASS_FACTOR_MEANING,
    };
    Ok(vec![row.into_ts()?])
}
