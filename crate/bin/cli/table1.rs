//! `grasp-bandit table1`: the paper's robotic evaluation (Table 1) on the 30 simulated objects, every
//! (seed, object) in parallel, with the paper's numbers beside the simulated ones and, over several seeds,
//! every rate as a mean with its 95 % interval.

use std::ops::Range;
use std::path::PathBuf;

use grasp_bandit::bandit::{Algorithm, Params};
use grasp_bandit::evaluation::{
    evaluate_object, Block, ObjectResult, PaperCounts, Table1, Table1OverSeeds, MARGINAL_TOLERANCE,
};
use grasp_bandit::objects::ObjectSpec;
use grasp_bandit::session::SessionConfig;
use grasp_bandit::trial::{Count, TrialSettings};
use rayon::prelude::*;
use serde::Serialize;

use super::args::{algorithm_parser, Format, ObjectsArg, ParamsArgs, SeedsArg, TrialArg};
use super::error::CliError;
use super::output::{csv_of_rows, mean_interval, print, settings_json, with_seed, Document, OutputFile, Provenance};
use super::progress;
use super::shard::{self, Merged, ShardArgs};

#[derive(clap::Args)]
pub struct Args {
    #[command(flatten)]
    seeds: SeedsArg,
    /// The learning algorithm of the Training column.
    #[arg(long, default_value_t = Algorithm::Pcb, value_parser = algorithm_parser())]
    algorithm: Algorithm,
    #[command(flatten)]
    objects: ObjectsArg,
    /// Also write the JSON document to this file; checked before the picks start.
    #[arg(long, value_name = "FILE")]
    out: Option<PathBuf>,
    /// Print JSON instead of the table (the same as `--format json`).
    #[arg(long)]
    json: bool,
    /// How to print: the table, the JSON document, or CSV with one row per (seed, object).
    #[arg(long, value_enum, default_value_t = Format::Table, conflicts_with = "json")]
    format: Format,
    #[command(flatten)]
    trial: TrialArg,
    #[command(flatten)]
    params: ParamsArgs,
    #[command(flatten)]
    shard: ShardArgs,
}

/// The JSON body (docs/cli.md, `table1`). The top-level Table 1 fields are the first seed's, which makes a
/// one-seed document the plain Table 1; `runs` holds every seed's table.
#[derive(Serialize)]
struct Table1Runs<'a> {
    #[serde(flatten)]
    first: &'a Table1,
    runs: &'a [Table1],
    over_seeds: &'a Table1OverSeeds,
}

pub fn run(args: Args) -> Result<(), CliError> {
    let plan = Plan::new(&args)?;
    if let (Some(shard), Some(part)) = (args.shard.shard, &args.shard.part) {
        return shard::run_part(shard, part, plan.jobs().len(), |range| plan.evaluate(range));
    }
    let out = OutputFile::open_optional(args.out.as_deref())?;
    let rows = plan.evaluate(0..plan.jobs().len())?;
    finish(&args, &plan, shard::this_run_arguments(), rows, out)
}

/// Prints and writes what the whole run of a table1 split with `--shard` does, from its merged parts.
pub fn finish_merged(args: Args, merged: Merged<ObjectResult>) -> Result<(), CliError> {
    let plan = Plan::new(&args)?;
    if merged.values.len() != plan.jobs().len() {
        let (got, want) = (merged.values.len(), plan.jobs().len());
        return Err(CliError::input(format!("the parts hold {got} object runs, the run has {want}")));
    }
    let out = OutputFile::open_optional(args.out.as_deref())?;
    finish(&args, &plan, merged.arguments, merged.values, out)
}

/// A run's work: one session config per seed, and every (seed, object) pair, seed by seed.
struct Plan {
    params: Params,
    trial: TrialSettings,
    seeds: Vec<u64>,
    chosen: Vec<ObjectSpec>,
    configs: Vec<SessionConfig>,
}

impl Plan {
    fn new(args: &Args) -> Result<Plan, CliError> {
        let params = args.params.params()?;
        let trial = args.trial.settings()?;
        let seeds = args.seeds.seeds();
        let chosen = args.objects.select()?;
        let configs = seeds
            .iter()
            .map(|&seed| SessionConfig { algorithm: args.algorithm, seed, params, trial, ..SessionConfig::default() })
            .collect();
        Ok(Plan { params, trial, seeds, chosen, configs })
    }

    /// The (config, object) pairs, seed by seed.
    fn jobs(&self) -> Vec<(&SessionConfig, usize)> {
        self.configs.iter().flat_map(|c| (0..self.chosen.len()).map(move |o| (c, o))).collect()
    }

    /// The rows of the jobs `range`, in order, on all cores. Each row depends only on (object, config),
    /// so the parallel run equals the library's sequential `evaluation::table1` seed by seed.
    fn evaluate(&self, range: Range<usize>) -> Result<Vec<ObjectResult>, CliError> {
        let jobs = &self.jobs()[range];
        let bar = progress::bar(jobs.len(), "object runs");
        let rows = jobs
            .par_iter()
            .map(|&(config, o)| {
                let row = evaluate_object(&self.chosen[o], config);
                bar.inc(1);
                row
            })
            .collect::<Result<Vec<_>, _>>()?;
        bar.finish_and_clear();
        Ok(rows)
    }
}

/// The tables from every job's row, printed and written as the run with the command line `arguments`.
fn finish(
    args: &Args,
    plan: &Plan,
    arguments: Vec<String>,
    rows: Vec<ObjectResult>,
    out: Option<OutputFile>,
) -> Result<(), CliError> {
    let mut rows = rows.into_iter();
    let n = plan.chosen.len();
    let tables: Vec<Table1> =
        plan.configs.iter().map(|c| Table1::from_rows(c, rows.by_ref().take(n).collect())).collect();
    let over_seeds = Table1OverSeeds::new(&tables).ok_or_else(|| CliError::input("no seeds to run"))?;

    let settings = serde_json::json!({
        "algorithm": args.algorithm,
        "objects": plan.chosen.iter().map(|o| o.id.as_str()).collect::<Vec<_>>(),
        "trial": settings_json(&plan.trial)?,
    });
    let produced_by = Provenance::of_run("table1", arguments, plan.seeds.clone(), Some(plan.params), settings);
    let body = Table1Runs { first: &tables[0], runs: &tables, over_seeds: &over_seeds };
    let json = Document::new(produced_by, &body).pretty()?;
    if let Some(out) = out {
        out.write(&json)?;
    }
    let format = if args.json { Format::Json } else { args.format };
    if format == Format::Json {
        print(&json)
    } else if format == Format::Csv {
        let rows = tables
            .iter()
            .flat_map(|t| t.objects.iter().map(move |o| Ok(with_seed(t.seed, settings_json(o)?))))
            .collect::<Result<Vec<_>, serde_json::Error>>()?;
        print(&csv_of_rows(&rows)?)
    } else if tables.len() == 1 {
        print(&one_seed(&tables[0]))
    } else {
        print(&over_seeds_table(&tables, &over_seeds))
    }
}

fn fraction(c: Count) -> String {
    format!("{}/{}", c.successes, c.picks)
}

/// One seed: every object's row, the totals and their rates, the paper's beside them.
fn one_seed(table: &Table1) -> String {
    let mut lines = vec![
        format!("Table 1, simulated ({}, seed {}); the paper's Baxter beside it", table.algorithm, table.seed),
        format!(
            "{:<20} {:>7} {:>8} {:>8}   {:>7} {:>8} {:>8}  {}",
            "object", "Prior", "Training", "Marginal", "paper P", "paper T", "paper M", "decision"
        ),
    ];
    let mut block = None;
    for r in &table.objects {
        if block != Some(r.block) {
            block = Some(r.block);
            lines.push(r.block.heading().to_owned());
        }
        let paper = |f: fn(&PaperCounts) -> Count| r.paper.as_ref().map_or("-".to_owned(), |p| fraction(f(p)));
        lines.push(format!(
            "{:<20} {:>7} {:>8} {:>8}   {:>7} {:>8} {:>8}  {} arm {}",
            r.name,
            fraction(r.prior),
            fraction(r.training),
            fraction(r.marginal),
            paper(|p| p.prior),
            paper(|p| p.training),
            paper(|p| p.marginal),
            r.decision.kind.name(),
            r.decision.arm
        ));
    }
    let t = &table.totals;
    lines.push(format!(
        "{:<20} {:>7} {:>8} {:>8}   {:>7} {:>8} {:>8}",
        "Total",
        fraction(t.prior),
        fraction(t.training),
        fraction(t.marginal),
        fraction(t.paper_prior),
        fraction(t.paper_training),
        fraction(t.paper_marginal)
    ));
    lines.push(format!(
        "{:<20} {:>7.2} {:>8.2} {:>8.2}   {:>7.2} {:>8.2} {:>8.2}",
        "Rate",
        t.prior_rate,
        t.training_rate,
        t.marginal_rate,
        t.paper_prior.rate(),
        t.paper_training.rate(),
        t.paper_marginal.rate()
    ));
    lines.join("\n")
}

/// Several seeds: per block and in total, the mean rate over seeds with its 95 % interval; then each
/// seed's total rates.
fn over_seeds_table(tables: &[Table1], s: &Table1OverSeeds) -> String {
    let seeds: Vec<String> = tables.iter().map(|t| t.seed.to_string()).collect();
    let mut lines = vec![
        format!(
            "Table 1, simulated ({}, {} seeds: {}): mean rate over seeds [95 % interval]",
            tables[0].algorithm,
            tables.len(),
            seeds.join(" ")
        ),
        format!("{:<24} {:>12} {:>20} {:>20} {:>20}", "block", "objects", "Prior", "Training", "Marginal"),
    ];
    for b in &s.blocks {
        lines.push(format!(
            "{:<24} {:>12} {:>20} {:>20} {:>20}",
            b.block.heading(),
            mean_interval(Some(&b.objects), 1),
            mean_interval(b.prior_rate.as_ref(), 2),
            mean_interval(b.training_rate.as_ref(), 2),
            mean_interval(b.marginal_rate.as_ref(), 2)
        ));
    }
    lines.push(format!(
        "{:<24} {:>12} {:>20} {:>20} {:>20}",
        "Total",
        tables[0].objects.len(),
        mean_interval(Some(&s.prior_rate), 2),
        mean_interval(Some(&s.training_rate), 2),
        mean_interval(Some(&s.marginal_rate), 2)
    ));
    let paper = &tables[0].totals;
    lines.push(format!(
        "{:<24} {:>12} {:>20.2} {:>20.2} {:>20.2}",
        "the paper's Baxter",
        "",
        paper.paper_prior.rate(),
        paper.paper_training.rate(),
        paper.paper_marginal.rate()
    ));
    lines.push(format!("training picks per object: {}", mean_interval(Some(&s.training_picks), 1)));
    lines.push("per seed (Prior, Training, Marginal rates):".to_owned());
    for t in tables {
        let r = &t.totals;
        lines.push(format!("  seed {:>4}: {:.2} {:.2} {:.2}", t.seed, r.prior_rate, r.training_rate, r.marginal_rate));
    }
    lines.push(String::new());
    lines.extend(per_object(s));
    lines.push(String::new());
    lines.extend(agreement(s));
    lines.join("\n")
}

/// A block in one letter, for the per-object table's list of blocks over seeds.
fn block_letter(b: Block) -> char {
    match b {
        Block::NoChange => 'N',
        Block::Improved => 'I',
        Block::LittleChange => 'L',
    }
}

/// Every object's mean row over seeds beside the paper's, with its block on each seed.
fn per_object(s: &Table1OverSeeds) -> Vec<String> {
    let mut lines = vec![
        "per object, mean rate over seeds; blocks per seed (N: Delta = 0, training = 3; I: Delta >= 2; L: Delta <= 1)"
            .to_owned(),
        format!(
            "{:<20} {:>6} {:>8} {:>6} {:>8}   {:>7} {:>8} {:>8}  {}",
            "object", "Prior", "Training", "picks", "Marginal", "paper P", "paper T", "paper M", "blocks (paper's)"
        ),
    ];
    for o in &s.objects {
        let paper = |f: fn(&PaperCounts) -> Count| o.paper.as_ref().map_or("-".to_owned(), |p| fraction(f(p)));
        let blocks: String = o.blocks.iter().map(|&b| block_letter(b)).collect();
        let paper_block = o.paper_block.map_or('-', block_letter);
        lines.push(format!(
            "{:<20} {:>6.2} {:>8.2} {:>6.1} {:>8.2}   {:>7} {:>8} {:>8}  {blocks} ({paper_block})",
            o.name,
            o.prior_rate.mean,
            o.training_rate.mean,
            o.training_picks.mean,
            o.marginal_rate.mean,
            paper(|p| p.prior),
            paper(|p| p.training),
            paper(|p| p.marginal),
        ));
    }
    lines
}

/// The four agreement counts, per seed as a mean over seeds.
fn agreement(s: &Table1OverSeeds) -> Vec<String> {
    let a = &s.agreement;
    let n = a.objects;
    let zero = if a.marginal_zero_on_some_seed.is_empty() {
        "none".to_owned()
    } else {
        a.marginal_zero_on_some_seed.join(", ")
    };
    vec![
        format!("agreement with the paper, over the {n} objects it lists (objects per seed, mean [95 % interval]):"),
        format!("  in the paper's block:                  {} of {n}", mean_interval(Some(&a.in_papers_block), 1)),
        format!(
            "  Marginal within {MARGINAL_TOLERANCE} of the paper's:    {} of {n}",
            mean_interval(Some(&a.marginal_within_tolerance), 1)
        ),
        format!(
            "  Prior neither 0/10 nor 10/10:          {} of {n} (the paper's robot: {})",
            mean_interval(Some(&a.prior_neither_none_nor_all), 1),
            a.paper_prior_neither_none_nor_all
        ),
        format!(
            "  at Marginal 0/10 on some seed:         {} ({zero}; the paper's robot: none)",
            a.marginal_zero_on_some_seed.len()
        ),
    ]
}
