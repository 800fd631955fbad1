//! The web UI (wasm32 only): a thin yew layer over the core.
//!
//! [`app`] holds the state (`Reducible` + `Action`), [`components`] one
//! component per file, [`draw`] the pure canvas drawing functions,
//! [`palette`] the colour scale, [`format`] the coordinate conventions.

pub mod app;
pub mod batch;
pub mod cartpole;
pub mod components;
pub mod draw;
pub mod files;
pub mod format;
pub mod frame;
pub mod learn;
pub use crate::palette;

use crate::mdp::Model;
use crate::solve::{self, lecture::Algorithm, Policy, Stopping};
use app::{Action, AppState, Mode, StepChoice, Tab};
use components::editor::{Editor, Export};
use components::explain_panel::{Combine, ExplainPanel};
use components::{
    chart::Charts, controls::Controls, grid_view::GridView, help::Help, legend::Legend, stepper::Stepper,
};
use std::rc::Rc;
use wasm_bindgen::closure::Closure;
use wasm_bindgen::JsCast;
use yew::prelude::*;

/// The key's action, unless focus is in a text field (where keys type).
fn shortcut(e: &KeyboardEvent) -> Option<Action> {
    let typing = e
        .target()
        .and_then(|t| t.dyn_into::<web_sys::Element>().ok())
        .map(|el| {
            let tag = el.tag_name().to_ascii_lowercase();
            let kind = el.get_attribute("type").unwrap_or_default();
            tag == "textarea"
                || tag == "select"
                || (tag == "input" && !matches!(kind.as_str(), "range" | "checkbox" | "button"))
        })
        .unwrap_or(false);
    if typing {
        return None;
    }
    if e.ctrl_key() || e.meta_key() {
        return match e.key().as_str() {
            "z" if !e.shift_key() => Some(Action::Undo),
            "Z" | "z" | "y" => Some(Action::Redo),
            _ => None,
        };
    }
    if e.alt_key() {
        return None;
    }
    Some(match e.key().as_str() {
        " " if e.shift_key() => Action::StepState,
        " " => Action::Step,
        "." => Action::StepState,
        "Backspace" => Action::Back,
        "Enter" => Action::ToggleRun,
        "r" | "R" => Action::Reset,
        "e" | "E" => Action::ToggleEdit,
        "q" | "Q" => Action::ToggleQ,
        "f" | "F" => Action::TogglePresenter,
        "?" => Action::ToggleHelp,
        "Escape" => Action::CloseOverlays,
        "ArrowUp" => Action::MoveSelection(-1, 0),
        "ArrowDown" => Action::MoveSelection(1, 0),
        "ArrowLeft" => Action::MoveSelection(0, -1),
        "ArrowRight" => Action::MoveSelection(0, 1),
        _ => return None,
    })
}

#[component]
pub fn App() -> Html {
    let state = use_reducer(AppState::initial);
    let on_action = {
        let dispatcher = state.dispatcher();
        Callback::from(move |a: Action| dispatcher.dispatch(a))
    };
    // Keyboard shortcuts, on the whole document, for the Plan view.
    let tab_now = use_mut_ref(|| Tab::Plan);
    *tab_now.borrow_mut() = state.tab;
    {
        let dispatcher = state.dispatcher();
        let tab_now = tab_now.clone();
        use_effect_with((), move |_| {
            let listener = Closure::<dyn Fn(KeyboardEvent)>::new(move |e: KeyboardEvent| {
                if *tab_now.borrow() != Tab::Plan {
                    return;
                }
                if let Some(action) = shortcut(&e) {
                    e.prevent_default();
                    dispatcher.dispatch(action);
                }
            });
            let document = web_sys::window().and_then(|w| w.document());
            if let Some(d) = &document {
                let _ = d.add_event_listener_with_callback("keydown", listener.as_ref().unchecked_ref());
            }
            move || {
                if let Some(d) = document {
                    let _ = d.remove_event_listener_with_callback("keydown", listener.as_ref().unchecked_ref());
                }
            }
        });
    }
    // A paint stroke ends wherever the mouse is released.
    {
        let dispatcher = state.dispatcher();
        use_effect_with((), move |_| {
            let listener = Closure::<dyn Fn()>::new(move || dispatcher.dispatch(Action::PaintEnd));
            let window = web_sys::window();
            if let Some(w) = &window {
                let _ = w.add_event_listener_with_callback("mouseup", listener.as_ref().unchecked_ref());
            }
            move || {
                if let Some(w) = window {
                    let _ = w.remove_event_listener_with_callback("mouseup", listener.as_ref().unchecked_ref());
                }
            }
        });
    }
    // Autosave the layout, its parameters and "My layouts" on every change.
    use_effect_with(
        (state.grid.clone(), state.saved.clone(), state.preset.clone()),
        |(grid, saved, preset)| {
            let value = crate::saved::encode(&crate::saved::Saved {
                preset: preset.clone(),
                current: (**grid).clone(),
                layouts: (**saved).clone(),
            });
            if !files::storage_set(crate::saved::KEY, &value) {
                web_sys::console::warn_1(&"RL Lab: could not save to localStorage".into());
            }
        },
    );
    let export_annotated = use_state(|| true);
    // Run: one step per tick at the speed slider's rate.
    {
        let dispatcher = state.dispatcher();
        use_effect_with((state.running, state.speed), move |&(running, speed)| {
            let window = web_sys::window();
            let mut handle = None;
            let tick = Closure::<dyn Fn()>::new(move || dispatcher.dispatch(Action::Tick(now_ms())));
            if running {
                if let Some(w) = &window {
                    let ms = (1000.0 / speed).round() as i32;
                    handle = w
                        .set_interval_with_callback_and_timeout_and_arguments_0(tick.as_ref().unchecked_ref(), ms)
                        .ok();
                }
            }
            move || {
                if let (Some(w), Some(h)) = (window, handle) {
                    w.clear_interval_with_handle(h);
                }
                drop(tick);
            }
        });
    }

    let g = &state.grid;
    let model = &*state.model;
    let display = &state.display;
    let scale = palette::scale(
        (0..g.cells().len())
            .filter(|&i| !g.cells()[i].is_wall())
            .map(|i| display.utility[i]),
    );
    let step_choice = match state.mode {
        Mode::Step(c) => Some(c),
        Mode::Live => None,
    };
    let lecture = state.lecture.borrow();
    let live_status = match state.solved.convergence {
        solve::Convergence::Converged => format!(
            "Value iteration converged after {} sweeps (max |ΔU| = {:.1e})",
            state.solved.sweeps, state.solved.residual
        ),
        _ => format!(
            "Value iteration stopped after {} sweeps without converging",
            state.solved.sweeps
        ),
    };
    // Highlights: the state just backed up and its possible successors.
    let current = step_choice
        .and(lecture.last_state())
        .filter(|_| state.history_view.is_none());
    let successors: Vec<usize> = current
        .map(|s| {
            let mut next = Vec::new();
            if !model.is_terminal(s) {
                for a in 0..4 {
                    model.for_each_outcome(s, a, &mut |o| {
                        if o.next != s && !next.contains(&o.next) {
                            next.push(o.next)
                        }
                    });
                }
            }
            next
        })
        .unwrap_or_default();
    let changed: Vec<usize> = if step_choice == Some(StepChoice::PolicyIteration) {
        lecture.changed().to_vec()
    } else {
        Vec::new()
    };
    // The explain panel for the selected cell.
    let explain = state.selected.filter(|&s| !g.cells()[s].is_wall()).map(|s| {
        let (record, context) = match step_choice {
            None => (
                solve::record(model, s, &state.solved.utility),
                "at convergence".to_string(),
            ),
            Some(_) => {
                let rec = lecture.explain(model, s);
                let context = if lecture.sweeps() == 0 && !lecture.mid_sweep() {
                    "before the first sweep: every U is 0".to_string()
                } else if matches!(
                    lecture.algorithm(),
                    Algorithm::PolicyIteration | Algorithm::PrioritizedSweeping
                ) {
                    format!("against the current values (sweep {})", lecture.sweeps())
                } else {
                    let k = if s < lecture.next_state(model).unwrap_or(0) && lecture.mid_sweep() {
                        lecture.sweeps() + 1
                    } else {
                        lecture.sweeps()
                    };
                    format!(
                        "its update in sweep {k}, from the values of sweep {}",
                        k.saturating_sub(1)
                    )
                };
                (rec, context)
            }
        };
        let combine = match lecture.algorithm() {
            _ if step_choice.is_none() => Combine::Max,
            Algorithm::PolicyEvaluation(Policy::UniformRandom) => Combine::Average,
            Algorithm::PolicyEvaluation(_) | Algorithm::PolicyIteration => {
                Combine::Policy(lecture.policy()[s].unwrap_or(0))
            }
            _ => Combine::Max,
        };
        (Rc::new(record), combine, context)
    });
    let residuals: Vec<f64> = lecture.log().iter().map(|e| e.residual).collect();
    let threshold = Some(Stopping::default().threshold(g.params().discount)).filter(|t| t.is_finite());
    let cell_series = state.selected.filter(|&s| !g.cells()[s].is_wall()).map(|s| {
        let (r, c) = g.position(s);
        let mut values = vec![0.0];
        values.extend(lecture.log().iter().map(|e| e.utility[s]));
        (
            AttrValue::from(format!("U{} over the sweeps", state.coords.format(g, r, c))),
            Rc::new(values),
        )
    });
    let status = state.step_status();
    let history_len = lecture.log().len();
    drop(lecture);
    let on_select = on_action.reform(Action::ClickCell);
    let on_hover = on_action.reform(Action::Hover);
    let on_press = on_action.reform(Action::PaintStart);
    let on_enter = on_action.reform(Action::PaintEnter);
    let on_file = {
        let dispatcher = state.dispatcher();
        Callback::from(move |file: web_sys::File| {
            let (ok, failed) = (dispatcher.clone(), dispatcher.clone());
            files::read_file(
                file,
                move |name, text| ok.dispatch(Action::ImportFile(name, text)),
                move |message| failed.dispatch(Action::Invalid(message)),
            );
        })
    };
    let on_export = {
        let state = state.clone();
        let annotated = *export_annotated;
        let dispatcher = state.dispatcher();
        Callback::from(move |what: Export| {
            if let Err(e) = export(&state, what, annotated) {
                dispatcher.dispatch(Action::Invalid(format!("Export failed: {e:?}")));
            }
        })
    };
    let ondragover = Callback::from(|e: DragEvent| e.prevent_default());
    let ondrop = {
        let on_file = on_file.clone();
        Callback::from(move |e: DragEvent| {
            e.prevent_default();
            if let Some(file) = e.data_transfer().and_then(|d| d.files()).and_then(|f| f.get(0)) {
                on_file.emit(file);
            }
        })
    };
    let tabs = Tab::ALL.iter().map(|&t| {
        let act = on_action.clone();
        let selected = state.tab == t;
        html! {
            <button type="button" role="tab" id={format!("tab-{}", t.id())} aria-selected={selected.to_string()}
                aria-controls={format!("panel-{}", t.id())} class={classes!("tab", selected.then_some("selected"))}
                onclick={Callback::from(move |_| act.emit(Action::SetTab(t)))}>{t.label()}</button>
        }
    });
    let tab_bar = html! { <nav class="tabs" role="tablist" aria-label="Views">{ for tabs }</nav> };
    if state.tab != Tab::Plan {
        let panel = match state.tab {
            Tab::Learn => html! {
                <learn::LearnView grid={state.grid.clone()} true_utility={state.solved.utility.clone()}
                    true_policy={state.solved.greedy.clone()} />
            },
            _ => html! { <cartpole::CartpoleView /> },
        };
        return html! {
            <div class={classes!("app", state.presenter.then_some("presenter"))}>
                <header class="top">
                    <h1>{"RL Lab"}</h1>
                    {tab_bar}
                    <p class="subtitle">{g.name().to_string()}</p>
                </header>
                <div role="tabpanel" id={format!("panel-{}", state.tab.id())} aria-labelledby={format!("tab-{}", state.tab.id())}>
                    {panel}
                </div>
            </div>
        };
    }
    html! {
        <div class={classes!("app", state.presenter.then_some("presenter"), state.editing.then_some("editing"))} {ondragover} {ondrop}>
            <header class="top">
                <h1>{"RL Lab"}</h1>
                {tab_bar}
                <p class="subtitle">{g.name().to_string()}</p>
                if state.editing { <p class="mode-line">{"Editing: click or drag to paint"}</p> }
                if step_choice.is_some() { <p class="mode-line">{status.clone()}</p> }
            </header>
            <main class="layout" role="tabpanel" id="panel-plan" aria-labelledby="tab-plan">
                <section class="board" aria-label="Gridworld">
                    if let Some(n) = &state.notice {
                        <div class={classes!("notice", n.error.then_some("error"))} role="alert">{n.text.clone()}</div>
                    }
                    <GridView grid={state.grid.clone()} utility={display.utility.clone()}
                        greedy={display.greedy.clone()} decimals={state.decimals}
                        current={current} successors={Rc::new(successors)} selected={state.selected}
                        hover={state.hover} changed={Rc::new(changed)}
                        q={state.show_q.then(|| display.q.clone())} on_select={on_select}
                        on_press={on_press} on_enter={on_enter} />
                    <Legend scale={scale} decimals={state.decimals} />
                    if step_choice.is_none() {
                        <p class="status" role="status" data-solve-ms={format!("{:.2}", state.solve_ms)}>{live_status}</p>
                    }
                    <div class="below">
                        if let Some((record, combine, context)) = explain {
                            <ExplainPanel grid={state.grid.clone()} record={record} combine={combine}
                                coords={state.coords} show_equation={state.show_equation} context={context} on_hover={on_hover} />
                        } else {
                            <p class="hint">{"Click a cell (or use the arrow keys) to see its update written out."}</p>
                        }
                        if step_choice.is_some() {
                            <Charts residuals={Rc::new(residuals)} threshold={threshold} cell={cell_series} />
                        }
                    </div>
                </section>
                <aside class="side">
                    <Controls preset={state.preset.clone()} params={*g.params()} max_noise={g.max_noise()}
                        decimals={state.decimals} on_action={on_action.clone()} />
                    <Stepper mode={state.mode} status={status} last_event={state.last_event.clone()}
                        running={state.running} speed={state.speed} history_len={history_len}
                        history_view={state.history_view} show_q={state.show_q} show_equation={state.show_equation}
                        coords={state.coords} presenter={state.presenter} on_action={on_action.clone()} />
                    <Editor editing={state.editing} tool={state.tool} terminal_value={state.terminal_value}
                        reward_value={state.reward_value} rows={g.rows()} cols={g.cols()}
                        can_undo={state.history.can_undo()} can_redo={state.history.can_redo()}
                        text_box={state.text_box.clone()} saved={state.saved.iter().map(|(n, _)| n.clone()).collect::<Vec<_>>()}
                        share_link={state.share_link.as_ref().map(|f| share_url(f))} export_annotated={*export_annotated}
                        on_action={on_action.clone()} on_export={on_export}
                        on_toggle_annotated={let a = export_annotated.clone(); Callback::from(move |_| a.set(!*a))}
                        on_file={on_file.clone()} />
                </aside>
            </main>
            if state.help_open { <Help on_action={on_action} /> }
        </div>
    }
}

/// The page's own address with `fragment` as its `#` part.
fn share_url(fragment: &str) -> String {
    let base = web_sys::window()
        .and_then(|w| w.location().href().ok())
        .map(|h| h.split('#').next().unwrap_or("").to_string())
        .unwrap_or_default();
    format!("{base}#{fragment}")
}

/// Offers the current layout or its results as a file.
fn export(state: &AppState, what: Export, annotated: bool) -> Result<(), wasm_bindgen::JsValue> {
    use crate::gridworld::layout;
    use crate::report::GridReport;
    let g = &state.grid;
    let stem: String = {
        let s: String = g
            .name()
            .chars()
            .map(|c| {
                if c.is_ascii_alphanumeric() {
                    c.to_ascii_lowercase()
                } else {
                    '-'
                }
            })
            .collect();
        let s = s.trim_matches('-').to_string();
        if s.is_empty() {
            "layout".into()
        } else {
            s
        }
    };
    let solution = solve::Solution {
        utility: (*state.display.utility).clone(),
        sweeps: state.solved.sweeps,
        residual: state.solved.residual,
        convergence: state.solved.convergence,
    };
    let report = GridReport::new(g, &state.model, &solution);
    match what {
        Export::Text => files::download_text(&format!("{stem}.txt"), "text/plain", &layout::print(g)),
        Export::Json => files::download_text(&format!("{stem}.json"), "application/json", &layout::to_json(g)),
        Export::Csv => files::download_text(&format!("{stem}-utilities.csv"), "text/csv", &report.to_csv()),
        Export::Latex => files::download_text(
            &format!("{stem}-utilities.tex"),
            "text/x-tex",
            &report.to_latex(g, state.decimals),
        ),
        Export::Svg => files::download_text(
            &format!("{stem}.svg"),
            "image/svg+xml",
            &report.to_svg(g, annotated, annotated, state.decimals),
        ),
        Export::Png => {
            let document = web_sys::window().and_then(|w| w.document()).ok_or("no document")?;
            let canvas: web_sys::HtmlCanvasElement = document.create_element("canvas")?.dyn_into()?;
            let no_ties: Vec<Vec<usize>> = vec![Vec::new(); g.cells().len()];
            let pic = draw::grid::GridPicture {
                grid: g,
                utility: &state.display.utility,
                ties: if annotated {
                    &state.display.greedy.ties
                } else {
                    &no_ties
                },
                decimals: state.decimals,
                current: None,
                successors: &[],
                selected: None,
                hover: None,
                changed: &[],
                q: None,
                values: annotated,
            };
            draw::grid::draw_grid_export(&canvas, &pic, 120.0)
                .map_err(|e| wasm_bindgen::JsValue::from_str(&e.to_string()))?;
            let url = canvas.to_data_url_with_type("image/png")?;
            files::download_url(&format!("{stem}.png"), &url)
        }
    }
}

/// Milliseconds since the page loaded (`performance.now()`), 0 if unavailable.
pub fn now_ms() -> f64 {
    web_sys::window()
        .and_then(|w| w.performance())
        .map(|p| p.now())
        .unwrap_or(0.0)
}

/// Shows a banner with the error at the top of the page; the page never goes
/// blank on a panic.
pub fn show_error_banner(message: &str) {
    let Some(document) = web_sys::window().and_then(|w| w.document()) else {
        return;
    };
    let banner = match document.get_element_by_id("fatal-error") {
        Some(el) => el,
        None => {
            let Ok(el) = document.create_element("div") else { return };
            el.set_id("fatal-error");
            let _ = el.set_attribute("role", "alert");
            if let Some(body) = document.body() {
                let _ = body.insert_before(&el, body.first_child().as_ref());
            }
            el
        }
    };
    banner.set_text_content(Some(&format!(
        "RL Lab hit an internal error and stopped: {message} — reload the page to continue."
    )));
}

/// Installs the panic hook and mounts the app into `#app` (or the body).
pub fn start() {
    yew::set_custom_panic_hook(Box::new(|info| {
        console_error_panic_hook::hook(info);
        show_error_banner(&info.to_string());
    }));
    let root = web_sys::window()
        .and_then(|w| w.document())
        .and_then(|d| d.get_element_by_id("app"))
        .and_then(|e| e.dyn_into::<web_sys::Element>().ok());
    match root {
        Some(root) => {
            yew::Renderer::<App>::with_root(root).render();
        }
        None => {
            yew::Renderer::<App>::new().render();
        }
    }
}
