//! `grasp-bandit scan`: the JSON of docs/cli.md, the library's numbers, its errors.
#![cfg(not(target_arch = "wasm32"))]
#![cfg(feature = "cli")]

use grasp_bandit::perception::{perceive_catalog_object, PerceptionSettings};

use crate::cli_support::{
    assert_bad_input, assert_produced_by, assert_usage_error, grasp_bandit, split_provenance, stdout_json,
};

#[test]
fn scan_json_is_the_library_report() {
    let args = ["scan", "--object", "triangle-block", "--seed", "4", "--json"];
    let (json, produced_by) = split_provenance(stdout_json(&grasp_bandit(&args)));
    assert_produced_by(&produced_by, &args);
    assert_eq!(produced_by["seeds"], serde_json::json!([4]));
    assert_eq!(produced_by["settings"], serde_json::json!({"object": "triangle-block"}));
    let depth = json["depth"].as_array().unwrap();
    let prior = json["prior"].as_array().unwrap();
    assert_eq!(depth.len(), 21);
    assert!(depth.iter().all(|row| row.as_array().unwrap().len() == 21));
    assert_eq!(prior.len(), 4);
    assert!(prior.iter().all(|o| o.as_array().unwrap().len() == 21));
    let expected = perceive_catalog_object("triangle-block", &PerceptionSettings::default(), 4).unwrap();
    assert_eq!(json["readings"], expected.readings.len());
    // f32 values printed by serde_json read back to the same f32.
    for iy in 0..21 {
        for ix in 0..21 {
            assert_eq!(depth[iy][ix].as_f64().unwrap() as f32, expected.model.height_m(ix, iy));
            for (o, plane) in prior.iter().enumerate() {
                let arm = (iy * 21 + ix) * 4 + o;
                assert_eq!(plane[iy][ix].as_f64().unwrap() as f32, expected.prior.as_arm_slice()[arm]);
            }
        }
    }
}

#[test]
fn scan_table_lists_the_best_arms() {
    let output = grasp_bandit(&["scan", "--object", "ruler"]);
    assert!(output.status.success());
    let text = String::from_utf8_lossy(&output.stdout);
    assert!(text.starts_with("ruler: "), "{text}");
    assert_eq!(text.matches("  arm ").count(), 5, "{text}");
}

#[test]
fn scan_errors() {
    // An id the catalog does not have: one line, exit code 2, the id named.
    assert_bad_input(&grasp_bandit(&["scan", "--object", "teapot"]), "unknown object id `teapot`");
    // No object, or a seed that is not a number: clap names the argument, in full.
    assert_usage_error(&grasp_bandit(&["scan"]), &["required arguments were not provided", "--object <ID>", "Usage:"]);
    assert_usage_error(
        &grasp_bandit(&["scan", "--object", "mug", "--seed", "x"]),
        &["invalid value 'x' for '--seed <SEED>'"],
    );
}
