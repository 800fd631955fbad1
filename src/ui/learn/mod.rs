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
pub mod q_files;
pub mod settings_panel;

use crate::gridworld::{Action, Gridworld};
use crate::i18n::{fmt_num, tr, Text};
use crate::learn::keys::{command_for, LearnCommand, SHORTCUTS};
use crate::learn::lab::{greedy_of, Heat, LearnLab, LearnMsg, LearnToggle, MAX_RUN_EPISODES, MAX_SPEED, MIN_SPEED};
use crate::learn::settings::LearnerChoice;
use crate::solve::Greedy;
use crate::ui::hooks::{shortcut_press, use_event_listener, use_lang, LabHandle, Target};
use crate::ui::widgets::{GridView, HelpRow, NoticeView, NumberSlider, ShortcutsHelp, WholeField};
use board::Board;
use charts::{LearnCharts, LearnerSeries};
use explain::{ExplainStep, ModelTable};
use q_files::QFiles;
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
    // The keyboard shortcuts (the arrow keys drive learner 1), while this
    // view is shown; `?` lists them.
    let help_open = use_state(|| false);
    {
        let dispatch = dispatch.clone();
        let lab = handle.shared();
        let help_open = help_open.clone();
        use_event_listener(Target::Document, "keydown", true, move |e: KeyboardEvent| {
            let Some(command) = shortcut_press(&e).and_then(|press| command_for(&press)) else {
                return;
            };
            let Ok(l) = lab.try_borrow() else {
                return;
            };
            let idle = l.idle();
            let msg = match command {
                LearnCommand::Step => idle.then_some(LearnMsg::Step),
                LearnCommand::Episode => idle.then_some(LearnMsg::Episode),
                LearnCommand::ToggleRun => Some(if idle { LearnMsg::Run } else { LearnMsg::Stop }),
                LearnCommand::Reset => Some(LearnMsg::Reset),
                LearnCommand::ToggleQ => Some(LearnMsg::Toggle(LearnToggle::QValues, !l.show_q)),
                LearnCommand::Drive(action) => Some(LearnMsg::Drive(action)),
                // The page's frame toggles presenter mode on every view but
                // Plan: one owner of the key, whichever module the view is in.
                LearnCommand::TogglePresenter => return,
                LearnCommand::ToggleHelp => {
                    help_open.set(!*help_open);
                    None
                }
                LearnCommand::CloseOverlays => {
                    help_open.set(false);
                    None
                }
            };
            drop(l);
            e.prevent_default();
            if let Some(msg) = msg {
                dispatch.emit(msg);
            }
        });
    }
    let l = handle.borrow();
    let lang = use_lang();
    let t = |id: &str| tr(lang, id);
    let Some(g) = l.grid().cloned() else {
        return html! { <section class="learn" aria-label={t("learn-label")}><p class="hint">{t("learn-loading")}</p></section> };
    };
    let show_true = l.show_true;
    let heat_shown = l.show_visits || l.show_traces;
    let layout_key = format!(
        "{show_true}{heat_shown}{}{}{}",
        l.sessions.len(),
        l.setup_error.is_some(),
        l.loaded_q.is_some()
    );
    let idle = l.idle();
    let running = l.running();
    let msg = |m: LearnMsg| {
        let d = dispatch.clone();
        Callback::from(move |_: MouseEvent| d.emit(m.clone()))
    };
    let on_invalid = dispatch.reform(LearnMsg::Invalid);
    let toggle = |id: &'static str, label: &'static str, checked: bool, which: LearnToggle| {
        let label = tr(lang, label);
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
        let title = Text::new("learn-panel-title")
            .arg("n", i + 1)
            .arg("learner", Text::new(s.settings.learner.short()))
            .render(lang);
        let utility = Rc::new(agent.utility());
        let greedy = Rc::new(greedy_of(agent.greedy_ties()));
        // Passive TD learns U(s) only: no Q-triangles of its own (its
        // one-step look-ahead would use the true P, which it never learned).
        let td = matches!(s.settings.learner, LearnerChoice::TdOptimal | LearnerChoice::TdRandom);
        let q = (l.show_q && !td).then(|| Rc::new(agent.q_values()));
        let (heat, heat_decimals, heat_kind) = match l.heat(i) {
            Some(Heat::Traces(t)) => (Some(Rc::new(t)), 2usize, "traces"),
            Some(Heat::NoTraces) => (Some(Rc::new(vec![[0.0; 4]; g.cells().len()])), 2, "traces-off"),
            Some(Heat::Visits(v)) => (Some(Rc::new(v)), 0, "visits"),
            None => (None, 0, "visits"),
        };
        // The legend: what the colours count, from 0 to the largest entry (log scale).
        let heat_legend = heat.as_ref().filter(|_| heat_kind != "traces-off").map(|h| {
            let max = h.iter().flatten().copied().filter(|v| v.is_finite()).fold(0.0, f64::max);
            let what = if heat_kind == "traces" { "learn-heat-traces" } else { "learn-heat-visits" };
            let top = crate::i18n::fmt_num(lang, max, heat_decimals);
            html! {
                <div class="legend heat-legend" data-heat-kind={heat_kind} data-max={max.to_string()}>
                    <div class="legend-bar" style={format!("background: linear-gradient(to right, {})",
                        (0..=6).map(|k| crate::ui::draw::learning::heat(max * 10f64.powf(-3.0 + k as f64 / 2.0), max))
                            .collect::<Vec<_>>().join(", "))}></div>
                    <div class="legend-labels"><span>{Text::new(what).render(lang)}</span>
                        <span>{Text::new("learn-heat-range").arg("max", top).render(lang)}</span></div>
                </div>
            }
        });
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
                    {title.clone()}<span class="panel-settings">{format!(" — {}", s.settings.describe(lang))}</span></h2>
                <Board grid={g.clone()} utility={utility} greedy={greedy} decimals={decimals} q={q}
                    selected={if i == 0 { l.selected } else { None }} on_select={select}
                    agent={s.position} previous={s.previous} heat={heat} heat_decimals={heat_decimals}
                    heat_kind={heat_kind} colour={AGENT_COLOURS[i % 2]}
                    label={AttrValue::from(Text::new("learn-grid-label").arg("title", title.as_str()).arg("name", g.name()).render(lang))}
                    layout={layout_key.clone()} />
                <p class="status learner-status" role="status">{l.status(i, lang)}</p>
                { heat_legend }
                if td {
                    <p class="hint td-note">{t(if l.show_q { "learn-td-no-q" } else { "learn-td-arrows" })}</p>
                }
                if heat_kind == "traces-off" {
                    <p class="notice">{t("learn-no-traces")}</p>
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
                <section class="learner-panel true-panel" aria-label={t("learn-true-label")}>
                    <h2 class="panel-title">{Text::new("learn-true-title").arg("reference", Text::new(r.kind.name())).render(lang)}</h2>
                    <TrueGrid grid={g.clone()} utility={r.utility.clone()} greedy={r.greedy.clone()} />
                    <p class="status">{t("learn-true-hint")}</p>
                </section>
            }
        });
    // A Q table loaded to compare with, and how learner 1's Q differs from it.
    let loaded_panel = l.loaded_q.as_ref().map(|loaded| {
        let file = Text::verbatim(loaded.name.clone());
        let compare = l.q_comparison().map(|c| {
            html! {
                <p class="status learn-q-compare" data-agree={c.agree.to_string()} data-open={c.open.to_string()}
                    data-max-diff={c.max_abs_diff.to_string()}>
                    {Text::new("learn-loaded-compare").arg("agree", c.agree).arg("open", c.open)
                        .arg("diff", fmt_num(lang, c.max_abs_diff, 3)).render(lang)}
                </p>
            }
        });
        html! {
            <section class="learner-panel loaded-panel" aria-label={Text::new("learn-loaded-title").arg("file", file.clone()).render(lang)}
                data-file={loaded.name.clone()}>
                <h2 class="panel-title">{Text::new("learn-loaded-title").arg("file", file.clone()).render(lang)}</h2>
                <div class="learn-grid loaded-grid">
                    <GridView grid={g.clone()} utility={loaded.utility.clone()} greedy={loaded.greedy.clone()} decimals={2}
                        q={l.show_q.then(|| loaded.q.clone())}
                        label={AttrValue::from(Text::new("learn-loaded-grid-label").arg("file", file).arg("name", g.name()).render(lang))} />
                </div>
                { for compare }
                <div class="buttons">
                    <button type="button" onclick={msg(LearnMsg::ClearLoadedQ)}>{t("learn-clear-loaded")}</button>
                </div>
            </section>
        }
    });
    // --- explain panels, the learned model, charts
    let explains = l.sessions.iter().enumerate().map(|(i, s)| {
        html! {
            <ExplainStep grid={g.clone()} title={Text::new("learn-learner-n").arg("n", i + 1).render(lang)} choice={s.settings.learner}
                record={s.last} traces={s.agent.config().traces.is_some()} truth={l.truth(i, lang)} />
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
            label: format!("{}: {}", i + 1, tr(lang, s.settings.learner.short())).into(),
            returns: Rc::new(s.agent.returns().to_vec()),
            rms: Rc::new(s.rms.clone()),
        })
        .collect();
    let reference = l
        .sessions
        .first()
        .and_then(|s| s.reference.as_ref())
        .map(|r| tr(lang, r.kind.name()))
        .unwrap_or_else(|| "U*".to_string());
    let (done, target) = (l.progress.done, l.progress.target);
    let run_ms = l.last_run.map(|r| format!("{:.1}", r.ms)).unwrap_or_default();
    let pending = l.pending_layout().map(|p| {
        html! {
            <div class="notice" role="status">
                {Text::new("learn-layout-changed").arg("name", p.name()).render(lang)}{" "}
                <button type="button" onclick={msg(LearnMsg::UseNewLayout)}>{t("learn-use-new-layout")}</button>
            </div>
        }
    });
    html! {
        // A wide grid (cliff walking) stacks the learners in presenter mode.
        <section class={classes!("learn", (g.cols() * 2 > g.rows() * 3).then_some("wide"))} aria-label={t("learn-label")}
            data-running={(!idle).to_string()}>
            <div class="learn-layout">
                <div class="learn-main">
                    if let Some(e) = &l.setup_error {
                        <div class="notice error" role="alert">{e.render(lang)}</div>
                    }
                    <NoticeView notice={l.notice.clone()} />
                    { for pending }
                    if l.settings_pending {
                        <div class="notice settings-pending" role="status">
                            {Text::new("learn-settings-pending")
                                .arg("settings", l.sessions.first().map(|s| s.settings.describe(lang)).unwrap_or_default())
                                .render(lang)}{" "}
                            <button type="button" onclick={msg(LearnMsg::Reset)}>{t("learn-settings-apply")}</button>
                        </div>
                    }
                    <div class={classes!("learn-boards", (l.sessions.len() + usize::from(truth_panel.is_some()) + usize::from(loaded_panel.is_some()) > 1).then_some("split"))}>
                        { for panels }
                        { for truth_panel }
                        { for loaded_panel }
                    </div>
                    <p class="hint drive-hint">{
                        if l.can_drive() {
                            t("learn-drive-hint")
                        } else {
                            t("learn-drive-refused")
                        }
                    }</p>
                    if l.can_drive() && idle {
                        // The arrow keys on the screen, for a touch screen.
                        <div class="drive-pad" role="group" aria-label={t("learn-drive-pad")}>
                            { for [(Action::Up, "learn-drive-up", "↑"), (Action::Left, "learn-drive-left", "←"),
                                   (Action::Down, "learn-drive-down", "↓"), (Action::Right, "learn-drive-right", "→")]
                                .into_iter().map(|(a, label, arrow)| html! {
                                    <button type="button" class={format!("drive-{}", a.name())} aria-label={t(label)}
                                        onclick={msg(LearnMsg::Drive(a))}>{arrow}</button>
                                }) }
                        </div>
                    }
                    <div class="below learn-below">
                        { for explains }
                        { for model_table }
                        <LearnCharts series={Rc::new(series)} reference={reference} />
                    </div>
                </div>
                <aside class="side learn-side">
                    <section class="stepper learn-run" aria-label={t("learn-training")}>
                        <div class="buttons">
                            <button type="button" onclick={msg(LearnMsg::Step)} disabled={!idle} aria-keyshortcuts="Space">{t("learn-step")}</button>
                            <button type="button" onclick={msg(LearnMsg::Episode)} disabled={!idle} aria-keyshortcuts="E">{t("learn-episode")}</button>
                            <button type="button" onclick={msg(LearnMsg::Run)} disabled={!idle} aria-keyshortcuts="Enter">{t("learn-run")}</button>
                            <button type="button" onclick={msg(LearnMsg::Stop)} disabled={idle} aria-keyshortcuts="Enter">{t("learn-stop")}</button>
                            <button type="button" onclick={msg(LearnMsg::Reset)} aria-keyshortcuts="R">{t("learn-reset")}</button>
                            <button type="button" class="help-button" aria-keyshortcuts="?"
                                onclick={let h = help_open.clone(); Callback::from(move |_| h.set(!*h))}>{t("learn-shortcuts")}</button>
                        </div>
                        <WholeField id="run-episodes" label={t("learn-run-episodes")} value={l.run_episodes as u64} min={1}
                            max={MAX_RUN_EPISODES} on_value={dispatch.reform(|v: u64| LearnMsg::SetRunEpisodes(v as usize))}
                            on_invalid={on_invalid.clone()} />
                        <div class="param progress-param">
                            <label for="train-progress">{t("learn-progress")}</label>
                            <progress id="train-progress" max={target.max(1).to_string()} value={done.to_string()}
                                data-done={done.to_string()} data-target={target.to_string()} data-run-ms={run_ms}
                                data-finished={(target > 0 && done >= target && !running).to_string()}></progress>
                            <output class="run-status" for="train-progress">{l.run_text().render(lang)}</output>
                        </div>
                        <NumberSlider id="learn-speed" label={t("learn-speed")} min={MIN_SPEED} max={MAX_SPEED}
                            step={1.0} value={l.speed} on_value={dispatch.reform(LearnMsg::SetSpeed)} on_invalid={on_invalid.clone()} />
                        <div class="toggles">
                            { toggle("show-q", "learn-show-q", l.show_q, LearnToggle::QValues) }
                            { toggle("show-true", "learn-show-true", show_true, LearnToggle::TrueValues) }
                            { toggle("show-visits", "learn-show-visits", l.show_visits, LearnToggle::Visits) }
                            { toggle("show-traces", "learn-show-traces", l.show_traces, LearnToggle::Traces) }
                            <label class="toggle"><input type="checkbox" id="compare" checked={l.second.is_some()} onchange={on_compare} />
                                {t("learn-compare")}</label>
                        </div>
                        if let Some(second) = l.second {
                            <div class="param">
                                <label for="second-learner">{t("learn-second")}</label>
                                <select id="second-learner" onchange={on_second}>
                                    { for LearnerChoice::ALL.iter().map(|&x| html! {
                                        <option value={x.id()} selected={x == second}>{t(x.label())}</option>
                                    }) }
                                </select>
                            </div>
                        }
                    </section>
                    <LearnerSettings settings={l.settings.clone()} on_change={dispatch.reform(LearnMsg::SetSettings)}
                        on_invalid={on_invalid} />
                    <QFiles lab={handle.clone()} />
                </aside>
            </div>
            if *help_open {
                <ShortcutsHelp rows={SHORTCUTS.iter().map(HelpRow::from).collect::<Vec<_>>()}
                    on_close={let h = help_open.clone(); Callback::from(move |()| h.set(false))} />
            }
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
    let lang = use_lang();
    html! {
        <div class="learn-grid true-grid">
            <GridView grid={props.grid.clone()} utility={props.utility.clone()} greedy={props.greedy.clone()} decimals={2}
                label={AttrValue::from(Text::new("learn-true-grid-label").arg("name", props.grid.name()).render(lang))} />
        </div>
    }
}

/// The Learn view in its own module (`src/bin/rl-lab-learn.rs`).
pub struct LearnModule;

impl crate::ui::guest::GuestView for LearnModule {
    type L = LearnLab;
    const TAB: crate::ui::Tab = crate::ui::Tab::Learn;
    fn start(_: &crate::view_module::Props) -> LearnLab {
        LearnLab::new()
    }
    fn view(
        lab: &LabHandle<LearnLab>,
        props: &crate::view_module::Props,
        _: &Callback<crate::view_module::ViewEvent>,
    ) -> Html {
        html! { <LearnView lab={lab.clone()} layout={props.layout.clone()} /> }
    }
}
