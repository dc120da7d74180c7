//! A learning session: scan an object, build its prior, and let a bandit pull arms through real simulated
//! pick trials until it decides on a grasp. Stepped one pick at a time, so the same type serves the CLI
//! (`table1`), the wasm API and the demo.

use crate::bandit::{Algorithm, ArmState, Bandit, BanditError, Outcome, Params};
use crate::depth::HeightModel;
use crate::grasp::{GraspCell, GraspError};
use crate::objects::{self, ObjectError, ObjectSpec};
use crate::perception::{perceive, Perception, PerceptionError, PerceptionSettings};
use crate::seed::derive_seed;
use crate::trial::{self, Count, TrialError, TrialRecord, TrialSettings};
use serde::{Deserialize, Serialize};

/// Independent random streams of one session, all derived from its seed.
const STREAM_SCAN: u64 = 1;
const STREAM_BANDIT: u64 = 2;
const STREAM_TRAINING: u64 = 3;
/// Check picks at a fixed arm use `STREAM_CHECK_PRIOR + arm` for the Prior column and
/// `STREAM_CHECK_MARGINAL + arm` for the Marginal one (arms are below 2^20), so that a Marginal round at
/// the prior's arm is a new round of picks, not the Prior's again.
const STREAM_CHECK_PRIOR: u64 = 1 << 20;
const STREAM_CHECK_MARGINAL: u64 = 1 << 21;

/// A round of check picks: the paper's Prior column (10 picks at the prior's best arm before training)
/// or its Marginal column (10 picks at the learned arm after it). Each draws its own servo noise.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
#[serde(rename_all = "snake_case")]
pub enum CheckRound {
    Prior,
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

/// What a session is asked to do. The defaults are the paper's: PCB with k = 0.7, accept 0.7, reject 0.95,
/// epsilon 0.2 and at most 50 training picks.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
#[serde(default)]
pub struct SessionConfig {
    /// Catalog id of the object, e.g. `ruler`.
    pub object: String,
    pub algorithm: Algorithm,
    pub params: Params,
    #[cfg_attr(target_arch = "wasm32", tsify(type = "number | bigint"))]
    pub seed: u64,
    pub perception: PerceptionSettings,
    pub trial: TrialSettings,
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
        }
    }
}

/// Why a session could not start or go on.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum SessionError {
    #[error(transparent)]
    Object(#[from] ObjectError),
    #[error(transparent)]
    Perception(#[from] PerceptionError),
    #[error(transparent)]
    Bandit(#[from] BanditError),
    #[error(transparent)]
    Trial(#[from] TrialError),
    #[error(transparent)]
    Grasp(#[from] GraspError),
}

/// One training pick: which arm the bandit chose and what the simulated robot did.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
pub struct PickEvent {
    /// 0-based number of this pick in the session.
    pub index: u32,
    pub arm: usize,
    pub cell: GraspCell,
    /// The prior the perception gave this arm, in [0, 1].
    pub prior: f64,
    pub record: TrialRecord,
    /// The arm's state after the bandit observed this pick.
    pub arm_state: ArmState,
    /// Set on the pick that ended the search.
    pub decision: Option<Outcome>,
}

/// A running learning session on one object.
pub struct LearningSession {
    config: SessionConfig,
    object: ObjectSpec,
    perception: Perception,
    bandit: Box<dyn Bandit>,
    picks: Vec<PickEvent>,
}

impl LearningSession {
    /// Scans the catalog object named by `config.object` and starts the chosen algorithm on its prior.
    pub fn new(config: SessionConfig) -> Result<Self, SessionError> {
        let object = objects::by_id(&config.object)?;
        Self::with_object(config, object)
    }

    /// As [`LearningSession::new`] for an object that is not (necessarily) in the catalog.
    pub fn with_object(config: SessionConfig, object: ObjectSpec) -> Result<Self, SessionError> {
        config.trial.validate().map_err(TrialError::from)?;
        let perception = perceive(&object, &config.perception, derive_seed(config.seed, STREAM_SCAN, 0))?;
        let prior: Vec<f64> = perception.prior.as_arm_slice().iter().map(|&p| f64::from(p)).collect();
        let bandit = config.algorithm.start(&config.params, &prior, derive_seed(config.seed, STREAM_BANDIT, 0))?;
        Ok(LearningSession { config, object, perception, bandit, picks: Vec::new() })
    }

    pub fn config(&self) -> &SessionConfig {
        &self.config
    }

    pub fn object(&self) -> &ObjectSpec {
        &self.object
    }

    /// The scan, depth map, model and prior the session learns from.
    pub fn perception(&self) -> &Perception {
        &self.perception
    }

    /// The prior over the 1764 arms, as given to the bandit.
    pub fn prior(&self) -> &[f64] {
        self.bandit.tally().prior()
    }

    /// The arm the prior likes best (the grasp the robot would use without learning).
    pub fn prior_best_arm(&self) -> usize {
        self.perception.prior.best_arm()
    }

    /// The bandit, for its per-arm state.
    pub fn bandit(&self) -> &dyn Bandit {
        self.bandit.as_ref()
    }

    /// The training picks made so far.
    pub fn picks(&self) -> &[PickEvent] {
        &self.picks
    }

    /// Successes over training picks so far.
    pub fn training(&self) -> Count {
        let successes = self.picks.iter().filter(|p| p.record.success).count() as u32;
        Count { successes, picks: self.picks.len() as u32 }
    }

    /// How the search ended, once it has.
    pub fn decision(&self) -> Option<Outcome> {
        self.bandit.decision()
    }

    /// Makes one training pick: the bandit's next arm, tried in a fresh simulated trial. `None` once the
    /// search has ended. `record_poses` keeps the bodies' poses for an animation.
    pub fn step(&mut self, record_poses: bool) -> Result<Option<PickEvent>, SessionError> {
        let Some(arm) = self.bandit.next_arm() else { return Ok(None) };
        let cell = GraspCell::from_arm(arm)?;
        let index = self.picks.len() as u32;
        let seed = derive_seed(self.config.seed, STREAM_TRAINING, u64::from(index));
        let height_m = self.perception.model.height_m(cell.ix, cell.iy);
        let record = trial::pick(&self.object, cell, height_m, &self.config.trial, seed, record_poses)?;
        self.bandit.observe(arm, record.success)?;
        let arm_state = self.bandit.arm(arm).ok_or(GraspError::ArmOutOfRange(arm))?;
        let event = PickEvent {
            index,
            arm,
            cell,
            prior: self.prior()[arm],
            record,
            arm_state,
            decision: self.bandit.decision(),
        };
        self.picks.push(event.clone());
        Ok(Some(event))
    }

    /// Picks until the bandit decides; returns its decision.
    pub fn run_to_decision(&mut self) -> Result<Outcome, SessionError> {
        while self.step(false)?.is_some() {}
        // The Bandit protocol: next_arm is None exactly when a decision exists.
        self.bandit.decision().ok_or(SessionError::Bandit(BanditError::Stalled))
    }

    /// `picks` check picks at `arm` (the Prior or Marginal column), each a fresh trial at the height the
    /// session's scan gives the arm's cell. The seeds depend only on the session seed, the round, the arm
    /// and the pick number, so the same arm checked twice in one round gives the same count.
    pub fn check_arm(&self, arm: usize, picks: u32, round: CheckRound) -> Result<Count, SessionError> {
        check_arm(&self.object, &self.config, &self.perception.model, arm, picks, round)
    }
}

/// `picks` fresh trials of `object` at `arm`, at the height `model` gives its cell, with seeds from
/// (`config.seed`, round, arm, pick number).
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
    let mut count = Count::default();
    for i in 0..picks {
        let seed = round.seed(config.seed, arm, i);
        count.record(trial::pick(object, cell, height_m, &config.trial, seed, false)?.success);
    }
    Ok(count)
}

/// The height model of the scan a session with `seed` makes of `object` (default perception settings):
/// the grasp heights of `grasp-bandit pick` and `oracle` and the wasm `pickTrial`, so their picks go
/// where a session's would.
pub fn perceived_model(object: &ObjectSpec, seed: u64) -> Result<HeightModel, SessionError> {
    Ok(perceive(object, &PerceptionSettings::default(), derive_seed(seed, STREAM_SCAN, 0))?.model)
}

/// [`perceived_model`]'s height at `cell`, metres.
pub fn perceived_height_m(object: &ObjectSpec, seed: u64, cell: GraspCell) -> Result<f32, SessionError> {
    Ok(perceived_model(object, seed)?.height_m(cell.ix, cell.iy))
}
