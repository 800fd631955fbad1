//! Policy search by finite differences with the least-squares gradient, as in
//! the robot-learning notes (and [`crate::cartpole::finite_difference`] for
//! the cart-pole):
//!
//! ```text
//! θ_{i+1} = θ_i + α ∇_θ J
//! ∇_θ J ≈ (ΔΘᵀ ΔΘ)⁻¹ ΔΘᵀ ΔĴ,    ΔĴ_p ≈ J(θ_i + Δθ_p) − J(θ_i)
//! ```
//!
//! ΔΘ stacks the p perturbations Δθ_1 … Δθ_p as rows (p × n, p ≥ n so that
//! ΔΘᵀΔΘ is invertible) and ΔĴ their influences on the return; the gradient
//! is the least-squares fit of the linear model ΔĴ ≈ ΔΘ ∇J. One update costs
//! 1 + p rollouts: the reference θ_i first, then θ_i + Δθ_1 … θ_i + Δθ_p
//! (the rollouts are deterministic, so J(θ_i) needs one). The perturbations
//! are Gaussian, Δθ_p,j ~ N(0, σ_j²), with σ_j the exploration scale of
//! parameter j (weights and goal have their own), all drawn when the update
//! begins, so advancing one rollout at a time gives the same run as any
//! other chunking.

use super::maths::{least_squares, standard_normal};
use super::search::SearchError;
use rand::RngCore;
use serde::{Deserialize, Serialize};

/// Hyper-parameters of the finite-difference search.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FiniteDifferenceSearchConfig {
    /// α in (0, 10⁶] (θ in m, J in [0, 1]: α has units m² per unit of J).
    pub step_size: f64,
    /// p, perturbed rollouts per update; 0 means n (the number of parameters),
    /// otherwise at least n and at most 1000.
    pub perturbations: usize,
}

impl Default for FiniteDifferenceSearchConfig {
    /// α = 100, the best median rollouts-to-first-catch of a sweep
    /// α ∈ {20, 50, 100, 200, 300, 1000, 3000} on the default task with
    /// σ_w = 2 m, over seeds 100–119 (`examples/ball_in_cup_learning.rs
    /// finite-difference fd_step=… seeds=100..120`; the tests and the README
    /// use seeds 0–9). p = n = 20: the fewest that make ΔΘᵀΔΘ invertible.
    fn default() -> Self {
        FiniteDifferenceSearchConfig {
            step_size: 100.0,
            perturbations: 0,
        }
    }
}

impl FiniteDifferenceSearchConfig {
    pub fn validate(&self, dimension: usize) -> Result<(), SearchError> {
        if !(self.step_size > 0.0 && self.step_size <= 1e6) {
            return Err(SearchError::Config {
                name: "step_size",
                value: self.step_size,
            });
        }
        if self.perturbations != 0 && !(dimension..=1000).contains(&self.perturbations) {
            return Err(SearchError::Perturbations {
                value: self.perturbations,
                dimension,
            });
        }
        Ok(())
    }

    /// p for a task with n parameters.
    pub fn perturbations_for(&self, dimension: usize) -> usize {
        if self.perturbations == 0 {
            dimension
        } else {
            self.perturbations
        }
    }
}

/// The finite-difference search's state between rollouts.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct FiniteDifferenceSearch {
    config: FiniteDifferenceSearchConfig,
    /// σ_j per parameter.
    scales: Vec<f64>,
    /// θ_i.
    theta: Vec<f64>,
    /// Δθ_1 … Δθ_p of the update in progress (empty between updates).
    deltas: Vec<Vec<f64>>,
    /// J(θ_i), then J(θ_i + Δθ_k) so far in this update.
    returns: Vec<f64>,
    /// The last ∇J estimate (zeros before the first).
    gradient: Vec<f64>,
}

impl FiniteDifferenceSearch {
    pub fn new(
        config: FiniteDifferenceSearchConfig,
        theta: Vec<f64>,
        scales: Vec<f64>,
    ) -> Result<FiniteDifferenceSearch, SearchError> {
        config.validate(theta.len())?;
        Ok(FiniteDifferenceSearch {
            config,
            gradient: vec![0.0; theta.len()],
            scales,
            theta,
            deltas: Vec::new(),
            returns: Vec::new(),
        })
    }

    pub fn config(&self) -> &FiniteDifferenceSearchConfig {
        &self.config
    }
    /// θ_i, the reference policy.
    pub fn theta(&self) -> &[f64] {
        &self.theta
    }
    /// The last ∇J estimate.
    pub fn gradient(&self) -> &[f64] {
        &self.gradient
    }
    /// Rollouts per update, 1 + p.
    pub fn rollouts_per_update(&self) -> usize {
        1 + self.config.perturbations_for(self.theta.len())
    }

    /// The parameters of the next rollout (drawing the update's perturbations
    /// when it begins).
    pub fn propose(&mut self, rng: &mut dyn RngCore) -> Vec<f64> {
        if self.returns.is_empty() {
            let p = self.config.perturbations_for(self.theta.len());
            self.deltas = (0..p)
                .map(|_| self.scales.iter().map(|s| s * standard_normal(rng)).collect())
                .collect();
        }
        match self.returns.len() {
            0 => self.theta.clone(),
            k => self.theta.iter().zip(&self.deltas[k - 1]).map(|(t, d)| t + d).collect(),
        }
    }

    /// Records the return of the proposed rollout; true when it completed an
    /// update (θ_i moved, or stayed if ΔΘᵀΔΘ was singular).
    pub fn observe(&mut self, reward: f64) -> bool {
        self.returns.push(reward);
        if self.returns.len() < 1 + self.deltas.len() {
            return false;
        }
        let reference = self.returns[0];
        let dj: Vec<f64> = self.returns[1..].iter().map(|j| j - reference).collect();
        if let Some(g) = least_squares_gradient(&self.deltas, &dj) {
            for (t, g) in self.theta.iter_mut().zip(&g) {
                *t += self.config.step_size * g;
            }
            self.gradient = g;
        }
        self.returns.clear();
        self.deltas.clear();
        true
    }
}

/// ∇J ≈ (ΔΘᵀΔΘ)⁻¹ ΔΘᵀ ΔĴ, the rows of ΔΘ being `deltas`; `None` when ΔΘᵀΔΘ
/// is singular (fewer independent perturbations than parameters).
pub fn least_squares_gradient(deltas: &[Vec<f64>], dj: &[f64]) -> Option<Vec<f64>> {
    least_squares(deltas, dj, 0.0)
}
