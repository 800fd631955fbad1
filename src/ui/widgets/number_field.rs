//! Typed number fields with a visible label, read by [`crate::number`]'s
//! parser when committed: a refused value is reported through `on_invalid`
//! with the reason, and the field shows the kept value again.

use super::slider::refused;
use crate::i18n::{localise_number, Text};
use crate::number::{parse_number, parse_whole, shown, NumberSpec};
use crate::ui::hooks::use_lang;
use web_sys::HtmlInputElement;
use yew::prelude::*;

#[derive(Properties, PartialEq)]
pub struct WholeProps {
    pub id: AttrValue,
    pub label: AttrValue,
    pub value: u64,
    pub min: u64,
    pub max: u64,
    pub on_value: Callback<u64>,
    pub on_invalid: Callback<Text>,
}

/// A field for a whole number (a seed, a count), read exactly.
#[component]
pub fn WholeField(props: &WholeProps) -> Html {
    let on_change = {
        let (on_value, on_invalid) = (props.on_value.clone(), props.on_invalid.clone());
        let (label, min, max, kept) = (props.label.clone(), props.min, props.max, props.value);
        Callback::from(move |e: Event| {
            let input: HtmlInputElement = e.target_unchecked_into();
            let text = input.value();
            input.set_value(&kept.to_string());
            match parse_whole(&text, min, max) {
                Ok(v) => on_value.emit(v),
                Err(err) => on_invalid.emit(refused(&label, err, &kept.to_string())),
            }
        })
    };
    html! {
        <div class="param whole">
            <label for={props.id.clone()}>{props.label.clone()}</label>
            <input type="text" inputmode="numeric" id={props.id.clone()} class="exact" value={props.value.to_string()}
                onchange={on_change} />
        </div>
    }
}

#[derive(Properties, PartialEq)]
pub struct NumberProps {
    pub id: AttrValue,
    pub label: AttrValue,
    pub value: f64,
    pub spec: NumberSpec,
    pub on_value: Callback<f64>,
    pub on_invalid: Callback<Text>,
    /// Also report every keystroke that reads as an admitted number (so the
    /// value in the box is the value used even before Enter).
    #[prop_or_default]
    pub live: bool,
}

/// A field for a real number, the label around it.
#[component]
pub fn NumberField(props: &NumberProps) -> Html {
    let lang = use_lang();
    let on_change = {
        let (on_value, on_invalid) = (props.on_value.clone(), props.on_invalid.clone());
        let (label, spec) = (props.label.clone(), props.spec);
        let kept = localise_number(lang, &shown(props.value));
        Callback::from(move |e: Event| {
            let input: HtmlInputElement = e.target_unchecked_into();
            let text = input.value();
            input.set_value(&kept);
            match parse_number(&text, &spec) {
                Ok(v) => on_value.emit(v),
                Err(err) => on_invalid.emit(refused(&label, err, &kept.to_string())),
            }
        })
    };
    let on_input = {
        let (on_value, spec, live) = (props.on_value.clone(), props.spec, props.live);
        Callback::from(move |e: InputEvent| {
            if live {
                let input: HtmlInputElement = e.target_unchecked_into();
                if let Ok(v) = parse_number(&input.value(), &spec) {
                    on_value.emit(v);
                }
            }
        })
    };
    html! {
        <label class="inline" for={props.id.clone()}>{props.label.clone()}
            <input type="text" inputmode="decimal" id={props.id.clone()} value={localise_number(lang, &shown(props.value))}
                onchange={on_change} oninput={on_input} />
        </label>
    }
}
