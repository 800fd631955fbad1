//! `rl-lab learn`: run a learner headless on a gridworld and print what it
//! learned.
//!
//! `--format json` prints the grid fields of `rl-lab solve --format json`
//! (`rows, cols, utilities, policy, q_values`) with the learned values, plus
//! `returns` (one per episode, in order), `learner`, `episodes`, `steps`,
//! `seed` and `last_change`: the largest change an update made in the last
//! episode (ADP: the residual of its last value-iteration solve). A learner
//! does not sweep or converge as a solver does, so `solve`'s `sweeps`,
//! `residual` and `converged` are not printed. TD
//! learns U only; its `q_values` and `policy` are the one-step look-ahead
//! through the layout's true model. Every random draw comes from `--seed`:
//! the same arguments print the same output.
//!
//! `--learner dqn` trains a deep Q-network ([`rl_lab::deep::Dqn`], its
//! gridworld defaults with the layout's γ) on `--features one-hot` (one
//! input per cell) or `coordinates` ((row, column) scaled to [−1, 1]), and
//! prints the same fields with Q(s, ·) read from the network for every open
//! cell; `returns` are Σ γ^t r_t (the last step's r including γ U(t)), as
//! for the tabular learners, and `residual` is the largest |TD error| of the
//! last minibatch. `--alpha` sets Adam's step size; ε decays over
//! environment steps by the DQN defaults. `--save-q FILE` writes the learned
//! Q in the `rl-lab-q-table` JSON format (every learner), `--save-network
//! FILE` the DQN's network.

use crate::cli::{load_layout, Failure, LayoutArgs};
use clap::ValueEnum;
use rl_lab::deep::{Dqn, DqnConfig, Environment, Features, GridTask};
use rl_lab::learn::{
    optimal_policy, schedule, Agent, Config, EpsilonSchedule, Exploration, ExplorationFunction, FixedPolicy,
    LearningRate, Method, QTable, Start, TraceKind, Traces, DEFAULT_STEP_CAP,
};
use rl_lab::report::GridReport;
use serde::Serialize;
use std::path::PathBuf;

/// Most episodes one run may ask for.
const MAX_EPISODES: usize = 10_000_000;
/// Default Dyna-Q planning updates per real step.
const DEFAULT_PLANNING: usize = 5;

#[derive(ValueEnum, Clone, Copy, Debug, PartialEq)]
enum LearnerArg {
    /// Passive TD(0) (TD(λ) with --lambda) for the --policy.
    Td,
    QLearning,
    Sarsa,
    /// Model-based ADP: active, or passive with --policy.
    Adp,
    DynaQ,
    /// A deep Q-network with experience replay (see --features).
    Dqn,
}

#[derive(ValueEnum, Clone, Copy, Debug, PartialEq)]
enum FeaturesArg {
    /// One input per cell.
    OneHot,
    /// (row, column) scaled to [−1, 1].
    Coordinates,
}

#[derive(ValueEnum, Clone, Copy, Debug, PartialEq)]
enum PolicyArg {
    /// Value iteration's optimal policy of the layout.
    Optimal,
    /// The uniform random policy.
    Random,
}

#[derive(ValueEnum, Clone, Copy, Debug, PartialEq)]
enum TraceArg {
    Accumulating,
    Replacing,
}

#[derive(ValueEnum, Clone, Copy, Debug, PartialEq)]
enum LearnFormat {
    Table,
    Json,
}

#[derive(clap::Args)]
#[command(override_usage = "rl-lab learn [OPTIONS] --learner LEARNER <FILE | --preset NAME>")]
pub struct LearnArgs {
    #[command(flatten)]
    layout: LayoutArgs,
    #[arg(long, value_enum)]
    learner: LearnerArg,
    #[arg(long, default_value_t = 1000)]
    episodes: usize,
    #[arg(long, default_value_t = 0)]
    seed: u64,
    /// Learning rate: a number in (0, 1], `1/N`, or `C/(D+N)` such as AIMA's `60/(59+N)` [default: 0.1]
    /// (dqn: Adam's step size, a number [default: 0.001]).
    #[arg(long)]
    alpha: Option<String>,
    /// ε-greedy exploration: a number in [0, 1], or START..END decaying
    /// linearly over --decay-episodes [default: 1..0.05] (not for dqn).
    #[arg(long)]
    epsilon: Option<String>,
    /// dqn: the network's input features [default: one-hot].
    #[arg(long, value_enum)]
    features: Option<FeaturesArg>,
    /// Write the learned Q per cell to FILE (rl-lab-q-table JSON).
    #[arg(long)]
    save_q: Option<PathBuf>,
    /// dqn: write the trained network to FILE (rl-lab-network JSON).
    #[arg(long)]
    save_network: Option<PathBuf>,
    /// Episodes over which ε decays (default: half of --episodes).
    #[arg(long)]
    decay_episodes: Option<usize>,
    /// Act by the exploration function f(u, n) = R⁺ if n < N_e else u
    /// instead of ε-greedy: R⁺ (default 2).
    #[arg(long, allow_negative_numbers = true)]
    r_plus: Option<f64>,
    /// N_e of the exploration function (default 5).
    #[arg(long)]
    n_e: Option<u64>,
    /// Eligibility traces with this λ (td, q-learning, sarsa).
    #[arg(long, allow_negative_numbers = true)]
    lambda: Option<f64>,
    /// The kind of eligibility traces with --lambda [default: accumulating].
    #[arg(long, value_enum)]
    traces: Option<TraceArg>,
    /// dyna-q: planning updates per real step [default: 5].
    #[arg(long)]
    planning: Option<usize>,
    /// The fixed policy of td (default optimal), or of a passive adp.
    #[arg(long, value_enum)]
    policy: Option<PolicyArg>,
    /// Start every episode in a random open cell instead of the start cell.
    #[arg(long)]
    random_start: bool,
    /// Steps after which an episode ends without reaching a terminal.
    #[arg(long, default_value_t = DEFAULT_STEP_CAP)]
    step_cap: usize,
    /// U or Q before learning.
    #[arg(long, allow_negative_numbers = true, default_value_t = 0.0)]
    initial: f64,
    #[arg(long, value_enum, default_value = "table")]
    format: LearnFormat,
    /// Decimal places in the table.
    #[arg(long, default_value_t = 3)]
    decimals: usize,
}

#[derive(Serialize)]
struct LearnJson<'a> {
    #[serde(flatten)]
    report: LearnedGrid<'a>,
    last_change: f64,
    /// Stopped by Ctrl-C before all episodes ran.
    interrupted: bool,
    returns: &'a [f64],
    learner: &'static str,
    episodes: usize,
    steps: u64,
    seed: u64,
}

/// Episodes a tabular learner runs between progress updates (and checks
/// for Ctrl-C): a few milliseconds on the presets.
const PROGRESS_CHUNK: usize = 1000;

/// The grid fields of a report (not a solver's sweeps and convergence).
#[derive(Serialize)]
struct LearnedGrid<'a> {
    rows: usize,
    cols: usize,
    utilities: &'a [Vec<Option<f64>>],
    policy: &'a [Vec<Option<rl_lab::gridworld::Action>>],
    q_values: &'a [Vec<Option<rl_lab::report::CellQ>>],
}

impl<'a> From<&'a GridReport> for LearnedGrid<'a> {
    fn from(r: &'a GridReport) -> Self {
        LearnedGrid {
            rows: r.rows,
            cols: r.cols,
            utilities: &r.utilities,
            policy: &r.policy,
            q_values: &r.q_values,
        }
    }
}

/// Refuses a flag the chosen learner would ignore, so that every
/// combination is either run as asked or refused with a reason.
fn refuse_ignored_flags(args: &LearnArgs) -> Result<(), Failure> {
    let learner = args
        .learner
        .to_possible_value()
        .map(|v| v.get_name().to_string())
        .unwrap_or_default();
    let passive = args.learner == LearnerArg::Td || (args.learner == LearnerArg::Adp && args.policy.is_some());
    let exploring = [
        ("--epsilon", args.epsilon.is_some()),
        ("--decay-episodes", args.decay_episodes.is_some()),
        ("--r-plus", args.r_plus.is_some()),
        ("--n-e", args.n_e.is_some()),
    ];
    let refusals = [
        (
            "--policy",
            args.policy.is_some() && !matches!(args.learner, LearnerArg::Td | LearnerArg::Adp),
            "is the fixed policy of td and of a passive adp",
        ),
        (
            "--planning",
            args.planning.is_some() && args.learner != LearnerArg::DynaQ,
            "is for --learner dyna-q",
        ),
        (
            "--traces",
            args.traces.is_some() && args.lambda.is_none(),
            "goes with --lambda",
        ),
    ];
    for (flag, refused, why) in refusals {
        if refused {
            return Err(Failure(format!("{flag} {why}, not for --learner {learner}")));
        }
    }
    if passive {
        if let Some((flag, _)) = exploring.iter().find(|(_, given)| *given) {
            return Err(Failure(format!(
                "{flag}: --learner {learner} follows its fixed policy and does not explore"
            )));
        }
    }
    if args.epsilon.is_some() && (args.r_plus.is_some() || args.n_e.is_some()) {
        return Err(Failure(
            "--epsilon and --r-plus/--n-e are two exploration rules: give one of them".into(),
        ));
    }
    if args.episodes == 0 {
        return Err(Failure(
            "--episodes must be at least 1: a run of 0 episodes learns nothing".into(),
        ));
    }
    Ok(())
}

pub fn run(args: LearnArgs) -> Result<(), Failure> {
    let grid = load_layout(&args.layout)?;
    if args.episodes > MAX_EPISODES {
        return Err(Failure(format!(
            "--episodes {} is too many: at most {MAX_EPISODES} per run",
            args.episodes
        )));
    }
    if args.learner == LearnerArg::Dqn {
        return run_dqn(&grid, &args);
    }
    if args.features.is_some() || args.save_network.is_some() {
        return Err(Failure("--features and --save-network are for --learner dqn".into()));
    }
    refuse_ignored_flags(&args)?;
    let fixed = |p: PolicyArg| match p {
        PolicyArg::Optimal => optimal_policy(&grid),
        PolicyArg::Random => FixedPolicy::UniformRandom,
    };
    let method = match args.learner {
        LearnerArg::Td => Method::Td {
            policy: fixed(args.policy.unwrap_or(PolicyArg::Optimal)),
        },
        LearnerArg::QLearning => Method::QLearning,
        LearnerArg::Sarsa => Method::Sarsa,
        LearnerArg::DynaQ => Method::DynaQ {
            planning_steps: args.planning.unwrap_or(DEFAULT_PLANNING),
        },
        LearnerArg::Adp => Method::Adp {
            policy: args.policy.map(fixed),
        },
        LearnerArg::Dqn => unreachable!("handled by run_dqn above"),
    };
    let mut config = Config::new(method);
    config.learning_rate =
        LearningRate::parse(args.alpha.as_deref().unwrap_or("0.1")).map_err(|e| Failure(format!("--alpha: {e}")))?;
    config.exploration = if args.r_plus.is_some() || args.n_e.is_some() {
        let d = schedule::DEFAULT_EXPLORATION_FUNCTION;
        Exploration::Function(ExplorationFunction {
            r_plus: args.r_plus.unwrap_or(d.r_plus),
            n_e: args.n_e.unwrap_or(d.n_e),
        })
    } else {
        let decay = args.decay_episodes.unwrap_or((args.episodes / 2).max(1));
        Exploration::EpsilonGreedy(
            EpsilonSchedule::parse(args.epsilon.as_deref().unwrap_or("1..0.05"), decay)
                .map_err(|e| Failure(format!("--epsilon: {e}")))?,
        )
    };
    config.traces = args.lambda.map(|lambda| Traces {
        lambda,
        kind: match args.traces.unwrap_or(TraceArg::Accumulating) {
            TraceArg::Accumulating => TraceKind::Accumulating,
            TraceArg::Replacing => TraceKind::Replacing,
        },
    });
    config.start = if args.random_start {
        Start::RandomOpen
    } else {
        Start::Layout
    };
    config.step_cap = args.step_cap;
    config.initial_value = args.initial;
    config.seed = args.seed;
    let describe_rate = config.learning_rate.describe();
    let describe_exploration = match config.exploration {
        Exploration::EpsilonGreedy(e) if e.start == e.end => format!("ε = {}", e.end),
        Exploration::EpsilonGreedy(e) => format!("ε from {} to {} over {} episodes", e.start, e.end, e.episodes),
        Exploration::Function(f) => format!("f(u, n) with R⁺ = {}, N_e = {}", f.r_plus, f.n_e),
    };
    let name = config.method.name();
    let policy_name = |p: Option<PolicyArg>| match p {
        Some(PolicyArg::Random) => "the random policy",
        _ => "the optimal policy",
    };
    let mut settings = match args.learner {
        LearnerArg::Td => format!("{describe_rate}; following {}", policy_name(args.policy)),
        LearnerArg::Adp if args.policy.is_some() => format!("passive, following {}", policy_name(args.policy)),
        LearnerArg::Adp => describe_exploration,
        LearnerArg::DynaQ => format!(
            "{describe_rate}, {describe_exploration}, {} planning updates per step",
            args.planning.unwrap_or(DEFAULT_PLANNING)
        ),
        LearnerArg::QLearning | LearnerArg::Sarsa => format!("{describe_rate}, {describe_exploration}"),
        LearnerArg::Dqn => String::new(),
    };
    if let Some(t) = &config.traces {
        settings.push_str(&format!(", λ = {} ({} traces)", t.lambda, t.kind.name()));
    }

    let mut agent = Agent::new(&grid, config)?;
    crate::progress::catch_interrupt();
    let mut progress = crate::progress::Progress::new(&format!("learn {name}"), args.episodes);
    while agent.episodes() < args.episodes && !crate::progress::interrupted() {
        agent.run_episodes(PROGRESS_CHUNK.min(args.episodes - agent.episodes()));
        progress.update(agent.episodes(), "");
    }
    progress.finish();
    if let Some(path) = &args.save_q {
        write_file(path, &QTable::from_agent(&agent).to_json())?;
    }
    let report = agent.report();
    match args.format {
        LearnFormat::Json => {
            let json = LearnJson {
                report: (&report).into(),
                last_change: report.residual,
                interrupted: crate::progress::interrupted(),
                returns: agent.returns(),
                learner: name,
                episodes: agent.episodes(),
                steps: agent.steps(),
                seed: args.seed,
            };
            let text = serde_json::to_string(&json).map_err(|e| Failure(format!("cannot write JSON: {e}")))?;
            println!("{text}");
        }
        LearnFormat::Table => {
            let p = grid.params();
            println!(
                "{} — {name}, {} episodes from seed {}; γ = {}, noise {} ({}), living reward {}, {} convention",
                grid.name(),
                agent.episodes(),
                args.seed,
                p.discount,
                p.noise,
                p.noise_model.name(),
                p.living_reward,
                p.convention.name()
            );
            let returns = agent.returns();
            let tail = &returns[returns.len() - (returns.len() / 10).max(1).min(returns.len())..];
            let mean = if tail.is_empty() {
                0.0
            } else {
                tail.iter().sum::<f64>() / tail.len() as f64
            };
            println!(
                "{settings}; {} steps; mean return of the last {} episodes {:.3}\n",
                agent.steps(),
                tail.len(),
                mean
            );
            print!("{}", report.to_table(&grid, args.decimals, crate::cli::coords()));
        }
    }
    Ok(())
}

fn write_file(path: &PathBuf, text: &str) -> Result<(), Failure> {
    std::fs::write(path, text).map_err(|e| Failure(format!("cannot write {}: {e}", path.display())))
}

/// `--learner dqn`: a deep Q-network on the layout.
fn run_dqn(grid: &rl_lab::gridworld::Gridworld, args: &LearnArgs) -> Result<(), Failure> {
    let unused = [
        ("--epsilon", args.epsilon.is_some()),
        ("--decay-episodes", args.decay_episodes.is_some()),
        ("--r-plus", args.r_plus.is_some()),
        ("--n-e", args.n_e.is_some()),
        ("--lambda", args.lambda.is_some()),
        ("--traces", args.traces.is_some()),
        ("--planning", args.planning.is_some()),
        ("--policy", args.policy.is_some()),
    ];
    if let Some((flag, _)) = unused.iter().find(|(_, given)| *given) {
        return Err(Failure(format!(
            "{flag} is not used by --learner dqn (it explores ε-greedily with ε from 1 to 0.1 over its first 5000 steps)"
        )));
    }
    if args.step_cap == 0 {
        return Err(Failure("--step-cap must be at least 1".into()));
    }
    let features = match args.features.unwrap_or(FeaturesArg::OneHot) {
        FeaturesArg::OneHot => Features::OneHot,
        FeaturesArg::Coordinates => Features::Coordinates,
    };
    let start = if args.random_start {
        Start::RandomOpen
    } else {
        Start::Layout
    };
    let task = GridTask::new(grid, features, start, args.step_cap);
    let mut config = DqnConfig {
        seed: args.seed,
        ..DqnConfig::gridworld(task.discount())
    };
    if let Some(alpha) = &args.alpha {
        config.learning_rate = alpha.parse::<f64>().map_err(|_| {
            Failure(format!(
                "--alpha: `{alpha}` is not a number (dqn takes Adam's step size, e.g. 0.001)"
            ))
        })?;
    }
    let mut dqn = Dqn::new(task, config)?;
    crate::progress::catch_interrupt();
    let mut progress = crate::progress::Progress::new("learn dqn", args.episodes);
    while dqn.episodes().len() < args.episodes && !crate::progress::interrupted() {
        dqn.train_episodes(10.min(args.episodes - dqn.episodes().len()));
        progress.update(dqn.episodes().len(), "");
    }
    progress.finish();
    let q = dqn.env().q_table(|obs| dqn.q_values(obs));
    let residual = dqn
        .last_batch()
        .map_or(0.0, |b| b.td_errors.iter().fold(0.0, |m: f64, d| m.max(d.abs())));
    let report = dqn.env().report(&q, dqn.episodes().len(), residual);
    if let Some(path) = &args.save_q {
        write_file(path, &QTable::from_cells(grid.rows(), grid.cols(), &q).to_json())?;
    }
    if let Some(path) = &args.save_network {
        write_file(path, &dqn.network().to_json())?;
    }
    match args.format {
        LearnFormat::Json => {
            let json = LearnJson {
                report: (&report).into(),
                last_change: report.residual,
                interrupted: crate::progress::interrupted(),
                returns: dqn.discounted_returns(),
                learner: "dqn",
                episodes: dqn.episodes().len(),
                steps: dqn.steps(),
                seed: args.seed,
            };
            let text = serde_json::to_string(&json).map_err(|e| Failure(format!("cannot write JSON: {e}")))?;
            println!("{text}");
        }
        LearnFormat::Table => {
            let p = grid.params();
            let c = dqn.config();
            println!(
                "{} — dqn ({} features, {} inputs, hidden {:?}), {} episodes from seed {}; γ = {}, noise {} ({}), living reward {}, {} convention",
                grid.name(),
                features.name(),
                dqn.env().observation_size(),
                c.network.hidden,
                dqn.episodes().len(),
                args.seed,
                p.discount,
                p.noise,
                p.noise_model.name(),
                p.living_reward,
                p.convention.name()
            );
            let returns = dqn.discounted_returns();
            let tail = &returns[returns.len() - (returns.len() / 10).max(1).min(returns.len())..];
            let mean = if tail.is_empty() {
                0.0
            } else {
                tail.iter().sum::<f64>() / tail.len() as f64
            };
            println!(
                "{} steps, {} gradient steps, {} target syncs; mean return of the last {} episodes {:.3}\n",
                dqn.steps(),
                dqn.gradient_steps(),
                dqn.target_syncs().len(),
                tail.len(),
                mean
            );
            print!("{}", report.to_table(grid, args.decimals, crate::cli::coords()));
        }
    }
    Ok(())
}
