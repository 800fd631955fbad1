//! The Deep RL view: train a DQN (or REINFORCE with a network) on the
//! cart-pole, the Plan view's gridworld or Catch, and watch what the network
//! and its replay memory do — the greedy agent playing, the learning
//! curves with the target-network syncs, the replay memory and the last
//! minibatch, the learned Q as a picture (beside value iteration's on the
//! gridworld), and the layers' weights; download and load the network and
//! the gridworld's Q table as JSON files.
//!
//! The state is the core's [`DeepLab`] (mounted in the root `App`, so a run
//! keeps training while another tab is shown); its frame loop trains within
//! a time budget and retakes the pictures at most five times a second. This
//! component draws the canvases after each change (the pictures when the
//! lab's `picture_version` moves, the watched agent on every frame).
//!
//! The markup is the test contract: the section carries `data-task`,
//! `data-method`, `data-status` (`idle`, `training`, `stopped`, `solved`,
//! `out-of-episodes`), `data-episodes`, `data-steps`, `data-solved-episodes`,
//! `data-solved-steps`, `data-solved-ms`, `data-compute-ms`, `data-seed`,
//! `data-replay` (transitions stored) and `data-watching`; every canvas is
//! `role="img"` with an aria-label that says what it shows, with numbers.

pub mod settings;

use crate::cartpole::{Action, Params, State};
use crate::deep::catch;
use crate::deep::lab::{DeepLab, DeepMsg, WatchEnd, PHASE_THETA_DOT_LIMIT, SPEEDS};
use crate::deep::settings::{DeepMethod, TaskKind};
use crate::deep::Task;
use crate::gridworld::Gridworld;
use crate::i18n::{fmt_num, tr, Lang, Text};
use crate::series::window_for;
use crate::ui::draw::cartpole::{draw_cart, CartFrame};
use crate::ui::draw::deep::{
    draw_catch, draw_hint, draw_histogram, draw_network, draw_phase, draw_replay_heat, draw_replay_scatter,
    draw_series_chart, CatchDrawing, HeatPicture, HistogramPicture, NetworkDrawing, PhaseDrawing, ScatterPicture,
    SeriesChart, SERIES,
};
use crate::ui::draw::{canvas, report, resized};
use crate::ui::files;
use crate::ui::hooks::{now_ms, use_file_reading, use_lang, use_size, LabHandle};
use crate::ui::learn::board::Board;
use crate::ui::widgets::{GridView, NoticeView};
use settings::SettingsPanel;
use std::rc::Rc;
use web_sys::HtmlSelectElement;
use yew::prelude::*;

const DEG: f64 = std::f64::consts::PI / 180.0;
/// The agent's colour on the gridworld (as learner 1 in the Learn view).
const AGENT: &str = "#2456a6";

/// The canvases the view draws.
#[derive(Clone, PartialEq)]
struct Canvases {
    watch: NodeRef,
    phase: NodeRef,
    returns: NodeRef,
    loss: NodeRef,
    value: NodeRef,
    epsilon: NodeRef,
    replay: NodeRef,
    td: NodeRef,
    network: NodeRef,
}

/// What was drawn last.
#[derive(Default)]
struct Drawn {
    watch: Option<(u64, u64, Lang)>,
    /// The watched state ringed on the Q picture, and when it was drawn.
    phase_watch: u64,
    phase_ms: f64,
    pictures: Option<(u64, Lang)>,
}

/// The watched cart-pole's state and step, or the cart at rest.
fn cart_state(lab: &DeepLab) -> (State, usize, Option<WatchEnd>, Option<usize>) {
    match lab.watch.as_ref() {
        Some(w) => match &w.task {
            Task::CartPole(c) => (c.state(), w.steps, w.end, w.action),
            _ => (State::ZERO, 0, None, None),
        },
        None => (State::ZERO, 0, None, None),
    }
}

fn action_labels(lang: Lang, task: TaskKind) -> Vec<String> {
    match task {
        TaskKind::CartPole => vec![tr(lang, "deep-action-left"), tr(lang, "deep-action-right")],
        TaskKind::Catch => vec![
            tr(lang, "deep-catch-left"),
            tr(lang, "deep-catch-stay"),
            tr(lang, "deep-catch-right"),
        ],
        TaskKind::Gridworld => ["deep-grid-up", "deep-grid-right", "deep-grid-down", "deep-grid-left"]
            .iter()
            .map(|id| tr(lang, id))
            .collect(),
    }
}

/// Draws what changed since the last drawing; true when the pictures were redrawn.
fn draw(lab: &DeepLab, c: &Canvases, d: &mut Drawn, lang: Lang) -> bool {
    let task = lab.run.as_ref().map_or(lab.settings.task, |r| r.settings.task);
    let method = lab.run.as_ref().map_or(lab.settings.method, |r| r.settings.method);
    if let Some(el) = canvas(&c.watch) {
        if d.watch != Some((lab.watch_version, lab.picture_version, lang)) || resized(&el) {
            match task {
                TaskKind::CartPole => {
                    let p = Params::default();
                    let (state, steps, end, action) = cart_state(lab);
                    let caption = match &lab.watch {
                        Some(w) => Text::new("deep-cart-caption").arg("episode", w.episodes).render(lang),
                        None => tr(lang, "deep-cart-caption-idle"),
                    };
                    let banner = match end {
                        Some(WatchEnd::Terminated) => {
                            Some(Text::new("deep-cart-banner-fell").arg("steps", steps).render(lang))
                        }
                        Some(WatchEnd::Truncated) => {
                            Some(Text::new("deep-cart-banner-balanced").arg("steps", steps).render(lang))
                        }
                        None if lab.watch.is_none() => Some(tr(
                            lang,
                            if lab.run.is_some() {
                                "deep-watch-hint"
                            } else {
                                "deep-watch-hint-idle"
                            },
                        )),
                        None => None,
                    };
                    // A phone-wide canvas has room for the cart, not for the words.
                    let narrow = el.get_bounding_client_rect().width() < 480.0;
                    let caption = if narrow { String::new() } else { caption };
                    let banner = banner.filter(|_| !narrow || end.is_some());
                    let frame = CartFrame {
                        state,
                        x_threshold: p.x_threshold,
                        theta_threshold: p.theta_threshold,
                        half_length: p.half_length,
                        force: p.force_magnitude,
                        push: action.map(Action::from_index),
                        steps,
                        time_s: steps as f64 * p.tau,
                        caption: &caption,
                        banner: banner.as_deref(),
                        step_word: &tr(lang, "cp-step-word"),
                        lang,
                    };
                    report("cart-pole", draw_cart(&el, &frame));
                }
                TaskKind::Catch => {
                    if let Some(f) = lab.catch_frame() {
                        let labels = action_labels(lang, TaskKind::Catch);
                        let values: Vec<String> = f.outputs.iter().flatten().map(|v| fmt_num(lang, *v, 3)).collect();
                        let title = tr(
                            lang,
                            if method == DeepMethod::Dqn {
                                "deep-catch-q-title"
                            } else {
                                "deep-catch-pi-title"
                            },
                        );
                        let drawing = CatchDrawing {
                            rows: catch::ROWS,
                            cols: catch::COLUMNS,
                            ball: (f.ball_row, f.ball_col),
                            paddle_col: f.paddle_col,
                            outputs: f.outputs.as_deref(),
                            chosen: f.chosen,
                            action_labels: &labels,
                            value_labels: &values,
                            outputs_title: &title,
                        };
                        report("Catch screen", draw_catch(&el, &drawing));
                    }
                }
                TaskKind::Gridworld => {}
            }
            d.watch = Some((lab.watch_version, lab.picture_version, lang));
        }
    }
    let stale = d.pictures != Some((lab.picture_version, lang));
    let shot = lab.snapshot();
    let curves = &shot.curves;
    let episode = tr(lang, "deep-chart-episode");
    let sync_label = tr(lang, "deep-chart-sync-legend");
    let value_title = if method == DeepMethod::Dqn {
        "deep-chart-value"
    } else {
        "deep-chart-value-baseline"
    };
    let return_title = Text::new("deep-chart-return")
        .arg("window", window_for(curves.returns.len()))
        .render(lang);
    let charts = [
        (&c.returns, return_title, &curves.returns, true, None, SERIES[0]),
        (
            &c.loss,
            tr(lang, "deep-chart-loss"),
            &curves.loss,
            true,
            None,
            SERIES[1],
        ),
        (&c.value, tr(lang, value_title), &curves.value, false, None, SERIES[2]),
        (
            &c.epsilon,
            tr(lang, "deep-chart-epsilon"),
            &curves.epsilon,
            false,
            Some((0.0, 1.05)),
            SERIES[3],
        ),
    ];
    for (node, title, values, average, range, colour) in charts {
        if let Some(el) = canvas(node) {
            if stale || resized(&el) {
                let chart = SeriesChart {
                    title: &title,
                    x_label: &episode,
                    values,
                    average,
                    syncs: &curves.syncs,
                    sync_label: &sync_label,
                    colour,
                    range,
                    lang,
                };
                let drawn = draw_series_chart(&el, &chart).map(|d| {
                    let _ = el.set_attribute("data-sync-marks", &d.sync_marks.to_string());
                });
                report("learning curve", drawn);
            }
        }
    }
    // The ring of the watched state follows it, ten times a second.
    let ring_moved = lab.watch.is_some() && d.phase_watch != lab.watch_version && now_ms() - d.phase_ms >= 100.0;
    if let Some(el) = canvas(&c.phase) {
        if stale || resized(&el) || ring_moved {
            d.phase_watch = lab.watch_version;
            d.phase_ms = now_ms();
            if let Some(phase) = &shot.phase {
                let greedy = phase.greedy();
                let probability = method == DeepMethod::Reinforce;
                let values: Vec<f64> = if probability {
                    phase.values.iter().map(|v| v.get(1).copied().unwrap_or(0.0)).collect()
                } else {
                    phase.max()
                };
                let current = match lab.watch.as_ref().map(|w| &w.task) {
                    Some(Task::CartPole(cp)) => Some((cp.state().theta, cp.state().theta_dot)),
                    _ => None,
                };
                let (greedy_title, value_title) = (
                    tr(lang, "deep-phase-greedy-title"),
                    tr(
                        lang,
                        if probability {
                            "deep-phase-pi-title"
                        } else {
                            "deep-phase-max-title"
                        },
                    ),
                );
                let (x_label, y_label) = (tr(lang, "deep-axis-theta"), tr(lang, "deep-axis-theta-dot"));
                let drawing = PhaseDrawing {
                    thetas: &phase.thetas,
                    theta_dots: &phase.theta_dots,
                    greedy: &greedy,
                    values: &values,
                    probability,
                    current,
                    greedy_title: &greedy_title,
                    value_title: &value_title,
                    x_label: &x_label,
                    y_label: &y_label,
                    lang,
                };
                report("Q picture", draw_phase(&el, &drawing));
            } else {
                let hint = if method == DeepMethod::Dqn {
                    "deep-empty-q"
                } else {
                    "deep-empty-pi"
                };
                report("Q picture", draw_hint(&el, &tr(lang, hint)).map(|_| ()));
            }
        }
    }
    if let Some(el) = canvas(&c.replay) {
        if stale || resized(&el) {
            if let Some(s) = &shot.scatter {
                let p = Params::default();
                let labels = [
                    tr(lang, "deep-replay-scatter-title"),
                    tr(lang, "deep-axis-theta"),
                    tr(lang, "deep-axis-theta-dot"),
                    tr(lang, "deep-scatter-left"),
                    tr(lang, "deep-scatter-right"),
                    tr(lang, "deep-scatter-batch"),
                ];
                let picture = ScatterPicture {
                    scatter: s,
                    theta_limit: p.theta_threshold,
                    theta_dot_limit: PHASE_THETA_DOT_LIMIT * 1.5,
                    title: &labels[0],
                    x_label: &labels[1],
                    y_label: &labels[2],
                    left_label: &labels[3],
                    right_label: &labels[4],
                    batch_label: &labels[5],
                    lang,
                };
                report("replay memory", draw_replay_scatter(&el, &picture));
            } else if let Some(h) = &shot.heat {
                let walls: Vec<bool> = match (task, lab.grid()) {
                    (TaskKind::Gridworld, Some(g)) => g.cells().iter().map(|c| c.is_wall()).collect(),
                    _ => Vec::new(),
                };
                let title = tr(
                    lang,
                    if task == TaskKind::Catch {
                        "deep-replay-heat-title-catch"
                    } else {
                        "deep-replay-heat-title-grid"
                    },
                );
                let picture = HeatPicture {
                    heat: h,
                    walls: &walls,
                    title: &title,
                };
                report("replay memory", draw_replay_heat(&el, &picture));
            } else {
                let drawn = draw_hint(&el, &tr(lang, "deep-empty-replay")).map(|_| ());
                report("replay memory", drawn);
            }
        }
    }
    if let Some(el) = canvas(&c.td) {
        if stale || resized(&el) {
            if let Some(h) = &shot.td_errors {
                let (title, x_label) = (tr(lang, "deep-td-title"), tr(lang, "deep-td-axis"));
                let picture = HistogramPicture {
                    histogram: h,
                    title: &title,
                    x_label: &x_label,
                    lang,
                };
                report("TD errors", draw_histogram(&el, &picture));
            } else {
                report("TD errors", draw_hint(&el, &tr(lang, "deep-empty-td")).map(|_| ()));
            }
        }
    }
    if let Some(el) = canvas(&c.network) {
        if stale || resized(&el) {
            let labels = column_labels(lang, &shot.layers, method);
            let drawing = NetworkDrawing {
                layers: &shot.layers,
                column_labels: &labels,
            };
            report("network", draw_network(&el, &drawing));
        }
    }
    d.pictures = Some((lab.picture_version, lang));
    stale
}

/// Under each column of units: the inputs, the hidden layers with their
/// activation, the outputs.
fn column_labels(lang: Lang, layers: &[crate::nn::LayerMagnitudes], method: DeepMethod) -> Vec<String> {
    let mut out = Vec::new();
    if let Some(first) = layers.first() {
        out.push(Text::new("deep-net-inputs").arg("count", first.inputs).render(lang));
    }
    for (k, l) in layers.iter().enumerate() {
        if k + 1 == layers.len() {
            let id = if method == DeepMethod::Dqn {
                "deep-net-q-outputs"
            } else {
                "deep-net-pi-outputs"
            };
            out.push(Text::new(id).arg("count", l.outputs).render(lang));
        } else {
            out.push(
                Text::new("deep-net-hidden")
                    .arg("count", l.outputs)
                    .arg("activation", l.activation.name())
                    .render(lang),
            );
        }
    }
    out
}

#[derive(Properties, PartialEq)]
pub struct DeepViewProps {
    pub lab: LabHandle<DeepLab>,
    /// The Plan view's layout (the gridworld task learns on it).
    pub layout: Rc<Gridworld>,
}

#[component]
pub fn DeepView(props: &DeepViewProps) -> Html {
    let lang = use_lang();
    let handle = &props.lab;
    let on_msg = handle.dispatch.clone();
    {
        let on_msg = on_msg.clone();
        use_effect_with(props.layout.clone(), move |layout| {
            on_msg.emit(DeepMsg::Layout(layout.clone()))
        });
    }
    let canvases = Canvases {
        watch: use_node_ref(),
        phase: use_node_ref(),
        returns: use_node_ref(),
        loss: use_node_ref(),
        value: use_node_ref(),
        epsilon: use_node_ref(),
        replay: use_node_ref(),
        td: use_node_ref(),
        network: use_node_ref(),
    };
    let section = use_node_ref();
    let size = use_size(section.clone());
    let drawn = use_mut_ref(Drawn::default);
    {
        let (shared, canvases, drawn) = (handle.shared(), canvases.clone(), drawn.clone());
        let task = handle.borrow().settings.task;
        let section = section.clone();
        use_effect_with((handle.version, size, lang, task), move |_| {
            if let Ok(lab) = shared.try_borrow() {
                let t0 = now_ms();
                let pictures = draw(&lab, &canvases, &mut drawn.borrow_mut(), lang);
                // How long the last redraw of the pictures took (for the budgets).
                if let (true, Some(el)) = (pictures, section.cast::<web_sys::Element>()) {
                    let _ = el.set_attribute("data-draw-ms", &format!("{:.1}", now_ms() - t0));
                }
            }
        });
    }
    let reading = use_file_reading();
    let on_file = |q_table: bool| {
        let (on_msg, reading) = (on_msg.clone(), reading.clone());
        Callback::from(move |e: Event| {
            let Some(file) = files::chosen_file(&e) else {
                return;
            };
            let on_msg = on_msg.clone();
            reading.read(file, move |name, result| {
                on_msg.emit(match result {
                    Ok(text) if q_table => DeepMsg::ImportQTable { name, text },
                    Ok(text) => DeepMsg::ImportNetwork { name, text },
                    Err(reason) => DeepMsg::FileError { name, reason },
                })
            });
        })
    };
    let download = |q_table: bool| {
        let (shared, on_msg) = (handle.shared(), on_msg.clone());
        Callback::from(move |_: MouseEvent| {
            let (name, json) = {
                let lab = shared.borrow();
                if q_table {
                    (lab.q_table_file_name(), lab.q_table_json())
                } else {
                    (lab.network_file_name(), lab.network_json())
                }
            };
            if let Some(json) = json {
                if let Err(e) = files::download_text(&name, "application/json", &json) {
                    on_msg.emit(DeepMsg::FileError {
                        name,
                        reason: format!("{e:?}"),
                    });
                }
            }
        })
    };

    let lab = handle.borrow();
    let s = &lab.settings;
    let run = lab.run.as_ref();
    let task = run.map_or(s.task, |r| r.settings.task);
    let method = run.map_or(s.method, |r| r.settings.method);
    let training = lab.training();
    let status_id = run.map_or("idle", |r| r.status.id());
    let (solved_episodes, solved_steps, solved_ms) = run
        .and_then(|r| r.solved)
        .map(|s| (s.episodes.to_string(), s.steps.to_string(), format!("{:.1}", s.wall_ms)))
        .unwrap_or_default();
    let replay_len = run.and_then(|r| r.agent.dqn()).map_or(0, |d| d.replay().len());
    let msg = |m: DeepMsg| {
        let d = on_msg.clone();
        Callback::from(move |_: MouseEvent| d.emit(m.clone()))
    };
    let notice = lab.notice.clone();
    let pending = lab.pending_layout().map(|p| {
        html! {
            <div class="notice" role="status">
                {Text::new("deep-new-layout").arg("layout", Text::verbatim(p.name())).render(lang)}{" "}
                <button type="button" onclick={msg(DeepMsg::UseNewLayout)}>{tr(lang, "deep-use-new-layout")}</button>
            </div>
        }
    });
    let on_speed = on_msg.reform(|e: Event| {
        let select: HtmlSelectElement = e.target_unchecked_into();
        DeepMsg::SetSpeed(select.value().parse().unwrap_or(f64::INFINITY))
    });
    let speed_text = |v: f64| {
        if v.is_finite() {
            Text::new("deep-speed-steps").arg("steps", v as u64).render(lang)
        } else {
            tr(lang, "deep-speed-max")
        }
    };
    let (done, limit) = run.map_or((0, s.limit), |r| (r.episodes(), r.settings.limit));
    let run_panel = html! {
        <section class="stepper deep-run" aria-labelledby="deep-run-title">
            <h2 id="deep-run-title">{tr(lang, "deep-run")}</h2>
            <div class="buttons">
                <button type="button" class="primary" onclick={msg(DeepMsg::Train)} disabled={training}>{tr(lang, "deep-train")}</button>
                <button type="button" onclick={msg(DeepMsg::Stop)} disabled={!training}>{tr(lang, "deep-stop")}</button>
                <button type="button" onclick={msg(DeepMsg::Reset)} disabled={run.is_none()}>{tr(lang, "deep-reset")}</button>
            </div>
            <div class="param">
                <label for="deep-speed">{tr(lang, "deep-speed")}</label>
                <select id="deep-speed" onchange={on_speed}>
                    { for SPEEDS.iter().map(|&v| html! {
                        <option value={if v.is_finite() { v.to_string() } else { "inf".to_string() }}
                            selected={v == lab.speed}>{speed_text(v)}</option>
                    }) }
                </select>
            </div>
            <div class="param progress-param">
                <label for="deep-progress">{tr(lang, "deep-progress")}</label>
                <progress id="deep-progress" max={limit.max(1).to_string()} value={done.min(limit).to_string()}></progress>
                <output class="run-status" for="deep-progress" role="status" aria-busy={training.to_string()}>{lab.status().render(lang)}</output>
            </div>
            if let Some(t) = lab.check_text() {
                <p class="hint deep-check">{t.render(lang)}</p>
            }
            if let Some(file) = run.and_then(|r| r.imported.as_ref()) {
                <p class="hint">{Text::new("deep-imported-network").arg("file", Text::verbatim(file.clone())).render(lang)}</p>
            }
        </section>
    };

    html! {
        <section class="deep" aria-label={tr(lang, "deep-view-label")} ref={section}
            data-task={task.id()} data-method={method.id()} data-status={status_id}
            data-episodes={run.map_or(0, |r| r.episodes()).to_string()} data-steps={run.map_or(0, |r| r.steps()).to_string()}
            data-solved-episodes={solved_episodes} data-solved-steps={solved_steps} data-solved-ms={solved_ms}
            data-compute-ms={run.map(|r| format!("{:.1}", r.compute_ms)).unwrap_or_default()}
            data-wall-ms={run.map(|r| format!("{:.1}", r.wall_ms)).unwrap_or_default()}
            data-seed={run.map_or(s.seed, |r| r.settings.seed).to_string()}
            data-replay={replay_len.to_string()} data-watching={lab.watch.is_some().to_string()}
            data-pictures={lab.picture_version.to_string()}>
            <NoticeView notice={notice} />
            { for pending }
            <div class="deep-layout">
                <div class="deep-main">
                    { stage(&lab, &canvases, &on_msg, lang) }
                    { charts(&lab, &canvases, lang) }
                    { replay(&lab, &canvases, lang) }
                    { network(&lab, &canvases, lang, on_file(false), on_file(true), download(false), download(true)) }
                </div>
                <aside class="side deep-side">
                    { run_panel }
                    <SettingsPanel settings={s.clone()} stale={lab.stale()} on_msg={on_msg.clone()} />
                </aside>
            </div>
        </section>
    }
}

/// The greedy agent and the learned Q.
fn stage(lab: &DeepLab, c: &Canvases, on_msg: &Callback<DeepMsg>, lang: Lang) -> Html {
    let run = lab.run.as_ref();
    let task = run.map_or(lab.settings.task, |r| r.settings.task);
    let method = run.map_or(lab.settings.method, |r| r.settings.method);
    let watching = lab.watch.is_some();
    let watch_button = if watching {
        html! { <button type="button" onclick={on_msg.reform(|_| DeepMsg::StopWatching)}>{tr(lang, "deep-stop-watching")}</button> }
    } else {
        html! { <button type="button" onclick={on_msg.reform(|_| DeepMsg::Watch)} disabled={run.is_none()}>{tr(lang, "deep-watch")}</button> }
    };
    let watch_status = lab.watch.as_ref().map(|w| {
        Text::new("deep-watch-status")
            .arg("episode", w.episodes)
            .arg("steps", w.steps)
            .num("reward", w.total_reward, 2)
            .render(lang)
    });
    let shot = lab.snapshot();
    let agent_view = match task {
        TaskKind::CartPole => {
            let (state, steps, end, _) = cart_state(lab);
            let end = match end {
                Some(WatchEnd::Terminated) => "terminated",
                Some(WatchEnd::Truncated) => "truncated",
                None => "",
            };
            let label = Text::new("deep-cart-label")
                .arg("steps", steps)
                .num("theta", state.theta / DEG, 2)
                .num("x", state.x, 3)
                .render(lang);
            html! {
                <canvas ref={c.watch.clone()} class="deep-anim" role="img" aria-label={label}
                    data-step={steps.to_string()} data-theta={format!("{:.6}", state.theta)} data-end={end}
                    data-episode={lab.watch.as_ref().map(|w| w.episodes.to_string()).unwrap_or_default()}></canvas>
            }
        }
        TaskKind::Catch => {
            let frame = lab.catch_frame();
            let labels = action_labels(lang, TaskKind::Catch);
            let label = match &frame {
                Some(f) => Text::new("deep-catch-label")
                    .arg("row", f.ball_row + 1)
                    .arg("col", f.ball_col + 1)
                    .arg("paddle", f.paddle_col + 1)
                    .arg(
                        "action",
                        f.chosen
                            .and_then(|a| labels.get(a).cloned())
                            .unwrap_or_else(|| "–".into()),
                    )
                    .arg(
                        "values",
                        f.outputs
                            .iter()
                            .flatten()
                            .zip(&labels)
                            .map(|(v, l)| format!("{l} {}", fmt_num(lang, *v, 3)))
                            .collect::<Vec<_>>()
                            .join(", "),
                    )
                    .render(lang),
                None => tr(lang, "deep-watch-hint-idle"),
            };
            html! {
                <canvas ref={c.watch.clone()} class="deep-catch" role="img" aria-label={label}
                    data-chosen={frame.as_ref().and_then(|f| f.chosen).map(|a| a.to_string()).unwrap_or_default()}></canvas>
            }
        }
        TaskKind::Gridworld => match (lab.grid(), &shot.grid) {
            (Some(g), Some(values)) => {
                let (agent, previous) = match lab.watch.as_ref().map(|w| (&w.task, w.previous_cell)) {
                    Some((Task::Grid(t), prev)) => (Some(t.cell()), prev),
                    _ => (None, None),
                };
                let grid = run.and_then(|r| r.grid.clone()).unwrap_or_else(|| g.clone());
                html! {
                    <Board grid={grid.clone()} utility={Rc::new(values.utility.clone())} greedy={Rc::new(values.greedy.clone())}
                        decimals={2} q={Some(Rc::new(values.q.clone()))} agent={agent} previous={previous} colour={AGENT}
                        label={AttrValue::from(Text::new("deep-grid-label").arg("layout", Text::verbatim(grid.name())).render(lang))}
                        layout={AttrValue::from(format!("{}", lab.imported_q.is_some()))} />
                }
            }
            _ => html! { <p class="hint">{tr(lang, "deep-watch-hint-idle")}</p> },
        },
    };
    let q_view = match task {
        TaskKind::CartPole => {
            let label = phase_label(lab, lang, method);
            html! {
                <>
                    <canvas ref={c.phase.clone()} class="deep-phase" role="img" aria-label={label}
                        data-drawn={shot.phase.is_some().to_string()}></canvas>
                    <p class="hint">{tr(lang, if method == DeepMethod::Dqn { "deep-phase-note" } else { "deep-phase-note-pi" })}</p>
                </>
            }
        }
        TaskKind::Gridworld => grid_comparison(lab, on_msg, lang),
        TaskKind::Catch => catch_policy(lab, lang, method),
    };
    let q_heading = match task {
        TaskKind::Gridworld => tr(lang, "deep-truth-heading"),
        TaskKind::Catch => tr(lang, "deep-catch-policy-heading"),
        TaskKind::CartPole => tr(
            lang,
            if method == DeepMethod::Dqn {
                "deep-q-heading"
            } else {
                "deep-pi-heading"
            },
        ),
    };
    html! {
        <div class="deep-stage">
            <section class="deep-watch" aria-labelledby="deep-watch-title">
                <h2 id="deep-watch-title">{tr(lang, if task == TaskKind::Gridworld { "deep-grid-heading" } else { "deep-watch-heading" })}</h2>
                { agent_view }
                <div class="buttons">{ watch_button }</div>
                <p class="status" role="status">{watch_status.unwrap_or_else(|| tr(lang, "deep-watch-note"))}</p>
            </section>
            <section class="deep-q" aria-labelledby="deep-q-title">
                <h2 id="deep-q-title">{q_heading}</h2>
                { q_view }
            </section>
        </div>
    }
}

fn phase_label(lab: &DeepLab, lang: Lang, method: DeepMethod) -> String {
    let Some(phase) = &lab.snapshot().phase else {
        return tr(lang, "deep-phase-label-idle");
    };
    let greedy = phase.greedy();
    let right = greedy.iter().filter(|&&a| a == 1).count() as f64 / greedy.len().max(1) as f64 * 100.0;
    if method == DeepMethod::Reinforce {
        return Text::new("deep-phase-label-pi").num("right", right, 0).render(lang);
    }
    let max = phase.max();
    let lo = max.iter().copied().fold(f64::INFINITY, f64::min);
    let hi = max.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    Text::new("deep-phase-label")
        .num("right", right, 0)
        .num("lo", lo, 2)
        .num("hi", hi, 2)
        .render(lang)
}

/// The tabular answer (or an imported Q table) beside the network's.
fn grid_comparison(lab: &DeepLab, on_msg: &Callback<DeepMsg>, lang: Lang) -> Html {
    let (Some(g), Some(truth)) = (lab.grid(), lab.truth()) else {
        return html! {};
    };
    let (values, label, note) = match &lab.imported_q {
        Some(q) => (
            q.values.clone(),
            Text::new("deep-imported-label")
                .arg("file", Text::verbatim(q.name.clone()))
                .render(lang),
            Text::new("deep-imported-heading")
                .arg("file", Text::verbatim(q.name.clone()))
                .render(lang),
        ),
        None => (
            truth.clone(),
            Text::new("deep-truth-label")
                .arg("layout", Text::verbatim(g.name()))
                .render(lang),
            tr(lang, "deep-truth-note"),
        ),
    };
    let disagree = lab
        .snapshot()
        .grid
        .as_ref()
        .map(|mine| mine.disagreements(&values).len());
    html! {
        <div class="deep-truth" data-disagreements={disagree.map(|d| d.to_string()).unwrap_or_default()}>
            <div class="learn-grid">
                <GridView grid={g.clone()} utility={Rc::new(values.utility.clone())} greedy={Rc::new(values.greedy.clone())}
                    decimals={2} q={Some(Rc::new(values.q.clone()))} label={AttrValue::from(label)} />
            </div>
            <p class="hint">{note}</p>
            if let Some(d) = disagree {
                <p class="status" role="status">{Text::new("deep-disagree").arg("cells", d).render(lang)}</p>
            }
            if lab.imported_q.is_some() {
                <div class="buttons">
                    <button type="button" onclick={on_msg.reform(|_| DeepMsg::ClearImportedQ)}>{tr(lang, "deep-clear-q")}</button>
                </div>
            }
        </div>
    }
}

/// Catch: the greedy move for every ball and paddle column, at the watched
/// ball's row (or the top row), as a table.
fn catch_policy(lab: &DeepLab, lang: Lang, method: DeepMethod) -> Html {
    let Some(frame) = lab.catch_frame() else {
        return html! {};
    };
    let Some(table) = lab.catch_policy(frame.ball_row) else {
        return html! { <p class="hint">{tr(lang, "deep-watch-hint-idle")}</p> };
    };
    let glyph = |a: usize| match a {
        0 => "←",
        1 => "•",
        _ => "→",
    };
    let names = action_labels(lang, TaskKind::Catch);
    html! {
        <div class="deep-catch-policy">
            <table class="p-table deep-policy-table">
                <caption>{Text::new("deep-catch-policy-caption").arg("row", frame.ball_row + 1).render(lang)}</caption>
                <thead>
                    <tr>
                        <th scope="col">{tr(lang, "deep-catch-paddle-ball")}</th>
                        { for (0..catch::COLUMNS).map(|c| html! { <th scope="col">{(c + 1).to_string()}</th> }) }
                    </tr>
                </thead>
                <tbody>
                    { for table.iter().enumerate().map(|(p, row)| html! {
                        <tr>
                            <th scope="row">{(p + 1).to_string()}</th>
                            { for row.iter().enumerate().map(|(b, &a)| html! {
                                <td class={classes!("deep-move", format!("deep-move-{a}"), (b == p).then_some("under"))}
                                    aria-label={names.get(a).cloned().unwrap_or_default()} data-action={a.to_string()}>{glyph(a)}</td>
                            }) }
                        </tr>
                    }) }
                </tbody>
            </table>
            <p class="hint">{tr(lang, if method == DeepMethod::Dqn { "deep-catch-policy-note" } else { "deep-catch-policy-note-pi" })}</p>
        </div>
    }
}

/// The four learning curves.
fn charts(lab: &DeepLab, c: &Canvases, lang: Lang) -> Html {
    let curves = &lab.snapshot().curves;
    let method = lab.run.as_ref().map_or(lab.settings.method, |r| r.settings.method);
    let n = curves.returns.len();
    let last = |v: &[f64]| {
        v.iter()
            .rev()
            .find(|x| x.is_finite())
            .map_or_else(|| "–".to_string(), |x| fmt_num(lang, *x, 3))
    };
    let label = |title: String, values: &[f64]| {
        Text::new("deep-chart-aria")
            .arg("title", title)
            .arg("episodes", n)
            .arg("last", last(values))
            .arg("syncs", curves.sync_count)
            .render(lang)
    };
    let chart = |node: &NodeRef, class: &'static str, title: String, values: &[f64]| {
        html! {
            <canvas ref={node.clone()} class={classes!("chart", "deep-chart", class)} role="img"
                aria-label={label(title, values)} data-points={values.iter().filter(|v| v.is_finite()).count().to_string()}></canvas>
        }
    };
    let value_title = tr(
        lang,
        if method == DeepMethod::Dqn {
            "deep-chart-value"
        } else {
            "deep-chart-value-baseline"
        },
    );
    html! {
        <section class="deep-charts" aria-labelledby="deep-charts-title">
            <h2 id="deep-charts-title">{tr(lang, "deep-charts-heading")}</h2>
            <div class="deep-chart-grid">
                { chart(&c.returns, "deep-returns", Text::new("deep-chart-return").arg("window", window_for(n)).render(lang), &curves.returns) }
                { chart(&c.loss, "deep-loss", tr(lang, "deep-chart-loss"), &curves.loss) }
                { chart(&c.value, "deep-value", value_title, &curves.value) }
                if method == DeepMethod::Dqn {
                    { chart(&c.epsilon, "deep-epsilon", tr(lang, "deep-chart-epsilon"), &curves.epsilon) }
                }
            </div>
            if method == DeepMethod::Dqn {
                <p class="hint">{tr(lang, "deep-syncs-note")}</p>
            }
        </section>
    }
}

/// The replay memory and the last minibatch.
fn replay(lab: &DeepLab, c: &Canvases, lang: Lang) -> Html {
    let run = lab.run.as_ref();
    let method = run.map_or(lab.settings.method, |r| r.settings.method);
    if method == DeepMethod::Reinforce {
        return html! {
            <section class="deep-replay" aria-labelledby="deep-replay-title">
                <h2 id="deep-replay-title">{tr(lang, "deep-replay-heading")}</h2>
                <p class="hint">{tr(lang, "deep-replay-none")}</p>
            </section>
        };
    }
    let shot = lab.snapshot();
    let dqn = run.and_then(|r| r.agent.dqn());
    let (len, capacity) = match dqn {
        Some(d) => (d.replay().len(), d.replay().capacity()),
        None => (0, lab.settings.dqn.replay_capacity),
    };
    let batch = dqn.and_then(|d| d.last_batch()).map_or(0, |b| b.indices.len());
    let count = match (shot.batch_loss, shot.gradient_norm) {
        (Some(loss), Some(norm)) => Text::new("deep-replay-count")
            .arg("len", len)
            .arg("capacity", capacity)
            .arg("batch", batch)
            .num("loss", loss, 4)
            .num("norm", norm, 3)
            .arg("gradient_steps", shot.gradient_steps),
        _ => Text::new("deep-replay-count-early")
            .arg("len", len)
            .arg("capacity", capacity)
            .arg(
                "starts",
                run.map_or(lab.settings.dqn.learning_starts, |r| r.settings.dqn.learning_starts),
            ),
    };
    let replay_label = if let Some(s) = &shot.scatter {
        Text::new("deep-replay-scatter-label")
            .arg("shown", s.theta.len())
            .arg("len", s.len)
            .arg("batch", s.batch_theta.len())
            .render(lang)
    } else if let Some(h) = &shot.heat {
        let busiest = h
            .counts
            .iter()
            .enumerate()
            .max_by(|a, b| a.1.total_cmp(b.1))
            .map_or((0, 0), |(i, _)| (i / h.cols.max(1) + 1, i % h.cols.max(1) + 1));
        Text::new("deep-replay-heat-label")
            .arg("len", h.len)
            .arg("row", busiest.0)
            .arg("col", busiest.1)
            .render(lang)
    } else {
        tr(lang, "deep-replay-empty")
    };
    let td_label = match &shot.td_errors {
        Some(h) => Text::new("deep-td-label")
            .arg("count", h.total())
            .num("lo", h.lo, 3)
            .num("hi", h.hi, 3)
            .render(lang),
        None => tr(lang, "deep-td-empty"),
    };
    html! {
        <section class="deep-replay" aria-labelledby="deep-replay-title">
            <h2 id="deep-replay-title">{tr(lang, "deep-replay-heading")}</h2>
            <p class="deep-replay-count" role="status" data-len={len.to_string()} data-capacity={capacity.to_string()}>
                {count.render(lang)}</p>
            <div class="deep-replay-pictures">
                <canvas ref={c.replay.clone()} class="deep-replay-canvas" role="img" aria-label={replay_label}
                    data-drawn={(shot.scatter.is_some() || shot.heat.is_some()).to_string()}></canvas>
                <canvas ref={c.td.clone()} class="deep-td-canvas" role="img" aria-label={td_label}
                    data-drawn={shot.td_errors.is_some().to_string()}></canvas>
            </div>
            <p class="hint">{lab.replay_note().render(lang)}</p>
        </section>
    }
}

/// The network's layers, and the files.
fn network(
    lab: &DeepLab,
    c: &Canvases,
    lang: Lang,
    on_network_file: Callback<Event>,
    on_q_file: Callback<Event>,
    download_network: Callback<MouseEvent>,
    download_q: Callback<MouseEvent>,
) -> Html {
    let shot = lab.snapshot();
    let run = lab.run.as_ref();
    let method = run.map_or(lab.settings.method, |r| r.settings.method);
    let task = run.map_or(lab.settings.task, |r| r.settings.task);
    let layers = &shot.layers;
    let sizes = column_labels(lang, layers, method).join(" → ");
    let label = if layers.is_empty() {
        tr(lang, "deep-network-empty")
    } else {
        Text::new("deep-network-label").arg("sizes", sizes).render(lang)
    };
    let rows = layers.iter().enumerate().map(|(k, l)| {
        html! {
            <li>{Text::new("deep-network-layer")
                .arg("layer", k + 1)
                .arg("inputs", l.inputs)
                .arg("outputs", l.outputs)
                .arg("activation", l.activation.name())
                .num("mean", l.mean_abs, 3)
                .num("max", l.max_abs, 3)
                .render(lang)}
                if l.weights.len() > crate::ui::draw::deep::MAX_EDGES {
                    {" "}{Text::new("deep-network-shown").arg("shown", crate::ui::draw::deep::MAX_EDGES).arg("total", l.weights.len()).render(lang)}
                }
            </li>
        }
    });
    let has_q = task == TaskKind::Gridworld && run.and_then(|r| r.agent.dqn()).is_some();
    html! {
        <section class="deep-network" aria-labelledby="deep-network-title">
            <h2 id="deep-network-title">{tr(lang, "deep-network-heading")}</h2>
            <canvas ref={c.network.clone()} class="deep-network-canvas" role="img" aria-label={label}
                data-layers={layers.len().to_string()}></canvas>
            <ol class="deep-layers">{ for rows }</ol>
            <div class="buttons deep-files">
                <button type="button" onclick={download_network} disabled={run.is_none()}>{tr(lang, "deep-download-network")}</button>
                <label class="file-button" for="deep-load-network">{tr(lang, "deep-load-network")}
                    <input type="file" id="deep-load-network" accept=".json,application/json" onchange={on_network_file} /></label>
            </div>
            if task == TaskKind::Gridworld {
                <div class="buttons deep-files">
                    <button type="button" onclick={download_q} disabled={!has_q}>{tr(lang, "deep-download-q")}</button>
                    <label class="file-button" for="deep-load-q">{tr(lang, "deep-load-q")}
                        <input type="file" id="deep-load-q" accept=".json,application/json" onchange={on_q_file} /></label>
                </div>
            }
            <p class="hint">{tr(lang, "deep-files-note")}</p>
        </section>
    }
}

/// The Deep RL view in its own module (`src/bin/rl-lab-deep.rs`).
pub struct DeepModule;

impl crate::ui::guest::GuestView for DeepModule {
    type L = DeepLab;
    const TAB: crate::ui::Tab = crate::ui::Tab::Deep;
    fn start(_: &crate::view_module::Props) -> DeepLab {
        DeepLab::new()
    }
    fn view(
        lab: &LabHandle<DeepLab>,
        props: &crate::view_module::Props,
        _: &Callback<crate::view_module::ViewEvent>,
    ) -> Html {
        html! { <DeepView lab={lab.clone()} layout={props.layout.clone()} /> }
    }
}
