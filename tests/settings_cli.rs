//! `grasp-bandit settings` and the trial settings' table: the table covers every field of `TrialSettings`
//! with its default, its ranges are the ones `validate` applies, docs/cli.md's generated section is the
//! table, and the CSV and JSON outputs carry the same rows.

use crate::cli_support::{grasp_bandit, stdout_json};
use grasp_bandit::trial::{trial_setting_rows, Allowed, TrialSettings, TRIAL_SETTING_TABLE};

/// The section of docs/cli.md between the `settings-table` markers.
fn doc_section() -> String {
    let doc = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/docs/cli.md")).unwrap();
    let after = doc.split_once("<!-- settings-table:begin").expect("begin marker").1;
    let body = after.split_once("-->").expect("end of the begin marker").1;
    body.split_once("<!-- settings-table:end -->").expect("end marker").0.trim().to_owned()
}

#[test]
fn the_doc_lists_the_table() {
    let out = grasp_bandit(&["settings", "--format", "markdown"]);
    assert!(out.status.success());
    let printed = String::from_utf8(out.stdout).unwrap();
    assert_eq!(
        doc_section(),
        printed.trim(),
        "docs/cli.md's settings table is not `grasp-bandit settings --format markdown`: paste its output between \
         the markers"
    );
    // And the Markdown names every row of the library's table.
    for spec in TRIAL_SETTING_TABLE {
        assert!(doc_section().contains(&format!("| `{}` |", spec.name)), "{} in the doc", spec.name);
    }
}

#[test]
fn every_field_has_a_row_with_its_default() {
    let defaults = serde_json::to_value(TrialSettings::default()).unwrap();
    let fields = defaults.as_object().unwrap();
    let rows = trial_setting_rows();
    for (field, value) in fields {
        let matching: Vec<_> =
            rows.iter().filter(|r| r.name == field || r.name.starts_with(&format!("{field}["))).collect();
        assert!(!matching.is_empty(), "TrialSettings.{field} has no row in the settings table");
        let from_rows: serde_json::Value = match value {
            serde_json::Value::Array(_) => matching.iter().map(|r| serde_json::to_value(r.default).unwrap()).collect(),
            _ => serde_json::to_value(matching[0].default).unwrap(),
        };
        assert_eq!(&from_rows, value, "{field}'s default");
    }
    assert!(rows.iter().all(|r| fields.contains_key(r.name.split('[').next().unwrap())), "no row without a field");
}

/// A numeric value just inside and just outside each end of each range: `validate` accepts and refuses
/// exactly as the table's row says, naming the row, with the row's words.
#[test]
fn validate_applies_the_tables_ranges() {
    for row in trial_setting_rows() {
        let spec = TRIAL_SETTING_TABLE.iter().find(|s| s.name == row.name).unwrap();
        let Allowed::Range { .. } = spec.allowed else { continue };
        let (lo, hi) = (row.lo.unwrap(), row.hi.unwrap());
        let is_count = matches!(row.default, grasp_bandit::trial::SettingValue::Count(_));
        let with = |v: f32| {
            // A count is a whole number in JSON.
            let v = if is_count { serde_json::json!(v as i64) } else { serde_json::json!(v) };
            let mut json = serde_json::to_value(TrialSettings::default()).unwrap();
            let (field, index) = match row.name.split_once('[') {
                Some((f, i)) => (f, Some(i.trim_end_matches(']').parse::<usize>().unwrap())),
                None => (row.name, None),
            };
            match index {
                Some(i) => json[field][i] = v,
                None => json[field] = v,
            }
            if row.name == "pad_friction_range[0]" {
                // Keep the upper end at or above the lower one, so only the lower end is tested.
                json[field][1] = serde_json::json!(2.0);
            }
            let settings: TrialSettings = serde_json::from_value(json).unwrap();
            settings.validate()
        };
        let step = |v: f32, up: bool| if up { v + v.abs().max(1e-3) * 1e-3 } else { v - v.abs().max(1e-3) * 1e-3 };
        let (below, above) = if is_count { (lo - 1.0, hi + 1.0) } else { (step(lo, false), step(hi, true)) };
        for (value, ok) in [
            (lo, row.lo_inclusive.unwrap()),
            (hi, row.hi_inclusive.unwrap()),
            (below, false),
            (above, false),
            // (NaN has no JSON: `physics_trial` checks that `validate` refuses it.)
        ] {
            match with(value) {
                Ok(()) => assert!(ok, "{} = {value} was accepted", row.name),
                Err(e) => {
                    assert!(!ok, "{} = {value} was refused: {e}", row.name);
                    assert_eq!(e.name, row.name);
                    assert_eq!(e.expected, row.allowed);
                }
            }
        }
    }
}

#[test]
fn json_and_csv_carry_the_same_rows() {
    let json = stdout_json(&grasp_bandit(&["settings", "--json"]));
    let rows = json["settings"].as_array().unwrap();
    assert_eq!(rows.len(), TRIAL_SETTING_TABLE.len());
    assert_eq!(rows, crate::cli_support::as_json(&trial_setting_rows()).as_array().unwrap());
    // docs/cli.md's example row.
    let first = &rows[0];
    for (key, value) in [
        ("name", serde_json::json!("servo_noise_m")),
        ("unit", serde_json::json!("m")),
        ("default", serde_json::json!(0.003)),
        ("allowed", serde_json::json!("0 to 0.02 m")),
        ("lo", serde_json::json!(0.0)),
        ("hi", serde_json::json!(0.02)),
        ("values", serde_json::Value::Null),
        ("basis", serde_json::json!("sourced")),
    ] {
        assert_eq!(first[key], value, "{key}");
    }
    let out = grasp_bandit(&["settings", "--format", "csv"]);
    let mut reader = csv::Reader::from_reader(out.stdout.as_slice());
    let records: Vec<csv::StringRecord> = reader.records().map(Result::unwrap).collect();
    assert_eq!(records.len(), rows.len());
    for (record, row) in records.iter().zip(rows) {
        assert_eq!(&record[0], row["name"].as_str().unwrap());
        assert_eq!(&record[7], row["allowed"].as_str().unwrap());
        if let Some(lo) = row["lo"].as_f64() {
            assert_eq!(record[3].parse::<f32>().unwrap(), lo as f32);
        }
    }
}

/// The records of `args` run once as given and once with `--trial JSON` added (the JSON without
/// `produced_by`, which names the arguments), and the `produced_by.settings.trial` of the second run.
fn with_and_without(args: &[&str], trial: &str) -> (serde_json::Value, serde_json::Value, serde_json::Value) {
    let plain = stdout_json(&grasp_bandit(args));
    let mut changed_args = args.to_vec();
    changed_args.extend(["--trial", trial]);
    let changed = stdout_json(&grasp_bandit(&changed_args));
    let (plain, _) = crate::cli_support::split_provenance(plain);
    let (changed, produced_by) = crate::cli_support::split_provenance(changed);
    (plain, changed, produced_by["settings"]["trial"].clone())
}

/// A 0.05 N squeeze (the default is 9 N) cannot hold the ruler: on every simulating command `--trial`
/// reaches the picks, changes the records, and is named in `produced_by`.
const WEAK: &str = r#"{"grip_force_n": 0.05}"#;

#[test]
fn trial_settings_change_pick_table1_and_compare() {
    let pick = ["pick", "--object", "ruler", "--arm", "882", "--seed", "1", "--trials", "4", "--json"];
    let (plain, weak, trial) = with_and_without(&pick, WEAK);
    assert_ne!(plain["trials"], weak["trials"], "pick: a 0.05 N grip changed nothing");
    assert!(plain["successes"].as_u64().unwrap() > weak["successes"].as_u64().unwrap());
    assert_eq!(trial["grip_force_n"], 0.05);
    // --trial-file reads the same object from a file.
    let path = std::env::temp_dir().join(format!("grasp-bandit-trial-{}.json", std::process::id()));
    std::fs::write(&path, WEAK).unwrap();
    let mut from_file = pick.to_vec();
    let path_text = path.to_str().unwrap();
    from_file.extend(["--trial-file", path_text]);
    let (file_records, _) = crate::cli_support::split_provenance(stdout_json(&grasp_bandit(&from_file)));
    assert_eq!(file_records, weak, "--trial-file and --trial");
    std::fs::remove_file(&path).unwrap();

    let table1 = ["table1", "--objects", "ruler", "--seed", "1", "--json"];
    let (plain, weak, trial) = with_and_without(&table1, WEAK);
    assert_ne!(plain["objects"], weak["objects"], "table1: a 0.05 N grip changed nothing");
    assert_eq!(trial["grip_force_n"], 0.05);

    let compare = ["compare", "--algorithms", "pcb", "--objects", "ruler", "--seed", "1", "--json"];
    let (plain, weak, trial) = with_and_without(&compare, WEAK);
    assert_ne!(plain["rows"], weak["rows"], "compare: a 0.05 N grip changed nothing");
    assert_eq!(trial["grip_force_n"], 0.05);
}

#[test]
fn trial_settings_change_the_oracle_map() {
    // The coarsest timestep keeps the two maps' 900 picks each quick; only the grip differs between them.
    let dir = std::env::temp_dir().join(format!("grasp-bandit-oracle-trial-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let map = |name: &str, trial: &str| {
        let path = dir.join(name);
        let path_text = path.to_str().unwrap().to_owned();
        let args = ["oracle", "--object", "ruler", "--trials-per-arm", "1", "--seed", "1", "--out", &path_text];
        let mut args = args.to_vec();
        args.extend(["--trial", trial]);
        let out = grasp_bandit(&args);
        assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
        serde_json::from_str::<serde_json::Value>(&std::fs::read_to_string(&path).unwrap()).unwrap()
    };
    let coarse = map("coarse.json", r#"{"timestep_s": 0.016666668}"#);
    let weak = map("weak.json", r#"{"timestep_s": 0.016666668, "grip_force_n": 0.05}"#);
    std::fs::remove_dir_all(&dir).unwrap();
    assert_ne!(coarse["rates"], weak["rates"], "oracle: a 0.05 N grip changed nothing");
    assert_eq!(weak["produced_by"]["settings"]["trial"]["grip_force_n"], 0.05);
    assert_eq!(coarse["produced_by"]["settings"]["trial"]["grip_force_n"], 9.0);
}

/// Mistakes a person makes are forgiven or answered with what was meant.
#[test]
fn object_ids_and_lists_forgive_and_suggest() {
    use crate::cli_support::{assert_bad_input, assert_usage_error};
    // Capitals, spaces around list items and underscores for hyphens name the same objects.
    let exact = stdout_json(&grasp_bandit(&["scan", "--object", "garlic-press", "--seed", "2", "--json"]));
    let loose = stdout_json(&grasp_bandit(&["scan", "--object", " Garlic_Press", "--seed", "2", "--json"]));
    let (exact, _) = crate::cli_support::split_provenance(exact);
    let (loose, _) = crate::cli_support::split_provenance(loose);
    assert_eq!(exact, loose, "` Garlic_Press` is `garlic-press`");
    let some = ["oracle-bandit", "--runs", "2", "--algorithms", "pcb", "--json", "--objects"];
    let listed = |list: &str| {
        let mut args = some.to_vec();
        args.push(list);
        let (body, _) = crate::cli_support::split_provenance(stdout_json(&grasp_bandit(&args)));
        body
    };
    assert_eq!(listed("ruler,mug"), listed("Ruler, mug,"), "a list with spaces, capitals and a trailing comma");
    // A typo gets the nearest id, not the list of 30.
    let typo = grasp_bandit(&["pick", "--object", "rular", "--arm", "1"]);
    assert_bad_input(&typo, "unknown object id `rular`; did you mean `ruler`?");
    assert!(!String::from_utf8_lossy(&typo.stderr).contains("brush"), "no list of every id");
    let far = grasp_bandit(&["pick", "--object", "teapot", "--arm", "1"]);
    assert_bad_input(&far, "unknown object id `teapot`; `grasp-bandit objects` lists the ids");
    // A wrong JSON type names its field, as the package does; a misspelt setting gets the nearest name.
    let typed = grasp_bandit(&["table1", "--trial", r#"{"grip_force_n": "4.5"}"#]);
    assert_usage_error(&typed, &[r#"grip_force_n must be a number, got "4.5""#]);
    let pad = grasp_bandit(&["table1", "--trial", r#"{"pad": "soft"}"#]);
    assert_usage_error(&pad, &[r#"pad must be one of "rubber", "hard_round", got "soft""#]);
    let name = grasp_bandit(&["table1", "--trial", r#"{"grip_force": 4}"#]);
    assert_usage_error(&name, &[r#"no trial setting "grip_force" (did you mean "grip_force_n"?)"#]);
}

/// Every (path, text) leaf of a JSON value, as a reader of the CSV expects its cells.
fn leaves(prefix: &str, value: &serde_json::Value, out: &mut Vec<(String, String)>) {
    let path = |k: &str| if prefix.is_empty() { k.to_owned() } else { format!("{prefix}.{k}") };
    match value {
        serde_json::Value::Object(m) => m.iter().for_each(|(k, v)| leaves(&path(k), v, out)),
        serde_json::Value::Array(a) => a.iter().enumerate().for_each(|(i, v)| leaves(&path(&i.to_string()), v, out)),
        serde_json::Value::Null => out.push((prefix.to_owned(), String::new())),
        serde_json::Value::String(s) => out.push((prefix.to_owned(), s.clone())),
        other => out.push((prefix.to_owned(), other.to_string())),
    }
}

/// The CSV of `args` read back: each row's cells by column name.
fn csv_rows(args: &[&str]) -> Vec<std::collections::HashMap<String, String>> {
    let out = grasp_bandit(args);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let mut reader = csv::Reader::from_reader(out.stdout.as_slice());
    let header: Vec<String> = reader.headers().unwrap().iter().map(str::to_owned).collect();
    reader.records().map(|r| header.iter().cloned().zip(r.unwrap().iter().map(str::to_owned)).collect()).collect()
}

/// `--format csv` of table1 (one row per seed and object) and compare (per seed and algorithm), parsed
/// back, is the JSON document's rows: every leaf of every row is its cell.
#[test]
fn csv_parsed_back_is_the_json() {
    let table1 = ["table1", "--objects", "ruler,whiteout", "--seeds", "1-2", "--max-tries", "5"];
    let compare =
        ["compare", "--algorithms", "pcb,uniform", "--objects", "whiteout", "--seeds", "1-2", "--max-tries", "5"];
    for (args, list) in [(&table1[..], "objects"), (&compare[..], "algorithms")] {
        let mut json_args = args.to_vec();
        json_args.push("--json");
        let document = stdout_json(&grasp_bandit(&json_args));
        let mut csv_args = args.to_vec();
        csv_args.extend(["--format", "csv"]);
        let rows = csv_rows(&csv_args);
        let expected: Vec<&serde_json::Value> = document["runs"]
            .as_array()
            .unwrap()
            .iter()
            .flat_map(|run| run[list].as_array().unwrap().iter().map(move |row| (run, row)))
            .map(|(run, row)| {
                assert!(run["seed"].is_u64());
                row
            })
            .collect();
        assert_eq!(rows.len(), expected.len(), "{args:?}: one CSV row per JSON row");
        let seeds: Vec<String> = document["runs"]
            .as_array()
            .unwrap()
            .iter()
            .flat_map(|run| run[list].as_array().unwrap().iter().map(|_| run["seed"].to_string()))
            .collect();
        for ((row, json), seed) in rows.iter().zip(expected).zip(seeds) {
            assert_eq!(row["seed"], seed);
            let mut cells = Vec::new();
            leaves("", json, &mut cells);
            for (path, text) in cells {
                assert_eq!(row.get(&path), Some(&text), "{args:?}: column {path}");
            }
        }
    }
}
