//! The Policy-search drawings: the stage (the cup held by the hand, the ball
//! on its string, the ball's trace, the rim line and the crossing at t_c) and
//! the rollouts of one update drawn faintly together, on a 2D canvas in
//! metres ([`Viewport`]); the learning curves (return per rollout, first
//! catches marked) and the motor primitive (basis functions and the hand's
//! path) with plotters. Each is a pure `draw_*(canvas, data) -> Result<(), DrawError>`
//! that draws at any canvas size.

use super::{fitted_caption, plot_area, plot_error, prepare, DrawError, EpisodeAxis};
use crate::ball_in_cup::lab::{StageFrame, UpdateRollout, Viewport};
use crate::ball_in_cup::{CupParams, Vec2};
use crate::i18n::{fmt_num, Lang};
use crate::series::ticks_for_width;
use plotters::prelude::*;
use web_sys::{CanvasRenderingContext2d, HtmlCanvasElement};

const INK: &str = "#1d1d1f";
const MUTED: &str = "#5b5b60";
const CUP: &str = "#2e3035";
const BALL: &str = "#c8892b";
const STRING: &str = "#6b4e2a";
const TRAIL: &str = "rgba(36, 86, 166, 0.75)";
const CAUGHT: &str = "#1a7f3c";
const MISSED: &str = "#c0392b";
/// One colour per learner: PoWER blue, finite differences orange, REINFORCE purple.
pub const SERIES: [RGBColor; 3] = [RGBColor(36, 86, 166), RGBColor(214, 110, 20), RGBColor(128, 60, 160)];
/// The same colours for the 2D canvas.
const SERIES_CSS: [&str; 3] = ["36, 86, 166", "214, 110, 20", "128, 60, 160"];

fn font(ctx: &CanvasRenderingContext2d, px: f64, bold: bool) {
    ctx.set_font(&format!(
        "{}{px}px system-ui, -apple-system, 'Segoe UI', Roboto, 'DejaVu Sans', sans-serif",
        if bold { "600 " } else { "" }
    ));
}

fn finite(p: Vec2) -> bool {
    p.x.is_finite() && p.y.is_finite()
}

/// A polyline through `points` (non-finite points skipped).
fn polyline(ctx: &CanvasRenderingContext2d, v: &Viewport, points: impl Iterator<Item = Vec2>) {
    ctx.begin_path();
    let mut first = true;
    for p in points.filter(|p| finite(*p)) {
        let (x, y) = v.to_px(p);
        if first {
            ctx.move_to(x, y);
            first = false;
        } else {
            ctx.line_to(x, y);
        }
    }
    ctx.stroke();
}

/// The U of the cup with its bottom's middle at `hand`, and the handle below it.
fn draw_cup(ctx: &CanvasRenderingContext2d, v: &Viewport, p: &CupParams, hand: Vec2, fill: &str) {
    if !finite(hand) {
        return;
    }
    // The handle (the toy's stick in the hand).
    ctx.set_stroke_style_str("#8a8f99");
    ctx.set_line_width((0.012 * v.scale).clamp(2.0, 10.0));
    ctx.set_line_cap("round");
    ctx.begin_path();
    let (hx, hy) = v.to_px(hand);
    ctx.move_to(hx, hy);
    ctx.line_to(hx, hy + (0.07 * v.scale).max(6.0));
    ctx.stroke();
    ctx.set_line_cap("butt");
    let outline = p.cup_outline();
    ctx.set_fill_style_str(fill);
    ctx.begin_path();
    for (i, q) in outline.iter().enumerate() {
        let (x, y) = v.to_px(hand + *q);
        if i == 0 {
            ctx.move_to(x, y);
        } else {
            ctx.line_to(x, y);
        }
    }
    ctx.close_path();
    ctx.fill();
    // Walls at least 3 px thick, so the U reads at a glance.
    ctx.set_stroke_style_str(fill);
    ctx.set_line_width(3.0);
    ctx.set_line_join("round");
    ctx.stroke();
}

/// What the stage shows.
pub struct StagePicture<'a> {
    /// The cup and ball shown.
    pub params: CupParams,
    /// The viewport's string length and start (the current task's, so that a
    /// drag maps as drawn: [`crate::ball_in_cup::lab::PolicySearchLab::viewport`]).
    pub view_length: f64,
    pub start: Vec2,
    pub frame: StageFrame,
    /// The ball's path up to now.
    pub trail: &'a [Vec2],
    /// The hand's path over the whole rollout (or the drag so far), faint.
    pub hand_path: &'a [Vec2],
    /// Top left, large: the time.
    pub time_text: &'a str,
    /// Top left, below: what is shown.
    pub caption: &'a str,
    /// Top right: the speed.
    pub speed_text: &'a str,
    /// Bottom: the outcome or a hint, and whether it is good news.
    pub banner: Option<(&'a str, Option<bool>)>,
    /// The label of the distance marked at t_c ("17.3 cm").
    pub miss_text: Option<&'a str>,
    /// The label of the scale bar ("10 cm").
    pub scale_text: &'a str,
    pub dragging: bool,
}

/// The stage: hand and cup, string, ball and its trace, the rim line, and at
/// t_c the crossing (green ring: caught; red cross: missed, with the distance).
pub fn draw_stage(canvas: &HtmlCanvasElement, s: &StagePicture) -> Result<(), DrawError> {
    let (ctx, w, h) = prepare(canvas)?;
    ctx.set_fill_style_str(if s.dragging { "#fffdf4" } else { "#ffffff" });
    ctx.fill_rect(0.0, 0.0, w, h);
    let p = &s.params;
    let v = Viewport::fit(w, h, s.view_length, s.start);
    let f = s.frame;

    // The scale bar, bottom left: 10 cm.
    let bar = 0.1 * v.scale;
    ctx.set_stroke_style_str(MUTED);
    ctx.set_line_width(3.0);
    ctx.begin_path();
    ctx.move_to(14.0, h - 16.0);
    ctx.line_to(14.0 + bar, h - 16.0);
    ctx.stroke();
    font(&ctx, 13.0, false);
    ctx.set_fill_style_str(MUTED);
    ctx.set_text_align("left");
    ctx.set_text_baseline("bottom");
    ctx.fill_text(s.scale_text, 14.0, h - 20.0)?;

    // The hand's path, faint and dashed.
    ctx.set_stroke_style_str("rgba(110, 110, 120, 0.45)");
    ctx.set_line_width(2.0);
    ctx.set_line_dash(&js_sys::Array::of2(&6.0.into(), &5.0.into()))?;
    polyline(&ctx, &v, s.hand_path.iter().step_by(4).copied());
    ctx.set_line_dash(&js_sys::Array::new())?;

    // The rim line around the cup.
    if finite(f.hand) {
        let rim = f.hand.y + p.cup_depth;
        let reach = p.cup_inner_radius + 0.12;
        let (x0, y) = v.to_px(Vec2::new(f.hand.x - reach, rim));
        let (x1, _) = v.to_px(Vec2::new(f.hand.x + reach, rim));
        ctx.set_stroke_style_str("rgba(26, 127, 60, 0.55)");
        ctx.set_line_width(1.5);
        ctx.set_line_dash(&js_sys::Array::of2(&4.0.into(), &4.0.into()))?;
        ctx.begin_path();
        ctx.move_to(x0, y);
        ctx.line_to(x1, y);
        ctx.stroke();
        ctx.set_line_dash(&js_sys::Array::new())?;
    }

    // The ball's trace.
    ctx.set_stroke_style_str(TRAIL);
    ctx.set_line_width(2.5);
    ctx.set_line_join("round");
    let step = (s.trail.len() / 600).max(1);
    polyline(
        &ctx,
        &v,
        s.trail.iter().step_by(step).copied().chain(s.trail.last().copied()),
    );

    // The string: straight when taut, sagging when slack.
    if finite(f.hand) && finite(f.ball) {
        let (hx, hy) = v.to_px(f.hand);
        let (bx, by) = v.to_px(f.ball);
        ctx.set_stroke_style_str(STRING);
        ctx.set_line_width(2.2);
        ctx.begin_path();
        ctx.move_to(hx, hy);
        if f.taut {
            ctx.line_to(bx, by);
        } else {
            let d = (f.ball - f.hand).norm();
            let sag = ((p.string_length * p.string_length - d * d).max(0.0)).sqrt() * 0.5 * v.scale;
            ctx.quadratic_curve_to((hx + bx) / 2.0, (hy + by) / 2.0 + sag, bx, by);
        }
        ctx.stroke();
    }

    draw_cup(&ctx, &v, p, f.hand, CUP);

    // The ball.
    if finite(f.ball) {
        let (bx, by) = v.to_px(f.ball);
        let r = (p.ball_radius * v.scale).clamp(6.0, 60.0);
        ctx.set_fill_style_str(BALL);
        ctx.begin_path();
        ctx.arc(bx, by, r, 0.0, std::f64::consts::TAU)?;
        ctx.fill();
        ctx.set_stroke_style_str("#6b4e2a");
        ctx.set_line_width(1.5);
        ctx.stroke();
    }

    // The crossing at t_c: where the ball passed the rim line.
    if let Some(c) = f.crossing {
        let (cx, cy) = v.to_px(c.cup);
        let (bx, by) = v.to_px(c.ball);
        let r = (p.ball_radius * v.scale).clamp(6.0, 60.0) + 5.0;
        ctx.set_line_width(3.0);
        if c.caught {
            ctx.set_stroke_style_str(CAUGHT);
            ctx.begin_path();
            ctx.arc(bx, by, r, 0.0, std::f64::consts::TAU)?;
            ctx.stroke();
        } else {
            ctx.set_stroke_style_str(MISSED);
            ctx.begin_path();
            ctx.move_to(bx - r, by - r);
            ctx.line_to(bx + r, by + r);
            ctx.move_to(bx + r, by - r);
            ctx.line_to(bx - r, by + r);
            ctx.stroke();
            // The distance x_b − x_c on the rim line.
            ctx.set_line_width(2.0);
            ctx.begin_path();
            ctx.move_to(cx, cy - 14.0);
            ctx.line_to(cx, cy - 4.0);
            ctx.move_to(cx, cy - 9.0);
            ctx.line_to(bx, cy - 9.0);
            ctx.move_to(bx, cy - 14.0);
            ctx.line_to(bx, cy - 4.0);
            ctx.stroke();
            if let Some(t) = s.miss_text {
                font(&ctx, 15.0, true);
                ctx.set_fill_style_str(MISSED);
                ctx.set_text_align("center");
                ctx.set_text_baseline("bottom");
                ctx.fill_text(t, (cx + bx) / 2.0, cy - 16.0)?;
            }
        }
    }

    // The texts.
    ctx.set_text_baseline("top");
    ctx.set_text_align("left");
    ctx.set_fill_style_str(INK);
    font(&ctx, 24.0, true);
    ctx.fill_text(s.time_text, 14.0, 10.0)?;
    // The caption shrinks to fit a narrow canvas (no TextMetrics here: estimated).
    let fits = (w - 28.0) / (s.caption.chars().count().max(1) as f64 * 0.55);
    font(&ctx, fits.clamp(10.0, 16.0), false);
    ctx.set_fill_style_str(MUTED);
    ctx.fill_text(s.caption, 14.0, 42.0)?;
    ctx.set_text_align("right");
    font(&ctx, 18.0, true);
    ctx.set_fill_style_str(INK);
    ctx.fill_text(s.speed_text, w - 14.0, 12.0)?;
    if let Some((text, good)) = s.banner {
        font(&ctx, 22.0, true);
        ctx.set_text_align("center");
        ctx.set_text_baseline("middle");
        let tw = (text.chars().count() as f64 * 22.0 * 0.56).min(w - 8.0);
        let y = h - 34.0;
        ctx.set_fill_style_str(match good {
            Some(true) => "rgba(214, 240, 222, 0.95)",
            Some(false) => "rgba(253, 232, 230, 0.95)",
            None => "rgba(255, 248, 220, 0.95)",
        });
        ctx.fill_rect(w / 2.0 - tw / 2.0 - 12.0, y - 19.0, (tw + 24.0).max(0.0), 38.0);
        ctx.set_fill_style_str(match good {
            Some(true) => CAUGHT,
            Some(false) => "#8a1c13",
            None => INK,
        });
        ctx.fill_text(text, w / 2.0, y)?;
    }
    Ok(())
}

/// The rollouts of one update.
pub struct UpdatePicture<'a> {
    pub params: CupParams,
    pub start: Vec2,
    pub rollouts: &'a [UpdateRollout],
    /// 0 PoWER, 1 finite differences, 2 REINFORCE.
    pub colour: usize,
    /// Shown when there are no rollouts.
    pub empty: &'a str,
}

/// The samples of a rollout up to t_c (or the end): what the reward saw.
fn until_crossing(r: &UpdateRollout) -> usize {
    r.trial
        .crossing
        .map_or(r.ball.len(), |c| ((c.step / 10) + 1).min(r.ball.len()))
}

/// Every rollout of the update: the ball's path faint, where it crossed the
/// rim line (green ring: caught, red cross: missed) and the cup there; the
/// best of them bold; zoomed to the paths.
pub fn draw_update(canvas: &HtmlCanvasElement, u: &UpdatePicture) -> Result<(), DrawError> {
    let (ctx, w, h) = prepare(canvas)?;
    ctx.set_fill_style_str("#ffffff");
    ctx.fill_rect(0.0, 0.0, w, h);
    let p = &u.params;
    // The box of everything drawn, with a margin of a cup's width.
    let (mut lo, mut hi) = (u.start, u.start);
    for r in u.rollouts {
        let end = until_crossing(r);
        for q in r.ball[..end].iter().chain(&r.hand[..end]).filter(|q| finite(**q)) {
            lo = Vec2::new(lo.x.min(q.x), lo.y.min(q.y));
            hi = Vec2::new(hi.x.max(q.x), hi.y.max(q.y));
        }
    }
    let margin = p.cup_inner_radius + p.cup_wall + 0.05;
    let v = Viewport::fit_box(
        w,
        h,
        lo - Vec2::new(margin, margin),
        hi + Vec2::new(margin, margin + p.cup_depth),
    );
    if u.rollouts.is_empty() {
        font(&ctx, 16.0, false);
        ctx.set_fill_style_str(MUTED);
        ctx.set_text_align("center");
        ctx.set_text_baseline("middle");
        ctx.fill_text(u.empty, w / 2.0, h / 2.0)?;
        return Ok(());
    }
    let rgb = SERIES_CSS[u.colour.min(2)];
    let best = u
        .rollouts
        .iter()
        .enumerate()
        .max_by(|a, b| a.1.trial.reward.total_cmp(&b.1.trial.reward))
        .map(|(i, _)| i);
    ctx.set_line_join("round");
    for (i, r) in u.rollouts.iter().enumerate() {
        let end = until_crossing(r);
        let bold = Some(i) == best;
        ctx.set_stroke_style_str(&format!("rgba({rgb}, {})", if bold { 0.95 } else { 0.28 }));
        ctx.set_line_width(if bold { 3.0 } else { 1.5 });
        polyline(&ctx, &v, r.ball[..end].iter().copied());
        ctx.set_stroke_style_str("rgba(110, 110, 120, 0.25)");
        ctx.set_line_width(1.0);
        polyline(&ctx, &v, r.hand[..end].iter().copied());
    }
    for r in u.rollouts {
        if let Some(c) = r.trial.crossing {
            let hand = Vec2::new(c.cup.x, c.cup.y - p.cup_depth);
            draw_cup(&ctx, &v, p, hand, "rgba(46, 48, 53, 0.25)");
            let (bx, by) = v.to_px(c.ball);
            ctx.set_line_width(2.5);
            if c.caught {
                ctx.set_stroke_style_str(CAUGHT);
                ctx.begin_path();
                ctx.arc(bx, by, 6.0, 0.0, std::f64::consts::TAU)?;
                ctx.stroke();
            } else {
                ctx.set_stroke_style_str(MISSED);
                ctx.begin_path();
                ctx.move_to(bx - 5.0, by - 5.0);
                ctx.line_to(bx + 5.0, by + 5.0);
                ctx.move_to(bx + 5.0, by - 5.0);
                ctx.line_to(bx - 5.0, by + 5.0);
                ctx.stroke();
            }
        }
    }
    Ok(())
}

/// One learner's curve.
pub struct ReturnsCurve<'a> {
    pub label: String,
    /// J per rollout.
    pub returns: &'a [f64],
    pub first_catch: Option<usize>,
    /// The first catch's label ("PoWER: first catch, rollout 16").
    pub catch_label: String,
    /// 0 PoWER, 1 finite differences, 2 REINFORCE.
    pub colour: usize,
}

/// The chart's words.
pub struct ReturnsText<'a> {
    pub title: &'a str,
    pub x: &'a str,
    pub y: &'a str,
    /// The legend's "best so far" suffix.
    pub best: &'a str,
    /// The language of the tick labels' numbers.
    pub lang: Lang,
}

/// Return per rollout for every learner on one chart: each rollout a small
/// marker (circle, triangle, cross by learner), the best so far a line, the
/// first catch a vertical dashed line with a label.
pub fn draw_returns(
    canvas: &HtmlCanvasElement,
    curves: &[ReturnsCurve],
    budget: usize,
    words: &ReturnsText,
) -> Result<(), DrawError> {
    let Some((root, dpr)) = plot_area(canvas)? else {
        return Ok(());
    };
    let font = |px: f64| ("sans-serif", (px * dpr) as u32);
    let n = curves
        .iter()
        .map(|c| c.returns.len())
        .max()
        .unwrap_or(0)
        .max(budget)
        .max(2) as f64;
    let top = curves
        .iter()
        .flat_map(|c| c.returns.iter().copied())
        .filter(|v| v.is_finite())
        .fold(1.0f64, f64::max)
        * 1.08;
    let width = root.dim_in_pixel().0 as f64 / dpr;
    // Whole iterations along x, each labelled once.
    let x_axis = EpisodeAxis::new(0, n as usize, ticks_for_width(width - 58.0));
    let (caption, caption_font) = fitted_caption(&root, words.title, 17.0, dpr);
    let mut chart = ChartBuilder::on(&root)
        .caption(caption, caption_font)
        .margin((10.0 * dpr) as u32)
        .x_label_area_size((36.0 * dpr) as u32)
        .y_label_area_size((48.0 * dpr) as u32)
        .build_cartesian_2d(x_axis, 0.0..top)
        .map_err(plot_error)?;
    chart
        .configure_mesh()
        .x_desc(words.x)
        .y_desc(words.y)
        .label_style(font(14.0))
        .axis_desc_style(font(15.0))
        .x_label_formatter(&|v| format!("{v:.0}"))
        .y_label_formatter(&|v| fmt_num(words.lang, *v, 1))
        .draw()
        .map_err(plot_error)?;
    let size = (3.0 * dpr) as i32;
    for c in curves {
        let colour = SERIES[c.colour.min(2)];
        let points = c
            .returns
            .iter()
            .enumerate()
            .filter(|(_, v)| v.is_finite())
            .map(|(i, &v)| (i as f64, v));
        let style = colour.mix(0.55).filled();
        match c.colour {
            0 => chart
                .draw_series(points.map(|p| Circle::new(p, size, style)))
                .map(|_| ()),
            1 => chart
                .draw_series(points.map(|p| TriangleMarker::new(p, size + 1, style)))
                .map(|_| ()),
            _ => chart
                .draw_series(points.map(|p| Cross::new(p, size + 1, colour.mix(0.7).stroke_width((2.0 * dpr) as u32))))
                .map(|_| ()),
        }
        .map_err(plot_error)?;
        let mut best = 0.0f64;
        let running: Vec<(f64, f64)> = c
            .returns
            .iter()
            .enumerate()
            .map(|(i, &v)| {
                if v.is_finite() {
                    best = best.max(v);
                }
                (i as f64, best)
            })
            .collect();
        chart
            .draw_series(LineSeries::new(
                running,
                ShapeStyle::from(&colour).stroke_width((3.0 * dpr) as u32),
            ))
            .map_err(plot_error)?
            .label(format!("{} {}", c.label, words.best))
            .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], colour.stroke_width(4)));
        if let Some(k) = c.first_catch {
            let k = k as f64;
            chart
                .draw_series(DashedLineSeries::new(
                    [(k, 0.0), (k, top)],
                    (6.0 * dpr) as u32,
                    (4.0 * dpr) as u32,
                    ShapeStyle::from(&colour).stroke_width((2.0 * dpr) as u32),
                ))
                .map_err(plot_error)?;
            let j = c.returns.get(k as usize).copied().unwrap_or(0.0);
            chart
                .draw_series(std::iter::once(Circle::new(
                    (k, j),
                    (7.0 * dpr) as i32,
                    colour.stroke_width((3.0 * dpr) as u32),
                )))
                .map_err(plot_error)?;
            // The label beside the line, mid-height (clear of the legend), lower
            // for the next learner so that the labels do not overlap; on the
            // line's left where the right side has no room (a narrow chart, a
            // late catch), inside the plot either way, on a pale box so the
            // curves do not strike it through.
            let y = top * (0.62 - 0.09 * c.colour as f64);
            let label_font = ("sans-serif", (15.0 * dpr) as u32, FontStyle::Bold)
                .into_font()
                .color(&colour);
            let (w, h) = root
                .estimate_text_size(&c.catch_label, &label_font)
                .map_err(plot_error)?;
            let (w, h) = (w as i32, h as i32);
            let (px, py) = chart.backend_coord(&(k, y));
            let plot = chart.plotting_area().get_pixel_range().0;
            let gap = (5.0 * dpr) as i32;
            let x = if px + gap + w <= plot.end {
                px + gap
            } else {
                (px - gap - w).max(plot.start).min(plot.end - w)
            };
            let pad = (2.0 * dpr) as i32;
            root.draw(&Rectangle::new(
                [(x - pad, py - pad), (x + w + pad, py + h + pad)],
                WHITE.mix(0.8).filled(),
            ))
            .map_err(plot_error)?;
            root.draw(&plotters::element::Text::new(
                c.catch_label.clone(),
                (x, py),
                label_font,
            ))
            .map_err(plot_error)?;
        }
    }
    // The legend where it fits (the hint below the chart says the same).
    if !curves.is_empty() && width >= 520.0 {
        chart
            .configure_series_labels()
            .label_font(font(14.0))
            .position(SeriesLabelPosition::LowerRight)
            .background_style(WHITE.mix(0.85))
            .border_style(BLACK.mix(0.3))
            .draw()
            .map_err(plot_error)?;
    }
    root.present().map_err(plot_error)?;
    Ok(())
}

/// One coordinate of the hand's path: how to read it and its colour.
type Axis = (fn(&Vec2) -> f64, RGBColor);

/// The motor primitive: its basis functions and the hand's path.
pub struct PrimitivePicture<'a> {
    /// Times of the basis curves (s).
    pub basis_times: &'a [f64],
    /// φ_i(t) per basis function.
    pub basis: &'a [Vec<f64>],
    /// The shown rollout's hand path: times and positions.
    pub times: &'a [f64],
    pub hand: &'a [Vec2],
    /// θ_0's hand path (dashed).
    pub start_times: &'a [f64],
    pub start_hand: &'a [Vec2],
    /// The demonstration's samples (dots).
    pub demo_times: &'a [f64],
    pub demo: &'a [Vec2],
    /// t_c of the shown rollout.
    pub crossing: Option<f64>,
    pub basis_title: &'a str,
    pub path_title: &'a str,
    pub x_label: &'a str,
    /// The language of the tick labels' numbers.
    pub lang: Lang,
}

/// Above: the K basis functions φ_i(t) = (x/c_i) ψ_i / Σ_j ψ_j over the
/// rollout's time. Below: the hand's x(t) (blue) and y(t) (orange) for the
/// shown θ (solid), θ_0 (dashed) and the demonstration's samples (grey dots),
/// with t_c marked (the page says so below the chart: a legend inside would
/// cover the curves on a phone).
pub fn draw_primitive(canvas: &HtmlCanvasElement, p: &PrimitivePicture) -> Result<(), DrawError> {
    let Some((root, dpr)) = plot_area(canvas)? else {
        return Ok(());
    };
    let font = |px: f64| ("sans-serif", (px * dpr) as u32);
    let (upper, lower) = root.split_vertically(root.dim_in_pixel().1 * 2 / 5);
    let end = p
        .times
        .last()
        .copied()
        .into_iter()
        .chain(p.basis_times.last().copied())
        .fold(0.1f64, f64::max);
    let peak = p
        .basis
        .iter()
        .flatten()
        .copied()
        .filter(|v| v.is_finite())
        .fold(0.1f64, f64::max)
        * 1.1;
    let (caption, caption_font) = fitted_caption(&upper, p.basis_title, 15.0, dpr);
    let mut chart = ChartBuilder::on(&upper)
        .caption(caption, caption_font)
        .margin((8.0 * dpr) as u32)
        .x_label_area_size((22.0 * dpr) as u32)
        .y_label_area_size((42.0 * dpr) as u32)
        .build_cartesian_2d(0.0..end, 0.0..peak)
        .map_err(plot_error)?;
    chart
        .configure_mesh()
        .label_style(font(12.0))
        .y_labels(3)
        .x_label_formatter(&|v| fmt_num(p.lang, *v, 1))
        .y_label_formatter(&|v| fmt_num(p.lang, *v, 1))
        .draw()
        .map_err(plot_error)?;
    let k = p.basis.len().max(1);
    for (i, curve) in p.basis.iter().enumerate() {
        let shade = (30 + 170 * i / k) as u8;
        let colour = RGBColor(shade / 2, 80 + shade / 3, 200 - shade / 2);
        chart
            .draw_series(LineSeries::new(
                p.basis_times
                    .iter()
                    .zip(curve)
                    .filter(|(t, v)| t.is_finite() && v.is_finite())
                    .map(|(&t, &v)| (t, v)),
                ShapeStyle::from(&colour).stroke_width((2.0 * dpr) as u32),
            ))
            .map_err(plot_error)?;
    }
    let values = p
        .hand
        .iter()
        .chain(p.start_hand)
        .chain(p.demo)
        .flat_map(|v| [v.x, v.y])
        .filter(|v| v.is_finite());
    let (lo, hi) = values.fold((-0.1f64, 0.1f64), |(lo, hi), v| (lo.min(v), hi.max(v)));
    let pad = (hi - lo) * 0.08;
    let (caption, caption_font) = fitted_caption(&lower, p.path_title, 15.0, dpr);
    let mut chart = ChartBuilder::on(&lower)
        .caption(caption, caption_font)
        .margin((8.0 * dpr) as u32)
        .x_label_area_size((38.0 * dpr) as u32)
        .y_label_area_size((42.0 * dpr) as u32)
        .build_cartesian_2d(0.0..end, (lo - pad)..(hi + pad))
        .map_err(plot_error)?;
    chart
        .configure_mesh()
        .x_desc(p.x_label)
        .label_style(font(12.0))
        .axis_desc_style(font(13.0))
        .x_label_formatter(&|v| fmt_num(p.lang, *v, 1))
        .y_label_formatter(&|v| fmt_num(p.lang, *v, 1))
        .draw()
        .map_err(plot_error)?;
    let axes: [Axis; 2] = [(|v| v.x, SERIES[0]), (|v| v.y, SERIES[1])];
    for (pick, colour) in axes {
        let thin = |times: &'_ [f64], points: &'_ [Vec2]| -> Vec<(f64, f64)> {
            let step = (points.len() / 400).max(1);
            times
                .iter()
                .zip(points)
                .step_by(step)
                .map(|(&t, v)| (t, pick(v)))
                .filter(|(t, v)| t.is_finite() && v.is_finite())
                .collect()
        };
        chart
            .draw_series(DashedLineSeries::new(
                thin(p.start_times, p.start_hand),
                (5.0 * dpr) as u32,
                (4.0 * dpr) as u32,
                ShapeStyle::from(&colour.mix(0.6)).stroke_width((2.0 * dpr) as u32),
            ))
            .map_err(plot_error)?;
        chart
            .draw_series(LineSeries::new(
                thin(p.times, p.hand),
                ShapeStyle::from(&colour).stroke_width((3.0 * dpr) as u32),
            ))
            .map_err(plot_error)?;
        let step = (p.demo.len() / 120).max(1);
        chart
            .draw_series(
                p.demo_times
                    .iter()
                    .zip(p.demo)
                    .step_by(step)
                    .map(|(&t, v)| (t, pick(v)))
                    .filter(|(t, v)| t.is_finite() && v.is_finite())
                    .map(|c| Circle::new(c, (2.0 * dpr) as i32, RGBColor(120, 120, 125).filled())),
            )
            .map_err(plot_error)?;
    }
    if let Some(tc) = p.crossing.filter(|t| t.is_finite()) {
        chart
            .draw_series(DashedLineSeries::new(
                [(tc, lo - pad), (tc, hi + pad)],
                (3.0 * dpr) as u32,
                (3.0 * dpr) as u32,
                ShapeStyle::from(&RGBColor(26, 127, 60)).stroke_width((2.0 * dpr) as u32),
            ))
            .map_err(plot_error)?;
    }
    root.present().map_err(plot_error)?;
    Ok(())
}
