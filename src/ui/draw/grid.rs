//! Draws the gridworld: cells coloured by utility on the diverging scale,
//! values, greedy arrows (all ties), walls, terminals with their reward, the
//! start, and highlights (the state being backed up, its successors, the
//! selected cell).

use super::{prepare, DrawError};
use crate::gridworld::{Action, Cell, Gridworld};
use crate::i18n::{fmt_num, localise_number, push_num_set, with_minus, Lang};
use crate::ui::{batch, palette};
use std::cell::RefCell;
use wasm_bindgen::JsValue;
use web_sys::{CanvasRenderingContext2d, HtmlCanvasElement};

thread_local! {
    /// The fill colours of the quantised scale as JS strings, made once:
    /// passing a Rust string to the canvas costs a UTF-8 decode per call.
    static FILLS: RefCell<(palette::Scheme, Vec<JsValue>)> = const { RefCell::new((palette::Scheme::RedGreen, Vec::new())) };
}

/// Sets the fill to the colour of `value` on the scale.
fn set_fill(ctx: &CanvasRenderingContext2d, value: f64, scale: f64) {
    set_fill_index(ctx, fill_index(value, scale));
}

/// The index of `value`'s colour among the cached fills.
fn fill_index(value: f64, scale: f64) -> usize {
    (palette::level(value, scale) + palette::LEVELS) as usize
}

fn set_fill_index(ctx: &CanvasRenderingContext2d, index: usize) {
    FILLS.with(|f| {
        let mut f = f.borrow_mut();
        let scheme = palette::scheme();
        if f.1.is_empty() || f.0 != scheme {
            *f = (
                scheme,
                (-palette::LEVELS..=palette::LEVELS)
                    .map(|l| JsValue::from_str(&palette::fill_level(l)))
                    .collect(),
            );
        }
        #[allow(deprecated)]
        ctx.set_fill_style(&f.1[index]);
    });
}

/// Gap between cells, in CSS pixels.
pub const GAP: f64 = 3.0;
const WALL: &str = "#2e3035";

/// Everything one frame of the grid shows.
pub struct GridPicture<'a> {
    pub grid: &'a Gridworld,
    pub utility: &'a [f64],
    /// Tied greedy actions per cell (empty: no arrows).
    pub ties: &'a [Vec<usize>],
    pub decimals: usize,
    /// The cell being backed up.
    pub current: Option<usize>,
    /// Its possible successors.
    pub successors: &'a [usize],
    /// The cell whose backup is explained.
    pub selected: Option<usize>,
    /// A successor hovered in the explain panel.
    pub hover: Option<usize>,
    /// States whose action policy iteration just changed.
    pub changed: &'a [usize],
    /// Q(s, a) per cell: draws CS188's four triangles instead of U.
    pub q: Option<&'a [Option<[f64; 4]>]>,
    /// Print the values (off for an export "without values").
    pub values: bool,
    /// The numbers' notation (decimal comma in Slovenian and German).
    pub lang: Lang,
}

/// The rectangle of cell (row, col) in CSS pixels: (x, y, size), the size
/// never negative (a canvas smaller than the gaps gives empty cells).
pub fn cell_rect(rows: usize, cols: usize, width: f64, height: f64, row: usize, col: usize) -> (f64, f64, f64) {
    let (rows, cols) = (rows.max(1) as f64, cols.max(1) as f64);
    let size = ((width - GAP) / cols).min((height - GAP) / rows).max(0.0);
    let x0 = ((width - size * cols - GAP) / 2.0).max(0.0);
    let y0 = ((height - size * rows - GAP) / 2.0).max(0.0);
    (
        x0 + GAP + col as f64 * size,
        y0 + GAP + row as f64 * size,
        (size - GAP).max(0.0),
    )
}

/// The largest font size, at most `base` px (and at least 6 px), at which
/// `sample` is no wider than `max_width`, measured with the canvas' text
/// metrics (a text's width grows with its size).
pub fn fit_font_px(
    ctx: &CanvasRenderingContext2d,
    weight: &str,
    base: f64,
    sample: &str,
    max_width: f64,
) -> Result<f64, DrawError> {
    ctx.set_font(&format!("{weight} {base}px system-ui, sans-serif"));
    let width = ctx.measure_text(sample)?.width();
    Ok(if width > max_width && width > 0.0 {
        (base * max_width / width).floor().clamp(6.0, base)
    } else {
        base
    })
}

/// The widest number of `values` as printed: the largest magnitude, negative.
fn widest(lang: Lang, values: impl Iterator<Item = f64>, decimals: usize) -> String {
    let top = values.filter(|v| v.is_finite()).fold(0.0f64, |m, v| m.max(v.abs()));
    fmt_num(lang, -top, decimals)
}

/// Adds the arrow of `a` in the cell at (x, y) of size s to the current path.
/// The arrow of `a` in the cell at (x, y) of side s: three corners appended
/// to `out` as x, y pairs.
fn arrow(out: &mut Vec<f64>, a: Action, x: f64, y: f64, s: f64) {
    // Points in a 100 × 100 cell, as CS188 draws them: a triangle at the edge.
    let pts: [(f64, f64); 3] = match a {
        Action::Up => [(50.0, 5.0), (39.0, 19.0), (61.0, 19.0)],
        Action::Right => [(95.0, 50.0), (81.0, 39.0), (81.0, 61.0)],
        Action::Down => [(50.0, 95.0), (39.0, 81.0), (61.0, 81.0)],
        Action::Left => [(5.0, 50.0), (19.0, 39.0), (19.0, 61.0)],
    };
    for p in &pts {
        out.push(x + p.0 * s / 100.0);
        out.push(y + p.1 * s / 100.0);
    }
}

/// Draws the grid filling the canvas.
pub fn draw_grid(canvas: &HtmlCanvasElement, pic: &GridPicture) -> Result<(), DrawError> {
    let (ctx, w, h) = prepare(canvas)?;
    render(&ctx, w, h, pic)
}

/// Draws the grid filling the canvas whose CSS size is known (from a
/// ResizeObserver), without asking the layout for it.
pub fn draw_grid_sized(canvas: &HtmlCanvasElement, pic: &GridPicture, css: (f64, f64)) -> Result<(), DrawError> {
    let (ctx, w, h) = super::prepare_sized(canvas, css)?;
    render(&ctx, w, h, pic)
}

/// Draws the grid for an image file: `cell` CSS pixels a cell, at twice the
/// resolution for slides.
pub fn draw_grid_export(canvas: &HtmlCanvasElement, pic: &GridPicture, cell: f64) -> Result<(), DrawError> {
    let (w, h) = (pic.grid.cols() as f64 * cell + GAP, pic.grid.rows() as f64 * cell + GAP);
    canvas.set_width((w * 2.0) as u32);
    canvas.set_height((h * 2.0) as u32);
    let ctx: CanvasRenderingContext2d =
        wasm_bindgen::JsCast::dyn_into(canvas.get_context("2d")?.ok_or(DrawError::NoContext)?)
            .map_err(|_| DrawError::NoContext)?;
    ctx.set_transform(2.0, 0.0, 0.0, 2.0, 0.0, 0.0)?;
    render(&ctx, w, h, pic)
}

fn render(ctx: &CanvasRenderingContext2d, w: f64, h: f64, pic: &GridPicture) -> Result<(), DrawError> {
    let ctx = ctx.clone();
    let g = pic.grid;
    let (rows, cols) = (g.rows(), g.cols());
    ctx.clear_rect(0.0, 0.0, w, h);
    let (x0, y0, s0) = cell_rect(rows, cols, w, h, 0, 0);
    let full = s0 + GAP;
    ctx.set_fill_style_str(WALL);
    ctx.fill_rect(x0 - GAP, y0 - GAP, full * cols as f64 + GAP, full * rows as f64 + GAP);
    let scale = palette::scale(
        (0..g.cells().len())
            .filter(|&i| !g.cells()[i].is_wall())
            .map(|i| pic.utility[i]),
    );
    // Every number fits its cell: between the left and right arrows (0.58 of
    // the cell), and a badge inside the terminal's frame.
    let widest_value = widest(pic.lang, (0..g.cells().len()).map(|i| pic.utility[i]), pic.decimals);
    let value_px = fit_font_px(
        &ctx,
        "650",
        (s0 * crate::plan::presenter::VALUE_SHARE).clamp(6.0, 44.0).round(),
        &widest_value,
        s0 * 0.58,
    )?;
    let value_font = format!("650 {value_px}px system-ui, sans-serif");
    let widest_badge = g
        .cells()
        .iter()
        .filter_map(|c| match c {
            Cell::Terminal(r) | Cell::Reward(r) => Some(r.abs()),
            _ => None,
        })
        .fold(0.0f64, f64::max);
    let badge_px = fit_font_px(
        &ctx,
        "700",
        (s0 * 0.13).clamp(6.0, 24.0).round(),
        &localise_number(pic.lang, &format!("r {:+}", -widest_badge)),
        s0 * 0.6,
    )?;
    let badge_font = format!("700 {badge_px}px system-ui, sans-serif");
    ctx.set_text_align("center");
    ctx.set_text_baseline("middle");
    let show_text = s0 >= 14.0 && pic.values;
    let place = |i: usize| {
        let (r, c) = g.position(i);
        (x0 + c as f64 * full, y0 + r as f64 * full)
    };
    let cells: Vec<usize> = (0..g.cells().len()).filter(|&i| !g.cells()[i].is_wall()).collect();
    let light: Vec<bool> = (0..g.cells().len())
        .map(|i| palette::light_text(pic.utility[i], scale))
        .collect();
    // Pass 1: fills, one batch per colour, and terminal frames.
    let mut by_colour: Vec<Vec<f64>> = vec![Vec::new(); 2 * palette::LEVELS as usize + 1];
    for &i in &cells {
        let (x, y) = place(i);
        if let Some(rects) = by_colour.get_mut(fill_index(pic.utility[i], scale)) {
            rects.extend([x, y, s0, s0]);
        }
    }
    for (index, rects) in by_colour.iter().enumerate() {
        if !rects.is_empty() {
            set_fill_index(&ctx, index);
            batch::fill_rects(&ctx, rects);
        }
    }
    for &i in cells.iter().filter(|&&i| g.cells()[i].is_terminal()) {
        let (x, y) = place(i);
        ctx.set_stroke_style_str(if light[i] {
            "rgba(255,255,255,0.9)"
        } else {
            "rgba(0,0,0,0.35)"
        });
        ctx.set_line_width((s0 * 0.03).max(1.5));
        ctx.stroke_rect(x + s0 * 0.08, y + s0 * 0.08, s0 * 0.84, s0 * 0.84);
    }
    if let Some(q) = pic.q {
        draw_q_triangles(&ctx, pic, q, &cells, &place, s0, scale)?;
        return draw_highlights(&ctx, pic, x0, y0, full, s0);
    }
    // Pass 2: arrows, one path per ink colour (fill() closes every subpath:
    // no closePath, which Chromium charges by the path's length).
    ctx.set_global_alpha(0.85);
    let mut points = Vec::new();
    for (ink, want_light) in [("#1d1d1f", false), ("#ffffff", true)] {
        points.clear();
        for &i in &cells {
            if light[i] == want_light {
                let (x, y) = place(i);
                for &a in &pic.ties[i] {
                    arrow(&mut points, Action::from_index(a), x, y, s0);
                }
            }
        }
        ctx.set_fill_style_str(ink);
        ctx.begin_path();
        batch::path_polygons(&ctx, &points, 3);
        ctx.fill();
    }
    ctx.set_global_alpha(1.0);
    if show_text {
        // Pass 3: values, one font.
        ctx.set_font(&value_font);
        let mut texts = batch::Texts::default();
        for (ink, want_light) in [("#1d1d1f", false), ("#ffffff", true)] {
            ctx.set_fill_style_str(ink);
            texts.clear();
            // NaN: a value not shown (the number an exercise asks for).
            for &i in cells.iter().filter(|&&i| !pic.utility[i].is_nan()) {
                if light[i] == want_light {
                    let (x, y) = place(i);
                    texts.push(x + s0 / 2.0, y + s0 / 2.0, |out| {
                        push_num_set(out, pic.lang, pic.utility[i], pic.decimals)
                    });
                }
            }
            texts.fill(&ctx);
        }
        // Pass 4: badges (start, own rewards, terminal rewards).
        ctx.set_font(&badge_font);
        for &i in cells.iter().filter(|&&i| !matches!(g.cells()[i], Cell::Open)) {
            let (x, y) = place(i);
            ctx.set_fill_style_str(if light[i] { "#ffffff" } else { "#1d1d1f" });
            match g.cells()[i] {
                Cell::Start => {
                    ctx.set_text_align("left");
                    ctx.fill_text("S", x + s0 * 0.07, y + s0 * 0.13)?;
                }
                Cell::Reward(rw) => {
                    ctx.set_text_align("right");
                    ctx.fill_text(
                        &localise_number(pic.lang, &format!("r {rw:+}")),
                        x + s0 * 0.93,
                        y + s0 * 0.13,
                    )?;
                }
                Cell::Terminal(rw) => {
                    ctx.set_text_align("center");
                    ctx.fill_text(
                        &localise_number(pic.lang, &format!("{rw:+}")),
                        x + s0 / 2.0,
                        y + s0 * 0.78,
                    )?;
                }
                _ => {}
            }
        }
        ctx.set_text_align("center");
    }
    draw_highlights(&ctx, pic, x0, y0, full, s0)
}

/// Rings on top: successors dashed, changed states, the hovered successor,
/// the current backup and the selection.
fn draw_highlights(
    ctx: &CanvasRenderingContext2d,
    pic: &GridPicture,
    x0: f64,
    y0: f64,
    full: f64,
    s0: f64,
) -> Result<(), DrawError> {
    let g = pic.grid;
    let ring = |i: usize, colour: &str, width: f64, dash: bool| -> Result<(), DrawError> {
        let (r, c) = g.position(i);
        let (x, y) = (x0 + c as f64 * full, y0 + r as f64 * full);
        ctx.set_stroke_style_str(colour);
        ctx.set_line_width(width);
        let pattern = js_sys::Array::new();
        if dash {
            pattern.push(&(width * 2.0).into());
            pattern.push(&(width * 1.5).into());
        }
        ctx.set_line_dash(&pattern)?;
        ctx.stroke_rect(
            x + width / 2.0,
            y + width / 2.0,
            (s0 - width).max(0.0),
            (s0 - width).max(0.0),
        );
        Ok(())
    };
    let bold = (s0 * 0.06).clamp(2.0, 6.0);
    for &i in pic.changed {
        ring(i, "#8e44ad", bold, true)?;
    }
    for &i in pic.successors {
        ring(i, "#f2b600", bold * 0.8, true)?;
    }
    if let Some(i) = pic.hover {
        ring(i, "#ff7a00", bold * 1.2, false)?;
    }
    if let Some(i) = pic.current {
        ring(i, "#f2b600", bold, false)?;
    }
    if let Some(i) = pic.selected {
        ring(i, "#2456a6", bold, false)?;
    }
    ctx.set_line_dash(&js_sys::Array::new())?;
    Ok(())
}

/// CS188's Q-values view: each open cell as four triangles (up, right, down,
/// left) coloured by Q(s, a), with the value printed; the best outlined.
fn draw_q_triangles(
    ctx: &CanvasRenderingContext2d,
    pic: &GridPicture,
    q: &[Option<[f64; 4]>],
    cells: &[usize],
    place: &dyn Fn(usize) -> (f64, f64),
    s: f64,
    scale: f64,
) -> Result<(), DrawError> {
    // A triangle's number fits its triangle (0.34 of the cell beside the
    // centre line), the terminals' values their frame.
    let widest_q = widest(pic.lang, q.iter().flatten().flatten().copied(), pic.decimals);
    let px = fit_font_px(ctx, "600", (s * 0.12).clamp(6.0, 22.0).round(), &widest_q, s * 0.34)?;
    let font = format!("600 {px}px system-ui, sans-serif");
    ctx.set_font(&font);
    ctx.set_text_align("center");
    ctx.set_text_baseline("middle");
    for &i in cells {
        let Some(qs) = q.get(i).copied().flatten() else {
            // Terminals keep their value.
            if pic.grid.cells()[i].is_terminal() && s >= 14.0 {
                let (x, y) = place(i);
                let v = pic.utility[i];
                ctx.set_fill_style_str(if palette::light_text(v, scale) {
                    "#ffffff"
                } else {
                    "#1d1d1f"
                });
                ctx.fill_text(
                    &with_minus(&fmt_num(pic.lang, v, pic.decimals)),
                    x + s / 2.0,
                    y + s / 2.0,
                )?;
            }
            continue;
        };
        let (x, y) = place(i);
        let (cx, cy) = (x + s / 2.0, y + s / 2.0);
        let corners = [(x, y), (x + s, y), (x + s, y + s), (x, y + s)];
        // Triangle a: centre, and the two corners of edge a (up = top edge, …).
        let edge = |a: usize| (corners[a], corners[(a + 1) % 4]);
        let best = qs.iter().copied().fold(f64::NEG_INFINITY, f64::max);
        for (a, &qa) in qs.iter().enumerate() {
            let ((ax, ay), (bx, by)) = edge(a);
            ctx.begin_path();
            ctx.move_to(cx, cy);
            ctx.line_to(ax, ay);
            ctx.line_to(bx, by);
            ctx.close_path();
            set_fill(ctx, qa, scale);
            ctx.fill();
            ctx.set_stroke_style_str("rgba(46,48,53,0.55)");
            ctx.set_line_width(1.0);
            ctx.stroke();
        }
        for (a, &qa) in qs.iter().enumerate() {
            if (best - qa).abs() <= crate::solve::TIE_TOLERANCE * best.abs().max(1.0) {
                let ((ax, ay), (bx, by)) = edge(a);
                ctx.begin_path();
                ctx.move_to(cx, cy);
                ctx.line_to(ax, ay);
                ctx.line_to(bx, by);
                ctx.close_path();
                ctx.set_stroke_style_str("#1d1d1f");
                ctx.set_line_width((s * 0.03).max(2.0));
                ctx.stroke();
            }
        }
        if s >= 40.0 {
            for (a, &qa) in qs.iter().enumerate() {
                let (tx, ty) = match a {
                    0 => (cx, y + s * 0.17),
                    1 => (x + s * 0.8, cy),
                    2 => (cx, y + s * 0.83),
                    _ => (x + s * 0.2, cy),
                };
                ctx.set_fill_style_str(if palette::light_text(qa, scale) {
                    "#ffffff"
                } else {
                    "#1d1d1f"
                });
                ctx.fill_text(&with_minus(&fmt_num(pic.lang, qa, pic.decimals)), tx, ty)?;
            }
        }
    }
    Ok(())
}
