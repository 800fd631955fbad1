//! Model-free control: Q-learning, SARSA, their λ versions and Dyna-Q.
//!
//! For each transition (s, a, r, s'), with N_sa ← N_sa + 1 first:
//!
//! ```text
//! Q-learning:  Q(s,a) ← Q(s,a) + α(N_sa) (r + γ max_a' Q(s',a') − Q(s,a))
//! SARSA:       Q(s,a) ← Q(s,a) + α(N_sa) (r + γ Q(s',a')       − Q(s,a))
//! ```
//!
//! where a' is the action the agent takes next (on-policy), and the bracket
//! is r + γU(t) when s' is a terminal t. With traces the δ of the bracket
//! updates every pair with e ≠ 0 (SARSA(λ); Watkins's Q(λ), whose traces are
//! cut when a' is not greedy in s'). Dyna-Q (Sutton & Barto, §8.2) follows
//! each real Q-learning update with n planning updates: a previously tried
//! (s, a) drawn uniformly, s' and r drawn from the learned model (counts, as
//! ADP keeps them; the mean reward), and the same update with α(N_sa) at the
//! pair's real count (planning does not count as a visit).
//!
//! The behaviour policy (ε-greedy or the exploration function) is applied by
//! the [`crate::learn::Agent`]; greedy choices take the first maximum in the
//! order Up, Right, Down, Left.

use super::adp::CountModel;
use super::agent::Update;
use super::env::Transition;
use super::schedule::{ExplorationFunction, LearningRate};
use super::traces::{TraceTable, Traces};
use crate::mdp::larger;
use crate::rng::below;
use rand::RngCore;
use serde::{Deserialize, Serialize};

#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum ControlKind {
    QLearning,
    Sarsa,
}

/// The first a with the largest q (Up, Right, Down, Left order).
#[inline(always)]
pub fn first_max(q: &[f64; 4]) -> usize {
    let mut best = 0;
    for a in 1..4 {
        if q[a] > q[best] {
            best = a;
        }
    }
    best
}

/// max_a Q(s, a) (plain comparisons: Q values are never NaN).
#[inline(always)]
fn max4(q: &[f64; 4]) -> f64 {
    larger(larger(q[0], q[1]), larger(q[2], q[3]))
}

#[derive(Debug, Clone, PartialEq)]
pub struct ControlLearner {
    kind: ControlKind,
    discount: f64,
    rate: LearningRate,
    q: Vec<[f64; 4]>,
    visits: Vec<[u64; 4]>,
    /// U(t) of the terminals reached so far (for display).
    terminal: Vec<Option<f64>>,
    traces: Option<TraceTable>,
    /// Dyna-Q's learned model and planning steps per real step.
    dyna: Option<(CountModel, usize)>,
    residual: f64,
}

impl ControlLearner {
    pub fn new(
        kind: ControlKind,
        num_states: usize,
        discount: f64,
        rate: LearningRate,
        traces: Option<Traces>,
        initial: f64,
    ) -> Self {
        ControlLearner {
            kind,
            discount,
            rate,
            q: vec![[initial; 4]; num_states],
            visits: vec![[0; 4]; num_states],
            terminal: vec![None; num_states],
            traces: traces.map(|t| TraceTable::new(num_states * 4, t, discount)),
            dyna: None,
            residual: 0.0,
        }
    }

    /// Q-learning with `planning_steps` Dyna-Q updates after each real one.
    pub fn dyna(num_states: usize, discount: f64, rate: LearningRate, initial: f64, planning_steps: usize) -> Self {
        let mut learner = Self::new(ControlKind::QLearning, num_states, discount, rate, None, initial);
        learner.dyna = Some((CountModel::new(num_states), planning_steps));
        learner
    }

    pub fn kind(&self) -> ControlKind {
        self.kind
    }
    /// Whether the next action must be chosen before the update (SARSA's a',
    /// Watkins's trace cut).
    pub fn chooses_ahead(&self) -> bool {
        self.kind == ControlKind::Sarsa || self.traces.is_some()
    }
    pub fn q(&self) -> &[[f64; 4]] {
        &self.q
    }
    /// N(s, a) of real steps.
    pub fn visits(&self) -> &[[u64; 4]] {
        &self.visits
    }
    pub fn terminal_values(&self) -> &[Option<f64>] {
        &self.terminal
    }
    /// e(s, a), if traces are on.
    pub fn traces(&self) -> Option<&[f64]> {
        self.traces.as_ref().map(|t| t.values())
    }
    /// Dyna-Q's learned model.
    pub fn model(&self) -> Option<&CountModel> {
        self.dyna.as_ref().map(|(m, _)| m)
    }
    pub fn planning_steps(&self) -> usize {
        self.dyna.as_ref().map_or(0, |d| d.1)
    }
    /// Replaces Q(s, ·) (a loaded Q table to continue from); N(s, a), the
    /// traces and Dyna-Q's model stay as they are.
    pub fn set_q(&mut self, s: usize, q: [f64; 4]) {
        if let Some(row) = self.q.get_mut(s) {
            *row = q;
        }
    }
    pub fn end_episode(&mut self) {
        if let Some(t) = &mut self.traces {
            t.clear();
        }
    }
    pub fn take_residual(&mut self) -> f64 {
        std::mem::take(&mut self.residual)
    }

    /// argmax_a Q(s, a), first maximum.
    #[inline(always)]
    pub fn greedy(&self, s: usize) -> usize {
        first_max(&self.q[s])
    }

    /// argmax_a f(Q(s, a), N(s, a)), first maximum.
    #[inline]
    pub fn optimistic(&self, s: usize, f: &ExplorationFunction) -> usize {
        let q = &self.q[s];
        let n = &self.visits[s];
        first_max(&[f.f(q[0], n[0]), f.f(q[1], n[1]), f.f(q[2], n[2]), f.f(q[3], n[3])])
    }

    /// One update from a real transition. `next_action` is a' (required for
    /// SARSA unless s' is terminal; for Q(λ) it decides the trace cut).
    #[inline]
    pub fn observe(&mut self, tr: &Transition, next_action: Option<usize>) -> Update {
        let (s, a, s2) = (tr.state, tr.action.index(), tr.next);
        if tr.done {
            self.terminal[s2] = Some(tr.terminal_reward);
        }
        self.visits[s][a] += 1;
        let count = self.visits[s][a];
        let alpha = self.rate.alpha(count);
        let old = self.q[s][a];
        let next_q = &self.q[s2];
        let max_next = max4(next_q);
        let bootstrap = match (self.kind, next_action) {
            (ControlKind::Sarsa, Some(a2)) => next_q[a2],
            _ => max_next,
        };
        let next_greedy = next_action.is_none_or(|a2| next_q[a2] >= max_next);
        let target = tr.target(self.discount, bootstrap);
        let delta = target - old;
        match &mut self.traces {
            None => {
                let step = alpha * delta;
                self.q[s][a] = old + step;
                self.residual = larger(self.residual, step.abs());
            }
            Some(traces) => {
                traces.visit(s * 4 + a);
                let (q, visits, rate) = (&mut self.q, &self.visits, self.rate);
                let mut residual = self.residual;
                traces.for_each(|x, e| {
                    let (xs, xa) = (x / 4, x % 4);
                    let step = rate.alpha(visits[xs][xa]) * delta * e;
                    q[xs][xa] += step;
                    residual = larger(residual, step.abs());
                });
                self.residual = residual;
                if tr.done || (self.kind == ControlKind::QLearning && !next_greedy) {
                    traces.clear();
                } else {
                    traces.decay();
                }
            }
        }
        let update = Update::Value {
            target,
            old,
            new: self.q[s][a],
            alpha,
            count,
        };
        if let Some((model, _)) = &mut self.dyna {
            model.record(tr);
        }
        update
    }

    /// Dyna-Q's planning updates after a real step; returns how many were made.
    pub fn plan<R: RngCore + ?Sized>(&mut self, rng: &mut R) -> usize {
        let Some((model, n)) = &self.dyna else {
            return 0;
        };
        let n = *n;
        if model.tried().is_empty() {
            return 0;
        }
        for _ in 0..n {
            let pair = model.tried()[below(rng, model.tried().len())] as usize;
            let (s, a) = (pair / 4, pair % 4);
            let tr = model.sample(s, a, rng);
            let alpha = self.rate.alpha(self.visits[s][a]);
            let target = tr.target(self.discount, max4(&self.q[tr.next]));
            let step = alpha * (target - self.q[s][a]);
            self.q[s][a] += step;
            self.residual = larger(self.residual, step.abs());
        }
        n
    }
}
