//! What `rl-lab irl` prints, and what a view shows side by side: the
//! inferred reward (raw, and normalised for display), value iteration's
//! utilities and policy for it, behaviour cloning's policy on the same
//! demonstrations, where the demonstrations passed, and how the inferred
//! policy does under the true reward. Rows are top first; `None` (JSON
//! `null`) on walls, on terminals for policies, and for `bc_policy` where no
//! demonstration took an action. `bc_ties` lists every action tied for the
//! clone's argmax_a N(s, a) (`bc_policy` is the first of them in
//! `Up, Right, Down, Left` order), `[]` where `bc_policy` is `null`.

use super::plan::{compare, plan, Comparison};
use super::{normalise, IrlError, IrlRun, Progress};
use crate::demos::{BehaviourClone, Demonstrations};
use crate::gridworld::{Action, Cell, Gridworld};
use serde::Serialize;
use std::fmt::Write;

/// The result of an inverse-RL run on a layout.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct IrlSummary {
    pub rows: usize,
    pub cols: usize,
    /// R̂(s), the inferred reward (under the layout's γ and noise).
    pub reward: Vec<Vec<Option<f64>>>,
    /// R̂ mapped to [0, 1] by (R̂ − min) / (max − min), for display.
    pub reward_normalised: Vec<Vec<Option<f64>>>,
    /// U under R̂ (value iteration).
    pub utilities: Vec<Vec<Option<f64>>>,
    /// π̂: value iteration's greedy policy for R̂.
    pub policy: Vec<Vec<Option<Action>>>,
    /// π_BC: the most frequent demonstrated action (the first of ties).
    pub bc_policy: Vec<Vec<Option<Action>>>,
    /// Every action tied for the most frequent in each cell, in
    /// `Up, Right, Down, Left` order; empty where no demonstration took an
    /// action (and on walls and terminals).
    pub bc_ties: Vec<Vec<Vec<Action>>>,
    /// Σ_a N(s, a): demonstrated steps taken in each cell.
    pub demonstrated_states: Vec<Vec<Option<u32>>>,
    pub iterations: usize,
    pub method: &'static str,
    pub features: &'static str,
    pub horizon: usize,
    pub converged: bool,
    /// How the run stands: converged, stalled or iteration_cap (running
    /// when it was stopped early).
    pub progress: Progress,
    /// The last iteration's objective (see [`super::IrlMethod::objective_name`]):
    /// MaxEnt's ℓ(θ) = θ · f̃ − log Z(θ) − (λ/2)‖θ‖², which is not a
    /// log-likelihood (it can be positive), or the projection's distance.
    pub objective: Option<f64>,
    /// MaxEnt: the mean log-likelihood of the demonstrated actions under the
    /// final θ's soft-optimal policy, (1/N) Σ_i Σ_t log π_θ(a_t | s_t) ≤ 0
    /// (see [`super::MaxEnt::action_log_likelihood`]); `None` (JSON `null`)
    /// for the projection method.
    pub mean_action_log_likelihood: Option<f64>,
    pub demonstrations: usize,
    /// U^π̂(start) under the true reward beside U*(start).
    pub value_at_start: Comparison,
    /// `Some(H)` when π̂ is the H-step policy (γ = 1 without convergence).
    pub finite_horizon_plan: Option<usize>,
    /// Tied greedy actions of π̂ (not in the JSON; used by the table).
    #[serde(skip)]
    pub ties: Vec<Vec<Vec<Action>>>,
}

/// What one grid of the table writes in cell (row, col).
type CellText<'a> = Box<dyn Fn(usize, usize) -> String + 'a>;

fn by_rows<T>(grid: &Gridworld, mut f: impl FnMut(usize) -> T) -> Vec<Vec<T>> {
    (0..grid.rows())
        .map(|r| (0..grid.cols()).map(|c| f(grid.index(r, c))).collect())
        .collect()
}

/// The cell U^π̂ is compared at: `start` if given, else the layout's start
/// cell, else the cell most demonstrations start in (the first of equals).
pub fn comparison_start(
    grid: &Gridworld,
    demonstrations: &Demonstrations,
    start: Option<(usize, usize)>,
) -> Option<(usize, usize)> {
    start.or_else(|| grid.start()).or_else(|| {
        let mut counts = std::collections::BTreeMap::new();
        for t in &demonstrations.trajectories {
            if let Some(s) = t.steps.first() {
                *counts.entry(s.cell()).or_insert(0usize) += 1;
            }
        }
        let most = counts.values().copied().max()?;
        counts.into_iter().find(|&(_, n)| n == most).map(|(cell, _)| cell)
    })
}

impl IrlSummary {
    /// Plans for the run's reward and compares at [`comparison_start`].
    pub fn new(
        grid: &Gridworld,
        demonstrations: &Demonstrations,
        run: &IrlRun,
        start: Option<(usize, usize)>,
    ) -> Result<Self, IrlError> {
        let reward = run.reward();
        let planned = plan(grid, &reward, run.horizon())?;
        let start = comparison_start(grid, demonstrations, start)
            .ok_or_else(|| IrlError::Start("no start cell to compare the policies at".into()))?;
        let value_at_start = compare(grid, &planned.policy, start)?;
        let clone = BehaviourClone::fit(grid, demonstrations)?;
        let counts = demonstrations.counts(grid);
        let cells = grid.cells();
        let wall = |s: usize| cells[s].is_wall();
        let shown = normalise(grid, &reward);
        Ok(IrlSummary {
            rows: grid.rows(),
            cols: grid.cols(),
            reward: by_rows(grid, |s| (!wall(s)).then(|| reward[s])),
            reward_normalised: by_rows(grid, |s| shown[s]),
            utilities: by_rows(grid, |s| (!wall(s)).then(|| planned.utility[s])),
            policy: by_rows(grid, |s| planned.policy[s]),
            bc_policy: by_rows(grid, |s| clone.action(s)),
            bc_ties: by_rows(grid, |s| clone.ties(s).to_vec()),
            demonstrated_states: by_rows(grid, |s| (!wall(s)).then(|| counts.steps_in(s))),
            iterations: run.iterations(),
            method: run.method().name(),
            features: run.features().set().name(),
            horizon: run.horizon(),
            converged: run.progress() == Progress::Converged,
            progress: run.progress(),
            objective: run.history().last().map(|i| i.objective),
            mean_action_log_likelihood: run.log_likelihood(),
            demonstrations: demonstrations.len(),
            value_at_start,
            finite_horizon_plan: planned.finite_horizon,
            ties: by_rows(grid, |s| {
                if cells[s].is_open() {
                    planned.ties[s].clone()
                } else {
                    Vec::new()
                }
            }),
        })
    }

    pub fn to_json(&self) -> String {
        serde_json::to_string(self).expect("a summary of numbers and strings always serialises")
    }

    /// Three grids as a person reads them: R̂ (normalised to 0–1, with
    /// terminals in brackets), π̂'s arrows and π_BC's arrows (`·` where no
    /// demonstration passed), each with all its tied actions (`↑→`), `#` for
    /// walls, `S` after the start cell.
    pub fn to_table(&self, grid: &Gridworld, decimals: usize) -> String {
        let mut out = String::new();
        let grids: [(&str, CellText); 3] = [
            (
                "inferred reward R̂, normalised to [0, 1] (shift and scale are not identifiable)",
                Box::new(|r, c| match grid.cell(r, c) {
                    Cell::Wall => "#".into(),
                    Cell::Terminal(_) => format!("[{:.*}]", decimals, self.reward_normalised[r][c].unwrap_or(0.0)),
                    _ => format!("{:.*}", decimals, self.reward_normalised[r][c].unwrap_or(0.0)),
                }),
            ),
            (
                "π̂: value iteration on R̂",
                Box::new(|r, c| match grid.cell(r, c) {
                    Cell::Wall => "#".into(),
                    Cell::Terminal(_) => "T".into(),
                    _ => self.ties[r][c].iter().map(|a| a.arrow()).collect(),
                }),
            ),
            (
                "π_BC: behaviour cloning (· = no demonstration here; ↑→ = tied counts)",
                Box::new(|r, c| match grid.cell(r, c) {
                    Cell::Wall => "#".into(),
                    Cell::Terminal(_) => "T".into(),
                    _ if self.bc_ties[r][c].is_empty() => "·".into(),
                    _ => self.bc_ties[r][c].iter().map(|a| a.arrow()).collect(),
                }),
            ),
        ];
        for (title, cell) in grids.iter() {
            let _ = writeln!(out, "{title}");
            let rows: Vec<Vec<String>> = (0..self.rows)
                .map(|r| {
                    (0..self.cols)
                        .map(|c| {
                            let text = cell(r, c);
                            if grid.cell(r, c) == Cell::Start {
                                format!("{text} S")
                            } else {
                                text
                            }
                        })
                        .collect()
                })
                .collect();
            let width = rows.iter().flatten().map(|s| s.chars().count()).max().unwrap_or(1);
            for row in rows {
                let line: Vec<String> = row
                    .iter()
                    .map(|s| format!("{s}{}", " ".repeat(width - s.chars().count())))
                    .collect();
                let _ = writeln!(out, "  {}", line.join("  ").trim_end());
            }
            out.push('\n');
        }
        out
    }
}
