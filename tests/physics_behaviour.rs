#![cfg(not(target_arch = "wasm32"))]
#![expect(clippy::print_stdout, reason = "each test prints the counts behind its bounds, for a run with --nocapture")]
//! The behaviours the paper reports (Section 4.2), as real simulated picks of the catalog's objects. Each
//! grasp runs 20 trials with servo noise, at the height a session's scan (seed 1) gives the cell; the
//! bounds leave room for the Bernoulli spread but fail if the behaviour does not come out of the dynamics.
//!
//! Two of the paper's behaviours do not come out with the gripper of Rethink's documents (rubber soft
//! tips, 30 % of 30 N, Baxter's shake at the SDK's speed ratio; docs/physics.md): the ruler gripped 4-6 cm
//! from its centre and the garlic press are held through the shake. They do come out of the earlier
//! model (a hard round 2 cm finger, a 0-90 mm stroke, a 15.8 m/s^2 shake from no source), which the tests keep as the
//! contrast: what makes them twist or shake out is the hard line contact and the violent shake.

use grasp_bandit::grasp::GraspCell;
use grasp_bandit::objects::by_id;
use grasp_bandit::scene::PadKind;
use grasp_bandit::session::perceived_model;
use grasp_bandit::trial::{pick, FailureReason, TrialRecord, TrialSettings};

const TRIALS: u64 = 20;

/// 20 picks at a cell with `settings`, at the grasp height the scan of a session with seed 1 gives it.
fn run_with(object: &str, ix: usize, iy: usize, o: usize, settings: &TrialSettings) -> Vec<TrialRecord> {
    let spec = by_id(object).unwrap();
    let grasp = GraspCell::new(ix, iy, o).unwrap();
    let height_m = perceived_model(&spec, 1).unwrap().height_m(ix, iy);
    (0..TRIALS).map(|seed| pick(&spec, grasp, height_m, settings, 1000 + seed, false).unwrap()).collect()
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

fn dropped_in_shake(records: &[TrialRecord]) -> usize {
    records.iter().filter(|r| r.reason == Some(FailureReason::DroppedInShake)).count()
}

/// The ruler lies along x, fingers close across it (orientation 2). With the rubber tips the torsional
/// friction of a 16 mm pad on its 4 mm edge (0.7 x 9 N x several mm, twice) is far above the 20 g ruler's
/// 0.01 N m at 5 cm: held everywhere. The old hard round finger meets the edge along a line, with almost
/// no lever against twisting, and the old shake twists it out off centre.
#[test]
fn ruler_twists_out_near_an_end_only_with_the_old_hard_round_fingers() {
    let centre = successes(&run("ruler", 10, 10, 2));
    let off_4cm = successes(&run("ruler", 14, 10, 2));
    let off_6cm = successes(&run("ruler", 4, 10, 2));
    let old = old_model();
    let old_centre = successes(&run_with("ruler", 10, 10, 2, &old));
    let old_off = successes(&run_with("ruler", 14, 10, 2, &old)) + successes(&run_with("ruler", 4, 10, 2, &old));
    println!(
        "ruler: rubber tips centre {centre}/20, 4 cm off {off_4cm}/20, 6 cm off {off_6cm}/20; \
         old model centre {old_centre}/20, 4 and 6 cm off {old_off}/40"
    );
    assert!(centre >= 15 && off_4cm >= 15 && off_6cm >= 15, "rubber tips: {centre}, {off_4cm}, {off_6cm}");
    assert!(old_centre >= 15, "old model, centre: {old_centre}/20");
    assert!(old_off * 3 <= old_centre * 2, "old model, off centre: {old_off}/40 against {old_centre}/20");
}

/// The 300 g metal press gripped across its handles or chamber: the Baxter shake (3.4 m/s^2) leaves it
/// in the rubber tips; the old shake (15.8 m/s^2) throws it out of the old hard round fingers.
#[test]
fn garlic_press_is_shaken_out_only_by_the_old_shake_and_fingers() {
    let mut held = 0;
    let (mut old_held, mut old_dropped) = (0, 0);
    for ix in [7, 10, 12] {
        held += successes(&run("garlic-press", ix, 10, 2));
        let old = run_with("garlic-press", ix, 10, 2, &old_model());
        old_held += successes(&old);
        old_dropped += dropped_in_shake(&old);
    }
    println!(
        "garlic press: rubber tips {held}/60 held; old model {old_held}/60 held, {old_dropped}/60 dropped in the shake"
    );
    assert!(held >= 40, "rubber tips held the press only {held}/60");
    assert!(old_held <= 12 && old_dropped >= 30, "old model: {old_held}/60 held, {old_dropped}/60 shaken out");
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

/// A longer step gives the outcomes of the default 1/240 s (docs/physics.md, "Step length"): at 1/60 s with
/// 8 substeps the finger symmetry correction is capped at what a step can realise (uncapped, the fingers
/// rattled the whiteout and the garlic press out in the shake: 0 of 20), and the guarded descent still
/// steps at 1/240 s (checked once per 1/60 s step it stopped 5 mm lower on the mug's rim and pressed it).
#[test]
fn a_sixtieth_of_a_second_step_holds_what_the_default_step_holds() {
    let long = TrialSettings { timestep_s: 1.0 / 60.0, solver_iterations: 8, ..TrialSettings::default() };
    for (object, ix, iy, o) in [("whiteout", 10, 10, 2), ("garlic-press", 10, 10, 2), ("mug", 9, 5, 2)] {
        let default = successes(&run(object, ix, iy, o));
        let at_60_hz = successes(&run_with(object, ix, iy, o, &long));
        assert!(
            default >= 18 && at_60_hz.abs_diff(default) <= 2,
            "{object} ({ix}, {iy}, {o}): {default} of {TRIALS} held at 1/240 s, {at_60_hz} at 1/60 s"
        );
    }
}
