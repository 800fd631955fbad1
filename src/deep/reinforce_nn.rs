//! REINFORCE with a network policy (the Dresden lecture's "learn π(a|s)
//! directly, e.g. via neural network") and an optional learned baseline.
//!
//! ```text
//! π_θ(a|s) = softmax(z(φ(s); θ))_a          z: a network with one linear output per action
//! collect an episode s_0, a_0, r_0, …, s_{T−1}, a_{T−1}, r_{T−1} by sampling a_t ~ π_θ(·|s_t)
//! G_t = Σ_{k≥t} γ^{k−t} r_k                 (the return from step t: "reward to go")
//! A_t = G_t − b(s_t)                        (b = V(φ(s); w), a value network, or b = 0)
//! θ ← θ + α (1/T) Σ_t A_t ∇_θ log π_θ(a_t|s_t),   ∇_z log π(a|s) = e_a − π(·|s)
//! w ← w − α_b (1/T) Σ_t ∇_w (V(φ(s_t); w) − G_t)²
//! ```
//!
//! The lecture writes the update with r_t; using the return from t on
//! (Williams 1992; Sutton & Barto §13.3) drops the rewards that came before
//! a_t, which a_t could not have caused, and lowers the variance. With
//! `standardise` the A_t of an update are shifted and scaled to mean 0 and
//! standard deviation 1 (as the linear [`crate::cartpole::Reinforce`] does
//! by default). The step is Adam's on −(1/T) Σ_t A_t log π_θ(a_t|s_t), over
//! `episodes_per_update` episodes at a time.
//!
//! Draws, in order: the episode's start, then per step one [`unit`] for the
//! action (inverse CDF over π) and the environment's own draws.

use super::{arg_max, check, play, Architecture, DeepError, Environment, EpisodeStats, Rollout};
use crate::nn::{softmax, Activation, Gradients, Network, Optimizer, OptimizerConfig, Trace};
use crate::rng::{unit, LabRng};
use serde::{Deserialize, Serialize};

/// The learned baseline's settings.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct BaselineConfig {
    pub network: Architecture,
    /// Adam's step size for the value network.
    pub learning_rate: f64,
}

/// Every hyper-parameter of REINFORCE with a network.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ReinforceNnConfig {
    /// The policy network's hidden layers.
    pub network: Architecture,
    /// Adam's step size α for the policy.
    pub learning_rate: f64,
    /// γ in [0, 1].
    pub discount: f64,
    /// A learned V(s) as the baseline (`None`: b = 0).
    pub baseline: Option<BaselineConfig>,
    /// Shift and scale the A_t of an update to mean 0, standard deviation 1.
    pub standardise: bool,
    /// Episodes per update.
    pub episodes_per_update: usize,
    /// Rescale ∇ to this global norm when longer.
    pub gradient_clip: Option<f64>,
    pub seed: u64,
}

impl Default for ReinforceNnConfig {
    fn default() -> Self {
        ReinforceNnConfig::cartpole()
    }
}

impl ReinforceNnConfig {
    /// Tuned for the cart-pole with `examples/deep_learning.rs`.
    pub fn cartpole() -> ReinforceNnConfig {
        ReinforceNnConfig {
            network: Architecture {
                hidden: vec![32],
                activation: Activation::Relu,
            },
            learning_rate: 0.01,
            discount: 0.99,
            baseline: Some(BaselineConfig {
                network: Architecture {
                    hidden: vec![32],
                    activation: Activation::Relu,
                },
                learning_rate: 0.01,
            }),
            standardise: true,
            episodes_per_update: 1,
            gradient_clip: Some(10.0),
            seed: 0,
        }
    }

    /// For Catch (the 50 pixels in, 3 actions out).
    pub fn catch() -> ReinforceNnConfig {
        ReinforceNnConfig {
            network: Architecture {
                hidden: vec![32],
                activation: Activation::Relu,
            },
            learning_rate: 0.005,
            discount: 0.99,
            baseline: Some(BaselineConfig {
                network: Architecture {
                    hidden: vec![32],
                    activation: Activation::Relu,
                },
                learning_rate: 0.005,
            }),
            standardise: false,
            episodes_per_update: 4,
            gradient_clip: Some(10.0),
            seed: 0,
        }
    }

    pub fn validate(&self) -> Result<(), DeepError> {
        self.network.validate()?;
        let lr = self.learning_rate;
        check("learning rate α", lr, lr > 0.0 && lr <= 1.0, "it must lie in (0, 1]")?;
        let g = self.discount;
        check("discount γ", g, (0.0..=1.0).contains(&g), "it must lie in [0, 1]")?;
        let e = self.episodes_per_update;
        check(
            "episodes per update",
            e as f64,
            (1..=10_000).contains(&e),
            "it must lie in 1..=10000",
        )?;
        if let Some(b) = &self.baseline {
            b.network.validate()?;
            let lr = b.learning_rate;
            check(
                "baseline learning rate",
                lr,
                lr > 0.0 && lr <= 1.0,
                "it must lie in (0, 1]",
            )?;
        }
        if let Some(c) = self.gradient_clip {
            check("gradient clip", c, c > 0.0, "it must be positive")?;
        }
        Ok(())
    }
}

/// One collected episode.
#[derive(Debug, Clone, PartialEq, Default)]
struct Episode {
    /// φ(s_t), concatenated.
    observations: Vec<f64>,
    actions: Vec<usize>,
    rewards: Vec<f64>,
}

/// REINFORCE's agent: the policy (and baseline) networks, the environment
/// and the random numbers.
#[derive(Debug, Clone)]
pub struct ReinforceNn<E> {
    env: E,
    config: ReinforceNnConfig,
    policy: Network,
    policy_optimizer: Optimizer,
    baseline: Option<(Network, Optimizer)>,
    rng: LabRng,
    pending: Vec<Episode>,
    episodes: Vec<EpisodeStats>,
    steps: u64,
    updates: u64,
    last_loss: Option<f64>,
    trace: Trace,
}

impl<E: Environment> ReinforceNn<E> {
    pub fn new(env: E, config: ReinforceNnConfig) -> Result<ReinforceNn<E>, DeepError> {
        config.validate()?;
        let mut rng = LabRng::new(config.seed);
        let (n, k) = (env.observation_size(), env.num_actions());
        let policy = Network::new(
            &config.network.sizes(n, k),
            config.network.activation,
            Activation::Identity,
            &mut rng,
        )?;
        let policy_optimizer = Optimizer::new(OptimizerConfig::adam(config.learning_rate), &policy)?;
        let baseline = match &config.baseline {
            Some(b) => {
                let v = Network::new(
                    &b.network.sizes(n, 1),
                    b.network.activation,
                    Activation::Identity,
                    &mut rng,
                )?;
                let opt = Optimizer::new(OptimizerConfig::adam(b.learning_rate), &v)?;
                Some((v, opt))
            }
            None => None,
        };
        Ok(ReinforceNn {
            trace: policy.trace(),
            env,
            config,
            policy,
            policy_optimizer,
            baseline,
            rng,
            pending: Vec::new(),
            episodes: Vec::new(),
            steps: 0,
            updates: 0,
            last_loss: None,
        })
    }

    pub fn env(&self) -> &E {
        &self.env
    }
    pub fn config(&self) -> &ReinforceNnConfig {
        &self.config
    }
    /// The policy network (its outputs are the logits z).
    pub fn network(&self) -> &Network {
        &self.policy
    }
    /// The value network of the baseline, if any.
    pub fn baseline(&self) -> Option<&Network> {
        self.baseline.as_ref().map(|(v, _)| v)
    }
    pub fn episodes(&self) -> &[EpisodeStats] {
        &self.episodes
    }
    pub fn steps(&self) -> u64 {
        self.steps
    }
    /// Policy updates made.
    pub fn updates(&self) -> u64 {
        self.updates
    }

    /// π(·|φ) for any input.
    pub fn probabilities(&self, observation: &[f64]) -> Vec<f64> {
        softmax(&self.policy.output(observation).unwrap_or_default())
    }
    /// V(φ) of the baseline (`None` without one).
    pub fn value(&self, observation: &[f64]) -> Option<f64> {
        self.baseline().and_then(|v| v.output(observation).ok()).map(|o| o[0])
    }
    /// argmax_a π(a|φ).
    pub fn greedy_action(&self, observation: &[f64]) -> usize {
        arg_max(&self.policy.output(observation).unwrap_or_default())
    }

    /// Replaces the policy network (an imported file); Adam restarts.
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
        self.policy_optimizer = Optimizer::new(OptimizerConfig::adam(self.config.learning_rate), &network)?;
        self.trace = network.trace();
        self.policy = network;
        Ok(())
    }

    /// Plays and learns from one episode; returns its stats.
    fn train_one(&mut self) -> EpisodeStats {
        let n = self.env.observation_size();
        let mut episode = Episode::default();
        let mut obs = vec![0.0; n];
        self.env.reset(&mut self.rng);
        self.env.observe(&mut obs);
        let terminated = loop {
            let logits = self.policy.forward(&obs, &mut self.trace);
            let probs = softmax(logits);
            let u = unit(&mut self.rng);
            let mut action = probs.len() - 1;
            let mut cumulative = 0.0;
            for (a, p) in probs.iter().enumerate() {
                cumulative += p;
                if u < cumulative {
                    action = a;
                    break;
                }
            }
            let out = self.env.step(action, &mut self.rng);
            episode.observations.extend_from_slice(&obs);
            episode.actions.push(action);
            episode.rewards.push(out.reward);
            self.steps += 1;
            self.env.observe(&mut obs);
            if out.done() {
                break out.terminated;
            }
        };
        let length = episode.actions.len();
        let mean_value = match self.baseline() {
            Some(v) => {
                let mut t = v.trace();
                episode
                    .observations
                    .chunks_exact(n)
                    .map(|o| v.forward(o, &mut t)[0])
                    .sum::<f64>()
                    / length as f64
            }
            None => 0.0,
        };
        let stats_return = episode.rewards.iter().sum();
        self.pending.push(episode);
        let mut mean_loss = None;
        if self.pending.len() >= self.config.episodes_per_update {
            mean_loss = Some(self.update());
        }
        let stats = EpisodeStats {
            return_: stats_return,
            length,
            terminated,
            mean_loss,
            mean_value,
            epsilon: 0.0,
            end_step: self.steps,
        };
        self.episodes.push(stats);
        stats
    }

    /// The policy-gradient step (and the baseline's regression) on the
    /// pending episodes; returns the policy loss −(1/T) Σ A_t log π(a_t|s_t).
    fn update(&mut self) -> f64 {
        let episodes = std::mem::take(&mut self.pending);
        let n = self.env.observation_size();
        let gamma = self.config.discount;
        // G_t per step, all episodes concatenated.
        let mut returns = Vec::new();
        for e in &episodes {
            let mut g = 0.0;
            let mut rs = vec![0.0; e.rewards.len()];
            for t in (0..e.rewards.len()).rev() {
                g = e.rewards[t] + gamma * g;
                rs[t] = g;
            }
            returns.extend(rs);
        }
        let observations: Vec<&[f64]> = episodes.iter().flat_map(|e| e.observations.chunks_exact(n)).collect();
        let actions: Vec<usize> = episodes.iter().flat_map(|e| e.actions.iter().copied()).collect();
        let total = returns.len() as f64;

        // The baseline b(s_t) = V(φ_t) and its regression step on G_t.
        let mut advantages = returns.clone();
        if let Some((v, opt)) = self.baseline.as_mut() {
            let mut trace = v.trace();
            let mut grads = Gradients::zeros(v);
            for (k, obs) in observations.iter().enumerate() {
                let value = v.forward(obs, &mut trace)[0];
                advantages[k] = returns[k] - value;
                v.backward(&mut trace, &[2.0 * (value - returns[k]) / total], &mut grads);
            }
            if let Some(c) = self.config.gradient_clip {
                grads.clip_norm(c);
            }
            opt.step(v, &grads);
        }
        if self.config.standardise {
            let mean = advantages.iter().sum::<f64>() / total;
            let var = advantages.iter().map(|a| (a - mean) * (a - mean)).sum::<f64>() / total;
            let sd = var.sqrt();
            for a in advantages.iter_mut() {
                *a = if sd > 1e-12 { (*a - mean) / sd } else { 0.0 };
            }
        }

        // ∂/∂z of −(1/T) Σ A_t log π(a_t|s_t) = −(A_t/T) (e_a − π).
        let mut grads = Gradients::zeros(&self.policy);
        let mut loss = 0.0;
        for (k, obs) in observations.iter().enumerate() {
            let logits = self.policy.forward(obs, &mut self.trace);
            let probs = softmax(logits);
            let a = actions[k];
            loss -= advantages[k] * crate::math::ln(probs[a].max(f64::MIN_POSITIVE)) / total;
            let g: Vec<f64> = probs
                .iter()
                .enumerate()
                .map(|(b, p)| -advantages[k] / total * (if b == a { 1.0 } else { 0.0 } - p))
                .collect();
            self.policy.backward(&mut self.trace, &g, &mut grads);
        }
        if let Some(c) = self.config.gradient_clip {
            grads.clip_norm(c);
        }
        self.policy_optimizer.step(&mut self.policy, &grads);
        self.updates += 1;
        self.last_loss = Some(loss);
        loss
    }

    /// Trains `n` more episodes; returns their stats.
    pub fn train_episodes(&mut self, n: usize) -> &[EpisodeStats] {
        let first = self.episodes.len();
        for _ in 0..n {
            self.train_one();
        }
        &self.episodes[first..]
    }

    /// Plays one greedy episode on a copy of the environment.
    pub fn greedy_rollout(&self, rng: &mut LabRng, max_steps: usize) -> Rollout
    where
        E: Clone,
    {
        let mut env = self.env.clone();
        let net = &self.policy;
        let mut trace = net.trace();
        play(&mut env, rng, max_steps, |obs| arg_max(net.forward(obs, &mut trace)))
    }
}
