//! `grasp-bandit pick`: simulated picks of one object at one grasp (docs/cli.md).

use std::path::PathBuf;

use grasp_bandit::grasp::GraspCell;
use grasp_bandit::session::perceived_height_m;
use grasp_bandit::trial::pick_many;

use super::args::{changed_settings, ObjectArg, SeedArg, TrialArg};
use super::error::CliError;
use super::output::{emit, settings_json, Document, OutputFile, Provenance};

#[derive(clap::Args)]
pub struct Args {
    #[command(flatten)]
    object: ObjectArg,
    /// Arm id 0..1764, `(iy * 21 + ix) * 4 + o`.
    #[arg(long, conflicts_with_all = ["cell", "orientation"], required_unless_present = "cell")]
    arm: Option<usize>,
    /// Model cell IX IY (0..21 each); needs --orientation.
    #[arg(long, num_args = 2, value_names = ["IX", "IY"], requires = "orientation")]
    cell: Option<Vec<usize>>,
    /// Orientation index 0..4 (closing direction 0, 45, 90, 135 degrees from +x); needs --cell.
    #[arg(long, value_name = "O", requires = "cell")]
    orientation: Option<usize>,
    #[command(flatten)]
    seed: SeedArg,
    /// Number of trials; trial i uses seed + i.
    #[arg(long, default_value_t = 1)]
    trials: usize,
    /// Print JSON instead of a table.
    #[arg(long)]
    json: bool,
    /// Also write what is printed (the table, or the JSON with `--json`) to this file; checked before the
    /// work starts.
    #[arg(long, value_name = "FILE")]
    out: Option<PathBuf>,
    #[command(flatten)]
    trial: TrialArg,
}

pub fn run(args: Args) -> Result<(), CliError> {
    let out = OutputFile::open_optional(args.out.as_deref())?;
    let object = args.object.spec()?;
    let trial = args.trial.settings()?;
    let grasp = match (args.arm, args.cell.as_deref(), args.orientation) {
        (Some(arm), _, _) => GraspCell::from_arm(arm)?,
        (None, Some([ix, iy]), Some(o)) => GraspCell::new(*ix, *iy, o)?,
        // clap's `required_unless_present` and `requires` leave only the two cases above.
        _ => return Err(CliError::input("give --arm ID or --cell IX IY --orientation O")),
    };
    let seed = args.seed.seed;
    // The grasp height comes from the scan a session with this seed makes.
    let height_m = perceived_height_m(&object, seed, grasp)?;
    let report = pick_many(&object, grasp, height_m, &trial, seed, args.trials)?;
    if args.json {
        let settings = serde_json::json!({
            "object": object.id,
            "arm": grasp.arm(),
            "trials": args.trials,
            "trial": settings_json(&trial)?,
        });
        let produced_by = Provenance::new("pick", vec![seed], None, settings);
        return emit(out, &Document::new(produced_by, &report).compact()?);
    }
    let mut lines = vec![format!(
        "{} at arm {} (cell {}, {}, orientation {}):",
        object.name,
        grasp.arm(),
        grasp.ix,
        grasp.iy,
        grasp.orientation
    )];
    let changed = changed_settings(&trial);
    if !changed.is_empty() {
        lines.insert(0, format!("trial settings changed from the defaults: {}", serde_json::Value::Object(changed)));
    }
    for (i, t) in report.trials.iter().enumerate() {
        lines.push(format!(
            "  seed {:>6}  {:<8} stage {:<8} {}",
            seed.wrapping_add(i as u64),
            if t.success { "success" } else { "failure" },
            t.stage.name(),
            t.reason.map_or("-", |r| r.name())
        ));
    }
    lines.push(format!("{}/{} successes", report.successes, report.trials.len()));
    emit(out, &lines.join("\n"))
}
