//! The ranges of the shared keys' numbers (a lesson's are in its folder, with its keys), named by
//! the keys' records (`Number::range`): the parser refuses
//! a value outside (naming the key and the range, like every other bad value), and the page's
//! controls never change a value they show (they only refuse edits outside their own, narrower,
//! ranges), so one state string means one picture in the page, the CLI and a golden.
//!
//! The ranges keep every number the views compute finite: an eye at `target + q (0, 0, dist)`
//! cannot overflow, a camera image of aspect 10⁻³⁰⁰ cannot become a 0-pixel texture, and the
//! projection's `cot(fov / 2)` stays a number.

/// A closed interval and the words the error message uses for it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Range {
    pub min: f64,
    pub max: f64,
    /// How the message says it, e.g. "must be in [0.01, 100]".
    pub text: &'static str,
}

impl Range {
    #[must_use]
    pub fn contains(&self, x: f64) -> bool {
        x >= self.min && x <= self.max
    }

    /// As a range for a control.
    #[must_use]
    pub fn inclusive(&self) -> std::ops::RangeInclusive<f64> {
        self.min..=self.max
    }
}

/// `[min, max]`, said as `text` in the errors.
#[must_use]
pub const fn closed(min: f64, max: f64, text: &'static str) -> Range {
    Range { min, max, text }
}

/// Vertical field of view, degrees (a hundredth of a degree is a telescope's; at 180° the
/// projection divides by zero).
pub const FOV: Range = closed(0.01, 179.99, "must be in [0.01, 179.99] degrees");
/// Width / height of the camera's image.
pub const ASPECT: Range = closed(0.01, 100.0, "must be in [0.01, 100]");
/// The near and far planes (and far must be greater than near).
pub const NEAR: Range = closed(1e-6, 1e6, "must be in [0.000001, 1000000]");
pub const FAR: Range = closed(1e-6, 1e9, "must be in [0.000001, 1000000000]");
/// The distance from the target (`dist`, and the polar model's radius).
pub const DIST: Range = closed(1e-6, 1e6, "must be in [0.000001, 1000000]");
pub const RADIUS: Range = closed(1e-6, 1e6, "radius must be in [0.000001, 1000000]");
/// Each coordinate of the target.
pub const TARGET: Range = closed(-1e6, 1e6, "each coordinate must be within ±1000000");
/// The polar model's elevation, degrees.
pub const ELEVATION: Range = closed(-90.0, 90.0, "elevation must be in [-90, 90] degrees");
/// The interpolation parameter and the Euler replay's s.
pub const UNIT: Range = closed(0.0, 1.0, "must be in [0, 1]");
/// Each coordinate of an arcball drag's points, in ball units.
pub const BALL: Range =
    closed(-crate::lessons::arcball::model::LIMIT, crate::lessons::arcball::model::LIMIT, "ball coordinates must be in [-100, 100]");
/// `scale=`: half size for a crowded laptop screen, four times for the back row.
pub const SCALE: Range = closed(0.5, 4.0, "must be in [0.5, 4]");

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_ends_are_where_the_words_say() {
        assert!(!FOV.contains(0.0) && !FOV.contains(179.99999999999997) && FOV.contains(179.99) && FOV.contains(0.01));
        assert!(ASPECT.contains(0.01) && ASPECT.contains(100.0) && !ASPECT.contains(1e300));
        assert!(DIST.contains(1e-6) && !DIST.contains(1e308));
        assert!(TARGET.contains(-1e6) && !TARGET.contains(1.7e308));
        assert!(!UNIT.contains(f64::NAN) && !FOV.contains(f64::NAN));
        assert!(!BALL.contains(100.5) && BALL.contains(-100.0));
        assert!(SCALE.contains(0.5) && SCALE.contains(4.0) && !SCALE.contains(0.25));
    }

    #[test]
    fn the_largest_state_has_a_finite_eye() {
        // The farthest eye: the target's corner plus the longest distance.
        let eye = glam::DVec3::splat(TARGET.max) + glam::DVec3::splat(DIST.max);
        assert!(eye.is_finite() && (eye * eye).is_finite());
    }
}
