//! The oracle bandit from JS: `oracleBandit(request, progress)` over
//! [`crate::evaluation::oracle_bandit::oracle_bandit`]. The maps come from the caller (the parsed
//! `data/oracle/*.json` files): embedded, each would add about 7 KiB gzipped to the package, some 200 KiB for
//! all 30, more than the room left under its 900 KiB budget (docs/learner.md, "In wasm").

use crate::evaluation::oracle_bandit::{self, OracleBanditConfig, OracleBanditReport, OracleBanditRequest};
use tsify::{Ts, Tsify};
use wasm_bindgen::prelude::*;

/// Every algorithm of `request.config` through the Table 1 protocol on the maps of `request.maps` (the same
/// report as `grasp-bandit oracle-bandit --json` for the same maps and config). `progress(done, total)` is
/// called after each algorithm has run on each object; if it throws, the run stops with that error.
#[wasm_bindgen(js_name = oracleBandit)]
pub fn oracle_bandit(
    request: Ts<OracleBanditRequest>,
    #[wasm_bindgen(unchecked_param_type = "((done: number, total: number) => void) | undefined")] progress: Option<
        js_sys::Function,
    >,
) -> Result<Ts<OracleBanditReport>, JsError> {
    let request = request.to_rust()?;
    let mut thrown: Option<JsValue> = None;
    let report = oracle_bandit::oracle_bandit(&request, &mut |done, total| {
        if let (Some(f), None) = (&progress, &thrown) {
            if let Err(e) = f.call2(&JsValue::NULL, &done.into(), &total.into()) {
                thrown = Some(e);
            }
        }
    })?;
    if let Some(e) = thrown {
        let message =
            e.dyn_ref::<js_sys::Error>().map(|e| String::from(e.message())).unwrap_or_else(|| format!("{e:?}"));
        return Err(JsError::new(&format!("the progress callback threw: {message}")));
    }
    Ok(report.into_ts()?)
}

/// The default configuration: PCB, Neighbour PCB, OCB, Thompson and HDoC, 200 runs per object, held-out
/// kernels, the paper's parameters.
#[wasm_bindgen(js_name = defaultOracleBanditConfig)]
pub fn default_oracle_bandit_config() -> Result<Ts<OracleBanditConfig>, JsError> {
    Ok(OracleBanditConfig::default().into_ts()?)
}
