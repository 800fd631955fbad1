//! Imitation learning by behaviour cloning (Dresden lecture, "Advanced
//! topics: Imitation learning"): "the agent observes state-action pairs
//! [s_t, a_t] and learns a policy that mimics the expert".
//!
//! The clone is a logistic regression on the features φ(s) = (x, ẋ, θ, θ̇, 1):
//!
//! ```text
//! P(Right | s) = σ(w · φ(s)),   σ(z) = 1 / (1 + e^{−z})
//! ```
//!
//! fitted by maximising the L2-penalised log-likelihood
//! Σ_i [y_i log p_i + (1 − y_i) log(1 − p_i)] − (λ/2) ‖w‖² (y_i = 1 for Right)
//! with Newton's method from w = 0:
//!
//! ```text
//! g = Σ_i (y_i − p_i) φ_i − λ w,   H = −Σ_i p_i (1 − p_i) φ_i φ_iᵀ − λ I,   w ← w − H⁻¹ g
//! ```
//!
//! λ > 0 keeps the fit finite when the demonstrations are linearly separable
//! (as a linear demonstrator's are). The cloned policy pushes right iff
//! P(Right | s) > 1/2, i.e. w · φ(s) > 0.
//!
//! The notes' caveat, "can fail in unseen states", is real: demonstrations of
//! a good controller only visit states near the upright, so [`record`] can let
//! the demonstrator's *executed* action be random with probability
//! `exploration` while the *recorded* label stays the demonstrator's choice;
//! that widens the states seen without teaching wrong actions.

use super::physics::{rollout, Action, CartPole, Params, Rollout, State};
use super::{dot, solve, Learner, LearnerError, LinearPolicy};
use crate::rng::{below, chance};
use rand::RngCore;
use serde::{Deserialize, Serialize};
use thiserror::Error;

/// Why a clone could not be fitted.
#[derive(Debug, Error, Clone, PartialEq)]
pub enum ImitationError {
    Empty,
    NotFinite(usize),
    Config { name: &'static str, value: f64 },
}

impl crate::i18n::Localize for ImitationError {
    fn text(&self) -> crate::i18n::Text {
        use crate::i18n::Text;
        match self {
            ImitationError::Empty => Text::new("error-imitation-empty"),
            ImitationError::NotFinite(i) => Text::new("error-imitation-not-finite").arg("index", *i),
            ImitationError::Config { name, value } => Text::new("error-imitation-config")
                .arg("name", *name)
                .val("value", *value),
        }
    }
}

crate::english_display!(ImitationError);

/// Settings of the logistic-regression fit and of the recording.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct CloningConfig {
    /// λ, in (0, 1e6].
    pub l2: f64,
    /// Newton iterations at most, in [1, 1000].
    pub max_iterations: usize,
    /// Probability that the demonstrator's executed action is random, in [0, 1].
    pub exploration: f64,
}

impl Default for CloningConfig {
    fn default() -> Self {
        CloningConfig {
            l2: 1e-3,
            max_iterations: 50,
            exploration: 0.2,
        }
    }
}

impl CloningConfig {
    pub fn validate(&self) -> Result<(), ImitationError> {
        if !(self.l2 > 0.0 && self.l2 <= 1e6) {
            return Err(ImitationError::Config {
                name: "l2",
                value: self.l2,
            });
        }
        if !(1..=1000).contains(&self.max_iterations) {
            return Err(ImitationError::Config {
                name: "max_iterations",
                value: self.max_iterations as f64,
            });
        }
        if !(0.0..=1.0).contains(&self.exploration) {
            return Err(ImitationError::Config {
                name: "exploration",
                value: self.exploration,
            });
        }
        Ok(())
    }
}

/// A cloned policy: P(Right | s) = σ(w · φ(s)).
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct ClonedPolicy {
    pub weights: [f64; 5],
}

impl ClonedPolicy {
    pub fn probability_right(&self, s: &State) -> f64 {
        crate::math::sigmoid(dot(&self.weights, &s.features()))
    }
    pub fn action(&self, s: &State) -> Action {
        if dot(&self.weights, &s.features()) > 0.0 {
            Action::Right
        } else {
            Action::Left
        }
    }
    /// The fraction of `data` whose recorded action the clone repeats (1 when
    /// `data` is empty).
    pub fn agreement(&self, data: &[(State, Action)]) -> f64 {
        if data.is_empty() {
            return 1.0;
        }
        data.iter().filter(|(s, a)| self.action(s) == *a).count() as f64 / data.len() as f64
    }
    /// Runs the clone from `start` until it fails or reaches the step limit.
    pub fn run(&self, params: &Params, start: State) -> Rollout {
        rollout(params, start, |s| self.action(s))
    }
    /// The states visited from `start` (the start first), for drawing.
    pub fn trajectory(&self, params: &Params, start: State) -> Vec<State> {
        let mut env = CartPole::from_validated(*params);
        env.reset_to(start);
        let mut states = vec![start];
        while !env.done() {
            states.push(env.step(self.action(&env.state())).state);
        }
        states
    }
}

/// Fits the clone to recorded (state, action) pairs.
pub fn fit(data: &[(State, Action)], config: &CloningConfig) -> Result<ClonedPolicy, ImitationError> {
    config.validate()?;
    if data.is_empty() {
        return Err(ImitationError::Empty);
    }
    if let Some(i) = data.iter().position(|(s, _)| !s.is_finite()) {
        return Err(ImitationError::NotFinite(i));
    }
    let mut w = [0.0; 5];
    for _ in 0..config.max_iterations {
        // Newton step on the concave penalised log-likelihood: solve
        // (Σ p(1−p) φφᵀ + λI) Δ = Σ (y − p) φ − λ w, then w ← w + Δ.
        let mut h = [[0.0; 5]; 5];
        let mut g = [0.0; 5];
        for i in 0..5 {
            h[i][i] = config.l2;
            g[i] = -config.l2 * w[i];
        }
        for (s, a) in data {
            let phi = s.features();
            let p = crate::math::sigmoid(dot(&w, &phi));
            let y = if *a == Action::Right { 1.0 } else { 0.0 };
            let c = p * (1.0 - p);
            for i in 0..5 {
                g[i] += (y - p) * phi[i];
                for k in 0..5 {
                    h[i][k] += c * phi[i] * phi[k];
                }
            }
        }
        let Some(step) = solve(h, g) else { break };
        let mut size: f64 = 0.0;
        for i in 0..5 {
            w[i] += step[i];
            size = size.max(step[i].abs());
        }
        if size <= 1e-10 * (1.0 + w.iter().fold(0.0f64, |m, v| m.max(v.abs()))) {
            break;
        }
    }
    Ok(ClonedPolicy { weights: w })
}

/// What [`record`] recorded.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct Recording {
    /// Every visited state with the demonstrator's chosen action.
    pub pairs: Vec<(State, Action)>,
    /// The length of each recorded episode.
    pub lengths: Vec<usize>,
}

/// Records `episodes` episodes of a demonstrator from random starts: every
/// visited state with the demonstrator's chosen action. With probability
/// `exploration` the action executed is random instead (the recorded one is
/// still the demonstrator's).
pub fn record<R: RngCore + ?Sized>(
    params: &Params,
    mut demonstrator: impl FnMut(&State) -> Action,
    episodes: usize,
    exploration: f64,
    rng: &mut R,
) -> Result<Recording, LearnerError> {
    let mut env = CartPole::new(*params)?;
    if !(0.0..=1.0).contains(&exploration) {
        return Err(LearnerError::Config {
            name: "exploration",
            value: exploration,
        });
    }
    let mut data = Vec::new();
    let mut lengths = Vec::with_capacity(episodes);
    for _ in 0..episodes {
        let mut s = env.reset(rng);
        loop {
            let a = demonstrator(&s);
            data.push((s, a));
            let executed = if exploration > 0.0 && chance(rng, exploration) {
                Action::from_index(below(rng, 2))
            } else {
                a
            };
            let t = env.step(executed);
            if t.done() {
                break;
            }
            s = t.state;
        }
        lengths.push(env.steps());
    }
    Ok(Recording { pairs: data, lengths })
}

/// The default demonstrator: a hand-set linear controller, push right iff
/// 0.5 ẋ + 10 θ + 2 θ̇ + 0.1 x > 0 (a PD controller on the angle with a weak
/// centring term for the cart). It balances the default cart-pole for 500
/// steps from every start the tests try; a UI can demonstrate by hand instead.
pub fn demonstrator() -> LinearPolicy {
    LinearPolicy::new([0.1, 0.5, 10.0, 2.0, 0.0])
}

/// Behaviour cloning as a [`Learner`]: each training episode records one more
/// demonstration episode, and the clone is refitted on all of them at the end
/// of each chunk (the fit depends only on the data, so chunking does not
/// change the run). Before the first fit the clone is w = 0 (always Left).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct BehaviourCloning {
    params: Params,
    expert: LinearPolicy,
    config: CloningConfig,
    data: Vec<(State, Action)>,
    clone: ClonedPolicy,
    episodes: usize,
}

impl BehaviourCloning {
    pub fn new(params: Params, expert: LinearPolicy, config: CloningConfig) -> Result<BehaviourCloning, LearnerError> {
        params.validate()?;
        config.validate().map_err(|e| match e {
            ImitationError::Config { name, value } => LearnerError::Config { name, value },
            _ => LearnerError::Config {
                name: "config",
                value: f64::NAN,
            },
        })?;
        Ok(BehaviourCloning {
            params,
            expert,
            config,
            data: Vec::new(),
            clone: ClonedPolicy::default(),
            episodes: 0,
        })
    }

    pub fn expert(&self) -> &LinearPolicy {
        &self.expert
    }
    pub fn demonstrations(&self) -> &[(State, Action)] {
        &self.data
    }
    pub fn clone_policy(&self) -> &ClonedPolicy {
        &self.clone
    }
}

impl Learner for BehaviourCloning {
    fn name(&self) -> &'static str {
        "imitation"
    }
    fn params(&self) -> &Params {
        &self.params
    }
    fn episodes_trained(&self) -> usize {
        self.episodes
    }
    fn train_episodes(&mut self, n: usize, rng: &mut dyn RngCore) -> Vec<usize> {
        if n == 0 {
            return Vec::new();
        }
        let expert = self.expert;
        // The parameters and exploration were validated in `new`.
        let Ok(Recording { pairs, lengths }) =
            record(&self.params, |s| expert.action(s), n, self.config.exploration, rng)
        else {
            return Vec::new();
        };
        self.data.extend(pairs);
        self.episodes += n;
        if let Ok(c) = fit(&self.data, &self.config) {
            self.clone = c;
        }
        lengths
    }
    fn greedy_action(&self, state: &State) -> Action {
        self.clone.action(state)
    }
}
