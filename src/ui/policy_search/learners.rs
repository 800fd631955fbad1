//! The learners: which take part, the seed, the rollout budget and the
//! pace; Train, Stop, One rollout, One update, Reset; each learner's line;
//! the curves on one chart; the rollouts of one update drawn together; and
//! the motor primitive (basis functions and the hand's path).

use super::{colour_of, Canvases};
use crate::ball_in_cup::fields::{PsField, BUDGET_FIELD};
use crate::ball_in_cup::lab::{method_label, LearnerRun, PolicySearchLab, PolicySearchMsg, RunStatus, PACES};
use crate::ball_in_cup::SearchMethod;
use crate::i18n::{tr, Lang, Text};
use crate::ui::hooks::{use_lang, LabHandle};
use crate::ui::widgets::WholeField;
use web_sys::{HtmlInputElement, HtmlSelectElement};
use yew::prelude::*;

/// The lab, and the versions this part shows: it re-renders when a run,
/// the task or the shown rollout changes, not on every animation frame.
#[derive(Properties)]
pub struct LearnersProps {
    pub lab: LabHandle<PolicySearchLab>,
    pub canvases: Canvases,
    pub shows: LearnersShows,
}

/// What the learners' part shows, apart from the lab's version.
#[derive(Debug, Clone, PartialEq)]
pub struct LearnersShows {
    pub curve_version: u64,
    pub task_version: u64,
    pub shown: (crate::ball_in_cup::lab::Shown, Option<usize>),
    pub update_learner: SearchMethod,
    pub settings: crate::ball_in_cup::fields::Settings,
    pub pace: f64,
    pub methods: Vec<SearchMethod>,
    pub lang: Lang,
}

impl LearnersShows {
    pub fn of(m: &PolicySearchLab, lang: Lang) -> LearnersShows {
        LearnersShows {
            curve_version: m.curve_version,
            task_version: m.task_version,
            shown: (m.animation.shown.shown, m.animation.shown.rollout),
            update_learner: m.update_learner,
            settings: m.settings,
            pace: m.pace,
            methods: m.methods.clone(),
            lang,
        }
    }
}

impl PartialEq for LearnersProps {
    fn eq(&self, other: &Self) -> bool {
        std::rc::Rc::ptr_eq(&self.lab.shared(), &other.lab.shared())
            && self.canvases == other.canvases
            && self.shows == other.shows
    }
}

fn pace_text(lang: Lang, p: f64) -> String {
    if p == 0.0 {
        tr(lang, "ps-pace-fastest")
    } else {
        Text::new("ps-pace-rate").short("n", p).render(lang)
    }
}

#[component]
pub fn Learners(props: &LearnersProps) -> Html {
    let lang = use_lang();
    let on_msg = props.lab.dispatch.clone();
    let m = props.lab.borrow();
    let c = &props.canvases;
    let training = m.training();
    let on_update_learner = on_msg.reform(|e: Event| {
        let select: HtmlSelectElement = e.target_unchecked_into();
        PolicySearchMsg::SetUpdateLearner(SearchMethod::from_name(&select.value()).unwrap_or(SearchMethod::Power))
    });
    let with_runs: Vec<SearchMethod> = SearchMethod::ALL
        .into_iter()
        .filter(|x| m.methods.contains(x) || m.run(*x).is_some())
        .collect();
    html! {
        <section class="ps-learners" aria-label={tr(lang, "ps-learners")}>
            <h2>{tr(lang, "ps-learners")}</h2>
            <TrainFields seed={m.settings.seed} budget={m.settings.budget} pace={m.pace} methods={m.methods.clone()}
                on_msg={on_msg.clone()} />
            <div class="buttons ps-train-buttons">
                <button type="button" class="primary" disabled={training} onclick={on_msg.reform(|_| PolicySearchMsg::Train)}>
                    {tr(lang, "ps-train")}</button>
                <button type="button" disabled={!training} onclick={on_msg.reform(|_| PolicySearchMsg::Stop)}>{tr(lang, "ps-stop")}</button>
                <button type="button" onclick={on_msg.reform(|_| PolicySearchMsg::StepRollout)}>{tr(lang, "ps-step-rollout")}</button>
                <button type="button" onclick={on_msg.reform(|_| PolicySearchMsg::StepUpdate)}>{tr(lang, "ps-step-update")}</button>
                <button type="button" onclick={on_msg.reform(|_| PolicySearchMsg::Reset)}>{tr(lang, "ps-reset")}</button>
            </div>
            <p class="ps-status" role="status">{m.status().render(lang)}</p>
            if m.runs_stale() {
                <p class="hint">{tr(lang, "ps-stale")}</p>
            }
            <div class="ps-runs">
                { for m.runs.iter().map(|r| run_panel(&m, r, lang)) }
            </div>
            <canvas ref={c.curves.clone()} class="ps-curves" role="img" aria-label={m.curves_label().render(lang)}
                data-points={m.runs.iter().map(LearnerRun::rollouts).sum::<usize>().to_string()}></canvas>
            <p class="hint">{tr(lang, "ps-chart-hint")}</p>
            <div class="ps-pair">
                <section class="ps-update" aria-label={tr(lang, "ps-update-heading")}>
                    <h3>{tr(lang, "ps-update-heading")}</h3>
                    <div class="param">
                        <label for="ps-update-learner">{tr(lang, "ps-update-learner")}</label>
                        <select id="ps-update-learner" onchange={on_update_learner}>
                            { for with_runs.iter().map(|&x| html! {
                                <option value={x.name()} selected={x == m.update_learner}>{tr(lang, method_label(x))}</option>
                            }) }
                        </select>
                    </div>
                    <p class="ps-update-line">{m.update_label(m.update_learner).render(lang)}</p>
                    <canvas ref={c.update.clone()} class="ps-update-canvas" role="img"
                        aria-label={m.update_label(m.update_learner).render(lang)}></canvas>
                    <p class="hint">{tr(lang, "ps-update-hint")}</p>
                </section>
                <section class="ps-primitive" aria-label={tr(lang, "ps-primitive-heading")}>
                    <h3>{tr(lang, "ps-primitive-heading")}</h3>
                    <canvas ref={c.primitive.clone()} class="ps-primitive-canvas" role="img"
                        aria-label={Text::new("ps-primitive-label")
                            .arg("k", m.shown_task().shape().basis_count)
                            .arg("what", m.shown_name(&m.animation.shown))
                            .render(lang)}></canvas>
                    <p class="ps-legend">{tr(lang, "ps-primitive-legend")}</p>
                    <p class="hint">{tr(lang, "ps-primitive-hint")}</p>
                </section>
            </div>
        </section>
    }
}

fn run_panel(m: &PolicySearchLab, r: &LearnerRun, lang: Lang) -> Html {
    let method = r.method();
    let name = tr(lang, method_label(method));
    let opt = |v: Option<f64>| v.map(|x| format!("{x:.1}")).unwrap_or_default();
    let returns = if r.status == RunStatus::Training {
        String::new()
    } else {
        r.search
            .returns()
            .iter()
            .map(|j| j.to_string())
            .collect::<Vec<_>>()
            .join(",")
    };
    let progress_label = Text::new("ps-progress").arg("method", name.clone()).render(lang);
    let id = format!("ps-progress-{}", method.name());
    html! {
        <section class={classes!("ps-run", format!("ps-run-{}", method.name()))} aria-label={name.clone()}
            data-status={r.status.id()} data-rollouts={r.rollouts().to_string()} data-budget={r.budget.to_string()}
            data-updates={r.search.updates().to_string()}
            data-first-catch={r.search.first_catch().map(|k| k.to_string()).unwrap_or_default()}
            data-best-return={r.best_return().map(|j| j.to_string()).unwrap_or_default()}
            data-compute-ms={format!("{:.1}", r.compute_ms)}
            data-catch-compute-ms={opt(r.catch_compute_ms)} data-catch-wall-ms={opt(r.catch_wall_ms)}
            data-seed={r.search.seed().to_string()} data-returns={returns}>
            <h3><span class={classes!("swatch", format!("ps-swatch-{}", colour_of(method)))}></span>{name}</h3>
            <label for={id.clone()}>{progress_label}</label>
            <progress id={id} value={r.rollouts().to_string()} max={r.budget.max(1).to_string()}></progress>
            <p class="ps-run-line">{m.run_line(r).render(lang)}</p>
        </section>
    }
}

#[derive(Properties, PartialEq)]
pub struct TrainFieldsProps {
    pub seed: u64,
    pub budget: usize,
    pub pace: f64,
    pub methods: Vec<SearchMethod>,
    pub on_msg: Callback<PolicySearchMsg>,
}

/// Which learners, the seed, the budget and the pace: a component of its
/// own, re-rendered only when these change (a re-render puts the typed
/// fields' values back, which would undo typing during training).
#[component]
pub fn TrainFields(props: &TrainFieldsProps) -> Html {
    let lang = use_lang();
    let on_msg = props.on_msg.clone();
    let on_pace = on_msg.reform(|e: Event| {
        let select: HtmlSelectElement = e.target_unchecked_into();
        PolicySearchMsg::SetPace(select.value().parse().unwrap_or(0.0))
    });
    let checkbox = |method: SearchMethod| {
        let id = format!("ps-use-{}", method.name());
        let on = props.methods.contains(&method);
        let on_change = on_msg.reform(move |e: Event| {
            let input: HtmlInputElement = e.target_unchecked_into();
            PolicySearchMsg::SetLearner(method, input.checked())
        });
        html! {
            <label class="toggle" for={id.clone()}>
                <input type="checkbox" id={id} checked={on} onchange={on_change} />
                <span class={classes!("swatch", format!("ps-swatch-{}", colour_of(method)))}></span>
                {tr(lang, method_label(method))}
            </label>
        }
    };
    html! {
        <div class="ps-train-controls">
            <fieldset class="ps-methods">
                <legend>{tr(lang, "ps-learners-legend")}</legend>
                { for SearchMethod::ALL.into_iter().map(checkbox) }
            </fieldset>
            <WholeField id="ps-seed" label={tr(lang, "ps-seed")} value={props.seed} min={0} max={u64::MAX}
                on_value={on_msg.reform(PolicySearchMsg::SetSeed)} on_invalid={on_msg.reform(PolicySearchMsg::BadInput)} />
            // Any whole number reaches the lab, which refuses it in the user's words.
            <WholeField id={BUDGET_FIELD.id} label={tr(lang, BUDGET_FIELD.label)} value={props.budget as u64}
                min={0} max={u64::MAX}
                on_value={on_msg.reform(|n: u64| PolicySearchMsg::SetField(PsField::Budget, n as f64))}
                on_invalid={on_msg.reform(PolicySearchMsg::BadInput)} />
            <div class="param">
                <label for="ps-pace">{tr(lang, "ps-pace")}</label>
                <select id="ps-pace" onchange={on_pace}>
                    { for PACES.iter().map(|&p| html! {
                        <option value={p.to_string()} selected={p == props.pace}>{pace_text(lang, p)}</option>
                    }) }
                </select>
            </div>
        </div>
    }
}
