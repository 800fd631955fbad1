//! Gradient-descent steps on a network's parameters θ given ∇_θ L:
//!
//! ```text
//! SGD    θ ← θ − α ∇L
//! Adam   m ← β₁ m + (1 − β₁) ∇L          (first moment)
//!        v ← β₂ v + (1 − β₂) (∇L)²       (second moment, element-wise)
//!        m̂ = m / (1 − β₁ᵗ),  v̂ = v / (1 − β₂ᵗ)   (bias corrections, t = steps so far)
//!        θ ← θ − α m̂ / (√v̂ + ε)
//! ```
//!
//! (Kingma & Ba 2015, Algorithm 1, with their defaults β₁ = 0.9,
//! β₂ = 0.999, ε = 10⁻⁸.) β₁ᵗ and β₂ᵗ are kept as running products, so no
//! `powi` (whose result may differ between platforms) is needed.

use super::{Gradients, Network, NnError};
use serde::{Deserialize, Serialize};

/// Kingma & Ba's defaults.
pub const ADAM_BETA1: f64 = 0.9;
pub const ADAM_BETA2: f64 = 0.999;
pub const ADAM_EPSILON: f64 = 1e-8;

/// The optimiser's settings.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case", tag = "kind")]
pub enum OptimizerConfig {
    Sgd {
        learning_rate: f64,
    },
    Adam {
        learning_rate: f64,
        beta1: f64,
        beta2: f64,
        epsilon: f64,
    },
}

impl OptimizerConfig {
    /// Adam with Kingma & Ba's β₁, β₂, ε and step size α.
    pub fn adam(learning_rate: f64) -> OptimizerConfig {
        OptimizerConfig::Adam {
            learning_rate,
            beta1: ADAM_BETA1,
            beta2: ADAM_BETA2,
            epsilon: ADAM_EPSILON,
        }
    }

    pub fn learning_rate(&self) -> f64 {
        match *self {
            OptimizerConfig::Sgd { learning_rate } | OptimizerConfig::Adam { learning_rate, .. } => learning_rate,
        }
    }

    pub fn validate(&self) -> Result<(), NnError> {
        let bad = |name: &'static str, value: f64| Err(NnError::Setting { name, value });
        let lr = self.learning_rate();
        if !(lr > 0.0 && lr <= 10.0) {
            return bad("learning rate α (in (0, 10])", lr);
        }
        if let OptimizerConfig::Adam {
            beta1, beta2, epsilon, ..
        } = *self
        {
            if !(0.0..1.0).contains(&beta1) {
                return bad("Adam β₁ (in [0, 1))", beta1);
            }
            if !(0.0..1.0).contains(&beta2) {
                return bad("Adam β₂ (in [0, 1))", beta2);
            }
            if !(epsilon > 0.0 && epsilon <= 1.0) {
                return bad("Adam ε (in (0, 1])", epsilon);
            }
        }
        Ok(())
    }
}

/// An optimiser with its state (Adam's moments and step count).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Optimizer {
    config: OptimizerConfig,
    /// Adam's m and v (empty for SGD).
    first_moment: Option<Gradients>,
    second_moment: Option<Gradients>,
    /// β₁ᵗ and β₂ᵗ.
    beta1_power: f64,
    beta2_power: f64,
    steps: u64,
}

impl Optimizer {
    /// An optimiser for `network`'s parameters.
    pub fn new(config: OptimizerConfig, network: &Network) -> Result<Optimizer, NnError> {
        config.validate()?;
        let adam = matches!(config, OptimizerConfig::Adam { .. });
        Ok(Optimizer {
            config,
            first_moment: adam.then(|| Gradients::zeros(network)),
            second_moment: adam.then(|| Gradients::zeros(network)),
            beta1_power: 1.0,
            beta2_power: 1.0,
            steps: 0,
        })
    }

    pub fn config(&self) -> &OptimizerConfig {
        &self.config
    }
    /// Steps taken (t).
    pub fn steps(&self) -> u64 {
        self.steps
    }

    /// Changes α (a schedule), keeping the moments.
    pub fn set_learning_rate(&mut self, alpha: f64) {
        match &mut self.config {
            OptimizerConfig::Sgd { learning_rate } | OptimizerConfig::Adam { learning_rate, .. } => {
                *learning_rate = alpha
            }
        }
    }

    /// One step θ ← θ − … against the gradient `g` (the gradient of the loss
    /// to be *minimised*).
    pub fn step(&mut self, network: &mut Network, g: &Gradients) {
        self.steps += 1;
        match self.config {
            OptimizerConfig::Sgd { learning_rate } => {
                for (layer, (gw, gb)) in network.layers.iter_mut().zip(g.weights.iter().zip(&g.biases)) {
                    for (w, d) in layer.weights.iter_mut().zip(gw) {
                        *w -= learning_rate * d;
                    }
                    for (b, d) in layer.biases.iter_mut().zip(gb) {
                        *b -= learning_rate * d;
                    }
                }
            }
            OptimizerConfig::Adam {
                learning_rate,
                beta1,
                beta2,
                epsilon,
            } => {
                self.beta1_power *= beta1;
                self.beta2_power *= beta2;
                let (c1, c2) = (1.0 - self.beta1_power, 1.0 - self.beta2_power);
                let (Some(m), Some(v)) = (self.first_moment.as_mut(), self.second_moment.as_mut()) else {
                    return; // invariant: Adam always has its moments (set in `new`)
                };
                let adam = AdamStep {
                    learning_rate,
                    beta1,
                    beta2,
                    epsilon,
                    c1,
                    c2,
                };
                for (l, layer) in network.layers.iter_mut().enumerate() {
                    adam.update(&mut layer.weights, &g.weights[l], &mut m.weights[l], &mut v.weights[l]);
                    adam.update(&mut layer.biases, &g.biases[l], &mut m.biases[l], &mut v.biases[l]);
                }
            }
        }
    }
}

/// One Adam step's constants: the settings and the bias corrections
/// c₁ = 1 − β₁ᵗ, c₂ = 1 − β₂ᵗ.
#[derive(Debug, Clone, Copy)]
struct AdamStep {
    learning_rate: f64,
    beta1: f64,
    beta2: f64,
    epsilon: f64,
    c1: f64,
    c2: f64,
}

impl AdamStep {
    /// The module's Adam update of one parameter θ with gradient d.
    #[inline(always)]
    fn update_one(&self, t: &mut f64, d: f64, m: &mut f64, v: &mut f64) {
        *m = self.beta1 * *m + (1.0 - self.beta1) * d;
        *v = self.beta2 * *v + (1.0 - self.beta2) * (d * d);
        let m_hat = *m / self.c1;
        let v_hat = *v / self.c2;
        *t -= self.learning_rate * m_hat / (v_hat.sqrt() + self.epsilon);
    }

    /// [`AdamStep::update_one`] for every parameter of a slice.
    #[cfg(not(all(target_arch = "wasm32", target_feature = "simd128")))]
    #[inline(always)]
    fn update(&self, theta: &mut [f64], grad: &[f64], m: &mut [f64], v: &mut [f64]) {
        for (((t, d), m), v) in theta.iter_mut().zip(grad).zip(m.iter_mut()).zip(v.iter_mut()) {
            self.update_one(t, *d, m, v);
        }
    }

    /// [`AdamStep::update`] on wasm32 with simd128, two parameters at a
    /// time: the same operations lane by lane (division and square root are
    /// correctly rounded in both), so the same bits as the scalar code; the
    /// page's opt-level "s" would do its three divisions and a square root
    /// one parameter at a time.
    #[cfg(all(target_arch = "wasm32", target_feature = "simd128"))]
    #[inline(always)]
    fn update(&self, theta: &mut [f64], grad: &[f64], m: &mut [f64], v: &mut [f64]) {
        use crate::pairs::{load, store};
        use core::arch::wasm32::*;
        let n = theta.len().min(grad.len()).min(m.len()).min(v.len());
        let (theta, grad, m, v) = (&mut theta[..n], &grad[..n], &mut m[..n], &mut v[..n]);
        let splat = f64x2_splat;
        let (b1, b2) = (splat(self.beta1), splat(self.beta2));
        let (one_b1, one_b2) = (splat(1.0 - self.beta1), splat(1.0 - self.beta2));
        let (c1, c2) = (splat(self.c1), splat(self.c2));
        let (lr, eps) = (splat(self.learning_rate), splat(self.epsilon));
        let pairs = n / 2 * 2;
        for c in (0..pairs).step_by(2) {
            let d = load(grad, c);
            let m2 = f64x2_add(f64x2_mul(b1, load(m, c)), f64x2_mul(one_b1, d));
            let v2 = f64x2_add(f64x2_mul(b2, load(v, c)), f64x2_mul(one_b2, f64x2_mul(d, d)));
            store(m, c, m2);
            store(v, c, v2);
            let m_hat = f64x2_div(m2, c1);
            let v_hat = f64x2_div(v2, c2);
            let step = f64x2_div(f64x2_mul(lr, m_hat), f64x2_add(f64x2_sqrt(v_hat), eps));
            store(theta, c, f64x2_sub(load(theta, c), step));
        }
        for k in pairs..n {
            self.update_one(&mut theta[k], grad[k], &mut m[k], &mut v[k]);
        }
    }
}
