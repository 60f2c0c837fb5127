//! The module's functions for the page (`site/app/exercise.js` loads it): JSON text, or an
//! error thrown as the reason's text. Compiled for wasm32 only.

use wasm_bindgen::prelude::*;

fn thrown(reason: String) -> JsValue {
    JsValue::from_str(&reason)
}

/// The exercise of `state` (JSON: `kind`, `title`, `question`, `form`, `fields`, `hints`,
/// `answers_hidden`, `answer`); throws for a state without one, naming the key.
#[wasm_bindgen]
pub fn pose(state: &str) -> Result<String, JsValue> {
    crate::sitting::pose(state).map(|j| j.to_text()).map_err(thrown)
}

/// Marks `answer` (the ANSWER syntax) to the exercise of `state` (JSON: `verdict`, as `hypercam
/// check` prints it, `said`, its message without the right answer, and `state`, with the camera
/// turned to the answer's rotation); throws naming the bad key or field.
#[wasm_bindgen]
pub fn check(state: &str, answer: &str) -> Result<String, JsValue> {
    crate::sitting::check(state, answer).map(|j| j.to_text()).map_err(thrown)
}

/// The state of the next exercise of the same kind (*New exercise*).
#[wasm_bindgen]
pub fn next(state: &str) -> Result<String, JsValue> {
    crate::sitting::next(state).map_err(thrown)
}
