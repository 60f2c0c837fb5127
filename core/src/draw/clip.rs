//! Clipping: against the near plane in clip space, then against a guard band on screen.
//!
//! The near plane must be handled BEFORE the perspective divide: a point behind the camera
//! has `w < 0`, and dividing by it flips it to the other side of the screen, so a segment
//! from in front of the camera to behind it would be drawn as a line shooting off in the
//! wrong direction. In OpenGL clip space the visible side of the near plane is `z >= -w`
//! (NDC z >= -1); a primitive is cut where `z + w` changes sign, which is linear along any
//! clip-space edge, so the cut is exact.
//!
//! The guard band is a second, purely numerical clip: a point just in front of the near
//! plane can land 10⁹ px off screen, and tiny-skia works in `f32`, where such a stroke loses
//! its width. Clipping in `f64` to the panel rectangle plus a margin keeps every path that
//! reaches tiny-skia small; the panel's mask then does the exact pixel clip.
//!
//! Every cut is computed from the inside vertex towards the outside one, so an edge shared
//! by two triangles is cut at bit-identical points in both, and the pair stays seamless.

use glam::{DVec2, DVec4};

/// How far in front of the near plane a clip-space point is (`>= 0` is visible).
fn near_distance(c: DVec4) -> f64 {
    c.z + c.w
}

/// The point of the edge `inside → outside` on the near plane, snapped to exactly `z = -w`.
fn near_cut(inside: DVec4, outside: DVec4) -> DVec4 {
    let di = near_distance(inside);
    let t = di / (di - near_distance(outside));
    let mut p = inside + (outside - inside) * t;
    p.z = -p.w;
    p
}

/// The part of the segment `a b` with `z >= -w`, or `None` when all of it is behind.
#[must_use]
pub(crate) fn near_segment(a: DVec4, b: DVec4) -> Option<[DVec4; 2]> {
    match (near_distance(a) >= 0.0, near_distance(b) >= 0.0) {
        (true, true) => Some([a, b]),
        (true, false) => Some([a, near_cut(a, b)]),
        (false, true) => Some([near_cut(b, a), b]),
        (false, false) => None,
    }
}

/// Sutherland–Hodgman against the near plane: the part of the convex polygon `poly` with
/// `z >= -w`. A triangle with one vertex behind becomes a quad, with two behind a smaller
/// triangle; empty when every vertex is behind.
#[must_use]
pub(crate) fn near_polygon(poly: &[DVec4]) -> Vec<DVec4> {
    let mut out = Vec::with_capacity(poly.len() + 1);
    for (i, &cur) in poly.iter().enumerate() {
        let prev = poly[(i + poly.len() - 1) % poly.len()];
        let (prev_in, cur_in) = (near_distance(prev) >= 0.0, near_distance(cur) >= 0.0);
        match (prev_in, cur_in) {
            (true, true) => out.push(cur),
            (true, false) => out.push(near_cut(prev, cur)),
            (false, true) => {
                out.push(near_cut(cur, prev));
                out.push(cur);
            }
            (false, false) => {}
        }
    }
    out
}

/// True when every point is beyond the far plane (`z > w`), so nothing of it is visible.
#[must_use]
pub(crate) fn beyond_far(points: &[DVec4]) -> bool {
    points.iter().all(|c| c.z > c.w)
}

/// An axis-aligned screen rectangle (device px) that paths are clipped to before tiny-skia.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Guard {
    pub min: DVec2,
    pub max: DVec2,
}

impl Guard {
    /// The rectangle `[x, x + w] × [y, y + h]` grown by `margin` on every side.
    #[must_use]
    pub(crate) fn around(rect: crate::viewport::Rect, margin: f64) -> Guard {
        Guard { min: DVec2::new(rect.x - margin, rect.y - margin), max: DVec2::new(rect.x + rect.w + margin, rect.y + rect.h + margin) }
    }

    #[must_use]
    pub(crate) fn contains(&self, p: DVec2) -> bool {
        p.cmpge(self.min).all() && p.cmple(self.max).all()
    }

    /// The four half-planes as (axis, bound, keep the side `>= bound`).
    fn planes(&self) -> [(usize, f64, bool); 4] {
        [(0, self.min.x, true), (0, self.max.x, false), (1, self.min.y, true), (1, self.max.y, false)]
    }

    /// The part of the segment inside the guard, or `None`.
    #[must_use]
    pub(crate) fn segment(&self, a: DVec2, b: DVec2) -> Option<[DVec2; 2]> {
        if self.contains(a) && self.contains(b) {
            return Some([a, b]);
        }
        let (mut a, mut b) = (a, b);
        for (axis, bound, keep_above) in self.planes() {
            let inside = |p: DVec2| if keep_above { p[axis] >= bound } else { p[axis] <= bound };
            match (inside(a), inside(b)) {
                (true, true) => {}
                (true, false) => b = plane_cut(a, b, axis, bound),
                (false, true) => a = plane_cut(b, a, axis, bound),
                (false, false) => return None,
            }
        }
        Some([a, b])
    }

    /// Sutherland–Hodgman of a convex polygon against the guard; empty when outside.
    #[must_use]
    pub(crate) fn polygon(&self, poly: Vec<DVec2>) -> Vec<DVec2> {
        if poly.iter().all(|&p| self.contains(p)) {
            return poly;
        }
        let mut poly = poly;
        for (axis, bound, keep_above) in self.planes() {
            if poly.is_empty() {
                break;
            }
            let inside = |p: DVec2| if keep_above { p[axis] >= bound } else { p[axis] <= bound };
            let mut out = Vec::with_capacity(poly.len() + 1);
            for (i, &cur) in poly.iter().enumerate() {
                let prev = poly[(i + poly.len() - 1) % poly.len()];
                match (inside(prev), inside(cur)) {
                    (true, true) => out.push(cur),
                    (true, false) => out.push(plane_cut(prev, cur, axis, bound)),
                    (false, true) => {
                        out.push(plane_cut(cur, prev, axis, bound));
                        out.push(cur);
                    }
                    (false, false) => {}
                }
            }
            poly = out;
        }
        poly
    }
}

/// The point of the edge `inside → outside` where coordinate `axis` equals `bound` (snapped).
fn plane_cut(inside: DVec2, outside: DVec2, axis: usize, bound: f64) -> DVec2 {
    let t = (bound - inside[axis]) / (outside[axis] - inside[axis]);
    let mut p = inside + (outside - inside) * t;
    p[axis] = bound;
    p
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::camera::{Pose, perspective_gl};
    use crate::viewport::{Rect, Viewport};
    use glam::{DQuat, DVec3};

    fn viewport() -> Viewport {
        let pose = Pose::orbit(DVec3::ZERO, DQuat::IDENTITY, 5.0);
        Viewport::new(perspective_gl(1.0, 1.0, 0.5, 50.0), pose.view(), Rect::new(0.0, 0.0, 100.0, 100.0))
    }

    #[test]
    fn segment_crossing_the_near_plane_is_cut_exactly_at_z_equals_minus_w() {
        let vp = viewport();
        // From the target (in front) to behind the camera (the eye is at z = 5, near 0.5).
        let (a, b) = (vp.clip(DVec3::new(0.3, 0.2, 0.0)), vp.clip(DVec3::new(-0.4, 0.1, 8.0)));
        assert!(near_distance(a) > 0.0 && near_distance(b) < 0.0);
        let [p, q] = near_segment(a, b).unwrap();
        assert_eq!(p, a, "the visible end is kept as it is");
        assert_eq!(q.z, -q.w, "the cut lies exactly on the near plane");
        // The cut is a point of the original segment: on the world plane z = 5 - 0.5.
        let t = (4.5 - 0.0) / 8.0;
        let expected = vp.clip(DVec3::new(0.3, 0.2, 0.0).lerp(DVec3::new(-0.4, 0.1, 8.0), t));
        assert!((q - expected).abs().max_element() < 1e-12, "{q} vs {expected}");
        // It projects to NDC depth -1, and the reversed segment is cut at the same point.
        assert_eq!(vp.clip_to_px(q).unwrap().depth, -1.0);
        assert_eq!(near_segment(b, a).unwrap(), [q, a]);
        assert!(near_segment(b, b).is_none());
    }

    #[test]
    fn triangle_with_one_vertex_behind_becomes_a_quad() {
        let vp = viewport();
        let tri = [DVec3::new(-1.0, 0.0, 0.0), DVec3::new(1.0, 0.0, 0.0), DVec3::new(0.0, 1.0, 9.0)].map(|p| vp.clip(p));
        let quad = near_polygon(&tri);
        assert_eq!(quad.len(), 4);
        assert_eq!(quad.iter().filter(|c| c.z == -c.w).count(), 2, "two new vertices on the near plane");
        assert!(quad.iter().all(|&c| near_distance(c) >= 0.0));
        // Two vertices behind: a smaller triangle; all three: nothing.
        let tri2 = [tri[0], vp.clip(DVec3::new(1.0, 0.0, 9.0)), tri[2]];
        assert_eq!(near_polygon(&tri2).len(), 3);
        let behind = [DVec3::new(0.0, 0.0, 6.0), DVec3::new(1.0, 0.0, 7.0), DVec3::new(0.0, 1.0, 8.0)].map(|p| vp.clip(p));
        assert!(near_polygon(&behind).is_empty());
        // Entirely in front: untouched.
        let front = [DVec3::ZERO, DVec3::X, DVec3::Y].map(|p| vp.clip(p));
        assert_eq!(near_polygon(&front), front.to_vec());
    }

    #[test]
    fn far_test_needs_every_point_beyond() {
        let vp = viewport();
        let far = vp.clip(DVec3::new(0.0, 0.0, -100.0));
        let mid = vp.clip(DVec3::ZERO);
        assert!(beyond_far(&[far, far]));
        assert!(!beyond_far(&[far, mid]));
    }

    #[test]
    fn guard_clips_huge_coordinates_to_the_band() {
        let g = Guard::around(Rect::new(0.0, 0.0, 100.0, 50.0), 10.0);
        let [a, b] = g.segment(DVec2::new(50.0, 25.0), DVec2::new(1e12, 25.0)).unwrap();
        assert_eq!((a, b), (DVec2::new(50.0, 25.0), DVec2::new(110.0, 25.0)));
        assert!(g.segment(DVec2::new(-1e9, -50.0), DVec2::new(1e9, -50.0)).is_none());
        let poly = g.polygon(vec![DVec2::new(50.0, 25.0), DVec2::new(1e10, 25.0), DVec2::new(50.0, 1e10)]);
        assert!(poly.iter().all(|&p| g.contains(p)), "{poly:?}");
        assert!(poly.len() >= 3);
    }
}
