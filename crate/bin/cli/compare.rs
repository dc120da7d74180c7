//! `grasp-bandit compare`: every algorithm through the Table 1 protocol on the same objects and seeds;
//! learned success rate against training picks, as a table and an SVG plot, and the oracle regret of the
//! learned grasps where `grasp-bandit oracle` maps exist. Over several seeds every figure is also a mean
//! with its 95 % interval.

use std::path::{Path, PathBuf};

use grasp_bandit::bandit::Algorithm;
use grasp_bandit::evaluation::{evaluate_object, ComparedObject, Comparison, ComparisonOverSeeds, OracleGap};
use grasp_bandit::objects::ObjectSpec;
use grasp_bandit::session::{SessionConfig, SessionError};
use grasp_bandit::trial::oracle::OracleReport;
use plotters::prelude::*;
use rayon::prelude::*;
use serde::Serialize;

use super::args::{
    algorithm_parser, changed_settings, oracle_map_files, Format, ObjectsArg, ParamsArgs, SeedsArg, TrialArg,
};
use super::error::CliError;
use super::output::{csv_of_rows, emit, mean_interval, settings_json, with_seed, Document, OutputFile, Provenance};
use super::progress;

#[derive(clap::Args)]
pub struct Args {
    #[command(flatten)]
    seeds: SeedsArg,
    /// Algorithms to compare (comma separated); all by default.
    #[arg(long, value_delimiter = ',', default_values_t = Algorithm::ALL, value_parser = algorithm_parser())]
    algorithms: Vec<Algorithm>,
    #[command(flatten)]
    objects: ObjectsArg,
    /// A folder of oracle maps named `<object-id>.json` (written by `grasp-bandit oracle --out`).
    #[arg(long, value_name = "DIR")]
    oracle_dir: Option<PathBuf>,
    /// Write the plot (marginal success rate against mean training picks) to this SVG file; checked before
    /// the picks start.
    #[arg(long, value_name = "FILE")]
    svg: Option<PathBuf>,
    /// Print JSON instead of the table (the same as `--format json`).
    #[arg(long)]
    json: bool,
    /// How to print: the table, the JSON document, or CSV with one row per (seed, algorithm).
    #[arg(long, value_enum, default_value_t = Format::Table, conflicts_with = "json")]
    format: Format,
    /// Also write what is printed (the table, or the JSON with `--json`) to this file; checked before the
    /// work starts.
    #[arg(long, value_name = "FILE")]
    out: Option<PathBuf>,
    #[command(flatten)]
    trial: TrialArg,
    #[command(flatten)]
    params: ParamsArgs,
}

/// The JSON body (docs/cli.md, `compare`): the first seed's comparison at the top level (a one-seed
/// document is the plain comparison), every seed's in `runs`, and the summary over seeds.
#[derive(Serialize)]
struct ComparisonRuns<'a> {
    #[serde(flatten)]
    first: &'a Comparison,
    runs: &'a [Comparison],
    over_seeds: &'a ComparisonOverSeeds,
}

pub fn run(args: Args) -> Result<(), CliError> {
    let out = OutputFile::open_optional(args.out.as_deref())?;
    let params = args.params.params()?;
    let trial = args.trial.settings()?;
    let seeds = args.seeds.seeds();
    let chosen = args.objects.select()?;
    let oracles = match args.oracle_dir.as_deref() {
        None => chosen.iter().map(|_| None).collect(),
        Some(dir) => read_oracles(dir, &chosen)?,
    };
    let svg = OutputFile::open_optional(args.svg.as_deref())?;
    let objects = chosen.len();
    let jobs: Vec<(u64, Algorithm, usize)> = seeds
        .iter()
        .flat_map(|&seed| args.algorithms.iter().flat_map(move |&a| (0..objects).map(move |i| (seed, a, i))))
        .collect();
    let bar = progress::bar(jobs.len(), "object runs");
    let rows = jobs
        .par_iter()
        .map(|&(seed, algorithm, i)| {
            let config = SessionConfig { algorithm, seed, params, trial, ..SessionConfig::default() };
            let result = evaluate_object(&chosen[i], &config)?;
            let oracle = oracles[i].as_ref().and_then(|o| OracleGap::new(o, result.decision.arm));
            bar.inc(1);
            Ok(ComparedObject { algorithm, result, oracle })
        })
        .collect::<Result<Vec<_>, SessionError>>()?;
    bar.finish_and_clear();
    let per_seed = args.algorithms.len() * chosen.len();
    let mut rows = rows.into_iter();
    let runs: Vec<Comparison> = seeds
        .iter()
        .map(|&seed| Comparison::from_rows(seed, &args.algorithms, rows.by_ref().take(per_seed).collect()))
        .collect();
    let over_seeds = ComparisonOverSeeds::new(&runs).ok_or_else(|| CliError::input("no seeds to run"))?;
    if let Some(svg) = svg {
        let figure = draw(&over_seeds).map_err(|e| CliError::cannot_write(svg.path(), e))?;
        svg.write(&figure)?;
    }
    if args.format == Format::Csv {
        let rows = runs
            .iter()
            .flat_map(|r| r.algorithms.iter().map(move |a| Ok(with_seed(r.seed, settings_json(a)?))))
            .collect::<Result<Vec<_>, serde_json::Error>>()?;
        return emit(out, &csv_of_rows(&rows)?);
    }
    if args.json {
        let settings = serde_json::json!({
            "algorithms": args.algorithms,
            "objects": chosen.iter().map(|o| o.id.as_str()).collect::<Vec<_>>(),
            "oracle_dir": args.oracle_dir,
            "trial": settings_json(&trial)?,
        });
        let produced_by = Provenance::new("compare", seeds, Some(params), settings);
        let body = ComparisonRuns { first: &runs[0], runs: &runs, over_seeds: &over_seeds };
        return emit(out, &Document::new(produced_by, &body).pretty()?);
    }
    let mut text = table(chosen.len(), &seeds, &over_seeds);
    let changed = changed_settings(&trial);
    if !changed.is_empty() {
        text = format!("trial settings changed from the defaults: {}\n{text}", serde_json::Value::Object(changed));
    }
    emit(out, &text)
}

/// Per algorithm: the rates (means over seeds with their interval when there are several), mean training
/// picks, and the oracle regret with the number of objects that have a map.
fn table(objects: usize, seeds: &[u64], s: &ComparisonOverSeeds) -> String {
    let seeds_text: Vec<String> = seeds.iter().map(u64::to_string).collect();
    let mut lines = vec![
        format!(
            "{objects} objects, seed{} {}{}",
            if seeds.len() == 1 { "" } else { "s" },
            seeds_text.join(" "),
            if seeds.len() == 1 { "" } else { "; mean over seeds [95 % interval]" }
        ),
        format!("{:<10} {:>20} {:>20} {:>20} {:>20}", "algorithm", "prior", "mean picks", "training", "marginal"),
    ];
    for a in &s.algorithms {
        lines.push(format!(
            "{:<10} {:>20} {:>20} {:>20} {:>20}",
            a.algorithm.name(),
            mean_interval(Some(&a.prior_rate), 2),
            mean_interval(Some(&a.mean_training_picks), 1),
            mean_interval(Some(&a.training_rate), 2),
            mean_interval(Some(&a.marginal_rate), 2),
        ));
    }
    if s.algorithms.iter().any(|a| a.mean_oracle_regret.is_some()) {
        lines.push("oracle regret of the learned grasps (objects with an oracle map):".to_owned());
        for a in &s.algorithms {
            lines.push(format!("  {:<10} {}", a.algorithm.name(), mean_interval(a.mean_oracle_regret.as_ref(), 3)));
        }
    }
    lines.join("\n")
}

/// The oracle map of each chosen object in `dir`, where the folder has one; a folder with none of them is
/// bad input (a typo in `--oracle-dir` would otherwise print no regret).
fn read_oracles(dir: &Path, chosen: &[ObjectSpec]) -> Result<Vec<Option<OracleReport>>, CliError> {
    oracle_map_files(dir)?;
    let oracles = chosen.iter().map(|o| read_oracle(dir, &o.id)).collect::<Result<Vec<_>, _>>()?;
    if oracles.iter().all(Option::is_none) {
        return Err(CliError::input(format!(
            "--oracle-dir {}: holds no oracle map of the chosen objects (<object-id>.json)",
            dir.display()
        )));
    }
    Ok(oracles)
}

/// The oracle map of `id` in `dir`, if the folder has one.
fn read_oracle(dir: &Path, id: &str) -> Result<Option<OracleReport>, CliError> {
    let path = dir.join(format!("{id}.json"));
    if !path.exists() {
        return Ok(None);
    }
    let text = std::fs::read_to_string(&path).map_err(|e| CliError::cannot_read(&path, e))?;
    let report = serde_json::from_str(&text).map_err(|e| CliError::input(format!("{}: {e}", path.display())))?;
    Ok(Some(report))
}

/// Marginal success rate against mean training picks, one point per algorithm (means over seeds, with
/// their intervals as error bars), and the prior's rate as a dashed line (what the robot gets without
/// learning; the same grasp for every algorithm).
fn draw(s: &ComparisonOverSeeds) -> Result<String, Box<dyn std::error::Error>> {
    let x_max = s
        .algorithms
        .iter()
        .map(|a| a.mean_training_picks.ci95.map_or(a.mean_training_picks.mean, |[_, high]| high))
        .fold(5.0, f64::max)
        * 1.15;
    let mut svg = String::new();
    let root = SVGBackend::with_string(&mut svg, (800, 520)).into_drawing_area();
    root.fill(&WHITE)?;
    let mut chart = ChartBuilder::on(&root)
        .caption("Learned grasp success against training picks", ("sans-serif", 22))
        .margin(20)
        .x_label_area_size(45)
        .y_label_area_size(60)
        .build_cartesian_2d(0.0..x_max, 0.0..1.0)?;
    chart.configure_mesh().x_desc("mean training picks per object").y_desc("marginal success rate").draw()?;
    if let Some(a) = s.algorithms.first() {
        let prior = a.prior_rate.mean;
        chart
            .draw_series(DashedLineSeries::new(vec![(0.0, prior), (x_max, prior)], 6, 4, BLACK.stroke_width(1)))?
            .label(format!("prior's grasp ({prior:.2})"))
            .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], BLACK));
    }
    for (i, a) in s.algorithms.iter().enumerate() {
        let color = Palette99::pick(i).to_rgba();
        let point = (a.mean_training_picks.mean, a.marginal_rate.mean);
        let mut bars = Vec::new();
        if let Some([low, high]) = a.mean_training_picks.ci95 {
            bars.push(PathElement::new(vec![(low.max(0.0), point.1), (high, point.1)], color));
        }
        if let Some([low, high]) = a.marginal_rate.ci95 {
            bars.push(PathElement::new(vec![(point.0, low.max(0.0)), (point.0, high.min(1.0))], color));
        }
        chart.draw_series(bars)?;
        chart
            .draw_series([Circle::new(point, 6, color.filled())])?
            .label(a.algorithm.name())
            .legend(move |(x, y)| Circle::new((x + 10, y), 5, color.filled()));
    }
    chart
        .configure_series_labels()
        .position(SeriesLabelPosition::LowerLeft)
        .border_style(BLACK)
        .background_style(WHITE.mix(0.9))
        .draw()?;
    root.present()?;
    drop(chart);
    drop(root);
    Ok(svg)
}
