//! `rl-lab catch train`: learn *Catch* (a ball falls down a 10 × 5 screen,
//! the paddle moves left, stays or moves right; +1 for a catch, −1 for a
//! miss) from the screen's 50 pixels with DQN or REINFORCE with a network.
//!
//! `--format json` prints `{"learner", "seed", "episodes", "returns": [one
//! per game], "evaluation": {"episodes": 100, "catch_rate": …}}`: the
//! learner's defaults with `--seed` in its config; the evaluation plays the
//! greedy policy on `--eval-episodes` games drawn from
//! `LabRng::new(seed ^ EVALUATION_SEED_SALT)`. The same seed prints the same
//! output. `--save-network FILE` writes the trained network in the
//! `rl-lab-network` JSON format.

use crate::cli::Failure;
use clap::{Subcommand, ValueEnum};
use rl_lab::cartpole::EVALUATION_SEED_SALT;
use rl_lab::deep::{catch, Catch, Dqn, DqnConfig, ReinforceNn, ReinforceNnConfig};
use rl_lab::rng::LabRng;
use serde::Serialize;
use std::path::PathBuf;

/// Most training games one run may ask for.
const MAX_EPISODES: usize = 1_000_000;

#[derive(clap::Args)]
pub struct CatchArgs {
    #[command(subcommand)]
    command: CatchCommand,
}

#[derive(Subcommand)]
enum CatchCommand {
    /// Train a learner from the pixels and evaluate its greedy policy.
    Train(TrainArgs),
}

#[derive(ValueEnum, Clone, Copy, Debug, PartialEq)]
enum LearnerArg {
    /// Deep Q-learning with experience replay.
    Dqn,
    /// REINFORCE with a network policy and a learned baseline.
    ReinforceNn,
}

#[derive(ValueEnum, Clone, Copy, Debug, PartialEq)]
enum Format {
    Table,
    Json,
}

#[derive(clap::Args)]
struct TrainArgs {
    #[arg(long, value_enum)]
    learner: LearnerArg,
    /// Training games (default: dqn 500, reinforce-nn 2000).
    #[arg(long)]
    episodes: Option<usize>,
    #[arg(long, default_value_t = 0)]
    seed: u64,
    /// Evaluation games of the greedy policy after training.
    #[arg(long, default_value_t = 100)]
    eval_episodes: usize,
    /// Write the trained network to FILE (JSON).
    #[arg(long)]
    save_network: Option<PathBuf>,
    #[arg(long, value_enum, default_value = "table")]
    format: Format,
}

#[derive(Serialize)]
struct TrainReport<'a> {
    learner: &'static str,
    seed: u64,
    episodes: usize,
    returns: &'a [f64],
    evaluation: EvaluationReport,
}

#[derive(Serialize)]
struct EvaluationReport {
    episodes: usize,
    catch_rate: f64,
}

pub fn run(args: CatchArgs) -> Result<(), Failure> {
    match args.command {
        CatchCommand::Train(a) => train(a),
    }
}

fn train(args: TrainArgs) -> Result<(), Failure> {
    let episodes = args.episodes.unwrap_or(match args.learner {
        LearnerArg::Dqn => 500,
        LearnerArg::ReinforceNn => 2000,
    });
    for (flag, n) in [("--episodes", episodes), ("--eval-episodes", args.eval_episodes)] {
        if n > MAX_EPISODES {
            return Err(Failure(format!("{flag}: at most {MAX_EPISODES}, got {n}")));
        }
    }
    let mut eval_rng = LabRng::new(args.seed ^ EVALUATION_SEED_SALT);
    let max_steps = catch::GAME_STEPS;
    let (name, returns, eval_returns, network) = match args.learner {
        LearnerArg::Dqn => {
            let config = DqnConfig {
                seed: args.seed,
                ..DqnConfig::catch()
            };
            let mut dqn = Dqn::new(Catch::new(), config)?;
            let returns: Vec<f64> = dqn.train_episodes(episodes).iter().map(|e| e.return_).collect();
            let eval: Vec<f64> = dqn
                .evaluate(args.eval_episodes, &mut eval_rng, max_steps)
                .iter()
                .map(|e| e.return_)
                .collect();
            ("dqn", returns, eval, dqn.network().to_json())
        }
        LearnerArg::ReinforceNn => {
            let config = ReinforceNnConfig {
                seed: args.seed,
                ..ReinforceNnConfig::catch()
            };
            let mut agent = ReinforceNn::new(Catch::new(), config)?;
            let returns: Vec<f64> = agent.train_episodes(episodes).iter().map(|e| e.return_).collect();
            let eval: Vec<f64> = (0..args.eval_episodes)
                .map(|_| agent.greedy_rollout(&mut eval_rng, max_steps).total_reward())
                .collect();
            ("reinforce-nn", returns, eval, agent.network().to_json())
        }
    };
    if let Some(path) = &args.save_network {
        std::fs::write(path, network).map_err(|e| Failure(format!("cannot write {}: {e}", path.display())))?;
    }
    let caught = eval_returns.iter().filter(|r| **r > 0.0).count();
    let catch_rate = if eval_returns.is_empty() {
        0.0
    } else {
        caught as f64 / eval_returns.len() as f64
    };
    match args.format {
        Format::Json => {
            let report = TrainReport {
                learner: name,
                seed: args.seed,
                episodes,
                returns: &returns,
                evaluation: EvaluationReport {
                    episodes: eval_returns.len(),
                    catch_rate,
                },
            };
            println!("{}", serde_json::to_string(&report)?);
        }
        Format::Table => {
            println!(
                "catch ({} × {} screen, pixels in), {name} learner, seed {}, {episodes} training games",
                catch::ROWS,
                catch::COLUMNS,
                args.seed
            );
            let block = episodes.div_ceil(10).max(1);
            println!("\n{:>17} {:>12}", "games", "catch rate");
            for (i, chunk) in returns.chunks(block).enumerate() {
                let rate = chunk.iter().filter(|r| **r > 0.0).count() as f64 / chunk.len() as f64;
                let first = i * block + 1;
                println!("{:>17} {rate:>12.2}", format!("{first}–{}", first + chunk.len() - 1));
            }
            println!(
                "\ngreedy policy on {} evaluation games: caught {caught} (catch rate {catch_rate:.2})",
                eval_returns.len()
            );
        }
    }
    Ok(())
}
