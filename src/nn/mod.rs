//! A small dense neural network, written out so it can be read: layers,
//! activations, losses, backpropagation, SGD and Adam.
//!
//! **Forward pass.** A network of L dense layers maps an input x to an
//! output a_L:
//!
//! ```text
//! a_0 = x
//! z_l = W_l a_{l−1} + b_l          (W_l is n_l × n_{l−1}, b_l has n_l entries)
//! a_l = f_l(z_l)                   (f_l element-wise: identity, ReLU or tanh)
//! ```
//!
//! **Backward pass** (backpropagation: the chain rule, from the output back).
//! Given g = ∂L/∂a_L, the gradient of the loss with respect to the output:
//!
//! ```text
//! δ_L = g ⊙ f_L'(z_L)
//! ∂L/∂W_l = δ_l a_{l−1}ᵀ,   ∂L/∂b_l = δ_l
//! δ_{l−1} = (W_lᵀ δ_l) ⊙ f_{l−1}'(z_{l−1})
//! ```
//!
//! f'(z) is computed from a = f(z) ([`Activation::derivative_from_output`]),
//! so the forward pass keeps only the a_l ([`Trace`]). Gradients of a batch
//! are summed ([`Network::backward`] adds to a [`Gradients`]); the caller
//! scales g by 1/n for a mean.
//!
//! **Initialisation** (biases 0; weights uniform, from the seeded
//! [`LabRng`], so a seed gives the same network on every platform):
//! Xavier/Glorot W_ji ~ U(−√(6/(n_in + n_out)), +…) for tanh and identity
//! layers, He W_ji ~ U(−√(6/n_in), +…) for ReLU layers (He et al. 2015's
//! variance 2/n_in, in its uniform form).
//!
//! **f64, not f32** — measured: a forward and backward pass of a
//! 4-64-64-2 ReLU network (the loops of this module, per sample, release
//! build) ran 184 000 samples/s in f64 and 240 000 in f32 natively (1.3×;
//! 1.2–1.4× from 32 to 256 hidden units). That was a one-off: a scratch
//! benchmark run once on the project's 2-core machine, not in the
//! repository, so the f32 figure cannot be re-run from here.
//! The f64 figures are measured today by `cargo bench --bench deep` and,
//! natively and in wasm, by `make bench-wasm` (the `nn 4-128-2` workloads
//! of `src/workloads.rs`). The gain is small because these layers are
//! too narrow for wide vectors to pay, and it would cost: the portable
//! [`crate::math`] functions, the environments and the gradient checks
//! (relative error < 10⁻⁶, which needs f64's 16 digits) are all f64, and an
//! f32 network would need its own f32 exp and tanh to stay bit-identical
//! across platforms. Every operation here is IEEE-754 +, −, ×, ÷ or √ in a
//! fixed order (no fused multiply-add, no reordered sums), so a network
//! computes the same bits natively and on wasm32.
//!
//! **Storage.** `weights[j * inputs + i]` holds W_ji (the weight from input
//! i to unit j): W row-major, one row per unit, as it is written. The
//! forward pass is one dot product per unit, z_j = b_j + W_j· x
//! ([`affine_into`]; on wasm32 two units at a time); the
//! backward pass adds scaled rows, ∂L/∂W_j· += δ_j a_{l−1} and
//! W_lᵀ δ_l = Σ_j δ_j W_j· (skipping units with δ_j = 0, as dead ReLUs are).
//!
//! **Saving.** A network serialises with serde; [`Network::to_json`] and
//! [`Network::from_json`] use the documented format
//!
//! ```text
//! {"format": "rl-lab-network", "version": 1,
//!  "layers": [{"inputs": 4, "outputs": 32, "activation": "relu",
//!              "weights": [… outputs × inputs numbers: W row-major, row j = unit j …],
//!              "biases": [… outputs numbers …]}, …]}
//! ```
//!
//! and reading checks every size and number (a malformed file is an error,
//! never a panic).

pub mod activation;
pub mod loss;
pub mod optimizer;

pub use activation::Activation;
pub use loss::{log_softmax, log_softmax_gradient, softmax, Loss};
pub use optimizer::{Optimizer, OptimizerConfig};

use crate::rng::{uniform, LabRng};
use serde::{Deserialize, Serialize};
use thiserror::Error;

/// The `format` tag of a saved network.
pub const NETWORK_FORMAT: &str = "rl-lab-network";
/// The version of the saved-network format this code writes and reads.
pub const NETWORK_FORMAT_VERSION: u32 = 1;
/// Most units in one layer, and most layers (bounds a loaded file).
pub const MAX_WIDTH: usize = 4096;
pub const MAX_LAYERS: usize = 32;

/// Why a network could not be built, trained or read.
#[derive(Debug, Error, Clone, PartialEq)]
pub enum NnError {
    #[error("a network needs at least an input and an output size, got {0:?}")]
    Shape(Vec<usize>),
    #[error("layer sizes must lie in 1..={max}, got {size}", max = MAX_WIDTH)]
    Width { size: usize },
    #[error("a network has at most {max} layers, got {got}", max = MAX_LAYERS)]
    Depth { got: usize },
    #[error("{name} = {value} is out of range")]
    Setting { name: &'static str, value: f64 },
    #[error("the input has {got} numbers but the network takes {expected}")]
    InputSize { got: usize, expected: usize },
    #[error("cannot read the network file: {0}")]
    Json(String),
    #[error("this is not an RL Lab network file (format `{0}`, expected `{NETWORK_FORMAT}`)")]
    Format(String),
    #[error("network file version {0} is not supported (this RL Lab reads version {NETWORK_FORMAT_VERSION})")]
    Version(u32),
    /// No `version` (`None`), or one that is not a whole number in u32's
    /// range (its JSON text).
    #[error("the network file's version is {}: an RL Lab network file has \"version\": {NETWORK_FORMAT_VERSION}", .0.as_deref().unwrap_or("missing"))]
    BadVersion(Option<String>),
    #[error("layer {layer}: {what}")]
    Layer { layer: usize, what: String },
}

/// How the initial weights are drawn.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Init {
    /// U(±√(6/(n_in + n_out))) (Glorot & Bengio 2010).
    Xavier,
    /// U(±√(6/n_in)) (He et al. 2015, uniform form).
    He,
}

impl Init {
    /// He for ReLU layers, Xavier otherwise.
    pub fn for_activation(a: Activation) -> Init {
        match a {
            Activation::Relu => Init::He,
            _ => Init::Xavier,
        }
    }
    /// The half-width of the uniform distribution.
    pub fn limit(self, inputs: usize, outputs: usize) -> f64 {
        match self {
            Init::Xavier => (6.0 / (inputs + outputs) as f64).sqrt(),
            Init::He => (6.0 / inputs as f64).sqrt(),
        }
    }
}

/// One dense layer a = f(W x + b).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Dense {
    pub inputs: usize,
    pub outputs: usize,
    pub activation: Activation,
    /// W_ji at `[j * inputs + i]` (row-major: row j holds unit j's weights).
    pub weights: Vec<f64>,
    /// b_j.
    pub biases: Vec<f64>,
}

impl Dense {
    /// A layer with weights drawn by `init` and zero biases.
    pub fn new(inputs: usize, outputs: usize, activation: Activation, init: Init, rng: &mut LabRng) -> Dense {
        let limit = init.limit(inputs, outputs);
        Dense {
            inputs,
            outputs,
            activation,
            weights: (0..inputs * outputs).map(|_| uniform(rng, -limit, limit)).collect(),
            biases: vec![0.0; outputs],
        }
    }

    /// W_ji, the weight from input i to output j.
    pub fn weight(&self, output: usize, input: usize) -> f64 {
        self.weights[output * self.inputs + input]
    }

    /// a = f(W x + b) into `out` (`x.len() == inputs`, `out.len() == outputs`).
    #[inline]
    pub fn forward_into(&self, x: &[f64], out: &mut [f64]) {
        affine_into(&self.weights, self.inputs, &self.biases, x, out);
        self.activation.apply_all(out);
    }

    fn validate(&self, layer: usize) -> Result<(), NnError> {
        let err = |what: String| Err(NnError::Layer { layer, what });
        for size in [self.inputs, self.outputs] {
            if !(1..=MAX_WIDTH).contains(&size) {
                return err(format!("size {size} is out of range 1..={MAX_WIDTH}"));
            }
        }
        if self.weights.len() != self.inputs * self.outputs {
            return err(format!(
                "{} weights, but {} inputs × {} outputs need {}",
                self.weights.len(),
                self.inputs,
                self.outputs,
                self.inputs * self.outputs
            ));
        }
        if self.biases.len() != self.outputs {
            return err(format!("{} biases for {} outputs", self.biases.len(), self.outputs));
        }
        if let Some(k) = self.weights.iter().chain(&self.biases).position(|v| !v.is_finite()) {
            return err(format!("parameter {k} is not a finite number"));
        }
        Ok(())
    }
}

/// A stack of dense layers.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Network {
    pub layers: Vec<Dense>,
}

/// The activations a_0 (the input) … a_L of one forward pass, and room for
/// the backward pass's δ, reused between samples so the hot loop does not
/// allocate.
#[derive(Debug, Clone, PartialEq)]
pub struct Trace {
    /// a_0, a_1, …, a_L.
    pub activations: Vec<Vec<f64>>,
    /// ∂L/∂a_l for l = 0 … L (scratch of the backward pass).
    deltas: Vec<Vec<f64>>,
}

/// ∂L/∂W_l and ∂L/∂b_l for every layer, in the layers' storage order.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Gradients {
    pub weights: Vec<Vec<f64>>,
    pub biases: Vec<Vec<f64>>,
}

impl Gradients {
    /// Zeros shaped like `network`'s parameters.
    pub fn zeros(network: &Network) -> Gradients {
        Gradients {
            weights: network.layers.iter().map(|l| vec![0.0; l.weights.len()]).collect(),
            biases: network.layers.iter().map(|l| vec![0.0; l.biases.len()]).collect(),
        }
    }

    /// Sets every entry to 0 (before a new batch).
    pub fn clear(&mut self) {
        self.weights
            .iter_mut()
            .chain(self.biases.iter_mut())
            .for_each(|v| v.fill(0.0));
    }

    /// ‖∇‖₂ over all parameters.
    pub fn norm(&self) -> f64 {
        self.weights
            .iter()
            .chain(&self.biases)
            .flat_map(|v| v.iter())
            .map(|g| g * g)
            .sum::<f64>()
            .sqrt()
    }

    /// Multiplies every entry by `factor`.
    pub fn scale(&mut self, factor: f64) {
        self.weights
            .iter_mut()
            .chain(self.biases.iter_mut())
            .for_each(|v| v.iter_mut().for_each(|g| *g *= factor));
    }

    /// Rescales ∇ to norm `max_norm` if it is longer (gradient clipping by
    /// the global norm); returns the norm before clipping.
    pub fn clip_norm(&mut self, max_norm: f64) -> f64 {
        let norm = self.norm();
        if norm > max_norm && norm > 0.0 {
            self.scale(max_norm / norm);
        }
        norm
    }
}

/// A saved network: the format tag, the version and the layers.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
struct SavedNetwork {
    format: String,
    version: u32,
    layers: Vec<Dense>,
}

/// The magnitudes of one layer's weights, for drawing the network.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct LayerMagnitudes {
    pub inputs: usize,
    pub outputs: usize,
    pub activation: Activation,
    /// |W_ji| at `[j * inputs + i]` (one row per unit, as the weights).
    pub weights: Vec<f64>,
    /// |b_j|.
    pub biases: Vec<f64>,
    /// Mean and largest |W_ji|.
    pub mean_abs: f64,
    pub max_abs: f64,
}

impl Network {
    /// A network with layer sizes `sizes` = [n_0 (inputs), n_1, …, n_L
    /// (outputs)], `hidden` after every layer but the last, `output` after
    /// the last, weights by [`Init::for_activation`].
    pub fn new(sizes: &[usize], hidden: Activation, output: Activation, rng: &mut LabRng) -> Result<Network, NnError> {
        if sizes.len() < 2 {
            return Err(NnError::Shape(sizes.to_vec()));
        }
        if sizes.len() - 1 > MAX_LAYERS {
            return Err(NnError::Depth { got: sizes.len() - 1 });
        }
        if let Some(&size) = sizes.iter().find(|&&s| !(1..=MAX_WIDTH).contains(&s)) {
            return Err(NnError::Width { size });
        }
        let last = sizes.len() - 2;
        let layers = sizes
            .windows(2)
            .enumerate()
            .map(|(l, w)| {
                let f = if l == last { output } else { hidden };
                Dense::new(w[0], w[1], f, Init::for_activation(f), rng)
            })
            .collect();
        Ok(Network { layers })
    }

    /// n_0.
    pub fn inputs(&self) -> usize {
        self.layers.first().map_or(0, |l| l.inputs)
    }
    /// n_L.
    pub fn outputs(&self) -> usize {
        self.layers.last().map_or(0, |l| l.outputs)
    }
    /// [n_0, n_1, …, n_L].
    pub fn sizes(&self) -> Vec<usize> {
        let mut s = vec![self.inputs()];
        s.extend(self.layers.iter().map(|l| l.outputs));
        s
    }
    /// The number of weights and biases.
    pub fn parameter_count(&self) -> usize {
        self.layers.iter().map(|l| l.weights.len() + l.biases.len()).sum()
    }

    /// A trace sized for this network.
    pub fn trace(&self) -> Trace {
        let sizes = self.sizes();
        Trace {
            activations: sizes.iter().map(|&n| vec![0.0; n]).collect(),
            deltas: sizes.iter().map(|&n| vec![0.0; n]).collect(),
        }
    }

    /// a_L for input x, keeping a_0 … a_L in `trace` (made by
    /// [`Network::trace`]; `x.len()` must be n_0, which the callers here
    /// guarantee — [`Network::output`] checks it).
    #[inline]
    pub fn forward<'t>(&self, x: &[f64], trace: &'t mut Trace) -> &'t [f64] {
        trace.activations[0].copy_from_slice(x);
        for (l, layer) in self.layers.iter().enumerate() {
            let (before, after) = trace.activations.split_at_mut(l + 1);
            layer.forward_into(&before[l], &mut after[0]);
        }
        &trace.activations[self.layers.len()]
    }

    /// a_L for input x (allocates; checks the input's size).
    pub fn output(&self, x: &[f64]) -> Result<Vec<f64>, NnError> {
        if x.len() != self.inputs() {
            return Err(NnError::InputSize {
                got: x.len(),
                expected: self.inputs(),
            });
        }
        let mut trace = self.trace();
        Ok(self.forward(x, &mut trace).to_vec())
    }

    /// Backpropagates g = ∂L/∂a_L through the forward pass in `trace` and
    /// adds ∂L/∂W_l, ∂L/∂b_l to `grads`.
    pub fn backward(&self, trace: &mut Trace, output_gradient: &[f64], grads: &mut Gradients) {
        let last = self.layers.len();
        trace.deltas[last].copy_from_slice(output_gradient);
        for l in (0..last).rev() {
            let layer = &self.layers[l];
            let (below, above) = trace.deltas.split_at_mut(l + 1);
            // δ_l = ∂L/∂a_l ⊙ f'(z_l), in place.
            let delta = &mut above[0];
            let a = &trace.activations[l + 1];
            layer.activation.scale_by_derivative(delta, a);
            // ∂L/∂b_l = δ_l;  ∂L/∂W_j· += δ_j a_{l−1};  ∂L/∂a_{l−1} = Σ_j δ_j W_j·.
            let input = &trace.activations[l];
            let below = &mut below[l];
            if l > 0 {
                below.fill(0.0);
            }
            let rows = layer.weights.chunks_exact(layer.inputs);
            let g_rows = grads.weights[l].chunks_exact_mut(layer.inputs);
            for (((d, gb), g_row), w_row) in delta.iter().zip(grads.biases[l].iter_mut()).zip(g_rows).zip(rows) {
                if *d == 0.0 {
                    continue;
                }
                *gb += d;
                axpy(g_row, *d, input);
                if l > 0 {
                    axpy(below, *d, w_row);
                }
            }
        }
    }

    /// ∂L/∂x, the gradient with respect to the input, of the last backward
    /// pass through `trace` (for checks; a_0's δ is computed only when asked).
    pub fn input_gradient(&self, trace: &Trace) -> Vec<f64> {
        let layer = &self.layers[0];
        let mut gx = vec![0.0; layer.inputs];
        for (d, row) in trace.deltas[1].iter().zip(layer.weights.chunks_exact(layer.inputs)) {
            for (g, w) in gx.iter_mut().zip(row) {
                *g += d * w;
            }
        }
        gx
    }

    /// Copies `other`'s parameters into this network (the target network's
    /// sync); both must have the same shape.
    pub fn copy_from(&mut self, other: &Network) {
        for (mine, theirs) in self.layers.iter_mut().zip(&other.layers) {
            mine.weights.copy_from_slice(&theirs.weights);
            mine.biases.copy_from_slice(&theirs.biases);
        }
    }

    /// Each layer's |W| and |b|, for a picture of the network.
    pub fn magnitudes(&self) -> Vec<LayerMagnitudes> {
        self.layers
            .iter()
            .map(|l| {
                let weights: Vec<f64> = l.weights.iter().map(|w| w.abs()).collect();
                let n = weights.len().max(1) as f64;
                LayerMagnitudes {
                    inputs: l.inputs,
                    outputs: l.outputs,
                    activation: l.activation,
                    mean_abs: weights.iter().sum::<f64>() / n,
                    max_abs: weights.iter().copied().fold(0.0, f64::max),
                    weights,
                    biases: l.biases.iter().map(|b| b.abs()).collect(),
                }
            })
            .collect()
    }

    /// Checks the shape (consecutive sizes match) and that every parameter
    /// is finite.
    pub fn validate(&self) -> Result<(), NnError> {
        if self.layers.is_empty() {
            return Err(NnError::Shape(Vec::new()));
        }
        if self.layers.len() > MAX_LAYERS {
            return Err(NnError::Depth { got: self.layers.len() });
        }
        for (l, layer) in self.layers.iter().enumerate() {
            layer.validate(l)?;
            if l > 0 && layer.inputs != self.layers[l - 1].outputs {
                return Err(NnError::Layer {
                    layer: l,
                    what: format!(
                        "takes {} inputs but the layer before has {} outputs",
                        layer.inputs,
                        self.layers[l - 1].outputs
                    ),
                });
            }
        }
        Ok(())
    }

    /// The network in the saved format (see the module docs).
    pub fn to_json(&self) -> String {
        let saved = SavedNetwork {
            format: NETWORK_FORMAT.into(),
            version: NETWORK_FORMAT_VERSION,
            layers: self.layers.clone(),
        };
        // Serialising plain numbers and strings cannot fail (non-finite
        // numbers would be written as null, and a network never has them:
        // `validate` rejects them on reading and training keeps them finite).
        serde_json::to_string(&saved).unwrap_or_default()
    }

    /// Reads a network saved by [`Network::to_json`], checking it.
    pub fn from_json(text: &str) -> Result<Network, NnError> {
        let value: serde_json::Value = serde_json::from_str(text).map_err(|e| NnError::Json(e.to_string()))?;
        let format = value.get("format").and_then(|f| f.as_str()).unwrap_or("");
        if format != NETWORK_FORMAT {
            return Err(NnError::Format(format.into()));
        }
        let version = match value.get("version") {
            None => return Err(NnError::BadVersion(None)),
            Some(v) => v
                .as_u64()
                .and_then(|n| u32::try_from(n).ok())
                .ok_or_else(|| NnError::BadVersion(Some(crate::number::excerpt(&v.to_string(), 24))))?,
        };
        if version != NETWORK_FORMAT_VERSION {
            return Err(NnError::Version(version));
        }
        let saved: SavedNetwork = serde_json::from_value(value).map_err(|e| NnError::Json(e.to_string()))?;
        let network = Network { layers: saved.layers };
        network.validate()?;
        Ok(network)
    }
}

/// Σ_k a_k b_k, summed in four interleaved partial sums (a fixed order, so
/// the same bits everywhere, and one the compiler can keep in registers).
#[cfg(not(all(target_arch = "wasm32", target_feature = "simd128")))]
#[inline(always)]
pub fn dot(a: &[f64], b: &[f64]) -> f64 {
    let n = a.len().min(b.len());
    let (a, b) = (&a[..n], &b[..n]);
    let mut acc = [0.0; 4];
    let chunks = n / 4;
    for k in 0..chunks {
        for lane in 0..4 {
            acc[lane] += a[4 * k + lane] * b[4 * k + lane];
        }
    }
    let mut sum = (acc[0] + acc[1]) + (acc[2] + acc[3]);
    for k in 4 * chunks..n {
        sum += a[k] * b[k];
    }
    sum
}

/// [`dot`] on wasm32 with simd128: the four partial sums as two `f64x2`
/// (lanes 0, 1 and 2, 3), each lane rounding as the scalar sum does, so the
/// bits are the native ones (the page's opt-level "s" does not vectorise
/// the loop by itself; `tests/web_deep.rs` checks the bits, and `make
/// bench-wasm`'s fingerprints the whole network's).
#[cfg(all(target_arch = "wasm32", target_feature = "simd128"))]
#[inline(always)]
pub fn dot(a: &[f64], b: &[f64]) -> f64 {
    use crate::pairs::load;
    use core::arch::wasm32::*;
    let n = a.len().min(b.len());
    let (a, b) = (&a[..n], &b[..n]);
    let (mut lo, mut hi) = (f64x2_splat(0.0), f64x2_splat(0.0));
    let (ca, cb) = (a.chunks_exact(4), b.chunks_exact(4));
    let (ra, rb) = (ca.remainder(), cb.remainder());
    for (x, y) in ca.zip(cb) {
        lo = f64x2_add(lo, f64x2_mul(load(x, 0), load(y, 0)));
        hi = f64x2_add(hi, f64x2_mul(load(x, 2), load(y, 2)));
    }
    let mut sum = (f64x2_extract_lane::<0>(lo) + f64x2_extract_lane::<1>(lo))
        + (f64x2_extract_lane::<0>(hi) + f64x2_extract_lane::<1>(hi));
    for (x, y) in ra.iter().zip(rb) {
        sum += x * y;
    }
    sum
}

/// z_j = b_j + [`dot`](W_j·, x) for every row j of the row-major `weights`
/// (`inputs` to a row).
#[cfg(not(all(target_arch = "wasm32", target_feature = "simd128")))]
#[inline(always)]
pub fn affine_into(weights: &[f64], inputs: usize, biases: &[f64], x: &[f64], out: &mut [f64]) {
    for ((z, b), row) in out.iter_mut().zip(biases).zip(weights.chunks_exact(inputs.max(1))) {
        *z = b + dot(row, x);
    }
}

/// [`affine_into`] on wasm32 with simd128, two rows at a time: rows j and
/// j + 1 keep their four partial sums each in two `f64x2`, and at the end
/// two lane shuffles add each row's (0 + 1) and (2 + 3) side by side, so
/// both z's come out of one vector with [`dot`]'s bits (same sums, same
/// order). A layer of four inputs, the cart-pole network's first, would
/// otherwise pay a whole [`dot`] call's set-up for one iteration per row.
#[cfg(all(target_arch = "wasm32", target_feature = "simd128"))]
#[inline(always)]
pub fn affine_into(weights: &[f64], inputs: usize, biases: &[f64], x: &[f64], out: &mut [f64]) {
    use crate::pairs::{load, store};
    use core::arch::wasm32::*;
    let inputs = inputs.max(1);
    let x = &x[..inputs.min(x.len())];
    let n = x.len();
    let full = n / 4 * 4;
    let mut rows = weights.chunks_exact(2 * inputs);
    let mut zs = out.chunks_exact_mut(2);
    let mut bs = biases.chunks_exact(2);
    for ((two_rows, z2), b2) in (&mut rows).zip(&mut zs).zip(&mut bs) {
        let (wj, wk) = two_rows.split_at(inputs);
        let zero = f64x2_splat(0.0);
        let (mut lo_j, mut hi_j, mut lo_k, mut hi_k) = (zero, zero, zero, zero);
        let mut c = 0;
        while c < full {
            let (x01, x23) = (load(x, c), load(x, c + 2));
            lo_j = f64x2_add(lo_j, f64x2_mul(load(wj, c), x01));
            hi_j = f64x2_add(hi_j, f64x2_mul(load(wj, c + 2), x23));
            lo_k = f64x2_add(lo_k, f64x2_mul(load(wk, c), x01));
            hi_k = f64x2_add(hi_k, f64x2_mul(load(wk, c + 2), x23));
            c += 4;
        }
        // (acc₀ + acc₁) and (acc₂ + acc₃) of row j in lane 0, of row k in lane 1.
        let s01 = f64x2_add(i64x2_shuffle::<0, 2>(lo_j, lo_k), i64x2_shuffle::<1, 3>(lo_j, lo_k));
        let s23 = f64x2_add(i64x2_shuffle::<0, 2>(hi_j, hi_k), i64x2_shuffle::<1, 3>(hi_j, hi_k));
        let mut sum = f64x2_add(s01, s23);
        for k in full..n {
            sum = f64x2_add(sum, f64x2_mul(f64x2(wj[k], wk[k]), f64x2_splat(x[k])));
        }
        store(z2, 0, f64x2_add(load(b2, 0), sum));
    }
    // An odd last row.
    for ((z, b), row) in zs
        .into_remainder()
        .iter_mut()
        .zip(bs.remainder())
        .zip(rows.remainder().chunks_exact(inputs))
    {
        *z = b + dot(row, x);
    }
}

/// y_k += a x_k for every k (elementwise, so any grouping gives the same bits).
#[cfg(not(all(target_arch = "wasm32", target_feature = "simd128")))]
#[inline(always)]
pub fn axpy(y: &mut [f64], a: f64, x: &[f64]) {
    for (y, x) in y.iter_mut().zip(x) {
        *y += a * x;
    }
}

/// [`axpy`] on wasm32 with simd128, four elements (two pairs) at a time, then a pair and a single one.
#[cfg(all(target_arch = "wasm32", target_feature = "simd128"))]
#[inline(always)]
pub fn axpy(y: &mut [f64], a: f64, x: &[f64]) {
    use crate::pairs::{load, store};
    use core::arch::wasm32::*;
    let n = y.len().min(x.len());
    let (y, x) = (&mut y[..n], &x[..n]);
    let av = f64x2_splat(a);
    // Four elements (two pairs) an iteration: the page's opt-level "s"
    // does not unroll, and a 4-input layer's rows are one iteration each.
    let mut cy = y.chunks_exact_mut(4);
    let mut cx = x.chunks_exact(4);
    for (y4, x4) in (&mut cy).zip(&mut cx) {
        let lo = f64x2_add(load(y4, 0), f64x2_mul(av, load(x4, 0)));
        let hi = f64x2_add(load(y4, 2), f64x2_mul(av, load(x4, 2)));
        store(y4, 0, lo);
        store(y4, 2, hi);
    }
    let (ry, rx) = (cy.into_remainder(), cx.remainder());
    let pair = ry.len() / 2 * 2;
    if pair == 2 {
        store(ry, 0, f64x2_add(load(ry, 0), f64x2_mul(av, load(rx, 0))));
    }
    for (y, x) in ry[pair..].iter_mut().zip(&rx[pair..]) {
        *y += a * x;
    }
}

#[cfg(test)]
mod tests;
