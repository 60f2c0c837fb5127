//! A minimal JSON writer.
