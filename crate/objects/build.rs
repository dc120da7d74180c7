//! Small constructors the catalog is written with: an object spec from its parts, and one part of a given
//! shape, material and mass, placed in the object frame (metres, z up, origin on the table top at the
//! object's reference centre).

use std::f32::consts::{FRAC_PI_2, TAU};

use super::{Material, ObjectSpec, Part, PartShape};

/// An object spec; the id is the paper's name in kebab-case.
pub(super) fn spec(name: &str, material: Material, description: &str, parts: Vec<Part>) -> ObjectSpec {
    ObjectSpec {
        id: name.to_lowercase().replace(' ', "-"),
        name: name.to_owned(),
        description: description.to_owned(),
        material,
        parts,
    }
}

/// A part with the material's friction, opaque to the IR sensor.
pub fn part(shape: PartShape, centre_m: [f32; 3], rotation_rad: [f32; 3], material: Material, mass_kg: f32) -> Part {
    Part {
        shape,
        translation_m: centre_m,
        rotation_rad,
        mass_kg,
        friction: material.friction(),
        material,
        compliance_m_per_n: 0.0,
        max_give_m: 0.0,
        transparent: false,
    }
}

/// The same part, invisible to the IR sensor (clear or very dark surface).
pub fn transparent(mut p: Part) -> Part {
    p.transparent = true;
    p
}

/// An axis-aligned box of full size `size_m` centred at `centre_m`.
pub fn cuboid(centre_m: [f32; 3], size_m: [f32; 3], material: Material, mass_kg: f32) -> Part {
    let [x, y, z] = size_m;
    part(PartShape::Cuboid { half_extents_m: [x / 2.0, y / 2.0, z / 2.0] }, centre_m, [0.0; 3], material, mass_kg)
}

/// Which way an axial shape (cylinder, capsule, cone) points.
#[derive(Clone, Copy, Debug)]
pub enum Axis {
    X,
    Y,
    Z,
}

impl Axis {
    /// The rotation (axis * angle) that turns the part's local +z onto this axis.
    fn rotation_rad(self) -> [f32; 3] {
        match self {
            Axis::X => [0.0, FRAC_PI_2, 0.0],
            Axis::Y => [-FRAC_PI_2, 0.0, 0.0],
            Axis::Z => [0.0; 3],
        }
    }
}

/// A solid cylinder of full `length_m` along `axis`.
pub fn cylinder(
    centre_m: [f32; 3],
    axis: Axis,
    radius_m: f32,
    length_m: f32,
    material: Material,
    mass_kg: f32,
) -> Part {
    let shape = PartShape::Cylinder { half_height_m: length_m / 2.0, radius_m };
    part(shape, centre_m, axis.rotation_rad(), material, mass_kg)
}

/// A capsule whose straight segment has full `length_m` along `axis` (total length `length_m + 2 r`).
pub fn capsule(centre_m: [f32; 3], axis: Axis, radius_m: f32, length_m: f32, material: Material, mass_kg: f32) -> Part {
    let shape = PartShape::Capsule { half_height_m: length_m / 2.0, radius_m };
    part(shape, centre_m, axis.rotation_rad(), material, mass_kg)
}

/// A ball.
pub fn ball(centre_m: [f32; 3], radius_m: f32, material: Material, mass_kg: f32) -> Part {
    part(PartShape::Ball { radius_m }, centre_m, [0.0; 3], material, mass_kg)
}

/// The convex hull of points given directly in the object frame.
pub fn hull(points_m: Vec<[f32; 3]>, material: Material, mass_kg: f32) -> Part {
    part(PartShape::ConvexHull { points_m }, [0.0; 3], [0.0; 3], material, mass_kg)
}

/// Points of a horizontal ellipse of semi-axes `(ax, ay)` centred at `(cx, cy)` at height `z`, `n` of them.
pub fn ellipse_points(cx: f32, cy: f32, z: f32, ax: f32, ay: f32, n: usize) -> Vec<[f32; 3]> {
    (0..n)
        .map(|i| {
            let a = TAU * i as f32 / n as f32;
            [cx + ax * libm::cosf(a), cy + ay * libm::sinf(a), z]
        })
        .collect()
}

/// Points of a horizontal rounded rectangle of full size `size_m` centred at `(cx, cy)` at height `z`, its
/// corners arcs of radius `corner_m` (at most half the shorter side), each sampled with `per_corner + 1`
/// points.
pub fn rounded_rect_points(
    (cx, cy): (f32, f32),
    z: f32,
    size_m: [f32; 2],
    corner_m: f32,
    per_corner: usize,
) -> Vec<[f32; 3]> {
    let (hx, hy) = (size_m[0] / 2.0 - corner_m, size_m[1] / 2.0 - corner_m);
    let mut points = Vec::with_capacity(4 * (per_corner + 1));
    for (k, (sx, sy)) in [(1.0, 1.0), (-1.0, 1.0), (-1.0, -1.0), (1.0, -1.0)].into_iter().enumerate() {
        for i in 0..=per_corner {
            let a = FRAC_PI_2 * (k as f32 + i as f32 / per_corner as f32);
            points.push([cx + sx * hx + corner_m * libm::cosf(a), cy + sy * hy + corner_m * libm::sinf(a), z]);
        }
    }
    // A corner's last point is the next one's first where a side has no straight part (a stadium): a
    // hull's points must be distinct.
    let close = |a: &[f32; 3], b: &[f32; 3]| (a[0] - b[0]).abs() < 1e-6 && (a[1] - b[1]).abs() < 1e-6;
    points.dedup_by(|b, a| close(a, b));
    if points.len() > 1 && close(&points[0], &points[points.len() - 1]) {
        points.pop();
    }
    points
}

/// Points of an ellipse in the plane x = `x`, centred at `(cy, cz)`, of semi-axes `(ay, az)`, `n` of them,
/// starting at the top (so with `n` divisible by 4 one point lies at the bottom, for a flat edge to rest
/// on).
pub fn yz_ellipse_points(x: f32, (cy, cz): (f32, f32), (ay, az): (f32, f32), n: usize) -> Vec<[f32; 3]> {
    (0..n)
        .map(|i| {
            let a = TAU * i as f32 / n as f32;
            [x, cy + ay * libm::sinf(a), cz + az * libm::cosf(a)]
        })
        .collect()
}

/// Points of an ellipsoid with semi-axes `semi_m` centred at `centre_m`, cut flat at `z_floor_m` (points
/// below it are lifted onto it, so the hull has a flat face to stand on). `rings` latitude rings of
/// `per_ring` points plus the two poles.
pub fn ellipsoid_points(
    centre_m: [f32; 3],
    semi_m: [f32; 3],
    z_floor_m: f32,
    rings: usize,
    per_ring: usize,
) -> Vec<[f32; 3]> {
    let [cx, cy, cz] = centre_m;
    let [ax, ay, az] = semi_m;
    let mut points = vec![[cx, cy, cz + az], [cx, cy, (cz - az).max(z_floor_m)]];
    for r in 1..=rings {
        let polar = std::f32::consts::PI * r as f32 / (rings + 1) as f32;
        let (s, c) = libm::sincosf(polar);
        for p in ellipse_points(cx, cy, cz + az * c, ax * s, ay * s, per_ring) {
            points.push([p[0], p[1], p[2].max(z_floor_m)]);
        }
    }
    points
}

/// A thin-walled round container wall (a bowl, cup, pitcher or tape roll) as `segments` convex slabs
/// around the vertical axis through `(cx, cy)`: outer radius `r_bottom_m` at `z0_m` flaring linearly to
/// `r_top_m` at `z0_m + height_m`, wall thickness `wall_m` measured horizontally. The wall's mass is
/// shared evenly. Separate slabs keep the inside hollow: one finger can go in, as on the real object.
#[expect(
    clippy::too_many_arguments,
    reason = "the wall's measurements, material and mass, each named at the call; a struct would only rename them"
)]
pub fn round_wall(
    (cx, cy): (f32, f32),
    z0_m: f32,
    height_m: f32,
    r_bottom_m: f32,
    r_top_m: f32,
    wall_m: f32,
    segments: usize,
    material: Material,
    mass_kg: f32,
) -> Vec<Part> {
    let z1_m = z0_m + height_m;
    (0..segments)
        .map(|i| {
            let (a0, a1) = (TAU * i as f32 / segments as f32, TAU * (i + 1) as f32 / segments as f32);
            let mut points = Vec::with_capacity(8);
            for (r, z) in [(r_bottom_m, z0_m), (r_top_m, z1_m)] {
                // The outer radius is reached at the slab's corners, so the polygon circumscribes nothing
                // and the wall is never thinner than `wall_m`.
                for radius in [r, r - wall_m] {
                    for a in [a0, a1] {
                        points.push([cx + radius * libm::cosf(a), cy + radius * libm::sinf(a), z]);
                    }
                }
            }
            hull(points, material, mass_kg / segments as f32)
        })
        .collect()
}

/// A straight-sided rectangular container wall (a bucket), open at the top: four slabs, each a hull
/// tapering from the bottom rectangle (`bottom_m` outer size) to the top one (`top_m`).
pub fn rect_wall(
    z0_m: f32,
    height_m: f32,
    bottom_m: [f32; 2],
    top_m: [f32; 2],
    wall_m: f32,
    material: Material,
    mass_kg: f32,
) -> Vec<Part> {
    let z1_m = z0_m + height_m;
    let corner = |size: [f32; 2], inset: f32, sx: f32, sy: f32, z: f32| {
        [sx * (size[0] / 2.0 - inset), sy * (size[1] / 2.0 - inset), z]
    };
    // Each side is the hull of its outer and inner edges at the bottom and the top.
    let sides: [[(f32, f32); 2]; 4] = [
        [(1.0, -1.0), (1.0, 1.0)],
        [(-1.0, -1.0), (-1.0, 1.0)],
        [(-1.0, 1.0), (1.0, 1.0)],
        [(-1.0, -1.0), (1.0, -1.0)],
    ];
    sides
        .iter()
        .map(|side| {
            let mut points = Vec::with_capacity(8);
            for (size, z) in [(bottom_m, z0_m), (top_m, z1_m)] {
                for &(sx, sy) in side {
                    points.push(corner(size, 0.0, sx, sy, z));
                    points.push(corner(size, wall_m, sx, sy, z));
                }
            }
            hull(points, material, mass_kg / 4.0)
        })
        .collect()
}
