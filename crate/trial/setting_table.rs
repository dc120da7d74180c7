//! The table of every user-changeable trial setting: its name (the serde field name of
//! [`TrialSettings`], with an index for an element of an array field), unit, allowed range or values,
//! whether its default is sourced or assumed, and what it means. The one source of each setting's range:
//! [`TrialSettings::validate`] checks against these rows, the CLI's `settings` command, the JS
//! `trialSettingsTable()` and docs/cli.md's generated section list them. Defaults are never written here:
//! each row reads its value from a [`TrialSettings`], so [`SettingSpec::default_value`] is
//! `TrialSettings::default()`'s.

use super::settings::{SettingError, TrialSettings};
use crate::scene::{PadKind, PadTorsion};
use serde::Serialize;

/// One end of a setting's range.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Limit {
    /// A number in the setting's unit.
    Value(f32),
    /// `1 / n` in the setting's unit, written `1/n` (a timestep as a rate).
    Inverse(f32),
    /// The fingers' length (from the fingertips up to the gripper base) of the settings' gripper, metres.
    FingerLength,
    /// The value of another setting of the same [`TrialSettings`], by its table name.
    Setting(&'static str),
}

/// One end of a range and whether the end itself is allowed.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct End {
    /// Where the range ends.
    pub limit: Limit,
    /// Whether a value equal to the limit is allowed.
    pub inclusive: bool,
}

/// `limit` itself allowed.
const fn at(limit: f32) -> End {
    End { limit: Limit::Value(limit), inclusive: true }
}

/// Only values beyond `limit`.
const fn beyond(limit: f32) -> End {
    End { limit: Limit::Value(limit), inclusive: false }
}

/// What values a setting may take.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Allowed {
    /// A number from `lo` to `hi` (NaN and infinities never).
    Range {
        /// The lower end.
        lo: End,
        /// The upper end.
        hi: End,
    },
    /// One of these values (an enum's variants, written by their serde names).
    OneOf(&'static [SettingValue]),
    /// `true` or `false`.
    TrueOrFalse,
}

/// Where a setting's default comes from.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
#[serde(rename_all = "snake_case")]
pub enum Basis {
    /// A document of the robot, its software or the paper gives it (docs/physics.md names the source).
    Sourced,
    /// No source gives it: an assumption, stated in docs/physics.md.
    Assumed,
    /// A setting of the simulation itself (solver, recording), not a fact about the robot.
    Numerical,
}

/// A setting's value as JSON writes it: a number, an enum's name, or a boolean.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
#[serde(untagged)]
pub enum SettingValue {
    /// A real-valued setting.
    Number(f32),
    /// A count.
    Count(usize),
    /// Which fingertip.
    Pad(PadKind),
    /// Which twist model.
    Torsion(PadTorsion),
    /// A switch.
    Bool(bool),
}

impl SettingValue {
    /// The value as a number, for a numeric setting's range check.
    fn number(self) -> Option<f64> {
        match self {
            SettingValue::Number(v) => Some(v.into()),
            SettingValue::Count(n) => Some(n as f64),
            _ => None,
        }
    }
}

/// One row of [`TRIAL_SETTING_TABLE`].
#[derive(Clone, Copy, Debug)]
pub struct SettingSpec {
    /// The serde field name; `field[i]` for element `i` of an array field.
    pub name: &'static str,
    /// Unit of the value (`m`, `rad`, `N`, `s`, `m/s^2`, `Hz`); empty for a pure number, a count or a name.
    pub unit: &'static str,
    /// The values it may take.
    pub allowed: Allowed,
    /// Where its default comes from.
    pub basis: Basis,
    /// What it is, in one line, with its source or assumption in short.
    pub meaning: &'static str,
    /// Reads the setting from a whole set of settings.
    pub read: fn(&TrialSettings) -> SettingValue,
}

/// The rubber tip and the hard round finger.
const PADS: &[SettingValue] = &[SettingValue::Pad(PadKind::Rubber), SettingValue::Pad(PadKind::HardRound)];
/// The patch and the corners.
const TORSIONS: &[SettingValue] =
    &[SettingValue::Torsion(PadTorsion::Patch), SettingValue::Torsion(PadTorsion::Corners)];

/// `lo` to `hi`, both allowed.
const fn closed(lo: f32, hi: f32) -> Allowed {
    Allowed::Range { lo: at(lo), hi: at(hi) }
}

/// Above `lo`, at most `hi`.
const fn above(lo: f32, hi: f32) -> Allowed {
    Allowed::Range { lo: beyond(lo), hi: at(hi) }
}

/// Every user-changeable trial setting, in the order of [`TrialSettings`]' fields (the order
/// [`TrialSettings::validate`] checks them in, so that the first bad field is the one reported).
pub const TRIAL_SETTING_TABLE: &[SettingSpec] = &[
    SettingSpec {
        name: "servo_noise_m",
        unit: "m",
        allowed: closed(0.0, 0.02),
        basis: Basis::Sourced,
        meaning: "half-range of the uniform servo error in x and y (the paper's servoing errs a few millimetres)",
        read: |s| SettingValue::Number(s.servo_noise_m),
    },
    SettingSpec {
        name: "servo_noise_rad",
        unit: "rad",
        allowed: closed(0.0, 0.5),
        basis: Basis::Sourced,
        meaning: "half-range of the uniform servo error of the closing angle (a few degrees)",
        read: |s| SettingValue::Number(s.servo_noise_rad),
    },
    SettingSpec {
        name: "pad",
        unit: "",
        allowed: Allowed::OneOf(PADS),
        basis: Basis::Sourced,
        meaning: "the fingertips: Rethink's rubber soft tip, or the hard round finger of the earlier model",
        read: |s| SettingValue::Pad(s.pad),
    },
    SettingSpec {
        name: "pad_torsion",
        unit: "",
        allowed: Allowed::OneOf(TORSIONS),
        basis: Basis::Assumed,
        meaning: "twist resistance of the rubber pads: a uniformly pressed patch, or rapier's corner points",
        read: |s| SettingValue::Torsion(s.pad_torsion),
    },
    SettingSpec {
        name: "grip_force_n",
        unit: "N",
        allowed: above(0.0, 200.0),
        basis: Basis::Assumed,
        meaning: "squeeze of each finger: the SDK's 30 % holding force of an assumed 30 N full force",
        read: |s| SettingValue::Number(s.grip_force_n),
    },
    SettingSpec {
        name: "timestep_s",
        unit: "s",
        allowed: Allowed::Range {
            lo: End { limit: Limit::Inverse(2000.0), inclusive: true },
            hi: End { limit: Limit::Inverse(60.0), inclusive: true },
        },
        basis: Basis::Numerical,
        meaning: "simulated seconds per physics step",
        read: |s| SettingValue::Number(s.timestep_s),
    },
    SettingSpec {
        name: "solver_iterations",
        unit: "",
        allowed: closed(1.0, 32.0),
        basis: Basis::Numerical,
        meaning: "contact solver iterations per step",
        read: |s| SettingValue::Count(s.solver_iterations),
    },
    SettingSpec {
        name: "grasp_below_model_m",
        unit: "m",
        allowed: Allowed::Range { lo: at(0.0), hi: End { limit: Limit::FingerLength, inclusive: false } },
        basis: Basis::Sourced,
        meaning: "how far the fingertips go below the perceived model's height at the cell (Ein's pick height)",
        read: |s| SettingValue::Number(s.grasp_below_model_m),
    },
    SettingSpec {
        name: "lift_m",
        unit: "m",
        allowed: above(0.02, 0.5),
        basis: Basis::Assumed,
        meaning: "height of the lift after closing, before the shake",
        read: |s| SettingValue::Number(s.lift_m),
    },
    SettingSpec {
        name: "shake_stroke_m",
        unit: "m",
        allowed: closed(0.0, 0.5),
        basis: Basis::Sourced,
        meaning: "stroke of each shake movement, up and down twice (Ein's shake)",
        read: |s| SettingValue::Number(s.shake_stroke_m),
    },
    SettingSpec {
        name: "speed_ratio",
        unit: "",
        allowed: above(0.0, 1.0),
        basis: Basis::Sourced,
        meaning: "Baxter's joint position speed ratio (the SDK's default; Ein's later version sets 1.0)",
        read: |s| SettingValue::Number(s.speed_ratio),
    },
    SettingSpec {
        name: "arm_accel_m_s2",
        unit: "m/s^2",
        allowed: closed(0.5, 50.0),
        basis: Basis::Assumed,
        meaning: "the hand's acceleration limit in every arm move (no source gives the controller's)",
        read: |s| SettingValue::Number(s.arm_accel_m_s2),
    },
    SettingSpec {
        name: "pose_sample_hz",
        unit: "Hz",
        allowed: above(0.0, 1000.0),
        basis: Basis::Numerical,
        meaning: "rate at which body poses are recorded when asked for (changes no outcome)",
        read: |s| SettingValue::Number(s.pose_sample_hz),
    },
    SettingSpec {
        name: "prediction_distance_m",
        unit: "m",
        allowed: above(0.0, 0.05),
        basis: Basis::Numerical,
        meaning: "gap below which colliders get speculative contacts (smaller is faster, changes the records)",
        read: |s| SettingValue::Number(s.prediction_distance_m),
    },
    SettingSpec {
        name: "poor_view_servo_gain",
        unit: "",
        allowed: closed(0.0, 10.0),
        basis: Basis::Assumed,
        meaning: "growth of the servo error where the scan sees the object poorly: x (1 + gain (1 - visible share))",
        read: |s| SettingValue::Number(s.poor_view_servo_gain),
    },
    SettingSpec {
        name: "placement_noise_m",
        unit: "m",
        allowed: closed(0.0, 0.02),
        basis: Basis::Assumed,
        meaning: "half-range of where the object is put down in x and y (a hand putting it back on its mark)",
        read: |s| SettingValue::Number(s.placement_noise_m),
    },
    SettingSpec {
        name: "placement_noise_rad",
        unit: "rad",
        allowed: closed(0.0, 0.5),
        basis: Basis::Assumed,
        meaning: "half-range of the yaw at which the object is put down",
        read: |s| SettingValue::Number(s.placement_noise_rad),
    },
    SettingSpec {
        name: "settle_s",
        unit: "s",
        allowed: closed(0.0, 2.0),
        basis: Basis::Assumed,
        meaning: "longest settle of the object on the table before the servo (ends once it is at rest)",
        read: |s| SettingValue::Number(s.settle_s),
    },
    SettingSpec {
        name: "pad_friction_range[0]",
        unit: "",
        allowed: above(0.0, 2.0),
        basis: Basis::Sourced,
        meaning:
            "lowest friction coefficient of the rubber pads, drawn uniformly per pick (rubber on hard dry surfaces)",
        read: |s| SettingValue::Number(s.pad_friction_range[0]),
    },
    SettingSpec {
        name: "pad_friction_range[1]",
        unit: "",
        allowed: Allowed::Range {
            lo: End { limit: Limit::Setting("pad_friction_range[0]"), inclusive: true },
            hi: at(2.0),
        },
        basis: Basis::Sourced,
        meaning: "highest friction coefficient of the rubber pads (equal to the lowest fixes it)",
        read: |s| SettingValue::Number(s.pad_friction_range[1]),
    },
    SettingSpec {
        name: "run_to_end",
        unit: "",
        allowed: Allowed::TrueOrFalse,
        basis: Basis::Numerical,
        meaning: "run every stage of a failed trial instead of stopping once its outcome is certain (same outcomes)",
        read: |s| SettingValue::Bool(s.run_to_end),
    },
];

/// The row of the setting named `name` (`pad_friction_range[1]`), if there is one.
pub fn setting_spec(name: &str) -> Option<&'static SettingSpec> {
    TRIAL_SETTING_TABLE.iter().find(|s| s.name == name)
}

impl Limit {
    /// The limit's value for `settings`, in the setting's unit (`f32`, the settings' own precision, so that
    /// a setting at a limit compares equal to it).
    fn resolve(self, settings: &TrialSettings) -> f32 {
        match self {
            Limit::Value(v) => v,
            Limit::Inverse(n) => 1.0 / n,
            Limit::FingerLength => settings.gripper().finger_length_m,
            Limit::Setting(name) => match setting_spec(name).map(|s| (s.read)(settings)) {
                Some(SettingValue::Number(v)) => v,
                Some(SettingValue::Count(n)) => n as f32,
                // The table's own rows name only numeric settings (a unit test checks).
                _ => f32::NAN,
            },
        }
    }

    /// The limit in words (`0.02`, `1/60`, `the finger length`, `pad_friction_range[0]`).
    fn words(self) -> String {
        match self {
            Limit::Value(v) => v.to_string(),
            Limit::Inverse(n) => format!("1/{n}"),
            Limit::FingerLength => "the finger length".to_owned(),
            Limit::Setting(name) => name.to_owned(),
        }
    }

    /// Whether the limit is a number (which is then followed by the unit).
    fn is_number(self) -> bool {
        matches!(self, Limit::Value(_) | Limit::Inverse(_))
    }
}

impl End {
    /// Whether `value` is on the allowed side of this end, as the lower end (`lower`) or the upper one.
    /// False for NaN.
    fn admits(self, value: f64, lower: bool, settings: &TrialSettings) -> bool {
        let limit = f64::from(self.limit.resolve(settings));
        match (lower, self.inclusive) {
            (true, true) => value >= limit,
            (true, false) => value > limit,
            (false, true) => value <= limit,
            (false, false) => value < limit,
        }
    }
}

impl Allowed {
    /// The allowed values in words, as error messages and tables write them: `0 to 0.02 m`, `above 0 and
    /// at most 200 N`, `0 to below the finger length`, `one of rubber, hard_round`.
    pub fn words(&self, unit: &str) -> String {
        let Allowed::Range { lo, hi } = *self else {
            return match self {
                Allowed::OneOf(values) => {
                    let names: Vec<String> = values.iter().map(SettingValue::name).collect();
                    format!("one of {}", names.join(", "))
                }
                _ => "true or false".to_owned(),
            };
        };
        let unit = if unit.is_empty() || !hi.limit.is_number() { String::new() } else { format!(" {unit}") };
        let (l, h) = (lo.limit.words(), hi.limit.words());
        match (lo.inclusive, hi.inclusive) {
            (true, true) if lo.limit.is_number() => format!("{l} to {h}{unit}"),
            (true, true) => format!("at least {l} and at most {h}{unit}"),
            (true, false) => format!("{l} to below {h}{unit}"),
            (false, true) => format!("above {l} and at most {h}{unit}"),
            (false, false) => format!("above {l} and below {h}{unit}"),
        }
    }
}

impl SettingValue {
    /// The value as a table cell: a number as Rust writes an `f32` (shortest), an enum by its serde name.
    pub fn name(&self) -> String {
        match *self {
            SettingValue::Number(v) => v.to_string(),
            SettingValue::Count(n) => n.to_string(),
            SettingValue::Pad(PadKind::Rubber) => "rubber".to_owned(),
            SettingValue::Pad(PadKind::HardRound) => "hard_round".to_owned(),
            SettingValue::Torsion(PadTorsion::Patch) => "patch".to_owned(),
            SettingValue::Torsion(PadTorsion::Corners) => "corners".to_owned(),
            SettingValue::Bool(b) => b.to_string(),
        }
    }
}

impl SettingSpec {
    /// The setting's value in `TrialSettings::default()`.
    pub fn default_value(&self) -> SettingValue {
        (self.read)(&TrialSettings::default())
    }

    /// Checks this setting of `settings` against its range; NaN and infinities fail every range.
    pub fn check(&self, settings: &TrialSettings) -> Result<(), SettingError> {
        let Allowed::Range { lo, hi } = self.allowed else {
            // Enums and booleans: serde admits only their values.
            return Ok(());
        };
        let Some(value) = (self.read)(settings).number() else { return Ok(()) };
        if value.is_finite() && lo.admits(value, true, settings) && hi.admits(value, false, settings) {
            Ok(())
        } else {
            Err(SettingError { name: self.name, value, expected: self.allowed.words(self.unit) })
        }
    }

    /// The row as data (the CLI's `settings --json`, JS `trialSettingsTable()`), limits resolved at the
    /// default settings.
    pub fn row(&self) -> SettingRow {
        let defaults = TrialSettings::default();
        let (lo, hi) = match self.allowed {
            Allowed::Range { lo, hi } => (Some(lo), Some(hi)),
            _ => (None, None),
        };
        SettingRow {
            name: self.name,
            unit: self.unit,
            default: self.default_value(),
            allowed: self.allowed.words(self.unit),
            lo: lo.map(|e| e.limit.resolve(&defaults)),
            lo_inclusive: lo.map(|e| e.inclusive),
            hi: hi.map(|e| e.limit.resolve(&defaults)),
            hi_inclusive: hi.map(|e| e.inclusive),
            values: match self.allowed {
                Allowed::OneOf(values) => Some(values.to_vec()),
                Allowed::TrueOrFalse => Some(vec![SettingValue::Bool(false), SettingValue::Bool(true)]),
                Allowed::Range { .. } => None,
            },
            basis: self.basis,
            meaning: self.meaning,
        }
    }
}

/// One setting as data: [`SettingSpec`] with its default read and its limits resolved at the defaults.
#[derive(Clone, Debug, PartialEq, Serialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
pub struct SettingRow {
    /// The serde field name (`pad_friction_range[1]` for an array's element).
    pub name: &'static str,
    /// Unit, empty for a pure number, a count or a name.
    pub unit: &'static str,
    /// `TrialSettings::default()`'s value.
    pub default: SettingValue,
    /// The allowed values in words (the words of the refusal's message).
    pub allowed: String,
    /// Lower end of a numeric range, at the default settings (a limit that is another setting, or the
    /// finger length, takes its default value); `None` for a name or a switch.
    pub lo: Option<f32>,
    /// Whether `lo` itself is allowed.
    pub lo_inclusive: Option<bool>,
    /// Upper end of a numeric range, as `lo`.
    pub hi: Option<f32>,
    /// Whether `hi` itself is allowed.
    pub hi_inclusive: Option<bool>,
    /// The values a name or a switch may take; `None` for a number.
    pub values: Option<Vec<SettingValue>>,
    /// Sourced, assumed, or a numerical setting of the simulation.
    pub basis: Basis,
    /// What it is, in one line.
    pub meaning: &'static str,
}

/// Every row of [`TRIAL_SETTING_TABLE`] as data.
pub fn trial_setting_rows() -> Vec<SettingRow> {
    TRIAL_SETTING_TABLE.iter().map(SettingSpec::row).collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use serde::de::value::{Error, StrDeserializer};
    use serde::de::IntoDeserializer;
    use serde::Deserialize;

    /// Each listed name is the serde name of the variant it stands for, and every variant is listed (the
    /// matches below stop compiling when a variant is added).
    #[test]
    fn enum_names_are_the_serde_names_and_cover_every_variant() {
        for value in PADS.iter().chain(TORSIONS) {
            let name = value.name();
            let text: StrDeserializer<'_, Error> = name.as_str().into_deserializer();
            match *value {
                SettingValue::Pad(p) => assert_eq!(PadKind::deserialize(text).unwrap(), p),
                SettingValue::Torsion(t) => assert_eq!(PadTorsion::deserialize(text).unwrap(), t),
                _ => panic!("{value:?} in an enum list"),
            }
        }
        let pads = |p: PadKind| match p {
            PadKind::Rubber | PadKind::HardRound => PADS.contains(&SettingValue::Pad(p)),
        };
        let torsions = |t: PadTorsion| match t {
            PadTorsion::Patch | PadTorsion::Corners => TORSIONS.contains(&SettingValue::Torsion(t)),
        };
        assert!(pads(PadKind::Rubber) && pads(PadKind::HardRound));
        assert!(torsions(PadTorsion::Patch) && torsions(PadTorsion::Corners));
    }

    #[test]
    fn a_limit_naming_a_setting_names_a_numeric_row() {
        for spec in TRIAL_SETTING_TABLE {
            if let Allowed::Range { lo, hi } = spec.allowed {
                for end in [lo, hi] {
                    if let Limit::Setting(name) = end.limit {
                        let other = setting_spec(name).unwrap_or_else(|| panic!("{}: no row {name}", spec.name));
                        assert!(other.default_value().number().is_some(), "{name} is not numeric");
                    }
                }
            }
        }
    }

    #[test]
    fn the_words_are_todays_messages() {
        let words = |name| setting_spec(name).map(|s| s.allowed.words(s.unit)).unwrap();
        assert_eq!(words("servo_noise_m"), "0 to 0.02 m");
        assert_eq!(words("grip_force_n"), "above 0 and at most 200 N");
        assert_eq!(words("timestep_s"), "1/2000 to 1/60 s");
        assert_eq!(words("solver_iterations"), "1 to 32");
        assert_eq!(words("grasp_below_model_m"), "0 to below the finger length");
        assert_eq!(words("speed_ratio"), "above 0 and at most 1");
        assert_eq!(words("pad_friction_range[1]"), "at least pad_friction_range[0] and at most 2");
        assert_eq!(words("pad"), "one of rubber, hard_round");
    }
}
