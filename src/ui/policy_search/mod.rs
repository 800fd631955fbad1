//! The Policy-search view: ball-in-a-cup learned from a demonstration by
//! PoWER and finite differences side by side (and REINFORCE for contrast).
//! Teach a swing by dragging the cup (mouse or finger), watch any rollout
//! at real time or slowed down, train in frames, and read the curves, the
//! update's rollouts, the motor primitive and the reward formula at t_c.
//!
//! The state is the core's [`PolicySearchLab`] (mounted in the root with
//! `use_lab`, whose frame loop runs the animation, the live drag and the
//! training while the lab is busy); this component draws the canvases after
//! each change. Training keeps going while another tab is shown.
//!
//! The markup is the test contract: the stage canvas (`role="img"`) carries
//! `data-time`, `data-cup-x`/`-y`, `data-ball-x`/`-y`, `data-inside`,
//! `data-caught`, `data-source`, `data-rollout`, `data-dragging` and the
//! viewport (`data-scale`, `data-origin-x`, `data-origin-y`: CSS pixels of
//! 1 m and of the origin) and an aria-label with the same numbers; each
//! learner's section carries `data-status`, `data-rollouts`,
//! `data-first-catch`, `data-best-return`, `data-catch-compute-ms`,
//! `data-catch-wall-ms` and, when not training, `data-returns`; the view's
//! section `data-status`, `data-start`, `data-demo-samples`,
//! `data-demo-duration` and `data-wall-ms` (wall-clock training time).
//!
//! "Download the run (JSON)" writes the core's run file
//! ([`PolicySearchLab::run_file`]); "Load a run" reads one back through
//! [`PolicySearchMsg::LoadRun`] (the lab refuses a bad file and keeps the view).

pub mod learners;
pub mod settings;
pub mod stage;

use crate::ball_in_cup::lab::{method_label, PolicySearchLab, PolicySearchMsg, Shown, UpdateRollout};
use crate::ball_in_cup::SearchMethod;
use crate::i18n::{tr, Lang, Text};
use crate::ui::draw::policy_search::{
    draw_primitive, draw_returns, draw_stage, draw_update, PrimitivePicture, ReturnsCurve, ReturnsText, StagePicture,
    UpdatePicture,
};
use crate::ui::draw::{canvas, report, resized};
use crate::ui::files;
use crate::ui::hooks::{now_ms, use_file_reading, use_lang, use_size, LabHandle};
use gloo_timers::callback::Timeout;
use std::cell::RefCell;
use std::rc::Rc;
use web_sys::HtmlCanvasElement;
use yew::prelude::*;

/// Charts redraw at most this often (ms) while they change.
const CHART_PERIOD_MS: f64 = 100.0;

/// The canvases the view draws.
#[derive(Clone, PartialEq)]
pub struct Canvases {
    pub stage: NodeRef,
    pub curves: NodeRef,
    pub update: NodeRef,
    pub primitive: NodeRef,
}

/// What was drawn last, so unchanged canvases are left alone.
#[derive(Default)]
struct Drawn {
    lang: Option<Lang>,
    stage: Option<u64>,
    curves: Option<u64>,
    curves_ms: f64,
    /// (learner, updates, rollouts, task version) of the update picture, and its rollouts.
    update: Option<(SearchMethod, usize, usize, u64)>,
    update_rollouts: Vec<UpdateRollout>,
    update_ms: f64,
    /// (task version, shown, rollout) of the primitive chart.
    primitive: Option<(u64, Shown, Option<usize>)>,
}

/// 0, 1, 2: the learner's colour.
pub fn colour_of(m: SearchMethod) -> usize {
    match m {
        SearchMethod::Power => 0,
        SearchMethod::FiniteDifference => 1,
        SearchMethod::Reinforce => 2,
    }
}

/// The speed as a person reads it.
pub fn speed_text(lang: Lang, v: f64) -> String {
    if v == 1.0 {
        tr(lang, "ps-speed-real")
    } else if v < 1.0 {
        Text::new("ps-speed-slow").short("v", v).render(lang)
    } else {
        Text::new("ps-speed-fast").short("v", v).render(lang)
    }
}

/// Draws whatever changed; true when a chart was left for later to keep its rate.
fn draw(m: &PolicySearchLab, c: &Canvases, d: &mut Drawn, lang: Lang, now: f64) -> bool {
    if d.lang != Some(lang) {
        *d = Drawn {
            lang: Some(lang),
            ..Drawn::default()
        };
    }
    let mut skipped = false;
    if let Some(el) = canvas(&c.stage) {
        if d.stage != Some(m.version) || resized(&el) {
            draw_stage_now(m, &el, lang);
            d.stage = Some(m.version);
        }
    }
    if let Some(el) = canvas(&c.curves) {
        let stale = d.curves != Some(m.curve_version);
        skipped |= stale && now - d.curves_ms < CHART_PERIOD_MS;
        if (stale && now - d.curves_ms >= CHART_PERIOD_MS) || d.curves.is_none() || resized(&el) {
            draw_curves_now(m, &el, lang);
            d.curves = Some(m.curve_version);
            d.curves_ms = now;
        }
    }
    if let Some(el) = canvas(&c.update) {
        let method = m.update_learner;
        let run = m.run(method);
        let key = (
            method,
            run.map_or(0, |r| r.search.updates()),
            run.map_or(0, |r| r.rollouts()),
            m.task_version,
        );
        let stale = d.update != Some(key);
        skipped |= stale && now - d.update_ms < CHART_PERIOD_MS;
        if (stale && now - d.update_ms >= CHART_PERIOD_MS) || d.update.is_none() || resized(&el) {
            if stale {
                d.update_rollouts = m.update_rollouts(method);
            }
            let task = run.map_or(&m.task, |r| r.search.task());
            let picture = UpdatePicture {
                params: *task.params(),
                start: task.initial_primitive().shape.start,
                rollouts: &d.update_rollouts,
                colour: colour_of(method),
                empty: &tr(lang, "ps-update-empty"),
            };
            report("update's rollouts", draw_update(&el, &picture));
            d.update = Some(key);
            d.update_ms = now;
        }
    }
    if let Some(el) = canvas(&c.primitive) {
        let s = &m.animation.shown;
        let key = (m.task_version, s.shown, s.rollout);
        if d.primitive != Some(key) || resized(&el) {
            draw_primitive_now(m, &el, lang);
            d.primitive = Some(key);
        }
    }
    skipped
}

fn draw_stage_now(m: &PolicySearchLab, el: &HtmlCanvasElement, lang: Lang) {
    let f = m.stage();
    let a = &m.animation;
    let (params, trail, hand_path): (_, &[_], &[_]) = match &m.drag {
        Some(d) => (*m.task.params(), &d.trail, &d.positions),
        None => {
            let end = (f.index + 1).min(a.shown.trace.ball.len());
            (a.shown.params, &a.shown.trace.ball[..end], &a.shown.trace.hand)
        }
    };
    let time_text = Text::new("ps-canvas-time").num("t", f.time, 2).render(lang);
    let caption = if m.drag.is_some() {
        tr(lang, "ps-canvas-teaching")
    } else {
        m.shown_name(&a.shown).render(lang)
    };
    let miss = f.crossing.map(|c| (c.ball.x - c.cup.x).abs() * 100.0);
    let miss_text = miss.map(|cm| Text::new("ps-canvas-cm").num("cm", cm, 1).render(lang));
    let banner = if m.drag.is_some() {
        Some((tr(lang, "ps-banner-teaching"), None))
    } else if let Some(c) = f.crossing {
        if c.caught {
            Some((tr(lang, "ps-banner-caught"), Some(true)))
        } else {
            Some((
                Text::new("ps-banner-missed")
                    .num("cm", miss.unwrap_or(0.0), 1)
                    .render(lang),
                Some(false),
            ))
        }
    } else if a.time >= a.shown.duration() && a.shown.trial().crossing.is_none() {
        Some((tr(lang, "ps-banner-never"), Some(false)))
    } else if !a.playing && a.time == 0.0 {
        Some((tr(lang, "ps-banner-hint"), None))
    } else {
        None
    };
    let picture = StagePicture {
        params,
        view_length: m.task.params().string_length,
        start: m.task.initial_primitive().shape.start,
        frame: f,
        trail,
        hand_path,
        time_text: &time_text,
        caption: &caption,
        speed_text: &speed_text(lang, a.speed),
        banner: banner.as_ref().map(|(t, g)| (t.as_str(), *g)),
        miss_text: miss_text.as_deref(),
        scale_text: &tr(lang, "ps-canvas-scale"),
        dragging: m.drag.is_some(),
    };
    report("stage", draw_stage(el, &picture));
}

fn draw_curves_now(m: &PolicySearchLab, el: &HtmlCanvasElement, lang: Lang) {
    let returns: Vec<Vec<f64>> = m.runs.iter().map(|r| r.search.returns()).collect();
    let curves: Vec<ReturnsCurve> = m
        .runs
        .iter()
        .zip(&returns)
        .map(|(r, j)| {
            let name = tr(lang, method_label(r.method()));
            ReturnsCurve {
                catch_label: r
                    .search
                    .first_catch()
                    .map(|k| {
                        Text::new("ps-chart-catch")
                            .arg("method", name.clone())
                            .arg("k", k)
                            .render(lang)
                    })
                    .unwrap_or_default(),
                label: name,
                returns: j,
                first_catch: r.search.first_catch(),
                colour: colour_of(r.method()),
            }
        })
        .collect();
    let budget = m.runs.first().map_or(m.settings.budget, |r| r.budget);
    let words = ReturnsText {
        title: &tr(lang, "ps-chart-title"),
        x: &tr(lang, "ps-chart-x"),
        y: &tr(lang, "ps-chart-y"),
        best: &tr(lang, "ps-chart-best"),
        lang,
    };
    report("learning curves", draw_returns(el, &curves, budget, &words));
}

fn draw_primitive_now(m: &PolicySearchLab, el: &HtmlCanvasElement, lang: Lang) {
    let task = m.shown_task();
    let basis = task.basis_curves(10);
    let s = &m.animation.shown;
    let start = task.hand_trajectory(&task.initial_theta(), 10).unwrap_or_default();
    let demo = &m.demonstration;
    let k = task.shape().basis_count;
    let basis_title = Text::new("ps-primitive-basis")
        .arg("k", k)
        .num("tau", task.shape().duration, 2)
        .render(lang);
    let picture = PrimitivePicture {
        basis_times: &basis.times,
        basis: &basis.curves,
        times: &s.trace.times,
        hand: &s.trace.hand,
        start_times: &start.times,
        start_hand: &start.positions,
        demo_times: &demo.times,
        demo: &demo.positions,
        crossing: s.trial().crossing_time(),
        basis_title: &basis_title,
        path_title: &tr(lang, "ps-primitive-path"),
        x_label: &tr(lang, "ps-primitive-t"),
        lang,
    };
    report("motor primitive", draw_primitive(el, &picture));
}

#[derive(Properties, PartialEq)]
pub struct PolicySearchViewProps {
    pub lab: LabHandle<PolicySearchLab>,
}

#[component]
pub fn PolicySearchView(props: &PolicySearchViewProps) -> Html {
    let lang = use_lang();
    let handle = &props.lab;
    let canvases = Canvases {
        stage: use_node_ref(),
        curves: use_node_ref(),
        update: use_node_ref(),
        primitive: use_node_ref(),
    };
    let section = use_node_ref();
    let size = use_size(section.clone());
    let stage_size = use_size(canvases.stage.clone());
    // Draw what changed, after every change (and at every new size or
    // language). A chart skipped to keep its rate is drawn a moment later.
    let drawn = use_mut_ref(Drawn::default);
    let later = use_mut_ref(|| None::<Timeout>);
    {
        let (shared, canvases, drawn, later) = (handle.shared(), canvases.clone(), drawn.clone(), later.clone());
        use_effect_with((handle.version, size, stage_size, lang), move |&(_, _, _, lang)| {
            type Shared<T> = Rc<RefCell<T>>;
            fn redraw(
                shared: Shared<PolicySearchLab>,
                canvases: Canvases,
                drawn: Shared<Drawn>,
                later: Shared<Option<Timeout>>,
                lang: Lang,
            ) {
                let skipped = match shared.try_borrow() {
                    Ok(lab) => draw(&lab, &canvases, &mut drawn.borrow_mut(), lang, now_ms()),
                    Err(_) => false,
                };
                let next = skipped.then(|| {
                    let l = later.clone();
                    Timeout::new(CHART_PERIOD_MS as u32, move || redraw(shared, canvases, drawn, l, lang))
                });
                *later.borrow_mut() = next;
            }
            redraw(shared, canvases, drawn, later, lang);
        });
    }

    let reading = use_file_reading();
    let on_run_file = {
        let dispatch = handle.dispatch.clone();
        Callback::from(move |e: Event| {
            let Some(file) = files::chosen_file(&e) else {
                return;
            };
            let dispatch = dispatch.clone();
            reading.read(file, move |name, result| {
                dispatch.emit(match result {
                    Ok(text) => PolicySearchMsg::LoadRun { name, text },
                    Err(reason) => PolicySearchMsg::FileError { name, reason },
                })
            });
        })
    };
    let download_run = {
        let (shared, dispatch) = (handle.shared(), handle.dispatch.clone());
        Callback::from(move |_: MouseEvent| {
            let (name, json) = {
                let lab = shared.borrow();
                (lab.run_file_name(), lab.run_file().to_json())
            };
            if let Err(e) = files::download_text(&name, "application/json", &json) {
                dispatch.emit(PolicySearchMsg::FileError {
                    name,
                    reason: format!("{e:?}"),
                });
            }
        })
    };

    let m = handle.borrow();
    let status = if m.training() {
        "training"
    } else if m.runs.is_empty() {
        "idle"
    } else if m
        .runs
        .iter()
        .all(|r| r.status == crate::ball_in_cup::lab::RunStatus::Done)
    {
        "done"
    } else {
        "stopped"
    };
    let notice = m.notice.clone();
    html! {
        <section class="policy-search" aria-label={tr(lang, "ps-view")} ref={section}
            data-status={status} data-start={if m.taught { "taught" } else { "builtin" }}
            data-demo-samples={m.demonstration.times.len().to_string()}
            data-demo-duration={m.demonstration.duration().to_string()}
            data-wall-ms={format!("{:.1}", m.wall_ms)}>
            <crate::ui::widgets::NoticeView notice={notice} />
            <div class="ps-top">
                <stage::Stage lab={handle.clone()} canvas={canvases.stage.clone()} size={stage_size} />
                <aside class="ps-side">
                    <settings::SettingsPanel settings={m.settings} on_msg={handle.dispatch.clone()} />
                    <section class="controls ps-files" aria-labelledby="ps-files-title">
                        <h2 id="ps-files-title">{tr(lang, "ps-files")}</h2>
                        <div class="buttons">
                            <button type="button" onclick={download_run}>{tr(lang, "ps-download-run")}</button>
                            <label class="file-button" for="ps-load-run">{tr(lang, "ps-load-run")}
                                <input type="file" id="ps-load-run" accept=".json,application/json" onchange={on_run_file} /></label>
                        </div>
                        <p class="hint">{tr(lang, "ps-files-hint")}</p>
                    </section>
                </aside>
            </div>
            <learners::Learners lab={handle.clone()} canvases={canvases.clone()}
                shows={learners::LearnersShows::of(&m, lang)} />
        </section>
    }
}

/// The Policy-search view in its own module (`src/bin/rl-lab-policy-search.rs`).
pub struct PolicySearchModule;

impl crate::ui::guest::GuestView for PolicySearchModule {
    type L = PolicySearchLab;
    const TAB: crate::ui::Tab = crate::ui::Tab::PolicySearch;
    fn start(_: &crate::view_module::Props) -> PolicySearchLab {
        PolicySearchLab::new()
    }
    fn view(
        lab: &LabHandle<PolicySearchLab>,
        _: &crate::view_module::Props,
        _: &Callback<crate::view_module::ViewEvent>,
    ) -> Html {
        html! { <PolicySearchView lab={lab.clone()} /> }
    }
}
