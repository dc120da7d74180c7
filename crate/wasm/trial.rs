//! Picks from JS: `pickTrial(objectId, arm, seed, trial)` over [`crate::trial::pick`], and the CLI's `pick`.

use super::checks::Given;
use super::input;
use crate::grasp::GraspCell;
use crate::objects::ObjectSpec;
use crate::session::perceived_height_m;
use crate::trial::{self, Count, PickReport, TrialRecord, TrialSettings};
use serde::{Deserialize, Serialize};
use tsify::{Ts, Tsify};
use wasm_bindgen::prelude::*;

/// The object and grasp of a pick.
fn object_and_grasp(object_id: &JsValue, arm: &JsValue) -> Result<(ObjectSpec, GraspCell), JsError> {
    let object = input::object("objectId", object_id)?;
    Ok((object, GraspCell::from_arm(input::arm("arm", arm)?)?))
}

/// Trial settings from JS (`grasp-bandit pick --trial`): `undefined` for the defaults, or an object whose
/// fields override them (`{ grip_force_n: 30 }`); a wrong or refused field throws naming it
/// (`trial.grip_force_n must be a number, got "4.5"`).
fn trial_settings(value: &JsValue) -> Result<TrialSettings, JsError> {
    let settings = input::config("trial", value, &TrialSettings::default(), &[])?;
    Given::new("trial", value).check(settings.validate())?;
    Ok(settings)
}

/// One simulated pick of object `objectId` at arm `arm` (at the height the scan of a session with `seed`
/// gives the arm's cell), with the bodies' poses over time for animation. `seed`: a Number up to 2^53 - 1
/// or a BigInt. `trial`: optional trial settings; a field left out keeps its default.
#[wasm_bindgen(js_name = pickTrial)]
pub fn pick_trial(
    #[wasm_bindgen(js_name = objectId, unchecked_param_type = "string")] object_id: JsValue,
    #[wasm_bindgen(unchecked_param_type = "number")] arm: JsValue,
    #[wasm_bindgen(unchecked_param_type = "number | bigint")] seed: JsValue,
    #[wasm_bindgen(unchecked_optional_param_type = "PartialConfig<TrialSettings>")] trial: JsValue,
) -> Result<Ts<TrialRecord>, JsError> {
    let (object, grasp) = object_and_grasp(&object_id, &arm)?;
    let seed = input::seed("seed", &seed, false)?;
    let settings = trial_settings(&trial)?;
    let height_m = perceived_height_m(&object, seed, grasp)?;
    let record = trial::pick(&object, grasp, height_m, &settings, seed, true)?;
    Ok(record.into_ts()?)
}

/// `trials` picks at arm `arm` with seeds `seed, seed + 1, ...`: the document of `grasp-bandit pick --json`
/// (`trial` as for `pickTrial`, the CLI's `--trial`).
#[wasm_bindgen(js_name = pickMany)]
pub fn pick_many(
    #[wasm_bindgen(js_name = objectId, unchecked_param_type = "string")] object_id: JsValue,
    #[wasm_bindgen(unchecked_param_type = "number")] arm: JsValue,
    #[wasm_bindgen(unchecked_param_type = "number | bigint")] seed: JsValue,
    #[wasm_bindgen(unchecked_param_type = "number")] trials: JsValue,
    #[wasm_bindgen(unchecked_optional_param_type = "PartialConfig<TrialSettings>")] trial: JsValue,
) -> Result<Ts<PickReport>, JsError> {
    let (object, grasp) = object_and_grasp(&object_id, &arm)?;
    let seed = input::seed("seed", &seed, false)?;
    let trials = input::whole("trials", &trials)?;
    let settings = trial_settings(&trial)?;
    let height_m = perceived_height_m(&object, seed, grasp)?;
    let report = trial::pick_many(&object, grasp, height_m, &settings, seed, trials)?;
    Ok(report.into_ts()?)
}

/// A success rate with its 95 % interval.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize, Tsify)]
pub struct RateInterval {
    /// Successes over picks (0 for no picks).
    pub rate: f64,
    /// The Wilson score interval's lower end.
    pub low: f64,
    /// Its upper end.
    pub high: f64,
}

/// The success rate of `successes` out of `picks` (a `checkArm` count, a Table 1 column) with its 95 %
/// Wilson score interval (`{rate: 0, low: 0, high: 1}` for no picks).
#[wasm_bindgen(js_name = rateInterval)]
pub fn rate_interval(
    #[wasm_bindgen(unchecked_param_type = "number")] successes: JsValue,
    #[wasm_bindgen(unchecked_param_type = "number")] picks: JsValue,
) -> Result<Ts<RateInterval>, JsError> {
    // `whole` caps at u32::MAX.
    let whole = |name: &str, v: &JsValue| input::whole(name, v).map(|n| u32::try_from(n).unwrap_or(u32::MAX));
    let count = Count { successes: whole("successes", &successes)?, picks: whole("picks", &picks)? };
    if count.successes > count.picks {
        return Err(input::InputError::Invalid {
            name: "successes".into(),
            expected: format!("a whole number from 0 to picks ({})", count.picks),
            got: count.successes.to_string(),
        }
        .into());
    }
    let (low, high) = count.wilson_95();
    Ok(RateInterval { rate: count.rate(), low, high }.into_ts()?)
}
