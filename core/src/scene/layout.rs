//! Where each view goes on a picture, shared by the CLI, the snapshots and (later) the page.
//!
//! Rectangles are computed in CSS pixels and scaled to device pixels at the end, so a 4K
//! render is the 1080p one with every line and letter twice as large.

use glam::DVec2;

use super::sphere::hypersphere_view;
use super::world::{camera_view, world_view};
use super::{Panel, View, ViewKind};
use crate::state::{Lesson, State};
use crate::viewport::Rect;

/// Which views a picture shows.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum ViewChoice {
    /// What the camera sees, letterboxed to the lens' aspect.
    Camera,
    /// The world with the camera in it.
    World,
    Hypersphere,
    /// The world (with the camera's picture inset) beside the hypersphere.
    #[default]
    Both,
}

impl ViewChoice {
    pub const NAMES: &'static [&'static str] = &["camera", "world", "hypersphere", "both"];

    #[must_use]
    pub fn parse(s: &str) -> Option<ViewChoice> {
        match s {
            "camera" => Some(ViewChoice::Camera),
            "world" => Some(ViewChoice::World),
            "hypersphere" => Some(ViewChoice::Hypersphere),
            "both" => Some(ViewChoice::Both),
            _ => None,
        }
    }
}

/// The gap between a panel's edge and the camera inset, CSS px.
const INSET_MARGIN: f64 = 10.0;

/// The rectangles (CSS px) of the views of `choice` on a `w` x `h` CSS px picture, in drawing
/// order (an inset or overlay comes after the view it sits on). The state decides the shape:
/// the camera inset has its lens' aspect, and a lesson may show views of its own.
#[must_use]
pub fn layout(choice: ViewChoice, w: f64, h: f64, state: &State) -> Vec<(ViewKind, Rect)> {
    let camera_aspect = state.lens.aspect;
    let full = Rect::new(0.0, 0.0, w, h);
    match choice {
        ViewChoice::Camera => vec![(ViewKind::Camera, full.fit_aspect(camera_aspect))],
        ViewChoice::World => with_lesson_overlays(vec![(ViewKind::World, full)], state, full),
        ViewChoice::Hypersphere => vec![(ViewKind::Hypersphere, full)],
        ViewChoice::Both => {
            // Side by side on a landscape picture, stacked on a portrait one.
            let (world, sphere) = if w >= h {
                let half = (w / 2.0).round();
                (Rect::new(0.0, 0.0, half, h), Rect::new(half, 0.0, w - half, h))
            } else {
                let half = (h / 2.0).round();
                (Rect::new(0.0, 0.0, w, half), Rect::new(0.0, half, w, h - half))
            };
            let inset_w = (0.36 * world.w).min(0.42 * world.h * camera_aspect);
            let inset_h = inset_w / camera_aspect;
            let inset = Rect::new(world.x + INSET_MARGIN, world.y + world.h - inset_h - INSET_MARGIN, inset_w, inset_h);
            if state.lesson == Some(Lesson::DoubleCover) {
                let (q, minus) = super::lesson_doublecover::insets(world, camera_aspect);
                return vec![(ViewKind::World, world), (ViewKind::Hypersphere, sphere), (ViewKind::Camera, q), (ViewKind::CameraMinus, minus)];
            }
            // The camera-matrices lesson shows where the scene lands in NDC instead of S³.
            let right = if state.lesson == Some(crate::state::Lesson::Matrices) { ViewKind::Ndc } else { ViewKind::Hypersphere };
            with_lesson_overlays(vec![(ViewKind::World, world), (right, sphere), (ViewKind::Camera, inset)], state, world)
        }
    }
}

/// The arcball lesson's ball lies on the world view, drawn last (over the inset too: the
/// drag uses the whole ball, wherever the inset is).
fn with_lesson_overlays(mut views: Vec<(ViewKind, Rect)>, state: &State, world: Rect) -> Vec<(ViewKind, Rect)> {
    if state.lesson == Some(crate::state::Lesson::Arcball) {
        views.push((ViewKind::Ball, world));
    }
    views
}

/// The view of `kind` for a rectangle of `size` CSS px.
#[must_use]
pub fn build(state: &State, kind: ViewKind, size: DVec2) -> View {
    match kind {
        ViewKind::World => world_view(state, size),
        ViewKind::Camera if state.lesson == Some(Lesson::DoubleCover) => super::lesson_doublecover::camera_q_view(state),
        ViewKind::Camera => camera_view(state),
        ViewKind::CameraMinus => super::lesson_doublecover::camera_minus_view(state),
        ViewKind::Hypersphere => hypersphere_view(state, size),
        ViewKind::Ndc => super::ndc::ndc_view(state, size),
        ViewKind::Ball => super::lesson_arcball::ball_view(state, size),
    }
}

/// Every panel of a `width` x `height` device-pixel picture at `scale` device px per CSS px.
#[must_use]
pub fn panels(state: &State, choice: ViewChoice, width: u32, height: u32, scale: f64) -> Vec<Panel> {
    let (w, h) = (f64::from(width) / scale, f64::from(height) / scale);
    layout(choice, w, h, state)
        .into_iter()
        .map(|(kind, rect)| Panel { view: build(state, kind, DVec2::new(rect.w, rect.h)), rect: rect.scaled(scale) })
        .collect()
}

/// The pixel scale the CLI and the snapshots use for a picture: 1 per 540 px of its shorter
/// side (at least 1), so 1920x1080 draws like a 960x540 CSS px page on a 2x screen.
#[must_use]
pub fn default_scale(width: u32, height: u32) -> f64 {
    (f64::from(width.min(height)) / 540.0).max(1.0)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn both_puts_world_and_sphere_side_by_side_with_the_inset_inside_the_world() {
        let s = State::default();
        let l = layout(ViewChoice::Both, 960.0, 540.0, &s);
        assert_eq!(l[0], (ViewKind::World, Rect::new(0.0, 0.0, 480.0, 540.0)));
        assert_eq!(l[1], (ViewKind::Hypersphere, Rect::new(480.0, 0.0, 480.0, 540.0)));
        let (kind, inset) = l[2];
        assert_eq!(kind, ViewKind::Camera);
        assert!((inset.aspect() - 1.5).abs() < 1e-12);
        assert!(inset.x >= 0.0 && inset.x + inset.w <= 480.0 && inset.y + inset.h <= 540.0);
        let tall = layout(ViewChoice::Both, 400.0, 800.0, &s);
        assert_eq!(tall[1].1, Rect::new(0.0, 400.0, 400.0, 400.0));
        let matrices = State::parse("lesson=matrices").unwrap().state;
        assert_eq!(layout(ViewChoice::Both, 960.0, 540.0, &matrices)[1], (ViewKind::Ndc, l[1].1));
    }

    #[test]
    fn camera_is_letterboxed_to_the_lens() {
        let l = layout(ViewChoice::Camera, 1000.0, 500.0, &State::default());
        assert_eq!(l[0].1, Rect::new(125.0, 0.0, 750.0, 500.0));
    }
}
