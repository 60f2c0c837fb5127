//! The interpolation lesson's panel: the keys a and b (typed, or taken from the camera after a
//! drag), t with Play/Pause, the method and the way, and two plots over t of |q(t)| and of the
//! angular speed for each method, drawn from the report's `interp.plot` samples (the core
//! computes them, so the plots show exactly the report's numbers).

use eframe::egui;
use glam::DQuat;
use hypercam_core::interp::{Method, Way};
use hypercam_core::lessons;
use hypercam_core::lessons::slerp::scene::color;
use hypercam_core::numbers::fixed;
use hypercam_core::quat;
use hypercam_core::report::Report;
use hypercam_core::state::{Interp, Rotation, State};
use hypercam_core::theme::Palette;

use crate::ui::animation::{End, Motion, Player};
use crate::ui::labels;

/// t: a to b in 4 s, looping.
const T: Motion = Motion { id: "play-t", play: "Play t", slider: "t", suffix: "", range: 0.0..=1.0, per_second: 0.25, end: End::Loop };

#[derive(Default)]
pub struct Panel {
    player: Player,
    /// The last interpolation seen, so that after a drag (which makes the camera a free
    /// quaternion) the camera can become one of its keys again.
    last: Option<Interp>,
}

impl super::LessonPanel for Panel {
    fn player(&mut self) -> Option<&mut Player> {
        Some(&mut self.player)
    }
    fn has_interp_controls(&self) -> bool {
        true
    }

    fn show(&mut self, ui: &mut egui::Ui, state: &mut State, report: &Report, buttons: &mut super::Buttons) {
        let Some(mut i) = state.interp else {
            self.dragged(ui, state, buttons);
            return;
        };
        let pal = state.presentation.theme.palette();
        self.player.row(ui, &T, &mut i.t, buttons);
        ui.horizontal(|ui| {
            ui.label("camera follows");
            for m in Method::ALL {
                // As text on the panel's background: legible there (the contrast palette darkens it).
                let text = pal.legible(color(pal, m), pal.background);
                ui.selectable_value(&mut i.method, m, egui::RichText::new(m.name()).color(labels::color(text)));
            }
        });
        ui.horizontal(|ui| {
            for w in Way::ALL {
                ui.selectable_value(&mut i.way, w, format!("{} way", w.name()));
            }
        });
        let camera = state.orientation();
        key(ui, "a", &mut i.a);
        key(ui, "b", &mut i.b);
        ui.horizontal(|ui| {
            // The camera is the interpolant now: it becomes the key, and t moves to that key so
            // the camera stays where it is.
            let set_a = ui.button("Set a from camera");
            let set_b = ui.button("Set b from camera");
            buttons.extend([("set-a", set_a.rect), ("set-b", set_b.rect)]);
            if set_a.clicked() {
                (i.a, i.t) = (camera, 0.0);
            }
            if set_b.clicked() {
                (i.b, i.t) = (camera, 1.0);
            }
        });
        state.interp = Some(i);
        self.last = Some(i);
        plots(ui, pal, report);
    }
}

impl Panel {
    /// After a drag the camera is a free quaternion: offer to make it a key again.
    fn dragged(&mut self, ui: &mut egui::Ui, state: &mut State, buttons: &mut super::Buttons) {
        // The keys last seen, else the lesson's opening ones (the registry's tests check that
        // it interpolates; were it not to, the other key is the camera itself).
        let keys =
            self.last.or_else(|| State::parse(lessons::find(lessons::slerp::NAME).map_or("", |l| l.info().state)).ok().and_then(|p| p.state.interp));
        let camera = state.orientation();
        let keys = keys.unwrap_or(Interp { a: camera, b: camera, t: 0.0, method: Default::default(), way: Default::default() });
        ui.label("The camera was dragged: make it a key of the interpolation.");
        let mut chosen = None;
        ui.horizontal(|ui| {
            let set_a = ui.button("Set a from camera");
            let set_b = ui.button("Set b from camera");
            buttons.extend([("set-a", set_a.rect), ("set-b", set_b.rect)]);
            if set_a.clicked() {
                chosen = Some(Interp { a: camera, t: 0.0, ..keys });
            }
            if set_b.clicked() {
                chosen = Some(Interp { b: camera, t: 1.0, ..keys });
            }
        });
        if let Some(i) = chosen {
            // An interpolating state is the quaternion model with the identity under it (its
            // one canonical form); the distance is kept.
            let (mut next, _) = state.with_model("quat");
            next.rotation = Rotation::Quat(DQuat::IDENTITY);
            next.interp = Some(i);
            *state = next;
        }
    }
}

/// A key's four components, typed; normalized when changed (a zero key is refused).
fn key(ui: &mut egui::Ui, name: &str, q: &mut DQuat) {
    let mut c = quat::to_wxyz(*q);
    let changed = crate::ui::quat_edit::row(ui, format!("{name} ="), &mut c, f64::NEG_INFINITY..=f64::INFINITY);
    if changed && let Some(n) = quat::normalize(quat::from_wxyz(c)) {
        *q = n;
    }
}

/// The two plots of the report's samples, with the current t marked, in the state's palette.
fn plots(ui: &mut egui::Ui, pal: &Palette, r: &Report) {
    let Some(i) = &r.interp else { return };
    let ts = &i.plot.t;
    let t_now = i.t;
    let norms: Vec<_> = i.plot.curves.iter().map(|c| (c.method, c.norm.clone())).collect();
    // A speed without a value is NaN, so the samples stay aligned with t.
    let speeds: Vec<_> = i.plot.curves.iter().map(|c| (c.method, c.speed_deg.iter().map(|s| s.unwrap_or(f64::NAN)).collect())).collect();
    let lerp_mid = norms[2].1.get(ts.len() / 2).copied().unwrap_or(f64::NAN);
    ui.label(format!("|q(t)|: slerp and nlerp stay on S³; lerp dips to {} at t = 0.5", fixed(lerp_mid, 3)));
    plot(ui, pal, ts, &norms, 1.05, t_now);
    let top = speed_top(&speeds);
    ui.label(format!("angular speed, degrees per unit t (top {}): slerp's is flat", fixed(top, 1)));
    plot(ui, pal, ts, &speeds, 1.1 * top, t_now);
    // What leaves the plot is said with its true value, and where the speed has no value.
    for (m, ys) in &speeds {
        if let Some((t, peak)) = ts.iter().zip(ys).filter(|(_, y)| y.is_finite()).map(|(t, y)| (*t, *y)).max_by(|a, b| a.1.total_cmp(&b.1))
            && peak > 1.1 * top
        {
            ui.colored_label(
                labels::color(color(pal, *m)),
                format!("↑ {} peaks off the plot: {}°/unit t at t = {}", m.name(), sci(peak), fixed(t, 3)),
            );
        }
        let undefined: Vec<String> = ts.iter().zip(ys).filter(|(_, y)| y.is_nan()).map(|(t, _)| fixed(*t, 3)).collect();
        if !undefined.is_empty() {
            ui.colored_label(
                labels::color(color(pal, *m)),
                format!("{}: no speed at t = {} (the chord passes through 0: no orientation there)", m.name(), undefined.join(", ")),
            );
        }
    }
}

/// The top of the speed plot: the largest speed within ten times slerp's (slerp's is constant,
/// the scale of the lesson), so a spike of lerp through nearly the origin (10⁸ °/unit) does
/// not flatten the curves it is compared with; it leaves the plot and is named below it.
fn speed_top(speeds: &[(Method, Vec<f64>)]) -> f64 {
    let slerp = speeds.iter().find(|(m, _)| *m == Method::Slerp).and_then(|(_, v)| v.iter().copied().find(|x| x.is_finite())).unwrap_or(0.0);
    let all = speeds.iter().flat_map(|(_, v)| v.iter().copied()).filter(|v| v.is_finite());
    let cap = if slerp > 0.0 { 10.0 * slerp } else { f64::INFINITY };
    all.filter(|v| *v <= cap).fold(slerp.max(1.0), f64::max)
}

/// A number in a short form: fixed below 10⁵, else with a power of ten (4.58e8).
fn sci(x: f64) -> String {
    if x.abs() < 1e5 { fixed(x, 1) } else { format!("{x:.3e}") }
}

/// One plot: each method's samples over t in [0, 1] from 0 to `y_max` (a sample above it is
/// drawn at the top edge with an arrow, a sample without a value leaves a gap), a line at t now.
fn plot(ui: &mut egui::Ui, pal: &Palette, ts: &[f64], curves: &[(Method, Vec<f64>)], y_max: f64, t_now: f64) {
    let size = egui::vec2(ui.available_width().min(300.0), 80.0);
    let (rect, _) = ui.allocate_exact_size(size, egui::Sense::hover());
    let painter = ui.painter_at(rect);
    painter.rect_filled(rect, 2.0, labels::color(pal.background));
    painter.rect_stroke(rect, 2.0, egui::Stroke::new(pal.line_scale, labels::color(pal.panel_border)), egui::StrokeKind::Inside);
    let at = |t: f64, y: f64| {
        let y = (y / y_max).clamp(0.0, 1.0);
        egui::pos2(rect.left() + (t as f32) * rect.width(), rect.bottom() - (y as f32) * rect.height())
    };
    // The value 1 (|q| = 1, or the first gridline) as a faint line.
    if y_max > 1.0 {
        painter.line_segment([at(0.0, 1.0), at(1.0, 1.0)], egui::Stroke::new(pal.line_scale, labels::color(pal.grid)));
    }
    // Drawn lerp, nlerp, slerp, each thinner than the last, so curves that coincide (nlerp's
    // and lerp's speed are one curve for the short way: q/|q| is the same orientation) show
    // as stripes rather than one hiding the other.
    for (k, (m, ys)) in curves.iter().rev().enumerate() {
        let stroke = egui::Stroke::new((4.5 - 1.5 * k as f32) * pal.line_scale, labels::color(color(pal, *m)));
        // Runs of defined samples; a gap where the speed has no value.
        let mut run: Vec<egui::Pos2> = Vec::new();
        for (t, y) in ts.iter().zip(ys) {
            if y.is_finite() {
                run.push(at(*t, *y));
                if *y > y_max {
                    // Off the top: an arrow up at the edge says the curve goes on.
                    let p = at(*t, *y);
                    painter.line_segment([p + egui::vec2(-4.0, 6.0), p], stroke);
                    painter.line_segment([p + egui::vec2(4.0, 6.0), p], stroke);
                }
            } else if !run.is_empty() {
                painter.add(egui::Shape::line(std::mem::take(&mut run), stroke));
            }
        }
        painter.add(egui::Shape::line(run, stroke));
    }
    let x = at(t_now.clamp(0.0, 1.0), 0.0).x;
    painter.line_segment([egui::pos2(x, rect.top()), egui::pos2(x, rect.bottom())], egui::Stroke::new(pal.line_scale, labels::color(pal.text)));
}
