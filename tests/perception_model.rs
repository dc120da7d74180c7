//! The perception pipeline on objects of known shape: the model matches the geometry, the prior likes
//! closing across ridges, transparent parts are not seen. Runs natively and under wasm.

use crate::perception_support::{golden_object, part, ridge, standing_box};
use grasp_bandit::depth::{parzen_depth_map, ParzenSettings};
use grasp_bandit::grasp::{cell_centre_m, GraspCell, GRID_CELLS, ORIENTATIONS};
use grasp_bandit::perception::{perceive, PerceptionSettings};
use grasp_bandit::scan::Reading;
use wasm_bindgen_test::wasm_bindgen_test;

/// Farther than this from a box edge (in x or y) a model cell only sees readings of one side of the edge:
/// the 15 mm kernel cut plus half a cell.
const EDGE_CLEARANCE_M: f32 = 0.0205;

#[wasm_bindgen_test(unsupported = test)]
fn box_model_matches_its_size_within_the_noise() {
    let (hx, hy, hz) = (0.06f32, 0.05f32, 0.025f32);
    let object = standing_box("box", [hx, hy, hz], false);
    let p = perceive(&object, &PerceptionSettings::default(), 11).unwrap();
    // The kernel (sigma 4 mm) averages about 8 readings of 1 mm noise per fine cell and the model's
    // 1 cm block a few such: about 0.25 mm left. Within the 1 mm of one reading's noise inside, 1.5 mm for
    // the worst of the many cells outside.
    let tolerance_m = 0.001;
    let (mut inside, mut outside) = (0, 0);
    for iy in 0..GRID_CELLS {
        for ix in 0..GRID_CELLS {
            let (x, y) = (cell_centre_m(ix).abs(), cell_centre_m(iy).abs());
            let h = p.model.height_m(ix, iy);
            if x <= hx - EDGE_CLEARANCE_M && y <= hy - EDGE_CLEARANCE_M {
                assert!((h - 2.0 * hz).abs() < tolerance_m, "cell ({ix}, {iy}) inside: {h}");
                inside += 1;
            } else if x >= hx + EDGE_CLEARANCE_M || y >= hy + EDGE_CLEARANCE_M {
                assert!(h.abs() < 1.5 * tolerance_m, "cell ({ix}, {iy}) outside: {h}");
                outside += 1;
            } else {
                assert!(h > -tolerance_m && h < 2.0 * hz + tolerance_m, "cell ({ix}, {iy}) on the edge: {h}");
            }
        }
    }
    assert_eq!(inside, 7 * 5);
    assert_eq!(outside, 441 - 17 * 15);
    // The 1 mm map is as tall as the box at its centre.
    let c = (p.depth_map.grid.cells - 1) / 2;
    assert!((p.depth_map.heights_m[(c, c)] - 2.0 * hz).abs() < 0.001);
    assert_eq!(p.depth_map.unobserved_cells(), 0);
}

#[wasm_bindgen_test(unsupported = test)]
fn ridge_prior_is_highest_closing_across_it() {
    for (along_y, across) in [(true, 0), (false, 2)] {
        let p = perceive(&ridge(along_y), &PerceptionSettings::default(), 5).unwrap();
        let best = GraspCell::from_arm(p.prior.best_arm()).unwrap();
        assert_eq!(best.orientation, across, "ridge along y = {along_y}: best {best:?}");
        // On the ridge's centre line.
        let on_line = if along_y { best.ix } else { best.iy };
        assert_eq!(on_line, 10, "{best:?}");
        assert_eq!(p.prior.orientation_map(across).unwrap().max(), 1.0);
        // Along the centre line, away from the ends (where the ridge's end is a step along it too), closing
        // across is clearly best and closing along the ridge is no better than on the bare table.
        let along = (across + 2) % ORIENTATIONS;
        for k in 6..=14 {
            let (ix, iy) = if along_y { (10, k) } else { (k, 10) };
            let pi = |o: usize| p.prior.value(GraspCell::new(ix, iy, o).unwrap().arm()).unwrap();
            assert!(pi(across) > 0.85, "({ix}, {iy}): across {}", pi(across));
            assert!(pi(along) < 0.4, "({ix}, {iy}): along {}", pi(along));
            assert!((0..ORIENTATIONS).filter(|o| *o != across).all(|o| pi(o) < pi(across) - 0.15));
        }
    }
}

#[wasm_bindgen_test(unsupported = test)]
fn prior_spans_zero_to_one_and_border_is_worst() {
    for object in [standing_box("box", [0.03, 0.02, 0.02], false), ridge(true), golden_object()] {
        let p = perceive(&object, &PerceptionSettings::default(), 3).unwrap();
        let values = p.prior.as_arm_slice();
        assert_eq!(values.len(), 1764);
        assert!(values.iter().all(|v| (0.0..=1.0).contains(v)));
        assert!(values.contains(&1.0) && values.contains(&0.0));
        for (arm, v) in values.iter().enumerate() {
            if !GraspCell::from_arm(arm).unwrap().is_inner() {
                assert_eq!(*v, 0.0, "border arm {arm}");
            }
        }
        // The views agree with the arm-indexed values.
        let flat = p.prior.to_orientation_major();
        let nested = p.prior.to_nested();
        for (arm, value) in values.iter().enumerate() {
            let c = GraspCell::from_arm(arm).unwrap();
            assert_eq!(flat[(c.orientation * 21 + c.iy) * 21 + c.ix], *value);
            assert_eq!(nested[c.orientation][c.iy][c.ix], *value);
        }
    }
}

#[wasm_bindgen_test(unsupported = test)]
fn transparent_parts_are_not_seen() {
    let clear = standing_box("clear-box", [0.05, 0.04, 0.05], true);
    let p = perceive(&clear, &PerceptionSettings::default(), 2).unwrap();
    let max = p.model.heights_m.iter().fold(0.0f32, |m, h| m.max(h.abs()));
    assert!(max < 0.001, "a transparent box looks flat, but the model reaches {max}");
    // An opaque base under a transparent top: only the base is seen.
    let mut mixed = standing_box("base", [0.05, 0.04, 0.01], false);
    mixed.parts.push(part(
        grasp_bandit::objects::PartShape::Cuboid { half_extents_m: [0.03, 0.02, 0.03] },
        [0.0, 0.0, 0.05],
        true,
    ));
    let p = perceive(&mixed, &PerceptionSettings::default(), 2).unwrap();
    assert!((p.model.height_m(10, 10) - 0.02).abs() < 0.001, "{}", p.model.height_m(10, 10));
}

#[wasm_bindgen_test(unsupported = test)]
fn readings_are_sparse_noisy_and_seeded() {
    let object = standing_box("box", [0.03, 0.03, 0.02], false);
    let settings = PerceptionSettings::default();
    let a = perceive(&object, &settings, 9).unwrap();
    let b = perceive(&object, &settings, 9).unwrap();
    let c = perceive(&object, &settings, 10).unwrap();
    assert_eq!(a, b);
    assert_ne!(a.readings, c.readings);
    // 53 lines of 0.21 m plus 52 steps of 4 mm, a reading every 3 mm: 3780 readings, about 2 % dropped.
    let n = a.readings.len();
    assert!(n > 3600 && n < 3780, "{n}");
    // Range noise: table readings scatter around 0 with about 1 mm standard deviation.
    let table: Vec<f32> =
        a.readings.iter().filter(|r| r.x_m.abs() > 0.05 || r.y_m.abs() > 0.05).map(|r| r.z_m).collect();
    let mean = table.iter().sum::<f32>() / table.len() as f32;
    let sd = (table.iter().map(|z| (z - mean) * (z - mean)).sum::<f32>() / table.len() as f32).sqrt();
    assert!(mean.abs() < 1e-4 && (sd - 0.001).abs() < 1e-4, "mean {mean} sd {sd}");
}

#[wasm_bindgen_test(unsupported = test)]
fn each_reading_touches_only_its_kernel_window() {
    let settings = ParzenSettings::default();
    let map = parzen_depth_map(&[Reading { x_m: 0.0123, y_m: -0.0456, z_m: 0.03 }], &settings).unwrap();
    let touched = map.weights.iter().filter(|w| **w > 0.0).count();
    assert_eq!(touched, 31 * 31);
    assert_eq!(map.unobserved_cells(), 211 * 211 - 31 * 31);
    // Where the reading's window is, the height is the reading's; elsewhere the table.
    assert_eq!(map.heights_m[(105 + 12, 105 - 46)], 0.03);
    assert_eq!(map.heights_m[(0, 0)], 0.0);
    // A reading near the corner has its window clipped to the grid.
    let corner = parzen_depth_map(&[Reading { x_m: -0.105, y_m: 0.105, z_m: 0.01 }], &settings).unwrap();
    assert_eq!(corner.weights.iter().filter(|w| **w > 0.0).count(), 16 * 16);
}

#[wasm_bindgen_test(unsupported = test)]
fn parzen_weights_are_gaussian_with_sigma_4_mm() {
    // Two readings 8 mm apart at heights 0 and 1: halfway the estimate is 1/2, at a reading it is
    // 1 / (1 + exp(-(8 mm)^2 / (2 (4 mm)^2))) = 1 / (1 + e^-2).
    let readings = [Reading { x_m: -0.004, y_m: 0.0, z_m: 0.0 }, Reading { x_m: 0.004, y_m: 0.0, z_m: 1.0 }];
    let map = parzen_depth_map(&readings, &ParzenSettings::default()).unwrap();
    assert!((map.heights_m[(105, 105)] - 0.5).abs() < 1e-6);
    let expected = 1.0 / (1.0 + (-2.0f64).exp());
    assert!((map.heights_m[(109, 105)] as f64 - expected).abs() < 1e-6);
}

#[wasm_bindgen_test(unsupported = test)]
fn downsample_is_the_area_mean_of_each_centimetre() {
    let settings = ParzenSettings::default();
    let mut map = parzen_depth_map(&[Reading { x_m: 0.0, y_m: 0.0, z_m: 0.0 }], &settings).unwrap();
    map.heights_m.fill(0.02);
    let model = map.downsample().unwrap();
    assert!(model.as_slice().iter().all(|h| (h - 0.02).abs() < 1e-9));
    // A step at x = 0: fine columns 105..=210 (x >= 0) are 1.
    map.heights_m.fill(0.0);
    for ix in 105..211 {
        for iy in 0..211 {
            map.heights_m[(ix, iy)] = 1.0;
        }
    }
    let model = map.downsample().unwrap();
    assert_eq!(model.height_m(9, 4), 0.0);
    assert_eq!(model.height_m(11, 4), 1.0);
    // Model cell 10 spans fine columns 100..=110 (x = -5..=5 mm); the step at its middle covers
    // columns 105..=110 with weights 1, 1, 1, 1, 1, 1/2: 5.5 of 10.
    assert!((model.height_m(10, 4) - 0.55).abs() < 1e-6);
    // The row-major export: index iy * 21 + ix.
    assert_eq!(model.as_slice()[4 * 21 + 11], 1.0);
    assert_eq!(model.to_rows()[4][9], 0.0);
}
