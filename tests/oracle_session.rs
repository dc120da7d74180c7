//! The stepped oracle bandit (`OracleBench::session`): a run stepped pull by pull is the benchmark's run
//! (`OracleBench::run`) for the same object, algorithm and run, whenever it is finished; its pulls are what
//! its bandit and counts say. Runs natively and in wasm (the demo's race steps it there).

use grasp_bandit::bandit::Algorithm;
use grasp_bandit::evaluation::oracle_bandit::{OracleBanditConfig, OracleBench, OracleMap, OracleMapJson, OraclePull};
use grasp_bandit::trial::Count;
use wasm_bindgen_test::wasm_bindgen_test;

fn map(text: &str) -> OracleMap {
    OracleMap::from_json(&serde_json::from_str::<OracleMapJson>(text).unwrap()).unwrap()
}

/// The bench of two maps with every algorithm in its list, held-out kernels (the default), seed 5.
fn bench() -> OracleBench {
    let maps =
        vec![map(include_str!("../data/oracle/ruler.json")), map(include_str!("../data/oracle/triangle-block.json"))];
    let config = OracleBanditConfig { algorithms: Algorithm::ALL.to_vec(), seed: 5, ..OracleBanditConfig::default() };
    OracleBench::new(maps, config).unwrap()
}

#[wasm_bindgen_test(unsupported = test)]
fn a_stepped_run_is_the_benchmark_s_run_however_it_is_finished() {
    let bench = bench();
    let ruler = bench.object_index("ruler").unwrap();
    assert_eq!(bench.object_index("mug"), None);
    for (a, &algorithm) in bench.config().algorithms.iter().enumerate() {
        for run in 0..4 {
            let expected = bench.run(ruler, a, run).unwrap();
            // Every pull, one at a time, until the algorithm decides.
            let mut s = bench.session(ruler, algorithm, run).unwrap();
            let mut pulls: Vec<OraclePull> = Vec::new();
            while let Some(p) = s.step().unwrap() {
                pulls.push(p);
            }
            assert_eq!(s.step().unwrap(), None, "no pull after the decision");
            let last = pulls.last().expect("a run pulls at least once");
            assert_eq!(last.decision, s.decision(), "{algorithm}: the last pull carries the decision");
            assert!(pulls[..pulls.len() - 1].iter().all(|p| p.decision.is_none()));
            assert!(pulls.iter().enumerate().all(|(i, p)| p.index as usize == i));
            let successes = pulls.iter().filter(|p| p.success).count() as u32;
            assert_eq!(s.training(), Count { successes, picks: pulls.len() as u32 });
            // The bandit's evidence is the pulls'.
            for (arm, posterior) in s.bandit().tally().posteriors().iter().enumerate() {
                let (ok, bad) = pulls.iter().filter(|p| p.arm == arm).fold((0, 0), |(ok, bad), p| {
                    if p.success {
                        (ok + 1, bad)
                    } else {
                        (ok, bad + 1)
                    }
                });
                assert_eq!((posterior.successes, posterior.failures), (ok, bad), "arm {arm}");
            }
            assert_eq!(s.finish().unwrap(), expected, "{algorithm} run {run}, stepped to the end");
            assert_eq!(expected.protocol.training, s.training());
            // Finished before the first pull, or a few pulls in, by an owned copy: the same run.
            assert_eq!(bench.session(ruler, algorithm, run).unwrap().finish().unwrap(), expected);
            let mut part = bench.session(ruler, algorithm, run).unwrap();
            for _ in 0..3 {
                part.step().unwrap();
            }
            assert_eq!(part.into_owned().finish().unwrap(), expected, "{algorithm} run {run}, after 3 pulls");
        }
    }
}

#[wasm_bindgen_test(unsupported = test)]
fn runs_differ_and_paired_algorithms_share_their_draws() {
    let bench = bench();
    let ruler = bench.object_index("ruler").unwrap();
    let pulls = |algorithm, run| {
        let mut s = bench.session(ruler, algorithm, run).unwrap();
        std::iter::from_fn(|| s.step().unwrap()).map(|p| (p.arm, p.success)).collect::<Vec<_>>()
    };
    assert_ne!(pulls(Algorithm::Pcb, 0), pulls(Algorithm::Pcb, 1), "run 0 and run 1 draw differently");
    // PCB and OCB pull the prior's best arm first: in the same run its first draw is the same coin.
    assert_eq!(pulls(Algorithm::Pcb, 0)[0], pulls(Algorithm::Ocb, 0)[0]);
}
