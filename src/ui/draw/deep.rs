//! The Deep RL view's drawings, each a pure
//! `draw_*(canvas, &picture) -> Result<(), DrawError>`: the learning curves
//! with the target-network syncs marked (plotters), the cart-pole's replay
//! memory as a scatter of (θ, θ̇) by action with the last minibatch ringed
//! (plotters), the histogram of the minibatch's TD errors (plotters), the
//! replay memory of the gridworld and Catch as a heat map over cells, the
//! learned Q of the cart-pole over (θ, θ̇), the network's layers with their
//! weights shaded by |W|, and the Catch screen with the network's choice.
//! Every text on a canvas comes in with the picture (from the catalogue).
//! Actions are told apart by shape or glyph as well as colour.

use super::{fitted_caption, plot_area, plot_error, prepare, DrawError, EpisodeAxis};
use crate::deep::pictures::{strongest_edges, Histogram, ReplayHeat, ReplayScatter};
use crate::i18n::{fmt_short, with_minus, Lang};
use crate::nn::LayerMagnitudes;
use crate::series::{padded_range, thinned, ticks_for_width, window_for};
use plotters::prelude::*;
use web_sys::{CanvasRenderingContext2d, HtmlCanvasElement};

const INK: &str = "#1d1d1f";
const MUTED: &str = "#4a4a50";
/// Push left / push right (the cart-pole's actions), as in the Cart-pole view.
pub const LEFT: RGBColor = RGBColor(36, 86, 166);
pub const RIGHT: RGBColor = RGBColor(214, 104, 16);
/// The target-network syncs' marks (opaque, so a test can find them).
pub const SYNC: RGBColor = RGBColor(120, 60, 160);
/// The series colours of the four charts.
pub const SERIES: [RGBColor; 4] = [
    RGBColor(36, 86, 166),
    RGBColor(190, 40, 30),
    RGBColor(26, 130, 70),
    RGBColor(90, 90, 96),
];
/// Most edges drawn per layer.
pub const MAX_EDGES: usize = 1500;

/// An axis label: a value within a billionth of the axis's span of 0 is 0
/// (no "5.55e−17" under the middle of a histogram).
fn tick(lang: Lang, v: f64, span: f64) -> String {
    fmt_short(lang, if v.abs() <= span.abs() * 1e-9 { 0.0 } else { v })
}

fn css(c: RGBColor, alpha: f64) -> String {
    format!("rgba({}, {}, {}, {alpha:.3})", c.0, c.1, c.2)
}

fn font(ctx: &CanvasRenderingContext2d, px: f64, bold: bool) {
    ctx.set_font(&format!(
        "{}{}px system-ui, -apple-system, 'Segoe UI', Roboto, 'DejaVu Sans', sans-serif",
        if bold { "600 " } else { "" },
        px.max(1.0).round()
    ));
}

/// An empty picture's hint ("Train to fill the replay memory"), centred
/// and wrapped to the canvas's width; returns the lines drawn.
pub fn draw_hint(canvas: &HtmlCanvasElement, hint: &str) -> Result<Vec<String>, DrawError> {
    let (ctx, w, h) = prepare(canvas)?;
    ctx.set_fill_style_str("#ffffff");
    ctx.fill_rect(0.0, 0.0, w, h);
    if w < 40.0 || h < 20.0 {
        return Ok(Vec::new());
    }
    let size = if w < 360.0 { 14.0 } else { 16.0 };
    font(&ctx, size, false);
    let room = w - 24.0;
    let mut lines: Vec<String> = Vec::new();
    for word in hint.split_whitespace() {
        let wider = match lines.last() {
            Some(line) => format!("{line} {word}"),
            None => word.to_string(),
        };
        if lines.is_empty() || ctx.measure_text(&wider)?.width() > room {
            lines.push(word.to_string());
        } else if let Some(line) = lines.last_mut() {
            *line = wider;
        }
    }
    let step = size * 1.35;
    let top = h / 2.0 - step * (lines.len() as f64 - 1.0) / 2.0;
    ctx.set_fill_style_str(MUTED);
    ctx.set_text_align("center");
    ctx.set_text_baseline("middle");
    for (k, line) in lines.iter().enumerate() {
        ctx.fill_text(line, w / 2.0, top + k as f64 * step)?;
    }
    Ok(lines)
}

/// One learning curve.
pub struct SeriesChart<'a> {
    pub title: &'a str,
    pub x_label: &'a str,
    /// One value per episode (NaN: none, skipped).
    pub values: &'a [f64],
    /// Draw the raw values faint and their moving average bold.
    pub average: bool,
    /// Episodes (1-based) with a target-network sync, drawn as marks along
    /// the bottom (with a legend entry `sync_label`).
    pub syncs: &'a [usize],
    /// The legend's name of the marks ("target sync").
    pub sync_label: &'a str,
    pub colour: RGBColor,
    /// A fixed y range (ε in [0, 1]).
    pub range: Option<(f64, f64)>,
    /// The numbers' language (decimal separator).
    pub lang: Lang,
}

/// What [`draw_series_chart`] drew.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct SeriesDrawn {
    /// The episodes labelled along the x axis (whole numbers, each once).
    pub x_ticks: Vec<usize>,
    /// Target-network sync marks drawn (one per episode with a sync).
    pub sync_marks: usize,
}

/// A value per episode, with its moving average and the syncs.
pub fn draw_series_chart(canvas: &HtmlCanvasElement, c: &SeriesChart) -> Result<SeriesDrawn, DrawError> {
    let Some((root, dpr)) = plot_area(canvas)? else {
        return Ok(SeriesDrawn::default());
    };
    let px = |v: f64| (v * dpr).round().max(1.0) as u32;
    let font = |v: f64| ("sans-serif", px(v));
    let n = c.values.len();
    let average = if c.average {
        finite_moving_average(c.values, window_for(n))
    } else {
        Vec::new()
    };
    let (lo, hi) = match c.range {
        Some(r) => r,
        None => {
            let (mut lo, mut hi) = padded_range([c.values].into_iter(), false);
            // A few extreme episodes must not flatten the rest: the range
            // covers 96 % of the values and the whole average.
            let mut sorted: Vec<f64> = c.values.iter().copied().filter(|v| v.is_finite()).collect();
            if sorted.len() >= 50 {
                sorted.sort_by(|a, b| a.total_cmp(b));
                let (a, b) = (sorted[sorted.len() / 50], sorted[sorted.len() - 1 - sorted.len() / 50]);
                let (alo, ahi) = padded_range([&average[..], &[a, b][..]].into_iter(), false);
                lo = alo;
                hi = ahi;
            }
            (lo, hi)
        }
    };
    let (caption, caption_font) = fitted_caption(&root, c.title, 16.0, dpr);
    // Whole episodes along x, each labelled once.
    let last = n.max(2);
    let x_axis = EpisodeAxis::new(1, last, ticks_for_width(root.dim_in_pixel().0 as f64 / dpr - 62.0));
    let x_ticks = x_axis.ticks();
    let mut chart = ChartBuilder::on(&root)
        .caption(caption, caption_font)
        .margin(px(8.0))
        .x_label_area_size(px(40.0))
        .y_label_area_size(px(54.0))
        .build_cartesian_2d(x_axis, lo..hi)
        .map_err(plot_error)?;
    chart
        .configure_mesh()
        .x_desc(c.x_label)
        .label_style(font(14.0))
        .x_label_formatter(&|v| format!("{v:.0}"))
        .y_label_formatter(&|v| tick(c.lang, *v, hi - lo))
        .light_line_style(WHITE.mix(0.0))
        .draw()
        .map_err(plot_error)?;
    // The syncs: opaque marks over the bottom fifth (the hint under the
    // charts and the legend say what they are), one per episode.
    let mut syncs: Vec<usize> = c.syncs.iter().copied().filter(|&e| e >= 1 && e <= last).collect();
    syncs.dedup();
    if !syncs.is_empty() {
        let style = ShapeStyle::from(&SYNC).stroke_width(px(2.0));
        chart
            .draw_series(
                syncs
                    .iter()
                    .map(|&e| PathElement::new(vec![(e as f64, lo), (e as f64, lo + (hi - lo) * 0.2)], style)),
            )
            .map_err(plot_error)?
            .label(c.sync_label)
            .legend(move |(x, y)| PathElement::new(vec![(x + 8, y - 6), (x + 8, y + 6)], style));
    }
    let clamp = |v: f64| v.clamp(lo, hi);
    let idx = thinned(n);
    let raw_style = if c.average {
        ShapeStyle::from(&c.colour.mix(0.3)).stroke_width(px(1.0))
    } else {
        ShapeStyle::from(&c.colour).stroke_width(px(2.0))
    };
    // Gaps (NaN) split the line.
    let mut run: Vec<(f64, f64)> = Vec::new();
    let mut runs: Vec<Vec<(f64, f64)>> = Vec::new();
    for &i in &idx {
        let v = c.values[i];
        if v.is_finite() {
            run.push(((i + 1) as f64, clamp(v)));
        } else if !run.is_empty() {
            runs.push(std::mem::take(&mut run));
        }
    }
    runs.push(run);
    for r in runs.into_iter().filter(|r| !r.is_empty()) {
        chart.draw_series(LineSeries::new(r, raw_style)).map_err(plot_error)?;
    }
    if c.average && !average.is_empty() {
        chart
            .draw_series(LineSeries::new(
                thinned(average.len())
                    .into_iter()
                    .filter(|&i| average[i].is_finite())
                    .map(|i| ((i + 1) as f64, clamp(average[i]))),
                ShapeStyle::from(&c.colour).stroke_width(px(3.0)),
            ))
            .map_err(plot_error)?;
    }
    if !syncs.is_empty() {
        chart
            .configure_series_labels()
            .position(SeriesLabelPosition::UpperRight)
            .label_font(font(12.0))
            .background_style(WHITE.mix(0.85))
            .border_style(BLACK.mix(0.3))
            .draw()
            .map_err(plot_error)?;
    }
    root.present().map_err(plot_error)?;
    Ok(SeriesDrawn {
        x_ticks,
        sync_marks: syncs.len(),
    })
}

/// The trailing moving average over the finite values of each window (NaN
/// where a window has none: an episode without gradient steps has no loss).
fn finite_moving_average(values: &[f64], window: usize) -> Vec<f64> {
    let w = window.max(1);
    let (mut sum, mut count) = (0.0, 0usize);
    let mut out = Vec::with_capacity(values.len());
    for (i, &v) in values.iter().enumerate() {
        if v.is_finite() {
            sum += v;
            count += 1;
        }
        if i >= w && values[i - w].is_finite() {
            sum -= values[i - w];
            count -= 1;
        }
        out.push(if count > 0 { sum / count as f64 } else { f64::NAN });
    }
    out
}

/// The cart-pole's replay memory.
pub struct ScatterPicture<'a> {
    pub scatter: &'a ReplayScatter,
    /// The axes' half ranges: θ (rad) and θ̇ (rad/s).
    pub theta_limit: f64,
    pub theta_dot_limit: f64,
    pub title: &'a str,
    pub x_label: &'a str,
    pub y_label: &'a str,
    pub left_label: &'a str,
    pub right_label: &'a str,
    pub batch_label: &'a str,
    pub lang: Lang,
}

/// Stored (θ, θ̇) by action — left: circles, right: triangles — with the
/// last minibatch ringed in black; θ in degrees.
pub fn draw_replay_scatter(canvas: &HtmlCanvasElement, p: &ScatterPicture) -> Result<(), DrawError> {
    let Some((root, dpr)) = plot_area(canvas)? else {
        return Ok(());
    };
    let px = |v: f64| (v * dpr).round().max(1.0) as u32;
    let font = |v: f64| ("sans-serif", px(v));
    let deg = 180.0 / std::f64::consts::PI;
    let tl = (p.theta_limit.abs() * deg).max(1e-6) * 1.05;
    let dl = p.theta_dot_limit.abs().max(1e-6);
    let s = p.scatter;
    let (caption, caption_font) = fitted_caption(&root, p.title, 16.0, dpr);
    let mut chart = ChartBuilder::on(&root)
        .caption(caption, caption_font)
        .margin(px(8.0))
        .x_label_area_size(px(40.0))
        .y_label_area_size(px(52.0))
        .build_cartesian_2d(-tl..tl, -dl..dl)
        .map_err(plot_error)?;
    chart
        .configure_mesh()
        .x_desc(p.x_label)
        .y_desc(p.y_label)
        .label_style(font(14.0))
        .x_label_formatter(&|v| with_minus(&format!("{v:.0}")))
        .y_label_formatter(&|v| tick(p.lang, *v, 2.0 * dl))
        .light_line_style(WHITE.mix(0.0))
        .draw()
        .map_err(plot_error)?;
    let clamp = |t: f64, d: f64| ((t * deg).clamp(-tl, tl), d.clamp(-dl, dl));
    let r = (2.2 * dpr).round().max(1.0) as i32;
    let points = |a: usize| {
        s.theta
            .iter()
            .zip(&s.theta_dot)
            .zip(&s.action)
            .filter(move |(_, &act)| act == a)
            .map(move |((&t, &d), _)| clamp(t, d))
    };
    chart
        .draw_series(points(0).map(|q| Circle::new(q, r, LEFT.mix(0.55).filled())))
        .map_err(plot_error)?
        .label(p.left_label)
        .legend(move |(x, y)| Circle::new((x + 8, y), 5, LEFT.filled()));
    chart
        .draw_series(points(1).map(|q| TriangleMarker::new(q, r + 1, RIGHT.mix(0.6).filled())))
        .map_err(plot_error)?
        .label(p.right_label)
        .legend(move |(x, y)| TriangleMarker::new((x + 8, y), 6, RIGHT.filled()));
    let ring = ShapeStyle::from(&BLACK).stroke_width(px(2.0));
    chart
        .draw_series(
            s.batch_theta
                .iter()
                .zip(&s.batch_theta_dot)
                .map(|(&t, &d)| Circle::new(clamp(t, d), r + px(3.0) as i32, ring)),
        )
        .map_err(plot_error)?
        .label(p.batch_label)
        .legend(move |(x, y)| Circle::new((x + 8, y), 6, BLACK.stroke_width(2)));
    chart
        .configure_series_labels()
        .position(SeriesLabelPosition::UpperRight)
        .label_font(font(13.0))
        .background_style(WHITE.mix(0.85))
        .border_style(BLACK.mix(0.3))
        .draw()
        .map_err(plot_error)?;
    root.present().map_err(plot_error)?;
    Ok(())
}

/// A histogram with its title and axis label.
pub struct HistogramPicture<'a> {
    pub histogram: &'a Histogram,
    pub title: &'a str,
    pub x_label: &'a str,
    pub lang: Lang,
}

/// Bars of counts over [lo, hi], and a line at 0.
pub fn draw_histogram(canvas: &HtmlCanvasElement, p: &HistogramPicture) -> Result<(), DrawError> {
    let Some((root, dpr)) = plot_area(canvas)? else {
        return Ok(());
    };
    let px = |v: f64| (v * dpr).round().max(1.0) as u32;
    let font = |v: f64| ("sans-serif", px(v));
    let h = p.histogram;
    let (lo, hi) = if h.hi > h.lo { (h.lo, h.hi) } else { (-1.0, 1.0) };
    let top = h.counts.iter().copied().max().unwrap_or(0).max(1) as f64 * 1.1;
    let (caption, caption_font) = fitted_caption(&root, p.title, 16.0, dpr);
    let mut chart = ChartBuilder::on(&root)
        .caption(caption, caption_font)
        .margin(px(8.0))
        .x_label_area_size(px(40.0))
        .y_label_area_size(px(40.0))
        .build_cartesian_2d(lo..hi, 0.0..top)
        .map_err(plot_error)?;
    chart
        .configure_mesh()
        .x_desc(p.x_label)
        .label_style(font(14.0))
        .x_labels(7)
        .x_label_formatter(&|v| tick(p.lang, *v, hi - lo))
        .y_label_formatter(&|v| format!("{v:.0}"))
        .light_line_style(WHITE.mix(0.0))
        .draw()
        .map_err(plot_error)?;
    let bins = h.counts.len().max(1);
    let width = (hi - lo) / bins as f64;
    chart
        .draw_series(h.counts.iter().enumerate().map(|(k, &n)| {
            let x0 = lo + k as f64 * width;
            let colour = if x0 + width / 2.0 < 0.0 { SERIES[1] } else { SERIES[0] };
            Rectangle::new(
                [(x0 + width * 0.06, 0.0), (x0 + width * 0.94, n as f64)],
                colour.mix(0.8).filled(),
            )
        }))
        .map_err(plot_error)?;
    chart
        .draw_series(std::iter::once(PathElement::new(
            vec![(0.0, 0.0), (0.0, top)],
            ShapeStyle::from(&BLACK.mix(0.6)).stroke_width(px(1.5)),
        )))
        .map_err(plot_error)?;
    root.present().map_err(plot_error)?;
    Ok(())
}

/// The replay memory of the gridworld or Catch as counts per cell.
pub struct HeatPicture<'a> {
    pub heat: &'a ReplayHeat,
    /// Cells that hold nothing by construction (walls), drawn dark.
    pub walls: &'a [bool],
    pub title: &'a str,
}

/// Cells shaded by their count (log scale), with the count written where it
/// fits, and the last minibatch's cells outlined with its count.
pub fn draw_replay_heat(canvas: &HtmlCanvasElement, p: &HeatPicture) -> Result<(), DrawError> {
    let (ctx, w, h) = prepare(canvas)?;
    ctx.set_fill_style_str("#ffffff");
    ctx.fill_rect(0.0, 0.0, w, h);
    let heat = p.heat;
    let (rows, cols) = (heat.rows.max(1), heat.cols.max(1));
    let title_h = 28.0_f64.min(h * 0.2);
    font(&ctx, 15.0, true);
    ctx.set_fill_style_str(INK);
    ctx.set_text_align("center");
    ctx.set_text_baseline("middle");
    ctx.fill_text(p.title, w / 2.0, title_h / 2.0)?;
    let s = ((w - 16.0) / cols as f64)
        .min((h - title_h - 8.0) / rows as f64)
        .max(0.0);
    let (x0, y0) = ((w - s * cols as f64) / 2.0, title_h + 4.0);
    let max = heat.counts.iter().copied().fold(0.0, f64::max).max(1.0);
    for r in 0..rows {
        for c in 0..cols {
            let i = r * cols + c;
            let (x, y) = (x0 + c as f64 * s, y0 + r as f64 * s);
            if p.walls.get(i).copied().unwrap_or(false) {
                ctx.set_fill_style_str("#2e3035");
                ctx.fill_rect(x, y, s, s);
                continue;
            }
            let n = heat.counts.get(i).copied().unwrap_or(0.0);
            let level = if n > 0.0 {
                (1.0 + n).ln() / (1.0 + max).ln()
            } else {
                0.0
            };
            let mix = |a: f64, b: f64| (a + (b - a) * level).round();
            ctx.set_fill_style_str(&format!(
                "rgb({}, {}, {})",
                mix(244.0, 16.0),
                mix(246.0, 52.0),
                mix(250.0, 128.0)
            ));
            ctx.fill_rect(x, y, s, s);
            ctx.set_stroke_style_str("rgba(46, 48, 53, 0.25)");
            ctx.set_line_width(1.0);
            ctx.stroke_rect(x, y, s, s);
            if s >= 34.0 && n > 0.0 {
                font(&ctx, (s * 0.26).clamp(9.0, 18.0), false);
                ctx.set_fill_style_str(if level > 0.55 { "#ffffff" } else { INK });
                ctx.fill_text(&format!("{n:.0}"), x + s / 2.0, y + s * 0.42)?;
            }
            let b = heat.batch.get(i).copied().unwrap_or(0.0);
            if b > 0.0 {
                let lw = (s * 0.08).clamp(1.5, 4.0);
                ctx.set_stroke_style_str(&css(RIGHT, 1.0));
                ctx.set_line_width(lw);
                ctx.stroke_rect(x + lw / 2.0, y + lw / 2.0, (s - lw).max(0.0), (s - lw).max(0.0));
                if s >= 34.0 {
                    font(&ctx, (s * 0.2).clamp(8.0, 15.0), true);
                    ctx.set_fill_style_str(if level > 0.55 { "#ffd9b0" } else { "#8a3d00" });
                    ctx.fill_text(&format!("×{b:.0}"), x + s / 2.0, y + s * 0.74)?;
                }
            }
        }
    }
    Ok(())
}

/// The cart-pole's learned Q (or π) over (θ, θ̇) at x = ẋ = 0.
pub struct PhaseDrawing<'a> {
    /// θ of each column (rad, ascending) and θ̇ of each row (descending).
    pub thetas: &'a [f64],
    pub theta_dots: &'a [f64],
    /// The greedy action per cell (0 left, 1 right).
    pub greedy: &'a [usize],
    /// max_a Q per cell (DQN), or π(right) (REINFORCE: `probability`).
    pub values: &'a [f64],
    pub probability: bool,
    /// The watched state (θ, θ̇), ringed when inside the picture.
    pub current: Option<(f64, f64)>,
    pub greedy_title: &'a str,
    pub value_title: &'a str,
    pub x_label: &'a str,
    pub y_label: &'a str,
    pub lang: Lang,
}

/// Two panels: the greedy action (blue with ← / orange with →) and max Q
/// (or π(right)) as a heat map with its scale; side by side, or one above
/// the other in a narrow canvas.
pub fn draw_phase(canvas: &HtmlCanvasElement, p: &PhaseDrawing) -> Result<(), DrawError> {
    let (ctx, w, h) = prepare(canvas)?;
    ctx.set_fill_style_str("#ffffff");
    ctx.fill_rect(0.0, 0.0, w, h);
    let (nx, ny) = (p.thetas.len(), p.theta_dots.len());
    if nx == 0 || ny == 0 || p.greedy.len() < nx * ny || p.values.len() < nx * ny {
        return Ok(());
    }
    let stacked = w < 560.0;
    let (pw, ph) = if stacked { (w, h / 2.0) } else { (w / 2.0, h) };
    let finite = p.values.iter().copied().filter(|v| v.is_finite());
    let (lo, hi) = if p.probability {
        (0.0, 1.0)
    } else {
        let lo = finite.clone().fold(f64::INFINITY, f64::min);
        let hi = finite.fold(f64::NEG_INFINITY, f64::max);
        if lo.is_finite() && hi > lo {
            (lo, hi)
        } else {
            (lo.min(0.0), lo.max(0.0) + 1.0)
        }
    };
    for panel in 0..2 {
        let (ox, oy) = if stacked {
            (0.0, panel as f64 * ph)
        } else {
            (panel as f64 * pw, 0.0)
        };
        let (ml, mr, mt, mb) = (52.0, if panel == 1 { 54.0 } else { 12.0 }, 30.0, 40.0);
        let (gw, gh) = ((pw - ml - mr).max(0.0), (ph - mt - mb).max(0.0));
        let (cw, ch) = (gw / nx as f64, gh / ny as f64);
        let (gx, gy) = (ox + ml, oy + mt);
        // The title over its panel, smaller when a language's words are wider than it.
        let title = if panel == 0 { p.greedy_title } else { p.value_title };
        font(&ctx, 15.0, true);
        let wide = ctx.measure_text(title)?.width();
        if wide > pw - 8.0 && wide > 0.0 {
            font(&ctx, (15.0 * (pw - 8.0) / wide).max(10.0), true);
        }
        ctx.set_fill_style_str(INK);
        ctx.set_text_align("center");
        ctx.set_text_baseline("middle");
        ctx.fill_text(title, ox + pw / 2.0, oy + 15.0)?;
        for r in 0..ny {
            for c in 0..nx {
                let i = r * nx + c;
                let colour = if panel == 0 {
                    css(if p.greedy[i] == 1 { RIGHT } else { LEFT }, 0.75)
                } else {
                    heat_colour((p.values[i] - lo) / (hi - lo))
                };
                ctx.set_fill_style_str(&colour);
                // Overlap by half a pixel: no seams between cells.
                ctx.fill_rect(gx + c as f64 * cw, gy + r as f64 * ch, cw + 0.5, ch + 0.5);
            }
        }
        if panel == 0 {
            // Arrows on a coarse lattice: the action is read without colour.
            let step = ((nx as f64 / 8.0).round() as usize).max(1);
            font(&ctx, (cw * step as f64 * 0.55).clamp(9.0, 22.0), true);
            ctx.set_fill_style_str("#ffffff");
            for r in (step / 2..ny).step_by(step) {
                for c in (step / 2..nx).step_by(step) {
                    let glyph = if p.greedy[r * nx + c] == 1 { "→" } else { "←" };
                    ctx.fill_text(glyph, gx + (c as f64 + 0.5) * cw, gy + (r as f64 + 0.5) * ch)?;
                }
            }
        } else {
            // The scale, with its ends.
            let (bx, bw) = (gx + gw + 10.0, 12.0);
            for k in 0..64 {
                let t = 1.0 - k as f64 / 63.0;
                ctx.set_fill_style_str(&heat_colour(t));
                ctx.fill_rect(bx, gy + gh * k as f64 / 64.0, bw, gh / 64.0 + 0.5);
            }
            font(&ctx, 12.0, false);
            ctx.set_fill_style_str(INK);
            ctx.set_text_align("left");
            ctx.fill_text(&fmt_short(p.lang, round2(hi)), bx - 2.0, gy - 8.0)?;
            ctx.fill_text(&fmt_short(p.lang, round2(lo)), bx - 2.0, gy + gh + 10.0)?;
            ctx.set_text_align("center");
        }
        // Axes: θ in degrees under, θ̇ at the side, 0 lines.
        ctx.set_stroke_style_str("rgba(255, 255, 255, 0.8)");
        ctx.set_line_width(1.5);
        let x_of = |t: f64| {
            let (a, b) = (p.thetas[0], p.thetas[nx - 1]);
            gx + if b > a {
                (t - a) / (b - a) * (gw - cw) + cw / 2.0
            } else {
                gw / 2.0
            }
        };
        let y_of = |d: f64| {
            let (a, b) = (p.theta_dots[0], p.theta_dots[ny - 1]);
            gy + if a > b {
                (a - d) / (a - b) * (gh - ch) + ch / 2.0
            } else {
                gh / 2.0
            }
        };
        ctx.begin_path();
        ctx.move_to(x_of(0.0), gy);
        ctx.line_to(x_of(0.0), gy + gh);
        ctx.move_to(gx, y_of(0.0));
        ctx.line_to(gx + gw, y_of(0.0));
        ctx.stroke();
        font(&ctx, 13.0, false);
        ctx.set_fill_style_str(MUTED);
        let deg = 180.0 / std::f64::consts::PI;
        for t in [p.thetas[0], 0.0, p.thetas[nx - 1]] {
            ctx.fill_text(&with_minus(&format!("{:.0}", t * deg)), x_of(t), gy + gh + 12.0)?;
        }
        ctx.fill_text(p.x_label, gx + gw / 2.0, gy + gh + 30.0)?;
        ctx.set_text_align("right");
        for d in [p.theta_dots[0], 0.0, p.theta_dots[ny - 1]] {
            ctx.fill_text(&fmt_short(p.lang, round2(d)), gx - 6.0, y_of(d))?;
        }
        ctx.save();
        ctx.translate(ox + 12.0, gy + gh / 2.0)?;
        ctx.rotate(-std::f64::consts::FRAC_PI_2)?;
        ctx.set_text_align("center");
        ctx.fill_text(p.y_label, 0.0, 0.0)?;
        ctx.restore();
        ctx.set_text_align("center");
        if let Some((t, d)) = p.current {
            let (a, b) = (p.thetas[0], p.thetas[nx - 1]);
            let (c0, c1) = (p.theta_dots[ny - 1], p.theta_dots[0]);
            if (a..=b).contains(&t) && (c0..=c1).contains(&d) {
                ctx.begin_path();
                ctx.arc(x_of(t), y_of(d), 7.0, 0.0, std::f64::consts::TAU)?;
                ctx.set_stroke_style_str("#000000");
                ctx.set_line_width(3.0);
                ctx.stroke();
                ctx.begin_path();
                ctx.arc(x_of(t), y_of(d), 7.0, 0.0, std::f64::consts::TAU)?;
                ctx.set_stroke_style_str("#ffe14d");
                ctx.set_line_width(1.5);
                ctx.stroke();
            }
        }
    }
    Ok(())
}

fn round2(v: f64) -> f64 {
    (v * 100.0).round() / 100.0
}

/// A perceptually ordered scale from dark purple (0) to yellow (1): viridis.
fn heat_colour(t: f64) -> String {
    let (r, g, b) = crate::palette::viridis(t);
    format!("rgb({r}, {g}, {b})")
}

/// The network: its layers' units as columns of dots, the largest weights
/// as lines shaded by |W| / max |W| of their layer.
pub struct NetworkDrawing<'a> {
    pub layers: &'a [LayerMagnitudes],
    /// Under each column (inputs first): what it is.
    pub column_labels: &'a [String],
}

/// Draws the network filling the canvas.
pub fn draw_network(canvas: &HtmlCanvasElement, p: &NetworkDrawing) -> Result<(), DrawError> {
    let (ctx, w, h) = prepare(canvas)?;
    ctx.set_fill_style_str("#ffffff");
    ctx.fill_rect(0.0, 0.0, w, h);
    if p.layers.is_empty() {
        return Ok(());
    }
    let mut sizes = vec![p.layers[0].inputs];
    sizes.extend(p.layers.iter().map(|l| l.outputs));
    let columns = sizes.len();
    let (mt, mb, mx) = (14.0, 44.0, 40.0);
    let gh = (h - mt - mb).max(0.0);
    let x_of = |k: usize| mx + (w - 2.0 * mx).max(0.0) * k as f64 / (columns - 1).max(1) as f64;
    let y_of = |k: usize, j: usize| {
        let n = sizes[k].max(1);
        let spacing = gh / n as f64;
        mt + spacing * (j as f64 + 0.5)
    };
    // Edges, in buckets of shade (one path each), faintest first.
    const BUCKETS: usize = 8;
    for (l, layer) in p.layers.iter().enumerate() {
        let edges = strongest_edges(layer, MAX_EDGES);
        let mut paths: Vec<Vec<(f64, f64, f64, f64)>> = vec![Vec::new(); BUCKETS];
        for e in &edges {
            let b = ((e.level * BUCKETS as f64).floor() as usize).min(BUCKETS - 1);
            paths[b].push((x_of(l), y_of(l, e.input), x_of(l + 1), y_of(l + 1, e.output)));
        }
        for (b, lines) in paths.iter().enumerate() {
            if lines.is_empty() {
                continue;
            }
            let level = (b as f64 + 0.5) / BUCKETS as f64;
            ctx.set_stroke_style_str(&format!("rgba(20, 40, 90, {:.3})", 0.04 + 0.86 * level * level));
            ctx.set_line_width(0.6 + 1.8 * level);
            ctx.begin_path();
            for &(x1, y1, x2, y2) in lines {
                ctx.move_to(x1, y1);
                ctx.line_to(x2, y2);
            }
            ctx.stroke();
        }
    }
    // Units.
    for (k, &n) in sizes.iter().enumerate() {
        let spacing = gh / n.max(1) as f64;
        let r = (spacing * 0.42).clamp(0.8, 6.0);
        ctx.set_fill_style_str(if k == 0 || k == columns - 1 {
            "#c8892b"
        } else {
            "#2e3035"
        });
        ctx.begin_path();
        for j in 0..n {
            let (x, y) = (x_of(k), y_of(k, j));
            ctx.move_to(x + r, y);
            ctx.arc(x, y, r, 0.0, std::f64::consts::TAU)?;
        }
        ctx.fill();
        if let Some(label) = p.column_labels.get(k) {
            font(&ctx, 14.0, true);
            ctx.set_fill_style_str(INK);
            ctx.set_text_align(if k == 0 {
                "left"
            } else if k == columns - 1 {
                "right"
            } else {
                "center"
            });
            ctx.set_text_baseline("middle");
            let x = if k == 0 {
                4.0
            } else if k == columns - 1 {
                w - 4.0
            } else {
                x_of(k)
            };
            ctx.fill_text(label, x, h - mb / 2.0)?;
        }
    }
    Ok(())
}

/// Catch's screen, the network's choice and its outputs.
pub struct CatchDrawing<'a> {
    pub rows: usize,
    pub cols: usize,
    pub ball: (usize, usize),
    pub paddle_col: usize,
    /// Q or π per action (left, stay, right).
    pub outputs: Option<&'a [f64]>,
    pub chosen: Option<usize>,
    pub action_labels: &'a [String],
    /// The outputs as written (in the user's language).
    pub value_labels: &'a [String],
    pub outputs_title: &'a str,
}

/// The screen on the left (ball, paddle, an arrow for the chosen move), the
/// outputs as bars on the right with their values, the chosen one marked.
pub fn draw_catch(canvas: &HtmlCanvasElement, p: &CatchDrawing) -> Result<(), DrawError> {
    let (ctx, w, h) = prepare(canvas)?;
    ctx.set_fill_style_str("#ffffff");
    ctx.fill_rect(0.0, 0.0, w, h);
    let (rows, cols) = (p.rows.max(1), p.cols.max(1));
    let screen_w = w * 0.48;
    let s = ((screen_w - 12.0) / cols as f64).min((h - 40.0) / rows as f64).max(0.0);
    let (x0, y0) = (8.0 + (screen_w - 12.0 - s * cols as f64).max(0.0) / 2.0, 8.0);
    ctx.set_fill_style_str("#10131a");
    ctx.fill_rect(x0, y0, s * cols as f64, s * rows as f64);
    ctx.set_stroke_style_str("rgba(255, 255, 255, 0.12)");
    ctx.set_line_width(1.0);
    for r in 0..rows {
        for c in 0..cols {
            ctx.stroke_rect(x0 + c as f64 * s, y0 + r as f64 * s, s, s);
        }
    }
    let (br, bc) = p.ball;
    ctx.set_fill_style_str("#ffb000");
    ctx.begin_path();
    ctx.arc(
        x0 + (bc as f64 + 0.5) * s,
        y0 + (br.min(rows - 1) as f64 + 0.5) * s,
        (s * 0.36).max(0.5),
        0.0,
        std::f64::consts::TAU,
    )?;
    ctx.fill();
    ctx.set_fill_style_str("#e8eef9");
    let pad_y = y0 + (rows - 1) as f64 * s;
    ctx.fill_rect(
        x0 + p.paddle_col.min(cols - 1) as f64 * s + s * 0.06,
        pad_y + s * 0.55,
        s * 0.88,
        s * 0.35,
    );
    if let Some(a) = p.chosen {
        let glyph = match a {
            0 => "←",
            1 => "•",
            _ => "→",
        };
        font(&ctx, (s * 0.9).clamp(10.0, 40.0), true);
        ctx.set_fill_style_str(INK);
        ctx.set_text_align("center");
        ctx.set_text_baseline("middle");
        ctx.fill_text(
            glyph,
            x0 + (p.paddle_col.min(cols - 1) as f64 + 0.5) * s,
            (y0 + rows as f64 * s + 18.0).min(h - 10.0),
        )?;
    }
    // The outputs.
    let Some(outputs) = p.outputs.filter(|o| !o.is_empty()) else {
        return Ok(());
    };
    let (bx, bw) = (screen_w + 10.0, (w - screen_w - 20.0).max(0.0));
    font(&ctx, 15.0, true);
    ctx.set_fill_style_str(INK);
    ctx.set_text_align("left");
    ctx.set_text_baseline("middle");
    ctx.fill_text(p.outputs_title, bx, 18.0)?;
    // The bars span [min(0, lo), max(0, hi)], with room for the numbers.
    let finite = outputs.iter().copied().filter(|v| v.is_finite());
    let lo = finite.clone().fold(0.0_f64, f64::min);
    let hi = finite.fold(0.0_f64, f64::max);
    let span = (hi - lo).max(1e-9);
    let row_h = ((h - 48.0) / outputs.len() as f64).clamp(0.0, 60.0);
    let label_w = 64.0_f64.min(bw * 0.4);
    let room = 56.0_f64.min(bw * 0.25);
    let plot_w = (bw - label_w - room * if lo < 0.0 { 2.0 } else { 1.0 }).max(0.0);
    let left = bx + label_w + if lo < 0.0 { room } else { 0.0 };
    let zero = left + (-lo) / span * plot_w;
    let scale = plot_w / span;
    for (a, &v) in outputs.iter().enumerate() {
        let y = 40.0 + a as f64 * row_h;
        let chosen = p.chosen == Some(a);
        font(&ctx, 15.0, chosen);
        ctx.set_fill_style_str(INK);
        ctx.set_text_align("left");
        let label = p.action_labels.get(a).map_or("", String::as_str);
        ctx.fill_text(label, bx, y + row_h * 0.4)?;
        let len = if v.is_finite() { v * scale } else { 0.0 };
        let (x, wd) = if len >= 0.0 { (zero, len) } else { (zero + len, -len) };
        ctx.set_fill_style_str(if chosen { "#2456a6" } else { "#9aa3b5" });
        ctx.fill_rect(x, y + row_h * 0.15, wd, row_h * 0.5);
        if chosen {
            ctx.set_stroke_style_str(INK);
            ctx.set_line_width(2.0);
            ctx.stroke_rect(x, y + row_h * 0.15, wd, row_h * 0.5);
        }
        font(&ctx, 13.0, chosen);
        ctx.set_fill_style_str(INK);
        ctx.set_text_align(if len >= 0.0 { "left" } else { "right" });
        let tx = if len >= 0.0 { zero + len + 4.0 } else { zero + len - 4.0 };
        let text = p.value_labels.get(a).map_or("", String::as_str);
        ctx.fill_text(text, tx, y + row_h * 0.4)?;
    }
    ctx.set_stroke_style_str(MUTED);
    ctx.set_line_width(1.0);
    ctx.begin_path();
    ctx.move_to(zero, 32.0);
    ctx.line_to(zero, 40.0 + outputs.len() as f64 * row_h);
    ctx.stroke();
    Ok(())
}
