//! One pick, stage by stage: servo, guarded descent, close, lift, shake, put back (the module's overview
//! lists the stages).

use rand::{Rng, SeedableRng};
use rand_pcg::Pcg64Mcg;
use rapier3d::prelude::*;

use super::trajectory::{Limits, Move};
use super::{BodyPose, FailureReason, PoseFrame, SettingError, Stage, TrialError, TrialRecord, TrialSettings};
use crate::grasp::GraspCell;
use crate::objects::{ObjectShapes, ObjectSpec};
use crate::scene::{FingerCommand, ObjectOnTable, ObjectPlacement, PalmPose, Scene, SceneSettings, RELEASE_HEIGHT_M};

/// The object counts as lifted when its lowest point is this high above the table, metres.
pub const LIFTED_CLEARANCE_M: f32 = 0.01;
/// Height of the fingertips above the object's top while servoing, metres.
pub const HOVER_CLEARANCE_M: f32 = 0.03;
/// Lowest the fingertips go above the table, metres. Ein clamps the pick to the fingertips flush with the
/// table (`pickFlushFactor`); rigid tips on a rigid table would rub it while closing, so they stop 1 mm
/// short (an assumption; the real arm's compliance lets the tips touch it).
pub const MIN_FINGERTIP_HEIGHT_M: f32 = 0.001;
/// Vertical contact force on the gripper that stops the guarded descent, newtons (the wrist's force
/// sensing stops the arm when a finger or the palm lands on the object instead of beside it).
pub const DESCENT_STOP_FORCE_N: f32 = 5.0;
/// Final displacement (metres) or rotation (radians) beyond which the object needs putting back.
/// (A clean pick puts the object down within a few millimetres of where it was.)
pub const RESET_DISPLACEMENT_M: f32 = 0.02;
/// Final rotation beyond which the object needs putting back, radians (about 20 degrees; see
/// [`RESET_DISPLACEMENT_M`]).
pub const RESET_ROTATION_RAD: f32 = 0.35;

/// Longest step of a guarded move (the descent that stops on contact, the lowering that stops when the
/// object touches the table), seconds: the stop is checked between steps, so the palm overshoots the
/// contact by up to a step's travel, and a contact force read as a step's impulse over the step falls as
/// the step grows (a fingertip landing on a light rim gives it one impulse, resolved within a step).
/// Measured at 1/60 s: the mug's descent stopped 5 mm lower than at 1/240 s and the backed-off palm still
/// pressed it with hundreds of newtons; at 1/120 s the red bowl's rim tipped 0.3 rad under a finger
/// reading 1-4 N a step and the palm went 15 mm lower. So a guarded move splits each step into
/// `round(dt / GUARDED_STEP_S)` equal steps: the guard behaves as at 1/240 s, the step it was tuned at
/// (at which nothing changes), whatever the trial's step.
const GUARDED_STEP_S: f32 = 1.0 / 240.0;
/// How far the wrist backs off after the guarded descent stopped on contact, metres.
const DESCENT_BACK_OFF_M: f32 = 0.003;
/// Speed cap of the guarded descent, m/s (an assumption, as in the earlier hard-finger model), with the
/// arm's acceleration limit, and never above the arm's cap. Slower than the arm's other moves: the
/// kinematic palm cannot give like Baxter's series-elastic arm when a fingertip lands on the object, and
/// at 0.37 m/s the contact solver pushed the 2-3 mm a step sinks in out at up to 3 m/s (the soak test's
/// packing tape flew off the table).
const DESCENT_SPEED_M_S: f32 = 0.2;
/// Time the fingers get to close or open, seconds: 0.1 m/s per finger covers its 19 mm of travel in
/// 0.19 s, and the squeeze settles in the rest (assumptions, like the holds below).
const CLOSE_S: f32 = 0.35;
const OPEN_S: f32 = 0.25;
const SETTLE_S: f32 = 0.05;
const HOLD_AFTER_SHAKE_S: f32 = 0.15;
/// Rest after a failure, seconds, for a dropped object to land before the record measures where it lies
/// (only with [`TrialSettings::run_to_end`] or recorded poses).
const FAILURE_REST_S: f32 = 0.3;
const RETREAT_CLEARANCE_M: f32 = 0.05;

/// Height of the object's lowest point above the table when the hand lets go of it on its mark, metres
/// (with a settle: [`TrialSettings::settle_s`] above 0). ASSUMED: a hand setting an object down lets go a
/// few millimetres up; 2 mm lands in 20 ms.
pub const HAND_RELEASE_HEIGHT_M: f32 = 0.002;
/// The object is at rest when its speed stays below this, m/s, and its angular speed below
/// [`REST_ANGULAR_SPEED_RAD_S`], for [`REST_STEPS`] steps in a row (ASSUMED: 5 mm/s moves it under 0.1 mm
/// in the 20 ms the servo takes to see it).
const REST_SPEED_M_S: f32 = 0.005;
/// Angular speed below which the object is at rest, rad/s (ASSUMED as [`REST_SPEED_M_S`]).
const REST_ANGULAR_SPEED_RAD_S: f32 = 0.05;
/// Steps in a row the object must be still for (5 steps, 21 ms at 1/240 s): a rocking object is still for
/// an instant at each turn.
const REST_STEPS: usize = 5;

/// Runs one pick of `object` at `grasp`. `model_height_m` is the perceived 1 cm model's height at the
/// grasp's cell ([`crate::depth::HeightModel::height_m`] of the robot's scan), which sets the grasp height;
/// `seed` draws the servo error; `record_poses` keeps the bodies' poses for animation.
pub fn pick(
    object: &ObjectSpec,
    grasp: GraspCell,
    model_height_m: f32,
    settings: &TrialSettings,
    seed: u64,
    record_poses: bool,
) -> Result<TrialRecord, TrialError> {
    check_inputs(grasp, model_height_m, settings)?;
    pick_shapes(&ObjectShapes::new(object)?, grasp, model_height_m, settings, seed, record_poses)
}

/// [`pick`] of an object whose shapes were built beforehand ([`ObjectShapes::new`] validated it): the
/// picks of [`pick_many`](super::pick_many) and the oracle share one set. Gives the same record as [`pick`].
pub fn pick_shapes(
    shapes: &ObjectShapes<'_>,
    grasp: GraspCell,
    model_height_m: f32,
    settings: &TrialSettings,
    seed: u64,
    record_poses: bool,
) -> Result<TrialRecord, TrialError> {
    let grasp = check_inputs(grasp, model_height_m, settings)?;
    Ok(Pick::new(shapes, grasp, model_height_m, settings, seed, record_poses, None).run())
}

/// [`pick_shapes`] that tells `after_step` the [`Stage`] and the length (seconds) of every world step once
/// it is taken (a stage's steps include its settling holds; the rest after a failure counts to the failed
/// stage), e.g. to time the stages (`examples/trial_cost.rs --stages`, docs/benchmarks.md). Gives the same
/// record as [`pick`].
pub fn pick_observed(
    shapes: &ObjectShapes<'_>,
    grasp: GraspCell,
    model_height_m: f32,
    settings: &TrialSettings,
    seed: u64,
    after_step: &mut dyn FnMut(Stage, f32),
) -> Result<TrialRecord, TrialError> {
    let grasp = check_inputs(grasp, model_height_m, settings)?;
    Ok(Pick::new(shapes, grasp, model_height_m, settings, seed, false, Some(after_step)).run())
}

/// Checks what a pick gets besides the object; returns the grasp checked.
pub(super) fn check_inputs(
    grasp: GraspCell,
    model_height_m: f32,
    settings: &TrialSettings,
) -> Result<GraspCell, TrialError> {
    settings.validate()?;
    let grasp = GraspCell::new(grasp.ix, grasp.iy, grasp.orientation)?;
    if !model_height_m.is_finite() {
        return Err(TrialError::Setting(SettingError {
            name: "model_height_m",
            value: model_height_m as f64,
            expected: "a finite height".to_owned(),
        }));
    }
    Ok(grasp)
}

/// The state of one running trial.
struct Pick<'a> {
    settings: &'a TrialSettings,
    /// The perceived model's height at the target cell, metres.
    model_height_m: f32,
    scene: Scene,
    /// The palm pose commanded last.
    palm: PalmPose,
    /// The servoed pose in the object's frame (the grasp's pose plus the servo error): the record's
    /// executed pose.
    executed: PalmPose,
    /// The object's mark: where the hand put it down (its placement, on the table top).
    mark: Pose,
    frames: Option<Vec<PoseFrame>>,
    sample_every: usize,
    /// Time simulated, in guarded steps (a step of the trial's timestep is `guard_split` of them).
    steps: usize,
    /// How many guarded steps a step of the trial's timestep makes: `round(dt / GUARDED_STEP_S)`, at least 1.
    guard_split: usize,
    /// Health of the simulation, sampled with the poses (see the record's fields of the same names).
    lowest_object_m: f32,
    max_finger_drift_m: f32,
    /// The stage the steps belong to, and who is told of each step ([`pick_observed`]).
    stage: Stage,
    after_step: Option<&'a mut dyn FnMut(Stage, f32)>,
}

impl<'a> Pick<'a> {
    fn new(
        object: &ObjectShapes<'_>,
        grasp: GraspCell,
        model_height_m: f32,
        settings: &'a TrialSettings,
        seed: u64,
        record: bool,
        after_step: Option<&'a mut dyn FnMut(Stage, f32)>,
    ) -> Self {
        let mut rng = Pcg64Mcg::seed_from_u64(seed);
        let mut unit = || rng.random_range(-1.0f32..=1.0);
        // The servo error is drawn first, as before the scatter was modelled; its size follows from how
        // much of the object the scan sees (the share is cast only if it matters).
        let visible_share = if settings.poor_view_servo_gain > 0.0 { object.visible_share() } else { 1.0 };
        let (half_m, half_rad) = settings.servo_half_ranges(visible_share);
        let (dx, dy, da) = (unit() * half_m, unit() * half_m, unit() * half_rad);
        // Then, in this order: where the object is put down, and the pads' friction.
        let placement = ObjectPlacement {
            x_m: unit() * settings.placement_noise_m,
            y_m: unit() * settings.placement_noise_m,
            yaw_rad: unit() * settings.placement_noise_rad,
            release_height_m: if settings.settle_s > 0.0 { HAND_RELEASE_HEIGHT_M } else { RELEASE_HEIGHT_M },
        };
        let pad_friction = settings.pad_friction((unit() + 1.0) / 2.0);
        let scene_settings = SceneSettings { pad_friction, ..settings.scene() };
        let mut placed = ObjectOnTable::new(object, &scene_settings, placement);
        let rest = settle(&mut placed, settings.settle_s);
        // The servo finds the object where it came to rest, in the table's plane, and aims at the grasp in
        // the object's frame, with its error.
        let target = grasp.gripper_pose();
        let executed = PalmPose {
            x_m: target.x_m + dx,
            y_m: target.y_m + dy,
            z_m: object.reference_top_m() + HOVER_CLEARANCE_M,
            closing_rad: target.closing_rad + da,
        };
        let palm = rest.carry(executed);
        let scene = Scene::with_gripper(placed, object, &settings.gripper(), palm);
        let sample_every = ((1.0 / (settings.pose_sample_hz * settings.timestep_s)).round() as usize).max(1);
        let mut pick = Self {
            settings,
            model_height_m,
            scene,
            palm,
            executed,
            mark: Pose::from_parts(
                Vector::new(placement.x_m, placement.y_m, 0.0),
                Rotation::from_rotation_z(placement.yaw_rad),
            ),
            frames: record.then(Vec::new),
            sample_every,
            steps: 0,
            guard_split: ((settings.timestep_s / GUARDED_STEP_S).round() as usize).max(1),
            lowest_object_m: f32::INFINITY,
            max_finger_drift_m: 0.0,
            stage: Stage::Descend,
            after_step,
        };
        pick.sample();
        pick
    }

    fn run(mut self) -> TrialRecord {
        let s = *self.settings;
        let force_n = s.grip_force_n;
        let hover = self.palm;
        let grip_gap_m;
        let outcome = 'trial: {
            // 1. The servo has put the open gripper above the grasp; the object settles on the table.
            self.scene.command(FingerCommand::Open { force_n });
            self.hold(SETTLE_S);

            // 2. Descent to Ein's grasp height (guarded: the arm stops if pushed back).
            let grip_z = (self.model_height_m - s.grasp_below_model_m).max(MIN_FINGERTIP_HEIGHT_M);
            let arm = Limits { speed_m_s: s.arm_speed_m_s(), accel_m_s2: s.arm_accel_m_s2 };
            let descending = Limits { speed_m_s: arm.speed_m_s.min(DESCENT_SPEED_M_S), ..arm };
            if self.follow_guarded(Move::new(hover, PalmPose { z_m: grip_z, ..hover }, descending)) {
                // Landed on something: back off so the kinematic wrist does not keep pressing it into
                // the table (the real arm stops and releases the push the same way).
                let here = self.palm;
                self.follow(Move::vertical(here, DESCENT_BACK_OFF_M, arm));
            }

            // Fingers that have shut on nothing and touch nothing stay so under the closing force, so
            // that state decides the close, the lift and the shake at once (Self::follow_unless).
            self.stage = Stage::Close;
            self.scene.command(FingerCommand::Close { force_n });
            self.hold_unless(CLOSE_S, Self::out_of_fingers);
            grip_gap_m = self.scene.gripper.gap_m(&self.scene.world);
            if self.shut() {
                break 'trial (Stage::Close, Some(FailureReason::Missed));
            }
            let grip_pose = self.palm;

            // 3. Lift and shake.
            self.stage = Stage::Lift;
            if self.follow_unless(Move::vertical(grip_pose, s.lift_m, arm), Self::out_of_fingers) || !self.held() {
                break 'trial (Stage::Lift, Some(FailureReason::SlippedOnLift));
            }
            let lifted = self.palm;
            self.stage = Stage::Shake;
            for _ in 0..2 {
                if self.follow_unless(Move::vertical(lifted, s.shake_stroke_m, arm), Self::out_of_fingers) {
                    break 'trial (Stage::Shake, Some(FailureReason::DroppedInShake));
                }
                let top = self.palm;
                if self.follow_unless(Move::vertical(top, -s.shake_stroke_m, arm), Self::out_of_fingers) {
                    break 'trial (Stage::Shake, Some(FailureReason::DroppedInShake));
                }
            }
            if self.hold_unless(HOLD_AFTER_SHAKE_S, Self::out_of_fingers) || !self.held() {
                break 'trial (Stage::Shake, Some(FailureReason::DroppedInShake));
            }

            // 4. Put it back where it was taken (a guarded move: it stops when the object touches the
            // table, as a place motion does, so a grip that slid or turned does not press it into the
            // table), open, move away.
            self.stage = Stage::Release;
            let here = self.palm;
            self.follow_until(
                Move::new(here, PalmPose { z_m: grip_pose.z_m + 0.002, ..grip_pose }, arm),
                Scene::object_touches_table,
            );
            self.scene.command(FingerCommand::Open { force_n });
            self.hold(OPEN_S);
            let low = self.palm;
            let away = PalmPose { z_m: hover.z_m + RETREAT_CLEARANCE_M, ..low };
            self.follow(Move::new(low, away, arm));
            self.hold(SETTLE_S);
            if self.scene.object_bottom_m() > LIFTED_CLEARANCE_M {
                break 'trial (Stage::Release, Some(FailureReason::Stuck));
            }
            (Stage::Done, None)
        };
        // A failed trial leaves the gripper where it failed. Its outcome is known; the object is let come
        // to rest before the record describes it only when asked for (TrialSettings::run_to_end).
        let failed = outcome.1.is_some();
        if failed && s.run_to_end {
            self.hold(FAILURE_REST_S);
        }
        // How far the object ended from its mark (the reference pose without the placement's scatter).
        let pose = self.scene.object_pose();
        let displacement_m = (pose.translation - self.mark.translation).length();
        let rotation_rad = pose.rotation.angle_between(self.mark.rotation);
        self.sample();
        let record = TrialRecord {
            success: !failed,
            stage: outcome.0,
            reason: outcome.1,
            executed_x_m: self.executed.x_m,
            executed_y_m: self.executed.y_m,
            executed_closing_rad: self.executed.closing_rad,
            grip_gap_m,
            displacement_m,
            rotation_rad,
            needs_reset: displacement_m > RESET_DISPLACEMENT_M || rotation_rad > RESET_ROTATION_RAD,
            simulated_s: self.scene.time_s,
            lowest_object_m: self.lowest_object_m,
            rest_bottom_m: self.scene.object_bottom_m(),
            max_finger_drift_m: self.max_finger_drift_m,
            poses: None,
        };
        // An animation shows a dropped object land; the record, taken above, is the same recorded or not.
        if failed && !s.run_to_end && self.frames.is_some() {
            self.hold(FAILURE_REST_S);
        }
        TrialRecord { poses: self.frames, ..record }
    }

    /// Still gripping (fingers not shut) with the object off the table.
    fn held(&self) -> bool {
        !self.shut() && self.scene.object_bottom_m() > LIFTED_CLEARANCE_M
    }

    /// The fingers have closed past Ein's threshold: nothing is between them.
    fn shut(&self) -> bool {
        self.scene.gripper.gap_m(&self.scene.world) < self.scene.gripper.closed_gap_m()
    }

    /// The fingers are shut and touch no part of the object: the object is out of them for good, the
    /// state in which the trial stops early ([`Self::follow_unless`]). The gap alone is not enough: at a
    /// long step (1/60 s) the pads squeeze a thin mug rim below the closed gap for a step and open on it
    /// again (measured: 5 of 20 mug picks that hold to the end dipped so in the shake).
    fn out_of_fingers(&self) -> bool {
        self.shut() && !self.scene.fingers_touch_object()
    }

    /// One step of the trial's timestep.
    fn step(&mut self, palm: PalmPose) {
        self.step_ticks(palm, self.guard_split);
    }

    /// One step of the world's current timestep, `ticks` guarded steps long (the unit of `steps`).
    fn step_ticks(&mut self, palm: PalmPose, ticks: usize) {
        self.scene.gripper.set_palm_target(&mut self.scene.world, palm);
        self.scene.step();
        if let Some(after_step) = self.after_step.as_mut() {
            after_step(self.stage, self.scene.world.integration_parameters.dt);
        }
        self.palm = palm;
        let before = self.steps / (self.sample_every * self.guard_split);
        self.steps += ticks;
        if self.steps / (self.sample_every * self.guard_split) != before {
            self.sample();
        }
    }

    fn follow(&mut self, m: Move) {
        self.follow_unless(m, |_| false);
    }

    /// Follows `m`, and stops after the first step at which the outcome `decided` holds, unless the trial
    /// runs to its end ([`TrialSettings::run_to_end`]); true if it stopped. `decided` must be a state the
    /// rest of the move cannot undo, so that stopping keeps the outcome of the whole move: the steps up to
    /// the stop are the same either way.
    fn follow_unless(&mut self, m: Move, decided: fn(&Self) -> bool) -> bool {
        let n = m.steps(self.settings.timestep_s);
        for i in 1..=n {
            self.step(m.at(i as f32 * m.duration_s / n as f32));
            if !self.settings.run_to_end && decided(self) {
                return true;
            }
        }
        false
    }

    /// Follows `m` until the gripper presses down on something; true if it stopped on contact.
    fn follow_guarded(&mut self, m: Move) -> bool {
        self.follow_until(m, |scene| scene.gripper_vertical_contact_force_n() > DESCENT_STOP_FORCE_N)
    }

    /// Follows `m` until `stop` holds for the scene, then stays where it is; true if it stopped early.
    /// Steps of at most about [`GUARDED_STEP_S`].
    fn follow_until(&mut self, m: Move, stop: impl Fn(&Scene) -> bool) -> bool {
        let split = self.guard_split;
        let dt = self.settings.timestep_s / split as f32;
        self.scene.world.integration_parameters.dt = dt;
        let n = m.steps(dt);
        let mut stopped = false;
        for i in 1..=n {
            if stop(&self.scene) {
                stopped = true;
                break;
            }
            self.step_ticks(m.at(i as f32 * m.duration_s / n as f32), 1);
        }
        self.scene.world.integration_parameters.dt = self.settings.timestep_s;
        stopped
    }

    fn hold(&mut self, duration_s: f32) {
        self.follow(Move::hold(self.palm, duration_s));
    }

    /// [`Self::hold`] that stops once `decided` holds ([`Self::follow_unless`]); true if it stopped.
    fn hold_unless(&mut self, duration_s: f32, decided: fn(&Self) -> bool) -> bool {
        self.follow_unless(Move::hold(self.palm, duration_s), decided)
    }

    /// Updates the health figures and records a pose frame if asked for.
    fn sample(&mut self) {
        self.lowest_object_m = self.lowest_object_m.min(self.scene.object_bottom_m());
        let g = self.scene.gripper;
        let palm = *self.scene.world.bodies[g.palm].position();
        for f in g.fingers {
            // In the palm frame a finger may only move along x, at half its length above the tips.
            let local = palm.inverse_transform_point(self.scene.world.bodies[f].translation());
            let dz = local.z - g.spec.pad_height_m / 2.0;
            let drift = (local.y * local.y + dz * dz).sqrt();
            self.max_finger_drift_m =
                self.max_finger_drift_m.max(if drift.is_finite() { drift } else { f32::INFINITY });
        }
        let Some(frames) = self.frames.as_mut() else { return };
        let bodies = &self.scene.world.bodies;
        let pose_of = |h: RigidBodyHandle| {
            let p = bodies[h].position();
            BodyPose { position_m: p.translation.to_array(), quaternion: p.rotation.to_array() }
        };
        let g = &self.scene.gripper;
        frames.push(PoseFrame {
            time_s: self.scene.time_s,
            palm: pose_of(g.palm),
            fingers: g.fingers.map(pose_of),
            object: pose_of(self.scene.object),
        });
    }
}

/// The object's pose in the table's plane: what the servo localises.
#[derive(Clone, Copy, Debug)]
struct PlanarPose {
    x_m: f32,
    y_m: f32,
    yaw_rad: f32,
}

impl PlanarPose {
    /// `local`, a palm pose in the object's frame, in the world's.
    fn carry(&self, local: PalmPose) -> PalmPose {
        let (sin, cos) = (libm::sinf(self.yaw_rad), libm::cosf(self.yaw_rad));
        PalmPose {
            x_m: self.x_m + cos * local.x_m - sin * local.y_m,
            y_m: self.y_m + sin * local.x_m + cos * local.y_m,
            z_m: local.z_m,
            closing_rad: local.closing_rad + self.yaw_rad,
        }
    }
}

/// Lets the object just put down come to rest on the table, before the gripper comes over it: steps the
/// world until the object has been still for [`REST_STEPS`] steps, for at most `settle_s` seconds (none
/// at 0). Returns where it rests in the table's plane: its frame's x, y and the heading of its x axis.
fn settle(placed: &mut ObjectOnTable, settle_s: f32) -> PlanarPose {
    let dt = placed.world.integration_parameters.dt;
    let mut still = 0;
    for _ in 0..(settle_s / dt).round() as usize {
        placed.step();
        let body = placed.body();
        let at_rest = body.linvel().length() < REST_SPEED_M_S && body.angvel().length() < REST_ANGULAR_SPEED_RAD_S;
        still = if at_rest { still + 1 } else { 0 };
        if still >= REST_STEPS {
            break;
        }
    }
    let pose = placed.body().position();
    let heading = pose.rotation * Vector::X;
    PlanarPose { x_m: pose.translation.x, y_m: pose.translation.y, yaw_rad: libm::atan2f(heading.y, heading.x) }
}
