//! An [`Exercise`] (a layout and a question) computes its expected answer,
//! the numbers the typical mistakes give, and the worked update once, when
//! it is built; [`Exercise::check`] is then cheap (a UI can check on every
//! keystroke).
//!
//! The values an update reads: for U_k(s) and Q_k(s, a) the correct U_{k−1}
//! (U₀ = 0); for the arrow after sweep k the correct U_k; at the fixed point
//! U* (or U^π). The mistakes, as computed here (n the noise, d(s, a) the
//! intended destination, the other symbols as in [`crate::gridworld`]):
//!
//! | diagnosis | the asked update computed with |
//! |---|---|
//! | `no_discount` | γ = 1 |
//! | `no_noise` | P(d(s,a) \| s, a) = 1 |
//! | `no_reward` | state convention: R(s) = 0; transition: r(s') = 0 for non-terminal s' (terminal rewards kept) |
//! | `mean_not_max` | ¼ Σ_a instead of max_a (value-iteration utilities) |
//! | `wrong_sweep` | the correct value of sweep k − 1 and of sweep k + 1 |
//! | `in_place` | k in-place sweeps (row-major order, each backup reading the newest values) |
//! | `wrong_action` | Q(s, b) for each b ≠ a (Q questions) |
//!
//! At the fixed point, `no_discount`, `no_noise`, `no_reward` and
//! `mean_not_max` are also tried on the whole model (the fixed point with
//! γ = 1 where it converges, with n = 0, without the non-terminal rewards,
//! and the uniform random policy's exact U^π); a policy under evaluation
//! keeps its arrows.

use super::question::{Answer, Ask, PolicySpec, Question, Solver, Stage};
use super::worked::{aima_label, short, subscript, Combine, WorkedUpdate};
use super::{Diagnosis, ExerciseError};
use crate::gridworld::{Action, Cell, GridModel, Gridworld, NoiseModel, Params, RewardConvention};
use crate::mdp::Model;
use crate::report::fmt_value;
use crate::share;
use crate::solve::backup::arg_max;
use crate::solve::{self, value_iteration, Policy, Stopping, SweepMode, ValueIteration};
use serde::Serialize;

/// Most cell updates (cells × sweeps) one question may cost.
pub const MAX_WORK: usize = 20_000_000;
/// The key of the exercise in a share link's extras.
pub const FRAGMENT_KEY: &str = "exercise";
/// How tightly fixed points are solved (‖U − U*‖∞ below this).
const FIXED_POINT_TOLERANCE: f64 = 1e-10;
/// Sweep cap of the fixed-point solves.
const FIXED_POINT_MAX_SWEEPS: usize = 1_000_000;
/// Sweep cap of a mistake's fixed point (γ = 1 with a reward to collect
/// forever never converges; such a mistake is then not tried).
const VARIANT_MAX_SWEEPS: usize = 20_000;
/// Up to this many states a policy is evaluated exactly (a dense solve,
/// cubic in the states); beyond, by sweeps to [`FIXED_POINT_TOLERANCE`],
/// which converge geometrically for γ < 1.
const EXACT_STATES: usize = 400;
/// With γ = 1 sweeps can converge slowly: exactly up to this many states.
const EXACT_STATES_UNDISCOUNTED: usize = 1000;
/// Relative slack on the tolerance, for answers exactly half a unit away
/// (0.705 given as 0.70 or 0.71 to 2 decimals) and rounding in f64.
const TOLERANCE_SLACK: f64 = 1e-9;

/// The expected answer (or what a mistake gives).
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(untagged)]
pub enum Expected {
    Number(f64),
    /// The greedy actions (all tied maximisers; the arrow drawn is the first).
    Actions(Vec<Action>),
}

impl Expected {
    pub fn number(&self) -> Option<f64> {
        match self {
            Expected::Number(x) => Some(*x),
            Expected::Actions(_) => None,
        }
    }
    pub fn actions(&self) -> &[Action] {
        match self {
            Expected::Actions(a) => a,
            Expected::Number(_) => &[],
        }
    }
    /// "0.7053" or "up" or "up or right".
    pub fn show(&self, decimals: usize) -> String {
        match self {
            Expected::Number(x) => fmt_value(*x, decimals),
            Expected::Actions(a) => a.iter().map(|a| a.name()).collect::<Vec<_>>().join(" or "),
        }
    }
}

/// One mistake the answer matches.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Finding {
    pub diagnosis: Diagnosis,
    /// What the mistake gives.
    pub value: Expected,
    /// What the mistake is, with its number.
    pub explanation: String,
}

/// The result of checking an answer.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Verdict {
    pub correct: bool,
    pub expected: Expected,
    /// `[correct]`, the matched mistakes, or `[unknown]`.
    pub diagnosis: Vec<Diagnosis>,
    /// One per matched mistake (empty for `correct` and `unknown`).
    pub findings: Vec<Finding>,
    /// One paragraph: the verdict and what each diagnosis means.
    pub summary: String,
    /// The correct update worked out (plain text).
    pub worked: String,
    /// `summary`, a blank line, "The update, worked out:" and `worked`.
    pub explanation: String,
}

/// A number one mistake gives.
#[derive(Debug, Clone, PartialEq)]
struct Candidate {
    diagnosis: Diagnosis,
    value: Expected,
    /// Where the mistake was made, or what the number is; written out with
    /// the caller's cell labels by [`Exercise::note`].
    note: Note,
    /// The sweep a `wrong_sweep` number belongs to.
    sweep: Option<usize>,
}

/// What a candidate's explanation says about its number.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Note {
    /// Nothing more.
    Nothing,
    /// Where the mistake was made (", with the mistake in this cell's equation only").
    Where(&'static str),
    /// The cell's utility after another sweep: "U₁(1,1)", "U^π₁(1,1)".
    Utility { sweep: usize },
    /// Another Q: "Q₂((1,1), right)", "Q((1,1), right)" at the fixed point.
    QValue { sweep: Option<usize>, action: Action },
    /// The cell's arrow: "π(1,1)".
    Arrow,
}

/// A layout and one question about it, with everything needed to check.
#[derive(Debug, Clone, PartialEq)]
pub struct Exercise {
    grid: Gridworld,
    question: Question,
    state: usize,
    expected: Expected,
    /// The values the asked update reads.
    read: Vec<f64>,
    worked: WorkedUpdate,
    candidates: Vec<Candidate>,
}

/// A layout with its compiled model and the policy under evaluation.
struct Context<'a> {
    grid: &'a Gridworld,
    model: GridModel,
    policy: Option<Policy>,
    /// Sweep cap of the fixed point.
    max_sweeps: usize,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Alter {
    Correct,
    NoDiscount,
    NoNoise,
    NoReward,
}

fn tight(max_sweeps: usize) -> Stopping {
    Stopping {
        tolerance: FIXED_POINT_TOLERANCE,
        max_sweeps,
    }
}

impl<'a> Context<'a> {
    fn new(grid: &'a Gridworld, policy: Option<Policy>) -> Self {
        Context {
            grid,
            model: grid.model(),
            policy,
            max_sweeps: FIXED_POINT_MAX_SWEEPS,
        }
    }

    /// The context of a mistake made throughout the model.
    fn variant(grid: &'a Gridworld, policy: Option<Policy>) -> Self {
        Context {
            max_sweeps: VARIANT_MAX_SWEEPS,
            ..Context::new(grid, policy)
        }
    }

    /// U_k (value iteration or evaluation) from U₀ = 0.
    fn sweeps(&self, k: usize, mode: SweepMode) -> Vec<f64> {
        let mut vi = ValueIteration::new(self.model.num_states(), mode);
        for _ in 0..k {
            vi.sweep_with(&self.model, self.policy.as_ref());
        }
        vi.into_utility()
    }

    /// What the in-place backup of `state` in sweep k reads: the states
    /// before it already at sweep k, the others at sweep k − 1.
    fn in_place_read(&self, state: usize, k: usize) -> Vec<f64> {
        let mut vi = ValueIteration::new(self.model.num_states(), SweepMode::InPlace);
        for _ in 1..k {
            vi.sweep_with(&self.model, self.policy.as_ref());
        }
        // `state` is backed up in every sweep, so the loop stops at it.
        while vi.next_state(&self.model).is_some_and(|next| next < state) {
            vi.step_state_with(&self.model, self.policy.as_ref());
        }
        vi.into_utility()
    }

    /// U* or U^π.
    fn fixed_point(&self) -> Result<Vec<f64>, ExerciseError> {
        match &self.policy {
            None => Ok(
                value_iteration::solve(&self.model, SweepMode::Synchronous, &tight(self.max_sweeps))
                    .into_result()?
                    .utility,
            ),
            Some(policy) => match self.exact(policy) {
                Ok(u) => Ok(u),
                Err(solve::SolveError::TooLarge { .. }) => Ok(solve::evaluate_iterative(
                    &self.model,
                    policy,
                    vec![0.0; self.model.num_states()],
                    &tight(self.max_sweeps),
                )?
                .into_result()?
                .utility),
                Err(e) => Err(e.into()),
            },
        }
    }

    /// The exact U^π where the model is small enough.
    fn exact(&self, policy: &Policy) -> Result<Vec<f64>, solve::SolveError> {
        let states = (0..self.model.num_states())
            .filter(|&s| !self.model.is_terminal(s))
            .count();
        let max = if self.model.discount() < 1.0 {
            EXACT_STATES
        } else {
            EXACT_STATES_UNDISCOUNTED
        };
        if states > max {
            return Err(solve::SolveError::TooLarge { states, max });
        }
        solve::evaluate_exact(&self.model, policy)
    }

    /// Q(s, a) read from `u`, correct or with one mistake.
    fn q(&self, s: usize, a: usize, u: &[f64], alter: Alter) -> f64 {
        let m = &self.model;
        if alter == Alter::Correct {
            return m.q_value(s, a, u);
        }
        let gamma = if alter == Alter::NoDiscount { 1.0 } else { m.discount() };
        if alter == Alter::NoNoise {
            let d = m.destination(s, Action::from_index(a));
            return m.state_reward(s) + m.landing_reward(d) + gamma * u[d];
        }
        let mut q = 0.0;
        m.for_each_outcome(s, a, &mut |o| {
            let reward = if alter == Alter::NoReward {
                // Only a terminal's reward, paid on entering it, stays.
                if m.is_terminal(o.next) {
                    m.landing_reward(o.next)
                } else {
                    0.0
                }
            } else {
                o.reward
            };
            q += o.probability * (reward + gamma * u[o.next]);
        });
        q
    }

    /// The asked quantity at `s` from `u`: max, π's or the mean of Q, one Q,
    /// or the greedy set.
    fn value(&self, s: usize, ask: Ask, u: &[f64], alter: Alter, mean: bool) -> Expected {
        let m = &self.model;
        if m.is_terminal(s) {
            return Expected::Number(m.terminal_utility(s));
        }
        let qs: Vec<f64> = (0..4).map(|a| self.q(s, a, u, alter)).collect();
        match ask {
            Ask::QValue(a) => Expected::Number(qs[a.index()]),
            Ask::GreedyAction => Expected::Actions(arg_max(&qs).1.into_iter().map(Action::from_index).collect()),
            Ask::Utility => Expected::Number(match (&self.policy, mean) {
                (_, true) | (Some(Policy::UniformRandom), _) => qs.iter().sum::<f64>() / 4.0,
                (Some(Policy::Deterministic(p)), _) => qs[p[s].unwrap_or(0)],
                (None, false) => arg_max(&qs).0,
            }),
        }
    }
}

impl Exercise {
    /// Validates the question against the layout and computes its answer.
    pub fn new(grid: Gridworld, question: Question) -> Result<Self, ExerciseError> {
        question.validate_shape()?;
        let (row, col) = (question.row, question.col);
        if row >= grid.rows() || col >= grid.cols() {
            return Err(ExerciseError::Outside {
                row,
                col,
                rows: grid.rows(),
                cols: grid.cols(),
            });
        }
        let cell = grid.cell(row, col);
        if cell.is_wall() {
            return Err(ExerciseError::Wall { row, col });
        }
        if cell.is_terminal() && question.ask != Ask::Utility {
            return Err(ExerciseError::TerminalHasNoActions { row, col });
        }
        if let Stage::Sweep(k) = question.stage {
            let cells = grid.cells().len();
            if cells.saturating_mul(k + 1) > MAX_WORK {
                return Err(ExerciseError::TooMuchWork { sweeps: k, cells });
            }
        }
        let state = grid.index(row, col);
        let policy = resolve_policy(&grid, &question.solver)?;
        let ctx = Context::new(&grid, policy);
        let ask = question.ask;
        let greedy = ask == Ask::GreedyAction;
        // The values the asked update reads.
        let read = match question.stage {
            Stage::Sweep(k) => ctx.sweeps(if greedy { k } else { k - 1 }, SweepMode::Synchronous),
            Stage::FixedPoint => ctx.fixed_point()?,
        };
        let expected = ctx.value(state, ask, &read, Alter::Correct, false);
        let record = solve::record(&ctx.model, state, &read);
        let combine = match (ask, &ctx.policy) {
            (Ask::QValue(a), _) => Combine::Single(a),
            (Ask::GreedyAction, _) => Combine::Argmax,
            (Ask::Utility, None) => Combine::Max,
            (Ask::Utility, Some(Policy::UniformRandom)) => Combine::Average,
            (Ask::Utility, Some(Policy::Deterministic(p))) => {
                Combine::Policy(Action::from_index(p[state].unwrap_or(0)))
            }
        };
        let worked = WorkedUpdate::new(&grid, &record, combine, question.stage, ctx.policy.is_some());
        let candidates = candidates(&ctx, &question, state, &read)?;
        Ok(Exercise {
            state,
            expected,
            read,
            worked,
            candidates,
            question,
            grid,
        })
    }

    pub fn grid(&self) -> &Gridworld {
        &self.grid
    }
    pub fn question(&self) -> &Question {
        &self.question
    }
    /// The asked cell's state index (row-major).
    pub fn state(&self) -> usize {
        self.state
    }
    pub fn expected(&self) -> &Expected {
        &self.expected
    }
    /// The values the asked update reads (what a UI may show: U_{k−1} for
    /// U_k and Q_k, U_k for the arrow after sweep k, U* at the fixed point —
    /// a UI asking for U* may want to hide them all).
    pub fn read_values(&self) -> &[f64] {
        &self.read
    }
    /// The correct update with all its numbers.
    pub fn worked(&self) -> &WorkedUpdate {
        &self.worked
    }
    /// Decimals of the numbers in explanations: two more than asked.
    fn shown_decimals(&self) -> usize {
        usize::from(self.question.decimals) + 2
    }

    /// The asked quantity, e.g. "U₂(1,1)", "Q₂((1,1), up)", "π(1,1)", "U*(3,1)".
    pub fn quantity(&self, label: &dyn Fn(usize) -> String) -> String {
        let here = label(self.state);
        let evaluation = matches!(self.question.solver, Solver::Evaluation(_));
        let u = match (self.question.stage, evaluation) {
            (Stage::Sweep(k), false) => format!("U{}", subscript(k)),
            (Stage::Sweep(k), true) => format!("U^π{}", subscript(k)),
            (Stage::FixedPoint, false) => "U*".to_string(),
            (Stage::FixedPoint, true) => "U^π".to_string(),
        };
        match self.question.ask {
            Ask::Utility => format!("{u}{here}"),
            Ask::QValue(a) => {
                let q = match self.question.stage {
                    Stage::Sweep(k) => format!("Q{}", subscript(k)),
                    Stage::FixedPoint if evaluation => "Q^π".to_string(),
                    Stage::FixedPoint => "Q*".to_string(),
                };
                format!("{q}({here}, {})", a.name())
            }
            Ask::GreedyAction => format!("π{here}"),
        }
    }

    /// The question as a sentence, e.g. "Value iteration starts from U₀ = 0
    /// and updates every cell from the previous sweep's values. What is
    /// U₂(1,1), the utility of (1,1) after sweep 2? Give 2 decimals."
    pub fn prompt(&self, label: &dyn Fn(usize) -> String) -> String {
        let q = &self.question;
        let here = label(self.state);
        let what = self.quantity(label);
        let policy = match &q.solver {
            Solver::ValueIteration => None,
            Solver::Evaluation(PolicySpec::Optimal) => Some("the optimal policy π* (the greedy policy of U*)"),
            Solver::Evaluation(PolicySpec::Random) => {
                Some("the uniform random policy (each action with probability ¼)")
            }
            Solver::Evaluation(PolicySpec::Arrows(_)) => Some("the policy π drawn on the grid"),
        };
        let setting = match (policy, q.stage) {
            (None, Stage::Sweep(_)) => {
                "Value iteration starts from U₀ = 0 and computes every cell's new utility from the previous sweep's values (synchronously).".to_string()
            }
            (None, Stage::FixedPoint) => "Consider the utilities U* that solve the Bellman equation.".to_string(),
            (Some(p), Stage::Sweep(_)) => {
                format!("Iterative policy evaluation of {p} starts from U^π₀ = 0 and updates every cell synchronously.")
            }
            (Some(p), Stage::FixedPoint) => format!("Consider the exact utilities U^π of {p}."),
        };
        let ask = match (q.ask, q.stage) {
            (Ask::Utility, Stage::Sweep(k)) => format!("What is {what}, the utility of {here} after sweep {k}?"),
            (Ask::Utility, Stage::FixedPoint) => format!("What is {what}, the utility of {here}?"),
            (Ask::QValue(a), Stage::Sweep(k)) => format!(
                "What is {what}, the value of moving {} from {here} in sweep {k} (computed from the values of sweep {})?",
                a.name(),
                k - 1
            ),
            (Ask::QValue(a), Stage::FixedPoint) => {
                format!("What is {what}, the value of moving {} from {here}?", a.name())
            }
            (Ask::GreedyAction, Stage::Sweep(k)) => format!(
                "Which way does the greedy arrow {what} = argmax_a Q(s, a) point after sweep {k} (up, right, down or left)?"
            ),
            (Ask::GreedyAction, Stage::FixedPoint) => {
                format!("Which way does the greedy arrow {what} = argmax_a Q(s, a) point (up, right, down or left)?")
            }
        };
        let decimals = if q.ask == Ask::GreedyAction {
            String::new()
        } else {
            format!(
                " Give {} decimal{}.",
                q.decimals,
                if q.decimals == 1 { "" } else { "s" }
            )
        };
        format!("{setting} {ask}{decimals}")
    }

    /// Checks an answer, naming cells in AIMA's (column, row) from the bottom left.
    pub fn check(&self, answer: &Answer) -> Result<Verdict, ExerciseError> {
        let label = aima_label(&self.grid);
        self.check_with_labels(answer, &label)
    }

    /// Checks an answer, naming cells with `label`.
    pub fn check_with_labels(
        &self,
        answer: &Answer,
        label: &dyn Fn(usize) -> String,
    ) -> Result<Verdict, ExerciseError> {
        let tol = self.question.tolerance();
        let close = |a: f64, b: f64| (a - b).abs() <= tol + TOLERANCE_SLACK * b.abs().max(1.0);
        let (correct, matched): (bool, Vec<&Candidate>) = match (answer, &self.expected) {
            (Answer::Number(x), Expected::Number(e)) => {
                if close(*x, *e) {
                    (true, Vec::new())
                } else {
                    let m = self
                        .candidates
                        .iter()
                        .filter(|c| c.value.number().is_some_and(|v| close(*x, v) && !close(v, *e)))
                        .collect();
                    (false, m)
                }
            }
            (Answer::Action(a), Expected::Actions(best)) => {
                if best.contains(a) {
                    (true, Vec::new())
                } else {
                    let m = self
                        .candidates
                        .iter()
                        .filter(|c| {
                            let ties = c.value.actions();
                            ties.contains(a) && ties.len() < 4
                        })
                        .collect();
                    (false, m)
                }
            }
            (Answer::Number(_), Expected::Actions(_)) => {
                return Err(ExerciseError::AnswerKind {
                    expected: "an action (up, right, down or left)",
                })
            }
            (Answer::Action(_), Expected::Number(_)) => return Err(ExerciseError::AnswerKind { expected: "a number" }),
        };
        let d = self.shown_decimals();
        let what = self.quantity(label);
        let mut findings: Vec<Finding> = Vec::new();
        for c in matched {
            if findings.iter().any(|f| f.diagnosis == c.diagnosis) {
                continue;
            }
            findings.push(Finding {
                diagnosis: c.diagnosis,
                value: c.value.clone(),
                explanation: self.explain(c, label),
            });
        }
        let diagnosis: Vec<Diagnosis> = if correct {
            vec![Diagnosis::Correct]
        } else if findings.is_empty() {
            vec![Diagnosis::Unknown]
        } else {
            findings.iter().map(|f| f.diagnosis).collect()
        };
        let expected_text = self.expected.show(d);
        let summary = if correct {
            match &self.expected {
                Expected::Number(_) => format!(
                    "Correct: {what} = {expected_text} (an answer within ±{} counts).",
                    short(tol)
                ),
                Expected::Actions(_) => format!("Correct: {what} = {expected_text}."),
            }
        } else {
            let head = format!("Not quite: {what} = {expected_text}.");
            if findings.is_empty() {
                format!(
                    "{head} Your answer matches none of the typical mistakes (forgetting γ, the noise or the reward, averaging instead of the max, the wrong sweep, in-place values, another action): compare your arithmetic with the worked update."
                )
            } else {
                let lines: Vec<&str> = findings.iter().map(|f| f.explanation.as_str()).collect();
                let both = if findings.len() > 1 {
                    " Several mistakes give this number."
                } else {
                    ""
                };
                format!("{head}{both} {}", lines.join(" "))
            }
        };
        let worked = self.worked.to_text(label, d);
        let explanation = format!("{summary}\n\nThe update, worked out:\n{worked}");
        Ok(Verdict {
            correct,
            expected: self.expected.clone(),
            diagnosis,
            findings,
            summary,
            worked,
            explanation,
        })
    }

    /// Every mistake this question can diagnose, with the number (or arrow)
    /// it gives and its explanation: the ones that differ from the correct
    /// answer by more than the tolerance (for a lecturer's view, or to see
    /// what a typical wrong answer looks like).
    pub fn mistakes(&self) -> Vec<Finding> {
        self.mistakes_with_labels(&aima_label(&self.grid))
    }

    /// [`Self::mistakes`], naming cells with `label`.
    pub fn mistakes_with_labels(&self, label: &dyn Fn(usize) -> String) -> Vec<Finding> {
        let tol = self.question.tolerance();
        self.candidates
            .iter()
            .filter(|c| match (&c.value, &self.expected) {
                (Expected::Number(v), Expected::Number(e)) => (v - e).abs() > tol + TOLERANCE_SLACK * e.abs().max(1.0),
                (Expected::Actions(v), Expected::Actions(e)) => v.len() < 4 && v.iter().any(|a| !e.contains(a)),
                _ => false,
            })
            .map(|c| Finding {
                diagnosis: c.diagnosis,
                value: c.value.clone(),
                explanation: self.explain(c, label),
            })
            .collect()
    }

    /// A candidate's note, with cells named by `label`.
    fn note(&self, c: &Candidate, label: &dyn Fn(usize) -> String) -> String {
        let here = label(self.state);
        let evaluation = matches!(self.question.solver, Solver::Evaluation(_));
        match c.note {
            Note::Nothing => String::new(),
            Note::Where(text) => text.to_string(),
            Note::Utility { sweep } if evaluation => format!("U^π{}{here}", subscript(sweep)),
            Note::Utility { sweep } => format!("U{}{here}", subscript(sweep)),
            Note::QValue { sweep, action } => {
                let q = sweep.map_or("Q".to_string(), |k| format!("Q{}", subscript(k)));
                format!("{q}({here}, {})", action.name())
            }
            Note::Arrow => format!("π{here}"),
        }
    }

    /// The sentence that explains one matched mistake.
    fn explain(&self, c: &Candidate, label: &dyn Fn(usize) -> String) -> String {
        let p = self.grid.params();
        let d = self.shown_decimals();
        let value = c.value.show(d);
        let here = label(self.state);
        let fixed = self.question.stage == Stage::FixedPoint;
        let note = self.note(c, label);
        let where_ = if fixed { note.as_str() } else { "" };
        match c.diagnosis {
            Diagnosis::NoDiscount => format!(
                "Your number is what the update gives without the discount ({value}{where_}): you forgot the discount γ = {}; every γ·U(s') term must be multiplied by it.",
                short(p.discount)
            ),
            Diagnosis::NoNoise => format!(
                "Your number is what the update gives if the intended move always happened ({value}{where_}): with noise n = {}, {}.",
                short(p.noise),
                noise_words(p)
            ),
            Diagnosis::NoReward => match p.convention {
                RewardConvention::State => format!(
                    "Your number leaves out the reward R{here} = {} ({value}{where_}): the update is R(s) + γ · max_a Σ P(s'|s,a) U(s').",
                    short(self.grid.cell_reward(self.question.row, self.question.col))
                ),
                RewardConvention::Transition => format!(
                    "Your number leaves out the reward of the moves into non-terminal cells ({value}{where_}): each such move pays r(s') (the living reward {}, or the cell's own reward), as well as the terminals' rewards.",
                    short(p.living_reward)
                ),
            },
            Diagnosis::MeanNotMax => format!(
                "Your number is the average over the four actions ({value}{where_}): value iteration takes the best action, max_a, not the mean."
            ),
            Diagnosis::WrongSweep => {
                let asked = match self.question.stage {
                    Stage::Sweep(k) => k,
                    Stage::FixedPoint => 0,
                };
                let other = c.sweep.unwrap_or(0);
                match self.question.ask {
                    Ask::GreedyAction => format!(
                        "Your arrow is the greedy action after sweep {other} ({value}): the question asks about the arrow after sweep {asked}."
                    ),
                    _ => format!(
                        "Your number is {note} = {value}, the value of sweep {other}: the question asks about sweep {asked}."
                    ),
                }
            }
            Diagnosis::InPlace => format!(
                "Your number is what in-place updates give ({value}): each new value used at once, row by row from the top left. Synchronous value iteration computes every value of sweep k from the values of sweep k − 1 only."
            ),
            Diagnosis::WrongAction => format!(
                "Your number is {note} = {value}, the value of another action: the question asks about {}.",
                match self.question.ask {
                    Ask::QValue(a) => a.name(),
                    _ => "another action",
                }
            ),
            Diagnosis::Correct | Diagnosis::Unknown => String::new(),
        }
    }

    /// The share-link extra `(key, value)` that carries the question (the
    /// layout travels in the fragment itself).
    pub fn fragment_extra(&self) -> (&'static str, String) {
        (FRAGMENT_KEY, self.question.to_code())
    }

    /// The URL fragment (without `#`) that opens this exercise: the layout
    /// as [`crate::share`] writes it, then `;exercise=<code>`.
    pub fn to_fragment(&self) -> String {
        let (key, value) = self.fragment_extra();
        share::encode_with(&self.grid, &[(key, value)])
    }

    /// Reads a fragment made by [`Self::to_fragment`] (other extras are ignored).
    pub fn from_fragment(fragment: &str) -> Result<Self, ExerciseError> {
        let (grid, extras) = share::decode_with(fragment)?;
        let code = extras
            .iter()
            .find(|(k, _)| k == FRAGMENT_KEY)
            .map(|(_, v)| v)
            .ok_or(ExerciseError::NoExercise)?;
        Exercise::new(grid, super::Question::from_code(code)?)
    }
}

/// "the intended move happens with probability 0.8 and each perpendicular one with 0.1".
fn noise_words(p: &Params) -> String {
    let n = p.noise;
    match p.noise_model {
        NoiseModel::Perpendicular => format!(
            "the intended move happens with probability {} and each perpendicular move with {}",
            short(1.0 - n),
            short(n / 2.0)
        ),
        NoiseModel::Stay => format!(
            "the intended move happens with probability {} and the agent stays where it is with {}",
            short(1.0 - n),
            short(n)
        ),
        NoiseModel::Adjacent => format!(
            "the current cell and each other open neighbour get {} and the intended cell the rest",
            short(n)
        ),
    }
}

/// The policy a solver evaluates, checked against the grid.
fn resolve_policy(grid: &Gridworld, solver: &Solver) -> Result<Option<Policy>, ExerciseError> {
    match solver {
        Solver::ValueIteration => Ok(None),
        Solver::Evaluation(PolicySpec::Random) => Ok(Some(Policy::UniformRandom)),
        Solver::Evaluation(PolicySpec::Optimal) => {
            let model = grid.model();
            let u = value_iteration::solve(&model, SweepMode::Synchronous, &tight(FIXED_POINT_MAX_SWEEPS))
                .into_result()?
                .utility;
            Ok(Some(Policy::Deterministic(solve::greedy(&model, &u).action)))
        }
        Solver::Evaluation(PolicySpec::Arrows(arrows)) => {
            if arrows.len() != grid.cells().len() {
                return Err(ExerciseError::PolicyShape {
                    got: arrows.len(),
                    expected: grid.cells().len(),
                });
            }
            let mut policy = Vec::with_capacity(arrows.len());
            for (i, a) in arrows.iter().enumerate() {
                let (row, col) = grid.position(i);
                if grid.cell(row, col).is_open() {
                    policy.push(Some(a.ok_or(ExerciseError::PolicyMissing { row, col })?.index()));
                } else {
                    policy.push(None);
                }
            }
            Ok(Some(Policy::Deterministic(policy)))
        }
    }
}

/// The numbers every applicable mistake gives.
fn candidates(ctx: &Context, q: &Question, s: usize, read: &[f64]) -> Result<Vec<Candidate>, ExerciseError> {
    let grid = ctx.grid;
    let mut out = Vec::new();
    let ask = q.ask;
    let vi_utility = ask == Ask::Utility && ctx.policy.is_none();
    let terminal = ctx.model.is_terminal(s);
    let this_cell = Note::Where(", with the mistake in this cell's equation only");
    if !terminal {
        for (alter, diagnosis) in [
            (Alter::NoDiscount, Diagnosis::NoDiscount),
            (Alter::NoNoise, Diagnosis::NoNoise),
            (Alter::NoReward, Diagnosis::NoReward),
        ] {
            out.push(Candidate {
                diagnosis,
                value: ctx.value(s, ask, read, alter, false),
                note: this_cell,
                sweep: None,
            });
        }
        if vi_utility {
            out.push(Candidate {
                diagnosis: Diagnosis::MeanNotMax,
                value: ctx.value(s, ask, read, Alter::Correct, true),
                note: this_cell,
                sweep: None,
            });
        }
        if let Ask::QValue(a) = ask {
            for b in Action::ALL {
                if b != a {
                    let sweep = match q.stage {
                        Stage::Sweep(k) => Some(k),
                        Stage::FixedPoint => None,
                    };
                    out.push(Candidate {
                        diagnosis: Diagnosis::WrongAction,
                        value: ctx.value(s, Ask::QValue(b), read, Alter::Correct, false),
                        note: Note::QValue { sweep, action: b },
                        sweep: None,
                    });
                }
            }
        }
    }
    match q.stage {
        Stage::Sweep(k) => {
            for other in [k - 1, k + 1] {
                let value = match ask {
                    Ask::Utility if other == 0 => Some(Expected::Number(0.0)),
                    Ask::Utility => Some(Expected::Number(ctx.sweeps(other, SweepMode::Synchronous)[s])),
                    Ask::QValue(_) if other == 0 => None,
                    Ask::QValue(_) => Some(ctx.value(
                        s,
                        ask,
                        &ctx.sweeps(other - 1, SweepMode::Synchronous),
                        Alter::Correct,
                        false,
                    )),
                    Ask::GreedyAction => Some(ctx.value(
                        s,
                        ask,
                        &ctx.sweeps(other, SweepMode::Synchronous),
                        Alter::Correct,
                        false,
                    )),
                };
                if let Some(value) = value {
                    let note = match ask {
                        Ask::Utility => Note::Utility { sweep: other },
                        Ask::QValue(a) => Note::QValue {
                            sweep: Some(other),
                            action: a,
                        },
                        Ask::GreedyAction => Note::Arrow,
                    };
                    out.push(Candidate {
                        diagnosis: Diagnosis::WrongSweep,
                        value,
                        note,
                        sweep: Some(other),
                    });
                }
            }
            if !terminal {
                let value = match ask {
                    Ask::Utility => Expected::Number(ctx.sweeps(k, SweepMode::InPlace)[s]),
                    Ask::QValue(_) => ctx.value(s, ask, &ctx.in_place_read(s, k), Alter::Correct, false),
                    Ask::GreedyAction => ctx.value(s, ask, &ctx.sweeps(k, SweepMode::InPlace), Alter::Correct, false),
                };
                out.push(Candidate {
                    diagnosis: Diagnosis::InPlace,
                    value,
                    note: Note::Nothing,
                    sweep: None,
                });
            }
        }
        Stage::FixedPoint if !terminal => {
            // The same mistakes made throughout: the fixed point of the altered model.
            let p = *grid.params();
            let altered: [(Diagnosis, Option<Gridworld>); 3] = [
                (
                    Diagnosis::NoDiscount,
                    grid.with_params(Params { discount: 1.0, ..p }).ok(),
                ),
                (Diagnosis::NoNoise, grid.with_params(Params { noise: 0.0, ..p }).ok()),
                (Diagnosis::NoReward, without_rewards(grid)),
            ];
            for (diagnosis, g) in altered {
                let Some(g) = g else { continue };
                let other = Context::variant(&g, ctx.policy.clone());
                if let Ok(u) = other.fixed_point() {
                    out.push(Candidate {
                        diagnosis,
                        value: other.value(s, ask, &u, Alter::Correct, false),
                        note: Note::Where(", with the mistake made throughout: the fixed point of that model"),
                        sweep: None,
                    });
                }
            }
            if vi_utility {
                let random = Context::variant(grid, Some(Policy::UniformRandom));
                if let Ok(u) = random.fixed_point() {
                    out.push(Candidate {
                        diagnosis: Diagnosis::MeanNotMax,
                        value: Expected::Number(u[s]),
                        note: Note::Where(", averaging throughout: the utility of the uniform random policy"),
                        sweep: None,
                    });
                }
            }
        }
        Stage::FixedPoint => {}
    }
    Ok(out)
}

/// The grid without the non-terminal rewards: living reward 0, reward cells open.
fn without_rewards(grid: &Gridworld) -> Option<Gridworld> {
    let cells: Vec<Cell> = grid
        .cells()
        .iter()
        .map(|&c| if matches!(c, Cell::Reward(_)) { Cell::Open } else { c })
        .collect();
    grid.with_cells(grid.rows(), grid.cols(), cells)
        .ok()?
        .with_params(Params {
            living_reward: 0.0,
            ..*grid.params()
        })
        .ok()
}
