//! Parameters of the good-arm search, validated once at the boundary.

use serde::{Deserialize, Serialize};

use super::BanditError;

/// Parameters shared by PCB, OCB, HDoC and the baselines.
///
/// Invariants after [`Params::validate`]: `k`, `accept`, `reject` in the open interval (0, 1), `epsilon`
/// finite and >= 0, `max_tries >= 1`. Field names are the JSON names of docs/cli.md.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
#[serde(deny_unknown_fields)]
pub struct Params {
    /// Success rate an arm needs to count as good.
    pub k: f64,
    /// Confidence needed to accept an arm (`P(mu > k)` or `P(|mu - k| < epsilon)` above it).
    pub accept: f64,
    /// Confidence needed to reject an arm (`P(mu < k)` above it).
    pub reject: f64,
    /// Half-width of the band around `k` in which an arm is good enough (the paper's epsilon).
    pub epsilon: f64,
    /// Budget: the search stops after this many pulls.
    pub max_tries: u32,
}

impl Params {
    /// The parameters of the paper's robot runs: k = 0.7, accept = 0.7, reject = 0.95, eps = 0.2, 50 tries.
    pub const PAPER: Params = Params { k: 0.7, accept: 0.7, reject: 0.95, epsilon: 0.2, max_tries: 50 };

    /// Checks the invariants listed on the type.
    pub fn validate(&self) -> Result<(), BanditError> {
        check_open_unit("k", self.k)?;
        check_open_unit("accept", self.accept)?;
        check_open_unit("reject", self.reject)?;
        if !(self.epsilon.is_finite() && self.epsilon >= 0.0) {
            return Err(BanditError::Parameter { name: "epsilon", value: self.epsilon, expected: "finite and >= 0" });
        }
        if self.max_tries == 0 {
            return Err(BanditError::Parameter { name: "max_tries", value: 0.0, expected: ">= 1" });
        }
        Ok(())
    }

    /// The same parameters with another budget.
    pub fn with_max_tries(self, max_tries: u32) -> Params {
        Params { max_tries, ..self }
    }
}

impl Default for Params {
    fn default() -> Self {
        Params::PAPER
    }
}

/// `value` must lie in the open interval (0, 1).
pub(crate) fn check_open_unit(name: &'static str, value: f64) -> Result<(), BanditError> {
    if value > 0.0 && value < 1.0 {
        Ok(())
    } else {
        Err(BanditError::Parameter { name, value, expected: "in (0, 1)" })
    }
}

/// What every prior entry must be (the message of [`BanditError::Prior`]).
pub const PRIOR_RULE: &str = "must be finite and in [0, 1]";

/// A prior must be non-empty with every entry finite and in [0, 1].
pub fn validate_prior(prior: &[f64]) -> Result<(), BanditError> {
    if prior.is_empty() {
        return Err(BanditError::NoArms);
    }
    match prior.iter().position(|p| !(p.is_finite() && (0.0..=1.0).contains(p))) {
        Some(arm) => Err(BanditError::Prior { arm, value: prior[arm] }),
        None => Ok(()),
    }
}
