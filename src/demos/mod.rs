//! Demonstrations on the grid (Dresden lecture, "Advanced topics: Imitation
//! learning" and "Inverse Reinforcement Learning": "the agent observes
//! state-action pairs [s_t, a_t]").
//!
//! A demonstration is a trajectory s_0, a_0, s_1, a_1, …, s_{T−1}, a_{T−1}
//! of T ≥ 1 steps, each a cell and the action taken there, that ended in a
//! cell s_T: a terminal, or wherever it was when the step cap cut it off.
//! [`Demonstrations`] is a list of them; [`file`](mod@file) reads and writes the JSON
//! file format with located errors, [`generate`](mod@generate) makes them from a policy,
//! [`record`] lets a UI record them one move at a time, [`cloning`] is
//! behaviour cloning on them, and [`counts`](Demonstrations::counts) gives
//! the numbers a view draws the paths with. [`lab`] is the browser view's
//! state (recording, generating, cloning and inverse RL side by side),
//! [`link`] carries demonstrations in a share link, [`words`] says every
//! error in the user's language.
//!
//! Coordinates are `(row, col)`, row 0 at the top, as everywhere in the
//! crate. A step is valid on a layout when its cell is an open cell (not a
//! wall, not a terminal, inside the grid) and each next cell is one the
//! layout's move can reach, P(s_{k+1} | s_k, a_k) > 0, or the cell the action
//! itself leads to (a noise-free recording); the end cell may be a
//! terminal. A trajectory without an end cell is taken as cut off after its
//! last step, its outcome unknown.

pub mod cloning;
pub mod file;
pub mod generate;
pub mod lab;
pub mod link;
pub mod record;
pub mod words;

pub use cloning::{BehaviourClone, CloneEnd, CloneRun};
pub use file::{DemoError, StepProblem};
pub use generate::{generate, Execution, Expert, Generation};
pub use record::{Move, RecordError, Recorder};

use crate::gridworld::{Action, Gridworld};
use crate::mdp::Model;
use serde::Serialize;

/// Most trajectories one set may hold.
pub const MAX_TRAJECTORIES: usize = 10_000;
/// Most steps one trajectory may hold.
pub const MAX_TRAJECTORY_STEPS: usize = 100_000;
/// Most steps all trajectories of one set may hold together.
pub const MAX_TOTAL_STEPS: usize = 1_000_000;

/// One demonstrated step: the cell s_k and the action a_k taken there.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
pub struct Step {
    pub row: usize,
    pub col: usize,
    pub action: Action,
}

impl Step {
    pub fn cell(&self) -> (usize, usize) {
        (self.row, self.col)
    }
}

/// One demonstration: its steps and the cell it ended in.
#[derive(Debug, Clone, PartialEq, Eq, Default)]
pub struct Trajectory {
    pub steps: Vec<Step>,
    /// s_T: the terminal reached, or the cell where the step cap (or the
    /// demonstrator) stopped it; `None` when unknown.
    pub end: Option<(usize, usize)>,
}

impl Trajectory {
    /// The cells visited in order: every step's cell, then the end cell.
    pub fn cells(&self) -> impl Iterator<Item = (usize, usize)> + '_ {
        self.steps.iter().map(Step::cell).chain(self.end)
    }
    /// Whether it ended in a terminal of `grid`.
    pub fn reached_terminal(&self, grid: &Gridworld) -> bool {
        self.end
            .is_some_and(|(r, c)| r < grid.rows() && c < grid.cols() && grid.cell(r, c).is_terminal())
    }
}

/// A list of demonstrations.
#[derive(Debug, Clone, PartialEq, Eq, Default)]
pub struct Demonstrations {
    pub trajectories: Vec<Trajectory>,
}

/// How often the demonstrations passed each cell, per action, and along
/// each move, for drawing the paths with their counts.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct DemoCounts {
    pub rows: usize,
    pub cols: usize,
    /// N(s, a) per cell (row-major), in the order `Up, Right, Down, Left`.
    pub action_counts: Vec<[u32; 4]>,
    /// How many times a trajectory was in each cell (its steps and its end).
    pub visits: Vec<u32>,
    /// How many trajectories ended in each cell.
    pub ends: Vec<u32>,
    /// Every move from one cell to the next that some trajectory made, with
    /// its count, sorted by (from, to).
    pub edges: Vec<PathEdge>,
}

/// One drawn segment of the paths: `count` moves from `from` to `to`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
pub struct PathEdge {
    pub from: (usize, usize),
    pub to: (usize, usize),
    pub count: u32,
}

impl DemoCounts {
    /// Σ_a N(s, a): how many demonstrated steps were taken in cell `s`.
    pub fn steps_in(&self, s: usize) -> u32 {
        self.action_counts[s].iter().sum()
    }
}

impl Demonstrations {
    pub fn new(trajectories: Vec<Trajectory>) -> Self {
        Demonstrations { trajectories }
    }
    pub fn len(&self) -> usize {
        self.trajectories.len()
    }
    pub fn is_empty(&self) -> bool {
        self.trajectories.is_empty()
    }
    /// Steps of all trajectories together.
    pub fn total_steps(&self) -> usize {
        self.trajectories.iter().map(|t| t.steps.len()).sum()
    }
    /// The most steps any trajectory has (0 when there is none).
    pub fn longest(&self) -> usize {
        self.trajectories.iter().map(|t| t.steps.len()).max().unwrap_or(0)
    }

    /// Checks every trajectory against `grid` (see the module docs); the
    /// error names the trajectory and step (counted from 1) and what is wrong.
    pub fn validate(&self, grid: &Gridworld) -> Result<(), DemoError> {
        if self.trajectories.len() > MAX_TRAJECTORIES {
            return Err(DemoError::TooManyTrajectories {
                count: self.trajectories.len(),
            });
        }
        let total = self.total_steps();
        if total > MAX_TOTAL_STEPS {
            return Err(DemoError::TooManySteps { count: total });
        }
        let model = grid.model();
        for (t, trajectory) in self.trajectories.iter().enumerate() {
            let at = |step: usize, problem: StepProblem| DemoError::Step {
                trajectory: t + 1,
                step: step + 1,
                problem,
            };
            if trajectory.steps.is_empty() {
                return Err(DemoError::EmptyTrajectory { trajectory: t + 1 });
            }
            if trajectory.steps.len() > MAX_TRAJECTORY_STEPS {
                return Err(DemoError::LongTrajectory {
                    trajectory: t + 1,
                    steps: trajectory.steps.len(),
                });
            }
            for (k, step) in trajectory.steps.iter().enumerate() {
                check_cell(grid, step.cell(), true).map_err(|p| at(k, p))?;
            }
            if let Some(end) = trajectory.end {
                check_cell(grid, end, false).map_err(|p| at(trajectory.steps.len(), p))?;
            }
            let nexts = trajectory.steps.iter().skip(1).map(Step::cell).chain(trajectory.end);
            for (k, (step, next)) in trajectory.steps.iter().zip(nexts).enumerate() {
                let s = grid.index(step.row, step.col);
                let target = grid.index(next.0, next.1);
                // A move the layout's noise can make, or the move the action
                // itself makes (a noise-free recording, which with noise 1
                // the layout's model never makes).
                let mut possible = grid.destination(step.row, step.col, step.action) == next;
                model.for_each_outcome(s, step.action.index(), &mut |o| possible |= o.next == target);
                if !possible {
                    return Err(at(
                        k + 1,
                        StepProblem::Unreachable {
                            from: step.cell(),
                            action: step.action,
                            to: next,
                        },
                    ));
                }
            }
        }
        Ok(())
    }

    /// The counts a view draws the paths with. The cells must lie inside
    /// `grid` (they do after [`Self::validate`]); cells outside are skipped.
    pub fn counts(&self, grid: &Gridworld) -> DemoCounts {
        let (rows, cols) = (grid.rows(), grid.cols());
        let n = rows * cols;
        let inside = |(r, c): (usize, usize)| r < rows && c < cols;
        let mut action_counts = vec![[0u32; 4]; n];
        let mut visits = vec![0u32; n];
        let mut ends = vec![0u32; n];
        let mut edges: std::collections::BTreeMap<CellPair, u32> = Default::default();
        for t in &self.trajectories {
            for step in &t.steps {
                if inside(step.cell()) {
                    let s = grid.index(step.row, step.col);
                    action_counts[s][step.action.index()] += 1;
                    visits[s] += 1;
                }
            }
            if let Some(end) = t.end.filter(|&e| inside(e)) {
                let s = grid.index(end.0, end.1);
                visits[s] += 1;
                ends[s] += 1;
            }
            let cells: Vec<(usize, usize)> = t.cells().collect();
            for pair in cells.windows(2) {
                if inside(pair[0]) && inside(pair[1]) {
                    *edges.entry((pair[0], pair[1])).or_insert(0) += 1;
                }
            }
        }
        DemoCounts {
            rows,
            cols,
            action_counts,
            visits,
            ends,
            edges: edges
                .into_iter()
                .map(|((from, to), count)| PathEdge { from, to, count })
                .collect(),
        }
    }
}

/// A move from one cell to the next, as the key of the edge counts.
type CellPair = ((usize, usize), (usize, usize));

/// Whether `cell` may hold a step (`acting`) or end a trajectory.
fn check_cell(grid: &Gridworld, (row, col): (usize, usize), acting: bool) -> Result<(), StepProblem> {
    if row >= grid.rows() || col >= grid.cols() {
        return Err(StepProblem::OutsideGrid {
            row,
            col,
            rows: grid.rows(),
            cols: grid.cols(),
        });
    }
    let cell = grid.cell(row, col);
    if cell.is_wall() {
        return Err(StepProblem::Wall { row, col });
    }
    if acting && cell.is_terminal() {
        return Err(StepProblem::TerminalAction { row, col });
    }
    Ok(())
}

/// A trajectory in cell indices (row-major), for the learners.
#[derive(Debug, Clone, PartialEq, Eq)]
pub(crate) struct IndexedTrajectory {
    pub states: Vec<usize>,
    pub actions: Vec<Action>,
    /// s_T when it is a terminal (the trajectory's last counted state).
    pub terminal_end: Option<usize>,
}

impl Demonstrations {
    /// The validated trajectories as cell indices.
    pub(crate) fn indexed(&self, grid: &Gridworld) -> Result<Vec<IndexedTrajectory>, DemoError> {
        self.validate(grid)?;
        Ok(self
            .trajectories
            .iter()
            .map(|t| IndexedTrajectory {
                states: t.steps.iter().map(|s| grid.index(s.row, s.col)).collect(),
                actions: t.steps.iter().map(|s| s.action).collect(),
                terminal_end: t
                    .end
                    .filter(|&(r, c)| grid.cell(r, c).is_terminal())
                    .map(|(r, c)| grid.index(r, c)),
            })
            .collect())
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
    fn counts_follow_the_paths() {
        let g = presets::find("aima-4x3").unwrap().layout();
        let d = Demonstrations::new(vec![
            Trajectory {
                steps: vec![step(0, 1, Action::Right), step(0, 2, Action::Right)],
                end: Some((0, 3)),
            },
            Trajectory {
                steps: vec![step(0, 2, Action::Right)],
                end: Some((0, 3)),
            },
        ]);
        d.validate(&g).unwrap();
        let c = d.counts(&g);
        assert_eq!(c.action_counts[g.index(0, 2)], [0, 2, 0, 0]);
        assert_eq!(c.visits[g.index(0, 3)], 2);
        assert_eq!(c.ends[g.index(0, 3)], 2);
        assert_eq!(c.steps_in(g.index(0, 1)), 1);
        assert_eq!(
            c.edges,
            vec![
                PathEdge {
                    from: (0, 1),
                    to: (0, 2),
                    count: 1
                },
                PathEdge {
                    from: (0, 2),
                    to: (0, 3),
                    count: 2
                },
            ]
        );
    }

    #[test]
    fn validation_locates_the_bad_step() {
        let g = presets::find("aima-4x3").unwrap().layout();
        let bad = |steps: Vec<Step>, end: Option<(usize, usize)>| {
            Demonstrations::new(vec![
                Trajectory {
                    steps: vec![step(2, 0, Action::Up)],
                    end: Some((1, 0)),
                },
                Trajectory { steps, end },
            ])
            .validate(&g)
            .unwrap_err()
        };
        let e = bad(vec![step(2, 0, Action::Up), step(1, 1, Action::Up)], None);
        assert_eq!(
            e,
            DemoError::Step {
                trajectory: 2,
                step: 2,
                problem: StepProblem::Wall { row: 1, col: 1 }
            }
        );
        let e = bad(vec![step(2, 0, Action::Up), step(3, 0, Action::Up)], None);
        assert!(matches!(
            e,
            DemoError::Step {
                trajectory: 2,
                step: 2,
                problem: StepProblem::OutsideGrid { .. }
            }
        ));
        let e = bad(vec![step(2, 0, Action::Up), step(2, 2, Action::Up)], None);
        assert!(
            matches!(
                e,
                DemoError::Step {
                    trajectory: 2,
                    step: 2,
                    problem: StepProblem::Unreachable { .. }
                }
            ),
            "{e}"
        );
        let e = bad(vec![step(0, 3, Action::Up)], None);
        assert!(matches!(
            e,
            DemoError::Step {
                step: 1,
                problem: StepProblem::TerminalAction { .. },
                ..
            }
        ));
        let e = bad(vec![], None);
        assert_eq!(e, DemoError::EmptyTrajectory { trajectory: 2 });
        // The end cell is step T + 1.
        let e = bad(vec![step(2, 0, Action::Up)], Some((0, 0)));
        assert!(
            matches!(
                e,
                DemoError::Step {
                    step: 2,
                    problem: StepProblem::Unreachable { .. },
                    ..
                }
            ),
            "{e}"
        );
    }
}
