//! `rl-lab`: the command line face of RL Lab (native only).
//!
//! Every failure is one line on stderr and a non-zero exit status; nothing
//! here panics on bad input.

#[cfg(not(target_arch = "wasm32"))]
mod ball_in_cup_cmd;
#[cfg(not(target_arch = "wasm32"))]
mod cartpole_cmd;
#[cfg(not(target_arch = "wasm32"))]
mod catch_cmd;
#[cfg(not(target_arch = "wasm32"))]
mod cli;
#[cfg(not(target_arch = "wasm32"))]
mod demos_cmd;
#[cfg(not(target_arch = "wasm32"))]
mod exercise_cmd;
#[cfg(not(target_arch = "wasm32"))]
mod irl_cmd;
#[cfg(not(target_arch = "wasm32"))]
mod learn_cmd;
#[cfg(not(target_arch = "wasm32"))]
mod puzzle_cmd;

#[cfg(not(target_arch = "wasm32"))]
fn main() {
    std::process::exit(cli::main());
}

#[cfg(target_arch = "wasm32")]
fn main() {}
