//! The gridworld: each open cell coloured by its utility, the value printed,
//! the greedy action(s) as arrows, walls dark, terminals marked with their
//! reward, the start marked.
//!
//! Markup contract (used by the tests and by screen readers): the grid is
//! `role="grid"` with rows of `role="gridcell"` cells carrying `data-row`,
//! `data-col` (0-based, top row 0), and for open and terminal cells
//! `data-utility` (full precision) and `data-policy` (`up|right|down|left`,
//! empty for terminals).

use crate::gridworld::{Action, Cell, Gridworld};
use crate::report::fmt_value;
use crate::solve::Greedy;
use crate::ui::palette;
use std::rc::Rc;
use yew::prelude::*;

#[derive(Properties, PartialEq)]
pub struct GridViewProps {
    pub grid: Rc<Gridworld>,
    pub utility: Rc<Vec<f64>>,
    pub greedy: Rc<Greedy>,
    pub decimals: usize,
}

/// The arrow polygon for an action in a 100 × 100 cell, near its edge.
fn arrow_points(a: Action) -> &'static str {
    match a {
        Action::Up => "50,5 39,19 61,19",
        Action::Right => "95,50 81,39 81,61",
        Action::Down => "50,95 39,81 61,81",
        Action::Left => "5,50 19,39 19,61",
    }
}

#[component]
pub fn GridView(props: &GridViewProps) -> Html {
    let g = &props.grid;
    let u = &props.utility;
    let scale = palette::scale((0..g.cells().len()).filter(|&i| !g.cells()[i].is_wall()).map(|i| u[i]));
    let style = format!("--rows: {}; --cols: {};", g.rows(), g.cols());
    let rows = (0..g.rows()).map(|r| {
        let cells = (0..g.cols()).map(|c| {
            let i = g.index(r, c);
            let cell = g.cell(r, c);
            let place = format!("row {}, column {}", r + 1, c + 1);
            if cell.is_wall() {
                return html! {
                    <div role="gridcell" class="cell wall" data-row={r.to_string()} data-col={c.to_string()}
                        aria-label={format!("{place}: wall")}></div>
                };
            }
            let value = u[i];
            let text = fmt_value(value, props.decimals);
            let colour = format!("background-color: {};", palette::fill(value, scale));
            let light = palette::light_text(value, scale);
            let mut class = classes!("cell", light.then_some("light"));
            match cell {
                Cell::Terminal(reward) => {
                    class.push("terminal");
                    let reward_text = format!("{reward:+}");
                    let label = format!("{place}: terminal, reward {reward_text}, utility {}", fmt_value(value, 3));
                    html! {
                        <div role="gridcell" class={class} style={colour} data-row={r.to_string()} data-col={c.to_string()}
                            data-utility={value.to_string()} data-policy="" aria-label={label}>
                            <span class="reward-badge">{reward_text}</span>
                            <span class="value">{text}</span>
                        </div>
                    }
                }
                _ => {
                    let ties: Vec<Action> = props.greedy.ties[i].iter().map(|&a| Action::from_index(a)).collect();
                    let policy = props.greedy.action[i].map(|a| Action::from_index(a).name()).unwrap_or("");
                    let best = if ties.is_empty() {
                        String::new()
                    } else {
                        let names: Vec<&str> = ties.iter().map(|a| a.name()).collect();
                        format!(", best action {}", names.join(" or "))
                    };
                    let own = match cell {
                        Cell::Reward(r) => format!(", reward {r:+}"),
                        Cell::Start => ", start".to_string(),
                        _ => String::new(),
                    };
                    if let Cell::Reward(_) = cell {
                        class.push("reward-cell");
                    }
                    let label = format!("{place}{own}: utility {}{best}", fmt_value(value, 3));
                    let ties_attr: Vec<&str> = ties.iter().map(|a| a.name()).collect();
                    html! {
                        <div role="gridcell" class={class} style={colour} data-row={r.to_string()} data-col={c.to_string()}
                            data-utility={value.to_string()} data-policy={policy} data-ties={ties_attr.join(" ")}
                            aria-label={label}>
                            <svg class="arrows" viewBox="0 0 100 100" aria-hidden="true">
                                { for ties.iter().map(|&a| html! { <polygon points={arrow_points(a)} /> }) }
                            </svg>
                            if cell == Cell::Start { <span class="start-badge">{"S"}</span> }
                            if let Cell::Reward(r) = cell { <span class="reward-badge">{format!("r {r:+}")}</span> }
                            <span class="value">{text}</span>
                        </div>
                    }
                }
            }
        });
        html! { <div role="row" class="grid-row">{ for cells }</div> }
    });
    html! {
        <div class="grid" role="grid" aria-label={format!("{}: utilities and best actions", g.name())} style={style}>
            { for rows }
        </div>
    }
}
