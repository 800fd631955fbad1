//! Browser tests of the Cart-pole tab (wasm-bindgen-test in headless
//! Chromium): mount the app, open the tab, and check the DOM; and check that
//! the cart-pole core replays natively recorded runs in wasm32.
//!
//! Run: `wasm-pack test --headless --chrome --mode no-install --chromedriver /usr/bin/chromedriver -- --test web_cartpole`
#![cfg(target_arch = "wasm32")]

mod common;

use common::golden::{BOXES_BLOCKS_SEED_0, EPISODES_TO_SOLVE, GOLDEN_LENGTHS, GOLDEN_SEED};
use rl_lab::cartpole::training::TrainingRun;
use rl_lab::cartpole::{AnyLearner, Learner, LearnerKind, Params};
use rl_lab::rng::LabRng;
use wasm_bindgen::JsCast;
use wasm_bindgen_test::*;
use web_sys::{Element, HtmlInputElement, HtmlSelectElement};

wasm_bindgen_test_configure!(run_in_browser);

/// Mounts the app and opens the Cart-pole tab.
async fn mount_cartpole() -> Element {
    let root = common::page::mount_fresh().await;
    let tabs = root.query_selector_all("[role=tab]").unwrap();
    let tab = (0..tabs.length())
        .filter_map(|i| tabs.item(i)?.dyn_into::<web_sys::HtmlElement>().ok())
        .find(|t| t.text_content().as_deref() == Some("Cart-pole"))
        .expect("a Cart-pole tab");
    tab.click();
    yew::scheduler::flush().await;
    root
}

fn find(root: &Element, selector: &str) -> Element {
    root.query_selector(selector)
        .unwrap()
        .unwrap_or_else(|| panic!("no {selector}"))
}

fn fire(el: &Element, kind: &str) {
    let init = web_sys::EventInit::new();
    init.set_bubbles(true);
    let event = web_sys::Event::new_with_event_init_dict(kind, &init).unwrap();
    el.dispatch_event(&event).unwrap();
}

/// Dispatches a keyboard event on the document (as a key press does).
fn key(kind: &str, key: &str) {
    let dispatch = js_sys::Function::new_with_args(
        "kind, key",
        "document.dispatchEvent(new KeyboardEvent(kind, { key, bubbles: true, cancelable: true }))",
    );
    dispatch
        .call2(&wasm_bindgen::JsValue::NULL, &kind.into(), &key.into())
        .unwrap();
}

fn button(root: &Element, text: &str) -> web_sys::HtmlElement {
    let buttons = root.query_selector_all("button").unwrap();
    (0..buttons.length())
        .filter_map(|i| buttons.item(i)?.dyn_into::<web_sys::HtmlElement>().ok())
        .find(|b| b.text_content().as_deref() == Some(text))
        .unwrap_or_else(|| panic!("no button {text}"))
}

/// Lets the view's frame loop run for about `n` frames.
async fn frames(n: usize) {
    for _ in 0..n {
        yew::platform::time::sleep(std::time::Duration::from_millis(17)).await;
    }
    yew::scheduler::flush().await;
}

fn anim(root: &Element) -> Element {
    find(root, "canvas.cp-anim")
}

fn data(el: &Element, name: &str) -> String {
    el.get_attribute(&format!("data-{name}")).unwrap_or_default()
}

#[wasm_bindgen_test]
async fn the_tab_shows_an_accessible_animation_and_every_parameter() {
    let root = mount_cartpole().await;
    let canvas = anim(&root);
    assert_eq!(canvas.get_attribute("role").as_deref(), Some("img"));
    let label = canvas.get_attribute("aria-label").unwrap();
    assert!(label.starts_with("Cart-pole animation"), "{label}");
    assert!(label.contains("step 0, t = 0.00 s, x = "), "{label}");
    assert_eq!(data(&canvas, "step"), "0");
    let x: f64 = data(&canvas, "x").parse().unwrap();
    assert!(x.abs() <= 0.05, "a start within ±0.05: {x}");
    // Every parameter has a labelled slider and an exact-value field.
    for id in [
        "cp-gravity",
        "cp-cart-mass",
        "cp-pole-mass",
        "cp-half-length",
        "cp-force",
        "cp-tau",
        "cp-theta-threshold",
        "cp-x-threshold",
        "cp-max-steps",
        "cp-start-range",
    ] {
        let label = find(&root, &format!("label[for=\"{id}\"]"));
        assert!(!label.text_content().unwrap().is_empty(), "{id}");
        find(&root, &format!("#{id}-exact"));
    }
    assert_eq!(data(&find(&root, "#cp-gravity"), "value"), "9.8");
    assert_eq!(data(&find(&root, "#cp-theta-threshold"), "value"), "12");
    find(&root, "label[for=\"cp-integrator\"]");
    find(&root, "label[for=\"cp-reward\"]");
    button(&root, "Reset to defaults");
    button(&root, "← Push left");
    button(&root, "Push right →");
    root.remove();
}

#[wasm_bindgen_test]
async fn a_bad_parameter_shows_a_message_and_keeps_the_old_value() {
    let root = mount_cartpole().await;
    let exact: HtmlInputElement = find(&root, "#cp-tau-exact").dyn_into().unwrap();
    exact.set_value("0");
    fire(&exact, "change");
    yew::scheduler::flush().await;
    let alert = find(&root, "[role=alert]");
    let text = alert.text_content().unwrap();
    // In the field's own units and words (#17 item 15).
    assert!(
        text.contains("Time step τ (s): 0 s is out of range: it must lie in (0 s, 1 s]; it stays 0.02."),
        "{text}"
    );
    assert_eq!(exact.value(), "0.02");
    assert_eq!(data(&find(&root, "#cp-tau"), "value"), "0.02");
    // Not a number at all.
    let mass: HtmlInputElement = find(&root, "#cp-cart-mass-exact").dyn_into().unwrap();
    mass.set_value("");
    fire(&mass, "change");
    yew::scheduler::flush().await;
    assert!(find(&root, "[role=alert]")
        .text_content()
        .unwrap()
        .contains("is not a number"));
    assert_eq!(mass.value(), "1");
    // A start range the angle limit no longer covers is rejected too (the
    // check involves two parameters), and the slider keeps its value.
    let theta: HtmlInputElement = find(&root, "#cp-theta-threshold").dyn_into().unwrap();
    theta.set_value("2");
    fire(&theta, "input");
    yew::scheduler::flush().await;
    let text = find(&root, "[role=alert]").text_content().unwrap();
    assert!(
        text.contains("the start range 0.05 must be ≥ 0 and below both limits"),
        "{text}"
    );
    assert_eq!(data(&find(&root, "#cp-theta-threshold"), "value"), "12");
    // A good value clears the message and applies; Reset to defaults restores.
    theta.set_value("20");
    fire(&theta, "input");
    yew::scheduler::flush().await;
    assert!(root.query_selector("[role=alert]").unwrap().is_none());
    assert_eq!(data(&find(&root, "#cp-theta-threshold"), "value"), "20");
    button(&root, "Reset to defaults").click();
    yew::scheduler::flush().await;
    assert_eq!(data(&find(&root, "#cp-theta-threshold"), "value"), "12");
    root.remove();
}

#[wasm_bindgen_test]
async fn the_arrow_keys_push_the_cart_while_the_view_is_mounted() {
    let root = mount_cartpole().await;
    let canvas = anim(&root);
    let x0: f64 = data(&canvas, "x").parse().unwrap();
    key("keydown", "ArrowRight");
    yew::scheduler::flush().await;
    // Let the animation run a few steps (50 steps/s in real time).
    let mut steps = 0;
    for _ in 0..60 {
        frames(1).await;
        steps = data(&anim(&root), "step").parse().unwrap();
        if steps >= 3 {
            break;
        }
    }
    assert!(steps >= 3, "the animation advanced: {steps} steps");
    let canvas = anim(&root);
    let x1: f64 = data(&canvas, "x").parse().unwrap();
    assert!(x1 > x0, "pushed right: {x0} → {x1}");
    assert!(canvas.get_attribute("aria-label").unwrap().contains("pushing right"));
    // Pause stops the animation.
    button(&root, "Pause").click();
    yew::scheduler::flush().await;
    let paused = data(&anim(&root), "step");
    frames(5).await;
    assert_eq!(data(&anim(&root), "step"), paused);
    root.remove();
    // Unmounted: the key listener is gone (a key press changes nothing and
    // does not panic).
    key("keydown", "ArrowLeft");
}

#[wasm_bindgen_test]
async fn training_reinforce_in_chunks_solves_and_reports_it() {
    let root = mount_cartpole().await;
    let a: HtmlSelectElement = find(&root, "#cp-learner-a").dyn_into().unwrap();
    a.set_value("reinforce");
    fire(&a, "change");
    let b: HtmlSelectElement = find(&root, "#cp-learner-b").dyn_into().unwrap();
    b.set_value("none");
    fire(&b, "change");
    yew::scheduler::flush().await;
    button(&root, "Train").click();
    yew::scheduler::flush().await;
    let progress = find(&root, "progress#cp-progress-a");
    assert_eq!(
        progress.get_attribute("aria-label").as_deref(),
        Some("Training progress A")
    );
    let mut status = String::new();
    for _ in 0..600 {
        frames(1).await;
        status = data(&find(&root, ".cp-run-a"), "status");
        if status != "training" {
            break;
        }
    }
    let run = find(&root, ".cp-run-a");
    assert_eq!(status, "solved");
    // Seed 0 with chunks of 10: the episode count the native example reports
    // (`cargo run --release --example cartpole_learning -- reinforce seeds=0..1`).
    assert_eq!(data(&run, "solved-episodes"), "180");
    let text = run.text_content().unwrap();
    assert!(
        text.contains("Reached 500 steps on 100/100 evaluation episodes after 180 episodes"),
        "{text}"
    );
    assert!(
        text.contains("greedy policy: 100/100 evaluation episodes reach 500"),
        "{text}"
    );
    root.remove();
}

#[wasm_bindgen_test]
async fn imitation_without_play_says_so() {
    let root = mount_cartpole().await;
    let a: HtmlSelectElement = find(&root, "#cp-learner-a").dyn_into().unwrap();
    a.set_value("imitation-play");
    fire(&a, "change");
    yew::scheduler::flush().await;
    button(&root, "Train").click();
    yew::scheduler::flush().await;
    let text = find(&root, "[role=alert]").text_content().unwrap();
    assert!(text.contains("nothing recorded yet"), "{text}");
    root.remove();
}

/// The golden runs of tests/common/golden.rs, recorded natively: a seed
/// gives the same run in the browser.
#[wasm_bindgen_test]
fn a_seed_gives_the_natively_recorded_run_in_wasm32() {
    for (kind, want) in GOLDEN_LENGTHS {
        let mut l = AnyLearner::new(kind, Params::default()).unwrap();
        assert_eq!(l.train_episodes(12, &mut LabRng::new(GOLDEN_SEED)), want, "{kind:?}");
    }
}

/// BOXES seed 0: the sums of each block of 500 training episode lengths.
#[wasm_bindgen_test]
fn boxes_blocks_of_500_episodes_match_native() {
    let mut l = AnyLearner::new(LearnerKind::Boxes, Params::default()).unwrap();
    let lengths = l.train_episodes(6000, &mut LabRng::new(0));
    let blocks: Vec<usize> = lengths.chunks(500).map(|c| c.iter().sum()).collect();
    assert_eq!(blocks, BOXES_BLOCKS_SEED_0);
}

/// Episodes until 100/100 evaluation episodes reach the limit, in chunks of
/// 10, by the page's own protocol.
fn episodes_to_solve(kind: LearnerKind, seed: u64) -> Option<usize> {
    let learner = AnyLearner::new(kind, Params::default()).unwrap();
    TrainingRun::new(learner, seed, 20_000, 0.0).run_to_end()
}

/// The native figures of `cargo run --release --example cartpole_learning`,
/// REINFORCE seed 3 among them: its softmax's `exp` is the portable one of
/// `src/math.rs` (as the physics' sin/cos are, `cartpole::trig`), so the run
/// no longer drifts apart from the native one (it once gave 270 episodes
/// natively and 440 here; both give 440 now).
#[wasm_bindgen_test]
fn episodes_to_solve_match_the_native_example() {
    for (kind, seed, episodes) in EPISODES_TO_SOLVE {
        assert_eq!(episodes_to_solve(kind, seed), Some(episodes), "{kind:?} seed {seed}");
    }
}
