//! Office and household objects: brush, packing tape, marker, bucket, shoe, stamp, whiteout, ruler.
//!
//! Every size and mass is docs/objects.md's entry for the object: from a product of that name and kind
//! where one publishes it, otherwise assumed (each doc comment says which). Masses derived from a volume
//! use the densities listed there (Engineering ToolBox's wood densities, polymerfacts.com's polymer
//! chart, CIBSE Guide A's Table 3.36).

use super::build::*;
use super::{Material, ObjectSpec};

/// A 12-inch hard-maple desk ruler lying flat along x, centred: 304.8 x 25.4 x 6.35 mm.
///
/// Length and width are the standard ruler's, 12 in by about 1 in (measuringhow.com, "What is the size of
/// a ruler?"); the 1/4 in section and hard maple are a maker's rule's (Lost Art Press, "24" Joiner's
/// Rule", 1/4 x 1 x 24 in). No ruler's mass was found: 49.2 cm^3 of maple at 620-750 kg/m^3
/// (Engineering ToolBox, "Wood Species - Densities") is 31-37 g, 34 g at the middle. Longer than the
/// 21 cm scan: each end's last 47 mm lies outside it, and the grid's farthest grasps (+-70 mm) are 70 mm
/// from its centre of mass and 82 mm from its ends, the scan's "near the end" of Figure 1 (docs/objects.md,
/// entry 27).
pub fn ruler() -> ObjectSpec {
    const INCH_M: f32 = 0.0254;
    let size_m = [12.0 * INCH_M, INCH_M, 0.25 * INCH_M];
    spec(
        "Ruler",
        Material::Wood,
        "12-inch (30.5 cm) maple ruler, 2.54 cm wide and 6.35 mm thick, lying flat along x",
        vec![cuboid([0.0, 0.0, size_m[2] / 2.0], size_m, Material::Wood, 0.034)],
    )
}

/// A Wite-Out correction-fluid bottle standing upright: a flat 32 x 22 x 60 mm body and a round brush cap
/// 24 mm across and 25 mm tall, 85 mm in all. No dimensions were found for the product: sizes assumed.
/// 35 g (assumed: about 20 ml of fluid and the bottle): body 30 g, cap 5 g.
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

/// A bamboo paddle hairbrush lying on its flat back, bristles up, along x with the head at -x.
///
/// Length 9.75 in (247.7 mm) and width 3.15 in (80.0 mm), all bamboo, paddle design with pointed bristles
/// (Forever 21, "Bamboo Hair Brush"); how the length splits between head and handle, the thicknesses and
/// the cushion are assumed (the page gives none). Head: a 115 x 80 mm paddle, a rounded rectangle of
/// 40 mm corner radius (about 85 % of the rectangle, docs/objects.md), 10 mm bamboo back, a 100 x 66 x
/// 3 mm rubber cushion and the envelope of its pins, 100 x 66 x 18 mm: 31 mm tall. Handle: 132.7 x 28 x
/// 15 mm, in line with the back. 80 g: back 27 g, handle 20 g, pins 3 g (bamboo at 350 kg/m^3,
/// Engineering ToolBox), cushion 30 g (rubber at 1500 kg/m^3, CIBSE Guide A). Longer than the 21 cm scan:
/// the head's outer 19 mm and the handle's last 19 mm lie outside it. The handle, 28 mm across, is the
/// part the open gripper straddles.
pub fn brush() -> ObjectSpec {
    const HEAD_FROM_X_M: f32 = -0.1239;
    const HEAD_TO_X_M: f32 = -0.0089;
    const HANDLE_TO_X_M: f32 = 0.1239;
    const BACK_M: f32 = 0.010;
    const CUSHION_M: f32 = 0.003;
    const PINS_M: f32 = 0.018;
    let head_x = (HEAD_FROM_X_M + HEAD_TO_X_M) / 2.0;
    let mut back = Vec::new();
    for z in [0.0, BACK_M] {
        back.extend(rounded_rect_points((head_x, 0.0), z, [HEAD_TO_X_M - HEAD_FROM_X_M, 0.080], 0.040, 6));
    }
    let handle_len = HANDLE_TO_X_M - HEAD_TO_X_M;
    spec(
        "Brush",
        Material::Wood,
        "bamboo paddle hairbrush lying on its back, bristles up, 24.8 cm along x: 11.5 x 8 cm head at -x, 2.8 cm wide handle",
        vec![
            hull(back, Material::Wood, 0.027),
            cuboid([head_x, 0.0, BACK_M + CUSHION_M / 2.0], [0.100, 0.066, CUSHION_M], Material::Rubber, 0.030),
            cuboid([head_x, 0.0, BACK_M + CUSHION_M + PINS_M / 2.0], [0.100, 0.066, PINS_M], Material::Wood, 0.003),
            cuboid([HEAD_TO_X_M + handle_len / 2.0, 0.0, 0.0075], [handle_len, 0.028, 0.015], Material::Wood, 0.020),
        ],
    )
}

/// A part-used roll of Scotch Heavy Duty Shipping Packaging Tape (model 142-6) lying flat, its hole
/// vertical.
///
/// The 3.0-inch core (76.2 mm inside) is the product's (manuals.plus, instructions for model 142-6); the
/// tape's 48 mm width, 0.079 mm thickness, 50 m full length and the core's 4 mm wall are assumed (the page
/// gives none), and half the tape is assumed used: 25 m wound on the core make an outer diameter of
/// sqrt(84.2^2 + 4 x 25 000 x 0.079 / pi) = 98.0 mm. 124 g: tape 90 g (polypropylene film with its
/// adhesive, 950 kg/m^3, assumed), cardboard core 34 g (700 kg/m^3, assumed). The ring wall, 10.9 mm,
/// is pinched with one finger in the hole.
pub fn packing_tape() -> ObjectSpec {
    const HOLE_R_M: f32 = 0.0762 / 2.0;
    const CORE_WALL_M: f32 = 0.004;
    const OUTER_R_M: f32 = 0.098 / 2.0;
    const HEIGHT_M: f32 = 0.048;
    let core_r = HOLE_R_M + CORE_WALL_M;
    let mut parts = round_wall((0.0, 0.0), 0.0, HEIGHT_M, core_r, core_r, CORE_WALL_M, 16, Material::Cardboard, 0.034);
    parts.extend(round_wall(
        (0.0, 0.0),
        0.0,
        HEIGHT_M,
        OUTER_R_M,
        OUTER_R_M,
        OUTER_R_M - core_r,
        16,
        Material::Plastic,
        0.090,
    ));
    spec(
        "Packing Tape",
        Material::Plastic,
        "part-used roll of packing tape lying flat: ring 9.8 cm across, 7.6 cm (3 inch) hole, 4.8 cm tall",
        parts,
    )
}

/// A purple dry-erase marker lying along x: an 18 mm barrel 115 mm long, a 20 mm cap 40 mm long on the
/// +x end with a pocket clip that stops it rolling. Barrel and cap are moulded polypropylene, as Expo's
/// are (winenfood.com, "The manufacturing process of an Expo dry erase marker"); no dimensions or mass
/// were found, so sizes and the 16 g (barrel 11 g, cap 4 g, clip 1 g) are assumed.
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

/// A red plastic pail, square and tall ("rectangular" and "tall" are the paper's): four 3 mm walls tapering
/// from a 110 x 110 mm rim to a 90 x 90 mm bottom over 140 mm, open, with a 3 mm bottom. No product was
/// found: sizes assumed. 171 g from the shape and polypropylene's density (polymerfacts.com): walls 152 g,
/// bottom 19 g. A wall is pinched with one finger inside.
pub fn red_bucket() -> ObjectSpec {
    let mut parts = rect_wall(0.0, 0.14, [0.09, 0.09], [0.11, 0.11], 0.003, Material::Plastic, 0.152);
    parts.push(cuboid([0.0, 0.0, 0.0015], [0.086, 0.086, 0.003], Material::Plastic, 0.019));
    spec(
        "Red Bucket",
        Material::Plastic,
        "square red plastic bucket, 11 cm across at the rim, 14 cm tall, hollow",
        parts,
    )
}

/// A toddler's sneaker standing on its sole, toe towards +x: an 18 cm sole, near EU size 25 (US child 9,
/// insole 17.5 cm, in Sun-San's size guide), 66 mm across at the ball; everything else is assumed: a
/// 15 mm rubber sole and a fabric upper 65-70 mm tall at the heel and 35 mm at the toe, open at the collar
/// over the rear half and roofed over the toes. 180 g (assumed): sole 60 g, upper 120 g.
///
/// The upper is a wall of convex slabs around the foot's cavity (one per edge of the sole's outline), 6 mm
/// thick (fabric, lining and padding: assumed), with a roof over the toe box from mid-foot forward: the
/// collar's rim is a wall a finger can reach over, as on the real shoe, which one solid hull would not
/// have.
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

/// A wooden-handled rubber stamp standing on its die: a 50 x 30 x 3 mm rubber die, a 50 x 30 x 17 mm beech
/// mount, a turned handle 24 mm across and 40 mm tall and a 30 mm knob on top, 85 mm tall in all. No
/// product was found: sizes assumed. 53 g: mount 20 g, handle 15 g, knob 11 g (beech at 800 kg/m^3,
/// Engineering ToolBox), die 7 g (rubber, CIBSE Guide A).
pub fn stamp() -> ObjectSpec {
    spec(
        "Stamp",
        Material::Wood,
        "wooden rubber stamp standing on its die: 5 x 3 x 2 cm block, 2.4 cm handle, 3 cm knob, 8.5 cm tall",
        vec![
            cuboid([0.0, 0.0, 0.0015], [0.05, 0.03, 0.003], Material::Rubber, 0.007),
            cuboid([0.0, 0.0, 0.0115], [0.05, 0.03, 0.017], Material::Wood, 0.020),
            cylinder([0.0, 0.0, 0.040], Axis::Z, 0.012, 0.040, Material::Wood, 0.015),
            ball([0.0, 0.0, 0.070], 0.015, Material::Wood, 0.011),
        ],
    )
}
