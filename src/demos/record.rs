//! Recording demonstrations one move at a time, as a UI does: the student
//! drives the agent with the arrow keys ([`Recorder::act`], moves under the
//! layout's noise or noise-free) or clicks a path cell by cell
//! ([`Recorder::click`], always noise-free: the clicked cell is where the
//! move goes). A trajectory ends by itself at a terminal or at the step cap,
//! or when the UI calls [`Recorder::end`]. Every draw comes from the
//! recorder's [`LabRng`] (one `next_u64` per move under noise).

use super::generate::{open_cell, Execution, Mover};
use super::{DemoError, Demonstrations, Step, Trajectory, MAX_TRAJECTORIES, MAX_TRAJECTORY_STEPS};
use crate::gridworld::{Action, Gridworld};
use crate::rng::LabRng;
use serde::Serialize;
use thiserror::Error;

/// Why a recorder call did nothing.
#[derive(Debug, Error, Clone, PartialEq)]
pub enum RecordError {
    #[error("no trajectory is being recorded: start one on an open cell first")]
    NotRecording,
    #[error("{0}")]
    Cell(String),
    #[error("row {}, col {} is not next to the agent at row {}, col {}: click a neighbouring open cell", .to.0, .to.1, .from.0, .from.1)]
    NotAdjacent { from: (usize, usize), to: (usize, usize) },
    #[error("{max} demonstrations are recorded already; clear some first", max = MAX_TRAJECTORIES)]
    Full,
}

/// Why a trajectory ended by itself.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Ending {
    Terminal,
    StepCap,
}

/// One recorded move.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
pub struct Move {
    pub from: (usize, usize),
    pub action: Action,
    pub to: (usize, usize),
    /// Set when this move ended the trajectory (it is then stored).
    pub ended: Option<Ending>,
}

/// The recorder a UI keeps in its state.
#[derive(Debug, Clone)]
pub struct Recorder {
    grid: Gridworld,
    mover: Mover,
    step_cap: usize,
    rng: LabRng,
    demonstrations: Demonstrations,
    /// The trajectory being recorded and the agent's cell.
    current: Option<(Trajectory, usize)>,
}

impl Recorder {
    /// An empty recorder. `step_cap` in 1–[`MAX_TRAJECTORY_STEPS`].
    pub fn new(grid: &Gridworld, execution: Execution, step_cap: usize, seed: u64) -> Result<Self, DemoError> {
        if !(1..=MAX_TRAJECTORY_STEPS).contains(&step_cap) {
            return Err(DemoError::Setting(format!(
                "step cap {step_cap} is out of range: it must lie in 1–{MAX_TRAJECTORY_STEPS}"
            )));
        }
        Ok(Recorder {
            grid: grid.clone(),
            mover: Mover::new(grid, execution),
            step_cap,
            rng: LabRng::new(seed),
            demonstrations: Demonstrations::default(),
            current: None,
        })
    }

    pub fn execution(&self) -> Execution {
        self.mover.execution
    }
    /// The noise toggle; takes effect from the next move.
    pub fn set_execution(&mut self, execution: Execution) {
        self.mover.execution = execution;
    }
    pub fn step_cap(&self) -> usize {
        self.step_cap
    }
    /// The stored demonstrations (not the one being recorded).
    pub fn demonstrations(&self) -> &Demonstrations {
        &self.demonstrations
    }
    pub fn into_demonstrations(self) -> Demonstrations {
        self.demonstrations
    }
    /// Replaces the stored demonstrations (a loaded file), after checking
    /// them against the layout; drops the one being recorded.
    pub fn replace(&mut self, demonstrations: Demonstrations) -> Result<(), DemoError> {
        demonstrations.validate(&self.grid)?;
        self.demonstrations = demonstrations;
        self.current = None;
        Ok(())
    }
    /// The trajectory being recorded (its `end` is `None` until it ends).
    pub fn current(&self) -> Option<&Trajectory> {
        self.current.as_ref().map(|(t, _)| t)
    }
    /// The agent's cell while recording.
    pub fn position(&self) -> Option<(usize, usize)> {
        self.current.as_ref().map(|&(_, s)| self.grid.position(s))
    }
    pub fn is_recording(&self) -> bool {
        self.current.is_some()
    }

    /// Starts a trajectory at an open cell (ending the current one first).
    pub fn begin(&mut self, cell: (usize, usize)) -> Result<(), RecordError> {
        let s = open_cell(&self.grid, cell, "the start").map_err(|e| RecordError::Cell(e.to_string()))?;
        if self.demonstrations.len() >= MAX_TRAJECTORIES {
            return Err(RecordError::Full);
        }
        self.end();
        if self.demonstrations.len() >= MAX_TRAJECTORIES {
            return Err(RecordError::Full);
        }
        self.current = Some((Trajectory::default(), s));
        Ok(())
    }

    /// An arrow key: takes `action` from the agent's cell, the move drawn
    /// from the layout's P or noise-free as set.
    pub fn act(&mut self, action: Action) -> Result<Move, RecordError> {
        let &(_, s) = self.current.as_ref().ok_or(RecordError::NotRecording)?;
        let next = self.mover.next(s, action, &mut self.rng);
        Ok(self.push(action, next))
    }

    /// A click on the path: with no trajectory under way it starts one at
    /// `cell` (and returns `None`); otherwise `cell` must be a neighbour the
    /// agent can move to, and the agent moves there noise-free.
    pub fn click(&mut self, cell: (usize, usize)) -> Result<Option<Move>, RecordError> {
        let Some(&(_, s)) = self.current.as_ref() else {
            self.begin(cell)?;
            return Ok(None);
        };
        let model = self.mover.env().model();
        let from = self.grid.position(s);
        let action = Action::ALL
            .into_iter()
            .find(|&a| {
                let d = model.destination(s, a);
                d != s && self.grid.position(d) == cell
            })
            .ok_or(RecordError::NotAdjacent { from, to: cell })?;
        let next = model.destination(s, action);
        Ok(Some(self.push(action, next)))
    }

    fn push(&mut self, action: Action, next: usize) -> Move {
        let (trajectory, at) = self.current.as_mut().expect("push is called while recording");
        let from = self.grid.position(*at);
        trajectory.steps.push(Step {
            row: from.0,
            col: from.1,
            action,
        });
        *at = next;
        let to = self.grid.position(next);
        let ended = if self.mover.env().is_terminal(next) {
            Some(Ending::Terminal)
        } else if trajectory.steps.len() >= self.step_cap {
            Some(Ending::StepCap)
        } else {
            None
        };
        if ended.is_some() {
            self.end();
        }
        Move {
            from,
            action,
            to,
            ended,
        }
    }

    /// Takes back the last move of the trajectory being recorded.
    pub fn undo(&mut self) -> bool {
        let Some((trajectory, at)) = self.current.as_mut() else {
            return false;
        };
        match trajectory.steps.pop() {
            Some(step) => {
                *at = self.grid.index(step.row, step.col);
                true
            }
            None => false,
        }
    }

    /// Ends the trajectory being recorded where the agent is and stores it
    /// (a trajectory without a move is dropped). Returns whether one was stored.
    pub fn end(&mut self) -> bool {
        match self.current.take() {
            Some((mut trajectory, at)) if !trajectory.steps.is_empty() => {
                trajectory.end = Some(self.grid.position(at));
                self.demonstrations.trajectories.push(trajectory);
                true
            }
            _ => false,
        }
    }

    /// Drops the trajectory being recorded.
    pub fn discard(&mut self) {
        self.current = None;
    }
    /// Removes stored demonstration `index` (0-based); false if there is none.
    pub fn remove(&mut self, index: usize) -> bool {
        if index < self.demonstrations.len() {
            self.demonstrations.trajectories.remove(index);
            true
        } else {
            false
        }
    }
    /// Forgets everything recorded.
    pub fn clear(&mut self) {
        self.demonstrations = Demonstrations::default();
        self.current = None;
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::gridworld::presets;

    #[test]
    fn clicking_a_path_records_it() {
        let g = presets::find("aima-4x3").unwrap().layout();
        let mut r = Recorder::new(&g, Execution::NoiseFree, 50, 0).unwrap();
        assert_eq!(r.click((2, 0)).unwrap(), None);
        for cell in [(1, 0), (0, 0), (0, 1), (0, 2)] {
            assert!(r.click(cell).unwrap().unwrap().ended.is_none());
        }
        assert!(matches!(r.click((2, 2)), Err(RecordError::NotAdjacent { .. })));
        let last = r.click((0, 3)).unwrap().unwrap();
        assert_eq!((last.action, last.ended), (Action::Right, Some(Ending::Terminal)));
        assert!(!r.is_recording());
        let d = r.demonstrations();
        assert_eq!(d.len(), 1);
        d.validate(&g).unwrap();
        assert_eq!(d.trajectories[0].end, Some((0, 3)));
        assert_eq!(d.trajectories[0].steps.len(), 5);
    }

    #[test]
    fn arrow_keys_under_noise_stay_valid_and_replay() {
        let g = presets::find("aima-4x3").unwrap().layout();
        let record = |seed| {
            let mut r = Recorder::new(&g, Execution::LayoutNoise, 4, seed).unwrap();
            for _ in 0..5 {
                r.begin((2, 0)).unwrap();
                while r.is_recording() {
                    r.act(Action::Up).unwrap();
                }
            }
            r.into_demonstrations()
        };
        let d = record(3);
        d.validate(&g).unwrap();
        assert_eq!(d.len(), 5);
        assert!(d.trajectories.iter().all(|t| t.steps.len() <= 4));
        assert_eq!(d, record(3));
    }

    #[test]
    fn undo_end_and_errors() {
        let g = presets::find("aima-4x3").unwrap().layout();
        let mut r = Recorder::new(&g, Execution::NoiseFree, 50, 0).unwrap();
        assert_eq!(r.act(Action::Up), Err(RecordError::NotRecording));
        assert!(matches!(r.begin((1, 1)), Err(RecordError::Cell(_))));
        r.begin((2, 0)).unwrap();
        r.act(Action::Up).unwrap();
        r.act(Action::Right).unwrap(); // blocked by the wall: stays at (1, 0)
        assert_eq!(r.position(), Some((1, 0)));
        assert!(r.undo());
        assert!(r.undo());
        assert_eq!(r.position(), Some((2, 0)));
        assert!(!r.end(), "a trajectory without a move is not stored");
        r.begin((2, 0)).unwrap();
        r.act(Action::Right).unwrap();
        assert!(r.end());
        assert_eq!(r.demonstrations().trajectories[0].end, Some((2, 1)));
        assert!(Recorder::new(&g, Execution::NoiseFree, 0, 0).is_err());
    }
}
