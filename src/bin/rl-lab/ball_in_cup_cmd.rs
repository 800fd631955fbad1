//! `rl-lab ball-in-cup`: simulate the ball-in-a-cup toy and train the policy
//! search methods on it.
//!
//! - `simulate [--params FILE.json] [--stride N] [--format json]` runs θ (the
//!   file's `theta`, else its starting policy, else the built-in
//!   demonstration) for the rollout's duration and prints, with
//!   `--format json`, `{"time_step", "sample_interval", "times": […],
//!   "hand": [[x, y], …], "ball": [[x, y], …], "taut": […], "caught": bool,
//!   "reward": r, "t_c": t or null, "crossing": {…} or null}` — every N-th
//!   step (default 10: 10 ms at τ_s = 1 ms), with `hand` the cup's bottom and
//!   `crossing` the numbers of the reward formula at t_c.
//! - `train --learner power|finite-difference|reinforce [--rollouts N]
//!   [--seed S] [--params FILE.json] [--format json]` prints
//!   `{"learner", "seed", "rollouts", "returns": [one per rollout],
//!   "first_catch": rollout index (0-based) or null, "best_return": r,
//!   "params": the best rollout's θ, "final_params": θ after the last
//!   update}`. The generator is `LabRng::new(seed)`: the same arguments print
//!   the same output. The seed, the learners' settings and the rollouts come
//!   from the file's `search` section when the flags do not give them (the
//!   flags win), so the run file the Policy search view downloads replays
//!   the page's runs: `train --learner power --params run.json` prints the
//!   returns the page showed for PoWER.
//!
//! The parameter file's format is documented in `rl_lab::ball_in_cup::setup`
//! (and the README); `{"theta": […]}` with the printed `params` replays the
//! best rollout.

use crate::cli::Failure;
use clap::{Subcommand, ValueEnum};
use rl_lab::ball_in_cup::{BallInCup, Crossing, PolicySearch, SearchMethod, TaskSetup};
use serde::Serialize;
use std::path::PathBuf;

/// Most rollouts one `train` may ask for.
const MAX_ROLLOUTS: usize = 1_000_000;

#[derive(clap::Args)]
pub struct BallInCupArgs {
    #[command(subcommand)]
    command: BallInCupCommand,
}

#[derive(Subcommand)]
enum BallInCupCommand {
    /// Run one rollout and print the trajectory and the reward.
    Simulate(SimulateArgs),
    /// Learn from the demonstration by policy search and print the returns.
    Train(TrainArgs),
}

#[derive(ValueEnum, Clone, Copy, Debug, PartialEq)]
enum LearnerArg {
    Power,
    FiniteDifference,
    Reinforce,
}

#[derive(ValueEnum, Clone, Copy, Debug, PartialEq)]
enum Format {
    Table,
    Json,
}

#[derive(clap::Args)]
struct SimulateArgs {
    /// A parameter file (JSON; see the README): physics, reward, primitive or demonstration, theta.
    #[arg(long)]
    params: Option<PathBuf>,
    /// Print every N-th simulation step.
    #[arg(long, default_value_t = 10)]
    stride: usize,
    #[arg(long, value_enum, default_value = "table")]
    format: Format,
}

#[derive(clap::Args)]
struct TrainArgs {
    #[arg(long, value_enum)]
    learner: LearnerArg,
    /// Rollouts to run [default: the file's `search.rollouts`, else its `search.budget`, else 200].
    #[arg(long)]
    rollouts: Option<usize>,
    /// The generator's seed [default: the file's `search.seed`, else 0].
    #[arg(long)]
    seed: Option<u64>,
    /// A parameter file or a run file of the Policy search view (JSON; see
    /// the README); its theta, if any, is θ_0.
    #[arg(long)]
    params: Option<PathBuf>,
    #[arg(long, value_enum, default_value = "table")]
    format: Format,
}

pub fn run(args: BallInCupArgs) -> Result<(), Failure> {
    match args.command {
        BallInCupCommand::Simulate(a) => simulate(a),
        BallInCupCommand::Train(a) => train(a),
    }
}

fn read_setup(path: &Option<PathBuf>) -> Result<TaskSetup, Failure> {
    Ok(match path {
        Some(p) => {
            let text = std::fs::read_to_string(p).map_err(|e| Failure(format!("cannot read {}: {e}", p.display())))?;
            TaskSetup::from_json(&text).map_err(|e| Failure(format!("{}: {e}", p.display())))?
        }
        None => TaskSetup::default(),
    })
}

fn load(path: &Option<PathBuf>) -> Result<(BallInCup, Vec<f64>), Failure> {
    Ok(read_setup(path)?.build()?)
}

#[derive(Serialize)]
struct SimulateReport {
    time_step: f64,
    sample_interval: f64,
    times: Vec<f64>,
    hand: Vec<[f64; 2]>,
    ball: Vec<[f64; 2]>,
    taut: Vec<bool>,
    caught: bool,
    reward: f64,
    t_c: Option<f64>,
    crossing: Option<Crossing>,
}

fn simulate(args: SimulateArgs) -> Result<(), Failure> {
    if args.stride == 0 {
        return Err(Failure("--stride must be at least 1".into()));
    }
    let (task, theta) = load(&args.params)?;
    let trace = task.simulate(&theta, args.stride)?;
    let trial = trace.trial;
    match args.format {
        Format::Json => {
            let report = SimulateReport {
                time_step: task.params().time_step,
                sample_interval: trace.sample_interval,
                times: trace.times,
                hand: trace.hand.iter().map(|p| p.to_array()).collect(),
                ball: trace.ball.iter().map(|p| p.to_array()).collect(),
                taut: trace.taut,
                caught: trial.caught,
                reward: trial.reward,
                t_c: trial.crossing_time(),
                crossing: trial.crossing,
            };
            println!("{}", serde_json::to_string(&report)?);
        }
        Format::Table => {
            let p = task.params();
            println!(
                "ball-in-a-cup: string {} m, cup {} m wide and {} m deep, τ_s = {} s, {} s",
                p.string_length,
                2.0 * p.cup_inner_radius,
                p.cup_depth,
                p.time_step,
                p.duration
            );
            println!(
                "{:>7} {:>9} {:>9} {:>9} {:>9} {:>7}",
                "t (s)", "hand x", "hand y", "ball x", "ball y", "string"
            );
            for i in 0..trace.times.len() {
                println!(
                    "{:>7.3} {:>9.4} {:>9.4} {:>9.4} {:>9.4} {:>7}",
                    trace.times[i],
                    trace.hand[i].x,
                    trace.hand[i].y,
                    trace.ball[i].x,
                    trace.ball[i].y,
                    if trace.taut[i] { "taut" } else { "slack" }
                );
            }
            match trial.crossing {
                Some(c) => println!(
                    "{}\n{}",
                    c.formula(),
                    if c.caught {
                        "caught"
                    } else {
                        "missed: the ball passed the rim line outside the cup"
                    }
                ),
                None => println!("r = 0: the ball never came down past the rim line"),
            }
        }
    }
    Ok(())
}

#[derive(Serialize)]
struct TrainReport<'a> {
    learner: &'static str,
    seed: u64,
    rollouts: usize,
    returns: &'a [f64],
    first_catch: Option<usize>,
    best_return: f64,
    params: &'a [f64],
    final_params: &'a [f64],
    /// Stopped by Ctrl-C before all rollouts ran.
    interrupted: bool,
}

fn train(args: TrainArgs) -> Result<(), Failure> {
    let setup = read_setup(&args.params)?;
    let search = setup.search_or_default();
    let rollouts = args.rollouts.unwrap_or(search.rollouts_to_run());
    let seed = args.seed.unwrap_or(search.seed);
    if rollouts == 0 || rollouts > MAX_ROLLOUTS {
        return Err(Failure(format!(
            "--rollouts must lie in [1, {MAX_ROLLOUTS}], got {rollouts}"
        )));
    }
    let method = match args.learner {
        LearnerArg::Power => SearchMethod::Power,
        LearnerArg::FiniteDifference => SearchMethod::FiniteDifference,
        LearnerArg::Reinforce => SearchMethod::Reinforce,
    };
    let (task, theta) = setup.build()?;
    let mut run = PolicySearch::from_theta(task, method, search.config, seed, theta)?;
    crate::progress::catch_interrupt();
    let mut progress =
        crate::progress::Progress::counting(&format!("ball-in-cup {}", method.name()), rollouts, "rollouts");
    let mut done = 0;
    while done < rollouts && !crate::progress::interrupted() {
        let chunk = 10.min(rollouts - done);
        run.train(chunk);
        done += chunk;
        progress.update(done, "");
    }
    progress.finish();
    let rollouts = done;
    let returns = run.returns();
    // At least one rollout ran.
    let best = run.best().expect("a rollout ran");
    match args.format {
        Format::Json => {
            let report = TrainReport {
                learner: method.name(),
                seed,
                rollouts,
                returns: &returns,
                first_catch: run.first_catch(),
                best_return: best.trial.reward,
                params: &best.theta,
                final_params: run.theta(),
                interrupted: crate::progress::interrupted(),
            };
            println!("{}", serde_json::to_string(&report)?);
        }
        Format::Table => {
            println!(
                "ball-in-a-cup, {} from the demonstration, seed {}, {} rollouts, {} updates",
                method.name(),
                seed,
                rollouts,
                run.updates()
            );
            let block = rollouts.div_ceil(10).max(1);
            println!("\n{:>13} {:>10} {:>10} {:>8}", "rollouts", "mean J", "max J", "catches");
            for (i, chunk) in run.rollouts().chunks(block).enumerate() {
                let mean = chunk.iter().map(|r| r.trial.reward).sum::<f64>() / chunk.len() as f64;
                let max = chunk.iter().map(|r| r.trial.reward).fold(0.0, f64::max);
                let catches = chunk.iter().filter(|r| r.trial.caught).count();
                let first = i * block;
                println!(
                    "{:>13} {mean:>10.4} {max:>10.4} {catches:>8}",
                    format!("{first}–{}", first + chunk.len() - 1)
                );
            }
            match run.first_catch() {
                Some(i) => println!("\nfirst catch: rollout {i}"),
                None => println!("\nno catch in {rollouts} rollouts"),
            }
            println!("best return: {:.4} (rollout {})", best.trial.reward, best.index);
        }
    }
    Ok(())
}
