//! Perception from JS: `scan(objectId, seed)` over [`crate::perception::perceive`], with the model and prior as
//! typed arrays for drawing and the CLI's JSON document for comparison.

use super::input;
use crate::perception::{self, Perception, PerceptionSettings, ScanReport};
use tsify::{Ts, Tsify};
use wasm_bindgen::prelude::*;

/// What the robot knows about an object after its IR scan (default perception settings).
#[wasm_bindgen]
pub struct Scan {
    perception: Perception,
}

/// Scans object `objectId` in its reference pose with randomness from `seed` (a Number up to 2^53 - 1 or a
/// BigInt).
#[wasm_bindgen]
pub fn scan(
    #[wasm_bindgen(js_name = objectId, unchecked_param_type = "string")] object_id: JsValue,
    #[wasm_bindgen(unchecked_param_type = "number | bigint")] seed: JsValue,
) -> Result<Scan, JsError> {
    let object = input::object("objectId", &object_id)?;
    let perception = perception::perceive(&object, &PerceptionSettings::default(), input::seed("seed", &seed, false)?)?;
    Ok(Scan { perception })
}

impl Scan {
    pub(crate) fn from_perception(perception: Perception) -> Scan {
        Scan { perception }
    }
}

#[wasm_bindgen]
impl Scan {
    /// Id of the object scanned.
    #[wasm_bindgen(getter, js_name = objectId)]
    pub fn object_id(&self) -> String {
        self.perception.object_id.clone()
    }

    /// Number of IR readings the sweep kept.
    #[wasm_bindgen(getter)]
    pub fn readings(&self) -> usize {
        self.perception.readings.len()
    }

    /// Every IR reading as `[x, y, z, x, y, z, ...]`, metres (z is the height above the table).
    #[wasm_bindgen(js_name = readingPoints)]
    pub fn reading_points(&self) -> Vec<f32> {
        self.perception.readings.iter().flat_map(|r| [r.x_m, r.y_m, r.z_m]).collect()
    }

    /// The Parzen weight `sum(w)` of every fine-grid cell, row-major `[iy][ix]`; 0 marks a cell no reading
    /// reached (drawn as unobserved).
    #[wasm_bindgen(js_name = depthWeights)]
    pub fn depth_weights(&self) -> Vec<f32> {
        self.perception.depth_map.weights.as_slice().to_vec()
    }

    /// The Parzen depth map on the fine grid, heights above the table in metres, row-major `[iy][ix]`.
    #[wasm_bindgen(js_name = depthMap)]
    pub fn depth_map(&self) -> Vec<f32> {
        self.perception.depth_map.as_slice().to_vec()
    }

    /// Cells per side of the depth map.
    #[wasm_bindgen(getter, js_name = depthMapCells)]
    pub fn depth_map_cells(&self) -> usize {
        self.perception.depth_map.heights_m.nrows()
    }

    /// The 21 x 21 height model, metres, row-major `[iy][ix]` (441 values).
    pub fn model(&self) -> Vec<f32> {
        self.perception.model.as_slice().to_vec()
    }

    /// The prior of every arm, indexed by arm id (1764 values).
    pub fn prior(&self) -> Vec<f32> {
        self.perception.prior.as_arm_slice().to_vec()
    }

    /// The prior widened to f64, ready for `new BanditSession(..., prior, ...)`.
    #[wasm_bindgen(js_name = priorForBandit)]
    pub fn prior_for_bandit(&self) -> Vec<f64> {
        self.perception.prior.as_arm_slice().iter().map(|&p| f64::from(p)).collect()
    }

    /// The arm the prior likes best.
    #[wasm_bindgen(js_name = bestArm)]
    pub fn best_arm(&self) -> usize {
        self.perception.prior.best_arm()
    }

    /// The document of `grasp-bandit scan --json`.
    pub fn report(&self) -> Result<Ts<ScanReport>, JsError> {
        Ok(self.perception.report().into_ts()?)
    }
}
