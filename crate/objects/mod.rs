//! The 30 objects of the paper's Table 1, built from rapier shapes.
//!
//! Each object is plain data: rigid [`Part`]s (boxes, cylinders, balls, capsules, cones, convex hulls) placed
//! in the object's frame, with a mass, the friction of their material and whether the IR sensor sees them.
//! [`catalog`] lists them in the paper's order; [`by_id`] finds one by its kebab-case id.
//!
//! Shapes are computed with `libm` trigonometry, not `std`'s: natively `std` calls the system libm, in wasm
//! Rust's own, and the two differ in the last bit for some angles, which gave the salt shaker and the sippy
//! cup slightly different hulls (and different pick records) in wasm.

mod build;
mod catalog;
mod error;
mod household;
mod kitchen;
mod material;
mod medical;
mod overrides;
mod part;
mod shapes;
mod spec;
mod summary;
mod toys;
pub mod visibility;

pub use catalog::{by_id, catalog, ids, summaries};
pub use error::ObjectError;
pub use material::Material;
pub use overrides::{ObjectOverride, MASS_FACTOR_MEANING, MASS_FACTOR_RANGE};
pub use part::{Part, PartShape};
pub use shapes::ObjectShapes;
pub use spec::ObjectSpec;
pub use summary::ObjectSummary;
pub use visibility::visible_share;
