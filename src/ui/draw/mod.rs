//! Pure drawing functions: `draw_*(canvas, data) -> Result<(), DrawError>`,
//! called from `use_effect_with`. The canvas backing store is sized from its
//! CSS size times the device pixel ratio, so drawings are crisp on HiDPI.

pub mod cartpole;
pub mod chart;
pub mod grid;
pub mod learning;

use thiserror::Error;
use wasm_bindgen::{JsCast, JsValue};
use web_sys::{CanvasRenderingContext2d, HtmlCanvasElement};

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
    let dpr = web_sys::window()
        .map(|w| w.device_pixel_ratio())
        .unwrap_or(1.0)
        .max(1.0);
    let rect = canvas.get_bounding_client_rect();
    let (w, h) = (rect.width().max(1.0), rect.height().max(1.0));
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

/// Sizes the backing store to CSS size × device pixel ratio with the
/// identity transform (plotters draws in device pixels) and returns the ratio.
pub fn size_for_plotters(canvas: &HtmlCanvasElement) -> f64 {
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
    dpr
}

/// A plotters error as a [`DrawError`].
pub fn plot_error<E: std::fmt::Display>(e: E) -> DrawError {
    DrawError::Js(e.to_string())
}
