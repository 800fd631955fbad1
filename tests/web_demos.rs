//! Browser tests of the Demonstrations view (wasm-bindgen-test in headless
//! Chromium): mount the app, open the Demonstrations tab, act as a student
//! would, and check the DOM against the core run the same way.
//!
//! Run: `wasm-pack test --headless --chrome --mode no-install --chromedriver /usr/bin/chromedriver -- --test web_demos`
#![cfg(target_arch = "wasm32")]

mod common;

use rl_lab::demos::{generate, BehaviourClone, Execution, Generation, Recorder};
use rl_lab::gridworld::{presets, Action};
use rl_lab::irl::{IrlConfig, IrlMethod, IrlRun};
use wasm_bindgen::{JsCast, JsValue};
use wasm_bindgen_test::*;
use web_sys::{Element, HtmlSelectElement};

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

fn find_all(root: &Element, selector: &str) -> Vec<Element> {
    let list = root.query_selector_all(selector).unwrap();
    (0..list.length())
        .map(|i| list.item(i).unwrap().dyn_into().unwrap())
        .collect()
}

fn button(root: &Element, label: &str) -> web_sys::HtmlElement {
    for b in find_all(root, "button") {
        if b.text_content().as_deref() == Some(label) {
            return b.dyn_into().unwrap();
        }
    }
    panic!("no button {label}")
}

fn attr(el: &Element, name: &str) -> String {
    el.get_attribute(name).unwrap_or_default()
}

fn press(key: &str) {
    js_sys::Function::new_no_args(&format!(
        "document.dispatchEvent(new KeyboardEvent('keydown', {{ key: '{key}', bubbles: true }}))"
    ))
    .call0(&JsValue::NULL)
    .unwrap();
}

use common::page::wait_until;

/// A fresh app (nothing saved) on the Demonstrations tab; `goal_pit` opens
/// the inverse-RL layout with the view's own button.
async fn mount_demos(goal_pit: bool) -> Element {
    let root = common::page::mount_fresh().await;
    let tab: web_sys::HtmlElement = find(&root, "[role=tab]#tab-demos").dyn_into().unwrap();
    assert_eq!(tab.text_content().as_deref(), Some("Demonstrations"));
    tab.click();
    yew::scheduler::flush().await;
    if goal_pit {
        button(&root, "Open the inverse-RL layout (two rooms, a goal and a pit)").click();
        yew::scheduler::flush().await;
        wait_until(|| attr(&find(&root, "section.demos"), "data-open") == "37").await;
    }
    root
}

fn view(root: &Element) -> Element {
    find(root, "section.demos")
}

/// The cells of one board, row-major.
fn cells(root: &Element, board: &str) -> Vec<Element> {
    find_all(root, &format!("{board} [role=gridcell]"))
}

#[wasm_bindgen_test]
async fn the_tab_shows_the_layout_with_its_boards_and_labelled_controls() {
    let root = mount_demos(false).await;
    let section = view(&root);
    assert_eq!(attr(&section, "aria-label"), "Learning from demonstrations");
    assert_eq!(attr(&section, "data-demonstrations"), "0");
    // AIMA's 4 × 3: the start (2, 0), 9 open cells.
    assert_eq!(attr(&section, "data-start"), "2,0");
    assert_eq!(attr(&section, "data-open"), "9");
    for board in [".demos-paths", ".demos-bc", ".demos-plan", ".demos-truth"] {
        assert_eq!(cells(&root, board).len(), 12, "{board}");
    }
    // Every control has a label; the canvases over the grids are hidden from readers.
    for id in [
        "demos-start-row",
        "demos-step-cap",
        "demos-expert",
        "demos-starts",
        "demos-method",
        "demos-speed",
    ] {
        assert!(
            root.query_selector(&format!("label[for={id}]")).unwrap().is_some(),
            "{id}"
        );
    }
    for c in find_all(&root, "canvas.demos-layer") {
        assert_eq!(attr(&c, "aria-hidden"), "true");
    }
    assert_eq!(attr(&find(&root, "canvas.demos-chart"), "role"), "img");
    // The cells speak of this board, not of utilities (our labels win over the grid view's).
    let wall = &cells(&root, ".demos-paths")[5];
    assert_eq!(attr(wall, "aria-label"), "row 1, col 1: wall");
    let start = &cells(&root, ".demos-bc")[8];
    assert_eq!(attr(start, "aria-label"), "row 2, col 0: no demonstration here");
    assert_eq!(attr(start, "data-seen"), "false");
    assert!(find(&root, ".demos-value")
        .text_content()
        .unwrap()
        .contains("U* = 0.705"));
    root.remove();
}

#[wasm_bindgen_test]
async fn arrow_keys_record_as_the_core_recorder_does() {
    let root = mount_demos(false).await;
    // AIMA's 4 × 3 from (2, 0): up, up, right, right, right under the layout's noise, seed 0.
    let keys = ["ArrowUp", "ArrowUp", "ArrowRight", "ArrowRight", "ArrowRight"];
    let g = presets::find("aima-4x3").unwrap().layout();
    let mut recorder = Recorder::new(&g, Execution::LayoutNoise, 100, 0).unwrap();
    recorder.begin((2, 0)).unwrap();
    for (k, key) in keys.iter().enumerate() {
        if !recorder.is_recording() {
            break;
        }
        press(key);
        yew::scheduler::flush().await;
        let action = [Action::Up, Action::Up, Action::Right, Action::Right, Action::Right][k];
        let mv = recorder.act(action).unwrap();
        assert_eq!(attr(&view(&root), "data-moves"), (k + 1).to_string());
        if mv.ended.is_none() {
            assert_eq!(attr(&view(&root), "data-agent"), format!("{},{}", mv.to.0, mv.to.1));
        }
    }
    press("Enter");
    recorder.end();
    yew::scheduler::flush().await;
    let want = recorder.demonstrations();
    assert_eq!(attr(&view(&root), "data-demonstrations"), want.len().to_string());
    let counts = want.counts(&g);
    for (i, cell) in cells(&root, ".demos-paths").iter().enumerate() {
        if !g.cells()[i].is_wall() {
            assert_eq!(attr(cell, "data-visits"), counts.visits[i].to_string(), "cell {i}");
        }
    }
    // Backspace takes a move back, Escape drops the path.
    press("ArrowLeft");
    yew::scheduler::flush().await;
    assert_eq!(attr(&view(&root), "data-recording"), "true");
    press("Backspace");
    yew::scheduler::flush().await;
    press("Escape");
    yew::scheduler::flush().await;
    assert_eq!(attr(&view(&root), "data-recording"), "false");
    assert_eq!(attr(&view(&root), "data-demonstrations"), want.len().to_string());
    root.remove();
}

#[wasm_bindgen_test]
async fn generate_clone_and_one_irl_step_match_the_core() {
    let root = mount_demos(true).await;
    button(&root, "Generate").click();
    yew::scheduler::flush().await;
    let g = presets::find("irl-goal-pit").unwrap().layout();
    let mut config = Generation::optimal(vec![(4, 0)]);
    config.episodes_per_start = 5;
    let demos = generate(&g, &config).unwrap();
    assert_eq!(attr(&view(&root), "data-demonstrations"), "5");
    assert!(find(&view(&root), "[role=status]")
        .text_content()
        .unwrap()
        .starts_with("Generated 5 demonstrations (the optimal policy (value iteration), ε = 0.00, seed 0)"));
    // Behaviour cloning: the core's policy, cell by cell; unseen cells say so.
    let clone = BehaviourClone::fit(&g, &demos).unwrap();
    for (i, cell) in cells(&root, ".demos-bc").iter().enumerate() {
        if g.cells()[i].is_open() {
            let want = clone.action(i).map(|a| a.name()).unwrap_or("");
            assert_eq!(attr(cell, "data-policy"), want, "cell {i}");
            assert_eq!(attr(cell, "data-seen"), clone.seen(i).to_string());
            if !clone.seen(i) {
                assert!(attr(cell, "aria-label").ends_with("no demonstration here"));
            }
        }
    }
    // One MaxEnt iteration: the learner's visitation frequencies are the core's, to the bit.
    button(&root, "Step").click();
    yew::scheduler::flush().await;
    wait_until(|| attr(&find(&root, ".demos-irl-controls"), "data-iterations") == "1").await;
    let mut run = IrlRun::new(&g, &demos, &IrlConfig::new(IrlMethod::MaxEnt)).unwrap();
    run.step();
    wait_until(|| root.query_selector(".demos-learner").unwrap().is_some()).await;
    for (i, cell) in cells(&root, ".demos-learner").iter().enumerate() {
        assert_eq!(
            attr(cell, "data-value"),
            run.learner_visitation()[i].to_string(),
            "cell {i}"
        );
    }
    for (i, cell) in cells(&root, ".demos-difference").iter().enumerate() {
        assert_eq!(
            attr(cell, "data-value"),
            run.visitation_difference()[i].to_string(),
            "cell {i}"
        );
    }
    let reward = run.reward();
    for (i, cell) in cells(&root, ".demos-plan").iter().enumerate() {
        if !g.cells()[i].is_wall() {
            assert_eq!(attr(cell, "data-reward"), reward[i].to_string(), "cell {i}");
        }
    }
    let status = find(&root, ".demos-irl-status").text_content().unwrap();
    assert!(
        status.starts_with(
            "maximum-entropy IRL (Ziebart et al. 2008), iteration 1: mean log-likelihood of the demonstrated actions "
        ) && status.contains(", objective ℓ(θ) = "),
        "{status}"
    );
    root.remove();
}

#[wasm_bindgen_test]
async fn the_view_speaks_slovenian_and_german() {
    let root = mount_demos(false).await;
    let lang: HtmlSelectElement = find(&root, "#language").dyn_into().unwrap();
    for (code, tab, heading) in [
        (
            "sl",
            "Demonstracije",
            "Kloniranje vedenja in inverzno učenje drugo ob drugem",
        ),
        (
            "de",
            "Demonstrationen",
            "Verhaltensklonen und inverses RL nebeneinander",
        ),
    ] {
        lang.set_value(code);
        fire(&lang, "change");
        yew::scheduler::flush().await;
        assert_eq!(find(&root, "#tab-demos").text_content().as_deref(), Some(tab));
        assert_eq!(
            find(&root, "#demos-compare-title").text_content().as_deref(),
            Some(heading)
        );
        let text = view(&root).text_content().unwrap();
        assert!(!text.contains("demos-"), "{code}: an id shows: {text}");
    }
    // Numbers in the language's notation: U* = 0,705 in German.
    assert!(find(&root, ".demos-value").text_content().unwrap().contains("0,705"));
    lang.set_value("en");
    fire(&lang, "change");
    yew::scheduler::flush().await;
    root.remove();
}
