//! The geometry behind the behaviours the paper names (Section 4.3): these are what the gripper's
//! physics acts on, so they are checked here; the outcomes themselves are the trial tests'.

use grasp_bandit::objects::{by_id, PartShape};
use wasm_bindgen_test::wasm_bindgen_test;

use grasp_bandit::scene::GripperSpec;

#[wasm_bindgen_test(unsupported = test)]
fn ruler_lies_flat_along_x_inside_the_scan() {
    let ruler = by_id("ruler").unwrap();
    let [x, y, z] = ruler.size_m();
    assert!(x > 5.0 * y && y > z, "{x} x {y} x {z}");
    assert!(x > 0.15 && x <= 0.21);
    // Its ends lie beyond the inner cells the robot searched (+-7 cm): "near the end" is reachable.
    let (lo, hi) = ruler.aabb_m();
    assert!(lo[0] < -0.07 && hi[0] > 0.07);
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

#[wasm_bindgen_test(unsupported = test)]
fn garlic_press_is_the_heaviest_for_its_size_and_metal() {
    let press = by_id("garlic-press").unwrap();
    assert!(press.mass_kg() >= 0.25);
    let [x, y, z] = press.size_m();
    let density = press.mass_kg() / (x * y * z);
    for other in grasp_bandit::objects::catalog().into_iter().filter(|o| o.id != "garlic-press") {
        let [x, y, z] = other.size_m();
        assert!(other.mass_kg() / (x * y * z) < density, "{} is denser than the press", other.id);
    }
    assert!(press.parts.iter().all(|p| p.friction <= 0.3));
}
