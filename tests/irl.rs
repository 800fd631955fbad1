//! Learning from demonstrations on the grid: behaviour cloning fails where
//! it was never shown, inverse RL (MaxEnt, and the projection method for
//! contrast) recovers a reward whose policy works everywhere. Every run here
//! is seeded or deterministic, so each test always passes or always fails
//! on a given build.

mod common;

use common::{rl_lab, CliRun};

use rl_lab::demos::{
    file, generate, BehaviourClone, CloneEnd, DemoError, Demonstrations, Execution, Expert, Generation, StepProblem,
};
use rl_lab::gridworld::{layout, presets, Action, Cell, Gridworld};
use rl_lab::irl::{
    compare, plan, FeatureSet, IrlConfig, IrlMethod, IrlRun, IrlSummary, MaxEnt, MaxEntConfig, Progress, Projection,
    ProjectionConfig,
};
use rl_lab::rng::{uniform, LabRng};

fn preset(id: &str) -> Gridworld {
    presets::find(id).unwrap_or_else(|| panic!("no preset {id}")).layout()
}

/// The goal and the pit of the `irl-goal-pit` preset.
const GOAL: (usize, usize) = (2, 4);
const PIT: (usize, usize) = (1, 7);

fn open_cells_where(g: &Gridworld, keep: impl Fn(usize) -> bool) -> Vec<(usize, usize)> {
    (0..g.cells().len())
        .filter(|&s| g.cells()[s].is_open())
        .map(|s| g.position(s))
        .filter(|&(_, c)| keep(c))
        .collect()
}

/// Columns 0–3 of the 9: the left half (column 4 is the middle).
fn left_half(g: &Gridworld) -> Vec<(usize, usize)> {
    open_cells_where(g, |c| c < g.cols() / 2)
}

/// Columns 5–8.
fn right_half(g: &Gridworld) -> Vec<(usize, usize)> {
    open_cells_where(g, |c| c > g.cols() / 2)
}

/// Five demonstrations of the optimal policy, under the layout's noise,
/// from every open cell of the left half.
fn left_half_demonstrations(g: &Gridworld) -> Demonstrations {
    let mut config = Generation::optimal(left_half(g));
    config.episodes_per_start = 5;
    config.seed = 1;
    generate(g, &config).unwrap()
}

/// Follows `policy` noise-free from `from` until a terminal (at most one
/// move per cell of the grid); the terminal reached, if any.
fn follow(
    g: &Gridworld,
    policy: impl Fn((usize, usize)) -> Option<Action>,
    from: (usize, usize),
) -> Option<(usize, usize)> {
    let mut at = from;
    for _ in 0..g.cells().len() {
        if g.cell(at.0, at.1).is_terminal() {
            return Some(at);
        }
        at = g.destination(at.0, at.1, policy(at)?);
    }
    g.cell(at.0, at.1).is_terminal().then_some(at)
}

fn random_theta(k: usize, seed: u64) -> Vec<f64> {
    let mut rng = LabRng::new(seed);
    (0..k).map(|_| uniform(&mut rng, -1.0, 1.0)).collect()
}

// ------------------------------------------------------------------ MaxEnt

/// ∇ℓ from the backward and forward passes equals central finite
/// differences of ℓ, on a discounted noisy layout and on γ = 1 (AIMA 4 × 3,
/// through the horizon), with one-hot and hand-made features, at a random θ.
#[test]
fn maxent_gradient_matches_finite_differences_of_its_log_likelihood() {
    const H: f64 = 1e-5;
    for (id, features) in [
        ("irl-goal-pit", FeatureSet::OneHot),
        ("irl-goal-pit", FeatureSet::HandMade),
        ("aima-4x3", FeatureSet::OneHot),
        ("aima-4x3", FeatureSet::HandMade),
    ] {
        let g = preset(id);
        let mut gen = Generation::optimal(vec![g.start().unwrap()]);
        gen.episodes_per_start = 4;
        gen.epsilon = 0.2;
        let demos = generate(&g, &gen).unwrap();
        let run = MaxEnt::new(
            &g,
            &demos,
            &MaxEntConfig {
                features,
                l2: 0.1,
                ..MaxEntConfig::default()
            },
        )
        .unwrap();
        let theta = random_theta(run.features().len(), 5);
        let gradient = run.gradient_at(&theta);
        for k in 0..theta.len() {
            let mut plus = theta.clone();
            plus[k] += H;
            let mut minus = theta.clone();
            minus[k] -= H;
            let fd = (run.objective_at(&plus) - run.objective_at(&minus)) / (2.0 * H);
            assert!(
                (fd - gradient[k]).abs() <= 1e-6 * (1.0 + gradient[k].abs()),
                "{id} {features:?} feature {k} ({}): ∇ℓ = {} but finite differences give {fd}",
                run.features().names()[k],
                gradient[k]
            );
        }
    }
}

/// For γ = 1 and deterministic moves ℓ(θ) + (λ/2)‖θ‖² is exactly the mean
/// log-probability of the demonstrated trajectories, (1/N) Σ_i Σ_k log π_k(a_k|s_k),
/// at every iterate.
#[test]
fn the_objective_is_the_demonstrations_log_likelihood_for_deterministic_moves() {
    let g = preset("aima-4x3");
    let g = g
        .with_params(rl_lab::gridworld::Params {
            noise: 0.0,
            ..*g.params()
        })
        .unwrap();
    let mut gen = Generation::optimal(vec![(2, 0), (2, 2), (0, 0)]);
    gen.episodes_per_start = 3;
    gen.epsilon = 0.3;
    gen.seed = 4;
    let demos = generate(&g, &gen).unwrap();
    assert!(demos.trajectories.iter().all(|t| t.reached_terminal(&g)));
    let l2 = 0.05;
    let mut run = MaxEnt::new(
        &g,
        &demos,
        &MaxEntConfig {
            l2,
            ..MaxEntConfig::default()
        },
    )
    .unwrap();
    for _ in 0..5 {
        let penalty = 0.5 * l2 * run.theta().iter().map(|t| t * t).sum::<f64>();
        let likelihood = run.action_log_likelihood();
        assert!(
            (run.objective() + penalty - likelihood).abs() < 1e-9 * (1.0 + likelihood.abs()),
            "ℓ + penalty = {} but the log-likelihood is {likelihood}",
            run.objective() + penalty
        );
        run.run(7);
    }
    assert!(run.history().len() >= 20);
}

/// Gradient ascent never lowers ℓ, and at convergence the soft-optimal
/// policy's feature expectations match the expert's up to λθ.
#[test]
fn maxent_ascends_and_matches_feature_expectations_at_convergence() {
    let g = preset("irl-goal-pit");
    let demos = left_half_demonstrations(&g);
    let config = MaxEntConfig::default();
    let mut run = MaxEnt::new(&g, &demos, &config).unwrap();
    assert_eq!(run.run_to_convergence(), Progress::Converged);
    let objectives: Vec<f64> = run.history().iter().map(|i| i.objective).collect();
    assert!(objectives.windows(2).all(|w| w[1] >= w[0]), "{objectives:?}");
    // One-hot: feature k is cell k, so μ̃(s) − μ(s) = λ θ_s within the tolerance.
    let expert = run.expert_visitation().to_vec();
    let learner = run.learner_visitation().to_vec();
    let reward = run.reward();
    for s in 0..g.cells().len() {
        if g.cells()[s].is_wall() {
            continue;
        }
        let gap = expert[s] - learner[s] - config.l2 * reward[s];
        assert!(
            gap.abs() < config.tolerance,
            "cell {:?}: μ̃ − μ − λθ = {gap}",
            g.position(s)
        );
    }
}

/// A UI runs chunks: `run(n)` stops at the iteration cap (and says so);
/// one more `step` still goes on; chunks add up to one long run.
#[test]
fn chunks_stop_at_the_cap_and_add_up() {
    let g = preset("irl-goal-pit");
    let demos = left_half_demonstrations(&g);
    for method in IrlMethod::ALL {
        let mut config = IrlConfig::new(method);
        config.max_iterations = 3;
        let mut run = IrlRun::new(&g, &demos, &config).unwrap();
        assert_eq!(run.run(100), 3);
        assert_eq!(run.progress(), Progress::IterationCap);
        assert!(run.step().is_some(), "{method:?}: a step past the cap");
        config.max_iterations = 1000;
        let mut whole = IrlRun::new(&g, &demos, &config).unwrap();
        whole.run_to_convergence();
        let mut chunked = IrlRun::new(&g, &demos, &config).unwrap();
        while chunked.progress() == Progress::Running {
            chunked.run(4);
        }
        assert_eq!(chunked.history(), whole.history());
        assert_eq!(chunked.reward(), whole.reward());
    }
}

// ----------------------------------------- the goal-and-pit demonstration

/// Demonstrations of the optimal policy that start only in the left half:
/// behaviour cloning has no action anywhere in the right half, while value
/// iteration on MaxEnt's inferred reward, followed noise-free from every
/// open cell of the right half, reaches the goal and never the pit; and the
/// inferred reward is highest at the goal.
#[test]
fn inverse_rl_finds_the_goal_where_cloning_was_never_shown() {
    let g = preset("irl-goal-pit");
    assert_eq!(g.cell(GOAL.0, GOAL.1), Cell::Terminal(1.0));
    assert_eq!(g.cell(PIT.0, PIT.1), Cell::Terminal(-1.0));
    let demos = left_half_demonstrations(&g);
    assert_eq!(demos.len(), 5 * left_half(&g).len());
    let mut run = IrlRun::new(&g, &demos, &IrlConfig::new(IrlMethod::MaxEnt)).unwrap();
    assert_eq!(run.run_to_convergence(), Progress::Converged);
    let summary = IrlSummary::new(&g, &demos, &run, None).unwrap();
    let right = right_half(&g);
    assert_eq!(right.len(), 19);
    for &(r, c) in &right {
        assert_eq!(summary.bc_policy[r][c], None, "BC has an action at ({r}, {c})");
        assert_eq!(summary.demonstrated_states[r][c], Some(0));
        let reached = follow(&g, |(r, c)| summary.policy[r][c], (r, c));
        assert_eq!(reached, Some(GOAL), "from ({r}, {c}) π̂ reaches {reached:?}");
    }
    // Cloning from the right half is lost at once.
    let clone = BehaviourClone::fit(&g, &demos).unwrap();
    for &cell in &right {
        let lost = clone.rollout(&g, cell, 100, Execution::LayoutNoise, 0).unwrap();
        assert_eq!(lost.end, CloneEnd::Unseen { at: cell, steps: 0 });
    }
    // The goal's inferred reward is above every other cell's.
    let reward = run.reward();
    let goal = g.index(GOAL.0, GOAL.1);
    for s in 0..g.cells().len() {
        if s != goal && !g.cells()[s].is_wall() {
            assert!(
                reward[s] < reward[goal],
                "R̂{:?} = {} ≥ R̂(goal) = {}",
                g.position(s),
                reward[s],
                reward[goal]
            );
        }
    }
    // And the plan is as good as the optimal policy from the start.
    let v = summary.value_at_start;
    assert!(v.regret() < 1e-6, "{v:?}");
}

/// More demonstrations (from the start, under the layout's noise) bring the
/// induced policy's true value at the start to U*: over eight seeds the mean
/// regret U*(start) − U^π̂(start) falls from 1 to 10 to 100 demonstrations,
/// and with 100 every seed's policy is optimal at the start.
#[test]
fn more_demonstrations_bring_the_induced_policy_to_u_star() {
    let g = preset("irl-goal-pit");
    let sizes = [1usize, 10, 100];
    let mut mean = [0.0; 3];
    for seed in 0..8 {
        for (i, &n) in sizes.iter().enumerate() {
            let mut gen = Generation::optimal(vec![g.start().unwrap()]);
            gen.episodes_per_start = n;
            gen.seed = seed;
            let demos = generate(&g, &gen).unwrap();
            let mut run = IrlRun::new(&g, &demos, &IrlConfig::new(IrlMethod::MaxEnt)).unwrap();
            assert_eq!(run.run_to_convergence(), Progress::Converged);
            let planned = plan(&g, &run.reward(), run.horizon()).unwrap();
            let regret = compare(&g, &planned.policy, g.start().unwrap()).unwrap().regret();
            assert!(regret > -1e-9, "a policy cannot beat U*: regret {regret}");
            mean[i] += regret / 8.0;
            if n == 100 {
                assert!(regret < 1e-6, "seed {seed}, {n} demonstrations: regret {regret}");
            }
        }
    }
    assert!(mean[0] > mean[1] && mean[1] > mean[2], "mean regrets {mean:?}");
}

/// γ = 1 (AIMA 4 × 3): the horizon makes MaxEnt well defined; its reward is
/// highest at +1 and its policy from the start reaches +1 noise-free.
#[test]
fn maxent_on_a_gamma_one_layout() {
    let g = preset("aima-4x3");
    let mut gen = Generation::optimal(vec![g.start().unwrap()]);
    gen.episodes_per_start = 50;
    let demos = generate(&g, &gen).unwrap();
    let mut run = IrlRun::new(&g, &demos, &IrlConfig::new(IrlMethod::MaxEnt)).unwrap();
    assert_eq!(run.run_to_convergence(), Progress::Converged);
    let reward = run.reward();
    let best = (0..12)
        .filter(|&s| !g.cells()[s].is_wall())
        .max_by(|&a, &b| reward[a].total_cmp(&reward[b]));
    assert_eq!(best, Some(g.index(0, 3)));
    let planned = plan(&g, &reward, run.horizon()).unwrap();
    assert_eq!(planned.finite_horizon, None);
    let p = planned.policy.clone();
    assert_eq!(follow(&g, |(r, c)| p[g.index(r, c)], (2, 0)), Some((0, 3)));
}

// ------------------------------------------------------ projection method

/// The projection method's distance ‖f̃ − μ̄‖₂ never increases (Abbeel & Ng
/// 2004, Theorem 1's argument), its mixture weights are a distribution whose
/// visitation frequencies give μ̄, and its best policy does nearly as well as
/// the expert from the start (within 5 % of U*, and it reaches the goal).
#[test]
fn projection_distance_never_increases_and_its_mixture_is_consistent() {
    let g = preset("irl-goal-pit");
    let mut gen = Generation::optimal(vec![g.start().unwrap()]);
    gen.episodes_per_start = 50;
    let demos = generate(&g, &gen).unwrap();
    let mut run = Projection::new(&g, &demos, &ProjectionConfig::default()).unwrap();
    let end = run.run_to_convergence();
    assert!(run.history().len() >= 2, "{end:?} after {}", run.history().len());
    let distances: Vec<f64> = run.history().iter().map(|i| i.objective).collect();
    assert!(distances.windows(2).all(|w| w[1] <= w[0] + 1e-12), "{distances:?}");
    let weights = run.mixture_weights();
    assert!(weights.iter().all(|&w| (0.0..=1.0).contains(&w)));
    assert!((weights.iter().sum::<f64>() - 1.0).abs() < 1e-12);
    let implied = run.features().expectations(run.learner_visitation());
    for (a, b) in implied.iter().zip(run.mixture_features()) {
        assert!((a - b).abs() < 1e-9);
    }
    let best = run.best().unwrap();
    let c = compare(&g, &best.policy, g.start().unwrap()).unwrap();
    // Measured: the distance falls from 1.81 to 0.09 (it stalls there: 50
    // noisy samples give an f̃ no mixture reaches exactly) and the best
    // policy is within 1.6 % of U*.
    assert!(distances[distances.len() - 1] < 0.1 * distances[0], "{distances:?}");
    assert!(c.regret() < 0.05 * c.optimal.abs(), "{c:?}");
    let p = best.policy.clone();
    assert_eq!(follow(&g, |(r, c)| p[g.index(r, c)], g.start().unwrap()), Some(GOAL));
    // The reward it reports plans that same policy.
    let planned = plan(&g, &run.reward(), run.horizon()).unwrap();
    assert_eq!(planned.policy, best.policy);
}

// -------------------------------------------------------- behaviour cloning

/// A clone of one noise-free demonstration follows it noise-free to the goal,
/// but under the layout's noise the moves push it off the path into cells
/// where no demonstration passed.
#[test]
fn the_clone_gets_lost_off_the_demonstrated_path() {
    let g = preset("irl-goal-pit");
    let mut gen = Generation::optimal(vec![g.start().unwrap()]);
    gen.execution = Execution::NoiseFree;
    let demos = generate(&g, &gen).unwrap();
    let clone = BehaviourClone::fit(&g, &demos).unwrap();
    let start = g.start().unwrap();
    let run = clone.rollout(&g, start, 100, Execution::NoiseFree, 0).unwrap();
    assert_eq!(run.end, CloneEnd::Terminal { at: GOAL });
    assert_eq!(run.trajectory(), demos.trajectories[0]);
    let lost = (0..20)
        .filter(|&seed| {
            let run = clone.rollout(&g, start, 100, Execution::LayoutNoise, seed).unwrap();
            match run.end {
                CloneEnd::Unseen { at, steps } => {
                    assert!(!clone.seen(g.index(at.0, at.1)) && steps >= 1);
                    true
                }
                _ => false,
            }
        })
        .count();
    assert!(lost >= 5, "only {lost} of 20 noisy runs left the path");
}

// ----------------------------------------------------- determinism and files

#[test]
fn runs_replay_exactly() {
    let g = preset("irl-goal-pit");
    let mut gen = Generation::optimal(left_half(&g));
    gen.epsilon = 0.2;
    gen.episodes_per_start = 3;
    gen.seed = 11;
    let a = generate(&g, &gen).unwrap();
    assert_eq!(a, generate(&g, &gen).unwrap());
    gen.seed = 12;
    assert_ne!(a, generate(&g, &gen).unwrap());
    for method in IrlMethod::ALL {
        let run = |d: &Demonstrations| {
            let mut r = IrlRun::new(&g, d, &IrlConfig::new(method)).unwrap();
            r.run_to_convergence();
            (r.reward(), r.history().to_vec(), r.learner_visitation().to_vec())
        };
        let (r1, h1, v1) = run(&a);
        let (r2, h2, v2) = run(&a);
        assert!(r1.iter().zip(&r2).all(|(x, y)| x.to_bits() == y.to_bits()));
        assert_eq!(h1, h2);
        assert_eq!(v1, v2);
    }
    // Through a file and back.
    assert_eq!(file::load(&file::to_json(&a), &g).unwrap(), a);
}

/// Bad files name the trajectory and step (counted from 1) and what is wrong.
#[test]
fn bad_demonstration_files_give_located_errors() {
    let g = preset("aima-4x3");
    let first = r#"[{"row": 2, "col": 0, "action": "up"}, {"row": 1, "col": 0}]"#;
    let with = |second: &str| format!("{{\"demonstrations\": [{first}, {second}]}}");
    let err = |text: &str| file::load(text, &g).unwrap_err();
    assert_eq!(
        err(&with(
            r#"[{"row": 2, "col": 0, "action": "up"}, {"row": 1, "col": 1, "action": "up"}]"#
        )),
        DemoError::Step {
            trajectory: 2,
            step: 2,
            problem: StepProblem::Wall { row: 1, col: 1 }
        }
    );
    assert_eq!(
        err(&with(r#"[{"row": 2, "col": 0, "action": "up"}, {"row": 3, "col": 0}]"#)).to_string(),
        "trajectory 2, step 2: row 3, col 0 is outside the 3 × 4 grid (rows 0–2, cols 0–3, row 0 at the top)"
    );
    assert_eq!(
        err(&with(r#"[{"row": 2, "col": 0, "action": "jump"}]"#)).to_string(),
        "trajectory 2, step 1: unknown action \"jump\": expected \"up\", \"right\", \"down\" or \"left\""
    );
    assert_eq!(
        err(&with(r#"[{"row": 2, "col": 0, "action": "up"}, {"row": 2, "col": 2}]"#)).to_string(),
        "trajectory 2, step 2: moving up from row 2, col 0 cannot reach row 2, col 2 (P = 0 on this layout)"
    );
    assert_eq!(
        err(&with(r#"[{"row": 0, "col": 2, "action": "right"}, {"row": 0, "col": 3, "action": "up"}]"#)).to_string(),
        "trajectory 2, step 2: row 0, col 3 is a terminal: it ends the trajectory and takes no action (leave `action` out)"
    );
    let e = err("{\"demonstrations\": [\n  [{\"row\": 2, \"col\": 0, \"action\": \"up\"}\n]}");
    assert!(matches!(e, DemoError::NotJson { line: 3, .. }), "{e}");
    assert!(matches!(err("{\"demonstrations\": {}}"), DemoError::Shape(_)));
    // Inverse RL refuses an empty set.
    let empty = Demonstrations::default();
    assert!(IrlRun::new(&g, &empty, &IrlConfig::new(IrlMethod::MaxEnt)).is_err());
    // And a horizon shorter than a demonstration.
    let d = file::load(&format!("{{\"demonstrations\": [{first}]}}"), &g).unwrap();
    let mut c = IrlConfig::new(IrlMethod::MaxEnt);
    c.horizon = Some(0);
    assert!(IrlRun::new(&g, &d, &c).unwrap_err().to_string().contains("horizon"));
}

/// The lecturer's arrows as the expert: a given deterministic policy.
#[test]
fn demonstrations_of_given_arrows_follow_them() {
    let g = layout::parse("noise: 0\n. . . +1\nS . . .\n").unwrap();
    let arrows: Vec<Option<Action>> = g
        .cells()
        .iter()
        .enumerate()
        .map(|(s, c)| c.is_open().then_some(if s < 4 { Action::Right } else { Action::Up }))
        .collect();
    let mut gen = Generation::optimal(vec![(1, 0)]);
    gen.expert = Expert::Arrows(arrows);
    let d = generate(&g, &gen).unwrap();
    let cells: Vec<(usize, usize)> = d.trajectories[0].cells().collect();
    assert_eq!(cells, vec![(1, 0), (0, 0), (0, 1), (0, 2), (0, 3)]);
}

// -------------------------------------------------------------- the CLI

fn temp(name: &str) -> std::path::PathBuf {
    let dir = std::env::temp_dir().join(format!("rl-lab-irl-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    dir.join(name)
}

/// `rl-lab demos` then `rl-lab irl --format json` reproduce the
/// goal-and-pit result: in the right half `bc_policy` is null and `policy`
/// leads to the goal; the reward is highest at the goal; walls are null.
#[test]
fn cli_demos_then_irl_reproduce_the_goal_and_pit_result() {
    let g = preset("irl-goal-pit");
    let starts: Vec<String> = left_half(&g).iter().map(|(r, c)| format!("{r},{c}")).collect();
    let starts = starts.join(";");
    let args = [
        "demos",
        "--preset",
        "irl-goal-pit",
        "--starts",
        &starts,
        "--episodes",
        "5",
        "--seed",
        "1",
    ];
    let CliRun { code, out, err } = rl_lab(&args);
    assert_eq!(code, 0, "{err}");
    let demos = file::load(&out, &g).unwrap();
    assert_eq!(
        demos,
        left_half_demonstrations(&g),
        "the CLI generates what the core does"
    );
    assert_eq!(rl_lab(&args).out, out, "same seed, same file");
    let path = temp("left-half.json");
    std::fs::write(&path, &out).unwrap();
    let path = path.to_str().unwrap();
    let CliRun { code, out, err } = rl_lab(&["irl", "--preset", "irl-goal-pit", "--demos", path, "--format", "json"]);
    assert_eq!(code, 0, "{err}");
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    for key in [
        "rows",
        "cols",
        "reward",
        "utilities",
        "policy",
        "bc_policy",
        "bc_ties",
        "demonstrated_states",
        "iterations",
    ] {
        assert!(v.get(key).is_some(), "missing {key}");
    }
    assert_eq!((v["rows"].as_u64(), v["cols"].as_u64()), (Some(5), Some(9)));
    assert!(v["iterations"].as_u64().unwrap() >= 1);
    let action = |x: &serde_json::Value| x.as_str().and_then(Action::parse);
    for r in 0..5 {
        for c in 0..9 {
            let cell = g.cell(r, c);
            assert_eq!(v["reward"][r][c].is_null(), cell.is_wall());
            assert_eq!(v["utilities"][r][c].is_null(), cell.is_wall());
            assert_eq!(v["policy"][r][c].is_null(), !cell.is_open(), "({r}, {c})");
        }
    }
    for &(r, c) in &right_half(&g) {
        assert!(v["bc_policy"][r][c].is_null());
        let reached = follow(&g, |(r, c)| action(&v["policy"][r][c]), (r, c));
        assert_eq!(reached, Some(GOAL));
    }
    for &(r, c) in &left_half(&g) {
        assert!(
            action(&v["bc_policy"][r][c]).is_some(),
            "every left start was demonstrated"
        );
    }
    let reward = |r: usize, c: usize| v["reward"][r][c].as_f64();
    let goal = reward(GOAL.0, GOAL.1).unwrap();
    for r in 0..5 {
        for c in 0..9 {
            if (r, c) != GOAL {
                assert!(reward(r, c).is_none_or(|x| x < goal));
            }
        }
    }
    // The table says the same in arrows.
    let CliRun {
        code,
        out: table,
        err: _,
    } = rl_lab(&["irl", "--preset", "irl-goal-pit", "--demos", path]);
    assert_eq!(code, 0);
    assert!(
        table.contains("π_BC: behaviour cloning (· = no demonstration here; ↑→ = tied counts)"),
        "{table}"
    );
    assert!(table.contains("converged after"), "{table}");
    // Same input, same output; the projection method runs too.
    assert_eq!(
        rl_lab(&["irl", "--preset", "irl-goal-pit", "--demos", path, "--format", "json"]).out,
        out
    );
    let CliRun { code, out: _, err } = rl_lab(&[
        "irl",
        "--preset",
        "irl-goal-pit",
        "--demos",
        path,
        "--method",
        "projection",
        "--features",
        "hand-made",
        "--format",
        "json",
    ]);
    assert_eq!(code, 0, "{err}");
}

/// Two demonstrations leave the start with different actions: behaviour
/// cloning's counts tie there, and `rl-lab irl` lists both in `bc_ties` (and
/// the table), `bc_policy` taking the first in `Up, Right, Down, Left` order.
#[test]
fn cli_lists_behaviour_clonings_tied_actions() {
    let layout_path = temp("tie-layout.txt");
    std::fs::write(&layout_path, "name: tie\nnoise: 0\n. . . +1\nS . . .\n").unwrap();
    let demos_path = temp("tie-demos.json");
    std::fs::write(
        &demos_path,
        concat!(
            r#"{"demonstrations": [[{"row": 1, "col": 0, "action": "up"}, {"row": 0, "col": 0, "action": "right"}, "#,
            r#"{"row": 0, "col": 1, "action": "right"}, {"row": 0, "col": 2, "action": "right"}, {"row": 0, "col": 3}],"#,
            r#"[{"row": 1, "col": 0, "action": "right"}, {"row": 1, "col": 1, "action": "right"}, "#,
            r#"{"row": 1, "col": 2, "action": "up"}, {"row": 0, "col": 2, "action": "right"}, {"row": 0, "col": 3}]]}"#
        ),
    )
    .unwrap();
    let (layout_path, demos_path) = (layout_path.to_str().unwrap(), demos_path.to_str().unwrap());
    let CliRun { code, out, err } = rl_lab(&["irl", layout_path, "--demos", demos_path, "--format", "json"]);
    assert_eq!(code, 0, "{err}");
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    let ties = |r: usize, c: usize| -> Vec<String> {
        v["bc_ties"][r][c]
            .as_array()
            .unwrap_or_else(|| panic!("bc_ties[{r}][{c}] is not an array: {}", v["bc_ties"]))
            .iter()
            .map(|a| a.as_str().unwrap().to_string())
            .collect()
    };
    assert_eq!(ties(1, 0), ["up", "right"], "the start's counts tie 1–1");
    assert_eq!(v["bc_policy"][1][0], "up", "the clone acts by the first of the ties");
    assert_eq!(ties(0, 2), ["right"], "two demonstrations agree at (0, 2)");
    assert_eq!(ties(1, 3), Vec::<String>::new(), "no demonstration passed (1, 3)");
    assert!(v["bc_policy"][1][3].is_null());
    assert_eq!(ties(0, 3), Vec::<String>::new(), "a terminal takes no action");
    // Every cell: bc_policy is the first tie, null exactly where there is none.
    for r in 0..2 {
        for c in 0..4 {
            assert_eq!(
                v["bc_policy"][r][c].as_str(),
                ties(r, c).first().map(String::as_str),
                "({r}, {c})"
            );
        }
    }
    // The table lists both arrows at the start.
    let CliRun { code, out: table, err } = rl_lab(&["irl", layout_path, "--demos", demos_path]);
    assert_eq!(code, 0, "{err}");
    let bc = table.split("π_BC").nth(1).expect("the clone's grid");
    assert!(bc.contains("↑→ S"), "{table}");
}

#[test]
fn cli_errors_are_one_line() {
    let bad = temp("bad.json");
    std::fs::write(
        &bad,
        r#"{"demonstrations": [[{"row": 4, "col": 0, "action": "up"}, {"row": 3, "col": 0}], [{"row": 1, "col": 2, "action": "up"}]]}"#,
    )
    .unwrap();
    let bad = bad.to_str().unwrap();
    let CliRun { code, out, err } = rl_lab(&["irl", "--preset", "irl-goal-pit", "--demos", bad]);
    assert_eq!(code, 1);
    assert!(out.is_empty());
    assert_eq!(err.lines().count(), 1, "{err}");
    assert!(err.contains("trajectory 2, step 1: row 1, col 2 is a wall"), "{err}");
    let cases: [&[&str]; 6] = [
        &["irl", "--preset", "irl-goal-pit", "--demos", "/nonexistent/demos.json"],
        &["demos", "--preset", "irl-goal-pit", "--starts", "1,2"],
        &["demos", "--preset", "irl-goal-pit", "--starts", "4;0"],
        &["demos", "--preset", "irl-goal-pit", "--epsilon", "1.5"],
        &["demos", "--preset", "irl-goal-pit", "--starts", "9,9"],
        &["demos", "--preset", "irl-goal-pit", "--episodes", "0"],
    ];
    for args in cases {
        let CliRun { code, out: _, err } = rl_lab(args);
        assert_eq!(code, 1, "{args:?}: {err}");
        assert_eq!(err.lines().count(), 1, "{args:?}: {err}");
        assert!(err.starts_with("rl-lab: error: "), "{err}");
    }
    let CliRun { code, out: _, err: _ } =
        rl_lab(&["irl", "--preset", "irl-goal-pit", "--demos", bad, "--method", "lp"]);
    assert_eq!(code, 2, "clap's usage errors exit 2");
}

/// Noise-free demonstrations of the random policy are cut off at the step
/// cap, end where they stopped, and load back.
#[test]
fn cli_random_policy_respects_the_step_cap() {
    let g = preset("aima-4x3");
    let CliRun { code, out, err } = rl_lab(&[
        "demos",
        "--preset",
        "aima-4x3",
        "--policy",
        "random",
        "--episodes",
        "20",
        "--step-cap",
        "6",
        "--noise-free",
        "--seed",
        "3",
    ]);
    assert_eq!(code, 0, "{err}");
    let d = file::load(&out, &g).unwrap();
    assert_eq!(d.len(), 20);
    assert!(d.trajectories.iter().all(|t| t.steps.len() <= 6 && t.end.is_some()));
    assert!(d
        .trajectories
        .iter()
        .any(|t| t.steps.len() == 6 && !t.reached_terminal(&g)));
}
