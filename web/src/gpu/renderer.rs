//! The renderer's state in egui-wgpu's callback resources: the pipelines, the target that the
//! views share, the views' uniforms and one vertex buffer of all their primitives, and per
//! view ([`ViewKind`]) its blit's region; and the three steps of a frame, in egui-wgpu's order:
//! 1. [`Renderer::prepare`], once per view: takes the view's placement and mesh for this frame.
//! 2. [`Renderer::finish_prepare`], after every view's `prepare`: packs the views into the
//!    shared target and draws them all in ONE render pass of one command buffer, two draws
//!    for all of them (`scene.wgsl` finds each primitive's view in its data) (unless the
//!    target already shows the same views, placements and meshes: a hover, a click or a
//!    scroll in the panel only blits).
//! 3. [`Renderer::paint`], once per view, inside egui's pass: blits the view's region.
//!
//! Errors: the scene is recorded into an encoder of our own inside a wgpu error scope. If
//! anything in it fails validation or runs out of memory, the command buffer is dropped (an
//! invalid buffer would make egui's whole submission fail) and no view is painted this frame;
//! the error is logged, at most a few times.

use std::collections::HashMap;
use std::sync::Arc;
use std::task::{Context, Poll, Waker};

use bytemuck::Zeroable;
use eframe::wgpu;
use hypercam_core::scene::ViewKind;

use super::atlas::{self, Region};
use super::buffers::GrowBuffer;
use super::console;
use super::frame::{FrameUniform, Placement};
use super::mesh::{MAX_VIEWS, Mesh, Prim};
use super::pipeline::{FRAMES_UNIFORM_SIZE, OPAQUE, Pipelines, REGION_UNIFORM_SIZE, TRANSLUCENT};
use super::target::Target;

/// Errors logged before going quiet.
const MAX_LOGGED_ERRORS: u32 = 8;

/// One view's input for one frame.
struct Input {
    key: ViewKind,
    placement: Placement,
    mesh: Arc<Mesh>,
}

impl Input {
    /// Whether drawing `other` would give this view's picture again. Compared as bytes (all
    /// of it is plain data): a memcmp, smaller in the wasm than a field-by-field comparison,
    /// and a -0.0 for a 0.0 only draws the views once more.
    fn same(&self, other: &Input) -> bool {
        let (a, b) = (&self.mesh, &other.mesh);
        self.key == other.key
            && self.placement.size == other.placement.size
            && bytemuck::bytes_of(&self.placement.uniform) == bytemuck::bytes_of(&other.placement.uniform)
            && a.opaque == b.opaque
            && bytemuck::cast_slice::<_, u8>(&a.prims) == bytemuck::cast_slice::<_, u8>(&b.prims)
    }
}

/// One view's GPU state for its blit, kept between frames.
struct ViewGpu {
    /// The blit's `Region` of this view.
    region_uniform: wgpu::Buffer,
    /// Binds the shared picture and `region_uniform`; made again with a new target.
    blit_group: Option<wgpu::BindGroup>,
    /// Where this frame's picture is, when it is ready to blit.
    region: Option<Region>,
    /// What `region_uniform` holds.
    written_region: Option<Region>,
}

impl ViewGpu {
    fn new(device: &wgpu::Device) -> ViewGpu {
        ViewGpu {
            region_uniform: uniform_buffer(device, "hypercam_region", REGION_UNIFORM_SIZE),
            blit_group: None,
            region: None,
            written_region: None,
        }
    }
}

/// A uniform buffer of `size` bytes that is written with `write_buffer`.
fn uniform_buffer(device: &wgpu::Device, label: &str, size: u64) -> wgpu::Buffer {
    device.create_buffer(&wgpu::BufferDescriptor {
        label: Some(label),
        size,
        usage: wgpu::BufferUsages::UNIFORM | wgpu::BufferUsages::COPY_DST,
        mapped_at_creation: false,
    })
}

pub struct Renderer {
    pipelines: Pipelines,
    /// The views' uniforms (`views` in `scene.wgsl`) and their bind group.
    frames: wgpu::Buffer,
    frame_group: wgpu::BindGroup,
    /// Every view's primitives: all the opaque runs, then all the translucent ones.
    prims: GrowBuffer,
    /// The target the views share, once there was something to draw.
    target: Option<Target>,
    views: HashMap<ViewKind, ViewGpu>,
    /// This frame's views, in paint order, from `prepare`.
    pending: Vec<Input>,
    /// What the target shows, each view at `region` of its `ViewGpu` (empty when nothing is
    /// drawn or the last frame failed).
    drawn: Vec<Input>,
    max_size: u32,
    errors: u32,
}

impl Renderer {
    #[must_use]
    pub fn new(device: &wgpu::Device, pipelines: Pipelines, max_size: u32) -> Renderer {
        let frames = uniform_buffer(device, "hypercam_frames", FRAMES_UNIFORM_SIZE);
        let frame_group = device.create_bind_group(&wgpu::BindGroupDescriptor {
            label: Some("hypercam_frame_group"),
            layout: &pipelines.frame_layout,
            entries: &[wgpu::BindGroupEntry { binding: 0, resource: frames.as_entire_binding() }],
        });
        Renderer {
            pipelines,
            frames,
            frame_group,
            prims: GrowBuffer::new("hypercam_prims"),
            target: None,
            views: HashMap::new(),
            pending: Vec::new(),
            drawn: Vec::new(),
            max_size,
            errors: 0,
        }
    }

    /// Takes the view `key` for this frame: `placement` is `None` when nothing of it is
    /// visible, and it is then not painted.
    pub fn prepare(&mut self, key: ViewKind, placement: Option<Placement>, mesh: Arc<Mesh>) {
        // One picture per view: a second callback of the same view replaces the first.
        self.pending.retain(|v| v.key != key);
        if let Some(placement) = placement {
            self.pending.push(Input { key, placement, mesh });
        }
    }

    /// Draws this frame's views into the shared target (created or resized as needed) and
    /// returns the commands, or nothing when the target already shows them, there is nothing
    /// to show, or something failed. Called once per view; the first call of a frame does the
    /// work, and the others find nothing pending.
    pub fn finish_prepare(&mut self, device: &wgpu::Device, queue: &wgpu::Queue) -> Vec<wgpu::CommandBuffer> {
        if self.pending.is_empty() {
            return Vec::new();
        }
        let mut pending = std::mem::take(&mut self.pending);
        if pending.len() > MAX_VIEWS {
            self.log(&format!("{} views in one frame, the renderer draws {MAX_VIEWS}: the others are not drawn", pending.len()));
            pending.truncate(MAX_VIEWS);
        }
        if pending.len() == self.drawn.len() && pending.iter().zip(&self.drawn).all(|(a, b)| a.same(b)) {
            return Vec::new();
        }
        for view in self.views.values_mut() {
            view.region = None;
        }
        self.drawn.clear();
        let sizes: Vec<[u32; 2]> = pending.iter().map(|v| v.placement.size).collect();
        let Some((regions, size)) = atlas::pack(&sizes, self.max_size) else {
            self.log(&format!("views of {sizes:?} px do not fit in one {} px target: not drawn", self.max_size));
            return Vec::new();
        };

        let scope = device.push_error_scope(wgpu::ErrorFilter::Validation);
        let oom = device.push_error_scope(wgpu::ErrorFilter::OutOfMemory);
        let commands = self.record(device, queue, &pending, &regions, size);
        let errors = [oom.pop(), scope.pop()].map(|f| now(f).flatten());
        let failed = errors.iter().any(Option::is_some);
        for e in errors.into_iter().flatten() {
            self.log(&format!("views not drawn: {e}"));
        }
        if failed {
            // Rebuild the target next time: it may be the culprit (e.g. out of memory).
            self.target = None;
            return Vec::new();
        }
        for (input, region) in pending.iter().zip(&regions) {
            if let Some(view) = self.views.get_mut(&input.key) {
                view.region = Some(*region);
            }
        }
        self.drawn = pending;
        vec![commands]
    }

    /// Blits the picture of `key` into egui's pass (whose viewport egui has set to the
    /// callback's rectangle, the size the picture was drawn at).
    pub fn paint(&self, key: ViewKind, pass: &mut wgpu::RenderPass<'static>) {
        let Some(view) = self.views.get(&key) else { return };
        let (Some(_), Some(group)) = (view.region, view.blit_group.as_ref()) else { return };
        pass.set_pipeline(&self.pipelines.blit);
        pass.set_bind_group(0, group, &[]);
        pass.draw(0..3, 0..1);
    }

    fn log(&mut self, message: &str) {
        if self.errors < MAX_LOGGED_ERRORS {
            console::warn(message);
        }
        self.errors += 1;
    }

    /// Uploads what changed and records the one scene pass: two draws for all the views, the
    /// opaque runs of every view (each view's background first), then the translucent runs.
    /// Each view's primitives carry its number and its uniform places them in its region.
    fn record(&mut self, device: &wgpu::Device, queue: &wgpu::Queue, inputs: &[Input], regions: &[Region], size: [u32; 2]) -> wgpu::CommandBuffer {
        let pipelines = &self.pipelines;
        if self.target.as_ref().is_none_or(|t| t.size != size) {
            self.target = Some(Target::new(device, pipelines.setup, size));
            for view in self.views.values_mut() {
                view.blit_group = None;
            }
        }
        let mut encoder = device.create_command_encoder(&wgpu::CommandEncoderDescriptor { label: Some("hypercam_scene") });
        let Some(target) = &self.target else { return encoder.finish() };

        // The uploads first (they are queued, and reach the GPU before the pass).
        let mut frames = [FrameUniform::zeroed(); MAX_VIEWS];
        let mut prims: Vec<Prim> = Vec::with_capacity(inputs.iter().map(|v| v.mesh.prims.len()).sum());
        for (i, (input, region)) in inputs.iter().zip(regions).enumerate() {
            frames[i] = input.placement.uniform.placed(region.origin, region.size, size);
            prims.extend(input.mesh.runs()[OPAQUE].iter().map(|p| p.in_view(i)));
            let view = self.views.entry(input.key).or_insert_with(|| ViewGpu::new(device));
            if view.written_region != Some(*region) {
                let words = [region.origin[0], region.origin[1], region.size[0], region.size[1]];
                queue.write_buffer(&view.region_uniform, 0, bytemuck::cast_slice(&words));
                view.written_region = Some(*region);
            }
            if view.blit_group.is_none() {
                view.blit_group = Some(device.create_bind_group(&wgpu::BindGroupDescriptor {
                    label: Some("hypercam_blit_group"),
                    layout: &pipelines.blit_layout,
                    entries: &[
                        wgpu::BindGroupEntry { binding: 0, resource: wgpu::BindingResource::TextureView(&target.picture) },
                        wgpu::BindGroupEntry { binding: 1, resource: view.region_uniform.as_entire_binding() },
                    ],
                }));
            }
        }
        let opaque = prims.len() as u64;
        for (i, input) in inputs.iter().enumerate() {
            prims.extend(input.mesh.runs()[TRANSLUCENT].iter().map(|p| p.in_view(i)));
        }
        queue.write_buffer(&self.frames, 0, bytemuck::cast_slice(&frames[..inputs.len()]));
        let Some(buffer) = self.prims.upload(device, queue, bytemuck::cast_slice(&prims)) else { return encoder.finish() };

        let mut pass = target.begin(&mut encoder);
        pass.set_bind_group(0, &self.frame_group, &[]);
        // WebGL2 has no base instance, so the translucent run is drawn by binding the buffer
        // from its first instance's byte offset.
        let stride = std::mem::size_of::<Prim>() as u64;
        for (which, run) in [(OPAQUE, 0..opaque), (TRANSLUCENT, opaque..prims.len() as u64)] {
            if !run.is_empty() {
                pass.set_pipeline(&pipelines.scene[which]);
                pass.set_vertex_buffer(0, buffer.slice(run.start * stride..run.end * stride));
                pass.draw(0..6, 0..(run.end - run.start) as u32);
            }
        }
        drop(pass);
        encoder.finish()
    }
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
