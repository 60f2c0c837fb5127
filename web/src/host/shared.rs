//! What the app and the page's JavaScript API share: the frame counter, the state, report and
//! layout of the last frame drawn, the notice, a parsed state waiting to be applied, and what
//! the page tells the app (the corner its link covers, reduced motion).
//!
//! The app leaves the report, the layout and the numbers after it has built the frame's
//! display lists from the same state, so `window.hypercam.state()` returns the numbers that
//! frame drew. They are [`Deferred`]: written out as JSON only when the page asks.

use std::cell::RefCell;
use std::rc::Rc;

use eframe::egui;
use hypercam_core::presentation::PanelMode;
use hypercam_core::state::{Parsed, State};

/// The shared cell (the page is single-threaded).
pub type SharedRef = Rc<RefCell<Shared>>;

/// A listener the page gives the app: told a string (the canonical state, or an action's name).
pub type Listener = Rc<dyn Fn(&str)>;

/// Told after each frame (the page's frame callback).
pub type FrameListener = Rc<dyn Fn()>;

/// What the app asks the page to do, outside the canvas: the page's JavaScript does it after
/// the frame (a download, an overlay of HTML, the clipboard: none of it is egui's).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum PageAction {
    /// Save the picture of the current state as a PNG (the `S` key, the *Save picture* button).
    SavePicture,
    /// Show the *Share* overlay: the link as a QR code, *Copy link*, *Copy embed code* (`L`).
    Share,
    /// Load the conventions module (the conventions view shows its first code, or is asked
    /// "Which convention is this?"); the page hands it over with `set_conventions`.
    LoadConventions,
}

impl PageAction {
    /// The name the page's listener is told (`site/app.js`).
    #[must_use]
    pub fn name(self) -> &'static str {
        match self {
            PageAction::SavePicture => "save-picture",
            PageAction::Share => "share",
            PageAction::LoadConventions => "load-conventions",
        }
    }
}

#[derive(Default)]
pub struct Shared {
    /// Frames drawn so far.
    pub frames: u64,
    /// The inspection report (JSON) of the state the last frame drew.
    pub report: Deferred,
    /// The layout (JSON) of the last frame: view rectangles, arcball, q's position.
    pub layout: Deferred,
    /// The numbers the panel showed in the last frame (JSON: `[[label, text], ...]`).
    pub numbers: Deferred,
    /// The canonical state string of the last frame (without the live trail).
    pub canonical: String,
    /// The state of the last frame (without the live trail): `canonical` parsed, for what the
    /// page asks of it (its lesson, its share links) without parsing it again.
    pub state: State,
    /// How the controls were shown in the last frame (`panel=`, or the page size's default).
    pub panel: Option<PanelMode>,
    /// The corner at the top right that the page covers with its own link when `panel=none`
    /// ("Open in Hypercam ↗"), CSS px `(width, height)`: captions are shortened to clear it.
    /// Told by the page (`set_corner`), which measures its link; none until then.
    pub corner: Option<(f32, f32)>,
    /// Told the canonical state whenever it changes (the page writes it to the URL hash).
    pub on_change: Option<Listener>,
    /// Told the name of each [`PageAction`] the app asks for, after the frame that asked.
    pub on_action: Option<Listener>,
    /// Told after each frame, once the frame's state, report and layout are final.
    pub on_frame: Option<FrameListener>,
    /// The notice shown to the user (e.g. a bad URL hash), empty when none.
    pub notice: String,
    /// Turns the page asked for by name (its turn buttons: `input::keys::TURNS`), applied at
    /// the next frame as their keys are.
    pub turns: Vec<&'static str>,
    /// The page showed the answer of the exercise (or marked it right): the next frame's
    /// controls and numbers stop keeping it back.
    pub reveal: bool,
    /// A state to apply at the next frame (from `set()` or a hash change), parsed once, when
    /// it was given.
    pub pending: Option<Parsed>,
    /// Asks the app to panic at its next frame (tests of the page's panic display).
    pub panic_requested: bool,
    /// Set by the app at start so the API can wake it up.
    pub ctx: Option<egui::Context>,
    /// The user asked for reduced motion (`prefers-reduced-motion: reduce`, set by the page
    /// before start and on change): animations start paused.
    pub reduced_motion: bool,
    /// The conventions module, once the page has loaded it (the conventions view's code and
    /// its "Which convention is this?").
    pub conventions: Option<std::rc::Rc<crate::host::conventions::Module>>,
}

impl Shared {
    /// The last frame's state to share as a link: without its `panel=` (a student's screen
    /// picks its own).
    #[must_use]
    pub fn link_state(&self) -> String {
        with_panel(&self.state, None)
    }

    /// The last frame's state for an embed (a slide): with `panel=none`.
    #[must_use]
    pub fn embed_state(&self) -> String {
        with_panel(&self.state, Some(PanelMode::None))
    }

    /// Queues a parsed state and asks for a frame.
    pub fn request(&mut self, state: Parsed) {
        self.pending = Some(state);
        self.wake();
    }

    /// Asks for a frame (once the app has started).
    pub fn wake(&self) {
        if let Some(ctx) = &self.ctx {
            ctx.request_repaint();
        }
    }
}

/// The canonical string of `state` with its `panel=` set to `panel` (`None`: left out).
fn with_panel(state: &State, panel: Option<PanelMode>) -> String {
    let mut s = state.clone();
    s.presentation.panel = panel;
    s.to_string()
}

/// A JSON text of the last frame, written out when the page first asks for it. Most frames
/// nobody asks (the page reads the numbers a few times a second, the tests now and then), and
/// writing the report, the numbers and the layout every frame was about 0.4 ms of a drag frame.
/// The closure holds what the frame drew, so the text is the frame's whenever it is asked for.
#[derive(Default)]
pub struct Deferred {
    make: Option<Box<dyn FnOnce() -> String>>,
    text: String,
}

impl Deferred {
    /// The next frame's text, made by `make` if it is asked for.
    pub fn set(&mut self, make: impl FnOnce() -> String + 'static) {
        self.make = Some(Box::new(make));
    }

    /// The text (empty before the first frame).
    pub fn text(&mut self) -> String {
        if let Some(make) = self.make.take() {
            self.text = make();
        }
        self.text.clone()
    }
}

#[cfg(test)]
mod tests {
    use super::{Deferred, Shared};
    use hypercam_core::state::State;
    use std::cell::Cell;
    use std::rc::Rc;

    #[test]
    fn the_share_states_drop_the_panel_or_make_it_none_and_keep_the_rest() {
        let mut shared = Shared::default();
        for (given, link, embed) in [
            ("", "", "panel=none"),
            (
                "lesson=euler&model=euler&euler=30,-90,0&panel=closed&theme=dark",
                "lesson=euler&model=euler&euler=30,-90,0&theme=dark",
                "lesson=euler&model=euler&euler=30,-90,0&panel=none&theme=dark",
            ),
            ("q=0,1,0,0&trail=1,0,0,0;0,1,0,0&panel=none", "q=0,1,0,0&trail=1,0,0,0;0,1,0,0", "q=0,1,0,0&trail=1,0,0,0;0,1,0,0&panel=none"),
        ] {
            shared.state = State::parse(given).unwrap().state;
            assert_eq!(shared.link_state(), link, "{given}");
            assert_eq!(shared.embed_state(), embed, "{given}");
        }
    }

    #[test]
    fn a_deferred_text_is_made_once_when_asked_and_the_last_one_set_wins() {
        let made = Rc::new(Cell::new(0));
        let mut d = Deferred::default();
        assert_eq!(d.text(), "");
        for i in 0..3 {
            let made = made.clone();
            d.set(move || {
                made.set(made.get() + 1);
                format!("frame {i}")
            });
        }
        assert_eq!(made.get(), 0, "nothing is made until asked");
        assert_eq!(d.text(), "frame 2");
        assert_eq!(d.text(), "frame 2");
        assert_eq!(made.get(), 1, "made once");
    }
}
