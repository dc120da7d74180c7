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
        assert!((0.002..=1.0).contains(&m), "{}: {m} kg", object.id);
        let [x, y, z] = object.size_m();
        assert!(x >= 0.01 && y >= 0.01 && z >= 0.004, "{}: {x} x {y} x {z} m", object.id);
        assert!(z <= 0.25, "{}: {z} m tall", object.id);
        for part in &object.parts {
            assert!((0.05..=1.2).contains(&part.friction), "{}: friction {}", object.id, part.friction);
        }
    }
}

/// Every object lies in the 21 x 21 cm workspace but three longer than the scan (docs/objects.md): the
/// brush (247.7 mm), the helicopter's tail boom (its last 25 mm) and the ruler (12 in); each of those is
/// still centred on the workspace within its length.
#[wasm_bindgen_test(unsupported = test)]
fn objects_fit_the_workspace_and_rest_on_the_table() {
    let half_workspace_m = GRID_CELLS as f32 * CELL_SIZE_M / 2.0;
    let mut longer = Vec::new();
    for object in catalog() {
        let (lo, hi) = object.aabb_m();
        assert!(lo[1] >= -half_workspace_m && hi[1] <= half_workspace_m, "{}: {lo:?}..{hi:?}", object.id);
        if lo[0] < -half_workspace_m || hi[0] > half_workspace_m {
            longer.push(object.id.clone());
            assert!(lo[0] < 0.0 && hi[0] > 0.0 && hi[0] - lo[0] < 0.31, "{}: {lo:?}..{hi:?}", object.id);
        }
        assert!(lo[2].abs() <= 1e-3, "{}: lowest point at z = {} m", object.id, lo[2]);
        for part in &object.parts {
            assert!(part.aabb_m().0[2] >= -1e-3, "{}: a part below the table", object.id);
        }
    }
    assert_eq!(longer, ["brush", "helicopter", "ruler"]);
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

/// The catalog against the gripper's opening (docs/objects.md, "What fits the gripper means").
mod against_the_opening {
    use grasp_bandit::grasp::{cell_centre_m, closing_direction, ORIENTATIONS};
    use grasp_bandit::objects::PartShape;
    use grasp_bandit::objects::{catalog, ObjectSpec};
    use grasp_bandit::scene::{GripperSpec, PadKind};
    use grasp_bandit::trial::settings::EIN_GRASP_BELOW_MODEL_M;
    use grasp_bandit::trial::MIN_FINGERTIP_HEIGHT_M;
    use rapier3d::prelude::*;
    use wasm_bindgen_test::wasm_bindgen_test;

    /// The inner cells of the grasp grid, the ones the robot searched.
    const INNER_CELLS: std::ops::RangeInclusive<usize> = 3..=17;
    /// Step of the guarded descent's search for where the pads first touch, and of a pad's slide towards
    /// the object when the play is measured, metres.
    const STEP_M: f32 = 0.0005;

    /// A convex part as triangles in the object frame (round shapes as fine polygons, at most 0.05 mm
    /// inside the true surface), with its bounding box.
    struct Mesh {
        triangles: Vec<[Vector; 3]>,
        /// Each triangle's plane as (outward normal, offset): a point is inside the part when
        /// `n . p <= d` for all of them.
        planes: Vec<(Vector, f32)>,
        lo: Vector,
        hi: Vector,
    }

    impl Mesh {
        fn of(part: &grasp_bandit::objects::Part) -> Self {
            // Rapier's cylinders and cones stand along y; the catalog's along z (`Part::shared_shape`).
            let y_to_z = |v: Vector| Vector::new(v.x, -v.z, v.y);
            let (vertices, indices): (Vec<Vector>, Vec<[u32; 3]>) = match &part.shape {
                PartShape::Cuboid { half_extents_m: [x, y, z] } => Cuboid::new(Vector::new(*x, *y, *z)).to_trimesh(),
                PartShape::Ball { radius_m } => Ball::new(*radius_m).to_trimesh(32, 32),
                PartShape::Capsule { half_height_m, radius_m } => {
                    let (v, i) = Capsule::new_y(*half_height_m, *radius_m).to_trimesh(32, 16);
                    (v.into_iter().map(y_to_z).collect(), i)
                }
                PartShape::Cylinder { half_height_m, radius_m } => {
                    let (v, i) = Cylinder::new(*half_height_m, *radius_m).to_trimesh(64);
                    (v.into_iter().map(y_to_z).collect(), i)
                }
                PartShape::Cone { half_height_m, radius_m } => {
                    let (v, i) = Cone::new(*half_height_m, *radius_m).to_trimesh(64);
                    (v.into_iter().map(y_to_z).collect(), i)
                }
                PartShape::ConvexHull { .. } => part.shared_shape().as_convex_polyhedron().unwrap().to_trimesh(),
            };
            let pose = part.pose();
            let vertices: Vec<Vector> = vertices.into_iter().map(|v| pose * v).collect();
            let centroid = vertices.iter().fold(Vector::ZERO, |a, v| a + *v) / vertices.len() as f32;
            let triangles: Vec<[Vector; 3]> = indices.iter().map(|t| t.map(|i| vertices[i as usize])).collect();
            let planes = triangles
                .iter()
                .filter_map(|[a, b, c]| {
                    let n = (*b - *a).cross(*c - *a).try_normalize()?;
                    let n = if n.dot(centroid - *a) > 0.0 { -n } else { n };
                    Some((n, n.dot(*a)))
                })
                .collect();
            let lo = vertices.iter().fold(Vector::splat(f32::INFINITY), |m, v| m.min(*v));
            let hi = vertices.iter().fold(Vector::splat(f32::NEG_INFINITY), |m, v| m.max(*v));
            Self { triangles, planes, lo, hi }
        }

        fn contains(&self, p: Vector) -> bool {
            self.planes.iter().all(|(n, d)| n.dot(p) <= *d)
        }
    }

    /// A box: centre, unit axes and half extents.
    struct Probe {
        centre: Vector,
        axes: [Vector; 3],
        half_m: [f32; 3],
    }

    impl Probe {
        /// A box of half extents `half_m` centred at `centre`, turned `angle_rad` about z.
        fn new(centre: Vector, angle_rad: f32, half_m: [f32; 3]) -> Self {
            let (s, c) = (libm::sinf(angle_rad), libm::cosf(angle_rad));
            Self { centre, axes: [Vector::new(c, s, 0.0), Vector::new(-s, c, 0.0), Vector::Z], half_m }
        }

        /// Half its extent along world axis `k`.
        fn reach(&self, k: usize) -> f32 {
            (0..3).map(|i| self.half_m[i] * self.axes[i][k].abs()).sum()
        }

        /// Whether the box meets the convex part: the separating-axis test against each of its triangles
        /// (Akenine-Möller's triangle-box test), or the box's centre inside the part.
        fn meets(&self, mesh: &Mesh) -> bool {
            for k in 0..3 {
                let r = self.reach(k);
                if self.centre[k] - r > mesh.hi[k] || self.centre[k] + r < mesh.lo[k] {
                    return false;
                }
            }
            if mesh.contains(self.centre) {
                return true;
            }
            let local = |v: Vector| {
                let d = v - self.centre;
                Vector::new(d.dot(self.axes[0]), d.dot(self.axes[1]), d.dot(self.axes[2]))
            };
            let e = Vector::new(self.half_m[0], self.half_m[1], self.half_m[2]);
            mesh.triangles.iter().any(|tri| {
                let v = tri.map(local);
                let separated_on = |axis: Vector| {
                    if axis.length_squared() < 1e-18 {
                        return false;
                    }
                    let p = v.map(|x| x.dot(axis));
                    let r = e.x * axis.x.abs() + e.y * axis.y.abs() + e.z * axis.z.abs();
                    p.iter().copied().fold(f32::INFINITY, f32::min) > r
                        || p.iter().copied().fold(f32::NEG_INFINITY, f32::max) < -r
                };
                let edges = [v[1] - v[0], v[2] - v[1], v[0] - v[2]];
                let box_axes = [Vector::X, Vector::Y, Vector::Z];
                !(box_axes.iter().any(|a| separated_on(*a))
                    || separated_on(edges[0].cross(edges[1]))
                    || box_axes.iter().any(|a| edges.iter().any(|edge| separated_on(a.cross(*edge)))))
            })
        }
    }

    /// An object's parts as triangle meshes.
    struct Solid {
        parts: Vec<Mesh>,
    }

    impl Solid {
        fn new(object: &ObjectSpec) -> Self {
            Self { parts: object.parts.iter().map(Mesh::of).collect() }
        }

        fn meets(&self, probe: &Probe) -> bool {
            self.parts.iter().any(|mesh| probe.meets(mesh))
        }

        /// The object's true height over the 1 cm cell centred at `(x, y)` (0 if it has nothing there): the
        /// highest z at which a column over the cell still meets the object, to 0.05 mm.
        fn height_over_cell_m(&self, x: f32, y: f32) -> f32 {
            let top = 0.3;
            let column = |z: f32| {
                self.meets(&Probe::new(Vector::new(x, y, (z + top) / 2.0), 0.0, [0.005, 0.005, (top - z) / 2.0]))
            };
            if !column(0.0) {
                return 0.0;
            }
            let (mut lo, mut hi) = (0.0f32, top);
            while hi - lo > 5e-5 {
                let mid = (lo + hi) / 2.0;
                if column(mid) {
                    lo = mid;
                } else {
                    hi = mid;
                }
            }
            lo
        }
    }

    /// The open gripper's two pads over a grasp: their poses at fingertip height `tip_z_m`, their half
    /// extents (thickness along the closing direction, width across it, height), and the box between them.
    struct OpenPads {
        centre: (f32, f32),
        closing: (f32, f32),
        opening_m: f32,
        pad_half_m: [f32; 3],
        angle_rad: f32,
    }

    impl OpenPads {
        /// A pad `offset_m` along the closing direction from the grasp point, its fingertip at `tip_z_m`,
        /// `extra_height_m` taller (a sweep).
        fn pad(&self, offset_m: f32, tip_z_m: f32, extra_height_m: f32) -> Probe {
            let (cx, cy) = self.centre;
            let (dx, dy) = self.closing;
            let [t, w, h] = self.pad_half_m;
            let half_h = h + extra_height_m / 2.0;
            let centre = Vector::new(cx + offset_m * dx, cy + offset_m * dy, tip_z_m + half_h);
            Probe::new(centre, self.angle_rad, [t, w, half_h])
        }

        /// How far out a pad's centre sits when its face is `face_m` from the grasp point.
        fn out_m(&self, face_m: f32) -> f32 {
            face_m + self.pad_half_m[0]
        }

        /// Whether either pad, faces `opening_m` apart with the fingertips at `tip_z_m`, meets the object.
        fn meet(&self, solid: &Solid, tip_z_m: f32) -> bool {
            let out = self.out_m(self.opening_m / 2.0);
            [-out, out].iter().any(|&o| solid.meets(&self.pad(o, tip_z_m, 0.0)))
        }

        /// Whether the pads, swept from `from_z_m` down to `tip_z_m`, meet the object anywhere on the way.
        fn sweep_meets(&self, solid: &Solid, from_z_m: f32, tip_z_m: f32) -> bool {
            let out = self.out_m(self.opening_m / 2.0);
            [-out, out].iter().any(|&o| solid.meets(&self.pad(o, tip_z_m, from_z_m - tip_z_m)))
        }

        /// How far the pad on side `side` (-1 or +1) slides towards the other before it meets the object, to
        /// `STEP_M`, at most the whole opening.
        fn free_travel_m(&self, solid: &Solid, side: f32, tip_z_m: f32) -> f32 {
            let mut travel = 0.0;
            while travel + STEP_M <= self.opening_m {
                let face = self.opening_m / 2.0 - (travel + STEP_M);
                if solid.meets(&self.pad(side * self.out_m(face), tip_z_m, 0.0)) {
                    break;
                }
                travel += STEP_M;
            }
            travel
        }
    }

    /// One grasp's outcome for the open gripper: where its fingertips end, whether the pads stopped on the
    /// object before Ein's depth, and the play: how far the two pads can slide in before they touch the
    /// object, added.
    struct OpenGrasp {
        tip_z_m: f32,
        landed: bool,
        play_m: f32,
    }

    /// The open gripper lowered over cell `(ix, iy)` closing along orientation `o`: its fingertips go to
    /// Ein's depth, 4 cm below the object's top over the cell and never lower than 1 mm above the table; the
    /// descent is guarded (the pick's arm stops when a finger lands on the object), so where the pads meet
    /// the object on the way down they stop where they first touch it, as docs/objects.md describes for
    /// the shaker's shoulder and the boat's deck. There the pads must be clear of the object with some of
    /// it between them, within their band; `None` if not.
    fn open_grasp(solid: &Solid, spec: &GripperSpec, ix: usize, iy: usize, o: usize) -> Option<OpenGrasp> {
        let centre = (cell_centre_m(ix), cell_centre_m(iy));
        let top_m = solid.height_over_cell_m(centre.0, centre.1);
        if top_m <= 0.0 {
            return None;
        }
        let pads = OpenPads {
            centre,
            closing: closing_direction(o),
            opening_m: spec.max_opening_m,
            pad_half_m: [spec.pad_thickness_m / 2.0, spec.pad_width_m / 2.0, spec.pad_height_m / 2.0],
            angle_rad: o as f32 * std::f32::consts::FRAC_PI_4,
        };
        let ein_z = (top_m - EIN_GRASP_BELOW_MODEL_M).max(MIN_FINGERTIP_HEIGHT_M);
        let start_z = top_m + 0.001;
        let (tip_z_m, landed) = if pads.sweep_meets(solid, start_z, ein_z) {
            let mut z = start_z;
            while z - STEP_M > ein_z && !pads.meet(solid, z - STEP_M) {
                z -= STEP_M;
            }
            if z - STEP_M <= ein_z && !pads.meet(solid, ein_z) {
                (ein_z, false)
            } else {
                (z, true)
            }
        } else {
            (ein_z, false)
        };
        if pads.meet(solid, tip_z_m) {
            return None;
        }
        let between = Probe::new(
            Vector::new(centre.0, centre.1, tip_z_m + pads.pad_half_m[2]),
            pads.angle_rad,
            [spec.max_opening_m / 2.0, pads.pad_half_m[1], pads.pad_half_m[2]],
        );
        if !solid.meets(&between) {
            return None;
        }
        let play_m = pads.free_travel_m(solid, -1.0, tip_z_m) + pads.free_travel_m(solid, 1.0, tip_z_m);
        Some(OpenGrasp { tip_z_m, landed, play_m })
    }

    /// For every object some inner grasp lets the open gripper's pads come down around the object's
    /// material without touching it: the catalog fits Baxter's 38.2 mm opening (docs/objects.md). Prints,
    /// per object, how many of the 900 inner grasps do, how many of those after landing on the object, and
    /// among those at Ein's depth the one with the least play (the widest material straddled; to 1 mm),
    /// which docs/objects.md's table predicts (run with `--nocapture`).
    #[wasm_bindgen_test(unsupported = test)]
    #[expect(
        clippy::print_stderr,
        reason = "each object's tightest straddle, the figure docs/objects.md's table predicts"
    )]
    fn every_object_has_an_inner_grasp_the_open_gripper_straddles() {
        let spec = GripperSpec::baxter(PadKind::Rubber);
        let mut missing = Vec::new();
        for object in catalog() {
            let solid = Solid::new(&object);
            // (least play, where) among the grasps at Ein's depth, and the number that landed on the object.
            let mut tightest: Option<(f32, String)> = None;
            let (mut count, mut landed) = (0, 0);
            for iy in INNER_CELLS {
                for ix in INNER_CELLS {
                    for o in 0..ORIENTATIONS {
                        let Some(g) = open_grasp(&solid, &spec, ix, iy, o) else { continue };
                        count += 1;
                        if g.landed {
                            landed += 1;
                        } else if tightest.as_ref().is_none_or(|(play, _)| g.play_m < *play) {
                            let at = format!("cell ({ix}, {iy}) o{o}, tips {:.1} mm", g.tip_z_m * 1e3);
                            tightest = Some((g.play_m, at));
                        }
                    }
                }
            }
            if count == 0 {
                missing.push(object.id.clone());
            }
            let at_depth = match tightest {
                Some((play_m, at)) => format!("least play at Ein's depth {:4.1} mm at {at}", play_m * 1e3),
                None => "none at Ein's depth".to_owned(),
            };
            eprintln!("{:18} {count:3} grasps ({landed:3} landed on the object); {at_depth}", object.id);
        }
        assert!(missing.is_empty(), "no inner grasp straddles: {missing:?}");
    }

    /// The width of a convex-hull part across horizontal direction `(dx, dy)`, metres.
    fn hull_width_m(object: &ObjectSpec, part: usize, (dx, dy): (f32, f32)) -> f32 {
        let PartShape::ConvexHull { points_m } = &object.parts[part].shape else {
            panic!("{}: the body is a convex hull", object.id)
        };
        let along = points_m.iter().map(|p| p[0] * dx + p[1] * dy);
        along.clone().fold(f32::NEG_INFINITY, f32::max) - along.fold(f32::INFINITY, f32::min)
    }

    /// The paper: the Helicopter and the Dragon "barely fit in the gripper". Their bodies (the heaviest
    /// part: the fuselage, the torso) are a few mm narrower than the opening across the closing direction
    /// that fits them best: docs/objects.md gives 4.2 and 5.2 mm of play.
    #[wasm_bindgen_test(unsupported = test)]
    fn the_helicopter_and_the_dragon_bodies_barely_fit() {
        let opening_m = GripperSpec::baxter(PadKind::Rubber).max_opening_m;
        for id in ["helicopter", "dragon"] {
            let object = grasp_bandit::objects::by_id(id).unwrap();
            let body = (0..object.parts.len())
                .max_by(|&a, &b| object.parts[a].mass_kg.total_cmp(&object.parts[b].mass_kg))
                .unwrap();
            assert!(object.parts[body].mass_kg > 0.5 * object.mass_kg(), "{id}: the body carries most of the mass");
            let narrowest_m = (0..ORIENTATIONS)
                .map(|o| hull_width_m(&object, body, closing_direction(o)))
                .fold(f32::INFINITY, f32::min);
            let play_m = opening_m - narrowest_m;
            assert!(
                (0.002..=0.007).contains(&play_m),
                "{id}: body {:.1} mm, play {:.1} mm",
                narrowest_m * 1e3,
                play_m * 1e3
            );
        }
    }
}
