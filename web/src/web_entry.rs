//! The wasm entry: a handle the page's JavaScript starts the app with and reads from.
//! (Compiled for wasm32 only.)

use std::cell::RefCell;
use std::rc::Rc;

use wasm_bindgen::prelude::*;

use crate::app::HypercamApp;
use crate::shared::{Shared, SharedRef};

/// The page's handle on the app (`window.hypercam` wraps it, see `site/app.js`).
#[wasm_bindgen]
pub struct WebHandle {
    runner: eframe::WebRunner,
    shared: SharedRef,
}

#[wasm_bindgen]
impl WebHandle {
    #[wasm_bindgen(constructor)]
    #[allow(clippy::new_without_default)]
    pub fn new() -> WebHandle {
        WebHandle { runner: eframe::WebRunner::new(), shared: Rc::new(RefCell::new(Shared::default())) }
    }

    /// Starts the app on `canvas` from the state string `initial` (the URL hash).
    pub async fn start(&self, canvas: web_sys::HtmlCanvasElement, initial: String) -> Result<(), JsValue> {
        let shared = self.shared.clone();
        let options = eframe::WebOptions::default();
        self.runner.start(canvas, options, Box::new(move |cc| Ok(Box::new(HypercamApp::new(cc, shared, &initial))))).await
    }

    /// Frames drawn so far.
    pub fn frames(&self) -> f64 {
        self.shared.borrow().frames as f64
    }

    /// The report (JSON text) of the state the last frame drew.
    pub fn state(&self) -> String {
        self.shared.borrow_mut().report.text()
    }

    /// The canonical state string of the last frame.
    pub fn canonical(&self) -> String {
        self.shared.borrow().canonical.clone()
    }

    /// The layout (JSON text) of the last frame.
    pub fn layout(&self) -> String {
        self.shared.borrow_mut().layout.text()
    }

    /// The numbers the panel showed in the last frame (JSON `[[label, text], ...]`).
    pub fn numbers(&self) -> String {
        self.shared.borrow_mut().numbers.text()
    }

    /// Calls `f(canonical)` whenever the state changes (the page mirrors it in the URL hash).
    pub fn on_change(&self, f: js_sys::Function) {
        self.shared.borrow_mut().on_change = Some(Rc::new(move |s: &str| {
            let _ = f.call1(&JsValue::NULL, &JsValue::from_str(s));
        }));
    }

    /// Calls `f(name)` for each thing the user asked the page to do (`save-picture`, `share`:
    /// a key or a button), after the frame that asked.
    pub fn on_action(&self, f: js_sys::Function) {
        self.shared.borrow_mut().on_action = Some(Rc::new(move |s: &str| {
            let _ = f.call1(&JsValue::NULL, &JsValue::from_str(s));
        }));
    }

    /// The PNG of the state the last frame drew, at `width` x `height` device px and `scale`
    /// device px per CSS px (the size's default when undefined): the bytes `hypercam render`
    /// writes for the same state and arguments. Throws the reason for bad arguments.
    pub fn png(&self, width: u32, height: u32, scale: Option<f64>) -> Result<Vec<u8>, JsValue> {
        let canonical = self.shared.borrow().canonical.clone();
        crate::picture::png(&canonical, width, height, scale).map_err(|e| JsValue::from_str(&e))
    }

    /// The QR code of `text`: its modules row by row, 1 dark and 0 light, `side` x `side` of
    /// them (the length is a square); throws when a QR code cannot hold the text.
    pub fn qr(&self, text: &str) -> Result<Vec<u8>, JsValue> {
        let m = crate::share::qr(text).map_err(|e| JsValue::from_str(&e))?;
        Ok(m.dark.into_iter().map(u8::from).collect())
    }

    /// The notice shown to the user, empty when none.
    pub fn notice(&self) -> String {
        self.shared.borrow().notice.clone()
    }

    /// Queues a state string for the next frame; returns the parse error, if any, at once
    /// (the state is then left as it is).
    pub fn set(&self, state: String) -> Option<String> {
        if let Err(e) = hypercam_core::state::State::parse(&state) {
            return Some(e.to_string());
        }
        self.shared.borrow_mut().request(state);
        None
    }

    /// Makes the app panic at its next frame, so the page's panic display can be tested.
    pub fn test_panic(&self) {
        let mut shared = self.shared.borrow_mut();
        shared.panic_requested = true;
        if let Some(ctx) = &shared.ctx {
            ctx.request_repaint();
        }
    }

    pub fn has_panicked(&self) -> bool {
        self.runner.has_panicked()
    }

    pub fn panic_message(&self) -> Option<String> {
        self.runner.panic_summary().map(|s| s.message())
    }

    pub fn destroy(&self) {
        self.runner.destroy();
    }

    /// Tells the app whether the user prefers reduced motion (the page calls it before
    /// `start` from `matchMedia('(prefers-reduced-motion: reduce)')`, and on its change).
    pub fn set_reduced_motion(&self, on: bool) {
        let mut shared = self.shared.borrow_mut();
        shared.reduced_motion = on;
        if let Some(ctx) = &shared.ctx {
            ctx.request_repaint();
        }
    }

    /// The lesson registry as JSON, `[{name, title, summary, text, state}, ...]`: the page
    /// mirrors the current lesson's title and text for screen readers (egui draws text into
    /// the canvas only).
    pub fn lessons(&self) -> String {
        use hypercam_core::json::Json;
        use hypercam_core::lessons::LESSONS;
        let s = |t: &str| Json::Str(t.to_owned());
        let list = LESSONS.iter().map(|l| {
            let l = l.info();
            Json::obj([("name", s(l.name)), ("title", s(l.title)), ("summary", s(l.summary)), ("text", s(l.text)), ("state", s(l.state))])
        });
        Json::Arr(list.collect()).to_text()
    }
}
