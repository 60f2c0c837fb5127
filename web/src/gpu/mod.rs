//! The wgpu renderer of the core's display lists, inside egui (paint callbacks).
//!
//! Each view is drawn in two steps of egui-wgpu's callback protocol:
//! 1. `prepare` (before egui's render pass): the view's display list, already turned into
//!    f32 vertex and instance data ([`mesh`]), is drawn into the view's own offscreen target
//!    ([`target`]): 4x MSAA colour and depth, resolved into a picture of exactly the
//!    callback's size in device px. Triangles are depth-tested and written; segments become
//!    screen-space quads with round caps and points become disc or ring markers, all
//!    expanded in the vertex shader ([`scene.wgsl`](scene.wgsl)) so their widths are CSS px
//!    times devicePixelRatio.
//! 2. `paint` (inside egui's single-sampled pass, no depth): the picture is copied into the
//!    viewport pixel for pixel ([`blit.wgsl`](blit.wgsl)); labels are then drawn by egui.
//!
//! Requirements on eframe's options: the defaults (`depth_buffer: 0`, `multisampling: 0`),
//! which is what the blit pipeline is built for.

use eframe::{egui, egui_wgpu, wgpu};
use hypercam_core::camera::GL_TO_ZERO_ONE;
use hypercam_core::display::Rgba;
use hypercam_core::scene::{View, ViewKind};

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
    device.on_uncaptured_error(std::sync::Arc::new(|e: wgpu::Error| console::warn(&format!("uncaptured wgpu error: {e}"))));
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
    render_state.renderer.write().callback_resources.insert(Renderer::new(pipelines, max_size));
}

/// Paints `view` into `rect` (egui points = CSS px) as a paint callback; `key` names the view
/// so that its offscreen targets are kept between frames.
pub fn paint_view(painter: &egui::Painter, rect: egui::Rect, view: &View, key: ViewKind) {
    if !(rect.is_finite() && rect.width() > 0.0 && rect.height() > 0.0) {
        return;
    }
    let clip_from_world = view.projection * view.view;
    let callback = ViewCallback {
        key,
        rect,
        mesh: Mesh::build(&view.list, view.palette, clip_from_world),
        clip_from_world: GL_TO_ZERO_ONE * clip_from_world,
        eye: view.view.inverse().w_axis.truncate(),
        background: view.background,
    };
    painter.add(egui_wgpu::Callback::new_paint_callback(rect, callback));
}

/// One view for one frame: its data, handed from the UI to the renderer.
struct ViewCallback {
    key: ViewKind,
    rect: egui::Rect,
    mesh: Mesh,
    /// wgpu's depth `[0, 1]`.
    clip_from_world: glam::DMat4,
    /// The camera's position in the world (for the depth bias).
    eye: glam::DVec3,
    background: Rgba,
}

impl egui_wgpu::CallbackTrait for ViewCallback {
    fn prepare(
        &self,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        screen: &egui_wgpu::ScreenDescriptor,
        _egui_encoder: &mut wgpu::CommandEncoder,
        resources: &mut egui_wgpu::CallbackResources,
    ) -> Vec<wgpu::CommandBuffer> {
        let Some(renderer) = resources.get_mut::<Renderer>() else { return Vec::new() };
        let placement = Placement::new(self.rect, screen.pixels_per_point, screen.size_in_pixels, self.clip_from_world, self.eye);
        renderer.prepare(device, queue, self.key, placement, &self.mesh, self.background)
    }

    fn paint(&self, _info: egui::PaintCallbackInfo, pass: &mut wgpu::RenderPass<'static>, resources: &egui_wgpu::CallbackResources) {
        if let Some(renderer) = resources.get::<Renderer>() {
            renderer.paint(self.key, pass);
        }
    }
}
