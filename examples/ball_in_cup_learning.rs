//! Rollouts to the first catch on ball-in-a-cup, from the built-in
//! demonstration, for PoWER, finite differences and episodic REINFORCE with
//! their default settings, seed by seed: the table of the README's "Policy
//! search: ball-in-a-cup" section is the first one this prints.
//!
//! ```text
//! cargo run --release --example ball_in_cup_learning -- [METHOD…] [seeds=0..10] [budget=200] [key=value…]
//! ```
//!
//! METHOD is `power`, `finite-difference` or `reinforce` (all three when none
//! is named). Each run starts from `LabRng::new(seed)` and stops at its first
//! catch or after `budget` rollouts. The first table has a row per seed and a
//! column per method: the rollouts run up to and including the first catch
//! (the 0-based index `rl-lab ball-in-cup train` prints as `first_catch`,
//! plus one; rollout 1 is the demonstration itself; "—" for no catch within
//! the budget), then the median over the seeds (the mean of the two middle
//! values for an even count, no catch counting as worse than any; "—" when a
//! middle value is no catch) and how many seeds caught. The second table gives
//! per method and seed the same index, the best return in the budget and the
//! return of the final θ; the third the rollouts run and the time they took.
//! Overrides for tuning: `sigma_w=2` (σ of a weight,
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
    let mut lines = Vec::new();
    lines.push(format!(
        "\n| {:<18} | {:>4} | {:>20} | {:>11} | {:>9} |",
        "method", "seed", "1st catch (index)", "best return", "final J(θ)"
    ));
    lines.push(format!("|{:-<20}|{:-<6}|{:-<23}|{:-<13}|{:-<12}|", "", "", "", "", ""));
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
            lines.push(format!(
                "| {:<18} | {seed:>4} | {:>21} | {best:>11.4} | {:>10.4} |",
                method.name(),
                first.map_or("—".to_string(), |f| f.to_string()),
                task.score(run.theta()).reward
            ));
            firsts.push(first);
        }
        let seconds = started.elapsed().as_secs_f64();
        summary.push((method, firsts, rollouts, seconds));
    }
    // The table of rollouts to the first catch: a row per seed, a column per method.
    let seed_list: Vec<u64> = seeds.collect();
    let header: Vec<String> = summary.iter().map(|(m, ..)| label(*m).to_string()).collect();
    println!("\nrollouts to the first catch (1 = the demonstration; — = none in {budget}):\n");
    println!("| seed | {} |", header.join(" | "));
    println!("|---:|{}", "---:|".repeat(header.len()));
    for (row, seed) in seed_list.iter().enumerate() {
        let cells: Vec<String> = summary.iter().map(|(_, f, ..)| count(f[row].map(|i| i + 1))).collect();
        println!("| {seed} | {} |", cells.join(" | "));
    }
    let medians: Vec<String> = summary.iter().map(|(_, f, ..)| median_text(f)).collect();
    println!("| median | {} |", medians.join(" | "));
    let caught: Vec<String> = summary
        .iter()
        .map(|(_, f, ..)| format!("{}/{}", f.iter().filter(|x| x.is_some()).count(), f.len()))
        .collect();
    println!("| caught | {} |", caught.join(" | "));
    for line in lines {
        println!("{line}");
    }
    println!("\n| method | rollouts run | seconds |");
    println!("|---|---|---|");
    for (method, _, rollouts, seconds) in summary {
        println!(
            "| {} | {rollouts} | {seconds:.3} ({:.0} µs per rollout) |",
            method.name(),
            1e6 * seconds / rollouts.max(1) as f64
        );
    }
}

fn label(method: SearchMethod) -> &'static str {
    match method {
        SearchMethod::Power => "PoWER",
        SearchMethod::FiniteDifference => "finite differences",
        SearchMethod::Reinforce => "REINFORCE",
    }
}

fn count(n: Option<usize>) -> String {
    n.map_or("—".to_string(), |n| n.to_string())
}

/// The median of the rollouts to the first catch (index + 1), no catch
/// counting as worse than any: the mean of the two middle values for an even
/// count, "—" when a middle value is no catch.
fn median_text(firsts: &[Option<usize>]) -> String {
    let mut sorted: Vec<Option<usize>> = firsts.iter().map(|f| f.map(|i| i + 1)).collect();
    sorted.sort_by_key(|f| f.unwrap_or(usize::MAX));
    let n = sorted.len();
    if n == 0 {
        return "—".to_string();
    }
    let middle = if n % 2 == 1 {
        vec![sorted[n / 2]]
    } else {
        vec![sorted[n / 2 - 1], sorted[n / 2]]
    };
    match middle.iter().copied().collect::<Option<Vec<usize>>>() {
        Some(m) => {
            let v = m.iter().sum::<usize>() as f64 / m.len() as f64;
            if v.fract() == 0.0 {
                format!("{v:.0}")
            } else {
                format!("{v:.1}")
            }
        }
        None => "—".to_string(),
    }
}
