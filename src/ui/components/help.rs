//! The help overlay: the keyboard shortcuts (opened with `?`).

use crate::ui::app::Action;
use yew::prelude::*;

/// Key, what it does.
pub const SHORTCUTS: &[(&str, &str)] = &[
    ("Space", "Step: one whole sweep (policy iteration: the next phase)"),
    (
        "Shift+Space or .",
        "Step state: one state's backup, top row first, left to right",
    ),
    ("Backspace", "Back: undo the last step"),
    (
        "Enter",
        "Run / Pause at the speed slider's rate; stops by itself on convergence",
    ),
    ("R", "Reset to U = 0"),
    ("E / I", "Policy iteration: Evaluate / Improve"),
    ("Q", "Q-values view on or off"),
    ("F", "Presenter mode on or off"),
    ("← ↑ → ↓", "Move the selected cell (its update is explained)"),
    ("?", "This help"),
    ("Esc", "Close this help"),
];

#[derive(Properties, PartialEq)]
pub struct HelpProps {
    pub on_action: Callback<Action>,
}

#[component]
pub fn Help(props: &HelpProps) -> Html {
    let close = props.on_action.reform(|_: MouseEvent| Action::CloseOverlays);
    html! {
        <div class="overlay" role="dialog" aria-modal="true" aria-labelledby="help-title">
            <div class="overlay-box">
                <h2 id="help-title">{"Keyboard shortcuts"}</h2>
                <table class="shortcuts">
                    <tbody>
                        { for SHORTCUTS.iter().map(|(k, what)| html! { <tr><th scope="row"><kbd>{*k}</kbd></th><td>{*what}</td></tr> }) }
                    </tbody>
                </table>
                <button type="button" onclick={close}>{"Close"}</button>
            </div>
        </div>
    }
}
