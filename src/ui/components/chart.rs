//! The convergence chart and the selected cell's utility over sweeps, drawn
//! with plotters; both redraw live as sweeps are recorded.

use crate::ui::draw::chart::{draw_convergence, draw_series};
use std::rc::Rc;
use web_sys::HtmlCanvasElement;
use yew::prelude::*;

#[derive(Properties, PartialEq)]
pub struct ChartProps {
    /// max |ΔU| of each recorded sweep.
    pub residuals: Rc<Vec<f64>>,
    /// The stopping threshold ε(1 − γ)/γ (None when γ = 0).
    pub threshold: Option<f64>,
    /// The selected cell's utility at U_0 and after each recorded sweep.
    pub cell: Option<(AttrValue, Rc<Vec<f64>>)>,
}

#[component]
pub fn Charts(props: &ChartProps) -> Html {
    let convergence = use_node_ref();
    let cell = use_node_ref();
    {
        let canvas = convergence.clone();
        use_effect_with(
            (props.residuals.clone(), props.threshold),
            move |(residuals, threshold)| {
                if let Some(el) = canvas.cast::<HtmlCanvasElement>() {
                    if let Err(e) = draw_convergence(&el, residuals, *threshold) {
                        web_sys::console::error_1(&format!("drawing the convergence chart failed: {e}").into());
                    }
                }
            },
        );
    }
    {
        let canvas = cell.clone();
        use_effect_with(props.cell.clone(), move |data| {
            if let (Some(el), Some((title, values))) = (canvas.cast::<HtmlCanvasElement>(), data) {
                if let Err(e) = draw_series(&el, values, title) {
                    web_sys::console::error_1(&format!("drawing the utility chart failed: {e}").into());
                }
            }
        });
    }
    html! {
        <section class="charts" aria-label="Convergence charts">
            <canvas ref={convergence} class="chart" role="img" data-points={props.residuals.len().to_string()}
                aria-label={format!("Convergence: max |ΔU| over {} recorded sweeps, log scale", props.residuals.len())}></canvas>
            if let Some((title, values)) = &props.cell {
                <canvas ref={cell} class="chart" role="img" data-points={values.len().to_string()} aria-label={title.to_string()}></canvas>
            }
        </section>
    }
}
