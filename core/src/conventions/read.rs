//! A system's numbers read back into the lecture's: the quaternion or the Euler angles a
//! library printed, as the orientation of the lecture's camera (`conv=`'s typed fields, "Which
//! convention is this?"), and the numbers themselves out of what a library prints.
//!
//! The inverse of [`super::entry`]: a printed quaternion, in the system's order, is the one it
//! stores ([`super::System::stored`]); its camera-to-world rotation M gives the lecture's
//! R = Bᵀ·M·Cᵀ (B and C are orthogonal).

use glam::{DQuat, DVec3};

use super::{Kind, System};
use crate::quat;

/// Why a system's numbers could not be read.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum ReadError {
    /// Not the count of numbers wanted: what was wanted, what was found.
    Count { what: &'static str, wanted: usize, found: usize },
    /// A number that is not finite, or a text that is not a number where one must be.
    NotANumber(String),
    /// A quaternion of length zero.
    Zero,
    /// The system has no default Euler angles (scipy names its sequence each time).
    NoEuler(&'static str),
    /// Not a line of COLMAP's `images.txt`.
    NotColmap(String),
}

impl std::fmt::Display for ReadError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            ReadError::Count { what, wanted, found } => write!(f, "{what}: {wanted} numbers wanted, {found} found"),
            ReadError::NotANumber(text) => write!(f, "{text:?} is not a finite number"),
            ReadError::Zero => f.write_str("a zero quaternion has no orientation"),
            ReadError::NoEuler(name) => write!(f, "{name} has no default Euler angles (name the sequence in its own call)"),
            ReadError::NotColmap(why) => write!(f, "not a line of COLMAP's images.txt (IMAGE_ID QW QX QY QZ TX TY TZ CAMERA_ID NAME): {why}"),
        }
    }
}

/// The numbers in `text`, as a library prints them: brackets, commas, parentheses, labels
/// (`w=1.0`, `Quaternion((…))`, `array([…])`) and Unicode minus signs are read past; a run of
/// digits glued to a name (`float64`, `x1`) is part of the name, not a number.
pub fn numbers(text: &str) -> Result<Vec<f64>, ReadError> {
    let text = text.replace('\u{2212}', "-");
    let chars: Vec<char> = text.chars().collect();
    let mut found = Vec::new();
    let mut i = 0;
    while i < chars.len() {
        let c = chars[i];
        let starts = c.is_ascii_digit() || (matches!(c, '-' | '+' | '.') && chars.get(i + 1).is_some_and(|n| n.is_ascii_digit() || *n == '.'));
        let glued = i > 0 && (chars[i - 1].is_alphanumeric() || chars[i - 1] == '_');
        if !starts || glued {
            // Skip a whole word (so `float64`'s digits stay in it).
            let word = c.is_alphanumeric() || c == '_';
            i += 1;
            while word && i < chars.len() && (chars[i].is_alphanumeric() || chars[i] == '_') {
                i += 1;
            }
            continue;
        }
        let start = i;
        i += 1;
        while i < chars.len() {
            let d = chars[i];
            let exponent_sign = matches!(d, '-' | '+') && matches!(chars[i - 1], 'e' | 'E');
            if d.is_ascii_digit() || d == '.' || matches!(d, 'e' | 'E') || exponent_sign {
                i += 1;
            } else {
                break;
            }
        }
        let token: String = chars[start..i].iter().collect();
        match token.parse::<f64>() {
            Ok(v) if v.is_finite() => found.push(v),
            _ => return Err(ReadError::NotANumber(token)),
        }
    }
    Ok(found)
}

/// Exactly `N` numbers of `text` ([`numbers`]), named `what` in the error.
pub fn exactly<const N: usize>(text: &str, what: &'static str) -> Result<[f64; N], ReadError> {
    let found = numbers(text)?;
    <[f64; N]>::try_from(found.as_slice()).map_err(|_| ReadError::Count { what, wanted: N, found: found.len() })
}

/// The quaternion a system printed (`printed`, in its order), normalized, as a Hamilton
/// quaternion of the system's own numbers (not yet the lecture's).
pub fn printed(system: &System, printed: [f64; 4]) -> Result<DQuat, ReadError> {
    quat::normalize(system.quat_order.quat(printed)).ok_or(ReadError::Zero)
}

/// The lecture's orientation of the camera whose camera-to-world rotation in `system` has the
/// quaternion `m`: R = Bᵀ·M·Cᵀ. For a rotation system (M = B·R·Bᵀ) that is `(w, det B · Bᵀ v)`,
/// q's sign kept (q and −q are two states); for a camera system the sign of q is the one
/// nearer `near` (the camera does not jump to the far side of the hypersphere).
#[must_use]
pub fn lecture(system: &System, m: DQuat, near: DQuat) -> DQuat {
    let b = system.b();
    match system.kind {
        Kind::Rotation => {
            let v = b.determinant().signum() * (b.transpose() * DVec3::new(m.x, m.y, m.z));
            DQuat::from_xyzw(v.x, v.y, v.z, m.w)
        }
        Kind::Camera => {
            let r = b.transpose() * quat::to_matrix(m) * system.c().transpose();
            let q = DQuat::from_mat3(&r).normalize();
            if q.dot(near) < 0.0 { -q } else { q }
        }
    }
}

/// The lecture's orientation of a quaternion `system` printed (in its order).
pub fn quaternion(system: &System, components: [f64; 4], near: DQuat) -> Result<DQuat, ReadError> {
    let stored = printed(system, components)?;
    Ok(lecture(system, system.camera_to_world(stored), near))
}

/// The lecture's orientation of Euler angles (degrees, in the order `system` names them) of
/// its default convention.
pub fn euler(system: &System, deg: [f64; 3], near: DQuat) -> Result<DQuat, ReadError> {
    let e = system.euler.ok_or(ReadError::NoEuler(system.name))?;
    Ok(lecture(system, e.quat(deg), near))
}

/// A line of COLMAP's `images.txt`: `IMAGE_ID QW QX QY QZ TX TY TZ CAMERA_ID NAME`; its
/// quaternion (w, x, y, z: world-to-camera, Hamilton's, normalized) and translation.
pub fn colmap_line(line: &str) -> Result<(DQuat, DVec3), ReadError> {
    let words: Vec<&str> = line.split_whitespace().collect();
    if words.len() < 10 {
        return Err(ReadError::NotColmap(format!("{} words, 10 wanted", words.len())));
    }
    let mut v = [0.0; 9];
    for (slot, word) in v.iter_mut().zip(&words) {
        *slot = word.parse::<f64>().ok().filter(|x| x.is_finite()).ok_or_else(|| ReadError::NotANumber((*word).to_owned()))?;
    }
    let q = quat::normalize(DQuat::from_xyzw(v[2], v[3], v[4], v[1])).ok_or(ReadError::Zero)?;
    Ok((q, DVec3::new(v[5], v[6], v[7])))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::conventions::{SYSTEMS, entry, find};
    use crate::state::State;
    use crate::state::tests::arb_state;
    use proptest::prelude::*;

    /// Whether `a` and `b` are one orientation (q or −q).
    fn same(a: DQuat, b: DQuat) -> bool {
        quat::angle_between(a, b) < 1e-9
    }

    #[test]
    fn numbers_are_read_out_of_what_libraries_print() {
        let read = |t: &str| numbers(t).unwrap();
        assert_eq!(read("[0.1, -0.2, 0.3, 0.9]"), [0.1, -0.2, 0.3, 0.9]);
        assert_eq!(read("array([ 1.e-01, 2.5E+00]) dtype=float64"), [0.1, 2.5]);
        assert_eq!(read("<Quaternion (w=1.0000, x=0.0000, y=−0.5000, z=.25)>"), [1.0, 0.0, -0.5, 0.25]);
        assert_eq!(read("0.1\n0.2\n0.3\n0.9"), [0.1, 0.2, 0.3, 0.9]);
        assert_eq!(read("Quaternion((0.5, 0.5, 0.5, 0.5))"), [0.5; 4]);
        assert_eq!(read("x1 = 3"), [3.0]);
        assert!(read("no numbers").is_empty());
        assert_eq!(numbers("1e999"), Err(ReadError::NotANumber("1e999".into())));
        assert_eq!(exactly::<4>("1 2 3", "q"), Err(ReadError::Count { what: "q", wanted: 4, found: 3 }));
        assert_eq!(exactly::<3>("1, 2, 3", "angles"), Ok([1.0, 2.0, 3.0]));
    }

    #[test]
    fn what_a_system_prints_reads_back_to_the_state_s_orientation() {
        let state = State::parse("q=0.9,0.1,0.3,-0.2&target=1,2,3").unwrap().state;
        let q = state.orientation().normalize();
        for s in SYSTEMS {
            let e = entry(s, &state);
            let back = quaternion(s, s.quat_order.components(e.quat), q).unwrap();
            assert!(same(back, q), "{}: {back:?} for {q:?}", s.name);
            if let Some(deg) = e.euler {
                assert!(same(euler(s, deg, q).unwrap(), q), "{}: Euler {deg:?}", s.name);
            }
        }
        // A rotation system keeps q's sign; a camera's takes the one nearer the current q.
        let scipy = find("scipy").unwrap();
        let minus = -q;
        let printed = scipy.quat_order.components(entry(scipy, &State::parse("q=-0.9,-0.1,-0.3,0.2").unwrap().state).quat);
        assert!(quaternion(scipy, printed, q).unwrap().abs_diff_eq(minus, 1e-12));
        let opencv = find("opencv").unwrap();
        let e = entry(opencv, &state);
        assert!(quaternion(opencv, opencv.quat_order.components(e.quat), minus).unwrap().abs_diff_eq(minus, 1e-12));
    }

    #[test]
    fn a_bad_printed_value_is_refused_naming_it() {
        let scipy = find("scipy").unwrap();
        assert_eq!(quaternion(scipy, [0.0; 4], DQuat::IDENTITY), Err(ReadError::Zero));
        assert_eq!(euler(scipy, [0.0; 3], DQuat::IDENTITY), Err(ReadError::NoEuler("scipy")));
        assert!(euler(scipy, [0.0; 3], DQuat::IDENTITY).unwrap_err().to_string().contains("scipy has no default Euler angles"));
        assert!(matches!(colmap_line("1 1 0 0 0 0 0 0 1"), Err(ReadError::NotColmap(_))));
        assert_eq!(colmap_line("1 1 0 0 zero 0 0 0 1 a.png"), Err(ReadError::NotANumber("zero".into())));
        assert_eq!(colmap_line("1 0 0 0 0 0 0 0 1 a.png"), Err(ReadError::Zero));
    }

    #[test]
    fn colmap_s_own_line_reads_back() {
        let colmap = find("colmap").unwrap();
        let state = State::parse("q=0.9,0.1,0.3,-0.2&target=1,2,3").unwrap().state;
        let e = entry(colmap, &state);
        let (q, t) = colmap_line(&e.colmap_line()).unwrap();
        assert!(q.abs_diff_eq(e.quat, 1e-15) && t.abs_diff_eq(e.translation.unwrap(), 1e-15));
    }

    proptest! {
        /// Every system's printed quaternion and Euler angles read back to the state's
        /// orientation, finite and unit (Euler angles away from gimbal lock, where they lose one).
        #[test]
        fn every_system_reads_back(state in arb_state()) {
            let q = quat::normalize(state.orientation()).unwrap_or(DQuat::IDENTITY);
            for s in SYSTEMS {
                let e = entry(s, &state);
                let back = quaternion(s, s.quat_order.components(e.quat), q).unwrap();
                prop_assert!(back.is_finite() && (back.length() - 1.0).abs() < 1e-12);
                prop_assert!(quat::angle_between(back, q) < 1e-7, "{}", s.name);
                if let (Some(deg), Some(c)) = (e.euler, s.euler) {
                    let back = euler(s, deg, q).unwrap();
                    prop_assert!(back.is_finite());
                    // The middle angle at ±90° is gimbal lock: the angles still give the rotation.
                    prop_assert!(quat::angle_between(back, q) < 1e-6, "{} {:?} {:?}", s.name, deg, c.order);
                }
            }
        }
    }
}
