//! `grasp-bandit pick`: simulated picks of one object at one grasp (docs/cli.md).

use grasp_bandit::grasp::GraspCell;
use grasp_bandit::objects::by_id;
use grasp_bandit::session::perceived_height_m;
use grasp_bandit::trial::{pick_many, TrialSettings};

use crate::CliError;

#[derive(clap::Args)]
pub struct Args {
    /// Object id (kebab-case paper name, e.g. `ruler`).
    #[arg(long)]
    object: String,
    /// Arm id 0..1764, `(iy * 21 + ix) * 4 + o`.
    #[arg(long, conflicts_with_all = ["cell", "orientation"], required_unless_present = "cell")]
    arm: Option<usize>,
    /// Model cell IX IY (0..21 each).
    #[arg(long, num_args = 2, value_names = ["IX", "IY"], requires = "orientation")]
    cell: Option<Vec<usize>>,
    /// Orientation index 0..4 (closing direction 0, 45, 90, 135 degrees from +x).
    #[arg(long, requires = "cell")]
    orientation: Option<usize>,
    /// Seed of the first trial; trial i uses seed + i.
    #[arg(long)]
    seed: u64,
    /// Number of trials.
    #[arg(long, default_value_t = 1)]
    trials: usize,
    /// Print JSON instead of a table.
    #[arg(long)]
    json: bool,
}

pub fn run(args: Args) -> Result<(), CliError> {
    let object = by_id(&args.object)?;
    let grasp = match (args.arm, args.cell.as_deref(), args.orientation) {
        (Some(arm), _, _) => GraspCell::from_arm(arm)?,
        (None, Some([ix, iy]), Some(o)) => GraspCell::new(*ix, *iy, o)?,
        _ => return Err(CliError::new("give --arm ID or --cell IX IY --orientation O")),
    };
    // The grasp height comes from the scan a session with this seed makes.
    let height_m = perceived_height_m(&object, args.seed, grasp)?;
    let report = pick_many(&object, grasp, height_m, &TrialSettings::default(), args.seed, args.trials)?;
    if args.json {
        println!("{}", serde_json::to_string(&report)?);
        return Ok(());
    }
    println!(
        "{} at arm {} (cell {}, {}, orientation {}):",
        object.name,
        grasp.arm(),
        grasp.ix,
        grasp.iy,
        grasp.orientation
    );
    for (i, t) in report.trials.iter().enumerate() {
        let reason =
            t.reason.map_or("-".to_owned(), |r| serde_json::to_string(&r).unwrap_or_default().replace('"', ""));
        let stage = serde_json::to_string(&t.stage).unwrap_or_default().replace('"', "");
        println!(
            "  seed {:>6}  {:<8} stage {:<8} {}",
            args.seed.wrapping_add(i as u64),
            if t.success { "success" } else { "failure" },
            stage,
            reason
        );
    }
    println!("{}/{} successes", report.successes, report.trials.len());
    Ok(())
}
