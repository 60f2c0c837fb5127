//! Hypercam core: the mathematics of the lecture "Camera Models and Quaternions" on top of
//! glam, the one text format of the demo state, and renderer-agnostic display lists.
//!
//! Conventions (fixed for the whole project, see ARCHITECTURE.md):
//! - right-handed, Y up; a camera looks down its local -Z with local +Y up;
//! - the orientation quaternion `q` rotates camera-local vectors into world space, and the
//!   camera orbits a target: `eye = target + q (0, 0, d)`;
//! - quaternions are written `[w, x, y, z]` outside the code (glam stores x, y, z, w);
//! - angles are degrees in text, radians in code;
//! - all maths is `f64`; renderers convert to `f32` at the GPU boundary only.
//!
//! Nothing here knows about a GPU, egui or the browser. The tiny-skia renderer sits behind
//! the `raster` feature and the SVG writer behind `svg`, so that the web build carries
//! neither; `draw` is the walk of a picture they share.

pub mod animate;
pub mod arcball;
pub mod axis;
pub mod camera;
pub mod contrast;
pub mod conventions;
pub mod display;
pub mod euler;
pub mod exact;
pub mod exercises;
pub mod font;
pub mod hypersphere;
pub mod interp;
pub mod json;
pub mod lessons;
pub mod motion;
pub mod numbers;
pub mod polar;
pub mod presentation;
pub mod quat;
pub mod report;
pub mod scene;
pub mod state;
pub mod systems;
pub mod theme;
pub mod view;
pub mod viewport;
mod words;

#[cfg(any(feature = "raster", feature = "svg"))]
mod draw;
#[cfg(feature = "raster")]
pub mod raster;
#[cfg(feature = "svg")]
pub mod svg;

#[cfg(test)]
mod test_util;
