//! The Cart-pole view: play the cart-pole yourself (← / →), watch it in real
//! time, slowed down or sped up, edit every physics parameter, and train the
//! four learners (two side by side on one seed) in chunks between animation
//! frames.
//!
//! The state is the core's [`CartpoleLab`] (mounted with [`use_lab`], whose
//! frame loop runs the animation and the training chunks while the lab is
//! busy); this component draws the canvases after each change, and sends
//! ← / → to the cart while the view is shown. Training keeps going while
//! another tab is shown.
//!
//! The markup is the test contract: the animation canvas (role="img") carries
//! `data-step`, `data-x`, `data-theta` and an aria-label with the same state;
//! every run's section carries `data-status`, `data-episodes`,
//! `data-solved-episodes` and `data-solved-ms`.

pub mod params;

use crate::cartpole::boxes::box_index;
use crate::cartpole::keys::{command_for, CartpoleCommand, SHORTCUTS};
use crate::cartpole::lab::{CartpoleLab, CartpoleMsg, Driver, End, SPEEDS};
use crate::cartpole::training::{self, LabLearner, RunPolicy, RunStatus, TrainingRun};
use crate::cartpole::{Action, State};
use crate::i18n::{fmt_num, localise_number, tr, Lang, Text};
use crate::ui::draw::cartpole::{
    draw_boxes, draw_cart, draw_curves, draw_imitation, draw_trace, BoxesPicture, CartFrame, Curve, ImitationPicture,
    Trace,
};
use crate::ui::draw::{canvas, report, resized, Labels};
use crate::ui::hooks::{now_ms, shortcut_press, use_event_listener, use_lang, use_size, LabHandle, Target};
use crate::ui::widgets::{HelpRow, ShortcutsHelp, WholeField};
use gloo_timers::callback::Timeout;
use params::ParamsPanel;
use web_sys::HtmlSelectElement;
use yew::prelude::*;

const DEG: f64 = std::f64::consts::PI / 180.0;
/// Plotters charts redraw at most this often (ms) while they change.
const CHART_PERIOD_MS: f64 = 80.0;

/// The canvases the frame loop draws.
#[derive(Clone, PartialEq)]
struct Canvases {
    anim: NodeRef,
    trace: NodeRef,
    curves: NodeRef,
    boxes: NodeRef,
    imitation: NodeRef,
}

/// What was drawn last, so unchanged canvases are left alone.
#[derive(Default)]
struct Drawn {
    anim: Option<u64>,
    trace: Option<(usize, usize, u64)>,
    trace_ms: f64,
    curves: Option<u64>,
    curves_ms: f64,
    boxes: Option<(u64, Option<usize>)>,
    imitation: Option<u64>,
    lang: Option<Lang>,
}

fn caption(m: &CartpoleLab, lang: Lang) -> String {
    match m.driver {
        Driver::Play => tr(lang, "cp-caption-play"),
        Driver::Watch(slot) => {
            let name = m.runs[slot]
                .as_ref()
                .map_or(String::new(), |r| tr(lang, r.kind.label()));
            Text::new("cp-caption-watch")
                .arg("slot", slot_name(slot))
                .arg("name", name)
                .render(lang)
        }
    }
}

fn banner(m: &CartpoleLab, lang: Lang) -> Option<String> {
    let p = &m.params;
    match m.sim.end {
        Some(End::Fell) => Some(
            Text::new("cp-banner-fell")
                .num("theta", m.sim.state.theta / DEG, 1)
                .arg("steps", m.sim.steps)
                .render(lang),
        ),
        Some(End::LeftTrack) => Some(
            Text::new("cp-banner-left-track")
                .num("x", m.sim.state.x, 2)
                .arg("steps", m.sim.steps)
                .render(lang),
        ),
        Some(End::Limit) => Some(Text::new("cp-banner-limit").arg("steps", p.max_steps).render(lang)),
        None if m.waiting() => Some(tr(lang, "cp-banner-start")),
        None if m.paused => Some(tr(lang, "cp-banner-paused")),
        None => None,
    }
}

fn slot_name(slot: usize) -> &'static str {
    if slot == 0 {
        "A"
    } else {
        "B"
    }
}

/// Draws whatever changed since the last drawing; true when a chart was
/// left for later to keep its redraw rate.
fn draw(m: &CartpoleLab, c: &Canvases, d: &mut Drawn, now: f64, lang: Lang) -> bool {
    let p = &m.params;
    let mut skipped = false;
    // A new language redraws everything.
    let relang = d.lang != Some(lang);
    d.lang = Some(lang);
    if let Some(el) = canvas(&c.anim) {
        if d.anim != Some(m.version) || relang || resized(&el) {
            let caption = caption(m, lang);
            let banner = banner(m, lang);
            let frame = CartFrame {
                state: m.sim.state,
                x_threshold: p.x_threshold,
                theta_threshold: p.theta_threshold,
                half_length: p.half_length,
                force: p.force_magnitude,
                push: m.sim.push,
                steps: m.sim.steps,
                time_s: m.sim.steps as f64 * p.tau,
                caption: &caption,
                banner: banner.as_deref(),
                step_word: &tr(lang, "cp-step-word"),
                lang,
            };
            report("cart-pole", draw_cart(&el, &frame));
            d.anim = Some(m.version);
        }
    }
    if let Some(el) = canvas(&c.trace) {
        let key = (m.sim.trace.len(), m.sim.trace.as_ptr() as usize, m.version);
        let stale = d.trace.map(|(n, ptr, _)| (n, ptr)) != Some((key.0, key.1));
        skipped |= stale && now - d.trace_ms < CHART_PERIOD_MS;
        if (stale && now - d.trace_ms >= CHART_PERIOD_MS) || d.trace.is_none() || relang || resized(&el) {
            let (title_x, title_theta, time_axis) = (
                tr(lang, "cp-trace-x"),
                tr(lang, "cp-trace-theta"),
                tr(lang, "cp-trace-time"),
            );
            let t = Trace {
                points: &m.sim.trace,
                titles: [&title_x, &title_theta],
                time_axis: &time_axis,
                tau: p.tau,
                x_threshold: p.x_threshold,
                theta_threshold: p.theta_threshold,
            };
            report("x/θ trace", draw_trace(&el, &t));
            d.trace = Some(key);
            d.trace_ms = now;
        }
    }
    if let Some(el) = canvas(&c.curves) {
        skipped |= d.curves != Some(m.curve_version) && now - d.curves_ms < CHART_PERIOD_MS;
        if (d.curves != Some(m.curve_version) && now - d.curves_ms >= CHART_PERIOD_MS)
            || d.curves.is_none()
            || relang
            || resized(&el)
        {
            let curves: Vec<Curve> = m
                .runs
                .iter()
                .enumerate()
                .filter_map(|(i, r)| {
                    let r = r.as_ref()?;
                    Some(Curve {
                        label: format!("{}: {}", slot_name(i), tr(lang, r.kind.label())),
                        lengths: &r.lengths,
                        solved_at: r.solved.map(|s| s.0),
                        colour: i,
                    })
                })
                .collect();
            let (title, x, y) = (
                tr(lang, "cp-curves-title"),
                tr(lang, "cp-curves-x"),
                tr(lang, "cp-curves-y"),
            );
            let drawn = draw_curves(&el, &curves, p.max_steps, Labels { title: &title, x: &x }, &y);
            report("learning curves", drawn);
            d.curves = Some(m.curve_version);
            d.curves_ms = now;
        }
    }
    if let Some(el) = canvas(&c.boxes) {
        let current = Some(box_index(&m.sim.state));
        let key = (m.curve_version, current);
        if d.boxes != Some(key) || resized(&el) {
            let q = boxes_run(m).and_then(|(_, r)| r.q_table());
            report("BOXES", draw_boxes(&el, &BoxesPicture { q, current }));
            d.boxes = Some(key);
        }
    }
    if let Some(el) = canvas(&c.imitation) {
        if d.imitation != Some(m.curve_version) || relang || resized(&el) {
            if let Some((_, run)) = imitation_run(m) {
                let recorded: Vec<State> = m.play.iter().flatten().map(|(s, _)| *s).collect();
                let failure = run.failure.as_ref().map_or(&[][..], |f| &f.trajectory[..]);
                let title = tr(lang, "cp-imitation-title");
                let picture = ImitationPicture {
                    title: &title,
                    recorded: &recorded,
                    failure,
                    theta_threshold: run.params.theta_threshold,
                };
                report("imitation picture", draw_imitation(&el, &picture));
            }
            d.imitation = Some(m.curve_version);
        }
    }
    skipped
}

/// The BOXES run to show: the watched one, else the first.
fn boxes_run(m: &CartpoleLab) -> Option<(usize, &TrainingRun)> {
    if let Driver::Watch(slot) = m.driver {
        if let Some(r) = m.runs[slot].as_ref().filter(|r| r.kind == LabLearner::Boxes) {
            return Some((slot, r));
        }
    }
    m.runs
        .iter()
        .enumerate()
        .find_map(|(i, r)| r.as_ref().filter(|r| r.kind == LabLearner::Boxes).map(|r| (i, r)))
}

fn imitation_run(m: &CartpoleLab) -> Option<(usize, &TrainingRun)> {
    m.runs.iter().enumerate().find_map(|(i, r)| {
        r.as_ref()
            .filter(|r| r.kind == LabLearner::ImitationPlay)
            .map(|r| (i, r))
    })
}

#[derive(Properties, PartialEq)]
pub struct CartpoleViewProps {
    pub lab: LabHandle<CartpoleLab>,
}

#[component]
pub fn CartpoleView(props: &CartpoleViewProps) -> Html {
    let handle = &props.lab;
    let on_msg = handle.dispatch.clone();
    let canvases = Canvases {
        anim: use_node_ref(),
        trace: use_node_ref(),
        curves: use_node_ref(),
        boxes: use_node_ref(),
        imitation: use_node_ref(),
    };
    // Watching a learner (pressed below the animation): the cart comes
    // into view if the page has scrolled it away.
    {
        let anim = canvases.anim.clone();
        let watching = match handle.borrow().driver {
            Driver::Watch(slot) => Some(slot_name(slot)),
            Driver::Play => None,
        };
        use_effect_with(watching, move |watching| {
            let height = web_sys::window()
                .and_then(|w| w.inner_height().ok())
                .and_then(|h| h.as_f64())
                .unwrap_or(0.0);
            if let Some(el) = anim.cast::<web_sys::Element>().filter(|_| watching.is_some()) {
                let r = el.get_bounding_client_rect();
                if r.top() < 0.0 || r.bottom() > height {
                    el.scroll_into_view();
                }
            }
        });
    }
    let section = use_node_ref();
    let size = use_size(section.clone());
    let lang = use_lang();
    // The keyboard shortcuts, while this view is shown; `?` lists them.
    let help_open = use_state(|| false);
    {
        let on_msg = on_msg.clone();
        let lab = handle.shared();
        let help_open = help_open.clone();
        use_event_listener(Target::Document, "keydown", true, move |e: KeyboardEvent| {
            let Some(command) = shortcut_press(&e).and_then(|press| command_for(&press)) else {
                return;
            };
            let Ok(training) = lab.try_borrow().map(|l| l.training()) else {
                return;
            };
            e.prevent_default();
            let msg = match command {
                CartpoleCommand::Push(a) => CartpoleMsg::Push(a),
                CartpoleCommand::TogglePause => CartpoleMsg::TogglePause,
                CartpoleCommand::NewEpisode => CartpoleMsg::NewEpisode,
                CartpoleCommand::ToggleTrain if training => CartpoleMsg::Stop,
                CartpoleCommand::ToggleTrain => CartpoleMsg::Train,
                // The page's frame toggles presenter mode on every view but
                // Plan: one owner of the key, whichever module the view is in.
                CartpoleCommand::TogglePresenter => return,
                CartpoleCommand::ToggleHelp => return help_open.set(!*help_open),
                CartpoleCommand::CloseOverlays => return help_open.set(false),
            };
            on_msg.emit(msg);
        });
    }
    // Draw what changed, after every change (and at every new size). A chart
    // skipped to keep its redraw rate is drawn a moment later.
    let drawn = use_mut_ref(Drawn::default);
    let later = use_mut_ref(|| None::<Timeout>);
    {
        let (shared, canvases, drawn, later) = (handle.shared(), canvases.clone(), drawn.clone(), later.clone());
        use_effect_with((handle.version, size, lang), move |&(_, _, lang)| {
            fn redraw(
                shared: std::rc::Rc<std::cell::RefCell<CartpoleLab>>,
                canvases: Canvases,
                drawn: std::rc::Rc<std::cell::RefCell<Drawn>>,
                later: std::rc::Rc<std::cell::RefCell<Option<Timeout>>>,
                lang: Lang,
            ) {
                let skipped = match shared.try_borrow() {
                    Ok(lab) => draw(&lab, &canvases, &mut drawn.borrow_mut(), now_ms(), lang),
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

    let m = handle.borrow();
    html! {
        <section class="cartpole" aria-label={tr(lang, "cp-label")} ref={section}>
            <div class="cp-top">
                { stage(&m, &canvases, &on_msg, lang, &help_open) }
                <aside class="cp-side">
                    <ParamsPanel params={m.params} error={m.error.clone()} on_msg={on_msg.clone()} />
                </aside>
            </div>
            { learners(&m, &canvases, &on_msg, lang) }
            if *help_open {
                <ShortcutsHelp rows={SHORTCUTS.iter().map(HelpRow::from).collect::<Vec<_>>()}
                    on_close={let h = help_open.clone(); Callback::from(move |()| h.set(false))} />
            }
        </section>
    }
}

/// The animation, its controls and the student's record.
fn stage(
    m: &CartpoleLab,
    c: &Canvases,
    on_msg: &Callback<CartpoleMsg>,
    lang: Lang,
    help_open: &UseStateHandle<bool>,
) -> Html {
    let s = m.sim.state;
    let p = &m.params;
    let t = |id: &str| tr(lang, id);
    let push = |a: Action| on_msg.reform(move |_| CartpoleMsg::Push(a));
    let on_speed = on_msg.reform(|e: Event| {
        let select: HtmlSelectElement = e.target_unchecked_into();
        // Give the arrow keys back to the cart.
        let _ = select.blur();
        CartpoleMsg::SetSpeed(select.value().parse().unwrap_or(1.0))
    });
    let driver = match m.driver {
        Driver::Play => "play".to_string(),
        Driver::Watch(slot) => format!("watch-{}", slot_name(slot).to_ascii_lowercase()),
    };
    let end = match m.sim.end {
        None => "",
        Some(End::Fell) => "fell",
        Some(End::LeftTrack) => "left-track",
        Some(End::Limit) => "limit",
    };
    let label = Text::new("cp-anim-label")
        .arg("caption", caption(m, lang))
        .arg("step", m.sim.steps)
        .num("t", m.sim.steps as f64 * p.tau, 2)
        .num("x", s.x, 3)
        .num("theta", s.theta / DEG, 2)
        .arg(
            "push",
            match m.sim.push {
                Some(Action::Left) => Text::new("cp-anim-pushing-left"),
                Some(Action::Right) => Text::new("cp-anim-pushing-right"),
                None => Text::empty(),
            },
        )
        .arg("banner", banner(m, lang).map(|b| format!(". {b}")).unwrap_or_default())
        .render(lang);
    let play_line = if m.play.is_empty() {
        t("cp-play-none")
    } else {
        Text::new("cp-play-recorded")
            .arg("episodes", m.play.len())
            .arg("pairs", m.play_pairs())
            .render(lang)
    };
    html! {
        <div class="cp-stage">
            <canvas ref={c.anim.clone()} class="cp-anim" role="img" aria-label={label}
                data-step={m.sim.steps.to_string()} data-x={format!("{:.6}", s.x)}
                data-theta={format!("{:.6}", s.theta)} data-driver={driver} data-end={end}
                data-paused={m.paused.to_string()}></canvas>
            <div class="buttons cp-buttons">
                <button type="button" class="cp-push" onclick={push(Action::Left)} aria-keyshortcuts="ArrowLeft">{t("cp-push-left")}</button>
                <button type="button" class="cp-push" onclick={push(Action::Right)} aria-keyshortcuts="ArrowRight">{t("cp-push-right")}</button>
                <button type="button" aria-pressed={m.paused.to_string()} onclick={on_msg.reform(|_| CartpoleMsg::TogglePause)} aria-keyshortcuts="Space">
                    { t(if m.paused { "cp-resume" } else { "cp-pause" }) }</button>
                <button type="button" onclick={on_msg.reform(|_| CartpoleMsg::NewEpisode)} aria-keyshortcuts="N">{t("cp-new-episode")}</button>
                <button type="button" class="help-button" aria-keyshortcuts="?"
                    onclick={let h = help_open.clone(); Callback::from(move |_| h.set(!*h))}>{t("cp-shortcuts")}</button>
                <label class="cp-inline" for="cp-speed">{t("cp-speed")}</label>
                <select id="cp-speed" onchange={on_speed}>
                    { for SPEEDS.iter().map(|&v| html! {
                        <option value={v.to_string()} selected={v == m.speed}>{speed_text(v, lang)}</option>
                    }) }
                </select>
            </div>
            <p class="cp-score" role="status">
                <strong>{Text::new("cp-best").arg("steps", m.best_play).render(lang)}</strong>
                {format!(" · {play_line}")}
                if !m.play.is_empty() {
                    {" "}<button type="button" class="link" onclick={on_msg.reform(|_| CartpoleMsg::ClearPlay)}>{t("cp-forget-play")}</button>
                }
            </p>
            <canvas ref={c.trace.clone()} class="cp-trace" role="img"
                aria-label={Text::new("cp-trace-label").arg("steps", m.sim.steps).render(lang)}
                data-points={m.sim.trace.len().to_string()}></canvas>
        </div>
    }
}

fn speed_text(v: f64, lang: Lang) -> String {
    let speed = localise_number(lang, &v.to_string());
    if v == 1.0 {
        tr(lang, "cp-speed-real")
    } else if v < 1.0 {
        Text::new("cp-speed-slow").arg("speed", speed).render(lang)
    } else {
        Text::new("cp-speed-fast").arg("speed", speed).render(lang)
    }
}

/// The learners: two slots, training controls, stats, the curves, BOXES and
/// where the clone fails.
fn learners(m: &CartpoleLab, c: &Canvases, on_msg: &Callback<CartpoleMsg>, lang: Lang) -> Html {
    let t = |id: &str| tr(lang, id);
    let bad = on_msg.reform(CartpoleMsg::BadSetting);
    let training = m.training();
    let boxes = boxes_run(m);
    let imitation = imitation_run(m);
    html! {
        <section class="cp-learners" aria-label={t("cp-learners")}>
            <h2>{t("cp-learners")}</h2>
            <div class="cp-train-controls">
                { slot_picker(m, 0, on_msg, lang) }
                { slot_picker(m, 1, on_msg, lang) }
                <WholeField id="cp-seed" label={t("cp-seed")} value={m.seed} min={0} max={u64::MAX}
                    on_value={on_msg.reform(CartpoleMsg::SetSeed)} on_invalid={bad.clone()} />
                <WholeField id="cp-limit" label={t("cp-limit")} value={m.limit as u64} min={1} max={1_000_000}
                    on_value={on_msg.reform(|n: u64| CartpoleMsg::SetLimit(n as usize))} on_invalid={bad} />
                <div class="buttons">
                    <button type="button" class="primary" onclick={on_msg.reform(|_| CartpoleMsg::Train)} disabled={training}>
                        {t("cp-train")}</button>
                    <button type="button" onclick={on_msg.reform(|_| CartpoleMsg::Stop)} disabled={!training}>{t("cp-stop")}</button>
                </div>
            </div>
            <p class="hint">{Text::new("cp-train-hint")
                .arg("steps", m.params.max_steps)
                .arg("episodes", training::EVAL_EPISODES)
                .arg("chunk", training::CHUNK)
                .render(lang)}</p>
            if let Some(e) = &m.train_error {
                <div class="notice error" role="alert">{e.render(lang)}</div>
            }
            <div class="cp-runs">
                { for (0..2).filter(|&i| m.learners[i].is_some()).map(|i| run_panel(m, i, on_msg, lang)) }
            </div>
            <canvas ref={c.curves.clone()} class="cp-curves" role="img"
                aria-label={curves_label(m, lang)}
                data-points={m.runs.iter().flatten().map(|r| r.lengths.len()).sum::<usize>().to_string()}></canvas>
            if let Some((slot, run)) = boxes {
                { boxes_panel(m, slot, run, c, lang) }
            }
            if let Some((slot, run)) = imitation {
                { imitation_panel(slot, run, c, on_msg, lang) }
            }
        </section>
    }
}

fn curves_label(m: &CartpoleLab, lang: Lang) -> String {
    let parts: Vec<String> = m
        .runs
        .iter()
        .enumerate()
        .filter_map(|(i, r)| {
            let r = r.as_ref()?;
            Some(
                Text::new("cp-curves-part")
                    .arg("slot", slot_name(i))
                    .arg("learner", Text::new(r.kind.label()))
                    .arg("episodes", r.lengths.len())
                    .render(lang),
            )
        })
        .collect();
    if parts.is_empty() {
        tr(lang, "cp-curves-none")
    } else {
        Text::new("cp-curves-label").arg("parts", parts.join("; ")).render(lang)
    }
}

fn slot_picker(m: &CartpoleLab, slot: usize, on_msg: &Callback<CartpoleMsg>, lang: Lang) -> Html {
    let id = format!("cp-learner-{}", slot_name(slot).to_ascii_lowercase());
    let on_change = on_msg.reform(move |e: Event| {
        let select: HtmlSelectElement = e.target_unchecked_into();
        CartpoleMsg::SetLearner(slot, LabLearner::parse(&select.value()))
    });
    let current = m.learners[slot];
    html! {
        <div class="param">
            <label for={id.clone()}>{ tr(lang, if slot == 0 { "cp-learner-a" } else { "cp-learner-b" }) }</label>
            <select id={id} onchange={on_change}>
                if slot == 1 { <option value="none" selected={current.is_none()}>{tr(lang, "cp-learner-none")}</option> }
                { for LabLearner::ALL.iter().map(|l| html! {
                    <option value={l.id()} selected={Some(*l) == current}>{tr(lang, l.label())}</option>
                }) }
            </select>
        </div>
    }
}

fn run_panel(m: &CartpoleLab, slot: usize, on_msg: &Callback<CartpoleMsg>, lang: Lang) -> Html {
    let t = |id: &str| tr(lang, id);
    let name = slot_name(slot);
    let kind = m.learners[slot];
    let run = m.runs[slot].as_ref();
    let title = format!("{name}: {}", kind.map_or(String::new(), |k| t(k.label())));
    let Some(r) = run else {
        return html! {
            <section class={classes!("cp-run", format!("cp-run-{}", name.to_ascii_lowercase()))} aria-label={title.clone()}
                data-status="idle" data-episodes="0">
                <h3>{title}</h3>
                <p class="hint">{t("cp-not-trained")}</p>
            </section>
        };
    };
    let status = match r.status {
        RunStatus::Training => Text::new("cp-status-training").num("s", r.wall_ms / 1000.0, 1),
        RunStatus::Stopped => Text::new("cp-status-stopped"),
        RunStatus::Solved => match r.solved {
            Some((n, ms)) if r.kind != LabLearner::ImitationPlay => Text::new("cp-status-solved")
                .arg("steps", r.params.max_steps)
                .arg("evaluations", training::EVAL_EPISODES)
                .arg("episodes", n)
                .num("s", ms / 1000.0, 2),
            _ => Text::new("cp-status-clone-solved")
                .arg("steps", r.params.max_steps)
                .arg("evaluations", training::EVAL_EPISODES),
        },
        RunStatus::OutOfEpisodes if r.kind == LabLearner::ImitationPlay => Text::new("cp-status-clone-fails"),
        RunStatus::OutOfEpisodes => Text::new("cp-status-out").arg("episodes", r.limit),
    }
    .render(lang);
    let eval = r
        .evaluation
        .as_ref()
        .map(|e| {
            Text::new("cp-evaluation")
                .arg("successes", e.successes)
                .arg("episodes", e.episodes)
                .arg("steps", r.params.max_steps)
                .num("mean", e.mean_length, 1)
                .render(lang)
        })
        .unwrap_or_default();
    let stale = r.params != m.params;
    let (solved_episodes, solved_ms) = r
        .solved
        .map(|(n, ms)| (n.to_string(), format!("{ms:.1}")))
        .unwrap_or_default();
    let progress_id = format!("cp-progress-{}", name.to_ascii_lowercase());
    let (value, max) = match r.status {
        RunStatus::Training | RunStatus::Stopped => (r.episodes(), r.limit.max(1)),
        _ => (1, 1),
    };
    let is_play = r.kind == LabLearner::ImitationPlay;
    let progress_label = Text::new("cp-progress").arg("slot", name).render(lang);
    html! {
        <section class={classes!("cp-run", format!("cp-run-{}", name.to_ascii_lowercase()))} aria-label={title.clone()}
            data-status={r.status.id()} data-episodes={r.episodes().to_string()}
            data-solved-episodes={solved_episodes} data-solved-ms={solved_ms}
            data-compute-ms={format!("{:.1}", r.compute_ms)} data-seed={r.seed.to_string()}>
            <h3><span class={classes!("swatch", format!("swatch-{}", name.to_ascii_lowercase()))}></span>{title}</h3>
            <label for={progress_id.clone()}>{progress_label.clone()}</label>
            <progress id={progress_id} value={value.to_string()} max={max.to_string()}
                aria-label={progress_label}></progress>
            // Announced once training settles (busy while it trains).
            <p class="cp-status" role="status" aria-busy={(r.status == RunStatus::Training).to_string()}>{status}</p>
            <p class="cp-stats">
                { if is_play {
                    Text::new("cp-stats-play").arg("episodes", r.episodes()).arg("pairs", r.pairs).render(lang)
                  } else {
                    Text::new("cp-stats-episodes").arg("episodes", r.episodes()).render(lang)
                  } }
                {Text::new("cp-stats-best").arg("best", r.best).num("mean", r.recent_mean(), 1).render(lang)}
            </p>
            <p class="cp-stats">{eval}</p>
            if stale { <p class="hint">{t("cp-stale")}</p> }
            <div class="buttons">
                <button type="button" onclick={on_msg.reform(move |_| CartpoleMsg::Watch(slot))}>
                    {Text::new("cp-watch").arg("slot", name).render(lang)}</button>
            </div>
        </section>
    }
}

fn boxes_panel(m: &CartpoleLab, slot: usize, run: &TrainingRun, c: &Canvases, lang: Lang) -> Html {
    let current = box_index(&m.sim.state);
    let (preferred, preferred_id) = match run.q_table().and_then(|q| q.get(current)) {
        Some([l, r]) if r > l => ("push right", "cp-boxes-right"), // machine-readable
        Some([l, r]) if l > r => ("push left", "cp-boxes-left"),   // machine-readable
        _ => ("no preference yet", "cp-boxes-none"),               // machine-readable
    };
    let label = Text::new("cp-boxes-label")
        .arg("slot", slot_name(slot))
        .arg("box", current)
        .arg("preferred", Text::new(preferred_id))
        .render(lang);
    html! {
        <section class="cp-boxes" aria-label={tr(lang, "cp-boxes")}>
            <h3>{Text::new("cp-boxes-heading").arg("slot", slot_name(slot)).render(lang)}</h3>
            <canvas ref={c.boxes.clone()} class="cp-boxes-canvas" role="img" aria-label={label}
                data-box={current.to_string()} data-preferred={preferred}></canvas>
            <p class="hint">{tr(lang, "cp-boxes-hint")}</p>
        </section>
    }
}

fn imitation_panel(slot: usize, run: &TrainingRun, c: &Canvases, on_msg: &Callback<CartpoleMsg>, lang: Lang) -> Html {
    let text = match (&run.failure, &run.evaluation) {
        (Some(f), Some(e)) => {
            let last = f.trajectory.last().copied().unwrap_or(f.start);
            let how = if last.x.abs() > run.params.x_threshold {
                Text::new("cp-imitation-left-track").num("x", last.x, 2)
            } else {
                Text::new(if last.theta > 0.0 {
                    "cp-imitation-fell-right"
                } else {
                    "cp-imitation-fell-left"
                })
                .num("theta", last.theta / DEG, 1)
            };
            Text::new("cp-imitation-fails")
                .arg("successes", e.successes)
                .arg("episodes", e.episodes)
                .arg("episode", f.episode + 1)
                .arg("how", how)
                .arg("steps", f.trajectory.len().saturating_sub(1))
                .num("novelty", f.novelty, 1)
                .render(lang)
        }
        (None, Some(e)) => Text::new("cp-imitation-balanced")
            .arg("episodes", e.episodes)
            .render(lang),
        _ => String::new(),
    };
    let weights = match &run.policy {
        RunPolicy::Clone(c) => {
            let w = |k: usize| fmt_num(lang, c.weights[k], 2);
            Text::new("cp-imitation-weights")
                .arg(
                    "formula",
                    format!("{}·x + {}·ẋ + {}·θ + {}·θ̇ + {} > 0", w(0), w(1), w(2), w(3), w(4)),
                )
                .render(lang)
        }
        RunPolicy::Learner(_) => String::new(),
    };
    html! {
        <section class="cp-imitation" aria-label={tr(lang, "cp-imitation-label")}>
            <h3>{tr(lang, "cp-imitation-heading")}</h3>
            <p>{text}</p>
            <p class="hint">{weights}</p>
            if run.failure.is_some() {
                <div class="buttons">
                    <button type="button" onclick={on_msg.reform(move |_| CartpoleMsg::WatchFailure(slot))}>{tr(lang, "cp-watch-fail")}</button>
                </div>
            }
            <canvas ref={c.imitation.clone()} class="cp-imitation-canvas" role="img"
                aria-label={tr(lang, "cp-imitation-canvas")}></canvas>
        </section>
    }
}

/// The cart-pole view in its own module (`src/bin/rl-lab-cartpole.rs`).
pub struct CartpoleModule;

impl crate::ui::guest::GuestView for CartpoleModule {
    type L = CartpoleLab;
    const TAB: crate::ui::Tab = crate::ui::Tab::CartPole;
    fn start(_: &crate::view_module::Props) -> CartpoleLab {
        CartpoleLab::new()
    }
    fn view(
        lab: &LabHandle<CartpoleLab>,
        _: &crate::view_module::Props,
        _: &Callback<crate::view_module::ViewEvent>,
    ) -> Html {
        html! { <CartpoleView lab={lab.clone()} /> }
    }
}
