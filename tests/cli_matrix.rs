//! `rl-lab solve` over the cross product of its mode flags: every
//! combination of `--algorithm`, `--policy`, `--sweeps`, `--in-place`,
//! `--tolerance` and `--max-sweeps` is either refused with a one-line
//! message (exit 1 or 2) or prints JSON that names what it computed
//! (`algorithm`, `sweep_mode`, `unit`), a table heading that names the same,
//! and the utilities the core computes directly for that method.

mod common;

use common::rl_lab;
use rl_lab::gridworld::presets;
use rl_lab::mdp::Model;
use rl_lab::solve::{self, policy_iteration::PolicyIteration, Policy, Stopping, SweepMode, ValueIteration};

/// U after exactly `k` sweeps from 0, written out here with the state
/// machine's own `sweep_with` (not the CLI's helper).
fn sweeps_by_hand(model: &impl Model, mode: SweepMode, policy: Option<&Policy>, k: usize) -> Vec<f64> {
    let mut vi = ValueIteration::new(model.num_states(), mode);
    for _ in 0..k {
        vi.sweep_with(model, policy);
    }
    vi.utility().to_vec()
}

/// U^{π_k}: the exact evaluation of the policy after `k` improvements (or
/// of the stable one, if it is reached first).
fn rounds_by_hand(model: &impl Model, k: usize) -> Vec<f64> {
    let mut pi = PolicyIteration::new(model);
    let stopping = Stopping::default();
    for _ in 0..k {
        pi.evaluate(model, &stopping).unwrap();
        if pi.improve(model).is_empty() {
            break;
        }
    }
    pi.evaluate(model, &stopping).unwrap();
    pi.utility().to_vec()
}

fn assert_close(got: &serde_json::Value, want: &[f64], grid: &rl_lab::gridworld::Gridworld, what: &str) {
    for r in 0..grid.rows() {
        for c in 0..grid.cols() {
            let s = grid.index(r, c);
            match got[r][c].as_f64() {
                Some(u) => assert!((u - want[s]).abs() < 1e-9, "{what}: ({r},{c}) {u} != {}", want[s]),
                None => assert!(grid.cell(r, c).is_wall(), "{what}: ({r},{c}) is null"),
            }
        }
    }
}

#[test]
fn every_mode_flag_combination_is_honoured_or_refused() {
    let grid = presets::find("aima-4x3").unwrap().layout();
    let model = grid.model();
    let algorithms = [None, Some("value-iteration"), Some("policy-iteration")];
    let policies = [None, Some("optimal"), Some("random")];
    let sweeps = [None, Some(0), Some(1), Some(3)];
    let tolerances = [None, Some("1e-8")];
    let caps = [None, Some("40")];
    let mut honoured = 0;
    let mut refused = 0;
    for algorithm in algorithms {
        for policy in policies {
            for k in sweeps {
                for in_place in [false, true] {
                    for tolerance in tolerances {
                        for cap in caps {
                            let mut args: Vec<String> = ["solve", "--preset", "aima-4x3", "--format", "json"]
                                .iter()
                                .map(|s| s.to_string())
                                .collect();
                            let mut push = |flag: &str, v: Option<String>| {
                                if let Some(v) = v {
                                    args.push(flag.into());
                                    args.push(v);
                                }
                            };
                            push("--algorithm", algorithm.map(String::from));
                            push("--policy", policy.map(String::from));
                            push("--sweeps", k.map(|k: usize| k.to_string()));
                            push("--tolerance", tolerance.map(String::from));
                            push("--max-sweeps", cap.map(String::from));
                            if in_place {
                                args.push("--in-place".into());
                            }
                            let argv: Vec<&str> = args.iter().map(String::as_str).collect();
                            let run = rl_lab(&argv);
                            let random = policy == Some("random");
                            let pi = algorithm == Some("policy-iteration");
                            // What must be refused: a random policy with an
                            // algorithm, in-place policy iteration, and a
                            // fixed count with a stopping rule.
                            let must_refuse = (random && algorithm.is_some())
                                || (pi && in_place && !random)
                                || (k.is_some() && (tolerance.is_some() || cap.is_some()));
                            if must_refuse {
                                assert_ne!(run.code, 0, "{argv:?} was not refused: {}", run.out);
                                assert!(run.out.is_empty(), "{argv:?} printed a result");
                                assert!(
                                    run.err.starts_with("rl-lab: error: ") || run.err.starts_with("error: "),
                                    "{argv:?}: {}",
                                    run.err
                                );
                                refused += 1;
                                continue;
                            }
                            let v: serde_json::Value =
                                serde_json::from_str(&run.out).unwrap_or_else(|e| panic!("{argv:?}: {e}: {}", run.err));
                            // Exit 0, or 3 when the values printed did not converge.
                            let want_code = if v["converged"] == false && k.is_none() { 3 } else { 0 };
                            assert_eq!(run.code, want_code, "{argv:?}: {}", run.err);
                            let mode = if in_place {
                                SweepMode::InPlace
                            } else {
                                SweepMode::Synchronous
                            };
                            let mode_name = if in_place { "in-place" } else { "synchronous" };
                            let stopping = Stopping {
                                tolerance: tolerance.map_or(solve::DEFAULT_TOLERANCE, |t| t.parse().unwrap()),
                                max_sweeps: cap.map_or(solve::DEFAULT_MAX_SWEEPS, |c| c.parse().unwrap()),
                            };
                            let (want_algorithm, want_mode, want) = if random {
                                let random = Policy::UniformRandom;
                                let (m, u) = match k {
                                    Some(k) => (mode_name, sweeps_by_hand(&model, mode, Some(&random), k)),
                                    None if in_place || tolerance.is_some() || cap.is_some() => {
                                        let mut vi = ValueIteration::new(model.num_states(), mode);
                                        vi.run_with(&model, Some(&random), &stopping);
                                        (mode_name, vi.utility().to_vec())
                                    }
                                    None => ("exact", solve::evaluate_exact(&model, &random).unwrap()),
                                };
                                ("random-policy-evaluation", m, u)
                            } else if pi {
                                let u = match k {
                                    Some(k) => rounds_by_hand(&model, k),
                                    None => solve::policy_iteration::solve(&model, &stopping).unwrap().utility,
                                };
                                ("policy-iteration", "exact", u)
                            } else {
                                let u = match k {
                                    Some(k) => sweeps_by_hand(&model, mode, None, k),
                                    None => {
                                        let mut vi = ValueIteration::new(model.num_states(), mode);
                                        vi.run(&model, &stopping);
                                        vi.utility().to_vec()
                                    }
                                };
                                ("value-iteration", mode_name, u)
                            };
                            assert_eq!(v["algorithm"], want_algorithm, "{argv:?}");
                            assert_eq!(v["sweep_mode"], want_mode, "{argv:?}");
                            assert_eq!(v["unit"], if pi { "round" } else { "sweep" }, "{argv:?}");
                            if let Some(k) = k {
                                if !pi {
                                    assert_eq!(v["sweeps"], k, "{argv:?}");
                                }
                            }
                            assert_close(&v["utilities"], &want, &grid, &format!("{argv:?}"));
                            // The table's heading names the same method.
                            let table_argv: Vec<&str> =
                                argv.iter().map(|a| if *a == "json" { "table" } else { a }).collect();
                            let table = rl_lab(&table_argv);
                            let heading = table.out.lines().next().unwrap_or_default();
                            let named = match (want_algorithm, want_mode) {
                                ("value-iteration", "in-place") => "value iteration (in-place sweeps)",
                                ("value-iteration", _) => "value iteration (synchronous sweeps)",
                                ("policy-iteration", _) => "policy iteration",
                                (_, "exact") => "uniform random policy (linear solve)",
                                (_, "in-place") => "uniform random policy (in-place sweeps)",
                                _ => "uniform random policy (synchronous sweeps)",
                            };
                            assert!(heading.contains(named), "{table_argv:?}: {heading}");
                            honoured += 1;
                        }
                    }
                }
            }
        }
    }
    assert!(honoured > 40 && refused > 40, "{honoured} honoured, {refused} refused");
}

#[test]
fn k_sweeps_in_place_differ_from_k_synchronous_ones_and_k_rounds_are_policy_iteration() {
    // The bug this guards: `--in-place --sweeps K` ran synchronous sweeps and
    // `--algorithm policy-iteration --sweeps K` ran value iteration.
    let json = |args: &[&str]| common::rl_lab_json(args);
    let sync = json(&["solve", "--preset", "aima-4x3", "--sweeps", "3", "--format", "json"]);
    let in_place = json(&[
        "solve",
        "--preset",
        "aima-4x3",
        "--sweeps",
        "3",
        "--in-place",
        "--format",
        "json",
    ]);
    assert_ne!(sync["utilities"], in_place["utilities"]);
    let pi = json(&[
        "solve",
        "--preset",
        "aima-4x3",
        "--algorithm",
        "policy-iteration",
        "--sweeps",
        "1",
        "--format",
        "json",
    ]);
    assert_ne!(
        pi["utilities"],
        json(&["solve", "--preset", "aima-4x3", "--sweeps", "1", "--format", "json"])["utilities"]
    );
    // U^{π_1} is a policy's value: at the fixed point of its own evaluation.
    let grid = presets::find("aima-4x3").unwrap().layout();
    assert_close(&pi["utilities"], &rounds_by_hand(&grid.model(), 1), &grid, "1 round");
    // Singular and plural in the table.
    let one = rl_lab(&["solve", "--preset", "aima-4x3", "--sweeps", "1"]);
    assert!(
        one.out.lines().nth(1).unwrap().starts_with("stopped after 1 sweep "),
        "{}",
        one.out
    );
}

#[test]
fn every_learn_flag_is_used_by_the_learner_or_refused() {
    // Each learner with each flag that only some learners use: run as asked
    // (exit 0, the learner named in the JSON) or refused with a reason.
    let learners = ["td", "q-learning", "sarsa", "adp", "dyna-q", "dqn"];
    let flags: [(&str, &[&str]); 8] = [
        ("policy", &["--policy", "random"]),
        ("planning", &["--planning", "3"]),
        ("lambda", &["--lambda", "0.5"]),
        ("traces", &["--lambda", "0.5", "--traces", "replacing"]),
        ("bare traces", &["--traces", "replacing"]),
        ("epsilon", &["--epsilon", "0.2"]),
        ("exploration function", &["--r-plus", "2", "--n-e", "3"]),
        ("two exploration rules", &["--epsilon", "0.2", "--r-plus", "2"]),
    ];
    for learner in learners {
        for (what, extra) in flags {
            let mut args = vec![
                "learn",
                "--preset",
                "aima-4x3",
                "--learner",
                learner,
                "--episodes",
                "3",
                "--format",
                "json",
            ];
            args.extend_from_slice(extra);
            let run = common::rl_lab(&args);
            let uses = match what {
                "policy" => matches!(learner, "td" | "adp"),
                "planning" => learner == "dyna-q",
                "lambda" | "traces" => matches!(learner, "td" | "q-learning" | "sarsa"),
                "bare traces" | "two exploration rules" => false,
                _ => matches!(learner, "q-learning" | "sarsa" | "adp" | "dyna-q"),
            };
            if uses {
                assert_eq!(run.code, 0, "{args:?}: {}", run.err);
                let v: serde_json::Value = serde_json::from_str(&run.out).unwrap();
                assert_eq!(v["episodes"], 3, "{args:?}");
            } else {
                assert_ne!(run.code, 0, "{args:?} ran, ignoring a flag: {}", run.out);
                assert!(
                    run.out.is_empty() && run.err.starts_with("rl-lab: error: "),
                    "{args:?}: {}",
                    run.err
                );
            }
        }
    }
    let zero = common::rl_lab(&[
        "learn",
        "--preset",
        "aima-4x3",
        "--learner",
        "q-learning",
        "--episodes",
        "0",
    ]);
    assert!(zero.err.contains("at least 1"), "{}", zero.err);
}

#[test]
fn every_cartpole_and_catch_train_mode_combination_is_honoured_or_refused() {
    let dir = std::env::temp_dir().join(format!("rl-lab-matrix-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let net = dir.join("net.json");
    let net = net.to_str().unwrap();
    let cartpole = [
        "boxes",
        "reinforce",
        "finite-difference",
        "imitation",
        "dqn",
        "reinforce-nn",
    ];
    let catch = ["dqn", "reinforce-nn"];
    for (command, learners) in [("cartpole", &cartpole[..]), ("catch", &catch[..])] {
        for learner in learners {
            for until_solved in [false, true] {
                for keep_last in [false, true] {
                    for save in [false, true] {
                        let mut args = vec![command, "train", "--learner", learner, "--episodes", "10"];
                        args.extend(["--eval-episodes", "2", "--format", "json"]);
                        if command == "cartpole" {
                            args.extend(["--max-steps", "50"]);
                        }
                        if until_solved {
                            args.push("--until-solved");
                        }
                        if keep_last {
                            args.push("--keep-last");
                        }
                        if save {
                            args.extend(["--save-network", net]);
                        }
                        let _ = std::fs::remove_file(net);
                        let run = common::rl_lab(&args);
                        let deep = matches!(*learner, "dqn" | "reinforce-nn");
                        let refused = (until_solved && (command == "catch" || keep_last || *learner == "imitation"))
                            || (!deep && (keep_last || save));
                        if refused {
                            assert_ne!(run.code, 0, "{args:?} ran: {}", run.out);
                            assert!(run.out.is_empty(), "{args:?}");
                            continue;
                        }
                        assert_eq!(run.code, 0, "{args:?}: {}", run.err);
                        let v: serde_json::Value = serde_json::from_str(&run.out).unwrap();
                        let played = v["episode_lengths"]
                            .as_array()
                            .or(v["returns"].as_array())
                            .unwrap()
                            .len();
                        assert!((1..=10).contains(&played), "{args:?}: {played} episodes");
                        if deep {
                            let reason = v["returned_network"]["reason"].as_str().unwrap();
                            if keep_last {
                                assert_eq!(reason, "last", "{args:?}");
                                assert_eq!(played, 10, "{args:?}: --keep-last trains the whole budget");
                            } else {
                                assert!(["solved", "best_check"].contains(&reason), "{args:?}: {reason}");
                            }
                        }
                        // --save-network writes the network the evaluation is of.
                        assert_eq!(std::path::Path::new(net).exists(), save, "{args:?}");
                        if save {
                            let text = std::fs::read_to_string(net).unwrap();
                            assert!(rl_lab::nn::Network::from_json(&text).is_ok(), "{args:?}");
                        }
                    }
                }
            }
        }
    }
    let _ = std::fs::remove_dir_all(&dir);
}
