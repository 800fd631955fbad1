//! PoWER, Policy learning by Weighting Exploration with the Returns (Kober &
//! Peters 2009), as in the robot-learning notes:
//!
//! ```text
//! θ' = θ + E{ Σ_{t=1}^T W(s_t, t) Q^π(s_t, a_t, t) }⁻¹ E{ Σ_{t=1}^T W(s_t, t) ε_t Q^π(s_t, a_t, t) }
//! W(s_t, t) = μ(s, t) μ(s, t)ᵀ (μ(s, t)ᵀ Σ̂ μ(s, t))⁻¹
//! ```
//!
//! **Exploration.** Each rollout l runs the primitive with θ_l = θ + ε_l,
//! ε_l ~ N(0, Σ̂), Σ̂ = diag(σ_j²) (σ_j the exploration scale of parameter j);
//! ε is drawn once per rollout and held for all its steps, ε_t = ε_l.
//!
//! **Constant W.** For the weights of motor primitives W(s, t) is taken
//! constant, W(s, t) = W (the constant-W simplification). A constant,
//! invertible W then cancels between the two expectations,
//! (W Σ q)⁻¹ W Σ ε q = Σ ε q / Σ q for scalar q, and with ε_t = ε_l the update
//! becomes
//!
//! ```text
//! θ' = θ + Σ_l q_l ε_l / Σ_l q_l,    q_l = Σ_t Q^π_l(s_t, a_t, t) τ_s,    ε_l = θ_l − θ
//! ```
//!
//! **Q with the one reward at t_c.** Q^π(s_t, a_t, t) is the reward to come,
//! Σ_{t' ≥ t} r(t'); with r(t_c) the only reward it is r(t_c) for t ≤ t_c and 0
//! after, so q_l = t_c · r(t_c) (the shaping bonus, when on, counts at t_c too,
//! or at T when the ball never crossed). A rollout with no crossing has
//! q_l = 0 and no say.
//!
//! **Importance sampling.** The expectations are taken over the σ best
//! rollouts seen so far (by return J), not only the latest ones: the update
//! reuses earlier rollouts, each with its own ε_l = θ_l − θ relative to the
//! *current* θ, so θ' = Σ_l q_l θ_l / Σ_l q_l — "a reward-weighted imitation
//! (recombination) of previously seen episodes". θ is updated after every
//! rollout. When all σ best have q = 0, θ stays.

use super::maths::standard_normal;
use super::search::SearchError;
use rand::RngCore;
use serde::{Deserialize, Serialize};

/// Hyper-parameters of PoWER.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PowerSearchConfig {
    /// σ, the number of best rollouts the update weights, in [1, 1000].
    pub best_rollouts: usize,
}

impl Default for PowerSearchConfig {
    /// σ = 5: of {3, 5, 10} on seeds 100–119 (σ_w = 2 m), 3 was a rollout
    /// faster in the median and 10 two slower; 5 is the middle.
    fn default() -> Self {
        PowerSearchConfig { best_rollouts: 5 }
    }
}

impl PowerSearchConfig {
    pub fn validate(&self) -> Result<(), SearchError> {
        if !(1..=1000).contains(&self.best_rollouts) {
            return Err(SearchError::Config {
                name: "best_rollouts",
                value: self.best_rollouts as f64,
            });
        }
        Ok(())
    }
}

/// One remembered rollout.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct WeightedRollout {
    /// Its index in the run.
    pub index: usize,
    /// θ_l.
    pub theta: Vec<f64>,
    /// J_l.
    pub reward: f64,
    /// q_l = Σ_t Q^π τ_s.
    pub weight: f64,
}

/// PoWER's state between rollouts.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct PowerSearch {
    config: PowerSearchConfig,
    scales: Vec<f64>,
    theta: Vec<f64>,
    /// The σ best rollouts so far, best first (ties: the earlier first).
    best: Vec<WeightedRollout>,
    /// The next rollout is the unexplored θ (the first one, the demonstration).
    explore_next: bool,
}

impl PowerSearch {
    pub fn new(config: PowerSearchConfig, theta: Vec<f64>, scales: Vec<f64>) -> Result<PowerSearch, SearchError> {
        config.validate()?;
        Ok(PowerSearch {
            config,
            scales,
            theta,
            best: Vec::new(),
            explore_next: false,
        })
    }

    pub fn config(&self) -> &PowerSearchConfig {
        &self.config
    }
    /// The current θ.
    pub fn theta(&self) -> &[f64] {
        &self.theta
    }
    /// The σ best rollouts so far, best first: the ones the last update used.
    pub fn best(&self) -> &[WeightedRollout] {
        &self.best
    }

    /// θ + ε for the next rollout (θ itself for the very first).
    pub fn propose(&mut self, rng: &mut dyn RngCore) -> Vec<f64> {
        if !self.explore_next {
            self.explore_next = true;
            return self.theta.clone();
        }
        self.theta
            .iter()
            .zip(&self.scales)
            .map(|(t, s)| t + s * standard_normal(rng))
            .collect()
    }

    /// Adds the rollout to the memory if it is among the σ best and updates θ.
    pub fn observe(&mut self, rollout: WeightedRollout) {
        let at = self.best.partition_point(|b| b.reward >= rollout.reward);
        if at < self.config.best_rollouts {
            self.best.insert(at, rollout);
            self.best.truncate(self.config.best_rollouts);
        }
        if let Some(theta) = power_update(&self.theta, &self.best) {
            self.theta = theta;
        }
    }
}

/// θ' = θ + Σ_l q_l ε_l / Σ_l q_l with ε_l = θ_l − θ (the constant-W PoWER
/// update over `rollouts`); `None` when Σ q_l = 0.
pub fn power_update(theta: &[f64], rollouts: &[WeightedRollout]) -> Option<Vec<f64>> {
    let total: f64 = rollouts.iter().map(|r| r.weight).sum();
    if total.is_nan() || total <= 0.0 {
        return None;
    }
    let mut numerator = vec![0.0; theta.len()];
    for r in rollouts {
        for ((n, t), l) in numerator.iter_mut().zip(theta).zip(&r.theta) {
            *n += r.weight * (l - t);
        }
    }
    Some(theta.iter().zip(&numerator).map(|(t, n)| t + n / total).collect())
}
