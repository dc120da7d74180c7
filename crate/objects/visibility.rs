//! How much of an object the IR sensor sees from above: its visible share, the fraction of its plan
//! footprint whose first surface seen from above is opaque.
//!
//! The robot localises an object by servoing on what its wrist camera and IR sensor see of it (Section 4.2 of
//! the paper: the big syringe's "poor contrast and transparent tip" made "orientation servoing imprecise",
//! and the clear pitcher fared the same). A transparent part ([`super::Part::transparent`]) returns no IR
//! reading where it is the top surface, so what the scan sees there is nothing or a surface below the
//! true one. The share is computed with the same rapier ray casts the scan uses, top-down on a grid over
//! the object's bounding box; rays that miss the object are not part of its footprint.
//!
//! Low contrast (the icosahedron's) is not modelled: the catalog has no attribute for it, so an opaque
//! object is fully visible whatever its colour.

use super::ObjectShapes;
use rapier3d::prelude::*;

/// Spacing of the top-down rays, metres: about the scan's own resolution (the IR raster's 1 mm readings,
/// pooled into the 1 cm model), fine enough that a 3 mm wall is hit. An assumption; halving it changes the
/// catalog's shares by well under a hundredth.
pub const VISIBILITY_GRID_M: f32 = 0.002;

/// The object's visible share, in [0, 1]: of the top-down rays on a [`VISIBILITY_GRID_M`] grid over its
/// bounding box that hit it, the fraction whose first hit is an opaque part. 1 for an object with no
/// transparent part; 0 for one that is all transparent. Deterministic (no transcendental functions).
pub fn visible_share(shapes: &ObjectShapes<'_>) -> f32 {
    let parts: Vec<(Pose, &SharedShape, Aabb, bool)> = shapes
        .parts()
        .map(|(part, shape)| {
            let pose = part.pose();
            (pose, shape, shape.compute_aabb(&pose), part.transparent)
        })
        .collect();
    // Every part opaque: every hit is visible, no need to cast.
    if parts.iter().all(|(_, _, _, transparent)| !transparent) {
        return 1.0;
    }
    let (lo, hi) = parts
        .iter()
        .fold((Vector::splat(f32::INFINITY), Vector::splat(f32::NEG_INFINITY)), |(lo, hi), (_, _, aabb, _)| {
            (lo.min(aabb.mins), hi.max(aabb.maxs))
        });
    let start_z = hi.z + 0.01;
    let max_toi = hi.z - lo.z + 0.02;
    let cells = |size: f32| ((size / VISIBILITY_GRID_M).ceil() as usize).max(1);
    let (nx, ny) = (cells(hi.x - lo.x), cells(hi.y - lo.y));
    let (step_x, step_y) = ((hi.x - lo.x) / nx as f32, (hi.y - lo.y) / ny as f32);
    let (mut hits, mut visible) = (0usize, 0usize);
    for i in 0..nx {
        let x = lo.x + (i as f32 + 0.5) * step_x;
        for j in 0..ny {
            let y = lo.y + (j as f32 + 0.5) * step_y;
            let ray = Ray::new(Vector::new(x, y, start_z), Vector::new(0.0, 0.0, -1.0));
            // The first surface the ray meets; on a tie the part listed first.
            let first = parts
                .iter()
                .filter(|(_, _, aabb, _)| aabb.mins.x <= x && x <= aabb.maxs.x && aabb.mins.y <= y && y <= aabb.maxs.y)
                .filter_map(|(pose, shape, _, transparent)| {
                    shape.cast_ray(pose, &ray, max_toi, true).map(|toi| (toi, *transparent))
                })
                .fold(None, |best: Option<(f32, bool)>, hit| match best {
                    Some(b) if b.0 <= hit.0 => Some(b),
                    _ => Some(hit),
                });
            if let Some((_, transparent)) = first {
                hits += 1;
                visible += usize::from(!transparent);
            }
        }
    }
    if hits == 0 {
        // Not reachable for a valid object (its parts have volume under its own box); an object the rays
        // do not find is one the sensor does not see.
        return 0.0;
    }
    visible as f32 / hits as f32
}
