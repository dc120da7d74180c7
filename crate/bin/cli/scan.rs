//! `grasp-bandit scan`: the IR raster scan of one object, its 21 x 21 model and its prior.

use std::path::PathBuf;

use grasp_bandit::grasp::{GraspCell, GRID_CELLS};
use grasp_bandit::perception::{perceive_catalog_object, PerceptionSettings};

use super::args::{ObjectArg, SeedArg};
use super::error::CliError;
use super::output::{emit, Document, OutputFile, Provenance};

/// Best arms listed in the human output.
const TOP_ARMS: usize = 5;

#[derive(clap::Args)]
pub struct Args {
    #[command(flatten)]
    object: ObjectArg,
    #[command(flatten)]
    seed: SeedArg,
    /// Print JSON instead of tables.
    #[arg(long)]
    json: bool,
    /// Also write what is printed (the table, or the JSON with `--json`) to this file; checked before the
    /// work starts.
    #[arg(long, value_name = "FILE")]
    out: Option<PathBuf>,
}

pub fn run(args: Args) -> Result<(), CliError> {
    let out = OutputFile::open_optional(args.out.as_deref())?;
    let (object, seed) = (args.object.spec()?, args.seed.seed);
    let id = &object.id;
    let perception = perceive_catalog_object(id, &PerceptionSettings::default(), seed)?;
    if args.json {
        let produced_by = Provenance::new("scan", vec![seed], None, serde_json::json!({ "object": id }));
        return emit(out, &Document::new(produced_by, &perception.report()).compact()?);
    }
    let mut lines = vec![
        format!(
            "{}: {} readings, {} of {} fine cells unobserved (counted as table)",
            perception.object_id,
            perception.readings.len(),
            perception.depth_map.unobserved_cells(),
            perception.depth_map.grid.cells * perception.depth_map.grid.cells,
        ),
        "model, mm above the table (rows iy = 20 at the top down to 0, columns ix = 0..20):".to_owned(),
    ];
    for iy in (0..GRID_CELLS).rev() {
        let row: Vec<String> =
            (0..GRID_CELLS).map(|ix| format!("{:4.0}", perception.model.height_m(ix, iy) * 1000.0)).collect();
        lines.push(format!("{iy:>2} |{}", row.join("")));
    }
    let mut arms: Vec<(usize, f32)> = perception.prior.as_arm_slice().iter().copied().enumerate().collect();
    // Highest prior first, ties by arm id: the order PCB tries them in.
    arms.sort_by(|a, b| b.1.total_cmp(&a.1).then(a.0.cmp(&b.0)));
    lines.push("best arms (orientation o closes the fingers at o * 45 degrees from +x):".to_owned());
    for (arm, value) in arms.iter().take(TOP_ARMS) {
        let cell = GraspCell::from_arm(*arm)?;
        lines.push(format!(
            "  arm {arm:>4}: cell ({:>2}, {:>2}) o {}  prior {value:.3}",
            cell.ix, cell.iy, cell.orientation
        ));
    }
    emit(out, &lines.join("\n"))
}
