//! The cart-pole ("pole-cart", inverted pendulum) and four ways of learning to
//! balance it.
//!
//! - [`physics`]: the Barto, Sutton & Anderson (1983) equations as Gymnasium's
//!   `CartPole-v1` integrates them, with every parameter editable.
//! - [`boxes`]: the 162 BOXES of Barto et al. and tabular Q-learning over them.
//! - [`reinforce`]: REINFORCE, θ ← θ + α Σ_t ∇_θ log π_θ(a_t|s_t) (G_t − b_t),
//!   with a linear-softmax policy.
//! - [`finite_difference`]: policy search, ∇_θ J ≈ (ΔΘᵀΔΘ)⁻¹ ΔΘᵀ ΔĴ and
//!   θ ← θ + α ∇_θ J, for a linear deterministic policy.
//! - [`imitation`]: behaviour cloning of recorded (s, a) pairs by logistic
//!   regression.
//!
//! Every learner implements [`Learner`], so a UI can train in chunks
//! ([`Learner::train_episodes`]), ask for the current greedy policy
//! ([`Learner::greedy_action`]) and measure it ([`Learner::evaluate`]);
//! [`AnyLearner`] holds any of them. All randomness comes from the RNG passed
//! in, and the learners draw from it in the same order whatever the chunking,
//! so `train_episodes(10)` twice equals `train_episodes(20)` once and a run is
//! reproduced by its seed. The learners draw only through [`crate::rng`]'s
//! `unit`/`below` (each reads one `next_u64`), and the CLI, the examples, the
//! tests and the web page all seed [`crate::rng::LabRng`], so one seed is one
//! run on wasm32 and natively alike. (`rand::rngs::SmallRng` would not do: it
//! is a different generator on 32- and 64-bit targets.)
//!
//! Nothing here reads a clock: the module runs unchanged on wasm32.

pub mod boxes;
pub mod fields;
pub mod finite_difference;
pub mod imitation;
pub mod keys;
pub mod lab;
pub mod physics;
pub mod reinforce;
pub mod training;
pub mod trig;

pub use boxes::{BoxesConfig, BoxesLearner};
pub use finite_difference::{FiniteDifference, FiniteDifferenceConfig};
pub use imitation::{BehaviourCloning, ClonedPolicy, CloningConfig, ImitationError};
pub use physics::{run_episode, Action, CartPole, Integrator, Params, ParamsError, RewardMode, State, Transition};
pub use reinforce::{Reinforce, ReinforceConfig};

use crate::rng::unit;
use rand::RngCore;
use serde::{Deserialize, Serialize};
use thiserror::Error;

/// The evaluation generator of a run with seed S is seeded with
/// S ^ EVALUATION_SEED_SALT (the training one with S), so evaluating never
/// changes the training run; the CLI and the examples use this.
pub const EVALUATION_SEED_SALT: u64 = 0x5eed_e7a1;

/// Why a learner could not be built.
#[derive(Debug, Error, Clone, PartialEq)]
pub enum LearnerError {
    Params(#[from] ParamsError),
    Config { name: &'static str, value: f64 },
}

impl crate::i18n::Localize for LearnerError {
    fn text(&self) -> crate::i18n::Text {
        use crate::i18n::Text;
        match self {
            LearnerError::Params(e) => Text::new("error-cartpole-params").arg("error", e.text()),
            LearnerError::Config { name, value } => Text::new("error-cartpole-config")
                .arg("name", *name)
                .val("value", *value),
        }
    }
}

crate::english_display!(LearnerError);

/// The greedy policy's lengths on evaluation episodes from random starts.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Evaluation {
    pub episodes: usize,
    pub lengths: Vec<usize>,
    /// 0 when there were no episodes.
    pub mean_length: f64,
    /// 0 when there were no episodes.
    pub min_length: usize,
    pub max_length: usize,
    /// Episodes that reached the step limit.
    pub successes: usize,
}

impl Evaluation {
    pub fn new(lengths: Vec<usize>, max_steps: usize) -> Evaluation {
        let n = lengths.len();
        let sum: usize = lengths.iter().sum();
        Evaluation {
            episodes: n,
            mean_length: if n == 0 { 0.0 } else { sum as f64 / n as f64 },
            min_length: lengths.iter().copied().min().unwrap_or(0),
            max_length: lengths.iter().copied().max().unwrap_or(0),
            successes: lengths.iter().filter(|&&l| l >= max_steps).count(),
            lengths,
        }
    }

    /// Every episode reached the step limit (and there was at least one).
    pub fn all_succeeded(&self) -> bool {
        self.episodes > 0 && self.successes == self.episodes
    }
}

/// What a UI needs of a cart-pole learner.
pub trait Learner {
    /// A short identifier: `boxes`, `reinforce`, `finite-difference`, `imitation`.
    fn name(&self) -> &'static str;
    /// The (validated) environment the learner trains on.
    fn params(&self) -> &Params;
    /// Training episodes run so far.
    fn episodes_trained(&self) -> usize;
    /// Runs `n` more training episodes and returns their lengths (steps).
    fn train_episodes(&mut self, n: usize, rng: &mut dyn RngCore) -> Vec<usize>;
    /// The current policy without exploration.
    fn greedy_action(&self, state: &State) -> Action;

    /// Runs the greedy policy for `episodes` episodes from random starts. Use
    /// an RNG of its own so evaluating does not change the training run.
    fn evaluate(&self, episodes: usize, rng: &mut dyn RngCore) -> Evaluation {
        let p = *self.params();
        let lengths = (0..episodes)
            .map(|_| {
                let start = p.sample_start(rng);
                run_episode(&p, start, |s| self.greedy_action(s))
            })
            .collect();
        Evaluation::new(lengths, p.max_steps)
    }
}

/// A linear deterministic policy: push right iff w · (x, ẋ, θ, θ̇, 1) > 0.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct LinearPolicy {
    pub weights: [f64; 5],
}

impl LinearPolicy {
    pub fn new(weights: [f64; 5]) -> LinearPolicy {
        LinearPolicy { weights }
    }
    /// w · φ(s).
    pub fn score(&self, s: &State) -> f64 {
        dot(&self.weights, &s.features())
    }
    pub fn action(&self, s: &State) -> Action {
        if self.score(s) > 0.0 {
            Action::Right
        } else {
            Action::Left
        }
    }
}

pub(crate) fn dot(a: &[f64; 5], b: &[f64; 5]) -> f64 {
    a.iter().zip(b).map(|(x, y)| x * y).sum()
}

/// Solves the 5 × 5 system A x = b by Gaussian elimination with partial
/// pivoting; `None` when A is (numerically) singular or the result not finite.
#[allow(clippy::needless_range_loop)] // the textbook index form reads best here
pub(crate) fn solve(mut a: [[f64; 5]; 5], mut b: [f64; 5]) -> Option<[f64; 5]> {
    const N: usize = 5;
    let scale = a.iter().flatten().map(|v| v.abs()).fold(0.0, f64::max);
    if !(scale > 0.0 && scale.is_finite()) {
        return None;
    }
    for col in 0..N {
        let pivot = (col..N).max_by(|&x, &y| a[x][col].abs().total_cmp(&a[y][col].abs()))?;
        if a[pivot][col].abs() <= 1e-12 * scale {
            return None;
        }
        a.swap(col, pivot);
        b.swap(col, pivot);
        for row in col + 1..N {
            let f = a[row][col] / a[col][col];
            for k in col..N {
                a[row][k] -= f * a[col][k];
            }
            b[row] -= f * b[col];
        }
    }
    let mut x = [0.0; N];
    for i in (0..N).rev() {
        let s: f64 = (i + 1..N).map(|k| a[i][k] * x[k]).sum();
        x[i] = (b[i] - s) / a[i][i];
    }
    x.iter().all(|v| v.is_finite()).then_some(x)
}

/// A standard normal draw (Box–Muller; `rand` without `rand_distr` has none).
pub(crate) fn standard_normal<R: RngCore + ?Sized>(rng: &mut R) -> f64 {
    // u1 in (0, 1] so that ln u1 is finite.
    let u1 = 1.0 - unit(rng);
    let u2 = unit(rng);
    // Portable ln and cos: the same draws natively and on wasm32.
    (-2.0 * crate::math::ln(u1)).sqrt() * trig::cos(std::f64::consts::TAU * u2)
}

/// Which learner.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum LearnerKind {
    Boxes,
    Reinforce,
    FiniteDifference,
    Imitation,
}

impl LearnerKind {
    pub const ALL: [LearnerKind; 4] = [
        LearnerKind::Boxes,
        LearnerKind::Reinforce,
        LearnerKind::FiniteDifference,
        LearnerKind::Imitation,
    ];
    pub fn name(self) -> &'static str {
        match self {
            LearnerKind::Boxes => "boxes",
            LearnerKind::Reinforce => "reinforce",
            LearnerKind::FiniteDifference => "finite-difference",
            LearnerKind::Imitation => "imitation",
        }
    }
}

/// Any of the learners, so a UI can keep one in its state and still reach the
/// specific parts (the Q table, the weights) by matching.
#[derive(Debug, Clone, PartialEq)]
pub enum AnyLearner {
    Boxes(BoxesLearner),
    Reinforce(Reinforce),
    FiniteDifference(FiniteDifference),
    Imitation(BehaviourCloning),
}

impl AnyLearner {
    /// The learner of `kind` with its default settings. Imitation clones the
    /// default demonstrator, [`imitation::demonstrator`].
    pub fn new(kind: LearnerKind, params: Params) -> Result<AnyLearner, LearnerError> {
        Ok(match kind {
            LearnerKind::Boxes => AnyLearner::Boxes(BoxesLearner::new(params, BoxesConfig::default())?),
            LearnerKind::Reinforce => AnyLearner::Reinforce(Reinforce::new(params, ReinforceConfig::default())?),
            LearnerKind::FiniteDifference => {
                AnyLearner::FiniteDifference(FiniteDifference::new(params, FiniteDifferenceConfig::default())?)
            }
            LearnerKind::Imitation => AnyLearner::Imitation(BehaviourCloning::new(
                params,
                imitation::demonstrator(),
                CloningConfig::default(),
            )?),
        })
    }

    pub fn kind(&self) -> LearnerKind {
        match self {
            AnyLearner::Boxes(_) => LearnerKind::Boxes,
            AnyLearner::Reinforce(_) => LearnerKind::Reinforce,
            AnyLearner::FiniteDifference(_) => LearnerKind::FiniteDifference,
            AnyLearner::Imitation(_) => LearnerKind::Imitation,
        }
    }

    fn inner(&self) -> &dyn Learner {
        match self {
            AnyLearner::Boxes(l) => l,
            AnyLearner::Reinforce(l) => l,
            AnyLearner::FiniteDifference(l) => l,
            AnyLearner::Imitation(l) => l,
        }
    }

    fn inner_mut(&mut self) -> &mut dyn Learner {
        match self {
            AnyLearner::Boxes(l) => l,
            AnyLearner::Reinforce(l) => l,
            AnyLearner::FiniteDifference(l) => l,
            AnyLearner::Imitation(l) => l,
        }
    }
}

impl Learner for AnyLearner {
    fn name(&self) -> &'static str {
        self.inner().name()
    }
    fn params(&self) -> &Params {
        self.inner().params()
    }
    fn episodes_trained(&self) -> usize {
        self.inner().episodes_trained()
    }
    fn train_episodes(&mut self, n: usize, rng: &mut dyn RngCore) -> Vec<usize> {
        self.inner_mut().train_episodes(n, rng)
    }
    fn greedy_action(&self, state: &State) -> Action {
        self.inner().greedy_action(state)
    }
    fn evaluate(&self, episodes: usize, rng: &mut dyn RngCore) -> Evaluation {
        self.inner().evaluate(episodes, rng)
    }
}
