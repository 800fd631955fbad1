//! The Demonstrations view's drawings: the layer over a [`GridView`]
//! (crate::ui::widgets::GridView) — the demonstrated paths with their
//! counts, the path being recorded, a walk of the clone or of π̂, the agent,
//! the start cell and the cells no demonstration passed — and the learning
//! curve of inverse RL (plotters).

use super::grid::cell_rect;
use super::{fitted_caption, plot_area, plot_error, prepare, DrawError};
use crate::demos::PathEdge;
use crate::gridworld::{Cell, Gridworld};
use crate::palette;
use plotters::prelude::*;
use web_sys::{CanvasRenderingContext2d, HtmlCanvasElement};

/// The colour of the demonstrated paths.
pub const PATH_COLOUR: &str = "#2456a6";
/// The colour of the path being recorded and of the agent.
pub const AGENT_COLOUR: &str = "#d66810";
/// The clone's walk.
pub const CLONE_COLOUR: &str = "#c0392b";
/// π̂'s walk.
pub const PLANNED_COLOUR: &str = "#7b3fa0";

/// What is drawn over the grid.
pub struct DemoLayer<'a> {
    pub grid: &'a Gridworld,
    /// Paint every open cell and terminal over the grid first (the
    /// demonstrations board: the paths on a plain ground).
    pub opaque: bool,
    /// Paint the terminals with their reward over the grid (where the grid
    /// view would print a count).
    pub terminals: bool,
    /// Demonstrated moves with their counts.
    pub edges: &'a [PathEdge],
    /// The cells of the path being recorded.
    pub current: &'a [(usize, usize)],
    /// The cells of a walk shown so far, and its colour.
    pub walk: &'a [(usize, usize)],
    pub walk_colour: &'a str,
    /// The agent's cell.
    pub agent: Option<(usize, usize)>,
    /// The start cell (ringed).
    pub start: Option<(usize, usize)>,
    /// Cells hatched as "no demonstration here" (row-major; empty: none).
    pub unseen: &'a [bool],
}

/// The centre of cell (row, col) and its size.
fn centre(g: &Gridworld, w: f64, h: f64, (row, col): (usize, usize)) -> (f64, f64, f64) {
    let (x, y, s) = cell_rect(g.rows(), g.cols(), w, h, row, col);
    (x + s / 2.0, y + s / 2.0, s)
}

/// Draws the layer filling the canvas (sized like the grid's canvas, so the
/// cells line up with [`cell_rect`]).
pub fn draw_demo_layer(canvas: &HtmlCanvasElement, layer: &DemoLayer) -> Result<(), DrawError> {
    let (ctx, w, h) = prepare(canvas)?;
    ctx.clear_rect(0.0, 0.0, w, h);
    let g = layer.grid;
    if g.rows() == 0 || g.cols() == 0 {
        return Ok(());
    }
    let (_, _, s) = cell_rect(g.rows(), g.cols(), w, h, 0, 0);
    if s < 2.0 {
        return Ok(());
    }
    ctx.set_text_align("center");
    ctx.set_text_baseline("middle");
    if layer.opaque || layer.terminals {
        paint_ground(&ctx, g, w, h, s, layer.opaque)?;
    }
    for (i, _) in layer.unseen.iter().enumerate().filter(|(_, &u)| u) {
        if i < g.cells().len() {
            hatch(&ctx, g, w, h, g.position(i))?;
        }
    }
    draw_edges(&ctx, g, w, h, s, layer.edges)?;
    if let Some(start) = layer.start {
        let (x, y, s) = cell_rect(g.rows(), g.cols(), w, h, start.0, start.1);
        let width = (s * 0.07).clamp(2.0, 6.0);
        ctx.set_stroke_style_str(AGENT_COLOUR);
        ctx.set_line_width(width);
        let dash = js_sys::Array::new();
        dash.push(&(width * 2.0).into());
        dash.push(&(width * 1.2).into());
        ctx.set_line_dash(&dash)?;
        ctx.stroke_rect(
            x + width / 2.0,
            y + width / 2.0,
            (s - width).max(0.0),
            (s - width).max(0.0),
        );
        ctx.set_line_dash(&js_sys::Array::new())?;
    }
    polyline(&ctx, g, w, h, layer.walk, layer.walk_colour, 0.09, 0.06)?;
    polyline(&ctx, g, w, h, layer.current, AGENT_COLOUR, 0.08, 0.0)?;
    let at = layer.agent.or_else(|| layer.walk.last().copied());
    if let Some(cell) = at {
        let colour = if layer.agent.is_some() {
            AGENT_COLOUR
        } else {
            layer.walk_colour
        };
        let (cx, cy, s) = centre(g, w, h, cell);
        ctx.begin_path();
        ctx.arc(cx, cy, (s * 0.16).max(1.0), 0.0, std::f64::consts::TAU)?;
        ctx.set_fill_style_str(colour);
        ctx.fill();
        ctx.set_stroke_style_str("#ffffff");
        ctx.set_line_width((s * 0.04).max(1.5));
        ctx.stroke();
    }
    Ok(())
}

/// Terminals in their reward's colour with the reward, and (`open`) the
/// open cells plain.
fn paint_ground(
    ctx: &CanvasRenderingContext2d,
    g: &Gridworld,
    w: f64,
    h: f64,
    s: f64,
    open: bool,
) -> Result<(), DrawError> {
    let rewards: Vec<f64> = g
        .cells()
        .iter()
        .filter_map(|c| match c {
            Cell::Terminal(r) | Cell::Reward(r) => Some(*r),
            _ => None,
        })
        .collect();
    let scale = palette::scale(rewards.iter().copied());
    let font = format!("700 {}px system-ui, sans-serif", (s * 0.26).clamp(7.0, 40.0).round());
    let badge = format!("700 {}px system-ui, sans-serif", (s * 0.15).clamp(6.0, 24.0).round());
    for i in 0..g.cells().len() {
        let (r, c) = g.position(i);
        let (x, y, size) = cell_rect(g.rows(), g.cols(), w, h, r, c);
        match g.cells()[i] {
            Cell::Wall => {}
            Cell::Terminal(reward) => {
                ctx.set_fill_style_str(&palette::fill(reward, scale));
                ctx.fill_rect(x, y, size, size);
                if size >= 14.0 {
                    let light = palette::light_text(reward, scale);
                    ctx.set_fill_style_str(if light { "#ffffff" } else { "#1d1d1f" });
                    ctx.set_font(&font);
                    ctx.fill_text(&signed(reward), x + size / 2.0, y + size / 2.0)?;
                }
            }
            _ if !open => {}
            cell => {
                ctx.set_fill_style_str("#fbfbf8");
                ctx.fill_rect(x, y, size, size);
                if size >= 24.0 {
                    ctx.set_fill_style_str("#5b5b60");
                    ctx.set_font(&badge);
                    match cell {
                        Cell::Start => {
                            ctx.set_text_align("left");
                            ctx.fill_text("S", x + size * 0.07, y + size * 0.14)?;
                            ctx.set_text_align("center");
                        }
                        Cell::Reward(reward) => {
                            ctx.set_text_align("right");
                            ctx.fill_text(&format!("r {}", signed(reward)), x + size * 0.93, y + size * 0.14)?;
                            ctx.set_text_align("center");
                        }
                        _ => {}
                    }
                }
            }
        }
    }
    Ok(())
}

/// "+1", "−1", "0.5" with a real minus sign.
fn signed(v: f64) -> String {
    let text = crate::number::short(v.abs());
    if v > 0.0 {
        format!("+{text}")
    } else if v < 0.0 {
        format!("−{text}")
    } else {
        text
    }
}

/// A cell no demonstration passed: grey, hatched, with a "?".
fn hatch(
    ctx: &CanvasRenderingContext2d,
    g: &Gridworld,
    w: f64,
    h: f64,
    (r, c): (usize, usize),
) -> Result<(), DrawError> {
    let (x, y, s) = cell_rect(g.rows(), g.cols(), w, h, r, c);
    if s <= 0.0 {
        return Ok(());
    }
    ctx.set_fill_style_str("#e6e5df");
    ctx.fill_rect(x, y, s, s);
    ctx.save();
    ctx.begin_path();
    ctx.rect(x, y, s, s);
    ctx.clip();
    ctx.set_stroke_style_str("#a9a79e");
    ctx.set_line_width((s * 0.03).max(1.0));
    ctx.begin_path();
    let step = (s / 5.0).max(4.0);
    let mut k = -s;
    while k < s {
        ctx.move_to(x + k, y + s);
        ctx.line_to(x + k + s, y);
        k += step;
    }
    ctx.stroke();
    ctx.restore();
    if s >= 16.0 {
        ctx.set_fill_style_str("#4a4a4f");
        ctx.set_font(&format!(
            "800 {}px system-ui, sans-serif",
            (s * 0.42).clamp(8.0, 60.0).round()
        ));
        ctx.fill_text("?", x + s / 2.0, y + s / 2.0)?;
    }
    Ok(())
}

/// The demonstrated moves: a band from cell to cell as wide as its count
/// (a loop where the agent stayed), an arrowhead for the direction, the
/// count written at the middle; the two directions of a pair side by side.
fn draw_edges(
    ctx: &CanvasRenderingContext2d,
    g: &Gridworld,
    w: f64,
    h: f64,
    s: f64,
    edges: &[PathEdge],
) -> Result<(), DrawError> {
    let max = edges.iter().map(|e| e.count).max().unwrap_or(0).max(1) as f64;
    let width = |count: u32| (s * (0.04 + 0.16 * (count as f64 / max).sqrt())).clamp(1.0, 30.0);
    let label_font = format!("700 {}px system-ui, sans-serif", (s * 0.17).clamp(7.0, 26.0).round());
    ctx.set_line_cap("round");
    let mut labels = Vec::new();
    for e in edges {
        let (x0, y0, _) = centre(g, w, h, e.from);
        let lw = width(e.count);
        ctx.set_stroke_style_str(PATH_COLOUR);
        ctx.set_fill_style_str(PATH_COLOUR);
        ctx.set_global_alpha(0.6);
        ctx.set_line_width(lw);
        if e.from == e.to {
            // Stayed (a wall, the edge, or the noise): a loop above the centre.
            ctx.begin_path();
            ctx.arc(x0, y0 - s * 0.2, (s * 0.14).max(1.0), 0.0, std::f64::consts::TAU)?;
            ctx.stroke();
            labels.push((x0, y0 - s * 0.2, e.count));
            continue;
        }
        let (x1, y1, _) = centre(g, w, h, e.to);
        let (dx, dy) = (x1 - x0, y1 - y0);
        let len = (dx * dx + dy * dy).sqrt().max(1e-9);
        let (ux, uy) = (dx / len, dy / len);
        // To the right of the direction of travel, so the way back sits beside it.
        let (ox, oy) = (-uy * s * 0.1, ux * s * 0.1);
        ctx.begin_path();
        ctx.move_to(x0 + ox, y0 + oy);
        ctx.line_to(x1 + ox, y1 + oy);
        ctx.stroke();
        let (mx, my) = (
            (x0 + x1) / 2.0 + ox + ux * s * 0.08,
            (y0 + y1) / 2.0 + oy + uy * s * 0.08,
        );
        let head = (s * 0.12).max(lw * 0.9);
        ctx.set_global_alpha(0.9);
        ctx.begin_path();
        ctx.move_to(mx + ux * head, my + uy * head);
        ctx.line_to(
            mx - ux * head * 0.6 - uy * head * 0.8,
            my - uy * head * 0.6 + ux * head * 0.8,
        );
        ctx.line_to(
            mx - ux * head * 0.6 + uy * head * 0.8,
            my - uy * head * 0.6 - ux * head * 0.8,
        );
        ctx.fill();
        labels.push((mx - ux * s * 0.36, my - uy * s * 0.36, e.count));
    }
    ctx.set_global_alpha(1.0);
    ctx.set_line_cap("butt");
    if s >= 36.0 {
        ctx.set_font(&label_font);
        let pad = s * 0.09;
        for (x, y, count) in labels {
            let text = count.to_string();
            let half = pad * (0.9 + 0.55 * text.len() as f64);
            ctx.set_fill_style_str("rgba(255,255,255,0.92)");
            ctx.fill_rect(x - half, y - pad * 1.2, 2.0 * half, pad * 2.4);
            ctx.set_fill_style_str("#14305e");
            ctx.fill_text(&text, x, y)?;
        }
    }
    Ok(())
}

/// A path through cell centres, shifted by `offset` × the cell size.
#[allow(clippy::too_many_arguments)]
fn polyline(
    ctx: &CanvasRenderingContext2d,
    g: &Gridworld,
    w: f64,
    h: f64,
    cells: &[(usize, usize)],
    colour: &str,
    width: f64,
    offset: f64,
) -> Result<(), DrawError> {
    if cells.len() < 2 {
        return Ok(());
    }
    let (_, _, s) = cell_rect(g.rows(), g.cols(), w, h, 0, 0);
    ctx.set_stroke_style_str(colour);
    ctx.set_line_width((s * width).max(2.0));
    ctx.set_line_join("round");
    ctx.set_line_cap("round");
    ctx.begin_path();
    for (k, &cell) in cells.iter().enumerate() {
        let (x, y, _) = centre(g, w, h, cell);
        let (x, y) = (x - s * offset, y - s * offset);
        if k == 0 {
            ctx.move_to(x, y);
        } else {
            ctx.line_to(x, y);
        }
    }
    ctx.stroke();
    // A dot at every visit, so staying in place shows too.
    ctx.set_fill_style_str(colour);
    for &cell in cells {
        let (x, y, _) = centre(g, w, h, cell);
        ctx.begin_path();
        ctx.arc(
            x - s * offset,
            y - s * offset,
            (s * 0.05).max(1.5),
            0.0,
            std::f64::consts::TAU,
        )?;
        ctx.fill();
    }
    ctx.set_line_cap("butt");
    Ok(())
}

/// The learning curve of inverse RL.
pub struct ObjectiveCurve<'a> {
    /// The value after each iteration (MaxEnt's log-likelihood of the
    /// demonstrated actions, the projection's distance).
    pub values: &'a [f64],
    pub title: &'a str,
    pub x_label: &'a str,
}

/// The value per iteration (MaxEnt's log-likelihood of the demonstrated
/// actions, which rises towards 0; the projection's distance, falling).
pub fn draw_objective(canvas: &HtmlCanvasElement, curve: &ObjectiveCurve) -> Result<(), DrawError> {
    let Some((root, dpr)) = plot_area(canvas)? else {
        return Ok(());
    };
    let font = |px: f64| ("sans-serif", (px * dpr) as u32);
    let finite: Vec<(usize, f64)> = curve
        .values
        .iter()
        .enumerate()
        .filter(|(_, v)| v.is_finite())
        .map(|(i, &v)| (i + 1, v))
        .collect();
    let mut lo = finite.iter().map(|p| p.1).fold(f64::INFINITY, f64::min);
    let mut hi = finite.iter().map(|p| p.1).fold(f64::NEG_INFINITY, f64::max);
    if !lo.is_finite() || !hi.is_finite() {
        lo = 0.0;
        hi = 1.0;
    }
    if hi - lo < 1e-12 {
        lo -= 0.5;
        hi += 0.5;
    }
    let pad = (hi - lo) * 0.08;
    let n = finite.len().max(2);
    let (caption, caption_font) = fitted_caption(&root, curve.title, 15.0, dpr);
    let mut chart = ChartBuilder::on(&root)
        .caption(caption, caption_font)
        .margin((8.0 * dpr) as u32)
        .x_label_area_size((30.0 * dpr) as u32)
        .y_label_area_size((60.0 * dpr) as u32)
        .build_cartesian_2d(1..n, (lo - pad)..(hi + pad))
        .map_err(plot_error)?;
    chart
        .configure_mesh()
        .x_desc(curve.x_label)
        .label_style(font(12.0))
        .draw()
        .map_err(plot_error)?;
    let colour = RGBColor(123, 63, 160);
    chart
        .draw_series(LineSeries::new(
            finite.iter().copied(),
            ShapeStyle::from(&colour).stroke_width((2.5 * dpr) as u32),
        ))
        .map_err(plot_error)?;
    if finite.len() <= 60 {
        chart
            .draw_series(
                finite
                    .iter()
                    .map(|&p| Circle::new(p, (3.0 * dpr) as i32, colour.filled())),
            )
            .map_err(plot_error)?;
    }
    root.present().map_err(plot_error)?;
    Ok(())
}
