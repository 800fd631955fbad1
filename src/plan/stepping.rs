//! Stepping through an algorithm in the Plan view: the choice of algorithm,
//! the [`Lecture`] that runs it one sweep or one state at a time, Run at a
//! rate, the history slider, and the words for what a step did.

use super::problem::Problem;
use crate::gridworld::coords::CoordStyle;
use crate::gridworld::{GridModel, Gridworld, Params};
use crate::i18n::Text;
use crate::solve::lecture::{Algorithm, Lecture, Phase, StepEvent};
use crate::solve::{Policy, SweepMode};

/// Run speeds, sweeps per second.
pub const MIN_SPEED: f64 = 1.0;
pub const MAX_SPEED: f64 = 60.0;
/// At most this many sweeps per animation frame while running (a slow
/// frame does not slow the run, a stalled page does not flood it).
pub const MAX_SWEEPS_PER_FRAME: usize = 8;

/// The stepping algorithms offered.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum StepChoice {
    ValueIteration,
    ValueIterationInPlace,
    EvaluateOptimal,
    EvaluateRandom,
    EvaluateCustom,
    PolicyIteration,
    PrioritizedSweeping,
}

impl StepChoice {
    pub const ALL: [StepChoice; 7] = [
        StepChoice::ValueIteration,
        StepChoice::ValueIterationInPlace,
        StepChoice::PolicyIteration,
        StepChoice::EvaluateOptimal,
        StepChoice::EvaluateRandom,
        StepChoice::EvaluateCustom,
        StepChoice::PrioritizedSweeping,
    ];
    pub fn id(self) -> &'static str {
        match self {
            StepChoice::ValueIteration => "value-iteration",
            StepChoice::ValueIterationInPlace => "value-iteration-in-place",
            StepChoice::EvaluateOptimal => "evaluate-optimal",
            StepChoice::EvaluateRandom => "evaluate-random",
            StepChoice::EvaluateCustom => "evaluate-custom",
            StepChoice::PolicyIteration => "policy-iteration",
            StepChoice::PrioritizedSweeping => "prioritized-sweeping",
        }
    }
    /// The catalogue id of its name.
    pub fn label(self) -> &'static str {
        match self {
            StepChoice::ValueIteration => "step-value-iteration",
            StepChoice::ValueIterationInPlace => "step-value-iteration-in-place",
            StepChoice::EvaluateOptimal => "step-evaluate-optimal",
            StepChoice::EvaluateRandom => "step-evaluate-random",
            StepChoice::EvaluateCustom => "step-evaluate-custom",
            StepChoice::PolicyIteration => "step-policy-iteration",
            StepChoice::PrioritizedSweeping => "step-prioritized-sweeping",
        }
    }
    pub fn parse(id: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|c| c.id() == id)
    }
    pub fn is_evaluation(self) -> bool {
        matches!(
            self,
            StepChoice::EvaluateOptimal | StepChoice::EvaluateRandom | StepChoice::EvaluateCustom
        )
    }
    /// The arrows drawn are the policy being evaluated or improved (not the
    /// greedy policy of the values).
    pub fn shows_policy(self) -> bool {
        (self.is_evaluation() && self != StepChoice::EvaluateRandom) || self == StepChoice::PolicyIteration
    }
    /// The lecture of this algorithm on the problem's model from U = 0 (the
    /// evaluations start from the greedy policy of U*: a solve under way is
    /// finished for them).
    pub fn lecture(self, problem: &mut Problem) -> Lecture<Params> {
        let algorithm = match self {
            StepChoice::ValueIteration => Algorithm::ValueIteration(SweepMode::Synchronous),
            StepChoice::ValueIterationInPlace => Algorithm::ValueIteration(SweepMode::InPlace),
            StepChoice::EvaluateOptimal | StepChoice::EvaluateCustom => {
                Algorithm::PolicyEvaluation(Policy::Deterministic(problem.settled().greedy.action.clone()))
            }
            StepChoice::EvaluateRandom => Algorithm::PolicyEvaluation(Policy::UniformRandom),
            StepChoice::PolicyIteration => Algorithm::PolicyIteration,
            StepChoice::PrioritizedSweeping => Algorithm::PrioritizedSweeping,
        };
        Lecture::new(&*problem.model, algorithm)
    }
}

/// Solve instantly, or step through an algorithm.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Mode {
    Live,
    Step(StepChoice),
}

impl Mode {
    pub fn choice(self) -> Option<StepChoice> {
        match self {
            Mode::Step(c) => Some(c),
            Mode::Live => None,
        }
    }
    pub fn id(self) -> &'static str {
        match self {
            Mode::Live => "live",
            Mode::Step(c) => c.id(),
        }
    }
}

/// One stepping action.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum StepKind {
    /// One sweep (policy iteration: the next phase).
    Sweep,
    /// One state's backup.
    State,
    /// Undo the last step.
    Back,
    /// Policy iteration: the exact evaluation.
    Evaluate,
    /// Policy iteration: the improvement.
    Improve,
}

/// When a run started at its speed, and the sweeps done since.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RunClock {
    pub started_ms: f64,
    pub sweeps: usize,
}

/// The stepping state.
#[derive(Debug, Clone)]
pub struct Stepping {
    pub mode: Mode,
    pub lecture: Lecture<Params>,
    pub running: bool,
    /// Sweeps per second while running.
    pub speed: f64,
    pub run_clock: Option<RunClock>,
    /// The history slider's position: `None` shows the live values.
    pub history_view: Option<usize>,
    /// What the last step did, in words (empty before the first).
    pub last_event: Text,
}

impl Stepping {
    pub fn new(lecture: Lecture<Params>) -> Stepping {
        Stepping {
            mode: Mode::Live,
            lecture,
            running: false,
            speed: 5.0,
            run_clock: None,
            history_view: None,
            last_event: Text::empty(),
        }
    }

    /// Runs one stepping action on the lecture and says what it did.
    pub fn step(&mut self, kind: StepKind, grid: &Gridworld, model: &GridModel, coords: CoordStyle) {
        let params = *grid.params();
        self.history_view = None;
        if kind == StepKind::Back {
            self.last_event = Text::new(if self.lecture.back() {
                "event-undone"
            } else {
                "event-at-start"
            });
            return;
        }
        // Policy iteration ends when an improvement changes no action: the
        // policy is optimal, and another phase would only repeat it.
        let policy_iteration = self.mode == Mode::Step(StepChoice::PolicyIteration);
        // Evaluate and Improve are policy iteration's phases: another
        // algorithm has none (an exact evaluation of no policy would replace
        // its values, under a status that may say "converged").
        if !policy_iteration && matches!(kind, StepKind::Evaluate | StepKind::Improve) {
            return;
        }
        if policy_iteration && self.lecture.is_converged() && kind != StepKind::State {
            self.running = false;
            self.last_event = Text::new("event-pi-done");
            return;
        }
        let result = match kind {
            StepKind::Evaluate => self.lecture.evaluate(model, &params),
            StepKind::Improve => Ok(self.lecture.improve(model, &params)),
            StepKind::State => Ok(self.lecture.step_state(model, &params)),
            _ => self.lecture.step(model, &params),
        };
        self.last_event = match result {
            Err(e) => {
                self.running = false;
                Text::new("event-cannot-step").arg("error", crate::i18n::Localize::text(&e))
            }
            Ok(StepEvent::State {
                state,
                old,
                new,
                sweep_done,
            }) => {
                let (r, c) = grid.position(state);
                Text::new(if sweep_done {
                    "event-state-sweep-done"
                } else {
                    "event-state"
                })
                .arg("cell", coords.format(grid, r, c))
                .num("old", old, 4)
                .num("new", new, 4)
            }
            Ok(StepEvent::Sweep { residual }) => Text::new("event-sweep")
                .arg("k", self.lecture.sweeps())
                .num("residual", residual, 4),
            Ok(StepEvent::Evaluated) => Text::new("event-evaluated"),
            Ok(StepEvent::Improved { changed }) => {
                if changed.is_empty() {
                    Text::new("event-improved-optimal")
                } else {
                    Text::new("event-improved").arg("n", changed.len())
                }
            }
            Ok(StepEvent::Converged) => Text::new("event-converged"),
            Ok(StepEvent::OutOfTurn { next: Phase::Evaluate }) => Text::new("event-evaluate-first"),
            Ok(StepEvent::OutOfTurn { next: Phase::Improve }) => Text::new("event-improve-next"),
        };
    }

    /// The sweeps a run owes at `now_ms` (at most [`MAX_SWEEPS_PER_FRAME`]),
    /// counting from the run's first frame.
    pub fn sweeps_due(&mut self, now_ms: f64) -> usize {
        let clock = *self.run_clock.get_or_insert(RunClock {
            started_ms: now_ms,
            sweeps: 0,
        });
        let due = ((now_ms - clock.started_ms).max(0.0) / 1000.0 * self.speed).floor() as usize + 1;
        due.saturating_sub(clock.sweeps).min(MAX_SWEEPS_PER_FRAME)
    }

    /// The status line, e.g. "Value iteration (synchronous) — sweep 7, max |ΔU| = 0.0132".
    pub fn status(&self) -> Text {
        let lecture = &self.lecture;
        let name = self.mode.choice().map(|c| c.label()).unwrap_or("plan-live");
        let residual = lecture.residual();
        let part = |on: bool, t: Text| if on { t } else { Text::empty() };
        let phase = match lecture.phase() {
            Phase::Evaluate => "status-next-evaluate",
            Phase::Improve => "status-next-improve",
        };
        let pi = self.mode == Mode::Step(StepChoice::PolicyIteration);
        let line = if pi {
            // Its phases, not sweeps: an improvement is no sweep of U.
            Text::new("status-line-pi")
                .arg("evaluations", lecture.evaluations())
                .arg("improvements", lecture.improvements())
        } else {
            Text::new("status-line").arg("k", lecture.sweeps())
        };
        line.arg("name", Text::new(name))
            .arg(
                "residual",
                part(
                    residual.is_finite(),
                    Text::new("status-residual").num("residual", residual, 4),
                ),
            )
            .arg("mid", part(lecture.mid_sweep(), Text::new("status-mid-sweep")))
            .arg("phase", part(pi && !lecture.is_converged(), Text::new(phase)))
            .arg("converged", part(lecture.is_converged(), Text::new("status-converged")))
            .arg(
                "history",
                match self.history_view {
                    Some(i) => Text::new("status-history").arg("k", i + 1),
                    None => Text::empty(),
                },
            )
    }
}
