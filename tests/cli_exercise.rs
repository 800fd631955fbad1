//! The course staff's command line: `rl-lab exercise check`, `grade` and
//! `sheet` read a cell exactly as a sheet prints it (in every `--coords`
//! notation), grade at the decimals the sheet prints, read decimal commas,
//! and `grade` marks a class's CSV row by row as `check` and the core do.
// Native only: it runs the command line and uses native-only dev-dependencies.
#![cfg(not(target_arch = "wasm32"))]

mod common;

use common::{rl_lab, rl_lab_json, CliRun};
use rl_lab::exercise::sheet::{Sheet, SheetOptions};
use rl_lab::exercise::{Answer, Ask, Diagnosis, Exercise, Expected, PolicySpec, Question, Solver, Stage};
use rl_lab::gridworld::coords::CoordStyle;
use rl_lab::gridworld::{presets, Action, Gridworld, Params};
use serde_json::Value;
use std::collections::{BTreeSet, HashMap};
use std::path::PathBuf;

fn preset(id: &str) -> Gridworld {
    presets::find(id).unwrap_or_else(|| panic!("no preset {id}")).layout()
}

/// A file in the temporary directory, unique to this test process and `name`.
fn temp_file(name: &str, text: &str) -> PathBuf {
    let path = std::env::temp_dir().join(format!("rl-lab-cli-exercise-{}-{name}", std::process::id()));
    std::fs::write(&path, text).unwrap();
    path
}

fn fails_with(args: &[&str], message: &str) {
    let CliRun { code, out, err } = rl_lab(args);
    assert_eq!(code, 1, "{args:?}: {out}{err}");
    assert!(out.is_empty(), "{args:?}: {out}");
    assert_eq!(err.lines().count(), 1, "{args:?}: {err}");
    assert!(err.contains(message), "{args:?}: wanted `{message}` in {err}");
}

fn question(row: usize, col: usize, ask: Ask, solver: Solver, stage: Stage) -> Question {
    Question {
        row,
        col,
        ask,
        solver,
        stage,
        decimals: 4,
        tolerance: None,
    }
}

fn number(v: &Value) -> f64 {
    v.as_f64().unwrap_or_else(|| panic!("not a number: {v}"))
}

/// The core's expected value as the JSON writes it.
fn expected_json(e: &Expected) -> Value {
    match e {
        Expected::Number(x) => serde_json::json!(x),
        Expected::Actions(a) => serde_json::json!(a[0].name()),
    }
}

fn same_value(a: &Value, b: &Value) -> bool {
    match (a.as_f64(), b.as_f64()) {
        (Some(x), Some(y)) => (x - y).abs() <= 1e-12 * x.abs().max(1.0),
        _ => a == b,
    }
}

// ---------- a sheet's labels work in check and grade ----------

/// "N. Answer: **U₂(3,3) = 0.7520**" → ("U₂(3,3)", "0.7520").
fn sheet_answers(markdown: &str) -> Vec<(String, String)> {
    markdown
        .lines()
        .filter_map(|line| {
            let rest = line.split_once("Answer: **")?.1.strip_suffix("**")?;
            let (q, v) = rest.split_once(" = ")?;
            Some((q.to_string(), v.to_string()))
        })
        .collect()
}

/// One question of the every-kind test: its check flags, and the core's question.
struct Kind {
    flags: Vec<String>,
    answer: String,
    question: Question,
}

/// Every question kind about the cell a sheet label names.
fn kinds(row: usize, col: usize, terminal: bool) -> Vec<Kind> {
    let vi = Solver::ValueIteration;
    let random = Solver::Evaluation(PolicySpec::Random);
    let kind = |flags: &[&str], answer: &str, q: Question| Kind {
        flags: flags.iter().map(|s| s.to_string()).collect(),
        answer: answer.to_string(),
        question: q,
    };
    let mut out = vec![
        kind(
            &["--sweep", "2"],
            "0",
            question(row, col, Ask::Utility, vi.clone(), Stage::Sweep(2)),
        ),
        kind(
            &["--fixed-point"],
            "0",
            question(row, col, Ask::Utility, vi.clone(), Stage::FixedPoint),
        ),
        kind(
            &["--sweep", "2", "--policy", "random"],
            "0",
            question(row, col, Ask::Utility, random.clone(), Stage::Sweep(2)),
        ),
        kind(
            &["--fixed-point", "--policy", "random"],
            "0",
            question(row, col, Ask::Utility, random.clone(), Stage::FixedPoint),
        ),
    ];
    if !terminal {
        out.extend([
            kind(
                &["--sweep", "2", "--action", "right"],
                "0",
                question(row, col, Ask::QValue(Action::Right), vi.clone(), Stage::Sweep(2)),
            ),
            kind(
                &["--sweep", "2"],
                "up",
                question(row, col, Ask::GreedyAction, vi.clone(), Stage::Sweep(2)),
            ),
            kind(
                &["--fixed-point"],
                "up",
                question(row, col, Ask::GreedyAction, vi, Stage::FixedPoint),
            ),
            kind(
                &["--sweep", "3", "--policy", "random", "--action", "left"],
                "0",
                question(row, col, Ask::QValue(Action::Left), random, Stage::Sweep(3)),
            ),
        ]);
    }
    out
}

/// The CSV row of a kind: student,cell,sweep,fixed_point,action,policy,answer.
fn kind_row(student: &str, cell: &str, k: &Kind) -> Vec<String> {
    let flag = |name: &str| {
        k.flags
            .iter()
            .position(|f| f == name)
            .map(|i| k.flags[i + 1].clone())
            .unwrap_or_default()
    };
    let fixed = if k.flags.iter().any(|f| f == "--fixed-point") {
        "yes"
    } else {
        ""
    };
    vec![
        student.to_string(),
        cell.to_string(),
        flag("--sweep"),
        fixed.to_string(),
        flag("--action"),
        flag("--policy"),
        k.answer.clone(),
    ]
}

fn csv_text(rows: &[Vec<String>]) -> String {
    // Flexible: a short row is one of the bad rows.
    let mut w = csv::WriterBuilder::new().flexible(true).from_writer(Vec::new());
    w.write_record(["student", "cell", "sweep", "fixed_point", "action", "policy", "answer"])
        .unwrap();
    for r in rows {
        w.write_record(r).unwrap();
    }
    String::from_utf8(w.into_inner().unwrap()).unwrap()
}

#[test]
fn a_label_a_sheet_prints_names_the_same_question_in_check_and_grade_for_every_kind_and_notation() {
    let id = "aima-4x3";
    let g = preset(id);
    for (style, name) in [
        (CoordStyle::AimaXy, "notes"),
        (CoordStyle::ZeroXy, "zero"),
        (CoordStyle::RowCol, "rowcol"),
    ] {
        let CliRun { code, out: md, err } = rl_lab(&[
            "--coords",
            name,
            "exercise",
            "sheet",
            "--preset",
            id,
            "--solutions",
            "--format",
            "markdown",
        ]);
        assert_eq!(code, 0, "{err}");
        let printed = sheet_answers(&md);
        let core = Sheet::new(
            g.clone(),
            SheetOptions {
                coords: style,
                ..SheetOptions::default()
            },
        )
        .unwrap()
        .answers();
        assert_eq!(printed.len(), core.len(), "{name}: {md}");
        let mut rows = Vec::new();
        let mut wanted: Vec<Value> = Vec::new();
        // Each cell's printed labels ("U₁(1,1)", "U₂(1,1)", "U*(1,1)", "π*(1,1)").
        let mut labels: Vec<((usize, usize), Vec<&str>)> = Vec::new();
        for ((label, value), answer) in printed.iter().zip(&core) {
            assert_eq!(label, &answer.quantity, "{name}");
            let (row, col) = (answer.row, answer.col);
            match labels.iter_mut().find(|(cell, _)| *cell == (row, col)) {
                Some((_, l)) => l.push(label),
                None => labels.push(((row, col), vec![label])),
            }
            // The sheet's own question, with its printed answer: right.
            let stage: &[&str] = if label.starts_with("U₁") {
                &["--sweep", "1"]
            } else if label.starts_with("U₂") {
                &["--sweep", "2"]
            } else {
                &["--fixed-point"]
            };
            let shown = value.split(" or ").next().unwrap();
            let mut args = vec!["--coords", name, "exercise", "check", "--preset", id, "--cell", label];
            args.extend(stage);
            args.extend(["--answer", shown, "--format", "json"]);
            let v = rl_lab_json(&args);
            assert_eq!(v["correct"], true, "{name} {label} = {value}: {v}");
            assert_eq!(
                (v["row"].as_u64(), v["col"].as_u64()),
                (Some(row as u64), Some(col as u64))
            );
            assert_eq!(v["cell"], style.format(&g, row, col));
            assert!(
                same_value(&v["expected"], &expected_json(&answer.expected)),
                "{label}: {v}"
            );
            let sheet_kind = Kind {
                flags: stage.iter().map(|s| s.to_string()).collect(),
                answer: shown.to_string(),
                question: question(row, col, Ask::Utility, Solver::ValueIteration, Stage::FixedPoint),
            };
            rows.push(kind_row("sheet", label, &sheet_kind));
            wanted.push(v["expected"].clone());
        }
        // Every kind about each cell, typed as one of the labels printed for it.
        for ((row, col), printed) in &labels {
            let terminal = g.cell(*row, *col).is_terminal();
            for (i, k) in kinds(*row, *col, terminal).into_iter().enumerate() {
                let label = printed[i % printed.len()];
                let want = expected_json(Exercise::new(g.clone(), k.question.clone()).unwrap().expected());
                let mut args = vec!["--coords", name, "exercise", "check", "--preset", id, "--cell", label];
                args.extend(k.flags.iter().map(String::as_str));
                args.extend(["--answer", &k.answer, "--format", "json"]);
                let v = rl_lab_json(&args);
                assert!(same_value(&v["expected"], &want), "{args:?}: {v} wanted {want}");
                assert_eq!(
                    (v["row"].as_u64(), v["col"].as_u64()),
                    (Some(*row as u64), Some(*col as u64))
                );
                rows.push(kind_row("s", label, &k));
                wanted.push(want);
            }
        }
        // The same labels in a CSV: grade gives the same expected values.
        let path = temp_file(&format!("kinds-{name}.csv"), &csv_text(&rows));
        let v = rl_lab_json(&[
            "--coords",
            name,
            "exercise",
            "grade",
            "--preset",
            id,
            "--answers",
            path.to_str().unwrap(),
            "--format",
            "json",
        ]);
        let graded = v["rows"].as_array().unwrap();
        assert_eq!(graded.len(), wanted.len());
        for (r, want) in graded.iter().zip(&wanted) {
            assert!(r["error"].is_null(), "{r}");
            assert!(same_value(&r["expected"], want), "{r} wanted {want}");
        }
        let _ = std::fs::remove_file(path);
    }
}

// ---------- grade on a class's CSV ----------

/// A generated row: its fields and what it is meant to show.
struct Generated {
    fields: Vec<String>,
    /// The question and answer the core grades (None: a bad row).
    graded: Option<(Question, Answer)>,
    /// The mistake the answer was made from.
    mistake: Option<(Diagnosis, Expected)>,
    /// What a bad row's error says.
    error: Option<&'static str>,
    /// The answer is the expected value as a sheet prints it.
    right: bool,
}

fn show(e: &Expected, decimals: usize, comma: bool) -> String {
    match e {
        Expected::Number(x) => {
            let s = format!("{x:.decimals$}");
            if comma {
                s.replace('.', ",")
            } else {
                s
            }
        }
        Expected::Actions(a) => a[0].name().to_string(),
    }
}

/// The fields of one question's row with `answer`.
fn fields_of(g: &Gridworld, q: &Question, answer: &str, n: usize) -> Vec<String> {
    let (sweep, fixed) = match q.stage {
        Stage::Sweep(k) => (k.to_string(), String::new()),
        Stage::FixedPoint => (String::new(), ["yes", "true", "1"][n % 3].to_string()),
    };
    let action = match q.ask {
        Ask::QValue(a) => a.name().to_string(),
        _ => String::new(),
    };
    let policy = match q.solver {
        Solver::Evaluation(_) => "random".to_string(),
        Solver::ValueIteration => ["", "optimal"][n % 2].to_string(),
    };
    vec![
        format!("student{n:03}"),
        CoordStyle::AimaXy.format(g, q.row, q.col),
        sweep,
        fixed,
        action,
        policy,
        answer.to_string(),
    ]
}

/// 200 rows: right answers (some with a decimal comma), each mistake the
/// diagnoser names (the answer made from the mistake's own value),
/// arithmetic slips, and bad rows.
fn generate(g: &Gridworld) -> Vec<Generated> {
    let vi = Solver::ValueIteration;
    let random = Solver::Evaluation(PolicySpec::Random);
    let mut questions = Vec::new();
    let cells: Vec<(usize, usize)> = (0..g.cells().len())
        .map(|i| g.position(i))
        .filter(|&(r, c)| g.cell(r, c).is_open())
        .collect();
    for &(r, c) in &cells {
        questions.extend([
            question(r, c, Ask::Utility, vi.clone(), Stage::Sweep(2)),
            question(r, c, Ask::QValue(Action::Up), vi.clone(), Stage::Sweep(2)),
            question(r, c, Ask::GreedyAction, vi.clone(), Stage::Sweep(2)),
            question(r, c, Ask::Utility, vi.clone(), Stage::FixedPoint),
            question(r, c, Ask::Utility, random.clone(), Stage::Sweep(3)),
            question(r, c, Ask::Utility, random.clone(), Stage::FixedPoint),
            question(r, c, Ask::Utility, vi.clone(), Stage::Sweep(3)),
        ]);
    }
    let mut good = Vec::new();
    for (i, q) in questions.iter().enumerate() {
        let e = Exercise::new(g.clone(), q.clone()).unwrap();
        let right = show(e.expected(), 4, i % 3 == 0);
        good.push(Generated {
            fields: fields_of(g, q, &right, good.len()),
            graded: Some((q.clone(), Answer::parse(&right).unwrap())),
            mistake: None,
            error: None,
            right: true,
        });
        for f in e.mistakes() {
            let answer = match &f.value {
                Expected::Number(x) => format!("{x:.6}"),
                Expected::Actions(a) => {
                    let wrong = a.iter().find(|a| !e.expected().actions().contains(a)).unwrap();
                    wrong.name().to_string()
                }
            };
            good.push(Generated {
                fields: fields_of(g, q, &answer, good.len()),
                graded: Some((q.clone(), Answer::parse(&answer).unwrap())),
                mistake: Some((f.diagnosis, f.value.clone())),
                error: None,
                right: false,
            });
        }
        if let Expected::Number(x) = e.expected() {
            if i % 4 == 1 {
                let slip = format!("{:.4}", x + 12.345);
                good.push(Generated {
                    fields: fields_of(g, q, &slip, good.len()),
                    graded: Some((q.clone(), Answer::parse(&slip).unwrap())),
                    mistake: None,
                    error: None,
                    right: false,
                });
            }
        }
    }
    let bad_rows: [(&[&str], &'static str); 12] = [
        (
            &["b1", "(9,9)", "2", "", "", "", "0.5"],
            "cell (9,9) is outside the 4 × 3 grid",
        ),
        (&["b2", "(2,2)", "2", "", "", "", "0.5"], "cell (2,2) is a wall"),
        (&["b3", "(1,1)", "2", "", "", "", "lots"], "`lots` is not an answer"),
        (&["b4", "(1,1)", "2", "", "", "", ""], "no answer"),
        (&["b5", "(1,1)", "-1", "", "", "", "0.5"], "sweep `-1` is not a sweep"),
        (
            &["b6", "(1,1)", "2", "yes", "", "", "0.5"],
            "both sweep 2 and fixed_point",
        ),
        (&["b7", "(1,1)", "", "", "", "", "0.5"], "no sweep and no fixed_point"),
        (
            &["b8", "(1,1)", "2", "", "north", "", "0.5"],
            "action `north` is not up, right, down or left",
        ),
        (&["b9", "(4,3)", "2", "", "up", "", "0.5"], "cell (4,3) is a terminal"),
        (&["b10", "(1,1)"], "(the row has 2 of the header's 7 fields)"),
        (
            &["b11", "(1,1)", "2", "", "", "greedy", "0.5"],
            "policy `greedy` is not optimal or random",
        ),
        (&["b12", "(1,1)", "0", "", "", "", "0.5"], "sweep 0 is U₀ = 0"),
    ];
    let mut rows: Vec<Generated> = Vec::new();
    let need = 200 - bad_rows.len();
    assert!(good.len() >= need, "only {} good rows", good.len());
    // Spread the kept rows over the questions, so every mistake is in.
    let step = good.len() as f64 / need as f64;
    let keep: Vec<usize> = (0..need).map(|i| (i as f64 * step) as usize).collect();
    let mut good: Vec<Option<Generated>> = good.into_iter().map(Some).collect();
    let mut bad = bad_rows.iter();
    for (n, i) in keep.into_iter().enumerate() {
        rows.push(good[i].take().unwrap());
        if n % 15 == 7 {
            if let Some((fields, error)) = bad.next() {
                rows.push(Generated {
                    fields: fields.iter().map(|s| s.to_string()).collect(),
                    graded: None,
                    mistake: None,
                    error: Some(error),
                    right: false,
                });
            }
        }
    }
    for (fields, error) in bad {
        rows.push(Generated {
            fields: fields.iter().map(|s| s.to_string()).collect(),
            graded: None,
            mistake: None,
            error: Some(error),
            right: false,
        });
    }
    rows
}

#[test]
fn grade_marks_a_generated_200_row_csv_as_the_core_and_check_do() {
    // γ = 0.9, so forgetting the discount is a mistake too.
    let id = "aima-4x3";
    let g = preset(id)
        .with_params(Params {
            discount: 0.9,
            ..*preset(id).params()
        })
        .unwrap();
    let rows = generate(&g);
    assert_eq!(rows.len(), 200);
    let made: BTreeSet<Diagnosis> = rows.iter().filter_map(|r| r.mistake.as_ref().map(|m| m.0)).collect();
    for d in Diagnosis::ALL {
        if !matches!(d, Diagnosis::Correct | Diagnosis::Unknown) {
            assert!(made.contains(&d), "no row makes the mistake {}", d.name());
        }
    }
    let text = csv_text(&rows.iter().map(|r| r.fields.clone()).collect::<Vec<_>>());
    let path = temp_file("class.csv", &text);
    let file = path.to_str().unwrap();
    let started = std::time::Instant::now();
    let v = rl_lab_json(&[
        "exercise",
        "grade",
        "--preset",
        id,
        "--gamma",
        "0.9",
        "--answers",
        file,
        "--format",
        "json",
    ]);
    println!(
        "exercise grade: 200 rows in {:.3} s (debug build)",
        started.elapsed().as_secs_f64()
    );
    let graded = v["rows"].as_array().unwrap();
    assert_eq!(graded.len(), 200);
    // Every row against the core.
    let mut tallies: HashMap<String, (usize, usize)> = HashMap::new();
    for (i, (row, out)) in rows.iter().zip(graded).enumerate() {
        let line = i as u64 + 2;
        assert_eq!(out["input_row"].as_u64(), Some(line), "{out}");
        assert_eq!(out["student"], row.fields[0].as_str());
        match (&row.graded, row.error) {
            (Some((q, answer)), None) => {
                let e = Exercise::new(g.clone(), q.clone()).unwrap();
                let verdict = e.check(answer).unwrap();
                assert!(out["error"].is_null(), "row {line}: {out}");
                assert_eq!(out["correct"], verdict.correct, "row {line}: {out}");
                assert!(
                    same_value(&out["expected"], &expected_json(&verdict.expected)),
                    "row {line}: {out}"
                );
                let names: Vec<&str> = verdict.diagnosis.iter().map(|d| d.name()).collect();
                assert_eq!(out["diagnosis"], serde_json::json!(names), "row {line}");
                assert_eq!(out["findings"].as_array().unwrap().len(), verdict.findings.len());
                for (f, j) in verdict.findings.iter().zip(out["findings"].as_array().unwrap()) {
                    assert_eq!(j["kind"], f.diagnosis.name());
                    if let Expected::Number(x) = f.value {
                        assert!((number(&j["value"]) - x).abs() < 1e-12, "row {line}: {j}");
                    }
                }
                if let Some((d, value)) = &row.mistake {
                    assert_eq!(out["correct"], false, "row {line}: {out}");
                    let finding = out["findings"]
                        .as_array()
                        .unwrap()
                        .iter()
                        .find(|j| j["kind"] == d.name())
                        .unwrap_or_else(|| panic!("row {line}: {} not diagnosed: {out}", d.name()));
                    if let Expected::Number(x) = value {
                        assert!((number(&finding["value"]) - x).abs() < 1e-12);
                    }
                } else if row.right {
                    assert_eq!(out["correct"], true, "row {line}: {out}");
                }
                let mut name = out["question"].as_str().unwrap().to_string();
                if name.starts_with('π') {
                    match out["sweep"].as_u64() {
                        Some(k) => name.push_str(&format!(" after sweep {k}")),
                        None => name.push_str(" at the fixed point"),
                    }
                }
                if out["policy"] == "random" {
                    name.push_str(" (random policy)");
                }
                let t = tallies.entry(name).or_default();
                t.0 += 1;
                t.1 += usize::from(verdict.correct);
            }
            (None, Some(error)) => {
                let got = out["error"].as_str().unwrap_or_else(|| panic!("row {line}: {out}"));
                assert!(got.starts_with(&format!("row {line}: ")), "{got}");
                assert!(got.contains(error), "row {line}: wanted `{error}` in {got}");
                assert!(out["correct"].is_null());
            }
            _ => unreachable!(),
        }
    }
    // The summary per question.
    let questions = v["questions"].as_array().unwrap();
    let answered: usize = questions.iter().map(|q| q["answers"].as_u64().unwrap() as usize).sum();
    assert_eq!(answered, 188);
    assert_eq!(questions.len(), tallies.len());
    for q in questions {
        let (answers, right) = tallies[q["question"].as_str().unwrap()];
        assert_eq!(
            (q["answers"].as_u64(), q["right"].as_u64()),
            (Some(answers as u64), Some(right as u64)),
            "{q}"
        );
    }
    // The CSV output says the same as the JSON, row by row.
    let CliRun { code, out, err } = rl_lab(&["exercise", "grade", "--preset", id, "--gamma", "0.9", "--answers", file]);
    assert_eq!(code, 0, "{err}");
    assert!(err.contains("graded 188 of 200 answers"), "{err}");
    assert!(err.contains("12 rows not graded"), "{err}");
    let mut reader = csv::Reader::from_reader(out.as_bytes());
    let header: Vec<String> = reader.headers().unwrap().iter().map(String::from).collect();
    let at = |name: &str| header.iter().position(|h| h == name).unwrap();
    let records: Vec<csv::StringRecord> = reader.records().map(Result::unwrap).collect();
    assert_eq!(records.len(), 200);
    for (rec, j) in records.iter().zip(graded) {
        assert_eq!(rec[at("input_row")], j["input_row"].to_string());
        assert_eq!(&rec[at("error")], j["error"].as_str().unwrap_or(""));
        if j["error"].is_null() {
            assert_eq!(rec[at("correct")], j["correct"].to_string());
            let expected: Value = match rec[at("expected")].parse::<f64>() {
                Ok(x) => serde_json::json!(x),
                Err(_) => serde_json::json!(&rec[at("expected")]),
            };
            // The CSV's numbers have 10 decimals.
            let close = |a: &Value, b: &Value| match (a.as_f64(), b.as_f64()) {
                (Some(x), Some(y)) => (x - y).abs() <= 0.5e-10,
                _ => a == b,
            };
            assert!(close(&expected, &j["expected"]), "{rec:?} {j}");
            let names: Vec<&str> = j["diagnosis"]
                .as_array()
                .unwrap()
                .iter()
                .map(|d| d.as_str().unwrap())
                .collect();
            assert_eq!(rec[at("diagnosis")], names.join(";"));
            let values: Vec<&str> = rec[at("diagnosis_value")]
                .split(';')
                .filter(|v| !v.is_empty())
                .collect();
            let findings = j["findings"].as_array().unwrap();
            assert_eq!(values.len(), findings.len(), "{rec:?} {j}");
            for (v, f) in values.iter().zip(findings) {
                let v: Value = v.parse::<f64>().map_or(serde_json::json!(v), |x| serde_json::json!(x));
                assert!(close(&v, &f["value"]), "{rec:?} {j}");
            }
            assert_eq!(rec[at("question")], *j["question"].as_str().unwrap());
        }
    }
    for (q, (answers, right)) in &tallies {
        let line = format!("{q}: {right} of {answers} right");
        assert!(err.lines().any(|l| l.trim().starts_with(&line)), "no `{line}` in {err}");
    }
    // A sample of rows through `exercise check`: the same record.
    for (row, j) in rows.iter().zip(graded).filter(|(r, _)| r.graded.is_some()).step_by(9) {
        let f = &row.fields;
        let mut args = vec!["exercise", "check", "--preset", id, "--gamma", "0.9", "--cell", &f[1]];
        if f[2].is_empty() {
            args.push("--fixed-point");
        } else {
            args.extend(["--sweep", &f[2]]);
        }
        if !f[4].is_empty() {
            args.extend(["--action", &f[4]]);
        }
        if !f[5].is_empty() {
            args.extend(["--policy", &f[5]]);
        }
        args.extend(["--answer", &f[6], "--format", "json"]);
        let c = rl_lab_json(&args);
        for key in [
            "correct",
            "diagnosis",
            "findings",
            "question",
            "cell",
            "row",
            "col",
            "answer",
        ] {
            assert_eq!(c[key], j[key], "{key} of {args:?}");
        }
        assert!(same_value(&c["expected"], &j["expected"]));
    }
    let _ = std::fs::remove_file(path);
}

#[test]
fn grade_reads_semicolon_separated_spreadsheets_with_decimal_commas_and_a_byte_order_mark() {
    // U₂(3,3) = 0.7520 on the AIMA 4x3 grid; U₂(1,1) = −0.08.
    let text = "\u{feff}Student;Cell;Sweep;Answer\nana;(3,3);2;0,7520\nbor;U₂(1,1);2;−0,08\ncene;(3,3);2;0,7540\n";
    let path = temp_file("semicolons.csv", text);
    let CliRun { code, out, err } = rl_lab(&[
        "exercise",
        "grade",
        "--preset",
        "aima-4x3",
        "--answers",
        path.to_str().unwrap(),
    ]);
    assert_eq!(code, 0, "{err}");
    let mut reader = csv::ReaderBuilder::new().delimiter(b';').from_reader(out.as_bytes());
    let correct: Vec<String> = reader.records().map(|r| r.unwrap()[12].to_string()).collect();
    assert_eq!(correct, ["true", "true", "false"], "{out}");
    assert!(err.contains("U₂(3,3): 1 of 2 right"), "{err}");
    let _ = std::fs::remove_file(path);
}

#[test]
fn grade_joins_a_cell_an_unquoted_comma_split_and_refuses_a_row_with_too_many_fields() {
    let text = "student,cell,sweep,answer\nana,(3,3),2,0.7520\nbor,U₂(3, 3),2,0.7520\ncene,3,3,2,0.7520\n";
    let path = temp_file("unquoted.csv", text);
    let v = rl_lab_json(&[
        "exercise",
        "grade",
        "--preset",
        "aima-4x3",
        "--answers",
        path.to_str().unwrap(),
        "--format",
        "json",
    ]);
    let rows = v["rows"].as_array().unwrap();
    assert_eq!(
        (rows[0]["correct"].as_bool(), rows[0]["input"]["cell"].as_str()),
        (Some(true), Some("(3,3)"))
    );
    assert_eq!(rows[1]["correct"], true, "{}", rows[1]);
    let error = rows[2]["error"].as_str().unwrap();
    assert!(
        error.starts_with("row 4: the row has 5 fields, the header 4: put a cell written with a comma in quotes"),
        "{error}"
    );
    let _ = std::fs::remove_file(path);
}

#[test]
fn grade_numbers_each_row_by_its_line_in_the_file_through_blank_lines_and_crlf_line_ends() {
    let text = "student,cell,sweep,answer\r\n\r\nana,(3,3),2,0.7520\r\n\r\n\r\nbor,(9,9),2,1\r\n";
    let path = temp_file("crlf.csv", text);
    let v = rl_lab_json(&[
        "exercise",
        "grade",
        "--preset",
        "aima-4x3",
        "--answers",
        path.to_str().unwrap(),
        "--format",
        "json",
    ]);
    let rows = v["rows"].as_array().unwrap();
    assert_eq!(rows.len(), 2, "{v}");
    assert_eq!(
        (rows[0]["input_row"].as_u64(), rows[0]["correct"].as_bool()),
        (Some(3), Some(true))
    );
    assert_eq!(rows[1]["input_row"].as_u64(), Some(6));
    assert!(
        rows[1]["error"]
            .as_str()
            .unwrap()
            .starts_with("row 6: cell (9,9) is outside"),
        "{}",
        rows[1]
    );
    let _ = std::fs::remove_file(path);
}

#[test]
fn grade_refuses_a_header_without_the_columns_it_needs_and_names_them() {
    let path = temp_file("no-answer.csv", "student,cell,sweep\nana,(1,1),2\n");
    fails_with(
        &[
            "exercise",
            "grade",
            "--preset",
            "aima-4x3",
            "--answers",
            path.to_str().unwrap(),
        ],
        "the header has no answer column (it has: student, cell, sweep)",
    );
    let _ = std::fs::remove_file(path);
    let path = temp_file("empty.csv", "");
    fails_with(
        &[
            "exercise",
            "grade",
            "--preset",
            "aima-4x3",
            "--answers",
            path.to_str().unwrap(),
        ],
        "is empty: it needs a header row",
    );
    let _ = std::fs::remove_file(path);
}

// ---------- decimals, commas, negatives, duplicates, help ----------

#[test]
fn check_grades_at_the_four_decimals_the_sheet_prints_unless_told_otherwise() {
    // The sheet prints U₂(3,3) = 0.7520 (4 decimals).
    let CliRun { code, out, err } = rl_lab(&[
        "exercise",
        "sheet",
        "--preset",
        "aima-4x3",
        "--cells",
        "(3,3)",
        "--solutions",
        "--format",
        "markdown",
    ]);
    assert_eq!(code, 0, "{err}");
    assert!(out.contains("Answer: **U₂(3,3) = 0.7520**"), "{out}");
    let check = |answer: &str, extra: &[&str]| {
        let mut args = vec![
            "exercise",
            "check",
            "--preset",
            "aima-4x3",
            "--cell",
            "U₂(3,3)",
            "--sweep",
            "2",
            "--answer",
            answer,
            "--format",
            "json",
        ];
        args.extend(extra);
        rl_lab_json(&args)
    };
    assert_eq!(check("0.7520", &[])["correct"], true);
    let v = check("0.7540", &[]);
    assert_eq!((v["correct"].as_bool(), v["decimals"].as_u64()), (Some(false), Some(4)));
    assert_eq!(number(&v["tolerance"]), 0.00005);
    assert_eq!(check("0.7540", &["--decimals", "2"])["correct"], true);
    assert_eq!(check("0.7540", &["--tolerance", "0.01"])["correct"], true);
}

#[test]
fn a_decimal_comma_answer_is_read_as_a_decimal_point() {
    let v = rl_lab_json(&[
        "exercise", "check", "--preset", "aima-4x3", "--cell", "(3,3)", "--sweep", "2", "--answer", "0,7520",
        "--format", "json",
    ]);
    assert_eq!((v["correct"].as_bool(), number(&v["answer"])), (Some(true), 0.752));
    // A negative answer, with the typographic minus too, is an answer, not a flag.
    for minus in ["-0,08", "−0.08", "-0.0800"] {
        let v = rl_lab_json(&[
            "exercise", "check", "--preset", "aima-4x3", "--cell", "(1,1)", "--sweep", "2", "--answer", minus,
            "--format", "json",
        ]);
        assert_eq!(v["correct"], true, "{minus}: {v}");
    }
}

#[test]
fn negative_numbers_are_range_errors_not_usage_errors() {
    let base = ["exercise", "check", "--preset", "aima-4x3"];
    let with = |extra: &[&'static str]| -> Vec<&'static str> { base.iter().chain(extra).copied().collect() };
    fails_with(
        &with(&["--cell", "-1,0", "--sweep", "2", "--answer", "0.5"]),
        "--cell: cell -1,0 is outside the 4 × 3 grid (columns 1–4, rows 1–3 from the bottom)",
    );
    fails_with(
        &with(&["--cell", "(1,1)", "--sweep", "-1", "--answer", "0.5"]),
        "--sweep -1: a sweep is a whole number from 1 to 1000",
    );
    fails_with(
        &with(&["--cell", "(1,1)", "--sweep", "2", "--answer", "0.5", "--decimals", "-1"]),
        "--decimals -1: give a whole number of decimals from 0 to 10",
    );
    fails_with(
        &with(&[
            "--cell",
            "(1,1)",
            "--sweep",
            "2",
            "--answer",
            "0.5",
            "--tolerance",
            "-0.1",
        ]),
        "tolerance -0.1 must be a finite number ≥ 0",
    );
    fails_with(
        &[
            "exercise", "sheet", "--preset", "aima-4x3", "--cells", "-1,0", "--format", "markdown",
        ],
        "--cells: cell -1,0 is outside the 4 × 3 grid",
    );
    fails_with(
        &[
            "exercise", "sheet", "--preset", "aima-4x3", "--sweeps", "-2", "--format", "markdown",
        ],
        "--sweeps -2: give a whole number of sweeps ≥ 0",
    );
}

#[test]
fn a_sheet_refuses_a_cell_named_twice() {
    fails_with(
        &[
            "exercise",
            "sheet",
            "--preset",
            "aima-4x3",
            "--cells",
            "(1,1);U₂(3,3);1,1",
            "--format",
            "markdown",
        ],
        "--cells: (1,1) and 1,1 name the same cell, (1,1): name each cell once",
    );
    fails_with(
        &[
            "exercise",
            "sheet",
            "--preset",
            "aima-4x3",
            "--cells",
            "(3,3);(3,3)",
            "--format",
            "markdown",
        ],
        "--cells: (3,3) is named twice, (3,3): name each cell once",
    );
    // The core refuses too, for any caller.
    let e = Sheet::new(
        preset("aima-4x3"),
        SheetOptions {
            cells: Some(vec![(2, 0), (2, 0)]),
            ..SheetOptions::default()
        },
    )
    .unwrap_err();
    assert_eq!(
        e.message_with(&|r, c| CoordStyle::AimaXy.format(&preset("aima-4x3"), r, c)),
        "cell (1,1) is asked twice: name each cell once"
    );
}

#[test]
fn explanations_sheets_and_errors_write_cells_in_the_chosen_notation() {
    // Notes (3,3) is row 0, column 2: rowcol (1,3), zero (2,2); the +1 exit is
    // notes (4,3), rowcol (1,4), zero (3,2).
    for (name, cell, exit, wall) in [
        ("notes", "(3,3)", "(4,3)", "(2,2)"),
        ("rowcol", "(1,3)", "(1,4)", "(2,2)"),
        ("zero", "(2,2)", "(3,2)", "(1,1)"),
    ] {
        let CliRun { code, out, err } = rl_lab(&[
            "--coords", name, "exercise", "check", "--preset", "aima-4x3", "--cell", cell, "--sweep", "2", "--answer",
            "0.7520",
        ]);
        assert_eq!(code, 0, "{err}");
        assert!(out.contains(&format!("What is U₂{cell}")), "{name}: {out}");
        assert!(out.contains(&format!("U₁{exit}")), "{name}: {out}");
        let CliRun { code, out, err: _ } = rl_lab(&[
            "--coords", name, "exercise", "sheet", "--preset", "aima-4x3", "--cells", cell, "--format", "markdown",
        ]);
        assert_eq!(code, 0);
        assert!(out.contains(&format!("U₁{cell} = ______")), "{name}: {out}");
        assert!(out.contains(&format!("1 at {exit}")), "{name}: {out}");
        fails_with(
            &[
                "--coords", name, "exercise", "check", "--preset", "aima-4x3", "--cell", wall, "--sweep", "2",
                "--answer", "0",
            ],
            &format!("cell {wall} is a wall"),
        );
    }
    // The table headings count as the labels do.
    let CliRun { code: _, out, err: _ } = rl_lab(&[
        "--coords", "zero", "exercise", "sheet", "--preset", "aima-4x3", "--format", "markdown",
    ]);
    assert!(
        out.contains("| | 0 | 1 | 2 | 3 |\n|---|---|---|---|---|\n| **2** |"),
        "{out}"
    );
}

#[test]
fn help_states_the_cell_notation_the_question_kinds_the_columns_and_the_grading_default() {
    for sub in ["check", "grade"] {
        let CliRun { code, out, err } = rl_lab(&["exercise", sub, "--help"]);
        assert_eq!(code, 0, "{err}");
        for needle in [
            "(column,row), 1-based from the bottom left",
            "U₂(3,3)",
            "Q_K(s, a)",
            "--fixed-point",
            "--policy random",
            "4 decimals",
            "decimal comma",
        ] {
            assert!(out.contains(needle), "exercise {sub} --help lacks `{needle}`:\n{out}");
        }
    }
    let CliRun { code: _, out, err: _ } = rl_lab(&["exercise", "grade", "--help"]);
    for column in [
        "student",
        "cell",
        "sweep",
        "fixed_point",
        "answer",
        "action",
        "policy",
        "diagnosis_value",
    ] {
        assert!(out.contains(column), "grade --help lacks {column}");
    }
}
