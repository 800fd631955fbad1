//! Eligibility traces (Sutton & Barto, ch. 7 and 12). After each TD error
//! δ = target − V(x_t) of the entry x_t just visited (a state for TD, a
//! state–action pair for SARSA and Q-learning):
//!
//! ```text
//! e(x_t) ← e(x_t) + 1          (accumulating)   or   e(x_t) ← 1   (replacing)
//! V(x)   ← V(x) + α(N_x) δ e(x)   for every x with e(x) ≠ 0
//! e(x)   ← γ λ e(x)
//! ```
//!
//! Watkins's Q(λ) sets every e(x) to 0 instead of decaying it when the next
//! action is exploratory (not greedy); traces are cleared at the start of
//! every episode. Only the non-zero traces are kept in a list, so a step
//! costs the number of recently visited entries, not the grid's size; a
//! trace that decays below [`TRACE_CUTOFF`] is dropped. λ = 0 gives exactly
//! the one-step update.

use super::LearnError;
use serde::{Deserialize, Serialize};

/// Traces below this are set to 0 and forgotten.
pub const TRACE_CUTOFF: f64 = 1e-8;

#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "snake_case")]
pub enum TraceKind {
    #[default]
    Accumulating,
    Replacing,
}

impl TraceKind {
    pub fn name(self) -> &'static str {
        match self {
            TraceKind::Accumulating => "accumulating",
            TraceKind::Replacing => "replacing",
        }
    }
}

/// λ and the kind of trace.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Traces {
    pub lambda: f64,
    pub kind: TraceKind,
}

impl Traces {
    pub fn validate(&self) -> Result<(), LearnError> {
        if !(0.0..=1.0).contains(&self.lambda) {
            return Err(LearnError::Lambda(self.lambda));
        }
        Ok(())
    }
}

/// The traces of a table of `len` entries.
#[derive(Debug, Clone, PartialEq)]
pub struct TraceTable {
    kind: TraceKind,
    /// γλ.
    decay: f64,
    values: Vec<f64>,
    /// The entries with e ≠ 0 (each once).
    active: Vec<u32>,
}

impl TraceTable {
    pub fn new(len: usize, traces: Traces, discount: f64) -> Self {
        TraceTable {
            kind: traces.kind,
            decay: discount * traces.lambda,
            values: vec![0.0; len],
            active: Vec::new(),
        }
    }

    /// e(x) for every entry.
    pub fn values(&self) -> &[f64] {
        &self.values
    }

    /// Marks entry `i` as just visited.
    #[inline]
    pub fn visit(&mut self, i: usize) {
        if self.values[i] == 0.0 {
            self.active.push(i as u32);
        }
        match self.kind {
            TraceKind::Accumulating => self.values[i] += 1.0,
            TraceKind::Replacing => self.values[i] = 1.0,
        }
    }

    /// Calls `f(x, e(x))` for every entry with a non-zero trace.
    #[inline]
    pub fn for_each(&self, mut f: impl FnMut(usize, f64)) {
        for &i in &self.active {
            f(i as usize, self.values[i as usize]);
        }
    }

    /// e ← γλ e, dropping traces below [`TRACE_CUTOFF`].
    #[inline]
    pub fn decay(&mut self) {
        let decay = self.decay;
        let values = &mut self.values;
        self.active.retain(|&i| {
            let e = &mut values[i as usize];
            *e *= decay;
            if e.abs() < TRACE_CUTOFF {
                *e = 0.0;
                false
            } else {
                true
            }
        });
    }

    /// e ← 0 everywhere.
    pub fn clear(&mut self) {
        for &i in &self.active {
            self.values[i as usize] = 0.0;
        }
        self.active.clear();
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn accumulating_and_replacing() {
        let t = Traces {
            lambda: 0.5,
            kind: TraceKind::Accumulating,
        };
        let mut acc = TraceTable::new(3, t, 1.0);
        acc.visit(1);
        acc.visit(1);
        assert_eq!(acc.values(), &[0.0, 2.0, 0.0]);
        acc.decay();
        acc.visit(2);
        assert_eq!(acc.values(), &[0.0, 1.0, 1.0]);
        let mut rep = TraceTable::new(
            3,
            Traces {
                kind: TraceKind::Replacing,
                ..t
            },
            1.0,
        );
        rep.visit(1);
        rep.visit(1);
        assert_eq!(rep.values(), &[0.0, 1.0, 0.0]);
        let mut seen = Vec::new();
        acc.for_each(|i, e| seen.push((i, e)));
        assert_eq!(seen, vec![(1, 1.0), (2, 1.0)]);
        acc.clear();
        assert_eq!(acc.values(), &[0.0; 3]);
        // λ = 0 forgets at once.
        let mut zero = TraceTable::new(2, Traces { lambda: 0.0, ..t }, 0.9);
        zero.visit(0);
        zero.decay();
        let mut n = 0;
        zero.for_each(|_, _| n += 1);
        assert_eq!(n, 0);
        assert!(Traces { lambda: 1.5, ..t }.validate().is_err());
    }
}
