//! The simulation study from JS: `runStudy(config, progress)` over [`crate::study::run_study`].

use super::checks::Given;
use super::defaults::ConfigDefaults;
use super::input;
use crate::study::{self, StudyConfig, StudyReport};
use serde::Serialize;
use tsify::{Ts, Tsify};
use wasm_bindgen::prelude::*;

/// The study of docs/cli.md `study` (the same report as `grasp-bandit study --json` for the same config).
/// Every field of the config is optional (2000 runs, seed 0, family paper20, the paper's parameters).
/// `progress(done, total)` is called after every run; if it throws, the study stops there and the call fails
/// with what it threw.
#[wasm_bindgen(js_name = runStudy)]
pub fn run_study(
    #[wasm_bindgen(unchecked_optional_param_type = "PartialConfig<StudyConfig>")] config: JsValue,
    #[wasm_bindgen(unchecked_optional_param_type = "(done: number, total: number) => void")] progress: JsValue,
) -> Result<Ts<StudyReport>, JsError> {
    let given = Given::new("config", &config);
    let config = input::config("config", &config, &ConfigDefaults::default().study, &[])?;
    given.field("params").check(config.params.validate())?;
    given.check(config.validate())?;
    let mut progress = input::Progress::new("progress", &progress)?;
    let report = study::run_study(&config, |done, total| progress.call(done, total));
    // A throw stopped the study: what it threw is the error, not `Stopped`.
    progress.finish()?;
    let report = report?;
    // A seed above 2^53 - 1 (given as a BigInt) is no exact Number: the report gives it back as a BigInt.
    let serializer = serde_wasm_bindgen::Serializer::new()
        .serialize_large_number_types_as_bigints(report.seed > input::MAX_SAFE_INTEGER as u64);
    Ok(Ts::new_unchecked(report.serialize(&serializer)?))
}

/// The default study configuration: 2000 runs, seed 0, family paper20, the paper's parameters.
#[wasm_bindgen(js_name = defaultStudyConfig)]
pub fn default_study_config() -> Result<Ts<StudyConfig>, JsError> {
    Ok(StudyConfig::default().into_ts()?)
}
