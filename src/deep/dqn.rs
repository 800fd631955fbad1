//! Deep Q-learning with experience replay: the Dresden lecture's
//! Algorithm 1 (Mnih et al. 2013), with the two fixes students meet next
//! (Mnih et al. 2015): a target network and a clipped error.
//!
//! ```text
//! initialise replay memory D to capacity N
//! initialise Q(·; θ) with random weights; target network θ⁻ ← θ
//! for each episode: observe φ_1 = φ(s_1)
//!   for t = 1, 2, …:
//!     with probability ε_t a random a_t, otherwise a_t = argmax_a Q(φ_t, a; θ)
//!     take a_t, observe r_t and φ_{t+1}; store (φ_t, a_t, r_t, φ_{t+1}, terminal) in D
//!     every `train_every` steps, once |D| ≥ `learning_starts`, `gradient_steps` times:
//!       sample a minibatch of B transitions j from D
//!       y_j = r_j                                     if φ_{j+1} is terminal
//!       y_j = r_j + γ max_a' Q(φ_{j+1}, a'; θ⁻)       otherwise
//!             (double DQN: r_j + γ Q(φ_{j+1}, argmax_a' Q(φ_{j+1}, a'; θ); θ⁻))
//!       a gradient step on (1/B) Σ_j ℓ(Q(φ_j, a_j; θ), y_j)   (ℓ: squared error, or Huber)
//!       clip ‖∇‖ to `gradient_clip`; Adam
//!       every C gradient steps: θ⁻ ← θ
//! ```
//!
//! ε_t decays linearly from `epsilon.start` to `epsilon.end` over the first
//! `epsilon.steps` environment steps. An episode cut off by a step limit is
//! not terminal (its target bootstraps). With `target_sync` = 1 and the
//! squared error, this is Algorithm 1 as printed (θ⁻ = θ at every step).
//!
//! The draws, in order, per step: the episode's start state (when one
//! begins), the ε-greedy draw (and the random action), the environment's
//! own draws, then the minibatch indices. All from the learner's
//! [`LabRng`], so a config (seed included) gives one run whatever the
//! chunking, on every platform.

use super::replay::ReplayMemory;
use super::{arg_max, check, play, Architecture, DeepError, Environment, EpisodeStats, Outcome, Rollout};
use crate::nn::{Activation, Gradients, Loss, Network, Optimizer, OptimizerConfig, Trace};
use crate::rng::{below, unit, LabRng};
use serde::{Deserialize, Serialize};

/// Largest replay capacity accepted.
pub const MAX_REPLAY: usize = 10_000_000;
/// Largest minibatch accepted.
pub const MAX_BATCH: usize = 4096;

/// ε decaying linearly over environment steps: ε_t = start + (end − start) · min(t, T)/T.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct EpsilonDecay {
    pub start: f64,
    pub end: f64,
    /// T, steps over which ε falls (0: ε = end from the start).
    pub steps: u64,
}

impl EpsilonDecay {
    /// ε after `t` environment steps.
    pub fn at(&self, t: u64) -> f64 {
        if self.steps == 0 || t >= self.steps {
            return self.end;
        }
        self.start + (self.end - self.start) * (t as f64 / self.steps as f64)
    }
}

/// Every hyper-parameter of DQN.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct DqnConfig {
    /// The hidden layers of Q(·; θ) (the output layer is linear, one unit per action).
    pub network: Architecture,
    /// Adam's step size α.
    pub learning_rate: f64,
    /// γ in [0, 1].
    pub discount: f64,
    /// B, transitions per minibatch.
    pub batch_size: usize,
    /// N, the replay memory's capacity.
    pub replay_capacity: usize,
    /// No gradient steps until D holds this many transitions.
    pub learning_starts: usize,
    /// Environment steps between training rounds (1: after every step, as in Algorithm 1).
    pub train_every: usize,
    /// Gradient steps per training round.
    pub gradient_steps: usize,
    /// C: θ⁻ ← θ every C gradient steps (1: no separate target network).
    pub target_sync: usize,
    pub epsilon: EpsilonDecay,
    pub loss: Loss,
    /// Rescale ∇ to this global norm when longer (`None`: no clipping).
    pub gradient_clip: Option<f64>,
    /// Double DQN's target (van Hasselt et al. 2016).
    pub double: bool,
    pub seed: u64,
}

impl Default for DqnConfig {
    /// The cart-pole defaults ([`DqnConfig::cartpole`]).
    fn default() -> Self {
        DqnConfig::cartpole()
    }
}

impl DqnConfig {
    /// Tuned for the cart-pole with `examples/deep_learning.rs` (see the
    /// README's table): one hidden layer of 128 ReLU units, Adam α = 10⁻³,
    /// γ = 0.99, B = 64, N = 50 000, learning from 1000 transitions, one
    /// gradient step per environment step, C = 500, ε from 1 to 0.02 over
    /// 10 000 steps, Huber loss, ‖∇‖ ≤ 10, double DQN.
    pub fn cartpole() -> DqnConfig {
        DqnConfig {
            network: Architecture {
                hidden: vec![128],
                activation: Activation::Relu,
            },
            learning_rate: 1e-3,
            discount: 0.99,
            batch_size: 64,
            replay_capacity: 50_000,
            learning_starts: 1000,
            train_every: 1,
            gradient_steps: 1,
            target_sync: 500,
            epsilon: EpsilonDecay {
                start: 1.0,
                end: 0.02,
                steps: 10_000,
            },
            loss: Loss::Huber { delta: 1.0 },
            gradient_clip: Some(10.0),
            double: true,
            seed: 0,
        }
    }

    /// For Catch: one hidden layer of 64 ReLU units on the 50 pixels,
    /// γ = 0.99, ε from 1 to 0.05 over 2000 steps (≈ 220 games).
    pub fn catch() -> DqnConfig {
        DqnConfig {
            network: Architecture {
                hidden: vec![64],
                activation: Activation::Relu,
            },
            learning_rate: 1e-3,
            discount: 0.99,
            batch_size: 32,
            replay_capacity: 10_000,
            learning_starts: 200,
            train_every: 1,
            gradient_steps: 1,
            target_sync: 100,
            epsilon: EpsilonDecay {
                start: 1.0,
                end: 0.05,
                steps: 2000,
            },
            loss: Loss::Huber { delta: 1.0 },
            gradient_clip: Some(10.0),
            double: false,
            seed: 0,
        }
    }

    /// For a gridworld layout with discount γ: one hidden layer of 64 ReLU
    /// units, ε from 1 to 0.1 over 5000 steps.
    pub fn gridworld(discount: f64) -> DqnConfig {
        DqnConfig {
            network: Architecture {
                hidden: vec![64],
                activation: Activation::Relu,
            },
            learning_rate: 1e-3,
            discount,
            batch_size: 32,
            replay_capacity: 10_000,
            learning_starts: 200,
            train_every: 1,
            gradient_steps: 1,
            target_sync: 200,
            epsilon: EpsilonDecay {
                start: 1.0,
                end: 0.1,
                steps: 5000,
            },
            loss: Loss::Huber { delta: 1.0 },
            gradient_clip: Some(10.0),
            double: false,
            seed: 0,
        }
    }

    pub fn validate(&self) -> Result<(), DeepError> {
        self.network.validate()?;
        let lr = self.learning_rate;
        check("learning rate α", lr, lr > 0.0 && lr <= 1.0, "it must lie in (0, 1]")?;
        let g = self.discount;
        check("discount γ", g, (0.0..=1.0).contains(&g), "it must lie in [0, 1]")?;
        let b = self.batch_size;
        check(
            "minibatch size",
            b as f64,
            (1..=MAX_BATCH).contains(&b),
            "it must lie in 1..=4096",
        )?;
        let n = self.replay_capacity;
        check(
            "replay capacity N",
            n as f64,
            (1..=MAX_REPLAY).contains(&n),
            "it must lie in 1..=10000000",
        )?;
        check(
            "learning starts",
            self.learning_starts as f64,
            self.learning_starts <= MAX_REPLAY,
            "at most 10000000",
        )?;
        check(
            "train every",
            self.train_every as f64,
            (1..=1_000_000).contains(&self.train_every),
            "it must lie in 1..=1000000 steps",
        )?;
        check(
            "gradient steps",
            self.gradient_steps as f64,
            (1..=10_000).contains(&self.gradient_steps),
            "it must lie in 1..=10000",
        )?;
        check(
            "target sync C",
            self.target_sync as f64,
            (1..=10_000_000).contains(&self.target_sync),
            "it must lie in 1..=10000000 gradient steps",
        )?;
        let e = self.epsilon;
        check(
            "ε start",
            e.start,
            (0.0..=1.0).contains(&e.start),
            "it must lie in [0, 1]",
        )?;
        check("ε end", e.end, (0.0..=1.0).contains(&e.end), "it must lie in [0, 1]")?;
        if let Loss::Huber { delta } = self.loss {
            check("Huber δ", delta, delta > 0.0, "it must be positive")?;
        }
        if let Some(c) = self.gradient_clip {
            check("gradient clip", c, c > 0.0, "it must be positive")?;
        }
        Ok(())
    }
}

/// The last minibatch: which transitions were replayed and how far off Q was.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct Minibatch {
    /// Slots of the replay memory (with repeats: drawn with replacement).
    pub indices: Vec<usize>,
    /// y_j.
    pub targets: Vec<f64>,
    /// Q(φ_j, a_j; θ) before the step.
    pub predictions: Vec<f64>,
    /// The TD errors δ_j = y_j − Q(φ_j, a_j; θ).
    pub td_errors: Vec<f64>,
    /// (1/B) Σ_j ℓ(Q, y).
    pub loss: f64,
    /// ‖∇‖ before clipping.
    pub gradient_norm: f64,
}

/// A copy θ⁻ ← θ.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub struct TargetSync {
    /// Environment steps taken when it happened.
    pub step: u64,
    /// Gradient steps made by then.
    pub gradient_step: u64,
    /// The episode in progress (0-based).
    pub episode: usize,
}

/// What one [`Dqn::step`] did.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DqnStep {
    pub action: usize,
    /// A random ε action (else greedy).
    pub explored: bool,
    pub epsilon: f64,
    pub outcome: Outcome,
    /// Gradient steps made after this step.
    pub gradient_steps: usize,
    /// θ⁻ ← θ happened in them.
    pub synced: bool,
    /// Set when this step ended an episode.
    pub end: Option<EpisodeStats>,
}

/// A DQN agent with its environment, networks, memory and random numbers.
#[derive(Debug, Clone)]
pub struct Dqn<E> {
    env: E,
    config: DqnConfig,
    online: Network,
    target: Network,
    optimizer: Optimizer,
    replay: ReplayMemory,
    rng: LabRng,
    // The running episode.
    in_episode: bool,
    observation: Vec<f64>,
    next_observation: Vec<f64>,
    episode_return: f64,
    episode_discounted: f64,
    discount_power: f64,
    episode_length: usize,
    episode_loss: f64,
    episode_losses: usize,
    episode_value: f64,
    // Counters and records.
    steps: u64,
    gradient_steps: u64,
    episodes: Vec<EpisodeStats>,
    discounted_returns: Vec<f64>,
    syncs: Vec<TargetSync>,
    last_batch: Option<Minibatch>,
    // Scratch.
    trace: Trace,
    target_trace: Trace,
    grads: Gradients,
    batch: Vec<usize>,
}

impl<E: Environment> Dqn<E> {
    /// A fresh agent: Q(·; θ) drawn from the config's seed, θ⁻ = θ, D empty.
    pub fn new(env: E, config: DqnConfig) -> Result<Dqn<E>, DeepError> {
        config.validate()?;
        let mut rng = LabRng::new(config.seed);
        let sizes = config.network.sizes(env.observation_size(), env.num_actions());
        let online = Network::new(&sizes, config.network.activation, Activation::Identity, &mut rng)?;
        Self::with_network(env, config, online, rng)
    }

    fn with_network(env: E, config: DqnConfig, online: Network, rng: LabRng) -> Result<Dqn<E>, DeepError> {
        let optimizer = Optimizer::new(OptimizerConfig::adam(config.learning_rate), &online)?;
        let n = env.observation_size();
        Ok(Dqn {
            replay: ReplayMemory::new(config.replay_capacity, n),
            target: online.clone(),
            trace: online.trace(),
            target_trace: online.trace(),
            grads: Gradients::zeros(&online),
            online,
            optimizer,
            rng,
            in_episode: false,
            observation: vec![0.0; n],
            next_observation: vec![0.0; n],
            episode_return: 0.0,
            episode_discounted: 0.0,
            discount_power: 1.0,
            episode_length: 0,
            episode_loss: 0.0,
            episode_losses: 0,
            episode_value: 0.0,
            steps: 0,
            gradient_steps: 0,
            episodes: Vec::new(),
            discounted_returns: Vec::new(),
            syncs: Vec::new(),
            last_batch: None,
            batch: Vec::with_capacity(config.batch_size),
            config,
            env,
        })
    }

    pub fn env(&self) -> &E {
        &self.env
    }
    pub fn config(&self) -> &DqnConfig {
        &self.config
    }
    /// Q(·; θ).
    pub fn network(&self) -> &Network {
        &self.online
    }
    /// Q(·; θ⁻).
    pub fn target_network(&self) -> &Network {
        &self.target
    }
    /// D.
    pub fn replay(&self) -> &ReplayMemory {
        &self.replay
    }
    /// The last minibatch replayed (`None` before the first gradient step).
    pub fn last_batch(&self) -> Option<&Minibatch> {
        self.last_batch.as_ref()
    }
    /// Every completed episode, in order.
    pub fn episodes(&self) -> &[EpisodeStats] {
        &self.episodes
    }
    /// Σ_t γ^t r_t of every completed episode (for a gridworld: G as the
    /// tabular learners report it).
    pub fn discounted_returns(&self) -> &[f64] {
        &self.discounted_returns
    }
    /// Every θ⁻ ← θ so far.
    pub fn target_syncs(&self) -> &[TargetSync] {
        &self.syncs
    }
    /// Environment steps taken.
    pub fn steps(&self) -> u64 {
        self.steps
    }
    pub fn gradient_steps(&self) -> u64 {
        self.gradient_steps
    }
    /// ε of the next step.
    pub fn epsilon(&self) -> f64 {
        self.config.epsilon.at(self.steps)
    }
    /// φ of the current state, while an episode runs.
    pub fn observation(&self) -> Option<&[f64]> {
        self.in_episode.then_some(&self.observation[..])
    }
    /// Steps taken in the running episode.
    pub fn episode_steps(&self) -> usize {
        if self.in_episode {
            self.episode_length
        } else {
            0
        }
    }

    /// Q(φ, ·; θ) for any input (a picture of the learned values).
    pub fn q_values(&self, observation: &[f64]) -> Vec<f64> {
        self.online.output(observation).unwrap_or_default()
    }

    /// argmax_a Q(φ, a; θ), ties to the lowest index.
    pub fn greedy_action(&self, observation: &[f64]) -> usize {
        arg_max(&self.q_values(observation))
    }

    /// Replaces Q(·; θ) and θ⁻ by `network` (an imported file) and restarts
    /// Adam's moments; the memory and the records stay.
    pub fn set_network(&mut self, network: Network) -> Result<(), DeepError> {
        network.validate()?;
        let (inputs, outputs) = (self.env.observation_size(), self.env.num_actions());
        if network.inputs() != inputs || network.outputs() != outputs {
            return Err(DeepError::NetworkShape {
                got_inputs: network.inputs(),
                got_outputs: network.outputs(),
                inputs,
                outputs,
            });
        }
        self.optimizer = Optimizer::new(OptimizerConfig::adam(self.config.learning_rate), &network)?;
        self.trace = network.trace();
        self.target_trace = network.trace();
        self.grads = Gradients::zeros(&network);
        self.target = network.clone();
        self.online = network;
        Ok(())
    }

    /// One environment step of Algorithm 1 (and the training it triggers).
    pub fn step(&mut self) -> DqnStep {
        if !self.in_episode {
            self.env.reset(&mut self.rng);
            self.env.observe(&mut self.observation);
            self.in_episode = true;
            self.episode_return = 0.0;
            self.episode_discounted = 0.0;
            self.discount_power = 1.0;
            self.episode_length = 0;
            self.episode_loss = 0.0;
            self.episode_losses = 0;
            self.episode_value = 0.0;
        }
        let epsilon = self.epsilon();
        let explore = unit(&mut self.rng) < epsilon;
        let random_action = if explore {
            Some(below(&mut self.rng, self.env.num_actions()))
        } else {
            None
        };
        let q = self.online.forward(&self.observation, &mut self.trace);
        let greedy = arg_max(q);
        self.episode_value += q[greedy];
        let action = random_action.unwrap_or(greedy);

        let outcome = self.env.step(action, &mut self.rng);
        self.env.observe(&mut self.next_observation);
        self.replay.push(
            &self.observation,
            action,
            outcome.reward,
            &self.next_observation,
            outcome.terminated,
        );
        std::mem::swap(&mut self.observation, &mut self.next_observation);
        self.steps += 1;
        self.episode_length += 1;
        self.episode_return += outcome.reward;
        self.episode_discounted += self.discount_power * outcome.reward;
        self.discount_power *= self.config.discount;

        let mut made = 0;
        let mut synced = false;
        if self.replay.len() >= self.config.learning_starts.max(1)
            && self.steps.is_multiple_of(self.config.train_every as u64)
        {
            for _ in 0..self.config.gradient_steps {
                synced |= self.gradient_step();
                made += 1;
            }
        }

        let end = if outcome.done() {
            self.in_episode = false;
            let stats = EpisodeStats {
                return_: self.episode_return,
                length: self.episode_length,
                terminated: outcome.terminated,
                mean_loss: (self.episode_losses > 0).then(|| self.episode_loss / self.episode_losses as f64),
                mean_value: self.episode_value / self.episode_length as f64,
                epsilon,
                end_step: self.steps,
            };
            self.episodes.push(stats);
            self.discounted_returns.push(self.episode_discounted);
            Some(stats)
        } else {
            None
        };
        DqnStep {
            action,
            explored: explore,
            epsilon,
            outcome,
            gradient_steps: made,
            synced,
            end,
        }
    }

    /// One minibatch update; returns whether θ⁻ was synced.
    fn gradient_step(&mut self) -> bool {
        let b = self.config.batch_size;
        self.replay.sample_into(b, &mut self.rng, &mut self.batch);
        self.grads.clear();
        let gamma = self.config.discount;
        let loss = self.config.loss;
        // The last record's buffers are reused: no allocation per step.
        let mut record = self.last_batch.take().unwrap_or_default();
        record.indices.clone_from(&self.batch);
        for column in [&mut record.targets, &mut record.predictions, &mut record.td_errors] {
            column.clear();
            column.reserve(b);
        }
        record.loss = 0.0;
        let mut output_gradient = vec![0.0; self.env.num_actions()];
        for &slot in &self.batch {
            let Some(t) = self.replay.get(slot) else {
                continue; // invariant: sampled slots are stored
            };
            let y = if t.terminal {
                t.reward
            } else {
                let next = if self.config.double {
                    let a_star = arg_max(self.online.forward(t.next_state, &mut self.target_trace));
                    self.target.forward(t.next_state, &mut self.target_trace)[a_star]
                } else {
                    let q_next = self.target.forward(t.next_state, &mut self.target_trace);
                    q_next.iter().copied().fold(f64::NEG_INFINITY, f64::max)
                };
                t.reward + gamma * next
            };
            let q = self.online.forward(t.state, &mut self.trace)[t.action];
            record.loss += loss.value(q, y);
            output_gradient.fill(0.0);
            output_gradient[t.action] = loss.gradient(q, y) / b as f64;
            self.online.backward(&mut self.trace, &output_gradient, &mut self.grads);
            record.targets.push(y);
            record.predictions.push(q);
            record.td_errors.push(y - q);
        }
        record.loss /= b as f64;
        record.gradient_norm = match self.config.gradient_clip {
            Some(c) => self.grads.clip_norm(c),
            None => self.grads.norm(),
        };
        self.optimizer.step(&mut self.online, &self.grads);
        self.gradient_steps += 1;
        self.episode_loss += record.loss;
        self.episode_losses += 1;
        self.last_batch = Some(record);
        if self.gradient_steps.is_multiple_of(self.config.target_sync as u64) {
            self.target.copy_from(&self.online);
            self.syncs.push(TargetSync {
                step: self.steps,
                gradient_step: self.gradient_steps,
                episode: self.episodes.len(),
            });
            return true;
        }
        false
    }

    /// Runs `n` environment steps (a UI's chunk); returns how many episodes
    /// ended in them.
    pub fn train_steps(&mut self, n: usize) -> usize {
        (0..n).filter(|_| self.step().end.is_some()).count()
    }

    /// Runs until `n` more episodes have ended (finishing the running one
    /// first counts as one); returns their stats.
    pub fn train_episodes(&mut self, n: usize) -> &[EpisodeStats] {
        let first = self.episodes.len();
        while self.episodes.len() < first + n {
            self.step();
        }
        &self.episodes[first..]
    }

    /// Plays one greedy episode on a copy of the environment (to watch it),
    /// from a start drawn from `rng` (not the learner's), for at most
    /// `max_steps` steps.
    pub fn greedy_rollout(&self, rng: &mut LabRng, max_steps: usize) -> Rollout
    where
        E: Clone,
    {
        let mut env = self.env.clone();
        let net = &self.online;
        let mut trace = net.trace();
        play(&mut env, rng, max_steps, |obs| arg_max(net.forward(obs, &mut trace)))
    }

    /// The greedy policy's episodes from starts drawn from `rng`: one
    /// [`Rollout`] summary (return, length) per episode.
    pub fn evaluate(&self, episodes: usize, rng: &mut LabRng, max_steps: usize) -> Vec<EpisodeSummary>
    where
        E: Clone,
    {
        let mut env = self.env.clone();
        let net = &self.online;
        let mut trace = net.trace();
        (0..episodes)
            .map(|_| {
                let r = play(&mut env, rng, max_steps, |obs| arg_max(net.forward(obs, &mut trace)));
                EpisodeSummary {
                    return_: r.total_reward(),
                    length: r.actions.len(),
                }
            })
            .collect()
    }
}

/// The return and length of one evaluation episode.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct EpisodeSummary {
    #[serde(rename = "return")]
    pub return_: f64,
    pub length: usize,
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::deep::Catch;

    #[test]
    fn the_same_seed_gives_the_same_run_whatever_the_chunks() {
        let config = DqnConfig {
            learning_starts: 50,
            ..DqnConfig::catch()
        };
        let mut a = Dqn::new(Catch::new(), config.clone()).unwrap();
        let mut b = Dqn::new(Catch::new(), config).unwrap();
        a.train_steps(500);
        for _ in 0..50 {
            b.train_steps(10);
        }
        assert_eq!(a.episodes(), b.episodes());
        assert!(a.network() == b.network());
        assert_eq!(a.last_batch(), b.last_batch());
        assert!(a.replay() == b.replay());
        assert!(a.gradient_steps() > 0);
    }

    #[test]
    fn target_network_syncs_every_c_gradient_steps() {
        let config = DqnConfig {
            learning_starts: 10,
            target_sync: 8,
            ..DqnConfig::catch()
        };
        let mut dqn = Dqn::new(Catch::new(), config).unwrap();
        dqn.train_steps(100);
        let syncs = dqn.target_syncs();
        // Gradient steps start at step 10 (|D| = 10): 91 of them, 11 syncs.
        assert_eq!(dqn.gradient_steps(), 91);
        assert_eq!(syncs.len(), 11);
        assert!(syncs
            .iter()
            .enumerate()
            .all(|(k, s)| s.gradient_step == 8 * (k as u64 + 1)));
        assert_eq!(syncs[0].step, 17);
        // Between syncs θ⁻ lags θ; right after one they are equal.
        assert!(dqn.network() != dqn.target_network());
        let mut d2 = Dqn::new(
            Catch::new(),
            DqnConfig {
                learning_starts: 10,
                target_sync: 1,
                ..DqnConfig::catch()
            },
        )
        .unwrap();
        d2.train_steps(30);
        assert!(d2.network() == d2.target_network());
    }

    #[test]
    fn the_minibatch_targets_follow_the_equations() {
        let config = DqnConfig {
            learning_starts: 20,
            ..DqnConfig::catch()
        };
        let mut dqn = Dqn::new(Catch::new(), config).unwrap();
        dqn.train_steps(19);
        assert!(dqn.last_batch().is_none());
        // Record θ⁻ before the step that trains, then check y_j by hand.
        let target = dqn.target_network().clone();
        dqn.train_steps(1);
        let batch = dqn.last_batch().unwrap().clone();
        assert_eq!(batch.indices.len(), 32);
        for (k, &slot) in batch.indices.iter().enumerate() {
            let t = dqn.replay().get(slot).unwrap();
            let y = if t.terminal {
                t.reward
            } else {
                let q = target.output(t.next_state).unwrap();
                t.reward + 0.99 * q.iter().copied().fold(f64::NEG_INFINITY, f64::max)
            };
            assert_eq!(batch.targets[k], y);
            assert_eq!(batch.td_errors[k], batch.targets[k] - batch.predictions[k]);
        }
    }

    #[test]
    fn bad_settings_and_networks_are_errors() {
        for bad in [
            DqnConfig {
                learning_rate: 0.0,
                ..DqnConfig::catch()
            },
            DqnConfig {
                discount: 1.5,
                ..DqnConfig::catch()
            },
            DqnConfig {
                batch_size: 0,
                ..DqnConfig::catch()
            },
            DqnConfig {
                target_sync: 0,
                ..DqnConfig::catch()
            },
        ] {
            assert!(Dqn::new(Catch::new(), bad).is_err());
        }
        let mut dqn = Dqn::new(Catch::new(), DqnConfig::catch()).unwrap();
        let wrong = Network::new(&[4, 8, 2], Activation::Relu, Activation::Identity, &mut LabRng::new(0)).unwrap();
        let err = dqn.set_network(wrong).unwrap_err().to_string();
        assert!(err.contains("needs 50 and 3"), "{err}");
    }
}
