//! Browser tests of the Policy-search tab (wasm-bindgen-test in headless
//! Chromium): mount the app, open the tab, and check the DOM — the
//! accessible stage, every setting, a refused value, training in frames to
//! the same run as the core's, teaching by dragging the cup (pointer
//! events), the language switch, the time step and the rollout length as
//! fields, and a run file loaded through the file input (a bad one refused).
//!
//! Run: `wasm-pack test --headless --chrome --mode no-install --chromedriver /usr/bin/chromedriver -- --test web_policy_search`
#![cfg(target_arch = "wasm32")]

use rl_lab::ball_in_cup::fields::{SEARCH_FIELDS, TASK_FIELDS};
use rl_lab::ball_in_cup::{BallInCup, PolicySearch, SearchConfig, SearchMethod};
use rl_lab::ui::OneModuleApp;
use wasm_bindgen::JsCast;
use wasm_bindgen_test::*;
use web_sys::{Element, HtmlInputElement, HtmlSelectElement};

wasm_bindgen_test_configure!(run_in_browser);

fn document() -> web_sys::Document {
    web_sys::window().unwrap().document().unwrap()
}

/// Mounts the app and opens the Policy search tab.
async fn mount() -> Element {
    let root = document().create_element("div").unwrap();
    document().body().unwrap().append_child(&root).unwrap();
    rl_lab::i18n::use_catalogue(&rl_lab::i18n::RESOURCES);
    yew::Renderer::<OneModuleApp>::with_root(root.clone()).render();
    yew::scheduler::flush().await;
    let tabs = root.query_selector_all("[role=tab]").unwrap();
    let tab = (0..tabs.length())
        .filter_map(|i| tabs.item(i)?.dyn_into::<web_sys::HtmlElement>().ok())
        .find(|t| t.text_content().as_deref() == Some("Policy search"))
        .expect("a Policy search tab");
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

fn button(root: &Element, text: &str) -> web_sys::HtmlElement {
    let buttons = root.query_selector_all("button").unwrap();
    (0..buttons.length())
        .filter_map(|i| buttons.item(i)?.dyn_into::<web_sys::HtmlElement>().ok())
        .find(|b| b.text_content().as_deref() == Some(text))
        .unwrap_or_else(|| panic!("no button {text}"))
}

async fn sleep_ms(ms: u64) {
    yew::platform::time::sleep(std::time::Duration::from_millis(ms)).await;
}

/// Lets the view's frame loop run for about `n` frames.
async fn frames(n: usize) {
    for _ in 0..n {
        sleep_ms(17).await;
    }
    yew::scheduler::flush().await;
}

fn data(el: &Element, name: &str) -> String {
    el.get_attribute(&format!("data-{name}")).unwrap_or_default()
}

fn stage(root: &Element) -> Element {
    find(root, "canvas.ps-stage-canvas")
}

/// Waits until the stage knows its size (a ResizeObserver reports it after the first layout).
async fn laid_out(root: &Element) -> Element {
    for _ in 0..100 {
        if data(&stage(root), "scale").parse::<f64>().unwrap_or(0.0) > 10.0 {
            break;
        }
        frames(1).await;
    }
    stage(root)
}

/// Sets a typed field and commits it (as Enter does).
async fn type_into(root: &Element, selector: &str, text: &str) {
    let input: HtmlInputElement = find(root, selector).dyn_into().unwrap();
    input.set_value(text);
    fire(&input, "change");
    yew::scheduler::flush().await;
}

/// Dispatches a pointer event at (x, y) CSS pixels of the canvas.
fn pointer(canvas: &Element, kind: &str, x: f64, y: f64) {
    let dispatch = js_sys::Function::new_with_args(
        "el, kind, x, y",
        "const r = el.getBoundingClientRect();
         el.dispatchEvent(new PointerEvent(kind, { clientX: r.left + x, clientY: r.top + y, pointerId: 7,
             pointerType: 'mouse', isPrimary: true, button: 0, buttons: kind === 'pointerup' ? 0 : 1,
             bubbles: true, cancelable: true }))",
    );
    let args = js_sys::Array::of4(&canvas.into(), &kind.into(), &x.into(), &y.into());
    dispatch.apply(&wasm_bindgen::JsValue::NULL, &args).unwrap();
}

#[wasm_bindgen_test]
async fn the_tab_shows_an_accessible_stage_and_every_setting() {
    let root = mount().await;
    let canvas = laid_out(&root).await;
    assert_eq!(canvas.get_attribute("role").as_deref(), Some("img"));
    let label = canvas.get_attribute("aria-label").unwrap();
    assert!(
        label.starts_with("Ball-in-a-cup animation of the starting policy (the built-in demonstration"),
        "{label}"
    );
    assert!(
        label.contains("t = 0.00 s of 2.00 s; cup at (0.000, 0.000) m, ball at (0.000, -0.400) m"),
        "{label}"
    );
    assert_eq!(data(&canvas, "source"), "start");
    assert_eq!(data(&canvas, "inside"), "false");
    assert_eq!(data(&canvas, "caught"), "false");
    assert!(data(&canvas, "scale").parse::<f64>().unwrap() > 10.0);
    // The canvas takes touches as drags, not as scrolling.
    let style = web_sys::window().unwrap().get_computed_style(&canvas).unwrap().unwrap();
    assert_eq!(style.get_property_value("touch-action").unwrap(), "none");
    for s in SEARCH_FIELDS.iter().chain(TASK_FIELDS.iter()) {
        let label = find(&root, &format!("label[for=\"{}\"]", s.id));
        assert!(!label.text_content().unwrap().is_empty(), "{}", s.id);
        find(&root, &format!("#{}-exact", s.id));
    }
    assert_eq!(data(&find(&root, "#ps-string"), "value"), "0.4");
    for id in [
        "ps-seed",
        "ps-budget",
        "ps-pace",
        "ps-speed",
        "ps-show",
        "ps-show-learner",
        "ps-time",
    ] {
        find(&root, &format!("label[for=\"{id}\"]"));
    }
    for b in [
        "Train",
        "One rollout",
        "One update",
        "Reset",
        "Play",
        "Go to t_c",
        "Default settings",
    ] {
        button(&root, b);
    }
    // The reward formula with the demonstration's numbers.
    let formula = find(&root, ".ps-equation").text_content().unwrap();
    assert!(
        formula.starts_with("r(t_c = 1.") && formula.contains("= 0.05"),
        "{formula}"
    );
    let status = find(&root, ".ps-status");
    assert_eq!(status.get_attribute("role").as_deref(), Some("status"));
    root.remove();
}

#[wasm_bindgen_test]
async fn a_bad_setting_shows_a_message_and_keeps_the_old_value() {
    let root = mount().await;
    type_into(&root, "#ps-string-exact", "0.1").await;
    let alert = find(&root, "[role=alert]");
    let text = alert.text_content().unwrap();
    assert!(
        text.starts_with("String length L (m) = 0.1 m is refused: the string must be longer"),
        "{text}"
    );
    assert!(text.ends_with("It stays 0.4 m."), "{text}");
    assert_eq!(data(&find(&root, "#ps-string"), "value"), "0.4");
    type_into(&root, "#ps-budget", "0").await;
    let text = find(&root, "[role=alert]").text_content().unwrap();
    assert_eq!(
        text,
        "Rollout budget = 0 is refused: it must lie in [1, 10000]. It stays 200."
    );
    // A physical parameter: refused in its units, the old value kept.
    type_into(&root, "#ps-gravity-exact", "-1").await;
    assert_eq!(
        find(&root, "[role=alert]").text_content().unwrap(),
        "Gravity g (m/s²) = −1 m/s² is refused: it must lie in [0 m/s², 100 m/s²]. It stays 9.81 m/s²."
    );
    assert_eq!(data(&find(&root, "#ps-gravity"), "value"), "9.81");
    type_into(&root, "#ps-ball-radius-exact", "0.06").await;
    let text = find(&root, "[role=alert]").text_content().unwrap();
    assert!(
        text.contains("the opening must be wider than the ball") && text.ends_with("It stays 0.018 m."),
        "{text}"
    );
    assert_eq!(data(&find(&root, "#ps-ball-radius"), "value"), "0.018");
    // A good value clears the message.
    type_into(&root, "#ps-budget", "30").await;
    assert!(root.query_selector("[role=alert]").unwrap().is_none());
    root.remove();
}

#[wasm_bindgen_test]
async fn train_runs_both_learners_in_frames_as_the_core_does() {
    let root = mount().await;
    type_into(&root, "#ps-budget", "40").await;
    type_into(&root, "#ps-seed", "2").await;
    button(&root, "Train").click();
    yew::scheduler::flush().await;
    let section = find(&root, "section.policy-search");
    let mut waited = 0;
    while data(&section, "status") != "done" {
        frames(5).await;
        waited += 1;
        assert!(waited < 600, "training did not finish: {}", data(&section, "status"));
    }
    for m in [SearchMethod::Power, SearchMethod::FiniteDifference] {
        let run = find(&root, &format!(".ps-run-{}", m.name()));
        assert_eq!(data(&run, "rollouts"), "40");
        assert_eq!(data(&run, "seed"), "2");
        let returns: Vec<f64> = data(&run, "returns").split(',').map(|v| v.parse().unwrap()).collect();
        let mut core = PolicySearch::new(BallInCup::standard(), m, SearchConfig::default(), 2).unwrap();
        core.train(40);
        assert_eq!(returns, core.returns(), "{m:?}");
        assert_eq!(
            data(&run, "first-catch"),
            core.first_catch().map(|k| k.to_string()).unwrap_or_default()
        );
    }
    // The curves chart says what it shows; the animation now shows PoWER's best.
    let curves = find(&root, "canvas.ps-curves");
    let label = curves.get_attribute("aria-label").unwrap();
    assert!(
        label.starts_with("Return per rollout, 2 learners: 40 of 40 rollouts"),
        "{label}"
    );
    let canvas = stage(&root);
    assert_eq!(data(&canvas, "source"), "best");
    assert_eq!(data(&canvas, "learner"), "power");
    root.remove();
}

#[wasm_bindgen_test]
async fn dragging_the_cup_teaches_a_new_starting_policy() {
    let root = mount().await;
    let canvas = laid_out(&root).await;
    let scale: f64 = data(&canvas, "scale").parse().unwrap();
    let (ox, oy): (f64, f64) = (
        data(&canvas, "origin-x").parse().unwrap(),
        data(&canvas, "origin-y").parse().unwrap(),
    );
    // Grab the cup at the origin and move it 15 cm to the right and back over 0.4 s.
    pointer(&canvas, "pointerdown", ox, oy);
    yew::scheduler::flush().await;
    assert_eq!(data(&stage(&root), "dragging"), "true");
    for k in 1..=20 {
        sleep_ms(20).await;
        let u = k as f64 / 20.0;
        let dx = 0.15 * (std::f64::consts::PI * u).sin();
        pointer(&canvas, "pointermove", ox + dx * scale, oy);
        yew::scheduler::flush().await;
    }
    let label = stage(&root).get_attribute("aria-label").unwrap();
    assert!(label.starts_with("Teaching: t = "), "{label}");
    pointer(&canvas, "pointerup", ox, oy);
    yew::scheduler::flush().await;
    let section = find(&root, "section.policy-search");
    assert_eq!(data(&section, "start"), "taught");
    let samples: usize = data(&section, "demo-samples").parse().unwrap();
    assert!(samples >= 10, "{samples} samples");
    let tau: f64 = data(&section, "demo-duration").parse().unwrap();
    assert!((0.3..1.5).contains(&tau), "τ = {tau} s");
    let status = find(&root, ".notice[role=status]").text_content().unwrap();
    assert!(status.starts_with("Your demonstration ("), "{status}");
    assert_eq!(data(&stage(&root), "dragging"), "false");
    assert!(find(&root, ".ps-start-line")
        .text_content()
        .unwrap()
        .contains("your demonstration"));
    // Back to the built-in one.
    button(&root, "Use the built-in demonstration").click();
    yew::scheduler::flush().await;
    assert_eq!(data(&find(&root, "section.policy-search"), "start"), "builtin");
    root.remove();
}

#[wasm_bindgen_test]
async fn the_view_speaks_slovenian_and_german() {
    let root = mount().await;
    let select: HtmlSelectElement = find(&root, "#language").dyn_into().unwrap();
    for (code, tab, decimal) in [
        ("sl", "Iskanje strategije", "r(t_c = 1,"),
        ("de", "Strategiesuche", "r(t_c = 1,"),
    ] {
        select.set_value(code);
        fire(&select, "change");
        yew::scheduler::flush().await;
        let selected = find(&root, "[role=tab][aria-selected=true]").text_content().unwrap();
        assert_eq!(selected, tab);
        let formula = find(&root, ".ps-equation").text_content().unwrap();
        assert!(formula.starts_with(decimal), "{code}: {formula}");
        let label = stage(&root).get_attribute("aria-label").unwrap();
        assert!(!label.contains("Ball-in-a-cup animation"), "{code}: {label}");
    }
    select.set_value("en");
    fire(&select, "change");
    yew::scheduler::flush().await;
    root.remove();
}

/// Chooses a file with `text` named `name` in the file input `selector`, as a person picking it does.
async fn choose_file(root: &Element, selector: &str, name: &str, text: &str) {
    let input = find(root, selector);
    let choose = js_sys::Function::new_with_args(
        "input, name, text",
        "const t = new DataTransfer();
         t.items.add(new File([text], name, { type: 'application/json' }));
         input.files = t.files;
         input.dispatchEvent(new Event('change', { bubbles: true }));",
    );
    let args = js_sys::Array::of3(&input.into(), &name.into(), &text.into());
    choose.apply(&wasm_bindgen::JsValue::NULL, &args).unwrap();
    // The file is read asynchronously.
    for _ in 0..50 {
        frames(1).await;
        let notice = root.query_selector("section.policy-search .notice").unwrap();
        if notice.is_some_and(|n| n.text_content().unwrap_or_default().contains(name)) {
            break;
        }
    }
}

#[wasm_bindgen_test]
async fn the_time_step_and_the_rollout_length_are_fields_and_a_run_file_loads_back() {
    use rl_lab::ball_in_cup::fields::PsField;
    use rl_lab::ball_in_cup::lab::{PolicySearchLab, PolicySearchMsg};
    use rl_lab::lab::Lab;
    let root = mount().await;
    laid_out(&root).await;
    assert_eq!(data(&find(&root, "#ps-time-step"), "value"), "0.001");
    assert_eq!(data(&find(&root, "#ps-duration"), "value"), "2");
    type_into(&root, "#ps-duration-exact", "0").await;
    assert_eq!(
        find(&root, "[role=alert]").text_content().unwrap(),
        "Rollout length T (s) = 0 s is refused: it must lie in (0 s, 20 s]. It stays 2 s."
    );
    type_into(&root, "#ps-duration-exact", "2.5").await;
    assert_eq!(data(&find(&root, "#ps-duration"), "value"), "2.5");
    let start = find(&root, ".ps-start-line").text_content().unwrap();
    assert!(start.contains("a rollout lasts 2.50 s"), "{start}");
    // The file buttons.
    button(&root, "Download the run (JSON)");
    let label = find(&root, "label[for=\"ps-load-run\"]");
    assert_eq!(label.text_content().unwrap(), "Load a run");
    // A run file made natively (another seed, T and τ_s) loads through the file input.
    let mut made = PolicySearchLab::new();
    made.apply(PolicySearchMsg::SetField(PsField::TimeStep, 0.002), 0.0);
    made.apply(PolicySearchMsg::SetField(PsField::Duration, 2.2), 0.0);
    made.apply(PolicySearchMsg::SetSeed(9), 0.0);
    let text = made.run_file().to_json();
    choose_file(&root, "#ps-load-run", "made.json", &text).await;
    let status = find(&root, "section.policy-search .notice")
        .text_content()
        .unwrap_or_default();
    assert!(
        status.contains("Loaded the run made.json: the built-in demonstration, seed 9"),
        "{status}"
    );
    assert_eq!(data(&find(&root, "#ps-time-step"), "value"), "0.002");
    assert_eq!(data(&find(&root, "#ps-duration"), "value"), "2.2");
    let seed: HtmlInputElement = find(&root, "#ps-seed").dyn_into().unwrap();
    assert_eq!(seed.value(), "9");
    // A broken file: the reason, and the view as it was.
    choose_file(&root, "#ps-load-run", "broken.json", "{\"version\": 1, \"physics\": {").await;
    let alert = find(&root, "[role=alert]").text_content().unwrap();
    assert!(
        alert.starts_with("broken.json was not loaded: the parameter file is not valid JSON for ball-in-a-cup")
            && alert.ends_with("The view is as it was."),
        "{alert}"
    );
    assert_eq!(data(&find(&root, "#ps-duration"), "value"), "2.2");
    assert_eq!(seed.value(), "9");
    root.remove();
}
