//! Browser tests (wasm-bindgen-test in headless Chromium): mount the app into
//! a test root, let yew render, and check the DOM.
//!
//! Run: `wasm-pack test --headless --chrome --mode no-install --chromedriver /usr/bin/chromedriver -- --test web`
#![cfg(target_arch = "wasm32")]

mod common;

use rl_lab::gridworld::{presets, Params};
use rl_lab::solve::{value_iteration, Stopping, SweepMode};
use wasm_bindgen::JsCast;
use wasm_bindgen_test::*;
use web_sys::{Element, HtmlInputElement};

wasm_bindgen_test_configure!(run_in_browser);

fn document() -> web_sys::Document {
    web_sys::window().unwrap().document().unwrap()
}

async fn mount() -> Element {
    let root = common::page::mount_fresh().await;
    root
}

fn cell(root: &Element, row: usize, col: usize) -> Element {
    root.query_selector(&format!("[role=gridcell][data-row=\"{row}\"][data-col=\"{col}\"]"))
        .unwrap()
        .unwrap_or_else(|| panic!("no cell ({row}, {col})"))
}

fn utility(root: &Element, row: usize, col: usize) -> f64 {
    cell(root, row, col)
        .get_attribute("data-utility")
        .unwrap()
        .parse()
        .unwrap()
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
    let grid = root
        .query_selector("[role=grid]")
        .unwrap()
        .expect("a role=grid element");
    assert!(grid.get_attribute("aria-label").unwrap().contains("AIMA 4x3"));
    assert_eq!(root.query_selector_all("[role=gridcell]").unwrap().length(), 12);
    // The start cell (bottom left) holds U = 0.705 (AIMA Figure 17.3) and points up.
    let start = cell(&root, 2, 0);
    assert!((utility(&root, 2, 0) - 0.7053).abs() < 1e-3);
    assert_eq!(start.get_attribute("data-policy").as_deref(), Some("up"));
    let label = start.get_attribute("aria-label").unwrap();
    assert!(
        label.starts_with("row 3, column 1, start: utility 0.705, best action up"),
        "{label}"
    );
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
    let g = g
        .with_params(Params {
            discount: 0.5,
            ..*g.params()
        })
        .unwrap();
    let want = value_iteration::solve(&g.model(), SweepMode::Synchronous, &Stopping::default()).utility[g.index(2, 0)];
    assert!((after - want).abs() < 1e-6, "{after} vs {want}");
    root.remove();
}

#[wasm_bindgen_test]
async fn a_bad_typed_value_gives_a_message_and_keeps_the_grid() {
    let root = mount().await;
    let before = utility(&root, 2, 0);
    let exact: HtmlInputElement = root
        .query_selector("#discount-exact")
        .unwrap()
        .unwrap()
        .dyn_into()
        .unwrap();
    exact.set_value("1.5");
    fire(&exact, "change");
    yew::scheduler::flush().await;
    // The live solve refines over frames until the sweep cap says it stops.
    common::page::plan_settled(&root).await;
    let alert = root.query_selector("[role=alert]").unwrap().expect("an alert");
    assert!(alert
        .text_content()
        .unwrap()
        .contains("discount γ = 1.5 is out of range"));
    assert_eq!(utility(&root, 2, 0), before);
    root.remove();
}

#[wasm_bindgen_test]
async fn gamma_one_trap_says_it_did_not_converge() {
    let root = mount().await;
    // A positive living reward with γ = 1: staying away from the exits pays forever.
    let exact: HtmlInputElement = root
        .query_selector("#living-reward-exact")
        .unwrap()
        .unwrap()
        .dyn_into()
        .unwrap();
    exact.set_value("1");
    fire(&exact, "change");
    yew::scheduler::flush().await;
    // The live solve refines over frames until the sweep cap says it stops.
    common::page::plan_settled(&root).await;
    let alert = root.query_selector("[role=alert]").unwrap().expect("an alert");
    let text = alert.text_content().unwrap();
    assert!(
        text.contains("grow without bound") || text.contains("did not converge"),
        "{text}"
    );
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

fn click(el: &Element) {
    el.dyn_ref::<web_sys::HtmlElement>().expect("an HTML element").click();
}

fn button(root: &Element, name: &str) -> Element {
    let list = root.query_selector_all("button").unwrap();
    (0..list.length())
        .filter_map(|i| list.item(i).and_then(|n| n.dyn_into::<Element>().ok()))
        .find(|b| b.text_content().as_deref() == Some(name))
        .unwrap_or_else(|| panic!("no button {name}"))
}

async fn select_algorithm(root: &Element, id: &str) {
    let select: web_sys::HtmlSelectElement = root.query_selector("#algorithm").unwrap().unwrap().dyn_into().unwrap();
    select.set_value(id);
    fire(&select, "change");
    yew::scheduler::flush().await;
}

/// The explain panel's four action totals and its value.
fn explained(root: &Element) -> (Vec<(String, f64, bool)>, f64, String) {
    let panel = root.query_selector(".explain").unwrap().expect("an explain panel");
    let items = panel.query_selector_all(".explain-action").unwrap();
    let actions = (0..items.length())
        .filter_map(|i| items.item(i).and_then(|n| n.dyn_into::<Element>().ok()))
        .map(|li| {
            (
                li.get_attribute("data-action").unwrap(),
                li.get_attribute("data-q").unwrap().parse().unwrap(),
                li.get_attribute("class")
                    .unwrap_or_default()
                    .split_whitespace()
                    .any(|c| c == "best"),
            )
        })
        .collect();
    let value = panel.get_attribute("data-value").unwrap().parse().unwrap();
    (actions, value, panel.text_content().unwrap())
}

#[wasm_bindgen_test]
async fn explain_panel_writes_out_the_start_cells_update_at_convergence() {
    let root = mount().await;
    click(&cell(&root, 2, 0));
    yew::scheduler::flush().await;
    let (actions, value, text) = explained(&root);
    assert_eq!(
        actions.iter().map(|a| a.0.as_str()).collect::<Vec<_>>(),
        ["up", "right", "down", "left"]
    );
    let max = actions.iter().map(|a| a.1).fold(f64::NEG_INFINITY, f64::max);
    assert!((max - value).abs() < 1e-9);
    assert!((value - utility(&root, 2, 0)).abs() < 1e-6, "{value}");
    // The best action is up, and it is marked.
    assert_eq!(
        actions.iter().filter(|a| a.2).map(|a| a.0.as_str()).collect::<Vec<_>>(),
        ["up"]
    );
    // AIMA coordinates by default: U(1,1) = R(1,1) + γ · max{ up: 0.80·U(1,2) + 0.10·U(1,1) + 0.10·U(2,1) …
    assert!(text.contains("U(1,1) = R(1,1) + γ · max{"), "{text}");
    assert!(text.contains("up:0.80·U(1,2) + 0.10·U(1,1) + 0.10·U(2,1)"), "{text}");
    assert!(text.contains("U(1,1) = -0.0400 + 1.00 · 0.7453 = 0.7053"), "{text}");
    root.remove();
}

#[wasm_bindgen_test]
async fn explain_panel_in_step_mode_uses_the_previous_sweeps_values() {
    let root = mount().await;
    select_algorithm(&root, "value-iteration").await;
    for _ in 0..2 {
        click(&button(&root, "Step"));
        yew::scheduler::flush().await;
    }
    // (3,3) in AIMA terms is next to +1: row 0, column 2.
    click(&cell(&root, 0, 2));
    yew::scheduler::flush().await;
    let (actions, value, text) = explained(&root);
    assert_eq!(actions.len(), 4);
    // Sweep 2 read U_1: U_1(+1) = 1, U_1 elsewhere = -0.04, so right = 0.8·1 + 0.1·(-0.04) + 0.1·(-0.04) = 0.792.
    let right = actions.iter().find(|a| a.0 == "right").unwrap();
    assert!((right.1 - (-0.04 + 0.792)).abs() < 1e-12, "{}", right.1);
    assert!(right.2);
    assert!((value - utility(&root, 0, 2)).abs() < 1e-12);
    assert!(
        text.contains("its update in sweep 2, from the values of sweep 1"),
        "{text}"
    );
    assert!(
        text.contains("0.80·1.0000 + 0.10·(-0.0400) + 0.10·(-0.0400) = 0.7920"),
        "{text}"
    );
    root.remove();
}

#[wasm_bindgen_test]
async fn transition_convention_shows_rewards_in_the_terms() {
    let root = mount().await;
    let select: web_sys::HtmlSelectElement = root.query_selector("#layout").unwrap().unwrap().dyn_into().unwrap();
    select.set_value("robot-world-stay");
    fire(&select, "change");
    yew::scheduler::flush().await;
    // s31: bottom right (row 1, column 2): U31 = 0.8·[100 + 0.9·0] + 0.2·[0 + 0.9·U31] = 97.56.
    click(&cell(&root, 1, 2));
    yew::scheduler::flush().await;
    let (_, value, text) = explained(&root);
    assert!((value - 97.5609756).abs() < 1e-5, "{value}");
    assert!(text.contains("U(3,1) = max{"), "{text}");
    assert!(
        text.contains("up:0.80·[r(3,2) + γ·U(3,2)] + 0.20·[r(3,1) + γ·U(3,1)]"),
        "{text}"
    );
    assert!(
        text.contains("0.80·[100.0000 + 0.90·0.0000] + 0.20·[0.0000 + 0.90·97.5610]"),
        "{text}"
    );
    root.remove();
}

/// The row-wise sweep (SIMD pairs with `+simd128`, as this test build and the
/// app are compiled) computes bit for bit what the per-state backup does, on
/// random layouts of every noise model and convention.
#[wasm_bindgen_test]
fn the_wasm_sweep_agrees_with_the_per_state_backup() {
    assert_eq!(rl_lab::workloads::sweep_self_check(), 0);
}

/// The exercise mode in the page: the grid shows the values the update
/// reads, the answer is not among them, and a number that leaves out γ is
/// diagnosed as such (γ = 0.9 on AIMA's grid:
/// U₂(3,3) = −0.04 + 0.9·0.792 = 0.6728; without γ, 0.752).
#[wasm_bindgen_test]
async fn an_exercise_shows_the_values_its_update_reads_and_diagnoses_the_missing_discount() {
    let root = mount().await;
    let exact: HtmlInputElement = root
        .query_selector("#discount-exact")
        .unwrap()
        .unwrap()
        .dyn_into()
        .unwrap();
    exact.set_value("0.9");
    fire(&exact, "change");
    yew::scheduler::flush().await;
    click(&button(&root, "Exercise"));
    yew::scheduler::flush().await;
    click(&cell(&root, 0, 2));
    yew::scheduler::flush().await;
    // The grid shows U₁, the asked cell's own too (its update reads it); the
    // answer, U₂, is not on the grid.
    assert_eq!(
        cell(&root, 0, 2).get_attribute("data-utility").as_deref(),
        Some("-0.04")
    );
    let answer: HtmlInputElement = root
        .query_selector("#exercise-answer")
        .unwrap()
        .unwrap()
        .dyn_into()
        .unwrap();
    answer.set_value("0.75");
    fire(&answer, "input");
    yew::scheduler::flush().await;
    click(&button(&root, "Check"));
    yew::scheduler::flush().await;
    let verdict = root.query_selector(".exercise-verdict").unwrap().expect("a verdict");
    assert_eq!(verdict.get_attribute("data-correct").as_deref(), Some("false"));
    assert!(verdict.get_attribute("data-diagnosis").unwrap().contains("no_discount"));
    root.remove();
}
