//! What happens where a rubber pad meets the object: rapier's contact-modification hook on the pad
//! colliders sets each manifold's friction to the rubber's (the scene's drawn `pad_friction`, the same
//! against every material), gives the manifold the twist resistance of a uniformly pressed patch, and lets
//! compliant parts (a squeeze bulb) give under the squeeze.
//!
//! Rapier 0.36 gives a manifold one friction coefficient and no per-contact softness, so all three are
//! done per manifold here (docs/physics.md, "Pads").

use rapier3d::prelude::*;
use serde::{Deserialize, Serialize};

/// How a pad's contact patch resists turning about the pad's normal (the twist that lets an object
/// gripped off its centre of mass swing out of the fingers).
///
/// Rapier's friction model (`FrictionModel::Simplified`, the scene's) bounds a manifold's twist impulse by
/// the friction coefficient times the sum over its contact points of each point's normal impulse times its
/// distance from the points' centre. On a flat face the points are the corners of the overlap, so the
/// twist is levered at the corners: for a square patch 1.85 times, for a strip 2 times the torsion of the
/// same force pressed uniformly over the patch, whose lever is the patch's mean distance from its centre
/// (Coulomb friction over a uniform pressure distribution: `torque = mu N r_mean`; for a disc of radius
/// `R`, `r_mean = 2R/3`, as in the classic flat-disc clutch formula).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
#[serde(rename_all = "snake_case")]
pub enum PadTorsion {
    /// The uniformly pressed patch: each manifold's points are moved, along the pad's face, towards their
    /// centre until their mean lever is the mean distance from the centre of the rectangle they span
    /// ([`patch_lever_m`]). The points' separations are kept, so the normal forces are unchanged.
    #[default]
    Patch,
    /// Rapier's points as they come: the twist levered at the patch's corners (the earlier model).
    Corners,
}

/// Mean distance from the centre of a uniformly pressed rectangle of half sides `p_m` and `q_m` (metres),
/// metres: `(1/A) integral of r dA`. Closed form for a rectangle (integrating r over the four right
/// triangles of each quadrant), `(d + p^2/(2q) ln((q + d)/p) + q^2/(2p) ln((p + d)/q)) / 3` with
/// `d = sqrt(p^2 + q^2)`; a strip (one side zero) gives half its half-length. Check: a square of side
/// 2 has mean distance 0.7652 (0.3826 times its side, the known value).
pub fn patch_lever_m(p_m: f32, q_m: f32) -> f32 {
    let (long, short) = if p_m >= q_m { (p_m, q_m) } else { (q_m, p_m) };
    if long <= 0.0 {
        return 0.0;
    }
    // Below a thousandth the rectangle is a strip to f32 precision (the log terms lose their digits).
    if short < 1e-3 * long {
        return long / 2.0;
    }
    let d = (long * long + short * short).sqrt();
    let along = long * long / (2.0 * short) * libm::logf((short + d) / long);
    let across = short * short / (2.0 * long) * libm::logf((long + d) / short);
    (d + along + across) / 3.0
}

/// How one object collider meets a rubber pad. Indexed by the collider's `user_data`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PartSurface {
    /// Give of a compliant part under the squeeze, metres per newton (see
    /// [`crate::objects::Part::compliance_m_per_n`]); zero for a rigid part.
    pub compliance_m_per_n: f32,
    /// The deepest the part gives, metres.
    pub max_give_m: f32,
}

/// The contact modifications of one scene (plain data, rebuilt with the scene).
#[derive(Clone, Debug, Default)]
pub struct PadContacts {
    /// The rubber pads, left then right (empty for the hard round fingers).
    pub pads: Vec<ColliderHandle>,
    /// The object's colliders' surfaces, by collider `user_data`.
    pub parts: Vec<PartSurface>,
    /// The finger motors' force, newtons: the normal force on a pad while it grips, and about what the
    /// arm presses a fingertip down with before the descent stops.
    pub grip_force_n: f32,
    /// The fingers have closed (and squeeze or last squeezed the object).
    pub squeezing: bool,
    /// How the pads' patches resist twist.
    pub torsion: PadTorsion,
    /// The rubber pads' friction coefficient against every material in this scene
    /// ([`SceneSettings::pad_friction`](super::SceneSettings::pad_friction), drawn per pick).
    pub pad_friction: f32,
}

impl PadContacts {
    /// The surface of an object collider, if it is one of the object's parts.
    fn part(&self, colliders: &ColliderSet, handle: ColliderHandle) -> Option<PartSurface> {
        colliders.get(handle).and_then(|c| self.parts.get(c.user_data as usize)).copied()
    }
}

impl PhysicsHooks for PadContacts {
    fn modify_solver_contacts(&self, ctx: &mut ContactModificationContext<'_>) {
        let (pad, other, pad_is_first) = if let Some(i) = self.pads.iter().position(|p| *p == ctx.collider1) {
            (i, ctx.collider2, true)
        } else if let Some(i) = self.pads.iter().position(|p| *p == ctx.collider2) {
            (i, ctx.collider1, false)
        } else {
            return;
        };
        let part = self.part(ctx.colliders, other);
        // The pad's face points towards the palm axis: +x of the palm for the left pad, -x for the right.
        let pad_rotation = ctx.colliders[self.pads[pad]].position().rotation;
        let inward = pad_rotation * Vector::new(if pad == 0 { 1.0 } else { -1.0 }, 0.0, 0.0);
        let Some(rigid) = ctx.rigid_mut() else { return };
        if part.is_some() {
            *rigid.friction = self.pad_friction;
        }
        if self.torsion == PadTorsion::Patch {
            press_uniformly(rigid.solver_contacts, pad_rotation * Vector::Y, pad_rotation * Vector::Z);
        }
        // A compliant part (a thin rubber wall) gives under a pad only while the fingers squeeze it: the
        // pad sinks in by the give under the motors' force, and the flattened wall pushes back along the
        // pad's normal whatever the undeformed wall's slope there. Before the fingers close (the descent,
        // when the motors hold the fingers open with the same force) the wall keeps its shape; after they
        // open it springs back as the pads leave it.
        let Some(p) = part.filter(|p| p.compliance_m_per_n > 0.0 && self.squeezing) else { return };
        let give_m = (p.compliance_m_per_n * self.grip_force_n).min(p.max_give_m);
        *rigid.normal = if pad_is_first { inward } else { -inward };
        for c in rigid.solver_contacts.iter_mut() {
            c.dist += give_m;
        }
    }
}

/// Moves a manifold's contact points along the pad's face (spanned by `face_u` and `face_v`, unit
/// vectors) towards their centre, so that the twist constraint's lever, the points' mean distance from
/// their centre, becomes the mean distance of the rectangle they span ([`PadTorsion::Patch`]). Both
/// anchors of a point move by the same vector, so its separation and normal force stay as they were.
fn press_uniformly(contacts: &mut [SolverContact], face_u: Vector, face_v: Vector) {
    if contacts.len() < 2 {
        return;
    }
    let n = contacts.len() as f32;
    let centre = contacts.iter().fold(Vector::ZERO, |sum, c| sum + c.anchor1) / n;
    let (mut half_u, mut half_v, mut lever) = (0.0f32, 0.0f32, 0.0f32);
    for c in contacts.iter() {
        let r = c.anchor1 - centre;
        let (u, v) = (r.dot(face_u), r.dot(face_v));
        half_u = half_u.max(u.abs());
        half_v = half_v.max(v.abs());
        lever += (u * u + v * v).sqrt() / n;
    }
    if lever <= 0.0 {
        return;
    }
    let scale = (patch_lever_m(half_u, half_v) / lever).min(1.0);
    for c in contacts.iter_mut() {
        let r = c.anchor1 - centre;
        let along_face = face_u * r.dot(face_u) + face_v * r.dot(face_v);
        let shift = along_face * (scale - 1.0);
        c.anchor1 += shift;
        c.anchor2 += shift;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_square_patch_has_the_known_mean_distance() {
        // 0.38259 times the side (the mean distance from a square's centre to its points).
        assert!((patch_lever_m(1.0, 1.0) - 0.7652).abs() < 1e-3);
        assert!((patch_lever_m(0.5, 0.5) - 0.3826).abs() < 1e-3);
    }

    #[test]
    fn a_strip_has_half_its_half_length() {
        assert_eq!(patch_lever_m(0.01, 0.0), 0.005);
        assert!((patch_lever_m(0.01, 0.0001) - 0.005).abs() < 1e-5);
        assert_eq!(patch_lever_m(0.0, 0.0), 0.0);
    }

    #[test]
    fn the_lever_of_a_rectangle_lies_between_strip_and_corner() {
        // The pad's face, 16 x 37 mm: between half the corner distance and the corner distance.
        let (p, q) = (0.008, 0.0185);
        let corner = (p * p + q * q).sqrt();
        let lever = patch_lever_m(p, q);
        assert!(lever > 0.5 * corner && lever < 0.6 * corner, "{lever} of {corner}");
        assert_eq!(patch_lever_m(p, q), patch_lever_m(q, p));
    }
}
