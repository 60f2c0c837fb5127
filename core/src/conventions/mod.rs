//! One camera in every system's words (issue 22): the state's orientation (and, for a camera
//! system, its pose) as scipy, Eigen, three.js, Blender, Unity, ROS, OpenCV, COLMAP… write it.
//!
//! The lecture fixes one convention (right-handed, Y up, the camera looking down its −Z, q
//! turning camera-local vectors into the world, scalar first, Hamilton's product). A system
//! differs from it in up to four ways, each a number of [`System`]:
//! - its world: `basis` B (3×3) takes the lecture's world coordinates to the system's;
//! - its camera: `camera_axes` C holds the system's camera axes as columns, in the lecture's
//!   camera frame (a rotation system has none: C = Bᵀ, the same rotation written in its world);
//! - which way its stored transform goes (`direction`) and whether it multiplies row vectors;
//! - how it writes a quaternion (`quat_order`, and a reading that flips the product: JPL,
//!   MATLAB's frame rotation).
//!
//! The system's camera-to-world rotation is then `M = B·R·C`, R the lecture's. `matrix` is
//! always the column-vector form: M for `camera_to_world`, Mᵀ for `world_to_camera`;
//! `translation` is B·eye, or −matrix·B·eye. Everything here is computed from these rules, and
//! the tests hold each system's documented camera directions against them.

pub mod identify;
pub mod markdown;
pub mod read;
pub mod snippets;

use glam::{DMat3, DQuat, DVec3};

use crate::json::Json;
use crate::quat;
use crate::state::State;

pub use crate::systems::{Direction, EulerConvention, Kind, NAMES, QuatOrder, Reading, SYSTEMS, System, Vectors, find, from_rows, rows};

/// What a system writes for one state.
#[derive(Clone, Debug, PartialEq)]
pub struct Entry {
    pub system: &'static System,
    /// The stored rotation, column-vector form (M or Mᵀ).
    pub matrix: DMat3,
    /// Its quaternion in the system's reading ([`Reading`]), as a Hamilton `DQuat`; printed in
    /// the system's order.
    pub quat: DQuat,
    /// The stored translation (a camera system), in the system's world.
    pub translation: Option<DVec3>,
    /// The default Euler angles of the camera-to-world rotation M, degrees, in the order named.
    pub euler: Option<[f64; 3]>,
}

/// How `system` writes the camera of `state`.
#[must_use]
pub fn entry(system: &'static System, state: &State) -> Entry {
    let q = quat::normalize(state.orientation()).unwrap_or(DQuat::IDENTITY);
    let (b, c) = (system.b(), system.c());
    let m = b * quat::to_matrix(q) * c;
    // M's quaternion. For a rotation system M = B R Bᵀ is R about the axis B carries over (and
    // turned the other way in a mirrored world, det B = −1): (w, det B · B v), with q's sign.
    // For a camera, M's own quaternion, w ≥ 0.
    let q_m = match system.kind {
        Kind::Rotation => {
            let v = b.determinant().signum() * (b * DVec3::new(q.x, q.y, q.z));
            DQuat::from_xyzw(v.x, v.y, v.z, q.w)
        }
        Kind::Camera => positive(DQuat::from_mat3(&m).normalize()),
    };
    let matrix = match system.direction {
        Direction::CameraToWorld => m,
        Direction::WorldToCamera => m.transpose(),
    };
    let quat = system.stored(q_m);
    let translation = (system.kind == Kind::Camera).then(|| {
        let eye = b * state.pose().eye;
        match system.direction {
            Direction::CameraToWorld => eye,
            Direction::WorldToCamera => -(matrix * eye),
        }
    });
    let euler = system.euler.map(|e| e.degrees(q_m));
    Entry { system, matrix, quat, translation, euler }
}

/// `q` or `−q`, whichever has `w ≥ 0` (the first nonzero component positive when `w = 0`).
fn positive(q: DQuat) -> DQuat {
    let first = [q.w, q.x, q.y, q.z].into_iter().find(|c| *c != 0.0).unwrap_or(1.0);
    if first < 0.0 { -q } else { q }
}

impl Entry {
    /// The quaternion of the camera-to-world rotation M (Hamilton's reading).
    #[must_use]
    pub fn camera_to_world_quat(&self) -> DQuat {
        self.system.camera_to_world(self.quat)
    }

    /// The camera's centre in the system's world (B·eye); the origin for a rotation system.
    #[must_use]
    pub fn centre(&self) -> DVec3 {
        match (self.translation, self.system.direction) {
            (None, _) => DVec3::ZERO,
            (Some(t), Direction::CameraToWorld) => t,
            (Some(t), Direction::WorldToCamera) => -(self.matrix.transpose() * t),
        }
    }

    /// The stored rotation as a Rodrigues vector (OpenCV's `rvec`): its axis times its angle,
    /// radians, the angle in [0, π].
    #[must_use]
    pub fn rodrigues(&self) -> DVec3 {
        let q = DQuat::from_mat3(&self.matrix).normalize();
        let (axis, angle) = quat::to_axis_angle(positive(q));
        axis * angle
    }

    /// The pose as a line of COLMAP's `images.txt`: `IMAGE_ID QW QX QY QZ TX TY TZ CAMERA_ID
    /// NAME`, the image and camera numbered 1.
    #[must_use]
    pub fn colmap_line(&self) -> String {
        let (t, q, n) = (self.translation.unwrap_or_default(), self.quat, snippets::n);
        format!("1 {} {} {} {} {} {} {} 1 image.png", n(q.w), n(q.x), n(q.y), n(q.z), n(t.x), n(t.y), n(t.z))
    }

    /// The CLI's object (`hypercam conventions`): `name`, `kind`, `quat`, `quat_order`, `matrix`
    /// (rows), `translation` (a camera; null for a rotation), `direction`, `vectors`, `basis`,
    /// `camera_axes`, `euler` (null or `{order, intrinsic, deg, signs}`), `world`, `camera`, and
    /// with the feature `snippets`, `language` and `snippet` (code that builds it in that system
    /// and prints `matrix` and `translation`).
    #[must_use]
    pub fn to_json(&self) -> Json {
        let s = self.system;
        let euler = match (s.euler, self.euler) {
            (Some(e), Some(deg)) => Json::obj([
                ("order", Json::Str(e.order.name().to_owned())),
                ("intrinsic", Json::Bool(e.intrinsic)),
                ("deg", Json::nums(&deg)),
                ("signs", Json::nums(&e.signs)),
            ]),
            _ => Json::Null,
        };
        #[cfg_attr(not(feature = "snippets"), allow(unused_mut))]
        let mut fields = vec![
            ("name", Json::Str(s.name.to_owned())),
            ("kind", Json::Str(s.kind.name().to_owned())),
            ("quat", Json::nums(&s.quat_order.components(self.quat))),
            ("quat_order", Json::Str(s.quat_order.name().to_owned())),
            ("matrix", Json::rows(&rows(self.matrix))),
            ("translation", self.translation.map_or(Json::Null, |t| Json::nums(&t.to_array()))),
            ("direction", Json::Str(s.direction.name().to_owned())),
            ("vectors", Json::Str(s.vectors.name().to_owned())),
            ("basis", Json::rows(&s.basis)),
            ("camera_axes", Json::rows(&rows(s.c()))),
            ("euler", euler),
            ("world", Json::Str(s.world.to_owned())),
            ("camera", Json::Str(s.camera.to_owned())),
        ];
        #[cfg(feature = "snippets")]
        {
            let snippet = snippets::snippet(self);
            fields.push(("language", Json::Str(snippet.language.to_owned())));
            fields.push(("snippet", Json::Str(snippet.code)));
        }
        Json::obj(fields)
    }
}

/// `hypercam conventions STATE`: `{"conventions": [...]}`, every system in the table's order.
#[must_use]
pub fn all_json(state: &State) -> Json {
    Json::obj([("conventions", Json::Arr(SYSTEMS.iter().map(|s| entry(s, state).to_json()).collect()))])
}

#[cfg(test)]
mod tests;
