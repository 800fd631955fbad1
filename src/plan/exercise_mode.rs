//! The Plan view's exercise mode: a question about one cell, checked by
//! the [`crate::exercise`] engine.
//!
//! The student (or a lecturer's link) picks a cell and what is asked —
//! U_k(s) after k synchronous sweeps of value iteration from U₀ = 0,
//! Q_k(s, a), the greedy arrow π(s) = argmax_a Q_k(s, a) after sweep k, or
//! U*(s) at the fixed point. The grid then shows the values the asked
//! update reads (U_{k−1} for sweep k, U_k for the arrow after sweep k, U*
//! at the fixed point) with the asked number hidden and no arrows, so the
//! student can compute
//!
//! U_k(s) = R(s) + γ max_a Σ_{s'} P(s'|s,a) U_{k−1}(s')   (state convention)
//! U_k(s) = max_a Σ_{s'} P(s'|s,a) [r(s') + γ U_{k−1}(s')]   (transition)
//!
//! by hand, type the number (or click an arrow) and hear whether it is right
//! and, if not, which typical mistake gives that number ([`Diagnosis`]),
//! with the worked update on request. The first answer to each question
//! counts towards the running [`Score`] (kept by the page).
//!
//! On a preset with parameter puzzles (CS188's DiscountGrid and BridgeGrid)
//! the student sets γ, the noise and the living reward with the Plan view's
//! own sliders and asks whether the greedy path meets the goal.

use crate::exercise::puzzle::{self, PuzzleAnswer, PuzzleOutcome, PuzzleParams};
use crate::exercise::{Answer, Ask, Diagnosis, Exercise, Question, Solver, Stage, Verdict};
use crate::gridworld::{Action, Gridworld};
use crate::i18n::{Localize, Text};
use crate::number::{parse_number, NumberSpec};

use serde::{Deserialize, Serialize};

/// The `localStorage` key of the running score.
pub const SCORE_KEY: &str = "rl-lab.exercise-score";
/// Sweeps a question may ask about in the view (the engine allows more).
pub const MAX_VIEW_SWEEP: usize = 50;
/// Decimals a question may ask for in the view.
pub const MAX_VIEW_DECIMALS: u8 = 4;

/// What the view's question asks (all by value iteration).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum QuestionKind {
    /// U_k(s) after sweep k.
    Utility,
    /// Q_k(s, a) in sweep k.
    QValue,
    /// The greedy arrow after sweep k.
    Arrow,
    /// U*(s).
    FixedPoint,
}

impl QuestionKind {
    pub const ALL: [QuestionKind; 4] = [
        QuestionKind::Utility,
        QuestionKind::QValue,
        QuestionKind::Arrow,
        QuestionKind::FixedPoint,
    ];

    /// The id in the page (`<option value>`).
    pub fn id(self) -> &'static str {
        match self {
            QuestionKind::Utility => "utility",
            QuestionKind::QValue => "q",
            QuestionKind::Arrow => "arrow",
            QuestionKind::FixedPoint => "fixed-point",
        }
    }

    pub fn parse(id: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|k| k.id() == id)
    }

    /// Its name in the catalogue.
    pub fn label(self) -> &'static str {
        match self {
            QuestionKind::Utility => "exercise-kind-utility",
            QuestionKind::QValue => "exercise-kind-q",
            QuestionKind::Arrow => "exercise-kind-arrow",
            QuestionKind::FixedPoint => "exercise-kind-fixed-point",
        }
    }

    /// Whether a sweep number belongs to the question.
    pub fn has_sweep(self) -> bool {
        self != QuestionKind::FixedPoint
    }

    /// The kind of a question (from a link): `None` for one the view's
    /// controls do not make (policy evaluation), which is still asked.
    pub fn of(q: &Question) -> Option<Self> {
        if q.solver != Solver::ValueIteration {
            return None;
        }
        Some(match (q.ask, q.stage) {
            (Ask::Utility, Stage::Sweep(_)) => QuestionKind::Utility,
            (Ask::QValue(_), Stage::Sweep(_)) => QuestionKind::QValue,
            (Ask::GreedyAction, _) => QuestionKind::Arrow,
            (_, Stage::FixedPoint) => QuestionKind::FixedPoint,
        })
    }
}

/// Answers given and answered right (the first answer to each question).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
pub struct Score {
    pub answered: u32,
    pub correct: u32,
}

impl Score {
    /// The stored score; zero for a missing or unreadable value.
    pub fn decode(text: Option<&str>) -> Score {
        text.and_then(|t| serde_json::from_str::<Score>(t).ok())
            .filter(|s| s.correct <= s.answered)
            .unwrap_or_default()
    }
    pub fn encode(&self) -> String {
        format!("{{\"answered\":{},\"correct\":{}}}", self.answered, self.correct)
    }
}

/// Everything the exercise panel can ask for.
#[derive(Debug, Clone, PartialEq)]
pub enum ExerciseMsg {
    Open,
    Close,
    SetKind(QuestionKind),
    SetSweep(usize),
    SetAction(Action),
    SetDecimals(u8),
    /// The answer box changed (typing).
    EditAnswer(String),
    /// Check the typed number.
    Check,
    /// "Predict the arrow": the clicked direction is the answer.
    Predict(Action),
    ToggleWorked,
    ResetScore,
    /// A puzzle goal of the current preset (`None`: no puzzle).
    SetPuzzle(Option<String>),
    /// "Not possible" (`true`) or the current γ, noise and living reward.
    CheckPuzzle {
        not_possible: bool,
    },
}

/// What the last check of an answer said.
#[derive(Debug, Clone, PartialEq)]
pub struct Checked {
    /// What the student answered, as shown back ("0.70", "up").
    pub answer: String,
    pub verdict: Verdict,
}

/// The exercise mode's state.
#[derive(Debug, Clone, PartialEq)]
pub struct ExerciseMode {
    pub open: bool,
    /// What a newly picked cell is asked.
    pub kind: QuestionKind,
    pub sweep: usize,
    pub action: Action,
    pub decimals: u8,
    /// The question on the grid (a cell was picked or a link brought it).
    pub question: Option<Question>,
    /// The question with its answers, for the current layout and parameters.
    pub exercise: Option<Exercise>,
    /// Why the question cannot be asked here (a wall, a terminal's Q).
    pub problem: Option<Text>,
    /// The answer box.
    pub answer: String,
    /// A typed answer that is not a number.
    pub answer_error: Option<Text>,
    pub checked: Option<Checked>,
    pub show_worked: bool,
    /// Whether this question has been scored (only its first answer counts).
    scored: bool,
    pub score: Score,
    /// The puzzle goal picked (on a preset that has puzzles).
    pub puzzle: Option<&'static puzzle::Puzzle>,
    pub puzzle_outcome: Option<Result<PuzzleOutcome, Text>>,
    /// Whether that check was of "not possible".
    pub puzzle_not_possible: bool,
}

impl Default for ExerciseMode {
    fn default() -> Self {
        ExerciseMode {
            open: false,
            kind: QuestionKind::Utility,
            sweep: 2,
            action: Action::Up,
            decimals: 2,
            question: None,
            exercise: None,
            problem: None,
            answer: String::new(),
            answer_error: None,
            checked: None,
            show_worked: false,
            scored: false,
            score: Score::default(),
            puzzle: None,
            puzzle_outcome: None,
            puzzle_not_possible: false,
        }
    }
}

/// What a message needs from the Plan view.
pub struct Context<'a> {
    pub grid: &'a Gridworld,
    /// The preset the layout came from ("" for an edited or loaded one).
    pub preset: &'a str,
}

impl ExerciseMode {
    /// The question this mode asks about cell `(row, col)`.
    fn question_at(&self, row: usize, col: usize) -> Question {
        let stage = match self.kind {
            QuestionKind::FixedPoint => Stage::FixedPoint,
            _ => Stage::Sweep(self.sweep.max(1)),
        };
        let ask = match self.kind {
            QuestionKind::QValue => Ask::QValue(self.action),
            QuestionKind::Arrow => Ask::GreedyAction,
            QuestionKind::Utility | QuestionKind::FixedPoint => Ask::Utility,
        };
        Question {
            row,
            col,
            ask,
            solver: Solver::ValueIteration,
            stage,
            decimals: self.decimals,
            tolerance: None,
        }
    }

    /// Asks about cell `i` of `grid`.
    pub fn pick(&mut self, grid: &Gridworld, i: usize) {
        if i >= grid.cells().len() {
            return;
        }
        let (row, col) = grid.position(i);
        self.ask(grid, self.question_at(row, col));
    }

    /// Puts `question` on the grid (from a link: any solver the engine knows).
    pub fn ask(&mut self, grid: &Gridworld, question: Question) {
        if let Some(kind) = QuestionKind::of(&question) {
            self.kind = kind;
            if let Stage::Sweep(k) = question.stage {
                self.sweep = k;
            }
            if let Ask::QValue(a) = question.ask {
                self.action = a;
            }
            self.decimals = question.decimals;
        }
        self.question = Some(question);
        self.answer.clear();
        self.scored = false;
        self.rebuild(grid);
    }

    /// Recomputes the answers for a changed layout or parameters; the
    /// question stays (a check of the old numbers is dropped).
    pub fn rebuild(&mut self, grid: &Gridworld) {
        self.checked = None;
        self.answer_error = None;
        self.show_worked = false;
        self.exercise = None;
        self.problem = None;
        if let Some(q) = &self.question {
            match Exercise::new(grid.clone(), q.clone()) {
                Ok(e) => self.exercise = Some(e),
                Err(e) => self.problem = Some(e.text()),
            }
        }
        // A puzzle's verdict was for the parameters before.
        self.puzzle_outcome = None;
    }

    /// The cell asked about.
    pub fn cell(&self, grid: &Gridworld) -> Option<usize> {
        self.question
            .as_ref()
            .filter(|q| q.row < grid.rows() && q.col < grid.cols())
            .map(|q| grid.index(q.row, q.col))
    }

    /// What the grid shows: every value the asked update reads, and only
    /// the answer hidden. At sweep k the update of U_k(s) or Q_k(s, a) reads
    /// U_{k−1}, the asked cell's own included (noise can leave the agent
    /// where it is), and the answer is not among them: all are shown. At
    /// the fixed point the values read are U* itself, so the asked cell's
    /// U*(s) — the answer, or max_a Q*(s, a) — is NaN (not shown). Before a
    /// cell is picked every non-terminal cell is hidden.
    pub fn shown_values(&self, grid: &Gridworld) -> Vec<f64> {
        match &self.exercise {
            Some(e) => {
                let mut u = e.read_values().to_vec();
                let q = e.question();
                if q.stage == Stage::FixedPoint && q.ask != Ask::GreedyAction {
                    if let Some(v) = u.get_mut(e.state()) {
                        *v = f64::NAN;
                    }
                }
                u
            }
            None => grid
                .cells()
                .iter()
                .enumerate()
                .map(|(i, c)| {
                    if c.is_terminal() {
                        let (r, col) = grid.position(i);
                        grid.cell_reward(r, col)
                    } else {
                        f64::NAN
                    }
                })
                .collect(),
        }
    }

    /// Checks `answer` and scores it if it is this question's first.
    fn judge(&mut self, answer: Answer, shown: String, label: &dyn Fn(usize) -> String) {
        let Some(e) = &self.exercise else { return };
        match e.check_with_labels(&answer, label) {
            Ok(verdict) => {
                if !self.scored {
                    self.scored = true;
                    self.score.answered += 1;
                    if verdict.correct {
                        self.score.correct += 1;
                    }
                }
                self.answer_error = None;
                self.checked = Some(Checked { answer: shown, verdict });
            }
            Err(err) => self.answer_error = Some(err.text()),
        }
    }

    /// Applies one message; `label` names cells as the view does.
    pub fn apply(&mut self, msg: ExerciseMsg, ctx: &Context, label: &dyn Fn(usize) -> String) {
        let grid = ctx.grid;
        let re_ask = |m: &mut ExerciseMode| {
            if let Some(q) = &m.question {
                let (row, col) = (q.row, q.col);
                let q = m.question_at(row, col);
                m.ask(grid, q);
            }
        };
        match msg {
            ExerciseMsg::Open => {
                self.open = true;
                self.puzzle = self.puzzle.filter(|p| p.preset == ctx.preset);
                self.rebuild(grid);
            }
            ExerciseMsg::Close => self.open = false,
            ExerciseMsg::SetKind(k) => {
                self.kind = k;
                re_ask(self);
            }
            ExerciseMsg::SetSweep(k) => {
                self.sweep = k.clamp(1, MAX_VIEW_SWEEP);
                re_ask(self);
            }
            ExerciseMsg::SetAction(a) => {
                self.action = a;
                re_ask(self);
            }
            ExerciseMsg::SetDecimals(d) => {
                self.decimals = d.min(MAX_VIEW_DECIMALS);
                re_ask(self);
            }
            ExerciseMsg::EditAnswer(text) => {
                self.answer = text;
                self.answer_error = None;
            }
            ExerciseMsg::Check => {
                let spec = NumberSpec::range(f64::MIN, f64::MAX);
                match parse_number(&self.answer, &spec) {
                    Ok(x) => {
                        let shown = self.answer.trim().to_string();
                        self.judge(Answer::Number(x), shown, label);
                    }
                    Err(e) => self.answer_error = Some(e.text()),
                }
            }
            ExerciseMsg::Predict(a) => self.judge(Answer::Action(a), a.name().to_string(), label),
            ExerciseMsg::ToggleWorked => self.show_worked = !self.show_worked,
            ExerciseMsg::ResetScore => self.score = Score::default(),
            ExerciseMsg::SetPuzzle(id) => {
                self.puzzle = id.and_then(|id| puzzle::find(ctx.preset, &id));
                self.puzzle_outcome = None;
            }
            ExerciseMsg::CheckPuzzle { not_possible } => {
                // A goal of the preset before another was picked is no longer offered.
                self.puzzle = self.puzzle.filter(|p| p.preset == ctx.preset);
                if let Some(p) = self.puzzle {
                    let params = grid.params();
                    let answer = if not_possible {
                        PuzzleAnswer::NotPossible
                    } else {
                        PuzzleAnswer::Params(PuzzleParams {
                            discount: params.discount,
                            noise: params.noise,
                            living_reward: params.living_reward,
                        })
                    };
                    self.puzzle_outcome = Some(p.check(&answer).map_err(|e| e.text()));
                    self.puzzle_not_possible = not_possible;
                }
            }
        }
    }

    /// The share-link extra of the question on the grid.
    pub fn link_extra(&self) -> Option<(&'static str, String)> {
        let q = self.question.as_ref().filter(|_| self.open)?;
        Some((crate::exercise::check::FRAGMENT_KEY, q.to_code()))
    }
}

/// The diagnosis in the catalogue: `exercise-why-<name>`.
pub fn diagnosis_id(d: Diagnosis) -> &'static str {
    match d {
        Diagnosis::Correct => "exercise-why-correct",
        Diagnosis::NoDiscount => "exercise-why-no_discount",
        Diagnosis::NoNoise => "exercise-why-no_noise",
        Diagnosis::NoReward => "exercise-why-no_reward",
        Diagnosis::MeanNotMax => "exercise-why-mean_not_max",
        Diagnosis::WrongSweep => "exercise-why-wrong_sweep",
        Diagnosis::InPlace => "exercise-why-in_place",
        Diagnosis::WrongAction => "exercise-why-wrong_action",
        Diagnosis::Unknown => "exercise-why-unknown",
    }
}

/// A puzzle goal's title in the catalogue: `puzzle-<id>`.
pub fn puzzle_title(id: &str) -> &'static str {
    match id {
        "close-risky" => "puzzle-close-risky",
        "close-safe" => "puzzle-close-safe",
        "distant-risky" => "puzzle-distant-risky",
        "distant-safe" => "puzzle-distant-safe",
        "avoid-exits" => "puzzle-avoid-exits",
        "cross-bridge" => "puzzle-cross-bridge",
        "cross-bridge-discount-only" => "puzzle-cross-bridge-discount-only",
        "cross-bridge-noisy" => "puzzle-cross-bridge-noisy",
        _ => "exercise-puzzle-none",
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::gridworld::presets;

    fn aima() -> Gridworld {
        presets::find("aima-4x3").unwrap().layout()
    }

    fn label(g: &Gridworld) -> impl Fn(usize) -> String + '_ {
        crate::exercise::worked::aima_label(g)
    }

    #[test]
    fn u2_without_the_discount_is_diagnosed_and_scored_once() {
        let g = aima();
        let ctx = Context {
            grid: &g,
            preset: "aima-4x3",
        };
        let mut m = ExerciseMode::default();
        m.apply(ExerciseMsg::Open, &ctx, &label(&g));
        m.pick(&g, g.index(0, 2)); // (3,3), next to the +1 exit
                                   // U₂(3,3) on AIMA's grid (γ = 1): −0.04 + 0.8·1 + 0.1·(−0.04) + 0.1·(−0.04) = 0.752.
        m.apply(ExerciseMsg::EditAnswer("0.75".into()), &ctx, &label(&g));
        m.apply(ExerciseMsg::Check, &ctx, &label(&g));
        assert!(m.checked.as_ref().unwrap().verdict.correct);
        assert_eq!(
            m.score,
            Score {
                answered: 1,
                correct: 1
            }
        );
        // A second answer to the same question does not count again.
        m.apply(ExerciseMsg::EditAnswer("5".into()), &ctx, &label(&g));
        m.apply(ExerciseMsg::Check, &ctx, &label(&g));
        assert!(!m.checked.as_ref().unwrap().verdict.correct);
        assert_eq!(
            m.score,
            Score {
                answered: 1,
                correct: 1
            }
        );
    }

    #[test]
    fn the_number_without_gamma_says_no_discount() {
        // γ = 0.9 on the AIMA layout: U₂ of (3,3) with γ left out is R + max Σ P U₁.
        let g = aima()
            .with_params(crate::gridworld::Params {
                discount: 0.9,
                ..*aima().params()
            })
            .unwrap();
        let ctx = Context { grid: &g, preset: "" };
        let mut m = ExerciseMode::default();
        m.apply(ExerciseMsg::Open, &ctx, &label(&g));
        m.pick(&g, g.index(0, 2));
        // By hand: U₁(s) = R(s) = −0.04 for open cells, U(+1) = 1. Moving right from (3,3):
        // 0.8·1 + 0.1·U₁(3,3) + 0.1·U₁(3,2) = 0.8 − 0.004 − 0.004 = 0.792; with γ: −0.04 + 0.9·0.792 = 0.6728,
        // without γ: −0.04 + 0.792 = 0.752.
        let e = m.exercise.as_ref().unwrap();
        assert!((e.expected().number().unwrap() - 0.6728).abs() < 1e-9);
        m.apply(ExerciseMsg::EditAnswer("0.75".into()), &ctx, &label(&g));
        m.apply(ExerciseMsg::Check, &ctx, &label(&g));
        let v = &m.checked.as_ref().unwrap().verdict;
        assert!(!v.correct);
        assert!(v.diagnosis.contains(&Diagnosis::NoDiscount), "{:?}", v.diagnosis);
        assert_eq!(
            m.score,
            Score {
                answered: 1,
                correct: 0
            }
        );
    }

    #[test]
    fn the_grid_shows_the_values_read_with_the_asked_one_hidden() {
        let g = aima();
        let ctx = Context {
            grid: &g,
            preset: "aima-4x3",
        };
        let mut m = ExerciseMode::default();
        m.apply(ExerciseMsg::Open, &ctx, &label(&g));
        // Before a pick: open cells hidden, terminals show their reward.
        let before = m.shown_values(&g);
        assert!(before[g.index(2, 0)].is_nan());
        assert_eq!(before[g.index(0, 3)], 1.0);
        m.pick(&g, g.index(2, 0));
        let shown = m.shown_values(&g);
        // U₂(1,1) reads U₁ of its neighbours and of itself (the 0.1 of the
        // noise that bumps into the wall): every one is shown.
        let read = m.exercise.as_ref().unwrap().read_values().to_vec();
        assert_eq!(m.exercise.as_ref().unwrap().question().stage, Stage::Sweep(2));
        for (i, v) in shown.iter().enumerate() {
            if !g.cells()[i].is_wall() {
                assert_eq!(v.to_bits(), read[i].to_bits(), "cell {i} shows what the update reads");
            }
        }
        assert!((shown[g.index(2, 0)] + 0.04).abs() < 1e-12, "the asked cell's own U₁");
        // U₁ = R(s) = −0.04 in the other open cells.
        assert!((shown[g.index(2, 1)] + 0.04).abs() < 1e-12);
        // At the fixed point the asked cell's U* is the answer: hidden.
        m.apply(ExerciseMsg::SetKind(QuestionKind::FixedPoint), &ctx, &label(&g));
        let shown = m.shown_values(&g);
        assert!(shown[g.index(2, 0)].is_nan());
        assert!(shown[g.index(2, 1)].is_finite());
        m.apply(ExerciseMsg::SetKind(QuestionKind::Utility), &ctx, &label(&g));
        // The arrow question shows every value it reads (U₂ itself).
        m.apply(ExerciseMsg::SetKind(QuestionKind::Arrow), &ctx, &label(&g));
        assert!(m
            .shown_values(&g)
            .iter()
            .enumerate()
            .all(|(i, v)| g.cells()[i].is_wall() || v.is_finite()));
    }

    #[test]
    fn predict_the_arrow_and_a_wall_or_terminal_is_refused_in_words() {
        let g = aima();
        let ctx = Context {
            grid: &g,
            preset: "aima-4x3",
        };
        let mut m = ExerciseMode {
            kind: QuestionKind::Arrow,
            ..ExerciseMode::default()
        };
        m.apply(ExerciseMsg::Open, &ctx, &label(&g));
        m.apply(ExerciseMsg::SetKind(QuestionKind::FixedPoint), &ctx, &label(&g));
        m.apply(ExerciseMsg::SetKind(QuestionKind::Arrow), &ctx, &label(&g));
        m.pick(&g, g.index(2, 0));
        // AIMA Figure 17.2: the start cell's optimal action is up; after many sweeps too.
        m.apply(ExerciseMsg::SetSweep(50), &ctx, &label(&g));
        m.apply(ExerciseMsg::Predict(Action::Up), &ctx, &label(&g));
        assert!(m.checked.as_ref().unwrap().verdict.correct);
        m.pick(&g, g.index(1, 1));
        assert_eq!(m.problem.as_ref().map(|t| t.id.as_ref()), Some("error-exercise-wall"));
        m.pick(&g, g.index(0, 3));
        assert_eq!(
            m.problem.as_ref().map(|t| t.id.as_ref()),
            Some("error-exercise-terminal")
        );
    }

    #[test]
    fn a_bad_answer_is_refused_and_scores_nothing() {
        let g = aima();
        let ctx = Context { grid: &g, preset: "" };
        let mut m = ExerciseMode::default();
        m.apply(ExerciseMsg::Open, &ctx, &label(&g));
        m.pick(&g, g.index(2, 0));
        m.apply(ExerciseMsg::EditAnswer("zero point seven".into()), &ctx, &label(&g));
        m.apply(ExerciseMsg::Check, &ctx, &label(&g));
        assert!(m.answer_error.is_some() && m.checked.is_none());
        assert_eq!(m.score, Score::default());
        // A decimal comma is a number.
        m.apply(ExerciseMsg::EditAnswer("-0,08".into()), &ctx, &label(&g));
        m.apply(ExerciseMsg::Check, &ctx, &label(&g));
        assert!(
            m.checked.as_ref().unwrap().verdict.correct,
            "U₂(1,1) = −0.08 on AIMA's grid"
        );
    }

    #[test]
    fn every_puzzle_and_diagnosis_has_its_words() {
        let ids = crate::i18n::ids(crate::i18n::Lang::En);
        for p in puzzle::PUZZLES {
            assert_eq!(puzzle_title(p.id), format!("puzzle-{}", p.id));
            assert!(ids.iter().any(|i| i == puzzle_title(p.id)), "{}", p.id);
        }
        for d in Diagnosis::ALL {
            assert!(ids.iter().any(|i| i == diagnosis_id(d)), "{}", d.name());
        }
        for k in QuestionKind::ALL {
            assert_eq!(QuestionKind::parse(k.id()), Some(k));
        }
    }

    #[test]
    fn the_score_reads_back_and_ignores_damage() {
        let s = Score {
            answered: 7,
            correct: 5,
        };
        assert_eq!(Score::decode(Some(&s.encode())), s);
        assert_eq!(Score::decode(Some("{\"answered\":1,\"correct\":3}")), Score::default());
        assert_eq!(Score::decode(Some("not json")), Score::default());
        assert_eq!(Score::decode(None), Score::default());
    }

    #[test]
    fn a_puzzle_is_checked_with_the_sliders_parameters() {
        let p = puzzle::find("cs188-discount", "close-risky").unwrap();
        let solution = p.solution.unwrap();
        let g = p
            .layout()
            .with_params(crate::gridworld::Params {
                discount: solution.discount,
                noise: solution.noise,
                living_reward: solution.living_reward,
                ..*p.layout().params()
            })
            .unwrap();
        let ctx = Context {
            grid: &g,
            preset: "cs188-discount",
        };
        let mut m = ExerciseMode::default();
        m.apply(ExerciseMsg::Open, &ctx, &label(&g));
        m.apply(ExerciseMsg::SetPuzzle(Some("close-risky".into())), &ctx, &label(&g));
        m.apply(ExerciseMsg::CheckPuzzle { not_possible: false }, &ctx, &label(&g));
        assert!(m.puzzle_outcome.as_ref().unwrap().as_ref().unwrap().achieved);
        m.apply(ExerciseMsg::CheckPuzzle { not_possible: true }, &ctx, &label(&g));
        assert!(!m.puzzle_outcome.as_ref().unwrap().as_ref().unwrap().achieved);
        // A goal of another preset is not offered.
        m.apply(ExerciseMsg::SetPuzzle(Some("cross-bridge".into())), &ctx, &label(&g));
        assert!(m.puzzle.is_none());
    }
}
