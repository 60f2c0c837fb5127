//! The renderer's state in egui-wgpu's callback resources: the pipelines and, per view
//! ([`ViewKind`]), its target, uniform and buffers; and the two steps of a frame:
//! [`Renderer::prepare`] draws a view's scene into its target (unless the target already
//! shows the same placement, mesh and background), [`Renderer::paint`] blits the picture into
//! egui's pass.
//!
//! Errors: the scene is recorded into an encoder of our own inside a wgpu error scope. If
//! anything in it fails validation or runs out of memory, the command buffer is dropped (an
//! invalid buffer would make egui's whole submission fail) and the view is not painted this
//! frame; the error is logged, at most a few times.

use std::collections::HashMap;
use std::task::{Context, Poll, Waker};

use eframe::wgpu;
use hypercam_core::display::Rgba;
use hypercam_core::scene::ViewKind;

use super::buffers::GrowBuffer;
use super::console;
use super::frame::{FrameUniform, Placement};
use super::mesh::{Mesh, Prim};
use super::pipeline::{OPAQUE, Pipelines, TRANSLUCENT};
use super::target::Target;

/// Errors logged before going quiet.
const MAX_LOGGED_ERRORS: u32 = 8;

/// One view's GPU state, kept between frames.
struct ViewGpu {
    target: Option<Target>,
    uniform: wgpu::Buffer,
    frame_group: wgpu::BindGroup,
    prims: GrowBuffer,
    /// Whether this frame's picture is ready to blit.
    ready: bool,
    /// What the picture in `target` shows, if it is whole: a frame that would draw the same
    /// again (a hover, a click or a scroll in the panel, a view that did not change) only
    /// blits it.
    drawn: Option<Drawn>,
}

/// The input of a view's picture.
struct Drawn {
    placement: Placement,
    mesh: Mesh,
    background: Rgba,
}

impl Drawn {
    /// Whether drawing `mesh` at `placement` on `background` would give this picture again.
    /// Compared as bytes (all of it is plain data): a memcmp, smaller in the wasm than a
    /// field-by-field comparison, and a -0.0 for a 0.0 only draws the view once more.
    fn shows(&self, placement: &Placement, mesh: &Mesh, background: Rgba) -> bool {
        let (a, b) = (&self.mesh, mesh);
        self.placement.size == placement.size
            && bytemuck::bytes_of(&self.placement.uniform) == bytemuck::bytes_of(&placement.uniform)
            && self.background == background
            && a.opaque == b.opaque
            && bytemuck::cast_slice::<_, u8>(&a.prims) == bytemuck::cast_slice::<_, u8>(&b.prims)
    }
}

impl ViewGpu {
    fn new(device: &wgpu::Device, pipelines: &Pipelines) -> ViewGpu {
        let uniform = device.create_buffer(&wgpu::BufferDescriptor {
            label: Some("hypercam_frame"),
            size: std::mem::size_of::<FrameUniform>() as u64,
            usage: wgpu::BufferUsages::UNIFORM | wgpu::BufferUsages::COPY_DST,
            mapped_at_creation: false,
        });
        let frame_group = device.create_bind_group(&wgpu::BindGroupDescriptor {
            label: Some("hypercam_frame_group"),
            layout: &pipelines.frame_layout,
            entries: &[wgpu::BindGroupEntry { binding: 0, resource: uniform.as_entire_binding() }],
        });
        ViewGpu { target: None, uniform, frame_group, prims: GrowBuffer::new("hypercam_prims"), ready: false, drawn: None }
    }
}

pub struct Renderer {
    pipelines: Pipelines,
    views: HashMap<ViewKind, ViewGpu>,
    max_size: u32,
    errors: u32,
}

impl Renderer {
    #[must_use]
    pub fn new(pipelines: Pipelines, max_size: u32) -> Renderer {
        Renderer { pipelines, views: HashMap::new(), max_size, errors: 0 }
    }

    /// Draws `mesh` into the target of `key` (created or resized as needed) and returns the
    /// commands, or nothing when there is nothing to show or something failed.
    pub fn prepare(
        &mut self,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        key: ViewKind,
        placement: Option<Placement>,
        mesh: &Mesh,
        background: Rgba,
    ) -> Vec<wgpu::CommandBuffer> {
        let pipelines = &self.pipelines;
        let view = self.views.entry(key).or_insert_with(|| ViewGpu::new(device, pipelines));
        view.ready = false;
        let Some(placement) = placement else { return Vec::new() };
        if placement.size.iter().any(|&s| s > self.max_size) {
            return Vec::new();
        }
        // `drawn` is only set with a whole target (a failed frame clears both).
        if view.drawn.as_ref().is_some_and(|d| d.shows(&placement, mesh, background)) {
            view.ready = true;
            return Vec::new();
        }
        view.drawn = None;

        let scope = device.push_error_scope(wgpu::ErrorFilter::Validation);
        let oom = device.push_error_scope(wgpu::ErrorFilter::OutOfMemory);
        let commands = record(device, queue, pipelines, view, &placement, mesh, background);
        let errors = [oom.pop(), scope.pop()].map(|f| now(f).flatten());
        let failed = errors.iter().any(Option::is_some);
        for e in errors.into_iter().flatten() {
            if self.errors < MAX_LOGGED_ERRORS {
                console::warn(&format!("{} view not drawn: {e}", key.name()));
            }
            self.errors += 1;
        }
        if failed {
            // Rebuild the target next time: it may be the culprit (e.g. out of memory).
            view.target = None;
            return Vec::new();
        }
        view.ready = true;
        view.drawn = Some(Drawn { placement, mesh: mesh.clone(), background });
        vec![commands]
    }

    /// Blits the picture of `key` into egui's pass (whose viewport egui has set to the
    /// callback's rectangle, the size the picture was drawn at).
    pub fn paint(&self, key: ViewKind, pass: &mut wgpu::RenderPass<'static>) {
        let Some(view) = self.views.get(&key) else { return };
        let Some(target) = view.target.as_ref().filter(|_| view.ready) else { return };
        pass.set_pipeline(&self.pipelines.blit);
        pass.set_bind_group(0, &target.blit_group, &[]);
        pass.draw(0..3, 0..1);
    }
}

/// Uploads and records one view's scene pass.
fn record(
    device: &wgpu::Device,
    queue: &wgpu::Queue,
    pipelines: &Pipelines,
    view: &mut ViewGpu,
    placement: &Placement,
    mesh: &Mesh,
    background: Rgba,
) -> wgpu::CommandBuffer {
    if view.target.as_ref().is_none_or(|t| t.size != placement.size) {
        view.target = Some(Target::new(device, pipelines, placement.size));
    }
    queue.write_buffer(&view.uniform, 0, bytemuck::bytes_of(&placement.uniform));
    let prims = view.prims.upload(device, queue, bytemuck::cast_slice(&mesh.prims));

    let mut encoder = device.create_command_encoder(&wgpu::CommandEncoderDescriptor { label: Some("hypercam_scene") });
    if let Some(target) = &view.target {
        let mut pass = target.begin(&mut encoder, clear_color(background));
        pass.set_bind_group(0, &view.frame_group, &[]);
        if let Some(buffer) = prims {
            // Opaque run, then translucent. WebGL2 has no base instance, so the translucent run
            // is drawn by binding the buffer from its first instance's byte offset.
            let stride = std::mem::size_of::<Prim>() as u64;
            let mut first = 0u64;
            for (which, run) in [OPAQUE, TRANSLUCENT].into_iter().zip(mesh.runs()) {
                let count = run.len() as u64;
                if count > 0 {
                    pass.set_pipeline(&pipelines.scene[which]);
                    pass.set_vertex_buffer(0, buffer.slice(first * stride..(first + count) * stride));
                    pass.draw(0..6, 0..count as u32);
                }
                first += count;
            }
        }
    }
    encoder.finish()
}

/// The clear colour of a background: its sRGB bytes as they are (premultiplied), because
/// the target stores encoded values (see `scene.wgsl`).
fn clear_color(c: Rgba) -> wgpu::Color {
    let a = f64::from(c.a) / 255.0;
    let ch = |v: u8| f64::from(v) / 255.0 * a;
    wgpu::Color { r: ch(c.r), g: ch(c.g), b: ch(c.b), a }
}

/// The value of a future that is already complete (wgpu's error scopes on WebGL2 and native
/// resolve at once); `None` if it were still pending.
fn now<F: std::future::Future>(future: F) -> Option<F::Output> {
    let mut future = std::pin::pin!(future);
    match future.as_mut().poll(&mut Context::from_waker(Waker::noop())) {
        Poll::Ready(v) => Some(v),
        Poll::Pending => None,
    }
}
