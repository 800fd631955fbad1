//! The benchmark workloads, one definition for every place that times them:
//! the criterion benches in `benches/` (native) and `make bench-wasm`
//! (`examples/bench_workloads.rs`, the same code natively and compiled to
//! wasm32, run in Node and in headless Chromium).
//!
//! - **sweep**: one synchronous value-iteration sweep
//!   U_{k+1}(s) = max_a Σ_{s'} P(s'|s, a) [r(s, a, s') + γ U_k(s')] on an
//!   n × n grid ([`sweep_grid`]: a wall every 7th cell, +1 and −1 in the
//!   right column, noise 0.2, living reward −0.04), from a fixed U_k;
//! - **learn**: [`LEARN_CHUNK`] Q-learning transitions on the AIMA 4 × 3 grid
//!   (ε-greedy, ε = 0.1, α = 0.1, seed 1), as the Learn view runs them per frame;
//! - **cart-pole**: [`CARTPOLE_STEPS`] physics steps under a one-comparison
//!   bang-bang controller that keeps the state bounded, so the loop times the
//!   physics and not the policy;
//! - **nn**: [`NN_SAMPLES`] samples through the cart-pole DQN's network
//!   (4-128-2, ReLU, seed 1), forward only and forward + backward (the
//!   gradient of a fixed output gradient, accumulated);
//! - **dqn**: [`DQN_STEPS`] environment steps of the cart-pole DQN with its
//!   default settings (seed 0), past its first [`DQN_WARM_UP`] steps, so
//!   every step also learns from a minibatch of 64 — as the Deep RL view
//!   trains it;
//! - **ball-in-cup**: a fresh PoWER run of [`BALL_IN_CUP_ROLLOUTS`] rollouts
//!   on the default ball-in-a-cup task from the built-in demonstration
//!   (seed 0, default settings), as the Policy-search view trains it: each
//!   rollout simulates the string, the cup and the hand at τ_s = 1 ms up to
//!   the ball's first downward crossing of the rim line (or the whole 2 s),
//!   then PoWER's update over the σ best rollouts.
//!
//! The timing itself ([`measure`]) takes the clock as an argument, so this
//! module never reads one: natively it is `std::time::Instant`, in wasm the
//! page's `performance.now()`.

use crate::ball_in_cup::{BallInCup, PolicySearch, SearchConfig, SearchMethod};
use crate::cartpole::{self, physics};
use crate::deep::{CartPoleTask, Dqn, DqnConfig};
use crate::gridworld::{presets, Cell, GridModel, Gridworld, NoiseModel, Params};
use crate::learn::{Agent, Config, EpsilonSchedule, Exploration, LearningRate, Method};
use crate::mdp::Model;
use crate::nn::{Activation, Gradients, Network, Trace};
use crate::rng::LabRng;
use std::hint::black_box;

/// Transitions per learn iteration.
pub const LEARN_CHUNK: usize = 10_000;
/// Physics steps per cart-pole iteration.
pub const CARTPOLE_STEPS: usize = 10_000;
/// Samples per nn iteration.
pub const NN_SAMPLES: usize = 1000;
/// The layer sizes of the nn workloads (the cart-pole DQN's network).
pub const NN_SIZES: [usize; 3] = [4, 128, 2];
/// Environment steps per dqn iteration.
pub const DQN_STEPS: usize = 200;
/// Steps the dqn workload trains before it is timed (past learning_starts).
pub const DQN_WARM_UP: usize = 2000;
/// Rollouts per ball-in-cup iteration (one PoWER run).
pub const BALL_IN_CUP_ROLLOUTS: usize = 20;
/// The grid sides of the sweep workloads.
pub const SWEEP_SIDES: [usize; 4] = [100, 200, 500, 1000];
/// The noise of the sweep grids (CS188's default).
pub const SWEEP_NOISE: f64 = 0.2;
/// [`measure`] repeats a workload until one batch takes at least this long (ms).
pub const BATCH_MS: f64 = 25.0;
/// [`measure`] keeps running batches until this long after it started (ms).
pub const WARM_UP_MS: f64 = 250.0;
/// Batches [`measure`] times after warming up (their median is reported).
pub const BATCHES: usize = 11;

/// An n × n grid: open cells, a wall every 7th cell (below the first two
/// rows), +1 in the top-right corner and −1 below it, noise 0.2, living
/// reward −0.04, γ = 0.9.
pub fn sweep_grid(n: usize, noise_model: NoiseModel) -> Gridworld {
    let cells = (0..n * n)
        .map(|i| {
            let (r, c) = (i / n, i % n);
            if (r, c) == (0, n - 1) {
                Cell::Terminal(1.0)
            } else if (r, c) == (1, n - 1) {
                Cell::Terminal(-1.0)
            } else if i % 7 == 3 && r > 1 {
                Cell::Wall
            } else {
                Cell::Open
            }
        })
        .collect();
    Gridworld::new(
        format!("{n}x{n}"),
        n,
        n,
        cells,
        Params {
            living_reward: -0.04,
            noise: SWEEP_NOISE,
            noise_model,
            ..Params::default()
        },
    )
    .expect("the sweep grid is valid: n ≥ 2 and noise 0.2 ≤ 1/4 for the adjacent model")
}

/// The U_k a sweep workload starts from: small values that differ between
/// neighbours, so no action wins everywhere.
pub fn sweep_utility(num_states: usize) -> Vec<f64> {
    (0..num_states).map(|i| (i % 13) as f64 * 0.01).collect()
}

/// What a workload is, for tables.
#[derive(Debug, Clone, PartialEq)]
pub struct Spec {
    /// E.g. `sweep 200x200 perpendicular`, `q-learning 4x3`, `cartpole euler`.
    pub name: String,
    /// What one iteration processes: "cells", "transitions", "steps".
    pub unit: &'static str,
    /// How many of `unit` one iteration processes.
    pub elements: u64,
}

/// Every workload of `make bench-wasm`, in table order.
pub fn specs() -> Vec<Spec> {
    let mut specs = Vec::new();
    for n in SWEEP_SIDES {
        for model in NoiseModel::ALL {
            specs.push(Spec {
                name: format!("sweep {n}x{n} {}", model.name()),
                unit: "cells",
                elements: (n * n) as u64,
            });
        }
    }
    specs.push(Spec {
        name: "q-learning 4x3".into(),
        unit: "transitions",
        elements: LEARN_CHUNK as u64,
    });
    for integrator in [physics::Integrator::Euler, physics::Integrator::SemiImplicitEuler] {
        specs.push(Spec {
            name: format!("cartpole {}", integrator.name()),
            unit: "steps",
            elements: CARTPOLE_STEPS as u64,
        });
    }
    let sizes = NN_SIZES.map(|n| n.to_string()).join("-");
    for pass in ["forward", "forward+backward"] {
        specs.push(Spec {
            name: format!("nn {sizes} {pass}"),
            unit: "samples",
            elements: NN_SAMPLES as u64,
        });
    }
    specs.push(Spec {
        name: "dqn cartpole".into(),
        unit: "env steps",
        elements: DQN_STEPS as u64,
    });
    specs.push(Spec {
        name: "ball-in-cup power".into(),
        unit: "rollouts",
        elements: BALL_IN_CUP_ROLLOUTS as u64,
    });
    specs
}

/// A workload ready to run: its data is built once, each [`Workload::run`]
/// is one timed iteration.
#[derive(Debug, Clone)]
pub enum Workload {
    Sweep {
        model: GridModel,
        utility: Vec<f64>,
        next: Vec<f64>,
    },
    Learn(Box<Agent>),
    CartPole(physics::Params),
    Network(Box<NetworkPass>),
    Dqn(Box<Dqn<CartPoleTask>>),
    /// The task, and the last run (for the fingerprint).
    BallInCup(Box<(BallInCup, Option<PolicySearch>)>),
}

/// The nn workloads' network, inputs and scratch.
#[derive(Debug, Clone)]
pub struct NetworkPass {
    pub network: Network,
    pub inputs: Vec<Vec<f64>>,
    pub trace: Trace,
    pub grads: Gradients,
    /// Forward + backward (else forward only).
    pub backward: bool,
}

impl NetworkPass {
    pub fn new(backward: bool) -> NetworkPass {
        let network = Network::new(&NN_SIZES, Activation::Relu, Activation::Identity, &mut LabRng::new(1))
            .expect("valid layer sizes");
        let inputs = (0..NN_SAMPLES)
            .map(|k| {
                (0..NN_SIZES[0])
                    // The portable sin: std's may differ in the last bit
                    // between native and wasm, and the inputs with it.
                    .map(|i| crate::cartpole::trig::sin((k as f64 + 1.0) * (i as f64 + 0.5)) * 0.5)
                    .collect()
            })
            .collect();
        NetworkPass {
            trace: network.trace(),
            grads: Gradients::zeros(&network),
            network,
            inputs,
            backward,
        }
    }

    /// [`NN_SAMPLES`] passes; returns the sum of the first outputs (and
    /// accumulates the gradients of a fixed output gradient).
    pub fn run(&mut self) -> f64 {
        let g_out = [0.1; 2];
        let mut sum = 0.0;
        for x in &self.inputs {
            sum += self.network.forward(black_box(x), &mut self.trace)[0];
            if self.backward {
                self.network.backward(&mut self.trace, &g_out, &mut self.grads);
            }
        }
        sum
    }
}

/// The dqn workload's agent, trained for [`DQN_WARM_UP`] steps.
pub fn dqn_agent() -> Dqn<CartPoleTask> {
    let task = CartPoleTask::new(physics::Params::default()).expect("the default cart-pole is valid");
    let mut dqn = Dqn::new(task, DqnConfig::cartpole()).expect("the default DQN settings are valid");
    dqn.train_steps(DQN_WARM_UP);
    dqn
}

/// A PoWER run of [`BALL_IN_CUP_ROLLOUTS`] rollouts on `task` (seed 0).
pub fn ball_in_cup_run(task: &BallInCup) -> PolicySearch {
    let mut run = PolicySearch::new(task.clone(), SearchMethod::Power, SearchConfig::default(), 0)
        .expect("the default PoWER settings are valid");
    run.train(black_box(BALL_IN_CUP_ROLLOUTS));
    run
}

/// The Q-learning agent of the learn workload.
pub fn learn_agent() -> Agent {
    let grid = presets::find("aima-4x3").expect("the aima-4x3 preset exists").layout();
    let mut config = Config::new(Method::QLearning);
    config.learning_rate = LearningRate::Constant { alpha: 0.1 };
    config.exploration = Exploration::EpsilonGreedy(EpsilonSchedule::constant(0.1));
    config.seed = 1;
    Agent::new(&grid, config).expect("a valid config")
}

/// A one-comparison bang-bang controller that keeps the cart-pole bounded.
#[inline]
pub fn bang_bang(s: &cartpole::State) -> cartpole::Action {
    if s.theta + 0.5 * s.theta_dot + 0.01 * s.x_dot > 0.0 {
        cartpole::Action::Right
    } else {
        cartpole::Action::Left
    }
}

/// [`CARTPOLE_STEPS`] physics steps from a fixed start; returns the last θ.
pub fn cartpole_steps(params: &physics::Params) -> f64 {
    let mut s = black_box(cartpole::State::new(0.01, 0.0, 0.02, 0.0));
    for _ in 0..CARTPOLE_STEPS {
        s = physics::step(params, s, bang_bang(&s));
    }
    s.theta
}

impl Workload {
    /// The workload `specs()[index]` describes, or `None` past the end.
    pub fn new(index: usize) -> Option<Workload> {
        let sweeps = SWEEP_SIDES.len() * NoiseModel::ALL.len();
        if index < sweeps {
            let n = SWEEP_SIDES[index / NoiseModel::ALL.len()];
            let model = sweep_grid(n, NoiseModel::ALL[index % NoiseModel::ALL.len()]).model();
            let utility = sweep_utility(model.num_states());
            let next = vec![0.0; utility.len()];
            return Some(Workload::Sweep { model, utility, next });
        }
        match index - sweeps {
            0 => Some(Workload::Learn(Box::new(learn_agent()))),
            1 => Some(Workload::CartPole(physics::Params::default())),
            2 => Some(Workload::CartPole(physics::Params {
                integrator: physics::Integrator::SemiImplicitEuler,
                ..physics::Params::default()
            })),
            3 => Some(Workload::Network(Box::new(NetworkPass::new(false)))),
            4 => Some(Workload::Network(Box::new(NetworkPass::new(true)))),
            5 => Some(Workload::Dqn(Box::new(dqn_agent()))),
            6 => Some(Workload::BallInCup(Box::new((BallInCup::standard(), None)))),
            _ => None,
        }
    }

    /// One iteration; the returned number depends on all of its work (so the
    /// compiler cannot drop it).
    pub fn run(&mut self) -> f64 {
        match self {
            Workload::Sweep { model, utility, next } => model.sweep_into(black_box(utility), black_box(next)),
            Workload::Learn(agent) => agent.run_steps(black_box(LEARN_CHUNK)) as f64,
            Workload::CartPole(params) => cartpole_steps(black_box(params)),
            Workload::Network(pass) => pass.run(),
            Workload::Dqn(dqn) => {
                dqn.train_steps(black_box(DQN_STEPS));
                dqn.steps() as f64
            }
            Workload::BallInCup(state) => {
                let (task, last) = &mut **state;
                *last = Some(ball_in_cup_run(task));
                last.as_ref().map_or(0.0, |run| run.returns().iter().sum())
            }
        }
    }
}

impl Workload {
    /// A hash of the bits one iteration of a fresh workload computes (the
    /// sweep's U_{k+1} and residual, the learner's Q table, the cart-pole's
    /// last θ): equal natively and in wasm when both compute the same bits.
    pub fn fingerprint(index: usize) -> Option<u64> {
        let mut w = Workload::new(index)?;
        let result = w.run();
        let mut bits = vec![result.to_bits()];
        match &w {
            Workload::Sweep { next, .. } => bits.extend(next.iter().map(|x| x.to_bits())),
            Workload::Learn(agent) => bits.extend(agent.q_values().into_iter().flatten().flatten().map(f64::to_bits)),
            Workload::CartPole(_) => {}
            Workload::Network(pass) => bits.extend(pass.grads.weights.iter().flatten().map(|x| x.to_bits())),
            Workload::Dqn(dqn) => bits.extend(
                dqn.network()
                    .layers
                    .iter()
                    .flat_map(|l| l.weights.iter().chain(&l.biases))
                    .map(|x| x.to_bits()),
            ),
            Workload::BallInCup(state) => {
                if let Some(run) = &state.1 {
                    bits.extend(run.returns().iter().chain(run.theta()).map(|x| x.to_bits()));
                }
            }
        }
        // FNV-1a over the 64-bit words.
        Some(bits.into_iter().fold(0xcbf2_9ce4_8422_2325, |h: u64, x| {
            (h ^ x).wrapping_mul(0x0000_0100_0000_01b3)
        }))
    }
}

/// Sweeps random layouts (every noise model and convention, odd and even
/// widths, walls, terminals and reward cells) and counts the states whose
/// swept U(s) differs in any bit from `backup(s, U)`, which reads the
/// destination table one state at a time: 0 when the row-wise sweep (the
/// SIMD pairs on wasm) computes exactly what the per-state backup does.
/// `make bench-wasm` runs it in every wasm build; tests/fast_sweep.rs runs
/// it natively, where it also checks the generic MDP.
pub fn sweep_self_check() -> usize {
    use crate::gridworld::RewardConvention;
    use crate::rng::{below, unit, LabRng};
    let mut rng = LabRng::new(99);
    let mut mismatches = 0;
    for noise_model in NoiseModel::ALL {
        for convention in RewardConvention::ALL {
            for case in 0..20 {
                let (rows, cols) = (1 + case % 7, 1 + below(&mut rng, 9));
                let cells = (0..rows * cols)
                    .map(|_| match below(&mut rng, 8) {
                        0 => Cell::Wall,
                        1 => Cell::Terminal(unit(&mut rng) * 4.0 - 2.0),
                        2 => Cell::Reward(unit(&mut rng) - 0.5),
                        _ => Cell::Open,
                    })
                    .collect();
                let params = Params {
                    discount: [0.5, 0.9, 1.0][case % 3],
                    noise: if noise_model == NoiseModel::Adjacent { 0.2 } else { 0.3 },
                    noise_model,
                    living_reward: -0.04,
                    convention,
                };
                let Ok(grid) = Gridworld::new("check", rows, cols, cells, params) else {
                    continue;
                };
                let model = grid.model();
                let u: Vec<f64> = (0..rows * cols).map(|_| unit(&mut rng) * 10.0 - 5.0).collect();
                let mut next = vec![0.0; u.len()];
                model.sweep_into(&u, &mut next);
                mismatches += (0..u.len())
                    .filter(|&s| next[s].to_bits() != model.backup(s, &u).to_bits())
                    .count();
            }
        }
    }
    mismatches
}

/// How long one iteration took.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Measurement {
    /// The median over [`BATCHES`] batches of the time per iteration, ns.
    pub median_ns: f64,
    /// The fastest batch's time per iteration, ns.
    pub min_ns: f64,
    /// Iterations per batch.
    pub iterations: u64,
}

/// Times `workload`: doubles the iteration count until one batch takes
/// [`BATCH_MS`], keeps running such batches until [`WARM_UP_MS`] have
/// passed, then times [`BATCHES`] of them. `now` returns milliseconds from
/// any fixed origin.
///
/// Each batch is one call of a function that is never inlined: V8 first runs
/// wasm code compiled by its baseline compiler (Liftoff) and swaps in the
/// optimised code on a function's next call, never in the middle of one, so
/// the warm-up batches are what lets the timed ones run optimised code.
pub fn measure(workload: &mut Workload, now: &mut dyn FnMut() -> f64) -> Measurement {
    let mut sink = 0.0;
    let mut iterations: u64 = 1;
    let start = now();
    loop {
        let batch_start = now();
        sink += run_batch(workload, iterations);
        if now() - batch_start >= BATCH_MS {
            break;
        }
        iterations *= 2;
    }
    while now() - start < WARM_UP_MS {
        sink += run_batch(workload, iterations);
    }
    let mut per_iteration: Vec<f64> = (0..BATCHES)
        .map(|_| {
            let batch_start = now();
            sink += run_batch(workload, iterations);
            (now() - batch_start) * 1e6 / iterations as f64
        })
        .collect();
    black_box(sink);
    per_iteration.sort_by(f64::total_cmp);
    Measurement {
        median_ns: per_iteration[BATCHES / 2],
        min_ns: per_iteration[0],
        iterations,
    }
}

/// `iterations` runs of `workload`, as one call (see [`measure`]).
#[inline(never)]
fn run_batch(workload: &mut Workload, iterations: u64) -> f64 {
    let mut sink = 0.0;
    for _ in 0..iterations {
        sink += workload.run();
    }
    sink
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_spec_has_a_workload() {
        let specs = specs();
        for (i, spec) in specs.iter().enumerate() {
            if spec.elements <= 40_000 || spec.unit != "cells" {
                let mut w = Workload::new(i).unwrap_or_else(|| panic!("no workload for {}", spec.name));
                assert!(w.run().is_finite(), "{}", spec.name);
            }
        }
        assert!(Workload::new(specs.len()).is_none());
    }
}
