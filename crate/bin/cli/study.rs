//! `grasp-bandit study`: the simulation study, runs in parallel, with a progress bar and the Figure 4 SVG.

use std::path::PathBuf;

use grasp_bandit::bandit::Algorithm;
use grasp_bandit::study::{
    run_instance, summarize, Family, StudyConfig, StudyReport, StudyResult, DEFAULT_RUNS, PAPER_PRIOR_QUALITY,
    PRIOR_QUALITIES,
};
use plotters::prelude::*;
use rayon::prelude::*;

use super::args::{family_parser, ParamsArgs, SeedArg};
use super::error::CliError;
use super::output::{emit, Document, OutputFile, Provenance};
use super::progress;

#[derive(clap::Args)]
pub struct Args {
    /// Number of random instances.
    #[arg(long, default_value_t = DEFAULT_RUNS)]
    runs: u32,
    #[command(flatten)]
    seed: SeedArg,
    /// Instance family: paper20 is the paper's (20 arms, one paying 0.9, the others 0.1), uniform50 the
    /// authors' later one (50 arms, rates uniform on [0, 1]).
    #[arg(long, default_value_t = Family::Paper20, value_parser = family_parser())]
    family: Family,
    /// Write the Figure 4 plot (simple regret against pulls) to this SVG file; checked before the runs start.
    #[arg(long, value_name = "FILE")]
    svg: Option<PathBuf>,
    /// Print JSON instead of a table.
    #[arg(long)]
    json: bool,
    /// Also write what is printed (the table, or the JSON with `--json`) to this file; checked before the
    /// work starts.
    #[arg(long, value_name = "FILE")]
    out: Option<PathBuf>,
    #[command(flatten)]
    params: ParamsArgs,
}

pub fn run(args: Args) -> Result<(), CliError> {
    let out = OutputFile::open_optional(args.out.as_deref())?;
    let params = args.params.params()?;
    let config = StudyConfig { runs: args.runs, seed: args.seed.seed, family: args.family, params };
    config.validate()?;
    let svg = OutputFile::open_optional(args.svg.as_deref())?;
    let bar = progress::bar(config.runs as usize, "runs");
    // Runs are independent (seeds derived from (seed, run)) and summarize adds them in run order, so this
    // equals the library's sequential run_study, as used by wasm.
    let runs = (0..config.runs)
        .into_par_iter()
        .map(|run| {
            let samples = run_instance(&config, run);
            bar.inc(1);
            samples
        })
        .collect::<Result<Vec<_>, _>>()?;
    bar.finish_and_clear();
    let report = summarize(&config, &runs)?;
    if let Some(svg) = svg {
        let figure = draw_figure4(&report).map_err(|e| CliError::cannot_write(svg.path(), e))?;
        svg.write(&figure)?;
    }
    if args.json {
        let settings = serde_json::json!({ "runs": config.runs, "family": config.family });
        let produced_by = Provenance::new("study", vec![config.seed], Some(params), settings);
        emit(out, &Document::new(produced_by, &report).pretty()?)
    } else {
        emit(out, &table(&report))
    }
}

/// The human table; rows at an extension's prior quality are marked.
fn table(report: &StudyReport) -> String {
    let mut lines = vec![
        format!("{} instances of family {}, seed {}", report.runs, report.family, report.seed),
        format!(
            "{:<10} {:>5} {:>6} {:>16} {:>9} {:>18}",
            "algorithm", "e", "budget", "mean pulls", "accuracy", "mean regret"
        ),
    ];
    for r in &report.results {
        let e = r.prior_quality.map_or("-".to_owned(), |e| if r.extension { format!("{e} *") } else { e.to_string() });
        lines.push(format!(
            "{:<10} {:>5} {:>6} {:>8.2} ± {:<5.2} {:>9.3} {:>8.4} ± {:<7.4}",
            r.algorithm.name(),
            e,
            r.budget,
            r.mean_pulls,
            r.pulls_ci95,
            r.accuracy,
            r.mean_regret,
            r.regret_ci95
        ));
    }
    let extensions: Vec<String> =
        PRIOR_QUALITIES.iter().filter(|&&e| e != PAPER_PRIOR_QUALITY).map(u32::to_string).collect();
    lines.push(format!(
        "* an extension: the paper's runs use prior quality e = {PAPER_PRIOR_QUALITY} (no prior knowledge); \
         e = {} come from the authors' simulation script",
        extensions.join(" and ")
    ));
    lines.join("\n")
}

/// The paper's Figure 4: Thompson and Uniform as curves over their budgets, PCB / OCB / OCB-tight / HDoC
/// as points (one per prior quality e) with 95% error bars in both directions.
fn draw_figure4(report: &StudyReport) -> Result<String, Box<dyn std::error::Error>> {
    let x_max = report.results.iter().map(|r| r.mean_pulls + r.pulls_ci95).fold(1.0, f64::max) * 1.05;
    let y_max = report.results.iter().map(|r| r.mean_regret + r.regret_ci95).fold(0.01, f64::max) * 1.1;
    let mut svg = String::new();
    let root = SVGBackend::with_string(&mut svg, (900, 600)).into_drawing_area();
    root.fill(&WHITE)?;
    let caption = format!("Simple regret against pulls ({}, {} runs)", report.family, report.runs);
    let mut chart = ChartBuilder::on(&root)
        .caption(caption, ("sans-serif", 22))
        .margin(20)
        .x_label_area_size(45)
        .y_label_area_size(60)
        .build_cartesian_2d(0.0..x_max, 0.0..y_max)?;
    chart.configure_mesh().x_desc("mean pulls").y_desc("mean simple regret").draw()?;

    let of = |algorithm: Algorithm| report.results.iter().filter(move |r| r.algorithm == algorithm);
    let curves = [(Algorithm::Thompson, RGBColor(31, 119, 180)), (Algorithm::Uniform, RGBColor(127, 127, 127))];
    for (algorithm, color) in curves {
        let points: Vec<(f64, f64)> = of(algorithm).map(|r| (r.mean_pulls, r.mean_regret)).collect();
        chart
            .draw_series(LineSeries::new(points.clone(), color.stroke_width(2)))?
            .label(algorithm.name())
            .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], color.stroke_width(2)));
        chart.draw_series(points.into_iter().map(|p| Circle::new(p, 3, color.filled())))?;
    }
    let markers = [
        (Algorithm::Pcb, RGBColor(214, 39, 40)),
        (Algorithm::Ocb, RGBColor(44, 160, 44)),
        (Algorithm::OcbTight, RGBColor(148, 103, 189)),
        (Algorithm::Hdoc, RGBColor(255, 127, 14)),
    ];
    for (algorithm, color) in markers {
        let rows: Vec<&StudyResult> = of(algorithm).collect();
        chart.draw_series(rows.iter().flat_map(|r| error_bars(r, color)))?;
        chart
            .draw_series(rows.iter().map(|r| Circle::new((r.mean_pulls, r.mean_regret), 4, color.filled())))?
            .label(algorithm.name())
            .legend(move |(x, y)| Circle::new((x + 10, y), 4, color.filled()));
        // Labels beside the points, PCB above and the others below so that close points stay readable;
        // HDoC ignores the prior, so its three points coincide and get one label.
        let dy = if algorithm == Algorithm::Pcb { -16 } else { 4 };
        let style = ("sans-serif", 12).into_font().color(&color);
        chart.draw_series(rows.iter().enumerate().filter_map(|(i, r)| {
            let label = match (algorithm, r.prior_quality) {
                (Algorithm::Hdoc, _) if i > 0 => return None,
                (Algorithm::Hdoc, _) => "any e".to_owned(),
                (_, Some(e)) if r.extension => format!("e={e} (ext.)"),
                (_, Some(e)) => format!("e={e}"),
                (_, None) => String::new(),
            };
            Some(EmptyElement::at((r.mean_pulls, r.mean_regret)) + Text::new(label, (6, dy), style.clone()))
        }))?;
    }
    chart.configure_series_labels().background_style(WHITE.mix(0.9)).border_style(BLACK).draw()?;
    root.present()?;
    drop(chart);
    drop(root);
    Ok(svg)
}

fn error_bars(r: &StudyResult, color: RGBColor) -> [PathElement<(f64, f64)>; 2] {
    let (x, y) = (r.mean_pulls, r.mean_regret);
    [
        PathElement::new(vec![(x - r.pulls_ci95, y), (x + r.pulls_ci95, y)], color),
        PathElement::new(vec![(x, (y - r.regret_ci95).max(0.0)), (x, y + r.regret_ci95)], color),
    ]
}
