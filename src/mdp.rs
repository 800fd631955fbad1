//! Finite Markov decision processes.
//!
//! An MDP is a set of states S, a set of actions A, a transition model
//! P(s'|s, a), rewards r(s, a, s') and a discount γ ∈ [0, 1]. The Bellman
//! optimality equation that the solvers in [`crate::solve`] implement is, in the
//! notes' notation (Dresden lecture, "Bellman equation"),
//!
//! ```text
//! U(s) = max_a Σ_{s'} P(s'|s, a) [ r(s, a, s') + γ U(s') ]     for s not terminal
//! U(t) = terminal utility of t                                   for t terminal
//! ```
//!
//! The treasure-hunt / AIMA form U(s) = R(s) + γ max_a Σ P(s'|s,a) U(s') is the
//! special case r(s, a, s') = R(s) (because Σ_{s'} P(s'|s,a) = 1), with the
//! terminal utility U(t) = R(t); the gridworld compiles either convention
//! into this one shape (see [`crate::gridworld`]).
//!
//! [`Mdp`] stores P sparsely (compressed rows, one row per (s, a)) and is
//! validated when it is built. The [`Model`] trait is what the solvers see, so a
//! gridworld can supply a faster, structure-aware implementation of the same
//! equations without building the sparse tables.

use thiserror::Error;

/// Probabilities of one (s, a) must sum to 1 within this tolerance.
pub const PROBABILITY_TOLERANCE: f64 = 1e-9;

/// The larger of `a` and `b` by one comparison (`b` when either is NaN).
///
/// For values that are never NaN (utilities, Q values, residuals) in hot
/// loops: `f64::max` returns the other operand when one is NaN, a rule that
/// costs extra instructions natively and, in wasm (whose `f64.max`
/// propagates NaN instead), a call to `fmax` for every use.
#[inline(always)]
pub fn larger(a: f64, b: f64) -> f64 {
    if a > b {
        a
    } else {
        b
    }
}

/// One possible result of taking an action: s', P(s'|s, a), r(s, a, s').
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Outcome {
    pub next: usize,
    pub probability: f64,
    pub reward: f64,
}

/// What the solvers need of a finite MDP.
///
/// Actions are numbered `0..num_actions()`; every non-terminal state has all of
/// them. Terminal states are absorbing and have a fixed utility.
pub trait Model {
    fn num_states(&self) -> usize;
    fn num_actions(&self) -> usize;
    fn discount(&self) -> f64;
    fn is_terminal(&self, state: usize) -> bool;
    /// U(t) for a terminal t (unused for other states).
    fn terminal_utility(&self, state: usize) -> f64;
    /// Calls `f(outcome)` for every s' with P(s'|s, a) > 0.
    fn for_each_outcome(&self, state: usize, action: usize, f: &mut dyn FnMut(Outcome));

    /// Q(s, a) = Σ_{s'} P(s'|s, a) [r(s, a, s') + γ U(s')].
    fn q_value(&self, state: usize, action: usize, utility: &[f64]) -> f64 {
        let discount = self.discount();
        let mut q = 0.0;
        self.for_each_outcome(state, action, &mut |o| {
            q += o.probability * (o.reward + discount * utility[o.next]);
        });
        q
    }

    /// max_a Q(s, a) for a non-terminal s; U(t) for a terminal t.
    fn backup(&self, state: usize, utility: &[f64]) -> f64 {
        if self.is_terminal(state) {
            return self.terminal_utility(state);
        }
        (0..self.num_actions())
            .map(|a| self.q_value(state, a, utility))
            .fold(f64::NEG_INFINITY, f64::max)
    }

    /// One synchronous sweep: `next[s] = backup(s, current)` for every s.
    /// Returns the max-norm residual ‖next − current‖∞.
    fn sweep_into(&self, current: &[f64], next: &mut [f64]) -> f64 {
        let mut residual: f64 = 0.0;
        for s in 0..self.num_states() {
            let v = self.backup(s, current);
            residual = residual.max((v - current[s]).abs());
            next[s] = v;
        }
        residual
    }
}

/// Why an MDP could not be built.
#[derive(Debug, Error, Clone, PartialEq)]
pub enum MdpError {
    #[error("an MDP needs at least one state and one action (got {states} states, {actions} actions)")]
    Empty { states: usize, actions: usize },
    #[error("discount γ must lie in [0, 1], got {0}")]
    Discount(f64),
    #[error("state {state}, action {action}: successor {next} is out of range (there are {states} states)")]
    StateOutOfRange {
        state: usize,
        action: usize,
        next: usize,
        states: usize,
    },
    #[error("state {state}, action {action}: probability {probability} of reaching {next} is negative or not finite")]
    BadProbability {
        state: usize,
        action: usize,
        next: usize,
        probability: f64,
    },
    #[error("state {state}, action {action}: reward {reward} is not finite")]
    BadReward { state: usize, action: usize, reward: f64 },
    #[error("state {state}, action {action}: probabilities sum to {sum}, not 1")]
    NotNormalised { state: usize, action: usize, sum: f64 },
    #[error("expected {expected} rows of transitions (states × actions), got {got}")]
    WrongShape { expected: usize, got: usize },
    #[error("terminal utility of state {0} is not finite")]
    BadTerminal(usize),
}

/// A validated finite MDP with sparse transitions.
#[derive(Debug, Clone, PartialEq)]
pub struct Mdp {
    num_states: usize,
    num_actions: usize,
    discount: f64,
    /// `offsets[s * A + a] .. offsets[s * A + a + 1]` indexes `outcomes`.
    offsets: Vec<usize>,
    outcomes: Vec<Outcome>,
    /// `Some(U(t))` for terminal states.
    terminal: Vec<Option<f64>>,
}

impl Mdp {
    /// Builds and validates an MDP.
    ///
    /// `transitions[s * num_actions + a]` lists the outcomes of (s, a); rows of
    /// terminal states are ignored and may be empty. `terminal[s]` is the fixed
    /// utility of a terminal state, `None` otherwise.
    pub fn new(
        num_states: usize,
        num_actions: usize,
        discount: f64,
        transitions: Vec<Vec<Outcome>>,
        terminal: Vec<Option<f64>>,
    ) -> Result<Self, MdpError> {
        if num_states == 0 || num_actions == 0 {
            return Err(MdpError::Empty {
                states: num_states,
                actions: num_actions,
            });
        }
        if !(0.0..=1.0).contains(&discount) {
            return Err(MdpError::Discount(discount));
        }
        if transitions.len() != num_states * num_actions || terminal.len() != num_states {
            return Err(MdpError::WrongShape {
                expected: num_states * num_actions,
                got: transitions.len(),
            });
        }
        let mut offsets = Vec::with_capacity(transitions.len() + 1);
        let mut outcomes = Vec::new();
        offsets.push(0);
        for (row, list) in transitions.into_iter().enumerate() {
            let (state, action) = (row / num_actions, row % num_actions);
            match terminal[state] {
                Some(u) if !u.is_finite() => return Err(MdpError::BadTerminal(state)),
                Some(_) => {}
                None => {
                    let mut sum = 0.0;
                    for o in &list {
                        if o.next >= num_states {
                            return Err(MdpError::StateOutOfRange {
                                state,
                                action,
                                next: o.next,
                                states: num_states,
                            });
                        }
                        if !(o.probability.is_finite() && o.probability >= 0.0) {
                            return Err(MdpError::BadProbability {
                                state,
                                action,
                                next: o.next,
                                probability: o.probability,
                            });
                        }
                        if !o.reward.is_finite() {
                            return Err(MdpError::BadReward {
                                state,
                                action,
                                reward: o.reward,
                            });
                        }
                        sum += o.probability;
                    }
                    if (sum - 1.0).abs() > PROBABILITY_TOLERANCE {
                        return Err(MdpError::NotNormalised { state, action, sum });
                    }
                    outcomes.extend(list.into_iter().filter(|o| o.probability > 0.0));
                }
            }
            offsets.push(outcomes.len());
        }
        Ok(Self {
            num_states,
            num_actions,
            discount,
            offsets,
            outcomes,
            terminal,
        })
    }

    /// The outcomes of (s, a), in the order they were given.
    pub fn outcomes(&self, state: usize, action: usize) -> &[Outcome] {
        let row = state * self.num_actions + action;
        &self.outcomes[self.offsets[row]..self.offsets[row + 1]]
    }

    /// The same MDP with another discount.
    pub fn with_discount(mut self, discount: f64) -> Result<Self, MdpError> {
        if !(0.0..=1.0).contains(&discount) {
            return Err(MdpError::Discount(discount));
        }
        self.discount = discount;
        Ok(self)
    }
}

impl Model for Mdp {
    fn num_states(&self) -> usize {
        self.num_states
    }
    fn num_actions(&self) -> usize {
        self.num_actions
    }
    fn discount(&self) -> f64 {
        self.discount
    }
    fn is_terminal(&self, state: usize) -> bool {
        self.terminal[state].is_some()
    }
    fn terminal_utility(&self, state: usize) -> f64 {
        self.terminal[state].unwrap_or(0.0)
    }
    fn for_each_outcome(&self, state: usize, action: usize, f: &mut dyn FnMut(Outcome)) {
        for o in self.outcomes(state, action) {
            f(*o);
        }
    }
    fn q_value(&self, state: usize, action: usize, utility: &[f64]) -> f64 {
        let discount = self.discount;
        self.outcomes(state, action)
            .iter()
            .map(|o| o.probability * (o.reward + discount * utility[o.next]))
            .sum()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn o(next: usize, probability: f64, reward: f64) -> Outcome {
        Outcome {
            next,
            probability,
            reward,
        }
    }

    #[test]
    fn rejects_unnormalised_rows() {
        let err = Mdp::new(
            2,
            1,
            0.9,
            vec![vec![o(0, 0.5, 0.0), o(1, 0.4, 0.0)], vec![]],
            vec![None, Some(0.0)],
        )
        .unwrap_err();
        assert!(
            matches!(
                err,
                MdpError::NotNormalised {
                    state: 0,
                    action: 0,
                    ..
                }
            ),
            "{err}"
        );
        assert!(err.to_string().contains("sum to 0.9"), "{err}");
    }

    #[test]
    fn rejects_out_of_range_and_negative() {
        let err = Mdp::new(1, 1, 0.9, vec![vec![o(3, 1.0, 0.0)]], vec![None]).unwrap_err();
        assert_eq!(
            err,
            MdpError::StateOutOfRange {
                state: 0,
                action: 0,
                next: 3,
                states: 1
            }
        );
        let err = Mdp::new(
            2,
            1,
            0.9,
            vec![vec![o(0, 1.5, 0.0), o(1, -0.5, 0.0)], vec![]],
            vec![None, Some(1.0)],
        )
        .unwrap_err();
        assert!(matches!(err, MdpError::BadProbability { next: 1, .. }), "{err}");
        let err = Mdp::new(1, 1, 1.5, vec![vec![o(0, 1.0, 0.0)]], vec![None]).unwrap_err();
        assert_eq!(err, MdpError::Discount(1.5));
        let err = Mdp::new(0, 1, 0.5, vec![], vec![]).unwrap_err();
        assert!(matches!(err, MdpError::Empty { .. }));
    }

    #[test]
    fn q_value_and_backup() {
        // Two states: 0 moves to terminal 1 (utility 10) with reward 1.
        let mdp = Mdp::new(2, 1, 0.5, vec![vec![o(1, 1.0, 1.0)], vec![]], vec![None, Some(10.0)]).unwrap();
        let u = [0.0, 10.0];
        assert_eq!(mdp.q_value(0, 0, &u), 1.0 + 0.5 * 10.0);
        assert_eq!(mdp.backup(1, &u), 10.0);
    }
}
