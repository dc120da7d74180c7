//! Tests of the JS surface (`crate/wasm/`), compiled only for wasm32 and run under Node (`wasm-pack test --node`).
//!
//! One test crate per group instead of one per file: each crate links the whole library, so on two cores
//! fewer crates build and link faster (docs/testing.md). Each module is one file of this folder.
#![cfg(target_arch = "wasm32")]

mod wasm_api;
mod wasm_oracle_bandit;
mod wasm_session;
