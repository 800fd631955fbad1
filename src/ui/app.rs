//! The app state: a `Reducible` with an [`Action`] enum, the only place the
//! state changes. Every parameter change re-solves the layout to
//! convergence (warm-started from the last converged utilities, which value
//! iteration allows: it converges from any start).

use crate::gridworld::{presets, GridModel, Gridworld, NoiseModel, Params, RewardConvention};
use crate::solve::{self, Convergence, Greedy, Stopping, SweepMode, ValueIteration};
use std::rc::Rc;
use yew::prelude::*;

/// At most this many single-state backups per re-solve, so a slider move on
/// a layout that does not converge (γ = 1 with a trap) stays responsive.
pub const BACKUP_BUDGET: usize = 4_000_000;

/// The solved view of the current layout.
#[derive(Debug, Clone, PartialEq)]
pub struct Solved {
    pub utility: Rc<Vec<f64>>,
    pub greedy: Rc<Greedy>,
    pub sweeps: usize,
    pub residual: f64,
    pub convergence: Convergence,
}

/// A message shown above the grid.
#[derive(Debug, Clone, PartialEq)]
pub struct Notice {
    pub text: String,
    pub error: bool,
}

#[derive(Debug, Clone, PartialEq)]
pub struct AppState {
    /// The preset the layout came from (empty once edited or imported).
    pub preset: String,
    pub grid: Rc<Gridworld>,
    pub model: Rc<GridModel>,
    pub solved: Solved,
    /// Decimal places of the values printed in the cells.
    pub decimals: usize,
    pub notice: Option<Notice>,
    /// Time the last solve took (ms), for the speed budgets.
    pub solve_ms: f64,
}

/// Everything a user can do.
#[derive(Debug, Clone, PartialEq)]
pub enum Action {
    SelectPreset(String),
    SetDiscount(f64),
    SetNoise(f64),
    SetNoiseModel(NoiseModel),
    SetLivingReward(f64),
    SetConvention(RewardConvention),
    SetDecimals(usize),
    /// A typed entry that did not parse: show why, change nothing.
    Invalid(String),
}

impl AppState {
    pub fn new() -> Self {
        Self::from_preset(presets::DEFAULT_PRESET)
    }

    /// The state a share link (URL fragment) describes; the default layout
    /// with a message when the fragment is damaged.
    pub fn from_fragment(fragment: &str) -> Self {
        let fragment = fragment.trim_start_matches('#');
        if fragment.is_empty() {
            return Self::new();
        }
        match crate::share::decode(fragment) {
            Ok(grid) => Self::from_grid(String::new(), grid, None),
            Err(e) => {
                let mut state = Self::new();
                state.notice = Some(Notice {
                    text: format!("Could not open the link: {e}. Showing the default layout instead."),
                    error: true,
                });
                state
            }
        }
    }

    /// The initial state: from the page's URL fragment if it has one.
    pub fn initial() -> Self {
        let hash = web_sys::window().and_then(|w| w.location().hash().ok()).unwrap_or_default();
        Self::from_fragment(&hash)
    }

    fn from_preset(id: &str) -> Self {
        let preset = presets::find(id).unwrap_or(&presets::PRESETS[0]);
        Self::from_grid(preset.id.to_string(), preset.layout(), None)
    }

    fn from_grid(preset: String, grid: Gridworld, warm: Option<&[f64]>) -> Self {
        let t0 = crate::ui::now_ms();
        let model = grid.model();
        let solved = solve_view(&model, warm);
        let solve_ms = crate::ui::now_ms() - t0;
        let notice = convergence_notice(&solved);
        AppState {
            preset,
            grid: Rc::new(grid),
            model: Rc::new(model),
            solved,
            decimals: 2,
            notice,
            solve_ms,
        }
    }

    fn with_params(&self, params: Params) -> Self {
        match self.grid.with_params(params) {
            Ok(grid) => {
                let warm = (self.solved.convergence == Convergence::Converged && grid.cells() == self.grid.cells())
                    .then(|| self.solved.utility.as_slice());
                let mut next = Self::from_grid(self.preset.clone(), grid, warm);
                next.decimals = self.decimals;
                next
            }
            Err(e) => {
                let mut next = self.clone();
                next.notice = Some(Notice {
                    text: e.to_string(),
                    error: true,
                });
                next
            }
        }
    }
}

impl Default for AppState {
    fn default() -> Self {
        Self::new()
    }
}

/// Value iteration to convergence within [`BACKUP_BUDGET`].
pub fn solve_view(model: &GridModel, warm: Option<&[f64]>) -> Solved {
    use crate::mdp::Model;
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

fn convergence_notice(solved: &Solved) -> Option<Notice> {
    match solved.convergence {
        Convergence::Converged => None,
        Convergence::SweepCap { cap } => Some(Notice {
            text: format!(
                "Value iteration did not converge within {cap} sweeps (max |ΔU| = {:.2e} at the last sweep). With γ = 1 an agent that never reaches a terminal collects reward forever; lower γ or make every state reach a terminal.",
                solved.residual
            ),
            error: true,
        }),
        Convergence::Diverging => Some(Notice {
            text: "The utilities grow without bound: with γ = 1 the agent can collect a positive reward forever without reaching a terminal. Lower γ or the living reward.".into(),
            error: true,
        }),
    }
}

impl Reducible for AppState {
    type Action = Action;

    fn reduce(self: Rc<Self>, action: Action) -> Rc<Self> {
        let p = *self.grid.params();
        let next = match action {
            Action::SelectPreset(id) => {
                let mut next = AppState::from_preset(&id);
                next.decimals = self.decimals;
                next
            }
            Action::SetDiscount(discount) => self.with_params(Params { discount, ..p }),
            Action::SetNoise(noise) => self.with_params(Params { noise, ..p }),
            Action::SetNoiseModel(noise_model) => {
                // Keep the noise inside the new model's range.
                let probe = self.grid.with_params(Params { noise: 0.0, noise_model, ..p });
                let max = probe.map(|g| g.max_noise()).unwrap_or(1.0);
                self.with_params(Params {
                    noise_model,
                    noise: p.noise.min(max),
                    ..p
                })
            }
            Action::SetLivingReward(living_reward) => self.with_params(Params { living_reward, ..p }),
            Action::SetConvention(convention) => self.with_params(Params { convention, ..p }),
            Action::SetDecimals(decimals) => AppState {
                decimals: decimals.min(6),
                ..(*self).clone()
            },
            Action::Invalid(text) => AppState {
                notice: Some(Notice { text, error: true }),
                ..(*self).clone()
            },
        };
        Rc::new(next)
    }
}
