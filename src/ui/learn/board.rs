//! One learner's grid: the shared [`GridView`] (values or Q-triangles,
//! greedy arrows, the semantic overlay the tests read) with a canvas of our
//! own on top of it for the agent, its last move and the visit heat map.

use crate::gridworld::Gridworld;
use crate::solve::Greedy;
use crate::ui::draw::learning::{draw_agent_layer, AgentLayer};
use crate::ui::widgets::GridView;
use std::rc::Rc;
use wasm_bindgen::JsCast;
use web_sys::{HtmlCanvasElement, HtmlElement};
use yew::prelude::*;

#[derive(Properties, PartialEq)]
pub struct BoardProps {
    pub grid: Rc<Gridworld>,
    pub utility: Rc<Vec<f64>>,
    pub greedy: Rc<Greedy>,
    pub decimals: usize,
    #[prop_or_default]
    pub q: Option<Rc<Vec<Option<[f64; 4]>>>>,
    #[prop_or_default]
    pub selected: Option<usize>,
    #[prop_or_default]
    pub on_select: Callback<usize>,
    #[prop_or_default]
    pub agent: Option<usize>,
    #[prop_or_default]
    pub previous: Option<usize>,
    /// Per-action values drawn as a heat map over the values when given:
    /// visit counts N(s, a) or eligibility traces e(s, a).
    #[prop_or_default]
    pub heat: Option<Rc<Vec<[f64; 4]>>>,
    /// Decimals of the heat map's numbers, and what it shows ("visits" or "traces").
    #[prop_or_default]
    pub heat_decimals: usize,
    #[prop_or_default]
    pub heat_kind: AttrValue,
    pub colour: AttrValue,
    /// Changes when the page layout around the grid changes (redraw then).
    #[prop_or_default]
    pub layout: AttrValue,
    /// The grid's accessible name.
    #[prop_or_default]
    pub label: Option<AttrValue>,
}

#[component]
pub fn Board(props: &BoardProps) -> Html {
    let wrap = use_node_ref();
    let layer = use_node_ref();
    let size_tick = crate::ui::hooks::use_size(wrap.clone());
    {
        let (wrap, layer) = (wrap.clone(), layer.clone());
        let deps = (
            props.grid.clone(),
            props.agent,
            props.previous,
            props.heat.clone(),
            props.heat_decimals,
            props.colour.clone(),
            size_tick,
            props.q.is_some(),
            props.layout.clone(),
        );
        use_effect_with(
            deps,
            move |(grid, agent, previous, visits, heat_decimals, colour, _, q_shown, _)| {
                let (Some(wrap), Some(canvas)) = (wrap.cast::<web_sys::Element>(), layer.cast::<HtmlCanvasElement>())
                else {
                    return;
                };
                // Cover the grid's own box exactly, wherever the layout put it.
                if let Some(b) = wrap
                    .query_selector(".grid-box")
                    .ok()
                    .flatten()
                    .and_then(|b| b.dyn_into::<HtmlElement>().ok())
                {
                    let style = format!(
                        "left: {}px; top: {}px; width: {}px; height: {}px;",
                        b.offset_left(),
                        b.offset_top(),
                        b.offset_width(),
                        b.offset_height()
                    );
                    let _ = canvas.set_attribute("style", &style);
                }
                let pic = AgentLayer {
                    grid,
                    agent: *agent,
                    previous: *previous,
                    heat: visits.as_ref().map(|v| v.as_slice()),
                    heat_decimals: *heat_decimals,
                    colour,
                    centred: *q_shown || visits.is_some(),
                };
                if let Err(e) = draw_agent_layer(&canvas, &pic) {
                    web_sys::console::error_1(&format!("drawing the agent failed: {e}").into());
                }
            },
        );
    }
    html! {
        <div class="learn-grid" ref={wrap} data-agent={props.agent.map(|s| s.to_string()).unwrap_or_default()}
            data-heat={props.heat.is_some().to_string()} data-heat-kind={props.heat_kind.clone()}
            data-q={props.q.is_some().to_string()}>
            <GridView grid={props.grid.clone()} utility={props.utility.clone()} greedy={props.greedy.clone()}
                decimals={props.decimals} q={props.q.clone()} selected={props.selected} on_select={props.on_select.clone()}
                label={props.label.clone()} />
            <canvas ref={layer} class="agent-layer" aria-hidden="true"></canvas>
        </div>
    }
}
