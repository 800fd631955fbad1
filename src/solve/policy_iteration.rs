//! Policy evaluation and policy iteration (the Dresden notes' "Policy
//! iteration"; AIMA Figure 17.7).
//!
//! **Evaluation** of a policy π solves
//!
//! ```text
//! U^π(s) = Σ_a π(a|s) Σ_{s'} P(s'|s, a) [r(s, a, s') + γ U^π(s')]
//! ```
//!
//! either by iterative sweeps (the robot-learning notes' U_{i+1}(s) = R(s) +
//! γ Σ P(s'|s, π(s)) U_i(s')) or exactly, as the linear system
//! (I − γ P_π) U = r_π over the non-terminal states, by Gaussian elimination
//! with partial pivoting. π is deterministic or the uniform random policy.
//!
//! **Improvement**: π_{i+1}(s) = argmax_a Σ P(s'|s, a) [r + γ U^{π_i}(s')],
//! keeping π_i(s) when it is tied for the maximum (so the loop ends), else
//! the first maximiser in action order. Policy iteration alternates the two
//! until no action changes.
//!
//! The initial policy heads for the nearest terminal (fewest expected-positive
//! moves, ties by action order), which is proper wherever a terminal can be
//! reached, so that γ = 1 layouts such as AIMA's 4 × 3 evaluate exactly.

use super::backup::arg_max;
use super::{Convergence, Solution, SolveError, Stopping, DIVERGENCE_LIMIT};
use crate::mdp::Model;
use std::collections::VecDeque;

/// The largest number of non-terminal states the dense exact solve takes.
pub const MAX_EXACT_STATES: usize = 3000;

/// A policy to evaluate.
#[derive(Debug, Clone, PartialEq)]
pub enum Policy {
    /// π(s) for every state (`None` for terminals; a `None` on a
    /// non-terminal state is treated as action 0).
    Deterministic(Vec<Option<usize>>),
    /// π(a|s) = 1/|A| for every action.
    UniformRandom,
}

impl Policy {
    fn check(&self, model: &impl Model) -> Result<(), SolveError> {
        match self {
            Policy::Deterministic(p) if p.len() != model.num_states() => Err(SolveError::PolicyShape {
                got: p.len(),
                expected: model.num_states(),
            }),
            _ => Ok(()),
        }
    }

    /// Σ_a π(a|s) Σ_{s'} P(s'|s,a) [r + γ U(s')] for a non-terminal s.
    pub fn value(&self, model: &impl Model, state: usize, utility: &[f64]) -> f64 {
        match self {
            Policy::Deterministic(p) => model.q_value(state, p[state].unwrap_or(0), utility),
            Policy::UniformRandom => {
                let n = model.num_actions();
                (0..n).map(|a| model.q_value(state, a, utility)).sum::<f64>() / n as f64
            }
        }
    }

    /// π(a|s) for every action.
    fn weights(&self, model: &impl Model, state: usize) -> Vec<(usize, f64)> {
        match self {
            Policy::Deterministic(p) => vec![(p[state].unwrap_or(0), 1.0)],
            Policy::UniformRandom => {
                let n = model.num_actions();
                (0..n).map(|a| (a, 1.0 / n as f64)).collect()
            }
        }
    }
}

/// Iterative policy evaluation from `start` (synchronous sweeps).
pub fn evaluate_iterative(
    model: &impl Model,
    policy: &Policy,
    start: Vec<f64>,
    stopping: &Stopping,
) -> Result<Solution, SolveError> {
    policy.check(model)?;
    let threshold = stopping.threshold(model.discount());
    let mut current = start;
    let mut next = current.clone();
    let mut sweeps = 0;
    let mut residual = f64::INFINITY;
    let convergence = loop {
        if sweeps >= stopping.max_sweeps {
            break Convergence::SweepCap {
                cap: stopping.max_sweeps,
            };
        }
        residual = 0.0;
        for s in 0..model.num_states() {
            let v = if model.is_terminal(s) {
                model.terminal_utility(s)
            } else {
                policy.value(model, s, &current)
            };
            residual = residual.max((v - current[s]).abs());
            next[s] = v;
        }
        std::mem::swap(&mut current, &mut next);
        sweeps += 1;
        if residual < threshold {
            break Convergence::Converged;
        }
        if current.iter().any(|u| !u.is_finite() || u.abs() > DIVERGENCE_LIMIT) {
            break Convergence::Diverging;
        }
    };
    Ok(Solution {
        utility: current,
        sweeps,
        residual,
        convergence,
    })
}

/// Exact policy evaluation: solves (I − γ P_π) U = r_π.
pub fn evaluate_exact(model: &impl Model, policy: &Policy) -> Result<Vec<f64>, SolveError> {
    policy.check(model)?;
    let states: Vec<usize> = (0..model.num_states()).filter(|&s| !model.is_terminal(s)).collect();
    let n = states.len();
    if n > MAX_EXACT_STATES {
        return Err(SolveError::TooLarge {
            states: n,
            max: MAX_EXACT_STATES,
        });
    }
    let mut column = vec![usize::MAX; model.num_states()];
    for (i, &s) in states.iter().enumerate() {
        column[s] = i;
    }
    let gamma = model.discount();
    // Row i: U(s_i) − γ Σ π P U(s') over non-terminal s' = Σ π P (r + γ U(t)) over terminal t.
    let width = n + 1;
    let mut m = vec![0.0; n * width];
    for (i, &s) in states.iter().enumerate() {
        let row = &mut m[i * width..(i + 1) * width];
        row[i] += 1.0;
        for (a, w) in policy.weights(model, s) {
            model.for_each_outcome(s, a, &mut |o| {
                let p = w * o.probability;
                row[n] += p * o.reward;
                if model.is_terminal(o.next) {
                    row[n] += p * gamma * model.terminal_utility(o.next);
                } else {
                    row[column[o.next]] -= p * gamma;
                }
            });
        }
    }
    let solution = gauss(&mut m, n).map_err(|pivot| SolveError::Improper { state: states[pivot] })?;
    let mut utility: Vec<f64> = (0..model.num_states()).map(|s| model.terminal_utility(s)).collect();
    for (i, &s) in states.iter().enumerate() {
        utility[s] = solution[i];
    }
    Ok(utility)
}

/// Solves the n × (n+1) augmented system in place; Err(column) when singular.
fn gauss(m: &mut [f64], n: usize) -> Result<Vec<f64>, usize> {
    let width = n + 1;
    for col in 0..n {
        let pivot = (col..n)
            .max_by(|&a, &b| m[a * width + col].abs().total_cmp(&m[b * width + col].abs()))
            .unwrap_or(col);
        if m[pivot * width + col].abs() < 1e-12 {
            return Err(col);
        }
        if pivot != col {
            for k in 0..width {
                m.swap(col * width + k, pivot * width + k);
            }
        }
        let d = m[col * width + col];
        for row in 0..n {
            if row == col {
                continue;
            }
            let f = m[row * width + col] / d;
            if f != 0.0 {
                for k in col..width {
                    m[row * width + k] -= f * m[col * width + k];
                }
            }
        }
    }
    Ok((0..n).map(|i| m[i * width + n] / m[i * width + i]).collect())
}

/// A policy that heads for the nearest terminal: in each non-terminal state
/// the first action (in action order) that may reach a state strictly closer
/// to a terminal, distance counted in positive-probability moves.
pub fn toward_terminals(model: &impl Model) -> Vec<Option<usize>> {
    let n = model.num_states();
    // Reverse edges: s' <- s for every action with P > 0.
    let mut preds: Vec<Vec<usize>> = vec![Vec::new(); n];
    for s in 0..n {
        if model.is_terminal(s) {
            continue;
        }
        for a in 0..model.num_actions() {
            model.for_each_outcome(s, a, &mut |o| {
                if o.next != s {
                    preds[o.next].push(s)
                }
            });
        }
    }
    let mut dist = vec![usize::MAX; n];
    let mut queue = VecDeque::new();
    for (s, d) in dist.iter_mut().enumerate() {
        // Unreachable walls are terminals too; only real ones seed the search,
        // but a wall never appears as a successor so seeding it is harmless.
        if model.is_terminal(s) {
            *d = 0;
            queue.push_back(s);
        }
    }
    while let Some(t) = queue.pop_front() {
        for &s in &preds[t] {
            if dist[s] == usize::MAX {
                dist[s] = dist[t] + 1;
                queue.push_back(s);
            }
        }
    }
    (0..n)
        .map(|s| {
            if model.is_terminal(s) {
                return None;
            }
            let mut choice = 0;
            if dist[s] != usize::MAX {
                for a in 0..model.num_actions() {
                    let mut closer = false;
                    model.for_each_outcome(s, a, &mut |o| closer |= dist[o.next] < dist[s]);
                    if closer {
                        choice = a;
                        break;
                    }
                }
            }
            Some(choice)
        })
        .collect()
}

/// The policy-iteration state machine: `evaluate`, then `improve`, repeated.
#[derive(Debug, Clone, PartialEq)]
pub struct PolicyIteration {
    policy: Vec<Option<usize>>,
    utility: Vec<f64>,
    /// Completed improvement steps.
    rounds: usize,
    evaluated: bool,
    stable: bool,
}

impl PolicyIteration {
    /// Starts from [`toward_terminals`] and U = 0.
    pub fn new(model: &impl Model) -> Self {
        Self::with_policy(model, toward_terminals(model))
    }

    pub fn with_policy(model: &impl Model, policy: Vec<Option<usize>>) -> Self {
        PolicyIteration {
            policy,
            utility: vec![0.0; model.num_states()],
            rounds: 0,
            evaluated: false,
            stable: false,
        }
    }

    pub fn policy(&self) -> &[Option<usize>] {
        &self.policy
    }
    pub fn utility(&self) -> &[f64] {
        &self.utility
    }
    pub fn rounds(&self) -> usize {
        self.rounds
    }
    /// Whether the last improvement changed nothing.
    pub fn is_stable(&self) -> bool {
        self.stable
    }
    pub fn is_evaluated(&self) -> bool {
        self.evaluated
    }

    /// U ← U^π: exact where the model is small enough and π proper, else by
    /// iterative sweeps.
    pub fn evaluate(&mut self, model: &impl Model, stopping: &Stopping) -> Result<(), SolveError> {
        let policy = Policy::Deterministic(self.policy.clone());
        self.utility = match evaluate_exact(model, &policy) {
            Ok(u) => u,
            Err(SolveError::Improper { .. }) | Err(SolveError::TooLarge { .. }) => {
                evaluate_iterative(model, &policy, self.utility.clone(), stopping)?
                    .into_result()?
                    .utility
            }
            Err(e) => return Err(e),
        };
        self.evaluated = true;
        Ok(())
    }

    /// π ← greedy(U), keeping tied actions; returns the states whose action
    /// changed.
    pub fn improve(&mut self, model: &impl Model) -> Vec<usize> {
        let mut changed = Vec::new();
        let mut qs = vec![0.0; model.num_actions()];
        for s in 0..model.num_states() {
            if model.is_terminal(s) {
                continue;
            }
            for (a, q) in qs.iter_mut().enumerate() {
                *q = model.q_value(s, a, &self.utility);
            }
            let (_, best) = arg_max(&qs);
            let current = self.policy[s];
            if current.is_some_and(|a| best.contains(&a)) {
                continue;
            }
            self.policy[s] = best.first().copied();
            changed.push(s);
        }
        self.rounds += 1;
        self.stable = changed.is_empty();
        self.evaluated = false;
        changed
    }

    /// Alternates evaluation and improvement until the policy is stable.
    pub fn run(&mut self, model: &impl Model, stopping: &Stopping) -> Result<Solution, SolveError> {
        let cap = stopping.max_sweeps.clamp(1, 10_000);
        loop {
            self.evaluate(model, stopping)?;
            if self.rounds >= cap {
                return Ok(self.solution(Convergence::SweepCap { cap }));
            }
            if self.improve(model).is_empty() {
                return Ok(self.solution(Convergence::Converged));
            }
        }
    }

    fn solution(&self, convergence: Convergence) -> Solution {
        Solution {
            utility: self.utility.clone(),
            sweeps: self.rounds,
            residual: 0.0,
            convergence,
        }
    }
}

/// At most `k` rounds of policy iteration from [`toward_terminals`]: each
/// round evaluates π_i exactly and improves it; the result is U^{π_k}, the
/// evaluation of the last policy (converged if a round changed nothing).
pub fn rounds(model: &impl Model, k: usize, stopping: &Stopping) -> Result<Solution, SolveError> {
    let mut pi = PolicyIteration::new(model);
    loop {
        pi.evaluate(model, stopping)?;
        if pi.is_stable() {
            return Ok(pi.solution(Convergence::Converged));
        }
        if pi.rounds() >= k {
            return Ok(pi.solution(Convergence::SweepCap { cap: k }));
        }
        pi.improve(model);
    }
}

/// Policy iteration from [`toward_terminals`] to a stable policy.
pub fn solve(model: &impl Model, stopping: &Stopping) -> Result<Solution, SolveError> {
    PolicyIteration::new(model).run(model, stopping)
}
