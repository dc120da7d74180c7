//! Uniform allocation: round robin over the arms for the whole budget.

use super::{check_arm, Bandit, BanditError, Params, Tally};

/// Round robin in index order (arm `t mod N` at pull t) for `max_tries` pulls; returns the tried arm with
/// the highest posterior mean (PCB's return rule). The per-arm decision shown is always Continue: uniform
/// allocation never judges an arm.
#[derive(Clone, Debug)]
pub struct Uniform {
    tally: Tally,
}

impl Uniform {
    pub fn new(params: &Params, prior: &[f64]) -> Result<Uniform, BanditError> {
        Ok(Uniform { tally: Tally::new(params, prior)? })
    }

    fn peek(&self) -> Option<usize> {
        self.tally.while_running(Some(self.tally.pulls() as usize % self.tally.arm_count()))
    }
}

impl Bandit for Uniform {
    fn tally(&self) -> &Tally {
        &self.tally
    }

    fn next_arm(&mut self) -> Option<usize> {
        self.peek()
    }

    fn observe(&mut self, arm: usize, success: bool) -> Result<(), BanditError> {
        check_arm(arm, self.peek())?;
        self.tally.record(arm, success);
        if let Some(kind) = self.tally.ending(false) {
            let best = self.recommendation().unwrap_or(arm);
            self.tally.finish(kind, best);
        }
        Ok(())
    }

    fn recommendation(&self) -> Option<usize> {
        // Round robin has tried arms 0..min(pulls, N).
        let tried = (self.tally.pulls() as usize).min(self.tally.arm_count());
        self.tally.best_of(0..tried)
    }
}
