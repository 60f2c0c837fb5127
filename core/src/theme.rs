//! The palettes, shared by every view, both renderers and the web UI, so that "the red axis"
//! is the same red everywhere: one [`Palette`] per [`Theme`] (`theme=`), with a named colour
//! for every role, plus how heavy lines, markers and labels must be for the room.
//!
//! The builders take the palette from the state they draw (`state.presentation.theme.palette()`)
//! and write its colours into the display lists; [`Palette::adapt`] then scales the widths and
//! radii and makes the labels legible, once per view, so the lists hold exactly what is drawn.

use crate::axis::Axis;
use crate::contrast;
use crate::display::{DisplayList, Rgba};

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

    /// The theme's colours and weights.
    #[must_use]
    pub fn palette(self) -> &'static Palette {
        match self {
            Theme::Light => &LIGHT,
            Theme::Dark => &DARK,
            Theme::Contrast => &CONTRAST,
        }
    }
}

crate::words::words!(Theme { Theme::Light => "light", Theme::Dark => "dark", Theme::Contrast => "contrast" });

/// Every colour role of the pictures and the UI, and the weights of a theme.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Palette {
    /// The views (and the page around them).
    pub background: Rgba,
    /// The camera's own view (the inset): a slightly different background so it reads as a picture.
    pub camera_background: Rgba,
    pub panel_border: Rgba,
    /// Text: titles and labels (`text`), captions' numbers and secondary labels (`text_muted`).
    pub text: Rgba,
    pub text_muted: Rgba,
    /// The ground grid and its lines through the origin.
    pub grid: Rgba,
    pub grid_major: Rgba,
    /// The axes X, Y, Z (and i, j, k, and the camera's x, y, z): red, green, blue.
    pub x: Rgba,
    pub y: Rgba,
    pub z: Rgba,
    /// What the cube's faces are tinted towards from their axis' colour.
    pub face_tint: Rgba,
    /// The camera body and frustum in the world view (and the NDC cube).
    pub camera: Rgba,
    pub frustum: Rgba,
    /// The orientation q on the hypersphere, its trail, and its antipode −q.
    pub q: Rgba,
    pub antipode: Rgba,
    /// The shells |s| = tan(θ/4) of rotations by 90°, 180° (the unit sphere) and 270°.
    pub shell_90: Rgba,
    pub shell_180: Rgba,
    pub shell_270: Rgba,
    /// Interpolation: the keys a and b (and the arcball drag's p₀, p₁), and the three paths.
    pub key_a: Rgba,
    pub key_b: Rgba,
    pub slerp: Rgba,
    pub nlerp: Rgba,
    pub lerp: Rgba,
    /// The algebra lesson: q1, q2 and their two products on the hypersphere, and the camera
    /// turned by q1 in the world frame (q1·q) and in its own frame (q·q1).
    pub q1: Rgba,
    pub q2: Rgba,
    pub q1q2: Rgba,
    pub q2q1: Rgba,
    pub ghost_world: Rgba,
    pub ghost_local: Rgba,
    /// The camera-matrices lesson's probe point, in every view.
    pub probe: Rgba,
    /// The web panel's warnings and corrections (a bad value, the lecture's wrong kj).
    pub alert: Rgba,
    /// The faint veil over the arcball lesson's ball, which marks its disc on the world view.
    pub veil: Rgba,
    /// Inside a ring marker (renderers): faint, so the ring reads as hollow on lines and faces.
    pub ring_fill: Rgba,
    /// Every line width of a view, and the renderers' own strokes (panel border, rings), times this.
    pub line_scale: f32,
    /// Every marker radius of a view times this.
    pub marker_scale: f32,
    /// The share of their transparency that translucent lines and markers lose (0: as built;
    /// faint lines, such as the negative half-axes or the meridian, vanish on a washed-out
    /// projector).
    pub line_opacity: f64,
    /// The least WCAG contrast ratio a label keeps against its view's background: a coloured
    /// label that has less is mixed towards [`Palette::text`] until it has it (0: labels are
    /// drawn in their colours as they are).
    pub label_contrast: f64,
}

/// For a lit room: a warm light background (dark ones wash out in a lit room), saturated
/// mid-tone colours and dark text. These are the colours the demo had before themes, so the
/// goldens of the light states are unchanged.
pub const LIGHT: Palette = Palette {
    background: Rgba::rgb(0xfa, 0xf8, 0xf3),
    camera_background: Rgba::rgb(0xee, 0xf1, 0xf5),
    panel_border: Rgba::rgb(0x9a, 0x96, 0x8e),
    text: Rgba::rgb(0x22, 0x22, 0x22),
    text_muted: Rgba::rgb(0x6b, 0x67, 0x60),
    grid: Rgba::rgb(0xcf, 0xcb, 0xc2),
    grid_major: Rgba::rgb(0xa9, 0xa4, 0x99),
    x: Rgba::rgb(0xd6, 0x27, 0x28),
    y: Rgba::rgb(0x2c, 0x9a, 0x2c),
    z: Rgba::rgb(0x1f, 0x6f, 0xc4),
    face_tint: Rgba::rgb(0xff, 0xff, 0xff),
    camera: Rgba::rgb(0x33, 0x33, 0x3a),
    frustum: Rgba::rgb(0x55, 0x55, 0x60),
    q: Rgba::rgb(0xe6, 0x55, 0x0d),
    antipode: Rgba::rgb(0x75, 0x3a, 0xa8),
    shell_90: Rgba::rgb(0x8f, 0xb8, 0xde),
    shell_180: Rgba::rgb(0x5a, 0x5a, 0x66),
    shell_270: Rgba::rgb(0xd9, 0xa0, 0xc0),
    key_a: Rgba::rgb(0x1b, 0x9e, 0x77),
    key_b: Rgba::rgb(0xd9, 0x5f, 0x02),
    slerp: Rgba::rgb(0x1f, 0x6f, 0xc4),
    nlerp: Rgba::rgb(0x2c, 0x9a, 0x2c),
    lerp: Rgba::rgb(0xd6, 0x27, 0x28),
    q1: Rgba::rgb(0x00, 0x86, 0x8b),
    q2: Rgba::rgb(0xb0, 0x3a, 0x8c),
    q1q2: Rgba::rgb(0x8a, 0x6a, 0x00),
    q2q1: Rgba::rgb(0x3f, 0x4f, 0xc0),
    ghost_world: Rgba::rgb(0x1a, 0x8f, 0x4e),
    ghost_local: Rgba::rgb(0xc0, 0x39, 0x2b),
    probe: Rgba::rgb(0xc2, 0x18, 0x7a),
    alert: Rgba::rgb(0xa0, 0x30, 0x10),
    veil: Rgba { r: 0xfa, g: 0xf8, b: 0xf3, a: 50 },
    ring_fill: Rgba { r: 255, g: 255, b: 255, a: 110 },
    line_scale: 1.0,
    marker_scale: 1.0,
    line_opacity: 0.0,
    label_contrast: 0.0,
};

/// For a dark hall: a blue-grey background (not black: a black picture makes the room's one
/// light source the text, and glare), off-white text, and the light palette's hues brightened
/// so that each keeps 4.5:1 against the background as a label (tested).
pub const DARK: Palette = Palette {
    background: Rgba::rgb(0x1b, 0x1e, 0x24),
    camera_background: Rgba::rgb(0x25, 0x2a, 0x32),
    panel_border: Rgba::rgb(0x5c, 0x62, 0x6d),
    text: Rgba::rgb(0xec, 0xeb, 0xe6),
    text_muted: Rgba::rgb(0xa8, 0xad, 0xb6),
    grid: Rgba::rgb(0x35, 0x3a, 0x44),
    grid_major: Rgba::rgb(0x55, 0x5c, 0x69),
    x: Rgba::rgb(0xff, 0x6b, 0x6b),
    y: Rgba::rgb(0x5c, 0xc9, 0x5c),
    z: Rgba::rgb(0x5a, 0xa8, 0xff),
    // Dark faces: tinted towards the background, so the light cube edges and labels read on them.
    face_tint: Rgba::rgb(0x1b, 0x1e, 0x24),
    camera: Rgba::rgb(0xb4, 0xb9, 0xc3),
    frustum: Rgba::rgb(0x96, 0x9d, 0xa9),
    q: Rgba::rgb(0xff, 0x8a, 0x3d),
    antipode: Rgba::rgb(0xb9, 0x8c, 0xff),
    shell_90: Rgba::rgb(0x5f, 0x8e, 0xbd),
    shell_180: Rgba::rgb(0x9a, 0xa0, 0xab),
    shell_270: Rgba::rgb(0xc7, 0x8a, 0xa9),
    key_a: Rgba::rgb(0x3c, 0xcf, 0x9f),
    key_b: Rgba::rgb(0xff, 0xa0, 0x4a),
    slerp: Rgba::rgb(0x5a, 0xa8, 0xff),
    nlerp: Rgba::rgb(0x5c, 0xc9, 0x5c),
    lerp: Rgba::rgb(0xff, 0x6b, 0x6b),
    q1: Rgba::rgb(0x2e, 0xc8, 0xcc),
    q2: Rgba::rgb(0xee, 0x7c, 0xcb),
    q1q2: Rgba::rgb(0xe0, 0xb8, 0x3c),
    q2q1: Rgba::rgb(0x9a, 0xa6, 0xff),
    ghost_world: Rgba::rgb(0x4f, 0xcf, 0x86),
    ghost_local: Rgba::rgb(0xff, 0x7a, 0x6a),
    probe: Rgba::rgb(0xff, 0x5c, 0xad),
    alert: Rgba::rgb(0xff, 0x8a, 0x70),
    veil: Rgba { r: 0x1b, g: 0x1e, b: 0x24, a: 50 },
    // The background, not white: a white veil would make a ring a grey disc on the dark.
    ring_fill: Rgba { r: 0x1b, g: 0x1e, b: 0x24, a: 110 },
    line_scale: 1.0,
    marker_scale: 1.0,
    line_opacity: 0.0,
    label_contrast: 4.5,
};

/// Okabe & Ito's colour-blind-safe colours ("Color Universal Design", 2008).
mod okabe_ito {
    use crate::display::Rgba;
    pub const ORANGE: Rgba = Rgba::rgb(0xe6, 0x9f, 0x00);
    pub const SKY_BLUE: Rgba = Rgba::rgb(0x56, 0xb4, 0xe9);
    pub const BLUISH_GREEN: Rgba = Rgba::rgb(0x00, 0x9e, 0x73);
    pub const BLUE: Rgba = Rgba::rgb(0x00, 0x72, 0xb2);
    pub const VERMILLION: Rgba = Rgba::rgb(0xd5, 0x5e, 0x00);
    pub const REDDISH_PURPLE: Rgba = Rgba::rgb(0xcc, 0x79, 0xa7);
    pub const BLACK: Rgba = Rgba::rgb(0x00, 0x00, 0x00);
}

/// For a washed-out projector: white, black text, lines 1.75 times as thick and markers 1.5
/// times as large, Okabe–Ito's colours with the roles that must be told apart (the axes, q and
/// −q, a and b, the three methods, q1, q2 and the products) on colours a protanope and a
/// deuteranope tell apart too (tested), and every label at 7:1 (coloured ones darkened).
/// Okabe–Ito's yellow is not used: on white it is 1.3:1.
pub const CONTRAST: Palette = {
    use okabe_ito::*;
    Palette {
        background: Rgba::rgb(0xff, 0xff, 0xff),
        camera_background: Rgba::rgb(0xec, 0xef, 0xf3),
        panel_border: BLACK,
        text: BLACK,
        text_muted: Rgba::rgb(0x3d, 0x3d, 0x3d),
        grid: Rgba::rgb(0xb4, 0xb4, 0xb4),
        grid_major: Rgba::rgb(0x6e, 0x6e, 0x6e),
        x: VERMILLION,
        y: BLUISH_GREEN,
        z: BLUE,
        face_tint: Rgba::rgb(0xff, 0xff, 0xff),
        camera: Rgba::rgb(0x1a, 0x1a, 0x1a),
        frustum: Rgba::rgb(0x3d, 0x3d, 0x3d),
        q: ORANGE,
        antipode: REDDISH_PURPLE,
        shell_90: SKY_BLUE,
        shell_180: Rgba::rgb(0x4d, 0x4d, 0x4d),
        shell_270: REDDISH_PURPLE,
        key_a: BLUISH_GREEN,
        key_b: VERMILLION,
        slerp: BLUE,
        nlerp: BLUISH_GREEN,
        lerp: VERMILLION,
        q1: BLUE,
        q2: VERMILLION,
        q1q2: BLACK,
        q2q1: SKY_BLUE,
        ghost_world: BLUE,
        ghost_local: VERMILLION,
        probe: REDDISH_PURPLE,
        alert: Rgba::rgb(0xa0, 0x30, 0x00),
        // None: the ball covers most of the world view, caption included, and a veil takes
        // contrast from all of it; the thick rim marks the ball.
        veil: Rgba { r: 0xff, g: 0xff, b: 0xff, a: 0 },
        ring_fill: Rgba { r: 255, g: 255, b: 255, a: 110 },
        line_scale: 1.75,
        marker_scale: 1.5,
        line_opacity: 0.5,
        label_contrast: 7.0,
    }
};

// The contrast theme's weights, checked by the compiler: lines 1.6 to 2 times as thick,
// markers larger, every label at 7:1; the light theme's are the identity (its goldens).
const _: () = assert!(CONTRAST.line_scale >= 1.6 && CONTRAST.line_scale <= 2.0 && CONTRAST.marker_scale > 1.0 && CONTRAST.label_contrast >= 7.0);
const _: () = assert!(LIGHT.line_scale == 1.0 && LIGHT.marker_scale == 1.0 && LIGHT.line_opacity == 0.0 && LIGHT.label_contrast == 0.0);

impl Palette {
    /// The colour of an axis (X red, Y green, Z blue: the universal RGB = XYZ convention).
    #[must_use]
    pub const fn axis(&self, a: Axis) -> Rgba {
        match a {
            Axis::X => self.x,
            Axis::Y => self.y,
            Axis::Z => self.z,
        }
    }

    /// `c` as a label on `background`: unchanged when it has [`Palette::label_contrast`]
    /// there, else mixed towards the text colour (in steps of 5%) until it has.
    #[must_use]
    pub fn legible(&self, c: Rgba, background: Rgba) -> Rgba {
        let background = background.with_alpha(255);
        let enough = |c: Rgba| contrast::ratio(contrast::over(c, background), background) >= self.label_contrast;
        (0..=20).map(|k| c.mix(self.text.with_alpha(c.a), f64::from(k) / 20.0)).find(|c| enough(*c)).unwrap_or(self.text)
    }

    /// `c` with [`Palette::line_opacity`] of its transparency taken away.
    #[must_use]
    pub fn opaque(&self, c: Rgba) -> Rgba {
        c.mix(c.with_alpha(255), self.line_opacity)
    }

    /// Adapts a built view's display list to the palette: every width times
    /// [`Palette::line_scale`], every radius times [`Palette::marker_scale`], translucent lines
    /// and markers made [`Palette::opaque`]r, every label made [`Palette::legible`] on
    /// `background` (the view's, or the picture's under an overlay). Each view builder calls it
    /// once, at the end, so the list is what the renderers draw.
    pub fn adapt(&self, list: &mut DisplayList, background: Rgba) {
        for s in &mut list.segments {
            s.width *= self.line_scale;
            s.color = self.opaque(s.color);
        }
        for p in &mut list.points {
            p.radius *= self.marker_scale;
            p.color = self.opaque(p.color);
        }
        for l in &mut list.labels {
            l.color = self.legible(l.color, background);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The colours a picture uses as text: the label colours of every role (the builders mix
    /// some towards the text colour first, which only raises their contrast), and the text.
    fn label_roles(p: &Palette) -> Vec<(&'static str, Rgba)> {
        vec![
            ("text", p.text),
            ("text_muted", p.text_muted),
            ("x", p.x),
            ("y", p.y),
            ("z", p.z),
            ("q", p.q),
            ("antipode", p.antipode),
            ("key_a", p.key_a),
            ("key_b", p.key_b),
            ("slerp", p.slerp),
            ("nlerp", p.nlerp),
            ("lerp", p.lerp),
            ("q1", p.q1),
            ("q2", p.q2),
            ("q1q2", p.q1q2),
            ("q2q1", p.q2q1),
            ("ghost_world", p.ghost_world),
            ("ghost_local", p.ghost_local),
            ("probe", p.probe),
            ("alert", p.alert),
        ]
    }

    /// The groups of roles whose colours must be told apart in one picture.
    fn distinct_groups(p: &Palette) -> Vec<Vec<(&'static str, Rgba)>> {
        vec![
            vec![("x", p.x), ("y", p.y), ("z", p.z)],
            vec![("q", p.q), ("antipode", p.antipode)],
            vec![("key_a", p.key_a), ("key_b", p.key_b)],
            vec![("slerp", p.slerp), ("nlerp", p.nlerp), ("lerp", p.lerp)],
            vec![("q1", p.q1), ("q2", p.q2), ("q1q2", p.q1q2), ("q2q1", p.q2q1)],
            vec![("ghost_world", p.ghost_world), ("ghost_local", p.ghost_local)],
        ]
    }

    /// Linear-light RGB of an sRGB colour.
    fn linear(c: Rgba) -> [f64; 3] {
        let l = |v: u8| {
            let v = f64::from(v) / 255.0;
            if v <= 0.04045 { v / 12.92 } else { ((v + 0.055) / 1.055).powf(2.4) }
        };
        [l(c.r), l(c.g), l(c.b)]
    }

    /// CIELAB (D65) of linear RGB.
    fn lab([r, g, b]: [f64; 3]) -> [f64; 3] {
        let (x, y, z) = (
            (0.4124 * r + 0.3576 * g + 0.1805 * b) / 0.95047,
            0.2126 * r + 0.7152 * g + 0.0722 * b,
            (0.0193 * r + 0.1192 * g + 0.9505 * b) / 1.08883,
        );
        let f = |t: f64| if t > (6.0f64 / 29.0).powi(3) { t.cbrt() } else { t / (3.0 * (6.0f64 / 29.0).powi(2)) + 4.0 / 29.0 };
        [116.0 * f(y) - 16.0, 500.0 * (f(x) - f(y)), 200.0 * (f(y) - f(z))]
    }

    /// How a protanope (no L cones) and a deuteranope (no M cones) see a linear colour
    /// (Viénot, Brettel & Mollon 1999, in linear RGB), and normal vision.
    const VISIONS: [(&str, [[f64; 3]; 3]); 3] = [
        ("normal", [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]),
        ("protan", [[0.11238, 0.88762, 0.0], [0.11238, 0.88762, 0.0], [0.00401, -0.00401, 1.0]]),
        ("deutan", [[0.29275, 0.70725, 0.0], [0.29275, 0.70725, 0.0], [-0.02234, 0.02234, 1.0]]),
    ];

    /// The CIE76 colour difference ΔE of two colours as seen with `m`.
    fn delta_e(m: &[[f64; 3]; 3], a: Rgba, b: Rgba) -> f64 {
        let seen = |c: Rgba| {
            let v = linear(c);
            lab(m.map(|row| (row[0] * v[0] + row[1] * v[1] + row[2] * v[2]).clamp(0.0, 1.0)))
        };
        let (a, b) = (seen(a), seen(b));
        ((a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2) + (a[2] - b[2]).powi(2)).sqrt()
    }

    /// Pairs in a group closer than ΔE 20 (clearly different colours side by side are 20 to
    /// 100 apart; 2 is barely noticeable) for the given visions.
    fn too_close(p: &Palette, visions: &[(&str, [[f64; 3]; 3])]) -> Vec<String> {
        let mut out = Vec::new();
        for group in distinct_groups(p) {
            for (i, (na, a)) in group.iter().enumerate() {
                for (nb, b) in &group[i + 1..] {
                    for (vision, m) in visions {
                        let d = delta_e(m, *a, *b);
                        if d < 20.0 {
                            out.push(format!("{na}/{nb} {vision} ΔE {d:.1}"));
                        }
                    }
                }
            }
        }
        out
    }

    #[test]
    fn dark_labels_keep_4_5_to_1_and_its_text_7_to_1() {
        for bg in [DARK.background, DARK.camera_background] {
            for (role, c) in label_roles(&DARK) {
                let r = contrast::ratio(c, bg);
                assert!(r >= 4.5, "dark {role} {c:?} on {bg:?}: {r:.2}");
            }
            assert!(contrast::ratio(DARK.text, bg) >= 7.0);
        }
        // Not pure black: a black picture glares in a dark hall.
        assert!(contrast::relative_luminance(DARK.background) > 0.005);
    }

    #[test]
    fn contrast_text_reaches_7_to_1_on_white() {
        for bg in [CONTRAST.background, CONTRAST.camera_background] {
            for c in [CONTRAST.text, CONTRAST.text_muted] {
                assert!(contrast::ratio(c, bg) >= 7.0, "{c:?} on {bg:?}");
            }
        }
        assert_eq!(CONTRAST.background, Rgba::rgb(255, 255, 255));
    }

    #[test]
    fn the_roles_that_must_differ_differ_and_contrast_is_colour_blind_safe() {
        for theme in Theme::ALL {
            let close = too_close(theme.palette(), &VISIONS[..1]);
            assert!(close.is_empty(), "{}: {close:?}", theme.name());
        }
        let close = too_close(&CONTRAST, &VISIONS);
        assert!(close.is_empty(), "contrast: {close:?}");
        // The check can fail: the light palette's red and green axes are one colour to a
        // deuteranope, which is what the contrast theme is for.
        assert!(too_close(&LIGHT, &VISIONS).iter().any(|s| s.starts_with("x/y deutan")));
    }

    #[test]
    fn legible_leaves_enough_alone_and_darkens_the_rest_to_the_target() {
        let white = Rgba::rgb(255, 255, 255);
        // Light never changes a colour (its goldens predate themes).
        for (_, c) in label_roles(&LIGHT) {
            assert_eq!(LIGHT.legible(c, LIGHT.background), c);
        }
        assert_eq!(CONTRAST.legible(CONTRAST.text, white), CONTRAST.text);
        for (role, c) in label_roles(&CONTRAST) {
            let l = CONTRAST.legible(c, white);
            assert!(contrast::ratio(l, white) >= 7.0, "{role}");
            // The least mix that does it: one step less would not.
            if l != c {
                let (mut lo, mut k) = (c, 0);
                while lo != l && k < 20 {
                    k += 1;
                    lo = c.mix(CONTRAST.text, f64::from(k) / 20.0);
                }
                let before = c.mix(CONTRAST.text, f64::from(k - 1) / 20.0);
                assert!(contrast::ratio(before, white) < 7.0, "{role}");
            }
        }
        // A translucent label counts as what it looks like on the background.
        let faint = Rgba::rgb(0, 0, 0).with_alpha(40);
        assert!(contrast::ratio(contrast::over(CONTRAST.legible(faint, white), white), white) >= 7.0);
    }

    #[test]
    fn adapt_scales_widths_and_radii_and_keeps_geometry() {
        use crate::display::{Align, Marker};
        use glam::DVec3;
        let mut list = DisplayList::new();
        list.segment(DVec3::ZERO, DVec3::X, 2.0, CONTRAST.x);
        list.point(DVec3::Y, 4.0, CONTRAST.q, Marker::Disc);
        list.label(DVec3::Z, "q", 15.0, CONTRAST.q, [1.0, 2.0], Align::Left);
        let before = list.clone();
        CONTRAST.adapt(&mut list, CONTRAST.background);
        assert_eq!(list.segments[0].width, 3.5);
        assert_eq!(list.points[0].radius, 6.0);
        assert_eq!((list.segments[0].a, list.points[0].p, list.labels[0].size), (before.segments[0].a, before.points[0].p, 15.0));
        assert!(contrast::ratio(list.labels[0].color, CONTRAST.background) >= 7.0);
        // Half of a faint line's transparency goes; an opaque one stays as it is.
        assert_eq!(CONTRAST.opaque(CONTRAST.q.with_alpha(55)), CONTRAST.q.with_alpha(155));
        assert_eq!(CONTRAST.opaque(CONTRAST.q), CONTRAST.q);
        assert_eq!(LIGHT.opaque(LIGHT.q.with_alpha(55)), LIGHT.q.with_alpha(55));
        let mut light = before.clone();
        LIGHT.adapt(&mut light, LIGHT.background);
        assert_eq!(light, before);
    }
}
