//! `ex=matrix`: the rotation matrix of a given q.

use glam::DQuat;

use super::{euler_angles, order, show};
use crate::exercises::answer::{Answer, Form};
use crate::exercises::draw::Draw;
use crate::exercises::mark::euler_rotation;
use crate::exercises::{Givens, Kind, Mistake};
use crate::quat;

pub struct MatrixOfQuat;

const TRANSPOSE: Mistake = Mistake {
    name: "transpose",
    sentence: "Yours is the transpose, the inverse rotation: the columns of R are the camera's axes in the world, its rows the world's axes in the camera.",
};
const SCALAR_LAST: Mistake = Mistake {
    name: "scalar_last",
    sentence: "Yours is the matrix of q read with the scalar last (x, y, z, w); the lecture writes q = (w, x, y, z).",
};

/// The matrix of `q`, row by row.
fn rows(q: DQuat) -> Answer {
    Answer::Matrix(quat::to_matrix(q).transpose().to_cols_array())
}

impl Kind for MatrixOfQuat {
    fn name(&self) -> &'static str {
        "matrix"
    }
    fn title(&self) -> &'static str {
        "The rotation matrix of a quaternion"
    }
    fn form(&self) -> Form {
        Form::Matrix
    }
    fn givens(&self, draw: &mut Draw, written: &Givens) -> Givens {
        let made = order(draw);
        Givens { q: Some(euler_rotation(euler_angles(draw), made, false)), ..Givens::default() }.or_written(written)
    }
    fn question(&self, g: &Givens) -> String {
        format!("Find the 3×3 rotation matrix R (rows first) of the unit quaternion q = {}.", show(g.q.unwrap_or_default()))
    }
    fn answer(&self, g: &Givens) -> Answer {
        rows(g.q.unwrap_or_default())
    }
    fn hints(&self, _: &Givens) -> Vec<String> {
        vec![
            "The diagonal of the matrix of a unit quaternion is 1 − 2(y² + z²), 1 − 2(x² + z²), 1 − 2(x² + y²).".to_owned(),
            "Off the diagonal, each entry is 2(one product of x, y, z) ± 2(w times the third): the columns are where the camera's x, y and z axes go.".to_owned(),
            "Check: each row is a unit vector, the rows are perpendicular, and the determinant is 1.".to_owned(),
        ]
    }
    fn mistakes(&self, g: &Givens) -> Vec<(Mistake, Answer)> {
        let q = g.q.unwrap_or_default();
        let [w, x, y, z] = quat::to_wxyz(q);
        vec![(TRANSPOSE, rows(quat::conjugate(q))), (SCALAR_LAST, rows(quat::from_wxyz([x, y, z, w])))]
    }
}
