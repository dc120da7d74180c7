#![cfg(not(target_arch = "wasm32"))]
#![expect(clippy::print_stdout, reason = "each test prints the counts behind its bounds, for a run with --nocapture")]
//! The behaviours the paper reports (Section 4.2), as real simulated picks of the catalog's objects. Each
//! grasp runs 20 trials with the real robot's scatter (servo error, placement, pad friction), at the height
//! a session's scan (seed 1) gives the cell; the bounds pin what the dynamics give and fail if a behaviour
//! stops coming out of them.
//!
//! The garlic press twists out of grasps far from its centre of mass, the triangle block's slopes and the
//! salt shaker's dome fail where its parallel faces and handle hold, and the big syringe's bulb holds
//! better for its give. The ruler of the catalog (a 34 g wooden 12-inch ruler, docs/objects.md) does not
//! twist out at the grid's farthest grasp, 7 cm from its centre: its weight's moment there is below what
//! the two pads' patches resist (docs/physics.md, "The paper's behaviours"); the same ruler three times as
//! heavy does, as in Figure 1, which the test keeps as the contrast.

use grasp_bandit::grasp::GraspCell;
use grasp_bandit::objects::{by_id, ObjectOverride, ObjectSpec};
use grasp_bandit::scene::PadKind;
use grasp_bandit::session::perceived_model;
use grasp_bandit::trial::{pick, FailureReason, TrialRecord, TrialSettings};

const TRIALS: u64 = 20;

/// 20 picks at a cell with `settings`, at the grasp height the scan of a session with seed 1 gives it.
fn run_with(object: &str, ix: usize, iy: usize, o: usize, settings: &TrialSettings) -> Vec<TrialRecord> {
    run_spec(&by_id(object).unwrap(), ix, iy, o, settings)
}

/// The same for an object spec (a catalog object changed by the test).
fn run_spec(spec: &ObjectSpec, ix: usize, iy: usize, o: usize, settings: &TrialSettings) -> Vec<TrialRecord> {
    let grasp = GraspCell::new(ix, iy, o).unwrap();
    let height_m = perceived_model(spec, 1).unwrap().height_m(ix, iy);
    (0..TRIALS).map(|seed| pick(spec, grasp, height_m, settings, 1000 + seed, false).unwrap()).collect()
}

fn run(object: &str, ix: usize, iy: usize, o: usize) -> Vec<TrialRecord> {
    run_with(object, ix, iy, o, &TrialSettings::default())
}

/// The earlier model: hard round fingers and the old shake, whose 0.25 s cosine half-strokes peaked at
/// 1.26 m/s and 15.8 m/s^2: here the full speed ratio (1.25 m/s) and a 15.8 m/s^2 limit, 0.24 s.
fn old_model() -> TrialSettings {
    TrialSettings { pad: PadKind::HardRound, speed_ratio: 1.0, arm_accel_m_s2: 15.8, ..TrialSettings::default() }
}

fn successes(records: &[TrialRecord]) -> usize {
    records.iter().filter(|r| r.success).count()
}

/// The ruler lies along x, fingers close across its 25.4 mm width (orientation 2). Gripped 7 cm from its
/// centre (cells 3 and 17, the grid's farthest), the 34 g ruler's weight turns it by 0.023 N m (0.033 N m
/// at the lift's 4 m/s^2), below the 0.055 N m that two pads' patches resist on its 6.35 mm edge (0.7 x
/// 9 N x 4.4 mm, twice): held as at its centre. At three times the mass (a 102 g ruler) the far grasps
/// twist out on the lift or in the shake and the centre still holds: Figure 1's behaviour, at a mass the
/// catalog's ruler does not have. The old hard round fingers, a line contact, twist it out off centre.
#[test]
fn ruler_twists_out_near_an_end_only_when_heavier_than_the_catalog_ruler() {
    let centre = successes(&run("ruler", 10, 10, 2));
    let far = successes(&run("ruler", 3, 10, 2)) + successes(&run("ruler", 17, 10, 2));
    // The demo's "what if" (ObjectOverride): every part's mass times 3, the centre of mass where it was.
    let heavy = ObjectOverride { mass_factor: 3.0 }.apply(&by_id("ruler").unwrap()).unwrap();
    let s = TrialSettings::default();
    let heavy_centre = successes(&run_spec(&heavy, 10, 10, 2, &s));
    let heavy_far = successes(&run_spec(&heavy, 3, 10, 2, &s)) + successes(&run_spec(&heavy, 17, 10, 2, &s));
    let old = old_model();
    let old_centre = successes(&run_with("ruler", 10, 10, 2, &old));
    let old_off = successes(&run_with("ruler", 14, 10, 2, &old)) + successes(&run_with("ruler", 4, 10, 2, &old));
    println!(
        "ruler: centre {centre}/20, 7 cm off {far}/40; three times as heavy: centre {heavy_centre}/20, \
         7 cm off {heavy_far}/40; old model centre {old_centre}/20, 4 and 6 cm off {old_off}/40"
    );
    assert!(centre >= 18 && far >= 36, "the catalog's ruler: centre {centre}/20, 7 cm off {far}/40");
    assert!(heavy_centre >= 18 && heavy_far <= 8, "heavier: centre {heavy_centre}/20, 7 cm off {heavy_far}/40");
    assert!(old_centre >= 15 && old_off * 3 <= old_centre * 2, "old model: {old_centre}/20, {old_off}/40");
}

/// The 365 g press lies along x with its mass at the chamber end (centre of mass at x = -31 mm, near cell
/// 7). Across the closed handles near it (cells 7-12) it holds; further out along the handles (cells
/// 14 and 16, 7 and 9 cm from the centre of mass) its weight twists it out of the pads on the lift or in the
/// shake, the paper's "frequently shook the press out"; the chamber, 4.2 mm inside the opening, is often
/// missed.
#[test]
fn garlic_press_twists_out_of_grasps_far_from_its_hopper() {
    let near: usize = [7, 10, 12].iter().map(|&ix| successes(&run("garlic-press", ix, 10, 2))).sum();
    let far_records: Vec<TrialRecord> = [14, 16].iter().flat_map(|&ix| run("garlic-press", ix, 10, 2)).collect();
    let far = successes(&far_records);
    let far_out = far_records
        .iter()
        .filter(|r| matches!(r.reason, Some(FailureReason::SlippedOnLift | FailureReason::DroppedInShake)))
        .count();
    let chamber = successes(&run("garlic-press", 4, 10, 2));
    println!(
        "garlic press: near the hopper {near}/60; far on the handles {far}/40 ({far_out} twisted or shaken out); \
         chamber {chamber}/20"
    );
    assert!(near >= 54, "near the centre of mass held only {near}/60");
    assert!(far <= 4 && far_out >= 36, "far on the handles: {far}/40 held, {far_out} twisted or shaken out");
    assert!((1..=15).contains(&chamber), "the chamber's 4.2 mm of play: {chamber}/20");
}

/// The big syringe lies along x, bulb at -x (cells 3-5), its clear barrel further on. Near the bulb's end
/// (cells 4 and 5), where its 44 mm section narrows to the opening, the bulb's give lets the pads close on
/// it more often than a rigid bulb of the same shape ("a grasp which consistently deformed the bulb into a
/// grippable shape"); the barrel, 8.2 mm inside the opening, holds at rates between 0 and 1 (servo error
/// grown for the poorly seen syringe, placement and friction).
#[test]
fn big_syringe_bulb_holds_more_for_its_give() {
    let soft: usize = [4, 5].iter().map(|&ix| successes(&run("big-syringe", ix, 10, 2))).sum();
    let mut rigid = by_id("big-syringe").unwrap();
    rigid.parts.iter_mut().for_each(|p| p.compliance_m_per_n = 0.0);
    let s = TrialSettings::default();
    let hard: usize = [4, 5].iter().map(|&ix| successes(&run_spec(&rigid, ix, 10, 2, &s))).sum();
    let barrel = successes(&run("big-syringe", 10, 10, 2));
    println!("big syringe: bulb {soft}/40 with its give, {hard}/40 rigid; barrel {barrel}/20");
    assert!(soft > hard, "the bulb's give: {soft}/40 against {hard}/40 rigid");
    assert!(soft <= 30, "the bulb held {soft}/40");
    assert!((4..=18).contains(&barrel), "the barrel: {barrel}/20");
}

/// The round salt shaker's dome cannot be held; its flat handle at +x can.
#[test]
fn round_salt_shaker_dome_fails_where_its_handle_works() {
    let dome = successes(&run("round-salt-shaker", 8, 10, 2)) + successes(&run("round-salt-shaker", 8, 10, 0));
    let handle = successes(&run("round-salt-shaker", 15, 10, 2));
    println!("round salt shaker: dome {dome}/40, handle {handle}/20");
    assert!(dome <= 4, "the dome held {dome}/40");
    assert!(handle >= 12, "the handle held only {handle}/20");
}

/// The triangle block's prism axis runs along y: fingers closing along y meet its parallel end faces
/// (34.9 mm apart, 3.3 mm inside the 38.2 mm opening: the servo error often lands a pad on the block,
/// as with the paper's objects that "barely fit") and hold; closing along x or diagonally they slide on
/// the 45-degree roof faces and pinch it out.
#[test]
fn triangle_block_holds_only_on_faces_parallel_to_the_fingers() {
    let parallel = successes(&run("triangle-block", 10, 10, 2));
    let sloped = successes(&run("triangle-block", 10, 10, 0));
    let diagonal = successes(&run("triangle-block", 10, 10, 1));
    println!("triangle block: parallel faces {parallel}/20, sloped {sloped}/20, diagonal {diagonal}/20");
    assert_eq!(parallel, TRIANGLE_PARALLEL_FACES_HELD, "parallel faces held {parallel}/20");
    assert_eq!((sloped, diagonal), (0, 0), "never on its slopes: sloped {sloped}/20, diagonal {diagonal}/20");
}

/// "its parallel faces fit with 3.3 mm of play and hold in 10 of 20 picks" (README.md, the triangle block's
/// row; docs/physics.md, Table 1's reasons and the paper's behaviours, which add "and never on its slopes"):
/// the count the physics gives at trial seeds 1000-1019, asserted exactly, so a change that moves it must
/// restate those sentences with the new count.
const TRIANGLE_PARALLEL_FACES_HELD: usize = 10;

/// A longer step gives about the outcomes of the default 1/240 s (docs/physics.md, "Step length"): at 1/60 s
/// with 8 substeps the finger symmetry correction is capped at what a step can realise (uncapped, the
/// fingers rattled the whiteout and the garlic press out in the shake: 0 of 20), and the guarded descent
/// still steps at 1/240 s (checked once per 1/60 s step it stopped 5 mm lower on the mug's rim and pressed
/// it). With the placement scatter the mug's rim is held in 16 of 20 at 1/60 s against 20 at 1/240 s
/// (measured): the long step is a cheaper approximation, not the default.
#[test]
fn a_sixtieth_of_a_second_step_holds_what_the_default_step_holds() {
    let long = TrialSettings { timestep_s: 1.0 / 60.0, solver_iterations: 8, ..TrialSettings::default() };
    let cases = [("whiteout", 10, 10, 2, 2), ("garlic-press", 10, 10, 2, 2), ("mug", 9, 5, 2, 4)];
    for (object, ix, iy, o, tolerance) in cases {
        let default = successes(&run(object, ix, iy, o));
        let at_60_hz = successes(&run_with(object, ix, iy, o, &long));
        assert!(
            default >= 18 && at_60_hz.abs_diff(default) <= tolerance,
            "{object} ({ix}, {iy}, {o}): {default} of {TRIALS} held at 1/240 s, {at_60_hz} at 1/60 s"
        );
    }
}
