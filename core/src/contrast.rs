//! WCAG 2 contrast: how far apart two colours are in lightness, the measure a palette is
//! checked by (4.5:1 for text, 7:1 for the enhanced level; W3C, WCAG 2.2, "contrast ratio").

use crate::display::Rgba;

/// The relative luminance of an sRGB colour (its alpha ignored): the linearized channels
/// weighted by the eye's sensitivity, 0 for black, 1 for white.
#[must_use]
pub fn relative_luminance(c: Rgba) -> f64 {
    let linear = |v: u8| {
        let v = f64::from(v) / 255.0;
        if v <= 0.04045 { v / 12.92 } else { ((v + 0.055) / 1.055).powf(2.4) }
    };
    0.2126 * linear(c.r) + 0.7152 * linear(c.g) + 0.0722 * linear(c.b)
}

/// The contrast ratio of two opaque colours, from 1 (the same lightness) to 21 (black on
/// white); symmetric.
#[must_use]
pub fn ratio(a: Rgba, b: Rgba) -> f64 {
    let (la, lb) = (relative_luminance(a), relative_luminance(b));
    (la.max(lb) + 0.05) / (la.min(lb) + 0.05)
}

/// `c` drawn with its alpha over the opaque `under`: the colour the eye gets.
#[must_use]
pub fn over(c: Rgba, under: Rgba) -> Rgba {
    c.with_alpha(255).mix(under.with_alpha(255), 1.0 - f64::from(c.a) / 255.0)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_ratio_has_the_wcag_end_points_and_reference_values() {
        let (black, white) = (Rgba::rgb(0, 0, 0), Rgba::rgb(255, 255, 255));
        assert!((ratio(black, white) - 21.0).abs() < 1e-12);
        assert!((ratio(white, black) - 21.0).abs() < 1e-12);
        assert_eq!(ratio(white, white), 1.0);
        // #767676 on white is the lightest grey that passes 4.5:1 (4.54), #777777 fails (4.48).
        assert!(ratio(Rgba::rgb(0x76, 0x76, 0x76), white) > 4.5);
        assert!(ratio(Rgba::rgb(0x77, 0x77, 0x77), white) < 4.5);
        // Okabe–Ito blue on white: 5.19.
        assert!((ratio(Rgba::rgb(0x00, 0x72, 0xb2), white) - 5.19).abs() < 0.01);
    }

    #[test]
    fn over_composites_by_alpha() {
        let under = Rgba::rgb(200, 100, 0);
        assert_eq!(over(Rgba::rgb(0, 0, 0), under), Rgba::rgb(0, 0, 0));
        assert_eq!(over(Rgba::rgb(0, 0, 0).with_alpha(0), under), under);
        assert_eq!(over(Rgba::rgb(0, 0, 0).with_alpha(128), under), Rgba::rgb(100, 50, 0));
    }
}
