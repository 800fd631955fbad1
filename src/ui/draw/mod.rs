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

use plotters::coord::Shift;
use plotters::prelude::{DrawingArea, IntoDrawingArea, WHITE};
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
