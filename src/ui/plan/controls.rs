//! The parameter controls: layout picker, sliders with typed entry for γ,
//! noise and living reward, selectors for noise model, reward convention
//! and display precision. Each slider is an `<input type="range">` with a
//! visible `<label>`; its typed twin is labelled "<name>, exact value".

use crate::gridworld::{presets, NoiseModel, Params, RewardConvention};
use crate::i18n::tr;
use crate::number::NumberSpec;
use crate::plan::PlanMsg;
use crate::ui::hooks::use_lang;
use crate::ui::widgets::slider::Scale;
use crate::ui::widgets::NumberSlider;
use web_sys::HtmlSelectElement;
use yew::prelude::*;

#[derive(Properties, PartialEq)]
pub struct ControlsProps {
    pub preset: String,
    pub params: Params,
    pub max_noise: f64,
    pub decimals: usize,
    pub on_msg: Callback<PlanMsg>,
}

/// Any finite typed value goes to the layout, which says why a value is out of range.
const ANY: NumberSpec = NumberSpec::range(f64::MIN, f64::MAX);

#[component]
pub fn Controls(props: &ControlsProps) -> Html {
    let act = props.on_msg.clone();
    let p = props.params;
    let on_preset = {
        let act = act.clone();
        Callback::from(move |e: Event| {
            let select: HtmlSelectElement = e.target_unchecked_into();
            act.emit(PlanMsg::SelectPreset(select.value()));
        })
    };
    let on_noise_model = {
        let act = act.clone();
        Callback::from(move |e: Event| {
            let select: HtmlSelectElement = e.target_unchecked_into();
            if let Some(m) = NoiseModel::parse(&select.value()) {
                act.emit(PlanMsg::SetNoiseModel(m));
            }
        })
    };
    let on_convention = {
        let act = act.clone();
        Callback::from(move |e: Event| {
            let select: HtmlSelectElement = e.target_unchecked_into();
            if let Some(c) = RewardConvention::parse(&select.value()) {
                act.emit(PlanMsg::SetConvention(c));
            }
        })
    };
    let on_decimals = {
        let act = act.clone();
        Callback::from(move |e: Event| {
            let select: HtmlSelectElement = e.target_unchecked_into();
            if let Ok(d) = select.value().parse() {
                act.emit(PlanMsg::SetDecimals(d));
            }
        })
    };
    let invalid = act.reform(PlanMsg::Invalid);
    let lang = use_lang();
    let t = |id: &str| tr(lang, id);
    html! {
        <section class="controls" aria-label={t("plan-parameters")}>
            <div class="param">
                <label for="layout">{t("plan-layout")}</label>
                <select id="layout" onchange={on_preset}>
                    if props.preset.is_empty() { <option value="" selected=true>{t("plan-layout-custom")}</option> }
                    { for presets::PRESETS.iter().map(|pr| {
                        html! { <option value={pr.id} selected={pr.id == props.preset}>{tr(lang, &pr.title_id())}</option> }
                    }) }
                </select>
            </div>
            <NumberSlider id="discount" label={t("plan-discount")} min={0.0} max={1.0} step={0.01}
                value={p.discount} spec={ANY} on_value={act.reform(PlanMsg::SetDiscount)} on_invalid={invalid.clone()} />
            <NumberSlider id="noise" label={t("plan-noise")} min={0.0} max={props.max_noise} step={0.01}
                value={p.noise} spec={ANY} on_value={act.reform(PlanMsg::SetNoise)} on_invalid={invalid.clone()} />
            <NumberSlider id="living-reward" label={t("plan-living-reward")} min={-100.0} max={100.0} step={1.0}
                scale={Scale::Cubic} value={p.living_reward} spec={ANY}
                on_value={act.reform(PlanMsg::SetLivingReward)} on_invalid={invalid} />
            <div class="param secondary">
                <label for="noise-model">{t("plan-noise-model")}</label>
                <select id="noise-model" onchange={on_noise_model}>
                    { for NoiseModel::ALL.iter().map(|m| html! {
                        <option value={m.name()} selected={*m == p.noise_model}>{t(noise_model_text(*m))}</option>
                    }) }
                </select>
            </div>
            <div class="param secondary">
                <label for="convention">{t("plan-convention")}</label>
                <select id="convention" onchange={on_convention}>
                    { for RewardConvention::ALL.iter().map(|c| html! {
                        <option value={c.name()} selected={*c == p.convention}>{t(convention_text(*c))}</option>
                    }) }
                </select>
            </div>
            <div class="param secondary">
                <label for="decimals">{t("plan-decimals")}</label>
                <select id="decimals" onchange={on_decimals}>
                    { for (0..=4usize).map(|d| html! {
                        <option value={d.to_string()} selected={d == props.decimals}>{d.to_string()}</option>
                    }) }
                </select>
            </div>
        </section>
    }
}

/// The catalogue id of a noise model's name.
pub fn noise_model_text(m: NoiseModel) -> &'static str {
    match m {
        NoiseModel::Perpendicular => "noise-model-perpendicular",
        NoiseModel::Stay => "noise-model-stay",
        NoiseModel::Adjacent => "noise-model-adjacent",
    }
}

/// The catalogue id of a reward convention's name.
pub fn convention_text(c: RewardConvention) -> &'static str {
    match c {
        RewardConvention::State => "convention-state",
        RewardConvention::Transition => "convention-transition",
    }
}
