//! The Hypercam browser app: the core's state drawn as a 3D camera beside its quaternion on
//! the hypersphere, with eframe (egui) and wgpu on WebGL2.
//!
//! Native builds exist only for `cargo test`; the product is the wasm module that
//! `site/` loads. The wasm/native split is on `mod` lines only.
//!
//! The rooms, each using only those listed before it (the layer check keeps them acyclic):
//! - [`gpu`]: the views' display lists drawn by wgpu (WebGL2), inside egui's frame;
//! - [`host`]: what the app and the page exchange (the shared cell the handle reads, the
//!   share links, the picture, the layout JSON) and the gate that admits a frame;
//! - [`ui`]: the widgets and looks the panels are made of (labels, the quaternion field,
//!   the players' buttons, the rows of numbers, fonts, visuals);
//! - [`input`]: the keyboard, the drag and two fingers, turned into what they change;
//! - [`lessons`]: each lesson's panel (one file each) and the registry of them;
//! - [`panel`]: the side panel's controls and numbers;
//! - [`app`]: one frame, in named steps: given state, input, controls, views, publish;
//! - `web_entry` (wasm only): the handle the page holds, which starts the app.

pub mod app;
pub mod gpu;
pub mod host;
pub mod input;
pub mod lessons;
pub mod panel;
pub mod ui;

#[cfg(target_arch = "wasm32")]
mod web_entry;

#[cfg(test)]
mod test_util;
