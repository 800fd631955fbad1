//! Every `draw_*` function draws into canvases of any size without an error:
//! 0 × 0 (hidden, or not laid out yet), 1 × 1, 50 × 30, a hidden one, and a
//! normal one — with the data of a running view (wasm-bindgen-test in
//! headless Chromium).
//!
//! Run: `wasm-pack test --headless --chrome --mode no-install --chromedriver /usr/bin/chromedriver -- --test web_draw`
#![cfg(target_arch = "wasm32")]

use rl_lab::cartpole::{Action, State};
use rl_lab::gridworld::presets;
use rl_lab::i18n::Lang;
use rl_lab::mdp::Model;
use rl_lab::solve::{self, value_iteration, Stopping, SweepMode};
use rl_lab::ui::draw::{cartpole, chart, deep, demos, grid, learning, policy_search, DrawError, Labels};

const LABELS: Labels = Labels {
    title: "A chart's title",
    x: "episode",
};
use wasm_bindgen::JsCast;
use wasm_bindgen_test::*;
use web_sys::HtmlCanvasElement;

wasm_bindgen_test_configure!(run_in_browser);

/// Canvases of these CSS sizes (and one hidden with `display: none`).
const SIZES: [(u32, u32); 5] = [(0, 0), (1, 1), (50, 30), (320, 240), (900, 600)];

fn canvases() -> Vec<HtmlCanvasElement> {
    let document = web_sys::window().unwrap().document().unwrap();
    let mut out = Vec::new();
    for (w, h) in SIZES {
        let c: HtmlCanvasElement = document.create_element("canvas").unwrap().dyn_into().unwrap();
        c.set_attribute("style", &format!("display: block; width: {w}px; height: {h}px"))
            .unwrap();
        document.body().unwrap().append_child(&c).unwrap();
        out.push(c);
    }
    let hidden: HtmlCanvasElement = document.create_element("canvas").unwrap().dyn_into().unwrap();
    hidden.set_attribute("style", "display: none").unwrap();
    document.body().unwrap().append_child(&hidden).unwrap();
    out.push(hidden);
    out
}

fn each(what: &str, draw: impl Fn(&HtmlCanvasElement) -> Result<(), DrawError>) {
    for c in canvases() {
        let size = c.get_attribute("style").unwrap_or_default();
        if let Err(e) = draw(&c) {
            panic!("{what} at {size}: {e}");
        }
        c.remove();
    }
}

#[wasm_bindgen_test]
fn the_grid_and_the_agent_layer_draw_at_any_size() {
    for id in ["aima-4x3", "cliff-walking", "cs188-maze"] {
        let g = presets::find(id).unwrap().layout();
        let model = g.model();
        let u = value_iteration::solve(&model, SweepMode::Synchronous, &Stopping::default()).utility;
        let greedy = solve::greedy(&model, &u);
        let q: Vec<Option<[f64; 4]>> = (0..model.num_states())
            .map(|s| model.is_open(s).then(|| model.q_all(s, &u)))
            .collect();
        for with_q in [false, true] {
            let pic = grid::GridPicture {
                grid: &g,
                utility: &u,
                ties: &greedy.ties,
                decimals: 3,
                current: Some(0),
                successors: &[1],
                selected: Some(1),
                hover: Some(0),
                changed: &[0],
                q: with_q.then_some(q.as_slice()),
                values: true,
                lang: Lang::De,
            };
            each("draw_grid", |c| grid::draw_grid(c, &pic));
        }
        let heat = vec![[3.0, 0.0, 1.0, 7.0]; g.cells().len()];
        for centred in [false, true] {
            let layer = learning::AgentLayer {
                grid: &g,
                agent: Some(1),
                previous: Some(0),
                heat: Some(&heat),
                heat_decimals: 0,
                colour: "#2456a6",
                centred,
            };
            each("draw_agent_layer", |c| learning::draw_agent_layer(c, &layer));
        }
    }
}

#[wasm_bindgen_test]
fn the_charts_draw_at_any_size() {
    let returns: Vec<f64> = (0..3000).map(|i| (i as f64 * 0.01).sin() - 0.5).collect();
    let rms: Vec<f64> = (0..3000).map(|i| 1.0 / (1.0 + i as f64)).collect();
    for values in [&returns[..], &[][..], &[f64::NAN, 1.0][..]] {
        let curves = [learning::Curve {
            label: "1: Q-learning",
            values,
            colour: learning::COLOURS[0],
        }];
        each("draw_returns", |c| learning::draw_returns(c, &curves, LABELS));
        let curves = [learning::Curve {
            label: "1: Q-learning",
            values: if values.is_empty() { values } else { &rms },
            colour: learning::COLOURS[1],
        }];
        each("draw_rms", |c| learning::draw_rms(c, &curves, LABELS));
        each("draw_convergence", |c| {
            chart::draw_convergence(c, values, Some(1e-6), LABELS)
        });
        each("draw_series", |c| chart::draw_series(c, values, LABELS, Lang::Sl));
    }
    each("draw_convergence without a threshold", |c| {
        chart::draw_convergence(c, &rms, None, LABELS)
    });
}

#[wasm_bindgen_test]
fn the_cart_pole_drawings_draw_at_any_size() {
    let state = State {
        x: 0.3,
        x_dot: -0.1,
        theta: 0.05,
        theta_dot: 0.2,
    };
    let frame = cartpole::CartFrame {
        state,
        x_threshold: 2.4,
        theta_threshold: 12f64.to_radians(),
        half_length: 0.5,
        force: 10.0,
        push: Some(Action::Right),
        steps: 42,
        time_s: 0.84,
        caption: "Sie schieben (← →)",
        banner: Some("Der Stab ist gefallen (θ = 12,3°) nach 42 Schritten"),
        step_word: "Schritt",
        lang: Lang::De,
    };
    each("draw_cart", |c| cartpole::draw_cart(c, &frame));
    let points: Vec<(f64, f64)> = (0..2000)
        .map(|i| (i as f64 * 1e-3, (i as f64 * 0.01).sin() * 0.1))
        .collect();
    let trace = cartpole::Trace {
        points: &points,
        titles: ["x (m)", "θ (°)"],
        time_axis: "t (s)",
        tau: 0.02,
        x_threshold: 2.4,
        theta_threshold: 0.21,
    };
    each("draw_trace", |c| cartpole::draw_trace(c, &trace));
    let lengths: Vec<usize> = (0..700).map(|i| (i % 500) + 1).collect();
    let curves = [cartpole::Curve {
        label: "A: BOXES".into(),
        lengths: &lengths,
        solved_at: Some(600),
        colour: 0,
    }];
    each("draw_curves", |c| {
        cartpole::draw_curves(c, &curves, 500, LABELS, "steps")
    });
    each("draw_curves with none", |c| {
        cartpole::draw_curves(c, &[], 500, LABELS, "steps")
    });
    let q = vec![[0.5, -0.25]; 162];
    each("draw_boxes", |c| {
        cartpole::draw_boxes(
            c,
            &cartpole::BoxesPicture {
                q: Some(&q),
                current: Some(80),
            },
        )
    });
    let recorded = vec![state; 300];
    let picture = cartpole::ImitationPicture {
        title: "A chart's title",
        recorded: &recorded,
        failure: &recorded[..20],
        theta_threshold: 0.21,
    };
    each("draw_imitation", |c| cartpole::draw_imitation(c, &picture));
}

#[wasm_bindgen_test]
fn the_policy_search_drawings_draw_at_any_size() {
    use rl_lab::ball_in_cup::lab::{PolicySearchLab, PolicySearchMsg};
    use rl_lab::ball_in_cup::{SearchMethod, Vec2};
    use rl_lab::lab::Lab;
    // A lab with a few updates of each learner, paused at t_c of the shown rollout.
    let mut lab = PolicySearchLab::new();
    lab.apply(PolicySearchMsg::StepUpdate, 0.0);
    lab.apply(PolicySearchMsg::StepUpdate, 0.0);
    lab.apply(PolicySearchMsg::SeekCrossing, 0.0);
    let a = &lab.animation;
    let f = lab.stage();
    let end = f.index + 1;
    for (banner, dragging) in [(Some(("Missed by 17.3 cm", Some(false))), false), (None, true)] {
        let picture = policy_search::StagePicture {
            params: a.shown.params,
            view_length: 0.4,
            start: Vec2::ZERO,
            frame: f,
            trail: &a.shown.trace.ball[..end],
            hand_path: &a.shown.trace.hand,
            time_text: "t = 1.48 s",
            caption: "the starting policy",
            speed_text: "real time (1×)",
            banner,
            miss_text: Some("17.3 cm"),
            scale_text: "10 cm",
            dragging,
        };
        each("draw_stage", |c| policy_search::draw_stage(c, &picture));
    }
    for m in [SearchMethod::Power, SearchMethod::FiniteDifference] {
        let rollouts = lab.update_rollouts(m);
        assert!(!rollouts.is_empty());
        let picture = policy_search::UpdatePicture {
            params: *lab.task.params(),
            start: Vec2::ZERO,
            rollouts: &rollouts,
            colour: 0,
            empty: "No update yet",
        };
        each("draw_update", |c| policy_search::draw_update(c, &picture));
    }
    let none = policy_search::UpdatePicture {
        params: *lab.task.params(),
        start: Vec2::ZERO,
        rollouts: &[],
        colour: 1,
        empty: "No update yet",
    };
    each("draw_update with none", |c| policy_search::draw_update(c, &none));
    let returns: Vec<Vec<f64>> = lab.runs.iter().map(|r| r.search.returns()).collect();
    let curves: Vec<policy_search::ReturnsCurve> = returns
        .iter()
        .enumerate()
        .map(|(i, j)| policy_search::ReturnsCurve {
            label: format!("learner {i}"),
            returns: j,
            first_catch: Some(j.len() / 2),
            catch_label: "first catch".into(),
            colour: i,
        })
        .collect();
    let words = policy_search::ReturnsText {
        title: "Return J per rollout",
        x: "rollout",
        y: "return J",
        best: "(best so far)",
        lang: rl_lab::i18n::Lang::Sl,
    };
    each("draw_returns", |c| policy_search::draw_returns(c, &curves, 200, &words));
    each("draw_returns with none", |c| {
        policy_search::draw_returns(c, &[], 200, &words)
    });
    let basis = lab.task.basis_curves(10);
    let start = lab.task.hand_trajectory(&lab.task.initial_theta(), 10).unwrap();
    let picture = policy_search::PrimitivePicture {
        basis_times: &basis.times,
        basis: &basis.curves,
        times: &a.shown.trace.times,
        hand: &a.shown.trace.hand,
        start_times: &start.times,
        start_hand: &start.positions,
        demo_times: &lab.demonstration.times,
        demo: &lab.demonstration.positions,
        crossing: Some(1.48),
        basis_title: "The 10 basis functions",
        path_title: "The hand's path",
        x_label: "t (s)",
        lang: rl_lab::i18n::Lang::De,
    };
    each("draw_primitive", |c| policy_search::draw_primitive(c, &picture));
    let empty = policy_search::PrimitivePicture {
        basis_times: &[],
        basis: &[],
        times: &[],
        hand: &[],
        start_times: &[],
        start_hand: &[],
        demo_times: &[],
        demo: &[],
        crossing: None,
        ..picture
    };
    each("draw_primitive with no data", |c| {
        policy_search::draw_primitive(c, &empty)
    });
}

#[wasm_bindgen_test]
fn the_demonstration_drawings_draw_at_any_size() {
    use rl_lab::demos::{generate, Generation};
    for id in ["irl-goal-pit", "aima-4x3", "cliff-walking"] {
        let g = presets::find(id).unwrap().layout();
        let start = g.start().unwrap_or((0, 0));
        let mut config = Generation::optimal(vec![start]);
        config.episodes_per_start = 4;
        config.epsilon = 0.3;
        let d = generate(&g, &config).unwrap();
        let counts = d.counts(&g);
        let path: Vec<(usize, usize)> = d.trajectories[0].cells().collect();
        let unseen: Vec<bool> = (0..g.cells().len())
            .map(|s| g.cells()[s].is_open() && counts.steps_in(s) == 0)
            .collect();
        for (opaque, terminals) in [(true, true), (false, true), (false, false)] {
            let layer = demos::DemoLayer {
                grid: &g,
                opaque,
                terminals,
                edges: &counts.edges,
                current: &path,
                walk: &path,
                walk_colour: demos::CLONE_COLOUR,
                agent: path.last().copied(),
                start: Some(start),
                unseen: &unseen,
            };
            each("draw_demo_layer", |c| demos::draw_demo_layer(c, &layer));
        }
        // Nothing at all to draw.
        let empty = demos::DemoLayer {
            grid: &g,
            opaque: false,
            terminals: false,
            edges: &[],
            current: &[],
            walk: &[],
            walk_colour: demos::PLANNED_COLOUR,
            agent: None,
            start: None,
            unseen: &[],
        };
        each("draw_demo_layer (empty)", |c| demos::draw_demo_layer(c, &empty));
    }
    let rising: Vec<f64> = (0..500)
        .map(|i| -9.0 + 9.0 * (1.0 - (-(i as f64) / 20.0).exp()))
        .collect();
    for values in [&rising[..], &[][..], &[0.5][..], &[f64::NAN, f64::INFINITY, 1.0][..]] {
        let curve = demos::ObjectiveCurve {
            values,
            title: "Mean log-likelihood of the demonstrated actions (1/N) Σ log π_θ(a | s)",
            x_label: "iteration",
        };
        each("draw_objective", |c| demos::draw_objective(c, &curve));
    }
}

#[wasm_bindgen_test]
fn the_deep_rl_drawings_draw_at_any_size() {
    use rl_lab::deep::lab::{DeepLab, DeepMsg};
    use rl_lab::deep::pictures::{Histogram, ReplayHeat, ReplayScatter};
    use rl_lab::deep::settings::{DeepField, TaskKind};
    use rl_lab::i18n::Lang;
    use rl_lab::lab::Lab;
    // A short cart-pole run gives every picture real data.
    let mut lab = DeepLab::new();
    lab.apply(DeepMsg::Set(DeepField::HiddenUnits, 16.0), 0.0);
    lab.apply(DeepMsg::Set(DeepField::LearningStarts, 50.0), 0.0);
    lab.apply(DeepMsg::SetLimit(5), 0.0);
    lab.apply(DeepMsg::Train, 0.0);
    let mut t = 0.0;
    while lab.training() {
        t += 16.0;
        lab.frame(t, &|| 0.0);
    }
    lab.frame(t + 16.0, &|| 0.0);
    let shot = lab.snapshot().clone();
    let empty: [f64; 0] = [];
    let with_gaps = [f64::NAN, 1.0, f64::NAN, 2.0];
    for values in [
        &shot.curves.returns[..],
        &shot.curves.loss[..],
        &empty[..],
        &with_gaps[..],
    ] {
        for (average, range) in [(true, None), (false, Some((0.0, 1.05)))] {
            let chart = deep::SeriesChart {
                title: "Return per episode",
                x_label: "episode",
                values,
                average,
                syncs: &[1, 3],
                sync_label: "Zielnetz-Abgleich",
                colour: deep::SERIES[0],
                range,
                lang: Lang::De,
            };
            each("draw_series_chart", |c| deep::draw_series_chart(c, &chart).map(|_| ()));
        }
    }
    let default_scatter = ReplayScatter::default();
    for scatter in [shot.scatter.as_deref().unwrap(), &default_scatter] {
        let p = deep::ScatterPicture {
            scatter,
            theta_limit: 0.21,
            theta_dot_limit: 3.0,
            title: "Stored states",
            x_label: "θ (°)",
            y_label: "dθ/dt",
            left_label: "left",
            right_label: "right",
            batch_label: "minibatch",
            lang: Lang::Sl,
        };
        each("draw_replay_scatter", |c| deep::draw_replay_scatter(c, &p));
    }
    let flat = Histogram::symmetric(&[], 5);
    for h in [shot.td_errors.as_deref().unwrap(), &flat] {
        let p = deep::HistogramPicture {
            histogram: h,
            title: "TD errors",
            x_label: "δ",
            lang: Lang::En,
        };
        each("draw_histogram", |c| deep::draw_histogram(c, &p));
    }
    let heat = ReplayHeat {
        rows: 3,
        cols: 4,
        counts: vec![5.0, 0.0, 1.0, 100.0, 2.0, 0.0, 3.0, 0.0, 1.0, 1.0, 1.0, 1.0],
        batch: vec![1.0; 12],
        len: 116,
        capacity: 200,
    };
    let walls = vec![
        false, false, false, false, false, true, false, false, false, false, false, false,
    ];
    for h in [&heat, &ReplayHeat::default()] {
        let p = deep::HeatPicture {
            heat: h,
            walls: &walls,
            title: "Stored states per cell",
        };
        each("draw_replay_heat", |c| deep::draw_replay_heat(c, &p));
    }
    let phase = shot.phase.as_deref().unwrap();
    let greedy = phase.greedy();
    let max = phase.max();
    for (values, probability, current) in [(&max, false, Some((0.01, 0.2))), (&max, true, None)] {
        let p = deep::PhaseDrawing {
            thetas: &phase.thetas,
            theta_dots: &phase.theta_dots,
            greedy: &greedy,
            values,
            probability,
            current,
            greedy_title: "Greedy action",
            value_title: "max Q",
            x_label: "θ (°)",
            y_label: "dθ/dt",
            lang: Lang::En,
        };
        each("draw_phase", |c| deep::draw_phase(c, &p));
    }
    let empty_phase = deep::PhaseDrawing {
        thetas: &[],
        theta_dots: &[],
        greedy: &[],
        values: &[],
        probability: false,
        current: None,
        greedy_title: "",
        value_title: "",
        x_label: "",
        y_label: "",
        lang: Lang::En,
    };
    each("draw_phase with nothing", |c| deep::draw_phase(c, &empty_phase));
    let labels = vec!["4 inputs".to_string(), "16 relu".into(), "2 Q values".into()];
    for layers in [&shot.layers[..], &[][..]] {
        let p = deep::NetworkDrawing {
            layers,
            column_labels: &labels,
        };
        each("draw_network", |c| deep::draw_network(c, &p));
    }
    let actions = vec!["left".to_string(), "stay".into(), "right".into()];
    let values = vec!["0.5".to_string(), "-0.2".into(), "0.1".into()];
    for outputs in [Some(&[0.5, -0.2, 0.1][..]), Some(&[f64::NAN, 0.0, 0.0][..]), None] {
        let p = deep::CatchDrawing {
            rows: 10,
            cols: 5,
            ball: (3, 4),
            paddle_col: 0,
            outputs,
            chosen: Some(0),
            action_labels: &actions,
            value_labels: &values,
            outputs_title: "Q(s, a)",
        };
        each("draw_catch", |c| deep::draw_catch(c, &p));
    }
    let _ = TaskKind::CartPole;
}

/// A canvas of `w` × `h` CSS pixels in the page.
fn sized_canvas(w: u32, h: u32) -> HtmlCanvasElement {
    let document = web_sys::window().unwrap().document().unwrap();
    let c: HtmlCanvasElement = document.create_element("canvas").unwrap().dyn_into().unwrap();
    c.set_attribute("style", &format!("display: block; width: {w}px; height: {h}px"))
        .unwrap();
    document.body().unwrap().append_child(&c).unwrap();
    c
}

/// Pixels of exactly this colour (opaque).
fn pixels_of(c: &HtmlCanvasElement, rgb: (u8, u8, u8)) -> usize {
    let count = js_sys::Function::new_with_args(
        "c, r, g, b",
        "if (!c.width || !c.height) return 0; \
         const d = c.getContext('2d').getImageData(0, 0, c.width, c.height).data; let n = 0; \
         for (let i = 0; i < d.length; i += 4) { if (d[i] === r && d[i + 1] === g && d[i + 2] === b && d[i + 3] === 255) n++; } return n;",
    );
    let args = js_sys::Array::of4(&c.into(), &rgb.0.into(), &rgb.1.into(), &rgb.2.into());
    count
        .apply(&wasm_bindgen::JsValue::NULL, &args)
        .unwrap()
        .as_f64()
        .unwrap_or(0.0) as usize
}

#[wasm_bindgen_test]
fn a_learning_curve_of_few_episodes_labels_each_episode_once_and_marks_the_syncs() {
    let values = [3.0, -1.0, 4.0, 1.0, 5.0];
    for width in [320, 600, 1200] {
        for n in 0..=5 {
            let syncs: Vec<usize> = (1..=n).filter(|e| e % 2 == 1).collect();
            let chart = deep::SeriesChart {
                title: "Return per episode (moving average of 5)",
                x_label: "episode",
                values: &values[..n],
                average: true,
                syncs: &syncs,
                sync_label: "target sync",
                colour: deep::SERIES[1],
                range: None,
                lang: Lang::En,
            };
            let c = sized_canvas(width, 260);
            let drawn = deep::draw_series_chart(&c, &chart).unwrap();
            // Whole episodes from 1 to max(n, 2), each once: "1 2", never "1 1 1 2 2".
            let last = n.max(2);
            assert!(drawn.x_ticks.len() >= 2, "{width} px, {n} points: {:?}", drawn.x_ticks);
            assert!(drawn.x_ticks.windows(2).all(|w| w[0] < w[1]), "{:?}", drawn.x_ticks);
            assert!(
                drawn.x_ticks.iter().all(|t| (1..=last).contains(t)),
                "{:?}",
                drawn.x_ticks
            );
            if width >= 600 {
                assert_eq!(drawn.x_ticks, (1..=last).collect::<Vec<_>>(), "{width} px, {n} points");
            }
            // The syncs are drawn, in their own opaque colour.
            assert_eq!(drawn.sync_marks, syncs.len());
            let sync = pixels_of(&c, (deep::SYNC.0, deep::SYNC.1, deep::SYNC.2));
            if syncs.is_empty() {
                assert_eq!(sync, 0, "{width} px, {n} points");
            } else {
                // Each mark is 2 px wide over a fifth of the plot's height (≥ 30 px of it).
                assert!(sync >= syncs.len() * 30, "{width} px, {n} points: {sync} sync pixels");
            }
            c.remove();
        }
    }
}

#[wasm_bindgen_test]
fn captions_fit_a_narrow_canvas() {
    use plotters::prelude::IntoFont;
    let long = "Povprečna največja vrednost Q v mini paketu (drseče povprečje 20 epizod)";
    for (w, title) in [(320, long), (320, "Loss"), (900, long)] {
        let c = sized_canvas(w, 200);
        let (area, dpr) = rl_lab::ui::draw::plot_area(&c).unwrap().unwrap();
        let (text, font) = rl_lab::ui::draw::fitted_caption(&area, title, 16.0, dpr);
        let (width, _) = area.estimate_text_size(&text, &font.into_font().into()).unwrap();
        assert!(
            width as f64 <= area.dim_in_pixel().0 as f64 * 0.94,
            "{w} px: {text} is {width} px"
        );
        if title == "Loss" {
            assert_eq!((text.as_str(), font.1), ("Loss", (16.0 * dpr).round() as u32));
        } else {
            assert!(text.starts_with("Povprečna"), "{text}");
        }
        if w == 320 && title == long {
            assert!(font.1 < (16.0 * dpr) as u32, "shrunk: {font:?}");
        }
        c.remove();
    }
}

#[wasm_bindgen_test]
fn an_empty_picture_says_how_to_fill_it() {
    for w in [320, 900] {
        let c = sized_canvas(w, 240);
        let lines = deep::draw_hint(&c, "Train to fill the replay memory: its stored states appear here.").unwrap();
        assert!(!lines.is_empty());
        assert_eq!(
            lines.join(" "),
            "Train to fill the replay memory: its stored states appear here."
        );
        if w == 320 {
            assert!(lines.len() >= 2, "wrapped at 320 px: {lines:?}");
        }
        // Ink on the canvas.
        assert!(pixels_of(&c, (255, 255, 255)) < (c.width() * c.height()) as usize);
        c.remove();
    }
    each("draw_hint", |c| deep::draw_hint(c, "Train").map(|_| ()));
}

/// #17 item 11: numbers are fitted to their cell with the canvas' text
/// metrics, so "−100.0000" does not run into the arrows or out of a frame.
#[wasm_bindgen_test]
fn a_number_is_fitted_to_its_width_by_its_text_metrics() {
    let document = web_sys::window().unwrap().document().unwrap();
    let c: HtmlCanvasElement = document.create_element("canvas").unwrap().dyn_into().unwrap();
    let ctx: web_sys::CanvasRenderingContext2d = c.get_context("2d").unwrap().unwrap().dyn_into().unwrap();
    for (sample, max) in [("−100.0000", 40.0), ("0.8116", 30.0), ("−1.0000", 200.0)] {
        let px = grid::fit_font_px(&ctx, "650", 24.0, sample, max).unwrap();
        ctx.set_font(&format!("650 {px}px system-ui, sans-serif"));
        let width = ctx.measure_text(sample).unwrap().width();
        assert!(
            width <= max + 0.5,
            "{sample} at {px} px is {width} px wide, more than {max}"
        );
        assert!((6.0..=24.0).contains(&px));
        if max >= 200.0 {
            assert_eq!(px, 24.0, "a number that fits keeps its size");
        }
    }
}
