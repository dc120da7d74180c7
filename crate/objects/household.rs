//! Office and household objects: brush, packing tape, marker, bucket, shoe, stamp, whiteout, ruler.
//!
//! Dimensions are those of common retail items (measured or from product sheets, rounded to mm); masses
//! follow from volume and density (wood ~0.65 g/cm^3, solid plastic ~1.0-1.2 g/cm^3) or from typical
//! product weights.

use super::build::*;
use super::{Material, ObjectSpec};

/// A 20 cm wooden school ruler lying flat along x.
///
/// The paper's Figure 1 ruler twists out of the gripper when gripped near an end. The workspace is
/// 21 x 21 cm and the robot searched its inner cells (+-7 cm), so the ruler it gripped "near the end" must
/// have had its ends inside the scan: a 20 cm ruler (common school size), not a 30 cm one. It lies flat,
/// as a ruler does on a table; at 5 mm (a thick wooden ruler) its long edges are tall enough to be pinched
/// across its 3 cm width by fingers that reach the table. A pinch on a 5 mm strip has little lever against
/// the turning moment of the ruler's weight, which is what lets an off-centre grip twist out.
/// 20 x 3 x 0.5 cm of wood = 30 cm^3 at 0.65 g/cm^3 = 20 g.
pub fn ruler() -> ObjectSpec {
    spec(
        "Ruler",
        Material::Wood,
        "20 cm wooden ruler, 3 cm wide and 5 mm thick, lying flat along x",
        vec![cuboid([0.0, 0.0, 0.0025], [0.20, 0.03, 0.005], Material::Wood, 0.020)],
    )
}

/// A Wite-Out correction-fluid bottle standing upright: a flat rectangular body and a round brush cap.
/// About 20 ml of fluid (density ~1.5) plus the bottle: 35 g in all.
pub fn whiteout() -> ObjectSpec {
    spec(
        "Whiteout",
        Material::Plastic,
        "correction-fluid bottle standing upright: 3.2 x 2.2 x 6 cm body, 2.4 cm wide, 2.5 cm tall cap",
        vec![
            cuboid([0.0, 0.0, 0.030], [0.032, 0.022, 0.060], Material::Plastic, 0.030),
            cylinder([0.0, 0.0, 0.0725], Axis::Z, 0.012, 0.025, Material::Plastic, 0.005),
        ],
    )
}

/// A wooden scrub brush lying bristles down: a 12 x 5 x 2.5 cm beech block on a 11.4 x 4.4 x 2 cm bed of
/// stiff nylon bristles. The block's flat 5 cm sides are what the fingers hold. 30 g of bristles, 80 g of
/// wood (150 cm^3 at 0.55 g/cm^3, less the bristle holes).
pub fn brush() -> ObjectSpec {
    spec(
        "Brush",
        Material::Wood,
        "wooden scrub brush lying bristles down, 12 x 5 cm, 4.5 cm tall",
        vec![
            cuboid([0.0, 0.0, 0.010], [0.114, 0.044, 0.020], Material::Plastic, 0.030),
            cuboid([0.0, 0.0, 0.0325], [0.12, 0.05, 0.025], Material::Wood, 0.080),
        ],
    )
}

/// A part-used roll of 48 mm packing tape lying flat: a ring 9.6 cm across with a 7.6 cm (3 inch)
/// cardboard core, 4.8 cm tall. The 1 cm ring wall is what the fingers pinch, one finger in the hole.
/// A full 66 m roll weighs ~300 g; this one, half used, 160 g.
pub fn packing_tape() -> ObjectSpec {
    spec(
        "Packing Tape",
        Material::Plastic,
        "part-used roll of packing tape lying flat: ring 9.6 cm across, 7.6 cm hole, 4.8 cm tall",
        round_wall((0.0, 0.0), 0.0, 0.048, 0.048, 0.048, 0.010, 16, Material::Plastic, 0.160),
    )
}

/// A purple dry-erase marker lying along x: a 1.8 cm barrel 11.5 cm long, a 2 cm cap 4 cm long on the
/// +x end with a pocket clip that stops it rolling. 16 g in all.
pub fn purple_marker() -> ObjectSpec {
    spec(
        "Purple Marker",
        Material::Plastic,
        "purple marker lying along x, 15.5 cm long, 1.8 cm barrel, capped, clip to the side",
        vec![
            cylinder([-0.0195, 0.0, 0.009], Axis::X, 0.009, 0.115, Material::Plastic, 0.011),
            cylinder([0.0575, 0.0, 0.010], Axis::X, 0.010, 0.040, Material::Plastic, 0.004),
            // The clip: a flat strip along the cap's side, reaching the table, so the marker rests on it
            // and the barrel (a rolling cylinder otherwise).
            cuboid([0.056, 0.0115, 0.006], [0.030, 0.004, 0.012], Material::Plastic, 0.001),
        ],
    )
}

/// A red plastic sand bucket, square and tall: tapering from 11 x 11 cm at the top to 9 x 9 cm at the
/// bottom, 14 cm tall, 3 mm walls, hollow and open. The fingers can straddle a wall (one inside) or the
/// whole bucket's lower part. 140 g of polypropylene.
pub fn red_bucket() -> ObjectSpec {
    let mut parts = rect_wall(0.0, 0.14, [0.09, 0.09], [0.11, 0.11], 0.003, Material::Plastic, 0.110);
    parts.push(cuboid([0.0, 0.0, 0.0015], [0.086, 0.086, 0.003], Material::Plastic, 0.030));
    spec(
        "Red Bucket",
        Material::Plastic,
        "square red plastic bucket, 11 cm across at the rim, 14 cm tall, hollow",
        parts,
    )
}

/// A child's sneaker (EU size ~28, 18 cm long) standing on its sole with the toe towards +x: a rubber
/// sole, a fabric upper 6.5 cm across at the ball, high (7 cm) at the heel and low (3.5 cm) at the toe,
/// open at the collar over the rear half and closed over the toes. Children's sneakers weigh ~150-220 g:
/// 60 g sole, 120 g upper.
///
/// The upper is a wall of convex slabs around the foot's cavity (one per edge of the sole's outline), 6 mm
/// thick (fabric, lining and padding: an assumption), with a roof over the toe box from mid-foot forward:
/// the collar's rim is a wall a finger can reach over, as on the real shoe, where the model before issue
/// 11 had one solid hull.
pub fn shoe() -> ObjectSpec {
    // The sole's outline: heel at -x, wider ball of the foot towards the toe at +x.
    let outline = [
        (-0.09, 0.0),
        (-0.083, -0.022),
        (-0.06, -0.028),
        (0.0, -0.03),
        (0.045, -0.033),
        (0.075, -0.027),
        (0.09, 0.0),
        (0.075, 0.027),
        (0.045, 0.033),
        (0.0, 0.03),
        (-0.06, 0.028),
        (-0.083, 0.022),
    ];
    const SOLE_M: f32 = 0.015;
    const WALL_M: f32 = 0.006;
    // Where the roof over the toes begins: the collar opening is behind it.
    const TOE_BOX_X_M: f32 = 0.0;
    let sole =
        hull(outline.iter().flat_map(|&(x, y)| [[x, y, 0.0], [x, y, SOLE_M]]).collect(), Material::Rubber, 0.060);
    // Height of the upper's top edge along the shoe: 6.5 cm at the heel, 7 at the collar's back, sloping
    // to 3.5 cm at the toe.
    let profile = [(-0.09, 0.065), (-0.06, 0.07), (0.0, 0.06), (0.04, 0.05), (0.09, 0.035)];
    let top = |x: f32| {
        let i = profile.windows(2).position(|w| x <= w[1].0).unwrap_or(profile.len() - 2);
        let ((x0, z0), (x1, z1)) = (profile[i], profile[i + 1]);
        z0 + (z1 - z0) * ((x - x0) / (x1 - x0)).clamp(0.0, 1.0)
    };
    // The wall's inner edge: the outline moved WALL_M towards the shoe's centre.
    let inner = |(x, y): (f32, f32)| {
        let r = (x * x + y * y).sqrt();
        (x - WALL_M * x / r, y - WALL_M * y / r)
    };
    let wall_mass_kg = 0.090 / outline.len() as f32;
    let mut parts = vec![sole];
    for i in 0..outline.len() {
        let (a, b) = (outline[i], outline[(i + 1) % outline.len()]);
        let mut points = Vec::with_capacity(8);
        for p in [a, b, inner(a), inner(b)] {
            points.extend([[p.0, p.1, SOLE_M], [p.0, p.1, top(p.0)]]);
        }
        parts.push(hull(points, Material::Fabric, wall_mass_kg));
    }
    // The roof over the toe box: a 4 mm shell along the top edge from TOE_BOX_X_M to the toe.
    let roof: Vec<[f32; 3]> = outline
        .iter()
        .filter(|(x, _)| *x >= TOE_BOX_X_M)
        .flat_map(|&(x, y)| [[x, y, top(x)], [x, y, top(x) - 0.004]])
        .collect();
    parts.push(hull(roof, Material::Fabric, 0.030));
    spec(
        "Shoe",
        Material::Fabric,
        "child's sneaker, 18 cm long along x (toe at +x), 6.5 cm wide, 7 cm tall at the heel, open collar over the rear half",
        parts,
    )
}

/// A wooden rubber stamp standing on its die: a 5 x 3 x 2 cm beech block (rubber die underneath) with a
/// turned 2.4 cm handle topped by a 3 cm knob. 55 g.
pub fn stamp() -> ObjectSpec {
    spec(
        "Stamp",
        Material::Wood,
        "wooden rubber stamp standing on its die: 5 x 3 x 2 cm block, 2.4 cm handle, 3 cm knob, 8.5 cm tall",
        vec![
            cuboid([0.0, 0.0, 0.0015], [0.05, 0.03, 0.003], Material::Rubber, 0.005),
            cuboid([0.0, 0.0, 0.0115], [0.05, 0.03, 0.017], Material::Wood, 0.020),
            cylinder([0.0, 0.0, 0.040], Axis::Z, 0.012, 0.040, Material::Wood, 0.015),
            ball([0.0, 0.0, 0.070], 0.015, Material::Wood, 0.015),
        ],
    )
}
