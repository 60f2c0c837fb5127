//! The side panel (or the drawer, or the bottom panel): the controls, which edit the state,
//! and the numbers of the state after them, and what an unanswered exercise keeps back.

pub mod controls;
pub mod exercise;
pub mod numbers;
