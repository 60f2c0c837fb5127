//! The offscreen render target that the views of a frame share, each in its region
//! ([`super::atlas`]): MSAA colour and depth, resolved into a single-sampled picture that the
//! blits read.
//!
//! Why offscreen: egui's own render pass is single-sampled and has no depth attachment (and
//! the camera inset overlaps the world view, so the views could not share the canvas's depth
//! anyway). The views get their depth and 4x MSAA here, whatever egui's pass has.

use eframe::wgpu;

use super::pipeline::{COLOR_FORMAT, TargetSetup};

pub struct Target {
    pub size: [u32; 2],
    /// The multisampled colour buffer, `None` when the adapter only allows 1 sample (the
    /// scene is then drawn straight into `picture`).
    msaa: Option<wgpu::TextureView>,
    depth: wgpu::TextureView,
    /// What the blits read.
    pub picture: wgpu::TextureView,
}

impl Target {
    /// A target of `size` device px (both non-zero, within the device's limits).
    #[must_use]
    pub fn new(device: &wgpu::Device, setup: TargetSetup, size: [u32; 2]) -> Target {
        let extent = wgpu::Extent3d { width: size[0], height: size[1], depth_or_array_layers: 1 };
        let texture = |label: &str, format: wgpu::TextureFormat, samples: u32, usage: wgpu::TextureUsages| {
            device
                .create_texture(&wgpu::TextureDescriptor {
                    label: Some(label),
                    size: extent,
                    mip_level_count: 1,
                    sample_count: samples,
                    dimension: wgpu::TextureDimension::D2,
                    format,
                    usage,
                    view_formats: &[],
                })
                .create_view(&wgpu::TextureViewDescriptor::default())
        };
        let picture = texture("hypercam_picture", COLOR_FORMAT, 1, wgpu::TextureUsages::RENDER_ATTACHMENT | wgpu::TextureUsages::TEXTURE_BINDING);
        let msaa = (setup.samples > 1).then(|| texture("hypercam_msaa", COLOR_FORMAT, setup.samples, wgpu::TextureUsages::RENDER_ATTACHMENT));
        let depth = texture("hypercam_depth", setup.depth_format, setup.samples, wgpu::TextureUsages::RENDER_ATTACHMENT);
        Target { size, msaa, depth, picture }
    }

    /// Begins the scene pass: colour cleared to transparent (each view draws its background
    /// first), depth cleared to 1. The MSAA buffers are resolved into the picture and then
    /// discarded. Leave no scissor set at the end of the pass: wgpu's GL backend resolves with
    /// `glBlitFramebuffer`, to which the scissor test applies (decision 81).
    pub fn begin<'e>(&self, encoder: &'e mut wgpu::CommandEncoder) -> wgpu::RenderPass<'e> {
        let (view, resolve_target, store) = match &self.msaa {
            Some(msaa) => (msaa, Some(&self.picture), wgpu::StoreOp::Discard),
            None => (&self.picture, None, wgpu::StoreOp::Store),
        };
        encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
            label: Some("hypercam_scene"),
            color_attachments: &[Some(wgpu::RenderPassColorAttachment {
                view,
                resolve_target,
                ops: wgpu::Operations { load: wgpu::LoadOp::Clear(wgpu::Color::TRANSPARENT), store },
                depth_slice: None,
            })],
            depth_stencil_attachment: Some(wgpu::RenderPassDepthStencilAttachment {
                view: &self.depth,
                depth_ops: Some(wgpu::Operations { load: wgpu::LoadOp::Clear(1.0), store: wgpu::StoreOp::Discard }),
                stencil_ops: None,
            }),
            timestamp_writes: None,
            occlusion_query_set: None,
            multiview_mask: None,
        })
    }
}
