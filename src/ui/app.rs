//! The app state: a `Reducible` with an [`Action`] enum, the only place the
//! state changes.
//!
//! Two ways of looking at a layout:
//! - **Solve instantly** ([`Mode::Live`]): every parameter change re-solves to
//!   convergence (warm-started from the last converged utilities, which value
//!   iteration allows: it converges from any start) — the lecturer drags γ and
//!   the values move.
//! - **Step** ([`Mode::Step`]): a [`Lecture`] walks through value iteration,
//!   policy evaluation, policy iteration or prioritized sweeping one sweep or
//!   one state at a time. Changing a parameter keeps the current utilities
//!   and continues from them; `Reset` starts over from U = 0.

use crate::gridworld::edit::{self, Edge, History};
use crate::gridworld::{layout, presets, Cell, GridModel, Gridworld, NoiseModel, Params, RewardConvention};
use crate::mdp::Model;
use crate::solve::lecture::{Algorithm, Lecture, Phase, StepEvent};
use crate::solve::{self, Convergence, Greedy, Policy, Stopping, SweepMode, ValueIteration};
use crate::ui::format::CoordStyle;
use std::cell::RefCell;
use std::rc::Rc;
use yew::prelude::*;

/// At most this many single-state backups per re-solve, so a slider move on
/// a layout that does not converge (γ = 1 with a trap) stays responsive.
pub const BACKUP_BUDGET: usize = 4_000_000;
/// Run speeds, sweeps per second.
pub const MIN_SPEED: f64 = 1.0;
pub const MAX_SPEED: f64 = 60.0;

/// The solved view of the current layout.
#[derive(Debug, Clone, PartialEq)]
pub struct Solved {
    pub utility: Rc<Vec<f64>>,
    pub greedy: Rc<Greedy>,
    pub sweeps: usize,
    pub residual: f64,
    pub convergence: Convergence,
}

/// A message shown above the grid.
#[derive(Debug, Clone, PartialEq)]
pub struct Notice {
    pub text: String,
    pub error: bool,
}

/// The stepping algorithms offered in the UI.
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
    pub fn label(self) -> &'static str {
        match self {
            StepChoice::ValueIteration => "Value iteration (synchronous)",
            StepChoice::ValueIterationInPlace => "Value iteration (in place)",
            StepChoice::EvaluateOptimal => "Policy evaluation: the greedy policy of U*",
            StepChoice::EvaluateRandom => "Policy evaluation: uniform random policy",
            StepChoice::EvaluateCustom => "Policy evaluation: my arrows (click a cell)",
            StepChoice::PolicyIteration => "Policy iteration",
            StepChoice::PrioritizedSweeping => "Prioritized sweeping",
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
}

/// The editor's painting tools.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Tool {
    Wall,
    Open,
    Start,
    Terminal,
    Reward,
    Eraser,
}

impl Tool {
    pub const ALL: [Tool; 6] = [
        Tool::Wall,
        Tool::Open,
        Tool::Start,
        Tool::Terminal,
        Tool::Reward,
        Tool::Eraser,
    ];
    pub fn label(self) -> &'static str {
        match self {
            Tool::Wall => "Wall",
            Tool::Open => "Open",
            Tool::Start => "Start",
            Tool::Terminal => "Terminal",
            Tool::Reward => "Reward cell",
            Tool::Eraser => "Eraser",
        }
    }
}

/// The layout text box: its content and the parse error of the last Apply.
#[derive(Debug, Clone, PartialEq)]
pub struct TextBox {
    pub text: String,
    /// (line, column, message) of the last failed Apply.
    pub error: Option<(usize, usize, String)>,
    /// The text differs from the current layout (being edited).
    pub dirty: bool,
}

/// The app's three views.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Tab {
    /// Value and policy iteration on a known model.
    Plan,
    /// Learning from experience: TD, Q-learning, SARSA, ADP.
    Learn,
    /// The cart-pole.
    CartPole,
}

impl Tab {
    pub const ALL: [Tab; 3] = [Tab::Plan, Tab::Learn, Tab::CartPole];
    pub fn label(self) -> &'static str {
        match self {
            Tab::Plan => "Plan: value & policy iteration",
            Tab::Learn => "Learn: TD & Q-learning",
            Tab::CartPole => "Cart-pole",
        }
    }
    pub fn id(self) -> &'static str {
        match self {
            Tab::Plan => "plan",
            Tab::Learn => "learn",
            Tab::CartPole => "cartpole",
        }
    }
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Mode {
    Live,
    Step(StepChoice),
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

#[derive(Debug, Clone)]
pub struct AppState {
    /// The preset the layout came from (empty for a layout from a link).
    pub preset: String,
    pub grid: Rc<Gridworld>,
    pub model: Rc<GridModel>,
    pub solved: Solved,
    /// Decimal places of the values printed in the cells.
    pub decimals: usize,
    pub notice: Option<Notice>,
    /// Time the last live solve took (ms), for the speed budgets.
    pub solve_ms: f64,
    pub mode: Mode,
    /// The stepper (shared and mutated only in `reduce`; `version` marks changes).
    pub lecture: Rc<RefCell<Lecture<Params>>>,
    pub version: u64,
    pub running: bool,
    /// Sweeps per second while running.
    pub speed: f64,
    /// While running: when the run (at this speed) started, and the sweeps done since.
    pub run_clock: Option<(f64, usize)>,
    /// The history slider's position: `None` shows the live values.
    pub history_view: Option<usize>,
    pub selected: Option<usize>,
    pub hover: Option<usize>,
    pub show_q: bool,
    pub show_equation: bool,
    pub coords: CoordStyle,
    pub presenter: bool,
    pub help_open: bool,
    pub tab: Tab,
    pub editing: bool,
    pub tool: Tool,
    /// The reward the Terminal and Reward-cell tools paint.
    pub terminal_value: f64,
    pub reward_value: f64,
    pub history: Rc<History>,
    /// The layout a paint stroke started from (while the mouse is down).
    pub stroke: Option<Rc<Gridworld>>,
    pub text_box: TextBox,
    /// "My layouts".
    pub saved: Rc<Vec<(String, Gridworld)>>,
    /// The last share link made with Copy link.
    pub share_link: Option<String>,
    /// What the last step did, in words.
    pub last_event: String,
    pub display: Display,
}

impl PartialEq for AppState {
    fn eq(&self, other: &Self) -> bool {
        self.version == other.version
            && Rc::ptr_eq(&self.lecture, &other.lecture)
            && self.preset == other.preset
            && self.grid == other.grid
            && self.solved == other.solved
            && self.decimals == other.decimals
            && self.notice == other.notice
            && self.mode == other.mode
            && self.running == other.running
            && self.speed == other.speed
            && self.history_view == other.history_view
            && self.selected == other.selected
            && self.hover == other.hover
            && self.show_q == other.show_q
            && self.show_equation == other.show_equation
            && self.coords == other.coords
            && self.presenter == other.presenter
            && self.help_open == other.help_open
            && self.tab == other.tab
            && self.editing == other.editing
            && self.tool == other.tool
            && self.terminal_value == other.terminal_value
            && self.reward_value == other.reward_value
            && Rc::ptr_eq(&self.history, &other.history)
            && self.stroke == other.stroke
            && self.text_box == other.text_box
            && self.saved == other.saved
            && self.share_link == other.share_link
            && self.display == other.display
    }
}

/// Everything a user can do.
#[derive(Debug, Clone, PartialEq)]
pub enum Action {
    SelectPreset(String),
    SetDiscount(f64),
    SetNoise(f64),
    SetNoiseModel(NoiseModel),
    SetLivingReward(f64),
    SetConvention(RewardConvention),
    SetDecimals(usize),
    /// A typed entry that did not parse: show why, change nothing.
    Invalid(String),
    SetMode(Mode),
    Step,
    StepState,
    Back,
    Reset,
    ToggleRun,
    /// One tick of the run timer, at this time (ms): does the sweeps that
    /// are due at the speed slider's rate since the run started (at most 8
    /// a tick), so the rate holds even when a redraw takes longer than a tick.
    Tick(f64),
    SetSpeed(f64),
    Evaluate,
    Improve,
    ScrubHistory(Option<usize>),
    /// A cell was clicked or chosen with the keyboard.
    ClickCell(usize),
    Select(Option<usize>),
    /// Moves the selection by (Δrow, Δcol) (arrow keys).
    MoveSelection(isize, isize),
    Hover(Option<usize>),
    ToggleQ,
    ToggleEquation,
    SetCoords(CoordStyle),
    TogglePresenter,
    ToggleHelp,
    CloseOverlays,
    SetTab(Tab),
    ToggleEdit,
    SetTool(Tool),
    SetTerminalValue(f64),
    SetRewardValue(f64),
    /// Mouse down on a cell in edit mode: starts a stroke and paints.
    PaintStart(usize),
    /// The mouse entered a cell: paints if a stroke is going on.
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
    /// A file was loaded or dropped: (file name, content).
    ImportFile(String, String),
    SaveLayout(String),
    LoadLayout(usize),
    RenameLayout(usize, String),
    DeleteLayout(usize),
    /// Make the share link (and put it in the URL).
    MakeLink,
    /// Saved state restored at start-up, or the reason it could not be.
    Restored(Option<crate::saved::Saved>, Option<String>),
}

fn lecture_for(model: &GridModel, solved: &Solved, choice: StepChoice) -> Lecture<Params> {
    let algorithm = match choice {
        StepChoice::ValueIteration => Algorithm::ValueIteration(SweepMode::Synchronous),
        StepChoice::ValueIterationInPlace => Algorithm::ValueIteration(SweepMode::InPlace),
        StepChoice::EvaluateOptimal | StepChoice::EvaluateCustom => {
            Algorithm::PolicyEvaluation(Policy::Deterministic(solved.greedy.action.clone()))
        }
        StepChoice::EvaluateRandom => Algorithm::PolicyEvaluation(Policy::UniformRandom),
        StepChoice::PolicyIteration => Algorithm::PolicyIteration,
        StepChoice::PrioritizedSweeping => Algorithm::PrioritizedSweeping,
    };
    Lecture::new(model, algorithm)
}

impl AppState {
    pub fn new() -> Self {
        Self::from_preset(presets::DEFAULT_PRESET)
    }

    /// The state a share link (URL fragment) describes; the default layout
    /// with a message when the fragment is damaged.
    pub fn from_fragment(fragment: &str) -> Self {
        let fragment = fragment.trim_start_matches('#');
        if fragment.is_empty() {
            return Self::new();
        }
        match crate::share::decode_with(fragment) {
            Ok((grid, extras)) => {
                let mut state = Self::from_grid(String::new(), grid);
                for (k, v) in extras {
                    match k.as_str() {
                        "decimals" => state.decimals = v.parse::<usize>().unwrap_or(2).min(6),
                        "q" => state.show_q = v == "1",
                        "coords" => state.coords = CoordStyle::parse(&v).unwrap_or(state.coords),
                        "mode" => {
                            if let Some(choice) = StepChoice::parse(&v) {
                                state.mode = Mode::Step(choice);
                                state.lecture = Rc::new(RefCell::new(lecture_for(&state.model, &state.solved, choice)));
                            }
                        }
                        _ => {}
                    }
                }
                state.refresh_display();
                state
            }
            Err(e) => {
                let mut state = Self::new();
                state.notice = Some(Notice {
                    text: format!("Could not open the link: {e}. Showing the default layout instead."),
                    error: true,
                });
                state
            }
        }
    }

    /// The initial state: from the page's URL fragment if it has one, else
    /// from what was saved in `localStorage`, else the default. The saved
    /// "My layouts" are restored either way. An unreadable saved value gets a
    /// notice and is kept under a backup key.
    pub fn initial() -> Self {
        let hash = web_sys::window()
            .and_then(|w| w.location().hash().ok())
            .unwrap_or_default();
        let stored = crate::ui::files::storage_get(crate::saved::KEY);
        let (saved, problem) = match stored.as_deref().map(crate::saved::decode) {
            None => (None, None),
            Some(Ok(s)) => (Some(s), None),
            Some(Err(e)) => {
                let key = format!("{}{}", crate::saved::BACKUP_PREFIX, js_sys::Date::now() as u64);
                let kept = stored
                    .as_deref()
                    .is_some_and(|v| crate::ui::files::storage_set(&key, v));
                let where_ = if kept {
                    format!(" It is kept under the key {key}.")
                } else {
                    String::new()
                };
                (
                    None,
                    Some(format!(
                        "Could not restore your saved layout: {e}. Showing the default layout instead.{where_}"
                    )),
                )
            }
        };
        if !hash.trim_start_matches('#').is_empty() {
            let mut state = Self::from_fragment(&hash);
            if let Some(s) = saved {
                state.saved = Rc::new(s.layouts);
            }
            return state;
        }
        let mut state = Self::new();
        match saved {
            Some(s) => {
                let preset = s.preset.clone();
                state.set_grid(s.current);
                state.preset = preset;
                state.saved = Rc::new(s.layouts);
                state.refresh_display();
            }
            None => {
                if let Some(text) = problem {
                    state.notice = Some(Notice { text, error: true });
                }
            }
        }
        state
    }

    fn from_preset(id: &str) -> Self {
        let preset = presets::find(id).unwrap_or(&presets::PRESETS[0]);
        Self::from_grid(preset.id.to_string(), preset.layout())
    }

    fn from_grid(preset: String, grid: Gridworld) -> Self {
        let t0 = crate::ui::now_ms();
        let model = grid.model();
        let solved = solve_view(&model, None);
        let solve_ms = crate::ui::now_ms() - t0;
        let notice = convergence_notice(&solved);
        let lecture = lecture_for(&model, &solved, StepChoice::ValueIteration);
        let mut state = AppState {
            preset,
            grid: Rc::new(grid.clone()),
            model: Rc::new(model),
            solved,
            decimals: 2,
            notice,
            solve_ms,
            mode: Mode::Live,
            lecture: Rc::new(RefCell::new(lecture)),
            version: 0,
            running: false,
            speed: 5.0,
            run_clock: None,
            history_view: None,
            selected: None,
            hover: None,
            show_q: false,
            show_equation: false,
            coords: CoordStyle::AimaXy,
            presenter: false,
            help_open: false,
            tab: Tab::Plan,
            editing: false,
            tool: Tool::Wall,
            terminal_value: 1.0,
            reward_value: -1.0,
            history: Rc::new(History::default()),
            stroke: None,
            text_box: TextBox {
                text: layout::print(&grid),
                error: None,
                dirty: false,
            },
            saved: Rc::new(Vec::new()),
            share_link: None,
            last_event: String::new(),
            display: Display {
                utility: Rc::new(Vec::new()),
                greedy: Rc::new(Greedy {
                    action: Vec::new(),
                    ties: Vec::new(),
                }),
                q: Rc::new(Vec::new()),
            },
        };
        state.refresh_display();
        state
    }

    /// Applies new parameters: re-solves the live view; in step mode the
    /// lecture keeps its utilities and continues with the new model.
    fn with_params(&self, params: Params) -> Self {
        match self.grid.with_params(params) {
            Ok(grid) => {
                let t0 = crate::ui::now_ms();
                let model = grid.model();
                let warm = (self.solved.convergence == Convergence::Converged).then(|| self.solved.utility.as_slice());
                let solved = solve_view(&model, warm);
                let mut next = self.clone();
                next.solve_ms = crate::ui::now_ms() - t0;
                next.notice = if self.mode == Mode::Live {
                    convergence_notice(&solved)
                } else {
                    None
                };
                if !next.text_box.dirty {
                    next.text_box.text = layout::print(&grid);
                    next.text_box.error = None;
                }
                next.grid = Rc::new(grid);
                next.model = Rc::new(model);
                next.solved = solved;
                next.lecture.borrow_mut().unconverge();
                next.version += 1;
                next
            }
            Err(e) => {
                let mut next = self.clone();
                next.notice = Some(Notice {
                    text: e.to_string(),
                    error: true,
                });
                next
            }
        }
    }

    /// Puts an edited or imported layout in place: re-solves, restarts the
    /// stepper on it, refreshes the text box. Records undo unless `record` is false.
    fn replace_grid(&self, grid: Gridworld, record: bool) -> Self {
        let mut next = self.clone();
        if record && grid != *self.grid {
            let mut history = (*self.history).clone();
            history.record(&self.grid);
            next.history = Rc::new(history);
        }
        next.set_grid(grid);
        next
    }

    fn set_grid(&mut self, grid: Gridworld) {
        let t0 = crate::ui::now_ms();
        let model = grid.model();
        let solved = solve_view(&model, None);
        self.solve_ms = crate::ui::now_ms() - t0;
        self.notice = convergence_notice(&solved);
        let choice = self.step_mode().unwrap_or(StepChoice::ValueIteration);
        self.lecture = Rc::new(RefCell::new(lecture_for(&model, &solved, choice)));
        self.text_box = TextBox {
            text: layout::print(&grid),
            error: None,
            dirty: false,
        };
        self.preset = String::new();
        if self.selected.is_some_and(|s| s >= grid.cells().len()) {
            self.selected = None;
        }
        self.grid = Rc::new(grid);
        self.model = Rc::new(model);
        self.solved = solved;
        self.running = false;
        self.history_view = None;
        self.version += 1;
    }

    fn edit_error(&self, what: &str, e: impl std::fmt::Display) -> Self {
        let mut next = self.clone();
        next.notice = Some(Notice {
            text: format!("{what}: {e}. The layout is unchanged."),
            error: true,
        });
        next
    }

    /// The cell the current tool paints.
    fn tool_cell(&self) -> Cell {
        match self.tool {
            Tool::Wall => Cell::Wall,
            Tool::Open | Tool::Eraser => Cell::Open,
            Tool::Start => Cell::Start,
            Tool::Terminal => Cell::Terminal(self.terminal_value),
            Tool::Reward => Cell::Reward(self.reward_value),
        }
    }

    fn paint(&self, i: usize) -> Self {
        let (r, c) = self.grid.position(i);
        if self.grid.cell(r, c) == self.tool_cell() {
            return self.clone();
        }
        match edit::set_cell(&self.grid, r, c, self.tool_cell()) {
            Ok(g) => {
                let mut next = self.clone();
                next.set_grid(g);
                next
            }
            Err(e) => self.edit_error("Cannot paint that cell", e),
        }
    }

    /// The share-link fragment of this state.
    pub fn fragment(&self) -> String {
        let mut extras = vec![("decimals", self.decimals.to_string())];
        if let Mode::Step(c) = self.mode {
            extras.push(("mode", c.id().to_string()));
        }
        if self.show_q {
            extras.push(("q", "1".into()));
        }
        extras.push(("coords", self.coords.id().to_string()));
        crate::share::encode_with(&self.grid, &extras)
    }

    /// The lecture's log as shown by the history slider.
    pub fn history_len(&self) -> usize {
        self.lecture.borrow().log().len()
    }

    /// Recomputes what the grid shows.
    fn refresh_display(&mut self) {
        let model = &*self.model;
        let (utility, greedy): (Rc<Vec<f64>>, Rc<Greedy>) = match self.mode {
            Mode::Live => (self.solved.utility.clone(), self.solved.greedy.clone()),
            Mode::Step(choice) => {
                let lecture = self.lecture.borrow();
                let u: Vec<f64> = match self.history_view {
                    Some(i) if i < lecture.log().len() => lecture.log()[i].utility.clone(),
                    _ => lecture.utility().to_vec(),
                };
                let greedy = if choice.is_evaluation() && choice != StepChoice::EvaluateRandom
                    || choice == StepChoice::PolicyIteration
                {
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
        let q = if self.show_q {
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

    fn step_mode(&self) -> Option<StepChoice> {
        match self.mode {
            Mode::Step(c) => Some(c),
            Mode::Live => None,
        }
    }

    /// Runs one stepping action on the lecture and describes it.
    fn apply_step(&mut self, action: &Action) {
        let model = self.model.clone();
        let params = *self.grid.params();
        self.history_view = None;
        if *action == Action::Back {
            let undone = self.lecture.borrow_mut().back();
            self.last_event = if undone {
                "Undid the last step."
            } else {
                "Back at the start (U = 0)."
            }
            .into();
            self.version += 1;
            return;
        }
        let result = {
            let mut lecture = self.lecture.borrow_mut();
            match action {
                Action::Evaluate => lecture.evaluate(&*model, &params),
                Action::Improve => Ok(lecture.improve(&*model, &params)),
                Action::StepState => Ok(lecture.step_state(&*model, &params)),
                _ => lecture.step(&*model, &params),
            }
        };
        let lecture = self.lecture.borrow();
        self.last_event = match (action, result) {
            (_, Err(e)) => {
                self.running = false;
                format!("Cannot step: {e}")
            }
            (
                _,
                Ok(StepEvent::State {
                    state,
                    old,
                    new,
                    sweep_done,
                }),
            ) => {
                let (r, c) = self.grid.position(state);
                let at = self.coords.format(&self.grid, r, c);
                format!(
                    "Backed up U{at}: {} → {}{}",
                    crate::report::fmt_value(old, 4),
                    crate::report::fmt_value(new, 4),
                    if sweep_done { " (sweep complete)" } else { "" }
                )
            }
            (_, Ok(StepEvent::Sweep { residual })) => {
                format!("Sweep {} done, max |ΔU| = {residual:.4}", lecture.sweeps())
            }
            (_, Ok(StepEvent::Evaluated)) => "Evaluated the policy: U = U^π (exact solve)".into(),
            (_, Ok(StepEvent::Improved { changed })) => {
                if changed.is_empty() {
                    "Improved: no action changed — the policy is optimal.".into()
                } else {
                    format!("Improved: {} state(s) changed action (highlighted).", changed.len())
                }
            }
            (_, Ok(StepEvent::Converged)) => "Converged: nothing left to do.".into(),
        };
        if lecture.is_converged() && matches!(action, Action::Tick(_)) {
            self.running = false;
        }
        drop(lecture);
        self.version += 1;
    }

    /// The status line of the stepping view, e.g. "Value iteration — sweep 7, max |ΔU| = 0.0132".
    pub fn step_status(&self) -> String {
        let lecture = self.lecture.borrow();
        let name = self.step_mode().map(|c| c.label()).unwrap_or("Solve instantly");
        let residual = lecture.residual();
        let mut s = format!("{name} — sweep {}", lecture.sweeps());
        if residual.is_finite() {
            s.push_str(&format!(", max |ΔU| = {residual:.4}"));
        }
        if lecture.mid_sweep() {
            s.push_str(" (mid-sweep)");
        }
        if self.step_mode() == Some(StepChoice::PolicyIteration) {
            s.push_str(match lecture.phase() {
                Phase::Evaluate => ", next: evaluate",
                Phase::Improve => ", next: improve",
            });
        }
        if lecture.is_converged() {
            s.push_str(" — converged");
        }
        if let Some(i) = self.history_view {
            s.push_str(&format!(" — showing recorded sweep {}", i + 1));
        }
        s
    }
}

impl Default for AppState {
    fn default() -> Self {
        Self::new()
    }
}

/// Value iteration to convergence within [`BACKUP_BUDGET`].
pub fn solve_view(model: &GridModel, warm: Option<&[f64]>) -> Solved {
    let states = model.num_states().max(1);
    let stopping = Stopping {
        tolerance: solve::DEFAULT_TOLERANCE,
        max_sweeps: (BACKUP_BUDGET / states).clamp(50, solve::DEFAULT_MAX_SWEEPS),
    };
    let mut vi = match warm {
        Some(u) if u.len() == model.num_states() => ValueIteration::from_utility(u.to_vec(), SweepMode::Synchronous),
        _ => ValueIteration::new(model.num_states(), SweepMode::Synchronous),
    };
    let convergence = vi.run(model, &stopping);
    let sweeps = vi.sweeps();
    let residual = vi.residual();
    let utility = vi.into_utility();
    let greedy = solve::greedy(model, &utility);
    Solved {
        utility: Rc::new(utility),
        greedy: Rc::new(greedy),
        sweeps,
        residual,
        convergence,
    }
}

fn convergence_notice(solved: &Solved) -> Option<Notice> {
    match solved.convergence {
        Convergence::Converged => None,
        Convergence::SweepCap { cap } => Some(Notice {
            text: format!(
                "Value iteration did not converge within {cap} sweeps (max |ΔU| = {:.2e} at the last sweep). With γ = 1 an agent that never reaches a terminal collects reward forever; lower γ or make every state reach a terminal.",
                solved.residual
            ),
            error: true,
        }),
        Convergence::Diverging => Some(Notice {
            text: "The utilities grow without bound: with γ = 1 the agent can collect a positive reward forever without reaching a terminal. Lower γ or the living reward.".into(),
            error: true,
        }),
    }
}

impl Reducible for AppState {
    type Action = Action;

    fn reduce(self: Rc<Self>, action: Action) -> Rc<Self> {
        let p = *self.grid.params();
        let mut next = match action {
            Action::SelectPreset(id) => {
                let mut next = AppState::from_preset(&id);
                next.decimals = self.decimals;
                next.show_q = self.show_q;
                next.show_equation = self.show_equation;
                next.coords = self.coords;
                next.presenter = self.presenter;
                next.speed = self.speed;
                next.tab = self.tab;
                next.editing = self.editing;
                next.tool = self.tool;
                next.terminal_value = self.terminal_value;
                next.reward_value = self.reward_value;
                next.saved = self.saved.clone();
                next.share_link = None;
                let mut history = (*self.history).clone();
                if *next.grid != *self.grid {
                    history.record(&self.grid);
                }
                next.history = Rc::new(history);
                if let Mode::Step(choice) = self.mode {
                    next.mode = self.mode;
                    next.lecture = Rc::new(RefCell::new(lecture_for(&next.model, &next.solved, choice)));
                }
                next
            }
            Action::SetDiscount(discount) => self.with_params(Params { discount, ..p }),
            Action::SetNoise(noise) => self.with_params(Params { noise, ..p }),
            Action::SetNoiseModel(noise_model) => {
                // Keep the noise inside the new model's range.
                let probe = self.grid.with_params(Params {
                    noise: 0.0,
                    noise_model,
                    ..p
                });
                let max = probe.map(|g| g.max_noise()).unwrap_or(1.0);
                self.with_params(Params {
                    noise_model,
                    noise: p.noise.min(max),
                    ..p
                })
            }
            Action::SetLivingReward(living_reward) => self.with_params(Params { living_reward, ..p }),
            Action::SetConvention(convention) => self.with_params(Params { convention, ..p }),
            Action::SetDecimals(decimals) => AppState {
                decimals: decimals.min(6),
                ..(*self).clone()
            },
            Action::Invalid(text) => AppState {
                notice: Some(Notice { text, error: true }),
                ..(*self).clone()
            },
            Action::SetMode(mode) => {
                let mut next = (*self).clone();
                next.mode = mode;
                next.running = false;
                next.history_view = None;
                next.last_event.clear();
                next.notice = if mode == Mode::Live {
                    convergence_notice(&self.solved)
                } else {
                    None
                };
                if let Mode::Step(choice) = mode {
                    next.lecture = Rc::new(RefCell::new(lecture_for(&self.model, &self.solved, choice)));
                }
                next.version += 1;
                next
            }
            Action::Reset => {
                let mut next = (*self).clone();
                let choice = self.step_mode().unwrap_or(StepChoice::ValueIteration);
                let keep_policy = choice == StepChoice::EvaluateCustom;
                let lecture = if keep_policy {
                    let policy = self.lecture.borrow().policy().to_vec();
                    Lecture::new(&*self.model, Algorithm::PolicyEvaluation(Policy::Deterministic(policy)))
                } else {
                    lecture_for(&self.model, &self.solved, choice)
                };
                next.lecture = Rc::new(RefCell::new(lecture));
                next.running = false;
                next.history_view = None;
                next.last_event = "Reset to U = 0.".into();
                next.version += 1;
                next
            }
            Action::Tick(now) => {
                if self.step_mode().is_none() || !self.running {
                    return self;
                }
                let (start, done) = self.run_clock.unwrap_or((now, 0));
                let due = ((now - start).max(0.0) / 1000.0 * self.speed).floor() as usize + 1;
                let n = due.saturating_sub(done).min(8);
                if n == 0 {
                    return self;
                }
                let mut next = (*self).clone();
                for _ in 0..n {
                    next.apply_step(&action);
                    if !next.running {
                        break;
                    }
                }
                next.run_clock = next.running.then_some((start, done + n));
                next
            }
            Action::Step | Action::StepState | Action::Back | Action::Evaluate | Action::Improve => {
                if self.step_mode().is_none() {
                    return self;
                }
                let mut next = (*self).clone();
                next.apply_step(&action);
                next
            }
            Action::ToggleRun => {
                if self.step_mode().is_none() {
                    return self;
                }
                let mut next = (*self).clone();
                next.running = !self.running && !self.lecture.borrow().is_converged();
                next.run_clock = None;
                next.history_view = None;
                next
            }
            Action::SetSpeed(speed) => AppState {
                speed: speed.clamp(MIN_SPEED, MAX_SPEED),
                run_clock: None,
                ..(*self).clone()
            },
            Action::ScrubHistory(view) => AppState {
                history_view: view.filter(|&i| i + 1 < self.history_len()),
                running: false,
                ..(*self).clone()
            },
            Action::ClickCell(i) => {
                let mut next = (*self).clone();
                if self.step_mode() == Some(StepChoice::EvaluateCustom) && self.model.is_open(i) {
                    let current = self.lecture.borrow().policy()[i].unwrap_or(0);
                    next.lecture.borrow_mut().set_action(i, (current + 1) % 4);
                    next.version += 1;
                }
                next.selected = Some(i);
                next
            }
            Action::Select(selected) => AppState {
                selected,
                ..(*self).clone()
            },
            Action::MoveSelection(dr, dc) => {
                let g = &self.grid;
                let (r, c) = self.selected.map(|i| g.position(i)).unwrap_or((g.rows() - 1, 0));
                let r = (r as isize + dr).clamp(0, g.rows() as isize - 1) as usize;
                let c = (c as isize + dc).clamp(0, g.cols() as isize - 1) as usize;
                AppState {
                    selected: Some(g.index(r, c)),
                    ..(*self).clone()
                }
            }
            Action::Hover(hover) => AppState {
                hover,
                ..(*self).clone()
            },
            Action::ToggleQ => AppState {
                show_q: !self.show_q,
                ..(*self).clone()
            },
            Action::ToggleEquation => AppState {
                show_equation: !self.show_equation,
                ..(*self).clone()
            },
            Action::SetCoords(coords) => AppState {
                coords,
                ..(*self).clone()
            },
            Action::TogglePresenter => AppState {
                presenter: !self.presenter,
                ..(*self).clone()
            },
            Action::ToggleHelp => AppState {
                help_open: !self.help_open,
                ..(*self).clone()
            },
            Action::ToggleEdit => AppState {
                editing: !self.editing,
                stroke: None,
                ..(*self).clone()
            },
            Action::SetTool(tool) => AppState {
                tool,
                editing: true,
                ..(*self).clone()
            },
            Action::SetTerminalValue(v) => AppState {
                terminal_value: v,
                tool: Tool::Terminal,
                ..(*self).clone()
            },
            Action::SetRewardValue(v) => AppState {
                reward_value: v,
                tool: Tool::Reward,
                ..(*self).clone()
            },
            Action::PaintStart(i) => {
                if !self.editing || i >= self.grid.cells().len() {
                    return self;
                }
                let mut next = self.paint(i);
                next.stroke = Some(self.grid.clone());
                next
            }
            Action::PaintEnter(i) => {
                if !self.editing || self.stroke.is_none() || i >= self.grid.cells().len() {
                    return self;
                }
                self.paint(i)
            }
            Action::PaintEnd => {
                let Some(before) = self.stroke.clone() else { return self };
                let mut next = (*self).clone();
                next.stroke = None;
                if *before != *self.grid {
                    let mut history = (*self.history).clone();
                    history.record(&before);
                    next.history = Rc::new(history);
                }
                next
            }
            Action::Undo | Action::Redo => {
                let mut history = (*self.history).clone();
                let target = if action == Action::Undo {
                    history.undo(&self.grid)
                } else {
                    history.redo(&self.grid)
                };
                match target {
                    Some(g) => {
                        let mut next = self.replace_grid(g, false);
                        next.history = Rc::new(history);
                        next
                    }
                    None => return self,
                }
            }
            Action::AddLine(edge) => match edit::add_line(&self.grid, edge) {
                Ok(g) => self.replace_grid(g, true),
                Err(e) => self.edit_error(&format!("Cannot add a line at the {}", edge.name()), e),
            },
            Action::RemoveLine(edge) => match edit::remove_line(&self.grid, edge) {
                Ok(g) => self.replace_grid(g, true),
                Err(e) => self.edit_error(&format!("Cannot remove the {} line", edge.name()), e),
            },
            Action::Resize(rows, cols) => match edit::resize(&self.grid, rows, cols) {
                Ok(g) => self.replace_grid(g, true),
                Err(e) => self.edit_error(&format!("Cannot resize to {rows} × {cols}"), e),
            },
            Action::EditText(text) => {
                let mut next = (*self).clone();
                next.text_box.dirty = text != layout::print(&self.grid);
                next.text_box.text = text;
                next
            }
            Action::ApplyText => match layout::parse(&self.text_box.text) {
                Ok(g) => self.replace_grid(g, true),
                Err(e) => {
                    let mut next = (*self).clone();
                    next.text_box.error = Some((e.line, e.column, e.kind.to_string()));
                    next
                }
            },
            Action::ImportFile(name, text) => {
                let parsed = if name.to_ascii_lowercase().ends_with(".json") {
                    layout::from_json(&text).map_err(|e| e.to_string())
                } else {
                    layout::parse(&text).map_err(|e| e.to_string())
                };
                match parsed {
                    Ok(g) => {
                        let mut next = self.replace_grid(g, true);
                        next.notice = Some(Notice {
                            text: format!("Loaded {name}."),
                            error: false,
                        });
                        next
                    }
                    Err(e) => self.edit_error(&format!("Could not load {name}"), e),
                }
            }
            Action::SaveLayout(name) => {
                let name = name.trim().to_string();
                let name = if name.is_empty() {
                    self.grid.name().to_string()
                } else {
                    name
                };
                let mut saved = (*self.saved).clone();
                let grid = (*self.grid).clone().with_name(&name);
                match saved.iter_mut().find(|(n, _)| *n == name) {
                    Some(entry) => entry.1 = grid,
                    None => saved.push((name, grid)),
                }
                saved.truncate(crate::saved::MAX_LAYOUTS);
                AppState {
                    saved: Rc::new(saved),
                    ..(*self).clone()
                }
            }
            Action::LoadLayout(k) => match self.saved.get(k) {
                Some((_, g)) => self.replace_grid(g.clone(), true),
                None => return self,
            },
            Action::RenameLayout(k, name) => {
                let mut saved = (*self.saved).clone();
                if let Some(entry) = saved.get_mut(k) {
                    let name = name.trim();
                    if !name.is_empty() {
                        entry.0 = name.to_string();
                        entry.1 = entry.1.clone().with_name(name);
                    }
                }
                AppState {
                    saved: Rc::new(saved),
                    ..(*self).clone()
                }
            }
            Action::DeleteLayout(k) => {
                let mut saved = (*self.saved).clone();
                if k < saved.len() {
                    saved.remove(k);
                }
                AppState {
                    saved: Rc::new(saved),
                    ..(*self).clone()
                }
            }
            Action::MakeLink => AppState {
                share_link: Some(self.fragment()),
                ..(*self).clone()
            },
            Action::Restored(saved, problem) => {
                let mut next = match saved {
                    Some(s) => {
                        let mut next = (*self).clone();
                        next.set_grid(s.current);
                        next.preset = s.preset;
                        next.saved = Rc::new(s.layouts);
                        next
                    }
                    None => (*self).clone(),
                };
                if let Some(text) = problem {
                    next.notice = Some(Notice { text, error: true });
                }
                next
            }
            Action::SetTab(tab) => AppState {
                tab,
                running: false,
                ..(*self).clone()
            },
            Action::CloseOverlays => AppState {
                help_open: false,
                ..(*self).clone()
            },
        };
        next.refresh_display();
        Rc::new(next)
    }
}
