//! The cart-pole core: the physics against Gymnasium's numbers, the BOXES
//! index at every threshold, the learners (they learn, and a seed replays a
//! run), and the `rl-lab cartpole` command line.

mod common;

use common::golden::{EPISODES_TO_SOLVE, GOLDEN_LENGTHS, GOLDEN_SEED};
use common::{rl_lab, CliRun};

use rl_lab::cartpole::boxes::{self, box_index, BoxesConfig, BoxesLearner, NUM_BOXES};
use rl_lab::cartpole::finite_difference::least_squares;
use rl_lab::cartpole::imitation::{self, CloningConfig, ImitationError};
use rl_lab::cartpole::physics::{self, MAX_STEPS, THETA_THRESHOLD};
use rl_lab::cartpole::training::TrainingRun;
use rl_lab::cartpole::{
    Action, AnyLearner, CartPole, Integrator, Learner, LearnerError, LearnerKind, LinearPolicy, Params, ParamsError,
    RewardMode, State, EVALUATION_SEED_SALT,
};
use rl_lab::rng::uniform;
use rl_lab::rng::LabRng;

const DEG: f64 = std::f64::consts::PI / 180.0;

fn close(got: State, want: [f64; 4], tol: f64) {
    for (g, w) in got.to_array().iter().zip(want) {
        assert!((g - w).abs() < tol, "got {got:?}, want {want:?}");
    }
}

fn semi_implicit() -> Params {
    Params {
        integrator: Integrator::SemiImplicitEuler,
        ..Params::default()
    }
}

// ---------------------------------------------------------------- physics

#[test]
fn defaults_are_gymnasium_cartpole_v1() {
    let p = Params::default();
    assert_eq!(
        (
            p.gravity,
            p.cart_mass,
            p.pole_mass,
            p.half_length,
            p.force_magnitude,
            p.tau
        ),
        (9.8, 1.0, 0.1, 0.5, 10.0, 0.02)
    );
    assert_eq!(p.integrator, Integrator::Euler);
    assert_eq!(p.x_threshold, 2.4);
    assert!((p.theta_threshold - 0.20943951023931953).abs() < 1e-15);
    assert_eq!(p.theta_threshold, THETA_THRESHOLD);
    assert_eq!((p.max_steps, p.start_range), (500, 0.05));
    assert_eq!(p.reward, RewardMode::PlusOnePerStep);
    assert_eq!(p.validate(), Ok(()));
}

#[test]
fn one_step_right_from_zero_euler_and_semi_implicit() {
    let euler = physics::step(&Params::default(), State::ZERO, Action::Right);
    close(euler, [0.0, 0.195122, 0.0, -0.292683], 1e-6);
    let semi = physics::step(&semi_implicit(), State::ZERO, Action::Right);
    close(semi, [0.003902, 0.195122, -0.005854, -0.292683], 1e-6);
}

#[test]
fn pushing_left_mirrors_pushing_right() {
    let p = Params::default();
    let mut rng = LabRng::new(7);
    for _ in 0..100 {
        let s = p.sample_start(&mut rng);
        let mirror = State::new(-s.x, -s.x_dot, -s.theta, -s.theta_dot);
        let r = physics::step(&p, s, Action::Right);
        let l = physics::step(&p, mirror, Action::Left);
        close(l, [-r.x, -r.x_dot, -r.theta, -r.theta_dot], 1e-12);
    }
}

/// Steps of always pushing right from the zero state until termination.
fn always_right(params: Params) -> usize {
    let mut env = CartPole::new(params).unwrap();
    env.reset_to(State::ZERO);
    while !env.done() {
        env.step(Action::Right);
    }
    assert!(env.terminated() && !env.truncated());
    env.steps()
}

#[test]
fn always_right_terminates_on_step_9_euler_and_8_semi_implicit() {
    assert_eq!(always_right(Params::default()), 9);
    assert_eq!(always_right(semi_implicit()), 8);
    // The pole falls (θ < −12°) before the cart leaves the track.
    let mut s = State::ZERO;
    for _ in 0..9 {
        s = physics::step(&Params::default(), s, Action::Right);
    }
    assert!(s.theta < -THETA_THRESHOLD && s.x.abs() < 2.4, "{s:?}");
}

#[test]
fn rewards_follow_the_mode_and_the_episode_ends_once() {
    for (mode, per_step, on_failure) in [
        (RewardMode::PlusOnePerStep, 1.0, 1.0),
        (RewardMode::MinusOneOnFailure, 0.0, -1.0),
    ] {
        let mut env = CartPole::new(Params {
            reward: mode,
            ..Params::default()
        })
        .unwrap();
        env.reset_to(State::ZERO);
        let mut rewards = Vec::new();
        loop {
            let t = env.step(Action::Right);
            rewards.push(t.reward);
            if t.done() {
                assert!(t.terminated && !t.truncated);
                break;
            }
        }
        assert_eq!(rewards.len(), 9);
        assert!(rewards[..8].iter().all(|&r| r == per_step));
        assert_eq!(rewards[8], on_failure);
        // After the end nothing changes.
        let before = env.state();
        let t = env.step(Action::Left);
        assert_eq!((t.state, t.reward, env.steps()), (before, 0.0, 9));
        assert_eq!(mode.episode_return(9, true), rewards.iter().sum::<f64>());
    }
}

#[test]
fn the_step_limit_truncates() {
    // Without gravity nothing falls; alternating pushes keep the cart near 0.
    let p = Params {
        gravity: 0.0,
        max_steps: 20,
        ..Params::default()
    };
    let mut env = CartPole::new(p).unwrap();
    env.reset_to(State::ZERO);
    let mut last = None;
    for k in 0..20 {
        let t = env.step(if k % 2 == 0 { Action::Right } else { Action::Left });
        assert_eq!(t.done(), k == 19, "step {}", k + 1);
        last = Some(t);
    }
    let t = last.unwrap();
    assert!(t.truncated && !t.terminated);
    let mut k = 0;
    let alternate = |_: &State| {
        k += 1;
        if k % 2 == 1 {
            Action::Right
        } else {
            Action::Left
        }
    };
    let r = physics::rollout(&p, State::ZERO, alternate);
    assert_eq!((r.length, r.terminated), (20, false));
}

#[test]
fn start_states_are_uniform_in_the_range_and_seeded() {
    let p = Params::default();
    let mut a = LabRng::new(1);
    let mut b = LabRng::new(1);
    let mut lo = [f64::INFINITY; 4];
    let mut hi = [f64::NEG_INFINITY; 4];
    for _ in 0..2000 {
        let s = p.sample_start(&mut a);
        assert_eq!(s, p.sample_start(&mut b));
        for (i, v) in s.to_array().into_iter().enumerate() {
            assert!(v.abs() <= 0.05);
            lo[i] = lo[i].min(v);
            hi[i] = hi[i].max(v);
        }
    }
    // Spread over the whole range, not a corner of it.
    assert!(
        lo.iter().all(|&v| v < -0.049) && hi.iter().all(|&v| v > 0.049),
        "{lo:?} {hi:?}"
    );
}

#[test]
fn validate_rejects_each_out_of_range_parameter() {
    let d = Params::default();
    let bad: Vec<(Params, &str)> = vec![
        (Params { cart_mass: 0.0, ..d }, "cart_mass"),
        (Params { cart_mass: -1.0, ..d }, "cart_mass"),
        (
            Params {
                pole_mass: f64::NAN,
                ..d
            },
            "pole_mass",
        ),
        (Params { half_length: 0.0, ..d }, "half_length"),
        (Params { tau: 0.0, ..d }, "tau"),
        (Params { tau: 2.0, ..d }, "tau"),
        (Params { gravity: -9.8, ..d }, "gravity"),
        (
            Params {
                gravity: f64::INFINITY,
                ..d
            },
            "gravity",
        ),
        (
            Params {
                force_magnitude: 0.0,
                ..d
            },
            "force_magnitude",
        ),
        (
            Params {
                theta_threshold: 0.0,
                ..d
            },
            "theta_threshold",
        ),
        (
            Params {
                theta_threshold: 2.0,
                ..d
            },
            "theta_threshold",
        ),
        (Params { x_threshold: -2.4, ..d }, "x_threshold"),
    ];
    for (p, name) in bad {
        match p.validate() {
            Err(ParamsError::OutOfRange { name: n, .. }) => assert_eq!(n, name),
            other => panic!("{name}: {other:?}"),
        }
        assert!(CartPole::new(p).is_err());
    }
    assert!(matches!(
        Params { max_steps: 0, ..d }.validate(),
        Err(ParamsError::MaxSteps { value: 0, .. })
    ));
    assert!(matches!(
        Params { start_range: 0.3, ..d }.validate(),
        Err(ParamsError::StartRange { .. })
    ));
    assert!(matches!(
        Params { start_range: -0.1, ..d }.validate(),
        Err(ParamsError::StartRange { .. })
    ));
    // Edited but sane values pass.
    let ok = Params {
        gravity: 0.0,
        pole_mass: 0.5,
        half_length: 1.0,
        start_range: 0.0,
        max_steps: 1,
        ..d
    };
    assert_eq!(ok.validate(), Ok(()));
    let e = Params { tau: -0.02, ..d }.validate().unwrap_err().to_string();
    assert!(e.contains("tau") && e.contains("-0.02"), "{e}");
}

// ------------------------------------------------------------------ BOXES

fn st(x: f64, x_dot: f64, theta: f64, theta_dot: f64) -> State {
    State::new(x, x_dot, theta, theta_dot)
}

/// Sutton's `get_box`, transcribed, to compare against.
fn get_box(s: &State) -> usize {
    let mut b = if s.x < -0.8 {
        0
    } else if s.x < 0.8 {
        1
    } else {
        2
    };
    b += if s.x_dot < -0.5 {
        0
    } else if s.x_dot < 0.5 {
        3
    } else {
        6
    };
    b += if s.theta < -6.0 * DEG {
        0
    } else if s.theta < -DEG {
        9
    } else if s.theta < 0.0 {
        18
    } else if s.theta < DEG {
        27
    } else if s.theta < 6.0 * DEG {
        36
    } else {
        45
    };
    b + if s.theta_dot < -50.0 * DEG {
        0
    } else if s.theta_dot < 50.0 * DEG {
        54
    } else {
        108
    }
}

#[test]
fn boxes_index_at_every_boundary() {
    let below = |v: f64| v - 1e-9;
    // The centre box: x, ẋ, θ̇ in their middle bins, θ in [0, 1°).
    let centre = st(0.0, 0.0, 0.0, 0.0);
    assert_eq!(boxes::bins(&centre), [1, 1, 3, 1]);
    assert_eq!(box_index(&centre), 1 + 3 + 27 + 54);
    // x at ±0.8 (a value on a threshold belongs to the bin above it).
    for (x, bin) in [
        (below(-0.8), 0),
        (-0.8, 1),
        (below(0.8), 1),
        (0.8, 2),
        (-2.4, 0),
        (2.4, 2),
    ] {
        assert_eq!(boxes::bins(&st(x, 0.0, 0.0, 0.0))[0], bin, "x = {x}");
    }
    // ẋ at ±0.5, and not at ±0.8: the classic x/ẋ slip.
    for (v, bin) in [
        (below(-0.5), 0),
        (-0.5, 1),
        (below(0.5), 1),
        (0.5, 2),
        (0.7, 2),
        (-0.7, 0),
    ] {
        assert_eq!(boxes::bins(&st(0.0, v, 0.0, 0.0))[1], bin, "ẋ = {v}");
    }
    assert_eq!(
        box_index(&st(0.7, 0.0, 0.0, 0.0)),
        box_index(&centre),
        "x = 0.7 is still the middle x bin"
    );
    assert_eq!(
        box_index(&st(0.0, 0.7, 0.0, 0.0)),
        box_index(&centre) + 3,
        "ẋ = 0.7 is the top ẋ bin"
    );
    assert_eq!(box_index(&st(0.9, 0.0, 0.0, 0.0)), box_index(&centre) + 1);
    // θ at 0, ±1°, ±6° — in radians: 1° is 0.01745 rad, not 1 rad.
    let theta_cases = [
        (-12.0 * DEG, 0),
        (below(-6.0 * DEG), 0),
        (-6.0 * DEG, 1),
        (below(-DEG), 1),
        (-DEG, 2),
        (below(0.0), 2),
        (0.0, 3),
        (below(DEG), 3),
        (DEG, 4),
        (0.5 * DEG, 3),
        (below(6.0 * DEG), 4),
        (6.0 * DEG, 5),
        (0.1, 4),
        (0.11, 5),
        (0.0175, 4),
        (0.0174, 3),
    ];
    for (th, bin) in theta_cases {
        assert_eq!(boxes::bins(&st(0.0, 0.0, th, 0.0))[2], bin, "θ = {th} rad");
    }
    // θ̇ at ±50°/s = ±0.8727 rad/s.
    for (w, bin) in [
        (below(-50.0 * DEG), 0),
        (-50.0 * DEG, 1),
        (0.87, 1),
        (0.873, 2),
        (50.0 * DEG, 2),
        (-0.873, 0),
    ] {
        assert_eq!(boxes::bins(&st(0.0, 0.0, 0.0, w))[3], bin, "θ̇ = {w} rad/s");
    }
    // Corners.
    assert_eq!(box_index(&st(-1.0, -1.0, -0.2, -1.0)), 0);
    assert_eq!(box_index(&st(1.0, 1.0, 0.2, 1.0)), NUM_BOXES - 1);
}

#[test]
fn boxes_index_is_get_box_and_covers_all_162_boxes() {
    let xs = [-2.0, -0.8, 0.0, 0.8, 2.0];
    let vs = [-1.0, -0.5, 0.0, 0.5, 1.0];
    let ths = [
        -0.2,
        -6.0 * DEG,
        -3.0 * DEG,
        -DEG,
        -0.5 * DEG,
        0.0,
        0.5 * DEG,
        DEG,
        3.0 * DEG,
        6.0 * DEG,
        0.2,
    ];
    let ws = [-1.0, -50.0 * DEG, 0.0, 50.0 * DEG, 1.0];
    let mut seen = [false; NUM_BOXES];
    for &x in &xs {
        for &v in &vs {
            for &th in &ths {
                for &w in &ws {
                    let s = st(x, v, th, w);
                    let b = box_index(&s);
                    assert_eq!(b, get_box(&s), "{s:?}");
                    seen[b] = true;
                }
            }
        }
    }
    assert!(seen.iter().all(|&b| b));
    let mut rng = LabRng::new(3);
    for _ in 0..10_000 {
        let s = st(
            uniform(&mut rng, -2.4, 2.4),
            uniform(&mut rng, -2.0, 2.0),
            uniform(&mut rng, -0.21, 0.21),
            uniform(&mut rng, -3.0, 3.0),
        );
        assert_eq!(box_index(&s), get_box(&s), "{s:?}");
    }
}

#[test]
fn q_learning_backs_up_zero_future_at_failure() {
    // Under the BOXES reward the only non-zero r is the −1 of the failing
    // step, so after one episode from Q = 0 exactly one entry is −α.
    let p = Params {
        reward: RewardMode::MinusOneOnFailure,
        ..Params::default()
    };
    let config = BoxesConfig::default();
    let mut l = BoxesLearner::new(p, config).unwrap();
    let len = l.train_episodes(1, &mut LabRng::new(5))[0];
    assert!(len < MAX_STEPS);
    let nonzero: Vec<f64> = l.q_table().iter().flatten().copied().filter(|&q| q != 0.0).collect();
    assert_eq!(nonzero, vec![-config.learning_rate]);
    assert!((l.epsilon() - config.epsilon_decay).abs() < 1e-15);
    // Under +1 per step every visited (box, action) gains.
    let mut g = BoxesLearner::new(Params::default(), config).unwrap();
    g.train_episodes(1, &mut LabRng::new(5));
    assert!(g.q_table().iter().flatten().all(|&q| q >= 0.0));
    assert!(g.q_table().iter().flatten().any(|&q| q > 0.0));
}

#[test]
fn learner_configs_are_validated() {
    let p = Params::default();
    let bad = BoxesConfig {
        learning_rate: 0.0,
        ..BoxesConfig::default()
    };
    assert!(matches!(
        BoxesLearner::new(p, bad),
        Err(LearnerError::Config {
            name: "learning_rate",
            ..
        })
    ));
    let bad_p = Params { tau: 0.0, ..p };
    for kind in LearnerKind::ALL {
        assert!(
            matches!(AnyLearner::new(kind, bad_p), Err(LearnerError::Params(_))),
            "{kind:?}"
        );
    }
}

// -------------------------------------------------------------- learners

/// Trains in chunks of `chunk` episodes, evaluating after each on the same
/// 100 starts, until all 100 reach the limit (the page's protocol,
/// `cartpole::training::TrainingRun`); returns the episodes needed.
fn episodes_to_solve(learner: AnyLearner, seed: u64, chunk: usize, max: usize) -> Option<usize> {
    let mut run = TrainingRun::new(learner, seed, max, 0.0).with_chunk(chunk);
    let solved = run.run_to_end();
    let eval = run.evaluation.clone().expect("evaluated after the first chunk");
    assert_eq!(eval.episodes, 100);
    if solved.is_some() {
        assert_eq!((eval.min_length, eval.mean_length), (MAX_STEPS, MAX_STEPS as f64));
        assert_eq!(run.learner().map(|l| l.episodes_trained()), solved);
    }
    solved
}

#[test]
fn finite_difference_balances_100_of_100_evaluation_episodes() {
    let l = AnyLearner::new(LearnerKind::FiniteDifference, Params::default()).unwrap();
    let n = episodes_to_solve(l, 0, 11, 3000);
    assert!(n.is_some(), "not within 3000 episodes");
}

#[test]
fn reinforce_balances_100_of_100_evaluation_episodes() {
    let l = AnyLearner::new(LearnerKind::Reinforce, Params::default()).unwrap();
    let n = episodes_to_solve(l, 0, 10, 3000);
    assert!(n.is_some(), "not within 3000 episodes");
}

#[test]
fn boxes_q_learning_balances_100_of_100_evaluation_episodes() {
    let l = AnyLearner::new(LearnerKind::Boxes, Params::default()).unwrap();
    let n = episodes_to_solve(l, 0, 100, 20_000);
    assert!(n.is_some(), "not within 20000 episodes");
}

/// The example's recorded figures (tests/web_cartpole.rs checks the same in
/// the browser).
#[test]
fn episodes_to_solve_are_the_recorded_ones() {
    for (kind, seed, episodes) in EPISODES_TO_SOLVE {
        let l = AnyLearner::new(kind, Params::default()).unwrap();
        assert_eq!(
            episodes_to_solve(l, seed, 10, 20_000),
            Some(episodes),
            "{kind:?} seed {seed}"
        );
    }
}

#[test]
fn untrained_policies_do_not_balance() {
    // The test above can fail: before training, no learner balances.
    for kind in LearnerKind::ALL {
        let l = AnyLearner::new(kind, Params::default()).unwrap();
        let e = l.evaluate(100, &mut LabRng::new(1));
        assert!(e.max_length < 100, "{kind:?}: {e:?}");
    }
}

#[test]
fn the_same_seed_replays_the_same_run_whatever_the_chunks() {
    for kind in LearnerKind::ALL {
        let run = |seed: u64, chunks: &[usize]| {
            let mut l = AnyLearner::new(kind, Params::default()).unwrap();
            let mut rng = LabRng::new(seed);
            let lengths: Vec<usize> = chunks.iter().flat_map(|&n| l.train_episodes(n, &mut rng)).collect();
            let eval = l.evaluate(20, &mut LabRng::new(99));
            (l, lengths, eval)
        };
        let (a, la, ea) = run(11, &[40]);
        let (b, lb, eb) = run(11, &[40]);
        let (c, lc, ec) = run(11, &[7, 13, 1, 19]);
        assert_eq!(la.len(), 40);
        assert_eq!(a.episodes_trained(), 40);
        assert_eq!((&a, &la, &ea), (&b, &lb, &eb), "{kind:?}: same seed");
        assert_eq!((&a, &la, &ea), (&c, &lc, &ec), "{kind:?}: chunking");
        let (d, ld, _) = run(12, &[40]);
        assert!(ld != la && d != a, "{kind:?}: another seed gives another run");
    }
}

#[test]
fn a_seed_gives_the_recorded_run() {
    for (kind, want) in GOLDEN_LENGTHS {
        let mut l = AnyLearner::new(kind, Params::default()).unwrap();
        let got = l.train_episodes(12, &mut LabRng::new(GOLDEN_SEED));
        assert_eq!(got, want, "{kind:?}");
    }
}

#[test]
fn least_squares_recovers_a_linear_gradient() {
    let mut rng = LabRng::new(2);
    let truth = [3.0, -1.0, 40.0, 7.5, 0.25];
    let deltas: Vec<[f64; 5]> = (0..12)
        .map(|_| std::array::from_fn(|_| uniform(&mut rng, -0.3, 0.3)))
        .collect();
    let dj: Vec<f64> = deltas
        .iter()
        .map(|d| d.iter().zip(&truth).map(|(a, b)| a * b).sum())
        .collect();
    let g = least_squares(&deltas, &dj).unwrap();
    for (a, b) in g.iter().zip(truth) {
        assert!((a - b).abs() < 1e-9, "{g:?}");
    }
    // Fewer perturbations than parameters: ΔΘᵀΔΘ is singular.
    assert_eq!(least_squares(&deltas[..4], &dj[..4]), None);
    assert_eq!(least_squares(&[[0.0; 5]; 6], &[1.0; 6]), None);
}

#[test]
fn reinforce_starts_uniform_and_moves_towards_better_actions() {
    let mut l = rl_lab::cartpole::Reinforce::new(Params::default(), Default::default()).unwrap();
    let s = st(0.0, 0.0, 0.05, 0.0);
    assert_eq!(l.probability_right(&s), 0.5);
    l.train_episodes(300, &mut LabRng::new(4));
    // Leaning and falling right, the learnt policy pushes right (to get
    // under the pole), and left in the mirror state.
    let w = l.weights();
    assert!(w[1][2] - w[0][2] > 0.0 && w[1][3] - w[0][3] > 0.0, "{w:?}");
    assert_eq!(l.greedy_action(&st(0.0, 0.0, 0.05, 0.5)), Action::Right, "{w:?}");
    assert_eq!(l.greedy_action(&st(0.0, 0.0, -0.05, -0.5)), Action::Left, "{w:?}");
}

// -------------------------------------------------------------- imitation

#[test]
fn the_demonstrator_balances() {
    let p = Params::default();
    let d = imitation::demonstrator();
    let mut rng = LabRng::new(8);
    for _ in 0..100 {
        let s = p.sample_start(&mut rng);
        assert_eq!(physics::run_episode(&p, s, |s| d.action(s)), MAX_STEPS);
    }
}

#[test]
fn behaviour_cloning_recovers_a_linear_demonstrator() {
    let p = Params::default();
    let expert = LinearPolicy::new([0.3, 1.0, 12.0, 1.5, 0.0]);
    let mut rng = LabRng::new(9);
    let rec = imitation::record(&p, |s| expert.action(s), 5, 0.2, &mut rng).unwrap();
    let (data, lengths) = (rec.pairs, rec.lengths);
    assert_eq!(data.len(), lengths.iter().sum::<usize>());
    let clone = imitation::fit(&data, &CloningConfig::default()).unwrap();
    assert!(clone.agreement(&data) > 0.99, "{}", clone.agreement(&data));
    // The same direction in weight space (a linear policy is scale-free).
    let norm = |w: &[f64; 5]| w.iter().map(|v| v * v).sum::<f64>().sqrt();
    let cos = clone
        .weights
        .iter()
        .zip(&expert.weights)
        .map(|(a, b)| a * b)
        .sum::<f64>()
        / (norm(&clone.weights) * norm(&expert.weights));
    assert!(cos > 0.95, "cos = {cos}, {:?}", clone.weights);
    // And it balances.
    let mut eval_rng = LabRng::new(10);
    for _ in 0..100 {
        let s = p.sample_start(&mut eval_rng);
        assert_eq!(clone.run(&p, s).length, MAX_STEPS);
    }
    let traj = clone.trajectory(&p, State::ZERO);
    assert_eq!(traj.len(), MAX_STEPS + 1);
    assert_eq!(traj[0], State::ZERO);
}

#[test]
fn behaviour_cloning_rejects_bad_data() {
    let c = CloningConfig::default();
    assert_eq!(imitation::fit(&[], &c), Err(ImitationError::Empty));
    let data = [
        (State::ZERO, Action::Left),
        (st(0.0, f64::NAN, 0.0, 0.0), Action::Right),
    ];
    assert_eq!(imitation::fit(&data, &c), Err(ImitationError::NotFinite(1)));
    let bad = CloningConfig { l2: 0.0, ..c };
    assert!(matches!(
        imitation::fit(&data[..1], &bad),
        Err(ImitationError::Config { name: "l2", .. })
    ));
    // One class only is fine: the clone always gives that action.
    let left = imitation::fit(
        &[(State::ZERO, Action::Left), (st(0.01, 0.0, 0.0, 0.0), Action::Left)],
        &c,
    )
    .unwrap();
    assert_eq!(left.action(&st(0.0, 0.0, 0.1, 0.0)), Action::Left);
}

// ------------------------------------------------------------------- CLI

#[test]
fn cli_simulate_json() {
    let CliRun { code, out, err } = rl_lab(&[
        "cartpole",
        "simulate",
        "--state",
        "0,0,0,0",
        "--actions",
        "RRRRRRRRRRRR",
        "--format",
        "json",
    ]);
    assert_eq!(code, 0, "{err}");
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert_eq!(v["terminated_at"], 9);
    let states = v["states"].as_array().unwrap();
    assert_eq!(states.len(), 10, "the initial state and one per step taken");
    let s = |k: usize| -> [f64; 4] { std::array::from_fn(|i| states[k][i].as_f64().unwrap()) };
    assert_eq!(s(0), [0.0; 4]);
    close(State::from_array(s(1)), [0.0, 0.195122, 0.0, -0.292683], 1e-6);

    let CliRun { code, out, err: _ } = rl_lab(&[
        "cartpole",
        "simulate",
        "--state",
        "0,0,0,0",
        "--actions",
        "RRRRRRRRRRRR",
        "--integrator",
        "semi-implicit",
        "--format",
        "json",
    ]);
    assert_eq!(code, 0);
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert_eq!(v["terminated_at"], 8);
    let first: Vec<f64> = v["states"][1]
        .as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_f64().unwrap())
        .collect();
    close(
        State::from_array([first[0], first[1], first[2], first[3]]),
        [0.003902, 0.195122, -0.005854, -0.292683],
        1e-6,
    );

    // A negative start and too few actions to fall: terminated_at is null.
    let CliRun { code, out, err } = rl_lab(&[
        "cartpole",
        "simulate",
        "--state",
        "-0.5,0.1,-0.02,0",
        "--actions",
        "LR",
        "--format",
        "json",
    ]);
    assert_eq!(code, 0, "{err}");
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert!(v["terminated_at"].is_null());
    assert_eq!(v["states"].as_array().unwrap().len(), 3);
    assert_eq!(v["states"][0][0], -0.5);
}

#[test]
fn cli_train_json_is_deterministic() {
    let args = [
        "cartpole",
        "train",
        "--learner",
        "finite-difference",
        "--episodes",
        "300",
        "--seed",
        "7",
        "--format",
        "json",
    ];
    let CliRun { code, out: a, err } = rl_lab(&args);
    assert_eq!(code, 0, "{err}");
    let CliRun {
        code: _,
        out: b,
        err: _,
    } = rl_lab(&args);
    assert_eq!(a, b);
    let v: serde_json::Value = serde_json::from_str(&a).unwrap();
    assert_eq!(v["episode_lengths"].as_array().unwrap().len(), 300);
    assert_eq!(v["evaluation"]["episodes"], 100);
    let mean = v["evaluation"]["mean_length"].as_f64().unwrap();
    let min = v["evaluation"]["min_length"].as_u64().unwrap();
    assert!(min as f64 <= mean && mean <= 500.0);

    // It matches the library run of the same seed.
    let mut l = AnyLearner::new(LearnerKind::FiniteDifference, Params::default()).unwrap();
    let lengths = l.train_episodes(300, &mut LabRng::new(7));
    let eval = l.evaluate(100, &mut LabRng::new(7 ^ EVALUATION_SEED_SALT));
    let cli_lengths: Vec<usize> = v["episode_lengths"]
        .as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_u64().unwrap() as usize)
        .collect();
    assert_eq!(cli_lengths, lengths);
    assert_eq!(min as usize, eval.min_length);

    for learner in ["boxes", "reinforce"] {
        let args = [
            "cartpole",
            "train",
            "--learner",
            learner,
            "--episodes",
            "50",
            "--seed",
            "3",
            "--format",
            "json",
        ];
        let CliRun { code, out: a, err } = rl_lab(&args);
        assert_eq!(code, 0, "{err}");
        assert_eq!(a, rl_lab(&args).out, "{learner}");
        let other = rl_lab(&[
            "cartpole",
            "train",
            "--learner",
            learner,
            "--episodes",
            "50",
            "--seed",
            "4",
            "--format",
            "json",
        ])
        .out;
        assert_ne!(a, other, "{learner}: another seed");
    }
}

#[test]
fn cli_train_table_for_humans() {
    let CliRun { code, out, err } = rl_lab(&["cartpole", "train", "--learner", "reinforce", "--episodes", "20"]);
    assert_eq!(code, 0, "{err}");
    assert!(out.contains("reinforce learner, seed 0, 20 training episodes"), "{out}");
    assert!(out.contains("greedy policy on 100 evaluation episodes"), "{out}");
}

#[test]
fn cli_errors_are_one_line_without_a_panic() {
    let cases: [(&[&str], &str); 5] = [
        (
            &["cartpole", "simulate", "--actions", "RRXL"],
            "`X` (action 3) is not L or R",
        ),
        (
            &["cartpole", "simulate", "--state", "0,0,0", "--actions", "R"],
            "--state needs 4 comma-separated numbers",
        ),
        (
            &["cartpole", "simulate", "--state", "0,0,abc,0", "--actions", "R"],
            "`abc` is not a finite number",
        ),
        (
            &["cartpole", "simulate", "--state", "3,0,0,0", "--actions", "R"],
            "already outside",
        ),
        (
            &["cartpole", "train", "--learner", "boxes", "--max-steps", "0"],
            "max_steps must lie in",
        ),
    ];
    for (args, message) in cases {
        let CliRun { code, out, err } = rl_lab(args);
        assert_ne!(code, 0, "{args:?}");
        assert!(out.is_empty(), "{args:?}: {out}");
        assert_eq!(err.lines().count(), 1, "{args:?}: {err}");
        assert!(
            err.starts_with("rl-lab: error: ") && err.contains(message),
            "{args:?}: {err}"
        );
        assert!(!err.contains("panicked"));
    }
}

/// #17 item 16: BOXES by default trains until its greedy policy balances,
/// as the Cart-pole tab does (seed 11's policy after a fixed 10 000 episodes
/// had a mean of 430), and seed 0 takes the page's 5 610 episodes.
#[test]
fn cli_boxes_trains_until_solved_by_default() {
    for (seed, episodes) in [("11", None), ("0", Some(5610))] {
        let CliRun { code, out, err } = rl_lab(&[
            "cartpole",
            "train",
            "--learner",
            "boxes",
            "--seed",
            seed,
            "--format",
            "json",
        ]);
        assert_eq!(code, 0, "{err}");
        let v: serde_json::Value = serde_json::from_str(&out).unwrap();
        let mean = v["evaluation"]["mean_length"].as_f64().unwrap();
        assert!(mean >= 475.0, "seed {seed}: mean {mean}");
        let n = v["episode_lengths"].as_array().unwrap().len();
        assert!(
            n <= 20_000 && n.is_multiple_of(10),
            "seed {seed}: {n} episodes, in chunks of 10"
        );
        if let Some(want) = episodes {
            assert_eq!(n, want, "seed {seed}: the same run as the page");
        }
    }
    // --episodes N without --until-solved trains exactly N.
    let out = rl_lab(&[
        "cartpole",
        "train",
        "--learner",
        "boxes",
        "--episodes",
        "30",
        "--format",
        "json",
    ])
    .out;
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert_eq!(v["episode_lengths"].as_array().unwrap().len(), 30);
}
