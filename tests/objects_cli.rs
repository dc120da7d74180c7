//! `grasp-bandit objects --json`: the 30 objects with the fields docs/cli.md names.
#![cfg(not(target_arch = "wasm32"))]
#![cfg(feature = "cli")]

use crate::cli_support::{assert_produced_by, assert_usage_error, grasp_bandit, split_provenance, stdout_json};

#[test]
fn objects_json_lists_the_thirty_in_paper_order() {
    let (listing, produced_by) = split_provenance(stdout_json(&grasp_bandit(&["objects", "--json"])));
    assert_produced_by(&produced_by, &["objects", "--json"]);
    assert_eq!(produced_by["seeds"], serde_json::json!([]), "nothing random");
    let rows = listing["objects"].as_array().unwrap();
    let ids: Vec<&str> = rows.iter().map(|r| r["id"].as_str().unwrap()).collect();
    assert_eq!(ids, grasp_bandit::objects::ids());
    for row in rows {
        assert!(
            row["name"].is_string() && row["mass_kg"].as_f64().unwrap() > 0.0 && row["parts"].as_u64().unwrap() >= 1,
            "{row}"
        );
        assert!(row["size_m"].as_array().unwrap().iter().all(|v| v.as_f64().unwrap() > 0.0), "{row}");
    }
}

#[test]
fn objects_rejects_unknown_flags_with_clap_usage() {
    assert_usage_error(
        &grasp_bandit(&["objects", "--colour"]),
        &["unexpected argument '--colour'", "Usage: grasp-bandit objects"],
    );
}
