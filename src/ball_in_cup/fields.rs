//! The settings of the Policy-search view as the page edits them: every
//! number with its page id, its label in the catalogue, its range (the
//! core's documented range) and its slider; the seed; and the check that
//! turns a refused value into a message in the user's words.
//!
//! A value is checked in two steps: its own range ([`FieldSpec::admits`]),
//! then the whole candidate setting, as the core checks it
//! ([`Settings::build_task`]: a string shorter than the cup is deep, a ball
//! wider than the opening, fewer finite-difference perturbations than
//! parameters). Either refusal is a [`Text`] that names the field, the value,
//! what is allowed and the value kept.

use super::demonstration::SwingDemonstration;
use super::physics::{
    CupParams, CupParamsError, MAX_ACCELERATION, MAX_DURATION, MAX_GRAVITY, MAX_LENGTH, MAX_MASS, MAX_TIME_STEP,
};
use super::primitive::{teach_in, Demonstration, PrimitiveError, BASIS_COUNT, MAX_BASIS, MIN_BASIS};
use super::reward::CatchReward;
use super::search::{SearchConfig, SearchError, ROLLOUT_BUDGET};
use super::task::{BallInCup, TaskError};
use crate::i18n::{Localize, Text};

/// A new demonstration sets the rollout's length T to its τ plus this much
/// (s), so the ball has time to come down after the primitive ends (the
/// built-in 1.6 s swing: T = 2 s, the core's default); T is then a field of
/// its own.
pub const TAIL: f64 = 0.4;
/// The most rollouts one run of the page may have (10 000 rollouts keep
/// about 3 MB of history).
pub const MAX_BUDGET: usize = 10_000;

/// An editable number.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum PsField {
    /// Rollouts per run.
    Budget,
    /// σ_w, the exploration scale of a weight (m).
    WeightExploration,
    /// PoWER's σ best rollouts.
    PowerBest,
    /// Finite differences' α.
    FdStep,
    /// Finite differences' p.
    FdPerturbations,
    /// REINFORCE's α.
    ReinforceStep,
    /// REINFORCE's batch m.
    ReinforceBatch,
    /// The reward's α (m⁻²).
    RewardAlpha,
    /// The shaping weight β.
    Shaping,
    /// g (m/s²).
    Gravity,
    /// L (m).
    StringLength,
    /// r_b (m).
    BallRadius,
    /// m (kg).
    BallMass,
    /// r_in (m).
    CupRadius,
    /// H (m).
    CupDepth,
    /// w (m).
    CupWall,
    /// e.
    Restitution,
    /// μ.
    Friction,
    /// a_max (m/s²).
    MaxAcceleration,
    /// τ_s (s), the simulation's time step.
    TimeStep,
    /// T (s), the rollout's length.
    Duration,
    /// K, basis functions per axis (the teach-in's).
    BasisCount,
}

/// How a field is shown and what it admits.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FieldSpec {
    pub field: PsField,
    /// The page's element id.
    pub id: &'static str,
    /// The label's id in the catalogue.
    pub label: &'static str,
    /// The admitted range, (min, max] when `min_open`.
    pub min: f64,
    pub max: f64,
    pub min_open: bool,
    pub whole: bool,
    /// The slider's range and step (within the admitted range).
    pub slider_min: f64,
    pub slider_max: f64,
    pub step: f64,
    /// The unit after a number in messages ("", " m", " m/s²").
    pub unit: &'static str,
}

impl FieldSpec {
    /// Whether `v` is in the field's own range.
    pub fn admits(&self, v: f64) -> bool {
        let above = if self.min_open { v > self.min } else { v >= self.min };
        v.is_finite() && above && v <= self.max && (!self.whole || v.fract() == 0.0)
    }

    /// The range as "[1, 10000]" or "(0 m, 5 m]", in the language of the message.
    pub fn range_text(&self) -> Text {
        Text::new(if self.min_open {
            "ps-range-open"
        } else {
            "ps-range-closed"
        })
        .short("min", self.min)
        .short("max", self.max)
        .arg("unit", self.unit)
    }
}

const fn spec(
    field: PsField,
    id: &'static str,
    label: &'static str,
    (min, max, min_open, whole): (f64, f64, bool, bool),
    (slider_min, slider_max, step): (f64, f64, f64),
    unit: &'static str,
) -> FieldSpec {
    FieldSpec {
        field,
        id,
        label,
        min,
        max,
        min_open,
        whole,
        slider_min,
        slider_max,
        step,
        unit,
    }
}

/// The learners' settings, in the order the page shows them.
pub const SEARCH_FIELDS: [FieldSpec; 7] = [
    spec(
        PsField::WeightExploration,
        "ps-sigma",
        "ps-field-sigma",
        (0.0, 1000.0, true, false),
        (0.1, 10.0, 0.1),
        " m",
    ),
    spec(
        PsField::PowerBest,
        "ps-power-best",
        "ps-field-power-best",
        (1.0, 1000.0, false, true),
        (1.0, 30.0, 1.0),
        "",
    ),
    spec(
        PsField::FdStep,
        "ps-fd-step",
        "ps-field-fd-step",
        (0.0, 1e6, true, false),
        (5.0, 1000.0, 5.0),
        "",
    ),
    spec(
        PsField::FdPerturbations,
        "ps-fd-p",
        "ps-field-fd-p",
        (1.0, 1000.0, false, true),
        (4.0, 120.0, 1.0),
        "",
    ),
    spec(
        PsField::ReinforceStep,
        "ps-rf-step",
        "ps-field-rf-step",
        (0.0, 1e6, true, false),
        (5.0, 1000.0, 5.0),
        "",
    ),
    spec(
        PsField::ReinforceBatch,
        "ps-rf-batch",
        "ps-field-rf-batch",
        (2.0, 1000.0, false, true),
        (2.0, 50.0, 1.0),
        "",
    ),
    spec(
        PsField::BasisCount,
        "ps-basis",
        "ps-field-basis",
        (MIN_BASIS as f64, MAX_BASIS as f64, false, true),
        (2.0, 30.0, 1.0),
        "",
    ),
];

/// The task's settings: the reward, the toy, the time step and the
/// rollout's length. The ranges are [`CupParams::validate`]'s and
/// [`CatchReward::validate`]'s (the test `the_fields_admit_what_the_core_admits`
/// holds them to it); a new demonstration sets T to τ + [`TAIL`].
pub const TASK_FIELDS: [FieldSpec; 14] = [
    spec(
        PsField::RewardAlpha,
        "ps-alpha",
        "ps-field-alpha",
        (0.0, 1e6, true, false),
        (10.0, 1000.0, 10.0),
        " m⁻²",
    ),
    spec(
        PsField::Shaping,
        "ps-shaping",
        "ps-field-shaping",
        (0.0, 1.0, false, false),
        (0.0, 1.0, 0.05),
        "",
    ),
    spec(
        PsField::Gravity,
        "ps-gravity",
        "ps-field-gravity",
        (0.0, MAX_GRAVITY, false, false),
        (0.0, 20.0, 0.01),
        " m/s²",
    ),
    spec(
        PsField::StringLength,
        "ps-string",
        "ps-field-string",
        (0.0, MAX_LENGTH, true, false),
        (0.2, 1.0, 0.01),
        " m",
    ),
    spec(
        PsField::BallRadius,
        "ps-ball-radius",
        "ps-field-ball-radius",
        (0.0, 1.0, true, false),
        (0.005, 0.05, 0.001),
        " m",
    ),
    spec(
        PsField::BallMass,
        "ps-ball-mass",
        "ps-field-ball-mass",
        (0.0, MAX_MASS, true, false),
        (0.005, 0.2, 0.001),
        " kg",
    ),
    spec(
        PsField::CupRadius,
        "ps-cup",
        "ps-field-cup",
        (0.0, 1.0, true, false),
        (0.02, 0.15, 0.005),
        " m",
    ),
    spec(
        PsField::CupDepth,
        "ps-cup-depth",
        "ps-field-cup-depth",
        (0.0, 1.0, true, false),
        (0.03, 0.3, 0.005),
        " m",
    ),
    spec(
        PsField::CupWall,
        "ps-cup-wall",
        "ps-field-cup-wall",
        (0.0, 0.1, true, false),
        (0.001, 0.02, 0.001),
        " m",
    ),
    spec(
        PsField::Restitution,
        "ps-restitution",
        "ps-field-restitution",
        (0.0, 1.0, false, false),
        (0.0, 1.0, 0.05),
        "",
    ),
    spec(
        PsField::Friction,
        "ps-friction",
        "ps-field-friction",
        (0.0, 1.0, false, false),
        (0.0, 1.0, 0.05),
        "",
    ),
    spec(
        PsField::MaxAcceleration,
        "ps-accel",
        "ps-field-accel",
        (0.0, MAX_ACCELERATION, true, false),
        (5.0, 100.0, 1.0),
        " m/s²",
    ),
    spec(
        PsField::TimeStep,
        "ps-time-step",
        "ps-field-time-step",
        (0.0, MAX_TIME_STEP, true, false),
        (0.0001, 0.005, 0.0001),
        " s",
    ),
    spec(
        PsField::Duration,
        "ps-duration",
        "ps-field-duration",
        (0.0, MAX_DURATION, true, false),
        (0.5, 10.0, 0.01),
        " s",
    ),
];

/// The rollout budget (a whole-number field of its own).
pub const BUDGET_FIELD: FieldSpec = spec(
    PsField::Budget,
    "ps-budget",
    "ps-field-budget",
    (1.0, MAX_BUDGET as f64, false, true),
    (1.0, MAX_BUDGET as f64, 1.0),
    "",
);

impl PsField {
    pub fn spec(self) -> &'static FieldSpec {
        SEARCH_FIELDS
            .iter()
            .chain(TASK_FIELDS.iter())
            .find(|s| s.field == self)
            .unwrap_or(&BUDGET_FIELD)
    }
}

/// Everything a run depends on, apart from the starting demonstration.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Settings {
    /// The toy, with τ_s and T (a new demonstration sets T to τ + [`TAIL`]:
    /// [`Settings::with_duration_for`]).
    pub physics: CupParams,
    pub reward: CatchReward,
    pub search: SearchConfig,
    /// K of the teach-in.
    pub basis_count: usize,
    pub seed: u64,
    /// Rollouts per run.
    pub budget: usize,
}

impl Default for Settings {
    fn default() -> Self {
        Settings {
            physics: CupParams::default(),
            reward: CatchReward::default(),
            search: SearchConfig::default(),
            basis_count: BASIS_COUNT,
            seed: 0,
            budget: ROLLOUT_BUDGET,
        }
    }
}

/// The built-in demonstration (the default starting policy's recording).
pub fn built_in_demonstration() -> Demonstration {
    SwingDemonstration::default().record()
}

impl Settings {
    /// The number of policy parameters, 2K.
    pub fn dimension(&self) -> usize {
        2 * self.basis_count
    }

    /// The value of `field`.
    pub fn get(&self, field: PsField) -> f64 {
        let s = &self.search;
        match field {
            PsField::Budget => self.budget as f64,
            PsField::WeightExploration => s.weight_exploration,
            PsField::PowerBest => s.power.best_rollouts as f64,
            PsField::FdStep => s.finite_difference.step_size,
            PsField::FdPerturbations => s.finite_difference.perturbations_for(self.dimension()) as f64,
            PsField::ReinforceStep => s.reinforce.step_size,
            PsField::ReinforceBatch => s.reinforce.batch as f64,
            PsField::RewardAlpha => self.reward.alpha,
            PsField::Shaping => self.reward.shaping,
            PsField::Gravity => self.physics.gravity,
            PsField::StringLength => self.physics.string_length,
            PsField::BallRadius => self.physics.ball_radius,
            PsField::BallMass => self.physics.ball_mass,
            PsField::CupRadius => self.physics.cup_inner_radius,
            PsField::CupDepth => self.physics.cup_depth,
            PsField::CupWall => self.physics.cup_wall,
            PsField::Restitution => self.physics.restitution,
            PsField::Friction => self.physics.contact_friction,
            PsField::MaxAcceleration => self.physics.max_hand_acceleration,
            PsField::TimeStep => self.physics.time_step,
            PsField::Duration => self.physics.duration,
            PsField::BasisCount => self.basis_count as f64,
        }
    }

    /// A copy with `field` = `v` (`v` admitted by the field's spec).
    pub fn with(&self, field: PsField, v: f64) -> Settings {
        let mut c = *self;
        let whole = v.max(0.0) as usize;
        let s = &mut c.search;
        match field {
            PsField::Budget => c.budget = whole,
            PsField::WeightExploration => s.weight_exploration = v,
            PsField::PowerBest => s.power.best_rollouts = whole,
            PsField::FdStep => s.finite_difference.step_size = v,
            // p = n is stored as "n" (0), so it follows K.
            PsField::FdPerturbations => {
                s.finite_difference.perturbations = if whole == self.dimension() { 0 } else { whole }
            }
            PsField::ReinforceStep => s.reinforce.step_size = v,
            PsField::ReinforceBatch => s.reinforce.batch = whole,
            PsField::RewardAlpha => c.reward.alpha = v,
            PsField::Shaping => c.reward.shaping = v,
            PsField::Gravity => c.physics.gravity = v,
            PsField::StringLength => c.physics.string_length = v,
            PsField::BallRadius => c.physics.ball_radius = v,
            PsField::BallMass => c.physics.ball_mass = v,
            PsField::CupRadius => c.physics.cup_inner_radius = v,
            PsField::CupDepth => c.physics.cup_depth = v,
            PsField::CupWall => c.physics.cup_wall = v,
            PsField::Restitution => c.physics.restitution = v,
            PsField::Friction => c.physics.contact_friction = v,
            PsField::MaxAcceleration => c.physics.max_hand_acceleration = v,
            PsField::TimeStep => c.physics.time_step = v,
            PsField::Duration => c.physics.duration = v,
            PsField::BasisCount => c.basis_count = whole,
        }
        c
    }

    /// These settings with the rollout's length T = τ + [`TAIL`] of `demo`
    /// (what a new demonstration sets).
    pub fn with_duration_for(&self, demo: &Demonstration) -> Settings {
        let mut c = *self;
        c.physics.duration = demo.duration() + TAIL;
        c
    }

    /// The task these settings make from `demo`: the toy (with its τ_s and
    /// T), the reward, and the teach-in of `demo` with K basis functions per
    /// axis as the starting policy; and the search settings checked against
    /// its 2K parameters. The command line's [`super::setup::TaskSetup::build`]
    /// makes the same task from the run file ([`super::run_file`]).
    pub fn build_task(&self, demo: &Demonstration) -> Result<BallInCup, SettingsError> {
        demo.validate().map_err(SettingsError::Primitive)?;
        let physics = self.physics;
        physics.validate().map_err(SettingsError::Physics)?;
        self.reward.validate().map_err(SettingsError::Physics)?;
        let primitive = teach_in(demo, self.basis_count, false, physics.time_step).map_err(SettingsError::Primitive)?;
        let task = BallInCup::new(physics, self.reward, primitive).map_err(|e| match e {
            TaskError::Params(p) => SettingsError::Physics(p),
            TaskError::Primitive(p) => SettingsError::Primitive(p),
        })?;
        let s = &self.search;
        s.finite_difference
            .validate(task.dimension())
            .and(s.power.validate())
            .and(s.reinforce.validate())
            .map_err(SettingsError::Search)?;
        let ok = |v: f64| v.is_finite() && v > 0.0 && v <= 1000.0;
        if !ok(s.weight_exploration) {
            return Err(SettingsError::Search(SearchError::Exploration {
                weights: s.weight_exploration,
                goal: s.goal_exploration,
            }));
        }
        Ok(task)
    }
}

/// Why a setting (or a demonstration) could not make a task.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum SettingsError {
    Physics(CupParamsError),
    Primitive(PrimitiveError),
    Search(SearchError),
}

impl crate::i18n::Localize for SettingsError {
    fn text(&self) -> Text {
        match self {
            SettingsError::Physics(e) => e.text(),
            SettingsError::Primitive(e) => e.text(),
            SettingsError::Search(e) => e.text(),
        }
    }
}

crate::english_display!(SettingsError);

/// The message for refusing `value` for `field` (keeping `kept`): the
/// field's own range, or the core's reason for the candidate settings.
pub fn refusal(field: PsField, value: f64, kept: f64, reason: Option<&SettingsError>) -> Text {
    let spec = field.spec();
    let label = Text::new(spec.label);
    let base = |id: &'static str| {
        Text::new(id)
            .arg("label", label.clone())
            .short("value", value)
            .short("kept", kept)
            .arg("unit", spec.unit)
    };
    match reason {
        Some(SettingsError::Physics(CupParamsError::StringTooShort { needed, .. })) => {
            base("ps-refused-string-short").short("needed", *needed)
        }
        Some(SettingsError::Physics(CupParamsError::BallTooBig { ball_radius, .. })) => {
            base("ps-refused-ball-big").short("ball", *ball_radius)
        }
        Some(SettingsError::Search(SearchError::Perturbations { dimension, .. })) => {
            base("ps-refused-perturbations").arg("n", *dimension)
        }
        Some(other) => base("ps-refused-reason").arg("reason", other.text()),
        None => base("ps-refused").arg("range", spec.range_text()),
    }
}
