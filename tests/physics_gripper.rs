//! The simulated gripper is Rethink's electric parallel gripper as its description files give it
//! (`RethinkRobotics/baxter_common`, `rethink_ee_description/urdf/electric_gripper/`): the pad and stroke
//! dimensions are pinned to the cited figures, and the simulated fingers reach them.

use grasp_bandit::objects::by_id;
use grasp_bandit::scene::gripper::{FINGER_SLOT, FINGER_TRAVEL_M, SLOT_PITCH_M, SOFT_TIP_SIZE_M};
use grasp_bandit::scene::{FingerCommand, GripperSpec, PadKind, PalmPose, Scene, SceneSettings};
use grasp_bandit::trial::settings::{FULL_FORCE_N, HOLDING_FORCE_FRACTION};
use grasp_bandit::trial::TrialSettings;
use wasm_bindgen_test::wasm_bindgen_test;

fn close(a: f32, b: f32, tolerance: f32) -> bool {
    (a - b).abs() <= tolerance
}

#[wasm_bindgen_test(unsupported = test)]
fn the_pads_are_the_basic_soft_tip() {
    // basic_soft_tip.xacro: <box size="0.016 0.007 0.037"/>.
    assert_eq!(SOFT_TIP_SIZE_M, [0.016, 0.007, 0.037]);
    let spec = GripperSpec::default();
    assert_eq!(spec.pad, PadKind::Rubber);
    assert_eq!((spec.pad_width_m, spec.pad_thickness_m, spec.pad_height_m), (0.016, 0.007, 0.037));
    // standard_narrow.xacro (0.02 kg) plus the tip (0.01 kg).
    assert!(close(spec.finger_mass_kg, 0.03, 1e-6));
}

#[wasm_bindgen_test(unsupported = test)]
fn the_stroke_is_the_rethink_gripper_in_slot_1() {
    // rethink_electric_gripper.xacro: each finger 0..0.020833 m, slots 9.5 mm apart.
    assert_eq!((FINGER_TRAVEL_M, SLOT_PITCH_M, FINGER_SLOT), (0.020833, 0.0095, 1));
    // The slots' ranges (docs/physics.md, "Stroke": 0-38.2, 15.5-57.2, 34.5-76.2, 53.5-95.2 mm; the pads meet before 0).
    let range = |slot| (GripperSpec::soft_tip_gap_m(slot, 0.0), GripperSpec::soft_tip_gap_m(slot, FINGER_TRAVEL_M));
    for (slot, lo_mm, hi_mm) in [(1, -3.5, 38.2), (2, 15.5, 57.2), (3, 34.5, 76.2), (4, 53.5, 95.2)] {
        let (lo, hi) = range(slot);
        assert!(close(lo, lo_mm / 1000.0, 1e-4) && close(hi, hi_mm / 1000.0, 1e-4), "slot {slot}: {lo} .. {hi} m");
        // 41.7 mm of stroke in every slot.
        assert!(close(hi - lo, 0.041666, 1e-5));
    }
    assert!(close(GripperSpec::default().max_opening_m, 0.038166, 1e-5));
}

#[wasm_bindgen_test(unsupported = test)]
fn the_holding_force_is_30_percent_of_the_assumed_full_force() {
    assert_eq!(HOLDING_FORCE_FRACTION, 0.30);
    assert!(close(TrialSettings::default().grip_force_n, HOLDING_FORCE_FRACTION * FULL_FORCE_N, 1e-6));
}

#[wasm_bindgen_test(unsupported = test)]
fn the_simulated_fingers_open_to_the_stroke_and_close_to_nothing() {
    // Far above the ruler, so the fingers meet nothing.
    let palm = PalmPose { x_m: 0.0, y_m: 0.0, z_m: 0.3, closing_rad: 0.4 };
    let mut scene = Scene::new(&by_id("ruler").unwrap(), &SceneSettings::default(), &GripperSpec::default(), palm);
    scene.command(FingerCommand::Open { force_n: 9.0 });
    for _ in 0..60 {
        scene.gripper.set_palm_target(&mut scene.world, palm);
        scene.step();
    }
    let open = scene.gripper.gap_m(&scene.world);
    scene.command(FingerCommand::Close { force_n: 9.0 });
    for _ in 0..120 {
        scene.gripper.set_palm_target(&mut scene.world, palm);
        scene.step();
    }
    let closed = scene.gripper.gap_m(&scene.world);
    assert!(close(open, 0.0382, 5e-4), "open gap {open} m");
    assert!(closed < scene.gripper.closed_gap_m(), "closed gap {closed} m");
    // The geared fingers stay symmetric about the palm axis.
    let palm_x = scene.world.bodies[scene.gripper.palm].translation();
    let [l, r] = scene.gripper.fingers.map(|f| (scene.world.bodies[f].translation() - palm_x).length());
    assert!(close(l, r, 5e-4), "fingers {l} and {r} m from the axis");
}
