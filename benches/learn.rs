//! Learning throughput: Q-learning transitions per second on the AIMA 4 × 3
//! grid (ε-greedy with ε = 0.1, α = 0.1), plus SARSA(λ) and Dyna-Q for scale.
//! Each iteration is one chunk of steps, as the UI runs them per frame.
//!
//! Run: `cargo bench --bench learn`

#[cfg(not(target_arch = "wasm32"))]
mod bench {
    use criterion::{black_box, BenchmarkId, Criterion, Throughput};
    use rl_lab::gridworld::presets;
    use rl_lab::learn::{Agent, Config, EpsilonSchedule, Exploration, LearningRate, Method, TraceKind, Traces};

    /// Steps per iteration.
    const CHUNK: usize = 100_000;

    fn agent(method: Method, traces: Option<Traces>) -> Agent {
        let grid = presets::find("aima-4x3").expect("the aima-4x3 preset exists").layout();
        let mut config = Config::new(method);
        config.learning_rate = LearningRate::Constant { alpha: 0.1 };
        config.exploration = Exploration::EpsilonGreedy(EpsilonSchedule::constant(0.1));
        config.traces = traces;
        config.seed = 1;
        Agent::new(&grid, config).expect("a valid config")
    }

    pub fn learn(c: &mut Criterion) {
        let mut group = c.benchmark_group("learn_4x3");
        group.throughput(Throughput::Elements(CHUNK as u64));
        let cases: [(&str, Method, Option<Traces>); 4] = [
            ("q-learning", Method::QLearning, None),
            ("sarsa", Method::Sarsa, None),
            (
                "sarsa-lambda-0.9",
                Method::Sarsa,
                Some(Traces {
                    lambda: 0.9,
                    kind: TraceKind::Replacing,
                }),
            ),
            ("dyna-q-5", Method::DynaQ { planning_steps: 5 }, None),
        ];
        for (name, method, traces) in cases {
            let mut a = agent(method, traces);
            group.bench_with_input(BenchmarkId::from_parameter(name), &name, |b, _| {
                b.iter(|| black_box(a.run_steps(black_box(CHUNK))))
            });
        }
        group.finish();
    }
}

#[cfg(not(target_arch = "wasm32"))]
criterion::criterion_group!(benches, bench::learn);
#[cfg(not(target_arch = "wasm32"))]
criterion::criterion_main!(benches);

#[cfg(target_arch = "wasm32")]
fn main() {}
