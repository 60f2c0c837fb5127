//! Shared test helpers: proptest strategies and an approximate assertion that prints both
//! values and the difference.

use glam::{DQuat, DVec3};
use proptest::prelude::*;

/// The state a test string names (the string is the test's own, so it parses).
#[track_caller]
pub fn state(s: &str) -> crate::state::State {
    crate::state::State::parse(s).unwrap_or_else(|e| panic!("{s}: {e}")).state
}

/// Panics (with both values and the worst difference) unless every component is within `eps`.
#[track_caller]
pub fn assert_close<const N: usize>(got: [f64; N], want: [f64; N], eps: f64) {
    let worst = got.iter().zip(&want).map(|(g, w)| (g - w).abs()).fold(0.0, f64::max);
    assert!(worst <= eps, "not within {eps:e}:\n   got {got:?}\n  want {want:?}\n  diff {worst:e}");
}

/// Any finite quaternion of moderate size, not too close to zero.
pub fn arb_quat() -> impl Strategy<Value = DQuat> {
    [-10.0..10.0f64, -10.0..10.0f64, -10.0..10.0f64, -10.0..10.0f64]
        .prop_map(|[x, y, z, w]| DQuat::from_xyzw(x, y, z, w))
        .prop_filter("not near zero", |q| q.length() > 1e-3)
}

/// A unit quaternion (both signs, all of S³).
pub fn arb_unit_quat() -> impl Strategy<Value = DQuat> {
    arb_quat().prop_map(|q| crate::quat::normalize(q).unwrap())
}

/// A unit vector.
pub fn arb_dir() -> impl Strategy<Value = DVec3> {
    [-1.0..1.0f64, -1.0..1.0f64, -1.0..1.0f64]
        .prop_map(DVec3::from_array)
        .prop_filter("not near zero", |v| v.length() > 1e-3)
        .prop_map(|v| v.normalize())
}

/// Any vector of moderate size.
pub fn arb_vec3() -> impl Strategy<Value = DVec3> {
    [-100.0..100.0f64, -100.0..100.0f64, -100.0..100.0f64].prop_map(DVec3::from_array)
}

/// A world view of `list` from a camera 5 units from the origin, pitched down a little (60°
/// vertical field of view, `aspect`), in the light palette on `background`: the renderers' tests
/// draw their hand-made lists through it.
pub fn view(list: crate::display::DisplayList, aspect: f64, background: crate::display::Rgba) -> crate::scene::View {
    let pose = crate::camera::Pose::orbit(DVec3::ZERO, DQuat::from_rotation_x(-0.3), 5.0);
    crate::scene::View {
        kind: crate::scene::ViewKind::World,
        list,
        view: pose.view(),
        projection: crate::camera::perspective_gl(60f64.to_radians(), aspect, 0.1, 100.0),
        background,
        palette: &crate::theme::LIGHT,
        caption: Vec::new(),
        caption_corner: crate::scene::Corner::TopLeft,
    }
}
