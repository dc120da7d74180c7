//! The Baxter electric parallel gripper: a kinematic palm (the wrist follows a planned trajectory) and two
//! dynamic fingers that slide along the closing axis, each driven by a velocity motor whose force limit is
//! the grip.
//!
//! Each finger slides on a joint that holds only its two translations across the closing axis; its
//! rotations are locked on the body itself (rapier's `LockedAxes`, which zeroes the body's inverse inertia
//! and costs nothing a step). That is a prismatic joint, because the palm only ever translates during a
//! trial (it keeps the servo's yaw and never tilts), so a finger that cannot rotate keeps the palm's
//! orientation. A `PrismaticJoint` would hold the three rotations with joint rows instead: its five locked
//! rows were a third of a trial's cost, rebuilt and orthogonalised every substep (docs/benchmarks.md).
//!
//! Every dimension comes from Rethink Robotics' description of the gripper (`RethinkRobotics/baxter_common`,
//! `rethink_ee_description/urdf/electric_gripper/`; docs/physics.md has the table):
//!
//! - each finger slides on a prismatic joint travelling 0 to 20.833 mm (`rethink_electric_gripper.xacro`), the two
//!   mirrored, in slots 9.5 mm apart: the finger frame sits `(slot - 1) * 9.5 mm - 11 mm` from the centre;
//! - the `standard_narrow` finger puts its tip 17.25 mm outward of its frame and 75 mm down
//!   (`fingers/standard_narrow.xacro`); its plate (10 mm wide, 13.5 mm thick) runs behind the tip;
//! - the `basic_soft_tip` is a 16 mm wide, 7 mm thick, 37 mm tall rubber pad centred 4.5 mm inward of the
//!   tip frame and 15 mm up from it (`fingers/basic_soft_tip.xacro`).
//!
//! So the gap between the pad faces is `19 mm * (slot - 1) - 3.5 mm + 2 q` for a finger travel `q`: slot 1
//! opens 0 to 38.2 mm (the pads meet at q = 1.75 mm). Slot 1 is the one the paper's objects point to
//! (docs/physics.md, "Stroke"): rims and walls of 3-5 mm were gripped (red bowl, packing tape, red bucket),
//! which needs the pads to close to a few millimetres, and "barely fit" objects are ones a little under
//! the widest opening. An object wider than 38.2 mm where the fingers meet it cannot be gripped there.
//!
//! Palm frame: origin midway between the two pad faces at their lower ends (the fingertips), +x the closing
//! direction (the left finger sits at -x, the right at +x), +z up.

use super::contact::PadTorsion;
use rapier3d::prelude::*;
use serde::{Deserialize, Serialize};

/// Which fingertip the gripper wears.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
#[serde(rename_all = "snake_case")]
pub enum PadKind {
    /// Rethink's `basic_soft_tip`: a flat 16 x 37 mm rubber pad, 7 mm thick, with rubber's friction against
    /// the object's material and the twist resistance of a uniformly pressed patch
    /// ([`crate::scene::contact`]). The pad itself is rigid: its give on a curved surface is not modelled
    /// (docs/physics.md, "Pads"); a compliant part (a squeeze bulb) gives instead.
    #[default]
    Rubber,
    /// The earlier hard-finger model, kept for comparison (docs/physics.md, sensitivity): a hard round 2 cm
    /// finger meeting a face along one vertical line, with each part's hard-pad friction.
    HardRound,
}

/// Geometry, mass and drive of the gripper. Invariant: all lengths, the mass and the speed positive.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GripperSpec {
    /// The fingertips' model.
    pub pad: PadKind,
    /// Largest gap between the pad faces, metres (the slot's range).
    pub max_opening_m: f32,
    /// Thickness of a pad along the closing direction, metres.
    pub pad_thickness_m: f32,
    /// Width of a pad across the closing direction, metres.
    pub pad_width_m: f32,
    /// Height of a pad from the fingertip up, metres.
    pub pad_height_m: f32,
    /// Height of the palm's underside above the fingertips, metres: how deep a finger reaches.
    pub finger_length_m: f32,
    /// Width of the finger plate above the pad, across the closing direction, metres.
    pub plate_width_m: f32,
    /// Thickness of the finger plate along the closing direction, metres.
    pub plate_thickness_m: f32,
    /// How far the plate's inner face sits behind the pad's face, metres.
    pub plate_recess_m: f32,
    /// Mass of one finger with its tip, kilograms.
    pub finger_mass_kg: f32,
    /// Speed of each finger while closing or opening, m/s.
    pub finger_speed_m_s: f32,
    /// How the rubber pads' contact patches resist twist (unused by the hard round fingers, whose
    /// contacts are lines).
    pub torsion: PadTorsion,
}

/// Finger travel of the Rethink electric gripper, metres (`rethink_electric_gripper.xacro`, joint limit
/// `upper="0.020833"`).
pub const FINGER_TRAVEL_M: f32 = 0.020833;
/// Spacing of the finger slots, metres (`(slot - 1) * 0.0095` in `rethink_electric_gripper.xacro`).
pub const SLOT_PITCH_M: f32 = 0.0095;
/// The slot the fingers are mounted in (docs/physics.md, "Stroke").
pub const FINGER_SLOT: u32 = 1;
/// The `basic_soft_tip` pad, metres: 16 mm wide, 7 mm thick, 37 mm tall (`basic_soft_tip.xacro`,
/// `<box size="0.016 0.007 0.037"/>`).
pub const SOFT_TIP_SIZE_M: [f32; 3] = [0.016, 0.007, 0.037];

impl GripperSpec {
    /// Gap between the pad faces at finger travel `travel_m` in slot `slot`, metres (negative: the pads
    /// would overlap, i.e. they have met). From `rethink_electric_gripper.xacro` (finger offset
    /// `(slot - 1) * 0.0095 - 0.011`), `standard_narrow.xacro` (tip 0.01725 outward) and `basic_soft_tip.xacro` (pad
    /// centre 0.0045 inward, 0.007 thick): each face sits `offset + travel + 0.01725 - 0.0045 - 0.0035`
    /// from the centre.
    pub fn soft_tip_gap_m(slot: u32, travel_m: f32) -> f32 {
        let finger_offset_m = (slot as f32 - 1.0) * SLOT_PITCH_M - 0.011;
        2.0 * (finger_offset_m + travel_m + 0.01725 - 0.0045 - SOFT_TIP_SIZE_M[1] / 2.0)
    }

    /// The Baxter gripper with `pad`, standard narrow fingers in [`FINGER_SLOT`].
    pub fn baxter(pad: PadKind) -> Self {
        let [width, thickness, height] = SOFT_TIP_SIZE_M;
        let rubber = Self {
            pad,
            max_opening_m: Self::soft_tip_gap_m(FINGER_SLOT, FINGER_TRAVEL_M),
            pad_thickness_m: thickness,
            pad_width_m: width,
            pad_height_m: height,
            // The gripper base's collision cylinder (radius 0.029 m, `rethink_electric_gripper.xacro`) is
            // centred 0.02 m above the finger frames; the pad's lower edge is 0.075 + 0.0035 m below them
            // (tip frame at the finger's 0.075 m end, pad centre 0.015 m above it, half height 0.0185 m).
            // So the base's underside is 0.02 + 0.0785 - 0.029 = 0.0695 m above the fingertips.
            finger_length_m: 0.0695,
            // `standard_narrow.xacro`: finger box 0.01 x 0.0135 centred 0.01725 out of the finger frame, so
            // its inner face is 0.0105 out, 1.25 mm behind the pad face at 0.00925.
            plate_width_m: 0.01,
            plate_thickness_m: 0.0135,
            plate_recess_m: 0.00125,
            // `standard_narrow.xacro` 0.02 kg plus `basic_soft_tip.xacro` 0.01 kg (the URDF's inertial
            // masses).
            finger_mass_kg: 0.03,
            // Not documented in newtons or m/s; an assumption (docs/physics.md): the 20.8 mm stroke in about
            // 0.2 s.
            finger_speed_m_s: 0.1,
            torsion: PadTorsion::Patch,
        };
        match pad {
            PadKind::Rubber => rubber,
            // The earlier hard-finger model: a round 2 cm finger (its face is the cylinder), 50 g.
            PadKind::HardRound => Self {
                pad_thickness_m: 0.02,
                pad_width_m: 0.02,
                pad_height_m: rubber.finger_length_m,
                finger_mass_kg: 0.05,
                ..rubber
            },
        }
    }

    /// Distance of a finger body's centre from the palm axis when its pad face is `gap_m / 2` from it.
    fn finger_offset_m(&self, gap_m: f32) -> f32 {
        gap_m / 2.0 + self.pad_thickness_m / 2.0
    }
}

impl Default for GripperSpec {
    fn default() -> Self {
        Self::baxter(PadKind::Rubber)
    }
}

/// Half extents of the gripper body above the fingers, metres: the electric gripper base, a cylinder of
/// radius 0.029 m and length 0.1 m lying along the closing direction (`rethink_electric_gripper.xacro`),
/// modelled as its bounding box.
pub const PALM_HALF_EXTENTS_M: [f32; 3] = [0.05, 0.029, 0.029];

/// Where the palm is: the point between the fingertips and the closing direction.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PalmPose {
    /// x of the point between the fingertips, metres.
    pub x_m: f32,
    /// y of the point between the fingertips, metres.
    pub y_m: f32,
    /// Height of the fingertips' lower ends above the table, metres.
    pub z_m: f32,
    /// Closing direction, radians from +x about +z.
    pub closing_rad: f32,
}

impl PalmPose {
    /// The rapier pose of the palm body.
    pub fn pose(&self) -> Pose {
        Pose::from_parts(Vector::new(self.x_m, self.y_m, self.z_m), Rotation::from_rotation_z(self.closing_rad))
    }
}

/// What the finger motors are asked to do.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum FingerCommand {
    /// Move both fingers towards each other, pushing with at most `force_n` each.
    Close {
        /// The most each finger's motor pushes, newtons.
        force_n: f32,
    },
    /// Move both fingers apart, with at most `force_n` each.
    Open {
        /// The most each finger's motor pulls, newtons.
        force_n: f32,
    },
}

/// Handles of the gripper's bodies in a world.
#[derive(Clone, Copy, Debug)]
pub struct Gripper {
    /// The gripper's geometry and drive.
    pub spec: GripperSpec,
    /// The palm: a kinematic body that follows the planned wrist motion.
    pub palm: RigidBodyHandle,
    /// Left (-x of the palm) and right (+x) finger.
    pub fingers: [RigidBodyHandle; 2],
    /// The pads (the fingertip colliders that meet the object).
    pub finger_colliders: [ColliderHandle; 2],
    /// The finger plates above the pads (rubber pads only).
    pub plate_colliders: [Option<ColliderHandle>; 2],
    /// The palm's box ([`PALM_HALF_EXTENTS_M`]).
    pub palm_collider: ColliderHandle,
    /// The joints of the left and right finger to the palm; their motors drive the fingers along the
    /// closing direction.
    pub joints: [ImpulseJointHandle; 2],
}

/// How hard the drive keeps the two fingers symmetric, 1/s: a finger's target speed changes by this much per
/// metre its travel differs from the other finger's. The real fingers are geared to one another (the right
/// finger joint `mimic`s the left with multiplier -1, `rethink_electric_gripper.xacro`), so the object
/// cannot push the pair sideways; here each finger's velocity motor corrects towards the mirror of the
/// other, within v / gain = 1 mm at 0.1 m/s. The correction acts once a step: both fingers move towards
/// each other's mirror, so a free pair's difference `e` becomes `e (1 - 2 gain dt)` a step, which
/// overshoots for `2 gain dt > 1` and grows for `2 gain dt > 2` (at 1/60 s the fingers rattled the
/// object out of the grip during the shake: measured). [`symmetry_gain_per_s`] caps the gain at what the
/// step can realise.
const SYMMETRY_GAIN_PER_S: f32 = 100.0;

/// The symmetry gain a step of `dt_s` seconds can realise: [`SYMMETRY_GAIN_PER_S`], at most `1 / (2 dt)`,
/// the gain that removes a free pair's difference in one step (so the gain holds at 1/240 s and is capped
/// from 1/200 s up).
fn symmetry_gain_per_s(dt_s: f32) -> f32 {
    SYMMETRY_GAIN_PER_S.min(0.5 / dt_s)
}

/// A velocity motor gain far above rapier's default: the stall force of an acceleration-based motor is
/// finger mass x factor x speed error, so with the default factor a 30 g finger at 0.1 m/s stalls at a few
/// newtons; with 1e5 the motor saturates and `motor_max_force` alone sets the squeeze, as on the real
/// gripper whose controller limits current.
const MOTOR_FACTOR: f32 = 1.0e5;

/// Friction of the aluminium finger plate and the palm against a part: the part's own coefficient (the
/// catalog's coefficients are against a hard pad), by the `Min` rule (see [`crate::objects::Material`]).
const HARD_SURFACE_FRICTION: f32 = 1.0;

impl Gripper {
    /// Inserts the palm at `palm` with both fingers fully open. Pad colliders get `pad_hooks` (the
    /// contact modifications of [`crate::scene::contact`]).
    pub fn insert(world: &mut PhysicsWorld, spec: &GripperSpec, palm: PalmPose, pad_hooks: ActiveHooks) -> Self {
        let palm_pose = palm.pose();
        let palm_body = world.bodies.insert(RigidBodyBuilder::kinematic_position_based().pose(palm_pose));
        let [px, py, pz] = PALM_HALF_EXTENTS_M;
        let palm_collider = ColliderBuilder::cuboid(px, py, pz)
            .translation(Vector::new(0.0, 0.0, spec.finger_length_m + pz))
            .friction(HARD_SURFACE_FRICTION)
            .friction_combine_rule(CoefficientCombineRule::Min);
        let palm_collider = world.colliders.insert_with_parent(palm_collider, palm_body, &mut world.bodies);

        let half_t = spec.pad_thickness_m / 2.0;
        let half_h = spec.pad_height_m / 2.0;
        let open_offset = spec.finger_offset_m(spec.max_opening_m);
        let closed_offset = spec.finger_offset_m(0.0);
        let mut fingers = [RigidBodyHandle::invalid(); 2];
        let mut finger_colliders = [ColliderHandle::invalid(); 2];
        let mut plate_colliders = [None; 2];
        let mut joints = [ImpulseJointHandle::invalid(); 2];
        for (i, side) in [-1.0f32, 1.0].into_iter().enumerate() {
            // The finger body's frame is at the pad's centre.
            let local = Vector::new(side * open_offset, 0.0, half_h);
            let finger_pose = palm_pose * Pose::from_translation(local);
            // Rotations locked on the body, translations across the closing axis by the joint (module doc).
            let body = world.bodies.insert(RigidBodyBuilder::dynamic().pose(finger_pose).lock_rotations());
            let pad = match spec.pad {
                PadKind::Rubber => ColliderBuilder::cuboid(half_t, spec.pad_width_m / 2.0, half_h)
                    .friction(HARD_SURFACE_FRICTION)
                    .active_hooks(pad_hooks),
                PadKind::HardRound => ColliderBuilder::cylinder(half_h, half_t)
                    .rotation(Vector::new(std::f32::consts::FRAC_PI_2, 0.0, 0.0))
                    .friction(HARD_SURFACE_FRICTION)
                    .friction_combine_rule(CoefficientCombineRule::Min),
            };
            let pad = pad.mass(spec.finger_mass_kg).collision_groups(super::table::FINGER_GROUPS);
            finger_colliders[i] = world.colliders.insert_with_parent(pad, body, &mut world.bodies);
            if spec.pad == PadKind::Rubber {
                // The aluminium plate from the pad's top to the palm, recessed behind the pad face.
                let plate_h = spec.finger_length_m - spec.pad_height_m;
                let inward_face = -side * half_t;
                let plate_centre_x = inward_face + side * (spec.plate_recess_m + spec.plate_thickness_m / 2.0);
                let plate =
                    ColliderBuilder::cuboid(spec.plate_thickness_m / 2.0, spec.plate_width_m / 2.0, plate_h / 2.0)
                        .translation(Vector::new(plate_centre_x, 0.0, half_h + plate_h / 2.0))
                        .density(0.0)
                        .collision_groups(super::table::FINGER_GROUPS)
                        .friction(HARD_SURFACE_FRICTION)
                        .friction_combine_rule(CoefficientCombineRule::Min);
                plate_colliders[i] = Some(world.colliders.insert_with_parent(plate, body, &mut world.bodies));
            }
            // Joint coordinate = distance of the finger's centre from the palm's axis, along the outward
            // direction of this finger: closing decreases it for both fingers.
            let axis = Vector::new(side, 0.0, 0.0);
            let joint = GenericJointBuilder::new(JointAxesMask::LIN_Y | JointAxesMask::LIN_Z)
                .local_axis1(axis)
                .local_axis2(axis)
                .local_anchor1(Vector::new(0.0, 0.0, half_h))
                .local_anchor2(Vector::ZERO)
                .limits(JointAxis::LinX, [closed_offset, open_offset])
                .motor_velocity(JointAxis::LinX, 0.0, MOTOR_FACTOR)
                .motor_max_force(JointAxis::LinX, 0.0)
                .contacts_enabled(false);
            joints[i] = world.impulse_joints.insert(palm_body, body, joint, true);
            fingers[i] = body;
        }
        Self { spec: *spec, palm: palm_body, fingers, finger_colliders, plate_colliders, palm_collider, joints }
    }

    /// Sets where the kinematic palm must be at the end of the next step. Invariant: the palm translates
    /// only, `palm.closing_rad` stays the one it was inserted with (the fingers cannot rotate: module doc).
    pub fn set_palm_target(&self, world: &mut PhysicsWorld, palm: PalmPose) {
        debug_assert!(
            world.bodies[self.palm].rotation().dot(palm.pose().rotation).abs() > 1.0 - 1e-6,
            "the palm may only translate during a trial"
        );
        world.bodies[self.palm].set_next_kinematic_position(palm.pose());
    }

    /// Drives both finger motors for the next step: each moves at the finger speed (closing or opening)
    /// corrected towards the mirror image of the other finger, pushing with at most the command's force.
    pub fn command(&self, world: &mut PhysicsWorld, command: FingerCommand) {
        let (velocity, force) = match command {
            FingerCommand::Close { force_n } => (-self.spec.finger_speed_m_s, force_n),
            FingerCommand::Open { force_n } => (self.spec.finger_speed_m_s, force_n),
        };
        let travel = self.travel_m(world);
        let gain = symmetry_gain_per_s(world.integration_parameters.dt);
        for (i, (joint, finger)) in self.joints.iter().zip(self.fingers).enumerate() {
            let mirror_error_m = travel[1 - i] - travel[i];
            let target = velocity + gain * mirror_error_m;
            if let Some(j) = world.impulse_joints.get_mut(*joint, true) {
                j.data.set_motor_velocity(JointAxis::LinX, target, MOTOR_FACTOR);
                j.data.set_motor_max_force(JointAxis::LinX, force);
            }
            world.bodies[finger].wake_up(true);
        }
    }

    /// Each finger's distance from the palm axis, outward, metres (the joint coordinates).
    fn travel_m(&self, world: &PhysicsWorld) -> [f32; 2] {
        let palm = world.bodies[self.palm].position();
        let axis = palm.rotation * Vector::X;
        let centre = palm.translation.dot(axis);
        let [left, right] = self.fingers.map(|f| world.bodies[f].translation().dot(axis) - centre);
        [-left, right]
    }

    /// Gap between the pad faces, metres, measured from the bodies (what the gripper's encoder reads).
    pub fn gap_m(&self, world: &PhysicsWorld) -> f32 {
        let palm = world.bodies[self.palm].position();
        let axis = palm.rotation * Vector::X;
        let [left, right] = self.fingers.map(|f| world.bodies[f].translation().dot(axis));
        right - left - self.spec.pad_thickness_m
    }

    /// The gap below which the gripper counts as closed on nothing, metres: Ein judges gripping from the
    /// finger position, `gripperThresh = 3.5` percent of the range (h2r/ein, Feb 2015 `ein.cpp`).
    pub fn closed_gap_m(&self) -> f32 {
        0.035 * self.spec.max_opening_m
    }
}
