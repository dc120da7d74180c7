//! Tests that run natively and in wasm (`wasm-pack test --node`): the pipeline's stages, the physics' goldens and determinism,
//! the bandits, the session and the study.
//!
//! One test crate per group instead of one per file: each crate links the whole library, so on two cores
//! fewer crates build and link faster (docs/testing.md). Each module is one file of this folder.

mod bandit_algorithms;
mod bandit_policy;
mod objects_catalog;
mod objects_paper_shapes;
mod objects_stability;
mod oracle_session;
mod perception_catalog;
mod perception_errors;
mod perception_golden;
mod perception_model;
mod perception_support;
mod physics_determinism;
mod physics_gripper;
mod physics_scatter;
mod physics_trial;
mod session_learning;
mod study_golden;
mod study_properties;
