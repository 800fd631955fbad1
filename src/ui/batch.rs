//! Batched DOM and canvas writes. Crossing from wasm to JS costs a string
//! decode per call; a 30 × 30 grid needs thousands of attribute writes and
//! text draws per frame, so they travel as one string each and a few lines
//! of JS apply them. Records are separated by U+001E, fields by U+001F;
//! rectangles and polygons travel as one `f64` array (a view, not a copy).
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
const ATTRS = ['data-utility', 'data-policy', 'data-ties', 'aria-label'];
export function rl_lab_write_cells(root, payload) {
  const cells = root.querySelectorAll('[role=gridcell]');
  for (const rec of payload.split('\u001e')) {
    if (!rec) continue;
    const f = rec.split('\u001f');
    const el = cells[+f[0]];
    if (!el) continue;
    // A field of U+0015 alone is unchanged since the last write.
    const same = (k) => f[k] === '\u0015';
    if (f[7] === 'w') {
      for (let k = 0; k < 3; k++) el.removeAttribute(ATTRS[k]);
      if (!same(4)) el.setAttribute('aria-label', f[4]);
    } else {
      for (let k = 0; k < 4; k++) if (!same(k + 1)) el.setAttribute(ATTRS[k], f[k + 1]);
    }
    if (!same(5)) { if (f[5] === '1') el.setAttribute('data-current', 'true'); else el.removeAttribute('data-current'); }
    if (!same(6)) { if (f[6] === '1') el.setAttribute('data-changed', 'true'); else el.removeAttribute('data-changed'); }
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
export function rl_lab_fill_texts(ctx, payload) {
  for (const rec of payload.split('\u001e')) {
    if (!rec) continue;
    const f = rec.split('\u001f');
    ctx.fillText(f[2], +f[0], +f[1]);
  }
}
"#)]
extern "C" {
    /// Applies cell records `index, utility, policy, ties, label, current, changed, kind`
    /// (kind `w`: a wall, whose value attributes are removed).
    fn rl_lab_write_cells(root: &Element, payload: &str);
    /// Draws text records `x, y, text` with the context's current font and fill.
    fn rl_lab_fill_texts(ctx: &CanvasRenderingContext2d, payload: &str);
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

/// Draws many texts in one call.
pub fn fill_texts(ctx: &CanvasRenderingContext2d, payload: &str) {
    if !payload.is_empty() {
        rl_lab_fill_texts(ctx, payload);
    }
}

/// Appends one text record.
pub fn push_text(out: &mut String, x: f64, y: f64, text: &str) {
    use std::fmt::Write;
    let _ = write!(out, "{x:.1}{FIELD}{y:.1}{FIELD}{text}{RECORD}");
}
