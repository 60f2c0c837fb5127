//! The lesson of camera matrices: one world point, the probe, followed through every space of
//! the pipeline, and the check that the view matrix undoes the camera's world transform.
//!
//! ```text
//! world p ──V──▶ view v = V·p ──P──▶ clip c = P·v = (x, y, z, w)
//!         ──÷w──▶ NDC (x/w, y/w, z/w) ∈ [−1, 1]³ when inside the frustum
//!         ──▶ depth (z/w + 1)/2 ∈ [0, 1] (WebGPU) and window pixels of the camera image
//! ```
//!
//! For the lecture's projection `w = −v.z`, the distance in front of the eye: a point behind
//! the eye (or in the eye's plane) has `w ≤ 0` and no NDC. Dividing by a negative `w` would
//! flip it through the centre of the picture, and by zero give infinities, so the trace says
//! so instead ([`Trace::ndc`] is `None`) and no NaN or infinity is ever reported.
//!
//! The WebGPU depth is computed by the core's [`GL_TO_ZERO_ONE`], the very matrix the wgpu
//! renderer uses, and the tests check that it equals `(z + 1)/2` of the lecture's depth.

use glam::{DMat4, DVec2, DVec3, DVec4};

use crate::camera::{GL_TO_ZERO_ONE, Lens, Pose};
use crate::viewport::{Rect, Viewport};

/// The probe of the state format's `probe=` before it is moved: a little above, right of and
/// in front of the target, inside the frustum of the lesson's opening state (tested), so it
/// shows at once, off the picture's centre so that its NDC x and y are not zero.
pub const DEFAULT_PROBE: DVec3 = DVec3::new(1.2, 1.0, 0.6);

/// The largest `|coordinate|` of a probe: far beyond any frustum the lens sliders make, small
/// enough that every number of its trace stays a sane size.
pub const PROBE_LIMIT: f64 = 1000.0;

/// The height in pixels of the camera image the probe's window pixels are given in; its width
/// is `aspect` times this (the lecture's viewport transform of an image of that size).
pub const IMAGE_HEIGHT: f64 = 1080.0;

/// The probe followed through the pipeline.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Trace {
    pub world: DVec3,
    /// `V·p` (w = 1: the view matrix is rigid).
    pub view: DVec3,
    /// `P·V·p`, the lecture's clip space (depth to `[−w, w]`).
    pub clip: DVec4,
    /// `P₀₁·V·p = GL_TO_ZERO_ONE·P·V·p`, WebGPU's clip space (depth to `[0, w]`).
    pub clip_zero_one: DVec4,
    /// `clip / w`; `None` when `w ≤ 0` (at or behind the eye: no perspective divide).
    pub ndc: Option<DVec3>,
    /// The WebGPU depth `clip_zero_one.z / w`; `None` with the NDC.
    pub depth_zero_one: Option<f64>,
    /// Where the probe lands on the camera image of [`image_size`], pixels from its top-left
    /// (x right, y down); `None` with the NDC. Outside `[0, w] × [0, h]` when off the picture.
    pub pixel: Option<DVec2>,
    /// Inside the view frustum: `w > 0` and `|x|, |y|, |z| ≤ w`, i.e. NDC in the cube.
    pub inside: bool,
}

impl Trace {
    /// Why the probe is not on the picture, in a few words (`None` when it is).
    #[must_use]
    pub fn outside_reason(&self) -> Option<&'static str> {
        let c = self.clip;
        if c.w <= 0.0 {
            Some("behind the eye (w ≤ 0)")
        } else if c.z < -c.w {
            Some("nearer than the near plane")
        } else if c.z > c.w {
            Some("beyond the far plane")
        } else if c.x.abs() > c.w || c.y.abs() > c.w {
            Some("outside the field of view")
        } else {
            None
        }
    }
}

/// The camera image the probe's pixels refer to: `IMAGE_HEIGHT` tall, with the lens' aspect.
#[must_use]
pub fn image_size(lens: &Lens) -> DVec2 {
    DVec2::new(lens.aspect * IMAGE_HEIGHT, IMAGE_HEIGHT)
}

/// The trace of world point `p` through a camera at `pose` with `lens`.
#[must_use]
pub fn trace(pose: &Pose, lens: &Lens, p: DVec3) -> Trace {
    let view_m = pose.view();
    let projection = lens.projection();
    let view = (view_m * p.extend(1.0)).truncate();
    let clip = projection * view.extend(1.0);
    let clip_zero_one = GL_TO_ZERO_ONE * clip;
    let divided = (clip.w > 0.0).then(|| clip.truncate() / clip.w);
    // A positive w can still be tiny enough to overflow the divide: only finite NDC is NDC.
    let ndc = divided.filter(|n| n.is_finite());
    let depth_zero_one = ndc.map(|_| clip_zero_one.z / clip_zero_one.w);
    let size = image_size(lens);
    // The viewport transform of the one place that maps NDC to pixels (y flips: pixels go down).
    let image = Viewport::new(projection, view_m, Rect::new(0.0, 0.0, size.x, size.y));
    let pixel = ndc.map(|n| image.ndc_to_px(n.truncate()));
    let w = clip.w;
    let inside = w > 0.0 && clip.x.abs() <= w && clip.y.abs() <= w && clip.z.abs() <= w;
    Trace { world: p, view, clip, clip_zero_one, ndc, depth_zero_one, pixel, inside }
}

/// The camera's world transform and the view matrix, multiplied.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Inverse {
    /// `M = T(eye)·R`: camera-local points to world points.
    pub camera_to_world: DMat4,
    /// `V = Rᵀ·T(−eye)`.
    pub view: DMat4,
    /// `V·M`, the identity up to rounding.
    pub product: DMat4,
    /// The largest `|(V·M − I)ᵢⱼ|`.
    pub max_deviation: f64,
}

/// `V·M` for a pose: the lecture's claim that the view matrix is the inverse of the camera's
/// world transform, checked by multiplying the two the core actually uses.
#[must_use]
pub fn inverse_check(pose: &Pose) -> Inverse {
    let camera_to_world = pose.world_from_camera();
    let view = pose.view();
    let product = view * camera_to_world;
    let max_deviation = (product - DMat4::IDENTITY).to_cols_array().iter().fold(0.0f64, |m, x| m.max(x.abs()));
    Inverse { camera_to_world, view, product, max_deviation }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::camera::rows4;
    use crate::state::State;
    use crate::test_util::{arb_unit_quat, arb_vec3, assert_close, state};
    use proptest::prelude::*;

    const OPENING: &str = "lesson=matrices&model=polar&polar=-55,25,5&fov=50&near=1&far=8";

    #[test]
    fn the_default_probe_is_inside_the_opening_frustum_and_off_centre() {
        let t = {
            let s = state(OPENING);
            trace(&s.pose(), &s.lens, DEFAULT_PROBE)
        };
        assert!(t.inside, "{t:?}");
        let n = t.ndc.unwrap();
        assert!(n.x.abs() > 0.1 && n.y.abs() > 0.1, "{n}");
    }

    #[test]
    fn the_target_is_at_the_centre_of_the_picture() {
        let s = state(OPENING);
        let t = trace(&s.pose(), &s.lens, s.target);
        assert_close(t.view.to_array(), [0.0, 0.0, -5.0], 1e-12);
        let n = t.ndc.unwrap();
        assert_close([n.x, n.y], [0.0, 0.0], 1e-12);
        // z_ndc = (f+n)/(f−n) − 2fn/((f−n)·d) at distance d = 5, near 1, far 8.
        assert!((n.z - (9.0 / 7.0 - 16.0 / 35.0)).abs() < 1e-12, "{}", n.z);
        // The centre of a 1620 x 1080 image (aspect 1.5).
        assert_close(t.pixel.unwrap().to_array(), [810.0, 540.0], 1e-9);
    }

    #[test]
    fn near_and_far_planes_map_to_the_ends_of_both_depth_ranges() {
        let s = state("lesson=matrices&fov=50&near=1&far=8");
        let pose = s.pose();
        let forward = -pose.axes()[2];
        for (d, gl, zero_one) in [(1.0, -1.0, 0.0), (8.0, 1.0, 1.0)] {
            let t = trace(&s.pose(), &s.lens, pose.eye + forward * d);
            assert!((t.ndc.unwrap().z - gl).abs() < 1e-12, "{t:?}");
            assert!((t.depth_zero_one.unwrap() - zero_one).abs() < 1e-12, "{t:?}");
            assert!(t.inside);
        }
        let t = trace(&s.pose(), &s.lens, pose.eye + forward * 0.5);
        assert_eq!(t.outside_reason(), Some("nearer than the near plane"));
        let t = trace(&s.pose(), &s.lens, pose.eye + forward * 9.0);
        assert_eq!(t.outside_reason(), Some("beyond the far plane"));
    }

    #[test]
    fn behind_the_eye_there_is_no_ndc_and_no_nan() {
        let s = state(OPENING);
        let pose = s.pose();
        for p in [pose.eye, pose.eye + pose.axes()[2] * 2.0, pose.eye + pose.axes()[0]] {
            let t = trace(&s.pose(), &s.lens, p);
            assert!(t.clip.w <= 1e-12, "{t:?}");
            assert!(t.ndc.is_none() && t.depth_zero_one.is_none() && t.pixel.is_none() && !t.inside);
            assert_eq!(t.outside_reason(), Some("behind the eye (w ≤ 0)"));
            assert!(t.clip.is_finite() && t.view.is_finite());
        }
    }

    #[test]
    fn the_corners_of_the_image_are_its_pixel_corners() {
        let s = state("lesson=matrices&fov=60&aspect=2&near=0.5&far=10");
        let pose = s.pose();
        let [right, up, back] = pose.axes();
        let half_h = 30f64.to_radians().tan();
        // The top-left corner of the frustum at distance 3 is pixel (0, 0); bottom right (w, h).
        let tl = pose.eye + 3.0 * (-back - 2.0 * half_h * right + half_h * up);
        let br = pose.eye + 3.0 * (-back + 2.0 * half_h * right - half_h * up);
        assert_close(trace(&s.pose(), &s.lens, tl).pixel.unwrap().to_array(), [0.0, 0.0], 1e-9);
        assert_close(trace(&s.pose(), &s.lens, br).pixel.unwrap().to_array(), [2160.0, 1080.0], 1e-9);
    }

    #[test]
    fn the_view_matrix_times_the_world_transform_is_the_identity_here() {
        let i = inverse_check(&state(OPENING).pose());
        assert!(i.max_deviation < 1e-15, "{}", i.max_deviation);
        assert_eq!(rows4(i.product)[3], [0.0, 0.0, 0.0, 1.0]);
    }

    proptest! {
        #[test]
        fn the_trace_agrees_with_glam(q in arb_unit_quat(), target in arb_vec3(), dist in 0.1..50.0f64, p in arb_vec3(),
                                      fov in 1.0..179.0f64, aspect in 0.1..10.0f64, near in 0.001..10.0f64, extra in 0.001..1000.0f64) {
            let mut s = State { rotation: crate::state::Rotation::Quat(q), target, dist, ..State::default() };
            s.lens = crate::state::Lens { fov, aspect, near, far: near + extra };
            let t = trace(&s.pose(), &s.lens, p);
            let pose = s.pose();
            // glam's own look-at and projections, independent of the core's matrices.
            let v = glam::dcamera::rh::view::look_at_mat4(pose.eye, target, pose.axes()[1]);
            let gl = glam::dcamera::rh::proj::opengl::perspective(fov.to_radians(), aspect, near, near + extra);
            let dx = glam::dcamera::rh::proj::directx::perspective(fov.to_radians(), aspect, near, near + extra);
            let scale = 1.0 + p.length() + pose.eye.length();
            let want_view = v * p.extend(1.0);
            assert_close(t.view.to_array(), want_view.truncate().to_array(), 1e-10 * scale);
            let want = gl * want_view;
            let k = 1e-9 * scale * (1.0 + gl.to_cols_array().iter().fold(0.0f64, |m, x| m.max(x.abs())));
            assert_close(t.clip.to_array(), want.to_array(), k);
            assert_close(t.clip_zero_one.to_array(), (dx * want_view).to_array(), k);
            // w is the distance in front of the eye.
            prop_assert!((t.clip.w + t.view.z).abs() <= 1e-12 * scale);
            if let (Some(n), Some(d)) = (t.ndc, t.depth_zero_one) {
                prop_assert!(t.clip.w > 0.0);
                // WebGPU's depth is the lecture's, moved from [−1, 1] to [0, 1].
                prop_assert!((d - (n.z + 1.0) / 2.0).abs() <= 1e-12 * (1.0 + n.z.abs()), "{} vs {}", d, n.z);
                prop_assert!(t.pixel.unwrap().is_finite());
            } else {
                prop_assert!(t.clip.w <= 0.0 || !(t.clip.truncate() / t.clip.w).is_finite());
                prop_assert!(!t.inside);
            }
        }

        #[test]
        fn inside_means_ndc_in_the_cube(q in arb_unit_quat(), p in arb_vec3(), fov in 5.0..150.0f64, near in 0.01..5.0f64, extra in 0.1..100.0f64) {
            let mut s = State { rotation: crate::state::Rotation::Quat(q), ..State::default() };
            s.lens = crate::state::Lens { fov, aspect: 1.5, near, far: near + extra };
            let t = trace(&s.pose(), &s.lens, p);
            match t.ndc {
                Some(n) => prop_assert_eq!(t.inside, n.abs().max_element() <= 1.0 && t.outside_reason().is_none()),
                None => prop_assert!(!t.inside && t.outside_reason().is_some()),
            }
            prop_assert_eq!(t.inside, t.outside_reason().is_none());
        }

        #[test]
        fn the_product_is_the_identity(q in arb_unit_quat(), eye in arb_vec3()) {
            let i = inverse_check(&Pose { orientation: q, eye });
            prop_assert!(i.max_deviation < 1e-12, "{}", i.max_deviation);
            assert_close(i.view.to_cols_array(), i.camera_to_world.inverse().to_cols_array(), 1e-11);
            // And the other way round: M·V is the identity too.
            assert_close((i.camera_to_world * i.view).to_cols_array(), DMat4::IDENTITY.to_cols_array(), 1e-12 * (1.0 + eye.length()));
        }
    }
}
