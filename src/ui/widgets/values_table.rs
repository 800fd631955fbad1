//! The whole grid's values as a table, on demand: what a big grid's
//! windowed overlay (see [`super::grid_view`]) does not expose cell by cell.
//! The table is built only while the disclosure is open.

use crate::gridworld::Gridworld;
use crate::i18n::{fmt_num, tr, with_minus, Text};
use crate::ui::hooks::use_lang;
use std::rc::Rc;
use yew::prelude::*;

#[derive(Properties, PartialEq)]
pub struct ValuesTableProps {
    pub grid: Rc<Gridworld>,
    pub utility: Rc<Vec<f64>>,
    pub decimals: usize,
}

#[component]
pub fn ValuesTable(props: &ValuesTableProps) -> Html {
    let lang = use_lang();
    let open = use_state(|| false);
    let ontoggle = {
        let open = open.clone();
        Callback::from(move |e: Event| {
            let details: web_sys::HtmlDetailsElement = e.target_unchecked_into();
            open.set(details.open());
        })
    };
    let g = &props.grid;
    let table = (*open).then(|| {
        let head = (0..g.cols()).map(|c| html! { <th scope="col">{c + 1}</th> });
        let rows = (0..g.rows()).map(|r| {
            let cells = (0..g.cols()).map(|c| {
                let i = r * g.cols() + c;
                if g.cells()[i].is_wall() {
                    html! { <td class="wall">{"■"}</td> }
                } else {
                    html! { <td>{if props.utility[i].is_nan() { "?".to_string() } else { with_minus(&fmt_num(lang, props.utility[i], props.decimals)) }}</td> }
                }
            });
            html! { <tr><th scope="row">{r + 1}</th>{ for cells }</tr> }
        });
        html! {
            <div class="values-table-scroll">
                <table class="values-table">
                    <caption>{Text::new("values-table-caption").arg("name", g.name()).render(lang)}</caption>
                    <thead><tr><th scope="col">{tr(lang, "values-table-row-col")}</th>{ for head }</tr></thead>
                    <tbody>{ for rows }</tbody>
                </table>
            </div>
        }
    });
    html! {
        <details class="values-table-box" {ontoggle}>
            <summary>{tr(lang, "values-table-open")}</summary>
            { for table }
        </details>
    }
}
