//! "Which convention is this?": the four numbers of a quaternion and the nine of a rotation
//! matrix that one's code printed, and the systems in which the two agree.
//!
//! A pair tells apart only how a system writes and reads a quaternion: the order of its
//! components (w first or last) and whether its matrix of a quaternion is Hamilton's or the
//! transpose (JPL's product, MATLAB's frame rotation, a matrix that multiplies row vectors, as
//! Unreal's FMatrix prints). The world's axes and handedness, the camera's axes and which way
//! the stored transform goes change the quaternion and the matrix together, so no pair can
//! tell them apart: the answer says so.

use glam::{DMat3, DQuat};

use super::{QuatOrder, Reading, SYSTEMS, Vectors};
use crate::quat;

/// How far a printed matrix may be from the quaternion's, entry by entry: what six printed
/// decimals keep, with room for a library's single precision (Unity, mathutils).
pub const TOLERANCE: f64 = 1e-4;

/// What the differences a pair cannot show are, in words.
pub const CANNOT_TELL: &str =
    "the world's axes and handedness, the camera's axes and which way the transform goes: they change the quaternion and the matrix together";

/// The answer.
#[derive(Clone, Debug, PartialEq)]
pub enum Identified {
    /// The systems in which the matrix is the quaternion's (their names, in the table's order),
    /// and the reading that made it so.
    Agree { systems: Vec<&'static str>, order: QuatOrder, transposed: bool },
    /// In none of them; why, in a sentence.
    None(String),
}

/// Whether a system's own matrix of a quaternion is Hamilton's transposed: its reading says so
/// (JPL, MATLAB's frame), or its matrices multiply row vectors (Unreal's FMatrix, PyTorch3D's
/// R), which store the transpose of the column form.
fn prints_transposed(s: &super::System) -> bool {
    (s.reading == Reading::Transposed) != (s.vectors == Vectors::Row)
}

/// The systems in which `q` (as printed, four numbers) and `m` (rows) are one rotation.
#[must_use]
pub fn identify(q: [f64; 4], m: [[f64; 3]; 3]) -> Identified {
    let m = super::from_rows(m);
    if !(q.iter().all(|v| v.is_finite()) && m.to_cols_array().iter().all(|v| v.is_finite())) {
        return Identified::None("the numbers are not all finite".to_owned());
    }
    let length = q.iter().map(|v| v * v).sum::<f64>().sqrt();
    if (length - 1.0).abs() > 1e-3 {
        return Identified::None(format!("the quaternion is not unit (|q| = {length:.6}): no system's rotation"));
    }
    let off_rotation = (m * m.transpose() - DMat3::IDENTITY).to_cols_array().iter().fold(0.0f64, |a, v| a.max(v.abs()));
    if off_rotation > 1e3 * TOLERANCE || (m.determinant() - 1.0).abs() > 1e3 * TOLERANCE {
        return Identified::None(format!("the matrix is not a rotation (det {:.6}, M Mᵀ off I by {off_rotation:.2e})", m.determinant()));
    }
    let [a, b, c, d] = q;
    let mut nearest = f64::INFINITY;
    for order in [QuatOrder::Wxyz, QuatOrder::Xyzw] {
        let read = match order {
            QuatOrder::Wxyz => DQuat::from_xyzw(b, c, d, a),
            QuatOrder::Xyzw => DQuat::from_xyzw(a, b, c, d),
        };
        let r = quat::to_matrix(read.normalize());
        for transposed in [false, true] {
            let want = if transposed { r.transpose() } else { r };
            let off = (want - m).to_cols_array().iter().fold(0.0f64, |acc, v| acc.max(v.abs()));
            nearest = nearest.min(off);
            if off <= TOLERANCE {
                let systems = SYSTEMS.iter().filter(|s| s.quat_order == order && prints_transposed(s) == transposed).map(|s| s.name).collect();
                return Identified::Agree { systems, order, transposed };
            }
        }
    }
    Identified::None(format!(
        "the matrix is a rotation, but not this quaternion's in either order, as Hamilton's matrix or its transpose (nearest off by {nearest:.2e})"
    ))
}

impl Identified {
    /// The CLI's object: `{"agree": [names], "quat_order", "transposed", "cannot_tell"}` or
    /// `{"agree": [], "none": reason}`.
    #[must_use]
    pub fn to_json(&self) -> crate::json::Json {
        use crate::json::Json;
        match self {
            Identified::Agree { systems, order, transposed } => Json::obj([
                ("agree", Json::strs(systems.iter().map(|s| (*s).to_owned()))),
                ("quat_order", Json::Str(order.name().to_owned())),
                ("transposed", Json::Bool(*transposed)),
                ("cannot_tell", Json::Str(CANNOT_TELL.to_owned())),
            ]),
            Identified::None(why) => Json::obj([("agree", Json::Arr(Vec::new())), ("none", Json::Str(why.clone()))]),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::conventions::{entry, find};
    use crate::state::State;

    #[test]
    fn each_system_s_own_pair_is_found_among_the_systems_that_write_and_read_as_it_does() {
        let state = State::parse("q=0.9,0.1,0.3,-0.2&target=1,2,3").unwrap().state;
        for s in SYSTEMS {
            let e = entry(s, &state);
            // The matrix that system's own API gives for its quaternion.
            let m = if prints_transposed(s) == (s.reading == Reading::Transposed) { e.matrix } else { e.matrix.transpose() };
            let q = s.quat_order.components(e.quat);
            match identify(q, super::super::rows(m)) {
                Identified::Agree { systems, .. } => assert!(systems.contains(&s.name), "{}: {systems:?}", s.name),
                other => panic!("{}: {other:?}", s.name),
            }
        }
    }

    #[test]
    fn scalar_first_and_scalar_last_are_told_apart_and_the_rest_is_said_to_be_unknowable() {
        let q = DQuat::from_xyzw(0.1, 0.3, -0.2, 0.9).normalize();
        let m = super::super::rows(quat::to_matrix(q));
        let Identified::Agree { systems, order, transposed } = identify([q.x, q.y, q.z, q.w], m) else { panic!() };
        assert_eq!((order, transposed), (QuatOrder::Xyzw, false));
        assert!(
            systems.contains(&"scipy") && systems.contains(&"glam") && !systems.contains(&"transforms3d") && !systems.contains(&"jpl"),
            "{systems:?}"
        );
        let Identified::Agree { systems, .. } = identify([q.w, q.x, q.y, q.z], m) else { panic!() };
        assert!(systems.contains(&"transforms3d") && systems.contains(&"mathutils") && !systems.contains(&"scipy"), "{systems:?}");
        // The transpose, scalar last: JPL (and Unreal's printed FMatrix).
        let mt = super::super::rows(quat::to_matrix(q).transpose());
        let Identified::Agree { systems, .. } = identify([q.x, q.y, q.z, q.w], mt) else { panic!() };
        assert!(systems.contains(&"jpl") && systems.contains(&"unreal"), "{systems:?}");
        assert!(find("jpl").is_some());
    }

    #[test]
    fn none_is_said_with_the_reason() {
        let q = [0.9, 0.1, 0.3, -0.2].map(|v: f64| v / 0.974_679_434_480_896_4);
        let Identified::None(why) = identify(q, [[1.0, 0.0, 0.0], [0.0, 2.0, 0.0], [0.0, 0.0, 1.0]]) else { panic!() };
        assert!(why.contains("not a rotation"), "{why}");
        let Identified::None(why) = identify(q, [[0.0, -1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0]]) else { panic!() };
        assert!(why.contains("not this quaternion's"), "{why}");
        let Identified::None(why) = identify([1.0, 1.0, 0.0, 0.0], [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]) else { panic!() };
        assert!(why.contains("not unit"), "{why}");
        assert!(matches!(identify([f64::NAN, 0.0, 0.0, 1.0], [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]), Identified::None(_)));
    }
}
