//! The rapier world of one pick: a [`table`], one object of the catalog as a single dynamic body, and a
//! Baxter electric parallel [`gripper`] on a kinematic wrist.
//!
//! Units: metres, kilograms, seconds; z is up and the table top is z = 0. A [`Scene`] is built fresh for
//! every trial with the object put down on its mark (the reference pose, or an [`ObjectPlacement`] near it
//! that the trial draws), so a trial depends only on its inputs (this is the paper's "returned it to the
//! reference pose").

pub mod contact;
pub mod gripper;
mod pick_scene;
pub mod table;
pub mod world;

pub use contact::{PadContacts, PadTorsion, PartSurface};
pub use gripper::{FingerCommand, Gripper, GripperSpec, PadKind, PalmPose};
pub use pick_scene::{ObjectOnTable, ObjectPlacement, Scene, RELEASE_HEIGHT_M};
pub use world::SceneSettings;
