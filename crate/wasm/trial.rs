//! Picks from JS: `pickTrial(objectId, arm, seed)` over [`crate::trial::pick`], and the CLI's `pick`.

use super::errors;
use crate::grasp::GraspCell;
use crate::objects;
use crate::session::perceived_height_m;
use crate::trial::{self, PickReport, TrialRecord, TrialSettings};
use tsify::{Ts, Tsify};
use wasm_bindgen::prelude::*;

/// One simulated pick of object `objectId` at arm `arm` (default trial settings, at the height the scan of
/// a session with `seed` gives the arm's cell), with the bodies' poses over time for animation.
#[wasm_bindgen(js_name = pickTrial)]
pub fn pick_trial(object_id: &str, arm: f64, seed: f64) -> Result<Ts<TrialRecord>, JsError> {
    let object = objects::by_id(object_id)?;
    let grasp = GraspCell::from_arm(errors::whole("arm", arm)?)?;
    let seed = errors::seed(seed)?;
    let height_m = perceived_height_m(&object, seed, grasp)?;
    let record = trial::pick(&object, grasp, height_m, &TrialSettings::default(), seed, true)?;
    Ok(record.into_ts()?)
}

/// `trials` picks at arm `arm` with seeds `seed, seed + 1, ...`: the document of `grasp-bandit pick --json`.
#[wasm_bindgen(js_name = pickMany)]
pub fn pick_many(object_id: &str, arm: f64, seed: f64, trials: f64) -> Result<Ts<PickReport>, JsError> {
    let object = objects::by_id(object_id)?;
    let grasp = GraspCell::from_arm(errors::whole("arm", arm)?)?;
    let seed = errors::seed(seed)?;
    let height_m = perceived_height_m(&object, seed, grasp)?;
    let report =
        trial::pick_many(&object, grasp, height_m, &TrialSettings::default(), seed, errors::whole("trials", trials)?)?;
    Ok(report.into_ts()?)
}
