//! `grasp-bandit oracle`: every arm's success rate from many simulated picks, in parallel over all cores;
//! one object into `--out FILE`, or several (all 30 by default) into `--out-dir DIR`, one map per object.

use std::path::{Path, PathBuf};

use grasp_bandit::objects::ObjectSpec;
use grasp_bandit::perception::PerceptionSettings;
use grasp_bandit::session::perceived_model;
use grasp_bandit::trial::oracle::{arms, estimate_arm, report, OracleReport};
use grasp_bandit::trial::TrialSettings;
use rayon::prelude::*;

use super::args::{object_by_id, ObjectsArg, SeedArg, TrialArg};
use super::error::CliError;
use super::output::{settings_json, Document, OutputFile, Provenance};
use super::progress;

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
}

pub fn run(args: Args) -> Result<(), CliError> {
    let objects = match &args.object {
        Some(id) => vec![object_by_id(id)?],
        None => args.objects.select()?,
    };
    if args.trials_per_arm == 0 {
        return Err(CliError::input("--trials-per-arm must be at least 1"));
    }
    let paths: Vec<PathBuf> = match (&args.out, &args.out_dir) {
        (Some(out), _) => vec![out.clone()],
        (None, Some(dir)) => {
            std::fs::create_dir_all(dir).map_err(|e| CliError::cannot_write(dir, e))?;
            objects.iter().map(|o| map_path(dir, o)).collect()
        }
        // clap's group makes one of them required.
        (None, None) => return Err(CliError::input("give --out FILE or --out-dir DIR")),
    };
    let files = paths.iter().map(|p| OutputFile::open(p)).collect::<Result<Vec<_>, _>>()?;
    let settings = args.trial.settings()?;
    let grasps = arms(!args.all_cells);
    let bar = progress::bar(objects.len() * grasps.len(), "arms");
    for (object, file) in objects.iter().zip(files) {
        let map = estimate_map(object, &grasps, &settings, args.seed.seed, args.trials_per_arm, || bar.inc(1))?;
        let provenance = Provenance::new("oracle", vec![args.seed.seed], None, map_settings(&args, object, &settings)?);
        let path = file.path().to_owned();
        file.write(&Document::new(provenance, &map).compact()?)?;
        bar.suspend(|| summary(&map, &path));
    }
    bar.finish_and_clear();
    Ok(())
}

/// `DIR/<id>.json`.
fn map_path(dir: &Path, object: &ObjectSpec) -> PathBuf {
    dir.join(format!("{}.json", object.id))
}

/// Every arm of `grasps` on all cores, at the heights of the scan a session with `seed` makes: the map is
/// that session's ground truth.
fn estimate_map(
    object: &ObjectSpec,
    grasps: &[grasp_bandit::grasp::GraspCell],
    settings: &TrialSettings,
    seed: u64,
    trials_per_arm: usize,
    done: impl Fn() + Sync,
) -> Result<OracleReport, CliError> {
    let model = perceived_model(object, seed)?;
    let estimates = grasps
        .par_iter()
        .map(|g| {
            let e = estimate_arm(object, *g, model.height_m(g.ix, g.iy), settings, seed, trials_per_arm);
            done();
            e
        })
        .collect::<Result<Vec<_>, _>>()?;
    Ok(report(object, trials_per_arm, seed, estimates))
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
