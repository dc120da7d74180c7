//! `grasp-bandit objects`: the catalog of the paper's 30 objects.

use std::path::PathBuf;

use grasp_bandit::objects::{summaries, ObjectSummary};
use serde::Serialize;

use super::error::CliError;
use super::output::{emit, Document, OutputFile, Provenance};

#[derive(clap::Args)]
pub struct Args {
    /// Print JSON instead of a table.
    #[arg(long)]
    json: bool,
    /// Also write what is printed (the table, or the JSON with `--json`) to this file; checked before the
    /// work starts.
    #[arg(long, value_name = "FILE")]
    out: Option<PathBuf>,
}

/// The JSON body: `{"objects": [...]}` in the paper's order.
#[derive(Serialize)]
struct Listing {
    objects: Vec<ObjectSummary>,
}

pub fn run(args: Args) -> Result<(), CliError> {
    let out = OutputFile::open_optional(args.out.as_deref())?;
    let listing = Listing { objects: summaries() };
    if args.json {
        let produced_by = Provenance::new("objects", Vec::new(), None, serde_json::json!({}));
        return emit(out, &Document::new(produced_by, &listing).compact()?);
    }
    let mut lines = vec![format!(
        "{:<18} {:<18} {:>7} {:>5} {:>5}  {:<9} {:>18}",
        "id", "name", "mass g", "parts", "clear", "material", "size cm (x y z)"
    )];
    for o in &listing.objects {
        let [x, y, z] = o.size_m.map(|v| v * 100.0);
        lines.push(format!(
            "{:<18} {:<18} {:>7.0} {:>5} {:>5}  {:<9} {:>6.1}{:>6.1}{:>6.1}",
            o.id,
            o.name,
            o.mass_kg * 1000.0,
            o.parts,
            o.transparent_parts,
            o.material.name(),
            x,
            y,
            z
        ));
    }
    emit(out, &lines.join("\n"))
}
