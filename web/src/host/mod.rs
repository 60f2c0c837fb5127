//! What the app and the page exchange: the cell the page's handle and the app share, the
//! layout the page reads, and the gate that lets a frame be drawn only when something changed.
//! (The picture and the QR code are the page's picture module, `web/picture/`; the
//! conventions' code is its conventions module, `web/conventions/`, handed over as `conventions`.)

pub mod conventions;
pub mod layout_json;
pub mod repaint;
pub mod shared;
