//! Settings of a pick trial, with defaults and validation.

use super::arm;
use super::setting_table::TRIAL_SETTING_TABLE;
use crate::scene::{GripperSpec, PadKind, PadTorsion, SceneSettings};
use serde::{Deserialize, Serialize};

/// Baxter's default holding force, a fraction of the gripper's full force: `holding_force` 30 percent in
/// `baxter_interface.Gripper` (`RethinkRobotics/baxter_interface`, `src/baxter_interface/gripper.py`,
/// `valid_parameters`); Ein sets no force, so the default applies.
pub const HOLDING_FORCE_FRACTION: f32 = 0.30;
/// The gripper's full (100 percent) force, newtons. No Rethink document gives it; a third-party wrapper's
/// comment maps 0-100 percent to 0-30 N (unverified), the gripper's URDF joint effort limit is 20 N (a
/// simulation value). An assumption: 30 N (docs/physics.md shows the results at 100 percent too).
pub const FULL_FORCE_N: f32 = 30.0;
/// How far the fingertips go below the perceived model's height at the target cell, metres: Ein's pick
/// height, 7 cm of `graspDepth` above the cell's model height for the end effector, whose fingertips are
/// about 11 cm below it (`pickFlushFactor`), so about 4 cm below the model (h2r/ein 067f202e `ein.cpp`;
/// the later d0a2a78 writes the same rule as `graspDepthOffset = -0.04`).
pub const EIN_GRASP_BELOW_MODEL_M: f32 = 0.04;
/// Ein's shake: the end effector jumps +0.2 m and back, twice (`shake it up and down`, h2r/ein 067f202e).
pub const EIN_SHAKE_STROKE_M: f32 = 0.20;
/// The hand's acceleration limit, m/s^2: ASSUMED. No source gives the acceleration of Baxter's joint
/// position controller. The `MoveIt` limit `max_acceleration` 1.0 rad/s^2 (`RethinkRobotics/baxter_simulator`,
/// `baxter_moveit_config/config/joint_limits.yaml`) is a planner's setting, and the authors' lab's copy
/// (`h2r/baxter_h2r_packages`, same file) sets `has_acceleration_limits: false`; Rethink's SDK wiki says
/// only that the joints are series elastic and the motor loop runs at 1 kHz. 4.0 m/s^2 (about 0.4 g) was
/// chosen before any result with it was seen: between the earlier cosine shake's 3.4 m/s^2 peak and its
/// lift's 6.8 m/s^2, one limit for every move, so the lift is no longer harder than the shake.
pub const ASSUMED_ARM_ACCEL_M_S2: f32 = 4.0;

/// Everything a trial depends on besides the object, the grasp and the seed. Plain data; use
/// [`TrialSettings::validate`] before running.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
#[serde(default)]
pub struct TrialSettings {
    /// Half-range of the uniform servo error in x and y, metres (the paper's visual servoing is
    /// imperfect: a few millimetres).
    pub servo_noise_m: f32,
    /// Half-range of the uniform servo error of the closing angle, radians (a few degrees).
    pub servo_noise_rad: f32,
    /// The fingertips: Rethink's rubber soft tip, or the hard round finger of the earlier model.
    pub pad: PadKind,
    /// How the rubber pads' contact patches resist twist: a uniformly pressed patch, or rapier's corner
    /// points (the earlier model, for the sensitivity table).
    pub pad_torsion: PadTorsion,
    /// Squeeze of each finger, newtons: Baxter's default holding force, [`HOLDING_FORCE_FRACTION`] of
    /// [`FULL_FORCE_N`].
    pub grip_force_n: f32,
    /// Simulated seconds per step.
    pub timestep_s: f32,
    /// Solver substeps per step.
    pub solver_iterations: usize,
    /// How far the fingertips go below the perceived model's height at the target cell, metres (Ein's
    /// rule, [`EIN_GRASP_BELOW_MODEL_M`]); never below the table.
    pub grasp_below_model_m: f32,
    /// Height of the lift after closing, metres.
    pub lift_m: f32,
    /// Stroke of each shake movement (up, down, twice), metres.
    pub shake_stroke_m: f32,
    /// Baxter's joint position speed ratio, above 0 and at most 1: the SDK's default 0.3
    /// ([`arm::SDK_DEFAULT_SPEED_RATIO`]), which Ein's Feb 2015 version leaves in force; its June 2015
    /// version sets full speed (1.0) before the shake. The hand's speed cap is the ratio times
    /// [`arm::HAND_SPEED_AT_FULL_RATIO_M_S`] ([`TrialSettings::arm_speed_m_s`]).
    pub speed_ratio: f32,
    /// The hand's acceleration limit in every arm move, m/s^2: [`ASSUMED_ARM_ACCEL_M_S2`].
    pub arm_accel_m_s2: f32,
    /// Rate at which body poses are recorded when asked for, Hz.
    pub pose_sample_hz: f32,
    /// Gap below which colliders get speculative contacts, metres ([`SceneSettings::prediction_distance_m`]:
    /// a smaller one is faster and changes the records).
    pub prediction_distance_m: f32,
    /// How much the servo error grows where the scan sees the object poorly: the half-ranges are
    /// `servo_noise_* x (1 + gain x (1 - v))`, `v` the object's visible share
    /// ([`crate::objects::visible_share`]). [`POOR_VIEW_SERVO_GAIN`]; 0 turns it off.
    pub poor_view_servo_gain: f32,
    /// Half-range of the uniform offset in x and y of where the object is put down before a pick, metres
    /// ([`PLACEMENT_NOISE_M`]; 0 puts it on its reference pose).
    pub placement_noise_m: f32,
    /// Half-range of the uniform yaw offset of where the object is put down, radians
    /// ([`PLACEMENT_NOISE_RAD`]).
    pub placement_noise_rad: f32,
    /// Longest time the object is let settle on the table before the servo, seconds ([`SETTLE_S`]); the
    /// settle ends early once the object is at rest. 0: no settle, the object starts 0.5 mm above its
    /// mark as it did before the scatter was modelled.
    pub settle_s: f32,
    /// Range `[lo, hi]` of the rubber pads' friction coefficient, drawn uniformly per pick
    /// ([`PAD_FRICTION_RANGE`]; `[0.7, 0.7]` fixes it at [`crate::objects::Material::rubber_pad_friction`]).
    pub pad_friction_range: [f32; 2],
    /// Run every stage to its end, and let the object come to rest after a failure, as the trial did
    /// before it stopped early (`false` by default). A trial stops as soon as its outcome is certain: the
    /// close once the fingers have shut on nothing, the lift and the shake once the fingers have shut
    /// and touch no part of the object (it is out of them), and a failed trial ends there. The outcome (success, stage, reason)
    /// is the same either way (`tests/physics_trial.rs`); the record's end-of-trial figures
    /// (`displacement_m`, `rotation_rad`, `needs_reset`, `rest_bottom_m`, `simulated_s`) describe the
    /// object where the trial ended, so set this for them to describe it at rest after every stage has
    /// run. A trial that records poses rests a dropped object after its record is taken, so an animation
    /// shows the drop land and the record is the same recorded or not.
    pub run_to_end: bool,
}

/// The servo's error at an object the scan does not see at all, as a multiple of its base error minus one:
/// the half-ranges are 1 + 2 = 3 times the base ones at visible share 0. ASSUMED: the paper says only that
/// orientation servoing on the big syringe (poor contrast, transparent tip) was "imprecise", with similar
/// problems on the clear pitcher and the icosahedron (Section 4.2); 3x the base +-3 mm (+-9 mm) is about a
/// quarter of the 38 mm opening, an error that still leaves some grasps working, as the paper's robot did.
pub const POOR_VIEW_SERVO_GAIN: f32 = 2.0;
/// Half-range of where the object comes to rest in x and y when put back on its mark, metres. ASSUMED: the
/// authors returned objects to the reference pose by hand (Section 4.2, "we monitored the object and
/// returned it to the reference pose"); a hand putting an object back on a mark is good to about 5 mm.
pub const PLACEMENT_NOISE_M: f32 = 0.005;
/// Half-range of the yaw of an object put back on its mark, radians (5 degrees; ASSUMED as
/// [`PLACEMENT_NOISE_M`]).
pub const PLACEMENT_NOISE_RAD: f32 = 5.0 * std::f32::consts::PI / 180.0;
/// Longest settle of an object put down before a pick, seconds. ASSUMED: a drop of 2 mm lands in 20 ms and a
/// rocking object comes to rest within a few tenths of a second; the settle stops once the object is at rest.
pub const SETTLE_S: f32 = 0.3;
/// Range of the rubber pads' friction coefficient: the Engineering ToolBox's rubber on dry concrete,
/// 0.6-0.85 (the range whose middle is [`crate::objects::Material::rubber_pad_friction`]), drawn per pick:
/// dust, wear and the skin oil of handling move a pad's friction within such a range from pick to pick.
pub const PAD_FRICTION_RANGE: [f32; 2] = [0.6, 0.85];

impl Default for TrialSettings {
    fn default() -> Self {
        let scene = SceneSettings::default();
        Self {
            servo_noise_m: 0.003,
            servo_noise_rad: 3.0f32.to_radians(),
            pad: PadKind::Rubber,
            pad_torsion: PadTorsion::Patch,
            grip_force_n: HOLDING_FORCE_FRACTION * FULL_FORCE_N,
            timestep_s: scene.timestep_s,
            solver_iterations: scene.solver_iterations,
            grasp_below_model_m: EIN_GRASP_BELOW_MODEL_M,
            lift_m: 0.10,
            shake_stroke_m: EIN_SHAKE_STROKE_M,
            speed_ratio: arm::SDK_DEFAULT_SPEED_RATIO as f32,
            arm_accel_m_s2: ASSUMED_ARM_ACCEL_M_S2,
            pose_sample_hz: 30.0,
            prediction_distance_m: scene.prediction_distance_m,
            poor_view_servo_gain: POOR_VIEW_SERVO_GAIN,
            placement_noise_m: PLACEMENT_NOISE_M,
            placement_noise_rad: PLACEMENT_NOISE_RAD,
            settle_s: SETTLE_S,
            pad_friction_range: PAD_FRICTION_RANGE,
            run_to_end: false,
        }
    }
}

/// A setting out of its range.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
#[error("trial setting `{name}` = {} is invalid: {expected}", as_given(*.value))]
pub struct SettingError {
    /// The setting's field name in [`TrialSettings`].
    pub name: &'static str,
    /// The value given (an `f32` setting widened to `f64`).
    pub value: f64,
    /// Its range, in words ([`crate::trial::Allowed::words`] for a setting of the table).
    pub expected: String,
}

/// A checked value as the user wrote it: an `f32` setting widened to `f64` is written as the `f32` it is
/// (`1.6`, not `1.600000023841858`, which is what the widened value prints); an `f64` as it is.
pub(crate) fn as_given(value: f64) -> String {
    let narrow = value as f32;
    if f64::from(narrow) == value {
        narrow.to_string()
    } else {
        value.to_string()
    }
}

impl TrialSettings {
    /// Checks every numeric field against its range in [`TRIAL_SETTING_TABLE`], in the table's order; NaN
    /// and infinities are rejected everywhere.
    pub fn validate(&self) -> Result<(), SettingError> {
        TRIAL_SETTING_TABLE.iter().try_for_each(|spec| spec.check(self))
    }

    /// The hand's speed cap in the arm's moves, m/s: [`Self::speed_ratio`] of the speed at full ratio.
    pub fn arm_speed_m_s(&self) -> f32 {
        self.speed_ratio * arm::HAND_SPEED_AT_FULL_RATIO_M_S
    }

    /// These settings with the real robot's scatter off: the servo error the same for every object, the
    /// object on its reference pose with no settle, the pads' friction fixed at the middle of its range.
    /// The rest (the base servo error among it) is unchanged.
    pub fn without_scatter(self) -> Self {
        // The catalog's pad friction is the same for every material.
        let fixed = crate::objects::Material::default().rubber_pad_friction();
        Self {
            poor_view_servo_gain: 0.0,
            placement_noise_m: 0.0,
            placement_noise_rad: 0.0,
            settle_s: 0.0,
            pad_friction_range: [fixed, fixed],
            ..self
        }
    }

    /// Half-ranges of the servo error (x and y in metres, the closing angle in radians) at an object of
    /// visible share `visible_share` (0 to 1): the base ones times `1 + poor_view_servo_gain x (1 - v)`.
    pub fn servo_half_ranges(&self, visible_share: f32) -> (f32, f32) {
        let scale = 1.0 + self.poor_view_servo_gain * (1.0 - visible_share.clamp(0.0, 1.0));
        (self.servo_noise_m * scale, self.servo_noise_rad * scale)
    }

    /// The pads' friction coefficient for a uniform draw `u` in [0, 1] over
    /// [`TrialSettings::pad_friction_range`].
    pub fn pad_friction(&self, u: f32) -> f32 {
        let [lo, hi] = self.pad_friction_range;
        lo + (hi - lo) * u
    }

    /// The gripper these settings put on the arm.
    pub fn gripper(&self) -> GripperSpec {
        GripperSpec { torsion: self.pad_torsion, ..GripperSpec::baxter(self.pad) }
    }

    /// The scene's solver settings.
    pub fn scene(&self) -> SceneSettings {
        SceneSettings {
            timestep_s: self.timestep_s,
            solver_iterations: self.solver_iterations,
            prediction_distance_m: self.prediction_distance_m,
            ..SceneSettings::default()
        }
    }
}
