//! `grasp-bandit table1` and `compare`: the library's protocol, over one seed or several, the JSON of
//! docs/cli.md with its provenance, and errors. Few objects and seeds: every row runs up to 70 physics picks.
#![cfg(not(target_arch = "wasm32"))]
#![cfg(feature = "cli")]

use crate::cli_support::{
    as_json, assert_bad_input, assert_io_failure, assert_produced_by, assert_usage_error, grasp_bandit,
    grasp_bandit_within, split_provenance, stdout_json, CHECK_LIMIT,
};
use grasp_bandit::bandit::Params;
use grasp_bandit::evaluation::{evaluate_object, Table1, Table1OverSeeds};
use grasp_bandit::objects;
use grasp_bandit::session::SessionConfig;
use grasp_bandit::trial::TrialSettings;
use serde_json::{json, Value};

/// The library's Table 1 of `ids` for `config`.
fn library_table1(ids: &[&str], config: &SessionConfig) -> Table1 {
    let rows = ids.iter().map(|id| evaluate_object(&objects::by_id(id).unwrap(), config).unwrap()).collect();
    Table1::from_rows(config, rows)
}

/// The document without `produced_by`, `runs` and `over_seeds`: the plain Table 1 (or comparison) of the
/// first seed.
fn first_run(document: &Value) -> Value {
    let mut first = document.clone();
    for key in ["produced_by", "runs", "over_seeds"] {
        first.as_object_mut().unwrap().remove(key);
    }
    first
}

/// `values`' mean and 95 % half-width with Student's t for n - 1 = 1 degree of freedom (12.706, from the
/// tables): an independent check of the library's interval.
fn two_seed_interval(values: [f64; 2]) -> (f64, f64) {
    let mean = (values[0] + values[1]) / 2.0;
    let sd = ((values[0] - mean).powi(2) + (values[1] - mean).powi(2)).sqrt();
    (mean, 12.706 * sd / 2f64.sqrt())
}

fn assert_interval(summary: &Value, values: [f64; 2]) {
    let (mean, half) = two_seed_interval(values);
    assert_eq!(summary["seeds"], 2);
    assert!((summary["mean"].as_f64().unwrap() - mean).abs() < 1e-12, "{summary} against {values:?}");
    let [low, high] = [0, 1].map(|i| summary["ci95"][i].as_f64().unwrap());
    assert!((high - mean - half).abs() < 1e-3 * half.max(1e-9) + 1e-12, "{summary}: half-width {half}");
    assert!((mean - low - half).abs() < 1e-3 * half.max(1e-9) + 1e-12, "{summary}: half-width {half}");
}

#[test]
fn table1_json_is_the_library_protocol() {
    let args = ["table1", "--seed", "3", "--objects", "whiteout,ruler", "--json"];
    let document = stdout_json(&grasp_bandit(&args));
    let config = SessionConfig { seed: 3, ..SessionConfig::default() };
    let expected = as_json(&library_table1(&["whiteout", "ruler"], &config));
    assert_eq!(first_run(&document), expected);
    assert_eq!(document["runs"], json!([expected]));
    // docs/cli.md's fields: counts as [successes, picks].
    let row = &document["objects"][0];
    assert!(row["name"].is_string() && row["prior"][1] == 10 && row["marginal"][1] == 10);
    assert!(document["totals"]["prior"].is_array());
    // One seed: the means are the totals' rates, with no interval.
    assert_eq!(
        document["over_seeds"]["marginal_rate"],
        json!({"seeds": 1, "mean": expected["totals"]["marginal_rate"], "ci95": null})
    );
    let (_, produced_by) = split_provenance(document);
    assert_produced_by(&produced_by, &args);
    assert_eq!(produced_by["seeds"], json!([3]));
    assert_eq!(produced_by["params"], as_json(&Params::PAPER));
    let trial = as_json(&TrialSettings::default());
    assert_eq!(produced_by["settings"], json!({"algorithm": "pcb", "objects": ["whiteout", "ruler"], "trial": trial}));
}

#[test]
fn table1_over_seeds_has_every_seed_and_the_mean_with_its_interval() {
    let args = ["table1", "--seeds", "1-2", "--objects", "whiteout,triangle-block", "--json"];
    let document = stdout_json(&grasp_bandit(&args));
    let tables: Vec<Table1> = [1, 2]
        .map(|seed| {
            library_table1(&["whiteout", "triangle-block"], &SessionConfig { seed, ..SessionConfig::default() })
        })
        .into();
    assert_eq!(document["runs"], as_json(&tables));
    assert_eq!(first_run(&document), as_json(&tables[0]));
    let over = &document["over_seeds"].clone();
    assert_eq!(*over, as_json(&Table1OverSeeds::new(&tables).unwrap()));
    for (field, rate) in [("prior_rate", 0), ("training_rate", 1), ("marginal_rate", 2)] {
        let rates = [0, 1].map(|i| {
            let t = &tables[i].totals;
            [t.prior_rate, t.training_rate, t.marginal_rate][rate]
        });
        assert_interval(&over[field], rates);
    }
    // The paper's three blocks, each with the objects it held per seed.
    let blocks: Vec<&str> = over["blocks"].as_array().unwrap().iter().map(|b| b["block"].as_str().unwrap()).collect();
    assert_eq!(blocks, ["no_change", "improved", "little_change"]);
    let objects: f64 = over["blocks"].as_array().unwrap().iter().map(|b| b["objects"]["mean"].as_f64().unwrap()).sum();
    assert_eq!(objects, 2.0);
    let (_, produced_by) = split_provenance(document);
    assert_produced_by(&produced_by, &args);
    assert_eq!(produced_by["seeds"], json!([1, 2]));
    // The table shows the blocks and each seed.
    let table = String::from_utf8(grasp_bandit(&args[..5]).stdout).unwrap();
    assert!(table.contains("2 seeds: 1 2") && table.contains("Delta >= 2") && table.contains("seed    2:"), "{table}");
    // Each object's mean row beside the paper's, with its block on each seed, and the agreement counts.
    let ids: Vec<&str> = over["objects"].as_array().unwrap().iter().map(|o| o["id"].as_str().unwrap()).collect();
    assert_eq!(ids, ["whiteout", "triangle-block"], "the paper's order");
    assert_eq!(over["objects"][1]["paper_block"], "improved");
    assert_eq!(over["agreement"]["objects"], 2);
    // The whiteout's Prior 10/10 and the triangle block's 0/10 on the paper's robot.
    assert_eq!(over["agreement"]["paper_prior_neither_none_nor_all"], 0);
    let whiteout =
        tables.iter().map(|t| t.objects.iter().find(|r| r.id == "whiteout").unwrap().block).collect::<Vec<_>>();
    assert_eq!(over["objects"][0]["blocks"], as_json(&whiteout));
    assert!(table.contains("Triangle Block") && table.contains("in the paper's block:"), "{table}");
}

#[test]
fn table1_takes_the_bandit_parameters() {
    let args = ["table1", "--seed", "5", "--objects", "ruler", "--max-tries", "4", "--reject", "0.9", "--json"];
    let (document, produced_by) = split_provenance(stdout_json(&grasp_bandit(&args)));
    let params = Params { max_tries: 4, reject: 0.9, ..Params::PAPER };
    assert_eq!(produced_by["params"], as_json(&params));
    let expected = library_table1(&["ruler"], &SessionConfig { seed: 5, params, ..SessionConfig::default() });
    assert!(expected.totals.training.picks <= 4);
    assert_eq!(document["runs"][0], as_json(&expected));
}

#[test]
fn bad_input_is_one_line_and_exit_code_2() {
    // Values the library rejects, before any pick.
    assert_bad_input(&grasp_bandit(&["table1", "--objects", "teapot"]), "unknown object id `teapot`");
    assert_bad_input(&grasp_bandit(&["table1", "--accept", "1"]), "parameter accept = 1 must be in (0, 1)");
    assert_bad_input(&grasp_bandit(&["compare", "--k", "0"]), "parameter k = 0 must be in (0, 1)");
    assert_bad_input(&grasp_bandit(&["compare", "--max-tries", "0"]), "max_tries");
    // What clap rejects: its usage error in full.
    assert_usage_error(&grasp_bandit(&["table1", "--seed", "-1"]), &["invalid value '-1' for '--seed <SEED>'"]);
    assert_usage_error(&grasp_bandit(&["table1", "--seeds", "3-1"]), &["'--seeds <LIST>'", "the range 3-1 is empty"]);
    assert_usage_error(&grasp_bandit(&["table1", "--seeds", "1,2,1"]), &["seed 1 is listed twice"]);
    assert_usage_error(&grasp_bandit(&["table1", "--seeds", "0-5000"]), &["at most 1000 seeds"]);
    assert_usage_error(
        &grasp_bandit(&["table1", "--seed", "1", "--seeds", "1-3"]),
        &["the argument '--seed <SEED>' cannot be used with '--seeds <LIST>'"],
    );
    assert_usage_error(&grasp_bandit(&["compare", "--algorithms", "pcb,greedy"]), &["invalid value 'greedy'"]);
}

#[test]
fn output_paths_fail_before_the_picks() {
    // All 30 objects over 1000 seeds would run for days: the path must be refused first, with exit code 1.
    let many = ["--seeds", "1-1000"];
    let table1 =
        grasp_bandit_within(&[&["table1", "--out", "/nonexistent/dir/t.json"][..], &many].concat(), CHECK_LIMIT);
    assert_io_failure(&table1, "cannot write /nonexistent/dir/t.json");
    let compare =
        grasp_bandit_within(&[&["compare", "--svg", "/nonexistent/dir/c.svg"][..], &many].concat(), CHECK_LIMIT);
    assert_io_failure(&compare, "cannot write /nonexistent/dir/c.svg");
}

#[test]
fn compare_over_seeds_summarises_each_algorithm_on_the_same_objects() {
    let args = ["compare", "--seeds", "1,2", "--objects", "whiteout", "--algorithms", "pcb,uniform", "--json"];
    let document = stdout_json(&grasp_bandit(&args));
    let runs = document["runs"].as_array().unwrap();
    assert_eq!(runs.iter().map(|r| r["seed"].as_u64().unwrap()).collect::<Vec<_>>(), [1, 2]);
    assert_eq!(first_run(&document), runs[0]);
    // Each seed's comparison is the one-seed run of that seed.
    let (second, _) = split_provenance(stdout_json(&grasp_bandit(&[
        "compare",
        "--seed",
        "2",
        "--objects",
        "whiteout",
        "--algorithms",
        "pcb,uniform",
        "--json",
    ])));
    assert_eq!(runs[1], first_run(&second));
    for run in runs {
        let algorithms = run["algorithms"].as_array().unwrap();
        assert_eq!(algorithms.len(), 2);
        // Same objects and seed: the Prior column is the same grasp and the same picks for every algorithm.
        assert_eq!(algorithms[0]["prior"], algorithms[1]["prior"]);
        // Uniform spends its whole budget; PCB stops as soon as it can.
        assert_eq!(algorithms[1]["mean_training_picks"], 50.0);
        assert!(algorithms[0]["mean_training_picks"].as_f64().unwrap() <= 50.0);
    }
    let over = document["over_seeds"]["algorithms"].as_array().unwrap();
    assert_eq!(over.iter().map(|a| a["algorithm"].as_str().unwrap()).collect::<Vec<_>>(), ["pcb", "uniform"]);
    for (i, summary) in over.iter().enumerate() {
        let per_seed = |field: &str| [0, 1].map(|s| runs[s]["algorithms"][i][field].as_f64().unwrap());
        assert_interval(&summary["marginal_rate"], per_seed("marginal_rate"));
        assert_interval(&summary["mean_training_picks"], per_seed("mean_training_picks"));
        assert_eq!(summary["mean_oracle_regret"], Value::Null, "no --oracle-dir");
    }
    let (_, produced_by) = split_provenance(document);
    assert_produced_by(&produced_by, &args);
    assert_eq!(produced_by["seeds"], json!([1, 2]));
    assert_eq!(
        produced_by["settings"],
        json!({"algorithms": ["pcb", "uniform"], "objects": ["whiteout"], "oracle_dir": null,
            "trial": as_json(&TrialSettings::default())})
    );
}
