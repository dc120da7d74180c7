//! The learning session: a bandit pulling arms through simulated picks.

use super::check::check_arm;
use super::streams::{STREAM_BANDIT, STREAM_SCAN, STREAM_TRAINING};
use super::{grasp_neighbours, CheckRound, PickEvent, SessionConfig, SessionError};
use crate::bandit::{Bandit, BanditError, Outcome};
use crate::grasp::{GraspCell, GraspError};
use crate::objects::{self, ObjectSpec};
use crate::perception::{perceive, Perception};
use crate::seed::derive_seed;
use crate::trial::{self, Count, TrialError};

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

    /// As [`LearningSession::new`] for an object that is not (necessarily) in the catalog; the session picks
    /// it as `config.object_override` changes it.
    pub fn with_object(config: SessionConfig, object: ObjectSpec) -> Result<Self, SessionError> {
        config.trial.validate().map_err(TrialError::from)?;
        let object = config.object_override.apply(&object)?;
        let perception = perceive(&object, &config.perception, derive_seed(config.seed, STREAM_SCAN, 0))?;
        let prior: Vec<f64> = perception.prior.as_arm_slice().iter().map(|&p| f64::from(p)).collect();
        let seed = derive_seed(config.seed, STREAM_BANDIT, 0);
        let bandit =
            config.algorithm.start_with_neighbours(&config.params, &prior, seed, grasp_neighbours(prior.len())?)?;
        Ok(LearningSession { config, object, perception, bandit, picks: Vec::new() })
    }

    /// What the session was asked to do.
    pub fn config(&self) -> &SessionConfig {
        &self.config
    }

    /// The object the session picks.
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

    /// The arm the next [`Self::step`] pulls, so that a caller can show it (and its posterior) before the
    /// pick; `None` once the search has ended. Asking does not change the search: a bandit that draws its
    /// choice (Thompson) keeps the drawn arm until it is pulled.
    pub fn next_arm(&mut self) -> Option<usize> {
        self.bandit.next_arm()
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
