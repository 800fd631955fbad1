//! Pure drawing functions: `draw_*(canvas, data) -> Result<(), DrawError>`,
//! called from `use_effect_with`. The canvas backing store is sized from its
//! CSS size times the device pixel ratio, so drawings are crisp on HiDPI.
//! Every function draws into a canvas of any size without an error — 0 × 0
//! (hidden, not laid out yet) included: geometry is clamped (no negative
//! sizes or radii), and a chart too small for its axes is only cleared.

pub mod cartpole;
pub mod chart;
pub mod deep;
pub mod demos;
pub mod grid;
pub mod learning;
pub mod policy_search;

use plotters::coord::ranged1d::{DefaultFormatting, KeyPointHint, Ranged};
use plotters::coord::types::RangedCoordf64;
use plotters::coord::Shift;
use plotters::prelude::{DrawingArea, IntoDrawingArea, IntoFont, WHITE};
use plotters_canvas::CanvasBackend;
use thiserror::Error;
use wasm_bindgen::{JsCast, JsValue};
use web_sys::{CanvasRenderingContext2d, HtmlCanvasElement};
use yew::NodeRef;

/// The words of a chart (in the user's language).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Labels<'a> {
    pub title: &'a str,
    pub x: &'a str,
}

#[derive(Debug, Error)]
pub enum DrawError {
    #[error("the canvas has no 2D context")]
    NoContext,
    #[error("canvas call failed: {0}")]
    Js(String),
}

impl From<JsValue> for DrawError {
    fn from(v: JsValue) -> Self {
        DrawError::Js(format!("{v:?}"))
    }
}

/// Sizes the backing store to CSS size × device pixel ratio and returns the
/// context scaled so that drawing is in CSS pixels, with the CSS size.
pub fn prepare(canvas: &HtmlCanvasElement) -> Result<(CanvasRenderingContext2d, f64, f64), DrawError> {
    let rect = canvas.get_bounding_client_rect();
    prepare_sized(canvas, (rect.width(), rect.height()))
}

/// [`prepare`] for a canvas whose CSS size is known (no layout query, which
/// would force the browser to lay out the page again in the middle of a frame).
pub fn prepare_sized(
    canvas: &HtmlCanvasElement,
    (w, h): (f64, f64),
) -> Result<(CanvasRenderingContext2d, f64, f64), DrawError> {
    let dpr = web_sys::window()
        .map(|w| w.device_pixel_ratio())
        .unwrap_or(1.0)
        .max(1.0);
    let (w, h) = (w.max(1.0), h.max(1.0));
    let (pw, ph) = ((w * dpr).round() as u32, (h * dpr).round() as u32);
    if canvas.width() != pw || canvas.height() != ph {
        canvas.set_width(pw);
        canvas.set_height(ph);
    }
    let ctx: CanvasRenderingContext2d = canvas
        .get_context("2d")?
        .ok_or(DrawError::NoContext)?
        .dyn_into()
        .map_err(|_| DrawError::NoContext)?;
    ctx.set_transform(dpr, 0.0, 0.0, dpr, 0.0, 0.0)?;
    Ok((ctx, w, h))
}

/// The smallest chart (CSS pixels) worth drawing: below it, margins and
/// labels would not fit, and the canvas is only cleared.
pub const MIN_CHART_WIDTH: f64 = 120.0;
pub const MIN_CHART_HEIGHT: f64 = 80.0;

/// Sizes the backing store to CSS size × device pixel ratio with the
/// identity transform (plotters draws in device pixels) and returns the
/// ratio; `None` (the canvas cleared) when the canvas is too small for a
/// chart — hidden, not laid out yet, or in a very narrow window.
pub fn size_for_plotters(canvas: &HtmlCanvasElement) -> Option<f64> {
    let dpr = web_sys::window()
        .map(|w| w.device_pixel_ratio())
        .unwrap_or(1.0)
        .max(1.0);
    let rect = canvas.get_bounding_client_rect();
    let (pw, ph) = (
        (rect.width().max(1.0) * dpr).round() as u32,
        (rect.height().max(1.0) * dpr).round() as u32,
    );
    if canvas.width() != pw || canvas.height() != ph {
        canvas.set_width(pw);
        canvas.set_height(ph);
    }
    if rect.width() < MIN_CHART_WIDTH || rect.height() < MIN_CHART_HEIGHT {
        if let Some(ctx) = canvas
            .get_context("2d")
            .ok()
            .flatten()
            .and_then(|c| c.dyn_into::<CanvasRenderingContext2d>().ok())
        {
            ctx.clear_rect(0.0, 0.0, pw as f64, ph as f64);
        }
        return None;
    }
    Some(dpr)
}

/// The whole canvas as plotters draws on it.
pub type PlotArea = DrawingArea<CanvasBackend, Shift>;

/// A chart's drawing area, sized (see [`size_for_plotters`]) and filled
/// white, with the device pixel ratio; `None` when the canvas is too small
/// for a chart (it is only cleared).
pub fn plot_area(canvas: &HtmlCanvasElement) -> Result<Option<(PlotArea, f64)>, DrawError> {
    let Some(dpr) = size_for_plotters(canvas) else {
        return Ok(None);
    };
    let backend = CanvasBackend::with_canvas_object(canvas.clone()).ok_or(DrawError::NoContext)?;
    let root = backend.into_drawing_area();
    root.fill(&WHITE).map_err(plot_error)?;
    Ok(Some((root, dpr)))
}

/// Smallest caption font, CSS pixels.
const MIN_CAPTION_PX: f64 = 9.0;

/// A chart's caption that fits `area`'s width: drawn at `size` CSS pixels
/// when it fits, else at the size that fits (not below 9 px, see
/// [`crate::series::fitted_font`]), else cut with "…" at 9 px. Returns the
/// text and its font (device pixels) for `ChartBuilder::caption`.
pub fn fitted_caption(area: &PlotArea, title: &str, size: f64, dpr: f64) -> (String, (&'static str, u32)) {
    let font = |css: f64| ("sans-serif", (css * dpr).round().max(1.0) as u32);
    // The caption is centred in the area, within its margins.
    let available = area.dim_in_pixel().0 as f64 * 0.94;
    let width = |text: &str, css: f64| {
        area.estimate_text_size(text, &font(css).into_font().into())
            .map_or(0.0, |(w, _)| w as f64)
    };
    let fitted = crate::series::fitted_font(size, width(title, size), available, MIN_CAPTION_PX);
    if width(title, fitted) <= available {
        return (title.to_string(), font(fitted));
    }
    // Still too wide at the smallest size: shorten it.
    let mut text: Vec<char> = title.chars().collect();
    while text.len() > 1 {
        text.pop();
        let cut: String = text.iter().collect::<String>().trim_end().to_string() + "…";
        if width(&cut, fitted) <= available {
            return (cut, font(fitted));
        }
    }
    (String::new(), font(fitted))
}

/// An x axis over episodes (or iterations): f64 coordinates, since curves
/// may be thinned or bucket-averaged, labelled only at the whole-number
/// `ticks` of [`crate::series::integer_ticks`] (plotters' own key points
/// for a float range put "1 1 1 2 2" under a chart of two points).
#[derive(Clone)]
pub struct EpisodeAxis {
    inner: RangedCoordf64,
    ticks: Vec<f64>,
}

impl EpisodeAxis {
    /// The axis over `lo..hi` with `most` ticks at most.
    pub fn new(lo: usize, hi: usize, most: usize) -> EpisodeAxis {
        let hi = hi.max(lo + 1);
        EpisodeAxis {
            inner: (lo as f64..hi as f64).into(),
            ticks: crate::series::integer_ticks(lo, hi, most)
                .into_iter()
                .map(|t| t as f64)
                .collect(),
        }
    }
    /// The labelled episodes.
    pub fn ticks(&self) -> Vec<usize> {
        self.ticks.iter().map(|&t| t as usize).collect()
    }
}

impl Ranged for EpisodeAxis {
    type FormatOption = DefaultFormatting;
    type ValueType = f64;
    fn map(&self, value: &f64, limit: (i32, i32)) -> i32 {
        self.inner.map(value, limit)
    }
    fn key_points<Hint: KeyPointHint>(&self, hint: Hint) -> Vec<f64> {
        // The bold grid lines and labels only; no light lines between.
        if hint.weight().allow_light_points() {
            Vec::new()
        } else {
            self.ticks.clone()
        }
    }
    fn range(&self) -> std::ops::Range<f64> {
        self.inner.range()
    }
}

/// A plotters error as a [`DrawError`].
pub fn plot_error<E: std::fmt::Display>(e: E) -> DrawError {
    DrawError::Js(e.to_string())
}

// The views' canvases (cart-pole, deep RL, policy search): which one to
// draw now, and how a failure is told.

/// Tells the console that drawing `what` failed (the page goes on).
pub fn report(what: &str, r: Result<(), DrawError>) {
    if let Err(e) = r {
        web_sys::console::error_1(&format!("drawing the {what} failed: {e}").into());
    }
}

/// The canvas when it exists and is laid out.
pub fn canvas(r: &NodeRef) -> Option<HtmlCanvasElement> {
    r.cast::<HtmlCanvasElement>()
        .filter(|c| c.get_bounding_client_rect().width() > 0.0)
}

/// A canvas whose backing store no longer matches its size (new or resized)
/// must be drawn again even if its data did not change.
pub fn resized(c: &HtmlCanvasElement) -> bool {
    let dpr = web_sys::window()
        .map(|w| w.device_pixel_ratio())
        .unwrap_or(1.0)
        .max(1.0);
    let rect = c.get_bounding_client_rect();
    c.width() != (rect.width().max(1.0) * dpr).round() as u32
        || c.height() != (rect.height().max(1.0) * dpr).round() as u32
}
