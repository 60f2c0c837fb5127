//! The one font of the demo: the tiny-skia renderer draws labels with it and the web app
//! installs it as egui's font, so a label looks the same in a snapshot and in the browser.
//!
//! It is DejaVu Sans, subset by `tools/subset-font.sh` to what a lecture on camera models
//! writes (ASCII, Greek, °, ±, ×, ·, super- and subscripts, arrows, maths signs); its
//! licence is `core/assets/fonts/LICENSE-DejaVu.txt`.

/// The TrueType bytes.
pub const SANS: &[u8] = include_bytes!("../assets/fonts/HypercamSans.ttf");

/// The family name, for egui's font definitions.
pub const SANS_NAME: &str = "HypercamSans";
