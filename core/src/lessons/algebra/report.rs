//! The `algebra` object of the inspection report (`lesson=algebra`): every number and formula
//! the lesson's panel and pictures show, computed from the state's pair and orientation.

use glam::DQuat;

use super::model::{Cell, Pair, Product, anticommute, axis_angle, commute, compositions, matrix_check, product, table, unit};
use crate::camera::rows3;
use crate::json::Json;
use crate::quat;
use crate::state::State;

/// The report's `algebra` object.
#[derive(Clone, Debug, PartialEq)]
pub struct AlgebraReport {
    pub q1: One,
    pub q2: One,
    pub dot: f64,
    pub dot_normalized: f64,
    pub q1q2: ProductReport,
    pub q2q1: ProductReport,
    /// The product in vector form, two lines.
    pub vector_form: [&'static str; 2],
    /// `q1q2 − q2q1`.
    pub difference: [f64; 4],
    /// `(0, 2 v1 × v2)`, equal to the difference.
    pub twice_cross: [f64; 4],
    pub commute: bool,
    pub anticommute: bool,
    /// The nine products of i, j, k, row by row.
    pub table: Vec<Cell>,
    pub matrix: MatrixReport,
    pub composition: Composition,
}

/// One quaternion of the pair: as typed, its length, normalized, conjugate, axis-angle.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct One {
    pub typed: [f64; 4],
    pub length: f64,
    pub normalized: [f64; 4],
    pub conjugate: [f64; 4],
    pub axis: [f64; 3],
    pub angle_deg: f64,
}

/// A product with its working.
#[derive(Clone, Debug, PartialEq)]
pub struct ProductReport {
    pub name: &'static str,
    pub value: [f64; 4],
    pub length: f64,
    /// One line per component.
    pub formulas: [String; 4],
}

/// The lecture's matrix of q1 as typed and normalized.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MatrixReport {
    pub formula: &'static str,
    pub typed: MatrixOf,
    pub normalized: MatrixOf,
}

/// The lecture's matrix of one quaternion, and how far it is from a rotation.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MatrixOf {
    pub of: [f64; 4],
    pub length: f64,
    pub matrix: [[f64; 3]; 3],
    pub det: f64,
    pub orthogonality_error: f64,
    pub is_rotation: bool,
}

/// q1 applied to the camera in the world's frame and in the camera's own.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Composition {
    pub q: [f64; 4],
    pub q_new: [f64; 4],
    pub world: [f64; 4],
    pub local: [f64; 4],
    pub world_formula: &'static str,
    pub local_formula: &'static str,
    /// The angle between the two results.
    pub angle_deg: f64,
}

impl One {
    fn of(x: DQuat) -> One {
        let (axis, angle) = axis_angle(x);
        One {
            typed: quat::to_wxyz(x),
            length: quat::length(x),
            normalized: quat::to_wxyz(unit(x)),
            conjugate: quat::to_wxyz(quat::conjugate(x)),
            axis: axis.to_array(),
            angle_deg: angle.to_degrees(),
        }
    }

    /// `{ typed, length, normalized, conjugate, axis, angle_deg }`.
    #[must_use]
    pub fn to_json(&self) -> Json {
        Json::obj([
            ("typed", Json::nums(&self.typed)),
            ("length", Json::Num(self.length)),
            ("normalized", Json::nums(&self.normalized)),
            ("conjugate", Json::nums(&self.conjugate)),
            ("axis", Json::nums(&self.axis)),
            ("angle_deg", Json::Num(self.angle_deg)),
        ])
    }
}

impl ProductReport {
    fn of(name: &'static str, p: Product) -> ProductReport {
        ProductReport { name, value: quat::to_wxyz(p.value), length: quat::length(p.value), formulas: p.lines }
    }

    /// `{ name, value, length, formulas }`.
    #[must_use]
    pub fn to_json(&self) -> Json {
        Json::obj([
            ("name", Json::Str(self.name.to_owned())),
            ("value", Json::nums(&self.value)),
            ("length", Json::Num(self.length)),
            ("formulas", Json::Arr(self.formulas.iter().map(|l| Json::Str(l.clone())).collect())),
        ])
    }
}

impl MatrixOf {
    fn of(x: DQuat) -> MatrixOf {
        let m = matrix_check(x);
        MatrixOf {
            of: quat::to_wxyz(x),
            length: quat::length(x),
            matrix: rows3(m.matrix),
            det: m.det,
            orthogonality_error: m.orthogonality_error,
            is_rotation: m.is_rotation,
        }
    }

    /// `{ of, length, matrix, det, orthogonality_error, is_rotation }`.
    #[must_use]
    pub fn to_json(&self) -> Json {
        Json::obj([
            ("of", Json::nums(&self.of)),
            ("length", Json::Num(self.length)),
            ("matrix", Json::rows(&self.matrix)),
            ("det", Json::Num(self.det)),
            ("orthogonality_error", Json::Num(self.orthogonality_error)),
            ("is_rotation", Json::Bool(self.is_rotation)),
        ])
    }
}

impl MatrixReport {
    /// `{ formula, typed, normalized }`.
    #[must_use]
    pub fn to_json(&self) -> Json {
        Json::obj([("formula", Json::Str(self.formula.to_owned())), ("typed", self.typed.to_json()), ("normalized", self.normalized.to_json())])
    }
}

impl Composition {
    /// `{ q, q_new, world, local, world_formula, local_formula, angle_deg }`.
    #[must_use]
    pub fn to_json(&self) -> Json {
        Json::obj([
            ("q", Json::nums(&self.q)),
            ("q_new", Json::nums(&self.q_new)),
            ("world", Json::nums(&self.world)),
            ("local", Json::nums(&self.local)),
            ("world_formula", Json::Str(self.world_formula.to_owned())),
            ("local_formula", Json::Str(self.local_formula.to_owned())),
            ("angle_deg", Json::Num(self.angle_deg)),
        ])
    }
}

/// A cell of the i, j, k table as the report writes it.
fn cell_json(c: &Cell) -> Json {
    Json::obj([
        ("row", Json::Str(c.row.to_owned())),
        ("col", Json::Str(c.col.to_owned())),
        ("value", Json::Str(c.value.clone())),
        ("slide", c.slide.map_or(Json::Null, |s| Json::Str(s.to_owned()))),
        ("corrected", Json::Bool(c.corrected)),
    ])
}

/// The lesson's numbers for `state`: its pair and the camera's orientation.
#[must_use]
pub fn report(state: &State) -> AlgebraReport {
    algebra(&state.params.get::<super::model::Pair>(), state.orientation())
}

/// The `algebra` numbers for the pair and the camera's orientation `camera`.
#[must_use]
pub fn algebra(pair: &Pair, camera: DQuat) -> AlgebraReport {
    let (q1, q2) = (pair.q1, pair.q2);
    let p12 = product(q1, q2, "1", "2");
    let p21 = product(q2, q1, "2", "1");
    let difference = quat::to_wxyz(p12.value - p21.value);
    let cross = q1.xyz().cross(q2.xyz());
    let (world, local) = compositions(camera, q1);
    AlgebraReport {
        q1: One::of(q1),
        q2: One::of(q2),
        dot: quat::dot(q1, q2),
        dot_normalized: quat::dot(unit(q1), unit(q2)),
        q1q2: ProductReport::of("q1 q2", p12),
        q2q1: ProductReport::of("q2 q1", p21),
        vector_form: ["w = w1w2 − v1·v2", "v = w1v2 + w2v1 + v1 × v2"],
        difference,
        twice_cross: [0.0, 2.0 * cross.x, 2.0 * cross.y, 2.0 * cross.z],
        commute: commute(q1, q2),
        anticommute: anticommute(q1, q2),
        table: table().into_iter().flatten().collect(),
        matrix: MatrixReport {
            formula: "the lecture's formula is a rotation only for |q| = 1: otherwise it is |q|² times one",
            typed: MatrixOf::of(q1),
            normalized: MatrixOf::of(unit(q1)),
        },
        composition: Composition {
            q: quat::to_wxyz(camera),
            q_new: quat::to_wxyz(unit(q1)),
            world: quat::to_wxyz(world),
            local: quat::to_wxyz(local),
            world_formula: "q_new * q: q1 turns the camera about the world's axes",
            local_formula: "q * q_new: q1 turns the camera about its own axes",
            angle_deg: quat::angle_between(world, local).to_degrees(),
        },
    }
}

impl AlgebraReport {
    /// The report's `algebra` object.
    #[must_use]
    pub fn to_json(&self) -> Json {
        Json::obj([
            ("q1", self.q1.to_json()),
            ("q2", self.q2.to_json()),
            ("dot", Json::Num(self.dot)),
            ("dot_normalized", Json::Num(self.dot_normalized)),
            ("q1q2", self.q1q2.to_json()),
            ("q2q1", self.q2q1.to_json()),
            ("vector_form", Json::Arr(self.vector_form.iter().map(|l| Json::Str((*l).to_owned())).collect())),
            ("difference", Json::nums(&self.difference)),
            ("twice_cross", Json::nums(&self.twice_cross)),
            ("commute", Json::Bool(self.commute)),
            ("anticommute", Json::Bool(self.anticommute)),
            ("table", Json::Arr(self.table.iter().map(cell_json).collect())),
            ("matrix", self.matrix.to_json()),
            ("composition", self.composition.to_json()),
        ])
    }
}
