//! The Plan view's state ([`PlanLab`]): value and policy iteration on a
//! known model, in named parts —
//! - [`Problem`]: the layout with its parameters, its compiled model and
//!   value iteration's answer, re-solved on every change ("Solve instantly");
//! - [`Stepping`]: an algorithm stepped one sweep or one state at a time
//!   (a [`crate::solve::lecture::Lecture`]), Run at a rate, the history;
//! - [`EditorState`]: edit mode, the painting tools, undo/redo, the layout text;
//! - [`Prefs`]: how the values are shown (kept when another preset is picked);
//! - [`ExerciseMode`]: a question about a cell, the student's answer checked;
//! - the selection, the notice, "My layouts" and the share link.
//!
//! Every change is a [`PlanMsg`] applied by [`Lab::apply`]; Run advances in
//! [`Lab::frame`] at the speed slider's rate. Start-up input (the page's URL
//! fragment, the saved state) comes in through [`PlanLab::start`]; nothing
//! here touches the browser.

pub mod editor;
pub mod embed;
pub mod exercise_mode;
pub mod keys;
pub mod presenter;
pub mod problem;
pub mod stepping;

pub use editor::{EditorState, LayoutTextError, TextBox, Tool};
pub use exercise_mode::{ExerciseMode, ExerciseMsg, QuestionKind, Score};
pub use problem::{solve_live, Problem, Refining, Solved, Start, MAX_SWEEPS};
pub use stepping::{Mode, RunClock, StepChoice, StepKind, Stepping, MAX_SPEED, MIN_SPEED};

use crate::gridworld::coords::CoordStyle;
use crate::gridworld::edit::{self, Edge};
use crate::gridworld::{layout, presets, Gridworld, NoiseModel, Params, RewardConvention};
use crate::i18n::{Localize, Text};
use crate::lab::Lab;
use crate::mdp::Model;
use crate::notice::Notice;
use crate::saved::{Saved, SavedLayout};
use crate::solve::lecture::Algorithm;
use crate::solve::{self, BackupRecord, Greedy, Policy, Stopping};
use std::rc::Rc;

/// How the values are shown; kept when another preset is picked.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Prefs {
    /// Decimal places of the values printed in the cells.
    pub decimals: usize,
    pub show_q: bool,
    pub show_equation: bool,
    pub coords: CoordStyle,
}

impl Default for Prefs {
    fn default() -> Self {
        Prefs {
            decimals: 2,
            show_q: false,
            show_equation: false,
            coords: CoordStyle::AimaXy,
        }
    }
}

/// What the grid shows right now.
#[derive(Debug, Clone, PartialEq)]
pub struct Display {
    pub utility: Rc<Vec<f64>>,
    /// Arrows: the greedy ties (value iteration, live) or π (evaluation, PI).
    pub greedy: Rc<Greedy>,
    /// Q(s, a) per cell for the Q-values view (None for walls and terminals;
    /// empty while the view is off).
    pub q: Rc<Vec<Option<[f64; 4]>>>,
}

/// How the actions' values combine into U(s) in the explained update.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Combine {
    /// max_a (value iteration, prioritized sweeping, the solved view).
    Max,
    /// π(s) = a (policy evaluation, policy iteration).
    Policy(usize),
    /// The uniform random policy's average.
    Average,
}

/// The selected cell's update, ready for the explain panel.
#[derive(Debug, Clone, PartialEq)]
pub struct Explanation {
    pub record: BackupRecord,
    pub combine: Combine,
    /// Where the numbers come from ("at convergence", "its update in sweep 3, …").
    pub context: Text,
}

/// A value the UI must store for the user: the unreadable saved state,
/// kept under its own key.
#[derive(Debug, Clone, PartialEq)]
pub struct Backup {
    pub key: String,
    pub value: String,
}

/// Everything the Plan view can ask for.
#[derive(Debug, Clone, PartialEq)]
pub enum PlanMsg {
    SelectPreset(String),
    SetDiscount(f64),
    SetNoise(f64),
    SetNoiseModel(NoiseModel),
    SetLivingReward(f64),
    SetConvention(RewardConvention),
    SetDecimals(usize),
    /// A typed entry that was refused: show why, change nothing.
    Invalid(Text),
    SetMode(Mode),
    Step(StepKind),
    Reset,
    ToggleRun,
    SetSpeed(f64),
    ScrubHistory(Option<usize>),
    /// A cell was clicked or chosen with the keyboard.
    ClickCell(usize),
    /// Moves the selection by (Δrow, Δcol) (arrow keys).
    MoveSelection(isize, isize),
    Hover(Option<usize>),
    ToggleQ,
    ToggleEquation,
    SetCoords(CoordStyle),
    ToggleHelp,
    CloseOverlays,
    ToggleEdit,
    SetTool(Tool),
    SetTerminalValue(f64),
    SetRewardValue(f64),
    /// Pointer down on a cell in edit mode: starts a stroke and paints.
    PaintStart(usize),
    /// The pointer entered a cell: paints if a stroke is going on.
    PaintEnter(usize),
    PaintEnd,
    Undo,
    Redo,
    AddLine(Edge),
    RemoveLine(Edge),
    Resize(usize, usize),
    /// The layout text box changed (typing).
    EditText(String),
    /// Apply the text box: parse it; keep the layout on an error.
    ApplyText,
    /// A file was loaded or dropped.
    ImportFile {
        name: String,
        text: String,
    },
    /// Save the layout in "My layouts" under a name: an empty name is
    /// refused, a name in use asks first ([`EditorState::confirm_replace`]).
    SaveLayout(String),
    /// The answer to "replace the layout of that name?".
    ConfirmReplace(bool),
    LoadLayout(usize),
    RenameLayout(usize, String),
    DeleteLayout(usize),
    /// Open a share link (its fragment) in place: the layout and settings it
    /// carries; "My layouts" stay.
    OpenLink(String),
    /// Make the share link.
    MakeLink,
    /// Whether the browser put the share link on the clipboard.
    LinkCopied(bool),
    /// The browser could not keep the [`Backup`] of an unreadable saved state.
    BackupFailed,
    /// The exercise mode.
    Exercise(ExerciseMsg),
}

/// The Plan view's state.
#[derive(Debug, Clone)]
pub struct PlanLab {
    pub problem: Problem,
    pub stepping: Stepping,
    pub editor: EditorState,
    pub prefs: Prefs,
    pub selected: Option<usize>,
    pub hover: Option<usize>,
    pub help_open: bool,
    pub notice: Option<Notice>,
    /// "My layouts".
    pub saved: Vec<SavedLayout>,
    /// The fragment of the last share link made.
    pub share_link: Option<String>,
    /// Whether that link is on the clipboard (`None` until the browser says).
    pub link_copied: Option<bool>,
    pub display: Display,
    pub exercise: ExerciseMode,
    /// The page's clock (ms), to time solves; a constant natively.
    clock: fn() -> f64,
}

fn no_clock() -> f64 {
    0.0
}

impl Default for PlanLab {
    fn default() -> Self {
        Self::new()
    }
}

impl PlanLab {
    /// The default preset.
    pub fn new() -> Self {
        Self::with_clock(no_clock)
    }

    /// The default preset, timing solves with `clock`.
    pub fn with_clock(clock: fn() -> f64) -> Self {
        Self::from_preset(presets::DEFAULT_PRESET, clock)
    }

    fn from_preset(id: &str, clock: fn() -> f64) -> Self {
        let preset = presets::find(id).unwrap_or(&presets::PRESETS[0]);
        Self::from_grid(preset.id.to_string(), preset.layout(), clock)
    }

    fn from_grid(preset: String, grid: Gridworld, clock: fn() -> f64) -> Self {
        let mut problem = Problem::new(preset, grid, &clock);
        let lecture = StepChoice::ValueIteration.lecture(&mut problem);
        let mut lab = PlanLab {
            notice: problem.convergence_notice(),
            editor: EditorState::new(&problem.grid),
            problem,
            stepping: Stepping::new(lecture),
            prefs: Prefs::default(),
            selected: None,
            hover: None,
            help_open: false,
            saved: Vec::new(),
            share_link: None,
            link_copied: None,
            exercise: ExerciseMode::default(),
            display: Display {
                utility: Rc::new(Vec::new()),
                greedy: Rc::new(Greedy {
                    action: Vec::new(),
                    ties: Vec::new(),
                }),
                q: Rc::new(Vec::new()),
            },
            clock,
        };
        lab.refresh_display();
        lab
    }

    /// The state a share link (URL fragment) describes; the default layout
    /// with a message when the fragment is damaged.
    pub fn from_fragment(fragment: &str, clock: fn() -> f64) -> Self {
        let fragment = fragment.trim_start_matches('#');
        if fragment.is_empty() {
            return Self::with_clock(clock);
        }
        match crate::share::decode_with(fragment) {
            Ok((grid, extras)) => {
                let mut lab = Self::from_grid(String::new(), grid, clock);
                for (k, v) in extras {
                    match k.as_str() {
                        "decimals" => lab.prefs.decimals = v.parse::<usize>().unwrap_or(2).min(6),
                        "q" => lab.prefs.show_q = v == "1",
                        "coords" => lab.prefs.coords = CoordStyle::parse(&v).unwrap_or(lab.prefs.coords),
                        "mode" => {
                            if let Some(choice) = StepChoice::parse(&v) {
                                lab.stepping.mode = Mode::Step(choice);
                                lab.stepping.lecture = choice.lecture(&mut lab.problem);
                            }
                        }
                        crate::exercise::check::FRAGMENT_KEY => match crate::exercise::Question::from_code(&v) {
                            Ok(q) => {
                                lab.stepping.mode = Mode::Live;
                                lab.exercise.open = true;
                                let grid = lab.problem.grid.clone();
                                if q.row < grid.rows() && q.col < grid.cols() {
                                    lab.selected = Some(grid.index(q.row, q.col));
                                }
                                lab.exercise.ask(&grid, q);
                            }
                            Err(e) => {
                                lab.notice = Some(Notice::error(
                                    Text::new("notice-bad-exercise-link").arg("error", e.text()),
                                ))
                            }
                        },
                        _ => {}
                    }
                }
                lab.refresh_display();
                lab
            }
            Err(e) => {
                let mut lab = Self::with_clock(clock);
                lab.notice = Some(Notice::error(Text::new("notice-bad-link").arg("error", e.text())));
                lab
            }
        }
    }

    /// The state at start-up: from the page's URL fragment `hash` if it has
    /// one, else from the saved state `stored` (the text in `localStorage`),
    /// else the default. "My layouts" are restored either way. An unreadable
    /// saved value gets a notice and a [`Backup`] under
    /// `crate::saved::BACKUP_PREFIX` + `now_ms`, which the caller stores.
    pub fn start(hash: &str, stored: Option<&str>, now_ms: f64, clock: fn() -> f64) -> (Self, Option<Backup>) {
        let (saved, problem, backup) = match stored.map(crate::saved::decode) {
            None => (None, None, None),
            Some(Ok(s)) => (Some(s), None, None),
            Some(Err(e)) => {
                let key = format!("{}{}", crate::saved::BACKUP_PREFIX, now_ms.max(0.0) as u64);
                let text = Text::new("notice-restore-failed")
                    .arg("error", e.text())
                    .arg("key", key.as_str());
                let backup = stored.map(|v| Backup {
                    key,
                    value: v.to_string(),
                });
                (None, Some(text), backup)
            }
        };
        // A damaged link opens nothing: the page comes back as the user left
        // it (their own layout, not the default), with the link's error.
        let link_error = match hash.trim_start_matches('#') {
            "" => None,
            fragment => match crate::share::decode_with(fragment) {
                Ok(_) => {
                    let mut lab = Self::from_fragment(hash, clock);
                    if let Some(s) = saved {
                        lab.saved = s.layouts;
                    }
                    return (lab, backup);
                }
                Err(e) => Some(e),
            },
        };
        let mut lab = Self::with_clock(clock);
        match saved {
            Some(s) => {
                let preset = s.preset.clone();
                lab.set_grid(s.current);
                lab.problem.preset = preset;
                lab.saved = s.layouts;
                // Back to the algorithm the user was stepping, from its start.
                if let Some(choice) = s.mode.as_deref().and_then(StepChoice::parse) {
                    lab.stepping.mode = Mode::Step(choice);
                    lab.stepping.lecture = choice.lecture(&mut lab.problem);
                }
                lab.refresh_display();
            }
            None => {
                if let Some(text) = problem {
                    lab.notice = Some(Notice::error(text));
                }
            }
        }
        if let Some(e) = link_error {
            let text = if stored.is_some() && lab.notice.is_none() {
                "notice-bad-link-kept"
            } else {
                "notice-bad-link"
            };
            lab.notice = Some(Notice::error(Text::new(text).arg("error", e.text())));
        }
        (lab, backup)
    }

    pub fn grid(&self) -> &Rc<Gridworld> {
        &self.problem.grid
    }

    /// The layout's title for the header: a preset's title in `lang`;
    /// "(edited)" after it once its layout was changed (a preset's name
    /// on a layout that is no longer that preset); else the layout's name.
    pub fn title(&self, lang: crate::i18n::Lang) -> String {
        let name = self.problem.grid.name();
        if let Some(p) = presets::find(&self.problem.preset) {
            return crate::i18n::tr(lang, &p.title_id());
        }
        match presets::PRESETS.iter().find(|p| p.name() == name) {
            Some(p) => crate::i18n::format(
                lang,
                "app-subtitle-edited",
                &[("name", crate::i18n::tr(lang, &p.title_id()).into())],
            ),
            None => name.to_string(),
        }
    }

    /// What to keep in `localStorage`.
    pub fn to_saved(&self) -> Saved {
        Saved {
            preset: self.problem.preset.clone(),
            current: (*self.problem.grid).clone(),
            layouts: self.saved.clone(),
            mode: self.step_choice().map(|c| c.id().to_string()),
        }
    }

    /// The share-link fragment of this state.
    pub fn fragment(&self) -> String {
        let mut extras = vec![("decimals", self.prefs.decimals.to_string())];
        if let Mode::Step(c) = self.stepping.mode {
            extras.push(("mode", c.id().to_string()));
        }
        if self.prefs.show_q {
            extras.push(("q", "1".into()));
        }
        extras.push(("coords", self.prefs.coords.id().to_string()));
        extras.extend(self.exercise.link_extra());
        crate::share::encode_with(&self.problem.grid, &extras)
    }

    pub fn step_choice(&self) -> Option<StepChoice> {
        self.stepping.mode.choice()
    }

    /// The recorded sweeps the history slider scrubs.
    pub fn history_len(&self) -> usize {
        self.stepping.lecture.log().len()
    }

    /// The state just backed up (highlighted), while stepping.
    pub fn current(&self) -> Option<usize> {
        self.step_choice()
            .and(self.stepping.lecture.last_state())
            .filter(|_| self.stepping.history_view.is_none())
    }

    /// The possible successors of [`PlanLab::current`].
    pub fn successors(&self) -> Vec<usize> {
        let model = &*self.problem.model;
        let mut next = Vec::new();
        if let Some(s) = self.current() {
            if !model.is_terminal(s) {
                for a in 0..4 {
                    model.for_each_outcome(s, a, &mut |o| {
                        if o.next != s && !next.contains(&o.next) {
                            next.push(o.next)
                        }
                    });
                }
            }
        }
        next
    }

    /// The states whose action the last policy improvement changed.
    pub fn changed(&self) -> Vec<usize> {
        if self.step_choice() == Some(StepChoice::PolicyIteration) {
            self.stepping.lecture.changed().to_vec()
        } else {
            Vec::new()
        }
    }

    /// The selected cell's update, with its numbers (none for a wall).
    pub fn explanation(&self) -> Option<Explanation> {
        let g = &self.problem.grid;
        let s = self
            .selected
            .filter(|&s| s < g.cells().len() && !g.cells()[s].is_wall())?;
        let model = &*self.problem.model;
        let lecture = &self.stepping.lecture;
        let (record, context) = match self.step_choice() {
            None => (
                solve::record(model, s, &self.problem.solved.utility),
                Text::new("context-converged"),
            ),
            Some(_) => (lecture.explain(model, s), lecture.context(model, s)),
        };
        let combine = match lecture.algorithm() {
            _ if self.step_choice().is_none() => Combine::Max,
            Algorithm::PolicyEvaluation(Policy::UniformRandom) => Combine::Average,
            Algorithm::PolicyEvaluation(_) | Algorithm::PolicyIteration => {
                Combine::Policy(lecture.policy()[s].unwrap_or(0))
            }
            _ => Combine::Max,
        };
        Some(Explanation {
            record,
            combine,
            context,
        })
    }

    /// max |ΔU| of each recorded sweep.
    pub fn residuals(&self) -> Vec<f64> {
        self.stepping.lecture.log().iter().map(|e| e.residual).collect()
    }

    /// The stopping threshold ε(1 − γ)/γ (None when it is not finite: γ = 0).
    pub fn threshold(&self) -> Option<f64> {
        Some(Stopping::default().threshold(self.problem.grid.params().discount)).filter(|t| t.is_finite())
    }

    /// The selected cell's utility at U₀ and after each recorded sweep, with
    /// the chart's title.
    pub fn cell_series(&self) -> Option<(Text, Vec<f64>)> {
        let g = &self.problem.grid;
        let s = self
            .selected
            .filter(|&s| s < g.cells().len() && !g.cells()[s].is_wall())?;
        let (r, c) = g.position(s);
        let mut values = vec![0.0];
        values.extend(self.stepping.lecture.log().iter().map(|e| e.utility[s]));
        Some((
            Text::new("chart-cell-title").arg("cell", self.prefs.coords.format(g, r, c)),
            values,
        ))
    }

    /// Applies new parameters: re-solves the live view; while stepping, the
    /// lecture keeps its utilities and continues with the new model.
    fn set_params(&mut self, params: Params) {
        match self.problem.grid.with_params(params) {
            Ok(grid) => {
                self.problem = self.problem.reparametrised(grid, &self.clock);
                self.notice = if self.stepping.mode == Mode::Live {
                    self.problem.convergence_notice()
                } else {
                    None
                };
                // The layout text follows when the solve has settled (a drag on
                // a big grid would re-lay out its whole text on every move).
                if !self.editor.text_box.dirty && self.problem.refining().is_none() {
                    self.editor.text_box = TextBox::of(&self.problem.grid);
                }
                self.stepping.lecture.unconverge();
                // What the last step said ("converged", "the policy is
                // optimal") was of the model before the change.
                self.stepping.last_event = Text::empty();
                if self.exercise.open {
                    self.exercise.rebuild(&self.problem.grid);
                }
            }
            Err(e) => self.notice = Some(Notice::error(e.text())),
        }
    }

    /// Puts an edited or imported layout in place (recording undo unless
    /// `record` is false).
    fn replace_grid(&mut self, grid: Gridworld, record: bool) {
        if record && grid != *self.problem.grid {
            let before = (*self.problem.grid).clone();
            self.editor.history.record(&before);
        }
        self.set_grid(grid);
    }

    /// Re-solves a new layout, restarts the stepper on it, refreshes the text box.
    fn set_grid(&mut self, grid: Gridworld) {
        if self.selected.is_some_and(|s| s >= grid.cells().len()) {
            self.selected = None;
        }
        self.problem = self.problem.edited(String::new(), grid, &self.clock);
        self.notice = self.problem.convergence_notice();
        let choice = self.step_choice().unwrap_or(StepChoice::ValueIteration);
        self.stepping.lecture = choice.lecture(&mut self.problem);
        // During a stroke the text follows at its end: a stroke over a big
        // grid would re-lay out the whole layout text on every cell.
        if self.editor.stroke.is_none() {
            self.editor.text_box = TextBox::of(&self.problem.grid);
        }
        self.stepping.running = false;
        self.stepping.history_view = None;
        // The last step was of another lecture.
        self.stepping.last_event = Text::empty();
        if self.exercise.open {
            self.exercise.rebuild(&self.problem.grid);
        }
    }

    fn edit_error(&mut self, what: Text, e: Text) {
        self.notice = Some(Notice::error(
            Text::new("notice-edit-refused").arg("what", what).arg("error", e),
        ));
    }

    fn paint(&mut self, i: usize) {
        let (r, c) = self.problem.grid.position(i);
        let cell = self.editor.tool_cell();
        if self.problem.grid.cell(r, c) == cell {
            return;
        }
        match edit::set_cell(&self.problem.grid, r, c, cell) {
            Ok(g) => self.set_grid(g),
            Err(e) => self.edit_error(Text::new("edit-cannot-paint"), e.text()),
        }
    }

    fn step(&mut self, kind: StepKind) {
        let (grid, model) = (self.problem.grid.clone(), self.problem.model.clone());
        self.stepping.step(kind, &grid, &model, self.prefs.coords);
    }

    /// Recomputes what the grid shows.
    fn refresh_display(&mut self) {
        if self.exercise.open {
            // The values the asked update reads, the answer hidden, no arrows.
            let g = &self.problem.grid;
            let n = g.cells().len();
            self.display = Display {
                utility: Rc::new(self.exercise.shown_values(g)),
                greedy: Rc::new(Greedy {
                    action: vec![None; n],
                    ties: vec![Vec::new(); n],
                }),
                q: Rc::new(Vec::new()),
            };
            return;
        }
        let model = &*self.problem.model;
        let (utility, greedy): (Rc<Vec<f64>>, Rc<Greedy>) = match self.stepping.mode {
            Mode::Live => (self.problem.solved.utility.clone(), self.problem.solved.greedy.clone()),
            Mode::Step(choice) => {
                let lecture = &self.stepping.lecture;
                let u: Vec<f64> = match self.stepping.history_view {
                    Some(i) if i < lecture.log().len() => lecture.log()[i].utility.clone(),
                    _ => lecture.utility().to_vec(),
                };
                let greedy = if choice.shows_policy() {
                    let action = lecture.policy().to_vec();
                    let ties = action.iter().map(|a| a.map(|a| vec![a]).unwrap_or_default()).collect();
                    Greedy { action, ties }
                } else {
                    solve::greedy(model, &u)
                };
                (Rc::new(u), Rc::new(greedy))
            }
        };
        // Q per cell only while the Q-values view shows it.
        let q = if self.prefs.show_q {
            (0..model.num_states())
                .map(|s| model.is_open(s).then(|| model.q_all(s, &utility)))
                .collect()
        } else {
            Vec::new()
        };
        self.display = Display {
            utility,
            greedy,
            q: Rc::new(q),
        };
    }
}

impl Lab for PlanLab {
    type Msg = PlanMsg;

    fn apply(&mut self, msg: PlanMsg, now_ms: f64) {
        let _ = now_ms;
        let p = *self.problem.grid.params();
        match msg {
            PlanMsg::SelectPreset(id) => {
                let before = self.problem.grid.clone();
                let mut next = PlanLab::from_preset(&id, self.clock);
                next.prefs = self.prefs;
                next.stepping.speed = self.stepping.speed;
                next.editor = EditorState {
                    history: std::mem::take(&mut self.editor.history),
                    text_box: next.editor.text_box,
                    stroke: None,
                    ..self.editor.clone()
                };
                next.saved = std::mem::take(&mut self.saved);
                if *next.problem.grid != *before {
                    next.editor.history.record(&before);
                }
                if let Mode::Step(choice) = self.stepping.mode {
                    next.stepping.mode = self.stepping.mode;
                    next.stepping.lecture = choice.lecture(&mut next.problem);
                }
                *self = next;
            }
            PlanMsg::SetDiscount(discount) => self.set_params(Params { discount, ..p }),
            PlanMsg::SetNoise(noise) => self.set_params(Params { noise, ..p }),
            PlanMsg::SetNoiseModel(noise_model) => {
                // Keep the noise inside the new model's range.
                let probe = self.problem.grid.with_params(Params {
                    noise: 0.0,
                    noise_model,
                    ..p
                });
                let max = probe.map(|g| g.max_noise()).unwrap_or(1.0);
                self.set_params(Params {
                    noise_model,
                    noise: p.noise.min(max),
                    ..p
                })
            }
            PlanMsg::SetLivingReward(living_reward) => self.set_params(Params { living_reward, ..p }),
            PlanMsg::SetConvention(convention) => self.set_params(Params { convention, ..p }),
            PlanMsg::SetDecimals(decimals) => self.prefs.decimals = decimals.min(6),
            PlanMsg::Invalid(text) => self.notice = Some(Notice::error(text)),
            PlanMsg::SetMode(mode) => {
                self.stepping.mode = mode;
                self.stepping.running = false;
                self.stepping.history_view = None;
                self.stepping.last_event = Text::empty();
                self.notice = if mode == Mode::Live {
                    self.problem.convergence_notice()
                } else {
                    None
                };
                if let Mode::Step(choice) = mode {
                    self.stepping.lecture = choice.lecture(&mut self.problem);
                }
            }
            PlanMsg::Reset => {
                let choice = self.step_choice().unwrap_or(StepChoice::ValueIteration);
                self.stepping.lecture = if choice == StepChoice::EvaluateCustom {
                    // The lecturer's arrows survive a reset.
                    let policy = self.stepping.lecture.policy().to_vec();
                    crate::solve::lecture::Lecture::new(
                        &*self.problem.model,
                        Algorithm::PolicyEvaluation(Policy::Deterministic(policy)),
                    )
                } else {
                    choice.lecture(&mut self.problem)
                };
                self.stepping.running = false;
                self.stepping.history_view = None;
                self.stepping.last_event = Text::new("event-reset");
            }
            PlanMsg::Step(kind) => {
                if self.step_choice().is_some() {
                    self.step(kind);
                }
            }
            PlanMsg::ToggleRun => {
                if self.step_choice().is_some() {
                    self.stepping.running = !self.stepping.running && !self.stepping.lecture.is_converged();
                    self.stepping.run_clock = None;
                    self.stepping.history_view = None;
                }
            }
            PlanMsg::SetSpeed(speed) => {
                if speed.is_finite() {
                    self.stepping.speed = speed.clamp(MIN_SPEED, MAX_SPEED);
                    self.stepping.run_clock = None;
                }
            }
            PlanMsg::ScrubHistory(view) => {
                self.stepping.history_view = view.filter(|&i| i + 1 < self.history_len());
                self.stepping.running = false;
            }
            PlanMsg::ClickCell(i) => {
                if i >= self.problem.grid.cells().len() {
                    return;
                }
                if self.step_choice() == Some(StepChoice::EvaluateCustom) && self.problem.model.is_open(i) {
                    let current = self.stepping.lecture.policy()[i].unwrap_or(0);
                    self.stepping.lecture.set_action(i, (current + 1) % 4);
                }
                self.selected = Some(i);
                if self.exercise.open {
                    self.exercise.pick(&self.problem.grid, i);
                }
            }
            PlanMsg::MoveSelection(dr, dc) => {
                let g = &self.problem.grid;
                let (r, c) = self.selected.map(|i| g.position(i)).unwrap_or((g.rows() - 1, 0));
                let r = (r as isize + dr).clamp(0, g.rows() as isize - 1) as usize;
                let c = (c as isize + dc).clamp(0, g.cols() as isize - 1) as usize;
                self.selected = Some(g.index(r, c));
            }
            PlanMsg::Hover(hover) => self.hover = hover,
            PlanMsg::ToggleQ => self.prefs.show_q = !self.prefs.show_q,
            PlanMsg::ToggleEquation => self.prefs.show_equation = !self.prefs.show_equation,
            PlanMsg::SetCoords(coords) => self.prefs.coords = coords,
            PlanMsg::ToggleHelp => self.help_open = !self.help_open,
            PlanMsg::CloseOverlays => self.help_open = false,
            PlanMsg::ToggleEdit => {
                self.editor.editing = !self.editor.editing;
                self.editor.stroke = None;
            }
            PlanMsg::SetTool(tool) => {
                self.editor.tool = tool;
                self.editor.editing = true;
            }
            PlanMsg::SetTerminalValue(v) => {
                self.editor.terminal_value = v;
                self.editor.tool = Tool::Terminal;
            }
            PlanMsg::SetRewardValue(v) => {
                self.editor.reward_value = v;
                self.editor.tool = Tool::Reward;
            }
            PlanMsg::PaintStart(i) => {
                if self.editor.editing && i < self.problem.grid.cells().len() {
                    self.editor.stroke = Some(self.problem.grid.clone());
                    self.paint(i);
                }
            }
            PlanMsg::PaintEnter(i) => {
                if self.editor.editing && self.editor.stroke.is_some() && i < self.problem.grid.cells().len() {
                    self.paint(i);
                }
            }
            PlanMsg::PaintEnd => {
                if let Some(before) = self.editor.stroke.take() {
                    if *before != *self.problem.grid {
                        self.editor.history.record(&before);
                        if !self.editor.text_box.dirty {
                            self.editor.text_box = TextBox::of(&self.problem.grid);
                        }
                    }
                }
            }
            PlanMsg::Undo | PlanMsg::Redo => {
                let present = (*self.problem.grid).clone();
                let target = if msg == PlanMsg::Undo {
                    self.editor.history.undo(&present)
                } else {
                    self.editor.history.redo(&present)
                };
                if let Some(g) = target {
                    self.replace_grid(g, false);
                }
            }
            PlanMsg::AddLine(edge) => match edit::add_line(&self.problem.grid, edge) {
                Ok(g) => self.replace_grid(g, true),
                Err(e) => self.edit_error(
                    Text::new("edit-cannot-add").arg("edge", Text::new(edge.label())),
                    e.text(),
                ),
            },
            PlanMsg::RemoveLine(edge) => match edit::remove_line(&self.problem.grid, edge) {
                Ok(g) => self.replace_grid(g, true),
                Err(e) => self.edit_error(
                    Text::new("edit-cannot-remove").arg("edge", Text::new(edge.label())),
                    e.text(),
                ),
            },
            PlanMsg::Resize(rows, cols) => match edit::resize(&self.problem.grid, rows, cols) {
                Ok(g) => self.replace_grid(g, true),
                Err(e) => self.edit_error(
                    Text::new("edit-cannot-resize").arg("rows", rows).arg("cols", cols),
                    e.text(),
                ),
            },
            PlanMsg::EditText(text) => {
                self.editor.text_box.dirty = text != layout::print(&self.problem.grid);
                self.editor.text_box.text = text;
            }
            PlanMsg::ApplyText => match layout::parse(&self.editor.text_box.text) {
                Ok(g) => self.replace_grid(g, true),
                Err(e) => {
                    self.editor.text_box.error = Some(LayoutTextError {
                        line: e.line,
                        column: e.column,
                        message: e.kind.text(),
                    })
                }
            },
            PlanMsg::ImportFile { name, text } => {
                let parsed = if name.to_ascii_lowercase().ends_with(".json") {
                    layout::from_json(&text).map_err(|e| e.text())
                } else {
                    layout::parse(&text).map_err(|e| e.text())
                };
                match parsed {
                    Ok(g) => {
                        self.replace_grid(g, true);
                        self.notice = Some(Notice::info(Text::new("notice-loaded").arg("name", name.as_str())));
                    }
                    Err(e) => self.edit_error(Text::new("edit-cannot-load").arg("name", name.as_str()), e),
                }
            }
            PlanMsg::SaveLayout(name) => {
                let name = name.trim().to_string();
                self.editor.confirm_replace = None;
                if name.is_empty() {
                    self.notice = Some(Notice::error(Text::new("notice-save-no-name")));
                } else if self.saved.iter().any(|l| l.name == name) {
                    self.editor.confirm_replace = Some(name);
                } else if self.saved.len() >= crate::saved::MAX_LAYOUTS {
                    self.notice = Some(Notice::error(
                        Text::new("notice-save-full").arg("max", crate::saved::MAX_LAYOUTS),
                    ));
                } else {
                    let grid = (*self.problem.grid).clone().with_name(&name);
                    self.saved.push(SavedLayout { name, grid });
                }
            }
            PlanMsg::ConfirmReplace(yes) => {
                if let Some(name) = self.editor.confirm_replace.take().filter(|_| yes) {
                    let grid = (*self.problem.grid).clone().with_name(&name);
                    if let Some(entry) = self.saved.iter_mut().find(|l| l.name == name) {
                        entry.grid = grid;
                    }
                }
            }
            PlanMsg::LoadLayout(k) => {
                if let Some(l) = self.saved.get(k) {
                    let g = l.grid.clone();
                    self.replace_grid(g, true);
                }
            }
            PlanMsg::RenameLayout(k, name) => {
                let name = name.trim();
                if let Some(entry) = self.saved.get_mut(k) {
                    if !name.is_empty() {
                        entry.name = name.to_string();
                        entry.grid = entry.grid.clone().with_name(name);
                    }
                }
            }
            PlanMsg::DeleteLayout(k) => {
                if k < self.saved.len() {
                    self.saved.remove(k);
                }
            }
            PlanMsg::OpenLink(fragment) => {
                let saved = std::mem::take(&mut self.saved);
                *self = Self::from_fragment(&fragment, self.clock);
                self.saved = saved;
            }
            PlanMsg::MakeLink => {
                self.share_link = Some(self.fragment());
                self.link_copied = None;
            }
            PlanMsg::LinkCopied(ok) => self.link_copied = Some(ok),
            PlanMsg::BackupFailed => {
                if let Some(n) = &mut self.notice {
                    if n.text.id == "notice-restore-failed" {
                        n.text.id = "notice-restore-failed-lost".into();
                    }
                }
            }
            PlanMsg::Exercise(m) => {
                if m == ExerciseMsg::Open {
                    // An exercise asks about the solved model: no stepping, no editing.
                    if self.stepping.mode != Mode::Live {
                        self.apply(PlanMsg::SetMode(Mode::Live), now_ms);
                    }
                    self.editor.editing = false;
                    self.editor.stroke = None;
                }
                let grid = self.problem.grid.clone();
                let coords = self.prefs.coords;
                let label = |s: usize| {
                    let (r, c) = grid.position(s);
                    coords.format(&grid, r, c)
                };
                let ctx = exercise_mode::Context {
                    grid: &grid,
                    preset: &self.problem.preset,
                };
                let first_open = m == ExerciseMsg::Open && self.exercise.question.is_none();
                self.exercise.apply(m, &ctx, &label);
                if first_open {
                    if let Some(i) = self.selected {
                        self.exercise.pick(&grid, i);
                    }
                }
            }
        }
        self.refresh_display();
    }

    fn busy(&self) -> bool {
        (self.stepping.running && self.step_choice().is_some()) || self.problem.refining().is_some()
    }

    /// A live solve under way sweeps on for [`problem::FRAME_BUDGET_MS`];
    /// while running: the sweeps due at the speed slider's rate since the
    /// run started (at most [`stepping::MAX_SWEEPS_PER_FRAME`] a frame, so
    /// the rate holds when a redraw takes longer than a frame).
    fn frame(&mut self, now_ms: f64, clock: &dyn Fn() -> f64) -> bool {
        let mut changed = false;
        if self.problem.refining().is_some() {
            changed = self.problem.advance(clock, problem::FRAME_BUDGET_MS);
            if self.problem.refining().is_none() && !self.editor.text_box.dirty {
                let text = TextBox::of(&self.problem.grid);
                if text.text != self.editor.text_box.text {
                    self.editor.text_box = text;
                }
            }
            if self.problem.refining().is_none() && self.stepping.mode == Mode::Live {
                let shows_convergence = self
                    .notice
                    .as_ref()
                    .is_none_or(|n| n.text.id.starts_with("notice-sweep-cap") || n.text.id == "notice-diverging");
                if shows_convergence {
                    self.notice = self.problem.convergence_notice();
                }
            }
        }
        if !(self.stepping.running && self.step_choice().is_some()) {
            if changed {
                self.refresh_display();
            }
            return changed;
        }
        let n = self.stepping.sweeps_due(now_ms);
        if n == 0 {
            if changed {
                self.refresh_display();
            }
            return changed;
        }
        for _ in 0..n {
            self.step(StepKind::Sweep);
            if self.stepping.lecture.is_converged() {
                self.stepping.running = false;
            }
            if !self.stepping.running {
                break;
            }
        }
        if let Some(c) = &mut self.stepping.run_clock {
            c.sweeps += n;
        }
        if !self.stepping.running {
            self.stepping.run_clock = None;
        }
        self.refresh_display();
        true
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn apply(lab: &mut PlanLab, msgs: impl IntoIterator<Item = PlanMsg>) {
        for m in msgs {
            lab.apply(m, 0.0);
        }
    }

    #[test]
    fn the_default_layout_is_solved_live() {
        let lab = PlanLab::new();
        let g = lab.grid();
        assert_eq!(g.name(), "AIMA 4x3");
        // AIMA Figure 17.3: U(1,1) = 0.705.
        assert!((lab.display.utility[g.index(2, 0)] - 0.7053).abs() < 1e-3);
        assert!(lab.notice.is_none());
        assert!(lab
            .problem
            .status()
            .to_string()
            .starts_with("Value iteration converged after"));
    }

    #[test]
    fn stepping_k_sweeps_shows_the_kth_sweep_and_run_stops_at_convergence() {
        let mut lab = PlanLab::new();
        apply(
            &mut lab,
            [
                PlanMsg::SetMode(Mode::Step(StepChoice::ValueIteration)),
                PlanMsg::Step(StepKind::Sweep),
                PlanMsg::Step(StepKind::Sweep),
            ],
        );
        assert_eq!(lab.stepping.lecture.sweeps(), 2);
        assert!(lab
            .stepping
            .status()
            .to_string()
            .starts_with("Value iteration (synchronous) — sweep 2"));
        assert_eq!(lab.residuals().len(), 2);
        apply(&mut lab, [PlanMsg::ClickCell(8)]);
        let e = lab.explanation().unwrap();
        assert_eq!(
            e.context.to_string(),
            "its update in sweep 2, from the values of sweep 1"
        );
        // Run at 60 sweeps/s: frames every 16.7 ms do one sweep each.
        apply(&mut lab, [PlanMsg::SetSpeed(60.0), PlanMsg::ToggleRun]);
        assert!(lab.busy());
        let mut t = 0.0;
        let mut frames = 0;
        while lab.busy() {
            lab.frame(t, &|| 0.0);
            t += 1000.0 / 60.0;
            frames += 1;
            assert!(frames < 10_000);
        }
        assert!(lab.stepping.lecture.is_converged());
        // One sweep a frame, the last one converging.
        assert_eq!(lab.stepping.lecture.sweeps(), 2 + frames);
    }

    #[test]
    fn a_slow_frame_catches_up_but_at_most_eight_sweeps() {
        let mut lab = PlanLab::new();
        apply(
            &mut lab,
            [
                PlanMsg::SetMode(Mode::Step(StepChoice::ValueIteration)),
                PlanMsg::SetSpeed(60.0),
                PlanMsg::ToggleRun,
            ],
        );
        lab.frame(0.0, &|| 0.0);
        assert_eq!(lab.stepping.lecture.sweeps(), 1);
        lab.frame(1000.0, &|| 0.0);
        assert_eq!(lab.stepping.lecture.sweeps(), 9);
    }

    #[test]
    fn picking_a_preset_keeps_the_view_preferences_and_my_layouts() {
        let mut lab = PlanLab::new();
        apply(
            &mut lab,
            [
                PlanMsg::SetDecimals(3),
                PlanMsg::ToggleQ,
                PlanMsg::SetCoords(CoordStyle::RowCol),
                PlanMsg::SaveLayout("mine".into()),
                PlanMsg::SelectPreset("cliff-walking".into()),
            ],
        );
        assert!(lab.grid().name().starts_with("Cliff walking"));
        assert_eq!(lab.prefs.decimals, 3);
        assert!(lab.prefs.show_q);
        assert_eq!(lab.prefs.coords, CoordStyle::RowCol);
        assert_eq!(lab.saved.len(), 1);
        assert!(!lab.display.q.is_empty());
        // The preset switch is an undo step.
        apply(&mut lab, [PlanMsg::Undo]);
        assert_eq!(lab.grid().name(), "AIMA 4x3");
    }

    #[test]
    fn an_exercise_hides_the_answer_checks_it_and_travels_in_a_link() {
        let mut lab = PlanLab::new();
        let start = lab.grid().index(2, 0);
        apply(
            &mut lab,
            [PlanMsg::Exercise(ExerciseMsg::Open), PlanMsg::ClickCell(start)],
        );
        // The grid shows U₁, the asked cell's own too (U₂ reads it), and no arrow.
        assert!((lab.display.utility[start] + 0.04).abs() < 1e-12);
        assert!(lab.display.greedy.ties.iter().all(Vec::is_empty));
        // AIMA's grid: U₂ of the start is −0.04 + 1·(−0.04) = −0.08.
        apply(
            &mut lab,
            [
                PlanMsg::Exercise(ExerciseMsg::EditAnswer("-0.08".into())),
                PlanMsg::Exercise(ExerciseMsg::Check),
            ],
        );
        assert!(lab.exercise.checked.as_ref().unwrap().verdict.correct);
        // The link opens the same question, with the cell selected.
        let opened = PlanLab::from_fragment(&lab.fragment(), no_clock);
        assert!(opened.exercise.open);
        assert_eq!(opened.exercise.question, lab.exercise.question);
        assert_eq!(opened.selected, Some(start));
        assert_eq!(
            opened.display.utility[start].to_bits(),
            lab.display.utility[start].to_bits()
        );
        // Closing shows the solved values again.
        apply(&mut lab, [PlanMsg::Exercise(ExerciseMsg::Close)]);
        assert!((lab.display.utility[start] - 0.7053).abs() < 1e-3);
        assert!(!lab.fragment().contains("exercise="));
    }

    #[test]
    fn a_damaged_exercise_in_a_link_says_so_and_keeps_the_layout() {
        let good = {
            let mut lab = PlanLab::new();
            apply(&mut lab, [PlanMsg::Exercise(ExerciseMsg::Open), PlanMsg::ClickCell(8)]);
            lab.fragment()
        };
        assert!(good.contains("exercise=u~"));
        // A damaged code added to a whole link (after its check, as a hand
        // edit would be): the link's layout opens, without the exercise.
        let damaged = format!("{};exercise=zz~2_1~vi~k2~d2", PlanLab::new().fragment());
        let lab = PlanLab::from_fragment(&damaged, no_clock);
        assert!(lab.notice.as_ref().is_some_and(Notice::is_error));
        let notice = lab.notice.as_ref().unwrap().text.render(crate::i18n::Lang::En);
        assert!(
            notice.contains("exercise") && notice.contains("layout is shown without it"),
            "{notice}"
        );
        assert!(!lab.exercise.open);
        assert_eq!(lab.grid().name(), "AIMA 4x3");
    }

    #[test]
    fn a_paint_stroke_is_one_undo_step() {
        let mut lab = PlanLab::new();
        let text_before = lab.editor.text_box.text.clone();
        apply(
            &mut lab,
            [
                PlanMsg::SetTool(Tool::Wall),
                PlanMsg::PaintStart(4),
                PlanMsg::PaintEnter(8),
            ],
        );
        // Mid-stroke the text waits (re-laying out a big layout's text per cell is slow).
        assert_eq!(lab.editor.text_box.text, text_before);
        apply(&mut lab, [PlanMsg::PaintEnd]);
        assert!(lab.grid().cells()[4].is_wall() && lab.grid().cells()[8].is_wall());
        // The layout text follows at the stroke's end.
        assert_eq!(lab.editor.text_box.text, crate::gridworld::layout::print(lab.grid()));
        apply(&mut lab, [PlanMsg::Undo]);
        assert!(!lab.grid().cells()[4].is_wall() && !lab.grid().cells()[8].is_wall());
        apply(&mut lab, [PlanMsg::Redo]);
        assert!(lab.grid().cells()[8].is_wall());
    }

    #[test]
    fn bad_layout_text_keeps_the_layout_and_says_where() {
        let mut lab = PlanLab::new();
        let before = lab.grid().clone();
        apply(&mut lab, [PlanMsg::EditText(". x\n. .".into()), PlanMsg::ApplyText]);
        assert_eq!(**lab.grid(), *before);
        let e = lab.editor.text_box.error.clone().unwrap();
        assert_eq!((e.line, e.column), (1, 3));
    }

    #[test]
    fn a_damaged_link_gives_the_default_layout_and_a_message() {
        let lab = PlanLab::from_fragment("#v1:garbage", no_clock);
        assert_eq!(lab.grid().name(), "AIMA 4x3");
        assert!(lab.notice.as_ref().is_some_and(|n| n.is_error()));
        let good = PlanLab::new();
        let mut stepping = PlanLab::new();
        apply(
            &mut stepping,
            [PlanMsg::SetMode(Mode::Step(StepChoice::PolicyIteration))],
        );
        let again = PlanLab::from_fragment(&stepping.fragment(), no_clock);
        assert_eq!(again.stepping.mode, Mode::Step(StepChoice::PolicyIteration));
        assert_eq!(**again.grid(), **good.grid());
    }

    #[test]
    fn a_link_opened_in_place_brings_its_layout_and_keeps_my_layouts() {
        let mut source = PlanLab::new();
        apply(&mut source, [PlanMsg::SelectPreset("cs188-bridge".into())]);
        let fragment = source.fragment();
        let mut lab = PlanLab::new();
        apply(&mut lab, [PlanMsg::SaveLayout("mine".into())]);
        apply(&mut lab, [PlanMsg::OpenLink(format!("#{fragment}"))]);
        assert_eq!(**lab.grid(), **source.grid());
        assert_eq!(lab.saved.len(), 1);
        assert_eq!(lab.saved[0].name, "mine");
        // The link made for the state copies; the browser's answer is kept.
        apply(&mut lab, [PlanMsg::MakeLink, PlanMsg::LinkCopied(true)]);
        assert_eq!(lab.share_link.as_deref(), Some(fragment.as_str()));
        assert_eq!(lab.link_copied, Some(true));
        apply(&mut lab, [PlanMsg::MakeLink]);
        assert_eq!(lab.link_copied, None, "a new link is not known to be copied yet");
    }

    #[test]
    fn an_unreadable_saved_state_is_backed_up_with_a_notice() {
        let (lab, backup) = PlanLab::start("", Some("{not json"), 1234.0, no_clock);
        assert_eq!(
            backup,
            Some(Backup {
                key: format!("{}1234", crate::saved::BACKUP_PREFIX),
                value: "{not json".into()
            })
        );
        let text = lab.notice.as_ref().unwrap().text.to_string();
        assert!(
            text.contains("kept under the key rl-lab.state.unreadable.1234"),
            "{text}"
        );
        let mut lab = lab;
        apply(&mut lab, [PlanMsg::BackupFailed]);
        assert!(!lab.notice.as_ref().unwrap().text.to_string().contains("kept under"));
        // A good saved state comes back.
        let mut edited = PlanLab::new();
        apply(
            &mut edited,
            [PlanMsg::SetDiscount(0.5), PlanMsg::SaveLayout("x".into())],
        );
        let stored = crate::saved::encode(&edited.to_saved());
        let (restored, backup) = PlanLab::start("", Some(&stored), 0.0, no_clock);
        assert!(backup.is_none());
        assert_eq!(restored.grid().params().discount, 0.5);
        assert_eq!(restored.saved.len(), 1);
        assert_eq!(restored.step_choice(), None, "solving live stays live");
        // A reload comes back to the algorithm being stepped (from its start).
        apply(&mut edited, [PlanMsg::SetMode(Mode::Step(StepChoice::PolicyIteration))]);
        let stored = crate::saved::encode(&edited.to_saved());
        let (restored, _) = PlanLab::start("", Some(&stored), 0.0, no_clock);
        assert_eq!(restored.step_choice(), Some(StepChoice::PolicyIteration));
        assert_eq!(restored.history_len(), edited.history_len(), "from its start");
    }

    #[test]
    fn policy_iteration_counts_its_phases_and_stops_offering_them_once_optimal() {
        use crate::i18n::Lang;
        let mut lab = PlanLab::new();
        apply(&mut lab, [PlanMsg::SetMode(Mode::Step(StepChoice::PolicyIteration))]);
        apply(&mut lab, [PlanMsg::Step(StepKind::Evaluate)]);
        let status = lab.stepping.status().render(Lang::En);
        assert!(
            status.contains("— 1 evaluation, 0 improvements") && status.ends_with("next: improve"),
            "{status}"
        );
        let mut rounds = 0;
        while !lab.stepping.lecture.is_converged() {
            apply(&mut lab, [PlanMsg::Step(StepKind::Sweep)]);
            rounds += 1;
            assert!(rounds < 100, "policy iteration converges on AIMA 4x3");
        }
        let (e, i) = (lab.stepping.lecture.evaluations(), lab.stepping.lecture.improvements());
        assert_eq!(e, i, "it ends on an improvement");
        let status = lab.stepping.status().render(Lang::En);
        assert!(
            status.contains(&format!("{e} evaluations, {i} improvements")),
            "{status}"
        );
        assert!(!status.contains("next:"), "nothing is next once converged: {status}");
        // Another Step, Evaluate or Improve changes nothing and says why.
        let before = lab.stepping.lecture.utility().to_vec();
        for kind in [StepKind::Sweep, StepKind::Evaluate, StepKind::Improve] {
            apply(&mut lab, [PlanMsg::Step(kind)]);
            assert_eq!(lab.stepping.lecture.evaluations(), e);
            assert_eq!(lab.stepping.lecture.improvements(), i);
            assert_eq!(lab.stepping.lecture.utility(), &before[..]);
            assert!(lab
                .stepping
                .last_event
                .render(Lang::En)
                .starts_with("Policy iteration is done"));
        }
        // Back undoes the last improvement, and the counts with it.
        apply(&mut lab, [PlanMsg::Step(StepKind::Back)]);
        assert_eq!(lab.stepping.lecture.improvements(), i - 1);
    }

    #[test]
    fn a_truncated_share_link_is_refused_and_the_users_own_layout_stays() {
        use crate::i18n::Lang;
        // The link: a 4 x 3 layout; the user's own saved state: γ = 0.5.
        let link = PlanLab::new().fragment();
        let mut own = PlanLab::new();
        apply(
            &mut own,
            [PlanMsg::SetDiscount(0.5), PlanMsg::SaveLayout("mine".into())],
        );
        let stored = crate::saved::encode(&own.to_saved());
        let half = &link[..link.len() / 2];
        let (lab, backup) = PlanLab::start(&format!("#{half}"), Some(&stored), 0.0, no_clock);
        assert!(backup.is_none());
        assert_eq!(
            lab.grid().params().discount,
            0.5,
            "the user's own layout, not the link's half"
        );
        assert_eq!(lab.saved.len(), 1);
        let notice = lab
            .notice
            .as_ref()
            .expect("the damage is reported")
            .text
            .render(Lang::En);
        assert!(
            notice.contains("damaged") && notice.contains("Your own layout"),
            "{notice}"
        );
        // Without saved work the default layout opens, and says so.
        let (lab, _) = PlanLab::start(&format!("#{half}"), None, 0.0, no_clock);
        let notice = lab.notice.as_ref().unwrap().text.render(Lang::En);
        assert!(notice.contains("default layout"), "{notice}");
        // The whole link opens.
        let (lab, _) = PlanLab::start(&format!("#{link}"), Some(&stored), 0.0, no_clock);
        assert!(lab.notice.is_none());
    }

    #[test]
    fn improve_before_any_evaluation_changes_nothing_and_claims_no_convergence() {
        use crate::i18n::Lang;
        let mut lab = PlanLab::new();
        apply(&mut lab, [PlanMsg::SetMode(Mode::Step(StepChoice::PolicyIteration))]);
        let policy = lab.stepping.lecture.policy().to_vec();
        apply(&mut lab, [PlanMsg::Step(StepKind::Improve)]);
        let lecture = &lab.stepping.lecture;
        assert!(!lecture.is_converged(), "an improvement against U = 0 proves nothing");
        assert_eq!(lecture.improvements(), 0);
        assert_eq!(lecture.policy(), &policy[..], "the policy is unchanged");
        let status = lab.stepping.status().render(Lang::En);
        assert!(!status.contains("converged") && !status.contains("optimal"), "{status}");
        assert!(status.ends_with("next: evaluate"), "{status}");
        assert!(lab.stepping.last_event.render(Lang::En).starts_with("Evaluate first"));
        // Evaluate twice in a row: the second changes nothing and says Improve is next.
        apply(
            &mut lab,
            [PlanMsg::Step(StepKind::Evaluate), PlanMsg::Step(StepKind::Evaluate)],
        );
        assert_eq!(lab.stepping.lecture.evaluations(), 1);
        assert!(lab.stepping.last_event.render(Lang::En).contains("improve it next"));
        // Then Improve is an improvement.
        apply(&mut lab, [PlanMsg::Step(StepKind::Improve)]);
        assert_eq!(lab.stepping.lecture.improvements(), 1);
    }

    #[test]
    fn evaluate_and_improve_outside_policy_iteration_change_nothing() {
        let mut lab = PlanLab::new();
        apply(
            &mut lab,
            [
                PlanMsg::SetMode(Mode::Step(StepChoice::PrioritizedSweeping)),
                PlanMsg::Step(StepKind::Sweep),
            ],
        );
        let before = lab.stepping.lecture.clone();
        // An exact evaluation of "no policy" (action 0 everywhere) used to
        // replace prioritized sweeping's values.
        apply(
            &mut lab,
            [PlanMsg::Step(StepKind::Evaluate), PlanMsg::Step(StepKind::Improve)],
        );
        assert_eq!(lab.stepping.lecture, before);
        assert_eq!(lab.stepping.lecture.evaluations(), 0);
    }

    #[test]
    fn back_after_a_parameter_change_claims_no_convergence_under_the_new_model() {
        let mut lab = PlanLab::new();
        apply(&mut lab, [PlanMsg::SetMode(Mode::Step(StepChoice::ValueIteration))]);
        let mut sweeps = 0;
        while !lab.stepping.lecture.is_converged() {
            apply(&mut lab, [PlanMsg::Step(StepKind::Sweep)]);
            sweeps += 1;
            assert!(sweeps < 1000);
        }
        // One more sweep: Back returns to a converged state of γ = 1 ...
        apply(&mut lab, [PlanMsg::Step(StepKind::Sweep), PlanMsg::SetDiscount(0.5)]);
        assert!(!lab.stepping.lecture.is_converged());
        apply(&mut lab, [PlanMsg::Step(StepKind::Back)]);
        // ... which is not converged under γ = 0.5.
        assert!(!lab.stepping.lecture.is_converged());
        assert!(!lab.stepping.status().to_string().contains("converged"));
    }

    #[test]
    fn improve_after_a_parameter_change_waits_for_a_new_evaluation() {
        use crate::i18n::Lang;
        let mut lab = PlanLab::new();
        apply(
            &mut lab,
            [
                PlanMsg::SetMode(Mode::Step(StepChoice::PolicyIteration)),
                PlanMsg::Step(StepKind::Evaluate),
                PlanMsg::SetDiscount(0.5),
                PlanMsg::Step(StepKind::Improve),
            ],
        );
        // U is U^π of γ = 1: improving against it under γ = 0.5 is no step
        // of policy iteration (and "no action changed" would prove nothing).
        assert_eq!(lab.stepping.lecture.improvements(), 0);
        assert!(lab.stepping.last_event.render(Lang::En).starts_with("Evaluate first"));
        apply(&mut lab, [PlanMsg::Step(StepKind::Evaluate)]);
        assert_eq!(lab.stepping.lecture.evaluations(), 2);
    }

    #[test]
    fn a_parameter_change_or_an_edit_clears_what_the_last_step_said() {
        let mut lab = PlanLab::new();
        apply(
            &mut lab,
            [PlanMsg::SetMode(Mode::Step(StepChoice::PrioritizedSweeping))],
        );
        let mut steps = 0;
        while lab.stepping.last_event.id != "event-converged" {
            apply(&mut lab, [PlanMsg::Step(StepKind::Sweep)]);
            steps += 1;
            assert!(steps < 1000);
        }
        // "Converged: nothing left to do." is not said of γ = 0.5 ...
        apply(&mut lab, [PlanMsg::SetDiscount(0.5)]);
        assert_eq!(lab.stepping.last_event, Text::empty());
        while lab.stepping.last_event.id != "event-converged" {
            apply(&mut lab, [PlanMsg::Step(StepKind::Sweep)]);
        }
        // ... nor of the new lecture an edit starts (from U = 0).
        apply(&mut lab, [PlanMsg::ApplyText]);
        assert_eq!(lab.stepping.lecture.sweeps(), 0);
        assert_eq!(lab.stepping.last_event, Text::empty());
    }

    #[test]
    fn saving_needs_a_name_and_asks_before_replacing_a_layout_of_that_name() {
        let mut lab = PlanLab::new();
        apply(&mut lab, [PlanMsg::SaveLayout("  ".into())]);
        assert!(lab.saved.is_empty(), "no layout saved under the preset's name");
        assert!(lab
            .notice
            .as_ref()
            .unwrap()
            .text
            .to_string()
            .starts_with("Give the layout a name"));
        apply(
            &mut lab,
            [PlanMsg::SaveLayout("mine".into()), PlanMsg::SetDiscount(0.5)],
        );
        assert_eq!(lab.saved.len(), 1);
        // The same name again: asked, nothing replaced yet.
        apply(&mut lab, [PlanMsg::SaveLayout("mine".into())]);
        assert_eq!(lab.editor.confirm_replace.as_deref(), Some("mine"));
        assert_eq!(lab.saved[0].grid.params().discount, 1.0);
        apply(&mut lab, [PlanMsg::ConfirmReplace(false)]);
        assert_eq!(lab.editor.confirm_replace, None);
        assert_eq!(lab.saved[0].grid.params().discount, 1.0, "kept the old one");
        apply(
            &mut lab,
            [PlanMsg::SaveLayout("mine".into()), PlanMsg::ConfirmReplace(true)],
        );
        assert_eq!(lab.saved.len(), 1);
        assert_eq!(lab.saved[0].grid.params().discount, 0.5, "replaced");
    }

    #[test]
    fn the_title_says_when_a_presets_layout_was_edited() {
        use crate::i18n::Lang;
        let mut lab = PlanLab::new();
        assert_eq!(lab.title(Lang::En), "AIMA 4x3");
        apply(&mut lab, [PlanMsg::Resize(5, 4)]);
        assert_eq!(lab.title(Lang::En), "AIMA 4x3 (edited)");
        assert!(lab.title(Lang::De).ends_with("(bearbeitet)"), "{}", lab.title(Lang::De));
    }
}
