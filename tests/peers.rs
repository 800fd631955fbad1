//! The peers' own test data as regression tests: the numbers that
//! aima-python's MDP tests and UC Berkeley CS188's value-iteration
//! autograder expect, re-typed here as tables (each names the repository
//! and file it comes from) and checked against the core's solvers and, for
//! one case, the `rl-lab solve` command line.
//!
//! **Conventions, and how they are modelled here.**
//! - aima-python's `GridMDP` takes its grid top row first but names states
//!   (x, y) from the bottom left: (x, y) is this project's (row, col) =
//!   (rows − 1 − y, x). Its grids use γ = 0.9 (the class default, not AIMA's
//!   γ = 1), 0.8 intended and 0.1 to each side, R(s) paid in s and U(t) = R(t)
//!   for a terminal: the layout format's `state` convention. Its
//!   `value_iteration(mdp, ε)` sweeps synchronously until the sweep's max
//!   |ΔU| ≤ ε(1 − γ)/γ and returns the utilities *before* that last sweep,
//!   so the comparison here does the same.
//! - CS188 pays R(s, a, s') with a terminal "exit" action: the living reward
//!   for every move from an open cell, the cell's number for the exit from a
//!   terminal cell. From V_0 = 0 that is the `state` convention exactly:
//!   V_k(t) = R(t) from k = 1 on, and the exit's Q value is R(t). Its tables
//!   print the grid top row first (as the layout format writes it), V_k after
//!   k batch sweeps and Q_k(s, a) computed from V_k, to 4 decimals.

mod common;

use common::rl_lab_json;
use rl_lab::gridworld::{layout, Action, GridModel, Gridworld};
use rl_lab::mdp::Model;
use rl_lab::solve::{self, PolicyIteration, Stopping, SweepMode, ValueIteration};
use std::collections::HashMap;

// ---------------------------------------------------------------------------
// aima-python (aimacode/aima-python): tests/test_mdp.py as of commit
// 089da5e388b3654efe8af8576dc5be549b1772b1, which tests four grids (later
// versions keep the first; tests/test_mdp4e.py has the same four tables), and
// the grid of `sequential_decision_environment` and the algorithms in mdp.py.
// The numbers are written in their shortest form for the same f64.
// ---------------------------------------------------------------------------

/// An aima-python state (x, y): x the column from the left, y the row from
/// the bottom, both from 0.
type Xy = (usize, usize);
/// An aima-python action: the (dx, dy) it moves by, y up.
type Move = (i32, i32);

/// One of aima-python's `GridMDP`s with what its tests expect.
struct AimaCase {
    name: &'static str,
    /// The grid in this project's layout format (the same rows, top first).
    layout: &'static str,
    /// `value_iteration(mdp, .01)`: U at (x, y).
    values: &'static [(Xy, f64)],
    /// `to_arrows(best_policy(mdp, value_iteration(mdp, .01)))`, top row
    /// first: `>` east, `^` north, `<` west, `v` south, `.` a terminal, and
    /// `#` for its `None` (an obstacle).
    arrows: &'static [&'static str],
    /// `policy_iteration(mdp)`: the action at (x, y) as the (dx, dy) it moves
    /// by, `None` at the terminals (not tested for every grid).
    policy: Option<&'static [(Xy, Option<Move>)]>,
}

/// mdp.py's `sequential_decision_environment` (AIMA's Figure 17.1 with
/// R = −0.04) and tests/test_mdp.py's expectations for it.
const AIMA_4X3: AimaCase = AimaCase {
    name: "sequential_decision_environment",
    layout: "\
gamma: 0.9
noise: 0.2
noise_model: perpendicular
living_reward: -0.04
reward_convention: state
. . . +1
. # . -1
S . . .
",
    values: &[
        ((3, 2), 1.0),
        ((3, 1), -1.0),
        ((3, 0), 0.12958868267972745),
        ((0, 1), 0.3981020383060546),
        ((0, 2), 0.5092854564622092),
        ((1, 0), 0.25348746162470537),
        ((0, 0), 0.2954354062836363),
        ((1, 2), 0.6495806461716868),
        ((2, 0), 0.34461306281476806),
        ((2, 1), 0.48643676237737926),
        ((2, 2), 0.7953609368471095),
    ],
    arrows: &[">>>.", "^#^.", "^>^<"],
    policy: Some(&[
        ((0, 0), Some((0, 1))),
        ((0, 1), Some((0, 1))),
        ((0, 2), Some((1, 0))),
        ((1, 0), Some((1, 0))),
        ((1, 2), Some((1, 0))),
        ((2, 0), Some((0, 1))),
        ((2, 1), Some((0, 1))),
        ((2, 2), Some((1, 0))),
        ((3, 0), Some((-1, 0))),
        ((3, 1), None),
        ((3, 2), None),
    ]),
};

/// tests/test_mdp.py's `sequential_decision_environment_1`: the 4 × 3 grid
/// with R = −0.1.
const AIMA_4X3_R01: AimaCase = AimaCase {
    name: "sequential_decision_environment_1",
    layout: "\
gamma: 0.9
noise: 0.2
noise_model: perpendicular
living_reward: -0.1
reward_convention: state
. . . +1
. # . -1
S . . .
",
    values: &[
        ((3, 2), 1.0),
        ((3, 1), -1.0),
        ((3, 0), -0.0897388258468311),
        ((0, 1), 0.14641970739896784),
        ((0, 2), 0.30596200514385086),
        ((1, 0), 0.010092796415625799),
        ((0, 0), 0.00633408092008296),
        ((1, 2), 0.5073901933808274),
        ((2, 0), 0.1507224214521201),
        ((2, 1), 0.35830904365421257),
        ((2, 2), 0.7167549361899784),
    ],
    arrows: &[">>>.", "^#^.", "^>^<"],
    policy: Some(&[
        ((0, 0), Some((0, 1))),
        ((0, 1), Some((0, 1))),
        ((0, 2), Some((1, 0))),
        ((1, 0), Some((1, 0))),
        ((1, 2), Some((1, 0))),
        ((2, 0), Some((0, 1))),
        ((2, 1), Some((0, 1))),
        ((2, 2), Some((1, 0))),
        ((3, 0), Some((-1, 0))),
        ((3, 1), None),
        ((3, 2), None),
    ]),
};

/// tests/test_mdp.py's `sequential_decision_environment_2`: the 4 × 3 grid
/// with R = −2, where diving into −1 beats walking round.
const AIMA_4X3_R2: AimaCase = AimaCase {
    name: "sequential_decision_environment_2",
    layout: "\
gamma: 0.9
noise: 0.2
noise_model: perpendicular
living_reward: -2
reward_convention: state
. . . +1
. # . -1
S . . .
",
    values: &[
        ((3, 2), 1.0),
        ((3, 1), -1.0),
        ((3, 0), -3.5141584808407855),
        ((0, 1), -7.800000957473718),
        ((0, 2), -6.106429359605883),
        ((1, 0), -7.101254958037676),
        ((0, 0), -8.58722445327832),
        ((1, 2), -3.965354712124581),
        ((2, 0), -5.309946880290163),
        ((2, 1), -3.3543366255753995),
        ((2, 2), -1.7383376462930498),
    ],
    arrows: &[">>>.", "^#>.", ">>>^"],
    policy: Some(&[
        ((0, 0), Some((1, 0))),
        ((0, 1), Some((0, 1))),
        ((0, 2), Some((1, 0))),
        ((1, 0), Some((1, 0))),
        ((1, 2), Some((1, 0))),
        ((2, 0), Some((1, 0))),
        ((2, 1), Some((1, 0))),
        ((2, 2), Some((1, 0))),
        ((3, 0), Some((0, 1))),
        ((3, 1), None),
        ((3, 2), None),
    ]),
};

/// tests/test_mdp.py's `sequential_decision_environment_3`: a 6 × 5 grid of
/// per-cell rewards (−0.1 where the layout writes `.`) with four terminals,
/// 1.0 and 3.0 in the middle row, −1.0 at the top left and bottom right.
const AIMA_6X5: AimaCase = AimaCase {
    name: "sequential_decision_environment_3",
    layout: "\
gamma: 0.9
noise: 0.2
noise_model: perpendicular
living_reward: -0.1
reward_convention: state
-1   .  .  .    .  r0.5
.    #  #  r-0.5 . .
.    #  +1 +3   #  .
.    .  .  #    #  .
r0.5 .  .  .    .  -1
",
    values: &[
        ((0, 0), 4.350592130345558),
        ((0, 1), 3.640700980321895),
        ((0, 2), 3.0734806370346943),
        ((0, 3), 2.5754335063434937),
        ((0, 4), -1.0),
        ((1, 0), 3.640700980321895),
        ((1, 1), 3.129579352304856),
        ((1, 4), 2.0787517066719916),
        ((2, 0), 3.0259220379893352),
        ((2, 1), 2.5926103577982897),
        ((2, 2), 1.0),
        ((2, 4), 2.507774181360808),
        ((3, 0), 2.5336747364500076),
        ((3, 2), 3.0),
        ((3, 3), 2.292172805400873),
        ((3, 4), 2.996383110867515),
        ((4, 0), 2.1014575936349886),
        ((4, 3), 3.1297590518608907),
        ((4, 4), 3.6408806798779287),
        ((5, 0), -1.0),
        ((5, 1), 2.5756132058995282),
        ((5, 2), 3.0736603365907276),
        ((5, 3), 3.6408806798779287),
        ((5, 4), 4.350771829901593),
    ],
    arrows: &[".>>>>>", "v##>>^", "v#..#^", "v<v##^", "<<<<<."],
    policy: None,
};

const AIMA_CASES: [&AimaCase; 4] = [&AIMA_4X3, &AIMA_4X3_R01, &AIMA_4X3_R2, &AIMA_6X5];

/// aima-python's ε for these tests and its γ.
const AIMA_EPSILON: f64 = 0.01;
const AIMA_GAMMA: f64 = 0.9;

/// (x, y) from the bottom left to this project's state index.
fn aima_index(g: &Gridworld, (x, y): Xy) -> usize {
    g.index(g.rows() - 1 - y, x)
}

/// aima-python's move vector (dx, dy), y up, as this project's action.
fn aima_action((dx, dy): Move) -> Action {
    match (dx, dy) {
        (0, 1) => Action::Up,
        (1, 0) => Action::Right,
        (0, -1) => Action::Down,
        (-1, 0) => Action::Left,
        other => panic!("not an aima-python orientation: {other:?}"),
    }
}

/// aima-python's `orientations`: east, north, west, south.
const AIMA_ORIENTATIONS: [Action; 4] = [Action::Right, Action::Up, Action::Left, Action::Down];

fn aima_arrow(c: char) -> Option<Action> {
    match c {
        '^' => Some(Action::Up),
        '>' => Some(Action::Right),
        'v' => Some(Action::Down),
        '<' => Some(Action::Left),
        '.' | '#' => None,
        other => panic!("not an aima-python arrow: {other}"),
    }
}

fn parsed(text: &str, what: &str) -> Gridworld {
    layout::parse(text).unwrap_or_else(|e| panic!("{what}: {e}"))
}

/// aima-python's `value_iteration(mdp, ε)`: synchronous sweeps from U = 0
/// until a sweep's max |ΔU| ≤ ε(1 − γ)/γ; the answer is that sweep's input.
fn aima_value_iteration(model: &GridModel) -> (Vec<f64>, usize) {
    let threshold = AIMA_EPSILON * (1.0 - AIMA_GAMMA) / AIMA_GAMMA;
    let mut vi = ValueIteration::new(model.num_states(), SweepMode::Synchronous);
    loop {
        let residual = vi.sweep(model);
        if residual <= threshold {
            return (vi.last_start().to_vec(), vi.sweeps());
        }
        assert!(vi.sweeps() < 10_000, "aima-python's value iteration did not stop");
    }
}

#[test]
fn aima_python_value_iteration_utilities_reproduce_to_1e_12() {
    for case in AIMA_CASES {
        let g = parsed(case.layout, case.name);
        assert_eq!(g.params().discount, AIMA_GAMMA);
        let model = g.model();
        let (u, _) = aima_value_iteration(&model);
        // The expected table names every state, so the obstacles line up too.
        let states = g.cells().iter().filter(|c| !c.is_wall()).count();
        assert_eq!(case.values.len(), states, "{}", case.name);
        for &(xy, want) in case.values {
            let s = aima_index(&g, xy);
            assert!(!g.cells()[s].is_wall(), "{}: {xy:?} is a wall here", case.name);
            assert!(
                (u[s] - want).abs() < 1e-12,
                "{}: U{xy:?} = {} here, aima-python expects {want}",
                case.name,
                u[s]
            );
        }
    }
}

#[test]
fn aima_python_best_policy_arrows_are_the_greedy_policy_here_read_in_its_tie_order() {
    let mut ties = Vec::new();
    for case in AIMA_CASES {
        let g = parsed(case.layout, case.name);
        let model = g.model();
        let (u, _) = aima_value_iteration(&model);
        let greedy = solve::greedy(&model, &u);
        assert_eq!(case.arrows.len(), g.rows(), "{}", case.name);
        for (row, line) in case.arrows.iter().enumerate() {
            assert_eq!(line.chars().count(), g.cols(), "{} row {row}", case.name);
            for (col, c) in line.chars().enumerate() {
                let s = g.index(row, col);
                assert_eq!(c == '#', g.cell(row, col).is_wall(), "{} ({row}, {col})", case.name);
                assert_eq!(c == '.', g.cell(row, col).is_terminal(), "{} ({row}, {col})", case.name);
                let want = aima_arrow(c);
                // aima-python's `argmax` takes the first maximiser in its
                // `orientations` order; this project's tie set, read in that
                // order, must give the same action.
                let aima_pick = AIMA_ORIENTATIONS
                    .into_iter()
                    .find(|a| greedy.ties[s].contains(&a.index()));
                assert_eq!(aima_pick, want, "{} ({row}, {col})", case.name);
                if greedy.ties[s].len() > 1 {
                    ties.push((case.name, (row, col), greedy.ties[s].clone()));
                }
            }
        }
    }
    // The two ties, both at the 6 × 5 grid's 0.5 corners. At the top right
    // (aima (5, 4)), up and right both stay put with 0.9 and slip with 0.1,
    // to (4, 4) or to (5, 3); those two have equal utilities, since from
    // either the best move enters the corner with 0.8, stays with 0.1 and
    // slips to (4, 3) with 0.1, the same equation. The bottom left is the
    // same with down and left. This project's own tie-break (action order)
    // says up and down; aima-python's says east and west.
    let env3 = "sequential_decision_environment_3";
    let up_right = vec![Action::Up.index(), Action::Right.index()];
    let down_left = vec![Action::Down.index(), Action::Left.index()];
    assert_eq!(ties, [(env3, (0, 5), up_right), (env3, (4, 0), down_left)]);
}

#[test]
fn aima_python_policy_iteration_policies_are_the_policy_iteration_result_here() {
    let mut checked = 0;
    for case in AIMA_CASES {
        let Some(policy) = case.policy else { continue };
        let g = parsed(case.layout, case.name);
        let model = g.model();
        let mut pi = PolicyIteration::new(&model);
        let solution = pi.run(&model, &Stopping::default()).unwrap();
        assert!(solution.converged(), "{}", case.name);
        let states = g.cells().iter().filter(|c| !c.is_wall()).count();
        assert_eq!(policy.len(), states, "{}", case.name);
        for &(xy, want) in policy {
            let s = aima_index(&g, xy);
            assert_eq!(
                pi.policy()[s].map(Action::from_index),
                want.map(aima_action),
                "{}: π{xy:?}",
                case.name
            );
            checked += 1;
        }
    }
    assert_eq!(checked, 33);
}

// ---------------------------------------------------------------------------
// UC Berkeley CS188, the reinforcement-learning project's question 1
// (value iteration): test_cases/q1/*.test and *.solution, as carried
// unchanged by the students' copies of the project, e.g.
// rachelwoolman/Reinforcement-Learning-Pacman and Jack-Kiefer/rl (the same
// numbers in both).
// ---------------------------------------------------------------------------

/// One autograder case.
struct Cs188Case {
    name: &'static str,
    /// The .test file's grid, discount, noise and livingReward in this
    /// project's layout format (`_` is `.`, a number a terminal).
    layout: &'static str,
    /// The .solution file's tables, top row first: after a line naming the
    /// table (`values_k_K`, `q_values_k_K_action_A`), one line per grid row,
    /// `#` for a wall (CS188 prints `__________`) and `x` for an action the
    /// state does not have (CS188's `illegal`). The exit action's Q values
    /// are the same table at every K in the solution files (R of each
    /// terminal), so they are given once, as `q_values_action_exit`; the
    /// `policy` table is π at K = 100.
    solution: &'static str,
}

/// The sweep counts the solution files print tables for.
const CS188_KS: [usize; 11] = [0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 100];

/// CS188's action names and this project's actions.
const CS188_ACTIONS: [(&str, Action); 4] = [
    ("north", Action::Up),
    ("east", Action::Right),
    ("south", Action::Down),
    ("west", Action::Left),
];

/// The tables print 4 decimals: a value that reproduces is within half a
/// unit of the last place.
const CS188_PRINTED: f64 = 0.5e-4 + 1e-12;

fn cs188_tables(case: &Cs188Case) -> HashMap<&'static str, Vec<Vec<&'static str>>> {
    let mut tables: HashMap<&str, Vec<Vec<&str>>> = HashMap::new();
    let mut current = None;
    for line in case.solution.lines().filter(|l| !l.trim().is_empty()) {
        if line.starts_with(' ') {
            let name = current.unwrap_or_else(|| panic!("{}: a row before any table name", case.name));
            tables.get_mut(name).unwrap().push(line.split_whitespace().collect());
        } else {
            let name = line.trim();
            assert!(tables.insert(name, Vec::new()).is_none(), "{}: {name} twice", case.name);
            current = Some(name);
        }
    }
    tables
}

/// The table `name`, checked to have the grid's shape.
fn cs188_table<'t>(
    tables: &'t HashMap<&str, Vec<Vec<&'static str>>>,
    case: &Cs188Case,
    g: &Gridworld,
    name: &str,
) -> &'t [Vec<&'static str>] {
    let table = tables
        .get(name)
        .unwrap_or_else(|| panic!("{}: no table {name}", case.name));
    assert_eq!(table.len(), g.rows(), "{} {name}", case.name);
    for row in table {
        assert_eq!(row.len(), g.cols(), "{} {name}", case.name);
    }
    table
}

/// Compares one printed table with `value(s)` (`None` where the state has no
/// such value: printed `x`); walls must be `#`. Returns the numbers compared.
fn cs188_compare(
    case: &Cs188Case,
    g: &Gridworld,
    name: &str,
    table: &[Vec<&str>],
    value: impl Fn(usize) -> Option<f64>,
) -> usize {
    let mut numbers = 0;
    for (row, line) in table.iter().enumerate() {
        for (col, token) in line.iter().enumerate() {
            let s = g.index(row, col);
            let at = format!("{} {name} at (row {row}, col {col})", case.name);
            if g.cell(row, col).is_wall() {
                assert_eq!(*token, "#", "{at}: a wall here");
                continue;
            }
            match (*token, value(s)) {
                ("x", None) => {}
                ("x", Some(got)) => panic!("{at}: CS188 has no such value, here {got}"),
                (printed, got) => {
                    let want: f64 = printed.parse().unwrap_or_else(|_| panic!("{at}: {printed:?}"));
                    let got = got.unwrap_or_else(|| panic!("{at}: CS188 prints {want}, here there is none"));
                    assert!(
                        (got - want).abs() <= CS188_PRINTED,
                        "{at}: {got} here, CS188 prints {printed}"
                    );
                    numbers += 1;
                }
            }
        }
    }
    numbers
}

/// Every table of a case: V_K and Q_K(·, a) after K synchronous sweeps from
/// U = 0, the exit values, and π_100. Returns the numbers compared.
fn check_cs188(case: &Cs188Case) -> usize {
    let g = parsed(case.layout, case.name);
    let model = g.model();
    let tables = cs188_tables(case);
    let mut vi = ValueIteration::new(model.num_states(), SweepMode::Synchronous);
    let mut numbers = 0;
    for k in CS188_KS {
        while vi.sweeps() < k {
            vi.sweep(&model);
        }
        let u = vi.utility();
        let name = format!("values_k_{k}");
        numbers += cs188_compare(case, &g, &name, cs188_table(&tables, case, &g, &name), |s| Some(u[s]));
        let q = solve::q_values(&model, u);
        for (word, action) in CS188_ACTIONS {
            let name = format!("q_values_k_{k}_action_{word}");
            let table = cs188_table(&tables, case, &g, &name);
            numbers += cs188_compare(case, &g, &name, table, |s| q[s].as_ref().map(|q| q[action.index()]));
        }
    }
    // The exit's Q value is R(t): this project's fixed U(t), which V_100 shows.
    let u = vi.utility();
    let table = cs188_table(&tables, case, &g, "q_values_action_exit");
    numbers += cs188_compare(case, &g, "q_values_action_exit", table, |s| {
        model.is_terminal(s).then(|| model.terminal_utility(s))
    });
    numbers += cs188_compare(case, &g, "q_values_action_exit (as V_100)", table, |s| {
        model.is_terminal(s).then(|| u[s])
    });
    // π_100: the greedy policy of V_100, with no ties anywhere CS188 moves.
    let greedy = solve::greedy(&model, u);
    for (row, line) in cs188_table(&tables, case, &g, "policy").iter().enumerate() {
        for (col, word) in line.iter().enumerate() {
            let s = g.index(row, col);
            let want = match *word {
                "#" => {
                    assert!(g.cell(row, col).is_wall(), "{} policy ({row}, {col})", case.name);
                    continue;
                }
                "exit" => None,
                w => Some(
                    CS188_ACTIONS
                        .iter()
                        .find(|(name, _)| *name == w)
                        .unwrap_or_else(|| panic!("{}: no action {w}", case.name))
                        .1
                        .index(),
                ),
            };
            if want.is_some() {
                assert_eq!(greedy.ties[s].len(), 1, "{} ({row}, {col}) has tied actions", case.name);
            }
            assert_eq!(greedy.action[s], want, "{} policy at (row {row}, col {col})", case.name);
        }
    }
    numbers
}

#[test]
fn cs188_tinygrid_values_q_values_and_policy_reproduce() {
    // 3 states, 2 of them terminals: 1 open state with 4 actions.
    assert_eq!(check_cs188(&TINYGRID), 11 * (3 + 4) + 2 * 2);
}

#[test]
fn cs188_tinygrid_noisy_values_q_values_and_policy_reproduce() {
    assert_eq!(check_cs188(&TINYGRID_NOISY), 11 * (3 + 4) + 2 * 2);
}

#[test]
fn cs188_bridge_values_q_values_and_policy_reproduce() {
    // 17 states, 12 of them terminals: 5 open states with 4 actions.
    assert_eq!(check_cs188(&BRIDGE), 11 * (17 + 5 * 4) + 2 * 12);
}

#[test]
fn cs188_discount_grid_values_q_values_and_policy_reproduce() {
    // 22 states, 7 of them terminals: 15 open states with 4 actions.
    assert_eq!(check_cs188(&DISCOUNT_GRID), 11 * (22 + 15 * 4) + 2 * 7);
}

/// The CLI's `--sweeps 100` JSON against the discount grid's K = 100
/// tables: utilities, Q values and policy as the command line prints them.
#[test]
fn cs188_discount_grid_k100_tables_reproduce_through_the_cli() {
    let case = &DISCOUNT_GRID;
    let g = parsed(case.layout, case.name);
    let tables = cs188_tables(case);
    let path = std::env::temp_dir().join(format!("rl-lab-peers-{}-discountgrid.txt", std::process::id()));
    std::fs::write(&path, case.layout).unwrap();
    let v = rl_lab_json(&["solve", path.to_str().unwrap(), "--sweeps", "100", "--format", "json"]);
    std::fs::remove_file(&path).ok();
    assert_eq!(v["sweeps"], 100);
    let mut numbers = cs188_compare(
        case,
        &g,
        "values_k_100 (CLI)",
        cs188_table(&tables, case, &g, "values_k_100"),
        |s| {
            let (r, c) = g.position(s);
            v["utilities"][r][c].as_f64()
        },
    );
    for (word, action) in CS188_ACTIONS {
        let name = format!("q_values_k_100_action_{word}");
        numbers += cs188_compare(case, &g, &name, cs188_table(&tables, case, &g, &name), |s| {
            let (r, c) = g.position(s);
            v["q_values"][r][c][action.name()].as_f64()
        });
    }
    assert_eq!(numbers, 22 + 15 * 4);
    for (row, line) in cs188_table(&tables, case, &g, "policy").iter().enumerate() {
        for (col, word) in line.iter().enumerate() {
            let printed = &v["policy"][row][col];
            let want = match *word {
                "#" | "exit" => serde_json::Value::Null,
                w => {
                    let action = CS188_ACTIONS.iter().find(|(name, _)| *name == w).unwrap().1;
                    serde_json::Value::from(action.name())
                }
            };
            assert_eq!(*printed, want, "CLI policy at (row {row}, col {col})");
        }
    }
}

/// `test_cases/q1/1-tinygrid.test` (its grid, discount, noise and livingReward)
/// and `test_cases/q1/1-tinygrid.solution` (the tables).
const TINYGRID: Cs188Case = Cs188Case {
    name: "1-tinygrid",
    layout: "\
noise_model: perpendicular
reward_convention: state
gamma: 0.5
noise: 0
living_reward: 0
-10
S
+10
",
    solution: "
values_k_0
      0.0000
      0.0000
      0.0000
q_values_k_0_action_north
           x
      0.0000
           x
q_values_k_0_action_east
           x
      0.0000
           x
q_values_k_0_action_south
           x
      0.0000
           x
q_values_k_0_action_west
           x
      0.0000
           x
values_k_1
    -10.0000
      0.0000
     10.0000
q_values_k_1_action_north
           x
     -5.0000
           x
q_values_k_1_action_east
           x
      0.0000
           x
q_values_k_1_action_south
           x
      5.0000
           x
q_values_k_1_action_west
           x
      0.0000
           x
values_k_2
    -10.0000
      5.0000
     10.0000
q_values_k_2_action_north
           x
     -5.0000
           x
q_values_k_2_action_east
           x
      2.5000
           x
q_values_k_2_action_south
           x
      5.0000
           x
q_values_k_2_action_west
           x
      2.5000
           x
values_k_3
    -10.0000
      5.0000
     10.0000
q_values_k_3_action_north
           x
     -5.0000
           x
q_values_k_3_action_east
           x
      2.5000
           x
q_values_k_3_action_south
           x
      5.0000
           x
q_values_k_3_action_west
           x
      2.5000
           x
values_k_4
    -10.0000
      5.0000
     10.0000
q_values_k_4_action_north
           x
     -5.0000
           x
q_values_k_4_action_east
           x
      2.5000
           x
q_values_k_4_action_south
           x
      5.0000
           x
q_values_k_4_action_west
           x
      2.5000
           x
values_k_5
    -10.0000
      5.0000
     10.0000
q_values_k_5_action_north
           x
     -5.0000
           x
q_values_k_5_action_east
           x
      2.5000
           x
q_values_k_5_action_south
           x
      5.0000
           x
q_values_k_5_action_west
           x
      2.5000
           x
values_k_6
    -10.0000
      5.0000
     10.0000
q_values_k_6_action_north
           x
     -5.0000
           x
q_values_k_6_action_east
           x
      2.5000
           x
q_values_k_6_action_south
           x
      5.0000
           x
q_values_k_6_action_west
           x
      2.5000
           x
values_k_7
    -10.0000
      5.0000
     10.0000
q_values_k_7_action_north
           x
     -5.0000
           x
q_values_k_7_action_east
           x
      2.5000
           x
q_values_k_7_action_south
           x
      5.0000
           x
q_values_k_7_action_west
           x
      2.5000
           x
values_k_8
    -10.0000
      5.0000
     10.0000
q_values_k_8_action_north
           x
     -5.0000
           x
q_values_k_8_action_east
           x
      2.5000
           x
q_values_k_8_action_south
           x
      5.0000
           x
q_values_k_8_action_west
           x
      2.5000
           x
values_k_9
    -10.0000
      5.0000
     10.0000
q_values_k_9_action_north
           x
     -5.0000
           x
q_values_k_9_action_east
           x
      2.5000
           x
q_values_k_9_action_south
           x
      5.0000
           x
q_values_k_9_action_west
           x
      2.5000
           x
values_k_100
    -10.0000
      5.0000
     10.0000
q_values_k_100_action_north
           x
     -5.0000
           x
q_values_k_100_action_east
           x
      2.5000
           x
q_values_k_100_action_south
           x
      5.0000
           x
q_values_k_100_action_west
           x
      2.5000
           x
q_values_action_exit
    -10.0000
           x
     10.0000
policy
        exit
       south
        exit
",
};

/// `test_cases/q1/2-tinygrid-noisy.test` (its grid, discount, noise and livingReward)
/// and `test_cases/q1/2-tinygrid-noisy.solution` (the tables).
const TINYGRID_NOISY: Cs188Case = Cs188Case {
    name: "2-tinygrid-noisy",
    layout: "\
noise_model: perpendicular
reward_convention: state
gamma: 0.75
noise: 0.25
living_reward: 0
-10
S
+10
",
    solution: "
values_k_0
      0.0000
      0.0000
      0.0000
q_values_k_0_action_north
           x
      0.0000
           x
q_values_k_0_action_east
           x
      0.0000
           x
q_values_k_0_action_south
           x
      0.0000
           x
q_values_k_0_action_west
           x
      0.0000
           x
values_k_1
    -10.0000
      0.0000
     10.0000
q_values_k_1_action_north
           x
     -5.6250
           x
q_values_k_1_action_east
           x
      0.0000
           x
q_values_k_1_action_south
           x
      5.6250
           x
q_values_k_1_action_west
           x
      0.0000
           x
values_k_2
    -10.0000
      5.6250
     10.0000
q_values_k_2_action_north
           x
     -4.5703
           x
q_values_k_2_action_east
           x
      3.1641
           x
q_values_k_2_action_south
           x
      6.6797
           x
q_values_k_2_action_west
           x
      3.1641
           x
values_k_3
    -10.0000
      6.6797
     10.0000
q_values_k_3_action_north
           x
     -4.3726
           x
q_values_k_3_action_east
           x
      3.7573
           x
q_values_k_3_action_south
           x
      6.8774
           x
q_values_k_3_action_west
           x
      3.7573
           x
values_k_4
    -10.0000
      6.8774
     10.0000
q_values_k_4_action_north
           x
     -4.3355
           x
q_values_k_4_action_east
           x
      3.8686
           x
q_values_k_4_action_south
           x
      6.9145
           x
q_values_k_4_action_west
           x
      3.8686
           x
values_k_5
    -10.0000
      6.9145
     10.0000
q_values_k_5_action_north
           x
     -4.3285
           x
q_values_k_5_action_east
           x
      3.8894
           x
q_values_k_5_action_south
           x
      6.9215
           x
q_values_k_5_action_west
           x
      3.8894
           x
values_k_6
    -10.0000
      6.9215
     10.0000
q_values_k_6_action_north
           x
     -4.3272
           x
q_values_k_6_action_east
           x
      3.8933
           x
q_values_k_6_action_south
           x
      6.9228
           x
q_values_k_6_action_west
           x
      3.8933
           x
values_k_7
    -10.0000
      6.9228
     10.0000
q_values_k_7_action_north
           x
     -4.3270
           x
q_values_k_7_action_east
           x
      3.8941
           x
q_values_k_7_action_south
           x
      6.9230
           x
q_values_k_7_action_west
           x
      3.8941
           x
values_k_8
    -10.0000
      6.9230
     10.0000
q_values_k_8_action_north
           x
     -4.3269
           x
q_values_k_8_action_east
           x
      3.8942
           x
q_values_k_8_action_south
           x
      6.9231
           x
q_values_k_8_action_west
           x
      3.8942
           x
values_k_9
    -10.0000
      6.9231
     10.0000
q_values_k_9_action_north
           x
     -4.3269
           x
q_values_k_9_action_east
           x
      3.8942
           x
q_values_k_9_action_south
           x
      6.9231
           x
q_values_k_9_action_west
           x
      3.8942
           x
values_k_100
    -10.0000
      6.9231
     10.0000
q_values_k_100_action_north
           x
     -4.3269
           x
q_values_k_100_action_east
           x
      3.8942
           x
q_values_k_100_action_south
           x
      6.9231
           x
q_values_k_100_action_west
           x
      3.8942
           x
q_values_action_exit
    -10.0000
           x
     10.0000
policy
        exit
       south
        exit
",
};

/// `test_cases/q1/3-bridge.test` (its grid, discount, noise and livingReward)
/// and `test_cases/q1/3-bridge.solution` (the tables).
const BRIDGE: Cs188Case = Cs188Case {
    name: "3-bridge",
    layout: "\
noise_model: perpendicular
reward_convention: state
gamma: 0.85
noise: 0.1
living_reward: 0
#    +10  #
-100 .    -100
-100 .    -100
-100 .    -100
-100 .    -100
-100 S    -100
#    +1   #
",
    solution: "
values_k_0
            #    0.0000         #
       0.0000    0.0000    0.0000
       0.0000    0.0000    0.0000
       0.0000    0.0000    0.0000
       0.0000    0.0000    0.0000
       0.0000    0.0000    0.0000
            #    0.0000         #
q_values_k_0_action_north
            #         x         #
            x    0.0000         x
            x    0.0000         x
            x    0.0000         x
            x    0.0000         x
            x    0.0000         x
            #         x         #
q_values_k_0_action_east
            #         x         #
            x    0.0000         x
            x    0.0000         x
            x    0.0000         x
            x    0.0000         x
            x    0.0000         x
            #         x         #
q_values_k_0_action_south
            #         x         #
            x    0.0000         x
            x    0.0000         x
            x    0.0000         x
            x    0.0000         x
            x    0.0000         x
            #         x         #
q_values_k_0_action_west
            #         x         #
            x    0.0000         x
            x    0.0000         x
            x    0.0000         x
            x    0.0000         x
            x    0.0000         x
            #         x         #
values_k_1
            #   10.0000         #
    -100.0000    0.0000 -100.0000
    -100.0000    0.0000 -100.0000
    -100.0000    0.0000 -100.0000
    -100.0000    0.0000 -100.0000
    -100.0000    0.0000 -100.0000
            #    1.0000         #
q_values_k_1_action_north
            #         x         #
            x   -0.8500         x
            x   -8.5000         x
            x   -8.5000         x
            x   -8.5000         x
            x   -8.5000         x
            #         x         #
q_values_k_1_action_east
            #         x         #
            x  -76.0750         x
            x  -76.5000         x
            x  -76.5000         x
            x  -76.5000         x
            x  -76.4575         x
            #         x         #
q_values_k_1_action_south
            #         x         #
            x   -8.5000         x
            x   -8.5000         x
            x   -8.5000         x
            x   -8.5000         x
            x   -7.7350         x
            #         x         #
q_values_k_1_action_west
            #         x         #
            x  -76.0750         x
            x  -76.5000         x
            x  -76.5000         x
            x  -76.5000         x
            x  -76.4575         x
            #         x         #
values_k_2
            #   10.0000         #
    -100.0000   -0.8500 -100.0000
    -100.0000   -8.5000 -100.0000
    -100.0000   -8.5000 -100.0000
    -100.0000   -8.5000 -100.0000
    -100.0000   -7.7350 -100.0000
            #    1.0000         #
q_values_k_2_action_north
            #         x         #
            x   -0.8500         x
            x   -9.1502         x
            x  -15.0025         x
            x  -15.0025         x
            x  -15.0025         x
            #         x         #
q_values_k_2_action_east
            #         x         #
            x  -76.4363         x
            x  -76.8974         x
            x  -77.2225         x
            x  -77.1900         x
            x  -76.8187         x
            #         x         #
q_values_k_2_action_south
            #         x         #
            x  -15.0025         x
            x  -15.0025         x
            x  -15.0025         x
            x  -14.4173         x
            x   -7.7350         x
            #         x         #
q_values_k_2_action_west
            #         x         #
            x  -76.4363         x
            x  -76.8974         x
            x  -77.2225         x
            x  -77.1900         x
            x  -76.8187         x
            #         x         #
values_k_3
            #   10.0000         #
    -100.0000   -0.8500 -100.0000
    -100.0000   -9.1502 -100.0000
    -100.0000  -15.0025 -100.0000
    -100.0000  -14.4173 -100.0000
    -100.0000   -7.7350 -100.0000
            #    1.0000         #
q_values_k_3_action_north
            #         x         #
            x   -0.8500         x
            x   -9.1502         x
            x  -15.4999         x
            x  -19.9769         x
            x  -19.5292         x
            #         x         #
q_values_k_3_action_east
            #         x         #
            x  -76.4639         x
            x  -77.1737         x
            x  -77.5016         x
            x  -77.4663         x
            x  -77.0702         x
            #         x         #
q_values_k_3_action_south
            #         x         #
            x  -15.4999         x
            x  -19.9769         x
            x  -19.5292         x
            x  -14.4173         x
            x   -7.7350         x
            #         x         #
q_values_k_3_action_west
            #         x         #
            x  -76.4639         x
            x  -77.1737         x
            x  -77.5016         x
            x  -77.4663         x
            x  -77.0702         x
            #         x         #
values_k_4
            #   10.0000         #
    -100.0000   -0.8500 -100.0000
    -100.0000   -9.1502 -100.0000
    -100.0000  -15.4999 -100.0000
    -100.0000  -14.4173 -100.0000
    -100.0000   -7.7350 -100.0000
            #    1.0000         #
q_values_k_4_action_north
            #         x         #
            x   -0.8500         x
            x   -9.1502         x
            x  -15.4999         x
            x  -20.3575         x
            x  -19.5292         x
            #         x         #
q_values_k_4_action_east
            #         x         #
            x  -76.4639         x
            x  -77.1949         x
            x  -77.5016         x
            x  -77.4875         x
            x  -77.0702         x
            #         x         #
q_values_k_4_action_south
            #         x         #
            x  -15.4999         x
            x  -20.3575         x
            x  -19.5292         x
            x  -14.4173         x
            x   -7.7350         x
            #         x         #
q_values_k_4_action_west
            #         x         #
            x  -76.4639         x
            x  -77.1949         x
            x  -77.5016         x
            x  -77.4875         x
            x  -77.0702         x
            #         x         #
values_k_5
            #   10.0000         #
    -100.0000   -0.8500 -100.0000
    -100.0000   -9.1502 -100.0000
    -100.0000  -15.4999 -100.0000
    -100.0000  -14.4173 -100.0000
    -100.0000   -7.7350 -100.0000
            #    1.0000         #
q_values_k_5_action_north
            #         x         #
            x   -0.8500         x
            x   -9.1502         x
            x  -15.4999         x
            x  -20.3575         x
            x  -19.5292         x
            #         x         #
q_values_k_5_action_east
            #         x         #
            x  -76.4639         x
            x  -77.1949         x
            x  -77.5016         x
            x  -77.4875         x
            x  -77.0702         x
            #         x         #
q_values_k_5_action_south
            #         x         #
            x  -15.4999         x
            x  -20.3575         x
            x  -19.5292         x
            x  -14.4173         x
            x   -7.7350         x
            #         x         #
q_values_k_5_action_west
            #         x         #
            x  -76.4639         x
            x  -77.1949         x
            x  -77.5016         x
            x  -77.4875         x
            x  -77.0702         x
            #         x         #
values_k_6
            #   10.0000         #
    -100.0000   -0.8500 -100.0000
    -100.0000   -9.1502 -100.0000
    -100.0000  -15.4999 -100.0000
    -100.0000  -14.4173 -100.0000
    -100.0000   -7.7350 -100.0000
            #    1.0000         #
q_values_k_6_action_north
            #         x         #
            x   -0.8500         x
            x   -9.1502         x
            x  -15.4999         x
            x  -20.3575         x
            x  -19.5292         x
            #         x         #
q_values_k_6_action_east
            #         x         #
            x  -76.4639         x
            x  -77.1949         x
            x  -77.5016         x
            x  -77.4875         x
            x  -77.0702         x
            #         x         #
q_values_k_6_action_south
            #         x         #
            x  -15.4999         x
            x  -20.3575         x
            x  -19.5292         x
            x  -14.4173         x
            x   -7.7350         x
            #         x         #
q_values_k_6_action_west
            #         x         #
            x  -76.4639         x
            x  -77.1949         x
            x  -77.5016         x
            x  -77.4875         x
            x  -77.0702         x
            #         x         #
values_k_7
            #   10.0000         #
    -100.0000   -0.8500 -100.0000
    -100.0000   -9.1502 -100.0000
    -100.0000  -15.4999 -100.0000
    -100.0000  -14.4173 -100.0000
    -100.0000   -7.7350 -100.0000
            #    1.0000         #
q_values_k_7_action_north
            #         x         #
            x   -0.8500         x
            x   -9.1502         x
            x  -15.4999         x
            x  -20.3575         x
            x  -19.5292         x
            #         x         #
q_values_k_7_action_east
            #         x         #
            x  -76.4639         x
            x  -77.1949         x
            x  -77.5016         x
            x  -77.4875         x
            x  -77.0702         x
            #         x         #
q_values_k_7_action_south
            #         x         #
            x  -15.4999         x
            x  -20.3575         x
            x  -19.5292         x
            x  -14.4173         x
            x   -7.7350         x
            #         x         #
q_values_k_7_action_west
            #         x         #
            x  -76.4639         x
            x  -77.1949         x
            x  -77.5016         x
            x  -77.4875         x
            x  -77.0702         x
            #         x         #
values_k_8
            #   10.0000         #
    -100.0000   -0.8500 -100.0000
    -100.0000   -9.1502 -100.0000
    -100.0000  -15.4999 -100.0000
    -100.0000  -14.4173 -100.0000
    -100.0000   -7.7350 -100.0000
            #    1.0000         #
q_values_k_8_action_north
            #         x         #
            x   -0.8500         x
            x   -9.1502         x
            x  -15.4999         x
            x  -20.3575         x
            x  -19.5292         x
            #         x         #
q_values_k_8_action_east
            #         x         #
            x  -76.4639         x
            x  -77.1949         x
            x  -77.5016         x
            x  -77.4875         x
            x  -77.0702         x
            #         x         #
q_values_k_8_action_south
            #         x         #
            x  -15.4999         x
            x  -20.3575         x
            x  -19.5292         x
            x  -14.4173         x
            x   -7.7350         x
            #         x         #
q_values_k_8_action_west
            #         x         #
            x  -76.4639         x
            x  -77.1949         x
            x  -77.5016         x
            x  -77.4875         x
            x  -77.0702         x
            #         x         #
values_k_9
            #   10.0000         #
    -100.0000   -0.8500 -100.0000
    -100.0000   -9.1502 -100.0000
    -100.0000  -15.4999 -100.0000
    -100.0000  -14.4173 -100.0000
    -100.0000   -7.7350 -100.0000
            #    1.0000         #
q_values_k_9_action_north
            #         x         #
            x   -0.8500         x
            x   -9.1502         x
            x  -15.4999         x
            x  -20.3575         x
            x  -19.5292         x
            #         x         #
q_values_k_9_action_east
            #         x         #
            x  -76.4639         x
            x  -77.1949         x
            x  -77.5016         x
            x  -77.4875         x
            x  -77.0702         x
            #         x         #
q_values_k_9_action_south
            #         x         #
            x  -15.4999         x
            x  -20.3575         x
            x  -19.5292         x
            x  -14.4173         x
            x   -7.7350         x
            #         x         #
q_values_k_9_action_west
            #         x         #
            x  -76.4639         x
            x  -77.1949         x
            x  -77.5016         x
            x  -77.4875         x
            x  -77.0702         x
            #         x         #
values_k_100
            #   10.0000         #
    -100.0000   -0.8500 -100.0000
    -100.0000   -9.1502 -100.0000
    -100.0000  -15.4999 -100.0000
    -100.0000  -14.4173 -100.0000
    -100.0000   -7.7350 -100.0000
            #    1.0000         #
q_values_k_100_action_north
            #         x         #
            x   -0.8500         x
            x   -9.1502         x
            x  -15.4999         x
            x  -20.3575         x
            x  -19.5292         x
            #         x         #
q_values_k_100_action_east
            #         x         #
            x  -76.4639         x
            x  -77.1949         x
            x  -77.5016         x
            x  -77.4875         x
            x  -77.0702         x
            #         x         #
q_values_k_100_action_south
            #         x         #
            x  -15.4999         x
            x  -20.3575         x
            x  -19.5292         x
            x  -14.4173         x
            x   -7.7350         x
            #         x         #
q_values_k_100_action_west
            #         x         #
            x  -76.4639         x
            x  -77.1949         x
            x  -77.5016         x
            x  -77.4875         x
            x  -77.0702         x
            #         x         #
q_values_action_exit
            #   10.0000         #
    -100.0000         x -100.0000
    -100.0000         x -100.0000
    -100.0000         x -100.0000
    -100.0000         x -100.0000
    -100.0000         x -100.0000
            #    1.0000         #
policy
            #      exit         #
         exit     north      exit
         exit     north      exit
         exit     north      exit
         exit     south      exit
         exit     south      exit
            #      exit         #
",
};

/// `test_cases/q1/4-discountgrid.test` (its grid, discount, noise and livingReward)
/// and `test_cases/q1/4-discountgrid.solution` (the tables).
const DISCOUNT_GRID: Cs188Case = Cs188Case {
    name: "4-discountgrid",
    layout: "\
noise_model: perpendicular
reward_convention: state
gamma: 0.9
noise: 0.2
living_reward: 0
-10 .  +10 .  .
-10 .  #   .  .
-10 .  +1  .  .
-10 .  #   #  .
-10 S  .   .  .
",
    solution: "
values_k_0
      0.0000   0.0000   0.0000   0.0000   0.0000
      0.0000   0.0000        #   0.0000   0.0000
      0.0000   0.0000   0.0000   0.0000   0.0000
      0.0000   0.0000        #        #   0.0000
      0.0000   0.0000   0.0000   0.0000   0.0000
q_values_k_0_action_north
           x   0.0000        x   0.0000   0.0000
           x   0.0000        #   0.0000   0.0000
           x   0.0000        x   0.0000   0.0000
           x   0.0000        #        #   0.0000
           x   0.0000   0.0000   0.0000   0.0000
q_values_k_0_action_east
           x   0.0000        x   0.0000   0.0000
           x   0.0000        #   0.0000   0.0000
           x   0.0000        x   0.0000   0.0000
           x   0.0000        #        #   0.0000
           x   0.0000   0.0000   0.0000   0.0000
q_values_k_0_action_south
           x   0.0000        x   0.0000   0.0000
           x   0.0000        #   0.0000   0.0000
           x   0.0000        x   0.0000   0.0000
           x   0.0000        #        #   0.0000
           x   0.0000   0.0000   0.0000   0.0000
q_values_k_0_action_west
           x   0.0000        x   0.0000   0.0000
           x   0.0000        #   0.0000   0.0000
           x   0.0000        x   0.0000   0.0000
           x   0.0000        #        #   0.0000
           x   0.0000   0.0000   0.0000   0.0000
values_k_1
    -10.0000   0.0000  10.0000   0.0000   0.0000
    -10.0000   0.0000        #   0.0000   0.0000
    -10.0000   0.0000   1.0000   0.0000   0.0000
    -10.0000   0.0000        #        #   0.0000
    -10.0000   0.0000   0.0000   0.0000   0.0000
q_values_k_1_action_north
           x   0.0000        x   0.9000   0.0000
           x  -0.9000        #   0.0000   0.0000
           x  -0.8100        x   0.0900   0.0000
           x  -0.9000        #        #   0.0000
           x  -0.9000   0.0000   0.0000   0.0000
q_values_k_1_action_east
           x   7.2000        x   0.0000   0.0000
           x   0.0000        #   0.0000   0.0000
           x   0.7200        x   0.0000   0.0000
           x   0.0000        #        #   0.0000
           x   0.0000   0.0000   0.0000   0.0000
q_values_k_1_action_south
           x   0.0000        x   0.9000   0.0000
           x  -0.9000        #   0.0000   0.0000
           x  -0.8100        x   0.0900   0.0000
           x  -0.9000        #        #   0.0000
           x  -0.9000   0.0000   0.0000   0.0000
q_values_k_1_action_west
           x  -7.2000        x   7.2000   0.0000
           x  -7.2000        #   0.0000   0.0000
           x  -7.2000        x   0.7200   0.0000
           x  -7.2000        #        #   0.0000
           x  -7.2000   0.0000   0.0000   0.0000
values_k_2
    -10.0000   7.2000  10.0000   7.2000   0.0000
    -10.0000   0.0000        #   0.0000   0.0000
    -10.0000   0.7200   1.0000   0.7200   0.0000
    -10.0000   0.0000        #        #   0.0000
    -10.0000   0.0000   0.0000   0.0000   0.0000
q_values_k_2_action_north
           x   5.1840        x   6.0840   0.6480
           x   4.2840        #   5.1840   0.0000
           x  -0.8100        x   0.0900   0.0648
           x  -0.3816        #        #   0.0000
           x  -0.9000   0.0000   0.0000   0.0000
q_values_k_2_action_east
           x   7.8480        x   0.6480   0.0000
           x   0.7128        #   0.7128   0.0000
           x   0.7200        x   0.0648   0.0000
           x   0.0648        #        #   0.0000
           x   0.0000   0.0000   0.0000   0.0000
q_values_k_2_action_south
           x   0.0000        x   0.9000   0.6480
           x  -0.3816        #   0.5184   0.0000
           x  -0.8100        x   0.6084   0.0648
           x  -0.9000        #        #   0.0000
           x  -0.9000   0.0000   0.0000   0.0000
q_values_k_2_action_west
           x  -6.5520        x   7.8480   5.1840
           x  -6.4872        #   0.7128   0.0000
           x  -7.2000        x   0.7848   0.5184
           x  -7.1352        #        #   0.0000
           x  -7.2000   0.0000   0.0000   0.0000
values_k_3
    -10.0000   7.8480  10.0000   7.8480   5.1840
    -10.0000   4.2840        #   5.1840   0.0000
    -10.0000   0.7200   1.0000   0.7848   0.5184
    -10.0000   0.0648        #        #   0.0000
    -10.0000   0.0000   0.0000   0.0000   0.0000
q_values_k_3_action_north
           x   5.6506        x   7.0171   4.9054
           x   5.1361        #   6.1171   4.1990
           x   2.2745        x   3.8691   0.1173
           x  -0.3758        #        #   0.3732
           x  -0.8533   0.0000   0.0000   0.0000
q_values_k_3_action_east
           x   8.2919        x   4.9054   4.1990
           x   3.8556        #   0.7770   0.5132
           x   1.1114        x   0.9104   0.3732
           x   0.1115        #        #   0.0467
           x   0.0058   0.0000   0.0000   0.0000
q_values_k_3_action_south
           x   3.0845        x   5.0990   1.1729
           x   0.0040        #   1.0316   0.8398
           x  -0.7633        x   0.7017   0.1173
           x  -0.8942        #        #   0.0000
           x  -0.9000   0.0000   0.0000   0.0000
q_values_k_3_action_west
           x  -6.1081        x   8.3729   6.1171
           x  -6.4289        #   4.5094   4.2457
           x  -6.8086        x   1.2572   0.5651
           x  -7.1352        #        #   0.0467
           x  -7.1942   0.0000   0.0000   0.0000
values_k_4
    -10.0000   8.2919  10.0000   8.3729   6.1171
    -10.0000   5.1361        #   6.1171   4.2457
    -10.0000   2.2745   1.0000   3.8691   0.5651
    -10.0000   0.1115        #        #   0.3732
    -10.0000   0.0058   0.0000   0.0000   0.0000
q_values_k_4_action_north
           x   5.9702        x   7.4790   5.7084
           x   5.5324        #   6.9611   5.3370
           x   2.8880        x   4.5452   3.4560
           x   0.7477        #        #   0.4740
           x  -0.8198   0.0005   0.0000   0.2687
q_values_k_4_action_east
           x   8.4085        x   5.7084   5.3370
           x   4.6490        #   4.1587   3.6583
           x   1.1923        x   1.3056   0.8225
           x   0.2855        #        #   0.3196
           x   0.0106   0.0000   0.0000   0.0336
q_values_k_4_action_south
           x   3.6980        x   5.8549   4.3610
           x   1.1999        #   3.7184   1.3395
           x  -0.7298        x   2.9266   0.6678
           x  -0.8858        #        #   0.0672
           x  -0.8958   0.0005   0.0000   0.0000
q_values_k_4_action_west
           x  -5.9915        x   8.5041   6.9611
           x  -6.2490        #   5.5061   5.0057
           x  -6.7277        x   1.6188   3.2015
           x  -6.9948        #        #   0.3196
           x  -7.1894   0.0042   0.0000   0.0336
values_k_5
    -10.0000   8.4085  10.0000   8.5041   6.9611
    -10.0000   5.5324        #   6.9611   5.3370
    -10.0000   2.8880   1.0000   4.5452   3.4560
    -10.0000   0.7477        #        #   0.4740
    -10.0000   0.0106   0.0042   0.0000   0.2687
q_values_k_5_action_north
           x   6.0541        x   7.6495   6.4039
           x   5.6521        #   7.2298   6.1188
           x   3.1733        x   5.4130   4.5627
           x   1.2467        #        #   2.5736
           x  -0.3613   0.0040   0.0246   0.3655
q_values_k_5_action_east
           x   8.4547        x   6.4039   6.1188
           x   5.0000        #   5.0171   4.7802
           x   1.2852        x   3.5239   3.0113
           x   0.7992        #        #   0.6765
           x   0.0713   0.0008   0.1935   0.2603
q_values_k_5_action_south
           x   3.9833        x   6.5385   5.2345
           x   1.6773        #   4.3794   3.5951
           x  -0.2717        x   3.6736   1.0614
           x  -0.8251        #        #   0.2788
           x  -0.8920   0.0040   0.0246   0.2177
q_values_k_5_action_west
           x  -5.9453        x   8.5919   7.2298
           x  -6.1833        #   6.1864   5.9496
           x  -6.6348        x   1.7556   3.7955
           x  -6.9391        #        #   0.6765
           x  -7.1318   0.0084   0.0030   0.0668
values_k_6
    -10.0000   8.4547  10.0000   8.5919   7.2298
    -10.0000   5.6521        #   7.2298   6.1188
    -10.0000   3.1733   1.0000   5.4130   4.5627
    -10.0000   1.2467        #        #   2.5736
    -10.0000   0.0713   0.0084   0.1935   0.3655
q_values_k_6_action_north
           x   6.0874        x   7.7368   6.6294
           x   5.6961        #   7.3875   6.4068
           x   3.2595        x   5.7061   5.3034
           x   1.4970        #        #   3.7484
           x  -0.0017   0.0298   0.1730   1.9033
q_values_k_6_action_east
           x   8.4696        x   6.6294   6.4068
           x   5.1160        #   5.6660   5.4669
           x   1.3409        x   4.4230   4.0675
           x   1.1896        #        #   2.2966
           x   0.1246   0.1408   0.2980   0.5277
q_values_k_6_action_south
           x   4.0695        x   6.7561   5.8295
           x   1.8935        #   5.0988   4.4865
           x   0.0876        x   4.3980   2.7508
           x  -0.7365        #        #   0.7264
           x  -0.8479   0.0298   0.1730   0.3135
q_values_k_6_action_west
           x  -5.9304        x   8.6239   7.3875
           x  -6.1535        #   6.4659   6.2668
           x  -6.5791        x   1.8579   4.6797
           x  -6.9080        #        #   2.2966
           x  -7.0814   0.0528   0.0408   0.4038
values_k_7
    -10.0000   8.4696  10.0000   8.6239   7.3875
    -10.0000   5.6961        #   7.3875   6.4068
    -10.0000   3.2595   1.0000   5.7061   5.3034
    -10.0000   1.4970        #        #   3.7484
    -10.0000   0.1246   0.1408   0.2980   1.9033
q_values_k_7_action_north
           x   6.0981        x   7.7741   6.7600
           x   5.7108        #   7.4507   6.5605
           x   3.2912        x   5.8863   5.6038
           x   1.5816        #        #   4.4932
           x   0.1905   0.1394   0.3985   2.8970
q_values_k_7_action_east
           x   8.4749        x   6.7600   6.5605
           x   5.1568        #   5.9026   5.7551
           x   1.3674        x   4.9969   4.7324
           x   1.3824        #        #   3.3475
           x   0.2473   0.2399   1.4240   1.8790
q_values_k_7_action_south
           x   4.1012        x   6.8839   6.0539
           x   1.9595        #   5.3499   5.0599
           x   0.2678        x   4.6757   3.6897
           x  -0.6755        #        #   2.0451
           x  -0.7976   0.1394   0.3985   1.5685
q_values_k_7_action_west
           x  -5.9251        x   8.6410   7.4507
           x  -6.1444        #   6.6087   6.4612
           x  -6.5526        x   1.8984   5.0224
           x  -6.8954        #        #   3.3475
           x  -7.0541   0.1151   0.1550   0.7232
values_k_8
    -10.0000   8.4749  10.0000   8.6410   7.4507
    -10.0000   5.7108        #   7.4507   6.5605
    -10.0000   3.2912   1.0000   5.8863   5.6038
    -10.0000   1.5816        #        #   4.4932
    -10.0000   0.2473   0.2399   1.4240   2.8970
q_values_k_8_action_north
           x   6.1019        x   7.7921   6.8128
           x   5.7159        #   7.4826   6.6255
           x   3.3017        x   5.9589   5.7577
           x   1.6120        #        #   4.8435
           x   0.2603   0.3231   1.3076   3.6240
q_values_k_8_action_east
           x   8.4767        x   6.8128   6.6255
           x   5.1707        #   6.0310   5.8985
           x   1.3763        x   5.2350   5.0295
           x   1.4572        #        #   4.0001
           x   0.3373   1.0685   2.3421   2.7509
q_values_k_8_action_south
           x   4.1117        x   6.9351   6.1718
           x   1.9836        #   5.4992   5.2957
           x   0.3287        x   4.8325   4.2692
           x  -0.5796        #        #   2.8946
           x  -0.7003   0.3231   1.3076   2.4747
q_values_k_8_action_west
           x  -5.9233        x   8.6483   7.4826
           x  -6.1411        #   6.6720   6.5394
           x  -6.5437        x   1.9203   5.2330
           x  -6.8815        #        #   4.0001
           x  -7.0354   0.2213   0.4290   1.6904
values_k_9
    -10.0000   8.4767  10.0000   8.6483   7.4826
    -10.0000   5.7159        #   7.4826   6.6255
    -10.0000   3.3017   1.0000   5.9589   5.7577
    -10.0000   1.6120        #        #   4.8435
    -10.0000   0.3373   1.0685   2.3421   3.6240
q_values_k_9_action_north
           x   6.1032        x   7.8002   6.8392
           x   5.7177        #   7.4965   6.6572
           x   3.3055        x   5.9956   5.8249
           x   1.6223        #        #   5.0174
           x   0.3568   1.0105   2.1087   4.0243
q_values_k_9_action_east
           x   8.4773        x   6.8392   6.6572
           x   5.1755        #   6.0850   5.9620
           x   1.3795        x   5.3553   5.1777
           x   1.4881        #        #   4.3316
           x   0.9447   1.8787   3.0308   3.3713
q_values_k_9_action_south
           x   4.1155        x   6.9609   6.2222
           x   1.9917        #   5.5601   5.4153
           x   0.3506        x   4.8986   4.5418
           x  -0.5121        #        #   3.4811
           x  -0.5610   1.0105   2.1087   3.1462
q_values_k_9_action_west
           x  -5.9227        x   8.6518   7.4965
           x  -6.1399        #   6.7021   6.5791
           x  -6.5405        x   1.9297   5.3226
           x  -6.8725        #        #   4.3316
           x  -7.0246   0.4352   1.1909   2.4484
values_k_100
    -10.0000   8.4777  10.0000   8.6547   7.5087
    -10.0000   5.7186        #   7.5087   6.6836
    -10.0000   3.3074   1.0000   6.0258   5.8841
    -10.0000   2.0045        #        #   5.1665
    -10.0000   2.9289   3.4513   3.9306   4.4765
q_values_k_100_action_north
           x   6.1039        x   7.8072   6.8610
           x   5.7186        #   7.5087   6.6836
           x   3.3074        x   6.0258   5.8841
           x   1.6617        #        #   5.1665
           x   0.8539   3.1023   3.5435   4.4765
q_values_k_100_action_east
           x   8.4777        x   6.8610   6.6836
           x   5.1780        #   6.1334   6.0175
           x   1.4151        x   5.4546   5.3030
           x   2.0045        #        #   4.6523
           x   2.9289   3.4513   3.9306   4.0910
q_values_k_100_action_south
           x   4.1174        x   6.9820   6.2669
           x   1.9960        #   5.6159   5.5138
           x   0.6333        x   4.9582   4.7918
           x   1.3892        #        #   4.1531
           x   1.5194   3.1023   3.5435   3.9797
q_values_k_100_action_west
           x  -5.9223        x   8.6547   7.5087
           x  -6.1393        #   6.7275   6.6116
           x  -6.5049        x   1.9381   5.4051
           x  -6.6387        #        #   4.6523
           x  -6.7560   2.7300   3.1924   3.6979
q_values_action_exit
    -10.0000        x  10.0000        x        x
    -10.0000        x        #        x        x
    -10.0000        x   1.0000        x        x
    -10.0000        x        #        #        x
    -10.0000        x        x        x        x
policy
        exit     east     exit     west     west
        exit    north        #    north    north
        exit    north     exit    north    north
        exit     east        #        #    north
        exit     east     east     east    north
",
};
