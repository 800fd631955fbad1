//! The Learn view's drawings: the return per episode with its moving average,
//! the RMS error of the learned values against the true ones per episode
//! (both plotters charts, one curve per learner), and the layer drawn over
//! the grid: the agent, its last move, and the visit counts N(s, a) as a
//! heat map.

use super::grid::cell_rect;
use super::{fitted_caption, plot_area, plot_error, prepare, DrawError, Labels};
use crate::gridworld::{Cell, Gridworld};
use crate::series::{moving_average, padded_range as bounds, thinned, window_for};
use plotters::prelude::*;
use web_sys::HtmlCanvasElement;

/// The colours of learner 1 and learner 2.
pub const COLOURS: [RGBColor; 2] = [RGBColor(36, 86, 166), RGBColor(214, 104, 16)];

/// One learner's series in a chart.
pub struct Curve<'a> {
    pub label: &'a str,
    pub values: &'a [f64],
    pub colour: RGBColor,
}

/// The return of every episode (thin, faint) and its moving average (bold),
/// one colour per learner.
/// `labels.title` names the moving average's window ([`window_for`] of the longest curve).
pub fn draw_returns(canvas: &HtmlCanvasElement, curves: &[Curve], labels: Labels) -> Result<(), DrawError> {
    let Some((root, dpr)) = plot_area(canvas)? else {
        return Ok(());
    };
    let font = |px: f64| ("sans-serif", (px * dpr) as u32);
    let n = curves.iter().map(|c| c.values.len()).max().unwrap_or(0);
    let window = window_for(n);
    let averages: Vec<Vec<f64>> = curves.iter().map(|c| moving_average(c.values, window)).collect();
    // The axis follows the averages (a few very bad episodes, e.g. falls off
    // the cliff, would otherwise flatten them), widened to most raw returns.
    let (mut lo, mut hi) = bounds(averages.iter().map(|a| a.as_slice()), false);
    for c in curves {
        let mut sorted: Vec<f64> = c.values.iter().copied().filter(|v| v.is_finite()).collect();
        if sorted.len() >= 20 {
            sorted.sort_by(|a, b| a.total_cmp(b));
            lo = lo.min(sorted[sorted.len() / 50]);
            hi = hi.max(sorted[sorted.len() - 1 - sorted.len() / 50]);
        }
    }
    let (caption, caption_font) = fitted_caption(&root, labels.title, 14.0, dpr);
    let mut chart = ChartBuilder::on(&root)
        .caption(caption, caption_font)
        .margin((8.0 * dpr) as u32)
        .x_label_area_size((28.0 * dpr) as u32)
        .y_label_area_size((52.0 * dpr) as u32)
        .build_cartesian_2d(1..n.max(2), lo..hi)
        .map_err(plot_error)?;
    chart
        .configure_mesh()
        .x_desc(labels.x)
        .label_style(font(11.0))
        .draw()
        .map_err(plot_error)?;
    let clamp = |v: f64| v.clamp(lo, hi);
    for c in curves {
        let idx = thinned(c.values.len());
        chart
            .draw_series(LineSeries::new(
                idx.iter()
                    .filter(|&&i| c.values[i].is_finite())
                    .map(|&i| (i + 1, clamp(c.values[i]))),
                ShapeStyle::from(&c.colour.mix(0.25)).stroke_width(dpr.round().max(1.0) as u32),
            ))
            .map_err(plot_error)?;
    }
    for (c, avg) in curves.iter().zip(&averages) {
        let idx = thinned(avg.len());
        let colour = c.colour;
        chart
            .draw_series(LineSeries::new(
                idx.iter().map(|&i| (i + 1, clamp(avg[i]))),
                ShapeStyle::from(&colour).stroke_width((2.5 * dpr) as u32),
            ))
            .map_err(plot_error)?
            .label(c.label)
            .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 16, y)], colour.stroke_width(3)));
    }
    if !curves.is_empty() {
        chart
            .configure_series_labels()
            .position(SeriesLabelPosition::LowerRight)
            .label_font(font(11.0))
            .background_style(WHITE.mix(0.85))
            .border_style(BLACK.mix(0.3))
            .draw()
            .map_err(plot_error)?;
    }
    root.present().map_err(plot_error)?;
    Ok(())
}

/// The RMS error of the learned values against the true ones (e.g. U*)
/// after each episode, one colour per learner.
pub fn draw_rms(canvas: &HtmlCanvasElement, curves: &[Curve], labels: Labels) -> Result<(), DrawError> {
    let Some((root, dpr)) = plot_area(canvas)? else {
        return Ok(());
    };
    let font = |px: f64| ("sans-serif", (px * dpr) as u32);
    let n = curves.iter().map(|c| c.values.len()).max().unwrap_or(0);
    let (_, hi) = bounds(curves.iter().map(|c| c.values), true);
    let (caption, caption_font) = fitted_caption(&root, labels.title, 14.0, dpr);
    let mut chart = ChartBuilder::on(&root)
        .caption(caption, caption_font)
        .margin((8.0 * dpr) as u32)
        .x_label_area_size((28.0 * dpr) as u32)
        .y_label_area_size((52.0 * dpr) as u32)
        .build_cartesian_2d(1..n.max(2), 0.0..hi)
        .map_err(plot_error)?;
    chart
        .configure_mesh()
        .x_desc(labels.x)
        .label_style(font(11.0))
        .draw()
        .map_err(plot_error)?;
    for c in curves {
        let idx = thinned(c.values.len());
        let colour = c.colour;
        chart
            .draw_series(LineSeries::new(
                idx.iter()
                    .filter(|&&i| c.values[i].is_finite())
                    .map(|&i| (i + 1, c.values[i].min(hi))),
                ShapeStyle::from(&colour).stroke_width((2.0 * dpr) as u32),
            ))
            .map_err(plot_error)?
            .label(c.label)
            .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 16, y)], colour.stroke_width(3)));
    }
    if !curves.is_empty() {
        chart
            .configure_series_labels()
            .position(SeriesLabelPosition::UpperRight)
            .label_font(font(11.0))
            .background_style(WHITE.mix(0.85))
            .border_style(BLACK.mix(0.3))
            .draw()
            .map_err(plot_error)?;
    }
    root.present().map_err(plot_error)?;
    Ok(())
}

/// What is drawn over the grid.
pub struct AgentLayer<'a> {
    pub grid: &'a Gridworld,
    /// The agent's cell.
    pub agent: Option<usize>,
    /// The cell it came from in its last step.
    pub previous: Option<usize>,
    /// N(s, a) per state, drawn as a heat map (opaque) when given.
    /// Per-action values drawn as a heat map: visit counts N(s,a) or traces e(s,a).
    pub heat: Option<&'a [[f64; 4]]>,
    /// Decimal places of the heat map's numbers (0 for counts).
    pub heat_decimals: usize,
    /// The agent's colour.
    pub colour: &'a str,
    /// Draw the agent in the middle of its cell (free when Q-triangles are
    /// shown), else in the lower right corner, clear of the value.
    pub centred: bool,
}

/// The heat-map colour of a count on a log scale up to `max`.
/// The heat map's colour of `n` (≥ 0) on a log scale up to `max`.
pub fn heat(n: f64, max: f64) -> String {
    if n <= 0.0 || !n.is_finite() {
        return "rgb(250, 250, 248)".to_string();
    }
    let t = heat_level(n, max);
    if crate::palette::scheme() == crate::palette::Scheme::BlueOrange {
        // Perceptually uniform, from light (few) to dark (many).
        let (r, g, b) = crate::palette::viridis(1.0 - t);
        return format!("rgb({r}, {g}, {b})");
    }
    let mix = |a: f64, b: f64| (a + (b - a) * t).round() as u8;
    format!("rgb({}, {}, {})", mix(232.0, 16.0), mix(240.0, 52.0), mix(252.0, 128.0))
}

/// Where `n` sits on the heat map's log scale, in [0, 1].
fn heat_level(n: f64, max: f64) -> f64 {
    let top = max.max(1e-12);
    ((1.0 + n / top * 1000.0).ln() / (1001.0_f64).ln()).clamp(0.0, 1.0)
}

/// Where the agent sits in the cell at (x, y) of size s.
fn agent_spot(x: f64, y: f64, s: f64, centred: bool) -> (f64, f64) {
    if centred {
        (x + s * 0.5, y + s * 0.5)
    } else {
        (x + s * 0.76, y + s * 0.76)
    }
}

/// Draws the layer filling the canvas (sized like the grid's canvas, so the
/// cells line up with [`cell_rect`]).
pub fn draw_agent_layer(canvas: &HtmlCanvasElement, layer: &AgentLayer) -> Result<(), DrawError> {
    let (ctx, w, h) = prepare(canvas)?;
    ctx.clear_rect(0.0, 0.0, w, h);
    let g = layer.grid;
    let (rows, cols) = (g.rows(), g.cols());
    let rect = |i: usize| {
        let (r, c) = g.position(i);
        cell_rect(rows, cols, w, h, r, c)
    };
    if let Some(visits) = layer.heat {
        let max = visits.iter().flat_map(|n| n.iter().copied()).fold(0.0, f64::max);
        ctx.set_text_align("center");
        ctx.set_text_baseline("middle");
        for i in 0..g.cells().len() {
            let (x, y, s) = rect(i);
            match g.cells()[i] {
                Cell::Wall => continue,
                Cell::Terminal(rw) => {
                    ctx.set_fill_style_str("#e4e4e0");
                    ctx.fill_rect(x, y, s, s);
                    ctx.set_fill_style_str("#1d1d1f");
                    ctx.set_font(&format!(
                        "650 {}px system-ui, sans-serif",
                        (s * 0.18).clamp(6.0, 36.0).round()
                    ));
                    ctx.fill_text(&format!("{rw:+}"), x + s / 2.0, y + s / 2.0)?;
                    continue;
                }
                _ => {}
            }
            let n = visits.get(i).copied().unwrap_or([0.0; 4]);
            let (cx, cy) = (x + s / 2.0, y + s / 2.0);
            let corners = [(x, y), (x + s, y), (x + s, y + s), (x, y + s)];
            for (a, &count) in n.iter().enumerate() {
                let ((ax, ay), (bx, by)) = (corners[a], corners[(a + 1) % 4]);
                ctx.begin_path();
                ctx.move_to(cx, cy);
                ctx.line_to(ax, ay);
                ctx.line_to(bx, by);
                ctx.close_path();
                ctx.set_fill_style_str(&heat(count, max));
                ctx.fill();
                ctx.set_stroke_style_str("rgba(46,48,53,0.4)");
                ctx.set_line_width(1.0);
                ctx.stroke();
            }
            if s >= 40.0 {
                ctx.set_font(&format!(
                    "600 {}px system-ui, sans-serif",
                    (s * 0.12).clamp(6.0, 22.0).round()
                ));
                for (a, &count) in n.iter().enumerate() {
                    let (tx, ty) = match a {
                        0 => (cx, y + s * 0.17),
                        1 => (x + s * 0.8, cy),
                        2 => (cx, y + s * 0.83),
                        _ => (x + s * 0.2, cy),
                    };
                    let dark = count > 0.0 && heat_level(count, max) > 0.55;
                    ctx.set_fill_style_str(if dark { "#ffffff" } else { "#1d1d1f" });
                    ctx.fill_text(&format!("{count:.prec$}", prec = layer.heat_decimals), tx, ty)?;
                }
            }
        }
    }
    if let (Some(from), Some(to)) = (layer.previous, layer.agent) {
        if from != to {
            let (x0, y0, s0) = rect(from);
            let (x1, y1, s1) = rect(to);
            let ((ax, ay), (bx, by)) = (
                agent_spot(x0, y0, s0, layer.centred),
                agent_spot(x1, y1, s1, layer.centred),
            );
            ctx.set_stroke_style_str(layer.colour);
            ctx.set_global_alpha(0.7);
            ctx.set_line_width((s0 * 0.05).max(2.0));
            let dash = js_sys::Array::new();
            dash.push(&(s0 * 0.08).into());
            dash.push(&(s0 * 0.06).into());
            ctx.set_line_dash(&dash)?;
            ctx.begin_path();
            ctx.move_to(ax, ay);
            ctx.line_to(bx, by);
            ctx.stroke();
            ctx.set_line_dash(&js_sys::Array::new())?;
            ctx.set_global_alpha(1.0);
        }
    }
    if let Some(i) = layer.agent {
        let (x, y, s) = rect(i);
        let (cx, cy) = agent_spot(x, y, s, layer.centred);
        ctx.begin_path();
        ctx.arc(cx, cy, s * 0.14, 0.0, std::f64::consts::TAU)?;
        ctx.set_fill_style_str(layer.colour);
        ctx.fill();
        ctx.set_stroke_style_str("#ffffff");
        ctx.set_line_width((s * 0.04).max(2.0));
        ctx.stroke();
    }
    Ok(())
}
