//! The depth-sorted list: every segment, triangle and point of a view, clipped, projected to
//! device pixels through [`Viewport`] and ordered back to front (the painter's algorithm).
//!
//! There is no depth buffer in a 2D rasterizer, so the order IS the occlusion. Each item is
//! sorted by the NDC depth of its centre: the clip-space centroid of what survived the near
//! clip, divided by its `w` (the depth of the world centroid, as the lecture defines it).
//! Ties are broken by kind (triangles, then segments, then points, so a point sitting on a
//! line stays visible) and by the index in the display list, which makes the order total and
//! the output deterministic.
//!
//! Two refinements, both because of what the lessons draw:
//! - Two consecutive triangles of one colour that share an edge (what
//!   [`DisplayList::quad`] emits) become ONE filled item. Drawn as two anti-aliased fills,
//!   their common diagonal would let the background show through as a hairline (each side
//!   covers an edge pixel ~50%, together only ~75%); filled as one path, tiny-skia computes
//!   the coverage of the union and there is no seam. They also sort by one depth, so nothing
//!   can slip in between the two halves of a face.
//! - A segment that crosses a filled shape on screen is split into pieces of about
//!   [`PIECE_LENGTH`] CSS px, each sorted by its own midpoint: an axis that starts inside a
//!   cube is then hidden where it is inside and drawn where it comes out (sorted whole, its
//!   midpoint would decide for all of it). Only opaque segments at least
//!   [`MIN_SPLIT_WIDTH`] CSS px wide are split: the pieces' round caps overlap, which is
//!   invisible inside an opaque line but adds coverage on its anti-aliased fringe, and a
//!   thin line (grid, wireframe) is all fringe, so it would show dots at the joints; a
//!   translucent line would too. Butt caps would leave a light crack across the line
//!   instead. Thin and translucent lines are sorted whole, by their midpoint.
//!
//! Primitives with a non-finite coordinate, width or radius are skipped, never drawn as NaN.
//!
//! The shapes are what both backends draw, nothing left to decide: markers are already the
//! circles they are painted as (`markers`), a zero-length segment the dot it stands for.

use glam::{DVec2, DVec4};

use super::clip::{self, Guard};
use super::markers;
use crate::display::{DisplayList, Rgba, Triangle};
use crate::theme::Palette;
use crate::viewport::Viewport;

/// What to paint, in device pixels.
#[derive(Clone, Debug, PartialEq)]
pub(crate) enum Shape {
    /// A stroke with round caps, `width` device px wide.
    Line { a: DVec2, b: DVec2, width: f32, color: Rgba },
    /// One or more convex polygons filled together as one path (non-zero winding).
    Fill { polygons: Vec<Vec<DVec2>>, color: Rgba },
    /// A circle of radius `r` device px, filled, then stroked centred on its edge.
    Circle { center: DVec2, r: f32, fill: Option<Rgba>, stroke: Option<(f32, Rgba)> },
}

impl Shape {
    /// A stroke from `a` to `b`; a zero-length one has no direction for its caps, so it is the
    /// round dot it stands for.
    fn line(a: DVec2, b: DVec2, width: f32, color: Rgba) -> Shape {
        if a.as_vec2().distance(b.as_vec2()) < 1e-3 {
            return Shape::Circle { center: a, r: 0.5 * width, fill: Some(color), stroke: None };
        }
        Shape::Line { a, b, width, color }
    }
}

/// A shape and its place in the painter's order.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct Item {
    /// NDC z in `[-1, 1]`, smaller is nearer.
    pub depth: f64,
    /// Tie-break at equal depth: 0 triangles, 1 segments, 2 points.
    rank: u8,
    /// Index in its kind's list of the display list.
    index: usize,
    /// Piece of a split segment.
    piece: u8,
    pub shape: Shape,
}

/// The length of the pieces of a split segment, CSS px.
const PIECE_LENGTH: f64 = 12.0;
/// Segments are split into at most this many pieces.
const MAX_PIECES: usize = 64;
/// Thinner segments are never split, CSS px.
const MIN_SPLIT_WIDTH: f32 = 1.5;

/// Every drawable primitive of `list` seen through `vp`, sorted back to front. `scale` is
/// device px per CSS px (widths and radii are multiplied by it); `palette` is the view's (its
/// ring fill and line scale).
#[must_use]
pub(crate) fn sorted_items(list: &DisplayList, vp: &Viewport, palette: &Palette, scale: f64) -> Vec<Item> {
    let mut items = Vec::with_capacity(list.segments.len() + list.triangles.len() + list.points.len());

    let mut i = 0;
    while i < list.triangles.len() {
        let t = &list.triangles[i];
        let pair = list.triangles.get(i + 1).filter(|u| u.color == t.color && shares_edge(t, u));
        let tris: &[Triangle] = if pair.is_some() { &list.triangles[i..i + 2] } else { &list.triangles[i..i + 1] };
        if let Some(item) = fill_item(tris, vp, i) {
            items.push(item);
        }
        i += tris.len();
    }

    // Screen boxes of the fills, to find the segments worth splitting.
    let boxes: Vec<[DVec2; 2]> = items
        .iter()
        .filter_map(|item| match &item.shape {
            Shape::Fill { polygons, .. } => Some(bounds(polygons.iter().flatten().copied())),
            _ => None,
        })
        .collect();

    for (index, s) in list.segments.iter().enumerate() {
        let width = f64::from(s.width) * scale;
        if !(s.a.is_finite() && s.b.is_finite() && width.is_finite() && width > 0.0) || s.color.a == 0 {
            continue;
        }
        let Some([a, b]) = clip::near_segment(vp.clip(s.a), vp.clip(s.b)) else { continue };
        if !(a.is_finite() && b.is_finite()) || clip::beyond_far(&[a, b]) {
            continue;
        }
        let pieces = match (vp.clip_to_px(a), vp.clip_to_px(b)) {
            (Some(pa), Some(pb)) if s.color.a == 255 && s.width >= MIN_SPLIT_WIDTH => {
                let [lo, hi] = bounds([pa.px, pb.px].into_iter());
                if boxes.iter().any(|[blo, bhi]| lo.cmple(*bhi).all() && blo.cmple(hi).all()) {
                    let n = (pa.px.distance(pb.px) / (PIECE_LENGTH * scale)).ceil();
                    if n.is_finite() { (n as usize).clamp(1, MAX_PIECES) } else { 1 }
                } else {
                    1
                }
            }
            _ => 1,
        };
        let guard = Guard::around(vp.rect, width + 2.0);
        for piece in 0..pieces {
            let (t0, t1) = (piece as f64 / pieces as f64, (piece + 1) as f64 / pieces as f64);
            let (c0, c1) = (if piece == 0 { a } else { a.lerp(b, t0) }, if piece + 1 == pieces { b } else { a.lerp(b, t1) });
            let (Some(p0), Some(p1)) = (vp.clip_to_px(c0), vp.clip_to_px(c1)) else { continue };
            let Some(depth) = ndc_depth(&[c0, c1]) else { continue };
            let Some([pa, pb]) = guard.segment(p0.px, p1.px) else { continue };
            let shape = Shape::line(pa, pb, width as f32, s.color);
            items.push(Item { depth, rank: 1, index, piece: piece as u8, shape });
        }
    }

    for (index, p) in list.points.iter().enumerate() {
        let radius = f64::from(p.radius) * scale;
        if !(p.p.is_finite() && radius.is_finite() && radius > 0.0) || p.color.a == 0 {
            continue;
        }
        let c = vp.clip(p.p);
        if !c.is_finite() || clip::beyond_far(&[c]) {
            continue;
        }
        // `clip_to_px` is `None` when the centre is behind the near plane: skipped.
        let Some(proj) = vp.clip_to_px(c) else { continue };
        if !Guard::around(vp.rect, radius + 2.0).contains(proj.px) {
            continue;
        }
        let shape = markers::circle(proj.px, radius as f32, p.color, p.marker, palette, scale as f32);
        items.push(Item { depth: proj.depth, rank: 2, index, piece: 0, shape });
    }

    // Far (large depth) first. The key is total, so the order does not depend on the sort.
    items.sort_by(|x, y| y.depth.total_cmp(&x.depth).then(x.rank.cmp(&y.rank)).then(x.index.cmp(&y.index)).then(x.piece.cmp(&y.piece)));
    items
}

/// The bounding box (min, max) of points.
fn bounds(points: impl Iterator<Item = DVec2>) -> [DVec2; 2] {
    points.fold([DVec2::splat(f64::INFINITY), DVec2::splat(f64::NEG_INFINITY)], |[lo, hi], p| [lo.min(p), hi.max(p)])
}

/// Whether two triangles have two vertices in common (bitwise equal world points).
fn shares_edge(t: &Triangle, u: &Triangle) -> bool {
    t.p.iter().filter(|p| u.p.contains(p)).count() >= 2
}

/// The NDC depth of the clip-space centroid of `points`, `None` if it is not in front.
fn ndc_depth(points: &[DVec4]) -> Option<f64> {
    let c = points.iter().copied().sum::<DVec4>() / points.len() as f64;
    let z = c.z / c.w;
    (c.w > 0.0 && z.is_finite()).then_some(z)
}

/// One filled item of one triangle or a pair sharing an edge.
fn fill_item(tris: &[Triangle], vp: &Viewport, index: usize) -> Option<Item> {
    let color = tris[0].color;
    if color.a == 0 || !tris.iter().all(|t| t.p.iter().all(|p| p.is_finite())) {
        return None;
    }
    let guard = Guard::around(vp.rect, 2.0);
    let mut all_clip = Vec::with_capacity(8);
    let mut polygons = Vec::with_capacity(tris.len());
    for t in tris {
        let clipped = clip::near_polygon(&t.p.map(|p| vp.clip(p)));
        if clipped.len() < 3 || !clipped.iter().all(|c| c.is_finite()) || clip::beyond_far(&clipped) {
            continue;
        }
        let px: Option<Vec<DVec2>> = clipped.iter().map(|&c| vp.clip_to_px(c).map(|p| p.px)).collect();
        let polygon = guard.polygon(px?);
        all_clip.extend_from_slice(&clipped);
        if polygon.len() >= 3 {
            polygons.push(polygon);
        }
    }
    if polygons.is_empty() {
        return None;
    }
    let depth = ndc_depth(&all_clip)?;
    Some(Item { depth, rank: 0, index, piece: 0, shape: Shape::Fill { polygons, color } })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::camera::{Pose, perspective_gl};
    use crate::display::Marker;
    use crate::theme::LIGHT;
    use crate::viewport::Rect;
    use glam::{DQuat, DVec3};

    fn viewport() -> Viewport {
        let pose = Pose::orbit(DVec3::ZERO, DQuat::IDENTITY, 5.0);
        Viewport::new(perspective_gl(1.0, 1.0, 0.5, 50.0), pose.view(), Rect::new(0.0, 0.0, 200.0, 200.0))
    }

    const RED: Rgba = Rgba::rgb(255, 0, 0);
    const BLUE: Rgba = Rgba::rgb(0, 0, 255);

    #[test]
    fn items_are_back_to_front_whatever_the_list_order() {
        let vp = viewport();
        for flip in [false, true] {
            let mut list = DisplayList::new();
            let near = [DVec3::new(-1.0, -1.0, 1.0), DVec3::new(1.0, -1.0, 1.0), DVec3::new(0.0, 1.0, 1.0)];
            let far = near.map(|p| p - DVec3::new(0.0, 0.0, 3.0));
            if flip {
                list.triangle(near, RED);
                list.triangle(far, BLUE);
            } else {
                list.triangle(far, BLUE);
                list.triangle(near, RED);
            }
            let items = sorted_items(&list, &vp, &LIGHT, 1.0);
            assert_eq!(items.len(), 2);
            assert!(items[0].depth > items[1].depth);
            assert!(matches!(items[1].shape, Shape::Fill { color: RED, .. }), "near is painted last");
        }
    }

    #[test]
    fn a_quad_is_one_item_and_a_long_segment_is_split() {
        let vp = viewport();
        let mut list = DisplayList::new();
        list.quad([DVec3::new(-1.0, -1.0, 0.0), DVec3::new(1.0, -1.0, 0.0), DVec3::new(1.0, 1.0, 0.0), DVec3::new(-1.0, 1.0, 0.0)], RED);
        // Crosses the quad on screen: split. Short, thin or away from it: whole.
        list.segment(DVec3::new(-2.0, 0.0, -2.0), DVec3::new(2.0, 0.0, 2.0), 2.0, BLUE);
        list.segment(DVec3::new(0.0, 0.0, 0.0), DVec3::new(0.01, 0.0, 0.0), 2.0, BLUE);
        list.segment(DVec3::new(-2.0, 0.0, -2.0), DVec3::new(2.0, 0.0, 2.0), 1.0, BLUE);
        list.segment(DVec3::new(-2.0, 1.5, 0.0), DVec3::new(2.0, 1.5, 0.0), 2.0, BLUE);
        let items = sorted_items(&list, &vp, &LIGHT, 1.0);
        let fills: Vec<_> = items
            .iter()
            .filter_map(|i| match &i.shape {
                Shape::Fill { polygons, .. } => Some(polygons.len()),
                _ => None,
            })
            .collect();
        assert_eq!(fills, [2], "both halves in one item");
        let lines = items.iter().filter(|i| matches!(i.shape, Shape::Line { .. })).count();
        assert!(lines > 5 && lines <= 3 + MAX_PIECES, "{lines}");
        let pieces = items.iter().filter(|i| i.rank == 1 && i.index == 0).count();
        assert_eq!(pieces, lines - 3);
    }

    #[test]
    fn non_finite_and_invisible_primitives_are_skipped() {
        let vp = viewport();
        let mut list = DisplayList::new();
        list.segment(DVec3::new(f64::NAN, 0.0, 0.0), DVec3::ZERO, 1.0, RED);
        list.segment(DVec3::ZERO, DVec3::X, f32::INFINITY, RED);
        list.triangle([DVec3::ZERO, DVec3::X, DVec3::new(0.0, f64::INFINITY, 0.0)], RED);
        list.point(DVec3::new(0.0, 0.0, 6.0), 4.0, RED, Marker::Disc); // behind the camera
        list.point(DVec3::ZERO, f32::NAN, RED, Marker::Disc);
        list.point(DVec3::new(0.0, 0.0, -1000.0), 4.0, RED, Marker::Disc); // beyond far
        assert!(sorted_items(&list, &vp, &LIGHT, 1.0).is_empty());
    }
}
