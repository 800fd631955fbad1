//! The colour legend: the diverging scale from −max|U| to +max|U|.

use crate::report::fmt_value;
use crate::ui::palette;
use yew::prelude::*;

#[derive(Properties, PartialEq)]
pub struct LegendProps {
    /// max |U| on the grid.
    pub scale: f64,
    pub decimals: usize,
}

#[component]
pub fn Legend(props: &LegendProps) -> Html {
    let s = props.scale;
    let stops: Vec<String> = (0..=20)
        .map(|k| {
            let v = -s + 2.0 * s * k as f64 / 20.0;
            format!("{} {}%", palette::fill(v, s), k * 5)
        })
        .collect();
    let style = format!("background: linear-gradient(to right, {});", stops.join(", "));
    html! {
        <figure class="legend" aria-label="Colour scale of the utilities">
            <div class="legend-bar" style={style}></div>
            <figcaption class="legend-labels">
                <span>{fmt_value(-s, props.decimals)}</span>
                <span>{"U = 0"}</span>
                <span>{format!("+{}", fmt_value(s, props.decimals))}</span>
            </figcaption>
        </figure>
    }
}
