//! Views of a state: what each shows (a display list) and through which camera.

use glam::DMat4;

use crate::display::{DisplayList, Rgba};
use crate::viewport::{Rect, Viewport};

mod camera_body;
pub mod caption;
mod gimbal;
pub mod layout;
mod lesson_algebra;
pub mod lesson_arcball;
mod lesson_doublecover;
mod lesson_euler_replay;
pub mod lesson_matrices;
pub mod lesson_polar;
pub mod lesson_slerp;
pub mod ndc;
mod observer;
mod shapes;
pub mod sphere;
pub mod subject;
mod world;

pub use camera_body::camera_body;
pub use gimbal::gimbal_rings;
pub use layout::{build, default_scale, frame, layout, panels, pixel_scale};
pub use sphere::hypersphere_view;
pub use world::{camera_view, world_view};

/// The three pictures of the demo.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum ViewKind {
    /// The world from an observer: the subject, and the camera drawn in it.
    World,
    /// What the camera itself sees.
    Camera,
    /// The same camera with its quaternion negated (lesson `doublecover`): the same picture.
    CameraMinus,
    /// The camera's orientation as a point of S³, stereographically projected.
    Hypersphere,
    /// The camera-matrices lesson: the scene in normalized device coordinates, the cube [−1, 1]³.
    Ndc,
    /// The arcball lesson's ball, an overlay on the world view (transparent, ball units).
    Ball,
}

impl ViewKind {
    #[must_use]
    pub const fn name(self) -> &'static str {
        match self {
            ViewKind::World => "world",
            ViewKind::Camera => "camera",
            ViewKind::CameraMinus => "camera-minus",
            ViewKind::Hypersphere => "hypersphere",
            ViewKind::Ndc => "ndc",
            ViewKind::Ball => "ball",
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::display::Marker;
    use crate::hypersphere::{self, Stereo};
    use crate::state::tests::arb_state;
    use crate::test_util::state;
    use proptest::prelude::*;

    #[test]
    fn the_q_point_is_drawn_at_its_stereographic_image() {
        let s = state("q=0.5,0.5,0.5,0.5");
        let v = hypersphere_view(&s, glam::DVec2::new(500.0, 500.0));
        let Stereo::Finite(want) = hypersphere::stereographic(s.orientation()) else { panic!() };
        let q = v.list.points.iter().find(|p| p.marker == Marker::Disc && p.color == crate::theme::Q).unwrap();
        assert!((q.p - want).length() < 1e-15);
        // And -q, as a ring, at -s/|s|².
        let anti = v.list.points.iter().find(|p| p.marker == Marker::Ring).unwrap();
        assert!((anti.p + want / want.length_squared()).length() < 1e-12);
    }

    #[test]
    fn minus_one_is_said_in_words_not_drawn() {
        let v = hypersphere_view(&state("q=-1,0,0,0"), glam::DVec2::new(500.0, 500.0));
        assert!(v.list.labels.iter().any(|l| l.text.contains("infinity")));
        assert!(v.list.is_finite());
    }

    #[test]
    fn the_camera_view_is_the_states_camera() {
        let s = state("q=1,2,3,4&fov=40&aspect=2");
        let v = camera_view(&s);
        assert_eq!(v.view, s.pose().view());
        assert_eq!(v.projection, s.lens.projection());
    }

    proptest! {
        #[test]
        fn every_view_of_every_state_is_finite(s in arb_state(), w in 64u32..2000, h in 64u32..2000) {
            for views in ["", "views=camera", "views=world,camera", "views=camera,hypersphere"] {
                let mut s = s.clone();
                s.presentation.views = crate::state::State::parse(views).unwrap().state.presentation.views;
                let panels = panels(&s, w, h, 1.0);
                for p in &panels {
                    prop_assert!(p.view.list.is_finite(), "{} {:?}", s, p.view.kind);
                    prop_assert!(p.view.view.is_finite() && p.view.projection.is_finite());
                    prop_assert!(p.rect.w > 0.0 && p.rect.h > 0.0);
                }
            }
        }
    }
}
