//! The Demonstrations view's state ([`DemosLab`]): learning from
//! demonstrations on the Plan view's layout, the two ways the Dresden
//! lecture's "advanced topics" put it side by side —
//!
//! - **record** demonstrations by driving the agent with the arrow keys
//!   (under the layout's noise, or noise-free) or by clicking a path
//!   ([`Recorder`]); **generate** them from a policy — the optimal one, the
//!   lecturer's arrows from the Plan view, or the uniform random one, each
//!   optionally a noisy expert with ε ([`generate`]) — from chosen start
//!   cells; save, load, clear them; carry them in a share link
//!   ([`super::link`]);
//! - **behaviour cloning** ([`BehaviourClone`]): π_BC(s) = argmax_a N(s, a)
//!   where a demonstration passed, nothing elsewhere; "run the clone"
//!   animates it from the start cell until it reaches a terminal or a cell
//!   no demonstration passed, where it is lost;
//! - **inverse RL** ([`IrlRun`]: MaxEnt, or the projection method as the
//!   contrast), one iteration per Step or run to convergence in frames
//!   within [`FRAME_BUDGET_MS`]; then value iteration on the inferred R̂
//!   ([`plan`]) gives π̂, compared under the *true* reward with U* at the
//!   start cell ([`compare`]), and π̂ is run beside the clone.
//!
//! Like every lab ([`Lab`]), it never reads a clock or touches the browser:
//! the time comes in, the frame's budget is read through `clock`, and all
//! randomness is the seeded [`crate::rng::LabRng`] of the recorder, the
//! generator and the walks, so a native test replays what the page does.

use super::generate::{open_cell, Mover, DEFAULT_STEP_CAP};
use super::link;
use super::words::{self, cell as cell_text};
use super::{
    file, generate, BehaviourClone, CloneEnd, CloneRun, DemoCounts, Demonstrations, Execution, Expert, Generation,
    Recorder, Step,
};
use crate::gridworld::{Action, Gridworld};
use crate::i18n::Text;
use crate::irl::{compare, normalise, plan, true_reward, Comparison, FeatureSet, IrlConfig, IrlMethod, IrlRun, Plan};
use crate::lab::Lab;
use crate::notice::Notice;
use crate::rng::LabRng;
use crate::solve::{self, Greedy, Stopping, SweepMode};
use std::rc::Rc;

/// Milliseconds of inverse-RL iterations per animation frame during Run.
pub const FRAME_BUDGET_MS: f64 = 10.0;
/// Walk animation speeds, steps per second.
pub const MIN_SPEED: f64 = 1.0;
pub const MAX_SPEED: f64 = 30.0;
/// Up to this many open cells U^π̂ is solved exactly (as
/// [`compare`] does); above it iteratively to [`EVALUATION_TOLERANCE`], which
/// keeps a Step on a 30 × 30 grid within a few frames (the dense solve of
/// 800 states takes tens of milliseconds in the browser).
pub const MAX_EXACT_COMPARISON: usize = 400;
/// ε of the iterative evaluation of U^π̂.
pub const EVALUATION_TOLERANCE: f64 = 1e-10;
/// Largest step cap the view accepts (recording, generating, walking).
pub const MAX_STEP_CAP: usize = 10_000;
/// Most trajectories "Generate" makes from one start cell.
pub const MAX_EPISODES_PER_START: usize = 1000;

/// What a click on the demonstrations board does.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum InputMode {
    /// The arrow keys record; a click moves the start cell.
    Keys,
    /// A click starts a path at a cell, then extends it to a neighbour
    /// (noise-free); the arrow keys still record.
    Click,
}

/// Whose actions "Generate" demonstrates.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ExpertChoice {
    /// Value iteration's greedy policy of the layout.
    Optimal,
    /// The arrows set in the Plan view ("Policy evaluation: my arrows").
    Lecturer,
    /// π(a|s) = 1/4.
    Random,
}

impl ExpertChoice {
    pub const ALL: [ExpertChoice; 3] = [ExpertChoice::Optimal, ExpertChoice::Lecturer, ExpertChoice::Random];
    pub fn id(self) -> &'static str {
        match self {
            ExpertChoice::Optimal => "optimal",
            ExpertChoice::Lecturer => "lecturer",
            ExpertChoice::Random => "random",
        }
    }
    pub fn parse(id: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|e| e.id() == id)
    }
    /// Its name in the catalogue.
    pub fn label(self) -> &'static str {
        match self {
            ExpertChoice::Optimal => "demos-expert-optimal",
            ExpertChoice::Lecturer => "demos-expert-lecturer",
            ExpertChoice::Random => "demos-expert-random",
        }
    }
}

/// The settings of "Generate".
#[derive(Debug, Clone, PartialEq)]
pub struct GenerateSettings {
    pub expert: ExpertChoice,
    /// ε ∈ [0, 1]: a uniformly random action with probability ε.
    pub epsilon: f64,
    /// Start cells, `(row, col)`.
    pub starts: Vec<(usize, usize)>,
    pub episodes: usize,
    /// The seed of the next batch (it moves on by one after each).
    pub seed: u64,
}

/// What the frame loop is doing.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Activity {
    Idle,
    /// One inverse-RL iteration, timed, in the next frame.
    IrlStep,
    /// Inverse-RL iterations until the run stops, within the frame budget.
    IrlRun {
        started: f64,
    },
    /// The walks of the clone and of π̂, one step every 1/speed seconds.
    Animate {
        anchor: f64,
    },
}

/// A finished inverse-RL Run.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct IrlRunSummary {
    pub iterations: usize,
    /// Wall-clock milliseconds from Run to the end (frames included).
    pub ms: f64,
    /// Milliseconds spent in the iterations themselves.
    pub work_ms: f64,
}

/// The clone's walk and π̂'s from the same start, revealed step by step.
#[derive(Debug, Clone, PartialEq)]
pub struct Walks {
    pub start: (usize, usize),
    pub seed: u64,
    pub clone: CloneRun,
    /// π̂'s walk, when inverse RL has a plan.
    pub planned: Option<CloneRun>,
    /// Steps shown so far.
    pub shown: usize,
}

impl Walks {
    /// The longer walk's steps.
    pub fn len(&self) -> usize {
        self.clone
            .steps
            .len()
            .max(self.planned.as_ref().map_or(0, |p| p.steps.len()))
    }
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }
    pub fn finished(&self) -> bool {
        self.shown >= self.len()
    }
    /// The cells of `walk` shown so far (its start, then one per step).
    pub fn visible(&self, walk: &CloneRun) -> Vec<(usize, usize)> {
        let mut cells: Vec<(usize, usize)> = walk.steps.iter().map(Step::cell).collect();
        cells.push(walk.last);
        cells.truncate(self.shown + 1);
        cells
    }
}

/// Everything the Demonstrations view can ask for.
#[derive(Debug, Clone, PartialEq)]
pub enum DemosMsg {
    /// The Plan view's layout (with its parameters) changed, or the view mounted.
    Layout(Rc<Gridworld>),
    /// Drop the demonstrations that do not fit and move to the Plan view's layout.
    UseNewLayout,
    /// A share link opened in the running page (its URL fragment): its
    /// demonstrations come with the layout's next [`DemosMsg::Layout`].
    OpenLink(String),
    /// The Plan view's custom arrows ("Policy evaluation: my arrows"), when set.
    LecturerArrows(Option<Rc<Vec<Option<Action>>>>),
    /// An arrow key: one recorded move (a new demonstration starts at the start cell).
    Key(Action),
    /// A click on the demonstrations board (cell index).
    ClickCell(usize),
    /// Move the start cell (cell index).
    MoveStart(usize),
    /// The start cell typed as (row, col).
    SetStart((usize, usize)),
    SetInput(InputMode),
    SetExecution(Execution),
    /// Store the demonstration being recorded, ending where the agent is.
    EndPath,
    UndoMove,
    DiscardPath,
    RemoveLast,
    Clear,
    SetStepCap(usize),
    SetSeed(u64),
    SetExpert(ExpertChoice),
    SetEpsilon(f64),
    /// The start cells of "Generate" as typed: `ROW,COL; ROW,COL…`.
    SetStarts(String),
    /// Add the start cell to the start cells of "Generate".
    AddStart,
    /// Every open cell as a start cell of "Generate".
    AllStarts,
    SetEpisodes(usize),
    SetGenerateSeed(u64),
    Generate,
    /// A file was chosen or dropped.
    Load {
        name: String,
        text: String,
    },
    /// Make the share link.
    MakeLink,
    /// The link was put on the clipboard (`true`) or the browser refused.
    LinkCopied(bool),
    /// Run the clone (and π̂) from the start cell, animated.
    Walk,
    StopWalk,
    SetSpeed(f64),
    SetMethod(IrlMethod),
    SetFeatures(FeatureSet),
    IrlStep,
    IrlRun,
    IrlStop,
    IrlReset,
    /// A typed value that was refused: show why, change nothing.
    Invalid(Text),
}

/// The Demonstrations view's state.
#[derive(Debug, Clone)]
pub struct DemosLab {
    grid: Option<Rc<Gridworld>>,
    /// The Plan view's newer layout, when the demonstrations do not fit it.
    pending: Option<Rc<Gridworld>>,
    /// U* of the layout (the last sweep's values when value iteration did
    /// not converge: see `true_convergence`).
    true_utility: Rc<Vec<f64>>,
    /// How value iteration on the true reward ended, and its sweeps: a U*
    /// that did not converge is said to be none.
    true_convergence: (solve::Convergence, usize),
    /// π*'s tied actions (for the true reward's board).
    optimal: Rc<Greedy>,
    /// The layout's own reward per cell.
    true_reward: Rc<Vec<f64>>,
    recorder: Option<Recorder>,
    counts: Rc<DemoCounts>,
    clone: Option<BehaviourClone>,
    pub input: InputMode,
    pub execution: Execution,
    start: (usize, usize),
    pub step_cap: usize,
    /// The seed of the recorder's noise and (plus the walk number) of the walks.
    pub seed: u64,
    pub generate: GenerateSettings,
    lecturer: Option<Rc<Vec<Option<Action>>>>,
    pub irl_config: IrlConfig,
    irl: Option<IrlRun>,
    planned: Option<Plan>,
    comparison: Option<Comparison>,
    pub activity: Activity,
    pub walks: Option<Walks>,
    walk_count: u64,
    pub speed: f64,
    pub notice: Option<Notice>,
    /// The fragment of the last share link made.
    pub share_link: Option<String>,
    /// Whether the latest link reached the clipboard (`None`: not asked yet).
    pub link_copied: Option<bool>,
    /// Demonstrations from the page's link, waiting for its layout.
    link_demos: Option<Demonstrations>,
    /// Why the link's demonstrations did not fit its layout.
    link_error: Option<Text>,
    /// How long the last inverse-RL iteration took (ms, the frame's clock).
    pub iteration_ms: Option<f64>,
    /// How long the last plan and comparison for R̂ took (ms).
    pub plan_ms: Option<f64>,
    pub last_run: Option<IrlRunSummary>,
    /// Changes whenever the demonstrations do (for the view's caches).
    pub demos_version: u64,
}

impl Default for DemosLab {
    fn default() -> Self {
        Self::new()
    }
}

impl DemosLab {
    pub fn new() -> Self {
        DemosLab {
            grid: None,
            pending: None,
            true_utility: Rc::new(Vec::new()),
            true_convergence: (solve::Convergence::Converged, 0),
            optimal: Rc::new(Greedy {
                action: Vec::new(),
                ties: Vec::new(),
            }),
            true_reward: Rc::new(Vec::new()),
            recorder: None,
            counts: Rc::new(DemoCounts {
                rows: 0,
                cols: 0,
                action_counts: Vec::new(),
                visits: Vec::new(),
                ends: Vec::new(),
                edges: Vec::new(),
            }),
            clone: None,
            input: InputMode::Keys,
            execution: Execution::LayoutNoise,
            start: (0, 0),
            step_cap: DEFAULT_STEP_CAP,
            seed: 0,
            generate: GenerateSettings {
                expert: ExpertChoice::Optimal,
                epsilon: 0.0,
                starts: Vec::new(),
                episodes: 5,
                seed: 0,
            },
            lecturer: None,
            irl_config: IrlConfig::new(IrlMethod::MaxEnt),
            irl: None,
            planned: None,
            comparison: None,
            activity: Activity::Idle,
            walks: None,
            walk_count: 0,
            speed: 6.0,
            notice: None,
            share_link: None,
            link_copied: None,
            link_demos: None,
            link_error: None,
            iteration_ms: None,
            plan_ms: None,
            last_run: None,
            demos_version: 0,
        }
    }

    /// The state a page's URL fragment asks for: its `;demos=` extra is read
    /// now and checked against the layout when it arrives; a damaged one
    /// gives a message (the view opens without demonstrations).
    pub fn from_fragment(fragment: &str) -> Self {
        let mut lab = Self::new();
        lab.open_link(fragment);
        lab
    }

    // ------------------------------------------------------------ reading

    /// The layout the demonstrations are on.
    pub fn grid(&self) -> Option<&Rc<Gridworld>> {
        self.grid.as_ref()
    }
    /// The Plan view's newer layout, when the demonstrations do not fit it.
    pub fn pending_layout(&self) -> Option<&Rc<Gridworld>> {
        self.pending.as_ref()
    }
    /// The stored demonstrations.
    pub fn demonstrations(&self) -> &Demonstrations {
        static EMPTY: Demonstrations = Demonstrations {
            trajectories: Vec::new(),
        };
        self.recorder.as_ref().map_or(&EMPTY, |r| r.demonstrations())
    }
    /// The demonstration being recorded, and the agent's cell.
    pub fn recording(&self) -> Option<(&super::Trajectory, (usize, usize))> {
        let r = self.recorder.as_ref()?;
        Some((r.current()?, r.position()?))
    }
    /// Where the agent is drawn: its cell while recording, else the start.
    pub fn agent(&self) -> (usize, usize) {
        self.recording().map_or(self.start, |(_, at)| at)
    }
    pub fn start(&self) -> (usize, usize) {
        self.start
    }
    /// The counts the paths are drawn with.
    pub fn counts(&self) -> &Rc<DemoCounts> {
        &self.counts
    }
    /// Behaviour cloning of the stored demonstrations.
    pub fn clone_policy(&self) -> Option<&BehaviourClone> {
        self.clone.as_ref()
    }
    pub fn true_utility(&self) -> &Rc<Vec<f64>> {
        &self.true_utility
    }
    pub fn optimal(&self) -> &Rc<Greedy> {
        &self.optimal
    }
    /// The layout's own reward per cell.
    pub fn true_reward(&self) -> &Rc<Vec<f64>> {
        &self.true_reward
    }
    pub fn irl(&self) -> Option<&IrlRun> {
        self.irl.as_ref()
    }
    /// Value iteration's plan for the inferred reward (after a step or a run).
    pub fn planned(&self) -> Option<&Plan> {
        self.planned.as_ref()
    }
    /// U^π̂(start) under the true reward beside U*(start).
    pub fn comparison(&self) -> Option<&Comparison> {
        self.comparison.as_ref()
    }
    /// Whether the lecturer's arrows are available from the Plan view.
    pub fn has_lecturer_arrows(&self) -> bool {
        self.lecturer.is_some()
    }
    pub fn idle(&self) -> bool {
        self.activity == Activity::Idle
    }
    pub fn irl_running(&self) -> bool {
        matches!(self.activity, Activity::IrlRun { .. } | Activity::IrlStep)
    }
    pub fn walking(&self) -> bool {
        matches!(self.activity, Activity::Animate { .. })
    }
    /// The demonstration file's text.
    pub fn file_text(&self) -> String {
        file::to_json(self.demonstrations())
    }
    /// The start cells of "Generate" as the field shows them.
    pub fn starts_text(&self) -> String {
        starts_text(&self.generate.starts)
    }

    /// R̂ normalised to [0, 1] for display (`None` on walls), when inverse RL has run.
    pub fn reward_shown(&self) -> Option<Vec<Option<f64>>> {
        let (g, run) = (self.grid.as_ref()?, self.irl.as_ref()?);
        (run.iterations() > 0).then(|| normalise(g, &run.reward()))
    }

    /// The layout's reward normalised to [0, 1] (`None` on walls).
    pub fn true_reward_shown(&self) -> Vec<Option<f64>> {
        match &self.grid {
            Some(g) => normalise(g, &self.true_reward),
            None => Vec::new(),
        }
    }

    // ------------------------------------------------------------ words

    /// What the demonstrations are: "12 demonstrations, 57 steps; 14 of 38
    /// open cells demonstrated".
    pub fn summary(&self) -> Text {
        let (seen, open) = self.coverage();
        Text::new("demos-summary")
            .arg("count", self.demonstrations().len())
            .arg("steps", self.demonstrations().total_steps())
            .arg("seen", seen)
            .arg("open", open)
    }

    /// Open cells where some demonstration acted, and open cells.
    pub fn coverage(&self) -> (usize, usize) {
        let Some(g) = &self.grid else { return (0, 0) };
        let open: Vec<usize> = (0..g.cells().len()).filter(|&s| g.cells()[s].is_open()).collect();
        let seen = open
            .iter()
            .filter(|&&s| self.clone.as_ref().is_some_and(|c| c.seen(s)))
            .count();
        (seen, open.len())
    }

    /// The recording line: ready, or recording with the agent's place.
    pub fn record_status(&self) -> Text {
        match self.recording() {
            Some((t, at)) => Text::new("demos-rec-recording")
                .arg("n", self.demonstrations().len() + 1)
                .arg("steps", t.steps.len())
                .arg("cell", cell_text(at)),
            None => match self.input {
                InputMode::Keys => Text::new("demos-rec-ready-keys").arg("cell", cell_text(self.start)),
                InputMode::Click => Text::new("demos-rec-ready-click"),
            },
        }
    }

    /// How a walk stands (or ended): `planned` picks π̂'s.
    pub fn walk_status(&self, planned: bool) -> Option<Text> {
        let w = self.walks.as_ref()?;
        let run = if planned { w.planned.as_ref()? } else { &w.clone };
        let prefix = if planned {
            "demos-walk-planned"
        } else {
            "demos-walk-clone"
        };
        let shown = w.shown.min(run.steps.len());
        if shown < run.steps.len() {
            let at = w.visible(run).last().copied().unwrap_or(w.start);
            return Some(
                Text::new(id(prefix, "moving"))
                    .arg("steps", shown)
                    .arg("cell", cell_text(at)),
            );
        }
        let g = self.grid.as_ref()?;
        Some(match run.end {
            CloneEnd::Terminal { at } => Text::new(id(prefix, "terminal"))
                .arg("steps", run.steps.len())
                .arg("reward", words::signed(g.cell_reward(at.0, at.1)))
                .arg("cell", cell_text(at)),
            CloneEnd::Unseen { at, steps } => Text::new(id(prefix, "lost"))
                .arg("steps", steps)
                .arg("cell", cell_text(at)),
            CloneEnd::StepCap => Text::new(id(prefix, "cap")).arg("steps", run.steps.len()),
        })
    }

    /// The learning curve "Inside inverse RL" draws, one value per
    /// iteration: MaxEnt's mean log-likelihood of the demonstrated actions
    /// (the fit to the demonstrations; its objective ℓ(θ) is not one), the
    /// projection method's distance ‖f̃ − μ̄‖₂. Empty before inverse RL.
    pub fn chart_values(&self) -> Vec<f64> {
        self.irl.as_ref().map_or_else(Vec::new, |run| {
            run.history()
                .iter()
                .map(|i| match run.method() {
                    IrlMethod::MaxEnt => i.log_likelihood.unwrap_or(f64::NAN),
                    IrlMethod::Projection => i.objective,
                })
                .collect()
        })
    }

    /// The inverse-RL status line.
    pub fn irl_status(&self) -> Text {
        let method = method_label(self.irl_config.method);
        let Some(run) = &self.irl else {
            return Text::new("demos-irl-idle").arg("method", Text::new(method));
        };
        let Some(last) = run.history().last() else {
            return Text::new("demos-irl-idle").arg("method", Text::new(method));
        };
        let progress = match run.progress() {
            crate::irl::Progress::Running if self.irl_running() => "demos-irl-progress-running",
            crate::irl::Progress::Running => "demos-irl-progress-paused",
            crate::irl::Progress::Converged => "demos-irl-progress-converged",
            crate::irl::Progress::IterationCap => "demos-irl-progress-cap",
            crate::irl::Progress::Stalled => "demos-irl-progress-stalled",
        };
        let line = match run.method() {
            IrlMethod::MaxEnt => "demos-irl-status-maxent",
            IrlMethod::Projection => "demos-irl-status-projection",
        };
        // MaxEnt's line leads with the log-likelihood of the demonstrated
        // actions and names ℓ(θ) as the objective it climbs; the
        // projection's has no log-likelihood (and its message no `loglik`).
        let text = Text::new(line)
            .arg("method", Text::new(method))
            .arg("n", last.iteration)
            .short("objective", last.objective)
            .short("residual", last.residual)
            .arg("progress", Text::new(progress));
        match last.log_likelihood {
            Some(l) => text.short("loglik", l),
            None => text,
        }
    }

    /// How the last Run went: "ran 84 iterations in 120 ms".
    pub fn run_text(&self) -> Option<Text> {
        let r = self.last_run?;
        Some(
            Text::new("demos-irl-ran")
                .arg("n", r.iterations)
                .num("ms", r.ms, 0)
                .num("work", r.work_ms, 0),
        )
    }

    /// U^π̂(start) against U*(start), or U*(start) alone before inverse RL.
    pub fn value_status(&self) -> Option<Text> {
        let g = self.grid.as_ref()?;
        let start = cell_text(self.start);
        let optimal = self.true_utility.get(g.index(self.start.0, self.start.1)).copied()?;
        let (convergence, sweeps) = self.true_convergence;
        if convergence != solve::Convergence::Converged {
            // No U* to compare with: value iteration stopped at its cap or
            // the values grow without bound (γ = 1 with a reward that pays
            // for never ending).
            return Some(
                Text::new(if convergence == solve::Convergence::Diverging {
                    "demos-value-diverging"
                } else {
                    "demos-value-not-converged"
                })
                .arg("cell", start)
                .arg("sweeps", sweeps)
                .num("value", optimal, 3),
            );
        }
        Some(match &self.comparison {
            Some(Comparison { value: Some(v), .. }) => Text::new("demos-value-compare")
                .arg("cell", start)
                .num("value", *v, 3)
                .num("optimal", optimal, 3)
                .num("regret", (optimal - v).max(0.0), 3),
            Some(Comparison { value: None, .. }) => Text::new("demos-value-undefined")
                .arg("cell", start)
                .num("optimal", optimal, 3),
            None => Text::new("demos-value-optimal-only")
                .arg("cell", start)
                .num("optimal", optimal, 3),
        })
    }

    // ------------------------------------------------------------ changes

    fn notice_error(&mut self, text: Text) {
        self.notice = Some(Notice::error(text));
    }

    /// Starts over on `grid`, keeping `demos` (checked against it by the caller).
    fn build(&mut self, grid: Rc<Gridworld>, demos: Demonstrations) {
        let model = grid.model();
        let solution = solve::value_iteration::solve(
            &model,
            SweepMode::Synchronous,
            &Stopping {
                tolerance: 1e-10,
                ..Stopping::default()
            },
        );
        self.optimal = Rc::new(solve::greedy(&model, &solution.utility));
        self.true_convergence = (solution.convergence, solution.sweeps);
        self.true_utility = Rc::new(solution.utility);
        self.true_reward = Rc::new(true_reward(&grid));
        let is_open = |(r, c): (usize, usize)| r < grid.rows() && c < grid.cols() && grid.cell(r, c).is_open();
        // The same grid with other parameters (or other rewards) keeps the
        // chosen start cells; another grid starts from its own start.
        let same_shape = self.grid.as_ref().is_some_and(|old| {
            old.rows() == grid.rows()
                && old.cols() == grid.cols()
                && old
                    .cells()
                    .iter()
                    .zip(grid.cells())
                    .all(|(a, b)| a.is_wall() == b.is_wall() && a.is_terminal() == b.is_terminal())
        });
        if !same_shape {
            self.generate.starts.clear();
        }
        if !same_shape || !is_open(self.start) {
            self.start = grid
                .start()
                .or_else(|| {
                    (0..grid.cells().len())
                        .find(|&s| grid.cells()[s].is_open())
                        .map(|s| grid.position(s))
                })
                .unwrap_or((0, 0));
        }
        self.generate.starts.retain(|&c| is_open(c));
        if self.generate.starts.is_empty() {
            self.generate.starts.push(self.start);
        }
        let mut recorder = Recorder::new(&grid, self.execution, self.step_cap, self.seed)
            .expect("the step cap is kept within 1–MAX_STEP_CAP");
        if recorder.replace(demos).is_err() {
            recorder.clear();
        }
        self.recorder = Some(recorder);
        self.grid = Some(grid);
        self.pending = None;
        self.activity = Activity::Idle;
        self.demos_changed();
    }

    /// The demonstrations changed: re-count, re-clone, start inverse RL over.
    fn demos_changed(&mut self) {
        let Some(g) = self.grid.clone() else { return };
        let d = self.demonstrations().clone();
        self.counts = Rc::new(d.counts(&g));
        self.clone = BehaviourClone::fit(&g, &d).ok();
        self.reset_irl();
        self.walks = None;
        self.share_link = None;
        self.demos_version += 1;
        if self.walking() {
            self.activity = Activity::Idle;
        }
    }

    fn reset_irl(&mut self) {
        self.irl = None;
        self.planned = None;
        self.comparison = None;
        self.iteration_ms = None;
        self.plan_ms = None;
        self.last_run = None;
        if self.irl_running() {
            self.activity = Activity::Idle;
        }
    }

    fn layout(&mut self, grid: Rc<Gridworld>) {
        let same = self.grid.as_ref().is_some_and(|g| Rc::ptr_eq(g, &grid) || **g == *grid);
        // A link's demonstrations that fit its layout replace these; ones
        // that do not are refused (below) and the layout change goes on as
        // any other.
        let link_fits = self.link_demos.as_ref().is_some_and(|d| d.validate(&grid).is_ok());
        if !link_fits {
            if let Some(d) = self.link_demos.take() {
                if let Err(e) = d.validate(&grid) {
                    self.link_error = Some(Text::new("demos-link-bad").arg("error", words::demo_error(&e)));
                }
            }
        }
        if same {
            self.pending = None;
        } else if self.grid.is_none() || link_fits {
            self.build(grid, Demonstrations::default());
        } else {
            if self.recorder.as_mut().is_some_and(|r| r.end()) {
                self.demos_changed();
            }
            let demos = self.demonstrations().clone();
            match demos.validate(&grid) {
                Ok(()) => {
                    let kept = demos.len();
                    self.build(grid, demos);
                    self.notice = (kept > 0).then(|| Notice::info(Text::new("demos-layout-kept").arg("count", kept)));
                }
                Err(e) => {
                    self.notice = Some(Notice::error(
                        Text::new("demos-layout-pending")
                            .arg("name", Text::verbatim(grid.name()))
                            .arg("count", demos.len())
                            .arg("error", words::demo_error(&e)),
                    ));
                    self.pending = Some(grid);
                }
            }
        }
        self.apply_link();
        if let Some(text) = self.link_error.take() {
            self.notice_error(text);
        }
    }

    /// The demonstrations of an opened link, on the layout the view has
    /// now: they replace the stored ones, or, when they do not fit, a message
    /// says why and nothing changes.
    fn apply_link(&mut self) {
        let Some(grid) = self.grid.clone() else { return };
        let Some(d) = self.link_demos.take() else { return };
        match d.validate(&grid) {
            Ok(()) => {
                let count = d.len();
                if let Some(r) = self.recorder.as_mut() {
                    r.discard();
                }
                if self.replace_demos(d) {
                    self.notice = Some(Notice::info(Text::new("demos-link-loaded").arg("count", count)));
                }
            }
            Err(e) => self.notice_error(Text::new("demos-link-bad").arg("error", words::demo_error(&e))),
        }
    }

    /// A link opened in the running page (its fragment): its `;demos=` is
    /// read now and applied with its layout (the next [`DemosMsg::Layout`]).
    fn open_link(&mut self, fragment: &str) {
        // Demonstrations come only from a whole link: a link cut short or
        // changed says so (the Plan view keeps the reader's own layout) and
        // opens none, never a part of them.
        let Some(text) = crate::share::checked_extra(fragment, link::KEY) else {
            if crate::share::extra(fragment, link::KEY).is_some() {
                if let Err(e) = crate::share::decode_with(fragment) {
                    self.notice_error(Text::new("demos-link-bad").arg("error", crate::i18n::Localize::text(&e)));
                }
            }
            return;
        };
        match link::decode(&text) {
            Ok(d) => self.link_demos = Some(d),
            Err(e) => self.notice_error(Text::new("demos-link-bad").arg("error", words::link_error(&e))),
        }
    }

    /// Replaces the stored demonstrations with `d` (checked against the layout).
    fn replace_demos(&mut self, d: Demonstrations) -> bool {
        let Some(r) = self.recorder.as_mut() else { return false };
        match r.replace(d) {
            Ok(()) => {
                self.demos_changed();
                true
            }
            Err(e) => {
                self.notice_error(words::demo_error(&e));
                false
            }
        }
    }

    /// A recorded move's outcome: the notice when it stored a demonstration.
    fn after_move(&mut self, mv: super::Move) {
        if let Some(ending) = mv.ended {
            let d = self.demonstrations();
            let n = d.len();
            let steps = d.trajectories.last().map_or(0, |t| t.steps.len());
            let id = match ending {
                super::record::Ending::Terminal => "demos-stored-terminal",
                super::record::Ending::StepCap => "demos-stored-cap",
            };
            self.notice = Some(Notice::info(
                Text::new(id)
                    .arg("n", n)
                    .arg("steps", steps)
                    .arg("cell", cell_text(mv.to)),
            ));
            self.demos_changed();
        } else {
            self.notice = None;
        }
    }

    fn key(&mut self, action: Action) {
        if self.walking() {
            self.activity = Activity::Idle;
        }
        let start = self.start;
        let Some(r) = self.recorder.as_mut() else { return };
        if !r.is_recording() {
            if let Err(e) = r.begin(start) {
                self.notice_error(words::record_error(&e));
                return;
            }
            self.walks = None;
        }
        match r.act(action) {
            Ok(mv) => self.after_move(mv),
            Err(e) => self.notice_error(words::record_error(&e)),
        }
    }

    fn click(&mut self, index: usize) {
        let Some(g) = self.grid.clone() else { return };
        if index >= g.cells().len() {
            return;
        }
        let cell = g.position(index);
        match self.input {
            InputMode::Keys => {
                if self.recording().is_some() {
                    self.notice_error(Text::new("demos-rec-err-click-while-recording"));
                } else {
                    self.move_start(cell);
                }
            }
            InputMode::Click => {
                let recording = self.recording().is_some();
                if !recording {
                    if let Err(text) = self.check_open(cell) {
                        self.notice_error(text);
                        return;
                    }
                    self.start = cell;
                    self.walks = None;
                    self.refresh_comparison();
                }
                let Some(r) = self.recorder.as_mut() else { return };
                match r.click(cell) {
                    Ok(Some(mv)) => self.after_move(mv),
                    Ok(None) => self.notice = None,
                    Err(e) => self.notice_error(words::record_error(&e)),
                }
            }
        }
    }

    /// `Ok` when `cell` is an open cell of the layout, else why not.
    fn check_open(&self, cell: (usize, usize)) -> Result<(), Text> {
        let Some(g) = &self.grid else {
            return Err(Text::new("demos-no-layout"));
        };
        let kind = if cell.0 >= g.rows() || cell.1 >= g.cols() {
            "demos-kind-outside"
        } else if g.cell(cell.0, cell.1).is_wall() {
            "demos-kind-wall"
        } else if g.cell(cell.0, cell.1).is_terminal() {
            "demos-kind-terminal"
        } else {
            return Ok(());
        };
        Err(Text::new("demos-start-not-open")
            .arg("cell", cell_text(cell))
            .arg("kind", Text::new(kind)))
    }

    fn move_start(&mut self, cell: (usize, usize)) {
        match self.check_open(cell) {
            Ok(()) => {
                self.start = cell;
                self.notice = None;
                self.walks = None;
                if self.walking() {
                    self.activity = Activity::Idle;
                }
                self.refresh_comparison();
            }
            Err(text) => self.notice_error(text),
        }
    }

    /// Rebuilds the recorder with the current settings, keeping the
    /// demonstrations (the one being recorded is stored first).
    fn rebuild_recorder(&mut self) {
        let Some(g) = self.grid.clone() else { return };
        let Some(mut old) = self.recorder.take() else { return };
        let stored = old.end();
        let mut r = Recorder::new(&g, self.execution, self.step_cap, self.seed)
            .expect("the step cap is kept within 1–MAX_STEP_CAP");
        // The demonstrations were valid on this layout, so this cannot fail.
        let _ = r.replace(old.into_demonstrations());
        self.recorder = Some(r);
        if stored {
            self.demos_changed();
        }
    }

    fn generate(&mut self) {
        let Some(g) = self.grid.clone() else { return };
        let s = self.generate.clone();
        if s.starts.is_empty() {
            return self.notice_error(Text::new("demos-gen-no-starts"));
        }
        for &c in &s.starts {
            if let Err(text) = self.check_open(c) {
                return self.notice_error(text);
            }
        }
        let expert = match s.expert {
            ExpertChoice::Optimal => Expert::Optimal,
            ExpertChoice::Random => Expert::UniformRandom,
            ExpertChoice::Lecturer => match &self.lecturer {
                Some(arrows) if arrows.len() == g.cells().len() => Expert::Arrows(arrows.to_vec()),
                Some(_) => return self.notice_error(Text::new("demos-gen-arrows-other-layout")),
                None => return self.notice_error(Text::new("demos-gen-no-arrows")),
            },
        };
        let config = Generation {
            expert,
            epsilon: s.epsilon,
            starts: s.starts.clone(),
            episodes_per_start: s.episodes,
            step_cap: self.step_cap,
            execution: self.execution,
            seed: s.seed,
        };
        let made = match generate(&g, &config) {
            Ok(d) => d,
            Err(e) => return self.notice_error(words::demo_error(&e)),
        };
        if self.recorder.as_mut().is_some_and(|r| r.end()) {
            self.demos_changed();
        }
        let count = made.len();
        let mut all = self.demonstrations().clone();
        all.trajectories.extend(made.trajectories);
        if self.replace_demos(all) {
            self.generate.seed = s.seed.wrapping_add(1);
            self.notice = Some(Notice::info(
                Text::new("demos-generated")
                    .arg("count", count)
                    .arg("expert", Text::new(s.expert.label()))
                    .num("epsilon", s.epsilon, 2)
                    .arg("seed", s.seed)
                    .arg("next", self.generate.seed),
            ));
        }
    }

    fn load(&mut self, name: String, text: String) {
        let Some(g) = self.grid.clone() else { return };
        match file::load(&text, &g) {
            Ok(d) => {
                let count = d.len();
                if self.replace_demos(d) {
                    self.notice = Some(Notice::info(
                        Text::new("demos-loaded")
                            .arg("count", count)
                            .arg("name", Text::verbatim(name)),
                    ));
                }
            }
            Err(e) => self.notice_error(
                Text::new("demos-load-failed")
                    .arg("name", Text::verbatim(name))
                    .arg("error", words::demo_error(&e)),
            ),
        }
    }

    /// The share-link fragment: the layout and its parameters (as the Plan
    /// view's link), this tab, and the demonstrations.
    pub fn fragment(&self) -> Result<String, Text> {
        let g = self.grid.as_ref().ok_or(Text::new("demos-no-layout"))?;
        let text = link::encode(self.demonstrations()).map_err(|e| words::link_error(&e))?;
        let fragment = crate::share::encode_with(g, &[("tab", "demos".to_string()), (link::KEY, text)]);
        if fragment.len() > crate::share::MAX_FRAGMENT_LEN {
            return Err(Text::new("demos-link-err-too-long")
                .arg("chars", fragment.len())
                .arg("max", crate::share::MAX_FRAGMENT_LEN));
        }
        Ok(fragment)
    }

    fn walk(&mut self, now_ms: f64) {
        let Some(g) = self.grid.clone() else { return };
        let Some(clone) = self.clone.as_ref().filter(|_| !self.demonstrations().is_empty()) else {
            return self.notice_error(Text::new("demos-walk-no-demos"));
        };
        let seed = self.seed.wrapping_add(self.walk_count);
        let clone_run = match clone.rollout(&g, self.start, self.step_cap, self.execution, seed) {
            Ok(run) => run,
            Err(e) => return self.notice_error(words::demo_error(&e)),
        };
        let planned = self
            .planned
            .as_ref()
            .and_then(|p| walk_policy(&g, &p.policy, self.start, self.step_cap, self.execution, seed).ok());
        self.walk_count += 1;
        self.notice = None;
        self.walks = Some(Walks {
            start: self.start,
            seed,
            clone: clone_run,
            planned,
            shown: 0,
        });
        // The start is shown at once, step k at k / speed seconds.
        self.activity = Activity::Animate { anchor: now_ms };
    }

    /// The plan for the current R̂ and its comparison at the start.
    fn refresh_plan(&mut self) {
        self.planned = None;
        self.comparison = None;
        let (Some(g), Some(run)) = (self.grid.clone(), self.irl.as_ref()) else {
            return;
        };
        if run.iterations() == 0 {
            return;
        }
        match plan(&g, &run.reward(), run.horizon()) {
            Ok(p) => self.planned = Some(p),
            Err(e) => return self.notice_error(words::irl_error(&e)),
        }
        self.refresh_comparison();
    }

    fn refresh_comparison(&mut self) {
        let (Some(g), Some(p)) = (self.grid.as_ref(), self.planned.as_ref()) else {
            self.comparison = None;
            return;
        };
        self.comparison = compare_at(g, &p.policy, self.start, &self.true_utility);
    }

    /// The inverse-RL run, made from the demonstrations when there is none.
    fn ensure_irl(&mut self) -> bool {
        if self.irl.is_some() {
            return true;
        }
        let Some(g) = self.grid.clone() else { return false };
        match IrlRun::new(&g, self.demonstrations(), &self.irl_config) {
            Ok(run) => {
                self.irl = Some(run);
                true
            }
            Err(e) => {
                self.notice_error(words::irl_error(&e));
                false
            }
        }
    }
}

/// U^π(start) under `grid`'s true reward beside U*(start) (`optimal` is
/// U*): [`compare`] itself up to [`MAX_EXACT_COMPARISON`] open cells, else
/// iterative policy evaluation from U = 0 to [`EVALUATION_TOLERANCE`]
/// (`None` when it does not converge, as when π never reaches a terminal
/// with γ = 1).
pub fn compare_at(
    grid: &Gridworld,
    policy: &[Option<Action>],
    start: (usize, usize),
    optimal: &[f64],
) -> Option<Comparison> {
    let open = grid.cells().iter().filter(|c| c.is_open()).count();
    if open <= MAX_EXACT_COMPARISON || optimal.len() != grid.cells().len() {
        return compare(grid, policy, start).ok();
    }
    if start.0 >= grid.rows() || start.1 >= grid.cols() || !grid.cell(start.0, start.1).is_open() {
        return None;
    }
    let model = grid.model();
    let s = grid.index(start.0, start.1);
    let deterministic = solve::Policy::Deterministic(policy.iter().map(|a| a.map(Action::index)).collect());
    let run = solve::policy_iteration::evaluate_iterative(
        &model,
        &deterministic,
        vec![0.0; grid.cells().len()],
        &Stopping {
            tolerance: EVALUATION_TOLERANCE,
            ..Stopping::default()
        },
    )
    .ok()?;
    Some(Comparison {
        start,
        value: run.converged().then(|| run.utility[s]),
        optimal: optimal[s],
    })
}

/// The field text of start cells: "4,0; 2,1".
pub fn starts_text(starts: &[(usize, usize)]) -> String {
    starts
        .iter()
        .map(|(r, c)| format!("{r},{c}"))
        .collect::<Vec<_>>()
        .join("; ")
}

/// Reads start cells typed as `ROW,COL; ROW,COL…` (0-based).
pub fn parse_starts(text: &str) -> Result<Vec<(usize, usize)>, Text> {
    text.split(';')
        .map(str::trim)
        .filter(|p| !p.is_empty())
        .map(|p| {
            let (r, c) = p
                .split_once(',')
                .ok_or_else(|| Text::new("demos-gen-bad-starts").arg("text", p))?;
            match (r.trim().parse(), c.trim().parse()) {
                (Ok(r), Ok(c)) => Ok((r, c)),
                _ => Err(Text::new("demos-gen-bad-starts").arg("text", p)),
            }
        })
        .collect()
}

/// The catalogue id of a method's name.
pub fn method_label(method: IrlMethod) -> &'static str {
    match method {
        IrlMethod::MaxEnt => "demos-method-maxent",
        IrlMethod::Projection => "demos-method-projection",
    }
}

/// The catalogue id of a feature set's name.
pub fn features_label(set: FeatureSet) -> &'static str {
    match set {
        FeatureSet::OneHot => "demos-features-one-hot",
        FeatureSet::HandMade => "demos-features-hand-made",
    }
}

fn id(prefix: &str, suffix: &str) -> &'static str {
    match (prefix, suffix) {
        ("demos-walk-clone", "moving") => "demos-walk-clone-moving",
        ("demos-walk-clone", "terminal") => "demos-walk-clone-terminal",
        ("demos-walk-clone", "lost") => "demos-walk-clone-lost",
        ("demos-walk-clone", "cap") => "demos-walk-clone-cap",
        ("demos-walk-planned", "moving") => "demos-walk-planned-moving",
        ("demos-walk-planned", "terminal") => "demos-walk-planned-terminal",
        ("demos-walk-planned", "lost") => "demos-walk-planned-lost",
        _ => "demos-walk-planned-cap",
    }
}

/// Follows `policy` from the open cell `start` on `grid` as the clone's
/// rollout does (moves drawn from a [`LabRng`] seeded with `seed`), until a
/// terminal, the step cap, or a cell without an action.
pub fn walk_policy(
    grid: &Gridworld,
    policy: &[Option<Action>],
    start: (usize, usize),
    step_cap: usize,
    execution: Execution,
    seed: u64,
) -> Result<CloneRun, super::DemoError> {
    let mut s = open_cell(grid, start, "the start")?;
    let mover = Mover::new(grid, execution);
    let mut rng = LabRng::new(seed);
    let mut steps = Vec::new();
    let end = loop {
        if mover.env().is_terminal(s) {
            break CloneEnd::Terminal { at: grid.position(s) };
        }
        let Some(action) = policy.get(s).copied().flatten() else {
            break CloneEnd::Unseen {
                at: grid.position(s),
                steps: steps.len(),
            };
        };
        if steps.len() >= step_cap {
            break CloneEnd::StepCap;
        }
        let (row, col) = grid.position(s);
        steps.push(Step { row, col, action });
        s = mover.next(s, action, &mut rng);
    };
    Ok(CloneRun {
        steps,
        last: grid.position(s),
        end,
    })
}

impl Lab for DemosLab {
    type Msg = DemosMsg;

    fn apply(&mut self, msg: DemosMsg, now_ms: f64) {
        match msg {
            DemosMsg::Layout(grid) => self.layout(grid),
            DemosMsg::UseNewLayout => {
                if let Some(g) = self.pending.take() {
                    self.notice = None;
                    self.build(g, Demonstrations::default());
                }
            }
            DemosMsg::OpenLink(fragment) => self.open_link(&fragment),
            DemosMsg::LecturerArrows(arrows) => self.lecturer = arrows,
            DemosMsg::Key(a) => self.key(a),
            DemosMsg::ClickCell(i) => self.click(i),
            DemosMsg::MoveStart(i) => {
                if let Some(g) = self.grid.clone() {
                    if i < g.cells().len() {
                        self.move_start(g.position(i));
                    }
                }
            }
            DemosMsg::SetStart(cell) => self.move_start(cell),
            DemosMsg::SetInput(mode) => {
                self.input = mode;
                self.notice = None;
            }
            DemosMsg::SetExecution(e) => {
                self.execution = e;
                if let Some(r) = self.recorder.as_mut() {
                    r.set_execution(e);
                }
            }
            DemosMsg::EndPath => {
                if self.recorder.as_mut().is_some_and(|r| r.end()) {
                    let d = self.demonstrations();
                    let (n, steps) = (d.len(), d.trajectories.last().map_or(0, |t| t.steps.len()));
                    let at = d.trajectories.last().and_then(|t| t.end).unwrap_or(self.start);
                    self.notice = Some(Notice::info(
                        Text::new("demos-stored-ended")
                            .arg("n", n)
                            .arg("steps", steps)
                            .arg("cell", cell_text(at)),
                    ));
                    self.demos_changed();
                }
            }
            DemosMsg::UndoMove => {
                if let Some(r) = self.recorder.as_mut() {
                    r.undo();
                }
            }
            DemosMsg::DiscardPath => {
                if let Some(r) = self.recorder.as_mut() {
                    r.discard();
                }
            }
            DemosMsg::RemoveLast => {
                let n = self.demonstrations().len();
                if n > 0 && self.recorder.as_mut().is_some_and(|r| r.remove(n - 1)) {
                    self.notice = Some(Notice::info(Text::new("demos-removed-last").arg("n", n)));
                    self.demos_changed();
                }
            }
            DemosMsg::Clear => {
                let n = self.demonstrations().len();
                if let Some(r) = self.recorder.as_mut() {
                    r.clear();
                }
                self.notice = Some(Notice::info(Text::new("demos-cleared").arg("count", n)));
                self.demos_changed();
            }
            DemosMsg::SetStepCap(n) => {
                self.step_cap = n.clamp(1, MAX_STEP_CAP);
                self.rebuild_recorder();
            }
            DemosMsg::SetSeed(s) => {
                self.seed = s;
                self.walk_count = 0;
                self.rebuild_recorder();
            }
            DemosMsg::SetExpert(e) => self.generate.expert = e,
            DemosMsg::SetEpsilon(e) => {
                if (0.0..=1.0).contains(&e) {
                    self.generate.epsilon = e;
                }
            }
            DemosMsg::SetStarts(text) => match parse_starts(&text) {
                Ok(starts) => match starts.iter().find_map(|&c| self.check_open(c).err()) {
                    Some(why) => self.notice_error(why),
                    None => {
                        self.generate.starts = starts;
                        self.notice = None;
                    }
                },
                Err(why) => self.notice_error(why),
            },
            DemosMsg::AddStart => {
                if !self.generate.starts.contains(&self.start) {
                    self.generate.starts.push(self.start);
                }
            }
            DemosMsg::AllStarts => {
                if let Some(g) = &self.grid {
                    self.generate.starts = (0..g.cells().len())
                        .filter(|&s| g.cells()[s].is_open())
                        .map(|s| g.position(s))
                        .collect();
                }
            }
            DemosMsg::SetEpisodes(n) => self.generate.episodes = n.clamp(1, MAX_EPISODES_PER_START),
            DemosMsg::SetGenerateSeed(s) => self.generate.seed = s,
            DemosMsg::Generate => self.generate(),
            DemosMsg::Load { name, text } => self.load(name, text),
            DemosMsg::LinkCopied(ok) => {
                self.link_copied = Some(ok);
                self.notice = Some(Notice::info(Text::new(if ok {
                    "editor-link-copied"
                } else {
                    "editor-link-select"
                })));
            }
            DemosMsg::MakeLink => match self.fragment() {
                Ok(f) => {
                    self.share_link = Some(f);
                    self.link_copied = None;
                    self.notice = None;
                }
                Err(why) => self.notice_error(Text::new("demos-link-failed").arg("error", why)),
            },
            DemosMsg::Walk => self.walk(now_ms),
            DemosMsg::StopWalk => {
                if self.walking() {
                    self.activity = Activity::Idle;
                }
            }
            DemosMsg::SetSpeed(v) => {
                if v.is_finite() {
                    self.speed = v.clamp(MIN_SPEED, MAX_SPEED);
                    if let Activity::Animate { .. } = self.activity {
                        // Keep the steps shown; the next one a period from now.
                        self.activity = Activity::Animate {
                            anchor: now_ms - self.walks.as_ref().map_or(0, |w| w.shown) as f64 * 1000.0 / self.speed,
                        };
                    }
                }
            }
            DemosMsg::SetMethod(m) => {
                if m != self.irl_config.method {
                    let features = self.irl_config.features;
                    self.irl_config = IrlConfig::new(m);
                    self.irl_config.features = features;
                    self.reset_irl();
                }
            }
            DemosMsg::SetFeatures(f) => {
                if f != self.irl_config.features {
                    self.irl_config.features = f;
                    self.reset_irl();
                }
            }
            DemosMsg::IrlStep => {
                if !self.irl_running() && self.ensure_irl() {
                    self.notice = None;
                    self.activity = Activity::IrlStep;
                }
            }
            DemosMsg::IrlRun => {
                if !self.irl_running() && self.ensure_irl() {
                    self.notice = None;
                    self.last_run = None;
                    self.planned = None;
                    self.comparison = None;
                    self.activity = Activity::IrlRun { started: now_ms };
                }
            }
            DemosMsg::IrlStop => {
                if self.irl_running() {
                    self.activity = Activity::Idle;
                    self.refresh_plan();
                }
            }
            DemosMsg::IrlReset => {
                self.reset_irl();
                self.walks = None;
            }
            DemosMsg::Invalid(text) => self.notice_error(text),
        }
    }

    fn busy(&self) -> bool {
        !self.idle()
    }

    fn frame(&mut self, now_ms: f64, clock: &dyn Fn() -> f64) -> bool {
        match self.activity {
            Activity::Idle => false,
            Activity::IrlStep => {
                self.activity = Activity::Idle;
                let Some(run) = self.irl.as_mut() else { return true };
                let t0 = clock();
                let stepped = run.step().is_some();
                let t1 = clock();
                if stepped {
                    self.iteration_ms = Some(t1 - t0);
                }
                self.refresh_plan();
                self.plan_ms = Some(clock() - t1);
                true
            }
            Activity::IrlRun { started } => {
                let Some(run) = self.irl.as_mut() else {
                    self.activity = Activity::Idle;
                    return true;
                };
                let t0 = clock();
                let mut work = 0.0;
                while run.progress() == crate::irl::Progress::Running {
                    let t = clock();
                    let stepped = run.step().is_some();
                    let dt = clock() - t;
                    work += dt;
                    if stepped {
                        self.iteration_ms = Some(dt);
                    }
                    if !stepped || clock() - t0 >= FRAME_BUDGET_MS {
                        break;
                    }
                }
                let previous = self.last_run.map_or(0.0, |r| r.work_ms);
                let iterations = run.iterations();
                let done = run.progress() != crate::irl::Progress::Running;
                self.last_run = Some(IrlRunSummary {
                    iterations,
                    ms: clock() - started,
                    work_ms: previous + work,
                });
                if done {
                    self.activity = Activity::Idle;
                    let t1 = clock();
                    self.refresh_plan();
                    self.plan_ms = Some(clock() - t1);
                }
                true
            }
            Activity::Animate { anchor } => {
                let period = 1000.0 / self.speed.clamp(MIN_SPEED, MAX_SPEED);
                let Some(w) = self.walks.as_mut() else {
                    self.activity = Activity::Idle;
                    return true;
                };
                let due = (((now_ms - anchor) / period).floor().max(0.0) as usize).min(w.len());
                let changed = due != w.shown;
                w.shown = due.max(w.shown);
                if w.finished() {
                    self.activity = Activity::Idle;
                    return true;
                }
                changed
            }
        }
    }
}

#[cfg(test)]
mod tests;
