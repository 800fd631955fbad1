//! The Plan view: value and policy iteration on a known model. Its state is
//! the core's [`PlanLab`] (mounted with [`use_lab`]); this component turns
//! events into [`PlanMsg`]s and the state into the grid, the explain panel,
//! the charts and the controls, and does the browser's part: the saved
//! state in `localStorage`, the keyboard shortcuts, files in and out.

pub mod charts;
pub mod controls;
pub mod editor;
pub mod exercise;
pub mod explain_panel;
pub mod export;
pub mod legend;
pub mod stepper;

use crate::i18n::{tr, Text};
use crate::plan::embed::Embed;
use crate::plan::exercise_mode::SCORE_KEY;
use crate::plan::keys::{command_for, PlanCommand};
use crate::plan::{Backup, ExerciseMsg, PlanLab, PlanMsg, Score, StepChoice, StepKind};
use crate::ui::files;
use crate::ui::hooks::{now_ms, shortcut_press, use_event_listener, use_file_reading, use_lang, LabHandle, Target};
use crate::ui::palette;
use crate::ui::widgets::grid_view::FULL_OVERLAY_MAX_CELLS;
use crate::ui::widgets::{GridView, HelpRow, NoticeView, ShortcutsHelp, ValuesTable};
use charts::Charts;
use controls::Controls;
use editor::{Editor, Export};
use exercise::ExercisePanel;
use explain_panel::ExplainPanel;
use legend::Legend;
use std::rc::Rc;
use stepper::Stepper;
use wasm_bindgen::JsCast;
use yew::prelude::*;

#[derive(Properties, PartialEq)]
pub struct PlanViewProps {
    pub lab: LabHandle<PlanLab>,
    pub presenter: bool,
    pub on_presenter: Callback<bool>,
    /// Embedded in a slide (`;embed=`): only the grid (and the stepper),
    /// nothing saved, the address left as it is.
    #[prop_or_default]
    pub embed: Option<Embed>,
}

/// The start-up state: the URL fragment, else the saved state; an
/// unreadable saved value is kept under a backup key.
pub fn start() -> PlanLab {
    let hash = web_sys::window()
        .and_then(|w| w.location().hash().ok())
        .unwrap_or_default();
    let stored = files::storage_get(crate::saved::KEY);
    let (mut lab, backup) = PlanLab::start(&hash, stored.as_deref(), js_sys::Date::now(), now_ms);
    if let Some(Backup { key, value }) = backup {
        if !files::storage_set(&key, &value) {
            crate::lab::Lab::apply(&mut lab, PlanMsg::BackupFailed, now_ms());
        }
    }
    lab.exercise.score = Score::decode(files::storage_get(SCORE_KEY).as_deref());
    lab
}

/// The message of a shortcut (presenter mode is the app's, not the view's).
fn plan_msg(command: PlanCommand) -> Option<PlanMsg> {
    Some(match command {
        PlanCommand::Step => PlanMsg::Step(StepKind::Sweep),
        PlanCommand::StepState => PlanMsg::Step(StepKind::State),
        PlanCommand::Back => PlanMsg::Step(StepKind::Back),
        PlanCommand::Evaluate => PlanMsg::Step(StepKind::Evaluate),
        PlanCommand::Improve => PlanMsg::Step(StepKind::Improve),
        PlanCommand::ToggleRun => PlanMsg::ToggleRun,
        PlanCommand::Reset => PlanMsg::Reset,
        PlanCommand::ToggleQ => PlanMsg::ToggleQ,
        PlanCommand::ToggleEdit => PlanMsg::ToggleEdit,
        PlanCommand::ToggleHelp => PlanMsg::ToggleHelp,
        PlanCommand::CloseOverlays => PlanMsg::CloseOverlays,
        PlanCommand::Undo => PlanMsg::Undo,
        PlanCommand::Redo => PlanMsg::Redo,
        PlanCommand::Move(dr, dc) => PlanMsg::MoveSelection(dr as isize, dc as isize),
        PlanCommand::TogglePresenter => return None,
    })
}

#[component]
pub fn PlanView(props: &PlanViewProps) -> Html {
    let handle = &props.lab;
    let dispatch = handle.dispatch.clone();
    let lab = handle.borrow();
    let lang = use_lang();
    let t = |id: &str| tr(lang, id);
    // Keyboard shortcuts, while this view is shown.
    {
        let dispatch = dispatch.clone();
        let policy_iteration = lab.step_choice() == Some(StepChoice::PolicyIteration);
        let (presenter, on_presenter) = (props.presenter, props.on_presenter.clone());
        use_event_listener(Target::Document, "keydown", true, move |e: KeyboardEvent| {
            let Some(command) = shortcut_press(&e).and_then(|press| command_for(&press, policy_iteration)) else {
                return;
            };
            e.prevent_default();
            match plan_msg(command) {
                Some(msg) => dispatch.emit(msg),
                None => on_presenter.emit(!presenter),
            }
        });
    }
    // A paint stroke ends wherever the pointer is released.
    {
        let dispatch = dispatch.clone();
        let painting = lab.editor.stroke.is_some();
        use_event_listener(Target::Window, "pointerup", true, move |_: web_sys::Event| {
            if painting {
                dispatch.emit(PlanMsg::PaintEnd)
            }
        });
    }
    // Autosave the layout, its parameters and "My layouts" on every change;
    // a link in the address bar (opened, or made by Copy link) is replaced by
    // the plain address once the state moves on from it, so a reload brings
    // back the saved state with the user's own edits.
    {
        let deps = (
            lab.problem.grid.clone(),
            lab.saved.clone(),
            lab.problem.preset.clone(),
            lab.prefs,
            lab.step_choice(),
            lab.problem.refining().is_some(),
        );
        let shared = handle.shared();
        let embedded = props.embed.is_some();
        use_effect_with(deps, move |deps| {
            // Saved once the solve has settled, not on every move of a drag;
            // an embedded view saves nothing (it is the lecturer's slide, not
            // their session) and keeps its link for a reload of the frame.
            if deps.5 || embedded {
                return;
            }
            let to_save = crate::saved::encode(&shared.borrow().to_saved());
            if !files::storage_set(crate::saved::KEY, &to_save) {
                web_sys::console::warn_1(&"RL Lab: could not save to localStorage".into());
            }
            files::show_address(&files::page_address());
        });
    }
    // The exercise score is kept between visits.
    let embedded = props.embed.is_some();
    use_effect_with(lab.exercise.score, move |score| {
        if embedded {
            return;
        }
        if !files::storage_set(SCORE_KEY, &score.encode()) {
            web_sys::console::warn_1(&"RL Lab: could not save the exercise score".into());
        }
    });
    let export_annotated = use_state(|| true);
    let reading = use_file_reading();

    let g = &lab.problem.grid;
    let display = &lab.display;
    let scale = palette::scale(
        (0..g.cells().len())
            .filter(|&i| !g.cells()[i].is_wall())
            .map(|i| display.utility[i]),
    );
    let stepping = lab.step_choice().is_some();
    let pi_done = lab.step_choice() == Some(StepChoice::PolicyIteration) && lab.stepping.lecture.is_converged();
    let pi_evaluated = lab.stepping.lecture.phase() == crate::solve::lecture::Phase::Improve;
    // After Resize (pressed below the grid) the grid comes back into view.
    let board = use_node_ref();
    {
        let (board, editing) = (board.clone(), lab.editor.editing);
        use_effect_with((g.rows(), g.cols()), move |_| {
            if let Some(el) = board.cast::<web_sys::Element>().filter(|_| editing) {
                if el.get_bounding_client_rect().top() < 0.0 {
                    el.scroll_into_view();
                }
            }
        });
    }
    let refining = lab.problem.refining().is_some();
    let status = lab.stepping.status().render(lang);
    let cell_series = lab
        .cell_series()
        .map(|(title, values)| (AttrValue::from(title.render(lang)), Rc::new(values)));
    let on_select = dispatch.reform(PlanMsg::ClickCell);
    let on_hover = dispatch.reform(PlanMsg::Hover);
    // A value typed into a field (the terminal's reward) and not yet
    // committed with Enter or Tab is committed first: the value in the box
    // is the value painted. Blurring the field fires its `change` now,
    // before the press is applied (the lab applies messages at once).
    let on_press = {
        let dispatch = dispatch.clone();
        Callback::from(move |at| {
            if let Some(field) = web_sys::window()
                .and_then(|w| w.document())
                .and_then(|d| d.active_element())
                .and_then(|el| el.dyn_into::<web_sys::HtmlInputElement>().ok())
            {
                let _ = field.blur();
            }
            dispatch.emit(PlanMsg::PaintStart(at))
        })
    };
    let on_enter = dispatch.reform(PlanMsg::PaintEnter);
    let on_file = {
        let dispatch = dispatch.clone();
        Callback::from(move |file: web_sys::File| {
            let dispatch = dispatch.clone();
            reading.read(file, move |name, result| {
                dispatch.emit(match result {
                    Ok(text) => PlanMsg::ImportFile { name, text },
                    Err(error) => PlanMsg::Invalid(
                        Text::new("notice-read-failed")
                            .arg("name", name.as_str())
                            .arg("error", error),
                    ),
                })
            });
        })
    };
    let on_export = {
        let annotated = *export_annotated;
        let dispatch = dispatch.clone();
        let shared = handle.shared();
        Callback::from(move |what: Export| {
            let result = export::export(&shared.borrow(), what, annotated, lang);
            if let Err(e) = result {
                dispatch.emit(PlanMsg::Invalid(
                    Text::new("notice-export-failed").arg("error", format!("{e:?}")),
                ));
            }
        })
    };
    // Copy link: the link goes to the clipboard and the address bar.
    let on_copy_link = {
        let (dispatch, shared) = (dispatch.clone(), handle.shared());
        Callback::from(move |()| {
            let url = files::share_url(&shared.borrow().fragment(), lang);
            dispatch.emit(PlanMsg::MakeLink);
            files::show_address(&url);
            let dispatch = dispatch.clone();
            files::copy_to_clipboard(url, move |ok| dispatch.emit(PlanMsg::LinkCopied(ok)));
        })
    };
    let ondragover = Callback::from(|e: DragEvent| e.prevent_default());
    let ondrop = {
        let on_file = on_file.clone();
        Callback::from(move |e: DragEvent| {
            e.prevent_default();
            if let Some(file) = e.data_transfer().and_then(|d| d.files()).and_then(|f| f.get(0)) {
                on_file.emit(file);
            }
        })
    };
    let exercising = lab.exercise.open;
    // The explain panel would give the answer away during an exercise.
    let explain = if exercising { None } else { lab.explanation() };
    let grid_view = html! {
        <GridView grid={g.clone()} utility={display.utility.clone()}
            greedy={display.greedy.clone()} decimals={lab.prefs.decimals}
            current={lab.current()} successors={Rc::new(lab.successors())} selected={lab.selected}
            hover={lab.hover} changed={Rc::new(lab.changed())}
            q={lab.prefs.show_q.then(|| display.q.clone())} on_select={on_select.clone()}
            on_press={on_press.clone()} on_enter={on_enter.clone()} presenter={props.presenter} />
    };
    if let Some(embed) = props.embed {
        return html! {
            <div class="plan embed-view">
                <section class="board" aria-label={t("plan-view")}>
                    <NoticeView notice={lab.notice.clone()} />
                    {grid_view}
                    <p class="status" role="status" aria-live="polite" data-refining={refining.to_string()}>
                        { if stepping { status.clone() } else { lab.problem.status().render(lang) } }
                    </p>
                </section>
                if embed == Embed::Stepper {
                    <aside class="side">
                        <Stepper mode={lab.stepping.mode} status={status} last_event={lab.stepping.last_event.render(lang)}
                            running={lab.stepping.running} speed={lab.stepping.speed} history_len={lab.history_len()}
                            history_view={lab.stepping.history_view} show_q={lab.prefs.show_q}
                            show_equation={lab.prefs.show_equation} coords={lab.prefs.coords} done={pi_done} evaluated={pi_evaluated}
                            on_msg={dispatch.clone()} />
                    </aside>
                }
            </div>
        };
    }
    html! {
        // A wide grid (cliff walking) gets the whole width in presenter mode.
        <div class={classes!("plan", lab.editor.editing.then_some("editing"), (g.cols() * 2 > g.rows() * 3).then_some("wide"))}
            {ondragover} {ondrop}>
            if lab.editor.editing || stepping || exercising {
                <div class="mode-lines">
                    if exercising { <p class="mode-line">{t("exercise-mode-line")}</p> }
                    if lab.editor.editing { <p class="mode-line">{t("mode-editing")}</p> }
                    if stepping { <p class="mode-line">{status.clone()}</p> }
                </div>
            }
            <div class="layout">
                <section class="board" aria-label={t("plan-view")} ref={board}>
                    <NoticeView notice={lab.notice.clone()} />
                    {grid_view}
                    <Legend scale={scale} decimals={lab.prefs.decimals} />
                    if !stepping {
                        // aria-busy: a screen reader hears the answer, not every frame of refining.
                        <p class="status" role="status" data-solve-ms={format!("{:.2}", lab.problem.solve_ms)}
                            data-refining={refining.to_string()} aria-busy={refining.to_string()}>{lab.problem.status().render(lang)}</p>
                    }
                    if g.cells().len() > FULL_OVERLAY_MAX_CELLS {
                        <ValuesTable grid={g.clone()} utility={display.utility.clone()} decimals={lab.prefs.decimals} />
                    }
                    <div class="below">
                        if let Some(e) = explain {
                            <ExplainPanel grid={g.clone()} record={Rc::new(e.record)} combine={e.combine}
                                coords={lab.prefs.coords} show_equation={lab.prefs.show_equation}
                                context={e.context} on_hover={on_hover} />
                        } else if !exercising {
                            <p class="hint">{t("explain-hint")}</p>
                        }
                        if stepping {
                            <Charts residuals={Rc::new(lab.residuals())} threshold={lab.threshold()} cell={cell_series} />
                        }
                    </div>
                </section>
                <aside class="side">
                    if exercising {
                        <ExercisePanel mode={Rc::new(lab.exercise.clone())} grid={g.clone()} preset={lab.problem.preset.clone()}
                            coords={lab.prefs.coords} share_link={lab.share_link.as_ref().map(|f| files::share_url(f, lang))}
                            link_copied={lab.link_copied} on_copy_link={on_copy_link.clone()} on_msg={dispatch.clone()} />
                    } else {
                        <div class="buttons exercise-open">
                            <button type="button" onclick={dispatch.reform(|_| PlanMsg::Exercise(ExerciseMsg::Open))}>{t("exercise-open")}</button>
                        </div>
                    }
                    <Controls preset={lab.problem.preset.clone()} params={*g.params()} max_noise={g.max_noise()}
                        decimals={lab.prefs.decimals} on_msg={dispatch.clone()} />
                    if !exercising {
                    <Stepper mode={lab.stepping.mode} status={status} last_event={lab.stepping.last_event.render(lang)}
                        running={lab.stepping.running} speed={lab.stepping.speed} history_len={lab.history_len()}
                        history_view={lab.stepping.history_view} show_q={lab.prefs.show_q}
                        show_equation={lab.prefs.show_equation} coords={lab.prefs.coords} done={pi_done} evaluated={pi_evaluated}
                        on_msg={dispatch.clone()} />
                    <Editor editing={lab.editor.editing} tool={lab.editor.tool}
                        confirm_replace={lab.editor.confirm_replace.clone().map(AttrValue::from)}
                        terminal_value={lab.editor.terminal_value} reward_value={lab.editor.reward_value}
                        rows={g.rows()} cols={g.cols()}
                        can_undo={lab.editor.history.can_undo()} can_redo={lab.editor.history.can_redo()}
                        text_box={lab.editor.text_box.clone()} saved={lab.saved.iter().map(|l| l.name.clone()).collect::<Vec<_>>()}
                        share_link={lab.share_link.as_ref().map(|f| files::share_url(f, lang))} link_copied={lab.link_copied}
                        on_copy_link={on_copy_link} export_annotated={*export_annotated}
                        on_msg={dispatch.clone()} on_export={on_export}
                        on_toggle_annotated={let a = export_annotated.clone(); Callback::from(move |_| a.set(!*a))}
                        on_file={on_file.clone()} />
                    }
                </aside>
            </div>
            if lab.help_open {
                <ShortcutsHelp on_close={dispatch.reform(|()| PlanMsg::CloseOverlays)}
                    rows={crate::plan::keys::active(lab.step_choice() == Some(StepChoice::PolicyIteration)).map(HelpRow::from).collect::<Vec<_>>()} />
            }
        </div>
    }
}
