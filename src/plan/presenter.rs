//! Presenter mode's rule for reading from the back of the room. A cell's
//! value is printed at [`VALUE_SHARE`] of the cell's side (`ui::draw::grid`),
//! so values of at least [`MIN_VALUE_PX`] CSS pixels need cells of at least
//! [`MIN_CELL_PX`]; a grid whose cells come out smaller on the screen is too
//! big for presenter mode, and the view says so.

/// The value's font size as a share of the cell's side.
pub const VALUE_SHARE: f64 = 0.2;
/// The smallest value text, in CSS px, that presenter mode accepts (about
/// the size of a slide's footnote on a projector at 1024 × 768).
pub const MIN_VALUE_PX: f64 = 12.0;
/// The smallest cell, in CSS px, whose value is [`MIN_VALUE_PX`] high.
pub const MIN_CELL_PX: f64 = MIN_VALUE_PX / VALUE_SHARE;

/// A grid too big to read in presenter mode, with its cell size as drawn.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct TooBig {
    /// The cell's side as drawn, in whole CSS px.
    pub cell_px: u32,
    /// [`MIN_CELL_PX`] in whole CSS px.
    pub min_px: u32,
}

/// The cell's side when a `rows` × `cols` grid fills `width` × `height` CSS
/// px (the drawing's square cells, `ui::draw::grid::cell_rect`).
pub fn cell_px(width: f64, height: f64, rows: usize, cols: usize) -> f64 {
    if rows == 0 || cols == 0 || !(width > 0.0 && height > 0.0) {
        return 0.0;
    }
    (width / cols as f64).min(height / rows as f64)
}

/// Whether a `rows` × `cols` grid drawn in `width` × `height` CSS px is too
/// big to read (nothing is said of a grid not drawn yet: 0 × 0).
pub fn too_big(width: f64, height: f64, rows: usize, cols: usize) -> Option<TooBig> {
    let cell = cell_px(width, height, rows, cols);
    (cell > 0.0 && cell < MIN_CELL_PX).then(|| TooBig {
        cell_px: cell.floor() as u32,
        min_px: MIN_CELL_PX.ceil() as u32,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_minimum_cell_prints_values_at_the_minimum_size() {
        assert!((MIN_CELL_PX * VALUE_SHARE - MIN_VALUE_PX).abs() < 1e-12);
    }

    #[test]
    fn wide_grids_on_small_screens_are_too_big_and_small_grids_are_not() {
        // AIMA 4 × 3 on a 1000 × 700 board: cells of 233 px.
        assert_eq!(too_big(1000.0, 700.0, 3, 4), None);
        // A 30 × 30 maze in 700 × 700: cells of 23 px.
        assert_eq!(
            too_big(700.0, 700.0, 30, 30),
            Some(TooBig {
                cell_px: 23,
                min_px: 60
            })
        );
        // The narrower side decides: cliff walking (4 × 12) 600 px wide.
        assert_eq!(too_big(600.0, 400.0, 4, 12).map(|t| t.cell_px), Some(50));
        // Not drawn yet, or nothing to draw: no notice.
        assert_eq!(too_big(0.0, 0.0, 3, 4), None);
        assert_eq!(too_big(800.0, 600.0, 0, 0), None);
        assert_eq!(too_big(f64::NAN, 600.0, 3, 4), None);
    }
}
