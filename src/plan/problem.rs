//! The layout being solved: the gridworld with its parameters, its compiled
//! model, and value iteration's answer, re-solved on every change ("Solve
//! instantly"): U_{k+1}(s) = max_a Σ_{s'} P(s'|s,a) [r + γ U_k(s')] from a
//! warm start (the last converged U: value iteration converges from any
//! start) until ‖U_{k+1} − U_k‖∞ < ε(1 − γ)/γ, within a backup budget so a
//! layout that does not converge (γ = 1 with a trap) stays responsive.

use crate::gridworld::{GridModel, Gridworld};
use crate::i18n::Text;
use crate::mdp::Model;
use crate::notice::Notice;
use crate::solve::{self, Convergence, Greedy, Stopping, SweepMode, ValueIteration};
use std::rc::Rc;

/// At most this many single-state backups per re-solve.
pub const BACKUP_BUDGET: usize = 4_000_000;

/// Value iteration's answer on the current layout.
#[derive(Debug, Clone, PartialEq)]
pub struct Solved {
    pub utility: Rc<Vec<f64>>,
    pub greedy: Rc<Greedy>,
    pub sweeps: usize,
    pub residual: f64,
    pub convergence: Convergence,
}

/// The layout being solved.
#[derive(Debug, Clone)]
pub struct Problem {
    /// The preset the layout came from (empty once edited or imported).
    pub preset: String,
    pub grid: Rc<Gridworld>,
    pub model: Rc<GridModel>,
    pub solved: Solved,
    /// Milliseconds the last solve took (for the speed budgets).
    pub solve_ms: f64,
}

impl Problem {
    /// `grid` solved from U = 0 (`clock` times the solve).
    pub fn new(preset: String, grid: Gridworld, clock: fn() -> f64) -> Problem {
        let t0 = clock();
        let model = grid.model();
        let solved = solve_live(&model, None);
        Problem {
            preset,
            grid: Rc::new(grid),
            model: Rc::new(model),
            solved,
            solve_ms: clock() - t0,
        }
    }

    /// The same layout under new parameters, solved from the last converged
    /// utilities.
    pub fn reparametrised(&self, grid: Gridworld, clock: fn() -> f64) -> Problem {
        let t0 = clock();
        let model = grid.model();
        let warm = (self.solved.convergence == Convergence::Converged).then(|| self.solved.utility.as_slice());
        let solved = solve_live(&model, warm);
        Problem {
            preset: self.preset.clone(),
            grid: Rc::new(grid),
            model: Rc::new(model),
            solved,
            solve_ms: clock() - t0,
        }
    }

    /// The status line of the live view.
    pub fn status(&self) -> Text {
        match self.solved.convergence {
            Convergence::Converged => {
                Text::new("live-converged")
                    .arg("sweeps", self.solved.sweeps)
                    .sci("residual", self.solved.residual, 1)
            }
            _ => Text::new("live-not-converged").arg("sweeps", self.solved.sweeps),
        }
    }

    /// Why the values shown are not converged, if they are not.
    pub fn convergence_notice(&self) -> Option<Notice> {
        convergence_notice(&self.solved)
    }
}

/// Value iteration to convergence within [`BACKUP_BUDGET`], from `warm` when given.
pub fn solve_live(model: &GridModel, warm: Option<&[f64]>) -> Solved {
    let states = model.num_states().max(1);
    let stopping = Stopping {
        tolerance: solve::DEFAULT_TOLERANCE,
        max_sweeps: (BACKUP_BUDGET / states).clamp(50, solve::DEFAULT_MAX_SWEEPS),
    };
    let mut vi = match warm {
        Some(u) if u.len() == model.num_states() => ValueIteration::from_utility(u.to_vec(), SweepMode::Synchronous),
        _ => ValueIteration::new(model.num_states(), SweepMode::Synchronous),
    };
    let convergence = vi.run(model, &stopping);
    let sweeps = vi.sweeps();
    let residual = vi.residual();
    let utility = vi.into_utility();
    let greedy = solve::greedy(model, &utility);
    Solved {
        utility: Rc::new(utility),
        greedy: Rc::new(greedy),
        sweeps,
        residual,
        convergence,
    }
}

/// The notice for a solve that did not converge.
pub fn convergence_notice(solved: &Solved) -> Option<Notice> {
    match solved.convergence {
        Convergence::Converged => None,
        Convergence::SweepCap { cap } => Some(Notice::error(Text::new("notice-sweep-cap").arg("cap", cap).sci(
            "residual",
            solved.residual,
            2,
        ))),
        Convergence::Diverging => Some(Notice::error(Text::new("notice-diverging"))),
    }
}
