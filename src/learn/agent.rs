//! The agent: a learner acting in a [`GridEnv`], one transition at a time.
//!
//! An episode starts at the layout's start cell (or a random open cell, see
//! [`Start`]) and ends when a terminal is reached or after
//! [`Config::step_cap`] steps. Each [`Agent::step`]:
//!
//! 1. starts an episode if none is running (ε_k is fixed for the episode);
//! 2. takes a = the action chosen ahead (SARSA, Q(λ)) or chooses it now:
//!    the fixed policy (passive TD and ADP), ε-greedy on Q, or
//!    argmax_a f(Q(s,a), N(s,a));
//! 3. samples s' and r from the environment;
//! 4. chooses a' in s' first if the learner needs it, then updates;
//! 5. Dyna-Q plans; the return grows by γ^t r (and γ^{t+1} U(t) at a terminal);
//! 6. at the end of an episode: traces are cleared, ADP re-solves its model.
//!
//! All draws come from the agent's [`LabRng`] in that order, so the same
//! [`Config`] (seed included) on the same layout gives the same run, step
//! for step.

use super::adp::AdpLearner;
use super::control::{ControlKind, ControlLearner};
use super::env::{GridEnv, Transition};
use super::schedule::{EpsilonSchedule, Exploration, ExplorationFunction};
use super::td::TdLearner;
use super::{validate, Config, FixedPolicy, LearnError, Method, Start};
use crate::gridworld::{Action, Gridworld};
use crate::mdp::Model;
use crate::report::{CellQ, GridReport};
use crate::rng::{below, unit, LabRng};
use crate::solve::{self, backup::arg_max, Convergence, Stopping, SweepMode};
use serde::Serialize;

/// What an update changed.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum Update {
    /// U(s) (TD) or Q(s, a) moved toward `target`:
    /// new = old + α (target − old) (with traces, the visited entry's part).
    Value {
        target: f64,
        old: f64,
        new: f64,
        alpha: f64,
        /// N_s or N_sa after this visit (the N of α(N)).
        count: u64,
    },
    /// ADP counted the transition: N(s,a), N(s,a,s') and P̂(s'|s,a) after it.
    Model { count: u64, count_next: u64, p_hat: f64 },
}

/// How an episode ended.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct EpisodeEnd {
    /// 0-based index of the episode.
    pub episode: usize,
    pub steps: usize,
    /// G = Σ γ^k r_k (+ γ^T U(t) at a terminal).
    #[serde(rename = "return")]
    pub return_: f64,
    /// Reached a terminal (else the step cap).
    pub terminal: bool,
}

/// One step, with every number of its update (for "explain this update").
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct StepRecord {
    /// 0-based episode index.
    pub episode: usize,
    /// 0-based step within the episode.
    pub t: usize,
    #[serde(flatten)]
    pub transition: Transition,
    /// The action was a random ε draw, or optimistic under f (N < N_e).
    pub explored: bool,
    /// ε of this episode (0 when not ε-greedy).
    pub epsilon: f64,
    pub update: Update,
    /// Dyna-Q planning updates made after this step.
    pub planning_updates: usize,
    /// Set on the last step of an episode.
    pub end: Option<EpisodeEnd>,
}

/// The learner inside an agent.
#[derive(Debug, Clone, PartialEq)]
pub enum GridLearner {
    Td(TdLearner),
    Control(ControlLearner),
    Adp(AdpLearner),
}

#[derive(Debug, Clone, PartialEq)]
enum Behaviour {
    /// A fixed deterministic policy: action index per state.
    Fixed(Vec<u8>),
    Random,
    EpsilonGreedy(EpsilonSchedule),
    Optimistic(ExplorationFunction),
}

/// A learner, its environment and its random numbers.
#[derive(Debug, Clone)]
pub struct Agent {
    env: GridEnv,
    config: Config,
    learner: GridLearner,
    behaviour: Behaviour,
    chooses_ahead: bool,
    rng: LabRng,
    discount: f64,
    in_episode: bool,
    state: usize,
    ahead: Option<(usize, bool)>,
    t: usize,
    episode_return: f64,
    discount_power: f64,
    epsilon: f64,
    episodes: usize,
    steps: u64,
    returns: Vec<f64>,
    last_residual: f64,
}

/// Value iteration's optimal policy of the layout (for passive TD and ADP).
pub fn optimal_policy(grid: &Gridworld) -> FixedPolicy {
    let model = grid.model();
    let solution = solve::value_iteration::solve(
        &model,
        SweepMode::Synchronous,
        &Stopping {
            tolerance: 1e-10,
            ..Stopping::default()
        },
    );
    let greedy = solve::greedy(&model, &solution.utility);
    FixedPolicy::Deterministic(
        (0..model.num_states())
            .map(|s| {
                if model.is_open(s) {
                    greedy.action[s].map(Action::from_index)
                } else {
                    None
                }
            })
            .collect(),
    )
}

fn fixed_behaviour(env: &GridEnv, policy: &FixedPolicy) -> Result<Behaviour, LearnError> {
    match policy {
        FixedPolicy::UniformRandom => Ok(Behaviour::Random),
        FixedPolicy::Deterministic(p) => {
            if p.len() != env.num_states() {
                return Err(LearnError::PolicyShape {
                    got: p.len(),
                    expected: env.num_states(),
                });
            }
            let mut actions = vec![0u8; p.len()];
            for &s in env.open_cells() {
                match p[s] {
                    Some(a) => actions[s] = a.index() as u8,
                    None => return Err(LearnError::PolicyMissing(env.position(s))),
                }
            }
            Ok(Behaviour::Fixed(actions))
        }
    }
}

impl Agent {
    /// Sets up a run; nothing is drawn until the first step.
    pub fn new(grid: &Gridworld, config: Config) -> Result<Self, LearnError> {
        validate(&config)?;
        let env = GridEnv::new(grid);
        let n = env.num_states();
        let g = env.discount();
        let (rate, traces, initial) = (config.learning_rate, config.traces, config.initial_value);
        let acting = match config.exploration {
            Exploration::EpsilonGreedy(e) => Behaviour::EpsilonGreedy(e),
            Exploration::Function(f) => Behaviour::Optimistic(f),
        };
        let (learner, behaviour) = match &config.method {
            Method::Td { policy } => (
                GridLearner::Td(TdLearner::new(n, g, rate, traces, initial)),
                fixed_behaviour(&env, policy)?,
            ),
            Method::QLearning => (
                GridLearner::Control(ControlLearner::new(ControlKind::QLearning, n, g, rate, traces, initial)),
                acting,
            ),
            Method::Sarsa => (
                GridLearner::Control(ControlLearner::new(ControlKind::Sarsa, n, g, rate, traces, initial)),
                acting,
            ),
            Method::DynaQ { planning_steps } => (
                GridLearner::Control(ControlLearner::dyna(n, g, rate, initial, *planning_steps)),
                acting,
            ),
            Method::Adp { policy } => {
                let explore = match config.exploration {
                    Exploration::Function(f) => Some(f),
                    Exploration::EpsilonGreedy(_) => None,
                };
                let behaviour = match policy {
                    Some(p) => fixed_behaviour(&env, p)?,
                    None => acting,
                };
                (
                    GridLearner::Adp(AdpLearner::new(n, g, explore, policy.clone())),
                    behaviour,
                )
            }
        };
        let chooses_ahead = matches!(&learner, GridLearner::Control(c) if c.chooses_ahead());
        Ok(Agent {
            rng: LabRng::new(config.seed),
            env,
            config,
            learner,
            behaviour,
            chooses_ahead,
            discount: g,
            in_episode: false,
            state: 0,
            ahead: None,
            t: 0,
            episode_return: 0.0,
            discount_power: 1.0,
            epsilon: 0.0,
            episodes: 0,
            steps: 0,
            returns: Vec::new(),
            last_residual: f64::INFINITY,
        })
    }

    pub fn env(&self) -> &GridEnv {
        &self.env
    }
    pub fn config(&self) -> &Config {
        &self.config
    }
    pub fn learner(&self) -> &GridLearner {
        &self.learner
    }
    /// Completed episodes.
    pub fn episodes(&self) -> usize {
        self.episodes
    }
    /// Steps taken in all episodes.
    pub fn steps(&self) -> u64 {
        self.steps
    }
    /// The return of every completed episode, in order.
    pub fn returns(&self) -> &[f64] {
        &self.returns
    }
    /// The agent's state, while an episode runs.
    pub fn state(&self) -> Option<usize> {
        self.in_episode.then_some(self.state)
    }
    /// Steps taken in the running episode.
    pub fn episode_steps(&self) -> usize {
        if self.in_episode {
            self.t
        } else {
            0
        }
    }
    /// ε of the running (or next) episode; 0 when not ε-greedy.
    pub fn epsilon(&self) -> f64 {
        match &self.behaviour {
            Behaviour::EpsilonGreedy(e) if !self.in_episode => e.epsilon(self.episodes),
            Behaviour::EpsilonGreedy(_) => self.epsilon,
            _ => 0.0,
        }
    }
    /// max |ΔU| or |ΔQ| of the updates in the last completed episode (ADP:
    /// the residual of its last solve); +∞ before the first.
    pub fn last_residual(&self) -> f64 {
        self.last_residual
    }

    #[inline(always)]
    fn greedy_action(&self, s: usize) -> usize {
        match &self.learner {
            GridLearner::Control(c) => c.greedy(s),
            GridLearner::Adp(l) => l.act(s),
            GridLearner::Td(_) => 0,
        }
    }

    #[inline(always)]
    fn choose(&mut self, s: usize) -> (usize, bool) {
        match &self.behaviour {
            Behaviour::Fixed(p) => (p[s] as usize, false),
            Behaviour::Random => (below(&mut self.rng, 4), false),
            Behaviour::EpsilonGreedy(_) => {
                if self.epsilon > 0.0 && unit(&mut self.rng) < self.epsilon {
                    (below(&mut self.rng, 4), true)
                } else {
                    (self.greedy_action(s), false)
                }
            }
            Behaviour::Optimistic(f) => match &self.learner {
                GridLearner::Control(c) => {
                    let a = c.optimistic(s, f);
                    (a, c.visits()[s][a] < f.n_e)
                }
                GridLearner::Adp(l) => {
                    let a = l.act(s);
                    (a, l.is_exploring(s, a))
                }
                GridLearner::Td(_) => (0, false),
            },
        }
    }

    fn begin_episode(&mut self) {
        let open = self.env.open_cells();
        self.state = match (self.config.start, self.env.start()) {
            (Start::Layout, Some(s)) => s,
            _ => open[below(&mut self.rng, open.len())],
        };
        self.epsilon = match &self.behaviour {
            Behaviour::EpsilonGreedy(e) => e.epsilon(self.episodes),
            _ => 0.0,
        };
        self.t = 0;
        self.episode_return = 0.0;
        self.discount_power = 1.0;
        self.ahead = None;
        self.in_episode = true;
    }

    fn finish_episode(&mut self, terminal: bool) -> EpisodeEnd {
        let end = EpisodeEnd {
            episode: self.episodes,
            steps: self.t,
            return_: self.episode_return,
            terminal,
        };
        self.returns.push(self.episode_return);
        self.last_residual = match &mut self.learner {
            GridLearner::Td(l) => {
                l.end_episode();
                l.take_residual()
            }
            GridLearner::Control(c) => {
                c.end_episode();
                c.take_residual()
            }
            GridLearner::Adp(l) => l.solve().residual,
        };
        self.episodes += 1;
        self.in_episode = false;
        self.ahead = None;
        end
    }

    #[inline(always)]
    fn learn(&mut self, tr: &Transition, next_action: Option<usize>) -> (Update, usize) {
        match &mut self.learner {
            GridLearner::Td(l) => (l.observe(tr), 0),
            GridLearner::Control(c) => {
                let update = c.observe(tr, next_action);
                let planned = c.plan(&mut self.rng);
                (update, planned)
            }
            GridLearner::Adp(l) => (l.observe(tr), 0),
        }
    }

    #[inline(always)]
    fn advance(&mut self, tr: Transition, explored: bool) -> StepRecord {
        let ahead = if self.chooses_ahead && !tr.done {
            Some(self.choose(tr.next))
        } else {
            None
        };
        let (update, planning_updates) = self.learn(&tr, ahead.map(|x| x.0));
        let mut r = tr.reward;
        if tr.done {
            r += self.discount * tr.terminal_reward;
        }
        self.episode_return += self.discount_power * r;
        self.discount_power *= self.discount;
        let t = self.t;
        self.t += 1;
        self.steps += 1;
        let end = if tr.done || self.t >= self.config.step_cap {
            Some(self.finish_episode(tr.done))
        } else {
            self.state = tr.next;
            self.ahead = ahead;
            None
        };
        StepRecord {
            episode: end.map_or(self.episodes, |e| e.episode),
            t,
            transition: tr,
            explored,
            epsilon: self.epsilon,
            update,
            planning_updates,
            end,
        }
    }

    /// One transition: act, observe, update.
    #[inline]
    pub fn step(&mut self) -> StepRecord {
        if !self.in_episode {
            self.begin_episode();
        }
        let s = self.state;
        let (a, explored) = match self.ahead.take() {
            Some(x) => x,
            None => self.choose(s),
        };
        let tr = self.env.sample_open(s, a, &mut self.rng);
        self.advance(tr, explored)
    }

    /// One transition with the action chosen by hand (a student driving the
    /// agent); the environment still samples s'. Not for SARSA or Q(λ),
    /// which pick their next action themselves.
    pub fn step_with(&mut self, action: Action) -> Result<StepRecord, LearnError> {
        self.check_by_hand()?;
        if !self.in_episode {
            self.begin_episode();
        }
        let tr = self.env.sample_open(self.state, action.index(), &mut self.rng);
        Ok(self.advance(tr, false))
    }

    fn check_by_hand(&self) -> Result<(), LearnError> {
        if self.chooses_ahead {
            let name = match &self.config.method {
                Method::Sarsa => "SARSA",
                _ => "Q-learning with traces (Watkins's Q(λ))",
            };
            return Err(LearnError::NotByHand(name));
        }
        Ok(())
    }

    /// Learns from a transition supplied from outside (s, a, r, s'), e.g.
    /// one a student made up or replayed; see [`GridEnv::transition_to`] to
    /// build one with the layout's rewards. It is not part of the agent's
    /// own episodes (returns and counters are untouched; `t` is 0); a
    /// transition into a terminal clears traces and makes ADP re-solve.
    pub fn observe(&mut self, tr: &Transition) -> Result<StepRecord, LearnError> {
        self.check_by_hand()?;
        let states = self.env.num_states();
        for s in [tr.state, tr.next] {
            if s >= states {
                return Err(LearnError::StateOutOfRange { state: s, states });
            }
        }
        if !self.env.is_open(tr.state) {
            return Err(LearnError::NotOpen(self.env.position(tr.state)));
        }
        for r in [tr.reward, tr.terminal_reward] {
            if !r.is_finite() {
                return Err(LearnError::Reward(r));
            }
        }
        let (update, planning_updates) = self.learn(tr, None);
        if tr.done {
            match &mut self.learner {
                GridLearner::Td(l) => l.end_episode(),
                GridLearner::Control(c) => c.end_episode(),
                GridLearner::Adp(l) => {
                    l.solve();
                }
            }
        }
        Ok(StepRecord {
            episode: self.episodes,
            t: 0,
            transition: *tr,
            explored: false,
            epsilon: 0.0,
            update,
            planning_updates,
            end: None,
        })
    }

    /// Runs to the end of the current episode (or a whole new one).
    pub fn run_episode(&mut self) -> EpisodeEnd {
        loop {
            if let Some(end) = self.step().end {
                return end;
            }
        }
    }

    /// Runs `n` more episodes; returns their returns.
    pub fn run_episodes(&mut self, n: usize) -> &[f64] {
        let first = self.returns.len();
        for _ in 0..n {
            self.run_episode();
        }
        &self.returns[first..]
    }

    /// Runs at most `budget` steps (a UI's chunk per frame); returns the
    /// number of episodes that ended in them.
    pub fn run_steps(&mut self, budget: usize) -> usize {
        let mut ended = 0;
        for _ in 0..budget {
            if self.step().end.is_some() {
                ended += 1;
            }
        }
        ended
    }

    /// ADP: solve the learned model now (it is solved after every episode
    /// anyway). `None` for the other learners.
    pub fn solve_model(&mut self) -> Option<super::SolveSummary> {
        match &mut self.learner {
            GridLearner::Adp(l) => Some(l.solve()),
            _ => None,
        }
    }

    /// The learned U per state: TD's U; max_a Q(s, a) for control (U(t) of
    /// the terminals reached, 0 for cells never learned about); ADP's U (U⁺
    /// under the exploration function).
    pub fn utility(&self) -> Vec<f64> {
        match &self.learner {
            GridLearner::Td(l) => l.utility().to_vec(),
            GridLearner::Adp(l) => l.utility().to_vec(),
            GridLearner::Control(c) => (0..self.env.num_states())
                .map(|s| {
                    if self.env.is_open(s) {
                        let q = &c.q()[s];
                        q[0].max(q[1]).max(q[2].max(q[3]))
                    } else {
                        c.terminal_values()[s].unwrap_or(0.0)
                    }
                })
                .collect(),
        }
    }

    /// Q(s, ·) of every open cell (`None` elsewhere): the learned Q for
    /// control; Q̂ of the learned model for ADP; for TD, which learns U only,
    /// the one-step look-ahead Σ P [r + γ U(s')] through the true model
    /// (the notes: "transition model is needed to extract a policy").
    pub fn q_values(&self) -> Vec<Option<[f64; 4]>> {
        let u = match &self.learner {
            GridLearner::Td(l) => Some(l.utility()),
            _ => None,
        };
        (0..self.env.num_states())
            .map(|s| {
                self.env.is_open(s).then(|| match &self.learner {
                    GridLearner::Control(c) => c.q()[s],
                    GridLearner::Adp(l) => l.q_all(s),
                    GridLearner::Td(_) => self.env.model().q_all(s, u.unwrap_or(&[])),
                })
            })
            .collect()
    }

    /// Continues from a loaded Q table: Q(s, ·) of every open cell from
    /// `cells` (row-major, one entry per cell, as [`super::QTable::cells`]
    /// gives them; check the table against the layout first). Only the
    /// learners that learn Q (Q-learning, SARSA, Dyna-Q) can; TD learns U and
    /// ADP a model, so they refuse. N(s, a), the episodes and the returns
    /// are kept: a Q table does not hold them.
    pub fn load_q(&mut self, cells: &[Option<[f64; 4]>]) -> Result<(), LearnError> {
        let GridLearner::Control(c) = &mut self.learner else {
            return Err(LearnError::QNotLearned(self.config.method.name()));
        };
        if cells.len() != self.env.num_states() {
            return Err(LearnError::PolicyShape {
                got: cells.len(),
                expected: self.env.num_states(),
            });
        }
        for &s in self.env.open_cells() {
            match cells[s] {
                Some(q) => c.set_q(s, q),
                None => return Err(LearnError::NotOpen(self.env.position(s))),
            }
        }
        Ok(())
    }

    /// N(s, a) of real steps, per state.
    pub fn visits(&self) -> Vec<[u64; 4]> {
        match &self.learner {
            GridLearner::Td(l) => l.action_visits().to_vec(),
            GridLearner::Control(c) => c.visits().to_vec(),
            GridLearner::Adp(l) => l.model().counts().to_vec(),
        }
    }

    /// Σ_a N(s, a) per state (the heat map of where the agent has been).
    pub fn state_visits(&self) -> Vec<u64> {
        self.visits().iter().map(|n| n.iter().sum()).collect()
    }

    /// e(s, a) per state, if the learner keeps action traces.
    pub fn action_traces(&self) -> Option<Vec<[f64; 4]>> {
        match &self.learner {
            GridLearner::Control(c) => c
                .traces()
                .map(|e| e.chunks_exact(4).map(|x| [x[0], x[1], x[2], x[3]]).collect()),
            _ => None,
        }
    }

    /// e(s) per state (TD), or Σ_a e(s, a) (SARSA, Q(λ)), if traces are on.
    pub fn state_traces(&self) -> Option<Vec<f64>> {
        match &self.learner {
            GridLearner::Td(l) => l.traces().map(|e| e.to_vec()),
            GridLearner::Control(c) => c.traces().map(|e| e.chunks_exact(4).map(|x| x.iter().sum()).collect()),
            GridLearner::Adp(_) => None,
        }
    }

    /// The greedy actions of every open cell, with ties (Q within
    /// [`solve::TIE_TOLERANCE`] of the best, relative); empty elsewhere.
    pub fn greedy_ties(&self) -> Vec<Vec<Action>> {
        self.q_values()
            .iter()
            .map(|q| match q {
                Some(q) => arg_max(q).1.into_iter().map(Action::from_index).collect(),
                None => Vec::new(),
            })
            .collect()
    }

    /// π(s) = argmax_a Q(s, a), the first of the ties in Up, Right, Down,
    /// Left order; `None` for walls and terminals.
    pub fn greedy_policy(&self) -> Vec<Option<Action>> {
        self.greedy_ties().into_iter().map(|t| t.first().copied()).collect()
    }

    /// P̂(s'|s, a) learned so far (ADP and Dyna-Q), to show beside the true
    /// P ([`GridEnv::true_p`]); `None` for learners without a model.
    pub fn p_hat(&self, s: usize, a: Action) -> Option<Vec<(usize, f64)>> {
        if s >= self.env.num_states() {
            return None;
        }
        match &self.learner {
            GridLearner::Adp(l) => Some(l.p_hat(s, a)),
            GridLearner::Control(c) => c.model().map(|m| m.p_hat(s, a)),
            GridLearner::Td(_) => None,
        }
    }

    /// The learned values in the shape `rl-lab solve` prints: `sweeps` is
    /// the number of episodes, `residual` [`Agent::last_residual`], and
    /// `converged` says the last episode moved no value by
    /// [`solve::DEFAULT_TOLERANCE`] or more (ADP: its last solve converged).
    pub fn report(&self) -> GridReport {
        let (rows, cols) = (self.env.rows(), self.env.cols());
        let u = self.utility();
        let q = self.q_values();
        let ties = self.greedy_ties();
        let at = |r: usize, c: usize| r * cols + c;
        let converged = match &self.learner {
            GridLearner::Adp(l) => l.last_solve().is_some_and(|s| s.convergence == Convergence::Converged),
            _ => self.episodes > 0 && self.last_residual < solve::DEFAULT_TOLERANCE,
        };
        GridReport {
            rows,
            cols,
            utilities: (0..rows)
                .map(|r| {
                    (0..cols)
                        .map(|c| (!self.env.is_wall(at(r, c))).then(|| u[at(r, c)]))
                        .collect()
                })
                .collect(),
            policy: (0..rows)
                .map(|r| (0..cols).map(|c| ties[at(r, c)].first().copied()).collect())
                .collect(),
            q_values: (0..rows)
                .map(|r| {
                    (0..cols)
                        .map(|c| {
                            q[at(r, c)].map(|q| CellQ {
                                up: q[0],
                                right: q[1],
                                down: q[2],
                                left: q[3],
                            })
                        })
                        .collect()
                })
                .collect(),
            sweeps: self.episodes,
            residual: if self.last_residual.is_finite() {
                self.last_residual
            } else {
                0.0
            },
            converged,
            ties: (0..rows)
                .map(|r| (0..cols).map(|c| ties[at(r, c)].clone()).collect())
                .collect(),
        }
    }
}
