//! The labelled slider with its typed twin, the one way a number is set
//! with a slider anywhere in the app: an `<input type="range">` with a
//! visible `<label>` that moves the value live (`input` events), and a text
//! field labelled "<label>, exact value" read by [`crate::number`]'s parser
//! when it is committed (Enter or leaving the field). A typed value that is
//! refused is reported through `on_invalid` with the reason, and the field
//! shows the kept value again.

use crate::i18n::{fmt_short, localise_number, Localize, Text};
use crate::number::{parse_number, shown, NumberError, NumberSpec};
use crate::ui::hooks::use_lang;
use web_sys::HtmlInputElement;
use yew::prelude::*;

#[derive(Properties, PartialEq)]
pub struct SliderProps {
    pub id: AttrValue,
    pub label: AttrValue,
    /// The slider's bounds and step (in slider positions).
    pub min: f64,
    pub max: f64,
    pub step: f64,
    /// The value.
    pub value: f64,
    /// How slider positions map to values.
    #[prop_or_default]
    pub scale: Scale,
    /// What a typed value may be (default: the slider's range).
    #[prop_or_default]
    pub spec: Option<NumberSpec>,
    /// The unit after the value in the slider's spoken value ("°", " m").
    #[prop_or_default]
    pub unit: AttrValue,
    pub on_value: Callback<f64>,
    pub on_invalid: Callback<Text>,
    #[prop_or_default]
    pub class: Classes,
}

/// "Discount γ: `abc` is not a number; it stays 0.9." — why a typed value was refused.
pub fn refused(label: &str, err: NumberError, kept: &str) -> Text {
    Text::new("number-refused")
        .arg("label", label)
        .arg("reason", err.text())
        .arg("kept", kept)
}

/// How a slider's positions map to values.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Scale {
    /// The position is the value.
    #[default]
    Linear,
    /// Position p ∈ [−100, 100] is the value 10 · sign(p) · (|p|/100)³, so
    /// steps are fine near 0 (p = 16 ≈ −0.04) and coarse near ±10 (the
    /// living reward); values are rounded to 0.01 below 1 and to 0.1 above.
    Cubic,
}

impl Scale {
    pub fn value(self, p: f64) -> f64 {
        match self {
            Scale::Linear => p,
            Scale::Cubic => {
                let v = 10.0 * p.signum() * (p.abs() / 100.0).powi(3);
                let step = if v.abs() < 1.0 { 0.01 } else { 0.1 };
                (v / step).round() * step
            }
        }
    }
    pub fn position(self, v: f64) -> f64 {
        match self {
            Scale::Linear => v,
            Scale::Cubic => (100.0 * v.signum() * (v.abs().min(10.0) / 10.0).cbrt()).round(),
        }
    }
}

#[component]
pub fn NumberSlider(props: &SliderProps) -> Html {
    let on_input = {
        let on_value = props.on_value.clone();
        let scale = props.scale;
        Callback::from(move |e: InputEvent| {
            let input: HtmlInputElement = e.target_unchecked_into();
            if let Ok(p) = input.value().parse::<f64>() {
                on_value.emit(scale.value(p));
            }
        })
    };
    let lang = use_lang();
    // The page shows the locale's decimal separator; `data-value` stays machine-readable.
    let machine = shown(props.value);
    let value = localise_number(lang, &machine);
    let on_change = {
        let (on_value, on_invalid) = (props.on_value.clone(), props.on_invalid.clone());
        let label = props.label.clone();
        let spec = props.spec.unwrap_or(NumberSpec::range(props.min, props.max));
        let (kept, kept_value) = (value.clone(), props.value);
        Callback::from(move |e: Event| {
            let input: HtmlInputElement = e.target_unchecked_into();
            let text = input.value();
            // Show the kept value again; an accepted one replaces it on the re-render.
            input.set_value(&kept);
            match parse_number(&text, &spec) {
                Ok(v) => on_value.emit(v),
                Err(err) => on_invalid.emit(refused(&label, err, &fmt_short(lang, kept_value))),
            }
        })
    };
    let position = props
        .scale
        .position(props.value)
        .clamp(props.min.min(props.max), props.max.max(props.min));
    let spoken = format!("{value}{}", props.unit);
    html! {
        <div class={classes!("param", props.class.clone())}>
            <label for={props.id.clone()}>{props.label.clone()}</label>
            <input type="range" id={props.id.clone()} min={props.min.to_string()} max={props.max.to_string()}
                step={props.step.to_string()} value={position.to_string()} aria-valuetext={spoken}
                data-value={machine} oninput={on_input} />
            <input type="text" inputmode="decimal" id={format!("{}-exact", props.id)} class="exact"
                aria-label={Text::new("slider-exact").arg("label", props.label.as_str()).render(lang)} value={value} onchange={on_change} />
        </div>
    }
}
