//! One synchronous value-iteration sweep on n × n grids, for the three noise
//! models: the grid and starting U of [`rl_lab::workloads`] (a wall every
//! 7th cell, +1 and −1 in the right column, noise 0.2), the same workload
//! `make bench-wasm` times natively and in wasm.
//!
//! Run: `cargo bench --bench sweep`

#[cfg(not(target_arch = "wasm32"))]
mod bench {
    use criterion::{black_box, BenchmarkId, Criterion, Throughput};
    use rl_lab::gridworld::NoiseModel;
    use rl_lab::mdp::Model;
    use rl_lab::workloads::{sweep_grid, sweep_utility};

    pub fn sweeps(c: &mut Criterion) {
        let mut group = c.benchmark_group("value_iteration_sweep");
        for n in [10usize, 30, 100, 200, 500, 1000] {
            group.throughput(Throughput::Elements((n * n) as u64));
            if n >= 500 {
                group.sample_size(20);
            }
            for noise_model in NoiseModel::ALL {
                let m = sweep_grid(n, noise_model).model();
                let u = sweep_utility(n * n);
                let mut next = vec![0.0; n * n];
                let id = BenchmarkId::new(noise_model.name(), format!("{n}x{n}"));
                group.bench_with_input(id, &n, |b, _| {
                    b.iter(|| black_box(m.sweep_into(black_box(&u), &mut next)))
                });
            }
        }
        group.finish();
    }
}

#[cfg(not(target_arch = "wasm32"))]
criterion::criterion_group!(benches, bench::sweeps);
#[cfg(not(target_arch = "wasm32"))]
criterion::criterion_main!(benches);

#[cfg(target_arch = "wasm32")]
fn main() {}
