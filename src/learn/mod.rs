//! Learning from experience on a gridworld: the agent sees only states, its
//! actions and rewards; [`GridEnv`] samples what happens from the layout's
//! true P(s'|s, a).
//!
//! **What one step pays** (so learned values are comparable with value
//! iteration's U of the same layout, see [`crate::gridworld`]):
//! - state convention (AIMA, the treasure-hunt notes): the step s → s' pays
//!   r = R(s), the reward of the state left; when s' is a terminal t the trial
//!   also ends with the percept R(t) ([`Transition::terminal_reward`]), and
//!   the learners take U(t) = R(t) (AIMA: "if s' is new then U[s'] ← r'").
//!   A TD target into t is r + γ R(t), so the fixed point is value
//!   iteration's U(s) = R(s) + γ Σ P U(s'), U(t) = R(t).
//! - transition convention (Sutton & Barto): the step pays r = r(s'), the
//!   terminal's reward when s' is terminal; `terminal_reward` is 0 and
//!   U(t) = 0, as in value iteration.
//!
//! The return of an episode s_0, …, s_T is G = Σ_{k<T} γ^k r_k + γ^T U(t)
//! (U(t) = R(t) or 0 as above; no U(t) term when the step cap cut it off),
//! whose expectation under a policy π is U^π(s_0).
//!
//! **Learners** (the Dresden notes' notation; N counts the updates of the
//! entry, incremented before α(N) is read):
//! - passive TD(0) for a fixed policy ([`td`]):
//!   `U(s) ← U(s) + α(N_s)(r + γU(s') − U(s))`;
//! - Q-learning ([`control`]):
//!   `Q(s,a) ← Q(s,a) + α(N_sa)(r + γ max_a' Q(s',a') − Q(s,a))`;
//! - SARSA, on-policy: the same with Q(s', a'), a' the action taken next;
//! - eligibility traces (λ, accumulating or replacing) for TD, SARSA and
//!   Q-learning (Watkins: traces cut after an exploratory action), see
//!   [`traces`];
//! - Dyna-Q: after each real step, n planning updates from the learned model;
//! - model-based ADP ([`adp`]): P̂(s'|s,a) = N(s,a,s')/N(s,a), r̂ the mean
//!   observed reward, U⁺ solved by value iteration after each episode with
//!   the exploration function f(u, n) = R⁺ if n < N_e else u.
//!
//! [`Agent`] runs episodes (from the start cell, or a random open cell, to a
//! terminal or the step cap), one transition at a time for a UI
//! ([`Agent::step`] returns a [`StepRecord`] with the target, the old and
//! new value and the α used) or in chunks. Every random draw comes from the
//! agent's [`LabRng`], seeded from [`Config::seed`], so a run replays step
//! for step, natively and on wasm32 alike. Nothing here reads a clock.

pub mod adp;
pub mod agent;
pub mod control;
pub mod env;
pub mod explain;
pub mod keys;
pub mod lab;
pub mod q_table;
pub mod schedule;
pub mod session;
pub mod settings;
pub mod td;
pub mod traces;

pub use adp::{AdpLearner, CountModel, SolveSummary};
pub use agent::{optimal_policy, Agent, EpisodeEnd, GridLearner, StepRecord, Update};
pub use control::{ControlKind, ControlLearner};
pub use env::{GridEnv, Transition};
pub use q_table::{CellProblem, QTable, QTableError, ShapeProblem};
pub use schedule::{EpsilonSchedule, Exploration, ExplorationFunction, LearningRate};
pub use td::TdLearner;
pub use traces::{TraceKind, Traces};

use crate::gridworld::Action;
use serde::{Deserialize, Serialize};
use thiserror::Error;

/// Episodes end here if no terminal is reached first.
pub const DEFAULT_STEP_CAP: usize = 1000;
/// Largest number of Dyna-Q planning updates per real step.
pub const MAX_PLANNING_STEPS: usize = 100_000;
/// Largest |initial value| accepted for U or Q.
pub const MAX_ABS_INITIAL: f64 = 1e6;

/// A fixed policy for passive learning.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum FixedPolicy {
    /// π(s) for every state, row-major; `None` only for walls and terminals.
    Deterministic(Vec<Option<Action>>),
    /// π(a|s) = 1/4 for every action.
    UniformRandom,
}

/// The learning method.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Method {
    /// Passive TD for a fixed policy (learns U only).
    Td { policy: FixedPolicy },
    /// Off-policy Q-learning (Watkins's Q(λ) with traces).
    QLearning,
    /// On-policy SARSA (SARSA(λ) with traces).
    Sarsa,
    /// Q-learning plus `planning_steps` simulated updates per real step.
    DynaQ { planning_steps: usize },
    /// Model-based ADP. With a policy: passive, U^π of the learned model;
    /// without: active, U⁺ of the learned model with the exploration function.
    Adp { policy: Option<FixedPolicy> },
}

impl Method {
    pub fn name(&self) -> &'static str {
        match self {
            Method::Td { .. } => "td",
            Method::QLearning => "q-learning",
            Method::Sarsa => "sarsa",
            Method::DynaQ { .. } => "dyna-q",
            Method::Adp { .. } => "adp",
        }
    }
}

/// Where episodes start.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "snake_case")]
pub enum Start {
    /// The layout's start cell `S`; a uniformly random open cell if it has none.
    #[default]
    Layout,
    /// A uniformly random open cell every episode (exploring starts).
    RandomOpen,
}

/// Everything that defines a run; the same config on the same layout gives
/// the same run.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Config {
    pub method: Method,
    pub learning_rate: LearningRate,
    /// How actions are chosen (control and active ADP; passive TD follows its policy).
    pub exploration: Exploration,
    pub traces: Option<Traces>,
    pub start: Start,
    /// Steps after which an episode ends without a terminal (≥ 1).
    pub step_cap: usize,
    /// U or Q before any update (ADP starts from U = 0).
    pub initial_value: f64,
    pub seed: u64,
}

impl Config {
    /// The defaults: α = 0.1, ε from 1 to 0.05 over 500 episodes (the
    /// Dresden notes: start at 1 and reduce gradually), no traces, the
    /// layout's start, a cap of [`DEFAULT_STEP_CAP`] steps, values from 0,
    /// seed 0.
    pub fn new(method: Method) -> Self {
        Config {
            method,
            learning_rate: LearningRate::default(),
            exploration: Exploration::default(),
            traces: None,
            start: Start::Layout,
            step_cap: DEFAULT_STEP_CAP,
            initial_value: 0.0,
            seed: 0,
        }
    }
}

/// Why a run could not be set up, or a transition could not be used.
#[derive(Debug, Error, Clone, PartialEq)]
pub enum LearnError {
    Alpha(f64),
    DecayConstant(f64),
    /// c/(d + N) with d + 1 < c: the first update would have α > 1.
    DecayOffset {
        c: f64,
        d: f64,
    },
    RateSyntax(String),
    Epsilon {
        which: &'static str,
        value: f64,
    },
    EpsilonSyntax(String),
    OptimisticReward(f64),
    Lambda(f64),
    StepCap,
    InitialValue(f64),
    PlanningSteps(usize),
    Traces(&'static str),
    PolicyShape {
        got: usize,
        expected: usize,
    },
    PolicyMissing((usize, usize)),
    StateOutOfRange {
        state: usize,
        states: usize,
    },
    NotOpen((usize, usize)),
    Impossible {
        from: (usize, usize),
        action: Action,
        to: (usize, usize),
    },
    Reward(f64),
    NotByHand(&'static str),
    /// A Q table was loaded into a learner that does not learn Q (its method name).
    QNotLearned(&'static str),
}

impl crate::i18n::Localize for LearnError {
    fn text(&self) -> crate::i18n::Text {
        use crate::i18n::Text;
        match self {
            LearnError::Alpha(v) => Text::new("error-learn-alpha").val("value", *v),
            LearnError::DecayConstant(v) => Text::new("error-learn-decay").val("value", *v),
            LearnError::DecayOffset { c, d } => Text::new("error-learn-decay-offset").val("c", *c).val("d", *d),
            LearnError::RateSyntax(t) => Text::new("error-learn-rate-syntax").arg("text", t.as_str()),
            LearnError::Epsilon { which, value } => Text::new("error-learn-epsilon")
                .arg("which", *which)
                .val("value", *value),
            LearnError::EpsilonSyntax(t) => Text::new("error-learn-epsilon-syntax").arg("text", t.as_str()),
            LearnError::OptimisticReward(v) => Text::new("error-learn-optimistic").val("value", *v),
            LearnError::Lambda(v) => Text::new("error-learn-lambda").val("value", *v),
            LearnError::StepCap => Text::new("error-learn-step-cap"),
            LearnError::InitialValue(v) => Text::new("error-learn-initial").val("value", *v),
            LearnError::PlanningSteps(n) => Text::new("error-learn-planning")
                .arg("value", *n)
                .arg("max", MAX_PLANNING_STEPS),
            LearnError::Traces(l) => Text::new("error-learn-traces").arg("learner", *l),
            LearnError::PolicyShape { got, expected } => Text::new("error-learn-policy-shape")
                .arg("got", *got)
                .arg("expected", *expected),
            LearnError::PolicyMissing(at) => Text::new("error-learn-policy-missing")
                .arg("row", at.0 + 1)
                .arg("col", at.1 + 1),
            LearnError::StateOutOfRange { state, states } => Text::new("error-learn-state")
                .arg("state", *state)
                .arg("states", *states),
            LearnError::NotOpen(at) => Text::new("error-learn-not-open")
                .arg("row", at.0 + 1)
                .arg("col", at.1 + 1),
            LearnError::Impossible { from, action, to } => Text::new("error-learn-impossible")
                .arg("row", from.0 + 1)
                .arg("col", from.1 + 1)
                .arg("action", action.to_string())
                .arg("row2", to.0 + 1)
                .arg("col2", to.1 + 1),
            LearnError::Reward(v) => Text::new("error-learn-reward").val("value", *v),
            LearnError::NotByHand(l) => Text::new("error-learn-not-by-hand").arg("learner", *l),
            LearnError::QNotLearned(l) => Text::new("error-learn-q-not-learned").arg("learner", *l),
        }
    }
}

crate::english_display!(LearnError);

/// Checks a config against a grid of `states` cells (policy shapes are
/// checked by the agent, which knows which cells are open).
pub fn validate(config: &Config) -> Result<(), LearnError> {
    config.learning_rate.validate()?;
    config.exploration.validate()?;
    if let Some(t) = &config.traces {
        t.validate()?;
        if matches!(config.method, Method::DynaQ { .. } | Method::Adp { .. }) {
            return Err(LearnError::Traces(config.method.name()));
        }
    }
    if config.step_cap == 0 {
        return Err(LearnError::StepCap);
    }
    if !(config.initial_value.is_finite() && config.initial_value.abs() <= MAX_ABS_INITIAL) {
        return Err(LearnError::InitialValue(config.initial_value));
    }
    if let Method::DynaQ { planning_steps } = config.method {
        if planning_steps > MAX_PLANNING_STEPS {
            return Err(LearnError::PlanningSteps(planning_steps));
        }
    }
    Ok(())
}
