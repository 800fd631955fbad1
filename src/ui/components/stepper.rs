//! The stepping controls: the algorithm, Step / Step state / Back / Run /
//! Reset (and Evaluate / Improve for policy iteration), the run speed, the
//! history slider, and the view toggles. Every button has a keyboard
//! shortcut, listed in the help overlay (`?`).

use crate::ui::app::{Action, Mode, StepChoice, MAX_SPEED, MIN_SPEED};
use crate::ui::format::CoordStyle;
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
    pub presenter: bool,
    pub on_action: Callback<Action>,
}

#[component]
pub fn Stepper(props: &StepperProps) -> Html {
    let act = props.on_action.clone();
    let on_mode = {
        let act = act.clone();
        Callback::from(move |e: Event| {
            let select: HtmlSelectElement = e.target_unchecked_into();
            let mode = StepChoice::parse(&select.value()).map(Mode::Step).unwrap_or(Mode::Live);
            act.emit(Action::SetMode(mode));
        })
    };
    let on_speed = {
        let act = act.clone();
        Callback::from(move |e: InputEvent| {
            let input: HtmlInputElement = e.target_unchecked_into();
            if let Ok(v) = input.value().parse() {
                act.emit(Action::SetSpeed(v));
            }
        })
    };
    let on_history = {
        let act = act.clone();
        let len = props.history_len;
        Callback::from(move |e: InputEvent| {
            let input: HtmlInputElement = e.target_unchecked_into();
            if let Ok(v) = input.value().parse::<usize>() {
                act.emit(Action::ScrubHistory((v + 1 < len).then_some(v)));
            }
        })
    };
    let on_coords = {
        let act = act.clone();
        Callback::from(move |e: Event| {
            let select: HtmlSelectElement = e.target_unchecked_into();
            if let Some(c) = CoordStyle::parse(&select.value()) {
                act.emit(Action::SetCoords(c));
            }
        })
    };
    let button = |label: &'static str, key: &'static str, action: Action, disabled: bool| {
        let act = act.clone();
        html! {
            <button type="button" onclick={Callback::from(move |_| act.emit(action.clone()))} {disabled}
                aria-keyshortcuts={key}>{label}</button>
        }
    };
    let stepping = matches!(props.mode, Mode::Step(_));
    let is_pi = props.mode == Mode::Step(StepChoice::PolicyIteration);
    let current = match props.mode {
        Mode::Live => "live",
        Mode::Step(c) => c.id(),
    };
    let toggle = |label: &'static str, checked: bool, action: Action| {
        let act = act.clone();
        html! {
            <label class="toggle"><input type="checkbox" {checked} onchange={Callback::from(move |_| act.emit(action.clone()))} />{label}</label>
        }
    };
    let history_value = props.history_view.unwrap_or(props.history_len.saturating_sub(1));
    html! {
        <section class="stepper" aria-label="Stepping">
            <div class="param">
                <label for="algorithm">{"Algorithm"}</label>
                <select id="algorithm" onchange={on_mode}>
                    <option value="live" selected={current == "live"}>{"Solve instantly (live)"}</option>
                    { for StepChoice::ALL.iter().map(|c| html! {
                        <option value={c.id()} selected={current == c.id()}>{c.label()}</option>
                    }) }
                </select>
            </div>
            if stepping {
                <p class="step-status" role="status" aria-live="polite">{props.status.clone()}</p>
                <div class="buttons">
                    {button("Step", "Space", Action::Step, false)}
                    {button("Step state", "Shift+Space .", Action::StepState, false)}
                    {button("Back", "Backspace", Action::Back, false)}
                    {button(if props.running { "Pause" } else { "Run" }, "Enter", Action::ToggleRun, false)}
                    {button("Reset", "R", Action::Reset, false)}
                    if is_pi {
                        {button("Evaluate", "E", Action::Evaluate, false)}
                        {button("Improve", "I", Action::Improve, false)}
                    }
                </div>
                <p class="last-event">{props.last_event.clone()}</p>
                <div class="param">
                    <label for="speed">{"Speed (sweeps per second)"}</label>
                    <input type="range" id="speed" min={MIN_SPEED.to_string()} max={MAX_SPEED.to_string()} step="1"
                        value={props.speed.to_string()} oninput={on_speed} />
                    <output for="speed">{format!("{}", props.speed)}</output>
                </div>
                if props.history_len > 1 {
                    <div class="param">
                        <label for="history">{"History"}</label>
                        <input type="range" id="history" min="0" max={(props.history_len - 1).to_string()} step="1"
                            value={history_value.to_string()} oninput={on_history}
                            aria-valuetext={format!("sweep {} of {}", history_value + 1, props.history_len)} />
                        <output for="history">{format!("{} / {}", history_value + 1, props.history_len)}</output>
                    </div>
                }
            }
            <div class="toggles">
                {toggle("Q-values", props.show_q, Action::ToggleQ)}
                {toggle("Show the equation", props.show_equation, Action::ToggleEquation)}
                {toggle("Presenter mode", props.presenter, Action::TogglePresenter)}
            </div>
            <div class="param">
                <label for="coords">{"Coordinates"}</label>
                <select id="coords" onchange={on_coords}>
                    { for CoordStyle::ALL.iter().map(|c| html! {
                        <option value={c.id()} selected={*c == props.coords}>{c.label()}</option>
                    }) }
                </select>
            </div>
            <button type="button" class="help-button" aria-keyshortcuts="?"
                onclick={let act = act.clone(); Callback::from(move |_| act.emit(Action::ToggleHelp))}>{"Keyboard shortcuts (?)"}</button>
        </section>
    }
}
