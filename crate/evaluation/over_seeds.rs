//! Table 1 and the comparison over several seeds: each column's rate as a mean over seeds with a 95 %
//! confidence interval, so that one seed's luck is not read as a property of an algorithm.
//!
//! A seed fixes every random draw of a run (scans, servo noise, Thompson's samples), so the per-seed rates
//! are independent samples of the same protocol and Student's t interval over them applies.

use serde::{Deserialize, Serialize};
use statrs::distribution::{ContinuousCDF, StudentsT};

use super::agreement::{agreement, Agreement, ObjectOverSeeds};
use super::compare::Comparison;
use super::protocol::{Block, ObjectResult, Table1};
use crate::bandit::Algorithm;
use crate::trial::Count;

/// The mean of one quantity over seeds and its 95 % confidence interval.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
pub struct MeanInterval {
    /// How many seeds the mean is over.
    pub seeds: usize,
    /// The mean over the seeds.
    pub mean: f64,
    /// `[low, high]` = mean -+ t s / sqrt(n): s the sample standard deviation over the n seeds and t the
    /// 0.975 quantile of Student's t with n - 1 degrees of freedom. `None` (JSON `null`) for one seed. Not
    /// clipped to the quantity's range: with few seeds a rate's interval can reach past 0 or 1.
    pub ci95: Option<[f64; 2]>,
}

impl MeanInterval {
    /// The mean and interval of `values` (one per seed); `None` if there are none.
    pub fn of(values: &[f64]) -> Option<MeanInterval> {
        let n = values.len();
        if n == 0 {
            return None;
        }
        let mean = values.iter().sum::<f64>() / n as f64;
        let ci95 = (n >= 2).then(|| {
            let variance = values.iter().map(|v| (v - mean) * (v - mean)).sum::<f64>() / (n - 1) as f64;
            let half = t_quantile_975(n - 1) * (variance / n as f64).sqrt();
            [mean - half, mean + half]
        });
        Some(MeanInterval { seeds: n, mean, ci95 })
    }
}

/// The 0.975 quantile of Student's t with `freedom` >= 1 degrees of freedom (12.706 for 1, 1.96 in the limit).
pub fn t_quantile_975(freedom: usize) -> f64 {
    match StudentsT::new(0.0, 1.0, freedom as f64) {
        Ok(t) => t.inverse_cdf(0.975),
        // Only freedom = 0 is rejected, and callers pass n - 1 for n >= 2.
        Err(_) => f64::INFINITY,
    }
}

/// One of the paper's blocks over seeds. An object's block follows from its own counts on each seed (the
/// paper's rule, [`Block::classify`]), so the block's objects can differ from seed to seed.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
pub struct BlockOverSeeds {
    /// The block.
    pub block: Block,
    /// Objects in the block, over all seeds (0 on a seed where it has none).
    pub objects: MeanInterval,
    /// Rates pooled over the block's objects, over the seeds on which the block has objects; `None` if it
    /// is empty on every seed: the Prior column's rate.
    pub prior_rate: Option<MeanInterval>,
    /// The Training column's rate, pooled as `prior_rate`.
    pub training_rate: Option<MeanInterval>,
    /// The Marginal column's rate, pooled as `prior_rate`.
    pub marginal_rate: Option<MeanInterval>,
}

/// Table 1 over several seeds: the totals' rates and each block's, as means over seeds.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
pub struct Table1OverSeeds {
    /// The totals' Prior rate ([`Totals::prior_rate`](super::Totals::prior_rate)).
    pub prior_rate: MeanInterval,
    /// The totals' Training rate.
    pub training_rate: MeanInterval,
    /// The totals' Marginal rate.
    pub marginal_rate: MeanInterval,
    /// Training picks per object.
    pub training_picks: MeanInterval,
    /// The paper's three blocks, in its order.
    pub blocks: Vec<BlockOverSeeds>,
    /// Each object's mean row, in the paper's order.
    pub objects: Vec<ObjectOverSeeds>,
    /// How the objects agree with the paper's, one by one.
    pub agreement: Agreement,
}

/// Successes and picks of one column over some rows.
fn pooled(rows: &[&ObjectResult], column: fn(&ObjectResult) -> Count) -> Count {
    rows.iter().map(|r| column(r)).fold(Count::default(), |a, b| a + b)
}

impl Table1OverSeeds {
    /// The summary of one table per seed (the same objects and algorithm on each); `None` for no tables.
    pub fn new(tables: &[Table1]) -> Option<Table1OverSeeds> {
        let over = |f: &dyn Fn(&Table1) -> f64| MeanInterval::of(&tables.iter().map(f).collect::<Vec<_>>());
        let blocks = [Block::NoChange, Block::Improved, Block::LittleChange]
            .into_iter()
            .map(|block| {
                let rows: Vec<Vec<&ObjectResult>> =
                    tables.iter().map(|t| t.objects.iter().filter(|r| r.block == block).collect()).collect();
                let present: Vec<&Vec<&ObjectResult>> = rows.iter().filter(|r| !r.is_empty()).collect();
                let rate = |column: fn(&ObjectResult) -> Count| {
                    MeanInterval::of(&present.iter().map(|r| pooled(r, column).rate()).collect::<Vec<_>>())
                };
                Some(BlockOverSeeds {
                    block,
                    objects: MeanInterval::of(&rows.iter().map(|r| r.len() as f64).collect::<Vec<_>>())?,
                    prior_rate: rate(|r| r.prior),
                    training_rate: rate(|r| r.training),
                    marginal_rate: rate(|r| r.marginal),
                })
            })
            .collect::<Option<Vec<_>>>()?;
        let (objects, agreement) = agreement(tables)?;
        Some(Table1OverSeeds {
            prior_rate: over(&|t| t.totals.prior_rate)?,
            training_rate: over(&|t| t.totals.training_rate)?,
            marginal_rate: over(&|t| t.totals.marginal_rate)?,
            training_picks: over(&|t| {
                if t.objects.is_empty() {
                    0.0
                } else {
                    f64::from(t.totals.training.picks) / t.objects.len() as f64
                }
            })?,
            blocks,
            objects,
            agreement,
        })
    }
}

/// One algorithm of the comparison over seeds.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct AlgorithmOverSeeds {
    /// The learner.
    pub algorithm: Algorithm,
    /// Its Prior rate over all objects.
    pub prior_rate: MeanInterval,
    /// Its Training rate.
    pub training_rate: MeanInterval,
    /// Its mean training picks per object.
    pub mean_training_picks: MeanInterval,
    /// Its Marginal rate.
    pub marginal_rate: MeanInterval,
    /// Over the seeds on which some learned grasp has an oracle estimate; `None` without oracle maps.
    pub mean_oracle_regret: Option<MeanInterval>,
}

/// The comparison over several seeds, one entry per algorithm in the order of the runs.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct ComparisonOverSeeds {
    /// One entry per algorithm.
    pub algorithms: Vec<AlgorithmOverSeeds>,
}

impl ComparisonOverSeeds {
    /// The summary of one comparison per seed (the same algorithms, in the same order, on the same objects);
    /// `None` for no comparisons.
    pub fn new(runs: &[Comparison]) -> Option<ComparisonOverSeeds> {
        let first = runs.first()?;
        let algorithms = first
            .algorithms
            .iter()
            .map(|a| {
                let mine: Vec<_> =
                    runs.iter().filter_map(|c| c.algorithms.iter().find(|s| s.algorithm == a.algorithm)).collect();
                let over = |f: fn(&super::AlgorithmSummary) -> f64| {
                    MeanInterval::of(&mine.iter().map(|s| f(s)).collect::<Vec<_>>())
                };
                let regrets: Vec<f64> = mine.iter().filter_map(|s| s.mean_oracle_regret).collect();
                Some(AlgorithmOverSeeds {
                    algorithm: a.algorithm,
                    prior_rate: over(|s| s.prior.rate())?,
                    training_rate: over(|s| s.training.rate())?,
                    mean_training_picks: over(|s| s.mean_training_picks)?,
                    marginal_rate: over(|s| s.marginal_rate)?,
                    mean_oracle_regret: MeanInterval::of(&regrets),
                })
            })
            .collect::<Option<Vec<_>>>()?;
        Some(ComparisonOverSeeds { algorithms })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn t_quantiles_are_the_tables() {
        // Standard t tables (two-sided 95 %): 12.706, 4.303, 2.776, 2.262; the normal's 1.960 in the limit.
        for (freedom, t) in [(1, 12.706), (2, 4.303), (4, 2.776), (9, 2.262), (100_000, 1.960)] {
            assert!((t_quantile_975(freedom) - t).abs() < 5e-4, "{freedom}: {}", t_quantile_975(freedom));
        }
    }

    #[test]
    fn mean_interval_of_known_values() {
        assert_eq!(MeanInterval::of(&[]), None);
        assert_eq!(MeanInterval::of(&[0.4]), Some(MeanInterval { seeds: 1, mean: 0.4, ci95: None }));
        // Mean 0.5, s = 0.1 (values 0.4, 0.5, 0.6), half-width 4.303 * 0.1 / sqrt(3) = 0.2484.
        let m = MeanInterval::of(&[0.4, 0.5, 0.6]).unwrap();
        assert_eq!(m.seeds, 3);
        assert!((m.mean - 0.5).abs() < 1e-12);
        let [low, high] = m.ci95.unwrap();
        assert!((high - 0.5 - 0.2484).abs() < 1e-4 && (0.5 - low - 0.2484).abs() < 1e-4, "{low} {high}");
        // No spread, no width.
        assert_eq!(MeanInterval::of(&[0.7, 0.7]).unwrap().ci95, Some([0.7, 0.7]));
    }

    fn row(id: &str, block: Block, counts: [[u32; 2]; 3]) -> ObjectResult {
        ObjectResult {
            id: id.into(),
            name: id.into(),
            block,
            prior_arm: 0,
            decision: crate::bandit::Outcome { kind: crate::bandit::OutcomeKind::Budget, arm: 0 },
            prior: counts[0].into(),
            training: counts[1].into(),
            marginal: counts[2].into(),
            paper: None,
        }
    }

    #[test]
    fn table1_over_two_seeds() {
        let config = crate::session::SessionConfig::default();
        let seed_a = Table1::from_rows(
            &config,
            vec![
                row("x", Block::NoChange, [[8, 10], [3, 3], [8, 10]]),
                row("y", Block::Improved, [[2, 10], [5, 20], [6, 10]]),
            ],
        );
        let seed_b = Table1::from_rows(
            &config,
            vec![
                row("x", Block::LittleChange, [[5, 10], [4, 30], [5, 10]]),
                row("y", Block::Improved, [[0, 10], [3, 10], [4, 10]]),
            ],
        );
        let s = Table1OverSeeds::new(&[seed_a, seed_b]).unwrap();
        // Prior 10/20 and 5/20; Marginal 14/20 and 9/20; training picks per object 23/2 and 40/2.
        assert!((s.prior_rate.mean - 0.375).abs() < 1e-12);
        assert!((s.marginal_rate.mean - 0.575).abs() < 1e-12);
        assert!((s.training_picks.mean - 15.75).abs() < 1e-12);
        // s = 0.125 sqrt(2) over 2 seeds: half-width 12.706 * 0.125 = 1.588.
        let [low, high] = s.prior_rate.ci95.unwrap();
        assert!((high - low - 2.0 * 1.5883).abs() < 1e-3, "{low} {high}");
        let [no_change, improved, little] = &s.blocks[..] else { panic!("three blocks: {:?}", s.blocks) };
        assert_eq!(
            (no_change.block, improved.block, little.block),
            (Block::NoChange, Block::Improved, Block::LittleChange)
        );
        // x is in the top block on seed a only: its rate is over that one seed; the count over both.
        assert_eq!(no_change.objects.mean, 0.5);
        assert_eq!(no_change.prior_rate, Some(MeanInterval { seeds: 1, mean: 0.8, ci95: None }));
        assert_eq!(improved.objects.mean, 1.0);
        let improved_prior = improved.prior_rate.unwrap();
        assert_eq!(improved_prior.seeds, 2);
        assert!((improved_prior.mean - 0.1).abs() < 1e-12);
        assert_eq!(little.marginal_rate, Some(MeanInterval { seeds: 1, mean: 0.5, ci95: None }));
        assert_eq!(Table1OverSeeds::new(&[]), None);
    }
}
