//! The parameter file of `rl-lab ball-in-cup … --params FILE.json` (and what
//! a UI exports and imports): every part optional, the defaults filling in.
//!
//! ```json
//! {
//!   "physics": { "string_length": 0.4, "time_step": 0.001, "duration": 2.0, … },
//!   "reward": { "alpha": 100.0, "shaping": 0.0 },
//!   "primitive": { "shape": { "duration": 1.6, "basis_count": 10,
//!                             "start": { "x": 0.0, "y": 0.0 }, "learn_goal": false },
//!                  "weights_x": [ … K numbers … ], "weights_y": [ … ],
//!                  "goal": { "x": -0.2, "y": 0.35 } },
//!   "demonstration": { "times": [0.0, 0.01, …], "positions": [{ "x": 0.0, "y": 0.0 }, …] },
//!   "basis_count": 10,
//!   "learn_goal": false,
//!   "theta": [ … 2K (or 2K + 2) numbers … ]
//! }
//! ```
//!
//! - `physics`: any fields of [`CupParams`] (SI units: m, kg, s); the others
//!   keep their defaults. `reward`: α (m⁻²) and the shaping weight β.
//! - The starting policy is `primitive` if given, else the teach-in of
//!   `demonstration` (with `basis_count` K, default 10, and `learn_goal`),
//!   else the built-in demonstration. Giving both is an error.
//! - `theta`, if given, is the θ to run (`simulate`) or to start from
//!   (`train`), in the order (w_x,1 … w_x,K, w_y,1 … w_y,K[, g_x, g_y]);
//!   e.g. the `params` that `rl-lab ball-in-cup train` prints.
//!
//! Unknown fields are errors (a misspelt name is not silently ignored).

use super::demonstration::default_primitive;
use super::physics::CupParams;
use super::primitive::{teach_in, Demonstration, MotorPrimitive, BASIS_COUNT};
use super::reward::CatchReward;
use super::task::{BallInCup, TaskError};
use serde::{Deserialize, Serialize};
use thiserror::Error;

/// The parameter file.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TaskSetup {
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
}

/// Why a parameter file was rejected.
#[derive(Debug, Error, Clone, PartialEq)]
pub enum SetupError {
    /// serde_json's message (English: it names the file's fields and lines).
    Json(String),
    PrimitiveAndDemonstration,
    Task(#[from] TaskError),
}

impl crate::i18n::Localize for SetupError {
    fn text(&self) -> crate::i18n::Text {
        use crate::i18n::Text;
        match self {
            SetupError::Json(e) => Text::new("error-setup-json").arg("error", e.as_str()),
            SetupError::PrimitiveAndDemonstration => Text::new("error-setup-both"),
            SetupError::Task(e) => e.text(),
        }
    }
}

crate::english_display!(SetupError);

impl TaskSetup {
    pub fn from_json(text: &str) -> Result<TaskSetup, SetupError> {
        serde_json::from_str(text).map_err(|e| SetupError::Json(e.to_string()))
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
