//! Views of a state: what each shows (a display list) and through which camera.

use glam::DMat4;

use crate::display::{DisplayList, Rgba};
use crate::viewport::{Rect, Viewport};

mod camera_body;
pub mod layout;
mod observer;
mod shapes;
pub mod sphere;
pub mod subject;
mod world;

pub use camera_body::camera_body;
pub use layout::{ViewChoice, build, default_scale, layout, panels};
pub use sphere::hypersphere_view;
pub use world::{camera_view, world_view};

/// The three pictures of the demo.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum ViewKind {
    /// The world from an observer: the subject, and the camera drawn in it.
    World,
    /// What the camera itself sees.
    Camera,
    /// The camera's orientation as a point of S³, stereographically projected.
    Hypersphere,
}

impl ViewKind {
    #[must_use]
    pub const fn name(self) -> &'static str {
        match self {
            ViewKind::World => "world",
            ViewKind::Camera => "camera",
            ViewKind::Hypersphere => "hypersphere",
        }
    }
}

/// A display list and the camera it is seen through.
#[derive(Clone, Debug, PartialEq)]
pub struct View {
    pub kind: ViewKind,
    pub list: DisplayList,
    /// World to view space.
    pub view: DMat4,
    /// The lecture's OpenGL projection (depth to `[-1, 1]`).
    pub projection: DMat4,
    pub background: Rgba,
}

impl View {
    /// This view drawn into `rect`.
    #[must_use]
    pub fn viewport(&self, rect: Rect) -> Viewport {
        Viewport::new(self.projection, self.view, rect)
    }
}

/// A view and where on the picture it goes.
#[derive(Clone, Debug, PartialEq)]
pub struct Panel {
    pub view: View,
    pub rect: Rect,
}
