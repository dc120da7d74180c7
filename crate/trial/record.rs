//! What a trial produced: how far it got, why it failed, whether the object needs a reset, and optionally
//! the bodies' poses over time for the demo's animation.

use serde::{Deserialize, Serialize};

/// The stages of a pick, in order.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash, Serialize, Deserialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
#[serde(rename_all = "snake_case")]
pub enum Stage {
    /// Moving down to the grasp height.
    Descend,
    /// Closing the fingers.
    Close,
    /// Lifting the object off the table.
    Lift,
    /// Shaking it up and down.
    Shake,
    /// Lowering, opening and moving away.
    Release,
    /// Every stage passed.
    Done,
}

impl Stage {
    /// The JSON name (`descend`, ..., `done`).
    pub fn name(self) -> &'static str {
        match self {
            Stage::Descend => "descend",
            Stage::Close => "close",
            Stage::Lift => "lift",
            Stage::Shake => "shake",
            Stage::Release => "release",
            Stage::Done => "done",
        }
    }
}

/// Why a pick failed.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
#[serde(rename_all = "snake_case")]
pub enum FailureReason {
    /// The fingers closed fully: nothing between them.
    Missed,
    /// The object stayed on the table (or fell) while lifting.
    SlippedOnLift,
    /// The object fell out during the shake.
    DroppedInShake,
    /// After opening and moving away the object still hangs on the gripper.
    Stuck,
}

impl FailureReason {
    /// The JSON name (`missed`, `slipped_on_lift`, ...).
    pub fn name(self) -> &'static str {
        match self {
            FailureReason::Missed => "missed",
            FailureReason::SlippedOnLift => "slipped_on_lift",
            FailureReason::DroppedInShake => "dropped_in_shake",
            FailureReason::Stuck => "stuck",
        }
    }
}

/// A body's pose: position in metres and orientation as a unit quaternion `[x, y, z, w]`.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
pub struct BodyPose {
    /// Position in the world frame, metres.
    pub position_m: [f32; 3],
    /// Orientation, `[x, y, z, w]`, unit length.
    pub quaternion: [f32; 4],
}

/// The poses of all moving bodies at one instant.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
pub struct PoseFrame {
    /// Simulated time since the trial started, seconds.
    pub time_s: f32,
    /// The palm's pose.
    pub palm: BodyPose,
    /// Left and right finger.
    pub fingers: [BodyPose; 2],
    /// The object's pose.
    pub object: BodyPose,
}

/// The outcome of one pick. It depends only on (object, grasp, settings, seed).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
pub struct TrialRecord {
    /// Held through the shake and released cleanly.
    pub success: bool,
    /// The last stage entered (`done` on success).
    pub stage: Stage,
    /// Why it failed; `None` (JSON `null`) on success.
    pub reason: Option<FailureReason>,
    /// x of the gripper pose actually executed (grasp pose plus servo error), metres.
    pub executed_x_m: f32,
    /// y of the executed pose, metres.
    pub executed_y_m: f32,
    /// Closing direction of the executed pose, radians from +x.
    pub executed_closing_rad: f32,
    /// Finger gap when the close finished, metres (on a miss, when the fingers shut: the trial stops
    /// there unless it runs to its end, `TrialSettings::run_to_end`).
    pub grip_gap_m: f32,
    /// How far the object's frame ended from its reference position, metres. "Ended": where the trial
    /// ended. A failed trial ends when its outcome is known (the object may still be falling) unless it
    /// runs to its end (`TrialSettings::run_to_end`); then the object has come to rest. Recording poses
    /// does not change the record.
    pub displacement_m: f32,
    /// Angle between the object's final and reference orientation, radians (final as in
    /// [`Self::displacement_m`]).
    pub rotation_rad: f32,
    /// The object was moved or knocked over and must be put back in its reference pose before the next
    /// pick on a real robot (the simulation always starts from the reference pose). Judged from
    /// [`Self::displacement_m`] and [`Self::rotation_rad`], so for a failure only at rest when the trial ran
    /// to its end.
    pub needs_reset: bool,
    /// Simulated time of the whole trial, seconds: up to the moment its outcome was known, unless it ran
    /// to its end.
    pub simulated_s: f32,
    /// Lowest point the object reached during the trial (sampled at the pose rate), metres above the
    /// table top. Negative values are contact penetration; a dropped object's impact can briefly reach
    /// about a centimetre (the soak test bounds it); the 10 cm table is never crossed.
    pub lowest_object_m: f32,
    /// Lowest point of the object at the end of the trial, metres above the table top (at rest: about
    /// zero, never below a millimetre or two of contact penetration; a failure that stopped early may
    /// leave it in the air).
    pub rest_bottom_m: f32,
    /// Largest distance a finger strayed from its joint axis (sampled), metres: a few tenths of a
    /// millimetre in a healthy trial, large if the joints exploded.
    pub max_finger_drift_m: f32,
    /// Body poses sampled at `TrialSettings::pose_sample_hz`, if asked for.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub poses: Option<Vec<PoseFrame>>,
}
