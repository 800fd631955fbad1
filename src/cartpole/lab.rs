//! The Cart-pole view's state ([`CartpoleLab`]) and every change to it: the
//! simulation being animated (played by the student or by a learner's greedy
//! policy), the physics parameters, the student's recorded play, and up to
//! two [`TrainingRun`]s that advance in chunks between animation frames.
//!
//! **The training protocol** ([`TrainingRun`], also used by
//! `examples/cartpole_learning.rs` and the tests): train [`CHUNK`] episodes,
//! then run the greedy policy on the same [`EVAL_EPISODES`] random starts
//! (`LabRng::new(seed ^ EVALUATION_SEED_SALT)`); the run is solved when every
//! evaluation episode reaches the step limit, and out of episodes at its
//! limit. Behaviour cloning of the student's play is one fit, the same
//! evaluation, and the search for where the clone fails: the first failing
//! evaluation episode and how far its last state lies from anything recorded.
//!
//! No clock is read here: the time comes in with each message and frame, so
//! [`CartpoleLab::apply`] and [`CartpoleLab::frame`] are plain state transitions.

use crate::cartpole::imitation::{self, ClonedPolicy, CloningConfig};
use crate::cartpole::{
    physics, Action, AnyLearner, Evaluation, Integrator, Learner, LearnerKind, Params, RewardMode, State,
    EVALUATION_SEED_SALT,
};
use crate::lab::Lab;
use crate::number::shown;
use crate::rng::LabRng;

/// Episodes per training chunk; the greedy policy is evaluated after each
/// chunk on the same 100 starts (`LabRng::new(seed ^ EVALUATION_SEED_SALT)`),
/// exactly as `examples/cartpole_learning.rs` does with `chunk=10`.
pub const CHUNK: usize = 10;
/// Evaluation episodes after each chunk.
pub const EVAL_EPISODES: usize = 100;
/// Milliseconds of training per animation frame (shared by the runs).
pub const TRAIN_BUDGET_MS: f64 = 12.0;
/// The step limit the page accepts (the core allows more, but a single
/// episode of millions of steps would freeze the page).
pub const MAX_UI_STEPS: usize = 100_000;
/// At most this many simulation steps per frame (fast forward).
const MAX_STEPS_PER_FRAME: usize = 2_000;
/// How long a finished episode stays on screen before Watch starts the next.
const HOLD_MS: f64 = 1_500.0;
/// The animation's own generator (start states of played and watched episodes).
const ANIMATION_SALT: u64 = 0xa417_2a7e;

/// The speeds offered: slow motion, real time, fast forward.
pub const SPEEDS: [f64; 7] = [0.1, 0.25, 0.5, 1.0, 2.0, 5.0, 20.0];

/// The learners the page offers.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum LabLearner {
    Boxes,
    Reinforce,
    FiniteDifference,
    /// Behaviour cloning of the student's recorded play.
    ImitationPlay,
    /// Behaviour cloning of the core's built-in demonstrator.
    ImitationDemo,
}

impl LabLearner {
    pub const ALL: [LabLearner; 5] = [
        LabLearner::Boxes,
        LabLearner::Reinforce,
        LabLearner::FiniteDifference,
        LabLearner::ImitationPlay,
        LabLearner::ImitationDemo,
    ];
    pub fn id(self) -> &'static str {
        match self {
            LabLearner::Boxes => "boxes",
            LabLearner::Reinforce => "reinforce",
            LabLearner::FiniteDifference => "finite-difference",
            LabLearner::ImitationPlay => "imitation-play",
            LabLearner::ImitationDemo => "imitation-demo",
        }
    }
    pub fn label(self) -> &'static str {
        match self {
            LabLearner::Boxes => "BOXES + Q-learning",
            LabLearner::Reinforce => "REINFORCE",
            LabLearner::FiniteDifference => "Finite-difference policy search",
            LabLearner::ImitationPlay => "Imitation: clone my play",
            LabLearner::ImitationDemo => "Imitation: clone the built-in controller",
        }
    }
    pub fn parse(id: &str) -> Option<LabLearner> {
        LabLearner::ALL.into_iter().find(|l| l.id() == id)
    }
}

/// How an animated episode ended.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum End {
    /// |θ| passed the angle limit.
    Fell,
    /// |x| passed the track limit.
    LeftTrack,
    /// The step limit was reached with the pole up.
    Limit,
}

/// Who pushes the cart in the animation.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Driver {
    /// The student, with ← / → (or the on-screen buttons).
    Play,
    /// The greedy policy of run slot 0 or 1.
    Watch(usize),
}

/// The animated episode.
#[derive(Debug, Clone, PartialEq)]
pub struct Sim {
    pub state: State,
    pub steps: usize,
    /// The push applied on the last step (None before the first).
    pub push: Option<Action>,
    pub end: Option<End>,
    /// (x, θ) at step 0, 1, …
    pub trace: Vec<(f64, f64)>,
    /// Milliseconds since the episode ended.
    held_ms: f64,
}

impl Sim {
    fn new(start: State) -> Sim {
        Sim {
            state: start,
            steps: 0,
            push: None,
            end: None,
            trace: vec![(start.x, start.theta)],
            held_ms: 0.0,
        }
    }
    /// One step under `a`; records the end when the episode is over.
    fn step(&mut self, p: &Params, a: Action) {
        if self.end.is_some() {
            return;
        }
        self.state = physics::step(p, self.state, a);
        self.steps += 1;
        self.push = Some(a);
        self.trace.push((self.state.x, self.state.theta));
        if p.failed(&self.state) {
            // NaN counts as fallen.
            self.end = Some(if self.state.x.abs() > p.x_threshold {
                End::LeftTrack
            } else {
                End::Fell
            });
        } else if self.steps >= p.max_steps {
            self.end = Some(End::Limit);
        }
    }
}

/// The policy a run has learnt.
#[derive(Debug, Clone, PartialEq)]
pub enum RunPolicy {
    Learner(Box<AnyLearner>),
    Clone(ClonedPolicy),
}

impl RunPolicy {
    pub fn action(&self, s: &State) -> Action {
        match self {
            RunPolicy::Learner(l) => l.greedy_action(s),
            RunPolicy::Clone(c) => c.action(s),
        }
    }
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum RunStatus {
    Training,
    Stopped,
    /// Every evaluation episode reached the step limit.
    Solved,
    /// The episode limit was reached first.
    OutOfEpisodes,
}

impl RunStatus {
    pub fn id(self) -> &'static str {
        match self {
            RunStatus::Training => "training",
            RunStatus::Stopped => "stopped",
            RunStatus::Solved => "solved",
            RunStatus::OutOfEpisodes => "out-of-episodes",
        }
    }
}

/// Where the clone of the student's play first failed among the evaluation starts.
#[derive(Debug, Clone, PartialEq)]
pub struct Failure {
    /// Which evaluation episode (0-based).
    pub episode: usize,
    pub start: State,
    /// The states the clone visited, the start first.
    pub trajectory: Vec<State>,
    /// The distance (in units of the state variables' spread in the play)
    /// from the failing state to the nearest recorded state.
    pub novelty: f64,
}

/// One training run.
#[derive(Debug, Clone, PartialEq)]
pub struct TrainingRun {
    pub kind: LabLearner,
    pub seed: u64,
    /// The parameters it trains on.
    pub params: Params,
    pub policy: RunPolicy,
    rng: LabRng,
    /// Length of every training episode.
    pub lengths: Vec<usize>,
    pub best: usize,
    pub limit: usize,
    /// Training episodes between evaluations ([`CHUNK`] on the page).
    pub chunk: usize,
    pub status: RunStatus,
    pub evaluation: Option<Evaluation>,
    /// (episodes, wall-clock ms from Train) when it was solved.
    pub solved: Option<(usize, f64)>,
    /// Milliseconds spent training and evaluating (the page's work, without
    /// the idle time between frames).
    pub compute_ms: f64,
    /// Milliseconds of that spent training (without the evaluations).
    pub train_ms: f64,
    /// The clock when Train was pressed (for the wall-clock time).
    started_ms: f64,
    /// Wall-clock ms of training so far (while Training).
    pub wall_ms: f64,
    /// Imitation of the student's play: where the clone fails.
    pub failure: Option<Failure>,
    /// Pairs the clone was fitted on.
    pub pairs: usize,
}

impl TrainingRun {
    pub fn episodes(&self) -> usize {
        self.lengths.len()
    }
    /// Mean length of the last 100 training episodes.
    pub fn recent_mean(&self) -> f64 {
        let tail = &self.lengths[self.lengths.len().saturating_sub(100)..];
        if tail.is_empty() {
            0.0
        } else {
            tail.iter().sum::<usize>() as f64 / tail.len() as f64
        }
    }
    pub fn q_table(&self) -> Option<&[[f64; 2]]> {
        match &self.policy {
            RunPolicy::Learner(l) => match l.as_ref() {
                AnyLearner::Boxes(b) => Some(b.q_table()),
                _ => None,
            },
            RunPolicy::Clone(_) => None,
        }
    }

    /// A run of `learner` from `seed` that stops at `limit` training episodes.
    pub fn new(learner: AnyLearner, seed: u64, limit: usize, now_ms: f64) -> TrainingRun {
        let kind = match learner.kind() {
            LearnerKind::Boxes => LabLearner::Boxes,
            LearnerKind::Reinforce => LabLearner::Reinforce,
            LearnerKind::FiniteDifference => LabLearner::FiniteDifference,
            LearnerKind::Imitation => LabLearner::ImitationDemo,
        };
        TrainingRun {
            kind,
            seed,
            params: *learner.params(),
            policy: RunPolicy::Learner(Box::new(learner)),
            rng: LabRng::new(seed),
            lengths: Vec::new(),
            best: 0,
            limit,
            chunk: CHUNK,
            status: RunStatus::Training,
            evaluation: None,
            solved: None,
            compute_ms: 0.0,
            train_ms: 0.0,
            started_ms: now_ms,
            wall_ms: 0.0,
            failure: None,
            pairs: 0,
        }
    }

    /// The same run evaluated after every `n` training episodes instead of
    /// [`CHUNK`].
    pub fn with_chunk(mut self, n: usize) -> TrainingRun {
        self.chunk = n.max(1);
        self
    }

    /// Behaviour cloning of the student's recorded play on `params`: one
    /// fit, the evaluation, and where the clone first fails.
    pub fn imitate(
        play: &[Vec<(State, Action)>],
        params: Params,
        seed: u64,
        now_ms: f64,
    ) -> Result<TrainingRun, String> {
        let pairs: Vec<(State, Action)> = play.iter().flatten().copied().collect();
        if pairs.is_empty() {
            return Err("Imitation: nothing recorded yet. Play a few episodes with ← and → first.".into());
        }
        let clone = imitation::fit(&pairs, &CloningConfig::default()).map_err(|e| format!("Imitation: {e}"))?;
        let lengths: Vec<usize> = play.iter().map(Vec::len).collect();
        let mut run = TrainingRun {
            kind: LabLearner::ImitationPlay,
            seed,
            params,
            policy: RunPolicy::Clone(ClonedPolicy::default()),
            rng: LabRng::new(seed),
            best: lengths.iter().copied().max().unwrap_or(0),
            lengths,
            limit: 0,
            chunk: CHUNK,
            status: RunStatus::Training,
            evaluation: None,
            solved: None,
            compute_ms: 0.0,
            train_ms: 0.0,
            started_ms: now_ms,
            wall_ms: 0.0,
            failure: None,
            pairs: pairs.len(),
        };
        run.limit = run.lengths.len();
        let mut rng = LabRng::new(seed ^ EVALUATION_SEED_SALT);
        let mut eval_lengths = Vec::with_capacity(EVAL_EPISODES);
        for episode in 0..EVAL_EPISODES {
            let start = params.sample_start(&mut rng);
            let r = clone.run(&params, start);
            eval_lengths.push(r.length);
            if r.terminated && run.failure.is_none() {
                let trajectory = clone.trajectory(&params, start);
                let last = *trajectory.last().unwrap_or(&start);
                run.failure = Some(Failure {
                    episode,
                    start,
                    novelty: novelty(&pairs, &last),
                    trajectory,
                });
            }
        }
        let eval = Evaluation::new(eval_lengths, params.max_steps);
        run.status = if eval.all_succeeded() {
            run.solved = Some((run.lengths.len(), 0.0));
            RunStatus::Solved
        } else {
            RunStatus::OutOfEpisodes
        };
        run.evaluation = Some(eval);
        run.policy = RunPolicy::Clone(clone);
        Ok(run)
    }

    /// Trains chunk after chunk until the run is solved or out of episodes
    /// (no clock: for the command line, the examples and the tests); the
    /// training episodes it took, if it was solved.
    pub fn run_to_end(&mut self) -> Option<usize> {
        while self.status == RunStatus::Training {
            self.chunk(&|| 0.0);
        }
        self.solved.map(|(n, _)| n)
    }

    /// The learner being trained (`None` for a clone of the student's play).
    pub fn learner(&self) -> Option<&AnyLearner> {
        match &self.policy {
            RunPolicy::Learner(l) => Some(l),
            RunPolicy::Clone(_) => None,
        }
    }

    /// One chunk: train, then evaluate on the fixed 100 starts; `clock`
    /// (milliseconds) times the training and the whole chunk.
    pub fn chunk(&mut self, clock: &dyn Fn() -> f64) {
        let RunPolicy::Learner(learner) = &mut self.policy else {
            self.status = RunStatus::Stopped;
            return;
        };
        let t0 = clock();
        let n = self.chunk.min(self.limit.saturating_sub(self.lengths.len()));
        if n > 0 {
            let lengths = learner.train_episodes(n, &mut self.rng);
            self.best = self.best.max(lengths.iter().copied().max().unwrap_or(0));
            self.lengths.extend(lengths);
        }
        let t1 = clock();
        let eval = learner.evaluate(EVAL_EPISODES, &mut LabRng::new(self.seed ^ EVALUATION_SEED_SALT));
        let t2 = clock();
        self.train_ms += t1 - t0;
        self.compute_ms += t2 - t0;
        self.wall_ms = t2 - self.started_ms;
        if eval.all_succeeded() {
            self.status = RunStatus::Solved;
            self.solved = Some((self.lengths.len(), self.wall_ms));
        } else if self.lengths.len() >= self.limit {
            self.status = RunStatus::OutOfEpisodes;
        }
        self.evaluation = Some(eval);
    }
}

/// A physics parameter edited with a slider and a typed value.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Field {
    Gravity,
    CartMass,
    PoleMass,
    HalfLength,
    Force,
    Tau,
    /// Shown in degrees.
    ThetaThreshold,
    XThreshold,
    MaxSteps,
    StartRange,
}

/// How a field is shown: id, visible label, slider bounds and step.
pub struct FieldSpec {
    pub field: Field,
    pub id: &'static str,
    pub label: &'static str,
    pub min: f64,
    pub max: f64,
    pub step: f64,
}

pub const FIELDS: [FieldSpec; 10] = [
    FieldSpec {
        field: Field::Gravity,
        id: "cp-gravity",
        label: "Gravity g (m/s²)",
        min: 0.0,
        max: 30.0,
        step: 0.1,
    },
    FieldSpec {
        field: Field::CartMass,
        id: "cp-cart-mass",
        label: "Cart mass M (kg)",
        min: 0.1,
        max: 10.0,
        step: 0.1,
    },
    FieldSpec {
        field: Field::PoleMass,
        id: "cp-pole-mass",
        label: "Pole mass m (kg)",
        min: 0.01,
        max: 5.0,
        step: 0.01,
    },
    FieldSpec {
        field: Field::HalfLength,
        id: "cp-half-length",
        label: "Pole half-length ℓ (m)",
        min: 0.05,
        max: 5.0,
        step: 0.05,
    },
    FieldSpec {
        field: Field::Force,
        id: "cp-force",
        label: "Push force |F| (N)",
        min: 0.5,
        max: 50.0,
        step: 0.5,
    },
    FieldSpec {
        field: Field::Tau,
        id: "cp-tau",
        label: "Time step τ (s)",
        min: 0.002,
        max: 0.1,
        step: 0.002,
    },
    FieldSpec {
        field: Field::ThetaThreshold,
        id: "cp-theta-threshold",
        label: "Angle limit θ_max (°)",
        min: 1.0,
        max: 90.0,
        step: 1.0,
    },
    FieldSpec {
        field: Field::XThreshold,
        id: "cp-x-threshold",
        label: "Track limit x_max (m)",
        min: 0.5,
        max: 10.0,
        step: 0.1,
    },
    FieldSpec {
        field: Field::MaxSteps,
        id: "cp-max-steps",
        label: "Step limit",
        min: 10.0,
        max: 5000.0,
        step: 10.0,
    },
    FieldSpec {
        field: Field::StartRange,
        id: "cp-start-range",
        label: "Start range ± (each variable)",
        min: 0.0,
        max: 0.2,
        step: 0.005,
    },
];

const DEG: f64 = std::f64::consts::PI / 180.0;

impl Field {
    pub fn spec(self) -> &'static FieldSpec {
        FIELDS.iter().find(|s| s.field == self).unwrap_or(&FIELDS[0])
    }
    /// The value as the page shows it.
    pub fn get(self, p: &Params) -> f64 {
        match self {
            Field::Gravity => p.gravity,
            Field::CartMass => p.cart_mass,
            Field::PoleMass => p.pole_mass,
            Field::HalfLength => p.half_length,
            Field::Force => p.force_magnitude,
            Field::Tau => p.tau,
            Field::ThetaThreshold => p.theta_threshold / DEG,
            Field::XThreshold => p.x_threshold,
            Field::MaxSteps => p.max_steps as f64,
            Field::StartRange => p.start_range,
        }
    }
    /// `p` with the field set to `v` (in the page's units); not validated.
    pub fn set(self, p: &Params, v: f64) -> Params {
        let mut q = *p;
        match self {
            Field::Gravity => q.gravity = v,
            Field::CartMass => q.cart_mass = v,
            Field::PoleMass => q.pole_mass = v,
            Field::HalfLength => q.half_length = v,
            Field::Force => q.force_magnitude = v,
            Field::Tau => q.tau = v,
            Field::ThetaThreshold => {
                // 90° exactly is π/2, the largest angle limit allowed.
                q.theta_threshold = if (v - 90.0).abs() < 1e-12 {
                    std::f64::consts::FRAC_PI_2
                } else {
                    v * DEG
                }
            }
            Field::XThreshold => q.x_threshold = v,
            Field::MaxSteps => {
                q.max_steps = if v.is_finite() && v >= 0.0 {
                    v.round() as usize
                } else {
                    0
                }
            }
            Field::StartRange => q.start_range = v,
        }
        q
    }
}

/// Everything the page can ask for.
#[derive(Debug, Clone, PartialEq)]
pub enum CartpoleMsg {
    /// ← / → or the on-screen buttons: the student pushes (and takes over the
    /// animation from a watched policy).
    Push(Action),
    TogglePause,
    SetSpeed(f64),
    /// A fresh episode from a random start (the student's turn).
    NewEpisode,
    SetParam(Field, f64),
    /// A typed value that was refused: show why, change nothing.
    Invalid(String),
    SetIntegrator(Integrator),
    SetReward(RewardMode),
    ResetDefaults,
    SetLearner(usize, Option<LabLearner>),
    SetSeed(u64),
    SetLimit(usize),
    BadSetting(String),
    Train,
    Stop,
    Watch(usize),
    /// Animate the clone of the student's play from the start where it fails.
    WatchFailure(usize),
    ClearPlay,
}

/// The view's state.
#[derive(Debug, Clone)]
pub struct CartpoleLab {
    pub params: Params,
    /// The last rejected edit, shown on the page.
    pub error: Option<String>,
    pub sim: Sim,
    pub driver: Driver,
    /// The student's current push (None: waiting for the first key).
    pub human: Option<Action>,
    pub paused: bool,
    pub speed: f64,
    /// Steps owed to real time, as a fraction of a step.
    debt: f64,
    last_frame_ms: Option<f64>,
    anim_rng: LabRng,
    /// The student's finished episodes: (state, action) at every step.
    pub play: Vec<Vec<(State, Action)>>,
    /// The episode being played.
    current_play: Vec<(State, Action)>,
    pub best_play: usize,
    /// The two learner slots (the second is optional: side by side).
    pub learners: [Option<LabLearner>; 2],
    pub runs: [Option<TrainingRun>; 2],
    pub seed: u64,
    pub limit: usize,
    /// A training message (e.g. nothing recorded to imitate).
    pub train_error: Option<String>,
    /// Bumped on every change that needs the page redrawn.
    pub version: u64,
    /// Bumped when a learning curve changes.
    pub curve_version: u64,
}

impl Default for CartpoleLab {
    fn default() -> Self {
        CartpoleLab::new()
    }
}

impl CartpoleLab {
    pub fn new() -> CartpoleLab {
        let params = Params::default();
        let mut anim_rng = LabRng::new(ANIMATION_SALT);
        let start = params.sample_start(&mut anim_rng);
        CartpoleLab {
            params,
            error: None,
            sim: Sim::new(start),
            driver: Driver::Play,
            human: None,
            paused: false,
            speed: 1.0,
            debt: 0.0,
            last_frame_ms: None,
            anim_rng,
            play: Vec::new(),
            current_play: Vec::new(),
            best_play: 0,
            learners: [Some(LabLearner::Boxes), Some(LabLearner::Reinforce)],
            runs: [None, None],
            seed: 0,
            limit: 20_000,
            train_error: None,
            version: 0,
            curve_version: 0,
        }
    }

    /// Pairs recorded from the student's finished episodes.
    pub fn play_pairs(&self) -> usize {
        self.play.iter().map(Vec::len).sum()
    }

    pub fn training(&self) -> bool {
        self.runs.iter().flatten().any(|r| r.status == RunStatus::Training)
    }

    /// The simulation is waiting for the student's first push.
    pub fn waiting(&self) -> bool {
        self.driver == Driver::Play && self.human.is_none() && self.sim.steps == 0
    }

    fn new_episode(&mut self, start: Option<State>) {
        self.finish_play_episode();
        let start = start.unwrap_or_else(|| self.params.sample_start(&mut self.anim_rng));
        self.sim = Sim::new(start);
        self.debt = 0.0;
    }

    /// Keeps the student's episode if it took any step.
    fn finish_play_episode(&mut self) {
        if !self.current_play.is_empty() {
            let ep = std::mem::take(&mut self.current_play);
            self.best_play = self.best_play.max(ep.len());
            self.play.push(ep);
        }
    }

    fn handle(&mut self, msg: CartpoleMsg, now_ms: f64) {
        self.version += 1;
        match msg {
            CartpoleMsg::Push(a) => {
                if self.driver != Driver::Play {
                    self.driver = Driver::Play;
                    self.new_episode(None);
                } else if self.sim.end.is_some() {
                    self.new_episode(None);
                }
                self.human = Some(a);
                self.paused = false;
            }
            CartpoleMsg::TogglePause => self.paused = !self.paused,
            CartpoleMsg::SetSpeed(s) => {
                if s.is_finite() && s > 0.0 {
                    self.speed = s;
                }
            }
            CartpoleMsg::NewEpisode => {
                self.driver = Driver::Play;
                self.human = None;
                self.new_episode(None);
            }
            CartpoleMsg::SetParam(field, v) => self.set_params(field, field.set(&self.params, v)),
            CartpoleMsg::Invalid(text) => self.error = Some(text),
            CartpoleMsg::SetIntegrator(i) => {
                self.params.integrator = i;
                self.params_changed();
            }
            CartpoleMsg::SetReward(r) => {
                self.params.reward = r;
                self.params_changed();
            }
            CartpoleMsg::ResetDefaults => {
                self.params = Params::default();
                self.params_changed();
                self.new_episode(None);
            }
            CartpoleMsg::SetLearner(slot, l) => {
                if slot < 2 && !(slot == 0 && l.is_none()) {
                    self.learners[slot] = l;
                    if self.runs[slot].as_ref().map(|r| Some(r.kind)) != Some(l) {
                        self.runs[slot] = None;
                        if self.driver == Driver::Watch(slot) {
                            self.driver = Driver::Play;
                            self.human = None;
                            self.new_episode(None);
                        }
                    }
                    self.curve_version += 1;
                }
            }
            CartpoleMsg::SetSeed(s) => self.seed = s,
            CartpoleMsg::SetLimit(n) => {
                if (1..=1_000_000).contains(&n) {
                    self.limit = n;
                    self.train_error = None;
                } else {
                    self.train_error = Some(format!("Episode limit must lie in [1, 1000000], got {n}."));
                }
            }
            CartpoleMsg::BadSetting(text) => self.train_error = Some(text),
            CartpoleMsg::Train => self.train(now_ms),
            CartpoleMsg::Stop => {
                for r in self.runs.iter_mut().flatten() {
                    if r.status == RunStatus::Training {
                        r.status = RunStatus::Stopped;
                    }
                }
            }
            CartpoleMsg::Watch(slot) => {
                if self.runs.get(slot).is_some_and(Option::is_some) {
                    self.finish_play_episode();
                    self.driver = Driver::Watch(slot);
                    self.new_episode(None);
                    self.paused = false;
                }
            }
            CartpoleMsg::WatchFailure(slot) => {
                let start = self
                    .runs
                    .get(slot)
                    .and_then(|r| r.as_ref()?.failure.as_ref().map(|f| f.start));
                if let Some(start) = start {
                    self.finish_play_episode();
                    self.driver = Driver::Watch(slot);
                    self.new_episode(Some(start));
                    self.paused = false;
                }
            }
            CartpoleMsg::ClearPlay => {
                self.play.clear();
                self.current_play.clear();
                self.best_play = 0;
            }
        }
    }

    fn set_params(&mut self, field: Field, candidate: Params) {
        let spec = field.spec();
        if candidate.max_steps > MAX_UI_STEPS {
            self.error = Some(format!(
                "{}: at most {MAX_UI_STEPS} steps on this page (longer episodes would freeze it); {} is kept.",
                spec.label, self.params.max_steps
            ));
            return;
        }
        match candidate.validate() {
            Ok(()) => {
                self.params = candidate;
                self.params_changed();
            }
            Err(e) => {
                self.error = Some(format!(
                    "{} = {} rejected: {e}. The previous value {} is kept.",
                    spec.label,
                    shown(field.get(&candidate)),
                    shown(field.get(&self.params))
                ));
            }
        }
    }

    /// After a valid change: the animation continues under the new physics;
    /// training runs stop (their learners keep the parameters they trained on).
    fn params_changed(&mut self) {
        self.error = None;
        for r in self.runs.iter_mut().flatten() {
            if r.status == RunStatus::Training {
                r.status = RunStatus::Stopped;
            }
        }
        if self.sim.end.is_none() && self.params.failed(&self.sim.state) {
            self.sim.end = Some(End::Fell);
        }
    }

    fn train(&mut self, now_ms: f64) {
        self.train_error = None;
        for slot in 0..2 {
            let Some(kind) = self.learners[slot] else {
                self.runs[slot] = None;
                continue;
            };
            // Continue a stopped run of the same learner, seed and physics.
            if let Some(r) = &mut self.runs[slot] {
                if r.kind == kind
                    && r.seed == self.seed
                    && r.params == self.params
                    && r.status == RunStatus::Stopped
                    && kind != LabLearner::ImitationPlay
                {
                    r.status = RunStatus::Training;
                    r.limit = self.limit.max(r.lengths.len());
                    r.started_ms = now_ms - r.wall_ms;
                    continue;
                }
            }
            match self.start_run(kind, now_ms) {
                Ok(run) => self.runs[slot] = Some(run),
                Err(e) => {
                    self.runs[slot] = None;
                    self.train_error = Some(e);
                }
            }
        }
        self.curve_version += 1;
    }

    fn start_run(&self, kind: LabLearner, now_ms: f64) -> Result<TrainingRun, String> {
        let core = match kind {
            LabLearner::Boxes => LearnerKind::Boxes,
            LabLearner::Reinforce => LearnerKind::Reinforce,
            LabLearner::FiniteDifference => LearnerKind::FiniteDifference,
            LabLearner::ImitationDemo => LearnerKind::Imitation,
            LabLearner::ImitationPlay => return TrainingRun::imitate(&self.play, self.params, self.seed, now_ms),
        };
        let learner = AnyLearner::new(core, self.params).map_err(|e| e.to_string())?;
        Ok(TrainingRun::new(learner, self.seed, self.limit, now_ms))
    }

    /// One animation frame at time `now_ms`: advance the animation by the
    /// steps real time (times the speed) owes it, then train for at most
    /// [`TRAIN_BUDGET_MS`], reading the clock through `clock`.
    fn advance(&mut self, now_ms: f64, clock: &dyn Fn() -> f64) -> bool {
        let dt = match self.last_frame_ms {
            Some(t) => (now_ms - t).clamp(0.0, 100.0),
            None => 0.0,
        };
        self.last_frame_ms = Some(now_ms);
        let mut changed = false;
        if !self.paused {
            changed |= self.animate(dt);
        }
        if self.training() {
            self.train_frame(clock);
            self.curve_version += 1;
            changed = true;
        }
        if changed {
            self.version += 1;
        }
        changed
    }

    fn animate(&mut self, dt: f64) -> bool {
        if self.sim.end.is_some() {
            if let Driver::Watch(_) = self.driver {
                self.sim.held_ms += dt;
                if self.sim.held_ms >= HOLD_MS {
                    self.new_episode(None);
                    return true;
                }
            } else if !self.current_play.is_empty() {
                self.finish_play_episode();
                return true;
            }
            return false;
        }
        let watched = match self.driver {
            Driver::Play => None,
            Driver::Watch(slot) => match self.runs.get(slot).and_then(Option::as_ref) {
                Some(_) => Some(slot),
                None => {
                    self.driver = Driver::Play;
                    return true;
                }
            },
        };
        if watched.is_none() && self.human.is_none() {
            // Waiting for the student's first push.
            return false;
        }
        self.debt += dt / 1000.0 * self.speed / self.params.tau;
        let mut n = self.debt.floor().max(0.0) as usize;
        self.debt -= n as f64;
        if n > MAX_STEPS_PER_FRAME {
            n = MAX_STEPS_PER_FRAME;
            self.debt = 0.0;
        }
        let policy = watched.and_then(|slot| self.runs[slot].as_ref().map(|r| &r.policy));
        for _ in 0..n {
            let s = self.sim.state;
            let a = match policy {
                Some(p) => p.action(&s),
                None => {
                    let a = self.human.unwrap_or(Action::Right);
                    self.current_play.push((s, a));
                    a
                }
            };
            self.sim.step(&self.params, a);
            if self.sim.end.is_some() {
                break;
            }
        }
        if self.sim.end.is_some() && watched.is_none() {
            self.finish_play_episode();
            self.human = None;
        }
        n > 0
    }

    fn train_frame(&mut self, clock: &dyn Fn() -> f64) {
        let active = self
            .runs
            .iter()
            .flatten()
            .filter(|r| r.status == RunStatus::Training)
            .count()
            .max(1);
        let budget = TRAIN_BUDGET_MS / active as f64;
        for r in self.runs.iter_mut().flatten() {
            if r.status != RunStatus::Training {
                continue;
            }
            let t0 = clock();
            loop {
                r.chunk(clock);
                if r.status != RunStatus::Training || clock() - t0 >= budget {
                    break;
                }
            }
        }
    }
}

impl Lab for CartpoleLab {
    type Msg = CartpoleMsg;

    fn apply(&mut self, msg: CartpoleMsg, now_ms: f64) {
        let was_busy = self.busy();
        self.handle(msg, now_ms);
        if !was_busy {
            // The frame loop starts again: real time counts from its first frame.
            self.last_frame_ms = None;
        }
    }

    /// Training, or an episode being animated (played or watched).
    fn busy(&self) -> bool {
        self.training()
            || (!self.paused
                && match self.driver {
                    Driver::Watch(_) => true,
                    Driver::Play => (self.human.is_some() && self.sim.end.is_none()) || !self.current_play.is_empty(),
                })
    }

    fn frame(&mut self, now_ms: f64, clock: &dyn Fn() -> f64) -> bool {
        self.advance(now_ms, clock)
    }
}

/// The smallest distance from `s` to a recorded state, each variable scaled
/// by its standard deviation over the recording.
fn novelty(pairs: &[(State, Action)], s: &State) -> f64 {
    let n = pairs.len().max(1) as f64;
    let mut mean = [0.0; 4];
    for (p, _) in pairs {
        for (m, v) in mean.iter_mut().zip(p.to_array()) {
            *m += v / n;
        }
    }
    let mut sd = [0.0; 4];
    for (p, _) in pairs {
        for ((d, v), m) in sd.iter_mut().zip(p.to_array()).zip(mean) {
            *d += (v - m) * (v - m) / n;
        }
    }
    let sd = sd.map(|v: f64| v.sqrt().max(1e-6));
    let target = s.to_array();
    pairs
        .iter()
        .map(|(p, _)| {
            p.to_array()
                .iter()
                .zip(target)
                .zip(sd)
                .map(|((a, b), d)| ((a - b) / d).powi(2))
                .sum::<f64>()
                .sqrt()
        })
        .fold(f64::INFINITY, f64::min)
}
