//! The WebAssembly API: one thin wasm-bindgen surface over the plain-Rust core.
//!
//! Rules for every entry point here:
//! - no pipeline logic: each function validates its JS input, calls the one core implementation, and
//!   converts the result;
//! - bad input is a thrown JS `Error` with a clear message (`Result<_, JsError>`), never a panic, because a
//!   panic aborts the wasm instance and every later call fails;
//! - every argument arrives as a `JsValue` and is checked by [`input`] (its TypeScript type given with
//!   `unchecked_param_type`): wasm-bindgen's own conversions would throw a glue-code `TypeError` for a
//!   missing string and silently coerce `"5"`, `-1` or `1.5` into a valid-looking number;
//! - config objects are partial: omitted fields take the defaults of the core's `Default` impls
//!   ([`input::config`]), typed `PartialConfig<T>` in the `.d.ts`;
//! - the core's range checks of a config answer at the JS field they refuse ([`checks`]);
//! - records go back as plain JS objects through serde-wasm-bindgen, typed in the generated `.d.ts` by
//!   tsify's `Ts<T>`.
//!
//! The package entries (npm/, copied by scripts/package-pkg.mjs) add what only JS can: instantiating the
//! module, and the "this `BanditSession` was freed" error for a method called after `free()` (npm/freed.mjs:
//! the glue would pass Rust a null pointer, which Rust can only report as such).
//!
//! Record field names are the CLI's JSON names (`snake_case`), so a wasm result and `grasp-bandit ... --json`
//! can be compared as they are. Function and class names are camelCase for JS.

mod about;
mod bandit;
mod catalog;
mod checks;
mod defaults;
mod grasp;
mod gripper;
mod input;
mod module;
pub mod oracle;
mod scan;
mod session;
mod settings;
mod study;
mod trial;
pub use about::{algorithms, race_winner_of, study_families, AlgorithmInfo, FamilyInfo};
pub use bandit::{paper_params, policy_table, replay, BanditSession};
pub use catalog::{object_ids, object_spec, objects};
pub use defaults::{config_defaults, ConfigDefaults, ReplayDefaults};
pub use grasp::{arm_to_grasp, grasp_to_arm, grid_info, ArmGrasp, GridInfo};
pub use gripper::{gripper_geometry, BoxShape, GripperGeometry};
pub use input::InputError;
pub use module::{start, version, wasm_memory_bytes};
pub use scan::{scan, Scan};
pub use session::{evaluate_object, protocol_info, LearningSession, ProtocolInfo};
pub use settings::trial_settings_table;
pub use study::{default_study_config, run_study};
pub use trial::{pick_many, pick_trial};
