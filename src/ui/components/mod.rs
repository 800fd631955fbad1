//! One component per file.

pub mod controls;
pub mod grid_view;
pub mod legend;
