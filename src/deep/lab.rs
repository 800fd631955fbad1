//! The Deep RL view's state ([`DeepLab`]) and every change to it
//! ([`DeepMsg`]): the chosen task (the cart-pole, the Plan view's gridworld
//! with one-hot or coordinate features, Catch) and learner (DQN with its main
//! hyper-parameters, or REINFORCE with a network and an optional learned
//! baseline), one training run that advances between animation frames
//! within a time budget, the greedy agent being watched, and the network
//! and Q-table files coming in and going out. What a run is made of — the
//! task, the learner and its hyper-parameters — is [`super::settings`].
//!
//! **The training protocol** is the command line's
//! (`rl-lab cartpole train --learner dqn --until-solved`): after every
//! [`CHECK_EVERY`] training episodes (and at the episode limit) the greedy
//! policy plays the evaluation starts drawn from
//! `LabRng::new(seed ^ EVALUATION_SEED_SALT)`; when the first
//! [`QUICK_EVAL`] of them already fall short the check stops there,
//! otherwise all [`EVAL_EPISODES`] decide. The cart-pole is *balanced* when
//! the mean evaluation length reaches 475 (Gymnasium's CartPole-v1
//! threshold), Catch is *solved* at a catch rate of 0.9; the gridworld runs
//! to its episode limit. The learner's draws do not depend on the chunking,
//! so a run in frames is exactly the core's run of the same seed
//! ([`Dqn::train_steps`] one step at a time), whatever the frame rate; a
//! check's episodes are played one per slice of a frame, so a frame never
//! holds a whole 100-episode evaluation.
//!
//! **Time** comes in with each message and frame (`now_ms`), and the
//! training budget is measured with the `clock` passed to [`Lab::frame`]:
//! no clock is read here. The pictures (curves, replay memory, Q, weights)
//! are recomputed at most every [`PICTURE_PERIOD_MS`] while training, in a
//! [`Snapshot`] the view draws from.
//!
//! Texts for people are [`Text`] values (catalogue ids with arguments,
//! `static/i18n/*/deep.ftl`), rendered by the view in the user's language.

use super::catch::{self, Catch};
use super::pictures::{Curves, GridValues, Histogram, ReplayHeat, ReplayScatter};
use super::reinforce_nn::ReinforceNnConfig;
use super::settings::{DeepField, DeepMethod, DeepSettings, DeepToggle, TaskKind, MAX_REPLAY_NUMBERS};
use super::tasks::{CartPoleTask, GridTask, PhasePicture};
use super::{DeepError, Dqn, DqnConfig, Environment, EpisodeStats, Features, ReinforceNn, Task};
use crate::cartpole::training::RunStatus;
use crate::cartpole::{Params, EVALUATION_SEED_SALT};
use crate::gridworld::Gridworld;
use crate::i18n::Text;
use crate::lab::Lab;
use crate::learn::q_table::q_table_file_name;
use crate::learn::{GridEnv, QTable, QTableError, Start};
use crate::nn::{LayerMagnitudes, Network, NnError};
use crate::notice::Notice;
use crate::rng::LabRng;
use crate::solve::{self, Stopping, SweepMode};
use std::rc::Rc;

/// Milliseconds of work per animation frame (training, checks, pictures).
pub const TRAIN_BUDGET_MS: f64 = 12.0;
pub use super::training::{
    Best, CheckResult, Returned, ReturnedNetwork, BALANCED_MEAN_LENGTH, CATCH_GOAL, CHECK_EVERY, EVAL_EPISODES,
    QUICK_EVAL,
};
/// Steps after which a gridworld episode is cut off.
pub const GRID_STEP_CAP: usize = 100;
/// The pictures are recomputed at most this often while training (ms).
pub const PICTURE_PERIOD_MS: f64 = 500.0;
/// Most stored states drawn in the replay scatter.
pub const SCATTER_POINTS: usize = 3000;
/// Bins of the TD-error histogram.
pub const TD_BINS: usize = 21;
/// The (θ, θ̇) grid of the cart-pole's Q picture, and its θ̇ range (rad/s).
pub const PHASE_CELLS: usize = 41;
pub const PHASE_THETA_DOT_LIMIT: f64 = 2.0;
/// Training speeds offered, in environment steps per second (∞: as fast as
/// the frame budget allows).
pub const SPEEDS: [f64; 6] = [20.0, 100.0, 500.0, 2000.0, 10_000.0, f64::INFINITY];
/// How long a finished watched episode stays on screen.
const HOLD_MS: f64 = 1_200.0;
/// Steps per second of a watched Catch game and gridworld episode (the
/// cart-pole's is real time, 1/τ).
const CATCH_WATCH_RATE: f64 = 5.0;
const GRID_WATCH_RATE: f64 = 4.0;
/// The watched episodes' own generator.
const WATCH_SALT: u64 = 0x3a7c_4d0e;

/// A trained (or training) learner on one of the tasks.
#[derive(Debug, Clone)]
pub enum DeepAgent {
    Dqn(Box<Dqn<Task>>),
    Reinforce(Box<ReinforceNn<Task>>),
}

impl DeepAgent {
    /// A fresh learner for `settings` (the gridworld on `grid`).
    pub fn new(settings: &DeepSettings, grid: Option<&Gridworld>) -> Result<DeepAgent, DeepError> {
        let task = make_task(settings, grid)?;
        Ok(match settings.method {
            DeepMethod::Dqn => DeepAgent::Dqn(Box::new(Dqn::new(
                task,
                DqnConfig {
                    seed: settings.seed,
                    ..settings.dqn.clone()
                },
            )?)),
            DeepMethod::Reinforce => DeepAgent::Reinforce(Box::new(ReinforceNn::new(
                task,
                ReinforceNnConfig {
                    seed: settings.seed,
                    ..settings.reinforce.clone()
                },
            )?)),
        })
    }

    pub fn env(&self) -> &Task {
        match self {
            DeepAgent::Dqn(d) => d.env(),
            DeepAgent::Reinforce(r) => r.env(),
        }
    }
    /// Q(·; θ) or the policy network.
    pub fn network(&self) -> &Network {
        match self {
            DeepAgent::Dqn(d) => d.network(),
            DeepAgent::Reinforce(r) => r.network(),
        }
    }
    pub fn episodes(&self) -> &[EpisodeStats] {
        match self {
            DeepAgent::Dqn(d) => d.episodes(),
            DeepAgent::Reinforce(r) => r.episodes(),
        }
    }
    /// Environment steps taken in training.
    pub fn steps(&self) -> u64 {
        match self {
            DeepAgent::Dqn(d) => d.steps(),
            DeepAgent::Reinforce(r) => r.steps(),
        }
    }
    pub fn dqn(&self) -> Option<&Dqn<Task>> {
        match self {
            DeepAgent::Dqn(d) => Some(d),
            DeepAgent::Reinforce(_) => None,
        }
    }
    pub fn reinforce(&self) -> Option<&ReinforceNn<Task>> {
        match self {
            DeepAgent::Dqn(_) => None,
            DeepAgent::Reinforce(r) => Some(r),
        }
    }
    /// Q(φ, ·) of DQN, or π(·|φ) of REINFORCE.
    pub fn outputs(&self, observation: &[f64]) -> Vec<f64> {
        match self {
            DeepAgent::Dqn(d) => d.q_values(observation),
            DeepAgent::Reinforce(r) => r.probabilities(observation),
        }
    }
    /// The greedy action at φ.
    pub fn greedy(&self, observation: &[f64]) -> usize {
        match self {
            DeepAgent::Dqn(d) => d.greedy_action(observation),
            DeepAgent::Reinforce(r) => r.greedy_action(observation),
        }
    }

    /// One training unit: a DQN step or a REINFORCE episode; returns the
    /// environment steps taken and whether an episode ended.
    fn train_unit(&mut self) -> (u64, bool) {
        match self {
            DeepAgent::Dqn(d) => (1, d.step().end.is_some()),
            DeepAgent::Reinforce(r) => {
                let before = r.steps();
                r.train_episodes(1);
                (r.steps() - before, true)
            }
        }
    }

    /// One greedy evaluation episode from a start drawn from `rng`: (return, length).
    fn evaluate_one(&self, rng: &mut LabRng, max_steps: usize) -> (f64, usize) {
        match self {
            DeepAgent::Dqn(d) => {
                let e = d.evaluate(1, rng, max_steps);
                e.first().map_or((0.0, 0), |e| (e.return_, e.length))
            }
            DeepAgent::Reinforce(r) => {
                let roll = r.greedy_rollout(rng, max_steps);
                (roll.total_reward(), roll.actions.len())
            }
        }
    }

    fn set_network(&mut self, network: Network) -> Result<(), DeepError> {
        match self {
            DeepAgent::Dqn(d) => d.set_network(network),
            DeepAgent::Reinforce(r) => r.set_network(network),
        }
    }
}

/// The environment `settings` ask for.
fn make_task(settings: &DeepSettings, grid: Option<&Gridworld>) -> Result<Task, DeepError> {
    Ok(match settings.task {
        TaskKind::CartPole => Task::CartPole(CartPoleTask::new(Params::default())?),
        TaskKind::Catch => Task::Catch(Catch::new()),
        TaskKind::Gridworld => {
            // The view always passes the Plan view's layout; without one the
            // smallest preset stands in (a native caller's default).
            let fallback;
            let g = match grid {
                Some(g) => g,
                None => {
                    fallback =
                        crate::gridworld::presets::find("aima-4x3")
                            .map(|p| p.layout())
                            .ok_or(DeepError::Setting {
                                name: "layout",
                                value: 0.0,
                                expected: "a gridworld layout",
                            })?;
                    &fallback
                }
            };
            let start = if settings.random_start {
                Start::RandomOpen
            } else {
                Start::Layout
            };
            Task::Grid(Box::new(GridTask::new(g, settings.features, start, GRID_STEP_CAP)))
        }
    })
}

/// Steps of an evaluation episode at most.
fn eval_steps(task: &Task) -> usize {
    match task {
        Task::CartPole(c) => c.params().max_steps,
        Task::Catch(_) => catch::GAME_STEPS + 1,
        Task::Grid(_) => GRID_STEP_CAP,
    }
}

/// A check of the greedy policy in progress.
#[derive(Debug, Clone)]
struct Check {
    rng: LabRng,
    /// The score of each evaluation episode so far (length, or 1 for a catch).
    scores: Vec<f64>,
}

/// When and how fast the goal was reached.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Solved {
    pub episodes: usize,
    pub steps: u64,
    /// Milliseconds from Train to the passing check (wall clock, the page's
    /// idle time between frames included; stops not counted).
    pub wall_ms: f64,
    /// Of that, milliseconds of training and checking.
    pub compute_ms: f64,
}

/// The training run.
#[derive(Debug, Clone)]
pub struct Run {
    pub agent: DeepAgent,
    /// The settings it was started with.
    pub settings: DeepSettings,
    /// The layout of a gridworld run.
    pub grid: Option<Rc<Gridworld>>,
    pub status: RunStatus,
    check: Option<Check>,
    pub last_check: Option<CheckResult>,
    /// The best check so far and its network ([`super::training`]): a run
    /// that ends without meeting the goal hands it back.
    pub best: Option<Best>,
    /// The network in the agent when the run ended, if it is not the last
    /// one trained: why, and from which episode.
    pub returned: Option<ReturnedNetwork>,
    pub solved: Option<Solved>,
    /// Milliseconds of training and checking so far.
    pub compute_ms: f64,
    /// Wall-clock milliseconds of training so far (stops not counted).
    pub wall_ms: f64,
    /// Page time at which the running stretch started, minus the wall time before it.
    started_ms: f64,
    /// The network was loaded from this file.
    pub imported: Option<String>,
}

impl Run {
    fn new(agent: DeepAgent, settings: DeepSettings, grid: Option<Rc<Gridworld>>, now_ms: f64) -> Run {
        Run {
            agent,
            settings,
            grid,
            status: RunStatus::Training,
            check: None,
            last_check: None,
            best: None,
            returned: None,
            solved: None,
            compute_ms: 0.0,
            wall_ms: 0.0,
            started_ms: now_ms,
            imported: None,
        }
    }
    pub fn episodes(&self) -> usize {
        self.agent.episodes().len()
    }
    pub fn steps(&self) -> u64 {
        self.agent.steps()
    }
    /// A check is being played.
    pub fn checking(&self) -> Option<usize> {
        self.check.as_ref().map(|c| c.scores.len())
    }

    /// The goal of a check: mean length ≥ 475 (cart-pole), catch rate ≥ 0.9.
    fn goal(&self) -> f64 {
        match self.agent.env() {
            Task::CartPole(c) => BALANCED_MEAN_LENGTH.min(c.params().max_steps as f64),
            _ => CATCH_GOAL,
        }
    }

    /// After an episode ended: a check when one is due, else the limit.
    fn episode_ended(&mut self) {
        let n = self.episodes();
        if self.settings.checks() && (n.is_multiple_of(CHECK_EVERY) || n >= self.settings.limit) {
            self.check = Some(Check {
                rng: LabRng::new(self.settings.seed ^ EVALUATION_SEED_SALT),
                scores: Vec::with_capacity(EVAL_EPISODES),
            });
        } else if n >= self.settings.limit {
            self.status = RunStatus::OutOfEpisodes;
        }
    }

    /// Plays one evaluation episode of the running check; decides it when
    /// the quick look falls short or all episodes are played.
    fn check_one(&mut self, now_ms: f64, compute_ms: f64) {
        let Some(check) = self.check.as_mut() else { return };
        let max = eval_steps(self.agent.env());
        let (ret, length) = self.agent.evaluate_one(&mut check.rng, max);
        let score = match self.agent.env() {
            Task::CartPole(_) => length as f64,
            _ => f64::from(u8::from(ret > 0.0)),
        };
        check.scores.push(score);
        let k = check.scores.len();
        let mean = check.scores.iter().sum::<f64>() / k as f64;
        let goal = self.goal();
        let decided = (k == QUICK_EVAL && mean < goal) || k >= EVAL_EPISODES;
        if !decided {
            return;
        }
        let passed = k >= EVAL_EPISODES && mean >= goal;
        self.check = None;
        let result = CheckResult {
            episode: self.episodes(),
            evaluated: k,
            score: mean,
            passed,
        };
        self.last_check = Some(result);
        Best::offer(&mut self.best, result, self.agent.network());
        if passed {
            self.status = RunStatus::Solved;
            self.solved = Some(Solved {
                episodes: self.episodes(),
                steps: self.steps(),
                wall_ms: now_ms - self.started_ms,
                compute_ms,
            });
        } else if self.episodes() >= self.settings.limit {
            self.status = RunStatus::OutOfEpisodes;
            self.keep_best();
        }
    }

    /// At the episode limit without meeting the goal: the network of the
    /// best check goes back into the agent (the last one may have forgotten
    /// what an earlier one knew), and the run says which episode it is from.
    fn keep_best(&mut self) {
        let Some(best) = self.best.as_ref() else { return };
        if best.check.episode == self.episodes() {
            return;
        }
        let (check, network) = (best.check, best.network.clone());
        if self.agent.set_network(network).is_ok() {
            self.returned = Some(ReturnedNetwork {
                reason: Returned::BestCheck,
                episode: check.episode,
                check: Some(check),
            });
        }
    }

    /// Continues a stopped run (under the current limit).
    fn resume(&mut self, settings: &DeepSettings, now_ms: f64) {
        self.settings.limit = settings.limit;
        self.settings.stop_when_solved = settings.stop_when_solved;
        self.status = RunStatus::Training;
        self.started_ms = now_ms - self.wall_ms;
        if self.check.is_none() && self.episodes() >= self.settings.limit {
            self.status = RunStatus::OutOfEpisodes;
        }
    }
}

/// How a watched episode ended.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum WatchEnd {
    /// A terminal state: the pole fell or the cart left the track, the ball
    /// reached the bottom, a terminal cell.
    Terminated,
    /// Cut off at the step limit (the cart-pole: balanced to the end).
    Truncated,
}

/// The greedy agent being watched, one step at a time, with the network as
/// it is at each step (so it improves while training runs).
#[derive(Debug, Clone)]
pub struct Watch {
    pub task: Task,
    rng: LabRng,
    observation: Vec<f64>,
    pub steps: usize,
    pub total_reward: f64,
    /// The action taken on the last step.
    pub action: Option<usize>,
    /// The gridworld cell before the last step.
    pub previous_cell: Option<usize>,
    pub end: Option<WatchEnd>,
    /// Episodes watched (the current one included).
    pub episodes: usize,
    held_ms: f64,
    debt: f64,
}

impl Watch {
    fn new(mut task: Task, mut rng: LabRng) -> Watch {
        task.reset(&mut rng);
        let mut observation = vec![0.0; task.observation_size()];
        task.observe(&mut observation);
        Watch {
            task,
            rng,
            observation,
            steps: 0,
            total_reward: 0.0,
            action: None,
            previous_cell: None,
            end: None,
            episodes: 1,
            held_ms: 0.0,
            debt: 0.0,
        }
    }
    /// φ of the watched state.
    pub fn observation(&self) -> &[f64] {
        &self.observation
    }
    fn rate(&self) -> f64 {
        match &self.task {
            Task::CartPole(c) => 1.0 / c.params().tau,
            Task::Catch(_) => CATCH_WATCH_RATE,
            Task::Grid(_) => GRID_WATCH_RATE,
        }
    }
    fn next_episode(&mut self) {
        self.task.reset(&mut self.rng);
        self.task.observe(&mut self.observation);
        self.steps = 0;
        self.total_reward = 0.0;
        self.action = None;
        self.previous_cell = None;
        self.end = None;
        self.episodes += 1;
        self.held_ms = 0.0;
        self.debt = 0.0;
    }
    /// Advances real time `dt` ms under `agent`'s greedy policy; true when
    /// something changed.
    fn advance(&mut self, agent: &DeepAgent, dt: f64) -> bool {
        if self.end.is_some() {
            self.held_ms += dt;
            if self.held_ms >= HOLD_MS {
                self.next_episode();
                return true;
            }
            return false;
        }
        self.debt += dt / 1000.0 * self.rate();
        let n = (self.debt + 1e-9).floor().clamp(0.0, 100.0) as usize;
        self.debt -= n as f64;
        for _ in 0..n {
            let a = agent.greedy(&self.observation);
            if let Task::Grid(g) = &self.task {
                self.previous_cell = Some(g.cell());
            }
            let out = self.task.step(a, &mut self.rng);
            self.task.observe(&mut self.observation);
            self.steps += 1;
            self.total_reward += out.reward;
            self.action = Some(a);
            if out.done() {
                self.end = Some(if out.terminated {
                    WatchEnd::Terminated
                } else {
                    WatchEnd::Truncated
                });
                break;
            }
        }
        n > 0
    }
}

/// A Q table loaded from a file, shown beside the network's.
#[derive(Debug, Clone, PartialEq)]
pub struct ImportedQ {
    pub name: String,
    pub values: Rc<GridValues>,
}

/// What the view draws, recomputed at most every [`PICTURE_PERIOD_MS`]
/// while training (and at once after any other change).
#[derive(Debug, Clone, Default)]
pub struct Snapshot {
    pub curves: Rc<Curves>,
    /// The cart-pole's replay memory.
    pub scatter: Option<Rc<ReplayScatter>>,
    /// The gridworld's or Catch's replay memory.
    pub heat: Option<Rc<ReplayHeat>>,
    /// The last minibatch's TD errors.
    pub td_errors: Option<Rc<Histogram>>,
    /// Its loss and ‖∇‖, the gradient steps and the syncs so far.
    pub batch_loss: Option<f64>,
    pub gradient_norm: Option<f64>,
    pub gradient_steps: u64,
    /// The cart-pole's Q (or π) over (θ, θ̇) at x = ẋ = 0.
    pub phase: Option<Rc<PhasePicture>>,
    /// The network's Q per gridworld cell.
    pub grid: Option<Rc<GridValues>>,
    /// |W| per layer.
    pub layers: Rc<Vec<LayerMagnitudes>>,
    /// Page time it was taken.
    pub at_ms: f64,
}

/// Everything the page can ask for.
#[derive(Debug, Clone, PartialEq)]
pub enum DeepMsg {
    /// The Plan view's layout (whenever the view is shown or it changes).
    Layout(Rc<Gridworld>),
    /// Start over on the Plan view's newer layout.
    UseNewLayout,
    SetTask(TaskKind),
    SetMethod(DeepMethod),
    SetFeatures(Features),
    Set(DeepField, f64),
    Toggle(DeepToggle, bool),
    SetSeed(u64),
    SetLimit(usize),
    /// Environment steps per second (∞: as fast as the budget allows).
    SetSpeed(f64),
    /// Back to the defaults of the task and method.
    ResetSettings,
    /// A typed value was refused (the widget's message).
    Invalid(Text),
    Train,
    Stop,
    /// Forget the run.
    Reset,
    Watch,
    StopWatching,
    /// A network file was chosen.
    ImportNetwork {
        name: String,
        text: String,
    },
    /// A Q-table file was chosen (gridworld).
    ImportQTable {
        name: String,
        text: String,
    },
    /// Compare with value iteration again.
    ClearImportedQ,
    /// A file could not be read or written.
    FileError {
        name: String,
        reason: String,
    },
}

/// The view's state.
#[derive(Debug, Clone)]
pub struct DeepLab {
    pub settings: DeepSettings,
    grid: Option<Rc<Gridworld>>,
    pending: Option<Rc<Gridworld>>,
    /// Value iteration's Q on `grid`.
    truth: Option<Rc<GridValues>>,
    pub imported_q: Option<ImportedQ>,
    pub run: Option<Run>,
    pub watch: Option<Watch>,
    pub notice: Option<Notice>,
    pub speed: f64,
    debt: f64,
    last_frame_ms: Option<f64>,
    watch_rng: LabRng,
    snapshot: Snapshot,
    snapshot_due: bool,
    /// Bumped on every change (the watched animation included).
    pub version: u64,
    /// Bumped when the snapshot is retaken.
    pub picture_version: u64,
    /// Bumped when the watched agent moves, starts or stops.
    pub watch_version: u64,
}

impl Default for DeepLab {
    fn default() -> Self {
        DeepLab::new()
    }
}

impl DeepLab {
    pub fn new() -> DeepLab {
        DeepLab {
            settings: DeepSettings::defaults(TaskKind::CartPole, DeepMethod::Dqn, None),
            grid: None,
            pending: None,
            truth: None,
            imported_q: None,
            run: None,
            watch: None,
            notice: None,
            speed: f64::INFINITY,
            debt: 0.0,
            last_frame_ms: None,
            watch_rng: LabRng::new(WATCH_SALT),
            snapshot: Snapshot::default(),
            snapshot_due: true,
            version: 0,
            picture_version: 0,
            watch_version: 0,
        }
    }

    /// The layout a gridworld run uses.
    pub fn grid(&self) -> Option<&Rc<Gridworld>> {
        self.grid.as_ref()
    }
    /// The Plan view's newer layout, while a gridworld run keeps an older one.
    pub fn pending_layout(&self) -> Option<&Rc<Gridworld>> {
        self.pending.as_ref()
    }
    /// Value iteration's Q on the layout (the tabular answer).
    pub fn truth(&self) -> Option<&Rc<GridValues>> {
        self.truth.as_ref()
    }
    /// What the view draws.
    pub fn snapshot(&self) -> &Snapshot {
        &self.snapshot
    }

    pub fn training(&self) -> bool {
        self.run.as_ref().is_some_and(|r| r.status == RunStatus::Training)
    }

    /// The run belongs to other settings (Train starts a new one).
    pub fn stale(&self) -> bool {
        self.run
            .as_ref()
            .is_some_and(|r| !r.settings.same_learner(&self.settings))
    }

    /// The run's network as a file (`rl-lab-network` JSON).
    pub fn network_json(&self) -> Option<String> {
        self.run.as_ref().map(|r| r.agent.network().to_json())
    }
    /// The file name a download of it gets.
    pub fn network_file_name(&self) -> String {
        let s = self.run.as_ref().map_or(&self.settings, |r| &r.settings);
        format!("rl-lab-{}-{}-network.json", s.method.id(), s.task.id())
    }
    /// The network's Q per gridworld cell as an `rl-lab-q-table` file.
    pub fn q_table_json(&self) -> Option<String> {
        let run = self.run.as_ref()?;
        let Task::Grid(task) = run.agent.env() else { return None };
        let dqn = run.agent.dqn()?;
        let q = task.q_table(|obs| dqn.q_values(obs));
        Some(QTable::from_cells(task.env().rows(), task.env().cols(), &q).to_json())
    }
    pub fn q_table_file_name(&self) -> String {
        q_table_file_name("dqn", self.grid.as_ref().map_or("", |g| g.name()))
    }

    /// The greedy agent's outputs (Q or π) at the watched state, or at
    /// `observation` when nothing is watched.
    pub fn outputs_at(&self, observation: &[f64]) -> Option<Vec<f64>> {
        self.run.as_ref().map(|r| r.agent.outputs(observation))
    }

    /// The Catch screen to show: the watched game, else a ball at the top
    /// of the middle column; with the network's outputs and its choice.
    pub fn catch_frame(&self) -> Option<CatchFrame> {
        if self.settings.task != TaskKind::Catch && self.run.as_ref().is_none_or(|r| r.settings.task != TaskKind::Catch)
        {
            return None;
        }
        let game = match self.watch.as_ref().map(|w| &w.task) {
            Some(Task::Catch(c)) => *c,
            _ => Catch::new(),
        };
        let screen = game.screen();
        let outputs = self.outputs_at(&screen);
        Some(CatchFrame {
            ball_row: game.ball_row,
            ball_col: game.ball_col,
            paddle_col: game.paddle_col,
            chosen: outputs.as_ref().map(|o| super::arg_max(o)),
            outputs,
            last_action: self.watch.as_ref().and_then(|w| w.action),
        })
    }

    /// Catch: the greedy move (0 left, 1 stay, 2 right) with the ball in row
    /// `ball_row`, for every paddle column (rows of the table) and ball
    /// column (its columns); `None` without a Catch run.
    pub fn catch_policy(&self, ball_row: usize) -> Option<Vec<Vec<usize>>> {
        let run = self.run.as_ref().filter(|r| r.settings.task == TaskKind::Catch)?;
        Some(
            (0..catch::COLUMNS)
                .map(|paddle| {
                    (0..catch::COLUMNS)
                        .map(|ball| run.agent.greedy(&Catch::screen_of(ball_row, ball, paddle)))
                        .collect()
                })
                .collect(),
        )
    }

    /// The status line of the run.
    pub fn status(&self) -> Text {
        let Some(r) = &self.run else {
            return Text::new("deep-status-idle");
        };
        let seconds = r.wall_ms / 1000.0;
        match r.status {
            RunStatus::Training => match r.checking() {
                Some(done) => Text::new("deep-status-checking")
                    .arg("episodes", r.episodes())
                    .arg("done", done)
                    .arg("total", EVAL_EPISODES),
                None => Text::new("deep-status-training")
                    .arg("episodes", r.episodes())
                    .arg("steps", r.steps())
                    .num("seconds", seconds, 1),
            },
            RunStatus::Stopped => Text::new("deep-status-stopped")
                .arg("episodes", r.episodes())
                .arg("steps", r.steps()),
            RunStatus::Solved => {
                let s = r.solved.unwrap_or(Solved {
                    episodes: r.episodes(),
                    steps: r.steps(),
                    wall_ms: r.wall_ms,
                    compute_ms: r.compute_ms,
                });
                // The measured result of the passing check, beside the goal.
                let measured = r.last_check.filter(|c| c.passed);
                let score = measured.map_or(r.goal(), |c| c.score);
                let evaluated = measured.map_or(EVAL_EPISODES, |c| c.evaluated);
                let text = match r.settings.task {
                    TaskKind::CartPole => {
                        Text::new("deep-status-balanced")
                            .num("mean", score, 1)
                            .num("goal", r.goal(), 0)
                    }
                    _ => {
                        Text::new("deep-status-solved")
                            .num("rate", score * 100.0, 0)
                            .num("goal", CATCH_GOAL * 100.0, 0)
                    }
                };
                text.arg("evaluated", evaluated)
                    .arg("episodes", s.episodes)
                    .arg("steps", s.steps)
                    .num("seconds", s.wall_ms / 1000.0, 1)
            }
            RunStatus::OutOfEpisodes => match r.settings.task {
                TaskKind::Gridworld => Text::new("deep-status-done")
                    .arg("episodes", r.episodes())
                    .arg("steps", r.steps()),
                _ => match r.returned.and_then(|n| n.check) {
                    // The network kept is an earlier one: say which.
                    Some(c) => match r.settings.task {
                        TaskKind::CartPole => Text::new("deep-status-limit-best-cartpole")
                            .num("mean", c.score, 1)
                            .num("goal", r.goal(), 0),
                        _ => Text::new("deep-status-limit-best-catch")
                            .num("rate", c.score * 100.0, 0)
                            .num("goal", CATCH_GOAL * 100.0, 0),
                    }
                    .arg("episodes", r.episodes())
                    .arg("episode", c.episode)
                    .arg("evaluated", c.evaluated),
                    None => Text::new("deep-status-limit").arg("episodes", r.episodes()),
                },
            },
        }
    }

    /// The replay panel's note: the DQN target the run computes, y = r at
    /// a terminal φ′ and otherwise r + γ max_a′ Q(φ′, a′; θ⁻), or with
    /// Double DQN r + γ Q(φ′, argmax_a′ Q(φ′, a′; θ); θ⁻).
    pub fn replay_note(&self) -> Text {
        let double = self
            .run
            .as_ref()
            .map_or(self.settings.dqn.double, |r| r.settings.dqn.double);
        Text::new(if double {
            "deep-replay-note-double"
        } else {
            "deep-replay-note"
        })
    }

    /// The last check, in words.
    pub fn check_text(&self) -> Option<Text> {
        let r = self.run.as_ref()?;
        let c = r.last_check?;
        Some(match r.settings.task {
            TaskKind::CartPole => Text::new("deep-check-cartpole")
                .arg("episode", c.episode)
                .arg("evaluated", c.evaluated)
                .num("mean", c.score, 1),
            _ => Text::new("deep-check-catch")
                .arg("episode", c.episode)
                .arg("evaluated", c.evaluated)
                .num("rate", c.score * 100.0, 0),
        })
    }

    fn set_notice(&mut self, n: Notice) {
        self.notice = Some(n);
    }

    /// Drops the run and what shows it.
    fn drop_run(&mut self) {
        self.run = None;
        self.watch = None;
        self.snapshot_due = true;
    }

    /// The settings of another task or method: the run belongs to the old ones.
    fn switch(&mut self, task: TaskKind, method: DeepMethod) {
        let seed = self.settings.seed;
        let features = self.settings.features;
        let random_start = self.settings.random_start;
        self.settings = DeepSettings::defaults(task, method, self.grid.as_deref());
        self.settings.seed = seed;
        self.settings.features = features;
        self.settings.random_start = random_start;
        if self
            .run
            .as_ref()
            .is_some_and(|r| r.settings.task != task || r.settings.method != self.settings.method)
        {
            self.drop_run();
        }
        self.imported_q = None;
    }

    fn layout(&mut self, grid: Rc<Gridworld>) {
        let same = self.grid.as_ref().is_some_and(|g| Rc::ptr_eq(g, &grid) || **g == *grid);
        if same {
            self.pending = None;
            return;
        }
        let grid_run = self
            .run
            .as_ref()
            .is_some_and(|r| r.settings.task == TaskKind::Gridworld && r.episodes() > 0);
        if self.grid.is_some() && grid_run {
            self.pending = Some(grid);
        } else {
            self.use_layout(grid);
        }
    }

    fn use_layout(&mut self, grid: Rc<Gridworld>) {
        let model = grid.model();
        let solution = solve::value_iteration::solve(
            &model,
            SweepMode::Synchronous,
            &Stopping {
                tolerance: 1e-10,
                ..Stopping::default()
            },
        );
        let env = GridEnv::new(&grid);
        let q = (0..grid.cells().len())
            .map(|s| env.is_open(s).then(|| model.q_all(s, &solution.utility)))
            .collect();
        // Q* only where value iteration converged: the last sweep of a run
        // that never ends (γ = 1 with a reward for staying) is no Q*.
        self.truth = solution.converged().then(|| Rc::new(GridValues::of(&env, q)));
        self.pending = None;
        self.imported_q = None;
        if self.settings.task == TaskKind::Gridworld {
            // The layout's γ and size set the defaults.
            let keep = self.settings.clone();
            let d = DeepSettings::defaults(TaskKind::Gridworld, DeepMethod::Dqn, Some(&grid));
            self.settings.dqn.discount = d.dqn.discount;
            self.settings.dqn.replay_capacity = keep.dqn.replay_capacity.min(d.dqn.replay_capacity);
            if self
                .run
                .as_ref()
                .is_some_and(|r| r.settings.task == TaskKind::Gridworld)
            {
                self.drop_run();
            }
        }
        self.grid = Some(grid);
        self.snapshot_due = true;
    }

    fn set_field(&mut self, field: DeepField, v: f64) {
        let spec = field.spec();
        if !spec.admits(v) {
            self.set_notice(Notice::error(
                Text::new("deep-setting-out-of-range")
                    .arg("name", Text::new(field.label()))
                    .short("value", v)
                    .arg("range", spec.describe()),
            ));
            return;
        }
        let mut s = self.settings.clone();
        field.set(&mut s, v);
        if let Err(e) = self.check_settings(&s) {
            self.set_notice(Notice::error(e));
            return;
        }
        self.settings = s;
        self.notice = None;
    }

    /// Settings the learner would refuse, in the user's words.
    fn check_settings(&self, s: &DeepSettings) -> Result<(), Text> {
        let valid = match s.method {
            DeepMethod::Dqn => s.dqn.validate(),
            DeepMethod::Reinforce => s.reinforce.validate(),
        };
        valid.map_err(|e| Text::new("deep-setting-refused").arg("reason", e.to_string()))?;
        if s.method == DeepMethod::Dqn {
            let inputs = match s.task {
                TaskKind::CartPole => 4,
                TaskKind::Catch => catch::PIXELS,
                TaskKind::Gridworld => match s.features {
                    Features::OneHot => self.grid.as_ref().map_or(12, |g| g.cells().len()),
                    Features::Coordinates => 2,
                },
            };
            if s.dqn.replay_capacity.saturating_mul(inputs) > MAX_REPLAY_NUMBERS {
                return Err(Text::new("deep-replay-too-big")
                    .arg("capacity", s.dqn.replay_capacity)
                    .arg("inputs", inputs)
                    .arg("max", MAX_REPLAY_NUMBERS / inputs));
            }
        }
        Ok(())
    }

    fn train(&mut self, now_ms: f64) {
        self.notice = None;
        if let Some(r) = self.run.as_mut() {
            let resumable = r.settings.same_learner(&self.settings)
                && (r.status == RunStatus::Stopped
                    || (r.status == RunStatus::OutOfEpisodes && r.episodes() < self.settings.limit));
            if resumable {
                r.resume(&self.settings, now_ms);
                return;
            }
            if r.status == RunStatus::Training {
                return;
            }
        }
        match self.fresh_run(now_ms) {
            Ok(run) => {
                self.run = Some(run);
                self.watch = None;
                self.snapshot_due = true;
            }
            Err(e) => self.set_notice(Notice::error(e)),
        }
    }

    fn fresh_run(&self, now_ms: f64) -> Result<Run, Text> {
        self.check_settings(&self.settings)?;
        let grid = (self.settings.task == TaskKind::Gridworld)
            .then(|| self.grid.clone())
            .flatten();
        let agent = DeepAgent::new(&self.settings, grid.as_deref())
            .map_err(|e| Text::new("deep-setting-refused").arg("reason", e.to_string()))?;
        Ok(Run::new(agent, self.settings.clone(), grid, now_ms))
    }

    fn import_network(&mut self, name: String, text: &str, now_ms: f64) {
        let network = match Network::from_json(text) {
            Ok(n) => n,
            Err(e) => {
                self.set_notice(Notice::error(network_error(&name, &e)));
                return;
            }
        };
        // Into the run of these settings, or a new (stopped) one.
        let mut run = match self.run.take() {
            Some(r) if r.settings.same_learner(&self.settings) => r,
            other => match self.fresh_run(now_ms) {
                Ok(r) => {
                    self.watch = None;
                    r
                }
                Err(e) => {
                    self.run = other;
                    self.set_notice(Notice::error(e));
                    return;
                }
            },
        };
        let sizes = network
            .sizes()
            .iter()
            .map(|s| s.to_string())
            .collect::<Vec<_>>()
            .join(" → ");
        match run.agent.set_network(network) {
            Ok(()) => {
                // Another network: what the checks found was of the old one.
                if matches!(run.status, RunStatus::Training | RunStatus::Solved) {
                    run.status = RunStatus::Stopped;
                }
                run.check = None;
                run.last_check = None;
                run.solved = None;
                run.best = None;
                run.returned = None;
                run.imported = Some(name.clone());
                self.set_notice(Notice::info(
                    Text::new("deep-import-network-done")
                        .arg("file", Text::verbatim(name))
                        .arg("sizes", sizes),
                ));
            }
            Err(DeepError::NetworkShape {
                got_inputs,
                got_outputs,
                inputs,
                outputs,
            }) => self.set_notice(Notice::error(
                Text::new("deep-import-network-shape")
                    .arg("file", Text::verbatim(name))
                    .arg("got_inputs", got_inputs)
                    .arg("got_outputs", got_outputs)
                    .arg("inputs", inputs)
                    .arg("outputs", outputs),
            )),
            Err(DeepError::Network(e)) => self.set_notice(Notice::error(network_error(&name, &e))),
            Err(e) => self.set_notice(Notice::error(
                Text::new("deep-import-failed")
                    .arg("file", Text::verbatim(name))
                    .arg("reason", e.to_string()),
            )),
        }
        self.run = Some(run);
        self.snapshot_due = true;
    }

    fn import_q_table(&mut self, name: String, text: &str) {
        let Some(grid) = self.grid.clone() else { return };
        let table = QTable::from_json(text).and_then(|t| t.check_layout(&grid).map(|()| t));
        match table {
            Ok(t) => {
                let env = GridEnv::new(&grid);
                self.imported_q = Some(ImportedQ {
                    name: name.clone(),
                    values: Rc::new(GridValues::of(&env, t.cells())),
                });
                self.set_notice(Notice::info(
                    Text::new("deep-import-q-done").arg("file", Text::verbatim(name)),
                ));
            }
            Err(e) => self.set_notice(Notice::error(q_table_error(&name, &e))),
        }
    }

    fn handle(&mut self, msg: DeepMsg, now_ms: f64) {
        self.version += 1;
        self.watch_version += 1;
        match msg {
            DeepMsg::Layout(g) => self.layout(g),
            DeepMsg::UseNewLayout => {
                if let Some(g) = self.pending.take() {
                    self.drop_run();
                    self.use_layout(g);
                }
            }
            DeepMsg::SetTask(t) => {
                if t != self.settings.task {
                    self.switch(t, self.settings.method);
                }
            }
            DeepMsg::SetMethod(m) => {
                if !m.offered(self.settings.task) {
                    self.set_notice(Notice::error(Text::new("deep-method-not-offered")));
                } else if m != self.settings.method {
                    self.switch(self.settings.task, m);
                }
            }
            DeepMsg::SetFeatures(f) => {
                self.settings.features = f;
                if let Err(e) = self.check_settings(&self.settings) {
                    self.set_notice(Notice::error(e));
                }
            }
            DeepMsg::Set(field, v) => self.set_field(field, v),
            DeepMsg::Toggle(t, on) => {
                let mut s = self.settings.clone();
                t.set(&mut s, on);
                self.settings = s;
                if let Some(r) = self.run.as_mut() {
                    // The stopping rule applies to the running run at once.
                    if t == DeepToggle::StopWhenSolved && r.settings.same_learner(&self.settings) {
                        r.settings.stop_when_solved = on;
                    }
                }
            }
            DeepMsg::SetSeed(s) => self.settings.seed = s,
            DeepMsg::SetLimit(n) => {
                if n == 0 {
                    self.set_notice(Notice::error(Text::new("deep-limit-zero")));
                } else {
                    self.settings.limit = n;
                    if let Some(r) = self.run.as_mut().filter(|r| r.status == RunStatus::Training) {
                        r.settings.limit = n;
                        if r.check.is_none() && r.episodes() >= n {
                            r.status = RunStatus::OutOfEpisodes;
                        }
                    }
                }
            }
            DeepMsg::SetSpeed(s) => {
                if s > 0.0 && !s.is_nan() {
                    self.speed = s;
                    self.debt = 0.0;
                }
            }
            DeepMsg::ResetSettings => {
                let (task, method, seed) = (self.settings.task, self.settings.method, self.settings.seed);
                self.settings = DeepSettings::defaults(task, method, self.grid.as_deref());
                self.settings.seed = seed;
                self.notice = None;
            }
            DeepMsg::Invalid(text) => self.set_notice(Notice::error(text)),
            DeepMsg::Train => self.train(now_ms),
            DeepMsg::Stop => {
                if let Some(r) = self.run.as_mut().filter(|r| r.status == RunStatus::Training) {
                    r.status = RunStatus::Stopped;
                    r.wall_ms = now_ms - r.started_ms;
                }
                self.snapshot_due = true;
            }
            DeepMsg::Reset => {
                self.drop_run();
                self.notice = None;
            }
            DeepMsg::Watch => {
                if let Some(r) = &self.run {
                    let seed = rand::RngCore::next_u64(&mut self.watch_rng);
                    self.watch = Some(Watch::new(r.agent.env().clone(), LabRng::new(seed)));
                }
            }
            DeepMsg::StopWatching => self.watch = None,
            DeepMsg::ImportNetwork { name, text } => self.import_network(name, &text, now_ms),
            DeepMsg::ImportQTable { name, text } => self.import_q_table(name, &text),
            DeepMsg::ClearImportedQ => self.imported_q = None,
            DeepMsg::FileError { name, reason } => self.set_notice(Notice::error(
                Text::new("deep-file-unreadable")
                    .arg("file", Text::verbatim(name))
                    .arg("reason", reason),
            )),
        }
        self.snapshot_due = true;
    }

    /// Retakes the snapshot of what the view draws.
    fn take_snapshot(&mut self, now_ms: f64) {
        self.snapshot_due = false;
        self.picture_version += 1;
        let Some(r) = &self.run else {
            self.snapshot = Snapshot {
                at_ms: now_ms,
                ..Snapshot::default()
            };
            return;
        };
        let agent = &r.agent;
        let (syncs, batch) = match agent.dqn() {
            Some(d) => (d.target_syncs(), d.last_batch()),
            None => (&[][..], None),
        };
        let mut shot = Snapshot {
            curves: Rc::new(Curves::of(agent.episodes(), syncs)),
            layers: Rc::new(agent.network().magnitudes()),
            at_ms: now_ms,
            ..Snapshot::default()
        };
        if let Some(d) = agent.dqn() {
            shot.td_errors = batch.map(|b| Rc::new(Histogram::symmetric(&b.td_errors, TD_BINS)));
            shot.batch_loss = batch.map(|b| b.loss);
            shot.gradient_norm = batch.map(|b| b.gradient_norm);
            shot.gradient_steps = d.gradient_steps();
            match d.env() {
                Task::CartPole(c) => {
                    shot.scatter = Some(Rc::new(ReplayScatter::of(
                        d.replay(),
                        batch,
                        c.params().theta_threshold,
                        SCATTER_POINTS,
                    )))
                }
                Task::Catch(_) => {
                    shot.heat = Some(Rc::new(ReplayHeat::of_screens(
                        d.replay(),
                        batch,
                        catch::ROWS,
                        catch::COLUMNS,
                    )))
                }
                Task::Grid(g) => shot.heat = Some(Rc::new(ReplayHeat::of_cells(d.replay(), batch, g))),
            }
        }
        match agent.env() {
            Task::CartPole(c) => {
                shot.phase = Some(Rc::new(c.phase_picture(
                    PHASE_CELLS,
                    PHASE_CELLS,
                    PHASE_THETA_DOT_LIMIT,
                    |phi| agent.outputs(phi),
                )))
            }
            Task::Grid(g) => {
                if let Some(d) = agent.dqn() {
                    let q = g.q_table(|obs| d.q_values(obs));
                    shot.grid = Some(Rc::new(GridValues::of(g.env(), q)));
                }
            }
            Task::Catch(_) => {}
        }
        self.snapshot = shot;
    }

    /// One frame: the watched agent, the pictures when due, then training
    /// for the rest of the budget.
    fn advance(&mut self, now_ms: f64, clock: &dyn Fn() -> f64) -> bool {
        let dt = match self.last_frame_ms {
            Some(t) => (now_ms - t).clamp(0.0, 100.0),
            None => 0.0,
        };
        self.last_frame_ms = Some(now_ms);
        let t0 = clock();
        let mut changed = false;
        if let (Some(w), Some(r)) = (self.watch.as_mut(), self.run.as_ref()) {
            if w.advance(&r.agent, dt) {
                self.watch_version += 1;
                changed = true;
            }
        }
        let training = self.training();
        if self.snapshot_due || (training && now_ms - self.snapshot.at_ms >= PICTURE_PERIOD_MS) {
            self.take_snapshot(now_ms);
            changed = true;
        }
        if training {
            self.train_frame(now_ms, dt, t0, clock);
            if !self.training() {
                // The run ended: the final pictures at once.
                self.take_snapshot(now_ms);
                changed = true;
            }
            // Otherwise the page shows the run's progress with the next
            // snapshot: no re-render (and no repaint) in every frame.
        }
        if changed {
            self.version += 1;
        }
        changed
    }

    fn train_frame(&mut self, now_ms: f64, dt: f64, t0: f64, clock: &dyn Fn() -> f64) {
        let finite = self.speed.is_finite();
        if finite {
            // At most a tenth of a second's worth owed (no burst after a pause).
            self.debt = (self.debt + dt / 1000.0 * self.speed).min(self.speed * 0.1 + 1.0);
        }
        let Some(run) = self.run.as_mut() else { return };
        let start = clock();
        loop {
            if run.status != RunStatus::Training {
                break;
            }
            if run.check.is_some() {
                let compute = run.compute_ms + (clock() - start);
                run.check_one(now_ms + (clock() - t0), compute);
            } else {
                if finite && self.debt < 1.0 {
                    break;
                }
                let (steps, ended) = run.agent.train_unit();
                if finite {
                    self.debt -= steps as f64;
                }
                if ended {
                    run.episode_ended();
                }
            }
            if clock() - t0 >= TRAIN_BUDGET_MS {
                break;
            }
        }
        run.compute_ms += clock() - start;
        run.wall_ms = now_ms - run.started_ms;
        if let Some(s) = run.solved.filter(|_| run.status == RunStatus::Solved) {
            run.wall_ms = s.wall_ms;
        }
    }
}

impl Lab for DeepLab {
    type Msg = DeepMsg;

    fn apply(&mut self, msg: DeepMsg, now_ms: f64) {
        let was_busy = self.busy();
        self.handle(msg, now_ms);
        if !was_busy {
            // The frame loop starts again: real time counts from its first frame.
            self.last_frame_ms = None;
        }
    }

    /// Training, a watched agent, or pictures to retake.
    fn busy(&self) -> bool {
        self.training() || self.watch.is_some() || self.snapshot_due
    }

    fn frame(&mut self, now_ms: f64, clock: &dyn Fn() -> f64) -> bool {
        self.advance(now_ms, clock)
    }
}

/// The Catch screen the view shows.
#[derive(Debug, Clone, PartialEq)]
pub struct CatchFrame {
    pub ball_row: usize,
    pub ball_col: usize,
    pub paddle_col: usize,
    /// Q(s, ·) or π(·|s) of the screen (none before a run exists).
    pub outputs: Option<Vec<f64>>,
    /// argmax of the outputs.
    pub chosen: Option<usize>,
    /// The move made on the watched game's last step.
    pub last_action: Option<usize>,
}

/// A network file's error in the user's words, with where it is.
fn network_error(file: &str, e: &NnError) -> Text {
    let f = || Text::verbatim(file.to_string());
    match e {
        NnError::Json(detail) => Text::new("deep-import-not-json")
            .arg("file", f())
            .arg("detail", detail.clone()),
        NnError::Format(found) => Text::new("deep-import-not-network")
            .arg("file", f())
            .arg("found", found.clone()),
        NnError::Version(v) => Text::new("deep-import-version")
            .arg("file", f())
            .arg("version", u64::from(*v)),
        NnError::Layer { layer, what } => Text::new("deep-import-layer")
            .arg("file", f())
            .arg("layer", layer + 1)
            .arg("detail", what.clone()),
        other => Text::new("deep-import-failed")
            .arg("file", f())
            .arg("reason", other.to_string()),
    }
}

/// A Q-table file's error in the user's words, with where it is.
fn q_table_error(file: &str, e: &QTableError) -> Text {
    e.text(file)
}

#[cfg(test)]
mod tests;
