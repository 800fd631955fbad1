//! `rl-lab demos`: generate demonstrations on a layout from a policy and
//! print them in the demonstration file format (see
//! `rl_lab::demos::file`): `{"demonstrations": [[{"row", "col", "action"}, …,
//! {"row", "col"}], …]}`, rows top first, 0-based.
//!
//! `--starts ROW,COL;ROW,COL…` (0-based, row 0 at the top) names the start
//! cells, each getting `--episodes` trajectories (default: the layout's
//! start cell, or every open cell when it has none). `--policy optimal` is
//! value iteration's greedy policy, `--epsilon` makes it a noisy expert that
//! takes a random action with that probability; moves follow the layout's
//! noise unless `--noise-free`. The same arguments print the same file.

use crate::cli::{load_layout, Failure, LayoutArgs};
use clap::ValueEnum;
use rl_lab::demos::{file, generate, generate::DEFAULT_STEP_CAP, Execution, Expert, Generation};
use rl_lab::gridworld::Gridworld;

#[derive(ValueEnum, Clone, Copy, Debug, PartialEq)]
enum DemoPolicy {
    /// Value iteration's optimal policy of the layout.
    Optimal,
    /// The uniform random policy.
    Random,
}

#[derive(clap::Args)]
pub struct DemosArgs {
    #[command(flatten)]
    layout: LayoutArgs,
    #[arg(long, value_enum, default_value = "optimal")]
    policy: DemoPolicy,
    /// Probability ε of a uniformly random action instead of the policy's.
    #[arg(long, default_value_t = 0.0, allow_negative_numbers = true)]
    epsilon: f64,
    /// Start cells as ROW,COL;ROW,COL… (0-based, row 0 at the top).
    #[arg(long)]
    starts: Option<String>,
    /// Trajectories from each start cell.
    #[arg(long, default_value_t = 10)]
    episodes: usize,
    /// Steps after which a trajectory is cut off.
    #[arg(long, default_value_t = DEFAULT_STEP_CAP)]
    step_cap: usize,
    /// Moves go where the action points, ignoring the layout's noise.
    #[arg(long)]
    noise_free: bool,
    #[arg(long, default_value_t = 0)]
    seed: u64,
}

/// Reads `ROW,COL` (0-based).
pub fn parse_cell(text: &str) -> Option<(usize, usize)> {
    let (r, c) = text.trim().split_once(',')?;
    Some((r.trim().parse().ok()?, c.trim().parse().ok()?))
}

fn parse_starts(text: &str) -> Result<Vec<(usize, usize)>, Failure> {
    text.split(';')
        .filter(|p| !p.trim().is_empty())
        .map(|p| {
            parse_cell(p).ok_or_else(|| {
                Failure(format!(
                    "--starts: cannot read `{}`: expected ROW,COL;ROW,COL… such as 4,0;2,1 (0-based, row 0 at the top)",
                    p.trim()
                ))
            })
        })
        .collect()
}

fn default_starts(grid: &Gridworld) -> Vec<(usize, usize)> {
    match grid.start() {
        Some(s) => vec![s],
        None => (0..grid.cells().len())
            .filter(|&s| grid.cells()[s].is_open())
            .map(|s| grid.position(s))
            .collect(),
    }
}

pub fn run(args: DemosArgs) -> Result<(), Failure> {
    let grid = load_layout(&args.layout)?;
    let starts = match &args.starts {
        Some(text) => {
            let starts = parse_starts(text)?;
            if starts.is_empty() {
                return Err(Failure("--starts names no cell: give ROW,COL;ROW,COL…".into()));
            }
            starts
        }
        None => default_starts(&grid),
    };
    let config = Generation {
        expert: match args.policy {
            DemoPolicy::Optimal => Expert::Optimal,
            DemoPolicy::Random => Expert::UniformRandom,
        },
        epsilon: args.epsilon,
        starts,
        episodes_per_start: args.episodes,
        step_cap: args.step_cap,
        execution: if args.noise_free {
            Execution::NoiseFree
        } else {
            Execution::LayoutNoise
        },
        seed: args.seed,
    };
    let demos = generate(&grid, &config)?;
    print!("{}", file::to_json(&demos));
    Ok(())
}
