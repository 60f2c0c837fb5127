//! What the app and the page exchange: the cell the page's handle and the app share, the
//! layout the page reads, and the gate that lets a frame be drawn only when something changed.
//! (The picture and the QR code are the page's picture module, `web/picture/`.)

pub mod layout_json;
pub mod repaint;
pub mod shared;
