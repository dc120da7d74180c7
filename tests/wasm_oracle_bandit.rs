//! The oracle bandit in wasm: the JS entry point gives the core's report for the same request, and bad
//! input throws a JS `Error` (the module keeps working).
#![cfg(target_arch = "wasm32")]

use grasp_bandit::bandit::Algorithm;
use grasp_bandit::evaluation::oracle_bandit::{self, OracleBanditConfig, OracleBanditReport, OracleBanditRequest};
use grasp_bandit::wasm::oracle::oracle_bandit as js_oracle_bandit;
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
    let expected = oracle_bandit::oracle_bandit(&r, &mut |_, _| {}).unwrap();
    let report: OracleBanditReport = js_oracle_bandit(r.into_ts().unwrap(), None).unwrap().to_rust().unwrap();
    assert_eq!(report, expected);
    assert_eq!(report.algorithms[1].algorithm, Algorithm::NeighbourPcb);
}

#[wasm_bindgen_test]
fn bad_requests_throw_and_the_module_still_works() {
    let one = request(&["ruler"], 3);
    assert!(message(js_oracle_bandit(one.into_ts().unwrap(), None).err().unwrap()).contains("at least two objects"));
    let bad_runs = request(&["ruler", "triangle-block"], 1);
    assert!(message(js_oracle_bandit(bad_runs.into_ts().unwrap(), None).err().unwrap()).contains("runs = 1"));
    assert!(js_oracle_bandit(request(&["ruler", "triangle-block"], 2).into_ts().unwrap(), None).is_ok());
}
