//! The demo state and its one text format.
