//! `ex=quat`: the quaternion of given Euler angles in a given order, intrinsic or extrinsic.

use super::{CONJUGATE, SCALAR_LAST, conjugate, euler_angles, order, scalar_last, show_list};
use crate::exercises::answer::{Answer, Form};
use crate::exercises::draw::Draw;
use crate::exercises::mark::euler_rotation;
use crate::exercises::{Givens, Kind, Mistake};

pub struct QuatOfEuler;

const FULL_ANGLE: Mistake =
    Mistake { name: "full_angle", sentence: "Yours uses the full angles: a rotation by θ is (cos θ/2, sin θ/2 · axis), with half the angle." };
const ORDER: Mistake = Mistake {
    name: "order",
    sentence: "Yours composes the rotations in the opposite order: intrinsic rotations (about the turned axes) multiply left to right, R = R₁R₂R₃, extrinsic ones (about the fixed axes) right to left.",
};
const RADIANS: Mistake =
    Mistake { name: "radians", sentence: "Yours took the angles as radians: the calculator was in radians, the angles are in degrees." };

fn rotation(g: &Givens, deg: [f64; 3], extrinsic: bool) -> glam::DQuat {
    euler_rotation(deg, g.order.unwrap_or_default(), extrinsic)
}

impl Kind for QuatOfEuler {
    fn name(&self) -> &'static str {
        "quat"
    }
    fn title(&self) -> &'static str {
        "The quaternion of Euler angles"
    }
    fn form(&self) -> Form {
        Form::Quat
    }
    fn givens(&self, draw: &mut Draw, written: &Givens) -> Givens {
        Givens { euler: Some(euler_angles(draw)), order: Some(order(draw)), extrinsic: Some(draw.coin()), ..Givens::default() }.or_written(written)
    }
    fn question(&self, g: &Givens) -> String {
        let o = g.order.unwrap_or_default();
        let axes = o.name().chars().map(String::from).collect::<Vec<_>>();
        let how = if g.extrinsic == Some(true) {
            "extrinsic: each about the fixed world axis"
        } else {
            "intrinsic: each about the axis turned by the ones before"
        };
        format!(
            "Find the unit quaternion q = (w, x, y, z) of the rotations by {} degrees about {}, {} and {} in that order ({how}).",
            show_list(&g.euler.unwrap_or_default()),
            axes[0],
            axes[1],
            axes[2]
        )
    }
    fn answer(&self, g: &Givens) -> Answer {
        Answer::quat(rotation(g, g.euler.unwrap_or_default(), g.extrinsic == Some(true)))
    }
    fn hints(&self, g: &Givens) -> Vec<String> {
        let order = if g.extrinsic == Some(true) {
            "q = q₃·q₂·q₁ (extrinsic: each later rotation is applied on the left)"
        } else {
            "q = q₁·q₂·q₃ (intrinsic: each later rotation on the right)"
        };
        vec![
            "Each rotation by θ about one axis is the quaternion (cos θ/2, sin θ/2 · axis): half the angle.".to_owned(),
            format!("With q₁, q₂, q₃ the rotations in the order given, {order}."),
        ]
    }
    fn mistakes(&self, g: &Givens) -> Vec<(Mistake, Answer)> {
        let (deg, ext) = (g.euler.unwrap_or_default(), g.extrinsic == Some(true));
        let right = rotation(g, deg, ext);
        vec![
            (CONJUGATE, conjugate(right)),
            (SCALAR_LAST, scalar_last(right)),
            (FULL_ANGLE, Answer::quat(rotation(g, deg.map(|a| 2.0 * a), ext))),
            (ORDER, Answer::quat(rotation(g, deg, !ext))),
            (RADIANS, Answer::quat(rotation(g, deg.map(f64::to_degrees), ext))),
        ]
    }
}
