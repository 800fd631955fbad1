//! Display conventions: how a cell's coordinates are written, and read
//! back. Code uses (row, col) from the top, 0-based; the notes use others.
//! What [`CoordStyle::format`] prints for a cell, [`CoordStyle::parse_cell`]
//! reads back to the same cell, so a label copied from a table, a sheet or
//! the page names that cell verbatim.

use crate::gridworld::Gridworld;
use thiserror::Error;

/// Why a typed cell was not read.
#[derive(Debug, Clone, PartialEq, Eq, Error)]
pub enum CellError {
    #[error("bad cell `{text}`: write {example}, as the tables and sheets print it ({style})")]
    Syntax {
        text: String,
        example: String,
        style: &'static str,
    },
    #[error("cell {text} is outside the {cols} × {rows} grid ({range})")]
    Outside {
        text: String,
        rows: usize,
        cols: usize,
        range: String,
    },
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum CoordStyle {
    /// (column, row) from the bottom left, 1-based: AIMA and the robot-world notes, U(1,1) at the start.
    AimaXy,
    /// (column, row) from the bottom left, 0-based: the Dresden notes' U(0,0).
    ZeroXy,
    /// (row, column) from the top, 1-based, as the cell labels read.
    RowCol,
}

impl CoordStyle {
    pub const ALL: [CoordStyle; 3] = [CoordStyle::AimaXy, CoordStyle::ZeroXy, CoordStyle::RowCol];
    pub fn id(self) -> &'static str {
        match self {
            CoordStyle::AimaXy => "aima",
            CoordStyle::ZeroXy => "zero",
            CoordStyle::RowCol => "rowcol",
        }
    }
    /// The catalogue id of its description.
    pub fn label(self) -> &'static str {
        match self {
            CoordStyle::AimaXy => "coords-aima",
            CoordStyle::ZeroXy => "coords-zero",
            CoordStyle::RowCol => "coords-rowcol",
        }
    }
    pub fn parse(id: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|c| c.id() == id)
    }
    /// In words, for help and errors.
    pub fn describe(self) -> &'static str {
        match self {
            CoordStyle::AimaXy => "(column,row), 1-based from the bottom left, as in the notes",
            CoordStyle::ZeroXy => "(column,row), 0-based from the bottom left",
            CoordStyle::RowCol => "(row,column), 1-based from the top left",
        }
    }

    /// The style's name on the command line (`--coords`).
    pub fn cli_name(self) -> &'static str {
        match self {
            CoordStyle::AimaXy => "notes",
            CoordStyle::ZeroXy => "zero",
            CoordStyle::RowCol => "rowcol",
        }
    }

    /// Reads a cell as [`CoordStyle::format`] writes it — "(3,3)", "3,3",
    /// or with the quantity in front, "U₂(3,3)" — into (row, col) from the
    /// top, 0-based.
    pub fn parse_cell(self, g: &Gridworld, text: &str) -> Result<(usize, usize), CellError> {
        let syntax = || CellError::Syntax {
            text: text.to_string(),
            example: self.format(g, g.rows().saturating_sub(1), 0),
            style: self.describe(),
        };
        let t = text.trim();
        // "U₂(3,3)", "(3,3)" or "3,3": the numbers inside the last parentheses.
        let inner = match (t.rfind('('), t.ends_with(')')) {
            (Some(open), true) => &t[open + 1..t.len() - 1],
            (None, false) => t,
            _ => return Err(syntax()),
        };
        let (a, b) = inner.split_once(',').ok_or_else(syntax)?;
        let a: i64 = a.trim().parse().map_err(|_| syntax())?;
        let b: i64 = b.trim().parse().map_err(|_| syntax())?;
        let (rows, cols) = (g.rows() as i64, g.cols() as i64);
        let (row, col) = match self {
            CoordStyle::AimaXy => (rows - b, a - 1),
            CoordStyle::ZeroXy => (rows - 1 - b, a),
            CoordStyle::RowCol => (a - 1, b - 1),
        };
        if row < 0 || col < 0 || row >= rows || col >= cols {
            let range = match self {
                CoordStyle::AimaXy => format!("columns 1–{cols}, rows 1–{rows} from the bottom"),
                CoordStyle::ZeroXy => format!("columns 0–{}, rows 0–{} from the bottom", cols - 1, rows - 1),
                CoordStyle::RowCol => format!("rows 1–{rows} from the top, columns 1–{cols}"),
            };
            return Err(CellError::Outside {
                text: t.to_string(),
                rows: g.rows(),
                cols: g.cols(),
                range,
            });
        }
        Ok((row as usize, col as usize))
    }

    /// "(x,y)" for the cell at (row, col).
    pub fn format(self, g: &Gridworld, row: usize, col: usize) -> String {
        match self {
            CoordStyle::AimaXy => format!("({},{})", col + 1, g.rows() - row),
            CoordStyle::ZeroXy => format!("({},{})", col, g.rows() - 1 - row),
            CoordStyle::RowCol => format!("({},{})", row + 1, col + 1),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::gridworld::presets::PRESETS;

    #[test]
    fn every_cell_label_reads_back_to_its_cell_in_every_style() {
        for p in PRESETS {
            let g = p.layout();
            for style in CoordStyle::ALL {
                for r in 0..g.rows() {
                    for c in 0..g.cols() {
                        let label = style.format(&g, r, c);
                        assert_eq!(style.parse_cell(&g, &label), Ok((r, c)), "{} {label}", p.id);
                        assert_eq!(style.parse_cell(&g, &format!("U₂{label}")), Ok((r, c)));
                        let bare = label.trim_start_matches('(').trim_end_matches(')');
                        assert_eq!(style.parse_cell(&g, bare), Ok((r, c)));
                    }
                }
            }
        }
    }

    #[test]
    fn a_cell_outside_the_grid_or_badly_written_says_how_to_write_it() {
        let g = PRESETS[0].layout();
        let style = CoordStyle::AimaXy;
        let e = style.parse_cell(&g, "(0,1)").unwrap_err();
        assert!(matches!(e, CellError::Outside { .. }), "{e}");
        assert!(e.to_string().contains("from the bottom"), "{e}");
        for bad in ["", "3", "(3,3", "a,b", "(3;3)", "-1,0", "(1,-1)"] {
            let e = style.parse_cell(&g, bad).unwrap_err();
            assert!(!e.to_string().is_empty(), "{bad}");
        }
    }
}
