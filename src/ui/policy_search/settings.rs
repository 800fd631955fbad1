//! The settings: the learners' numbers (σ, PoWER's σ best, finite
//! differences' α and p, REINFORCE's α and m, K) and the task's (the
//! reward's α and β, g, the string, the ball, the cup, its bounce, the
//! hand's limit, the time step τ_s and the rollout's length T), each a
//! slider with its typed twin; the lab refuses a value out of range with a
//! message and keeps the old one. "Default settings" restores them all.

use crate::ball_in_cup::fields::{FieldSpec, Settings, SEARCH_FIELDS, TASK_FIELDS};
use crate::ball_in_cup::lab::PolicySearchMsg;
use crate::i18n::tr;
use crate::number::NumberSpec;
use crate::ui::hooks::use_lang;
use crate::ui::widgets::NumberSlider;
use yew::prelude::*;

/// The settings only (not the lab), so the panel re-renders only when they
/// change: a re-render puts each field's value back, which would undo what
/// a person is typing while the animation plays.
#[derive(Properties, PartialEq)]
pub struct SettingsProps {
    pub settings: Settings,
    pub on_msg: Callback<PolicySearchMsg>,
}

/// Any finite typed value goes to the lab, which says why it is refused.
const ANY: NumberSpec = NumberSpec::range(f64::MIN, f64::MAX);

#[component]
pub fn SettingsPanel(props: &SettingsProps) -> Html {
    let lang = use_lang();
    let on_msg = props.on_msg.clone();
    let settings = props.settings;
    let slider = |s: &FieldSpec| {
        let field = s.field;
        html! {
            <NumberSlider id={s.id} label={tr(lang, s.label)} min={s.slider_min} max={s.slider_max} step={s.step}
                value={settings.get(field)} spec={ANY} unit={s.unit}
                on_value={on_msg.reform(move |v| PolicySearchMsg::SetField(field, v))}
                on_invalid={on_msg.reform(PolicySearchMsg::BadInput)} />
        }
    };
    html! {
        <section class="controls ps-settings" aria-label={tr(lang, "ps-settings")}>
            <h2>{tr(lang, "ps-settings-learners")}</h2>
            { for SEARCH_FIELDS.iter().map(slider) }
            <h2>{tr(lang, "ps-settings-task")}</h2>
            { for TASK_FIELDS.iter().map(slider) }
            <p class="hint">{tr(lang, "ps-settings-hint")}</p>
            <div class="buttons">
                <button type="button" onclick={on_msg.reform(|_| PolicySearchMsg::DefaultSettings)}>
                    {tr(lang, "ps-default-settings")}</button>
            </div>
        </section>
    }
}
