//! A view: a display list, the camera it is seen through and its caption; and where on the
//! picture it goes. The scene builders make them, both renderers draw them.

use glam::DMat4;

use crate::display::{DisplayList, Rgba};
use crate::theme::Palette;
use crate::viewport::{Rect, Viewport};

/// The three pictures of the demo.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum ViewKind {
    /// The world from an observer: the subject, and the camera drawn in it.
    World,
    /// What the camera itself sees.
    Camera,
    /// The same camera with its quaternion negated (lesson `doublecover`): the same picture.
    CameraMinus,
    /// A `reach` exercise's target: what the camera sees once it is turned onto it.
    Target,
    /// The camera's orientation as a point of S³, stereographically projected.
    Hypersphere,
    /// The camera-matrices lesson: the scene in normalized device coordinates, the cube [−1, 1]³.
    Ndc,
    /// The arcball lesson's ball, an overlay on the world view (transparent, ball units).
    Ball,
    /// An exercise's card in a picture: text only, in a band below the views (`scene::card`).
    /// It takes no view's place: `views=` does not choose it.
    Card,
}

impl ViewKind {
    /// The place of a picture it takes (one of `views=`'s words): a lesson's own view stands
    /// where a shared one would (the NDC cube in the hypersphere's, the −q camera beside q's,
    /// the ball over the world). A new view kind says here whose place it takes.
    #[must_use]
    pub const fn place(self) -> ViewKind {
        match self {
            ViewKind::World | ViewKind::Ball => ViewKind::World,
            ViewKind::Camera | ViewKind::CameraMinus | ViewKind::Target => ViewKind::Camera,
            ViewKind::Hypersphere | ViewKind::Ndc => ViewKind::Hypersphere,
            ViewKind::Card => ViewKind::Card,
        }
    }

    #[must_use]
    pub const fn name(self) -> &'static str {
        match self {
            ViewKind::World => "world",
            ViewKind::Camera => "camera",
            ViewKind::CameraMinus => "camera-minus",
            ViewKind::Target => "target",
            ViewKind::Hypersphere => "hypersphere",
            ViewKind::Ndc => "ndc",
            ViewKind::Ball => "ball",
            ViewKind::Card => "card",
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
    /// The palette the view was built in: the renderers take their own colours and strokes
    /// (captions, ring fills, ring widths) from it, so they match the list's.
    pub palette: &'static Palette,
    /// Lines of text for a corner of the view: its title, then the numbers it shows.
    pub caption: Vec<String>,
    pub caption_corner: Corner,
}

/// A corner of a view, for its caption.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Corner {
    TopLeft,
    BottomLeft,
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
