//! `grasp-bandit oracle`: every arm's success rate from many simulated picks, in parallel over all cores;
//! one object into `--out FILE`, or several (all 30 by default) into `--out-dir DIR`, one map per object.

use std::ops::Range;
use std::path::{Path, PathBuf};

use grasp_bandit::grasp::GraspCell;
use grasp_bandit::objects::ObjectSpec;
use grasp_bandit::perception::PerceptionSettings;
use grasp_bandit::session::perceived_model;
use grasp_bandit::trial::oracle::{arms, estimate_arm, report, ArmEstimate, OracleReport};
use grasp_bandit::trial::TrialSettings;
use rayon::prelude::*;

use super::args::{object_by_id, ObjectsArg, SeedArg, TrialArg};
use super::error::CliError;
use super::output::{settings_json, Document, OutputFile, Provenance};
use super::progress;
use super::shard::{self, Merged, ShardArgs};

#[derive(clap::Args)]
#[command(group = clap::ArgGroup::new("output").required(true).args(["out", "out_dir"]))]
pub struct Args {
    /// Object id (see `grasp-bandit objects`), written to `--out`.
    #[arg(long, value_name = "ID", requires = "out", conflicts_with_all = ["objects", "out_dir"])]
    object: Option<String>,
    #[command(flatten)]
    objects: ObjectsArg,
    /// Trials per arm.
    #[arg(long, value_name = "N")]
    trials_per_arm: usize,
    #[command(flatten)]
    seed: SeedArg,
    /// Output JSON file of `--object` (docs/cli.md, `oracle`); checked before the picks start.
    #[arg(long, value_name = "FILE", requires = "object", conflicts_with = "objects")]
    out: Option<PathBuf>,
    /// Folder for one map per object of `--objects` (all 30 by default), `<id>.json`; each file is written
    /// as soon as its object is done, and every path is checked before the picks start.
    #[arg(long, value_name = "DIR")]
    out_dir: Option<PathBuf>,
    /// All 1764 arms instead of the inner cells 3..=17.
    #[arg(long)]
    all_cells: bool,
    #[command(flatten)]
    trial: TrialArg,
    #[command(flatten)]
    shard: ShardArgs,
}

pub fn run(args: Args) -> Result<(), CliError> {
    let plan = Plan::new(&args)?;
    if let (Some(shard), Some(part)) = (args.shard.shard, &args.shard.part) {
        let bar = progress::bar(shard.items(plan.items()).len(), "arms");
        let done = shard::run_part(shard, part, plan.items(), |range| plan.estimate(&args, range, || bar.inc(1)));
        bar.finish_and_clear();
        return done;
    }
    let files = open_outputs(&args, &plan.objects)?;
    let arguments = shard::this_run_arguments();
    let bar = progress::bar(plan.items(), "arms");
    for (o, file) in files.into_iter().enumerate() {
        let estimates = plan.estimate(&args, plan.object_items(o), || bar.inc(1))?;
        bar.suspend(|| write_map(&args, &arguments, &plan.objects[o], &plan.settings, estimates, file))?;
    }
    bar.finish_and_clear();
    Ok(())
}

/// Writes the maps of a run split with `--shard` from its merged parts: what the whole run writes.
pub fn finish_merged(args: Args, merged: Merged<ArmEstimate>) -> Result<(), CliError> {
    let plan = Plan::new(&args)?;
    if merged.values.len() != plan.items() {
        return Err(CliError::input(format!(
            "the parts hold {} arms, the run has {}",
            merged.values.len(),
            plan.items()
        )));
    }
    let files = open_outputs(&args, &plan.objects)?;
    for ((o, file), estimates) in files.into_iter().enumerate().zip(merged.values.chunks(plan.grasps.len())) {
        write_map(&args, &merged.arguments, &plan.objects[o], &plan.settings, estimates.to_vec(), file)?;
    }
    Ok(())
}

/// A run's work: every arm of `grasps` on every object, object by object; item `i` is arm
/// `grasps[i % grasps.len()]` of object `i / grasps.len()`.
struct Plan {
    objects: Vec<ObjectSpec>,
    grasps: Vec<GraspCell>,
    settings: TrialSettings,
}

impl Plan {
    fn new(args: &Args) -> Result<Plan, CliError> {
        let objects = match &args.object {
            Some(id) => vec![object_by_id(id)?],
            None => args.objects.select()?,
        };
        if args.trials_per_arm == 0 {
            return Err(CliError::input("--trials-per-arm must be at least 1"));
        }
        Ok(Plan { objects, grasps: arms(!args.all_cells), settings: args.trial.settings()? })
    }

    fn items(&self) -> usize {
        self.objects.len() * self.grasps.len()
    }

    /// The items of object `o`.
    fn object_items(&self, o: usize) -> Range<usize> {
        o * self.grasps.len()..(o + 1) * self.grasps.len()
    }

    /// The estimates of the items `range`, in order, on all cores, each at the height the scan of a
    /// session with the run's seed gives its cell: the map is that session's ground truth.
    fn estimate(&self, args: &Args, range: Range<usize>, done: impl Fn() + Sync) -> Result<Vec<ArmEstimate>, CliError> {
        let g = self.grasps.len();
        let seed = args.seed.seed;
        let models = (range.start / g..range.end.div_ceil(g))
            .map(|o| Ok((o, perceived_model(&self.objects[o], seed)?)))
            .collect::<Result<Vec<_>, CliError>>()?;
        range
            .into_par_iter()
            .map(|i| {
                let (o, grasp) = (i / g, self.grasps[i % g]);
                let model = &models.iter().find(|(m, _)| *m == o).expect("a model for every object of the range").1;
                let object = &self.objects[o];
                let e = estimate_arm(
                    object,
                    grasp,
                    model.height_m(grasp.ix, grasp.iy),
                    &self.settings,
                    seed,
                    args.trials_per_arm,
                );
                done();
                Ok(e?)
            })
            .collect()
    }
}

/// The file of every object's map, opened (so checked) before the picks start.
fn open_outputs(args: &Args, objects: &[ObjectSpec]) -> Result<Vec<OutputFile>, CliError> {
    let paths: Vec<PathBuf> = match (&args.out, &args.out_dir) {
        (Some(out), _) => vec![out.clone()],
        (None, Some(dir)) => {
            std::fs::create_dir_all(dir).map_err(|e| CliError::cannot_write(dir, e))?;
            objects.iter().map(|o| map_path(dir, o)).collect()
        }
        // clap's group makes one of them required.
        (None, None) => return Err(CliError::input("give --out FILE or --out-dir DIR")),
    };
    paths.iter().map(|p| OutputFile::open(p)).collect()
}

/// Writes one object's map, made by the run with the command line `arguments`, and its summary line.
fn write_map(
    args: &Args,
    arguments: &[String],
    object: &ObjectSpec,
    settings: &TrialSettings,
    estimates: Vec<ArmEstimate>,
    file: OutputFile,
) -> Result<(), CliError> {
    let map = report(object, args.trials_per_arm, args.seed.seed, estimates);
    let provenance = Provenance::of_run(
        "oracle",
        arguments.to_vec(),
        vec![args.seed.seed],
        None,
        map_settings(args, object, settings)?,
    );
    let path = file.path().to_owned();
    file.write(&Document::new(provenance, &map).compact()?)?;
    summary(&map, &path);
    Ok(())
}

/// `DIR/<id>.json`.
fn map_path(dir: &Path, object: &ObjectSpec) -> PathBuf {
    dir.join(format!("{}.json", object.id))
}

/// What decides a map besides the seed: the physics (every trial setting) and the scan's settings, so that
/// a stale map can be told from the current physics (`tests/oracle_maps.rs`).
fn map_settings(args: &Args, object: &ObjectSpec, trial: &TrialSettings) -> Result<serde_json::Value, CliError> {
    Ok(serde_json::json!({
        "object": object.id,
        "trials_per_arm": args.trials_per_arm,
        "all_cells": args.all_cells,
        "trial": settings_json(trial)?,
        "perception": settings_json(&PerceptionSettings::default())?,
    }))
}

/// One line per map: its best arm and where it went.
#[expect(
    clippy::print_stderr,
    reason = "progress goes to stderr, between the progress bar's redraws; stdout stays empty"
)]
fn summary(map: &OracleReport, path: &Path) {
    let best = map.arms.iter().max_by(|a, b| a.rate.total_cmp(&b.rate).then(b.arm.cmp(&a.arm)));
    let good = map.arms.iter().filter(|a| a.rate >= 0.7).count();
    if let Some(b) = best {
        eprintln!(
            "{}: {} arms x {} trials; best arm {} (cell {}, {}, o {}) at {:.2}; {} arms at 0.7 or more; written to {}",
            map.object,
            map.arms.len(),
            map.trials_per_arm,
            b.arm,
            b.ix,
            b.iy,
            b.orientation,
            b.rate,
            good,
            path.display()
        );
    }
}
