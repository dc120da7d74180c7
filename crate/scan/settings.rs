//! The raster sweep's settings, validated at the boundary.

use super::ScanError;
use crate::grasp::{CELL_SIZE_M, GRID_CELLS};
use serde::{Deserialize, Serialize};

/// Side of the square workspace the raster covers, metres (21 model cells of 1 cm).
pub const WORKSPACE_SIDE_M: f32 = GRID_CELLS as f32 * CELL_SIZE_M;

/// How the wrist sweeps and how the IR sensor reads. Defaults follow the paper (Section 2 and 4.2): sensor
/// about 2 cm above the object's top, readings at about 30 Hz while the arm moves.
///
/// The speed and line spacing are not given in the paper; the defaults (9 cm/s, 4 mm between lines) make
/// readings 3 mm apart along a line and 4 mm across, sparse against the 1 mm grid but dense against the
/// 4 mm Parzen kernel, and a sweep of about 2 minutes, in keeping with a Baxter arm scanning slowly.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
#[serde(default)]
pub struct ScanSettings {
    /// Height of the sensor above the object's highest point, metres (> 0).
    pub height_above_top_m: f32,
    /// Wrist speed along the raster path, metres per second (> 0).
    pub speed_m_per_s: f32,
    /// Distance between consecutive raster lines (lines run along x), metres (> 0, <= workspace side).
    pub line_spacing_m: f32,
    /// Sensor reading rate, hertz (> 0).
    pub rate_hz: f32,
    /// Standard deviation of the Gaussian range noise, metres (>= 0).
    pub range_noise_m: f32,
    /// Probability that a reading is lost, in [0, 1).
    pub dropout_probability: f32,
    /// Longest range the sensor reports, metres (> 0); farther surfaces return nothing.
    pub max_range_m: f32,
}

impl Default for ScanSettings {
    fn default() -> Self {
        Self {
            height_above_top_m: 0.02,
            speed_m_per_s: 0.09,
            line_spacing_m: 0.004,
            rate_hz: 30.0,
            range_noise_m: 0.001,
            dropout_probability: 0.02,
            // Baxter's wrist IR range finder reports up to about 0.4 m.
            max_range_m: 0.4,
        }
    }
}

/// At most this many readings per sweep: a guard against settings that would make a scan take forever.
pub const MAX_READINGS: usize = 2_000_000;

impl ScanSettings {
    /// Checks every field; the error names the first bad one.
    pub fn validate(&self) -> Result<(), ScanError> {
        let bad = |name: &'static str, value: f32, reason: &'static str| {
            Err(ScanError::InvalidSetting { name, value: value as f64, reason })
        };
        let positive = [
            ("height_above_top_m", self.height_above_top_m),
            ("speed_m_per_s", self.speed_m_per_s),
            ("line_spacing_m", self.line_spacing_m),
            ("rate_hz", self.rate_hz),
            ("max_range_m", self.max_range_m),
        ];
        for (name, value) in positive {
            if !(value.is_finite() && value > 0.0) {
                return bad(name, value, "must be finite and > 0");
            }
        }
        if self.line_spacing_m > WORKSPACE_SIDE_M {
            return bad("line_spacing_m", self.line_spacing_m, "must not exceed the 0.21 m workspace");
        }
        if !(self.range_noise_m.is_finite() && self.range_noise_m >= 0.0) {
            return bad("range_noise_m", self.range_noise_m, "must be finite and >= 0");
        }
        if !(self.dropout_probability >= 0.0 && self.dropout_probability < 1.0) {
            return bad("dropout_probability", self.dropout_probability, "must be in [0, 1)");
        }
        let path = super::RasterPath::new(self);
        if path.reading_count() > MAX_READINGS {
            return bad(
                "speed_m_per_s",
                self.speed_m_per_s,
                const_format::concatcp!(
                    "must be high enough for a sweep of at most ",
                    MAX_READINGS,
                    " readings at this rate and line spacing"
                ),
            );
        }
        Ok(())
    }
}
