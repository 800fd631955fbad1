//! The help overlay: the keyboard shortcuts that work now (opened with `?`),
//! listed from the same table the key handler reads
//! ([`crate::plan::keys::SHORTCUTS`]).

use crate::i18n::tr;
use crate::plan::keys::active;
use crate::plan::PlanMsg;
use crate::ui::hooks::use_lang;
use yew::prelude::*;

#[derive(Properties, PartialEq)]
pub struct HelpProps {
    pub on_msg: Callback<PlanMsg>,
    /// Stepping through policy iteration (its Evaluate and Improve keys work).
    pub policy_iteration: bool,
}

#[component]
pub fn Help(props: &HelpProps) -> Html {
    let close = props.on_msg.reform(|_: MouseEvent| PlanMsg::CloseOverlays);
    let lang = use_lang();
    html! {
        <div class="overlay" role="dialog" aria-modal="true" aria-labelledby="help-title">
            <div class="overlay-box">
                <h2 id="help-title">{tr(lang, "help-title")}</h2>
                <table class="shortcuts">
                    <tbody>
                        { for active(props.policy_iteration).map(|s| html! {
                            <tr><th scope="row"><kbd>{s.keys}</kbd></th><td>{tr(lang, s.what)}</td></tr>
                        }) }
                    </tbody>
                </table>
                <button type="button" onclick={close}>{tr(lang, "help-close")}</button>
            </div>
        </div>
    }
}
