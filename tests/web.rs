//! Browser tests (wasm-bindgen-test in headless Chromium): mount the app into
//! a test root, let yew render, and check the DOM.
//!
//! Run: `wasm-pack test --headless --chrome --mode no-install --chromedriver /usr/bin/chromedriver -- --test web`
#![cfg(target_arch = "wasm32")]

use rl_lab::gridworld::{presets, Params};
use rl_lab::solve::{value_iteration, Stopping, SweepMode};
use rl_lab::ui::App;
use wasm_bindgen::JsCast;
use wasm_bindgen_test::*;
use web_sys::{Element, HtmlInputElement};

wasm_bindgen_test_configure!(run_in_browser);

fn document() -> web_sys::Document {
    web_sys::window().unwrap().document().unwrap()
}

async fn mount() -> Element {
    let root = document().create_element("div").unwrap();
    document().body().unwrap().append_child(&root).unwrap();
    yew::Renderer::<App>::with_root(root.clone()).render();
    yew::scheduler::flush().await;
    root
}

fn cell(root: &Element, row: usize, col: usize) -> Element {
    root.query_selector(&format!("[role=gridcell][data-row=\"{row}\"][data-col=\"{col}\"]"))
        .unwrap()
        .unwrap_or_else(|| panic!("no cell ({row}, {col})"))
}

fn utility(root: &Element, row: usize, col: usize) -> f64 {
    cell(root, row, col).get_attribute("data-utility").unwrap().parse().unwrap()
}

fn fire(el: &Element, kind: &str) {
    let init = web_sys::EventInit::new();
    init.set_bubbles(true);
    let event = web_sys::Event::new_with_event_init_dict(kind, &init).unwrap();
    el.dispatch_event(&event).unwrap();
}

#[wasm_bindgen_test]
async fn default_layout_shows_aima_values_and_policy() {
    let root = mount().await;
    let grid = root.query_selector("[role=grid]").unwrap().expect("a role=grid element");
    assert!(grid.get_attribute("aria-label").unwrap().contains("AIMA 4x3"));
    assert_eq!(root.query_selector_all("[role=gridcell]").unwrap().length(), 12);
    // The start cell (bottom left) holds U = 0.705 (AIMA Figure 17.3) and points up.
    let start = cell(&root, 2, 0);
    assert!((utility(&root, 2, 0) - 0.7053).abs() < 1e-3);
    assert_eq!(start.get_attribute("data-policy").as_deref(), Some("up"));
    let label = start.get_attribute("aria-label").unwrap();
    assert!(label.starts_with("row 3, column 1, start: utility 0.705, best action up"), "{label}");
    // The wall has no utility; the terminals have theirs.
    assert!(cell(&root, 1, 1).get_attribute("data-utility").is_none());
    assert_eq!(utility(&root, 0, 3), 1.0);
    assert_eq!(cell(&root, 0, 3).get_attribute("data-policy").as_deref(), Some(""));
    root.remove();
}

#[wasm_bindgen_test]
async fn moving_the_discount_slider_re_solves() {
    let root = mount().await;
    let before = utility(&root, 2, 0);
    let slider: HtmlInputElement = root.query_selector("#discount").unwrap().unwrap().dyn_into().unwrap();
    slider.set_value("0.5");
    fire(&slider, "input");
    yew::scheduler::flush().await;
    let after = utility(&root, 2, 0);
    assert_ne!(before, after);
    // The page shows what the core computes for γ = 0.5.
    let g = presets::find("aima-4x3").unwrap().layout();
    let g = g.with_params(Params { discount: 0.5, ..*g.params() }).unwrap();
    let want = value_iteration::solve(&g.model(), SweepMode::Synchronous, &Stopping::default()).utility[g.index(2, 0)];
    assert!((after - want).abs() < 1e-6, "{after} vs {want}");
    root.remove();
}

#[wasm_bindgen_test]
async fn a_bad_typed_value_gives_a_message_and_keeps_the_grid() {
    let root = mount().await;
    let before = utility(&root, 2, 0);
    let exact: HtmlInputElement = root.query_selector("#discount-exact").unwrap().unwrap().dyn_into().unwrap();
    exact.set_value("1.5");
    fire(&exact, "change");
    yew::scheduler::flush().await;
    let alert = root.query_selector("[role=alert]").unwrap().expect("an alert");
    assert!(alert.text_content().unwrap().contains("discount γ = 1.5 is out of range"));
    assert_eq!(utility(&root, 2, 0), before);
    root.remove();
}

#[wasm_bindgen_test]
async fn gamma_one_trap_says_it_did_not_converge() {
    let root = mount().await;
    // A positive living reward with γ = 1: staying away from the exits pays forever.
    let exact: HtmlInputElement = root.query_selector("#living-reward-exact").unwrap().unwrap().dyn_into().unwrap();
    exact.set_value("1");
    fire(&exact, "change");
    yew::scheduler::flush().await;
    let alert = root.query_selector("[role=alert]").unwrap().expect("an alert");
    let text = alert.text_content().unwrap();
    assert!(text.contains("grow without bound") || text.contains("did not converge"), "{text}");
    root.remove();
}

#[wasm_bindgen_test]
fn the_panic_banner_appears() {
    rl_lab::ui::show_error_banner("test message");
    let banner = document().get_element_by_id("fatal-error").expect("banner");
    assert_eq!(banner.get_attribute("role").as_deref(), Some("alert"));
    assert!(banner.text_content().unwrap().contains("test message"));
    banner.remove();
}
