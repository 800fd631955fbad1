//! Inverse reinforcement learning on the grid (Dresden lecture, "Advanced
//! topics: Inverse Reinforcement Learning": "infer a reward function from
//! demonstrations (what goal is the expert trying to optimize?)", then
//! "optimize a policy given the reward function").
//!
//! The reward is linear in state features, R_θ(s) = θ · φ(s)
//! ([`features`]), and two methods fit θ to the demonstrations
//! ([`crate::demos`]) on the layout's own transition model P(s'|s, a) and
//! discount γ:
//!
//! - [`maxent`]: maximum-entropy IRL (Ziebart et al. 2008, in its
//!   maximum-causal-entropy form, Ziebart 2010): gradient ascent on the
//!   dual objective ℓ(θ) = θ · f̃ − log Z(θ) (with an L2 penalty), whose
//!   gradient is the expert's feature expectations minus those of the
//!   soft-optimal policy, ∇ℓ = f̃ − E_πθ\[f\], computed by a backward soft
//!   value iteration and a forward state-visitation pass. It reports, beside
//!   ℓ, the mean log-likelihood of the demonstrated actions under the
//!   soft-optimal policy, (1/N) Σ_i Σ_t log π_θ(a_t | s_t) ≤ 0: ℓ without
//!   its penalty is that log-likelihood only for deterministic moves, γ = 1
//!   and demonstrations that end at a terminal or at the horizon (see
//!   [`maxent`]).
//! - [`projection`]: the projection method of apprenticeship learning
//!   (Abbeel & Ng 2004), the contrasting method. Chosen over the linear
//!   programme of Ng & Russell (2000) because it works from the same
//!   demonstrated feature expectations f̃ (Ng & Russell's finite-state LP
//!   needs the expert's action in every state, which demonstrations do not
//!   give where they never passed), needs no LP solver, and uses value
//!   iteration itself as its inner step — so it contrasts MaxEnt's one soft,
//!   probabilistic policy with a mixture of hard-optimal ones that only
//!   match feature expectations.
//!
//! Both are steppers for a UI ([`IrlRun::step`] does one iteration and
//! returns its [`Iteration`] record; [`IrlRun::run`] does up to n), exposing
//! the expert's and the learner's state-visitation frequencies and their
//! difference. [`plan`](mod@plan) then optimises a policy for the inferred reward
//! with value iteration ([`crate::solve`]) and compares its value under the
//! true reward with U*; [`summary`] assembles what `rl-lab irl` prints.
//!
//! **Identifiability.** Demonstrations fix the reward only up to
//! transformations that keep the expert's behaviour (Ng & Russell 2000:
//! even R = 0 makes every policy optimal). Scaling R by a > 0 never changes
//! a policy; adding a constant b to every cell changes it only through how
//! long episodes last (a living reward); MaxEnt's L2 penalty and its soft
//! policy's temperature 1 pick one scale. The inferred numbers are therefore
//! not comparable with the layout's rewards: [`normalise`] maps both to
//! [0, 1] for display, (R − min) / (max − min), which removes shift and scale.
//!
//! Nothing here reads a clock or does I/O; all arithmetic is deterministic
//! (no random draws). `exp` and `ln` go through the local `exp` / `ln`
//! helpers (std's today), so they can be swapped for the portable
//! `crate::math` versions when those land, for bit-identical replays across
//! platforms.

pub mod features;
pub mod maxent;
pub mod plan;
pub mod problem;
pub mod projection;
pub mod summary;

pub use features::{FeatureSet, Features};
pub use maxent::{MaxEnt, MaxEntConfig};
pub use plan::{compare, plan, reward_layout, Comparison, Plan};
pub use problem::{default_horizon, HORIZON_DISCOUNT_CUTOFF, HORIZON_FACTOR, MAX_HORIZON, MAX_POLICY_ENTRIES};
pub use projection::{Projection, ProjectionConfig};
pub use summary::IrlSummary;

use crate::demos::{DemoError, Demonstrations};
use crate::gridworld::{GridError, Gridworld};
use serde::{Deserialize, Serialize};
use thiserror::Error;

/// Most iterations one run may be asked for.
pub const MAX_ITERATIONS: usize = 1_000_000;

/// e^x: the single place where the portable `crate::math::exp` goes in.
#[inline(always)]
pub(crate) fn exp(x: f64) -> f64 {
    x.exp()
}

/// ln x: the single place where the portable `crate::math::ln` goes in.
#[inline(always)]
pub(crate) fn ln(x: f64) -> f64 {
    x.ln()
}

/// Why an inverse-RL run could not be set up or finished.
#[derive(Debug, Error, Clone, PartialEq)]
pub enum IrlError {
    #[error("{0}")]
    Demonstrations(#[from] DemoError),
    #[error("no demonstrations: inverse RL needs at least one trajectory")]
    NoDemonstrations,
    #[error("horizon H = {horizon} is out of range: it must lie in 1–{max}", max = MAX_HORIZON)]
    Horizon { horizon: usize },
    #[error("horizon H = {horizon} is shorter than demonstration {trajectory} ({steps} steps): give H ≥ the longest demonstration")]
    HorizonShort {
        horizon: usize,
        trajectory: usize,
        steps: usize,
    },
    #[error("horizon H = {horizon} × {open} open cells × 4 actions is {entries} policy entries; at most {max} fit (lower the horizon)", max = MAX_POLICY_ENTRIES)]
    PolicyTable {
        horizon: usize,
        open: usize,
        entries: usize,
    },
    #[error("{name} = {value} is out of range: {expected}")]
    Setting {
        name: &'static str,
        value: f64,
        expected: &'static str,
    },
    #[error("the inferred reward {value} at row {}, col {} is not a finite number within ±1e6", .at.0, .at.1)]
    RewardRange { at: (usize, usize), value: f64 },
    #[error("the reward has {got} entries but the grid has {expected} cells")]
    RewardShape { got: usize, expected: usize },
    #[error("{0}")]
    Grid(#[from] GridError),
    #[error("{0}")]
    Start(String),
}

/// The inverse-RL method.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "kebab-case")]
pub enum IrlMethod {
    #[default]
    MaxEnt,
    Projection,
}

impl IrlMethod {
    pub const ALL: [IrlMethod; 2] = [IrlMethod::MaxEnt, IrlMethod::Projection];
    pub fn name(self) -> &'static str {
        match self {
            IrlMethod::MaxEnt => "maxent",
            IrlMethod::Projection => "projection",
        }
    }
    pub fn parse(s: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|m| m.name() == s)
    }
    /// What [`Iteration::objective`] is for this method.
    pub fn objective_name(self) -> &'static str {
        match self {
            IrlMethod::MaxEnt => "MaxEnt objective ℓ(θ) = θ · f̃ − log Z(θ) − (λ/2)‖θ‖² (higher is better)",
            IrlMethod::Projection => "feature-expectation distance ‖f̃ − μ̄‖₂ (lower is better)",
        }
    }
}

/// What [`Iteration::log_likelihood`] is, as the command line names it.
pub const LOG_LIKELIHOOD_NAME: &str =
    "mean log-likelihood of the demonstrated actions (1/N) Σ_i Σ_t log π_θ(a_t | s_t)";

/// Where a run stands.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Progress {
    Running,
    /// The method's stopping rule holds; further steps do nothing.
    Converged,
    /// The run's iteration budget is used up (more steps may still help).
    IterationCap,
    /// No step improves the objective any more, short of the stopping rule:
    /// MaxEnt found no step along ∇ℓ that raises ℓ (the limit of f64
    /// precision); the projection method's new policy added no direction
    /// (f̃ is as close as mixtures of optimal policies get, e.g. when the
    /// demonstrations were made noise-free on a noisy layout).
    Stalled,
}

/// One iteration, for the learning curve.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Iteration {
    /// 1 for the first step.
    pub iteration: usize,
    /// MaxEnt: ℓ(θ) after the step; projection: ‖f̃ − μ̄‖₂ after the step.
    pub objective: f64,
    /// MaxEnt: ‖∇ℓ‖∞ after the step; projection: ‖f̃ − f(π_i)‖₂ of this
    /// iteration's policy alone.
    pub residual: f64,
    /// MaxEnt: the step size η taken; projection: the projection's α.
    pub step: f64,
    /// MaxEnt: the mean log-likelihood of the demonstrated actions under the
    /// soft-optimal policy after the step, (1/N) Σ_i Σ_t log π_t(a_t | s_t)
    /// (≤ 0; see [`MaxEnt::action_log_likelihood`]); projection: `None` (its
    /// policy is a mixture of deterministic ones, which gives an action off
    /// them probability 0).
    pub log_likelihood: Option<f64>,
}

/// Everything that defines a run.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct IrlConfig {
    pub method: IrlMethod,
    pub features: FeatureSet,
    /// H; `None` takes [`default_horizon`] (twice the longest demonstration).
    pub horizon: Option<usize>,
    /// MaxEnt's L2 penalty λ (unused by the projection method).
    pub l2: f64,
    /// The stopping rule's threshold: MaxEnt ‖∇ℓ‖∞, projection ‖f̃ − μ̄‖₂.
    pub tolerance: f64,
    pub max_iterations: usize,
}

impl IrlConfig {
    /// The method's defaults (see [`MaxEntConfig::default`] and
    /// [`ProjectionConfig::default`]).
    pub fn new(method: IrlMethod) -> Self {
        match method {
            IrlMethod::MaxEnt => {
                let d = MaxEntConfig::default();
                IrlConfig {
                    method,
                    features: d.features,
                    horizon: d.horizon,
                    l2: d.l2,
                    tolerance: d.tolerance,
                    max_iterations: d.max_iterations,
                }
            }
            IrlMethod::Projection => {
                let d = ProjectionConfig::default();
                IrlConfig {
                    method,
                    features: d.features,
                    horizon: d.horizon,
                    l2: MaxEntConfig::default().l2,
                    tolerance: d.tolerance,
                    max_iterations: d.max_iterations,
                }
            }
        }
    }
}

/// A run of either method, as a UI keeps it in its state.
#[derive(Debug, Clone, PartialEq)]
pub enum IrlRun {
    MaxEnt(MaxEnt),
    Projection(Projection),
}

impl IrlRun {
    pub fn new(grid: &Gridworld, demonstrations: &Demonstrations, config: &IrlConfig) -> Result<Self, IrlError> {
        Ok(match config.method {
            IrlMethod::MaxEnt => IrlRun::MaxEnt(MaxEnt::new(
                grid,
                demonstrations,
                &MaxEntConfig {
                    features: config.features,
                    horizon: config.horizon,
                    l2: config.l2,
                    tolerance: config.tolerance,
                    max_iterations: config.max_iterations,
                },
            )?),
            IrlMethod::Projection => IrlRun::Projection(Projection::new(
                grid,
                demonstrations,
                &ProjectionConfig {
                    features: config.features,
                    horizon: config.horizon,
                    tolerance: config.tolerance,
                    max_iterations: config.max_iterations,
                },
            )?),
        })
    }
    pub fn method(&self) -> IrlMethod {
        match self {
            IrlRun::MaxEnt(_) => IrlMethod::MaxEnt,
            IrlRun::Projection(_) => IrlMethod::Projection,
        }
    }
    /// One iteration; `None` once converged or stalled.
    pub fn step(&mut self) -> Option<Iteration> {
        match self {
            IrlRun::MaxEnt(m) => m.step(),
            IrlRun::Projection(p) => p.step(),
        }
    }
    /// Up to `n` iterations (a UI's chunk per frame), stopping at
    /// convergence, a stall or the config's iteration cap; the number done.
    pub fn run(&mut self, n: usize) -> usize {
        match self {
            IrlRun::MaxEnt(m) => m.run(n),
            IrlRun::Projection(p) => p.run(n),
        }
    }
    /// Iterates until converged or the config's iteration cap.
    pub fn run_to_convergence(&mut self) -> Progress {
        match self {
            IrlRun::MaxEnt(m) => m.run_to_convergence(),
            IrlRun::Projection(p) => p.run_to_convergence(),
        }
    }
    pub fn progress(&self) -> Progress {
        match self {
            IrlRun::MaxEnt(m) => m.progress(),
            IrlRun::Projection(p) => p.progress(),
        }
    }
    pub fn iterations(&self) -> usize {
        self.history().len()
    }
    pub fn history(&self) -> &[Iteration] {
        match self {
            IrlRun::MaxEnt(m) => m.history(),
            IrlRun::Projection(p) => p.history(),
        }
    }
    /// The inferred R(s) per cell (0 on walls).
    pub fn reward(&self) -> Vec<f64> {
        match self {
            IrlRun::MaxEnt(m) => m.reward(),
            IrlRun::Projection(p) => p.reward(),
        }
    }
    /// μ̃(s) per cell.
    pub fn expert_visitation(&self) -> &[f64] {
        match self {
            IrlRun::MaxEnt(m) => m.expert_visitation(),
            IrlRun::Projection(p) => p.expert_visitation(),
        }
    }
    /// μ(s) per cell: MaxEnt's soft policy, the projection's mixture.
    pub fn learner_visitation(&self) -> &[f64] {
        match self {
            IrlRun::MaxEnt(m) => m.learner_visitation(),
            IrlRun::Projection(p) => p.learner_visitation(),
        }
    }
    /// μ̃(s) − μ(s) per cell.
    pub fn visitation_difference(&self) -> Vec<f64> {
        self.expert_visitation()
            .iter()
            .zip(self.learner_visitation())
            .map(|(e, l)| e - l)
            .collect()
    }
    /// MaxEnt: the mean log-likelihood of the demonstrated actions under the
    /// current θ's soft-optimal policy (θ = 0 before the first step); the
    /// projection method: `None`.
    pub fn log_likelihood(&self) -> Option<f64> {
        match self {
            IrlRun::MaxEnt(m) => Some(m.action_log_likelihood()),
            IrlRun::Projection(_) => None,
        }
    }
    pub fn horizon(&self) -> usize {
        match self {
            IrlRun::MaxEnt(m) => m.horizon(),
            IrlRun::Projection(p) => p.horizon(),
        }
    }
    pub fn features(&self) -> &Features {
        match self {
            IrlRun::MaxEnt(m) => m.features(),
            IrlRun::Projection(p) => p.features(),
        }
    }
}

/// Values per cell mapped to [0, 1] by (v − min) / (max − min) over the
/// non-wall cells (all 0.5 when they are equal); `None` on walls. Used to
/// show an inferred reward next to the true one (see the module docs).
pub fn normalise(grid: &Gridworld, values: &[f64]) -> Vec<Option<f64>> {
    let cells = grid.cells();
    let (lo, hi) = cells
        .iter()
        .zip(values)
        .filter(|(c, _)| !c.is_wall())
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), (_, &v)| {
            (lo.min(v), hi.max(v))
        });
    cells
        .iter()
        .zip(values)
        .map(|(c, &v)| (!c.is_wall()).then(|| if hi - lo > 0.0 { (v - lo) / (hi - lo) } else { 0.5 }))
        .collect()
}

/// The layout's own reward per cell, for the heat map beside the inferred
/// one: R(s) of open cells (the living reward or the cell's own) and R(t) of
/// terminals; in the transition convention these are the r(s') paid on
/// entering the cell. 0 on walls.
pub fn true_reward(grid: &Gridworld) -> Vec<f64> {
    (0..grid.cells().len())
        .map(|s| {
            let (r, c) = grid.position(s);
            if grid.cell(r, c).is_wall() {
                0.0
            } else {
                grid.cell_reward(r, c)
            }
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::gridworld::presets;

    #[test]
    fn normalise_maps_the_range_to_zero_one() {
        let g = presets::find("aima-4x3").unwrap().layout();
        let r = true_reward(&g);
        assert_eq!(r[g.index(0, 3)], 1.0);
        assert_eq!(r[g.index(1, 3)], -1.0);
        assert_eq!(r[g.index(0, 0)], -0.04);
        let shown = normalise(&g, &r);
        assert_eq!(shown[g.index(0, 3)], Some(1.0));
        assert_eq!(shown[g.index(1, 3)], Some(0.0));
        assert_eq!(shown[g.index(1, 1)], None);
        assert!((shown[g.index(0, 0)].unwrap() - 0.48).abs() < 1e-12);
        // Shift and scale do not change it.
        let moved: Vec<f64> = r.iter().map(|x| 3.0 * x - 7.0).collect();
        let again = normalise(&g, &moved);
        for (a, b) in shown.iter().zip(&again) {
            assert!(a.zip(*b).is_none_or(|(a, b)| (a - b).abs() < 1e-12));
        }
        assert!(normalise(&g, &[2.0; 12]).iter().flatten().all(|&x| x == 0.5));
    }

    #[test]
    fn default_horizon() {
        assert_eq!(super::default_horizon(10, 1.0), 20);
        // γ = 0.9: ⌈ln 1e-6 / ln 0.9⌉ = 132.
        assert_eq!(super::default_horizon(10, 0.9), 20);
        assert_eq!(super::default_horizon(83, 0.9), 132);
        assert_eq!(super::default_horizon(200, 0.9), 200);
        assert_eq!(super::default_horizon(7, 0.0), 7);
    }
}
