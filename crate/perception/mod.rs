//! Perception: the whole pipeline from an object to the robot's belief about it, as one call: IR scan ->
//! Parzen map -> 21 x 21 model -> prior. It sits above the stages it joins ([`crate::scan`],
//! [`crate::depth`], [`crate::prior`]) and below the learning session.

use crate::depth::{parzen_depth_map, DepthError, DepthMap, HeightModel, ParzenSettings};
use crate::objects::{by_id, ObjectError, ObjectSpec};
use crate::prior::{GraspPrior, PriorError};
use crate::scan::{raster_scan, Reading, ScanError, ScanSettings};
use serde::{Deserialize, Serialize};

/// Settings of every perception stage; the defaults are the paper's.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
#[serde(default)]
pub struct PerceptionSettings {
    pub scan: ScanSettings,
    pub parzen: ParzenSettings,
}

impl PerceptionSettings {
    /// Checks every stage's settings, including that the fine grid fits the 21 x 21 model.
    pub fn validate(&self) -> Result<(), PerceptionError> {
        self.scan.validate()?;
        self.parzen.validate()?;
        self.parzen.grid.block_cells()?;
        Ok(())
    }
}

/// Why perception failed: the stage and its reason.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum PerceptionError {
    #[error("{0}")]
    Object(#[from] ObjectError),
    #[error("scan: {0}")]
    Scan(#[from] ScanError),
    #[error("depth map: {0}")]
    Depth(#[from] DepthError),
    #[error("prior: {0}")]
    Prior(#[from] PriorError),
}

/// What the robot knows about an object after scanning it: every intermediate product, for the learning
/// session, the CLI and the demo alike.
#[derive(Clone, Debug, PartialEq)]
pub struct Perception {
    /// Id of the object scanned (in its reference pose).
    pub object_id: String,
    /// The IR readings in the order taken.
    pub readings: Vec<Reading>,
    /// The Parzen estimate on the 1 mm grid.
    pub depth_map: DepthMap,
    /// The 21 x 21 height model of 1 cm cells.
    pub model: HeightModel,
    /// pi over the 1764 arms.
    pub prior: GraspPrior,
}

/// Scans `object` in its reference pose and builds its depth map, model and prior. Deterministic in `seed`.
pub fn perceive(object: &ObjectSpec, settings: &PerceptionSettings, seed: u64) -> Result<Perception, PerceptionError> {
    // Every setting is checked before the sweep, so bad input fails fast whatever the object.
    settings.validate()?;
    let readings = raster_scan(object, &settings.scan, seed)?;
    let depth_map = parzen_depth_map(&readings, &settings.parzen)?;
    let model = depth_map.downsample()?;
    let prior = GraspPrior::from_model(&model)?;
    Ok(Perception { object_id: object.id.clone(), readings, depth_map, model, prior })
}

/// [`perceive`] for the catalog object with this id (`grasp-bandit scan`, the wasm API, the session).
pub fn perceive_catalog_object(
    object_id: &str,
    settings: &PerceptionSettings,
    seed: u64,
) -> Result<Perception, PerceptionError> {
    perceive(&by_id(object_id)?, settings, seed)
}

impl Perception {
    /// The JSON document of `grasp-bandit scan` (docs/cli.md).
    pub fn report(&self) -> ScanReport {
        ScanReport {
            object: self.object_id.clone(),
            depth: self.model.to_rows(),
            prior: self.prior.to_nested(),
            readings: self.readings.len(),
        }
    }
}

/// The `scan` JSON document: the model as `depth[iy][ix]` (metres above the table), the prior as
/// `prior[o][iy][ix]`, and how many readings the sweep kept.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
pub struct ScanReport {
    pub object: String,
    pub depth: Vec<Vec<f32>>,
    pub prior: Vec<Vec<Vec<f32>>>,
    pub readings: usize,
}
