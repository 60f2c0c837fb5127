//! The palette, shared by every view, both renderers and the web UI, so that "the red axis"
//! is the same red everywhere. Chosen for a projector: a warm light background (dark ones
//! wash out in a lit room), saturated mid-tone colours and dark text.

use crate::axis::Axis;
use crate::display::Rgba;

/// The palette a state is drawn in (`theme=`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Default)]
pub enum Theme {
    /// A warm light background, for a lit room.
    #[default]
    Light,
    /// A dark background, for a dark hall or a screen at night.
    Dark,
    /// Thick lines and a colour-blind-safe palette, for a washed-out projector.
    Contrast,
}

impl Theme {
    pub const ALL: [Theme; 3] = [Theme::Light, Theme::Dark, Theme::Contrast];
    pub const NAMES: &'static [&'static str] = &["light", "dark", "contrast"];

    #[must_use]
    pub fn name(self) -> &'static str {
        Theme::NAMES[self as usize]
    }

    #[must_use]
    pub fn parse(s: &str) -> Option<Theme> {
        Theme::NAMES.iter().position(|n| *n == s).map(|i| Theme::ALL[i])
    }
}

pub const BACKGROUND: Rgba = Rgba::rgb(0xfa, 0xf8, 0xf3);
/// The camera's own view (the inset): a slightly cooler background so it reads as a picture.
pub const CAMERA_BACKGROUND: Rgba = Rgba::rgb(0xee, 0xf1, 0xf5);
pub const PANEL_BORDER: Rgba = Rgba::rgb(0x9a, 0x96, 0x8e);
pub const TEXT: Rgba = Rgba::rgb(0x22, 0x22, 0x22);
pub const TEXT_MUTED: Rgba = Rgba::rgb(0x6b, 0x67, 0x60);
pub const GRID: Rgba = Rgba::rgb(0xcf, 0xcb, 0xc2);
pub const GRID_MAJOR: Rgba = Rgba::rgb(0xa9, 0xa4, 0x99);

pub const X: Rgba = Rgba::rgb(0xd6, 0x27, 0x28);
pub const Y: Rgba = Rgba::rgb(0x2c, 0x9a, 0x2c);
pub const Z: Rgba = Rgba::rgb(0x1f, 0x6f, 0xc4);

/// The camera body and frustum in the world view.
pub const CAMERA: Rgba = Rgba::rgb(0x33, 0x33, 0x3a);
pub const FRUSTUM: Rgba = Rgba::rgb(0x55, 0x55, 0x60);

/// The orientation q on the hypersphere, its trail, and its antipode -q.
pub const Q: Rgba = Rgba::rgb(0xe6, 0x55, 0x0d);
pub const ANTIPODE: Rgba = Rgba::rgb(0x75, 0x3a, 0xa8);
/// The shells |s| = tan(θ/4) of rotations by 90°, 180° (the unit sphere) and 270°.
pub const SHELL_90: Rgba = Rgba::rgb(0x8f, 0xb8, 0xde);
pub const SHELL_180: Rgba = Rgba::rgb(0x5a, 0x5a, 0x66);
pub const SHELL_270: Rgba = Rgba::rgb(0xd9, 0xa0, 0xc0);

/// Interpolation endpoints and paths.
pub const KEY_A: Rgba = Rgba::rgb(0x1b, 0x9e, 0x77);
pub const KEY_B: Rgba = Rgba::rgb(0xd9, 0x5f, 0x02);
pub const SLERP: Rgba = Rgba::rgb(0x1f, 0x6f, 0xc4);
pub const NLERP: Rgba = Rgba::rgb(0x2c, 0x9a, 0x2c);
pub const LERP: Rgba = Rgba::rgb(0xd6, 0x27, 0x28);

/// The colour of an axis (X red, Y green, Z blue: the universal RGB = XYZ convention).
#[must_use]
pub const fn axis(a: Axis) -> Rgba {
    match a {
        Axis::X => X,
        Axis::Y => Y,
        Axis::Z => Z,
    }
}

/// The algebra lesson: q1, q2 and their two products on the hypersphere, and the camera
/// turned by q1 in the world frame (q1·q) and in its own frame (q·q1).
pub const Q1: Rgba = Rgba::rgb(0x00, 0x86, 0x8b);
pub const Q2: Rgba = Rgba::rgb(0xb0, 0x3a, 0x8c);
pub const Q1Q2: Rgba = Rgba::rgb(0x8a, 0x6a, 0x00);
pub const Q2Q1: Rgba = Rgba::rgb(0x3f, 0x4f, 0xc0);
pub const GHOST_WORLD: Rgba = Rgba::rgb(0x1a, 0x8f, 0x4e);
pub const GHOST_LOCAL: Rgba = Rgba::rgb(0xc0, 0x39, 0x2b);
