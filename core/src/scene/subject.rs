//! The subject the camera looks at: a cube with a colour per face on a ground grid, with the
//! world axes sticking out of it. Asymmetric on purpose, so every orientation of the camera,
//! roll included, gives a different picture.

use glam::DVec3;

use super::shapes::{arrow, boxed, tip_label};
use crate::axis::Axis;
use crate::display::DisplayList;
use crate::theme::Palette;

/// Half the cube's edge.
pub const HALF: f64 = 0.75;
/// The ground grid's height (below the cube) and half extent.
pub const GROUND_Y: f64 = -HALF;
pub const GROUND_HALF: f64 = 3.0;

/// The subject in palette `pal`: ground grid, cube and world axes.
#[must_use]
pub fn subject(pal: &Palette) -> DisplayList {
    let mut list = DisplayList::new();
    ground(&mut list, pal);
    // Positive faces in a light tint of their axis colour, negative faces paler still, so the
    // cube says which way +X, +Y and +Z point (paler: towards the palette's face tint).
    let tint = |a: Axis, t: f64| pal.axis(a).mix(pal.face_tint, t);
    let colors = [tint(Axis::X, 0.35), tint(Axis::X, 0.75), tint(Axis::Y, 0.35), tint(Axis::Y, 0.75), tint(Axis::Z, 0.35), tint(Axis::Z, 0.75)];
    boxed(&mut list, DVec3::ZERO, [DVec3::X, DVec3::Y, DVec3::Z], DVec3::splat(HALF), colors, Some((1.5, pal.text.with_alpha(200))));
    for axis in Axis::ALL {
        let dir = axis.unit();
        let tip = dir * (HALF + 1.0);
        arrow(&mut list, dir * HALF, tip, 0.22, 3.0, pal.axis(axis));
        tip_label(&mut list, tip + dir * 0.25, &axis.letter().to_string(), pal.axis(axis));
    }
    list
}

/// A grid on the ground plane, with the lines through the origin darker.
fn ground(list: &mut DisplayList, pal: &Palette) {
    let n = 12;
    let step = 2.0 * GROUND_HALF / n as f64;
    for i in 0..=n {
        let c = -GROUND_HALF + i as f64 * step;
        let (width, color) = if i == n / 2 { (1.5, pal.grid_major) } else { (1.0, pal.grid) };
        list.segment(DVec3::new(c, GROUND_Y, -GROUND_HALF), DVec3::new(c, GROUND_Y, GROUND_HALF), width, color);
        list.segment(DVec3::new(-GROUND_HALF, GROUND_Y, c), DVec3::new(GROUND_HALF, GROUND_Y, c), width, color);
    }
}
