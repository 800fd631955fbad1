//! Exercises that check themselves: a question about one cell's Bellman
//! update, the student's number, and a diagnosis of what went wrong.
//!
//! **Question kinds** ([`Question`], on any layout, parameters and reward
//! convention — see [`crate::gridworld`] for the two conventions):
//! - U_k(s) after k synchronous sweeps of value iteration from U₀ = 0,
//!   U_k(s) = max_a Σ_{s'} P(s'|s,a) [r(s,a,s') + γ U_{k−1}(s')];
//! - Q_k(s, a) = Σ_{s'} P(s'|s,a) [r(s,a,s') + γ U_{k−1}(s')], the action's
//!   value in sweep k (so U_k(s) = max_a Q_k(s, a));
//! - U^π_k(s) (iterative evaluation of a policy from U^π₀ = 0, with π
//!   optimal, uniform random or given arrows) or the exact U^π(s);
//! - the greedy action π(s) = argmax_a Q(s, a) read from U_k (the arrow
//!   drawn after sweep k) or from U*;
//! - U*(s) (and Q*(s, a)), the fixed point.
//!
//! **Checking.** An answer within the question's tolerance (default half a
//! unit of its last decimal) of the expected value is `correct`. Otherwise
//! the engine names the typical mistakes ([`Diagnosis`]) whose number the
//! answer matches (within the same tolerance), reporting all of them when
//! several give the same number, and `unknown` when none does. Each mistake
//! is applied to the update that was asked — sweep k computed from the
//! *correct* U_{k−1} — except `wrong_sweep` (the correct value of sweep k − 1
//! or k + 1) and `in_place` (k in-place sweeps, row by row from the top left,
//! instead of synchronous ones), which are about the values used. At the
//! fixed point a mistake is tried both in the cell's own equation (the other
//! utilities correct) and throughout (the fixed point of the altered model).
//! A mistake whose number equals the correct one (no_noise when n = 0) can
//! never be diagnosed. Every verdict carries the explanation of its
//! diagnoses and the correct update worked out term by term
//! ([`worked::WorkedUpdate`], the notes' notation).
//!
//! **Puzzles** ([`puzzle`]): CS188's DiscountGrid and BridgeGrid questions
//! ("prefer the close exit, risking the cliff", "cross the bridge", …),
//! checked by solving with the student's γ, noise and living reward and
//! following the greedy policy from the start; "not possible" is an answer.
//!
//! **Sheets** ([`sheet`]): a layout's questions with their answers as
//! Markdown or LaTeX, student version and solutions.
//!
//! **Grading** ([`grade`]): one answer or a class's worth, each read from
//! the fields a person types (a cell as a sheet prints it, a sweep or the
//! fixed point, an action, a policy, the number), graded by one
//! [`grade::Grader`] and tallied per question.
//!
//! **Decimals.** Sheets print their answers to [`DEFAULT_DECIMALS`] decimals
//! and the command line grades at the same number by default, so an answer
//! copied from a sheet's solutions is right and one that differs in the
//! last printed decimal is not.

pub mod check;
pub mod grade;
pub mod puzzle;
pub mod question;
pub mod sheet;
pub mod worked;

pub use check::{Exercise, Expected, Finding, Verdict};
pub use question::{Answer, Ask, PolicySpec, Question, Solver, Stage};
pub use worked::{aima_label, Combine, WorkedUpdate};

use crate::share::ShareError;
use crate::solve::SolveError;
use serde::{Deserialize, Serialize};
use thiserror::Error;

/// Decimals a sheet prints its answers to and an answer is graded at by
/// default (right within half a unit of the last one: ±0.00005).
pub const DEFAULT_DECIMALS: u8 = 4;

/// What the student's answer shows.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize, PartialOrd, Ord)]
#[serde(rename_all = "snake_case")]
pub enum Diagnosis {
    /// Within the tolerance of the expected value.
    Correct,
    /// γ taken as 1.
    NoDiscount,
    /// The intended move taken with probability 1.
    NoNoise,
    /// R(s) (state convention) or the living reward (transition convention) left out.
    NoReward,
    /// The average over the actions instead of the max.
    MeanNotMax,
    /// The value of sweep k − 1 or k + 1.
    WrongSweep,
    /// Values updated in place, row by row, instead of from the previous sweep.
    InPlace,
    /// The Q of another action than the one asked.
    WrongAction,
    /// Close to none of the above: an arithmetic slip.
    Unknown,
}

impl Diagnosis {
    pub const ALL: [Diagnosis; 9] = [
        Diagnosis::Correct,
        Diagnosis::NoDiscount,
        Diagnosis::NoNoise,
        Diagnosis::NoReward,
        Diagnosis::MeanNotMax,
        Diagnosis::WrongSweep,
        Diagnosis::InPlace,
        Diagnosis::WrongAction,
        Diagnosis::Unknown,
    ];

    /// The name used in JSON and on the command line.
    pub fn name(self) -> &'static str {
        match self {
            Diagnosis::Correct => "correct",
            Diagnosis::NoDiscount => "no_discount",
            Diagnosis::NoNoise => "no_noise",
            Diagnosis::NoReward => "no_reward",
            Diagnosis::MeanNotMax => "mean_not_max",
            Diagnosis::WrongSweep => "wrong_sweep",
            Diagnosis::InPlace => "in_place",
            Diagnosis::WrongAction => "wrong_action",
            Diagnosis::Unknown => "unknown",
        }
    }

    pub fn parse(s: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|d| d.name() == s)
    }
}

/// Why a question cannot be asked or checked. Cells are written as the
/// command line takes them: ROW,COL, 0-based from the top left.
#[derive(Debug, Error, Clone, PartialEq)]
pub enum ExerciseError {
    #[error("cell {row},{col} is outside the {rows} × {cols} grid (ROW,COL count from 0 at the top left)")]
    Outside {
        row: usize,
        col: usize,
        rows: usize,
        cols: usize,
    },
    #[error("cell {row},{col} is a wall: ask about an open cell")]
    Wall { row: usize, col: usize },
    #[error("cell {row},{col} is a terminal: it has no actions, so ask for its utility U instead")]
    TerminalHasNoActions { row: usize, col: usize },
    #[error("sweep 0 is U₀ = 0 everywhere: ask about sweep 1 or later, or the fixed point")]
    SweepZero,
    #[error("sweep {sweep} is too far: at most {max}", max = question::MAX_SWEEP)]
    SweepTooLarge { sweep: usize },
    #[error("{sweeps} sweeps of this {cells}-cell grid are too much work for a question (at most {max} cell updates)", max = check::MAX_WORK)]
    TooMuchWork { sweeps: usize, cells: usize },
    #[error("{0} decimals is too many: at most {max}", max = question::MAX_DECIMALS)]
    Decimals(u8),
    #[error("tolerance {0} must be a finite number ≥ 0")]
    Tolerance(f64),
    #[error("the policy has {got} arrows but the grid has {expected} cells")]
    PolicyShape { got: usize, expected: usize },
    #[error("the policy has no arrow at cell {row},{col}")]
    PolicyMissing { row: usize, col: usize },
    #[error("`{0}` is not an answer: give a number such as 0.75, or an action (up, right, down, left)")]
    BadAnswer(String),
    #[error("this question asks for {expected}, so answer with {expected}")]
    AnswerKind { expected: &'static str },
    #[error("cannot compute the answer: {0}")]
    Solve(#[from] SolveError),
    #[error("a sheet asks about at most {max} sweeps; {0} asked", max = sheet::MAX_SHEET_SWEEPS)]
    SheetSweeps(usize),
    #[error("{0} cells is too many for one sheet (at most {max})", max = sheet::MAX_SHEET_CELLS)]
    SheetCells(usize),
    #[error("cell {row},{col} is asked twice: name each cell once")]
    SheetDuplicateCell { row: usize, col: usize },
    #[error(
        "Q(s, a) of an action is a number: answer with a number, or name no action to ask which way the arrow points"
    )]
    ActionAnswerToQ,
    #[error("the exercise code is damaged: {0}")]
    BadCode(String),
    #[error("the link carries no exercise (no `exercise=` part after the layout)")]
    NoExercise,
    #[error(transparent)]
    Share(#[from] ShareError),
}

impl ExerciseError {
    /// The message with the cells it names written by `cell(row, col)`
    /// (e.g. the command line's `--coords` notation) instead of 0-based
    /// ROW,COL; a cell outside the grid keeps its ROW,COL, which no
    /// notation of the grid can write.
    pub fn message_with(&self, cell: &dyn Fn(usize, usize) -> String) -> String {
        match self {
            ExerciseError::Wall { row, col } => format!("cell {} is a wall: ask about an open cell", cell(*row, *col)),
            ExerciseError::TerminalHasNoActions { row, col } => format!(
                "cell {} is a terminal: it has no actions, so ask for its utility U instead",
                cell(*row, *col)
            ),
            ExerciseError::PolicyMissing { row, col } => {
                format!("the policy has no arrow at cell {}", cell(*row, *col))
            }
            ExerciseError::SheetDuplicateCell { row, col } => {
                format!("cell {} is asked twice: name each cell once", cell(*row, *col))
            }
            other => other.to_string(),
        }
    }
}

impl crate::i18n::Localize for ExerciseError {
    /// The page's words (the command line prints `Display`, in ROW,COL).
    fn text(&self) -> crate::i18n::Text {
        use crate::i18n::Text;
        match self {
            ExerciseError::Outside { .. } => Text::new("error-exercise-outside"),
            ExerciseError::Wall { .. } => Text::new("error-exercise-wall"),
            ExerciseError::TerminalHasNoActions { .. } => Text::new("error-exercise-terminal"),
            ExerciseError::SweepZero => Text::new("error-exercise-sweep-zero"),
            ExerciseError::SweepTooLarge { sweep } => Text::new("error-exercise-sweep-large")
                .arg("sweep", *sweep)
                .arg("max", question::MAX_SWEEP),
            ExerciseError::TooMuchWork { sweeps, cells } => Text::new("error-exercise-work")
                .arg("sweeps", *sweeps)
                .arg("cells", *cells),
            ExerciseError::Decimals(d) => Text::new("error-exercise-decimals")
                .arg("max", usize::from(question::MAX_DECIMALS))
                .arg("n", usize::from(*d)),
            ExerciseError::BadAnswer(text) => Text::new("error-exercise-answer").arg("text", text.as_str()),
            ExerciseError::Solve(e) => Text::new("error-exercise-solve").arg("error", crate::i18n::Localize::text(e)),
            ExerciseError::Share(e) => crate::i18n::Localize::text(e),
            // Not made by the page's controls (a damaged link, a sheet or a policy of the command line).
            other => Text::new("error-exercise-other").arg("error", other.to_string()),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn diagnosis_names_round_trip() {
        for d in Diagnosis::ALL {
            assert_eq!(Diagnosis::parse(d.name()), Some(d));
            assert_eq!(serde_json::to_string(&d).unwrap(), format!("\"{}\"", d.name()));
        }
    }
}
