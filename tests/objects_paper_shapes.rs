//! The geometry behind the behaviours the paper names (Section 4.3): these are what the gripper's
//! physics acts on, so they are checked here; the outcomes themselves are the trial tests'.

use grasp_bandit::objects::{by_id, Material, PartShape};
use wasm_bindgen_test::wasm_bindgen_test;

use grasp_bandit::scene::GripperSpec;

/// The ruler is docs/objects.md's product: the standard 12-inch ruler's length and 1-inch width, a maker's
/// 1/4-inch hard-maple section, 34 g (maple's density), lying flat along x, centred, its ends beyond the
/// 21 cm scan; the grid's farthest grasps are 70 mm from its centre and 82 mm from its ends.
#[wasm_bindgen_test(unsupported = test)]
fn ruler_is_a_twelve_inch_maple_ruler_lying_flat() {
    let ruler = by_id("ruler").unwrap();
    let [x, y, z] = ruler.size_m();
    const INCH_M: f32 = 0.0254;
    assert!((x - 12.0 * INCH_M).abs() < 1e-4 && (y - INCH_M).abs() < 1e-4 && (z - 0.25 * INCH_M).abs() < 1e-4);
    assert!((ruler.mass_kg() - 0.034).abs() < 1e-6, "{} kg", ruler.mass_kg());
    assert_eq!(ruler.material, Material::Wood);
    assert!(ruler.parts.iter().all(|p| p.material == Material::Wood && !p.transparent));
    let (lo, hi) = ruler.aabb_m();
    assert!((lo[0] + hi[0]).abs() < 1e-6 && lo[2].abs() < 1e-6);
    // Beyond the scan (+-10.5 cm) at both ends; the grid's last inner cell (7 cm) 82.4 mm from the end.
    assert!(lo[0] < -0.105 && hi[0] > 0.105);
    assert!((hi[0] - 0.07 - 0.0824).abs() < 1e-4);
}

#[wasm_bindgen_test(unsupported = test)]
fn triangle_block_has_two_sloped_and_two_parallel_vertical_faces() {
    let block = by_id("triangle-block").unwrap();
    let PartShape::ConvexHull { points_m } = &block.parts[0].shape else { panic!("a prism hull") };
    // The end faces: all points at y = +-1-3/8 / 2 inch (the unit block's thickness), parallel, 34.9 mm
    // apart: inside the gripper's widest opening, so fingers closing along y can hold them.
    let half_thickness_m = 1.375 * 0.0254 / 2.0;
    assert!(points_m.iter().all(|p| (p[1].abs() - half_thickness_m).abs() < 1e-6));
    assert!(2.0 * half_thickness_m < GripperSpec::default().max_opening_m);
    // The roof: from the base corners (z = 0) to the ridge: 45 degrees, whose tangent 1 is beyond the
    // wood-on-pad friction, so a squeeze along x pushes the block out.
    let ridge = points_m.iter().map(|p| p[2]).fold(0.0, f32::max);
    let half_base = points_m.iter().map(|p| p[0].abs()).fold(0.0, f32::max);
    assert!((ridge / half_base - 1.0).abs() < 1e-6);
    assert!(ridge / half_base > block.parts[0].friction);
    assert!(ridge / half_base > block.parts[0].material.rubber_pad_friction());
}

#[wasm_bindgen_test(unsupported = test)]
fn round_salt_shaker_dome_is_too_wide_and_its_handle_is_not() {
    let shaker = by_id("round-salt-shaker").unwrap();
    let widths: Vec<f32> = shaker
        .parts
        .iter()
        .map(|p| {
            let (lo, hi) = p.aabb_m();
            (hi[1] - lo[1]).min(hi[0] - lo[0])
        })
        .collect();
    // Body and dome are wider than the gripper opens; the handle is a 1.2 cm tab.
    let opening_m = GripperSpec::default().max_opening_m;
    assert!(widths[0] > opening_m && widths[1] > opening_m, "{widths:?}");
    assert!(widths[2] < 0.02, "{widths:?}");
}

/// The garlic press is docs/objects.md's: die-cast zinc, 365 g, the heaviest for its size, its mass at the
/// chamber end (hinge, chamber, plunger and head: 217 g), the centre of mass at x = -31 mm where the
/// handles meet the chamber, not along the handles; the handles rounded (elliptical sections) under a
/// soft, rubber-like cover.
#[wasm_bindgen_test(unsupported = test)]
fn garlic_press_is_heavy_zinc_with_its_mass_at_the_chamber() {
    let press = by_id("garlic-press").unwrap();
    assert!((press.mass_kg() - 0.365).abs() < 1e-5, "{} kg", press.mass_kg());
    let [x, y, z] = press.size_m();
    let density = press.mass_kg() / (x * y * z);
    for other in grasp_bandit::objects::catalog().into_iter().filter(|o| o.id != "garlic-press") {
        let [x, y, z] = other.size_m();
        assert!(other.mass_kg() / (x * y * z) < density, "{} is denser than the press", other.id);
    }
    assert_eq!(press.material, Material::Metal);
    // The chamber end: the parts wholly at x <= -43 mm.
    let chamber_end_kg: f32 = press.parts.iter().filter(|p| p.aabb_m().1[0] <= -0.043 + 1e-6).map(|p| p.mass_kg).sum();
    assert!((chamber_end_kg - 0.217).abs() < 1e-5, "{chamber_end_kg} kg at the chamber end");
    assert!(press.parts.iter().filter(|p| p.aabb_m().1[0] <= -0.043 + 1e-6).all(|p| p.material == Material::Metal));
    let [cx, cy, _] = press.centre_of_mass_m();
    assert!((cx + 0.031).abs() < 0.002 && cy.abs() < 1e-4, "centre of mass at x = {cx} m");
    // The handles: from the chamber to the far end, rounded, rubber-covered.
    let handles: Vec<_> = press.parts.iter().filter(|p| p.aabb_m().1[0] > 0.09).collect();
    assert_eq!(handles.len(), 2);
    for handle in handles {
        assert_eq!(handle.material, Material::Rubber);
        let PartShape::ConvexHull { points_m } = &handle.shape else { panic!("a handle is a hull") };
        let (lo, hi) = handle.aabb_m();
        let mid_z = (lo[2] + hi[2]) / 2.0;
        // Rounded: at a quarter of its height from the top the section is narrower than at its middle.
        let width_near =
            |z: f32| points_m.iter().filter(|p| (p[2] - z).abs() < 0.0025).map(|p| p[1].abs()).fold(0.0, f32::max);
        assert!(width_near(hi[2] - (hi[2] - lo[2]) / 8.0) < width_near(mid_z), "{:?}", handle.aabb_m());
        assert!((2.0 * width_near(mid_z) - 0.024).abs() < 1e-4);
    }
}
