//! Medical objects: big syringe, EpiPen, syringe. Syringe barrels are clear polypropylene: the IR sensor
//! sees through them (to the plunger inside, where there is one).

use super::build::*;
use super::{Material, ObjectSpec};

/// A 60 ml bulb syringe of the irrigation kind lying along x, bulb at -x: a squeezable PVC bulb, a clear
/// barrel and a clear tip, 201 mm overall.
///
/// Bulb syringes have a barrel with a rubber or plastic bulb on one end, the barrel of transparent
/// polyethylene or polypropylene (UMLS, "Syringes", C0039142); "big" beside the 10 ml syringe is taken as
/// 60 ml (assumed). No dimensions were found: sizes assumed. Bulb: an ellipsoid 56 mm long and 44 mm
/// across (wall 2.5 mm); barrel 30 mm across and 105 mm long (1.5 mm wall); tip a cone from 30 to 8 mm
/// over 40 mm. 38 g: bulb 23 g (soft PVC at 1250 kg/m^3, polymerfacts.com), barrel 13 g, tip 2 g
/// (polypropylene).
///
/// Coaxial parts of unequal width rest on the bulb and the tip's end, so the axis tilts, about 6 degrees
/// (22 mm high at the bulb's centre, 4 mm at the tip), solved so that both rest on the table. The
/// bulb is flattened 1 mm where it rests (the soft wall's contact patch under its weight: assumed), so
/// that it stands on a patch, not a point. The barrel and tip are clear: the IR scan does not see them.
///
/// The bulb is a thin wall around air, made to be squeezed flat by a hand: under the pads it gives and
/// flattens against them (the paper's "grasp which consistently deformed the bulb into a grippable
/// shape"). docs/objects.md gives no stiffness: its give is assumed, 1 mm per newton of squeeze (a hand's
/// 10-20 N collapses it), at most 10 mm a side before the wall meets the other side.
pub fn big_syringe() -> ObjectSpec {
    // Along the axis (x), from the bulb's far end: bulb 56 mm, barrel 105 mm, tip 40 mm.
    const BULB_FROM_X_M: f32 = -0.100;
    const BULB_LEN_M: f32 = 0.056;
    const BULB_R_M: f32 = 0.022;
    const BARREL_LEN_M: f32 = 0.105;
    const BARREL_R_M: f32 = 0.015;
    const TIP_LEN_M: f32 = 0.040;
    const TIP_END_R_M: f32 = 0.004;
    const BULB_FLAT_M: f32 = 0.001;
    let bulb_x = BULB_FROM_X_M + BULB_LEN_M / 2.0;
    let barrel_from = BULB_FROM_X_M + BULB_LEN_M;
    let tip_from = barrel_from + BARREL_LEN_M;
    let tip_end = tip_from + TIP_LEN_M;
    let circle = |x: f32, r: f32| yz_ellipse_points(x, (0.0, 0.0), (r, r), 24);
    // The parts along the axis at height 0 (ellipsoid_points' long axis is z: laid along x at the bulb).
    let bulb: Vec<[f32; 3]> =
        ellipsoid_points([0.0, 0.0, 0.0], [BULB_R_M, BULB_R_M, BULB_LEN_M / 2.0], f32::NEG_INFINITY, 7, 16)
            .into_iter()
            .map(|[x, y, z]| [bulb_x + z, y, x])
            .collect();
    let barrel = [circle(barrel_from, BARREL_R_M), circle(tip_from, BARREL_R_M)].concat();
    let tip = [circle(tip_from, BARREL_R_M), circle(tip_end, TIP_END_R_M)].concat();
    // Turned by t about y (tip down), and the tilt at which the bulb's lowest point and the tip end's are
    // level, by bisection: the bulb rises and the tip falls as t grows.
    let turn = |t: f32| {
        let (s, c) = libm::sincosf(t);
        move |[x, y, z]: [f32; 3]| [x * c + z * s, y, -x * s + z * c]
    };
    let lowest = |points: &[[f32; 3]], t: f32| points.iter().map(|&p| turn(t)(p)[2]).fold(f32::INFINITY, f32::min);
    let (mut lo, mut hi) = (0.0f32, 0.3f32);
    for _ in 0..40 {
        let mid = (lo + hi) / 2.0;
        if lowest(&bulb, mid) < lowest(&tip, mid) {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    let tilted = |points: Vec<[f32; 3]>| -> Vec<[f32; 3]> { points.into_iter().map(turn(lo)).collect() };
    let (bulb, barrel, tip) = (tilted(bulb), tilted(barrel), tilted(tip));
    let floor = bulb.iter().chain(&tip).map(|p| p[2]).fold(f32::INFINITY, f32::min);
    let settle = |points: Vec<[f32; 3]>| -> Vec<[f32; 3]> {
        points.into_iter().map(|[x, y, z]| [x, y, (z - floor - BULB_FLAT_M).max(0.0)]).collect()
    };
    let mut bulb = hull(settle(bulb), Material::Rubber, 0.023);
    bulb.compliance_m_per_n = 0.001;
    bulb.max_give_m = 0.01;
    spec(
        "Big Syringe",
        Material::Rubber,
        "60 ml bulb syringe lying along x, 20 cm: 4.4 cm PVC bulb at -x, clear 3 cm barrel and tip towards +x",
        vec![
            bulb,
            transparent(hull(settle(barrel), Material::Plastic, 0.013)),
            transparent(hull(settle(tip), Material::Plastic, 0.002)),
        ],
    )
}

/// An EpiPen auto-injector lying along x: a flattened oval body 135 mm long, 23 x 16 mm in section, with
/// the blue safety-release cap (15 x 18 x 12 mm) at -x and the orange needle end at +x (epipen.com). No
/// dimensions or mass were found: sizes and the 30 g (body 25 g, cap 5 g) are assumed.
pub fn epipen() -> ObjectSpec {
    // An oval prism along x, from -6 to 7.5 cm: y semi-axis 1.15 cm, z semi-axis 0.8 cm, sampled so that
    // a flat facet (not an edge) is at the bottom, then set down on the table.
    let mut body = Vec::new();
    for x in [-0.06, 0.075] {
        for i in 0..12 {
            let a = std::f32::consts::TAU * (i as f32 + 0.5) / 12.0;
            body.push([x, 0.0115 * libm::cosf(a), 0.008 * libm::sinf(a)]);
        }
    }
    let floor = body.iter().map(|p| p[2]).fold(f32::INFINITY, f32::min);
    let body: Vec<[f32; 3]> = body.into_iter().map(|[x, y, z]| [x, y, z - floor]).collect();
    spec(
        "Epipen",
        Material::Plastic,
        "EpiPen auto-injector lying along x, 15 cm long, 2.2 x 1.5 cm oval section, blue cap at -x",
        vec![
            hull(body, Material::Plastic, 0.025),
            cuboid([-0.0675, 0.0, 0.0075], [0.015, 0.018, 0.012], Material::Plastic, 0.005),
        ],
    )
}

/// A 10 ml disposable syringe lying along x: a clear 16 mm barrel 70 mm long with a clear tip at +x,
/// finger flanges (a 36 x 16 x 2 mm plate across the barrel that stops it rolling), and a white plunger
/// rod 11 mm across and a 16 mm thumb plate at -x, 111 mm overall; the rod runs inside the barrel, where
/// the IR sensor sees it through the clear wall. BD's syringes have a polypropylene barrel and a
/// polyethylene or polypropylene rod (BD Discardit II data sheet; FDA 510(k) K192538); no dimensions
/// were found: sizes and the 12 g are assumed.
pub fn syringe() -> ObjectSpec {
    let axis_z = 0.008;
    spec(
        "Syringe",
        Material::Plastic,
        "10 ml syringe lying along x, 13 cm with plunger: clear barrel and tip, white plunger, flat flanges",
        vec![
            transparent(cylinder([0.01, 0.0, axis_z], Axis::X, 0.008, 0.07, Material::Plastic, 0.005)),
            transparent(cylinder([0.0525, 0.0, axis_z], Axis::X, 0.002, 0.015, Material::Plastic, 0.0005)),
            cuboid([-0.026, 0.0, axis_z], [0.002, 0.036, 0.016], Material::Plastic, 0.001),
            cylinder([-0.017, 0.0, axis_z], Axis::X, 0.0055, 0.064, Material::Plastic, 0.0045),
            cylinder([-0.05, 0.0, axis_z], Axis::X, 0.008, 0.002, Material::Plastic, 0.001),
        ],
    )
}
