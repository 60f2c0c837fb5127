//! `ex=axisangle`: q from an axis and an angle. The axis is written with small whole numbers
//! (normalizing it is part of the exercise).

use glam::DVec3;

use super::{CONJUGATE, SCALAR_LAST, conjugate, scalar_last, show_list};
use crate::exercises::answer::{Answer, Form};
use crate::exercises::draw::Draw;
use crate::exercises::{Givens, Kind, Mistake};
use crate::quat;

pub struct AxisAngle;

const FULL_ANGLE: Mistake = Mistake { name: "full_angle", sentence: "Yours uses the full angle: q = (cos θ/2, sin θ/2 · n), with half of it." };
const RADIANS: Mistake =
    Mistake { name: "radians", sentence: "Yours took the angle as radians: the calculator was in radians, the angle is in degrees." };
const AXIS_NOT_NORMALIZED: Mistake =
    Mistake { name: "axis_not_normalized", sentence: "Yours uses the axis as written: n must be a unit vector, divide it by its length first." };

/// The axes, as written: the coordinate axes, the face and the space diagonals.
const AXES: [[f64; 3]; 13] = [
    [1.0, 0.0, 0.0],
    [0.0, 1.0, 0.0],
    [0.0, 0.0, 1.0],
    [0.0, -1.0, 0.0],
    [1.0, 1.0, 0.0],
    [1.0, 0.0, 1.0],
    [0.0, 1.0, 1.0],
    [1.0, -1.0, 0.0],
    [0.0, 1.0, -1.0],
    [1.0, 1.0, 1.0],
    [1.0, -1.0, 1.0],
    [-1.0, 1.0, 1.0],
    [1.0, 2.0, 2.0],
];

/// The angles, degrees: multiples of 15° but 120° and 240°, where the full angle 2θ is the
/// conjugate's −θ (a student's answer could not say which mistake it was).
const ANGLES: [f64; 21] =
    [15.0, 30.0, 45.0, 60.0, 75.0, 90.0, 105.0, 135.0, 150.0, 165.0, 180.0, 195.0, 210.0, 225.0, 255.0, 270.0, 285.0, 300.0, 315.0, 330.0, 345.0];

/// (cos θ/2, sin θ/2 · v) with `v` as it is (the right answer for a unit `v`).
fn turn(v: DVec3, degrees: f64) -> Answer {
    let (s, c) = (0.5 * degrees.to_radians()).sin_cos();
    Answer::Quat([c, s * v.x, s * v.y, s * v.z])
}

impl Kind for AxisAngle {
    fn name(&self) -> &'static str {
        "axisangle"
    }
    fn title(&self) -> &'static str {
        "The quaternion of an axis and an angle"
    }
    fn form(&self) -> Form {
        Form::Quat
    }
    fn givens(&self, draw: &mut Draw, written: &Givens) -> Givens {
        Givens { axis: Some(DVec3::from_array(draw.pick(&AXES))), angle: Some(draw.pick(&ANGLES)), ..Givens::default() }.or_written(written)
    }
    fn question(&self, g: &Givens) -> String {
        format!(
            "Find the unit quaternion q = (w, x, y, z) of the rotation by {}° about the axis {}.",
            crate::exact::format(g.angle.unwrap_or_default()),
            show_list(&g.axis.unwrap_or(DVec3::X).to_array())
        )
    }
    fn answer(&self, g: &Givens) -> Answer {
        let n = g.axis.unwrap_or(DVec3::X).try_normalize().unwrap_or(DVec3::X);
        turn(n, g.angle.unwrap_or_default())
    }
    fn hints(&self, _: &Givens) -> Vec<String> {
        vec![
            "Make the axis a unit vector n first.".to_owned(),
            "q = (cos θ/2, sin θ/2 · n): half the angle, and the angle in degrees turned into radians only if your calculator wants them.".to_owned(),
        ]
    }
    fn mistakes(&self, g: &Givens) -> Vec<(Mistake, Answer)> {
        let (axis, angle) = (g.axis.unwrap_or(DVec3::X), g.angle.unwrap_or_default());
        let n = axis.try_normalize().unwrap_or(DVec3::X);
        let right = quat::from_axis_angle(n, angle.to_radians()).unwrap_or_default();
        vec![
            (CONJUGATE, conjugate(right)),
            (SCALAR_LAST, scalar_last(right)),
            (FULL_ANGLE, turn(n, 2.0 * angle)),
            (RADIANS, turn(n, angle.to_degrees())),
            (AXIS_NOT_NORMALIZED, turn(axis, angle)),
        ]
    }
}
