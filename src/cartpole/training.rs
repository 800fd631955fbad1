//! The training protocol of a cart-pole learner, one [`TrainingRun`]
//! shared by the Cart-pole view, `examples/cartpole_learning.rs` and the
//! tests: train [`CHUNK`] episodes, then run the greedy policy on the same
//! [`EVAL_EPISODES`] random starts (`LabRng::new(seed ^ EVALUATION_SEED_SALT)`);
//! the run is solved when every evaluation episode reaches the step limit,
//! and out of episodes at its limit. Behaviour cloning of the student's play
//! ([`TrainingRun::imitate`]) is one fit, the same evaluation, and the
//! search for where the clone fails: the first failing evaluation episode,
//! and how far its last state lies from anything recorded (in standard
//! deviations of each state variable over the recording).

use crate::cartpole::imitation::{self, ClonedPolicy, CloningConfig};
use crate::cartpole::{Action, AnyLearner, Evaluation, Learner, LearnerKind, Params, State, EVALUATION_SEED_SALT};
use crate::i18n::{Localize, Text};
use crate::rng::LabRng;

/// Episodes per training chunk; the greedy policy is evaluated after each
/// chunk on the same 100 starts (`LabRng::new(seed ^ EVALUATION_SEED_SALT)`),
/// exactly as `examples/cartpole_learning.rs` does with `chunk=10`.
pub const CHUNK: usize = 10;
/// Evaluation episodes after each chunk.
pub const EVAL_EPISODES: usize = 100;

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
    /// The catalogue id of its name.
    pub fn label(self) -> &'static str {
        match self {
            LabLearner::Boxes => "cp-learner-boxes",
            LabLearner::Reinforce => "cp-learner-reinforce",
            LabLearner::FiniteDifference => "cp-learner-finite-difference",
            LabLearner::ImitationPlay => "cp-learner-imitation-play",
            LabLearner::ImitationDemo => "cp-learner-imitation-demo",
        }
    }
    pub fn parse(id: &str) -> Option<LabLearner> {
        LabLearner::ALL.into_iter().find(|l| l.id() == id)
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
    pub fn imitate(play: &[Vec<(State, Action)>], params: Params, seed: u64, now_ms: f64) -> Result<TrainingRun, Text> {
        let pairs: Vec<(State, Action)> = play.iter().flatten().copied().collect();
        if pairs.is_empty() {
            return Err(Text::new("cp-imitation-nothing"));
        }
        let clone = imitation::fit(&pairs, &CloningConfig::default())
            .map_err(|e| Text::new("cp-imitation-error").arg("error", e.text()))?;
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

    /// Continues a stopped run up to `limit` episodes (at least those done),
    /// its wall-clock time counting on from `now_ms`.
    pub fn resume(&mut self, limit: usize, now_ms: f64) {
        self.status = RunStatus::Training;
        self.limit = limit.max(self.lengths.len());
        self.started_ms = now_ms - self.wall_ms;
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
