//! Cart-pole physics steps per second, and the cost of training and
//! evaluating the learners.
//!
//! Run: `cargo bench --bench cartpole` (the throughput lines report steps/s;
//! the target is ≥ 20 million physics steps per second natively).
//!
//! How many episodes and seconds each learner needs to balance is measured by
//! `cargo run --release --example cartpole_learning`.

#[cfg(not(target_arch = "wasm32"))]
mod bench {
    use criterion::{black_box, BenchmarkId, Criterion, Throughput};
    use rand::rngs::SmallRng;
    use rand::SeedableRng;
    use rl_lab::cartpole::{physics, AnyLearner, CartPole, Integrator, Learner, LearnerKind, Params, State};

    const STEPS: u64 = 10_000;

    // The bang-bang controller of `make bench-wasm`'s cart-pole workload.
    use rl_lab::workloads::bang_bang as push;

    pub fn physics_steps(c: &mut Criterion) {
        let mut group = c.benchmark_group("cartpole_physics");
        group.throughput(Throughput::Elements(STEPS));
        for integrator in [Integrator::Euler, Integrator::SemiImplicitEuler] {
            let p = Params {
                integrator,
                ..Params::default()
            };
            group.bench_with_input(BenchmarkId::new("step", integrator.name()), &p, |b, p| {
                b.iter(|| {
                    let p = black_box(p);
                    let mut s = black_box(State::new(0.01, 0.0, 0.02, 0.0));
                    for _ in 0..STEPS {
                        s = physics::step(p, s, push(&s));
                    }
                    black_box(s)
                })
            });
        }
        // The environment: step, termination and truncation tests, resets.
        group.bench_function("env_step_with_resets", |b| {
            let mut env = CartPole::new(Params::default()).unwrap();
            let mut rng = SmallRng::seed_from_u64(1);
            env.reset(&mut rng);
            b.iter(|| {
                for _ in 0..STEPS {
                    let a = push(&env.state());
                    if env.step(a).done() {
                        env.reset(&mut rng);
                    }
                }
                black_box(env.state())
            })
        });
        group.finish();
    }

    pub fn learners(c: &mut Criterion) {
        let mut group = c.benchmark_group("cartpole_learners");
        group.sample_size(20);
        for kind in [
            LearnerKind::Boxes,
            LearnerKind::Reinforce,
            LearnerKind::FiniteDifference,
        ] {
            // 100 training episodes from scratch.
            group.bench_function(BenchmarkId::new("train_100_episodes", kind.name()), |b| {
                b.iter(|| {
                    let mut l = AnyLearner::new(kind, Params::default()).unwrap();
                    black_box(l.train_episodes(100, &mut SmallRng::seed_from_u64(0)))
                })
            });
        }
        // Evaluating a balancing policy: 100 episodes of 500 steps.
        let mut l = AnyLearner::new(LearnerKind::Imitation, Params::default()).unwrap();
        l.train_episodes(5, &mut SmallRng::seed_from_u64(0));
        group.throughput(Throughput::Elements(100 * 500));
        group.bench_function("evaluate_100_balancing_episodes", |b| {
            b.iter(|| black_box(l.evaluate(100, &mut SmallRng::seed_from_u64(1))))
        });
        group.finish();
    }
}

#[cfg(not(target_arch = "wasm32"))]
criterion::criterion_group!(benches, bench::physics_steps, bench::learners);
#[cfg(not(target_arch = "wasm32"))]
criterion::criterion_main!(benches);

#[cfg(target_arch = "wasm32")]
fn main() {}
