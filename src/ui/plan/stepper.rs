//! The stepping controls: the algorithm, Step / Step state / Back / Run /
//! Reset (and Evaluate / Improve for policy iteration), the run speed, the
//! history slider, and the view toggles. Every button has a keyboard
//! shortcut, listed in the help overlay (`?`).

use crate::gridworld::coords::CoordStyle;
use crate::i18n::{tr, Text};
use crate::plan::{Mode, PlanMsg, StepChoice, StepKind, MAX_SPEED, MIN_SPEED};
use crate::ui::hooks::use_lang;
use web_sys::{HtmlInputElement, HtmlSelectElement};
use yew::prelude::*;

#[derive(Properties, PartialEq)]
pub struct StepperProps {
    pub mode: Mode,
    pub status: AttrValue,
    pub last_event: AttrValue,
    pub running: bool,
    pub speed: f64,
    pub history_len: usize,
    pub history_view: Option<usize>,
    pub show_q: bool,
    pub show_equation: bool,
    pub coords: CoordStyle,
    /// Policy iteration has converged: no phase is left to step.
    #[prop_or_default]
    pub done: bool,
    /// Policy iteration: the policy has been evaluated and not improved
    /// since, so Improve is next (and Evaluate is not).
    #[prop_or_default]
    pub evaluated: bool,
    pub on_msg: Callback<PlanMsg>,
}

#[component]
pub fn Stepper(props: &StepperProps) -> Html {
    let act = props.on_msg.clone();
    let on_mode = {
        let act = act.clone();
        Callback::from(move |e: Event| {
            let select: HtmlSelectElement = e.target_unchecked_into();
            let mode = StepChoice::parse(&select.value()).map(Mode::Step).unwrap_or(Mode::Live);
            act.emit(PlanMsg::SetMode(mode));
        })
    };
    let on_speed = {
        let act = act.clone();
        Callback::from(move |e: InputEvent| {
            let input: HtmlInputElement = e.target_unchecked_into();
            if let Ok(v) = input.value().parse() {
                act.emit(PlanMsg::SetSpeed(v));
            }
        })
    };
    let on_history = {
        let act = act.clone();
        let len = props.history_len;
        Callback::from(move |e: InputEvent| {
            let input: HtmlInputElement = e.target_unchecked_into();
            if let Ok(v) = input.value().parse::<usize>() {
                act.emit(PlanMsg::ScrubHistory((v + 1 < len).then_some(v)));
            }
        })
    };
    let on_coords = {
        let act = act.clone();
        Callback::from(move |e: Event| {
            let select: HtmlSelectElement = e.target_unchecked_into();
            if let Some(c) = CoordStyle::parse(&select.value()) {
                act.emit(PlanMsg::SetCoords(c));
            }
        })
    };
    let lang = use_lang();
    let t = |id: &str| tr(lang, id);
    let button = |label: &'static str, key: &'static str, action: PlanMsg, disabled: bool| {
        let act = act.clone();
        html! {
            <button type="button" onclick={Callback::from(move |_| act.emit(action.clone()))} {disabled}
                aria-keyshortcuts={key}>{tr(lang, label)}</button>
        }
    };
    let stepping = matches!(props.mode, Mode::Step(_));
    let is_pi = props.mode == Mode::Step(StepChoice::PolicyIteration);
    let current = props.mode.id();
    let toggle = |label: &'static str, checked: bool, action: PlanMsg| {
        let act = act.clone();
        html! {
            <label class="toggle"><input type="checkbox" {checked} onchange={Callback::from(move |_| act.emit(action.clone()))} />{tr(lang, label)}</label>
        }
    };
    let history_value = props.history_view.unwrap_or(props.history_len.saturating_sub(1));
    html! {
        <section class="stepper" aria-label={t("plan-stepping")}>
            <div class="param">
                <label for="algorithm">{t("plan-algorithm")}</label>
                <select id="algorithm" onchange={on_mode}>
                    <option value="live" selected={current == "live"}>{t("plan-live")}</option>
                    { for StepChoice::ALL.iter().map(|c| html! {
                        <option value={c.id()} selected={current == c.id()}>{t(c.label())}</option>
                    }) }
                </select>
            </div>
            if stepping {
                <p class="step-status" role="status" aria-live="polite">{props.status.clone()}</p>
                <div class="buttons">
                    {button("plan-step", "Space", PlanMsg::Step(StepKind::Sweep), props.done)}
                    {button("plan-step-state", "Shift+Space .", PlanMsg::Step(StepKind::State), false)}
                    {button("plan-back", "Backspace", PlanMsg::Step(StepKind::Back), false)}
                    {button(if props.running { "plan-pause" } else { "plan-run" }, "Enter", PlanMsg::ToggleRun, props.done)}
                    {button("plan-reset", "R", PlanMsg::Reset, false)}
                    if is_pi {
                        {button("plan-evaluate", "V", PlanMsg::Step(StepKind::Evaluate), props.done || props.evaluated)}
                        {button("plan-improve", "I", PlanMsg::Step(StepKind::Improve), props.done || !props.evaluated)}
                    }
                </div>
                <p class="last-event">{props.last_event.clone()}</p>
                <div class="param">
                    <label for="speed">{t("plan-speed")}</label>
                    <input type="range" id="speed" min={MIN_SPEED.to_string()} max={MAX_SPEED.to_string()} step="1"
                        value={props.speed.to_string()} oninput={on_speed}
                        aria-valuetext={Text::new("plan-speed-value").arg("n", props.speed as i64).render(lang)} />
                    <output for="speed">{format!("{}", props.speed)}</output>
                </div>
                if props.history_len > 1 {
                    <div class="param">
                        <label for="history">{t("plan-history")}</label>
                        <input type="range" id="history" min="0" max={(props.history_len - 1).to_string()} step="1"
                            value={history_value.to_string()} oninput={on_history}
                            aria-valuetext={Text::new("plan-history-value").arg("k", history_value + 1).arg("n", props.history_len).render(lang)} />
                        <output for="history">{format!("{} / {}", history_value + 1, props.history_len)}</output>
                    </div>
                }
            }
            <div class="toggles">
                {toggle("plan-q-values", props.show_q, PlanMsg::ToggleQ)}
                {toggle("plan-show-equation", props.show_equation, PlanMsg::ToggleEquation)}
            </div>
            <div class="param">
                <label for="coords">{t("plan-coordinates")}</label>
                <select id="coords" onchange={on_coords}>
                    { for CoordStyle::ALL.iter().map(|c| html! {
                        <option value={c.id()} selected={*c == props.coords}>{t(c.label())}</option>
                    }) }
                </select>
            </div>
            <button type="button" class="help-button" aria-keyshortcuts="?"
                onclick={let act = act.clone(); Callback::from(move |_| act.emit(PlanMsg::ToggleHelp))}>{t("plan-shortcuts")}</button>
        </section>
    }
}
