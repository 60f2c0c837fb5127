//! The kinds of exercise, one file each: its givens, question, right answer and mistakes.
//! The mistakes several kinds share, and the givens they draw alike, are here.

pub mod arcball;
pub mod axisangle;
pub mod euler;
pub mod matrix;
pub mod ndc;
pub mod product;
pub mod quat;
pub mod reach;
pub mod slerp;

use glam::{DQuat, DVec3};

use super::Mistake;
use super::answer::Answer;
use super::draw::Draw;
use crate::euler::EulerOrder;
use crate::quat as q;
use crate::state::print::list;

pub const CONJUGATE: Mistake = Mistake {
    name: "conjugate",
    sentence: "Yours is the conjugate q*, the inverse rotation: world-to-camera where camera-to-world was asked (or the factors' roles swapped).",
};

pub const SCALAR_LAST: Mistake = Mistake {
    name: "scalar_last",
    sentence: "Yours has the scalar last (x, y, z, w, as scipy and Eigen's coeffs() print it); the lecture writes q = (w, x, y, z).",
};

/// The right quaternion's conjugate, as a mistake's answer.
#[must_use]
pub fn conjugate(right: DQuat) -> Answer {
    Answer::quat(q::conjugate(right))
}

/// The right quaternion's numbers in the order x, y, z, w, typed into w, x, y, z.
#[must_use]
pub fn scalar_last(right: DQuat) -> Answer {
    let [w, x, y, z] = q::to_wxyz(right);
    Answer::Quat([x, y, z, w])
}

/// Three Euler angles a student works by hand: multiples of 15°, the first and third in
/// [−165°, 180°], the middle one in [−90°, 90°] (±90° is gimbal lock: it comes up).
pub fn euler_angles(draw: &mut Draw) -> [f64; 3] {
    [draw.degrees(-165, 180, 15), draw.degrees(-90, 90, 15), draw.degrees(-165, 180, 15)]
}

/// One of the six orders.
pub fn order(draw: &mut Draw) -> EulerOrder {
    draw.pick(&EulerOrder::ALL)
}

/// A unit quaternion with numbers a student can work with: a turn by a multiple of 30° in
/// [30°, 180°] about one of the axes ±X, ±Y, ±Z.
pub fn axis_turn(draw: &mut Draw) -> DQuat {
    let axis = draw.pick(&[DVec3::X, DVec3::Y, DVec3::Z, DVec3::NEG_X, DVec3::NEG_Y, DVec3::NEG_Z]);
    let angle = draw.degrees(30, 180, 30);
    q::from_axis_angle(axis, angle.to_radians()).unwrap_or(DQuat::IDENTITY)
}

/// A second turn for `first` ([`axis_turn`]), drawn again until `apart(first, it)` holds, at
/// most `tries` more times (the last draw is kept whatever it is: the givens stay a fixed
/// number of draws at most).
pub fn other_turn(draw: &mut Draw, first: DQuat, tries: usize, apart: impl Fn(DQuat, DQuat) -> bool) -> DQuat {
    let mut second = axis_turn(draw);
    for _ in 0..tries {
        if apart(first, second) {
            break;
        }
        second = axis_turn(draw);
    }
    second
}

/// A quaternion for a question: `w, x, y, z` to 4 decimals is what a student reads; the exact
/// numbers are in the state.
#[must_use]
pub fn show(v: DQuat) -> String {
    // A component that rounds to zero is written 0.0000, never −0.0000.
    format!("({})", q::to_wxyz(v).map(|x| format!("{:.4}", if x.abs() < 5e-5 { 0.0 } else { x })).join(", "))
}

/// Numbers for a question, in their shortest exact form.
#[must_use]
pub fn show_list(xs: &[f64]) -> String {
    format!("({})", list(xs).replace(',', ", "))
}
