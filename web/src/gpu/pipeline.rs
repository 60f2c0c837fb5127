//! The render pipelines, created once in [`super::install`]: two for the scene (opaque and
//! translucent, of one vertex format: [`Prim`]) drawn into a view's offscreen target, and the
//! blit that copies a finished picture into egui's render pass.

use eframe::wgpu;

use super::frame::FrameUniform;
use super::mesh::{MAX_VIEWS, Prim};

/// The format of the offscreen colour targets: 8-bit, NOT sRGB, so blending happens on the
/// encoded values (see `scene.wgsl`).
pub const COLOR_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Rgba8Unorm;

/// The blit's `Region` uniform: origin and size, two `vec2<u32>`.
pub const REGION_UNIFORM_SIZE: u64 = 16;

/// The uniform of the frame's views (`views` in `scene.wgsl`): [`MAX_VIEWS`] entries.
pub const FRAMES_UNIFORM_SIZE: u64 = (MAX_VIEWS * std::mem::size_of::<FrameUniform>()) as u64;

/// The MSAA sample count we ask for (WebGL2 guarantees 4 for RGBA8 and depth formats).
const WANTED_SAMPLES: u32 = 4;

/// What the adapter lets us use for the offscreen targets.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct TargetSetup {
    pub samples: u32,
    pub depth_format: wgpu::TextureFormat,
}

impl TargetSetup {
    /// 4x MSAA with the first depth format that supports it together with the colour
    /// format (and a resolve of it); otherwise single-sampled with `Depth24Plus`, which
    /// every backend can render to.
    #[must_use]
    pub fn choose(adapter: &wgpu::Adapter) -> TargetSetup {
        let flags = |f| adapter.get_texture_format_features(f).flags;
        let color = flags(COLOR_FORMAT);
        let color_ok = color.sample_count_supported(WANTED_SAMPLES) && color.contains(wgpu::TextureFormatFeatureFlags::MULTISAMPLE_RESOLVE);
        let depth = [wgpu::TextureFormat::Depth24Plus, wgpu::TextureFormat::Depth32Float]
            .into_iter()
            .find(|&f| flags(f).sample_count_supported(WANTED_SAMPLES));
        match depth {
            Some(depth_format) if color_ok => TargetSetup { samples: WANTED_SAMPLES, depth_format },
            _ => TargetSetup { samples: 1, depth_format: wgpu::TextureFormat::Depth24Plus },
        }
    }
}

/// Which draws write depth: opaque ones do, translucent ones only test it.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Pass {
    Opaque,
    Translucent,
}

/// Every pipeline and bind group layout of the renderer.
pub struct Pipelines {
    pub setup: TargetSetup,
    /// The views' uniform (`views` in `scene.wgsl`).
    pub frame_layout: wgpu::BindGroupLayout,
    /// The picture a blit reads and the view's region of it.
    pub blit_layout: wgpu::BindGroupLayout,
    /// Indexed by [`OPAQUE`] and [`TRANSLUCENT`].
    pub scene: [wgpu::RenderPipeline; 2],
    pub blit: wgpu::RenderPipeline,
}

/// Premultiplied-alpha "over".
const PREMULTIPLIED: wgpu::BlendState = wgpu::BlendState::PREMULTIPLIED_ALPHA_BLENDING;

impl Pipelines {
    /// `target_format` is egui's (the canvas's) format; egui's pass is single-sampled and
    /// has no depth attachment (eframe's default `WebOptions`).
    #[must_use]
    pub fn new(device: &wgpu::Device, target_format: wgpu::TextureFormat, setup: TargetSetup) -> Pipelines {
        let scene = device.create_shader_module(wgpu::ShaderModuleDescriptor {
            label: Some("hypercam_scene"),
            source: wgpu::ShaderSource::Wgsl(include_str!("scene.wgsl").into()),
        });
        let blit_module = device.create_shader_module(wgpu::ShaderModuleDescriptor {
            label: Some("hypercam_blit"),
            source: wgpu::ShaderSource::Wgsl(include_str!("blit.wgsl").into()),
        });

        let frame_layout = device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
            label: Some("hypercam_frame_layout"),
            entries: &[wgpu::BindGroupLayoutEntry {
                binding: 0,
                visibility: wgpu::ShaderStages::VERTEX_FRAGMENT,
                ty: wgpu::BindingType::Buffer {
                    ty: wgpu::BufferBindingType::Uniform,
                    has_dynamic_offset: false,
                    min_binding_size: wgpu::BufferSize::new(FRAMES_UNIFORM_SIZE),
                },
                count: None,
            }],
        });
        let blit_layout = device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
            label: Some("hypercam_blit_layout"),
            entries: &[
                wgpu::BindGroupLayoutEntry {
                    binding: 0,
                    visibility: wgpu::ShaderStages::FRAGMENT,
                    ty: wgpu::BindingType::Texture {
                        sample_type: wgpu::TextureSampleType::Float { filterable: false },
                        view_dimension: wgpu::TextureViewDimension::D2,
                        multisampled: false,
                    },
                    count: None,
                },
                wgpu::BindGroupLayoutEntry {
                    binding: 1,
                    visibility: wgpu::ShaderStages::FRAGMENT,
                    ty: wgpu::BindingType::Buffer {
                        ty: wgpu::BufferBindingType::Uniform,
                        has_dynamic_offset: false,
                        min_binding_size: wgpu::BufferSize::new(REGION_UNIFORM_SIZE),
                    },
                    count: None,
                },
            ],
        });

        let scene_layout = device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
            label: Some("hypercam_scene_layout"),
            bind_group_layouts: &[Some(&frame_layout)],
            immediate_size: 0,
        });
        let blit_pipeline_layout = device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
            label: Some("hypercam_blit_pipeline_layout"),
            bind_group_layouts: &[Some(&blit_layout)],
            immediate_size: 0,
        });

        let prim_attrs = wgpu::vertex_attr_array![0 => Float32x4, 1 => Float32x4, 2 => Uint32x4];
        let prim_buffer = wgpu::VertexBufferLayout {
            array_stride: std::mem::size_of::<Prim>() as u64,
            step_mode: wgpu::VertexStepMode::Instance,
            attributes: &prim_attrs,
        };

        let scene_pipeline = |pass: Pass| {
            device.create_render_pipeline(&wgpu::RenderPipelineDescriptor {
                label: Some(match pass {
                    Pass::Opaque => "hypercam_scene_opaque",
                    Pass::Translucent => "hypercam_scene_translucent",
                }),
                layout: Some(&scene_layout),
                vertex: wgpu::VertexState {
                    module: &scene,
                    entry_point: Some("vs_prim"),
                    compilation_options: wgpu::PipelineCompilationOptions::default(),
                    buffers: &[Some(prim_buffer.clone())],
                },
                primitive: wgpu::PrimitiveState {
                    topology: wgpu::PrimitiveTopology::TriangleList,
                    // Display-list triangles have no agreed winding, and quads are built in
                    // either orientation: nothing is culled.
                    cull_mode: None,
                    ..wgpu::PrimitiveState::default()
                },
                depth_stencil: Some(wgpu::DepthStencilState {
                    format: setup.depth_format,
                    depth_write_enabled: Some(pass == Pass::Opaque),
                    // LessEqual: the joints of a polyline meet at the same depth, and a
                    // segment must not be cut by its neighbour's fringe there.
                    depth_compare: Some(wgpu::CompareFunction::LessEqual),
                    stencil: wgpu::StencilState::default(),
                    bias: wgpu::DepthBiasState::default(),
                }),
                multisample: wgpu::MultisampleState { count: setup.samples, mask: !0, alpha_to_coverage_enabled: false },
                fragment: Some(wgpu::FragmentState {
                    module: &scene,
                    entry_point: Some("fs_prim"),
                    compilation_options: wgpu::PipelineCompilationOptions::default(),
                    targets: &[Some(wgpu::ColorTargetState { format: COLOR_FORMAT, blend: Some(PREMULTIPLIED), write_mask: wgpu::ColorWrites::ALL })],
                }),
                multiview_mask: None,
                cache: None,
            })
        };
        let scene_pipelines = [scene_pipeline(Pass::Opaque), scene_pipeline(Pass::Translucent)];

        let blit = device.create_render_pipeline(&wgpu::RenderPipelineDescriptor {
            label: Some("hypercam_blit"),
            layout: Some(&blit_pipeline_layout),
            vertex: wgpu::VertexState {
                module: &blit_module,
                entry_point: Some("vs_blit"),
                compilation_options: wgpu::PipelineCompilationOptions::default(),
                buffers: &[],
            },
            primitive: wgpu::PrimitiveState::default(),
            depth_stencil: None,
            multisample: wgpu::MultisampleState::default(),
            fragment: Some(wgpu::FragmentState {
                module: &blit_module,
                entry_point: Some(if target_format.is_srgb() { "fs_blit_linear" } else { "fs_blit_gamma" }),
                compilation_options: wgpu::PipelineCompilationOptions::default(),
                targets: &[Some(wgpu::ColorTargetState { format: target_format, blend: Some(PREMULTIPLIED), write_mask: wgpu::ColorWrites::ALL })],
            }),
            multiview_mask: None,
            cache: None,
        });

        Pipelines { setup, frame_layout, blit_layout, scene: scene_pipelines, blit }
    }
}

/// Index of the pipeline for opaque (0) or translucent (1) draws in the arrays above.
pub const OPAQUE: usize = 0;
pub const TRANSLUCENT: usize = 1;
