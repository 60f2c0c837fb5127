//! The one quaternion editor: a name, then w, x, y, z, each dragged or typed. Every quaternion
//! the panel edits (the free camera's q, the interpolation's keys a and b, the algebra lesson's
//! q₁ and q₂) is this row; what a change means (normalized at once, kept as typed, checked
//! against limits) is the caller's, since the lessons differ exactly there.

use std::ops::RangeInclusive;

use eframe::egui;

/// One row: `name` (left out when empty), then the four components in the order `w, x, y, z`,
/// each within `range`, four decimals. True when one of them changed this frame.
pub fn row(ui: &mut egui::Ui, name: impl Into<egui::WidgetText>, c: &mut [f64; 4], range: RangeInclusive<f64>) -> bool {
    row_in(ui, name, ["w", "x", "y", "z"], c, range)
}

/// [`row`] with the components in another order, named `components` (a system's, with
/// `conv=`: scipy's `x, y, z, w`, `QuatOrder::letters`).
pub fn row_in(ui: &mut egui::Ui, name: impl Into<egui::WidgetText>, components: [&str; 4], c: &mut [f64; 4], range: RangeInclusive<f64>) -> bool {
    let name = name.into();
    // Each field's name for screen readers (and the panel tests): "w", or "q₁ w" after a name.
    let prefix = name.text().trim_end_matches(" =").to_owned();
    let mut changed = false;
    ui.horizontal(|ui| {
        if !name.is_empty() {
            ui.label(name);
        }
        for (v, component) in c.iter_mut().zip(components) {
            ui.label(component);
            let field = ui.add(egui::DragValue::new(v).speed(0.01).range(range.clone()).max_decimals(4));
            let accessible = if prefix.is_empty() { component.to_owned() } else { format!("{prefix} {component}") };
            changed |= field.accessible_name(accessible).changed();
        }
    });
    changed
}
