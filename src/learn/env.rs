//! The environment: samples s' ~ P(·|s, a) of a gridworld and pays the
//! layout's rewards (see the module docs of [`crate::learn`] for exactly
//! what a step pays).
//!
//! Every (open s, a) keeps its outcomes with cumulative thresholds in units
//! of 2^-64, so a step costs one `next_u64`, at most four comparisons and no
//! allocation: outcome k is taken when t_{k−1} ≤ x < t_k for x the 64-bit
//! draw, t_k = ⌊(P_0 + … + P_k) · 2^64⌋, the last outcome taking the rest.
//! The outcomes (and their order) are those of the solvers' model
//! ([`GridModel`]'s `for_each_outcome`), so the sampled P is exactly the P
//! value iteration uses.

use super::LearnError;
use crate::gridworld::{Action, GridModel, Gridworld, RewardConvention};
use crate::mdp::Model;
use rand::RngCore;
use serde::{Deserialize, Serialize};

/// At most this many distinct s' per (s, a) (the adjacent model's 5).
pub const MAX_OUTCOMES: usize = 5;
/// 2^64 as a double, for the cumulative thresholds.
const TWO_POW_64: f64 = 18_446_744_073_709_551_616.0;

const KIND_OPEN: u8 = 0;
const KIND_TERMINAL: u8 = 1;
const KIND_WALL: u8 = 2;

/// One experienced step (s, a, r, s').
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Transition {
    pub state: usize,
    pub action: Action,
    /// r: R(s) in the state convention, r(s') in the transition convention.
    pub reward: f64,
    pub next: usize,
    /// Whether s' is terminal (the episode ends).
    pub done: bool,
    /// U(t) the trial ends with when `done`: R(t) in the state convention,
    /// 0 in the transition convention (and whenever not `done`).
    pub terminal_reward: f64,
}

impl Transition {
    /// r + γ V(s'), with V(s') = `terminal_reward` when done and
    /// `next_value` otherwise: the TD target of every learner here.
    #[inline(always)]
    pub fn target(&self, discount: f64, next_value: f64) -> f64 {
        let v = if self.done { self.terminal_reward } else { next_value };
        self.reward + discount * v
    }
}

#[derive(Debug, Clone, Copy)]
struct Branches {
    len: u8,
    next: [u32; MAX_OUTCOMES],
    /// Cumulative thresholds of all outcomes but the last.
    threshold: [u64; MAX_OUTCOMES - 1],
    reward: [f64; MAX_OUTCOMES],
    probability: [f64; MAX_OUTCOMES],
}

const NO_BRANCHES: Branches = Branches {
    len: 0,
    next: [0; MAX_OUTCOMES],
    threshold: [u64::MAX; MAX_OUTCOMES - 1],
    reward: [0.0; MAX_OUTCOMES],
    probability: [0.0; MAX_OUTCOMES],
};

/// A gridworld as an environment to act in. States are cell indices
/// (row-major), as in [`GridModel`].
#[derive(Debug, Clone)]
pub struct GridEnv {
    rows: usize,
    cols: usize,
    discount: f64,
    convention: RewardConvention,
    kind: Vec<u8>,
    /// `branches[s * 4 + a]`; empty for walls and terminals.
    branches: Vec<Branches>,
    /// U(t) of each terminal (R(t) or 0), 0 elsewhere.
    terminal_value: Vec<f64>,
    start: Option<usize>,
    open: Vec<usize>,
    model: GridModel,
}

impl GridEnv {
    pub fn new(grid: &Gridworld) -> Self {
        let model = grid.model();
        let n = model.num_states();
        let mut kind = Vec::with_capacity(n);
        let mut terminal_value = Vec::with_capacity(n);
        let mut open = Vec::new();
        for s in 0..n {
            let k = if model.is_wall(s) {
                KIND_WALL
            } else if model.is_open(s) {
                open.push(s);
                KIND_OPEN
            } else {
                KIND_TERMINAL
            };
            kind.push(k);
            terminal_value.push(if k == KIND_TERMINAL {
                model.terminal_utility(s)
            } else {
                0.0
            });
        }
        let mut branches = vec![NO_BRANCHES; n * 4];
        for &s in &open {
            for a in 0..4 {
                let b = &mut branches[s * 4 + a];
                let mut cumulative = 0.0;
                model.for_each_outcome(s, a, &mut |o| {
                    let k = b.len as usize;
                    if k >= MAX_OUTCOMES {
                        return;
                    }
                    b.next[k] = o.next as u32;
                    b.reward[k] = o.reward;
                    b.probability[k] = o.probability;
                    cumulative += o.probability;
                    if k < MAX_OUTCOMES - 1 {
                        // `as` saturates: a cumulative 1 becomes u64::MAX.
                        b.threshold[k] = (cumulative * TWO_POW_64) as u64;
                    }
                    b.len += 1;
                });
            }
        }
        GridEnv {
            rows: grid.rows(),
            cols: grid.cols(),
            discount: grid.params().discount,
            convention: grid.params().convention,
            kind,
            branches,
            terminal_value,
            start: grid.start().map(|(r, c)| grid.index(r, c)),
            open,
            model,
        }
    }

    pub fn rows(&self) -> usize {
        self.rows
    }
    pub fn cols(&self) -> usize {
        self.cols
    }
    pub fn num_states(&self) -> usize {
        self.kind.len()
    }
    /// γ of the layout.
    pub fn discount(&self) -> f64 {
        self.discount
    }
    pub fn convention(&self) -> RewardConvention {
        self.convention
    }
    pub fn position(&self, s: usize) -> (usize, usize) {
        (s / self.cols, s % self.cols)
    }
    pub fn is_open(&self, s: usize) -> bool {
        self.kind.get(s) == Some(&KIND_OPEN)
    }
    /// A terminal cell (walls are not terminals here).
    pub fn is_terminal(&self, s: usize) -> bool {
        self.kind.get(s) == Some(&KIND_TERMINAL)
    }
    pub fn is_wall(&self, s: usize) -> bool {
        self.kind.get(s) == Some(&KIND_WALL)
    }
    /// The layout's start cell, if it marks one.
    pub fn start(&self) -> Option<usize> {
        self.start
    }
    /// The open cells, ascending (never empty: a gridworld has one).
    pub fn open_cells(&self) -> &[usize] {
        &self.open
    }
    /// U(t) of a terminal as value iteration has it: R(t) in the state
    /// convention, 0 in the transition one.
    pub fn terminal_value(&self, s: usize) -> f64 {
        self.terminal_value.get(s).copied().unwrap_or(0.0)
    }
    /// The true model, for comparing what was learned with what is.
    pub fn model(&self) -> &GridModel {
        &self.model
    }

    fn check_open(&self, s: usize) -> Result<(), LearnError> {
        if s >= self.num_states() {
            return Err(LearnError::StateOutOfRange {
                state: s,
                states: self.num_states(),
            });
        }
        if !self.is_open(s) {
            return Err(LearnError::NotOpen(self.position(s)));
        }
        Ok(())
    }

    /// The true P(s'|s, a) of an open cell: (s', P) with P > 0, in the
    /// model's order.
    pub fn true_p(&self, s: usize, action: Action) -> Result<Vec<(usize, f64)>, LearnError> {
        self.check_open(s)?;
        let b = &self.branches[s * 4 + action.index()];
        Ok((0..b.len as usize)
            .map(|k| (b.next[k] as usize, b.probability[k]))
            .collect())
    }

    /// Samples s' ~ P(·|s, a) from an open cell.
    pub fn sample<R: RngCore + ?Sized>(&self, s: usize, action: Action, rng: &mut R) -> Result<Transition, LearnError> {
        self.check_open(s)?;
        Ok(self.sample_open(s, action.index(), rng))
    }

    /// The transition that lands in `next` (a UI letting the student pick
    /// the outcome, or replaying one); an error if P(next|s, a) = 0.
    pub fn transition_to(&self, s: usize, action: Action, next: usize) -> Result<Transition, LearnError> {
        self.check_open(s)?;
        let b = &self.branches[s * 4 + action.index()];
        match (0..b.len as usize).find(|&k| b.next[k] as usize == next) {
            Some(k) => Ok(self.branch(s, action.index(), k)),
            None => Err(LearnError::Impossible {
                from: self.position(s),
                action,
                to: if next < self.num_states() {
                    self.position(next)
                } else {
                    (next / self.cols, next % self.cols)
                },
            }),
        }
    }

    #[inline(always)]
    fn branch(&self, s: usize, a: usize, k: usize) -> Transition {
        let b = &self.branches[s * 4 + a];
        let next = b.next[k] as usize;
        let done = self.kind[next] == KIND_TERMINAL;
        Transition {
            state: s,
            action: Action::from_index(a),
            reward: b.reward[k],
            next,
            done,
            terminal_reward: self.terminal_value[next],
        }
    }

    /// The hot path: `s` must be open and `a` < 4 (the agent guarantees it).
    #[inline(always)]
    pub(crate) fn sample_open<R: RngCore + ?Sized>(&self, s: usize, a: usize, rng: &mut R) -> Transition {
        let b = &self.branches[s * 4 + a];
        let x = rng.next_u64();
        let last = b.len as usize - 1;
        let mut k = 0;
        while k < last && x >= b.threshold[k] {
            k += 1;
        }
        self.branch(s, a, k)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::gridworld::presets;
    use crate::rng::LabRng;

    #[test]
    fn sampled_frequencies_match_p() {
        let g = presets::find("aima-4x3").unwrap().layout();
        let env = GridEnv::new(&g);
        let mut rng = LabRng::new(1);
        let s = g.index(2, 0);
        let mut hits = std::collections::BTreeMap::new();
        let n = 200_000;
        for _ in 0..n {
            let t = env.sample(s, Action::Up, &mut rng).unwrap();
            assert_eq!(t.reward, -0.04);
            assert!(!t.done);
            *hits.entry(t.next).or_insert(0usize) += 1;
        }
        for (next, p) in env.true_p(s, Action::Up).unwrap() {
            let f = hits[&next] as f64 / n as f64;
            assert!((f - p).abs() < 0.005, "{next}: {f} vs {p}");
        }
        assert_eq!(hits.len(), 3);
    }

    #[test]
    fn rewards_follow_the_convention() {
        // State convention: leaving (0,2) into +1 pays R(s) and ends with R(t) = 1.
        let g = presets::find("aima-4x3").unwrap().layout();
        let env = GridEnv::new(&g);
        let t = env.transition_to(g.index(0, 2), Action::Right, g.index(0, 3)).unwrap();
        assert_eq!((t.reward, t.done, t.terminal_reward), (-0.04, true, 1.0));
        assert_eq!(t.target(1.0, 123.0), -0.04 + 1.0);
        // Transition convention: stepping into the cliff pays r(s') = -100, U(t) = 0.
        let g = presets::find("cliff-walking").unwrap().layout();
        let env = GridEnv::new(&g);
        let t = env.transition_to(g.index(2, 1), Action::Down, g.index(3, 1)).unwrap();
        assert_eq!((t.reward, t.done, t.terminal_reward), (-100.0, true, 0.0));
        let t = env.transition_to(g.index(2, 1), Action::Up, g.index(1, 1)).unwrap();
        assert_eq!((t.reward, t.done), (-1.0, false));
        // Errors, not panics.
        assert!(matches!(
            env.transition_to(g.index(2, 1), Action::Up, g.index(3, 1)),
            Err(LearnError::Impossible { .. })
        ));
        assert!(matches!(
            env.true_p(g.index(3, 1), Action::Up),
            Err(LearnError::NotOpen((3, 1)))
        ));
        assert!(matches!(
            env.sample(10_000, Action::Up, &mut LabRng::new(0)),
            Err(LearnError::StateOutOfRange { .. })
        ));
    }
}
