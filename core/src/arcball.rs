//! Shoemake's arcball and the lecture's screen-as-full-rotations mapping.
//! HELPER-OWNED STUB: replaced by the full implementation.

use glam::{DQuat, DVec2, DVec3};

use crate::axis::Axis;

/// How a drag becomes a rotation.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum Mapping {
    #[default]
    Shoemake,
    /// The lecture's: the width and the height of the view are each a full turn.
    Screen,
}

/// An optional axis a drag is constrained to.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum Constraint {
    #[default]
    Free,
    /// An axis of the camera (view space: X right, Y up, Z towards the viewer).
    Camera(Axis),
    /// An axis of the body being looked at (the world axes, as seen at the press).
    Body(Axis),
}

/// The ball on screen, in pixels (top-left origin, y down).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Ball {
    pub center: DVec2,
    pub radius: f64,
}

/// One drag, from its press to wherever the pointer is now.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Drag {
    pub ball: Ball,
    pub mapping: Mapping,
    pub constraint: Constraint,
    /// The camera orientation at the press.
    pub start: DQuat,
    /// The press point, pixels.
    pub press: DVec2,
    /// The view's size in pixels (for the screen mapping).
    pub view_size: DVec2,
}

impl Ball {
    /// A screen point lifted onto the unit sphere, in view space (x right, y up, z towards the
    /// viewer); a point outside the ball goes to its rim.
    #[must_use]
    pub fn lift(&self, p: DVec2) -> DVec3 {
        let _ = p;
        todo!()
    }
}

impl Drag {
    /// The rotation of the scene in view space from the press to `p`: `q = p1 p0*`.
    #[must_use]
    pub fn scene_rotation(&self, p: DVec2) -> DQuat {
        let _ = p;
        todo!()
    }

    /// The camera orientation with the pointer at `p`.
    #[must_use]
    pub fn orientation_at(&self, p: DVec2) -> DQuat {
        let _ = p;
        todo!()
    }
}
