//! Observers: the fixed cameras through which the world and the hypersphere are seen.

use glam::{DMat4, DQuat, DVec3, DVec4};

use crate::camera::{Pose, perspective_gl};

/// The vertical field of view of the observers (a mild telephoto, little distortion).
pub const FOV_DEG: f64 = 38.0;

/// An observer looking at `center` with orientation `q`, far enough that a ball of `radius`
/// around the center fills about `fill` of the smaller side of a picture of `aspect`.
/// `band` keeps a strip of the picture free for the caption: a fraction of the height at the
/// top (positive) or the bottom (negative), into which the framed ball does not reach.
/// Returns the observer's pose and (the lecture's) projection matrix.
#[must_use]
pub fn observer(q: DQuat, center: DVec3, radius: f64, fill: f64, aspect: f64, band: f64) -> (Pose, DMat4) {
    let half_fov = (0.5 * FOV_DEG.to_radians()).tan();
    // The half-angle that binds is the vertical one on a wide picture, the horizontal on a tall.
    let half = half_fov * aspect.min(1.0);
    // A ball of radius r at distance d spans an angle asin(r/d): solve tan(asin(r/d)) = fill·half.
    let angle = (fill * half).atan();
    let dist = radius / angle.sin();
    let pose = Pose::orbit(center, q, dist);
    let near = (dist - 4.0 * radius).max(0.02 * dist);
    let far = dist + 4.0 * radius;
    (pose, band_matrix(band) * perspective_gl(FOV_DEG.to_radians(), aspect, near, far))
}

/// Shrinks the picture by `1 - |f|` about the bottom (f > 0) or top (f < 0) edge, leaving a
/// band of `|f|` of the height free: in clip space `x' = (1-|f|) x`, `y' = (1-|f|) y - f w`.
fn band_matrix(f: f64) -> DMat4 {
    let k = 1.0 - f.abs();
    DMat4::from_cols(DVec4::new(k, 0.0, 0.0, 0.0), DVec4::new(0.0, k, 0.0, 0.0), DVec4::new(0.0, 0.0, 1.0, 0.0), DVec4::new(0.0, -f, 0.0, 1.0))
}
