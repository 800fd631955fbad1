//! The native sweep with the CPU's wider vectors (AVX2 on x86-64, chosen at
//! run time) computes the same bits as the sweep compiled for the build's
//! baseline CPU (SSE2, the vector width of wasm's simd128), for all three
//! noise models and both reward conventions, on the benchmark grids and on
//! random layouts. (Its own test binary: the switch is process-wide.)

mod common;

use common::random_grid::{random_cells, random_params};
use rl_lab::gridworld::{set_wide_native, Gridworld, NoiseModel, RewardConvention};
use rl_lab::mdp::Model;
use rl_lab::rng::{below, unit, LabRng};
use rl_lab::workloads::{sweep_grid, sweep_utility};

fn both_ways(g: &Gridworld, u: &[f64], what: &str) -> Vec<f64> {
    let m = g.model();
    let mut wide = vec![f64::NAN; u.len()];
    let mut baseline = vec![f64::NAN; u.len()];
    set_wide_native(true);
    let r_wide = m.sweep_into(u, &mut wide);
    set_wide_native(false);
    let r_baseline = m.sweep_into(u, &mut baseline);
    set_wide_native(true);
    assert_eq!(r_wide.to_bits(), r_baseline.to_bits(), "{what}: residual");
    for s in 0..u.len() {
        assert_eq!(wide[s].to_bits(), baseline[s].to_bits(), "{what}: state {s}");
        assert_eq!(
            wide[s].to_bits(),
            m.backup(s, u).to_bits(),
            "{what}: state {s} vs backup"
        );
    }
    wide
}

#[test]
fn the_wide_native_sweep_computes_the_baseline_bits() {
    for noise_model in NoiseModel::ALL {
        for n in [7, 33, 100] {
            let g = sweep_grid(n, noise_model);
            both_ways(&g, &sweep_utility(n * n), &format!("{noise_model:?} {n}x{n}"));
        }
    }
    let mut rng = LabRng::new(7);
    for noise_model in NoiseModel::ALL {
        for convention in RewardConvention::ALL {
            let mut checked = 0;
            while checked < 40 {
                let (rows, cols) = (1 + below(&mut rng, 40), 1 + below(&mut rng, 40));
                let cells = random_cells(&mut rng, rows, cols);
                let p = random_params(&mut rng, noise_model, convention);
                let Ok(g) = Gridworld::new("random", rows, cols, cells, p) else {
                    continue;
                };
                let what = format!("{noise_model:?} {convention:?} {rows}x{cols} case {checked}");
                let mut u: Vec<f64> = (0..rows * cols).map(|_| unit(&mut rng) * 20.0 - 10.0).collect();
                for _ in 0..3 {
                    u = both_ways(&g, &u, &what);
                }
                checked += 1;
            }
        }
    }
}
