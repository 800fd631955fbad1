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
//!
//! Training follows the Deep RL view's protocol ([`rl_lab::deep::training`]):
//! the greedy policy is checked every 10 games, training stops at the first
//! check with a catch rate ≥ 0.9, and a run that never gets there hands back
//! the network of its best check (`"returned_network"` says which);
//! `--keep-last` trains every game and keeps the last network. Progress goes
//! to stderr; Ctrl-C stops at the next 10 games, prints what was learned with
//! `"interrupted": true` and exits 130.

use crate::cli::Failure;
use clap::{Subcommand, ValueEnum};
use rl_lab::cartpole::EVALUATION_SEED_SALT;
use rl_lab::deep::training::{self, Keep, ReturnedNetwork, Scoring, Trainee};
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
    /// Train every game without checks and keep the last network (by default training stops
    /// at a catch rate of 0.9 and otherwise keeps the best checked network).
    #[arg(long)]
    keep_last: bool,
    #[arg(long, value_enum, default_value = "table")]
    format: Format,
}

#[derive(Serialize)]
struct TrainReport<'a> {
    learner: &'static str,
    seed: u64,
    episodes: usize,
    returns: &'a [f64],
    /// Which network the evaluation is of.
    returned_network: ReturnedNetwork,
    /// Stopped by Ctrl-C before its budget or goal.
    interrupted: bool,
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
    if episodes == 0 {
        return Err(Failure(
            "--episodes must be at least 1: a run of 0 episodes learns nothing".into(),
        ));
    }
    for (flag, n) in [("--episodes", episodes), ("--eval-episodes", args.eval_episodes)] {
        if n > MAX_EPISODES {
            return Err(Failure(format!("{flag}: at most {MAX_EPISODES}, got {n}")));
        }
    }
    let scoring = Scoring::Catches;
    let (name, mut learner): (&str, Box<dyn Trainee>) = match args.learner {
        LearnerArg::Dqn => (
            "dqn",
            Box::new((
                Dqn::new(
                    Catch::new(),
                    DqnConfig {
                        seed: args.seed,
                        ..DqnConfig::catch()
                    },
                )?,
                scoring,
            )),
        ),
        LearnerArg::ReinforceNn => (
            "reinforce-nn",
            Box::new((
                ReinforceNn::new(
                    Catch::new(),
                    ReinforceNnConfig {
                        seed: args.seed,
                        ..ReinforceNnConfig::catch()
                    },
                )?,
                scoring,
            )),
        ),
    };
    crate::progress::catch_interrupt();
    let keep = if args.keep_last { Keep::Last } else { Keep::Best };
    let mut progress = crate::progress::Progress::new(&format!("catch {name}"), episodes);
    let outcome = training::train_checked(&mut learner, episodes, args.seed, scoring, keep, |p| {
        let note = p
            .last_check
            .map(|c| format!("last check: catch rate {:.2}", c.score))
            .unwrap_or_default();
        progress.update(p.episodes, &note);
        !crate::progress::interrupted()
    })?;
    progress.finish();
    let returns: Vec<f64> = outcome.played.iter().map(|p| p.return_).collect();
    let episodes = returns.len();
    let mut eval_rng = LabRng::new(args.seed ^ EVALUATION_SEED_SALT);
    let eval_returns: Vec<f64> = (0..args.eval_episodes)
        .map(|_| learner.score_one(&mut eval_rng))
        .collect();
    let network = learner.network().to_json();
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
                returned_network: outcome.returned,
                interrupted: crate::progress::interrupted(),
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
            let r = outcome.returned;
            match (r.reason, r.check) {
                (training::Returned::Solved, Some(c)) => println!(
                    "\nsolved at the check after game {} (catch rate {:.2} over {} games)",
                    r.episode, c.score, c.evaluated
                ),
                (training::Returned::BestCheck, Some(c)) => println!(
                    "\nnot solved; the network kept is the best checked one, from game {} (catch rate {:.2} over {} games)",
                    r.episode, c.score, c.evaluated
                ),
                _ => println!("\nthe network after the last game, {}", r.episode),
            }
            println!(
                "\ngreedy policy on {} evaluation games: caught {caught} (catch rate {catch_rate:.2})",
                eval_returns.len()
            );
        }
    }
    Ok(())
}
