//! The Hypercam browser app: the core's state drawn as a 3D camera beside its quaternion on
//! the hypersphere, with eframe (egui) and wgpu on WebGL2.
//!
//! Native builds exist only for `cargo test`; the product is the wasm module that
//! `site/` loads. The wasm/native split is on `mod` lines only.

pub mod animation;
pub mod app;
pub mod controls;
pub mod drag;
pub mod fonts;
pub mod gpu;
pub mod keys;
pub mod labels;
pub mod layout_json;
pub mod lessons;
pub mod numbers;
pub mod picture;
pub mod quat_edit;
pub mod repaint;
pub mod rows;
pub mod share;
pub mod shared;
pub mod touch;
pub mod visuals;

#[cfg(target_arch = "wasm32")]
mod web_entry;
