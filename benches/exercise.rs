//! Building an exercise (the expected answer, every mistake's number, the
//! worked update) and checking an answer, as a UI does once per question and
//! once per keystroke; building a sheet; checking a puzzle answer.
//!
//! Run: `cargo bench --bench exercise`

#[cfg(not(target_arch = "wasm32"))]
mod bench {
    use criterion::{black_box, BenchmarkId, Criterion};
    use rl_lab::exercise::puzzle;
    use rl_lab::exercise::puzzle::{PuzzleAnswer, PuzzleParams};
    use rl_lab::exercise::sheet::{Sheet, SheetOptions};
    use rl_lab::exercise::{Answer, Exercise, PolicySpec, Question, Solver, Stage};
    use rl_lab::gridworld::{presets, Cell, Gridworld, Params};

    /// An n × n grid: open cells, a wall every 7th cell, +1 in the top-right
    /// corner and -1 below it, CS188's default parameters (as `benches/sweep.rs`).
    fn grid(n: usize) -> Gridworld {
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

    pub fn exercises(c: &mut Criterion) {
        let mut group = c.benchmark_group("exercise_new");
        group.sample_size(10);
        let cases: [(&str, Gridworld, Question); 5] = [
            (
                "aima_U3",
                presets::find("aima-4x3").unwrap().layout(),
                Question::utility(2, 0, 3),
            ),
            (
                "aima_Ustar",
                presets::find("aima-4x3").unwrap().layout(),
                Question::optimal_utility(2, 0),
            ),
            ("30x30_U10", grid(30), Question::utility(15, 0, 10)),
            ("30x30_Ustar", grid(30), Question::optimal_utility(15, 0)),
            (
                "30x30_random_exact",
                grid(30),
                Question {
                    solver: Solver::Evaluation(PolicySpec::Random),
                    stage: Stage::FixedPoint,
                    ..Question::utility(15, 0, 1)
                },
            ),
        ];
        for (name, g, q) in cases {
            group.bench_with_input(BenchmarkId::from_parameter(name), &name, |b, _| {
                b.iter(|| black_box(Exercise::new(g.clone(), q.clone()).unwrap()))
            });
        }
        group.finish();
        let e = Exercise::new(grid(30), Question::utility(15, 0, 10)).unwrap();
        c.bench_function("exercise_check_30x30", |b| {
            b.iter(|| black_box(e.check(&Answer::Number(black_box(0.123))).unwrap()))
        });
        let aima = presets::find("aima-4x3").unwrap().layout();
        c.bench_function("sheet_aima_markdown", |b| {
            b.iter(|| {
                black_box(
                    Sheet::new(aima.clone(), SheetOptions::default())
                        .unwrap()
                        .to_markdown(true),
                )
            })
        });
        let p = puzzle::find("cs188-discount", "distant-safe").unwrap();
        let answer = PuzzleAnswer::Params(PuzzleParams {
            discount: 0.9,
            noise: 0.2,
            living_reward: 0.0,
        });
        c.bench_function("puzzle_check_discount_grid", |b| {
            b.iter(|| black_box(p.check(&answer).unwrap()))
        });
    }
}

#[cfg(not(target_arch = "wasm32"))]
criterion::criterion_group!(benches, bench::exercises);
#[cfg(not(target_arch = "wasm32"))]
criterion::criterion_main!(benches);

#[cfg(target_arch = "wasm32")]
fn main() {}
