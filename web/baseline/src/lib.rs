//! The baseline of `npm run bench:web` (scripts/bench-web.mjs), built by the bench and never
//! shipped: the barest eframe + wgpu (WebGL2) app with one paint callback, so that every
//! figure of the real app is also a ratio to what the stack costs by itself, measured side
//! by side in the same run.
//!
//! It draws one triangle through one render pipeline straight into egui's pass, turned by
//! dragging anywhere (so a drag changes the picture as it does in the app), and counts its
//! `ui()` passes. Its handle has the part of the app's page API the bench reads: `frames()`.
//! Everything is wasm-only; natively the crate is an empty library.
#![cfg(target_arch = "wasm32")]

use std::cell::Cell;
use std::rc::Rc;

use eframe::egui;
use eframe::egui_wgpu::{self, wgpu};
use wasm_bindgen::prelude::*;

/// The triangle: its three corners turned by `angle` (radians), kept square on the canvas.
const SHADER: &str = "
struct Turn { angle: f32, aspect: f32, pad: vec2<f32> }
@group(0) @binding(0) var<uniform> turn: Turn;
@vertex fn vs(@builtin(vertex_index) i: u32) -> @builtin(position) vec4<f32> {
    let a = turn.angle + f32(i) * 2.0943951;
    return vec4<f32>(0.8 * sin(a) / turn.aspect, 0.8 * cos(a), 0.0, 1.0);
}
@fragment fn fs() -> @location(0) vec4<f32> { return vec4<f32>(0.95, 0.55, 0.15, 1.0); }
";

/// The page's handle: start it on a canvas, read the number of passes.
#[wasm_bindgen]
pub struct Baseline {
    runner: eframe::WebRunner,
    frames: Rc<Cell<u32>>,
}

#[wasm_bindgen]
impl Baseline {
    #[wasm_bindgen(constructor)]
    #[allow(clippy::new_without_default)]
    #[must_use]
    pub fn new() -> Baseline {
        Baseline { runner: eframe::WebRunner::new(), frames: Rc::new(Cell::new(0)) }
    }

    pub async fn start(&self, canvas: web_sys::HtmlCanvasElement) -> Result<(), JsValue> {
        let frames = self.frames.clone();
        let options = eframe::WebOptions::default();
        self.runner.start(canvas, options, Box::new(move |cc| Ok(Box::new(App::new(cc, frames))))).await
    }

    /// The app's `ui()` passes so far.
    #[must_use]
    pub fn frames(&self) -> f64 {
        f64::from(self.frames.get())
    }
}

struct App {
    frames: Rc<Cell<u32>>,
    angle: f32,
}

impl App {
    fn new(cc: &eframe::CreationContext<'_>, frames: Rc<Cell<u32>>) -> App {
        if let Some(rs) = &cc.wgpu_render_state {
            let resources = Resources::new(&rs.device, rs.target_format);
            rs.renderer.write().callback_resources.insert(resources);
        }
        App { frames, angle: 0.0 }
    }
}

impl eframe::App for App {
    fn ui(&mut self, ui: &mut egui::Ui, _frame: &mut eframe::Frame) {
        self.frames.set(self.frames.get() + 1);
        egui::CentralPanel::default().show(ui, |ui| {
            let rect = ui.max_rect();
            let response = ui.interact(rect, egui::Id::unique("turn"), egui::Sense::drag());
            self.angle += response.drag_delta().x * 0.01;
            let turn = Turn { angle: self.angle, aspect: rect.aspect_ratio() };
            ui.painter().add(egui_wgpu::Callback::new_paint_callback(rect, turn));
        });
    }
}

struct Turn {
    angle: f32,
    aspect: f32,
}

impl egui_wgpu::CallbackTrait for Turn {
    fn prepare(
        &self,
        _device: &wgpu::Device,
        queue: &wgpu::Queue,
        _screen: &egui_wgpu::ScreenDescriptor,
        _encoder: &mut wgpu::CommandEncoder,
        resources: &mut egui_wgpu::CallbackResources,
    ) -> Vec<wgpu::CommandBuffer> {
        if let Some(r) = resources.get::<Resources>() {
            let bytes: Vec<u8> = [self.angle, self.aspect, 0.0, 0.0].iter().flat_map(|f| f.to_le_bytes()).collect();
            queue.write_buffer(&r.uniform, 0, &bytes);
        }
        Vec::new()
    }

    fn paint(&self, _info: egui::PaintCallbackInfo, pass: &mut wgpu::RenderPass<'static>, resources: &egui_wgpu::CallbackResources) {
        if let Some(r) = resources.get::<Resources>() {
            pass.set_pipeline(&r.pipeline);
            pass.set_bind_group(0, &r.group, &[]);
            pass.draw(0..3, 0..1);
        }
    }
}

struct Resources {
    pipeline: wgpu::RenderPipeline,
    uniform: wgpu::Buffer,
    group: wgpu::BindGroup,
}

impl Resources {
    fn new(device: &wgpu::Device, format: wgpu::TextureFormat) -> Resources {
        let module =
            device.create_shader_module(wgpu::ShaderModuleDescriptor { label: Some("baseline"), source: wgpu::ShaderSource::Wgsl(SHADER.into()) });
        let layout = device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
            label: None,
            entries: &[wgpu::BindGroupLayoutEntry {
                binding: 0,
                visibility: wgpu::ShaderStages::VERTEX,
                ty: wgpu::BindingType::Buffer { ty: wgpu::BufferBindingType::Uniform, has_dynamic_offset: false, min_binding_size: None },
                count: None,
            }],
        });
        let uniform = device.create_buffer(&wgpu::BufferDescriptor {
            label: None,
            size: 16,
            usage: wgpu::BufferUsages::UNIFORM | wgpu::BufferUsages::COPY_DST,
            mapped_at_creation: false,
        });
        let group = device.create_bind_group(&wgpu::BindGroupDescriptor {
            label: None,
            layout: &layout,
            entries: &[wgpu::BindGroupEntry { binding: 0, resource: uniform.as_entire_binding() }],
        });
        let pipeline_layout =
            device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor { label: None, bind_group_layouts: &[Some(&layout)], immediate_size: 0 });
        let pipeline = device.create_render_pipeline(&wgpu::RenderPipelineDescriptor {
            label: Some("baseline"),
            layout: Some(&pipeline_layout),
            vertex: wgpu::VertexState { module: &module, entry_point: Some("vs"), compilation_options: Default::default(), buffers: &[] },
            fragment: Some(wgpu::FragmentState {
                module: &module,
                entry_point: Some("fs"),
                compilation_options: Default::default(),
                targets: &[Some(format.into())],
            }),
            primitive: wgpu::PrimitiveState::default(),
            depth_stencil: None,
            multisample: wgpu::MultisampleState::default(),
            multiview_mask: None,
            cache: None,
        });
        Resources { pipeline, uniform, group }
    }
}
