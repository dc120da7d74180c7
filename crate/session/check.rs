//! Check picks at a fixed arm: the paper's Prior and Marginal columns.

use serde::{Deserialize, Serialize};

use super::streams::{STREAM_CHECK_MARGINAL, STREAM_CHECK_PRIOR};
use super::{SessionConfig, SessionError};
use crate::depth::HeightModel;
use crate::grasp::GraspCell;
use crate::objects::{ObjectShapes, ObjectSpec};
use crate::seed::derive_seed;
use crate::trial::{self, Count, TrialError};

/// A round of check picks: the paper's Prior column (10 picks at the prior's best arm before training)
/// or its Marginal column (10 picks at the learned arm after it). Each draws its own servo noise.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
#[serde(rename_all = "snake_case")]
pub enum CheckRound {
    /// Before training, at the prior's best arm.
    Prior,
    /// After training, at the arm the bandit learned.
    Marginal,
}

impl CheckRound {
    /// The seed of check pick `pick` at `arm` in this round of a session with `session_seed`.
    pub fn seed(self, session_seed: u64, arm: usize, pick: u32) -> u64 {
        let stream = match self {
            CheckRound::Prior => STREAM_CHECK_PRIOR,
            CheckRound::Marginal => STREAM_CHECK_MARGINAL,
        };
        derive_seed(session_seed, stream + arm as u64, u64::from(pick))
    }
}

/// `picks` fresh trials of `object` at `arm`, at the height `model` gives its cell, with seeds from
/// (`config.seed`, round, arm, pick number). The trials share one set of the object's shapes, and with it
/// its visible share, which a transparent object's servo error needs and which costs thousands of rays
/// (the records are those of [`trial::pick`]).
pub fn check_arm(
    object: &ObjectSpec,
    config: &SessionConfig,
    model: &HeightModel,
    arm: usize,
    picks: u32,
    round: CheckRound,
) -> Result<Count, SessionError> {
    let cell = GraspCell::from_arm(arm)?;
    let height_m = model.height_m(cell.ix, cell.iy);
    let shapes = ObjectShapes::new(object).map_err(TrialError::from)?;
    let mut count = Count::default();
    for i in 0..picks {
        let seed = round.seed(config.seed, arm, i);
        count.record(trial::pick_shapes(&shapes, cell, height_m, &config.trial, seed, false)?.success);
    }
    Ok(count)
}
