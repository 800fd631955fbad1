//! Charts drawn with plotters on a canvas: the convergence of max |ΔU| per
//! sweep on a log scale with the stopping threshold ε(1 − γ)/γ, and one
//! cell's utility over the sweeps.

use super::{fitted_caption, plot_area, plot_error, DrawError, Labels};
use plotters::prelude::*;
use web_sys::HtmlCanvasElement;

/// max |ΔU| per sweep (log scale) and the threshold as a dashed line.
pub fn draw_convergence(
    canvas: &HtmlCanvasElement,
    residuals: &[f64],
    threshold: Option<f64>,
    labels: Labels,
) -> Result<(), DrawError> {
    let Some((root, dpr)) = plot_area(canvas)? else {
        return Ok(());
    };
    let font = |px: f64| ("sans-serif", (px * dpr) as u32);
    let points: Vec<(usize, f64)> = residuals
        .iter()
        .enumerate()
        .filter(|(_, r)| r.is_finite())
        .map(|(i, &r)| (i + 1, r.max(1e-16)))
        .collect();
    let mut lo = points.iter().map(|p| p.1).fold(f64::INFINITY, f64::min);
    let mut hi = points.iter().map(|p| p.1).fold(0.0, f64::max);
    if let Some(t) = threshold.filter(|t| t.is_finite() && *t > 0.0) {
        lo = lo.min(t);
        hi = hi.max(t);
    }
    if !lo.is_finite() || hi <= 0.0 {
        lo = 1e-6;
        hi = 1.0;
    }
    let (lo, hi) = (lo / 2.0, hi * 2.0);
    let n = points.len().max(2);
    let (caption, caption_font) = fitted_caption(&root, labels.title, 14.0, dpr);
    let mut chart = ChartBuilder::on(&root)
        .caption(caption, caption_font)
        .margin((8.0 * dpr) as u32)
        .x_label_area_size((28.0 * dpr) as u32)
        .y_label_area_size((56.0 * dpr) as u32)
        .build_cartesian_2d(1..n, (lo..hi).log_scale())
        .map_err(plot_error)?;
    chart
        .configure_mesh()
        .x_desc(labels.x)
        .label_style(font(11.0))
        .y_label_formatter(&|v| format!("{v:.0e}"))
        .draw()
        .map_err(plot_error)?;
    chart
        .draw_series(LineSeries::new(
            points.iter().copied(),
            ShapeStyle::from(&RGBColor(36, 86, 166)).stroke_width((2.0 * dpr) as u32),
        ))
        .map_err(plot_error)?;
    chart
        .draw_series(
            points
                .iter()
                .map(|&p| Circle::new(p, (2.5 * dpr) as i32, RGBColor(36, 86, 166).filled())),
        )
        .map_err(plot_error)?;
    if let Some(t) = threshold.filter(|t| t.is_finite() && *t > 0.0) {
        chart
            .draw_series(DashedLineSeries::new(
                [(1, t), (n, t)],
                (6.0 * dpr) as u32,
                (4.0 * dpr) as u32,
                ShapeStyle::from(&RGBColor(200, 40, 35)).stroke_width((2.0 * dpr) as u32),
            ))
            .map_err(plot_error)?
            .label("ε(1 − γ)/γ")
            .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 16, y)], RGBColor(200, 40, 35)));
        chart
            .configure_series_labels()
            .label_font(font(11.0))
            .background_style(WHITE.mix(0.8))
            .border_style(BLACK.mix(0.3))
            .draw()
            .map_err(plot_error)?;
    }
    root.present().map_err(plot_error)?;
    Ok(())
}

/// One cell's utility over the sweeps.
pub fn draw_series(canvas: &HtmlCanvasElement, values: &[f64], labels: Labels) -> Result<(), DrawError> {
    let Some((root, dpr)) = plot_area(canvas)? else {
        return Ok(());
    };
    let font = |px: f64| ("sans-serif", (px * dpr) as u32);
    let finite: Vec<f64> = values.iter().copied().filter(|v| v.is_finite()).collect();
    let mut lo = finite.iter().copied().fold(f64::INFINITY, f64::min).min(0.0);
    let mut hi = finite.iter().copied().fold(f64::NEG_INFINITY, f64::max).max(0.0);
    if (hi - lo).abs() < 1e-12 {
        lo -= 1.0;
        hi += 1.0;
    }
    let pad = (hi - lo) * 0.08;
    let n = values.len().max(2);
    let (caption, caption_font) = fitted_caption(&root, labels.title, 14.0, dpr);
    let mut chart = ChartBuilder::on(&root)
        .caption(caption, caption_font)
        .margin((8.0 * dpr) as u32)
        .x_label_area_size((28.0 * dpr) as u32)
        .y_label_area_size((56.0 * dpr) as u32)
        .build_cartesian_2d(0..n, (lo - pad)..(hi + pad))
        .map_err(plot_error)?;
    chart
        .configure_mesh()
        .x_desc(labels.x)
        .label_style(font(11.0))
        .draw()
        .map_err(plot_error)?;
    chart
        .draw_series(LineSeries::new(
            values
                .iter()
                .enumerate()
                .filter(|(_, v)| v.is_finite())
                .map(|(i, &v)| (i, v)),
            ShapeStyle::from(&RGBColor(26, 140, 70)).stroke_width((2.0 * dpr) as u32),
        ))
        .map_err(plot_error)?;
    root.present().map_err(plot_error)?;
    Ok(())
}
