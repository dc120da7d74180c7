//! `grasp-bandit oracle`: every arm's success rate from many simulated picks, in parallel over all cores.

use std::sync::atomic::{AtomicUsize, Ordering};

use grasp_bandit::objects::by_id;
use grasp_bandit::session::perceived_model;
use grasp_bandit::trial::oracle::{arms, estimate_arm, report};
use grasp_bandit::trial::TrialSettings;
use indicatif::{ProgressBar, ProgressStyle};
use rayon::prelude::*;

use crate::CliError;

#[derive(clap::Args)]
pub struct Args {
    /// Object id (kebab-case paper name, e.g. `ruler`).
    #[arg(long)]
    object: String,
    /// Trials per arm.
    #[arg(long)]
    trials_per_arm: usize,
    /// Run seed; trial i of arm a uses `derive_seed(seed, a, i)`.
    #[arg(long)]
    seed: u64,
    /// Output JSON file: `{"object", "trials_per_arm", "seed", "rates": {"arm": rate}, "arms": [...]}`.
    #[arg(long)]
    out: std::path::PathBuf,
    /// All 1764 arms instead of the inner cells 3..=17.
    #[arg(long)]
    all_cells: bool,
}

pub fn run(args: Args) -> Result<(), CliError> {
    let object = by_id(&args.object)?;
    if args.trials_per_arm == 0 {
        return Err(CliError::new("--trials-per-arm must be at least 1"));
    }
    let settings = TrialSettings::default();
    // Grasp heights from the scan a session with this seed makes: the map is that session's ground truth.
    let model = perceived_model(&object, args.seed)?;
    let grasps = arms(!args.all_cells);
    let bar = ProgressBar::new(grasps.len() as u64);
    bar.set_style(
        ProgressStyle::with_template("{bar:40} {pos}/{len} arms {elapsed} ({eta} left)").map_err(CliError::new)?,
    );
    let done = AtomicUsize::new(0);
    let estimates = grasps
        .par_iter()
        .map(|g| {
            let e = estimate_arm(&object, *g, model.height_m(g.ix, g.iy), &settings, args.seed, args.trials_per_arm);
            done.fetch_add(1, Ordering::Relaxed);
            bar.inc(1);
            e
        })
        .collect::<Result<Vec<_>, _>>()?;
    bar.finish_and_clear();
    let report = report(&object, args.trials_per_arm, args.seed, estimates);
    let best = report.arms.iter().max_by(|a, b| a.rate.total_cmp(&b.rate).then(b.arm.cmp(&a.arm)));
    std::fs::write(&args.out, serde_json::to_string(&report)?)
        .map_err(|e| CliError::new(format!("cannot write {}: {e}", args.out.display())))?;
    if let Some(b) = best {
        eprintln!(
            "{}: {} arms x {} trials; best arm {} (cell {}, {}, o {}) at {:.2}; written to {}",
            object.id,
            report.arms.len(),
            args.trials_per_arm,
            b.arm,
            b.ix,
            b.iy,
            b.orientation,
            b.rate,
            args.out.display()
        );
    }
    Ok(())
}
