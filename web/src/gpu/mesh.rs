//! Display list → GPU vertex and instance data (f32), on the CPU, once per painted frame.
//!
//! Triangles become plain vertices; segments and points become one *instance* each, which
//! the vertex shader expands into a screen-space quad (see `scene.wgsl`), so their widths
//! are in pixels whatever the perspective.
//!
//! Each kind is split into an opaque run (drawn first, writing depth) and a translucent run
//! (drawn after all opaque geometry, testing depth but not writing it), so that a faint
//! face never hides what is behind it. Within a run, lines, points and translucent triangles
//! are sorted back to front by the NDC depth of their clip-space centroid (as the tiny-skia
//! renderer sorts everything): the anti-aliased fringe of a line is blended, and it writes
//! depth, so a nearer line must come after a farther one for the fringe to blend over it
//! instead of punching a background-coloured halo into it. Opaque triangles need no order:
//! the depth buffer and MSAA resolve them exactly.
//!
//! Primitives with a non-finite coordinate, width or radius, or with alpha 0, are skipped;
//! so is anything whose f32 cast is not finite.

use bytemuck::{Pod, Zeroable};
use glam::{DMat4, DVec3, DVec4};
use hypercam_core::display::{DisplayList, Marker, Rgba};
use hypercam_core::theme::Palette;

/// A disc's outline: its colour mixed this far towards black (as `core::draw::markers`).
const DISC_OUTLINE_DARKEN: f64 = 0.35;
/// A disc's outline width, CSS px.
const DISC_OUTLINE_WIDTH: f32 = 1.0;
/// A ring's stroke width, CSS px (times the palette's line scale, as `core::draw::markers`).
/// Its inner fill is the palette's `ring_fill`.
const RING_WIDTH: f32 = 2.5;

/// One triangle corner: a world position and an sRGB straight-alpha colour.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq, Pod, Zeroable)]
pub struct TriVertex {
    pub pos: [f32; 3],
    pub color: [u8; 4],
}

/// One segment: both world endpoints, its width in CSS px and its colour; `caps` says
/// whether each end (a, b) gets a round cap (255) or stops flat (0) because the segment
/// continues a polyline there.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq, Pod, Zeroable)]
pub struct LineInstance {
    pub a: [f32; 3],
    pub b: [f32; 3],
    pub width: f32,
    pub color: [u8; 4],
    pub caps: [u8; 4],
}

/// One point marker: its world centre, outer radius and edge width (CSS px), the colour
/// inside the edge and the colour of the edge. A disc is `fill = colour`, `edge = colour
/// darkened`, 1 px; a ring is `fill = the palette's faint ring fill`, `edge = colour`, 2.5 px
/// (times the palette's line scale).
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq, Pod, Zeroable)]
pub struct PointInstance {
    pub p: [f32; 3],
    pub radius: f32,
    pub edge_width: f32,
    pub fill: [u8; 4],
    pub edge: [u8; 4],
}

/// The GPU data of one display list. In each vector the opaque items come first.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Mesh {
    pub triangles: Vec<TriVertex>,
    /// How many of `triangles` (vertices) are opaque.
    pub opaque_triangles: u32,
    pub lines: Vec<LineInstance>,
    pub opaque_lines: u32,
    pub points: Vec<PointInstance>,
    pub opaque_points: u32,
}

/// An item and its sort key (NDC depth, larger is farther).
struct Keyed<T> {
    depth: f64,
    item: T,
}

impl Mesh {
    /// The mesh of `list` seen through `clip_from_world` (any projection whose NDC depth
    /// grows away from the viewer; only used to sort), its rings as `palette` has them.
    #[must_use]
    pub fn build(list: &DisplayList, palette: &Palette, clip_from_world: DMat4) -> Mesh {
        let depth = |points: &[DVec3]| -> f64 {
            let c = points.iter().map(|&p| clip_from_world * p.extend(1.0)).sum::<DVec4>() / points.len() as f64;
            let z = c.z / c.w;
            // Behind the camera or degenerate: drawn first, the shader clips it anyway.
            if c.w > 0.0 && z.is_finite() { z } else { f64::INFINITY }
        };

        let mut opaque_tris = Vec::new();
        let mut translucent_tris = Vec::new();
        for t in &list.triangles {
            let Some(corners) = t.p.iter().map(|&p| f32x3(p)).collect::<Option<Vec<_>>>() else { continue };
            if t.color.a == 0 {
                continue;
            }
            let vertices = [0, 1, 2].map(|i| TriVertex { pos: corners[i], color: rgba(t.color) });
            if t.color.a == 255 {
                opaque_tris.extend_from_slice(&vertices);
            } else {
                translucent_tris.push(Keyed { depth: depth(&t.p), item: vertices });
            }
        }

        let mut opaque_lines = Vec::new();
        let mut translucent_lines = Vec::new();
        // Consecutive segments of one colour and width where one ends at the next one's start
        // are pieces of a polyline (what `DisplayList::polyline` emits): no caps between them.
        let joined = |i: usize| {
            let (s, t) = (&list.segments[i], &list.segments[i + 1]);
            s.b == t.a && s.color == t.color && s.width == t.width
        };
        let n = list.segments.len();
        for (i, s) in list.segments.iter().enumerate() {
            let (Some(a), Some(b)) = (f32x3(s.a), f32x3(s.b)) else { continue };
            if !(s.width.is_finite() && s.width > 0.0) || s.color.a == 0 {
                continue;
            }
            let cap_a = if i > 0 && joined(i - 1) { 0 } else { 255 };
            let cap_b = if i + 1 < n && joined(i) { 0 } else { 255 };
            let line = LineInstance { a, b, width: s.width, color: rgba(s.color), caps: [cap_a, cap_b, 0, 0] };
            let item = Keyed { depth: depth(&[s.a, s.b]), item: line };
            if s.color.a == 255 { opaque_lines.push(item) } else { translucent_lines.push(item) }
        }

        let mut opaque_points = Vec::new();
        let mut translucent_points = Vec::new();
        for p in &list.points {
            let Some(pos) = f32x3(p.p) else { continue };
            if !(p.radius.is_finite() && p.radius > 0.0) || p.color.a == 0 {
                continue;
            }
            let (fill, edge, edge_width) = match p.marker {
                Marker::Disc => (p.color, p.color.mix(Rgba::rgb(0, 0, 0).with_alpha(p.color.a), DISC_OUTLINE_DARKEN), DISC_OUTLINE_WIDTH),
                Marker::Ring => (palette.ring_fill.fade(f64::from(p.color.a) / 255.0), p.color, RING_WIDTH * palette.line_scale),
            };
            let item =
                Keyed { depth: depth(&[p.p]), item: PointInstance { p: pos, radius: p.radius, edge_width, fill: rgba(fill), edge: rgba(edge) } };
            if fill.a == 255 && edge.a == 255 { opaque_points.push(item) } else { translucent_points.push(item) }
        }

        let mut mesh = Mesh { opaque_triangles: opaque_tris.len() as u32, triangles: opaque_tris, ..Mesh::default() };
        mesh.triangles.extend(back_to_front(translucent_tris).into_iter().flatten());
        mesh.opaque_lines = opaque_lines.len() as u32;
        mesh.lines = back_to_front(opaque_lines);
        mesh.lines.extend(back_to_front(translucent_lines));
        mesh.opaque_points = opaque_points.len() as u32;
        mesh.points = back_to_front(opaque_points);
        mesh.points.extend(back_to_front(translucent_points));
        mesh
    }

    #[cfg(test)]
    #[must_use]
    pub fn is_empty(&self) -> bool {
        self.triangles.is_empty() && self.lines.is_empty() && self.points.is_empty()
    }
}

/// Farthest first; the sort is stable, so equal depths keep the display list's order.
fn back_to_front<T>(mut items: Vec<Keyed<T>>) -> Vec<T> {
    items.sort_by(|x, y| y.depth.total_cmp(&x.depth));
    items.into_iter().map(|k| k.item).collect()
}

/// A world point in f32, `None` if it (or its cast) is not finite.
fn f32x3(p: DVec3) -> Option<[f32; 3]> {
    let v = p.as_vec3();
    v.is_finite().then_some(v.to_array())
}

fn rgba(c: Rgba) -> [u8; 4] {
    [c.r, c.g, c.b, c.a]
}

#[cfg(test)]
mod tests {
    use super::*;
    use glam::DQuat;
    use hypercam_core::camera::{Pose, perspective_gl};
    use hypercam_core::theme::LIGHT;

    fn clip_from_world() -> DMat4 {
        perspective_gl(1.0, 1.0, 0.5, 50.0) * Pose::orbit(DVec3::ZERO, DQuat::IDENTITY, 5.0).view()
    }

    const RED: Rgba = Rgba::rgb(255, 0, 0);

    #[test]
    fn opaque_first_then_translucent_back_to_front() {
        let mut list = DisplayList::new();
        let near = [DVec3::new(-1.0, -1.0, 1.0), DVec3::new(1.0, -1.0, 1.0), DVec3::new(0.0, 1.0, 1.0)];
        let far = near.map(|p| p - DVec3::new(0.0, 0.0, 3.0));
        list.triangle(near, RED.with_alpha(100));
        list.triangle(far, RED.with_alpha(100));
        list.triangle(near, RED);
        list.segment(near[0], near[1], 2.0, RED);
        list.segment(far[0], far[1], 2.0, RED);
        list.segment(far[0], far[1], 2.0, RED.with_alpha(10));
        list.point(DVec3::ZERO, 4.0, RED, Marker::Ring);
        list.point(DVec3::ZERO, 4.0, RED, Marker::Disc);
        let m = Mesh::build(&list, &LIGHT, clip_from_world());
        assert_eq!((m.triangles.len(), m.opaque_triangles), (9, 3));
        assert_eq!(m.triangles[3].pos[2], -2.0, "the far translucent triangle first");
        assert_eq!((m.lines.len(), m.opaque_lines), (3, 2));
        assert_eq!(m.lines[0].a[2], -2.0, "far line first");
        assert!(m.lines.iter().all(|l| l.caps == [255, 255, 0, 0]));
        assert_eq!((m.points.len(), m.opaque_points), (2, 1));
        assert_eq!(m.points[0].edge_width, DISC_OUTLINE_WIDTH);
        assert_eq!(m.points[1].fill, [255, 255, 255, 110]);
        // The dark palette's rings are veiled in its background; the contrast palette's are thicker.
        let dark = Mesh::build(&list, &hypercam_core::theme::DARK, clip_from_world());
        assert_eq!(dark.points[1].fill, rgba(hypercam_core::theme::DARK.ring_fill));
        let heavy = Mesh::build(&list, &hypercam_core::theme::CONTRAST, clip_from_world());
        assert_eq!(heavy.points[1].edge_width, RING_WIDTH * hypercam_core::theme::CONTRAST.line_scale);
    }

    #[test]
    fn polylines_have_caps_only_at_their_ends() {
        let mut list = DisplayList::new();
        let p = [DVec3::ZERO, DVec3::X, DVec3::new(1.0, 1.0, 0.0), DVec3::Y];
        list.polyline(&p, 1.0, RED);
        list.segment(p[3], p[0], 2.0, RED);
        let caps: Vec<_> = Mesh::build(&list, &LIGHT, clip_from_world()).lines.iter().map(|l| [l.caps[0], l.caps[1]]).collect();
        // Sorted by depth, so compare as a set.
        for want in [[255, 0], [0, 0], [0, 255], [255, 255]] {
            assert!(caps.contains(&want), "{caps:?}");
        }
    }

    #[test]
    fn odd_input_is_skipped() {
        let mut list = DisplayList::new();
        list.segment(DVec3::new(f64::NAN, 0.0, 0.0), DVec3::ZERO, 1.0, RED);
        list.segment(DVec3::ZERO, DVec3::X, f32::INFINITY, RED);
        list.segment(DVec3::ZERO, DVec3::X, 0.0, RED);
        list.segment(DVec3::ZERO, DVec3::new(1e300, 0.0, 0.0), 1.0, RED);
        list.triangle([DVec3::ZERO, DVec3::X, DVec3::new(0.0, f64::INFINITY, 0.0)], RED);
        list.triangle([DVec3::ZERO, DVec3::X, DVec3::Y], RED.with_alpha(0));
        list.point(DVec3::ZERO, f32::NAN, RED, Marker::Disc);
        assert!(Mesh::build(&list, &LIGHT, clip_from_world()).is_empty());
        assert!(Mesh::build(&DisplayList::new(), &LIGHT, clip_from_world()).is_empty());
    }
}
