//! Perception of the 30 catalog objects: every one scans, and the clear pitcher is (nearly) flat but for
//! its opaque handle. Runs natively and under wasm.

use grasp_bandit::grasp::{cell_centre_m, GRID_CELLS};
use grasp_bandit::objects::{by_id, catalog};
use grasp_bandit::perception::{perceive, PerceptionSettings};
use wasm_bindgen_test::wasm_bindgen_test;

#[wasm_bindgen_test(unsupported = test)]
fn every_catalog_object_gets_a_model_and_a_prior() {
    let settings = PerceptionSettings::default();
    for (i, object) in catalog().iter().enumerate() {
        let p = perceive(object, &settings, 100 + i as u64).unwrap_or_else(|e| panic!("{}: {e}", object.id));
        let values = p.prior.as_arm_slice();
        assert!(values.iter().all(|v| (0.0..=1.0).contains(v)), "{}", object.id);
        assert!(values.contains(&1.0) && values.contains(&0.0), "{}", object.id);
        let report = p.report();
        assert_eq!((report.depth.len(), report.depth[0].len()), (21, 21));
        assert_eq!((report.prior.len(), report.prior[0].len(), report.prior[0][0].len()), (4, 21, 21));
        assert_eq!(report.readings, p.readings.len());
    }
}

#[wasm_bindgen_test(unsupported = test)]
fn clear_pitcher_is_flat_but_for_its_handle() {
    let pitcher = by_id("clear-pitcher").unwrap();
    let p = perceive(&pitcher, &PerceptionSettings::default(), 1).unwrap();
    // The body (centred at x = -1.2 cm, radius 4.8 cm) is clear: wherever the handle (at x >= 3.3 cm) is
    // out of the kernel's reach the sensor read the table through it.
    let mut body_max_m = 0.0f32;
    let mut handle_max_m = 0.0f32;
    for iy in 0..GRID_CELLS {
        for ix in 0..GRID_CELLS {
            let h = p.model.height_m(ix, iy);
            if cell_centre_m(ix) <= 0.01 {
                body_max_m = body_max_m.max(h.abs());
            } else {
                handle_max_m = handle_max_m.max(h);
            }
        }
    }
    assert!(body_max_m < 0.0015, "the clear body reaches {body_max_m} m in the model");
    assert!(handle_max_m > 0.08, "the opaque handle is seen: {handle_max_m} m");
    // An opaque (hollow, open) pitcher: its thin walls are seen on the same side (blurred by the 1 cm cells).
    let metal = perceive(&by_id("metal-pitcher").unwrap(), &PerceptionSettings::default(), 1).unwrap();
    let wall_max_m = (0..GRID_CELLS)
        .flat_map(|iy| (0..GRID_CELLS).map(move |ix| (ix, iy)))
        .filter(|(ix, _)| cell_centre_m(*ix) <= 0.01)
        .map(|(ix, iy)| metal.model.height_m(ix, iy))
        .fold(0.0f32, f32::max);
    assert!(wall_max_m > 0.02, "metal pitcher walls: {wall_max_m} m");
}
