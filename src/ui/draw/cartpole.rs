//! The cart-pole drawings: the animation (cart, track, pole, force arrow,
//! time and step count) on a 2D canvas; the x/θ trace, the learning curves
//! and the imitation picture with plotters; the 3 × 3 × 6 × 3 BOXES.
//! Each is a pure `draw_*(canvas, data) -> Result<(), DrawError>`.

use super::{fitted_caption, plot_area, plot_error, prepare, DrawError, EpisodeAxis, Labels};
use crate::cartpole::boxes::{NUM_BOXES, THETA_EDGES};
use crate::cartpole::{Action, State};
use crate::i18n::{localise_number, Lang};
use crate::series::downsample;
use crate::series::ticks_for_width;
use plotters::prelude::*;
use web_sys::{CanvasRenderingContext2d, HtmlCanvasElement};

const INK: &str = "#1d1d1f";
const MUTED: &str = "#5b5b60";
const TRACK: &str = "#6b6f78";
const CART: &str = "#2e3035";
const POLE: &str = "#c8892b";
const ARROW: &str = "#c0392b";
const LIMIT: &str = "#c8281f";
/// Series colours: run A blue, run B orange (as in the legend).
pub const SERIES: [RGBColor; 2] = [RGBColor(36, 86, 166), RGBColor(214, 110, 20)];
const DEG: f64 = std::f64::consts::PI / 180.0;

/// What the animation shows.
pub struct CartFrame<'a> {
    pub state: State,
    pub x_threshold: f64,
    pub theta_threshold: f64,
    pub half_length: f64,
    pub force: f64,
    /// The push applied on the last step.
    pub push: Option<Action>,
    pub steps: usize,
    pub time_s: f64,
    /// Top right: who is pushing.
    pub caption: &'a str,
    /// Centre: how the episode ended, or a hint.
    pub banner: Option<&'a str>,
    /// The word "step" in the user's language, and the numbers' notation.
    pub step_word: &'a str,
    pub lang: Lang,
}

fn font(ctx: &CanvasRenderingContext2d, px: f64, bold: bool) {
    ctx.set_font(&format!(
        "{}{px}px system-ui, -apple-system, 'Segoe UI', Roboto, 'DejaVu Sans', sans-serif",
        if bold { "600 " } else { "" }
    ));
}

/// The cart on its track, the pole, the force arrow, t and the step count.
pub fn draw_cart(canvas: &HtmlCanvasElement, f: &CartFrame) -> Result<(), DrawError> {
    let (ctx, w, h) = prepare(canvas)?;
    ctx.set_fill_style_str("#ffffff");
    ctx.fill_rect(0.0, 0.0, w, h);
    let xt = if f.x_threshold.is_finite() && f.x_threshold > 0.0 {
        f.x_threshold
    } else {
        2.4
    };
    let pole_m = 2.0 * f.half_length.clamp(0.01, 1e3);
    // Metres to pixels: the whole track and the pole fit.
    let scale = (w / (2.0 * xt + 1.2)).min(h * 0.46 / (pole_m + 0.35)).max(1e-3);
    let track_y = h * 0.72;
    let cx = w / 2.0;
    let to_px = |x: f64| cx + x * scale;
    // Track with its limits.
    ctx.set_stroke_style_str(TRACK);
    ctx.set_line_width(3.0);
    ctx.begin_path();
    ctx.move_to(to_px(-xt) - 10.0, track_y);
    ctx.line_to(to_px(xt) + 10.0, track_y);
    ctx.stroke();
    ctx.set_stroke_style_str(LIMIT);
    ctx.set_line_width(4.0);
    for side in [-1.0, 1.0] {
        ctx.begin_path();
        ctx.move_to(to_px(side * xt), track_y - 16.0);
        ctx.line_to(to_px(side * xt), track_y + 16.0);
        ctx.stroke();
    }
    ctx.set_stroke_style_str(TRACK);
    ctx.set_line_width(2.0);
    ctx.begin_path();
    ctx.move_to(cx, track_y - 6.0);
    ctx.line_to(cx, track_y + 6.0);
    ctx.stroke();
    font(&ctx, 14.0, false);
    ctx.set_fill_style_str(MUTED);
    ctx.set_text_align("center");
    ctx.set_text_baseline("top");
    ctx.fill_text(
        &localise_number(f.lang, &format!("−{xt} m")),
        to_px(-xt),
        track_y + 20.0,
    )?;
    ctx.fill_text("0", cx, track_y + 20.0)?;
    ctx.fill_text(&localise_number(f.lang, &format!("{xt} m")), to_px(xt), track_y + 20.0)?;

    // The cart (kept on the canvas even past the limit, at its edge).
    let s = f.state;
    let x = if s.x.is_finite() {
        s.x.clamp(-xt * 1.25, xt * 1.25)
    } else {
        0.0
    };
    let theta = if s.theta.is_finite() { s.theta } else { 0.0 };
    let cart_w = (0.4 * scale).max(36.0);
    let cart_h = (0.24 * scale).max(20.0);
    let wheel = (cart_h * 0.22).max(4.0);
    let px = to_px(x);
    let cart_top = track_y - wheel * 2.0 - cart_h;
    ctx.set_fill_style_str(CART);
    ctx.fill_rect(px - cart_w / 2.0, cart_top, cart_w, cart_h);
    ctx.set_fill_style_str("#555a63");
    for dx in [-cart_w * 0.3, cart_w * 0.3] {
        ctx.begin_path();
        ctx.arc(px + dx, track_y - wheel, wheel, 0.0, std::f64::consts::TAU)?;
        ctx.fill();
    }
    // The angle limits as faint lines from the pivot.
    let (pivot_x, pivot_y) = (px, cart_top);
    let len = pole_m * scale;
    ctx.set_stroke_style_str("rgba(200, 40, 31, 0.35)");
    ctx.set_line_width(1.5);
    ctx.set_line_dash(&js_sys::Array::of2(&6.0.into(), &5.0.into()))?;
    for side in [-1.0, 1.0] {
        let a = side * f.theta_threshold.clamp(0.0, std::f64::consts::FRAC_PI_2);
        ctx.begin_path();
        ctx.move_to(pivot_x, pivot_y);
        ctx.line_to(pivot_x + len * 1.05 * a.sin(), pivot_y - len * 1.05 * a.cos());
        ctx.stroke();
    }
    ctx.set_line_dash(&js_sys::Array::new())?;
    // The pole: θ > 0 leans right.
    ctx.set_stroke_style_str(POLE);
    ctx.set_line_width((0.06 * scale).clamp(6.0, 14.0));
    ctx.set_line_cap("round");
    ctx.begin_path();
    ctx.move_to(pivot_x, pivot_y);
    ctx.line_to(pivot_x + len * theta.sin(), pivot_y - len * theta.cos());
    ctx.stroke();
    ctx.set_line_cap("butt");
    ctx.set_fill_style_str("#8a8f99");
    ctx.begin_path();
    ctx.arc(pivot_x, pivot_y, 5.0, 0.0, std::f64::consts::TAU)?;
    ctx.fill();

    // The force arrow, from the cart's side in the push direction.
    if let Some(a) = f.push {
        let dir = a.sign();
        let y = cart_top + cart_h / 2.0;
        let (start, end) = if dir > 0.0 {
            (px - cart_w / 2.0 - 70.0, px - cart_w / 2.0 - 4.0)
        } else {
            (px + cart_w / 2.0 + 70.0, px + cart_w / 2.0 + 4.0)
        };
        ctx.set_stroke_style_str(ARROW);
        ctx.set_fill_style_str(ARROW);
        ctx.set_line_width(5.0);
        ctx.begin_path();
        ctx.move_to(start, y);
        ctx.line_to(end - dir * 12.0, y);
        ctx.stroke();
        ctx.begin_path();
        ctx.move_to(end, y);
        ctx.line_to(end - dir * 16.0, y - 10.0);
        ctx.line_to(end - dir * 16.0, y + 10.0);
        ctx.close_path();
        ctx.fill();
        font(&ctx, 15.0, true);
        ctx.set_text_align("center");
        ctx.set_text_baseline("bottom");
        ctx.fill_text(
            &format!("F = {}{} N", if dir > 0.0 { "+" } else { "−" }, f.force),
            (start + end) / 2.0,
            y - 14.0,
        )?;
    }

    // Time, step count and state at the top left; who pushes at the top right.
    ctx.set_text_baseline("top");
    ctx.set_text_align("left");
    ctx.set_fill_style_str(INK);
    let n = |text: String| localise_number(f.lang, &text);
    let clock = n(format!("t = {:.2} s   {} {}", f.time_s, f.step_word, f.steps));
    // Who pushes goes first on the right; on a narrow canvas, where the two
    // would meet, the clock and the state move down a line.
    font(&ctx, 18.0, true);
    let caption_w = ctx.measure_text(f.caption)?.width();
    font(&ctx, 22.0, true);
    let clock_w = ctx.measure_text(&clock)?.width();
    let top = if 14.0 + clock_w + 20.0 + caption_w > w - 14.0 {
        38.0
    } else {
        12.0
    };
    ctx.fill_text(&clock, 14.0, top)?;
    font(&ctx, 16.0, false);
    ctx.set_fill_style_str(MUTED);
    // The state on one line, or on two when the canvas is narrower than it.
    let position = n(format!("x = {:+.3} m   ẋ = {:+.3} m/s", s.x, s.x_dot));
    let angle = n(format!("θ = {:+.2}°   θ̇ = {:+.1}°/s", s.theta / DEG, s.theta_dot / DEG));
    let one = format!("{position}   {angle}");
    if ctx.measure_text(&one)?.width() <= w - 28.0 {
        ctx.fill_text(&one, 14.0, top + 30.0)?;
    } else {
        ctx.fill_text(&position, 14.0, top + 30.0)?;
        ctx.fill_text(&angle, 14.0, top + 50.0)?;
    }
    ctx.set_text_align("right");
    font(&ctx, 18.0, true);
    ctx.set_fill_style_str(INK);
    ctx.fill_text(f.caption, w - 14.0, 12.0)?;
    if let Some(b) = f.banner {
        // The prompt in 22 px type, smaller (down to 11 px) where the canvas
        // is narrower than it.
        let mut px = 22.0;
        font(&ctx, px, true);
        let mut tw = ctx.measure_text(b)?.width();
        while tw > w - 36.0 && px > 11.0 {
            px -= 1.0;
            font(&ctx, px, true);
            tw = ctx.measure_text(b)?.width();
        }
        ctx.set_text_align("center");
        ctx.set_text_baseline("middle");
        ctx.set_fill_style_str("rgba(255, 248, 220, 0.92)");
        // Below the track, clear of the cart and the pole.
        let y = (h - 26.0).max(track_y + 60.0);
        ctx.fill_rect(w / 2.0 - tw / 2.0 - 14.0, y - 20.0, tw + 28.0, 40.0);
        ctx.set_fill_style_str(INK);
        ctx.fill_text(b, w / 2.0, y)?;
    }
    Ok(())
}

/// The current episode's x (m) and θ (°) against time.
pub struct Trace<'a> {
    /// (x, θ) at steps 0, 1, …
    pub points: &'a [(f64, f64)],
    /// The two charts' titles (x, θ) and the time axis, in the user's language.
    pub titles: [&'a str; 2],
    pub time_axis: &'a str,
    pub tau: f64,
    pub x_threshold: f64,
    pub theta_threshold: f64,
}

pub fn draw_trace(canvas: &HtmlCanvasElement, t: &Trace) -> Result<(), DrawError> {
    let Some((root, dpr)) = plot_area(canvas)? else {
        return Ok(());
    };
    let font = |px: f64| ("sans-serif", (px * dpr) as u32);
    let areas = root.split_evenly((2, 1));
    let end = ((t.points.len().max(2) - 1) as f64 * t.tau).max(t.tau);
    let xs: Vec<f64> = t.points.iter().map(|p| p.0).collect();
    let ths: Vec<f64> = t.points.iter().map(|p| p.1 / DEG).collect();
    let series = [
        (t.titles[0], xs, t.x_threshold, RGBColor(36, 86, 166)),
        (t.titles[1], ths, t.theta_threshold / DEG, RGBColor(200, 120, 20)),
    ];
    for (area, (title, values, limit, colour)) in areas.iter().zip(series) {
        let finite = values.iter().copied().filter(|v| v.is_finite());
        let peak = finite.fold(0.0f64, |m, v| m.max(v.abs()));
        let lim = if limit.is_finite() && limit > 0.0 { limit } else { 1.0 };
        let hi = (peak.max(lim) * 1.1).max(1e-6);
        let (caption, caption_font) = fitted_caption(area, title, 13.0, dpr);
        let mut chart = ChartBuilder::on(area)
            .caption(caption, caption_font)
            .margin((6.0 * dpr) as u32)
            // Room for the tick labels and, below them, the axis' name.
            .x_label_area_size((36.0 * dpr) as u32)
            .y_label_area_size((46.0 * dpr) as u32)
            .build_cartesian_2d(0.0..end, -hi..hi)
            .map_err(plot_error)?;
        chart
            .configure_mesh()
            .x_desc(t.time_axis)
            .label_style(font(11.0))
            .axis_desc_style(font(11.0))
            .x_labels(8)
            .y_labels(3)
            .draw()
            .map_err(plot_error)?;
        for side in [-1.0, 1.0] {
            chart
                .draw_series(DashedLineSeries::new(
                    [(0.0, side * lim), (end, side * lim)],
                    (5.0 * dpr) as u32,
                    (4.0 * dpr) as u32,
                    ShapeStyle::from(&RGBColor(200, 40, 31)).stroke_width((1.5 * dpr) as u32),
                ))
                .map_err(plot_error)?;
        }
        let pts = downsample(&values, 1500);
        chart
            .draw_series(LineSeries::new(
                pts.into_iter()
                    .filter(|p| p.1.is_finite())
                    .map(|(i, v)| (i * t.tau, v.clamp(-hi, hi))),
                ShapeStyle::from(&colour).stroke_width((2.0 * dpr) as u32),
            ))
            .map_err(plot_error)?;
    }
    root.present().map_err(plot_error)?;
    Ok(())
}

/// One learning curve: the length of every training episode.
pub struct Curve<'a> {
    pub label: String,
    pub lengths: &'a [usize],
    /// The episode count at which 100/100 evaluation episodes reached the limit.
    pub solved_at: Option<usize>,
    /// 0 (A, blue) or 1 (B, orange).
    pub colour: usize,
}

/// Episode length per training episode for one or two runs on one chart.
/// `labels`: the title, the x axis (training episodes) and `y_axis` (steps).
pub fn draw_curves(
    canvas: &HtmlCanvasElement,
    curves: &[Curve],
    max_steps: usize,
    labels: Labels,
    y_axis: &str,
) -> Result<(), DrawError> {
    let Some((root, dpr)) = plot_area(canvas)? else {
        return Ok(());
    };
    let font = |px: f64| ("sans-serif", (px * dpr) as u32);
    let n = curves.iter().map(|c| c.lengths.len()).max().unwrap_or(0).max(10) as f64;
    let top = curves
        .iter()
        .flat_map(|c| c.lengths.iter().copied())
        .max()
        .unwrap_or(0)
        .max(max_steps)
        .max(1) as f64
        * 1.05;
    // Whole episodes along x, each labelled once.
    let width = root.dim_in_pixel().0 as f64 / dpr - 58.0;
    let x_axis = EpisodeAxis::new(0, n as usize, ticks_for_width(width));
    let (caption, caption_font) = fitted_caption(&root, labels.title, 14.0, dpr);
    let mut chart = ChartBuilder::on(&root)
        .caption(caption, caption_font)
        .margin((8.0 * dpr) as u32)
        .x_label_area_size((30.0 * dpr) as u32)
        .y_label_area_size((50.0 * dpr) as u32)
        .build_cartesian_2d(x_axis, 0.0..top)
        .map_err(plot_error)?;
    chart
        .configure_mesh()
        .x_desc(labels.x)
        .y_desc(y_axis)
        .label_style(font(11.0))
        .x_label_formatter(&|v| format!("{v:.0}"))
        .y_label_formatter(&|v| format!("{v:.0}"))
        .draw()
        .map_err(plot_error)?;
    chart
        .draw_series(DashedLineSeries::new(
            [(0.0, max_steps as f64), (n, max_steps as f64)],
            (5.0 * dpr) as u32,
            (4.0 * dpr) as u32,
            ShapeStyle::from(&BLACK.mix(0.4)).stroke_width((1.0 * dpr) as u32),
        ))
        .map_err(plot_error)?;
    for c in curves {
        let colour = SERIES[c.colour.min(1)];
        let values: Vec<f64> = c.lengths.iter().map(|&l| l as f64).collect();
        let pts = downsample(&values, 800);
        chart
            .draw_series(LineSeries::new(
                pts,
                ShapeStyle::from(&colour).stroke_width((2.0 * dpr) as u32),
            ))
            .map_err(plot_error)?
            .label(c.label.clone())
            .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 18, y)], colour.stroke_width(3)));
        if let Some(k) = c.solved_at {
            chart
                .draw_series(std::iter::once(Circle::new(
                    (k as f64, max_steps as f64),
                    (5.0 * dpr) as i32,
                    colour.filled(),
                )))
                .map_err(plot_error)?;
        }
    }
    if !curves.is_empty() {
        chart
            .configure_series_labels()
            .label_font(font(12.0))
            .position(SeriesLabelPosition::UpperLeft)
            .background_style(WHITE.mix(0.85))
            .border_style(BLACK.mix(0.3))
            .draw()
            .map_err(plot_error)?;
    }
    root.present().map_err(plot_error)?;
    Ok(())
}

/// The BOXES table: `q[box] = [Q(box, Left), Q(box, Right)]` and the box the
/// cart-pole is in now.
pub struct BoxesPicture<'a> {
    pub q: Option<&'a [[f64; 2]]>,
    pub current: Option<usize>,
}

/// The 162 boxes as a grid: rows θ̇ (3 groups) × θ (6 bins), columns
/// ẋ (3 groups) × x (3 bins). Each box shows its preferred push (← blue,
/// → orange, grey: not yet tried); the current box is outlined.
pub fn draw_boxes(canvas: &HtmlCanvasElement, b: &BoxesPicture) -> Result<(), DrawError> {
    let (ctx, w, h) = prepare(canvas)?;
    ctx.set_fill_style_str("#ffffff");
    ctx.fill_rect(0.0, 0.0, w, h);
    let (left, top, gap) = (92.0, 40.0, 8.0);
    let cell_w = ((w - left - 8.0 - 2.0 * gap) / 9.0).max(4.0);
    let cell_h = ((h - top - 8.0 - 2.0 * gap) / 18.0).max(4.0);
    let theta_names = ["< −6°", "−6…−1°", "−1…0°", "0…1°", "1…6°", "> 6°"];
    let group = ["θ̇ < −50°/s", "|θ̇| < 50°/s", "θ̇ > 50°/s"];
    font(&ctx, 12.0, true);
    ctx.set_fill_style_str(INK);
    ctx.set_text_align("center");
    ctx.set_text_baseline("bottom");
    for (g, name) in ["ẋ < −0.5", "|ẋ| < 0.5", "ẋ > 0.5"].iter().enumerate() {
        let x0 = left + g as f64 * (3.0 * cell_w + gap);
        ctx.fill_text(name, x0 + 1.5 * cell_w, top - 16.0)?;
        font(&ctx, 10.0, false);
        for (i, xn) in ["x−", "x0", "x+"].iter().enumerate() {
            ctx.fill_text(xn, x0 + (i as f64 + 0.5) * cell_w, top - 3.0)?;
        }
        font(&ctx, 12.0, true);
    }
    let max_abs =
        b.q.map(|q| q.iter().map(|[l, r]| (r - l).abs()).fold(0.0, f64::max))
            .unwrap_or(0.0)
            .max(1e-12);
    for (tg, group_name) in group.iter().enumerate() {
        let y0 = top + tg as f64 * (6.0 * cell_h + gap);
        ctx.set_text_align("right");
        ctx.set_text_baseline("middle");
        font(&ctx, 11.0, true);
        ctx.set_fill_style_str(INK);
        ctx.save();
        ctx.translate(12.0, y0 + 3.0 * cell_h)?;
        ctx.rotate(-std::f64::consts::FRAC_PI_2)?;
        ctx.set_text_align("center");
        ctx.fill_text(group_name, 0.0, 0.0)?;
        ctx.restore();
        font(&ctx, 10.0, false);
        for (t, name) in theta_names.iter().enumerate() {
            ctx.fill_text(name, left - 6.0, y0 + (t as f64 + 0.5) * cell_h)?;
        }
        for t in 0..6 {
            for xg in 0..3 {
                for xb in 0..3 {
                    let index = xb + 3 * xg + 9 * t + 54 * tg;
                    let x = left + xg as f64 * (3.0 * cell_w + gap) + xb as f64 * cell_w;
                    let y = y0 + t as f64 * cell_h;
                    let (fill, arrow) = match b.q.and_then(|q| q.get(index)) {
                        Some([l, r]) if l != r => {
                            let strength = 0.25 + 0.75 * ((r - l).abs() / max_abs).sqrt();
                            if r > l {
                                (format!("rgba(214, 110, 20, {strength:.3})"), "→")
                            } else {
                                (format!("rgba(36, 86, 166, {strength:.3})"), "←")
                            }
                        }
                        _ => ("#e4e5e8".to_string(), ""),
                    };
                    ctx.set_fill_style_str(&fill);
                    ctx.fill_rect(x + 1.0, y + 1.0, cell_w - 2.0, cell_h - 2.0);
                    if !arrow.is_empty() && cell_h >= 10.0 {
                        ctx.set_fill_style_str("#ffffff");
                        ctx.set_text_align("center");
                        font(&ctx, (cell_h * 0.8).min(16.0), true);
                        ctx.fill_text(arrow, x + cell_w / 2.0, y + cell_h / 2.0 + 1.0)?;
                        font(&ctx, 10.0, false);
                        ctx.set_text_align("right");
                    }
                    if b.current == Some(index) {
                        ctx.set_stroke_style_str("#f2c200");
                        ctx.set_line_width(4.0);
                        ctx.stroke_rect(x + 1.0, y + 1.0, cell_w - 2.0, cell_h - 2.0);
                        ctx.set_stroke_style_str(INK);
                        ctx.set_line_width(1.0);
                        ctx.stroke_rect(x - 1.0, y - 1.0, cell_w + 2.0, cell_h + 2.0);
                    }
                }
            }
        }
    }
    debug_assert_eq!(NUM_BOXES, 162);
    debug_assert_eq!(THETA_EDGES.len(), 5);
    Ok(())
}

/// Where the clone of the student's play fails: the recorded (θ, θ̇) in grey,
/// the clone's failing episode in red.
pub struct ImitationPicture<'a> {
    /// The chart's title, in the user's language.
    pub title: &'a str,
    pub recorded: &'a [State],
    pub failure: &'a [State],
    pub theta_threshold: f64,
}

pub fn draw_imitation(canvas: &HtmlCanvasElement, p: &ImitationPicture) -> Result<(), DrawError> {
    let Some((root, dpr)) = plot_area(canvas)? else {
        return Ok(());
    };
    let font = |px: f64| ("sans-serif", (px * dpr) as u32);
    let pt = |s: &State| (s.theta / DEG, s.theta_dot / DEG);
    let all = p
        .recorded
        .iter()
        .chain(p.failure)
        .map(pt)
        .filter(|(a, b)| a.is_finite() && b.is_finite());
    let (mut tx, mut ty) = (p.theta_threshold / DEG, 50.0f64);
    for (a, b) in all {
        tx = tx.max(a.abs());
        ty = ty.max(b.abs());
    }
    let (tx, ty) = (tx * 1.1, ty * 1.1);
    let (caption, caption_font) = fitted_caption(&root, p.title, 13.0, dpr);
    let mut chart = ChartBuilder::on(&root)
        .caption(caption, caption_font)
        .margin((8.0 * dpr) as u32)
        .x_label_area_size((30.0 * dpr) as u32)
        .y_label_area_size((50.0 * dpr) as u32)
        .build_cartesian_2d(-tx..tx, -ty..ty)
        .map_err(plot_error)?;
    chart
        .configure_mesh()
        .x_desc("θ (°)")
        .y_desc("θ̇ (°/s)")
        .label_style(font(11.0))
        .draw()
        .map_err(plot_error)?;
    let step = (p.recorded.len() / 4000).max(1);
    chart
        .draw_series(
            p.recorded
                .iter()
                .step_by(step)
                .map(pt)
                .filter(|(a, b)| a.is_finite() && b.is_finite())
                .map(|c| Circle::new(c, (2.0 * dpr) as i32, RGBColor(150, 150, 155).mix(0.5).filled())),
        )
        .map_err(plot_error)?;
    chart
        .draw_series(LineSeries::new(
            p.failure.iter().map(pt).filter(|(a, b)| a.is_finite() && b.is_finite()),
            ShapeStyle::from(&RGBColor(200, 40, 31)).stroke_width((2.5 * dpr) as u32),
        ))
        .map_err(plot_error)?;
    if let Some(last) = p.failure.last() {
        chart
            .draw_series(std::iter::once(Cross::new(
                pt(last),
                (7.0 * dpr) as i32,
                RGBColor(200, 40, 31).stroke_width((3.0 * dpr) as u32),
            )))
            .map_err(plot_error)?;
    }
    root.present().map_err(plot_error)?;
    Ok(())
}
