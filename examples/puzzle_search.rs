//! Searches every puzzle's parameter grid and prints what achieves its goal:
//! how the solutions and failing sets in `rl_lab::exercise::puzzle::PUZZLES`
//! were found, and the evidence for "not possible".
//!
//! `cargo run --release --example puzzle_search` searches
//! [`SearchGrid::standard`] (γ and the noise in steps of 0.05, 19 living
//! rewards from −10 to 10); `tests/exercise.rs` also searches γ in steps of
//! 0.001 for the bridge puzzle that is not possible.

use rl_lab::exercise::puzzle::{SearchGrid, PUZZLES};

fn main() {
    let grid = SearchGrid::standard();
    for p in PUZZLES {
        let s = p.search(&grid);
        let total = s.solving.len() + s.failing + s.skipped;
        println!(
            "{} {}: {} of {} parameter sets achieve it ({} fail, {} do not converge)",
            p.preset,
            p.id,
            s.solving.len(),
            total,
            s.failing,
            s.skipped
        );
        for q in s.solving.iter().take(8) {
            println!(
                "    γ = {}, noise {}, living reward {}",
                q.discount, q.noise, q.living_reward
            );
        }
    }
}
