//! Display conventions: how a cell's coordinates are written. Code uses
//! (row, col) from the top, 0-based; the notes use others.

use crate::gridworld::Gridworld;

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
    /// "(x,y)" for the cell at (row, col).
    pub fn format(self, g: &Gridworld, row: usize, col: usize) -> String {
        match self {
            CoordStyle::AimaXy => format!("({},{})", col + 1, g.rows() - row),
            CoordStyle::ZeroXy => format!("({},{})", col, g.rows() - 1 - row),
            CoordStyle::RowCol => format!("({},{})", row + 1, col + 1),
        }
    }
}
