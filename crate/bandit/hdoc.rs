//! HDoC, the good-arm-identification baseline of Kano et al., "Good arm identification via bandit
//! feedback", Machine Learning 108 (2019).

use super::{
    best_tried_arm, check_arm, validate_prior, ArmState, Bandit, BanditError, Decision, Outcome,
    OutcomeKind, Params, Posterior,
};

/// Hybrid algorithm for the Dilemma of Confidence (HDoC), stopped at the first good arm.
///
/// With K arms, threshold xi = `k`, error rate delta = `1 - accept` (the confidence PCB needs to accept),
/// empirical mean mu_i = S_i / n_i after n_i pulls and t pulls in total:
/// - sampling: pull every arm once (index order), then the arm not yet removed with the highest
///   `mu_i + sqrt(ln t / (2 n_i))` (ties to the lower index);
/// - identification: arm i is good when `mu_i - sqrt(ln(4 K n_i^2 / delta) / (2 n_i)) >= xi`: stop, Accepted;
/// - removal: arm i is dropped when `mu_i + sqrt(ln(4 K n_i^2 / delta) / (2 n_i)) < xi`;
/// - every arm removed: Exhausted; `max_tries` pulls: Budget, both returning the tried arm with the highest
///   posterior mean (PCB's return rule, so that every algorithm is scored the same way).
///
/// Only the pulled arm's bounds change at a step, so only it is checked. The initial round over all arms
/// is exactly the cost PCB avoids: with N = 1764 arms and 50 tries HDoC cannot finish it.
#[derive(Clone, Debug)]
pub struct Hdoc {
    k: f64,
    delta: f64,
    max_tries: u32,
    prior: Vec<f64>,
    arms: Vec<Posterior>,
    removed: Vec<bool>,
    removed_count: usize,
    pulls: u32,
    decision: Option<Outcome>,
}

impl Hdoc {
    pub fn new(params: &Params, prior: &[f64]) -> Result<Hdoc, BanditError> {
        params.validate()?;
        validate_prior(prior)?;
        Ok(Hdoc {
            k: params.k,
            delta: 1.0 - params.accept,
            max_tries: params.max_tries,
            prior: prior.to_vec(),
            arms: vec![Posterior::default(); prior.len()],
            removed: vec![false; prior.len()],
            removed_count: 0,
            pulls: 0,
            decision: None,
        })
    }

    fn empirical_mean(a: &Posterior) -> f64 {
        f64::from(a.successes) / f64::from(a.pulls())
    }

    /// Sampling index `mu_i + sqrt(ln t / (2 n_i))`; infinite for an untried arm.
    fn sampling_ucb(&self, arm: usize) -> f64 {
        let a = &self.arms[arm];
        if a.pulls() == 0 {
            return f64::INFINITY;
        }
        let t = f64::from(self.pulls.max(1));
        Hdoc::empirical_mean(a) + (libm::log(t) / (2.0 * f64::from(a.pulls()))).sqrt()
    }

    /// Half-width `sqrt(ln(4 K n^2 / delta) / (2 n))` of the identification / removal bounds.
    fn confidence_width(&self, n: u32) -> f64 {
        let n = f64::from(n);
        let k = self.arms.len() as f64;
        (libm::log(4.0 * k * n * n / self.delta) / (2.0 * n)).sqrt()
    }

    /// The identification / removal verdict on an arm.
    fn verdict(&self, arm: usize) -> Decision {
        let a = &self.arms[arm];
        if a.pulls() == 0 {
            return Decision::Continue;
        }
        let mean = Hdoc::empirical_mean(a);
        let width = self.confidence_width(a.pulls());
        if mean - width >= self.k {
            Decision::Accept
        } else if mean + width < self.k {
            Decision::Reject
        } else {
            Decision::Continue
        }
    }

    fn peek(&self) -> Option<usize> {
        if self.decision.is_some() {
            return None;
        }
        if let Some(untried) = self.arms.iter().position(|a| a.pulls() == 0) {
            return Some(untried);
        }
        let mut best: Option<(usize, f64)> = None;
        for i in (0..self.arms.len()).filter(|&i| !self.removed[i]) {
            let ucb = self.sampling_ucb(i);
            if best.is_none_or(|(_, b)| ucb > b) {
                best = Some((i, ucb));
            }
        }
        best.map(|(i, _)| i)
    }
}

impl Bandit for Hdoc {
    fn arm_count(&self) -> usize {
        self.arms.len()
    }

    fn next_arm(&mut self) -> Option<usize> {
        self.peek()
    }

    fn observe(&mut self, arm: usize, success: bool) -> Result<(), BanditError> {
        check_arm(arm, self.peek())?;
        self.arms[arm].record(success);
        self.pulls += 1;
        match self.verdict(arm) {
            Decision::Accept => {
                self.decision = Some(Outcome {
                    kind: OutcomeKind::Accepted,
                    arm,
                });
                return Ok(());
            }
            Decision::Reject if !self.removed[arm] => {
                self.removed[arm] = true;
                self.removed_count += 1;
            }
            _ => {}
        }
        let kind = if self.removed_count == self.arms.len() {
            OutcomeKind::Exhausted
        } else if self.pulls >= self.max_tries {
            OutcomeKind::Budget
        } else {
            return Ok(());
        };
        let best = self.recommendation().unwrap_or(arm);
        self.decision = Some(Outcome { kind, arm: best });
        Ok(())
    }

    fn decision(&self) -> Option<Outcome> {
        self.decision
    }

    fn pulls(&self) -> u32 {
        self.pulls
    }

    /// `score` is the sampling index (infinite, JSON `null`, for an untried arm).
    fn arm(&self, arm: usize) -> Option<ArmState> {
        let a = self.arms.get(arm)?;
        Some(ArmState {
            successes: a.successes,
            failures: a.failures,
            prior: self.prior[arm],
            score: self.sampling_ucb(arm),
            decision: self.verdict(arm),
        })
    }

    fn recommendation(&self) -> Option<usize> {
        best_tried_arm(&self.arms, &self.prior, 0..self.arms.len())
    }
}
