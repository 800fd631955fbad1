//! `rl-lab puzzle`: CS188-style parameter puzzles.
//!
//! - `check --preset NAME --goal GOAL --gamma G --noise N --living-reward R
//!   [--format json]` solves the preset with those parameters, follows the
//!   greedy policy from the start without noise and prints
//!   `{"achieved": bool, "path": [[row, col], …], "ends_at": [row, col] or
//!   null, "explanation": "…"}` (rows and columns 0-based from the top). A
//!   parameter left out takes the puzzle's fixed value, else the preset's.
//!   `--not-possible` answers "no parameters do this" instead: `achieved`
//!   says whether that is right, and `path` is a solution's path when it is
//!   not.
//! - `list` prints the goals of each preset.

use crate::cli::Failure;
use clap::{Subcommand, ValueEnum};
use rl_lab::exercise::puzzle::{self, PuzzleAnswer, PuzzleParams, PUZZLES};
use rl_lab::gridworld::presets;

#[derive(clap::Args)]
pub struct PuzzleArgs {
    #[command(subcommand)]
    command: PuzzleCommand,
}

#[derive(Subcommand)]
enum PuzzleCommand {
    /// Check a parameter answer (γ, noise, living reward) to a puzzle.
    Check(CheckArgs),
    /// List the goals of each preset.
    List,
}

#[derive(ValueEnum, Clone, Copy, Debug, PartialEq)]
enum Format {
    Text,
    Json,
}

#[derive(clap::Args)]
struct CheckArgs {
    /// The preset the puzzle is played on (see `rl-lab puzzle list`).
    #[arg(long)]
    preset: String,
    /// The goal (see `rl-lab puzzle list`).
    #[arg(long)]
    goal: String,
    /// Discount γ in [0, 1].
    #[arg(long, allow_negative_numbers = true)]
    gamma: Option<f64>,
    /// Noise n in [0, 1].
    #[arg(long, allow_negative_numbers = true)]
    noise: Option<f64>,
    /// R(s) of the open cells.
    #[arg(long, allow_negative_numbers = true)]
    living_reward: Option<f64>,
    /// Answer "not possible" instead of parameters.
    #[arg(long, conflicts_with_all = ["gamma", "noise", "living_reward"])]
    not_possible: bool,
    #[arg(long, value_enum, default_value = "text")]
    format: Format,
}

pub fn run(args: PuzzleArgs) -> Result<(), Failure> {
    match args.command {
        PuzzleCommand::Check(a) => run_check(a),
        PuzzleCommand::List => {
            list();
            Ok(())
        }
    }
}

fn run_check(args: CheckArgs) -> Result<(), Failure> {
    if presets::find(&args.preset).is_none() {
        let names: Vec<&str> = presets::PRESETS.iter().map(|p| p.id).collect();
        return Err(Failure(format!(
            "no preset `{}`; the presets are: {}",
            args.preset,
            names.join(", ")
        )));
    }
    let puzzle = puzzle::lookup(&args.preset, &args.goal)?;
    let answer = if args.not_possible {
        PuzzleAnswer::NotPossible
    } else {
        let base = *puzzle.layout().params();
        PuzzleAnswer::Params(PuzzleParams {
            discount: args.gamma.or(puzzle.fixed.discount).unwrap_or(base.discount),
            noise: args.noise.or(puzzle.fixed.noise).unwrap_or(base.noise),
            living_reward: args
                .living_reward
                .or(puzzle.fixed.living_reward)
                .unwrap_or(base.living_reward),
        })
    };
    let outcome = puzzle.check(&answer)?;
    match args.format {
        Format::Json => println!(
            "{}",
            serde_json::to_string(&outcome).map_err(|e| Failure(e.to_string()))?
        ),
        Format::Text => {
            println!("{}", puzzle.title);
            println!("achieved: {}", if outcome.achieved { "yes" } else { "no" });
            if !outcome.path.is_empty() {
                let grid = puzzle.layout();
                let cells: Vec<String> = outcome
                    .path
                    .iter()
                    .map(|c| crate::cli::cell_label(&grid, c[0], c[1]))
                    .collect();
                println!("path: {}", cells.join(" → "));
            }
            println!("{}", outcome.explanation);
        }
    }
    Ok(())
}

fn list() {
    for preset in puzzle::presets_with_puzzles() {
        let name = presets::find(preset).map(|p| p.name()).unwrap_or(preset);
        println!("{preset} ({name})");
        for p in PUZZLES.iter().filter(|p| p.preset == preset) {
            let mut fixed = Vec::new();
            if let Some(v) = p.fixed.discount {
                fixed.push(format!("γ = {v}"));
            }
            if let Some(v) = p.fixed.noise {
                fixed.push(format!("noise = {v}"));
            }
            if let Some(v) = p.fixed.living_reward {
                fixed.push(format!("living reward = {v}"));
            }
            let fixed = if fixed.is_empty() {
                String::new()
            } else {
                format!(" [fixed: {}]", fixed.join(", "))
            };
            println!("  {:<20} {}{fixed}", p.id, p.title);
        }
    }
}
