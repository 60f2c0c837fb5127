//! `ex=arcball`: the rotation Shoemake's arcball makes from p0 to p1 (ball coordinates: the
//! centre 0, the radius 1, y up): q = p1·p0*, the points lifted onto the ball, in view space.
//! It is the report's `arcball.scene_rotation`, not the camera after the drag.

use glam::{DQuat, DVec2};

use super::{CONJUGATE, SCALAR_LAST, conjugate, scalar_last, show_list};
use crate::arcball::ArcballSettings;
use crate::exercises::answer::{Answer, Form};
use crate::exercises::draw::Draw;
use crate::exercises::{Givens, Kind, Mistake};
use crate::lessons::arcball::model::BallDrag;
use crate::quat;

pub struct Arcball;

const ARC_NOT_DOUBLED: Mistake = Mistake {
    name: "arc_not_doubled",
    sentence: "Yours turns by the arc α between the lifted points; the arcball turns by twice it, 2α (q = p1·p0*).",
};

/// A point inside the ball, to a tenth: |p| ≤ 0.8.
fn point(draw: &mut Draw) -> DVec2 {
    loop {
        let p = DVec2::new(draw.int(-8, 8) as f64 / 10.0, draw.int(-8, 8) as f64 / 10.0);
        if p.length_squared() <= 0.64 + 1e-12 {
            return p;
        }
    }
}

/// The scene's rotation of the drag from `p0` to `p1` (Shoemake's mapping, free).
fn rotation(g: &Givens) -> DQuat {
    let drag = BallDrag { p0: g.p0.unwrap_or_default(), p1: g.p1.unwrap_or_default() };
    drag.scene_rotation(DQuat::IDENTITY, ArcballSettings::default())
}

impl Kind for Arcball {
    fn name(&self) -> &'static str {
        "arcball"
    }
    fn title(&self) -> &'static str {
        "The rotation of an arcball drag"
    }
    fn form(&self) -> Form {
        Form::Quat
    }
    fn givens(&self, draw: &mut Draw, written: &Givens) -> Givens {
        let p0 = point(draw);
        let mut p1 = point(draw);
        while p1 == p0 {
            p1 = point(draw);
        }
        Givens { p0: Some(p0), p1: Some(p1), ..Givens::default() }.or_written(written)
    }
    fn question(&self, g: &Givens) -> String {
        format!(
            "A drag on Shoemake's arcball goes from p0 = {} to p1 = {} (ball coordinates: centre 0, radius 1, y up). Find the rotation q = (w, x, y, z) it gives the scene, in view space.",
            show_list(&g.p0.unwrap_or_default().to_array()),
            show_list(&g.p1.unwrap_or_default().to_array())
        )
    }
    fn answer(&self, g: &Givens) -> Answer {
        Answer::quat(rotation(g))
    }
    fn hints(&self, _: &Givens) -> Vec<String> {
        vec![
            "Lift each point onto the ball: inside the unit circle, v = (x, y, √(1 − x² − y²)); outside, on the rim.".to_owned(),
            "The rotation is v₁·v₀* of the lifted points as pure quaternions: (v₀·v₁, v₀ × v₁), which turns by twice the arc from v₀ to v₁."
                .to_owned(),
        ]
    }
    fn mistakes(&self, g: &Givens) -> Vec<(Mistake, Answer)> {
        let right = rotation(g);
        let (axis, angle) = quat::to_axis_angle(right);
        let half = quat::from_axis_angle(axis, 0.5 * angle).unwrap_or(DQuat::IDENTITY);
        vec![(ARC_NOT_DOUBLED, Answer::quat(half)), (CONJUGATE, conjugate(right)), (SCALAR_LAST, scalar_last(right))]
    }
}
