//! Planning with a known model: value iteration, policy evaluation and policy
//! iteration, the Q values and greedy policy of a utility function, and the
//! backup records behind the UI's "explain this update" panel.
//!
//! **Stopping rule.** Value iteration stops after sweep k + 1 when the max-norm
//! residual ‖U_{k+1} − U_k‖∞ < ε(1 − γ)/γ, which guarantees ‖U_{k+1} − U*‖∞ < ε
//! (AIMA, Eq. 17.8). For γ = 0 one sweep is exact (U = R), so it stops after
//! one sweep; for γ = 1 there is no such bound and it stops when the residual
//! is below ε. Every loop has a sweep cap, and hitting it is reported as
//! [`Convergence::SweepCap`], never an endless loop; utilities that grow
//! without bound (γ = 1 with a policy that never ends and a positive reward)
//! are reported as [`Convergence::Diverging`].

pub mod backup;
pub mod lecture;
pub mod policy_iteration;
pub mod value_iteration;

pub use backup::{greedy, q_values, record, ActionRecord, BackupRecord, Greedy, OutcomeRecord, TIE_TOLERANCE};
pub use policy_iteration::{evaluate_exact, evaluate_iterative, Policy, PolicyIteration};
pub use value_iteration::{SweepMode, ValueIteration};

use serde::Serialize;
use thiserror::Error;

/// Default ε for the stopping rule.
pub const DEFAULT_TOLERANCE: f64 = 1e-6;
/// Default sweep cap.
pub const DEFAULT_MAX_SWEEPS: usize = 100_000;
/// Utilities beyond this magnitude are taken as diverging.
pub const DIVERGENCE_LIMIT: f64 = 1e12;

/// When to stop sweeping.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Stopping {
    /// ε: the wanted max-norm distance to the fixed point.
    pub tolerance: f64,
    /// The sweep cap.
    pub max_sweeps: usize,
}

impl Default for Stopping {
    fn default() -> Self {
        Stopping {
            tolerance: DEFAULT_TOLERANCE,
            max_sweeps: DEFAULT_MAX_SWEEPS,
        }
    }
}

impl Stopping {
    /// The residual below which sweeping stops: ε(1 − γ)/γ for 0 < γ < 1,
    /// +∞ for γ = 0 (one sweep is exact), ε for γ = 1.
    pub fn threshold(&self, discount: f64) -> f64 {
        if discount <= 0.0 {
            f64::INFINITY
        } else if discount < 1.0 {
            self.tolerance * (1.0 - discount) / discount
        } else {
            self.tolerance
        }
    }
}

/// How a run ended.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
#[serde(rename_all = "snake_case", tag = "status")]
pub enum Convergence {
    /// The stopping rule was met.
    Converged,
    /// The sweep cap was reached first.
    SweepCap { cap: usize },
    /// The utilities grow without bound.
    Diverging,
}

/// The result of solving (or evaluating) to convergence.
#[derive(Debug, Clone, PartialEq)]
pub struct Solution {
    /// U(s) for every state.
    pub utility: Vec<f64>,
    /// Sweeps done (value iteration) or policy-iteration rounds.
    pub sweeps: usize,
    /// The last max-norm residual (0 for an exact solve).
    pub residual: f64,
    pub convergence: Convergence,
}

impl Solution {
    pub fn converged(&self) -> bool {
        self.convergence == Convergence::Converged
    }
    /// The solution if it converged, else the typed reason it did not.
    pub fn into_result(self) -> Result<Solution, SolveError> {
        match self.convergence {
            Convergence::Converged => Ok(self),
            Convergence::SweepCap { cap } => Err(SolveError::NotConverged {
                sweeps: cap,
                residual: self.residual,
            }),
            Convergence::Diverging => Err(SolveError::Diverging { sweeps: self.sweeps }),
        }
    }
}

/// Why solving failed.
#[derive(Debug, Error, Clone, PartialEq)]
pub enum SolveError {
    NotConverged { sweeps: usize, residual: f64 },
    Diverging { sweeps: usize },
    Improper { state: usize },
    TooLarge { states: usize, max: usize },
    PolicyShape { got: usize, expected: usize },
}

impl crate::i18n::Localize for SolveError {
    fn text(&self) -> crate::i18n::Text {
        use crate::i18n::Text;
        match self {
            SolveError::NotConverged { sweeps, residual } => Text::new("error-solve-not-converged")
                .arg("sweeps", *sweeps)
                .sci("residual", *residual, 3),
            SolveError::Diverging { sweeps } => Text::new("error-solve-diverging").arg("sweeps", *sweeps),
            SolveError::Improper { state } => Text::new("error-solve-improper").arg("state", *state),
            SolveError::TooLarge { states, max } => Text::new("error-solve-too-large")
                .arg("states", *states)
                .arg("max", *max),
            SolveError::PolicyShape { got, expected } => Text::new("error-solve-policy-shape")
                .arg("got", *got)
                .arg("expected", *expected),
        }
    }
}

crate::english_display!(SolveError);
