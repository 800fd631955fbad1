//! A [`Notice`] above a view: errors are alerts (announced at once),
//! information is a polite status.

use crate::notice::Notice;
use yew::prelude::*;

#[derive(Properties, PartialEq)]
pub struct NoticeProps {
    pub notice: Option<Notice>,
}

#[component]
pub fn NoticeView(props: &NoticeProps) -> Html {
    match &props.notice {
        Some(n) if n.is_error() => html! { <div class="notice error" role="alert">{n.text.clone()}</div> },
        Some(n) => html! { <div class="notice" role="status">{n.text.clone()}</div> },
        None => html! {},
    }
}
