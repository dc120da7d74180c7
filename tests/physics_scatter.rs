//! The real robot's scatter: the servo error that follows what the scan sees (the visible share), where the
//! object comes to rest when put back, and the pads' friction drawn per pick; all from the pick's seed.

use grasp_bandit::grasp::GraspCell;
use grasp_bandit::objects::{by_id, visible_share, ObjectShapes, ObjectSpec, Part, PartShape};
use grasp_bandit::session::perceived_height_m;
use grasp_bandit::trial::{pick, TrialSettings};
use wasm_bindgen_test::wasm_bindgen_test;

/// A box part of full size `size_m` at `centre_m`.
fn block(centre_m: [f32; 3], size_m: [f32; 3], transparent: bool) -> Part {
    Part {
        shape: PartShape::Cuboid { half_extents_m: size_m.map(|s| s / 2.0) },
        translation_m: centre_m,
        rotation_rad: [0.0; 3],
        mass_kg: 0.05,
        friction: 0.35,
        material: Default::default(),
        compliance_m_per_n: 0.0,
        max_give_m: 0.0,
        transparent,
    }
}

fn object(parts: Vec<Part>) -> ObjectSpec {
    ObjectSpec {
        id: "test".into(),
        name: "Test".into(),
        description: String::new(),
        material: Default::default(),
        parts,
    }
}

fn share(spec: &ObjectSpec) -> f32 {
    visible_share(&ObjectShapes::new(spec).unwrap())
}

#[wasm_bindgen_test(unsupported = test)]
fn an_opaque_object_is_fully_visible_and_a_transparent_one_not_at_all() {
    let opaque = object(vec![block([0.0, 0.0, 0.005], [0.04, 0.04, 0.01], false)]);
    assert_eq!(share(&opaque), 1.0);
    let clear = object(vec![block([0.0, 0.0, 0.005], [0.04, 0.04, 0.01], true)]);
    assert_eq!(share(&clear), 0.0);
    // A clear lid over the -x half of an opaque base: the rays there meet the lid first.
    let lidded = object(vec![
        block([0.0, 0.0, 0.005], [0.04, 0.04, 0.01], false),
        block([-0.01, 0.0, 0.015], [0.02, 0.04, 0.01], true),
    ]);
    assert_eq!(share(&lidded), 0.5);
    // An opaque part above a clear one hides it: what is seen first is what counts.
    let capped = object(vec![
        block([0.0, 0.0, 0.005], [0.04, 0.04, 0.01], true),
        block([0.0, 0.0, 0.015], [0.04, 0.04, 0.01], false),
    ]);
    assert_eq!(share(&capped), 1.0);
}

#[wasm_bindgen_test(unsupported = test)]
fn the_catalog_shares_follow_its_transparent_parts() {
    for spec in grasp_bandit::objects::catalog() {
        let v = ObjectShapes::new(&spec).unwrap().visible_share();
        assert!((0.0..=1.0).contains(&v), "{}: {v}", spec.id);
        if spec.parts.iter().all(|p| !p.transparent) {
            assert_eq!(v, 1.0, "{} has no transparent part", spec.id);
        }
    }
    // The clear pitcher's body is transparent and its handle opaque.
    let pitcher = share(&by_id("clear-pitcher").unwrap());
    assert!(pitcher < 1.0, "clear pitcher {pitcher}");
}

#[wasm_bindgen_test(unsupported = test)]
fn the_servo_error_grows_where_the_scan_sees_little_unless_the_scatter_is_off() {
    let s = TrialSettings::default();
    let base = (s.servo_noise_m, s.servo_noise_rad);
    assert_eq!(s.servo_half_ranges(1.0), base);
    let (m, rad) = s.servo_half_ranges(0.0);
    assert!((m - 3.0 * base.0).abs() < 1e-7 && (rad - 3.0 * base.1).abs() < 1e-7, "{m} {rad}");
    let off = s.without_scatter();
    for v in [0.0, 0.4, 1.0] {
        assert_eq!(off.servo_half_ranges(v), base, "scatter off at visible share {v}");
    }
    assert_eq!((off.placement_noise_m, off.placement_noise_rad, off.settle_s), (0.0, 0.0, 0.0));
    assert_eq!(off.pad_friction_range, [0.7, 0.7]);
    assert_eq!(off.pad_friction(0.3), 0.7);
    assert_eq!(s.pad_friction(0.0), 0.6);
    assert_eq!(s.pad_friction(1.0), 0.85);
    assert!(off.validate().is_ok());
}

#[wasm_bindgen_test(unsupported = test)]
fn a_pick_with_scatter_is_deterministic_for_its_seed() {
    let pitcher = by_id("clear-pitcher").unwrap();
    let g = GraspCell::new(10, 10, 0).unwrap();
    let h = perceived_height_m(&pitcher, 3, g).unwrap();
    let s = TrialSettings::default();
    let a = pick(&pitcher, g, h, &s, 3, true).unwrap();
    assert_eq!(a, pick(&pitcher, g, h, &s, 3, true).unwrap());
    let off = pick(&pitcher, g, h, &s.without_scatter(), 3, false).unwrap();
    // The same unit draws of the servo error, scaled by the pitcher's poorer view.
    let target = g.gripper_pose();
    let grown = (a.executed_x_m - target.x_m) / (off.executed_x_m - target.x_m);
    let expected = 1.0 + s.poor_view_servo_gain * (1.0 - ObjectShapes::new(&pitcher).unwrap().visible_share());
    assert!((grown - expected).abs() < 1e-3, "servo error grew {grown}x, expected {expected}x");
}

/// The settle leaves the object at rest on its mark: a pick that misses it (the gripper closing on air
/// above the table's far corner) finds it where the hand put it down, within the draw's range.
#[wasm_bindgen_test(unsupported = test)]
fn a_placed_object_rests_near_its_mark() {
    let mug = by_id("mug").unwrap();
    let g = GraspCell::new(1, 19, 0).unwrap();
    for seed in 0..3 {
        let r = pick(&mug, g, 0.0, &TrialSettings::default(), seed, false).unwrap();
        assert!(!r.needs_reset, "seed {seed}: {r:?}");
        assert!(r.displacement_m < 0.002 && r.rotation_rad < 0.02, "seed {seed}: {r:?}");
        assert!(r.rest_bottom_m.abs() < 0.002, "seed {seed}: {r:?}");
    }
}

#[wasm_bindgen_test(unsupported = test)]
fn scatter_settings_out_of_range_are_refused() {
    let bad = super::physics_trial::refused_setting;
    let d = TrialSettings::default();
    assert_eq!(bad(TrialSettings { poor_view_servo_gain: f32::NAN, ..d }), "poor_view_servo_gain");
    assert_eq!(bad(TrialSettings { poor_view_servo_gain: -1.0, ..d }), "poor_view_servo_gain");
    assert_eq!(bad(TrialSettings { placement_noise_m: 0.05, ..d }), "placement_noise_m");
    assert_eq!(bad(TrialSettings { placement_noise_rad: f32::NAN, ..d }), "placement_noise_rad");
    assert_eq!(bad(TrialSettings { settle_s: f32::INFINITY, ..d }), "settle_s");
    assert_eq!(bad(TrialSettings { pad_friction_range: [0.0, 0.7], ..d }), "pad_friction_range[0]");
    assert_eq!(bad(TrialSettings { pad_friction_range: [0.8, 0.7], ..d }), "pad_friction_range[1]");
    assert_eq!(bad(TrialSettings { pad_friction_range: [0.6, f32::NAN], ..d }), "pad_friction_range[1]");
}
