//! The network against central finite differences, Adam against a step
//! worked by hand, and two small learning problems (XOR, a sine).

use super::*;
use crate::math;
use crate::rng::{unit, LabRng};

/// A scalar loss of the network's output and its gradient ∂L/∂a_L.
type LossFn = dyn Fn(&[f64]) -> (f64, Vec<f64>);

fn loss_of(net: &Network, x: &[f64], loss: &LossFn) -> f64 {
    loss(&net.output(x).unwrap()).0
}

/// Every parameter's backpropagated ∂L/∂θ against (L(θ + h) − L(θ − h))/2h;
/// returns the largest relative error |g − ĝ| / max(|g|, |ĝ|, 10⁻³).
fn gradient_check(net: &Network, x: &[f64], loss: &LossFn) -> f64 {
    let mut trace = net.trace();
    let out = net.forward(x, &mut trace).to_vec();
    let (_, g_out) = loss(&out);
    let mut grads = Gradients::zeros(net);
    net.backward(&mut trace, &g_out, &mut grads);
    let h = 1e-5;
    let mut worst: f64 = 0.0;
    let mut check = |analytic: f64, numeric: f64| {
        let scale = analytic.abs().max(numeric.abs()).max(1e-3);
        worst = worst.max((analytic - numeric).abs() / scale);
    };
    for l in 0..net.layers.len() {
        for k in 0..net.layers[l].weights.len() {
            let mut plus = net.clone();
            plus.layers[l].weights[k] += h;
            let mut minus = net.clone();
            minus.layers[l].weights[k] -= h;
            check(
                grads.weights[l][k],
                (loss_of(&plus, x, loss) - loss_of(&minus, x, loss)) / (2.0 * h),
            );
        }
        for k in 0..net.layers[l].biases.len() {
            let mut plus = net.clone();
            plus.layers[l].biases[k] += h;
            let mut minus = net.clone();
            minus.layers[l].biases[k] -= h;
            check(
                grads.biases[l][k],
                (loss_of(&plus, x, loss) - loss_of(&minus, x, loss)) / (2.0 * h),
            );
        }
    }
    // ∂L/∂x too.
    let gx = net.input_gradient(&trace);
    for (i, g) in gx.iter().enumerate() {
        let (mut xp, mut xm) = (x.to_vec(), x.to_vec());
        xp[i] += h;
        xm[i] -= h;
        check(*g, (loss_of(net, &xp, loss) - loss_of(net, &xm, loss)) / (2.0 * h));
    }
    worst
}

fn random_input(rng: &mut LabRng, n: usize) -> Vec<f64> {
    (0..n).map(|_| 2.0 * unit(rng) - 1.0).collect()
}

/// A regression loss Σ_k ℓ(a_k, y_k).
fn regression(loss: Loss, target: Vec<f64>) -> Box<LossFn> {
    Box::new(move |out: &[f64]| {
        let value = out.iter().zip(&target).map(|(a, y)| loss.value(*a, *y)).sum();
        let grad = out.iter().zip(&target).map(|(a, y)| loss.gradient(*a, *y)).collect();
        (value, grad)
    })
}

/// REINFORCE's per-step loss −A log softmax(a_L)_a.
fn policy_loss(action: usize, advantage: f64) -> Box<LossFn> {
    Box::new(move |out: &[f64]| {
        let value = -advantage * log_softmax(out)[action];
        let grad = log_softmax_gradient(&softmax(out), action)
            .iter()
            .map(|g| -advantage * g)
            .collect();
        (value, grad)
    })
}

#[test]
fn gradients_match_finite_differences_for_every_activation_and_loss() {
    let mut rng = LabRng::new(11);
    for hidden in Activation::ALL {
        for output in Activation::ALL {
            for trial in 0..3 {
                let net = Network::new(&[3, 6, 5, 2], hidden, output, &mut rng).unwrap();
                let x = random_input(&mut rng, 3);
                let out = net.output(&x).unwrap();
                // Targets near the output (Huber's quadratic part) and far
                // from it (its linear part).
                let near: Vec<f64> = out.iter().map(|a| a + 0.3).collect();
                let far: Vec<f64> = out.iter().map(|a| a - 5.0).collect();
                let cases: Vec<(&str, Box<LossFn>)> = vec![
                    ("squared", regression(Loss::SquaredError, far.clone())),
                    ("huber-quadratic", regression(Loss::Huber { delta: 1.0 }, near)),
                    ("huber-linear", regression(Loss::Huber { delta: 1.0 }, far)),
                    ("policy", policy_loss(trial % 2, 1.7)),
                ];
                for (name, loss) in cases {
                    let err = gradient_check(&net, &x, &*loss);
                    assert!(
                        err < 1e-6,
                        "{} hidden, {} output, {name} loss: relative error {err:e}",
                        hidden.name(),
                        output.name()
                    );
                }
            }
        }
    }
}

#[test]
fn batch_gradients_are_the_sum_of_the_samples() {
    let mut rng = LabRng::new(3);
    let net = Network::new(&[2, 4, 1], Activation::Tanh, Activation::Identity, &mut rng).unwrap();
    let xs = [[0.1, -0.4], [0.7, 0.2]];
    let mut both = Gradients::zeros(&net);
    let mut trace = net.trace();
    let mut separate = Vec::new();
    for x in &xs {
        let out = net.forward(x, &mut trace).to_vec();
        let g = [Loss::SquaredError.gradient(out[0], 1.0)];
        net.backward(&mut trace, &g, &mut both);
        let mut one = Gradients::zeros(&net);
        let out = net.forward(x, &mut trace).to_vec();
        net.backward(&mut trace, &[Loss::SquaredError.gradient(out[0], 1.0)], &mut one);
        separate.push(one);
    }
    for l in 0..2 {
        for k in 0..both.weights[l].len() {
            let sum = separate[0].weights[l][k] + separate[1].weights[l][k];
            assert!((both.weights[l][k] - sum).abs() < 1e-15);
        }
    }
    // Clipping by the global norm.
    let n = both.norm();
    assert!(n > 0.0);
    let before = both.clip_norm(n / 2.0);
    assert_eq!(before, n);
    assert!((both.norm() - n / 2.0).abs() < 1e-12);
}

#[test]
fn adam_takes_the_hand_computed_steps() {
    // One weight w (1 → 1 identity layer, no input: x = 1 so ∂L/∂w = g).
    let mut net = Network {
        layers: vec![Dense {
            inputs: 1,
            outputs: 1,
            activation: Activation::Identity,
            weights: vec![0.5],
            biases: vec![0.0],
        }],
    };
    let mut adam = Optimizer::new(OptimizerConfig::adam(0.1), &net).unwrap();
    let grad = |g: f64| Gradients {
        weights: vec![vec![g]],
        biases: vec![vec![0.0]],
    };
    // Step 1, g = 2: m = 0.1·2 = 0.2, v = 0.001·4 = 0.004,
    // m̂ = 0.2/0.1 = 2, v̂ = 0.004/0.001 = 4, w ← 0.5 − 0.1·2/(2 + 1e-8).
    adam.step(&mut net, &grad(2.0));
    let w1 = 0.5 - 0.1 * 2.0 / (2.0 + 1e-8);
    assert!(
        (net.layers[0].weights[0] - w1).abs() < 1e-15,
        "{}",
        net.layers[0].weights[0]
    );
    // Step 2, g = −1: m = 0.9·0.2 − 0.1 = 0.08, v = 0.999·0.004 + 0.001 = 0.004996,
    // m̂ = 0.08/0.19 = 0.4210526315…, v̂ = 0.004996/0.001999 = 2.4992496248…,
    // √v̂ = 1.5809015228…, step = 0.1 · 0.4210526315/(1.5809015228 + 1e-8)
    // = 0.0266337037…
    adam.step(&mut net, &grad(-1.0));
    let w2 = w1 - 0.026_633_703_8;
    assert!(
        (net.layers[0].weights[0] - w2).abs() < 1e-10,
        "{}",
        net.layers[0].weights[0]
    );
    assert_eq!(adam.steps(), 2);
    // SGD: w ← w − α g.
    let mut sgd = Optimizer::new(OptimizerConfig::Sgd { learning_rate: 0.5 }, &net).unwrap();
    let before = net.layers[0].weights[0];
    sgd.step(&mut net, &grad(0.2));
    assert_eq!(net.layers[0].weights[0], before - 0.5 * 0.2);
    // Bad settings are errors.
    assert!(Optimizer::new(OptimizerConfig::adam(0.0), &net).is_err());
    assert!(Optimizer::new(OptimizerConfig::adam(f64::NAN), &net).is_err());
}

/// Full-batch training of `net` on (x, y) pairs with Adam and the mean
/// squared error; returns the final mean loss.
fn fit(net: &mut Network, data: &[(Vec<f64>, Vec<f64>)], learning_rate: f64, epochs: usize) -> f64 {
    let mut adam = Optimizer::new(OptimizerConfig::adam(learning_rate), net).unwrap();
    let mut trace = net.trace();
    let mut grads = Gradients::zeros(net);
    let n = data.len() as f64;
    let mut mean = f64::INFINITY;
    for _ in 0..epochs {
        grads.clear();
        let mut total = 0.0;
        for (x, y) in data {
            let out = net.forward(x, &mut trace).to_vec();
            total += Loss::SquaredError.mean(&out, y);
            let g: Vec<f64> = out
                .iter()
                .zip(y)
                .map(|(a, t)| Loss::SquaredError.gradient(*a, *t) / (n * y.len() as f64))
                .collect();
            net.backward(&mut trace, &g, &mut grads);
        }
        mean = total / n;
        adam.step(net, &grads);
    }
    mean
}

#[test]
fn learns_xor() {
    let data: Vec<(Vec<f64>, Vec<f64>)> = [(0.0, 0.0, 0.0), (0.0, 1.0, 1.0), (1.0, 0.0, 1.0), (1.0, 1.0, 0.0)]
        .iter()
        .map(|&(a, b, y)| (vec![a, b], vec![y]))
        .collect();
    for seed in 0..5 {
        let mut net = Network::new(
            &[2, 8, 1],
            Activation::Tanh,
            Activation::Identity,
            &mut LabRng::new(seed),
        )
        .unwrap();
        let loss = fit(&mut net, &data, 0.05, 4000);
        assert!(loss < 1e-3, "seed {seed}: loss {loss}");
        for (x, y) in &data {
            let out = net.output(x).unwrap()[0];
            assert!((out - y[0]).abs() < 0.1, "seed {seed}: {x:?} → {out}");
        }
    }
}

#[test]
fn fits_a_sine() {
    let data: Vec<(Vec<f64>, Vec<f64>)> = (0..64)
        .map(|k| {
            let x = -std::f64::consts::PI + 2.0 * std::f64::consts::PI * k as f64 / 63.0;
            (vec![x], vec![math::sin(x)])
        })
        .collect();
    let mut net = Network::new(
        &[1, 32, 32, 1],
        Activation::Tanh,
        Activation::Identity,
        &mut LabRng::new(1),
    )
    .unwrap();
    let loss = fit(&mut net, &data, 0.01, 3000);
    assert!(loss < 1e-3, "mean squared error {loss}");
    // Between the training points too.
    for k in 0..50 {
        let x = -3.0 + 6.0 * (k as f64 + 0.5) / 50.0;
        let out = net.output(&[x]).unwrap()[0];
        assert!((out - math::sin(x)).abs() < 0.1, "sin({x}) ≈ {out}");
    }
}

#[test]
fn initialisation_follows_xavier_and_he() {
    let mut rng = LabRng::new(5);
    let net = Network::new(&[100, 50, 10], Activation::Relu, Activation::Tanh, &mut rng).unwrap();
    let he = (6.0 / 100.0f64).sqrt();
    let xavier = (6.0 / 60.0f64).sqrt();
    let w0 = &net.layers[0].weights;
    let w1 = &net.layers[1].weights;
    assert!(w0.iter().all(|w| w.abs() <= he) && w1.iter().all(|w| w.abs() <= xavier));
    // Uniform on ±limit has variance limit²/3.
    let var = |w: &[f64]| w.iter().map(|v| v * v).sum::<f64>() / w.len() as f64;
    assert!((var(w0) / (he * he / 3.0) - 1.0).abs() < 0.1, "{}", var(w0));
    assert!((var(w1) / (xavier * xavier / 3.0) - 1.0).abs() < 0.15, "{}", var(w1));
    assert!(net.layers.iter().all(|l| l.biases.iter().all(|b| *b == 0.0)));
    // The same seed draws the same network.
    assert_eq!(
        net,
        Network::new(&[100, 50, 10], Activation::Relu, Activation::Tanh, &mut LabRng::new(5)).unwrap()
    );
    assert_eq!(net.parameter_count(), 100 * 50 + 50 + 50 * 10 + 10);
    assert_eq!(net.sizes(), vec![100, 50, 10]);
}

#[test]
fn softmax_is_a_distribution_and_never_overflows() {
    let p = softmax(&[1000.0, 1000.0, -1000.0]);
    assert_eq!(p, vec![0.5, 0.5, 0.0]);
    let p = softmax(&[1.0, 2.0, 3.0]);
    assert!((p.iter().sum::<f64>() - 1.0).abs() < 1e-15);
    let lp = log_softmax(&[1.0, 2.0, 3.0]);
    for (a, b) in p.iter().zip(&lp) {
        assert!((math::ln(*a) - b).abs() < 1e-15);
    }
    // ∂ log π_a/∂z sums to 0.
    assert!(log_softmax_gradient(&p, 1).iter().sum::<f64>().abs() < 1e-15);
}

#[test]
fn json_round_trip_and_malformed_files() {
    let net = Network::new(&[4, 8, 2], Activation::Relu, Activation::Identity, &mut LabRng::new(2)).unwrap();
    let text = net.to_json();
    assert!(text.starts_with("{\"format\":\"rl-lab-network\",\"version\":1,"));
    assert_eq!(Network::from_json(&text).unwrap(), net);
    // The outputs are the same bits after the round trip.
    let back = Network::from_json(&text).unwrap();
    assert_eq!(back.output(&[0.1, 0.2, -0.3, 0.4]), net.output(&[0.1, 0.2, -0.3, 0.4]));
    for (bad, want) in [
        ("not json", "cannot read"),
        ("{\"format\":\"other\",\"version\":1,\"layers\":[]}", "not an RL Lab network"),
        ("{\"format\":\"rl-lab-network\",\"version\":9,\"layers\":[]}", "version 9"),
        ("{\"format\":\"rl-lab-network\",\"version\":1,\"layers\":[]}", "at least"),
        (
            "{\"format\":\"rl-lab-network\",\"version\":1,\"layers\":[{\"inputs\":2,\"outputs\":1,\"activation\":\"relu\",\"weights\":[1],\"biases\":[0]}]}",
            "need 2",
        ),
        (
            "{\"format\":\"rl-lab-network\",\"version\":1,\"layers\":[{\"inputs\":1,\"outputs\":1,\"activation\":\"sigmoid\",\"weights\":[1],\"biases\":[0]}]}",
            "cannot read",
        ),
    ] {
        let err = Network::from_json(bad).unwrap_err().to_string();
        assert!(err.contains(want), "{bad}: {err}");
    }
    // Layers that do not chain.
    let mut broken = net.clone();
    broken.layers[1].inputs = 7;
    broken.layers[1].weights.truncate(14);
    assert!(Network::from_json(&broken.to_json())
        .unwrap_err()
        .to_string()
        .contains("layer 1"));
    // Sizes are checked before use.
    assert!(net.output(&[1.0]).is_err());
    assert!(Network::new(&[3], Activation::Relu, Activation::Identity, &mut LabRng::new(0)).is_err());
    assert!(Network::new(&[3, 0, 1], Activation::Relu, Activation::Identity, &mut LabRng::new(0)).is_err());
}

#[test]
fn a_network_file_s_version_is_named_as_the_file_gives_it() {
    let head = "{\"format\":\"rl-lab-network\"";
    assert_eq!(Network::from_json(&format!("{head}}}")), Err(NnError::BadVersion(None)));
    for given in ["1.5", "\"1\"", "-1", "null", "4294967297"] {
        let e = Network::from_json(&format!("{head},\"version\":{given},\"layers\":[]}}")).unwrap_err();
        assert_eq!(e, NnError::BadVersion(Some(given.to_string())), "{given}");
        assert!(e.to_string().contains(given), "{e}");
    }
    assert_eq!(
        Network::from_json(&format!("{head},\"version\":4294967295,\"layers\":[]}}")),
        Err(NnError::Version(u32::MAX))
    );
}

#[test]
fn magnitudes_are_the_absolute_weights_per_unit() {
    let net = Network::new(&[3, 2], Activation::Tanh, Activation::Identity, &mut LabRng::new(4)).unwrap();
    let m = &net.magnitudes()[0];
    for j in 0..2 {
        for i in 0..3 {
            assert_eq!(m.weights[j * 3 + i], net.layers[0].weight(j, i).abs());
        }
    }
    assert!(m.max_abs >= m.mean_abs && m.mean_abs > 0.0);
}
