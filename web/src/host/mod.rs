//! What the app and the page exchange: the cell the page's handle and the app share, the
//! share links and QR code, the picture, the layout the page reads, and the gate that lets a
//! frame be drawn only when something changed.

pub mod layout_json;
pub mod picture;
pub mod repaint;
pub mod share;
pub mod shared;
