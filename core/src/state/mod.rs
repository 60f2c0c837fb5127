//! The demo state: everything that determines a picture, and its one text format.
//!
//! The same string is the URL hash of the page, the CLI's STATE argument and the definition
//! of a snapshot: `key=value&key=value`, e.g. `model=euler&euler=30,90,0&order=YXZ`.
//! [`State::parse`] validates it into a [`State`], [`State::to_string`] prints the canonical
//! form (fixed key order, defaults left out, shortest exact numbers), and the two are inverse:
//! `parse(s.to_string()) == s` for every state and `parse(c).to_string() == c` for every
//! canonical string. See [`keys`] for the keys (`hypercam keys` prints their table).

use glam::{DQuat, DVec3};

pub use crate::arcball::ArcballSettings;
pub use crate::camera::Lens;
use crate::camera::Pose;
use crate::euler::{Euler, EulerOrder};
use crate::interp::{self, Method, Way};
use crate::lessons::arcball::model::BallDrag;
use crate::polar::Polar;

mod error;
pub mod key;
pub mod keys;
pub mod lesson;
pub mod limits;
pub mod params;
pub mod shown;
pub use crate::exact::{format as format_number, parse as parse_number};
pub mod parse;
pub mod print;

pub use error::{Problem, StateError, Warning};
pub use key::{Form, Key, Keys, Number};
pub use lesson::{Animation, Info, Lesson};
pub use params::{Family, Params};

/// How the camera's orientation is given: the lecture's three spherical camera models.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Rotation {
    /// The orientation quaternion itself (unit; its sign is kept: q and -q are two states).
    Quat(DQuat),
    /// Three intrinsic Euler angles in degrees, about the axes of the state's `order`.
    Euler { deg: [f64; 3] },
    /// Azimuth and elevation in degrees, and the radius (the distance to the center).
    Polar { azimuth: f64, elevation: f64, radius: f64 },
}

impl Rotation {
    /// The model's name in the state format.
    #[must_use]
    pub fn model(&self) -> &'static str {
        match self {
            Rotation::Quat(_) => "quat",
            Rotation::Euler { .. } => "euler",
            Rotation::Polar { .. } => "polar",
        }
    }

    /// The orientation this model gives (Euler angles read in `order`).
    #[must_use]
    pub fn orientation(&self, order: EulerOrder) -> DQuat {
        match *self {
            Rotation::Quat(q) => q,
            Rotation::Euler { deg } => Euler { order, angles: deg.map(f64::to_radians) }.to_quat(),
            Rotation::Polar { azimuth, elevation, radius } => {
                Polar { azimuth: azimuth.to_radians(), elevation: elevation.to_radians(), radius }.orientation()
            }
        }
    }
}

/// An interpolation between two key orientations; when present it drives the camera.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Interp {
    pub a: DQuat,
    pub b: DQuat,
    /// In [0, 1].
    pub t: f64,
    /// Which interpolant the camera follows (all three are reported).
    pub method: Method,
    pub way: Way,
}

impl Interp {
    /// The interpolated quaternion by `method` (the naive lerp is not unit).
    #[must_use]
    pub fn value(&self, method: Method) -> DQuat {
        interp::interpolate(method, self.a, self.b, self.t, self.way)
    }
}

/// Everything that determines a picture of the demo.
#[derive(Clone, Debug, PartialEq)]
pub struct State {
    /// The lesson the state is in (`lesson=`), one of [`crate::lessons::LESSONS`].
    pub lesson: Option<&'static dyn Lesson>,
    pub rotation: Rotation,
    /// The Euler order: the Euler model's angles are in it, and every model reports its
    /// orientation's Euler angles in it.
    pub order: EulerOrder,
    /// The point the camera orbits and looks at (the polar model's center).
    pub target: DVec3,
    /// The distance from the target for the quaternion and Euler models (polar has its radius).
    pub dist: f64,
    pub interp: Option<Interp>,
    pub lens: Lens,
    /// The orientation of the observer of the hypersphere view (to turn S³'s picture).
    pub sphere: DQuat,
    /// Recent orientations, oldest first, drawn as a fading path on the hypersphere.
    pub trail: Vec<DQuat>,
    pub arcball: ArcballSettings,
    /// An arcball drag (`p0`, `p1`, quaternion model only): the camera is `q` followed by it.
    pub ball_drag: Option<BallDrag>,
    /// The values of its families of keys, one value a family: its lesson's parameters (the
    /// probe, q1 and q2, the turn, the replay), each of a type of the lesson's own, read with
    /// `params.get::<T>()`; and, later, a family's that belongs to no lesson.
    pub params: Params,
    /// How it is shown: views, panel, scale, theme (no number of the report depends on it).
    pub presentation: crate::presentation::Presentation,
}

/// The default orientation of the hypersphere view's observer: a little from the right and
/// above, so the i, j, k axes all read as 3D.
#[must_use]
pub fn default_sphere_view() -> DQuat {
    Polar { azimuth: 30f64.to_radians(), elevation: 20f64.to_radians(), radius: 1.0 }.orientation()
}

impl Default for State {
    fn default() -> State {
        State {
            lesson: None,
            rotation: Rotation::Quat(DQuat::IDENTITY),
            order: EulerOrder::default(),
            target: DVec3::ZERO,
            dist: keys::DEFAULT_DIST,
            interp: None,
            lens: Lens::default(),
            sphere: default_sphere_view(),
            trail: Vec::new(),
            arcball: ArcballSettings::default(),
            ball_drag: None,
            params: Params::default(),
            presentation: crate::presentation::Presentation::default(),
        }
    }
}

impl State {
    /// The camera's orientation: the interpolant when interpolating (normalized, since the
    /// naive lerp leaves the sphere), else the rotation model's; then a lesson's motion
    /// (the turn, the replay) on top. Every view, the report and the app read it here.
    #[must_use]
    pub fn orientation(&self) -> DQuat {
        let q = match &self.interp {
            Some(i) => crate::quat::normalize(i.value(i.method)).unwrap_or(i.a),
            None => {
                let q0 = self.rotation.orientation(self.order);
                match self.ball_drag {
                    Some(d) => d.orientation(q0, self.arcball),
                    None => q0,
                }
            }
        };
        match self.lesson {
            Some(l) => l.orientation(self, q),
            None => q,
        }
    }

    /// Its lesson's motion (the turn, the replay) stopped where it is not: the caller folds the
    /// orientation it gave into the model's values ([`State::with_model`], [`State::with_orientation`]).
    pub fn fold_motion(&mut self) {
        if let Some(l) = self.lesson {
            l.fold_motion(self);
        }
    }

    /// Whether its lesson's motion turns the camera away from the rotation model's values now
    /// (then the values shown are read off the orientation, not the model's own).
    #[must_use]
    pub fn moving(&self) -> bool {
        self.lesson.is_some_and(|l| l.moves(self))
    }

    /// Whether the state is in the lesson named `name`.
    #[must_use]
    pub fn lesson_is(&self, name: &str) -> bool {
        self.lesson.is_some_and(|l| l.info().name == name)
    }

    /// The distance from eye to target.
    #[must_use]
    pub fn distance(&self) -> f64 {
        match self.rotation {
            Rotation::Polar { radius, .. } if self.interp.is_none() => radius,
            _ => self.dist,
        }
    }

    /// The camera's pose: orbiting the target at [`State::distance`], looking at it.
    #[must_use]
    pub fn pose(&self) -> Pose {
        Pose::orbit(self.target, self.orientation(), self.distance())
    }

    /// This state converted to another rotation model, keeping the orientation (polar cannot
    /// hold a roll: it is dropped, and returned so the caller can say so). The camera's eye
    /// stays where it is: converting to polar takes the current distance as radius.
    #[must_use]
    pub fn with_model(&self, model: &str) -> (State, f64) {
        let q = self.orientation();
        let mut next = self.clone();
        next.interp = None;
        // The drag is folded into q: keeping it would apply it twice.
        next.ball_drag = None;
        // A motion is folded into the new model's values.
        next.fold_motion();
        let mut dropped_roll = 0.0;
        next.rotation = match model {
            "euler" => {
                let e = Euler::from_quat(q, self.order).euler;
                Rotation::Euler { deg: e.angles.map(f64::to_degrees) }
            }
            "polar" => {
                let (p, roll) = Polar::from_quat(q, self.distance());
                dropped_roll = roll;
                Rotation::Polar { azimuth: p.azimuth.to_degrees(), elevation: p.elevation.to_degrees(), radius: p.radius }
            }
            _ => Rotation::Quat(q),
        };
        // Polar keeps its distance in its radius; `dist` stays at its default there so that the
        // state has one canonical form.
        next.dist = if model == "polar" { State::default().dist } else { self.distance() };
        (next, dropped_roll)
    }
}

impl State {
    /// This state with the camera turned to the orientation `q` (unit) in its own model, as a
    /// drag, a key or a gesture sets it: an interpolation becomes a free quaternion, a held
    /// arcball drag and a lesson's motion are folded in (`q` is the orientation they gave), and
    /// the polar model keeps what it can (the eye and the view direction; the roll is dropped),
    /// at the same distance. The orientation it already has changes nothing: not a press that
    /// has not moved, not a pinch without a twist, not the last digit of a polar angle re-read
    /// from q.
    #[must_use]
    pub fn with_orientation(&self, q: DQuat) -> State {
        if q == self.orientation() {
            return self.clone();
        }
        let mut next = self.clone();
        next.fold_motion();
        if next.interp.is_some() {
            next = next.with_model("quat").0;
        }
        next.ball_drag = None;
        next.rotation = match next.rotation {
            Rotation::Quat(_) => Rotation::Quat(q),
            rotation => {
                // Through the quaternion model at the same distance (the polar radius is the
                // distance: without it the camera would go back to `dist`).
                let mut s = next.clone();
                s.dist = next.distance();
                s.rotation = Rotation::Quat(q);
                s.with_model(rotation.model()).0.rotation
            }
        };
        next
    }
}

/// A parsed state and what was ignored on the way.
#[derive(Clone, Debug, PartialEq)]
pub struct Parsed {
    pub state: State,
    pub warnings: Vec<Warning>,
}

impl std::fmt::Display for State {
    /// The canonical state string.
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&print::print(self))
    }
}

#[cfg(test)]
pub(crate) mod tests;
