//! Batched DOM and canvas writes. Crossing from wasm to JS costs a string
//! decode per call; a 30 × 30 grid needs thousands of attribute writes and
//! text draws per frame, so they travel as one string each and a few lines
//! of JS apply them. Records are separated by U+001E, fields by U+001F.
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
