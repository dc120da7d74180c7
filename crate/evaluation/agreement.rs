//! How closely the simulated Table 1 follows the paper's, object by object, over several seeds: each object's
//! mean row beside the paper's, and four counts that say whether the simulated robot is the paper's robot
//! object by object, not only in its totals.
//!
//! The counts are measured, never used to tune the simulation: an object's figures come from
//! docs/objects.md, chosen before its row was seen.

use serde::{Deserialize, Serialize};

use super::over_seeds::MeanInterval;
use super::paper::{paper_row, PaperRow, PAPER_TABLE1};
use super::protocol::{Block, ObjectResult, PaperCounts, Table1, CHECK_PICKS};
use crate::trial::Count;

/// How far an object's Marginal rate may lie from the paper's to count as agreeing (3 of 10 picks).
pub const MARGINAL_TOLERANCE: f64 = 0.3;

impl PaperRow {
    /// The paper's block of this row, by the paper's own rule: the top block kept its first grasp (training
    /// 3/3, one round of 10 picks reported as both Prior and Marginal); the others by the change from Prior
    /// to Marginal. It gives the paper's 9, 12 and 9 objects (a test checks).
    pub fn block(&self) -> Block {
        let kept_first_grasp = self.training == Count { successes: 3, picks: 3 } && self.prior == self.marginal;
        Block::classify(kept_first_grasp, self.prior, self.marginal)
    }
}

/// Whether a check count is all or nothing (0/10 or 10/10): one pick tells all about such an arm.
pub fn all_or_nothing(c: Count) -> bool {
    c.picks > 0 && (c.successes == 0 || c.successes == c.picks)
}

/// One object over seeds: its mean rates and its block on every seed, the paper's row beside them.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
pub struct ObjectOverSeeds {
    /// The catalog id.
    pub id: String,
    /// The paper's name of the object.
    pub name: String,
    /// Its simulated block on each seed, in the order of the seeds.
    pub blocks: Vec<Block>,
    /// Prior rate (of 10 picks), mean over seeds.
    pub prior_rate: MeanInterval,
    /// Training rate, mean over seeds of each seed's successes / picks.
    pub training_rate: MeanInterval,
    /// Training picks, mean over seeds.
    pub training_picks: MeanInterval,
    /// Marginal rate (of 10 picks), mean over seeds.
    pub marginal_rate: MeanInterval,
    /// The paper's counts, if the paper lists the object.
    pub paper: Option<PaperCounts>,
    /// The paper's block of the object.
    pub paper_block: Option<Block>,
}

/// Four counts of how the simulated objects agree with the paper's, each per seed with its mean over seeds.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
pub struct Agreement {
    /// Objects the paper lists (those the counts are over).
    pub objects: usize,
    /// Objects whose simulated block is the paper's block.
    pub in_papers_block: MeanInterval,
    /// Objects whose Marginal rate is within [`MARGINAL_TOLERANCE`] of the paper's.
    pub marginal_within_tolerance: MeanInterval,
    /// Objects whose Prior is neither 0/10 nor 10/10 (outcomes that scatter, as a real robot's do).
    pub prior_neither_none_nor_all: MeanInterval,
    /// The same count on the paper's robot, over the same objects (21 of all 30).
    pub paper_prior_neither_none_nor_all: usize,
    /// Ids of the objects at Marginal 0/10 on at least one seed (the paper's robot has none).
    pub marginal_zero_on_some_seed: Vec<String>,
}

/// The rows of `t` that the paper lists, each with the paper's row.
fn listed(t: &Table1) -> Vec<(&ObjectResult, &'static PaperRow)> {
    t.objects.iter().filter_map(|r| paper_row(&r.name).map(|p| (r, p))).collect()
}

/// Per object (the paper's order, then objects the paper does not list) and the agreement counts, from one
/// table per seed of the same objects. `None` for no tables.
pub fn agreement(tables: &[Table1]) -> Option<(Vec<ObjectOverSeeds>, Agreement)> {
    let first = tables.first()?;
    let mut ids: Vec<&ObjectResult> = first.objects.iter().collect();
    let paper_index = |r: &ObjectResult| PAPER_TABLE1.iter().position(|p| p.name == r.name).unwrap_or(usize::MAX);
    ids.sort_by_key(|r| paper_index(r));
    let rows_of = |id: &str| -> Vec<&ObjectResult> {
        tables.iter().filter_map(|t| t.objects.iter().find(|r| r.id == id)).collect()
    };
    let objects = ids
        .iter()
        .map(|o| {
            let rows = rows_of(&o.id);
            let over =
                |f: &dyn Fn(&ObjectResult) -> f64| MeanInterval::of(&rows.iter().map(|r| f(r)).collect::<Vec<_>>());
            Some(ObjectOverSeeds {
                id: o.id.clone(),
                name: o.name.clone(),
                blocks: rows.iter().map(|r| r.block).collect(),
                prior_rate: over(&|r| r.prior.rate())?,
                training_rate: over(&|r| r.training.rate())?,
                training_picks: over(&|r| f64::from(r.training.picks))?,
                marginal_rate: over(&|r| r.marginal.rate())?,
                paper: o.paper,
                paper_block: paper_row(&o.name).map(PaperRow::block),
            })
        })
        .collect::<Option<Vec<_>>>()?;

    let per_seed = |keep: &dyn Fn(&ObjectResult, &PaperRow) -> bool| {
        MeanInterval::of(
            &tables.iter().map(|t| listed(t).iter().filter(|(r, p)| keep(r, p)).count() as f64).collect::<Vec<_>>(),
        )
    };
    let agreement = Agreement {
        objects: listed(first).len(),
        in_papers_block: per_seed(&|r, p| r.block == p.block())?,
        marginal_within_tolerance: per_seed(&|r, p| {
            // Counts of 10 picks: compare successes, so that 0.3 is exactly 3 picks and no float edge decides.
            r.marginal.picks == CHECK_PICKS
                && r.marginal.successes.abs_diff(p.marginal.successes) as f64
                    <= MARGINAL_TOLERANCE * f64::from(CHECK_PICKS)
        })?,
        prior_neither_none_nor_all: per_seed(&|r, _| !all_or_nothing(r.prior))?,
        paper_prior_neither_none_nor_all: listed(first).iter().filter(|(_, p)| !all_or_nothing(p.prior)).count(),
        marginal_zero_on_some_seed: objects
            .iter()
            .filter(|o| rows_of(&o.id).iter().any(|r| r.marginal.successes == 0))
            .map(|o| o.id.clone())
            .collect(),
    };
    Some((objects, agreement))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::bandit::{Outcome, OutcomeKind};

    #[test]
    fn the_papers_blocks_are_its_table() {
        let count = |b: Block| PAPER_TABLE1.iter().filter(|p| p.block() == b).count();
        assert_eq!((count(Block::NoChange), count(Block::Improved), count(Block::LittleChange)), (9, 12, 9));
        let block_of = |name: &str| paper_row(name).map(PaperRow::block);
        // Δ = 2 is the middle block; Δ = 1 and a drop (the dragon) the bottom one.
        assert_eq!(block_of("Blue Salt Shaker"), Some(Block::Improved));
        assert_eq!(block_of("Syringe"), Some(Block::LittleChange));
        assert_eq!(block_of("Dragon"), Some(Block::LittleChange));
    }

    #[test]
    fn the_paper_has_21_priors_that_scatter() {
        // 9 of its 30 Prior counts are 0/10 or 10/10 (Brush, Red Bowl, Shoe, Whiteout; Bottle Top, Garlic
        // Press, Gyro Bowl, Sippy Cup, Triangle Block).
        assert_eq!(PAPER_TABLE1.iter().filter(|p| !all_or_nothing(p.prior)).count(), 21);
    }

    fn row(name: &str, block: Block, prior: u32, marginal: u32) -> ObjectResult {
        let id = name.to_lowercase().replace(' ', "-");
        ObjectResult {
            id,
            name: name.to_owned(),
            block,
            prior_arm: 0,
            decision: Outcome { kind: OutcomeKind::Accepted, arm: 0 },
            prior: Count { successes: prior, picks: 10 },
            training: Count { successes: 3, picks: 5 },
            marginal: Count { successes: marginal, picks: 10 },
            paper: None,
        }
    }

    fn table(seed: u64, objects: Vec<ObjectResult>) -> Table1 {
        Table1 { algorithm: "pcb".into(), seed, objects, totals: Default::default() }
    }

    #[test]
    fn counts_per_seed_and_their_mean() {
        // Brush: paper top block, Marginal 10/10. Ruler: paper bottom block, Prior 6/10, Marginal 7/10.
        let a = table(1, vec![row("Brush", Block::NoChange, 10, 10), row("Ruler", Block::LittleChange, 0, 0)]);
        let b = table(2, vec![row("Ruler", Block::Improved, 5, 8), row("Brush", Block::LittleChange, 7, 6)]);
        let (objects, s) = agreement(&[a, b]).unwrap();
        assert_eq!(objects.iter().map(|o| o.name.as_str()).collect::<Vec<_>>(), ["Brush", "Ruler"], "paper order");
        assert_eq!(objects[1].blocks, [Block::LittleChange, Block::Improved]);
        assert_eq!(objects[1].paper_block, Some(Block::LittleChange));
        assert!((objects[1].marginal_rate.mean - 0.4).abs() < 1e-12);
        assert_eq!(s.objects, 2);
        // Seed 1: both in the paper's block; seed 2: neither.
        assert_eq!(s.in_papers_block.mean, 1.0);
        // Seed 1: the brush (10 vs 10) agrees, the ruler (0 vs 7) does not; seed 2: the ruler (8 vs 7) and
        // the brush (6 vs 10) is 4 off.
        assert_eq!(s.marginal_within_tolerance.mean, 1.0);
        // Priors strictly between 0 and 10: seed 1 none, seed 2 both.
        assert_eq!(s.prior_neither_none_nor_all.mean, 1.0);
        assert_eq!(s.marginal_zero_on_some_seed, ["ruler"]);
    }
}
