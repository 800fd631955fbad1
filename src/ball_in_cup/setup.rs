//! The parameter file of `rl-lab ball-in-cup … --params FILE.json`, which is
//! also the run file the Policy search view downloads and loads ("Download
//! the run (JSON)", [`super::run_file`]): every part optional, the defaults
//! filling in.
//!
//! ```json
//! {
//!   "version": 1,
//!   "physics": { "string_length": 0.4, "time_step": 0.001, "duration": 2.0, … },
//!   "reward": { "alpha": 100.0, "shaping": 0.0 },
//!   "primitive": { "shape": { "duration": 1.6, "basis_count": 10,
//!                             "start": { "x": 0.0, "y": 0.0 }, "learn_goal": false },
//!                  "weights_x": [ … K numbers … ], "weights_y": [ … ],
//!                  "goal": { "x": -0.2, "y": 0.35 } },
//!   "demonstration": { "times": [0.0, 0.01, …], "positions": [{ "x": 0.0, "y": 0.0 }, …] },
//!   "basis_count": 10,
//!   "learn_goal": false,
//!   "theta": [ … 2K (or 2K + 2) numbers … ],
//!   "search": { "seed": 0, "learners": ["power", "finite-difference"], "budget": 200, "rollouts": 12,
//!               "config": { "weight_exploration": 2.0, "power": { "best_rollouts": 5 }, … } }
//! }
//! ```
//!
//! - `version`: the format's version, [`SETUP_VERSION`]; a file without one
//!   is read as this version, a file with another is refused
//!   ([`SetupError::Version`]).
//!
//! - `physics`: any fields of [`CupParams`] (SI units: m, kg, s); the others
//!   keep their defaults. `reward`: α (m⁻²) and the shaping weight β.
//! - The starting policy is `primitive` if given, else the teach-in of
//!   `demonstration` (with `basis_count` K, default 10, and `learn_goal`),
//!   else the built-in demonstration. Giving both is an error.
//! - `theta`, if given, is the θ to run (`simulate`) or to start from
//!   (`train`), in the order (w_x,1 … w_x,K, w_y,1 … w_y,K[, g_x, g_y]);
//!   e.g. the `params` that `rl-lab ball-in-cup train` prints.
//! - `search` ([`SearchSetup`]), what `train` runs: the seed (`--seed`
//!   overrides it), the learners' settings [`SearchConfig`] (any of its
//!   fields), and the rollouts per learner (`--rollouts` overrides them;
//!   else `rollouts`, the number the page had run when it wrote the file,
//!   else `budget`, else [`ROLLOUT_BUDGET`]). `learners` and `budget` are
//!   the page's (which learners took part, its rollout budget).
//!
//! Unknown fields are errors (a misspelt name is not silently ignored).

use super::demonstration::default_primitive;
use super::physics::CupParams;
use super::primitive::{teach_in, Demonstration, MotorPrimitive, BASIS_COUNT};
use super::reward::CatchReward;
use super::search::{SearchConfig, SearchMethod, ROLLOUT_BUDGET};
use super::task::{BallInCup, TaskError};
use serde::{Deserialize, Serialize};
use thiserror::Error;

/// The version of the file format this code writes and reads.
pub const SETUP_VERSION: u64 = 1;

/// The parameter file.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TaskSetup {
    /// [`SETUP_VERSION`] in a file the page writes; absent in a hand-written one.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub version: Option<u64>,
    #[serde(default)]
    pub physics: CupParams,
    #[serde(default)]
    pub reward: CatchReward,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub primitive: Option<MotorPrimitive>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub demonstration: Option<Demonstration>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub basis_count: Option<usize>,
    #[serde(default)]
    pub learn_goal: bool,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub theta: Option<Vec<f64>>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub search: Option<SearchSetup>,
}

/// What a training run takes besides the task: the seed, the learners'
/// settings and how many rollouts.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SearchSetup {
    #[serde(default)]
    pub seed: u64,
    /// The learners that took part (the page's; `train` runs the one `--learner` names).
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub learners: Vec<SearchMethod>,
    /// The page's rollout budget per learner.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub budget: Option<usize>,
    /// The rollouts per learner the page had run when it wrote the file.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub rollouts: Option<usize>,
    #[serde(default)]
    pub config: SearchConfig,
}

impl SearchSetup {
    /// The rollouts to run: `rollouts`, else `budget`, else [`ROLLOUT_BUDGET`].
    pub fn rollouts_to_run(&self) -> usize {
        self.rollouts.or(self.budget).unwrap_or(ROLLOUT_BUDGET)
    }
}

/// Why a parameter file was rejected.
#[derive(Debug, Error, Clone, PartialEq)]
pub enum SetupError {
    /// serde_json's message (English: it names the file's fields and lines).
    Json(String),
    /// The file's `version` is not [`SETUP_VERSION`].
    Version(u64),
    PrimitiveAndDemonstration,
    Task(#[from] TaskError),
}

impl crate::i18n::Localize for SetupError {
    fn text(&self) -> crate::i18n::Text {
        use crate::i18n::Text;
        match self {
            SetupError::Json(e) => Text::new("error-setup-json").arg("error", e.as_str()),
            SetupError::Version(v) => Text::new("error-setup-version")
                .arg("version", *v)
                .arg("supported", SETUP_VERSION),
            SetupError::PrimitiveAndDemonstration => Text::new("error-setup-both"),
            SetupError::Task(e) => e.text(),
        }
    }
}

crate::english_display!(SetupError);

impl TaskSetup {
    /// Reads a file: its version first (a newer file's new fields are not
    /// reported as unknown), then every field (read from the text again, so
    /// that an error names its line and column).
    pub fn from_json(text: &str) -> Result<TaskSetup, SetupError> {
        let value: serde_json::Value = serde_json::from_str(text).map_err(|e| SetupError::Json(e.to_string()))?;
        if let Some(v) = value.get("version").and_then(serde_json::Value::as_u64) {
            if v != SETUP_VERSION {
                return Err(SetupError::Version(v));
            }
        }
        serde_json::from_str(text).map_err(|e| SetupError::Json(e.to_string()))
    }

    /// The file as the page writes it (pretty-printed, every number exact).
    pub fn to_json(&self) -> String {
        // Plain numbers, strings and lists cannot fail to serialise.
        serde_json::to_string_pretty(self).unwrap_or_default()
    }

    /// The seed, the learners' settings and the rollouts of `search`, or the defaults.
    pub fn search_or_default(&self) -> SearchSetup {
        self.search.clone().unwrap_or_default()
    }

    /// The task and the θ to use (the file's `theta`, else the starting policy's).
    pub fn build(&self) -> Result<(BallInCup, Vec<f64>), SetupError> {
        self.physics.validate().map_err(TaskError::from)?;
        let initial = match (&self.primitive, &self.demonstration) {
            (Some(_), Some(_)) => return Err(SetupError::PrimitiveAndDemonstration),
            (Some(p), None) => p.clone(),
            (None, Some(d)) => teach_in(
                d,
                self.basis_count.unwrap_or(BASIS_COUNT),
                self.learn_goal,
                self.physics.time_step,
            )
            .map_err(TaskError::from)?,
            (None, None) => {
                let mut p = default_primitive(&self.physics);
                if self.learn_goal {
                    p.shape.learn_goal = true;
                }
                p
            }
        };
        let task = BallInCup::new(self.physics, self.reward, initial)?;
        let theta = match &self.theta {
            Some(t) => {
                task.primitive(t)?;
                t.clone()
            }
            None => task.initial_theta(),
        };
        Ok((task, theta))
    }
}
