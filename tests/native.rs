//! Tests that run only natively: the command line, the O(N) reference checks, the long physics runs, the oracle maps and
//! the native dependency tree.
//!
//! One test crate per group instead of one per file: each crate links the whole library, so on two cores
//! fewer crates build and link faster (docs/testing.md). Each module is one file of this folder.
#![cfg(not(target_arch = "wasm32"))]

mod bandit_cli;
mod bandit_neighbour_reference;
mod bandit_pcb_reference;
mod bandit_support;
mod cli_support;
mod dependents;
mod evaluation_cli;
mod objects_cli;
mod oracle_bandit_cli;
mod oracle_maps;
mod perception_cli;
mod physics_behaviour;
mod physics_soak;
mod settings_cli;
mod shard_cli;
mod usage_cli;
