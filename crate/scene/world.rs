//! Solver settings of the pick world: chosen from measurements of a friction grasp in rapier 0.36
//! (docs/physics.md), for a grip that neither sinks into objects nor holds by artefacts.

use rapier3d::prelude::*;

/// Standard gravity, m/s^2, along -z.
pub const GRAVITY_M_S2: f32 = 9.81;

/// Integration settings of a scene. Invariant (checked by `trial::TrialSettings::validate`):
/// `0 < timestep_s <= 1/60`, `1 <= solver_iterations <= 32`, `contact_frequency_hz > 0`,
/// `0 < prediction_distance_m <= 0.05`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SceneSettings {
    /// Simulated seconds per step. 1/240 s: a finger closing at 0.1 m/s moves 0.4 mm per step, and a 4 mm
    /// ruler edge cannot be skipped; 1/500 s doubled the cost for no change in outcomes.
    pub timestep_s: f32,
    /// Solver substeps per step (rapier 0.36 counts substeps here). 6 held every test object under
    /// servo noise; 4 let contacts penetrate twice as deep (1.6 mm instead of 0.9 mm), and a pad landing
    /// on a thin rim then launched the object (the soak test's clear pitcher).
    pub solver_iterations: usize,
    /// Natural frequency of contact constraints, Hz. The default 30 Hz (damping ratio 10) let 50 g fingers
    /// pushing with tens of newtons sink 8-30 mm into objects and close through a 4 mm ruler; 300 Hz with
    /// critical damping keeps penetration under 1 mm, so twisting and slipping come from friction, not
    /// from fingers embedded in the object.
    pub contact_frequency_hz: f32,
    /// Damping ratio of contact constraints (1 = critical: no bounce, no sink).
    pub contact_damping_ratio: f32,
    /// Gap below which two colliders get (speculative) contact constraints, metres. 5 mm, not rapier's
    /// default 0.02 (sized for metre-scale game bodies): a speculative contact only has to catch what
    /// closes the gap within one step, and nothing in a trial approaches faster than about 1.2 m/s
    /// (5 mm per 1/240 s step: the shake peaks at 0.58 m/s, a part dropped from the 10 cm lift reaches
    /// 1.4 m/s only as it lands on the thick table). Each speculative manifold costs 3-4 us a step, and
    /// with 2 cm the open fingers 8-9 mm from an object's sides and the palm 4 mm above it carried ten
    /// of them: 5 mm cuts a trial's cost by about a fifth (docs/benchmarks.md). It changes the records;
    /// Table 1 over five seeds stays within the intervals of 2 cm (docs/physics.md).
    pub prediction_distance_m: f32,
    /// Friction coefficient of the rubber pads against the object's parts in this scene: the trial draws
    /// it per pick (`trial::TrialSettings::pad_friction_range`); by default the catalog's fixed
    /// [`crate::objects::Material::rubber_pad_friction`]. The pads' contact hook reads it
    /// ([`crate::scene::PadContacts`]).
    pub pad_friction: f32,
}

impl Default for SceneSettings {
    fn default() -> Self {
        Self {
            timestep_s: 1.0 / 240.0,
            solver_iterations: 6,
            contact_frequency_hz: 300.0,
            contact_damping_ratio: 1.0,
            prediction_distance_m: 0.005,
            pad_friction: crate::objects::Material::default().rubber_pad_friction(),
        }
    }
}

/// An empty world with gravity along -z and the integration parameters of `settings`.
pub fn physics_world(settings: &SceneSettings) -> PhysicsWorld {
    let mut world = PhysicsWorld::new();
    world.gravity = Vector::new(0.0, 0.0, -GRAVITY_M_S2);
    let p = &mut world.integration_parameters;
    p.dt = settings.timestep_s;
    p.num_solver_iterations = settings.solver_iterations;
    // The world is in metres (rapier's `length_unit` 1), so the normalized distance is the distance.
    p.normalized_prediction_distance = settings.prediction_distance_m;
    let softness = SpringCoefficients::new(settings.contact_frequency_hz, settings.contact_damping_ratio);
    p.contact_softness = softness;
    // The table is as stiff as the fingers: one softness for all contacts.
    p.static_contact_softness = softness;
    // Penetration is pushed out at most at 0.5 m/s (rapier's default, 3 m/s, is the speed thin-walled
    // objects were launched at when a fingertip pressed into a 3 mm rim: the soak test's clear pitcher and
    // packing tape flew off the table). The arm and fingers move at under 0.6 m/s.
    p.normalized_max_corrective_velocity = 0.5;
    // Recycled contacts kept stale points (a ball "held" 11 mm away from the fingers): a grasp must see the
    // contacts of this step, so every pair is recomputed.
    p.contact_recycling = false;
    // Patch friction (rapier's `Simplified` model): per manifold, one friction constraint at the centre of
    // its points and one "twist" constraint whose limit is the friction times the points' distances from
    // that centre, i.e. the torsional friction of the contact patch. Measured: with Coulomb friction (one
    // cone per point, solved point by point) torsion does not converge at 6 substeps of one iteration (the
    // round salt shaker held by its flat handle twisted out in 6 of 6 picks, and held in 6 of 6 with twice
    // the iterations); the twist constraint holds it at 6 and at 4 substeps.
    p.friction_model = FrictionModel::Simplified;
    // CCD off world-wide (`max_ccd_substeps = 0`): fingers move at 0.1 m/s and the object falls at most a
    // few tenths of a metre, far below tunnelling speed at 240 Hz, so rapier's default (fast bodies swept
    // against fixed colliders) never acted, yet it tested every dynamic body for speed every step.
    // Measured: no record changed (golden set, catalog picks, oracle sample arms); docs/benchmarks.md.
    p.max_ccd_substeps = 0;
    world
}
