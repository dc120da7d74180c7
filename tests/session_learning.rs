//! The learning session and the evaluation protocol on real simulated picks.

use grasp_bandit::bandit::{Algorithm, Decision, OutcomeKind};
use grasp_bandit::evaluation::{evaluate_object, Block, CHECK_PICKS};
use grasp_bandit::grasp::GraspCell;
use grasp_bandit::objects;
use grasp_bandit::session::{CheckRound, LearningSession, SessionConfig, SessionError};
use grasp_bandit::trial::{self, Count};
use wasm_bindgen_test::wasm_bindgen_test;

fn config(object: &str, seed: u64) -> SessionConfig {
    SessionConfig { object: object.into(), seed, ..SessionConfig::default() }
}

#[wasm_bindgen_test(unsupported = test)]
fn each_step_is_one_real_pick_seen_by_the_bandit() {
    let mut session = LearningSession::new(config("whiteout", 3)).unwrap();
    // PCB's first pull is the arm the prior likes best.
    let first = session.step(false).unwrap().expect("a fresh session has a next arm");
    assert_eq!(first.arm, session.prior_best_arm());
    assert_eq!(first.index, 0);
    let state = session.bandit().arm(first.arm).unwrap();
    assert_eq!((state.successes, state.failures), if first.record.success { (1, 0) } else { (0, 1) });
    if !first.record.success {
        // The authors' rule: one failure with no success rejects the arm.
        assert_eq!(state.decision, Decision::Reject);
    }
    assert_eq!(session.training().picks, 1);
}

#[wasm_bindgen_test(unsupported = test)]
fn a_session_ends_with_a_decision_within_the_budget() {
    let mut session = LearningSession::new(config("garlic-press", 11)).unwrap();
    let outcome = session.run_to_decision().unwrap();
    let picks = session.picks().len() as u32;
    assert!(picks >= 1 && picks <= session.config().params.max_tries);
    assert_eq!(session.step(false).unwrap(), None, "no pick after the decision");
    match outcome.kind {
        // Accepted: the last pick accepted the arm it pulled.
        OutcomeKind::Accepted => assert_eq!(session.picks().last().unwrap().arm, outcome.arm),
        OutcomeKind::Budget => assert_eq!(picks, session.config().params.max_tries),
        OutcomeKind::Exhausted => {}
    }
    assert!(session.picks().iter().any(|p| p.arm == outcome.arm), "the returned arm was tried");
}

#[wasm_bindgen_test(unsupported = test)]
fn sessions_are_deterministic_in_their_seed() {
    let run = |seed| {
        let mut s =
            LearningSession::new(SessionConfig { algorithm: Algorithm::Thompson, ..config("mug", seed) }).unwrap();
        for _ in 0..4 {
            s.step(false).unwrap();
        }
        s.picks().iter().map(|p| (p.arm, p.record.success)).collect::<Vec<_>>()
    };
    assert_eq!(run(5), run(5));
}

#[wasm_bindgen_test(unsupported = test)]
fn bad_configurations_are_errors_not_panics() {
    assert!(matches!(LearningSession::new(config("teapot", 0)), Err(SessionError::Object(_))));
    let mut bad = config("ruler", 0);
    bad.params.k = 1.5;
    assert!(matches!(LearningSession::new(bad), Err(SessionError::Bandit(_))));
    let mut bad = config("ruler", 0);
    bad.trial.servo_noise_m = f32::NAN;
    assert!(matches!(LearningSession::new(bad), Err(SessionError::Trial(_))));
    let session = LearningSession::new(config("ruler", 0)).unwrap();
    assert!(matches!(session.check_arm(1764, 1, CheckRound::Prior), Err(SessionError::Grasp(_))));
}

#[test]
fn the_protocol_counts_ten_checks_and_keeps_a_grasp_accepted_at_once() {
    let object = objects::by_id("whiteout").unwrap();
    let r = evaluate_object(&object, &config("ignored", 2)).unwrap();
    assert_eq!(r.prior.picks, CHECK_PICKS);
    assert_eq!(r.marginal.picks, CHECK_PICKS);
    assert!(r.training.picks >= 1 && r.training.picks <= 50);
    if r.block == Block::NoChange {
        assert_eq!(r.training, Count { successes: 3, picks: 3 });
        assert_eq!(r.marginal, r.prior, "the top block keeps its grasp and reports one round of 10");
        assert_eq!(r.decision.arm, r.prior_arm);
    }
    assert_eq!(r.paper.unwrap().prior, Count { successes: 10, picks: 10 }, "the paper's Whiteout row");
}

#[test]
fn the_marginal_round_draws_its_own_seeds_even_at_the_priors_arm() {
    // When training explored and still ended on the prior's arm (outside the top block), the
    // Marginal picks must be a new round, not the Prior picks again.
    for arm in [0, 878, 1763] {
        for pick in 0..CHECK_PICKS {
            assert_ne!(CheckRound::Prior.seed(1, arm, pick), CheckRound::Marginal.seed(1, arm, pick));
        }
    }
    let prior: Vec<u64> = (0..CHECK_PICKS).map(|i| CheckRound::Prior.seed(1, 878, i)).collect();
    let marginal: Vec<u64> = (0..CHECK_PICKS).map(|i| CheckRound::Marginal.seed(1, 878, i)).collect();
    assert!(prior.iter().all(|s| !marginal.contains(s)));
}

#[wasm_bindgen_test(unsupported = test)]
fn check_picks_are_the_trials_their_seeds_give_alone() {
    // A check's picks share one set of the object's shapes and, for the transparent pitcher, its visible
    // share (which widens the servo error): each must still be the trial its seed gives on its own. Arm
    // 374 holds 4 of 8 in the oracle map, so the count tells seeds apart.
    let session = LearningSession::new(config("clear-pitcher", 1)).unwrap();
    let (arm, picks) = (374, 6);
    let cell = GraspCell::from_arm(arm).unwrap();
    let height_m = session.perception().model.height_m(cell.ix, cell.iy);
    let settings = &session.config().trial;
    let successes = (0..picks)
        .filter(|&i| {
            let seed = CheckRound::Marginal.seed(1, arm, i);
            trial::pick(session.object(), cell, height_m, settings, seed, false).unwrap().success
        })
        .count() as u32;
    assert!(successes > 0 && successes < picks, "a grasp that sometimes holds: {successes} of {picks}");
    assert_eq!(session.check_arm(arm, picks, CheckRound::Marginal).unwrap(), Count { successes, picks });
}

/// `next_arm` shows the arm the next step pulls, for every algorithm (Thompson draws its choice: asking
/// twice must not draw again), and `None` once the search has ended.
#[wasm_bindgen_test(unsupported = test)]
fn next_arm_is_the_arm_the_next_step_pulls() {
    for algorithm in [Algorithm::Pcb, Algorithm::Thompson, Algorithm::Hdoc] {
        let mut session = LearningSession::new(SessionConfig { algorithm, ..config("ruler", 5) }).unwrap();
        for _ in 0..6 {
            let shown = session.next_arm();
            assert_eq!(session.next_arm(), shown, "{algorithm:?}: asking twice");
            match session.step(false).unwrap() {
                Some(event) => assert_eq!(Some(event.arm), shown, "{algorithm:?}"),
                None => {
                    assert_eq!(shown, None, "{algorithm:?}: an arm shown after the decision");
                    break;
                }
            }
        }
    }
}
