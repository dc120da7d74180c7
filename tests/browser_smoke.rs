//! The wasm API in headless Chrome (`wasm-pack test --headless --chrome`, this file only): the same
//! module works in a browser, and errors reach JS as `Error` objects there too.
#![cfg(target_arch = "wasm32")]

use grasp_bandit::wasm;
use wasm_bindgen::{JsCast, JsValue};
use wasm_bindgen_test::{wasm_bindgen_test, wasm_bindgen_test_configure};

wasm_bindgen_test_configure!(run_in_browser);

#[wasm_bindgen_test]
fn runs_in_a_browser_window() {
    // A real browser: there is a window with a document.
    let global = js_sys::global();
    assert!(js_sys::Reflect::has(&global, &JsValue::from_str("document")).unwrap());
    let g = wasm::arm_to_grasp(882.0.into()).unwrap().to_rust().unwrap();
    assert_eq!((g.ix, g.iy, g.orientation), (10, 10, 2));
}

#[wasm_bindgen_test]
fn errors_are_js_errors_in_the_browser() {
    let err = JsValue::from(wasm::arm_to_grasp(5000.0.into()).unwrap_err());
    let err: js_sys::Error = err.dyn_into().expect("a JS Error");
    assert_eq!(String::from(err.message()), "arm must be a whole number from 0 to 1763, got 5000");
    assert_eq!(wasm::grasp_to_arm(0.0.into(), 0.0.into(), 1.0.into()).unwrap(), 1);
}
