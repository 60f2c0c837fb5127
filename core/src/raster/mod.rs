//! The tiny-skia renderer.
//! HELPER-OWNED STUB: replaced by the full implementation.
