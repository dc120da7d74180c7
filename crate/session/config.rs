//! What a session is asked to do.

use serde::{Deserialize, Serialize};

use crate::bandit::{Algorithm, Params};
use crate::objects::ObjectOverride;
use crate::perception::PerceptionSettings;
use crate::trial::TrialSettings;

/// What a session is asked to do. The defaults are the paper's: PCB with k = 0.7, accept 0.7, reject 0.95,
/// epsilon 0.2 and at most 50 training picks.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
#[serde(default)]
pub struct SessionConfig {
    /// Catalog id of the object, e.g. `ruler`.
    pub object: String,
    /// The bandit that chooses the training picks.
    pub algorithm: Algorithm,
    /// The bandit's confidence, thresholds and pick budget.
    pub params: Params,
    /// The session's seed: the scan, the bandit, every training pick and every check pick draw from their
    /// own stream derived from it, so one seed gives one session.
    #[cfg_attr(target_arch = "wasm32", tsify(type = "number | bigint"))]
    pub seed: u64,
    /// The scan and the depth map the prior is made from.
    pub perception: PerceptionSettings,
    /// The simulated robot of every pick.
    pub trial: TrialSettings,
    /// How the object differs from its catalog entry (a "what if": its mass scaled); the default changes
    /// nothing.
    pub object_override: ObjectOverride,
}

impl Default for SessionConfig {
    fn default() -> Self {
        SessionConfig {
            object: "ruler".into(),
            algorithm: Algorithm::Pcb,
            params: Params::PAPER,
            seed: 0,
            perception: PerceptionSettings::default(),
            trial: TrialSettings::default(),
            object_override: ObjectOverride::default(),
        }
    }
}
