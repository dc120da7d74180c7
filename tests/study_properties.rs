//! Properties of the simulation study that hold for any seed.

use grasp_bandit::bandit::Algorithm;
use grasp_bandit::study::{
    derive_seed, entries, run_instance, run_study, summarize, Family, StudyConfig, StudyError, BUDGETS,
};
use std::ops::ControlFlow;
use wasm_bindgen_test::wasm_bindgen_test;

#[wasm_bindgen_test(unsupported = test)]
fn results_have_the_rows_of_cli_md() {
    let config = StudyConfig { runs: 20, seed: 3, ..StudyConfig::default() };
    let report = run_study(&config, |_, _| ControlFlow::Continue(())).unwrap();
    assert_eq!(report.results.len(), 4 * 3 + 2 * BUDGETS.len());
    for r in &report.results {
        match r.algorithm {
            Algorithm::Thompson | Algorithm::Uniform => {
                assert_eq!(r.prior_quality, None);
                assert_eq!(r.mean_pulls, f64::from(r.budget), "baselines spend their whole budget");
            }
            _ => {
                assert!(r.prior_quality.is_some());
                assert!(r.mean_pulls >= 1.0 && r.mean_pulls <= 50.0);
            }
        }
        assert!((0.0..=1.0).contains(&r.accuracy));
        // Paper20 regret is 0 (best arm) or 0.8 (any other): mean regret = 0.8 (1 - accuracy).
        assert!((r.mean_regret - 0.8 * (1.0 - r.accuracy)).abs() < 1e-9, "{r:?}");
    }
    let json = serde_json::to_value(&report).unwrap();
    let row = &json["results"][0];
    for field in ["algorithm", "prior_quality", "budget", "mean_pulls", "pulls_ci95", "accuracy", "mean_regret"] {
        assert!(row.get(field).is_some(), "{field}");
    }
    assert_eq!(json["results"][12]["prior_quality"], serde_json::Value::Null);
}

#[wasm_bindgen_test(unsupported = test)]
fn runs_are_independent_of_their_order() {
    let config = StudyConfig { runs: 6, seed: 11, family: Family::Uniform50, ..StudyConfig::default() };
    let forward: Vec<_> = (0..6).map(|r| run_instance(&config, r).unwrap()).collect();
    let mut backward: Vec<_> = (0..6).rev().map(|r| run_instance(&config, r).unwrap()).collect();
    backward.reverse();
    assert_eq!(forward, backward);
    assert_eq!(summarize(&config, &forward).unwrap(), run_study(&config, |_, _| ControlFlow::Continue(())).unwrap());
    assert_eq!(summarize(&config, &[]), Err(StudyError::NoRuns));
    assert!(summarize(&config, &[forward[0][..3].to_vec()]).is_err());
    assert_ne!(derive_seed(11, 0, 0), derive_seed(11, 0, 1));
    assert_ne!(derive_seed(11, 0, 0), derive_seed(12, 0, 0));
}

#[wasm_bindgen_test(unsupported = test)]
fn a_good_prior_makes_pcb_cheaper() {
    let config = StudyConfig { runs: 300, seed: 5, ..StudyConfig::default() };
    let report = run_study(&config, |_, _| ControlFlow::Continue(())).unwrap();
    let pulls = |e: u32| {
        report.results.iter().find(|r| r.algorithm == Algorithm::Pcb && r.prior_quality == Some(e)).unwrap().mean_pulls
    };
    assert!(pulls(5) < pulls(1) && pulls(1) < pulls(0), "{} {} {}", pulls(0), pulls(1), pulls(5));
    assert_eq!(entries(&config.params).len(), report.results.len());
}

/// A callback that answers `Break` (the JS API's answer once its callback threw) ends the study there.
#[wasm_bindgen_test(unsupported = test)]
fn a_progress_callback_can_stop_the_study() {
    let config = StudyConfig { runs: 10, ..StudyConfig::default() };
    let mut calls = 0;
    let stopped = run_study(&config, |done, _| {
        calls += 1;
        if done == 3 {
            ControlFlow::Break(())
        } else {
            ControlFlow::Continue(())
        }
    });
    assert_eq!(stopped, Err(StudyError::Stopped { done: 3, total: 10 }));
    assert_eq!(calls, 3);
}

#[wasm_bindgen_test(unsupported = test)]
fn zero_runs_is_an_error() {
    let config = StudyConfig { runs: 0, ..StudyConfig::default() };
    assert_eq!(run_study(&config, |_, _| ControlFlow::Continue(())), Err(StudyError::NoRuns));
    assert!("paper21".parse::<Family>().is_err());
}
