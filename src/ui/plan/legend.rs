//! The colour legend: the diverging scale from −max|U| to +max|U|.

use crate::i18n::{fmt_num, tr};
use crate::ui::hooks::use_lang;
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
    let lang = use_lang();
    html! {
        <figure class="legend" aria-label={tr(lang, "legend-label")}>
            <div class="legend-bar" style={style}></div>
            <figcaption class="legend-labels">
                <span>{fmt_num(lang, -s, props.decimals)}</span>
                <span>{"U = 0"}</span>
                <span>{format!("+{}", fmt_num(lang, s, props.decimals))}</span>
            </figcaption>
        </figure>
    }
}
