//! Small 3D shapes built from display-list primitives: circles, arrows, boxes.

use glam::DVec3;

use crate::display::{Align, DisplayList, Rgba};

/// A circle of `radius` around `center` in the plane spanned by the orthonormal `(u, v)`,
/// as `n` segments.
pub fn circle(list: &mut DisplayList, center: DVec3, (u, v): (DVec3, DVec3), radius: f64, n: usize, width: f32, color: Rgba) {
    let points: Vec<DVec3> = (0..=n)
        .map(|i| {
            let a = std::f64::consts::TAU * i as f64 / n as f64;
            center + radius * (a.cos() * u + a.sin() * v)
        })
        .collect();
    list.polyline(&points, width, color);
}

/// The same circle, dashed: every other of its `n` arcs is drawn.
pub fn dashed_circle(list: &mut DisplayList, center: DVec3, (u, v): (DVec3, DVec3), radius: f64, n: usize, width: f32, color: Rgba) {
    let at = |i: usize| {
        let a = std::f64::consts::TAU * i as f64 / n as f64;
        center + radius * (a.cos() * u + a.sin() * v)
    };
    for i in (0..n).step_by(2) {
        list.segment(at(i), at(i + 1), width, color);
    }
}

/// Two unit vectors perpendicular to `n` and to each other (a basis of n's plane).
#[must_use]
pub fn plane_basis(n: DVec3) -> (DVec3, DVec3) {
    let n = n.normalize_or(DVec3::Z);
    let helper = if n.x.abs() < 0.9 { DVec3::X } else { DVec3::Y };
    let u = n.cross(helper).normalize();
    (u, n.cross(u))
}

/// A line from `from` to `to` ending in a cone-shaped head of length `head` (world units).
pub fn arrow(list: &mut DisplayList, from: DVec3, to: DVec3, head: f64, width: f32, color: Rgba) {
    let dir = (to - from).normalize_or_zero();
    if dir == DVec3::ZERO {
        return;
    }
    let base = to - dir * head;
    list.segment(from, base, width, color);
    let (u, v) = plane_basis(dir);
    let r = head * 0.38;
    let n = 10;
    let rim: Vec<DVec3> = (0..n)
        .map(|i| {
            let a = std::f64::consts::TAU * i as f64 / n as f64;
            base + r * (a.cos() * u + a.sin() * v)
        })
        .collect();
    let dark = color.mix(Rgba::rgb(0, 0, 0), 0.25);
    for i in 0..n {
        let (p, q) = (rim[i], rim[(i + 1) % n]);
        // Shade the cone's sides a little by their facing, so the head reads as 3D.
        let shade = if i % 2 == 0 { color } else { dark };
        list.triangle([p, q, to], shade);
    }
}

/// An axis-aligned (in its own frame) box: `center`, unit axes `axes`, half sizes `half`,
/// faces in `colors` (+x, -x, +y, -y, +z, -z), edges in `edge` (none when `None`).
pub fn boxed(list: &mut DisplayList, center: DVec3, axes: [DVec3; 3], half: DVec3, colors: [Rgba; 6], edge: Option<(f32, Rgba)>) {
    let [ax, ay, az] = [axes[0] * half.x, axes[1] * half.y, axes[2] * half.z];
    let corner = |sx: f64, sy: f64, sz: f64| center + sx * ax + sy * ay + sz * az;
    // The faces +x, -x, +y, -y, +z, -z, corners counter-clockwise seen from outside.
    let faces = [
        [corner(1., -1., -1.), corner(1., 1., -1.), corner(1., 1., 1.), corner(1., -1., 1.)],
        [corner(-1., -1., 1.), corner(-1., 1., 1.), corner(-1., 1., -1.), corner(-1., -1., -1.)],
        [corner(-1., 1., -1.), corner(-1., 1., 1.), corner(1., 1., 1.), corner(1., 1., -1.)],
        [corner(-1., -1., 1.), corner(-1., -1., -1.), corner(1., -1., -1.), corner(1., -1., 1.)],
        [corner(-1., -1., 1.), corner(1., -1., 1.), corner(1., 1., 1.), corner(-1., 1., 1.)],
        [corner(1., -1., -1.), corner(-1., -1., -1.), corner(-1., 1., -1.), corner(1., 1., -1.)],
    ];
    for (face, color) in faces.iter().zip(colors) {
        list.quad(*face, color);
    }
    if let Some((width, color)) = edge {
        // Edges are pushed out by a hair so that the painter's sort puts them in front of the
        // faces they border.
        let out = |p: DVec3| center + (p - center) * 1.004;
        // The twelve edges: four along each axis.
        for (s1, s2) in [(-1., -1.), (-1., 1.), (1., -1.), (1., 1.)] {
            list.segment(out(corner(-1., s1, s2)), out(corner(1., s1, s2)), width, color);
            list.segment(out(corner(s1, -1., s2)), out(corner(s1, 1., s2)), width, color);
            list.segment(out(corner(s1, s2, -1.)), out(corner(s1, s2, 1.)), width, color);
        }
    }
}

/// A label at the tip of an axis, pushed a little further out.
pub fn tip_label(list: &mut DisplayList, tip: DVec3, text: &str, color: Rgba) {
    list.label(tip, text, 15.0, color, [0.0, 0.0], Align::Center);
}
