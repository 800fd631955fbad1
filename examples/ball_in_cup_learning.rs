//! Rollouts to the first catch on ball-in-a-cup, from the built-in
//! demonstration, for PoWER, finite differences and episodic REINFORCE with
//! their default settings, seed by seed (the README's table).
//!
//! ```text
//! cargo run --release --example ball_in_cup_learning -- [METHOD…] [seeds=0..10] [budget=200] [key=value…]
//! ```
//!
//! METHOD is `power`, `finite-difference` or `reinforce` (all three when none
//! is named). Each run starts from `LabRng::new(seed)` and stops at its first
//! catch or after `budget` rollouts; the table gives the 0-based index of the
//! rollout that caught ("—" for none), the best return in the budget and the
//! return of the final θ. Overrides for tuning: `sigma_w=2` (σ of a weight,
//! m), `best=5` (PoWER's σ best rollouts), `fd_step=100` (α), `p=20`
//! (perturbations per update), `rf_step=100` (REINFORCE α), `batch=10`.

use rl_lab::ball_in_cup::search::ROLLOUT_BUDGET;
use rl_lab::ball_in_cup::{BallInCup, PolicySearch, SearchConfig, SearchMethod};
use std::time::Instant;

fn fail(message: &str) -> ! {
    eprintln!("ball_in_cup_learning: {message}");
    std::process::exit(2)
}

fn main() {
    let mut config = SearchConfig::default();
    let mut budget = ROLLOUT_BUDGET;
    let mut seeds = 0..10u64;
    let mut methods = Vec::new();
    for arg in std::env::args().skip(1) {
        if let Some(m) = SearchMethod::from_name(&arg) {
            methods.push(m);
            continue;
        }
        let Some((key, value)) = arg.split_once('=') else {
            fail(&format!("unknown argument `{arg}`"))
        };
        let number = || {
            value
                .parse::<f64>()
                .unwrap_or_else(|_| fail(&format!("`{arg}` needs a number")))
        };
        match key {
            "budget" => budget = number() as usize,
            "seeds" => {
                let range = value
                    .split_once("..")
                    .and_then(|(a, b)| Some(a.parse().ok()?..b.parse().ok()?));
                seeds = range.unwrap_or_else(|| fail("seeds=A..B"));
            }
            "sigma_w" => config.weight_exploration = number(),
            "best" => config.power.best_rollouts = number() as usize,
            "fd_step" => config.finite_difference.step_size = number(),
            "p" => config.finite_difference.perturbations = number() as usize,
            "rf_step" => config.reinforce.step_size = number(),
            "batch" => config.reinforce.batch = number() as usize,
            _ => fail(&format!("unknown setting `{key}`")),
        }
    }
    if methods.is_empty() {
        methods = SearchMethod::ALL.to_vec();
    }
    let task = BallInCup::standard();
    let demo = task.evaluate(&task.initial_theta()).expect("the demonstration runs");
    println!(
        "demonstration: J = {:.4}, caught: {}; budget {budget} rollouts, seeds {}..{}",
        demo.reward, demo.caught, seeds.start, seeds.end
    );
    println!(
        "\n| {:<18} | {:>4} | {:>20} | {:>11} | {:>9} |",
        "method", "seed", "rollouts to 1st catch", "best return", "final J(θ)"
    );
    println!("|{:-<20}|{:-<6}|{:-<23}|{:-<13}|{:-<12}|", "", "", "", "", "");
    let mut summary = Vec::new();
    for method in methods {
        let started = Instant::now();
        let mut firsts = Vec::new();
        let mut rollouts = 0;
        for seed in seeds.clone() {
            let mut run = PolicySearch::new(task.clone(), method, config, seed)
                .unwrap_or_else(|e| fail(&format!("bad setting: {e}")));
            while run.rollouts().len() < budget && run.first_catch().is_none() {
                run.step_rollout();
            }
            rollouts += run.rollouts().len();
            let best = run.best().map_or(0.0, |b| b.trial.reward);
            let first = run.first_catch();
            println!(
                "| {:<18} | {seed:>4} | {:>21} | {best:>11.4} | {:>10.4} |",
                method.name(),
                first.map_or("—".to_string(), |f| f.to_string()),
                task.score(run.theta()).reward
            );
            firsts.push(first);
        }
        let seconds = started.elapsed().as_secs_f64();
        let caught = firsts.iter().filter(|f| f.is_some()).count();
        let mut sorted: Vec<usize> = firsts.iter().map(|f| f.unwrap_or(usize::MAX)).collect();
        sorted.sort();
        let median = sorted[sorted.len() / 2];
        summary.push((method, caught, firsts.len(), median, rollouts, seconds));
    }
    println!("\n| method | seeds that caught | median rollouts to 1st catch | rollouts run | seconds |");
    println!("|---|---|---|---|---|");
    for (method, caught, n, median, rollouts, seconds) in summary {
        let median = if median == usize::MAX {
            "— (no catch on half the seeds or more)".to_string()
        } else {
            median.to_string()
        };
        println!(
            "| {} | {caught}/{n} | {median} | {rollouts} | {seconds:.3} ({:.0} µs per rollout) |",
            method.name(),
            1e6 * seconds / rollouts.max(1) as f64
        );
    }
}
