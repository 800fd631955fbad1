//! The solvers against the published answers of the notes and textbooks, and
//! properties over many random layouts.

use rand::rngs::SmallRng;
use rand::{Rng, SeedableRng};
use rl_lab::gridworld::{layout, presets, Action, Cell, Gridworld, NoiseModel, Params, RewardConvention};
use rl_lab::mdp::Model;
use rl_lab::solve::{
    self, policy_iteration, value_iteration, Policy, PolicyIteration, Stopping, SweepMode, ValueIteration,
};

fn preset(id: &str) -> Gridworld {
    presets::find(id).unwrap_or_else(|| panic!("no preset {id}")).layout()
}

const TIGHT: Stopping = Stopping {
    tolerance: 1e-12,
    max_sweeps: 100_000,
};

/// U at the robot world's cell "s_xy": x the column from the left (1-based),
/// y the row from the bottom (1-based), on a 2-row grid.
fn robot(g: &Gridworld, u: &[f64], x: usize, y: usize) -> f64 {
    u[g.index(g.rows() - y, x - 1)]
}

fn solve_both(g: &Gridworld) -> (Vec<f64>, Vec<f64>) {
    let m = g.model();
    let vi = value_iteration::solve(&m, SweepMode::Synchronous, &TIGHT);
    assert!(vi.converged(), "{:?}", vi.convergence);
    let pi = policy_iteration::solve(&m, &TIGHT).unwrap();
    assert!(pi.converged());
    (vi.utility, pi.utility)
}

#[test]
fn robot_world_deterministic_matches_the_notes() {
    let g = preset("robot-world-deterministic");
    for u in <[_; 2]>::from(solve_both(&g)) {
        let top = [robot(&g, &u, 1, 2), robot(&g, &u, 2, 2), robot(&g, &u, 3, 2)];
        let bottom = [robot(&g, &u, 1, 1), robot(&g, &u, 2, 1), robot(&g, &u, 3, 1)];
        for (got, want) in top.iter().chain(&bottom).zip([90.0, 100.0, 0.0, 81.0, 90.0, 100.0]) {
            assert!((got - want).abs() < 1e-6, "{got} vs {want}");
        }
    }
}

#[test]
fn robot_world_stay_matches_the_notes() {
    let g = preset("robot-world-stay");
    for u in <[_; 2]>::from(solve_both(&g)) {
        assert!((robot(&g, &u, 3, 1) - 97.5609756097561).abs() < 1e-6);
        assert!((robot(&g, &u, 2, 1) - 85.66329565734684).abs() < 1e-6);
        assert!((robot(&g, &u, 1, 1) - 75.21655228449967).abs() < 1e-6);
    }
}

#[test]
fn robot_world_adjacent_matches_the_notes() {
    let g = preset("robot-world-adjacent");
    for u in <[_; 2]>::from(solve_both(&g)) {
        assert!((robot(&g, &u, 3, 1) - 96.12605235204434).abs() < 1e-6);
        assert!((robot(&g, &u, 2, 1) - 83.05230711511501).abs() < 1e-6);
        assert!((robot(&g, &u, 2, 2) - 93.14703232706051).abs() < 1e-6);
        assert!((robot(&g, &u, 1, 1) - 73.72170648367864).abs() < 1e-6);
        assert!((robot(&g, &u, 1, 2) - 80.98990863627114).abs() < 1e-6);
    }
}

#[test]
fn aima_4x3_matches_figure_17_3_and_17_2() {
    let g = preset("aima-4x3");
    let (u, _) = solve_both(&g);
    // Figure 17.3, rows top first; walls and terminals skipped.
    let table = [
        ((0, 0), 0.812),
        ((0, 1), 0.868),
        ((0, 2), 0.918),
        ((1, 0), 0.762),
        ((1, 2), 0.660),
        ((2, 0), 0.705),
        ((2, 1), 0.655),
        ((2, 2), 0.611),
        ((2, 3), 0.388),
    ];
    for ((r, c), want) in table {
        assert!(
            (u[g.index(r, c)] - want).abs() < 5e-4,
            "({r},{c}) {} vs {want}",
            u[g.index(r, c)]
        );
    }
    // Figure 17.2(a): the optimal policy for R(s) = -0.04.
    let p = solve::greedy(&g.model(), &u);
    use Action::*;
    let want = [
        ((0, 0), Right),
        ((0, 1), Right),
        ((0, 2), Right),
        ((1, 0), Up),
        ((1, 2), Up),
        ((2, 0), Up),
        ((2, 1), Left),
        ((2, 2), Left),
        ((2, 3), Left),
    ];
    for ((r, c), a) in want {
        assert_eq!(p.action[g.index(r, c)], Some(a.index()), "({r},{c})");
    }
}

#[test]
fn treasure_hunt_policy_keeps_away_from_the_monster() {
    let g = preset("treasure-hunt");
    let m = g.model();
    let (u, _) = solve_both(&g);
    let p = solve::greedy(&m, &u);
    // Monster at row 1, col 3. Its neighbours never move toward it.
    let monster = (1, 3);
    for s in 0..m.num_states() {
        let Some(a) = p.action[s] else { continue };
        let (r, c) = g.position(s);
        assert_ne!(
            g.destination(r, c, Action::from_index(a)),
            monster,
            "({r},{c}) heads into the monster"
        );
    }
    // The cell below it goes left, not up (Figure 17.2's conservative choice, scaled by 100).
    assert_eq!(p.action[g.index(2, 3)], Some(Action::Left.index()));
    // From the start the policy climbs the left column.
    assert_eq!(p.action[g.index(2, 0)], Some(Action::Up.index()));
    // Every utility satisfies its Bellman equation U(s) = R(s) + γ max_a Σ P U(s').
    for s in 0..m.num_states() {
        if m.is_terminal(s) {
            continue;
        }
        let (r, c) = g.position(s);
        let best = Action::ALL
            .into_iter()
            .map(|a| {
                g.transition(r, c, a)
                    .iter()
                    .map(|&((rr, cc), p)| p * u[g.index(rr, cc)])
                    .sum::<f64>()
            })
            .fold(f64::NEG_INFINITY, f64::max);
        let rhs = g.cell_reward(r, c) + g.params().discount * best;
        assert!((u[s] - rhs).abs() < 1e-9, "({r},{c}): {} vs {rhs}", u[s]);
    }
}

#[test]
fn sutton_barto_random_policy_matches_figure_4_1() {
    let g = preset("sutton-barto-4x4");
    let m = g.model();
    let exact = solve::evaluate_exact(&m, &Policy::UniformRandom).unwrap();
    let iterative = solve::evaluate_iterative(&m, &Policy::UniformRandom, vec![0.0; 16], &TIGHT).unwrap();
    let want = [
        0.0, -14.0, -20.0, -22.0, -14.0, -18.0, -20.0, -20.0, -20.0, -20.0, -18.0, -14.0, -22.0, -20.0, -14.0, 0.0,
    ];
    for s in 0..16 {
        assert!((exact[s] - want[s]).abs() < 1e-9, "exact {s}: {}", exact[s]);
        assert!(
            (iterative.utility[s] - want[s]).abs() < 1e-6,
            "iterative {s}: {}",
            iterative.utility[s]
        );
    }
}

#[test]
fn cliff_walking_optimal_path_takes_13_steps() {
    let g = preset("cliff-walking");
    let (u, _) = solve_both(&g);
    assert!((u[g.index(3, 0)] - -13.0).abs() < 1e-9, "{}", u[g.index(3, 0)]);
}

#[test]
fn gamma_zero_stops_after_one_exact_sweep() {
    let g = preset("aima-4x3")
        .with_params(Params {
            discount: 0.0,
            ..*preset("aima-4x3").params()
        })
        .unwrap();
    let s = value_iteration::solve(&g.model(), SweepMode::Synchronous, &Stopping::default());
    assert!(s.converged());
    assert_eq!(s.sweeps, 1);
    assert!((s.utility[g.index(2, 0)] - -0.04).abs() < 1e-12);
}

#[test]
fn gamma_one_with_no_terminal_is_reported_not_looped() {
    // A positive living reward, γ = 1 and no terminal: utilities grow forever.
    let g = layout::parse("gamma: 1\nliving_reward: 1\n. .\n. .\n").unwrap();
    let s = value_iteration::solve(
        &g.model(),
        SweepMode::Synchronous,
        &Stopping {
            tolerance: 1e-6,
            max_sweeps: 1000,
        },
    );
    assert!(!s.converged());
    let err = s.into_result().unwrap_err();
    assert!(
        err.to_string()
            .starts_with("did not converge: stopped at the cap of 1000 sweeps"),
        "{err}"
    );
    // A reward of 0 everywhere converges at once even at γ = 1.
    let g = layout::parse("gamma: 1\n. .\n. .\n").unwrap();
    assert!(value_iteration::solve(&g.model(), SweepMode::Synchronous, &Stopping::default()).converged());
}

#[test]
fn in_place_sweeps_reach_the_same_fixed_point_faster() {
    let g = preset("cs188-maze");
    let m = g.model();
    let sync = value_iteration::solve(&m, SweepMode::Synchronous, &TIGHT);
    let gs = value_iteration::solve(&m, SweepMode::InPlace, &TIGHT);
    assert!(gs.sweeps <= sync.sweeps);
    for s in 0..m.num_states() {
        assert!((sync.utility[s] - gs.utility[s]).abs() < 1e-9);
    }
}

#[test]
fn state_by_state_equals_a_whole_sweep() {
    let g = preset("aima-4x3");
    let m = g.model();
    for mode in [SweepMode::Synchronous, SweepMode::InPlace] {
        let mut whole = ValueIteration::new(m.num_states(), mode);
        let mut steps = ValueIteration::new(m.num_states(), mode);
        for _ in 0..5 {
            whole.sweep(&m);
            let mut visited = Vec::new();
            loop {
                let step = steps.step_state(&m).unwrap();
                visited.push(step.state);
                if step.sweep_done {
                    break;
                }
            }
            // Row-major order over the backed-up states: walls skipped.
            assert!(visited.windows(2).all(|w| w[0] < w[1]));
            assert!(!visited.contains(&g.index(1, 1)));
            assert_eq!(whole.utility(), steps.utility(), "{mode:?}");
            assert_eq!(whole.sweeps(), steps.sweeps());
            assert_eq!(whole.residual(), steps.residual());
        }
    }
}

#[test]
fn k_sweeps_follow_the_bellman_update() {
    // After one sweep from U = 0 (state convention): U_1(s) = R(s), U_1(t) = R(t).
    let g = preset("aima-4x3");
    let m = g.model();
    let one = value_iteration::sweeps(&m, 1);
    assert_eq!(one.utility[g.index(0, 3)], 1.0);
    assert_eq!(one.utility[g.index(0, 2)], -0.04);
    // After two: U_2(0,2) = -0.04 + 1 · (0.8 · 1 + 0.1 · -0.04 + 0.1 · -0.04).
    let two = value_iteration::sweeps(&m, 2);
    assert!((two.utility[g.index(0, 2)] - (-0.04 + 0.8 - 0.008)).abs() < 1e-12);
}

#[test]
fn policy_iteration_reports_changes_and_stabilises() {
    let g = preset("aima-4x3");
    let m = g.model();
    let mut pi = PolicyIteration::new(&m);
    pi.evaluate(&m, &TIGHT).unwrap();
    let mut rounds = 0;
    loop {
        let changed = pi.improve(&m);
        rounds += 1;
        if changed.is_empty() {
            break;
        }
        assert!(changed.iter().all(|&s| !m.is_terminal(s)));
        pi.evaluate(&m, &TIGHT).unwrap();
        assert!(rounds < 50);
    }
    assert!(pi.is_stable());
    assert!((pi.utility()[g.index(2, 0)] - 0.7053).abs() < 1e-3);
}

#[test]
fn backup_record_matches_the_utility() {
    let g = preset("aima-4x3");
    let m = g.model();
    let u = value_iteration::solve(&m, SweepMode::Synchronous, &TIGHT).utility;
    let s = g.index(2, 0);
    let rec = solve::record(&m, s, &u);
    assert_eq!(rec.actions.len(), 4);
    assert!((rec.value - u[s]).abs() < 1e-9);
    assert_eq!(rec.best, vec![Action::Up.index()]);
    let up = &rec.actions[0];
    // Up from (1,1): 0.8 to (1,2), 0.1 stays, 0.1 to (2,1); reward R(s) = -0.04 on each term.
    let next: Vec<usize> = up.outcomes.iter().map(|o| o.next).collect();
    assert_eq!(next, vec![g.index(1, 0), g.index(2, 0), g.index(2, 1)]);
    assert!(up.outcomes.iter().all(|o| o.reward == -0.04));
    let sum: f64 = up.outcomes.iter().map(|o| o.probability).sum();
    assert!((sum - 1.0).abs() < 1e-12);
}

#[test]
fn greedy_keeps_every_tie() {
    // Symmetric: from the middle of a row, both ends pay the same.
    let g = layout::parse("noise: 0\n+1 . +1\n").unwrap();
    let m = g.model();
    let u = value_iteration::solve(&m, SweepMode::Synchronous, &TIGHT).utility;
    let p = solve::greedy(&m, &u);
    assert_eq!(p.ties[1], vec![Action::Right.index(), Action::Left.index()]);
    assert_eq!(p.action[1], Some(Action::Right.index()));
}

// ---------- properties over random layouts ----------

fn random_grid(rng: &mut SmallRng) -> Gridworld {
    loop {
        let rows = rng.random_range(1..=5);
        let cols = rng.random_range(1..=5);
        let cells: Vec<Cell> = (0..rows * cols)
            .map(|_| match rng.random_range(0..10) {
                0 | 1 => Cell::Wall,
                2 => Cell::Terminal((rng.random_range(-20..=20) as f64) / 2.0),
                3 => Cell::Reward((rng.random_range(-8..=8) as f64) / 4.0),
                _ => Cell::Open,
            })
            .collect();
        let noise_model = NoiseModel::ALL[rng.random_range(0..3)];
        let params = Params {
            discount: [0.0, 0.5, 0.9, 0.95, 0.99][rng.random_range(0..5)],
            noise: match noise_model {
                NoiseModel::Adjacent => rng.random_range(0..=25) as f64 / 100.0,
                _ => rng.random_range(0..=10) as f64 / 10.0,
            },
            noise_model,
            living_reward: (rng.random_range(-10..=10) as f64) / 10.0,
            convention: RewardConvention::ALL[rng.random_range(0..2)],
        };
        if let Ok(g) = Gridworld::new(format!("random {rows}x{cols}"), rows, cols, cells, params) {
            return g;
        }
    }
}

#[test]
fn value_and_policy_iteration_agree_on_random_layouts() {
    let mut rng = SmallRng::seed_from_u64(7);
    for case in 0..300 {
        let g = random_grid(&mut rng);
        let m = g.model();
        let vi = value_iteration::solve(&m, SweepMode::Synchronous, &TIGHT);
        assert!(vi.converged(), "case {case}");
        let pi = policy_iteration::solve(&m, &TIGHT).unwrap();
        for s in 0..m.num_states() {
            assert!(
                (vi.utility[s] - pi.utility[s]).abs() < 1e-6,
                "case {case} state {s}: {} vs {}\n{}",
                vi.utility[s],
                pi.utility[s],
                layout::print(&g)
            );
        }
        // Policies agree up to ties: PI's action is among VI's tied maximisers
        // (ties judged with a tolerance that covers the 1e-12 solve error).
        let pv = solve::greedy(&m, &vi.utility);
        let pp = solve::greedy(&m, &pi.utility);
        for s in 0..m.num_states() {
            if let Some(a) = pp.action[s] {
                let qa = m.q_value(s, a, &vi.utility);
                let qbest = m.q_value(s, pv.action[s].unwrap(), &vi.utility);
                assert!((qa - qbest).abs() < 1e-6, "case {case} state {s}");
            }
        }
    }
}

#[test]
fn residual_bound_holds_on_random_layouts() {
    let mut rng = SmallRng::seed_from_u64(11);
    for case in 0..200 {
        let g = random_grid(&mut rng);
        let m = g.model();
        let exact = value_iteration::solve(&m, SweepMode::Synchronous, &TIGHT).utility;
        let eps = 1e-3;
        let loose = value_iteration::solve(
            &m,
            SweepMode::Synchronous,
            &Stopping {
                tolerance: eps,
                max_sweeps: 100_000,
            },
        );
        assert!(loose.converged());
        let gap = exact
            .iter()
            .zip(&loose.utility)
            .map(|(a, b)| (a - b).abs())
            .fold(0.0, f64::max);
        assert!(gap < eps, "case {case}: ‖U - U*‖ = {gap} ≥ ε");
    }
}

#[test]
fn probabilities_sum_to_one_and_the_generic_mdp_agrees() {
    let mut rng = SmallRng::seed_from_u64(13);
    for case in 0..200 {
        let g = random_grid(&mut rng);
        let m = g.model();
        let mdp = g.to_mdp().unwrap_or_else(|e| panic!("case {case}: {e}"));
        let mut u = vec![0.0; m.num_states()];
        let mut a = u.clone();
        let mut b = u.clone();
        for _ in 0..20 {
            let ra = m.sweep_into(&u, &mut a);
            let rb = mdp.sweep_into(&u, &mut b);
            assert!((ra - rb).abs() < 1e-9);
            for s in 0..u.len() {
                assert!((a[s] - b[s]).abs() < 1e-9, "case {case}");
            }
            u.copy_from_slice(&a);
        }
        for s in 0..m.num_states() {
            if m.is_terminal(s) {
                continue;
            }
            for act in 0..4 {
                let sum: f64 = mdp.outcomes(s, act).iter().map(|o| o.probability).sum();
                assert!((sum - 1.0).abs() < 1e-12);
            }
        }
    }
}

#[test]
fn layout_text_and_json_round_trip_on_random_layouts() {
    let mut rng = SmallRng::seed_from_u64(17);
    for _ in 0..500 {
        let g = random_grid(&mut rng);
        let text = layout::print(&g);
        assert_eq!(layout::parse(&text).unwrap(), g, "{text}");
        assert_eq!(layout::from_json(&layout::to_json(&g)).unwrap(), g);
    }
}

#[test]
fn random_bytes_never_panic_the_parser() {
    let mut rng = SmallRng::seed_from_u64(19);
    let alphabet: Vec<char> = ".#S+-0123456789er:; \n\tabgmnoisewlvdrt_é💥".chars().collect();
    for _ in 0..20_000 {
        let len = rng.random_range(0..60);
        let text: String = (0..len)
            .map(|_| alphabet[rng.random_range(0..alphabet.len())])
            .collect();
        match layout::parse(&text) {
            Ok(g) => assert_eq!(layout::parse(&layout::print(&g)).unwrap(), g),
            Err(e) => {
                assert!(e.line >= 1 && e.column >= 1);
                assert!(!e.to_string().is_empty());
            }
        }
    }
    for _ in 0..5_000 {
        let bytes: Vec<u8> = (0..rng.random_range(0..80)).map(|_| rng.random()).collect();
        let text = String::from_utf8_lossy(&bytes);
        let _ = layout::parse(&text).map_err(|e| assert!(!e.to_string().is_empty()));
        let _ = layout::from_json(&text).map_err(|e| assert!(!e.to_string().is_empty()));
        let _ = rl_lab::share::decode(&text).map_err(|e| assert!(!e.to_string().is_empty()));
        let _ = rl_lab::share::decode(&format!("v1:{text}")).map_err(|e| assert!(!e.to_string().is_empty()));
        let _ = rl_lab::saved::decode(&text).map_err(|e| assert!(!e.to_string().is_empty()));
    }
}
