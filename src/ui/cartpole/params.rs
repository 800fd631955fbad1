//! The physics parameters: a slider and a typed value for each number (the
//! typed twin is labelled "<label>, exact value"), selectors for the
//! integrator and the reward, "Reset to defaults", and the last rejected
//! edit as an alert.

use crate::cartpole::fields::FIELDS;
use crate::cartpole::lab::CartpoleMsg;
use crate::cartpole::{Integrator, Params, RewardMode};
use crate::i18n::{tr, Text};
use crate::ui::hooks::use_lang;
use crate::ui::widgets::NumberSlider;
use web_sys::HtmlSelectElement;
use yew::prelude::*;

#[derive(Properties, PartialEq)]
pub struct ParamsPanelProps {
    pub params: Params,
    pub error: Option<Text>,
    pub on_msg: Callback<CartpoleMsg>,
}

#[component]
pub fn ParamsPanel(props: &ParamsPanelProps) -> Html {
    let p = props.params;
    let on_integrator = {
        let on_msg = props.on_msg.clone();
        Callback::from(move |e: Event| {
            let select: HtmlSelectElement = e.target_unchecked_into();
            on_msg.emit(CartpoleMsg::SetIntegrator(match select.value().as_str() {
                "semi-implicit" => Integrator::SemiImplicitEuler,
                _ => Integrator::Euler,
            }));
        })
    };
    let on_reward = {
        let on_msg = props.on_msg.clone();
        Callback::from(move |e: Event| {
            let select: HtmlSelectElement = e.target_unchecked_into();
            on_msg.emit(CartpoleMsg::SetReward(match select.value().as_str() {
                "boxes" => RewardMode::MinusOneOnFailure,
                _ => RewardMode::PlusOnePerStep,
            }));
        })
    };
    let reset = props.on_msg.reform(|_| CartpoleMsg::ResetDefaults);
    let lang = use_lang();
    let t = |id: &str| tr(lang, id);
    html! {
        <section class="controls cp-params" aria-label={t("cp-params")}>
            <h2>{t("cp-physics")}</h2>
            if let Some(e) = &props.error {
                <div class="notice error" role="alert">{e.render(lang)}</div>
            }
            { for FIELDS.iter().map(|s| {
                let field = s.field;
                html! {
                    <NumberSlider id={s.id} label={t(s.label)} min={s.min} max={s.max} step={s.step}
                        value={field.get(&p)} spec={s.typed}
                        on_value={props.on_msg.reform(move |v| CartpoleMsg::SetParam(field, v))}
                        on_invalid={props.on_msg.reform(CartpoleMsg::Invalid)} />
                }
            }) }
            <div class="param">
                <label for="cp-integrator">{t("cp-integrator")}</label>
                <select id="cp-integrator" onchange={on_integrator}>
                    <option value="euler" selected={p.integrator == Integrator::Euler}>{t("cp-integrator-euler")}</option>
                    <option value="semi-implicit" selected={p.integrator == Integrator::SemiImplicitEuler}>
                        {t("cp-integrator-semi-implicit")}</option>
                </select>
            </div>
            <div class="param">
                <label for="cp-reward">{t("cp-reward")}</label>
                <select id="cp-reward" onchange={on_reward}>
                    <option value="gymnasium" selected={p.reward == RewardMode::PlusOnePerStep}>
                        {t("cp-reward-step")}</option>
                    <option value="boxes" selected={p.reward == RewardMode::MinusOneOnFailure}>
                        {t("cp-reward-failure")}</option>
                </select>
            </div>
            <div class="buttons">
                <button type="button" onclick={reset}>{t("cp-reset-defaults")}</button>
            </div>
        </section>
    }
}
