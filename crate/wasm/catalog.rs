//! The object catalog from JS: `objects()` (the CLI's `objects` listing) and `objectIds()`.

use super::input;
use crate::objects::{self, ObjectSummary};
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
