//! The oracle bandit in wasm: the JS entry point gives the core's report for the same request, the stepped
//! JS session the core's session (in grasp arm ids), `oracleMap` the core's map, and bad input throws a JS
//! `Error` (the module keeps working).
#![cfg(target_arch = "wasm32")]

use grasp_bandit::bandit::{Algorithm, Outcome};
use grasp_bandit::evaluation::oracle_bandit::{
    self, OracleBanditConfig, OracleBanditReport, OracleBanditRequest, OracleBench, OracleMap,
};
use grasp_bandit::grasp::ARM_COUNT;
use grasp_bandit::wasm::oracle::{
    oracle_bandit as js_oracle_bandit, oracle_map, JsOracleBench, OracleMapInfo, OraclePullEvent, OracleRunResult,
};
use std::ops::ControlFlow;
use tsify::Tsify;
use wasm_bindgen::{JsCast, JsValue};
use wasm_bindgen_test::wasm_bindgen_test;

fn request(ids: &[&str], runs: u32) -> OracleBanditRequest {
    let maps = ids
        .iter()
        .map(|id| {
            let text = match *id {
                "ruler" => include_str!("../data/oracle/ruler.json"),
                "triangle-block" => include_str!("../data/oracle/triangle-block.json"),
                _ => unreachable!("a map the test includes"),
            };
            serde_json::from_str(text).unwrap()
        })
        .collect();
    let config = OracleBanditConfig {
        algorithms: vec![Algorithm::Pcb, Algorithm::NeighbourPcb],
        runs,
        ..OracleBanditConfig::default()
    };
    OracleBanditRequest { maps, config }
}

fn message(err: wasm_bindgen::JsError) -> String {
    let value = JsValue::from(err);
    let err: js_sys::Error = value.dyn_into().expect("thrown value is a JS Error");
    err.message().into()
}

#[wasm_bindgen_test]
fn the_js_entry_point_is_the_core() {
    let r = request(&["ruler", "triangle-block"], 3);
    let expected = oracle_bandit::oracle_bandit(&r, &mut |_, _| ControlFlow::Continue(())).unwrap();
    let report: OracleBanditReport =
        js_oracle_bandit(r.into_ts().unwrap().into(), JsValue::UNDEFINED).unwrap().to_rust().unwrap();
    assert_eq!(report, expected);
    assert_eq!(report.algorithms[1].algorithm, Algorithm::NeighbourPcb);
}

#[wasm_bindgen_test]
fn bad_requests_throw_and_the_module_still_works() {
    let one = request(&["ruler"], 3);
    assert!(message(js_oracle_bandit(one.into_ts().unwrap().into(), JsValue::UNDEFINED).err().unwrap())
        .contains("at least two objects"));
    let bad_runs = request(&["ruler", "triangle-block"], 1);
    assert!(message(js_oracle_bandit(bad_runs.into_ts().unwrap().into(), JsValue::UNDEFINED).err().unwrap())
        .contains("request.config.runs must be from 2 to"));
    assert!(js_oracle_bandit(request(&["ruler", "triangle-block"], 2).into_ts().unwrap().into(), JsValue::UNDEFINED)
        .is_ok());
}

fn core_bench(r: &OracleBanditRequest) -> OracleBench {
    let maps = r.maps.iter().map(|m| OracleMap::from_json(m).unwrap()).collect();
    OracleBench::new(maps, r.config.clone()).unwrap()
}

#[wasm_bindgen_test]
fn the_js_session_is_the_core_s_session_in_grasp_arm_ids() {
    let r = request(&["ruler", "triangle-block"], 2);
    let core = core_bench(&r);
    let js = JsOracleBench::new(r.clone().into_ts().unwrap().into()).unwrap();
    assert_eq!(js.objects(), ["triangle-block", "ruler"], "catalog order");
    let ruler = core.object_index("ruler").unwrap();
    let region = core.objects()[ruler].map.region();
    for (a, &algorithm) in r.config.algorithms.iter().enumerate() {
        for run in 0..2 {
            let mut mine = core.session(ruler, algorithm, run).unwrap();
            let mut theirs = js.session("ruler".into(), algorithm.name().into(), run.into()).unwrap();
            assert_eq!(theirs.algorithm(), algorithm.name());
            assert_eq!(theirs.prior_arm(), region.global(mine.prior_arm()));
            loop {
                let event: Option<OraclePullEvent> = theirs.step().unwrap().map(|e| e.to_rust().unwrap());
                let Some(p) = mine.step().unwrap() else {
                    assert_eq!(event, None);
                    break;
                };
                let e = event.expect("the JS session pulls as long as the core's");
                assert_eq!((e.index, e.arm, e.success), (p.index, region.global(p.arm), p.success));
                assert_eq!(e.decision.map(|d| d.arm), p.decision.map(|d| region.global(d.arm)));
            }
            let s = theirs.successes();
            assert_eq!(s.len(), ARM_COUNT);
            for local in 0..region.grid.arm_count() {
                let posterior = mine.bandit().tally().posteriors()[local];
                assert_eq!(s[region.global(local)], posterior.successes);
                assert_eq!(theirs.failures()[region.global(local)], posterior.failures);
            }
            let result: OracleRunResult = theirs.finish().unwrap().to_rust().unwrap();
            let expected = core.run(ruler, a, run).unwrap();
            assert_eq!(result.learned_rate, expected.learned_rate);
            let (p, q) = (result, expected.protocol);
            assert_eq!(p.decision, Outcome { arm: region.global(q.decision.arm), ..q.decision });
            assert_eq!(p.prior_arm, region.global(q.prior_arm));
            assert_eq!((p.block, p.prior, p.training, p.marginal), (q.block, q.prior, q.training, q.marginal));
        }
    }
}

#[wasm_bindgen_test]
fn oracle_map_lays_the_core_s_map_out_by_grasp_arm() {
    let r = request(&["ruler"], 2);
    let core = OracleMap::from_json(&r.maps[0]).unwrap();
    let info: OracleMapInfo = oracle_map(r.maps[0].clone().into_ts().unwrap().into()).unwrap().to_rust().unwrap();
    assert_eq!((info.object.as_str(), info.arms, info.rates.len()), ("ruler", 900, ARM_COUNT));
    assert_eq!((info.best_arm, info.best_rate), core.best());
    assert!((0..ARM_COUNT).all(|a| info.rates[a] == core.rate(a) && info.covered[a] == core.covers(a)));
}

#[wasm_bindgen_test]
fn bad_sessions_throw() {
    let js = JsOracleBench::new(request(&["ruler", "triangle-block"], 2).into_ts().unwrap().into()).unwrap();
    let err = |object: &str, algorithm: &str, run: JsValue| {
        message(js.session(object.into(), algorithm.into(), run).err().unwrap())
    };
    assert_eq!(
        err("mug", "pcb", 0.into()),
        r#"object must be one of "triangle-block", "ruler" (the objects of this bench), got "mug""#
    );
    assert!(err("ruler", "greedy", 0.into()).contains("greedy"));
    assert!(err("ruler", "pcb", (-1).into()).contains("run"));
    assert!(js.session("ruler".into(), "pcb".into(), 1.into()).is_ok());
}

#[wasm_bindgen_test]
fn bad_maps_throw_in_js_words() {
    let bad = |value: JsValue| message(oracle_map(value).expect_err("a bad map throws"));
    let parse = |text: &str| js_sys::JSON::parse(text).unwrap();
    assert_eq!(bad(JsValue::from(42)), "map must be an object, got 42");
    assert_eq!(bad(parse(r#"{"object": "ruler"}"#)), "map.rates must be given, got undefined");
    assert_eq!(bad(parse(r#"{"object": 1, "rates": {}}"#)), "map.object must be a string, got 1");
    assert_eq!(bad(parse(r#"{"object": "ruler", "rates": 5}"#)), "map.rates must be an object, got 5");
    assert_eq!(bad(parse(r#"{"object": "ruler", "rates": {"0": "x"}}"#)), r#"map.rates.0 must be a number, got "x""#);
    assert!(bad(parse(r#"{"object": "ruler", "rates": {}}"#)).contains("it has no arms"));
    assert!(bad(parse(r#"{"object": "ruler", "rates": {"0": 1.5}}"#)).contains("rate 1.5 of arm 0"));
    assert!(bad(parse(r#"{"object": "ruler", "rates": {"9999": 0.5}}"#)).contains("arm 9999 is out of range"));
    assert!(bad(parse(r#"{"object": "ruler", "rates": {"x": 0.5}}"#)).contains(r#"key "x" is not an arm id"#));
    assert!(bad(parse(r#"{"object": "ruler", "rates": {"0": 0.5}}"#)).contains("do not fill the cells"));
    // A file's other fields are ignored, and the module still works.
    let file = parse(include_str!("../data/oracle/ruler.json"));
    let info: OracleMapInfo = oracle_map(file).unwrap().to_rust().unwrap();
    assert_eq!(info.object, "ruler");
}

#[wasm_bindgen_test]
fn bad_bench_requests_throw_in_js_words() {
    let bad = |text: &str| {
        message(JsOracleBench::new(js_sys::JSON::parse(text).unwrap()).err().expect("a bad request throws"))
    };
    assert_eq!(bad("{}"), "request.maps must be given (it has no default), got undefined");
    assert_eq!(bad(r#"{"maps": 3}"#), "request.maps must be an array, got 3");
    assert_eq!(bad(r#"{"maps": [{"object": "ruler"}]}"#), "request.maps[0].rates must be given, got undefined");
    assert!(bad(r#"{"maps": [], "config": {"seeds": 1}}"#).starts_with("request.config has no field \"seeds\""));
}
