//! The Cart-pole view's state ([`CartpoleLab`]) and every change to it: the
//! simulation being animated (played by the student or by a learner's greedy
//! policy), the physics parameters, the student's recorded play, and up to
//! two [`TrainingRun`]s that advance in chunks between animation frames
//! (see [`super::training`] for the protocol).
//!
//! No clock is read here: the time comes in with each message and frame, so
//! [`CartpoleLab::apply`] and [`CartpoleLab::frame`] are plain state transitions.

use super::fields::Field;
use super::training::{LabLearner, RunStatus, TrainingRun};
use crate::cartpole::{physics, Action, AnyLearner, Integrator, LearnerKind, Params, RewardMode, State};
use crate::i18n::{Localize, Text};
use crate::lab::Lab;
use crate::number::shown;
use crate::rng::LabRng;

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
    Invalid(Text),
    SetIntegrator(Integrator),
    SetReward(RewardMode),
    ResetDefaults,
    SetLearner(usize, Option<LabLearner>),
    SetSeed(u64),
    SetLimit(usize),
    BadSetting(Text),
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
    pub error: Option<Text>,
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
    pub train_error: Option<Text>,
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
                    self.train_error = Some(Text::new("cp-limit-range").arg("value", n));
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
            self.error = Some(
                Text::new("cp-max-steps-page")
                    .arg("label", Text::new(spec.label))
                    .arg("max", MAX_UI_STEPS)
                    .arg("kept", self.params.max_steps),
            );
            return;
        }
        match candidate.validate() {
            Ok(()) => {
                self.params = candidate;
                self.params_changed();
            }
            Err(e) => {
                self.error = Some(
                    Text::new("cp-rejected")
                        .arg("label", Text::new(spec.label))
                        .arg("value", shown(field.get(&candidate)))
                        .arg("error", e.text())
                        .arg("kept", shown(field.get(&self.params))),
                );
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
                    r.resume(self.limit, now_ms);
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

    fn start_run(&self, kind: LabLearner, now_ms: f64) -> Result<TrainingRun, Text> {
        let core = match kind {
            LabLearner::Boxes => LearnerKind::Boxes,
            LabLearner::Reinforce => LearnerKind::Reinforce,
            LabLearner::FiniteDifference => LearnerKind::FiniteDifference,
            LabLearner::ImitationDemo => LearnerKind::Imitation,
            LabLearner::ImitationPlay => return TrainingRun::imitate(&self.play, self.params, self.seed, now_ms),
        };
        let learner = AnyLearner::new(core, self.params).map_err(|e| e.text())?;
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
        // (A step owed up to rounding is owed: 20 ms frames at τ = 0.02 s are one step each.)
        let mut n = (self.debt + 1e-9).floor().max(0.0) as usize;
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

#[cfg(test)]
mod tests {
    use super::*;
    use std::cell::Cell;

    /// A clock that advances `step` ms each time it is read.
    fn ticking(step: f64) -> impl Fn() -> f64 {
        let t = Cell::new(0.0);
        move || {
            t.set(t.get() + step);
            t.get()
        }
    }

    #[test]
    fn a_push_animates_at_real_time_until_the_pole_falls() {
        let mut lab = CartpoleLab::new();
        assert!(!lab.busy(), "waiting for the first push");
        lab.apply(CartpoleMsg::Push(Action::Right), 0.0);
        assert!(lab.busy());
        // Frames 20 ms apart at τ = 0.02 s: one step a frame (the first frame only starts the clock).
        let mut t = 0.0;
        for _ in 0..5 {
            lab.frame(t, &|| 0.0);
            t += 20.0;
        }
        assert_eq!(lab.sim.steps, 4);
        assert!(lab.sim.state.x_dot > 0.0, "pushed right");
        while lab.busy() {
            lab.frame(t, &|| 0.0);
            t += 20.0;
            assert!(t < 60_000.0);
        }
        assert!(matches!(lab.sim.end, Some(End::Fell | End::LeftTrack)));
        assert_eq!(lab.play.len(), 1, "the student's episode is recorded");
        assert_eq!(lab.best_play, lab.play[0].len());
    }

    #[test]
    fn a_bad_parameter_is_refused_and_the_old_value_kept() {
        let mut lab = CartpoleLab::new();
        lab.apply(CartpoleMsg::SetParam(Field::Tau, 0.0), 0.0);
        let e = lab.error.clone().unwrap().to_string();
        assert!(e.contains("Time step τ (s) = 0 rejected"), "{e}");
        assert!(e.contains("The previous value 0.02 is kept"), "{e}");
        assert_eq!(lab.params.tau, 0.02);
        lab.apply(CartpoleMsg::SetParam(Field::Tau, 0.01), 0.0);
        assert!(lab.error.is_none());
        assert_eq!(lab.params.tau, 0.01);
        lab.apply(CartpoleMsg::ResetDefaults, 0.0);
        assert_eq!(lab.params, Params::default());
    }

    #[test]
    fn training_in_frames_solves_reinforce_as_the_protocol_does() {
        let mut lab = CartpoleLab::new();
        lab.apply(CartpoleMsg::SetLearner(0, Some(LabLearner::Reinforce)), 0.0);
        lab.apply(CartpoleMsg::SetLearner(1, None), 0.0);
        lab.apply(CartpoleMsg::Train, 0.0);
        assert!(lab.busy());
        let clock = ticking(1.0);
        let mut frames = 0;
        while lab.training() {
            lab.frame(clock(), &clock);
            frames += 1;
            assert!(frames < 100_000);
        }
        let run = lab.runs[0].as_ref().unwrap();
        assert_eq!(run.status, RunStatus::Solved);
        let mut same = TrainingRun::new(
            AnyLearner::new(LearnerKind::Reinforce, Params::default()).unwrap(),
            0,
            20_000,
            0.0,
        );
        assert_eq!(run.solved.map(|s| s.0), same.run_to_end());
        assert!(run.compute_ms > 0.0 && run.train_ms <= run.compute_ms);
    }

    #[test]
    fn imitating_nothing_says_so_and_a_recorded_play_is_cloned() {
        let mut lab = CartpoleLab::new();
        lab.apply(CartpoleMsg::SetLearner(0, Some(LabLearner::ImitationPlay)), 0.0);
        lab.apply(CartpoleMsg::Train, 0.0);
        assert!(lab
            .train_error
            .as_ref()
            .is_some_and(|e| e.to_string().contains("nothing recorded yet")));
        // A student who always pushes right: the clone does the same and fails.
        let p = Params::default();
        let mut s = p.sample_start(&mut LabRng::new(1));
        let mut play = Vec::new();
        for _ in 0..30 {
            play.push((s, Action::Right));
            s = physics::step(&p, s, Action::Right);
        }
        let run = TrainingRun::imitate(&[play.clone(), play], p, 0, 0.0).unwrap();
        assert_eq!(run.pairs, 60);
        assert_eq!(run.status, RunStatus::OutOfEpisodes);
        let failure = run.failure.as_ref().expect("the clone fails somewhere");
        assert!(failure.novelty > 0.0);
        assert_eq!(failure.trajectory.first(), Some(&failure.start));
    }
}
