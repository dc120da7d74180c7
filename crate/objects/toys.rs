//! Toys and blocks: triangle block, wooden train, dragon, helicopter, icosahedron, toy egg, yellow boat.
//! Every size and mass is docs/objects.md's entry for the object: from a product or a standard where one
//! publishes it, otherwise assumed (each doc comment says which).

use super::build::*;
use super::{Material, ObjectSpec};

/// A wooden unit-block triangle (half of a square half-unit block cut along its diagonal) lying on its long
/// rectangular face: a prism along y whose cross-section in x-z is a right isosceles triangle.
///
/// Size from the unit block standard (unit 1-3/8 x 2-3/4 x 5-1/2 inches; "the standard 1 3/8 x 2 3/4 x
/// 5 1/2 unit block", blockplay.blogspot.com, 2005): the half unit is 2-3/4 x 2-3/4 x 1-3/8 inches, so the
/// triangle has 69.85 mm legs and is 34.9 mm thick; lying on its hypotenuse face it is 98.8 mm long and
/// 49.4 mm tall. (An earlier model used a smaller 6 x 4 x 3 cm guess.)
///
/// Its two roof faces slope at 45 degrees: fingers closing along x meet them where the slope's tangent
/// (1) exceeds the wood-on-pad friction, so the squeeze pushes the block up and out (the paper's "pinched
/// the block out of its grippers"). Fingers closing along y meet the two vertical triangular end faces,
/// 34.9 mm apart and parallel to the fingers: the flush grasp the robot learned, 3.3 mm inside the
/// gripper's 38.2 mm. Volume 0.5 x 6.985^2 x 3.4925 = 85.2 cm^3 of maple at 685 kg/m^3 (the middle of
/// 620-750, Engineering ToolBox, "Wood Species - Densities") = 58 g.
pub fn triangle_block() -> ObjectSpec {
    const INCH_M: f32 = 0.0254;
    let leg_m = 2.75 * INCH_M;
    let half_thickness_m = 1.375 * INCH_M / 2.0;
    let half_base_m = leg_m * std::f32::consts::FRAC_1_SQRT_2;
    let mut points = Vec::new();
    for y in [-half_thickness_m, half_thickness_m] {
        points.extend([[-half_base_m, y, 0.0], [half_base_m, y, 0.0], [0.0, y, half_base_m]]);
    }
    spec(
        "Triangle Block",
        Material::Wood,
        "wooden unit-block triangle lying on its 9.9 x 3.5 cm face, 4.9 cm tall, 45-degree roof faces, prism axis along y",
        vec![hull(points, Material::Wood, 0.058)],
    )
}

/// A wooden toy engine of the Thomas Wooden Railway kind on its wheels, facing +x: painted wood, metal
/// coupling magnets and axles, plastic wheels (ttte.fandom.com, "Wooden Railway"); such engines run 3 to
/// 6 in long (woodrio.com), and this one is 80 mm. Width and height are assumed: a body 30 mm wide (a
/// chassis, a boiler towards the front with its chimney, a cab at the back) and 46 mm tall, on plastic
/// wheels 16 mm across that stand 1.5 mm proud of each side (33 mm over the wheels), a magnet at each end.
/// 65 g: wood 47 g (650 kg/m^3, birch's middle, Engineering ToolBox; split between the blocks by their
/// size, assumed), wheels 6 g, axles 6 g, magnets 6 g (assumed). The pads' band reaches the wheels: 33 mm
/// across them, 5.2 mm of play.
pub fn wooden_train() -> ObjectSpec {
    const WHEEL_R_M: f32 = 0.008;
    const WHEEL_W_M: f32 = 0.004;
    const BODY_W_M: f32 = 0.030;
    const PROUD_M: f32 = 0.0015;
    const CHASSIS_FROM_Z_M: f32 = 0.006;
    const CHASSIS_TO_Z_M: f32 = 0.022;
    const TOP_M: f32 = 0.046;
    let wheel_y = BODY_W_M / 2.0 + PROUD_M - WHEEL_W_M / 2.0;
    let mut parts = Vec::new();
    for x in [-0.025, 0.025] {
        for y in [-wheel_y, wheel_y] {
            parts.push(cylinder([x, y, WHEEL_R_M], Axis::Y, WHEEL_R_M, WHEEL_W_M, Material::Plastic, 0.0015));
        }
        parts.push(cylinder([x, 0.0, WHEEL_R_M], Axis::Y, 0.0015, 2.0 * wheel_y, Material::Metal, 0.003));
    }
    let chassis_h = CHASSIS_TO_Z_M - CHASSIS_FROM_Z_M;
    parts.push(cuboid(
        [0.0, 0.0, CHASSIS_FROM_Z_M + chassis_h / 2.0],
        [0.080, BODY_W_M, chassis_h],
        Material::Wood,
        0.025,
    ));
    // The boiler, a cylinder along x on the chassis, and the cab behind it, up to the top.
    parts.push(cylinder([0.0125, 0.0, CHASSIS_TO_Z_M + 0.011], Axis::X, 0.011, 0.045, Material::Wood, 0.010));
    let cab_h = TOP_M - CHASSIS_TO_Z_M;
    parts.push(cuboid([-0.025, 0.0, CHASSIS_TO_Z_M + cab_h / 2.0], [0.030, BODY_W_M, cab_h], Material::Wood, 0.011));
    parts.push(cylinder([0.028, 0.0, 0.041], Axis::Z, 0.005, 0.010, Material::Wood, 0.001));
    // The coupling magnets, set into the chassis at each end.
    for x in [-0.0385, 0.0385] {
        parts.push(cylinder([x, 0.0, 0.014], Axis::X, 0.005, 0.003, Material::Metal, 0.003));
    }
    spec(
        "Wooden Train",
        Material::Wood,
        "wooden toy train engine on its wheels, facing +x, 8 x 3 cm (3.3 cm over the wheels), 4.6 cm tall",
        parts,
    )
}

/// A solid PVC dragon figurine standing on its four legs, facing +x, wings folded on its back.
///
/// No product was found: sizes assumed so that the body, not a thin part, barely fits, as the paper says:
/// a few mm under the opening and more than the Vaseline container's failing 3 mm. Torso an ellipsoid
/// 80 mm long, 33 mm wide and 30 mm tall (18..48 mm high); four legs 10 mm thick; neck and head rising to
/// 70 mm at +x (20 mm wide); the wings two 3 mm sails within the torso's width, up to 60 mm; a tail
/// tapering along the table to -x; 145 mm long, the origin at the torso's centre. 95 g of solid PVC at
/// 1380 kg/m^3 (polymerfacts.com): torso 57 g, head and neck 17 g, legs 8 g, tail 8 g, wings 5 g.
pub fn dragon() -> ObjectSpec {
    const TORSO_SEMI_M: [f32; 3] = [0.040, 0.0165, 0.015];
    const TORSO_Z_M: f32 = 0.033;
    let mut parts = vec![hull(
        ellipsoid_points([0.0, 0.0, TORSO_Z_M], TORSO_SEMI_M, f32::NEG_INFINITY, 7, 16),
        Material::Rubber,
        0.057,
    )];
    // Legs from the table into the torso's underside.
    for x in [-0.022, 0.022] {
        for y in [-0.010, 0.010] {
            parts.push(cylinder([x, y, 0.013], Axis::Z, 0.005, 0.026, Material::Rubber, 0.002));
        }
    }
    // Neck from the torso's front up to the head, 14 mm thick; the head 20 mm across, its top at 70 mm.
    let neck: Vec<[f32; 3]> =
        [ellipse_points(0.032, 0.0, 0.036, 0.007, 0.007, 12), ellipse_points(0.044, 0.0, 0.056, 0.007, 0.007, 12)]
            .concat();
    parts.push(hull(neck, Material::Rubber, 0.005));
    parts.push(hull(
        ellipsoid_points([0.048, 0.0, 0.060], [0.010, 0.010, 0.010], f32::NEG_INFINITY, 4, 12),
        Material::Rubber,
        0.012,
    ));
    // The tail: from the torso's back down to the table, tapering, its tip 87 mm behind the origin.
    let tail: Vec<[f32; 3]> = [
        yz_ellipse_points(-0.030, (0.0, 0.024), (0.008, 0.008), 12),
        yz_ellipse_points(-0.087, (0.0, 0.003), (0.003, 0.003), 12),
    ]
    .concat();
    parts.push(hull(tail, Material::Rubber, 0.008));
    // The folded wings: 3 mm sails along the back, their lower edges inside the torso, their outer faces
    // within its 33 mm.
    for y in [-0.012, 0.012] {
        parts.push(cuboid([-0.0025, y, 0.050], [0.035, 0.003, 0.020], Material::Rubber, 0.0025));
    }
    spec(
        "Dragon",
        Material::Rubber,
        "PVC dragon figurine on four legs facing +x, 14.5 cm long, 3.3 cm wide body, wings folded, 7 cm tall",
        parts,
    )
}

/// A mini indoor remote-controlled coaxial helicopter on two skids, nose towards +x.
///
/// Listings of such helicopters give 16 x 3 x 9.5 cm with a 150 mm rotor (GYROS 777-171), 20.5 x 4.3 x
/// 10 cm with 175 mm (6020i) and 13 x 2.5 x 6.2 cm with 110 mm (6025i) ("i Pilot" listings, dealmelody.com):
/// bodies 25 to 43 mm wide. The fuselage's 34 mm within that range is assumed, so that the body barely
/// fits as the paper says; the other sizes are assumed near the 777-171's. Fuselage (canopy with battery,
/// board and motors) an ellipsoid 90 mm long, 34 mm wide and 40 mm tall, its bottom 14 mm above the table;
/// two 3 mm skids 90 mm long, 36 mm apart, on struts; a 6 mm tail boom running 85 mm to -x at 40 mm height
/// with a 10 x 20 mm fin at its end (its last 25 mm outside the scan); a 4 mm rotor shaft up to 80 mm; two
/// 150 x 14 x 2 mm blades (the 777-171's rotor), the lower at 64 mm along y, the upper at 76 mm along x.
/// The listings' weights include the package and transmitter: 40 g is assumed, fuselage 30 g, blades
/// 4 g, boom and fin 3 g, skids 2 g, shaft 1 g. Origin under the shaft, at the fuselage's centre.
pub fn helicopter() -> ObjectSpec {
    const FUSELAGE_SEMI_M: [f32; 3] = [0.045, 0.017, 0.020];
    const FUSELAGE_Z_M: f32 = 0.034;
    const SKID_Y_M: f32 = 0.018;
    const SKID_R_M: f32 = 0.0015;
    const BOOM_Z_M: f32 = 0.040;
    const BOOM_END_X_M: f32 = -0.130;
    let mut parts = vec![hull(
        ellipsoid_points([0.0, 0.0, FUSELAGE_Z_M], FUSELAGE_SEMI_M, f32::NEG_INFINITY, 7, 16),
        Material::Plastic,
        0.030,
    )];
    for s in [-1.0f32, 1.0] {
        parts.push(cylinder([0.0, s * SKID_Y_M, SKID_R_M], Axis::X, SKID_R_M, 0.090, Material::Plastic, 0.0006));
        // Two struts each side, from the skid up and in to the fuselage's underside.
        for x in [-0.025, 0.025] {
            let mut strut = Vec::new();
            for (y, z) in [(SKID_Y_M, 2.0 * SKID_R_M), (0.010, 0.023)] {
                for (dx, dy) in [(-0.0015, -0.0015), (-0.0015, 0.0015), (0.0015, -0.0015), (0.0015, 0.0015)] {
                    strut.push([x + dx, s * y + dy, z]);
                }
            }
            parts.push(hull(strut, Material::Plastic, 0.0002));
        }
    }
    let boom_from = -0.040;
    parts.push(cuboid(
        [(boom_from + BOOM_END_X_M) / 2.0, 0.0, BOOM_Z_M],
        [boom_from - BOOM_END_X_M, 0.006, 0.006],
        Material::Plastic,
        0.0025,
    ));
    parts.push(cuboid([BOOM_END_X_M + 0.005, 0.0, BOOM_Z_M + 0.010], [0.010, 0.002, 0.020], Material::Plastic, 0.0005));
    parts.push(cylinder([0.0, 0.0, 0.067], Axis::Z, 0.002, 0.026, Material::Plastic, 0.001));
    parts.push(cuboid([0.0, 0.0, 0.064], [0.014, 0.150, 0.002], Material::Plastic, 0.002));
    parts.push(cuboid([0.0, 0.0, 0.076], [0.150, 0.014, 0.002], Material::Plastic, 0.002));
    spec(
        "Helicopter",
        Material::Plastic,
        "mini RC coaxial helicopter on skids, nose +x: 9 x 3.4 cm fuselage, tail boom to -x, two 15 cm blades, 8 cm tall",
        parts,
    )
}

/// A 20-sided die, a regular icosahedron resting on a face. Dice makers list standard 16 mm, large 22 mm
/// and 33 mm dice (darkelfdice.com, "D20 Dice"; victorydice.com); the 33 mm die is taken, read as its
/// largest extent (vertex to vertex; assumed: read between faces, it would leave at most 2.8 mm of play,
/// less than the Vaseline container's failing 3 mm): 17.35 mm edges, 26.2 mm tall on a face. 13.4 g:
/// 11.4 cm^3 of acrylic resin at 1180 kg/m^3 (polymerfacts.com). No face is vertical in this pose; its
/// horizontal width runs from 28.1 to 32.4 mm with the closing direction.
pub fn icosahedron() -> ObjectSpec {
    let phi = (1.0 + 5f32.sqrt()) / 2.0;
    let mut v: Vec<[f32; 3]> = Vec::new();
    for a in [-1.0f32, 1.0] {
        for b in [-phi, phi] {
            v.extend([[0.0, a, b], [a, b, 0.0], [b, 0.0, a]]);
        }
    }
    // The face (0, 1, phi), (0, -1, phi), (phi, 0, 1) has normal along (phi^2... ) = its centroid: turn the
    // centroid direction onto -z so the face rests on the table.
    let f = [[0.0, 1.0, phi], [0.0, -1.0, phi], [phi, 0.0, 1.0]];
    let c = [(f[0][0] + f[1][0] + f[2][0]) / 3.0, 0.0, (f[0][2] + f[1][2] + f[2][2]) / 3.0];
    let n = (c[0] * c[0] + c[2] * c[2]).sqrt();
    let (nx, nz) = (c[0] / n, c[2] / n);
    // Rotate in the x-z plane by the angle that takes (nx, nz) to (0, -1).
    let angle = -std::f32::consts::FRAC_PI_2 - libm::atan2f(nz, nx);
    let (s, co) = libm::sincosf(angle);
    let scale = 0.01735 / 2.0; // edge length 2 in these coordinates
    let turned: Vec<[f32; 3]> =
        v.iter().map(|[x, y, z]| [scale * (co * x - s * z), scale * y, scale * (s * x + co * z)]).collect();
    let floor = turned.iter().map(|p| p[2]).fold(f32::INFINITY, f32::min);
    let points = turned.into_iter().map(|[x, y, z]| [x, y, z - floor]).collect();
    spec(
        "Icosahedron",
        Material::Plastic,
        "33 mm acrylic 20-sided die (17.35 mm edges) resting on a face, 2.6 cm tall",
        vec![hull(points, Material::Plastic, 0.0134)],
    )
}

/// A plastic toy egg lying on its side along x: a hollow shell, an ellipsoid 44 x 30 x 30 mm, 1.2 mm
/// thick (assumed), flattened 1 mm where it rests (its moulding seam), so it does not roll away on its own.
///
/// Plastic eggs sold for decorating are a hen's egg's size, 2.44 x 1.65 in (62 x 42 mm; wattagnet.com),
/// whose 42 mm waist does not fit the 38.2 mm opening, and whose ends offer only sloping sides: an egg of
/// that size could not have been picked 8 times in 10 at the prior's grasp. The paper's egg is assumed
/// smaller, the same shape scaled to a 30 mm waist. 4 g: the shell's 37 cm^2 at 1.2 mm of polypropylene
/// (polymerfacts.com), nothing inside (assumed).
pub fn toy_egg() -> ObjectSpec {
    const SEMI_M: [f32; 3] = [0.022, 0.015, 0.015];
    const FLAT_M: f32 = 0.001;
    let mut points = ellipsoid_points([0.0, 0.0, SEMI_M[2] - FLAT_M], SEMI_M, 0.0, 7, 16);
    // The rings below the flat were lifted onto it; keep only its outline (the pole is inside it).
    points.retain(|p| p[2] > 0.0 || (p[0].abs() > 0.0 || p[1].abs() > 0.0));
    spec(
        "Toy Egg",
        Material::Plastic,
        "plastic toy egg lying on its side along x, 4.4 x 3 x 2.9 cm",
        vec![hull(points, Material::Plastic, 0.004)],
    )
}

/// A yellow plastic bath boat, bow towards +x: a closed hull 120 mm long, 50 mm wide and 25 mm deep,
/// square-sided, its bow pointed over the front 30 mm, and a 30 x 30 x 25 mm wheelhouse on the deck at
/// x = -30..0; 50 mm tall in all. No product was found: sizes assumed; held 9 times in 10 by the paper's
/// robot, it must have a part with clear play, hence the narrow wheelhouse. 33 g from a 1.5 mm HDPE shell
/// (polymerfacts.com): hull 27 g, wheelhouse 6 g. Fingers sent 40 mm below the wheelhouse's top stop on the
/// deck and close on its 25 mm.
pub fn yellow_boat() -> ObjectSpec {
    const HALF_LEN_M: f32 = 0.060;
    const HALF_W_M: f32 = 0.025;
    const BOW_M: f32 = 0.030;
    const DEPTH_M: f32 = 0.025;
    let mut hull_points = Vec::new();
    for z in [0.0, DEPTH_M] {
        hull_points.extend([
            [-HALF_LEN_M, -HALF_W_M, z],
            [-HALF_LEN_M, HALF_W_M, z],
            [HALF_LEN_M - BOW_M, -HALF_W_M, z],
            [HALF_LEN_M - BOW_M, HALF_W_M, z],
            [HALF_LEN_M, 0.0, z],
        ]);
    }
    spec(
        "Yellow Boat",
        Material::Plastic,
        "yellow plastic bath boat, bow +x, 12 x 5 cm hull 2.5 cm deep, 3 x 3 cm wheelhouse, 5 cm tall",
        vec![
            hull(hull_points, Material::Plastic, 0.027),
            cuboid([-0.015, 0.0, DEPTH_M + 0.0125], [0.030, 0.030, 0.025], Material::Plastic, 0.006),
        ],
    )
}
