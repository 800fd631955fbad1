//! The side panels of the Demonstrations view: record (input mode, noise,
//! start cell, end / take back / drop / remove / clear, step cap, seed),
//! generate (expert, ε, start cells, how many, seed) and file and link
//! (save, load, share).

use crate::demos::lab::{
    starts_text, DemosLab, DemosMsg, ExpertChoice, InputMode, MAX_EPISODES_PER_START, MAX_STEP_CAP,
};
use crate::demos::Execution;
use crate::gridworld::NoiseModel;
use crate::i18n::{fmt_num, tr, Text};
use crate::ui::files;
use crate::ui::hooks::{use_lang, LabHandle};
use crate::ui::widgets::{NumberSlider, WholeField};
use web_sys::{HtmlInputElement, HtmlSelectElement};
use yew::prelude::*;

#[derive(Properties, PartialEq)]
pub struct SidePanelsProps {
    pub lab: LabHandle<DemosLab>,
    pub on_file: Callback<web_sys::File>,
}

#[component]
pub fn SidePanels(props: &SidePanelsProps) -> Html {
    let lang = use_lang();
    let handle = &props.lab;
    let dispatch = handle.dispatch.clone();
    let lab = handle.borrow();
    let Some(g) = lab.grid().cloned() else { return html! {} };
    let msg = |m: DemosMsg| {
        let d = dispatch.clone();
        Callback::from(move |_: MouseEvent| d.emit(m.clone()))
    };
    let on_invalid = dispatch.reform(DemosMsg::Invalid);
    let recording = lab.recording().is_some();
    let has_demos = !lab.demonstrations().is_empty();
    let start = lab.start();
    // --- record
    let radio = |mode: InputMode, id: &'static str, label: &'static str| {
        let cb = dispatch.reform(move |_: Event| DemosMsg::SetInput(mode));
        html! {
            <label class="toggle" for={id}>
                <input type="radio" id={id} name="demos-input" checked={lab.input == mode} onchange={cb} />
                {tr(lang, label)}
            </label>
        }
    };
    let on_noise = dispatch.reform(|e: Event| {
        let input: HtmlInputElement = e.target_unchecked_into();
        DemosMsg::SetExecution(if input.checked() {
            Execution::LayoutNoise
        } else {
            Execution::NoiseFree
        })
    });
    let params = g.params();
    let noise_label = Text::new("demos-noise-toggle")
        .arg("noise", fmt_num(lang, params.noise, 2))
        .arg(
            "model",
            Text::new(match params.noise_model {
                NoiseModel::Perpendicular => "demos-noise-perpendicular",
                NoiseModel::Stay => "demos-noise-stay",
                NoiseModel::Adjacent => "demos-noise-adjacent",
            }),
        )
        .render(lang);
    let (rows, cols) = (g.rows() as u64, g.cols() as u64);
    // --- generate
    let on_expert = dispatch.reform(|e: Event| {
        let select: HtmlSelectElement = e.target_unchecked_into();
        DemosMsg::SetExpert(ExpertChoice::parse(&select.value()).unwrap_or(ExpertChoice::Optimal))
    });
    let on_starts = dispatch.reform(|e: Event| {
        let input: HtmlInputElement = e.target_unchecked_into();
        DemosMsg::SetStarts(input.value())
    });
    let lecturer_missing = lab.generate.expert == ExpertChoice::Lecturer && !lab.has_lecturer_arrows();
    // --- file and link
    let on_save = {
        let shared = handle.shared();
        let dispatch = dispatch.clone();
        Callback::from(move |_: MouseEvent| {
            let text = shared.borrow().file_text();
            if files::download_text("demonstrations.json", "application/json", &text).is_err() {
                dispatch.emit(DemosMsg::Invalid(Text::new("demos-save-failed")));
            }
        })
    };
    let on_link = {
        let shared = handle.shared();
        let dispatch = dispatch.clone();
        Callback::from(move |_: MouseEvent| {
            dispatch.emit(DemosMsg::MakeLink);
            if let Some(f) = shared.borrow().share_link.clone() {
                let url = files::share_url(&f, lang);
                files::show_address(&url);
                let dispatch = dispatch.clone();
                files::copy_to_clipboard(url, move |ok| dispatch.emit(DemosMsg::LinkCopied(ok)));
            }
        })
    };
    // When the browser refused the clipboard, the link is selected for Ctrl+C.
    let link_ref = use_node_ref();
    {
        let link_ref = link_ref.clone();
        use_effect_with(lab.link_copied, move |copied| {
            if *copied == Some(false) {
                if let Some(input) = link_ref.cast::<HtmlInputElement>() {
                    let _ = input.focus();
                    input.select();
                }
            }
        });
    }
    let on_pick = {
        let on = props.on_file.clone();
        Callback::from(move |e: Event| {
            if let Some(file) = crate::ui::files::chosen_file(&e) {
                on.emit(file);
            }
        })
    };
    html! {
        <aside class="side demos-side">
            <section class="demos-panel" aria-labelledby="demos-record-title">
                <h2 id="demos-record-title">{tr(lang, "demos-record-title")}</h2>
                <fieldset class="demos-input">
                    <legend>{tr(lang, "demos-input-label")}</legend>
                    { radio(InputMode::Keys, "demos-input-keys", "demos-input-keys") }
                    { radio(InputMode::Click, "demos-input-click", "demos-input-click") }
                </fieldset>
                <label class="toggle" for="demos-noise">
                    <input type="checkbox" id="demos-noise" checked={lab.execution == Execution::LayoutNoise} onchange={on_noise} />
                    {noise_label}
                </label>
                <div class="demos-pair-fields">
                    <WholeField id="demos-start-row" label={tr(lang, "demos-start-row")} value={start.0 as u64} min={0}
                        max={rows.saturating_sub(1)} on_value={dispatch.reform(move |v: u64| DemosMsg::SetStart((v as usize, start.1)))}
                        on_invalid={on_invalid.clone()} />
                    <WholeField id="demos-start-col" label={tr(lang, "demos-start-col")} value={start.1 as u64} min={0}
                        max={cols.saturating_sub(1)} on_value={dispatch.reform(move |v: u64| DemosMsg::SetStart((start.0, v as usize)))}
                        on_invalid={on_invalid.clone()} />
                </div>
                <div class="buttons">
                    <button type="button" onclick={msg(DemosMsg::EndPath)} disabled={!recording}>{tr(lang, "demos-end-path")}</button>
                    <button type="button" onclick={msg(DemosMsg::UndoMove)} disabled={!recording}>{tr(lang, "demos-undo-move")}</button>
                    <button type="button" onclick={msg(DemosMsg::DiscardPath)} disabled={!recording}>{tr(lang, "demos-discard")}</button>
                    <button type="button" onclick={msg(DemosMsg::RemoveLast)} disabled={!has_demos}>{tr(lang, "demos-remove-last")}</button>
                    <button type="button" onclick={msg(DemosMsg::Clear)} disabled={!has_demos}>{tr(lang, "demos-clear")}</button>
                </div>
                <WholeField id="demos-step-cap" label={tr(lang, "demos-step-cap")} value={lab.step_cap as u64} min={1}
                    max={MAX_STEP_CAP as u64} on_value={dispatch.reform(|v: u64| DemosMsg::SetStepCap(v as usize))}
                    on_invalid={on_invalid.clone()} />
                <WholeField id="demos-seed" label={tr(lang, "demos-seed")} value={lab.seed} min={0} max={u64::MAX}
                    on_value={dispatch.reform(DemosMsg::SetSeed)} on_invalid={on_invalid.clone()} />
            </section>
            <section class="demos-panel" aria-labelledby="demos-generate-title">
                <h2 id="demos-generate-title">{tr(lang, "demos-generate-title")}</h2>
                <div class="param">
                    <label for="demos-expert">{tr(lang, "demos-expert-label")}</label>
                    <select id="demos-expert" onchange={on_expert}>
                        { for ExpertChoice::ALL.iter().map(|&e| html! {
                            <option value={e.id()} selected={e == lab.generate.expert}>{tr(lang, e.label())}</option>
                        }) }
                    </select>
                </div>
                if lecturer_missing {
                    <p class="hint">{tr(lang, "demos-lecturer-hint")}</p>
                }
                <NumberSlider id="demos-epsilon" label={tr(lang, "demos-epsilon")} min={0.0} max={1.0} step={0.05}
                    value={lab.generate.epsilon} on_value={dispatch.reform(DemosMsg::SetEpsilon)} on_invalid={on_invalid.clone()} />
                <div class="param demos-starts">
                    <label for="demos-starts">{tr(lang, "demos-starts")}</label>
                    <input type="text" id="demos-starts" value={starts_text(&lab.generate.starts)} onchange={on_starts} />
                </div>
                <div class="buttons">
                    <button type="button" onclick={msg(DemosMsg::AddStart)}>{tr(lang, "demos-add-start")}</button>
                    <button type="button" onclick={msg(DemosMsg::AllStarts)}>{tr(lang, "demos-all-starts")}</button>
                </div>
                <WholeField id="demos-episodes" label={tr(lang, "demos-episodes")} value={lab.generate.episodes as u64} min={1}
                    max={MAX_EPISODES_PER_START as u64} on_value={dispatch.reform(|v: u64| DemosMsg::SetEpisodes(v as usize))}
                    on_invalid={on_invalid.clone()} />
                <WholeField id="demos-gen-seed" label={tr(lang, "demos-gen-seed")} value={lab.generate.seed} min={0} max={u64::MAX}
                    on_value={dispatch.reform(DemosMsg::SetGenerateSeed)} on_invalid={on_invalid.clone()} />
                <div class="buttons">
                    <button type="button" class="primary" onclick={msg(DemosMsg::Generate)}>{tr(lang, "demos-generate")}</button>
                </div>
            </section>
            <section class="demos-panel" aria-labelledby="demos-file-title">
                <h2 id="demos-file-title">{tr(lang, "demos-file-title")}</h2>
                <div class="buttons">
                    <button type="button" onclick={on_save} disabled={!has_demos}>{tr(lang, "demos-save")}</button>
                    <label class="file-button" for="demos-load-file">{tr(lang, "demos-load")}
                        <input type="file" id="demos-load-file" accept=".json,application/json" onchange={on_pick} />
                    </label>
                    <button type="button" onclick={on_link}>{tr(lang, "demos-copy-link")}</button>
                </div>
                if let Some(link) = &lab.share_link {
                    <label class="inline demos-link" for="demos-share-link">{tr(lang, "demos-link-label")}
                        <input type="text" id="demos-share-link" readonly=true value={files::share_url(link, lang)} ref={link_ref.clone()} />
                    </label>
                }
                <p class="hint">{tr(lang, "demos-drop-hint")}</p>
            </section>
        </aside>
    }
}
