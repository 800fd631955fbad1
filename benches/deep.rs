//! The network's forward and backward throughput and DQN's environment
//! steps per second, natively.
//!
//! Run: `cargo bench --bench deep` (throughput lines report samples/s for
//! the network and environment steps/s for DQN, learning included: one
//! minibatch of 64 per cart-pole step).
//!
//! How many steps and seconds DQN needs to balance the cart-pole is
//! measured by `cargo run --release --example deep_learning`.

#[cfg(not(target_arch = "wasm32"))]
mod bench {
    use criterion::{black_box, BenchmarkId, Criterion, Throughput};
    use rl_lab::cartpole::Params;
    use rl_lab::deep::{CartPoleTask, Catch, Dqn, DqnConfig};
    use rl_lab::nn::{Activation, Gradients, Network};
    use rl_lab::rng::LabRng;

    const SAMPLES: u64 = 1000;

    pub fn network(c: &mut Criterion) {
        let mut group = c.benchmark_group("nn");
        group.throughput(Throughput::Elements(SAMPLES));
        for sizes in [
            vec![4, 128, 2],
            vec![4, 64, 64, 2],
            vec![50, 64, 3],
            vec![4, 256, 256, 2],
        ] {
            let name = sizes.iter().map(|s| s.to_string()).collect::<Vec<_>>().join("-");
            let net = Network::new(&sizes, Activation::Relu, Activation::Identity, &mut LabRng::new(1)).unwrap();
            let inputs: Vec<Vec<f64>> = (0..SAMPLES)
                .map(|k| {
                    (0..sizes[0])
                        .map(|i| ((k as f64 + 1.0) * (i as f64 + 0.5)).sin() * 0.5)
                        .collect()
                })
                .collect();
            group.bench_function(BenchmarkId::new("forward", &name), |b| {
                let mut trace = net.trace();
                b.iter(|| {
                    let mut s = 0.0;
                    for x in &inputs {
                        s += net.forward(black_box(x), &mut trace)[0];
                    }
                    black_box(s)
                })
            });
            group.bench_function(BenchmarkId::new("forward_backward", &name), |b| {
                let mut trace = net.trace();
                let mut grads = Gradients::zeros(&net);
                let g_out = vec![0.1; net.outputs()];
                b.iter(|| {
                    for x in &inputs {
                        net.forward(black_box(x), &mut trace);
                        net.backward(&mut trace, &g_out, &mut grads);
                    }
                    black_box(grads.biases[0][0])
                })
            });
        }
        group.finish();
    }

    pub fn dqn(c: &mut Criterion) {
        let mut group = c.benchmark_group("dqn");
        group.sample_size(10);
        const STEPS: u64 = 1000;
        group.throughput(Throughput::Elements(STEPS));
        // Past learning_starts, so every step trains on a minibatch.
        let mut cartpole = Dqn::new(CartPoleTask::new(Params::default()).unwrap(), DqnConfig::cartpole()).unwrap();
        cartpole.train_steps(2000);
        group.bench_function("cartpole_env_steps", |b| {
            b.iter(|| black_box(cartpole.train_steps(STEPS as usize)))
        });
        let mut catch = Dqn::new(Catch::new(), DqnConfig::catch()).unwrap();
        catch.train_steps(1000);
        group.bench_function("catch_env_steps", |b| {
            b.iter(|| black_box(catch.train_steps(STEPS as usize)))
        });
        group.finish();
    }
}

#[cfg(not(target_arch = "wasm32"))]
criterion::criterion_group!(benches, bench::network, bench::dqn);
#[cfg(not(target_arch = "wasm32"))]
criterion::criterion_main!(benches);

#[cfg(target_arch = "wasm32")]
fn main() {}
