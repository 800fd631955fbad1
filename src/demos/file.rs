//! The demonstration file format (JSON):
//!
//! ```text
//! {"demonstrations": [
//!   [{"row": 2, "col": 0, "action": "up"}, {"row": 1, "col": 0, "action": "up"}, {"row": 0, "col": 0}],
//!   [{"row": 2, "col": 1, "action": "left"}, …],
//!   …
//! ]}
//! ```
//!
//! One array per trajectory, one object per step: `row` and `col` are the
//! cell (0-based, row 0 at the top, as in `rl-lab solve --format json`),
//! `action` one of `up`, `right`, `down`, `left`. The last object may leave
//! `action` out (or give `null`): it is the cell the trajectory ended in — a
//! terminal, or where the step cap stopped it. Without it the trajectory is
//! taken as cut off after its last step.
//!
//! Errors are located: "trajectory 2, step 5: …" (both counted from 1), or
//! the line and column of a JSON syntax error. [`parse`] checks the shape,
//! [`Demonstrations::validate`] the cells against a layout; [`load`] does
//! both.

use super::{Demonstrations, Step, Trajectory, MAX_TOTAL_STEPS, MAX_TRAJECTORIES, MAX_TRAJECTORY_STEPS};
use crate::gridworld::{Action, Gridworld};
use serde_json::Value;
use std::fmt::Write;
use thiserror::Error;

/// Largest file accepted, in bytes.
pub const MAX_FILE_BYTES: usize = 64 * 1024 * 1024;

/// Why a demonstration file or set cannot be used. Trajectories and steps
/// are counted from 1.
#[derive(Debug, Error, Clone, PartialEq)]
pub enum DemoError {
    #[error("not JSON: {message} (line {line}, column {column})")]
    NotJson {
        line: usize,
        column: usize,
        message: String,
    },
    #[error("the file is {bytes} bytes; at most {max} are read", max = MAX_FILE_BYTES)]
    TooLarge { bytes: usize },
    #[error("the file must be a JSON object {{\"demonstrations\": [[…], …]}}: {0}")]
    Shape(String),
    #[error("trajectory {trajectory}: expected an array of steps, found {found}")]
    NotAnArray { trajectory: usize, found: &'static str },
    #[error("trajectory {trajectory} has no step: a demonstration needs at least one (cell, action) step")]
    EmptyTrajectory { trajectory: usize },
    #[error("trajectory {trajectory} has {steps} steps; at most {max} are allowed", max = MAX_TRAJECTORY_STEPS)]
    LongTrajectory { trajectory: usize, steps: usize },
    #[error("{count} trajectories; at most {max} are allowed", max = MAX_TRAJECTORIES)]
    TooManyTrajectories { count: usize },
    #[error("{count} steps in all; at most {max} are allowed", max = MAX_TOTAL_STEPS)]
    TooManySteps { count: usize },
    #[error("trajectory {trajectory}, step {step}: {problem}")]
    Step {
        trajectory: usize,
        step: usize,
        problem: StepProblem,
    },
    #[error("no demonstrations: at least one trajectory is needed")]
    Empty,
    #[error("{0}")]
    Setting(String),
}

/// What is wrong with one step.
#[derive(Debug, Error, Clone, PartialEq)]
pub enum StepProblem {
    #[error("expected an object {{\"row\": r, \"col\": c, \"action\": \"up\"}}, found {0}")]
    NotAnObject(&'static str),
    #[error("`{0}` is missing")]
    Missing(&'static str),
    #[error("`{field}` is {value}: expected a whole number ≥ 0")]
    BadIndex { field: &'static str, value: String },
    #[error("unknown action {0}: expected \"up\", \"right\", \"down\" or \"left\"")]
    UnknownAction(String),
    #[error("unknown key `{0}`: a step has `row`, `col` and `action`")]
    UnknownKey(String),
    #[error("a step without an action ends the trajectory, so it must be the last")]
    EndNotLast,
    #[error("row {row}, col {col} is outside the {rows} × {cols} grid (rows 0–{}, cols 0–{}, row 0 at the top)", .rows - 1, .cols - 1)]
    OutsideGrid {
        row: usize,
        col: usize,
        rows: usize,
        cols: usize,
    },
    #[error("row {row}, col {col} is a wall")]
    Wall { row: usize, col: usize },
    #[error("row {row}, col {col} is a terminal: it ends the trajectory and takes no action (leave `action` out)")]
    TerminalAction { row: usize, col: usize },
    #[error("moving {action} from row {}, col {} cannot reach row {}, col {} (P = 0 on this layout)", .from.0, .from.1, .to.0, .to.1)]
    Unreachable {
        from: (usize, usize),
        action: Action,
        to: (usize, usize),
    },
}

fn kind(v: &Value) -> &'static str {
    match v {
        Value::Null => "null",
        Value::Bool(_) => "a true/false value",
        Value::Number(_) => "a number",
        Value::String(_) => "a string",
        Value::Array(_) => "an array",
        Value::Object(_) => "an object",
    }
}

/// Reads the file's structure (not yet checked against a layout).
pub fn parse(text: &str) -> Result<Demonstrations, DemoError> {
    if text.len() > MAX_FILE_BYTES {
        return Err(DemoError::TooLarge { bytes: text.len() });
    }
    let value: Value = serde_json::from_str(text).map_err(|e| DemoError::NotJson {
        line: e.line(),
        column: e.column(),
        message: {
            let full = e.to_string();
            // serde_json appends " at line L column C"; the error says it once.
            match full.rfind(" at line ") {
                Some(i) => full[..i].to_string(),
                None => full,
            }
        },
    })?;
    let Value::Object(top) = value else {
        return Err(DemoError::Shape(format!("found {}", kind(&value))));
    };
    if let Some(key) = top.keys().find(|k| *k != "demonstrations") {
        return Err(DemoError::Shape(format!("unknown key `{key}`")));
    }
    let Some(list) = top.get("demonstrations") else {
        return Err(DemoError::Shape("`demonstrations` is missing".into()));
    };
    let Value::Array(list) = list else {
        return Err(DemoError::Shape(format!(
            "`demonstrations` is {}, not an array",
            kind(list)
        )));
    };
    if list.len() > MAX_TRAJECTORIES {
        return Err(DemoError::TooManyTrajectories { count: list.len() });
    }
    let mut total = 0usize;
    let mut trajectories = Vec::with_capacity(list.len());
    for (t, entry) in list.iter().enumerate() {
        let Value::Array(steps) = entry else {
            return Err(DemoError::NotAnArray {
                trajectory: t + 1,
                found: kind(entry),
            });
        };
        if steps.is_empty() {
            return Err(DemoError::EmptyTrajectory { trajectory: t + 1 });
        }
        if steps.len() > MAX_TRAJECTORY_STEPS + 1 {
            return Err(DemoError::LongTrajectory {
                trajectory: t + 1,
                steps: steps.len(),
            });
        }
        total += steps.len();
        if total > MAX_TOTAL_STEPS + list.len() {
            return Err(DemoError::TooManySteps { count: total });
        }
        let mut trajectory = Trajectory::default();
        for (k, step) in steps.iter().enumerate() {
            let at = |problem| DemoError::Step {
                trajectory: t + 1,
                step: k + 1,
                problem,
            };
            let (cell, action) = parse_step(step).map_err(at)?;
            match action {
                Some(action) => trajectory.steps.push(Step {
                    row: cell.0,
                    col: cell.1,
                    action,
                }),
                None if k + 1 == steps.len() => trajectory.end = Some(cell),
                None => return Err(at(StepProblem::EndNotLast)),
            }
        }
        if trajectory.steps.is_empty() {
            return Err(DemoError::EmptyTrajectory { trajectory: t + 1 });
        }
        trajectories.push(trajectory);
    }
    Ok(Demonstrations { trajectories })
}

fn parse_step(v: &Value) -> Result<((usize, usize), Option<Action>), StepProblem> {
    let Value::Object(map) = v else {
        return Err(StepProblem::NotAnObject(kind(v)));
    };
    if let Some(key) = map.keys().find(|k| !matches!(k.as_str(), "row" | "col" | "action")) {
        return Err(StepProblem::UnknownKey(key.clone()));
    }
    let index = |field: &'static str| -> Result<usize, StepProblem> {
        let v = map.get(field).ok_or(StepProblem::Missing(field))?;
        // A whole number written with a point (`2.0`, as some writers do) is that number.
        let whole_float = || {
            v.as_f64()
                .filter(|x| x.fract() == 0.0 && (0.0..9_007_199_254_740_992.0).contains(x))
                .map(|x| x as u64)
        };
        v.as_u64()
            .or_else(whole_float)
            .and_then(|x| usize::try_from(x).ok())
            .ok_or_else(|| StepProblem::BadIndex {
                field,
                value: v.to_string(),
            })
    };
    let cell = (index("row")?, index("col")?);
    let action = match map.get("action") {
        None | Some(Value::Null) => None,
        Some(Value::String(s)) => Some(Action::parse(s).ok_or_else(|| StepProblem::UnknownAction(format!("\"{s}\"")))?),
        Some(other) => return Err(StepProblem::UnknownAction(other.to_string())),
    };
    Ok((cell, action))
}

/// Reads a file and checks it against `grid`.
pub fn load(text: &str, grid: &Gridworld) -> Result<Demonstrations, DemoError> {
    let d = parse(text)?;
    d.validate(grid)?;
    Ok(d)
}

/// Writes the file format, one trajectory per line.
pub fn to_json(demos: &Demonstrations) -> String {
    let mut out = String::from("{\"demonstrations\": [");
    for (t, trajectory) in demos.trajectories.iter().enumerate() {
        out.push_str(if t == 0 { "\n  [" } else { ",\n  [" });
        let mut first = true;
        for step in &trajectory.steps {
            if !first {
                out.push_str(", ");
            }
            first = false;
            let _ = write!(
                out,
                "{{\"row\": {}, \"col\": {}, \"action\": \"{}\"}}",
                step.row, step.col, step.action
            );
        }
        if let Some((row, col)) = trajectory.end {
            if !first {
                out.push_str(", ");
            }
            let _ = write!(out, "{{\"row\": {row}, \"col\": {col}}}");
        }
        out.push(']');
    }
    if !demos.trajectories.is_empty() {
        out.push('\n');
    }
    out.push_str("]}\n");
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn round_trips() {
        let d = Demonstrations::new(vec![
            Trajectory {
                steps: vec![
                    Step {
                        row: 2,
                        col: 0,
                        action: Action::Up,
                    },
                    Step {
                        row: 1,
                        col: 0,
                        action: Action::Right,
                    },
                ],
                end: Some((1, 0)),
            },
            Trajectory {
                steps: vec![Step {
                    row: 0,
                    col: 2,
                    action: Action::Left,
                }],
                end: None,
            },
        ]);
        assert_eq!(parse(&to_json(&d)).unwrap(), d);
        assert_eq!(
            parse(&to_json(&Demonstrations::default())).unwrap(),
            Demonstrations::default()
        );
    }

    #[test]
    fn a_whole_number_written_with_a_point_is_that_cell_and_a_fraction_is_refused() {
        let d = parse(r#"{"demonstrations": [[{"row": 2.0, "col": 0e0, "action": "up"}, {"row": 1, "col": -0.0}]]}"#)
            .unwrap();
        assert_eq!(d.trajectories[0].steps[0].cell(), (2, 0));
        assert_eq!(d.trajectories[0].end, Some((1, 0)));
        for bad in ["1.5", "-1", "1e300", "\"2\""] {
            let text = format!(r#"{{"demonstrations": [[{{"row": {bad}, "col": 0, "action": "up"}}]]}}"#);
            let e = parse(&text).unwrap_err();
            assert!(
                matches!(
                    e,
                    DemoError::Step {
                        problem: StepProblem::BadIndex { field: "row", .. },
                        ..
                    }
                ),
                "{bad}: {e:?}"
            );
        }
    }

    #[test]
    fn shape_errors_are_located() {
        let e = |text: &str| parse(text).unwrap_err().to_string();
        assert!(
            e("{\"demonstrations\": [").starts_with("not JSON:"),
            "{}",
            e("{\"demonstrations\": [")
        );
        assert!(e("{\"demonstrations\": [\n[}").contains("line 2"));
        assert!(e("[]").contains("found an array"));
        assert!(e("{\"demos\": []}").contains("unknown key `demos`"));
        assert_eq!(
            e("{\"demonstrations\": [[{\"row\": 0, \"col\": 0, \"action\": \"up\"}], 3]}"),
            "trajectory 2: expected an array of steps, found a number"
        );
        assert_eq!(
            e("{\"demonstrations\": [[{\"row\": 0, \"col\": 0, \"action\": \"north\"}]]}"),
            "trajectory 1, step 1: unknown action \"north\": expected \"up\", \"right\", \"down\" or \"left\""
        );
        assert_eq!(
            e("{\"demonstrations\": [[{\"row\": 0, \"col\": 0, \"action\": \"up\"}, {\"row\": -1, \"col\": 0}]]}"),
            "trajectory 1, step 2: `row` is -1: expected a whole number ≥ 0"
        );
        assert_eq!(
            e("{\"demonstrations\": [[{\"row\": 0, \"col\": 0}, {\"row\": 0, \"col\": 1, \"action\": \"up\"}]]}"),
            "trajectory 1, step 1: a step without an action ends the trajectory, so it must be the last"
        );
        assert_eq!(
            e("{\"demonstrations\": [[{\"row\": 0, \"action\": \"up\"}]]}"),
            "trajectory 1, step 1: `col` is missing"
        );
        assert_eq!(
            e("{\"demonstrations\": [[]]}"),
            "trajectory 1 has no step: a demonstration needs at least one (cell, action) step"
        );
    }
}
