//! The display list: a plain description of what a view shows, in world units, consumed
//! alike by the tiny-skia renderer (native, snapshots, CLI) and the wgpu renderer (browser).
//!
//! Positions are world-space points. Widths, radii and text sizes are in CSS pixels (the
//! renderer multiplies by its pixel scale, e.g. devicePixelRatio), so a line reads the same
//! on a laptop and on a projector. Colours are sRGB with straight alpha.

use glam::DVec3;

/// An sRGB colour with straight (not premultiplied) alpha.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct Rgba {
    pub r: u8,
    pub g: u8,
    pub b: u8,
    pub a: u8,
}

impl Rgba {
    #[must_use]
    pub const fn rgb(r: u8, g: u8, b: u8) -> Rgba {
        Rgba { r, g, b, a: 255 }
    }

    /// The same colour with alpha `a` (0 to 255).
    #[must_use]
    pub const fn with_alpha(self, a: u8) -> Rgba {
        Rgba { a, ..self }
    }

    /// The same colour with its alpha multiplied by `f` in `[0, 1]`.
    #[must_use]
    pub fn fade(self, f: f64) -> Rgba {
        let a = (f64::from(self.a) * f.clamp(0.0, 1.0)).round() as u8;
        Rgba { a, ..self }
    }

    /// Linear blend towards `other` by `t` in `[0, 1]` (in sRGB space, alpha too).
    #[must_use]
    pub fn mix(self, other: Rgba, t: f64) -> Rgba {
        let t = t.clamp(0.0, 1.0);
        let m = |a: u8, b: u8| (f64::from(a) + (f64::from(b) - f64::from(a)) * t).round() as u8;
        Rgba { r: m(self.r, other.r), g: m(self.g, other.g), b: m(self.b, other.b), a: m(self.a, other.a) }
    }
}

/// A straight line between two world points, `width` CSS px wide.
#[derive(Clone, Debug, PartialEq)]
pub struct Segment {
    pub a: DVec3,
    pub b: DVec3,
    pub width: f32,
    pub color: Rgba,
}

/// A filled triangle.
#[derive(Clone, Debug, PartialEq)]
pub struct Triangle {
    pub p: [DVec3; 3],
    pub color: Rgba,
}

/// How a point is drawn.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Marker {
    /// A filled disc with a thin darker outline.
    Disc,
    /// A ring (hollow circle): used for the antipode -q, so it reads as "the other one".
    Ring,
}

/// A point drawn as a screen-space marker of `radius` CSS px at a world position.
#[derive(Clone, Debug, PartialEq)]
pub struct Point {
    pub p: DVec3,
    pub radius: f32,
    pub color: Rgba,
    pub marker: Marker,
}

/// Horizontal anchoring of a label's text relative to its (offset) anchor.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Align {
    Left,
    Center,
    Right,
}

/// Text anchored at a world point; drawn on top, facing the viewer, never occluded.
/// `offset` moves it in CSS px on screen (x right, y down); the text is vertically centred
/// on the resulting point.
#[derive(Clone, Debug, PartialEq)]
pub struct Label {
    pub anchor: DVec3,
    pub text: String,
    pub size: f32,
    pub color: Rgba,
    pub offset: [f32; 2],
    pub align: Align,
}

/// Everything one view draws.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct DisplayList {
    pub segments: Vec<Segment>,
    pub triangles: Vec<Triangle>,
    pub points: Vec<Point>,
    pub labels: Vec<Label>,
}

impl DisplayList {
    #[must_use]
    pub fn new() -> DisplayList {
        DisplayList::default()
    }

    pub fn segment(&mut self, a: DVec3, b: DVec3, width: f32, color: Rgba) {
        self.segments.push(Segment { a, b, width, color });
    }

    /// A polyline through `points`.
    pub fn polyline(&mut self, points: &[DVec3], width: f32, color: Rgba) {
        for w in points.windows(2) {
            self.segment(w[0], w[1], width, color);
        }
    }

    /// A dashed line: `dashes` dashes with gaps of the same length between them.
    pub fn dashed(&mut self, a: DVec3, b: DVec3, dashes: usize, width: f32, color: Rgba) {
        let n = 2 * dashes.max(1) - 1;
        for i in (0..n).step_by(2) {
            let t0 = i as f64 / n as f64;
            let t1 = (i + 1) as f64 / n as f64;
            self.segment(a.lerp(b, t0), a.lerp(b, t1), width, color);
        }
    }

    pub fn triangle(&mut self, p: [DVec3; 3], color: Rgba) {
        self.triangles.push(Triangle { p, color });
    }

    /// A planar convex quad `a b c d` as two triangles.
    pub fn quad(&mut self, [a, b, c, d]: [DVec3; 4], color: Rgba) {
        self.triangle([a, b, c], color);
        self.triangle([a, c, d], color);
    }

    pub fn point(&mut self, p: DVec3, radius: f32, color: Rgba, marker: Marker) {
        self.points.push(Point { p, radius, color, marker });
    }

    pub fn label(&mut self, anchor: DVec3, text: impl Into<String>, size: f32, color: Rgba, offset: [f32; 2], align: Align) {
        self.labels.push(Label { anchor, text: text.into(), size, color, offset, align });
    }

    /// Appends everything from `other`.
    pub fn extend(&mut self, other: DisplayList) {
        self.segments.extend(other.segments);
        self.triangles.extend(other.triangles);
        self.points.extend(other.points);
        self.labels.extend(other.labels);
    }

    /// Number of primitives of all kinds.
    #[must_use]
    pub fn len(&self) -> usize {
        self.segments.len() + self.triangles.len() + self.points.len() + self.labels.len()
    }

    #[must_use]
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// True when every coordinate in the list is finite (builders guarantee it; tests check).
    #[must_use]
    pub fn is_finite(&self) -> bool {
        self.segments.iter().all(|s| s.a.is_finite() && s.b.is_finite() && s.width.is_finite())
            && self.triangles.iter().all(|t| t.p.iter().all(|p| p.is_finite()))
            && self.points.iter().all(|p| p.p.is_finite() && p.radius.is_finite())
            && self.labels.iter().all(|l| l.anchor.is_finite() && l.size.is_finite())
    }
}
