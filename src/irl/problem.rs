//! What both inverse-RL methods share: the layout's transition model in a
//! flat table, the horizon, the features, and the expert's discounted
//! state-visitation frequencies.
//!
//! **Trajectories as counted here.** A trajectory s_0, a_0, …, s_T ends at a
//! terminal (T ≤ H) or is cut off at the horizon H. Its discounted feature
//! count is
//!
//! ```text
//! f(ζ) = Σ_{k<T} γ^k φ(s_k) + [s_T terminal] γ^T φ(s_T)
//! ```
//!
//! (the state convention's return Σ_{k<T} γ^k R(s_k) + γ^T R(t), with no
//! term for a cut-off end, as in [`crate::learn`]). The expert's
//! state-visitation frequency is the mean over the N demonstrations,
//! μ̃(s) = (1/N) Σ_i Σ_k γ^k [s_k^i = s] over the counted states, and its
//! feature expectations are f̃ = Σ_s μ̃(s) φ(s). A learner's frequencies μ(s)
//! come from a forward pass over the layout's own P(s'|s, a) from the
//! demonstrations' start distribution ρ (the fraction of demonstrations that
//! start in each cell):
//!
//! ```text
//! D_0 = ρ,   D_{t+1}(s') = Σ_{s open} D_t(s) Σ_a π_t(a|s) P(s'|s, a),
//! μ(s) = Σ_{t<H} γ^t D_t(s) (s open),   μ(t) = Σ_{k≤H} γ^k D_k(t) (t terminal).
//! ```

use super::features::{FeatureSet, Features};
use super::IrlError;
use crate::demos::{Demonstrations, IndexedTrajectory};
use crate::gridworld::Gridworld;
use crate::mdp::Model;

/// The default horizon is this many times the longest demonstration: every
/// demonstration fits, and the soft-optimal learner gets as long again
/// before the cut-off, so the cut-off rarely decides the reward (with H equal
/// to the longest demonstration, γ = 1 layouts inferred rewards that are
/// positive along the path, where value iteration then loops).
pub const HORIZON_FACTOR: usize = 2;
/// With γ < 1 the default horizon is no longer than needed for γ^H to fall
/// below this (later steps change the discounted counts by less), and never
/// shorter than the longest demonstration.
pub const HORIZON_DISCOUNT_CUTOFF: f64 = 1e-6;
/// Largest horizon accepted.
pub const MAX_HORIZON: usize = 100_000;
/// Largest H × (open cells) × 4 table of time-indexed policy entries (f64)
/// a MaxEnt run may store (64 MB).
pub const MAX_POLICY_ENTRIES: usize = 8_000_000;

/// H = [`HORIZON_FACTOR`] × the longest demonstration's steps, for γ < 1 at
/// most ⌈ln 10⁻⁶ / ln γ⌉ ([`HORIZON_DISCOUNT_CUTOFF`]) but at least the
/// longest demonstration.
pub fn default_horizon(longest: usize, discount: f64) -> usize {
    let wanted = longest.saturating_mul(HORIZON_FACTOR);
    if discount < 1.0 {
        let cap = (super::ln(HORIZON_DISCOUNT_CUTOFF) / super::ln(discount)).ceil();
        let cap = if cap.is_finite() && cap >= 0.0 {
            cap.min(MAX_HORIZON as f64) as usize
        } else {
            0
        };
        wanted.min(cap).max(longest)
    } else {
        wanted
    }
}

#[derive(Debug, Clone, PartialEq)]
pub(crate) struct Problem {
    pub grid: Gridworld,
    pub discount: f64,
    pub horizon: usize,
    pub features: Features,
    /// The open cells, ascending, and each cell's place among them.
    pub open: Vec<usize>,
    pub open_index: Vec<u32>,
    pub terminals: Vec<usize>,
    pub is_terminal: Vec<bool>,
    /// Outcomes of (open cell number i, action a): `offsets[i * 4 + a]..offsets[i * 4 + a + 1]`.
    pub offsets: Vec<u32>,
    pub next: Vec<u32>,
    pub probability: Vec<f64>,
    /// ρ as (cell, probability).
    pub start: Vec<(usize, f64)>,
    /// μ̃ per cell.
    pub expert_visitation: Vec<f64>,
    /// f̃.
    pub expert_features: Vec<f64>,
    pub demonstrations: Vec<IndexedTrajectory>,
}

impl Problem {
    /// `horizon` `None` takes [`default_horizon`].
    pub fn new(
        grid: &Gridworld,
        demonstrations: &Demonstrations,
        set: FeatureSet,
        horizon: Option<usize>,
    ) -> Result<Self, IrlError> {
        let trajectories = demonstrations.indexed(grid)?;
        if trajectories.is_empty() {
            return Err(IrlError::NoDemonstrations);
        }
        let longest = demonstrations.longest();
        let discount = grid.params().discount;
        let horizon = horizon.unwrap_or_else(|| default_horizon(longest, discount));
        if !(1..=MAX_HORIZON).contains(&horizon) {
            return Err(IrlError::Horizon { horizon });
        }
        if let Some(i) = trajectories.iter().position(|t| t.states.len() > horizon) {
            return Err(IrlError::HorizonShort {
                horizon,
                trajectory: i + 1,
                steps: trajectories[i].states.len(),
            });
        }
        let model = grid.model();
        let n = grid.cells().len();
        let open: Vec<usize> = (0..n).filter(|&s| model.is_open(s)).collect();
        let mut open_index = vec![u32::MAX; n];
        for (i, &s) in open.iter().enumerate() {
            open_index[s] = i as u32;
        }
        let is_terminal: Vec<bool> = grid.cells().iter().map(|c| c.is_terminal()).collect();
        let terminals = (0..n).filter(|&s| is_terminal[s]).collect();
        let mut offsets = Vec::with_capacity(open.len() * 4 + 1);
        let mut next = Vec::new();
        let mut probability = Vec::new();
        offsets.push(0);
        for &s in &open {
            for a in 0..4 {
                model.for_each_outcome(s, a, &mut |o| {
                    next.push(o.next as u32);
                    probability.push(o.probability);
                });
                offsets.push(next.len() as u32);
            }
        }
        let count = trajectories.len() as f64;
        let mut expert_visitation = vec![0.0; n];
        let mut start_mass = vec![0.0; n];
        for t in &trajectories {
            start_mass[t.states[0]] += 1.0 / count;
            let mut g = 1.0;
            for &s in &t.states {
                expert_visitation[s] += g / count;
                g *= discount;
            }
            if let Some(end) = t.terminal_end {
                expert_visitation[end] += g / count;
            }
        }
        let start = (0..n)
            .filter(|&s| start_mass[s] > 0.0)
            .map(|s| (s, start_mass[s]))
            .collect();
        let features = Features::new(grid, set);
        let expert_features = features.expectations(&expert_visitation);
        Ok(Problem {
            grid: grid.clone(),
            discount,
            horizon,
            features,
            open,
            open_index,
            terminals,
            is_terminal,
            offsets,
            next,
            probability,
            start,
            expert_visitation,
            expert_features,
            demonstrations: trajectories,
        })
    }

    pub fn num_cells(&self) -> usize {
        self.is_terminal.len()
    }

    /// The forward pass: μ(s) under the policy `policy(t, i) = π_t(·|s)` of
    /// open cell number i at time t.
    pub fn visitation(&self, mut policy: impl FnMut(usize, usize) -> [f64; 4]) -> Vec<f64> {
        let n = self.num_cells();
        let mut mu = vec![0.0; n];
        let mut d = vec![0.0; n];
        let mut next_d = vec![0.0; n];
        for &(s, p) in &self.start {
            d[s] += p;
        }
        let mut g = 1.0;
        for t in 0..=self.horizon {
            for &s in &self.terminals {
                mu[s] += g * d[s];
                d[s] = 0.0;
            }
            if t == self.horizon {
                break;
            }
            for (i, &s) in self.open.iter().enumerate() {
                let mass = d[s];
                if mass == 0.0 {
                    continue;
                }
                mu[s] += g * mass;
                let pi = policy(t, i);
                for (a, &w) in pi.iter().enumerate() {
                    let m = mass * w;
                    if m == 0.0 {
                        continue;
                    }
                    let range = self.offsets[i * 4 + a] as usize..self.offsets[i * 4 + a + 1] as usize;
                    for (&s2, &p) in self.next[range.clone()].iter().zip(&self.probability[range]) {
                        next_d[s2 as usize] += m * p;
                    }
                }
                d[s] = 0.0;
            }
            std::mem::swap(&mut d, &mut next_d);
            g *= self.discount;
        }
        mu
    }
}
