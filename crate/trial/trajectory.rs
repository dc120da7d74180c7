//! The wrist's planned motion: straight moves between palm poses with a trapezoidal speed profile, as a
//! position-controlled arm executes them: accelerate at the limit, cruise at the speed cap, decelerate at
//! the limit to rest; a move too short to reach the cap is triangular (it turns back at
//! `sqrt(accel * length)`). Such a move of length `d` lasts `d / v + v / a`, with `v` the speed it
//! reaches (the cap, or `sqrt(a d)`, which makes it `2 sqrt(d / a)`). Plain f32 arithmetic, with
//! `f32::sqrt` (correctly rounded), so wasm and native agree.

use crate::scene::PalmPose;

/// The limits a move keeps along its path: a speed cap and an acceleration limit (both > 0).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Limits {
    /// Highest speed along the path, m/s.
    pub speed_m_s: f32,
    /// Largest acceleration (and deceleration) along the path, m/s^2.
    pub accel_m_s2: f32,
}

/// One straight move of the palm, `duration_s` long. Its closing angle, if it changes, follows the same
/// fraction of the way as the position; the limits apply to the position.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Move {
    /// The palm's pose at the start.
    pub from: PalmPose,
    /// The palm's pose at the end.
    pub to: PalmPose,
    /// How long the move takes, seconds (0 for a move of no length).
    pub duration_s: f32,
    /// Length of the path, metres (0 for a hold).
    length_m: f32,
    /// Speed reached: the cap, or less for a triangular move; 0 for a hold.
    peak_m_s: f32,
    /// Acceleration at both ends, m/s^2.
    accel_m_s2: f32,
}

impl Move {
    /// The move from `from` to `to` within `limits`, as fast as they allow.
    pub fn new(from: PalmPose, to: PalmPose, limits: Limits) -> Self {
        let (dx, dy, dz) = (to.x_m - from.x_m, to.y_m - from.y_m, to.z_m - from.z_m);
        let length_m = (dx * dx + dy * dy + dz * dz).sqrt();
        let a = limits.accel_m_s2;
        // Triangular when half the move is too short to reach the cap.
        let peak_m_s = limits.speed_m_s.min((a * length_m).sqrt());
        let duration_s = if length_m > 0.0 { length_m / peak_m_s + peak_m_s / a } else { 0.0 };
        Self { from, to, duration_s, length_m, peak_m_s, accel_m_s2: a }
    }

    /// A move that stays at `pose` for `duration_s` seconds.
    pub fn hold(pose: PalmPose, duration_s: f32) -> Self {
        Self { from: pose, to: pose, duration_s, length_m: 0.0, peak_m_s: 0.0, accel_m_s2: 0.0 }
    }

    /// A vertical move by `dz_m` within `limits`.
    pub fn vertical(from: PalmPose, dz_m: f32, limits: Limits) -> Self {
        Self::new(from, PalmPose { z_m: from.z_m + dz_m, ..from }, limits)
    }

    /// Distance covered `t_s` seconds into the move, metres (clamped to the move).
    pub fn distance_m(&self, t_s: f32) -> f32 {
        if self.length_m <= 0.0 {
            return 0.0;
        }
        let (a, v, total) = (self.accel_m_s2, self.peak_m_s, self.duration_s);
        let t = t_s.clamp(0.0, total);
        let ramp_s = v / a;
        if t < ramp_s {
            0.5 * a * t * t
        } else if t > total - ramp_s {
            let left = total - t;
            self.length_m - 0.5 * a * left * left
        } else {
            0.5 * v * ramp_s + v * (t - ramp_s)
        }
        .clamp(0.0, self.length_m)
    }

    /// The palm pose `t_s` seconds into the move (clamped to the move).
    pub fn at(&self, t_s: f32) -> PalmPose {
        // Exactly on `to` at the end (the lerp below may round off it).
        if self.length_m <= 0.0 || t_s >= self.duration_s {
            return self.to;
        }
        let s = self.distance_m(t_s) / self.length_m;
        let lerp = |a: f32, b: f32| a + (b - a) * s;
        PalmPose {
            x_m: lerp(self.from.x_m, self.to.x_m),
            y_m: lerp(self.from.y_m, self.to.y_m),
            z_m: lerp(self.from.z_m, self.to.z_m),
            closing_rad: lerp(self.from.closing_rad, self.to.closing_rad),
        }
    }

    /// Number of steps of `dt_s` this move takes: at least one, none for a move of no duration.
    pub fn steps(&self, dt_s: f32) -> usize {
        if self.duration_s <= 0.0 {
            return 0;
        }
        ((self.duration_s / dt_s).round() as usize).max(1)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const START: PalmPose = PalmPose { x_m: 0.0, y_m: 0.0, z_m: 0.1, closing_rad: 0.0 };
    const LIMITS: Limits = Limits { speed_m_s: 0.4, accel_m_s2: 4.0 };

    /// The largest speed and acceleration between samples `dt` apart (finite differences).
    fn peaks(m: &Move, dt: f32) -> (f32, f32) {
        let n = (m.duration_s / dt).ceil() as usize;
        let s: Vec<f32> = (0..=n + 1).map(|i| m.distance_m(i as f32 * dt)).collect();
        let v: Vec<f32> = s.windows(2).map(|w| (w[1] - w[0]) / dt).collect();
        let a = v.windows(2).map(|w| ((w[1] - w[0]) / dt).abs()).fold(0.0, f32::max);
        (v.iter().copied().fold(0.0, f32::max), a)
    }

    #[test]
    fn trapezoid_reaches_its_pose_within_its_limits() {
        // 0.2 m at 0.4 m/s, 4 m/s^2: 0.1 s ramps (0.02 m each) and 0.16 m of cruise, 0.5 + 0.1 s.
        let m = Move::vertical(START, 0.2, LIMITS);
        assert!((m.duration_s - 0.6).abs() < 1e-6, "{}", m.duration_s);
        assert_eq!(m.at(0.0), START);
        assert_eq!(m.at(m.duration_s).z_m, 0.3);
        assert_eq!(m.at(10.0).z_m, 0.3);
        assert!((m.distance_m(0.1) - 0.02).abs() < 1e-6);
        assert!((m.distance_m(0.3) - 0.1).abs() < 1e-6, "half way at half time");
        let (v, a) = peaks(&m, 2e-3);
        assert!(v <= 0.4 * 1.001 && v > 0.399, "peak speed {v}");
        assert!(a <= 4.0 * 1.02, "peak acceleration {a}");
        assert_eq!(m.steps(1.0 / 240.0), 144);
    }

    #[test]
    fn a_short_move_is_triangular() {
        // 0.02 m < v^2 / a = 0.04 m: peak sqrt(4 x 0.02) = 0.28 m/s, 2 sqrt(0.02 / 4) = 0.141 s.
        let m = Move::vertical(START, -0.02, LIMITS);
        assert!((m.duration_s - 2.0 * (0.02f32 / 4.0).sqrt()).abs() < 1e-6, "{}", m.duration_s);
        assert!((m.at(m.duration_s / 2.0).z_m - 0.09).abs() < 1e-6);
        assert_eq!(m.at(m.duration_s).z_m, START.z_m - 0.02);
        let (v, a) = peaks(&m, 2e-3);
        assert!((v - 0.08f32.sqrt()).abs() < 0.01 && v < 0.4, "peak speed {v}");
        assert!(a <= 4.0 * 1.02, "peak acceleration {a}");
    }

    #[test]
    fn a_move_of_no_length_takes_no_time_and_a_hold_stays() {
        let m = Move::new(START, START, LIMITS);
        assert_eq!((m.duration_s, m.steps(1.0 / 240.0)), (0.0, 0));
        assert_eq!(m.at(0.5), START);
        let h = Move::hold(START, 0.25);
        assert_eq!((h.steps(1.0 / 240.0), h.at(0.1)), (60, START));
    }

    #[test]
    fn a_move_along_a_diagonal_keeps_the_limits_along_its_path() {
        let to = PalmPose { x_m: 0.12, y_m: 0.0, z_m: 0.26, closing_rad: 0.0 };
        let m = Move::new(START, to, LIMITS);
        assert!((m.duration_s - 0.6).abs() < 1e-6, "0.2 m long: {}", m.duration_s);
        assert_eq!(m.at(m.duration_s), to);
    }
}
