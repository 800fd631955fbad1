//! Dynamic movement primitives (Ijspeert, Nakanishi, Hoffmann, Pastor &
//! Schaal 2013), one per hand axis, and the kinesthetic teach-in that fits
//! them to a demonstration.
//!
//! A **phase** x runs from 1 towards 0 and replaces time, so the primitive
//! can be slowed down or sped up by its duration τ alone:
//!
//! ```text
//! x(t) = exp(−α_x t / τ)                                   (canonical system τ ẋ = −α_x x)
//! τ² ÿ = α_z (β_z (g − y) − τ ẏ) + f(x)                    (transformation system, per axis)
//! f(x) = Σ_i ψ_i(x) w_i (x / c_i) / Σ_i ψ_i(x),   ψ_i(x) = exp(−h_i (x − c_i)²)
//! ```
//!
//! with α_x = ln 100 (x(τ) = 0.01), α_z = 25 and β_z = α_z / 4 (critically
//! damped: without f, y goes to the goal g without overshoot). The K basis
//! centres c_i = exp(−α_x i / (K − 1)) sit at the evenly spaced times
//! t_i = i τ / (K − 1), and each width is set so that neighbours cross at half
//! height, h_i = ln 2 / (c_{i+1} − c_i)² (the last one takes its left
//! neighbour's spacing). Because f fades with x, every primitive ends at its
//! goal, whatever its weights: the weights shape the way, the goal fixes the
//! end. Ijspeert et al. scale f by (g − y_0); a ball-in-a-cup swing starts and
//! ends at the same place (g = y_0), which would switch f off, so f is not
//! scaled here. Ijspeert et al. fade f with the factor x; here each
//! basis function's term fades with x / c_i instead, which is 1 at its own
//! centre: so every weight w_i is the forcing f (m) while its basis function
//! is active, early or late (with x alone the last weight, at c = 0.01, would
//! have to be 100 times the first to push as hard, and no single exploration
//! scale σ would suit both). f still goes to 0 with x, so the primitive still
//! ends at its goal.
//!
//! The policy parameters θ are the weights of both axes, θ = (w_x,1 … w_x,K,
//! w_y,1 … w_y,K), and optionally the goal (g_x, g_y) at the end
//! ([`PrimitiveShape::learn_goal`]). f has the units of a length (m): f / τ²
//! is the acceleration the weights add, ÿ in m/s².
//!
//! **Integration.** The hand follows the primitive with the simulation's step
//! τ_s: ÿ_k from the state at t_k, clipped to ±a_max (the arm's limit), and
//! y_{k+1} = y_k + τ_s ẏ_k + ½ τ_s² ÿ_k, ẏ_{k+1} = ẏ_k + τ_s ÿ_k (the same
//! constant-acceleration step as the physics). The basis values depend on the
//! time only, so [`PrimitiveBasis`] computes the features
//! φ_i(t_k) = (x_k / c_i) ψ_i(x_k) / Σ_j ψ_j(x_k) once per rollout length, and a
//! rollout costs K multiply-adds per axis and step.
//!
//! **Kinesthetic teach-in** ([`teach_in`]): the demonstration (hand positions
//! at increasing times, e.g. sampled from a mouse drag) fixes the start y_0
//! (its first point), the duration τ (its length) and the goal g (its last
//! point); the weights are then the least-squares fit of the primitive's
//! *positions* to the demonstration's: without clipping the discrete
//! transformation system is linear, so y_k = y_k^(0) + Σ_i w_i Y_{k,i} (Y_{·,i}
//! the response to a unit weight i), and
//!
//! ```text
//! w = argmin_w Σ_k (y_k^(0) + Σ_i w_i Y_{k,i} − y_demo(t_k))² + λ |w|²
//! ```
//!
//! over the steps t_k ≤ τ (y_demo linearly interpolated), with a small ridge λ.
//! Fitting positions, not the forcing term computed from numerically
//! differentiated accelerations, is what keeps a jittery mouse trace usable.

use super::maths::{exp, least_squares, Vec2};
use super::physics::{CupParams, MAX_ROLLOUT_STEPS};
use serde::{Deserialize, Serialize};
use thiserror::Error;

/// α_x = ln 100: the phase has fallen to 1 % at t = τ.
pub const ALPHA_X: f64 = std::f64::consts::LN_10 * 2.0;
/// α_z of the transformation system (Ijspeert et al. 2013).
pub const ALPHA_Z: f64 = 25.0;
/// β_z = α_z / 4: critically damped.
pub const BETA_Z: f64 = ALPHA_Z / 4.0;
/// K, basis functions per axis, by default.
pub const BASIS_COUNT: usize = 10;
/// The fewest and most basis functions per axis.
pub const MIN_BASIS: usize = 2;
pub const MAX_BASIS: usize = 50;
/// τ's range (s).
pub const MIN_DURATION: f64 = 0.1;
pub const MAX_DURATION: f64 = 10.0;
/// The largest |w| or |g| accepted (m): far beyond any swing.
pub const MAX_PARAMETER: f64 = 1e6;
/// λ of the teach-in's ridge, relative to the mean squared response
/// (keeps weights that the demonstration does not determine near 0).
pub const TEACH_IN_RIDGE: f64 = 1e-6;
/// The teach-in fits every this many simulation steps (10 ms at τ_s = 1 ms).
pub const TEACH_IN_STRIDE: usize = 10;
/// The most demonstration samples accepted.
pub const MAX_DEMONSTRATION_SAMPLES: usize = 1_000_000;

/// What a primitive is apart from its parameters θ: where it starts, how long
/// it takes, how many basis functions each axis has, and whether the goal is
/// part of θ.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PrimitiveShape {
    /// τ (s), in [0.1, 10].
    pub duration: f64,
    /// K per axis, in [2, 50].
    pub basis_count: usize,
    /// y_0, the hand's start (m); the hand starts at rest.
    pub start: Vec2,
    /// θ ends with (g_x, g_y) when true.
    #[serde(default)]
    pub learn_goal: bool,
}

/// Why a primitive or a demonstration was rejected (words: `error-primitive-*`
/// in `static/i18n/*/errors.ftl`).
#[derive(Debug, Error, Clone, PartialEq)]
pub enum PrimitiveError {
    /// τ (s) outside [0.1, 10].
    Duration(f64),
    /// K outside [2, 50].
    BasisCount(usize),
    Start {
        x: f64,
        y: f64,
    },
    /// `goal` when θ ends with the goal.
    ThetaLength {
        expected: usize,
        basis: usize,
        goal: bool,
        got: usize,
    },
    ThetaValue {
        index: usize,
        value: f64,
    },
    LengthMismatch {
        times: usize,
        positions: usize,
    },
    TooFewSamples(usize),
    TooManySamples(usize),
    NotFinite {
        index: usize,
    },
    TimesNotIncreasing {
        index: usize,
        time: f64,
        previous: f64,
    },
    /// The demonstration's length τ (s) outside [0.1, 10].
    DemonstrationLength(f64),
    /// The teach-in of a demonstration of τ = `duration` s at a time step
    /// of `time_step` s would take more than `max` steps.
    TooManySteps {
        duration: f64,
        time_step: f64,
        max: usize,
    },
    Singular,
}

impl crate::i18n::Localize for PrimitiveError {
    fn text(&self) -> crate::i18n::Text {
        use crate::i18n::Text;
        match self {
            PrimitiveError::Duration(v) => Text::new("error-primitive-duration").val("value", *v),
            PrimitiveError::BasisCount(k) => Text::new("error-primitive-basis-count").arg("value", *k),
            PrimitiveError::Start { x, y } => Text::new("error-primitive-start").val("x", *x).val("y", *y),
            PrimitiveError::ThetaLength {
                expected,
                basis,
                goal,
                got,
            } => Text::new("error-primitive-theta-length")
                .arg("expected", *expected)
                .arg("basis", *basis)
                .arg(
                    "goal",
                    if *goal {
                        Text::new("error-primitive-goal-part")
                    } else {
                        Text::empty()
                    },
                )
                .arg("got", *got),
            PrimitiveError::ThetaValue { index, value } => Text::new("error-primitive-theta-value")
                .arg("index", *index)
                .val("value", *value),
            PrimitiveError::LengthMismatch { times, positions } => Text::new("error-primitive-length-mismatch")
                .arg("times", *times)
                .arg("positions", *positions),
            PrimitiveError::TooFewSamples(n) => Text::new("error-primitive-too-few").arg("got", *n),
            PrimitiveError::TooManySamples(n) => Text::new("error-primitive-too-many")
                .arg("got", *n)
                .arg("max", MAX_DEMONSTRATION_SAMPLES),
            PrimitiveError::NotFinite { index } => Text::new("error-primitive-not-finite").arg("index", *index),
            PrimitiveError::TimesNotIncreasing { index, time, previous } => Text::new("error-primitive-times")
                .arg("index", *index)
                .val("time", *time)
                .val("previous", *previous),
            PrimitiveError::DemonstrationLength(v) => {
                Text::new("error-primitive-demonstration-length").num("value", *v, 2)
            }
            PrimitiveError::TooManySteps {
                duration,
                time_step,
                max,
            } => Text::new("error-primitive-too-many-steps")
                .val("duration", *duration)
                .val("step", *time_step)
                .arg("max", *max),
            PrimitiveError::Singular => Text::new("error-primitive-singular"),
        }
    }
}

crate::english_display!(PrimitiveError);

impl PrimitiveShape {
    pub fn validate(&self) -> Result<(), PrimitiveError> {
        if !(self.duration.is_finite() && (MIN_DURATION..=MAX_DURATION).contains(&self.duration)) {
            return Err(PrimitiveError::Duration(self.duration));
        }
        if !(MIN_BASIS..=MAX_BASIS).contains(&self.basis_count) {
            return Err(PrimitiveError::BasisCount(self.basis_count));
        }
        let (x, y) = (self.start.x, self.start.y);
        if !(x.is_finite() && y.is_finite() && x.abs() <= 1000.0 && y.abs() <= 1000.0) {
            return Err(PrimitiveError::Start { x, y });
        }
        Ok(())
    }

    /// The length of θ: 2K, plus 2 with the goal.
    pub fn theta_len(&self) -> usize {
        2 * self.basis_count + if self.learn_goal { 2 } else { 0 }
    }

    /// Checks θ's length and values.
    pub fn check_theta(&self, theta: &[f64]) -> Result<(), PrimitiveError> {
        if theta.len() != self.theta_len() {
            return Err(PrimitiveError::ThetaLength {
                expected: self.theta_len(),
                basis: self.basis_count,
                goal: self.learn_goal,
                got: theta.len(),
            });
        }
        for (index, &value) in theta.iter().enumerate() {
            if !(value.is_finite() && value.abs() <= MAX_PARAMETER) {
                return Err(PrimitiveError::ThetaValue { index, value });
            }
        }
        Ok(())
    }

    /// The centres c_i and widths h_i of the basis functions (in phase).
    pub fn centres_and_widths(&self) -> (Vec<f64>, Vec<f64>) {
        let k = self.basis_count;
        let c: Vec<f64> = (0..k).map(|i| exp(-ALPHA_X * i as f64 / (k - 1) as f64)).collect();
        let h = (0..k)
            .map(|i| {
                let gap = if i + 1 < k { c[i] - c[i + 1] } else { c[i - 1] - c[i] };
                std::f64::consts::LN_2 / (gap * gap)
            })
            .collect();
        (c, h)
    }
}

/// A motor primitive's parameters in named form: the weights of each axis and
/// the goal. θ is their flat form ([`MotorPrimitive::theta`]).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MotorPrimitive {
    pub shape: PrimitiveShape,
    /// w_x,1 … w_x,K (m).
    pub weights_x: Vec<f64>,
    /// w_y,1 … w_y,K (m).
    pub weights_y: Vec<f64>,
    /// g (m).
    pub goal: Vec2,
}

impl MotorPrimitive {
    /// The primitive of `shape` with θ (the goal, if not in θ, is `goal`).
    pub fn from_theta(shape: PrimitiveShape, theta: &[f64], goal: Vec2) -> Result<MotorPrimitive, PrimitiveError> {
        shape.validate()?;
        shape.check_theta(theta)?;
        let k = shape.basis_count;
        let goal = if shape.learn_goal {
            Vec2::new(theta[2 * k], theta[2 * k + 1])
        } else {
            goal
        };
        Ok(MotorPrimitive {
            shape,
            weights_x: theta[..k].to_vec(),
            weights_y: theta[k..2 * k].to_vec(),
            goal,
        })
    }

    /// θ = (w_x, w_y[, g_x, g_y]).
    pub fn theta(&self) -> Vec<f64> {
        let mut t = self.weights_x.clone();
        t.extend_from_slice(&self.weights_y);
        if self.shape.learn_goal {
            t.push(self.goal.x);
            t.push(self.goal.y);
        }
        t
    }

    /// Checks the shape, the weights' lengths and values and the goal.
    pub fn validate(&self) -> Result<(), PrimitiveError> {
        self.shape.validate()?;
        let k = self.shape.basis_count;
        let mut all = self.weights_x.clone();
        all.extend_from_slice(&self.weights_y);
        if self.weights_x.len() != k || self.weights_y.len() != k {
            return Err(PrimitiveError::ThetaLength {
                expected: 2 * k,
                basis: k,
                goal: false,
                got: all.len(),
            });
        }
        all.push(self.goal.x);
        all.push(self.goal.y);
        for (index, &value) in all.iter().enumerate() {
            if !(value.is_finite() && value.abs() <= MAX_PARAMETER) {
                return Err(PrimitiveError::ThetaValue { index, value });
            }
        }
        Ok(())
    }
}

/// The features φ_i(t_k) of a primitive shape at every simulation step, and
/// the phase: what does not depend on θ, computed once.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct PrimitiveBasis {
    pub shape: PrimitiveShape,
    /// τ_s (s).
    pub time_step: f64,
    /// Steps covered (the rollout's).
    pub steps: usize,
    /// x(t_k), k = 0 … steps − 1.
    pub phase: Vec<f64>,
    /// φ_i(t_k) = (x / c_i) ψ_i / Σ_j ψ_j, row-major: entry k · K + i.
    pub features: Vec<f64>,
}

impl PrimitiveBasis {
    /// The basis of `shape` for `steps` steps of `time_step`.
    pub fn new(shape: PrimitiveShape, time_step: f64, steps: usize) -> Result<PrimitiveBasis, PrimitiveError> {
        shape.validate()?;
        let k = shape.basis_count;
        let (c, h) = shape.centres_and_widths();
        let mut phase = Vec::with_capacity(steps);
        let mut features = Vec::with_capacity(steps * k);
        let mut psi = vec![0.0; k];
        for step in 0..steps {
            let t = step as f64 * time_step;
            let x = exp(-ALPHA_X * t / shape.duration);
            phase.push(x);
            let mut sum = 0.0;
            for i in 0..k {
                let d = x - c[i];
                psi[i] = exp(-h[i] * d * d);
                sum += psi[i];
            }
            // Far past τ every ψ underflows together; x ≈ 0 there anyway.
            let scale = if sum > 1e-300 { x / sum } else { 0.0 };
            features.extend(psi.iter().zip(&c).map(|(p, c)| p * scale / c));
        }
        Ok(PrimitiveBasis {
            shape,
            time_step,
            steps,
            phase,
            features,
        })
    }

    /// The basis for a rollout with `params` (its τ_s and number of steps).
    pub fn for_rollout(shape: PrimitiveShape, params: &CupParams) -> Result<PrimitiveBasis, PrimitiveError> {
        PrimitiveBasis::new(shape, params.time_step, params.steps())
    }

    /// φ_·(t_k): the K features at step k.
    #[inline]
    pub fn features_at(&self, k: usize) -> &[f64] {
        let n = self.shape.basis_count;
        &self.features[k * n..(k + 1) * n]
    }

    /// The basis functions over time for drawing: `curves[i][k]` = the
    /// feature φ_i(t_k) = (x / c_i) ψ_i / Σ_j ψ_j, the share of w_i in f at t_k
    /// (f = Σ_i φ_i w_i), and the times t_k, every `stride` steps.
    pub fn curves(&self, stride: usize) -> BasisCurves {
        let stride = stride.max(1);
        let n = self.shape.basis_count;
        let ks: Vec<usize> = (0..self.steps).step_by(stride).collect();
        let times = ks.iter().map(|&k| k as f64 * self.time_step).collect();
        let curves = (0..n)
            .map(|i| ks.iter().map(|&k| self.features[k * n + i]).collect())
            .collect();
        BasisCurves {
            times,
            phase: ks.iter().map(|&k| self.phase[k]).collect(),
            curves,
        }
    }

    /// The desired acceleration of one axis at step k (before clipping):
    /// (α_z (β_z (g − y) − τ ẏ) + f) / τ².
    #[inline]
    pub fn acceleration(&self, k: usize, weights: &[f64], goal: f64, y: f64, y_dot: f64) -> f64 {
        let tau = self.shape.duration;
        let f: f64 = if k < self.steps {
            self.features_at(k).iter().zip(weights).map(|(p, w)| p * w).sum()
        } else {
            0.0
        };
        (ALPHA_Z * (BETA_Z * (goal - y) - tau * y_dot) + f) / (tau * tau)
    }

    /// The hand's desired acceleration at step k for `primitive` in state
    /// (`hand`, `hand_velocity`), clipped by `params`.
    #[inline]
    pub fn hand_acceleration(
        &self,
        params: &CupParams,
        primitive: &MotorPrimitive,
        k: usize,
        hand: Vec2,
        hand_velocity: Vec2,
    ) -> Vec2 {
        params.clip_acceleration(Vec2::new(
            self.acceleration(k, &primitive.weights_x, primitive.goal.x, hand.x, hand_velocity.x),
            self.acceleration(k, &primitive.weights_y, primitive.goal.y, hand.y, hand_velocity.y),
        ))
    }

    /// The hand trajectory `primitive` produces under `params` (clipped, as
    /// in a rollout): positions at t_k, k = 0 … steps, every `stride` steps.
    pub fn hand_trajectory(&self, params: &CupParams, primitive: &MotorPrimitive, stride: usize) -> HandTrajectory {
        let stride = stride.max(1);
        let dt = self.time_step;
        let (mut y, mut v) = (self.shape.start, Vec2::ZERO);
        let mut out = HandTrajectory::default();
        for k in 0..=self.steps {
            if k % stride == 0 || k == self.steps {
                out.times.push(k as f64 * dt);
                out.positions.push(y);
                out.velocities.push(v);
            }
            if k == self.steps {
                break;
            }
            let a = self.hand_acceleration(params, primitive, k, y, v);
            y = y + v.scale(dt) + a.scale(0.5 * dt * dt);
            v = v + a.scale(dt);
        }
        out
    }

    /// One axis of the unclipped primitive from y_0 = `start` with `weights`
    /// and `goal`, positions at every step 0 … steps.
    fn unclipped_axis(&self, start: f64, weights: &[f64], goal: f64) -> Vec<f64> {
        let dt = self.time_step;
        let (mut y, mut v) = (start, 0.0);
        let mut out = Vec::with_capacity(self.steps + 1);
        for k in 0..=self.steps {
            out.push(y);
            if k == self.steps {
                break;
            }
            let a = self.acceleration(k, weights, goal, y, v);
            y += v * dt + 0.5 * a * dt * dt;
            v += a * dt;
        }
        out
    }
}

/// What [`PrimitiveBasis::curves`] returns.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct BasisCurves {
    pub times: Vec<f64>,
    /// x(t).
    pub phase: Vec<f64>,
    /// One curve per basis function, φ_i at each time.
    pub curves: Vec<Vec<f64>>,
}

/// The hand's path.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct HandTrajectory {
    pub times: Vec<f64>,
    pub positions: Vec<Vec2>,
    pub velocities: Vec<Vec2>,
}

/// A demonstration: hand positions at increasing times (s, m). The times need
/// not be evenly spaced (a mouse reports when it moves); they are shifted so
/// the first is 0.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Demonstration {
    pub times: Vec<f64>,
    pub positions: Vec<Vec2>,
}

impl Demonstration {
    pub fn new(times: Vec<f64>, positions: Vec<Vec2>) -> Demonstration {
        Demonstration { times, positions }
    }

    /// Checks the samples: at least 2, finite, strictly increasing times,
    /// a length τ in [0.1, 10] s.
    pub fn validate(&self) -> Result<(), PrimitiveError> {
        if self.times.len() != self.positions.len() {
            return Err(PrimitiveError::LengthMismatch {
                times: self.times.len(),
                positions: self.positions.len(),
            });
        }
        let n = self.times.len();
        if n < 2 {
            return Err(PrimitiveError::TooFewSamples(n));
        }
        if n > MAX_DEMONSTRATION_SAMPLES {
            return Err(PrimitiveError::TooManySamples(n));
        }
        for index in 0..n {
            if !(self.times[index].is_finite() && self.positions[index].is_finite()) {
                return Err(PrimitiveError::NotFinite { index });
            }
            if index > 0 && self.times[index] <= self.times[index - 1] {
                return Err(PrimitiveError::TimesNotIncreasing {
                    index,
                    time: self.times[index],
                    previous: self.times[index - 1],
                });
            }
        }
        let length = self.times[n - 1] - self.times[0];
        if !(MIN_DURATION..=MAX_DURATION).contains(&length) {
            return Err(PrimitiveError::DemonstrationLength(length));
        }
        Ok(())
    }

    /// τ, the demonstration's length (s).
    pub fn duration(&self) -> f64 {
        self.times[self.times.len() - 1] - self.times[0]
    }

    /// The position at time t (from the first sample), linearly interpolated
    /// and held at the ends.
    pub fn position_at(&self, t: f64) -> Vec2 {
        let t = t + self.times[0];
        let n = self.times.len();
        if t <= self.times[0] {
            return self.positions[0];
        }
        if t >= self.times[n - 1] {
            return self.positions[n - 1];
        }
        // The first sample after t.
        let j = self.times.partition_point(|&s| s <= t);
        let (t0, t1) = (self.times[j - 1], self.times[j]);
        let (p0, p1) = (self.positions[j - 1], self.positions[j]);
        let u = (t - t0) / (t1 - t0);
        p0 + (p1 - p0).scale(u)
    }
}

/// Kinesthetic teach-in: the primitive with K = `basis_count` basis
/// functions per axis whose path best matches `demo` in the least-squares
/// sense (see the module docs), with the start, duration and goal of the
/// demonstration. `time_step` is the simulation's τ_s.
pub fn teach_in(
    demo: &Demonstration,
    basis_count: usize,
    learn_goal: bool,
    time_step: f64,
) -> Result<MotorPrimitive, PrimitiveError> {
    demo.validate()?;
    let shape = PrimitiveShape {
        duration: demo.duration(),
        basis_count,
        start: demo.positions[0],
        learn_goal,
    };
    shape.validate()?;
    if !(time_step.is_finite() && time_step > 0.0 && time_step <= shape.duration / 10.0) {
        return Err(PrimitiveError::Duration(shape.duration));
    }
    // The rollout's own bound: a tiny τ_s (valid for a short T) would make
    // the basis over τ billions of steps long.
    let steps = (shape.duration / time_step).round();
    if steps > MAX_ROLLOUT_STEPS as f64 {
        return Err(PrimitiveError::TooManySteps {
            duration: shape.duration,
            time_step,
            max: MAX_ROLLOUT_STEPS,
        });
    }
    let steps = steps as usize;
    let basis = PrimitiveBasis::new(shape, time_step, steps)?;
    let goal = demo.positions[demo.positions.len() - 1];
    let k = basis_count;
    // Unit responses Y_{·,i} (zero start, zero goal) — the same for both axes.
    let responses: Vec<Vec<f64>> = (0..k)
        .map(|i| {
            let mut w = vec![0.0; k];
            w[i] = 1.0;
            basis.unclipped_axis(0.0, &w, 0.0)
        })
        .collect();
    let fit_steps: Vec<usize> = (0..=steps).step_by(TEACH_IN_STRIDE).chain([steps]).collect();
    let rows: Vec<Vec<f64>> = fit_steps
        .iter()
        .map(|&s| responses.iter().map(|r| r[s]).collect())
        .collect();
    let mean_square = rows.iter().flatten().map(|v| v * v).sum::<f64>() / rows.len() as f64;
    let ridge = TEACH_IN_RIDGE * mean_square.max(1e-300);
    let mut weights = [Vec::new(), Vec::new()];
    for (axis, out) in weights.iter_mut().enumerate() {
        let pick = |p: Vec2| if axis == 0 { p.x } else { p.y };
        let free = basis.unclipped_axis(pick(shape.start), &vec![0.0; k], pick(goal));
        let target: Vec<f64> = fit_steps
            .iter()
            .map(|&s| pick(demo.position_at(s as f64 * time_step)) - free[s])
            .collect();
        *out = least_squares(&rows, &target, ridge).ok_or(PrimitiveError::Singular)?;
    }
    let [weights_x, weights_y] = weights;
    Ok(MotorPrimitive {
        shape,
        weights_x,
        weights_y,
        goal,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn shape(k: usize) -> PrimitiveShape {
        PrimitiveShape {
            duration: 1.0,
            basis_count: k,
            start: Vec2::new(0.1, -0.2),
            learn_goal: true,
        }
    }

    #[test]
    fn a_teach_in_at_a_time_step_too_small_for_the_demonstration_is_refused_not_attempted() {
        let demo = crate::ball_in_cup::fields::built_in_demonstration();
        for time_step in [5e-324, 1e-9] {
            let e = teach_in(&demo, BASIS_COUNT, false, time_step).unwrap_err();
            assert!(
                matches!(
                    e,
                    PrimitiveError::TooManySteps {
                        max: MAX_ROLLOUT_STEPS,
                        ..
                    }
                ),
                "{e:?}"
            );
            assert!(e.to_string().contains("more than 200000 steps"), "{e}");
        }
        assert!(teach_in(&demo, BASIS_COUNT, false, 1e-4).is_ok());
    }

    #[test]
    fn centres_are_evenly_spaced_in_time_and_neighbours_cross_at_half_height() {
        let s = shape(5);
        let (c, h) = s.centres_and_widths();
        assert!((c[0] - 1.0).abs() < 1e-15 && (c[4] - 0.01).abs() < 1e-12);
        for i in 0..4 {
            let psi = (-h[i] * (c[i + 1] - c[i]).powi(2)).exp();
            assert!((psi - 0.5).abs() < 1e-12);
        }
    }

    #[test]
    fn theta_round_trips_and_is_checked() {
        let s = shape(3);
        let theta = vec![1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 0.5, -0.5];
        let p = MotorPrimitive::from_theta(s, &theta, Vec2::ZERO).unwrap();
        assert_eq!(p.goal, Vec2::new(0.5, -0.5));
        assert_eq!(p.theta(), theta);
        assert!(matches!(
            MotorPrimitive::from_theta(s, &theta[..7], Vec2::ZERO),
            Err(PrimitiveError::ThetaLength {
                expected: 8,
                got: 7,
                ..
            })
        ));
        let mut bad = theta.clone();
        bad[2] = f64::NAN;
        assert!(matches!(
            MotorPrimitive::from_theta(s, &bad, Vec2::ZERO),
            Err(PrimitiveError::ThetaValue { index: 2, .. })
        ));
    }

    #[test]
    fn zero_weights_go_straight_to_the_goal() {
        let params = CupParams::default();
        let s = shape(10);
        let basis = PrimitiveBasis::new(s, 0.001, 3000).unwrap();
        let p = MotorPrimitive::from_theta(s, &[vec![0.0; 20], vec![0.3, 0.1]].concat(), Vec2::ZERO).unwrap();
        let path = basis.hand_trajectory(&params, &p, 1);
        let end = *path.positions.last().unwrap();
        assert!((end.x - 0.3).abs() < 1e-4 && (end.y - 0.1).abs() < 1e-4, "{end:?}");
    }
}
