//! BOXES: the 162-box discretisation of Barto, Sutton & Anderson (1983), and
//! tabular Q-learning over the boxes.
//!
//! The pole-cart notes: "when continuous space (X, V, Theta, DTheta) is
//! discretised into boxes this introduces uncertainty about where in a box the
//! system actually is", so transitions between boxes look non-deterministic.
//! The thresholds (Barto et al., and Sutton's `get_box` C code) are
//!
//! ```text
//! x   : −2.4 … −0.8 … 0.8 … 2.4 m                  3 bins
//! ẋ   : −∞ … −0.5 … 0.5 … ∞ m/s                    3 bins
//! θ   : −12° … −6° … −1° … 0° … 1° … 6° … 12°      6 bins
//! θ̇   : −∞ … −50°/s … 50°/s … ∞                    3 bins
//! ```
//!
//! (the angles in radians: 1° = π/180). Every bin is half-open, [low, high):
//! a value exactly on a threshold belongs to the bin above it, as in `get_box`
//! (`if (x < -0.8) … else if (x < 0.8) …`). The outer bins are open-ended, so
//! every state has a box; failure is the environment's test, not this one's.
//!
//! ```text
//! box = x_bin + 3 · ẋ_bin + 9 · θ_bin + 54 · θ̇_bin      ∈ 0 … 161
//! ```
//!
//! with each bin numbered from 0 at its negative end. This is `get_box`'s
//! numbering exactly.
//!
//! **Q-learning** (Dresden lecture, "Q-Learning"), with s and s' boxes:
//!
//! ```text
//! Q[s, a] ← Q[s, a] + α (r + γ max_{a'} Q[s', a'] − Q[s, a])
//! ```
//!
//! where max_{a'} Q[s', a'] is taken as 0 when the step failed (the pole fell:
//! there is no future), but not when the episode was only truncated by the
//! step limit (the pole is still up: the future is still worth something).
//! Actions are ε-greedy, "start with ε = 1 and gradually reduce it": ε decays
//! geometrically per episode from `epsilon_start` to a floor `epsilon_end`.

use super::physics::{Action, CartPole, Params, ParamsError, State};
use super::{Learner, LearnerError};
use crate::rng::{below, chance};
use rand::RngCore;
use serde::{Deserialize, Serialize};

/// The number of boxes, 3 × 3 × 6 × 3.
pub const NUM_BOXES: usize = 162;
/// x thresholds (m): ±0.8.
pub const X_EDGES: [f64; 2] = [-0.8, 0.8];
/// ẋ thresholds (m/s): ±0.5.
pub const X_DOT_EDGES: [f64; 2] = [-0.5, 0.5];
const DEG: f64 = std::f64::consts::PI / 180.0;
/// θ thresholds (rad): −6°, −1°, 0°, 1°, 6°.
pub const THETA_EDGES: [f64; 5] = [-6.0 * DEG, -DEG, 0.0, DEG, 6.0 * DEG];
/// θ̇ thresholds (rad/s): ±50°/s.
pub const THETA_DOT_EDGES: [f64; 2] = [-50.0 * DEG, 50.0 * DEG];

/// The bin of `v` among half-open bins [edges[i−1], edges[i]); NaN lands in the
/// last bin.
fn bin(v: f64, edges: &[f64]) -> usize {
    edges.iter().position(|&e| v < e).unwrap_or(edges.len())
}

/// The four bin numbers (x, ẋ, θ, θ̇) of a state.
pub fn bins(s: &State) -> [usize; 4] {
    [
        bin(s.x, &X_EDGES),
        bin(s.x_dot, &X_DOT_EDGES),
        bin(s.theta, &THETA_EDGES),
        bin(s.theta_dot, &THETA_DOT_EDGES),
    ]
}

/// The box of a state: x_bin + 3 ẋ_bin + 9 θ_bin + 54 θ̇_bin, in 0..162.
pub fn box_index(s: &State) -> usize {
    let [x, xd, th, thd] = bins(s);
    x + 3 * xd + 9 * th + 54 * thd
}

/// Hyper-parameters of Q-learning over the boxes.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct BoxesConfig {
    /// α in (0, 1].
    pub learning_rate: f64,
    /// γ in [0, 1].
    pub discount: f64,
    /// ε of the first episode, in [0, 1].
    pub epsilon_start: f64,
    /// The floor ε decays to, in [0, epsilon_start].
    pub epsilon_end: f64,
    /// ε ← max(epsilon_end, ε · epsilon_decay) after each episode, in (0, 1].
    pub epsilon_decay: f64,
    /// Q's starting value for every (box, action).
    pub initial_q: f64,
}

impl Default for BoxesConfig {
    /// Tuned on the default [`Params`] with `examples/cartpole_learning.rs`:
    /// α = 0.2, γ = 0.99, ε from 1 decaying by 0.99 per episode to 0.05. A
    /// floor of 0 (pure greedy, ties at random) stalls: with ε ≥ 0.05 every
    /// seed tried learned to balance, with ε → 0 none did within 20 000 episodes.
    fn default() -> Self {
        BoxesConfig {
            learning_rate: 0.2,
            discount: 0.99,
            epsilon_start: 1.0,
            epsilon_end: 0.05,
            epsilon_decay: 0.99,
            initial_q: 0.0,
        }
    }
}

impl BoxesConfig {
    pub fn validate(&self) -> Result<(), LearnerError> {
        let bad = |name: &'static str, value: f64| Err(LearnerError::Config { name, value });
        if !(self.learning_rate > 0.0 && self.learning_rate <= 1.0) {
            return bad("learning_rate", self.learning_rate);
        }
        if !(0.0..=1.0).contains(&self.discount) {
            return bad("discount", self.discount);
        }
        if !(0.0..=1.0).contains(&self.epsilon_start) {
            return bad("epsilon_start", self.epsilon_start);
        }
        if !(0.0..=self.epsilon_start).contains(&self.epsilon_end) {
            return bad("epsilon_end", self.epsilon_end);
        }
        if !(self.epsilon_decay > 0.0 && self.epsilon_decay <= 1.0) {
            return bad("epsilon_decay", self.epsilon_decay);
        }
        if !(self.initial_q.is_finite() && self.initial_q.abs() <= 1e6) {
            return bad("initial_q", self.initial_q);
        }
        Ok(())
    }
}

/// Tabular Q-learning over the 162 boxes.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct BoxesLearner {
    params: Params,
    config: BoxesConfig,
    /// `q[box][action]`.
    q: Vec<[f64; 2]>,
    epsilon: f64,
    episodes: usize,
}

impl BoxesLearner {
    pub fn new(params: Params, config: BoxesConfig) -> Result<BoxesLearner, LearnerError> {
        params.validate().map_err(|e: ParamsError| LearnerError::Params(e))?;
        config.validate()?;
        Ok(BoxesLearner {
            params,
            config,
            q: vec![[config.initial_q; 2]; NUM_BOXES],
            epsilon: config.epsilon_start,
            episodes: 0,
        })
    }

    pub fn config(&self) -> &BoxesConfig {
        &self.config
    }
    /// `q_table()[b] = [Q(b, Left), Q(b, Right)]` for the 162 boxes b.
    pub fn q_table(&self) -> &[[f64; 2]] {
        &self.q
    }
    /// The ε the next training episode will use.
    pub fn epsilon(&self) -> f64 {
        self.epsilon
    }

    /// argmax_a Q[b, a], ties to Left.
    fn greedy_box(&self, b: usize) -> Action {
        let [l, r] = self.q[b];
        if r > l {
            Action::Right
        } else {
            Action::Left
        }
    }

    fn choose(&self, b: usize, rng: &mut dyn RngCore) -> Action {
        let [l, r] = self.q[b];
        if self.epsilon > 0.0 && chance(rng, self.epsilon) {
            return Action::from_index(below(rng, 2));
        }
        if l == r {
            // Break exact ties at random while learning.
            Action::from_index(below(rng, 2))
        } else if r > l {
            Action::Right
        } else {
            Action::Left
        }
    }

    fn train_one(&mut self, rng: &mut dyn RngCore) -> usize {
        let mut env = CartPole::from_validated(self.params);
        let mut s = env.reset(rng);
        let mut b = box_index(&s);
        let (alpha, gamma) = (self.config.learning_rate, self.config.discount);
        loop {
            let a = self.choose(b, rng);
            let t = env.step(a);
            let b2 = box_index(&t.state);
            let future = if t.terminated {
                0.0
            } else {
                let [l, r] = self.q[b2];
                l.max(r)
            };
            let q = &mut self.q[b][a.index()];
            *q += alpha * (t.reward + gamma * future - *q);
            if t.done() {
                break;
            }
            s = t.state;
            b = box_index(&s);
        }
        self.episodes += 1;
        self.epsilon = (self.epsilon * self.config.epsilon_decay).max(self.config.epsilon_end);
        env.steps()
    }
}

impl Learner for BoxesLearner {
    fn name(&self) -> &'static str {
        "boxes"
    }
    fn params(&self) -> &Params {
        &self.params
    }
    fn episodes_trained(&self) -> usize {
        self.episodes
    }
    fn train_episodes(&mut self, n: usize, rng: &mut dyn RngCore) -> Vec<usize> {
        (0..n).map(|_| self.train_one(rng)).collect()
    }
    fn greedy_action(&self, state: &State) -> Action {
        self.greedy_box(box_index(state))
    }
}
