//! The Policy search view's run file: everything that defines the view's
//! runs, written as the command line's parameter file ([`TaskSetup`], its
//! format in [`super::setup`]), so that
//!
//! ```text
//! rl-lab ball-in-cup train --learner power --params ball-in-cup-run-seed-0.json --format json
//! ```
//!
//! prints the returns the page showed for PoWER (and the same for the other
//! learners). The file holds the toy with its time step τ_s and rollout
//! length T (`physics`), the reward, the demonstration the starting policy
//! was fitted to (the student's, or the built-in one) with K
//! (`basis_count`), and `search`: the seed, the learners that took part,
//! their settings, the rollout budget and the rollouts run so far.
//!
//! Both faces build the task the same way: the page with
//! [`Settings::build_task`], the command line with [`TaskSetup::build`]
//! (the teach-in of `demonstration` with K and τ_s, on the file's toy); the
//! test `the_run_file_builds_the_page_s_task_and_replays_its_runs` holds them
//! together.
//!
//! The page reads back only what it can show: a demonstration (not a
//! `primitive` or a `theta`, which only the command line runs), the goal
//! not learnt. Any other file is refused with the reason
//! ([`RunFileError`]) and the view is left as it was.

use super::fields::{built_in_demonstration, Settings, SettingsError, MAX_BUDGET};
use super::primitive::{Demonstration, BASIS_COUNT};
use super::search::{SearchMethod, ROLLOUT_BUDGET};
use super::setup::{SearchSetup, SetupError, TaskSetup, SETUP_VERSION};
use super::task::BallInCup;
use crate::i18n::{Localize, Text};

/// The learners a file that names none brings (the view's default).
pub const DEFAULT_LEARNERS: [SearchMethod; 2] = [SearchMethod::Power, SearchMethod::FiniteDifference];

/// Why the view refused a run file (words: `error-run-*` in `static/i18n/*/errors.ftl`).
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum RunFileError {
    /// Not a parameter file: bad JSON, an unknown field, another version.
    Setup(#[from] SetupError),
    /// The file gives a `primitive`: the view starts from a demonstration.
    Primitive,
    /// The file gives a `theta` to start from.
    Theta,
    /// The file learns the goal (`learn_goal`).
    LearnGoal,
    /// The rollout budget is outside [1, [`MAX_BUDGET`]].
    Budget(usize),
    /// The settings and the demonstration make no task.
    Settings(SettingsError),
}

impl Localize for RunFileError {
    fn text(&self) -> Text {
        match self {
            RunFileError::Setup(e) => e.text(),
            RunFileError::Primitive => Text::new("error-run-primitive"),
            RunFileError::Theta => Text::new("error-run-theta"),
            RunFileError::LearnGoal => Text::new("error-run-learn-goal"),
            RunFileError::Budget(n) => Text::new("error-run-budget").arg("budget", *n).arg("max", MAX_BUDGET),
            RunFileError::Settings(e) => e.text(),
        }
    }
}

crate::english_display!(RunFileError);

/// What the view takes from a run file.
#[derive(Debug, Clone, PartialEq)]
pub struct ViewRun {
    pub settings: Settings,
    pub demonstration: Demonstration,
    /// In the order of [`SearchMethod::ALL`], at least one.
    pub methods: Vec<SearchMethod>,
    /// The task `settings` make from `demonstration`.
    pub task: BallInCup,
}

/// The run file of the view's setup; `rollouts` is how many rollouts each
/// learner has run in this setup (None when it has no runs of it).
pub fn write(
    settings: &Settings,
    demonstration: &Demonstration,
    methods: &[SearchMethod],
    rollouts: Option<usize>,
) -> TaskSetup {
    TaskSetup {
        version: Some(SETUP_VERSION),
        physics: settings.physics,
        reward: settings.reward,
        primitive: None,
        demonstration: Some(demonstration.clone()),
        basis_count: Some(settings.basis_count),
        learn_goal: false,
        theta: None,
        search: Some(SearchSetup {
            seed: settings.seed,
            learners: methods.to_vec(),
            budget: Some(settings.budget),
            rollouts,
            config: settings.search,
        }),
    }
}

/// Reads a run file (or any parameter file the view can show), checked as
/// the view checks its settings.
pub fn read(text: &str) -> Result<ViewRun, RunFileError> {
    let setup = TaskSetup::from_json(text)?;
    from_setup(&setup)
}

/// What the view takes from a parsed file.
pub fn from_setup(setup: &TaskSetup) -> Result<ViewRun, RunFileError> {
    if setup.primitive.is_some() {
        return Err(RunFileError::Primitive);
    }
    if setup.theta.is_some() {
        return Err(RunFileError::Theta);
    }
    if setup.learn_goal {
        return Err(RunFileError::LearnGoal);
    }
    let search = setup.search_or_default();
    let budget = search.budget.or(search.rollouts).unwrap_or(ROLLOUT_BUDGET);
    if !(1..=MAX_BUDGET).contains(&budget) {
        return Err(RunFileError::Budget(budget));
    }
    let methods: Vec<SearchMethod> = if search.learners.is_empty() {
        DEFAULT_LEARNERS.to_vec()
    } else {
        SearchMethod::ALL
            .into_iter()
            .filter(|m| search.learners.contains(m))
            .collect()
    };
    let settings = Settings {
        physics: setup.physics,
        reward: setup.reward,
        search: search.config,
        basis_count: setup.basis_count.unwrap_or(BASIS_COUNT),
        seed: search.seed,
        budget,
    };
    let demonstration = setup.demonstration.clone().unwrap_or_else(built_in_demonstration);
    let task = settings.build_task(&demonstration).map_err(RunFileError::Settings)?;
    Ok(ViewRun {
        settings,
        demonstration,
        methods,
        task,
    })
}
