//! The one place where world points become screen pixels.
//!
//! Both renderers, the web app's label placement and its `layout()` report go through
//! [`Viewport::project`], so a point is drawn exactly where the numbers say it is.
//! Screen pixels have their origin at the top-left, x right, y down.

use glam::{DMat4, DVec2, DVec3, DVec4};

/// A rectangle on screen, in pixels (top-left origin).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Rect {
    pub x: f64,
    pub y: f64,
    pub w: f64,
    pub h: f64,
}

impl Rect {
    #[must_use]
    pub const fn new(x: f64, y: f64, w: f64, h: f64) -> Rect {
        Rect { x, y, w, h }
    }

    #[must_use]
    pub fn center(&self) -> DVec2 {
        DVec2::new(self.x + 0.5 * self.w, self.y + 0.5 * self.h)
    }

    #[must_use]
    pub fn aspect(&self) -> f64 {
        self.w / self.h
    }

    #[must_use]
    pub fn contains(&self, p: DVec2) -> bool {
        p.x >= self.x && p.x <= self.x + self.w && p.y >= self.y && p.y <= self.y + self.h
    }

    /// Whether the two rectangles share some area (touching edges do not count).
    #[must_use]
    pub fn intersects(&self, other: &Rect) -> bool {
        self.x < other.x + other.w && other.x < self.x + self.w && self.y < other.y + other.h && other.y < self.y + self.h
    }

    /// The area, w × h.
    #[must_use]
    pub fn area(&self) -> f64 {
        self.w * self.h
    }

    /// The largest rectangle of the given aspect ratio (w / h) centred inside this one.
    #[must_use]
    pub fn fit_aspect(&self, aspect: f64) -> Rect {
        let (w, h) = if self.aspect() > aspect { (self.h * aspect, self.h) } else { (self.w, self.w / aspect) };
        Rect::new(self.x + 0.5 * (self.w - w), self.y + 0.5 * (self.h - h), w, h)
    }

    /// Every coordinate multiplied by `s` (e.g. CSS px to device px).
    #[must_use]
    pub fn scaled(&self, s: f64) -> Rect {
        Rect::new(self.x * s, self.y * s, self.w * s, self.h * s)
    }
}

/// A point after projection: its pixel position and its depth.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Projected {
    pub px: DVec2,
    /// NDC z in `[-1, 1]` (the lecture's depth), smaller is nearer.
    pub depth: f64,
}

/// A camera's `clip_from_world = projection * view` (the lecture's OpenGL projection) and
/// the screen rectangle it is drawn into.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Viewport {
    pub clip_from_world: DMat4,
    pub rect: Rect,
}

impl Viewport {
    #[must_use]
    pub fn new(projection: DMat4, view: DMat4, rect: Rect) -> Viewport {
        Viewport { clip_from_world: projection * view, rect }
    }

    /// Homogeneous clip coordinates of a world point.
    #[must_use]
    pub fn clip(&self, p: DVec3) -> DVec4 {
        self.clip_from_world * p.extend(1.0)
    }

    /// NDC (x, y in `[-1, 1]`, y up) to pixels in the rectangle (y down).
    #[must_use]
    pub fn ndc_to_px(&self, ndc: DVec2) -> DVec2 {
        DVec2::new(self.rect.x + (ndc.x + 1.0) * 0.5 * self.rect.w, self.rect.y + (1.0 - ndc.y) * 0.5 * self.rect.h)
    }

    /// Pixels back to NDC, the inverse of [`Viewport::ndc_to_px`].
    #[must_use]
    pub fn px_to_ndc(&self, px: DVec2) -> DVec2 {
        DVec2::new((px.x - self.rect.x) / self.rect.w * 2.0 - 1.0, 1.0 - (px.y - self.rect.y) / self.rect.h * 2.0)
    }

    /// A clip-space point to pixels, after the perspective divide; `None` behind the near plane.
    #[must_use]
    pub fn clip_to_px(&self, c: DVec4) -> Option<Projected> {
        // In front of the near plane: z >= -w (and so w > 0 for a perspective projection).
        if !(c.w > 0.0 && c.z >= -c.w) {
            return None;
        }
        let ndc = c.truncate() / c.w;
        Some(Projected { px: self.ndc_to_px(ndc.truncate()), depth: ndc.z })
    }

    /// Where a world point is drawn, or `None` when it is behind the near plane.
    #[must_use]
    pub fn project(&self, p: DVec3) -> Option<Projected> {
        self.clip_to_px(self.clip(p))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::camera::{Pose, perspective_gl};
    use glam::DQuat;

    #[test]
    fn target_projects_to_the_centre_and_px_round_trips() {
        let pose = Pose::orbit(DVec3::ZERO, DQuat::IDENTITY, 5.0);
        let vp = Viewport::new(perspective_gl(1.0, 2.0, 0.1, 100.0), pose.view(), Rect::new(10.0, 20.0, 400.0, 200.0));
        let p = vp.project(DVec3::ZERO).unwrap();
        assert_eq!(p.px, DVec2::new(210.0, 120.0));
        let q = DVec2::new(37.5, 99.0);
        assert!((vp.ndc_to_px(vp.px_to_ndc(q)) - q).length() < 1e-12);
        assert!(vp.project(DVec3::new(0.0, 0.0, 6.0)).is_none(), "behind the camera");
    }

    #[test]
    fn fit_aspect_is_centred() {
        let r = Rect::new(0.0, 0.0, 300.0, 100.0).fit_aspect(1.0);
        assert_eq!(r, Rect::new(100.0, 0.0, 100.0, 100.0));
    }
}
