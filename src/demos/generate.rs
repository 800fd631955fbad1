//! Demonstrations generated from a policy: the optimal one (value
//! iteration's greedy policy of the layout, ties to the first action in
//! `Up, Right, Down, Left` order), the uniform random policy, or given
//! arrows (the lecturer's); optionally a noisy expert that takes a uniformly
//! random action with probability ε,
//!
//! ```text
//! a_k = π(s_k) with probability 1 − ε, a uniformly random action with probability ε,
//! ```
//!
//! recording the action it took. Moves follow the layout's P(s'|s, a)
//! ([`Execution::LayoutNoise`], sampled exactly as the learners' [`GridEnv`]
//! does) or go where the action points ([`Execution::NoiseFree`]).
//!
//! Every start cell gets `episodes_per_start` trajectories, the starts in the
//! order given. Each ends at a terminal or after `step_cap` steps. The draws,
//! from one [`LabRng`] seeded with `seed`, are per step: one `unit` for the ε
//! test when ε > 0, one `below(4)` when the action is random, one `next_u64`
//! for the move under noise; so a seed gives the same file on every platform.

use super::{DemoError, Demonstrations, Step, Trajectory, MAX_TOTAL_STEPS, MAX_TRAJECTORIES, MAX_TRAJECTORY_STEPS};
use crate::gridworld::{Action, Gridworld};
use crate::learn::{optimal_policy, FixedPolicy, GridEnv};
use crate::rng::{below, chance, LabRng};
use rand::RngCore;
use serde::{Deserialize, Serialize};

/// Steps after which a generated trajectory is cut off unless told otherwise.
pub const DEFAULT_STEP_CAP: usize = 100;

/// Whose actions are demonstrated.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Expert {
    /// Value iteration's greedy policy of the layout.
    Optimal,
    /// π(a|s) = 1/4.
    UniformRandom,
    /// Given arrows, one per cell (row-major); every open cell needs one.
    Arrows(Vec<Option<Action>>),
}

/// How a demonstrated action moves the agent.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "snake_case")]
pub enum Execution {
    /// s' ~ P(·|s, a) of the layout.
    #[default]
    LayoutNoise,
    /// s' = the cell the action points to (the cell itself when blocked).
    NoiseFree,
}

/// What to generate.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Generation {
    pub expert: Expert,
    /// ε ∈ [0, 1].
    pub epsilon: f64,
    /// Open cells, `(row, col)`.
    pub starts: Vec<(usize, usize)>,
    pub episodes_per_start: usize,
    pub step_cap: usize,
    pub execution: Execution,
    pub seed: u64,
}

impl Generation {
    /// The optimal expert with ε = 0, one episode from each start
    /// under the layout's noise, [`DEFAULT_STEP_CAP`], seed 0.
    pub fn optimal(starts: Vec<(usize, usize)>) -> Self {
        Generation {
            expert: Expert::Optimal,
            epsilon: 0.0,
            starts,
            episodes_per_start: 1,
            step_cap: DEFAULT_STEP_CAP,
            execution: Execution::LayoutNoise,
            seed: 0,
        }
    }
}

/// Moves the agent on a layout, under its noise or noise-free.
#[derive(Debug, Clone)]
pub(crate) struct Mover {
    env: GridEnv,
    pub execution: Execution,
}

impl Mover {
    pub fn new(grid: &Gridworld, execution: Execution) -> Self {
        Mover {
            env: GridEnv::new(grid),
            execution,
        }
    }
    pub fn env(&self) -> &GridEnv {
        &self.env
    }
    /// s' from the open cell `s`.
    pub fn next<R: RngCore + ?Sized>(&self, s: usize, action: Action, rng: &mut R) -> usize {
        match self.execution {
            Execution::NoiseFree => self.env.model().destination(s, action),
            Execution::LayoutNoise => {
                self.env
                    .sample(s, action, rng)
                    .expect("the mover is only asked to move from open cells")
                    .next
            }
        }
    }
}

/// An open cell, or the error that says why not.
pub(crate) fn open_cell(grid: &Gridworld, (row, col): (usize, usize), what: &str) -> Result<usize, DemoError> {
    if row >= grid.rows() || col >= grid.cols() {
        return Err(DemoError::Setting(format!(
            "{what} row {row}, col {col} is outside the {} × {} grid (rows 0–{}, cols 0–{}, row 0 at the top)",
            grid.rows(),
            grid.cols(),
            grid.rows() - 1,
            grid.cols() - 1
        )));
    }
    if !grid.cell(row, col).is_open() {
        let kind = if grid.cell(row, col).is_wall() {
            "a wall"
        } else {
            "a terminal"
        };
        return Err(DemoError::Setting(format!(
            "{what} row {row}, col {col} is {kind}: it must be an open cell"
        )));
    }
    Ok(grid.index(row, col))
}

/// Generates demonstrations on `grid`.
pub fn generate(grid: &Gridworld, config: &Generation) -> Result<Demonstrations, DemoError> {
    if !(0.0..=1.0).contains(&config.epsilon) {
        return Err(DemoError::Setting(format!(
            "ε = {} is out of range: it must lie in [0, 1]",
            config.epsilon
        )));
    }
    if config.starts.is_empty() {
        return Err(DemoError::Setting("no start cell: give at least one".into()));
    }
    if config.episodes_per_start == 0 {
        return Err(DemoError::Setting("episodes per start must be at least 1".into()));
    }
    if !(1..=MAX_TRAJECTORY_STEPS).contains(&config.step_cap) {
        return Err(DemoError::Setting(format!(
            "step cap {} is out of range: it must lie in 1–{MAX_TRAJECTORY_STEPS}",
            config.step_cap
        )));
    }
    let count = config.starts.len().saturating_mul(config.episodes_per_start);
    if count > MAX_TRAJECTORIES {
        return Err(DemoError::TooManyTrajectories { count });
    }
    if count.saturating_mul(config.step_cap) > MAX_TOTAL_STEPS {
        return Err(DemoError::Setting(format!(
            "{count} trajectories of up to {} steps could exceed {MAX_TOTAL_STEPS} steps in all: lower the episodes or the step cap",
            config.step_cap
        )));
    }
    let starts = config
        .starts
        .iter()
        .map(|&cell| open_cell(grid, cell, "start"))
        .collect::<Result<Vec<usize>, DemoError>>()?;
    let arrows: Option<Vec<Option<Action>>> = match &config.expert {
        Expert::UniformRandom => None,
        Expert::Optimal => match optimal_policy(grid) {
            FixedPolicy::Deterministic(p) => Some(p),
            FixedPolicy::UniformRandom => None,
        },
        Expert::Arrows(p) => {
            if p.len() != grid.cells().len() {
                return Err(DemoError::Setting(format!(
                    "the policy has {} arrows but the grid has {} cells",
                    p.len(),
                    grid.cells().len()
                )));
            }
            if let Some(s) = (0..p.len()).find(|&s| grid.cells()[s].is_open() && p[s].is_none()) {
                let (row, col) = grid.position(s);
                return Err(DemoError::Setting(format!(
                    "the policy gives no arrow for the open cell row {row}, col {col}"
                )));
            }
            Some(p.clone())
        }
    };
    let mover = Mover::new(grid, config.execution);
    let env = mover.env();
    let mut rng = LabRng::new(config.seed);
    let mut trajectories = Vec::with_capacity(count);
    for &start in &starts {
        for _ in 0..config.episodes_per_start {
            let mut s = start;
            let mut steps = Vec::new();
            let mut end = None;
            for _ in 0..config.step_cap {
                let random = match &arrows {
                    None => true,
                    Some(_) => config.epsilon > 0.0 && chance(&mut rng, config.epsilon),
                };
                let action = match &arrows {
                    Some(p) if !random => p[s].expect("every open cell has an arrow (checked above)"),
                    _ => Action::from_index(below(&mut rng, 4)),
                };
                let next = mover.next(s, action, &mut rng);
                let (row, col) = grid.position(s);
                steps.push(Step { row, col, action });
                s = next;
                if env.is_terminal(s) {
                    end = Some(grid.position(s));
                    break;
                }
            }
            trajectories.push(Trajectory {
                steps,
                end: Some(end.unwrap_or_else(|| grid.position(s))),
            });
        }
    }
    Ok(Demonstrations { trajectories })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::gridworld::presets;

    #[test]
    fn noise_free_optimal_demonstration_follows_the_arrows() {
        let g = presets::find("aima-4x3").unwrap().layout();
        let mut config = Generation::optimal(vec![(2, 0)]);
        config.execution = Execution::NoiseFree;
        let d = generate(&g, &config).unwrap();
        d.validate(&g).unwrap();
        let cells: Vec<(usize, usize)> = d.trajectories[0].cells().collect();
        // AIMA Figure 17.2: up, up, right, right, right.
        assert_eq!(cells, vec![(2, 0), (1, 0), (0, 0), (0, 1), (0, 2), (0, 3)]);
    }

    #[test]
    fn seeded_and_valid_under_noise() {
        let g = presets::find("aima-4x3").unwrap().layout();
        let mut config = Generation::optimal(vec![(2, 0), (2, 2)]);
        config.epsilon = 0.3;
        config.episodes_per_start = 20;
        config.seed = 9;
        let a = generate(&g, &config).unwrap();
        assert_eq!(a.len(), 40);
        a.validate(&g).unwrap();
        assert_eq!(a, generate(&g, &config).unwrap());
        config.seed = 10;
        assert_ne!(a, generate(&g, &config).unwrap());
        assert!(a.trajectories[..20].iter().all(|t| t.steps[0].cell() == (2, 0)));
    }

    #[test]
    fn bad_settings_are_errors() {
        let g = presets::find("aima-4x3").unwrap().layout();
        let e = generate(&g, &Generation::optimal(vec![(1, 1)])).unwrap_err();
        assert!(e.to_string().contains("is a wall"), "{e}");
        let e = generate(&g, &Generation::optimal(vec![(5, 0)])).unwrap_err();
        assert!(e.to_string().contains("outside"), "{e}");
        let mut c = Generation::optimal(vec![(2, 0)]);
        c.epsilon = 1.5;
        assert!(generate(&g, &c).is_err());
        c.epsilon = 0.0;
        c.expert = Expert::Arrows(vec![None; 12]);
        assert!(generate(&g, &c).unwrap_err().to_string().contains("no arrow"));
    }
}
