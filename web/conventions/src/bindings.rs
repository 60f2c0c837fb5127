//! The module's functions for the page (`site/app/conventions.js` loads it and hands them to the
//! app): text, or an error thrown as the reason's text. Compiled for wasm32 only.

use wasm_bindgen::prelude::*;

/// The code that builds the camera of `state` in the system `name` and prints it, as
/// `[language, code]`; throws the reason (a bad state, naming its key; an unknown system).
#[wasm_bindgen]
pub fn snippet(state: &str, name: &str) -> Result<Vec<String>, JsValue> {
    crate::snippet(state, name).map(|(language, code)| vec![language, code]).map_err(|e| JsValue::from_str(&e))
}

/// The answer to "Which convention is this?", in sentences.
#[wasm_bindgen]
pub fn which(q: &str, beside: &str) -> Vec<String> {
    crate::which(q, beside)
}
