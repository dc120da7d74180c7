//! The `grasp-bandit` binary: policy, replay, study; their JSON, provenance and errors (docs/cli.md).
#![cfg(not(target_arch = "wasm32"))]
#![cfg(feature = "cli")]

use std::io::Write;
use std::ops::ControlFlow;
use std::path::PathBuf;

use grasp_bandit::bandit::Params;
use grasp_bandit::study::{run_study, StudyConfig};

use crate::cli_support::{
    as_json, assert_bad_input, assert_io_failure, assert_produced_by, assert_usage_error, grasp_bandit,
    grasp_bandit_within, split_provenance, stdout_json, CHECK_LIMIT,
};

fn temp_file(name: &str, contents: &str) -> PathBuf {
    let path = std::env::temp_dir().join(format!("grasp-bandit-cli-{}-{name}", std::process::id()));
    std::fs::File::create(&path).unwrap().write_all(contents.as_bytes()).unwrap();
    path
}

#[test]
fn policy_json_is_the_spec_table() {
    let (json, produced_by) = split_provenance(stdout_json(&grasp_bandit(&["policy", "--json"])));
    assert_produced_by(&produced_by, &["policy", "--json"]);
    assert_eq!(
        produced_by["settings"],
        serde_json::json!({"k": 0.7, "accept": 0.7, "reject": 0.95, "epsilon": 0.2, "max_count": 8})
    );
    let table = json["table"].as_array().unwrap();
    assert_eq!(table.len(), 9);
    assert_eq!(table[0][1], "reject");
    assert_eq!(table[3][0], "accept");
    assert_eq!(table[1][2], "continue");
    assert_eq!(table[8][8], "reject");
    let (explicit, _) = split_provenance(stdout_json(&grasp_bandit(&[
        "policy",
        "--k",
        "0.7",
        "--accept",
        "0.7",
        "--reject",
        "0.95",
        "--epsilon",
        "0.2",
        "--max-count",
        "8",
        "--json",
    ])));
    assert_eq!(explicit, json);
}

#[test]
fn policy_table_prints_the_letters() {
    let output = grasp_bandit(&["policy"]);
    assert!(output.status.success());
    let text = String::from_utf8(output.stdout).unwrap();
    assert!(text.lines().any(|l| l.trim_start().starts_with("3 | A a . . . R R R R")), "{text}");
}

#[test]
fn policy_rejects_bad_parameters() {
    // A number the library rejects: one line. Not a number, or no such flag: clap's usage error in full.
    assert_bad_input(&grasp_bandit(&["policy", "--reject", "1.5"]), "parameter reject = 1.5 must be in (0, 1)");
    assert_usage_error(&grasp_bandit(&["policy", "--k", "abc"]), &["invalid value 'abc' for '--k <K>'"]);
    assert_usage_error(&grasp_bandit(&["policy", "--frobnicate"]), &["unexpected argument '--frobnicate'", "Usage:"]);
}

const PARAMS: &str = r#""params": {"k": 0.7, "accept": 0.7, "reject": 0.95, "epsilon": 0.2, "max_tries": 50}"#;

#[test]
fn replay_follows_the_recorded_outcomes() {
    let input = format!(
        r#"{{"algorithm": "pcb", {PARAMS}, "prior": [0.9, 0.8, 0.1], "outcomes": [[0], [1, 1, 1], []], "seed": 1}}"#
    );
    let path = temp_file("replay.json", &input);
    let args = ["replay", "--input", path.to_str().unwrap(), "--json"];
    let (json, produced_by) = split_provenance(stdout_json(&grasp_bandit(&args)));
    assert_eq!(json, serde_json::json!({"pulls": [0, 1, 1, 1], "decision": {"kind": "accepted", "arm": 1}}));
    assert_produced_by(&produced_by, &args);
    assert_eq!(produced_by["seeds"], serde_json::json!([1]));
    assert_eq!(produced_by["params"]["max_tries"], 50);
    assert_eq!(produced_by["settings"], serde_json::json!({"algorithm": "pcb", "arms": 3}));
    // --seed overrides the request's.
    let (_, overridden) = split_provenance(stdout_json(&grasp_bandit(&[&args[..], &["--seed", "9"]].concat())));
    assert_eq!(overridden["seeds"], serde_json::json!([9]));
    // The text names the decision as the JSON does.
    let text = String::from_utf8(grasp_bandit(&args[..3]).stdout).unwrap();
    assert!(text.contains("pulls: 0 1 1 1") && text.contains("decision: accepted arm 1"), "{text}");
}

#[test]
fn replay_reports_bad_input_in_one_line() {
    let unknown = temp_file(
        "unknown.json",
        &format!(r#"{{"algorithm": "greedy", {PARAMS}, "prior": [0.5], "outcomes": [[1]]}}"#),
    );
    assert_bad_input(&grasp_bandit(&["replay", "--input", unknown.to_str().unwrap()]), "greedy");
    let malformed = temp_file("malformed.json", "{\"algorithm\": \"pcb\",");
    assert_bad_input(&grasp_bandit(&["replay", "--input", malformed.to_str().unwrap()]), "malformed");
    let short = temp_file(
        "short.json",
        &format!(r#"{{"algorithm": "ocb", {PARAMS}, "prior": [0.5, 0.4], "outcomes": [[1, 1], [0]]}}"#),
    );
    assert_bad_input(&grasp_bandit(&["replay", "--input", short.to_str().unwrap()]), "arm 0 is pulled 3 times");
    assert_io_failure(&grasp_bandit(&["replay", "--input", "/nonexistent/replay.json"]), "cannot read");
}

#[test]
fn parallel_cli_study_equals_the_golden_sequential_study() {
    let args = ["study", "--runs", "50", "--seed", "7", "--json"];
    let (report, produced_by) = split_provenance(stdout_json(&grasp_bandit(&args)));
    let golden: serde_json::Value =
        serde_json::from_str(include_str!("golden/study_paper20_runs50_seed7.json")).unwrap();
    assert_eq!(report, golden);
    assert_produced_by(&produced_by, &args);
    assert_eq!(produced_by["seeds"], serde_json::json!([7]));
    assert_eq!(produced_by["settings"], serde_json::json!({"runs": 50, "family": "paper20"}));
    let paper = serde_json::json!({"k": 0.7, "accept": 0.7, "reject": 0.95, "epsilon": 0.2, "max_tries": 50});
    assert_eq!(produced_by["params"], paper);
}

#[test]
fn study_marks_the_prior_qualities_the_paper_does_not_use() {
    let output = grasp_bandit(&["study", "--runs", "20", "--seed", "1", "--json"]);
    let json = stdout_json(&output);
    for row in json["results"].as_array().unwrap() {
        let extension = matches!(row["prior_quality"].as_u64(), Some(1 | 5));
        assert_eq!(row["extension"], extension, "{row}");
    }
    let table = String::from_utf8(grasp_bandit(&["study", "--runs", "20", "--seed", "1"]).stdout).unwrap();
    let pcb: Vec<&str> = table.lines().filter(|l| l.starts_with("pcb ")).collect();
    assert_eq!(pcb.len(), 3, "{table}");
    assert!(!pcb[0].contains('*') && pcb[1].contains("1 *") && pcb[2].contains("5 *"), "{table}");
    assert!(table.contains("* an extension: the paper's runs use prior quality e = 0"), "{table}");
    let help = String::from_utf8(grasp_bandit(&["study", "--help"]).stdout).unwrap();
    assert!(help.contains("only e = 0, no prior knowledge, is the paper's setting; e = 1 and 5 are an extension"));
}

#[test]
fn study_takes_the_bandit_parameters() {
    let args = ["study", "--runs", "30", "--seed", "4", "--max-tries", "12", "--k", "0.6", "--json"];
    let (report, produced_by) = split_provenance(stdout_json(&grasp_bandit(&args)));
    assert_eq!(
        produced_by["params"],
        serde_json::json!({"k": 0.6, "accept": 0.7, "reject": 0.95, "epsilon": 0.2, "max_tries": 12})
    );
    let config = StudyConfig {
        runs: 30,
        seed: 4,
        params: Params { k: 0.6, max_tries: 12, ..Params::PAPER },
        ..StudyConfig::default()
    };
    assert_eq!(report, as_json(&run_study(&config, |_, _| ControlFlow::Continue(())).unwrap()));
    // PCB, OCB, OCB-tight and HDoC get the budget of --max-tries.
    let pcb = report["results"].as_array().unwrap().iter().find(|r| r["algorithm"] == "pcb").unwrap();
    assert_eq!(pcb["budget"], 12);
    assert!(pcb["mean_pulls"].as_f64().unwrap() <= 12.0);
    assert_bad_input(&grasp_bandit(&["study", "--epsilon", "-1"]), "parameter epsilon = -1");
    assert_bad_input(&grasp_bandit(&["study", "--max-tries", "0"]), "max_tries");
}

#[test]
fn study_writes_the_figure_and_a_table() {
    let svg = std::env::temp_dir().join(format!("grasp-bandit-cli-{}-fig4.svg", std::process::id()));
    let output = grasp_bandit(&[
        "study",
        "--runs",
        "30",
        "--seed",
        "2",
        "--family",
        "uniform50",
        "--svg",
        svg.to_str().unwrap(),
    ]);
    assert!(output.status.success(), "{}", String::from_utf8_lossy(&output.stderr));
    let table = String::from_utf8(output.stdout).unwrap();
    assert!(table.contains("ocb-tight") && table.contains("thompson") && table.contains("uniform50"), "{table}");
    let figure = std::fs::read_to_string(&svg).unwrap();
    assert!(figure.starts_with("<svg") && figure.contains("thompson") && figure.contains("hdoc"));
    assert!(figure.matches("<polyline").count() >= 2, "Thompson and Uniform curves");
    let labels = |text: &str| figure.lines().filter(|l| *l == text).count();
    assert_eq!([labels("e=0"), labels("e=1 (ext.)"), labels("e=5 (ext.)")], [3, 3, 3], "PCB, OCB, OCB-tight");
}

#[test]
fn study_rejects_bad_arguments() {
    assert_bad_input(&grasp_bandit(&["study", "--runs", "0"]), "at least one run");
    assert_usage_error(
        &grasp_bandit(&["study", "--family", "paper21"]),
        &["invalid value 'paper21' for '--family <FAMILY>'", "[possible values: paper20, uniform50]", "'paper20'"],
    );
    // The figure's folder is checked before the runs start: four billion of them would take years.
    let huge = grasp_bandit_within(&["study", "--runs", "4000000000", "--svg", "/nonexistent/dir/f.svg"], CHECK_LIMIT);
    assert_io_failure(&huge, "cannot write /nonexistent/dir/f.svg");
}
