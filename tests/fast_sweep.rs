//! The fast sweep of `GridModel` (row-wise, NaN-padded, one kernel per
//! noise model) against the references: the generic sparse `Mdp` compiled
//! from the same grid (`Gridworld::to_mdp`), and `GridModel`'s own per-state
//! `backup` and `q_all`, for all three noise models and both reward
//! conventions, on random layouts and on the edge cases (one row, one
//! column, walls everywhere but one cell, γ = 1, noise 0 and 1).

mod common;

use common::random_grid::{random_cells, random_params};
use rl_lab::gridworld::{Cell, Gridworld, NoiseModel, Params, RewardConvention};
use rl_lab::mdp::Model;
use rl_lab::rng::{below, unit, LabRng};
use rl_lab::solve::{value_iteration, Convergence, Stopping, SweepMode};

/// |a − b| within a few ulps of the magnitudes involved.
fn close(a: f64, b: f64) -> bool {
    (a - b).abs() <= 1e-12 * (1.0 + a.abs().max(b.abs()))
}

/// Checks one sweep from `u` every way: the generic MDP's sweep (values and
/// residual), and per state `backup` and max_a `q_all` (bit for bit).
fn check_sweep(g: &Gridworld, u: &[f64], what: &str) -> Vec<f64> {
    let m = g.model();
    let mdp = g.to_mdp().unwrap_or_else(|e| panic!("{what}: {e}"));
    let mut fast = vec![f64::NAN; u.len()];
    let mut generic = vec![f64::NAN; u.len()];
    let r_fast = m.sweep_into(u, &mut fast);
    let r_generic = mdp.sweep_into(u, &mut generic);
    assert!(close(r_fast, r_generic), "{what}: residual {r_fast} vs {r_generic}");
    for s in 0..u.len() {
        assert!(!fast[s].is_nan(), "{what}: NaN at state {s}");
        assert!(
            close(fast[s], generic[s]),
            "{what}: state {s}: {} vs {}",
            fast[s],
            generic[s]
        );
        assert_eq!(
            fast[s].to_bits(),
            m.backup(s, u).to_bits(),
            "{what}: state {s} vs backup"
        );
        if m.is_open(s) {
            let q = m.q_all(s, u);
            let best = q.into_iter().fold(f64::NEG_INFINITY, f64::max);
            assert_eq!(fast[s], best, "{what}: state {s} vs max q_all {q:?}");
        }
    }
    fast
}

#[test]
fn fast_sweep_equals_the_generic_mdp_for_every_model_and_convention() {
    let mut rng = LabRng::new(2024);
    for noise_model in NoiseModel::ALL {
        for convention in RewardConvention::ALL {
            let mut checked = 0;
            while checked < 60 {
                let (rows, cols) = (1 + below(&mut rng, 12), 1 + below(&mut rng, 12));
                let cells = random_cells(&mut rng, rows, cols);
                let p = random_params(&mut rng, noise_model, convention);
                let Ok(g) = Gridworld::new("random", rows, cols, cells, p) else {
                    continue; // no open cell, or too much adjacent noise
                };
                let what = format!("{noise_model:?} {convention:?} {rows}x{cols} {p:?} case {checked}");
                // A few sweeps from a random U, each checked.
                let mut u: Vec<f64> = (0..rows * cols).map(|_| unit(&mut rng) * 20.0 - 10.0).collect();
                for _ in 0..3 {
                    u = check_sweep(&g, &u, &what);
                }
                checked += 1;
            }
        }
    }
}

#[test]
fn walls_everywhere_but_one_cell_at_gamma_one_stay_finite() {
    // Every move of the one open cell is blocked: U(s) = R(s) + γ U(s).
    for noise_model in NoiseModel::ALL {
        for convention in RewardConvention::ALL {
            for (rows, cols, open_at) in [(1, 1, 0), (3, 3, 4), (1, 5, 0), (4, 1, 3), (5, 7, 34)] {
                let mut cells = vec![Cell::Wall; rows * cols];
                cells[open_at] = Cell::Open;
                for living_reward in [0.0, -0.5] {
                    let p = Params {
                        discount: 1.0,
                        noise: if noise_model == NoiseModel::Adjacent { 0.25 } else { 0.3 },
                        noise_model,
                        living_reward,
                        convention,
                    };
                    let g = Gridworld::new("lonely", rows, cols, cells.clone(), p).unwrap();
                    let what = format!("{noise_model:?} {convention:?} {rows}x{cols} R = {living_reward}");
                    let mut u = vec![0.0; rows * cols];
                    for k in 1..=5 {
                        u = check_sweep(&g, &u, &what);
                        // The state convention pays R(s) each sweep; the
                        // transition one pays r(s') = R on re-entering s.
                        assert!(close(u[open_at], living_reward * k as f64), "{what}: {}", u[open_at]);
                    }
                    let m = g.model();
                    let run = value_iteration::solve(
                        &m,
                        SweepMode::Synchronous,
                        &Stopping {
                            tolerance: 1e-9,
                            max_sweeps: 2_000,
                        },
                    );
                    assert!(run.utility.iter().all(|x| !x.is_nan()), "{what}");
                    let want = if living_reward == 0.0 {
                        Convergence::Converged
                    } else {
                        Convergence::SweepCap { cap: 2_000 }
                    };
                    assert_eq!(run.convergence, want, "{what}");
                }
            }
        }
    }
}

#[test]
fn one_row_and_one_column_grids_and_edge_noise() {
    let mut rng = LabRng::new(5);
    for noise_model in NoiseModel::ALL {
        for convention in RewardConvention::ALL {
            for (rows, cols) in [(1, 9), (9, 1), (2, 2), (1, 2)] {
                let mut cells = vec![Cell::Open; rows * cols];
                cells[rows * cols - 1] = Cell::Terminal(1.0);
                let noises: &[f64] = if noise_model == NoiseModel::Adjacent {
                    &[0.0, 0.25, 0.5]
                } else {
                    &[0.0, 1.0]
                };
                for &noise in noises {
                    let p = Params {
                        discount: 1.0,
                        noise,
                        noise_model,
                        living_reward: -0.04,
                        convention,
                    };
                    let Ok(g) = Gridworld::new("edge", rows, cols, cells.clone(), p) else {
                        continue; // adjacent noise 0.5 is too much where a cell has 3 neighbours
                    };
                    let what = format!("{noise_model:?} {convention:?} {rows}x{cols} noise {noise}");
                    let mut u: Vec<f64> = (0..rows * cols).map(|_| unit(&mut rng)).collect();
                    for _ in 0..4 {
                        u = check_sweep(&g, &u, &what);
                    }
                }
            }
        }
    }
}

#[test]
fn the_benchmark_grid_sweeps_like_the_generic_mdp() {
    // The grid of `make bench-wasm` and benches/sweep.rs, small enough to
    // compare against the sparse MDP.
    for noise_model in NoiseModel::ALL {
        let g = rl_lab::workloads::sweep_grid(40, noise_model);
        let u = rl_lab::workloads::sweep_utility(40 * 40);
        check_sweep(&g, &u, &format!("benchmark grid {noise_model:?}"));
    }
}

#[test]
fn the_wasm_benchmark_self_check_passes_natively() {
    // `make bench-wasm` runs the same check in every wasm build.
    assert_eq!(rl_lab::workloads::sweep_self_check(), 0);
}
