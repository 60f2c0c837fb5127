//! Numbers as the UI shows them (captions, panels): rounded to a fixed number of decimals,
//! trailing zeros dropped, a true minus sign, and never "-0". The state format keeps every
//! digit (`exact::format`); this is only for reading.

use glam::{DQuat, DVec3};

use crate::quat;

/// `x` rounded to `decimals` places: `0.70710678` → `0.7071`, `1.0` → `1`, `-0.00001` → `0`.
#[must_use]
pub fn fixed(x: f64, decimals: usize) -> String {
    if !x.is_finite() {
        return if x.is_nan() {
            "NaN".to_owned()
        } else if x > 0.0 {
            "∞".to_owned()
        } else {
            "−∞".to_owned()
        };
    }
    fixed_ascii(x, decimals).replace('-', "−")
}

/// A finite `x` rounded to `decimals` places as [`fixed`] shows it, with an ASCII hyphen for
/// the minus (what SVG's number syntax takes, `svg::xml`): `-0.00001` → `0`, `-1.50` → `-1.5`.
#[must_use]
pub fn fixed_ascii(x: f64, decimals: usize) -> String {
    let mut s = format!("{x:.decimals$}");
    if s.contains('.') {
        s.truncate(s.trim_end_matches('0').trim_end_matches('.').len());
    }
    if s == "-0" { "0".to_owned() } else { s }
}

/// `[w, x, y, z]` to 4 decimals.
#[must_use]
pub fn quaternion(q: DQuat) -> String {
    list(&quat::to_wxyz(q), 4)
}

/// `(x, y, z)` to `decimals` places.
#[must_use]
pub fn vector(v: DVec3, decimals: usize) -> String {
    format!("({})", v.to_array().iter().map(|x| fixed(*x, decimals)).collect::<Vec<_>>().join(", "))
}

/// `[a, b, ...]` to `decimals` places.
#[must_use]
pub fn list(xs: &[f64], decimals: usize) -> String {
    format!("[{}]", xs.iter().map(|x| fixed(*x, decimals)).collect::<Vec<_>>().join(", "))
}

/// Degrees with one decimal and the degree sign.
#[must_use]
pub fn degrees(rad: f64) -> String {
    format!("{}°", fixed(rad.to_degrees(), 1))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn examples() {
        assert_eq!(fixed(std::f64::consts::FRAC_1_SQRT_2, 4), "0.7071");
        assert_eq!(fixed(1.0, 4), "1");
        assert_eq!(fixed(-0.00001, 4), "0");
        assert_eq!(fixed(-0.5, 4), "−0.5");
        assert_eq!(fixed(f64::NAN, 2), "NaN");
        assert_eq!(fixed(12.0, 0), "12");
        assert_eq!(fixed_ascii(-1.50, 2), "-1.5");
        assert_eq!(fixed_ascii(-0.001, 2), "0");
        assert_eq!(fixed_ascii(100.0, 2), "100", "only the decimals' zeros go");
        assert_eq!(quaternion(DQuat::IDENTITY), "[1, 0, 0, 0]");
        assert_eq!(degrees(std::f64::consts::FRAC_PI_2), "90°");
    }
}
