//! Prints a question, its answer and what each typical mistake gives.
//!
//! `cargo run --example exercise_mistakes -- PRESET ROW COL SWEEP` (SWEEP 0: the fixed point).

use rl_lab::exercise::{aima_label, Exercise, Question};
use rl_lab::gridworld::presets;

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let (preset, row, col, sweep) = match &args[..] {
        [p, r, c, k] => (
            p.as_str(),
            r.parse().unwrap_or(0),
            c.parse().unwrap_or(0),
            k.parse().unwrap_or(0),
        ),
        _ => ("aima-4x3", 0, 1, 3),
    };
    let Some(p) = presets::find(preset) else {
        eprintln!("no preset {preset}");
        std::process::exit(1);
    };
    let q = if sweep == 0 {
        Question::optimal_utility(row, col)
    } else {
        Question::utility(row, col, sweep)
    }
    .with_decimals(4);
    let e = match Exercise::new(p.layout(), q) {
        Ok(e) => e,
        Err(err) => {
            eprintln!("{err}");
            std::process::exit(1);
        }
    };
    let label = aima_label(e.grid());
    println!("{}\nanswer: {}\n", e.prompt(&label), e.expected().show(6));
    for m in e.mistakes() {
        println!("{:<13} {:>12}  {}", m.diagnosis.name(), m.value.show(6), m.explanation);
    }
}
