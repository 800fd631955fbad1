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
use crate::cartpole::lab::{CartpoleLab, CartpoleMsg, Driver, End, SPEEDS};
use crate::cartpole::training::{self, LabLearner, RunPolicy, RunStatus, TrainingRun};
use crate::cartpole::{Action, State};
use crate::ui::draw::cartpole::{
    draw_boxes, draw_cart, draw_curves, draw_imitation, draw_trace, BoxesPicture, CartFrame, Curve, ImitationPicture,
    Trace,
};
use crate::ui::draw::DrawError;
use crate::ui::hooks::{now_ms, use_event_listener, use_size, uses_key, LabHandle, Target};
use crate::ui::widgets::WholeField;
use gloo_timers::callback::Timeout;
use params::ParamsPanel;
use web_sys::{HtmlCanvasElement, HtmlSelectElement};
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
}

fn report(what: &str, r: Result<(), DrawError>) {
    if let Err(e) = r {
        web_sys::console::error_1(&format!("drawing the {what} failed: {e}").into());
    }
}

/// The canvas when it exists and is laid out.
fn canvas(r: &NodeRef) -> Option<HtmlCanvasElement> {
    r.cast::<HtmlCanvasElement>()
        .filter(|c| c.get_bounding_client_rect().width() > 0.0)
}

/// A canvas whose backing store no longer matches its size (new or resized)
/// must be drawn again even if its data did not change.
fn resized(c: &HtmlCanvasElement) -> bool {
    let dpr = web_sys::window()
        .map(|w| w.device_pixel_ratio())
        .unwrap_or(1.0)
        .max(1.0);
    let rect = c.get_bounding_client_rect();
    c.width() != (rect.width().max(1.0) * dpr).round() as u32
        || c.height() != (rect.height().max(1.0) * dpr).round() as u32
}

fn caption(m: &CartpoleLab) -> String {
    match m.driver {
        Driver::Play => "You are pushing (← →)".into(),
        Driver::Watch(slot) => {
            let name = m.runs[slot].as_ref().map_or("", |r| r.kind.label());
            format!("Watching {}: {name}", slot_name(slot))
        }
    }
}

fn banner(m: &CartpoleLab) -> Option<String> {
    let p = &m.params;
    match m.sim.end {
        Some(End::Fell) => Some(format!(
            "The pole fell (θ = {:.1}°) after {} steps",
            m.sim.state.theta / DEG,
            m.sim.steps
        )),
        Some(End::LeftTrack) => Some(format!(
            "The cart left the track (x = {:.2} m) after {} steps",
            m.sim.state.x, m.sim.steps
        )),
        Some(End::Limit) => Some(format!("Balanced for all {} steps!", p.max_steps)),
        None if m.waiting() => Some("Press ← or → (or Push left / Push right) to start".into()),
        None if m.paused => Some("Paused".into()),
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
fn draw(m: &CartpoleLab, c: &Canvases, d: &mut Drawn, now: f64) -> bool {
    let p = &m.params;
    let mut skipped = false;
    if let Some(el) = canvas(&c.anim) {
        if d.anim != Some(m.version) || resized(&el) {
            let caption = caption(m);
            let banner = banner(m);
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
            };
            report("cart-pole", draw_cart(&el, &frame));
            d.anim = Some(m.version);
        }
    }
    if let Some(el) = canvas(&c.trace) {
        let key = (m.sim.trace.len(), m.sim.trace.as_ptr() as usize, m.version);
        let stale = d.trace.map(|(n, ptr, _)| (n, ptr)) != Some((key.0, key.1));
        skipped |= stale && now - d.trace_ms < CHART_PERIOD_MS;
        if (stale && now - d.trace_ms >= CHART_PERIOD_MS) || d.trace.is_none() || resized(&el) {
            let t = Trace {
                points: &m.sim.trace,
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
            || resized(&el)
        {
            let curves: Vec<Curve> = m
                .runs
                .iter()
                .enumerate()
                .filter_map(|(i, r)| {
                    let r = r.as_ref()?;
                    Some(Curve {
                        label: format!("{}: {}", slot_name(i), r.kind.label()),
                        lengths: &r.lengths,
                        solved_at: r.solved.map(|s| s.0),
                        colour: i,
                    })
                })
                .collect();
            report("learning curves", draw_curves(&el, &curves, p.max_steps));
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
        if d.imitation != Some(m.curve_version) || resized(&el) {
            if let Some((_, run)) = imitation_run(m) {
                let recorded: Vec<State> = m.play.iter().flatten().map(|(s, _)| *s).collect();
                let failure = run.failure.as_ref().map_or(&[][..], |f| &f.trajectory[..]);
                let picture = ImitationPicture {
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

/// ← / → push the cart, unless the focused control uses the key.
fn key_push(e: &KeyboardEvent) -> Option<Action> {
    if e.ctrl_key() || e.meta_key() || e.alt_key() || uses_key(e) {
        return None;
    }
    match e.key().as_str() {
        "ArrowLeft" => Some(Action::Left),
        "ArrowRight" => Some(Action::Right),
        _ => None,
    }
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
    let section = use_node_ref();
    let size = use_size(section.clone());
    // The keyboard, while this view is shown.
    {
        let on_msg = on_msg.clone();
        use_event_listener(Target::Document, "keydown", true, move |e: KeyboardEvent| {
            if let Some(a) = key_push(&e) {
                e.prevent_default();
                on_msg.emit(CartpoleMsg::Push(a));
            }
        });
    }
    // Draw what changed, after every change (and at every new size). A chart
    // skipped to keep its redraw rate is drawn a moment later.
    let drawn = use_mut_ref(Drawn::default);
    let later = use_mut_ref(|| None::<Timeout>);
    {
        let (shared, canvases, drawn, later) = (handle.shared(), canvases.clone(), drawn.clone(), later.clone());
        use_effect_with((handle.version, size), move |_| {
            fn redraw(
                shared: std::rc::Rc<std::cell::RefCell<CartpoleLab>>,
                canvases: Canvases,
                drawn: std::rc::Rc<std::cell::RefCell<Drawn>>,
                later: std::rc::Rc<std::cell::RefCell<Option<Timeout>>>,
            ) {
                let skipped = match shared.try_borrow() {
                    Ok(lab) => draw(&lab, &canvases, &mut drawn.borrow_mut(), now_ms()),
                    Err(_) => false,
                };
                let next = skipped.then(|| {
                    let l = later.clone();
                    Timeout::new(CHART_PERIOD_MS as u32, move || redraw(shared, canvases, drawn, l))
                });
                *later.borrow_mut() = next;
            }
            redraw(shared, canvases, drawn, later);
        });
    }

    let m = handle.borrow();
    html! {
        <section class="cartpole" aria-label="Cart-pole" ref={section}>
            <div class="cp-top">
                { stage(&m, &canvases, &on_msg) }
                <aside class="cp-side">
                    <ParamsPanel params={m.params} error={m.error.clone()} on_msg={on_msg.clone()} />
                </aside>
            </div>
            { learners(&m, &canvases, &on_msg) }
        </section>
    }
}

/// The animation, its controls and the student's record.
fn stage(m: &CartpoleLab, c: &Canvases, on_msg: &Callback<CartpoleMsg>) -> Html {
    let s = m.sim.state;
    let p = &m.params;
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
    let label = format!(
        "Cart-pole animation ({}): step {}, t = {:.2} s, x = {:.3} m, θ = {:.2}°{}{}",
        caption(m),
        m.sim.steps,
        m.sim.steps as f64 * p.tau,
        s.x,
        s.theta / DEG,
        match m.sim.push {
            Some(Action::Left) => ", pushing left",
            Some(Action::Right) => ", pushing right",
            None => "",
        },
        banner(m).map(|b| format!(". {b}")).unwrap_or_default()
    );
    let play_line = if m.play.is_empty() {
        "Your episodes are recorded (state, action) for the imitation learner.".to_string()
    } else {
        format!(
            "Recorded {} episode{} ({} state–action pairs) for the imitation learner.",
            m.play.len(),
            if m.play.len() == 1 { "" } else { "s" },
            m.play_pairs()
        )
    };
    html! {
        <div class="cp-stage">
            <canvas ref={c.anim.clone()} class="cp-anim" role="img" aria-label={label}
                data-step={m.sim.steps.to_string()} data-x={format!("{:.6}", s.x)}
                data-theta={format!("{:.6}", s.theta)} data-driver={driver} data-end={end}
                data-paused={m.paused.to_string()}></canvas>
            <div class="buttons cp-buttons">
                <button type="button" class="cp-push" onclick={push(Action::Left)}>{"← Push left"}</button>
                <button type="button" class="cp-push" onclick={push(Action::Right)}>{"Push right →"}</button>
                <button type="button" aria-pressed={m.paused.to_string()} onclick={on_msg.reform(|_| CartpoleMsg::TogglePause)}>
                    { if m.paused { "Resume" } else { "Pause" } }</button>
                <button type="button" onclick={on_msg.reform(|_| CartpoleMsg::NewEpisode)}>{"New episode"}</button>
                <label class="cp-inline" for="cp-speed">{"Speed"}</label>
                <select id="cp-speed" onchange={on_speed}>
                    { for SPEEDS.iter().map(|&v| html! {
                        <option value={v.to_string()} selected={v == m.speed}>{speed_text(v)}</option>
                    }) }
                </select>
            </div>
            <p class="cp-score" role="status">
                <strong>{format!("Best so far: {} steps", m.best_play)}</strong>
                {format!(" · {play_line}")}
                if !m.play.is_empty() {
                    {" "}<button type="button" class="link" onclick={on_msg.reform(|_| CartpoleMsg::ClearPlay)}>{"Forget my play"}</button>
                }
            </p>
            <canvas ref={c.trace.clone()} class="cp-trace" role="img"
                aria-label={format!("x and θ over the current episode, {} steps", m.sim.steps)}
                data-points={m.sim.trace.len().to_string()}></canvas>
        </div>
    }
}

fn speed_text(v: f64) -> String {
    if v == 1.0 {
        "real time (1×)".into()
    } else if v < 1.0 {
        format!("slow motion {v}×")
    } else {
        format!("fast forward {v}×")
    }
}

/// The learners: two slots, training controls, stats, the curves, BOXES and
/// where the clone fails.
fn learners(m: &CartpoleLab, c: &Canvases, on_msg: &Callback<CartpoleMsg>) -> Html {
    let bad = on_msg.reform(CartpoleMsg::BadSetting);
    let training = m.training();
    let boxes = boxes_run(m);
    let imitation = imitation_run(m);
    html! {
        <section class="cp-learners" aria-label="Learners">
            <h2>{"Learners"}</h2>
            <div class="cp-train-controls">
                { slot_picker(m, 0, on_msg) }
                { slot_picker(m, 1, on_msg) }
                <WholeField id="cp-seed" label="Seed" value={m.seed} min={0} max={u64::MAX}
                    on_value={on_msg.reform(CartpoleMsg::SetSeed)} on_invalid={bad.clone()} />
                <WholeField id="cp-limit" label="Episode limit" value={m.limit as u64} min={1} max={1_000_000}
                    on_value={on_msg.reform(|n: u64| CartpoleMsg::SetLimit(n as usize))} on_invalid={bad} />
                <div class="buttons">
                    <button type="button" class="primary" onclick={on_msg.reform(|_| CartpoleMsg::Train)} disabled={training}>
                        {"Train"}</button>
                    <button type="button" onclick={on_msg.reform(|_| CartpoleMsg::Stop)} disabled={!training}>{"Stop"}</button>
                </div>
            </div>
            <p class="hint">{format!(
                "Training stops when the greedy policy reaches {} steps on {} of {} evaluation episodes from random \
                 starts (checked every {} episodes), or at the episode limit. Both learners use the same seed.",
                m.params.max_steps, training::EVAL_EPISODES, training::EVAL_EPISODES, training::CHUNK)}</p>
            if let Some(e) = &m.train_error {
                <div class="notice error" role="alert">{e.clone()}</div>
            }
            <div class="cp-runs">
                { for (0..2).filter(|&i| m.learners[i].is_some()).map(|i| run_panel(m, i, on_msg)) }
            </div>
            <canvas ref={c.curves.clone()} class="cp-curves" role="img"
                aria-label={curves_label(m)}
                data-points={m.runs.iter().flatten().map(|r| r.lengths.len()).sum::<usize>().to_string()}></canvas>
            if let Some((slot, run)) = boxes {
                { boxes_panel(m, slot, run, c) }
            }
            if let Some((slot, run)) = imitation {
                { imitation_panel(m, slot, run, c, on_msg) }
            }
        </section>
    }
}

fn curves_label(m: &CartpoleLab) -> String {
    let parts: Vec<String> = m
        .runs
        .iter()
        .enumerate()
        .filter_map(|(i, r)| {
            let r = r.as_ref()?;
            Some(format!(
                "{} {} over {} episodes",
                slot_name(i),
                r.kind.label(),
                r.lengths.len()
            ))
        })
        .collect();
    if parts.is_empty() {
        "Learning curves: no training yet".into()
    } else {
        format!("Learning curves (episode length per episode): {}", parts.join("; "))
    }
}

fn slot_picker(m: &CartpoleLab, slot: usize, on_msg: &Callback<CartpoleMsg>) -> Html {
    let id = format!("cp-learner-{}", slot_name(slot).to_ascii_lowercase());
    let on_change = on_msg.reform(move |e: Event| {
        let select: HtmlSelectElement = e.target_unchecked_into();
        CartpoleMsg::SetLearner(slot, LabLearner::parse(&select.value()))
    });
    let current = m.learners[slot];
    html! {
        <div class="param">
            <label for={id.clone()}>{ if slot == 0 { "Learner A" } else { "Learner B (side by side)" } }</label>
            <select id={id} onchange={on_change}>
                if slot == 1 { <option value="none" selected={current.is_none()}>{"none"}</option> }
                { for LabLearner::ALL.iter().map(|l| html! {
                    <option value={l.id()} selected={Some(*l) == current}>{l.label()}</option>
                }) }
            </select>
        </div>
    }
}

fn run_panel(m: &CartpoleLab, slot: usize, on_msg: &Callback<CartpoleMsg>) -> Html {
    let name = slot_name(slot);
    let kind = m.learners[slot];
    let run = m.runs[slot].as_ref();
    let title = format!("{name}: {}", kind.map_or("", |k| k.label()));
    let Some(r) = run else {
        return html! {
            <section class={classes!("cp-run", format!("cp-run-{}", name.to_ascii_lowercase()))} aria-label={title.clone()}
                data-status="idle" data-episodes="0">
                <h3>{title}</h3>
                <p class="hint">{"Not trained yet: press Train."}</p>
            </section>
        };
    };
    let status = match r.status {
        RunStatus::Training => format!("Training… {:.1} s", r.wall_ms / 1000.0),
        RunStatus::Stopped => "Stopped (Train continues)".into(),
        RunStatus::Solved => match r.solved {
            Some((n, ms)) if r.kind != LabLearner::ImitationPlay => format!(
                "Reached {} steps on {}/{} evaluation episodes after {n} episodes in {:.2} s",
                r.params.max_steps,
                training::EVAL_EPISODES,
                training::EVAL_EPISODES,
                ms / 1000.0
            ),
            _ => format!(
                "The clone reaches {} steps on all {} evaluation episodes",
                r.params.max_steps,
                training::EVAL_EPISODES
            ),
        },
        RunStatus::OutOfEpisodes if r.kind == LabLearner::ImitationPlay => "The clone does not always balance".into(),
        RunStatus::OutOfEpisodes => format!("Not solved within {} episodes", r.limit),
    };
    let eval = r
        .evaluation
        .as_ref()
        .map(|e| {
            format!(
                "greedy policy: {}/{} evaluation episodes reach {} (mean {:.1} steps)",
                e.successes, e.episodes, r.params.max_steps, e.mean_length
            )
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
    html! {
        <section class={classes!("cp-run", format!("cp-run-{}", name.to_ascii_lowercase()))} aria-label={title.clone()}
            data-status={r.status.id()} data-episodes={r.episodes().to_string()}
            data-solved-episodes={solved_episodes} data-solved-ms={solved_ms}
            data-compute-ms={format!("{:.1}", r.compute_ms)} data-seed={r.seed.to_string()}>
            <h3><span class={classes!("swatch", format!("swatch-{}", name.to_ascii_lowercase()))}></span>{title}</h3>
            <label for={progress_id.clone()}>{format!("Training progress {name}")}</label>
            <progress id={progress_id} value={value.to_string()} max={max.to_string()}
                aria-label={format!("Training progress {name}")}></progress>
            <p class="cp-status">{status}</p>
            <p class="cp-stats">
                { if is_play { format!("Your {} episodes ({} pairs)", r.episodes(), r.pairs) }
                  else { format!("Episodes {}", r.episodes()) } }
                {format!(" · best {} · average of the last 100: {:.1}", r.best, r.recent_mean())}
            </p>
            <p class="cp-stats">{eval}</p>
            if stale { <p class="hint">{"Trained on earlier physics parameters; Watch runs it on the current ones."}</p> }
            <div class="buttons">
                <button type="button" onclick={on_msg.reform(move |_| CartpoleMsg::Watch(slot))}>{format!("Watch {name}")}</button>
            </div>
        </section>
    }
}

fn boxes_panel(m: &CartpoleLab, slot: usize, run: &TrainingRun, c: &Canvases) -> Html {
    let current = box_index(&m.sim.state);
    let preferred = match run.q_table().and_then(|q| q.get(current)) {
        Some([l, r]) if r > l => "push right",
        Some([l, r]) if l > r => "push left",
        _ => "no preference yet",
    };
    let label = format!(
        "BOXES of learner {}: 3 × 3 × 6 × 3 = 162 boxes; the cart-pole is in box {current}, which prefers to {preferred}",
        slot_name(slot)
    );
    html! {
        <section class="cp-boxes" aria-label="BOXES">
            <h3>{format!("The 162 BOXES ({}): each box's preferred push", slot_name(slot))}</h3>
            <canvas ref={c.boxes.clone()} class="cp-boxes-canvas" role="img" aria-label={label}
                data-box={current.to_string()} data-preferred={preferred}></canvas>
            <p class="hint">{"Rows: θ̇ (3 groups) × θ (6 bins); columns: ẋ (3 groups) × x (3 bins). ← blue, → orange \
                (stronger colour: larger Q difference), grey: not tried yet; the yellow box holds the cart-pole now."}</p>
        </section>
    }
}

fn imitation_panel(
    m: &CartpoleLab,
    slot: usize,
    run: &TrainingRun,
    c: &Canvases,
    on_msg: &Callback<CartpoleMsg>,
) -> Html {
    let text = match (&run.failure, &run.evaluation) {
        (Some(f), Some(e)) => {
            let last = f.trajectory.last().copied().unwrap_or(f.start);
            let how = if last.x.abs() > run.params.x_threshold {
                format!("the cart left the track at x = {:.2} m", last.x)
            } else {
                format!(
                    "the pole fell to the {} (θ = {:.1}°)",
                    if last.theta > 0.0 { "right" } else { "left" },
                    last.theta / DEG
                )
            };
            format!(
                "The clone balanced {}/{} evaluation episodes. In episode {} {how} after {} steps, in a state {:.1} \
                 standard deviations from anything you recorded: it fails where your play never went.",
                e.successes,
                e.episodes,
                f.episode + 1,
                f.trajectory.len().saturating_sub(1),
                f.novelty
            )
        }
        (None, Some(e)) => format!(
            "The clone balanced all {} evaluation episodes: your play covered the states it meets.",
            e.episodes
        ),
        _ => String::new(),
    };
    let weights = match &run.policy {
        RunPolicy::Clone(c) => format!(
            "Clone: push right iff {:.2}·x + {:.2}·ẋ + {:.2}·θ + {:.2}·θ̇ + {:.2} > 0",
            c.weights[0], c.weights[1], c.weights[2], c.weights[3], c.weights[4]
        ),
        RunPolicy::Learner(_) => String::new(),
    };
    let _ = m;
    html! {
        <section class="cp-imitation" aria-label="Where the clone fails">
            <h3>{"Imitation: where the clone of your play fails"}</h3>
            <p>{text}</p>
            <p class="hint">{weights}</p>
            if run.failure.is_some() {
                <div class="buttons">
                    <button type="button" onclick={on_msg.reform(move |_| CartpoleMsg::WatchFailure(slot))}>{"Watch it fail"}</button>
                </div>
            }
            <canvas ref={c.imitation.clone()} class="cp-imitation-canvas" role="img"
                aria-label="Your recorded states (θ, θ̇) and the clone's failing episode"></canvas>
        </section>
    }
}
