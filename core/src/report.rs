//! The inspection report of a state.
