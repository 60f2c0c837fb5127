//! Which frames are drawn during a drag: one per change, none when nothing changed.
//!
//! egui asks for two more frames after every pass that had input: `InputState::
//! wants_repaint_after` requests an immediate repaint whenever there were events or the
//! pointer moved, and every immediate request is served twice ("to give some things time to
//! settle", egui's context.rs). So each pointer move of a drag drew three frames of the same
//! state, and each is a whole GPU frame (the views, egui's pass, the canvas's composite).
//!
//! During a drag (a button or a finger down at the end of the last pass), the gate decides,
//! before each frame eframe is about to draw, whether anything could look different from the
//! last frame drawn: there is new input (any event, a new canvas size or
//! pixel ratio, focus, theme, safe area), or someone asked for a repaint (the app, a widget's
//! animation or tooltip, the page through the handle) and its time has come. Requests that
//! egui makes for itself at the start of a pass (the blanket follow-ups after input) do not
//! count: the pass that had the input already drew its consequences, and whatever needs
//! another frame (an animation, a grid's first sizing, a menu's fade, the lesson panels'
//! catch-up after the controls changed the state) asks for it during the pass.
//!
//! Outside a drag the gate lets every frame through, as if it were not there: after a click, a
//! key or a focus change the page and eframe move the keyboard focus (the canvas, eframe's text
//! input, a slide's link) over egui's follow-up passes, and a deck's Tab out of the app was
//! seen to need them (tests/e2e/deck/deck.test.mjs); those events are few. A drag is what comes at
//! 60 Hz.
//!
//! A frame the gate refuses is marked occluded: eframe then runs no egui pass and paints
//! nothing (its path for a hidden tab), and keeps the (empty) input for the next one.

use std::sync::Arc;
use std::sync::atomic::{AtomicBool, AtomicU64, Ordering};

use eframe::egui;

/// What a pass saw besides events: a change of any of it is worth a frame.
#[derive(Clone, Debug, PartialEq)]
struct Seen {
    screen_rect: Option<egui::Rect>,
    native_pixels_per_point: Option<f32>,
    focused: bool,
    system_theme: Option<egui::Theme>,
    safe_area_insets: Option<egui::SafeAreaInsets>,
}

impl Seen {
    fn of(raw: &egui::RawInput) -> Seen {
        Seen {
            screen_rect: raw.screen_rect,
            native_pixels_per_point: raw.viewports.get(&egui::ViewportId::ROOT).and_then(|v| v.native_pixels_per_point),
            focused: raw.focused,
            system_theme: raw.system_theme,
            safe_area_insets: raw.safe_area_insets,
        }
    }
}

/// The repaint requests made since the last pass, written by egui's repaint observer (which
/// must be `Send + Sync` and may not call back into the context: atomics only).
#[derive(Debug)]
struct Requests {
    /// Between the gate letting a pass through and the app's `ui()`: egui's own `begin_pass`,
    /// whose requests are its follow-ups after input.
    egui_begin_pass: AtomicBool,
    /// The shortest delay asked for since the last pass, seconds (f64 bits); infinite if none.
    delay: AtomicU64,
}

impl Requests {
    fn take_note(&self, delay: f64) {
        if self.egui_begin_pass.load(Ordering::Relaxed) {
            return;
        }
        // A minimum by compare-and-swap (only one thread on the web; natively tests may race).
        let _ = self.delay.fetch_update(Ordering::Relaxed, Ordering::Relaxed, |bits| (delay < f64::from_bits(bits)).then_some(delay.to_bits()));
    }
}

/// The gate: installed once on the context, asked before every frame.
#[derive(Debug)]
pub struct RepaintGate {
    requests: Arc<Requests>,
    /// What the last pass saw and when it ran (egui's time, seconds); `None` before the first.
    last: Option<(Seen, f64)>,
    /// Whether a button or a finger was down at the end of the last pass: the gate only works
    /// during a drag (below).
    dragging: bool,
}

/// How early a delayed request may be served (seconds): eframe wakes up at the time it was
/// asked for, measured from a moment a little after the pass began, which is when the gate's
/// clock starts; a frame a few ms early is harmless, a refused one would never come back.
const EARLY: f64 = 0.005;

impl RepaintGate {
    /// Installs the gate's observer on `ctx` (replacing any other repaint observer).
    #[must_use]
    pub fn install(ctx: &egui::Context) -> RepaintGate {
        let requests = Arc::new(Requests { egui_begin_pass: AtomicBool::new(false), delay: AtomicU64::new(f64::INFINITY.to_bits()) });
        let observer = Arc::clone(&requests);
        ctx.set_repaint_observer(move |info| observer.take_note(info.delay.as_secs_f64()));
        RepaintGate { requests, last: None, dragging: false }
    }

    /// Before eframe's pass (`App::raw_input_hook`): lets the frame through when something
    /// could have changed, and otherwise marks the viewport occluded so that eframe neither
    /// runs a pass nor paints. Returns whether the frame goes ahead.
    pub fn admit(&mut self, raw: &mut egui::RawInput) -> bool {
        let viewport = raw.viewports.entry(egui::ViewportId::ROOT).or_default();
        if viewport.visible() == Some(false) {
            return false; // a hidden tab: eframe skips the pass anyway.
        }
        let seen = Seen::of(raw);
        let now = raw.time.unwrap_or(0.0);
        let delay = f64::from_bits(self.requests.delay.load(Ordering::Relaxed));
        // Not during a drag (nor before the first pass): every frame eframe asks for, as without
        // the gate.
        let go = !self.dragging
            || self.last.as_ref().is_none_or(|(last, at)| {
                !raw.events.is_empty() || !raw.hovered_files.is_empty() || !raw.dropped_files.is_empty() || *last != seen || now + EARLY >= at + delay
            });
        if go {
            self.requests.delay.store(f64::INFINITY.to_bits(), Ordering::Relaxed);
            self.requests.egui_begin_pass.store(true, Ordering::Relaxed);
            self.last = Some((seen, now));
        } else if let Some(viewport) = raw.viewports.get_mut(&egui::ViewportId::ROOT) {
            viewport.occluded = Some(true);
        }
        go
    }

    /// At the start of the app's `ui()`: egui's `begin_pass` is over, requests count again;
    /// and whether a drag goes on (a button or a finger down).
    pub fn pass_started(&mut self, ctx: &egui::Context) {
        self.requests.egui_begin_pass.store(false, Ordering::Relaxed);
        self.dragging = ctx.input(|i| i.pointer.any_down() || i.any_touches());
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn input(time: f64, events: Vec<egui::Event>) -> egui::RawInput {
        egui::RawInput {
            time: Some(time),
            screen_rect: Some(egui::Rect::from_min_size(egui::Pos2::ZERO, egui::vec2(800.0, 600.0))),
            events,
            ..Default::default()
        }
    }

    /// One frame as eframe runs it: the hook, then the pass (when admitted), `ui` inside it.
    fn frame(ctx: &egui::Context, gate: &mut RepaintGate, mut raw: egui::RawInput, ui: impl FnMut(&egui::Context)) -> bool {
        let mut ui = ui;
        let go = gate.admit(&mut raw);
        if go {
            ctx.run_ui(raw, |root| {
                gate.pass_started(root.ctx());
                ui(root.ctx());
            })
            .drop_without_applying_deltas();
        }
        go
    }

    fn button(pressed: bool) -> egui::Event {
        egui::Event::PointerButton { pos: egui::pos2(10.0, 100.0), button: egui::PointerButton::Primary, pressed, modifiers: egui::Modifiers::NONE }
    }

    fn moved(x: f32) -> Vec<egui::Event> {
        vec![egui::Event::PointerMoved(egui::pos2(x, 100.0))]
    }

    /// The first frames until egui's start-up requests are served, then a press (a drag
    /// starts) and its follow-ups: the time after them.
    fn pressed(ctx: &egui::Context, gate: &mut RepaintGate) -> f64 {
        let mut t = 0.0;
        let mut events = vec![egui::Event::PointerMoved(egui::pos2(10.0, 100.0)), button(true)];
        for _ in 0..8 {
            let drew = frame(ctx, gate, input(t, std::mem::take(&mut events)), |_| {});
            t += 0.016;
            if !drew && t > 0.05 {
                return t;
            }
        }
        panic!("egui kept asking for frames");
    }

    #[test]
    fn a_move_of_a_drag_is_one_frame_and_idle_is_none() {
        let ctx = egui::Context::default();
        let mut gate = RepaintGate::install(&ctx);
        let t0 = pressed(&ctx, &mut gate);
        assert!(!frame(&ctx, &mut gate, input(t0 + 0.5, vec![]), |_| {}), "nothing changed");
        for i in 0..5 {
            let t = t0 + 1.0 + f64::from(i);
            assert!(frame(&ctx, &mut gate, input(t, moved(10.0 * i as f32)), |_| {}), "a move is drawn");
            // egui asked for two follow-ups (the move was input): neither is drawn.
            assert!(ctx.has_requested_repaint());
            assert!(!frame(&ctx, &mut gate, input(t + 0.016, vec![]), |_| {}));
            assert!(!frame(&ctx, &mut gate, input(t + 0.033, vec![]), |_| {}));
        }
    }

    #[test]
    fn outside_a_drag_every_frame_goes_through() {
        let ctx = egui::Context::default();
        let mut gate = RepaintGate::install(&ctx);
        let t = pressed(&ctx, &mut gate);
        assert!(frame(&ctx, &mut gate, input(t, vec![button(false)]), |_| {}), "the release");
        // egui's follow-ups after the release (a click) are drawn, as without the gate.
        assert!(frame(&ctx, &mut gate, input(t + 0.016, vec![]), |_| {}));
        assert!(frame(&ctx, &mut gate, input(t + 0.033, vec![]), |_| {}));
        assert!(frame(&ctx, &mut gate, input(t + 1.0, moved(3.0)), |_| {}), "a hover");
        assert!(frame(&ctx, &mut gate, input(t + 1.016, vec![]), |_| {}), "its follow-up");
    }

    #[test]
    fn what_the_app_asks_for_during_a_drag_is_drawn_when_it_is_due() {
        let ctx = egui::Context::default();
        let mut gate = RepaintGate::install(&ctx);
        let t = pressed(&ctx, &mut gate);
        assert!(frame(&ctx, &mut gate, input(t, moved(1.0)), |ctx| ctx.request_repaint()));
        assert!(frame(&ctx, &mut gate, input(t + 0.016, vec![]), |_| {}), "the app asked for the next frame");
        assert!(!frame(&ctx, &mut gate, input(t + 0.033, vec![]), |_| {}));
        // A delayed request (a tooltip, an animation's next step): not before its time.
        assert!(frame(&ctx, &mut gate, input(t + 1.0, moved(5.0)), |ctx| ctx.request_repaint_after_secs(0.5)));
        assert!(!frame(&ctx, &mut gate, input(t + 1.2, vec![]), |_| {}));
        assert!(frame(&ctx, &mut gate, input(t + 1.5, vec![]), |_| {}));
        // The page asking between passes (a state given through the handle).
        ctx.request_repaint();
        assert!(frame(&ctx, &mut gate, input(t + 3.0, vec![]), |_| {}));
        assert!(!frame(&ctx, &mut gate, input(t + 3.1, vec![]), |_| {}));
    }

    #[test]
    fn during_a_drag_a_new_size_focus_or_pixel_ratio_is_drawn() {
        let ctx = egui::Context::default();
        let mut gate = RepaintGate::install(&ctx);
        let t = pressed(&ctx, &mut gate);
        let mut resized = input(t, vec![]);
        resized.screen_rect = Some(egui::Rect::from_min_size(egui::Pos2::ZERO, egui::vec2(640.0, 360.0)));
        assert!(frame(&ctx, &mut gate, resized.clone(), |_| {}));
        resized.time = Some(t + 0.5);
        assert!(!frame(&ctx, &mut gate, resized.clone(), |_| {}));
        resized.focused = !resized.focused;
        assert!(frame(&ctx, &mut gate, resized.clone(), |_| {}));
        resized.viewports.entry(egui::ViewportId::ROOT).or_default().native_pixels_per_point = Some(2.0);
        assert!(frame(&ctx, &mut gate, resized, |_| {}));
    }

    #[test]
    fn a_refused_frame_is_marked_occluded_and_a_hidden_tab_is_left_alone() {
        let ctx = egui::Context::default();
        let mut gate = RepaintGate::install(&ctx);
        let t = pressed(&ctx, &mut gate);
        let mut raw = input(t + 0.5, vec![]);
        assert!(!gate.admit(&mut raw));
        assert_eq!(raw.viewports[&egui::ViewportId::ROOT].visible(), Some(false));
        // Hidden: not admitted, and a pending request stays pending for when it is shown.
        ctx.request_repaint();
        let mut hidden = input(t + 1.0, moved(1.0));
        hidden.viewports.entry(egui::ViewportId::ROOT).or_default().occluded = Some(true);
        assert!(!gate.admit(&mut hidden));
        assert!(frame(&ctx, &mut gate, input(t + 1.5, vec![]), |_| {}));
    }
}
