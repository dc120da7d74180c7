//! Baxter's left arm, for the speed of the hand: forward kinematics from the URDF's joint table, a
//! straight-down inverse kinematics, and the time Baxter's joint position controller takes for a vertical
//! move of the end effector at a joint position speed ratio.
//!
//! Source: `RethinkRobotics/baxter_common`, `baxter_description/urdf/baxter.urdf` (joints `left_torso_arm_mount`
//! to `left_endpoint`: origins and `velocity` limits, 2.5 rad/s for S0..E1 and 5.0 rad/s for W0..W2);
//! `baxter_interface` `Limb.set_joint_position_speed` ("The default ratio is 0.3"). Ein (Feb 2015) sets
//! no ratio, and moves by position-mode joint commands, so each joint moves at most at 0.3 of its limit.
//! The time of a move at full speed is the slowest joint's `|dq| / (ratio * limit)`; the trial turns that
//! into the hand's speed cap, [`HAND_SPEED_AT_FULL_RATIO_M_S`] times the ratio. The controller's
//! acceleration is not documented: the trial's is an assumption
//! ([`crate::trial::settings::ASSUMED_ARM_ACCEL_M_S2`]).
//!
//! f64 and `libm` (same bits natively and in wasm); the kinematics serve the tests that check the two
//! constants below and docs/physics.md, not a pick.

/// One revolute joint: the URDF origin (roll, pitch, yaw; x, y, z) from the parent link and the
/// velocity limit, rad/s. Every joint turns about its own z.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Joint {
    /// The URDF's joint name, e.g. `left_s0`.
    pub name: &'static str,
    /// The origin's roll, pitch and yaw from the parent link, radians.
    pub rpy: [f64; 3],
    /// The origin's offset from the parent link, metres.
    pub xyz_m: [f64; 3],
    /// The joint's velocity limit, rad/s (0 for the fixed mount).
    pub velocity_limit_rad_s: f64,
}

const HALF_PI: f64 = std::f64::consts::FRAC_PI_2;

/// The left arm's mount on the torso (`left_torso_arm_mount`).
#[expect(clippy::approx_constant, reason = "the URDF writes the mount's yaw as 0.7854, not pi/4: keep its figure")]
pub const MOUNT: Joint = Joint {
    name: "left_torso_arm_mount",
    rpy: [0.0, 0.0, 0.7854],
    xyz_m: [0.024645, 0.219645, 0.118588],
    velocity_limit_rad_s: 0.0,
};

/// S0, S1, E0, E1, W0, W1, W2 of the left arm.
pub const JOINTS: [Joint; 7] = [
    Joint { name: "left_s0", rpy: [0.0, 0.0, 0.0], xyz_m: [0.055695, 0.0, 0.011038], velocity_limit_rad_s: 2.5 },
    Joint { name: "left_s1", rpy: [-HALF_PI, 0.0, 0.0], xyz_m: [0.069, 0.0, 0.27035], velocity_limit_rad_s: 2.5 },
    Joint { name: "left_e0", rpy: [HALF_PI, 0.0, HALF_PI], xyz_m: [0.102, 0.0, 0.0], velocity_limit_rad_s: 2.5 },
    Joint { name: "left_e1", rpy: [-HALF_PI, -HALF_PI, 0.0], xyz_m: [0.069, 0.0, 0.26242], velocity_limit_rad_s: 2.5 },
    Joint { name: "left_w0", rpy: [HALF_PI, 0.0, HALF_PI], xyz_m: [0.10359, 0.0, 0.0], velocity_limit_rad_s: 5.0 },
    Joint { name: "left_w1", rpy: [-HALF_PI, -HALF_PI, 0.0], xyz_m: [0.01, 0.0, 0.2707], velocity_limit_rad_s: 5.0 },
    Joint { name: "left_w2", rpy: [HALF_PI, 0.0, HALF_PI], xyz_m: [0.115975, 0.0, 0.0], velocity_limit_rad_s: 5.0 },
];

/// From the wrist (W2) to the end effector: `left_hand` 0.11355 m, then `left_endpoint` 0.05 m, along z.
pub const HAND_TO_ENDPOINT_M: f64 = 0.11355 + 0.05;

/// `baxter_interface` `Limb.set_joint_position_speed`: the default ratio.
pub const SDK_DEFAULT_SPEED_RATIO: f64 = 0.3;

/// `baxter_interface` `Limb.move_to_neutral`: the SDK's neutral pose, a seed for the inverse kinematics.
pub const NEUTRAL_Q: [f64; 7] = [0.0, -0.55, 0.0, 0.75, 0.0, 1.26, 0.0];

type Mat4 = [[f64; 4]; 4];

fn transform(rpy: [f64; 3], xyz: [f64; 3]) -> Mat4 {
    let (sr, cr) = (libm::sin(rpy[0]), libm::cos(rpy[0]));
    let (sp, cp) = (libm::sin(rpy[1]), libm::cos(rpy[1]));
    let (sy, cy) = (libm::sin(rpy[2]), libm::cos(rpy[2]));
    [
        [cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr, xyz[0]],
        [sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr, xyz[1]],
        [-sp, cp * sr, cp * cr, xyz[2]],
        [0.0, 0.0, 0.0, 1.0],
    ]
}

fn mul(a: &Mat4, b: &Mat4) -> Mat4 {
    let mut m = [[0.0; 4]; 4];
    for (i, row) in m.iter_mut().enumerate() {
        for (j, v) in row.iter_mut().enumerate() {
            *v = (0..4).map(|k| a[i][k] * b[k][j]).sum();
        }
    }
    m
}

/// The end effector's (`left_gripper`) pose in Baxter's base frame for joint angles `q`.
pub fn forward(q: &[f64; 7]) -> Mat4 {
    let mut m = transform(MOUNT.rpy, MOUNT.xyz_m);
    for (joint, angle) in JOINTS.iter().zip(q) {
        m = mul(&mul(&m, &transform(joint.rpy, joint.xyz_m)), &transform([0.0, 0.0, *angle], [0.0; 3]));
    }
    mul(&m, &transform([0.0; 3], [0.0, 0.0, HAND_TO_ENDPOINT_M]))
}

/// How far the pose `q` is from the end effector at `target_m` pointing straight down with its x axis
/// along the base's x: position error, the tool axis' x, y and z + 1, and the x axis' y.
fn error(q: &[f64; 7], target_m: [f64; 3]) -> [f64; 7] {
    let m = forward(q);
    [m[0][3] - target_m[0], m[1][3] - target_m[1], m[2][3] - target_m[2], m[0][2], m[1][2], m[2][2] + 1.0, m[1][0]]
}

/// Joint angles that put the end effector at `target_m`, pointing straight down, by damped Gauss-Newton
/// steps from `seed` (the arm's redundancy is resolved by staying near the seed). `None` if it does not
/// converge to a micrometre.
pub fn straight_down(seed: [f64; 7], target_m: [f64; 3]) -> Option<[f64; 7]> {
    let mut q = seed;
    for _ in 0..200 {
        let e = error(&q, target_m);
        if e.iter().map(|v| v * v).sum::<f64>() < 1e-14 {
            return Some(q);
        }
        // Finite-difference Jacobian, column j = d error / d q_j.
        let mut jac = [[0.0f64; 7]; 7];
        for j in 0..7 {
            let mut dq = q;
            dq[j] += 1e-6;
            let ej = error(&dq, target_m);
            for i in 0..7 {
                jac[i][j] = (ej[i] - e[i]) / 1e-6;
            }
        }
        // (J^T J + lambda I) step = -J^T e, solved by Gaussian elimination with partial pivoting.
        let mut a = [[0.0f64; 8]; 7];
        for i in 0..7 {
            for j in 0..7 {
                a[i][j] = (0..7).map(|k| jac[k][i] * jac[k][j]).sum::<f64>() + if i == j { 1e-4 } else { 0.0 };
            }
            a[i][7] = -(0..7).map(|k| jac[k][i] * e[k]).sum::<f64>();
        }
        for c in 0..7 {
            let pivot = (c..7).max_by(|x, y| a[*x][c].abs().total_cmp(&a[*y][c].abs()))?;
            a.swap(c, pivot);
            for r in 0..7 {
                if r != c {
                    let f = a[r][c] / a[c][c];
                    let pivot_row = a[c];
                    for (x, p) in a[r][c..].iter_mut().zip(&pivot_row[c..]) {
                        *x -= f * p;
                    }
                }
            }
        }
        for (i, qi) in q.iter_mut().enumerate() {
            *qi += a[i][7] / a[i][i];
        }
    }
    None
}

/// The time of a vertical end-effector move of `dz_m` from `from_m` (straight down) under joint position
/// control at `speed_ratio`: the slowest joint's `|dq| / (ratio * limit)`, seconds, and that joint's
/// index. `None` if either end is out of reach.
pub fn vertical_move_s(from_m: [f64; 3], dz_m: f64, speed_ratio: f64) -> Option<(f64, usize)> {
    let a = straight_down(NEUTRAL_Q, from_m)?;
    let b = straight_down(a, [from_m[0], from_m[1], from_m[2] + dz_m])?;
    (0..7)
        .map(|i| ((b[i] - a[i]).abs() / (speed_ratio * JOINTS[i].velocity_limit_rad_s), i))
        .max_by(|x, y| x.0.total_cmp(&y.0))
}

/// Where Ein picks with the left arm, in Baxter's base frame, metres: the `crane2left` workspace pose's
/// x, y (0.646, 0.254) and, for z, the table (`leftTableZ` 0.177 below the base) plus Ein's end-effector
/// height above a cell's model (`graspDepth` 0.07 m; a model height of 0 here) plus the trial's 0.10 m
/// lift before the shake (h2r/ein 067f202e `ein.cpp`).
pub const SHAKE_START_M: [f64; 3] = [0.646, 0.254, -0.177 + 0.07 + 0.10];

/// How far the limiting joint, S1, turns for Ein's +0.2 m shake stroke from [`SHAKE_START_M`], radians
/// (the straight-down inverse kinematics gives 0.4033; E1 turns 0.04 and W1 0.36, whose limit is twice
/// S1's). Checked against [`vertical_move_s`] by a test.
pub const SHAKE_S1_TURN_RAD: f64 = 0.403;

/// The stroke that [`SHAKE_S1_TURN_RAD`] is for, metres (Ein's shake).
pub const SHAKE_STROKE_M: f64 = 0.2;

/// The hand's speed along a vertical move at a joint position speed ratio of 1, m/s: the shake's stroke
/// over the time S1 takes for it at its full limit (0.2 m x 2.5 rad/s / 0.403 rad = 1.24 m/s; 0.372 m/s
/// at the SDK's 0.3). Taken as the hand's speed cap for every vertical move of the trial: the joints'
/// turns grow about in proportion to the travel near this pose.
pub const HAND_SPEED_AT_FULL_RATIO_M_S: f32 =
    (SHAKE_STROKE_M * JOINTS[1].velocity_limit_rad_s / SHAKE_S1_TURN_RAD) as f32;

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn neutral_pose_is_in_front_of_the_robot() {
        let m = forward(&NEUTRAL_Q);
        // The SDK's neutral pose holds the left gripper in front of and to the left of the torso.
        assert!(m[0][3] > 0.5 && m[0][3] < 0.8 && m[1][3] > 0.1, "{:?}", [m[0][3], m[1][3], m[2][3]]);
    }

    #[test]
    fn the_hand_speed_comes_from_s1_at_the_shake_stroke() {
        for ratio in [SDK_DEFAULT_SPEED_RATIO, 1.0] {
            let (t, joint) = vertical_move_s(SHAKE_START_M, SHAKE_STROKE_M, ratio).expect("in reach");
            assert_eq!(JOINTS[joint].name, "left_s1");
            let turn_rad = t * ratio * JOINTS[joint].velocity_limit_rad_s;
            assert!((turn_rad - SHAKE_S1_TURN_RAD).abs() < 0.0005, "S1 turns {turn_rad} rad");
            let speed = SHAKE_STROKE_M / t;
            let cap = ratio * f64::from(HAND_SPEED_AT_FULL_RATIO_M_S);
            assert!((speed - cap).abs() / cap < 0.002, "derived {speed} m/s, cap {cap} m/s at ratio {ratio}");
        }
    }
}
