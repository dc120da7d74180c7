//! An object changed for a "what if": its mass scaled by one factor, as a teacher asks "and if the ruler
//! weighed three times as much?". Every part's mass is scaled by the same factor, so the centre of mass stays
//! where it was (the mass's placement is kept) and the shapes, materials and frictions are the catalog's.

use std::ops::RangeInclusive;

use serde::{Deserialize, Serialize};

use super::{ObjectError, ObjectSpec};

/// The factors an object's mass may be scaled by: a quarter to four times the catalog's. Wide enough for the
/// paper's stories (the paper's ruler twisted out at about 100 g; the catalog's is 34 g, x 2.9), and no
/// wider: the solver settings and the pads' contact model were checked on the catalog's masses only, so a
/// far lighter or heavier object is a simulation nobody has looked at.
pub const MASS_FACTOR_RANGE: RangeInclusive<f32> = 0.25..=4.0;

/// The mass factor in one line, as the demo's "what if" panel and the JS table (`objectOverrideTable()`)
/// describe it.
pub const MASS_FACTOR_MEANING: &str =
    "every part's mass times this factor; the centre of mass, the shapes and the frictions stay the catalog's";

/// How an object differs from its catalog entry. The default changes nothing.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
#[serde(default, deny_unknown_fields)]
pub struct ObjectOverride {
    /// Every part's mass times this factor (1: the catalog's), within [`MASS_FACTOR_RANGE`].
    pub mass_factor: f32,
}

impl Default for ObjectOverride {
    fn default() -> Self {
        ObjectOverride { mass_factor: 1.0 }
    }
}

impl ObjectOverride {
    /// Whether this override changes nothing.
    pub fn is_default(&self) -> bool {
        *self == ObjectOverride::default()
    }

    /// Refuses a mass factor outside [`MASS_FACTOR_RANGE`] (or not a number).
    pub fn validate(&self) -> Result<(), ObjectError> {
        if MASS_FACTOR_RANGE.contains(&self.mass_factor) {
            Ok(())
        } else {
            Err(ObjectError::MassFactor { factor: self.mass_factor })
        }
    }

    /// `object` as this override changes it (a plain copy for the default, so no mass is touched at all).
    pub fn apply(&self, object: &ObjectSpec) -> Result<ObjectSpec, ObjectError> {
        self.validate()?;
        let mut changed = object.clone();
        if !self.is_default() {
            for part in &mut changed.parts {
                part.mass_kg *= self.mass_factor;
            }
        }
        Ok(changed)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::objects::by_id;

    #[test]
    fn the_mass_scales_and_its_centre_stays() {
        let ruler = by_id("ruler").unwrap();
        let heavy = ObjectOverride { mass_factor: 3.0 }.apply(&ruler).unwrap();
        assert!((heavy.mass_kg() - 3.0 * ruler.mass_kg()).abs() < 1e-6);
        let (a, b) = (ruler.centre_of_mass_m(), heavy.centre_of_mass_m());
        for k in 0..3 {
            assert!((a[k] - b[k]).abs() < 1e-6, "centre of mass moved along axis {k}: {a:?} -> {b:?}");
        }
        assert_eq!(ObjectOverride::default().apply(&ruler).unwrap(), ruler);
    }

    #[test]
    fn factors_outside_the_range_are_refused() {
        let ruler = by_id("ruler").unwrap();
        for factor in [0.0, 0.2, 4.5, f32::NAN, -1.0] {
            let e = ObjectOverride { mass_factor: factor }.apply(&ruler).unwrap_err();
            assert!(matches!(e, ObjectError::MassFactor { .. }), "{factor}: {e}");
        }
        for factor in [0.25, 1.0, 4.0] {
            assert!(ObjectOverride { mass_factor: factor }.validate().is_ok(), "{factor}");
        }
    }
}
