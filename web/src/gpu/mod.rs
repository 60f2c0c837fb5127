//! The wgpu renderer of the core's display lists, inside egui (paint callbacks).
//!
//! Each view is drawn in the three steps of egui-wgpu's callback protocol:
//! 1. `prepare` (before egui's render pass): the view's display list, already turned into
//!    f32 instance data ([`mesh`]), is handed to the [`renderer`] for this frame.
//! 2. `finish_prepare` (after every view's `prepare`): all the frame's views are drawn in one
//!    render pass into one offscreen target ([`target`]), each in its own region of it
//!    ([`atlas`]) of exactly its callback's size in device px: 4x MSAA colour and depth,
//!    resolved into one picture; two draws (opaque, translucent) for all the views. Triangles are depth-tested and written; segments become
//!    screen-space quads with round caps and points become disc or ring markers, all
//!    expanded in the vertex shader ([`scene.wgsl`](scene.wgsl)) so their widths are CSS px
//!    times devicePixelRatio.
//! 3. `paint` (inside egui's single-sampled pass, no depth): the view's region is copied into
//!    the viewport pixel for pixel ([`blit.wgsl`](blit.wgsl)); labels are then drawn by egui.
//!
//! Requirements on eframe's options: the defaults (`depth_buffer: 0`, `multisampling: 0`),
//! which is what the blit pipeline is built for.

use std::sync::Arc;

use eframe::{egui, egui_wgpu, wgpu};
use hypercam_core::camera::GL_TO_ZERO_ONE;
use hypercam_core::scene::{View, ViewKind};

mod atlas;
mod buffers;
mod console;
mod frame;
mod mesh;
mod pipeline;
mod renderer;
mod target;

use frame::Placement;
use mesh::Mesh;
use pipeline::{Pipelines, TargetSetup};
use renderer::Renderer;

/// Creates the pipelines once and stores them in egui-wgpu's callback resources.
///
/// Also routes wgpu errors that nothing else catches (egui's own) to the console instead of
/// wgpu's default handler, which panics and so stops the app for good.
pub fn install(render_state: &egui_wgpu::RenderState) {
    let device = &render_state.device;
    device.on_uncaptured_error(Arc::new(|e: wgpu::Error| console::warn(&format!("uncaptured wgpu error: {e}"))));
    let setup = TargetSetup::choose(&render_state.adapter);
    console::info(&format!(
        "canvas format {:?}, {} sample(s), depth {:?}, backend {:?}",
        render_state.target_format,
        setup.samples,
        setup.depth_format,
        render_state.adapter.get_info().backend
    ));
    let pipelines = Pipelines::new(device, render_state.target_format, setup);
    let max_size = device.limits().max_texture_dimension_2d;
    render_state.renderer.write().callback_resources.insert(Renderer::new(device, pipelines, max_size));
}

/// Paints `views` (each in its rectangle, egui points = CSS px, named by its kind so that its
/// GPU state is kept between frames) as ONE paint callback over the rectangles' union. The
/// views of one call must not overlap each other: their pictures are copied in one step,
/// before anything egui paints after this call (see [`groups`]).
pub fn paint_views(painter: &egui::Painter, views: &[(egui::Rect, &View)]) {
    let views: Vec<ViewInput> = views
        .iter()
        .filter(|(rect, _)| rect.is_finite() && rect.width() > 0.0 && rect.height() > 0.0)
        .map(|&(rect, view)| {
            let clip_from_world = view.projection * view.view;
            ViewInput {
                key: view.kind,
                rect,
                mesh: Arc::new(Mesh::build(&view.list, view.palette, clip_from_world, view.background)),
                clip_from_world: GL_TO_ZERO_ONE * clip_from_world,
                eye: view.view.inverse().w_axis.truncate(),
            }
        })
        .collect();
    let Some(union) = views.iter().map(|v| v.rect).reduce(|a, b| a.union(b)) else { return };
    painter.add(egui_wgpu::Callback::new_paint_callback(union, ViewsCallback { views }));
}

/// The views of `rects` (in paint order) in runs whose pictures can be painted in one
/// callback: consecutive views that overlap none of the run's others (the camera inset lies on
/// the world view, so it starts a run of its own; the world and the hypersphere side by side
/// share one). Each run is a range of indices. Labels drawn after a run's callback then lie
/// over its pictures as they would over each picture painted alone: a view's labels are
/// clipped to its own rectangle, which no other view of the run touches.
#[must_use]
pub fn groups(rects: &[egui::Rect]) -> Vec<std::ops::Range<usize>> {
    let mut out: Vec<std::ops::Range<usize>> = Vec::new();
    for (i, r) in rects.iter().enumerate() {
        match out.last_mut() {
            Some(run) if rects[run.clone()].iter().all(|o| !overlap(*o, *r)) => run.end = i + 1,
            _ => out.push(i..i + 1),
        }
    }
    out
}

/// Whether `a` and `b` share an area (not only an edge: side by side views touch).
fn overlap(a: egui::Rect, b: egui::Rect) -> bool {
    let i = a.intersect(b);
    i.width() > 0.0 && i.height() > 0.0
}

/// One view for one frame: its data, handed from the UI to the renderer.
struct ViewInput {
    key: ViewKind,
    rect: egui::Rect,
    /// Shared with the renderer, which keeps what it drew to compare with the next frame.
    mesh: Arc<Mesh>,
    /// wgpu's depth `[0, 1]`.
    clip_from_world: glam::DMat4,
    /// The camera's position in the world (for the depth bias).
    eye: glam::DVec3,
}

/// The views of one paint callback.
struct ViewsCallback {
    views: Vec<ViewInput>,
}

impl egui_wgpu::CallbackTrait for ViewsCallback {
    fn prepare(
        &self,
        _device: &wgpu::Device,
        _queue: &wgpu::Queue,
        screen: &egui_wgpu::ScreenDescriptor,
        _egui_encoder: &mut wgpu::CommandEncoder,
        resources: &mut egui_wgpu::CallbackResources,
    ) -> Vec<wgpu::CommandBuffer> {
        let Some(renderer) = resources.get_mut::<Renderer>() else { return Vec::new() };
        for v in &self.views {
            let placement = Placement::new(v.rect, screen.pixels_per_point, screen.size_in_pixels, v.clip_from_world, v.eye);
            renderer.prepare(v.key, placement, Arc::clone(&v.mesh));
        }
        Vec::new()
    }

    fn finish_prepare(
        &self,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        _egui_encoder: &mut wgpu::CommandEncoder,
        resources: &mut egui_wgpu::CallbackResources,
    ) -> Vec<wgpu::CommandBuffer> {
        resources.get_mut::<Renderer>().map_or_else(Vec::new, |r| r.finish_prepare(device, queue))
    }

    /// Each view into its own viewport: egui set the union's, and sets its own again after a
    /// callback.
    fn paint(&self, info: egui::PaintCallbackInfo, pass: &mut wgpu::RenderPass<'static>, resources: &egui_wgpu::CallbackResources) {
        let Some(renderer) = resources.get::<Renderer>() else { return };
        let screen = [info.screen_size_px[0], info.screen_size_px[1]];
        for v in &self.views {
            let vp = egui::epaint::ViewportInPixels::from_points(&v.rect, info.pixels_per_point, screen);
            if vp.width_px > 0 && vp.height_px > 0 {
                pass.set_viewport(vp.left_px as f32, vp.top_px as f32, vp.width_px as f32, vp.height_px as f32, 0.0, 1.0);
                renderer.paint(v.key, pass);
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::groups;
    use eframe::egui::{Rect, pos2};

    #[test]
    fn views_that_overlap_start_a_run_of_their_own() {
        let world = Rect::from_min_max(pos2(0.0, 0.0), pos2(400.0, 300.0));
        let sphere = Rect::from_min_max(pos2(400.0, 0.0), pos2(800.0, 300.0));
        let inset = Rect::from_min_max(pos2(10.0, 200.0), pos2(110.0, 290.0));
        assert_eq!(groups(&[world, sphere, inset]), [0..2, 2..3]);
        assert_eq!(groups(&[world, sphere, inset, world]), [0..2, 2..3, 3..4], "an overlay over the world and the inset");
        assert_eq!(groups(&[world]).len(), 1);
        assert!(groups(&[]).is_empty());
    }
}
