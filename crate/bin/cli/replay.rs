//! `grasp-bandit replay --input FILE`: run an algorithm on recorded outcomes.

use std::path::PathBuf;

use grasp_bandit::bandit::{replay_with_neighbours, ReplayRequest};
use grasp_bandit::session::grasp_neighbours;

use super::error::CliError;
use super::output::{emit, Document, OutputFile, Provenance};

#[derive(clap::Args)]
pub struct Args {
    /// JSON request (docs/cli.md): algorithm, params, prior, outcomes, seed. `-` reads stdin.
    #[arg(long, value_name = "FILE")]
    input: PathBuf,
    /// Overrides the request's seed (the seed of the sampling algorithms; the request's own, or 0, if not
    /// given). The one `--seed` without a default: the request carries it.
    #[arg(long)]
    seed: Option<u64>,
    /// Print JSON instead of text.
    #[arg(long)]
    json: bool,
    /// Also write what is printed (the table, or the JSON with `--json`) to this file; checked before the
    /// work starts.
    #[arg(long, value_name = "FILE")]
    out: Option<PathBuf>,
}

pub fn run(args: Args) -> Result<(), CliError> {
    let out = OutputFile::open_optional(args.out.as_deref())?;
    let text = if args.input.as_os_str() == "-" {
        std::io::read_to_string(std::io::stdin())
    } else {
        std::fs::read_to_string(&args.input)
    }
    .map_err(|e| CliError::cannot_read(&args.input, e))?;
    let mut request: ReplayRequest = serde_json::from_str(&text)
        .map_err(|e| CliError::input(format!("malformed replay input {}: {e}", args.input.display())))?;
    if let Some(seed) = args.seed {
        request.seed = seed;
    }
    let response = replay_with_neighbours(&request, grasp_neighbours(request.prior.len())?)?;
    if args.json {
        let settings = serde_json::json!({ "algorithm": request.algorithm, "arms": request.prior.len() });
        let produced_by = Provenance::new("replay", vec![request.seed], Some(request.params), settings);
        return emit(out, &Document::new(produced_by, &response).compact()?);
    }
    let pulls: Vec<String> = response.pulls.iter().map(usize::to_string).collect();
    emit(
        out,
        &format!(
            "{} on {} arms: {} pulls\npulls: {}\ndecision: {} arm {}",
            request.algorithm,
            request.prior.len(),
            response.pulls.len(),
            pulls.join(" "),
            response.decision.kind.name(),
            response.decision.arm
        ),
    )
}
