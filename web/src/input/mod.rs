//! The user's hands on the views: the keys, the one-finger (or mouse) drag and the
//! two-finger gesture, each turned into the orientation or the distance it asks for.

pub mod drag;
pub mod keys;
pub mod touch;
