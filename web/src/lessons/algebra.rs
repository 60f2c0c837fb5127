//! The algebra lesson's panel (`lesson=algebra`): q1 and q2 editable as four numbers and as
//! axis-angle, each with a Normalize button, and the lesson's numbers: lengths, dot, the two
//! products with the lecture's component formulas filled in, their difference next to
//! 2 (0, v1 × v2), the i, j, k table with the slide's kj entry corrected, the lecture's matrix
//! of q1 as typed and normalized, and q1 composed with the camera in both frames.
//!
//! Every number shown is read from the report's `algebra` object (the JSON `state()` returns),
//! computed from the state after this frame's edits.

use eframe::egui;
use glam::DVec3;
use hypercam_core::json::Json;
use hypercam_core::lessons::algebra::keys::check;
use hypercam_core::lessons::algebra::model::{MAX_COMPONENT, unit};
use hypercam_core::numbers::{fixed, list};
use hypercam_core::quat;
use hypercam_core::state::State;
use hypercam_core::theme::Palette;

use crate::rows::{num, nums};

const DECIMALS: usize = 4;

fn text(j: Option<&Json>) -> String {
    match j {
        Some(Json::Str(s)) => s.clone(),
        _ => String::new(),
    }
}

fn flag(j: Option<&Json>) -> bool {
    matches!(j, Some(Json::Bool(true)))
}

fn mono(ui: &mut egui::Ui, s: impl Into<String>) {
    ui.label(egui::RichText::new(s.into()).monospace());
}

/// Secondary text, in the muted text colour of the state's palette.
fn muted(ui: &mut egui::Ui, palette: &Palette, s: impl Into<String>) {
    ui.label(egui::RichText::new(s.into()).color(crate::labels::color(palette.text_muted)));
}

/// Shows the lesson's panel when the state is in the algebra lesson; edits q1 and q2. The
/// numbers are the frame's `report` (an edit shows in the next frame, which the app asks for).
pub struct Panel;

impl super::LessonPanel for Panel {
    fn sections(&mut self, ui: &mut egui::Ui, state: &mut State, report: &Json) {
        show(ui, state, report);
    }
}

fn show(ui: &mut egui::Ui, state: &mut State, report: &Json) {
    let Some(a) = report.get("algebra") else {
        return;
    };
    let pal = state.presentation.theme.palette();
    egui::CollapsingHeader::new("q₁ and q₂").default_open(true).show(ui, |ui| {
        let mut pair = state.algebra;
        edit(ui, pal, "q₁", a.get("q1"), &mut pair.q1);
        edit(ui, pal, "q₂", a.get("q2"), &mut pair.q2);
        state.algebra = pair;
    });
    egui::CollapsingHeader::new("Products").default_open(true).show(ui, |ui| products(ui, pal, a));
    egui::CollapsingHeader::new("i, j, k").default_open(true).show(ui, |ui| table(ui, pal, a));
    egui::CollapsingHeader::new("Matrix of q₁ (the lecture's formula)").default_open(true).show(ui, |ui| matrix(ui, pal, a));
    egui::CollapsingHeader::new("q₁ applied to the camera").default_open(true).show(ui, |ui| composition(ui, pal, a));
}

/// One quaternion: its four typed numbers, its axis-angle (of the normalized), Normalize, and
/// its length and conjugate. `j` is its object in the report.
fn edit(ui: &mut egui::Ui, pal: &Palette, name: &str, j: Option<&Json>, q: &mut glam::DQuat) {
    let Some(j) = j else { return };
    let typed = nums(j.get("typed"));
    let Ok(mut c) = <[f64; 4]>::try_from(typed) else {
        return;
    };
    let length = num(j.get("length"));
    let mut problem = None;
    if crate::quat_edit::row(ui, egui::RichText::new(name).strong(), &mut c, -MAX_COMPONENT..=MAX_COMPONENT) {
        match check(c) {
            Ok(next) => *q = next,
            Err(e) => problem = Some(hypercam_core::state::StateError::new(&name.replace('₁', "1").replace('₂', "2"), e).to_string()),
        }
    }
    let axis = nums(j.get("axis"));
    let (Ok(mut axis), mut angle) = (<[f64; 3]>::try_from(axis), num(j.get("angle_deg"))) else {
        return;
    };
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
    muted(ui, pal, format!("{name}* = {}   normalized {}", list(&nums(j.get("conjugate")), DECIMALS), list(&nums(j.get("normalized")), DECIMALS)));
    if let Some(p) = problem {
        ui.colored_label(crate::labels::color(pal.alert), p);
    }
    ui.add_space(4.0);
}

fn products(ui: &mut egui::Ui, pal: &Palette, a: &Json) {
    mono(ui, format!("dot(q₁, q₂) = {}   (normalized: {})", fixed(num(a.get("dot")), DECIMALS), fixed(num(a.get("dot_normalized")), DECIMALS)));
    for key in ["q1q2", "q2q1"] {
        let Some(p) = a.get(key) else { continue };
        ui.strong(format!("{} = {}", text(p.get("name")), list(&nums(p.get("value")), DECIMALS)));
        if let Some(Json::Arr(lines)) = p.get("formulas") {
            for l in lines {
                mono(ui, text(Some(l)));
            }
        }
    }
    if let Some(Json::Arr(lines)) = a.get("vector_form") {
        muted(ui, pal, lines.iter().map(|l| text(Some(l))).collect::<Vec<_>>().join(",  "));
    }
    mono(ui, format!("q₁q₂ − q₂q₁  = {}", list(&nums(a.get("difference")), DECIMALS)));
    mono(ui, format!("2(0, v₁ × v₂) = {}", list(&nums(a.get("twice_cross")), DECIMALS)));
    let says = if flag(a.get("commute")) { "v₁ ∥ v₂: the two products agree" } else { "v₁ ∦ v₂: the products differ (non-commutative)" };
    ui.label(says);
    let anti = if flag(a.get("anticommute")) {
        "here q₁q₂ = −q₂q₁ does hold"
    } else {
        "and q₁q₂ ≠ −q₂q₁: the slide's \"anti-commutative\" is wrong"
    };
    muted(ui, pal, anti);
}

fn table(ui: &mut egui::Ui, pal: &Palette, a: &Json) {
    let Some(Json::Arr(cells)) = a.get("table") else {
        return;
    };
    egui::Grid::new("ijk").striped(true).spacing([14.0, 4.0]).show(ui, |ui| {
        mono(ui, "row·col");
        for h in ["i", "j", "k"] {
            mono(ui, h);
        }
        ui.end_row();
        for (k, c) in cells.iter().enumerate() {
            if k % 3 == 0 {
                mono(ui, text(c.get("row")));
            }
            let value = text(c.get("value"));
            if flag(c.get("corrected")) {
                let s = format!("{value} (the lecture says {})", text(c.get("slide")));
                ui.label(egui::RichText::new(s).monospace().strong().color(crate::labels::color(pal.alert)));
            } else {
                mono(ui, value);
            }
            if k % 3 == 2 {
                ui.end_row();
            }
        }
    });
    muted(ui, pal, "i² = j² = k² = ijk = −1; i, j, k are imaginary units");
}

fn matrix(ui: &mut egui::Ui, pal: &Palette, a: &Json) {
    let Some(m) = a.get("matrix") else { return };
    muted(ui, pal, text(m.get("formula")));
    for (key, title) in [("typed", "q₁ as typed"), ("normalized", "q₁ normalized")] {
        let Some(x) = m.get(key) else { continue };
        ui.strong(format!("{title}: |q| = {}", fixed(num(x.get("length")), 6)));
        if let Some(Json::Arr(rows)) = x.get("matrix") {
            let t = rows.iter().map(|r| nums(Some(r)).iter().map(|v| format!("{:>9}", fixed(*v, DECIMALS))).collect::<String>()).collect::<Vec<_>>();
            mono(ui, t.join("\n"));
        }
        let verdict = if flag(x.get("is_rotation")) { "a rotation" } else { "not a rotation" };
        mono(ui, format!("det = {}, max |RᵀR − I| = {}: {verdict}", fixed(num(x.get("det")), 6), fixed(num(x.get("orthogonality_error")), 6)));
    }
}

fn composition(ui: &mut egui::Ui, pal: &Palette, a: &Json) {
    let Some(c) = a.get("composition") else {
        return;
    };
    mono(ui, format!("q     = {}", list(&nums(c.get("q")), DECIMALS)));
    mono(ui, format!("q₁·q  = {}", list(&nums(c.get("world")), DECIMALS)));
    muted(ui, pal, text(c.get("world_formula")));
    mono(ui, format!("q·q₁  = {}", list(&nums(c.get("local")), DECIMALS)));
    muted(ui, pal, text(c.get("local_formula")));
    muted(ui, pal, format!("the two differ by {}°", fixed(num(c.get("angle_deg")), 2)));
}
