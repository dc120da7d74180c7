//! `grasp-bandit policy`: the per-arm policy table.

use std::path::PathBuf;

use grasp_bandit::bandit::{policy_table, PolicyRequest};

use super::args::ThresholdArgs;
use super::error::CliError;
use super::output::{emit, Document, OutputFile, Provenance};

#[derive(clap::Args)]
pub struct Args {
    /// Rows S and columns F run over 0..=max-count.
    #[arg(long, default_value_t = PolicyRequest::default().max_count)]
    max_count: u32,
    /// Print JSON instead of a table.
    #[arg(long)]
    json: bool,
    /// Also write what is printed (the table, or the JSON with `--json`) to this file; checked before the
    /// work starts.
    #[arg(long, value_name = "FILE")]
    out: Option<PathBuf>,
    #[command(flatten)]
    thresholds: ThresholdArgs,
}

pub fn run(args: Args) -> Result<(), CliError> {
    let out = OutputFile::open_optional(args.out.as_deref())?;
    let t = &args.thresholds;
    let request =
        PolicyRequest { k: t.k, accept: t.accept, reject: t.reject, epsilon: t.epsilon, max_count: args.max_count };
    let table = policy_table(&request)?;
    if args.json {
        let produced_by = Provenance::new("policy", Vec::new(), None, serde_json::to_value(request)?);
        return emit(out, &Document::new(produced_by, &table).compact()?);
    }
    let width = args.max_count.to_string().len().max(1);
    let cells = |label: String, row: &mut dyn Iterator<Item = String>| {
        let cells: Vec<String> = row.map(|c| format!("{c:>width$}")).collect();
        format!("{label:>w$} | {}", cells.join(" "), w = width.max(3))
    };
    let mut lines = vec![cells("S\\F".to_owned(), &mut (0..=args.max_count).map(|f| f.to_string()))];
    for (s, row) in table.rules.iter().enumerate() {
        lines.push(cells(s.to_string(), &mut row.iter().cloned()));
    }
    lines.push("A accept (P(mu > k) > accept), a accept (P(|mu - k| < eps) > accept),".to_owned());
    lines.push("R reject (P(mu < k) > reject), r reject (no success, a failure), . continue".to_owned());
    emit(out, &lines.join("\n"))
}
