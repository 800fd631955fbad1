//! The layout being solved: the gridworld with its parameters, its compiled
//! model, and value iteration's answer, re-solved on every change ("Solve
//! instantly"): U_{k+1}(s) = max_a Σ_{s'} P(s'|s,a) [r + γ U_k(s')] until
//! ‖U_{k+1} − U_k‖∞ < ε(1 − γ)/γ.
//!
//! **Refining within a time budget.** A change sweeps for at most
//! [`APPLY_BUDGET_MS`] at once and then [`FRAME_BUDGET_MS`] a frame (the
//! status says "refining…" meanwhile), so a slider on a 100 × 100 grid stays
//! live; without a clock (natively) a solve runs to its end at once. It goes
//! in two phases: from a warm start (the values shown before the change:
//! value iteration converges from any start), shown as it goes, and then —
//! once that has converged — from U₀ = 0, the solve a fresh load of the same
//! layout does. The cold answer replaces the warm one when it converges, so
//! the values shown do not depend on the path the parameters took: a share
//! link shows the same last digit as the page it was made on. The cold
//! phase shows nothing until it ends, so it never starts in the piece of
//! solving that has just shown new values: the redraw comes first, and the
//! cold solve runs in the frames after it.
//!
//! **One cap.** Every solve stops at [`MAX_SWEEPS`] sweeps, whatever the
//! grid's size (the time budget, not a backup budget, keeps big grids
//! responsive).

use crate::gridworld::{GridModel, Gridworld};
use crate::i18n::Text;
use crate::mdp::Model;
use crate::notice::Notice;
use crate::solve::{self, Convergence, Greedy, Stopping, SweepMode, ValueIteration};
use std::rc::Rc;

/// The sweep cap of every live solve.
pub const MAX_SWEEPS: usize = solve::DEFAULT_MAX_SWEEPS;
/// Milliseconds of solving in the message that changed the layout: the
/// change's frame also draws the grid (4–7 ms of canvas on 100 × 100 in
/// Chromium on this project's machine), so 4 ms keeps it within a 60 Hz
/// frame; with 6 ms, the 100 × 100 slider took 2–2.5 ms longer (24 December).
pub const APPLY_BUDGET_MS: f64 = 4.0;
/// Milliseconds of solving in each later animation frame.
pub const FRAME_BUDGET_MS: f64 = 8.0;

/// Value iteration's answer on the current layout (or, while refining, the
/// values so far).
#[derive(Debug, Clone, PartialEq)]
pub struct Solved {
    pub utility: Rc<Vec<f64>>,
    pub greedy: Rc<Greedy>,
    pub sweeps: usize,
    pub residual: f64,
    pub convergence: Convergence,
}

impl Solved {
    /// Nothing solved yet: U = 0 and no arrows. [`Problem::advance`] always
    /// sweeps at least once and replaces it, so its greedy policy is never
    /// computed for nothing.
    fn unsolved(n: usize) -> Solved {
        Solved {
            utility: Rc::new(vec![0.0; n]),
            greedy: Rc::new(Greedy {
                action: vec![None; n],
                ties: vec![Vec::new(); n],
            }),
            sweeps: 0,
            residual: f64::INFINITY,
            convergence: Convergence::SweepCap { cap: 0 },
        }
    }
}

/// Where a refining solve started.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Start {
    /// From the values shown before the change.
    Warm,
    /// From U₀ = 0, as a fresh load.
    Cold,
}

/// A solve still under way.
#[derive(Debug, Clone)]
struct Refine {
    start: Start,
    vi: ValueIteration,
    /// Its values are shown as it goes (a warm phase, or a cold one with
    /// nothing better to show).
    shown: bool,
}

/// What the status line says of a solve under way.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Refining {
    pub start: Start,
    pub sweeps: usize,
    pub residual: f64,
}

/// The layout being solved.
#[derive(Debug, Clone)]
pub struct Problem {
    /// The preset the layout came from (empty once edited or imported).
    pub preset: String,
    pub grid: Rc<Gridworld>,
    pub model: Rc<GridModel>,
    pub solved: Solved,
    /// Milliseconds the last piece of solving took (for the speed budgets).
    pub solve_ms: f64,
    refine: Option<Refine>,
}

impl Problem {
    /// `grid` solved from U = 0, for [`APPLY_BUDGET_MS`] of `clock` (to the
    /// end when the clock does not move).
    pub fn new(preset: String, grid: Gridworld, clock: &dyn Fn() -> f64) -> Problem {
        let model = grid.model();
        let n = model.num_states();
        let mut problem = Problem {
            preset,
            grid: Rc::new(grid),
            solved: Solved::unsolved(n),
            model: Rc::new(model),
            solve_ms: 0.0,
            refine: Some(Refine {
                start: Start::Cold,
                vi: ValueIteration::new(n, SweepMode::Synchronous),
                shown: true,
            }),
        };
        problem.advance(clock, APPLY_BUDGET_MS);
        problem
    }

    /// The same layout under new parameters, solved from the values shown
    /// (when they are a converged answer or on the way to one).
    pub fn reparametrised(&self, grid: Gridworld, clock: &dyn Fn() -> f64) -> Problem {
        self.changed_to(self.preset.clone(), grid, clock)
    }

    /// An edit of the layout (`preset`: empty once edited), solved from the
    /// values shown when it has as many states (value iteration converges
    /// from any start, and the cold solve that follows makes the answer the
    /// one a fresh load shows): painting a wall does not flash the whole
    /// grid back to U = 0.
    pub fn edited(&self, preset: String, grid: Gridworld, clock: &dyn Fn() -> f64) -> Problem {
        self.changed_to(preset, grid, clock)
    }

    fn changed_to(&self, preset: String, grid: Gridworld, clock: &dyn Fn() -> f64) -> Problem {
        let model = grid.model();
        let n = model.num_states();
        let warm_ok = self.solved.utility.len() == n
            && (self.refine.is_some() || self.solved.convergence == Convergence::Converged)
            && self.solved.utility.iter().all(|u| u.is_finite());
        let (start, vi) = if warm_ok {
            let vi = ValueIteration::from_utility(self.solved.utility.to_vec(), SweepMode::Synchronous);
            (Start::Warm, vi)
        } else {
            (Start::Cold, ValueIteration::new(n, SweepMode::Synchronous))
        };
        let mut problem = Problem {
            preset,
            grid: Rc::new(grid),
            solved: Solved::unsolved(n),
            model: Rc::new(model),
            solve_ms: 0.0,
            refine: Some(Refine { start, vi, shown: true }),
        };
        problem.advance(clock, APPLY_BUDGET_MS);
        problem
    }

    /// The solve under way, if any.
    pub fn refining(&self) -> Option<Refining> {
        self.refine.as_ref().map(|r| Refining {
            start: r.start,
            sweeps: r.vi.sweeps(),
            residual: r.vi.residual(),
        })
    }

    /// Sweeps on for `budget_ms` of `clock` (to the end when the clock does
    /// not move); true when the values shown changed.
    pub fn advance(&mut self, clock: &dyn Fn() -> f64, budget_ms: f64) -> bool {
        let t0 = clock();
        let model = Rc::clone(&self.model);
        let threshold = Stopping::default().threshold(model.discount());
        let mut changed = false;
        while let Some(refine) = &mut self.refine {
            let end = loop {
                if refine.vi.sweeps() >= MAX_SWEEPS {
                    break Some(Convergence::SweepCap { cap: MAX_SWEEPS });
                }
                let r = refine.vi.sweep(&*model);
                if r < threshold {
                    break Some(Convergence::Converged);
                }
                if !r.is_finite() || refine.vi.utility().iter().any(|u| u.abs() > solve::DIVERGENCE_LIMIT) {
                    break Some(Convergence::Diverging);
                }
                if clock() - t0 >= budget_ms {
                    break None;
                }
            };
            match end {
                None => {
                    if refine.shown {
                        self.solved = Solved {
                            convergence: Convergence::SweepCap {
                                cap: refine.vi.sweeps(),
                            },
                            ..partial(&model, &refine.vi)
                        };
                        changed = true;
                    }
                    break;
                }
                Some(convergence) => {
                    let start = refine.start;
                    let done = std::mem::replace(&mut refine.vi, ValueIteration::new(0, SweepMode::Synchronous));
                    self.solved = Solved {
                        convergence,
                        ..partial(&model, &done)
                    };
                    changed = true;
                    // A warm answer is followed by the cold solve a fresh
                    // load (and the command line) does, whether it converged
                    // or stopped at the cap: a capped warm answer depends on
                    // the path the parameters took (γ = 1 with a positive
                    // living reward grows by R a sweep from wherever it
                    // started), the cold one does not.
                    self.refine = (start == Start::Warm).then(|| Refine {
                        start: Start::Cold,
                        vi: ValueIteration::new(model.num_states(), SweepMode::Synchronous),
                        shown: false,
                    });
                    // The cold solve shows nothing until it ends, so it does
                    // not hold up the redraw of the answer just shown: with a
                    // running clock it starts on the next frame (a clock that
                    // does not move asks for the whole solve at once).
                    let hidden_next = self.refine.as_ref().is_some_and(|r| !r.shown);
                    let now = clock();
                    if now - t0 >= budget_ms || (hidden_next && now > t0) {
                        break;
                    }
                }
            }
        }
        self.solve_ms = clock() - t0;
        changed
    }

    /// The answer, finishing a solve under way first (for what needs the
    /// converged greedy policy: evaluating it step by step).
    pub fn settled(&mut self) -> &Solved {
        self.advance(&|| 0.0, f64::INFINITY);
        &self.solved
    }

    /// The status line of the live view.
    pub fn status(&self) -> Text {
        if let Some(r) = self.refining() {
            return Text::new("live-refining")
                .arg("sweeps", r.sweeps)
                .sci("residual", r.residual, 1);
        }
        match self.solved.convergence {
            Convergence::Converged => {
                Text::new("live-converged")
                    .arg("sweeps", self.solved.sweeps)
                    .sci("residual", self.solved.residual, 1)
            }
            _ => Text::new("live-not-converged").arg("sweeps", self.solved.sweeps),
        }
    }

    /// Why the values shown are not converged, if they are not (nothing
    /// while refining).
    pub fn convergence_notice(&self) -> Option<Notice> {
        if self.refine.is_some() {
            return None;
        }
        convergence_notice(&self.solved, self.grid.params().discount)
    }
}

/// The values of `vi` so far, their greedy policy and counts (convergence
/// to be filled in by the caller).
fn partial(model: &GridModel, vi: &ValueIteration) -> Solved {
    let utility = vi.utility().to_vec();
    let greedy = solve::greedy(model, &utility);
    Solved {
        utility: Rc::new(utility),
        greedy: Rc::new(greedy),
        sweeps: vi.sweeps(),
        residual: vi.residual(),
        convergence: Convergence::Converged,
    }
}

/// Value iteration from U = 0 to convergence or [`MAX_SWEEPS`], at once.
pub fn solve_live(model: &GridModel) -> Solved {
    let stopping = Stopping {
        tolerance: solve::DEFAULT_TOLERANCE,
        max_sweeps: MAX_SWEEPS,
    };
    let mut vi = ValueIteration::new(model.num_states(), SweepMode::Synchronous);
    let convergence = vi.run(model, &stopping);
    Solved {
        convergence,
        ..partial(model, &vi)
    }
}

/// The notice for a solve that did not converge (with advice for γ = 1,
/// where that is the likely cause, and for γ < 1, where it is slow mixing).
pub fn convergence_notice(solved: &Solved, discount: f64) -> Option<Notice> {
    let id = if discount >= 1.0 {
        "notice-sweep-cap"
    } else {
        "notice-sweep-cap-discounted"
    };
    match solved.convergence {
        Convergence::Converged => None,
        Convergence::SweepCap { cap } => Some(Notice::error(Text::new(id).arg("cap", cap).sci(
            "residual",
            solved.residual,
            2,
        ))),
        Convergence::Diverging => Some(Notice::error(Text::new("notice-diverging"))),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::gridworld::{NoiseModel, Params};
    use std::cell::Cell;

    fn still() -> f64 {
        0.0
    }

    thread_local!(static NOW: Cell<f64> = const { Cell::new(0.0) });
    /// A clock that moves 1 ms each time it is read.
    fn ticking() -> f64 {
        NOW.with(|t| {
            t.set(t.get() + 1.0);
            t.get()
        })
    }

    fn grid(n: usize, discount: f64) -> Gridworld {
        let g = crate::workloads::sweep_grid(n, NoiseModel::Perpendicular);
        let p = Params {
            discount,
            ..*g.params()
        };
        g.with_params(p).unwrap()
    }

    fn bits(u: &[f64]) -> Vec<u64> {
        u.iter().map(|v| v.to_bits()).collect()
    }

    #[test]
    fn a_solve_within_a_budget_refines_over_frames_to_the_fresh_answer() {
        let fresh = Problem::new(String::new(), grid(30, 0.99), &still);
        assert!(fresh.refining().is_none());
        assert_eq!(fresh.solved.convergence, Convergence::Converged);
        let mut p = Problem::new(String::new(), grid(30, 0.99), &ticking);
        let r = p
            .refining()
            .expect("a 30 × 30 solve at γ = 0.99 needs more than 6 sweeps");
        assert_eq!(r.start, Start::Cold);
        assert!(p.status().id == "live-refining");
        assert!(p.convergence_notice().is_none(), "no 'did not converge' while refining");
        let mut frames = 0;
        while p.refining().is_some() {
            p.advance(&ticking, FRAME_BUDGET_MS);
            frames += 1;
            assert!(frames < 10_000);
        }
        assert!(frames > 1);
        assert_eq!(bits(&p.solved.utility), bits(&fresh.solved.utility));
        assert_eq!(p.solved.sweeps, fresh.solved.sweeps);
        assert_eq!(p.status(), fresh.status());
    }

    #[test]
    fn the_values_do_not_depend_on_the_path_the_discount_took() {
        let fresh = Problem::new(String::new(), grid(12, 0.99), &still);
        let mut p = Problem::new(String::new(), grid(12, 0.9), &still);
        for discount in [0.95, 0.97, 0.99] {
            p = p.reparametrised(grid(12, discount), &still);
        }
        assert_eq!(bits(&p.solved.utility), bits(&fresh.solved.utility));
        // And with a moving clock, interrupted mid-way at every step.
        let mut q = Problem::new(String::new(), grid(12, 0.9), &ticking);
        for discount in [0.95, 0.97, 0.99] {
            q = q.reparametrised(grid(12, discount), &ticking);
        }
        while q.refining().is_some() {
            q.advance(&ticking, FRAME_BUDGET_MS);
        }
        assert_eq!(bits(&q.solved.utility), bits(&fresh.solved.utility));
    }

    #[test]
    fn values_at_the_sweep_cap_do_not_depend_on_the_path_the_living_reward_took() {
        // γ = 1 and a living reward of +10: no fixed point, so every solve
        // stops at the cap; the values shown are the cold solve's (what the
        // command line prints), however the slider got to 10.
        let aima = crate::gridworld::presets::find("aima-4x3").unwrap().layout();
        let with = |r: f64| {
            aima.with_params(Params {
                discount: 1.0,
                living_reward: r,
                ..*aima.params()
            })
            .unwrap()
        };
        let cold = solve_live(&with(10.0).model());
        assert_eq!(cold.convergence, Convergence::SweepCap { cap: MAX_SWEEPS });
        for moves in [1usize, 5, 30] {
            let mut p = Problem::new(String::new(), with(-0.04), &still);
            for i in 1..=moves {
                let r = -0.04 + (10.0 + 0.04) * i as f64 / moves as f64;
                p = p.reparametrised(with(if i == moves { 10.0 } else { r }), &still);
            }
            assert_eq!(bits(&p.solved.utility), bits(&cold.utility), "{moves} moves");
            assert_eq!(p.solved.convergence, cold.convergence);
        }
    }

    #[test]
    fn an_edit_refines_from_the_values_shown_to_the_answer_a_fresh_load_gives() {
        let g = grid(30, 0.99);
        let p = Problem::new("preset".into(), g.clone(), &still);
        // A wall painted in the middle of the grid.
        let (r, c) = (15, 10);
        assert!(!g.cell(r, c).is_wall());
        let walled = crate::gridworld::edit::set_cell(&g, r, c, crate::gridworld::Cell::Wall).unwrap();
        let fresh = Problem::new(String::new(), walled.clone(), &still);
        let mut q = p.edited(String::new(), walled, &ticking);
        assert_eq!(q.preset, "", "an edited layout is no preset's");
        assert_eq!(q.refining().map(|r| r.start), Some(Start::Warm));
        // The values shown right after the edit are the old answer, refined,
        // not U = 0 (a cold start would still be near −0.04 · k after k
        // sweeps at the start, 29 rows from the +1): far from the wall they
        // have hardly moved.
        let start = g.index(29, 0);
        assert!(p.solved.utility[start].abs() > 0.3, "{}", p.solved.utility[start]);
        assert!((q.solved.utility[start] - p.solved.utility[start]).abs() < 0.05);
        while q.refining().is_some() {
            q.advance(&ticking, FRAME_BUDGET_MS);
        }
        assert_eq!(bits(&q.solved.utility), bits(&fresh.solved.utility));
        assert_eq!(q.solved.greedy, fresh.solved.greedy);
    }

    #[test]
    fn the_cold_solve_waits_for_the_next_frame_once_the_warm_answer_is_shown() {
        let p = Problem::new(String::new(), grid(20, 0.9), &still);
        // The same parameters again: the warm start converges at once.
        let q = p.reparametrised(grid(20, 0.9), &ticking);
        assert_eq!(q.solved.convergence, Convergence::Converged);
        let r = q.refining().expect("the cold solve is still to come");
        assert_eq!(r.start, Start::Cold);
        assert_eq!(
            r.sweeps, 0,
            "no cold sweep in the piece of solving that showed the warm answer"
        );
        // Without a moving clock the whole solve runs at once.
        let whole = p.reparametrised(grid(20, 0.9), &still);
        assert!(whole.refining().is_none());
        assert_eq!(bits(&whole.solved.utility), bits(&p.solved.utility));
    }

    #[test]
    fn the_warm_start_is_shown_while_the_cold_solve_runs() {
        let mut p = Problem::new(String::new(), grid(20, 0.9), &still);
        let before = p.solved.utility.clone();
        // One sweep a budget: the warm phase shows values near the old ones.
        p = p.reparametrised(grid(20, 0.91), &ticking);
        let shown = p.solved.utility.clone();
        let near = before.iter().zip(shown.iter()).all(|(a, b)| (a - b).abs() < 0.5);
        assert!(near, "the values shown start from the old answer, not from 0");
        assert_eq!(p.refining().map(|r| r.start), Some(Start::Warm));
        while p.refining().is_some_and(|r| r.start == Start::Warm) {
            p.advance(&ticking, FRAME_BUDGET_MS);
        }
        // Now the cold solve runs: the converged warm answer stays on show.
        let warm = p.solved.clone();
        assert_eq!(warm.convergence, Convergence::Converged);
        if p.refining().is_some() {
            p.advance(&ticking, 2.0);
            if p.refining().is_some() {
                assert_eq!(p.solved, warm);
            }
        }
    }

    #[test]
    fn one_sweep_cap_for_every_size_and_the_advice_fits_the_discount() {
        // γ = 1 with a living reward and no terminal: U grows by −0.04 a sweep, forever.
        for row in ["S", "S . .", "S . . . . . . . . ."] {
            let text = format!("gamma: 1\nliving_reward: -0.04\n{row}\n");
            let g = crate::gridworld::layout::parse(&text).unwrap();
            let n = g.cells().len();
            let p = Problem::new(String::new(), g, &still);
            assert_eq!(
                p.solved.convergence,
                Convergence::SweepCap { cap: MAX_SWEEPS },
                "{n} cells"
            );
            assert_eq!(p.convergence_notice().unwrap().text.id, "notice-sweep-cap");
        }
        let solved = Solved {
            convergence: Convergence::SweepCap { cap: MAX_SWEEPS },
            ..solve_live(&grid(3, 0.9).model())
        };
        assert_eq!(
            convergence_notice(&solved, 0.999).unwrap().text.id,
            "notice-sweep-cap-discounted"
        );
    }
}
