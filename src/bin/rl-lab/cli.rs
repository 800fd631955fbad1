//! Argument parsing and the subcommands.

use clap::{Parser, Subcommand, ValueEnum};
use rl_lab::gridworld::coords::CoordStyle;
use rl_lab::gridworld::{layout, presets, GridError, Gridworld, NoiseModel, RewardConvention};
use rl_lab::report::GridReport;
use rl_lab::solve::{self, policy_iteration, value_iteration, Policy, Solution, Stopping, SweepMode};
use std::path::PathBuf;

#[derive(Parser)]
#[command(
    name = "rl-lab",
    version,
    about = "RL Lab on the command line: solve gridworld MDPs, learn from experience, simulate the cart-pole",
    disable_help_subcommand = true,
    after_help = "Help topics: rl-lab help layout | conventions | coords | defaults | exit.\n\nExit status: 0 done; 1 an error (one line on stderr, nothing printed); 2 a usage error; \
3 printed, but a solve did not converge (stopped at its sweep cap or diverging: said on stderr, and \
\"converged\": false in JSON); 130 a training run stopped by Ctrl-C (what it had learned is printed, \
\"interrupted\": true)."
)]
struct Cli {
    #[command(subcommand)]
    command: Command,
    /// How cells are written in what is printed and read in --cell, --cells, --start,
    /// --starts: notes = (column,row) from the bottom left, 1-based, as in the lecture notes
    /// (U(1,1) is the bottom-left cell); zero = the same 0-based; rowcol = (row,column) from
    /// the top left, 1-based. JSON always has 0-based "row"/"col" from the top as well.
    #[arg(long, global = true, value_enum, default_value = "notes")]
    coords: CoordsArg,
}

#[derive(ValueEnum, Clone, Copy, Debug, PartialEq)]
enum CoordsArg {
    Notes,
    Zero,
    Rowcol,
}

static COORDS: std::sync::OnceLock<CoordStyle> = std::sync::OnceLock::new();
static NOT_CONVERGED: std::sync::atomic::AtomicBool = std::sync::atomic::AtomicBool::new(false);

/// The exit status of a run that printed values which did not converge.
pub const EXIT_NOT_CONVERGED: i32 = 3;

/// Marks this run's result as not converged (the exit status becomes 3).
pub fn mark_not_converged() {
    NOT_CONVERGED.store(true, std::sync::atomic::Ordering::SeqCst);
}

/// The cell notation of this run (`--coords`; the notes' by default).
pub fn coords() -> CoordStyle {
    COORDS.get().copied().unwrap_or(CoordStyle::AimaXy)
}

/// Reads a cell written in this run's notation (`--coords`), e.g. "(3,3)"
/// or "3,3" in the notes' (column,row) from the bottom left; `flag` names
/// the option in the message.
pub fn parse_cell(grid: &Gridworld, flag: &str, text: &str) -> Result<(usize, usize), Failure> {
    coords()
        .parse_cell(grid, text)
        .map_err(|e| Failure(format!("{flag}: {e}")))
}

/// A cell as this run writes it: "(3,3)".
pub fn cell_label(grid: &Gridworld, row: usize, col: usize) -> String {
    coords().format(grid, row, col)
}

#[derive(Subcommand)]
enum Command {
    /// Explain a topic (layout, conventions, coords, defaults, exit) or a subcommand.
    Help {
        /// A topic or a subcommand; none lists both.
        topic: Option<String>,
    },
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
    /// A layout file (text format, or JSON if it ends in .json): `rl-lab help layout`.
    #[arg(conflicts_with = "preset", required_unless_present = "preset", value_name = "FILE")]
    pub file: Option<PathBuf>,
    /// A preset layout by name instead of a FILE (`rl-lab layouts` lists them).
    #[arg(long, value_name = "NAME")]
    pub preset: Option<String>,
    /// Discount γ in [0, 1] [default: the layout's; `rl-lab help defaults`].
    #[arg(long, allow_negative_numbers = true)]
    pub gamma: Option<f64>,
    /// Noise n in [0, 1] [default: the layout's].
    #[arg(long, allow_negative_numbers = true)]
    pub noise: Option<f64>,
    /// How the noise moves the agent (`rl-lab help conventions`) [default: the layout's].
    #[arg(long, value_enum)]
    pub noise_model: Option<NoiseArg>,
    /// R(s) of open cells without their own reward [default: the layout's].
    #[arg(long, allow_negative_numbers = true)]
    pub living_reward: Option<f64>,
    /// Where rewards are paid: R(s) in the state, or r on entering s' (`rl-lab help conventions`)
    /// [default: the layout's].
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
#[command(override_usage = "rl-lab solve [OPTIONS] <FILE | --preset NAME>")]
struct SolveArgs {
    #[command(flatten)]
    layout: LayoutArgs,
    /// value-iteration (the default) or policy-iteration; not with `--policy random`.
    #[arg(long, value_enum)]
    algorithm: Option<Algorithm>,
    /// Stop after exactly K sweeps from U = 0 (value iteration, or the random
    /// policy's evaluation), or after K rounds of policy iteration.
    #[arg(long, allow_negative_numbers = true)]
    sweeps: Option<i64>,
    /// ε of the stopping rule ‖U_{k+1} − U_k‖ < ε(1 − γ)/γ [default: 1e-6].
    #[arg(long, allow_negative_numbers = true)]
    tolerance: Option<f64>,
    /// The cap on sweeps (or rounds) when running to convergence [default: 100000].
    #[arg(long, allow_negative_numbers = true)]
    max_sweeps: Option<i64>,
    /// `random` evaluates the uniform random policy instead of optimising.
    #[arg(long, value_enum, default_value = "optimal")]
    policy: PolicyArg,
    /// In-place (Gauss–Seidel) sweeps: value iteration, or the random policy's
    /// iterative evaluation (policy iteration evaluates exactly).
    #[arg(long)]
    in_place: bool,
    #[arg(long, value_enum, default_value = "table")]
    format: Format,
    /// Decimal places in the table and LaTeX formats.
    #[arg(long, default_value_t = 3)]
    decimals: usize,
}

/// How long a solve runs.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Length {
    /// Until the stopping rule holds (or the cap).
    ToConvergence(Stopping),
    /// Exactly this many sweeps (or rounds).
    Exactly(usize),
}

/// What `rl-lab solve` computes, resolved from its flags: every combination
/// of `--algorithm`, `--policy`, `--sweeps`, `--in-place`, `--tolerance` and
/// `--max-sweeps` maps to one of these or is refused by [`SolveMethod::from_args`].
#[derive(Debug, Clone, Copy, PartialEq)]
enum SolveMethod {
    /// Value iteration's sweeps in `mode`.
    ValueIteration { mode: SweepMode, length: Length },
    /// Policy iteration: exact evaluation, then improvement, in rounds.
    PolicyIteration { length: Length },
    /// The uniform random policy's evaluation: by one linear solve
    /// (`sweeps: None`), or by sweeps in `mode`.
    RandomPolicy { mode: SweepMode, length: Option<Length> },
}

impl SolveMethod {
    fn from_args(args: &SolveArgs) -> Result<SolveMethod, Failure> {
        let count = |flag: &str, v: i64| -> Result<usize, Failure> {
            usize::try_from(v).map_err(|_| Failure(format!("{flag} must be a whole number ≥ 0, got {v}")))
        };
        let tolerance = args.tolerance.unwrap_or(solve::DEFAULT_TOLERANCE);
        if !(tolerance > 0.0 && tolerance.is_finite()) {
            return Err(Failure(format!(
                "--tolerance must be a positive number, got {tolerance}"
            )));
        }
        let max_sweeps = match args.max_sweeps {
            Some(v) => {
                let n = count("--max-sweeps", v)?;
                if n == 0 {
                    return Err(Failure("--max-sweeps must be at least 1".into()));
                }
                n
            }
            None => solve::DEFAULT_MAX_SWEEPS,
        };
        let length = match args.sweeps {
            Some(k) => {
                if args.tolerance.is_some() || args.max_sweeps.is_some() {
                    return Err(Failure(
                        "--sweeps K runs exactly K sweeps (or rounds): it takes no --tolerance or --max-sweeps".into(),
                    ));
                }
                Length::Exactly(count("--sweeps", k)?)
            }
            None => Length::ToConvergence(Stopping { tolerance, max_sweeps }),
        };
        let mode = if args.in_place {
            SweepMode::InPlace
        } else {
            SweepMode::Synchronous
        };
        match (args.policy, args.algorithm) {
            (PolicyArg::Random, Some(a)) => Err(Failure(format!(
                "--policy random evaluates a fixed policy; --algorithm {} optimises one: give one of them",
                match a {
                    Algorithm::ValueIteration => "value-iteration",
                    Algorithm::PolicyIteration => "policy-iteration",
                }
            ))),
            (PolicyArg::Random, None) => Ok(SolveMethod::RandomPolicy {
                mode,
                length: match length {
                    // No flag about sweeps: the exact linear solve.
                    Length::ToConvergence(_)
                        if !args.in_place && args.tolerance.is_none() && args.max_sweeps.is_none() =>
                    {
                        None
                    }
                    other => Some(other),
                },
            }),
            (PolicyArg::Optimal, Some(Algorithm::PolicyIteration)) => {
                if args.in_place {
                    return Err(Failure(
                        "--in-place is for sweeps; policy iteration evaluates each policy exactly (use value iteration, or --policy random)".into(),
                    ));
                }
                Ok(SolveMethod::PolicyIteration { length })
            }
            (PolicyArg::Optimal, _) => Ok(SolveMethod::ValueIteration { mode, length }),
        }
    }

    /// The heading's name of what was computed.
    fn describe(&self) -> String {
        let mode_name = |m: SweepMode| match m {
            SweepMode::Synchronous => "synchronous sweeps",
            SweepMode::InPlace => "in-place sweeps",
        };
        match self {
            SolveMethod::ValueIteration { mode, .. } => format!("value iteration ({})", mode_name(*mode)),
            SolveMethod::PolicyIteration { .. } => "policy iteration (exact evaluation)".into(),
            SolveMethod::RandomPolicy { length: None, .. } => {
                "evaluation of the uniform random policy (linear solve)".into()
            }
            SolveMethod::RandomPolicy { mode, .. } => {
                format!("evaluation of the uniform random policy ({})", mode_name(*mode))
            }
        }
    }

    /// The JSON's `algorithm` and `sweep_mode`.
    fn json_names(&self) -> (&'static str, &'static str) {
        let mode_name = |m: SweepMode| match m {
            SweepMode::Synchronous => "synchronous",
            SweepMode::InPlace => "in-place",
        };
        match self {
            SolveMethod::ValueIteration { mode, .. } => ("value-iteration", mode_name(*mode)),
            SolveMethod::PolicyIteration { .. } => ("policy-iteration", "exact"),
            SolveMethod::RandomPolicy { length: None, .. } => ("random-policy-evaluation", "exact"),
            SolveMethod::RandomPolicy { mode, .. } => ("random-policy-evaluation", mode_name(*mode)),
        }
    }

    /// "sweep" or "round", for one of them.
    fn unit(&self) -> &'static str {
        match self {
            SolveMethod::PolicyIteration { .. } => "round",
            _ => "sweep",
        }
    }

    /// Runs the method; returns its solution and the method that made it
    /// (the random policy's linear solve falls back to sweeps where the
    /// policy is improper).
    fn run(&self, model: &rl_lab::gridworld::GridModel) -> Result<(Solution, SolveMethod), Failure> {
        let random = Policy::UniformRandom;
        let solution = match *self {
            SolveMethod::ValueIteration { mode, length } => match length {
                Length::Exactly(k) => value_iteration::sweeps_with(model, mode, None, k),
                Length::ToConvergence(stopping) => value_iteration::solve(model, mode, &stopping),
            },
            SolveMethod::PolicyIteration { length } => {
                let result = match length {
                    Length::Exactly(k) => policy_iteration::rounds(model, k, &Stopping::default()),
                    Length::ToConvergence(stopping) => policy_iteration::solve(model, &stopping),
                };
                match result {
                    Ok(solution) => solution,
                    // A policy whose evaluation does not converge (γ = 1 and
                    // a loop that never ends): the same exit status as value
                    // iteration's cap, with nothing to print.
                    Err(e @ (solve::SolveError::NotConverged { .. } | solve::SolveError::Diverging { .. })) => {
                        mark_not_converged();
                        return Err(Failure(format!("policy iteration: {e}")));
                    }
                    Err(e) => return Err(e.into()),
                }
            }
            SolveMethod::RandomPolicy { mode, length } => match length {
                Some(Length::Exactly(k)) => value_iteration::sweeps_with(model, mode, Some(&random), k),
                Some(Length::ToConvergence(stopping)) => {
                    value_iteration::solve_with(model, mode, Some(&random), &stopping)
                }
                None => match solve::evaluate_exact(model, &random) {
                    Ok(utility) => Solution {
                        utility,
                        sweeps: 0,
                        residual: 0.0,
                        convergence: solve::Convergence::Converged,
                    },
                    // An improper random policy (γ = 1 with a loop that never
                    // ends) has no linear solve: sweep instead, and say so.
                    Err(_) => {
                        let stopping = Stopping::default();
                        let used = SolveMethod::RandomPolicy {
                            mode: SweepMode::Synchronous,
                            length: Some(Length::ToConvergence(stopping)),
                        };
                        return Ok((
                            value_iteration::solve_with(model, SweepMode::Synchronous, Some(&random), &stopping),
                            used,
                        ));
                    }
                },
            },
        };
        Ok((solution, *self))
    }
}

/// "1 sweep", "2 sweeps": a count and its unit, singular or plural.
pub fn count_of(n: usize, unit: &str) -> String {
    if n == 1 {
        format!("{n} {unit}")
    } else {
        format!("{n} {unit}s")
    }
}

/// A failure to report: one line on stderr.
pub struct Failure(pub String);

impl<E: std::fmt::Display> From<E> for Failure {
    fn from(e: E) -> Self {
        Failure(e.to_string())
    }
}

pub fn main() -> i32 {
    // Negative numbers are values everywhere (`--living-reward -0.04`,
    // `--seed -1` gets a range error), never taken for a flag.
    fn negatives(cmd: clap::Command) -> clap::Command {
        cmd.allow_negative_numbers(true).mut_subcommands(negatives)
    }
    let parsed = negatives(<Cli as clap::CommandFactory>::command())
        .try_get_matches()
        .and_then(|m| <Cli as clap::FromArgMatches>::from_arg_matches(&m));
    let cli = match parsed {
        Ok(cli) => cli,
        Err(e) => {
            if let Some(message) = out_of_range(&e) {
                eprintln!("rl-lab: error: {message}");
                return 2;
            }
            let _ = e.print();
            return if e.use_stderr() { 2 } else { 0 };
        }
    };
    let _ = COORDS.set(match cli.coords {
        CoordsArg::Notes => CoordStyle::AimaXy,
        CoordsArg::Zero => CoordStyle::ZeroXy,
        CoordsArg::Rowcol => CoordStyle::RowCol,
    });
    let result = match cli.command {
        Command::Help { topic } => help(topic.as_deref()),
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
    let not_converged = NOT_CONVERGED.load(std::sync::atomic::Ordering::SeqCst);
    match result {
        Err(Failure(message)) if not_converged => {
            eprintln!("rl-lab: error: {message}");
            EXIT_NOT_CONVERGED
        }
        Ok(()) if NOT_CONVERGED.load(std::sync::atomic::Ordering::SeqCst) => EXIT_NOT_CONVERGED,
        Ok(()) => 0,
        Err(Failure(message)) => {
            eprintln!("rl-lab: error: {message}");
            1
        }
    }
}

/// A negative number where only a whole number ≥ 0 makes sense (`--seed
/// -1`, `--episodes -3`): said as a range error, not as clap's "invalid
/// digit".
fn out_of_range(e: &clap::Error) -> Option<String> {
    use clap::error::{ContextKind, ContextValue, ErrorKind};
    if e.kind() != ErrorKind::ValueValidation {
        return None;
    }
    let value = match e.get(ContextKind::InvalidValue)? {
        ContextValue::String(v) => v.clone(),
        _ => return None,
    };
    let arg = match e.get(ContextKind::InvalidArg)? {
        ContextValue::String(a) => a.split_whitespace().next().unwrap_or(a).to_string(),
        _ => return None,
    };
    let negative_whole = value.starts_with('-') && value[1..].chars().all(|c| c.is_ascii_digit()) && value.len() > 1;
    negative_whole.then(|| format!("{arg} must be a whole number ≥ 0, got {value}"))
}

/// `rl-lab help [TOPIC|SUBCOMMAND]`.
fn help(topic: Option<&str>) -> Result<(), Failure> {
    let mut cmd = <Cli as clap::CommandFactory>::command();
    match topic {
        None => {
            let _ = cmd.print_help();
            println!("\n{}", crate::topics::list());
            Ok(())
        }
        Some(name) => {
            if let Some(t) = crate::topics::find(name) {
                print!("{}", t.text);
                return Ok(());
            }
            match cmd.find_subcommand_mut(name) {
                Some(sub) => {
                    let _ = sub.print_long_help();
                    Ok(())
                }
                None => Err(Failure(format!(
                    "no help topic or subcommand `{name}`: the topics are {}",
                    crate::topics::TOPICS.map(|t| t.name).join(", ")
                ))),
            }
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
    let model = grid.model();
    let (solution, method) = SolveMethod::from_args(&args)?.run(&model)?;
    let exact = solution.sweeps == 0 && solution.converged() && method.json_names().1 == "exact";
    let fixed_count = matches!(
        method,
        SolveMethod::ValueIteration {
            length: Length::Exactly(_),
            ..
        } | SolveMethod::PolicyIteration {
            length: Length::Exactly(_)
        } | SolveMethod::RandomPolicy {
            length: Some(Length::Exactly(_)),
            ..
        }
    );
    if !fixed_count && !solution.converged() {
        // Still print what we have, but say so on stderr and in the exit status.
        if let Err(e) = solution.clone().into_result() {
            eprintln!("rl-lab: warning: {e}");
        }
        mark_not_converged();
    }
    let report = GridReport::new(&grid, &model, &solution);
    match args.format {
        Format::Json => {
            let mut v = serde_json::to_value(&report).map_err(|e| Failure(e.to_string()))?;
            let (algorithm, sweep_mode) = method.json_names();
            v["algorithm"] = algorithm.into();
            v["sweep_mode"] = sweep_mode.into();
            v["unit"] = method.unit().into();
            println!("{v}");
        }
        Format::Csv => print!("{}", report.to_csv(&grid, coords())),
        Format::Latex => print!("{}", report.to_latex(&grid, args.decimals)),
        Format::Table => {
            let p = grid.params();
            let name = if grid.name().trim().is_empty() {
                String::new()
            } else {
                format!("{} — ", grid.name())
            };
            println!(
                "{name}{}; γ = {}, noise {} ({}), living reward {}, {} convention",
                method.describe(),
                p.discount,
                p.noise,
                p.noise_model.name(),
                p.living_reward,
                p.convention.name()
            );
            let done = count_of(solution.sweeps, method.unit());
            let line = if exact {
                "solved exactly by a linear solve".to_string()
            } else if fixed_count && solution.converged() && method.unit() == "round" {
                format!("stopped after {done}: the policy is stable")
            } else {
                let residual = if method.unit() == "sweep" {
                    format!(" (max |ΔU| = {:.3e})", solution.residual)
                } else {
                    String::new()
                };
                let verb = if fixed_count {
                    "stopped after"
                } else if solution.converged() {
                    "converged after"
                } else {
                    "did NOT converge in"
                };
                format!("{verb} {done}{residual}")
            };
            println!("{line}\n");
            print!("{}", report.to_table(&grid, args.decimals, coords()));
        }
    }
    Ok(())
}
