//! Grading answers as the course staff do: one at a time (`rl-lab exercise
//! check`) or a class's CSV at once (`rl-lab exercise grade`), by one code
//! path.
//!
//! A [`Submission`] is one answer to one question: a cell, a sweep or the
//! fixed point, an action (for Q(s, a)), a policy (optimal: value
//! iteration; random: evaluation of the uniform random policy) and the
//! answer. [`read_submission`] reads it from the text fields a person types
//! — the cell exactly as a sheet, a table or the page prints it, in the
//! run's [`CoordStyle`] ("U₂(3,3)", "(3,3)", "3,3"), numbers with a decimal
//! point or comma — with an error that names the bad field
//! ([`FieldError`]). A [`Grader`] grades submissions against one layout at
//! one number of decimals (each distinct question is built once and
//! reused), writing cells in the same style, and a [`Tally`] counts each
//! question's right answers and mistakes.
//!
//! Which question an answer answers: with an action, Q(s, a); without one,
//! U(s) for a number and the greedy arrow for an action name.

use super::check::{Exercise, Verdict};
use super::question::{Answer, Ask, PolicySpec, Question, Solver, Stage};
use super::worked::style_label;
use super::{Diagnosis, ExerciseError};
use crate::gridworld::coords::{CellError, CoordStyle};
use crate::gridworld::{Action, Gridworld};
use crate::number::parse_whole;
use std::collections::{BTreeMap, HashMap};
use thiserror::Error;

/// How the values are computed: what a `policy` field names.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum PolicyChoice {
    /// Value iteration: U_k, Q_k, U*, the greedy arrow.
    Optimal,
    /// Evaluation of the uniform random policy: U^π_k, Q^π_k, the exact U^π.
    Random,
}

impl PolicyChoice {
    pub fn name(self) -> &'static str {
        match self {
            PolicyChoice::Optimal => "optimal",
            PolicyChoice::Random => "random",
        }
    }

    /// "optimal" or "random", in any case.
    pub fn parse(text: &str) -> Option<Self> {
        match text.trim().to_ascii_lowercase().as_str() {
            "optimal" => Some(PolicyChoice::Optimal),
            "random" => Some(PolicyChoice::Random),
            _ => None,
        }
    }

    pub fn solver(self) -> Solver {
        match self {
            PolicyChoice::Optimal => Solver::ValueIteration,
            PolicyChoice::Random => Solver::Evaluation(PolicySpec::Random),
        }
    }
}

/// One answer to one question about one cell.
#[derive(Debug, Clone, PartialEq)]
pub struct Submission {
    /// 0-based from the top.
    pub row: usize,
    /// 0-based from the left.
    pub col: usize,
    pub stage: Stage,
    /// Q(s, a) of this action; `None`: U(s), or the arrow for an action answer.
    pub action: Option<Action>,
    pub policy: PolicyChoice,
    pub answer: Answer,
}

impl Submission {
    /// The question the answer answers, graded at `decimals` (or `tolerance`).
    pub fn question(&self, decimals: u8, tolerance: Option<f64>) -> Result<Question, ExerciseError> {
        let ask = match (self.action, self.answer) {
            (Some(a), Answer::Number(_)) => Ask::QValue(a),
            (Some(_), Answer::Action(_)) => return Err(ExerciseError::ActionAnswerToQ),
            (None, Answer::Number(_)) => Ask::Utility,
            (None, Answer::Action(_)) => Ask::GreedyAction,
        };
        Ok(Question {
            row: self.row,
            col: self.col,
            ask,
            solver: self.policy.solver(),
            stage: self.stage,
            decimals,
            tolerance,
        })
    }
}

/// The text fields of one answer, as a row of a CSV of answers has them;
/// `None`: the file has no such column, or the row ends before it.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Fields<'a> {
    pub cell: Option<&'a str>,
    pub sweep: Option<&'a str>,
    pub fixed_point: Option<&'a str>,
    pub action: Option<&'a str>,
    pub policy: Option<&'a str>,
    pub answer: Option<&'a str>,
}

/// Why a row's fields do not make a submission (the command line puts
/// "row N: " in front).
#[derive(Debug, Clone, PartialEq, Error)]
pub enum FieldError {
    #[error("no {0}")]
    Missing(&'static str),
    #[error(transparent)]
    Cell(#[from] CellError),
    #[error("sweep `{0}` is not a sweep: write a whole number K ≥ 1 (U_K after K sweeps)")]
    Sweep(String),
    #[error("fixed_point `{0}`: write true, 1 or yes for the fixed point (false, 0, no or nothing for a sweep)")]
    FixedPoint(String),
    #[error("both sweep {0} and fixed_point: give one of them")]
    Both(String),
    #[error("no sweep and no fixed_point: give the sweep K (for U_K) or fixed_point = true (for U*)")]
    NoStage,
    #[error("action `{0}` is not up, right, down or left (leave it empty for U or the arrow)")]
    Action(String),
    #[error("policy `{0}` is not optimal or random")]
    Policy(String),
    #[error(transparent)]
    Answer(ExerciseError),
}

/// A field with something in it.
fn filled(field: Option<&str>) -> Option<&str> {
    field.map(str::trim).filter(|t| !t.is_empty())
}

/// "true", "1", "yes" (or "y"): true; "false", "0", "no", "n" or nothing: false.
pub fn parse_flag(text: &str) -> Option<bool> {
    match text.trim().to_ascii_lowercase().as_str() {
        "true" | "1" | "yes" | "y" => Some(true),
        "false" | "0" | "no" | "n" | "" => Some(false),
        _ => None,
    }
}

/// Reads one answer's fields; cells in `style` on `grid`.
pub fn read_submission(grid: &Gridworld, style: CoordStyle, fields: &Fields) -> Result<Submission, FieldError> {
    let cell = filled(fields.cell).ok_or(FieldError::Missing("cell"))?;
    let (row, col) = style.parse_cell(grid, cell)?;
    let fixed = match filled(fields.fixed_point) {
        None => false,
        Some(t) => parse_flag(t).ok_or_else(|| FieldError::FixedPoint(t.to_string()))?,
    };
    let stage = match (filled(fields.sweep), fixed) {
        (Some(k), true) => return Err(FieldError::Both(k.to_string())),
        (Some(k), false) => {
            let sweep = parse_whole(k, 0, u64::MAX).map_err(|_| FieldError::Sweep(k.to_string()))?;
            Stage::Sweep(usize::try_from(sweep).map_err(|_| FieldError::Sweep(k.to_string()))?)
        }
        (None, true) => Stage::FixedPoint,
        (None, false) => return Err(FieldError::NoStage),
    };
    let action = match filled(fields.action) {
        None => None,
        Some(t) => Some(Action::parse(&t.to_ascii_lowercase()).ok_or_else(|| FieldError::Action(t.to_string()))?),
    };
    let policy = match filled(fields.policy) {
        None => PolicyChoice::Optimal,
        Some(t) => PolicyChoice::parse(t).ok_or_else(|| FieldError::Policy(t.to_string()))?,
    };
    let answer = filled(fields.answer).ok_or(FieldError::Missing("answer"))?;
    let answer = Answer::parse(answer).map_err(FieldError::Answer)?;
    Ok(Submission {
        row,
        col,
        stage,
        action,
        policy,
        answer,
    })
}

/// One graded answer.
#[derive(Debug, Clone, PartialEq)]
pub struct Graded {
    pub question: Question,
    /// The question's code ([`Question::to_code`]): the same for every
    /// answer to the same question.
    pub code: String,
    /// The asked quantity in the grader's style: "U₂(3,3)", "Q₂((3,3), up)".
    pub quantity: String,
    /// The cell in the grader's style: "(3,3)".
    pub cell: String,
    /// The question as a sentence.
    pub prompt: String,
    /// The verdict, its explanation naming cells in the grader's style.
    pub verdict: Verdict,
}

/// Grades submissions against one layout.
#[derive(Debug, Clone)]
pub struct Grader {
    grid: Gridworld,
    style: CoordStyle,
    decimals: u8,
    tolerance: Option<f64>,
    /// The questions built so far, by code.
    exercises: HashMap<String, Exercise>,
}

impl Grader {
    /// Answers right within `tolerance`, or half a unit of the `decimals`th
    /// decimal; cells written in `style`.
    pub fn new(grid: Gridworld, style: CoordStyle, decimals: u8, tolerance: Option<f64>) -> Self {
        Grader {
            grid,
            style,
            decimals,
            tolerance,
            exercises: HashMap::new(),
        }
    }

    pub fn grid(&self) -> &Gridworld {
        &self.grid
    }

    /// The cell at (row, col) in the grader's style.
    pub fn cell_label(&self, row: usize, col: usize) -> String {
        self.style.format(&self.grid, row, col)
    }

    /// An error's message with its cells in the grader's style.
    pub fn message(&self, e: &ExerciseError) -> String {
        e.message_with(&|r, c| self.cell_label(r, c))
    }

    /// Builds the question (once per distinct question) and checks the answer.
    pub fn grade(&mut self, submission: &Submission) -> Result<Graded, ExerciseError> {
        let question = submission.question(self.decimals, self.tolerance)?;
        let code = question.to_code();
        if !self.exercises.contains_key(&code) {
            let e = Exercise::new(self.grid.clone(), question.clone())?;
            self.exercises.insert(code.clone(), e);
        }
        let exercise = &self.exercises[&code];
        let label = style_label(&self.grid, self.style);
        let verdict = exercise.check_with_labels(&submission.answer, &label)?;
        Ok(Graded {
            quantity: exercise.quantity(&label),
            cell: label(exercise.state()),
            prompt: exercise.prompt(&label),
            question,
            code,
            verdict,
        })
    }
}

/// One question's answers, counted.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct QuestionTally {
    /// "U₂(3,3)", "π(3,3) after sweep 2", with " (random policy)" for an evaluation.
    pub question: String,
    pub answers: usize,
    pub right: usize,
    /// How many wrong answers each diagnosis names (an answer several
    /// mistakes give counts for each).
    pub mistakes: BTreeMap<Diagnosis, usize>,
}

impl QuestionTally {
    /// The mistakes, most common first (ties in [`Diagnosis::ALL`]'s order).
    pub fn common_mistakes(&self) -> Vec<(Diagnosis, usize)> {
        let mut m: Vec<(Diagnosis, usize)> = self.mistakes.iter().map(|(d, n)| (*d, *n)).collect();
        m.sort_by(|a, b| b.1.cmp(&a.1).then(a.0.cmp(&b.0)));
        m
    }

    /// "U₂(3,3): 12 of 20 right; mistakes: no_discount 4, unknown 2".
    pub fn summary(&self) -> String {
        let mut line = format!("{}: {} of {} right", self.question, self.right, self.answers);
        let mistakes = self.common_mistakes();
        if !mistakes.is_empty() {
            let names: Vec<String> = mistakes.iter().map(|(d, n)| format!("{} {n}", d.name())).collect();
            line.push_str(&format!("; mistakes: {}", names.join(", ")));
        }
        line
    }
}

/// Every question's tally, in the order the questions first came.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Tally {
    questions: Vec<QuestionTally>,
    index: HashMap<String, usize>,
}

impl Tally {
    pub fn add(&mut self, graded: &Graded) {
        let i = match self.index.get(&graded.code) {
            Some(&i) => i,
            None => {
                let mut question = graded.quantity.clone();
                // π(s) is the same letters after any sweep and at the fixed point.
                if graded.question.ask == Ask::GreedyAction {
                    question.push_str(&match graded.question.stage {
                        Stage::Sweep(k) => format!(" after sweep {k}"),
                        Stage::FixedPoint => " at the fixed point".to_string(),
                    });
                }
                if matches!(graded.question.solver, Solver::Evaluation(_)) {
                    question.push_str(" (random policy)");
                }
                self.questions.push(QuestionTally {
                    question,
                    ..QuestionTally::default()
                });
                self.index.insert(graded.code.clone(), self.questions.len() - 1);
                self.questions.len() - 1
            }
        };
        let t = &mut self.questions[i];
        t.answers += 1;
        if graded.verdict.correct {
            t.right += 1;
        } else {
            for d in &graded.verdict.diagnosis {
                *t.mistakes.entry(*d).or_insert(0) += 1;
            }
        }
    }

    pub fn questions(&self) -> &[QuestionTally] {
        &self.questions
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::gridworld::presets;

    fn aima() -> Gridworld {
        presets::find("aima-4x3").unwrap().layout()
    }

    fn fields<'a>(cell: &'a str, sweep: &'a str, fixed: &'a str, answer: &'a str) -> Fields<'a> {
        Fields {
            cell: Some(cell),
            sweep: Some(sweep),
            fixed_point: Some(fixed),
            answer: Some(answer),
            ..Fields::default()
        }
    }

    #[test]
    fn a_row_reads_the_cell_as_the_sheet_prints_it_and_a_decimal_comma() {
        let g = aima();
        let s = read_submission(&g, CoordStyle::AimaXy, &fields("U₂(1,1)", "2", "", "-0,08")).unwrap();
        assert_eq!((s.row, s.col, s.stage), (2, 0, Stage::Sweep(2)));
        assert_eq!(s.answer, Answer::Number(-0.08));
        let s = read_submission(&g, CoordStyle::RowCol, &fields("(3,1)", "", "yes", "up")).unwrap();
        assert_eq!((s.row, s.col, s.stage), (2, 0, Stage::FixedPoint));
        assert_eq!(s.answer, Answer::Action(Action::Up));
    }

    #[test]
    fn each_bad_field_is_named() {
        let g = aima();
        let read = |f: Fields| read_submission(&g, CoordStyle::AimaXy, &f).unwrap_err();
        assert!(matches!(
            read(fields("(9,9)", "2", "", "1")),
            FieldError::Cell(CellError::Outside { .. })
        ));
        assert_eq!(read(fields("(1,1)", "-1", "", "1")), FieldError::Sweep("-1".into()));
        assert_eq!(read(fields("(1,1)", "2", "yes", "1")), FieldError::Both("2".into()));
        assert_eq!(read(fields("(1,1)", "", "", "1")), FieldError::NoStage);
        assert_eq!(
            read(fields("(1,1)", "", "maybe", "1")),
            FieldError::FixedPoint("maybe".into())
        );
        assert_eq!(read(fields("(1,1)", "2", "", " ")), FieldError::Missing("answer"));
        assert!(matches!(read(fields("(1,1)", "2", "", "lots")), FieldError::Answer(_)));
        let f = Fields {
            action: Some("north"),
            ..fields("(1,1)", "2", "", "1")
        };
        assert_eq!(read(f), FieldError::Action("north".into()));
        let f = Fields {
            policy: Some("greedy"),
            ..fields("(1,1)", "2", "", "1")
        };
        assert_eq!(read(f), FieldError::Policy("greedy".into()));
    }

    #[test]
    fn the_grader_names_cells_in_its_style_and_counts_each_question() {
        let mut grader = Grader::new(aima(), CoordStyle::RowCol, 4, None);
        let sub = |answer| Submission {
            row: 2,
            col: 0,
            stage: Stage::Sweep(2),
            action: None,
            policy: PolicyChoice::Optimal,
            answer,
        };
        let right = grader.grade(&sub(Answer::Number(-0.08))).unwrap();
        assert!(right.verdict.correct);
        assert_eq!((right.quantity.as_str(), right.cell.as_str()), ("U₂(3,1)", "(3,1)"));
        let wrong = grader.grade(&sub(Answer::Number(5.0))).unwrap();
        assert_eq!(wrong.verdict.diagnosis, [Diagnosis::Unknown]);
        let mut tally = Tally::default();
        tally.add(&right);
        tally.add(&wrong);
        assert_eq!(tally.questions().len(), 1);
        assert_eq!(
            tally.questions()[0].summary(),
            "U₂(3,1): 1 of 2 right; mistakes: unknown 1"
        );
        let wall = Submission {
            row: 1,
            col: 1,
            ..sub(Answer::Number(0.0))
        };
        let e = grader.grade(&wall).unwrap_err();
        assert_eq!(grader.message(&e), "cell (2,2) is a wall: ask about an open cell");
        let q_arrow = Submission {
            action: Some(Action::Up),
            ..sub(Answer::Action(Action::Up))
        };
        assert_eq!(grader.grade(&q_arrow).unwrap_err(), ExerciseError::ActionAnswerToQ);
    }
}
