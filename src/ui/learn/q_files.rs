//! The Learn view's Q table files: download learner 1's Q (`rl-lab-q-table`
//! JSON, the format of `rl-lab learn … --save-q`), load one back to compare
//! with it or to continue learning from it. The reading and checking is the
//! core's ([`LearnMsg::LoadQTable`]); this only moves the file's text.

use crate::i18n::tr;
use crate::learn::lab::{LearnLab, LearnMsg, QLoad};
use crate::ui::files;
use crate::ui::hooks::{use_file_reading, use_lang, LabHandle};
use yew::prelude::*;

#[derive(Properties, PartialEq)]
pub struct QFilesProps {
    pub lab: LabHandle<LearnLab>,
}

#[component]
pub fn QFiles(props: &QFilesProps) -> Html {
    let lang = use_lang();
    let dispatch = props.lab.dispatch.clone();
    let reading = use_file_reading();
    let on_file = |how: QLoad| {
        let (dispatch, reading) = (dispatch.clone(), reading.clone());
        Callback::from(move |e: Event| {
            let Some(file) = files::chosen_file(&e) else {
                return;
            };
            let dispatch = dispatch.clone();
            reading.read(file, move |name, result| {
                dispatch.emit(match result {
                    Ok(text) => LearnMsg::LoadQTable { name, text, how },
                    Err(reason) => LearnMsg::FileError { name, reason },
                })
            });
        })
    };
    let download = {
        let (shared, dispatch) = (props.lab.shared(), dispatch.clone());
        Callback::from(move |_: MouseEvent| {
            let (name, json) = {
                let lab = shared.borrow();
                (lab.q_table_file_name(0), lab.q_table_json(0))
            };
            if let Some(json) = json {
                if let Err(e) = files::download_text(&name, "application/json", &json) {
                    dispatch.emit(LearnMsg::FileError {
                        name,
                        reason: format!("{e:?}"),
                    });
                }
            }
        })
    };
    let has_learner = !props.lab.borrow().sessions.is_empty();
    html! {
        <section class="learn-q-files" aria-labelledby="learn-q-files-title">
            <h2 id="learn-q-files-title">{tr(lang, "learn-q-files")}</h2>
            <div class="buttons">
                <button type="button" onclick={download} disabled={!has_learner}>{tr(lang, "learn-download-q")}</button>
                <label class="file-button" for="learn-load-q-compare">{tr(lang, "learn-load-q-compare")}
                    <input type="file" id="learn-load-q-compare" accept=".json,application/json"
                        onchange={on_file(QLoad::Compare)} /></label>
                <label class="file-button" for="learn-load-q-continue">{tr(lang, "learn-load-q-continue")}
                    <input type="file" id="learn-load-q-continue" accept=".json,application/json"
                        onchange={on_file(QLoad::Continue)} /></label>
            </div>
            <p class="hint">{tr(lang, "learn-q-files-note")}</p>
        </section>
    }
}
