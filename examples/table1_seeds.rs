//! Table 1 over several seeds with chosen trial settings: per seed the paper's protocol on all 30 objects
//! (`evaluation::evaluate_object`, the rows of `grasp-bandit table1 --seed N`), then per block and in total
//! the mean rate over the seeds with a 95 % interval (Student t over the seeds), beside the paper's
//! figures, and each object's Marginal over the seeds.
//!
//! ```sh
//! cargo run --release --example table1_seeds -- --seeds 1-5
//! cargo run --release --example table1_seeds -- --seeds 1-3 --trial '{"pad": "hard_round"}' --totals
//! ```
//!
//! `--trial` takes a `TrialSettings` JSON (missing fields keep their defaults): docs/physics.md's
//! sensitivity table is made with it. Objects run on two threads; each row depends only on (object, seed,
//! settings), so the figures do not depend on the split.

use grasp_bandit::bandit::Params;
use grasp_bandit::evaluation::{evaluate_object, Block, Count, ObjectResult, PAPER_TABLE1};
use grasp_bandit::objects;
use grasp_bandit::session::SessionConfig;
use grasp_bandit::trial::TrialSettings;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::Mutex;

/// Two-sided 95 % Student t quantiles for 1..=10 degrees of freedom.
const T95: [f64; 10] = [12.706, 4.303, 3.182, 2.776, 2.571, 2.447, 2.365, 2.306, 2.262, 2.228];

fn parse_seeds(arg: &str) -> Vec<u64> {
    match arg.split_once('-') {
        Some((a, b)) => (a.parse().expect("seed")..=b.parse().expect("seed")).collect(),
        None => arg.split(',').map(|s| s.parse().expect("seed")).collect(),
    }
}

fn rows(config: &SessionConfig) -> Vec<ObjectResult> {
    let catalog = objects::catalog();
    let next = AtomicUsize::new(0);
    let out = Mutex::new(Vec::new());
    std::thread::scope(|s| {
        for _ in 0..2 {
            s.spawn(|| loop {
                let i = next.fetch_add(1, Ordering::Relaxed);
                let Some(object) = catalog.get(i) else { break };
                let row = evaluate_object(object, config).expect("evaluation");
                out.lock().unwrap().push((i, row));
            });
        }
    });
    let mut rows = out.into_inner().unwrap();
    rows.sort_by_key(|(i, _)| *i);
    rows.into_iter().map(|(_, r)| r).collect()
}

/// Mean and 95 % half-width of the per-seed rates.
fn interval(rates: &[f64]) -> (f64, f64) {
    let n = rates.len() as f64;
    let mean = rates.iter().sum::<f64>() / n;
    if rates.len() < 2 {
        return (mean, f64::NAN);
    }
    let var = rates.iter().map(|r| (r - mean) * (r - mean)).sum::<f64>() / (n - 1.0);
    (mean, T95[(rates.len() - 2).min(9)] * (var / n).sqrt())
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let value = |flag: &str| args.iter().position(|a| a == flag).and_then(|i| args.get(i + 1)).cloned();
    let seeds = parse_seeds(&value("--seeds").unwrap_or_else(|| "1-5".into()));
    let trial: TrialSettings =
        serde_json::from_str(&value("--trial").unwrap_or_else(|| "{}".into())).expect("--trial JSON");
    trial.validate().expect("--trial settings");
    let totals_only = args.iter().any(|a| a == "--totals");
    println!("trial settings: {}", serde_json::to_string(&trial).unwrap());

    let blocks = [Block::NoChange, Block::Improved, Block::LittleChange];
    // Per seed: per block (prior, training, marginal, objects) and in total.
    let mut per_seed: Vec<[(Count, Count, Count, u32); 4]> = Vec::new();
    let mut marginal_by_object: Vec<(String, Vec<u32>, Vec<String>)> = Vec::new();
    for &seed in &seeds {
        let config = SessionConfig { seed, params: Params::PAPER, trial, ..SessionConfig::default() };
        let table = rows(&config);
        let mut sums = [(Count::default(), Count::default(), Count::default(), 0u32); 4];
        for r in &table {
            let b = blocks.iter().position(|b| *b == r.block).unwrap();
            for k in [b, 3] {
                sums[k].0 = sums[k].0 + r.prior;
                sums[k].1 = sums[k].1 + r.training;
                sums[k].2 = sums[k].2 + r.marginal;
                sums[k].3 += 1;
            }
        }
        if marginal_by_object.is_empty() {
            marginal_by_object = table.iter().map(|r| (r.name.clone(), Vec::new(), Vec::new())).collect();
        }
        for (m, r) in marginal_by_object.iter_mut().zip(&table) {
            m.1.push(r.marginal.successes);
            m.2.push(format!("{:?}", r.block));
        }
        let t = sums[3];
        println!(
            "seed {seed}: Prior {}/{} {:.2}  Training {}/{} {:.2}  Marginal {}/{} {:.2}  blocks {}/{}/{}",
            t.0.successes,
            t.0.picks,
            t.0.rate(),
            t.1.successes,
            t.1.picks,
            t.1.rate(),
            t.2.successes,
            t.2.picks,
            t.2.rate(),
            sums[0].3,
            sums[1].3,
            sums[2].3
        );
        per_seed.push(sums);
    }

    // The paper's figures per block (its own block membership) and in total.
    let mut paper = [(Count::default(), Count::default(), Count::default(), 0u32); 4];
    for (i, row) in PAPER_TABLE1.iter().enumerate() {
        // The paper lists 9 objects in its top block, 12 in the improved one, 9 in the last (catalog order).
        let b = if i < 9 {
            0
        } else if i < 21 {
            1
        } else {
            2
        };
        for k in [b, 3] {
            paper[k].0 = paper[k].0 + row.prior;
            paper[k].1 = paper[k].1 + row.training;
            paper[k].2 = paper[k].2 + row.marginal;
            paper[k].3 += 1;
        }
    }
    let names = ["Delta = 0; training = 3", "Delta >= 2", "Delta <= 1", "Total"];
    println!(
        "\n{} seeds ({:?}); mean rate over the seeds +- 95 % half-width; the paper's Baxter beside it",
        seeds.len(),
        seeds
    );
    println!(
        "{:<24} {:>9} {:>17} {:>17} {:>17}   {:>8} {:>8} {:>8}",
        "block", "objects", "Prior", "Training", "Marginal", "paper P", "paper T", "paper M"
    );
    for k in if totals_only { vec![3] } else { vec![0, 1, 2, 3] } {
        let col = |f: fn(&(Count, Count, Count, u32)) -> Count| {
            let rates: Vec<f64> = per_seed.iter().filter(|s| s[k].3 > 0).map(|s| f(&s[k]).rate()).collect();
            if rates.is_empty() {
                return "-".to_string();
            }
            let (m, h) = interval(&rates);
            format!("{m:.2} +- {h:.2}")
        };
        let objects = per_seed.iter().map(|s| s[k].3).sum::<u32>() as f64 / per_seed.len() as f64;
        println!(
            "{:<24} {:>9.1} {:>17} {:>17} {:>17}   {:>8.2} {:>8.2} {:>8.2}",
            names[k],
            objects,
            col(|s| s.0),
            col(|s| s.1),
            col(|s| s.2),
            paper[k].0.rate(),
            paper[k].1.rate(),
            paper[k].2.rate()
        );
    }
    if !totals_only {
        println!("\nMarginal successes of 10 per seed, and the block each seed put the object in:");
        for (name, m, b) in &marginal_by_object {
            println!("{name:<20} {m:?} {}", b.join(","));
        }
    }
}
