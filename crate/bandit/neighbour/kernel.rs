//! The evidence a neighbour's pull carries about an arm, per relation class: Neighbour PCB's kernel.

use serde::{Deserialize, Serialize};

use crate::bandit::BanditError;

/// The evidence one pull of a neighbour carries about an untried arm: natural logs of likelihood ratios.
///
/// `success = ln(P(neighbour succeeds | arm succeeds) / P(neighbour succeeds | arm fails))`, `failure` the same
/// for a neighbour's failure. 0 is no evidence; a success near a good arm is likelier than near a bad one,
/// so `success` is usually > 0 and `failure` < 0.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
#[serde(deny_unknown_fields)]
pub struct LogLikelihoodRatios {
    /// The log likelihood ratio of a neighbour's success.
    pub success: f64,
    /// The log likelihood ratio of a neighbour's failure.
    pub failure: f64,
}

/// The log likelihood ratios of a neighbour pull in each of four relation classes: how the neighbour lies
/// relative to the arm, along, across or oblique to its closing direction, or turned. The bandit core knows
/// only the class index ([`Kernel::CLASSES`]); which neighbour is in which class is the grid's to say, and
/// the caller's table ([`Neighbours`](super::Neighbours)) carries it.
///
/// Invariant after [`Kernel::validate`]: every value finite with magnitude at most [`Kernel::MAX_LOG_RATIO`].
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
#[serde(deny_unknown_fields)]
pub struct Kernel {
    /// A neighbour along the closing direction (class [`Kernel::ALONG`]).
    pub along: LogLikelihoodRatios,
    /// A neighbour across the closing direction (class [`Kernel::ACROSS`]).
    pub across: LogLikelihoodRatios,
    /// A neighbour at 45 degrees to the closing direction (class [`Kernel::OBLIQUE`]).
    pub oblique: LogLikelihoodRatios,
    /// The same cell with the closing direction turned by 45 degrees (class [`Kernel::TURNED`]).
    pub turned: LogLikelihoodRatios,
}

/// The objects the default kernel is fitted on and the model was developed on: every fifth object of Table
/// 1 from the first. No reported figure is taken on them alone (docs/learner.md).
pub const DEVELOPMENT_OBJECTS: [&str; 6] = ["brush", "shoe", "blue-salt-shaker", "mug", "wooden-train", "icosahedron"];

impl Kernel {
    /// Largest magnitude of one log likelihood ratio (a factor of e^20 = 5e8 on the odds): far beyond any
    /// ratio a map of a few hundred arms can show, and small enough that no sum of them overflows.
    pub const MAX_LOG_RATIO: f64 = 20.0;

    /// No evidence shared: [`NeighbourPcb`](super::NeighbourPcb) then pulls exactly the arms
    /// [`Pcb`](crate::bandit::Pcb) pulls.
    pub const NONE: Kernel = Kernel::uniform(LogLikelihoodRatios { success: 0.0, failure: 0.0 });

    /// The default ratios: [`Kernel::from_tables`] of the oracle maps of the [`DEVELOPMENT_OBJECTS`]
    /// (docs/learner.md, "Parameters"), rounded to two digits. `grasp-bandit oracle-bandit --objects
    /// brush,shoe,blue-salt-shaker,mug,wooden-train,icosahedron --fit-kernel` reproduces them.
    pub const DEFAULT: Kernel = Kernel {
        along: LogLikelihoodRatios { success: 1.09, failure: -0.76 },
        across: LogLikelihoodRatios { success: 1.59, failure: -1.14 },
        oblique: LogLikelihoodRatios { success: 1.15, failure: -0.77 },
        turned: LogLikelihoodRatios { success: 0.99, failure: -0.65 },
    };

    /// The relation classes by index, as the kernel's fields and their JSON names: a [`Neighbours`]
    /// table's class `c` is `CLASSES[c]`.
    ///
    /// [`Neighbours`]: super::Neighbours
    pub const CLASSES: [&'static str; 4] = ["along", "across", "oblique", "turned"];
    /// Class index of `along` ([`Kernel::CLASSES`]).
    pub const ALONG: usize = 0;
    /// Class index of `across`.
    pub const ACROSS: usize = 1;
    /// Class index of `oblique`.
    pub const OBLIQUE: usize = 2;
    /// Class index of `turned`.
    pub const TURNED: usize = 3;

    /// The same ratios in every relation class.
    pub const fn uniform(w: LogLikelihoodRatios) -> Kernel {
        Kernel { along: w, across: w, oblique: w, turned: w }
    }

    /// The ratios of every class, by class index ([`Kernel::CLASSES`]).
    pub fn by_class(&self) -> [LogLikelihoodRatios; 4] {
        [self.along, self.across, self.oblique, self.turned]
    }

    /// The kernel of joint outcome tables, one per class by index ([`Kernel::CLASSES`]): `table[a][b]` is the
    /// (expected) number of pairs in which the arm's outcome is `a` and the neighbour's `b` (1 success, 0
    /// failure). Half a pair is added to every cell (the Haldane-Anscombe correction), so that an empty
    /// cell gives a large but finite ratio; the ratios are clamped to [`Kernel::MAX_LOG_RATIO`].
    pub fn from_tables(tables: &[[[f64; 2]; 2]; 4]) -> Kernel {
        let ratios = |t: &[[f64; 2]; 2]| {
            let n = |a: usize, b: usize| t[a][b] + 0.5;
            // P(neighbour = b | arm = a).
            let p = |a: usize, b: usize| n(a, b) / (n(a, 0) + n(a, 1));
            let ln = |x: f64| libm::log(x).clamp(-Kernel::MAX_LOG_RATIO, Kernel::MAX_LOG_RATIO);
            LogLikelihoodRatios { success: ln(p(1, 1) / p(0, 1)), failure: ln(p(1, 0) / p(0, 0)) }
        };
        Kernel {
            along: ratios(&tables[0]),
            across: ratios(&tables[1]),
            oblique: ratios(&tables[2]),
            turned: ratios(&tables[3]),
        }
    }

    /// Checks the invariant.
    pub fn validate(&self) -> Result<(), BanditError> {
        for (class, w) in self.by_class().into_iter().enumerate() {
            for (i, value) in [w.success, w.failure].into_iter().enumerate() {
                if !(value.is_finite() && value.abs() <= Kernel::MAX_LOG_RATIO) {
                    return Err(BanditError::Parameter {
                        name: KERNEL_FIELDS[class][i],
                        value,
                        expected: "finite, with magnitude at most 20",
                    });
                }
            }
        }
        Ok(())
    }
}

/// The JSON paths of the ratios (success, failure) of each class, for error messages.
const KERNEL_FIELDS: [[&str; 2]; 4] = [
    ["kernel.along.success", "kernel.along.failure"],
    ["kernel.across.success", "kernel.across.failure"],
    ["kernel.oblique.success", "kernel.oblique.failure"],
    ["kernel.turned.success", "kernel.turned.failure"],
];

impl Default for Kernel {
    fn default() -> Self {
        Kernel::DEFAULT
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn kernel(success: f64, failure: f64) -> Kernel {
        Kernel::uniform(LogLikelihoodRatios { success, failure })
    }

    #[test]
    fn tables_give_likelihood_ratios() {
        // 10 pairs with both successes, 10 with the arm failing and the neighbour succeeding, 30 with both
        // failing, none with only the arm succeeding: a neighbour's success is likelier near a good arm.
        let t = [[30.0, 10.0], [0.0, 10.0]];
        let k = Kernel::from_tables(&[t, t, [[0.0; 2]; 2], t]);
        // P(b = 1 | a = 1) = 10.5 / 11, P(b = 1 | a = 0) = 10.5 / 41.
        assert!((k.along.success - libm::log((10.5 / 11.0) / (10.5 / 41.0))).abs() < 1e-12);
        assert!((k.along.failure - libm::log((0.5 / 11.0) / (30.5 / 41.0))).abs() < 1e-12);
        assert_eq!(k.oblique, LogLikelihoodRatios { success: 0.0, failure: 0.0 }, "no pairs, no evidence");
        assert!(kernel(Kernel::MAX_LOG_RATIO + 1.0, 0.0).validate().is_err());
        assert!(kernel(0.0, f64::NAN).validate().is_err());
        assert!(Kernel::DEFAULT.validate().is_ok());
    }
}
