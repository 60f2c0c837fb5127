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
pub mod snippets;
pub mod systems;

use glam::{DMat3, DQuat, DVec3};

use crate::euler::{Euler, EulerOrder};
use crate::json::Json;
use crate::quat;
use crate::state::State;

pub use systems::SYSTEMS;

/// Whether a system stores a rotation alone or a camera's pose.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Kind {
    Rotation,
    Camera,
}

/// Which way the stored transform goes.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Direction {
    CameraToWorld,
    WorldToCamera,
}

/// Whether the system's matrices multiply column vectors (`M v`) or row vectors (`v M`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Vectors {
    Column,
    Row,
}

/// The order a system writes a quaternion's components in.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum QuatOrder {
    Wxyz,
    Xyzw,
}

/// How a system reads a quaternion as a rotation matrix.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Reading {
    /// Hamilton's, the lecture's: `quat` is the quaternion of `matrix`.
    Hamilton,
    /// The product flipped (JPL) or the frame rotated instead of the point (MATLAB's
    /// `'frame'`): the system's matrix of `quat` is Hamilton's transposed, so `quat` is the
    /// Hamilton quaternion of `matrixᵀ`.
    Transposed,
}

/// A system's default Euler angles: the order, whether each rotation is about the turned axes
/// (intrinsic) or the fixed ones, and the sign of each of its angles against the right-hand
/// rule's (Unreal's roll and pitch turn the other way: −1).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct EulerConvention {
    pub order: EulerOrder,
    pub intrinsic: bool,
    pub signs: [f64; 3],
}

/// A system: how it writes a rotation or a camera (see the module's rules).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct System {
    /// Its name in `conv=` and the CLI (`scipy`, `opencv`…).
    pub name: &'static str,
    pub kind: Kind,
    /// B: the lecture's world coordinates to the system's, rows first.
    pub basis: [[f64; 3]; 3],
    /// C: the system's camera axes as columns, in the lecture's camera frame, rows first; `None`
    /// for a rotation system (C = Bᵀ).
    pub camera_axes: Option<[[f64; 3]; 3]>,
    pub direction: Direction,
    pub vectors: Vectors,
    pub quat_order: QuatOrder,
    pub reading: Reading,
    /// Its default Euler angles, where it has them.
    pub euler: Option<EulerConvention>,
    /// Its world in words: the axes and the handedness.
    pub world: &'static str,
    /// Its camera's own axes in words (a rotation system: what its rotation turns).
    pub camera: &'static str,
}

/// A 3×3 matrix from its rows.
#[must_use]
pub fn from_rows(rows: [[f64; 3]; 3]) -> DMat3 {
    DMat3::from_cols_array_2d(&rows).transpose()
}

/// A 3×3 matrix's rows.
#[must_use]
pub fn rows(m: DMat3) -> [[f64; 3]; 3] {
    m.transpose().to_cols_array_2d()
}

impl System {
    /// B.
    #[must_use]
    pub fn b(&self) -> DMat3 {
        from_rows(self.basis)
    }

    /// C (Bᵀ for a rotation system).
    #[must_use]
    pub fn c(&self) -> DMat3 {
        self.camera_axes.map_or_else(|| self.b().transpose(), from_rows)
    }
}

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

/// The system named `name`.
#[must_use]
pub fn find(name: &str) -> Option<&'static System> {
    SYSTEMS.iter().find(|s| s.name == name)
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
    // The quaternion whose matrix in the system's reading is `matrix`.
    let stored = match system.direction {
        Direction::CameraToWorld => q_m,
        Direction::WorldToCamera => q_m.conjugate(),
    };
    let quat = match system.reading {
        Reading::Hamilton => stored,
        Reading::Transposed => stored.conjugate(),
    };
    let translation = (system.kind == Kind::Camera).then(|| {
        let eye = b * state.pose().eye;
        match system.direction {
            Direction::CameraToWorld => eye,
            Direction::WorldToCamera => -(matrix * eye),
        }
    });
    let euler = system.euler.map(|e| euler_degrees(q_m, e));
    Entry { system, matrix, quat, translation, euler }
}

/// `q` or `−q`, whichever has `w ≥ 0` (the first nonzero component positive when `w = 0`).
fn positive(q: DQuat) -> DQuat {
    let first = [q.w, q.x, q.y, q.z].into_iter().find(|c| *c != 0.0).unwrap_or(1.0);
    if first < 0.0 { -q } else { q }
}

/// The Euler angles of `q` in `e`'s order, degrees, in the order named. Extrinsic A, B, C (about
/// the fixed axes, A first) is `R = R_C R_B R_A`: intrinsic C, B, A, its angles reversed.
fn euler_degrees(q: DQuat, e: EulerConvention) -> [f64; 3] {
    let order = if e.intrinsic { e.order } else { e.order.reversed() };
    let mut a = Euler::from_quat(q, order).euler.angles.map(f64::to_degrees);
    if !e.intrinsic {
        a.reverse();
    }
    // A system's own angle is the right-hand one times its sign; −0 is written 0.
    [0, 1, 2].map(|i| if a[i] == 0.0 { 0.0 } else { e.signs[i] * a[i] })
}

impl Kind {
    #[must_use]
    pub fn name(self) -> &'static str {
        match self {
            Kind::Rotation => "rotation",
            Kind::Camera => "camera",
        }
    }
}

impl Direction {
    #[must_use]
    pub fn name(self) -> &'static str {
        match self {
            Direction::CameraToWorld => "camera_to_world",
            Direction::WorldToCamera => "world_to_camera",
        }
    }
}

impl Vectors {
    #[must_use]
    pub fn name(self) -> &'static str {
        match self {
            Vectors::Column => "column",
            Vectors::Row => "row",
        }
    }
}

impl QuatOrder {
    #[must_use]
    pub fn name(self) -> &'static str {
        match self {
            QuatOrder::Wxyz => "wxyz",
            QuatOrder::Xyzw => "xyzw",
        }
    }

    /// `q`'s components in this order.
    #[must_use]
    pub fn components(self, q: DQuat) -> [f64; 4] {
        match self {
            QuatOrder::Wxyz => [q.w, q.x, q.y, q.z],
            QuatOrder::Xyzw => [q.x, q.y, q.z, q.w],
        }
    }
}

impl Entry {
    /// The quaternion of the camera-to-world rotation M (Hamilton's reading).
    #[must_use]
    pub fn camera_to_world_quat(&self) -> DQuat {
        let stored = match self.system.reading {
            Reading::Hamilton => self.quat,
            Reading::Transposed => self.quat.conjugate(),
        };
        match self.system.direction {
            Direction::CameraToWorld => stored,
            Direction::WorldToCamera => stored.conjugate(),
        }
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
    /// `camera_axes`, `euler` (null or `{order, intrinsic, deg, signs}`), `world`, `camera`, `language`
    /// and `snippet` (code that builds it in that system and prints `matrix` and `translation`).
    #[must_use]
    pub fn to_json(&self) -> Json {
        let s = self.system;
        let snippet = snippets::snippet(self);
        let euler = match (s.euler, self.euler) {
            (Some(e), Some(deg)) => Json::obj([
                ("order", Json::Str(e.order.name().to_owned())),
                ("intrinsic", Json::Bool(e.intrinsic)),
                ("deg", Json::nums(&deg)),
                ("signs", Json::nums(&e.signs)),
            ]),
            _ => Json::Null,
        };
        Json::obj([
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
            ("language", Json::Str(snippet.language.to_owned())),
            ("snippet", Json::Str(snippet.code)),
        ])
    }
}

/// `hypercam conventions STATE`: `{"conventions": [...]}`, every system in the table's order.
#[must_use]
pub fn all_json(state: &State) -> Json {
    Json::obj([("conventions", Json::Arr(SYSTEMS.iter().map(|s| entry(s, state).to_json()).collect()))])
}

#[cfg(test)]
mod tests;
