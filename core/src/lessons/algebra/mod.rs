//! The quaternion-algebra lesson: two quaternions q₁, q₂ as typed (`q1=`, `q2=`), their
//! products both ways, the table of units, and q₁ composed with the camera in either frame.

pub mod keys;
pub mod model;
pub mod report;
pub mod scene;

use glam::DVec3;

use crate::display::DisplayList;
use crate::json::Json;
use crate::state::{Animation, Info, Keys, Lesson, State};

/// The lesson (its hooks are below; the registry holds it).
pub struct Algebra;

pub use keys::NAME;

const INFO: Info = Info {
    name: NAME,
    title: "Quaternion algebra",
    summary: "Length, dot, conjugate, products: why ij ≠ ji",
    text: "i, j and k are imaginary units: i² = j² = k² = ijk = −1, ij = k, jk = i, ki = j, and kj = −i (the lecture's slide says −j). \
Multiplication is non-commutative, not anti-commutative: q₁q₂ − q₂q₁ = 2(0, v₁ × v₂), so two products agree exactly when the vector parts are parallel. \
Only a unit quaternion gives a rotation matrix by the lecture's formula: normalize first.",
    // The default pair q1 = 1 + i, q2 = 1 + j, and the camera turned 120° about (−1, −1, 0),
    // where q1 in the world frame and in its own frame put it in two clearly different places.
    state: "lesson=algebra&q=0.5,-0.6123724356957945,-0.6123724356957945,0",
    // q2 grows an i component: the two products part.
    animation: Animation { state: "lesson=algebra&q=0.5,-0.6123724356957945,-0.6123724356957945,0", spec: "q2.x=0..1" },
    key_states: &[
        ("opening", "lesson=algebra&q=0.5,-0.6123724356957945,-0.6123724356957945,0"),
        // q2 = i: parallel to the vector part of q1 = 1 + i, so the two products are one point.
        ("commuting", "lesson=algebra&q=0.5,-0.6123724356957945,-0.6123724356957945,0&q2=0,1,0,0"),
    ],
}
.kept();

impl Lesson for Algebra {
    fn info(&self) -> &'static Info {
        &INFO
    }
    fn keys(&self) -> &'static Keys {
        &keys::KEYS
    }
    fn report(&self, state: &State, fields: &mut Vec<(&'static str, Json)>) {
        fields.push(("algebra", report::report(state).to_json()));
    }
    fn world(&self, state: &State, list: &mut DisplayList, caption: &mut Vec<String>) {
        scene::world(state, list, caption);
    }
    fn sphere(&self, state: &State, list: &mut DisplayList, axes: [DVec3; 3]) {
        scene::sphere(state, list, axes);
    }
    fn sphere_caption(&self, state: &State, caption: &mut Vec<String>) {
        scene::sphere_caption(state, caption);
    }
}
