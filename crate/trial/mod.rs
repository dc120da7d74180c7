//! One arm pull: a pick trial in the rapier [`scene`](crate::scene), following docs/pipeline.md.
//!
//! 1. Servo above the grasp with seeded pose noise (x, y and closing angle).
//! 2. Descend to Ein's grasp height, 4 cm below the *perceived* 1 cm model's height at the target cell and
//!    never below the table (the robot knows only its scan, not the object), a position-controlled move
//!    that stops if the wrist is pushed back (it landed on the object); close the fingers with a force
//!    limit and detect "gripping" from the finger gap (not fully closed).
//! 3. Lift, then shake: 0.20 m up and down twice at the speed of Baxter's joint position controller
//!    (its speed ratio's cap, an assumed acceleration limit: [`trajectory`]).
//!    Still gripping and off the table -> held.
//! 4. Lower, open, move away: if the object still hangs on the gripper it is stuck (a failure).
//!
//! Success is decided only by what the simulated bodies do: the finger gap the motors reach against the
//! object, and where the object is. Every trial builds a fresh scene with the object in its reference
//! pose, so a [`TrialRecord`] depends only on (object, grasp, model height, settings, seed); trials of one
//! object may share its shapes ([`pick_shapes`]), which changes nothing in the records. Every figure is in
//! docs/physics.md with its source; what a trial costs, in docs/benchmarks.md.

pub mod arm;
mod batch;
mod count;
mod error;
pub mod oracle;
mod pick;
pub mod record;
pub mod setting_table;
pub mod settings;
pub mod trajectory;

pub use batch::{pick_many, PickReport, TrialSummary};
pub use count::Count;
pub use error::TrialError;
pub use pick::{
    pick, pick_observed, pick_shapes, DESCENT_STOP_FORCE_N, HOVER_CLEARANCE_M, LIFTED_CLEARANCE_M,
    MIN_FINGERTIP_HEIGHT_M, RESET_DISPLACEMENT_M, RESET_ROTATION_RAD,
};
pub use record::{BodyPose, FailureReason, PoseFrame, Stage, TrialRecord};
pub use setting_table::{
    setting_spec, trial_setting_rows, Allowed, Basis, End, Limit, SettingRow, SettingSpec, SettingValue,
    TRIAL_SETTING_TABLE,
};
pub use settings::{SettingError, TrialSettings};

/// Per-trial seeds, e.g. from (arm, trial number): see [`crate::seed`].
pub use crate::seed::derive_seed;
