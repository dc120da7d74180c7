//! The command line says what is wrong (docs/cli.md, "Exit codes"): clap's usage errors and help in full,
//! value lists from the library's enums, one help text per shared flag, one line for bad values, exit code 1
//! for I/O; and `pick`, whose table names stages and reasons as its JSON does.
#![cfg(not(target_arch = "wasm32"))]
#![cfg(feature = "cli")]

use crate::cli_support::{
    assert_bad_input, assert_io_failure, assert_produced_by, assert_usage_error, grasp_bandit, grasp_bandit_within,
    split_provenance, stdout_json, CHECK_LIMIT,
};
use grasp_bandit::bandit::{Algorithm, OutcomeKind};
use grasp_bandit::study::Family;
use grasp_bandit::trial::{FailureReason, Stage};

const SUBCOMMANDS: [&str; 12] = [
    "objects",
    "policy",
    "replay",
    "scan",
    "study",
    "table1",
    "compare",
    "pick",
    "oracle",
    "oracle-bandit",
    "merge",
    "settings",
];

fn stdout(output: &std::process::Output) -> String {
    String::from_utf8(output.stdout.clone()).unwrap()
}

#[test]
fn no_arguments_prints_the_whole_help_with_exit_code_2() {
    let output = grasp_bandit(&[]);
    let stderr = String::from_utf8_lossy(&output.stderr);
    assert_eq!(output.status.code(), Some(2), "{stderr}");
    assert!(stderr.contains("Usage: grasp-bandit <COMMAND>"), "{stderr}");
    for command in SUBCOMMANDS {
        assert!(stderr.lines().any(|l| l.trim_start().starts_with(&format!("{command} "))), "{command} in {stderr}");
    }
}

#[test]
fn a_missing_argument_is_named() {
    assert_usage_error(
        &grasp_bandit(&["pick", "--object", "ruler"]),
        &["the following required arguments were not provided:", "--arm <ARM>", "Usage: grasp-bandit pick"],
    );
    assert_usage_error(
        &grasp_bandit(&["oracle", "--object", "ruler"]),
        &["--trials-per-arm <N>", "--out <FILE>", "Usage: grasp-bandit oracle"],
    );
    assert_usage_error(&grasp_bandit(&["pick", "--object", "ruler", "--cell", "3", "4"]), &["--orientation <O>"]);
    assert_usage_error(&grasp_bandit(&["replay"]), &["--input <FILE>"]);
}

#[test]
fn help_and_version_exit_with_0() {
    let version = grasp_bandit(&["--version"]);
    assert_eq!(version.status.code(), Some(0));
    assert_eq!(stdout(&version).trim(), format!("grasp-bandit {}", env!("CARGO_PKG_VERSION")));
    for args in [&["--help"][..], &["help"], &["help", "table1"], &["table1", "--help"], &["pick", "-h"]] {
        let output = grasp_bandit(args);
        assert_eq!(output.status.code(), Some(0), "{args:?}");
        assert!(stdout(&output).contains("Usage: grasp-bandit"), "{args:?}");
        assert!(output.stderr.is_empty(), "{args:?}");
    }
}

/// The options of a subcommand's `-h`: (flag, description) per option line.
fn options(command: &str) -> Vec<(String, String)> {
    let help = stdout(&grasp_bandit(&[command, "-h"]));
    help.lines()
        .map(str::trim_start)
        .filter(|l| l.starts_with('-'))
        .map(|l| {
            let (flag, description) = l.split_once("  ").unwrap_or((l, ""));
            (flag.to_owned(), description.trim().to_owned())
        })
        .collect()
}

#[test]
fn every_flag_has_a_description() {
    for command in SUBCOMMANDS {
        let options = options(command);
        // merge takes only its part files (a positional argument): the whole run's flags are in them.
        assert!(options.len() >= 2 || command == "merge", "{command}: {options:?}");
        for (flag, description) in &options {
            assert!(!description.is_empty(), "{command} {flag} has no description");
        }
    }
}

#[test]
fn seed_is_the_same_everywhere() {
    // replay is the exception docs/cli.md names: its request carries the seed, --seed only overrides it.
    let seeded = ["scan", "study", "table1", "compare", "pick", "oracle"];
    let seeds: Vec<(String, String)> = seeded
        .iter()
        .map(|c| options(c).into_iter().find(|(flag, _)| flag == "--seed <SEED>").expect("--seed"))
        .collect();
    assert!(seeds[0].1.ends_with("[default: 0]"), "{:?}", seeds[0]);
    for (command, seed) in seeded.iter().zip(&seeds) {
        assert_eq!(seed, &seeds[0], "{command}");
    }
    // The bandit parameters too, where they are taken.
    let params = |c: &str| -> Vec<(String, String)> {
        options(c)
            .into_iter()
            .filter(|(f, _)| {
                ["--k", "--accept", "--reject", "--epsilon"].iter().any(|p| f.starts_with(&format!("{p} ")))
            })
            .collect()
    };
    for command in ["study", "table1", "compare"] {
        assert_eq!(params(command), params("policy"), "{command}");
    }
    assert_eq!(params("policy").len(), 4);
}

#[test]
fn algorithms_and_families_are_value_lists_with_suggestions() {
    let algorithms = Algorithm::ALL.map(Algorithm::name).join(", ");
    let families = Family::ALL.map(Family::name).join(", ");
    let table1 = options("table1");
    let algorithm = table1.iter().find(|(f, _)| f.starts_with("--algorithm ")).unwrap();
    assert!(algorithm.1.contains(&format!("[possible values: {algorithms}]")), "{algorithm:?}");
    let study = options("study");
    let family = study.iter().find(|(f, _)| f.starts_with("--family ")).unwrap();
    assert!(family.1.contains(&format!("[possible values: {families}]")), "{family:?}");
    assert_usage_error(
        &grasp_bandit(&["table1", "--algorithm", "thomson"]),
        &["invalid value 'thomson' for '--algorithm <ALGORITHM>'", "tip: a similar value exists: 'thompson'"],
    );
    assert_usage_error(
        &grasp_bandit(&["compare", "--algorithms", "pcb,ocb-tigth"]),
        &["invalid value 'ocb-tigth'", "tip: a similar value exists: 'ocb-tight'"],
    );
    assert_usage_error(&grasp_bandit(&["study", "--family", "uniform"]), &["tip: a similar value exists: 'uniform50'"]);
}

#[test]
fn names_the_cli_prints_are_the_json_names() {
    let stages = [Stage::Descend, Stage::Close, Stage::Lift, Stage::Shake, Stage::Release, Stage::Done];
    for stage in stages {
        assert_eq!(serde_json::to_value(stage).unwrap(), stage.name());
    }
    let reasons =
        [FailureReason::Missed, FailureReason::SlippedOnLift, FailureReason::DroppedInShake, FailureReason::Stuck];
    for reason in reasons {
        assert_eq!(serde_json::to_value(reason).unwrap(), reason.name());
    }
    for kind in [OutcomeKind::Accepted, OutcomeKind::Budget, OutcomeKind::Exhausted] {
        assert_eq!(serde_json::to_value(kind).unwrap(), kind.name());
    }
}

#[test]
fn pick_table_and_json_agree() {
    // Arm 733 of the brush fails in several ways (README).
    let args = ["pick", "--object", "brush", "--arm", "733", "--seed", "1", "--trials", "6", "--json"];
    let (report, produced_by) = split_provenance(stdout_json(&grasp_bandit(&args)));
    assert_produced_by(&produced_by, &args);
    assert_eq!(produced_by["seeds"], serde_json::json!([1]));
    let trial = crate::cli_support::as_json(&grasp_bandit::trial::TrialSettings::default());
    assert_eq!(
        produced_by["settings"],
        serde_json::json!({"object": "brush", "arm": 733, "trials": 6, "trial": trial})
    );
    let table = stdout(&grasp_bandit(&args[..9]));
    let rows: Vec<&str> = table.lines().filter(|l| l.trim_start().starts_with("seed ")).collect();
    let trials = report["trials"].as_array().unwrap();
    assert_eq!(rows.len(), trials.len(), "{table}");
    for (row, trial) in rows.iter().zip(trials) {
        let words: Vec<&str> = row.split_whitespace().collect();
        assert_eq!(words[2], if trial["success"] == true { "success" } else { "failure" }, "{row}");
        assert_eq!(words[4], trial["stage"].as_str().unwrap(), "{row}");
        assert_eq!(words[5], trial["reason"].as_str().unwrap_or("-"), "{row}");
    }
}

#[test]
fn bad_values_are_one_line_with_exit_code_2() {
    assert_bad_input(&grasp_bandit(&["pick", "--object", "teapot", "--arm", "1"]), "unknown object id `teapot`");
    assert_bad_input(&grasp_bandit(&["pick", "--object", "ruler", "--arm", "5000"]), "arm id 5000 is out of range");
    assert_bad_input(&grasp_bandit(&["pick", "--object", "ruler", "--cell", "21", "0", "--orientation", "0"]), "21");
    let out = std::env::temp_dir().join(format!("grasp-bandit-cli-{}-oracle.json", std::process::id()));
    let out = out.to_str().unwrap();
    assert_bad_input(
        &grasp_bandit(&["oracle", "--object", "ruler", "--trials-per-arm", "0", "--out", out]),
        "at least 1",
    );
    assert!(!std::path::Path::new(out).exists(), "a refused command writes no file");
}

#[test]
fn an_unwritable_oracle_file_fails_before_the_picks() {
    // A billion picks per arm would never end: the path must be refused first.
    let args = ["oracle", "--object", "ruler", "--trials-per-arm", "1000000000", "--out", "/nonexistent/dir/o.json"];
    assert_io_failure(&grasp_bandit_within(&args, CHECK_LIMIT), "cannot write /nonexistent/dir/o.json");
}

#[test]
fn an_oracle_dir_without_maps_is_bad_input_before_any_pick() {
    // A typo in the path used to run the whole comparison and print no regret.
    let dir = std::env::temp_dir().join(format!("grasp-bandit-cli-{}-oracle-dir", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let dir_text = dir.to_str().unwrap();
    for command in ["compare", "oracle-bandit"] {
        let missing = grasp_bandit_within(&[command, "--oracle-dir", "no/such/dir"], CHECK_LIMIT);
        assert_bad_input(&missing, "--oracle-dir no/such/dir: no such directory");
        let empty = grasp_bandit_within(&[command, "--oracle-dir", dir_text], CHECK_LIMIT);
        assert_bad_input(&empty, &format!("--oracle-dir {dir_text}: holds no oracle maps"));
    }
    // Maps, but none of the objects compared: the regret column would be empty too.
    std::fs::write(dir.join("ruler.json"), "{}").unwrap();
    let other = grasp_bandit_within(&["compare", "--objects", "mug", "--oracle-dir", dir_text], CHECK_LIMIT);
    assert_bad_input(&other, "holds no oracle map of the chosen objects");
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn trial_settings_are_checked_before_any_pick() {
    // Both would run 30 objects' picks if accepted; a usage error names the flag and what is wrong.
    let unknown = grasp_bandit_within(&["table1", "--trial", r#"{"servo_noise": 0}"#], CHECK_LIMIT);
    assert_usage_error(&unknown, &["--trial", "no trial setting \"servo_noise\"", "servo_noise_m"]);
    let weak = grasp_bandit_within(&["table1", "--trial", r#"{"grip_force_n": -1}"#], CHECK_LIMIT);
    assert_usage_error(&weak, &["--trial", "grip_force_n"]);
    // An f32 setting is written as given, not as its widened f64 (1.600000023841858).
    let fast = grasp_bandit_within(&["table1", "--trial", r#"{"speed_ratio": 1.6}"#], CHECK_LIMIT);
    assert_usage_error(&fast, &["trial setting `speed_ratio` = 1.6 is invalid: above 0 and at most 1"]);
    let junk = grasp_bandit_within(&["table1", "--trial", "rubber"], CHECK_LIMIT);
    assert_usage_error(&junk, &["--trial", "not a JSON object"]);
}

/// `--out FILE` on every command keeps exactly what it prints, as text and as JSON.
#[test]
fn out_keeps_what_every_command_prints() {
    let dir = std::env::temp_dir().join(format!("grasp-bandit-out-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let file = dir.join("out.txt");
    let file_text = file.to_str().unwrap();
    let replay = dir.join("replay.json");
    // docs/cli.md's replay request.
    let request = r#"{"algorithm": "pcb", "params": {"k": 0.7, "accept": 0.7, "reject": 0.95, "epsilon": 0.2,
        "max_tries": 50}, "prior": [0.9, 0.8, 0.1], "outcomes": [[0], [1, 1, 1], []], "seed": 1}"#;
    std::fs::write(&replay, request).unwrap();
    let replay_text = replay.to_str().unwrap();
    let commands: [&[&str]; 9] = [
        &["objects"],
        &["settings"],
        &["policy", "--max-count", "3"],
        &["replay", "--input", replay_text],
        &["scan", "--object", "ruler", "--seed", "1"],
        &["study", "--runs", "3"],
        &["pick", "--object", "ruler", "--arm", "882", "--trials", "2"],
        &["compare", "--algorithms", "pcb", "--objects", "ruler", "--seed", "1"],
        &["oracle-bandit", "--runs", "2", "--algorithms", "pcb", "--objects", "ruler,mug", "--k", "0.8"],
    ];
    for command in commands {
        for json in [false, true] {
            let mut args = command.to_vec();
            if json {
                args.push("--json");
            }
            args.extend(["--out", file_text]);
            let output = grasp_bandit(&args);
            assert!(output.status.success(), "{args:?}: {}", String::from_utf8_lossy(&output.stderr));
            assert_eq!(std::fs::read(&file).unwrap(), output.stdout, "{args:?}: the file is what was printed");
            if json && command[0] == "oracle-bandit" {
                // docs/cli.md promises oracle-bandit the bandit parameters.
                let document: serde_json::Value = serde_json::from_slice(&output.stdout).unwrap();
                assert_eq!(document["produced_by"]["params"]["k"], 0.8);
                assert_eq!(document["config"]["params"]["k"], 0.8);
            }
            std::fs::remove_file(&file).unwrap();
        }
    }
    std::fs::remove_dir_all(&dir).unwrap();
}
