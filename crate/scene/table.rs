//! The table: a fixed box whose top face is the plane z = 0.

use rapier3d::prelude::*;

/// Half extents of the table, metres: far larger than the 21 x 21 cm workspace and thick enough that no
/// body can tunnel through it in one step.
pub const TABLE_HALF_EXTENTS_M: [f32; 3] = [0.6, 0.6, 0.05];
/// Friction of the table top against an object's part (rapier averages it with the part's). The lab
/// table's surface is not known: a wood or laminate top is assumed, and it takes wood's figure,
/// [`crate::objects::Material::friction`] of `Wood`, 0.45 (the middle of the wood-metal 0.2-0.6 and
/// wood-wood 0.25-0.5 pairs of Engineering ToolBox's "Friction and Friction Coefficients";
/// docs/objects.md, "Friction of the materials").
pub const TABLE_FRICTION: f32 = 0.45;

/// Collision groups: the table, and the fingers, which never meet it (the fingertips stop at least
/// `trial::MIN_FINGERTIP_HEIGHT_M` above it and cannot move vertically against the kinematic palm), so
/// their speculative contacts with it would only cost solver time.
pub const TABLE_GROUPS: InteractionGroups =
    InteractionGroups::new(Group::GROUP_2, Group::ALL.difference(Group::GROUP_3), InteractionTestMode::And);
/// Collision groups of the fingers: everything but the table (see [`TABLE_GROUPS`]).
pub const FINGER_GROUPS: InteractionGroups =
    InteractionGroups::new(Group::GROUP_3, Group::ALL.difference(Group::GROUP_2), InteractionTestMode::And);

/// Inserts the table as a collider without a body (fixed), top face at z = 0.
pub fn insert_table(world: &mut PhysicsWorld) -> ColliderHandle {
    let [hx, hy, hz] = TABLE_HALF_EXTENTS_M;
    let collider = ColliderBuilder::cuboid(hx, hy, hz)
        .translation(Vector::new(0.0, 0.0, -hz))
        .friction(TABLE_FRICTION)
        .collision_groups(TABLE_GROUPS);
    world.colliders.insert(collider)
}
