//! The cart-pole and the gridworld as [`Environment`]s, with the input
//! features φ(s) a network sees, and [`Task`], any of the three tasks (with
//! [`Catch`]) in one type for a UI to keep in its state.
//!
//! **Cart-pole** ([`CartPoleTask`]): Gymnasium's `CartPole-v1`
//! ([`crate::cartpole::physics`]), actions 0 = push left, 1 = push right,
//! r = +1 per step; an episode *terminates* when the pole falls or the cart
//! leaves the track and is *truncated* (not terminal: its value is not 0) at
//! the step limit. The four state variables are scaled to be of order 1:
//! φ(s) = (x / 2.4, ẋ / 2, θ / 0.2095, θ̇ / 3) — x and θ by their failure
//! thresholds, ẋ and θ̇ by [`VELOCITY_SCALE`] and [`ANGULAR_VELOCITY_SCALE`].
//!
//! **Gridworld** ([`GridTask`]): a layout's [`GridEnv`] (its true P(s'|s, a)
//! and rewards), actions Up, Right, Down, Left. A step pays r as in
//! [`crate::learn`], and the step into a terminal t pays r + γ U(t) (U(t) =
//! R(t) in the state convention, 0 in the transition one) and ends the
//! episode, so the DQN target y = r of a terminal step is exactly the
//! tabular learners' r + γ U(t) and the learned Q is comparable with value
//! iteration's. The features ([`Features`]):
//! - one-hot: φ(s) = e_s, one input per cell — a lookup table in disguise,
//!   which can represent any Q;
//! - coordinates: φ(s) = (2r/(R − 1) − 1, 2c/(C − 1) − 1), two inputs in
//!   [−1, 1] — neighbouring cells get similar values: the network generalises,
//!   and fails where the true Q is not a smooth function of position (walls,
//!   cliffs).

use super::{Catch, Environment, Outcome};
use crate::cartpole::{physics, CartPole, Params, State};
use crate::gridworld::{Action, Gridworld};
use crate::learn::{GridEnv, Start};
use crate::report::{CellQ, GridReport};
use crate::rng::{below, LabRng};
use crate::solve::backup::arg_max as arg_max_ties;
use serde::{Deserialize, Serialize};

/// ẋ is divided by this (m/s) in φ(s).
pub const VELOCITY_SCALE: f64 = 2.0;
/// θ̇ is divided by this (rad/s) in φ(s).
pub const ANGULAR_VELOCITY_SCALE: f64 = 3.0;
/// The cart-pole's actions, by index.
pub const CARTPOLE_ACTIONS: [&str; 2] = ["left", "right"];
/// The gridworld's actions, by index.
pub const GRID_ACTIONS: [&str; 4] = ["up", "right", "down", "left"];

/// The cart-pole as a network's environment.
#[derive(Debug, Clone, PartialEq)]
pub struct CartPoleTask {
    env: CartPole,
}

impl CartPoleTask {
    pub fn new(params: Params) -> Result<CartPoleTask, physics::ParamsError> {
        Ok(CartPoleTask {
            env: CartPole::new(params)?,
        })
    }
    pub fn params(&self) -> &Params {
        self.env.params()
    }
    /// The physical state (x, ẋ, θ, θ̇).
    pub fn state(&self) -> State {
        self.env.state()
    }
    /// Steps taken in the current episode.
    pub fn steps(&self) -> usize {
        self.env.steps()
    }
    /// Starts the episode from a chosen state (to watch a policy from it).
    pub fn reset_to(&mut self, state: State) {
        self.env.reset_to(state);
    }

    /// φ(s) for any state (to ask a network about it).
    pub fn features(&self, s: &State) -> [f64; 4] {
        let p = self.env.params();
        [
            s.x / p.x_threshold,
            s.x_dot / VELOCITY_SCALE,
            s.theta / p.theta_threshold,
            s.theta_dot / ANGULAR_VELOCITY_SCALE,
        ]
    }

    /// A network's outputs (Q per action, or π) over a (θ, θ̇) grid at
    /// x = ẋ = 0: `thetas` columns across ±θ_threshold and `theta_dots` rows
    /// across ±`theta_dot_limit` (row 0 the largest θ̇, as drawn with θ̇ up).
    pub fn phase_picture(
        &self,
        thetas: usize,
        theta_dots: usize,
        theta_dot_limit: f64,
        outputs: impl Fn(&[f64]) -> Vec<f64>,
    ) -> PhasePicture {
        let limit = self.env.params().theta_threshold;
        let axis = |n: usize, half: f64| -> Vec<f64> {
            (0..n)
                .map(|k| {
                    if n == 1 {
                        0.0
                    } else {
                        -half + 2.0 * half * k as f64 / (n - 1) as f64
                    }
                })
                .collect()
        };
        let theta_axis = axis(thetas, limit);
        let mut theta_dot_axis = axis(theta_dots, theta_dot_limit);
        theta_dot_axis.reverse();
        let mut values = Vec::with_capacity(thetas * theta_dots);
        for &td in &theta_dot_axis {
            for &th in &theta_axis {
                values.push(outputs(&self.features(&State::new(0.0, 0.0, th, td))));
            }
        }
        PhasePicture {
            thetas: theta_axis,
            theta_dots: theta_dot_axis,
            values,
        }
    }
}

/// A network's outputs over the (θ, θ̇) plane at x = ẋ = 0.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct PhasePicture {
    /// θ of each column, ascending.
    pub thetas: Vec<f64>,
    /// θ̇ of each row, descending (row 0 at the top).
    pub theta_dots: Vec<f64>,
    /// The outputs per cell, row-major (`row * thetas.len() + col`).
    pub values: Vec<Vec<f64>>,
}

impl PhasePicture {
    /// argmax_a per cell (ties to the lowest index).
    pub fn greedy(&self) -> Vec<usize> {
        self.values.iter().map(|v| super::arg_max(v)).collect()
    }
    /// max_a per cell.
    pub fn max(&self) -> Vec<f64> {
        self.values
            .iter()
            .map(|v| v.iter().copied().fold(f64::NEG_INFINITY, f64::max))
            .collect()
    }
}

impl Environment for CartPoleTask {
    fn name(&self) -> &'static str {
        "cartpole"
    }
    fn observation_size(&self) -> usize {
        4
    }
    fn num_actions(&self) -> usize {
        2
    }
    fn action_names(&self) -> Vec<&'static str> {
        CARTPOLE_ACTIONS.to_vec()
    }
    fn reset(&mut self, rng: &mut LabRng) {
        self.env.reset(rng);
    }
    fn observe(&self, out: &mut [f64]) {
        out.copy_from_slice(&self.features(&self.env.state()));
    }
    fn step(&mut self, action: usize, _rng: &mut LabRng) -> Outcome {
        let t = self.env.step(physics::Action::from_index(action));
        Outcome {
            reward: t.reward,
            terminated: t.terminated,
            truncated: t.truncated,
        }
    }
}

/// The gridworld's input features.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Features {
    /// One input per cell, 1 at the agent's cell.
    #[default]
    OneHot,
    /// (row, column) scaled to [−1, 1].
    Coordinates,
}

impl Features {
    pub fn name(self) -> &'static str {
        match self {
            Features::OneHot => "one-hot",
            Features::Coordinates => "coordinates",
        }
    }
}

/// A gridworld layout as a network's environment.
#[derive(Debug, Clone)]
pub struct GridTask {
    env: GridEnv,
    features: Features,
    start: Start,
    step_cap: usize,
    state: usize,
    t: usize,
}

impl GridTask {
    /// Episodes start per `start` and are cut off after `step_cap` ≥ 1 steps.
    pub fn new(grid: &Gridworld, features: Features, start: Start, step_cap: usize) -> GridTask {
        let env = GridEnv::new(grid);
        let state = env.start().unwrap_or(env.open_cells()[0]);
        GridTask {
            env,
            features,
            start,
            step_cap: step_cap.max(1),
            state,
            t: 0,
        }
    }
    pub fn env(&self) -> &GridEnv {
        &self.env
    }
    pub fn features(&self) -> Features {
        self.features
    }
    /// The layout's γ (the DQN on a layout should use it).
    pub fn discount(&self) -> f64 {
        self.env.discount()
    }
    /// The agent's cell.
    pub fn cell(&self) -> usize {
        self.state
    }

    /// φ(s) of cell `s`.
    pub fn observation_of(&self, s: usize) -> Vec<f64> {
        let mut out = vec![0.0; self.observation_size()];
        self.write_features(s, &mut out);
        out
    }

    fn write_features(&self, s: usize, out: &mut [f64]) {
        match self.features {
            Features::OneHot => {
                out.fill(0.0);
                out[s] = 1.0;
            }
            Features::Coordinates => {
                let (r, c) = self.env.position(s);
                let scale = |v: usize, n: usize| {
                    if n <= 1 {
                        0.0
                    } else {
                        2.0 * v as f64 / (n - 1) as f64 - 1.0
                    }
                };
                out[0] = scale(r, self.env.rows());
                out[1] = scale(c, self.env.cols());
            }
        }
    }

    /// Q per cell (as [`GridTask::q_table`] gives it) in the shape
    /// `rl-lab solve` prints: U = max_a Q on open cells, U(t) = R(t) or 0 on
    /// terminals (what the targets use), the greedy policy with ties
    /// (within [`crate::solve::TIE_TOLERANCE`]); `sweeps` = episodes and
    /// `residual` as given, `converged` when the residual is below
    /// [`crate::solve::DEFAULT_TOLERANCE`].
    pub fn report(&self, q: &[Option<[f64; 4]>], episodes: usize, residual: f64) -> GridReport {
        let (rows, cols) = (self.env.rows(), self.env.cols());
        let at = |r: usize, c: usize| r * cols + c;
        let ties: Vec<Vec<Action>> = q
            .iter()
            .map(|cell| match cell {
                Some(v) => arg_max_ties(v).1.into_iter().map(Action::from_index).collect(),
                None => Vec::new(),
            })
            .collect();
        let utility = |s: usize| -> Option<f64> {
            if self.env.is_wall(s) {
                None
            } else if let Some(v) = q[s] {
                Some(v.iter().copied().fold(f64::NEG_INFINITY, f64::max))
            } else {
                Some(self.env.terminal_value(s))
            }
        };
        GridReport {
            rows,
            cols,
            utilities: (0..rows)
                .map(|r| (0..cols).map(|c| utility(at(r, c))).collect())
                .collect(),
            policy: (0..rows)
                .map(|r| (0..cols).map(|c| ties[at(r, c)].first().copied()).collect())
                .collect(),
            q_values: (0..rows)
                .map(|r| {
                    (0..cols)
                        .map(|c| {
                            q[at(r, c)].map(|v| CellQ {
                                up: v[0],
                                right: v[1],
                                down: v[2],
                                left: v[3],
                            })
                        })
                        .collect()
                })
                .collect(),
            sweeps: episodes,
            residual,
            converged: residual < crate::solve::DEFAULT_TOLERANCE,
            ties: (0..rows)
                .map(|r| (0..cols).map(|c| ties[at(r, c)].clone()).collect())
                .collect(),
        }
    }

    /// A network's Q(s, ·) for every open cell (`None` for walls and
    /// terminals), in the shape of [`crate::learn::Agent::q_values`].
    pub fn q_table(&self, q: impl Fn(&[f64]) -> Vec<f64>) -> Vec<Option<[f64; 4]>> {
        (0..self.env.num_states())
            .map(|s| {
                self.env.is_open(s).then(|| {
                    let v = q(&self.observation_of(s));
                    [v[0], v[1], v[2], v[3]]
                })
            })
            .collect()
    }
}

impl Environment for GridTask {
    fn name(&self) -> &'static str {
        "gridworld"
    }
    fn observation_size(&self) -> usize {
        match self.features {
            Features::OneHot => self.env.num_states(),
            Features::Coordinates => 2,
        }
    }
    fn num_actions(&self) -> usize {
        4
    }
    fn action_names(&self) -> Vec<&'static str> {
        GRID_ACTIONS.to_vec()
    }
    fn reset(&mut self, rng: &mut LabRng) {
        let open = self.env.open_cells();
        self.state = match (self.start, self.env.start()) {
            (Start::Layout, Some(s)) => s,
            _ => open[below(rng, open.len())],
        };
        self.t = 0;
    }
    fn observe(&self, out: &mut [f64]) {
        self.write_features(self.state, out);
    }
    fn step(&mut self, action: usize, rng: &mut LabRng) -> Outcome {
        if !self.env.is_open(self.state) {
            return Outcome {
                reward: 0.0,
                terminated: true,
                truncated: false,
            };
        }
        let tr = self.env.sample_open(self.state, action.min(3), rng);
        self.t += 1;
        self.state = tr.next;
        let reward = if tr.done {
            tr.reward + self.env.discount() * tr.terminal_reward
        } else {
            tr.reward
        };
        Outcome {
            reward,
            terminated: tr.done,
            truncated: !tr.done && self.t >= self.step_cap,
        }
    }
}

/// Any of the three tasks (the gridworld boxed: it is the largest).
#[derive(Debug, Clone)]
pub enum Task {
    CartPole(CartPoleTask),
    Grid(Box<GridTask>),
    Catch(Catch),
}

impl Task {
    fn inner(&self) -> &dyn Environment {
        match self {
            Task::CartPole(t) => t,
            Task::Grid(t) => t.as_ref(),
            Task::Catch(t) => t,
        }
    }
    fn inner_mut(&mut self) -> &mut dyn Environment {
        match self {
            Task::CartPole(t) => t,
            Task::Grid(t) => t.as_mut(),
            Task::Catch(t) => t,
        }
    }
}

impl Environment for Task {
    fn name(&self) -> &'static str {
        self.inner().name()
    }
    fn observation_size(&self) -> usize {
        self.inner().observation_size()
    }
    fn num_actions(&self) -> usize {
        self.inner().num_actions()
    }
    fn action_names(&self) -> Vec<&'static str> {
        self.inner().action_names()
    }
    fn reset(&mut self, rng: &mut LabRng) {
        self.inner_mut().reset(rng)
    }
    fn observe(&self, out: &mut [f64]) {
        self.inner().observe(out)
    }
    fn step(&mut self, action: usize, rng: &mut LabRng) -> Outcome {
        self.inner_mut().step(action, rng)
    }
}

/// The gridworld action of index `a`.
pub fn grid_action(a: usize) -> Action {
    Action::from_index(a)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::gridworld::presets;

    #[test]
    fn grid_features_and_terminal_rewards() {
        let g = presets::find("aima-4x3").unwrap().layout();
        let mut task = GridTask::new(&g, Features::Coordinates, Start::Layout, 100);
        let mut rng = LabRng::new(0);
        task.reset(&mut rng);
        let mut obs = [0.0; 2];
        task.observe(&mut obs);
        assert_eq!(obs, [1.0, -1.0]); // the start (2, 0): bottom left
        let one_hot = GridTask::new(&g, Features::OneHot, Start::Layout, 100);
        assert_eq!(one_hot.observation_size(), 12);
        assert_eq!(one_hot.observation_of(g.index(0, 3))[3], 1.0);
        // Into +1 from (0, 2), noise off: r = R(s) + γ R(t) = −0.04 + 1.
        let g0 = g
            .with_params(crate::gridworld::Params {
                noise: 0.0,
                ..*g.params()
            })
            .unwrap();
        let mut t = GridTask::new(&g0, Features::OneHot, Start::Layout, 100);
        t.state = g0.index(0, 2);
        let out = t.step(1, &mut rng);
        assert!(out.terminated && (out.reward - 0.96).abs() < 1e-12, "{out:?}");
    }

    #[test]
    fn cartpole_truncates_at_the_limit_without_terminating() {
        let mut task = CartPoleTask::new(Params {
            max_steps: 3,
            ..Params::default()
        })
        .unwrap();
        task.reset_to(State::ZERO);
        let outs: Vec<Outcome> = (0..3).map(|k| task.step(k % 2, &mut LabRng::new(0))).collect();
        assert!(outs[2].truncated && !outs[2].terminated && !outs[1].done());
        let p = task.phase_picture(3, 2, 1.0, |phi| vec![phi[2], -phi[2]]);
        assert_eq!(p.values.len(), 6);
        assert_eq!(p.greedy(), vec![1, 0, 0, 1, 0, 0]);
        assert_eq!(p.theta_dots, vec![1.0, -1.0]);
    }
}
