//! Marking: a student's answer against the right one and against what each mistake of its kind
//! would have given.
//!
//! Every answer form is a rotation (a quaternion, Euler angles in the exercise's order, a
//! matrix), so one distance serves all: the angle of the rotation from the student's to the
//! right one, in degrees (`quat::angle_between`: q and −q are 0° apart). Where the sign
//! matters (a product is one quaternion, not a rotation), the distance is the same formula
//! without choosing the nearer of ±q: −q is 360° away, and is the `negated` mistake.
//!
//! The order of the questions: is it right (within the tolerance, and a unit quaternion or a
//! rotation matrix)? Is it −q where −q is right as well (`negated`, still right)? Else which
//! mistake's answer is it, the first in the kind's order? Else how far is it, and about which
//! axis? A quaternion more than [`UNIT_SLACK`] from unit length is wrong (`not_unit`) even
//! when it points the right way, and a matrix that is not a rotation (`not_rotation`).
//!
//! A point (`ndc=`) is no rotation: its distance is the Euclidean one in NDC, and the same
//! questions are asked of it but the sign's and the unit length's.

use glam::{DMat3, DQuat, DVec3};

use super::answer::{Answer, Form};
use super::{Givens, Kind, Posed};
use crate::euler::{Euler, EulerOrder};
use crate::json::Json;
use crate::quat;
use crate::state::{Problem, StateError};

/// The default tolerance, degrees: an answer typed to 3 decimals is within it (a quaternion's
/// components each within 0.0005 are at most 0.12° from the rotation; a matrix's entries, 0.06°),
/// and the mistakes of the kinds are 15° or more from the right answer for almost every seed.
pub const DEFAULT_TOLERANCE_DEG: f64 = 0.25;

/// The default tolerance of a point in NDC (an absolute distance): each coordinate typed to 3
/// decimals is at most √3 · 0.0005 ≈ 0.0009 away; the NDC cube is 2 wide.
pub const DEFAULT_TOLERANCE_NDC: f64 = 0.002;

/// How far from 1 a quaternion's length may be, or a matrix from orthonormal (each entry of
/// MᵀM − I), before it is not a rotation.
pub const UNIT_SLACK: f64 = 0.01;

/// The mark of one answer.
#[derive(Clone, Debug, PartialEq)]
pub struct Verdict {
    pub correct: bool,
    /// Degrees from the right answer (360° away at most, for −q where the sign matters); for a
    /// point, its distance from the right one in NDC.
    pub error: f64,
    pub tolerance: f64,
    /// `None` for a right answer, `negated` for −q, a mistake's name, or `None` for a wrong
    /// answer that matches no known mistake (the message says how far it is).
    pub diagnosis: Option<&'static str>,
    pub message: String,
    /// The message without the sentence that gives the right answer away (a mistake's verdict
    /// names it): what the page says while the answer is not to be shown. Not in the JSON.
    pub message_without_answer: String,
}

/// Where a mistake's verdict gives the right answer: the page leaves out from here to the
/// sentence's end while the answer is not to be shown.
const REVEAL: &str = " The right answer is ";

impl Verdict {
    /// A verdict whose `message` is `message` then `note` (a sentence about the givens).
    fn new(correct: bool, error: f64, tolerance: f64, diagnosis: Option<&'static str>, message: &str, note: &str) -> Verdict {
        let without = match message.find(REVEAL) {
            Some(i) => &message[..i],
            None => message,
        };
        Verdict { correct, error, tolerance, diagnosis, message: format!("{message}{note}"), message_without_answer: format!("{without}{note}") }
    }

    /// `{"correct", "error", "tolerance", "diagnosis", "message"}`.
    #[must_use]
    pub fn to_json(&self) -> Json {
        Json::obj([
            ("correct", Json::Bool(self.correct)),
            ("error", Json::Num(self.error)),
            ("tolerance", Json::Num(self.tolerance)),
            ("diagnosis", self.diagnosis.map_or(Json::Null, |d| Json::Str(d.to_owned()))),
            ("message", Json::Str(self.message.clone())),
        ])
    }
}

/// The rotation an answer stands for, and how far its numbers are from being one (|q| − 1 for a
/// quaternion, the largest entry of MᵀM − I, or the determinant's distance from 1, for a
/// matrix; 0 for Euler angles). `None` for the zero quaternion and matrices with no rotation
/// near them.
pub(crate) fn rotation(answer: &Answer, g: &Givens) -> Option<(DQuat, f64)> {
    match *answer {
        Answer::Quat(c) => {
            let q = quat::from_wxyz(c);
            Some((quat::normalize(q)?, quat::length(q) - 1.0))
        }
        Answer::Euler(deg) => Some((euler_rotation(deg, g.order.unwrap_or_default(), g.extrinsic == Some(true)), 0.0)),
        Answer::Matrix(m) => {
            let m = DMat3::from_cols_array(&m).transpose(); // row by row, glam is column-major
            let off = (m.transpose() * m - DMat3::IDENTITY).to_cols_array().iter().fold(0.0f64, |a, x| a.max(x.abs()));
            let det = m.determinant();
            // A NaN determinant (a NaN entry) is no rotation either.
            if det.is_nan() || det <= 0.0 || !off.is_finite() {
                return None;
            }
            // The nearest rotation's quaternion (glam reads an orthonormal matrix; for a
            // nearly orthonormal one, its result normalized is within the slack of it).
            let q = quat::normalize(DQuat::from_mat3(&m))?;
            Some((q, off.max((det - 1.0).abs())))
        }
        Answer::Ndc(_) => None,
    }
}

/// The point an answer stands for (`ndc=`).
fn point(answer: &Answer) -> Option<DVec3> {
    if let Answer::Ndc(c) = *answer { Some(DVec3::from_array(c)) } else { None }
}

/// The rotation of Euler angles (degrees) about the axes of `order`: intrinsic (each about the
/// axes turned by the ones before, `R = R₁ R₂ R₃`), or extrinsic (each about the fixed world
/// axes, the first applied first: `R = R₃ R₂ R₁`).
#[must_use]
pub fn euler_rotation(deg: [f64; 3], order: EulerOrder, extrinsic: bool) -> DQuat {
    let angles = deg.map(f64::to_radians);
    if extrinsic { Euler { order: order.reversed(), angles: [angles[2], angles[1], angles[0]] }.to_quat() } else { Euler { order, angles }.to_quat() }
}

/// Degrees between two unit quaternions as rotations (−q is 0° from q).
fn rotation_deg(a: DQuat, b: DQuat) -> f64 {
    quat::angle_between(a, b).to_degrees()
}

/// Degrees between two unit quaternions as points of S³ doubled (−q is 360° from q): the
/// rotation angle when they are on the same side, more when not.
fn signed_deg(a: DQuat, b: DQuat) -> f64 {
    (4.0 * quat::length(a - b).atan2(quat::length(a + b))).to_degrees()
}

/// Marks `answer` to the exercise `posed`; an answer of another form than the kind's is an
/// error naming it (the student's answer is kept: nothing is lost).
pub fn check(posed: &Posed, answer: &Answer) -> Result<Verdict, StateError> {
    let (kind, g, tol) = (posed.kind, &posed.givens, posed.tolerance);
    if answer.form() != kind.form() {
        let field = answer.to_string().split('=').next().unwrap_or("").to_owned();
        return Err(StateError::new("answer", Problem::UnknownValue { value: field, allowed: vec![kind.form().syntax()] }));
    }
    if answer.form() == Form::Ndc {
        return Ok(check_point(posed, answer));
    }
    let right = kind.answer(g);
    let (r, _) = rotation(&right, g).unwrap_or((DQuat::IDENTITY, 0.0));
    let note = kind.note(g).map(|n| format!(" {n}")).unwrap_or_default();
    let Some((s, off)) = rotation(answer, g) else {
        let what = if answer.form() == Form::Matrix { "is not a rotation matrix (its determinant is not positive)" } else { "is zero" };
        let diagnosis = if answer.form() == Form::Matrix { "not_rotation" } else { "not_unit" };
        return Ok(Verdict::new(false, 180.0, tol, Some(diagnosis), &format!("Your answer {what}: it is no rotation."), &note));
    };
    let error = if kind.sign_free() { rotation_deg(s, r) } else { signed_deg(s, r) };
    let unit = off.abs() <= UNIT_SLACK;
    let verdict = |correct, diagnosis, message: String| Verdict::new(correct, error, tol, diagnosis, &message, &note);

    if unit && error <= tol {
        let negated = answer.form() == Form::Quat && quat::dot(s, r) < 0.0;
        return Ok(if negated {
            verdict(
                true,
                Some("negated"),
                "Right: yours is −q, the same rotation as q (every rotation is two opposite points of the hypersphere).".to_owned(),
            )
        } else {
            verdict(true, None, "Right.".to_owned())
        });
    }
    if unit && !kind.sign_free() && rotation_deg(s, r) <= tol {
        return Ok(verdict(
            false,
            Some("negated"),
            "Yours is −(the answer): the same rotation, but the product asked for is one quaternion, and its sign matters here.".to_owned(),
        ));
    }
    for (mistake, wrong) in kind.mistakes(g) {
        let Some((m, _)) = rotation(&wrong, g) else { continue };
        if rotation_deg(m, r) <= tol {
            continue; // this mistake gives the right answer for these givens: not a mistake here
        }
        if rotation_deg(s, m) <= tol {
            return Ok(verdict(false, Some(mistake.name), format!("{}{REVEAL}{right}.", mistake.sentence)));
        }
    }
    if !unit {
        let what = if answer.form() == Form::Matrix { "it is not orthonormal" } else { "its length is not 1" };
        let diagnosis = if answer.form() == Form::Matrix { "not_rotation" } else { "not_unit" };
        let near = if rotation_deg(s, r) <= tol { "it points the right way, but " } else { "" };
        return Ok(verdict(
            false,
            Some(diagnosis),
            format!("Not a rotation: {near}{what} (off by {:.3}). A rotation's quaternion is unit: normalize it.", off.abs()),
        ));
    }
    let d = quat::hamilton(r, quat::conjugate(s));
    let (axis, _) = quat::to_axis_angle(if d.w < 0.0 { -d } else { d });
    Ok(verdict(
        false,
        None,
        format!("Not yet: yours is {:.1}° from the right rotation (it turns about ({}) to reach it).", rotation_deg(s, r), axis_text(axis)),
    ))
}

/// [`check`] of a point: right within the tolerance, else the first mistake whose point it is,
/// else how far, and where the coordinates differ.
fn check_point(posed: &Posed, answer: &Answer) -> Verdict {
    let (kind, g, tol) = (posed.kind, &posed.givens, posed.tolerance);
    let right = kind.answer(g);
    let (r, s) = (point(&right).unwrap_or_default(), point(answer).unwrap_or_default());
    let error = s.distance(r);
    let verdict = |correct, diagnosis, message: String| Verdict::new(correct, error, tol, diagnosis, &message, "");
    if error <= tol {
        return verdict(true, None, "Right.".to_owned());
    }
    for (mistake, wrong) in kind.mistakes(g) {
        let Some(m) = point(&wrong) else { continue };
        if m.distance(r) > tol && s.distance(m) <= tol {
            return verdict(false, Some(mistake.name), format!("{}{REVEAL}{right}.", mistake.sentence));
        }
    }
    let off: Vec<&str> = ["x", "y", "z"].into_iter().zip((s - r).to_array()).filter(|(_, d)| d.abs() > tol / 3f64.sqrt()).map(|(n, _)| n).collect();
    verdict(
        false,
        None,
        format!(
            "Not yet: yours is {error:.3} from the right point in NDC (its {} differ{}).",
            off.join(" and "),
            if off.len() == 1 { "s" } else { "" }
        ),
    )
}

fn axis_text(a: DVec3) -> String {
    a.to_array().iter().map(|x| format!("{:.2}", x + 0.0)).collect::<Vec<_>>().join(", ")
}

/// Whether `kind`'s right answer and the answer of its mistake `name` are the same rotation for
/// these givens (then that mistake cannot be told apart: the tests count such seeds).
#[must_use]
pub fn indistinct(kind: &dyn Kind, g: &Givens, name: &str, tol: f64) -> bool {
    if kind.form() == Form::Ndc {
        let r = point(&kind.answer(g));
        return kind.mistakes(g).iter().any(|(m, a)| m.name == name && point(a).zip(r).is_some_and(|(a, r)| a.distance(r) <= tol));
    }
    let right = rotation(&kind.answer(g), g).map(|(q, _)| q);
    kind.mistakes(g).iter().filter(|(m, _)| m.name == name).any(|(_, a)| match (right, rotation(a, g)) {
        (Some(r), Some((m, _))) => rotation_deg(m, r) <= tol,
        _ => false,
    })
}
