//! Browser tests of the Learn view (wasm-bindgen-test in headless Chromium):
//! mount the app, open the Learn tab, act, and check the DOM against the
//! core's own agent run with the same settings and seed.
//!
//! Run: `wasm-pack test --headless --chrome --mode no-install --chromedriver /usr/bin/chromedriver -- --test web_learn`
#![cfg(target_arch = "wasm32")]

mod common;

use rl_lab::gridworld::{presets, Action};
use rl_lab::learn::settings::{LearnerChoice, Settings};
use rl_lab::learn::{Agent, Update};
use wasm_bindgen::{JsCast, JsValue};
use wasm_bindgen_test::*;
use web_sys::{Element, HtmlInputElement, HtmlSelectElement};

wasm_bindgen_test_configure!(run_in_browser);

fn fire(el: &Element, kind: &str) {
    let init = web_sys::EventInit::new();
    init.set_bubbles(true);
    let event = web_sys::Event::new_with_event_init_dict(kind, &init).unwrap();
    el.dispatch_event(&event).unwrap();
}

fn find(root: &Element, selector: &str) -> Element {
    root.query_selector(selector)
        .unwrap()
        .unwrap_or_else(|| panic!("nothing matches {selector}"))
}

fn button(root: &Element, label: &str) -> web_sys::HtmlElement {
    let list = root.query_selector_all("button").unwrap();
    for i in 0..list.length() {
        let b: web_sys::HtmlElement = list.item(i).unwrap().dyn_into().unwrap();
        if b.text_content().as_deref() == Some(label) {
            return b;
        }
    }
    panic!("no button {label}")
}

async fn mount_learn() -> Element {
    let root = common::page::mount_fresh().await;
    let tab: web_sys::HtmlElement = find(&root, "[role=tab]#tab-learn").dyn_into().unwrap();
    tab.click();
    yew::scheduler::flush().await;
    root
}

fn attr(el: &Element, name: &str) -> String {
    el.get_attribute(name).unwrap_or_default()
}

fn num(el: &Element, name: &str) -> f64 {
    attr(el, name).parse().unwrap_or(f64::NAN)
}

/// Sets a text field and commits it.
async fn set_field(root: &Element, id: &str, value: &str) {
    let input: HtmlInputElement = find(root, &format!("#{id}")).dyn_into().unwrap();
    input.set_value(value);
    fire(&input, "change");
    yew::scheduler::flush().await;
}

async fn select(root: &Element, id: &str, value: &str) {
    let s: HtmlSelectElement = find(root, &format!("#{id}")).dyn_into().unwrap();
    s.set_value(value);
    fire(&s, "change");
    yew::scheduler::flush().await;
}

use common::page::wait_until;

/// The core's agent with the view's default settings on the AIMA grid.
fn core_agent(choice: LearnerChoice) -> (rl_lab::gridworld::Gridworld, Agent) {
    let g = presets::find("aima-4x3").unwrap().layout();
    let settings = Settings::default().with_learner(choice);
    let agent = Agent::new(&g, settings.config(&g)).unwrap();
    (g, agent)
}

#[wasm_bindgen_test]
async fn the_learn_tab_shows_a_fresh_learner_on_the_layout() {
    let root = mount_learn().await;
    let panel = find(&root, ".learner-1");
    assert_eq!(attr(&panel, "data-learner"), "q-learning");
    assert_eq!(attr(&panel, "data-episodes"), "0");
    let cells = panel.query_selector_all("[role=grid] [role=gridcell]").unwrap();
    assert_eq!(cells.length(), 12);
    for i in 0..cells.length() {
        let c: Element = cells.item(i).unwrap().dyn_into().unwrap();
        if let Some(u) = c.get_attribute("data-utility") {
            // Nothing learned yet: Q = 0, and the terminals are not known yet either.
            assert_eq!(u.parse::<f64>().unwrap(), 0.0);
        }
    }
    // The agent waits at the start cell (2, 0) = state 8.
    assert_eq!(attr(&find(&panel, ".learn-grid"), "data-agent"), "8");
    let progress = find(&root, "progress#train-progress");
    assert_eq!(
        find(&root, "label[for=train-progress]").text_content().as_deref(),
        Some("Training progress")
    );
    assert_eq!(attr(&progress, "data-done"), "0");
    root.remove();
}

#[wasm_bindgen_test]
async fn step_shows_the_transition_and_its_update_as_the_core_makes_it() {
    let root = mount_learn().await;
    button(&root, "Step").click();
    yew::scheduler::flush().await;
    let (g, mut agent) = core_agent(LearnerChoice::QLearning);
    let rec = agent.step();
    let panel = find(&root, ".learn-explain");
    assert_eq!(attr(&panel, "data-state"), rec.transition.state.to_string());
    assert_eq!(attr(&panel, "data-action"), rec.transition.action.name());
    assert_eq!(attr(&panel, "data-next"), rec.transition.next.to_string());
    let Update::Value {
        target,
        old,
        new,
        alpha,
        ..
    } = rec.update
    else {
        panic!("Q-learning makes value updates")
    };
    assert_eq!(num(&panel, "data-target"), target);
    assert_eq!(num(&panel, "data-old"), old);
    assert_eq!(num(&panel, "data-new"), new);
    assert_eq!(num(&panel, "data-alpha"), alpha);
    assert_eq!(new, old + alpha * (target - old));
    // Written out with its numbers: Q(1,1),a ← 0.000 + 0.1·(−0.040 + 1·0.000 − 0.000) = −0.004.
    let text = find(&panel, ".update-numbers").text_content().unwrap();
    let want = format!(
        "Q(1,1),{} ← 0.000 + 0.1·(−0.040 + 1·0.000 − 0.000) = −0.004",
        rec.transition.action.name()
    );
    assert_eq!(text, want);
    let head = find(&panel, ".transition").text_content().unwrap();
    assert!(head.starts_with("Episode 1, step 1: s = (1,1), a = "), "{head}");
    assert!(head.contains("r = −0.040"), "{head}");
    // The grid shows the learned Q of that cell: max over its actions.
    let (r, c) = g.position(rec.transition.state);
    let cell = find(
        &root,
        &format!(".learner-1 [role=gridcell][data-row=\"{r}\"][data-col=\"{c}\"]"),
    );
    assert_eq!(num(&cell, "data-utility"), agent.utility()[rec.transition.state]);
    // The agent moved to s'.
    assert_eq!(
        attr(&find(&root, ".learner-1 .learn-grid"), "data-agent"),
        rec.transition.next.to_string()
    );
    root.remove();
}

#[wasm_bindgen_test]
async fn reset_clears_the_learner() {
    let root = mount_learn().await;
    button(&root, "Step").click();
    button(&root, "Step").click();
    yew::scheduler::flush().await;
    assert_eq!(attr(&find(&root, ".learner-1"), "data-steps"), "2");
    button(&root, "Reset").click();
    yew::scheduler::flush().await;
    assert_eq!(attr(&find(&root, ".learner-1"), "data-steps"), "0");
    assert!(find(&root, ".learn-explain")
        .text_content()
        .unwrap()
        .contains("no step yet"));
    assert_eq!(attr(&find(&root, ".learner-1 .learn-grid"), "data-agent"), "8");
    root.remove();
}

#[wasm_bindgen_test]
async fn run_replays_the_core_episode_for_episode() {
    let root = mount_learn().await;
    set_field(&root, "run-episodes", "30").await;
    button(&root, "Run").click();
    yew::scheduler::flush().await;
    let progress = find(&root, "progress#train-progress");
    wait_until(|| attr(&progress, "data-finished") == "true").await;
    assert_eq!(attr(&progress, "value"), "30");
    let (g, mut agent) = core_agent(LearnerChoice::QLearning);
    agent.run_episodes(30);
    let panel = find(&root, ".learner-1");
    assert_eq!(attr(&panel, "data-episodes"), "30");
    assert_eq!(attr(&panel, "data-steps"), agent.steps().to_string());
    let u = agent.utility();
    for (s, &us) in u.iter().enumerate() {
        if g.cells()[s].is_wall() {
            continue;
        }
        let (r, c) = g.position(s);
        let cell = find(
            &root,
            &format!(".learner-1 [role=gridcell][data-row=\"{r}\"][data-col=\"{c}\"]"),
        );
        assert_eq!(num(&cell, "data-utility"), us, "cell ({r}, {c})");
    }
    let last100 = agent.returns();
    let mean = last100.iter().sum::<f64>() / last100.len() as f64;
    assert!((num(&panel, "data-mean-return") - mean).abs() < 1e-12);
    root.remove();
}

#[wasm_bindgen_test]
async fn the_arrow_keys_drive_passive_td_and_sarsa_refuses_with_a_message() {
    let root = mount_learn().await;
    select(&root, "learner", "td-optimal").await;
    let press = |key: &str| {
        js_sys::Function::new_no_args(&format!(
            "document.dispatchEvent(new KeyboardEvent('keydown', {{ key: '{key}', bubbles: true }}))"
        ))
        .call0(&JsValue::NULL)
        .unwrap();
    };
    press("ArrowUp");
    yew::scheduler::flush().await;
    // The core, driven the same way, gives the same step.
    let (_, mut agent) = core_agent(LearnerChoice::TdOptimal);
    let rec = agent.step_with(Action::Up).unwrap();
    let panel = find(&root, ".learn-explain");
    assert_eq!(attr(&panel, "data-by-hand"), "true");
    assert_eq!(attr(&panel, "data-action"), "up");
    assert_eq!(attr(&panel, "data-next"), rec.transition.next.to_string());
    assert!(find(&panel, ".update-numbers")
        .text_content()
        .unwrap()
        .starts_with("U(1,1) ← 0.000 + 0.1·(−0.040 + 1·0.000 − 0.000)"));
    assert_eq!(attr(&find(&root, ".learner-1"), "data-steps"), "1");
    // TD has a step: SARSA waits for the reset, and the page says so.
    select(&root, "learner", "sarsa").await;
    assert!(find(&root, ".settings-pending")
        .text_content()
        .unwrap()
        .contains("The new settings start with the next reset"));
    button(&root, "Reset with the new settings").click();
    yew::scheduler::flush().await;
    press("ArrowLeft");
    yew::scheduler::flush().await;
    let alert = find(&root, "[role=alert]").text_content().unwrap();
    assert!(alert.contains("SARSA chooses its next action itself"), "{alert}");
    assert_eq!(attr(&find(&root, ".learner-1"), "data-steps"), "0");
    root.remove();
}

#[wasm_bindgen_test]
async fn a_non_number_gives_a_clear_message_and_keeps_the_settings() {
    let root = mount_learn().await;
    set_field(&root, "seed", "seven").await;
    let alert = find(&root, "[role=alert]").text_content().unwrap();
    assert!(alert.contains("Seed: `seven` is not a whole number"), "{alert}");
    assert_eq!(
        find(&root, "#seed").dyn_into::<HtmlInputElement>().unwrap().value(),
        "0"
    );
    set_field(&root, "alpha-exact", "2").await;
    let alert = find(&root, "[role=alert]").text_content().unwrap();
    assert!(alert.contains("Learning rate α: 2 is out of range"), "{alert}");
    assert!(find(&root, ".learner-1 .panel-settings")
        .text_content()
        .unwrap()
        .contains("α = 0.1"));
    root.remove();
}

#[wasm_bindgen_test]
async fn side_by_side_shows_two_learners_with_their_own_grids() {
    let root = mount_learn().await;
    let compare: HtmlInputElement = find(&root, "#compare").dyn_into().unwrap();
    compare.set_checked(true);
    fire(&compare, "change");
    yew::scheduler::flush().await;
    assert_eq!(attr(&find(&root, ".learner-2"), "data-learner"), "sarsa");
    assert_eq!(
        root.query_selector_all(".learner-panel [role=grid]").unwrap().length(),
        2
    );
    button(&root, "Step").click();
    yew::scheduler::flush().await;
    assert_eq!(attr(&find(&root, ".learner-1"), "data-steps"), "1");
    assert_eq!(attr(&find(&root, ".learner-2"), "data-steps"), "1");
    assert_eq!(root.query_selector_all(".learn-explain").unwrap().length(), 2);
    root.remove();
}

/// Chooses a file with `text` in the file input `#id`, as a person picking
/// one does (the input's `files`, then a change event), and waits for the
/// view to have read it.
async fn choose_file(root: &Element, id: &str, name: &str, text: &str) {
    let input: HtmlInputElement = find(root, &format!("#{id}")).dyn_into().unwrap();
    let parts = js_sys::Array::of1(&JsValue::from_str(text));
    let file = web_sys::File::new_with_str_sequence(&parts, name).unwrap();
    let transfer = web_sys::DataTransfer::new().unwrap();
    let items = js_sys::Reflect::get(&transfer, &JsValue::from_str("items")).unwrap();
    let add: js_sys::Function = js_sys::Reflect::get(&items, &JsValue::from_str("add"))
        .unwrap()
        .dyn_into()
        .unwrap();
    add.call1(&items, &file).unwrap();
    input.set_files(transfer.files().as_ref());
    fire(&input, "change");
    // The file is read asynchronously.
    let notice = || {
        root.query_selector(".notice")
            .unwrap()
            .and_then(|n| n.text_content())
            .is_some_and(|t| t.contains(name))
    };
    wait_until(notice).await;
}

#[wasm_bindgen_test]
async fn a_q_table_loads_to_compare_and_to_continue_and_a_bad_one_is_refused() {
    let root = mount_learn().await;
    set_field(&root, "run-episodes", "40").await;
    button(&root, "Run").click();
    yew::scheduler::flush().await;
    let progress = find(&root, "progress#train-progress");
    wait_until(|| attr(&progress, "data-finished") == "true").await;
    assert!(!button(&root, "Download the Q table (JSON)").has_attribute("disabled"));
    // The same run in the core: the table its download holds.
    let (g, mut agent) = core_agent(LearnerChoice::QLearning);
    agent.run_episodes(40);
    let json = rl_lab::learn::QTable::from_agent(&agent).to_json();
    choose_file(&root, "learn-load-q-compare", "mine.json", &json).await;
    let panel = find(&root, ".loaded-panel");
    assert_eq!(attr(&panel, "data-file"), "mine.json");
    let compare = find(&root, ".learn-q-compare");
    assert_eq!(attr(&compare, "data-agree"), "9");
    assert_eq!(attr(&compare, "data-open"), "9");
    assert_eq!(num(&compare, "data-max-diff"), 0.0);
    assert_eq!(
        root.query_selector_all(".learn-boards [role=grid]").unwrap().length(),
        2,
        "learner 1 and the loaded table"
    );
    // Reset, then continue from the table: learner 1's values are the table's.
    button(&root, "Reset").click();
    yew::scheduler::flush().await;
    assert!(num(&find(&root, ".learn-q-compare"), "data-max-diff") > 0.0);
    choose_file(&root, "learn-load-q-continue", "again.json", &json).await;
    assert_eq!(num(&find(&root, ".learn-q-compare"), "data-max-diff"), 0.0);
    let u = agent.utility();
    for &s in agent.env().open_cells() {
        let (r, c) = g.position(s);
        let cell = find(
            &root,
            &format!(".learner-1 [role=gridcell][data-row=\"{r}\"][data-col=\"{c}\"]"),
        );
        assert_eq!(num(&cell, "data-utility"), u[s], "cell ({r}, {c})");
    }
    button(&root, "Hide the loaded Q table").click();
    yew::scheduler::flush().await;
    assert!(root.query_selector(".loaded-panel").unwrap().is_none());
    // A file that is not a Q table is refused, saying which and why.
    choose_file(
        &root,
        "learn-load-q-compare",
        "net.json",
        r#"{"format":"rl-lab-network","version":1}"#,
    )
    .await;
    let alert = find(&root, ".notice.error");
    assert!(alert
        .text_content()
        .unwrap()
        .contains("net.json is not an RL Lab Q table (its format is “rl-lab-network”"));
    assert!(root.query_selector(".loaded-panel").unwrap().is_none());
    root.remove();
}
