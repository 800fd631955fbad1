//! Argument parsing and the subcommands.

use clap::{Parser, Subcommand, ValueEnum};
use rl_lab::gridworld::{layout, presets, GridError, Gridworld, NoiseModel, RewardConvention};
use rl_lab::report::GridReport;
use rl_lab::solve::{self, policy_iteration, value_iteration, Policy, Solution, Stopping, SweepMode};
use std::path::PathBuf;

#[derive(Parser)]
#[command(
    name = "rl-lab",
    version,
    about = "RL Lab on the command line: solve gridworld MDPs, learn from experience, simulate the cart-pole"
)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// List the preset layouts.
    Layouts,
    /// Solve a layout with value or policy iteration, or evaluate the random policy.
    Solve(SolveArgs),
    /// Simulate the cart-pole, or train a cart-pole learner.
    Cartpole(crate::cartpole_cmd::CartpoleArgs),
    /// Learn from experience on a layout (TD, Q-learning, SARSA, ADP, Dyna-Q, DQN) and print what was learned.
    Learn(crate::learn_cmd::LearnArgs),
    /// Simulate ball-in-a-cup, or learn it by policy search (finite differences, PoWER, REINFORCE).
    BallInCup(crate::ball_in_cup_cmd::BallInCupArgs),
    /// Learn the Catch game from its pixels (DQN, REINFORCE with a network).
    Catch(crate::catch_cmd::CatchArgs),
    /// Generate demonstrations on a layout from a policy and print the demonstration file.
    Demos(crate::demos_cmd::DemosArgs),
    /// Infer a reward from demonstrations (inverse RL), plan for it, and compare with behaviour cloning.
    Irl(crate::irl_cmd::IrlArgs),
    /// Check a student's Bellman update and name the mistake, or print an exercise sheet.
    Exercise(crate::exercise_cmd::ExerciseArgs),
    /// CS188-style parameter puzzles: check γ, noise and living reward against a goal.
    Puzzle(crate::puzzle_cmd::PuzzleArgs),
}

/// Where the layout comes from and the parameters that override its header.
#[derive(clap::Args, Debug, Clone)]
pub struct LayoutArgs {
    /// A layout file (text format, or JSON if it ends in .json).
    #[arg(conflicts_with = "preset", required_unless_present = "preset")]
    pub file: Option<PathBuf>,
    /// A preset layout by name (see `rl-lab layouts`).
    #[arg(long)]
    pub preset: Option<String>,
    /// Discount γ in [0, 1].
    #[arg(long, allow_negative_numbers = true)]
    pub gamma: Option<f64>,
    /// Noise n in [0, 1].
    #[arg(long, allow_negative_numbers = true)]
    pub noise: Option<f64>,
    #[arg(long, value_enum)]
    pub noise_model: Option<NoiseArg>,
    /// R(s) of open cells without their own reward.
    #[arg(long, allow_negative_numbers = true)]
    pub living_reward: Option<f64>,
    #[arg(long, value_enum)]
    pub convention: Option<ConventionArg>,
}

#[derive(ValueEnum, Clone, Copy, Debug)]
pub enum NoiseArg {
    Perpendicular,
    Stay,
    Adjacent,
}

#[derive(ValueEnum, Clone, Copy, Debug)]
pub enum ConventionArg {
    State,
    Transition,
}

#[derive(ValueEnum, Clone, Copy, Debug, PartialEq)]
enum Algorithm {
    ValueIteration,
    PolicyIteration,
}

#[derive(ValueEnum, Clone, Copy, Debug, PartialEq)]
enum PolicyArg {
    Optimal,
    Random,
}

#[derive(ValueEnum, Clone, Copy, Debug, PartialEq)]
enum Format {
    Table,
    Json,
    Csv,
    Latex,
}

#[derive(clap::Args)]
struct SolveArgs {
    #[command(flatten)]
    layout: LayoutArgs,
    #[arg(long, value_enum, default_value = "value-iteration")]
    algorithm: Algorithm,
    /// Run exactly K synchronous sweeps from U = 0 instead of to convergence.
    #[arg(long)]
    sweeps: Option<usize>,
    /// ε of the stopping rule ‖U_{k+1} − U_k‖ < ε(1 − γ)/γ.
    #[arg(long, default_value_t = solve::DEFAULT_TOLERANCE)]
    tolerance: f64,
    /// Sweep cap.
    #[arg(long, default_value_t = solve::DEFAULT_MAX_SWEEPS)]
    max_sweeps: usize,
    /// `random` evaluates the uniform random policy instead of optimising.
    #[arg(long, value_enum, default_value = "optimal")]
    policy: PolicyArg,
    /// Use in-place (Gauss–Seidel) sweeps for value iteration.
    #[arg(long)]
    in_place: bool,
    #[arg(long, value_enum, default_value = "table")]
    format: Format,
    /// Decimal places in the table and LaTeX formats.
    #[arg(long, default_value_t = 3)]
    decimals: usize,
}

/// A failure to report: one line on stderr.
pub struct Failure(pub String);

impl<E: std::fmt::Display> From<E> for Failure {
    fn from(e: E) -> Self {
        Failure(e.to_string())
    }
}

pub fn main() -> i32 {
    let cli = match Cli::try_parse() {
        Ok(cli) => cli,
        Err(e) => {
            let _ = e.print();
            return if e.use_stderr() { 2 } else { 0 };
        }
    };
    let result = match cli.command {
        Command::Layouts => {
            list_layouts();
            Ok(())
        }
        Command::Solve(args) => run_solve(args),
        Command::Cartpole(args) => crate::cartpole_cmd::run(args),
        Command::Learn(args) => crate::learn_cmd::run(args),
        Command::BallInCup(args) => crate::ball_in_cup_cmd::run(args),
        Command::Catch(args) => crate::catch_cmd::run(args),
        Command::Demos(args) => crate::demos_cmd::run(args),
        Command::Irl(args) => crate::irl_cmd::run(args),
        Command::Exercise(args) => crate::exercise_cmd::run(args),
        Command::Puzzle(args) => crate::puzzle_cmd::run(args),
    };
    match result {
        Ok(()) => 0,
        Err(Failure(message)) => {
            eprintln!("rl-lab: error: {message}");
            1
        }
    }
}

fn list_layouts() {
    for p in presets::PRESETS {
        let g = p.layout();
        let prm = g.params();
        println!(
            "{:<28} {:>2} × {:<2}  γ = {:<4} noise {} ({}), R = {}, {} convention — {}",
            p.id,
            g.rows(),
            g.cols(),
            prm.discount,
            prm.noise,
            prm.noise_model.name(),
            prm.living_reward,
            prm.convention.name(),
            g.name()
        );
    }
}

/// Loads the layout the arguments name and applies their overrides.
pub fn load_layout(args: &LayoutArgs) -> Result<Gridworld, Failure> {
    let grid = match (&args.file, &args.preset) {
        (_, Some(id)) => match presets::find(id) {
            Some(p) => p.layout(),
            None => {
                let names: Vec<&str> = presets::PRESETS.iter().map(|p| p.id).collect();
                return Err(Failure(format!(
                    "no preset `{id}`; the presets are: {}",
                    names.join(", ")
                )));
            }
        },
        (Some(path), None) => {
            let shown = path.display();
            let text = std::fs::read_to_string(path).map_err(|e| Failure(format!("cannot read {shown}: {e}")))?;
            if path.extension().is_some_and(|e| e.eq_ignore_ascii_case("json")) {
                layout::from_json(&text).map_err(|e| Failure(format!("{shown}: {e}")))?
            } else {
                layout::parse(&text).map_err(|e| Failure(format!("{shown}: {e}")))?
            }
        }
        (None, None) => return Err(Failure("give a layout FILE or --preset NAME".into())),
    };
    let mut params = *grid.params();
    if let Some(g) = args.gamma {
        params.discount = g;
    }
    if let Some(n) = args.noise {
        params.noise = n;
    }
    if let Some(m) = args.noise_model {
        params.noise_model = match m {
            NoiseArg::Perpendicular => NoiseModel::Perpendicular,
            NoiseArg::Stay => NoiseModel::Stay,
            NoiseArg::Adjacent => NoiseModel::Adjacent,
        };
    }
    if let Some(r) = args.living_reward {
        params.living_reward = r;
    }
    if let Some(c) = args.convention {
        params.convention = match c {
            ConventionArg::State => RewardConvention::State,
            ConventionArg::Transition => RewardConvention::Transition,
        };
    }
    grid.with_params(params)
        .map_err(|e: GridError| Failure(format!("bad parameter: {e}")))
}

fn run_solve(args: SolveArgs) -> Result<(), Failure> {
    let grid = load_layout(&args.layout)?;
    if !(args.tolerance > 0.0 && args.tolerance.is_finite()) {
        return Err(Failure(format!(
            "--tolerance must be a positive number, got {}",
            args.tolerance
        )));
    }
    let model = grid.model();
    let stopping = Stopping {
        tolerance: args.tolerance,
        max_sweeps: args.max_sweeps,
    };
    let mode = if args.in_place {
        SweepMode::InPlace
    } else {
        SweepMode::Synchronous
    };
    let solution: Solution = match (args.policy, args.sweeps, args.algorithm) {
        (PolicyArg::Random, Some(k), _) => solve::evaluate_iterative(
            &model,
            &Policy::UniformRandom,
            vec![0.0; grid.cells().len()],
            &Stopping {
                tolerance: 0.0,
                max_sweeps: k,
            },
        )?,
        (PolicyArg::Random, None, _) => match solve::evaluate_exact(&model, &Policy::UniformRandom) {
            Ok(utility) => Solution {
                utility,
                sweeps: 0,
                residual: 0.0,
                convergence: solve::Convergence::Converged,
            },
            Err(_) => {
                solve::evaluate_iterative(&model, &Policy::UniformRandom, vec![0.0; grid.cells().len()], &stopping)?
            }
        },
        (PolicyArg::Optimal, Some(k), _) => value_iteration::sweeps(&model, k),
        (PolicyArg::Optimal, None, Algorithm::ValueIteration) => value_iteration::solve(&model, mode, &stopping),
        (PolicyArg::Optimal, None, Algorithm::PolicyIteration) => policy_iteration::solve(&model, &stopping)?,
    };
    if args.sweeps.is_none() && !solution.converged() {
        // Still print what we have, but say so on stderr.
        eprintln!("rl-lab: warning: {}", solution.clone().into_result().unwrap_err());
    }
    let report = GridReport::new(&grid, &model, &solution);
    match args.format {
        Format::Json => println!("{}", report.to_json()),
        Format::Csv => print!("{}", report.to_csv()),
        Format::Latex => print!("{}", report.to_latex(&grid, args.decimals)),
        Format::Table => {
            let p = grid.params();
            let what = match (args.policy, args.algorithm) {
                (PolicyArg::Random, _) => "evaluation of the uniform random policy",
                (_, Algorithm::ValueIteration) => "value iteration",
                (_, Algorithm::PolicyIteration) => "policy iteration",
            };
            println!(
                "{} — {what}; γ = {}, noise {} ({}), living reward {}, {} convention",
                grid.name(),
                p.discount,
                p.noise,
                p.noise_model.name(),
                p.living_reward,
                p.convention.name()
            );
            let unit = if args.algorithm == Algorithm::PolicyIteration && args.policy == PolicyArg::Optimal {
                "rounds"
            } else {
                "sweeps"
            };
            let exact = solution.sweeps == 0 && solution.converged() && args.sweeps.is_none();
            let status = if exact {
                "solved exactly by a linear solve; after"
            } else if args.sweeps.is_some() {
                "stopped after"
            } else if solution.converged() {
                "converged after"
            } else {
                "did NOT converge in"
            };
            println!(
                "{status} {} {unit} (max |ΔU| = {:.3e})\n",
                solution.sweeps, solution.residual
            );
            print!("{}", report.to_table(&grid, args.decimals));
        }
    }
    Ok(())
}
