//! The page's picture module: what only *Save picture*, `hypercam.png()`, the print handout
//! and *Share*'s QR code need, in a wasm module of its own that the page fetches on first use
//! (or when it is idle after its first frame), so the first view loads none of it: the CLI's
//! tiny-skia renderer with its glyph outlines and PNG writer, and the QR encoder. The font is
//! not in it: the page hands over the main module's copy (`install_font`, decision 82).
//!
//! It takes the canonical state string the app prints (the state it drew) and returns the
//! bytes `hypercam render` writes for it. The wasm/native split is on the `mod` line only.

pub mod png;
pub mod qr;

#[cfg(target_arch = "wasm32")]
mod bindings;
