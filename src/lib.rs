//! RL Lab: reinforcement learning you can watch.
//!
//! The core (MDPs, gridworlds, solvers) is plain Rust with no web
//! dependency; the web UI lives in [`ui`], compiled only for wasm32.

pub mod ball_in_cup;
pub mod cartpole;
pub mod decimal;
pub mod deep;
pub mod demos;
pub mod exercise;
pub mod gridworld;
pub mod i18n;
pub mod irl;
pub mod lab;
pub mod learn;
pub mod math;
pub mod mdp;
pub mod nn;
pub mod notice;
pub mod number;
#[cfg(all(target_arch = "wasm32", target_feature = "simd128"))]
pub mod pairs;
pub mod palette;
pub mod plan;
pub mod report;
pub mod rng;
pub mod saved;
pub mod series;
pub mod share;
pub mod shortcuts;
pub mod solve;
pub mod view_module;
pub mod workloads;

#[cfg(target_arch = "wasm32")]
pub mod ui;
