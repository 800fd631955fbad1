//! The Deep RL view's settings panel: the task and the learner, the
//! gridworld's input features, the seed, the episode limit and the stopping
//! rule, and the learner's hyper-parameters — each control with a visible
//! `<label>` from the catalogue. A typed value that is refused is reported
//! through the lab's notice and changes nothing.

use crate::deep::lab::DeepMsg;
use crate::deep::settings::{DeepField, DeepMethod, DeepSettings, DeepToggle, TaskKind};
use crate::deep::Features;
use crate::i18n::{tr, Text};
use crate::ui::hooks::use_lang;
use crate::ui::widgets::{NumberField, WholeField};
use web_sys::{HtmlInputElement, HtmlSelectElement};
use yew::prelude::*;

#[derive(Properties, PartialEq)]
pub struct SettingsPanelProps {
    pub settings: DeepSettings,
    /// The run belongs to other settings.
    pub stale: bool,
    pub on_msg: Callback<DeepMsg>,
}

/// The task, the learner and its hyper-parameters.
#[component]
pub fn SettingsPanel(props: &SettingsPanelProps) -> Html {
    let lang = use_lang();
    let s = &props.settings;
    let on_msg = &props.on_msg;
    let invalid = on_msg.reform(DeepMsg::Invalid);
    let on_task = on_msg.reform(|e: Event| {
        let select: HtmlSelectElement = e.target_unchecked_into();
        DeepMsg::SetTask(TaskKind::parse(&select.value()).unwrap_or(TaskKind::CartPole))
    });
    let on_method = on_msg.reform(|e: Event| {
        let select: HtmlSelectElement = e.target_unchecked_into();
        DeepMsg::SetMethod(DeepMethod::parse(&select.value()).unwrap_or(DeepMethod::Dqn))
    });
    let on_features = on_msg.reform(|e: Event| {
        let select: HtmlSelectElement = e.target_unchecked_into();
        DeepMsg::SetFeatures(if select.value() == "coordinates" {
            Features::Coordinates
        } else {
            Features::OneHot
        })
    });
    let toggle = |id: &'static str, label: &'static str, which: DeepToggle| {
        let cb = on_msg.reform(move |e: Event| {
            let input: HtmlInputElement = e.target_unchecked_into();
            DeepMsg::Toggle(which, input.checked())
        });
        html! {
            <label class="toggle" for={id}><input type="checkbox" id={id} checked={which.get(s)} onchange={cb} />
                {tr(lang, label)}</label>
        }
    };
    let fields: &[DeepField] = match s.method {
        DeepMethod::Dqn => &DeepField::DQN,
        DeepMethod::Reinforce => &DeepField::REINFORCE,
    };
    let field_views = fields.iter().filter(|f| {
        // The baseline's rate only with a baseline.
        **f != DeepField::BaselineRate || s.reinforce.baseline.is_some()
    });
    let field_views = field_views.map(|&f| {
        let id = format!("deep-{}", f.id());
        let label = tr(lang, f.label());
        let value = f.get(s);
        if f.whole() {
            let spec = f.spec();
            html! {
                <WholeField id={id} label={label} value={value.round().max(0.0) as u64} min={spec.min as u64}
                    max={spec.max as u64} on_value={on_msg.reform(move |v: u64| DeepMsg::Set(f, v as f64))}
                    on_invalid={invalid.clone()} />
            }
        } else {
            html! {
                <div class="param whole">
                    <NumberField id={id} label={label} value={value} spec={f.spec()}
                        on_value={on_msg.reform(move |v: f64| DeepMsg::Set(f, v))} on_invalid={invalid.clone()} />
                </div>
            }
        }
    });
    let grid = s.task == TaskKind::Gridworld;
    html! {
        <section class="controls deep-settings" aria-labelledby="deep-settings-title">
            <h2 id="deep-settings-title">{tr(lang, "deep-settings")}</h2>
            <div class="param">
                <label for="deep-task">{tr(lang, "deep-task")}</label>
                <select id="deep-task" onchange={on_task}>
                    { for TaskKind::ALL.iter().map(|&t| html! {
                        <option value={t.id()} selected={t == s.task}>{tr(lang, t.label())}</option>
                    }) }
                </select>
            </div>
            <div class="param">
                <label for="deep-method">{tr(lang, "deep-method")}</label>
                <select id="deep-method" onchange={on_method}>
                    { for DeepMethod::ALL.iter().map(|&m| html! {
                        <option value={m.id()} selected={m == s.method} disabled={!m.offered(s.task)}>{tr(lang, m.label())}</option>
                    }) }
                </select>
            </div>
            if grid {
                <div class="param">
                    <label for="deep-features">{tr(lang, "deep-features")}</label>
                    <select id="deep-features" onchange={on_features}>
                        <option value="one-hot" selected={s.features == Features::OneHot}>{tr(lang, "deep-features-one-hot")}</option>
                        <option value="coordinates" selected={s.features == Features::Coordinates}>{tr(lang, "deep-features-coordinates")}</option>
                    </select>
                </div>
                { toggle("deep-random-start", "deep-random-start", DeepToggle::RandomStart) }
            }
            <WholeField id="deep-seed" label={tr(lang, "deep-seed")} value={s.seed} min={0} max={u64::MAX}
                on_value={on_msg.reform(DeepMsg::SetSeed)} on_invalid={invalid.clone()} />
            <WholeField id="deep-limit" label={tr(lang, "deep-limit")} value={s.limit as u64} min={1} max={1_000_000}
                on_value={on_msg.reform(|n: u64| DeepMsg::SetLimit(n as usize))} on_invalid={invalid.clone()} />
            if !grid {
                { toggle("deep-stop-when-solved", if s.task == TaskKind::CartPole { "deep-stop-when-balanced" } else { "deep-stop-when-solved" }, DeepToggle::StopWhenSolved) }
            }
            <h3 class="deep-subhead">{Text::new("deep-hyper").arg("method", s.method.short()).render(lang)}</h3>
            <p class="hint deep-architecture">{Text::new("deep-architecture")
                .arg("layers", s.network().hidden.len())
                .arg("units", s.network().hidden.first().copied().unwrap_or(0))
                .render(lang)}</p>
            { for field_views }
            <div class="toggles">
                if s.method == DeepMethod::Dqn {
                    { toggle("deep-double", "deep-double", DeepToggle::Double) }
                    { toggle("deep-huber", "deep-huber", DeepToggle::Huber) }
                } else {
                    { toggle("deep-baseline", "deep-baseline", DeepToggle::Baseline) }
                    { toggle("deep-standardise", "deep-standardise", DeepToggle::Standardise) }
                }
            </div>
            if s.method == DeepMethod::Dqn {
                <p class="hint">{Text::new("deep-epsilon-note")
                    .num("start", s.dqn.epsilon.start, 2)
                    .num("end", s.dqn.epsilon.end, 2)
                    .arg("steps", s.dqn.epsilon.steps)
                    .render(lang)}</p>
            }
            if props.stale {
                <p class="notice" role="status">{tr(lang, "deep-settings-stale")}</p>
            }
            <div class="buttons">
                <button type="button" onclick={on_msg.reform(|_| DeepMsg::ResetSettings)}>{tr(lang, "deep-reset-settings")}</button>
            </div>
        </section>
    }
}
