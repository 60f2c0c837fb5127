//! The side panel (or the drawer, or the bottom panel): the controls, which edit the state,
//! and the numbers of the state after them, the conventions view, and what an unanswered
//! exercise keeps back.

pub mod controls;
pub mod conventions;
pub mod exercise;
pub mod numbers;
