//! What a run of `grasp-bandit pick` simulates, and what it costs in process: the same trials (object, arm,
//! consecutive seeds, the grasp height of the scan of a session with the first seed), with each trial's
//! simulated seconds, so a whole-process timing of the CLI can be turned into a cost per simulated second
//! (docs/benchmarks.md).
//!
//! ```sh
//! cargo run --release --example trial_cost -- whiteout 882 1 30
//! cargo run --release --example trial_cost -- whiteout 882 1 30 '{"timestep_s": 0.008333}'
//! cargo run --release --example trial_cost -- whiteout 882 1 30 --stages
//! cargo run --release --example trial_cost -- helicopter 858 1 3 --gaps
//! ```
//!
//! The optional argument after TRIALS is a JSON object of trial settings (fields left out keep their
//! defaults).
//!
//! Prints a line of trials, successes, simulated seconds per trial, milliseconds per trial in process and
//! simulated seconds per wall second; a line with the model height the grasp height is measured from (the
//! scan's at the cell, metres: what `benches/peers/compare.py` passes to its yardstick); then how the
//! failures ended (stage/reason: count). With `--stages`,
//! a line per stage of the pick: its share of the stepping time, its simulated seconds, microseconds per
//! world step and milliseconds per simulated second (each step timed from the end of the one before, so
//! our per-step work is included, and the scene's build counts to the first step of the descent). With
//! `--gaps`, a line per trial: its seed, how it ended and the gap the fingers closed to, which tells what
//! part of the object they hold (docs/objects.md's sizes).

use grasp_bandit::grasp::GraspCell;
use grasp_bandit::objects::{by_id, ObjectShapes};
use grasp_bandit::session::perceived_height_m;
use grasp_bandit::trial::{pick_observed, Stage, TrialSettings};
use std::collections::BTreeMap;
use std::time::Instant;

/// Wall seconds, simulated seconds and world steps of one stage.
#[derive(Default)]
struct StageCost {
    wall_s: f64,
    simulated_s: f64,
    steps: u64,
}

#[expect(clippy::print_stdout, clippy::print_stderr, reason = "an example prints its figures or its usage")]
fn main() {
    let mut args: Vec<String> = std::env::args().skip(1).collect();
    let stages = args.iter().any(|a| a == "--stages");
    let gaps = args.iter().any(|a| a == "--gaps");
    args.retain(|a| a != "--stages" && a != "--gaps");
    let (object, arm, seed, trials, settings) = match args.as_slice() {
        [object, arm, seed, trials] => (object, arm, seed, trials, TrialSettings::default()),
        [object, arm, seed, trials, json] => {
            (object, arm, seed, trials, serde_json::from_str(json).unwrap_or_else(|e| panic!("settings: {e}")))
        }
        _ => {
            eprintln!("usage: trial_cost OBJECT ARM SEED TRIALS [SETTINGS_JSON] [--stages] [--gaps]");
            std::process::exit(2);
        }
    };
    let object = by_id(object).unwrap_or_else(|e| panic!("{e}"));
    let grasp = GraspCell::from_arm(arm.parse().expect("arm")).unwrap_or_else(|e| panic!("{e}"));
    let (seed, trials): (u64, u64) = (seed.parse().expect("seed"), trials.parse().expect("trials"));
    let height_m = perceived_height_m(&object, seed, grasp).unwrap_or_else(|e| panic!("{e}"));
    settings.validate().unwrap_or_else(|e| panic!("{e}"));
    let mut costs = BTreeMap::<Stage, StageCost>::new();
    let start = Instant::now();
    let shapes = ObjectShapes::new(&object).unwrap_or_else(|e| panic!("{e}"));
    let records: Vec<_> = (0..trials)
        .map(|i| {
            let mut last = Instant::now();
            let mut after_step = |stage: Stage, step_s: f32| {
                if stages {
                    let now = Instant::now();
                    let cost = costs.entry(stage).or_default();
                    cost.wall_s += (now - last).as_secs_f64();
                    cost.simulated_s += f64::from(step_s);
                    cost.steps += 1;
                    last = now;
                }
            };
            pick_observed(&shapes, grasp, height_m, &settings, seed + i, &mut after_step).expect("trial")
        })
        .collect();
    let wall_s = start.elapsed().as_secs_f64();
    let simulated_s: f64 = records.iter().map(|r| f64::from(r.simulated_s)).sum();
    let n = trials.max(1) as f64;
    println!(
        "{} arm {} seeds {}..{}: {} trials, {} successes, {:.3} simulated s per trial, {:.2} ms per trial in process, \
         {:.0} simulated s per wall s",
        object.id,
        grasp.arm(),
        seed,
        seed + trials.saturating_sub(1),
        trials,
        records.iter().filter(|r| r.success).count(),
        simulated_s / n,
        1e3 * wall_s / n,
        simulated_s / wall_s
    );
    println!("  model height at the cell: {height_m} m");
    let mut ends = BTreeMap::<String, usize>::new();
    for r in records.iter().filter(|r| !r.success) {
        let reason = r.reason.map_or("none", |f| f.name());
        *ends.entry(format!("{}/{}", r.stage.name(), reason)).or_default() += 1;
    }
    if !ends.is_empty() {
        let ends: Vec<String> = ends.iter().map(|(end, n)| format!("{end}: {n}")).collect();
        println!("  failures: {}", ends.join(", "));
    }
    if gaps {
        for (i, r) in (0u64..).zip(&records) {
            let end = if r.success {
                "held".to_owned()
            } else {
                format!("{}/{}", r.stage.name(), r.reason.map_or("none", |f| f.name()))
            };
            println!("  seed {}: {end}, grip gap {:.1} mm", seed + i, 1e3 * r.grip_gap_m);
        }
    }
    if stages {
        let stepping_s: f64 = costs.values().map(|c| c.wall_s).sum();
        for (stage, c) in &costs {
            println!(
                "  {:8} {:5.1} % of the stepping, {:6.3} simulated s per trial, {:5.1} us per step, {:5.2} ms per simulated s",
                stage.name(),
                100.0 * c.wall_s / stepping_s,
                c.simulated_s / n,
                1e6 * c.wall_s / c.steps as f64,
                1e3 * c.wall_s / c.simulated_s
            );
        }
    }
}
