//! The givens of an exercise: each one a kind may use, named as the lecture names it. A
//! kind fills in the ones it uses; written-out givens (`ex_…=` keys) arrive with only those
//! set.

use glam::{DQuat, DVec2, DVec3};

use crate::euler::EulerOrder;
use crate::interp::Way;
use crate::json::Json;
use crate::quat;

/// Every given a kind may use; `None` where it is not given (or not used).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Givens {
    /// Three Euler angles, degrees, in `order`.
    pub euler: Option<[f64; 3]>,
    pub order: Option<EulerOrder>,
    /// The rotations are about the fixed (world) axes: extrinsic. Intrinsic otherwise.
    pub extrinsic: Option<bool>,
    /// A unit quaternion (the rotation of `euler` and `matrix`).
    pub q: Option<DQuat>,
    /// A product's two factors (unit).
    pub q1: Option<DQuat>,
    pub q2: Option<DQuat>,
    /// An interpolation's keys (unit), its parameter and its way.
    pub a: Option<DQuat>,
    pub b: Option<DQuat>,
    pub t: Option<f64>,
    pub way: Option<Way>,
    /// An axis as written (not necessarily unit: normalizing it is the student's job) and an
    /// angle in degrees.
    pub axis: Option<DVec3>,
    pub angle: Option<f64>,
    /// An arcball drag's press and current points, ball coordinates.
    pub p0: Option<DVec2>,
    pub p1: Option<DVec2>,
    /// A world point to take to NDC, and the camera that looks at it: orbiting `target` at
    /// `dist` with the orientation `q`, its lens `fov` (degrees, vertical), `aspect`, `near`,
    /// `far`.
    pub probe: Option<DVec3>,
    pub target: Option<DVec3>,
    pub dist: Option<f64>,
    pub fov: Option<f64>,
    pub aspect: Option<f64>,
    pub near: Option<f64>,
    pub far: Option<f64>,
}

impl Givens {
    /// The givens of `self`, each taken from `written` where it says so.
    #[must_use]
    pub fn or_written(self, written: &Givens) -> Givens {
        Givens {
            euler: written.euler.or(self.euler),
            order: written.order.or(self.order),
            extrinsic: written.extrinsic.or(self.extrinsic),
            q: written.q.or(self.q),
            q1: written.q1.or(self.q1),
            q2: written.q2.or(self.q2),
            a: written.a.or(self.a),
            b: written.b.or(self.b),
            t: written.t.or(self.t),
            way: written.way.or(self.way),
            axis: written.axis.or(self.axis),
            angle: written.angle.or(self.angle),
            p0: written.p0.or(self.p0),
            p1: written.p1.or(self.p1),
            probe: written.probe.or(self.probe),
            target: written.target.or(self.target),
            dist: written.dist.or(self.dist),
            fov: written.fov.or(self.fov),
            aspect: written.aspect.or(self.aspect),
            near: written.near.or(self.near),
            far: written.far.or(self.far),
        }
    }

    /// The report's `givens`: the ones set, quaternions `[w, x, y, z]`, angles in degrees.
    #[must_use]
    pub fn to_json(&self) -> Json {
        let q = |q: DQuat| Json::nums(&quat::to_wxyz(q));
        let mut out: Vec<(&str, Json)> = Vec::new();
        if let Some(e) = self.euler {
            out.push(("euler", Json::nums(&e)));
        }
        if let Some(o) = self.order {
            out.push(("order", Json::Str(o.name().to_owned())));
        }
        if self.extrinsic == Some(true) {
            out.push(("extrinsic", Json::Bool(true)));
        }
        for (name, v) in [("q", self.q), ("q1", self.q1), ("q2", self.q2), ("a", self.a), ("b", self.b)] {
            if let Some(v) = v {
                out.push((name, q(v)));
            }
        }
        if let Some(t) = self.t {
            out.push(("t", Json::Num(t)));
        }
        if let Some(w) = self.way {
            out.push(("way", Json::Str(w.name().to_owned())));
        }
        if let Some(a) = self.axis {
            out.push(("axis", Json::nums(&a.to_array())));
        }
        if let Some(a) = self.angle {
            out.push(("angle", Json::Num(a)));
        }
        for (name, p) in [("p0", self.p0), ("p1", self.p1)] {
            if let Some(p) = p {
                out.push((name, Json::nums(&p.to_array())));
            }
        }
        for (name, p) in [("probe", self.probe), ("target", self.target)] {
            if let Some(p) = p {
                out.push((name, Json::nums(&p.to_array())));
            }
        }
        for (name, x) in [("dist", self.dist), ("fov", self.fov), ("aspect", self.aspect), ("near", self.near), ("far", self.far)] {
            if let Some(x) = x {
                out.push((name, Json::Num(x)));
            }
        }
        Json::obj(out)
    }
}
