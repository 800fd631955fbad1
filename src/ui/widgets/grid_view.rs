//! The gridworld view: a canvas drawing (see [`crate::ui::draw::grid`]) under
//! a transparent overlay of one element per cell that carries the semantics.
//!
//! Markup contract (used by the tests and by screen readers): the grid is
//! `role="grid"` with rows of `role="gridcell"` cells carrying `data-row`,
//! `data-col` (0-based, top row 0), and for open and terminal cells
//! `data-utility` (full precision) and `data-policy` (`up|right|down|left`,
//! empty for terminals; `data-ties` lists every tied action), and an
//! `aria-label` a screen reader can speak. For the speed budgets the canvas
//! carries `data-draw-ms` (its last drawing) and the grid `data-overlay-ms`
//! (its last overlay write) and `data-drawn-at` (when that redraw ended).
//!
//! **Big grids.** Up to [`FULL_OVERLAY_MAX_CELLS`] cells (32 × 32) every cell
//! has its element. A bigger grid (up to 1000 × 1000) would need that many
//! live elements rewritten on every slider move, so its overlay holds only a
//! window: the selected cell and its neighbours (3 × 3, around the start
//! cell until one is selected), placed over their cells with
//! `aria-rowindex`/`aria-colindex` and `aria-rowcount`/`aria-colcount` for
//! the whole grid (`data-windowed="true"`); the arrow keys move the
//! selection and the window with it, and the whole grid's values are a
//! table on demand (the view's "All values as a table").
//!
//! **Pointer.** Presses and drags are pointer events on the overlay, mapped
//! to the cell under the pointer, so painting works with a finger too (in
//! edit mode the overlay has `touch-action: none`).

use crate::gridworld::{Action, Gridworld};
use crate::i18n::{Lang, Text};
use crate::report::{CellLabels, LabelScratch};
use crate::solve::Greedy;
use crate::ui::draw::grid::{draw_grid, draw_grid_sized, GridPicture};
use crate::ui::hooks::{now_ms, use_lang};
use std::cell::RefCell;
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
    /// A press on a cell (painting starts), and a pressed pointer moving
    /// onto another cell (a mouse drag or a finger).
    #[prop_or_default]
    pub on_press: Callback<usize>,
    #[prop_or_default]
    pub on_enter: Callback<usize>,
    /// Presenter mode: say when the cells are too small to read from the
    /// back of the room ([`crate::plan::presenter`]).
    #[prop_or_default]
    pub presenter: bool,
}

/// Grids up to this many cells get one overlay element per cell.
pub const FULL_OVERLAY_MAX_CELLS: usize = 1024;

/// The cells that have overlay elements: all of a small grid, or the
/// window around `focus` of a big one, as (rows, columns) ranges.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Window {
    pub rows: (usize, usize),
    pub cols: (usize, usize),
    pub windowed: bool,
}

impl Window {
    pub fn of(rows: usize, cols: usize, focus: Option<(usize, usize)>) -> Window {
        if rows * cols <= FULL_OVERLAY_MAX_CELLS {
            return Window {
                rows: (0, rows),
                cols: (0, cols),
                windowed: false,
            };
        }
        let (r, c) = focus.unwrap_or((0, 0));
        let span = |x: usize, n: usize| {
            let lo = x.saturating_sub(1).min(n.saturating_sub(3));
            (lo, (lo + 3).min(n))
        };
        Window {
            rows: span(r.min(rows - 1), rows),
            cols: span(c.min(cols - 1), cols),
            windowed: true,
        }
    }
    /// The grid indices of the window's cells, row by row.
    fn cells(&self, cols: usize) -> Vec<usize> {
        (self.rows.0..self.rows.1)
            .flat_map(|r| (self.cols.0..self.cols.1).map(move |c| r * cols + c))
            .collect()
    }
}

/// The cell under the pointer: the overlay cell at that point, else by
/// the pointer's place in the overlay's box.
fn cell_at(overlay: &web_sys::Element, rows: usize, cols: usize, x: f64, y: f64) -> Option<usize> {
    let document = web_sys::window()?.document()?;
    if let Some(el) = document.element_from_point(x as f32, y as f32) {
        if overlay.contains(Some(&el)) {
            let read = |k: &str| el.get_attribute(k).and_then(|v| v.parse::<usize>().ok());
            if let (Some(r), Some(c)) = (read("data-row"), read("data-col")) {
                return (r < rows && c < cols).then_some(r * cols + c);
            }
        }
    }
    let rect = overlay.get_bounding_client_rect();
    if rect.width() <= 0.0 || rect.height() <= 0.0 {
        return None;
    }
    let fx = (x - rect.left()) / rect.width();
    let fy = (y - rect.top()) / rect.height();
    if !(0.0..1.0).contains(&fx) || !(0.0..1.0).contains(&fy) {
        return None;
    }
    let (r, c) = ((fy * rows as f64) as usize, (fx * cols as f64) as usize);
    Some(r.min(rows - 1) * cols + c.min(cols - 1))
}

#[component]
pub fn GridView(props: &GridViewProps) -> Html {
    let canvas = use_node_ref();
    let lang = use_lang();
    // Redraw at the canvas's size whenever it changes.
    let size_tick = crate::ui::hooks::use_size(canvas.clone());
    let overlay = use_node_ref();
    // What was last written into each overlay cell, to write only changes.
    // (The overlay's elements stay while the grid's size and window do: yew
    // patches a painted cell in place, so this cache is kept across
    // parameter changes and edits.)
    let written = use_mut_ref(|| (None::<(usize, usize, Window)>, Vec::<Written>::new()));
    let g = &props.grid;
    let focus = props
        .selected
        .filter(|&s| s < g.cells().len())
        .map(|s| g.position(s))
        .or_else(|| g.start());
    let window = Window::of(g.rows(), g.cols(), focus);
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
            (lang, window),
        );
        use_effect_with(
            deps,
            move |(
                grid,
                utility,
                greedy,
                decimals,
                current,
                successors,
                selected,
                hover,
                changed,
                q,
                size_tick,
                (lang, window),
            )| {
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
                    let drawn = match size_tick {
                        (w, h) if *w > 0 && *h > 0 => draw_grid_sized(&el, &pic, (*w as f64, *h as f64)),
                        _ => draw_grid(&el, &pic),
                    };
                    if let Err(e) = drawn {
                        web_sys::console::error_1(&format!("drawing the grid failed: {e}").into());
                    }
                    let _ = el.set_attribute("data-draw-ms", &format!("{:.2}", now_ms() - t0));
                }
                if let Some(root) = overlay.cast::<web_sys::Element>() {
                    let mut cache = written.borrow_mut();
                    // The same elements while the grid's size and window stay: a
                    // painted wall rewrites its own cell only (a cell whose kind
                    // changed is written whole, over what yew patched).
                    let key = (grid.rows(), grid.cols(), *window);
                    let cells = window.cells(grid.cols());
                    if cache.0.as_ref() != Some(&key) {
                        *cache = (Some(key), vec![Default::default(); cells.len()]);
                    }
                    let data = CellData {
                        grid,
                        utility,
                        greedy,
                        current: *current,
                        changed,
                        lang: *lang,
                    };
                    let t1 = now_ms();
                    write_cell_data(&root, &data, &cells, &mut cache.1);
                    let t2 = now_ms();
                    // For the speed budgets: how long the overlay took, and
                    // when the redraw (canvas and overlay) finished.
                    let _ = root.set_attribute("data-overlay-ms", &format!("{:.2}", t2 - t1));
                    let _ = root.set_attribute("data-drawn-at", &format!("{t2:.3}"));
                }
            },
        );
    }
    let style = format!("--rows: {}; --cols: {};", g.rows(), g.cols());
    // The overlay's structure depends only on the grid's walls, the window
    // and the selection; the per-cell values are written straight into it
    // after each render ([`write_cell_data`]). One component a row: a slider
    // move re-renders no row, a painted wall the one row it is in.
    let latest_select = use_mut_ref(Callback::<usize>::noop);
    *latest_select.borrow_mut() = props.on_select.clone();
    let rows_html = (window.rows.0..window.rows.1).map(|r| {
        let walls: Vec<bool> = (window.cols.0..window.cols.1).map(|c| g.cell(r, c).is_wall()).collect();
        let selected = props
            .selected
            .filter(|&s| s < g.cells().len() && g.position(s).0 == r)
            .map(|s| g.position(s).1);
        html! {
            <OverlayRow key={r} r={r} cols={window.cols} grid_cols={g.cols()} walls={walls} selected={selected}
                windowed={window.windowed} lang={lang} on_select={latest_select.clone()} />
        }
    });
    // Presses and drags, mapped to the cell under the pointer.
    let last = use_mut_ref(|| None::<usize>);
    let (rows, cols) = (g.rows(), g.cols());
    let onpointerdown = {
        let (overlay, last, on_press) = (overlay.clone(), last.clone(), props.on_press.clone());
        Callback::from(move |e: PointerEvent| {
            if e.button() != 0 {
                return;
            }
            let Some(root) = overlay.cast::<web_sys::Element>() else {
                return;
            };
            if let Some(i) = cell_at(&root, rows, cols, e.client_x() as f64, e.client_y() as f64) {
                e.prevent_default();
                *last.borrow_mut() = Some(i);
                on_press.emit(i);
            }
        })
    };
    let onpointermove = {
        let (overlay, last, on_enter) = (overlay.clone(), last.clone(), props.on_enter.clone());
        Callback::from(move |e: PointerEvent| {
            if e.buttons() == 0 {
                return;
            }
            let Some(root) = overlay.cast::<web_sys::Element>() else {
                return;
            };
            let at = cell_at(&root, rows, cols, e.client_x() as f64, e.client_y() as f64);
            if at.is_some() && at != *last.borrow() {
                *last.borrow_mut() = at;
                if let Some(i) = at {
                    on_enter.emit(i);
                }
            }
        })
    };
    // A big grid's overlay has elements only in its window: a click
    // elsewhere selects by place.
    let onclick = window.windowed.then(|| {
        let (overlay, on_select) = (overlay.clone(), props.on_select.clone());
        Callback::from(move |e: MouseEvent| {
            let on_cell = e
                .target()
                .and_then(|t| wasm_bindgen::JsCast::dyn_into::<web_sys::Element>(t).ok())
                .is_some_and(|el| el.get_attribute("role").as_deref() == Some("gridcell"));
            if on_cell {
                return;
            }
            let Some(root) = overlay.cast::<web_sys::Element>() else {
                return;
            };
            if let Some(i) = cell_at(&root, rows, cols, e.client_x() as f64, e.client_y() as f64) {
                on_select.emit(i);
            }
        })
    });
    let too_big = props
        .presenter
        .then(|| crate::plan::presenter::too_big(size_tick.0 as f64, size_tick.1 as f64, rows, cols))
        .flatten()
        .map(|t| {
            html! {
                <p class="notice presenter-too-big" role="status" data-cell-px={t.cell_px.to_string()}>
                    {Text::new("presenter-too-big").arg("rows", rows).arg("cols", cols)
                        .arg("px", t.cell_px).arg("min", t.min_px).render(lang)}
                </p>
            }
        });
    html! {
        <>
        { for too_big }
        <div class="grid-box" style={style}>
            <canvas ref={canvas} class="grid-canvas" aria-hidden="true"></canvas>
            <div class={classes!("grid", window.windowed.then_some("windowed"))} role="grid" ref={overlay}
                aria-rowcount={window.windowed.then(|| rows.to_string())} aria-colcount={window.windowed.then(|| cols.to_string())}
                data-windowed={window.windowed.to_string()}
                aria-label={props.label.clone().unwrap_or_else(|| Text::new("grid-label").arg("name", g.name()).render(lang).into())}
                {onpointerdown} {onpointermove} {onclick}>
                { for rows_html }
            </div>
        </div>
        </>
    }
}

#[derive(Properties, PartialEq)]
struct OverlayRowProps {
    r: usize,
    /// The window's columns (all of them below [`FULL_OVERLAY_MAX_CELLS`]).
    cols: (usize, usize),
    grid_cols: usize,
    /// Which of the row's cells in the window are walls.
    walls: Vec<bool>,
    /// The selected column, when the selection is in this row.
    selected: Option<usize>,
    windowed: bool,
    lang: Lang,
    /// The grid view's newest `on_select`, in the one cell the view keeps:
    /// equal props from render to render, so the rows need not re-render
    /// when the view's callback changes.
    on_select: Rc<RefCell<Callback<usize>>>,
}

/// One row of the overlay's elements (values and labels are written into
/// them by [`write_cell_data`], not rendered).
#[component]
fn OverlayRow(props: &OverlayRowProps) -> Html {
    let r = props.r;
    let lang = props.lang;
    let place = |c: usize| {
        props
            .windowed
            .then(|| format!("grid-row: {}; grid-column: {};", r + 1, c + 1))
    };
    let cells = (props.cols.0..props.cols.1).zip(&props.walls).map(|(c, &wall)| {
        let colindex = props.windowed.then(|| (c + 1).to_string());
        if wall {
            return html! {
                <div role="gridcell" class="cell wall" data-row={r.to_string()} data-col={c.to_string()}
                    aria-colindex={colindex} style={place(c)}
                    aria-label={Text::new("cell-wall").arg("row", r + 1).arg("col", c + 1).render(lang)}></div>
            };
        }
        let i = r * props.grid_cols + c;
        let onclick = {
            let on_select = props.on_select.clone();
            Callback::from(move |_: MouseEvent| {
                let latest = on_select.borrow().clone();
                latest.emit(i)
            })
        };
        let is_selected = props.selected == Some(c);
        html! {
            <div role="gridcell" class={classes!("cell", is_selected.then_some("selected"))}
                data-row={r.to_string()} data-col={c.to_string()} aria-selected={is_selected.to_string()}
                aria-colindex={colindex} style={place(c)} {onclick}></div>
        }
    });
    let rowindex = props.windowed.then(|| (r + 1).to_string());
    html! { <div role="row" class="grid-row" aria-rowindex={rowindex}>{ for cells }</div> }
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

/// What was last written into one overlay cell (`wall` `None`: nothing yet).
#[derive(Debug, Clone, Default)]
struct Written {
    utility: String,
    policy: &'static str,
    ties: String,
    label: String,
    current: bool,
    changed: bool,
    wall: Option<bool>,
}

/// Writes `data-utility`, `data-policy`, `data-ties`, `data-current`,
/// `data-changed` and the `aria-label` of the overlay's `cells` (grid
/// indices, in the overlay's order), in one batch of the fields that changed
/// since the last write. (The labels are written into reused buffers and
/// swapped into the cache when they changed, so a redraw allocates little.)
fn write_cell_data(root: &web_sys::Element, data: &CellData, cells: &[usize], written: &mut [Written]) {
    use crate::ui::batch::{write_cells, FIELD, SAME};
    use std::fmt::Write;
    let CellData {
        grid: g,
        utility: u,
        greedy,
        current,
        changed,
        lang,
    } = *data;
    let mut payload = String::new();
    let labels = CellLabels::new(lang);
    let (mut utility, mut ties, mut label) = (String::new(), String::new(), String::new());
    let mut scratch = LabelScratch::default();
    let flag = |on: bool| if on { "1" } else { "0" };
    for (k, &i) in cells.iter().enumerate() {
        let (r, c) = g.position(i);
        let wall = g.cells()[i].is_wall();
        utility.clear();
        ties.clear();
        // NaN: not shown (an exercise hides the number it asks for). A cell
        // painted into a wall loses the attributes it had as an open cell.
        let (policy, is_current, is_changed) = if wall {
            labels.write_label(&mut label, &mut scratch, g, r, c, 0.0, &[]);
            ("", false, false)
        } else {
            if !u[i].is_nan() {
                let _ = write!(utility, "{}", u[i]);
            }
            for (n, &a) in greedy.ties[i].iter().enumerate() {
                if n > 0 {
                    ties.push(' ');
                }
                ties.push_str(Action::from_index(a).name());
            }
            labels.write_label(&mut label, &mut scratch, g, r, c, u[i], &greedy.ties[i]);
            (
                greedy.action[i].map(|a| Action::from_index(a).name()).unwrap_or(""),
                current == Some(i),
                changed.contains(&i),
            )
        };
        let w = &mut written[k];
        // The kind (wall or open) always; the other fields when they changed
        // or the kind did.
        let whole = w.wall != Some(wall);
        let fields: [(bool, &str); 6] = [
            (whole || w.utility != utility, &utility),
            (whole || w.policy != policy, policy),
            (whole || w.ties != ties, &ties),
            (whole || w.label != label, &label),
            (whole || w.current != is_current, flag(is_current)),
            (whole || w.changed != is_changed, flag(is_changed)),
        ];
        if fields.iter().all(|&(write, _)| !write) {
            continue;
        }
        let _ = write!(payload, "{k}");
        for (write, value) in fields {
            payload.push(FIELD);
            if write {
                payload.push_str(value);
            } else {
                payload.push(SAME);
            }
        }
        payload.push(FIELD);
        payload.push(if wall { 'w' } else { 'o' });
        payload.push(FIELD);
        if w.utility != utility {
            w.utility.clear();
            w.utility.push_str(&utility);
        }
        if w.ties != ties {
            w.ties.clear();
            w.ties.push_str(&ties);
        }
        w.policy = policy;
        if w.label != label {
            std::mem::swap(&mut w.label, &mut label);
        }
        w.current = is_current;
        w.changed = is_changed;
        w.wall = Some(wall);
    }
    write_cells(root, &payload);
}
