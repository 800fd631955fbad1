//! Behaviour cloning and inverse RL side by side on the same layout: the
//! clone's arrows (cells no demonstration passed hatched: it has no action
//! there), π̂ on the inferred reward R̂, and the truth — π* on the layout's
//! own reward R — both rewards normalised; "run the clone and π̂" from the
//! start cell, animated; the inverse-RL controls and how well π̂ does under
//! the true reward.

use super::board::{Board, Layer};
use super::{action_names, cached, cell_labels, greedy_from, no_arrows, value_labels};
use crate::demos::lab::{features_label, method_label, DemosLab, DemosMsg, MAX_SPEED, MIN_SPEED};
use crate::i18n::{tr, Text};
use crate::irl::{FeatureSet, IrlMethod, Progress};
use crate::ui::draw::demos::{CLONE_COLOUR, PLANNED_COLOUR};
use crate::ui::hooks::{use_lang, LabHandle};
use crate::ui::widgets::NumberSlider;
use std::rc::Rc;
use web_sys::HtmlSelectElement;
use yew::prelude::*;

#[derive(Properties, PartialEq)]
pub struct CompareProps {
    pub lab: LabHandle<DemosLab>,
}

/// The progress of a run as a data attribute.
pub fn progress_id(p: Progress) -> &'static str {
    match p {
        Progress::Running => "running",
        Progress::Converged => "converged",
        Progress::IterationCap => "iteration_cap",
        Progress::Stalled => "stalled",
    }
}

#[component]
pub fn CompareSection(props: &CompareProps) -> Html {
    let lang = use_lang();
    let handle = &props.lab;
    let dispatch = handle.dispatch.clone();
    let lab = handle.borrow();
    let Some(g) = lab.grid().cloned() else { return html! {} };
    let n = g.cells().len();
    let msg = |m: DemosMsg| {
        let d = dispatch.clone();
        Callback::from(move |_: MouseEvent| d.emit(m.clone()))
    };
    let on_invalid = dispatch.reform(DemosMsg::Invalid);
    let move_start = dispatch.reform(DemosMsg::MoveStart);
    let counts = lab.counts().clone();
    let start = lab.start();
    let walks = lab.walks.clone();
    // --- behaviour cloning
    let bc = lab.clone_policy();
    let seen = |i: usize| bc.is_some_and(|c| c.seen(i));
    let steps: Rc<Vec<f64>> = Rc::new((0..n).map(|i| counts.steps_in(i) as f64).collect());
    let bc_greedy = Rc::new(greedy_from(
        (0..n).map(|i| bc.map(|c| c.ties(i).to_vec()).unwrap_or_default()),
    ));
    let unseen: Rc<Vec<bool>> = Rc::new((0..n).map(|i| g.cells()[i].is_open() && !seen(i)).collect());
    let bc_layer = Rc::new(Layer {
        walk: walks.as_ref().map(|w| w.visible(&w.clone)).unwrap_or_default(),
        walk_colour: CLONE_COLOUR,
        terminals: true,
        start: Some(start),
        unseen: unseen.clone(),
        ..Layer::default()
    });
    let version = lab.demos_version;
    let bc_labels = cached("bc", lang, version, || {
        cell_labels(lang, version, &g, |i, name| match bc.filter(|c| c.seen(i)) {
            Some(c) => Text::new("demos-cell-bc")
                .arg("cell", name)
                .arg("steps", counts.steps_in(i))
                .arg("action", action_names(lang, c.ties(i)))
                .render(lang),
            None => Text::new("demos-cell-unseen").arg("cell", name).render(lang),
        })
    });
    let bc_data = Rc::new(vec![(
        "data-seen",
        (0..n)
            .map(|i| {
                if g.cells()[i].is_open() {
                    seen(i).to_string()
                } else {
                    String::new()
                }
            })
            .collect::<Vec<String>>(),
    )]);
    // --- inverse RL's plan
    let reward = lab.irl().filter(|r| r.iterations() > 0).map(|r| r.reward());
    let shown: Vec<f64> = lab
        .reward_shown()
        .map(|v| v.into_iter().map(|x| x.unwrap_or(0.0)).collect())
        .unwrap_or_else(|| vec![0.0; n]);
    let planned_greedy = match lab.planned() {
        Some(p) => Rc::new(greedy_from(p.ties.iter().enumerate().map(|(i, t)| {
            if g.cells()[i].is_open() {
                t.clone()
            } else {
                Vec::new()
            }
        }))),
        None => Rc::new(no_arrows(n)),
    };
    let plan_layer = Rc::new(Layer {
        walk: walks
            .as_ref()
            .and_then(|w| w.planned.as_ref().map(|p| w.visible(p)))
            .unwrap_or_default(),
        walk_colour: PLANNED_COLOUR,
        start: Some(start),
        ..Layer::default()
    });
    let plan_labels = value_labels(
        lang,
        version,
        &g,
        "demos-what-reward-inferred",
        &shown,
        &planned_greedy.ties,
    );
    let plan_data = Rc::new(vec![
        (
            "data-reward-normalised",
            shown.iter().map(|v| v.to_string()).collect::<Vec<String>>(),
        ),
        (
            "data-reward",
            (0..n)
                .map(|i| reward.as_ref().map(|r| r[i].to_string()).unwrap_or_default())
                .collect(),
        ),
    ]);
    // --- the truth
    let truth: Vec<f64> = lab.true_reward_shown().into_iter().map(|x| x.unwrap_or(0.0)).collect();
    let optimal = lab.optimal().clone();
    let truth_labels = cached("truth", lang, version, || {
        value_labels(lang, version, &g, "demos-what-reward-true", &truth, &optimal.ties)
    });
    let truth_layer = Rc::new(Layer {
        start: Some(start),
        ..Layer::default()
    });
    let truth_data = Rc::new(vec![(
        "data-reward",
        lab.true_reward().iter().map(|v| v.to_string()).collect::<Vec<String>>(),
    )]);
    // --- controls
    let on_method = dispatch.reform(|e: Event| {
        let select: HtmlSelectElement = e.target_unchecked_into();
        DemosMsg::SetMethod(IrlMethod::parse(&select.value()).unwrap_or_default())
    });
    let on_features = dispatch.reform(|e: Event| {
        let select: HtmlSelectElement = e.target_unchecked_into();
        DemosMsg::SetFeatures(FeatureSet::parse(&select.value()).unwrap_or_default())
    });
    let running = lab.irl_running();
    let walking = lab.walking();
    let run = lab.irl();
    let method = lab.irl_config.method;
    let iterations = run.map_or(0, |r| r.iterations());
    let progress = run.map_or("none", |r| progress_id(r.progress()));
    let objective = run
        .and_then(|r| r.history().last())
        .map(|i| i.objective.to_string())
        .unwrap_or_default();
    let log_likelihood = run
        .and_then(|r| r.history().last())
        .and_then(|i| i.log_likelihood)
        .map(|l| l.to_string())
        .unwrap_or_default();
    let ms = |v: Option<f64>| v.map(|v| format!("{v:.3}")).unwrap_or_default();
    let comparison = lab.comparison().copied();
    let name = Text::verbatim(g.name());
    let layout_key = format!("{}", lab.planned().is_some());
    let walk_lines = [lab.walk_status(false), lab.walk_status(true)];
    html! {
        <section class="demos-compare" aria-labelledby="demos-compare-title">
            <h2 id="demos-compare-title">{tr(lang, "demos-compare-title")}</h2>
            <div class="demos-toolbar">
                <div class="demos-irl-controls" role="group" aria-label={tr(lang, "demos-irl-group")}
                    data-method={method.name()} data-features={lab.irl_config.features.name()}
                    data-iterations={iterations.to_string()} data-progress={progress} data-objective={objective} data-log-likelihood={log_likelihood}
                    data-running={running.to_string()} data-iteration-ms={ms(lab.iteration_ms)} data-plan-ms={ms(lab.plan_ms)}
                    data-run-ms={ms(lab.last_run.map(|r| r.ms))} data-run-work-ms={ms(lab.last_run.map(|r| r.work_ms))}
                    data-run-iterations={lab.last_run.map(|r| r.iterations.to_string()).unwrap_or_default()}
                    data-value={comparison.and_then(|c| c.value).map(|v| v.to_string()).unwrap_or_default()}
                    data-optimal={comparison.map(|c| c.optimal.to_string()).unwrap_or_default()}>
                    <div class="param">
                        <label for="demos-method">{tr(lang, "demos-method-label")}</label>
                        <select id="demos-method" onchange={on_method} disabled={running}>
                            { for IrlMethod::ALL.iter().map(|&m| html! {
                                <option value={m.name()} selected={m == method}>{tr(lang, method_label(m))}</option>
                            }) }
                        </select>
                    </div>
                    <div class="param">
                        <label for="demos-features">{tr(lang, "demos-features-label")}</label>
                        <select id="demos-features" onchange={on_features} disabled={running}>
                            { for FeatureSet::ALL.iter().map(|&f| html! {
                                <option value={f.name()} selected={f == lab.irl_config.features}>{tr(lang, features_label(f))}</option>
                            }) }
                        </select>
                    </div>
                    <div class="buttons">
                        <button type="button" class="primary" onclick={msg(DemosMsg::IrlStep)} disabled={running}>{tr(lang, "demos-irl-step")}</button>
                        <button type="button" onclick={msg(DemosMsg::IrlRun)} disabled={running}>{tr(lang, "demos-irl-run")}</button>
                        <button type="button" onclick={msg(DemosMsg::IrlStop)} disabled={!running}>{tr(lang, "demos-irl-stop")}</button>
                        <button type="button" onclick={msg(DemosMsg::IrlReset)} disabled={run.is_none()}>{tr(lang, "demos-irl-reset")}</button>
                    </div>
                    <p class="status demos-irl-status" role="status">{lab.irl_status().render(lang)}</p>
                    if let Some(t) = lab.run_text() {
                        <p class="status demos-irl-ran">{t.render(lang)}</p>
                    }
                </div>
                <div class="demos-walk-controls" role="group" aria-label={tr(lang, "demos-walk-group")}
                    data-walking={walking.to_string()}
                    data-clone-end={walks.as_ref().map(|w| end_id(&w.clone.end)).unwrap_or_default()}
                    data-planned-end={walks.as_ref().and_then(|w| w.planned.as_ref()).map(|p| end_id(&p.end)).unwrap_or_default()}>
                    <div class="buttons">
                        <button type="button" class="primary" onclick={msg(DemosMsg::Walk)}>{tr(lang, "demos-walk")}</button>
                        <button type="button" onclick={msg(DemosMsg::StopWalk)} disabled={!walking}>{tr(lang, "demos-stop-walk")}</button>
                    </div>
                    <NumberSlider id="demos-speed" label={tr(lang, "demos-speed")} min={MIN_SPEED} max={MAX_SPEED} step={1.0}
                        value={lab.speed} on_value={dispatch.reform(DemosMsg::SetSpeed)} on_invalid={on_invalid} />
                    <p class="hint">{tr(lang, "demos-walk-hint")}</p>
                </div>
            </div>
            <div class="demos-boards">
                <section class="demos-board demos-bc" aria-labelledby="demos-bc-title">
                    <h3 id="demos-bc-title">{tr(lang, "demos-bc-title")}</h3>
                    <Board grid={g.clone()} utility={steps} greedy={bc_greedy} decimals={0}
                        label={AttrValue::from(Text::new("demos-bc-label").arg("name", name.clone()).render(lang))}
                        cell_labels={bc_labels} cell_data={bc_data} layer={Some(bc_layer)} on_select={move_start.clone()}
                        layout={layout_key.clone()} />
                    <p class="hint">{tr(lang, "demos-bc-legend")}</p>
                    if let Some(t) = &walk_lines[0] {
                        <p class="status demos-clone-status" role="status">{t.render(lang)}</p>
                    }
                </section>
                <section class="demos-board demos-plan" aria-labelledby="demos-plan-title">
                    <h3 id="demos-plan-title">{tr(lang, "demos-plan-title")}</h3>
                    <Board grid={g.clone()} utility={Rc::new(shown)} greedy={planned_greedy} decimals={2}
                        label={AttrValue::from(Text::new("demos-plan-label").arg("name", name.clone()).render(lang))}
                        cell_labels={plan_labels} cell_data={plan_data} layer={Some(plan_layer)} on_select={move_start.clone()}
                        layout={layout_key.clone()} />
                    if lab.planned().is_none() {
                        <p class="hint">{tr(lang, "demos-plan-empty")}</p>
                    }
                    if let Some(t) = &walk_lines[1] {
                        <p class="status demos-planned-status" role="status">{t.render(lang)}</p>
                    }
                </section>
                <section class="demos-board demos-truth" aria-labelledby="demos-truth-title">
                    <h3 id="demos-truth-title">{tr(lang, "demos-truth-title")}</h3>
                    <Board grid={g.clone()} utility={Rc::new(truth)} greedy={optimal} decimals={2}
                        label={AttrValue::from(Text::new("demos-truth-label").arg("name", name).render(lang))}
                        cell_labels={truth_labels} cell_data={truth_data} layer={Some(truth_layer)} on_select={move_start}
                        layout={layout_key} />
                </section>
            </div>
            if let Some(t) = lab.value_status() {
                <p class="status demos-value" role="status">{t.render(lang)}</p>
            }
            <p class="hint demos-identifiable">{tr(lang, "demos-identifiable")}</p>
        </section>
    }
}

/// How a walk ended, as a data attribute.
fn end_id(end: &crate::demos::CloneEnd) -> String {
    match end {
        crate::demos::CloneEnd::Terminal { at } => format!("terminal {},{}", at.0, at.1),
        crate::demos::CloneEnd::StepCap => "step_cap".into(),
        crate::demos::CloneEnd::Unseen { at, .. } => format!("unseen {},{}", at.0, at.1),
    }
}
