//! PCB's O(log N) queue against the O(N) rescanning reference on random instances.
#![cfg(not(target_arch = "wasm32"))]

use grasp_bandit::bandit::reference::ReferencePcb;
use grasp_bandit::bandit::{Bandit, Params, Pcb};
use proptest::prelude::*;

use crate::bandit_support::{params, prior};

fn instance() -> impl Strategy<Value = (Params, Vec<f64>, Vec<bool>)> {
    (params(), 1usize..=2000, 0.0f64..1.0)
        .prop_flat_map(|(params, n, p)| (Just(params), prior(n), prop::collection::vec(prop::bool::weighted(p), 300)))
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 400, ..ProptestConfig::default() })]

    #[test]
    fn queue_and_rescan_pull_the_same_arms((params, prior, rewards) in instance()) {
        let mut fast = Pcb::new(&params, &prior).unwrap();
        let mut slow = ReferencePcb::new(&params, &prior).unwrap();
        let mut t = 0;
        loop {
            let arm = fast.next_arm();
            prop_assert_eq!(arm, slow.next_arm(), "pull {}", t);
            let Some(arm) = arm else { break };
            let reward = rewards[t % rewards.len()];
            fast.observe(arm, reward).unwrap();
            prop_assert_eq!(slow.step(reward), Some(arm));
            prop_assert_eq!(fast.decision(), slow.decision(), "after pull {}", t);
            t += 1;
        }
        prop_assert!(fast.decision().is_some());
        prop_assert!(t as u32 <= params.max_tries);
    }
}
