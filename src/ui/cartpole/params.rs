//! The physics parameters: a slider and a typed value for each number (the
//! typed twin is labelled "<label>, exact value"), selectors for the
//! integrator and the reward, "Reset to defaults", and the last rejected
//! edit as an alert.

use super::model::{shown, Field, Msg, FIELDS};
use crate::cartpole::{Integrator, Params, RewardMode};
use web_sys::{HtmlInputElement, HtmlSelectElement};
use yew::prelude::*;

#[derive(Properties, PartialEq)]
pub struct ParamsPanelProps {
    pub params: Params,
    pub error: Option<String>,
    pub on_msg: Callback<Msg>,
}

#[derive(Properties, PartialEq)]
struct SliderProps {
    field: Field,
    value: f64,
    on_msg: Callback<Msg>,
}

#[component]
fn CartpoleSlider(props: &SliderProps) -> Html {
    let spec = props.field.spec();
    let field = props.field;
    let on_input = {
        let on_msg = props.on_msg.clone();
        Callback::from(move |e: InputEvent| {
            let input: HtmlInputElement = e.target_unchecked_into();
            if let Ok(v) = input.value().parse::<f64>() {
                on_msg.emit(Msg::SetParam(field, v));
            }
        })
    };
    let on_change = {
        let on_msg = props.on_msg.clone();
        let current = shown(props.value);
        Callback::from(move |e: Event| {
            let input: HtmlInputElement = e.target_unchecked_into();
            let text = input.value();
            // The field shows the kept value again (the page re-renders the
            // same value, which would not reset what was typed).
            input.set_value(&current);
            match text.trim().parse::<f64>() {
                Ok(v) if v.is_finite() => on_msg.emit(Msg::SetParam(field, v)),
                _ => on_msg.emit(Msg::BadNumber(field, text)),
            }
        })
    };
    let value = shown(props.value);
    let position = props.value.clamp(spec.min, spec.max);
    html! {
        <div class="param">
            <label for={spec.id}>{spec.label}</label>
            <input type="range" id={spec.id} min={spec.min.to_string()} max={spec.max.to_string()}
                step={spec.step.to_string()} value={position.to_string()} aria-valuetext={value.clone()}
                data-value={value.clone()} oninput={on_input} />
            <input type="number" id={format!("{}-exact", spec.id)} class="exact"
                aria-label={format!("{}, exact value", spec.label)} step="any" value={value} onchange={on_change} />
        </div>
    }
}

#[component]
pub fn ParamsPanel(props: &ParamsPanelProps) -> Html {
    let p = props.params;
    let on_integrator = {
        let on_msg = props.on_msg.clone();
        Callback::from(move |e: Event| {
            let select: HtmlSelectElement = e.target_unchecked_into();
            on_msg.emit(Msg::SetIntegrator(match select.value().as_str() {
                "semi-implicit" => Integrator::SemiImplicitEuler,
                _ => Integrator::Euler,
            }));
        })
    };
    let on_reward = {
        let on_msg = props.on_msg.clone();
        Callback::from(move |e: Event| {
            let select: HtmlSelectElement = e.target_unchecked_into();
            on_msg.emit(Msg::SetReward(match select.value().as_str() {
                "boxes" => RewardMode::MinusOneOnFailure,
                _ => RewardMode::PlusOnePerStep,
            }));
        })
    };
    let reset = props.on_msg.reform(|_| Msg::ResetDefaults);
    html! {
        <section class="controls cp-params" aria-label="Physics parameters">
            <h2>{"Physics"}</h2>
            if let Some(e) = &props.error {
                <div class="notice error" role="alert">{e.clone()}</div>
            }
            { for FIELDS.iter().map(|s| html! {
                <CartpoleSlider field={s.field} value={s.field.get(&p)} on_msg={props.on_msg.clone()} />
            }) }
            <div class="param">
                <label for="cp-integrator">{"Integrator"}</label>
                <select id="cp-integrator" onchange={on_integrator}>
                    <option value="euler" selected={p.integrator == Integrator::Euler}>{"Euler (Gymnasium)"}</option>
                    <option value="semi-implicit" selected={p.integrator == Integrator::SemiImplicitEuler}>
                        {"semi-implicit Euler"}</option>
                </select>
            </div>
            <div class="param">
                <label for="cp-reward">{"Reward"}</label>
                <select id="cp-reward" onchange={on_reward}>
                    <option value="gymnasium" selected={p.reward == RewardMode::PlusOnePerStep}>
                        {"+1 per step (Gymnasium)"}</option>
                    <option value="boxes" selected={p.reward == RewardMode::MinusOneOnFailure}>
                        {"−1 on failure (BOXES)"}</option>
                </select>
            </div>
            <div class="buttons">
                <button type="button" onclick={reset}>{"Reset to defaults"}</button>
            </div>
        </section>
    }
}
