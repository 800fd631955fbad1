//! Browser tests of the Deep RL tab (wasm-bindgen-test in headless
//! Chromium): mount the app, open the tab, train short runs through the
//! controls, and check the DOM contract and that the charts, the replay
//! memory, the Q picture and the network are drawn (their canvases have ink).
//!
//! Run: `wasm-pack test --headless --chrome --mode no-install --chromedriver /usr/bin/chromedriver -- --test web_deep`
#![cfg(target_arch = "wasm32")]

mod common;

use wasm_bindgen::JsCast;
use wasm_bindgen_test::*;
use web_sys::{Element, HtmlInputElement, HtmlSelectElement};

wasm_bindgen_test_configure!(run_in_browser);

/// Mounts the app as a first visit finds it (in a wide container) and
/// opens the Deep RL tab.
async fn mount_deep() -> Element {
    let root = common::page::mount_fresh().await;
    root.set_attribute("style", "width: 1600px").unwrap();
    yew::scheduler::flush().await;
    let tabs = root.query_selector_all("[role=tab]").unwrap();
    let tab = (0..tabs.length())
        .filter_map(|i| tabs.item(i)?.dyn_into::<web_sys::HtmlElement>().ok())
        .find(|t| t.text_content().as_deref() == Some("Deep RL"))
        .expect("a Deep RL tab");
    tab.click();
    yew::scheduler::flush().await;
    frames(3).await;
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

/// Types `value` into the text field `#id` and commits it.
async fn type_into(root: &Element, id: &str, value: &str) {
    let input: HtmlInputElement = find(root, &format!("#{id}")).dyn_into().unwrap();
    input.set_value(value);
    fire(&input, "change");
    yew::scheduler::flush().await;
}

async fn choose(root: &Element, id: &str, value: &str) {
    let select: HtmlSelectElement = find(root, &format!("#{id}")).dyn_into().unwrap();
    select.set_value(value);
    fire(&select, "change");
    yew::scheduler::flush().await;
    frames(2).await;
}

/// Lets the frame loop run for about `n` frames.
async fn frames(n: usize) {
    for _ in 0..n {
        yew::platform::time::sleep(std::time::Duration::from_millis(17)).await;
    }
    yew::scheduler::flush().await;
}

fn data(el: &Element, name: &str) -> String {
    el.get_attribute(&format!("data-{name}")).unwrap_or_default()
}

/// Waits (frame by frame, at most `max_s` seconds) until the view's
/// `data-status` is no longer `training`.
async fn until_trained(root: &Element, max_s: f64) -> String {
    let t0 = js_sys::Date::now();
    loop {
        frames(5).await;
        let status = data(&find(root, "section.deep"), "status");
        if status != "training" {
            // The pictures of the end are drawn in the next frames.
            frames(4).await;
            return status;
        }
        assert!(
            js_sys::Date::now() - t0 < max_s * 1000.0,
            "still training after {max_s} s"
        );
    }
}

/// Pixels of the canvas that are not white.
fn ink(canvas: &Element) -> u32 {
    let count = js_sys::Function::new_with_args(
        "c",
        "if (!c.width || !c.height) return 0; \
         const d = c.getContext('2d').getImageData(0, 0, c.width, c.height).data; let n = 0; \
         for (let i = 0; i < d.length; i += 4) { if (d[i] + d[i + 1] + d[i + 2] < 720) n++; } return n;",
    );
    count
        .call1(&wasm_bindgen::JsValue::NULL, canvas)
        .unwrap()
        .as_f64()
        .unwrap_or(0.0) as u32
}

/// Pixels tinted blue (push left: blue well above red) or orange (push
/// right: red well above blue), however transparent the marks are drawn.
fn tinted(canvas: &Element, blue: bool) -> u32 {
    let count = js_sys::Function::new_with_args(
        "c, blue",
        "if (!c.width || !c.height) return 0; \
         const d = c.getContext('2d').getImageData(0, 0, c.width, c.height).data; let n = 0; \
         for (let i = 0; i < d.length; i += 4) { \
           const [r, b] = [d[i], d[i + 2]]; if (blue ? b > r + 50 : r > b + 60) n++; } return n;",
    );
    count
        .call2(&wasm_bindgen::JsValue::NULL, canvas, &blue.into())
        .unwrap()
        .as_f64()
        .unwrap_or(0.0) as u32
}

/// Opaque pixels of exactly this colour.
fn coloured(canvas: &Element, c: plotters::style::RGBColor) -> u32 {
    let count = js_sys::Function::new_with_args(
        "c, r, g, b",
        "if (!c.width || !c.height) return 0; \
         const d = c.getContext('2d').getImageData(0, 0, c.width, c.height).data; let n = 0; \
         for (let i = 0; i < d.length; i += 4) { if (d[i] === r && d[i + 1] === g && d[i + 2] === b && d[i + 3] === 255) n++; } return n;",
    );
    let args = js_sys::Array::of4(canvas, &c.0.into(), &c.1.into(), &c.2.into());
    count
        .apply(&wasm_bindgen::JsValue::NULL, &args)
        .unwrap()
        .as_f64()
        .unwrap_or(0.0) as u32
}

/// Waits (frame by frame, at most `max_s` seconds) until `ok` holds.
async fn until(max_s: f64, what: &str, ok: impl Fn() -> bool) {
    let t0 = js_sys::Date::now();
    while !ok() {
        frames(3).await;
        assert!(
            js_sys::Date::now() - t0 < max_s * 1000.0,
            "not within {max_s} s: {what}"
        );
    }
}

#[wasm_bindgen_test]
async fn the_tab_mounts_with_labelled_controls_and_described_canvases() {
    let root = mount_deep().await;
    let section = find(&root, "section.deep");
    assert_eq!(data(&section, "task"), "cartpole");
    assert_eq!(data(&section, "method"), "dqn");
    assert_eq!(data(&section, "status"), "idle");
    for id in [
        "deep-task",
        "deep-method",
        "deep-seed",
        "deep-limit",
        "deep-speed",
        "deep-progress",
        "deep-hidden-units",
        "deep-learning-rate",
        "deep-batch-size",
        "deep-replay-capacity",
        "deep-target-sync",
        "deep-load-network",
    ] {
        let label = find(&root, &format!("label[for=\"{id}\"]"));
        assert!(!label.text_content().unwrap().trim().is_empty(), "{id} has a label");
        find(&root, &format!("#{id}"));
    }
    let canvases = root.query_selector_all("section.deep canvas").unwrap();
    assert!(canvases.length() >= 8, "{} canvases", canvases.length());
    for i in 0..canvases.length() {
        let c: Element = canvases.item(i).unwrap().dyn_into().unwrap();
        assert_eq!(c.get_attribute("role").as_deref(), Some("img"));
        assert!(!c.get_attribute("aria-label").unwrap_or_default().is_empty());
    }
    let status = find(&root, "output.run-status").text_content().unwrap();
    assert_eq!(status, "Not trained yet: press Train.");
    assert!(button(&root, "Stop").has_attribute("disabled"));
    // The cart at rest is drawn with the hint; the empty pictures say how to fill them.
    assert!(ink(&find(&root, "canvas.deep-anim")) > 1000);
    for class in ["deep-replay-canvas", "deep-td-canvas", "deep-phase"] {
        let c = find(&root, &format!("canvas.{class}"));
        assert!(ink(&c) > 150, "{class}: {} inked pixels before training", ink(&c));
    }
    root.remove();
}

#[wasm_bindgen_test]
async fn a_short_cartpole_run_completes_and_draws_its_charts_and_replay_memory() {
    let root = mount_deep().await;
    type_into(&root, "deep-limit", "20").await;
    type_into(&root, "deep-learning-starts", "100").await;
    type_into(&root, "deep-hidden-units", "32").await;
    // Syncs within the run, to be marked on the charts.
    type_into(&root, "deep-target-sync", "50").await;
    button(&root, "Train").click();
    yew::scheduler::flush().await;
    assert_eq!(data(&find(&root, "section.deep"), "status"), "training");
    let status = until_trained(&root, 60.0).await;
    assert_eq!(status, "out-of-episodes");
    let section = find(&root, "section.deep");
    assert_eq!(data(&section, "episodes"), "20");
    let steps: usize = data(&section, "steps").parse().unwrap();
    assert_eq!(data(&section, "replay"), steps.to_string(), "every step is stored");
    // Not balanced: the network kept is the one of its best check, and the
    // status says which episode it is from.
    let text = find(&root, "output.run-status").text_content().unwrap();
    assert!(
        text.starts_with("Not balanced within 20 episodes. The network kept is the best one checked, from episode "),
        "{text}"
    );
    // The replay memory's count and capacity.
    let count = find(&root, ".deep-replay-count");
    assert_eq!(data(&count, "len"), steps.to_string());
    assert_eq!(data(&count, "capacity"), "50000");
    assert!(count.text_content().unwrap().contains("The last minibatch replayed 64"));
    // Every chart and picture has ink: the curves, the scatter with both
    // actions' colours, the TD errors, the Q picture and the network.
    for class in ["deep-returns", "deep-loss", "deep-value", "deep-epsilon"] {
        let c = find(&root, &format!("canvas.{class}"));
        assert!(ink(&c) > 2000, "{class}: {} inked pixels", ink(&c));
        assert!(data(&c, "points").parse::<usize>().unwrap() > 0, "{class}");
        // The target-network syncs are marked, in their own opaque colour.
        let marks: usize = data(&c, "sync-marks").parse().unwrap();
        assert!(marks > 0, "{class}: no sync marks");
        let sync = coloured(&c, rl_lab::ui::draw::deep::SYNC);
        assert!(
            sync > 20 * marks as u32,
            "{class}: {sync} sync pixels for {marks} marks"
        );
    }
    let scatter = find(&root, "canvas.deep-replay-canvas");
    assert_eq!(data(&scatter, "drawn"), "true");
    assert!(tinted(&scatter, true) > 200, "blue: {}", tinted(&scatter, true));
    assert!(tinted(&scatter, false) > 200, "orange: {}", tinted(&scatter, false));
    let label = scatter.get_attribute("aria-label").unwrap();
    assert!(label.contains(&format!("of {steps} transitions")), "{label}");
    let td = find(&root, "canvas.deep-td-canvas");
    assert!(ink(&td) > 2000);
    assert!(td.get_attribute("aria-label").unwrap().contains("64 TD errors"));
    let phase = find(&root, "canvas.deep-phase");
    // (No stylesheet here: canvases have the default 300 × 150 size.)
    let area = (phase.client_width() * phase.client_height()) as u32;
    assert!(ink(&phase) > area / 10, "phase ink {} of {area}", ink(&phase));
    assert!(phase.get_attribute("aria-label").unwrap().contains("push right in"));
    let network = find(&root, "canvas.deep-network-canvas");
    assert_eq!(data(&network, "layers"), "2");
    assert!(ink(&network) > 2000);
    // Watch: the greedy agent moves.
    button(&root, "Watch the greedy agent").click();
    yew::scheduler::flush().await;
    frames(20).await;
    let anim = find(&root, "canvas.deep-anim");
    let step: usize = data(&anim, "step").parse().unwrap();
    assert!(step > 0 || data(&find(&root, "section.deep"), "watching") == "true");
    button(&root, "Stop watching").click();
    yew::scheduler::flush().await;
    root.remove();
}

#[wasm_bindgen_test]
async fn stop_stops_and_train_continues() {
    let root = mount_deep().await;
    choose(&root, "deep-task", "catch").await;
    type_into(&root, "deep-limit", "100000").await;
    choose(&root, "deep-speed", "500").await;
    button(&root, "Train").click();
    yew::scheduler::flush().await;
    frames(20).await;
    button(&root, "Stop").click();
    yew::scheduler::flush().await;
    let section = find(&root, "section.deep");
    assert_eq!(data(&section, "status"), "stopped");
    let steps = data(&section, "steps");
    assert!(steps.parse::<usize>().unwrap() > 0);
    frames(10).await;
    assert_eq!(
        data(&find(&root, "section.deep"), "steps"),
        steps,
        "nothing moves while stopped"
    );
    button(&root, "Train").click();
    yew::scheduler::flush().await;
    let before: usize = steps.parse().unwrap();
    // The page shows the progress with each snapshot of the pictures (twice a second).
    until(10.0, "training continues", || {
        data(&find(&root, "section.deep"), "steps").parse::<usize>().unwrap() > before
    })
    .await;
    button(&root, "Stop").click();
    yew::scheduler::flush().await;
    // The Catch screen and its policy table.
    let screen = find(&root, "canvas.deep-catch");
    assert!(ink(&screen) > 5000);
    let table = find(&root, ".deep-policy-table");
    assert_eq!(table.query_selector_all("td[data-action]").unwrap().length(), 25);
    root.remove();
}

#[wasm_bindgen_test]
async fn the_gridworld_shows_the_networks_q_beside_value_iteration() {
    let root = mount_deep().await;
    choose(&root, "deep-task", "gridworld").await;
    // REINFORCE is not offered there.
    let reinforce = find(&root, "#deep-method option[value=reinforce-nn]");
    assert!(reinforce.has_attribute("disabled"));
    type_into(&root, "deep-limit", "30").await;
    button(&root, "Train").click();
    yew::scheduler::flush().await;
    assert_eq!(until_trained(&root, 60.0).await, "out-of-episodes");
    let grids = root.query_selector_all("section.deep [role=grid]").unwrap();
    assert_eq!(grids.length(), 2, "the network's Q and value iteration's");
    let truth = find(&root, ".deep-truth");
    let d: usize = data(&truth, "disagreements").parse().unwrap();
    let open = root
        .query_selector_all(".deep-truth [role=gridcell][data-policy]:not([data-policy=''])")
        .unwrap()
        .length() as usize;
    assert!(d <= open);
    assert!(ink(&find(&root, "canvas.deep-replay-canvas")) > 2000);
    // The Q table can be downloaded.
    assert!(!button(&root, "Download the Q table (JSON)").has_attribute("disabled"));
    // The greedy agent walks on the network's grid.
    button(&root, "Watch the greedy agent").click();
    yew::scheduler::flush().await;
    until(10.0, "the agent is drawn on the grid", || {
        !data(&find(&root, ".deep-watch .learn-grid"), "agent").is_empty()
    })
    .await;
    button(&root, "Stop watching").click();
    yew::scheduler::flush().await;
    root.remove();
}

#[wasm_bindgen_test]
async fn the_tab_speaks_slovenian_and_german() {
    let root = mount_deep().await;
    choose(&root, "language", "sl").await;
    button(&root, "Uči");
    assert_eq!(
        find(&root, "output.run-status").text_content().unwrap(),
        "Še ni naučeno: pritisni Uči."
    );
    choose(&root, "language", "de").await;
    button(&root, "Trainieren");
    assert!(find(&root, "label[for=\"deep-replay-capacity\"]")
        .text_content()
        .unwrap()
        .contains("Speichergröße"));
    choose(&root, "language", "en").await;
    root.remove();
}

/// Σ_k a_k b_k as the scalar `nn::dot` sums it: four interleaved partial
/// sums, added (0 + 1) + (2 + 3), then the rest one by one.
fn scalar_dot(a: &[f64], b: &[f64]) -> f64 {
    let n = a.len().min(b.len());
    let mut acc = [0.0f64; 4];
    for k in 0..n / 4 {
        for lane in 0..4 {
            acc[lane] += a[4 * k + lane] * b[4 * k + lane];
        }
    }
    let mut sum = (acc[0] + acc[1]) + (acc[2] + acc[3]);
    for k in 4 * (n / 4)..n {
        sum += a[k] * b[k];
    }
    sum
}

/// The network's simd128 `dot` and `axpy` give the bits of the scalar code
/// (the same four partial sums in the same order; elementwise updates), for
/// every length from 0 to 13, so the page trains the native run.
#[wasm_bindgen_test]
fn simd_dot_and_axpy_give_the_scalar_bits() {
    let mut rng = rl_lab::rng::LabRng::new(7);
    for n in 0..14 {
        let a: Vec<f64> = (0..n).map(|_| rl_lab::rng::uniform(&mut rng, -1.0, 1.0)).collect();
        let b: Vec<f64> = (0..n).map(|_| rl_lab::rng::uniform(&mut rng, -1.5, 1.5)).collect();
        assert_eq!(
            rl_lab::nn::dot(&a, &b).to_bits(),
            scalar_dot(&a, &b).to_bits(),
            "dot, n = {n}"
        );
        let mut y = b.clone();
        rl_lab::nn::axpy(&mut y, 0.37, &a);
        for k in 0..n {
            assert_eq!(y[k].to_bits(), (b[k] + 0.37 * a[k]).to_bits(), "axpy, n = {n}, k = {k}");
        }
    }
}

/// A dense layer's simd128 forward pass (two rows at a time) gives the bits
/// of the scalar z_j = b_j + Σ W_ji x_i in [`rl_lab::nn::dot`]'s order, for
/// odd and even row counts and every input count from 1 to 13.
#[wasm_bindgen_test]
fn simd_forward_gives_the_scalar_bits() {
    let mut rng = rl_lab::rng::LabRng::new(11);
    for inputs in 1..14 {
        for outputs in 1..6 {
            let layer = rl_lab::nn::Dense::new(
                inputs,
                outputs,
                rl_lab::nn::Activation::Identity,
                rl_lab::nn::Init::Xavier,
                &mut rng,
            );
            let biases: Vec<f64> = (0..outputs)
                .map(|_| rl_lab::rng::uniform(&mut rng, -0.5, 0.5))
                .collect();
            let layer = rl_lab::nn::Dense { biases, ..layer };
            let x: Vec<f64> = (0..inputs).map(|_| rl_lab::rng::uniform(&mut rng, -2.0, 2.0)).collect();
            let mut z = vec![0.0; outputs];
            layer.forward_into(&x, &mut z);
            for (j, got) in z.iter().enumerate() {
                let row = &layer.weights[j * inputs..(j + 1) * inputs];
                let want = layer.biases[j] + scalar_dot(row, &x);
                assert_eq!(
                    got.to_bits(),
                    want.to_bits(),
                    "{inputs} inputs, {outputs} outputs, row {j}"
                );
            }
        }
    }
}

/// Adam's simd128 step (two parameters at a time) gives the bits of the
/// scalar formulas of `nn::optimizer`'s docs, over three steps, on layers
/// with odd and even parameter counts.
#[wasm_bindgen_test]
fn simd_adam_gives_the_scalar_bits() {
    use rl_lab::nn::{Activation, Gradients, Network, Optimizer, OptimizerConfig};
    let mut rng = rl_lab::rng::LabRng::new(5);
    let mut net = Network::new(&[3, 5, 2], Activation::Relu, Activation::Identity, &mut rng).unwrap();
    let (alpha, b1, b2, eps) = (0.01, 0.9, 0.999, 1e-8);
    let mut opt = Optimizer::new(OptimizerConfig::adam(alpha), &net).unwrap();
    let flat = |n: &Network| -> Vec<f64> {
        n.layers
            .iter()
            .flat_map(|l| l.weights.iter().chain(&l.biases).copied())
            .collect()
    };
    let mut want = flat(&net);
    let (mut m, mut v) = (vec![0.0f64; want.len()], vec![0.0f64; want.len()]);
    let (mut p1, mut p2) = (1.0f64, 1.0f64);
    for _ in 0..3 {
        let mut g = Gradients::zeros(&net);
        for w in g.weights.iter_mut().chain(g.biases.iter_mut()).flatten() {
            *w = rl_lab::rng::uniform(&mut rng, -1.0, 1.0);
        }
        let gflat: Vec<f64> = g
            .weights
            .iter()
            .zip(&g.biases)
            .flat_map(|(w, b)| w.iter().chain(b).copied())
            .collect();
        opt.step(&mut net, &g);
        p1 *= b1;
        p2 *= b2;
        let (c1, c2) = (1.0 - p1, 1.0 - p2);
        for (((w, d), m), v) in want.iter_mut().zip(&gflat).zip(m.iter_mut()).zip(v.iter_mut()) {
            *m = b1 * *m + (1.0 - b1) * d;
            *v = b2 * *v + (1.0 - b2) * (d * d);
            *w -= alpha * (*m / c1) / ((*v / c2).sqrt() + eps);
        }
        for (k, (got, want)) in flat(&net).iter().zip(&want).enumerate() {
            assert_eq!(got.to_bits(), want.to_bits(), "parameter {k}");
        }
    }
}
