//! `rl-lab demos`: generate demonstrations on a layout from a policy and
//! print them in the demonstration file format (see
//! `rl_lab::demos::file`): `{"demonstrations": [[{"row", "col", "action"}, …,
//! {"row", "col"}], …]}`, rows top first, 0-based.
//!
//! `--starts CELL;CELL…` (in the run's notation, `rl-lab help coords`: the
//! notes' (column,row) from the bottom left by default) names the start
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
    /// Start cells as CELL;CELL…, e.g. (1,1);(2,1) in the notes' (column,row) from the bottom left
    /// (`rl-lab help coords`).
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

/// Reads `--starts`: cells in the run's notation (`rl-lab help coords`),
/// separated by `;`, e.g. "(1,1);(2,3)" or "1,1;2,3" in the notes' (column,row).
fn parse_starts(grid: &Gridworld, text: &str) -> Result<Vec<(usize, usize)>, Failure> {
    let mut starts: Vec<(usize, usize)> = Vec::new();
    for part in text.split(';').filter(|p| !p.trim().is_empty()) {
        let cell = crate::cli::parse_cell(grid, "--starts", part)?;
        if starts.contains(&cell) {
            return Err(Failure(format!(
                "--starts names {} twice",
                crate::cli::cell_label(grid, cell.0, cell.1)
            )));
        }
        starts.push(cell);
    }
    Ok(starts)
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
            let starts = parse_starts(&grid, text)?;
            if starts.is_empty() {
                return Err(Failure(format!(
                    "--starts names no cell: give cells such as {};{} (`rl-lab help coords`)",
                    crate::cli::cell_label(&grid, grid.rows() - 1, 0),
                    crate::cli::cell_label(&grid, grid.rows() - 1, 1.min(grid.cols() - 1))
                )));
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
