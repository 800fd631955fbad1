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
mod progress;
#[cfg(not(target_arch = "wasm32"))]
mod puzzle_cmd;
#[cfg(not(target_arch = "wasm32"))]
mod topics;

#[cfg(not(target_arch = "wasm32"))]
fn main() {
    restore_sigpipe();
    let code = cli::main();
    // A run stopped by Ctrl-C printed what it had: it still says so.
    if code == 0 && progress::interrupted() {
        std::process::exit(progress::EXIT_INTERRUPTED);
    }
    std::process::exit(code);
}

/// A closed pipe (`rl-lab … | head`) ends the program quietly, as it ends
/// `cat`: Rust ignores SIGPIPE, so `println!` would panic on the closed pipe.
#[cfg(all(unix, not(target_arch = "wasm32")))]
fn restore_sigpipe() {
    extern "C" {
        fn signal(signum: i32, handler: usize) -> usize;
    }
    const SIGPIPE: i32 = 13;
    const SIG_DFL: usize = 0;
    // SAFETY: signal(2) with SIG_DFL, before any thread exists; SIGPIPE is
    // 13 and SIG_DFL is 0 on every Unix Rust supports.
    unsafe {
        signal(SIGPIPE, SIG_DFL);
    }
}

#[cfg(all(not(unix), not(target_arch = "wasm32")))]
fn restore_sigpipe() {}

#[cfg(target_arch = "wasm32")]
fn main() {}
