//! Episodic REINFORCE on the primitive's parameters (Williams 1992, with the
//! exploration in parameter space as in PGPE), for contrast with finite
//! differences and PoWER on the same θ and the same exploration:
//!
//! ```text
//! θ_l = θ + ε_l,  ε_l ~ N(0, Σ̂),  Σ̂ = diag(σ_j²)
//! ∇_θ log p(θ_l | θ) = Σ̂⁻¹ ε_l
//! ∇_θ J ≈ (1/m) Σ_{l=1}^m (J_l − b) Σ̂⁻¹ ε_l,   b = (1/m) Σ_l J_l
//! θ ← θ + α ∇_θ J
//! ```
//!
//! over a batch of m rollouts (the mean return of the batch is the baseline
//! b). Each update costs m rollouts; the very first rollout of a run is the
//! unexplored θ_0 (the demonstration), which no gradient uses.

use super::maths::standard_normal;
use super::search::SearchError;
use rand::RngCore;
use serde::{Deserialize, Serialize};

/// Hyper-parameters of REINFORCE.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ReinforceSearchConfig {
    /// α in (0, 10⁶] (units m² per unit of J, as the finite differences').
    pub step_size: f64,
    /// m, rollouts per update, in [2, 1000].
    pub batch: usize,
}

impl Default for ReinforceSearchConfig {
    /// α = 100 and m = 10: the best α of the same sweep as the finite
    /// differences' (seeds 100–119; α = 200 tied).
    fn default() -> Self {
        ReinforceSearchConfig {
            step_size: 100.0,
            batch: 10,
        }
    }
}

impl ReinforceSearchConfig {
    pub fn validate(&self) -> Result<(), SearchError> {
        if !(self.step_size > 0.0 && self.step_size <= 1e6) {
            return Err(SearchError::Config {
                name: "step_size",
                value: self.step_size,
            });
        }
        if !(2..=1000).contains(&self.batch) {
            return Err(SearchError::Config {
                name: "batch",
                value: self.batch as f64,
            });
        }
        Ok(())
    }
}

/// REINFORCE's state between rollouts.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ReinforceSearch {
    config: ReinforceSearchConfig,
    scales: Vec<f64>,
    theta: Vec<f64>,
    /// ε_l and J_l of the batch in progress.
    batch: Vec<(Vec<f64>, f64)>,
    pending: Option<Vec<f64>>,
    started: bool,
}

impl ReinforceSearch {
    pub fn new(
        config: ReinforceSearchConfig,
        theta: Vec<f64>,
        scales: Vec<f64>,
    ) -> Result<ReinforceSearch, SearchError> {
        config.validate()?;
        Ok(ReinforceSearch {
            config,
            scales,
            theta,
            batch: Vec::new(),
            pending: None,
            started: false,
        })
    }

    pub fn config(&self) -> &ReinforceSearchConfig {
        &self.config
    }
    pub fn theta(&self) -> &[f64] {
        &self.theta
    }

    pub fn propose(&mut self, rng: &mut dyn RngCore) -> Vec<f64> {
        if !self.started {
            self.pending = None;
            return self.theta.clone();
        }
        let eps: Vec<f64> = self.scales.iter().map(|s| s * standard_normal(rng)).collect();
        let theta = self.theta.iter().zip(&eps).map(|(t, e)| t + e).collect();
        self.pending = Some(eps);
        theta
    }

    /// Records the proposed rollout's return; true when it completed a batch.
    pub fn observe(&mut self, reward: f64) -> bool {
        let Some(eps) = self.pending.take() else {
            self.started = true;
            return false;
        };
        self.batch.push((eps, reward));
        if self.batch.len() < self.config.batch {
            return false;
        }
        let m = self.batch.len() as f64;
        let baseline = self.batch.iter().map(|(_, j)| j).sum::<f64>() / m;
        for (j, (t, s)) in self.theta.iter_mut().zip(&self.scales).enumerate() {
            let g: f64 = self
                .batch
                .iter()
                .map(|(e, r)| (r - baseline) * e[j] / (s * s))
                .sum::<f64>()
                / m;
            *t += self.config.step_size * g;
        }
        self.batch.clear();
        true
    }
}
