//! The learned Q of a gridworld as a file: export a tabular learner's Q
//! (or a DQN's Q per cell, [`crate::deep::GridTask::q_table`]) and read it
//! back, validated.
//!
//! ```text
//! {"format": "rl-lab-q-table", "version": 1,
//!  "rows": 3, "cols": 4,
//!  "actions": ["up", "right", "down", "left"],
//!  "q": [[[Q(s,up), Q(s,right), Q(s,down), Q(s,left)] or null, … one per column], … one per row, top first]}
//! ```
//!
//! Cells are `(row, col)`, row 0 at the top; `null` marks a wall or a
//! terminal (no action is taken there). Reading checks the format tag, the
//! version, the action order, the shape (`rows` lists of `cols` entries) and
//! that every value is a finite number; [`QTable::check_layout`] checks that
//! the `null`s are exactly the layout's walls and terminals.

use super::Agent;
use crate::gridworld::Gridworld;
use crate::i18n::Text;
use serde::{Deserialize, Serialize};
use thiserror::Error;

/// The `format` tag.
pub const Q_TABLE_FORMAT: &str = "rl-lab-q-table";
/// The version written and read.
pub const Q_TABLE_VERSION: u32 = 1;
/// The action order of every row of Q values.
pub const Q_TABLE_ACTIONS: [&str; 4] = ["up", "right", "down", "left"];

/// Why a Q table could not be read or used.
#[derive(Debug, Error, Clone, PartialEq)]
pub enum QTableError {
    #[error("cannot read the Q table: {0}")]
    Json(String),
    #[error("this is not an RL Lab Q table (format `{0}`, expected `{Q_TABLE_FORMAT}`)")]
    Format(String),
    #[error("Q table version {0} is not supported (this RL Lab reads version {Q_TABLE_VERSION})")]
    Version(u64),
    /// No `version` (`None`), or one that is not a whole number ≥ 0 (its JSON text).
    #[error("the Q table's version is {}: an RL Lab Q table has \"version\": {Q_TABLE_VERSION}", .0.as_deref().unwrap_or("missing"))]
    BadVersion(Option<String>),
    #[error("the actions must be listed as up, right, down, left; got {0:?}")]
    Actions(Vec<String>),
    #[error("the table says {rows} × {cols} but {problem}")]
    Shape {
        rows: usize,
        cols: usize,
        problem: ShapeProblem,
    },
    #[error("Q at row {}, column {}, action {action} is not a finite number", .row + 1, .col + 1)]
    Value {
        row: usize,
        col: usize,
        action: &'static str,
    },
    #[error("the table is {rows} × {cols} but the layout is {layout_rows} × {layout_cols}")]
    LayoutSize {
        rows: usize,
        cols: usize,
        layout_rows: usize,
        layout_cols: usize,
    },
    #[error("row {}, column {}: {problem}", .row + 1, .col + 1)]
    Cell {
        row: usize,
        col: usize,
        problem: CellProblem,
    },
}

/// How `q` disagrees with `rows` × `cols`.
#[derive(Debug, Error, Clone, Copy, PartialEq, Eq)]
pub enum ShapeProblem {
    #[error("`q` has {0} rows")]
    Rows(usize),
    /// Row `row` (0-based) has `entries` entries.
    #[error("row {} of `q` has {entries} entries", .row + 1)]
    Entries { row: usize, entries: usize },
}

/// How a cell of the table disagrees with the layout.
#[derive(Debug, Error, Clone, Copy, PartialEq, Eq)]
pub enum CellProblem {
    #[error("an open cell has no Q values")]
    MissingValues,
    #[error("a wall or terminal has Q values (it must be null)")]
    ValuesWhereNoAction,
}

impl QTableError {
    /// Why `file` was refused, as a catalogue text (the Learn and Deep RL
    /// views' notices); rows and columns 1-based as in the messages above.
    pub fn text(&self, file: &str) -> Text {
        let f = || Text::verbatim(file.to_string());
        match self {
            QTableError::Json(detail) => Text::new("q-table-not-json")
                .arg("file", f())
                .arg("detail", detail.clone()),
            QTableError::Format(found) => Text::new("q-table-not-q-table")
                .arg("file", f())
                .arg("found", Text::verbatim(found.clone())),
            QTableError::Version(v) => Text::new("q-table-version").arg("file", f()).arg("version", *v),
            QTableError::BadVersion(None) => Text::new("q-table-no-version").arg("file", f()),
            QTableError::BadVersion(Some(found)) => Text::new("q-table-bad-version")
                .arg("file", f())
                .arg("found", Text::verbatim(crate::number::excerpt(found, 24))),
            QTableError::Actions(found) => Text::new("q-table-actions")
                .arg("file", f())
                .arg("found", Text::verbatim(found.join(", "))),
            QTableError::Shape { rows, cols, problem } => match *problem {
                ShapeProblem::Rows(got) => Text::new("q-table-shape-rows")
                    .arg("file", f())
                    .arg("rows", *rows)
                    .arg("cols", *cols)
                    .arg("got", got),
                ShapeProblem::Entries { row, entries } => Text::new("q-table-shape-entries")
                    .arg("file", f())
                    .arg("rows", *rows)
                    .arg("cols", *cols)
                    .arg("row", row + 1)
                    .arg("got", entries),
            },
            QTableError::Value { row, col, action } => Text::new("q-table-value")
                .arg("file", f())
                .arg("row", row + 1)
                .arg("col", col + 1)
                .arg("action", *action),
            QTableError::LayoutSize {
                rows,
                cols,
                layout_rows,
                layout_cols,
            } => Text::new("q-table-size")
                .arg("file", f())
                .arg("rows", *rows)
                .arg("cols", *cols)
                .arg("layout_rows", *layout_rows)
                .arg("layout_cols", *layout_cols),
            QTableError::Cell { row, col, problem } => Text::new(match problem {
                CellProblem::MissingValues => "q-table-cell-missing",
                CellProblem::ValuesWhereNoAction => "q-table-cell-blocked",
            })
            .arg("file", f())
            .arg("row", row + 1)
            .arg("col", col + 1),
        }
    }
}

/// Q(s, ·) per cell of a grid.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct QTable {
    pub format: String,
    pub version: u32,
    pub rows: usize,
    pub cols: usize,
    pub actions: Vec<String>,
    /// `q[row][col]`: [up, right, down, left], or `None` for walls and terminals.
    pub q: Vec<Vec<Option<[f64; 4]>>>,
}

impl QTable {
    /// A table from Q per cell in row-major order (`cells.len()` = rows × cols).
    pub fn from_cells(rows: usize, cols: usize, cells: &[Option<[f64; 4]>]) -> QTable {
        QTable {
            format: Q_TABLE_FORMAT.into(),
            version: Q_TABLE_VERSION,
            rows,
            cols,
            actions: Q_TABLE_ACTIONS.iter().map(|a| a.to_string()).collect(),
            q: (0..rows)
                .map(|r| (0..cols).map(|c| cells.get(r * cols + c).copied().flatten()).collect())
                .collect(),
        }
    }

    /// A tabular learner's Q (its [`Agent::q_values`]).
    pub fn from_agent(agent: &Agent) -> QTable {
        let env = agent.env();
        QTable::from_cells(env.rows(), env.cols(), &agent.q_values())
    }

    /// Q per cell, row-major (the inverse of [`QTable::from_cells`]).
    pub fn cells(&self) -> Vec<Option<[f64; 4]>> {
        self.q.iter().flatten().copied().collect()
    }

    pub fn to_json(&self) -> String {
        // Plain numbers, strings and nulls: serialising cannot fail, and the
        // values are finite (checked on reading; learners keep them finite).
        serde_json::to_string(self).unwrap_or_default()
    }

    /// Reads and checks a table.
    pub fn from_json(text: &str) -> Result<QTable, QTableError> {
        let value: serde_json::Value = serde_json::from_str(text).map_err(|e| QTableError::Json(e.to_string()))?;
        let format = value.get("format").and_then(|f| f.as_str()).unwrap_or("");
        if format != Q_TABLE_FORMAT {
            return Err(QTableError::Format(format.into()));
        }
        let version = match value.get("version") {
            None => return Err(QTableError::BadVersion(None)),
            Some(v) => v.as_u64().ok_or_else(|| QTableError::BadVersion(Some(v.to_string())))?,
        };
        if version != Q_TABLE_VERSION as u64 {
            return Err(QTableError::Version(version));
        }
        let table: QTable = serde_json::from_value(value).map_err(|e| QTableError::Json(e.to_string()))?;
        if table.actions != Q_TABLE_ACTIONS {
            return Err(QTableError::Actions(table.actions));
        }
        let shape = |problem: ShapeProblem| QTableError::Shape {
            rows: table.rows,
            cols: table.cols,
            problem,
        };
        if table.q.len() != table.rows {
            return Err(shape(ShapeProblem::Rows(table.q.len())));
        }
        for (r, row) in table.q.iter().enumerate() {
            if row.len() != table.cols {
                return Err(shape(ShapeProblem::Entries {
                    row: r,
                    entries: row.len(),
                }));
            }
            for (c, cell) in row.iter().enumerate() {
                if let Some(q) = cell {
                    if let Some(a) = q.iter().position(|v| !v.is_finite()) {
                        return Err(QTableError::Value {
                            row: r,
                            col: c,
                            action: Q_TABLE_ACTIONS[a],
                        });
                    }
                }
            }
        }
        Ok(table)
    }

    /// Checks that the table fits `grid`: the same size, Q for every open
    /// cell and `null` for every wall and terminal.
    pub fn check_layout(&self, grid: &Gridworld) -> Result<(), QTableError> {
        if (self.rows, self.cols) != (grid.rows(), grid.cols()) {
            return Err(QTableError::LayoutSize {
                rows: self.rows,
                cols: self.cols,
                layout_rows: grid.rows(),
                layout_cols: grid.cols(),
            });
        }
        for r in 0..self.rows {
            for c in 0..self.cols {
                match (grid.cell(r, c).is_open(), self.q[r][c].is_some()) {
                    (true, false) => {
                        return Err(QTableError::Cell {
                            row: r,
                            col: c,
                            problem: CellProblem::MissingValues,
                        })
                    }
                    (false, true) => {
                        return Err(QTableError::Cell {
                            row: r,
                            col: c,
                            problem: CellProblem::ValuesWhereNoAction,
                        })
                    }
                    _ => {}
                }
            }
        }
        Ok(())
    }
}

/// The name a download of learner `learner`'s Q on the layout `layout`
/// gets: `rl-lab-q-learning-aima-4x3-q-table.json`.
pub fn q_table_file_name(learner: &str, layout: &str) -> String {
    format!(
        "rl-lab-{learner}-{}-q-table.json",
        crate::report::file_stem(layout, "gridworld")
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::gridworld::presets;
    use crate::learn::{Config, Method};

    #[test]
    fn a_version_that_is_missing_or_not_a_whole_number_is_named_as_the_file_gives_it() {
        let head = r#"{"format":"rl-lab-q-table""#;
        assert_eq!(
            QTable::from_json(&format!("{head}}}")),
            Err(QTableError::BadVersion(None))
        );
        for (given, shown) in [("1.5", "1.5"), ("\"1\"", "\"1\""), ("-1", "-1"), ("null", "null")] {
            let e = QTable::from_json(&format!("{head},\"version\":{given}}}")).unwrap_err();
            assert_eq!(e, QTableError::BadVersion(Some(shown.to_string())));
            for lang in crate::i18n::Lang::ALL {
                let text = e.text("q.json").render(lang);
                assert!(text.starts_with("q.json") && text.contains(shown), "{lang:?}: {text}");
            }
        }
        assert_eq!(
            QTable::from_json(&format!("{head},\"version\":2}}")),
            Err(QTableError::Version(2))
        );
    }

    #[test]
    fn round_trip_of_a_learned_table_and_bad_files() {
        let g = presets::find("aima-4x3").unwrap().layout();
        let mut agent = Agent::new(&g, Config::new(Method::QLearning)).unwrap();
        agent.run_episodes(200);
        let table = QTable::from_agent(&agent);
        let text = table.to_json();
        assert!(text.starts_with("{\"format\":\"rl-lab-q-table\",\"version\":1,\"rows\":3,\"cols\":4,"));
        let back = QTable::from_json(&text).unwrap();
        assert_eq!(back, table);
        assert_eq!(back.cells(), agent.q_values());
        assert_eq!(back.check_layout(&g), Ok(()));
        // Another layout does not fit.
        let cliff = presets::find("cliff-walking").unwrap().layout();
        assert!(matches!(back.check_layout(&cliff), Err(QTableError::LayoutSize { .. })));
        for (bad, want) in [
            ("[", "cannot read"),
            (r#"{"format":"x","version":1}"#, "not an RL Lab Q table"),
            (r#"{"format":"rl-lab-q-table","version":2}"#, "version 2"),
            (
                r#"{"format":"rl-lab-q-table","version":1,"rows":1,"cols":1,"actions":["up","down","right","left"],"q":[[null]]}"#,
                "up, right, down, left",
            ),
            (
                r#"{"format":"rl-lab-q-table","version":1,"rows":2,"cols":1,"actions":["up","right","down","left"],"q":[[null]]}"#,
                "has 1 rows",
            ),
            (
                r#"{"format":"rl-lab-q-table","version":1,"rows":1,"cols":1,"actions":["up","right","down","left"],"q":[[[1,2,3]]]}"#,
                "cannot read",
            ),
        ] {
            let err = QTable::from_json(bad).unwrap_err();
            assert!(err.to_string().contains(want), "{bad}: {err}");
            // The notice's text names the file in every language.
            for lang in crate::i18n::Lang::ALL {
                let text = err.text("f.json").render(lang);
                assert!(text.starts_with("f.json") && !text.contains("{"), "{lang:?}: {text}");
            }
        }
        // A wall given values.
        let mut wrong = table.clone();
        wrong.q[1][1] = Some([0.0; 4]);
        assert!(wrong
            .check_layout(&g)
            .unwrap_err()
            .to_string()
            .contains("row 2, column 2"));
    }
}
