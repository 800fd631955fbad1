//! The Policy-search view's state ([`PolicySearchLab`]) and every change to
//! it ([`PolicySearchMsg`]): policy search for a robot, as the
//! robot-learning notes end it — start from a demonstrated motion and
//! improve it with each trial.
//!
//! - **The starting policy** θ_0 is a motor primitive fitted by
//!   [`super::primitive::teach_in`] to a demonstration: the built-in swing
//!   by default, or the student's own (**kinesthetic teach-in**: the student
//!   drags the cup, [`PolicySearchMsg::DragStart`] … [`PolicySearchMsg::DragEnd`];
//!   while dragging, the ball swings on its string under the dragged cup,
//!   and on release the recorded positions over time become θ_0). A new
//!   demonstration sets the rollout's length T to τ + 0.4 s; T and the time
//!   step τ_s are settings like the others.
//! - **The run file** ([`PolicySearchLab::run_file`], [`PolicySearchMsg::LoadRun`]):
//!   everything that defines the runs — the toy and the reward, the
//!   demonstration, K, the learners, their settings and the seed — in the
//!   command line's parameter file ([`super::run_file`]), so that
//!   `rl-lab ball-in-cup train --params FILE` replays them.
//! - **The learners** — PoWER and finite differences, and REINFORCE for
//!   contrast — run side by side on the same task from the same θ_0 and the
//!   same seed ([`PolicySearch`]), one rollout each in turn, so their curves
//!   (J per rollout, rollouts being the robot's currency) race fairly.
//!   Train advances them in animation frames within [`TRAIN_BUDGET_MS`]
//!   (optionally at a slower pace); One rollout and One update step them.
//! - **The animation** plays any rollout — the starting policy, a learner's
//!   best, its latest, or rollout k — at real time or slowed down, with the
//!   ball's trace; the reward formula r(t_c) = exp(−α(x_c − x_b)² −
//!   α(y_c − y_b)²) is shown with its numbers ([`formula_text`]).
//!
//! No clock is read here: the time comes in with each message (a pointer
//! event's own time stamp for the drag) and frame, so a native test replays
//! exactly what the page does.

use super::fields::{built_in_demonstration, refusal, PsField, Settings, SettingsError, MAX_BUDGET};
use super::maths::Vec2;
use super::physics::{self, CupParams, CupState};
use super::primitive::{Demonstration, PrimitiveError, MAX_DURATION};
use super::reward::Crossing;
use super::run_file;
use super::search::{PolicySearch, RolloutRecord, SearchMethod};
use super::setup::TaskSetup;
use super::task::{BallInCup, Trial, TrialTrace};
use crate::i18n::{Localize, Text};
use crate::lab::Lab;
use crate::notice::Notice;

/// Milliseconds of training per animation frame.
pub const TRAIN_BUDGET_MS: f64 = 10.0;
/// The animation speeds offered: slow motion and real time.
pub const SPEEDS: [f64; 5] = [0.1, 0.25, 0.5, 1.0, 2.0];
/// Training paces offered, in rollouts per second per learner; 0 = as fast
/// as the frame budget allows.
pub const PACES: [f64; 4] = [0.0, 100.0, 30.0, 10.0];
/// How long the end of a rollout stays on screen before the animation loops
/// (it loops only while training).
pub const HOLD_MS: f64 = 1_000.0;
/// ω (rad/s) of the critically damped follower that moves the cup to the
/// dragged position: the cup lags a drag by about 1/ω = 17 ms.
pub const FOLLOW_OMEGA: f64 = 60.0;
/// A drag that moves the cup less than this (m) is a click, not a demonstration.
pub const MIN_DRAG_TRAVEL: f64 = 0.01;
/// A demonstration samples the drag at most this often (s of demonstration time).
const MIN_SAMPLE_GAP: f64 = 1e-4;

/// Which rollout the animation plays.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Shown {
    /// θ_0, the starting policy (the demonstration's primitive).
    Start,
    /// The learner's best rollout so far.
    Best(SearchMethod),
    /// The learner's latest rollout.
    Latest(SearchMethod),
    /// The learner's rollout with this index (0-based).
    Rollout(SearchMethod, usize),
}

impl Shown {
    pub fn method(self) -> Option<SearchMethod> {
        match self {
            Shown::Start => None,
            Shown::Best(m) | Shown::Latest(m) | Shown::Rollout(m, _) => Some(m),
        }
    }
    /// The machine-readable kind (`data-source`).
    pub fn kind(self) -> &'static str {
        match self {
            Shown::Start => "start",
            Shown::Best(_) => "best",
            Shown::Latest(_) => "latest",
            Shown::Rollout(..) => "rollout",
        }
    }
}

/// A learner's catalogue name.
pub fn method_label(m: SearchMethod) -> &'static str {
    match m {
        SearchMethod::Power => "ps-method-power",
        SearchMethod::FiniteDifference => "ps-method-fd",
        SearchMethod::Reinforce => "ps-method-reinforce",
    }
}

/// Where a run is.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum RunStatus {
    Training,
    /// Stopped before the budget (Train continues it).
    Stopped,
    /// The budget is used up.
    Done,
}

impl RunStatus {
    pub fn id(self) -> &'static str {
        match self {
            RunStatus::Training => "training",
            RunStatus::Stopped => "stopped",
            RunStatus::Done => "done",
        }
    }
}

/// One learner's run and its timing.
#[derive(Debug, Clone)]
pub struct LearnerRun {
    pub search: PolicySearch,
    pub status: RunStatus,
    pub budget: usize,
    /// Milliseconds spent in this learner's rollouts and updates.
    pub compute_ms: f64,
    /// `compute_ms` when the first catch happened.
    pub catch_compute_ms: Option<f64>,
    /// Wall-clock milliseconds of training (all learners together, pages
    /// rendered in between) from Train to the first catch.
    pub catch_wall_ms: Option<f64>,
}

impl LearnerRun {
    pub fn method(&self) -> SearchMethod {
        self.search.method()
    }
    pub fn rollouts(&self) -> usize {
        self.search.rollouts().len()
    }
    pub fn best_return(&self) -> Option<f64> {
        self.search.best().map(|b| b.trial.reward)
    }
}

/// What a set of runs was started with: runs of a different setup are stale.
#[derive(Debug, Clone, PartialEq)]
pub struct RunSetup {
    pub settings: Settings,
    pub demonstration: Demonstration,
    pub methods: Vec<SearchMethod>,
}

impl RunSetup {
    /// The setup up to the budget (a larger budget continues a run).
    fn same_run(&self, other: &RunSetup) -> bool {
        let mut a = self.settings;
        a.budget = other.settings.budget;
        a == other.settings && self.demonstration == other.demonstration && self.methods == other.methods
    }
}

/// The rollout the animation plays, simulated.
#[derive(Debug, Clone, PartialEq)]
pub struct ShownRollout {
    pub shown: Shown,
    /// The learner's rollout index, or None for the starting policy (also
    /// when the learner has no such rollout yet: then θ_0 is played).
    pub rollout: Option<usize>,
    pub theta: Vec<f64>,
    pub trace: TrialTrace,
    /// The toy it ran on.
    pub params: CupParams,
}

impl ShownRollout {
    pub fn trial(&self) -> &Trial {
        &self.trace.trial
    }
    /// T (s), the rollout's length.
    pub fn duration(&self) -> f64 {
        self.trace.times.last().copied().unwrap_or(0.0)
    }
    /// The sample at time t (the last one at or before t).
    pub fn index_at(&self, t: f64) -> usize {
        let n = self.trace.times.len();
        if n == 0 || !t.is_finite() || t <= 0.0 {
            return 0;
        }
        let k = (t / self.trace.sample_interval + 1e-9).floor();
        (k as usize).min(n - 1)
    }
}

/// The animation: a rollout, a time in it, play / pause and a speed.
#[derive(Debug, Clone, PartialEq)]
pub struct Animation {
    pub shown: ShownRollout,
    /// Seconds into the rollout.
    pub time: f64,
    pub playing: bool,
    pub speed: f64,
    /// Milliseconds the end has been shown (while looping).
    held_ms: f64,
}

/// The student's drag in progress.
#[derive(Debug, Clone, PartialEq)]
pub struct Drag {
    /// Where the pointer went down (m).
    pointer_start: Vec2,
    /// Its time stamp (ms).
    time_start_ms: f64,
    /// The speed the student demonstrates at (the animation's speed):
    /// demonstration time = page time × speed.
    speed: f64,
    /// Demonstration times (s) and cup positions (m) so far.
    pub times: Vec<f64>,
    pub positions: Vec<Vec2>,
    /// The live simulation: the cup follows the drag, the ball swings.
    pub state: CupState,
    /// The ball's path so far (every 10 ms).
    pub trail: Vec<Vec2>,
}

impl Drag {
    /// The cup's target at demonstration time t: the drag interpolated, held after the last sample.
    fn target(&self, t: f64) -> (Vec2, Vec2) {
        let n = self.times.len();
        if n < 2 || t >= self.times[n - 1] {
            return (self.positions[n - 1], Vec2::ZERO);
        }
        let j = self.times.partition_point(|&s| s <= t).max(1);
        let (t0, t1) = (self.times[j - 1], self.times[j]);
        let (p0, p1) = (self.positions[j - 1], self.positions[j]);
        let v = (p1 - p0).scale(1.0 / (t1 - t0));
        (p0 + v.scale(t - t0), v)
    }

    /// Demonstration time of a page time stamp.
    fn demo_time(&self, time_ms: f64) -> f64 {
        ((time_ms - self.time_start_ms) / 1000.0 * self.speed).max(0.0)
    }

    /// The farthest the cup was dragged from its start (m).
    pub fn travel(&self) -> f64 {
        let p0 = self.positions[0];
        self.positions.iter().map(|p| (*p - p0).norm()).fold(0.0, f64::max)
    }
}

/// Everything the page can ask for.
#[derive(Debug, Clone, PartialEq)]
pub enum PolicySearchMsg {
    /// Train every enabled learner to the budget, in frames (continues stopped runs).
    Train,
    Stop,
    /// One rollout of each learner.
    StepRollout,
    /// Each learner's rollouts up to its next update.
    StepUpdate,
    /// Forget the runs (the settings stay).
    Reset,
    /// Include a learner in the next runs.
    SetLearner(SearchMethod, bool),
    SetSeed(u64),
    SetField(PsField, f64),
    /// A typed value that could not be read: show why (the widget's words), change nothing.
    BadInput(Text),
    /// Every setting back to its default (the demonstration stays).
    DefaultSettings,
    SetPace(f64),
    Show(Shown),
    SetSpeed(f64),
    TogglePlay,
    /// Play the shown rollout from t = 0.
    Restart,
    /// Move the animation to t (s), paused.
    Seek(f64),
    /// Move the animation to t_c, paused.
    SeekCrossing,
    /// Which learner's last update is drawn.
    SetUpdateLearner(SearchMethod),
    /// The pointer went down on the stage at `at` (m) at the event's time stamp.
    DragStart {
        at: Vec2,
        time_ms: f64,
    },
    DragMove {
        at: Vec2,
        time_ms: f64,
    },
    /// The pointer went up: fit the demonstration.
    DragEnd {
        time_ms: f64,
    },
    /// The pointer was taken away (pointercancel): forget the drag.
    DragCancel,
    /// The built-in demonstration as the starting policy again.
    UseBuiltIn,
    /// A run file was read (its name and text): load it, or say why not and change nothing.
    LoadRun {
        name: String,
        text: String,
    },
    /// A file could not be read or written (its name and the browser's reason).
    FileError {
        name: String,
        reason: String,
    },
}

/// The view's state.
#[derive(Debug, Clone)]
pub struct PolicySearchLab {
    pub settings: Settings,
    /// The starting policy's demonstration.
    pub demonstration: Demonstration,
    /// Whether it is the student's (else the built-in one).
    pub taught: bool,
    /// The current task (from the settings and the demonstration).
    pub task: BallInCup,
    /// J(θ_0) of the current task.
    pub start_return: f64,
    /// The learners the next runs include, in the order PoWER, finite differences, REINFORCE.
    pub methods: Vec<SearchMethod>,
    pub runs: Vec<LearnerRun>,
    /// What the runs were started with.
    pub run_setup: Option<RunSetup>,
    pub pace: f64,
    pace_debt: f64,
    /// Wall-clock training time of the current runs (ms).
    pub wall_ms: f64,
    last_tick: Option<f64>,
    last_frame_ms: Option<f64>,
    pub animation: Animation,
    pub drag: Option<Drag>,
    pub update_learner: SearchMethod,
    pub notice: Option<Notice>,
    /// Bumped on every change that needs the page redrawn.
    pub version: u64,
    /// Bumped when a learning curve or a run changes.
    pub curve_version: u64,
    /// Bumped when the starting policy (or the task) changes.
    pub task_version: u64,
}

impl Default for PolicySearchLab {
    fn default() -> Self {
        PolicySearchLab::new()
    }
}

impl PolicySearchLab {
    /// The default view: the built-in demonstration, PoWER and finite differences, seed 0.
    pub fn new() -> PolicySearchLab {
        let demonstration = built_in_demonstration();
        let settings = Settings::default().with_duration_for(&demonstration);
        // The defaults make the core's standard task (checked by the tests).
        let task = settings
            .build_task(&demonstration)
            .unwrap_or_else(|_| BallInCup::standard());
        let shown = simulate_start(&task);
        PolicySearchLab {
            settings,
            demonstration,
            taught: false,
            start_return: shown.trial().reward,
            task,
            methods: vec![SearchMethod::Power, SearchMethod::FiniteDifference],
            runs: Vec::new(),
            run_setup: None,
            pace: PACES[0],
            pace_debt: 0.0,
            wall_ms: 0.0,
            last_tick: None,
            last_frame_ms: None,
            animation: Animation {
                shown,
                time: 0.0,
                playing: false,
                speed: 1.0,
                held_ms: 0.0,
            },
            drag: None,
            update_learner: SearchMethod::Power,
            notice: None,
            version: 0,
            curve_version: 0,
            task_version: 0,
        }
    }

    pub fn training(&self) -> bool {
        self.runs.iter().any(|r| r.status == RunStatus::Training)
    }

    pub fn run(&self, m: SearchMethod) -> Option<&LearnerRun> {
        self.runs.iter().find(|r| r.method() == m)
    }

    /// The setup the next runs would have.
    pub fn setup(&self) -> RunSetup {
        RunSetup {
            settings: self.settings,
            demonstration: self.demonstration.clone(),
            methods: self.methods.clone(),
        }
    }

    /// The runs were made with other settings, another start or other learners.
    pub fn runs_stale(&self) -> bool {
        self.run_setup.as_ref().is_some_and(|s| !s.same_run(&self.setup()))
    }

    fn error(&mut self, text: Text) {
        self.notice = Some(Notice::error(text));
    }
    fn info(&mut self, text: Text) {
        self.notice = Some(Notice::info(text));
    }

    fn handle(&mut self, msg: PolicySearchMsg, now_ms: f64) {
        self.version += 1;
        match msg {
            PolicySearchMsg::Train => self.train(now_ms),
            PolicySearchMsg::Stop => self.stop(),
            PolicySearchMsg::StepRollout => self.step(false),
            PolicySearchMsg::StepUpdate => self.step(true),
            PolicySearchMsg::Reset => {
                self.clear_runs();
                self.notice = None;
                self.show(Shown::Start, false);
            }
            PolicySearchMsg::SetLearner(m, on) => {
                let mut methods: Vec<SearchMethod> = SearchMethod::ALL
                    .into_iter()
                    .filter(|&x| if x == m { on } else { self.methods.contains(&x) })
                    .collect();
                if methods.is_empty() {
                    self.error(Text::new("ps-need-a-learner"));
                    methods = self.methods.clone();
                } else {
                    self.notice = None;
                }
                self.methods = methods;
                if self.training() {
                    self.stop();
                }
                self.curve_version += 1;
            }
            PolicySearchMsg::SetSeed(s) => {
                self.settings.seed = s;
                self.settings_changed();
            }
            PolicySearchMsg::SetField(field, v) => self.set_field(field, v),
            PolicySearchMsg::BadInput(text) => self.error(text),
            PolicySearchMsg::DefaultSettings => {
                let candidate = Settings::default().with_duration_for(&self.demonstration);
                match candidate.build_task(&self.demonstration) {
                    Ok(task) => {
                        self.settings = candidate;
                        self.set_task(task);
                        self.notice = None;
                    }
                    Err(e) => self.error(Text::new("ps-defaults-failed").arg("reason", e.text())),
                }
            }
            PolicySearchMsg::SetPace(p) => {
                if p.is_finite() && p >= 0.0 {
                    self.pace = p;
                    self.pace_debt = 0.0;
                }
            }
            PolicySearchMsg::Show(s) => self.show(s, true),
            PolicySearchMsg::SetSpeed(s) => {
                if s.is_finite() && s > 0.0 {
                    self.animation.speed = s;
                }
            }
            PolicySearchMsg::TogglePlay => {
                let a = &mut self.animation;
                if a.playing {
                    a.playing = false;
                } else {
                    if a.time >= a.shown.duration() {
                        a.time = 0.0;
                    }
                    a.playing = true;
                    a.held_ms = 0.0;
                }
            }
            PolicySearchMsg::Restart => {
                let s = self.animation.shown.shown;
                self.show(s, true);
            }
            PolicySearchMsg::Seek(t) => {
                if t.is_finite() {
                    let a = &mut self.animation;
                    a.time = t.clamp(0.0, a.shown.duration());
                    a.playing = false;
                }
            }
            PolicySearchMsg::SeekCrossing => {
                let a = &mut self.animation;
                if let Some(t) = a.shown.trial().crossing_time() {
                    a.time = t;
                    a.playing = false;
                }
            }
            PolicySearchMsg::SetUpdateLearner(m) => {
                self.update_learner = m;
                self.curve_version += 1;
            }
            PolicySearchMsg::DragStart { at, time_ms } => self.drag_start(at, time_ms),
            PolicySearchMsg::DragMove { at, time_ms } => self.drag_move(at, time_ms),
            PolicySearchMsg::DragEnd { time_ms } => self.drag_end(time_ms),
            PolicySearchMsg::DragCancel => {
                if self.drag.take().is_some() {
                    self.info(Text::new("ps-teach-cancelled"));
                }
            }
            PolicySearchMsg::UseBuiltIn => {
                self.drag = None;
                self.teach(built_in_demonstration(), false);
            }
            PolicySearchMsg::LoadRun { name, text } => self.load_run(name, &text),
            PolicySearchMsg::FileError { name, reason } => self.error(
                Text::new("ps-file-failed")
                    .arg("name", Text::verbatim(name))
                    .arg("reason", Text::verbatim(reason)),
            ),
        }
    }

    // ------------------------------------------------------------ the run file

    /// The rollouts per learner of the current runs, when they are runs of
    /// the current setup (else None: the file then says only the budget).
    pub fn rollouts_of_this_setup(&self) -> Option<usize> {
        if self.runs.is_empty() || self.runs_stale() {
            return None;
        }
        self.runs.iter().map(LearnerRun::rollouts).max().filter(|&n| n > 0)
    }

    /// The run file of the current setup (what "Download the run" writes).
    pub fn run_file(&self) -> TaskSetup {
        run_file::write(
            &self.settings,
            &self.demonstration,
            &self.methods,
            self.rollouts_of_this_setup(),
        )
    }

    /// The run file's name: `ball-in-cup-run-seed-S.json`.
    pub fn run_file_name(&self) -> String {
        format!("ball-in-cup-run-seed-{}.json", self.settings.seed)
    }

    /// A run file as the view's setup (the runs are cleared; Train replays
    /// them), or the reason it was refused, the view kept.
    fn load_run(&mut self, name: String, text: &str) {
        let run = match run_file::read(text) {
            Ok(run) => run,
            Err(e) => {
                let text = Text::new("ps-load-failed")
                    .arg("name", Text::verbatim(name))
                    .arg("reason", e.text());
                return self.error(text);
            }
        };
        self.drag = None;
        if self.training() {
            self.stop();
        }
        let taught = run.demonstration != built_in_demonstration();
        self.settings = run.settings;
        self.demonstration = run.demonstration;
        self.taught = taught;
        self.methods = run.methods;
        self.clear_runs();
        self.set_task(run.task);
        self.show(Shown::Start, false);
        self.info(
            Text::new(if taught {
                "ps-loaded-taught"
            } else {
                "ps-loaded-builtin"
            })
            .arg("name", Text::verbatim(name))
            .arg("seed", self.settings.seed)
            .num("tau", self.demonstration.duration(), 2)
            .num("duration", self.settings.physics.duration, 2),
        );
    }

    // ------------------------------------------------------------ settings

    fn set_field(&mut self, field: PsField, v: f64) {
        let spec = field.spec();
        let kept = self.settings.get(field);
        if !spec.admits(v) {
            self.error(refusal(field, v, kept, None));
            return;
        }
        let candidate = self.settings.with(field, v);
        if field == PsField::Budget {
            // The budget changes no run: a larger one continues them.
            self.settings = candidate;
            self.notice = None;
            return;
        }
        // A new K may leave fewer perturbations than parameters: p follows n then.
        let mut candidate = candidate;
        let mut p_reset = false;
        if field == PsField::BasisCount {
            let n = candidate.dimension();
            let fd = &mut candidate.search.finite_difference;
            if fd.perturbations != 0 && fd.perturbations < n {
                fd.perturbations = 0;
                p_reset = true;
            }
        }
        match candidate.build_task(&self.demonstration) {
            Ok(task) => {
                self.settings = candidate;
                self.notice = None;
                if p_reset {
                    self.info(Text::new("ps-p-follows-n").arg("n", candidate.dimension()));
                }
                self.set_task(task);
            }
            Err(e) => self.error(refusal(field, v, kept, Some(&e))),
        }
    }

    /// After a change of seed or learners: training stops; the runs stay until Train.
    fn settings_changed(&mut self) {
        self.notice = None;
        if self.training() {
            self.stop();
        }
        self.curve_version += 1;
    }

    /// A new task (settings or start changed): training stops, the animation
    /// shows the new starting policy.
    fn set_task(&mut self, task: BallInCup) {
        self.start_return = task.score(&task.initial_theta()).reward;
        self.task = task;
        self.task_version += 1;
        if self.training() {
            self.stop();
        }
        self.curve_version += 1;
        if self.animation.shown.shown == Shown::Start || self.runs.is_empty() {
            self.show(Shown::Start, false);
        }
    }

    // ------------------------------------------------------------ training

    fn clear_runs(&mut self) {
        self.runs.clear();
        self.run_setup = None;
        self.wall_ms = 0.0;
        self.last_tick = None;
        self.curve_version += 1;
    }

    /// Fresh runs of every enabled learner from the current setup.
    fn start_runs(&mut self) {
        self.clear_runs();
        let budget = self.settings.budget.min(MAX_BUDGET);
        for &m in &self.methods {
            // The settings were checked against this task when they were set.
            match PolicySearch::new(self.task.clone(), m, self.settings.search, self.settings.seed) {
                Ok(search) => self.runs.push(LearnerRun {
                    search,
                    status: RunStatus::Stopped,
                    budget,
                    compute_ms: 0.0,
                    catch_compute_ms: None,
                    catch_wall_ms: None,
                }),
                Err(e) => {
                    self.error(Text::new("ps-search-failed").arg("reason", e.text()));
                    self.runs.clear();
                    return;
                }
            }
        }
        self.run_setup = Some(self.setup());
    }

    /// The runs to continue (same setup), else fresh ones; with the current budget.
    fn ensure_runs(&mut self) {
        if self.runs.is_empty() || self.runs_stale() {
            self.start_runs();
        }
        let budget = self.settings.budget.min(MAX_BUDGET);
        for r in &mut self.runs {
            r.budget = budget;
            r.status = if r.rollouts() >= budget {
                RunStatus::Done
            } else {
                RunStatus::Stopped
            };
        }
        if let Some(s) = &mut self.run_setup {
            s.settings.budget = budget;
        }
    }

    fn train(&mut self, now_ms: f64) {
        self.notice = None;
        let fresh = self.runs.is_empty() || self.runs_stale();
        self.ensure_runs();
        if fresh && self.animation.shown.shown != Shown::Start {
            // The rollout shown was one of the runs just replaced: the same
            // kind of rollout of the new runs (θ_0 until they have one).
            let (shown, playing) = (self.animation.shown.shown, self.animation.playing);
            self.show(shown, playing);
        }
        if self.runs.is_empty() {
            return;
        }
        let mut any = false;
        for r in &mut self.runs {
            if r.status == RunStatus::Stopped {
                r.status = RunStatus::Training;
                any = true;
            }
        }
        if !any {
            self.info(Text::new("ps-budget-used").arg("budget", self.settings.budget));
            return;
        }
        self.last_tick = Some(now_ms);
        self.pace_debt = 0.0;
        if fresh && self.animation.shown.shown == Shown::Start {
            if let Some(&m) = self.methods.first() {
                self.show(Shown::Latest(m), true);
            }
        }
        self.curve_version += 1;
    }

    fn stop(&mut self) {
        for r in &mut self.runs {
            if r.status == RunStatus::Training {
                r.status = RunStatus::Stopped;
            }
        }
        self.last_tick = None;
        self.curve_version += 1;
    }

    /// One rollout (or one update) of each learner, at once.
    fn step(&mut self, update: bool) {
        self.notice = None;
        if self.training() {
            self.stop();
        }
        self.ensure_runs();
        let mut any = false;
        for r in &mut self.runs {
            let left = r.budget.saturating_sub(r.rollouts());
            if left == 0 {
                r.status = RunStatus::Done;
                continue;
            }
            if update {
                r.search.step_update(left);
            } else {
                r.search.step_rollout();
            }
            r.status = if r.rollouts() >= r.budget {
                RunStatus::Done
            } else {
                RunStatus::Stopped
            };
            any = true;
        }
        if !any {
            self.info(Text::new("ps-budget-used").arg("budget", self.settings.budget));
        }
        self.curve_version += 1;
        let s = match self.animation.shown.shown {
            Shown::Start => self.methods.first().map_or(Shown::Start, |&m| Shown::Latest(m)),
            s => s,
        };
        self.show(s, true);
    }

    /// One frame of training: the learners take turns, one rollout each,
    /// until the frame's budget (or the pace) is used.
    fn train_frame(&mut self, now_ms: f64, dt_ms: f64, clock: &dyn Fn() -> f64) {
        let start = clock();
        let allowance = if self.pace > 0.0 {
            self.pace_debt += self.pace * dt_ms / 1000.0;
            let n = (self.pace_debt + 1e-9).floor().max(0.0);
            self.pace_debt -= n;
            n as usize
        } else {
            usize::MAX
        };
        let tick = self.last_tick.unwrap_or(now_ms);
        let mut turns = 0;
        while turns < allowance {
            let mut any = false;
            for r in self.runs.iter_mut().filter(|r| r.status == RunStatus::Training) {
                if r.rollouts() >= r.budget {
                    r.status = RunStatus::Done;
                    continue;
                }
                let t0 = clock();
                r.search.step_rollout();
                let t1 = clock();
                r.compute_ms += t1 - t0;
                if r.catch_compute_ms.is_none() && r.search.first_catch().is_some() {
                    r.catch_compute_ms = Some(r.compute_ms);
                    r.catch_wall_ms = Some(self.wall_ms + (t1 - tick));
                }
                if r.rollouts() >= r.budget {
                    r.status = RunStatus::Done;
                }
                any = true;
            }
            turns += 1;
            if !any || clock() - start >= TRAIN_BUDGET_MS {
                break;
            }
        }
        // A learner's rollout shown before it had any: show it now.
        let s = self.animation.shown.shown;
        if self.animation.shown.rollout.is_none()
            && s.method().and_then(|m| self.run(m)).is_some_and(|r| r.rollouts() > 0)
        {
            self.show(s, true);
        }
        let end = clock();
        self.wall_ms += end - tick;
        self.last_tick = Some(end);
        self.curve_version += 1;
        if !self.training() {
            self.last_tick = None;
            // The run is over: show its result.
            let s = match self.animation.shown.shown {
                Shown::Latest(m) => Shown::Best(m),
                s => s,
            };
            self.show(s, true);
        }
    }

    // ------------------------------------------------------------ animation

    /// The rollout `shown` names, simulated (θ_0 when it has none yet).
    pub fn resolve(&self, shown: Shown) -> ShownRollout {
        let pick = |m: SearchMethod| -> Option<(&LearnerRun, &RolloutRecord)> {
            let run = self.run(m)?;
            let record = match shown {
                Shown::Best(_) => run.search.best(),
                Shown::Latest(_) => run.search.rollouts().last(),
                Shown::Rollout(_, k) => run.search.rollouts().get(k),
                Shown::Start => None,
            }?;
            Some((run, record))
        };
        let found = shown.method().and_then(pick);
        let (task, theta, rollout) = match found {
            Some((run, record)) => (run.search.task(), record.theta.clone(), Some(record.index)),
            None => (&self.task, self.task.initial_theta(), None),
        };
        let trace = simulate_trace(task, &theta);
        ShownRollout {
            shown,
            rollout,
            theta,
            trace,
            params: *task.params(),
        }
    }

    fn show(&mut self, shown: Shown, play: bool) {
        self.animation.shown = self.resolve(shown);
        self.animation.time = 0.0;
        self.animation.playing = play;
        self.animation.held_ms = 0.0;
    }

    fn animate(&mut self, dt_ms: f64) -> bool {
        let training = self.training();
        let a = &mut self.animation;
        if !a.playing {
            return false;
        }
        let end = a.shown.duration();
        if a.time >= end {
            if training {
                a.held_ms += dt_ms;
                if a.held_ms >= HOLD_MS {
                    // Loop, with the newest rollout of the kind shown.
                    let s = a.shown.shown;
                    self.show(s, true);
                }
            } else {
                a.playing = false;
            }
            return true;
        }
        a.time = (a.time + dt_ms / 1000.0 * a.speed).min(end);
        true
    }

    /// What the stage shows now: the live drag, or the animation at its time.
    pub fn stage(&self) -> StageFrame {
        if let Some(d) = &self.drag {
            let p = &self.task.params();
            return StageFrame {
                time: d.state.time,
                hand: d.state.hand,
                ball: d.state.ball,
                taut: d.state.taut,
                inside: ball_inside(p, d.state.hand, d.state.ball),
                crossing: None,
                index: d.trail.len(),
            };
        }
        let a = &self.animation;
        let s = &a.shown;
        let k = s.index_at(a.time);
        let (hand, ball) = match (s.trace.hand.get(k), s.trace.ball.get(k)) {
            (Some(&h), Some(&b)) => (h, b),
            _ => (Vec2::ZERO, Vec2::ZERO),
        };
        let crossing = s.trial().crossing.filter(|c| a.time + 1e-9 >= c.time);
        StageFrame {
            time: s.trace.times.get(k).copied().unwrap_or(0.0),
            hand,
            ball,
            taut: s.trace.taut.get(k).copied().unwrap_or(true),
            inside: ball_inside(&s.params, hand, ball),
            crossing,
            index: k,
        }
    }

    // ------------------------------------------------------------ teach-in

    fn drag_start(&mut self, at: Vec2, time_ms: f64) {
        if !at.is_finite() || !time_ms.is_finite() {
            return;
        }
        if self.training() {
            self.stop();
        }
        let start = self.task.initial_primitive().shape.start;
        let p = self.task.params();
        self.drag = Some(Drag {
            pointer_start: at,
            time_start_ms: time_ms,
            speed: self.animation.speed,
            times: vec![0.0],
            positions: vec![start],
            state: p.hanging_start(start),
            trail: vec![p.hanging_start(start).ball],
        });
        self.animation.playing = false;
        self.notice = None;
    }

    fn drag_move(&mut self, at: Vec2, time_ms: f64) {
        let Some(d) = &mut self.drag else { return };
        if !at.is_finite() || !time_ms.is_finite() {
            return;
        }
        let t = d.demo_time(time_ms);
        let pos = d.positions[0] + (at - d.pointer_start);
        let last = d.times.len() - 1;
        if t - d.times[last] < MIN_SAMPLE_GAP {
            // The same instant (or an event out of order): the newer position.
            if last > 0 {
                d.positions[last] = pos;
            }
        } else {
            d.times.push(t);
            d.positions.push(pos);
        }
        if t >= MAX_DURATION {
            self.drag_end(time_ms);
        }
    }

    /// Advances the live simulation of a drag to page time `now_ms`.
    fn drag_frame(&mut self, now_ms: f64) -> bool {
        let params = *self.task.params();
        let Some(d) = &mut self.drag else { return false };
        let until = d.demo_time(now_ms).min(MAX_DURATION);
        let dt = params.time_step;
        let mut steps = 0;
        // At most 200 ms of simulation per frame (a frame late after a pause).
        while d.state.time + dt <= until + 1e-12 && steps < 200 {
            let (target, velocity) = d.target(d.state.time + dt);
            let (h, v) = (d.state.hand, d.state.hand_velocity);
            let w = FOLLOW_OMEGA;
            let a = (target - h).scale(w * w) + (velocity - v).scale(2.0 * w);
            physics::step(&params, &mut d.state, a);
            steps += 1;
            if (d.state.time / 0.01).round() as usize > d.trail.len() - 1 {
                d.trail.push(d.state.ball);
            }
        }
        steps > 0
    }

    fn drag_end(&mut self, time_ms: f64) {
        let Some(mut d) = self.drag.take() else { return };
        let t = d.demo_time(time_ms).min(MAX_DURATION);
        let last = d.times.len() - 1;
        if t - d.times[last] >= MIN_SAMPLE_GAP {
            d.times.push(t);
            d.positions.push(d.positions[last]);
        }
        if d.travel() < MIN_DRAG_TRAVEL {
            self.info(Text::new("ps-teach-click"));
            return;
        }
        let demo = Demonstration::new(d.times, d.positions);
        self.teach(demo, true);
    }

    /// `demo` as the starting policy (fitted with the current K; T becomes τ + 0.4 s).
    fn teach(&mut self, demo: Demonstration, taught: bool) {
        let candidate = self.settings.with_duration_for(&demo);
        match candidate.build_task(&demo) {
            Ok(task) => {
                let tau = demo.duration();
                let samples = demo.times.len();
                self.settings = candidate;
                self.demonstration = demo;
                self.taught = taught;
                self.clear_runs();
                self.set_task(task);
                self.show(Shown::Start, true);
                if taught {
                    self.info(
                        Text::new("ps-taught")
                            .num("tau", tau, 2)
                            .arg("samples", samples)
                            .arg("k", self.settings.basis_count),
                    );
                } else {
                    self.notice = None;
                }
            }
            Err(SettingsError::Primitive(PrimitiveError::DemonstrationLength(tau))) => self.error(
                Text::new(if tau < 1.0 {
                    "ps-teach-too-short"
                } else {
                    "ps-teach-too-long"
                })
                .num("tau", tau, 2),
            ),
            Err(SettingsError::Primitive(PrimitiveError::TooFewSamples(_))) => {
                self.error(Text::new("ps-teach-too-short").num("tau", demo.duration().max(0.0), 2))
            }
            Err(e) => self.error(Text::new("ps-teach-failed").arg("reason", e.text())),
        }
    }

    // ------------------------------------------------------------ reading

    /// The task the shown rollout ran on (a stale run's own).
    pub fn shown_task(&self) -> &BallInCup {
        match (self.animation.shown.rollout, self.animation.shown.shown.method()) {
            (Some(_), Some(m)) => self.run(m).map_or(&self.task, |r| r.search.task()),
            _ => &self.task,
        }
    }

    /// The stage's viewport for a canvas of `width` × `height` CSS pixels:
    /// the current task's string length and start, so that a drag maps as
    /// it is drawn.
    pub fn viewport(&self, width: f64, height: f64) -> Viewport {
        Viewport::fit(
            width,
            height,
            self.task.params().string_length,
            self.task.initial_primitive().shape.start,
        )
    }

    /// The animation's one-line description, with its numbers (the canvas's aria-label).
    pub fn stage_label(&self) -> Text {
        let f = self.stage();
        let position = |id: &'static str, v: Vec2| Text::new(id).num("x", v.x, 3).num("y", v.y, 3);
        if let Some(d) = &self.drag {
            return Text::new("ps-stage-drag")
                .num("t", d.state.time, 2)
                .arg("cup", position("ps-point", f.hand))
                .arg("ball", position("ps-point", f.ball))
                .arg(
                    "string",
                    Text::new(if f.taut { "ps-string-taut" } else { "ps-string-slack" }),
                );
        }
        let a = &self.animation;
        let what = self.shown_name(&a.shown);
        let state = if f.inside {
            "ps-ball-inside"
        } else if f.crossing.is_some() {
            "ps-ball-missed"
        } else {
            "ps-ball-flying"
        };
        let outcome = match a.shown.trial().crossing {
            Some(c) if c.caught => Text::new("ps-outcome-caught").num("tc", c.time, 3),
            Some(c) => {
                Text::new("ps-outcome-missed")
                    .num("tc", c.time, 3)
                    .num("cm", (c.ball.x - c.cup.x).abs() * 100.0, 1)
            }
            None => Text::new("ps-outcome-none"),
        };
        Text::new("ps-stage")
            .arg("what", what)
            .num("t", f.time, 2)
            .num("duration", a.shown.duration(), 2)
            .arg("cup", position("ps-point", f.hand))
            .arg("ball", position("ps-point", f.ball))
            .arg(
                "string",
                Text::new(if f.taut { "ps-string-taut" } else { "ps-string-slack" }),
            )
            .arg("state", Text::new(state))
            .arg("outcome", outcome)
    }

    /// "PoWER's best rollout (rollout 12, J = 0.97)" and the like.
    pub fn shown_name(&self, s: &ShownRollout) -> Text {
        let reward = s.trial().reward;
        match (s.shown, s.rollout) {
            (Shown::Start, _) => Text::new(if self.taught {
                "ps-shown-taught"
            } else {
                "ps-shown-builtin"
            })
            .num("j", reward, 3),
            (shown, None) => Text::new("ps-shown-none")
                .arg(
                    "method",
                    Text::new(method_label(shown.method().unwrap_or(SearchMethod::Power))),
                )
                .num("j", reward, 3),
            (shown, Some(k)) => Text::new(match shown {
                Shown::Best(_) => "ps-shown-best",
                Shown::Latest(_) => "ps-shown-latest",
                _ => "ps-shown-rollout",
            })
            .arg(
                "method",
                Text::new(method_label(shown.method().unwrap_or(SearchMethod::Power))),
            )
            .arg("k", k)
            .num("j", reward, 3),
        }
    }

    /// The line under the Train button.
    pub fn status(&self) -> Text {
        let seed = self.settings.seed;
        if self.runs.is_empty() {
            return Text::new("ps-status-idle").arg("seed", seed);
        }
        let n = self.runs.iter().map(LearnerRun::rollouts).max().unwrap_or(0);
        let budget = self.runs[0].budget;
        let id = if self.training() {
            "ps-status-training"
        } else if self.runs.iter().all(|r| r.status == RunStatus::Done) {
            "ps-status-done"
        } else {
            "ps-status-stopped"
        };
        Text::new(id)
            .arg("n", n)
            .arg("budget", budget)
            .arg("seed", self.run_setup.as_ref().map_or(seed, |s| s.settings.seed))
    }

    /// One learner's line: rollouts, updates, best J, first catch.
    pub fn run_line(&self, r: &LearnerRun) -> Text {
        let best = r.best_return().unwrap_or(0.0);
        let catch = match r.search.first_catch() {
            Some(k) => Text::new("ps-run-catch").arg("k", k),
            None => Text::new("ps-run-no-catch"),
        };
        Text::new("ps-run-line")
            .arg("n", r.rollouts())
            .arg("budget", r.budget)
            .arg("updates", r.search.updates())
            .num("best", best, 3)
            .arg("catch", catch)
    }

    /// The learning curves' description (the chart's aria-label).
    pub fn curves_label(&self) -> Text {
        if self.runs.is_empty() {
            return Text::new("ps-curves-empty");
        }
        let mut text = Text::new("ps-curves");
        let parts: Vec<Text> = self.runs.iter().map(|r| self.run_line(r)).collect();
        for (name, part) in ["a", "b", "c"].into_iter().zip(parts.iter().cloned()) {
            text = text.arg(name, part);
        }
        // The same arguments in every case: empty for a missing run.
        for name in ["a", "b", "c"].into_iter().skip(parts.len()) {
            text = text.arg(name, "");
        }
        text.arg("count", parts.len())
    }

    /// The rollouts of `m`'s last update, simulated every 10 ms, for drawing them together.
    pub fn update_rollouts(&self, m: SearchMethod) -> Vec<UpdateRollout> {
        let Some(run) = self.run(m) else { return Vec::new() };
        let task = run.search.task();
        run.search
            .last_update_rollouts()
            .into_iter()
            .filter_map(|r| {
                let trace = task.simulate(&r.theta, 10).ok()?;
                Some(UpdateRollout {
                    index: r.index,
                    ball: trace.ball,
                    hand: trace.hand,
                    trial: trace.trial,
                })
            })
            .collect()
    }

    /// The update picture's description.
    pub fn update_label(&self, m: SearchMethod) -> Text {
        let name = Text::new(method_label(m));
        let Some(run) = self.run(m).filter(|r| r.search.updates() > 0) else {
            return Text::new("ps-update-none").arg("method", name);
        };
        let rollouts = run.search.last_update_rollouts();
        let caught = rollouts.iter().filter(|r| r.trial.caught).count();
        let lo = rollouts.iter().map(|r| r.trial.reward).fold(f64::INFINITY, f64::min);
        let hi = rollouts.iter().map(|r| r.trial.reward).fold(0.0, f64::max);
        Text::new(match m {
            SearchMethod::Power => "ps-update-power",
            SearchMethod::FiniteDifference => "ps-update-fd",
            SearchMethod::Reinforce => "ps-update-reinforce",
        })
        .arg("method", name)
        .arg("update", run.search.updates())
        .arg("count", rollouts.len())
        .arg("caught", caught)
        .num("lo", if lo.is_finite() { lo } else { 0.0 }, 3)
        .num("hi", hi, 3)
    }

    /// The starting policy's line.
    pub fn start_line(&self) -> Text {
        let d = &self.demonstration;
        Text::new(if self.taught {
            "ps-start-taught"
        } else {
            "ps-start-builtin"
        })
        .num("tau", d.duration(), 2)
        .arg("samples", d.times.len())
        .arg("k", self.settings.basis_count)
        .num("duration", self.task.params().duration, 2)
        .num("j", self.start_return, 3)
    }

    /// The reward formula of the shown rollout, with its numbers.
    pub fn formula(&self) -> Text {
        let trial = self.animation.shown.trial();
        match trial.crossing {
            Some(c) => formula_text(&c),
            None => Text::new("ps-formula-none"),
        }
    }

    /// What the formula's numbers mean for the catch.
    pub fn formula_note(&self) -> Text {
        let s = &self.animation.shown;
        let r_in = s.params.cup_inner_radius * 100.0;
        match s.trial().crossing {
            Some(c) => Text::new(if c.caught {
                "ps-formula-caught"
            } else {
                "ps-formula-missed"
            })
            .num("cm", (c.ball.x - c.cup.x).abs() * 100.0, 1)
            .num("rin", r_in, 1),
            None => Text::new("ps-formula-never").num("rin", r_in, 1),
        }
    }
}

/// A rollout of an update, for drawing.
#[derive(Debug, Clone, PartialEq)]
pub struct UpdateRollout {
    pub index: usize,
    pub ball: Vec<Vec2>,
    pub hand: Vec<Vec2>,
    pub trial: Trial,
}

/// What the stage shows at one instant.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StageFrame {
    /// s.
    pub time: f64,
    /// The cup's bottom (m).
    pub hand: Vec2,
    pub ball: Vec2,
    pub taut: bool,
    /// The ball is in the cup: between the walls, below the rim.
    pub inside: bool,
    /// The crossing, once the animation has reached t_c.
    pub crossing: Option<Crossing>,
    /// The sample index (the trace drawn up to it).
    pub index: usize,
}

/// The ball is in the cup: |x_b − x_h| < r_in and 0 < y_b − y_h < H.
pub fn ball_inside(p: &CupParams, hand: Vec2, ball: Vec2) -> bool {
    let rel = ball - hand;
    rel.x.abs() < p.cup_inner_radius && rel.y > 0.0 && rel.y < p.cup_depth
}

/// The whole rollout of θ at every simulation step (2001 samples for 2 s).
fn simulate_trace(task: &BallInCup, theta: &[f64]) -> TrialTrace {
    match task.simulate(theta, 1) {
        Ok(t) => t,
        // A θ the learners made that fails the checks: the hand stays, as a
        // robot's safety stop would (the learners scored it 0).
        Err(_) => task
            .simulate(&task.initial_theta(), 1)
            .expect("the starting policy was checked when the task was built"),
    }
}

fn simulate_start(task: &BallInCup) -> ShownRollout {
    let theta = task.initial_theta();
    ShownRollout {
        shown: Shown::Start,
        rollout: None,
        trace: simulate_trace(task, &theta),
        theta,
        params: *task.params(),
    }
}

/// The reward formula with the numbers at t_c, in the catalogue's words:
/// `r(t_c = 1.484 s) = exp(−100·((−0.1998) − (−0.3727))² − 100·(0.4482 − 0.4481)²) = 0.0503`
/// in English — the same text as [`Crossing::formula`] — with the decimal
/// comma in Slovenian and German.
pub fn formula_text(c: &Crossing) -> Text {
    // Negative numbers in parentheses, with a real minus sign.
    let n = |v: f64| -> crate::i18n::Arg {
        if v < 0.0 {
            Text::new("ps-formula-negative").num("v", -v, 4).into()
        } else {
            crate::i18n::Arg::Num { value: v, decimals: 4 }
        }
    };
    Text::new("ps-formula")
        .num("t", c.time, 3)
        .short("alpha", c.alpha)
        .arg("xc", n(c.cup.x))
        .arg("xb", n(c.ball.x))
        .arg("yc", n(c.cup.y))
        .arg("yb", n(c.ball.y))
        .num("r", c.reward, 4)
}

/// How the stage maps metres to canvas pixels: square metres, the box of
/// the swing centred (x ± (L + 0.4) m around the start, y from L + 0.1 m
/// below it to L + 0.42 m above), y up.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Viewport {
    /// Pixels per metre.
    pub scale: f64,
    /// The pixel of the world's origin.
    pub origin_x: f64,
    pub origin_y: f64,
}

impl Viewport {
    /// The viewport of a `width` × `height` px canvas for a toy with string
    /// length `string_length` whose hand starts at `start`.
    pub fn fit(width: f64, height: f64, string_length: f64, start: Vec2) -> Viewport {
        let l = if string_length.is_finite() {
            string_length.clamp(0.05, 5.0)
        } else {
            0.4
        };
        Viewport::fit_box(
            width,
            height,
            Vec2::new(start.x - l - 0.4, start.y - l - 0.1),
            Vec2::new(start.x + l + 0.4, start.y + l + 0.42),
        )
    }

    /// The viewport that shows the box from `lo` to `hi` (m) as large as the
    /// canvas allows, centred (a box narrower than 1 cm counts as 1 cm).
    pub fn fit_box(width: f64, height: f64, lo: Vec2, hi: Vec2) -> Viewport {
        let ok = |v: f64, d: f64| if v.is_finite() { v } else { d };
        let (x0, x1) = (ok(lo.x, -1.0), ok(hi.x, 1.0));
        let (y0, y1) = (ok(lo.y, -1.0), ok(hi.y, 1.0));
        let (w, h) = (width.max(1.0), height.max(1.0));
        let scale = (w / (x1 - x0).abs().max(0.01))
            .min(h / (y1 - y0).abs().max(0.01))
            .max(1e-3);
        Viewport {
            scale,
            origin_x: w / 2.0 - scale * (x0 + x1) / 2.0,
            origin_y: h / 2.0 + scale * (y0 + y1) / 2.0,
        }
    }
    /// The pixel of a point (m).
    pub fn to_px(&self, p: Vec2) -> (f64, f64) {
        (self.origin_x + self.scale * p.x, self.origin_y - self.scale * p.y)
    }
    /// The point (m) of a pixel.
    pub fn to_world(&self, x: f64, y: f64) -> Vec2 {
        Vec2::new((x - self.origin_x) / self.scale, (self.origin_y - y) / self.scale)
    }
}

impl Lab for PolicySearchLab {
    type Msg = PolicySearchMsg;

    fn apply(&mut self, msg: PolicySearchMsg, now_ms: f64) {
        let was_busy = self.busy();
        self.handle(msg, now_ms);
        if !was_busy {
            // The frame loop starts again: real time counts from its first frame.
            self.last_frame_ms = None;
        }
    }

    /// Training, a drag, or an animation playing.
    fn busy(&self) -> bool {
        self.training() || self.drag.is_some() || self.animation.playing
    }

    fn frame(&mut self, now_ms: f64, clock: &dyn Fn() -> f64) -> bool {
        let dt = match self.last_frame_ms {
            Some(t) => (now_ms - t).clamp(0.0, 100.0),
            None => 0.0,
        };
        self.last_frame_ms = Some(now_ms);
        let mut changed = false;
        if self.drag.is_some() {
            changed |= self.drag_frame(now_ms);
        } else {
            changed |= self.animate(dt);
        }
        if self.training() {
            self.train_frame(now_ms, dt, clock);
            changed = true;
        }
        if changed {
            self.version += 1;
        }
        changed
    }
}

#[cfg(test)]
mod tests;
