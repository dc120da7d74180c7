//! Native and wasm builds simulate every catalog object identically: the object body's mass properties
//! (bit for bit) and one full pick of each of the 30 objects match `tests/golden/catalog_picks.txt`, which
//! a native run writes and `wasm-pack test` checks.
//!
//! What this guards: std's float functions (`sin`, `acos`, ...) call the system libm natively and Rust's
//! libm in wasm, and the two round some inputs differently. Used anywhere on the way to the simulation
//! (the catalog's hull points, rapier's inertia diagonalisation), one ulp grows into a different pick
//! record on round, near-symmetric objects: the packing tape and the gyro bowl diverged this way until
//! the catalog used `libm` and glamx's eigen solver was patched (vendor/glamx/PATCHED.md).

use grasp_bandit::grasp::GraspCell;
use grasp_bandit::objects::{by_id, catalog};
use grasp_bandit::scene::{GripperSpec, PalmPose, Scene, SceneSettings};
use grasp_bandit::session::perceived_height_m;
use grasp_bandit::trial::{pick, TrialSettings};
use wasm_bindgen_test::wasm_bindgen_test;

fn bits(v: &[f32]) -> String {
    v.iter().map(|x| format!("{:08x}", x.to_bits())).collect::<Vec<_>>().join(" ")
}

/// One line per object: its id, the body's mass properties as f32 bits, and the record of a pick at the
/// centre cell, closing along y, seed 1, at the height the scan of a session with seed 1 gives the cell.
fn catalog_lines() -> Vec<String> {
    let settings = TrialSettings::default();
    let grasp = GraspCell::new(10, 10, 2).unwrap();
    catalog()
        .iter()
        .map(|object| {
            let palm = PalmPose { x_m: 0.0, y_m: 0.0, z_m: 0.5, closing_rad: 0.0 };
            let scene = Scene::new(object, &SceneSettings::default(), &GripperSpec::default(), palm);
            let m = scene.world.bodies[scene.object].mass_properties().local_mprops;
            let (c, i, q) = (m.local_com, m.inv_principal_inertia, m.principal_inertia_local_frame);
            let mass = bits(&[m.inv_mass, c.x, c.y, c.z, i.x, i.y, i.z, q.x, q.y, q.z, q.w]);
            let height_m = perceived_height_m(object, 1, grasp).unwrap();
            let record = pick(&by_id(&object.id).unwrap(), grasp, height_m, &settings, 1, false).unwrap();
            format!("{} mass {} pick {}", object.id, mass, serde_json::to_string(&record).unwrap())
        })
        .collect()
}

/// Regenerate with `GOLDEN_UPDATE=1 cargo test --test core physics_determinism` (natively).
#[wasm_bindgen_test(unsupported = test)]
fn every_object_simulates_identically_natively_and_in_wasm() {
    let lines = catalog_lines();
    assert_eq!(lines.len(), 30);
    #[cfg(not(target_arch = "wasm32"))]
    if std::env::var_os("GOLDEN_UPDATE").is_some() {
        std::fs::write(concat!(env!("CARGO_MANIFEST_DIR"), "/tests/golden/catalog_picks.txt"), lines.join("\n") + "\n")
            .unwrap();
    }
    let golden: Vec<&str> = include_str!("golden/catalog_picks.txt").lines().collect();
    assert_eq!(golden.len(), lines.len(), "tests/golden/catalog_picks.txt has one line per object");
    let differing: Vec<String> = lines
        .iter()
        .zip(&golden)
        .filter(|(got, want)| got != *want)
        .map(|(got, want)| format!("got  {got}\nwant {want}"))
        .collect();
    assert!(
        differing.is_empty(),
        "{} of 30 objects differ from the golden:\n{}",
        differing.len(),
        differing.join("\n")
    );
}
