//! What a run of `grasp-bandit pick` simulates, and what it costs in process: the same trials (object, arm,
//! consecutive seeds, the grasp height of the scan of a session with the first seed), with each trial's
//! simulated seconds, so a whole-process timing of the CLI can be turned into a cost per simulated second
//! (docs/benchmarks.md).
//!
//! ```sh
//! cargo run --release --example trial_cost -- whiteout 882 1 30
//! cargo run --release --example trial_cost -- whiteout 882 1 30 '{"timestep_s": 0.008333}'
//! ```
//!
//! The optional last argument is a JSON object of trial settings (fields left out keep their defaults).
//!
//! Prints one line: trials, successes, simulated seconds per trial, milliseconds per trial in process and
//! simulated seconds per wall second, then how the failures ended (stage/reason: count).

use grasp_bandit::grasp::GraspCell;
use grasp_bandit::objects::by_id;
use grasp_bandit::session::perceived_height_m;
use grasp_bandit::trial::{pick, TrialSettings};
use std::time::Instant;

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let (object, arm, seed, trials, settings) = match args.as_slice() {
        [object, arm, seed, trials] => (object, arm, seed, trials, TrialSettings::default()),
        [object, arm, seed, trials, json] => {
            (object, arm, seed, trials, serde_json::from_str(json).unwrap_or_else(|e| panic!("settings: {e}")))
        }
        _ => {
            eprintln!("usage: trial_cost OBJECT ARM SEED TRIALS [SETTINGS_JSON]");
            std::process::exit(2);
        }
    };
    let object = by_id(object).unwrap_or_else(|e| panic!("{e}"));
    let grasp = GraspCell::from_arm(arm.parse().expect("arm")).unwrap_or_else(|e| panic!("{e}"));
    let (seed, trials): (u64, u64) = (seed.parse().expect("seed"), trials.parse().expect("trials"));
    let height_m = perceived_height_m(&object, seed, grasp).unwrap_or_else(|e| panic!("{e}"));
    settings.validate().unwrap_or_else(|e| panic!("{e}"));
    let start = Instant::now();
    let records: Vec<_> =
        (0..trials).map(|i| pick(&object, grasp, height_m, &settings, seed + i, false).expect("trial")).collect();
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
    let mut ends = std::collections::BTreeMap::<String, usize>::new();
    for r in records.iter().filter(|r| !r.success) {
        let reason = r.reason.map_or("none", |f| f.name());
        *ends.entry(format!("{}/{}", r.stage.name(), reason)).or_default() += 1;
    }
    if !ends.is_empty() {
        let ends: Vec<String> = ends.iter().map(|(end, n)| format!("{end}: {n}")).collect();
        println!("  failures: {}", ends.join(", "));
    }
}
