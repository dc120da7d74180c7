//! The core's range checks, answered at the JS field they refuse. A config read from JS is checked by the
//! core's own `validate()` (one source for every rule); an error of it that names one field (a bandit
//! parameter, a prior entry, a trial, scan or Parzen setting, a study's runs) becomes an [`InputError`] at
//! that field's JS path, with the value the caller gave: `config.params.k must be in (0, 1), got 1.5` where
//! the command line says `parameter k = 1.5 must be in (0, 1)`. Other core errors keep their own words.

use super::input::{describe, field_of, InputError};
use crate::bandit::params::PRIOR_RULE;
use crate::bandit::BanditError;
use crate::depth::DepthError;
use crate::evaluation::oracle::{OracleBanditError, MAX_RUNS};
use crate::objects::{ObjectError, MASS_FACTOR_RANGE};
use crate::perception::PerceptionError;
use crate::scan::ScanError;
use crate::study::StudyError;
use crate::trial::settings::as_given;
use crate::trial::SettingError;
use wasm_bindgen::prelude::*;

/// One step from a struct to the field a check refused.
enum Key {
    Field(&'static str),
    Index(usize),
}

/// The field a check refused, under the struct it checked: where it is, its value, the rule it broke.
pub(crate) struct Refused {
    path: Vec<Key>,
    value: f64,
    rule: String,
}

impl Refused {
    /// The field `name` (dotted for a nested one: `grid.cells`; with an index for an element of an array
    /// field: `pad_friction_range[1]`).
    fn field(name: &'static str, value: f64, rule: impl Into<String>) -> Refused {
        let mut path = Vec::new();
        for segment in name.split('.') {
            let indexed = segment.strip_suffix(']').and_then(|s| s.split_once('['));
            match indexed.and_then(|(field, i)| Some((field, i.parse().ok()?))) {
                Some((field, i)) => path.extend([Key::Field(field), Key::Index(i)]),
                None => path.push(Key::Field(segment)),
            }
        }
        Refused { path, value, rule: rule.into() }
    }

    /// The same field seen from the struct that holds this one in its field `name`.
    fn under(mut self, name: &'static str) -> Refused {
        self.path.insert(0, Key::Field(name));
        self
    }
}

/// A core error that may name the one field it refuses, relative to the struct whose check returned it.
pub(crate) trait RefusesField {
    fn refused(&self) -> Option<Refused>;
}

impl RefusesField for BanditError {
    fn refused(&self) -> Option<Refused> {
        match *self {
            BanditError::Parameter { name, value, expected } => {
                Some(Refused::field(name, value, format!("must be {expected}")))
            }
            BanditError::Prior { arm, value } => {
                Some(Refused { path: vec![Key::Index(arm)], value, rule: PRIOR_RULE.into() })
            }
            BanditError::NoArms => {
                Some(Refused { path: vec![], value: 0.0, rule: "must hold at least one arm".into() })
            }
            _ => None,
        }
    }
}

impl RefusesField for SettingError {
    fn refused(&self) -> Option<Refused> {
        Some(Refused::field(self.name, self.value, format!("must be {}", self.expected)))
    }
}

impl RefusesField for ScanError {
    fn refused(&self) -> Option<Refused> {
        match *self {
            ScanError::InvalidSetting { name, value, reason } => Some(Refused::field(name, value, reason)),
            _ => None,
        }
    }
}

impl RefusesField for DepthError {
    fn refused(&self) -> Option<Refused> {
        match *self {
            DepthError::InvalidSetting { name, value, reason } => Some(Refused::field(name, value, reason)),
            _ => None,
        }
    }
}

/// Of [`crate::perception::PerceptionSettings::validate`]: its scan and Parzen settings.
impl RefusesField for PerceptionError {
    fn refused(&self) -> Option<Refused> {
        match self {
            PerceptionError::Scan(e) => Some(e.refused()?.under("scan")),
            PerceptionError::Depth(e) => Some(e.refused()?.under("parzen")),
            _ => None,
        }
    }
}

/// Of [`crate::objects::ObjectOverride::validate`]: the mass factor.
impl RefusesField for ObjectError {
    fn refused(&self) -> Option<Refused> {
        match *self {
            ObjectError::MassFactor { factor } => Some(Refused::field(
                "mass_factor",
                factor.into(),
                format!("must be from {} to {}", MASS_FACTOR_RANGE.start(), MASS_FACTOR_RANGE.end()),
            )),
            _ => None,
        }
    }
}

/// Of [`crate::study::StudyConfig::validate`], once its `params` are checked: the runs.
impl RefusesField for StudyError {
    fn refused(&self) -> Option<Refused> {
        match self {
            StudyError::NoRuns => Some(Refused::field("runs", 0.0, "must be at least 1")),
            _ => None,
        }
    }
}

/// Of [`crate::evaluation::oracle::OracleBanditConfig::validate`], once its `params` are checked: the
/// runs and the algorithms (a fixed kernel's weights keep the core's words, which name them).
impl RefusesField for OracleBanditError {
    fn refused(&self) -> Option<Refused> {
        match *self {
            OracleBanditError::Runs(runs) => Some(Refused::field(
                "runs",
                runs.into(),
                format!("must be from 2 to {MAX_RUNS} (an interval needs two runs)"),
            )),
            OracleBanditError::NoAlgorithms => {
                Some(Refused::field("algorithms", 0.0, "must name at least one algorithm"))
            }
            _ => None,
        }
    }
}

/// A JS argument, or a field of one, as the caller gave it: its name in messages (`config.params`) and its
/// value (`undefined` where the caller left it out).
pub(crate) struct Given {
    name: String,
    value: JsValue,
}

impl Given {
    pub(crate) fn new(name: &str, value: &JsValue) -> Given {
        Given { name: name.to_owned(), value: value.clone() }
    }

    /// Its field `key`.
    pub(crate) fn field(&self, key: &'static str) -> Given {
        self.at(&Key::Field(key))
    }

    fn at(&self, key: &Key) -> Given {
        match *key {
            Key::Field(name) => {
                Given { name: format!("{}.{name}", self.name), value: field_of(&self.value, &JsValue::from_str(name)) }
            }
            Key::Index(i) => Given {
                name: format!("{}[{i}]", self.name),
                value: field_of(&self.value, &JsValue::from(u32::try_from(i).unwrap_or(u32::MAX))),
            },
        }
    }

    /// `result` of checking (or using) what was read from this value: a refused field is an [`InputError`]
    /// at its path with the caller's value (the checked value where the caller left the field out), any
    /// other error the core's.
    pub(crate) fn check<T, E: RefusesField + std::error::Error>(&self, result: Result<T, E>) -> Result<T, JsError> {
        result.map_err(|e| match e.refused() {
            Some(refused) => self.refusal(refused).into(),
            None => e.into(),
        })
    }

    /// The error of a refused field (not generic, so that it is compiled once).
    fn refusal(&self, refused: Refused) -> InputError {
        let field = refused.path.iter().fold(Given::new(&self.name, &self.value), |g, key| g.at(key));
        let got = if field.value.is_undefined() { js_number(refused.value) } else { field.value };
        InputError::Refused { name: field.name, rule: refused.rule, got: describe(&got) }
    }
}

/// A checked value as JS writes it: an `f32` setting widened to `f64` by the check is written as the `f32`
/// it is (`0.3`, not `0.30000001192092896`), the rule of the trial settings' own messages.
fn js_number(value: f64) -> JsValue {
    if !value.is_finite() {
        // Rust writes "inf", which JS does not read.
        return JsValue::from_f64(value);
    }
    // JS reads Rust's shortest form (Rust's own float parser would add 15 KB to the gzipped package).
    JsValue::from_f64(js_sys::parse_float(&as_given(value)))
}
