//! Shared by the integration tests: the command-line runner and the golden
//! tables (`golden`), the browser tests' fresh page (`page`) and random
//! gridworlds (`random_grid`). Each test file that needs them says `mod common;`.
#![allow(dead_code)]

pub mod golden;
pub mod page;
pub mod random_grid;

use std::process::Command;

/// What a run of the `rl-lab` binary printed.
#[derive(Debug, Clone, PartialEq)]
pub struct CliRun {
    /// The exit status (−1 when killed by a signal).
    pub code: i32,
    pub out: String,
    pub err: String,
}

/// Runs the `rl-lab` binary this test build made.
pub fn rl_lab(args: &[&str]) -> CliRun {
    let out = Command::new(env!("CARGO_BIN_EXE_rl-lab"))
        .args(args)
        .output()
        .expect("the rl-lab binary runs");
    CliRun {
        code: out.status.code().unwrap_or(-1),
        out: String::from_utf8_lossy(&out.stdout).into_owned(),
        err: String::from_utf8_lossy(&out.stderr).into_owned(),
    }
}

/// Runs `rl-lab` and parses what it printed as JSON (it must succeed).
pub fn rl_lab_json(args: &[&str]) -> serde_json::Value {
    let run = rl_lab(args);
    assert_eq!(run.code, 0, "{args:?}: {}", run.err);
    serde_json::from_str(&run.out).unwrap_or_else(|e| panic!("{args:?}: {e}\n{}", run.out))
}
