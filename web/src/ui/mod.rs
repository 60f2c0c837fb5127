//! The widgets and looks the panels are made of: the views' labels, the quaternion field,
//! the players' buttons, the rows of numbers, the one font and the theme's visuals.

pub mod animation;
pub mod fonts;
pub mod labels;
pub mod quat_edit;
pub mod rows;
pub mod visuals;
