//! Policy search by finite differences, as in the robot-learning notes:
//!
//! ```text
//! θ_{i+1} = θ_i + α ∇_θ J
//! ∇_θ J ≈ (ΔΘᵀ ΔΘ)⁻¹ ΔΘᵀ ΔĴ
//! ```
//!
//! where ΔΘ stacks p perturbations Δθ_1 … Δθ_p as rows (p × 5) and ΔĴ stacks
//! their influences on the return, ΔĴ_k ≈ J(θ_i + Δθ_k) − J(θ_i). That is the
//! least-squares fit of the linear model ΔĴ ≈ ΔΘ ∇J, solved here through the
//! 5 × 5 normal equations by Gaussian elimination with partial pivoting.
//!
//! The policy is linear and deterministic, θ = w: push right iff
//! w · (x, ẋ, θ, θ̇, 1) > 0 ([`LinearPolicy`]), starting from w = 0 (always
//! push left). J(w) is estimated by the mean return of `rollouts` episodes;
//! the reference policy and every perturbed one are run from the *same*
//! `rollouts` random start states in an iteration (common random numbers), so
//! ΔĴ measures the perturbation and not the luck of the starts. The
//! perturbations are Gaussian, N(0, σ²) in each component.
//!
//! One iteration is therefore (1 + p) · rollouts episodes; training advances
//! one episode at a time (the iteration's perturbations and starts are drawn
//! when it begins), so chunks of any size give the same run. The greedy policy
//! is the current reference w.

use super::physics::{rollout, Action, Params, State};
use super::{solve, standard_normal, Learner, LearnerError, LinearPolicy};
use rand::RngCore;
use serde::{Deserialize, Serialize};

/// The number of policy parameters: (x, ẋ, θ, θ̇, bias).
pub const DIM: usize = 5;

/// Hyper-parameters of the finite-difference search.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct FiniteDifferenceConfig {
    /// α in (0, 1e6].
    pub step_size: f64,
    /// σ of each perturbation component, in (0, 1e3].
    pub perturbation: f64,
    /// p, perturbations per iteration, in [5, 1000] (at least one per parameter).
    pub perturbations: usize,
    /// Episodes per estimate of J, in [1, 1000].
    pub rollouts: usize,
}

impl Default for FiniteDifferenceConfig {
    /// Tuned on the default [`Params`] with `examples/cartpole_learning.rs`:
    /// α = 0.0002 (J is in steps, so ∇J is large), σ = 0.2, p = 10 and one
    /// rollout per estimate (the common start makes one enough; more rollouts
    /// only cost episodes).
    fn default() -> Self {
        FiniteDifferenceConfig {
            step_size: 0.0002,
            perturbation: 0.2,
            perturbations: 10,
            rollouts: 1,
        }
    }
}

impl FiniteDifferenceConfig {
    pub fn validate(&self) -> Result<(), LearnerError> {
        let bad = |name: &'static str, value: f64| Err(LearnerError::Config { name, value });
        if !(self.step_size > 0.0 && self.step_size <= 1e6) {
            return bad("step_size", self.step_size);
        }
        if !(self.perturbation > 0.0 && self.perturbation <= 1e3) {
            return bad("perturbation", self.perturbation);
        }
        if !(DIM..=1000).contains(&self.perturbations) {
            return bad("perturbations", self.perturbations as f64);
        }
        if !(1..=1000).contains(&self.rollouts) {
            return bad("rollouts", self.rollouts as f64);
        }
        Ok(())
    }
}

/// The iteration in progress.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
struct Iteration {
    /// Δθ_1 … Δθ_p.
    deltas: Vec<[f64; DIM]>,
    /// The common start states.
    starts: Vec<State>,
    /// Returns so far: policy 0 is the reference, k ≥ 1 is θ + Δθ_k; policy
    /// `j` from start `r` is entry `j * rollouts + r`.
    returns: Vec<f64>,
}

/// Finite-difference policy search over a [`LinearPolicy`].
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct FiniteDifference {
    params: Params,
    config: FiniteDifferenceConfig,
    policy: LinearPolicy,
    iteration: Option<Iteration>,
    episodes: usize,
    iterations: usize,
    /// The last gradient estimate (zero before the first).
    gradient: [f64; DIM],
}

impl FiniteDifference {
    pub fn new(params: Params, config: FiniteDifferenceConfig) -> Result<FiniteDifference, LearnerError> {
        params.validate()?;
        config.validate()?;
        Ok(FiniteDifference {
            params,
            config,
            policy: LinearPolicy::default(),
            iteration: None,
            episodes: 0,
            iterations: 0,
            gradient: [0.0; DIM],
        })
    }

    pub fn config(&self) -> &FiniteDifferenceConfig {
        &self.config
    }
    /// The reference policy θ_i.
    pub fn policy(&self) -> &LinearPolicy {
        &self.policy
    }
    /// Completed iterations (gradient steps attempted).
    pub fn iterations(&self) -> usize {
        self.iterations
    }
    /// The last ∇J estimate.
    pub fn gradient(&self) -> [f64; DIM] {
        self.gradient
    }

    fn episode_return(&self, policy: &LinearPolicy, start: State) -> (usize, f64) {
        let r = rollout(&self.params, start, |s| policy.action(s));
        (r.length, self.params.reward.episode_return(r.length, r.terminated))
    }

    fn train_one(&mut self, rng: &mut dyn RngCore) -> usize {
        let c = self.config;
        let mut it = match self.iteration.take() {
            Some(it) => it,
            None => Iteration {
                deltas: (0..c.perturbations)
                    .map(|_| std::array::from_fn(|_| c.perturbation * standard_normal(rng)))
                    .collect(),
                starts: (0..c.rollouts).map(|_| self.params.sample_start(rng)).collect(),
                returns: Vec::with_capacity((c.perturbations + 1) * c.rollouts),
            },
        };
        let k = it.returns.len();
        let (j, r) = (k / c.rollouts, k % c.rollouts);
        let mut policy = self.policy;
        if j > 0 {
            for (w, d) in policy.weights.iter_mut().zip(&it.deltas[j - 1]) {
                *w += d;
            }
        }
        let (len, ret) = self.episode_return(&policy, it.starts[r]);
        it.returns.push(ret);
        self.episodes += 1;
        if it.returns.len() == (c.perturbations + 1) * c.rollouts {
            self.finish(&it);
        } else {
            self.iteration = Some(it);
        }
        len
    }

    /// ∇J from the finished iteration, and the step.
    fn finish(&mut self, it: &Iteration) {
        let m = self.config.rollouts;
        let mean = |j: usize| it.returns[j * m..(j + 1) * m].iter().sum::<f64>() / m as f64;
        let j_ref = mean(0);
        let dj: Vec<f64> = (1..=it.deltas.len()).map(|j| mean(j) - j_ref).collect();
        self.iterations += 1;
        if let Some(g) = least_squares(&it.deltas, &dj) {
            self.gradient = g;
            for (w, g) in self.policy.weights.iter_mut().zip(g) {
                *w += self.config.step_size * g;
            }
        }
    }
}

/// Solves (ΔΘᵀΔΘ) g = ΔΘᵀ ΔĴ; `None` when ΔΘᵀΔΘ is (numerically) singular.
pub fn least_squares(deltas: &[[f64; DIM]], dj: &[f64]) -> Option<[f64; DIM]> {
    let mut a = [[0.0; DIM]; DIM];
    let mut b = [0.0; DIM];
    for (d, y) in deltas.iter().zip(dj) {
        for i in 0..DIM {
            for k in 0..DIM {
                a[i][k] += d[i] * d[k];
            }
            b[i] += d[i] * y;
        }
    }
    solve(a, b)
}

impl Learner for FiniteDifference {
    fn name(&self) -> &'static str {
        "finite-difference"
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
        self.policy.action(state)
    }
}
