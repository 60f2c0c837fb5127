//! The quaternion algebra of the lecture, on two quaternions q1 and q2 kept as typed
//! (`lesson=algebra`): length, normalize, dot, conjugate, the Hamilton products q1 q2 and
//! q2 q1 with the lecture's four component formulas filled in with the numbers, their
//! difference 2 (0, v1 × v2), the i, j, k table with the slide's kj entry corrected, the
//! quaternion-to-matrix formula on q1 as typed and normalized, and q1 composed with the
//! camera's orientation in the world and in the local frame.
//!
//! The pair is not normalized on parse, unlike the state's `q`: the lesson is about length
//! and normalize, so the numbers stay as the student typed them. Only a zero (or nearly zero)
//! quaternion is refused, since it has no direction to normalize to, and components are
//! bounded so that no product or matrix entry overflows.

use glam::{DMat3, DQuat, DVec3};

use crate::numbers::fixed;
use crate::quat;

/// The largest magnitude a component of q1 or q2 may have: products then stay below 4·10⁶
/// and matrix entries below 4·10⁶ too, far from overflow, and still print readably.
pub const MAX_COMPONENT: f64 = 1000.0;
/// The shortest q1 or q2 accepted: below it normalizing divides by almost nothing (and
/// squared components underflow towards 0 far sooner than the f64 range suggests).
pub const MIN_LENGTH: f64 = 1e-6;

/// The two quaternions of the algebra lesson, as typed (not normalized).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Pair {
    pub q1: DQuat,
    pub q2: DQuat,
}

impl Default for Pair {
    /// `1 + i` and `1 + j`: 90° about X and 90° about Y, typed as a student would, with length
    /// √2 (so normalize and the matrix's need of a unit quaternion show at once). Their vector
    /// parts are orthogonal, so the products differ at once: q1 q2 = [1, 1, 1, 1],
    /// q2 q1 = [1, 1, 1, −1], and the difference is 2 (0, i × j) = [0, 0, 0, 2].
    fn default() -> Pair {
        Pair { q1: quat::from_wxyz([1.0, 1.0, 0.0, 0.0]), q2: quat::from_wxyz([1.0, 0.0, 1.0, 0.0]) }
    }
}

/// `q / |q|` for a quaternion that passed [`super::keys::check`] (its length is at least [`MIN_LENGTH`]).
#[must_use]
pub fn unit(q: DQuat) -> DQuat {
    quat::normalize(q).unwrap_or(DQuat::IDENTITY)
}

/// One term of a component formula: `sign · a[i] · b[j]`, indices in `[w, x, y, z]`.
type Term = (bool, usize, usize);

/// The lecture's four component formulas of `q3 = q1 * q2`, term by term in its order:
/// ```text
/// q3_w = w1w2 − x1x2 − y1y2 − z1z2
/// q3_x = w1x2 + x1w2 + y1z2 − z1y2
/// q3_y = w1y2 − x1z2 + y1w2 + z1x2
/// q3_z = w1z2 + x1y2 − y1x2 + z1w2
/// ```
const FORMULAS: [[Term; 4]; 4] = [
    [(true, 0, 0), (false, 1, 1), (false, 2, 2), (false, 3, 3)],
    [(true, 0, 1), (true, 1, 0), (true, 2, 3), (false, 3, 2)],
    [(true, 0, 2), (false, 1, 3), (true, 2, 0), (true, 3, 1)],
    [(true, 0, 3), (true, 1, 2), (false, 2, 1), (true, 3, 0)],
];
const LETTERS: [char; 4] = ['w', 'x', 'y', 'z'];

/// A product with its working: the value, and each component's formula with the numbers.
#[derive(Clone, Debug, PartialEq)]
pub struct Product {
    pub value: DQuat,
    /// `w = w1w2 − x1x2 − y1y2 − z1z2 = 0.7071·0.7071 − … = 0.5`, one line per component.
    pub lines: [String; 4],
}

/// `a * b` by the lecture's component formulas, evaluated term by term in the slide's order
/// (the same operations, in the same order, as [`quat::hamilton`], so the value is identical),
/// with the formulas written out: `na` and `nb` are the subscripts the formulas use ("1", "2").
#[must_use]
pub fn product(a: DQuat, b: DQuat, na: &str, nb: &str) -> Product {
    let (ca, cb) = (quat::to_wxyz(a), quat::to_wxyz(b));
    let mut value = [0.0; 4];
    let lines = std::array::from_fn(|k| {
        let mut acc = 0.0;
        let (mut symbols, mut numbers) = (String::new(), String::new());
        for (t, &(plus, i, j)) in FORMULAS[k].iter().enumerate() {
            let term = ca[i] * cb[j];
            acc = if t == 0 {
                term
            } else if plus {
                acc + term
            } else {
                acc - term
            };
            let op = if t == 0 {
                ""
            } else if plus {
                " + "
            } else {
                " − "
            };
            symbols.push_str(&format!("{op}{}{na}{}{nb}", LETTERS[i], LETTERS[j]));
            numbers.push_str(&format!("{op}{}·{}", factor(ca[i]), factor(cb[j])));
        }
        value[k] = acc;
        format!("{} = {symbols} = {numbers} = {}", LETTERS[k], fixed(acc, 4))
    });
    Product { value: quat::from_wxyz(value), lines }
}

/// A number as a factor of a product: negative ones in parentheses.
fn factor(x: f64) -> String {
    let s = fixed(x, 4);
    if s.starts_with('−') { format!("({s})") } else { s }
}

/// Whether two quaternions commute: exactly when their vector parts are parallel (or one is
/// zero), since q1 q2 − q2 q1 = 2 (0, v1 × v2). Judged relative to the sizes, so that rounding
/// in the typed numbers does not decide it.
#[must_use]
pub fn commute(q1: DQuat, q2: DQuat) -> bool {
    let (v1, v2) = (q1.xyz(), q2.xyz());
    v1.cross(v2).length() <= 1e-12 * v1.length() * v2.length()
}

/// The slide's claim "q1 q2 = −q2 q1": true only when q1 q2 + q2 q1 = 2 (w1w2 − v1·v2,
/// w1v2 + w2v1) vanishes, e.g. for orthogonal pure quaternions such as i and j.
#[must_use]
pub fn anticommute(q1: DQuat, q2: DQuat) -> bool {
    let sum = quat::hamilton(q1, q2) + quat::hamilton(q2, q1);
    quat::length(sum) <= 1e-12 * quat::length(q1) * quat::length(q2)
}

/// The units 1, i, j, k and their names.
const UNITS: [(DQuat, &str); 4] = [
    (DQuat::IDENTITY, "1"),
    (DQuat::from_xyzw(1.0, 0.0, 0.0, 0.0), "i"),
    (DQuat::from_xyzw(0.0, 1.0, 0.0, 0.0), "j"),
    (DQuat::from_xyzw(0.0, 0.0, 1.0, 0.0), "k"),
];

/// What the lecture's slide says each product of i, j, k is (`None` where it says nothing).
fn slide(row: usize, col: usize) -> Option<&'static str> {
    match (row, col) {
        (0, 0) | (1, 1) | (2, 2) => Some("−1"),
        (0, 1) => Some("k"),
        (1, 2) => Some("i"),
        (2, 0) => Some("j"),
        (1, 0) => Some("−k"),
        // ERRATA point 1: the slide's misprint.
        (2, 1) => Some("−j"),
        _ => None,
    }
}

/// One cell of the i, j, k table: row times column.
#[derive(Clone, Debug, PartialEq)]
pub struct Cell {
    pub row: &'static str,
    pub col: &'static str,
    /// The product, computed with [`quat::hamilton`] and named: `−1`, `k`, `−i`, …
    pub value: String,
    /// What the slide says, when it lists this product.
    pub slide: Option<&'static str>,
    /// True where the slide says something else (only kj, which it gives as −j).
    pub corrected: bool,
}

/// The name of ±1, ±i, ±j or ±k (the products of units are always one of them).
fn unit_name(q: DQuat) -> String {
    for (u, name) in UNITS {
        if q == u {
            return name.to_owned();
        }
        if q == -u {
            return format!("−{name}");
        }
    }
    quat::to_wxyz(q).iter().map(|x| fixed(*x, 4)).collect::<Vec<_>>().join(",")
}

/// The nine products of i, j, k (rows times columns), computed, each compared with the slide.
#[must_use]
pub fn table() -> [[Cell; 3]; 3] {
    std::array::from_fn(|r| {
        std::array::from_fn(|c| {
            let (a, row) = UNITS[r + 1];
            let (b, col) = UNITS[c + 1];
            let value = unit_name(quat::hamilton(a, b));
            let slide = slide(r, c);
            Cell { row, col, corrected: slide.is_some_and(|s| s != value), value, slide }
        })
    })
}

/// The lecture's quaternion-to-matrix formula evaluated, and how far it is from a rotation.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MatrixCheck {
    pub matrix: DMat3,
    pub det: f64,
    /// The largest entry of |RᵀR − I|: 0 for a rotation.
    pub orthogonality_error: f64,
    /// Orthogonal with determinant 1, within rounding.
    pub is_rotation: bool,
}

/// [`quat::to_matrix`] of `q` with its determinant and orthogonality: a rotation only when
/// |q| = 1 (ERRATA point 6); otherwise it is |q|² times a rotation, det |q|⁶.
#[must_use]
pub fn matrix_check(q: DQuat) -> MatrixCheck {
    let m = quat::to_matrix(q);
    let det = m.determinant();
    let e = m.transpose() * m - DMat3::IDENTITY;
    let orthogonality_error = e.to_cols_array().iter().fold(0.0f64, |a, x| a.max(x.abs()));
    MatrixCheck { matrix: m, det, orthogonality_error, is_rotation: orthogonality_error < 1e-9 && (det - 1.0).abs() < 1e-9 }
}

/// q1 (normalized) applied to the camera's orientation `q`: in the world frame `q1 · q`
/// (the lecture's q_total = q_new * q_original) and in the camera's own frame `q · q1`
/// (ERRATA point 8).
#[must_use]
pub fn compositions(q: DQuat, q_new: DQuat) -> (DQuat, DQuat) {
    let n = unit(q_new);
    (quat::compose_world(q, n), quat::compose_local(q, n))
}

/// The axis and angle (radians) of a quaternion's normalized form.
#[must_use]
pub fn axis_angle(q: DQuat) -> (DVec3, f64) {
    quat::to_axis_angle(unit(q))
}

#[cfg(test)]
#[path = "tests.rs"]
mod tests;
