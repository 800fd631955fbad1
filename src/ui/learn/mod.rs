//! The Learn view: learning from experience on the Plan view's layout.
//! Its state is the core's [`LearnLab`] (mounted with [`use_lab`]): pick a
//! learner (passive TD or ADP for a fixed policy, Q-learning, SARSA, Dyna-Q,
//! active ADP) and its parameters; `Step` makes one transition and writes
//! its update out with the numbers, `Episode` animates one episode at the
//! speed slider's rate, `Run` trains many episodes in frames with a progress
//! bar, `Stop` and `Reset`. The arrow keys drive the agent by hand (the
//! layout's noise still applies). A second learner can run side by side on
//! the same layout and seed. A run keeps going while another tab is shown.

pub mod board;
pub mod charts;
pub mod explain;
pub mod settings_panel;

use crate::gridworld::{Action, Gridworld};
use crate::learn::lab::{greedy_of, Heat, LearnLab, LearnMsg, LearnToggle, MAX_RUN_EPISODES, MAX_SPEED, MIN_SPEED};
use crate::learn::settings::LearnerChoice;
use crate::solve::Greedy;
use crate::ui::hooks::{use_event_listener, uses_key, LabHandle, Target};
use crate::ui::widgets::{GridView, NoticeView, NumberSlider, WholeField};
use board::Board;
use charts::{LearnCharts, LearnerSeries};
use explain::{ExplainStep, ModelTable};
use settings_panel::LearnerSettings;
use std::rc::Rc;
use web_sys::{HtmlInputElement, HtmlSelectElement};
use yew::prelude::*;

/// The agents' colours (learner 1, learner 2), as in the charts.
pub const AGENT_COLOURS: [&str; 2] = ["#2456a6", "#d66810"];

#[derive(Properties, PartialEq)]
pub struct LearnViewProps {
    pub lab: LabHandle<LearnLab>,
    /// The Plan view's layout with its parameters.
    pub layout: Rc<Gridworld>,
}

#[component]
pub fn LearnView(props: &LearnViewProps) -> Html {
    let handle = &props.lab;
    let dispatch = handle.dispatch.clone();
    // The Plan view's layout, whenever this view is shown or it changes.
    {
        let dispatch = dispatch.clone();
        use_effect_with(props.layout.clone(), move |layout| {
            dispatch.emit(LearnMsg::Layout(layout.clone()))
        });
    }
    // The arrow keys drive learner 1, while this view is shown.
    {
        let dispatch = dispatch.clone();
        use_event_listener(Target::Document, "keydown", true, move |e: KeyboardEvent| {
            if e.ctrl_key() || e.meta_key() || e.alt_key() || uses_key(&e) {
                return;
            }
            let action = match e.key().as_str() {
                "ArrowUp" => Action::Up,
                "ArrowRight" => Action::Right,
                "ArrowDown" => Action::Down,
                "ArrowLeft" => Action::Left,
                _ => return,
            };
            e.prevent_default();
            dispatch.emit(LearnMsg::Drive(action));
        });
    }
    let l = handle.borrow();
    let Some(g) = l.grid().cloned() else {
        return html! { <section class="learn" aria-label="Learning from experience"><p class="hint">{"Loading the layout…"}</p></section> };
    };
    let show_true = l.show_true;
    let heat_shown = l.show_visits || l.show_traces;
    let layout_key = format!("{show_true}{heat_shown}{}{}", l.sessions.len(), l.setup_error.is_some());
    let idle = l.idle();
    let running = l.running();
    let msg = |m: LearnMsg| {
        let d = dispatch.clone();
        Callback::from(move |_: MouseEvent| d.emit(m.clone()))
    };
    let on_invalid = dispatch.reform(LearnMsg::Invalid);
    let toggle = |id: &'static str, label: &'static str, checked: bool, which: LearnToggle| {
        let cb = dispatch.reform(move |e: Event| {
            let input: HtmlInputElement = e.target_unchecked_into();
            LearnMsg::Toggle(which, input.checked())
        });
        html! {
            <label class="toggle"><input type="checkbox" id={id} checked={checked} onchange={cb} />{label}</label>
        }
    };
    let on_second = dispatch.reform(|e: Event| {
        let select: HtmlSelectElement = e.target_unchecked_into();
        LearnMsg::SetSecond(LearnerChoice::parse(&select.value()).unwrap_or(LearnerChoice::Sarsa))
    });
    let on_compare = dispatch.reform(|e: Event| {
        let input: HtmlInputElement = e.target_unchecked_into();
        LearnMsg::SetCompare(input.checked())
    });

    // --- the learners' panels
    let decimals = 2;
    let panels = l.sessions.iter().enumerate().map(|(i, s)| {
        let agent = &s.agent;
        let title = format!("Learner {}: {}", i + 1, s.settings.learner.short());
        let utility = Rc::new(agent.utility());
        let greedy = Rc::new(greedy_of(agent.greedy_ties()));
        let q = l.show_q.then(|| Rc::new(agent.q_values()));
        let (heat, heat_decimals, heat_kind) = match l.heat(i) {
            Some(Heat::Traces(t)) => (Some(Rc::new(t)), 2usize, "traces"),
            Some(Heat::NoTraces) => (Some(Rc::new(vec![[0.0; 4]; g.cells().len()])), 2, "traces-off"),
            Some(Heat::Visits(v)) => (Some(Rc::new(v)), 0, "visits"),
            None => (None, 0, "visits"),
        };
        let returns = agent.returns();
        let mean100 = crate::series::tail_mean(returns, 100).map(|m| m.to_string()).unwrap_or_default();
        let rms = s.rms.last().copied();
        let select = if i == 0 { dispatch.reform(LearnMsg::Select) } else { Callback::noop() };
        html! {
            <section class={classes!("learner-panel", format!("learner-{}", i + 1))} aria-label={title.clone()}
                data-learner={s.settings.learner.id()} data-episodes={agent.episodes().to_string()}
                data-steps={agent.steps().to_string()} data-rms={rms.map(|r| r.to_string()).unwrap_or_default()}
                data-mean-return={mean100}>
                <h2 class="panel-title"><span class="swatch" style={format!("background: {}", AGENT_COLOURS[i % 2])}></span>
                    {title.clone()}<span class="panel-settings">{format!(" — {}", s.settings.describe())}</span></h2>
                <Board grid={g.clone()} utility={utility} greedy={greedy} decimals={decimals} q={q}
                    selected={if i == 0 { l.selected } else { None }} on_select={select}
                    agent={s.position} previous={s.previous} heat={heat} heat_decimals={heat_decimals}
                    heat_kind={heat_kind} colour={AGENT_COLOURS[i % 2]}
                    label={AttrValue::from(format!("{title}: learned values on {}", g.name()))}
                    layout={layout_key.clone()} />
                <p class="status learner-status" role="status">{l.status(i)}</p>
                if heat_kind == "traces-off" {
                    <p class="notice">{"This learner keeps no eligibility traces: choose traces with λ > 0 under Eligibility traces to see e(s,a)."}</p>
                }
            </section>
        }
    });
    let truth_panel = l
        .sessions
        .first()
        .and_then(|s| s.reference.as_ref())
        .filter(|_| show_true)
        .map(|r| {
            html! {
                <section class="learner-panel true-panel" aria-label="True values">
                    <h2 class="panel-title">{format!("True values {} (solved with the model)", r.name)}</h2>
                    <TrueGrid grid={g.clone()} utility={r.utility.clone()} greedy={r.greedy.clone()} />
                    <p class="status">{"What the learner should approach: value iteration or policy evaluation on the true P."}</p>
                </section>
            }
        });
    // --- explain panels, the learned model, charts
    let explains = l.sessions.iter().enumerate().map(|(i, s)| {
        html! {
            <ExplainStep grid={g.clone()} title={format!("Learner {}", i + 1)} choice={s.settings.learner}
                record={s.last} traces={s.agent.config().traces.is_some()} truth={l.truth(i)} />
        }
    });
    let model_table = l.model_view().map(|m| {
        html! {
            <ModelTable grid={g.clone()} state={m.state} action={m.action} p_hat={m.p_hat} p_true={m.p_true}
                count={m.count} on_action={dispatch.reform(LearnMsg::ModelAction)} />
        }
    });
    let series: Vec<LearnerSeries> = l
        .sessions
        .iter()
        .enumerate()
        .map(|(i, s)| LearnerSeries {
            label: format!("{}: {}", i + 1, s.settings.learner.short()).into(),
            returns: Rc::new(s.agent.returns().to_vec()),
            rms: Rc::new(s.rms.clone()),
        })
        .collect();
    let reference = l
        .sessions
        .first()
        .and_then(|s| s.reference.as_ref())
        .map(|r| r.name)
        .unwrap_or("U*");
    let (done, target) = (l.progress.done, l.progress.target);
    let run_ms = l.last_run.map(|r| format!("{:.1}", r.ms)).unwrap_or_default();
    let pending = l.pending_layout().map(|p| {
        html! {
            <div class="notice" role="status">
                {format!("The layout changed in the Plan view (now {}); these learners keep learning on the one they started with. ", p.name())}
                <button type="button" onclick={msg(LearnMsg::UseNewLayout)}>{"Start over on the new layout"}</button>
            </div>
        }
    });
    html! {
        <section class="learn" aria-label="Learning from experience" data-running={(!idle).to_string()}>
            <div class="learn-layout">
                <div class="learn-main">
                    if let Some(e) = &l.setup_error {
                        <div class="notice error" role="alert">{e.clone()}</div>
                    }
                    <NoticeView notice={l.notice.clone()} />
                    { for pending }
                    <div class={classes!("learn-boards", (l.sessions.len() + usize::from(truth_panel.is_some()) > 1).then_some("split"))}>
                        { for panels }
                        { for truth_panel }
                    </div>
                    <p class="hint drive-hint">{
                        if l.can_drive() {
                            "Arrow keys: drive learner 1 yourself — the layout's noise still applies, and it learns from your moves."
                        } else {
                            "Arrow keys drive TD, ADP, Q-learning (without traces) and Dyna-Q; SARSA picks its next action itself."
                        }
                    }</p>
                    <div class="below learn-below">
                        { for explains }
                        { for model_table }
                        <LearnCharts series={Rc::new(series)} reference={reference} />
                    </div>
                </div>
                <aside class="side learn-side">
                    <section class="stepper learn-run" aria-label="Training">
                        <div class="buttons">
                            <button type="button" onclick={msg(LearnMsg::Step)} disabled={!idle}>{"Step"}</button>
                            <button type="button" onclick={msg(LearnMsg::Episode)} disabled={!idle}>{"Episode"}</button>
                            <button type="button" onclick={msg(LearnMsg::Run)} disabled={!idle}>{"Run"}</button>
                            <button type="button" onclick={msg(LearnMsg::Stop)} disabled={idle}>{"Stop"}</button>
                            <button type="button" onclick={msg(LearnMsg::Reset)}>{"Reset"}</button>
                        </div>
                        <WholeField id="run-episodes" label="Episodes per Run" value={l.run_episodes as u64} min={1}
                            max={MAX_RUN_EPISODES} on_value={dispatch.reform(|v: u64| LearnMsg::SetRunEpisodes(v as usize))}
                            on_invalid={on_invalid.clone()} />
                        <div class="param progress-param">
                            <label for="train-progress">{"Training progress"}</label>
                            <progress id="train-progress" max={target.max(1).to_string()} value={done.to_string()}
                                data-done={done.to_string()} data-target={target.to_string()} data-run-ms={run_ms}
                                data-finished={(target > 0 && done >= target && !running).to_string()}></progress>
                            <output class="run-status" for="train-progress">{l.run_text()}</output>
                        </div>
                        <NumberSlider id="learn-speed" label="Speed (steps per second)" min={MIN_SPEED} max={MAX_SPEED}
                            step={1.0} value={l.speed} on_value={dispatch.reform(LearnMsg::SetSpeed)} on_invalid={on_invalid.clone()} />
                        <div class="toggles">
                            { toggle("show-q", "Show Q-values (triangles)", l.show_q, LearnToggle::QValues) }
                            { toggle("show-true", "Show the true values", show_true, LearnToggle::TrueValues) }
                            { toggle("show-visits", "Visit counts N(s,a) (heat map)", l.show_visits, LearnToggle::Visits) }
                            { toggle("show-traces", "Eligibility traces e(s,a) (heat map; set λ)", l.show_traces, LearnToggle::Traces) }
                            <label class="toggle"><input type="checkbox" id="compare" checked={l.second.is_some()} onchange={on_compare} />
                                {"Side by side: a second learner"}</label>
                        </div>
                        if let Some(second) = l.second {
                            <div class="param">
                                <label for="second-learner">{"Second learner"}</label>
                                <select id="second-learner" onchange={on_second}>
                                    { for LearnerChoice::ALL.iter().map(|&x| html! {
                                        <option value={x.id()} selected={x == second}>{x.label()}</option>
                                    }) }
                                </select>
                            </div>
                        }
                    </section>
                    <LearnerSettings settings={l.settings.clone()} on_change={dispatch.reform(LearnMsg::SetSettings)}
                        on_invalid={on_invalid} />
                </aside>
            </div>
        </section>
    }
}

#[derive(Properties, PartialEq)]
struct TrueProps {
    grid: Rc<Gridworld>,
    utility: Rc<Vec<f64>>,
    greedy: Rc<Greedy>,
}

/// The true values beside the learned ones (no selection).
#[component]
fn TrueGrid(props: &TrueProps) -> Html {
    html! {
        <div class="learn-grid true-grid">
            <GridView grid={props.grid.clone()} utility={props.utility.clone()} greedy={props.greedy.clone()} decimals={2}
                label={AttrValue::from(format!("{}: true values", props.grid.name()))} />
        </div>
    }
}
