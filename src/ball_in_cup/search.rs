//! A policy-search run on the ball-in-a-cup task, advanced one rollout (or
//! one update) at a time so that a UI can animate and plot between frames.
//!
//! The three methods share the task, the starting policy θ_0 (the
//! demonstration), the exploration scales σ_j and the seeded generator, so
//! runs with the same seed are comparable: every run's rollout 0 is θ_0
//! itself, and every random draw comes from [`LabRng`] in an order that does
//! not depend on how the run is chunked. Rollouts are the robot's currency:
//! the history counts them, with each one's return, whether it caught, the
//! first catch, the best return and its θ.

use super::finite_difference::{FiniteDifferenceSearch, FiniteDifferenceSearchConfig};
use super::power::{PowerSearch, PowerSearchConfig, WeightedRollout};
use super::reinforce::{ReinforceSearch, ReinforceSearchConfig};
use super::task::{BallInCup, Trial};
use crate::rng::LabRng;
use serde::{Deserialize, Serialize};
use thiserror::Error;

/// σ_w, the exploration scale of a DMP weight (m of forcing f): f / τ²
/// changes by about 0.8 m/s² at τ = 1.6 s while that basis function is
/// active, which moves the hand's path by a few centimetres. Larger scales
/// (5 m and up) make the first catch a matter of exploration luck for every
/// method (about 5–10 rollouts for all three); at 2 m the learning shows.
pub const WEIGHT_EXPLORATION: f64 = 2.0;
/// σ_g, the exploration scale of a goal coordinate (m).
pub const GOAL_EXPLORATION: f64 = 0.02;
/// The default budget of rollouts for a learning run (`rl-lab ball-in-cup
/// train --rollouts`, the learning test).
pub const ROLLOUT_BUDGET: usize = 200;

/// Why a search could not be set up (words: `error-search-*` in
/// `static/i18n/*/errors.ftl`).
#[derive(Debug, Error, Clone, PartialEq)]
pub enum SearchError {
    /// `name`: `step_size`, `batch` or `best_rollouts`.
    Config {
        name: &'static str,
        value: f64,
    },
    Perturbations {
        value: usize,
        dimension: usize,
    },
    Exploration {
        weights: f64,
        goal: f64,
    },
    Theta {
        expected: usize,
        got: usize,
    },
}

impl crate::i18n::Localize for SearchError {
    fn text(&self) -> crate::i18n::Text {
        use crate::i18n::Text;
        match self {
            SearchError::Config { name, value } => {
                let label = match *name {
                    "step_size" => Text::new("error-search-name-step-size"),
                    "batch" => Text::new("error-search-name-batch"),
                    "best_rollouts" => Text::new("error-search-name-best-rollouts"),
                    other => Text::verbatim(other),
                };
                Text::new("error-search-config")
                    .arg("label", label)
                    .arg("name", *name)
                    .val("value", *value)
            }
            SearchError::Perturbations { value, dimension } => Text::new("error-search-perturbations")
                .arg("value", *value)
                .arg("n", *dimension),
            SearchError::Exploration { weights, goal } => Text::new("error-search-exploration")
                .val("weights", *weights)
                .val("goal", *goal),
            SearchError::Theta { expected, got } => Text::new("error-search-theta")
                .arg("expected", *expected)
                .arg("got", *got),
        }
    }
}

crate::english_display!(SearchError);

/// Which method.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum SearchMethod {
    FiniteDifference,
    Power,
    Reinforce,
}

impl SearchMethod {
    pub const ALL: [SearchMethod; 3] = [
        SearchMethod::Power,
        SearchMethod::FiniteDifference,
        SearchMethod::Reinforce,
    ];
    pub fn name(self) -> &'static str {
        match self {
            SearchMethod::FiniteDifference => "finite-difference",
            SearchMethod::Power => "power",
            SearchMethod::Reinforce => "reinforce",
        }
    }
    pub fn from_name(name: &str) -> Option<SearchMethod> {
        SearchMethod::ALL.into_iter().find(|m| m.name() == name)
    }
}

/// Every setting of a run.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct SearchConfig {
    /// σ_w (m), in (0, 1000].
    pub weight_exploration: f64,
    /// σ_g (m), in (0, 1000] (used when the goal is part of θ).
    pub goal_exploration: f64,
    pub finite_difference: FiniteDifferenceSearchConfig,
    pub power: PowerSearchConfig,
    pub reinforce: ReinforceSearchConfig,
}

impl Default for SearchConfig {
    fn default() -> Self {
        SearchConfig {
            weight_exploration: WEIGHT_EXPLORATION,
            goal_exploration: GOAL_EXPLORATION,
            finite_difference: FiniteDifferenceSearchConfig::default(),
            power: PowerSearchConfig::default(),
            reinforce: ReinforceSearchConfig::default(),
        }
    }
}

/// One rollout of a run.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct RolloutRecord {
    /// 0 for the first.
    pub index: usize,
    pub theta: Vec<f64>,
    pub trial: Trial,
}

/// The method's state.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub enum SearchState {
    FiniteDifference(FiniteDifferenceSearch),
    Power(PowerSearch),
    Reinforce(ReinforceSearch),
}

/// A run: the task, the method, the generator and the history.
#[derive(Debug, Clone, PartialEq)]
pub struct PolicySearch {
    task: BallInCup,
    method: SearchMethod,
    state: SearchState,
    rng: LabRng,
    seed: u64,
    rollouts: Vec<RolloutRecord>,
    first_catch: Option<usize>,
    best: Option<usize>,
    updates: usize,
    /// Indices of the rollouts of the last update.
    last_update: Vec<usize>,
    /// Indices of the rollouts since the last update.
    since_update: Vec<usize>,
}

impl PolicySearch {
    /// A run of `method` on `task` from θ_0 = the task's starting policy.
    pub fn new(
        task: BallInCup,
        method: SearchMethod,
        config: SearchConfig,
        seed: u64,
    ) -> Result<PolicySearch, SearchError> {
        let theta = task.initial_theta();
        PolicySearch::from_theta(task, method, config, seed, theta)
    }

    /// A run from a given θ_0.
    pub fn from_theta(
        task: BallInCup,
        method: SearchMethod,
        config: SearchConfig,
        seed: u64,
        theta: Vec<f64>,
    ) -> Result<PolicySearch, SearchError> {
        let (w, g) = (config.weight_exploration, config.goal_exploration);
        let ok = |v: f64| v.is_finite() && v > 0.0 && v <= 1000.0;
        if !(ok(w) && ok(g)) {
            return Err(SearchError::Exploration { weights: w, goal: g });
        }
        if theta.len() != task.dimension() {
            return Err(SearchError::Theta {
                expected: task.dimension(),
                got: theta.len(),
            });
        }
        let k = task.shape().basis_count;
        let scales: Vec<f64> = (0..theta.len()).map(|j| if j < 2 * k { w } else { g }).collect();
        let state = match method {
            SearchMethod::FiniteDifference => {
                SearchState::FiniteDifference(FiniteDifferenceSearch::new(config.finite_difference, theta, scales)?)
            }
            SearchMethod::Power => SearchState::Power(PowerSearch::new(config.power, theta, scales)?),
            SearchMethod::Reinforce => SearchState::Reinforce(ReinforceSearch::new(config.reinforce, theta, scales)?),
        };
        Ok(PolicySearch {
            task,
            method,
            state,
            rng: LabRng::new(seed),
            seed,
            rollouts: Vec::new(),
            first_catch: None,
            best: None,
            updates: 0,
            last_update: Vec::new(),
            since_update: Vec::new(),
        })
    }

    pub fn task(&self) -> &BallInCup {
        &self.task
    }
    pub fn method(&self) -> SearchMethod {
        self.method
    }
    pub fn state(&self) -> &SearchState {
        &self.state
    }
    pub fn seed(&self) -> u64 {
        self.seed
    }
    /// The current policy θ (the reference / mean the next rollouts explore around).
    pub fn theta(&self) -> &[f64] {
        match &self.state {
            SearchState::FiniteDifference(s) => s.theta(),
            SearchState::Power(s) => s.theta(),
            SearchState::Reinforce(s) => s.theta(),
        }
    }
    /// Every rollout so far.
    pub fn rollouts(&self) -> &[RolloutRecord] {
        &self.rollouts
    }
    /// J per rollout, in order: the learning curve.
    pub fn returns(&self) -> Vec<f64> {
        self.rollouts.iter().map(|r| r.trial.reward).collect()
    }
    /// The index of the first rollout that caught the ball.
    pub fn first_catch(&self) -> Option<usize> {
        self.first_catch
    }
    /// The best rollout so far (the earliest of equals).
    pub fn best(&self) -> Option<&RolloutRecord> {
        self.best.map(|i| &self.rollouts[i])
    }
    /// Updates of θ so far.
    pub fn updates(&self) -> usize {
        self.updates
    }
    /// The rollouts the last update used (finite differences: its 1 + p; PoWER: the σ best so
    /// far; REINFORCE: its batch), to draw faintly together.
    pub fn last_update_rollouts(&self) -> Vec<&RolloutRecord> {
        self.last_update.iter().map(|&i| &self.rollouts[i]).collect()
    }

    /// Runs one rollout (and the update it completes, if any).
    pub fn step_rollout(&mut self) -> &RolloutRecord {
        let index = self.rollouts.len();
        let theta = match &mut self.state {
            SearchState::FiniteDifference(s) => s.propose(&mut self.rng),
            SearchState::Power(s) => s.propose(&mut self.rng),
            SearchState::Reinforce(s) => s.propose(&mut self.rng),
        };
        let trial = self.task.score(&theta);
        let reward = trial.reward;
        self.since_update.push(index);
        let updated = match &mut self.state {
            SearchState::FiniteDifference(s) => s.observe(reward),
            SearchState::Power(s) => {
                let end = trial.crossing_time().unwrap_or(self.task.params().duration);
                s.observe(WeightedRollout {
                    index,
                    theta: theta.clone(),
                    reward,
                    weight: end * reward,
                });
                true
            }
            SearchState::Reinforce(s) => s.observe(reward),
        };
        if trial.caught && self.first_catch.is_none() {
            self.first_catch = Some(index);
        }
        if self.best.is_none_or(|b| reward > self.rollouts[b].trial.reward) {
            self.best = Some(index);
        }
        self.rollouts.push(RolloutRecord { index, theta, trial });
        if updated {
            self.updates += 1;
            self.last_update = match &self.state {
                SearchState::Power(s) => s.best().iter().map(|r| r.index).collect(),
                _ => std::mem::take(&mut self.since_update),
            };
            self.since_update.clear();
        }
        &self.rollouts[index]
    }

    /// Runs rollouts until the next update (at most `limit`); returns how many ran.
    pub fn step_update(&mut self, limit: usize) -> usize {
        let before = self.updates;
        let mut n = 0;
        while self.updates == before && n < limit {
            self.step_rollout();
            n += 1;
        }
        n
    }

    /// Runs `n` rollouts.
    pub fn train(&mut self, n: usize) {
        for _ in 0..n {
            self.step_rollout();
        }
    }
}
