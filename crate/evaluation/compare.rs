//! All algorithms on the same objects and seeds: learned success rate against training picks used, and
//! (where an oracle map of the object exists) how close each learned grasp is to the object's best arm.

use super::protocol::ObjectResult;
use crate::bandit::Algorithm;
use crate::trial::oracle::OracleReport;
use crate::trial::Count;
use serde::{Deserialize, Serialize};

/// How good the learned arm is by the oracle's estimate.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct OracleGap {
    /// The oracle's best arm (ties to the lower id) and its estimated success rate.
    pub best_arm: usize,
    pub best_rate: f64,
    /// The oracle's estimate for the learned arm.
    pub learned_rate: f64,
    /// `best_rate - learned_rate`: the simple regret of the learned grasp.
    pub regret: f64,
}

impl OracleGap {
    /// `None` when the oracle did not estimate the learned arm (it may cover the inner cells only).
    pub fn new(oracle: &OracleReport, learned_arm: usize) -> Option<OracleGap> {
        let learned_rate = *oracle.rates.get(&learned_arm)?;
        let (best_arm, best_rate) = oracle.rates.iter().fold((learned_arm, learned_rate), |b, (&a, &r)| {
            if r > b.1 || (r == b.1 && a < b.0) {
                (a, r)
            } else {
                b
            }
        });
        Some(OracleGap { best_arm, best_rate, learned_rate, regret: best_rate - learned_rate })
    }
}

/// One object under one algorithm.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct ComparedObject {
    pub algorithm: Algorithm,
    pub result: ObjectResult,
    pub oracle: Option<OracleGap>,
}

/// One algorithm over all objects.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct AlgorithmSummary {
    pub algorithm: Algorithm,
    pub objects: usize,
    pub prior: Count,
    pub training: Count,
    pub marginal: Count,
    /// Mean training picks per object.
    pub mean_training_picks: f64,
    pub marginal_rate: f64,
    /// Mean oracle regret of the learned grasps over the objects that have an oracle map.
    pub mean_oracle_regret: Option<f64>,
    pub oracle_objects: usize,
}

/// The comparison run: a summary per algorithm (in the order given) and every row.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Comparison {
    pub seed: u64,
    pub algorithms: Vec<AlgorithmSummary>,
    pub rows: Vec<ComparedObject>,
}

impl Comparison {
    /// Summarises `rows` per algorithm, in the order of `algorithms`.
    pub fn from_rows(seed: u64, algorithms: &[Algorithm], rows: Vec<ComparedObject>) -> Comparison {
        let summaries = algorithms
            .iter()
            .map(|&algorithm| {
                let mine: Vec<&ComparedObject> = rows.iter().filter(|r| r.algorithm == algorithm).collect();
                let sum = |f: fn(&ObjectResult) -> Count| {
                    mine.iter().map(|r| f(&r.result)).fold(Count::default(), |a, b| a + b)
                };
                let training = sum(|r| r.training);
                let marginal = sum(|r| r.marginal);
                let gaps: Vec<f64> = mine.iter().filter_map(|r| r.oracle.map(|g| g.regret)).collect();
                AlgorithmSummary {
                    algorithm,
                    objects: mine.len(),
                    prior: sum(|r| r.prior),
                    training,
                    marginal,
                    mean_training_picks: if mine.is_empty() {
                        0.0
                    } else {
                        f64::from(training.picks) / mine.len() as f64
                    },
                    marginal_rate: marginal.rate(),
                    mean_oracle_regret: (!gaps.is_empty()).then(|| gaps.iter().sum::<f64>() / gaps.len() as f64),
                    oracle_objects: gaps.len(),
                }
            })
            .collect();
        Comparison { seed, algorithms: summaries, rows }
    }
}
