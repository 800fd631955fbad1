//! Maximum-entropy inverse RL (Ziebart, Maas, Bagnell & Dey 2008), in the
//! maximum-causal-entropy form (Ziebart 2010) that is exact for noisy moves.
//!
//! **Soft-optimal policy** of R_θ(s) = θ · φ(s), by a backward soft value
//! iteration over the horizon H (trajectories end at a terminal or are cut
//! off at H, see [`super::problem`]):
//!
//! ```text
//! V_H(s) = 0 (s open),   V_t(t) = R(t) (t terminal),
//! Q_t(s, a) = R(s) + γ Σ_{s'} P(s'|s, a) V_{t+1}(s'),
//! V_t(s) = log Σ_a exp Q_t(s, a),   π_t(a|s) = exp(Q_t(s, a) − V_t(s)).
//! ```
//!
//! (Ziebart et al. 2008's Algorithm 1 takes log Σ_{s'} P e^{V} in place of
//! Σ_{s'} P V; the two agree for deterministic moves, and the form above is
//! the one whose forward pass over the true P gives the exact gradient.)
//!
//! **Objective**, with f̃ the expert's mean discounted feature counts and ρ
//! the demonstrations' start distribution:
//!
//! ```text
//! ℓ(θ) = θ · f̃ − Σ_s ρ(s) V_0(s) − (λ/2) ‖θ‖²,
//! ∇ℓ(θ) = f̃ − E_πθ[f] − λ θ = Σ_s (μ̃(s) − μ(s)) φ(s) − λ θ,
//! ```
//!
//! μ(s) the forward pass's state-visitation frequencies under π_t. Σ ρ V_0
//! is log Z(θ), the log-partition function, so ℓ + (λ/2)‖θ‖² is the dual of
//! the maximum-causal-entropy problem, whose maximiser matches the expert's
//! feature expectations (up to λθ). ℓ is concave (V_0 is convex in θ),
//! strictly with λ > 0, so gradient ascent finds its maximum.
//!
//! **ℓ is not the demonstrations' log-likelihood.** Writing log π_k(a|s) =
//! Q_k(s, a) − V_k(s) out along a demonstration s_0, a_0, …, s_T and
//! telescoping the V terms gives
//!
//! ```text
//! θ · f(ζ) − V_0(s_0) = Σ_{k<T} γ^k log π_k(a_k|s_k)
//!                     + Σ_{k<T} γ^{k+1} [V_{k+1}(s_{k+1}) − Σ_{s'} P(s'|s_k, a_k) V_{k+1}(s')]
//!                     − [s_T open and T < H] γ^T V_T(s_T).
//! ```
//!
//! The middle sum is how much better the demonstrated moves landed than
//! P(·|s, a) expects, in V; the last term the soft value of the steps a
//! demonstration stopped short of. Both vanish for deterministic moves and
//! demonstrations that end at a terminal or at H; then ℓ + (λ/2)‖θ‖² is the
//! mean discounted log-likelihood (1/N) Σ_i Σ_k γ^k log π_k(a_k|s_k) of the
//! demonstrated actions, for γ = 1 the log-likelihood itself. Otherwise they
//! can make ℓ positive, which a log-likelihood never is: on the five noisy
//! demonstrations the Demonstrations view generates on `irl-goal-pit`, ℓ
//! ends at +2.1 with one-hot and +66 with hand-made features, where the
//! log-likelihood ends at −1.8 and −1.0. So a run reports the
//! log-likelihood itself, [`MaxEnt::action_log_likelihood`], in every
//! [`Iteration`], and ℓ is named the MaxEnt objective. The ascent raises the
//! log-likelihood too, but not at every step.
//!
//! **Steps**: θ ← θ + η ∇ℓ from θ = 0 (R = 0: the soft policy weighs each
//! move by the number of paths on from it within H, so it is uniform where
//! every move has as many and shuns the terminals, where paths end). Each step
//! first tries the Barzilai–Borwein step η = s·s / s·y (s the last change of
//! θ, y the last decrease of ∇ℓ; η = 1 at the start) and backtracks from it
//! (Armijo: accept when ℓ rises by at least c η ‖∇ℓ‖², else halve η), so ℓ
//! never decreases. The run has
//! converged when ‖∇ℓ‖∞ < tolerance; it has stalled when no step along ∇ℓ
//! raises ℓ any more (f64's precision).

use super::features::{FeatureSet, Features};
use super::plan::reward_layout;
use super::problem::{Problem, MAX_POLICY_ENTRIES};
use super::{exp, ln, IrlError, Iteration, Progress, MAX_ITERATIONS};
use crate::demos::Demonstrations;
use crate::gridworld::Gridworld;
use serde::{Deserialize, Serialize};

/// Default L2 penalty λ: small beside f̃'s entries (order 1), enough to keep
/// θ finite where no demonstration passed.
pub const DEFAULT_L2: f64 = 0.01;
/// Default threshold on ‖∇ℓ‖∞.
pub const DEFAULT_TOLERANCE: f64 = 1e-4;
/// Default iteration cap.
pub const DEFAULT_MAX_ITERATIONS: usize = 5000;
/// Armijo's sufficient-increase constant c.
const ARMIJO: f64 = 1e-4;
/// Halvings of η tried in one step before giving up.
const MAX_BACKTRACKS: usize = 60;
/// The first step size η.
const INITIAL_STEP: f64 = 1.0;
/// η stays within these bounds.
const MAX_STEP: f64 = 1e6;
const MIN_STEP: f64 = 1e-6;

/// The settings of a MaxEnt run.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct MaxEntConfig {
    pub features: FeatureSet,
    /// H; `None` takes [`super::default_horizon`] (twice the longest demonstration).
    pub horizon: Option<usize>,
    /// λ ≥ 0.
    pub l2: f64,
    /// Threshold on ‖∇ℓ‖∞, > 0.
    pub tolerance: f64,
    pub max_iterations: usize,
}

impl Default for MaxEntConfig {
    /// One-hot features, H = twice the longest demonstration, λ = [`DEFAULT_L2`],
    /// tolerance [`DEFAULT_TOLERANCE`], [`DEFAULT_MAX_ITERATIONS`].
    fn default() -> Self {
        MaxEntConfig {
            features: FeatureSet::OneHot,
            horizon: None,
            l2: DEFAULT_L2,
            tolerance: DEFAULT_TOLERANCE,
            max_iterations: DEFAULT_MAX_ITERATIONS,
        }
    }
}

/// The soft-optimal policy and values of one θ.
#[derive(Debug, Clone, PartialEq)]
struct SoftSolution {
    /// π_t(a|s) at `[(t · open + i) · 4 + a]`.
    policy: Vec<f64>,
    /// V_0 per cell.
    value: Vec<f64>,
}

/// A MaxEnt IRL run.
#[derive(Debug, Clone, PartialEq)]
pub struct MaxEnt {
    problem: Problem,
    config: MaxEntConfig,
    theta: Vec<f64>,
    soft: SoftSolution,
    /// Scratch for line-search trials.
    trial: SoftSolution,
    objective: f64,
    gradient: Vec<f64>,
    learner_visitation: Vec<f64>,
    step_size: f64,
    history: Vec<Iteration>,
    progress: Progress,
}

impl MaxEnt {
    pub fn new(grid: &Gridworld, demonstrations: &Demonstrations, config: &MaxEntConfig) -> Result<Self, IrlError> {
        if !(config.l2 >= 0.0 && config.l2.is_finite()) {
            return Err(IrlError::Setting {
                name: "L2 penalty λ",
                value: config.l2,
                expected: "it must be a finite number ≥ 0",
            });
        }
        if !(config.tolerance > 0.0 && config.tolerance.is_finite()) {
            return Err(IrlError::Setting {
                name: "tolerance",
                value: config.tolerance,
                expected: "it must be a finite number > 0",
            });
        }
        if config.max_iterations > MAX_ITERATIONS {
            return Err(IrlError::Setting {
                name: "iterations",
                value: config.max_iterations as f64,
                expected: "at most 1000000",
            });
        }
        let problem = Problem::new(grid, demonstrations, config.features, config.horizon)?;
        let entries = problem.horizon.saturating_mul(problem.open.len()).saturating_mul(4);
        if entries > MAX_POLICY_ENTRIES {
            return Err(IrlError::PolicyTable {
                horizon: problem.horizon,
                open: problem.open.len(),
                entries,
            });
        }
        let empty = SoftSolution {
            policy: vec![0.0; entries],
            value: vec![0.0; problem.num_cells()],
        };
        let mut run = MaxEnt {
            theta: vec![0.0; problem.features.len()],
            soft: empty.clone(),
            trial: empty,
            objective: 0.0,
            gradient: Vec::new(),
            learner_visitation: Vec::new(),
            step_size: INITIAL_STEP,
            history: Vec::new(),
            progress: Progress::Running,
            config: *config,
            problem,
        };
        let theta = run.theta.clone();
        run.objective = run.problem_objective(&theta, true);
        run.refresh_gradient();
        if run.gradient_norm() < run.config.tolerance {
            run.progress = Progress::Converged;
        }
        Ok(run)
    }

    /// The backward pass for reward `reward` into `out`, on the layout's
    /// compiled model with R̂ as its rewards
    /// ([`q_all`](crate::gridworld::GridModel::q_all) gives
    /// R̂(s) + γ Σ P V(s') for all four actions at once). `false` when R̂
    /// leaves the range a layout accepts (a trial step far too long).
    fn backward(problem: &Problem, reward: &[f64], out: &mut SoftSolution) -> bool {
        let Ok(layout) = reward_layout(&problem.grid, reward) else {
            return false;
        };
        let model = layout.model();
        let n = problem.num_cells();
        let open = problem.open.len();
        let mut next = vec![0.0; n];
        for &t in &problem.terminals {
            next[t] = reward[t];
        }
        let mut current = next.clone();
        for t in (0..problem.horizon).rev() {
            let policy = &mut out.policy[t * open * 4..(t + 1) * open * 4];
            for (&s, pi) in problem.open.iter().zip(policy.chunks_exact_mut(4)) {
                let q = model.q_all(s, &next);
                let m = q[0].max(q[1]).max(q[2].max(q[3]));
                // exp(q_a − m) is 1 for the largest; skipping its exp keeps the bits.
                let e = q.map(|x| if x == m { 1.0 } else { exp(x - m) });
                let sum = e[0] + e[1] + e[2] + e[3];
                current[s] = m + ln(sum);
                let inverse = 1.0 / sum;
                for (p, e) in pi.iter_mut().zip(e) {
                    *p = e * inverse;
                }
            }
            std::mem::swap(&mut current, &mut next);
        }
        out.value.copy_from_slice(&next);
        true
    }

    /// ℓ(θ), leaving the soft solution in `self.soft` (`keep`) or
    /// `self.trial`; −∞ when θ's reward is out of range.
    fn problem_objective(&mut self, theta: &[f64], keep: bool) -> f64 {
        let reward = self.problem.features.reward(theta);
        let out = if keep { &mut self.soft } else { &mut self.trial };
        if !Self::backward(&self.problem, &reward, out) {
            return f64::NEG_INFINITY;
        }
        let value = &out.value;
        let linear: f64 = theta
            .iter()
            .zip(&self.problem.expert_features)
            .map(|(a, b)| a * b)
            .sum();
        let partition: f64 = self.problem.start.iter().map(|&(s, p)| p * value[s]).sum();
        let penalty = 0.5 * self.config.l2 * theta.iter().map(|x| x * x).sum::<f64>();
        linear - partition - penalty
    }

    fn refresh_gradient(&mut self) {
        let open = self.problem.open.len();
        let policy = &self.soft.policy;
        self.learner_visitation = self.problem.visitation(|t, i| {
            let k = (t * open + i) * 4;
            [policy[k], policy[k + 1], policy[k + 2], policy[k + 3]]
        });
        let learner = self.problem.features.expectations(&self.learner_visitation);
        self.gradient = self
            .problem
            .expert_features
            .iter()
            .zip(&learner)
            .zip(&self.theta)
            .map(|((e, l), th)| e - l - self.config.l2 * th)
            .collect();
    }

    /// ℓ at any θ (for checking the gradient; the run is not changed).
    pub fn objective_at(&self, theta: &[f64]) -> f64 {
        let mut copy = self.clone();
        copy.problem_objective(theta, false)
    }

    /// ∇ℓ at any θ (the run is not changed).
    pub fn gradient_at(&self, theta: &[f64]) -> Vec<f64> {
        let mut copy = self.clone();
        copy.theta = theta.to_vec();
        copy.problem_objective(theta, true);
        copy.refresh_gradient();
        copy.gradient
    }

    /// One gradient-ascent step; `None` once converged or stalled.
    pub fn step(&mut self) -> Option<Iteration> {
        if matches!(self.progress, Progress::Converged | Progress::Stalled) {
            return None;
        }
        let g2: f64 = self.gradient.iter().map(|g| g * g).sum();
        let mut eta = self.step_size;
        let mut accepted = None;
        for _ in 0..MAX_BACKTRACKS {
            let candidate: Vec<f64> = self
                .theta
                .iter()
                .zip(&self.gradient)
                .map(|(t, g)| t + eta * g)
                .collect();
            let value = self.problem_objective(&candidate, false);
            if value.is_finite() && value >= self.objective + ARMIJO * eta * g2 {
                accepted = Some((candidate, value));
                break;
            }
            eta *= 0.5;
        }
        let Some((theta, value)) = accepted else {
            self.progress = Progress::Stalled;
            return None;
        };
        let previous_theta = std::mem::replace(&mut self.theta, theta);
        let previous_gradient = std::mem::take(&mut self.gradient);
        self.objective = value;
        std::mem::swap(&mut self.soft, &mut self.trial);
        self.refresh_gradient();
        // Barzilai–Borwein: η = s·s / s·y with s = Δθ, y = −Δ∇ℓ (> 0 for a concave ℓ).
        let (mut ss, mut sy) = (0.0, 0.0);
        for ((t, t0), (g, g0)) in self
            .theta
            .iter()
            .zip(&previous_theta)
            .zip(self.gradient.iter().zip(&previous_gradient))
        {
            let (step, change) = (t - t0, g0 - g);
            ss += step * step;
            sy += step * change;
        }
        self.step_size = if sy > 0.0 && (ss / sy).is_finite() {
            (ss / sy).clamp(MIN_STEP, MAX_STEP)
        } else {
            (eta * 2.0).min(MAX_STEP)
        };
        let record = Iteration {
            iteration: self.history.len() + 1,
            objective: value,
            residual: self.gradient_norm(),
            step: eta,
            log_likelihood: Some(self.action_log_likelihood()),
        };
        self.history.push(record);
        self.progress = if record.residual < self.config.tolerance {
            Progress::Converged
        } else if self.history.len() >= self.config.max_iterations {
            Progress::IterationCap
        } else {
            Progress::Running
        };
        Some(record)
    }

    /// Up to `n` iterations (a UI's chunk per frame), stopping early when
    /// the run converges, stalls or reaches its iteration cap; the number
    /// done. [`Self::step`] alone goes on past the cap.
    pub fn run(&mut self, n: usize) -> usize {
        let mut done = 0;
        while done < n && self.step().is_some() {
            done += 1;
            if self.progress != Progress::Running {
                break;
            }
        }
        done
    }

    /// Steps until converged or the iteration cap.
    pub fn run_to_convergence(&mut self) -> Progress {
        while self.history.len() < self.config.max_iterations && self.step().is_some() {}
        if self.progress == Progress::Running {
            self.progress = Progress::IterationCap;
        }
        self.progress
    }

    pub fn progress(&self) -> Progress {
        self.progress
    }
    pub fn history(&self) -> &[Iteration] {
        &self.history
    }
    pub fn config(&self) -> &MaxEntConfig {
        &self.config
    }
    /// θ.
    pub fn theta(&self) -> &[f64] {
        &self.theta
    }
    /// ℓ(θ) at the current θ: the MaxEnt objective, not a log-likelihood.
    pub fn objective(&self) -> f64 {
        self.objective
    }
    /// ∇ℓ(θ) at the current θ.
    pub fn gradient(&self) -> &[f64] {
        &self.gradient
    }
    /// ‖∇ℓ(θ)‖∞.
    pub fn gradient_norm(&self) -> f64 {
        self.gradient.iter().fold(0.0, |m, g| m.max(g.abs()))
    }
    /// R_θ(s) per cell (0 on walls).
    pub fn reward(&self) -> Vec<f64> {
        self.problem.features.reward(&self.theta)
    }
    pub fn features(&self) -> &Features {
        &self.problem.features
    }
    pub fn horizon(&self) -> usize {
        self.problem.horizon
    }
    /// μ̃(s).
    pub fn expert_visitation(&self) -> &[f64] {
        &self.problem.expert_visitation
    }
    /// μ(s) of the soft-optimal policy at the current θ.
    pub fn learner_visitation(&self) -> &[f64] {
        &self.learner_visitation
    }
    /// f̃.
    pub fn expert_features(&self) -> &[f64] {
        &self.problem.expert_features
    }
    /// V_0(s) of the current θ (log Z of the trajectories from s).
    pub fn soft_value(&self) -> &[f64] {
        &self.soft.value
    }
    /// π_0(·|s) of the current θ per cell, `None` on walls and terminals.
    pub fn soft_policy(&self) -> Vec<Option<[f64; 4]>> {
        (0..self.problem.num_cells())
            .map(|s| {
                let i = self.problem.open_index[s];
                (i != u32::MAX).then(|| {
                    let k = i as usize * 4;
                    let p = &self.soft.policy[k..k + 4];
                    [p[0], p[1], p[2], p[3]]
                })
            })
            .collect()
    }
    /// (1/N) Σ_i Σ_k log π_k(a_k^i | s_k^i): the mean log-likelihood of the
    /// demonstrated actions under the current θ's soft-optimal policy, step k
    /// of a demonstration read at time k (undiscounted; ≤ 0, as every
    /// π_k(a|s) ≤ 1). What the views and the command line report as the
    /// fit to the demonstrations, in place of ℓ (see the module docs).
    pub fn action_log_likelihood(&self) -> f64 {
        let open = self.problem.open.len();
        let n = self.problem.demonstrations.len() as f64;
        self.problem
            .demonstrations
            .iter()
            .map(|t| {
                t.states
                    .iter()
                    .zip(&t.actions)
                    .enumerate()
                    .map(|(k, (&s, a))| {
                        let i = self.problem.open_index[s] as usize;
                        ln(self.soft.policy[(k * open + i) * 4 + a.index()])
                    })
                    .sum::<f64>()
            })
            .sum::<f64>()
            / n
    }
}
