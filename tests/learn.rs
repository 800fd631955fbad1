//! The learners against value iteration's answers and the textbooks'
//! results, with fixed seeds (every run here is reproducible, so these
//! either always pass or always fail on a given build).

mod common;

use common::{rl_lab, CliRun};

use rl_lab::gridworld::{layout, presets, Action, Gridworld};
use rl_lab::learn::{
    optimal_policy, Agent, Config, ControlKind, ControlLearner, EpsilonSchedule, Exploration, ExplorationFunction,
    FixedPolicy, GridLearner, LearnError, LearningRate, Method, Start, StepRecord, TraceKind, Traces, Transition,
    Update,
};
use rl_lab::mdp::Model;
use rl_lab::solve::{self, value_iteration, Stopping, SweepMode};

fn preset(id: &str) -> Gridworld {
    presets::find(id).unwrap_or_else(|| panic!("no preset {id}")).layout()
}

/// Value iteration's U* of a layout, to 1e-12.
fn truth(g: &Gridworld) -> Vec<f64> {
    let s = value_iteration::solve(
        &g.model(),
        SweepMode::Synchronous,
        &Stopping {
            tolerance: 1e-12,
            max_sweeps: 100_000,
        },
    );
    assert!(s.converged());
    s.utility
}

fn open_cells(g: &Gridworld) -> Vec<usize> {
    let m = g.model();
    (0..m.num_states()).filter(|&s| m.is_open(s)).collect()
}

fn rms(a: &[f64], b: &[f64], over: &[usize]) -> f64 {
    (over.iter().map(|&s| (a[s] - b[s]).powi(2)).sum::<f64>() / over.len() as f64).sqrt()
}

fn epsilon(start: f64, end: f64, episodes: usize) -> Exploration {
    Exploration::EpsilonGreedy(EpsilonSchedule { start, end, episodes })
}

/// The cells the greedy policy visits from `from` until a terminal (at
/// most 100 moves; deterministic moves).
fn greedy_path(g: &Gridworld, agent: &Agent, from: (usize, usize)) -> Vec<(usize, usize)> {
    let policy = agent.greedy_policy();
    let mut at = from;
    let mut path = vec![at];
    for _ in 0..100 {
        let Some(a) = policy[g.index(at.0, at.1)] else { break };
        at = g.destination(at.0, at.1, a);
        path.push(at);
    }
    path
}

// ---------------------------------------------------------------- Q-learning

/// Q-learning from the start cell with ε-greedy exploration (ε from 1 to 0.5
/// over the first 2000 episodes) and α(N) = 10/(10 + N) learns value
/// iteration's optimal policy (AIMA Figure 17.2) at all nine non-terminal
/// cells within 150,000 episodes (about 2 million steps), for each of seeds
/// 1, 2 and 3. Two cells are near ties (Q gaps ≈ 0.019 at (1,2) and (2,2)), so
/// the policy there settles only once α is small (with ε ending at 0.2
/// instead, some seeds still had a wrong cell at 100,000 episodes).
#[test]
fn q_learning_learns_the_optimal_policy_of_aima_4x3() {
    const EPISODES: usize = 150_000;
    let g = preset("aima-4x3");
    let m = g.model();
    let u = truth(&g);
    let optimal = solve::greedy(&m, &u);
    let start = g.index(2, 0);
    let q_star = m.q_all(start, &u);
    for seed in 1..=3 {
        let mut c = Config::new(Method::QLearning);
        c.learning_rate = LearningRate::Decay { c: 10.0, d: 10.0 };
        c.exploration = epsilon(1.0, 0.5, 2000);
        c.seed = seed;
        let mut agent = Agent::new(&g, c).unwrap();
        agent.run_episodes(EPISODES);
        let policy = agent.greedy_policy();
        for s in open_cells(&g) {
            assert_eq!(
                policy[s].map(Action::index),
                optimal.action[s],
                "seed {seed}: cell {:?}, Q = {:?}, Q* = {:?}",
                g.position(s),
                agent.q_values()[s],
                m.q_all(s, &u)
            );
        }
        let q = agent.q_values()[start].unwrap();
        for a in 0..4 {
            assert!(
                (q[a] - q_star[a]).abs() < 0.05,
                "seed {seed}: Q(start, {}) = {} vs Q* = {}",
                Action::from_index(a),
                q[a],
                q_star[a]
            );
        }
        // U(start) = max_a Q: the figure's 0.705.
        assert!((agent.utility()[start] - 0.705).abs() < 0.05);
        assert_eq!(agent.returns().len(), EPISODES);
    }
}

#[test]
fn the_exploration_function_tries_every_action_n_e_times() {
    let g = preset("aima-4x3");
    let mut c = Config::new(Method::QLearning);
    c.exploration = Exploration::Function(ExplorationFunction { r_plus: 2.0, n_e: 5 });
    c.seed = 4;
    let mut agent = Agent::new(&g, c).unwrap();
    agent.run_episodes(2000);
    let n = agent.visits();
    let mut visited = 0;
    for s in open_cells(&g) {
        if n[s].iter().sum::<u64>() > 0 {
            visited += 1;
            assert!(n[s].iter().all(|&k| k >= 5), "{:?}: {:?}", g.position(s), n[s]);
        }
    }
    assert_eq!(visited, 9, "every open cell is reachable from the start");
    // Once everything is tried, acting is greedy: the last episodes do well.
    let tail = &agent.returns()[1900..];
    assert!(tail.iter().sum::<f64>() / 100.0 > 0.5);
}

// ---------------------------------------------------------------- TD

/// TD(0) following the optimal policy, from random open cells (the layout's
/// start never reaches (2,2) and (2,3) under π*), with α(N) = 10/(10 + N):
/// the RMS error over the nine open cells is below 0.05 after 5000 episodes
/// (measured 0.010–0.025 for seeds 1–3).
#[test]
fn td_zero_with_the_optimal_policy_approaches_the_true_utilities() {
    let g = preset("aima-4x3");
    let u = truth(&g);
    let open = open_cells(&g);
    for seed in 1..=3 {
        let mut c = Config::new(Method::Td {
            policy: optimal_policy(&g),
        });
        c.learning_rate = LearningRate::Decay { c: 10.0, d: 10.0 };
        c.start = Start::RandomOpen;
        c.seed = seed;
        let mut agent = Agent::new(&g, c).unwrap();
        agent.run_episodes(5000);
        let err = rms(&agent.utility(), &u, &open);
        assert!(err < 0.05, "seed {seed}: RMS {err}");
        // Terminals carry U(t) = R(t), as in value iteration.
        assert_eq!(agent.utility()[g.index(0, 3)], 1.0);
        assert_eq!(agent.utility()[g.index(1, 3)], -1.0);
    }
}

#[test]
fn td_from_the_start_cell_only_learns_what_the_policy_visits() {
    let g = preset("aima-4x3");
    let u = truth(&g);
    let mut c = Config::new(Method::Td {
        policy: optimal_policy(&g),
    });
    c.learning_rate = LearningRate::Decay { c: 10.0, d: 10.0 };
    let mut agent = Agent::new(&g, c).unwrap();
    agent.run_episodes(2000);
    let n = agent.state_visits();
    assert_eq!(n[g.index(2, 2)], 0);
    assert_eq!(n[g.index(2, 3)], 0);
    let on_path: Vec<usize> = [(2, 0), (1, 0), (0, 0), (0, 1), (0, 2)]
        .iter()
        .map(|&(r, c)| g.index(r, c))
        .collect();
    assert!(rms(&agent.utility(), &u, &on_path) < 0.05);
}

/// Sutton & Barto Figure 4.1: the random policy's values on the 4 × 4 grid
/// (0 −14 −20 −22 / …), learned by TD(0) from random starts.
#[test]
fn td_learns_the_random_policy_values_of_sutton_barto_4x4() {
    let g = preset("sutton-barto-4x4");
    let exact = solve::evaluate_exact(&g.model(), &solve::Policy::UniformRandom).unwrap();
    let mut c = Config::new(Method::Td {
        policy: FixedPolicy::UniformRandom,
    });
    c.learning_rate = LearningRate::Decay { c: 30.0, d: 30.0 };
    c.seed = 2;
    let mut agent = Agent::new(&g, c).unwrap();
    agent.run_episodes(20_000);
    let err = rms(&agent.utility(), &exact, &open_cells(&g));
    assert!(err < 1.0, "RMS {err} (values range to −22)");
}

#[test]
fn td_lambda_zero_is_td_zero_and_td_lambda_also_converges() {
    let g = preset("aima-4x3");
    let base = |traces: Option<Traces>| {
        let mut c = Config::new(Method::Td {
            policy: optimal_policy(&g),
        });
        c.learning_rate = LearningRate::Decay { c: 10.0, d: 10.0 };
        c.start = Start::RandomOpen;
        c.traces = traces;
        c.seed = 9;
        Agent::new(&g, c).unwrap()
    };
    let mut plain = base(None);
    let mut zero = base(Some(Traces {
        lambda: 0.0,
        kind: TraceKind::Accumulating,
    }));
    for _ in 0..5000 {
        assert_eq!(plain.step(), zero.step());
    }
    assert_eq!(plain.utility(), zero.utility());
    let u = truth(&g);
    for kind in [TraceKind::Accumulating, TraceKind::Replacing] {
        let mut lambda = base(Some(Traces { lambda: 0.7, kind }));
        lambda.run_episodes(5000);
        let err = rms(&lambda.utility(), &u, &open_cells(&g));
        assert!(err < 0.05, "{kind:?}: RMS {err}");
        // The traces are readable mid-episode: the state just left has e = 1
        // (replacing) or at least 1 (accumulating).
        let r = loop {
            let r = lambda.step();
            if r.end.is_none() && r.transition.next != r.transition.state {
                break r;
            }
        };
        let e = lambda.state_traces().unwrap();
        let left = e[r.transition.state];
        assert!((left - 0.7).abs() < 1e-12 || left >= 0.7, "{kind:?}: e(s) = {left}");
    }
}

// ---------------------------------------------------------------- ADP

/// ADP with the exploration function (R⁺ = 2, N_e = 5): every P̂(·|s,a)
/// counted at least 1000 times is within 0.05 of the true P, and P̂ never
/// puts weight on an s' the true P cannot reach.
#[test]
fn adp_p_hat_converges_to_the_true_p() {
    let g = preset("aima-4x3");
    let u = truth(&g);
    let mut c = Config::new(Method::Adp { policy: None });
    c.exploration = Exploration::Function(ExplorationFunction { r_plus: 2.0, n_e: 5 });
    c.seed = 1;
    let mut agent = Agent::new(&g, c).unwrap();
    agent.run_episodes(3000);
    let env = agent.env();
    let mut checked = 0;
    for s in open_cells(&g) {
        for a in Action::ALL {
            let p_hat = agent.p_hat(s, a).unwrap();
            let p = env.true_p(s, a).unwrap();
            for (next, _) in &p_hat {
                assert!(p.iter().any(|(n, _)| n == next), "impossible s' {next} from {s} {a}");
            }
            if agent.visits()[s][a.index()] < 1000 {
                continue;
            }
            checked += 1;
            for (next, want) in p {
                let got = p_hat.iter().find(|x| x.0 == next).map_or(0.0, |x| x.1);
                assert!(
                    (got - want).abs() < 0.05,
                    "{:?} {a} → {next}: {got} vs {want}",
                    g.position(s)
                );
            }
        }
    }
    assert!(checked >= 4, "only {checked} pairs were visited 1000 times");
    // The learned model's U at the start is value iteration's to 0.05.
    let start = g.index(2, 0);
    assert!(
        (agent.utility()[start] - u[start]).abs() < 0.05,
        "{}",
        agent.utility()[start]
    );
    let GridLearner::Adp(adp) = agent.learner() else {
        panic!()
    };
    assert!(adp.last_solve().unwrap().convergence == solve::Convergence::Converged);
}

/// Passive ADP fed by hand (a student driving the agent): the counts give
/// P̂ exactly, and the solve after a terminal uses them.
#[test]
fn adp_and_td_learn_from_supplied_transitions() {
    let g = layout::parse("gamma: 0.5\nnoise: 0\n. S +10\n").unwrap();
    let mut adp = Agent::new(
        &g,
        Config::new(Method::Adp {
            policy: Some(FixedPolicy::Deterministic(vec![
                Some(Action::Right),
                Some(Action::Right),
                None,
            ])),
        }),
    )
    .unwrap();
    let env = adp.env().clone();
    let to_goal = env.transition_to(1, Action::Right, 2).unwrap();
    assert_eq!(
        (to_goal.reward, to_goal.done, to_goal.terminal_reward),
        (0.0, true, 10.0)
    );
    // Made-up experience: Right from the middle 3 times to the goal, once back left.
    for _ in 0..3 {
        adp.observe(&to_goal).unwrap();
    }
    let back = Transition {
        state: 1,
        action: Action::Right,
        reward: 0.0,
        next: 0,
        done: false,
        terminal_reward: 0.0,
    };
    let r = adp.observe(&back).unwrap();
    assert_eq!(
        r.update,
        Update::Model {
            count: 4,
            count_next: 1,
            p_hat: 0.25
        }
    );
    assert_eq!(adp.p_hat(1, Action::Right).unwrap(), vec![(2, 0.75), (0, 0.25)]);
    adp.solve_model();
    // U(1) = 0.75 · γ · 10 + 0.25 · γ · U(0), U(0) = 0 (nothing seen from 0).
    assert!((adp.utility()[1] - 3.75).abs() < 1e-9, "{}", adp.utility()[1]);
    assert_eq!(
        adp.returns().len(),
        0,
        "supplied transitions are not the agent's episodes"
    );

    // TD with α = 1/N averages the targets r + γ U(t) it is given.
    let mut td = Agent::new(
        &g,
        Config {
            learning_rate: LearningRate::InverseCount,
            ..Config::new(Method::Td {
                policy: FixedPolicy::UniformRandom,
            })
        },
    )
    .unwrap();
    let targets: Vec<f64> = [1.0, 4.0, -2.0, 7.0]
        .iter()
        .map(|&r| {
            let tr = Transition { reward: r, ..to_goal };
            let rec = td.observe(&tr).unwrap();
            let Update::Value {
                target, alpha, count, ..
            } = rec.update
            else {
                panic!()
            };
            assert_eq!(alpha, 1.0 / count as f64);
            target
        })
        .collect();
    assert_eq!(targets, vec![6.0, 9.0, 3.0, 12.0]);
    assert!((td.utility()[1] - 7.5).abs() < 1e-12, "{}", td.utility()[1]);

    // Bad input is an error, not a panic.
    assert!(matches!(
        td.observe(&Transition { state: 99, ..to_goal }),
        Err(LearnError::StateOutOfRange { .. })
    ));
    assert!(matches!(
        td.observe(&Transition { state: 2, ..to_goal }),
        Err(LearnError::NotOpen(_))
    ));
    assert!(matches!(
        td.observe(&Transition {
            reward: f64::NAN,
            ..to_goal
        }),
        Err(LearnError::Reward(_))
    ));
    assert!(matches!(
        env.transition_to(1, Action::Right, 0),
        Err(LearnError::Impossible { .. })
    ));
}

#[test]
fn driving_by_hand() {
    let g = preset("aima-4x3");
    let mut q = Agent::new(&g, Config::new(Method::QLearning)).unwrap();
    let r = q.step_with(Action::Up).unwrap();
    assert_eq!((r.transition.state, r.transition.action), (g.index(2, 0), Action::Up));
    assert!(!r.explored);
    let mut sarsa = Agent::new(&g, Config::new(Method::Sarsa)).unwrap();
    assert!(matches!(
        sarsa.step_with(Action::Up),
        Err(LearnError::NotByHand("SARSA"))
    ));
    let mut watkins = Agent::new(
        &g,
        Config {
            traces: Some(Traces {
                lambda: 0.5,
                kind: TraceKind::Replacing,
            }),
            ..Config::new(Method::QLearning)
        },
    )
    .unwrap();
    assert!(matches!(watkins.step_with(Action::Up), Err(LearnError::NotByHand(_))));
}

// ---------------------------------------------------------------- cliff walking

/// Sutton & Barto, Example 6.6, with ε = 0.1, α = 0.5, γ = 1 and 500
/// episodes, over seeds 0–9. This preset ends the episode at a cliff cell
/// (−100) where the book sends the agent back to the start; the textbook
/// contrast survives: Q-learning's greedy path runs along the edge (the
/// optimal 13 steps) for every seed; SARSA's reaches the goal without
/// touching the edge for 8 of the 10 (seed 3's path touches one edge cell,
/// seed 6's greedy path still loops short of the goal); and SARSA's online
/// return is the better one, as in the book's figure.
#[test]
fn cliff_walking_sarsa_keeps_off_the_edge_and_q_learning_walks_it() {
    let g = preset("cliff-walking");
    let above_cliff = |&(r, c): &(usize, usize)| r == 2 && (1..=10).contains(&c);
    let goal = (3, 11);
    let mut edge_path: Vec<(usize, usize)> = vec![(3, 0)];
    edge_path.extend((0..12).map(|c| (2, c)));
    edge_path.push(goal);
    let mut sarsa_safe = 0;
    let mut online = [0.0f64; 2];
    for seed in 0..10 {
        for (k, method) in [Method::Sarsa, Method::QLearning].into_iter().enumerate() {
            let mut c = Config::new(method.clone());
            c.learning_rate = LearningRate::Constant { alpha: 0.5 };
            c.exploration = Exploration::EpsilonGreedy(EpsilonSchedule::constant(0.1));
            c.seed = seed;
            let mut agent = Agent::new(&g, c).unwrap();
            agent.run_episodes(500);
            online[k] += agent.returns()[400..].iter().sum::<f64>() / 100.0;
            let path = greedy_path(&g, &agent, (3, 0));
            match method {
                Method::QLearning => assert_eq!(path, edge_path, "seed {seed}"),
                _ => {
                    if path.last() == Some(&goal) && !path.iter().any(above_cliff) {
                        sarsa_safe += 1;
                    }
                }
            }
        }
    }
    assert!(sarsa_safe >= 8, "SARSA kept off the edge for {sarsa_safe} of 10 seeds");
    let (sarsa, q) = (online[0] / 10.0, online[1] / 10.0);
    assert!(
        sarsa > q + 5.0,
        "mean return of episodes 400–499: SARSA {sarsa}, Q-learning {q}"
    );
}

#[test]
fn dyna_q_learns_the_cliff_faster_than_q_learning() {
    let g = preset("cliff-walking");
    let mut total = [0.0f64; 2];
    for seed in 0..5 {
        for (k, method) in [Method::DynaQ { planning_steps: 10 }, Method::QLearning]
            .into_iter()
            .enumerate()
        {
            let mut c = Config::new(method);
            c.learning_rate = LearningRate::Constant { alpha: 0.5 };
            c.exploration = Exploration::EpsilonGreedy(EpsilonSchedule::constant(0.1));
            c.seed = seed;
            let mut agent = Agent::new(&g, c).unwrap();
            total[k] += agent.run_episodes(30).iter().sum::<f64>();
        }
    }
    assert!(
        total[0] > total[1],
        "return over the first 30 episodes: Dyna-Q {} vs Q-learning {}",
        total[0],
        total[1]
    );
    // Dyna's model is deterministic here, and P̂ says so.
    let mut c = Config::new(Method::DynaQ { planning_steps: 3 });
    c.seed = 1;
    let mut agent = Agent::new(&g, c).unwrap();
    agent.run_episodes(20);
    let s = g.index(3, 0);
    assert_eq!(agent.p_hat(s, Action::Up).unwrap(), vec![(g.index(2, 0), 1.0)]);
    assert!(agent.step().planning_updates == 3);
}

#[test]
fn watkins_traces_are_cut_after_an_exploratory_action() {
    let traces = Some(Traces {
        lambda: 0.9,
        kind: TraceKind::Accumulating,
    });
    let mut q = ControlLearner::new(
        ControlKind::QLearning,
        3,
        1.0,
        LearningRate::Constant { alpha: 0.5 },
        traces,
        0.0,
    );
    let tr = |s, a, r, next| Transition {
        state: s,
        action: a,
        reward: r,
        next,
        done: false,
        terminal_reward: 0.0,
    };
    // Make Right the greedy action in state 1.
    q.observe(&tr(1, Action::Right, 1.0, 2), Some(1));
    assert!(q.q()[1][1] > 0.0);
    q.end_episode();
    // 0 → 1 with a' = Right (greedy): the trace of (0, Up) decays to γλ.
    q.observe(&tr(0, Action::Up, 0.0, 1), Some(Action::Right.index()));
    assert!((q.traces().unwrap()[0] - 0.9).abs() < 1e-12);
    // 1 → 1 with a' = Left (not greedy): every trace is cut.
    q.observe(&tr(1, Action::Right, 0.0, 1), Some(Action::Left.index()));
    assert!(q.traces().unwrap().iter().all(|&e| e == 0.0));
    // SARSA(λ) keeps decaying whatever a' is.
    let mut s = ControlLearner::new(
        ControlKind::Sarsa,
        3,
        1.0,
        LearningRate::Constant { alpha: 0.5 },
        traces,
        0.0,
    );
    s.observe(&tr(0, Action::Up, 0.0, 1), Some(3));
    s.observe(&tr(1, Action::Left, 0.0, 1), Some(3));
    assert!((s.traces().unwrap()[0] - 0.81).abs() < 1e-12);
}

// ---------------------------------------------------------------- records, returns, determinism

fn configs(g: &Gridworld) -> Vec<Config> {
    let traces = Some(Traces {
        lambda: 0.8,
        kind: TraceKind::Replacing,
    });
    let mut out = vec![
        Config::new(Method::Td {
            policy: optimal_policy(g),
        }),
        Config::new(Method::QLearning),
        Config::new(Method::Sarsa),
        Config::new(Method::DynaQ { planning_steps: 4 }),
        Config::new(Method::Adp { policy: None }),
        Config {
            traces,
            ..Config::new(Method::Sarsa)
        },
        Config {
            traces,
            ..Config::new(Method::QLearning)
        },
        Config {
            exploration: Exploration::Function(ExplorationFunction { r_plus: 2.0, n_e: 5 }),
            ..Config::new(Method::Adp { policy: None })
        },
    ];
    for (i, c) in out.iter_mut().enumerate() {
        c.seed = 1000 + i as u64;
        c.start = Start::RandomOpen;
    }
    out
}

#[test]
fn same_seed_same_run_step_for_step() {
    let g = preset("aima-4x3");
    for c in configs(&g) {
        let mut a = Agent::new(&g, c.clone()).unwrap();
        let mut b = Agent::new(&g, c.clone()).unwrap();
        let ra: Vec<StepRecord> = (0..3000).map(|_| a.step()).collect();
        let rb: Vec<StepRecord> = (0..3000).map(|_| b.step()).collect();
        assert_eq!(ra, rb, "{}", c.method.name());
        // A clone taken mid-run replays the rest.
        let mut fork = a.clone();
        assert_eq!(
            (0..500).map(|_| a.step()).collect::<Vec<_>>(),
            (0..500).map(|_| fork.step()).collect::<Vec<_>>()
        );
        // Another seed gives another run.
        let mut other = Agent::new(
            &g,
            Config {
                seed: c.seed + 1,
                ..c.clone()
            },
        )
        .unwrap();
        let ro: Vec<StepRecord> = (0..3000).map(|_| other.step()).collect();
        assert_ne!(ra, ro, "{}", c.method.name());
        // Chunks of steps give the same episodes as whole episodes.
        let mut whole = Agent::new(&g, c.clone()).unwrap();
        whole.run_episodes(200);
        let mut chunked = Agent::new(&g, c.clone()).unwrap();
        while chunked.episodes() < 200 {
            chunked.run_steps(37);
        }
        assert_eq!(whole.returns(), &chunked.returns()[..200], "{}", c.method.name());
    }
}

#[test]
fn records_explain_each_update_and_returns_add_up() {
    let g = preset("aima-4x3");
    let gamma = 0.9;
    let g = g
        .with_params(rl_lab::gridworld::Params {
            discount: gamma,
            ..*g.params()
        })
        .unwrap();
    for c in configs(&g) {
        let mut agent = Agent::new(&g, c.clone()).unwrap();
        for _ in 0..50 {
            let mut g_sum = 0.0;
            let mut power = 1.0;
            let end = loop {
                let r = agent.step();
                let tr = r.transition;
                assert_eq!(tr.reward, -0.04, "state convention: r = R(s)");
                assert_eq!(
                    tr.terminal_reward,
                    if tr.done {
                        agent.env().terminal_value(tr.next)
                    } else {
                        0.0
                    }
                );
                g_sum += power * (tr.reward + if tr.done { gamma * tr.terminal_reward } else { 0.0 });
                power *= gamma;
                match r.update {
                    Update::Value {
                        target,
                        old,
                        new,
                        alpha,
                        ..
                    } => {
                        assert!(target.is_finite() && alpha > 0.0 && alpha <= 1.0);
                        if c.traces.is_none() {
                            assert!((new - (old + alpha * (target - old))).abs() < 1e-12);
                        }
                    }
                    Update::Model {
                        count,
                        count_next,
                        p_hat,
                    } => {
                        assert_eq!(p_hat, count_next as f64 / count as f64);
                    }
                }
                if let Some(end) = r.end {
                    break end;
                }
            };
            assert!((end.return_ - g_sum).abs() < 1e-12, "{}", c.method.name());
            assert_eq!(*agent.returns().last().unwrap(), end.return_);
        }
    }
}

#[test]
fn schedules_behave_as_documented() {
    assert_eq!(LearningRate::Constant { alpha: 0.3 }.alpha(7), 0.3);
    assert_eq!(LearningRate::InverseCount.alpha(1), 1.0);
    assert_eq!(LearningRate::InverseCount.alpha(4), 0.25);
    assert_eq!(LearningRate::Decay { c: 10.0, d: 10.0 }.alpha(10), 0.5);
    assert_eq!(
        LearningRate::Decay { c: 60.0, d: 60.0 }.alpha(0),
        60.0 / 61.0,
        "N = 0 is read as 1"
    );
    let e = EpsilonSchedule {
        start: 1.0,
        end: 0.2,
        episodes: 10,
    };
    let eps: Vec<f64> = [0, 5, 10, 11, 1000].iter().map(|&k| e.epsilon(k)).collect();
    assert!((eps[0] - 1.0).abs() < 1e-12 && (eps[1] - 0.6).abs() < 1e-12);
    assert_eq!(&eps[2..], &[0.2, 0.2, 0.2]);
    assert_eq!(EpsilonSchedule::constant(0.1).epsilon(0), 0.1);

    // The agent uses ε_k in episode k; α(N) in the records follows the counts.
    let g = preset("aima-4x3");
    let mut c = Config::new(Method::QLearning);
    c.exploration = epsilon(1.0, 0.0, 4);
    c.learning_rate = LearningRate::Decay { c: 2.0, d: 2.0 };
    let mut agent = Agent::new(&g, c).unwrap();
    let mut explored = [0usize; 6];
    let mut steps = [0usize; 6];
    let mut seen = std::collections::HashMap::new();
    while agent.episodes() < 6 {
        let r = agent.step();
        let k = r.episode;
        assert!((r.epsilon - e_k(k)).abs() < 1e-12, "episode {k}: ε = {}", r.epsilon);
        explored[k] += r.explored as usize;
        steps[k] += 1;
        let n = seen.entry((r.transition.state, r.transition.action)).or_insert(0u64);
        *n += 1;
        let Update::Value { alpha, count, .. } = r.update else {
            panic!()
        };
        assert_eq!(count, *n);
        assert_eq!(alpha, 2.0 / (2.0 + *n as f64));
    }
    assert_eq!(explored[0], steps[0], "ε = 1 explores every step");
    assert_eq!(explored[4] + explored[5], 0, "ε = 0 never explores");

    fn e_k(k: usize) -> f64 {
        if k >= 4 {
            0.0
        } else {
            1.0 - k as f64 / 4.0
        }
    }
}

#[test]
fn bad_configs_are_errors() {
    let g = preset("aima-4x3");
    let bad = |c: Config| Agent::new(&g, c).err();
    let q = || Config::new(Method::QLearning);
    assert_eq!(
        bad(Config {
            learning_rate: LearningRate::Constant { alpha: 0.0 },
            ..q()
        }),
        Some(LearnError::Alpha(0.0))
    );
    assert_eq!(bad(Config { step_cap: 0, ..q() }), Some(LearnError::StepCap));
    assert_eq!(
        bad(Config {
            exploration: epsilon(1.5, 0.1, 3),
            ..q()
        }),
        Some(LearnError::Epsilon {
            which: "start",
            value: 1.5
        })
    );
    assert!(matches!(
        bad(Config {
            traces: Some(Traces {
                lambda: 0.5,
                kind: TraceKind::Accumulating
            }),
            ..Config::new(Method::DynaQ { planning_steps: 1 })
        }),
        Some(LearnError::Traces("dyna-q"))
    ));
    assert_eq!(
        bad(Config::new(Method::Td {
            policy: FixedPolicy::Deterministic(vec![Some(Action::Up); 3])
        })),
        Some(LearnError::PolicyShape { got: 3, expected: 12 })
    );
    let mut holes = vec![Some(Action::Up); 12];
    holes[g.index(2, 1)] = None;
    assert_eq!(
        bad(Config::new(Method::Td {
            policy: FixedPolicy::Deterministic(holes)
        })),
        Some(LearnError::PolicyMissing((2, 1)))
    );
}

#[test]
fn report_has_the_solve_shape() {
    let g = preset("aima-4x3");
    let mut agent = Agent::new(&g, Config::new(Method::QLearning)).unwrap();
    agent.run_episodes(300);
    let r = agent.report();
    assert_eq!((r.rows, r.cols, r.sweeps), (3, 4, 300));
    assert_eq!(r.utilities[1][1], None, "wall");
    assert_eq!(r.policy[0][3], None, "terminal");
    assert!(r.q_values[0][3].is_none() && r.q_values[2][0].is_some());
    let q = r.q_values[2][0].unwrap();
    let best = q.up.max(q.right).max(q.down).max(q.left);
    assert_eq!(r.utilities[2][0], Some(best));
    assert_eq!(q.get(r.policy[2][0].unwrap()), best);
}

// ---------------------------------------------------------------- CLI

#[test]
fn cli_learn_prints_the_solve_fields_and_returns() {
    for learner in ["td", "q-learning", "sarsa", "adp", "dyna-q"] {
        let args = [
            "learn",
            "--preset",
            "aima-4x3",
            "--learner",
            learner,
            "--episodes",
            "40",
            "--seed",
            "5",
            "--format",
            "json",
        ];
        let CliRun { code, out, err } = rl_lab(&args);
        assert_eq!(code, 0, "{learner}: {err}");
        let v: serde_json::Value = serde_json::from_str(&out).unwrap();
        for field in [
            "rows",
            "cols",
            "utilities",
            "policy",
            "q_values",
            "last_change",
            "returns",
        ] {
            assert!(v.get(field).is_some(), "{learner}: no `{field}` in {out}");
        }
        // A learner does not sweep or converge as a solver does.
        for field in ["sweeps", "residual", "converged"] {
            assert!(v.get(field).is_none(), "{learner}: a meaningless `{field}` in {out}");
        }
        assert_eq!(v["returns"].as_array().unwrap().len(), 40);
        assert_eq!(v["utilities"].as_array().unwrap().len(), 3);
        assert_eq!(v["q_values"][2][0].as_object().unwrap().len(), 4);
        assert_eq!(v["policy"][1][1], serde_json::Value::Null);
        // Same seed, same output; another seed, another.
        assert_eq!(rl_lab(&args).out, out, "{learner}");
        let mut other = args;
        other[7] = "6";
        assert_ne!(rl_lab(&other).out, out, "{learner}");
    }
    let CliRun { code, out, err: _ } = rl_lab(&[
        "learn",
        "--preset",
        "cliff-walking",
        "--learner",
        "sarsa",
        "--episodes",
        "100",
        "--alpha",
        "0.5",
        "--epsilon",
        "0.1",
    ]);
    assert_eq!(code, 0);
    assert!(out.contains("sarsa, 100 episodes from seed 0"), "{out}");
    assert!(out.contains("α = 0.5, ε = 0.1"), "{out}");
    assert!(out.contains(" S "), "{out}");
    // AIMA's own schedule, α(N) = 60/(59 + N) (#17 item 16).
    let aima = rl_lab(&[
        "learn",
        "--preset",
        "aima-4x3",
        "--learner",
        "td",
        "--episodes",
        "50",
        "--alpha",
        "60/(59+N)",
    ]);
    assert_eq!(aima.code, 0, "{}", aima.err);
    assert!(aima.out.contains("α(N) = 60/(59 + N)"), "{}", aima.out);
}

#[test]
fn cli_learn_errors_are_one_line() {
    let cases: [(&[&str], &str); 6] = [
        (&["--learner", "q-learning", "--alpha", "2"], "α = 2 is out of range"),
        (
            &["--learner", "q-learning", "--alpha", "60/(50+N)"],
            "the first update would have α = 60/(50 + 1) > 1",
        ),
        (
            &["--learner", "q-learning", "--alpha", "quick"],
            "cannot read learning rate",
        ),
        (&["--learner", "sarsa", "--epsilon", "1..x"], "cannot read ε"),
        (
            &["--learner", "adp", "--lambda", "0.5"],
            "traces are not available with adp",
        ),
        (&["--learner", "td", "--step-cap", "0"], "step cap"),
    ];
    for (extra, want) in cases {
        let mut args = vec!["learn", "--preset", "aima-4x3"];
        args.extend_from_slice(extra);
        let CliRun { code, out, err } = rl_lab(&args);
        assert_ne!(code, 0, "{args:?}");
        assert!(out.is_empty(), "{args:?}: {out}");
        assert_eq!(err.lines().count(), 1, "{args:?}: {err}");
        assert!(
            err.starts_with("rl-lab: error: ") && err.contains(want),
            "{args:?}: {err}"
        );
        assert!(!err.contains("panicked"));
    }
    let CliRun { code, out: _, err } = rl_lab(&["learn", "--preset", "nope", "--learner", "td"]);
    assert_eq!(code, 1);
    assert!(err.contains("no preset `nope`"), "{err}");
    let CliRun { code, out: _, err: _ } = rl_lab(&["learn", "--preset", "aima-4x3", "--learner", "monte-carlo"]);
    assert_eq!(code, 2, "clap rejects an unknown learner");
}
