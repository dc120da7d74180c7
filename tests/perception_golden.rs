//! Golden test: the model and prior of a fixed object and seed, committed in tests/golden/ as f32 bit
//! patterns and compared exactly, natively and under wasm (same bits on both targets).
//!
//! Regenerate (natively, after a deliberate change to the pipeline):
//! `cargo test --test core perception_golden -- --ignored regenerate_golden`

use crate::perception_support::golden_object;
use grasp_bandit::perception::{perceive, Perception, PerceptionSettings};
use serde::{Deserialize, Serialize};
use wasm_bindgen_test::wasm_bindgen_test;

const SEED: u64 = 7;
const GOLDEN: &str = include_str!("golden/scan_golden_mug_seed7.json");

/// The committed record. Bits, not decimals, so that the comparison is exact without trusting any
/// float printing or parsing; `depth_mm` is there for people reading the file.
#[derive(Debug, PartialEq, Serialize, Deserialize)]
struct Golden {
    object: String,
    seed: u64,
    readings: usize,
    /// Model heights, row-major `[iy][ix]`, as `f32::to_bits`.
    depth_bits: Vec<u32>,
    /// Prior, row-major `[o][iy][ix]`, as `f32::to_bits`.
    prior_bits: Vec<u32>,
    /// The model in millimetres rounded to 0.1 mm, rows `[iy][ix]` (informative only).
    depth_mm: Vec<String>,
}

fn golden_of(p: &Perception) -> Golden {
    Golden {
        object: p.object_id.clone(),
        seed: SEED,
        readings: p.readings.len(),
        depth_bits: p.model.as_slice().iter().map(|v| v.to_bits()).collect(),
        prior_bits: p.prior.to_orientation_major().iter().map(|v| v.to_bits()).collect(),
        depth_mm: p
            .model
            .to_rows()
            .iter()
            .map(|row| row.iter().map(|h| format!("{:5.1}", h * 1000.0)).collect::<Vec<_>>().join(" "))
            .collect(),
    }
}

fn compute() -> Perception {
    perceive(&golden_object(), &PerceptionSettings::default(), SEED).expect("golden object scans")
}

#[wasm_bindgen_test(unsupported = test)]
fn scan_matches_the_golden_record_exactly() {
    let expected: Golden = serde_json::from_str(GOLDEN).expect("golden file parses");
    let actual = golden_of(&compute());
    assert_eq!(actual.object, expected.object);
    assert_eq!(actual.readings, expected.readings, "reading count");
    assert_eq!(actual.depth_bits.len(), 441);
    assert_eq!(actual.prior_bits.len(), 1764);
    for (i, (a, e)) in actual.depth_bits.iter().zip(&expected.depth_bits).enumerate() {
        assert_eq!(a, e, "model cell ix {} iy {}: {} vs {}", i % 21, i / 21, f32::from_bits(*a), f32::from_bits(*e));
    }
    for (i, (a, e)) in actual.prior_bits.iter().zip(&expected.prior_bits).enumerate() {
        assert_eq!(
            a,
            e,
            "prior o {} iy {} ix {}: {} vs {}",
            i / 441,
            i % 441 / 21,
            i % 21,
            f32::from_bits(*a),
            f32::from_bits(*e)
        );
    }
}

#[cfg(not(target_arch = "wasm32"))]
#[test]
#[ignore = "writes tests/golden/: run by hand after a deliberate change"]
fn regenerate_golden() {
    let json = serde_json::to_string_pretty(&golden_of(&compute())).unwrap();
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/golden/scan_golden_mug_seed7.json");
    std::fs::write(path, json + "\n").unwrap();
}
