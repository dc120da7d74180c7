//! The object catalog: the paper's 30 objects, valid shapes, plausible sizes and masses, stable reference
//! poses, and lookup by id.

use grasp_bandit::grasp::{CELL_SIZE_M, GRID_CELLS};
use grasp_bandit::objects::{by_id, catalog, ids, summaries, ObjectError, ObjectSpec};
use wasm_bindgen_test::wasm_bindgen_test;

/// The names of Table 1, in its order.
const PAPER_NAMES: [&str; 30] = [
    "Brush",
    "Packing Tape",
    "Purple Marker",
    "Red Bowl",
    "Red Bucket",
    "Shoe",
    "Stamp",
    "Whiteout",
    "Wooden Spoon",
    "Big Syringe",
    "Blue Salt Shaker",
    "Bottle Top",
    "Garlic Press",
    "Gyro Bowl",
    "Metal Pitcher",
    "Mug",
    "Round Salt Shaker",
    "Sippy Cup",
    "Triangle Block",
    "Vanilla",
    "Wooden Train",
    "Clear Pitcher",
    "Dragon",
    "Epipen",
    "Helicopter",
    "Icosahedron",
    "Ruler",
    "Syringe",
    "Toy Egg",
    "Yellow Boat",
];

#[wasm_bindgen_test(unsupported = test)]
fn catalog_is_the_papers_thirty_in_order() {
    let names: Vec<String> = catalog().into_iter().map(|o| o.name).collect();
    assert_eq!(names, PAPER_NAMES);
}

#[wasm_bindgen_test(unsupported = test)]
fn ids_are_unique_kebab_case_names() {
    let ids = ids();
    assert_eq!(ids.len(), 30);
    for (id, object) in ids.iter().zip(catalog()) {
        assert_eq!(*id, object.id);
        assert_eq!(object.id, object.name.to_lowercase().replace(' ', "-"));
        assert!(object.id.chars().all(|c| c.is_ascii_lowercase() || c == '-'), "{id} is not kebab-case");
        assert!(!object.id.starts_with('-') && !object.id.ends_with('-') && !object.id.contains("--"));
    }
    let mut sorted = ids.clone();
    sorted.sort();
    sorted.dedup();
    assert_eq!(sorted.len(), ids.len(), "duplicate ids");
}

#[wasm_bindgen_test(unsupported = test)]
fn by_id_finds_every_object_and_rejects_unknown_ids() {
    for object in catalog() {
        assert_eq!(by_id(&object.id).unwrap(), object);
    }
    match by_id("teapot") {
        Err(ObjectError::UnknownId { id, known }) => {
            assert_eq!(id, "teapot");
            assert_eq!(known.len(), 30);
        }
        other => panic!("expected UnknownId, got {other:?}"),
    }
    assert!(by_id("Clear Pitcher").is_err(), "ids are kebab-case, not display names");
    let message = by_id("teapot").unwrap_err().to_string();
    assert!(message.contains("teapot") && message.contains("clear-pitcher"), "{message}");
}

#[wasm_bindgen_test(unsupported = test)]
fn every_part_is_a_valid_shape_with_mass() {
    for object in catalog() {
        object.validate().unwrap_or_else(|e| panic!("{e}"));
        assert!(object.mass_kg() > 0.0);
        for part in &object.parts {
            let collider = part.collider().build();
            assert!(collider.mass() > 0.0, "{}: a part's collider has no mass", object.id);
            assert!((collider.mass() - part.mass_kg).abs() <= 1e-6 * part.mass_kg.max(1.0));
        }
    }
}

#[wasm_bindgen_test(unsupported = test)]
fn masses_and_sizes_are_household_scale() {
    for object in catalog() {
        let m = object.mass_kg();
        assert!((0.003..=1.0).contains(&m), "{}: {m} kg", object.id);
        let [x, y, z] = object.size_m();
        assert!(x >= 0.01 && y >= 0.01 && z >= 0.004, "{}: {x} x {y} x {z} m", object.id);
        assert!(z <= 0.25, "{}: {z} m tall", object.id);
        for part in &object.parts {
            assert!((0.05..=1.2).contains(&part.friction), "{}: friction {}", object.id, part.friction);
        }
    }
}

#[wasm_bindgen_test(unsupported = test)]
fn objects_fit_the_workspace_and_rest_on_the_table() {
    let half_workspace_m = GRID_CELLS as f32 * CELL_SIZE_M / 2.0;
    for object in catalog() {
        let (lo, hi) = object.aabb_m();
        for k in 0..2 {
            assert!(lo[k] >= -half_workspace_m && hi[k] <= half_workspace_m, "{}: {lo:?}..{hi:?}", object.id);
        }
        assert!(lo[2].abs() <= 1e-3, "{}: lowest point at z = {} m", object.id, lo[2]);
        for part in &object.parts {
            assert!(part.aabb_m().0[2] >= -1e-3, "{}: a part below the table", object.id);
        }
    }
}

/// Which objects have no part narrower (in its bounding box) than the gripper's widest opening, 38.2 mm
/// (slot 1, docs/physics.md): the brush (a 5 cm block on a 4.4 cm bristle bed), the blue salt shaker
/// (4.4 cm, its cap 4 cm), the icosahedron (6 cm between faces), the toy egg (4.4 cm) and the yellow boat
/// (6.5 cm hull, 4.5 cm cabin). The egg and the boat narrow towards their ends and bow, where a grip can
/// still fit; the other three cannot be gripped at all with the real stroke (docs/physics.md).
#[wasm_bindgen_test(unsupported = test)]
fn the_objects_wider_than_the_gripper_everywhere_are_known() {
    let opening_m = grasp_bandit::scene::GripperSpec::default().max_opening_m;
    let too_wide: Vec<String> = catalog()
        .into_iter()
        .filter(|object| {
            let narrowest_m = object
                .parts
                .iter()
                .map(|p| {
                    let (lo, hi) = p.aabb_m();
                    (hi[0] - lo[0]).min(hi[1] - lo[1])
                })
                .fold(f32::INFINITY, f32::min);
            narrowest_m >= opening_m
        })
        .map(|o| o.id)
        .collect();
    assert_eq!(too_wide, ["brush", "blue-salt-shaker", "icosahedron", "toy-egg", "yellow-boat"]);
}

#[wasm_bindgen_test(unsupported = test)]
fn centre_of_mass_is_over_the_footprint() {
    for object in catalog() {
        let [cx, cy, cz] = object.centre_of_mass_m();
        let (lo, hi) = object.aabb_m();
        assert!(lo[0] < cx && cx < hi[0] && lo[1] < cy && cy < hi[1], "{}: com ({cx}, {cy})", object.id);
        assert!(cz > 0.0 && cz < hi[2], "{}: com height {cz}", object.id);
    }
}

/// The fraction of an object's top-down footprint area (bounding boxes of its parts, roughly) that the IR
/// sensor cannot see.
fn transparent_share(object: &ObjectSpec) -> f32 {
    let area = |lo: [f32; 3], hi: [f32; 3]| (hi[0] - lo[0]) * (hi[1] - lo[1]);
    let total: f32 = object
        .parts
        .iter()
        .map(|p| {
            let (lo, hi) = p.aabb_m();
            area(lo, hi)
        })
        .sum();
    let clear: f32 = object
        .parts
        .iter()
        .filter(|p| p.transparent)
        .map(|p| {
            let (lo, hi) = p.aabb_m();
            area(lo, hi)
        })
        .sum();
    clear / total
}

#[wasm_bindgen_test(unsupported = test)]
fn clear_pitcher_and_big_syringe_are_mostly_transparent() {
    for id in ["clear-pitcher", "big-syringe"] {
        let object = by_id(id).unwrap();
        assert!(transparent_share(&object) > 0.3, "{id}: {}", transparent_share(&object));
        assert!(object.parts.iter().any(|p| !p.transparent), "{id}: something must still be seen");
    }
    assert!(transparent_share(&by_id("clear-pitcher").unwrap()) > 0.5);
    for id in ["brush", "whiteout", "garlic-press", "triangle-block", "ruler"] {
        assert_eq!(transparent_share(&by_id(id).unwrap()), 0.0, "{id}");
    }
}

#[wasm_bindgen_test(unsupported = test)]
fn summaries_serialise_with_the_cli_fields() {
    let listing = serde_json::to_value(summaries()).unwrap();
    let rows = listing.as_array().unwrap();
    assert_eq!(rows.len(), 30);
    for (row, object) in rows.iter().zip(catalog()) {
        assert_eq!(row["id"], object.id.as_str());
        assert_eq!(row["name"], object.name.as_str());
        assert!((row["mass_kg"].as_f64().unwrap() - object.mass_kg() as f64).abs() < 1e-6);
        assert_eq!(row["parts"], object.parts.len());
    }
    // A spec survives a JSON round trip (the wasm API and the demo pass specs around as JSON).
    let pitcher = by_id("clear-pitcher").unwrap();
    let back: ObjectSpec = serde_json::from_str(&serde_json::to_string(&pitcher).unwrap()).unwrap();
    assert_eq!(back, pitcher);
}
