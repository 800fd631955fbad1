//! Behaviour cloning on the grid (Dresden lecture, "Imitation learning: the
//! agent learns a policy that mimics the expert … doesn't generalize well:
//! can fail in unseen states"). With N(s, a) the number of demonstrated
//! steps that took action a in cell s,
//!
//! ```text
//! π_BC(s) = argmax_a N(s, a)   where Σ_a N(s, a) > 0,   nothing elsewhere.
//! ```
//!
//! Ties are all kept ([`BehaviourClone::ties`]); the clone acts by the first
//! of them in `Up, Right, Down, Left` order, as the greedy policies do.
//! [`BehaviourClone::rollout`] runs the clone from a start until it reaches a
//! terminal, the step cap, or a cell where no demonstration passed — where it
//! has no action and is lost.

use super::generate::{open_cell, Execution, Mover};
use super::{DemoError, Demonstrations, Step, Trajectory, MAX_TRAJECTORY_STEPS};
use crate::gridworld::{Action, Gridworld};
use crate::rng::LabRng;
use serde::Serialize;

/// The cloned policy.
#[derive(Debug, Clone, PartialEq)]
pub struct BehaviourClone {
    rows: usize,
    cols: usize,
    /// N(s, a) per cell.
    counts: Vec<[u32; 4]>,
    /// argmax_a N(s, a), all ties; empty where no demonstration passed.
    ties: Vec<Vec<Action>>,
}

/// How a run of the clone ended.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case", tag = "end")]
pub enum CloneEnd {
    /// It reached the terminal at `at`.
    Terminal { at: (usize, usize) },
    /// It was still going after the step cap.
    StepCap,
    /// It reached `at`, where no demonstration passed, after `steps` moves.
    Unseen { at: (usize, usize), steps: usize },
}

/// One run of the clone: the path (its end is the last cell) and how it ended.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct CloneRun {
    pub steps: Vec<Step>,
    pub last: (usize, usize),
    pub end: CloneEnd,
}

impl CloneRun {
    /// The path as a trajectory (for drawing like a demonstration).
    pub fn trajectory(&self) -> Trajectory {
        Trajectory {
            steps: self.steps.clone(),
            end: Some(self.last),
        }
    }
}

impl BehaviourClone {
    /// Counts the demonstrations (checked against `grid`) and takes the
    /// most frequent action per cell.
    pub fn fit(grid: &Gridworld, demonstrations: &Demonstrations) -> Result<Self, DemoError> {
        demonstrations.validate(grid)?;
        let counts = demonstrations.counts(grid).action_counts;
        let ties = counts
            .iter()
            .map(|n| {
                let most = *n.iter().max().expect("four counts");
                if most == 0 {
                    Vec::new()
                } else {
                    Action::ALL.into_iter().filter(|a| n[a.index()] == most).collect()
                }
            })
            .collect();
        Ok(BehaviourClone {
            rows: grid.rows(),
            cols: grid.cols(),
            counts,
            ties,
        })
    }

    pub fn rows(&self) -> usize {
        self.rows
    }
    pub fn cols(&self) -> usize {
        self.cols
    }
    /// N(s, a) of cell `s` (row-major index).
    pub fn counts(&self, s: usize) -> [u32; 4] {
        self.counts[s]
    }
    /// Whether some demonstration took an action in cell `s`.
    pub fn seen(&self, s: usize) -> bool {
        !self.ties[s].is_empty()
    }
    /// Every most frequent action of cell `s` (empty where unseen).
    pub fn ties(&self, s: usize) -> &[Action] {
        &self.ties[s]
    }
    /// π_BC(s): the first tied action, `None` where no demonstration passed.
    pub fn action(&self, s: usize) -> Option<Action> {
        self.ties[s].first().copied()
    }
    /// π_BC for every cell, row-major.
    pub fn policy(&self) -> Vec<Option<Action>> {
        (0..self.ties.len()).map(|s| self.action(s)).collect()
    }

    /// Runs the clone from the open cell `start` on `grid` (the layout it was
    /// fitted on), moves drawn from a [`LabRng`] seeded with `seed` (one
    /// `next_u64` per move under noise).
    pub fn rollout(
        &self,
        grid: &Gridworld,
        start: (usize, usize),
        step_cap: usize,
        execution: Execution,
        seed: u64,
    ) -> Result<CloneRun, DemoError> {
        if grid.rows() != self.rows || grid.cols() != self.cols {
            return Err(DemoError::Setting(format!(
                "the clone was fitted on a {} × {} grid, not this {} × {} one",
                self.rows,
                self.cols,
                grid.rows(),
                grid.cols()
            )));
        }
        if !(1..=MAX_TRAJECTORY_STEPS).contains(&step_cap) {
            return Err(DemoError::Setting(format!(
                "step cap {step_cap} is out of range: it must lie in 1–{MAX_TRAJECTORY_STEPS}"
            )));
        }
        let mut s = open_cell(grid, start, "the start")?;
        let mover = Mover::new(grid, execution);
        let mut rng = LabRng::new(seed);
        let mut steps = Vec::new();
        let end = loop {
            if mover.env().is_terminal(s) {
                break CloneEnd::Terminal { at: grid.position(s) };
            }
            let Some(action) = self.action(s) else {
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
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::gridworld::presets;

    fn step(row: usize, col: usize, action: Action) -> Step {
        Step { row, col, action }
    }

    #[test]
    fn most_frequent_action_with_ties_and_unseen_states() {
        let g = presets::find("aima-4x3").unwrap().layout();
        let d = Demonstrations::new(vec![
            Trajectory {
                steps: vec![step(2, 0, Action::Up), step(1, 0, Action::Up)],
                end: Some((0, 0)),
            },
            Trajectory {
                steps: vec![step(2, 0, Action::Right)],
                end: Some((2, 1)),
            },
            Trajectory {
                steps: vec![step(2, 0, Action::Up)],
                end: Some((1, 0)),
            },
            Trajectory {
                steps: vec![step(0, 2, Action::Right), step(0, 2, Action::Up)],
                end: Some((0, 2)),
            },
        ]);
        let bc = BehaviourClone::fit(&g, &d).unwrap();
        assert_eq!(bc.action(g.index(2, 0)), Some(Action::Up));
        assert_eq!(bc.counts(g.index(2, 0)), [2, 1, 0, 0]);
        assert_eq!(bc.ties(g.index(0, 2)), &[Action::Up, Action::Right]);
        assert_eq!(bc.action(g.index(0, 2)), Some(Action::Up));
        assert_eq!(bc.action(g.index(2, 2)), None);
        assert!(!bc.seen(g.index(0, 0)), "the end cell of a trajectory has no action");
        // Noise-free from (2, 0): up, up, then (0, 0) was never acted in.
        let run = bc.rollout(&g, (2, 0), 100, Execution::NoiseFree, 0).unwrap();
        assert_eq!(run.end, CloneEnd::Unseen { at: (0, 0), steps: 2 });
        assert_eq!(run.last, (0, 0));
        let run = bc.rollout(&g, (2, 2), 100, Execution::NoiseFree, 0).unwrap();
        assert_eq!(run.end, CloneEnd::Unseen { at: (2, 2), steps: 0 });
        // (0, 2) up stays at (0, 2) forever: the cap.
        let run = bc.rollout(&g, (0, 2), 7, Execution::NoiseFree, 0).unwrap();
        assert_eq!((run.end, run.steps.len()), (CloneEnd::StepCap, 7));
    }
}
