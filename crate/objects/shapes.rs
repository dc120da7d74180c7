//! An object's parts as rapier shapes, built once and shared by every scene made of it.
//!
//! Building a part's shape is the costly part of setting up a trial: a convex hull is computed from its
//! points (tens of microseconds; a round wall has 16 of them, the gyro bowl 34), and a pick used to do it
//! three times a trial (to validate the object, for its reference top and for the scene). A
//! [`SharedShape`] is reference-counted, so the scenes of many trials share one set; the hull comes out
//! the same however often it is computed, so sharing it leaves every trial's record unchanged
//! (docs/benchmarks.md).

use std::sync::OnceLock;

use super::{visibility, ObjectError, ObjectSpec, Part};
use rapier3d::prelude::*;

/// A valid [`ObjectSpec`] with the rapier shape of each of its parts, in part order.
#[derive(Clone)]
pub struct ObjectShapes<'a> {
    object: &'a ObjectSpec,
    shapes: Vec<SharedShape>,
    /// [`visibility::visible_share`], cast once when first asked for (thousands of rays for an object
    /// with a transparent part): the picks sharing these shapes share it.
    visible_share: OnceLock<f32>,
}

impl<'a> ObjectShapes<'a> {
    /// Checks `object` ([`ObjectSpec::validate`]) and builds its parts' shapes.
    pub fn new(object: &'a ObjectSpec) -> Result<Self, ObjectError> {
        object.validate()?;
        Ok(Self::of_valid(object))
    }

    /// The shapes of an object the caller has validated (a degenerate hull panics).
    pub fn of_valid(object: &'a ObjectSpec) -> Self {
        Self { object, shapes: object.parts.iter().map(Part::shared_shape).collect(), visible_share: OnceLock::new() }
    }

    /// The object these are the shapes of.
    pub fn object(&self) -> &'a ObjectSpec {
        self.object
    }

    /// The parts with their shapes, in part order.
    pub(super) fn parts(&self) -> impl Iterator<Item = (&'a Part, &SharedShape)> + '_ {
        self.object.parts.iter().zip(&self.shapes)
    }

    /// The share of the object's plan footprint the IR sensor sees at its true surface
    /// ([`visibility::visible_share`]), computed once for these shapes.
    pub fn visible_share(&self) -> f32 {
        *self.visible_share.get_or_init(|| visibility::visible_share(self))
    }

    /// Collider builders of the parts, in part order (see [`super::Part::collider`]), sharing the shapes.
    pub fn colliders(&self) -> impl Iterator<Item = ColliderBuilder> + '_ {
        self.parts().map(|(part, shape)| part.collider_with(shape.clone()))
    }

    /// Highest point of the object in its reference pose, metres (at least 0: the table top).
    pub fn reference_top_m(&self) -> f32 {
        self.parts().map(|(part, shape)| shape.compute_aabb(&part.pose()).maxs.z).fold(0.0, f32::max)
    }
}
