//! The scene of one pick: the world with the table, the object and the gripper in it.

use rapier3d::prelude::*;

use super::{
    table, world, FingerCommand, Gripper, GripperSpec, PadContacts, PadKind, PalmPose, PartSurface, SceneSettings,
};
use crate::objects::{ObjectShapes, ObjectSpec};

/// Height above the table the object is released from when a scene is built, metres.
pub const RELEASE_HEIGHT_M: f32 = 0.0005;

/// Where the object is put down when a scene is built: on its mark, the reference pose offset in the
/// table's plane, released a little above the table.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ObjectPlacement {
    /// Offset of the object's frame along x, metres.
    pub x_m: f32,
    /// Offset along y, metres.
    pub y_m: f32,
    /// Turn about the vertical, radians.
    pub yaw_rad: f32,
    /// Height of the object's lowest point above the table at release, metres (in its reference pose
    /// the lowest point is at the frame's z = 0).
    pub release_height_m: f32,
}

impl Default for ObjectPlacement {
    /// The reference pose, [`RELEASE_HEIGHT_M`] above the table.
    fn default() -> Self {
        Self { x_m: 0.0, y_m: 0.0, yaw_rad: 0.0, release_height_m: RELEASE_HEIGHT_M }
    }
}

impl ObjectPlacement {
    /// The pose of the object's frame at release.
    pub fn pose(&self) -> Pose {
        Pose::from_parts(
            Vector::new(self.x_m, self.y_m, self.release_height_m),
            Rotation::from_rotation_z(self.yaw_rad),
        )
    }
}

/// The table and the object put down on it, before the gripper is inserted: a world the object can settle
/// in ([`ObjectOnTable::step`]) before [`Scene::with_gripper`] brings the gripper over it.
pub struct ObjectOnTable {
    /// The rapier world of the table and the object.
    pub world: PhysicsWorld,
    /// The table top's collider.
    pub table: ColliderHandle,
    /// The object's body.
    pub object: RigidBodyHandle,
    /// The object's colliders, one per part, in part order.
    pub object_colliders: Vec<ColliderHandle>,
    /// The settings the world was built with; the scene's pad contacts take their friction from them.
    pub settings: SceneSettings,
}

impl ObjectOnTable {
    /// The table with the object of `shapes` at `placement`, at rest (not yet stepped).
    pub fn new(shapes: &ObjectShapes<'_>, settings: &SceneSettings, placement: ObjectPlacement) -> Self {
        let mut world = world::physics_world(settings);
        let table = table::insert_table(&mut world);
        // No CCD on the object: its speed stays below a few m/s (a 5 mm slab moves 2 mm per step at 240 Hz
        // and 0.5 m/s), and the speculative contact margin already covers that.
        // Released above the table (by default 0.5 mm, as placed by hand): started exactly touching, the
        // flat bottoms of round parts (cylinders) meet the table at zero distance, where the contact normal
        // is not defined, and a resting bowl was kicked over in its first steps (measured, also with the
        // earlier hard-finger gripper).
        let body = RigidBodyBuilder::dynamic().pose(placement.pose()).build();
        let object = world.bodies.insert(body);
        // Each collider's user data is its part's index: the pad contacts look the part's surface up by it.
        let object_colliders = shapes
            .colliders()
            .enumerate()
            .map(|(i, collider)| {
                world.colliders.insert_with_parent(collider.user_data(i as u128), object, &mut world.bodies)
            })
            .collect();
        Self { world, table, object, object_colliders, settings: *settings }
    }

    /// Advances the world by one timestep (no gripper, no contact hooks: nothing touches the object but the
    /// table).
    pub fn step(&mut self) {
        self.world.step();
    }

    /// The object body.
    pub fn body(&self) -> &RigidBody {
        &self.world.bodies[self.object]
    }
}

/// The simulated world of one trial.
pub struct Scene {
    /// The rapier world of bodies, colliders and joints.
    pub world: PhysicsWorld,
    /// The table top's collider ([`insert_table`](super::table::insert_table)).
    pub table: ColliderHandle,
    /// The object: one dynamic body made of all its parts.
    pub object: RigidBodyHandle,
    /// The object's colliders, one per part, in part order.
    pub object_colliders: Vec<ColliderHandle>,
    /// The gripper's bodies.
    pub gripper: Gripper,
    /// The pads' contact modifications (rubber friction, compliant parts).
    pub contacts: PadContacts,
    /// What the finger drive was last told to do (it is re-applied every step).
    pub finger_command: Option<FingerCommand>,
    /// Simulated time since the scene was built, seconds.
    pub time_s: f32,
}

impl Scene {
    /// A world with the object resting in its reference pose (frame at the origin) and the gripper open at
    /// `palm`. The object spec must be valid (at least one part, positive masses): callers validate it.
    pub fn new(object: &ObjectSpec, settings: &SceneSettings, gripper: &GripperSpec, palm: PalmPose) -> Self {
        Self::with_shapes(&ObjectShapes::of_valid(object), settings, gripper, palm)
    }

    /// The same world made of shapes built beforehand: trials of one object share them.
    pub fn with_shapes(
        shapes: &ObjectShapes<'_>,
        settings: &SceneSettings,
        gripper: &GripperSpec,
        palm: PalmPose,
    ) -> Self {
        Self::with_gripper(ObjectOnTable::new(shapes, settings, ObjectPlacement::default()), shapes, gripper, palm)
    }

    /// The scene of `placed` (the world of [`ObjectOnTable::new`] of `shapes`, stepped or not) with the
    /// gripper inserted open at `palm`.
    pub fn with_gripper(
        placed: ObjectOnTable,
        shapes: &ObjectShapes<'_>,
        gripper: &GripperSpec,
        palm: PalmPose,
    ) -> Self {
        let object = shapes.object();
        let ObjectOnTable { mut world, table, object: object_handle, object_colliders, settings } = placed;
        let gripper = Gripper::insert(&mut world, gripper, palm, ActiveHooks::MODIFY_SOLVER_CONTACTS);
        let contacts = PadContacts {
            pads: match gripper.spec.pad {
                PadKind::Rubber => gripper.finger_colliders.to_vec(),
                PadKind::HardRound => Vec::new(),
            },
            parts: object
                .parts
                .iter()
                .map(|p| PartSurface { compliance_m_per_n: p.compliance_m_per_n, max_give_m: p.max_give_m })
                .collect(),
            grip_force_n: 0.0,
            squeezing: false,
            torsion: gripper.spec.torsion,
            pad_friction: settings.pad_friction,
        };
        Self {
            world,
            table,
            object: object_handle,
            object_colliders,
            gripper,
            contacts,
            finger_command: None,
            time_s: 0.0,
        }
    }

    /// Drives the finger motors, and tells the pad contacts the force. A compliant part stays flattened
    /// for the contacts after the fingers open: it springs back as the pads leave it, rather than the pads
    /// finding themselves inside it.
    pub fn command(&mut self, command: FingerCommand) {
        match command {
            FingerCommand::Close { force_n } => {
                self.contacts.grip_force_n = force_n;
                self.contacts.squeezing = true;
            }
            FingerCommand::Open { force_n } => self.contacts.grip_force_n = force_n,
        }
        self.finger_command = Some(command);
    }

    /// Advances the world by one timestep.
    pub fn step(&mut self) {
        if let Some(command) = self.finger_command {
            self.gripper.command(&mut self.world, command);
        }
        self.world.step_with_events(&self.contacts, &());
        self.time_s += self.world.integration_parameters.dt;
    }

    /// The object body's pose (its frame is the catalog's object frame).
    pub fn object_pose(&self) -> Pose {
        *self.world.bodies[self.object].position()
    }

    /// Lowest point of the object above the table, metres.
    pub fn object_bottom_m(&self) -> f32 {
        self.object_colliders
            .iter()
            .map(|h| {
                let c = &self.world.colliders[*h];
                lowest_point_m(c.shape(), c.position())
            })
            .fold(f32::INFINITY, f32::min)
    }

    /// Highest point of the object above the table, metres.
    pub fn object_top_m(&self) -> f32 {
        self.object_colliders
            .iter()
            .map(|h| self.world.colliders[*h].compute_aabb().maxs.z)
            .fold(f32::NEG_INFINITY, f32::max)
    }

    /// Height of the object's surface under the point (x, y), metres, or `None` where a vertical ray from
    /// above misses the object. Only the object's colliders are hit (the gripper and table are ignored).
    pub fn object_height_at(&self, x_m: f32, y_m: f32) -> Option<f32> {
        let start_z = self.object_top_m() + 0.1;
        let ray = Ray::new(Vector::new(x_m, y_m, start_z), Vector::new(0.0, 0.0, -1.0));
        self.object_colliders
            .iter()
            .filter_map(|h| {
                let c = &self.world.colliders[*h];
                c.shape().cast_ray(c.position(), &ray, start_z + 1.0, true)
            })
            .fold(None, |best: Option<f32>, toi| Some(best.map_or(toi, |b| b.min(toi))))
            .map(|toi| start_z - toi)
    }

    /// True when a finger (its pad or its plate) is in contact with some part of the object (after the
    /// last step).
    pub fn fingers_touch_object(&self) -> bool {
        let g = &self.gripper;
        let fingers = g.finger_colliders.iter().chain(g.plate_colliders.iter().flatten());
        fingers.into_iter().any(|f| {
            self.object_colliders
                .iter()
                .any(|c| self.world.narrow_phase.contact_pair(*f, *c).is_some_and(ContactPair::has_any_active_contact))
        })
    }

    /// True when some part of the object is in contact with the table (after the last step).
    pub fn object_touches_table(&self) -> bool {
        self.object_colliders.iter().any(|c| {
            self.world.narrow_phase.contact_pair(self.table, *c).is_some_and(ContactPair::has_any_active_contact)
        })
    }

    /// Magnitude of the vertical contact force the object and the table push on the gripper (fingers and
    /// palm) with, newtons (from the last step's contact impulses): what the wrist's force sensing feels.
    pub fn gripper_vertical_contact_force_n(&self) -> f32 {
        let dt = self.world.integration_parameters.dt;
        let mut impulse_z = 0.0;
        let g = &self.gripper;
        let plates = g.plate_colliders.iter().flatten().copied();
        for finger in [g.finger_colliders[0], g.finger_colliders[1], g.palm_collider].into_iter().chain(plates) {
            for pair in self.world.narrow_phase.contact_pairs_with(finger) {
                impulse_z += pair.total_impulse().z.abs();
            }
        }
        impulse_z / dt
    }
}

/// Lowest z of a shape at `pose`. A compound's own bounding box is its local box carried along, loose once
/// it turns, so compounds (the catalog's cylinders are compounds turned to z) are opened up to their
/// convex children, whose boxes are tight.
fn lowest_point_m(shape: &dyn Shape, pose: &Pose) -> f32 {
    match shape.as_compound() {
        Some(compound) => compound
            .shapes()
            .iter()
            .map(|(child_pose, child)| lowest_point_m(child.as_ref(), &(*pose * *child_pose)))
            .fold(f32::INFINITY, f32::min),
        None => shape.compute_aabb(pose).mins.z,
    }
}
