//! How many training episodes, and how many seconds, each cart-pole learner
//! needs before its greedy policy reaches the step limit on 100 consecutive
//! evaluation episodes from random starts.
//!
//! ```text
//! cargo run --release --example cartpole_learning -- [LEARNER…] [seeds=0..10] [chunk=10] [max=20000] [key=value…]
//! ```
//!
//! LEARNER is `boxes`, `reinforce`, `finite-difference` or `imitation` (all
//! four when none is named). Training is the page's own protocol
//! (`cartpole::training::TrainingRun`): chunks of `chunk` episodes from
//! `LabRng::new(seed)`; after each chunk the greedy policy is
//! evaluated on 100 episodes with `LabRng::new(seed ^ EVALUATION_SEED_SALT)`
//! (a fresh generator each time, so every check sees the same 100 starts).
//! The first chunk after which all 100 reach the limit is reported: training
//! episodes, training seconds, seconds including the evaluations, and how
//! many of 1000 other random starts that policy also balances for 500 steps
//! (`fresh_1000`: passing the 100 does not make a policy perfect). The
//! hyper-parameters can be overridden for tuning, e.g. `alpha=0.2`
//! (boxes/reinforce learning rate), `gamma=0.99`, `scaling=0|1|2` (REINFORCE
//! returns raw, centred, standardised), `decay=0.99` (boxes ε
//! decay), `step=0.001` `sigma=0.1` `p=10` `rollouts=3` (finite difference).

use rl_lab::cartpole::training::{RunStatus, TrainingRun};
use rl_lab::cartpole::{
    imitation, reinforce::ReturnScaling, AnyLearner, BehaviourCloning, BoxesConfig, BoxesLearner, CloningConfig,
    FiniteDifference, FiniteDifferenceConfig, Learner, LearnerKind, Params, Reinforce, ReinforceConfig,
    EVALUATION_SEED_SALT,
};
use rl_lab::rng::LabRng;
use std::time::Instant;

fn main() {
    let mut kinds = Vec::new();
    let mut seeds = 0..10u64;
    let mut chunk = 10usize;
    let mut max = 20_000usize;
    let mut overrides: Vec<(String, f64)> = Vec::new();
    for arg in std::env::args().skip(1) {
        if let Some(k) = LearnerKind::ALL.iter().find(|k| k.name() == arg) {
            kinds.push(*k);
            continue;
        }
        let Some((key, value)) = arg.split_once('=') else {
            eprintln!("cartpole_learning: unknown argument `{arg}`");
            std::process::exit(2);
        };
        let parsed = || {
            value.parse::<f64>().unwrap_or_else(|_| {
                eprintln!("cartpole_learning: `{arg}` needs a number");
                std::process::exit(2)
            })
        };
        match key {
            "seeds" => {
                let range = value
                    .split_once("..")
                    .and_then(|(a, b)| Some(a.parse().ok()?..b.parse().ok()?));
                seeds = range.unwrap_or_else(|| {
                    eprintln!("cartpole_learning: seeds=A..B");
                    std::process::exit(2)
                });
            }
            "chunk" => chunk = parsed() as usize,
            "max" => max = parsed() as usize,
            _ => overrides.push((key.to_string(), parsed())),
        }
    }
    if kinds.is_empty() {
        kinds = LearnerKind::ALL.to_vec();
    }
    let get = |k: &str| overrides.iter().rev().find(|(key, _)| key == k).map(|(_, v)| *v);
    let params = Params::default();
    println!("learner            seed  episodes  train_s  total_s  fresh_1000  (chunk {chunk}, max {max})");
    for kind in kinds {
        let mut found = Vec::new();
        for seed in seeds.clone() {
            let start = Instant::now();
            let clock = || start.elapsed().as_secs_f64() * 1000.0;
            let mut run = TrainingRun::new(build(kind, params, &get), seed, max, clock()).with_chunk(chunk);
            while run.status == RunStatus::Training {
                run.chunk(&clock);
            }
            let (train_time, total) = (run.train_ms / 1000.0, run.compute_ms / 1000.0);
            match (run.solved, run.learner()) {
                (Some((n, _)), Some(learner)) => {
                    // How the policy that passed does on 1000 starts it was not checked on.
                    let mut fresh_rng = LabRng::new(!(seed ^ EVALUATION_SEED_SALT));
                    let fresh = learner.evaluate(1000, &mut fresh_rng).successes;
                    println!(
                        "{:<18} {seed:>4}  {n:>8}  {train_time:>7.3}  {total:>7.3}  {fresh:>10}",
                        kind.name()
                    );
                    found.push((n, train_time, total, fresh));
                }
                _ => println!(
                    "{:<18} {seed:>4}  not within {max} episodes ({total:.3} s)",
                    kind.name()
                ),
            }
        }
        if !found.is_empty() {
            let mut eps: Vec<usize> = found.iter().map(|f| f.0).collect();
            eps.sort_unstable();
            let mean_s = found.iter().map(|f| f.1).sum::<f64>() / found.len() as f64;
            let mean_total = found.iter().map(|f| f.2).sum::<f64>() / found.len() as f64;
            let fresh = found.iter().map(|f| f.3).sum::<usize>() as f64 / found.len() as f64 / 10.0;
            println!(
                "{:<18} solved {}/{} seeds; episodes median {} (min {}, max {}); mean train {:.3} s, with evaluations {:.3} s; \
                 {fresh:.1} % of 1000 fresh starts balanced",
                kind.name(),
                found.len(),
                seeds.clone().count(),
                eps[eps.len() / 2],
                eps[0],
                eps[eps.len() - 1],
                mean_s,
                mean_total
            );
        }
    }
}

fn build(kind: LearnerKind, params: Params, get: &dyn Fn(&str) -> Option<f64>) -> AnyLearner {
    let built = match kind {
        LearnerKind::Boxes => {
            let mut c = BoxesConfig::default();
            c.learning_rate = get("alpha").unwrap_or(c.learning_rate);
            c.discount = get("gamma").unwrap_or(c.discount);
            c.epsilon_decay = get("decay").unwrap_or(c.epsilon_decay);
            c.epsilon_end = get("eps_end").unwrap_or(c.epsilon_end);
            c.epsilon_start = get("eps_start").unwrap_or(c.epsilon_start);
            BoxesLearner::new(params, c).map(AnyLearner::Boxes)
        }
        LearnerKind::Reinforce => {
            let mut c = ReinforceConfig::default();
            c.learning_rate = get("alpha").unwrap_or(c.learning_rate);
            c.discount = get("gamma").unwrap_or(c.discount);
            c.scaling = match get("scaling") {
                Some(0.0) => ReturnScaling::Raw,
                Some(1.0) => ReturnScaling::Centred,
                Some(_) => ReturnScaling::Standardised,
                None => c.scaling,
            };
            Reinforce::new(params, c).map(AnyLearner::Reinforce)
        }
        LearnerKind::FiniteDifference => {
            let mut c = FiniteDifferenceConfig::default();
            c.step_size = get("step").unwrap_or(c.step_size);
            c.perturbation = get("sigma").unwrap_or(c.perturbation);
            c.perturbations = get("p").map_or(c.perturbations, |v| v as usize);
            c.rollouts = get("rollouts").map_or(c.rollouts, |v| v as usize);
            FiniteDifference::new(params, c).map(AnyLearner::FiniteDifference)
        }
        LearnerKind::Imitation => {
            let mut c = CloningConfig::default();
            c.exploration = get("exploration").unwrap_or(c.exploration);
            c.l2 = get("l2").unwrap_or(c.l2);
            BehaviourCloning::new(params, imitation::demonstrator(), c).map(AnyLearner::Imitation)
        }
    };
    built.unwrap_or_else(|e| {
        eprintln!("cartpole_learning: {e}");
        std::process::exit(2)
    })
}
