//! "Optimize a policy given the reward function" (Dresden lecture, inverse
//! RL): value iteration ([`crate::solve`]) on the layout with its rewards
//! replaced by the inferred R(s), under the layout's own γ, noise and noise
//! model, in the state convention (R(s) paid in s, U(t) = R(t)):
//!
//! ```text
//! U(s) = R̂(s) + γ max_a Σ_{s'} P(s'|s, a) U(s'),   π̂(s) = argmax_a Σ_{s'} P(s'|s, a) U(s').
//! ```
//!
//! With γ = 1 an inferred reward can be positive on a loop of open cells,
//! and then U grows without bound; value iteration gets 10 H + 1000 sweeps,
//! and if it has not converged by then the plan is the H-step one (H sweeps
//! from U = 0, the horizon the reward was inferred over), marked in
//! [`Plan::finite_horizon`].
//!
//! [`compare`] then asks how well π̂ does under the *true* reward: its
//! utility U^π̂(start) on the original layout (exact policy evaluation) next
//! to U*(start).

use super::IrlError;
use crate::gridworld::{Action, Cell, Gridworld, RewardConvention, MAX_ABS_REWARD};
use crate::mdp::Model;
use crate::solve::{self, policy_iteration, value_iteration, Convergence, Policy, SolveError, Stopping, SweepMode};
use serde::Serialize;

/// ε of value iteration's stopping rule when planning.
pub const PLAN_TOLERANCE: f64 = 1e-9;

/// The policy value iteration finds for an inferred reward.
#[derive(Debug, Clone, PartialEq)]
pub struct Plan {
    /// The layout with R̂ as its rewards (state convention).
    pub layout: Gridworld,
    /// U under R̂ per cell.
    pub utility: Vec<f64>,
    /// π̂ per cell, `None` on walls and terminals.
    pub policy: Vec<Option<Action>>,
    /// Every greedy action per cell.
    pub ties: Vec<Vec<Action>>,
    pub sweeps: usize,
    /// `Some(H)` when value iteration did not converge and π̂ is the H-step policy.
    pub finite_horizon: Option<usize>,
}

/// The layout with R̂(s) as every non-wall cell's reward: terminals keep
/// their place with R̂(t), open cells become reward cells, the start cell
/// stays the start with R̂(start) as the living reward. State convention,
/// the layout's γ, noise and noise model.
pub fn reward_layout(grid: &Gridworld, reward: &[f64]) -> Result<Gridworld, IrlError> {
    if reward.len() != grid.cells().len() {
        return Err(IrlError::RewardShape {
            got: reward.len(),
            expected: grid.cells().len(),
        });
    }
    let mut params = *grid.params();
    params.convention = RewardConvention::State;
    params.living_reward = 0.0;
    let mut cells = Vec::with_capacity(reward.len());
    for (s, (&cell, &r)) in grid.cells().iter().zip(reward).enumerate() {
        let in_range = r.is_finite() && r.abs() <= MAX_ABS_REWARD;
        if !cell.is_wall() && !in_range {
            return Err(IrlError::RewardRange {
                at: grid.position(s),
                value: r,
            });
        }
        cells.push(match cell {
            Cell::Wall => Cell::Wall,
            Cell::Terminal(_) => Cell::Terminal(r),
            Cell::Start => {
                params.living_reward = r;
                Cell::Start
            }
            Cell::Open | Cell::Reward(_) => Cell::Reward(r),
        });
    }
    Ok(Gridworld::new(
        format!("{} (inferred reward)", grid.name()),
        grid.rows(),
        grid.cols(),
        cells,
        params,
    )?)
}

/// Value iteration on R̂ (see the module docs); `horizon` is the H used
/// when it does not converge.
pub fn plan(grid: &Gridworld, reward: &[f64], horizon: usize) -> Result<Plan, IrlError> {
    let layout = reward_layout(grid, reward)?;
    let model = layout.model();
    let max_sweeps = if layout.params().discount < 1.0 {
        solve::DEFAULT_MAX_SWEEPS
    } else {
        horizon.saturating_mul(10).saturating_add(1000)
    };
    let solution = value_iteration::solve(
        &model,
        SweepMode::Synchronous,
        &Stopping {
            tolerance: PLAN_TOLERANCE,
            max_sweeps,
        },
    );
    let (solution, finite_horizon) = match solution.convergence {
        Convergence::Converged => (solution, None),
        _ => (value_iteration::sweeps(&model, horizon), Some(horizon)),
    };
    let greedy = solve::greedy(&model, &solution.utility);
    let policy = (0..model.num_states())
        .map(|s| greedy.action[s].filter(|_| model.is_open(s)).map(Action::from_index))
        .collect();
    let ties = greedy
        .ties
        .iter()
        .map(|t| t.iter().map(|&a| Action::from_index(a)).collect())
        .collect();
    Ok(Plan {
        layout,
        utility: solution.utility,
        policy,
        ties,
        sweeps: solution.sweeps,
        finite_horizon,
    })
}

/// How a policy does under the layout's true reward.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Comparison {
    pub start: (usize, usize),
    /// U^π(start); `None` when π never reaches a terminal from some state it
    /// can get to and γ = 1 (its utility is not defined).
    pub value: Option<f64>,
    /// U*(start).
    pub optimal: f64,
}

impl Comparison {
    /// U*(start) − U^π(start) (∞ when U^π is undefined).
    pub fn regret(&self) -> f64 {
        self.value.map_or(f64::INFINITY, |v| self.optimal - v)
    }
}

/// U^π(start) against U*(start) on `grid` (its own rewards and convention).
pub fn compare(grid: &Gridworld, policy: &[Option<Action>], start: (usize, usize)) -> Result<Comparison, IrlError> {
    if policy.len() != grid.cells().len() {
        return Err(IrlError::RewardShape {
            got: policy.len(),
            expected: grid.cells().len(),
        });
    }
    if start.0 >= grid.rows() || start.1 >= grid.cols() || !grid.cell(start.0, start.1).is_open() {
        return Err(IrlError::Start(format!(
            "the start row {}, col {} is not an open cell of the grid",
            start.0, start.1
        )));
    }
    let model = grid.model();
    let optimal = value_iteration::solve(
        &model,
        SweepMode::Synchronous,
        &Stopping {
            tolerance: 1e-10,
            ..Stopping::default()
        },
    );
    let s = grid.index(start.0, start.1);
    let deterministic = Policy::Deterministic(policy.iter().map(|a| a.map(Action::index)).collect());
    let value = match policy_iteration::evaluate_exact(&model, &deterministic) {
        Ok(u) => Some(u[s]),
        Err(SolveError::TooLarge { .. }) => {
            let run = policy_iteration::evaluate_iterative(
                &model,
                &deterministic,
                vec![0.0; model.num_states()],
                &Stopping {
                    tolerance: 1e-10,
                    ..Stopping::default()
                },
            )
            .map_err(|e| IrlError::Start(e.to_string()))?;
            run.converged().then(|| run.utility[s])
        }
        Err(_) => None,
    };
    Ok(Comparison {
        start,
        value,
        optimal: optimal.utility[s],
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::gridworld::presets;

    #[test]
    fn the_true_reward_plans_the_optimal_policy() {
        // Planning on the layout's own R reproduces value iteration's policy and U*.
        let g = presets::find("aima-4x3").unwrap().layout();
        let r = super::super::true_reward(&g);
        let p = plan(&g, &r, 50).unwrap();
        assert_eq!(p.finite_horizon, None);
        let c = compare(&g, &p.policy, (2, 0)).unwrap();
        assert!((c.value.unwrap() - c.optimal).abs() < 1e-8, "{c:?}");
        assert!((c.optimal - 0.705).abs() < 1e-3, "AIMA Figure 17.3: U(1,1) = 0.705");
        assert!((p.utility[g.index(2, 0)] - c.optimal).abs() < 1e-8);
    }

    #[test]
    fn a_positive_loop_with_gamma_one_falls_back_to_the_horizon() {
        let g = presets::find("aima-4x3").unwrap().layout();
        let r: Vec<f64> = vec![1.0; 12];
        let p = plan(&g, &r, 7).unwrap();
        assert_eq!(p.finite_horizon, Some(7));
        assert_eq!(p.sweeps, 7);
        assert!((0..12).all(|s| p.policy[s].is_some() == g.cells()[s].is_open()));
    }
}
