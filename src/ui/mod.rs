//! The web UI (wasm32 only): a thin yew face over the core.
//!
//! - [`App`]: the root; it owns the tabs, presenter mode and the views'
//!   states — each a core [`crate::lab::Lab`] mounted with
//!   [`hooks::use_lab`] — so a view's state outlives a tab switch and its
//!   running work (a training run) keeps going while another tab is shown;
//! - one folder per view — [`plan`], [`learn`], [`cartpole`] — whose
//!   component gets its lab's handle and renders it (only the shown view is
//!   in the page);
//! - [`hooks`]: the shared hooks (the lab, event listeners, animation
//!   frames, element sizes, the focus rule for shortcuts);
//! - [`widgets`]: components every view uses (grid, slider, number field,
//!   notice); [`draw`]: the pure `draw_*` functions; [`batch`]: batched
//!   DOM/canvas writes; [`files`]: downloads and `localStorage`.

pub mod batch;
pub mod cartpole;
pub mod draw;
pub mod files;
pub mod hooks;
pub mod learn;
pub mod plan;
pub mod widgets;

pub use crate::palette;
pub use hooks::now_ms;

use crate::cartpole::lab::CartpoleLab;
use crate::learn::lab::LearnLab;
use hooks::use_lab;
use wasm_bindgen::JsCast;
use yew::prelude::*;

/// The app's views.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Tab {
    /// Value and policy iteration on a known model.
    Plan,
    /// Learning from experience: TD, Q-learning, SARSA, ADP.
    Learn,
    /// The cart-pole.
    CartPole,
}

impl Tab {
    pub const ALL: [Tab; 3] = [Tab::Plan, Tab::Learn, Tab::CartPole];
    pub fn label(self) -> &'static str {
        match self {
            Tab::Plan => "Plan: value & policy iteration",
            Tab::Learn => "Learn: TD & Q-learning",
            Tab::CartPole => "Cart-pole",
        }
    }
    pub fn id(self) -> &'static str {
        match self {
            Tab::Plan => "plan",
            Tab::Learn => "learn",
            Tab::CartPole => "cartpole",
        }
    }
}

#[component]
pub fn App() -> Html {
    let tab = use_state(|| Tab::Plan);
    let presenter = use_state(|| false);
    let plan = use_lab(plan::start);
    let learn = use_lab(LearnLab::new);
    let cartpole = use_lab(CartpoleLab::new);
    let layout = plan.borrow().grid().clone();
    let on_presenter = {
        let presenter = presenter.clone();
        Callback::from(move |on: bool| presenter.set(on))
    };
    let tabs = Tab::ALL.iter().map(|&t| {
        let set = tab.clone();
        let selected = *tab == t;
        html! {
            <button type="button" role="tab" id={format!("tab-{}", t.id())} aria-selected={selected.to_string()}
                aria-controls={selected.then(|| format!("panel-{}", t.id()))}
                class={classes!("tab", selected.then_some("selected"))}
                onclick={Callback::from(move |_| set.set(t))}>{t.label()}</button>
        }
    });
    let subtitle = match *tab {
        Tab::CartPole => "CartPole-v1 (Barto, Sutton & Anderson 1983)".to_string(),
        _ => layout.name().to_string(),
    };
    let view = match *tab {
        Tab::Plan => html! {
            <plan::PlanView lab={plan.clone()} presenter={*presenter} on_presenter={on_presenter} />
        },
        Tab::Learn => html! { <learn::LearnView lab={learn.clone()} layout={layout} /> },
        Tab::CartPole => html! { <cartpole::CartpoleView lab={cartpole.clone()} /> },
    };
    html! {
        <div class={classes!("app", presenter.then_some("presenter"))}>
            <header class="top">
                <h1>{"RL Lab"}</h1>
                <nav class="tabs" role="tablist" aria-label="Views">{ for tabs }</nav>
                <p class="subtitle">{subtitle}</p>
            </header>
            <main class="views" role="tabpanel" id={format!("panel-{}", tab.id())}
                aria-labelledby={format!("tab-{}", tab.id())}>
                {view}
            </main>
        </div>
    }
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
