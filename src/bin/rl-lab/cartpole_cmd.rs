//! `rl-lab cartpole`: simulate the cart-pole and train its learners.
//!
//! - `simulate --state x,ẋ,θ,θ̇ --actions RRLL…` prints
//!   `{"states": [[x, ẋ, θ, θ̇], …], "terminated_at": step or null}` with
//!   `--format json`. `states[0]` is the initial state and `states[k]` the
//!   state after action k, so there is one state more than actions taken;
//!   step 1 is the first action. The run stops at the first step whose state
//!   fails (|x| > 2.4 or |θ| > 12°), and that step is `terminated_at`. The
//!   500-step limit of training episodes does not apply here: every action
//!   given is taken until the pole falls.
//! - `train --learner boxes|reinforce|finite-difference|imitation` trains from
//!   `--seed` and evaluates the greedy policy on `--eval-episodes` random
//!   starts, printing `{"episode_lengths": […], "evaluation": {"episodes": …,
//!   "mean_length": …, "min_length": …, …}}` with `--format json`. The
//!   training generator is `LabRng::new(seed)`, the evaluation one
//!   `LabRng::new(seed ^ EVALUATION_SEED_SALT)` (xoshiro256++, the same on
//!   every platform): the same seed prints the same output, and the same run
//!   as the web page's Cart-pole tab with that seed.
//! - `--until-solved` (boxes, reinforce, finite-difference) trains as the
//!   Cart-pole tab does ([`rl_lab::cartpole::training::TrainingRun`]): chunks
//!   of 10 episodes, each followed by the evaluation, stopping at the first
//!   whose greedy policy balances; `--episodes` is then the budget. BOXES
//!   trains this way by default (budget 20 000): its policy after a fixed
//!   number of episodes can be worse than one it had on the way (seed 11:
//!   mean 430 after 10 000 episodes).
//! - `train --learner dqn|reinforce-nn` trains the deep learners
//!   ([`rl_lab::deep`]) with their cart-pole defaults and the seed in their
//!   config by the Deep RL view's protocol ([`rl_lab::deep::training`]):
//!   the greedy policy is checked every 10 episodes, training stops at the
//!   first check with a mean length ≥ 475, and a run that never gets there
//!   hands back the network of its best check, not the last one (a DQN can
//!   balance and then forget). `--keep-last` trains the whole budget without
//!   checks and keeps the last network. The JSON says which network it is
//!   (`"returned_network": {"reason": "solved" | "best_check" | "last",
//!   "episode": …, "check": …}`) and the evaluation is that network's.
//!   `--save-network FILE` writes it in the `rl-lab-network` JSON format.
//! - Every training run shows its progress on stderr; Ctrl-C stops it at
//!   the next chunk of episodes, prints what was learned so far with
//!   `"interrupted": true`, and exits 130 ([`crate::progress`]).

use crate::cli::Failure;
use clap::{Subcommand, ValueEnum};
use rl_lab::cartpole::training::TrainingRun;
use rl_lab::cartpole::{
    physics, AnyLearner, Evaluation, Integrator, Learner, LearnerKind, Params, RewardMode, State, EVALUATION_SEED_SALT,
};
use rl_lab::deep::training::{self, Keep, ReturnedNetwork, Scoring, Trainee};
use rl_lab::deep::{CartPoleTask, Dqn, DqnConfig, ReinforceNn, ReinforceNnConfig};
use rl_lab::rng::LabRng;
use serde::Serialize;
use std::path::PathBuf;

/// Most actions `simulate` takes, and most training episodes `train` runs.
const MAX_ACTIONS: usize = physics::MAX_STEP_LIMIT;
const MAX_EPISODES: usize = 1_000_000;

#[derive(clap::Args)]
pub struct CartpoleArgs {
    #[command(subcommand)]
    command: CartpoleCommand,
}

#[derive(Subcommand)]
enum CartpoleCommand {
    /// Apply a sequence of pushes from a given state and print the states.
    Simulate(SimulateArgs),
    /// Train a learner from a seed and evaluate its greedy policy.
    Train(TrainArgs),
}

#[derive(ValueEnum, Clone, Copy, Debug, PartialEq)]
enum IntegratorArg {
    Euler,
    SemiImplicit,
}

#[derive(ValueEnum, Clone, Copy, Debug, PartialEq)]
enum RewardArg {
    /// +1 per step (Gymnasium CartPole-v1).
    Gymnasium,
    /// 0 per step, −1 on failure (Barto et al.'s BOXES).
    Boxes,
}

#[derive(ValueEnum, Clone, Copy, Debug, PartialEq)]
enum LearnerArg {
    Boxes,
    Reinforce,
    FiniteDifference,
    Imitation,
    /// Deep Q-learning with experience replay (a network of 128 ReLU units).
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
struct SimulateArgs {
    /// The initial state x,ẋ,θ,θ̇ (m, m/s, rad, rad/s).
    #[arg(long, allow_hyphen_values = true, default_value = "0,0,0,0")]
    state: String,
    /// The pushes, one letter a step: L (left) or R (right).
    #[arg(long)]
    actions: String,
    #[arg(long, value_enum, default_value = "euler")]
    integrator: IntegratorArg,
    #[arg(long, value_enum, default_value = "table")]
    format: Format,
}

#[derive(clap::Args)]
struct TrainArgs {
    #[arg(long, value_enum)]
    learner: LearnerArg,
    /// Training episodes (default: boxes until solved within 20000, reinforce 1000,
    /// finite-difference 2000, imitation 10, dqn 500, reinforce-nn 1000).
    #[arg(long)]
    episodes: Option<usize>,
    /// Stop once the greedy policy's mean evaluation length reaches 475 (checked every 10
    /// episodes; not for imitation); --episodes is then the budget. The default for boxes,
    /// dqn and reinforce-nn.
    #[arg(long)]
    until_solved: bool,
    /// dqn, reinforce-nn: train the whole budget without checks and keep the last network
    /// (by default training stops once balanced and otherwise keeps the best checked network).
    #[arg(long, conflicts_with = "until_solved")]
    keep_last: bool,
    /// dqn, reinforce-nn: write the trained network to FILE (JSON).
    #[arg(long)]
    save_network: Option<PathBuf>,
    #[arg(long, default_value_t = 0)]
    seed: u64,
    /// Evaluation episodes of the greedy policy after training.
    #[arg(long, default_value_t = 100)]
    eval_episodes: usize,
    #[arg(long, value_enum, default_value = "euler")]
    integrator: IntegratorArg,
    #[arg(long, value_enum, default_value = "gymnasium")]
    reward: RewardArg,
    /// The step limit of an episode.
    #[arg(long, default_value_t = physics::MAX_STEPS)]
    max_steps: usize,
    #[arg(long, value_enum, default_value = "table")]
    format: Format,
}

pub fn run(args: CartpoleArgs) -> Result<(), Failure> {
    match args.command {
        CartpoleCommand::Simulate(a) => simulate(a),
        CartpoleCommand::Train(a) => train(a),
    }
}

fn integrator(a: IntegratorArg) -> Integrator {
    match a {
        IntegratorArg::Euler => Integrator::Euler,
        IntegratorArg::SemiImplicit => Integrator::SemiImplicitEuler,
    }
}

/// Parses `x,ẋ,θ,θ̇`.
fn parse_state(text: &str) -> Result<State, Failure> {
    let parts: Vec<&str> = text.split(',').map(str::trim).collect();
    if parts.len() != 4 {
        return Err(Failure(format!(
            "--state needs 4 comma-separated numbers x,xdot,theta,thetadot; got {} in `{text}`",
            parts.len()
        )));
    }
    let mut v = [0.0; 4];
    for (slot, part) in v.iter_mut().zip(&parts) {
        *slot = match part.parse::<f64>() {
            Ok(n) if n.is_finite() => n,
            _ => return Err(Failure(format!("--state: `{part}` is not a finite number"))),
        };
    }
    Ok(State::from_array(v))
}

/// Parses `RRLL…` (case-insensitive; spaces and commas are ignored).
fn parse_actions(text: &str) -> Result<Vec<physics::Action>, Failure> {
    let mut actions = Vec::new();
    for (i, c) in text.chars().filter(|c| !c.is_whitespace() && *c != ',').enumerate() {
        match physics::Action::from_letter(c) {
            Some(a) => actions.push(a),
            None => return Err(Failure(format!("--actions: `{c}` (action {}) is not L or R", i + 1))),
        }
        if actions.len() > MAX_ACTIONS {
            return Err(Failure(format!("--actions: at most {MAX_ACTIONS} actions")));
        }
    }
    Ok(actions)
}

#[derive(Serialize)]
struct SimulateReport {
    states: Vec<[f64; 4]>,
    terminated_at: Option<usize>,
}

fn simulate(args: SimulateArgs) -> Result<(), Failure> {
    let start = parse_state(&args.state)?;
    let actions = parse_actions(&args.actions)?;
    let params = Params {
        integrator: integrator(args.integrator),
        ..Params::default()
    };
    params.validate()?;
    if params.failed(&start) {
        return Err(Failure(format!(
            "the initial state is already outside |x| ≤ {} and |θ| ≤ {:.4} rad",
            params.x_threshold, params.theta_threshold
        )));
    }
    let mut states = vec![start];
    let mut terminated_at = None;
    let mut s = start;
    for (k, a) in actions.iter().enumerate() {
        s = physics::step(&params, s, *a);
        states.push(s);
        if params.failed(&s) {
            terminated_at = Some(k + 1);
            break;
        }
    }
    match args.format {
        Format::Json => {
            let report = SimulateReport {
                states: states.iter().map(|s| s.to_array()).collect(),
                terminated_at,
            };
            println!("{}", serde_json::to_string(&report)?);
        }
        Format::Table => {
            println!(
                "cart-pole, {} integration, τ = {} s",
                params.integrator.name(),
                params.tau
            );
            println!(
                "{:>6} {:>6} {:>12} {:>12} {:>12} {:>12}",
                "step", "action", "x", "x_dot", "theta", "theta_dot"
            );
            for (k, s) in states.iter().enumerate() {
                let action = if k == 0 {
                    "start".to_string()
                } else {
                    actions[k - 1].letter().to_string()
                };
                println!(
                    "{k:>6} {action:>6} {:>12.6} {:>12.6} {:>12.6} {:>12.6}",
                    s.x, s.x_dot, s.theta, s.theta_dot
                );
            }
            match terminated_at {
                Some(k) => println!("terminated at step {k} (|x| > {} or |θ| > 12°)", params.x_threshold),
                None => println!("still up after {} steps", states.len() - 1),
            }
        }
    }
    Ok(())
}

#[derive(Serialize)]
struct TrainReport<'a> {
    learner: &'static str,
    seed: u64,
    episodes: usize,
    episode_lengths: &'a [usize],
    /// The deep learners: which network the evaluation is of.
    #[serde(skip_serializing_if = "Option::is_none")]
    returned_network: Option<ReturnedNetwork>,
    /// Stopped by Ctrl-C before its budget or goal.
    interrupted: bool,
    evaluation: EvaluationReport,
}

#[derive(Serialize)]
struct EvaluationReport {
    episodes: usize,
    mean_length: f64,
    min_length: usize,
    max_length: usize,
    successes: usize,
}

impl From<&Evaluation> for EvaluationReport {
    fn from(e: &Evaluation) -> Self {
        EvaluationReport {
            episodes: e.episodes,
            mean_length: e.mean_length,
            min_length: e.min_length,
            max_length: e.max_length,
            successes: e.successes,
        }
    }
}

/// What a training run of the command produced.
struct Trained {
    lengths: Vec<usize>,
    evaluation: Evaluation,
    returned_network: Option<ReturnedNetwork>,
}

/// Trains a deep learner by the view's protocol ([`training::train_checked`]),
/// with progress on stderr and Ctrl-C stopping it; evaluates the network the
/// protocol returns.
fn train_deep(kind: LearnerArg, params: Params, args: &TrainArgs, episodes: usize) -> Result<Trained, Failure> {
    let task = CartPoleTask::new(params)?;
    let scoring = Scoring::Length {
        max_steps: params.max_steps,
    };
    let mut learner: Box<dyn Trainee> = match kind {
        LearnerArg::Dqn => Box::new((
            Dqn::new(
                task,
                DqnConfig {
                    seed: args.seed,
                    ..DqnConfig::cartpole()
                },
            )?,
            scoring,
        )),
        _ => Box::new((
            ReinforceNn::new(
                task,
                ReinforceNnConfig {
                    seed: args.seed,
                    ..ReinforceNnConfig::cartpole()
                },
            )?,
            scoring,
        )),
    };
    let keep = if args.keep_last { Keep::Last } else { Keep::Best };
    let name = if kind == LearnerArg::Dqn { "dqn" } else { "reinforce-nn" };
    let mut progress = crate::progress::Progress::new(&format!("cartpole {name}"), episodes);
    let outcome = training::train_checked(&mut learner, episodes, args.seed, scoring, keep, |p| {
        let note = p
            .last_check
            .map(|c| format!("last check: mean length {:.1}", c.score))
            .unwrap_or_default();
        progress.update(p.episodes, &note);
        !crate::progress::interrupted()
    })?;
    progress.finish();
    if let Some(path) = &args.save_network {
        std::fs::write(path, learner.network().to_json())
            .map_err(|e| Failure(format!("cannot write {}: {e}", path.display())))?;
    }
    let mut rng = LabRng::new(args.seed ^ EVALUATION_SEED_SALT);
    let lengths = (0..args.eval_episodes)
        .map(|_| learner.score_one(&mut rng) as usize)
        .collect();
    Ok(Trained {
        lengths: outcome.played.iter().map(|p| p.length).collect(),
        evaluation: Evaluation::new(lengths, params.max_steps),
        returned_network: Some(outcome.returned),
    })
}

fn train(args: TrainArgs) -> Result<(), Failure> {
    let kind = match args.learner {
        LearnerArg::Boxes => Some(LearnerKind::Boxes),
        LearnerArg::Reinforce => Some(LearnerKind::Reinforce),
        LearnerArg::FiniteDifference => Some(LearnerKind::FiniteDifference),
        LearnerArg::Imitation => Some(LearnerKind::Imitation),
        LearnerArg::Dqn | LearnerArg::ReinforceNn => None,
    };
    let name = match (kind, args.learner) {
        (Some(k), _) => k.name(),
        (None, LearnerArg::Dqn) => "dqn",
        (None, _) => "reinforce-nn",
    };
    // BOXES' final policy after a fixed budget can be worse than one it had
    // on the way: by default it trains until solved, as on the page.
    let until_solved = args.until_solved || (args.episodes.is_none() && args.learner == LearnerArg::Boxes);
    let episodes = args.episodes.unwrap_or(match args.learner {
        LearnerArg::Boxes => 20_000,
        LearnerArg::Reinforce => 1000,
        LearnerArg::FiniteDifference => 2000,
        LearnerArg::Imitation => 10,
        LearnerArg::Dqn => 500,
        LearnerArg::ReinforceNn => 1000,
    });
    if episodes == 0 {
        return Err(Failure(
            "--episodes must be at least 1: a run of 0 episodes learns nothing".into(),
        ));
    }
    if episodes > MAX_EPISODES {
        return Err(Failure(format!("--episodes: at most {MAX_EPISODES}, got {episodes}")));
    }
    if args.eval_episodes > MAX_EPISODES {
        return Err(Failure(format!(
            "--eval-episodes: at most {MAX_EPISODES}, got {}",
            args.eval_episodes
        )));
    }
    if kind.is_some() && args.save_network.is_some() {
        return Err(Failure(format!(
            "--save-network is for --learner dqn or reinforce-nn, not {name}"
        )));
    }
    if kind == Some(LearnerKind::Imitation) && args.until_solved {
        return Err(Failure(
            "--until-solved is not for --learner imitation: it fits once".to_string(),
        ));
    }
    let params = Params {
        integrator: integrator(args.integrator),
        reward: match args.reward {
            RewardArg::Gymnasium => RewardMode::PlusOnePerStep,
            RewardArg::Boxes => RewardMode::MinusOneOnFailure,
        },
        max_steps: args.max_steps,
        ..Params::default()
    };
    if args.keep_last && kind.is_some() {
        return Err(Failure(format!(
            "--keep-last is for --learner dqn or reinforce-nn (their checks keep the best network), not {name}"
        )));
    }
    crate::progress::catch_interrupt();
    let (lengths, evaluation, returned_network) = match kind {
        Some(kind) => {
            let mut learner = AnyLearner::new(kind, params)?;
            let mut eval_rng = LabRng::new(args.seed ^ EVALUATION_SEED_SALT);
            if until_solved {
                let mut run = TrainingRun::new(learner, args.seed, episodes, 0.0);
                run.run_to_end();
                let trained = run.learner().expect("a learner's run has its learner");
                let evaluation = trained.evaluate(args.eval_episodes, &mut eval_rng);
                (run.lengths, evaluation, None)
            } else {
                let mut rng = LabRng::new(args.seed);
                let lengths = learner.train_episodes(episodes, &mut rng);
                (lengths, learner.evaluate(args.eval_episodes, &mut eval_rng), None)
            }
        }
        None => {
            let t = train_deep(args.learner, params, &args, episodes)?;
            (t.lengths, t.evaluation, t.returned_network)
        }
    };
    let interrupted = crate::progress::interrupted();
    let episodes = lengths.len();
    match args.format {
        Format::Json => {
            let report = TrainReport {
                learner: name,
                seed: args.seed,
                episodes,
                episode_lengths: &lengths,
                returned_network,
                interrupted,
                evaluation: (&evaluation).into(),
            };
            println!("{}", serde_json::to_string(&report)?);
        }
        Format::Table => {
            println!(
                "cart-pole, {} learner, seed {}, {} training episodes ({} integration, {} reward, limit {} steps)",
                name,
                args.seed,
                episodes,
                params.integrator.name(),
                params.reward.name(),
                params.max_steps
            );
            // Ten rows of training progress.
            let block = episodes.div_ceil(10).max(1);
            println!("\n{:>17} {:>12} {:>8} {:>8}", "episodes", "mean length", "min", "max");
            for (i, chunk) in lengths.chunks(block).enumerate() {
                let mean = chunk.iter().sum::<usize>() as f64 / chunk.len() as f64;
                let first = i * block + 1;
                let last = first + chunk.len() - 1;
                println!(
                    "{:>17} {mean:>12.1} {:>8} {:>8}",
                    format!("{first}–{last}"),
                    chunk.iter().min().copied().unwrap_or(0),
                    chunk.iter().max().copied().unwrap_or(0)
                );
            }
            if interrupted {
                println!("\ninterrupted by Ctrl-C after {episodes} episodes");
            }
            if let Some(r) = returned_network {
                let which = match (r.reason, r.check) {
                    (training::Returned::Solved, Some(c)) => format!(
                        "the network balanced at the check after episode {} (mean length {:.1} over {} episodes)",
                        r.episode, c.score, c.evaluated
                    ),
                    (training::Returned::BestCheck, Some(c)) => format!(
                        "not balanced; the network kept is the best checked one, from episode {} (mean length {:.1} over {} episodes)",
                        r.episode, c.score, c.evaluated
                    ),
                    _ => format!("the network after the last episode, {}", r.episode),
                };
                println!("\n{which}");
            }
            println!(
                "\ngreedy policy on {} evaluation episodes: mean length {:.1}, min {}, max {}, {} reached the limit of {}",
                evaluation.episodes,
                evaluation.mean_length,
                evaluation.min_length,
                evaluation.max_length,
                evaluation.successes,
                params.max_steps
            );
        }
    }
    Ok(())
}
