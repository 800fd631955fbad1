//! The activation functions f applied element-wise after a dense layer,
//! a = f(z), and their derivatives written in terms of the output a (which
//! is what the backward pass keeps):
//!
//! ```text
//! identity  f(z) = z                 f'(z) = 1
//! ReLU      f(z) = max(0, z)         f'(z) = 1 if z > 0 else 0   (= 1 if a > 0)
//! tanh      f(z) = tanh z            f'(z) = 1 − tanh² z         (= 1 − a²)
//! ```
//!
//! tanh is [`crate::math::tanh`], so a network gives the same bits on every
//! platform.

use serde::{Deserialize, Serialize};

#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Activation {
    /// f(z) = z (the output layer of a Q network, or of a policy's logits).
    Identity,
    /// f(z) = max(0, z).
    #[default]
    Relu,
    /// f(z) = tanh z.
    Tanh,
}

impl Activation {
    pub const ALL: [Activation; 3] = [Activation::Identity, Activation::Relu, Activation::Tanh];

    pub fn name(self) -> &'static str {
        match self {
            Activation::Identity => "identity",
            Activation::Relu => "relu",
            Activation::Tanh => "tanh",
        }
    }

    /// f(z).
    #[inline(always)]
    pub fn apply(self, z: f64) -> f64 {
        match self {
            Activation::Identity => z,
            Activation::Relu => {
                if z > 0.0 {
                    z
                } else {
                    0.0
                }
            }
            Activation::Tanh => crate::math::tanh(z),
        }
    }

    /// f'(z) from a = f(z).
    #[inline(always)]
    pub fn derivative_from_output(self, a: f64) -> f64 {
        match self {
            Activation::Identity => 1.0,
            Activation::Relu => {
                if a > 0.0 {
                    1.0
                } else {
                    0.0
                }
            }
            Activation::Tanh => 1.0 - a * a,
        }
    }

    /// Applies f to every element in place.
    #[inline]
    pub fn apply_all(self, values: &mut [f64]) {
        match self {
            Activation::Identity => {}
            // `apply`'s comparison, not `f64::max` (a call to `fmax` in wasm).
            Activation::Relu => values.iter_mut().for_each(|v| *v = Activation::Relu.apply(*v)),
            Activation::Tanh => values.iter_mut().for_each(|v| *v = crate::math::tanh(*v)),
        }
    }

    /// δ_k ← δ_k · f'(z_k) for every k, from the outputs a_k (one loop per
    /// function, the `match` outside it).
    #[inline]
    pub fn scale_by_derivative(self, deltas: &mut [f64], outputs: &[f64]) {
        match self {
            Activation::Identity => {}
            Activation::Relu => {
                for (d, a) in deltas.iter_mut().zip(outputs) {
                    *d *= Activation::Relu.derivative_from_output(*a);
                }
            }
            Activation::Tanh => {
                for (d, a) in deltas.iter_mut().zip(outputs) {
                    *d *= Activation::Tanh.derivative_from_output(*a);
                }
            }
        }
    }
}
