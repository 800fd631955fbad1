//! Parameter puzzles in the style of CS188's DiscountGrid and BridgeGrid
//! (Berkeley's Pacman project 3, `analysis.py`, questions 2 and 3): pick γ,
//! the noise n and the living reward R so that the optimal policy does what
//! the goal says.
//!
//! **Checking** solves the preset with the student's parameters (value
//! iteration to ‖U − U*‖∞ < 10⁻⁹, the preset's noise model and reward
//! convention), takes the greedy policy (ties: the first of up, right, down,
//! left) and follows it from the start cell **deterministically**: each step
//! goes to the intended destination of π(s), ignoring the noise — CS188's
//! grader does the same ("the most probable path", "when moving without
//! noise"). The path ends in a terminal, or when it comes back to a cell it
//! visited (the episode would never end). Goals:
//! - *exit* at a given terminal, optionally *risking the cliff* (some cell of
//!   the path after the start is next to a cliff cell, a terminal with a
//!   negative reward) or *avoiding the cliff* (none is);
//! - *never exit* (the path reaches no terminal).
//!
//! Some puzzles fix a parameter ("cross the bridge with noise 0.2"). "Not
//! possible" is an answer: it is right exactly for the puzzles whose
//! [`Puzzle::solution`] is `None`, a claim the tests verify by searching the
//! parameter grid [`SearchGrid::standard`] (and a finer one) — a search, not
//! a proof; the argument for the bridge is in [`PUZZLES`].

use super::worked::short;
use crate::gridworld::{presets, Action, GridError, Gridworld, Params};
use crate::solve::{self, value_iteration, Stopping, SweepMode};
use serde::{Deserialize, Serialize};
use thiserror::Error;

/// ‖U − U*‖∞ of a puzzle's solve.
const SOLVE_TOLERANCE: f64 = 1e-9;
/// Sweep cap of a puzzle's solve (γ = 1 with a positive living reward never converges).
const SOLVE_MAX_SWEEPS: usize = 20_000;
/// Two parameter values closer than this are the same (for fixed parameters).
const SAME: f64 = 1e-12;

/// γ, n and R: what a student answers.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct PuzzleParams {
    pub discount: f64,
    pub noise: f64,
    pub living_reward: f64,
}

/// A puzzle answer.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum PuzzleAnswer {
    Params(PuzzleParams),
    /// "No parameters do this."
    NotPossible,
}

/// Which way the path to an exit goes.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Route {
    Any,
    /// Some cell of the path after the start is next to a cliff cell.
    RiskingCliff,
    /// No cell of the path after the start is next to a cliff cell.
    AvoidingCliff,
}

/// What the greedy path must do.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Goal {
    /// End in the terminal at (row, col), 0-based from the top.
    Exit { row: usize, col: usize, route: Route },
    /// Reach no terminal.
    NeverExit,
}

/// Parameters a puzzle does not let the student change.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Fixed {
    pub discount: Option<f64>,
    pub noise: Option<f64>,
    pub living_reward: Option<f64>,
}

const FREE: Fixed = Fixed {
    discount: None,
    noise: None,
    living_reward: None,
};

/// One puzzle on one preset.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Puzzle {
    /// The goal's name on the command line (`--goal`).
    pub id: &'static str,
    /// The preset it is played on.
    pub preset: &'static str,
    /// The goal in words.
    pub title: &'static str,
    pub goal: Goal,
    pub fixed: Fixed,
    /// A parameter set that achieves the goal (found by search, checked by
    /// the tests), or `None`: not possible.
    pub solution: Option<PuzzleParams>,
    /// A parameter set that does not (checked by the tests).
    pub failing: PuzzleParams,
}

const fn params(discount: f64, noise: f64, living_reward: f64) -> PuzzleParams {
    PuzzleParams {
        discount,
        noise,
        living_reward,
    }
}

/// The puzzles. DiscountGrid (`cs188-discount`): the close exit +1 at 2,2,
/// the distant exit +10 at 2,4, the cliff along the bottom row, the start
/// at 3,0. BridgeGrid (`cs188-bridge`): the start at 1,1 on a bridge between
/// two rows of −100 cells, +1 at 1,0 and +10 at 1,6. With the defaults
/// (γ = 0.9, noise 0.2, R = 0) the greedy policy takes the +1 exit
/// at 1,0 and the agent never crosses. With noise 0.2 and R = 0 every action on
/// the bridge falls with probability at least 0.2, so U(1,2) ≤ γ (0.8 · 10 −
/// 0.2 · 100) < 0, and left (the +1 exit, −19.2 γ) beats right (0.8 γ U(1,2) −
/// 20 γ) for every γ > 0, while at γ = 0 all actions tie and the first, up,
/// falls: "changing only the discount" is not possible. A positive living
/// reward changes that: with a small γ, staying alive on the bridge is worth
/// more than the +1 exit, and the agent walks on to the +10.
pub const PUZZLES: &[Puzzle] = &[
    Puzzle {
        id: "close-risky",
        preset: "cs188-discount",
        title: "Prefer the close exit (+1), risking the cliff (-10)",
        goal: Goal::Exit {
            row: 2,
            col: 2,
            route: Route::RiskingCliff,
        },
        fixed: FREE,
        solution: Some(params(0.3, 0.0, 0.0)),
        failing: params(0.9, 0.2, 0.0),
    },
    Puzzle {
        id: "close-safe",
        preset: "cs188-discount",
        title: "Prefer the close exit (+1), but avoiding the cliff (-10)",
        goal: Goal::Exit {
            row: 2,
            col: 2,
            route: Route::AvoidingCliff,
        },
        fixed: FREE,
        solution: Some(params(0.3, 0.2, 0.0)),
        failing: params(0.3, 0.0, 0.0),
    },
    Puzzle {
        id: "distant-risky",
        preset: "cs188-discount",
        title: "Prefer the distant exit (+10), risking the cliff (-10)",
        goal: Goal::Exit {
            row: 2,
            col: 4,
            route: Route::RiskingCliff,
        },
        fixed: FREE,
        solution: Some(params(0.9, 0.0, 0.0)),
        failing: params(0.9, 0.2, 0.0),
    },
    Puzzle {
        id: "distant-safe",
        preset: "cs188-discount",
        title: "Prefer the distant exit (+10), avoiding the cliff (-10)",
        goal: Goal::Exit {
            row: 2,
            col: 4,
            route: Route::AvoidingCliff,
        },
        fixed: FREE,
        solution: Some(params(0.9, 0.2, 0.0)),
        failing: params(0.9, 0.0, 0.0),
    },
    Puzzle {
        id: "avoid-exits",
        preset: "cs188-discount",
        title: "Avoid both exits and the cliff (so an episode never terminates)",
        goal: Goal::NeverExit,
        fixed: FREE,
        solution: Some(params(0.9, 0.2, 2.0)),
        failing: params(0.9, 0.2, 0.0),
    },
    Puzzle {
        id: "cross-bridge",
        preset: "cs188-bridge",
        title: "Cross the bridge to the +10 exit (living reward 0)",
        goal: Goal::Exit {
            row: 1,
            col: 6,
            route: Route::Any,
        },
        fixed: Fixed {
            discount: None,
            noise: None,
            living_reward: Some(0.0),
        },
        solution: Some(params(0.9, 0.0, 0.0)),
        failing: params(0.9, 0.2, 0.0),
    },
    Puzzle {
        id: "cross-bridge-discount-only",
        preset: "cs188-bridge",
        title: "Cross the bridge to the +10 exit with noise 0.2 and living reward 0, changing only the discount",
        goal: Goal::Exit {
            row: 1,
            col: 6,
            route: Route::Any,
        },
        fixed: Fixed {
            discount: None,
            noise: Some(0.2),
            living_reward: Some(0.0),
        },
        solution: None,
        failing: params(0.99, 0.2, 0.0),
    },
    Puzzle {
        id: "cross-bridge-noisy",
        preset: "cs188-bridge",
        title: "Cross the bridge to the +10 exit with noise 0.2 (any discount and living reward)",
        goal: Goal::Exit {
            row: 1,
            col: 6,
            route: Route::Any,
        },
        fixed: Fixed {
            discount: None,
            noise: Some(0.2),
            living_reward: None,
        },
        solution: Some(params(0.1, 0.2, 5.0)),
        failing: params(0.9, 0.2, 0.0),
    },
];

/// The puzzle `id` on `preset`.
pub fn find(preset: &str, id: &str) -> Option<&'static Puzzle> {
    PUZZLES.iter().find(|p| p.preset == preset && p.id == id)
}

/// The presets that have puzzles, in table order.
pub fn presets_with_puzzles() -> Vec<&'static str> {
    let mut out: Vec<&'static str> = Vec::new();
    for p in PUZZLES {
        if !out.contains(&p.preset) {
            out.push(p.preset);
        }
    }
    out
}

/// Why a puzzle answer cannot be checked.
#[derive(Debug, Error, Clone, PartialEq)]
pub enum PuzzleError {
    #[error("no puzzle `{goal}` on {preset}; its goals are: {known}")]
    UnknownGoal {
        preset: String,
        goal: String,
        known: String,
    },
    #[error("no puzzles on preset `{0}`; the presets with puzzles are: {1}")]
    NoPuzzles(String, String),
    #[error("this puzzle fixes {name} = {value}; you gave {given}")]
    FixedParameter { name: &'static str, value: f64, given: f64 },
    #[error("bad parameter: {0}")]
    Param(#[from] GridError),
    #[error("the utilities do not converge with γ = {discount} and living reward {living_reward} (with γ = 1 a positive living reward grows without bound), so there is no greedy policy to follow: use γ < 1")]
    NotConverged { discount: f64, living_reward: f64 },
    #[error("the layout has no start cell to follow the policy from")]
    NoStart,
}

impl crate::i18n::Localize for PuzzleError {
    fn text(&self) -> crate::i18n::Text {
        use crate::i18n::Text;
        match self {
            PuzzleError::NotConverged { .. } => Text::new("error-puzzle-not-converged"),
            PuzzleError::NoStart => Text::new("error-puzzle-no-start"),
            PuzzleError::FixedParameter { name, value, given } => Text::new("error-puzzle-fixed")
                .arg("name", *name)
                .short("value", *value)
                .short("given", *given),
            PuzzleError::Param(e) => crate::i18n::Localize::text(e),
            // The page offers only the current preset's goals.
            other => Text::new("error-exercise-other").arg("error", other.to_string()),
        }
    }
}

/// Looks a goal up, with errors that list what exists.
pub fn lookup(preset: &str, goal: &str) -> Result<&'static Puzzle, PuzzleError> {
    let on_preset: Vec<&str> = PUZZLES.iter().filter(|p| p.preset == preset).map(|p| p.id).collect();
    if on_preset.is_empty() {
        return Err(PuzzleError::NoPuzzles(
            preset.to_string(),
            presets_with_puzzles().join(", "),
        ));
    }
    find(preset, goal).ok_or_else(|| PuzzleError::UnknownGoal {
        preset: preset.to_string(),
        goal: goal.to_string(),
        known: on_preset.join(", "),
    })
}

/// The greedy path from the start, followed without noise.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct GreedyPath {
    /// (row, col) of every cell visited, the start first, the terminal last.
    pub cells: Vec<[usize; 2]>,
    /// The terminal it ends in, or `None` when it loops.
    pub ends_at: Option<[usize; 2]>,
}

/// What checking a puzzle answer found.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct PuzzleOutcome {
    pub achieved: bool,
    /// The greedy path of the answer's parameters (for "not possible": of
    /// the known solution when there is one, else empty).
    pub path: Vec<[usize; 2]>,
    pub ends_at: Option<[usize; 2]>,
    pub explanation: String,
    /// π(s) of the solve, row-major (`None` for walls and terminals): for drawing arrows.
    #[serde(skip)]
    pub policy: Vec<Option<Action>>,
    /// U* of the solve, row-major.
    #[serde(skip)]
    pub utility: Vec<f64>,
}

/// A solved puzzle layout: its greedy policy, its utilities and the path.
#[derive(Debug, Clone, PartialEq)]
pub struct Played {
    pub policy: Vec<Option<Action>>,
    pub utility: Vec<f64>,
    pub path: GreedyPath,
    /// Cells of the path where tied actions lead to different cells, so the
    /// tie-break (up, right, down, left) chose the way.
    pub tied_at: Vec<[usize; 2]>,
    /// The tied greedy actions of every cell (empty for walls and terminals).
    pub ties: Vec<Vec<Action>>,
}

/// What the other tie-breaks would do: every path that follows some
/// maximiser in every cell.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct TieOutcomes {
    /// Some tie-break meets the goal.
    pub some_meet: bool,
    /// Some tie-break misses it.
    pub some_miss: bool,
    /// All paths were followed (false: more than [`MAX_TIE_PATHS`] steps).
    pub complete: bool,
}

impl TieOutcomes {
    /// Whether the verdict would change with another tie-break (or could not be settled).
    pub fn depends_on_ties(&self) -> bool {
        (self.some_meet && self.some_miss) || !self.complete
    }
}

/// Most path steps [`Puzzle::tie_outcomes`] explores.
pub const MAX_TIE_PATHS: usize = 1_000_000;

impl Puzzle {
    /// The preset's layout. The table's presets exist (checked by the tests).
    pub fn layout(&self) -> Gridworld {
        presets::find(self.preset)
            .unwrap_or_else(|| panic!("puzzle {} names the missing preset {}", self.id, self.preset))
            .layout()
    }

    /// Whether some parameters achieve the goal.
    pub fn possible(&self) -> bool {
        self.solution.is_some()
    }

    /// Solves the layout with `p` and follows the greedy policy.
    pub fn play(&self, p: &PuzzleParams) -> Result<Played, PuzzleError> {
        let base = self.layout();
        let grid = base.with_params(Params {
            discount: p.discount,
            noise: p.noise,
            living_reward: p.living_reward,
            ..*base.params()
        })?;
        let model = grid.model();
        let solution = value_iteration::solve(
            &model,
            SweepMode::Synchronous,
            &Stopping {
                tolerance: SOLVE_TOLERANCE,
                max_sweeps: SOLVE_MAX_SWEEPS,
            },
        );
        if !solution.converged() {
            return Err(PuzzleError::NotConverged {
                discount: p.discount,
                living_reward: p.living_reward,
            });
        }
        let greedy = solve::greedy(&model, &solution.utility);
        let policy: Vec<Option<Action>> = greedy.action.iter().map(|a| a.map(Action::from_index)).collect();
        let path = follow(&grid, &policy)?;
        let tied_at = path
            .cells
            .iter()
            .filter(|c| {
                let ties = &greedy.ties[grid.index(c[0], c[1])];
                ties.iter().any(|&a| {
                    grid.destination(c[0], c[1], Action::from_index(a))
                        != grid.destination(c[0], c[1], Action::from_index(ties[0]))
                })
            })
            .copied()
            .collect();
        Ok(Played {
            policy,
            utility: solution.utility,
            path,
            tied_at,
            ties: greedy
                .ties
                .iter()
                .map(|t| t.iter().map(|&a| Action::from_index(a)).collect())
                .collect(),
        })
    }

    /// Whether a path meets the goal on this puzzle's layout.
    pub fn meets(&self, grid: &Gridworld, path: &GreedyPath) -> bool {
        match self.goal {
            Goal::NeverExit => path.ends_at.is_none(),
            Goal::Exit { row, col, route } => {
                if path.ends_at != Some([row, col]) {
                    return false;
                }
                let near = path.cells[1..]
                    .iter()
                    .filter(|c| !grid.cell(c[0], c[1]).is_terminal())
                    .any(|c| next_to_cliff(grid, c[0], c[1]));
                match route {
                    Route::Any => true,
                    Route::RiskingCliff => near,
                    Route::AvoidingCliff => !near,
                }
            }
        }
    }

    /// Follows every tie-break from the start (depth first, at most
    /// [`MAX_TIE_PATHS`] steps) and says which meet the goal.
    pub fn tie_outcomes(&self, grid: &Gridworld, played: &Played) -> TieOutcomes {
        let mut out = TieOutcomes {
            some_meet: false,
            some_miss: false,
            complete: true,
        };
        let Some((r, c)) = grid.start() else { return out };
        let mut cells = vec![[r, c]];
        let mut budget = MAX_TIE_PATHS;
        self.explore(grid, played, &mut cells, &mut budget, &mut out);
        out
    }

    fn explore(
        &self,
        grid: &Gridworld,
        played: &Played,
        cells: &mut Vec<[usize; 2]>,
        budget: &mut usize,
        out: &mut TieOutcomes,
    ) {
        if *budget == 0 {
            out.complete = false;
            return;
        }
        *budget -= 1;
        let [r, c] = *cells.last().unwrap_or(&[0, 0]);
        let done = |cells: &Vec<[usize; 2]>, ends_at, out: &mut TieOutcomes| {
            let path = GreedyPath {
                cells: cells.clone(),
                ends_at,
            };
            if self.meets(grid, &path) {
                out.some_meet = true;
            } else {
                out.some_miss = true;
            }
        };
        if grid.cell(r, c).is_terminal() {
            done(cells, Some([r, c]), out);
            return;
        }
        let mut next: Vec<[usize; 2]> = played.ties[grid.index(r, c)]
            .iter()
            .map(|&a| {
                let (nr, nc) = grid.destination(r, c, a);
                [nr, nc]
            })
            .collect();
        next.dedup();
        for n in next {
            if cells.contains(&n) {
                done(cells, None, out);
            } else {
                cells.push(n);
                self.explore(grid, played, cells, budget, out);
                cells.pop();
            }
            if out.some_meet && out.some_miss {
                return;
            }
        }
    }

    /// Whether `p` achieves the goal (fixed parameters are not checked here).
    pub fn achieves(&self, p: &PuzzleParams) -> Result<bool, PuzzleError> {
        let played = self.play(p)?;
        Ok(self.meets(&self.layout(), &played.path))
    }

    /// Checks an answer.
    pub fn check(&self, answer: &PuzzleAnswer) -> Result<PuzzleOutcome, PuzzleError> {
        let grid = self.layout();
        match answer {
            PuzzleAnswer::NotPossible => {
                let (path, ends_at, policy, utility, explanation) = match &self.solution {
                    Some(s) => {
                        let played = self.play(s)?;
                        let text = format!(
                            "Actually, it is possible: for example γ = {}, noise {}, living reward {}: {}",
                            short(s.discount),
                            short(s.noise),
                            short(s.living_reward),
                            self.describe(&grid, &played)
                        );
                        (
                            played.path.cells,
                            played.path.ends_at,
                            played.policy,
                            played.utility,
                            text,
                        )
                    }
                    None => (
                        Vec::new(),
                        None,
                        Vec::new(),
                        Vec::new(),
                        format!("Right: no parameters achieve this ({}).", self.title),
                    ),
                };
                Ok(PuzzleOutcome {
                    achieved: !self.possible(),
                    path,
                    ends_at,
                    explanation,
                    policy,
                    utility,
                })
            }
            PuzzleAnswer::Params(p) => {
                for (name, fixed, given) in [
                    ("γ", self.fixed.discount, p.discount),
                    ("the noise", self.fixed.noise, p.noise),
                    ("the living reward", self.fixed.living_reward, p.living_reward),
                ] {
                    if let Some(value) = fixed {
                        if (value - given).abs() > SAME {
                            return Err(PuzzleError::FixedParameter { name, value, given });
                        }
                    }
                }
                let played = self.play(p)?;
                let achieved = self.meets(&grid, &played.path);
                let head = if achieved { "Achieved" } else { "Not achieved" };
                let mut explanation = format!("{head} ({}): {}", self.title, self.describe(&grid, &played));
                if !achieved && !self.possible() {
                    explanation.push_str(" No parameters achieve this goal: the answer is \"not possible\".");
                }
                Ok(PuzzleOutcome {
                    achieved,
                    path: played.path.cells,
                    ends_at: played.path.ends_at,
                    explanation,
                    policy: played.policy,
                    utility: played.utility,
                })
            }
        }
    }

    /// "the greedy path from (1,2) goes right, right, up and ends in the +1
    /// exit at (3,3), next to the cliff": cells in the notes' (column,row)
    /// from the bottom left, as the sheets and tables write them.
    fn describe(&self, grid: &Gridworld, played: &Played) -> String {
        let path = &played.path;
        let moves: Vec<&str> = path
            .cells
            .windows(2)
            .map(|w| {
                let (dr, dc) = (w[1][0] as isize - w[0][0] as isize, w[1][1] as isize - w[0][1] as isize);
                Action::ALL
                    .into_iter()
                    .find(|a| a.delta() == (dr, dc))
                    .map(|a| a.name())
                    .unwrap_or("?")
            })
            .collect();
        let start = path.cells[0];
        let label = |r: usize, c: usize| crate::gridworld::coords::CoordStyle::AimaXy.format(grid, r, c);
        let near = path.cells[1..]
            .iter()
            .filter(|c| !grid.cell(c[0], c[1]).is_terminal())
            .any(|c| next_to_cliff(grid, c[0], c[1]));
        let route = if moves.is_empty() {
            "stays where it is".to_string()
        } else {
            format!("goes {}", moves.join(", "))
        };
        let end = match path.ends_at {
            Some([r, c]) => {
                let v = grid.cell_reward(r, c);
                if v > 0.0 {
                    format!("ends in the +{} exit at {}", short(v), label(r, c))
                } else {
                    format!("ends in a {} cell (the cliff) at {}", short(v), label(r, c))
                }
            }
            None => "then comes back to a cell it visited: it never reaches an exit".to_string(),
        };
        let risk = match (self.goal, near) {
            (Goal::Exit { route: Route::Any, .. }, _) => "",
            (_, true) => ", passing next to the cliff",
            (_, false) => ", never next to the cliff",
        };
        let ties = if played.tied_at.is_empty() {
            String::new()
        } else {
            let cells: Vec<String> = played.tied_at.iter().map(|c| label(c[0], c[1])).collect();
            let outcomes = self.tie_outcomes(grid, played);
            let matters = if outcomes.depends_on_ties() {
                " and another choice among them would change the verdict"
            } else {
                ", but every choice among them gives the same verdict"
            };
            format!(
                " (At {} several actions tie for the best; the path takes the first of up, right, down, left{matters}.)",
                cells.join(", ")
            )
        };
        format!(
            "following the greedy policy without noise from {} the path {route} and {end}{risk}.{ties}",
            label(start[0], start[1])
        )
    }

    /// The parameter sets of `grid` this puzzle allows (fixed ones held),
    /// each with whether it achieves the goal; sets that do not converge
    /// are counted apart.
    pub fn search(&self, grid: &SearchGrid) -> SearchSummary {
        let pick = |fixed: Option<f64>, values: &[f64]| fixed.map(|v| vec![v]).unwrap_or_else(|| values.to_vec());
        let mut summary = SearchSummary::default();
        for &discount in &pick(self.fixed.discount, &grid.discounts) {
            for &noise in &pick(self.fixed.noise, &grid.noises) {
                for &living_reward in &pick(self.fixed.living_reward, &grid.living_rewards) {
                    let p = params(discount, noise, living_reward);
                    match self.achieves(&p) {
                        Ok(true) => summary.solving.push(p),
                        Ok(false) => summary.failing += 1,
                        Err(_) => summary.skipped += 1,
                    }
                }
            }
        }
        summary
    }
}

/// The parameter values a search tries.
#[derive(Debug, Clone, PartialEq)]
pub struct SearchGrid {
    pub discounts: Vec<f64>,
    pub noises: Vec<f64>,
    pub living_rewards: Vec<f64>,
}

impl SearchGrid {
    /// γ and n from 0 to 1 in steps of 0.05; R from −10 to 10 (0, ±0.01,
    /// ±0.05, ±0.1, ±0.2, ±0.5, ±1, ±2, ±5, ±10).
    pub fn standard() -> Self {
        let steps = |n: usize| (0..=n).map(|i| i as f64 / n as f64).collect::<Vec<_>>();
        let mut living_rewards = vec![0.0];
        for r in [0.01, 0.05, 0.1, 0.2, 0.5, 1.0, 2.0, 5.0, 10.0] {
            living_rewards.push(r);
            living_rewards.push(-r);
        }
        living_rewards.sort_by(f64::total_cmp);
        SearchGrid {
            discounts: steps(20),
            noises: steps(20),
            living_rewards,
        }
    }
}

/// What a search found.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct SearchSummary {
    pub solving: Vec<PuzzleParams>,
    pub failing: usize,
    /// Parameter sets whose utilities did not converge.
    pub skipped: usize,
}

/// Follows `policy` from the start without noise until a terminal or a
/// cell already visited.
pub fn follow(grid: &Gridworld, policy: &[Option<Action>]) -> Result<GreedyPath, PuzzleError> {
    let (mut r, mut c) = grid.start().ok_or(PuzzleError::NoStart)?;
    let mut cells = vec![[r, c]];
    loop {
        if grid.cell(r, c).is_terminal() {
            return Ok(GreedyPath {
                ends_at: Some([r, c]),
                cells,
            });
        }
        let action = policy[grid.index(r, c)].unwrap_or(Action::Up);
        let (nr, nc) = grid.destination(r, c, action);
        if cells.contains(&[nr, nc]) {
            return Ok(GreedyPath { cells, ends_at: None });
        }
        cells.push([nr, nc]);
        (r, c) = (nr, nc);
    }
}

/// A cell is next to the cliff when one of its four neighbours is a
/// terminal with a negative reward.
fn next_to_cliff(grid: &Gridworld, row: usize, col: usize) -> bool {
    Action::ALL.into_iter().any(|a| {
        let (dr, dc) = a.delta();
        let (r, c) = (row as isize + dr, col as isize + dc);
        r >= 0
            && c >= 0
            && (r as usize) < grid.rows()
            && (c as usize) < grid.cols()
            && matches!(grid.cell(r as usize, c as usize), crate::gridworld::Cell::Terminal(v) if v < 0.0)
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::gridworld::layout;

    #[test]
    fn a_path_ends_in_a_terminal_or_when_it_loops() {
        let g = layout::parse("S . +1\n. . -1\n").unwrap();
        let right = vec![Some(Action::Right); 6];
        let p = follow(&g, &right).unwrap();
        assert_eq!(p.cells, vec![[0, 0], [0, 1], [0, 2]]);
        assert_eq!(p.ends_at, Some([0, 2]));
        // Down then right, right, up: a loop through (1,0) (1,1) (0,1)? Down, right, up, left.
        let mut lp = vec![None; 6];
        lp[0] = Some(Action::Down);
        lp[3] = Some(Action::Right);
        lp[4] = Some(Action::Up);
        lp[1] = Some(Action::Left);
        let p = follow(&g, &lp).unwrap();
        assert_eq!(p.cells, vec![[0, 0], [1, 0], [1, 1], [0, 1]]);
        assert_eq!(p.ends_at, None);
        // Into a wall: the agent stays, which is a loop at once.
        let up = vec![Some(Action::Up); 6];
        assert_eq!(follow(&g, &up).unwrap().cells, vec![[0, 0]]);
        let no_start = layout::parse(". +1\n").unwrap();
        assert_eq!(follow(&no_start, &right), Err(PuzzleError::NoStart));
    }

    #[test]
    fn cells_next_to_a_negative_terminal_are_next_to_the_cliff() {
        let g = layout::parse(". . +1\n. . -1\n").unwrap();
        assert!(next_to_cliff(&g, 0, 2) && next_to_cliff(&g, 1, 1));
        assert!(!next_to_cliff(&g, 0, 0) && !next_to_cliff(&g, 0, 1));
    }

    #[test]
    fn every_puzzle_names_a_preset_with_a_start() {
        for p in PUZZLES {
            assert!(p.layout().start().is_some(), "{}", p.id);
            assert_eq!(find(p.preset, p.id), Some(p));
        }
    }
}
