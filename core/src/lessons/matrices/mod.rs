//! The camera-matrices lesson: the frustum in the world, the probe p traced through view,
//! clip and normalized device coordinates, and the NDC cube in the hypersphere's place.

pub mod clip;
pub mod keys;
pub mod model;
pub mod ndc;
pub mod params;
pub mod report;
pub mod scene;

use glam::DVec2;

use crate::display::DisplayList;
use crate::json::Json;
use crate::state::{Animation, Info, Keys, Lesson, State};
use crate::view::{View, ViewKind};

/// The lesson (its hooks are below; the registry holds it).
pub struct Matrices;

pub use keys::NAME;

const INFO: Info = Info {
    name: NAME,
    title: "Camera matrices",
    summary: "Projection and view: the frustum, clip space and NDC",
    text: "The view matrix is the inverse of the camera's world transform, V = Rᵀ·T(−eye), so the two multiply to the identity. \
The projection maps the frustum to the cube [−1, 1]³ (OpenGL's depth, as in the lecture); WebGPU wants depth in [0, 1], one more matrix away. \
Move the probe p and change fov, aspect, near and far: the NDC view follows p through view space, clip space and the divide by w.",
    state: "lesson=matrices&model=polar&polar=-55,25,5&fov=50&near=1&far=8",
    // The probe walks across the frustum, leaving NDC's cube at both sides.
    animation: Animation { state: "lesson=matrices&model=polar&polar=-55,25,5&fov=50&near=1&far=8", spec: "probe.x=-3..3" },
    key_states: &[
        ("frustum", "lesson=matrices&model=polar&polar=-55,25,5&fov=50&near=1&far=8"),
        ("probe-outside", "lesson=matrices&model=polar&polar=-55,25,5&fov=50&near=1&far=8&probe=3,0.5,4"),
        ("probe-near", "lesson=matrices&model=polar&polar=-55,25,5&fov=50&near=1&far=8&probe=-3.2,1.8,2.2"),
    ],
}
.kept();

impl Lesson for Matrices {
    fn info(&self) -> &'static Info {
        &INFO
    }
    fn keys(&self) -> &'static Keys {
        &keys::KEYS
    }
    fn report(&self, state: &State, fields: &mut Vec<(&'static str, Json)>) {
        fields.push(("matrices", report::report(state).to_json()));
    }
    fn world(&self, state: &State, list: &mut DisplayList, _caption: &mut Vec<String>) {
        list.extend(scene::world_extras(state));
    }
    fn camera(&self, state: &State, list: &mut DisplayList) {
        list.extend(scene::camera_extras(state));
    }
    fn sphere_view(&self) -> ViewKind {
        ViewKind::Ndc
    }
    fn view(&self, state: &State, kind: ViewKind, size: DVec2) -> Option<View> {
        (kind == ViewKind::Ndc).then(|| ndc::ndc_view(state, size))
    }
}
