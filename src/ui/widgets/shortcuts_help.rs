//! The help overlay of a view's keyboard shortcuts (opened with `?`, closed
//! with Esc or its button), listed from the same table the view's key
//! handler reads ([`crate::shortcuts`]), so it never lists a key that does
//! nothing.

use crate::i18n::tr;
use crate::shortcuts::Shortcut;
use crate::ui::hooks::use_lang;
use yew::prelude::*;

/// One row: the keys as printed, and what they do (a catalogue id).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct HelpRow {
    pub keys: &'static str,
    pub what: &'static str,
}

impl<C> From<&Shortcut<C>> for HelpRow {
    fn from(s: &Shortcut<C>) -> HelpRow {
        HelpRow {
            keys: s.keys,
            what: s.what,
        }
    }
}

#[derive(Properties, PartialEq)]
pub struct ShortcutsHelpProps {
    /// The shortcuts that work now.
    pub rows: Vec<HelpRow>,
    pub on_close: Callback<()>,
}

#[component]
pub fn ShortcutsHelp(props: &ShortcutsHelpProps) -> Html {
    let close = props.on_close.reform(|_: MouseEvent| ());
    let lang = use_lang();
    html! {
        <div class="overlay" role="dialog" aria-modal="true" aria-labelledby="help-title">
            <div class="overlay-box">
                <h2 id="help-title">{tr(lang, "help-title")}</h2>
                <table class="shortcuts">
                    <tbody>
                        { for props.rows.iter().map(|s| html! {
                            <tr><th scope="row"><kbd>{s.keys}</kbd></th><td>{tr(lang, s.what)}</td></tr>
                        }) }
                    </tbody>
                </table>
                <button type="button" onclick={close}>{tr(lang, "help-close")}</button>
            </div>
        </div>
    }
}
