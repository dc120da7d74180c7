//! Kitchen objects: bowls, spoon, salt shakers, bottle top, garlic press, pitchers, mug, sippy cup,
//! vanilla.
//!
//! Containers are modelled hollow (a ring of wall slabs around a bottom disc) where the robot could put a
//! finger inside; closed ones (lidded, upside down) are solid. Every size and mass is docs/objects.md's
//! entry for the object: from a product where one publishes it, otherwise assumed (each doc comment says
//! which).

use super::build::*;
use super::{Material, ObjectSpec, Part};

/// Points of a spherical cap (a dome) on the horizontal plane `z0_m`, centred on `(cx, cy)`: the part of a
/// sphere of radius `sphere_m` above the plane, whose base has radius `base_m` (< `sphere_m`).
fn dome_points((cx, cy): (f32, f32), z0_m: f32, base_m: f32, sphere_m: f32) -> Vec<[f32; 3]> {
    // The sphere's centre lies below the base plane.
    let below_m = (sphere_m * sphere_m - base_m * base_m).sqrt();
    let base_elevation = libm::asinf(below_m / sphere_m);
    let rings = 6;
    let mut points = vec![[cx, cy, z0_m + sphere_m - below_m]];
    for i in 0..rings {
        let elevation = base_elevation + (std::f32::consts::FRAC_PI_2 - base_elevation) * i as f32 / rings as f32;
        let r = sphere_m * libm::cosf(elevation);
        let z = z0_m + sphere_m * libm::sinf(elevation) - below_m;
        points.extend(ellipse_points(cx, cy, z, r, r, 24));
    }
    points
}

/// A flat, round bottom disc of a container.
fn bottom_disc((cx, cy): (f32, f32), radius_m: f32, thickness_m: f32, material: Material, mass_kg: f32) -> Part {
    cylinder([cx, cy, thickness_m / 2.0], Axis::Z, radius_m, thickness_m, material, mass_kg)
}

/// An OXO Good Grips Soft-Handled Garlic Press lying on its back with its handles closed, along x: hinge,
/// chamber and plunger head at -x, the two handles one over the other towards +x, 190 mm in all.
///
/// OXO's press is "sturdy, die-cast zinc construction and a large capacity garlic chamber" with soft,
/// non-slip handles over the metal (OXO's description, as quoted in 2008 and in a listing of the press's
/// features). No dimensions or mass were found: the geometry is assumed from the kind and the mass
/// derived from it with zinc's 7130 kg/m^3 (Lust, "Engineering Guide CDA3000", Table 7.23):
/// - hinge: lugs and pin, 12 x 30 x 40 mm at x = -95..-83 (cast, half solid), 51 g;
/// - chamber: a 40 x 34 x 28 mm box at x = -83..-43 with 2.5 mm walls and its perforated floor on the
///   table, 87 g; inside it the 30 x 24 x 6 mm plunger, 31 g; over it the upper handle's head, a
///   40 x 34 x 10 mm plate (half solid), 48 g;
/// - two handles from x = -43 to +95, closed with a 4 mm gap between them: each an elliptical section
///   24 mm wide and 14 mm tall (a 2 mm zinc channel under a 2 mm soft cover), 74 g (63 g of zinc, 11 g of
///   cover at 900 kg/m^3, assumed), the lower 0..14 mm high, the upper 18..32 mm.
///
/// 365 g, 217 g of it at the chamber end: the centre of mass lies at x = -31 mm, where the handles meet
/// the chamber, not on the handles. The handles' surface is the soft cover (rubber-like); the rest is
/// zinc. The closed handles, 24 mm across, fit the opening with 14.2 mm of play; the chamber, 34 mm, with
/// 4.2 mm.
pub fn garlic_press() -> ObjectSpec {
    const CHAMBER_FROM_X_M: f32 = -0.083;
    const CHAMBER_TO_X_M: f32 = -0.043;
    const HANDLE_TO_X_M: f32 = 0.095;
    let chamber_x = (CHAMBER_FROM_X_M + CHAMBER_TO_X_M) / 2.0;
    let chamber_len = CHAMBER_TO_X_M - CHAMBER_FROM_X_M;
    // A handle: the hull of its elliptical end sections (one point of each at the bottom, a flat edge).
    let handle = |z_centre_m: f32| {
        let section = |x: f32| yz_ellipse_points(x, (0.0, z_centre_m), (0.012, 0.007), 16);
        hull([section(CHAMBER_TO_X_M), section(HANDLE_TO_X_M)].concat(), Material::Rubber, 0.074)
    };
    spec(
        "Garlic Press",
        Material::Metal,
        "zinc garlic press lying on its back along x, 19 cm: hinge and 4 x 3.4 cm chamber at -x, closed 2.4 cm handles towards +x",
        vec![
            cuboid([-0.089, 0.0, 0.020], [0.012, 0.030, 0.040], Material::Metal, 0.051),
            cuboid([chamber_x, 0.0, 0.014], [chamber_len, 0.034, 0.028], Material::Metal, 0.087),
            // The plunger inside the chamber, under the head; the chamber's box hides it.
            cuboid([chamber_x, 0.0, 0.025], [0.030, 0.024, 0.006], Material::Metal, 0.031),
            cuboid([chamber_x, 0.0, 0.033], [chamber_len, 0.034, 0.010], Material::Metal, 0.048),
            handle(0.007),
            handle(0.025),
        ],
    )
}

/// A round salt shaker: a squat body 100 mm across and 30 mm tall with a plastic dome on top (a cap of a
/// 60 mm-radius sphere, 27 mm tall), and a flat 40 x 12 x 40 mm handle at +x. No product was found: sizes
/// assumed. 135 g (assumed): a 35 g shaker with 100 g of salt in the body.
///
/// The dome is narrower than the 38.2 mm opening only in its top 3 mm: fingers sent 40 mm below its top
/// land on its flanks, which lean too far from vertical for any pad's friction to hold them (the paper's
/// infeasible dome). Below the dome the body is 100 mm wide. The handle is a flat 12 mm thick plate with
/// parallel faces: the grasp that works.
pub fn round_salt_shaker() -> ObjectSpec {
    let body_x = -0.018;
    let body_r = 0.05;
    let body_h = 0.03;
    spec(
        "Round Salt Shaker",
        Material::Plastic,
        "round plastic salt shaker, 10 cm wide: 3 cm body, 2.7 cm dome on top, flat 4 x 1.2 x 4 cm handle at +x",
        vec![
            cylinder([body_x, 0.0, body_h / 2.0], Axis::Z, body_r, body_h, Material::Plastic, 0.105),
            hull(dome_points((body_x, 0.0), body_h, body_r, 0.06), Material::Plastic, 0.015),
            cuboid([body_x + 0.066, 0.0, 0.025], [0.04, 0.012, 0.04], Material::Plastic, 0.015),
        ],
    )
}

/// A clear plastic pitcher: a transparent, slightly flaring round body, hollow and open at the top, with an
/// opaque (coloured) handle at +x.
///
/// Body 92 mm across at the bottom, 96 mm at the rim, 150 mm tall, 3 mm walls; the handle a vertical
/// 12 x 20 mm bar joined at two heights. No product was found with dimensions: sizes assumed. 177 g from
/// the shape and clear polystyrene's density (polymerfacts.com): wall 138 g, bottom 19 g, handle 20 g.
/// The IR sensor sees through the body and its bottom and only reads the handle, so the prior knows
/// little about it.
pub fn clear_pitcher() -> ObjectSpec {
    let c = (-0.012, 0.0);
    let mut parts: Vec<Part> = round_wall(c, 0.0, 0.15, 0.046, 0.048, 0.003, 16, Material::Plastic, 0.138)
        .into_iter()
        .map(transparent)
        .collect();
    parts.push(transparent(bottom_disc(c, 0.044, 0.003, Material::Plastic, 0.019)));
    // The handle: a vertical bar 2.4 cm outside the rim, joined to the body at the top and the bottom.
    let bar_x = c.0 + 0.066;
    parts.push(cuboid([bar_x, 0.0, 0.08], [0.012, 0.02, 0.10], Material::Plastic, 0.012));
    for z in [0.036, 0.124] {
        parts.push(cuboid([c.0 + 0.057, 0.0, z], [0.024, 0.02, 0.012], Material::Plastic, 0.004));
    }
    spec(
        "Clear Pitcher",
        Material::Plastic,
        "clear plastic pitcher, 9.6 cm wide and 15 cm tall, hollow, transparent body, opaque handle at +x",
        parts,
    )
}

/// A loop handle on the +x side of a round body centred at `body_x`, outer radius `body_r_m`: a vertical
/// bar `reach_m` beyond the body, joined to it by two arms at `z_low_m` and `z_high_m` (bar centres).
/// `thick_m` is the bar's and arms' square section.
#[expect(
    clippy::too_many_arguments,
    reason = "the handle's measurements, material and mass, each named at the call; a struct would only rename them"
)]
fn loop_handle(
    body_x: f32,
    body_r_m: f32,
    z_low_m: f32,
    z_high_m: f32,
    reach_m: f32,
    thick_m: f32,
    material: Material,
    mass_kg: f32,
) -> Vec<Part> {
    let bar_x = body_x + body_r_m + reach_m - thick_m / 2.0;
    // The arms reach 4 mm into the wall so the handle is one with the body.
    let arm_from = body_x + body_r_m - 0.004;
    let arm_len = bar_x - arm_from;
    let bar_len = z_high_m - z_low_m + thick_m;
    let arm_mass = mass_kg * arm_len / (2.0 * arm_len + bar_len);
    vec![
        cuboid(
            [bar_x, 0.0, (z_low_m + z_high_m) / 2.0],
            [thick_m, thick_m, bar_len],
            material,
            mass_kg - 2.0 * arm_mass,
        ),
        cuboid([arm_from + arm_len / 2.0, 0.0, z_low_m], [arm_len, thick_m, thick_m], material, arm_mass),
        cuboid([arm_from + arm_len / 2.0, 0.0, z_high_m], [arm_len, thick_m, thick_m], material, arm_mass),
    ]
}

/// A red plastic cereal bowl for one: a wall flaring from a 70 mm foot to a 140 mm rim over 60 mm, 3 mm
/// thick, and a 3 mm bottom. No product was found with dimensions: sizes assumed (small enough for the
/// 21 cm scan). 72 g from the shape and polypropylene's density (polymerfacts.com): wall 62 g, bottom
/// 10 g. The rim is the grasp (one finger inside): the bowl is wider than the gripper.
pub fn red_bowl() -> ObjectSpec {
    let mut parts = round_wall((0.0, 0.0), 0.0, 0.06, 0.035, 0.07, 0.003, 16, Material::Plastic, 0.062);
    parts.push(bottom_disc((0.0, 0.0), 0.034, 0.003, Material::Plastic, 0.010));
    spec("Red Bowl", Material::Plastic, "red plastic bowl, 14 cm rim, 7 cm foot, 6 cm deep, hollow", parts)
}

/// A 200 mm beech spoon lying flat along x, bowl at -x: a 60 x 44 mm oval bowl 14 mm tall and a round
/// 12 mm handle resting on the table. No product was found with dimensions: sizes assumed. 38 g (bowl
/// 18 g, handle 20 g) from beech's density (Engineering ToolBox), the bowl hollowed.
pub fn wooden_spoon() -> ObjectSpec {
    let mut bowl = ellipse_points(-0.07, 0.0, 0.0, 0.026, 0.018, 16);
    bowl.extend(ellipse_points(-0.07, 0.0, 0.014, 0.03, 0.022, 16));
    spec(
        "Wooden Spoon",
        Material::Wood,
        "20 cm wooden spoon lying flat along x, 6 x 4.4 cm bowl at -x, 1.2 cm handle",
        vec![
            hull(bowl, Material::Wood, 0.018),
            capsule([0.03, 0.0, 0.006], Axis::X, 0.006, 0.128, Material::Wood, 0.020),
        ],
    )
}

/// A blue plastic salt shaker standing upright, half full: a cylinder 42 mm across and 78 mm tall with a
/// 1.5 mm wall, and a perforated screw cap 30 mm across and 18 mm tall, narrower than the body as on the
/// common restaurant shaker; 96 mm in all. No product was found: sizes assumed. 74 g: body 15 g, cap 5 g
/// (polypropylene), salt 54 g (half full at a bulk density of 1.2 g/cm^3, assumed), all of the salt in
/// the lower half, 1.5 to 39.5 mm high. The cap, 30 mm, is what fits the opening: fingers sent 40 mm
/// below its top stop on the body's shoulder and close on the cap.
pub fn blue_salt_shaker() -> ObjectSpec {
    const BODY_R_M: f32 = 0.021;
    const BODY_H_M: f32 = 0.078;
    const WALL_M: f32 = 0.0015;
    const CAP_H_M: f32 = 0.018;
    const SALT_TOP_M: f32 = 0.0395;
    let salt_h = SALT_TOP_M - WALL_M;
    spec(
        "Blue Salt Shaker",
        Material::Plastic,
        "blue plastic salt shaker standing upright, 4.2 cm across, 9.6 cm tall with its 3 cm cap",
        vec![
            cylinder([0.0, 0.0, BODY_H_M / 2.0], Axis::Z, BODY_R_M, BODY_H_M, Material::Plastic, 0.015),
            cylinder([0.0, 0.0, BODY_H_M + CAP_H_M / 2.0], Axis::Z, 0.015, CAP_H_M, Material::Plastic, 0.005),
            // The salt: inside the body's solid shape, a part of its own so that its mass sits low.
            cylinder([0.0, 0.0, WALL_M + salt_h / 2.0], Axis::Z, BODY_R_M - WALL_M, salt_h, Material::Plastic, 0.054),
        ],
    )
}

/// The 28 mm screw cap of a soft-drink bottle (the ISBT PCO 1881 neck) standing on its open rim: 30 mm
/// across and 15 mm tall, 2.40 g of HDPE. The mass and material are Bericap's one-piece cap for the
/// PCO 1881 neck (packaginginsights.com, 2006); the outside diameter and height are assumed from the
/// neck's 27.4 mm thread and 17 mm finish (penanieto.com; kingfisherbeerusa.com), less its support ring.
/// The whole cap fits the opening with 8.2 mm of play.
pub fn bottle_top() -> ObjectSpec {
    spec(
        "Bottle Top",
        Material::Plastic,
        "28 mm soft-drink bottle cap standing on its rim, 3 cm across and 1.5 cm tall",
        vec![cylinder([0.0, 0.0, 0.0075], Axis::Z, 0.015, 0.015, Material::Plastic, 0.0024)],
    )
}

/// The Gyro Bowl (Löopa), a toddler's spill-proof snack bowl: an inner bowl mounted in concentric rings
/// that keep it upright, large handles on the outer ring, BPA-free plastic (safaridad.com, 2010;
/// 8bitdad.com, 2011; "so big", aol.com, 2011). No dimensions were found: sizes assumed. A 120 mm outer
/// shell 70 mm tall with 3 mm walls and a bottom, hollow; a 90 mm inner bowl 40 mm deep held level by two
/// pivot arms along y (rigid here; the rings turn freely on the real toy); two flat 24 x 50 x 6 mm handles
/// on the x sides at the rim. 140 g (assumed) of polypropylene.
pub fn gyro_bowl() -> ObjectSpec {
    let mut parts = round_wall((0.0, 0.0), 0.0, 0.07, 0.055, 0.06, 0.003, 16, Material::Plastic, 0.060);
    parts.push(bottom_disc((0.0, 0.0), 0.054, 0.003, Material::Plastic, 0.015));
    parts.extend(round_wall((0.0, 0.0), 0.025, 0.04, 0.035, 0.045, 0.003, 12, Material::Plastic, 0.035));
    parts.push(cylinder([0.0, 0.0, 0.0265], Axis::Z, 0.034, 0.003, Material::Plastic, 0.008));
    // The gimbal pivots: two arms from the shell's rim to the inner bowl's rim, along y.
    for y in [-0.051, 0.051] {
        parts.push(cuboid([0.0, y, 0.063], [0.008, 0.018, 0.008], Material::Plastic, 0.003));
    }
    for x in [-0.07, 0.07] {
        parts.push(cuboid([x, 0.0, 0.064], [0.024, 0.05, 0.006], Material::Plastic, 0.008));
    }
    spec(
        "Gyro Bowl",
        Material::Plastic,
        "spill-proof gyro bowl: 12 cm shell 7 cm tall with handles on both x sides, 9 cm inner bowl on gimbals",
        parts,
    )
}

/// A 350 ml stainless steel milk jug: 76 mm across, 95 mm tall, 0.8 mm walls (modelled 2 mm) and a bottom,
/// with a loop handle of 8 mm bar reaching 30 mm out at +x. No product was found with dimensions: sizes
/// assumed. 190 g, which the real 0.8 mm wall gives at steel's 7800 kg/m^3 (CIBSE Guide A): wall 141 g,
/// bottom 27 g, handle 23 g. The rim (one finger inside) and the handle's bar fit the opening.
pub fn metal_pitcher() -> ObjectSpec {
    let c = (-0.012, 0.0);
    let mut parts = round_wall(c, 0.0, 0.095, 0.038, 0.036, 0.002, 16, Material::Metal, 0.141);
    parts.push(bottom_disc(c, 0.036, 0.002, Material::Metal, 0.027));
    parts.extend(loop_handle(c.0, 0.037, 0.02, 0.08, 0.03, 0.008, Material::Metal, 0.023));
    spec(
        "Metal Pitcher",
        Material::Metal,
        "stainless steel milk pitcher, 7.6 cm across, 9.5 cm tall, hollow, handle at +x",
        parts,
    )
}

/// An 11 oz glossy ceramic mug: 3.35 in (85.1 mm) across and 3.85 in (97.8 mm) tall with a C-shaped handle
/// (trend24.odoo.com, "Black Glossy Mug"); the 4 mm wall, 6 mm bottom and the handle's 12 mm bar reaching
/// 28 mm out at +x are assumed (the page gives none), as are the handle's joints, 25 and 80 mm high.
/// 344 g from glazed ceramic at 2500 kg/m^3 (CIBSE Guide A): wall 249 g, bottom 70 g, handle 25 g. The
/// body is wider than the opening; the rim (one finger inside) and the handle fit.
pub fn mug() -> ObjectSpec {
    const BODY_R_M: f32 = 0.0851 / 2.0;
    const WALL_M: f32 = 0.004;
    let c = (-0.012, 0.0);
    let mut parts = round_wall(c, 0.0, 0.0978, BODY_R_M, BODY_R_M, WALL_M, 16, Material::Ceramic, 0.249);
    // The bottom reaches 1 mm into the wall, so the two are one.
    parts.push(bottom_disc(c, BODY_R_M - WALL_M + 0.001, 0.006, Material::Ceramic, 0.070));
    parts.extend(loop_handle(c.0, BODY_R_M, 0.025, 0.08, 0.028, 0.012, Material::Ceramic, 0.025));
    spec("Mug", Material::Ceramic, "11 oz ceramic mug, 8.5 cm across, 9.8 cm tall, hollow, handle at +x", parts)
}

/// A toddler's sippy cup with its lid on: a body 74 mm across and 100 mm tall, a domed lid with a spout at
/// +x (125 mm at its top), and two flat 12 x 34 x 40 mm handles on the y sides. Closed, so solid here. No
/// product was found with dimensions: sizes assumed. 110 g (assumed, empty) of polypropylene.
pub fn sippy_cup() -> ObjectSpec {
    let mut parts = vec![
        cylinder([0.0, 0.0, 0.05], Axis::Z, 0.037, 0.10, Material::Plastic, 0.075),
        hull(dome_points((0.0, 0.0), 0.10, 0.037, 0.06), Material::Plastic, 0.012),
    ];
    // The spout: a flattened nozzle rising from the lid's +x side.
    parts.push(hull(
        [ellipse_points(0.016, 0.0, 0.105, 0.01, 0.015, 12), ellipse_points(0.022, 0.0, 0.125, 0.005, 0.012, 12)]
            .concat(),
        Material::Plastic,
        0.005,
    ));
    for y in [-0.052, 0.052] {
        parts.push(cuboid([0.0, y, 0.06], [0.012, 0.034, 0.04], Material::Plastic, 0.009));
    }
    spec(
        "Sippy Cup",
        Material::Plastic,
        "lidded sippy cup, 7.4 cm body 10 cm tall, spout at +x, handles on both y sides",
        parts,
    )
}

/// A 2 fl oz (59 ml) bottle of McCormick pure vanilla extract standing upright: dark glass, a red
/// polypropylene cap that holds about half a teaspoon (thetakeout.com); pure extract is at least 35 %
/// ethanol (greenvillageorganics.com, quoting the FDA).
///
/// The bottle's size is assumed from its content: 59 ml plus headspace in a 34 mm bore, a body 40 mm across
/// to 70 mm, a shoulder to 82 mm, a 22 mm neck to 88 mm; the cap's from its half teaspoon (2.5 ml: a 20 mm
/// bore 8 mm deep), 24 mm across and 18 mm tall; 106 mm in all. 147 g: glass 88 g (3 mm walls at
/// 2500 kg/m^3, CIBSE Guide A: body 75 g, shoulder 10 g, neck 3 g), extract 56 g (59 ml at 950 kg/m^3,
/// assumed for 35 % ethanol) filling the body to 69 mm, cap 3 g. The very dark glass and what is inside
/// it return no IR reading; the cap does. The cap fits the opening with 14.2 mm of play; fingers sent
/// 40 mm below its top stop on the shoulder.
pub fn vanilla() -> ObjectSpec {
    const BODY_R_M: f32 = 0.020;
    const BODY_H_M: f32 = 0.070;
    const SHOULDER_TOP_M: f32 = 0.082;
    const NECK_R_M: f32 = 0.011;
    const NECK_TOP_M: f32 = 0.088;
    const CAP_H_M: f32 = 0.018;
    const GLASS_M: f32 = 0.003;
    const EXTRACT_TOP_M: f32 = 0.069;
    let mut shoulder = ellipse_points(0.0, 0.0, BODY_H_M, BODY_R_M, BODY_R_M, 16);
    shoulder.extend(ellipse_points(0.0, 0.0, SHOULDER_TOP_M, NECK_R_M, NECK_R_M, 16));
    let neck_h = NECK_TOP_M - SHOULDER_TOP_M;
    let extract_h = EXTRACT_TOP_M - GLASS_M;
    spec(
        "Vanilla",
        Material::Glass,
        "2 fl oz vanilla extract bottle standing upright: 4 cm dark glass body, 2.4 cm red cap, 10.6 cm tall",
        vec![
            transparent(cylinder([0.0, 0.0, BODY_H_M / 2.0], Axis::Z, BODY_R_M, BODY_H_M, Material::Glass, 0.075)),
            transparent(hull(shoulder, Material::Glass, 0.010)),
            transparent(cylinder(
                [0.0, 0.0, SHOULDER_TOP_M + neck_h / 2.0],
                Axis::Z,
                NECK_R_M,
                neck_h,
                Material::Glass,
                0.003,
            )),
            // The extract, inside the body's solid shape: a part of its own so that its mass sits where
            // the liquid is.
            transparent(cylinder(
                [0.0, 0.0, GLASS_M + extract_h / 2.0],
                Axis::Z,
                BODY_R_M - GLASS_M,
                extract_h,
                Material::Glass,
                0.056,
            )),
            cylinder([0.0, 0.0, NECK_TOP_M + CAP_H_M / 2.0], Axis::Z, 0.012, CAP_H_M, Material::Plastic, 0.003),
        ],
    )
}
