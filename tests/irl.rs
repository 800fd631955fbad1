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
fn maxent_gradient_matches_finite_differences_of_its_objective() {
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

/// For γ = 1, deterministic moves and demonstrations that end at a
/// terminal, ℓ(θ) + (λ/2)‖θ‖² is exactly the mean log-likelihood of the
/// demonstrated actions, (1/N) Σ_i Σ_k log π_k(a_k|s_k), at every iterate
/// (elsewhere it is not: see the standard example below).
#[test]
fn the_objective_is_the_demonstrations_log_likelihood_for_deterministic_moves_ending_at_a_terminal() {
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

/// (1/N) Σ_i Σ_t log π_t(a_t | s_t) of the demonstrations under the
/// soft-optimal policy of `reward`, computed here from scratch with the
/// generic model interface: on the layout with R as its rewards,
/// V_H = 0 on open cells, V(t) = R(t) on terminals,
/// Q_t(s, a) = R(s) + γ Σ_{s'} P(s'|s, a) V_{t+1}(s'), V_t = log Σ_a e^{Q_t},
/// π_t = e^{Q_t − V_t}; step t of a demonstration reads π_t.
fn soft_policy_log_likelihood(g: &Gridworld, demos: &Demonstrations, reward: &[f64], horizon: usize) -> f64 {
    use rl_lab::mdp::Model;
    let model = rl_lab::irl::reward_layout(g, reward).unwrap().model();
    let n = model.num_states();
    let mut v: Vec<f64> = (0..n)
        .map(|s| if g.cells()[s].is_terminal() { reward[s] } else { 0.0 })
        .collect();
    let mut log_pi = vec![vec![[0.0; 4]; n]; horizon];
    for t in (0..horizon).rev() {
        let mut earlier = v.clone();
        for s in (0..n).filter(|&s| g.cells()[s].is_open()) {
            let q: [f64; 4] = std::array::from_fn(|a| model.q_value(s, a, &v));
            let m = q.iter().copied().fold(f64::NEG_INFINITY, f64::max);
            let log_z = m + q.iter().map(|x| (x - m).exp()).sum::<f64>().ln();
            log_pi[t][s] = q.map(|x| x - log_z);
            earlier[s] = log_z;
        }
        v = earlier;
    }
    let total: f64 = demos
        .trajectories
        .iter()
        .map(|d| {
            d.steps
                .iter()
                .enumerate()
                .map(|(t, step)| log_pi[t][g.index(step.row, step.col)][step.action.index()])
                .sum::<f64>()
        })
        .sum();
    total / demos.len() as f64
}

/// The demonstrations the Demonstrations view's Generate makes with its
/// settings as the page opens (the optimal expert, ε = 0, 5 episodes from
/// the start cell under the layout's noise, seed 0) on the layout of its
/// "Open the inverse-RL layout" button: the standard example.
fn standard_example() -> (Gridworld, Demonstrations) {
    use rl_lab::demos::lab::{DemosLab, DemosMsg};
    use rl_lab::lab::Lab;
    let g = std::rc::Rc::new(preset("irl-goal-pit"));
    let mut lab = DemosLab::new();
    lab.apply(DemosMsg::Layout(g.clone()), 0.0);
    lab.apply(DemosMsg::Generate, 0.0);
    let demos = lab.demonstrations().clone();
    assert_eq!(demos.len(), 5);
    ((*g).clone(), demos)
}

/// On every preset, with demonstrations that reach a terminal and with ones
/// that stop short (the random expert cut off after 3 steps), for both
/// feature sets, at θ = 0 and along the ascent: the log-likelihood MaxEnt
/// reports (the run's, each iteration record's, `IrlRun`'s and the
/// summary's) is ≤ 0 and is the soft policy's log-probability of the
/// demonstrated actions computed from scratch.
#[test]
fn maxent_reports_the_soft_policys_log_likelihood_of_the_demonstrated_actions_on_every_preset() {
    let mut checked = 0;
    for p in presets::PRESETS {
        let g = p.layout();
        let start = g
            .start()
            .unwrap_or_else(|| g.position(g.cells().iter().position(|c| c.is_open()).unwrap()));
        let mut shown = Generation::optimal(vec![start]);
        shown.episodes_per_start = 5;
        let mut short = Generation::optimal(vec![start]);
        short.expert = Expert::UniformRandom;
        short.episodes_per_start = 5;
        short.step_cap = 3;
        short.seed = 1;
        for generation in [shown, short] {
            let demos = generate(&g, &generation).unwrap();
            for features in FeatureSet::ALL {
                let config = IrlConfig {
                    features,
                    ..IrlConfig::new(IrlMethod::MaxEnt)
                };
                let mut run = IrlRun::new(&g, &demos, &config).unwrap();
                for iterations in [0, 1, 5, 20] {
                    while run.iterations() < iterations && run.step().is_some() {}
                    let IrlRun::MaxEnt(maxent) = &run else { unreachable!() };
                    let reported = maxent.action_log_likelihood();
                    let direct = soft_policy_log_likelihood(&g, &demos, &maxent.reward(), maxent.horizon());
                    let at = format!("{} {features:?} {:?} after {iterations}", p.id, generation.expert);
                    assert!(reported <= 0.0, "{at}: {reported}");
                    assert!(
                        (reported - direct).abs() <= 1e-9 * (1.0 + direct.abs()),
                        "{at}: reported {reported}, from the soft policy {direct}"
                    );
                    assert_eq!(run.log_likelihood(), Some(reported), "{at}");
                    if let Some(last) = run.history().last() {
                        assert_eq!(last.log_likelihood, Some(reported), "{at}");
                    }
                    checked += 1;
                }
                let summary = IrlSummary::new(&g, &demos, &run, Some(start)).unwrap();
                assert_eq!(summary.mean_action_log_likelihood, run.log_likelihood(), "{}", p.id);
            }
        }
    }
    assert_eq!(checked, presets::PRESETS.len() * 2 * 2 * 4);
}

/// The objective the ascent climbs, ℓ(θ) = θ · f̃ − log Z − (λ/2)‖θ‖², is the
/// dual of maximum causal entropy, not a log-likelihood: on the standard
/// example (noisy moves, γ = 0.9) it ends positive with both feature sets,
/// while the log-likelihood of the demonstrated actions stays below 0.
#[test]
fn on_the_standard_example_the_maxent_objective_is_positive_but_the_log_likelihood_is_not() {
    let (g, demos) = standard_example();
    for features in FeatureSet::ALL {
        let mut run = MaxEnt::new(
            &g,
            &demos,
            &MaxEntConfig {
                features,
                ..MaxEntConfig::default()
            },
        )
        .unwrap();
        assert_eq!(run.run_to_convergence(), Progress::Converged, "{features:?}");
        assert!(run.objective() > 1.0, "{features:?}: ℓ = {}", run.objective());
        assert!(run.action_log_likelihood() < 0.0, "{features:?}");
    }
}

/// Over the iterations on the standard example the log-likelihood of the
/// demonstrated actions rises from the θ = 0 policy's by more than 10 nats
/// per demonstration, and ends within 1 nat of the best it reached on the
/// way (the ascent climbs ℓ, not this log-likelihood, so it may give a
/// little back).
#[test]
fn the_log_likelihood_of_the_demonstrated_actions_rises_over_maxent_iterations_on_the_standard_example() {
    let (g, demos) = standard_example();
    for features in FeatureSet::ALL {
        let config = IrlConfig {
            features,
            ..IrlConfig::new(IrlMethod::MaxEnt)
        };
        let mut run = IrlRun::new(&g, &demos, &config).unwrap();
        let first = run.log_likelihood().unwrap();
        assert_eq!(run.run_to_convergence(), Progress::Converged, "{features:?}");
        let curve: Vec<f64> = run.history().iter().map(|i| i.log_likelihood.unwrap()).collect();
        let last = *curve.last().unwrap();
        let best = curve.iter().copied().fold(first, f64::max);
        assert!(last > first + 10.0, "{features:?}: {first} → {last}");
        assert!(last >= best - 1.0, "{features:?}: best {best}, last {last}");
        assert!(curve.iter().all(|&l| l > first), "{features:?}: {curve:?}");
    }
}

/// The projection method's policy is a mixture of deterministic ones: it
/// reports no log-likelihood.
#[test]
fn the_projection_method_reports_no_log_likelihood() {
    let (g, demos) = standard_example();
    let mut run = IrlRun::new(&g, &demos, &IrlConfig::new(IrlMethod::Projection)).unwrap();
    run.run(3);
    assert!(run.iterations() >= 1);
    assert_eq!(run.log_likelihood(), None);
    assert!(run.history().iter().all(|i| i.log_likelihood.is_none()));
}

/// The Demonstrations view's status line shows the log-likelihood of the
/// demonstrated actions under its name, and ℓ(θ) as the MaxEnt objective.
#[test]
fn the_demonstrations_view_names_the_log_likelihood_and_the_objective() {
    use rl_lab::demos::lab::{DemosLab, DemosMsg};
    use rl_lab::i18n::Lang;
    use rl_lab::lab::Lab;
    let g = std::rc::Rc::new(preset("irl-goal-pit"));
    let mut lab = DemosLab::new();
    lab.apply(DemosMsg::Layout(g.clone()), 0.0);
    lab.apply(DemosMsg::Generate, 0.0);
    lab.apply(DemosMsg::IrlStep, 0.0);
    let mut t = 0.0;
    while lab.busy() {
        t += 16.0;
        lab.frame(t, &|| 0.0);
    }
    let run = lab.irl().unwrap();
    assert_eq!(run.iterations(), 1);
    let status = lab.irl_status().render(Lang::En);
    assert!(
        status.contains("log-likelihood of the demonstrated actions"),
        "{status}"
    );
    assert!(status.contains("objective ℓ(θ)"), "{status}");
    let shown = rl_lab::i18n::fmt_short(Lang::En, run.log_likelihood().unwrap());
    assert!(shown.starts_with('-') || shown.starts_with('−'), "{shown}");
    assert!(status.contains(&shown), "{status} lacks {shown}");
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
    // In the notes' (column,row) from the bottom left, as --starts reads them.
    let starts: Vec<String> = left_half(&g)
        .iter()
        .map(|&(r, c)| rl_lab::gridworld::coords::CoordStyle::AimaXy.format(&g, r, c))
        .collect();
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

/// `rl-lab irl` on the standard example: the JSON's
/// `mean_action_log_likelihood` is the run's log-likelihood of the
/// demonstrated actions (≤ 0), `objective` stays the MaxEnt objective ℓ(θ)
/// (positive here), and the table names both.
#[test]
fn cli_irl_reports_the_mean_log_likelihood_of_the_demonstrated_actions() {
    let (g, demos) = standard_example();
    let path = temp("standard-example.json");
    std::fs::write(&path, file::to_json(&demos)).unwrap();
    let path = path.to_str().unwrap();
    let mut run = IrlRun::new(&g, &demos, &IrlConfig::new(IrlMethod::MaxEnt)).unwrap();
    run.run_to_convergence();
    let want = run.log_likelihood().unwrap();
    let CliRun { code, out, err } = rl_lab(&["irl", "--preset", "irl-goal-pit", "--demos", path, "--format", "json"]);
    assert_eq!(code, 0, "{err}");
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    let got = v["mean_action_log_likelihood"].as_f64().unwrap();
    assert!(got <= 0.0);
    assert!((got - want).abs() <= 1e-12 * want.abs(), "{got} vs {want}");
    assert!(v["objective"].as_f64().unwrap() > 0.0, "ℓ(θ) on the standard example");
    let CliRun { code, out: table, err } = rl_lab(&["irl", "--preset", "irl-goal-pit", "--demos", path]);
    assert_eq!(code, 0, "{err}");
    let line = table.lines().nth(1).unwrap();
    assert!(
        line.contains(&format!(
            "mean log-likelihood of the demonstrated actions (1/N) Σ_i Σ_t log π_θ(a_t | s_t) = {want:.6}"
        )),
        "{line}"
    );
    assert!(line.contains("MaxEnt objective ℓ(θ)"), "{line}");
    assert!(!line.contains("log-likelihood per demonstration ℓ(θ)"), "{line}");
    // The projection method has no log-likelihood to report.
    let CliRun { code, out, err } = rl_lab(&[
        "irl",
        "--preset",
        "irl-goal-pit",
        "--demos",
        path,
        "--method",
        "projection",
        "--format",
        "json",
    ]);
    assert_eq!(code, 0, "{err}");
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert!(v["mean_action_log_likelihood"].is_null());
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
        // (3,4): the wall in the second row from the top, third column.
        &["demos", "--preset", "irl-goal-pit", "--starts", "3,4"],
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
