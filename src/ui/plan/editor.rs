//! The layout editor and the layout's ways in and out: edit mode with a
//! tool palette (click or drag to paint), size controls, undo / redo, the
//! layout text box with Apply, downloads and file loading, the share link,
//! exports for slides and handouts, and "My layouts".

use crate::gridworld::edit::{Edge, EDITOR_MAX_SIDE};
use crate::i18n::{tr, Text};
use crate::number::{parse_whole, NumberSpec};
use crate::plan::{PlanMsg, TextBox, Tool};
use crate::ui::hooks::use_lang;
use crate::ui::widgets::slider::refused;
use crate::ui::widgets::NumberField;
use web_sys::{HtmlInputElement, HtmlTextAreaElement};
use yew::prelude::*;

/// What to export.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Export {
    Text,
    Json,
    Png,
    Svg,
    Csv,
    Latex,
}

#[derive(Properties, PartialEq)]
pub struct EditorProps {
    pub editing: bool,
    pub tool: Tool,
    /// A save waiting for "replace the layout of this name?".
    #[prop_or_default]
    pub confirm_replace: Option<AttrValue>,
    pub terminal_value: f64,
    pub reward_value: f64,
    pub rows: usize,
    pub cols: usize,
    pub can_undo: bool,
    pub can_redo: bool,
    pub text_box: TextBox,
    pub saved: Vec<String>,
    pub share_link: Option<String>,
    /// Whether the link is on the clipboard (`None`: not known yet).
    pub link_copied: Option<bool>,
    /// "Copy link": make the link, copy it, show it in the address bar.
    pub on_copy_link: Callback<()>,
    /// Exports include values and arrows.
    pub export_annotated: bool,
    pub on_msg: Callback<PlanMsg>,
    pub on_export: Callback<Export>,
    pub on_toggle_annotated: Callback<()>,
    /// A file chosen in the file picker.
    pub on_file: Callback<web_sys::File>,
}

/// A typed reward: any finite number (the layout format takes any).
const REWARD: NumberSpec = NumberSpec::range(-1e9, 1e9);

#[component]
pub fn Editor(props: &EditorProps) -> Html {
    let act = props.on_msg.clone();
    let invalid = act.reform(PlanMsg::Invalid);
    let lang = use_lang();
    let t = |id: &str| tr(lang, id);
    let btn = |label: String, action: PlanMsg, disabled: bool| {
        let act = act.clone();
        html! { <button type="button" {disabled} onclick={Callback::from(move |_| act.emit(action.clone()))}>{label}</button> }
    };
    let export = |label: &'static str, what: Export| {
        let on = props.on_export.clone();
        html! { <button type="button" onclick={Callback::from(move |_| on.emit(what))}>{tr(lang, label)}</button> }
    };
    let rows_ref = use_node_ref();
    let cols_ref = use_node_ref();
    let on_resize = {
        let (rows_ref, cols_ref, act) = (rows_ref.clone(), cols_ref.clone(), act.clone());
        let (rows, cols) = (props.rows, props.cols);
        Callback::from(move |_| {
            let read = |r: &NodeRef| r.cast::<HtmlInputElement>().map(|i| i.value()).unwrap_or_default();
            let max = EDITOR_MAX_SIDE as u64;
            // Each side read by the one parser: "−3" is refused as below 1, "2.5" as not whole.
            let side = |r: &NodeRef, label: &str, kept: usize| {
                parse_whole(&read(r), 1, max).map_err(|err| refused(&tr(lang, label), err, &kept.to_string()))
            };
            match (
                side(&rows_ref, "editor-rows", rows),
                side(&cols_ref, "editor-columns", cols),
            ) {
                (Ok(r), Ok(c)) => act.emit(PlanMsg::Resize(r as usize, c as usize)),
                (Err(text), _) | (_, Err(text)) => act.emit(PlanMsg::Invalid(text)),
            }
        })
    };
    let on_text = {
        let act = act.clone();
        Callback::from(move |e: InputEvent| {
            let area: HtmlTextAreaElement = e.target_unchecked_into();
            act.emit(PlanMsg::EditText(area.value()));
        })
    };
    let on_file = {
        let on = props.on_file.clone();
        Callback::from(move |e: Event| {
            if let Some(file) = crate::ui::files::chosen_file(&e) {
                on.emit(file);
            }
        })
    };
    // When the browser refused the clipboard, the link is selected for Ctrl+C.
    let link_ref = use_node_ref();
    {
        let link_ref = link_ref.clone();
        use_effect_with(props.link_copied, move |copied| {
            if *copied == Some(false) {
                if let Some(input) = link_ref.cast::<HtmlInputElement>() {
                    let _ = input.focus();
                    input.select();
                }
            }
        });
    }
    let save_name = use_node_ref();
    let on_save = {
        let (save_name, act) = (save_name.clone(), act.clone());
        Callback::from(move |_| {
            let name = save_name
                .cast::<HtmlInputElement>()
                .map(|i| i.value())
                .unwrap_or_default();
            act.emit(PlanMsg::SaveLayout(name));
        })
    };
    let tools = Tool::ALL.iter().map(|&t| {
        let act = act.clone();
        let id = t.id();
        html! {
            <label class="tool" for={id.clone()}>
                <input type="radio" name="tool" id={id} checked={props.tool == t}
                    onchange={Callback::from(move |_| act.emit(PlanMsg::SetTool(t)))} />
                {tr(lang, t.label())}
            </label>
        }
    });
    let lines = Edge::ALL.iter().map(|&edge| {
        let (add, remove) = if matches!(edge, Edge::Top | Edge::Bottom) {
            ("editor-add-row", "editor-remove-row")
        } else {
            ("editor-add-column", "editor-remove-column")
        };
        let at = Text::new(edge.label());
        html! {
            <div class="line-buttons">
                {btn(Text::new(add).arg("edge", at.clone()).render(lang), PlanMsg::AddLine(edge), false)}
                {btn(Text::new(remove).arg("edge", at).render(lang), PlanMsg::RemoveLine(edge), false)}
            </div>
        }
    });
    let saved = props.saved.iter().enumerate().map(|(k, name)| {
        let rename_ref = NodeRef::default();
        let on_rename = {
            let (rename_ref, act) = (rename_ref.clone(), act.clone());
            Callback::from(move |_| {
                if let Some(i) = rename_ref.cast::<HtmlInputElement>() {
                    act.emit(PlanMsg::RenameLayout(k, i.value()));
                }
            })
        };
        html! {
            <li class="saved-layout">
                <span class="saved-name">{name.clone()}</span>
                {btn(tr(lang, "editor-load"), PlanMsg::LoadLayout(k), false)}
                <input type="text" ref={rename_ref} aria-label={Text::new("editor-new-name-for").arg("name", name.as_str()).render(lang)}
                    placeholder={tr(lang, "editor-new-name")} />
                <button type="button" onclick={on_rename}>{tr(lang, "editor-rename")}</button>
                {btn(tr(lang, "editor-delete"), PlanMsg::DeleteLayout(k), false)}
            </li>
        }
    });
    let annotated = props.on_toggle_annotated.clone();
    html! {
        <section class="editor" aria-label={t("editor-label")}>
            <div class="buttons">
                <button type="button" aria-pressed={props.editing.to_string()} aria-keyshortcuts="E"
                    onclick={let act = act.clone(); Callback::from(move |_| act.emit(PlanMsg::ToggleEdit))}>
                    {t(if props.editing { "editor-stop" } else { "editor-start" })}
                </button>
                {btn(t("editor-undo"), PlanMsg::Undo, !props.can_undo)}
                {btn(t("editor-redo"), PlanMsg::Redo, !props.can_redo)}
            </div>
            if props.editing {
                <fieldset class="tools">
                    <legend>{t("editor-tool")}</legend>
                    { for tools }
                </fieldset>
                <div class="values">
                    <NumberField id="terminal-value" label={t("editor-terminal-reward")} value={props.terminal_value} spec={REWARD}
                        on_value={act.reform(PlanMsg::SetTerminalValue)} on_invalid={invalid.clone()} />
                    <NumberField id="reward-value" label={t("editor-cell-reward")} value={props.reward_value} spec={REWARD}
                        on_value={act.reform(PlanMsg::SetRewardValue)} on_invalid={invalid.clone()} />
                </div>
                <div class="size">
                    <label class="inline" for="rows">{t("editor-rows")}<input type="text" inputmode="numeric" id="rows" ref={rows_ref} value={props.rows.to_string()} /></label>
                    <label class="inline" for="cols">{t("editor-columns")}<input type="text" inputmode="numeric" id="cols" ref={cols_ref} value={props.cols.to_string()} /></label>
                    <button type="button" onclick={on_resize}>{t("editor-resize")}</button>
                </div>
                { for lines }
            }
            <div class="param">
                <label for="layout-text">{t("editor-layout-text")}</label>
                <textarea id="layout-text" rows="9" spellcheck="false" value={props.text_box.text.clone()} oninput={on_text}
                    aria-invalid={props.text_box.error.is_some().to_string()} aria-describedby="layout-text-error" />
            </div>
            <div id="layout-text-error" class="text-error" role="alert">
                if let Some(e) = &props.text_box.error {
                    {Text::new("editor-text-error").arg("line", e.line).arg("column", e.column).arg("error", e.message.clone()).render(lang)}
                }
            </div>
            <div class="buttons">
                {btn(t("editor-apply"), PlanMsg::ApplyText, false)}
                {export("editor-download-txt", Export::Text)}
                {export("editor-download-json", Export::Json)}
                <label class="file-button" for="load-file">{t("editor-load-file")}
                    <input type="file" id="load-file" accept=".txt,.json,text/plain,application/json" onchange={on_file} />
                </label>
            </div>
            <div class="buttons share">
                <button type="button" onclick={props.on_copy_link.reform(|_| ())}>{t("editor-copy-link")}</button>
                if let Some(link) = &props.share_link {
                    <label class="inline" for="share-link">{t("editor-share-link")}
                        <input type="text" id="share-link" ref={link_ref.clone()} readonly=true value={link.clone()}
                            onfocus={Callback::from(|e: FocusEvent| {
                                let input: HtmlInputElement = e.target_unchecked_into();
                                input.select();
                            })} />
                    </label>
                }
                <p class="link-copied" role="status">
                    {match props.link_copied {
                        Some(true) => t("editor-link-copied"),
                        Some(false) => t("editor-link-select"),
                        None => String::new(),
                    }}
                </p>
            </div>
            <fieldset class="exports">
                <legend>{t("editor-exports")}</legend>
                <label class="toggle"><input type="checkbox" checked={props.export_annotated}
                    onchange={Callback::from(move |_| annotated.emit(()))} />{t("editor-annotated")}</label>
                <div class="buttons">
                    {export("editor-export-png", Export::Png)}
                    {export("editor-export-svg", Export::Svg)}
                    {export("editor-export-csv", Export::Csv)}
                    {export("editor-export-latex", Export::Latex)}
                </div>
            </fieldset>
            <fieldset class="my-layouts">
                <legend>{t("editor-my-layouts")}</legend>
                <div class="buttons">
                    <input type="text" ref={save_name} aria-label={t("editor-layout-name")} placeholder={t("editor-name")} />
                    <button type="button" onclick={on_save}>{t("editor-save")}</button>
                </div>
                if let Some(name) = &props.confirm_replace {
                    <div class="confirm" role="alert">
                        <p>{Text::new("editor-replace-ask").arg("name", name.as_str()).render(lang)}</p>
                        <div class="buttons">
                            <button type="button" onclick={act.reform(|_| PlanMsg::ConfirmReplace(true))}>{t("editor-replace-yes")}</button>
                            <button type="button" onclick={act.reform(|_| PlanMsg::ConfirmReplace(false))}>{t("editor-replace-no")}</button>
                        </div>
                    </div>
                }
                <ul class="saved-list">{ for saved }</ul>
            </fieldset>
        </section>
    }
}
