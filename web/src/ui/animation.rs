//! The one animation mechanism of the app: a player that advances a parameter of the state by
//! real time while it plays.
//!
//! The parameter itself is always part of the state (`turn`, `t`, `replay`), so any frame of an
//! animation is a state string, a URL, a golden and a CLI picture, and a test sets it directly
//! instead of waiting. The player holds only "playing or not" and the time of the last frame;
//! while it plays it asks egui for the next frame (`request_repaint`), and when it stops the app
//! goes back to drawing only on input.

use std::ops::RangeInclusive;

use eframe::egui;

/// What the parameter does at the end of its range.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum End {
    /// Starts again from the beginning (a cyclic motion: the turn, t).
    Loop,
    /// Goes back to the beginning and stops (a motion that returns to its start: the replay).
    Once,
}

/// Tells every player whether the user asked for reduced motion (`prefers-reduced-motion`, from
/// the page): no animation of the app starts by itself anyway, and with it each Play button
/// says so. Kept in egui's context (the one value every panel's player can read without each
/// panel carrying it).
pub fn set_reduced_motion(ctx: &egui::Context, on: bool) {
    ctx.data_mut(|d| d.insert_temp(reduced_motion_id(), on));
}

/// Whether the user asked for reduced motion (see [`set_reduced_motion`]).
#[must_use]
pub fn reduced_motion(ctx: &egui::Context) -> bool {
    ctx.data(|d| d.get_temp(reduced_motion_id())).unwrap_or(false)
}

fn reduced_motion_id() -> egui::Id {
    egui::Id::unique("reduced-motion")
}

/// A frame longer than this (a hidden tab, a slow machine) counts as this long, so a motion
/// never jumps.
const MAX_STEP_S: f64 = 0.1;

/// A lesson's animated parameter: how it moves and what its row of controls says. The three
/// animated lessons (the turn, the replay, t) are each one of these and one [`Player`].
#[derive(Clone, Debug)]
pub struct Motion {
    /// The Play button's name in the page's `layout().buttons` (the browser tests click it).
    pub id: &'static str,
    /// The Play button's text.
    pub play: &'static str,
    /// The slider's text and the unit after its value.
    pub slider: &'static str,
    pub suffix: &'static str,
    pub range: RangeInclusive<f64>,
    pub per_second: f64,
    pub end: End,
}

/// Play/pause for one parameter.
#[derive(Clone, Copy, Debug, Default)]
pub struct Player {
    playing: bool,
    /// egui's clock at the last advance, seconds.
    last: Option<f64>,
}

impl Player {
    #[must_use]
    pub fn playing(&self) -> bool {
        self.playing
    }

    pub fn play(&mut self) {
        self.playing = true;
        self.last = None;
    }

    pub fn stop(&mut self) {
        self.playing = false;
        self.last = None;
    }

    /// A Play / Pause button; returns its response (the page's tests find it by its rect).
    pub fn button(&mut self, ui: &mut egui::Ui, play: &str) -> egui::Response {
        // ▮▮, not ⏸ (U+23F8): the one font has no glyph for it, and egui would draw a box.
        let label = if self.playing { "▮▮ Pause".to_owned() } else { format!("▶ {play}") };
        let response = ui.button(label);
        if response.clicked() {
            if self.playing {
                self.stop();
            } else {
                self.play();
                // The first step is the next frame's (this one's advance has run): ask for it,
                // as egui draws no frame after a click by itself (crate::host::repaint).
                ui.ctx().request_repaint();
            }
        }
        if !self.playing && reduced_motion(ui.ctx()) {
            ui.weak("reduced motion: paused until you press it")
                .on_hover_text("Your system asks for reduced motion, so no animation starts by itself");
        }
        response
    }

    /// The whole control of a [`Motion`]: advances `value` while playing, then shows the Play
    /// button and the slider in one row (dragging the slider pauses); the button's rect goes
    /// to `buttons` under the motion's id.
    pub fn row(&mut self, ui: &mut egui::Ui, motion: &Motion, value: &mut f64, buttons: &mut Vec<(&'static str, egui::Rect)>) {
        self.advance(ui.ctx(), value, motion.range.clone(), motion.per_second, motion.end);
        ui.horizontal(|ui| {
            buttons.push((motion.id, self.button(ui, motion.play).rect));
            let mut slider = egui::Slider::new(value, motion.range.clone()).text(motion.slider);
            if !motion.suffix.is_empty() {
                slider = slider.suffix(motion.suffix);
            }
            if ui.add(slider).drag_started() {
                self.stop();
            }
        });
    }

    /// While playing: moves `value` on by `per_second` times the real time since the last
    /// frame, within `range` (wrapping or stopping at the end by `end`), and asks for the next
    /// frame. Returns true when it changed `value`.
    pub fn advance(&mut self, ctx: &egui::Context, value: &mut f64, range: RangeInclusive<f64>, per_second: f64, end: End) -> bool {
        if !self.playing {
            return false;
        }
        let now = ctx.input(|i| i.time);
        let dt = self.last.map_or(0.0, |last| (now - last).clamp(0.0, MAX_STEP_S));
        self.last = Some(now);
        ctx.request_repaint();
        let (next, keep_playing) = step(*value, dt * per_second, range, end);
        if !keep_playing {
            self.stop();
        }
        let changed = next != *value;
        *value = next;
        changed
    }
}

/// `value + delta` within `range`: wrapped to the start past the end (`Loop`), or back to the
/// start and stopped (`Once`, the bool is false then). A value outside the range starts over.
#[must_use]
pub fn step(value: f64, delta: f64, range: RangeInclusive<f64>, end: End) -> (f64, bool) {
    let (lo, hi) = (*range.start(), *range.end());
    let len = hi - lo;
    if !len.is_finite() || len <= 0.0 || !value.is_finite() || !delta.is_finite() {
        return (lo, false);
    }
    let next = if (lo..=hi).contains(&value) { value + delta } else { lo };
    match end {
        _ if next < hi => (next.max(lo), true),
        End::Loop => (lo + (next - lo) % len, true),
        End::Once => (lo, false),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_loop_wraps_and_a_single_run_returns_to_its_start() {
        assert_eq!(step(700.0, 30.0, 0.0..=720.0, End::Loop), (10.0, true));
        assert_eq!(step(10.0, 30.0, 0.0..=720.0, End::Loop), (40.0, true));
        assert_eq!(step(0.9, 0.2, 0.0..=1.0, End::Once), (0.0, false));
        assert_eq!(step(0.5, 0.2, 0.0..=1.0, End::Once), (0.7, true));
        // Nonsense in, the start out.
        assert_eq!(step(f64::NAN, 0.2, 0.0..=1.0, End::Loop), (0.0, false));
        assert_eq!(step(5.0, 0.2, 0.0..=1.0, End::Loop), (0.0, true));
    }

    #[test]
    fn a_paused_player_changes_nothing() {
        let ctx = egui::Context::default();
        let mut p = Player::default();
        let mut v = 0.25;
        assert!(!p.advance(&ctx, &mut v, 0.0..=1.0, 1.0, End::Loop));
        assert_eq!(v, 0.25);
        p.play();
        assert!(p.playing());
        // The first frame of a play only starts the clock.
        p.advance(&ctx, &mut v, 0.0..=1.0, 1.0, End::Loop);
        assert_eq!(v, 0.25);
    }
}
