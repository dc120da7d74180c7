//! The learning-session part of the wasm API under Node: bad input throws a JS `Error` and the module keeps
//! working; a session steps through real picks; the catalog entry and scan readings reach JS whole.
#![cfg(target_arch = "wasm32")]

use grasp_bandit::bandit::{Algorithm, Params};
use grasp_bandit::session::{PickEvent, SessionConfig};
use grasp_bandit::wasm::{self, LearningSession};
use tsify::{Ts, Tsify};
use wasm_bindgen::{JsCast, JsError, JsValue};
use wasm_bindgen_test::wasm_bindgen_test;

fn message(err: JsError) -> String {
    let value = JsValue::from(err);
    let err: js_sys::Error = value.dyn_into().expect("thrown value is a JS Error");
    err.message().into()
}

fn config(object: &str, seed: u64) -> SessionConfig {
    SessionConfig { object: object.into(), seed, ..SessionConfig::default() }
}

fn ts(config: SessionConfig) -> Ts<SessionConfig> {
    config.into_ts().unwrap()
}

/// A config object as JS would write it, possibly wrong.
fn junk(json: &str) -> Ts<SessionConfig> {
    Ts::new_unchecked(js_sys::JSON::parse(json).unwrap())
}

#[wasm_bindgen_test]
fn bad_session_input_throws_and_the_module_still_works() {
    let err = |r: Result<LearningSession, JsError>| message(r.err().expect("must throw"));
    assert!(err(LearningSession::new(ts(config("teapot", 1)))).contains("unknown object id `teapot`"));
    assert!(!err(LearningSession::new(junk(r#"{"object": "ruler", "algorithm": "greedy"}"#))).is_empty());
    assert!(!err(LearningSession::new(junk(r#"{"object": "ruler", "seed": -3}"#))).is_empty());
    let bad_k = SessionConfig { params: Params { k: 1.5, ..Params::PAPER }, ..config("ruler", 1) };
    assert!(err(LearningSession::new(ts(bad_k))).contains("k = 1.5"));
    assert!(message(wasm::object_spec("teapot").err().unwrap()).contains("unknown object id"));
    assert!(message(wasm::evaluate_object(ts(config("teapot", 1))).err().unwrap()).contains("unknown object id"));

    let mut session = LearningSession::new(ts(config("whiteout", 4))).unwrap();
    assert!(message(session.check_arm(1764.0, 1.0, None).err().unwrap()).contains("arm"));
    assert!(message(session.check_arm(3.0, -1.0, None).err().unwrap()).contains("picks"));
    // After all those errors the module still runs real picks.
    let event: PickEvent = session.step(true).unwrap().expect("a first pick").to_rust().unwrap();
    assert_eq!(event.arm, session.prior_best_arm());
    assert!(event.record.poses.as_ref().is_some_and(|p| !p.is_empty()), "poses for the animation");
    assert_eq!(session.training().unwrap().to_rust().unwrap().picks, 1);
    assert_eq!(session.successes()[event.arm] + session.failures()[event.arm], 1);
    let mean = session.posterior_means()[event.arm];
    assert_eq!(mean, if event.record.success { 2.0 / 3.0 } else { 1.0 / 3.0 });
}

#[wasm_bindgen_test]
fn the_catalog_entry_and_the_readings_reach_js() {
    let spec = wasm::object_spec("round-salt-shaker").unwrap().to_rust().unwrap();
    assert_eq!(spec, grasp_bandit::objects::by_id("round-salt-shaker").unwrap());
    let session = LearningSession::new(ts(SessionConfig { algorithm: Algorithm::Ocb, ..config("ruler", 2) })).unwrap();
    let scan = session.scan();
    let points = scan.reading_points();
    assert_eq!(points.len(), 3 * scan.readings());
    assert_eq!(scan.depth_weights().len(), scan.depth_map().len());
    assert_eq!(scan.best_arm(), session.prior_best_arm());
}
