//! Deep RL: the TD loss's gradient against finite differences, DQN and
//! REINFORCE with a network learning the cart-pole, Catch and a gridworld
//! (checked against value iteration), export/import, determinism, and the
//! command line. Every run has a fixed seed, so these always pass or always
//! fail on a given build.

mod common;

use common::{rl_lab, rl_lab_json as json, CliRun};

use rl_lab::cartpole::{Params, EVALUATION_SEED_SALT};
use rl_lab::deep::{
    CartPoleTask, Catch, Dqn, DqnConfig, Environment, Features, GridTask, ReinforceNn, ReinforceNnConfig,
};
use rl_lab::gridworld::{presets, Gridworld};
use rl_lab::learn::{QTable, Start};
use rl_lab::nn::{Activation, Gradients, Loss, Network};
use rl_lab::rng::LabRng;
use rl_lab::solve::{backup::arg_max, value_iteration, Stopping, SweepMode};

/// Gymnasium's "solved" mean length for CartPole-v1.
const BALANCED: f64 = 475.0;

fn deterministic(id: &str) -> Gridworld {
    let g = presets::find(id).unwrap().layout();
    g.with_params(rl_lab::gridworld::Params {
        noise: 0.0,
        ..*g.params()
    })
    .unwrap()
}

// ------------------------------------------------------------ the TD loss

#[test]
fn the_dqn_loss_gradient_matches_finite_differences() {
    // L(θ) = (1/B) Σ_j ℓ(Q(φ_j, a_j; θ), y_j) with fixed targets, for both
    // losses, through a two-hidden-layer network.
    let mut rng = LabRng::new(8);
    let net = Network::new(&[4, 16, 16, 2], Activation::Tanh, Activation::Identity, &mut rng).unwrap();
    let batch: Vec<([f64; 4], usize, f64)> = (0..8)
        .map(|k| {
            let x = [0.1 * k as f64 - 0.3, 0.2, -0.05 * k as f64, 0.4];
            (x, k % 2, if k % 3 == 0 { 3.0 } else { -0.2 })
        })
        .collect();
    for loss in [Loss::SquaredError, Loss::Huber { delta: 1.0 }] {
        let total = |n: &Network| -> f64 {
            batch
                .iter()
                .map(|(x, a, y)| loss.value(n.output(x).unwrap()[*a], *y))
                .sum::<f64>()
                / batch.len() as f64
        };
        let mut grads = Gradients::zeros(&net);
        let mut trace = net.trace();
        for (x, a, y) in &batch {
            let q = net.forward(x, &mut trace)[*a];
            let mut g = [0.0; 2];
            g[*a] = loss.gradient(q, *y) / batch.len() as f64;
            net.backward(&mut trace, &g, &mut grads);
        }
        let h = 1e-5;
        for l in 0..net.layers.len() {
            for k in 0..net.layers[l].weights.len() {
                let (mut p, mut m) = (net.clone(), net.clone());
                p.layers[l].weights[k] += h;
                m.layers[l].weights[k] -= h;
                let numeric = (total(&p) - total(&m)) / (2.0 * h);
                let analytic = grads.weights[l][k];
                let err = (numeric - analytic).abs() / numeric.abs().max(analytic.abs()).max(1e-3);
                assert!(err < 1e-6, "{loss:?} layer {l} weight {k}: {analytic} vs {numeric}");
            }
        }
    }
}

// ------------------------------------------------------------ cart-pole

/// Trains in chunks of 10 episodes up to `budget`, evaluating the greedy
/// policy after each on the same 100 random starts (a 10-episode look
/// first); returns the episodes and steps at which the mean length first
/// reached 475, or `None`.
fn dqn_episodes_to_balance(seed: u64, budget: usize) -> Option<(usize, u64)> {
    let task = CartPoleTask::new(Params::default()).unwrap();
    let mut dqn = Dqn::new(
        task,
        DqnConfig {
            seed,
            ..DqnConfig::cartpole()
        },
    )
    .unwrap();
    let mean = |dqn: &Dqn<CartPoleTask>, n: usize| {
        let mut rng = LabRng::new(seed ^ EVALUATION_SEED_SALT);
        dqn.evaluate(n, &mut rng, 500)
            .iter()
            .map(|e| e.length as f64)
            .sum::<f64>()
            / n as f64
    };
    while dqn.episodes().len() < budget {
        dqn.train_episodes(10);
        if mean(&dqn, 10) >= BALANCED && mean(&dqn, 100) >= BALANCED {
            return Some((dqn.episodes().len(), dqn.steps()));
        }
    }
    None
}

#[test]
fn dqn_balances_the_cartpole_for_8_of_10_seeds_within_500_episodes() {
    // The CLI's default budget for --learner dqn is 500 episodes.
    let results: Vec<Option<(usize, u64)>> = (0..10).map(|seed| dqn_episodes_to_balance(seed, 500)).collect();
    let solved = results.iter().filter(|r| r.is_some()).count();
    assert!(solved >= 8, "balanced for {solved} of 10 seeds: {results:?}");
}

#[test]
fn untrained_networks_do_not_balance() {
    // The learning tests can fail: before training, the greedy policy of a
    // random network falls within a few dozen steps.
    for seed in 0..3 {
        let task = CartPoleTask::new(Params::default()).unwrap();
        let dqn = Dqn::new(
            task,
            DqnConfig {
                seed,
                ..DqnConfig::cartpole()
            },
        )
        .unwrap();
        let e = dqn.evaluate(20, &mut LabRng::new(1), 500);
        assert!(e.iter().all(|e| e.length < 100), "{e:?}");
    }
}

#[test]
fn reinforce_nn_balances_the_cartpole() {
    for seed in 0..3 {
        let task = CartPoleTask::new(Params::default()).unwrap();
        let mut agent = ReinforceNn::new(
            task,
            ReinforceNnConfig {
                seed,
                ..ReinforceNnConfig::cartpole()
            },
        )
        .unwrap();
        let mut balanced = false;
        while agent.episodes().len() < 1000 && !balanced {
            agent.train_episodes(10);
            let mut rng = LabRng::new(seed ^ EVALUATION_SEED_SALT);
            let mean = (0..100)
                .map(|_| agent.greedy_rollout(&mut rng, 500).actions.len())
                .sum::<usize>() as f64
                / 100.0;
            balanced = mean >= BALANCED;
        }
        assert!(balanced, "seed {seed}: not within 1000 episodes");
    }
}

// ---------------------------------------------------------------- Catch

fn catch_rate(games: &[f64]) -> f64 {
    games.iter().filter(|r| **r > 0.0).count() as f64 / games.len() as f64
}

#[test]
fn dqn_and_reinforce_nn_learn_catch_from_pixels() {
    for seed in 0..3 {
        let mut dqn = Dqn::new(
            Catch::new(),
            DqnConfig {
                seed,
                ..DqnConfig::catch()
            },
        )
        .unwrap();
        dqn.train_episodes(500);
        let games: Vec<f64> = dqn
            .evaluate(100, &mut LabRng::new(seed ^ EVALUATION_SEED_SALT), 9)
            .iter()
            .map(|e| e.return_)
            .collect();
        assert!(catch_rate(&games) >= 0.9, "dqn seed {seed}: {}", catch_rate(&games));

        let mut pg = ReinforceNn::new(
            Catch::new(),
            ReinforceNnConfig {
                seed,
                ..ReinforceNnConfig::catch()
            },
        )
        .unwrap();
        pg.train_episodes(2000);
        let mut rng = LabRng::new(seed ^ EVALUATION_SEED_SALT);
        let games: Vec<f64> = (0..100)
            .map(|_| pg.greedy_rollout(&mut rng, 9).total_reward())
            .collect();
        assert!(
            catch_rate(&games) >= 0.9,
            "reinforce-nn seed {seed}: {}",
            catch_rate(&games)
        );
    }
    // A random paddle catches far less often (so the test can fail).
    let mut game = Catch::new();
    let mut rng = LabRng::new(5);
    let random: Vec<f64> = (0..1000)
        .map(|_| {
            rl_lab::deep::play(&mut game, &mut LabRng::new(rng_next(&mut rng)), 9, |_| {
                rng_next(&mut rng) as usize % 3
            })
            .total_reward()
        })
        .collect();
    assert!(catch_rate(&random) < 0.5, "{}", catch_rate(&random));
}

fn rng_next(rng: &mut LabRng) -> u64 {
    rand::RngCore::next_u64(rng)
}

#[test]
fn the_q_picture_of_catch_moves_the_paddle_under_the_ball() {
    let mut dqn = Dqn::new(
        Catch::new(),
        DqnConfig {
            seed: 1,
            ..DqnConfig::catch()
        },
    )
    .unwrap();
    dqn.train_episodes(500);
    // One step before the bottom, only the move under the ball catches it
    // (+1); the other two miss (−1).
    for (ball, paddle, want) in [(0, 1, 0), (1, 0, 2), (2, 2, 1), (3, 4, 0), (4, 3, 2), (2, 1, 2)] {
        let q = dqn.q_values(&Catch::screen_of(8, ball, paddle));
        assert_eq!(
            rl_lab::deep::arg_max(&q),
            want,
            "ball in column {ball}, paddle {paddle}: Q = {q:?}"
        );
    }
}

// ------------------------------------------------------------- gridworld

fn value_iteration_q(g: &Gridworld) -> Vec<Option<[f64; 4]>> {
    let model = g.model();
    let s = value_iteration::solve(
        &model,
        SweepMode::Synchronous,
        &Stopping {
            tolerance: 1e-12,
            max_sweeps: 100_000,
        },
    );
    (0..g.cells().len())
        .map(|i| {
            let (r, c) = g.position(i);
            g.cell(r, c).is_open().then(|| model.q_all(i, &s.utility))
        })
        .collect()
}

#[test]
fn one_hot_dqn_finds_value_iterations_policy_on_deterministic_layouts() {
    for id in ["aima-4x3", "robot-world-deterministic", "cs188-bridge"] {
        let g = deterministic(id);
        let task = GridTask::new(&g, Features::OneHot, Start::RandomOpen, 100);
        let gamma = task.discount();
        let mut dqn = Dqn::new(
            task,
            DqnConfig {
                seed: 3,
                ..DqnConfig::gridworld(gamma)
            },
        )
        .unwrap();
        dqn.train_episodes(1000);
        let learned = dqn.env().q_table(|obs| dqn.q_values(obs));
        for (s, (mine, truth)) in learned.iter().zip(value_iteration_q(&g)).enumerate() {
            let (Some(mine), Some(truth)) = (mine, truth) else {
                assert_eq!(mine.is_some(), truth.is_some());
                continue;
            };
            let (best, ties) = arg_max(&truth);
            let greedy = rl_lab::deep::arg_max(mine);
            assert!(
                ties.contains(&greedy),
                "{id}, cell {:?}: DQN {mine:?}, value iteration {truth:?}",
                g.position(s)
            );
            let u = mine.iter().copied().fold(f64::NEG_INFINITY, f64::max);
            assert!(
                (u - best).abs() < 0.05 * best.abs().max(1.0),
                "{id}, cell {:?}: U {u} vs {best}",
                g.position(s)
            );
        }
    }
}

#[test]
fn coordinate_features_are_two_inputs_and_generalise_across_cells() {
    let g = deterministic("aima-4x3");
    let task = GridTask::new(&g, Features::Coordinates, Start::RandomOpen, 100);
    assert_eq!(task.observation_size(), 2);
    let mut dqn = Dqn::new(
        task,
        DqnConfig {
            seed: 0,
            ..DqnConfig::gridworld(1.0)
        },
    )
    .unwrap();
    // One update moves Q of every cell (a table would move one).
    dqn.train_steps(250);
    let before = dqn.env().q_table(|obs| dqn.q_values(obs));
    dqn.train_steps(1);
    let after = dqn.env().q_table(|obs| dqn.q_values(obs));
    let moved = before.iter().zip(&after).filter(|(b, a)| b != a).count();
    assert_eq!(moved, 9, "all nine open cells move together");
}

// ----------------------------------------------------- export and import

#[test]
fn an_exported_network_imports_with_the_same_q_values() {
    let mut dqn = Dqn::new(
        Catch::new(),
        DqnConfig {
            seed: 4,
            ..DqnConfig::catch()
        },
    )
    .unwrap();
    dqn.train_episodes(50);
    let text = dqn.network().to_json();
    let mut fresh = Dqn::new(
        Catch::new(),
        DqnConfig {
            seed: 99,
            ..DqnConfig::catch()
        },
    )
    .unwrap();
    fresh.set_network(Network::from_json(&text).unwrap()).unwrap();
    for ball in 0..5 {
        let screen = Catch::screen_of(4, ball, 2);
        assert_eq!(fresh.q_values(&screen), dqn.q_values(&screen));
    }
    // The DQN's Q per cell in the Q-table format, checked against the layout.
    let g = deterministic("aima-4x3");
    let task = GridTask::new(&g, Features::OneHot, Start::RandomOpen, 100);
    let mut grid_dqn = Dqn::new(task, DqnConfig::gridworld(1.0)).unwrap();
    grid_dqn.train_episodes(20);
    let q = grid_dqn.env().q_table(|obs| grid_dqn.q_values(obs));
    let table = QTable::from_json(&QTable::from_cells(3, 4, &q).to_json()).unwrap();
    assert_eq!(table.check_layout(&g), Ok(()));
    assert_eq!(table.cells(), q);
}

#[test]
fn the_view_data_is_there_while_training() {
    let task = CartPoleTask::new(Params::default()).unwrap();
    let config = DqnConfig {
        seed: 2,
        learning_starts: 100,
        target_sync: 50,
        ..DqnConfig::cartpole()
    };
    let mut dqn = Dqn::new(task, config).unwrap();
    let ended = dqn.train_steps(400);
    assert_eq!(dqn.steps(), 400);
    assert_eq!(ended, dqn.episodes().len());
    // The memory holds every step; its θ, θ̇ columns are the scatter.
    assert_eq!(dqn.replay().len(), 400);
    assert_eq!(dqn.replay().state_component(2).len(), 400);
    let batch = dqn.last_batch().unwrap();
    assert_eq!((batch.indices.len(), batch.td_errors.len()), (64, 64));
    assert!(batch.indices.iter().all(|&i| i < 400));
    // 301 gradient steps (from |D| = 100), C = 50: six syncs.
    assert_eq!(dqn.gradient_steps(), 301);
    assert_eq!(dqn.target_syncs().len(), 6);
    // Per-episode series, ε falling.
    let eps: Vec<f64> = dqn.episodes().iter().map(|e| e.epsilon).collect();
    assert!(eps.windows(2).all(|w| w[1] <= w[0]) && eps[0] < 1.0);
    assert_eq!(
        dqn.episodes().last().unwrap().end_step,
        dqn.steps() - dqn.episode_steps() as u64
    );
    // Q over the (θ, θ̇) plane and the layers' weights.
    let picture = dqn.env().phase_picture(21, 11, 2.0, |phi| dqn.q_values(phi));
    assert_eq!((picture.values.len(), picture.greedy().len()), (231, 231));
    let layers = dqn.network().magnitudes();
    assert_eq!(
        (layers.len(), layers[0].weights.len(), layers[1].weights.len()),
        (2, 4 * 128, 128 * 2)
    );
}

// ----------------------------------------------------------- determinism

#[test]
fn the_same_seed_prints_the_same_json() {
    for args in [
        vec![
            "cartpole",
            "train",
            "--learner",
            "dqn",
            "--episodes",
            "30",
            "--format",
            "json",
        ],
        vec![
            "cartpole",
            "train",
            "--learner",
            "reinforce-nn",
            "--episodes",
            "30",
            "--format",
            "json",
        ],
        vec![
            "catch",
            "train",
            "--learner",
            "dqn",
            "--episodes",
            "60",
            "--format",
            "json",
        ],
        vec![
            "catch",
            "train",
            "--learner",
            "reinforce-nn",
            "--episodes",
            "60",
            "--format",
            "json",
        ],
        vec![
            "learn",
            "--preset",
            "aima-4x3",
            "--learner",
            "dqn",
            "--episodes",
            "40",
            "--format",
            "json",
        ],
    ] {
        let seeded = |seed: &str| {
            let mut a = args.clone();
            a.extend(["--seed", seed]);
            let run = rl_lab(&a);
            assert_eq!(run.code, 0, "{a:?}: {}", run.err);
            run.out
        };
        let (a, b, c) = (seeded("7"), seeded("7"), seeded("8"));
        assert_eq!(a, b, "{args:?}");
        assert_ne!(a, c, "{args:?}: another seed, another run");
    }
}

// --------------------------------------------------------- command line

#[test]
fn cli_cartpole_dqn_prints_the_fields_of_the_other_learners() {
    let v = json(&[
        "cartpole",
        "train",
        "--learner",
        "dqn",
        "--episodes",
        "20",
        "--keep-last",
        "--format",
        "json",
    ]);
    assert_eq!(v["learner"], "dqn");
    assert_eq!(v["episode_lengths"].as_array().unwrap().len(), 20);
    assert_eq!(v["returned_network"]["reason"], "last");
    let e = &v["evaluation"];
    assert_eq!(e["episodes"], 100);
    assert!(e["mean_length"].as_f64().is_some() && e["min_length"].as_u64().is_some());
    // --until-solved stops at the first chunk that balances, and that is what it reports.
    let v = json(&[
        "cartpole",
        "train",
        "--learner",
        "dqn",
        "--seed",
        "0",
        "--until-solved",
        "--format",
        "json",
    ]);
    let n = v["episode_lengths"].as_array().unwrap().len();
    assert!(n < 500 && n.is_multiple_of(10), "{n}");
    assert!(v["evaluation"]["mean_length"].as_f64().unwrap() >= BALANCED);
    assert_eq!(v["returned_network"]["reason"], "solved");
    // Without a flag it is the same run: stopping once balanced is the default.
    let default = json(&[
        "cartpole",
        "train",
        "--learner",
        "dqn",
        "--seed",
        "0",
        "--format",
        "json",
    ]);
    assert_eq!(default, v);
    // A budget too short to balance hands back its best checked network and says which.
    let v = json(&[
        "cartpole",
        "train",
        "--learner",
        "dqn",
        "--episodes",
        "30",
        "--format",
        "json",
    ]);
    assert_eq!(v["returned_network"]["reason"], "best_check");
    let check = &v["returned_network"]["check"];
    assert!(check["score"].as_f64().unwrap() < BALANCED);
    assert!([10, 20, 30].contains(&v["returned_network"]["episode"].as_u64().unwrap()));
    // Zero episodes are refused.
    let run = common::rl_lab(&["cartpole", "train", "--learner", "dqn", "--episodes", "0"]);
    assert_eq!(run.code, 1);
    assert!(run.err.contains("at least 1"), "{}", run.err);
}

#[test]
fn cli_catch_prints_returns_and_the_catch_rate() {
    let dir = std::env::temp_dir().join(format!("rl-lab-deep-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let file = dir.join("catch.json");
    let v = json(&[
        "catch",
        "train",
        "--learner",
        "dqn",
        "--seed",
        "1",
        "--save-network",
        file.to_str().unwrap(),
        "--format",
        "json",
    ]);
    let returns = v["returns"].as_array().unwrap();
    // Training stops at the first check (every 10 games) that catches 90 %,
    // and says so; the evaluation is of that network.
    assert!(
        returns.len() < 500 && returns.len().is_multiple_of(10),
        "{}",
        returns.len()
    );
    assert_eq!(v["returned_network"]["reason"], "solved");
    assert_eq!(v["returned_network"]["episode"], returns.len());
    assert_eq!(v["interrupted"], false);
    assert!(returns.iter().all(|r| r == 1.0 || r == -1.0));
    assert_eq!(v["evaluation"]["episodes"], 100);
    assert!(v["evaluation"]["catch_rate"].as_f64().unwrap() >= 0.9);
    // --keep-last trains every game and keeps the last network.
    let v = json(&[
        "catch",
        "train",
        "--learner",
        "dqn",
        "--seed",
        "1",
        "--episodes",
        "30",
        "--keep-last",
        "--format",
        "json",
    ]);
    assert_eq!(v["returns"].as_array().unwrap().len(), 30);
    assert_eq!(v["returned_network"]["reason"], "last");
    // The saved network is a valid rl-lab-network for Catch's 50 pixels and 3 moves.
    let net = Network::from_json(&std::fs::read_to_string(&file).unwrap()).unwrap();
    assert_eq!((net.inputs(), net.outputs()), (50, 3));
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn cli_learn_dqn_matches_value_iteration_and_saves_its_q_table() {
    let dir = std::env::temp_dir().join(format!("rl-lab-deep-q-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let file = dir.join("q.json");
    let learned = json(&[
        "learn",
        "--preset",
        "aima-4x3",
        "--noise",
        "0",
        "--learner",
        "dqn",
        "--features",
        "one-hot",
        "--random-start",
        "--episodes",
        "1000",
        "--seed",
        "3",
        "--save-q",
        file.to_str().unwrap(),
        "--format",
        "json",
    ]);
    let truth = json(&["solve", "--preset", "aima-4x3", "--noise", "0", "--format", "json"]);
    for key in ["rows", "cols"] {
        assert_eq!(learned[key], truth[key]);
    }
    assert_eq!(learned["learner"], "dqn");
    assert_eq!(learned["returns"].as_array().unwrap().len(), 1000);
    // The greedy policy: the same where value iteration has no tie.
    let g = deterministic("aima-4x3");
    let q = value_iteration_q(&g);
    for r in 0..3 {
        for c in 0..4 {
            if let Some(qs) = q[r * 4 + c] {
                if arg_max(&qs).1.len() == 1 {
                    assert_eq!(learned["policy"][r][c], truth["policy"][r][c], "cell ({r}, {c})");
                }
            }
        }
    }
    let table = QTable::from_json(&std::fs::read_to_string(&file).unwrap()).unwrap();
    assert_eq!(table.check_layout(&g), Ok(()));
    // The tabular learners save theirs too.
    let out = rl_lab(&[
        "learn",
        "--preset",
        "aima-4x3",
        "--learner",
        "q-learning",
        "--episodes",
        "50",
        "--save-q",
        file.to_str().unwrap(),
    ]);
    assert_eq!(out.code, 0, "{}", out.err);
    assert!(QTable::from_json(&std::fs::read_to_string(&file).unwrap()).is_ok());
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn cli_learn_dqn_with_coordinate_features_learns_from_two_inputs() {
    let dir = std::env::temp_dir().join(format!("rl-lab-deep-coords-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let run = |features: &str| {
        let file = dir.join(format!("{features}.json"));
        let out = json(&[
            "learn",
            "--preset",
            "aima-4x3",
            "--learner",
            "dqn",
            "--features",
            features,
            "--episodes",
            "60",
            "--seed",
            "2",
            "--save-network",
            file.to_str().unwrap(),
            "--format",
            "json",
        ]);
        let net = Network::from_json(&std::fs::read_to_string(&file).unwrap()).unwrap();
        (out, net)
    };
    let (coords, net) = run("coordinates");
    assert_eq!(coords["learner"], "dqn");
    assert_eq!(coords["returns"].as_array().unwrap().len(), 60);
    // (row, column) in, Q of the four actions out.
    assert_eq!((net.inputs(), net.outputs()), (2, 4));
    // The policy names an action in every open cell and none on the wall.
    let policy = coords["policy"].as_array().unwrap();
    assert_eq!(policy.len(), 3);
    assert!(policy[1][1].is_null(), "the wall: {}", policy[1][1]);
    assert!(policy[2][0].is_string(), "the start: {}", policy[2][0]);
    // One-hot features are another network (12 inputs) and another run.
    let (one_hot, net) = run("one-hot");
    assert_eq!(net.inputs(), 12);
    assert_ne!(one_hot["returns"], coords["returns"]);
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn cli_errors_are_one_line_and_exit_1() {
    for (args, want) in [
        (
            vec![
                "learn",
                "--preset",
                "aima-4x3",
                "--learner",
                "q-learning",
                "--features",
                "one-hot",
            ],
            "--features and --save-network are for --learner dqn",
        ),
        (
            vec!["learn", "--preset", "aima-4x3", "--learner", "dqn", "--epsilon", "0.1"],
            "--epsilon is not used by --learner dqn",
        ),
        (
            vec!["learn", "--preset", "aima-4x3", "--learner", "dqn", "--alpha", "1/N"],
            "is not a number",
        ),
        (
            vec!["cartpole", "train", "--learner", "boxes", "--save-network", "x.json"],
            "is for --learner dqn or reinforce-nn",
        ),
        (
            vec!["catch", "train", "--learner", "dqn", "--episodes", "2000000"],
            "at most 1000000",
        ),
    ] {
        let CliRun { code, err, .. } = rl_lab(&args);
        assert_eq!(code, 1, "{args:?}: {err}");
        assert!(err.contains(want), "{args:?}: {err}");
        assert_eq!(err.lines().count(), 1, "{err}");
    }
    // A learner clap does not know is a usage error (exit 2).
    assert_eq!(rl_lab(&["catch", "train", "--learner", "boxes"]).code, 2);
}

#[test]
fn a_long_training_run_shows_progress_and_ctrl_c_prints_what_was_learned_and_exits_130() {
    use std::io::Read;
    use std::process::{Command, Stdio};
    let mut child = Command::new(env!("CARGO_BIN_EXE_rl-lab"))
        .args([
            "cartpole",
            "train",
            "--learner",
            "dqn",
            "--episodes",
            "3000",
            "--keep-last",
            "--format",
            "json",
        ])
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    // Wait (bounded) for the first progress line on stderr, then press Ctrl-C.
    let mut stderr = std::io::BufReader::new(child.stderr.take().unwrap());
    let mut line = String::new();
    std::io::BufRead::read_line(&mut stderr, &mut line).unwrap();
    assert!(line.starts_with("rl-lab: cartpole dqn: "), "{line}");
    std::thread::sleep(std::time::Duration::from_millis(500));
    let killed = Command::new("kill")
        .args(["-INT", &child.id().to_string()])
        .status()
        .unwrap();
    assert!(killed.success());
    let out = child.wait_with_output().unwrap();
    let mut rest = String::new();
    stderr.read_to_string(&mut rest).unwrap();
    assert_eq!(out.status.code(), Some(130), "{line}{rest}");
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(v["interrupted"], true);
    let n = v["episode_lengths"].as_array().unwrap().len();
    assert!(n > 0 && n < 3000, "{n}");
    assert_eq!(v["evaluation"]["episodes"], 100);
    assert!(rest.contains("interrupted"), "{rest}");
}
