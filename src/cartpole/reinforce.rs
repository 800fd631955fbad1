//! REINFORCE with a linear-softmax policy (Dresden lecture, "Policy Learning:
//! REINFORCE").
//!
//! The policy scores each action a ∈ {Left, Right} linearly in the features
//! φ(s) = (x, ẋ, θ, θ̇, 1) (the four state variables plus a bias) and turns the
//! scores into probabilities with a softmax:
//!
//! ```text
//! π_θ(a|s) = exp(θ_a · φ(s)) / Σ_b exp(θ_b · φ(s))
//! ∇_{θ_b} log π_θ(a|s) = φ(s) (1[b = a] − π_θ(b|s))
//! ```
//!
//! After each episode s_0, a_0, r_1, …, s_{T−1}, a_{T−1}, r_T sampled from π_θ,
//! with the return G_t = Σ_{k=t}^{T−1} γ^{k−t} r_{k+1}, the update is the notes'
//!
//! ```text
//! θ ← θ + α Σ_t ∇_θ log π_θ(a_t|s_t) (G_t − b) / σ
//! ```
//!
//! where the notes' r_t is replaced by the return G_t from t on (the
//! REINFORCE estimator of ∇J), and [`ReturnScaling`] chooses b and σ:
//! `Raw` (b = 0, σ = 1, the plain estimator), `Centred` (b = the mean of
//! this episode's G_t, a baseline that lowers the variance) or `Standardised`
//! (b = that mean, σ = their standard deviation, the usual "normalised
//! returns", which makes α independent of the reward scale). The default is
//! `Standardised` with α = 0.01: on the default cart-pole the three, each with
//! its best α, learn about equally fast (a few hundred episodes), and only
//! this one keeps its α when the reward mode or the step limit changes the
//! scale of G. An episode whose returns are all
//! equal (σ ≈ 0) carries no information about which actions were better and
//! is skipped.
//!
//! The greedy policy is argmax_a π_θ(a|s), i.e. push right iff
//! (θ_Right − θ_Left) · φ(s) > 0.

use super::physics::{Action, CartPole, Params, State};
use super::{dot, Learner, LearnerError};
use crate::rng::unit;
use rand::RngCore;
use serde::{Deserialize, Serialize};

/// How the returns are shifted and scaled before the update.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum ReturnScaling {
    Raw,
    Centred,
    #[default]
    Standardised,
}

/// Hyper-parameters of REINFORCE.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct ReinforceConfig {
    /// α in (0, 10].
    pub learning_rate: f64,
    /// γ in [0, 1].
    pub discount: f64,
    pub scaling: ReturnScaling,
}

impl Default for ReinforceConfig {
    /// Tuned on the default [`Params`] with `examples/cartpole_learning.rs`.
    fn default() -> Self {
        ReinforceConfig {
            learning_rate: 0.01,
            discount: 0.99,
            scaling: ReturnScaling::Standardised,
        }
    }
}

impl ReinforceConfig {
    pub fn validate(&self) -> Result<(), LearnerError> {
        if !(self.learning_rate > 0.0 && self.learning_rate <= 10.0) {
            return Err(LearnerError::Config {
                name: "learning_rate",
                value: self.learning_rate,
            });
        }
        if !(0.0..=1.0).contains(&self.discount) {
            return Err(LearnerError::Config {
                name: "discount",
                value: self.discount,
            });
        }
        Ok(())
    }
}

/// REINFORCE over a linear-softmax policy; θ starts at 0 (π uniform).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Reinforce {
    params: Params,
    config: ReinforceConfig,
    /// θ_Left, θ_Right.
    weights: [[f64; 5]; 2],
    episodes: usize,
}

impl Reinforce {
    pub fn new(params: Params, config: ReinforceConfig) -> Result<Reinforce, LearnerError> {
        params.validate()?;
        config.validate()?;
        Ok(Reinforce {
            params,
            config,
            weights: [[0.0; 5]; 2],
            episodes: 0,
        })
    }

    pub fn config(&self) -> &ReinforceConfig {
        &self.config
    }
    /// [θ_Left, θ_Right], each over (x, ẋ, θ, θ̇, 1).
    pub fn weights(&self) -> &[[f64; 5]; 2] {
        &self.weights
    }

    /// π_θ(Right|s) = σ((θ_Right − θ_Left) · φ(s)).
    pub fn probability_right(&self, s: &State) -> f64 {
        let phi = s.features();
        let z = dot(&self.weights[1], &phi) - dot(&self.weights[0], &phi);
        // The portable e^x: the same bits natively and on wasm32.
        crate::math::sigmoid(z)
    }

    fn train_one(&mut self, rng: &mut dyn RngCore) -> usize {
        let mut env = CartPole::from_validated(self.params);
        let mut s = env.reset(rng);
        // (φ(s_t), π(Right|s_t), a_t) and r_{t+1}.
        let mut steps: Vec<([f64; 5], f64, Action)> = Vec::new();
        let mut rewards: Vec<f64> = Vec::new();
        loop {
            let p_right = self.probability_right(&s);
            let a = if unit(rng) < p_right {
                Action::Right
            } else {
                Action::Left
            };
            steps.push((s.features(), p_right, a));
            let t = env.step(a);
            rewards.push(t.reward);
            if t.done() {
                break;
            }
            s = t.state;
        }
        self.episodes += 1;
        self.update(&steps, &rewards);
        env.steps()
    }

    fn update(&mut self, steps: &[([f64; 5], f64, Action)], rewards: &[f64]) {
        let n = rewards.len();
        let mut returns = vec![0.0; n];
        let mut g = 0.0;
        for t in (0..n).rev() {
            g = rewards[t] + self.config.discount * g;
            returns[t] = g;
        }
        let mean = returns.iter().sum::<f64>() / n as f64;
        let (baseline, scale) = match self.config.scaling {
            ReturnScaling::Raw => (0.0, 1.0),
            ReturnScaling::Centred => (mean, 1.0),
            ReturnScaling::Standardised => {
                let var = returns.iter().map(|g| (g - mean) * (g - mean)).sum::<f64>() / n as f64;
                (mean, var.sqrt())
            }
        };
        if self.config.scaling != ReturnScaling::Raw && scale <= 1e-12 * mean.abs().max(1.0) {
            return;
        }
        let alpha = self.config.learning_rate;
        for ((phi, p_right, a), g) in steps.iter().zip(&returns) {
            let advantage = (g - baseline) / scale;
            // ∇_{θ_Right} log π(a|s) = φ (1[a = Right] − π(Right|s)) and
            // ∇_{θ_Left} log π(a|s) = −∇_{θ_Right} log π(a|s).
            let coef = alpha * advantage * (if *a == Action::Right { 1.0 } else { 0.0 } - p_right);
            for (i, f) in phi.iter().enumerate() {
                self.weights[1][i] += coef * f;
                self.weights[0][i] -= coef * f;
            }
        }
    }
}

impl Learner for Reinforce {
    fn name(&self) -> &'static str {
        "reinforce"
    }
    fn params(&self) -> &Params {
        &self.params
    }
    fn episodes_trained(&self) -> usize {
        self.episodes
    }
    fn train_episodes(&mut self, n: usize, rng: &mut dyn RngCore) -> Vec<usize> {
        (0..n).map(|_| self.train_one(rng)).collect()
    }
    fn greedy_action(&self, state: &State) -> Action {
        if self.probability_right(state) > 0.5 {
            Action::Right
        } else {
            Action::Left
        }
    }
}
