//! One synchronous value-iteration sweep on n × n grids (perpendicular noise).
//!
//! Run: `cargo bench --bench sweep`

#[cfg(not(target_arch = "wasm32"))]
mod bench {
    use criterion::{black_box, BenchmarkId, Criterion, Throughput};
    use rl_lab::gridworld::{Cell, Gridworld, Params};
    use rl_lab::mdp::Model;

    /// An n × n grid: open cells, a wall every 7th cell, +1 in the top-right
    /// corner and -1 below it, CS188's default parameters.
    pub fn grid(n: usize) -> Gridworld {
        let cells = (0..n * n)
            .map(|i| {
                let (r, c) = (i / n, i % n);
                if (r, c) == (0, n - 1) {
                    Cell::Terminal(1.0)
                } else if (r, c) == (1, n - 1) {
                    Cell::Terminal(-1.0)
                } else if i % 7 == 3 && r > 1 {
                    Cell::Wall
                } else {
                    Cell::Open
                }
            })
            .collect();
        Gridworld::new(
            format!("{n}x{n}"),
            n,
            n,
            cells,
            Params {
                living_reward: -0.04,
                ..Params::default()
            },
        )
        .unwrap()
    }

    pub fn sweeps(c: &mut Criterion) {
        let mut group = c.benchmark_group("value_iteration_sweep");
        for n in [10usize, 30, 100, 200, 500, 1000] {
            let g = grid(n);
            let m = g.model();
            let u: Vec<f64> = (0..n * n).map(|i| (i % 13) as f64 * 0.01).collect();
            let mut next = vec![0.0; n * n];
            group.throughput(Throughput::Elements((n * n) as u64));
            if n >= 500 {
                group.sample_size(20);
            }
            group.bench_with_input(BenchmarkId::from_parameter(format!("{n}x{n}")), &n, |b, _| {
                b.iter(|| black_box(m.sweep_into(black_box(&u), &mut next)))
            });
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
