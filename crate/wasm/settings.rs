//! The trial settings' table from JS: `trialSettingsTable()`, the rows `grasp-bandit settings --json`
//! lists, read from the core's one table ([`crate::trial::TRIAL_SETTING_TABLE`]).

use crate::trial::{trial_setting_rows, SettingRow};
use tsify::{Ts, Tsify};
use wasm_bindgen::prelude::*;

/// Every user-changeable trial setting: its name (the field of `config.trial`), unit, default, allowed
/// range (`lo`, `hi`, whether each end is allowed, and the words of the refusal) or values, whether it is
/// sourced or assumed, and its meaning.
#[wasm_bindgen(js_name = trialSettingsTable)]
pub fn trial_settings_table() -> Result<Vec<Ts<SettingRow>>, JsError> {
    trial_setting_rows().iter().map(|row| Ok(row.into_ts()?)).collect()
}
