//! The convergence chart and the selected cell's utility over sweeps
//! ([`crate::ui::draw::chart`]); both redraw live as sweeps are recorded. Drawing waits for
//! the next animation frame, so a burst of steps (Run at 60 sweeps/s) costs
//! one chart drawing per frame, after the grid has been redrawn.

use crate::i18n::{tr, Text};
use crate::ui::draw::chart::{draw_convergence, draw_series};
use crate::ui::draw::Labels;
use crate::ui::hooks::{now_ms, use_lang, use_next_frame, use_size};
use std::rc::Rc;
use web_sys::HtmlCanvasElement;
use yew::prelude::*;

#[derive(Properties, PartialEq)]
pub struct ChartProps {
    /// max |ΔU| of each recorded sweep.
    pub residuals: Rc<Vec<f64>>,
    /// The stopping threshold ε(1 − γ)/γ (None when γ = 0).
    pub threshold: Option<f64>,
    /// The selected cell's utility at U_0 and after each recorded sweep, with its title.
    pub cell: Option<(AttrValue, Rc<Vec<f64>>)>,
}

#[component]
pub fn Charts(props: &ChartProps) -> Html {
    let section = use_node_ref();
    let convergence = use_node_ref();
    let cell = use_node_ref();
    let next_frame = use_next_frame();
    let lang = use_lang();
    let size_tick = use_size(section.clone());
    {
        let (section, convergence, cell) = (section.clone(), convergence.clone(), cell.clone());
        let deps = (
            props.residuals.clone(),
            props.threshold,
            props.cell.clone(),
            size_tick,
            lang,
        );
        use_effect_with(deps, move |(residuals, threshold, series, _, lang)| {
            let (residuals, threshold, series, lang) = (residuals.clone(), *threshold, series.clone(), *lang);
            next_frame.schedule(move || {
                let (title, x) = (tr(lang, "chart-convergence-title"), tr(lang, "chart-sweep"));
                let t0 = now_ms();
                if let Some(el) = convergence.cast::<HtmlCanvasElement>() {
                    if let Err(e) = draw_convergence(&el, &residuals, threshold, Labels { title: &title, x: &x }) {
                        web_sys::console::error_1(&format!("drawing the convergence chart failed: {e}").into());
                    }
                }
                if let (Some(el), Some((title, values))) = (cell.cast::<HtmlCanvasElement>(), &series) {
                    if let Err(e) = draw_series(&el, values, Labels { title, x: &x }, lang) {
                        web_sys::console::error_1(&format!("drawing the utility chart failed: {e}").into());
                    }
                }
                if let Some(el) = section.cast::<web_sys::Element>() {
                    let _ = el.set_attribute("data-draw-ms", &format!("{:.2}", now_ms() - t0));
                    let _ = el.set_attribute("data-drawn-points", &residuals.len().to_string());
                }
            });
        });
    }
    html! {
        <section class="charts" aria-label={tr(lang, "chart-section")} ref={section}>
            <canvas ref={convergence} class="chart" role="img" data-points={props.residuals.len().to_string()}
                aria-label={Text::new("chart-convergence-label").arg("n", props.residuals.len()).render(lang)}></canvas>
            if let Some((title, values)) = &props.cell {
                <canvas ref={cell} class="chart" role="img" data-points={values.len().to_string()} aria-label={title.to_string()}></canvas>
            }
        </section>
    }
}
