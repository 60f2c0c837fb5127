//! The module's two functions for the page (`site/app/picture.js` loads it). Compiled for
//! wasm32 only.

use wasm_bindgen::prelude::*;

/// The PNG of the state `canonical` at `width` x `height` device px and `scale` device px per
/// CSS px (the size's default when undefined), with its exercise's `card` (the exercise
/// module's `pose().card`; '' without an exercise): the bytes `hypercam render` writes for the
/// same state and arguments. Throws the reason for bad arguments.
#[wasm_bindgen]
pub fn png(canonical: &str, card: &str, width: u32, height: u32, scale: Option<f64>) -> Result<Vec<u8>, JsValue> {
    crate::png::png(canonical, card, width, height, scale).map_err(|e| JsValue::from_str(&e))
}

/// Installs the demo's font, which this module does not carry: the page hands over the main
/// module's copy (`font()` there) before its first `png()`. Throws for bytes that are not it.
#[wasm_bindgen]
pub fn install_font(bytes: Vec<u8>) -> Result<(), JsValue> {
    hypercam_core::font::install(bytes).map_err(|e| JsValue::from_str(&e))
}

/// The QR code of `text`: its modules row by row, 1 dark and 0 light, `side` x `side` of them
/// (the length is a square); throws when a QR code cannot hold the text.
#[wasm_bindgen]
pub fn qr(text: &str) -> Result<Vec<u8>, JsValue> {
    let m = crate::qr::qr(text).map_err(|e| JsValue::from_str(&e))?;
    Ok(m.dark.into_iter().map(u8::from).collect())
}
