//! Where a view's picture goes on the canvas, and the matrix that puts every point on the
//! same pixel as the core's [`Viewport`] (which the labels use).
//!
//! egui paints a callback into the viewport `ViewportInPixels::from_points(rect)`: the
//! rectangle in device px, ROUNDED to whole pixels and clamped to the canvas. The picture is
//! rendered at exactly that size. The core maps NDC to the exact (unrounded) rectangle:
//! `px = x0 + (ndc + 1) / 2 * W`, `py = y0 + (1 - ndc_y) / 2 * H` (device px, y down).
//! Rewritten as NDC of the rounded viewport (left `l`, top `t`, size `w x h`):
//!
//! ```text
//! x' = ndc_x * W / w + (2 (x0 - l) + W) / w - 1
//! y' = ndc_y * H / h + 1 - (2 (y0 - t) + H) / h
//! ```
//!
//! an affine map of NDC, applied in clip space as `x' = sx x + tx w` (so it commutes with
//! the perspective divide). It is at most a fraction of a pixel, but it makes the GPU's
//! points land where the labels point.
//!
//! [`Viewport`]: hypercam_core::viewport::Viewport

use bytemuck::{Pod, Zeroable};
use eframe::egui;
use glam::{DMat4, DVec3, DVec4};

/// One view's entry of the uniform array of `scene.wgsl` (`Frame`), 128 bytes.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq, Pod, Zeroable)]
pub struct FrameUniform {
    pub clip_from_world: [[f32; 4]; 4],
    pub viewport: [f32; 2],
    pub scale: f32,
    pub pad: f32,
    /// The eye in the same clip space (for the depth bias).
    pub eye_clip: [f32; 4],
    /// The view's clip space to the shared target's, `(sx, sy, tx, ty)`: see [`FrameUniform::placed`].
    pub to_target: [f32; 4],
    /// The view's region of the target, device px (x, y, width, height; top-left origin):
    /// the fragments outside it are discarded.
    pub region: [f32; 4],
}

impl FrameUniform {
    /// This uniform for the view drawn at `origin`, `size` (device px, top-left origin) of a
    /// target of `target` px, all views in one draw. The viewport is the whole target, so
    /// the view's NDC square goes to its region by an affine map applied in clip space (it
    /// commutes with the perspective divide, as in [`Placement`]):
    ///
    /// ```text
    /// x' = x * w / W + c_w * ((2 x0 + w) / W - 1)
    /// y' = y * h / H + c_w * (1 - (2 y0 + h) / H)
    /// ```
    ///
    /// which is what a viewport of exactly the region did, and a fragment shader test takes the
    /// place of its scissor (a quad's antialiasing margin reaches past the view's edge).
    #[must_use]
    pub fn placed(self, origin: [u32; 2], size: [u32; 2], target: [u32; 2]) -> FrameUniform {
        let [x0, y0, w, h] = [origin[0], origin[1], size[0], size[1]].map(f64::from);
        let (big_w, big_h) = (f64::from(target[0]), f64::from(target[1]));
        let to_target = [w / big_w, h / big_h, (2.0 * x0 + w) / big_w - 1.0, 1.0 - (2.0 * y0 + h) / big_h];
        FrameUniform { to_target: to_target.map(|v| v as f32), region: [x0, y0, w, h].map(|v| v as f32), ..self }
    }
}

/// A view's place on the canvas for one frame.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Placement {
    /// The picture's size in device px (egui's rounded viewport).
    pub size: [u32; 2],
    pub uniform: FrameUniform,
}

impl Placement {
    /// The placement of `rect` (egui points) with `pixels_per_point` on a canvas of
    /// `screen_px`, for `clip_from_world` in wgpu's depth `[0, 1]` and the eye at world
    /// point `eye`. `None` when nothing of it would be visible (empty, off the canvas, not
    /// finite) or the matrix is not finite in f32.
    #[must_use]
    pub fn new(rect: egui::Rect, pixels_per_point: f32, screen_px: [u32; 2], clip_from_world: DMat4, eye: DVec3) -> Option<Placement> {
        if !(rect.is_finite() && pixels_per_point.is_finite() && pixels_per_point > 0.0) {
            return None;
        }
        let vp = egui::epaint::ViewportInPixels::from_points(&rect, pixels_per_point, screen_px);
        if vp.width_px <= 0 || vp.height_px <= 0 {
            return None;
        }
        let s = f64::from(pixels_per_point);
        let (x0, y0) = (f64::from(rect.min.x) * s, f64::from(rect.min.y) * s);
        let (big_w, big_h) = (f64::from(rect.width()) * s, f64::from(rect.height()) * s);
        let (l, t) = (f64::from(vp.left_px), f64::from(vp.top_px));
        let (w, h) = (f64::from(vp.width_px), f64::from(vp.height_px));
        let (sx, tx) = (big_w / w, (2.0 * (x0 - l) + big_w) / w - 1.0);
        let (sy, ty) = (big_h / h, 1.0 - (2.0 * (y0 - t) + big_h) / h);
        let adjust = DMat4::from_cols(
            DVec4::new(sx, 0.0, 0.0, 0.0),
            DVec4::new(0.0, sy, 0.0, 0.0),
            DVec4::new(0.0, 0.0, 1.0, 0.0),
            DVec4::new(tx, ty, 0.0, 1.0),
        );
        let m = adjust * clip_from_world;
        let eye_clip = (m * eye.extend(1.0)).as_vec4();
        let m = m.as_mat4();
        if !(m.is_finite() && eye_clip.is_finite()) {
            return None;
        }
        let size = [vp.width_px as u32, vp.height_px as u32];
        let uniform = FrameUniform {
            clip_from_world: m.to_cols_array_2d(),
            viewport: [size[0] as f32, size[1] as f32],
            scale: pixels_per_point,
            pad: 0.0,
            eye_clip: eye_clip.to_array(),
            to_target: [1.0, 1.0, 0.0, 0.0],
            region: [0.0, 0.0, size[0] as f32, size[1] as f32],
        };
        Some(Placement { size, uniform })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use bytemuck::Zeroable;
    use glam::DVec2;
    use hypercam_core::camera::{GL_TO_ZERO_ONE, Pose, perspective_gl};
    use hypercam_core::viewport::{Rect, Viewport};

    #[test]
    fn points_land_on_the_cores_pixels() {
        let proj = perspective_gl(1.0, 1.5, 0.1, 100.0);
        let view = Pose::orbit(DVec3::ZERO, glam::DQuat::from_rotation_y(0.3), 5.0).view();
        let rect = egui::Rect::from_min_size(egui::pos2(10.3, 20.7), egui::vec2(300.4, 200.2));
        for ppp in [1.0f32, 1.5, 2.0] {
            let p = Placement::new(rect, ppp, [2000, 2000], GL_TO_ZERO_ONE * proj * view, DVec3::ZERO).unwrap();
            let vp = egui::epaint::ViewportInPixels::from_points(&rect, ppp, [2000, 2000]);
            let core = Viewport::new(proj, view, Rect::new(10.3, 20.7, 300.4, 200.2).scaled(f64::from(ppp)));
            let m = glam::Mat4::from_cols_array_2d(&p.uniform.clip_from_world).as_dmat4();
            for world in [DVec3::ZERO, DVec3::new(1.0, 0.5, -0.3), DVec3::new(-1.2, 0.8, 0.9)] {
                let c = m * world.extend(1.0);
                let ndc = c.truncate().truncate() / c.w;
                let px = DVec2::new(
                    f64::from(vp.left_px) + (ndc.x + 1.0) * 0.5 * f64::from(vp.width_px),
                    f64::from(vp.top_px) + (1.0 - ndc.y) * 0.5 * f64::from(vp.height_px),
                );
                let want = core.project(world).unwrap().px;
                assert!((px - want).length() < 1e-3, "{ppp}: {px} vs {want}");
            }
        }
    }

    #[test]
    fn a_view_placed_in_the_target_lands_where_a_viewport_of_its_region_would_put_it() {
        // A view of 300x200 px at (500, 40) of a 1000x600 target: the corners of its NDC
        // square and its centre, at several w (the map is applied before the divide).
        let u = FrameUniform::zeroed().placed([500, 40], [300, 200], [1000, 600]);
        assert_eq!(u.region, [500.0, 40.0, 300.0, 200.0]);
        let [sx, sy, tx, ty] = u.to_target.map(f64::from);
        for (ndc, want_px) in [([-1.0, 1.0], [500.0, 40.0]), ([1.0, -1.0], [800.0, 240.0]), ([0.0, 0.0], [650.0, 140.0])] {
            for w in [1.0, 0.5, 7.0] {
                let (x, y) = (ndc[0] * w, ndc[1] * w);
                let target_ndc = [(x * sx + w * tx) / w, (y * sy + w * ty) / w];
                // The target's NDC to its framebuffer px (y down), as the rasterizer maps them.
                let px = [(target_ndc[0] + 1.0) / 2.0 * 1000.0, (1.0 - target_ndc[1]) / 2.0 * 600.0];
                assert!((px[0] - want_px[0]).abs() < 1e-3 && (px[1] - want_px[1]).abs() < 1e-3, "{ndc:?} at w {w}: {px:?}, not {want_px:?}");
            }
        }
    }

    #[test]
    fn empty_or_odd_rects_are_skipped() {
        let m = DMat4::IDENTITY;
        assert!(Placement::new(egui::Rect::from_min_size(egui::pos2(0.0, 0.0), egui::vec2(0.0, 10.0)), 1.0, [100, 100], m, DVec3::ZERO).is_none());
        assert!(Placement::new(egui::Rect::from_min_size(egui::pos2(200.0, 0.0), egui::vec2(10.0, 10.0)), 1.0, [100, 100], m, DVec3::ZERO).is_none());
        assert!(
            Placement::new(egui::Rect::from_min_size(egui::pos2(0.0, 0.0), egui::vec2(10.0, 10.0)), f32::NAN, [100, 100], m, DVec3::ZERO).is_none()
        );
        assert!(
            Placement::new(egui::Rect::from_min_size(egui::pos2(0.0, 0.0), egui::vec2(10.0, 10.0)), 1.0, [100, 100], DMat4::NAN, DVec3::ZERO)
                .is_none()
        );
    }
}
