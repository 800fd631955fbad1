//! The cart-pole dynamics of Barto, Sutton & Anderson (1983), exactly as
//! Gymnasium's `CartPole-v1` implements them.
//!
//! The pole-cart notes write the inverted pendulum (point mass at distance ℓ) as
//!
//! ```text
//! (M + m) ẍ − m ℓ θ̈ cos θ + m ℓ θ̇² sin θ = F
//! ℓ θ̈ − g sin θ = ẍ cos θ
//! ```
//!
//! with θ measured counter-clockwise. Barto et al. (and Gymnasium) model the
//! pole as a uniform rod of half-length ℓ (hence the 4/3), measure θ clockwise
//! (θ > 0 leans to the right, so pushing right makes θ̈ < 0) and solve for the
//! accelerations:
//!
//! ```text
//! temp = (F + m ℓ θ̇² sin θ) / (M + m)
//! θ̈    = (g sin θ − cos θ · temp) / (ℓ (4/3 − m cos² θ / (M + m)))
//! ẍ    = temp − m ℓ θ̈ cos θ / (M + m)
//! ```
//!
//! F = ±10 N (bang-bang: the only actions are push left and push right). The
//! f64 operations are done in Gymnasium's order; with the system's sin/cos,
//! `rl-lab cartpole simulate` matched Gymnasium 1.4.0's `CartPoleEnv` bit for
//! bit on 200 random 60-action runs, both integrators (a check made once,
//! outside the tests). sin and cos now come from [`super::trig`] (FreeBSD's
//! msun, what wasm32 uses), so the browser and the command line compute the
//! same bits; glibc's sin/cos (which Gymnasium uses on Linux) differ from
//! them in the last bit for about 3 % of angles, so a state now agrees with
//! Gymnasium's to about one ulp per step rather than bit for bit.
//! One step advances τ = 0.02 s with
//! - **Euler** (Gymnasium's default): x ← x + τ ẋ, ẋ ← ẋ + τ ẍ,
//!   θ ← θ + τ θ̇, θ̇ ← θ̇ + τ θ̈ (positions use the *old* velocities);
//! - **semi-implicit Euler**: ẋ ← ẋ + τ ẍ, x ← x + τ ẋ,
//!   θ̇ ← θ̇ + τ θ̈, θ ← θ + τ θ̇ (positions use the *new* velocities).
//!
//! An episode **terminates** (the pole fell or the cart left the track) when,
//! after a step, |θ| > 12° = 12 · 2π / 360 rad or |x| > 2.4 m, and is
//! **truncated** after `max_steps` = 500 steps (Gymnasium's time limit). The
//! start state is drawn uniformly from [−0.05, 0.05]⁴.
//!
//! **Rewards** ([`RewardMode`]): Gymnasium gives +1 for every step, including
//! the one that fails; the BOXES convention of Barto et al. (the notes'
//! "pos./neg. feedback only occurs when pole falls") gives 0 per step and −1
//! on the step that fails.

use crate::rng::uniform;
use rand::RngCore;
use serde::{Deserialize, Serialize};
use thiserror::Error;

/// g in m/s² (Gymnasium `CartPoleEnv.gravity`).
pub const GRAVITY: f64 = 9.8;
/// M, the cart's mass in kg (Gymnasium `masscart`).
pub const CART_MASS: f64 = 1.0;
/// m, the pole's mass in kg (Gymnasium `masspole`).
pub const POLE_MASS: f64 = 0.1;
/// ℓ, half the pole's length in m (Gymnasium `length`, "actually half the pole's length").
pub const HALF_LENGTH: f64 = 0.5;
/// |F| in N (Gymnasium `force_mag`).
pub const FORCE_MAGNITUDE: f64 = 10.0;
/// τ, seconds per step (Gymnasium `tau`).
pub const TAU: f64 = 0.02;
/// The pole has fallen past 12° (Gymnasium `theta_threshold_radians = 12 * 2 * math.pi / 360`).
pub const THETA_THRESHOLD: f64 = 12.0 * 2.0 * std::f64::consts::PI / 360.0;
/// The cart has left the track past 2.4 m (Gymnasium `x_threshold`).
pub const X_THRESHOLD: f64 = 2.4;
/// The time limit of `CartPole-v1` (`max_episode_steps=500`).
pub const MAX_STEPS: usize = 500;
/// Each start variable is uniform in [−0.05, 0.05] (Gymnasium `reset`).
pub const START_RANGE: f64 = 0.05;

/// Upper bounds that keep an edited parameter set physically sane and the
/// numbers well inside f64 range.
pub const MAX_GRAVITY: f64 = 1000.0;
pub const MAX_MASS: f64 = 1000.0;
pub const MAX_HALF_LENGTH: f64 = 100.0;
pub const MAX_FORCE: f64 = 10_000.0;
pub const MAX_TAU: f64 = 1.0;
pub const MAX_X_THRESHOLD: f64 = 1000.0;
pub const MAX_STEP_LIMIT: usize = 10_000_000;

/// The state (x, ẋ, θ, θ̇): cart position (m), cart velocity (m/s), pole angle
/// from the vertical (rad, positive leaning right), angular velocity (rad/s).
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct State {
    pub x: f64,
    pub x_dot: f64,
    pub theta: f64,
    pub theta_dot: f64,
}

impl State {
    pub const ZERO: State = State {
        x: 0.0,
        x_dot: 0.0,
        theta: 0.0,
        theta_dot: 0.0,
    };

    pub fn new(x: f64, x_dot: f64, theta: f64, theta_dot: f64) -> State {
        State {
            x,
            x_dot,
            theta,
            theta_dot,
        }
    }

    /// `[x, ẋ, θ, θ̇]`, Gymnasium's observation order.
    pub fn to_array(self) -> [f64; 4] {
        [self.x, self.x_dot, self.theta, self.theta_dot]
    }

    pub fn from_array(a: [f64; 4]) -> State {
        State::new(a[0], a[1], a[2], a[3])
    }

    /// The features (x, ẋ, θ, θ̇, 1) of the linear policies: the four state
    /// variables plus a bias.
    pub fn features(self) -> [f64; 5] {
        [self.x, self.x_dot, self.theta, self.theta_dot, 1.0]
    }

    pub fn is_finite(self) -> bool {
        self.to_array().iter().all(|v| v.is_finite())
    }
}

/// Push the cart left (F = −|F|) or right (F = +|F|). Numbered as in
/// Gymnasium: 0 = left, 1 = right.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize, PartialOrd, Ord)]
#[serde(rename_all = "lowercase")]
pub enum Action {
    Left,
    Right,
}

impl Action {
    pub const ALL: [Action; 2] = [Action::Left, Action::Right];

    pub fn index(self) -> usize {
        self as usize
    }
    /// 0 → Left, anything else → Right.
    pub fn from_index(i: usize) -> Action {
        if i == 0 {
            Action::Left
        } else {
            Action::Right
        }
    }
    /// The sign of the force: −1 for left, +1 for right.
    pub fn sign(self) -> f64 {
        match self {
            Action::Left => -1.0,
            Action::Right => 1.0,
        }
    }
    /// `L` or `R`, the letters of the CLI's action strings.
    pub fn letter(self) -> char {
        match self {
            Action::Left => 'L',
            Action::Right => 'R',
        }
    }
    pub fn from_letter(c: char) -> Option<Action> {
        match c {
            'L' | 'l' => Some(Action::Left),
            'R' | 'r' => Some(Action::Right),
            _ => None,
        }
    }
}

/// How one step integrates the equations of motion.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Integrator {
    /// Gymnasium's default (`kinematics_integrator = "euler"`).
    #[default]
    Euler,
    /// Gymnasium's `"semi-implicit euler"` (symplectic Euler).
    SemiImplicitEuler,
}

impl Integrator {
    pub fn name(self) -> &'static str {
        match self {
            Integrator::Euler => "euler",
            Integrator::SemiImplicitEuler => "semi-implicit",
        }
    }
}

/// What a step is worth.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum RewardMode {
    /// +1 for every step, the failing one included (Gymnasium `CartPole-v1`).
    #[default]
    PlusOnePerStep,
    /// 0 per step and −1 on the step that fails (Barto et al.'s BOXES,
    /// Gymnasium's `sutton_barto_reward=True`).
    MinusOneOnFailure,
}

impl RewardMode {
    pub fn name(self) -> &'static str {
        match self {
            RewardMode::PlusOnePerStep => "gymnasium",
            RewardMode::MinusOneOnFailure => "boxes",
        }
    }

    /// The undiscounted return of an episode of `length` steps that did (or
    /// did not) end by failing.
    pub fn episode_return(self, length: usize, terminated: bool) -> f64 {
        match self {
            RewardMode::PlusOnePerStep => length as f64,
            RewardMode::MinusOneOnFailure => {
                if terminated {
                    -1.0
                } else {
                    0.0
                }
            }
        }
    }

    /// r for a step that ends in a state that has (or has not) failed.
    pub fn reward(self, failed: bool) -> f64 {
        match (self, failed) {
            (RewardMode::PlusOnePerStep, _) => 1.0,
            (RewardMode::MinusOneOnFailure, true) => -1.0,
            (RewardMode::MinusOneOnFailure, false) => 0.0,
        }
    }
}

/// Every parameter of the simulation. `Default` is Gymnasium's `CartPole-v1`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Params {
    /// g (m/s²), in [0, MAX_GRAVITY].
    pub gravity: f64,
    /// M (kg), in (0, MAX_MASS].
    pub cart_mass: f64,
    /// m (kg), in (0, MAX_MASS].
    pub pole_mass: f64,
    /// ℓ, half the pole's length (m), in (0, MAX_HALF_LENGTH].
    pub half_length: f64,
    /// |F| (N), in (0, MAX_FORCE].
    pub force_magnitude: f64,
    /// τ (s), in (0, MAX_TAU].
    pub tau: f64,
    pub integrator: Integrator,
    /// Failure when |θ| exceeds this (rad), in (0, π/2].
    pub theta_threshold: f64,
    /// Failure when |x| exceeds this (m), in (0, MAX_X_THRESHOLD].
    pub x_threshold: f64,
    /// Truncation after this many steps, in [1, MAX_STEP_LIMIT].
    pub max_steps: usize,
    /// Start variables are uniform in [−start_range, start_range]; must be ≥ 0
    /// and leave the start inside both thresholds.
    pub start_range: f64,
    pub reward: RewardMode,
}

impl Default for Params {
    fn default() -> Self {
        Params {
            gravity: GRAVITY,
            cart_mass: CART_MASS,
            pole_mass: POLE_MASS,
            half_length: HALF_LENGTH,
            force_magnitude: FORCE_MAGNITUDE,
            tau: TAU,
            integrator: Integrator::Euler,
            theta_threshold: THETA_THRESHOLD,
            x_threshold: X_THRESHOLD,
            max_steps: MAX_STEPS,
            start_range: START_RANGE,
            reward: RewardMode::PlusOnePerStep,
        }
    }
}

/// Why a parameter set was rejected.
#[derive(Debug, Error, Clone, PartialEq)]
pub enum ParamsError {
    OutOfRange {
        name: &'static str,
        range: &'static str,
        value: f64,
    },
    MaxSteps {
        value: usize,
        max: usize,
    },
    StartRange {
        start_range: f64,
        theta_threshold: f64,
        x_threshold: f64,
    },
}

impl crate::i18n::Localize for ParamsError {
    fn text(&self) -> crate::i18n::Text {
        use crate::i18n::Text;
        match self {
            ParamsError::OutOfRange { name, range, value } => Text::new("error-cartpole-range")
                .arg("name", *name)
                .arg("range", *range)
                .val("value", *value),
            ParamsError::MaxSteps { value, max } => Text::new("error-cartpole-max-steps")
                .arg("max", *max)
                .arg("value", *value),
            ParamsError::StartRange {
                start_range,
                theta_threshold,
                x_threshold,
            } => Text::new("error-cartpole-start-range")
                .val("start", *start_range)
                .val("theta", *theta_threshold)
                .val("x", *x_threshold),
        }
    }
}

crate::english_display!(ParamsError);

fn check(
    name: &'static str,
    value: f64,
    low_open: bool,
    low: f64,
    high: f64,
    range: &'static str,
) -> Result<(), ParamsError> {
    let above = if low_open { value > low } else { value >= low };
    // `above && value <= high` is false for NaN too.
    if value.is_finite() && above && value <= high {
        Ok(())
    } else {
        Err(ParamsError::OutOfRange { name, range, value })
    }
}

impl Params {
    /// Checks every parameter against its documented range.
    pub fn validate(&self) -> Result<(), ParamsError> {
        check("gravity", self.gravity, false, 0.0, MAX_GRAVITY, "[0, 1000] m/s²")?;
        check("cart_mass", self.cart_mass, true, 0.0, MAX_MASS, "(0, 1000] kg")?;
        check("pole_mass", self.pole_mass, true, 0.0, MAX_MASS, "(0, 1000] kg")?;
        check(
            "half_length",
            self.half_length,
            true,
            0.0,
            MAX_HALF_LENGTH,
            "(0, 100] m",
        )?;
        check(
            "force_magnitude",
            self.force_magnitude,
            true,
            0.0,
            MAX_FORCE,
            "(0, 10000] N",
        )?;
        check("tau", self.tau, true, 0.0, MAX_TAU, "(0, 1] s")?;
        check(
            "theta_threshold",
            self.theta_threshold,
            true,
            0.0,
            std::f64::consts::FRAC_PI_2,
            "(0, π/2] rad",
        )?;
        check(
            "x_threshold",
            self.x_threshold,
            true,
            0.0,
            MAX_X_THRESHOLD,
            "(0, 1000] m",
        )?;
        if !(1..=MAX_STEP_LIMIT).contains(&self.max_steps) {
            return Err(ParamsError::MaxSteps {
                value: self.max_steps,
                max: MAX_STEP_LIMIT,
            });
        }
        let r = self.start_range;
        if !(r.is_finite() && r >= 0.0 && r < self.theta_threshold && r < self.x_threshold) {
            return Err(ParamsError::StartRange {
                start_range: r,
                theta_threshold: self.theta_threshold,
                x_threshold: self.x_threshold,
            });
        }
        Ok(())
    }

    /// |θ| > θ_threshold or |x| > x_threshold (NaN counts as failed).
    #[inline]
    pub fn failed(&self, s: &State) -> bool {
        !(s.x.abs() <= self.x_threshold && s.theta.abs() <= self.theta_threshold)
    }

    /// A start state, each variable uniform in [−start_range, start_range)
    /// (one `next_u64` each, in the order x, ẋ, θ, θ̇: the same on every
    /// platform).
    pub fn sample_start<R: RngCore + ?Sized>(&self, rng: &mut R) -> State {
        let r = self.start_range;
        let mut u = || uniform(rng, -r, r);
        State::new(u(), u(), u(), u())
    }
}

/// One step of the dynamics from `s` under `action` (no termination test).
#[inline]
pub fn step(p: &Params, s: State, action: Action) -> State {
    let total_mass = p.cart_mass + p.pole_mass;
    let pole_mass_length = p.pole_mass * p.half_length;
    let force = action.sign() * p.force_magnitude;
    // Portable sin and cos: the same bits natively and on wasm32.
    let (sin, cos) = (super::trig::sin(s.theta), super::trig::cos(s.theta));
    // The operations in Gymnasium's order, so the f64 results round alike.
    let temp = (force + pole_mass_length * (s.theta_dot * s.theta_dot) * sin) / total_mass;
    let theta_acc =
        (p.gravity * sin - cos * temp) / (p.half_length * (4.0 / 3.0 - p.pole_mass * (cos * cos) / total_mass));
    let x_acc = temp - pole_mass_length * theta_acc * cos / total_mass;
    match p.integrator {
        Integrator::Euler => State {
            x: s.x + p.tau * s.x_dot,
            x_dot: s.x_dot + p.tau * x_acc,
            theta: s.theta + p.tau * s.theta_dot,
            theta_dot: s.theta_dot + p.tau * theta_acc,
        },
        Integrator::SemiImplicitEuler => {
            let x_dot = s.x_dot + p.tau * x_acc;
            let theta_dot = s.theta_dot + p.tau * theta_acc;
            State {
                x: s.x + p.tau * x_dot,
                x_dot,
                theta: s.theta + p.tau * theta_dot,
                theta_dot,
            }
        }
    }
}

/// What one [`CartPole::step`] produced.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Transition {
    pub state: State,
    pub reward: f64,
    /// The pole fell or the cart left the track.
    pub terminated: bool,
    /// The step limit was reached without failing.
    pub truncated: bool,
}

impl Transition {
    pub fn done(&self) -> bool {
        self.terminated || self.truncated
    }
}

/// The environment: validated parameters, the current state and the step count.
#[derive(Debug, Clone, PartialEq)]
pub struct CartPole {
    params: Params,
    state: State,
    steps: usize,
    terminated: bool,
    truncated: bool,
}

impl CartPole {
    /// Validates `params` and starts at the zero state (call [`CartPole::reset`]
    /// for a random start).
    pub fn new(params: Params) -> Result<CartPole, ParamsError> {
        params.validate()?;
        Ok(CartPole::from_validated(params))
    }

    /// For parameters a learner has already validated.
    pub(crate) fn from_validated(params: Params) -> CartPole {
        CartPole {
            params,
            state: State::ZERO,
            steps: 0,
            terminated: false,
            truncated: false,
        }
    }

    pub fn params(&self) -> &Params {
        &self.params
    }
    pub fn state(&self) -> State {
        self.state
    }
    /// Steps taken since the last reset.
    pub fn steps(&self) -> usize {
        self.steps
    }
    pub fn terminated(&self) -> bool {
        self.terminated
    }
    pub fn truncated(&self) -> bool {
        self.truncated
    }
    pub fn done(&self) -> bool {
        self.terminated || self.truncated
    }

    /// Starts a new episode from a random start state.
    pub fn reset<R: RngCore + ?Sized>(&mut self, rng: &mut R) -> State {
        let s = self.params.sample_start(rng);
        self.reset_to(s);
        s
    }

    /// Starts a new episode from `state` (which may already have failed: the
    /// test is made after each step, as in Gymnasium).
    pub fn reset_to(&mut self, state: State) {
        self.state = state;
        self.steps = 0;
        self.terminated = false;
        self.truncated = false;
    }

    /// Applies `action` for τ seconds. Once the episode is over, further calls
    /// change nothing and return the final state with reward 0.
    #[inline]
    pub fn step(&mut self, action: Action) -> Transition {
        if self.done() {
            return Transition {
                state: self.state,
                reward: 0.0,
                terminated: self.terminated,
                truncated: self.truncated,
            };
        }
        self.state = step(&self.params, self.state, action);
        self.steps += 1;
        self.terminated = self.params.failed(&self.state);
        self.truncated = !self.terminated && self.steps >= self.params.max_steps;
        Transition {
            state: self.state,
            reward: self.params.reward.reward(self.terminated),
            terminated: self.terminated,
            truncated: self.truncated,
        }
    }
}

/// How a deterministic rollout ended.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub struct Rollout {
    /// Steps taken, at most `max_steps`.
    pub length: usize,
    /// It failed (on its last step) rather than reaching the step limit.
    pub terminated: bool,
}

/// Runs one episode from `start` with a deterministic policy.
pub fn rollout(params: &Params, start: State, mut policy: impl FnMut(&State) -> Action) -> Rollout {
    let mut s = start;
    for t in 1..=params.max_steps {
        s = step(params, s, policy(&s));
        if params.failed(&s) {
            return Rollout {
                length: t,
                terminated: true,
            };
        }
    }
    Rollout {
        length: params.max_steps,
        terminated: false,
    }
}

/// The length of one episode from `start` with a deterministic policy.
pub fn run_episode(params: &Params, start: State, policy: impl FnMut(&State) -> Action) -> usize {
    rollout(params, start, policy).length
}
