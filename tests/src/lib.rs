//! Named states for the snapshot tests.
