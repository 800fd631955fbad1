//! The projection method of apprenticeship learning (Abbeel & Ng 2004,
//! §3.1), on the same feature expectations as [`super::maxent`]:
//! f(π) = E_π[Σ γ^k φ(s_k)] from the demonstrations' start distribution
//! over the horizon H (see [`super::problem`]), f̃ the expert's.
//!
//! ```text
//! π_0 = the uniform random policy,  μ̄_0 = f(π_0),  w_1 = f̃ − μ̄_0;
//! iteration i ≥ 1:  π_i = the greedy policy of value iteration for R = w_i · φ,
//!                   d = f(π_i) − μ̄_{i−1},
//!                   α = clamp(d · (f̃ − μ̄_{i−1}) / (d · d), 0, 1),
//!                   μ̄_i = μ̄_{i−1} + α d   (the projection of f̃ on the segment),
//!                   w_{i+1} = f̃ − μ̄_i,   t_i = ‖w_{i+1}‖₂.
//! ```
//!
//! t_i never increases; the run has converged when t_i < tolerance (the
//! mixture of π_0, …, π_i with the weights the projections imply matches the
//! expert's feature expectations within it), and has stalled when an
//! iteration's policy brings no new direction (α = 0: π_i is optimal for
//! w_i yet no closer, so no mixture of optimal policies gets nearer). Unlike MaxEnt it yields no single
//! reward: the rewards w_i are directions along which the expert still beats
//! the mixture, and they shrink towards 0 as it converges. Abbeel & Ng leave
//! the choice of the final policy to the user; [`Projection::reward`] takes
//! the w_i whose own optimal policy π_i comes closest to f̃, so that reward
//! and policy belong together.

use super::features::{FeatureSet, Features};
use super::plan::plan;
use super::problem::Problem;
use super::{IrlError, Iteration, Progress, MAX_ITERATIONS};
use crate::demos::Demonstrations;
use crate::gridworld::{Action, Gridworld};
use serde::{Deserialize, Serialize};

/// Default threshold on ‖f̃ − μ̄‖₂.
pub const DEFAULT_TOLERANCE: f64 = 1e-3;
/// Default iteration cap.
pub const DEFAULT_MAX_ITERATIONS: usize = 200;

/// The settings of a projection run.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct ProjectionConfig {
    pub features: FeatureSet,
    /// H; `None` takes [`super::default_horizon`] (twice the longest demonstration).
    pub horizon: Option<usize>,
    /// Threshold on ‖f̃ − μ̄‖₂, > 0.
    pub tolerance: f64,
    pub max_iterations: usize,
}

impl Default for ProjectionConfig {
    fn default() -> Self {
        ProjectionConfig {
            features: FeatureSet::OneHot,
            horizon: None,
            tolerance: DEFAULT_TOLERANCE,
            max_iterations: DEFAULT_MAX_ITERATIONS,
        }
    }
}

/// One policy π_i of the run with the reward it is optimal for.
#[derive(Debug, Clone, PartialEq)]
pub struct Candidate {
    /// w_i (feature weights).
    pub weights: Vec<f64>,
    /// π_i per cell (`None` on walls and terminals).
    pub policy: Vec<Option<Action>>,
    /// f(π_i).
    pub features: Vec<f64>,
    /// ‖f̃ − f(π_i)‖₂.
    pub distance: f64,
}

/// A projection-method run.
#[derive(Debug, Clone, PartialEq)]
pub struct Projection {
    problem: Problem,
    config: ProjectionConfig,
    /// μ̄ in feature space.
    mixture: Vec<f64>,
    /// The mixture's state-visitation frequencies per cell.
    mixture_visitation: Vec<f64>,
    /// The mixture weights of π_0 (index 0, the random policy) and of the candidates.
    weights: Vec<f64>,
    candidates: Vec<Candidate>,
    history: Vec<Iteration>,
    progress: Progress,
}

fn distance(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(x, y)| (x - y) * (x - y)).sum::<f64>().sqrt()
}

impl Projection {
    pub fn new(grid: &Gridworld, demonstrations: &Demonstrations, config: &ProjectionConfig) -> Result<Self, IrlError> {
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
        let mixture_visitation = problem.visitation(|_, _| [0.25; 4]);
        let mixture = problem.features.expectations(&mixture_visitation);
        let progress = if distance(&problem.expert_features, &mixture) < config.tolerance {
            Progress::Converged
        } else {
            Progress::Running
        };
        Ok(Projection {
            problem,
            config: *config,
            mixture,
            mixture_visitation,
            weights: vec![1.0],
            candidates: Vec::new(),
            history: Vec::new(),
            progress,
        })
    }

    /// w for the next iteration: f̃ − μ̄.
    pub fn next_weights(&self) -> Vec<f64> {
        self.problem
            .expert_features
            .iter()
            .zip(&self.mixture)
            .map(|(e, m)| e - m)
            .collect()
    }

    /// One iteration; `None` once converged or stalled.
    pub fn step(&mut self) -> Option<Iteration> {
        if matches!(self.progress, Progress::Converged | Progress::Stalled) {
            return None;
        }
        let w = self.next_weights();
        let reward = self.problem.features.reward(&w);
        let Ok(planned) = plan(&self.problem.grid, &reward, self.problem.horizon) else {
            // w · φ beyond ±1e6 (only with huge horizons): no policy to add.
            self.progress = Progress::Stalled;
            return None;
        };
        let policy = planned.policy.clone();
        let index: Vec<usize> = policy.iter().map(|a| a.map_or(0, Action::index)).collect();
        let open = &self.problem.open;
        let visitation = self.problem.visitation(|_, i| {
            let mut p = [0.0; 4];
            p[index[open[i]]] = 1.0;
            p
        });
        let f = self.problem.features.expectations(&visitation);
        let d: Vec<f64> = f.iter().zip(&self.mixture).map(|(a, b)| a - b).collect();
        let dd: f64 = d.iter().map(|x| x * x).sum();
        let along: f64 = d.iter().zip(&w).map(|(a, b)| a * b).sum();
        let alpha = if dd > 0.0 { (along / dd).clamp(0.0, 1.0) } else { 0.0 };
        for (m, x) in self.mixture.iter_mut().zip(&d) {
            *m += alpha * x;
        }
        for (m, v) in self.mixture_visitation.iter_mut().zip(&visitation) {
            *m += alpha * (v - *m);
        }
        for c in &mut self.weights {
            *c *= 1.0 - alpha;
        }
        self.weights.push(alpha);
        let own = distance(&self.problem.expert_features, &f);
        self.candidates.push(Candidate {
            weights: w,
            policy,
            features: f,
            distance: own,
        });
        let t = distance(&self.problem.expert_features, &self.mixture);
        let record = Iteration {
            iteration: self.history.len() + 1,
            objective: t,
            residual: own,
            step: alpha,
            log_likelihood: None,
        };
        self.history.push(record);
        self.progress = if t < self.config.tolerance {
            Progress::Converged
        } else if alpha == 0.0 {
            Progress::Stalled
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

    /// Iterates until converged or the iteration cap.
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
    /// π_1, π_2, … with their rewards and feature expectations.
    pub fn candidates(&self) -> &[Candidate] {
        &self.candidates
    }
    /// The mixture weights: index 0 is π_0 (the random policy), index i is π_i.
    pub fn mixture_weights(&self) -> &[f64] {
        &self.weights
    }
    /// The candidate whose f(π_i) is closest to f̃ (the first of equals).
    pub fn best(&self) -> Option<&Candidate> {
        self.candidates
            .iter()
            .fold(None, |best: Option<&Candidate>, c| match best {
                Some(b) if b.distance <= c.distance => Some(b),
                _ => Some(c),
            })
    }
    /// The best candidate's w · φ per cell; before the first iteration,
    /// w_1 · φ.
    pub fn reward(&self) -> Vec<f64> {
        match self.best() {
            Some(c) => self.problem.features.reward(&c.weights),
            None => self.problem.features.reward(&self.next_weights()),
        }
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
    /// The mixture's μ(s).
    pub fn learner_visitation(&self) -> &[f64] {
        &self.mixture_visitation
    }
    /// f̃.
    pub fn expert_features(&self) -> &[f64] {
        &self.problem.expert_features
    }
    /// μ̄.
    pub fn mixture_features(&self) -> &[f64] {
        &self.mixture
    }
}
