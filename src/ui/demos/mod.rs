//! The Demonstrations view: learning from demonstrations on the Plan view's
//! layout. Its state is the core's [`DemosLab`] (mounted in the root
//! `App`); this component turns keys, clicks, files and links into
//! [`DemosMsg`]s and the state into three parts —
//!
//! 1. the demonstrations: a grid with the demonstrated paths and their
//!    counts (and the path being recorded), beside the panels to record,
//!    generate, save, load and share them ([`panels`]);
//! 2. behaviour cloning and inverse RL side by side on the same layout: the
//!    clone's arrows with the unseen cells hatched, π̂ on the inferred
//!    reward, and the truth (π* on the layout's reward), with "run the clone
//!    and π̂" animated from the start cell ([`compare`]);
//! 3. inside inverse RL: the expert's and the learner's state-visitation
//!    frequencies and their difference, and the learning curve (MaxEnt's
//!    log-likelihood of the demonstrated actions, the projection's
//!    distance) ([`inside`]).

pub mod board;
pub mod chart;
pub mod compare;
pub mod inside;
pub mod panels;

use crate::demos::lab::{DemosLab, DemosMsg};
use crate::gridworld::{Action, Cell, Gridworld};
use crate::i18n::{fmt_num, tr, Lang, Text};
use crate::solve::Greedy;
use crate::ui::hooks::{use_event_listener, use_file_reading, use_lang, uses_key, LabHandle, Target};
use crate::ui::widgets::NoticeView;
use board::{Board, Layer};
use std::cell::RefCell;
use std::rc::Rc;
use yew::prelude::*;

/// The preset the view offers for inverse RL.
pub const IRL_PRESET: &str = "irl-goal-pit";

#[derive(Properties, PartialEq)]
pub struct DemosViewProps {
    pub lab: LabHandle<DemosLab>,
    /// The Plan view's layout with its parameters.
    pub layout: Rc<Gridworld>,
    /// The Plan view's preset id (empty for an edited or linked layout).
    pub preset: AttrValue,
    /// The Plan view's own arrows ("Policy evaluation: my arrows"), when set.
    pub arrows: Option<Rc<Vec<Option<Action>>>>,
    /// Asks the Plan view for a preset.
    pub on_preset: Callback<String>,
}

/// Greedy ties as the grid view draws them.
pub fn greedy_from(ties: impl Iterator<Item = Vec<Action>>) -> Greedy {
    let ties: Vec<Vec<usize>> = ties.map(|t| t.into_iter().map(Action::index).collect()).collect();
    Greedy {
        action: ties.iter().map(|t| t.first().copied()).collect(),
        ties,
    }
}

/// No arrows on any of `n` cells.
pub fn no_arrows(n: usize) -> Greedy {
    Greedy {
        action: vec![None; n],
        ties: vec![Vec::new(); n],
    }
}

/// The spoken names of `actions`, "up / right".
pub fn action_names(lang: Lang, actions: &[Action]) -> String {
    actions
        .iter()
        .map(|&a| crate::demos::words::action(a).render(lang))
        .collect::<Vec<_>>()
        .join(" / ")
}

/// Labels made for a board in a language at a demonstrations version.
type LabelCache = Vec<(&'static str, Lang, u64, Rc<Vec<String>>)>;

thread_local! {
    /// Labels already made, by board, language and demonstrations version
    /// (which changes with every layout too): a 30 × 30 grid has 900 of them.
    static LABELS: RefCell<LabelCache> = const { RefCell::new(Vec::new()) };
}

/// The labels `make` gives, made once per board, language and `version`.
pub fn cached(
    board: &'static str,
    lang: Lang,
    version: u64,
    make: impl FnOnce() -> Rc<Vec<String>>,
) -> Rc<Vec<String>> {
    let hit = LABELS.with(|c| {
        c.borrow()
            .iter()
            .find(|(b, l, v, _)| *b == board && *l == lang && *v == version)
            .map(|(_, _, _, labels)| labels.clone())
    });
    if let Some(labels) = hit {
        return labels;
    }
    let labels = make();
    LABELS.with(|c| {
        let mut c = c.borrow_mut();
        c.retain(|(b, _, _, _)| *b != board);
        c.push((board, lang, version, labels.clone()));
    });
    labels
}

/// Every cell's name ("row 2, col 0"), and the labels of walls and terminals.
fn cell_words(lang: Lang, version: u64, g: &Gridworld) -> (Rc<Vec<String>>, Rc<Vec<String>>) {
    let names = cached("names", lang, version, || {
        Rc::new(
            (0..g.cells().len())
                .map(|i| crate::demos::words::cell(g.position(i)).render(lang))
                .collect(),
        )
    });
    let fixed = cached("fixed", lang, version, || {
        Rc::new(
            (0..g.cells().len())
                .map(|i| {
                    let cell = Text::verbatim(names[i].clone());
                    match g.cells()[i] {
                        Cell::Wall => Text::new("demos-cell-wall").arg("cell", cell).render(lang),
                        Cell::Terminal(r) => Text::new("demos-cell-terminal")
                            .arg("cell", cell)
                            .arg("reward", crate::demos::words::signed(r))
                            .render(lang),
                        _ => String::new(),
                    }
                })
                .collect(),
        )
    });
    (names, fixed)
}

/// Every cell's spoken label: walls and terminals alike on every board,
/// open cells as `open` says (given the cell's index and name).
pub fn cell_labels(
    lang: Lang,
    version: u64,
    g: &Gridworld,
    mut open: impl FnMut(usize, &str) -> String,
) -> Rc<Vec<String>> {
    let (names, fixed) = cell_words(lang, version, g);
    Rc::new(
        (0..g.cells().len())
            .map(|i| {
                if g.cells()[i].is_open() {
                    open(i, &names[i])
                } else {
                    fixed[i].clone()
                }
            })
            .collect(),
    )
}

/// The labels of a board of values: "row 2, col 4: R̂ (normalised) 1.000,
/// the policy goes right" — the message rendered once, filled in per cell.
pub fn value_labels(
    lang: Lang,
    version: u64,
    g: &Gridworld,
    what: &'static str,
    values: &[f64],
    ties: &[Vec<usize>],
) -> Rc<Vec<String>> {
    let (names, fixed) = cell_words(lang, version, g);
    let template = |id: &'static str| {
        Text::new(id)
            .arg("cell", "\u{1}")
            .arg("what", Text::new(what))
            .arg("value", "\u{2}")
            .arg("action", "\u{3}")
            .render(lang)
    };
    let (plain, arrow) = (template("demos-cell-value"), template("demos-cell-value-arrow"));
    let actions = Action::ALL.map(|a| crate::demos::words::action(a).render(lang));
    Rc::new(
        (0..g.cells().len())
            .map(|i| {
                if g.cells()[i].is_wall() {
                    return fixed[i].clone();
                }
                let value = spoken(lang, values.get(i).copied().unwrap_or(0.0));
                let t = ties.get(i).filter(|t| !t.is_empty());
                let filled = match t {
                    Some(t) => {
                        let names: Vec<&str> = t.iter().map(|&a| actions[a % 4].as_str()).collect();
                        arrow.replace('\u{3}', &names.join(" / "))
                    }
                    None => plain.clone(),
                };
                filled.replace('\u{1}', &names[i]).replace('\u{2}', &value)
            })
            .collect(),
    )
}

/// A number for a spoken label.
pub fn spoken(lang: Lang, v: f64) -> String {
    fmt_num(lang, v, 3)
}

#[component]
pub fn DemosView(props: &DemosViewProps) -> Html {
    let handle = &props.lab;
    let dispatch = handle.dispatch.clone();
    let lang = use_lang();
    // The Plan view's layout and arrows, whenever this view is shown or they change.
    {
        let dispatch = dispatch.clone();
        use_effect_with(props.layout.clone(), move |layout| {
            dispatch.emit(DemosMsg::Layout(layout.clone()))
        });
    }
    {
        let dispatch = dispatch.clone();
        use_effect_with(props.arrows.clone(), move |arrows| {
            dispatch.emit(DemosMsg::LecturerArrows(arrows.clone()))
        });
    }
    // The keys record, while this view is shown.
    {
        let dispatch = dispatch.clone();
        use_event_listener(Target::Document, "keydown", true, move |e: KeyboardEvent| {
            if e.ctrl_key() || e.meta_key() || e.alt_key() || uses_key(&e) {
                return;
            }
            let msg = match e.key().as_str() {
                "ArrowUp" => DemosMsg::Key(Action::Up),
                "ArrowRight" => DemosMsg::Key(Action::Right),
                "ArrowDown" => DemosMsg::Key(Action::Down),
                "ArrowLeft" => DemosMsg::Key(Action::Left),
                "Enter" => DemosMsg::EndPath,
                "Backspace" => DemosMsg::UndoMove,
                "Escape" => DemosMsg::DiscardPath,
                _ => return,
            };
            e.prevent_default();
            dispatch.emit(msg);
        });
    }
    let reading = use_file_reading();
    let on_file = {
        let dispatch = dispatch.clone();
        Callback::from(move |file: web_sys::File| {
            let dispatch = dispatch.clone();
            reading.read(file, move |name, result| {
                dispatch.emit(match result {
                    Ok(text) => DemosMsg::Load { name, text },
                    Err(error) => DemosMsg::Invalid(
                        Text::new("demos-read-failed")
                            .arg("name", Text::verbatim(name))
                            .arg("error", Text::verbatim(error)),
                    ),
                })
            });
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
    let lab = handle.borrow();
    let Some(g) = lab.grid().cloned() else {
        return html! {
            <section class="demos" aria-label={tr(lang, "demos-view-label")}>
                <NoticeView notice={lab.notice.clone()} />
                <p class="hint">{tr(lang, "demos-loading")}</p>
            </section>
        };
    };
    let n = g.cells().len();
    let demos = lab.demonstrations();
    let counts = lab.counts().clone();
    // --- the demonstrations board
    let current: Vec<(usize, usize)> = lab
        .recording()
        .map(|(t, at)| t.steps.iter().map(|s| s.cell()).chain([at]).collect())
        .unwrap_or_default();
    let paths_layer = Rc::new(Layer {
        opaque: true,
        terminals: true,
        edges: Rc::new(counts.edges.clone()),
        current,
        walk: Vec::new(),
        walk_colour: crate::ui::draw::demos::AGENT_COLOUR,
        agent: Some(lab.agent()),
        start: Some(lab.start()),
        unseen: Rc::new(Vec::new()),
    });
    let visits: Rc<Vec<f64>> = Rc::new(counts.visits.iter().map(|&v| v as f64).collect());
    let version = lab.demos_version;
    let paths_labels = cached("paths", lang, version, || {
        cell_labels(lang, version, &g, |i, name| {
            Text::new("demos-cell-paths")
                .arg("cell", name)
                .arg("visits", counts.visits[i])
                .arg("steps", counts.steps_in(i))
                .render(lang)
        })
    });
    let paths_data = Rc::new(vec![
        ("data-visits", counts.visits.iter().map(|v| v.to_string()).collect()),
        ("data-steps", (0..n).map(|i| counts.steps_in(i).to_string()).collect()),
    ]);
    let recording = lab.recording().is_some();
    // Every recorded move adds one, a move taken back removes one (for the tests).
    let moves = demos.total_steps() + lab.recording().map_or(0, |(t, _)| t.steps.len());
    let agent = lab.agent();
    let (seen, open) = lab.coverage();
    let on_board_click = dispatch.reform(DemosMsg::ClickCell);
    let pending = lab.pending_layout().map(|p| {
        let d = dispatch.clone();
        html! {
            <div class="notice" role="status">
                {Text::new("demos-pending-line").arg("name", Text::verbatim(p.name())).render(lang)}{" "}
                <button type="button" onclick={Callback::from(move |_| d.emit(DemosMsg::UseNewLayout))}>
                    {tr(lang, "demos-use-new-layout")}</button>
            </div>
        }
    });
    let goal_pit = (props.preset.as_str() != IRL_PRESET).then(|| {
        let on_preset = props.on_preset.clone();
        html! {
            <button type="button" class="demos-preset" onclick={Callback::from(move |_| on_preset.emit(IRL_PRESET.to_string()))}>
                {tr(lang, "demos-goal-pit")}</button>
        }
    });
    let hint = match lab.input {
        crate::demos::lab::InputMode::Keys => tr(lang, "demos-hint-keys"),
        crate::demos::lab::InputMode::Click => tr(lang, "demos-hint-click"),
    };
    html! {
        <section class="demos" aria-label={tr(lang, "demos-view-label")} {ondragover} {ondrop}
            data-demonstrations={demos.len().to_string()} data-steps={demos.total_steps().to_string()}
            data-recording={recording.to_string()} data-moves={moves.to_string()} data-agent={format!("{},{}", agent.0, agent.1)}
            data-start={format!("{},{}", lab.start().0, lab.start().1)} data-seen={seen.to_string()}
            data-open={open.to_string()} data-busy={(!lab.idle()).to_string()}>
            <div class="demos-top">
                <section class="demos-main" aria-labelledby="demos-board-title">
                    <div class="demos-head">
                        <h2 id="demos-board-title">{tr(lang, "demos-board-title")}</h2>
                        { for goal_pit }
                    </div>
                    <NoticeView notice={lab.notice.clone()} />
                    { for pending }
                    <p class="status demos-summary" role="status">{lab.summary().render(lang)}</p>
                    <Board class={classes!("demos-paths")} grid={g.clone()} utility={visits} greedy={Rc::new(no_arrows(n))}
                        decimals={0} label={AttrValue::from(Text::new("demos-board-label").arg("name", Text::verbatim(g.name())).render(lang))}
                        cell_labels={paths_labels} cell_data={paths_data} layer={Some(paths_layer)} on_select={on_board_click} />
                    <p class="status demos-record-status" role="status">{lab.record_status().render(lang)}</p>
                    <p class="hint">{hint}</p>
                </section>
                <panels::SidePanels lab={handle.clone()} on_file={on_file} />
            </div>
            <compare::CompareSection lab={handle.clone()} />
            <inside::InsideSection lab={handle.clone()} />
        </section>
    }
}

/// The Demonstrations view in its own module (`src/bin/rl-lab-demos.rs`).
pub struct DemosModule;

impl crate::ui::guest::GuestView for DemosModule {
    type L = DemosLab;
    const TAB: crate::ui::Tab = crate::ui::Tab::Demos;
    /// From the link the page was opened with (its `;demos=` part, if any).
    fn start(props: &crate::view_module::Props) -> DemosLab {
        DemosLab::from_fragment(&props.link.fragment)
    }
    fn view(
        lab: &LabHandle<DemosLab>,
        props: &crate::view_module::Props,
        host: &Callback<crate::view_module::ViewEvent>,
    ) -> Html {
        let on_preset = host.reform(|id| crate::view_module::ViewEvent::Preset { id });
        html! {
            <DemosView lab={lab.clone()} layout={props.layout.clone()} preset={AttrValue::from(props.preset.clone())}
                arrows={props.arrows.clone()} {on_preset} />
        }
    }
    /// A link to this view pasted into the address bar opens its demonstrations.
    fn open_link(lab: &LabHandle<DemosLab>, fragment: &str) {
        if crate::share::extra(fragment, "tab").as_deref() == Some(crate::ui::Tab::Demos.id()) {
            lab.dispatch.emit(DemosMsg::OpenLink(fragment.to_string()));
        }
    }
}
