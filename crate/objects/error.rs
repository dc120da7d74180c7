//! An unknown or invalid object.

/// An id that is not in the catalog, or an object that breaks the catalog's invariants.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum ObjectError {
    /// An id that no catalog object has.
    #[error("unknown object id `{id}`; known ids: {}", known.join(", "))]
    UnknownId {
        /// The id asked for.
        id: String,
        /// Every catalog id, in catalog order.
        known: Vec<String>,
    },
    /// A mass factor outside [`MASS_FACTOR_RANGE`](super::MASS_FACTOR_RANGE) (an [`ObjectOverride`](super::ObjectOverride)).
    #[error("mass factor {factor} must be from {} to {} (times the catalog's mass)", super::MASS_FACTOR_RANGE.start(), super::MASS_FACTOR_RANGE.end())]
    MassFactor {
        /// The factor given.
        factor: f32,
    },
    /// An object that fails [`ObjectSpec::validate`](super::ObjectSpec::validate).
    #[error("object `{id}`: {reason}")]
    Invalid {
        /// The object's id.
        id: String,
        /// The invariant broken, and by which part, in words.
        reason: String,
    },
}
