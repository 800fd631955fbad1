//! A [`Notice`] above a view: errors are alerts (announced at once),
//! information is a polite status.

use crate::notice::Notice;
use crate::ui::hooks::use_lang;
use yew::prelude::*;

#[derive(Properties, PartialEq)]
pub struct NoticeProps {
    pub notice: Option<Notice>,
}

#[component]
pub fn NoticeView(props: &NoticeProps) -> Html {
    let lang = use_lang();
    match &props.notice {
        Some(n) if n.is_error() => html! { <div class="notice error" role="alert">{n.render(lang)}</div> },
        Some(n) => html! { <div class="notice" role="status">{n.render(lang)}</div> },
        None => html! {},
    }
}
