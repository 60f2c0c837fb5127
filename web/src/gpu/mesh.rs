//! Display list → GPU instance data (f32), on the CPU, once per painted frame.
//!
//! Every primitive (a triangle, a segment, a point marker) is one [`Prim`] of one vertex
//! format, so the scenes are two draws (opaque, translucent) of one pipeline each, for all
//! the frame's views together (each primitive names its view: [`Prim::in_view`]): on
//! WebGL2 every draw costs its program, its depth state and every vertex attribute again
//! (about 35 calls of the context), and six draws of three formats cost three times what two
//! of one do. Each instance is six vertices that the vertex shader expands (see
//! `scene.wgsl`): a segment or a marker into a screen-space quad, so that widths are in
//! pixels whatever the perspective; a triangle into itself (the last three vertices
//! collapse).
//!
//! The views of a frame share one target (see [`super::atlas`]), so a view's background is
//! no clear colour but its first primitive: a quad over its whole region at the far plane.
//!
//! The primitives are split into an opaque run (drawn first, writing depth) and a translucent
//! run (drawn after all opaque geometry, testing depth but not writing it), so that a faint
//! face never hides what is behind it. Each run holds its triangles, then its segments, then
//! its markers (the order of the six draws this replaced, so the picture is the same). Within
//! a run, segments, markers and translucent triangles are sorted back to front by the NDC
//! depth of their clip-space centroid (as the tiny-skia renderer sorts everything): the
//! anti-aliased fringe of a line is blended, and it writes depth, so a nearer line must come
//! after a farther one for the fringe to blend over it instead of punching a
//! background-coloured halo into it. Opaque triangles need no order: the depth buffer and
//! MSAA resolve them exactly.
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

/// What a [`Prim`] is (`info[2]`'s low byte; `scene.wgsl` has the same numbers).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[repr(u32)]
pub enum Kind {
    Triangle = 0,
    Segment = 1,
    Point = 2,
    /// The view's background: its whole region of the shared target, at the far plane.
    Background = 3,
}

/// `info[2]` of a segment: a round cap at end a, at end b (else it stops flat there because
/// the segment continues a polyline).
pub const CAP_A: u32 = 1 << 8;
pub const CAP_B: u32 = 1 << 9;
/// Where the view's number sits in `info[2]` (bits 16-23; `VIEW_SHIFT` in `scene.wgsl`).
pub const VIEW_SHIFT: u32 = 16;
/// The most views one frame draws (the `views` array of `scene.wgsl`); a lesson has four.
pub const MAX_VIEWS: usize = 8;

/// One primitive, 48 bytes in three vertex attributes (two `vec4<f32>`, one `vec4<u32>`):
///
/// | kind | `p0` | `p1` | `info` |
/// |---|---|---|---|
/// | triangle | corner a, c.x | corner b, c.y | colour, 0, kind, c.z as bits |
/// | segment | end a, width (CSS px) | end b, 0 | colour, 0, kind and caps, 0 |
/// | point | centre, outer radius (CSS px) | 0, 0, 0, edge width (CSS px) | fill, edge, kind, 0 |
/// | background | 0 | 0 | colour, 0, kind, 0 |
///
/// World positions; colours are sRGB bytes with straight alpha, packed little-endian
/// (`r` lowest). The third corner of a triangle rides in the spare lanes: a fourth attribute
/// would cost every draw four more calls and every primitive 16 more bytes.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq, Pod, Zeroable)]
pub struct Prim {
    pub p0: [f32; 4],
    pub p1: [f32; 4],
    pub info: [u32; 4],
}

impl Prim {
    #[must_use]
    pub fn triangle([a, b, c]: [[f32; 3]; 3], color: Rgba) -> Prim {
        Prim { p0: [a[0], a[1], a[2], c[0]], p1: [b[0], b[1], b[2], c[1]], info: [pack(color), 0, Kind::Triangle as u32, c[2].to_bits()] }
    }

    /// `caps`: whether ends a and b get a round cap.
    #[must_use]
    pub fn segment(a: [f32; 3], b: [f32; 3], width: f32, color: Rgba, caps: [bool; 2]) -> Prim {
        let flags = Kind::Segment as u32 | if caps[0] { CAP_A } else { 0 } | if caps[1] { CAP_B } else { 0 };
        Prim { p0: [a[0], a[1], a[2], width], p1: [b[0], b[1], b[2], 0.0], info: [pack(color), 0, flags, 0] }
    }

    #[must_use]
    pub fn point(p: [f32; 3], radius: f32, edge_width: f32, fill: Rgba, edge: Rgba) -> Prim {
        Prim { p0: [p[0], p[1], p[2], radius], p1: [0.0, 0.0, 0.0, edge_width], info: [pack(fill), pack(edge), Kind::Point as u32, 0] }
    }

    #[must_use]
    pub fn background(color: Rgba) -> Prim {
        Prim { p0: [0.0; 4], p1: [0.0; 4], info: [pack(color), 0, Kind::Background as u32, 0] }
    }

    /// This primitive as drawn for the frame's view number `view` (below [`MAX_VIEWS`]):
    /// the views of a frame are drawn together, each primitive with its view's uniform.
    #[must_use]
    pub fn in_view(self, view: usize) -> Prim {
        let mut p = self;
        p.info[2] = (p.info[2] & !(0xff << VIEW_SHIFT)) | ((view as u32 & 0xff) << VIEW_SHIFT);
        p
    }

    #[cfg(test)]
    #[must_use]
    pub fn kind(&self) -> Kind {
        match self.info[2] & 0xff {
            0 => Kind::Triangle,
            1 => Kind::Segment,
            2 => Kind::Point,
            _ => Kind::Background,
        }
    }
}

/// The GPU data of one display list: the opaque run, then the translucent one.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Mesh {
    pub prims: Vec<Prim>,
    /// How many of `prims` are opaque.
    pub opaque: u32,
}

/// An item and its sort key (NDC depth, larger is farther).
struct Keyed<T> {
    depth: f64,
    item: T,
}

impl Mesh {
    /// The mesh of `list` on `background` seen through `clip_from_world` (any projection
    /// whose NDC depth grows away from the viewer; only used to sort), its rings as `palette`
    /// has them.
    #[must_use]
    pub fn build(list: &DisplayList, palette: &Palette, clip_from_world: DMat4, background: Rgba) -> Mesh {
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
            let prim = Prim::triangle([corners[0], corners[1], corners[2]], t.color);
            if t.color.a == 255 {
                opaque_tris.push(prim);
            } else {
                translucent_tris.push(Keyed { depth: depth(&t.p), item: prim });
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
            let caps = [!(i > 0 && joined(i - 1)), !(i + 1 < n && joined(i))];
            let line = Prim::segment(a, b, s.width, s.color, caps);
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
            let item = Keyed { depth: depth(&[p.p]), item: Prim::point(pos, p.radius, edge_width, fill, edge) };
            if fill.a == 255 && edge.a == 255 { opaque_points.push(item) } else { translucent_points.push(item) }
        }

        // The background first, under everything (the target is cleared to transparent, so a
        // transparent background needs nothing).
        let mut prims: Vec<Prim> = (background.a > 0).then(|| Prim::background(background)).into_iter().collect();
        prims.extend(opaque_tris);
        prims.extend(back_to_front(opaque_lines));
        prims.extend(back_to_front(opaque_points));
        let opaque = prims.len() as u32;
        prims.extend(back_to_front(translucent_tris));
        prims.extend(back_to_front(translucent_lines));
        prims.extend(back_to_front(translucent_points));
        Mesh { prims, opaque }
    }

    /// The opaque run, then the translucent one.
    #[must_use]
    pub fn runs(&self) -> [&[Prim]; 2] {
        let (opaque, translucent) = self.prims.split_at(self.opaque as usize);
        [opaque, translucent]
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

/// A colour's bytes as one little-endian u32 (`r` in the lowest byte), as `scene.wgsl` unpacks it.
fn pack(c: Rgba) -> u32 {
    u32::from_le_bytes([c.r, c.g, c.b, c.a])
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
    /// No background: the meshes hold only the list's primitives.
    const CLEAR: Rgba = Rgba::rgb(0, 0, 0).with_alpha(0);

    #[test]
    fn the_shader_knows_the_same_numbers() {
        // scene.wgsl has no way to import these: it spells them out, and this reads it.
        let wgsl = include_str!("scene.wgsl");
        let lines = [
            format!("const KIND_TRIANGLE: u32 = {}u;", Kind::Triangle as u32),
            format!("const KIND_SEGMENT: u32 = {}u;", Kind::Segment as u32),
            format!("const KIND_POINT: u32 = {}u;", Kind::Point as u32),
            format!("const KIND_BACKGROUND: u32 = {}u;", Kind::Background as u32),
            format!("const CAP_A: u32 = {CAP_A}u;"),
            format!("const CAP_B: u32 = {CAP_B}u;"),
            format!("const VIEW_SHIFT: u32 = {VIEW_SHIFT}u;"),
            format!("var<uniform> views: array<Frame, {MAX_VIEWS}>;"),
            format!("views[min((info.z >> VIEW_SHIFT) & 255u, {}u)]", MAX_VIEWS - 1),
        ];
        for line in lines {
            assert!(wgsl.contains(&line), "scene.wgsl does not say {line}");
        }
        assert_eq!(std::mem::size_of::<super::super::frame::FrameUniform>(), 128, "Frame in scene.wgsl is 128 bytes");
    }

    #[test]
    fn a_primitive_names_its_view_without_losing_its_kind_or_caps() {
        let line = Prim::segment([0.0; 3], [1.0; 3], 2.0, CLEAR, [true, false]);
        for view in [0, 3, MAX_VIEWS - 1] {
            let p = line.in_view(view);
            assert_eq!((p.kind(), p.info[2] & (CAP_A | CAP_B), (p.info[2] >> VIEW_SHIFT) as usize), (Kind::Segment, CAP_A, view));
            assert_eq!(p.in_view(1).in_view(view), p, "a view number replaces the last one");
            assert_eq!((p.p0, p.p1, p.info[0], p.info[1], p.info[3]), (line.p0, line.p1, line.info[0], line.info[1], line.info[3]));
        }
    }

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
        let m = Mesh::build(&list, &LIGHT, clip_from_world(), CLEAR);
        let kinds = |run: &[Prim]| run.iter().map(Prim::kind).collect::<Vec<_>>();
        let [opaque, translucent] = m.runs();
        use Kind::{Point, Segment, Triangle};
        // The order of the six draws this format replaced: triangles, segments, markers.
        assert_eq!(kinds(opaque), [Triangle, Segment, Segment, Point]);
        assert_eq!(kinds(translucent), [Triangle, Triangle, Segment, Point]);
        assert_eq!(translucent[0].p0[2], -2.0, "the far translucent triangle first");
        assert_eq!(opaque[1].p0[2], -2.0, "far line first");
        assert!(m.prims.iter().filter(|p| p.kind() == Segment).all(|l| l.info[2] & (CAP_A | CAP_B) == CAP_A | CAP_B));
        let disc = opaque[3];
        assert_eq!(disc.p1[3], DISC_OUTLINE_WIDTH);
        assert_eq!(translucent[3].info[0], pack(Rgba::rgb(255, 255, 255).with_alpha(110)), "the ring's faint fill");
        // The dark palette's rings are veiled in its background; the contrast palette's are thicker.
        let dark = Mesh::build(&list, &hypercam_core::theme::DARK, clip_from_world(), CLEAR);
        assert_eq!(dark.runs()[1][3].info[0], pack(hypercam_core::theme::DARK.ring_fill));
        let heavy = Mesh::build(&list, &hypercam_core::theme::CONTRAST, clip_from_world(), CLEAR);
        assert_eq!(heavy.runs()[1][3].p1[3], RING_WIDTH * hypercam_core::theme::CONTRAST.line_scale);
    }

    #[test]
    fn the_background_comes_first_under_everything() {
        let mut list = DisplayList::new();
        list.segment(DVec3::ZERO, DVec3::X, 1.0, RED);
        let bg = Rgba::rgb(10, 20, 30);
        let m = Mesh::build(&list, &LIGHT, clip_from_world(), bg);
        assert_eq!((m.prims.len(), m.opaque), (2, 2));
        assert_eq!((m.prims[0].kind(), m.prims[0].info[0]), (Kind::Background, pack(bg)));
        // Even a faint one is the clear colour, drawn first.
        let faint = Mesh::build(&list, &LIGHT, clip_from_world(), bg.with_alpha(40));
        assert_eq!(faint.prims[0].kind(), Kind::Background);
    }

    #[test]
    fn a_triangle_keeps_its_three_corners() {
        let t = Prim::triangle([[1.0, 2.0, 3.0], [4.0, 5.0, 6.0], [7.0, 8.0, -9.5]], RED);
        assert_eq!((t.p0, t.p1), ([1.0, 2.0, 3.0, 7.0], [4.0, 5.0, 6.0, 8.0]));
        assert_eq!(f32::from_bits(t.info[3]), -9.5);
        assert_eq!(t.info[0], 0xff00_00ff, "red in the lowest byte, alpha in the highest");
        assert_eq!(std::mem::size_of::<Prim>(), 48);
    }

    #[test]
    fn polylines_have_caps_only_at_their_ends() {
        let mut list = DisplayList::new();
        let p = [DVec3::ZERO, DVec3::X, DVec3::new(1.0, 1.0, 0.0), DVec3::Y];
        list.polyline(&p, 1.0, RED);
        list.segment(p[3], p[0], 2.0, RED);
        let caps: Vec<_> =
            Mesh::build(&list, &LIGHT, clip_from_world(), CLEAR).prims.iter().map(|l| [l.info[2] & CAP_A != 0, l.info[2] & CAP_B != 0]).collect();
        // Sorted by depth, so compare as a set.
        for want in [[true, false], [false, false], [false, true], [true, true]] {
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
        assert!(Mesh::build(&list, &LIGHT, clip_from_world(), CLEAR).prims.is_empty());
        assert!(Mesh::build(&DisplayList::new(), &LIGHT, clip_from_world(), CLEAR).prims.is_empty());
    }
}
