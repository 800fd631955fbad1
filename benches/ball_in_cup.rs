//! Ball-in-a-cup: the cost of one rollout (2 s of simulated time at
//! τ_s = 1 ms, 2000 steps, recorded or not) and of PoWER and
//! finite-difference steps.
//!
//! Run: `cargo bench --bench ball_in_cup`. The target is one rollout in well
//! under a millisecond natively. How many rollouts each learner needs is
//! measured by `cargo run --release --example ball_in_cup_learning`.

#[cfg(not(target_arch = "wasm32"))]
mod bench {
    use criterion::{black_box, Criterion};
    use rl_lab::ball_in_cup::{BallInCup, PolicySearch, SearchConfig, SearchMethod};

    pub fn rollouts(c: &mut Criterion) {
        let task = BallInCup::standard();
        let theta = task.initial_theta();
        // The flat θ = 0 never brings the ball over the rim: the full 2 s.
        let flat = vec![0.0; theta.len()];
        let mut group = c.benchmark_group("ball_in_cup_rollout");
        group.bench_function("evaluate_full_2s", |b| {
            b.iter(|| black_box(task.score(black_box(&flat))))
        });
        group.bench_function("evaluate_demonstration_to_t_c", |b| {
            b.iter(|| black_box(task.score(black_box(&theta))))
        });
        group.bench_function("simulate_recorded_2s", |b| {
            b.iter(|| black_box(task.simulate(black_box(&theta), 1).unwrap()))
        });
        group.bench_function("build_task", |b| b.iter(|| black_box(BallInCup::standard())));
        group.finish();
    }

    pub fn updates(c: &mut Criterion) {
        let task = BallInCup::standard();
        let mut group = c.benchmark_group("ball_in_cup_update");
        // One PoWER update = one rollout plus the reweighting of the σ best.
        group.bench_function("power_update", |b| {
            let mut run = PolicySearch::new(task.clone(), SearchMethod::Power, SearchConfig::default(), 1).unwrap();
            b.iter(|| black_box(run.step_update(1)))
        });
        // One finite-difference update = 1 + p = 21 rollouts and a 20 × 20 solve.
        group.bench_function("finite_difference_update", |b| {
            let mut run =
                PolicySearch::new(task.clone(), SearchMethod::FiniteDifference, SearchConfig::default(), 1).unwrap();
            b.iter(|| black_box(run.step_update(1000)))
        });
        // A whole 200-rollout PoWER run from the demonstration.
        group.sample_size(10);
        group.bench_function("power_run_200_rollouts", |b| {
            b.iter(|| {
                let mut run = PolicySearch::new(task.clone(), SearchMethod::Power, SearchConfig::default(), 1).unwrap();
                run.train(200);
                black_box(run.first_catch())
            })
        });
        group.finish();
    }
}

#[cfg(not(target_arch = "wasm32"))]
criterion::criterion_group!(benches, bench::rollouts, bench::updates);
#[cfg(not(target_arch = "wasm32"))]
criterion::criterion_main!(benches);

#[cfg(target_arch = "wasm32")]
fn main() {}
