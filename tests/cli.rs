//! The `rl-lab` command line: its JSON for every preset, its formats, and
//! its error messages.

mod common;

use common::{rl_lab, rl_lab_json as json, CliRun};

#[test]
fn layouts_lists_every_preset() {
    let CliRun { code, out, err: _ } = rl_lab(&["layouts"]);
    assert_eq!(code, 0);
    for p in rl_lab::gridworld::presets::PRESETS {
        assert!(out.lines().any(|l| l.starts_with(p.id)), "{} missing from\n{out}", p.id);
    }
}

#[test]
fn solve_prints_the_json_object_for_every_preset() {
    for p in rl_lab::gridworld::presets::PRESETS {
        let v = json(&["solve", "--preset", p.id, "--format", "json"]);
        let g = p.layout();
        assert_eq!(v["rows"], g.rows() as u64);
        assert_eq!(v["cols"], g.cols() as u64);
        assert_eq!(v["converged"], true, "{}", p.id);
        assert!(v["sweeps"].as_u64().unwrap() >= 1);
        assert!(v["residual"].is_number());
        let (u, pol, q) = (&v["utilities"], &v["policy"], &v["q_values"]);
        for r in 0..g.rows() {
            for c in 0..g.cols() {
                let cell = g.cell(r, c);
                assert_eq!(u[r][c].is_null(), cell.is_wall(), "{} ({r},{c})", p.id);
                assert_eq!(pol[r][c].is_null(), !cell.is_open(), "{} ({r},{c})", p.id);
                assert_eq!(q[r][c].is_null(), !cell.is_open());
                if cell.is_open() {
                    assert!(["up", "right", "down", "left"].contains(&pol[r][c].as_str().unwrap()));
                    // U(s) = max_a Q(s, a).
                    let qs: Vec<f64> = ["up", "right", "down", "left"]
                        .iter()
                        .map(|a| q[r][c][a].as_f64().unwrap())
                        .collect();
                    let max = qs.iter().cloned().fold(f64::NEG_INFINITY, f64::max);
                    assert!((max - u[r][c].as_f64().unwrap()).abs() < 1e-5, "{} ({r},{c})", p.id);
                }
            }
        }
    }
}

#[test]
fn robot_world_answers_come_out_of_the_cli() {
    let v = json(&[
        "solve",
        "--preset",
        "robot-world-adjacent",
        "--format",
        "json",
        "--tolerance",
        "1e-12",
    ]);
    // U31 is the bottom-right cell: row 1 (0-based, top first), column 2.
    assert!((v["utilities"][1][2].as_f64().unwrap() - 96.12605235204434).abs() < 1e-6);
    let v = json(&[
        "solve",
        "--preset",
        "robot-world-stay",
        "--algorithm",
        "policy-iteration",
        "--format",
        "json",
    ]);
    assert!((v["utilities"][1][0].as_f64().unwrap() - 75.21655228449967).abs() < 1e-6);
}

#[test]
fn sweeps_k_runs_exactly_k_sweeps() {
    let v = json(&["solve", "--preset", "aima-4x3", "--sweeps", "2", "--format", "json"]);
    assert_eq!(v["sweeps"], 2);
    assert_eq!(v["converged"], false);
    // U_2 next to +1: -0.04 + 0.8 · 1 + 0.1 · (-0.04) + 0.1 · (-0.04).
    assert!((v["utilities"][0][2].as_f64().unwrap() - 0.752).abs() < 1e-12);
}

#[test]
fn random_policy_and_flag_overrides() {
    let v = json(&[
        "solve",
        "--preset",
        "sutton-barto-4x4",
        "--policy",
        "random",
        "--format",
        "json",
    ]);
    assert!((v["utilities"][0][1].as_f64().unwrap() + 14.0).abs() < 1e-9);
    assert!((v["utilities"][0][3].as_f64().unwrap() + 22.0).abs() < 1e-9);
    let a = json(&["solve", "--preset", "aima-4x3", "--format", "json"]);
    let b = json(&[
        "solve",
        "--preset",
        "aima-4x3",
        "--gamma",
        "0.5",
        "--living-reward",
        "-0.1",
        "--format",
        "json",
    ]);
    assert!(b["utilities"][2][0].as_f64().unwrap() < a["utilities"][2][0].as_f64().unwrap());
    let c = json(&[
        "solve",
        "--preset",
        "robot-world-stay",
        "--noise-model",
        "adjacent",
        "--noise",
        "0.1",
        "--format",
        "json",
    ]);
    assert!((c["utilities"][1][2].as_f64().unwrap() - 96.12605235204434).abs() < 1e-5);
}

#[test]
fn table_csv_and_latex() {
    let CliRun { code, out, err: _ } = rl_lab(&["solve", "--preset", "aima-4x3"]);
    assert_eq!(code, 0);
    assert!(
        out.contains("0.705 ↑ S") && out.contains("#####") && out.contains("converged after"),
        "{out}"
    );
    let CliRun {
        code: _,
        out: csv,
        err: _,
    } = rl_lab(&[
        "solve",
        "--preset",
        "robot-world-deterministic",
        "--format",
        "csv",
        "--tolerance",
        "1e-12",
    ]);
    // A header, then a line per cell, top row first: its label in the
    // notes' notation, row and col from the top, type, U and π.
    let mut lines = csv.lines();
    assert_eq!(
        lines.next(),
        Some("cell,row,col,type,utility,policy,q_up,q_right,q_down,q_left")
    );
    let cells: Vec<(String, f64, String)> = lines
        .map(|l| {
            // The quoted label holds a comma: split after it.
            let end = l[1..].find('"').unwrap() + 2;
            let f: Vec<&str> = l[end + 1..].split(',').collect();
            (
                l[..end].to_string(),
                f[3].parse::<f64>().unwrap().round(),
                f[4].to_string(),
            )
        })
        .collect();
    let utilities: Vec<f64> = cells.iter().map(|c| c.1).collect();
    assert_eq!(utilities, vec![90.0, 100.0, 0.0, 81.0, 90.0, 100.0]);
    assert_eq!(
        cells[0].0, "\"(1,2)\"",
        "the top-left cell of a 3 × 2 grid, in (column,row)"
    );
    assert_eq!(cells[3].0, "\"(1,1)\"");
    assert_eq!(cells[0].2, "right");
    let CliRun {
        code: _,
        out: tex,
        err: _,
    } = rl_lab(&[
        "solve",
        "--preset",
        "robot-world-deterministic",
        "--format",
        "latex",
        "--decimals",
        "0",
    ]);
    assert!(
        tex.contains("\\begin{tabular}{|c|c|c|}") && tex.contains("$81$ $\\uparrow\\rightarrow$"),
        "{tex}"
    );
}

#[test]
fn errors_are_one_clear_line_and_a_non_zero_exit() {
    let dir = std::env::temp_dir().join(format!("rl-lab-cli-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let bad = dir.join("bad.txt");
    std::fs::write(&bad, "gamma: 0.9\n. . +1\n. x .\n").unwrap();
    let CliRun { code, out, err } = rl_lab(&["solve", bad.to_str().unwrap()]);
    assert_eq!(code, 1);
    assert!(out.is_empty());
    assert_eq!(err.lines().count(), 1, "{err}");
    assert!(
        err.starts_with(&format!(
            "rl-lab: error: {}: line 3, column 3: unknown cell `x`",
            bad.display()
        )),
        "{err}"
    );

    let ragged = dir.join("ragged.txt");
    std::fs::write(&ragged, ". . .\n. .\n").unwrap();
    let CliRun { code, out: _, err } = rl_lab(&["solve", ragged.to_str().unwrap()]);
    assert_eq!(code, 1);
    assert!(err.contains("line 2, column 1: ragged rows"), "{err}");

    let CliRun { code, out: _, err } = rl_lab(&["solve", "--preset", "aima-4x3", "--gamma", "1.2"]);
    assert_eq!(code, 1);
    assert_eq!(
        err.trim(),
        "rl-lab: error: bad parameter: discount γ = 1.2 is out of range: it must lie in [0, 1]"
    );

    let CliRun { code, out: _, err } = rl_lab(&["solve", "--preset", "nope"]);
    assert_eq!(code, 1);
    assert!(err.contains("no preset `nope`; the presets are: aima-4x3"), "{err}");

    let CliRun { code, out: _, err } = rl_lab(&["solve", dir.join("missing.txt").to_str().unwrap()]);
    assert_eq!(code, 1);
    assert!(err.contains("cannot read") && err.contains("missing.txt"), "{err}");

    let CliRun { code, out: _, err } = rl_lab(&["solve", "--preset", "robot-world-adjacent", "--noise", "0.5"]);
    assert_eq!(code, 1);
    assert!(err.contains("too large for the adjacent model"), "{err}");

    let CliRun { code, out: _, err } = rl_lab(&["solve", "--preset", "aima-4x3", "--format", "yaml"]);
    assert_eq!(code, 2);
    assert!(err.contains("invalid value 'yaml'"), "{err}");
    assert!(!err.contains("panicked"));
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn a_negative_count_is_a_range_error_and_a_negative_reward_a_value() {
    for args in [
        &["cartpole", "train", "--learner", "boxes", "--seed", "-1"][..],
        &["learn", "--preset", "aima-4x3", "--learner", "td", "--episodes", "-3"][..],
        &["solve", "--preset", "aima-4x3", "--sweeps", "-3"][..],
    ] {
        let run = rl_lab(args);
        assert_ne!(run.code, 0, "{args:?}");
        assert!(run.err.contains("≥ 0, got -"), "{args:?}: {}", run.err);
        assert!(!run.err.contains("tip:"), "no advice to write `-- -1`: {}", run.err);
    }
    let run = rl_lab(&["solve", "--preset", "aima-4x3", "--tolerance", "-1"]);
    assert!(run.err.contains("positive"), "{}", run.err);
    let run = rl_lab(&["solve", "--preset", "aima-4x3", "--living-reward", "-0.1"]);
    assert_eq!(run.code, 0, "{}", run.err);
}

#[test]
fn gamma_one_trap_warns_and_reports_not_converged() {
    let dir = std::env::temp_dir().join(format!("rl-lab-trap-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let trap = dir.join("trap.txt");
    std::fs::write(&trap, "gamma: 1\nliving_reward: 1\n. .\n").unwrap();
    let CliRun { code, out, err } = rl_lab(&[
        "solve",
        trap.to_str().unwrap(),
        "--format",
        "json",
        "--max-sweeps",
        "500",
    ]);
    // Printed, said on stderr and in the JSON, and exit status 3 — the one
    // rule for value and policy iteration alike.
    assert_eq!(code, 3);
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert_eq!(v["converged"], false);
    assert!(err.contains("did not converge"), "{err}");
    let pi = rl_lab(&[
        "solve",
        trap.to_str().unwrap(),
        "--algorithm",
        "policy-iteration",
        "--max-sweeps",
        "500",
    ]);
    assert_eq!(pi.code, 3, "{}", pi.err);
    assert!(pi.err.contains("policy iteration"), "{}", pi.err);
    let _ = std::fs::remove_dir_all(&dir);
}

/// `rl-lab … | head`: a reader that closes the pipe early ends the program
/// quietly (as it ends `cat`), with no panic message.
#[cfg(unix)]
#[test]
fn a_closed_pipe_ends_the_output_quietly() {
    use std::process::{Command, Stdio};
    let mut child = Command::new(env!("CARGO_BIN_EXE_rl-lab"))
        .args([
            "exercise",
            "sheet",
            "--preset",
            "aima-4x3",
            "--solutions",
            "--format",
            "latex",
        ])
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("rl-lab runs");
    drop(child.stdout.take()); // the reader goes away before the first line
    let out = child.wait_with_output().expect("rl-lab ends");
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(!err.contains("panicked"), "{err}");
    assert_ne!(out.status.code(), Some(101), "a panic's exit status");
}

#[test]
fn help_teaches_the_layout_format_conventions_cells_defaults_and_exit_statuses() {
    let all = rl_lab(&["help"]);
    assert_eq!(all.code, 0);
    for topic in ["layout", "conventions", "coords", "defaults", "exit"] {
        assert!(
            all.out.contains(&format!("  {topic} ")),
            "{topic} not listed:\n{}",
            all.out
        );
        let t = rl_lab(&["help", topic]);
        assert_eq!(t.code, 0, "{topic}");
        assert!(t.out.len() > 200, "{topic}: {}", t.out);
    }
    assert!(rl_lab(&["help", "layout"]).out.contains("reward_convention"));
    assert!(rl_lab(&["help", "conventions"]).out.contains("perpendicular"));
    assert!(rl_lab(&["help", "coords"]).out.contains("bottom left"));
    assert!(rl_lab(&["help", "exit"]).out.contains("130"));
    // A subcommand's help, and its usage names --preset beside FILE.
    let solve = rl_lab(&["help", "solve"]);
    assert!(solve.out.contains("<FILE | --preset NAME>"), "{}", solve.out);
    let unknown = rl_lab(&["help", "nope"]);
    assert_eq!(unknown.code, 1);
    assert!(unknown.err.contains("layout, conventions"), "{}", unknown.err);
}

#[test]
fn tables_print_cells_in_the_notes_notation_unless_asked_otherwise() {
    let notes = rl_lab(&["solve", "--preset", "aima-4x3"]);
    let lines: Vec<&str> = notes.out.lines().collect();
    let header = lines.iter().position(|l| l.trim_start().starts_with("x 1")).unwrap();
    assert!(lines[header + 1].starts_with("y 3"), "{}", notes.out);
    assert!(lines[header + 3].starts_with("y 1  0.705 ↑ S"), "{}", notes.out);
    let rowcol = rl_lab(&["--coords", "rowcol", "solve", "--preset", "aima-4x3"]);
    assert!(rowcol.out.contains("row 3  0.705 ↑ S"), "{}", rowcol.out);
    // A nameless layout's heading starts with what was run, not " — ".
    let dir = std::env::temp_dir().join(format!("rl-lab-nameless-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let file = dir.join("nameless.txt");
    std::fs::write(&file, ". +1\n").unwrap();
    let run = rl_lab(&["solve", file.to_str().unwrap()]);
    assert!(run.out.starts_with("value iteration"), "{}", run.out);
    let _ = std::fs::remove_dir_all(&dir);
}
