//! Numbers as exact text: the shortest decimal that reads back to the same `f64` (the state
//! format and the JSON report write every number this way).

/// The shortest decimal that parses back to exactly `x` (Rust's float formatting guarantees
/// the round trip). Plain notation for everyday magnitudes, exponent notation outside
/// [1e-5, 1e16) so that no number prints as hundreds of digits. `-0` prints as `0`.
#[must_use]
pub fn format(x: f64) -> String {
    if x == 0.0 {
        return "0".to_owned();
    }
    let a = x.abs();
    if (1e-5..1e16).contains(&a) { format!("{x}") } else { format!("{x:e}") }
}

/// A finite number; `None` for anything else (including `inf` and `NaN`, which Rust's
/// parser would accept). Accepts what [`format`] writes and ordinary decimal input.
#[must_use]
pub fn parse(s: &str) -> Option<f64> {
    let s = s.trim();
    // Rust also parses "inf", "infinity" and "nan": only digits, signs, '.', 'e' are numbers here.
    if s.is_empty() || !s.bytes().all(|b| b.is_ascii_digit() || matches!(b, b'+' | b'-' | b'.' | b'e' | b'E')) {
        return None;
    }
    let x: f64 = s.parse().ok()?;
    x.is_finite().then_some(if x == 0.0 { 0.0 } else { x })
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    #[test]
    fn examples() {
        assert_eq!(format(1.0), "1");
        assert_eq!(format(-0.0), "0");
        assert_eq!(format(0.5), "0.5");
        assert_eq!(format(1e-7), "1e-7");
        assert_eq!(format(std::f64::consts::FRAC_1_SQRT_2), "0.7071067811865476");
        assert_eq!(format(1e300), "1e300");
        assert_eq!(parse("inf"), None);
        assert_eq!(parse("NaN"), None);
        assert_eq!(parse("1e999"), None);
        assert_eq!(parse(""), None);
        assert_eq!(parse(" 2.5 "), Some(2.5));
    }

    proptest! {
        #[test]
        fn round_trip(x in proptest::num::f64::NORMAL | proptest::num::f64::SUBNORMAL | proptest::num::f64::ZERO) {
            let back = parse(&format(x)).unwrap();
            prop_assert_eq!(back, x);
            prop_assert_eq!(format(back), format(x));
        }
    }
}
