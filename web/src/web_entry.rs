//! The wasm entry: a handle the page's JavaScript starts the app with and reads from.
//! (Compiled for wasm32 only.)
//!
//! The page never takes the state string apart: it asks the handle (the lesson, the panel
//! mode, the share links), and gives states to `set()`, which parses them once.

use std::cell::RefCell;
use std::rc::Rc;

use hypercam_core::state::State;
use wasm_bindgen::prelude::*;

use crate::app::HypercamApp;
use crate::host::shared::{Shared, SharedRef};

thread_local! {
    /// The page's panic listener (`on_panic`): one for the wasm instance, whose panic hook is
    /// process-wide; the latest handle's listener replaces the one before.
    static PANIC_LISTENER: RefCell<Option<js_sys::Function>> = const { RefCell::new(None) };
}

/// Installs, once, the panic hook that tells the page's listener (after the hooks before it:
/// eframe's, which logs the panic and stops its runner).
fn install_panic_hook() {
    static INSTALLED: std::sync::Once = std::sync::Once::new();
    INSTALLED.call_once(|| {
        let previous = std::panic::take_hook();
        std::panic::set_hook(Box::new(move |info| {
            previous(info);
            let message = JsValue::from_str(&info.to_string());
            // `try_with`/`try_borrow`: a panic while the listener is being replaced, or during
            // teardown, tells no one rather than panicking in the hook.
            let _ = PANIC_LISTENER.try_with(|l| {
                if let Ok(l) = l.try_borrow()
                    && let Some(f) = l.as_ref()
                {
                    let _ = f.call1(&JsValue::NULL, &message);
                }
            });
        }));
    });
}

/// Calls `f` in a microtask: after the frame's pass, once eframe is done with it (its focus
/// moves included) and the handle is free to be called, even to be destroyed.
fn later(f: &js_sys::Function) {
    let f = f.clone();
    wasm_bindgen_futures::spawn_local(async move {
        let _ = f.call0(&JsValue::NULL);
    });
}

/// The demo's font (TrueType bytes, a copy): the page hands it to the picture module, which
/// carries none of its own (21 KB less brotli to fetch: issue 20).
#[wasm_bindgen]
pub fn font() -> Vec<u8> {
    hypercam_core::font::SANS.to_vec()
}

/// The page's handle on the app (`window.hypercam` wraps it, see `site/app/`).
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

    /// How the last frame showed the controls: `open`, `closed` or `none` (the state's
    /// `panel=`, or the default for the page's size); undefined before the first frame.
    pub fn panel_mode(&self) -> Option<String> {
        self.shared.borrow().panel.map(|p| p.name().to_owned())
    }

    /// The lesson of the last frame's state (its `lesson=` name), undefined for the free camera.
    pub fn lesson(&self) -> Option<String> {
        self.shared.borrow().state.lesson.map(|l| l.info().name.to_owned())
    }

    /// The state to share as a link: the last frame's canonical state without its `panel=`
    /// (a student's screen picks its own).
    pub fn link_state(&self) -> String {
        self.shared.borrow().link_state()
    }

    /// The state for an embed (a slide): the last frame's canonical state with `panel=none`.
    pub fn embed_state(&self) -> String {
        self.shared.borrow().embed_state()
    }

    /// The corner at the top right that the page covers with its own link while `panel=none`,
    /// in CSS px: the views' captions are shortened to clear it. Throws for a size that is not
    /// a finite number of CSS px from 0 to 10000.
    pub fn set_corner(&self, width: f64, height: f64) -> Result<(), JsValue> {
        let ok = |v: f64| v.is_finite() && (0.0..=10_000.0).contains(&v);
        if !ok(width) || !ok(height) {
            return Err(JsValue::from_str(&format!("set_corner: {width} x {height} is not a size in CSS px from 0 to 10000")));
        }
        let mut shared = self.shared.borrow_mut();
        let corner = Some((width as f32, height as f32));
        if shared.corner != corner {
            shared.corner = corner;
            shared.wake();
        }
        Ok(())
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

    /// Calls `f()` after each frame, once its state, report and layout are final (in a
    /// microtask after the pass: the page may call any method of the handle from it).
    pub fn on_frame(&self, f: js_sys::Function) {
        self.shared.borrow_mut().on_frame = Some(Rc::new(move || later(&f)));
    }

    /// Calls `f(message)` when the app panics (from the panic hook: the wasm instance is
    /// stopping, so `f` must not call the handle back before its own task ends). The latest
    /// handle's listener is the one told.
    pub fn on_panic(&self, f: js_sys::Function) {
        install_panic_hook();
        PANIC_LISTENER.with(|l| *l.borrow_mut() = Some(f));
    }

    /// Hands over the conventions module's two functions (`site/app/conventions.js`, once it
    /// has loaded web/conventions/): `snippet(state, name)` returns `[language, code]` or
    /// throws the reason; `which(q, beside)` returns the answer's sentences.
    pub fn set_conventions(&self, snippet: js_sys::Function, which: js_sys::Function) {
        let text = |v: JsValue| v.as_string().unwrap_or_else(|| format!("{v:?}"));
        let module = crate::host::conventions::Module {
            snippet: Box::new(move |state: &str, name: &str| {
                let made = snippet.call2(&JsValue::NULL, &JsValue::from_str(state), &JsValue::from_str(name)).map_err(text)?;
                let parts = js_sys::Array::from(&made);
                Ok((parts.get(0).as_string().unwrap_or_default(), parts.get(1).as_string().unwrap_or_default()))
            }),
            which: Box::new(move |q: &str, beside: &str| match which.call2(&JsValue::NULL, &JsValue::from_str(q), &JsValue::from_str(beside)) {
                Ok(lines) => js_sys::Array::from(&lines).iter().filter_map(|l| l.as_string()).collect(),
                Err(e) => vec![format!("The conventions module failed: {}", text(e))],
            }),
        };
        let mut shared = self.shared.borrow_mut();
        shared.conventions = Some(Rc::new(module));
        shared.wake();
    }

    /// The notice shown to the user, empty when none.
    pub fn notice(&self) -> String {
        self.shared.borrow().notice.clone()
    }

    /// Parses a state string and queues it for the next frame (which applies it as parsed);
    /// returns the parse error, if any, at once (the state is then left as it is).
    pub fn set(&self, state: &str) -> Option<String> {
        match State::parse(state) {
            Ok(parsed) => {
                self.shared.borrow_mut().request(parsed);
                None
            }
            Err(e) => Some(e.to_string()),
        }
    }

    /// The last frame's exercise, its own keys printed (`ex=quat&seed=3`…: what its card
    /// shows depends on nothing else, so the page poses it again only when they change);
    /// undefined without one.
    pub fn exercise(&self) -> Option<String> {
        let e = self.shared.borrow().state.params.get::<hypercam_core::exercises::Exercise>();
        e.kind?;
        Some(e.keys_alone())
    }

    /// Turns the camera one step as its keys do (`left`, `right`, `up`, `down`, `roll-left`,
    /// `roll-right`: the page's turn buttons, so no answer needs a drag); throws for another name.
    pub fn turn(&self, name: &str) -> Result<(), JsValue> {
        use crate::input::keys;
        let known = keys::TURNS.iter().map(|(n, _, _)| *n).find(|n| *n == name).ok_or_else(|| {
            let names: Vec<&str> = keys::TURNS.iter().map(|(n, _, _)| *n).collect();
            JsValue::from_str(&format!("turn: '{name}' is not one of {}", names.join(", ")))
        })?;
        let mut shared = self.shared.borrow_mut();
        shared.turns.push(known);
        shared.wake();
        Ok(())
    }

    /// The page showed the exercise's answer (*Show the answer*, or a right check): from the
    /// next frame on, the controls and the camera's numbers are shown again.
    pub fn reveal_exercise(&self) {
        let mut shared = self.shared.borrow_mut();
        shared.reveal = true;
        shared.wake();
    }

    /// Makes the app panic at its next frame, so the page's panic display can be tested.
    pub fn test_panic(&self) {
        let mut shared = self.shared.borrow_mut();
        shared.panic_requested = true;
        shared.wake();
    }

    /// Stops the renderer (its frames and listeners); the handle's reads still answer.
    pub fn destroy(&self) {
        self.runner.destroy();
    }

    /// Tells the app whether the user prefers reduced motion (the page calls it before
    /// `start` from `matchMedia('(prefers-reduced-motion: reduce)')`, and on its change).
    pub fn set_reduced_motion(&self, on: bool) {
        let mut shared = self.shared.borrow_mut();
        shared.reduced_motion = on;
        shared.wake();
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
