//! The exercise engine against the notes' published answers and against an
//! independent implementation of each typical mistake; the puzzles against
//! their known solving and failing parameters; the sheets; the command line.
//!
//! The independent implementation here works on `Gridworld::transition` and
//! `cell_reward` (the readable form), not on the compiled `GridModel` the
//! engine uses, and does its own synchronous and in-place sweeps.

mod common;

use common::{rl_lab, CliRun};

use rl_lab::exercise::puzzle::{self, PuzzleAnswer, PuzzleParams, SearchGrid, PUZZLES};
use rl_lab::exercise::sheet::{Sheet, SheetOptions};
use rl_lab::exercise::{Answer, Ask, Diagnosis, Exercise, Expected, PolicySpec, Question, Solver, Stage};
use rl_lab::gridworld::{layout, presets, Action, Cell, Gridworld, Params, RewardConvention};
use rl_lab::solve::{self, value_iteration, Stopping, SweepMode};

fn preset(id: &str) -> Gridworld {
    presets::find(id).unwrap_or_else(|| panic!("no preset {id}")).layout()
}

fn with_convention(g: &Gridworld, convention: RewardConvention) -> Gridworld {
    g.with_params(Params {
        convention,
        ..*g.params()
    })
    .unwrap()
}

// ---------- an independent implementation of the updates and the mistakes ----------

/// Which terms an update keeps.
#[derive(Clone, Copy, PartialEq)]
struct Terms {
    discount: bool,
    noise: bool,
    reward: bool,
}

const ALL_TERMS: Terms = Terms {
    discount: true,
    noise: true,
    reward: true,
};

/// Q(s, a) from u, written from the conventions' definitions.
fn q(g: &Gridworld, u: &[f64], (r, c): (usize, usize), a: Action, t: Terms) -> f64 {
    let p = g.params();
    let gamma = if t.discount { p.discount } else { 1.0 };
    let outcomes = if t.noise {
        g.transition(r, c, a)
    } else {
        vec![(g.destination(r, c, a), 1.0)]
    };
    match p.convention {
        RewardConvention::State => {
            let reward = if t.reward { g.cell_reward(r, c) } else { 0.0 };
            reward
                + gamma
                    * outcomes
                        .iter()
                        .map(|&((rr, cc), pr)| pr * u[g.index(rr, cc)])
                        .sum::<f64>()
        }
        RewardConvention::Transition => outcomes
            .iter()
            .map(|&((rr, cc), pr)| {
                let landing = match g.cell(rr, cc) {
                    Cell::Terminal(v) => v,
                    _ if t.reward => g.cell_reward(rr, cc),
                    _ => 0.0,
                };
                pr * (landing + gamma * u[g.index(rr, cc)])
            })
            .sum(),
    }
}

/// U(t) of a terminal after the first sweep.
fn terminal_value(g: &Gridworld, r: usize, c: usize) -> f64 {
    match (g.params().convention, g.cell(r, c)) {
        (RewardConvention::State, Cell::Terminal(v)) => v,
        _ => 0.0,
    }
}

fn max4(f: impl Fn(Action) -> f64) -> f64 {
    Action::ALL.into_iter().map(f).fold(f64::NEG_INFINITY, f64::max)
}

/// One synchronous sweep (`policy`: None = max; Some(None) = random average).
fn sync_sweep(g: &Gridworld, u: &[f64], random: bool) -> Vec<f64> {
    (0..u.len())
        .map(|i| {
            let (r, c) = g.position(i);
            match g.cell(r, c) {
                Cell::Wall => 0.0,
                Cell::Terminal(_) => terminal_value(g, r, c),
                _ if random => Action::ALL.iter().map(|&a| q(g, u, (r, c), a, ALL_TERMS)).sum::<f64>() / 4.0,
                _ => max4(|a| q(g, u, (r, c), a, ALL_TERMS)),
            }
        })
        .collect()
}

fn sync_sweeps(g: &Gridworld, k: usize, random: bool) -> Vec<f64> {
    let mut u = vec![0.0; g.cells().len()];
    for _ in 0..k {
        u = sync_sweep(g, &u, random);
    }
    u
}

/// k in-place sweeps, row-major, each backup reading the newest values.
fn in_place_sweeps(g: &Gridworld, k: usize, random: bool) -> Vec<f64> {
    let mut u = vec![0.0; g.cells().len()];
    for _ in 0..k {
        for i in 0..u.len() {
            let (r, c) = g.position(i);
            u[i] = match g.cell(r, c) {
                Cell::Wall => 0.0,
                Cell::Terminal(_) => terminal_value(g, r, c),
                _ if random => Action::ALL.iter().map(|&a| q(g, &u, (r, c), a, ALL_TERMS)).sum::<f64>() / 4.0,
                _ => max4(|a| q(g, &u, (r, c), a, ALL_TERMS)),
            };
        }
    }
    u
}

/// What the in-place backup of cell `s` in sweep k reads: k − 1 in-place
/// sweeps, then the cells before `s` of sweep k.
fn in_place_read(g: &Gridworld, k: usize, s: usize) -> Vec<f64> {
    let mut u = in_place_sweeps(g, k - 1, false);
    for i in 0..s {
        let (r, c) = g.position(i);
        u[i] = match g.cell(r, c) {
            Cell::Wall => 0.0,
            Cell::Terminal(_) => terminal_value(g, r, c),
            _ => max4(|a| q(g, &u, (r, c), a, ALL_TERMS)),
        };
    }
    u
}

/// The fixed point by many synchronous sweeps.
fn fixed_point(g: &Gridworld) -> Vec<f64> {
    let mut u = vec![0.0; g.cells().len()];
    for _ in 0..200_000 {
        let next = sync_sweep(g, &u, false);
        let change = next.iter().zip(&u).map(|(a, b)| (a - b).abs()).fold(0.0, f64::max);
        u = next;
        if change < 1e-13 {
            return u;
        }
    }
    panic!("no fixed point for\n{}", layout::print(g));
}

fn question(row: usize, col: usize, ask: Ask, solver: Solver, stage: Stage, decimals: u8) -> Question {
    Question {
        row,
        col,
        ask,
        solver,
        stage,
        decimals,
        tolerance: None,
    }
}

fn diagnose(g: &Gridworld, q: &Question, x: f64) -> Vec<Diagnosis> {
    let e = Exercise::new(g.clone(), q.clone()).unwrap_or_else(|err| panic!("{q:?}: {err}"));
    e.check(&Answer::Number(x)).unwrap().diagnosis
}

/// Layouts with walls, reward cells, every noise model and both conventions.
fn layouts() -> Vec<Gridworld> {
    let mut out = Vec::new();
    let custom =
        layout::parse("gamma: 0.8\nnoise: 0.3\nliving_reward: -0.5\n. r-2 . +5\n. # . -3\nS . r1 .\n").unwrap();
    let stay = layout::parse("gamma: 0.9\nnoise: 0.2\nnoise_model: stay\nliving_reward: -1\n. . 100\nS . .\n").unwrap();
    for g in [
        preset("aima-4x3"),
        preset("robot-world-stay"),
        preset("robot-world-adjacent"),
        preset("cs188-discount"),
        custom,
        stay,
    ] {
        for convention in RewardConvention::ALL {
            out.push(with_convention(&g, convention));
        }
    }
    out
}

/// Asserts that `value` (what a mistake gives) is diagnosed as `want`, when
/// it can be told from the correct answer; returns whether it could.
fn assert_diagnosed(g: &Gridworld, q: &Question, expected: f64, value: f64, want: Diagnosis) -> bool {
    let tol = q.tolerance();
    if (value - expected).abs() <= 2.0 * tol {
        return false;
    }
    let got = diagnose(g, q, value);
    assert!(
        got.contains(&want),
        "{q:?}: {value} (expected {expected}) should be {want:?}, got {got:?}\n{}",
        layout::print(g)
    );
    true
}

#[test]
fn each_mistake_is_diagnosed_on_several_layouts_and_both_conventions() {
    let mut tested = std::collections::BTreeMap::new();
    for g in layouts() {
        let convention = g.params().convention;
        let open: Vec<(usize, usize)> = (0..g.cells().len())
            .map(|i| g.position(i))
            .filter(|&(r, c)| g.cell(r, c).is_open())
            .collect();
        for &(r, c) in &open {
            let s = g.index(r, c);
            for k in [1, 2, 3, 5] {
                let before = sync_sweeps(&g, k - 1, false);
                let q_ = question(r, c, Ask::Utility, Solver::ValueIteration, Stage::Sweep(k), 3);
                let expected = max4(|a| q_of(&g, &before, (r, c), a));
                assert!((expected - sync_sweeps(&g, k, false)[s]).abs() < 1e-9);
                let mut check = |value: f64, want: Diagnosis| {
                    if assert_diagnosed(&g, &q_, expected, value, want) {
                        *tested.entry((want, convention.name())).or_insert(0) += 1;
                    }
                };
                let without = |t: Terms| max4(|a| q(&g, &before, (r, c), a, t));
                check(
                    without(Terms {
                        discount: false,
                        ..ALL_TERMS
                    }),
                    Diagnosis::NoDiscount,
                );
                check(
                    without(Terms {
                        noise: false,
                        ..ALL_TERMS
                    }),
                    Diagnosis::NoNoise,
                );
                check(
                    without(Terms {
                        reward: false,
                        ..ALL_TERMS
                    }),
                    Diagnosis::NoReward,
                );
                let mean = Action::ALL.iter().map(|&a| q_of(&g, &before, (r, c), a)).sum::<f64>() / 4.0;
                check(mean, Diagnosis::MeanNotMax);
                check(sync_sweeps(&g, k - 1, false)[s], Diagnosis::WrongSweep);
                check(sync_sweeps(&g, k + 1, false)[s], Diagnosis::WrongSweep);
                check(in_place_sweeps(&g, k, false)[s], Diagnosis::InPlace);
            }
            // Q_k(s, a): another action's Q, and the mistakes inside one action's update.
            for k in [1, 3] {
                let before = sync_sweeps(&g, k - 1, false);
                for a in [Action::Up, Action::Left] {
                    let q_ = question(r, c, Ask::QValue(a), Solver::ValueIteration, Stage::Sweep(k), 3);
                    let expected = q_of(&g, &before, (r, c), a);
                    let mut check = |value: f64, want: Diagnosis| {
                        if assert_diagnosed(&g, &q_, expected, value, want) {
                            *tested.entry((want, convention.name())).or_insert(0) += 1;
                        }
                    };
                    for b in Action::ALL {
                        if b != a {
                            check(q_of(&g, &before, (r, c), b), Diagnosis::WrongAction);
                        }
                    }
                    check(
                        q(
                            &g,
                            &before,
                            (r, c),
                            a,
                            Terms {
                                discount: false,
                                ..ALL_TERMS
                            },
                        ),
                        Diagnosis::NoDiscount,
                    );
                    check(
                        q(
                            &g,
                            &before,
                            (r, c),
                            a,
                            Terms {
                                noise: false,
                                ..ALL_TERMS
                            },
                        ),
                        Diagnosis::NoNoise,
                    );
                    check(
                        q(&g, &sync_sweeps(&g, k, false), (r, c), a, ALL_TERMS),
                        Diagnosis::WrongSweep,
                    );
                    check(
                        q(&g, &in_place_read(&g, k, s), (r, c), a, ALL_TERMS),
                        Diagnosis::InPlace,
                    );
                }
            }
            // Evaluation of the random policy: the same mistakes, averaged.
            let k = 3;
            let before = sync_sweeps(&g, k - 1, true);
            let q_ = question(
                r,
                c,
                Ask::Utility,
                Solver::Evaluation(PolicySpec::Random),
                Stage::Sweep(k),
                3,
            );
            let mean = |t: Terms| Action::ALL.iter().map(|&a| q(&g, &before, (r, c), a, t)).sum::<f64>() / 4.0;
            let expected = mean(ALL_TERMS);
            assert!((expected - sync_sweeps(&g, k, true)[s]).abs() < 1e-9);
            let mut check = |value: f64, want: Diagnosis| {
                if assert_diagnosed(&g, &q_, expected, value, want) {
                    *tested.entry((want, convention.name())).or_insert(0) += 1;
                }
            };
            check(
                mean(Terms {
                    discount: false,
                    ..ALL_TERMS
                }),
                Diagnosis::NoDiscount,
            );
            check(
                mean(Terms {
                    noise: false,
                    ..ALL_TERMS
                }),
                Diagnosis::NoNoise,
            );
            check(
                mean(Terms {
                    reward: false,
                    ..ALL_TERMS
                }),
                Diagnosis::NoReward,
            );
            check(in_place_sweeps(&g, k, true)[s], Diagnosis::InPlace);
            check(sync_sweeps(&g, k + 1, true)[s], Diagnosis::WrongSweep);
        }
    }
    // Every mistake was told apart from the correct answer, and diagnosed,
    // many times in each convention.
    for d in [
        Diagnosis::NoDiscount,
        Diagnosis::NoNoise,
        Diagnosis::NoReward,
        Diagnosis::MeanNotMax,
        Diagnosis::WrongSweep,
        Diagnosis::InPlace,
        Diagnosis::WrongAction,
    ] {
        for convention in RewardConvention::ALL {
            let n = tested.get(&(d, convention.name())).copied().unwrap_or(0);
            assert!(
                n >= 10,
                "{d:?} in the {} convention was diagnosed only {n} times",
                convention.name()
            );
        }
    }
}

fn q_of(g: &Gridworld, u: &[f64], cell: (usize, usize), a: Action) -> f64 {
    q(g, u, cell, a, ALL_TERMS)
}

#[test]
fn fixed_point_mistakes_are_diagnosed() {
    for g in layouts() {
        let star = fixed_point(&g);
        let deterministic = g
            .with_params(Params {
                noise: 0.0,
                ..*g.params()
            })
            .unwrap();
        let deterministic_star = fixed_point(&deterministic);
        for i in 0..g.cells().len() {
            let (r, c) = g.position(i);
            if !g.cell(r, c).is_open() {
                continue;
            }
            let q_ = question(r, c, Ask::Utility, Solver::ValueIteration, Stage::FixedPoint, 3);
            let expected = star[i];
            let e = Exercise::new(g.clone(), q_.clone()).unwrap();
            assert!((e.expected().number().unwrap() - expected).abs() < 1e-8);
            // In the cell's own equation, the other utilities correct.
            let without = |t: Terms| max4(|a| q(&g, &star, (r, c), a, t));
            assert_diagnosed(
                &g,
                &q_,
                expected,
                without(Terms {
                    discount: false,
                    ..ALL_TERMS
                }),
                Diagnosis::NoDiscount,
            );
            assert_diagnosed(
                &g,
                &q_,
                expected,
                without(Terms {
                    noise: false,
                    ..ALL_TERMS
                }),
                Diagnosis::NoNoise,
            );
            assert_diagnosed(
                &g,
                &q_,
                expected,
                without(Terms {
                    reward: false,
                    ..ALL_TERMS
                }),
                Diagnosis::NoReward,
            );
            // Throughout: the fixed point of the noise-free model.
            assert_diagnosed(&g, &q_, expected, deterministic_star[i], Diagnosis::NoNoise);
        }
    }
}

#[test]
fn the_correct_answer_and_anything_within_the_tolerance_is_correct() {
    for g in layouts() {
        for i in 0..g.cells().len() {
            let (r, c) = g.position(i);
            if !g.cell(r, c).is_open() {
                continue;
            }
            for (ask, stage, decimals, tolerance) in [
                (Ask::Utility, Stage::Sweep(2), 2, None),
                (Ask::Utility, Stage::Sweep(4), 0, None),
                (Ask::QValue(Action::Right), Stage::Sweep(3), 3, None),
                (Ask::Utility, Stage::FixedPoint, 4, None),
                (Ask::Utility, Stage::Sweep(3), 1, Some(0.2)),
            ] {
                let q_ = Question {
                    tolerance,
                    ..question(r, c, ask, Solver::ValueIteration, stage, decimals)
                };
                let tol = tolerance.unwrap_or(0.5 * 10f64.powi(-i32::from(decimals)));
                assert_eq!(q_.tolerance(), tol);
                let e = Exercise::new(g.clone(), q_).unwrap();
                let x = e.expected().number().unwrap();
                for near in [x, x + 0.999 * tol, x - 0.999 * tol] {
                    let v = e.check(&Answer::Number(near)).unwrap();
                    assert!(v.correct, "{near} for {x}");
                    assert_eq!(v.diagnosis, vec![Diagnosis::Correct]);
                    assert!(v.findings.is_empty());
                }
                // The answer rounded to the asked decimals is correct.
                let rounded: f64 = format!("{x:.*}", usize::from(decimals)).parse().unwrap();
                assert!(e.check(&Answer::Number(rounded)).unwrap().correct, "{rounded} for {x}");
                for far in [x + 1.01 * tol, x - 1.01 * tol] {
                    let v = e.check(&Answer::Number(far)).unwrap();
                    assert!(!v.correct, "{far} for {x}");
                    assert!(!v.diagnosis.contains(&Diagnosis::Correct));
                }
            }
        }
    }
}

#[test]
fn mistakes_that_give_the_same_number_are_all_reported() {
    // AIMA 4×3, sweep 1 from U₀ = 0: U₁(s) = R(s) = −0.04. Leaving out R(s)
    // gives 0, which is also U₀(s): both are named.
    let g = preset("aima-4x3");
    let q_ = question(2, 0, Ask::Utility, Solver::ValueIteration, Stage::Sweep(1), 2);
    let e = Exercise::new(g, q_).unwrap();
    let v = e.check(&Answer::Number(0.0)).unwrap();
    assert_eq!(v.diagnosis, vec![Diagnosis::NoReward, Diagnosis::WrongSweep]);
    assert_eq!(v.findings.len(), 2);
    assert!(
        v.summary.contains("Several mistakes give this number."),
        "{}",
        v.summary
    );
    // The notes' shortest-path robot world: γ = 1, −1 a move, 100 into the
    // goal (transition convention). U₁ = −1 away from the goal; 0 is both
    // no_reward and wrong_sweep there too.
    let g = layout::parse("gamma: 1\nnoise: 0\nliving_reward: -1\nreward_convention: transition\n. . 100\nS . .\n")
        .unwrap();
    let e = Exercise::new(
        g,
        question(1, 0, Ask::Utility, Solver::ValueIteration, Stage::Sweep(1), 2),
    )
    .unwrap();
    assert_eq!(e.expected().number(), Some(-1.0));
    let v = e.check(&Answer::Number(0.0)).unwrap();
    assert_eq!(v.diagnosis, vec![Diagnosis::NoReward, Diagnosis::WrongSweep]);
}

#[test]
fn a_number_that_matches_no_mistake_is_unknown() {
    let g = preset("robot-world-stay");
    let e = Exercise::new(
        g,
        question(1, 2, Ask::Utility, Solver::ValueIteration, Stage::Sweep(2), 2),
    )
    .unwrap();
    let v = e.check(&Answer::Number(12.34)).unwrap();
    assert!(!v.correct);
    assert_eq!(v.diagnosis, vec![Diagnosis::Unknown]);
    assert!(v.explanation.contains("The update, worked out:"));
}

#[test]
fn forgetting_the_discount_is_named_with_its_value() {
    // The example: U₂ of the robot world's s31 without γ.
    let g = preset("robot-world-stay");
    let e = Exercise::new(
        g,
        question(1, 2, Ask::Utility, Solver::ValueIteration, Stage::Sweep(2), 2),
    )
    .unwrap();
    // U₂(3,1) = 0.8·[100 + 0.9·U₁(3,2)] + 0.2·[0 + 0.9·U₁(3,1)] = 80 + 0.18·80 = 94.4.
    assert!((e.expected().number().unwrap() - 94.4).abs() < 1e-12);
    let v = e.check(&Answer::Number(96.0)).unwrap();
    assert_eq!(v.diagnosis, vec![Diagnosis::NoDiscount]);
    assert!(v.summary.contains("you forgot the discount γ = 0.9"), "{}", v.summary);
    // The worked update in the notes' notation, with the numbers of sweep 1.
    assert!(
        v.worked.contains("up:    0.8·[r(3,2) + γ·U₁(3,2)] + 0.2·[r(3,1) + γ·U₁(3,1)] = 0.8·[100 + 0.9·0.0000] + 0.2·[0 + 0.9·80.0000] = 94.4000  ← max"),
        "{}",
        v.worked
    );
    assert!(v.worked.starts_with("U₂(3,1) = max{"), "{}", v.worked);
}

/// One published utility: the notes' s_xy as (x, y) — column from the left,
/// row from the bottom, 1-based — and its value.
type Published = ((usize, usize), f64);

/// The robot-world exercises of the pole-cart notes with their answers.
const ROBOT_WORLD: [(&str, &[Published]); 3] = [
    (
        "robot-world-deterministic",
        &[
            ((1, 2), 90.0),
            ((2, 2), 100.0),
            ((1, 1), 81.0),
            ((2, 1), 90.0),
            ((3, 1), 100.0),
        ],
    ),
    (
        "robot-world-stay",
        &[
            ((3, 1), 97.5609756097561),
            ((2, 1), 85.66329565734684),
            ((1, 1), 75.21655228449967),
        ],
    ),
    (
        "robot-world-adjacent",
        &[
            ((3, 1), 96.12605235204434),
            ((2, 1), 83.05230711511501),
            ((2, 2), 93.14703232706051),
            ((1, 1), 73.72170648367864),
            ((1, 2), 80.98990863627114),
        ],
    ),
];

#[test]
fn published_values_as_fixed_point_questions() {
    // Robot world, the pole-cart notes: (column, row) from the bottom left → (row, col) from the top.
    let at = |g: &Gridworld, x: usize, y: usize| (g.rows() - y, x - 1);
    let cases = ROBOT_WORLD;
    for (id, values) in cases {
        let g = preset(id);
        for &((x, y), published) in values {
            let (r, c) = at(&g, x, y);
            for decimals in [0u8, 2, 6, 9] {
                let e = Exercise::new(
                    g.clone(),
                    question(r, c, Ask::Utility, Solver::ValueIteration, Stage::FixedPoint, decimals),
                )
                .unwrap();
                let given: f64 = format!("{published:.*}", usize::from(decimals)).parse().unwrap();
                let v = e.check(&Answer::Number(given)).unwrap();
                assert!(v.correct, "{id} U*({x},{y}) = {given}: {}", v.summary);
            }
        }
    }
    // The notes' 97.56 for U31.
    let g = preset("robot-world-stay");
    let e = Exercise::new(
        g.clone(),
        question(1, 2, Ask::Utility, Solver::ValueIteration, Stage::FixedPoint, 2),
    )
    .unwrap();
    assert!(e.check(&Answer::Number(97.56)).unwrap().correct);
    // The deterministic world's 100 for U31 ignores that 20 % of the moves fail.
    let v = e.check(&Answer::Number(100.0)).unwrap();
    assert!(v.diagnosis.contains(&Diagnosis::NoNoise), "{:?}", v.diagnosis);
    // AIMA Figure 17.3, to its 3 decimals.
    let g = preset("aima-4x3");
    for ((r, c), published) in [
        ((0, 0), 0.812),
        ((0, 1), 0.868),
        ((0, 2), 0.918),
        ((1, 0), 0.762),
        ((1, 2), 0.660),
        ((2, 0), 0.705),
        ((2, 1), 0.655),
        ((2, 2), 0.611),
        ((2, 3), 0.388),
    ] {
        let e = Exercise::new(
            g.clone(),
            question(r, c, Ask::Utility, Solver::ValueIteration, Stage::FixedPoint, 3),
        )
        .unwrap();
        assert!(
            e.check(&Answer::Number(published)).unwrap().correct,
            "({r},{c}) {published}"
        );
    }
    // AIMA Figure 17.2: the optimal arrows, as greedy-action questions.
    for ((r, c), a) in [
        ((2, 0), Action::Up),
        ((2, 1), Action::Left),
        ((2, 3), Action::Left),
        ((0, 2), Action::Right),
    ] {
        let e = Exercise::new(
            g.clone(),
            question(r, c, Ask::GreedyAction, Solver::ValueIteration, Stage::FixedPoint, 0),
        )
        .unwrap();
        assert!(e.check(&Answer::Action(a)).unwrap().correct, "({r},{c})");
        let wrong = Action::ALL.into_iter().find(|&b| b != a).unwrap();
        assert!(!e.check(&Answer::Action(wrong)).unwrap().correct);
    }
    // Sutton & Barto Figure 4.1: the random policy's exact values.
    let g = preset("sutton-barto-4x4");
    for ((r, c), published) in [((0, 1), -14.0), ((0, 3), -22.0), ((1, 1), -18.0), ((2, 1), -20.0)] {
        let e = Exercise::new(
            g.clone(),
            question(
                r,
                c,
                Ask::Utility,
                Solver::Evaluation(PolicySpec::Random),
                Stage::FixedPoint,
                1,
            ),
        )
        .unwrap();
        assert!(e.check(&Answer::Number(published)).unwrap().correct, "({r},{c})");
    }
}

#[test]
fn arrows_are_checked_and_their_mistakes_named() {
    // DiscountGrid: with noise 0.2 the agent at the start goes up, away from
    // the cliff; without noise it would walk right along the cliff.
    let g = preset("cs188-discount");
    let e = Exercise::new(
        g.clone(),
        question(3, 0, Ask::GreedyAction, Solver::ValueIteration, Stage::FixedPoint, 0),
    )
    .unwrap();
    assert_eq!(e.expected(), &Expected::Actions(vec![Action::Up]));
    assert!(e.check(&Answer::Action(Action::Up)).unwrap().correct);
    let v = e.check(&Answer::Action(Action::Right)).unwrap();
    assert!(v.diagnosis.contains(&Diagnosis::NoNoise), "{:?}", v.diagnosis);
    // The arrow after sweep k is read from U_k; the arrow of sweep k − 1 is a wrong sweep.
    let g = preset("aima-4x3");
    let m = g.model();
    for k in 2..6 {
        let e = Exercise::new(
            g.clone(),
            question(0, 1, Ask::GreedyAction, Solver::ValueIteration, Stage::Sweep(k), 0),
        )
        .unwrap();
        let u = value_iteration::sweeps(&m, k).utility;
        let ties: Vec<Action> = solve::greedy(&m, &u).ties[g.index(0, 1)]
            .iter()
            .map(|&a| Action::from_index(a))
            .collect();
        assert_eq!(e.expected().actions(), &ties[..], "sweep {k}");
    }
    // Asking a number of an arrow question is an error, and the other way round.
    let e = Exercise::new(
        g.clone(),
        question(0, 1, Ask::GreedyAction, Solver::ValueIteration, Stage::Sweep(2), 0),
    )
    .unwrap();
    assert!(e.check(&Answer::Number(1.0)).is_err());
    let e = Exercise::new(
        g,
        question(0, 1, Ask::Utility, Solver::ValueIteration, Stage::Sweep(2), 0),
    )
    .unwrap();
    assert!(e.check(&Answer::Action(Action::Up)).is_err());
}

#[test]
fn bad_questions_are_errors_with_messages() {
    let g = preset("aima-4x3");
    let err = |q: Question| Exercise::new(g.clone(), q).unwrap_err().to_string();
    assert_eq!(
        err(Question::utility(1, 1, 2)),
        "cell 1,1 is a wall: ask about an open cell"
    );
    assert!(err(Question::utility(1, 1, 0)).starts_with("sweep 0 is U₀ = 0 everywhere"));
    assert!(err(Question::utility(3, 0, 1)).contains("outside the 3 × 4 grid"));
    assert!(err(question(
        0,
        3,
        Ask::QValue(Action::Up),
        Solver::ValueIteration,
        Stage::Sweep(1),
        2
    ))
    .contains("is a terminal"));
    assert!(err(Question::utility(0, 0, 2).with_decimals(40)).contains("too many"));
    assert!(err(Question {
        tolerance: Some(f64::NAN),
        ..Question::utility(0, 0, 2)
    })
    .contains("tolerance"));
    assert!(err(question(
        0,
        0,
        Ask::Utility,
        Solver::Evaluation(PolicySpec::Arrows(vec![Some(Action::Up); 3])),
        Stage::Sweep(2),
        2
    ))
    .contains("3 arrows but the grid has 12 cells"));
    // A policy that never ends with γ = 1 has no exact utility.
    let mut arrows = vec![Some(Action::Left); 12];
    arrows[g.index(0, 3)] = None;
    arrows[g.index(1, 3)] = None;
    arrows[g.index(1, 1)] = None;
    let e = err(question(
        0,
        0,
        Ask::Utility,
        Solver::Evaluation(PolicySpec::Arrows(arrows)),
        Stage::FixedPoint,
        2,
    ));
    assert!(e.starts_with("cannot compute the answer"), "{e}");
    // A terminal's U is a fine question: U_k(t) = R(t) in the state convention.
    let e = Exercise::new(g, Question::utility(0, 3, 3)).unwrap();
    assert_eq!(e.expected().number(), Some(1.0));
    assert_eq!(
        e.check(&Answer::Number(0.0)).unwrap().diagnosis,
        vec![Diagnosis::Unknown]
    );
}

#[test]
fn answers_parse() {
    assert_eq!(Answer::parse(" 0.75 ").unwrap(), Answer::Number(0.75));
    assert_eq!(Answer::parse("−3").unwrap(), Answer::Number(-3.0));
    // A decimal comma, as German and Slovenian students write it.
    assert_eq!(Answer::parse("3,0120").unwrap(), Answer::Number(3.012));
    assert_eq!(Answer::parse("−0,08").unwrap(), Answer::Number(-0.08));
    assert_eq!(Answer::parse("Up").unwrap(), Answer::Action(Action::Up));
    assert!(Answer::parse("inf").is_err());
    assert!(Answer::parse("seven").is_err());
}

#[test]
fn exercises_travel_in_share_links() {
    let g = preset("aima-4x3");
    let mut arrows = vec![Some(Action::Up); 12];
    for (r, c) in [(0, 3), (1, 3), (1, 1)] {
        arrows[g.index(r, c)] = None;
    }
    let questions = [
        Question::utility(2, 0, 2),
        Question::optimal_utility(0, 2).with_decimals(3),
        question(
            2,
            1,
            Ask::QValue(Action::Left),
            Solver::ValueIteration,
            Stage::Sweep(4),
            1,
        ),
        question(
            2,
            1,
            Ask::GreedyAction,
            Solver::Evaluation(PolicySpec::Random),
            Stage::Sweep(3),
            0,
        ),
        question(
            0,
            0,
            Ask::Utility,
            Solver::Evaluation(PolicySpec::Optimal),
            Stage::FixedPoint,
            2,
        ),
        question(
            0,
            0,
            Ask::Utility,
            Solver::Evaluation(PolicySpec::Arrows(arrows)),
            Stage::Sweep(7),
            2,
        ),
        Question {
            tolerance: Some(0.01),
            ..Question::utility(2, 2, 5)
        },
    ];
    for q in questions {
        let e = Exercise::new(g.clone(), q.clone()).unwrap();
        let fragment = e.to_fragment();
        assert!(fragment.starts_with("v2:"));
        // The question's code needs no escaping in a URL.
        let code = q.to_code();
        assert!(
            code.bytes().all(|b| b.is_ascii_alphanumeric() || b"-._~".contains(&b)),
            "{code}"
        );
        // The question follows the layout, before the link's check.
        assert!(fragment.contains(&format!(";exercise={code};check=")), "{fragment}");
        assert_eq!(Exercise::from_fragment(&format!("#{fragment}")).unwrap(), e);
        assert_eq!(Question::from_code(&code).unwrap(), q);
        // The JSON form round-trips too.
        let json = serde_json::to_string(&q).unwrap();
        assert_eq!(serde_json::from_str::<Question>(&json).unwrap(), q);
    }
    // Damaged codes and links are errors, never panics.
    for bad in [
        "",
        "u",
        "u~2_0~vi~k2",
        "x~2_0~vi~k2~d2",
        "u~2-0~vi~k2~d2",
        "u~2_0~zz~k2~d2",
        "u~2_0~vi~k0~d2",
        "u~2_0~vi~kk~d2",
        "u~2_0~vi~k2~d99",
        "u~2_0~vi~k2~d2~tx",
        "u~2_0~vi~k2~d2~t-1",
        "u~99999999_0~vi~k2~d2",
        "u~2_0~pe-uq~k2~d2",
    ] {
        assert!(Question::from_code(bad).is_err(), "{bad}");
    }
    let plain = rl_lab::share::encode(&g);
    assert_eq!(
        Exercise::from_fragment(&plain).unwrap_err().to_string(),
        "the link carries no exercise (no `exercise=` part after the layout)"
    );
    let wall = format!("{plain};exercise=u~1_1~vi~k2~d2");
    assert!(Exercise::from_fragment(&wall)
        .unwrap_err()
        .to_string()
        .contains("is a wall"));
}

#[test]
fn worked_updates_render_in_both_conventions() {
    // State convention, AIMA 4×3, U₂(3,1) (row 0, col 2): R + γ · max{…}.
    let g = preset("aima-4x3");
    let e = Exercise::new(g.clone(), Question::utility(0, 2, 2).with_decimals(2)).unwrap();
    let text = e.worked().to_text(&rl_lab::exercise::aima_label(&g), 4);
    assert!(text.starts_with("U₂(3,3) = R(3,3) + γ·max{"), "{text}");
    assert!(text.contains("right: 0.8·U₁(4,3) + 0.1·U₁(3,3) + 0.1·U₁(3,2) = 0.8·1.0000 + 0.1·(-0.0400) + 0.1·(-0.0400) = 0.7920  ← max"), "{text}");
    assert!(text.ends_with("= -0.04 + 1·0.7920 = 0.7520"), "{text}");
    let latex = e.worked().to_latex(&rl_lab::exercise::aima_label(&g), 4);
    assert!(
        latex.starts_with("\\begin{align*}\nU_{2}(3,3) &= R(3,3) + \\gamma \\cdot \\max\\{"),
        "{latex}"
    );
    assert!(balanced_latex(&latex), "{latex}");
    // One action: Q₂((3,3), right).
    let e = Exercise::new(
        g,
        question(
            0,
            2,
            Ask::QValue(Action::Right),
            Solver::ValueIteration,
            Stage::Sweep(2),
            2,
        ),
    )
    .unwrap();
    let text = e.worked().to_text(&rl_lab::exercise::aima_label(e.grid()), 4);
    assert_eq!(
        text,
        "Q₂((3,3), right) = R(3,3) + γ·[0.8·U₁(4,3) + 0.1·U₁(3,3) + 0.1·U₁(3,2)]\n  = -0.04 + 1·[0.8·1.0000 + 0.1·(-0.0400) + 0.1·(-0.0400)]\n  = -0.04 + 1·0.7920 = 0.7520"
    );
}

// ---------- puzzles ----------

#[test]
fn every_puzzle_has_a_known_solution_and_a_known_failure() {
    for p in PUZZLES {
        let grid = p.layout();
        if let puzzle::Goal::Exit { row, col, .. } = p.goal {
            assert!(
                grid.cell(row, col).is_terminal(),
                "{}: the exit is not a terminal",
                p.id
            );
        }
        for (params, want) in p.solution.iter().map(|s| (s, true)).chain([(&p.failing, false)]) {
            let played = p.play(params).unwrap();
            assert_eq!(p.meets(&grid, &played.path), want, "{} {params:?}", p.id);
            // The known answers do not lean on the tie-break.
            let ties = p.tie_outcomes(&grid, &played);
            assert!(
                !ties.depends_on_ties(),
                "{} {params:?}: {ties:?} (ties at {:?})",
                p.id,
                played.tied_at
            );
            let outcome = p.check(&PuzzleAnswer::Params(*params)).unwrap();
            assert_eq!(outcome.achieved, want);
            assert_eq!(outcome.path.first(), grid.start().map(|(r, c)| [r, c]).as_ref());
            assert!(outcome
                .explanation
                .starts_with(if want { "Achieved" } else { "Not achieved" }));
        }
        // "Not possible" is right exactly when there is no solution.
        let np = p.check(&PuzzleAnswer::NotPossible).unwrap();
        assert_eq!(np.achieved, p.solution.is_none(), "{}", p.id);
        if p.solution.is_some() {
            assert!(
                np.explanation.starts_with("Actually, it is possible"),
                "{}",
                np.explanation
            );
        }
    }
    // The CS188 answers: close exit risking the cliff along the bottom row.
    let p = puzzle::find("cs188-discount", "close-risky").unwrap();
    let played = p.play(&p.solution.unwrap()).unwrap();
    assert_eq!(played.path.cells, vec![[3, 0], [3, 1], [3, 2], [2, 2]]);
}

#[test]
fn no_parameters_cross_the_noisy_bridge_by_the_discount_alone() {
    let p = puzzle::find("cs188-bridge", "cross-bridge-discount-only").unwrap();
    assert!(!p.possible());
    // γ from 0 to 1 in steps of 0.001 (noise 0.2 and R = 0 are fixed).
    let fine = SearchGrid {
        discounts: (0..=1000).map(|i| i as f64 / 1000.0).collect(),
        noises: vec![],
        living_rewards: vec![],
    };
    let s = p.search(&fine);
    assert!(s.solving.is_empty(), "{:?}", s.solving);
    assert_eq!(s.failing, 1001);
    // A coarser search finds solutions for the puzzles that have them.
    let coarse = SearchGrid {
        discounts: (0..=10).map(|i| i as f64 / 10.0).collect(),
        noises: (0..=10).map(|i| i as f64 / 10.0).collect(),
        living_rewards: vec![-2.0, -1.0, -0.1, 0.0, 0.1, 1.0, 2.0, 5.0],
    };
    for p in PUZZLES.iter().filter(|p| p.possible()) {
        let s = p.search(&coarse);
        assert!(!s.solving.is_empty(), "{}", p.id);
        assert!(s.failing > 0, "{}", p.id);
    }
    let s = p.search(&SearchGrid::standard());
    assert!(s.solving.is_empty());
}

#[test]
fn puzzle_answers_that_cannot_be_checked_are_errors() {
    let p = puzzle::find("cs188-bridge", "cross-bridge").unwrap();
    let e = p
        .check(&PuzzleAnswer::Params(PuzzleParams {
            discount: 0.9,
            noise: 0.0,
            living_reward: 1.0,
        }))
        .unwrap_err();
    assert_eq!(e.to_string(), "this puzzle fixes the living reward = 0; you gave 1");
    let p = puzzle::find("cs188-discount", "avoid-exits").unwrap();
    let e = p
        .check(&PuzzleAnswer::Params(PuzzleParams {
            discount: 1.0,
            noise: 0.2,
            living_reward: 1.0,
        }))
        .unwrap_err();
    assert!(e.to_string().contains("do not converge"), "{e}");
    let e = p
        .check(&PuzzleAnswer::Params(PuzzleParams {
            discount: 1.5,
            noise: 0.2,
            living_reward: 1.0,
        }))
        .unwrap_err();
    assert!(e.to_string().starts_with("bad parameter: discount γ = 1.5"), "{e}");
    assert!(puzzle::lookup("cs188-discount", "fly")
        .unwrap_err()
        .to_string()
        .contains("close-risky"));
    assert!(puzzle::lookup("aima-4x3", "fly")
        .unwrap_err()
        .to_string()
        .contains("no puzzles on preset"));
}

// ---------- sheets ----------

/// \begin/\end nest, braces balance (escaped ones aside), $ pairs up.
fn balanced_latex(tex: &str) -> bool {
    let mut envs: Vec<String> = Vec::new();
    let mut braces = 0i64;
    let mut dollars = 0;
    let bytes = tex.as_bytes();
    let mut i = 0;
    while i < bytes.len() {
        match bytes[i] {
            b'\\' => {
                let rest = &tex[i..];
                for (word, open) in [("\\begin{", true), ("\\end{", false)] {
                    if let Some(after) = rest.strip_prefix(word) {
                        let name = &after[..after.find('}').unwrap_or(0)];
                        if open {
                            envs.push(name.to_string());
                        } else if envs.pop().as_deref() != Some(name) {
                            return false;
                        }
                    }
                }
                i += 2; // skip the escaped character (\{ \} \$ \\ …)
                continue;
            }
            b'{' => braces += 1,
            b'}' => {
                braces -= 1;
                if braces < 0 {
                    return false;
                }
            }
            b'$' => dollars += 1,
            _ => {}
        }
        i += 1;
    }
    envs.is_empty() && braces == 0 && dollars % 2 == 0
}

#[test]
fn the_latex_check_catches_unbalanced_text() {
    assert!(balanced_latex("\\begin{a}\\begin{b}x\\end{b}\\end{a} {\\{} $x$"));
    assert!(!balanced_latex("\\begin{a}\\begin{b}\\end{a}\\end{b}"));
    assert!(!balanced_latex("{"));
    assert!(!balanced_latex("$x"));
    assert!(!balanced_latex("\\begin{a}"));
}

/// The "Answer: **Q = v**" lines of a Markdown solution sheet.
fn markdown_answers(md: &str) -> Vec<(String, String)> {
    md.lines()
        .filter_map(|l| {
            let rest = l.split_once("Answer: **")?.1.strip_suffix("**")?;
            let (q, v) = rest.rsplit_once(" = ")?;
            Some((q.to_string(), v.to_string()))
        })
        .collect()
}

#[test]
fn robot_world_sheets_carry_the_notes_answers() {
    let at = |x: usize, y: usize| format!("U*({x},{y})");
    let cases = ROBOT_WORLD;
    for (id, published) in cases {
        let sheet = Sheet::new(preset(id), SheetOptions::default()).unwrap();
        let md = sheet.to_markdown(true);
        let answers = markdown_answers(&md);
        for &((x, y), value) in published {
            let got = answers
                .iter()
                .find(|(q, _)| *q == at(x, y))
                .unwrap_or_else(|| panic!("{id}: no answer for {}\n{md}", at(x, y)));
            assert_eq!(got.1, format!("{value:.4}"), "{id} {}", at(x, y));
        }
        // The deterministic world's table is the notes' 90 100 0 / 81 90 100.
        if id == "robot-world-deterministic" {
            assert!(md.contains("| **2** | 90.0000 | 100.0000 | 0.0000 |"), "{md}");
            assert!(md.contains("| **1** | 81.0000 | 90.0000 | 100.0000 |"), "{md}");
        }
        // The fixed-point solution is the notes' equation, e.g. for the stay world
        // U31 = 0.8·(100 + 0.9·U32) + 0.2·(0 + 0.9·U31).
        if id == "robot-world-stay" {
            assert!(
                md.contains("U*(3,1) = 0.8·[r(3,2) + γ·U*(3,2)] + 0.2·[r(3,1) + γ·U*(3,1)]"),
                "{md}"
            );
        }
    }
}

#[test]
fn sheet_answers_equal_the_engines_and_the_student_version_has_none() {
    for p in presets::PRESETS {
        let g = p.layout();
        let options = SheetOptions {
            sweeps: 3,
            ..SheetOptions::default()
        };
        let Ok(sheet) = Sheet::new(g.clone(), options) else {
            panic!("{}: no sheet", p.id)
        };
        let model = g.model();
        let star = value_iteration::solve(
            &model,
            SweepMode::Synchronous,
            &Stopping {
                tolerance: 1e-10,
                max_sweeps: 1_000_000,
            },
        )
        .utility;
        let md = sheet.to_markdown(true);
        let printed = markdown_answers(&md);
        let answers = sheet.answers();
        assert_eq!(printed.len(), answers.len(), "{}", p.id);
        for (a, (q, v)) in answers.iter().zip(&printed) {
            assert_eq!(&a.quantity, q);
            let s = g.index(a.row, a.col);
            let want = if q.starts_with("U*") {
                format!("{:.4}", star[s])
            } else if let Some(k) = q.strip_prefix('U').and_then(|rest| rest.chars().next()) {
                let k = k as usize - '₀' as usize;
                format!("{:.4}", value_iteration::sweeps(&model, k).utility[s])
            } else {
                let ties = &solve::greedy(&model, &star).ties[s];
                ties.iter()
                    .map(|&a| Action::from_index(a).name())
                    .collect::<Vec<_>>()
                    .join(" or ")
            };
            let want = want.trim_start_matches('-').to_string();
            assert_eq!(v.trim_start_matches('-'), want, "{} {q}", p.id);
        }
        let student = sheet.to_markdown(false);
        assert!(markdown_answers(&student).is_empty());
        assert_eq!(student.matches("= ______").count(), answers.len());
        for solutions in [false, true] {
            let tex = sheet.to_latex(solutions);
            assert!(tex.starts_with("\\documentclass{article}"));
            assert!(tex.trim_end().ends_with("\\end{document}"));
            assert!(balanced_latex(&tex), "{} solutions={solutions}\n{tex}", p.id);
            assert!(
                tex.is_ascii() || tex.chars().all(|c| c.is_ascii() || c.is_alphabetic()),
                "{}",
                p.id
            );
        }
    }
}

#[test]
fn sheets_take_cells_and_sweeps() {
    let g = preset("aima-4x3");
    let sheet = Sheet::new(
        g.clone(),
        SheetOptions {
            sweeps: 1,
            cells: Some(vec![(2, 0), (0, 3)]),
            decimals: 3,
            ..SheetOptions::default()
        },
    )
    .unwrap();
    let q: Vec<String> = sheet.answers().into_iter().map(|a| a.quantity).collect();
    assert_eq!(q, ["U₁(1,1)", "U₁(4,3)", "U*(1,1)", "U*(4,3)", "π*(1,1)"]);
    let err = Sheet::new(
        g,
        SheetOptions {
            cells: Some(vec![(1, 1)]),
            ..SheetOptions::default()
        },
    )
    .unwrap_err();
    assert_eq!(err.to_string(), "cell 1,1 is a wall: ask about an open cell");
    let err = Sheet::new(
        preset("aima-4x3"),
        SheetOptions {
            sweeps: 21,
            ..SheetOptions::default()
        },
    )
    .unwrap_err();
    assert_eq!(err.to_string(), "a sheet asks about at most 20 sweeps; 21 asked");
}

// ---------- the command line ----------

fn json(args: &[&str]) -> serde_json::Value {
    let CliRun { code, out, err } = rl_lab(args);
    assert_eq!(code, 0, "{args:?}: {err}");
    serde_json::from_str(&out).unwrap_or_else(|e| panic!("{args:?}: {e}\n{out}"))
}

fn fails_with(args: &[&str], message: &str) {
    let CliRun { code, out, err } = rl_lab(args);
    assert_eq!(code, 1, "{args:?}: {out}{err}");
    assert!(out.is_empty(), "{args:?}: {out}");
    assert_eq!(err.lines().count(), 1, "{args:?}: {err}");
    assert!(err.contains(message), "{args:?}: {err}");
}

#[test]
fn cli_exercise_check() {
    let v = json(&[
        "exercise",
        "check",
        "--preset",
        "robot-world-stay",
        "--cell",
        "(3,1)",
        "--sweep",
        "2",
        "--answer",
        "96",
        "--format",
        "json",
    ]);
    assert_eq!(v["correct"], false);
    assert!((v["expected"].as_f64().unwrap() - 94.4).abs() < 1e-9);
    assert_eq!(v["diagnosis"], serde_json::json!(["no_discount"]));
    assert!(v["explanation"]
        .as_str()
        .unwrap()
        .contains("you forgot the discount γ = 0.9"));
    // The question is echoed: the cell in the notes' notation and 0-based.
    assert_eq!(v["question"], "U₂(3,1)");
    assert_eq!(v["cell"], "(3,1)");
    assert_eq!((v["row"].as_u64(), v["col"].as_u64()), (Some(1), Some(2)));
    assert_eq!(
        (v["sweep"].as_u64(), v["fixed_point"].as_bool()),
        (Some(2), Some(false))
    );
    assert_eq!(v["answer"], 96.0);
    assert!(v["action"].is_null());
    assert_eq!(v["policy"], "optimal");
    assert_eq!(v["findings"][0]["kind"], "no_discount");
    assert!((v["findings"][0]["value"].as_f64().unwrap() - 96.0).abs() < 1e-9);
    // The notes' U31 = 97.56 at the fixed point.
    let v = json(&[
        "exercise",
        "check",
        "--preset",
        "robot-world-stay",
        "--cell",
        "(3,1)",
        "--fixed-point",
        "--answer",
        "97.56",
        "--decimals",
        "2",
        "--format",
        "json",
    ]);
    assert_eq!(v["correct"], true);
    assert_eq!(v["diagnosis"], serde_json::json!(["correct"]));
    // Q with --action, another action's Q is wrong_action.
    let e = Exercise::new(
        preset("aima-4x3"),
        question(
            0,
            1,
            Ask::QValue(Action::Right),
            Solver::ValueIteration,
            Stage::Sweep(3),
            3,
        ),
    )
    .unwrap();
    let up = Exercise::new(
        preset("aima-4x3"),
        question(
            0,
            1,
            Ask::QValue(Action::Up),
            Solver::ValueIteration,
            Stage::Sweep(3),
            3,
        ),
    )
    .unwrap();
    let up = format!("{:.3}", up.expected().number().unwrap());
    let v = json(&[
        "exercise",
        "check",
        "--preset",
        "aima-4x3",
        "--cell",
        "(2,3)",
        "--sweep",
        "3",
        "--action",
        "right",
        "--answer",
        &up,
        "--decimals",
        "3",
        "--format",
        "json",
    ]);
    assert!((v["expected"].as_f64().unwrap() - e.expected().number().unwrap()).abs() < 1e-12);
    assert_eq!(v["diagnosis"], serde_json::json!(["wrong_action"]));
    // The random policy's evaluation, exactly: Sutton & Barto's −14.
    let v = json(&[
        "exercise",
        "check",
        "--preset",
        "sutton-barto-4x4",
        "--cell",
        "(2,4)",
        "--fixed-point",
        "--policy",
        "random",
        "--answer",
        "-14",
        "--format",
        "json",
    ]);
    assert_eq!(v["correct"], true);
    // An action as the answer: the greedy arrow.
    let v = json(&[
        "exercise",
        "check",
        "--preset",
        "aima-4x3",
        "--cell",
        "(1,1)",
        "--fixed-point",
        "--answer",
        "up",
        "--format",
        "json",
    ]);
    assert_eq!(v["correct"], true);
    assert_eq!(v["expected"], "up");
    // Text output names the question and the diagnosis.
    let CliRun { code, out, err: _ } = rl_lab(&[
        "exercise",
        "check",
        "--preset",
        "robot-world-stay",
        "--cell",
        "(3,1)",
        "--sweep",
        "2",
        "--answer",
        "96",
    ]);
    assert_eq!(code, 0);
    assert!(
        out.contains("What is U₂(3,1)") && out.contains("Diagnosis: no_discount"),
        "{out}"
    );
    // Flags override the layout: with --gamma 1 the same 96 is correct.
    let v = json(&[
        "exercise",
        "check",
        "--preset",
        "robot-world-stay",
        "--gamma",
        "1",
        "--cell",
        "(3,1)",
        "--sweep",
        "2",
        "--answer",
        "96",
        "--format",
        "json",
    ]);
    assert_eq!(v["correct"], true);
}

#[test]
fn cli_exercise_errors_are_one_line() {
    let base = ["exercise", "check", "--preset", "aima-4x3"];
    let with = |extra: &[&'static str]| -> Vec<&'static str> { base.iter().chain(extra).copied().collect() };
    fails_with(
        &with(&["--cell", "(2,2)", "--sweep", "2", "--answer", "0.5"]),
        "cell (2,2) is a wall",
    );
    fails_with(
        &with(&["--cell", "(1,1)", "--sweep", "0", "--answer", "0.5"]),
        "sweep 0 is U₀ = 0",
    );
    fails_with(
        &with(&["--cell", "2;0", "--sweep", "2", "--answer", "0.5"]),
        "bad cell `2;0`",
    );
    fails_with(
        &with(&["--cell", "9,9", "--sweep", "2", "--answer", "0.5"]),
        "cell 9,9 is outside the 4 × 3 grid",
    );
    fails_with(
        &with(&["--cell", "(1,1)", "--sweep", "2", "--answer", "lots"]),
        "is not an answer",
    );
    fails_with(
        &with(&["--cell", "(4,3)", "--sweep", "2", "--action", "up", "--answer", "1"]),
        "cell (4,3) is a terminal",
    );
    fails_with(
        &with(&["--cell", "(1,1)", "--sweep", "2", "--action", "up", "--answer", "up"]),
        "answer with a number",
    );
    fails_with(
        &[
            "exercise", "check", "--preset", "nope", "--cell", "(1,1)", "--sweep", "1", "--answer", "1",
        ],
        "no preset `nope`",
    );
    // Neither --sweep nor --fixed-point is a usage error (clap: exit 2).
    let CliRun { code, out: _, err: _ } = rl_lab(&with(&["--cell", "(1,1)", "--answer", "0.5"]));
    assert_eq!(code, 2);
}

#[test]
fn cli_exercise_sheet() {
    let CliRun { code, out: md, err } = rl_lab(&[
        "exercise",
        "sheet",
        "--preset",
        "robot-world-stay",
        "--solutions",
        "--format",
        "markdown",
    ]);
    assert_eq!(code, 0, "{err}");
    assert!(md.contains("Answer: **U*(3,1) = 97.5610**"), "{md}");
    let CliRun { code, out: tex, err: _ } = rl_lab(&[
        "exercise",
        "sheet",
        "--preset",
        "aima-4x3",
        "--sweeps",
        "1",
        "--cells",
        "(1,1);(3,3)",
        "--format",
        "latex",
    ]);
    assert_eq!(code, 0);
    assert!(balanced_latex(&tex));
    assert!(
        tex.contains("\\item $U_{1}(1,1) = \\underline{\\hspace{6em}}$"),
        "{tex}"
    );
    assert!(!tex.contains("0.705"));
    fails_with(
        &[
            "exercise", "sheet", "--preset", "aima-4x3", "--cells", "(2,2)", "--format", "markdown",
        ],
        "cell (2,2) is a wall",
    );
    fails_with(
        &[
            "exercise", "sheet", "--preset", "aima-4x3", "--cells", "x", "--format", "markdown",
        ],
        "bad cell `x`",
    );
}

#[test]
fn cli_puzzles() {
    let v = json(&[
        "puzzle",
        "check",
        "--preset",
        "cs188-discount",
        "--goal",
        "close-risky",
        "--gamma",
        "0.3",
        "--noise",
        "0",
        "--living-reward",
        "0",
        "--format",
        "json",
    ]);
    assert_eq!(v["achieved"], true);
    assert_eq!(v["path"], serde_json::json!([[3, 0], [3, 1], [3, 2], [2, 2]]));
    assert_eq!(v["ends_at"], serde_json::json!([2, 2]));
    // JSON keeps 0-based rows and columns; the words name cells as the
    // sheets and tables do, in the notes' (column,row) from the bottom left.
    let words = v["explanation"].as_str().unwrap();
    assert!(
        words.contains("from (1,2) the path") && words.contains("exit at (3,3)"),
        "{words}"
    );
    let text = rl_lab(&[
        "puzzle",
        "check",
        "--preset",
        "cs188-discount",
        "--goal",
        "close-risky",
        "--gamma",
        "0.3",
        "--noise",
        "0",
        "--living-reward",
        "0",
    ]);
    assert!(text.out.contains("path: (1,2) → (2,2) → (3,2) → (3,3)"), "{}", text.out);
    let v = json(&[
        "puzzle",
        "check",
        "--preset",
        "cs188-discount",
        "--goal",
        "avoid-exits",
        "--gamma",
        "0.9",
        "--noise",
        "0.2",
        "--living-reward",
        "2",
        "--format",
        "json",
    ]);
    assert_eq!(v["achieved"], true);
    assert!(v["ends_at"].is_null());
    let v = json(&[
        "puzzle",
        "check",
        "--preset",
        "cs188-bridge",
        "--goal",
        "cross-bridge",
        "--gamma",
        "0.9",
        "--noise",
        "0.2",
        "--living-reward",
        "0",
        "--format",
        "json",
    ]);
    assert_eq!(v["achieved"], false);
    assert_eq!(v["ends_at"], serde_json::json!([1, 0]));
    let v = json(&[
        "puzzle",
        "check",
        "--preset",
        "cs188-bridge",
        "--goal",
        "cross-bridge-discount-only",
        "--not-possible",
        "--format",
        "json",
    ]);
    assert_eq!(v["achieved"], true);
    fails_with(
        &[
            "puzzle",
            "check",
            "--preset",
            "cs188-bridge",
            "--goal",
            "fly",
            "--gamma",
            "0.9",
            "--noise",
            "0",
            "--living-reward",
            "0",
        ],
        "no puzzle `fly` on cs188-bridge",
    );
    fails_with(
        &[
            "puzzle",
            "check",
            "--preset",
            "cs188-discount",
            "--goal",
            "avoid-exits",
            "--gamma",
            "1",
            "--noise",
            "0.2",
            "--living-reward",
            "1",
        ],
        "do not converge",
    );
    let CliRun { code, out, err: _ } = rl_lab(&["puzzle", "list"]);
    assert_eq!(code, 0);
    for p in PUZZLES {
        assert!(
            out.contains(p.id) && out.contains(p.title),
            "{} missing from\n{out}",
            p.id
        );
    }
}

/// A LaTeX sheet sets every negative number with a minus sign (in math
/// mode, never a hyphen in text) and breaks each action's line of a worked
/// update before its numbers, so no line of an `align*` runs far past a
/// page's margin. (No TeX engine is installed here: the source's structure
/// is checked.)
#[test]
fn latex_sheets_set_minus_signs_and_break_long_update_lines() {
    for preset in ["aima-4x3", "cs188-bridge", "robot-world-stay", "cliff-walking"] {
        let run = rl_lab(&[
            "exercise",
            "sheet",
            "--preset",
            preset,
            "--sweeps",
            "2",
            "--solutions",
            "--format",
            "latex",
        ]);
        assert_eq!(run.code, 0, "{preset}: {}", run.err);
        let mut in_align = false;
        for line in run.out.lines() {
            if line.starts_with("\\begin{align*}") {
                in_align = true;
            } else if line.starts_with("\\end{align*}") {
                in_align = false;
            } else if in_align {
                // What is set: a command (\cdot, \gamma) is one symbol, braces and & none.
                let mut shown = 0;
                let mut chars = line.chars().peekable();
                while let Some(ch) = chars.next() {
                    match ch {
                        '\\' => {
                            while chars.peek().is_some_and(|c| c.is_ascii_alphabetic()) {
                                chars.next();
                            }
                            shown += 1;
                        }
                        '{' | '}' | '&' => {}
                        _ => shown += 1,
                    }
                }
                assert!(shown <= 90, "{preset}: a line of {shown} symbols: {line}");
            } else {
                // Text: a hyphen before a digit only inside $…$.
                for (i, _) in line
                    .match_indices('-')
                    .filter(|(i, _)| line[i + 1..].chars().next().is_some_and(|c| c.is_ascii_digit()))
                {
                    let dollars = line[..i].matches('$').count() - line[..i].matches("\\$").count();
                    assert!(dollars % 2 == 1, "{preset}: a hyphen for a minus in text: {line}");
                }
            }
        }
    }
}
