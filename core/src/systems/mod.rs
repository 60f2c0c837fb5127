//! The systems of conventions (issue 22): how scipy, Eigen, three.js, Blender, OpenCV, COLMAP…
//! write a rotation or a camera: a system's kind, world, camera, which way its transform goes,
//! how it writes a quaternion and its Euler angles, and the table of them ([`table`]). Plain
//! data, so the state format can name a system (`conv=`) without what computes with it
//! ([`crate::conventions`]).

pub mod table;

pub use table::{NAMES, SYSTEMS, find};

use glam::{DMat3, DQuat};

use crate::euler::{Euler, EulerOrder};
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

    /// The order in words.
    #[must_use]
    pub fn words(self) -> &'static str {
        match self {
            QuatOrder::Wxyz => "w, x, y, z: the scalar first",
            QuatOrder::Xyzw => "x, y, z, w: the scalar last",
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

    /// The quaternion of components `c` in this order (the inverse of [`QuatOrder::components`];
    /// not normalized).
    #[must_use]
    pub fn quat(self, c: [f64; 4]) -> DQuat {
        let [a, b, c, d] = c;
        match self {
            QuatOrder::Wxyz => DQuat::from_xyzw(b, c, d, a),
            QuatOrder::Xyzw => DQuat::from_xyzw(a, b, c, d),
        }
    }

    /// The components' names in this order.
    #[must_use]
    pub fn letters(self) -> [&'static str; 4] {
        match self {
            QuatOrder::Wxyz => ["w", "x", "y", "z"],
            QuatOrder::Xyzw => ["x", "y", "z", "w"],
        }
    }
}

impl EulerConvention {
    /// The Euler angles of `q` in this convention, degrees, in the order named. Extrinsic A, B,
    /// C (about the fixed axes, A first) is `R = R_C R_B R_A`: intrinsic C, B, A, its angles
    /// reversed.
    #[must_use]
    pub fn degrees(&self, q: DQuat) -> [f64; 3] {
        let order = if self.intrinsic { self.order } else { self.order.reversed() };
        let mut a = Euler::from_quat(q, order).euler.angles.map(f64::to_degrees);
        if !self.intrinsic {
            a.reverse();
        }
        // A system's own angle is the right-hand one times its sign; −0 is written 0.
        [0, 1, 2].map(|i| if a[i] == 0.0 { 0.0 } else { self.signs[i] * a[i] })
    }

    /// The rotation of the angles `deg` (degrees, in the order named) in this convention: the
    /// inverse of [`EulerConvention::degrees`].
    #[must_use]
    pub fn quat(&self, deg: [f64; 3]) -> DQuat {
        let mut a = [0, 1, 2].map(|i| (self.signs[i] * deg[i]).to_radians());
        let order = if self.intrinsic { self.order } else { self.order.reversed() };
        if !self.intrinsic {
            a.reverse();
        }
        Euler { order, angles: a }.to_quat()
    }
}

impl System {
    /// The quaternion this system stores for a camera-to-world rotation M of quaternion `m`
    /// (Hamilton's): `m`, or its conjugate for a world-to-camera transform, conjugated again
    /// where its reading is Hamilton's transposed.
    #[must_use]
    pub fn stored(&self, m: DQuat) -> DQuat {
        let stored = match self.direction {
            Direction::CameraToWorld => m,
            Direction::WorldToCamera => m.conjugate(),
        };
        match self.reading {
            Reading::Hamilton => stored,
            Reading::Transposed => stored.conjugate(),
        }
    }

    /// The camera-to-world quaternion M of the quaternion `stored` this system stores: the
    /// inverse of [`System::stored`] (each step is its own inverse).
    #[must_use]
    pub fn camera_to_world(&self, stored: DQuat) -> DQuat {
        self.stored(stored)
    }
}
