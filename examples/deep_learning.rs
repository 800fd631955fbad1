//! How many environment steps (and episodes, and seconds) the deep learners
//! need: DQN and REINFORCE with a network on the cart-pole, and on Catch.
//!
//! ```text
//! cargo run --release --example deep_learning -- [dqn|reinforce-nn] [cartpole|catch] [seeds=0..10] [key=value…]
//! ```
//!
//! Cart-pole: trains from `DqnConfig { seed, ..DqnConfig::cartpole() }` (or
//! REINFORCE's) one episode at a time; after each episode that ends past
//! `check` more steps, the greedy policy is evaluated on 100 episodes from
//! random starts with `LabRng::new(seed ^ EVALUATION_SEED_SALT)` (a quick
//! 10-episode check first) and the first time the mean length reaches 475
//! ("balanced", Gymnasium's threshold for CartPole-v1) is reported:
//! environment steps, episodes, training seconds (the evaluations not
//! counted), and whether the default episode budget was enough. Catch: the
//! same with the catch rate over 100 games reaching 0.9.
//!
//! Overrides for tuning: `hidden=64,64 lr=0.001 gamma=0.99 batch=64
//! capacity=50000 starts=1000 every=1 grad=1 target=500 eps_end=0.02
//! eps_steps=10000 clip=10 huber=1 (0: squared error) double=1 max=200000`
//! (steps), `check=1000` (steps between evaluations), and for REINFORCE
//! `lr=… baseline=0|1 standardise=0|1 batch=…` (episodes per update).
//! `zoo=1` sets RL Baselines3 Zoo's CartPole-v1 DQN hyper-parameters as
//! the issue describes them (two hidden layers of 256, Adam α = 2.3·10⁻³,
//! B = 64, N = 100 000, learning from 1000, γ = 0.99, 128 gradient steps
//! every 256 environment steps, C = 10 gradient steps, ε from 1 to 0.04
//! over the first 16 % of 5·10⁴ steps, Huber loss, ‖∇‖ ≤ 10, no double DQN)
//! before the other overrides.

use rl_lab::cartpole::{Params, EVALUATION_SEED_SALT};
use rl_lab::deep::dqn::DqnConfig;
use rl_lab::deep::reinforce_nn::ReinforceNnConfig;
use rl_lab::deep::{CartPoleTask, Catch, Dqn, Environment, ReinforceNn};
use rl_lab::nn::Loss;
use rl_lab::rng::LabRng;
use std::time::Instant;

fn main() {
    let mut learner = "dqn".to_string();
    let mut task = "cartpole".to_string();
    let mut seeds = 0..10u64;
    let mut kv: Vec<(String, String)> = Vec::new();
    for arg in std::env::args().skip(1) {
        match arg.as_str() {
            "dqn" | "reinforce-nn" => learner = arg,
            "cartpole" | "catch" => task = arg,
            _ => {
                let Some((k, v)) = arg.split_once('=') else {
                    eprintln!("deep_learning: unknown argument `{arg}`");
                    std::process::exit(2);
                };
                if k == "seeds" {
                    let r = v
                        .split_once("..")
                        .and_then(|(a, b)| Some(a.parse().ok()?..b.parse().ok()?));
                    seeds = r.unwrap_or_else(|| {
                        eprintln!("deep_learning: seeds=A..B");
                        std::process::exit(2)
                    });
                } else {
                    kv.push((k.into(), v.into()));
                }
            }
        }
    }
    let get = |k: &str| kv.iter().rev().find(|(key, _)| key == k).map(|(_, v)| v.clone());
    let num = |k: &str| {
        get(k).map(|v| {
            v.parse::<f64>().unwrap_or_else(|_| {
                eprintln!("deep_learning: {k}={v} needs a number");
                std::process::exit(2)
            })
        })
    };
    let hidden = get("hidden").map(|v| v.split(',').map(|h| h.parse().unwrap_or(64)).collect::<Vec<usize>>());
    let max_steps = num("max").map_or(200_000, |v| v as u64);
    let check = num("check").map_or(1000, |v| v as u64);
    let cartpole = task == "cartpole";
    // final=E: train exactly E episodes, then evaluate once (what the CLI does).
    let final_episodes = num("final").map(|v| v as usize);

    println!("{learner} on {task}: seed, steps, episodes, train_s, (eval_mean or catch rate)");
    let mut results = Vec::new();
    for seed in seeds.clone() {
        let start = Instant::now();
        let mut train = 0.0;
        let mut reached = None;
        let mut last_check = 0u64;
        let mut eval_at = |steps: u64, episodes: usize, eval: &mut dyn FnMut(usize) -> f64, train: f64| {
            if let Some(e) = final_episodes {
                return (episodes >= e).then(|| (steps, episodes, train, eval(100)));
            }
            if steps < last_check + check {
                return None;
            }
            last_check = steps;
            let goal = if cartpole { 475.0 } else { 0.9 };
            if eval(10) < goal {
                return None;
            }
            let score = eval(100);
            (score >= goal).then_some((steps, episodes, train, score))
        };
        if learner == "dqn" {
            let mut c = if cartpole {
                DqnConfig::cartpole()
            } else {
                DqnConfig::catch()
            };
            c.seed = seed;
            if num("zoo") == Some(1.0) {
                c.network.hidden = vec![256, 256];
                c.learning_rate = 2.3e-3;
                c.batch_size = 64;
                c.replay_capacity = 100_000;
                c.learning_starts = 1000;
                c.discount = 0.99;
                c.train_every = 256;
                c.gradient_steps = 128;
                c.target_sync = 10;
                c.epsilon.end = 0.04;
                c.epsilon.steps = 8000;
                c.loss = Loss::Huber { delta: 1.0 };
                c.gradient_clip = Some(10.0);
                c.double = false;
            }
            if let Some(h) = &hidden {
                c.network.hidden = h.clone();
            }
            c.learning_rate = num("lr").unwrap_or(c.learning_rate);
            c.discount = num("gamma").unwrap_or(c.discount);
            c.batch_size = num("batch").map_or(c.batch_size, |v| v as usize);
            c.replay_capacity = num("capacity").map_or(c.replay_capacity, |v| v as usize);
            c.learning_starts = num("starts").map_or(c.learning_starts, |v| v as usize);
            c.train_every = num("every").map_or(c.train_every, |v| v as usize);
            c.gradient_steps = num("grad").map_or(c.gradient_steps, |v| v as usize);
            c.target_sync = num("target").map_or(c.target_sync, |v| v as usize);
            c.epsilon.end = num("eps_end").unwrap_or(c.epsilon.end);
            c.epsilon.steps = num("eps_steps").map_or(c.epsilon.steps, |v| v as u64);
            c.gradient_clip = num("clip").map_or(c.gradient_clip, |v| (v > 0.0).then_some(v));
            c.double = num("double").map_or(c.double, |v| v != 0.0);
            if let Some(d) = num("huber") {
                c.loss = if d > 0.0 {
                    Loss::Huber { delta: d }
                } else {
                    Loss::SquaredError
                };
            }
            if cartpole {
                let mut dqn = Dqn::new(CartPoleTask::new(Params::default()).unwrap(), c).unwrap();
                while dqn.steps() < max_steps {
                    let t = Instant::now();
                    dqn.train_episodes(1);
                    train += t.elapsed().as_secs_f64();
                    let mut eval = |n: usize| {
                        let mut rng = LabRng::new(seed ^ EVALUATION_SEED_SALT);
                        let r = dqn.evaluate(n, &mut rng, 500);
                        r.iter().map(|e| e.length as f64).sum::<f64>() / n as f64
                    };
                    if let Some(r) = eval_at(dqn.steps(), dqn.episodes().len(), &mut eval, train) {
                        reached = Some(r);
                        break;
                    }
                }
            } else {
                let mut dqn = Dqn::new(Catch::new(), c).unwrap();
                while dqn.steps() < max_steps {
                    let t = Instant::now();
                    dqn.train_episodes(1);
                    train += t.elapsed().as_secs_f64();
                    let mut eval = |n: usize| {
                        let mut rng = LabRng::new(seed ^ EVALUATION_SEED_SALT);
                        let r = dqn.evaluate(n, &mut rng, 100);
                        r.iter().filter(|e| e.return_ > 0.0).count() as f64 / n as f64
                    };
                    if let Some(r) = eval_at(dqn.steps(), dqn.episodes().len(), &mut eval, train) {
                        reached = Some(r);
                        break;
                    }
                }
            }
        } else {
            let mut c = if cartpole {
                ReinforceNnConfig::cartpole()
            } else {
                ReinforceNnConfig::catch()
            };
            c.seed = seed;
            if let Some(h) = &hidden {
                c.network.hidden = h.clone();
            }
            c.learning_rate = num("lr").unwrap_or(c.learning_rate);
            c.discount = num("gamma").unwrap_or(c.discount);
            c.episodes_per_update = num("batch").map_or(c.episodes_per_update, |v| v as usize);
            c.standardise = num("standardise").map_or(c.standardise, |v| v != 0.0);
            if num("baseline") == Some(0.0) {
                c.baseline = None;
            }
            if let (Some(b), Some(lr)) = (c.baseline.as_mut(), num("blr")) {
                b.learning_rate = lr;
            }
            fn greedy_score<E: Environment + Clone>(
                agent: &ReinforceNn<E>,
                n: usize,
                seed: u64,
                cartpole: bool,
            ) -> f64 {
                let mut rng = LabRng::new(seed ^ EVALUATION_SEED_SALT);
                let rs: Vec<_> = (0..n).map(|_| agent.greedy_rollout(&mut rng, 500)).collect();
                if cartpole {
                    rs.iter().map(|r| r.actions.len() as f64).sum::<f64>() / n as f64
                } else {
                    rs.iter().filter(|r| r.total_reward() > 0.0).count() as f64 / n as f64
                }
            }
            if cartpole {
                let mut agent = ReinforceNn::new(CartPoleTask::new(Params::default()).unwrap(), c).unwrap();
                while agent.steps() < max_steps {
                    let t = Instant::now();
                    agent.train_episodes(1);
                    train += t.elapsed().as_secs_f64();
                    let mut eval = |n: usize| greedy_score(&agent, n, seed, true);
                    if let Some(r) = eval_at(agent.steps(), agent.episodes().len(), &mut eval, train) {
                        reached = Some(r);
                        break;
                    }
                }
            } else {
                let mut agent = ReinforceNn::new(Catch::new(), c).unwrap();
                while agent.steps() < max_steps {
                    let t = Instant::now();
                    agent.train_episodes(1);
                    train += t.elapsed().as_secs_f64();
                    let mut eval = |n: usize| greedy_score(&agent, n, seed, false);
                    if let Some(r) = eval_at(agent.steps(), agent.episodes().len(), &mut eval, train) {
                        reached = Some(r);
                        break;
                    }
                }
            }
        }
        let total = start.elapsed().as_secs_f64();
        match reached {
            Some((steps, episodes, t, score)) => {
                println!("{seed:>4} {steps:>8} {episodes:>6} {t:>8.2} {score:>8.3}   (with evaluations {total:.2} s)");
                results.push((steps, episodes, t));
            }
            None => println!("{seed:>4} not within {max_steps} steps ({total:.2} s)"),
        }
    }
    if !results.is_empty() {
        let mut steps: Vec<u64> = results.iter().map(|r| r.0).collect();
        steps.sort_unstable();
        let mut eps: Vec<usize> = results.iter().map(|r| r.1).collect();
        eps.sort_unstable();
        let mean_t = results.iter().map(|r| r.2).sum::<f64>() / results.len() as f64;
        println!(
            "solved {}/{}; steps median {} (min {}, max {}); episodes median {} (max {}); mean train {:.2} s",
            results.len(),
            seeds.clone().count(),
            steps[steps.len() / 2],
            steps[0],
            steps[steps.len() - 1],
            eps[eps.len() / 2],
            eps[eps.len() - 1],
            mean_t
        );
        if task == "cartpole" {
            // RL Baselines3 Zoo's tuned DQN balances CartPole-v1 within 5·10⁴ steps.
            let anchor = steps.iter().filter(|&&s| s <= ZOO_ANCHOR_STEPS).count();
            println!(
                "within the RL Zoo anchor of {ZOO_ANCHOR_STEPS} environment steps: {anchor} of {} seeds",
                seeds.count()
            );
        }
    }
}

/// Environment steps within which RL Baselines3 Zoo's tuned DQN balances
/// CartPole-v1 (the issue's sample-efficiency anchor).
const ZOO_ANCHOR_STEPS: u64 = 50_000;
