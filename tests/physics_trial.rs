//! Pick trials: input validation, determinism, the record's contents, and the golden records that native
//! and wasm runs must reproduce exactly.

use grasp_bandit::grasp::{GraspCell, GraspError};
use grasp_bandit::objects::{by_id, ObjectError, ObjectShapes};
use grasp_bandit::scene::PalmPose;
use grasp_bandit::session::perceived_height_m;
use grasp_bandit::trial::trajectory::{Limits, Move};
use grasp_bandit::trial::{
    pick, pick_many, pick_observed, FailureReason, Stage, TrialError, TrialRecord, TrialSettings,
};
use wasm_bindgen_test::wasm_bindgen_test;

/// The golden set: (object, ix, iy, orientation, seed), each at the height the scan of a session with the
/// same seed gives the cell: successes (ruler, garlic press, the triangle block's parallel faces, salt
/// shaker handle, the packing tape's wall), a slip on lift (triangle block's slopes) and a miss (the mug
/// on empty table). (Under the cosine moves and the earlier catalog the parallel faces were a miss with a
/// pad landing on the block, and the packing tape a drop in the shake.)
///
/// The round salt shaker held by its handle (15, 10, 2), seed 4, turns in the grip and needs putting
/// back after the release, a motion that shows any difference at all. It once diverged in wasm (a grip
/// gap differing in the 7th digit): the catalog built its dome with std's `sin`/`cos`, which round
/// differently natively (system libm) and in wasm. The catalog uses `libm` now, and the case is back.
const GOLDEN_CASES: [(&str, usize, usize, usize, u64); 7] = [
    ("ruler", 10, 10, 2, 1),
    ("triangle-block", 10, 10, 0, 2),
    ("garlic-press", 10, 10, 2, 3),
    ("triangle-block", 10, 10, 2, 4),
    ("mug", 3, 3, 1, 5),
    ("round-salt-shaker", 15, 10, 2, 4),
    ("packing-tape", 10, 14, 2, 100),
];

fn golden_records(settings: &TrialSettings) -> Vec<TrialRecord> {
    GOLDEN_CASES
        .iter()
        .map(|(id, ix, iy, o, seed)| {
            let (object, grasp) = (by_id(id).unwrap(), GraspCell::new(*ix, *iy, *o).unwrap());
            pick(&object, grasp, perceived_height_m(&object, *seed, grasp).unwrap(), settings, *seed, false).unwrap()
        })
        .collect()
}

/// The trial run to its end, as it ran before it stopped early.
fn run_to_end() -> TrialSettings {
    TrialSettings { run_to_end: true, ..TrialSettings::default() }
}

/// `records` as JSON against the golden file `name` (its text `golden`); rewritten when `GOLDEN_UPDATE` is set.
fn assert_golden(records: &[TrialRecord], name: &str, golden: &str) {
    let json = serde_json::to_string_pretty(records).unwrap() + "\n";
    #[cfg(not(target_arch = "wasm32"))]
    if std::env::var_os("GOLDEN_UPDATE").is_some() {
        std::fs::write(format!("{}/tests/golden/{name}", env!("CARGO_MANIFEST_DIR")), &json).unwrap();
    }
    let diff: Vec<String> = json
        .lines()
        .zip(golden.lines())
        .enumerate()
        .filter(|(_, (a, b))| a != b)
        .map(|(i, (a, b))| format!("line {}: got {} want {}", i + 1, a.trim(), b.trim()))
        .collect();
    assert!(diff.is_empty() && json == golden, "records differ from tests/golden/{name}:\n{}", diff.join("\n"));
}

/// Regenerate with `GOLDEN_UPDATE=1 cargo test --test core physics_trial::golden` (natively).
#[wasm_bindgen_test(unsupported = test)]
fn golden_trials_are_reproduced_exactly() {
    assert_golden(&golden_records(&TrialSettings::default()), "trials.json", include_str!("golden/trials.json"));
}

/// `run_to_end` is the trial as it was before it stopped early: its golden file holds the records that
/// trial gave (committed before the early exit existed, at df604da, as `trials.json`).
#[wasm_bindgen_test(unsupported = test)]
fn golden_trials_run_to_end_are_the_full_length_trials() {
    assert_golden(
        &golden_records(&run_to_end()),
        "trials_run_to_end.json",
        include_str!("golden/trials_run_to_end.json"),
    );
}

/// Stopping once the outcome is known keeps every outcome: success, the stage and the reason are those of
/// the trial run to its end, which it never outlasts. (`tests/oracle_maps.rs` checks the same on the maps'
/// sample arms.)
#[wasm_bindgen_test(unsupported = test)]
fn stopping_early_keeps_every_outcome() {
    let early = golden_records(&TrialSettings::default());
    let full = golden_records(&run_to_end());
    for ((e, f), case) in early.iter().zip(&full).zip(GOLDEN_CASES) {
        assert_eq!((e.success, e.stage, e.reason), (f.success, f.stage, f.reason), "{case:?}");
        assert!(e.simulated_s <= f.simulated_s, "{case:?}: {} s against {} s", e.simulated_s, f.simulated_s);
        if e.success {
            assert_eq!(e, f, "{case:?}: a success runs every stage either way");
        } else {
            assert!(e.simulated_s < f.simulated_s, "{case:?}: a failure stops early");
        }
    }
}

/// Recording poses lets a dropped object land in the animation and leaves the record as it is: the
/// triangle block slipping on its slopes, recorded and not.
#[wasm_bindgen_test(unsupported = test)]
fn recording_a_failure_adds_its_landing_to_the_poses_only() {
    let block = by_id("triangle-block").unwrap();
    let (g, s) = (GraspCell::new(10, 10, 0).unwrap(), TrialSettings::default());
    let h = perceived_height_m(&block, 2, g).unwrap();
    let plain = pick(&block, g, h, &s, 2, false).unwrap();
    let recorded = pick(&block, g, h, &s, 2, true).unwrap();
    assert_eq!((plain.stage, plain.reason), (Stage::Lift, Some(FailureReason::SlippedOnLift)));
    assert_eq!(TrialRecord { poses: None, ..recorded.clone() }, plain);
    let frames = recorded.poses.unwrap().len() as f32;
    assert!(frames > (plain.simulated_s + 0.25) * s.pose_sample_hz, "{frames} frames for {} s", plain.simulated_s);
}

#[wasm_bindgen_test(unsupported = test)]
fn a_trial_depends_only_on_its_inputs() {
    let ruler = by_id("ruler").unwrap();
    let g = GraspCell::new(10, 10, 2).unwrap();
    let s = TrialSettings::default();
    let h = perceived_height_m(&ruler, 7, g).unwrap();
    let a = pick(&ruler, g, h, &s, 7, true).unwrap();
    let b = pick(&ruler, g, h, &s, 7, true).unwrap();
    assert_eq!(a, b);
    let c = pick(&ruler, g, h, &s, 8, false).unwrap();
    assert_ne!((a.executed_x_m, a.executed_y_m), (c.executed_x_m, c.executed_y_m), "the seed draws the servo error");
}

/// The observer behind `trial_cost --stages` sees every step, in stage order, and changes nothing.
#[wasm_bindgen_test(unsupported = test)]
fn an_observed_trial_reports_each_step_and_gives_the_same_record() {
    let press = by_id("garlic-press").unwrap();
    let (g, s) = (GraspCell::new(10, 10, 2).unwrap(), TrialSettings::default());
    let h = perceived_height_m(&press, 3, g).unwrap();
    let mut steps: Vec<(Stage, f32)> = Vec::new();
    let observed =
        pick_observed(&ObjectShapes::new(&press).unwrap(), g, h, &s, 3, &mut |stage, dt_s| steps.push((stage, dt_s)))
            .unwrap();
    assert_eq!(observed, pick(&press, g, h, &s, 3, false).unwrap());
    assert!(observed.success, "{observed:?}");
    let stages: Vec<Stage> = steps.iter().map(|(stage, _)| *stage).collect();
    assert!(stages.is_sorted(), "stages out of order");
    for stage in [Stage::Descend, Stage::Close, Stage::Lift, Stage::Shake, Stage::Release] {
        assert!(stages.contains(&stage), "no step of {stage:?}");
    }
    let total_s: f32 = steps.iter().map(|(_, dt_s)| dt_s).sum();
    assert!(
        (total_s - observed.simulated_s).abs() < 1e-3,
        "{total_s} s observed, {} s simulated",
        observed.simulated_s
    );
}

#[wasm_bindgen_test(unsupported = test)]
fn empty_table_is_a_miss() {
    let mug = by_id("mug").unwrap();
    let r = pick(&mug, GraspCell::new(1, 19, 0).unwrap(), 0.0, &TrialSettings::default(), 0, false).unwrap();
    assert!(!r.success);
    assert_eq!((r.stage, r.reason), (Stage::Close, Some(FailureReason::Missed)));
    assert!(r.grip_gap_m < 0.002);
    assert!(!r.needs_reset, "nothing was touched");
}

#[wasm_bindgen_test(unsupported = test)]
fn a_success_records_poses_and_leaves_the_object_in_place() {
    let press = by_id("garlic-press").unwrap();
    let s = TrialSettings::default();
    let g = GraspCell::new(10, 10, 2).unwrap();
    let r = pick(&press, g, perceived_height_m(&press, 11, g).unwrap(), &s, 11, true).unwrap();
    assert!(r.success, "{r:?}");
    assert_eq!((r.stage, r.reason), (Stage::Done, None));
    // The 2.4 cm handle bar ends between the pads.
    assert!((r.grip_gap_m - 0.024).abs() < 0.002, "gap {}", r.grip_gap_m);
    let frames = r.poses.as_ref().unwrap();
    let expected = (r.simulated_s * s.pose_sample_hz) as usize;
    assert!(
        frames.len() + 2 >= expected && frames.len() <= expected + 2,
        "{} frames for {} s",
        frames.len(),
        r.simulated_s
    );
    // The object went up with the shake: at least 0.25 m above the table at the top of a stroke.
    let highest = frames.iter().map(|f| f.object.position_m[2]).fold(f32::MIN, f32::max);
    assert!(highest > 0.25, "highest {highest}");
    assert!(r.displacement_m < 0.02, "put back {} m away", r.displacement_m);
}

/// The name of the setting a pick of the ruler with `settings` refuses (panics if the pick is not refused
/// for a setting).
pub(crate) fn refused_setting(settings: TrialSettings) -> &'static str {
    let g = GraspCell::new(10, 10, 2).unwrap();
    match pick(&by_id("ruler").unwrap(), g, 0.005, &settings, 0, false) {
        Err(TrialError::Setting(e)) => e.name,
        other => panic!("expected a setting error, got {other:?}"),
    }
}

#[wasm_bindgen_test(unsupported = test)]
fn bad_settings_and_grasps_are_typed_errors() {
    let ruler = by_id("ruler").unwrap();
    let g = GraspCell::new(10, 10, 2).unwrap();
    let bad = refused_setting;
    assert_eq!(bad(TrialSettings { servo_noise_m: f32::NAN, ..Default::default() }), "servo_noise_m");
    assert_eq!(bad(TrialSettings { servo_noise_rad: -0.1, ..Default::default() }), "servo_noise_rad");
    assert_eq!(bad(TrialSettings { grip_force_n: -5.0, ..Default::default() }), "grip_force_n");
    assert_eq!(bad(TrialSettings { timestep_s: 0.0, ..Default::default() }), "timestep_s");
    assert_eq!(bad(TrialSettings { solver_iterations: 0, ..Default::default() }), "solver_iterations");
    assert_eq!(bad(TrialSettings { prediction_distance_m: 0.0, ..Default::default() }), "prediction_distance_m");
    assert_eq!(bad(TrialSettings { prediction_distance_m: 0.1, ..Default::default() }), "prediction_distance_m");
    assert_eq!(bad(TrialSettings { speed_ratio: 0.0, ..Default::default() }), "speed_ratio");
    assert_eq!(bad(TrialSettings { speed_ratio: 1.5, ..Default::default() }), "speed_ratio");
    assert_eq!(bad(TrialSettings { speed_ratio: f32::NAN, ..Default::default() }), "speed_ratio");
    assert_eq!(bad(TrialSettings { arm_accel_m_s2: 0.0, ..Default::default() }), "arm_accel_m_s2");
    assert_eq!(bad(TrialSettings { arm_accel_m_s2: f32::NAN, ..Default::default() }), "arm_accel_m_s2");
    let out_of_grid = GraspCell { ix: 21, iy: 0, orientation: 0 };
    assert_eq!(
        pick(&ruler, out_of_grid, 0.005, &TrialSettings::default(), 0, false),
        Err(TrialError::Grasp(GraspError::CellOutOfRange { ix: 21, iy: 0 }))
    );
    assert!(matches!(
        pick(&ruler, g, f32::NAN, &TrialSettings::default(), 0, false),
        Err(TrialError::Setting(e)) if e.name == "model_height_m"
    ));
    assert!(matches!(GraspCell::from_arm(1764), Err(GraspError::ArmOutOfRange(1764))));
    assert!(matches!(by_id("no-such-thing"), Err(ObjectError::UnknownId { .. })));
    let mut broken = ruler.clone();
    broken.parts[0].mass_kg = 0.0;
    assert!(matches!(pick(&broken, g, 0.005, &TrialSettings::default(), 0, false), Err(TrialError::Object(_))));
}

#[wasm_bindgen_test(unsupported = test)]
fn pick_many_uses_consecutive_seeds() {
    let block = by_id("triangle-block").unwrap();
    let g = GraspCell::new(10, 10, 0).unwrap();
    let s = TrialSettings::default();
    let report = pick_many(&block, g, 0.03, &s, 40, 3).unwrap();
    assert_eq!(report.trials.len(), 3);
    assert_eq!(report.successes, report.trials.iter().filter(|t| t.success).count());
    let third = pick(&block, g, 0.03, &s, 42, false).unwrap();
    assert_eq!(
        (report.trials[2].success, report.trials[2].stage, report.trials[2].reason),
        (third.success, third.stage, third.reason)
    );
    let json = serde_json::to_value(&report).unwrap();
    assert!(json["trials"][0]["stage"].is_string() && json["successes"].is_number());
}

/// The shake's 0.2 m half-stroke: at the SDK's ratio 0.3 the hand reaches its 0.372 m/s cap and takes
/// `d / v + v / a`; at the full ratio (1.24 m/s) the 4 m/s^2 limit turns it back before the cap, in
/// `2 sqrt(d / a)`.
#[wasm_bindgen_test(unsupported = test)]
fn the_shake_half_stroke_takes_what_the_speed_cap_and_the_acceleration_allow() {
    let start = PalmPose { x_m: 0.0, y_m: 0.0, z_m: 0.1, closing_rad: 0.0 };
    let half_stroke_s = |s: &TrialSettings| {
        Move::vertical(start, s.shake_stroke_m, Limits { speed_m_s: s.arm_speed_m_s(), accel_m_s2: s.arm_accel_m_s2 })
            .duration_s
    };
    let sdk = TrialSettings::default();
    let (d, a) = (sdk.shake_stroke_m, sdk.arm_accel_m_s2);
    assert_eq!((sdk.speed_ratio, d, a), (0.3, 0.2, 4.0));
    let v = sdk.arm_speed_m_s();
    assert!((v - 0.3722).abs() < 1e-4, "cap at 0.3: {v} m/s");
    assert!(d > v * v / a, "reaches the cap");
    assert!((half_stroke_s(&sdk) - (d / v + v / a)).abs() < 1e-6);
    assert!((half_stroke_s(&sdk) - 0.630).abs() < 1e-3, "{} s", half_stroke_s(&sdk));
    let full = TrialSettings { speed_ratio: 1.0, ..sdk };
    let v = full.arm_speed_m_s();
    assert!((v - 1.2407).abs() < 1e-4 && d < v * v / a, "cap at 1.0: {v} m/s, not reached");
    assert!((half_stroke_s(&full) - 2.0 * (d / a).sqrt()).abs() < 1e-6);
    assert!((half_stroke_s(&full) - 0.447).abs() < 1e-3, "{} s", half_stroke_s(&full));
}
