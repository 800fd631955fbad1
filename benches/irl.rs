//! Inverse RL speed: one MaxEnt iteration (a backward soft value iteration
//! over the horizon, a forward visitation pass, and the line search's extra
//! backward passes if any) on a 30 × 30 grid, and MaxEnt and the projection
//! method run to convergence on a 10 × 10 grid. The demonstrations are the
//! optimal policy's, under the layout's noise, from ten start cells, two
//! each (seed 0); the horizon is the default, twice the longest one.
//!
//! Run: `cargo bench --bench irl`

#[cfg(not(target_arch = "wasm32"))]
mod bench {
    use criterion::{black_box, BatchSize, BenchmarkId, Criterion};
    use rl_lab::demos::{generate, Demonstrations, Generation};
    use rl_lab::gridworld::{Cell, Gridworld, Params};
    use rl_lab::irl::{IrlConfig, IrlMethod, IrlRun};

    /// The sweep benchmark's n × n grid: open cells, a wall every 7th cell,
    /// +1 in the top-right corner and -1 below it, CS188's defaults with a
    /// living reward of -0.04.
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

    /// Two demonstrations from each of ten open cells along the left and
    /// bottom edges.
    pub fn demonstrations(g: &Gridworld) -> Demonstrations {
        let n = g.rows();
        let starts: Vec<(usize, usize)> = (0..n)
            .map(|k| (n - 1, k))
            .chain((0..n).map(|k| (k, 0)))
            .filter(|&(r, c)| g.cell(r, c).is_open())
            .step_by(2)
            .take(10)
            .collect();
        let mut config = Generation::optimal(starts);
        config.episodes_per_start = 2;
        config.step_cap = 10 * n;
        generate(g, &config).unwrap()
    }

    fn run(g: &Gridworld, d: &Demonstrations, method: IrlMethod) -> IrlRun {
        IrlRun::new(g, d, &IrlConfig::new(method)).unwrap()
    }

    pub fn iteration(c: &mut Criterion) {
        let mut group = c.benchmark_group("maxent_iteration");
        let g = grid(30);
        let d = demonstrations(&g);
        let fresh = run(&g, &d, IrlMethod::MaxEnt);
        let mut midway = fresh.clone();
        midway.run(20);
        eprintln!(
            "30x30: {} demonstrations, longest {} steps, horizon H = {}",
            d.len(),
            d.longest(),
            fresh.horizon()
        );
        for (name, start) in [("30x30 first", fresh), ("30x30 after 20", midway)] {
            group.bench_with_input(BenchmarkId::from_parameter(name), &name, |b, _| {
                b.iter_batched(|| start.clone(), |mut r| black_box(r.step()), BatchSize::LargeInput)
            });
        }
        group.finish();
    }

    pub fn convergence(c: &mut Criterion) {
        let mut group = c.benchmark_group("irl_to_convergence");
        let g = grid(10);
        let d = demonstrations(&g);
        for method in [IrlMethod::MaxEnt, IrlMethod::Projection] {
            let start = run(&g, &d, method);
            let mut done = start.clone();
            let progress = done.run_to_convergence();
            eprintln!(
                "10x10 {}: {} demonstrations, H = {}, {:?} after {} iterations",
                method.name(),
                d.len(),
                start.horizon(),
                progress,
                done.iterations()
            );
            group.bench_with_input(
                BenchmarkId::from_parameter(format!("10x10 {}", method.name())),
                &method,
                |b, _| {
                    b.iter_batched(
                        || start.clone(),
                        |mut r| black_box(r.run_to_convergence()),
                        BatchSize::LargeInput,
                    )
                },
            );
        }
        group.finish();
    }
}

#[cfg(not(target_arch = "wasm32"))]
criterion::criterion_group!(benches, bench::iteration, bench::convergence);
#[cfg(not(target_arch = "wasm32"))]
criterion::criterion_main!(benches);

#[cfg(target_arch = "wasm32")]
fn main() {}
