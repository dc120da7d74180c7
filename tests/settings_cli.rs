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
