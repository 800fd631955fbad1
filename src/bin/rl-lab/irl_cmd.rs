//! `rl-lab irl`: infer a reward from demonstrations (MaxEnt IRL or the
//! projection method), optimise a policy for it with value iteration, and
//! print it beside behaviour cloning's policy.
//!
//! `--format json` prints one object `{"rows", "cols", "reward", "utilities",
//! "policy", "bc_policy", "bc_ties", "demonstrated_states", "iterations", …}`
//! (see `rl_lab::irl::summary`): rows top first, `null` on walls (and on
//! terminals for the policies, and in `bc_policy` where no demonstration
//! took an action); `reward` is the inferred R(s) under the layout's own γ
//! and noise, `policy` value iteration's greedy policy for it, `bc_ties`
//! every action tied for behaviour cloning's most frequent one (`bc_policy`
//! is the first of them; `[]` where it is `null`), `demonstrated_states` the
//! number of demonstrated steps taken in each cell,
//! `mean_action_log_likelihood` MaxEnt's mean log-likelihood of the
//! demonstrated actions under the soft-optimal policy, (1/N) Σ_i Σ_t
//! log π_θ(a_t | s_t) ≤ 0 (`null` for the projection method), and
//! `objective` the objective the method climbs or descends (MaxEnt's
//! ℓ(θ) = θ · f̃ − log Z − (λ/2)‖θ‖², not a log-likelihood; the projection's
//! distance). The table lists the tied actions of both policies (`↑→`).
//! The run is deterministic: the same files print the same output.

use crate::cli::{load_layout, Failure, LayoutArgs};
use clap::ValueEnum;
use rl_lab::demos::file;
use rl_lab::irl::{FeatureSet, IrlConfig, IrlMethod, IrlRun, IrlSummary, LOG_LIKELIHOOD_NAME};
use std::path::PathBuf;

#[derive(ValueEnum, Clone, Copy, Debug, PartialEq)]
enum MethodArg {
    /// Maximum-entropy IRL (Ziebart et al. 2008).
    Maxent,
    /// The projection method of apprenticeship learning (Abbeel & Ng 2004).
    Projection,
}

#[derive(ValueEnum, Clone, Copy, Debug, PartialEq)]
enum FeaturesArg {
    /// One feature per cell.
    OneHot,
    /// At and distance to each terminal, next to a wall, constant.
    HandMade,
}

#[derive(ValueEnum, Clone, Copy, Debug, PartialEq)]
enum IrlFormat {
    Table,
    Json,
}

#[derive(clap::Args)]
pub struct IrlArgs {
    #[command(flatten)]
    layout: LayoutArgs,
    /// The demonstration file (JSON, as `rl-lab demos` prints).
    #[arg(long)]
    demos: PathBuf,
    #[arg(long, value_enum, default_value = "maxent")]
    method: MethodArg,
    #[arg(long, value_enum, default_value = "one-hot")]
    features: FeaturesArg,
    /// Iteration cap (default: 5000 for maxent, 200 for projection).
    #[arg(long)]
    iterations: Option<usize>,
    /// Horizon H (default: twice the longest demonstration).
    #[arg(long)]
    horizon: Option<usize>,
    /// MaxEnt's L2 penalty λ.
    #[arg(long, allow_negative_numbers = true)]
    l2: Option<f64>,
    /// Stopping threshold: maxent ‖∇ℓ‖∞, projection ‖f̃ − μ̄‖₂.
    #[arg(long, allow_negative_numbers = true)]
    tolerance: Option<f64>,
    /// The cell where the policies' values are compared, in the run's notation such as
    /// (1,1) (`rl-lab help coords`; default: the layout's start, else the most common
    /// demonstration start).
    #[arg(long)]
    start: Option<String>,
    #[arg(long, value_enum, default_value = "table")]
    format: IrlFormat,
    /// Decimal places in the table.
    #[arg(long, default_value_t = 2)]
    decimals: usize,
}

pub fn run(args: IrlArgs) -> Result<(), Failure> {
    let grid = load_layout(&args.layout)?;
    let shown = args.demos.display();
    let text = std::fs::read_to_string(&args.demos).map_err(|e| Failure(format!("cannot read {shown}: {e}")))?;
    let demos = file::load(&text, &grid).map_err(|e| Failure(format!("{shown}: {e}")))?;
    let method = match args.method {
        MethodArg::Maxent => IrlMethod::MaxEnt,
        MethodArg::Projection => IrlMethod::Projection,
    };
    let mut config = IrlConfig::new(method);
    config.features = match args.features {
        FeaturesArg::OneHot => FeatureSet::OneHot,
        FeaturesArg::HandMade => FeatureSet::HandMade,
    };
    config.horizon = args.horizon;
    if let Some(n) = args.iterations {
        config.max_iterations = n;
    }
    if let Some(l2) = args.l2 {
        config.l2 = l2;
    }
    if let Some(t) = args.tolerance {
        config.tolerance = t;
    }
    let start = match &args.start {
        Some(text) => Some(crate::cli::parse_cell(&grid, "--start", text)?),
        None => None,
    };
    let mut run = IrlRun::new(&grid, &demos, &config)?;
    // In chunks of iterations, with progress on stderr and Ctrl-C stopping
    // at the next chunk (what was inferred so far is printed).
    crate::progress::catch_interrupt();
    let mut progress =
        crate::progress::Progress::counting(&format!("irl {}", method.name()), config.max_iterations, "iterations");
    while !crate::progress::interrupted() && run.run(10) > 0 {
        progress.update(run.iterations(), "");
    }
    progress.finish();
    if !crate::progress::interrupted() {
        run.run_to_convergence();
    }
    let summary = IrlSummary::new(&grid, &demos, &run, start)?;
    match args.format {
        IrlFormat::Json => {
            let mut v: serde_json::Value = serde_json::from_str(&summary.to_json())?;
            v["interrupted"] = crate::progress::interrupted().into();
            println!("{v}");
        }
        IrlFormat::Table => {
            let p = grid.params();
            println!(
                "{} — {} IRL with {} features from {} demonstrations; γ = {}, noise {} ({}), horizon H = {}",
                grid.name(),
                method.name(),
                config.features.name(),
                demos.len(),
                p.discount,
                p.noise,
                p.noise_model.name(),
                run.horizon()
            );
            let status = match run.progress() {
                rl_lab::irl::Progress::Converged => "converged",
                rl_lab::irl::Progress::Stalled => "stalled",
                rl_lab::irl::Progress::IterationCap => "stopped at the iteration cap",
                rl_lab::irl::Progress::Running => "stopped",
            };
            // MaxEnt leads with the fit to the demonstrations, the
            // log-likelihood of their actions, and gives ℓ(θ) after it under
            // its own name.
            let objective = summary.objective.map_or(String::from("no iteration"), |o| {
                let objective = format!("{} = {o:.6}", method.objective_name());
                match summary.mean_action_log_likelihood {
                    Some(l) => format!("{LOG_LIKELIHOOD_NAME} = {l:.6}; {objective}"),
                    None => objective,
                }
            });
            println!("{status} after {} iterations; {objective}", summary.iterations);
            let v = summary.value_at_start;
            let value = v
                .value
                .map_or("undefined (it never reaches a terminal)".to_string(), |u| {
                    format!("{u:.4}")
                });
            println!(
                "under the true reward, from {}: U^π̂ = {value}, U* = {:.4}{}\n",
                crate::cli::cell_label(&grid, v.start.0, v.start.1),
                v.optimal,
                summary.finite_horizon_plan.map_or(String::new(), |h| format!(
                    " (value iteration on R̂ did not converge: π̂ is the {h}-step policy)"
                ))
            );
            print!("{}", summary.to_table(&grid, args.decimals));
        }
    }
    Ok(())
}
