//! Searches every puzzle's parameter grid and prints what achieves its goal:
//! how the solutions and failing sets in `rl_lab::exercise::puzzle::PUZZLES`
//! were found, and the evidence for "not possible".
//!
//! `cargo run --release --example puzzle_search [fine]` (`fine`: γ and the
//! noise in steps of 0.01, the living reward from −100 to 100).

use rl_lab::exercise::puzzle::{SearchGrid, PUZZLES};

fn main() {
    let fine = std::env::args().any(|a| a == "fine");
    let grid = if fine {
        let steps = |n: usize| (0..=n).map(|i| i as f64 / n as f64).collect::<Vec<_>>();
        let mut living_rewards: Vec<f64> = (-100..=100).map(|i| i as f64 / 10.0).collect();
        living_rewards.extend([-100.0, -50.0, -20.0, 20.0, 50.0, 100.0]);
        SearchGrid {
            discounts: steps(100),
            noises: steps(100),
            living_rewards,
        }
    } else {
        SearchGrid::standard()
    };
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
