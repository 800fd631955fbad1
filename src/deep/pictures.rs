//! What the Deep RL view draws, as plain data computed in the core (so it is
//! tested natively): the learning curves with the target-network syncs, the
//! replay memory D — for the cart-pole a scatter of the stored states
//! (θ, θ̇) coloured by action with the last minibatch picked out, for the
//! gridworld and Catch a heat map of where the stored states are — the
//! histogram of the minibatch's TD errors δ_j = y_j − Q(φ_j, a_j; θ), the
//! strongest weights of each layer, and a learned Q per gridworld cell
//! turned into values and greedy arrows.

use super::dqn::{Minibatch, TargetSync};
use super::replay::ReplayMemory;
use super::tasks::{GridTask, ANGULAR_VELOCITY_SCALE};
use super::EpisodeStats;
use crate::learn::GridEnv;
use crate::nn::LayerMagnitudes;
use crate::solve::backup::arg_max as arg_max_ties;
use crate::solve::Greedy;

/// At most this many target-network syncs are marked on a chart (evenly
/// chosen among all of them when there are more).
pub const MAX_SYNC_MARKS: usize = 200;

/// The per-episode series of a run, for the charts.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Curves {
    /// Σ_t r_t per episode.
    pub returns: Vec<f64>,
    /// Mean loss of the episode's gradient steps (NaN: none were made).
    pub loss: Vec<f64>,
    /// Mean max_a Q(s, a) over the episode's states (DQN), or the
    /// baseline's mean V(s) (REINFORCE).
    pub value: Vec<f64>,
    /// ε at the episode's last step (DQN).
    pub epsilon: Vec<f64>,
    /// The episodes (1-based, the x axis of the charts) during which θ⁻ ← θ
    /// happened, at most [`MAX_SYNC_MARKS`] of them.
    pub syncs: Vec<usize>,
    /// How many syncs there were in all.
    pub sync_count: usize,
}

impl Curves {
    pub fn of(episodes: &[EpisodeStats], syncs: &[TargetSync]) -> Curves {
        let marks: Vec<usize> = syncs.iter().map(|s| s.episode + 1).collect();
        let chosen = if marks.len() <= MAX_SYNC_MARKS {
            marks.clone()
        } else {
            (0..MAX_SYNC_MARKS)
                .map(|k| marks[k * (marks.len() - 1) / (MAX_SYNC_MARKS - 1)])
                .collect()
        };
        Curves {
            returns: episodes.iter().map(|e| e.return_).collect(),
            loss: episodes.iter().map(|e| e.mean_loss.unwrap_or(f64::NAN)).collect(),
            value: episodes.iter().map(|e| e.mean_value).collect(),
            epsilon: episodes.iter().map(|e| e.epsilon).collect(),
            syncs: chosen,
            sync_count: syncs.len(),
        }
    }
}

/// The cart-pole's replay memory as points (θ, θ̇) in radians and rad/s.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct ReplayScatter {
    /// The stored states shown (every `stride`-th slot).
    pub theta: Vec<f64>,
    pub theta_dot: Vec<f64>,
    /// a_t of each shown state (0 = left, 1 = right).
    pub action: Vec<usize>,
    /// The last minibatch's states (every one, repeats included).
    pub batch_theta: Vec<f64>,
    pub batch_theta_dot: Vec<f64>,
    pub batch_action: Vec<usize>,
    /// Transitions stored, N, and the stride of the shown sample.
    pub len: usize,
    pub capacity: usize,
    pub stride: usize,
}

impl ReplayScatter {
    /// At most `max_points` of the stored states (every k-th slot), and the
    /// whole last minibatch. φ holds θ/θ_threshold and θ̇/3
    /// ([`super::tasks::CartPoleTask::features`]); they are scaled back.
    pub fn of(
        memory: &ReplayMemory,
        batch: Option<&Minibatch>,
        theta_threshold: f64,
        max_points: usize,
    ) -> ReplayScatter {
        let len = memory.len();
        let stride = len.div_ceil(max_points.max(1)).max(1);
        let mut out = ReplayScatter {
            len,
            capacity: memory.capacity(),
            stride,
            ..ReplayScatter::default()
        };
        if memory.observation_size() < 4 {
            return out;
        }
        let add = |slot: usize, theta: &mut Vec<f64>, theta_dot: &mut Vec<f64>, action: &mut Vec<usize>| {
            if let Some(t) = memory.get(slot) {
                theta.push(t.state[2] * theta_threshold);
                theta_dot.push(t.state[3] * ANGULAR_VELOCITY_SCALE);
                action.push(t.action);
            }
        };
        for slot in (0..len).step_by(stride) {
            add(slot, &mut out.theta, &mut out.theta_dot, &mut out.action);
        }
        if let Some(b) = batch {
            for &slot in &b.indices {
                add(
                    slot,
                    &mut out.batch_theta,
                    &mut out.batch_theta_dot,
                    &mut out.batch_action,
                );
            }
        }
        out
    }
}

/// Where the replay memory's states are, as counts over a grid of cells:
/// the gridworld's cells, or the pixels of Catch's screen.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct ReplayHeat {
    pub rows: usize,
    pub cols: usize,
    /// Stored states per cell, row-major.
    pub counts: Vec<f64>,
    /// States of the last minibatch per cell.
    pub batch: Vec<f64>,
    pub len: usize,
    pub capacity: usize,
}

impl ReplayHeat {
    /// Catch: the stored screens summed pixel by pixel (each screen lights
    /// the ball and the paddle).
    pub fn of_screens(memory: &ReplayMemory, batch: Option<&Minibatch>, rows: usize, cols: usize) -> ReplayHeat {
        let n = rows * cols;
        let mut out = ReplayHeat {
            rows,
            cols,
            counts: vec![0.0; n],
            batch: vec![0.0; n],
            len: memory.len(),
            capacity: memory.capacity(),
        };
        if memory.observation_size() != n {
            return out;
        }
        for t in memory.iter() {
            for (c, v) in out.counts.iter_mut().zip(t.state) {
                *c += v;
            }
        }
        for &slot in batch.map_or(&[][..], |b| &b.indices[..]) {
            if let Some(t) = memory.get(slot) {
                for (c, v) in out.batch.iter_mut().zip(t.state) {
                    *c += v;
                }
            }
        }
        out
    }

    /// The gridworld: stored states per cell.
    pub fn of_cells(memory: &ReplayMemory, batch: Option<&Minibatch>, task: &GridTask) -> ReplayHeat {
        let env = task.env();
        let (rows, cols) = (env.rows(), env.cols());
        let mut out = ReplayHeat {
            rows,
            cols,
            counts: vec![0.0; rows * cols],
            batch: vec![0.0; rows * cols],
            len: memory.len(),
            capacity: memory.capacity(),
        };
        for t in memory.iter() {
            if let Some(s) = cell_of(task, t.state) {
                out.counts[s] += 1.0;
            }
        }
        for &slot in batch.map_or(&[][..], |b| &b.indices[..]) {
            if let Some(s) = memory.get(slot).and_then(|t| cell_of(task, t.state)) {
                out.batch[s] += 1.0;
            }
        }
        out
    }
}

/// The cell whose features are `phi` (the inverse of
/// [`GridTask::observation_of`]), if any.
pub fn cell_of(task: &GridTask, phi: &[f64]) -> Option<usize> {
    let env = task.env();
    let (rows, cols) = (env.rows(), env.cols());
    match task.features() {
        super::Features::OneHot => phi.iter().position(|&v| v == 1.0),
        super::Features::Coordinates => {
            let back = |v: f64, n: usize| -> usize {
                if n <= 1 {
                    0
                } else {
                    (((v + 1.0) / 2.0) * (n - 1) as f64).round().clamp(0.0, (n - 1) as f64) as usize
                }
            };
            let (r, c) = (back(*phi.first()?, rows), back(*phi.get(1)?, cols));
            Some(r * cols + c)
        }
    }
}

/// Counts of values in equal bins over [lo, hi].
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Histogram {
    pub lo: f64,
    pub hi: f64,
    pub counts: Vec<usize>,
}

impl Histogram {
    /// `bins` ≥ 1 bins over [−m, m], m = max |v| (a range symmetric about 0,
    /// so a TD error's sign is read off the middle); non-finite values are
    /// left out. The last bin includes its right edge.
    pub fn symmetric(values: &[f64], bins: usize) -> Histogram {
        let bins = bins.max(1);
        let m = values
            .iter()
            .filter(|v| v.is_finite())
            .fold(0.0_f64, |m, v| m.max(v.abs()));
        let m = if m > 0.0 { m } else { 1.0 };
        let mut counts = vec![0; bins];
        for v in values.iter().filter(|v| v.is_finite()) {
            let k = (((v + m) / (2.0 * m)) * bins as f64)
                .floor()
                .clamp(0.0, (bins - 1) as f64) as usize;
            counts[k] += 1;
        }
        Histogram { lo: -m, hi: m, counts }
    }

    /// The values counted.
    pub fn total(&self) -> usize {
        self.counts.iter().sum()
    }
}

/// One weight of a layer picked for drawing.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Edge {
    pub input: usize,
    pub output: usize,
    /// |W_ji| / max |W| of the layer, in [0, 1].
    pub level: f64,
}

/// The `k` largest |W_ji| of a layer (all when it has at most `k`), each
/// with its level relative to the layer's largest, largest last (so the
/// strongest lines are drawn on top).
pub fn strongest_edges(layer: &LayerMagnitudes, k: usize) -> Vec<Edge> {
    let max = if layer.max_abs > 0.0 { layer.max_abs } else { 1.0 };
    let mut order: Vec<usize> = (0..layer.weights.len()).collect();
    if order.len() > k {
        order.select_nth_unstable_by(k, |&a, &b| layer.weights[b].total_cmp(&layer.weights[a]));
        order.truncate(k);
    }
    order.sort_by(|&a, &b| layer.weights[a].total_cmp(&layer.weights[b]).then(a.cmp(&b)));
    order
        .into_iter()
        .map(|w| Edge {
            input: w % layer.inputs.max(1),
            output: w / layer.inputs.max(1),
            level: (layer.weights[w] / max).clamp(0.0, 1.0),
        })
        .collect()
}

/// A Q per gridworld cell as a grid view draws it: U(s) = max_a Q(s, a) on
/// open cells, U(t) on terminals (R(t) or 0, as the targets use), the
/// greedy actions with ties.
#[derive(Debug, Clone, PartialEq)]
pub struct GridValues {
    pub utility: Vec<f64>,
    pub greedy: Greedy,
    pub q: Vec<Option<[f64; 4]>>,
}

impl GridValues {
    pub fn of(env: &GridEnv, q: Vec<Option<[f64; 4]>>) -> GridValues {
        let n = env.num_states();
        let mut utility = vec![0.0; n];
        let mut action = vec![None; n];
        let mut ties = vec![Vec::new(); n];
        for s in 0..n {
            match q.get(s).copied().flatten() {
                Some(v) if env.is_open(s) => {
                    let (best, t) = arg_max_ties(&v);
                    utility[s] = best;
                    action[s] = t.first().copied();
                    ties[s] = t;
                }
                _ if env.is_terminal(s) => utility[s] = env.terminal_value(s),
                _ => {}
            }
        }
        GridValues {
            utility,
            greedy: Greedy { action, ties },
            q,
        }
    }

    /// The cells where the greedy actions of `self` and `other` share none
    /// (open cells of both only).
    pub fn disagreements(&self, other: &GridValues) -> Vec<usize> {
        (0..self.greedy.ties.len().min(other.greedy.ties.len()))
            .filter(|&s| {
                let (a, b) = (&self.greedy.ties[s], &other.greedy.ties[s]);
                !a.is_empty() && !b.is_empty() && !a.iter().any(|x| b.contains(x))
            })
            .collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::deep::{Catch, Dqn, DqnConfig, Environment, Features};
    use crate::gridworld::presets;
    use crate::learn::Start;
    use crate::nn::{Activation, Network};
    use crate::rng::LabRng;

    #[test]
    fn the_histogram_counts_every_finite_value_once_symmetric_about_zero() {
        let v = [-2.0, -0.1, 0.0, 0.1, 1.0, 2.0, f64::NAN];
        let h = Histogram::symmetric(&v, 4);
        assert_eq!((h.lo, h.hi), (-2.0, 2.0));
        // Bins [−2, −1), [−1, 0), [0, 1), [1, 2].
        assert_eq!(h.counts, vec![1, 1, 2, 2]);
        assert_eq!(h.total(), 6);
        assert_eq!(Histogram::symmetric(&[], 3).counts, vec![0, 0, 0]);
    }

    #[test]
    fn the_strongest_edges_are_the_largest_weights() {
        let net = Network::new(&[3, 4], Activation::Identity, Activation::Identity, &mut LabRng::new(2)).unwrap();
        let m = &net.magnitudes()[0];
        let edges = strongest_edges(m, 5);
        assert_eq!(edges.len(), 5);
        let mut sorted = m.weights.clone();
        sorted.sort_by(|a, b| b.total_cmp(a));
        // Largest last, level 1 for the largest.
        assert_eq!(edges[4].level, 1.0);
        let shown: Vec<f64> = edges.iter().map(|e| m.weights[e.output * 3 + e.input]).collect();
        let mut want = sorted[..5].to_vec();
        want.reverse();
        assert_eq!(shown, want);
        assert_eq!(strongest_edges(m, 100).len(), 12);
    }

    #[test]
    fn the_replay_pictures_count_what_is_stored() {
        let mut dqn = Dqn::new(
            Catch::new(),
            DqnConfig {
                learning_starts: 20,
                ..DqnConfig::catch()
            },
        )
        .unwrap();
        dqn.train_steps(45); // 5 games of 9 steps
        let heat = ReplayHeat::of_screens(dqn.replay(), dqn.last_batch(), 10, 5);
        // Every stored screen lights two pixels (ball and paddle).
        assert_eq!(heat.counts.iter().sum::<f64>(), 2.0 * 45.0);
        assert_eq!(heat.batch.iter().sum::<f64>(), 2.0 * 32.0);
        // The paddle is always in the bottom row.
        assert_eq!(heat.counts[45..].iter().sum::<f64>(), 45.0);

        let g = presets::find("aima-4x3").unwrap().layout();
        for features in [Features::OneHot, Features::Coordinates] {
            let task = GridTask::new(&g, features, Start::RandomOpen, 100);
            for s in task.env().open_cells().to_vec() {
                assert_eq!(cell_of(&task, &task.observation_of(s)), Some(s));
            }
            let mut dqn = Dqn::new(task, DqnConfig::gridworld(1.0)).unwrap();
            dqn.train_steps(300);
            let heat = ReplayHeat::of_cells(dqn.replay(), dqn.last_batch(), dqn.env());
            assert_eq!(heat.counts.iter().sum::<f64>(), 300.0);
            assert_eq!(heat.counts[g.index(1, 1)], 0.0, "the wall holds nothing");
        }
    }

    #[test]
    fn the_scatter_scales_the_features_back_to_radians() {
        use crate::cartpole::Params;
        use crate::deep::CartPoleTask;
        let task = CartPoleTask::new(Params::default()).unwrap();
        let mut dqn = Dqn::new(
            task,
            DqnConfig {
                learning_starts: 50,
                ..DqnConfig::cartpole()
            },
        )
        .unwrap();
        dqn.train_steps(120);
        let limit = Params::default().theta_threshold;
        let s = ReplayScatter::of(dqn.replay(), dqn.last_batch(), limit, 50);
        assert_eq!((s.len, s.stride, s.theta.len()), (120, 3, 40));
        assert_eq!(s.batch_theta.len(), 64);
        let first = dqn.replay().get(0).unwrap();
        assert_eq!(s.theta[0], first.state[2] * limit);
        assert_eq!(s.action[0], first.action);
        // Stored states are within the failure limits (the last may just pass them).
        assert!(s.theta.iter().all(|t| t.abs() < 2.0 * limit));
        let mut obs = vec![0.0; 4];
        dqn.env().observe(&mut obs);
    }

    #[test]
    fn grid_values_take_the_max_and_the_ties() {
        let g = presets::find("aima-4x3").unwrap().layout();
        let env = GridEnv::new(&g);
        let mut q = vec![None; 12];
        q[g.index(2, 0)] = Some([1.0, 1.0, 0.0, -1.0]);
        q[g.index(0, 0)] = Some([0.0, 0.5, 0.0, 0.0]);
        let v = GridValues::of(&env, q.clone());
        assert_eq!(v.utility[g.index(2, 0)], 1.0);
        assert_eq!(v.greedy.ties[g.index(2, 0)], vec![0, 1]);
        assert_eq!(v.utility[g.index(0, 3)], 1.0, "the +1 terminal");
        assert_eq!(v.greedy.action[g.index(0, 3)], None);
        let mut other = q;
        other[g.index(0, 0)] = Some([0.0, 0.0, 0.9, 0.0]);
        assert_eq!(v.disagreements(&GridValues::of(&env, other)), vec![g.index(0, 0)]);
    }
}
