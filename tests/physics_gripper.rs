//! The simulated gripper is Rethink's electric parallel gripper as its description files give it
//! (`RethinkRobotics/baxter_common`, `rethink_ee_description/urdf/electric_gripper/`): the pad and stroke
//! dimensions are pinned to the cited figures, and the simulated fingers reach them.

use grasp_bandit::objects::{by_id, Material, ObjectSpec, Part, PartShape};
use grasp_bandit::scene::contact::patch_lever_m;
use grasp_bandit::scene::gripper::{FINGER_SLOT, FINGER_TRAVEL_M, SLOT_PITCH_M, SOFT_TIP_SIZE_M};
use grasp_bandit::scene::{FingerCommand, GripperSpec, PadKind, PadTorsion, PalmPose, Scene, SceneSettings};
use grasp_bandit::trial::settings::{FULL_FORCE_N, HOLDING_FORCE_FRACTION};
use grasp_bandit::trial::TrialSettings;
use rapier3d::prelude::Vector;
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

/// The torque about the closing axis at which a block gripped by the two pads starts to turn, N m, with the
/// pads' patches resisting twist as `torsion` says. No gravity, the block lifted clear of the table: only
/// the pads' friction holds it, against a torque that grows at 0.3 N m/s.
fn twist_out_torque_nm(torsion: PadTorsion, grip_force_n: f32) -> f32 {
    // A wooden block 30 mm across the closing direction, 100 mm along the pads' width and 60 mm tall: the
    // pads' whole 16 x 37 mm faces press on its flat sides.
    let block = ObjectSpec {
        id: "block".into(),
        name: "Block".into(),
        description: String::new(),
        material: Material::Wood,
        parts: vec![Part {
            shape: PartShape::Cuboid { half_extents_m: [0.015, 0.05, 0.03] },
            translation_m: [0.0, 0.0, 0.03],
            rotation_rad: [0.0; 3],
            mass_kg: 0.1,
            friction: Material::Wood.friction(),
            material: Material::Wood,
            compliance_m_per_n: 0.0,
            max_give_m: 0.0,
            transparent: false,
        }],
    };
    let settings = SceneSettings::default();
    let gripper = GripperSpec { torsion, ..GripperSpec::baxter(PadKind::Rubber) };
    let mut palm = PalmPose { x_m: 0.0, y_m: 0.0, z_m: 0.01, closing_rad: 0.0 };
    let mut scene = Scene::new(&block, &settings, &gripper, palm);
    scene.world.gravity = Vector::ZERO;
    let dt = scene.world.integration_parameters.dt;
    scene.command(FingerCommand::Close { force_n: grip_force_n });
    for step in 0..(0.8 / dt) as usize {
        // Close for 0.4 s, then raise the palm 3 cm over 0.4 s.
        if step as f32 * dt > 0.4 {
            palm.z_m = (palm.z_m + 0.075 * dt).min(0.04);
        }
        scene.gripper.set_palm_target(&mut scene.world, palm);
        scene.step();
    }
    let start = scene.object_pose().rotation;
    let mut torque_nm = 0.0;
    while torque_nm < 1.0 {
        torque_nm += 0.3 * dt;
        let body = &mut scene.world.bodies[scene.object];
        body.reset_torques(true);
        body.add_torque(Vector::new(torque_nm, 0.0, 0.0), true);
        scene.gripper.set_palm_target(&mut scene.world, palm);
        scene.step();
        let turned_rad = scene.object_pose().rotation.angle_between(start);
        if turned_rad > 1.0f32.to_radians() {
            return torque_nm;
        }
    }
    panic!("the block never turned");
}

#[test]
#[expect(clippy::print_stdout, reason = "the measured torques beside the statics, for a run with --nocapture")]
fn a_gripped_block_twists_out_at_the_torsion_of_a_uniformly_pressed_patch() {
    // Statics of two pads pressing 9 N each uniformly over 16 x 37 mm with rubber's friction: each resists
    // mu F r_mean, r_mean the patch's mean distance from its centre.
    let spec = GripperSpec::baxter(PadKind::Rubber);
    let mu = Material::Wood.rubber_pad_friction();
    let force_n = 9.0;
    let (half_w, half_h) = (spec.pad_width_m / 2.0, spec.pad_height_m / 2.0);
    let statics_nm = 2.0 * mu * force_n * patch_lever_m(half_w, half_h);
    let corners_statics_nm = 2.0 * mu * force_n * (half_w * half_w + half_h * half_h).sqrt();
    let patch = twist_out_torque_nm(PadTorsion::Patch, force_n);
    let corners = twist_out_torque_nm(PadTorsion::Corners, force_n);
    println!("patch {patch:.4} N m (statics {statics_nm:.4}), corners {corners:.4} N m (corner lever {corners_statics_nm:.4})");
    assert!((patch / statics_nm - 1.0).abs() < 0.15, "patch {patch} N m against the statics' {statics_nm}");
    assert!((corners / corners_statics_nm - 1.0).abs() < 0.15, "corners {corners} N m against {corners_statics_nm}");
    // The torque grows with the squeeze, as friction does.
    let harder = twist_out_torque_nm(PadTorsion::Patch, 2.0 * force_n);
    assert!((harder / (2.0 * patch) - 1.0).abs() < 0.15, "at twice the force {harder} N m");
}
