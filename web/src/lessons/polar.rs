//! The polar lesson's mouse in the world view: a left-drag orbits (horizontal → azimuth,
//! vertical → elevation), a shift- or middle-drag pans the center in the camera's image
//! plane, the wheel zooms (the radius, multiplicatively).
//!
//! Like the arcball, a drag is computed from the press point and the values at the press
//! each frame, never summed over small steps: dragging back to the press point restores the
//! camera exactly. The mapping makes the camera follow the pointer in the world view: the
//! eye on the near side of its orbit moves right when the azimuth grows (the observer looks
//! from azimuth 35°), so dragging right turns the azimuth up; dragging up raises the eye.

use eframe::egui;
use glam::DVec3;
use hypercam_core::numbers::fixed;
use hypercam_core::quat;
use hypercam_core::report::Report;
use hypercam_core::state::{Rotation, State};

use crate::ui::rows::{DECIMALS, Rows};

/// The lesson's panel: its controls are the mouse in the world view (orbit, pan, zoom).
#[derive(Default)]
pub struct Panel {
    drag: Option<Drag>,
}

impl super::LessonPanel for Panel {
    fn rows(&self) -> Option<super::RowsFn> {
        Some(rows)
    }
    fn pointer(&mut self, input: &egui::InputState, world: egui::Rect, state: &mut State) -> bool {
        let dragged = super::follow(&mut self.drag, input, world, state);
        dragged | (applies(state) && wheel(input, world, state))
    }
    fn dragging(&self) -> bool {
        self.drag.is_some()
    }
    fn end_drag(&mut self) {
        self.drag = None;
    }
}

/// The polar values and the view's twist (the report's `polar` object), after the points of S³.
fn rows(rows: &mut Rows, report: &Report, _state: &State) {
    let p = &report.polar;
    rows.after("s of −q");
    rows.row("polar az, el, r", format!("{}°, {}°, {}", fixed(p.azimuth_deg, 2), fixed(p.elevation_deg, 2), fixed(p.radius, DECIMALS)));
    rows.row("view twist", format!("{}°", fixed(p.twist_deg, 2)));
}

/// Degrees of azimuth for a drag across the whole width of the world view (a full turn).
const AZIMUTH_PER_WIDTH: f64 = 360.0;
/// Degrees of elevation for a drag across its whole height (pole to pole).
const ELEVATION_PER_HEIGHT: f64 = 180.0;
/// The radius is multiplied by `exp(-WHEEL_ZOOM · Δy)` for a wheel step of Δy points (wheel
/// down, Δy < 0, moves away): 100 px of wheel is a factor e^0.2 ≈ 1.22.
const WHEEL_ZOOM: f64 = 0.002;
/// Points per wheel "line" and the radius range: the polar radius slider's, which clamps any
/// value it shows (so the wheel stops where the slider does; the state format takes any r > 0).
const POINTS_PER_LINE: f64 = 40.0;
pub const RADIUS_RANGE: (f64, f64) = (0.5, 30.0);

/// Whether the lesson's mouse applies: the polar model driving (the lesson's panel asks).
#[must_use]
pub fn applies(state: &State) -> bool {
    state.interp.is_none() && matches!(state.rotation, Rotation::Polar { .. })
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Mode {
    Orbit,
    Pan,
}

/// A polar drag in progress: what it started from.
#[derive(Clone, Copy, Debug)]
pub struct Drag {
    mode: Mode,
    press: egui::Pos2,
    last: egui::Pos2,
    size: egui::Vec2,
    /// Azimuth and elevation (degrees) and radius at the press.
    start: [f64; 3],
    target: DVec3,
    /// The camera's right and up vectors at the press (its image plane, for panning).
    right: DVec3,
    up: DVec3,
    /// World units per point for panning: the world view's scale (it frames the orbit of
    /// radius `r + 1.2 s` in its shorter side, see `scene::world`), so the center follows the
    /// pointer roughly as the world view shows it.
    per_point: f64,
}

/// An angle in degrees wrapped into [-180, 180), the azimuth slider's range.
fn wrap_degrees(a: f64) -> f64 {
    (a + 180.0).rem_euclid(360.0) - 180.0
}

impl super::WorldDrag for Drag {
    /// Starts a drag if the primary or middle button was just pressed inside the world view.
    fn begin(input: &egui::InputState, world: egui::Rect, state: &mut State) -> Option<Drag> {
        if !applies(state) {
            return None;
        }
        let pointer = &input.pointer;
        let middle = pointer.button_pressed(egui::PointerButton::Middle);
        if !(pointer.primary_pressed() || middle) {
            return None;
        }
        let press = pointer.press_origin()?;
        let Rotation::Polar { azimuth, elevation, radius } = state.rotation else { return None };
        if !world.contains(press) {
            return None;
        }
        let q = state.orientation();
        let s = hypercam_core::scene::camera_body::size(radius);
        Some(Drag {
            mode: if middle || input.modifiers.shift { Mode::Pan } else { Mode::Orbit },
            press,
            last: press,
            size: world.size(),
            start: [azimuth, elevation, radius],
            target: state.target,
            right: quat::rotate(q, DVec3::X),
            up: quat::rotate(q, DVec3::Y),
            per_point: 2.0 * (radius + 1.2 * s) / f64::from(world.width().min(world.height())),
        })
    }

    /// Applies the drag with the pointer where it is now; false once the buttons are up (the
    /// state of the release is the last one).
    fn update(&mut self, input: &egui::InputState, state: &mut State) -> bool {
        if let Some(p) = input.pointer.latest_pos() {
            self.last = p;
        }
        let d = self.last - self.press;
        let (dx, dy) = (f64::from(d.x), f64::from(d.y));
        let [azimuth, elevation, radius] = self.start;
        match self.mode {
            Mode::Orbit => {
                let azimuth = wrap_degrees(azimuth + AZIMUTH_PER_WIDTH * dx / f64::from(self.size.x));
                // Pixels grow downwards: dragging up (dy < 0) raises the eye.
                let elevation = (elevation - ELEVATION_PER_HEIGHT * dy / f64::from(self.size.y)).clamp(-90.0, 90.0);
                state.rotation = Rotation::Polar { azimuth, elevation, radius };
            }
            // The center (and the camera with it) follows the pointer in the camera's image
            // plane as it was at the press.
            Mode::Pan => state.target = self.target + self.per_point * (dx * self.right - dy * self.up),
        }
        input.pointer.any_down()
    }
}

/// Zooms with the wheel over the world view; returns whether the radius changed.
pub fn wheel(input: &egui::InputState, world: egui::Rect, state: &mut State) -> bool {
    let Rotation::Polar { azimuth, elevation, radius } = state.rotation else { return false };
    if !input.pointer.latest_pos().is_some_and(|p| world.contains(p)) {
        return false;
    }
    let mut dy = 0.0;
    for e in &input.events {
        if let egui::Event::MouseWheel { unit, delta, .. } = e {
            let scale = match unit {
                egui::MouseWheelUnit::Point => 1.0,
                egui::MouseWheelUnit::Line => POINTS_PER_LINE,
                egui::MouseWheelUnit::Page => f64::from(world.height()),
            };
            dy += f64::from(delta.y) * scale;
        }
    }
    if dy == 0.0 {
        return false;
    }
    let next = (radius * (-WHEEL_ZOOM * dy).exp()).clamp(RADIUS_RANGE.0, RADIUS_RANGE.1);
    if !next.is_finite() || next == radius {
        return false;
    }
    state.rotation = Rotation::Polar { azimuth, elevation, radius: next };
    true
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn azimuths_wrap_into_the_sliders_range() {
        assert_eq!(wrap_degrees(190.0), -170.0);
        assert_eq!(wrap_degrees(-190.0), 170.0);
        assert_eq!(wrap_degrees(40.0), 40.0);
        assert_eq!(wrap_degrees(180.0), -180.0);
    }
}
