//! Value iteration (the Dresden notes' "Value iteration"; AIMA Figure 17.4):
//!
//! ```text
//! U_{k+1}(s) = max_a Σ_{s'} P(s'|s, a) [r(s, a, s') + γ U_k(s')]
//! ```
//!
//! starting from U_0 = 0. Two sweep modes:
//! - **synchronous** (the notes' form): every backup in sweep k + 1 reads U_k;
//! - **in-place** (Gauss–Seidel): each backup reads the newest values, so
//!   states later in the sweep already see this sweep's updates.
//!
//! States are backed up in index order (row-major for a gridworld: top row
//! first, left to right), skipping walls. [`ValueIteration::step_state`] does
//! one backup at a time so a UI can walk through a sweep state by state;
//! mid-sweep, [`ValueIteration::utility`] shows the new values of the states
//! already backed up and the old values of the rest.

use super::{Convergence, Policy, Solution, Stopping, DIVERGENCE_LIMIT};
use crate::mdp::{larger, Model};

#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum SweepMode {
    #[default]
    Synchronous,
    InPlace,
}

/// The value-iteration state machine.
#[derive(Debug, Clone, PartialEq)]
pub struct ValueIteration {
    mode: SweepMode,
    /// U_k: the utilities at the start of the current sweep.
    previous: Vec<f64>,
    /// The utilities at the start of the last completed sweep (what its
    /// backups read, in synchronous mode).
    last_start: Vec<f64>,
    /// The utilities as shown: U_k with the states before `cursor` updated.
    current: Vec<f64>,
    /// Index of the next state to back up within the current sweep.
    cursor: usize,
    /// Largest |ΔU| seen so far in the current sweep.
    sweep_residual: f64,
    sweeps: usize,
    /// max |ΔU| of the last completed sweep (+∞ before the first).
    residual: f64,
}

/// What one state's backup did.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StateStep {
    pub state: usize,
    pub old: f64,
    pub new: f64,
    /// Whether this backup completed a sweep.
    pub sweep_done: bool,
}

impl ValueIteration {
    /// U_0 = 0 for every state.
    pub fn new(num_states: usize, mode: SweepMode) -> Self {
        Self::from_utility(vec![0.0; num_states], mode)
    }

    /// Continues from the given utilities (for changing γ mid-run).
    pub fn from_utility(utility: Vec<f64>, mode: SweepMode) -> Self {
        ValueIteration {
            mode,
            previous: utility.clone(),
            last_start: utility.clone(),
            current: utility,
            cursor: 0,
            sweep_residual: 0.0,
            sweeps: 0,
            residual: f64::INFINITY,
        }
    }

    /// A stepper at a sweep boundary with the given state (for callers that
    /// compute a phase themselves, e.g. an exact policy evaluation).
    pub fn restore(utility: Vec<f64>, mode: SweepMode, sweeps: usize, residual: f64, last_start: Vec<f64>) -> Self {
        ValueIteration {
            mode,
            previous: utility.clone(),
            last_start,
            current: utility,
            cursor: 0,
            sweep_residual: 0.0,
            sweeps,
            residual,
        }
    }

    /// Sets one state's current value (a backup done by the caller, as in
    /// prioritized sweeping); the sweep start stays.
    pub fn set_value(&mut self, state: usize, value: f64) {
        self.current[state] = value;
    }

    /// Closes a sweep done through [`Self::set_value`]: its residual is
    /// max |U − U_start|.
    pub fn close_sweep(&mut self) {
        self.sweep_residual = self
            .current
            .iter()
            .zip(&self.previous)
            .map(|(a, b)| (a - b).abs())
            .fold(0.0, f64::max);
        self.finish_sweep();
    }

    pub fn mode(&self) -> SweepMode {
        self.mode
    }
    /// Changes the mode; takes effect from the next sweep.
    pub fn set_mode(&mut self, mode: SweepMode) {
        self.mode = mode;
    }
    /// The utilities as they stand (mid-sweep: partly updated).
    pub fn utility(&self) -> &[f64] {
        &self.current
    }
    /// U_k at the start of the current sweep.
    pub fn previous(&self) -> &[f64] {
        &self.previous
    }
    /// The utilities at the start of the last completed sweep.
    pub fn last_start(&self) -> &[f64] {
        &self.last_start
    }
    /// The index of the next state this sweep backs up (0 between sweeps).
    pub fn cursor(&self) -> usize {
        self.cursor
    }
    /// Completed sweeps.
    pub fn sweeps(&self) -> usize {
        self.sweeps
    }
    /// max |ΔU| of the last completed sweep; +∞ before the first.
    pub fn residual(&self) -> f64 {
        self.residual
    }
    /// Whether a sweep is partly done.
    pub fn mid_sweep(&self) -> bool {
        self.cursor > 0
    }
    /// The next state `step_state` will back up, if the model has any.
    pub fn next_state(&self, model: &impl Model) -> Option<usize> {
        next_backed_up(model, self.cursor).or_else(|| next_backed_up(model, 0))
    }

    /// The utilities a backup of the next state reads.
    fn source(&self) -> &[f64] {
        match self.mode {
            SweepMode::Synchronous => &self.previous,
            SweepMode::InPlace => &self.current,
        }
    }

    /// One state's backup, in sweep order.
    pub fn step_state(&mut self, model: &impl Model) -> Option<StateStep> {
        self.step_state_with(model, None)
    }

    /// One state's backup; with a policy, the policy-evaluation backup
    /// U(s) ← Σ_a π(a|s) Σ_{s'} P(s'|s, a) [r + γ U(s')] instead of the max.
    pub fn step_state_with(&mut self, model: &impl Model, policy: Option<&Policy>) -> Option<StateStep> {
        let state = match next_backed_up(model, self.cursor) {
            Some(s) => s,
            None => {
                // The sweep ran off the end without a backup left: close it.
                if self.cursor > 0 {
                    self.finish_sweep();
                }
                next_backed_up(model, 0)?
            }
        };
        let new = backup_with(model, policy, state, self.source());
        let old = self.current[state];
        self.sweep_residual = larger(self.sweep_residual, (new - self.previous[state]).abs());
        self.current[state] = new;
        self.cursor = state + 1;
        let sweep_done = next_backed_up(model, self.cursor).is_none();
        if sweep_done {
            self.finish_sweep();
        }
        Some(StateStep {
            state,
            old,
            new,
            sweep_done,
        })
    }

    fn finish_sweep(&mut self) {
        std::mem::swap(&mut self.last_start, &mut self.previous);
        self.previous.copy_from_slice(&self.current);
        self.residual = self.sweep_residual;
        self.sweep_residual = 0.0;
        self.cursor = 0;
        self.sweeps += 1;
    }

    /// Completes the current sweep (or does a whole one) and returns its
    /// max |ΔU|.
    pub fn sweep(&mut self, model: &impl Model) -> f64 {
        self.sweep_with(model, None)
    }

    /// A whole sweep of optimal backups, or of `policy`'s evaluation backups.
    pub fn sweep_with(&mut self, model: &impl Model, policy: Option<&Policy>) -> f64 {
        if self.cursor > 0 || policy.is_some() {
            while let Some(step) = self.step_state_with(model, policy) {
                if step.sweep_done {
                    break;
                }
            }
            return self.residual;
        }
        match self.mode {
            SweepMode::Synchronous => {
                let r = model.sweep_into(&self.previous, &mut self.current);
                self.last_start.copy_from_slice(&self.previous);
                self.previous.copy_from_slice(&self.current);
                self.residual = r;
            }
            SweepMode::InPlace => {
                let mut r: f64 = 0.0;
                for s in 0..model.num_states() {
                    let v = model.backup(s, &self.current);
                    r = larger(r, (v - self.current[s]).abs());
                    self.current[s] = v;
                }
                self.last_start.copy_from_slice(&self.previous);
                self.previous.copy_from_slice(&self.current);
                self.residual = r;
            }
        }
        self.sweeps += 1;
        self.residual
    }

    /// Sweeps until the stopping rule holds or the cap is reached.
    pub fn run(&mut self, model: &impl Model, stopping: &Stopping) -> Convergence {
        self.run_with(model, None, stopping)
    }

    /// Sweeps of optimal backups, or of `policy`'s evaluation backups, until
    /// the stopping rule holds or the cap is reached.
    pub fn run_with(&mut self, model: &impl Model, policy: Option<&Policy>, stopping: &Stopping) -> Convergence {
        let threshold = stopping.threshold(model.discount());
        let start = self.sweeps;
        loop {
            if self.sweeps - start >= stopping.max_sweeps {
                return Convergence::SweepCap {
                    cap: stopping.max_sweeps,
                };
            }
            let r = self.sweep_with(model, policy);
            if r < threshold {
                return Convergence::Converged;
            }
            if !r.is_finite() || self.current.iter().any(|u| u.abs() > DIVERGENCE_LIMIT) {
                return Convergence::Diverging;
            }
        }
    }

    pub fn into_utility(self) -> Vec<f64> {
        self.current
    }
}

/// The backup of `state` against `source`: optimal, or under `policy`.
pub fn backup_with(model: &impl Model, policy: Option<&Policy>, state: usize, source: &[f64]) -> f64 {
    match policy {
        Some(p) if !model.is_terminal(state) => p.value(model, state, source),
        _ => model.backup(state, source),
    }
}

/// The first state at or after `from` that a sweep backs up: every
/// non-terminal state, and the terminals whose utility is not 0 (so that
/// U_1(t) = U(t) from U_0 = 0). Walls and 0-utility terminals never change.
fn next_backed_up(model: &impl Model, from: usize) -> Option<usize> {
    (from..model.num_states()).find(|&s| !model.is_terminal(s) || model.terminal_utility(s) != 0.0)
}

/// Value iteration from U_0 = 0 to convergence.
pub fn solve(model: &impl Model, mode: SweepMode, stopping: &Stopping) -> Solution {
    solve_with(model, mode, None, stopping)
}

/// Sweeps from U_0 = 0 in `mode` to convergence: value iteration, or the
/// iterative evaluation of `policy`.
pub fn solve_with(model: &impl Model, mode: SweepMode, policy: Option<&Policy>, stopping: &Stopping) -> Solution {
    let mut vi = ValueIteration::new(model.num_states(), mode);
    let convergence = vi.run_with(model, policy, stopping);
    Solution {
        sweeps: vi.sweeps(),
        residual: vi.residual(),
        utility: vi.into_utility(),
        convergence,
    }
}

/// Exactly `k` synchronous sweeps from U_0 = 0.
pub fn sweeps(model: &impl Model, k: usize) -> Solution {
    sweeps_with(model, SweepMode::Synchronous, None, k)
}

/// Exactly `k` sweeps from U_0 = 0 in `mode`: of optimal backups, or of
/// `policy`'s evaluation backups.
pub fn sweeps_with(model: &impl Model, mode: SweepMode, policy: Option<&Policy>, k: usize) -> Solution {
    let mut vi = ValueIteration::new(model.num_states(), mode);
    for _ in 0..k {
        vi.sweep_with(model, policy);
    }
    let threshold = super::Stopping::default().threshold(model.discount());
    Solution {
        sweeps: vi.sweeps(),
        residual: vi.residual(),
        convergence: if vi.residual() < threshold {
            Convergence::Converged
        } else {
            Convergence::SweepCap { cap: k }
        },
        utility: vi.into_utility(),
    }
}
