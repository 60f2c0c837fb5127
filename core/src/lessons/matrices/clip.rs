//! Clipping to the view frustum in homogeneous clip space, for drawing the scene inside the
//! NDC cube.
//!
//! The frustum is the set `−w ≤ x, y, z ≤ w` of clip space: six half-spaces `d(c) ≥ 0` with
//! `d = w ± x, w ± y, w ± z`. Each `d` is linear in `c`, and a clip-space segment is the image
//! of a world segment (the projective map is linear before the divide), so a cut where `d`
//! changes sign is exact. Together the six planes also cut away everything with `w < 0`
//! (`w + z ≥ 0` and `w − z ≥ 0` add to `w ≥ 0`): what is left can be divided by `w` without
//! flipping a point from behind the eye to the front. That is why clipping comes before the
//! perspective divide, not after.

use glam::DVec4;

/// The six signed distances of `c` to the frustum's planes (`≥ 0` inside).
fn distances(c: DVec4) -> [f64; 6] {
    [c.w + c.x, c.w - c.x, c.w + c.y, c.w - c.y, c.w + c.z, c.w - c.z]
}

/// The part of the clip-space segment `a b` inside the frustum (Liang–Barsky), or `None`.
#[must_use]
pub fn segment(a: DVec4, b: DVec4) -> Option<[DVec4; 2]> {
    let (da, db) = (distances(a), distances(b));
    let (mut t0, mut t1) = (0.0f64, 1.0f64);
    for (&pa, &pb) in da.iter().zip(&db) {
        match (pa >= 0.0, pb >= 0.0) {
            (true, true) => {}
            (false, false) => return None,
            // Entering through this plane: the visible part starts at its crossing.
            (false, true) => t0 = t0.max(pa / (pa - pb)),
            (true, false) => t1 = t1.min(pa / (pa - pb)),
        }
    }
    (t0 <= t1).then(|| [a + (b - a) * t0, a + (b - a) * t1])
}

/// The part of the convex clip-space polygon `poly` inside the frustum (Sutherland–Hodgman,
/// one plane at a time); empty when none of it is.
#[must_use]
pub fn polygon(poly: &[DVec4]) -> Vec<DVec4> {
    let mut current = poly.to_vec();
    for plane in 0..6 {
        if current.is_empty() {
            break;
        }
        let d = |c: DVec4| distances(c)[plane];
        let mut next = Vec::with_capacity(current.len() + 1);
        for (i, &cur) in current.iter().enumerate() {
            let prev = current[(i + current.len() - 1) % current.len()];
            let (dp, dc) = (d(prev), d(cur));
            if (dp >= 0.0) != (dc >= 0.0) {
                // Cut from the inside vertex, so that shared edges are cut identically.
                let (inside, outside, di, doo) = if dp >= 0.0 { (prev, cur, dp, dc) } else { (cur, prev, dc, dp) };
                next.push(inside + (outside - inside) * (di / (di - doo)));
            }
            if dc >= 0.0 {
                next.push(cur);
            }
        }
        current = next;
    }
    current
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    fn inside(c: DVec4) -> bool {
        distances(c).iter().all(|d| *d >= -1e-9 * (1.0 + c.abs().max_element()))
    }

    #[test]
    fn a_segment_through_the_cube_is_cut_at_its_faces() {
        let [a, b] = segment(DVec4::new(-3.0, 0.0, 0.0, 1.0), DVec4::new(3.0, 0.0, 0.0, 1.0)).unwrap();
        assert_eq!((a, b), (DVec4::new(-1.0, 0.0, 0.0, 1.0), DVec4::new(1.0, 0.0, 0.0, 1.0)));
        assert!(segment(DVec4::new(2.0, 0.0, 0.0, 1.0), DVec4::new(3.0, 0.0, 0.0, 1.0)).is_none());
        // Missing a corner: each end is inside some planes, the segment inside none of the cube.
        assert!(segment(DVec4::new(2.0, 0.5, 0.0, 1.0), DVec4::new(0.5, 2.0, 0.0, 1.0)).is_none());
    }

    #[test]
    fn the_part_behind_the_eye_is_cut_away_before_the_divide() {
        // From a point in front (w = 2) to one behind (w = −2): after the divide the far end
        // would flip to the other side; clipped, the segment stops at the near plane.
        let a = DVec4::new(0.5, 0.0, 0.0, 2.0);
        let b = DVec4::new(0.5, 0.0, -4.0, -2.0);
        let [p, q] = segment(a, b).unwrap();
        assert_eq!(p, a);
        assert!(q.w > 0.0 && (q.z + q.w).abs() < 1e-12, "{q}");
        assert!(segment(DVec4::new(0.0, 0.0, 1.0, -1.0), DVec4::new(0.5, 0.0, 1.0, -2.0)).is_none());
    }

    #[test]
    fn a_triangle_over_a_corner_becomes_a_smaller_polygon() {
        let t = [DVec4::new(0.0, 0.0, 0.0, 1.0), DVec4::new(4.0, 0.0, 0.0, 1.0), DVec4::new(0.0, 4.0, 0.0, 1.0)];
        let p = polygon(&t);
        // Cut by x = 1 and y = 1: what stays is the square [0, 1]², corner (1, 1) included.
        assert_eq!(p.len(), 4, "{p:?}");
        assert!(p.iter().all(|c| inside(*c)));
        assert!(p.iter().any(|c| (c.truncate() - glam::DVec3::new(1.0, 1.0, 0.0)).length() < 1e-12), "{p:?}");
        assert!(polygon(&[DVec4::new(2.0, 0.0, 0.0, 1.0), DVec4::new(3.0, 0.0, 0.0, 1.0), DVec4::new(2.0, 1.0, 0.0, 1.0)]).is_empty());
    }

    fn arb_clip() -> impl Strategy<Value = DVec4> {
        [-5.0..5.0f64, -5.0..5.0f64, -5.0..5.0f64, -5.0..5.0f64].prop_map(DVec4::from_array)
    }

    proptest! {
        #[test]
        fn clipped_segments_are_inside_and_on_the_segment(a in arb_clip(), b in arb_clip()) {
            if let Some([p, q]) = segment(a, b) {
                prop_assert!(inside(p) && inside(q), "{} {}", p, q);
                prop_assert!(p.w >= 0.0 && q.w >= 0.0);
                // On the line a b: (p − a) is parallel to (b − a).
                for c in [p, q] {
                    let (u, v) = (c - a, b - a);
                    let t = u.dot(v) / v.length_squared().max(1e-300);
                    prop_assert!((u - v * t).length() < 1e-9 * (1.0 + v.length()), "{} not on {} {}", c, a, b);
                    prop_assert!((-1e-12..=1.0 + 1e-12).contains(&t));
                }
            } else {
                // Nothing visible: no point of the segment is strictly inside.
                for k in 0..=20 {
                    let c = a.lerp(b, f64::from(k) / 20.0);
                    prop_assert!(!distances(c).iter().all(|d| *d > 1e-9), "{} is inside", c);
                }
            }
        }

        #[test]
        fn clipped_polygons_are_inside(a in arb_clip(), b in arb_clip(), c in arb_clip()) {
            let p = polygon(&[a, b, c]);
            prop_assert!(p.iter().all(|v| inside(*v) && v.is_finite()), "{:?}", p);
            prop_assert!(p.is_empty() || p.len() >= 3);
            // A triangle entirely inside is returned as it is.
            if [a, b, c].iter().all(|v| distances(*v).iter().all(|d| *d >= 0.0)) {
                prop_assert_eq!(p, vec![a, b, c]);
            }
        }
    }
}
