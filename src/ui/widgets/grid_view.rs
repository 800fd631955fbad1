//! The gridworld view: a canvas drawing (see [`crate::ui::draw::grid`]) under
//! a transparent overlay of one element per cell that carries the semantics.
//!
//! Markup contract (used by the tests and by screen readers): the grid is
//! `role="grid"` with rows of `role="gridcell"` cells carrying `data-row`,
//! `data-col` (0-based, top row 0), and for open and terminal cells
//! `data-utility` (full precision) and `data-policy` (`up|right|down|left`,
//! empty for terminals; `data-ties` lists every tied action), and an
//! `aria-label` a screen reader can speak.

use crate::gridworld::{Action, Cell, Gridworld};
use crate::i18n::{Lang, Text};
use crate::report::cell_label;
use crate::solve::Greedy;
use crate::ui::draw::grid::{draw_grid, GridPicture};
use crate::ui::hooks::{now_ms, use_lang};
use std::rc::Rc;
use web_sys::HtmlCanvasElement;
use yew::prelude::*;

#[derive(Properties, PartialEq)]
pub struct GridViewProps {
    pub grid: Rc<Gridworld>,
    pub utility: Rc<Vec<f64>>,
    pub greedy: Rc<Greedy>,
    pub decimals: usize,
    /// The state being backed up and its successors (highlighted).
    #[prop_or_default]
    pub current: Option<usize>,
    #[prop_or_default]
    pub successors: Rc<Vec<usize>>,
    /// The selected cell.
    #[prop_or_default]
    pub selected: Option<usize>,
    /// A successor hovered in the explain panel.
    #[prop_or_default]
    pub hover: Option<usize>,
    /// States whose action changed in the last policy improvement.
    #[prop_or_default]
    pub changed: Rc<Vec<usize>>,
    /// Q(s, a) per cell: shown as triangles when given.
    #[prop_or_default]
    pub q: Option<Rc<Vec<Option<[f64; 4]>>>>,
    /// A cell was clicked or chosen with the keyboard.
    #[prop_or_default]
    pub on_select: Callback<usize>,
    /// The grid's accessible name (default: "<layout>: utilities and best actions").
    #[prop_or_default]
    pub label: Option<AttrValue>,
    /// Mouse down on a cell (painting starts), and the mouse entering a cell.
    #[prop_or_default]
    pub on_press: Callback<usize>,
    #[prop_or_default]
    pub on_enter: Callback<usize>,
}

/// What the overlay's structure depends on: the size and the cells, not
/// the parameters (a slider move must not rebuild 900 elements).
#[derive(Debug, Clone, PartialEq)]
pub struct Shape {
    rows: usize,
    cols: usize,
    cells: Vec<Cell>,
}

impl Shape {
    pub fn of(g: &Gridworld) -> Self {
        Shape {
            rows: g.rows(),
            cols: g.cols(),
            cells: g.cells().to_vec(),
        }
    }
    fn rows(&self) -> usize {
        self.rows
    }
    fn cols(&self) -> usize {
        self.cols
    }
    fn index(&self, r: usize, c: usize) -> usize {
        r * self.cols + c
    }
    fn cell(&self, r: usize, c: usize) -> Cell {
        self.cells[r * self.cols + c]
    }
}

#[component]
pub fn GridView(props: &GridViewProps) -> Html {
    let canvas = use_node_ref();
    let lang = use_lang();
    // Redraw at the canvas's size whenever it changes.
    let size_tick = crate::ui::hooks::use_size(canvas.clone());
    let overlay = use_node_ref();
    // What was last written into each overlay cell, to write only changes.
    // (The overlay's DOM is rebuilt only when the grid's shape changes, so
    // this cache too is kept across parameter changes.)
    let written = use_mut_ref(|| (None::<Shape>, Vec::<[String; 7]>::new()));
    {
        let written = written.clone();
        let canvas = canvas.clone();
        let overlay = overlay.clone();
        let deps = (
            props.grid.clone(),
            props.utility.clone(),
            props.greedy.clone(),
            props.decimals,
            props.current,
            props.successors.clone(),
            props.selected,
            props.hover,
            props.changed.clone(),
            props.q.clone(),
            size_tick,
            lang,
        );
        use_effect_with(
            deps,
            move |(grid, utility, greedy, decimals, current, successors, selected, hover, changed, q, _, lang)| {
                let t0 = now_ms();
                if let Some(el) = canvas.cast::<HtmlCanvasElement>() {
                    let pic = GridPicture {
                        grid,
                        utility,
                        ties: &greedy.ties,
                        decimals: *decimals,
                        current: *current,
                        successors,
                        selected: *selected,
                        hover: *hover,
                        changed,
                        q: q.as_ref().map(|q| q.as_slice()),
                        values: true,
                        lang: *lang,
                    };
                    if let Err(e) = draw_grid(&el, &pic) {
                        web_sys::console::error_1(&format!("drawing the grid failed: {e}").into());
                    }
                    let _ = el.set_attribute("data-draw-ms", &format!("{:.2}", now_ms() - t0));
                }
                if let Some(root) = overlay.cast::<web_sys::Element>() {
                    let mut cache = written.borrow_mut();
                    let shape = Shape::of(grid);
                    if cache.0.as_ref() != Some(&shape) {
                        *cache = (Some(shape), vec![Default::default(); grid.cells().len()]);
                    }
                    let data = CellData {
                        grid,
                        utility,
                        greedy,
                        current: *current,
                        changed,
                        lang: *lang,
                    };
                    write_cell_data(&root, &data, &mut cache.1);
                    // When the redraw (canvas and overlay) finished, for the speed budgets.
                    let _ = root.set_attribute("data-drawn-at", &format!("{:.3}", now_ms()));
                }
            },
        );
    }
    let g = &props.grid;
    let style = format!("--rows: {}; --cols: {};", g.rows(), g.cols());
    // The overlay's structure depends only on the grid and the selection; the
    // per-cell values are written straight into it after each render
    // ([`write_cell_data`]), which keeps a slider move on a 30 × 30 grid
    // inside one frame.
    let cells = {
        let on_select = props.on_select.clone();
        let on_press = props.on_press.clone();
        let on_enter = props.on_enter.clone();
        use_memo(
            (Shape::of(&props.grid), props.selected, lang),
            move |(shape, selected, lang)| {
                let g = shape;
                let rows = (0..g.rows()).map(|r| {
                let cells = (0..g.cols()).map(|c| {
                    let i = g.index(r, c);
                    let onmousedown = {
                        let on_press = on_press.clone();
                        Callback::from(move |e: MouseEvent| {
                            e.prevent_default();
                            on_press.emit(i)
                        })
                    };
                    let onmouseenter = {
                        let on_enter = on_enter.clone();
                        Callback::from(move |_: MouseEvent| on_enter.emit(i))
                    };
                    if g.cell(r, c).is_wall() {
                        return html! {
                            <div role="gridcell" class="cell wall" data-row={r.to_string()} data-col={c.to_string()}
                                aria-label={Text::new("cell-wall").arg("row", r + 1).arg("col", c + 1).render(*lang)} {onmousedown} {onmouseenter}></div>
                        };
                    }
                    let onclick = {
                        let on_select = on_select.clone();
                        Callback::from(move |_: MouseEvent| on_select.emit(i))
                    };
                    let is_selected = *selected == Some(i);
                    html! {
                        <div role="gridcell" class={classes!("cell", is_selected.then_some("selected"))}
                            data-row={r.to_string()} data-col={c.to_string()} aria-selected={is_selected.to_string()}
                            {onclick} {onmousedown} {onmouseenter}></div>
                    }
                });
                html! { <div role="row" class="grid-row">{ for cells }</div> }
            });
                html! { <>{ for rows }</> }
            },
        )
    };
    html! {
        <div class="grid-box" style={style}>
            <canvas ref={canvas} class="grid-canvas" aria-hidden="true"></canvas>
            <div class="grid" role="grid" ref={overlay} aria-label={props.label.clone().unwrap_or_else(|| Text::new("grid-label").arg("name", g.name()).render(lang).into())}>
                { (*cells).clone() }
            </div>
        </div>
    }
}

/// What the overlay's cells say.
struct CellData<'a> {
    grid: &'a Gridworld,
    utility: &'a [f64],
    greedy: &'a Greedy,
    current: Option<usize>,
    changed: &'a [usize],
    lang: Lang,
}

/// Writes `data-utility`, `data-policy`, `data-ties`, `data-current`,
/// `data-changed` and the `aria-label` of every non-wall cell of the
/// overlay, in one batch of the cells that changed since the last write.
fn write_cell_data(root: &web_sys::Element, data: &CellData, written: &mut [[String; 7]]) {
    use crate::ui::batch::{write_cells, FIELD, RECORD, SAME};
    let CellData {
        grid: g,
        utility: u,
        greedy,
        current,
        changed,
        lang,
    } = *data;
    let mut payload = String::new();
    let flag = |on: bool| if on { "1" } else { "0" }.to_string();
    for i in 0..g.cells().len() {
        let (r, c) = g.position(i);
        let values: [String; 7] = if g.cells()[i].is_wall() {
            // A cell painted into a wall loses the attributes it had as an open cell.
            let label = cell_label(g, r, c, 0.0, &[], lang);
            [
                String::new(),
                String::new(),
                String::new(),
                label,
                flag(false),
                flag(false),
                "w".into(),
            ]
        } else {
            let ties = &greedy.ties[i];
            let policy = greedy.action[i].map(|a| Action::from_index(a).name()).unwrap_or("");
            let names: Vec<&str> = ties.iter().map(|&a| Action::from_index(a).name()).collect();
            [
                u[i].to_string(),
                policy.to_string(),
                names.join(" "),
                cell_label(g, r, c, u[i], ties, lang),
                flag(current == Some(i)),
                flag(changed.contains(&i)),
                "o".into(),
            ]
        };
        if written[i] != values {
            // Only the fields that changed; the kind (wall or open) always.
            let kind_changed = written[i][6] != values[6];
            payload.push_str(&i.to_string());
            for (k, v) in values.iter().enumerate() {
                payload.push(FIELD);
                if k < 6 && !kind_changed && written[i][k] == *v {
                    payload.push(SAME);
                } else {
                    payload.push_str(v);
                }
            }
            payload.push(RECORD);
            written[i] = values;
        }
    }
    write_cells(root, &payload);
}
