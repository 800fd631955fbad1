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
pub use q_table::{QTable, QTableError};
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
    #[error("learning rate α = {0} is out of range: it must lie in (0, 1]")]
    Alpha(f64),
    #[error("learning-rate constant c = {0} is out of range: c/(c + N) needs a finite c > 0")]
    DecayConstant(f64),
    #[error("cannot read learning rate `{0}`: expected a number in (0, 1] such as 0.1, `1/N`, or `C/(C+N)` such as `60/(60+N)`")]
    RateSyntax(String),
    #[error("ε {which} = {value} is out of range: it must lie in [0, 1]")]
    Epsilon { which: &'static str, value: f64 },
    #[error("cannot read ε `{0}`: expected a number in [0, 1] such as 0.1, or START..END such as 1..0.05")]
    EpsilonSyntax(String),
    #[error("exploration reward R⁺ = {0} is not a finite number within ±1e6")]
    OptimisticReward(f64),
    #[error("λ = {0} is out of range: it must lie in [0, 1]")]
    Lambda(f64),
    #[error("the step cap must be at least 1")]
    StepCap,
    #[error("initial value {0} is not a finite number within ±1e6")]
    InitialValue(f64),
    #[error("Dyna-Q planning steps = {0}: at most {max} per real step are allowed", max = MAX_PLANNING_STEPS)]
    PlanningSteps(usize),
    #[error("eligibility traces are not available with {0}; use td, q-learning or sarsa for traces")]
    Traces(&'static str),
    #[error("the policy has {got} entries but the grid has {expected} cells")]
    PolicyShape { got: usize, expected: usize },
    #[error("the policy gives no action for the open cell at row {}, column {}", .0.0 + 1, .0.1 + 1)]
    PolicyMissing((usize, usize)),
    #[error("state {state} is out of range: the grid has {states} cells")]
    StateOutOfRange { state: usize, states: usize },
    #[error("the cell at row {}, column {} is not an open cell, so the agent cannot act there", .0.0 + 1, .0.1 + 1)]
    NotOpen((usize, usize)),
    #[error("from row {}, column {}, moving {action} cannot reach row {}, column {} (P = 0)", .from.0 + 1, .from.1 + 1, .to.0 + 1, .to.1 + 1)]
    Impossible {
        from: (usize, usize),
        action: Action,
        to: (usize, usize),
    },
    #[error("reward {0} is not a finite number")]
    Reward(f64),
    #[error(
        "{0} chooses its next action itself; drive TD, ADP, Q-learning (without traces) or Dyna-Q by hand instead"
    )]
    NotByHand(&'static str),
}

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
