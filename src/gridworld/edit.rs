//! Editing a layout: painting cells, adding and removing rows and columns,
//! resizing, with undo and redo. Every operation returns a new, validated
//! [`Gridworld`] or the typed reason it cannot be done, so an edit that would
//! leave an impossible grid (no open cell, no rows) changes nothing.

use super::{Cell, GridError, Gridworld, MAX_SIDE};

/// The largest side the editor offers (the core accepts up to [`MAX_SIDE`]).
pub const EDITOR_MAX_SIDE: usize = 100;
/// Undo keeps at least this many steps.
pub const UNDO_DEPTH: usize = 200;

/// A side of the grid.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Edge {
    Top,
    Bottom,
    Left,
    Right,
}

impl Edge {
    pub const ALL: [Edge; 4] = [Edge::Top, Edge::Bottom, Edge::Left, Edge::Right];
    pub fn name(self) -> &'static str {
        match self {
            Edge::Top => "top",
            Edge::Bottom => "bottom",
            Edge::Left => "left",
            Edge::Right => "right",
        }
    }
    /// The catalogue id of its name.
    pub fn label(self) -> &'static str {
        match self {
            Edge::Top => "edge-top",
            Edge::Bottom => "edge-bottom",
            Edge::Left => "edge-left",
            Edge::Right => "edge-right",
        }
    }
}

/// Sets one cell. Placing a start moves it: the old start becomes open.
pub fn set_cell(grid: &Gridworld, row: usize, col: usize, cell: Cell) -> Result<Gridworld, GridError> {
    if row >= grid.rows() || col >= grid.cols() {
        return Err(GridError::WrongCellCount {
            expected: grid.rows() * grid.cols(),
            got: row * grid.cols() + col + 1,
        });
    }
    let mut cells = grid.cells().to_vec();
    if cell == Cell::Start {
        for c in cells.iter_mut() {
            if *c == Cell::Start {
                *c = Cell::Open;
            }
        }
    }
    cells[row * grid.cols() + col] = cell;
    grid.with_cells(grid.rows(), grid.cols(), cells)
}

/// Resizes to rows × cols keeping the top-left overlap; new cells are open.
pub fn resize(grid: &Gridworld, rows: usize, cols: usize) -> Result<Gridworld, GridError> {
    if rows > EDITOR_MAX_SIDE.min(MAX_SIDE) || cols > EDITOR_MAX_SIDE.min(MAX_SIDE) {
        return Err(GridError::TooLarge {
            rows,
            cols,
            max: EDITOR_MAX_SIDE,
        });
    }
    let cells = (0..rows * cols)
        .map(|i| {
            let (r, c) = (i / cols.max(1), i % cols.max(1));
            if r < grid.rows() && c < grid.cols() {
                grid.cell(r, c)
            } else {
                Cell::Open
            }
        })
        .collect();
    grid.with_cells(rows, cols, cells)
}

/// Adds an open row or column at `edge`.
pub fn add_line(grid: &Gridworld, edge: Edge) -> Result<Gridworld, GridError> {
    let (rows, cols) = (grid.rows(), grid.cols());
    let (nr, nc) = match edge {
        Edge::Top | Edge::Bottom => (rows + 1, cols),
        Edge::Left | Edge::Right => (rows, cols + 1),
    };
    if nr > EDITOR_MAX_SIDE || nc > EDITOR_MAX_SIDE {
        return Err(GridError::TooLarge {
            rows: nr,
            cols: nc,
            max: EDITOR_MAX_SIDE,
        });
    }
    let cells = (0..nr * nc)
        .map(|i| {
            let (r, c) = (i / nc, i % nc);
            let (sr, sc) = match edge {
                Edge::Top => (r.checked_sub(1), Some(c)),
                Edge::Bottom => ((r < rows).then_some(r), Some(c)),
                Edge::Left => (Some(r), c.checked_sub(1)),
                Edge::Right => (Some(r), (c < cols).then_some(c)),
            };
            match (sr, sc) {
                (Some(r), Some(c)) => grid.cell(r, c),
                _ => Cell::Open,
            }
        })
        .collect();
    grid.with_cells(nr, nc, cells)
}

/// Removes the row or column at `edge`.
pub fn remove_line(grid: &Gridworld, edge: Edge) -> Result<Gridworld, GridError> {
    let (rows, cols) = (grid.rows(), grid.cols());
    let (nr, nc) = match edge {
        Edge::Top | Edge::Bottom => (rows.saturating_sub(1), cols),
        Edge::Left | Edge::Right => (rows, cols.saturating_sub(1)),
    };
    if nr == 0 || nc == 0 {
        return Err(GridError::Empty);
    }
    let cells = (0..nr * nc)
        .map(|i| {
            let (r, c) = (i / nc, i % nc);
            match edge {
                Edge::Top => grid.cell(r + 1, c),
                Edge::Left => grid.cell(r, c + 1),
                _ => grid.cell(r, c),
            }
        })
        .collect();
    grid.with_cells(nr, nc, cells)
}

/// Undo and redo of whole layouts. A paint stroke (mouse down, drag, up) is
/// one step: [`History::record`] keeps the layout from before it.
#[derive(Debug, Clone, PartialEq)]
pub struct History {
    past: Vec<Gridworld>,
    future: Vec<Gridworld>,
    depth: usize,
}

impl Default for History {
    fn default() -> Self {
        History::new(UNDO_DEPTH)
    }
}

impl History {
    pub fn new(depth: usize) -> Self {
        History {
            past: Vec::new(),
            future: Vec::new(),
            depth: depth.max(1),
        }
    }

    /// Records `before`, the layout an edit (or a whole paint stroke)
    /// started from, as the state to return to; clears the redo list. Call
    /// it only for edits that changed something.
    pub fn record(&mut self, before: &Gridworld) {
        if self.past.len() == self.depth {
            self.past.remove(0);
        }
        self.past.push(before.clone());
        self.future.clear();
    }

    /// The layout before the last step, given the present one.
    pub fn undo(&mut self, present: &Gridworld) -> Option<Gridworld> {
        let previous = self.past.pop()?;
        self.future.push(present.clone());
        Some(previous)
    }

    /// The layout undone last, given the present one.
    pub fn redo(&mut self, present: &Gridworld) -> Option<Gridworld> {
        let next = self.future.pop()?;
        self.past.push(present.clone());
        Some(next)
    }

    pub fn can_undo(&self) -> bool {
        !self.past.is_empty()
    }
    pub fn can_redo(&self) -> bool {
        !self.future.is_empty()
    }
    pub fn undo_len(&self) -> usize {
        self.past.len()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::gridworld::{layout, presets};

    fn aima() -> Gridworld {
        presets::find("aima-4x3").unwrap().layout()
    }

    #[test]
    fn painting_moves_the_start_and_keeps_parameters() {
        let g = aima();
        let h = set_cell(&g, 0, 0, Cell::Start).unwrap();
        assert_eq!(h.start(), Some((0, 0)));
        assert_eq!(h.cell(2, 0), Cell::Open);
        assert_eq!(h.params(), g.params());
        let h = set_cell(&h, 1, 2, Cell::Wall).unwrap();
        assert_eq!(h.cell(1, 2), Cell::Wall);
        let h = set_cell(&h, 2, 3, Cell::Reward(-1.0)).unwrap();
        assert_eq!(layout::parse(&layout::print(&h)).unwrap(), h);
    }

    #[test]
    fn impossible_edits_are_errors_and_change_nothing() {
        let g = layout::parse(". +1\n").unwrap();
        assert_eq!(set_cell(&g, 0, 0, Cell::Wall).unwrap_err(), GridError::NoOpenCell);
        let one = layout::parse(".\n").unwrap();
        assert_eq!(remove_line(&one, Edge::Top).unwrap_err(), GridError::Empty);
        assert_eq!(remove_line(&one, Edge::Right).unwrap_err(), GridError::Empty);
        let too_big = resize(&one, 101, 5).unwrap_err();
        assert!(matches!(too_big, GridError::TooLarge { max: 100, .. }));
        // The message names the editor's limit, not the core's.
        use crate::i18n::Localize;
        let text = too_big.text().to_string();
        assert!(text.contains("at most 100 × 100"), "{text}");
        assert!(set_cell(&one, 3, 3, Cell::Wall).is_err());
        let err = set_cell(&g, 0, 1, Cell::Terminal(f64::INFINITY)).unwrap_err();
        assert!(matches!(err, GridError::BadReward { .. }));
    }

    #[test]
    fn lines_are_added_and_removed_at_each_edge() {
        let g = aima();
        for edge in Edge::ALL {
            let bigger = add_line(&g, edge).unwrap();
            let back = remove_line(&bigger, edge).unwrap();
            assert_eq!(back, g, "{edge:?}");
        }
        let top = add_line(&g, Edge::Top).unwrap();
        assert_eq!((top.rows(), top.cols()), (4, 4));
        assert_eq!(top.cell(0, 3), Cell::Open);
        assert_eq!(top.cell(1, 3), Cell::Terminal(1.0));
        let left = add_line(&g, Edge::Left).unwrap();
        assert_eq!(left.cell(0, 4), Cell::Terminal(1.0));
        let r = resize(&g, 50, 50).unwrap();
        assert_eq!((r.rows(), r.cols()), (50, 50));
        assert_eq!(r.cell(1, 1), Cell::Wall);
        let r = resize(&r, 1, 1).unwrap();
        assert_eq!(r.cell(0, 0), Cell::Open);
    }

    #[test]
    fn undo_and_redo_over_many_steps() {
        let mut g = aima();
        let mut h = History::default();
        let mut states = vec![g.clone()];
        for k in 0..150 {
            let (r, c) = (k % 3, (k / 3) % 4);
            let next = set_cell(&g, r, c, Cell::Reward(k as f64)).unwrap_or_else(|_| g.clone());
            if next != g {
                h.record(&g);
                g = next;
                states.push(g.clone());
            }
        }
        assert!(h.undo_len() >= 100, "{}", h.undo_len());
        assert_eq!(h.undo_len(), states.len() - 1);
        for want in states.iter().rev().skip(1) {
            g = h.undo(&g).unwrap();
            assert_eq!(&g, want);
        }
        assert!(h.undo(&g).is_none());
        for want in states.iter().skip(1) {
            g = h.redo(&g).unwrap();
            assert_eq!(&g, want);
        }
        assert!(h.redo(&g).is_none());
        // A new edit after undo drops the redo list.
        let before = g.clone();
        g = h.undo(&g).unwrap();
        assert!(h.can_redo());
        h.record(&g);
        assert!(!h.can_redo());
        assert_ne!(before, g);
    }

    #[test]
    fn history_depth_is_bounded() {
        let mut h = History::new(3);
        let g = aima();
        for k in 0..10 {
            h.record(&set_cell(&g, 0, 0, Cell::Reward(k as f64)).unwrap());
        }
        assert_eq!(h.undo_len(), 3);
    }
}
