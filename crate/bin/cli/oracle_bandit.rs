//! `grasp-bandit oracle-bandit`: every algorithm through the Table 1 protocol on the objects' oracle maps
//! (no physics), many seeds per object in parallel; the learned arm's true success rate, the training picks
//! and the regret, with 95 % intervals and paired differences against the first algorithm.

use std::path::{Path, PathBuf};

use grasp_bandit::bandit::neighbour::LogLikelihoodRatios;
use grasp_bandit::bandit::{Algorithm, Kernel};
use grasp_bandit::evaluation::oracle::{
    neighbour_tables, Estimate, KernelChoice, OracleBanditConfig, OracleBanditReport, OracleBench, OracleMap,
    OracleMapJson, OracleObject, MAX_RUNS,
};
use rayon::prelude::*;

use super::args::{algorithm_parser, object_by_id, oracle_map_files, ParamsArgs, SeedArg};
use super::error::CliError;
use super::output::{emit, Document, OutputFile, Provenance};
use super::progress;

#[derive(clap::Args)]
pub struct Args {
    /// Folder of oracle maps (`<object-id>.json`, written by `grasp-bandit oracle`); every map in it is used.
    #[arg(long, value_name = "DIR", default_value = "data/oracle")]
    oracle_dir: PathBuf,
    /// Runs per object and algorithm; run r draws from `derive_seed(seed, 1, r)`, the same draws for every
    /// algorithm (paired runs).
    #[arg(long, default_value_t = 200, value_parser = clap::value_parser!(u32).range(2..=i64::from(MAX_RUNS)))]
    runs: u32,
    #[command(flatten)]
    seed: SeedArg,
    /// Each object's prior is the scan of a learning session with this seed.
    #[arg(long, default_value_t = 0)]
    scan_seed: u64,
    /// Algorithms (comma separated); the first is the baseline of the paired differences.
    #[arg(long, value_delimiter = ',', default_values_t = DEFAULT_ALGORITHMS, value_parser = algorithm_parser())]
    algorithms: Vec<Algorithm>,
    /// Only these objects (ids, comma separated) of the folder's maps.
    #[arg(long, value_name = "IDS", value_delimiter = ',')]
    objects: Vec<String>,
    /// Neighbour PCB's kernel: `held-out` (fitted on the other objects' maps), `default` (the session's), or
    /// `success,failure`: two log likelihood ratios for every relation.
    #[arg(long, default_value = "held-out")]
    kernel: String,
    /// Print the neighbour outcome tables and the kernel fitted on all the maps (docs/learner.md), then stop.
    #[arg(long)]
    fit_kernel: bool,
    /// Print JSON instead of the table.
    #[arg(long)]
    json: bool,
    /// Also write what is printed (the table, or the JSON with `--json`) to this file; checked before the
    /// work starts.
    #[arg(long, value_name = "FILE")]
    out: Option<PathBuf>,
    #[command(flatten)]
    params: ParamsArgs,
}

/// The prior-guided learners and the two baselines the benchmark compares by default (Uniform is left out:
/// on a map of the inner cells it only sweeps them in index order).
const DEFAULT_ALGORITHMS: [Algorithm; 5] =
    [Algorithm::Pcb, Algorithm::NeighbourPcb, Algorithm::Ocb, Algorithm::Thompson, Algorithm::Hdoc];

pub fn run(args: Args) -> Result<(), CliError> {
    let out = OutputFile::open_optional(args.out.as_deref())?;
    let config = OracleBanditConfig {
        algorithms: args.algorithms.clone(),
        runs: args.runs,
        seed: args.seed.seed,
        scan_seed: args.scan_seed,
        kernel: parse_kernel(&args.kernel)?,
        params: args.params.params()?,
    };
    let maps = read_maps(&args.oracle_dir, &args.objects)?;
    if args.fit_kernel {
        return fit(maps, &config, args.json, out);
    }
    let bench = OracleBench::new(maps, config)?;
    let (algorithms, objects, runs) = (bench.config().algorithms.len(), bench.objects().len(), bench.config().runs);
    let units: Vec<(usize, usize, u32)> =
        (0..algorithms).flat_map(|a| (0..objects).flat_map(move |o| (0..runs).map(move |r| (a, o, r)))).collect();
    let bar = progress::bar(units.len(), "runs");
    let done = units
        .par_iter()
        .map(|&(a, o, r)| {
            let run = bench.run(o, a, r);
            bar.inc(1);
            run
        })
        .collect::<Result<Vec<_>, _>>()?;
    bar.finish_and_clear();
    // Back into runs[algorithm][object][run], the order of `units`.
    let mut it = done.into_iter();
    let grouped: Vec<Vec<Vec<_>>> =
        (0..algorithms).map(|_| (0..objects).map(|_| it.by_ref().take(runs as usize).collect()).collect()).collect();
    let report = bench.report(&grouped);
    if args.json {
        let settings = serde_json::json!({ "oracle_dir": args.oracle_dir, "runs": args.runs, "scan_seed": args.scan_seed, "kernel": args.kernel });
        let produced_by = Provenance::new("oracle-bandit", vec![args.seed.seed], Some(report.config.params), settings);
        emit(out, &Document::new(produced_by, &report).pretty()?)?;
    } else {
        emit(out, &report_table(&report, &args.oracle_dir))?;
    }
    Ok(())
}

fn parse_kernel(text: &str) -> Result<KernelChoice, CliError> {
    match text {
        "held-out" => return Ok(KernelChoice::HeldOut),
        "default" => return Ok(KernelChoice::Default),
        _ => {}
    }
    let w = text.split(',').map(|v| v.trim().parse::<f64>()).collect::<Result<Vec<_>, _>>();
    match w.as_deref() {
        Ok(&[success, failure]) => Ok(KernelChoice::Fixed(Kernel::uniform(LogLikelihoodRatios { success, failure }))),
        _ => Err(CliError::input(format!(
            "--kernel {text:?} must be held-out, default or two log likelihood ratios success,failure"
        ))),
    }
}

/// Every `*.json` map in `dir` (only those of `only`, if given).
fn read_maps(dir: &Path, only: &[String]) -> Result<Vec<OracleMap>, CliError> {
    // The catalog's spelling of each id (`Ruler` is `ruler`); empty items of the list are skipped.
    let only: Vec<String> = only
        .iter()
        .filter(|id| !id.trim().is_empty())
        .map(|id| object_by_id(id).map(|o| o.id))
        .collect::<Result<_, _>>()?;
    let mut maps = Vec::new();
    for path in oracle_map_files(dir)? {
        let text = std::fs::read_to_string(&path).map_err(|e| CliError::cannot_read(&path, e))?;
        let json: OracleMapJson =
            serde_json::from_str(&text).map_err(|e| CliError::input(format!("{}: {e}", path.display())))?;
        if only.is_empty() || only.contains(&json.object) {
            maps.push(OracleMap::from_json(&json)?);
        }
    }
    if let Some(missing) = only.iter().find(|id| !maps.iter().any(|m| m.object() == id.as_str())) {
        return Err(CliError::input(format!("no oracle map of {missing} in {}", dir.display())));
    }
    Ok(maps)
}

/// `--fit-kernel`: the outcome tables and kernel of all the maps together.
fn fit(maps: Vec<OracleMap>, config: &OracleBanditConfig, json: bool, out: Option<OutputFile>) -> Result<(), CliError> {
    let objects =
        maps.into_iter().map(|m| OracleObject::perceive(m, config.scan_seed)).collect::<Result<Vec<_>, _>>()?;
    let refs: Vec<&OracleObject> = objects.iter().collect();
    let t = neighbour_tables(&refs, config.params.max_tries as usize);
    let k = Kernel::from_tables(&t.tables);
    let ids: Vec<&str> = objects.iter().map(|o| o.map.object()).collect();
    if json {
        let body = serde_json::json!({ "objects": ids, "tables": t, "kernel": k });
        let settings = serde_json::json!({ "fit_kernel": true, "scan_seed": config.scan_seed });
        let produced_by = Provenance::new("oracle-bandit", Vec::new(), Some(config.params), settings);
        return emit(out, &Document::new(produced_by, &body).pretty()?);
    }
    let mut lines = vec![
        format!("neighbour outcomes over the first {} arms by prior of {}", config.params.max_tries, ids.join(", ")),
        "(expected pairs: arm outcome / neighbour outcome, S success, F failure; ln of likelihood ratios)".to_owned(),
        format!(
            "{:<8} {:>6} {:>8} {:>8} {:>8} {:>8} {:>9} {:>9}",
            "relation", "pairs", "SS", "SF", "FS", "FF", "success", "failure"
        ),
    ];
    for (c, (name, w)) in Kernel::CLASSES.iter().zip(k.by_class()).enumerate() {
        let x = t.tables[c];
        lines.push(format!(
            "{:<8} {:>6} {:>8.1} {:>8.1} {:>8.1} {:>8.1} {:>9.3} {:>9.3}",
            name, t.pairs[c], x[1][1], x[1][0], x[0][1], x[0][0], w.success, w.failure
        ));
    }
    // Through `print`, as every table: a closed pipe (`| head`) ends the output quietly, not in a panic.
    emit(out, &lines.join("\n"))
}

fn pm(e: &Estimate, digits: usize) -> String {
    format!("{:.digits$} ± {:.digits$}", e.mean, e.half_width)
}

/// The report as the table the command prints without `--json`.
fn report_table(r: &OracleBanditReport, dir: &Path) -> String {
    let ids: Vec<&str> = r.objects.iter().map(|o| o.id.as_str()).collect();
    let c = &r.config;
    let mut lines = vec![format!(
        "oracle bandit: {} objects with maps in {} ({}), {} runs each",
        ids.len(),
        dir.display(),
        ids.join(", "),
        c.runs
    )];
    let kernel = match c.kernel {
        KernelChoice::HeldOut => "held-out (fitted on the other objects' maps)".to_owned(),
        KernelChoice::Default => "default".to_owned(),
        KernelChoice::Fixed(k) => format!("{k:?}"),
    };
    lines.push(format!(
        "priors from the scan of seed {}; run seeds from seed {}; neighbour-pcb kernel {kernel}",
        c.scan_seed, c.seed
    ));
    lines.push(format!(
        "true rate of the prior's arm (no learning) {:.3}; of the best arm {:.3}",
        r.prior_rate, r.best_rate
    ));
    lines.push("means over objects of the per-object mean over seeds, with 95 % intervals; learned rate = the map's rate at the learned arm".to_owned());
    let base = c.algorithms[0].name();
    lines.push(format!(
        "\n{:<14} {:>15} {:>15} {:>15} {:>8} {:>8} {:>16} {:>16}",
        "algorithm",
        "learned rate",
        "training picks",
        "regret",
        "accepted",
        "marginal",
        format!("rate - {base}"),
        format!("picks - {base}")
    ));
    for s in &r.algorithms {
        let (dr, dp) = s.versus_baseline.as_ref().map_or(("-".into(), "-".into()), |p| {
            (format!("{:+.3} ± {:.3}", p.learned_rate.mean, p.learned_rate.half_width), {
                format!("{:+.2} ± {:.2}", p.training_picks.mean, p.training_picks.half_width)
            })
        });
        lines.push(format!(
            "{:<14} {:>15} {:>15} {:>15} {:>7.0}% {:>8.3} {:>16} {:>16}",
            s.algorithm.name(),
            pm(&s.learned_rate, 3),
            pm(&s.training_picks, 2),
            pm(&s.regret, 3),
            100.0 * s.accepted,
            s.marginal_rate,
            dr,
            dp
        ));
    }
    lines.push("\nper object: learned rate / mean training picks (best arm's rate, prior arm's rate)".to_owned());
    let mut header = format!("{:<20} {:>12}", "object", "best/prior");
    for s in &r.algorithms {
        header += &format!(" {:>14}", s.algorithm.name());
    }
    lines.push(header);
    for (o, info) in r.objects.iter().enumerate() {
        let mut row = format!("{:<20} {:>12}", info.id, format!("{:.2}/{:.2}", info.best_rate, info.prior_rate));
        for s in &r.algorithms {
            let x = &s.objects[o];
            row += &format!(" {:>14}", format!("{:.3}/{:.1}", x.learned_rate.mean, x.training_picks.mean));
        }
        lines.push(row);
    }
    lines.join("\n")
}
