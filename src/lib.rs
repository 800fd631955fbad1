//! RL Lab: reinforcement learning you can watch.
//!
//! The core (MDPs, gridworlds, solvers) is plain Rust with no web
//! dependency; the web UI lives in [`ui`], compiled only for wasm32.

pub mod cartpole;
pub mod gridworld;
pub mod learn;
pub mod mdp;
pub mod palette;
pub mod report;
pub mod rng;
pub mod saved;
pub mod share;
pub mod solve;
pub mod workloads;

#[cfg(target_arch = "wasm32")]
pub mod ui;
