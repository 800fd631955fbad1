//! The parameter controls: layout picker, sliders with typed entry for γ,
//! noise and living reward, selectors for noise model, reward convention
//! and display precision. Each slider is an `<input type="range">` with a
//! visible `<label>`; its typed twin is labelled "<name>, exact value".

use crate::gridworld::{presets, NoiseModel, Params, RewardConvention};
use crate::ui::app::Action;
use web_sys::{HtmlInputElement, HtmlSelectElement};
use yew::prelude::*;

/// Living-reward slider: position p ∈ [−100, 100] maps to 10 · sign(p) · (|p|/100)³,
/// so steps are fine near 0 (p = 16 ≈ −0.04) and coarse near ±10.
pub fn living_from_slider(p: f64) -> f64 {
    let v = 10.0 * p.signum() * (p.abs() / 100.0).powi(3);
    let step = if v.abs() < 1.0 { 0.01 } else { 0.1 };
    (v / step).round() * step
}

pub fn living_to_slider(v: f64) -> f64 {
    (100.0 * v.signum() * (v.abs().min(10.0) / 10.0).cbrt()).round()
}

#[derive(Properties, PartialEq)]
pub struct ControlsProps {
    pub preset: String,
    pub params: Params,
    pub max_noise: f64,
    pub decimals: usize,
    pub on_action: Callback<Action>,
}

#[derive(Properties, PartialEq)]
struct SliderProps {
    id: AttrValue,
    label: AttrValue,
    /// Slider position bounds and step.
    min: f64,
    max: f64,
    step: f64,
    /// The slider position.
    position: f64,
    /// The parameter's value (shown and typed).
    value: f64,
    /// The position maps to the value through [`living_from_slider`].
    #[prop_or(false)]
    cubic: bool,
    on_value: Callback<f64>,
    on_invalid: Callback<String>,
}

#[component]
fn ParamSlider(props: &SliderProps) -> Html {
    let on_input = {
        let on_value = props.on_value.clone();
        let cubic = props.cubic;
        Callback::from(move |e: InputEvent| {
            let input: HtmlInputElement = e.target_unchecked_into();
            if let Ok(p) = input.value().parse::<f64>() {
                on_value.emit(if cubic { living_from_slider(p) } else { p });
            }
        })
    };
    let on_change = {
        let on_value = props.on_value.clone();
        let on_invalid = props.on_invalid.clone();
        let label = props.label.clone();
        Callback::from(move |e: Event| {
            let input: HtmlInputElement = e.target_unchecked_into();
            let text = input.value();
            match text.trim().parse::<f64>() {
                Ok(v) if v.is_finite() => on_value.emit(v),
                _ => on_invalid.emit(format!("{label}: `{text}` is not a number")),
            }
        })
    };
    let shown = format!("{}", (props.value * 1e6).round() / 1e6);
    let number_id = format!("{}-exact", props.id);
    html! {
        <div class="param">
            <label for={props.id.clone()}>{props.label.clone()}</label>
            <input type="range" id={props.id.clone()} min={props.min.to_string()} max={props.max.to_string()}
                step={props.step.to_string()} value={props.position.to_string()} aria-valuetext={shown.clone()}
                oninput={on_input} />
            <input type="number" id={number_id} class="exact" aria-label={format!("{}, exact value", props.label)}
                step="any" value={shown} onchange={on_change} />
        </div>
    }
}

#[component]
pub fn Controls(props: &ControlsProps) -> Html {
    let act = props.on_action.clone();
    let p = props.params;
    let on_preset = {
        let act = act.clone();
        Callback::from(move |e: Event| {
            let select: HtmlSelectElement = e.target_unchecked_into();
            act.emit(Action::SelectPreset(select.value()));
        })
    };
    let on_noise_model = {
        let act = act.clone();
        Callback::from(move |e: Event| {
            let select: HtmlSelectElement = e.target_unchecked_into();
            if let Some(m) = NoiseModel::parse(&select.value()) {
                act.emit(Action::SetNoiseModel(m));
            }
        })
    };
    let on_convention = {
        let act = act.clone();
        Callback::from(move |e: Event| {
            let select: HtmlSelectElement = e.target_unchecked_into();
            if let Some(c) = RewardConvention::parse(&select.value()) {
                act.emit(Action::SetConvention(c));
            }
        })
    };
    let on_decimals = {
        let act = act.clone();
        Callback::from(move |e: Event| {
            let select: HtmlSelectElement = e.target_unchecked_into();
            if let Ok(d) = select.value().parse() {
                act.emit(Action::SetDecimals(d));
            }
        })
    };
    let invalid = act.reform(Action::Invalid);
    html! {
        <section class="controls" aria-label="Parameters">
            <div class="param">
                <label for="layout">{"Layout"}</label>
                <select id="layout" onchange={on_preset}>
                    if props.preset.is_empty() { <option value="" selected=true>{"Custom"}</option> }
                    { for presets::PRESETS.iter().map(|pr| {
                        html! { <option value={pr.id} selected={pr.id == props.preset}>{pr.name()}</option> }
                    }) }
                </select>
            </div>
            <ParamSlider id="discount" label="Discount γ" min={0.0} max={1.0} step={0.01} position={p.discount}
                value={p.discount} on_value={act.reform(Action::SetDiscount)} on_invalid={invalid.clone()} />
            <ParamSlider id="noise" label="Noise" min={0.0} max={props.max_noise} step={0.01} position={p.noise}
                value={p.noise} on_value={act.reform(Action::SetNoise)} on_invalid={invalid.clone()} />
            <ParamSlider id="living-reward" label="Living reward" min={-100.0} max={100.0} step={1.0}
                position={living_to_slider(p.living_reward)} value={p.living_reward} cubic=true
                on_value={act.reform(Action::SetLivingReward)} on_invalid={invalid} />
            <div class="param secondary">
                <label for="noise-model">{"Noise model"}</label>
                <select id="noise-model" onchange={on_noise_model}>
                    { for NoiseModel::ALL.iter().map(|m| html! {
                        <option value={m.name()} selected={*m == p.noise_model}>{noise_model_text(*m)}</option>
                    }) }
                </select>
            </div>
            <div class="param secondary">
                <label for="convention">{"Reward convention"}</label>
                <select id="convention" onchange={on_convention}>
                    { for RewardConvention::ALL.iter().map(|c| html! {
                        <option value={c.name()} selected={*c == p.convention}>{convention_text(*c)}</option>
                    }) }
                </select>
            </div>
            <div class="param secondary">
                <label for="decimals">{"Decimals"}</label>
                <select id="decimals" onchange={on_decimals}>
                    { for (0..=4usize).map(|d| html! {
                        <option value={d.to_string()} selected={d == props.decimals}>{d.to_string()}</option>
                    }) }
                </select>
            </div>
        </section>
    }
}

pub fn noise_model_text(m: NoiseModel) -> &'static str {
    match m {
        NoiseModel::Perpendicular => "perpendicular (80/10/10)",
        NoiseModel::Stay => "stay (fail to move)",
        NoiseModel::Adjacent => "adjacent (any neighbour)",
    }
}

pub fn convention_text(c: RewardConvention) -> &'static str {
    match c {
        RewardConvention::State => "state: U = R(s) + γ max Σ P U",
        RewardConvention::Transition => "transition: U = max Σ P [r + γ U]",
    }
}
