//! The lecture stepper: step, step state, back, history, run to convergence,
//! the explain records, policy iteration's phases, prioritized sweeping.

use rl_lab::gridworld::{presets, Gridworld, Params};
use rl_lab::mdp::Model;
use rl_lab::solve::lecture::{Algorithm, Lecture, Phase, StepEvent};
use rl_lab::solve::{value_iteration, Policy, Stopping, SweepMode};

fn preset(id: &str) -> Gridworld {
    presets::find(id).unwrap().layout()
}

type L = Lecture<Params>;

#[test]
fn k_steps_equal_k_synchronous_sweeps() {
    let g = preset("aima-4x3");
    let m = g.model();
    let mut l = L::new(&m, Algorithm::ValueIteration(SweepMode::Synchronous));
    for k in 1..=5 {
        l.step(&m, g.params()).unwrap();
        assert_eq!(
            l.utility(),
            value_iteration::sweeps(&m, k).utility.as_slice(),
            "k = {k}"
        );
        assert_eq!(l.sweeps(), k);
        assert_eq!(l.log().len(), k);
        assert_eq!(l.log()[k - 1].utility, l.utility());
    }
}

#[test]
fn step_state_walks_row_major_and_matches_a_sweep() {
    let g = preset("aima-4x3");
    let m = g.model();
    let mut whole = L::new(&m, Algorithm::ValueIteration(SweepMode::Synchronous));
    let mut by_state = whole.clone();
    for _ in 0..3 {
        whole.step(&m, g.params()).unwrap();
        let mut order = Vec::new();
        loop {
            assert_eq!(by_state.next_state(&m), Some(by_state.next_state(&m).unwrap()));
            match by_state.step_state(&m, g.params()) {
                StepEvent::State { state, sweep_done, .. } => {
                    order.push(state);
                    assert_eq!(by_state.last_state(), Some(state));
                    if sweep_done {
                        break;
                    }
                }
                e => panic!("{e:?}"),
            }
        }
        // Row-major, walls skipped; terminals backed up (U_1(t) = R(t)) in the state convention.
        let want: Vec<usize> = (0..12).filter(|&s| s != g.index(1, 1)).collect();
        assert_eq!(order, want);
        assert_eq!(whole.utility(), by_state.utility());
    }
}

#[test]
fn back_restores_exactly_and_stops_at_the_start() {
    let g = preset("cs188-maze");
    let m = g.model();
    let mut l = L::new(&m, Algorithm::ValueIteration(SweepMode::InPlace));
    let mut snapshots = vec![l.utility().to_vec()];
    for k in 0..6 {
        if k % 2 == 0 {
            l.step(&m, g.params()).unwrap();
        } else {
            l.step_state(&m, g.params());
        }
        snapshots.push(l.utility().to_vec());
    }
    while let Some(want) = snapshots.pop() {
        assert_eq!(l.utility(), want.as_slice());
        if snapshots.is_empty() {
            assert!(!l.back());
        } else {
            assert!(l.back());
        }
    }
    assert_eq!(l.sweeps(), 0);
    assert!(l.log().is_empty());
}

#[test]
fn run_reaches_the_fixed_point_and_stops() {
    for id in ["aima-4x3", "cs188-discount", "robot-world-adjacent"] {
        let g = preset(id);
        let m = g.model();
        let want = value_iteration::solve(&m, SweepMode::Synchronous, &Stopping::default());
        for alg in [
            Algorithm::ValueIteration(SweepMode::Synchronous),
            Algorithm::ValueIteration(SweepMode::InPlace),
            Algorithm::PolicyIteration,
            Algorithm::PrioritizedSweeping,
        ] {
            let mut l = L::new(&m, alg.clone());
            let steps = l.run(&m, g.params(), 10_000).unwrap();
            assert!(l.is_converged(), "{id} {alg:?}");
            assert!(steps < 10_000);
            for s in 0..m.num_states() {
                assert!(
                    (l.utility()[s] - want.utility[s]).abs() < 1e-4,
                    "{id} {alg:?} state {s}"
                );
            }
            // A step after convergence changes nothing that matters.
            let before = l.utility().to_vec();
            if alg == Algorithm::PrioritizedSweeping {
                assert_eq!(l.step(&m, g.params()).unwrap(), StepEvent::Converged);
                assert_eq!(l.utility(), before.as_slice());
            }
        }
    }
}

#[test]
fn explain_reproduces_every_backed_up_value() {
    // After any mix of steps, each state's explained backup gives its value.
    for mode in [SweepMode::Synchronous, SweepMode::InPlace] {
        let g = preset("aima-4x3");
        let m = g.model();
        let mut l = L::new(&m, Algorithm::ValueIteration(mode));
        for k in 0..15 {
            if k % 3 == 0 {
                l.step(&m, g.params()).unwrap();
            } else {
                l.step_state(&m, g.params());
            }
            for s in 0..m.num_states() {
                // Skip terminals and, during the first sweep, the states not yet backed up.
                let backed_up = l.sweeps() > 0 || l.last_state().is_some_and(|last| s <= last);
                if m.is_terminal(s) || !backed_up {
                    continue;
                }
                let rec = l.explain(&m, s);
                assert!(
                    (rec.value - l.utility()[s]).abs() < 1e-12,
                    "{mode:?} step {k} state {s}: {} vs {}",
                    rec.value,
                    l.utility()[s]
                );
                assert_eq!(rec.actions.len(), 4);
                let best = rec.actions.iter().map(|a| a.q).fold(f64::NEG_INFINITY, f64::max);
                assert_eq!(best, rec.value);
            }
        }
    }
}

#[test]
fn policy_iteration_alternates_and_reports_changes() {
    let g = preset("aima-4x3");
    let m = g.model();
    let mut l = L::new(&m, Algorithm::PolicyIteration);
    assert_eq!(l.phase(), Phase::Evaluate);
    assert_eq!(l.step(&m, g.params()).unwrap(), StepEvent::Evaluated);
    assert_eq!(l.phase(), Phase::Improve);
    let mut improvements = 0;
    loop {
        match l.step(&m, g.params()).unwrap() {
            StepEvent::Improved { changed } => {
                improvements += 1;
                assert_eq!(changed, l.changed());
                assert!(changed.iter().all(|&s| !m.is_terminal(s)));
                if changed.is_empty() {
                    break;
                }
            }
            StepEvent::Evaluated => {}
            e => panic!("{e:?}"),
        }
        assert!(improvements < 20);
    }
    assert!(l.is_converged());
    assert!((l.utility()[g.index(2, 0)] - 0.7053).abs() < 1e-3);
    assert!(l.log().iter().any(|e| e.label == "evaluate"));
    assert!(l.log().iter().any(|e| e.label.starts_with("improve")));
}

#[test]
fn policy_evaluation_of_the_random_policy_matches_sutton_barto() {
    let g = preset("sutton-barto-4x4");
    let m = g.model();
    let mut l = L::new(&m, Algorithm::PolicyEvaluation(Policy::UniformRandom));
    l.run(&m, g.params(), 10_000).unwrap();
    assert!((l.utility()[1] + 14.0).abs() < 1e-3);
    assert!((l.utility()[3] + 22.0).abs() < 1e-3);
    // k = 1 of Figure 4.1: every non-terminal at -1.
    let mut one = L::new(&m, Algorithm::PolicyEvaluation(Policy::UniformRandom));
    one.step(&m, g.params()).unwrap();
    assert!((1..15).all(|s| one.utility()[s] == -1.0));
    // k = 2: -1.75 next to a terminal, -2 elsewhere.
    one.step(&m, g.params()).unwrap();
    assert_eq!(one.utility()[1], -1.75);
    assert_eq!(one.utility()[2], -2.0);
}

#[test]
fn custom_policy_arrows_change_the_evaluation() {
    let g = preset("aima-4x3");
    let m = g.model();
    let policy: Vec<Option<usize>> = (0..12).map(|s| (!m.is_terminal(s)).then_some(0)).collect();
    let mut l = L::new(&m, Algorithm::PolicyEvaluation(Policy::Deterministic(policy)));
    l.set_action(g.index(0, 2), 1); // right into +1
    l.run(&m, g.params(), 10_000).unwrap();
    assert_eq!(l.policy()[g.index(0, 2)], Some(1));
    // Going right from next to +1 is worth more than bumping up into the edge.
    assert!(l.utility()[g.index(0, 2)] > 0.7);
}

#[test]
fn prioritized_sweeping_backs_up_the_largest_error_first() {
    let g = preset("aima-4x3");
    let m = g.model();
    let mut l = L::new(&m, Algorithm::PrioritizedSweeping);
    // From U = 0 the largest Bellman errors are the terminals' |±1 − 0| = 1; the lowest index (+1) goes first, then −1.
    match l.step_state(&m, g.params()) {
        StepEvent::State { state, new, .. } => {
            assert_eq!(state, g.index(0, 3));
            assert_eq!(new, 1.0);
        }
        e => panic!("{e:?}"),
    }
    match l.step_state(&m, g.params()) {
        StepEvent::State { state, .. } => assert_eq!(state, g.index(1, 3)),
        e => panic!("{e:?}"),
    }
}

#[test]
fn changing_parameters_mid_run_continues_from_the_current_values() {
    let g = preset("aima-4x3");
    let m = g.model();
    let mut l = L::new(&m, Algorithm::ValueIteration(SweepMode::Synchronous));
    for _ in 0..5 {
        l.step(&m, g.params()).unwrap();
    }
    let before = l.utility().to_vec();
    let g2 = g
        .with_params(Params {
            discount: 0.5,
            ..*g.params()
        })
        .unwrap();
    let m2 = g2.model();
    l.step(&m2, g2.params()).unwrap();
    // The sweep read the old values: U_6 = B_{γ=0.5}(U_5).
    let mut want = vec![0.0; before.len()];
    m2.sweep_into(&before, &mut want);
    assert_eq!(l.utility(), want.as_slice());
    assert_eq!(l.log()[4].params.discount, 1.0);
    assert_eq!(l.log()[5].params.discount, 0.5);
}
