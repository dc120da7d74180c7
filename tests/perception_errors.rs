//! Bad input to the perception stages is a typed error, never a panic. Runs natively and under wasm.

use crate::perception_support::{part, standing_box};
use grasp_bandit::depth::{parzen_depth_map, DepthError, DepthGrid, ParzenSettings};
use grasp_bandit::objects::{Material, ObjectError, ObjectSpec, PartShape};
use grasp_bandit::perception::{perceive, PerceptionError, PerceptionSettings};
use grasp_bandit::scan::{raster_scan, Reading, ScanError, ScanSettings};
use wasm_bindgen_test::wasm_bindgen_test;

fn a_reading() -> Reading {
    Reading { x_m: 0.0, y_m: 0.0, z_m: 0.01 }
}

#[wasm_bindgen_test(unsupported = test)]
fn empty_scan_is_an_error() {
    assert_eq!(parzen_depth_map(&[], &ParzenSettings::default()), Err(DepthError::NoReadings));
}

#[wasm_bindgen_test(unsupported = test)]
fn non_finite_readings_are_errors() {
    for bad in [
        Reading { x_m: f32::NAN, ..a_reading() },
        Reading { y_m: f32::INFINITY, ..a_reading() },
        Reading { z_m: f32::NAN, ..a_reading() },
    ] {
        let result = parzen_depth_map(&[a_reading(), bad], &ParzenSettings::default());
        assert!(matches!(result, Err(DepthError::NonFiniteReading { index: 1, .. })), "{result:?}");
    }
}

#[wasm_bindgen_test(unsupported = test)]
fn bad_sigma_and_cut_are_errors() {
    for sigma_m in [0.0, -0.004, f32::NAN, f32::INFINITY] {
        let settings = ParzenSettings { sigma_m, ..Default::default() };
        let result = parzen_depth_map(&[a_reading()], &settings);
        assert!(matches!(result, Err(DepthError::InvalidSetting { name: "sigma_m", .. })), "{result:?}");
    }
    let settings = ParzenSettings { cut_cells: 211, ..Default::default() };
    assert!(matches!(
        parzen_depth_map(&[a_reading()], &settings),
        Err(DepthError::InvalidSetting { name: "cut_cells", .. })
    ));
}

#[wasm_bindgen_test(unsupported = test)]
fn grids_that_do_not_fit_the_model_are_errors() {
    // Even, empty or absurd grids are rejected by the Parzen stage itself.
    for cells in [0, 210, 1_000_001] {
        let settings = ParzenSettings { grid: DepthGrid { cells, cell_m: 0.001 }, ..Default::default() };
        assert!(matches!(
            parzen_depth_map(&[a_reading()], &settings),
            Err(DepthError::InvalidSetting { name: "grid.cells", .. })
        ));
    }
    let settings = ParzenSettings { grid: DepthGrid { cells: 211, cell_m: -0.001 }, ..Default::default() };
    assert!(matches!(
        parzen_depth_map(&[a_reading()], &settings),
        Err(DepthError::InvalidSetting { name: "grid.cell_m", .. })
    ));
    // Valid Parzen grids that cannot be downsampled to 21 x 21 cells of 1 cm.
    for grid in [
        DepthGrid { cells: 201, cell_m: 0.001 }, // 200 is not a multiple of 21
        DepthGrid { cells: 421, cell_m: 0.001 }, // 0.42 m, not 0.21 m
        DepthGrid { cells: 43, cell_m: 0.001 },  // 42 mm
    ] {
        let settings = ParzenSettings { grid, cut_cells: 5, ..Default::default() };
        let map = parzen_depth_map(&[a_reading()], &settings).unwrap();
        assert!(matches!(map.downsample(), Err(DepthError::GridDoesNotFit { .. })), "{grid:?}");
        let perception = PerceptionSettings { parzen: settings, ..Default::default() };
        let object = standing_box("box", [0.02, 0.02, 0.02], false);
        assert!(matches!(
            perceive(&object, &perception, 1),
            Err(PerceptionError::Depth(DepthError::GridDoesNotFit { .. }))
        ));
    }
    // A 0.5 mm grid of 421 cells does fit (blocks of 20 x 20).
    let fine = ParzenSettings { grid: DepthGrid { cells: 421, cell_m: 0.0005 }, ..Default::default() };
    assert_eq!(fine.grid.block_cells(), Ok(20));
}

#[wasm_bindgen_test(unsupported = test)]
fn bad_scan_settings_are_errors() {
    let object = standing_box("box", [0.02, 0.02, 0.02], false);
    let cases: [(&str, ScanSettings); 8] = [
        ("speed_m_per_s", ScanSettings { speed_m_per_s: 0.0, ..Default::default() }),
        ("rate_hz", ScanSettings { rate_hz: -30.0, ..Default::default() }),
        ("line_spacing_m", ScanSettings { line_spacing_m: f32::NAN, ..Default::default() }),
        ("line_spacing_m", ScanSettings { line_spacing_m: 0.5, ..Default::default() }),
        ("height_above_top_m", ScanSettings { height_above_top_m: 0.0, ..Default::default() }),
        ("range_noise_m", ScanSettings { range_noise_m: -0.001, ..Default::default() }),
        ("dropout_probability", ScanSettings { dropout_probability: 1.0, ..Default::default() }),
        // A crawl: 0.21 m lines 1 micrometre apart.
        ("speed_m_per_s", ScanSettings { line_spacing_m: 1e-6, ..Default::default() }),
    ];
    for (name, settings) in cases {
        let result = raster_scan(&object, &settings, 1);
        assert!(matches!(result, Err(ScanError::InvalidSetting { name: n, .. }) if n == name), "{name}: {result:?}");
        let perception = PerceptionSettings { scan: settings, ..Default::default() };
        assert!(matches!(
            perceive(&object, &perception, 1),
            Err(PerceptionError::Scan(ScanError::InvalidSetting { .. }))
        ));
    }
}

#[wasm_bindgen_test(unsupported = test)]
fn bad_objects_are_errors() {
    let settings = ScanSettings::default();
    let empty = ObjectSpec {
        id: "nothing".into(),
        name: "Nothing".into(),
        description: String::new(),
        material: Material::Plastic,
        parts: vec![],
    };
    assert!(matches!(raster_scan(&empty, &settings, 1), Err(ScanError::Object(ObjectError::Invalid { .. }))));
    let flat = standing_box("flat", [0.02, 0.02, 0.0], false);
    assert!(matches!(raster_scan(&flat, &settings, 1), Err(ScanError::Object(ObjectError::Invalid { .. }))));
    let mut nan = standing_box("nan", [0.02, 0.02, 0.02], false);
    nan.parts[0].translation_m[1] = f32::NAN;
    assert!(matches!(raster_scan(&nan, &settings, 1), Err(ScanError::InvalidPlacement { part: 0, .. })));
    let sunk = ObjectSpec {
        id: "sunk".into(),
        name: "Sunk".into(),
        description: String::new(),
        material: Material::Plastic,
        parts: vec![part(PartShape::Ball { radius_m: 0.01 }, [0.0, 0.0, -0.05], false)],
    };
    assert_eq!(raster_scan(&sunk, &settings, 1), Err(ScanError::BelowTable("sunk".into())));
    let tower = standing_box("tower", [0.02, 0.02, 0.25], false);
    assert!(matches!(raster_scan(&tower, &settings, 1), Err(ScanError::OutOfRange { .. })));
    let line = ObjectSpec {
        id: "line".into(),
        name: "Line".into(),
        description: String::new(),
        material: Material::Plastic,
        parts: vec![part(PartShape::ConvexHull { points_m: vec![[0.0, 0.0, 0.0], [0.0, 0.0, 0.01]] }, [0.0; 3], false)],
    };
    assert!(matches!(raster_scan(&line, &settings, 1), Err(ScanError::Object(ObjectError::Invalid { .. }))));
}
