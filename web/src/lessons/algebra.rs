//! The algebra lesson's panel (`lesson=algebra`): q1 and q2 editable as four numbers and as
//! axis-angle, each with a Normalize button, and the lesson's numbers: lengths, dot, the two
//! products with the lecture's component formulas filled in, their difference next to
//! 2 (0, v1 × v2), the i, j, k table with the slide's kj entry corrected, the lecture's matrix
//! of q1 as typed and normalized, and q1 composed with the camera in both frames.
//!
//! Every number shown is the lesson's typed report (`lessons::algebra::report`, the numbers
//! `state()`'s `algebra` object is written from), of the state before this frame's edits.

use eframe::egui;
use glam::DVec3;
use hypercam_core::lessons::algebra::keys::check;
use hypercam_core::lessons::algebra::model::{MAX_COMPONENT, Pair, unit};
use hypercam_core::lessons::algebra::report::{AlgebraReport, One};
use hypercam_core::numbers::{fixed, list};
use hypercam_core::quat;
use hypercam_core::report::Report;
use hypercam_core::state::State;
use hypercam_core::theme::Palette;

const DECIMALS: usize = 4;

fn mono(ui: &mut egui::Ui, s: impl Into<String>) {
    ui.label(egui::RichText::new(s.into()).monospace());
}

/// Secondary text, in the muted text colour of the state's palette.
fn muted(ui: &mut egui::Ui, palette: &Palette, s: impl Into<String>) {
    ui.label(egui::RichText::new(s.into()).color(crate::ui::labels::color(palette.text_muted)));
}

/// Shows the lesson's panel when the state is in the algebra lesson; edits q1 and q2. The
/// numbers are of the state the frame began with (an edit shows in the next frame, which the
/// app asks for).
pub struct Panel;

impl super::LessonPanel for Panel {
    fn sections(&mut self, ui: &mut egui::Ui, state: &mut State, _report: &Report) {
        show(ui, state);
    }
}

fn show(ui: &mut egui::Ui, state: &mut State) {
    let a = hypercam_core::lessons::algebra::report::report(state);
    let a = &a;
    let pal = state.presentation.theme.palette();
    egui::CollapsingHeader::new("q₁ and q₂").default_open(true).show(ui, |ui| {
        let mut pair = state.params.get::<Pair>();
        edit(ui, pal, "q₁", &a.q1, &mut pair.q1);
        edit(ui, pal, "q₂", &a.q2, &mut pair.q2);
        state.params.set(pair);
    });
    egui::CollapsingHeader::new("Products").default_open(true).show(ui, |ui| products(ui, pal, a));
    egui::CollapsingHeader::new("i, j, k").default_open(true).show(ui, |ui| table(ui, pal, a));
    egui::CollapsingHeader::new("Matrix of q₁ (the lecture's formula)").default_open(true).show(ui, |ui| matrix(ui, pal, a));
    egui::CollapsingHeader::new("q₁ applied to the camera").default_open(true).show(ui, |ui| composition(ui, pal, a));
}

/// One quaternion: its four typed numbers, its axis-angle (of the normalized), Normalize, and
/// its length and conjugate. `j` is its numbers in the lesson's report.
fn edit(ui: &mut egui::Ui, pal: &Palette, name: &str, j: &One, q: &mut glam::DQuat) {
    let mut c = quat::to_wxyz(*q);
    let length = j.length;
    let mut problem = None;
    if crate::ui::quat_edit::row(ui, egui::RichText::new(name).strong(), &mut c, -MAX_COMPONENT..=MAX_COMPONENT) {
        match check(c) {
            Ok(next) => *q = next,
            Err(e) => problem = Some(hypercam_core::state::StateError::new(&name.replace('₁', "1").replace('₂', "2"), e).to_string()),
        }
    }
    let (mut axis, mut angle) = (j.axis, j.angle_deg);
    ui.horizontal(|ui| {
        ui.label("axis");
        let mut changed = false;
        for v in &mut axis {
            changed |= ui.add(egui::DragValue::new(v).speed(0.01).range(-1.0..=1.0).max_decimals(3)).changed();
        }
        ui.label("angle");
        changed |= ui.add(egui::DragValue::new(&mut angle).speed(0.5).range(-720.0..=720.0).suffix("°").max_decimals(2)).changed();
        // The typed length is kept: axis-angle sets the direction of q on its sphere.
        if changed
            && let Some(u) = quat::from_axis_angle(DVec3::from_array(axis), angle.to_radians())
            && let Ok(next) = check(quat::to_wxyz(u * length))
        {
            *q = next;
        }
    });
    ui.horizontal(|ui| {
        muted(ui, pal, format!("|{name}| = {}", fixed(length, 6)));
        if ui.add_enabled((length - 1.0).abs() > 1e-15, egui::Button::new("Normalize")).on_hover_text("Divide by the length").clicked() {
            *q = unit(*q);
        }
    });
    muted(ui, pal, format!("{name}* = {}   normalized {}", list(&j.conjugate, DECIMALS), list(&j.normalized, DECIMALS)));
    if let Some(p) = problem {
        ui.colored_label(crate::ui::labels::color(pal.alert), p);
    }
    ui.add_space(4.0);
}

fn products(ui: &mut egui::Ui, pal: &Palette, a: &AlgebraReport) {
    mono(ui, format!("dot(q₁, q₂) = {}   (normalized: {})", fixed(a.dot, DECIMALS), fixed(a.dot_normalized, DECIMALS)));
    for p in [&a.q1q2, &a.q2q1] {
        ui.strong(format!("{} = {}", p.name, list(&p.value, DECIMALS)));
        for l in &p.formulas {
            mono(ui, l.as_str());
        }
    }
    muted(ui, pal, a.vector_form.join(",  "));
    mono(ui, format!("q₁q₂ − q₂q₁  = {}", list(&a.difference, DECIMALS)));
    mono(ui, format!("2(0, v₁ × v₂) = {}", list(&a.twice_cross, DECIMALS)));
    let says = if a.commute { "v₁ ∥ v₂: the two products agree" } else { "v₁ ∦ v₂: the products differ (non-commutative)" };
    ui.label(says);
    let anti = if a.anticommute {
        "here q₁q₂ = −q₂q₁ does hold"
    } else {
        "and q₁q₂ ≠ −q₂q₁: the slide's \"anti-commutative\" is wrong"
    };
    muted(ui, pal, anti);
}

fn table(ui: &mut egui::Ui, pal: &Palette, a: &AlgebraReport) {
    egui::Grid::new("ijk").striped(true).spacing([14.0, 4.0]).show(ui, |ui| {
        mono(ui, "row·col");
        for h in ["i", "j", "k"] {
            mono(ui, h);
        }
        ui.end_row();
        for (k, c) in a.table.iter().enumerate() {
            if k % 3 == 0 {
                mono(ui, c.row);
            }
            if c.corrected {
                let s = format!("{} (the lecture says {})", c.value, c.slide.unwrap_or_default());
                ui.label(egui::RichText::new(s).monospace().strong().color(crate::ui::labels::color(pal.alert)));
            } else {
                mono(ui, c.value.as_str());
            }
            if k % 3 == 2 {
                ui.end_row();
            }
        }
    });
    muted(ui, pal, "i² = j² = k² = ijk = −1; i, j, k are imaginary units");
}

fn matrix(ui: &mut egui::Ui, pal: &Palette, a: &AlgebraReport) {
    let m = &a.matrix;
    muted(ui, pal, m.formula);
    for (x, title) in [(&m.typed, "q₁ as typed"), (&m.normalized, "q₁ normalized")] {
        ui.strong(format!("{title}: |q| = {}", fixed(x.length, 6)));
        let t = x.matrix.iter().map(|r| r.iter().map(|v| format!("{:>9}", fixed(*v, DECIMALS))).collect::<String>()).collect::<Vec<_>>();
        mono(ui, t.join("\n"));
        let verdict = if x.is_rotation { "a rotation" } else { "not a rotation" };
        mono(ui, format!("det = {}, max |RᵀR − I| = {}: {verdict}", fixed(x.det, 6), fixed(x.orthogonality_error, 6)));
    }
}

fn composition(ui: &mut egui::Ui, pal: &Palette, a: &AlgebraReport) {
    let c = &a.composition;
    mono(ui, format!("q     = {}", list(&c.q, DECIMALS)));
    mono(ui, format!("q₁·q  = {}", list(&c.world, DECIMALS)));
    muted(ui, pal, c.world_formula);
    mono(ui, format!("q·q₁  = {}", list(&c.local, DECIMALS)));
    muted(ui, pal, c.local_formula);
    muted(ui, pal, format!("the two differ by {}°", fixed(c.angle_deg, 2)));
}
