//! Passive temporal-difference learning of U^π (the Dresden notes' "TD
//! Learning"; AIMA's PASSIVE-TD-AGENT). For each observed transition
//! s → s' with reward r:
//!
//! ```text
//! N_s ← N_s + 1
//! U(s) ← U(s) + α(N_s) (r + γ U(s') − U(s))
//! ```
//!
//! with U(s') replaced by the terminal's U(t) (R(t), or 0 in the transition
//! convention) when s' is terminal; U(t) is also stored when a terminal is
//! first reached, so the table shows it as value iteration does. With traces
//! the same δ = r + γU(s') − U(s) updates every state with e(x) ≠ 0 (TD(λ),
//! see [`crate::learn::traces`]). TD learns from any transitions, its own or
//! supplied from outside ([`TdLearner::observe`]).

use super::agent::Update;
use super::env::Transition;
use super::schedule::LearningRate;
use super::traces::{TraceTable, Traces};
use crate::mdp::larger;

#[derive(Debug, Clone, PartialEq)]
pub struct TdLearner {
    discount: f64,
    rate: LearningRate,
    utility: Vec<f64>,
    /// N_s: updates of U(s).
    visits: Vec<u64>,
    /// N(s, a): how often each action was taken (for the UI's counts).
    action_visits: Vec<[u64; 4]>,
    traces: Option<TraceTable>,
    /// max |ΔU| since the last [`TdLearner::take_residual`].
    residual: f64,
}

impl TdLearner {
    pub fn new(num_states: usize, discount: f64, rate: LearningRate, traces: Option<Traces>, initial: f64) -> Self {
        TdLearner {
            discount,
            rate,
            utility: vec![initial; num_states],
            visits: vec![0; num_states],
            action_visits: vec![[0; 4]; num_states],
            traces: traces.map(|t| TraceTable::new(num_states, t, discount)),
            residual: 0.0,
        }
    }

    /// The learned U.
    pub fn utility(&self) -> &[f64] {
        &self.utility
    }
    /// N_s for every state.
    pub fn visits(&self) -> &[u64] {
        &self.visits
    }
    pub fn action_visits(&self) -> &[[u64; 4]] {
        &self.action_visits
    }
    /// e(s) for every state, if traces are on.
    pub fn traces(&self) -> Option<&[f64]> {
        self.traces.as_ref().map(|t| t.values())
    }
    /// Clears the traces (the start of an episode).
    pub fn end_episode(&mut self) {
        if let Some(t) = &mut self.traces {
            t.clear();
        }
    }
    /// max |ΔU| of the updates since the last call, then resets it.
    pub fn take_residual(&mut self) -> f64 {
        std::mem::take(&mut self.residual)
    }

    /// One TD update from (s, a, r, s'). Indices must be in range (the
    /// agent checks supplied transitions).
    pub fn observe(&mut self, tr: &Transition) -> Update {
        let s = tr.state;
        if tr.done {
            self.utility[tr.next] = tr.terminal_reward;
        }
        self.visits[s] += 1;
        self.action_visits[s][tr.action.index()] += 1;
        let count = self.visits[s];
        let alpha = self.rate.alpha(count);
        let old = self.utility[s];
        let target = tr.target(self.discount, self.utility[tr.next]);
        let delta = target - old;
        match &mut self.traces {
            None => {
                self.utility[s] = old + alpha * delta;
                self.residual = larger(self.residual, (alpha * delta).abs());
            }
            Some(traces) => {
                traces.visit(s);
                let (utility, visits, rate) = (&mut self.utility, &self.visits, self.rate);
                let mut residual = self.residual;
                traces.for_each(|x, e| {
                    let step = rate.alpha(visits[x]) * delta * e;
                    utility[x] += step;
                    residual = larger(residual, step.abs());
                });
                self.residual = residual;
                traces.decay();
                if tr.done {
                    traces.clear();
                }
            }
        }
        Update::Value {
            target,
            old,
            new: self.utility[s],
            alpha,
            count,
        }
    }
}
