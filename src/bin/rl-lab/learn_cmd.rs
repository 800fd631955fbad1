//! `rl-lab learn`: run a learner headless on a gridworld and print what it
//! learned.
//!
//! `--format json` prints the fields of `rl-lab solve --format json`
//! (`rows, cols, utilities, policy, q_values, sweeps, residual, converged`)
//! with the learned values, plus `returns` (one per episode, in order),
//! `learner`, `episodes`, `steps` and `seed`. Here `sweeps` is the number of
//! episodes, `residual` the largest change an update made in the last episode
//! (ADP: the residual of its last value-iteration solve), and `converged`
//! says that change was below 1e-6 (ADP: its last solve converged). TD
//! learns U only; its `q_values` and `policy` are the one-step look-ahead
//! through the layout's true model. Every random draw comes from `--seed`:
//! the same arguments print the same output.

use crate::cli::{load_layout, Failure, LayoutArgs};
use clap::ValueEnum;
use rl_lab::learn::{
    optimal_policy, schedule, Agent, Config, EpsilonSchedule, Exploration, ExplorationFunction, FixedPolicy,
    LearningRate, Method, Start, TraceKind, Traces, DEFAULT_STEP_CAP,
};
use rl_lab::report::GridReport;
use serde::Serialize;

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
pub struct LearnArgs {
    #[command(flatten)]
    layout: LayoutArgs,
    #[arg(long, value_enum)]
    learner: LearnerArg,
    #[arg(long, default_value_t = 1000)]
    episodes: usize,
    #[arg(long, default_value_t = 0)]
    seed: u64,
    /// Learning rate: a number in (0, 1], `1/N`, or `C/(C+N)` such as `60/(60+N)`.
    #[arg(long, default_value = "0.1")]
    alpha: String,
    /// ε-greedy exploration: a number in [0, 1], or START..END decaying
    /// linearly over --decay-episodes.
    #[arg(long, default_value = "1..0.05")]
    epsilon: String,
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
    #[arg(long, value_enum, default_value = "accumulating")]
    traces: TraceArg,
    /// Dyna-Q planning updates per real step.
    #[arg(long, default_value_t = DEFAULT_PLANNING)]
    planning: usize,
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
    report: &'a GridReport,
    returns: &'a [f64],
    learner: &'static str,
    episodes: usize,
    steps: u64,
    seed: u64,
}

pub fn run(args: LearnArgs) -> Result<(), Failure> {
    let grid = load_layout(&args.layout)?;
    if args.episodes > MAX_EPISODES {
        return Err(Failure(format!(
            "--episodes {} is too many: at most {MAX_EPISODES} per run",
            args.episodes
        )));
    }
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
            planning_steps: args.planning,
        },
        LearnerArg::Adp => Method::Adp {
            policy: args.policy.map(fixed),
        },
    };
    let mut config = Config::new(method);
    config.learning_rate = LearningRate::parse(&args.alpha).map_err(|e| Failure(format!("--alpha: {e}")))?;
    config.exploration = if args.r_plus.is_some() || args.n_e.is_some() {
        let d = schedule::DEFAULT_EXPLORATION_FUNCTION;
        Exploration::Function(ExplorationFunction {
            r_plus: args.r_plus.unwrap_or(d.r_plus),
            n_e: args.n_e.unwrap_or(d.n_e),
        })
    } else {
        let decay = args.decay_episodes.unwrap_or((args.episodes / 2).max(1));
        Exploration::EpsilonGreedy(
            EpsilonSchedule::parse(&args.epsilon, decay).map_err(|e| Failure(format!("--epsilon: {e}")))?,
        )
    };
    config.traces = args.lambda.map(|lambda| Traces {
        lambda,
        kind: match args.traces {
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
            args.planning
        ),
        LearnerArg::QLearning | LearnerArg::Sarsa => format!("{describe_rate}, {describe_exploration}"),
    };
    if let Some(t) = &config.traces {
        settings.push_str(&format!(", λ = {} ({} traces)", t.lambda, t.kind.name()));
    }

    let mut agent = Agent::new(&grid, config)?;
    agent.run_episodes(args.episodes);
    let report = agent.report();
    match args.format {
        LearnFormat::Json => {
            let json = LearnJson {
                report: &report,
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
            print!("{}", report.to_table(&grid, args.decimals));
        }
    }
    Ok(())
}
