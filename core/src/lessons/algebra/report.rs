//! The `algebra` object of the inspection report (`lesson=algebra`): every number and formula
//! the lesson's panel and pictures show, computed from the state's pair and orientation.

use glam::DQuat;

use super::model::{Pair, Product, anticommute, axis_angle, commute, compositions, matrix_check, product, table, unit};
use crate::camera::rows3;
use crate::json::Json;
use crate::quat;

fn q(q: DQuat) -> Json {
    Json::nums(&quat::to_wxyz(q))
}

/// One quaternion of the pair: as typed, its length, normalized, conjugate, axis-angle.
fn one(x: DQuat) -> Json {
    let (axis, angle) = axis_angle(x);
    Json::obj([
        ("typed", q(x)),
        ("length", Json::Num(quat::length(x))),
        ("normalized", q(unit(x))),
        ("conjugate", q(quat::conjugate(x))),
        ("axis", Json::nums(&axis.to_array())),
        ("angle_deg", Json::Num(angle.to_degrees())),
    ])
}

fn product_json(name: &str, p: &Product) -> Json {
    Json::obj([
        ("name", Json::Str(name.to_owned())),
        ("value", q(p.value)),
        ("length", Json::Num(quat::length(p.value))),
        ("formulas", Json::Arr(p.lines.iter().map(|l| Json::Str(l.clone())).collect())),
    ])
}

fn matrix_json(x: DQuat) -> Json {
    let m = matrix_check(x);
    Json::obj([
        ("of", q(x)),
        ("length", Json::Num(quat::length(x))),
        ("matrix", Json::rows(&rows3(m.matrix))),
        ("det", Json::Num(m.det)),
        ("orthogonality_error", Json::Num(m.orthogonality_error)),
        ("is_rotation", Json::Bool(m.is_rotation)),
    ])
}

/// The report's `algebra` object for the pair and the camera's orientation `camera`.
#[must_use]
pub fn algebra(pair: &Pair, camera: DQuat) -> Json {
    let (q1, q2) = (pair.q1, pair.q2);
    let p12 = product(q1, q2, "1", "2");
    let p21 = product(q2, q1, "2", "1");
    let cross = q1.xyz().cross(q2.xyz());
    let cells: Vec<Json> = table()
        .iter()
        .flatten()
        .map(|c| {
            Json::obj([
                ("row", Json::Str(c.row.to_owned())),
                ("col", Json::Str(c.col.to_owned())),
                ("value", Json::Str(c.value.clone())),
                ("slide", c.slide.map_or(Json::Null, |s| Json::Str(s.to_owned()))),
                ("corrected", Json::Bool(c.corrected)),
            ])
        })
        .collect();
    let (world, local) = compositions(camera, q1);
    Json::obj([
        ("q1", one(q1)),
        ("q2", one(q2)),
        ("dot", Json::Num(quat::dot(q1, q2))),
        ("dot_normalized", Json::Num(quat::dot(unit(q1), unit(q2)))),
        ("q1q2", product_json("q1 q2", &p12)),
        ("q2q1", product_json("q2 q1", &p21)),
        ("vector_form", Json::Arr(vec![Json::Str("w = w1w2 − v1·v2".to_owned()), Json::Str("v = w1v2 + w2v1 + v1 × v2".to_owned())])),
        ("difference", q(p12.value - p21.value)),
        ("twice_cross", Json::nums(&[0.0, 2.0 * cross.x, 2.0 * cross.y, 2.0 * cross.z])),
        ("commute", Json::Bool(commute(q1, q2))),
        ("anticommute", Json::Bool(anticommute(q1, q2))),
        ("table", Json::Arr(cells)),
        (
            "matrix",
            Json::obj([
                ("formula", Json::Str("the lecture's formula is a rotation only for |q| = 1: otherwise it is |q|² times one".to_owned())),
                ("typed", matrix_json(q1)),
                ("normalized", matrix_json(unit(q1))),
            ]),
        ),
        (
            "composition",
            Json::obj([
                ("q", q(camera)),
                ("q_new", q(unit(q1))),
                ("world", q(world)),
                ("local", q(local)),
                ("world_formula", Json::Str("q_new * q: q1 turns the camera about the world's axes".to_owned())),
                ("local_formula", Json::Str("q * q_new: q1 turns the camera about its own axes".to_owned())),
                ("angle_deg", Json::Num(quat::angle_between(world, local).to_degrees())),
            ]),
        ),
    ])
}
