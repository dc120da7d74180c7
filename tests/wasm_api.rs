//! The wasm API under Node (`wasm-pack test --node`): every entry point with bad input throws a JS `Error`
//! whose message names the argument or field, the value and what is allowed, and the module keeps working
//! afterwards (a panic would have killed it). Config objects may leave out any field.
//! wasm-only: natively the JS API does not exist.
#![cfg(target_arch = "wasm32")]

use grasp_bandit::bandit::{Params, PolicyTable};
use grasp_bandit::study::StudyReport;
use grasp_bandit::wasm::{self, BanditSession};
use wasm_bindgen::{JsCast, JsError, JsValue};
use wasm_bindgen_test::wasm_bindgen_test;

/// The message of a thrown error, checking that it is a real JS `Error`.
fn message(err: JsError) -> String {
    let value = JsValue::from(err);
    let err: js_sys::Error = value.dyn_into().expect("thrown value is a JS Error");
    err.message().into()
}

/// A JS value written as JSON, as an untyped JS caller may pass it.
fn js(json: &str) -> JsValue {
    js_sys::JSON::parse(json).unwrap()
}

fn num(v: f64) -> JsValue {
    JsValue::from_f64(v)
}

#[wasm_bindgen_test]
fn grid_info_matches_the_core() {
    let info = wasm::grid_info().unwrap().to_rust().unwrap();
    assert_eq!((info.grid_cells, info.orientations, info.arm_count), (21, 4, 1764));
}

#[wasm_bindgen_test]
fn arm_mapping_round_trips() {
    for arm in [0usize, 1, 882, 1763] {
        let g = wasm::arm_to_grasp(num(arm as f64)).unwrap().to_rust().unwrap();
        assert_eq!(g.arm, arm);
        let back = wasm::grasp_to_arm(num(g.ix as f64), num(g.iy as f64), num(g.orientation as f64)).unwrap();
        assert_eq!(back, arm);
    }
    let centre = wasm::arm_to_grasp(num(882.0)).unwrap().to_rust().unwrap();
    assert_eq!((centre.ix, centre.iy, centre.orientation, centre.x_m, centre.y_m), (10, 10, 2, 0.0, 0.0));
}

#[wasm_bindgen_test]
fn bad_input_throws_errors_and_the_module_survives() {
    let cases: Vec<(Result<(), JsError>, &str)> = vec![
        (wasm::arm_to_grasp(num(-1.0)).map(drop), "arm must be a whole number from 0 to 1763, got -1"),
        (wasm::arm_to_grasp(num(1.5)).map(drop), "arm must be a whole number from 0 to 1763, got 1.5"),
        (wasm::arm_to_grasp(num(f64::NAN)).map(drop), "arm must be a whole number from 0 to 1763, got NaN"),
        (wasm::arm_to_grasp(JsValue::from_str("5")).map(drop), "arm must be a whole number from 0 to 1763, got \"5\""),
        (wasm::arm_to_grasp(JsValue::UNDEFINED).map(drop), "arm must be a whole number from 0 to 1763, got undefined"),
        (wasm::arm_to_grasp(num(1764.0)).map(drop), "arm must be a whole number from 0 to 1763, got 1764"),
        (wasm::grasp_to_arm(num(21.0), num(0.0), num(0.0)).map(drop), "ix must be a whole number from 0 to 20, got 21"),
        (wasm::grasp_to_arm(num(0.0), num(-3.0), num(0.0)).map(drop), "iy must be a whole number from 0 to 20, got -3"),
        (
            wasm::grasp_to_arm(num(0.0), num(0.0), num(4.0)).map(drop),
            "orientation must be a whole number from 0 to 3, got 4",
        ),
    ];
    for (result, expected) in cases {
        let msg = message(result.expect_err(expected));
        assert!(msg.contains(expected), "message {msg:?} should contain {expected:?}");
    }
    // Still alive and correct.
    assert_eq!(wasm::grasp_to_arm(num(10.0), num(10.0), num(2.0)).unwrap(), 882);
}

#[wasm_bindgen_test]
fn every_entry_point_rejects_bad_input_and_the_module_still_works() {
    let prior = js("[0.9, 0.5, 0.1]");
    let mut session = BanditSession::new("pcb".into(), JsValue::UNDEFINED, prior.clone(), num(1.0)).unwrap();
    let first = session.next_arm().unwrap();
    let new = |algorithm: &str, params: &str, prior: &str, seed: JsValue| {
        BanditSession::new(algorithm.into(), js(params), js(prior), seed).map(drop)
    };
    let cases: Vec<(Result<(), JsError>, &str)> = vec![
        (wasm::policy_table(js(r#""table please""#)).map(drop), "request must be an object, got \"table please\""),
        (wasm::policy_table(js(r#"{"k": 2}"#)).map(drop), "request.k must be in (0, 1), got 2"),
        (wasm::policy_table(js(r#"{"kk": 0.5}"#)).map(drop), "request has no field \"kk\"; its fields are k,"),
        (wasm::replay(js(r#"{"algorithm": "pcb"}"#)).map(drop), "request.prior must be given (it has no default)"),
        (wasm::replay(JsValue::UNDEFINED).map(drop), "request must be an object with prior and outcomes"),
        (wasm::replay(js(r#"{"prior":[0.5,0.5],"outcomes":[[1]]}"#)).map(drop), "2 prior entries but 1 outcome lists"),
        (
            wasm::replay(js(r#"{"prior":[0.5,"x"],"outcomes":[[1],[0]]}"#)).map(drop),
            "request.prior[1] must be a number",
        ),
        (new("greedy", "{}", "[0.5]", num(0.0)), "algorithm must be one of \"pcb\", \"ocb\","),
        (
            BanditSession::new(num(3.0), JsValue::UNDEFINED, js("[0.5]"), JsValue::UNDEFINED).map(drop),
            "algorithm must be a string, got 3",
        ),
        (new("pcb", "{}", "[0.5, -2]", num(0.0)), "prior[1] must be finite and in [0, 1], got -2"),
        (new("pcb", "{}", "[]", num(0.0)), "prior must hold at least one arm, got an empty array"),
        (new("pcb", "{}", r#"[0.5, "high"]"#, num(0.0)), "prior[1] must be a number, got \"high\""),
        (new("pcb", "{}", "{}", num(0.0)), "prior must be an array of numbers"),
        (new("pcb", "{}", "[0.5]", num(-1.0)), "seed must be a whole number >= 0"),
        (new("pcb", "{}", "[0.5]", num(2f64.powi(60))), "larger Numbers are not exact in JS"),
        (new("pcb", r#"{"k": "high"}"#, "[0.5]", num(0.0)), "params.k must be a number, got \"high\""),
        (new("pcb", r#"{"max_tries": 1.5}"#, "[0.5]", num(0.0)), "params.max_tries must be a whole number from 0"),
        (session.observe(num((first + 1) as f64), true.into()), "was observed but the algorithm asked for arm 0"),
        (session.observe(num(-1.0), true.into()), "arm must be a whole number from 0 to 2, got -1"),
        (session.observe(num(first as f64), JsValue::from_str("yes")), "success must be true or false, got \"yes\""),
        (session.arm(num(3.0)).map(drop), "arm must be a whole number from 0 to 2, got 3"),
        (wasm::run_study(js(r#"{"runs": 0}"#), JsValue::UNDEFINED).map(drop), "config.runs must be at least 1, got 0"),
        (
            wasm::run_study(js(r#"{"runs": -5}"#), JsValue::UNDEFINED).map(drop),
            "config.runs must be a whole number from 0 to",
        ),
        (
            wasm::run_study(js(r#"{"family": "paper21"}"#), JsValue::UNDEFINED).map(drop),
            r#"one of "paper20", "uniform50""#,
        ),
        (wasm::run_study(js(r#"{"runs": 1}"#), num(5.0)).map(drop), "progress must be a function, got 5"),
        (wasm::scan("no-such-object".into(), num(1.0)).map(drop), "objectId must be one of \"brush\","),
        (wasm::scan(JsValue::UNDEFINED, num(1.0)).map(drop), "objectId must be a string, got undefined"),
        (wasm::scan("ruler".into(), num(0.5)).map(drop), "seed must be a whole number >= 0"),
        (
            wasm::pick_trial("no-such-object".into(), num(0.0), num(1.0), JsValue::UNDEFINED).map(drop),
            "got \"no-such-object\"",
        ),
        (
            wasm::pick_trial("ruler".into(), num(1764.0), num(1.0), JsValue::UNDEFINED).map(drop),
            "arm must be a whole number from 0 to 1763",
        ),
        (
            wasm::pick_many("ruler".into(), num(882.0), num(1.0), num(1.5), JsValue::UNDEFINED).map(drop),
            "trials must be a whole number",
        ),
        // Partial trial settings: a wrong type or a refused value names its field, as the CLI's --trial does.
        (
            wasm::pick_many("ruler".into(), num(882.0), num(1.0), num(1.0), js(r#"{"grip_force_n": "4.5"}"#)).map(drop),
            "trial.grip_force_n must be a number, got \"4.5\"",
        ),
        (
            wasm::pick_trial("ruler".into(), num(882.0), num(1.0), js(r#"{"speed_ratio": 1.6}"#)).map(drop),
            "trial.speed_ratio must be above 0 and at most 1, got 1.6",
        ),
        (
            wasm::pick_trial("ruler".into(), num(882.0), num(1.0), js(r#"{"grip_force": 30}"#)).map(drop),
            "trial has no field \"grip_force\"",
        ),
        (wasm::object_spec("no-such-object".into()).map(drop), "id must be one of \"brush\","),
        (wasm::object_spec(JsValue::UNDEFINED).map(drop), "id must be a string, got undefined"),
    ];
    for (result, expected) in cases {
        let msg = message(result.expect_err(expected));
        assert!(msg.contains(expected), "message {msg:?} should contain {expected:?}");
        assert!(!msg.contains("grasp_bandit::") && !msg.contains("Some("), "a Rust-ism in {msg:?}");
    }
    // The module and the session that saw bad input still work.
    session.observe(num(first as f64), true.into()).unwrap();
    assert_eq!(session.pulls(), 1);
    assert_eq!(wasm::objects().unwrap().len(), wasm::object_ids().len());
    let table: PolicyTable = wasm::policy_table(js(r#"{"max_count": 3}"#)).unwrap().to_rust().unwrap();
    assert_eq!(table.table.len(), 4);
}

#[wasm_bindgen_test]
fn configs_take_the_defaults_for_what_they_leave_out() {
    // A partial request equals the full one with the defaults written out.
    let partial = wasm::policy_table(js(r#"{"k": 0.8}"#)).unwrap().to_rust().unwrap();
    let full = wasm::policy_table(js(r#"{"k": 0.8, "accept": 0.7, "reject": 0.95, "epsilon": 0.2, "max_count": 8}"#))
        .unwrap()
        .to_rust()
        .unwrap();
    assert_eq!(partial, full);
    assert_eq!(wasm::policy_table(JsValue::UNDEFINED).unwrap().to_rust().unwrap().table.len(), 9);
    let report: StudyReport =
        wasm::run_study(js(r#"{"runs": 3, "seed": 1, "params": {"k": 0.8}}"#), JsValue::UNDEFINED)
            .unwrap()
            .to_rust()
            .unwrap();
    assert_eq!((report.runs, report.seed, report.family.name()), (3, 1, "paper20"));
    // A BigInt seed beyond 2^53 reaches the core whole and comes back as a BigInt.
    let config = js_sys::Object::new();
    js_sys::Reflect::set(&config, &"runs".into(), &num(1.0)).unwrap();
    let big = js_sys::BigInt::from(u64::MAX - 1);
    js_sys::Reflect::set(&config, &"seed".into(), &big).unwrap();
    let report = JsValue::from(wasm::run_study(config.into(), JsValue::UNDEFINED).unwrap());
    let seed = js_sys::Reflect::get(&report, &"seed".into()).unwrap();
    assert!(seed.is_bigint() && u64::try_from(seed).unwrap() == u64::MAX - 1);
    // BanditSession takes partial params and a BigInt seed.
    let params = js(r#"{"max_tries": 2}"#);
    let mut session = BanditSession::new("thompson".into(), params, js("[0.5, 0.5]"), big.into()).unwrap();
    while let Some(arm) = session.next_arm() {
        session.observe(num(arm as f64), false.into()).unwrap();
    }
    assert_eq!(session.pulls(), Params { max_tries: 2, ..Params::PAPER }.max_tries);
}

#[wasm_bindgen_test]
fn a_session_runs_to_a_decision_with_per_arm_state() {
    // Arm 0 always succeeds: PCB, trying the highest prior first, accepts it.
    let mut session =
        BanditSession::new("pcb".into(), JsValue::UNDEFINED, js("[0.9, 0.5, 0.1]"), JsValue::UNDEFINED).unwrap();
    while let Some(arm) = session.next_arm() {
        session.observe(num(arm as f64), (arm == 0).into()).unwrap();
        assert_eq!(session.successes().len(), 3);
        assert!(session.pulls() <= 50);
    }
    let decision = session.decision().unwrap().unwrap().to_rust().unwrap();
    assert_eq!(decision.arm, 0);
    assert_eq!(session.successes()[0], session.pulls());
    assert_eq!(session.failures(), vec![0, 0, 0]);
}

/// `pickMany`'s partial trial settings reach the trial: the records are the core's under the same settings
/// (the defaults for the fields left out), and they differ from the default settings' records.
#[wasm_bindgen_test]
fn partial_trial_settings_change_the_picks() {
    use grasp_bandit::grasp::GraspCell;
    use grasp_bandit::trial::{PickReport, TrialSettings};
    let many = |trial: JsValue| -> PickReport {
        wasm::pick_many("ruler".into(), num(882.0), num(1.0), num(4.0), trial).unwrap().to_rust().unwrap()
    };
    // 0.05 N a finger: the pads' friction (about 0.07 N) cannot carry the 34 g ruler's 0.33 N (0.5 N still
    // holds it).
    let weak = many(js(r#"{"grip_force_n": 0.05}"#));
    let default = many(JsValue::UNDEFINED);
    assert_ne!(weak, default, "a 0.05 N grip changed nothing");
    let object = grasp_bandit::objects::by_id("ruler").unwrap();
    let grasp = GraspCell::from_arm(882).unwrap();
    let height_m = grasp_bandit::session::perceived_height_m(&object, 1, grasp).unwrap();
    let settings = TrialSettings { grip_force_n: 0.05, ..TrialSettings::default() };
    assert_eq!(weak, grasp_bandit::trial::pick_many(&object, grasp, height_m, &settings, 1, 4).unwrap());
}
