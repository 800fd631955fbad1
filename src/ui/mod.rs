//! The web UI (wasm32 only): a thin yew layer over the core.
//!
//! [`app`] holds the state (`Reducible` + `Action`), [`components`] one
//! component per file, [`palette`] the colour scale.

pub mod app;
pub mod components;
pub mod draw;
pub mod palette;

use app::{Action, AppState};
use components::{controls::Controls, grid_view::GridView, legend::Legend};
use wasm_bindgen::JsCast;
use yew::prelude::*;

#[component]
pub fn App() -> Html {
    let state = use_reducer(AppState::initial);
    let on_action = {
        let state = state.clone();
        Callback::from(move |a: Action| state.dispatch(a))
    };
    let g = &state.grid;
    let scale = palette::scale((0..g.cells().len()).filter(|&i| !g.cells()[i].is_wall()).map(|i| state.solved.utility[i]));
    let status = match state.solved.convergence {
        crate::solve::Convergence::Converged => format!(
            "Value iteration converged after {} sweeps (max |ΔU| = {:.1e})",
            state.solved.sweeps, state.solved.residual
        ),
        _ => format!("Value iteration stopped after {} sweeps without converging", state.solved.sweeps),
    };
    html! {
        <div class="app">
            <header class="top">
                <h1>{"RL Lab"}</h1>
                <p class="subtitle">{g.name().to_string()}</p>
            </header>
            <main class="layout">
                <section class="board" aria-label="Gridworld">
                    if let Some(n) = &state.notice {
                        <div class={classes!("notice", n.error.then_some("error"))} role="alert">{n.text.clone()}</div>
                    }
                    <GridView grid={state.grid.clone()} utility={state.solved.utility.clone()}
                        greedy={state.solved.greedy.clone()} decimals={state.decimals} />
                    <Legend scale={scale} decimals={state.decimals} />
                    <p class="status" role="status" data-solve-ms={format!("{:.2}", state.solve_ms)}>{status}</p>
                </section>
                <Controls preset={state.preset.clone()} params={*g.params()} max_noise={g.max_noise()}
                    decimals={state.decimals} on_action={on_action} />
            </main>
        </div>
    }
}

/// Milliseconds since the page loaded (`performance.now()`), 0 if unavailable.
pub fn now_ms() -> f64 {
    web_sys::window().and_then(|w| w.performance()).map(|p| p.now()).unwrap_or(0.0)
}

/// Shows a banner with the error at the top of the page; the page never goes
/// blank on a panic.
pub fn show_error_banner(message: &str) {
    let Some(document) = web_sys::window().and_then(|w| w.document()) else { return };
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
