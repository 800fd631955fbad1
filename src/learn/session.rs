//! One learner of the Learn view ([`super::lab::LearnLab`]): the core [`Agent`], what it has done
//! (the last step, the RMS error after each episode), and the values it is
//! compared with.

use super::settings::{LearnerChoice, Settings};
use super::{Agent, LearnError, StepRecord};
use crate::gridworld::{Action, Gridworld};
use crate::solve::{self, Greedy, Policy, Stopping};
use std::rc::Rc;

/// Which true values a learner is measured against.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ReferenceKind {
    /// U*, value iteration's.
    Optimal,
    /// U^π of the uniform random policy.
    RandomPolicy,
}

impl ReferenceKind {
    /// The catalogue id of its name ("U*", "U^π of the random policy").
    pub fn name(self) -> &'static str {
        match self {
            ReferenceKind::Optimal => "reference-optimal",
            ReferenceKind::RandomPolicy => "reference-random",
        }
    }
}

/// The true values a learner is measured against.
#[derive(Debug, Clone, PartialEq)]
pub struct Reference {
    pub kind: ReferenceKind,
    pub utility: Rc<Vec<f64>>,
    pub greedy: Rc<Greedy>,
}

impl Reference {
    /// U* from the Plan view's value iteration, or U^π of the uniform random
    /// policy (policy evaluation) for learners that follow it. `None` when
    /// the random policy's values do not exist (γ = 1 and a trap).
    ///
    /// `optimal` is U* and its greedy policy, `None` when value iteration
    /// did not converge (γ = 1 with a reward for never ending): then there
    /// is no U* to measure against, and none is claimed.
    pub fn for_learner(choice: LearnerChoice, grid: &Gridworld, optimal: Option<&Reference>) -> Option<Reference> {
        if !choice.random_policy() {
            return optimal.cloned();
        }
        let model = grid.model();
        let solution = solve::evaluate_iterative(
            &model,
            &Policy::UniformRandom,
            vec![0.0; grid.cells().len()],
            &Stopping::default(),
        )
        .ok()
        .filter(|s| s.converged())?;
        let greedy = solve::greedy(&model, &solution.utility);
        Some(Reference {
            kind: ReferenceKind::RandomPolicy,
            utility: Rc::new(solution.utility),
            greedy: Rc::new(greedy),
        })
    }
}

/// A learner and its history.
#[derive(Debug, Clone)]
pub struct Session {
    pub settings: Settings,
    pub agent: Agent,
    pub reference: Option<Reference>,
    /// RMS of U − reference over the open cells after each episode.
    pub rms: Vec<f64>,
    /// The last step (for the explain panel) and whether it was driven by hand.
    pub last: Option<(StepRecord, bool)>,
    /// Where the agent is drawn: its state in the episode, or the cell the
    /// last episode ended in.
    pub position: Option<usize>,
    pub previous: Option<usize>,
    open: Vec<usize>,
}

impl Session {
    pub fn new(grid: &Gridworld, settings: Settings, optimal: Option<&Reference>) -> Result<Session, LearnError> {
        let agent = Agent::new(grid, settings.config(grid))?;
        let reference = Reference::for_learner(settings.learner, grid, optimal);
        let open = agent.env().open_cells().to_vec();
        let position = if settings.random_start {
            None
        } else {
            agent.env().start()
        };
        Ok(Session {
            settings,
            agent,
            reference,
            rms: Vec::new(),
            last: None,
            position,
            previous: None,
            open,
        })
    }

    /// RMS of the learned U against the reference over the open cells.
    pub fn rms_now(&self) -> f64 {
        let Some(r) = &self.reference else { return f64::NAN };
        let u = self.agent.utility();
        let sum: f64 = self.open.iter().map(|&s| (u[s] - r.utility[s]).powi(2)).sum();
        (sum / self.open.len().max(1) as f64).sqrt()
    }

    fn after(&mut self, rec: StepRecord, by_hand: bool) -> StepRecord {
        self.previous = Some(rec.transition.state);
        self.position = Some(rec.transition.next);
        if rec.end.is_some() {
            let rms = self.rms_now();
            self.rms.push(rms);
        }
        self.last = Some((rec, by_hand));
        rec
    }

    /// One transition chosen by the learner.
    pub fn step(&mut self) -> StepRecord {
        let rec = self.agent.step();
        self.after(rec, false)
    }

    /// One transition with the action chosen by hand (the arrow keys).
    pub fn step_with(&mut self, action: Action) -> Result<StepRecord, LearnError> {
        let rec = self.agent.step_with(action)?;
        Ok(self.after(rec, true))
    }

    /// Runs to the end of the current episode without keeping every step
    /// (the fast Run); the last step is kept.
    pub fn run_episode(&mut self) {
        loop {
            let rec = self.agent.step();
            if rec.end.is_some() {
                self.after(rec, false);
                return;
            }
        }
    }
}
