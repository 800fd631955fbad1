//! Batched DOM and canvas writes. Crossing from wasm to JS costs a string
//! decode per call; a 30 × 30 grid needs thousands of attribute writes and
//! text draws per frame, so they travel as one string each and a few lines
//! of JS apply them: the overlay's cells as fields each ended by U+001F,
//! texts separated by U+001E with their points as numbers; rectangles and
//! polygons travel as one `f64` array (a view, not a copy).
//! The Rust side sends only the cells that changed since its last write.

use wasm_bindgen::prelude::*;
use web_sys::{CanvasRenderingContext2d, Element};

/// Field separator.
pub const FIELD: char = '\u{1f}';
/// Record separator.
pub const RECORD: char = '\u{1e}';
/// A field that did not change since the last write.
pub const SAME: char = '\u{15}';

#[wasm_bindgen(inline_js = r#"
// Each grid's cells as a live collection, found once (it follows yew's edits).
const CELLS = new WeakMap();
// Records of eight fields, each field ended by U+001F (one split for the
// whole payload); a field of U+0015 alone is unchanged since the last write.
export function rl_lab_write_cells(root, payload) {
  let cells = CELLS.get(root);
  if (!cells) { cells = root.getElementsByClassName('cell'); CELLS.set(root, cells); }
  const f = payload.split('\u001f');
  const SAME = '\u0015';
  for (let i = 0; i + 8 <= f.length; i += 8) {
    const el = cells[+f[i]];
    if (!el) continue;
    if (f[i + 7] === 'w') {
      el.removeAttribute('data-utility');
      el.removeAttribute('data-policy');
      el.removeAttribute('data-ties');
    } else {
      if (f[i + 1] !== SAME) el.setAttribute('data-utility', f[i + 1]);
      if (f[i + 2] !== SAME) el.setAttribute('data-policy', f[i + 2]);
      if (f[i + 3] !== SAME) el.setAttribute('data-ties', f[i + 3]);
    }
    if (f[i + 4] !== SAME) el.setAttribute('aria-label', f[i + 4]);
    if (f[i + 5] !== SAME) { if (f[i + 5] === '1') el.setAttribute('data-current', 'true'); else el.removeAttribute('data-current'); }
    if (f[i + 6] !== SAME) { if (f[i + 6] === '1') el.setAttribute('data-changed', 'true'); else el.removeAttribute('data-changed'); }
  }
}
export function rl_lab_fill_rects(ctx, xywh) {
  for (let i = 0; i + 3 < xywh.length; i += 4) ctx.fillRect(xywh[i], xywh[i + 1], xywh[i + 2], xywh[i + 3]);
}
export function rl_lab_path_polygons(ctx, points, corners) {
  const step = 2 * corners;
  for (let i = 0; i + step <= points.length; i += step) {
    ctx.moveTo(points[i], points[i + 1]);
    for (let k = 1; k < corners; k++) ctx.lineTo(points[i + 2 * k], points[i + 2 * k + 1]);
  }
}
export function rl_lab_fill_texts(ctx, xy, texts) {
  const t = texts.split('\u001e');
  for (let i = 0; i < t.length && 2 * i + 1 < xy.length; i++) ctx.fillText(t[i], xy[2 * i], xy[2 * i + 1]);
}
"#)]
extern "C" {
    /// Applies cell records `index, utility, policy, ties, label, current, changed, kind`,
    /// every field ended by U+001F (kind `w`: a wall, whose value attributes are removed).
    fn rl_lab_write_cells(root: &Element, payload: &str);
    /// Draws the texts (separated by U+001E) at the points `x, y, …` with the
    /// context's current font and fill.
    fn rl_lab_fill_texts(ctx: &CanvasRenderingContext2d, xy: &[f64], texts: &str);
    /// Fills rectangles `x, y, w, h, …` with the current fill.
    fn rl_lab_fill_rects(ctx: &CanvasRenderingContext2d, xywh: &[f64]);
    /// Adds polygons of `corners` points `x, y, …` to the current path.
    fn rl_lab_path_polygons(ctx: &CanvasRenderingContext2d, points: &[f64], corners: usize);
}

/// Fills many rectangles (`x, y, w, h` each) in one call.
pub fn fill_rects(ctx: &CanvasRenderingContext2d, xywh: &[f64]) {
    if !xywh.is_empty() {
        rl_lab_fill_rects(ctx, xywh);
    }
}

/// Adds many polygons of `corners` points (`x, y` each) to the current path
/// in one call.
pub fn path_polygons(ctx: &CanvasRenderingContext2d, points: &[f64], corners: usize) {
    if !points.is_empty() && corners > 0 {
        rl_lab_path_polygons(ctx, points, corners);
    }
}

/// Writes the overlay cells' records (see [`rl_lab_write_cells`]).
pub fn write_cells(root: &Element, payload: &str) {
    if !payload.is_empty() {
        rl_lab_write_cells(root, payload);
    }
}

/// Texts to draw in one call: their points as numbers (no formatting of
/// coordinates), their characters as one string.
#[derive(Debug, Default)]
pub struct Texts {
    xy: Vec<f64>,
    text: String,
}

impl Texts {
    pub fn clear(&mut self) {
        self.xy.clear();
        self.text.clear();
    }

    /// Adds a text at (x, y), written into the buffer by `write`.
    pub fn push(&mut self, x: f64, y: f64, write: impl FnOnce(&mut String)) {
        if !self.xy.is_empty() {
            self.text.push(RECORD);
        }
        self.xy.extend([x, y]);
        write(&mut self.text);
    }

    /// Draws them with the context's current font and fill.
    pub fn fill(&self, ctx: &CanvasRenderingContext2d) {
        if !self.xy.is_empty() {
            rl_lab_fill_texts(ctx, &self.xy, &self.text);
        }
    }
}
