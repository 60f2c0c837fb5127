//! Where each view goes on a picture of a given size.
