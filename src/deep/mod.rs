//! Deep reinforcement learning you can watch: DQN with experience replay
//! and REINFORCE with a network policy, on the cart-pole, the gridworld and
//! *Catch*, a tiny video game played from its pixels.
//!
//! - [`replay`]: the replay memory D, a ring buffer of capacity N.
//! - [`dqn`]: the Dresden lecture's Algorithm 1, *Deep Q-learning with
//!   Experience Replay*, plus a target network, Huber loss / gradient
//!   clipping and (optionally) double DQN.
//! - [`reinforce_nn`]: REINFORCE, θ ← θ + α Σ_t ∇_θ log π_θ(a_t|s_t) (G_t − b(s_t)),
//!   with π a softmax over a network's outputs and an optional learned
//!   baseline b (a value network).
//! - [`catch`]: the Catch game; [`tasks`]: the cart-pole and the gridworld
//!   as [`Environment`]s, with the input features φ(s) the network sees.
//!
//! **Training in chunks.** A learner owns its environment, its networks and
//! its [`LabRng`] (seeded from its config), and advances with
//! `train_steps(n)` or `train_episodes(n)`; a UI calls these between
//! animation frames and reads what to draw in between (plain data: the
//! replay memory's transitions, the last minibatch and its TD errors, the
//! per-episode series, the target-network syncs, Q or π on any input, the
//! layers' weight magnitudes). The draws do not depend on the chunking, so
//! `train_steps(10)` twice is `train_steps(20)` once, and a seed replays a
//! run exactly: every operation is IEEE arithmetic in a fixed order, with
//! [`crate::math`]'s portable exp/ln/tanh and [`crate::cartpole::trig`]'s
//! sin/cos, so natively and on wasm32 the same seed gives the same bits.
//! Nothing here reads a clock or does I/O.

pub mod catch;
pub mod dqn;
pub mod lab;
pub mod pictures;
pub mod reinforce_nn;
pub mod replay;
pub mod settings;
pub mod tasks;
pub mod training;

pub use catch::Catch;
pub use dqn::{Dqn, DqnConfig, EpsilonDecay, Minibatch, TargetSync};
pub use reinforce_nn::{ReinforceNn, ReinforceNnConfig};
pub use replay::{ReplayMemory, StoredTransition};
pub use tasks::{CartPoleTask, Features, GridTask, Task};

use crate::nn::{Activation, NnError};
use crate::rng::LabRng;
use serde::{Deserialize, Serialize};
use thiserror::Error;

/// What one step of an environment produced.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Outcome {
    /// r_t.
    pub reward: f64,
    /// The episode ended in a terminal state: its value is 0, so the DQN
    /// target is y = r.
    pub terminated: bool,
    /// The episode was cut off (a step limit) in a state that is not
    /// terminal: the target still bootstraps, y = r + γ max Q(s', ·).
    pub truncated: bool,
}

impl Outcome {
    pub fn done(&self) -> bool {
        self.terminated || self.truncated
    }
}

/// An environment a network can learn in: observations are φ(s), a vector
/// of `observation_size` numbers, and actions are 0 … `num_actions` − 1.
pub trait Environment {
    /// A short identifier: `cartpole`, `gridworld`, `catch`.
    fn name(&self) -> &'static str;
    /// n_0, the length of φ(s).
    fn observation_size(&self) -> usize;
    fn num_actions(&self) -> usize;
    /// The actions' names, in index order (for charts and exports).
    fn action_names(&self) -> Vec<&'static str>;
    /// Starts a new episode (drawing its start state from `rng`).
    fn reset(&mut self, rng: &mut LabRng);
    /// Writes φ(s) of the current state into `out` (length `observation_size`).
    fn observe(&self, out: &mut [f64]);
    /// Takes action `action` (< `num_actions`) from the current state.
    fn step(&mut self, action: usize, rng: &mut LabRng) -> Outcome;
}

/// Why a deep learner could not be built or a file not be used.
#[derive(Debug, Error, Clone, PartialEq)]
pub enum DeepError {
    #[error("{name} = {value} is out of range: {expected}")]
    Setting {
        name: &'static str,
        value: f64,
        expected: &'static str,
    },
    #[error("network: {0}")]
    Network(#[from] NnError),
    #[error("the network takes {got_inputs} inputs and gives {got_outputs} outputs, but this task needs {inputs} and {outputs}")]
    NetworkShape {
        got_inputs: usize,
        got_outputs: usize,
        inputs: usize,
        outputs: usize,
    },
    #[error("bad cart-pole parameter: {0}")]
    CartPole(#[from] crate::cartpole::ParamsError),
}

/// Checks a setting against a range, with a message in the user's words.
pub(crate) fn check(name: &'static str, value: f64, ok: bool, expected: &'static str) -> Result<(), DeepError> {
    if ok && value.is_finite() {
        Ok(())
    } else {
        Err(DeepError::Setting { name, value, expected })
    }
}

/// The hidden layers of a network and their activation.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Architecture {
    /// Units per hidden layer, input side first (may be empty: linear).
    pub hidden: Vec<usize>,
    pub activation: Activation,
}

impl Architecture {
    pub fn validate(&self) -> Result<(), DeepError> {
        if self.hidden.len() > 8 {
            return Err(DeepError::Setting {
                name: "hidden layers",
                value: self.hidden.len() as f64,
                expected: "at most 8",
            });
        }
        for &h in &self.hidden {
            check("hidden units", h as f64, (1..=1024).contains(&h), "1 to 1024 per layer")?;
        }
        Ok(())
    }

    /// [inputs, hidden…, outputs].
    pub fn sizes(&self, inputs: usize, outputs: usize) -> Vec<usize> {
        let mut s = vec![inputs];
        s.extend(&self.hidden);
        s.push(outputs);
        s
    }
}

/// How an episode went, for the learning curves.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct EpisodeStats {
    /// Σ_t r_t (undiscounted).
    #[serde(rename = "return")]
    pub return_: f64,
    /// Steps.
    pub length: usize,
    /// Ended in a terminal state (else truncated).
    pub terminated: bool,
    /// Mean loss of the gradient steps made during the episode (`None` if
    /// none were made).
    pub mean_loss: Option<f64>,
    /// Mean over the episode's states of max_a Q(s, a) (DQN), or of the
    /// baseline's V(s) (REINFORCE with a baseline); 0 otherwise.
    pub mean_value: f64,
    /// ε at the episode's last step (DQN; 0 for REINFORCE).
    pub epsilon: f64,
    /// Environment steps taken by the end of this episode (all episodes).
    pub end_step: u64,
}

/// The first index of the largest value (ties to the lowest index, as the
/// gridworld's Up, Right, Down, Left order).
pub fn arg_max(values: &[f64]) -> usize {
    let mut best = 0;
    for (i, v) in values.iter().enumerate() {
        if *v > values[best] {
            best = i;
        }
    }
    best
}

/// One greedy (or any policy's) episode played out, for watching it.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Rollout {
    /// φ(s_0) … φ(s_T).
    pub observations: Vec<Vec<f64>>,
    /// a_0 … a_{T−1}.
    pub actions: Vec<usize>,
    pub rewards: Vec<f64>,
    pub terminated: bool,
}

impl Rollout {
    pub fn total_reward(&self) -> f64 {
        self.rewards.iter().sum()
    }
}

/// Plays one episode of `env` (from a reset drawn from `rng`) choosing
/// actions with `policy`, for at most `max_steps` steps.
pub fn play<E: Environment>(
    env: &mut E,
    rng: &mut LabRng,
    max_steps: usize,
    mut policy: impl FnMut(&[f64]) -> usize,
) -> Rollout {
    env.reset(rng);
    let mut obs = vec![0.0; env.observation_size()];
    env.observe(&mut obs);
    let mut rollout = Rollout {
        observations: vec![obs.clone()],
        actions: Vec::new(),
        rewards: Vec::new(),
        terminated: false,
    };
    for _ in 0..max_steps {
        let a = policy(&obs);
        let out = env.step(a, rng);
        env.observe(&mut obs);
        rollout.actions.push(a);
        rollout.rewards.push(out.reward);
        rollout.observations.push(obs.clone());
        if out.done() {
            rollout.terminated = out.terminated;
            break;
        }
    }
    rollout
}
