//! The Learn view's state ([`LearnLab`]): one learner, or two side by side,
//! on the layout chosen in the Plan view; what they have done; and the
//! long work — an episode animated at a speed, or a `Run` of many episodes —
//! advanced one animation frame at a time within a time budget
//! ([`FRAME_BUDGET_MS`]), so the page never freezes.
//!
//! The learners keep the layout they were built on: when the Plan view's
//! layout changes, learners that have not learned anything yet move to it,
//! and learners with progress keep learning on theirs, with a notice and
//! [`LearnMsg::UseNewLayout`] to start over on the new one. A run keeps
//! going while the user looks at another tab.

use super::explain::{truth, Truth};
use super::q_table::{q_table_file_name, QTable};
use super::session::{Reference, ReferenceKind, Session};
use super::settings::{LearnerChoice, Settings, TraceChoice};
use crate::gridworld::{Action, Gridworld};
use crate::i18n::{fmt_num, tr, Lang, Localize, Text};
use crate::lab::Lab;
use crate::notice::Notice;
use crate::series::tail_mean;
use crate::solve::{self, Greedy, Stopping, SweepMode};
use std::rc::Rc;

/// Milliseconds of learning per animation frame during `Run`.
pub const FRAME_BUDGET_MS: f64 = 10.0;
/// Most episodes one `Run` may ask for.
pub const MAX_RUN_EPISODES: u64 = 1_000_000;
/// Animation speeds, steps per second.
pub const MIN_SPEED: f64 = 1.0;
pub const MAX_SPEED: f64 = 100.0;

/// What the frame loop is doing.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Activity {
    Idle,
    /// Stepping at the speed slider's rate until every learner ends an episode.
    Animate {
        anchor: f64,
    },
    /// Running `target` episodes per learner as fast as the frame budget allows.
    Run {
        target: usize,
        done: usize,
        started: f64,
    },
}

/// Episodes done and asked for by the current or last Run.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct Progress {
    pub done: usize,
    pub target: usize,
}

/// A finished (or stopped) Run.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RunSummary {
    pub episodes: usize,
    /// Wall-clock milliseconds from Run to the end.
    pub ms: f64,
}

/// The view's switches.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum LearnToggle {
    /// Q-values as CS188's triangles.
    QValues,
    /// The true values beside the learned ones.
    TrueValues,
    /// Visit counts N(s,a) as a heat map.
    Visits,
    /// Eligibility traces e(s,a) as a heat map.
    Traces,
}

/// Everything the Learn view can ask for.
#[derive(Debug, Clone, PartialEq)]
pub enum LearnMsg {
    /// The Plan view's layout (with its parameters) changed, or the view mounted.
    Layout(Rc<Gridworld>),
    /// Start over on the layout the Plan view has now.
    UseNewLayout,
    Step,
    Episode,
    Run,
    Stop,
    Reset,
    SetSettings(Settings),
    /// A typed value that was refused: show why, change nothing.
    Invalid(Text),
    SetSpeed(f64),
    SetRunEpisodes(usize),
    Toggle(LearnToggle, bool),
    /// The side-by-side panel on or off.
    SetCompare(bool),
    SetSecond(LearnerChoice),
    Select(usize),
    /// The action whose learned model P̂(·|s, a) is shown.
    ModelAction(Action),
    /// An arrow key: one step of learner 1 with this action.
    Drive(Action),
    /// A Q table file (`rl-lab-q-table` JSON, as the download and
    /// `rl-lab learn … --save-q` write it) was chosen.
    LoadQTable {
        name: String,
        text: String,
        how: QLoad,
    },
    /// Hide the loaded Q table.
    ClearLoadedQ,
    /// A file could not be read (by the browser) or written.
    FileError {
        name: String,
        reason: String,
    },
}

/// What a loaded Q table is for.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum QLoad {
    /// Shown beside learner 1, compared with its Q.
    Compare,
    /// Becomes learner 1's Q; learning goes on from it.
    Continue,
}

/// A Q table loaded to compare with.
#[derive(Debug, Clone, PartialEq)]
pub struct LoadedQ {
    /// The file's name.
    pub name: String,
    /// Q(s, ·) per cell (`None` on walls and terminals).
    pub q: Rc<Vec<Option<[f64; 4]>>>,
    /// max_a Q(s, a) on open cells; the true U (the terminal's reward) elsewhere.
    pub utility: Rc<Vec<f64>>,
    pub greedy: Rc<Greedy>,
}

/// Learner 1's Q against the loaded table, over the open cells.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct QComparison {
    /// Cells where the greedy actions (with ties) are the same.
    pub agree: usize,
    pub open: usize,
    /// The largest |Q(s, a) − Q_loaded(s, a)|.
    pub max_abs_diff: f64,
}

/// What the heat map over a learner's grid shows.
#[derive(Debug, Clone, PartialEq)]
pub enum Heat {
    /// Visit counts N(s, a).
    Visits(Vec<[f64; 4]>),
    /// Eligibility traces e(s, a) (TD's state trace on all four actions).
    Traces(Vec<[f64; 4]>),
    /// Traces were asked for, but this learner keeps none.
    NoTraces,
}

/// The Learn view's state.
#[derive(Debug, Clone)]
pub struct LearnLab {
    /// The layout the learners learn on.
    grid: Option<Rc<Gridworld>>,
    /// The Plan view's layout when it differs from `grid` and the learners
    /// have progress to lose.
    pending: Option<Rc<Gridworld>>,
    /// The settings (or the side-by-side learner) changed while the
    /// learners had progress: they go on as they were, and the new
    /// settings start with the next reset. One rule, said on the page.
    pub settings_pending: bool,
    /// Value iteration's U* and greedy policy of the layout (its last
    /// sweep's values where it did not converge: `true_converged`).
    true_utility: Rc<Vec<f64>>,
    true_policy: Rc<Greedy>,
    /// Whether U* converged: a learner is measured against it only then.
    true_converged: bool,
    pub settings: Settings,
    /// The learner of the side-by-side panel.
    pub second: Option<LearnerChoice>,
    pub sessions: Vec<Session>,
    /// Why the learners could not be set up.
    pub setup_error: Option<Text>,
    pub notice: Option<Notice>,
    pub activity: Activity,
    ended: Vec<bool>,
    pub speed: f64,
    pub run_episodes: usize,
    pub progress: Progress,
    pub last_run: Option<RunSummary>,
    pub show_q: bool,
    pub show_true: bool,
    pub show_visits: bool,
    pub show_traces: bool,
    pub selected: Option<usize>,
    pub model_action: Option<Action>,
    /// A Q table loaded to compare with (it fits `grid`).
    pub loaded_q: Option<LoadedQ>,
}

impl Default for LearnLab {
    fn default() -> Self {
        Self::new()
    }
}

impl LearnLab {
    pub fn new() -> Self {
        LearnLab {
            grid: None,
            pending: None,
            settings_pending: false,
            true_utility: Rc::new(Vec::new()),
            true_converged: false,
            true_policy: Rc::new(Greedy {
                action: Vec::new(),
                ties: Vec::new(),
            }),
            settings: Settings::default(),
            second: None,
            sessions: Vec::new(),
            setup_error: None,
            notice: None,
            activity: Activity::Idle,
            ended: Vec::new(),
            speed: 8.0,
            run_episodes: 200,
            progress: Progress::default(),
            last_run: None,
            show_q: true,
            show_true: false,
            show_visits: false,
            show_traces: false,
            selected: None,
            model_action: None,
            loaded_q: None,
        }
    }

    /// The layout the learners learn on.
    pub fn grid(&self) -> Option<&Rc<Gridworld>> {
        self.grid.as_ref()
    }

    /// The Plan view's newer layout, when the learners keep an older one.
    pub fn pending_layout(&self) -> Option<&Rc<Gridworld>> {
        self.pending.as_ref()
    }

    pub fn idle(&self) -> bool {
        self.activity == Activity::Idle
    }

    pub fn running(&self) -> bool {
        matches!(self.activity, Activity::Run { .. })
    }

    /// Some learner has done something that a rebuild would throw away.
    fn has_progress(&self) -> bool {
        self.sessions.iter().any(|s| s.agent.steps() > 0)
    }

    /// Starts every learner over on `grid` (with U* solved on it).
    fn build(&mut self, grid: Rc<Gridworld>) {
        let model = grid.model();
        let solution = solve::value_iteration::solve(
            &model,
            SweepMode::Synchronous,
            &Stopping {
                tolerance: 1e-10,
                ..Stopping::default()
            },
        );
        self.true_policy = Rc::new(solve::greedy(&model, &solution.utility));
        self.true_converged = solution.converged();
        self.true_utility = Rc::new(solution.utility);
        if self.grid.as_ref().is_some_and(|g| **g != *grid) {
            // A table of the old layout does not fit the new one.
            self.loaded_q = None;
        }
        self.grid = Some(grid);
        self.pending = None;
        self.rebuild();
    }

    /// Starts every learner over on the current layout.
    fn rebuild(&mut self) {
        let Some(grid) = self.grid.clone() else { return };
        self.activity = Activity::Idle;
        self.progress = Progress::default();
        if self.selected.is_some_and(|s| s >= grid.cells().len()) {
            self.selected = None;
        }
        let mut all = vec![self.settings.clone()];
        if let Some(c) = self.second {
            all.push(self.settings.with_learner(c));
        }
        let optimal = self.true_converged.then(|| Reference {
            kind: ReferenceKind::Optimal,
            utility: self.true_utility.clone(),
            greedy: self.true_policy.clone(),
        });
        let mut sessions = Vec::new();
        for s in all {
            match Session::new(&grid, s, optimal.as_ref()) {
                Ok(x) => sessions.push(x),
                Err(e) => {
                    self.setup_error = Some(
                        Text::new("learn-setup-error")
                            .arg("learner", Text::new(self.settings.learner.short()))
                            .arg("error", e.text()),
                    );
                    self.sessions = Vec::new();
                    return;
                }
            }
        }
        self.setup_error = None;
        self.sessions = sessions;
    }

    fn reset(&mut self) {
        self.notice = None;
        self.settings_pending = false;
        self.last_run = None;
        match self.pending.take() {
            Some(g) => self.build(g),
            None => self.rebuild(),
        }
    }

    /// New settings: applied at once when nothing is lost (no learner has
    /// taken a step), else kept for the next reset while the learners go
    /// on with theirs ([`LearnLab::settings_pending`]).
    fn change_learners(&mut self) {
        if self.has_progress() {
            self.settings_pending = true;
        } else {
            self.reset();
        }
    }

    /// Learner `i`'s Q as an `rl-lab-q-table` file (TD's Q through the true
    /// model and ADP's through its learned one, as `rl-lab learn … --save-q`).
    pub fn q_table_json(&self, i: usize) -> Option<String> {
        self.sessions.get(i).map(|s| QTable::from_agent(&s.agent).to_json())
    }

    /// The file name a download of learner `i`'s Q gets.
    pub fn q_table_file_name(&self, i: usize) -> String {
        let learner = self
            .sessions
            .get(i)
            .map_or(self.settings.learner, |s| s.settings.learner);
        q_table_file_name(learner.id(), self.grid.as_ref().map_or("", |g| g.name()))
    }

    /// Reads a Q table file: refused with a located notice when it is not a
    /// Q table or does not fit the layout; else shown beside learner 1, or
    /// made learner 1's Q.
    fn load_q_table(&mut self, name: String, text: &str, how: QLoad) {
        let Some(grid) = self.grid.clone() else { return };
        let table = match QTable::from_json(text).and_then(|t| t.check_layout(&grid).map(|()| t)) {
            Ok(t) => t,
            Err(e) => {
                self.notice = Some(Notice::error(e.text(&name)));
                return;
            }
        };
        let cells = table.cells();
        match how {
            QLoad::Compare => {
                let utility = cells
                    .iter()
                    .enumerate()
                    .map(|(s, q)| match q {
                        Some(q) => q[0].max(q[1]).max(q[2].max(q[3])),
                        None => self.true_utility.get(s).copied().unwrap_or(0.0),
                    })
                    .collect();
                let greedy = greedy_of(cells.iter().map(|q| tied_best(q.as_ref())).collect());
                self.loaded_q = Some(LoadedQ {
                    name: name.clone(),
                    q: Rc::new(cells),
                    utility: Rc::new(utility),
                    greedy: Rc::new(greedy),
                });
                self.notice = Some(Notice::info(
                    Text::new("learn-q-loaded").arg("file", Text::verbatim(name)),
                ));
            }
            QLoad::Continue => {
                self.activity = Activity::Idle;
                let Some(s) = self.sessions.first_mut() else { return };
                match s.agent.load_q(&cells) {
                    Ok(()) => {
                        s.last = None;
                        self.notice = Some(Notice::info(
                            Text::new("learn-q-continued").arg("file", Text::verbatim(name)),
                        ));
                    }
                    Err(e) => {
                        self.notice = Some(Notice::error(
                            Text::new("learn-q-refused")
                                .arg("file", Text::verbatim(name))
                                .arg("error", e.text()),
                        ))
                    }
                }
            }
        }
    }

    /// Learner 1's Q against the loaded table.
    pub fn q_comparison(&self) -> Option<QComparison> {
        let loaded = self.loaded_q.as_ref()?;
        let q = self.sessions.first()?.agent.q_values();
        let (mut agree, mut open, mut max_abs_diff) = (0, 0, 0.0f64);
        for (mine, theirs) in q.iter().zip(loaded.q.iter()) {
            if let (Some(a), Some(b)) = (mine, theirs) {
                open += 1;
                agree += usize::from(tied_best(Some(a)) == tied_best(Some(b)));
                for k in 0..4 {
                    max_abs_diff = max_abs_diff.max((a[k] - b[k]).abs());
                }
            }
        }
        Some(QComparison {
            agree,
            open,
            max_abs_diff,
        })
    }

    /// The arrow keys: one step of learner 1 with the action chosen by hand.
    fn drive(&mut self, action: Action) {
        self.activity = Activity::Idle;
        let Some(s) = self.sessions.first_mut() else { return };
        match s.step_with(action) {
            Ok(_) => self.notice = None,
            Err(e) => self.notice = Some(Notice::error(Text::new("learn-drive-error").arg("error", e.text()))),
        }
    }

    /// The arrow keys drive learner 1 (SARSA and Q(λ) choose their next
    /// action themselves, so they cannot be driven).
    pub fn can_drive(&self) -> bool {
        // The learner that runs (new settings may wait for a reset).
        let s = self.sessions.first().map(|s| &s.settings).unwrap_or(&self.settings);
        !(s.learner == LearnerChoice::Sarsa || (s.learner == LearnerChoice::QLearning && s.traces != TraceChoice::Off))
    }

    /// The status line of learner `i` in `lang`: episodes, steps, ε, the
    /// mean return of the last 20 episodes and the RMS error against the
    /// true values.
    pub fn status(&self, i: usize, lang: Lang) -> String {
        let Some(s) = self.sessions.get(i) else {
            return String::new();
        };
        let agent = &s.agent;
        let mut status = Text::new("learn-status-counts")
            .arg("episodes", agent.episodes())
            .arg("steps", agent.steps())
            .render(lang);
        if agent.episode_steps() > 0 {
            status.push_str(
                &Text::new("learn-status-in-episode")
                    .arg("episode", agent.episodes() + 1)
                    .arg("step", agent.episode_steps())
                    .render(lang),
            );
        }
        let eps = agent.epsilon();
        if !s.settings.learner.passive() && eps > 0.0 {
            status.push_str(&format!(", ε = {}", fmt_num(lang, eps, 3)));
        }
        let returns = agent.returns();
        let tail = returns.len().min(20);
        if let Some(m) = tail_mean(returns, 20) {
            status.push_str(
                &Text::new("learn-status-mean-return")
                    .arg("n", tail)
                    .num("mean", m, 3)
                    .render(lang),
            );
        }
        if let (Some(r), Some(reference)) = (s.rms.last(), &s.reference) {
            status.push_str(&format!(
                ", RMS(U − {}) = {}",
                tr(lang, reference.kind.name()),
                fmt_num(lang, *r, 3)
            ));
        } else if s.reference.is_none() && !s.settings.learner.random_policy() && !self.true_converged {
            // No U* to measure against: say so rather than show nothing.
            status.push_str(&Text::new("learn-status-no-optimum").render(lang));
        }
        status
    }

    /// The heat map of learner `i`, if one is asked for.
    pub fn heat(&self, i: usize) -> Option<Heat> {
        let agent = &self.sessions.get(i)?.agent;
        if self.show_traces {
            let traces = agent
                .action_traces()
                .or_else(|| agent.state_traces().map(|e| e.into_iter().map(|x| [x; 4]).collect()));
            return Some(match traces {
                Some(t) => Heat::Traces(t),
                None => Heat::NoTraces,
            });
        }
        self.show_visits
            .then(|| Heat::Visits(agent.visits().iter().map(|n| n.map(|c| c as f64)).collect()))
    }

    /// The true value of the entry learner `i`'s last step updated.
    pub fn truth(&self, i: usize, lang: Lang) -> Option<Truth> {
        let s = self.sessions.get(i)?;
        let (rec, _) = s.last.as_ref()?;
        truth(s, rec, lang)
    }

    /// The run status: what the frame loop is doing or did.
    pub fn run_text(&self) -> Text {
        match (self.activity, self.last_run) {
            (Activity::Run { done, target, .. }, _) => {
                Text::new("learn-running").arg("done", done).arg("target", target)
            }
            (Activity::Animate { .. }, _) => Text::new("learn-animating"),
            (_, Some(r)) => Text::new("learn-ran").arg("episodes", r.episodes).num("ms", r.ms, 0),
            _ => Text::new("learn-idle"),
        }
    }
}

/// The learned model P̂(s′|s, a) beside the true P(s′|s, a) for one cell
/// and action (model-based learners only).
#[derive(Debug, Clone, PartialEq)]
pub struct ModelView {
    pub state: usize,
    pub action: Action,
    pub p_hat: Vec<(usize, f64)>,
    pub p_true: Vec<(usize, f64)>,
    /// N(s, a).
    pub count: u64,
}

impl LearnLab {
    /// Learner 1's learned model at the selected cell (else the last step's
    /// state, the start, the first open cell) for the chosen action (else
    /// the last step's); `None` for a model-free learner.
    pub fn model_view(&self) -> Option<ModelView> {
        let s = self.sessions.first()?;
        let agent = &s.agent;
        let state = self
            .selected
            .filter(|&c| agent.env().is_open(c))
            .or_else(|| s.last.map(|(r, _)| r.transition.state))
            .or_else(|| agent.env().start())
            .or_else(|| agent.env().open_cells().first().copied())?;
        let action = self
            .model_action
            .or_else(|| s.last.map(|(r, _)| r.transition.action))
            .unwrap_or(Action::Up);
        let p_hat = agent.p_hat(state, action)?;
        let p_true = agent.env().true_p(state, action).unwrap_or_default();
        let count = agent.visits().get(state).map(|n| n[action.index()]).unwrap_or(0);
        Some(ModelView {
            state,
            action,
            p_hat,
            p_true,
            count,
        })
    }
}

/// The greedy actions of Q(s, ·) with ties (as the learners break them).
fn tied_best(q: Option<&[f64; 4]>) -> Vec<Action> {
    q.map_or_else(Vec::new, |q| {
        solve::backup::arg_max(q)
            .1
            .into_iter()
            .map(Action::from_index)
            .collect()
    })
}

/// The greedy ties as the grid view draws them (action indices).
pub fn greedy_of(ties: Vec<Vec<Action>>) -> Greedy {
    let ties: Vec<Vec<usize>> = ties
        .into_iter()
        .map(|t| t.into_iter().map(|a| a.index()).collect())
        .collect();
    Greedy {
        action: ties.iter().map(|t| t.first().copied()).collect(),
        ties,
    }
}

impl Lab for LearnLab {
    type Msg = LearnMsg;

    fn apply(&mut self, msg: LearnMsg, now_ms: f64) {
        match msg {
            LearnMsg::Layout(grid) => {
                let same = self.grid.as_ref().is_some_and(|g| Rc::ptr_eq(g, &grid) || **g == *grid);
                if same {
                    self.pending = None;
                } else if self.grid.is_none() || !self.has_progress() {
                    self.build(grid);
                } else {
                    self.pending = Some(grid);
                }
            }
            LearnMsg::UseNewLayout => {
                if let Some(g) = self.pending.take() {
                    self.notice = None;
                    self.last_run = None;
                    self.build(g);
                }
            }
            LearnMsg::Step => {
                if self.sessions.is_empty() {
                    return;
                }
                self.activity = Activity::Idle;
                self.notice = None;
                for s in &mut self.sessions {
                    s.step();
                }
            }
            LearnMsg::Episode => {
                if self.sessions.is_empty() {
                    return;
                }
                self.notice = None;
                self.ended = vec![false; self.sessions.len()];
                let period = 1000.0 / self.speed.clamp(MIN_SPEED, MAX_SPEED);
                // The first step right away.
                self.activity = Activity::Animate {
                    anchor: now_ms - period,
                };
            }
            LearnMsg::Run => {
                if self.sessions.is_empty() {
                    return;
                }
                self.notice = None;
                self.last_run = None;
                self.progress = Progress {
                    done: 0,
                    target: self.run_episodes,
                };
                self.activity = Activity::Run {
                    target: self.run_episodes,
                    done: 0,
                    started: now_ms,
                };
            }
            LearnMsg::Stop => {
                if let Activity::Run { done, started, .. } = self.activity {
                    self.last_run = Some(RunSummary {
                        episodes: done,
                        ms: now_ms - started,
                    });
                }
                self.activity = Activity::Idle;
            }
            LearnMsg::Reset => self.reset(),
            LearnMsg::SetSettings(s) => {
                self.settings = s;
                self.change_learners();
            }
            LearnMsg::Invalid(text) => self.notice = Some(Notice::error(text)),
            LearnMsg::SetSpeed(v) => {
                if v.is_finite() {
                    self.speed = v.clamp(MIN_SPEED, MAX_SPEED);
                }
            }
            LearnMsg::SetRunEpisodes(n) => self.run_episodes = n.clamp(1, MAX_RUN_EPISODES as usize),
            LearnMsg::Toggle(which, on) => match which {
                LearnToggle::QValues => self.show_q = on,
                LearnToggle::TrueValues => self.show_true = on,
                // One heat map at a time (two on one grid showed one of
                // them with no word of which).
                LearnToggle::Visits => {
                    self.show_visits = on;
                    self.show_traces &= !on;
                }
                LearnToggle::Traces => {
                    self.show_traces = on;
                    self.show_visits &= !on;
                }
            },
            LearnMsg::SetCompare(on) => {
                self.second = on.then(|| {
                    if self.settings.learner == LearnerChoice::Sarsa {
                        LearnerChoice::QLearning
                    } else {
                        LearnerChoice::Sarsa
                    }
                });
                self.change_learners();
            }
            LearnMsg::SetSecond(c) => {
                self.second = Some(c);
                self.change_learners();
            }
            LearnMsg::Select(s) => self.selected = Some(s),
            LearnMsg::ModelAction(a) => self.model_action = Some(a),
            LearnMsg::Drive(a) => self.drive(a),
            LearnMsg::LoadQTable { name, text, how } => self.load_q_table(name, &text, how),
            LearnMsg::ClearLoadedQ => self.loaded_q = None,
            LearnMsg::FileError { name, reason } => {
                self.notice = Some(Notice::error(
                    Text::new("learn-file-unreadable")
                        .arg("file", Text::verbatim(name))
                        .arg("reason", reason),
                ))
            }
        }
    }

    fn busy(&self) -> bool {
        !self.idle()
    }

    fn frame(&mut self, now_ms: f64, clock: &dyn Fn() -> f64) -> bool {
        match self.activity {
            Activity::Idle => false,
            Activity::Animate { anchor } => {
                let period = 1000.0 / self.speed.clamp(MIN_SPEED, MAX_SPEED);
                let due = ((now_ms - anchor) / period).floor().max(0.0) as usize;
                for _ in 0..due.min(1000) {
                    for (i, s) in self.sessions.iter_mut().enumerate() {
                        if !self.ended.get(i).copied().unwrap_or(true) && s.step().end.is_some() {
                            self.ended[i] = true;
                        }
                    }
                    if self.ended.iter().all(|&e| e) {
                        self.activity = Activity::Idle;
                        return true;
                    }
                }
                self.activity = Activity::Animate {
                    anchor: anchor + due as f64 * period,
                };
                due > 0
            }
            Activity::Run {
                target,
                mut done,
                started,
            } => {
                let t0 = clock();
                while done < target {
                    for s in &mut self.sessions {
                        s.run_episode();
                    }
                    done += 1;
                    if clock() - t0 >= FRAME_BUDGET_MS {
                        break;
                    }
                }
                self.progress = Progress { done, target };
                if done >= target || self.sessions.is_empty() {
                    self.activity = Activity::Idle;
                    self.last_run = Some(RunSummary {
                        episodes: done,
                        ms: clock() - started,
                    });
                } else {
                    self.activity = Activity::Run { target, done, started };
                }
                true
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::gridworld::presets;
    use crate::learn::Agent;
    use std::cell::Cell;

    fn aima() -> Rc<Gridworld> {
        Rc::new(presets::find("aima-4x3").unwrap().layout())
    }

    fn lab() -> LearnLab {
        let mut lab = LearnLab::new();
        lab.apply(LearnMsg::Layout(aima()), 0.0);
        lab
    }

    /// A clock that advances 1 ms each time it is read.
    fn ticking() -> impl Fn() -> f64 {
        let t = Cell::new(0.0);
        move || {
            t.set(t.get() + 1.0);
            t.get()
        }
    }

    #[test]
    fn no_learner_is_measured_against_a_u_star_that_did_not_converge() {
        // AIMA 4 x 3, γ = 1, living reward +0.5: value iteration never
        // converges, so there is no U* and no RMS error against one.
        let base = presets::find("aima-4x3").unwrap().layout();
        let paying = base
            .with_params(crate::gridworld::Params {
                discount: 1.0,
                living_reward: 0.5,
                ..*base.params()
            })
            .unwrap();
        let mut lab = LearnLab::new();
        lab.apply(LearnMsg::Layout(Rc::new(paying)), 0.0);
        assert!(lab.sessions[0].reference.is_none());
        let status = lab.status(0, Lang::En);
        assert!(!status.contains("RMS") && status.contains("no U*"), "{status}");
        // The layout's own parameters: U* converges and is the reference.
        let own = self::lab();
        assert!(own.sessions[0].reference.is_some());
    }

    #[test]
    fn a_run_advances_in_frames_and_replays_the_core_agent() {
        let mut lab = lab();
        lab.apply(LearnMsg::SetRunEpisodes(50), 0.0);
        lab.apply(LearnMsg::Run, 0.0);
        let clock = ticking();
        let mut frames = 0;
        while lab.busy() {
            lab.frame(0.0, &clock);
            frames += 1;
            assert!(frames < 1000);
        }
        // The 1 ms clock and the 10 ms budget: about 10 episodes a frame.
        assert!(frames > 1, "{frames}");
        assert_eq!(lab.progress, Progress { done: 50, target: 50 });
        assert_eq!(lab.last_run.map(|r| r.episodes), Some(50));
        let g = aima();
        let mut agent = Agent::new(&g, Settings::default().config(&g)).unwrap();
        agent.run_episodes(50);
        assert_eq!(lab.sessions[0].agent.returns(), agent.returns());
        assert_eq!(lab.sessions[0].rms.len(), 50);
    }

    #[test]
    fn an_episode_animates_at_the_speed() {
        let mut lab = lab();
        lab.apply(LearnMsg::SetSpeed(10.0), 0.0);
        lab.apply(LearnMsg::Episode, 1000.0);
        // The first step at once, then one every 100 ms.
        assert!(lab.frame(1000.0, &|| 0.0));
        assert_eq!(lab.sessions[0].agent.steps(), 1);
        assert!(!lab.frame(1050.0, &|| 0.0));
        lab.frame(1300.0, &|| 0.0);
        assert_eq!(lab.sessions[0].agent.steps(), 4);
        let mut t = 1300.0;
        while lab.busy() {
            t += 100.0;
            lab.frame(t, &|| 0.0);
        }
        assert_eq!(lab.sessions[0].agent.episodes(), 1);
    }

    #[test]
    fn a_new_layout_waits_while_the_learners_have_progress() {
        let mut lab = lab();
        let other = Rc::new(presets::find("cliff-walking").unwrap().layout());
        // Nothing learned yet: the learners move to the new layout at once.
        lab.apply(LearnMsg::Layout(other.clone()), 0.0);
        assert_eq!(lab.grid().unwrap().name(), other.name());
        lab.apply(LearnMsg::Step, 0.0);
        lab.apply(LearnMsg::Layout(aima()), 0.0);
        assert_eq!(lab.grid().unwrap().name(), other.name());
        assert!(lab.pending_layout().is_some());
        assert_eq!(lab.sessions[0].agent.steps(), 1);
        lab.apply(LearnMsg::UseNewLayout, 0.0);
        assert_eq!(lab.grid().unwrap().name(), aima().name());
        assert_eq!(lab.sessions[0].agent.steps(), 0);
        assert!(lab.pending_layout().is_none());
    }

    #[test]
    fn new_settings_wait_for_a_reset_while_the_learners_have_progress() {
        let mut lab = lab();
        // Nothing learned yet: a new α applies at once.
        let mut s = lab.settings.clone();
        s.alpha = 0.5;
        lab.apply(LearnMsg::SetSettings(s.clone()), 0.0);
        assert_eq!(lab.sessions[0].settings.alpha, 0.5);
        assert!(!lab.settings_pending);
        // After some steps the learners keep their settings and progress.
        for _ in 0..5 {
            lab.apply(LearnMsg::Step, 0.0);
        }
        let steps = lab.sessions[0].agent.steps();
        assert_eq!(steps, 5);
        s.alpha = 0.2;
        lab.apply(LearnMsg::SetSettings(s.clone()), 0.0);
        lab.apply(LearnMsg::SetCompare(true), 0.0);
        assert!(lab.settings_pending);
        assert_eq!(lab.sessions.len(), 1, "the side-by-side learner waits too");
        assert_eq!(lab.sessions[0].settings.alpha, 0.5);
        assert_eq!(lab.sessions[0].agent.steps(), steps, "nothing thrown away");
        lab.apply(LearnMsg::Step, 0.0);
        assert_eq!(lab.sessions[0].agent.steps(), steps + 1, "training goes on");
        // Reset starts both learners with the new settings.
        lab.apply(LearnMsg::Reset, 0.0);
        assert!(!lab.settings_pending);
        assert_eq!(lab.sessions.len(), 2);
        assert_eq!(lab.sessions[0].settings.alpha, 0.2);
        assert_eq!(lab.sessions[0].agent.steps(), 0);
    }

    #[test]
    fn driving_sarsa_is_refused_with_a_message() {
        let mut lab = lab();
        let s = lab.settings.with_learner(LearnerChoice::Sarsa);
        lab.apply(LearnMsg::SetSettings(s), 0.0);
        assert!(!lab.can_drive());
        lab.apply(LearnMsg::Drive(Action::Up), 0.0);
        assert!(lab.notice.as_ref().is_some_and(|n| n.is_error()));
        let td = lab.settings.with_learner(LearnerChoice::TdOptimal);
        lab.apply(LearnMsg::SetSettings(td), 0.0);
        lab.apply(LearnMsg::Drive(Action::Up), 0.0);
        assert!(lab.notice.is_none());
        assert_eq!(lab.sessions[0].agent.steps(), 1);
        assert_eq!(lab.sessions[0].last.map(|(_, by_hand)| by_hand), Some(true));
    }

    #[test]
    fn the_status_line_counts_in_words() {
        let mut lab = lab();
        let en = |lab: &LearnLab| lab.status(0, Lang::En);
        assert!(en(&lab).starts_with("0 episodes, 0 steps"), "{}", en(&lab));
        lab.apply(LearnMsg::Step, 0.0);
        assert!(
            en(&lab).starts_with("0 episodes, 1 step (episode 1: step 1)"),
            "{}",
            en(&lab)
        );
        assert_eq!(lab.status(7, Lang::En), "");
        // Slovenian counts have four plural forms.
        assert!(
            lab.status(0, Lang::Sl).contains("1 korak"),
            "{}",
            lab.status(0, Lang::Sl)
        );
    }

    #[test]
    fn traces_asked_of_a_learner_without_them_say_so() {
        let mut lab = lab();
        lab.apply(LearnMsg::Toggle(LearnToggle::Traces, true), 0.0);
        assert_eq!(lab.heat(0), Some(Heat::NoTraces));
        lab.apply(LearnMsg::Toggle(LearnToggle::Traces, false), 0.0);
        lab.apply(LearnMsg::Toggle(LearnToggle::Visits, true), 0.0);
        lab.apply(LearnMsg::Step, 0.0);
        match lab.heat(0) {
            Some(Heat::Visits(v)) => assert_eq!(v.iter().flatten().sum::<f64>(), 1.0),
            other => panic!("{other:?}"),
        }
    }

    #[test]
    fn one_heat_map_at_a_time() {
        let mut lab = lab();
        lab.apply(LearnMsg::Toggle(LearnToggle::Visits, true), 0.0);
        lab.apply(LearnMsg::Toggle(LearnToggle::Traces, true), 0.0);
        assert!(lab.show_traces && !lab.show_visits, "ticking traces unticks visits");
        lab.apply(LearnMsg::Toggle(LearnToggle::Visits, true), 0.0);
        assert!(lab.show_visits && !lab.show_traces, "and the other way round");
        assert!(matches!(lab.heat(0), Some(Heat::Visits(_))));
    }

    #[test]
    fn a_q_table_downloads_loads_back_to_compare_and_to_continue_from() {
        let mut lab = lab();
        lab.apply(LearnMsg::SetRunEpisodes(200), 0.0);
        lab.apply(LearnMsg::Run, 0.0);
        while lab.busy() {
            lab.frame(0.0, &ticking());
        }
        let learned = lab.sessions[0].agent.q_values();
        let json = lab.q_table_json(0).unwrap();
        assert_eq!(lab.q_table_file_name(0), "rl-lab-q-learning-aima-4x3-q-table.json");
        assert_eq!(QTable::from_json(&json).unwrap().cells(), learned);
        // Compare: shown beside learner 1, which agrees with itself everywhere.
        let load = |how| LearnMsg::LoadQTable {
            name: "q.json".into(),
            text: json.clone(),
            how,
        };
        lab.apply(load(QLoad::Compare), 0.0);
        assert_eq!(lab.notice.as_ref().map(|n| &*n.text.id), Some("learn-q-loaded"));
        let loaded = lab.loaded_q.clone().unwrap();
        assert_eq!(*loaded.q, learned);
        assert_eq!(loaded.utility[lab.grid().unwrap().index(0, 3)], 1.0, "the terminal's U");
        let c = lab.q_comparison().unwrap();
        assert_eq!((c.agree, c.open, c.max_abs_diff), (9, 9, 0.0));
        // Continue: a fresh learner takes the table's Q and learns on from it.
        lab.apply(LearnMsg::Reset, 0.0);
        assert_ne!(lab.sessions[0].agent.q_values(), learned);
        assert!(lab.q_comparison().unwrap().max_abs_diff > 0.1);
        lab.apply(load(QLoad::Continue), 0.0);
        assert_eq!(lab.notice.as_ref().map(|n| &*n.text.id), Some("learn-q-continued"));
        assert_eq!(lab.sessions[0].agent.q_values(), learned);
        assert_eq!(lab.q_comparison().unwrap().max_abs_diff, 0.0);
        lab.apply(LearnMsg::Episode, 0.0);
        while lab.busy() {
            lab.frame(1e9, &|| 0.0);
        }
        assert_eq!(lab.sessions[0].agent.episodes(), 1);
        lab.apply(LearnMsg::ClearLoadedQ, 0.0);
        assert!(lab.loaded_q.is_none() && lab.q_comparison().is_none());
    }

    #[test]
    fn a_bad_q_table_is_refused_with_where_and_why_and_nothing_changes() {
        let mut lab = lab();
        lab.apply(LearnMsg::Step, 0.0);
        let before = lab.sessions[0].agent.q_values();
        let cliff = presets::find("cliff-walking").unwrap().layout();
        let other = QTable::from_cells(cliff.rows(), cliff.cols(), &vec![None; cliff.cells().len()]).to_json();
        let mut wall = QTable::from_agent(&lab.sessions[0].agent);
        wall.q[1][1] = Some([0.0; 4]);
        for (text, id, words) in [
            ("{\"format\": ", "q-table-not-json", "bad.json is not valid JSON"),
            (
                r#"{"format":"rl-lab-network","version":1}"#,
                "q-table-not-q-table",
                "rl-lab-network",
            ),
            (
                other.as_str(),
                "q-table-size",
                "bad.json is a 4 × 12 table, but the layout is 3 × 4.",
            ),
            (&wall.to_json(), "q-table-cell-blocked", "bad.json, row 2, column 2"),
        ] {
            for how in [QLoad::Compare, QLoad::Continue] {
                lab.apply(
                    LearnMsg::LoadQTable {
                        name: "bad.json".into(),
                        text: text.to_string(),
                        how,
                    },
                    0.0,
                );
                let n = lab.notice.clone().unwrap();
                assert!(n.is_error());
                assert_eq!(n.text.id, id);
                let en = n.text.render(Lang::En);
                assert!(en.contains(words), "{en}");
                assert!(lab.loaded_q.is_none());
                assert_eq!(lab.sessions[0].agent.q_values(), before);
            }
        }
        // TD learns U: it compares, but does not continue from a Q table.
        let json = lab.q_table_json(0).unwrap();
        let td = lab.settings.with_learner(LearnerChoice::TdOptimal);
        lab.apply(LearnMsg::SetSettings(td), 0.0);
        // The learners had progress: TD takes over at the reset.
        lab.apply(LearnMsg::Reset, 0.0);
        lab.apply(
            LearnMsg::LoadQTable {
                name: "q.json".into(),
                text: json,
                how: QLoad::Continue,
            },
            0.0,
        );
        let n = lab.notice.clone().unwrap();
        assert_eq!(n.text.id, "learn-q-refused");
        assert!(n.text.render(Lang::De).contains("q.json"));
    }
}
