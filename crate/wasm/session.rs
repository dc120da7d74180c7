//! A learning session from JS: [`LearningSession`] over [`crate::session::LearningSession`] (scan, prior,
//! then one simulated training pick per `step()` until the bandit decides), and `evaluateObject` over the
//! Table 1 protocol.

use super::checks::Given;
use super::defaults::ConfigDefaults;
use super::scan::Scan;
use super::{bandit, input};
use crate::bandit::confidence::MAX_DENSITY_SAMPLES;
use crate::bandit::{ArmConfidence, Decision, Outcome, Posterior};
use crate::evaluation::{self, Block, ObjectResult};
use crate::objects::ObjectSpec;
use crate::session::{self, CheckRound, PickEvent, SessionConfig};
use crate::trial::Count;
use serde::{Deserialize, Serialize};
use tsify::{Ts, Tsify};
use wasm_bindgen::prelude::*;

/// A session config from JS and its object: any field may be left out and takes
/// [`SessionConfig::default`]'s; the core's checks answer at the JS field.
fn session_config(value: &JsValue) -> Result<(SessionConfig, ObjectSpec), JsError> {
    let config = input::config("config", value, &ConfigDefaults::default().session, &[])?;
    let given = Given::new("config", value);
    given.field("params").check(config.params.validate())?;
    given.field("perception").check(config.perception.validate())?;
    given.field("trial").check(config.trial.validate())?;
    given.field("object_override").check(config.object_override.validate())?;
    let object = input::object("config.object", &JsValue::from_str(&config.object))?;
    Ok((config, object))
}

/// Points of the posterior density `armConfidence` samples unless told otherwise: a smooth curve at a panel's
/// width.
const DEFAULT_DENSITY_SAMPLES: usize = 101;

/// A running learning session on one catalog object.
#[wasm_bindgen]
pub struct LearningSession {
    inner: session::LearningSession,
}

#[wasm_bindgen]
impl LearningSession {
    /// Scans `config.object`, builds its prior and starts `config.algorithm`. Every field of the config is
    /// optional (the paper's PCB on the ruler, seed 0, default perception and trial settings).
    #[wasm_bindgen(constructor)]
    pub fn new(
        #[wasm_bindgen(unchecked_optional_param_type = "PartialConfig<SessionConfig>")] config: JsValue,
    ) -> Result<LearningSession, JsError> {
        Ok(LearningSession { inner: session::LearningSession::new(session_config(&config)?.0)? })
    }

    /// One training pick: the arm the bandit chose, the simulated trial (with poses over time when
    /// `recordPoses`, default false) and the arm's new state; `undefined` once the bandit has decided.
    pub fn step(
        &mut self,
        #[wasm_bindgen(js_name = recordPoses, unchecked_optional_param_type = "boolean")] record_poses: JsValue,
    ) -> Result<Option<Ts<PickEvent>>, JsError> {
        let record_poses = input::boolean("recordPoses", &record_poses, Some(false))?;
        Ok(self.inner.step(record_poses)?.map(|e| e.into_ts()).transpose()?)
    }

    /// The arm the next `step()` pulls, `undefined` once the bandit has decided: with `armConfidence` it shows
    /// what the session tries next before the pick. Asking does not change the search.
    #[wasm_bindgen(js_name = nextArm)]
    pub fn next_arm(&mut self) -> Option<usize> {
        self.inner.next_arm()
    }

    /// Steps (without poses) until the bandit decides.
    #[wasm_bindgen(js_name = runToDecision)]
    pub fn run_to_decision(&mut self) -> Result<Ts<Outcome>, JsError> {
        Ok(self.inner.run_to_decision()?.into_ts()?)
    }

    /// How the search ended, `undefined` while it goes on.
    pub fn decision(&self) -> Result<Option<Ts<Outcome>>, JsError> {
        Ok(self.inner.decision().map(|d| d.into_ts()).transpose()?)
    }

    /// Whether the decided session keeps its first grasp (Table 1's top block: the prior's arm accepted
    /// after 3 straight successes), so that its Prior check stands as Marginal too; `undefined` while the
    /// search goes on. Otherwise the Marginal column is a round of its own (`checkArm(arm, picks, true)`).
    #[wasm_bindgen(js_name = keepsFirstGrasp)]
    pub fn keeps_first_grasp(&self) -> Option<bool> {
        let decision = self.inner.decision()?;
        Some(evaluation::keeps_first_grasp(self.inner.prior_best_arm(), decision, self.inner.training()))
    }

    /// Training picks so far as `[successes, picks]`.
    pub fn training(&self) -> Result<Ts<Count>, JsError> {
        Ok(self.inner.training().into_ts()?)
    }

    /// The prior of every arm (1764 values) that the bandit started from.
    pub fn prior(&self) -> Vec<f64> {
        self.inner.prior().to_vec()
    }

    /// The arm the prior likes best.
    #[wasm_bindgen(js_name = priorBestArm)]
    pub fn prior_best_arm(&self) -> usize {
        self.inner.prior_best_arm()
    }

    /// Successes S of every arm.
    pub fn successes(&self) -> Vec<u32> {
        bandit::successes(self.inner.bandit())
    }

    /// Failures F of every arm.
    pub fn failures(&self) -> Vec<u32> {
        bandit::failures(self.inner.bandit())
    }

    /// The bandit's selection score of every arm.
    pub fn scores(&self) -> Vec<f64> {
        bandit::scores(self.inner.bandit())
    }

    /// The posterior mean (S + 1) / (S + F + 2) of every arm.
    #[wasm_bindgen(js_name = posteriorMeans)]
    pub fn posterior_means(&self) -> Vec<f64> {
        self.inner.bandit().tally().posteriors().iter().map(Posterior::mean).collect()
    }

    /// The policy's verdict on every arm: `"continue"`, `"accept"` or `"reject"`.
    pub fn decisions(&self) -> Result<Vec<Ts<Decision>>, JsError> {
        bandit::decisions(self.inner.bandit())
    }

    /// What decides arm `arm` now, from the session's bandit: its posterior Beta(S + 1, F + 1), P(mu > k)
    /// and P(mu < k) against the accept and reject levels the algorithm judges by, the rule that fires, the
    /// algorithm's verdict and score (and Thompson's last draw), and the posterior density at
    /// `densitySamples` points on [0, 1] (default 101, at most 1001).
    #[wasm_bindgen(js_name = armConfidence)]
    pub fn arm_confidence(
        &self,
        #[wasm_bindgen(unchecked_param_type = "number")] arm: JsValue,
        #[wasm_bindgen(js_name = densitySamples, unchecked_optional_param_type = "number")] density_samples: JsValue,
    ) -> Result<Ts<ArmConfidence>, JsError> {
        let arm = input::arm("arm", &arm)?;
        let samples = if density_samples.is_undefined() {
            DEFAULT_DENSITY_SAMPLES
        } else {
            input::index("densitySamples", &density_samples, MAX_DENSITY_SAMPLES + 1)?
        };
        let bandit = self.inner.bandit();
        // In range: the session's bandit has one arm per grasp arm.
        let confidence = ArmConfidence::of(bandit, &self.inner.config().params, arm, samples)
            .expect("the session's bandit has every grasp arm");
        Ok(confidence.into_ts()?)
    }

    /// The scan the session learns from: readings, depth map, model and prior.
    pub fn scan(&self) -> Scan {
        Scan::from_perception(self.inner.perception().clone())
    }

    /// The 21 x 21 height model from the scan, metres, row-major `[iy][ix]`.
    pub fn model(&self) -> Vec<f32> {
        self.inner.perception().model.as_slice().to_vec()
    }

    /// `picks` check picks at `arm`, independent of training: the paper's Prior column, or its Marginal
    /// column when `marginal` is true (a round of its own, as `table1` draws it).
    #[wasm_bindgen(js_name = checkArm)]
    pub fn check_arm(
        &self,
        #[wasm_bindgen(unchecked_param_type = "number")] arm: JsValue,
        #[wasm_bindgen(unchecked_param_type = "number")] picks: JsValue,
        #[wasm_bindgen(unchecked_param_type = "boolean | undefined")] marginal: JsValue,
    ) -> Result<Ts<Count>, JsError> {
        let arm = input::arm("arm", &arm)?;
        // `whole` caps at u32::MAX.
        let picks = u32::try_from(input::whole("picks", &picks)?).unwrap_or(u32::MAX);
        let round =
            if input::boolean("marginal", &marginal, Some(false))? { CheckRound::Marginal } else { CheckRound::Prior };
        Ok(self.inner.check_arm(arm, picks, round)?.into_ts()?)
    }
}

/// The Table 1 protocol on `config.object` (Prior 10 picks, training, Marginal 10 picks): the row of
/// `grasp-bandit table1 --json` for the same seed and algorithm. The config is a `LearningSession`'s.
#[wasm_bindgen(js_name = evaluateObject)]
pub fn evaluate_object(
    #[wasm_bindgen(unchecked_optional_param_type = "PartialConfig<SessionConfig>")] config: JsValue,
) -> Result<Ts<ObjectResult>, JsError> {
    let (config, object) = session_config(&config)?;
    Ok(evaluation::evaluate_object(&object, &config)?.into_ts()?)
}

/// Picks of the demo's "what if" batch ([`ProtocolInfo::what_if_picks`]).
const WHAT_IF_PICKS: u32 = 2 * evaluation::CHECK_PICKS;

/// Constants of the Table 1 protocol, so JS never writes them down.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, Tsify)]
pub struct ProtocolInfo {
    /// Picks at a fixed grasp for the Prior and Marginal columns (the paper's 10).
    pub check_picks: u32,
    /// The paper's three blocks of Table 1, in its order, each with its heading.
    pub blocks: Vec<BlockInfo>,
    /// How far an object's Marginal rate may lie from the paper's to count as agreeing (the agreement counts).
    pub marginal_tolerance: f64,
    /// Picks of the demo's "what if" batch at one arm, under the paper's settings and under the changed
    /// ones: twice a check round, so that a rate's 95 % interval is about ±0.2 wide, and short enough (a
    /// few seconds a batch on one core) to follow every change of a setting.
    pub what_if_picks: u32,
}

/// One block of Table 1 and the paper's heading of it.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, Tsify)]
pub struct BlockInfo {
    /// The block, as rows name it.
    pub block: Block,
    /// The paper's heading (`Delta >= 2`, ...).
    pub heading: String,
}

/// The Table 1 protocol's constants: `{ check_picks: 10, blocks: [{block, heading}, ...], marginal_tolerance: 0.3,
/// what_if_picks: 20 }`.
#[wasm_bindgen(js_name = protocolInfo)]
pub fn protocol_info() -> Result<Ts<ProtocolInfo>, JsError> {
    let blocks = [Block::NoChange, Block::Improved, Block::LittleChange]
        .into_iter()
        .map(|block| BlockInfo { block, heading: block.heading().to_owned() })
        .collect();
    Ok(ProtocolInfo {
        check_picks: evaluation::CHECK_PICKS,
        blocks,
        marginal_tolerance: evaluation::MARGINAL_TOLERANCE,
        what_if_picks: WHAT_IF_PICKS,
    }
    .into_ts()?)
}
