//! The Plan view's charts, drawn on the canvas directly: the convergence of
//! max |ΔU| per sweep on a log scale with the stopping threshold
//! ε(1 − γ)/γ, and one cell's utility over the sweeps. Their axes are
//! [`crate::axes`]' (which says why these two charts are not drawn with
//! plotters, as the other views' are).

use super::{prepare, DrawError, Labels, MIN_CHART_HEIGHT, MIN_CHART_WIDTH};
use crate::axes::{Axis, Ticks};
use crate::i18n::{fmt_num, fmt_short, with_minus, Lang};
use crate::series::{fitted_font, integer_ticks, thinned, ticks_for_width};
use web_sys::{CanvasRenderingContext2d, HtmlCanvasElement};

/// The convergence curve's colour and the threshold's.
const BLUE: &str = "#2456a6";
const RED: &str = "#c82823";
/// The utility curve's colour.
const GREEN: &str = "#1a8c46";
/// Text and axis lines; the grid lines at the ticks.
const INK: &str = "#000";
const MESH: &str = "rgba(0, 0, 0, 0.12)";

/// Around the chart, CSS pixels.
const MARGIN: f64 = 8.0;
/// Left of the plot: the y labels.
const Y_LABELS: f64 = 56.0;
/// Below the plot: the x labels and the x axis's name.
const X_LABELS: f64 = 30.0;
/// Font sizes, CSS pixels: the caption (and its smallest, when shrunk to fit) and the labels.
const CAPTION_PX: f64 = 14.0;
const MIN_CAPTION_PX: f64 = 9.0;
const LABEL_PX: f64 = 11.0;

/// A plot: its rectangle on the canvas (CSS pixels) and its axes.
struct Plot<'a> {
    ctx: &'a CanvasRenderingContext2d,
    /// The canvas's width.
    width: f64,
    left: f64,
    top: f64,
    right: f64,
    bottom: f64,
    x: Axis,
    y: Axis,
}

impl Plot<'_> {
    fn px(&self, x: f64) -> f64 {
        self.left + self.x.fraction(x) * (self.right - self.left)
    }

    fn py(&self, y: f64) -> f64 {
        self.bottom - self.y.fraction(y) * (self.bottom - self.top)
    }

    /// How many x ticks the plot has room for: one per 70 px (3 to 10),
    /// fewer in a narrow plot (one per 40 px).
    fn x_tick_count(&self) -> usize {
        let w = self.right - self.left;
        ticks_for_width(w).min((w / 40.0) as usize).max(1)
    }

    /// The grid lines and labels at the ticks, the axis lines and the x
    /// axis's name. The y labels are written smaller when the widest does not
    /// fit left of the plot (not below 7 px); each x label stays on the canvas.
    fn axes(&self, x_ticks: &[usize], y_ticks: &Ticks, y_labels: &[String], x_name: &str) -> Result<(), DrawError> {
        let ctx = self.ctx;
        ctx.set_line_width(1.0);
        ctx.set_stroke_style_str(MESH);
        ctx.begin_path();
        for &t in x_ticks {
            let x = self.px(t as f64);
            ctx.move_to(x, self.top);
            ctx.line_to(x, self.bottom);
        }
        for &t in &y_ticks.values {
            let y = self.py(t);
            ctx.move_to(self.left, y);
            ctx.line_to(self.right, y);
        }
        ctx.stroke();
        ctx.set_stroke_style_str(INK);
        ctx.begin_path();
        ctx.move_to(self.left, self.top);
        ctx.line_to(self.left, self.bottom);
        ctx.line_to(self.right, self.bottom);
        ctx.stroke();
        ctx.set_fill_style_str(INK);
        let room = self.left - 7.0;
        let widest = widest(ctx, y_labels, LABEL_PX)?;
        let px = if widest > room {
            (LABEL_PX * room / widest).max(7.0)
        } else {
            LABEL_PX
        };
        ctx.set_font(&font(px));
        ctx.set_text_align("right");
        ctx.set_text_baseline("middle");
        for (&t, label) in y_ticks.values.iter().zip(y_labels) {
            ctx.fill_text(label, self.left - 6.0, self.py(t))?;
        }
        ctx.set_font(&font(LABEL_PX));
        ctx.set_text_align("center");
        ctx.set_text_baseline("top");
        for &t in x_ticks {
            let label = t.to_string();
            let half = ctx.measure_text(&label)?.width() / 2.0;
            let x = self.px(t as f64).min(self.width - 1.0 - half).max(half + 1.0);
            ctx.fill_text(&label, x, self.bottom + 4.0)?;
        }
        ctx.set_text_baseline("bottom");
        ctx.fill_text(x_name, (self.left + self.right) / 2.0, self.bottom + X_LABELS)?;
        Ok(())
    }

    /// The line through `points` (x, y), `width` CSS pixels wide.
    fn line(&self, points: &[(f64, f64)], colour: &str, width: f64) {
        let ctx = self.ctx;
        ctx.set_stroke_style_str(colour);
        ctx.set_line_width(width);
        ctx.set_line_join("round");
        ctx.begin_path();
        for (i, &(x, y)) in points.iter().enumerate() {
            if i == 0 {
                ctx.move_to(self.px(x), self.py(y));
            } else {
                ctx.line_to(self.px(x), self.py(y));
            }
        }
        ctx.stroke();
    }

    /// A dot of `radius` CSS pixels at each of `points`.
    fn dots(&self, points: &[(f64, f64)], colour: &str, radius: f64) -> Result<(), DrawError> {
        let ctx = self.ctx;
        ctx.set_fill_style_str(colour);
        ctx.begin_path();
        for &(x, y) in points {
            let (x, y) = (self.px(x), self.py(y));
            ctx.move_to(x + radius, y);
            ctx.arc(x, y, radius, 0.0, std::f64::consts::TAU)?;
        }
        ctx.fill();
        Ok(())
    }
}

fn font(px: f64) -> String {
    format!("{px}px sans-serif")
}

/// The width of the widest of `labels` at `px`.
fn widest(ctx: &CanvasRenderingContext2d, labels: &[String], px: f64) -> Result<f64, DrawError> {
    ctx.set_font(&font(px));
    let mut w: f64 = 0.0;
    for l in labels {
        w = w.max(ctx.measure_text(l)?.width());
    }
    Ok(w)
}

/// The canvas sized and cleared, its caption written, and the plot's
/// rectangle below it; `None` when the canvas is too small for a chart
/// (hidden, not laid out yet, a very narrow window): then it is only cleared.
fn frame(ctx: &CanvasRenderingContext2d, (w, h): (f64, f64), title: &str) -> Result<Option<[f64; 4]>, DrawError> {
    if w < MIN_CHART_WIDTH || h < MIN_CHART_HEIGHT {
        ctx.clear_rect(0.0, 0.0, w, h);
        return Ok(None);
    }
    ctx.set_fill_style_str("#fff");
    ctx.fill_rect(0.0, 0.0, w, h);
    let available = w - 2.0 * MARGIN;
    let (caption, px) = fitted_caption(ctx, title, available)?;
    ctx.set_fill_style_str(INK);
    ctx.set_font(&font(px));
    ctx.set_text_align("center");
    ctx.set_text_baseline("top");
    ctx.fill_text(&caption, w / 2.0, MARGIN)?;
    let top = MARGIN + if caption.is_empty() { 0.0 } else { CAPTION_PX * 1.4 };
    Ok(Some([MARGIN + Y_LABELS, top, w - MARGIN, h - MARGIN - X_LABELS]))
}

/// The caption that fits `available` CSS pixels: at [`CAPTION_PX`] when it
/// fits, else at the size that fits (not below [`MIN_CAPTION_PX`], see
/// [`crate::series::fitted_font`]), else cut with "…" at that size.
fn fitted_caption(ctx: &CanvasRenderingContext2d, title: &str, available: f64) -> Result<(String, f64), DrawError> {
    let width = |text: &str, px: f64| -> Result<f64, DrawError> {
        ctx.set_font(&font(px));
        Ok(ctx.measure_text(text)?.width())
    };
    let px = fitted_font(CAPTION_PX, width(title, CAPTION_PX)?, available, MIN_CAPTION_PX);
    if width(title, px)? <= available {
        return Ok((title.to_string(), px));
    }
    let mut text: Vec<char> = title.chars().collect();
    while text.len() > 1 {
        text.pop();
        let cut = text.iter().collect::<String>().trim_end().to_string() + "…";
        if width(&cut, px)? <= available {
            return Ok((cut, px));
        }
    }
    Ok((String::new(), px))
}

/// How many y ticks fit a plot `height` CSS pixels high: one per 36 px, 2 to 8.
fn y_ticks_for_height(height: f64) -> usize {
    ((height / 36.0) as usize).clamp(2, 8)
}

/// At most [`crate::series::MAX_POINTS`] of `points`, evenly spread, the last kept.
fn thin(points: &[(f64, f64)]) -> Vec<(f64, f64)> {
    thinned(points.len()).into_iter().map(|i| points[i]).collect()
}

/// max |ΔU| per sweep (log scale) and the threshold as a dashed line.
pub fn draw_convergence(
    canvas: &HtmlCanvasElement,
    residuals: &[f64],
    threshold: Option<f64>,
    labels: Labels,
) -> Result<(), DrawError> {
    let (ctx, w, h) = prepare(canvas)?;
    let Some([left, top, right, bottom]) = frame(&ctx, (w, h), labels.title)? else {
        return Ok(());
    };
    let points: Vec<(f64, f64)> = residuals
        .iter()
        .enumerate()
        .filter(|(_, r)| r.is_finite())
        .map(|(i, &r)| ((i + 1) as f64, r.max(1e-16)))
        .collect();
    let threshold = threshold.filter(|t| t.is_finite() && *t > 0.0);
    let mut lo = points.iter().map(|p| p.1).fold(f64::INFINITY, f64::min);
    let mut hi = points.iter().map(|p| p.1).fold(0.0, f64::max);
    if let Some(t) = threshold {
        lo = lo.min(t);
        hi = hi.max(t);
    }
    if !lo.is_finite() || hi <= 0.0 {
        lo = 1e-6;
        hi = 1.0;
    }
    let n = residuals.len().max(2);
    let plot = Plot {
        ctx: &ctx,
        width: w,
        left,
        top,
        right,
        bottom,
        x: Axis::linear(1.0, n as f64),
        y: Axis::log(lo / 2.0, hi * 2.0),
    };
    let x_ticks = integer_ticks(1, n, plot.x_tick_count());
    let y_ticks = plot.y.ticks(y_ticks_for_height(bottom - top));
    let y_labels: Vec<String> = y_ticks.values.iter().map(|v| format!("{v:.0e}")).collect();
    plot.axes(&x_ticks, &y_ticks, &y_labels, labels.x)?;
    let drawn = thin(&points);
    plot.line(&drawn, BLUE, 2.0);
    plot.dots(&drawn, BLUE, 2.5)?;
    if let Some(t) = threshold {
        ctx.set_line_dash(&js_sys::Array::of2(&6.0.into(), &4.0.into()))?;
        plot.line(&[(1.0, t), (n as f64, t)], RED, 2.0);
        ctx.set_line_dash(&js_sys::Array::new())?;
        legend(&plot, "ε(1 − γ)/γ", RED)?;
    }
    Ok(())
}

/// The threshold's key, in the plot's top right corner.
fn legend(plot: &Plot, label: &str, colour: &str) -> Result<(), DrawError> {
    let ctx = plot.ctx;
    ctx.set_font(&font(LABEL_PX));
    let text = ctx.measure_text(label)?.width();
    let (bw, bh) = (16.0 + 6.0 + text + 12.0, LABEL_PX + 10.0);
    let (x, y) = (plot.right - bw - 6.0, plot.top + 6.0);
    if x < plot.left || y + bh > plot.bottom {
        return Ok(());
    }
    ctx.set_fill_style_str("rgba(255, 255, 255, 0.8)");
    ctx.fill_rect(x, y, bw, bh);
    ctx.set_line_width(1.0);
    ctx.set_stroke_style_str("rgba(0, 0, 0, 0.3)");
    ctx.stroke_rect(x, y, bw, bh);
    ctx.set_stroke_style_str(colour);
    ctx.set_line_width(2.0);
    ctx.begin_path();
    ctx.move_to(x + 6.0, y + bh / 2.0);
    ctx.line_to(x + 22.0, y + bh / 2.0);
    ctx.stroke();
    ctx.set_fill_style_str(INK);
    ctx.set_text_align("left");
    ctx.set_text_baseline("middle");
    ctx.fill_text(label, x + 28.0, y + bh / 2.0)?;
    Ok(())
}

/// One cell's utility over the sweeps, labelled in `lang`'s notation.
pub fn draw_series(canvas: &HtmlCanvasElement, values: &[f64], labels: Labels, lang: Lang) -> Result<(), DrawError> {
    let (ctx, w, h) = prepare(canvas)?;
    let Some([left, top, right, bottom]) = frame(&ctx, (w, h), labels.title)? else {
        return Ok(());
    };
    let finite = values.iter().copied().filter(|v| v.is_finite());
    let lo = finite.clone().fold(f64::INFINITY, f64::min).min(0.0);
    let hi = finite.fold(f64::NEG_INFINITY, f64::max).max(0.0);
    // 0..0 is widened by Axis::linear; a real range padded by 8 %.
    let pad = (hi - lo) * 0.08;
    // U_0 to the last sweep recorded.
    let last = values.len().saturating_sub(1).max(1);
    let plot = Plot {
        ctx: &ctx,
        width: w,
        left,
        top,
        right,
        bottom,
        x: Axis::linear(0.0, last as f64),
        y: Axis::linear(lo - pad, hi + pad),
    };
    let x_ticks = integer_ticks(0, last, plot.x_tick_count());
    let y_ticks = plot.y.ticks(y_ticks_for_height(bottom - top));
    let decimals = y_ticks.decimals;
    let mut y_labels: Vec<String> = y_ticks
        .values
        .iter()
        .map(|&v| with_minus(&fmt_num(lang, v, decimals)))
        .collect();
    // Too wide left of the plot (utilities of 10⁹, steps of 10⁻⁹): the short form.
    if widest(&ctx, &y_labels, LABEL_PX)? > left - 7.0 {
        y_labels = y_ticks
            .values
            .iter()
            .map(|&v| with_minus(&fmt_short(lang, v)))
            .collect();
    }
    plot.axes(&x_ticks, &y_ticks, &y_labels, labels.x)?;
    let points: Vec<(f64, f64)> = values
        .iter()
        .enumerate()
        .filter(|(_, v)| v.is_finite())
        .map(|(i, &v)| (i as f64, v))
        .collect();
    plot.line(&thin(&points), GREEN, 2.0);
    Ok(())
}
