//! `ex=euler`: the Euler angles of a given q in a given order. Every triple of the same
//! rotation is right; at gimbal lock any split of the coupled angles is, and the verdict says
//! why.

use super::{euler_angles, order, show};
use crate::euler::Euler;
use crate::exercises::answer::{Answer, Form};
use crate::exercises::draw::Draw;
use crate::exercises::mark::euler_rotation;
use crate::exercises::{Givens, Kind, Mistake};

pub struct EulerOfQuat;

const ORDER: Mistake = Mistake {
    name: "order",
    sentence: "Yours are the angles for the opposite order of composition: read as rotations about the fixed axes (extrinsic) instead of the turned ones (intrinsic), or the other way round.",
};
const RADIANS: Mistake = Mistake { name: "radians", sentence: "Yours are in radians; the answer is in degrees." };

impl Kind for EulerOfQuat {
    fn name(&self) -> &'static str {
        "euler"
    }
    fn title(&self) -> &'static str {
        "The Euler angles of a quaternion"
    }
    fn form(&self) -> Form {
        Form::Euler
    }
    fn givens(&self, draw: &mut Draw, written: &Givens) -> Givens {
        // q is made from angles in another order than the one asked, so the answer is not the
        // numbers q was made from.
        let (made, asked) = (order(draw), order(draw));
        let q = euler_rotation(euler_angles(draw), made, false);
        Givens { q: Some(q), order: Some(asked), extrinsic: Some(false), ..Givens::default() }.or_written(written)
    }
    fn question(&self, g: &Givens) -> String {
        let o = g.order.unwrap_or_default().name();
        let how = if g.extrinsic == Some(true) { "extrinsic: about the fixed world axes" } else { "intrinsic: about the turned axes" };
        format!("Find Euler angles A, B, C in degrees, in the order {o} ({how}), of the rotation q = {}.", show(g.q.unwrap_or_default()))
    }
    fn answer(&self, g: &Givens) -> Answer {
        let (q, o) = (g.q.unwrap_or_default(), g.order.unwrap_or_default());
        if g.extrinsic == Some(true) {
            // Extrinsic A, B, C about o's axes = intrinsic C, B, A about the reversed axes.
            let [x, y, z] = Euler::from_quat(q, o.reversed()).euler.angles.map(f64::to_degrees);
            Answer::Euler([z, y, x])
        } else {
            Answer::Euler(Euler::from_quat(q, o).euler.angles.map(f64::to_degrees))
        }
    }
    fn hints(&self, _: &Givens) -> Vec<String> {
        vec![
            "Write the rotation matrix of q first; its diagonal is 1 − 2(y² + z²), 1 − 2(x² + z²), 1 − 2(x² + y²).".to_owned(),
            "The middle angle is the one entry of the matrix that is its sine alone (up to its sign); the first and third come from the two entries beside it in its row and its column.".to_owned(),
            "Check your angles by composing them back into q (−q is the same rotation).".to_owned(),
        ]
    }
    fn mistakes(&self, g: &Givens) -> Vec<(Mistake, Answer)> {
        let Answer::Euler(right) = self.answer(g) else { return Vec::new() };
        let other = Givens { extrinsic: Some(g.extrinsic != Some(true)), ..*g };
        let Answer::Euler(swapped) = self.answer(&other) else { return Vec::new() };
        vec![(ORDER, Answer::Euler(swapped)), (RADIANS, Answer::Euler(right.map(f64::to_radians)))]
    }
    fn note(&self, g: &Givens) -> Option<String> {
        let o = g.order.unwrap_or_default();
        let e = Euler { order: o, angles: Euler::from_quat(g.q.unwrap_or_default(), o).euler.angles };
        e.gimbal_lock().map(|_| {
            "This q is at gimbal lock (the middle angle is ±90°): the first and third rotations turn about the same axis, so only their sum (or difference) is fixed, and any split of it is right.".to_owned()
        })
    }
}
