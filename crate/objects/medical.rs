//! Medical objects: big syringe, EpiPen, syringe. Syringe barrels are clear polypropylene: the IR sensor
//! sees through them (to the plunger inside, where there is one).

use super::build::*;
use super::{Material, ObjectSpec};

/// A bulb syringe (a large baster-type syringe) lying along x: a 5.5 cm rubber bulb at -x, flattened
/// where it rests, and a clear 2 cm tube tapering to a clear tip towards +x. The bulb is seen; the tube
/// and tip are not. 40 g bulb, 20 g tube.
///
/// The bulb is a thin rubber wall around air, made to be squeezed flat by a hand: under the pads it
/// gives and flattens against them (the paper's improvement on this object came from "a grasp which
/// consistently deformed the bulb into a grippable shape"). Its give is an assumption, no figure being
/// published for such bulbs: 1 mm per newton of squeeze (a hand's 10-20 N collapses it), at most 1 cm
/// a side before the wall meets the other side.
pub fn big_syringe() -> ObjectSpec {
    let bulb = ellipsoid_points([-0.062, 0.0, 0.022], [0.03, 0.027, 0.024], 0.0, 6, 14);
    let mut bulb = hull(bulb, Material::Rubber, 0.040);
    bulb.compliance_m_per_n = 0.001;
    bulb.max_give_m = 0.01;
    spec(
        "Big Syringe",
        Material::Rubber,
        "bulb syringe lying along x, 19 cm: rubber bulb at -x, clear tube and tip towards +x",
        vec![
            bulb,
            transparent(cylinder([0.0, 0.0, 0.011], Axis::X, 0.011, 0.07, Material::Plastic, 0.014)),
            transparent(cone([0.06, 0.0, 0.011], Axis::X, 0.011, 0.05, Material::Plastic, 0.006)),
        ],
    )
}

/// An EpiPen auto-injector lying along x: a 15 cm flattened oval body (about 2.2 x 1.5 cm), blue safety cap at
/// -x, orange needle end at +x. 30 g.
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

/// A 10 ml syringe lying along x: a clear 1.6 cm barrel 7 cm long with a clear tip at +x, finger flanges
/// (3.6 cm wide, lying flat so they stop it rolling), and a white plunger rod and thumb plate at -x; the
/// rod runs inside the barrel, where the IR sensor sees it through the clear wall. 12 g.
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
