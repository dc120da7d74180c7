//! The paper's robotic evaluation (Section 4.2), one object at a time, on the simulated robot.
//!
//! Per object: scan once and build the prior; 10 picks at the prior's best grasp (Prior); learning with at
//! most `max_tries` picks (Training); 10 picks at the learned grasp (Marginal). An object whose first grasp
//! is accepted after 3 straight successes keeps it, and its Prior count stands as Marginal too, as in the
//! paper's top block.

use super::paper::{paper_row, PaperRow};
use crate::bandit::{Outcome, OutcomeKind};
use crate::objects::ObjectSpec;
use crate::session::{CheckRound, LearningSession, SessionConfig, SessionError};
use crate::trial::Count;
use serde::{Deserialize, Serialize};

/// Picks at a fixed grasp for the Prior and Marginal columns (the paper's 10).
pub const CHECK_PICKS: u32 = 10;

/// The paper's three blocks of Table 1.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Serialize, Deserialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
#[serde(rename_all = "snake_case")]
pub enum Block {
    /// The first grasp was accepted after three straight successes: no change (Delta = 0, training = 3).
    NoChange,
    /// Learning improved the success rate by at least 2 of 10 picks.
    Improved,
    /// Learning changed the success rate by at most 1 of 10 picks (or made it worse).
    LittleChange,
}

impl Block {
    /// The block of an object from its counts, by the paper's rule.
    pub fn classify(kept_first_grasp: bool, prior: Count, marginal: Count) -> Block {
        if kept_first_grasp {
            Block::NoChange
        } else if marginal.successes >= prior.successes + 2 {
            Block::Improved
        } else {
            Block::LittleChange
        }
    }

    /// The paper's heading of the block.
    pub fn heading(self) -> &'static str {
        match self {
            Block::NoChange => "Delta = 0; training = 3",
            Block::Improved => "Delta >= 2",
            Block::LittleChange => "Delta <= 1",
        }
    }
}

/// The paper's robot on the same object, for the columns beside the simulated ones.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
pub struct PaperCounts {
    /// The paper's Prior column: its picks at the prior's grasp.
    pub prior: Count,
    /// The paper's Training column: its picks while learning.
    pub training: Count,
    /// The paper's Marginal column: its picks at the learned grasp.
    pub marginal: Count,
}

impl From<&PaperRow> for PaperCounts {
    fn from(r: &PaperRow) -> Self {
        PaperCounts { prior: r.prior, training: r.training, marginal: r.marginal }
    }
}

/// One row of the simulated Table 1.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
pub struct ObjectResult {
    /// The object's catalog id.
    pub id: String,
    /// The object's name as in the paper's Table 1.
    pub name: String,
    /// The block of Table 1 the counts put the object in.
    pub block: Block,
    /// The prior's best arm (the grasp without learning).
    pub prior_arm: usize,
    /// How training ended and the arm it returned.
    pub decision: Outcome,
    /// The Prior column: [`CHECK_PICKS`] picks at `prior_arm`.
    pub prior: Count,
    /// The Training column: the picks of learning, at most the budget.
    pub training: Count,
    /// The Marginal column: [`CHECK_PICKS`] picks at the learned arm (the Prior count in the top block).
    pub marginal: Count,
    /// The paper's numbers for this object, if the paper lists it.
    pub paper: Option<PaperCounts>,
}

/// Where the protocol's picks come from: the simulated robot ([`evaluate_object`]) or an object's oracle map
/// ([`oracle`](super::oracle)). The protocol itself, [`run_protocol`], is the same for both.
pub trait PickSource {
    /// Why a pick could not be made.
    type Error;
    /// `picks` picks at a fixed `arm` in `round` (the Prior or the Marginal column). Each round draws its
    /// own picks; checking the same arm twice in one round must give the same count, as the robot's seeded
    /// check picks do.
    fn check(&mut self, arm: usize, picks: u32, round: CheckRound) -> Result<Count, Self::Error>;
    /// Runs training until the learner decides: its outcome and the training picks.
    fn train(&mut self) -> Result<(Outcome, Count), Self::Error>;
}

/// What the protocol measured on one object.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct ProtocolRun {
    /// The arm of the Prior column.
    pub prior_arm: usize,
    /// How training ended and the arm it returned.
    pub decision: Outcome,
    /// The block of Table 1 the counts put the object in.
    pub block: Block,
    /// The Prior column ([`ObjectResult::prior`]).
    pub prior: Count,
    /// The Training column.
    pub training: Count,
    /// The Marginal column.
    pub marginal: Count,
}

impl ProtocolRun {
    /// The grasp the protocol ends with: the learned arm (in the top block, the prior's arm it kept).
    pub fn learned_arm(&self) -> usize {
        self.decision.arm
    }
}

/// Whether an object keeps its first grasp (the paper's top block, Δ = 0 and training = 3): training accepted
/// the prior's arm after 3 straight successes. Its Prior round then stands as Marginal too; any other object
/// gets a Marginal round of its own, even when training ended on the prior's arm.
pub fn keeps_first_grasp(prior_arm: usize, decision: Outcome, training: Count) -> bool {
    decision.kind == OutcomeKind::Accepted && decision.arm == prior_arm && training == Count { successes: 3, picks: 3 }
}

/// The paper's protocol on one object: `CHECK_PICKS` picks at `prior_arm` (Prior), training (Training),
/// `CHECK_PICKS` picks at the learned arm (Marginal). An object whose first grasp is accepted after 3 straight
/// successes keeps it, and its Prior count stands as Marginal too, as in the paper's top block.
pub fn run_protocol<S: PickSource>(source: &mut S, prior_arm: usize) -> Result<ProtocolRun, S::Error> {
    let prior = source.check(prior_arm, CHECK_PICKS, CheckRound::Prior)?;
    let (decision, training) = source.train()?;
    let kept_first_grasp = keeps_first_grasp(prior_arm, decision, training);
    // The top block keeps its grasp: the paper reports its one round of 10 picks as both columns.
    let marginal =
        if kept_first_grasp { prior } else { source.check(decision.arm, CHECK_PICKS, CheckRound::Marginal)? };
    let block = Block::classify(kept_first_grasp, prior, marginal);
    Ok(ProtocolRun { prior_arm, decision, block, prior, training, marginal })
}

/// Picks on the simulated robot: a learning session for training, fresh seeded trials for the checks.
struct RobotPicks {
    session: LearningSession,
}

impl PickSource for RobotPicks {
    type Error = SessionError;

    fn check(&mut self, arm: usize, picks: u32, round: CheckRound) -> Result<Count, SessionError> {
        self.session.check_arm(arm, picks, round)
    }

    fn train(&mut self) -> Result<(Outcome, Count), SessionError> {
        let decision = self.session.run_to_decision()?;
        Ok((decision, self.session.training()))
    }
}

/// Runs the protocol on one object. Deterministic in `config.seed` (the object comes from the argument,
/// `config.object` is ignored).
pub fn evaluate_object(object: &ObjectSpec, config: &SessionConfig) -> Result<ObjectResult, SessionError> {
    let config = SessionConfig { object: object.id.clone(), ..config.clone() };
    let session = LearningSession::with_object(config.clone(), object.clone())?;
    let prior_arm = session.prior_best_arm();
    let run = run_protocol(&mut RobotPicks { session }, prior_arm)?;
    Ok(ObjectResult {
        id: object.id.clone(),
        name: object.name.clone(),
        block: run.block,
        prior_arm,
        decision: run.decision,
        prior: run.prior,
        training: run.training,
        marginal: run.marginal,
        paper: paper_row(&object.name).map(PaperCounts::from),
    })
}

/// Column totals over the objects, simulated and (where the paper lists the object) the paper's.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
pub struct Totals {
    /// The Prior column summed over the objects.
    pub prior: Count,
    /// The Training column summed.
    pub training: Count,
    /// The Marginal column summed.
    pub marginal: Count,
    /// `prior`'s success rate, in [0, 1].
    pub prior_rate: f64,
    /// `training`'s success rate.
    pub training_rate: f64,
    /// `marginal`'s success rate.
    pub marginal_rate: f64,
    /// The paper's Prior column summed over the objects it lists.
    pub paper_prior: Count,
    /// The paper's Training column summed over the objects it lists.
    pub paper_training: Count,
    /// The paper's Marginal column summed over the objects it lists.
    pub paper_marginal: Count,
}

/// The simulated Table 1: rows in the paper's block order, then totals.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
pub struct Table1 {
    /// The learner's name ([`Algorithm::name`](crate::bandit::Algorithm::name)).
    pub algorithm: String,
    /// The seed every object's session starts from.
    #[cfg_attr(target_arch = "wasm32", tsify(type = "number | bigint"))]
    pub seed: u64,
    /// The rows, in block order.
    pub objects: Vec<ObjectResult>,
    /// The column totals.
    pub totals: Totals,
}

impl Table1 {
    /// Orders the rows by block (stable within a block, so catalog order stays) and adds the totals.
    pub fn from_rows(config: &SessionConfig, mut objects: Vec<ObjectResult>) -> Table1 {
        objects.sort_by_key(|r| r.block);
        let mut t = Totals::default();
        for r in &objects {
            t.prior = t.prior + r.prior;
            t.training = t.training + r.training;
            t.marginal = t.marginal + r.marginal;
            if let Some(p) = r.paper {
                t.paper_prior = t.paper_prior + p.prior;
                t.paper_training = t.paper_training + p.training;
                t.paper_marginal = t.paper_marginal + p.marginal;
            }
        }
        t.prior_rate = t.prior.rate();
        t.training_rate = t.training.rate();
        t.marginal_rate = t.marginal.rate();
        Table1 { algorithm: config.algorithm.name().into(), seed: config.seed, objects, totals: t }
    }
}

/// Runs the protocol on every object in turn (the CLI runs objects in parallel with [`evaluate_object`]
/// and [`Table1::from_rows`]); `progress(done, total)` after each object.
pub fn table1(
    objects: &[ObjectSpec],
    config: &SessionConfig,
    progress: &mut dyn FnMut(usize, usize),
) -> Result<Table1, SessionError> {
    let mut rows = Vec::with_capacity(objects.len());
    for (i, object) in objects.iter().enumerate() {
        rows.push(evaluate_object(object, config)?);
        progress(i + 1, objects.len());
    }
    Ok(Table1::from_rows(config, rows))
}
