//! The Learn view's learner settings: the learner and its parameters, each
//! with a visible `<label>` (sliders with a typed twin, whole-number fields,
//! selects). A typed value that is not a number, or out of range, is
//! reported through `on_invalid` and changes nothing.

use crate::i18n::tr;
use crate::learn::settings::{ExploreKind, LearnerChoice, RateKind, Settings, TraceChoice};
use crate::ui::hooks::use_lang;
use crate::ui::widgets::{NumberSlider, WholeField};
use web_sys::{HtmlInputElement, HtmlSelectElement};
use yew::prelude::*;

#[derive(Properties, PartialEq)]
pub struct SettingsProps {
    pub settings: Settings,
    pub on_change: Callback<Settings>,
    pub on_invalid: Callback<crate::i18n::Text>,
}

fn select_cb<T: 'static>(
    s: &Settings,
    on_change: &Callback<Settings>,
    parse: impl Fn(&str) -> Option<T> + 'static,
    set: impl Fn(&mut Settings, T) + 'static,
) -> Callback<Event> {
    let (s, on_change) = (s.clone(), on_change.clone());
    Callback::from(move |e: Event| {
        let select: HtmlSelectElement = e.target_unchecked_into();
        if let Some(v) = parse(&select.value()) {
            let mut next = s.clone();
            set(&mut next, v);
            on_change.emit(next);
        }
    })
}

fn set_cb<T: 'static>(
    s: &Settings,
    on_change: &Callback<Settings>,
    set: impl Fn(&mut Settings, T) + 'static,
) -> Callback<T> {
    let (s, on_change) = (s.clone(), on_change.clone());
    Callback::from(move |v: T| {
        let mut next = s.clone();
        set(&mut next, v);
        on_change.emit(next);
    })
}

/// The learner and its parameters.
#[component]
pub fn LearnerSettings(props: &SettingsProps) -> Html {
    let s = &props.settings;
    let ch = &props.on_change;
    let inv = props.on_invalid.clone();
    let on_learner = select_cb(s, ch, LearnerChoice::parse, |s, c| *s = s.with_learner(c));
    let on_rate = select_cb(s, ch, RateKind::parse, |s, r| s.rate = r);
    let on_explore = select_cb(
        s,
        ch,
        |v| match v {
            "epsilon" => Some(ExploreKind::EpsilonGreedy),
            "function" => Some(ExploreKind::Function),
            _ => None,
        },
        |s, k| s.explore = k,
    );
    let on_traces = select_cb(s, ch, TraceChoice::parse, |s, t| s.traces = t);
    let on_random_start = {
        let (s, ch) = (s.clone(), ch.clone());
        Callback::from(move |e: Event| {
            let input: HtmlInputElement = e.target_unchecked_into();
            let mut next = s.clone();
            next.random_start = input.checked();
            ch.emit(next);
        })
    };
    let c = s.learner;
    let lang = use_lang();
    let t = |id: &str| tr(lang, id);
    html! {
        <section class="controls learn-settings" aria-label={t("learn-settings")}>
            <div class="param">
                <label for="learner">{t("learn-learner")}</label>
                <select id="learner" onchange={on_learner}>
                    { for LearnerChoice::ALL.iter().map(|&x| html! {
                        <option value={x.id()} selected={x == c}>{t(x.label())}</option>
                    }) }
                </select>
            </div>
            if c.uses_alpha() {
                <div class="param">
                    <label for="alpha-schedule">{t("learn-rate-schedule")}</label>
                    <select id="alpha-schedule" onchange={on_rate}>
                        { for RateKind::ALL.iter().map(|&r| html! {
                            <option value={r.id()} selected={r == s.rate}>{t(r.label())}</option>
                        }) }
                    </select>
                </div>
                if s.rate == RateKind::Constant {
                    <NumberSlider id="alpha" label={t("learn-alpha")} min={0.01} max={1.0} step={0.01} value={s.alpha}
                        on_value={set_cb(s, ch, |s, v| s.alpha = v)} on_invalid={inv.clone()} />
                }
                if s.rate == RateKind::Decay {
                    <NumberSlider id="alpha-c" label={t("learn-alpha-c")} min={1.0} max={500.0} step={1.0} value={s.c}
                        on_value={set_cb(s, ch, |s, v| s.c = v)} on_invalid={inv.clone()} />
                    <NumberSlider id="alpha-d" label={t("learn-alpha-d")} min={0.0} max={500.0} step={1.0} value={s.d}
                        on_value={set_cb(s, ch, |s, v| s.d = v)} on_invalid={inv.clone()} />
                }
            }
            if !c.passive() {
                <div class="param">
                    <label for="exploration">{t("learn-exploration")}</label>
                    <select id="exploration" onchange={on_explore}>
                        <option value="epsilon" selected={s.explore == ExploreKind::EpsilonGreedy}>{t("learn-epsilon-greedy")}</option>
                        <option value="function" selected={s.explore == ExploreKind::Function}>{t("learn-exploration-function")}</option>
                    </select>
                </div>
                if s.explore == ExploreKind::EpsilonGreedy {
                    <NumberSlider id="epsilon-start" label={t("learn-eps-start")} min={0.0} max={1.0} step={0.01} value={s.eps_start}
                        on_value={set_cb(s, ch, |s, v| s.eps_start = v)} on_invalid={inv.clone()} />
                    <NumberSlider id="epsilon-end" label={t("learn-eps-end")} min={0.0} max={1.0} step={0.01} value={s.eps_end}
                        on_value={set_cb(s, ch, |s, v| s.eps_end = v)} on_invalid={inv.clone()} />
                    <WholeField id="epsilon-decay" label={t("learn-eps-decay")} value={s.eps_episodes as u64} min={0}
                        max={1_000_000} on_value={set_cb(s, ch, |s, v: u64| s.eps_episodes = v as usize)} on_invalid={inv.clone()} />
                } else {
                    <NumberSlider id="r-plus" label={t("learn-r-plus")} min={-10.0} max={10.0} step={0.1} value={s.r_plus}
                        on_value={set_cb(s, ch, |s, v| s.r_plus = v)} on_invalid={inv.clone()} />
                    <NumberSlider id="n-e" label={t("learn-n-e")} min={0.0} max={50.0} step={1.0} value={s.n_e as f64}
                        on_value={set_cb(s, ch, |s, v: f64| s.n_e = v.round().max(0.0) as u64)} on_invalid={inv.clone()} />
                }
            }
            if c.supports_traces() {
                <div class="param">
                    <label for="traces">{t("learn-traces")}</label>
                    <select id="traces" onchange={on_traces}>
                        { for TraceChoice::ALL.iter().map(|&x| html! {
                            <option value={x.id()} selected={x == s.traces}>{t(x.label())}</option>
                        }) }
                    </select>
                </div>
                if s.traces != TraceChoice::Off {
                    <NumberSlider id="lambda" label={t("learn-lambda")} min={0.0} max={1.0} step={0.01} value={s.lambda}
                        on_value={set_cb(s, ch, |s, v| s.lambda = v)} on_invalid={inv.clone()} />
                }
            }
            if c == LearnerChoice::DynaQ {
                <NumberSlider id="planning" label={t("learn-planning")} min={0.0} max={100.0} step={1.0}
                    value={s.planning as f64} on_value={set_cb(s, ch, |s, v: f64| s.planning = v.round().max(0.0) as usize)}
                    on_invalid={inv.clone()} />
            }
            <WholeField id="step-cap" label={t("learn-step-cap")} value={s.step_cap as u64} min={1} max={1_000_000}
                on_value={set_cb(s, ch, |s, v: u64| s.step_cap = v as usize)} on_invalid={inv.clone()} />
            <WholeField id="seed" label={t("learn-seed")} value={s.seed} min={0} max={u64::MAX}
                on_value={set_cb(s, ch, |s, v| s.seed = v)} on_invalid={inv.clone()} />
            <label class="toggle"><input type="checkbox" id="random-start" checked={s.random_start} onchange={on_random_start} />
                {t("learn-random-start")}</label>
        </section>
    }
}
