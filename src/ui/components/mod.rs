//! One component per file.

pub mod chart;
pub mod controls;
pub mod editor;
pub mod explain_panel;
pub mod grid_view;
pub mod help;
pub mod legend;
pub mod stepper;
