//! The learning curve of inverse RL (MaxEnt's log-likelihood of the
//! demonstrated actions, the projection's distance), drawn at the next
//! animation frame (so a run redraws it at most once a frame).

use crate::ui::draw::demos::{draw_objective, ObjectiveCurve};
use crate::ui::hooks::{use_next_frame, use_size};
use std::rc::Rc;
use web_sys::HtmlCanvasElement;
use yew::prelude::*;

#[derive(Properties, PartialEq)]
pub struct ObjectiveChartProps {
    /// The value after each iteration ([`crate::demos::lab::DemosLab::chart_values`]).
    pub values: Rc<Vec<f64>>,
    pub title: AttrValue,
    pub x_label: AttrValue,
    /// What the canvas shows, with its numbers.
    pub label: AttrValue,
}

#[component]
pub fn ObjectiveChart(props: &ObjectiveChartProps) -> Html {
    let canvas = use_node_ref();
    let next_frame = use_next_frame();
    let size = use_size(canvas.clone());
    {
        let canvas = canvas.clone();
        use_effect_with(
            (props.values.clone(), props.title.clone(), props.x_label.clone(), size),
            move |(values, title, x_label, _)| {
                let (values, title, x_label) = (values.clone(), title.clone(), x_label.clone());
                next_frame.schedule(move || {
                    if let Some(el) = canvas.cast::<HtmlCanvasElement>() {
                        let curve = ObjectiveCurve {
                            values: &values,
                            title: &title,
                            x_label: &x_label,
                        };
                        if let Err(e) = draw_objective(&el, &curve) {
                            web_sys::console::error_1(&format!("drawing the learning curve failed: {e}").into());
                        }
                        let _ = el.set_attribute("data-drawn-points", &values.len().to_string());
                    }
                });
            },
        );
    }
    html! {
        <canvas ref={canvas} class="chart demos-chart" role="img" aria-label={props.label.clone()}
            data-points={props.values.len().to_string()}></canvas>
    }
}
