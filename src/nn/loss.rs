//! Losses between a prediction ŷ and a target y, their gradients ∂ℓ/∂ŷ, and
//! the softmax that turns logits into probabilities.
//!
//! ```text
//! squared error   ℓ(ŷ, y) = (ŷ − y)²                          ∂ℓ/∂ŷ = 2 (ŷ − y)
//! Huber (δ > 0)   ℓ(ŷ, y) = ½ e²            if |e| ≤ δ         ∂ℓ/∂ŷ = e
//!                          δ (|e| − ½ δ)    otherwise,          ∂ℓ/∂ŷ = δ sign e
//!                 with e = ŷ − y
//! ```
//!
//! The mean-squared loss of a batch is (1/n) Σ_k ℓ(ŷ_k, y_k). Huber's
//! gradient is the error clipped to [−δ, δ] — the DQN paper's "clip the error
//! term to [−1, 1]" is Huber with δ = 1 — so one outlier target cannot throw
//! the weights far.
//!
//! Softmax and its log, for a policy π(a|s) = softmax(z)_a over logits z:
//!
//! ```text
//! softmax(z)_a = e^{z_a − m} / Σ_b e^{z_b − m},   m = max_b z_b (the shift changes nothing but overflow)
//! log softmax(z)_a = z_a − m − ln Σ_b e^{z_b − m}
//! ∂ log softmax(z)_a / ∂z_b = 1[a = b] − softmax(z)_b
//! ```
//!
//! e^x and ln are [`crate::math`]'s, the same bits on every platform.

use crate::math::{exp, ln};
use serde::{Deserialize, Serialize};

/// The Huber threshold of the DQN paper's error clipping.
pub const DEFAULT_HUBER_DELTA: f64 = 1.0;

#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case", tag = "kind")]
pub enum Loss {
    /// ℓ = (ŷ − y)².
    SquaredError,
    /// ℓ = ½ e² for |e| ≤ δ, δ (|e| − ½ δ) beyond.
    Huber { delta: f64 },
}

impl Default for Loss {
    fn default() -> Self {
        Loss::Huber {
            delta: DEFAULT_HUBER_DELTA,
        }
    }
}

impl Loss {
    pub fn name(self) -> &'static str {
        match self {
            Loss::SquaredError => "squared-error",
            Loss::Huber { .. } => "huber",
        }
    }

    /// ℓ(ŷ, y).
    #[inline]
    pub fn value(self, prediction: f64, target: f64) -> f64 {
        let e = prediction - target;
        match self {
            Loss::SquaredError => e * e,
            Loss::Huber { delta } => {
                if e.abs() <= delta {
                    0.5 * e * e
                } else {
                    delta * (e.abs() - 0.5 * delta)
                }
            }
        }
    }

    /// ∂ℓ/∂ŷ.
    #[inline]
    pub fn gradient(self, prediction: f64, target: f64) -> f64 {
        let e = prediction - target;
        match self {
            Loss::SquaredError => 2.0 * e,
            Loss::Huber { delta } => e.clamp(-delta, delta),
        }
    }

    /// The mean of ℓ over a batch (0 for an empty one).
    pub fn mean(self, predictions: &[f64], targets: &[f64]) -> f64 {
        if predictions.is_empty() {
            return 0.0;
        }
        let sum: f64 = predictions.iter().zip(targets).map(|(p, t)| self.value(*p, *t)).sum();
        sum / predictions.len() as f64
    }
}

/// softmax(z), computed with the max subtracted (never overflows).
pub fn softmax(logits: &[f64]) -> Vec<f64> {
    let mut out = logits.to_vec();
    softmax_in_place(&mut out);
    out
}

/// softmax in place.
pub fn softmax_in_place(values: &mut [f64]) {
    let m = values.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    let mut sum = 0.0;
    for v in values.iter_mut() {
        *v = exp(*v - m);
        sum += *v;
    }
    for v in values.iter_mut() {
        *v /= sum;
    }
}

/// log softmax(z)_a for every a.
pub fn log_softmax(logits: &[f64]) -> Vec<f64> {
    let m = logits.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    let sum: f64 = logits.iter().map(|z| exp(z - m)).sum();
    let log_sum = ln(sum);
    logits.iter().map(|z| z - m - log_sum).collect()
}

/// ∂ log softmax(z)_a / ∂z = e_a − softmax(z), from the probabilities.
pub fn log_softmax_gradient(probabilities: &[f64], action: usize) -> Vec<f64> {
    probabilities
        .iter()
        .enumerate()
        .map(|(b, p)| if b == action { 1.0 - p } else { -p })
        .collect()
}
