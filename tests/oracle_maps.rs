//! The committed oracle maps (`data/oracle/`, written by `make oracle`) are of the current physics: every
//! object of the catalog has one, each file's settings are today's trial and perception defaults, and a
//! sample of its arms simulated again gives exactly its counts. A physics change that leaves the maps stale
//! fails here, whether it changed a setting or only the code.
#![cfg(not(target_arch = "wasm32"))]

use std::path::Path;

use grasp_bandit::grasp::GraspCell;
use grasp_bandit::objects;
use grasp_bandit::objects::ObjectShapes;
use grasp_bandit::perception::PerceptionSettings;
use grasp_bandit::seed::derive_seed;
use grasp_bandit::session::perceived_model;
use grasp_bandit::trial::oracle::{estimate_arm, OracleReport};
use grasp_bandit::trial::{pick_shapes, TrialSettings};
use serde_json::Value;

/// The map of `id` as committed: its `produced_by` and its body.
fn map(id: &str) -> (Value, OracleReport) {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("data/oracle").join(format!("{id}.json"));
    let text = std::fs::read_to_string(&path)
        .unwrap_or_else(|e| panic!("{}: {e}; regenerate the maps with `make oracle`", path.display()));
    let doc: Value = serde_json::from_str(&text).unwrap();
    (doc["produced_by"].clone(), serde_json::from_value(doc).unwrap())
}

#[test]
fn every_object_has_a_map_of_the_current_settings() {
    for object in objects::catalog() {
        let (produced_by, report) = map(&object.id);
        let stale = "is stale: regenerate the maps with `make oracle`";
        assert_eq!(produced_by["command"], "oracle", "{}", object.id);
        // A setting added later is missing from the file and takes its default, which must then be the
        // behaviour the map was made with (the next test re-simulates a sample to catch it if not).
        let trial: TrialSettings = serde_json::from_value(produced_by["settings"]["trial"].clone()).unwrap();
        let perception: PerceptionSettings =
            serde_json::from_value(produced_by["settings"]["perception"].clone()).unwrap();
        assert_eq!(trial, TrialSettings::default(), "{}'s map {stale}", object.id);
        assert_eq!(perception, PerceptionSettings::default(), "{}'s map {stale}", object.id);
        assert_eq!(report.object, object.id);
        assert!(report.trials_per_arm >= 8, "{}: at least 8 trials an arm", object.id);
        let inner =
            (0..grasp_bandit::grasp::ARM_COUNT).filter(|&a| GraspCell::from_arm(a).is_ok_and(|g| g.is_inner())).count();
        assert_eq!(report.arms.len(), inner, "{}: every inner arm", object.id);
    }
}

/// A sample of each map's arms simulated again gives the map's counts, and each of its picks has the outcome
/// (success, stage, reason) the trial run to its end gives it: the early exit changes no outcome. (The maps
/// were made by the full-length trial before the early exit, df604da, and by the early exit since.)
#[test]
fn a_sample_of_arms_simulated_again_gives_the_maps_counts() {
    let settings = TrialSettings::default();
    let full = TrialSettings { run_to_end: true, ..settings };
    for object in objects::catalog() {
        let (_, report) = map(&object.id);
        let model = perceived_model(&object, report.seed).unwrap();
        let shapes = ObjectShapes::new(&object).unwrap();
        // The best arm (where the physics decides most) and one from the middle of the list.
        let best = report.arms.iter().max_by(|a, b| a.rate.total_cmp(&b.rate).then(b.arm.cmp(&a.arm))).unwrap();
        for stored in [best, &report.arms[report.arms.len() / 2]] {
            let g = GraspCell::from_arm(stored.arm).unwrap();
            let height_m = model.height_m(g.ix, g.iy);
            let again = estimate_arm(&object, g, height_m, &settings, report.seed, stored.trials).unwrap();
            assert_eq!(
                (again.successes, again.trials),
                (stored.successes, stored.trials),
                "{} arm {}: the map is stale; regenerate it with `make oracle`",
                object.id,
                stored.arm
            );
            for i in 0..stored.trials {
                let seed = derive_seed(report.seed, stored.arm as u64, i as u64);
                let [early, to_end] = [&settings, &full]
                    .map(|s| pick_shapes(&shapes, g, height_m, s, seed, false).unwrap())
                    .map(|r| (r.success, r.stage, r.reason));
                assert_eq!(
                    early, to_end,
                    "{} arm {} trial {i}: stopping early changed the outcome",
                    object.id, stored.arm
                );
            }
        }
    }
}
