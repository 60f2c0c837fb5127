//! Camera matrices: the lecture's perspective projection and the view matrix.
//!
//! The projection that is shown and reported is the lecture's (OpenGL's): the view frustum is
//! mapped to the cube `[-1, 1]³`, a point on the near plane to NDC z = -1 and on the far plane
//! to +1. WebGPU and wgpu want z in `[0, 1]`; [`GL_TO_ZERO_ONE`] is the one explicit matrix
//! between the two, so both renderers can use the same projection and say which one they use.
//!
//! The view matrix "transforms the world by the inverse of the camera's position and
//! rotation": `V = (T(eye) R(q))⁻¹ = R(q)ᵀ T(-eye)`.

use glam::{DMat3, DMat4, DQuat, DVec3, DVec4};

use crate::quat;

/// The lecture's perspective projection (right-handed, looking down -Z, NDC z in `[-1, 1]`).
///
/// With `f = 1 / tan(fov_y / 2)`:
/// ```text
/// | f/aspect  0   0            0          |
/// | 0         f   0            0          |
/// | 0         0   (f+n)/(n-f)  2fn/(n-f)  |
/// | 0         0   -1           0          |
/// ```
/// (`f` in the third row is the far distance, not the focal factor.) Preconditions, which the
/// state format enforces: `0 < fov_y < π`, `aspect > 0`, `0 < near < far`, all finite.
#[must_use]
pub fn perspective_gl(fov_y: f64, aspect: f64, near: f64, far: f64) -> DMat4 {
    let f = 1.0 / (0.5 * fov_y).tan();
    let depth = near - far;
    DMat4::from_cols(
        DVec4::new(f / aspect, 0.0, 0.0, 0.0),
        DVec4::new(0.0, f, 0.0, 0.0),
        DVec4::new(0.0, 0.0, (far + near) / depth, -1.0),
        DVec4::new(0.0, 0.0, 2.0 * far * near / depth, 0.0),
    )
}

/// Maps OpenGL clip space (z/w in `[-1, 1]`) to WebGPU/Direct3D clip space (z/w in `[0, 1]`):
/// `z' = (z + w) / 2`, x, y and w unchanged.
pub const GL_TO_ZERO_ONE: DMat4 =
    DMat4::from_cols(DVec4::new(1.0, 0.0, 0.0, 0.0), DVec4::new(0.0, 1.0, 0.0, 0.0), DVec4::new(0.0, 0.0, 0.5, 0.0), DVec4::new(0.0, 0.0, 0.5, 1.0));

/// The same frustum with depth to `[0, 1]`, as wgpu wants it: `GL_TO_ZERO_ONE * perspective_gl`.
#[must_use]
pub fn perspective_zero_one(fov_y: f64, aspect: f64, near: f64, far: f64) -> DMat4 {
    GL_TO_ZERO_ONE * perspective_gl(fov_y, aspect, near, far)
}

/// Where a camera orbiting `target` at distance `dist` with orientation `q` sits:
/// `eye = target + q (0, 0, d)` (the camera looks down its -Z, so at the target).
#[must_use]
pub fn orbit_eye(target: DVec3, q: DQuat, dist: f64) -> DVec3 {
    target + quat::rotate(q, DVec3::new(0.0, 0.0, dist))
}

/// A camera's placement: its orientation (camera-local to world) and its eye position.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Pose {
    pub orientation: DQuat,
    pub eye: DVec3,
}

impl Pose {
    /// The pose of a camera orbiting `target` at distance `dist`, looking at it.
    #[must_use]
    pub fn orbit(target: DVec3, q: DQuat, dist: f64) -> Pose {
        Pose { orientation: q, eye: orbit_eye(target, q, dist) }
    }

    /// The camera's world transform `T(eye) R(q)`: camera-local points to world points.
    #[must_use]
    pub fn world_from_camera(&self) -> DMat4 {
        let r = quat::to_matrix(self.orientation);
        DMat4::from_cols(r.x_axis.extend(0.0), r.y_axis.extend(0.0), r.z_axis.extend(0.0), self.eye.extend(1.0))
    }

    /// The view matrix, the inverse of [`Pose::world_from_camera`], written out as
    /// `Rᵀ T(-eye)`: the inverse of a rotation is its transpose, so no general inversion is
    /// needed (and none of its rounding).
    #[must_use]
    pub fn view(&self) -> DMat4 {
        let rt: DMat3 = quat::to_matrix(self.orientation).transpose();
        let t = -(rt * self.eye);
        DMat4::from_cols(rt.x_axis.extend(0.0), rt.y_axis.extend(0.0), rt.z_axis.extend(0.0), t.extend(1.0))
    }

    /// The camera's local axes in world space: right (+X), up (+Y), back (+Z; it looks down -Z).
    #[must_use]
    pub fn axes(&self) -> [DVec3; 3] {
        let r = quat::to_matrix(self.orientation);
        [r.x_axis, r.y_axis, r.z_axis]
    }
}

/// The classic look-at view matrix, built from an eye, a point to look at and an up vector.
/// Used as an independent check of [`Pose::view`]; `None` when the view direction is zero or
/// parallel to `up` (the degeneracy of the polar camera at its poles).
#[must_use]
pub fn look_at(eye: DVec3, center: DVec3, up: DVec3) -> Option<DMat4> {
    let back = (eye - center).try_normalize()?;
    let right = up.cross(back).try_normalize()?;
    let true_up = back.cross(right);
    let rt = DMat3::from_cols(right, true_up, back).transpose();
    let t = -(rt * eye);
    Some(DMat4::from_cols(rt.x_axis.extend(0.0), rt.y_axis.extend(0.0), rt.z_axis.extend(0.0), t.extend(1.0)))
}

/// Rows of a 4x4 matrix, for display and JSON (glam stores columns).
#[must_use]
pub fn rows4(m: DMat4) -> [[f64; 4]; 4] {
    let t = m.transpose();
    [t.x_axis.to_array(), t.y_axis.to_array(), t.z_axis.to_array(), t.w_axis.to_array()]
}

/// Rows of a 3x3 matrix, for display and JSON.
#[must_use]
pub fn rows3(m: DMat3) -> [[f64; 3]; 3] {
    let t = m.transpose();
    [t.x_axis.to_array(), t.y_axis.to_array(), t.z_axis.to_array()]
}

/// The camera's lens: the inputs of the projection matrix.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Lens {
    /// Vertical field of view, degrees, in (0, 180).
    pub fov: f64,
    /// Width / height of the camera's image.
    pub aspect: f64,
    pub near: f64,
    pub far: f64,
}

impl Default for Lens {
    fn default() -> Lens {
        Lens { fov: 60.0, aspect: 1.5, near: 0.1, far: 100.0 }
    }
}

impl Lens {
    /// The lecture's projection matrix (OpenGL, depth to [-1, 1]).
    #[must_use]
    pub fn projection(&self) -> glam::DMat4 {
        perspective_gl(self.fov.to_radians(), self.aspect, self.near, self.far)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::test_util::{arb_unit_quat, arb_vec3, assert_close};
    use proptest::prelude::*;

    fn ndc(m: DMat4, p: DVec3) -> DVec3 {
        let c = m * p.extend(1.0);
        c.truncate() / c.w
    }

    #[test]
    fn near_plane_maps_to_minus_one_and_far_to_one() {
        let (n, f) = (0.1, 100.0);
        let p = perspective_gl(60f64.to_radians(), 1.5, n, f);
        assert_close([ndc(p, DVec3::new(0.0, 0.0, -n)).z], [-1.0], 1e-12);
        assert_close([ndc(p, DVec3::new(0.0, 0.0, -f)).z], [1.0], 1e-12);
        // The top edge of the frustum maps to y = 1.
        let top = (30f64.to_radians()).tan() * 2.0;
        assert_close([ndc(p, DVec3::new(0.0, top, -2.0)).y], [1.0], 1e-12);
        // And the right edge to x = 1.
        assert_close([ndc(p, DVec3::new(top * 1.5, 0.0, -2.0)).x], [1.0], 1e-12);
    }

    #[test]
    fn projections_equal_glam() {
        let (fov, a, n, f) = (50f64.to_radians(), 16.0 / 9.0, 0.25, 40.0);
        let gl = glam::dcamera::rh::proj::opengl::perspective(fov, a, n, f);
        assert_close(perspective_gl(fov, a, n, f).to_cols_array(), gl.to_cols_array(), 1e-14);
        let dx = glam::dcamera::rh::proj::directx::perspective(fov, a, n, f);
        assert_close(perspective_zero_one(fov, a, n, f).to_cols_array(), dx.to_cols_array(), 1e-14);
        let p = perspective_zero_one(fov, a, n, f);
        assert_close([ndc(p, DVec3::new(0.0, 0.0, -n)).z, ndc(p, DVec3::new(0.0, 0.0, -f)).z], [0.0, 1.0], 1e-12);
    }

    #[test]
    fn identity_camera_sits_on_plus_z_looking_at_the_target() {
        let pose = Pose::orbit(DVec3::ZERO, DQuat::IDENTITY, 5.0);
        assert_eq!(pose.eye, DVec3::new(0.0, 0.0, 5.0));
        assert_close((pose.view() * DVec3::ZERO.extend(1.0)).to_array(), [0.0, 0.0, -5.0, 1.0], 0.0);
    }

    proptest! {
        #[test]
        fn view_is_the_inverse_of_the_world_transform(q in arb_unit_quat(), eye in arb_vec3()) {
            let pose = Pose { orientation: q, eye };
            let product = pose.view() * pose.world_from_camera();
            assert_close(product.to_cols_array(), DMat4::IDENTITY.to_cols_array(), 1e-12);
            assert_close(pose.view().to_cols_array(), pose.world_from_camera().inverse().to_cols_array(), 1e-11);
        }

        #[test]
        fn view_equals_look_at(q in arb_unit_quat(), target in arb_vec3(), dist in 0.1..50.0f64) {
            let pose = Pose::orbit(target, q, dist);
            let up = pose.axes()[1];
            let reference = look_at(pose.eye, target, up).unwrap();
            assert_close(pose.view().to_cols_array(), reference.to_cols_array(), 1e-10);
            let glam = glam::dcamera::rh::view::look_at_mat4(pose.eye, target, up);
            assert_close(pose.view().to_cols_array(), glam.to_cols_array(), 1e-10);
        }

        #[test]
        fn target_is_straight_ahead(q in arb_unit_quat(), target in arb_vec3(), dist in 0.1..50.0f64) {
            let pose = Pose::orbit(target, q, dist);
            let v = pose.view() * target.extend(1.0);
            assert_close(v.to_array(), [0.0, 0.0, -dist, 1.0], 1e-11);
        }

        #[test]
        fn projection_is_finite(fov in 1.0..179.0f64, aspect in 0.1..10.0f64, near in 0.001..10.0f64, extra in 0.001..1000.0f64) {
            let m = perspective_gl(fov.to_radians(), aspect, near, near + extra);
            prop_assert!(m.is_finite());
            let z = ndc(m, DVec3::new(0.0, 0.0, -near)).z;
            prop_assert!((z + 1.0).abs() < 1e-6, "{}", z);
        }
    }
}
