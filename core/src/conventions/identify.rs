//! "Which convention is this?": a quaternion one's code printed and, beside it, the matrix, the
//! Euler angles or the line of COLMAP's `images.txt` it printed, and the systems in which the two
//! agree.
//!
//! A quaternion and a matrix tell apart only how a system writes and reads a quaternion: the
//! order of its components (w first or last) and whether its matrix of a quaternion is
//! Hamilton's or the transpose (JPL's product, MATLAB's frame rotation, a matrix that multiplies
//! row vectors, as Unreal's FMatrix prints). The world's axes and handedness, the camera's axes
//! and which way the stored transform goes change the quaternion and the matrix together, so no
//! such pair can tell them apart: the answer says so. Euler angles tell apart the system's
//! sequence too (and whether they are degrees or radians); a COLMAP line is a camera, so beside
//! a quaternion it tells which systems' reading of that quaternion is the same camera.

use glam::{DMat3, DQuat};

use super::read::{self, ReadError};
use super::{QuatOrder, Reading, SYSTEMS, Vectors, find};
use crate::quat;

/// How far a printed matrix may be from the quaternion's, entry by entry: what six printed
/// decimals keep, with room for a library's single precision (Unity, mathutils).
pub const TOLERANCE: f64 = 1e-4;

/// How far apart two printed rotations may be, radians: a printed angle's last decimal
/// (0.01°, 1.7e-4 rad) on each of three angles.
pub const ANGLE_TOLERANCE: f64 = 3e-4;

/// What the differences a pair cannot show are, in words.
pub const CANNOT_TELL: &str =
    "the world's axes and handedness, the camera's axes and which way the transform goes: they change the quaternion and the matrix together";

/// What a quaternion beside Euler angles cannot show.
pub const CANNOT_TELL_EULER: &str =
    "the world's axes and handedness, the camera's axes and which way the transform goes: they change the quaternion and the angles together";

/// What a quaternion beside a COLMAP line cannot show.
pub const CANNOT_TELL_COLMAP: &str = "where the camera is (a quaternion has no translation), and COLMAP's world, which is taken to be the lecture's (glTF's): a reconstruction's world is its own";

/// The systems that agree with what was pasted, and what the pair told.
#[derive(Clone, Debug, PartialEq)]
pub struct Agreement {
    /// Their names, in the table's order.
    pub systems: Vec<&'static str>,
    /// The order the quaternion was read in, when every one of them reads it so.
    pub order: Option<QuatOrder>,
    /// Beside a matrix: whether it is Hamilton's matrix transposed.
    pub transposed: Option<bool>,
    /// Beside Euler angles: whether they were `degrees` or `radians`.
    pub unit: Option<&'static str>,
    /// What the pair cannot tell apart.
    pub cannot_tell: &'static str,
}

/// The answer.
#[derive(Clone, Debug, PartialEq)]
pub enum Identified {
    Agree(Agreement),
    /// In none of them; why, in a sentence.
    None(String),
}

/// Whether a system's own matrix of a quaternion is Hamilton's transposed: its reading says so
/// (JPL, MATLAB's frame), or its matrices multiply row vectors (Unreal's FMatrix, PyTorch3D's
/// R), which store the transpose of the column form.
fn prints_transposed(s: &super::System) -> bool {
    (s.reading == Reading::Transposed) != (s.vectors == Vectors::Row)
}

/// Why `q` (as printed) is no system's quaternion, if it is not.
fn not_a_quaternion(q: [f64; 4]) -> Option<String> {
    if !q.iter().all(|v| v.is_finite()) {
        return Some("the numbers are not all finite".to_owned());
    }
    let length = q.iter().map(|v| v * v).sum::<f64>().sqrt();
    ((length - 1.0).abs() > 1e-3).then(|| format!("the quaternion is not unit (|q| = {length:.6}): no system's rotation"))
}

/// The systems in which `q` (as printed, four numbers) and `m` (rows) are one rotation.
#[must_use]
pub fn identify(q: [f64; 4], m: [[f64; 3]; 3]) -> Identified {
    let m = super::from_rows(m);
    if let Some(why) = not_a_quaternion(q) {
        return Identified::None(why);
    }
    if !m.to_cols_array().iter().all(|v| v.is_finite()) {
        return Identified::None("the numbers are not all finite".to_owned());
    }
    let off_rotation = (m * m.transpose() - DMat3::IDENTITY).to_cols_array().iter().fold(0.0f64, |a, v| a.max(v.abs()));
    if off_rotation > 1e3 * TOLERANCE || (m.determinant() - 1.0).abs() > 1e3 * TOLERANCE {
        return Identified::None(format!("the matrix is not a rotation (det {:.6}, M Mᵀ off I by {off_rotation:.2e})", m.determinant()));
    }
    let mut nearest = f64::INFINITY;
    for order in [QuatOrder::Wxyz, QuatOrder::Xyzw] {
        let r = quat::to_matrix(order.quat(q).normalize());
        for transposed in [false, true] {
            let want = if transposed { r.transpose() } else { r };
            let off = (want - m).to_cols_array().iter().fold(0.0f64, |acc, v| acc.max(v.abs()));
            nearest = nearest.min(off);
            if off <= TOLERANCE {
                let systems = SYSTEMS.iter().filter(|s| s.quat_order == order && prints_transposed(s) == transposed).map(|s| s.name).collect();
                return Identified::Agree(Agreement {
                    systems,
                    order: Some(order),
                    transposed: Some(transposed),
                    unit: None,
                    cannot_tell: CANNOT_TELL,
                });
            }
        }
    }
    Identified::None(format!(
        "the matrix is a rotation, but not this quaternion's in either order, as Hamilton's matrix or its transpose (nearest off by {nearest:.2e})"
    ))
}

/// The systems whose quaternion `q` (as printed) has the Euler angles `angles` (as printed, in
/// the order the system names them) in its default sequence: degrees, or else radians.
#[must_use]
pub fn identify_euler(q: [f64; 4], angles: [f64; 3]) -> Identified {
    if let Some(why) = not_a_quaternion(q) {
        return Identified::None(why);
    }
    if !angles.iter().all(|v| v.is_finite()) {
        return Identified::None("the angles are not all finite".to_owned());
    }
    for (unit, deg) in [("degrees", angles), ("radians", angles.map(f64::to_degrees))] {
        let agree: Vec<&'static super::System> = SYSTEMS
            .iter()
            .filter(|s| {
                let (Some(e), Ok(stored)) = (s.euler, read::printed(s, q)) else { return false };
                quat::angle_between(s.camera_to_world(stored), e.quat(deg)) <= ANGLE_TOLERANCE
            })
            .collect();
        if !agree.is_empty() {
            return Identified::Agree(Agreement {
                order: common_order(&agree),
                systems: agree.iter().map(|s| s.name).collect(),
                transposed: None,
                unit: Some(unit),
                cannot_tell: CANNOT_TELL_EULER,
            });
        }
    }
    let with: Vec<&str> = SYSTEMS.iter().filter(|s| s.euler.is_some()).map(|s| s.name).collect();
    Identified::None(format!(
        "these are not this quaternion's angles, in degrees or radians, in the default sequence of any system that has one ({})",
        with.join(", ")
    ))
}

/// The systems whose reading of `q` (as printed) is the camera of a COLMAP `images.txt` line
/// (its orientation: a quaternion has no position).
pub fn identify_colmap(q: [f64; 4], line: &str) -> Result<Identified, ReadError> {
    let (stored, _) = read::colmap_line(line)?;
    if let Some(why) = not_a_quaternion(q) {
        return Ok(Identified::None(why));
    }
    let Some(colmap) = find("colmap") else { return Ok(Identified::None("no colmap system".to_owned())) };
    let camera = read::lecture(colmap, colmap.camera_to_world(stored), DQuat::IDENTITY);
    let agree: Vec<&'static super::System> =
        SYSTEMS.iter().filter(|s| read::quaternion(s, q, camera).is_ok_and(|r| quat::angle_between(r, camera) <= ANGLE_TOLERANCE)).collect();
    if agree.is_empty() {
        return Ok(Identified::None("no system reads this quaternion as the line's camera, in either order".to_owned()));
    }
    Ok(Identified::Agree(Agreement {
        order: common_order(&agree),
        systems: agree.iter().map(|s| s.name).collect(),
        transposed: None,
        unit: None,
        cannot_tell: CANNOT_TELL_COLMAP,
    }))
}

/// The order every one of `systems` writes a quaternion in, if they share one.
fn common_order(systems: &[&super::System]) -> Option<QuatOrder> {
    let first = systems.first()?.quat_order;
    systems.iter().all(|s| s.quat_order == first).then_some(first)
}

/// What was pasted beside a quaternion, told by its shape: a line of COLMAP's `images.txt` (ten
/// words, the last a name), nine numbers (a matrix, row by row) or three (Euler angles).
pub fn pasted(q: &str, beside: &str) -> Result<Identified, ReadError> {
    let q = read::exactly::<4>(q, "the quaternion")?;
    let words: Vec<&str> = beside.split_whitespace().collect();
    if words.len() >= 10 && words[9].parse::<f64>().is_err() {
        return identify_colmap(q, beside);
    }
    let numbers = read::numbers(beside)?;
    match numbers.len() {
        9 => Ok(identify(q, [[numbers[0], numbers[1], numbers[2]], [numbers[3], numbers[4], numbers[5]], [numbers[6], numbers[7], numbers[8]]])),
        3 => Ok(identify_euler(q, [numbers[0], numbers[1], numbers[2]])),
        found => Err(ReadError::Count { what: "beside the quaternion (a matrix: 9, Euler angles: 3, or a COLMAP line)", wanted: 9, found }),
    }
}

/// The answer to what was pasted ([`pasted`]) in sentences, as the page's conventions view says
/// it: the systems, what the pair told, what it cannot tell; or why it could not be read.
#[must_use]
pub fn sentences(q: &str, beside: &str) -> Vec<String> {
    match pasted(q, beside) {
        Err(e) => vec![format!("{e}.")],
        Ok(Identified::None(why)) => vec![format!("None: {why}.")],
        Ok(Identified::Agree(a)) => {
            let mut lines = vec![format!("They agree in: {}.", a.systems.join(", "))];
            let mut told = Vec::new();
            if let Some(o) = a.order {
                told.push(format!("q is written {}", o.words()));
            }
            match a.transposed {
                Some(true) => told.push("the matrix is Hamilton's transposed".to_owned()),
                Some(false) => told.push("the matrix is Hamilton's".to_owned()),
                None => {}
            }
            if let Some(u) = a.unit {
                told.push(format!("the angles are {u}"));
            }
            if !told.is_empty() {
                lines.push(format!("The pair tells: {}.", told.join("; ")));
            }
            lines.push(format!("It cannot tell apart {}.", a.cannot_tell));
            lines
        }
    }
}

impl Identified {
    /// The CLI's object: `{"agree": [names], "quat_order", "transposed" (beside a matrix), "unit"
    /// (beside Euler angles), "cannot_tell"}` or `{"agree": [], "none": reason}`.
    #[must_use]
    pub fn to_json(&self) -> crate::json::Json {
        use crate::json::Json;
        match self {
            Identified::Agree(a) => {
                let mut fields = vec![
                    ("agree", Json::strs(a.systems.iter().map(|s| (*s).to_owned()))),
                    ("quat_order", a.order.map_or(Json::Null, |o| Json::Str(o.name().to_owned()))),
                ];
                if let Some(t) = a.transposed {
                    fields.push(("transposed", Json::Bool(t)));
                }
                if let Some(u) = a.unit {
                    fields.push(("unit", Json::Str(u.to_owned())));
                }
                fields.push(("cannot_tell", Json::Str(a.cannot_tell.to_owned())));
                Json::obj(fields)
            }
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
                Identified::Agree(Agreement { systems, .. }) => assert!(systems.contains(&s.name), "{}: {systems:?}", s.name),
                other => panic!("{}: {other:?}", s.name),
            }
        }
    }

    #[test]
    fn scalar_first_and_scalar_last_are_told_apart_and_the_rest_is_said_to_be_unknowable() {
        let q = DQuat::from_xyzw(0.1, 0.3, -0.2, 0.9).normalize();
        let m = super::super::rows(quat::to_matrix(q));
        let Identified::Agree(Agreement { systems, order, transposed, .. }) = identify([q.x, q.y, q.z, q.w], m) else { panic!() };
        assert_eq!((order, transposed), (Some(QuatOrder::Xyzw), Some(false)));
        assert!(
            systems.contains(&"scipy") && systems.contains(&"glam") && !systems.contains(&"transforms3d") && !systems.contains(&"jpl"),
            "{systems:?}"
        );
        let Identified::Agree(Agreement { systems, .. }) = identify([q.w, q.x, q.y, q.z], m) else { panic!() };
        assert!(systems.contains(&"transforms3d") && systems.contains(&"mathutils") && !systems.contains(&"scipy"), "{systems:?}");
        // The transpose, scalar last: JPL (and Unreal's printed FMatrix).
        let mt = super::super::rows(quat::to_matrix(q).transpose());
        let Identified::Agree(Agreement { systems, .. }) = identify([q.x, q.y, q.z, q.w], mt) else { panic!() };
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

    #[test]
    fn euler_angles_beside_a_quaternion_name_the_systems_of_that_sequence() {
        let state = State::parse("q=0.9,0.1,0.3,-0.2&target=1,2,3").unwrap().state;
        for s in SYSTEMS.iter().filter(|s| s.euler.is_some()) {
            let e = entry(s, &state);
            let (q, deg) = (s.quat_order.components(e.quat), e.euler.unwrap());
            let Identified::Agree(a) = identify_euler(q, deg) else { panic!("{}", s.name) };
            assert!(a.systems.contains(&s.name) && a.unit == Some("degrees"), "{}: {a:?}", s.name);
            // Every system listed has the same sequence and the same order of q.
            for other in &a.systems {
                let o = find(other).unwrap();
                assert_eq!(
                    (o.quat_order, o.euler.map(|e| (e.order, e.intrinsic, e.signs))),
                    (s.quat_order, s.euler.map(|e| (e.order, e.intrinsic, e.signs))),
                    "{} and {other}",
                    s.name
                );
            }
            let Identified::Agree(a) = identify_euler(q, deg.map(f64::to_radians)) else { panic!("{} in radians", s.name) };
            assert!(a.systems.contains(&s.name) && a.unit == Some("radians"));
        }
        // three.js (intrinsic XYZ) and transforms3d (fixed x, y, z) are told apart.
        let three = entry(find("threejs").unwrap(), &state);
        let Identified::Agree(a) = identify_euler(QuatOrder::Xyzw.components(three.quat), three.euler.unwrap()) else { panic!() };
        assert!(a.systems.contains(&"threejs") && !a.systems.contains(&"transforms3d") && !a.systems.contains(&"ros"), "{a:?}");
        let Identified::None(why) = identify_euler(QuatOrder::Xyzw.components(three.quat), [10.0, 20.0, 30.0]) else { panic!() };
        assert!(why.contains("not this quaternion's angles"), "{why}");
    }

    #[test]
    fn a_colmap_line_beside_a_quaternion_names_the_systems_that_read_it_as_that_camera() {
        let state = State::parse("q=0.9,0.1,0.3,-0.2&target=1,2,3").unwrap().state;
        let line = entry(find("colmap").unwrap(), &state).colmap_line();
        for name in ["opencv", "colmap", "opengl", "opengl_view", "nerf", "scipy", "glam", "transforms3d"] {
            let s = find(name).unwrap();
            let e = entry(s, &state);
            let Ok(Identified::Agree(a)) = identify_colmap(s.quat_order.components(e.quat), &line) else { panic!("{name}") };
            assert!(a.systems.contains(&name), "{name}: {a:?}");
        }
        // The lecture's q scalar last is scipy's, not transforms3d's.
        let q = state.orientation().normalize();
        let Ok(Identified::Agree(a)) = identify_colmap([q.x, q.y, q.z, q.w], &line) else { panic!() };
        assert!(a.systems.contains(&"scipy") && !a.systems.contains(&"transforms3d"), "{a:?}");
        let Ok(Identified::None(_)) = identify_colmap([1.0, 0.0, 0.0, 0.0], &line) else { panic!() };
        assert!(identify_colmap([1.0, 0.0, 0.0, 0.0], "1 2 3").is_err());
    }

    #[test]
    fn the_sentences_name_the_systems_and_what_the_pair_told() {
        let q = DQuat::from_xyzw(0.1, 0.3, -0.2, 0.9).normalize();
        let m = format!("{:?}", super::super::rows(quat::to_matrix(q)));
        let said = sentences(&format!("{:?}", [q.x, q.y, q.z, q.w]), &m);
        assert!(said[0].starts_with("They agree in: scipy, eigen, glam,"), "{said:?}");
        assert_eq!(said[1], "The pair tells: q is written x, y, z, w: the scalar last; the matrix is Hamilton's.");
        assert_eq!(said[2], format!("It cannot tell apart {CANNOT_TELL}."));
        assert_eq!(sentences("1 2", &m), ["the quaternion: 4 numbers wanted, 2 found."]);
        assert!(sentences("1 0 0 0", "1 2 3 4 5 6 7 8 9")[0].starts_with("None: the matrix is not a rotation"));
    }

    #[test]
    fn what_was_pasted_beside_the_quaternion_is_told_by_its_shape() {
        let state = State::parse("q=0.9,0.1,0.3,-0.2").unwrap().state;
        let scipy = entry(find("scipy").unwrap(), &state);
        let q = format!("{:?}", QuatOrder::Xyzw.components(scipy.quat));
        let m = format!("{:?}", super::super::rows(scipy.matrix));
        let Ok(Identified::Agree(a)) = pasted(&q, &m) else { panic!() };
        assert!(a.systems.contains(&"scipy") && a.transposed == Some(false));
        let three = entry(find("threejs").unwrap(), &state);
        let Ok(Identified::Agree(a)) = pasted(&q, &format!("{:?}", three.euler.unwrap())) else { panic!() };
        assert!(a.systems.contains(&"threejs") && a.unit.is_some());
        let line = entry(find("colmap").unwrap(), &state).colmap_line();
        let Ok(Identified::Agree(a)) = pasted(&q, &line) else { panic!() };
        assert_eq!(a.cannot_tell, CANNOT_TELL_COLMAP);
        assert!(pasted("1 0 0", &m).unwrap_err().to_string().contains("the quaternion: 4 numbers wanted, 3 found"));
        assert!(pasted(&q, "1 2").unwrap_err().to_string().contains("9 numbers wanted, 2 found"));
        let json = pasted(&q, &m).unwrap().to_json().to_text();
        assert!(json.contains("\"quat_order\":\"xyzw\"") && json.contains("\"transposed\":false") && !json.contains("\"unit\""), "{json}");
    }
}
