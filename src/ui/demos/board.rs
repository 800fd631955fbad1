//! One grid of the Demonstrations view: the shared [`GridView`] (a heat map
//! of the values it is given, arrows, the semantic overlay) with, when
//! asked, a canvas layer of our own on top (paths, walks, the agent, the
//! start, the unseen cells — [`draw_demo_layer`]), and its cells' spoken
//! labels and data attributes set to what this grid shows (the grid view
//! speaks of utilities; here a cell may hold a count, a reward or a
//! visitation frequency).

use crate::demos::PathEdge;
use crate::gridworld::Gridworld;
use crate::solve::Greedy;
use crate::ui::draw::demos::{draw_demo_layer, DemoLayer};
use crate::ui::hooks::use_size;
use crate::ui::widgets::GridView;
use std::rc::Rc;
use wasm_bindgen::JsCast;
use web_sys::{HtmlCanvasElement, HtmlElement};
use yew::prelude::*;

/// What the layer over the grid shows.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Layer {
    pub opaque: bool,
    pub terminals: bool,
    pub edges: Rc<Vec<PathEdge>>,
    pub current: Vec<(usize, usize)>,
    pub walk: Vec<(usize, usize)>,
    pub walk_colour: &'static str,
    pub agent: Option<(usize, usize)>,
    pub start: Option<(usize, usize)>,
    pub unseen: Rc<Vec<bool>>,
}

#[derive(Properties, PartialEq)]
pub struct BoardProps {
    pub grid: Rc<Gridworld>,
    /// The values the grid view colours the cells by and prints.
    pub utility: Rc<Vec<f64>>,
    pub greedy: Rc<Greedy>,
    pub decimals: usize,
    /// The grid's accessible name.
    pub label: AttrValue,
    /// Each cell's spoken label (row-major).
    pub cell_labels: Rc<Vec<String>>,
    /// Extra data attributes per cell: (name, values row-major).
    #[prop_or_default]
    pub cell_data: Rc<Vec<(&'static str, Vec<String>)>>,
    #[prop_or_default]
    pub layer: Option<Rc<Layer>>,
    #[prop_or_default]
    pub on_select: Callback<usize>,
    /// Changes when the page layout around the grid changes (redraw then).
    #[prop_or_default]
    pub layout: AttrValue,
    #[prop_or_default]
    pub class: Classes,
}

#[component]
pub fn Board(props: &BoardProps) -> Html {
    let wrap = use_node_ref();
    let canvas = use_node_ref();
    let size = use_size(wrap.clone());
    // What this board last wrote into each overlay cell, by attribute.
    let written = use_mut_ref(|| (None::<Rc<Gridworld>>, Vec::<Vec<String>>::new()));
    {
        let (wrap, canvas) = (wrap.clone(), canvas.clone());
        let deps = (props.grid.clone(), props.layer.clone(), size, props.layout.clone());
        use_effect_with(deps, move |(grid, layer, _, _)| {
            let (Some(wrap), Some(canvas)) = (wrap.cast::<web_sys::Element>(), canvas.cast::<HtmlCanvasElement>())
            else {
                return;
            };
            let Some(layer) = layer else { return };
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
            let pic = DemoLayer {
                grid,
                opaque: layer.opaque,
                terminals: layer.terminals,
                edges: &layer.edges,
                current: &layer.current,
                walk: &layer.walk,
                walk_colour: layer.walk_colour,
                agent: layer.agent,
                start: layer.start,
                unseen: &layer.unseen,
            };
            if let Err(e) = draw_demo_layer(&canvas, &pic) {
                web_sys::console::error_1(&format!("drawing the demonstrations failed: {e}").into());
            }
            let _ = canvas.set_attribute("data-drawn", "true");
        });
    }
    {
        // After the grid view has written its cells (a child's effects run
        // first): our labels where the cell does not have them (the grid
        // view rewrites a label when its value changes), and our data where
        // it changed since we wrote it.
        let wrap = wrap.clone();
        let deps = (
            props.grid.clone(),
            props.utility.clone(),
            props.greedy.clone(),
            props.cell_labels.clone(),
            props.cell_data.clone(),
        );
        let written = written.clone();
        use_effect_with(deps, move |(grid, _, _, labels, data)| {
            let Some(root) = wrap.cast::<web_sys::Element>() else {
                return;
            };
            let Ok(cells) = root.query_selector_all("[role=gridcell]") else {
                return;
            };
            let mut written = written.borrow_mut();
            let n = grid.cells().len();
            if written.0.as_ref() != Some(grid) || written.1.first().is_some_and(|c| c.len() != data.len()) {
                *written = (Some(grid.clone()), vec![vec![String::new(); data.len()]; n]);
            }
            let shown = (cells.length() as usize).min(n);
            for (i, cached) in written.1.iter_mut().enumerate().take(shown) {
                let Some(el) = cells.item(i as u32).and_then(|c| c.dyn_into::<web_sys::Element>().ok()) else {
                    continue;
                };
                if let Some(label) = labels.get(i) {
                    if el.get_attribute("aria-label").as_deref() != Some(label.as_str()) {
                        let _ = el.set_attribute("aria-label", label);
                    }
                }
                for (k, (name, values)) in data.iter().enumerate() {
                    if let Some(v) = values.get(i) {
                        if cached[k] != *v {
                            let _ = el.set_attribute(name, v);
                            cached[k] = v.clone();
                        }
                    }
                }
            }
        });
    }
    html! {
        <div class={classes!("demos-grid", props.class.clone())} ref={wrap}>
            <GridView grid={props.grid.clone()} utility={props.utility.clone()} greedy={props.greedy.clone()}
                decimals={props.decimals} on_select={props.on_select.clone()} label={Some(props.label.clone())} />
            if props.layer.is_some() {
                <canvas ref={canvas} class="agent-layer demos-layer" aria-hidden="true"></canvas>
            }
        </div>
    }
}
