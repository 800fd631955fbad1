//! The exercise panel of the Plan view: the question's controls, the
//! question in words, the answer box (or four direction buttons for "predict
//! the arrow"), the verdict with its diagnosis, the worked update on
//! request, the running score and, on a preset that has them, the
//! parameter puzzles. The state is the core's [`ExerciseMode`].

use crate::exercise::puzzle::{self, PuzzleOutcome};
use crate::exercise::worked::{short, subscript};
use crate::exercise::{Ask, Diagnosis, Exercise, Expected, Solver, Stage};
use crate::gridworld::coords::CoordStyle;
use crate::gridworld::{Action, Gridworld};
use crate::i18n::{fmt_num, localise_number, tr, Lang, Text};
use crate::plan::exercise_mode::{self, MAX_VIEW_DECIMALS, MAX_VIEW_SWEEP};
use crate::plan::{ExerciseMode, ExerciseMsg, PlanMsg, QuestionKind};
use crate::ui::hooks::use_lang;
use std::rc::Rc;
use web_sys::{HtmlInputElement, HtmlSelectElement};
use yew::prelude::*;

#[derive(Properties, PartialEq)]
pub struct ExercisePanelProps {
    pub mode: Rc<ExerciseMode>,
    pub grid: Rc<Gridworld>,
    pub preset: String,
    pub coords: CoordStyle,
    /// The last share link made (the whole address), and whether it reached the clipboard.
    pub share_link: Option<String>,
    pub link_copied: Option<bool>,
    pub on_copy_link: Callback<()>,
    pub on_msg: Callback<PlanMsg>,
}

/// "up or right" in `lang`.
fn actions_in(lang: Lang, actions: &[Action]) -> String {
    let or = format!(" {} ", tr(lang, "word-or"));
    actions
        .iter()
        .map(|a| tr(lang, a.label()))
        .collect::<Vec<_>>()
        .join(&or)
}

/// An expected value (a number or the greedy actions) in `lang`.
fn expected_in(lang: Lang, e: &Expected, decimals: usize) -> String {
    match e {
        Expected::Number(x) => fmt_num(lang, *x, decimals),
        Expected::Actions(a) => actions_in(lang, a),
    }
}

/// The question in words: the setting, what is asked, what the grid shows.
fn prompt(lang: Lang, e: &Exercise, label: &dyn Fn(usize) -> String) -> String {
    let q = e.question();
    let what = e.quantity(label);
    let cell = label(e.state());
    let evaluation = matches!(q.solver, Solver::Evaluation(_));
    let setting = match (evaluation, q.stage) {
        (true, _) => Text::new("exercise-setting-evaluation"),
        (false, Stage::Sweep(_)) => Text::new("exercise-setting-sweep"),
        (false, Stage::FixedPoint) => Text::new("exercise-setting-fixed"),
    };
    let ask = match (q.ask, q.stage) {
        (Ask::Utility, Stage::Sweep(k)) => Text::new("exercise-ask-utility").arg("k", k),
        (Ask::Utility, Stage::FixedPoint) => Text::new("exercise-ask-fixed"),
        (Ask::QValue(a), Stage::Sweep(k)) => Text::new("exercise-ask-q")
            .arg("k", k)
            .arg("action", tr(lang, a.label())),
        (Ask::QValue(a), Stage::FixedPoint) => Text::new("exercise-ask-q-fixed").arg("action", tr(lang, a.label())),
        (Ask::GreedyAction, Stage::Sweep(k)) => Text::new("exercise-ask-arrow").arg("k", k),
        (Ask::GreedyAction, Stage::FixedPoint) => Text::new("exercise-ask-arrow-fixed"),
    }
    .arg("what", what.as_str())
    .arg("cell", cell.as_str());
    let pi = if evaluation { "^π" } else { "" };
    let values = match q.stage {
        Stage::Sweep(k) if q.ask == Ask::GreedyAction => format!("U{pi}{}", subscript(k)),
        Stage::Sweep(k) => format!("U{pi}{}", subscript(k - 1)),
        Stage::FixedPoint if evaluation => "U^π".to_string(),
        Stage::FixedPoint => "U*".to_string(),
    };
    let mut parts = vec![
        setting.render(lang),
        ask.render(lang),
        Text::new("exercise-grid-shows").arg("values", values).render(lang),
    ];
    if q.ask != Ask::GreedyAction {
        parts.push(
            Text::new("exercise-decimals")
                .arg("n", usize::from(q.decimals))
                .render(lang),
        );
    }
    parts.join(" ")
}

/// What one diagnosis says about the student's number.
fn why(lang: Lang, e: &Exercise, d: Diagnosis, value: &Expected) -> String {
    let q = e.question();
    let p = e.grid().params();
    let decimals = usize::from(q.decimals) + 2;
    let mut t = Text::new(exercise_mode::diagnosis_id(d)).arg("value", expected_in(lang, value, decimals));
    match d {
        Diagnosis::NoDiscount => t = t.arg("gamma", localise_number(lang, &short(p.discount))),
        Diagnosis::NoNoise => t = t.arg("success", localise_number(lang, &short(1.0 - p.noise))),
        Diagnosis::WrongSweep => {
            let prev = match q.stage {
                Stage::Sweep(k) if q.ask == Ask::GreedyAction => k,
                Stage::Sweep(k) => k - 1,
                Stage::FixedPoint => 0,
            };
            t = t.arg("prev", prev);
        }
        Diagnosis::WrongAction => {
            if let Ask::QValue(a) = q.ask {
                t = t.arg("action", tr(lang, a.label()));
            }
        }
        _ => {}
    }
    t.render(lang)
}

/// The puzzle's verdict in words.
fn puzzle_words(
    lang: Lang,
    grid: &Gridworld,
    coords: CoordStyle,
    outcome: &PuzzleOutcome,
    asked_impossible: bool,
) -> String {
    let verdict = match (asked_impossible, outcome.achieved) {
        (true, true) => Text::new("exercise-puzzle-right-impossible"),
        (true, false) => Text::new("exercise-puzzle-wrong-impossible"),
        (false, true) => Text::new("exercise-puzzle-achieved").arg("steps", outcome.path.len().saturating_sub(1)),
        (false, false) => Text::new("exercise-puzzle-missed"),
    };
    let mut words = verdict.render(lang);
    if !asked_impossible {
        let end = match outcome.ends_at {
            Some([r, c]) if r < grid.rows() && c < grid.cols() => {
                Text::new("exercise-puzzle-ends").arg("cell", coords.format(grid, r, c))
            }
            _ => Text::new("exercise-puzzle-loops"),
        };
        words.push(' ');
        words.push_str(&end.render(lang));
    }
    words
}

#[component]
pub fn ExercisePanel(props: &ExercisePanelProps) -> Html {
    let lang = use_lang();
    let t = |id: &'static str| tr(lang, id);
    let m = &*props.mode;
    let g = &*props.grid;
    let coords = props.coords;
    let label = |s: usize| {
        let (r, c) = g.position(s);
        coords.format(g, r, c)
    };
    let emit = {
        let on = props.on_msg.clone();
        move |msg: ExerciseMsg| on.emit(PlanMsg::Exercise(msg))
    };
    let send = |msg: ExerciseMsg| {
        let emit = emit.clone();
        Callback::from(move |_| emit(msg.clone()))
    };
    let on_kind = {
        let emit = emit.clone();
        Callback::from(move |e: Event| {
            let s: HtmlSelectElement = e.target_unchecked_into();
            if let Some(k) = QuestionKind::parse(&s.value()) {
                emit(ExerciseMsg::SetKind(k));
            }
        })
    };
    let on_sweep = {
        let emit = emit.clone();
        Callback::from(move |e: Event| {
            let s: HtmlSelectElement = e.target_unchecked_into();
            if let Ok(k) = s.value().parse::<usize>() {
                emit(ExerciseMsg::SetSweep(k));
            }
        })
    };
    let on_action = {
        let emit = emit.clone();
        Callback::from(move |e: Event| {
            let s: HtmlSelectElement = e.target_unchecked_into();
            if let Some(a) = Action::parse(&s.value()) {
                emit(ExerciseMsg::SetAction(a));
            }
        })
    };
    let on_decimals = {
        let emit = emit.clone();
        Callback::from(move |e: Event| {
            let s: HtmlSelectElement = e.target_unchecked_into();
            if let Ok(d) = s.value().parse::<u8>() {
                emit(ExerciseMsg::SetDecimals(d));
            }
        })
    };
    let on_answer = {
        let emit = emit.clone();
        Callback::from(move |e: InputEvent| {
            let i: HtmlInputElement = e.target_unchecked_into();
            emit(ExerciseMsg::EditAnswer(i.value()));
        })
    };
    let on_submit = {
        let emit = emit.clone();
        Callback::from(move |e: SubmitEvent| {
            e.prevent_default();
            emit(ExerciseMsg::Check);
        })
    };
    let on_puzzle = {
        let emit = emit.clone();
        Callback::from(move |e: Event| {
            let s: HtmlSelectElement = e.target_unchecked_into();
            let v = s.value();
            emit(ExerciseMsg::SetPuzzle((!v.is_empty()).then_some(v)));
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
    let puzzles: Vec<&'static puzzle::Puzzle> = puzzle::PUZZLES.iter().filter(|p| p.preset == props.preset).collect();
    let puzzle = m.puzzle.filter(|p| p.preset == props.preset);
    let kind = m.kind;
    let controls = html! {
        <div class="exercise-controls">
            <div class="field"><label for="exercise-kind">{t("exercise-kind-label")}</label>
                <select id="exercise-kind" onchange={on_kind}>
                    { for QuestionKind::ALL.iter().map(|k| html! {
                        <option value={k.id()} selected={*k == kind}>{t(k.label())}</option>
                    }) }
                </select>
            </div>
            if kind.has_sweep() {
                <div class="field"><label for="exercise-sweep">{t("exercise-sweep-label")}</label>
                    <select id="exercise-sweep" onchange={on_sweep}>
                        { for (1..=MAX_VIEW_SWEEP).map(|k| html! {
                            <option value={k.to_string()} selected={k == m.sweep}>{k}</option>
                        }) }
                    </select>
                </div>
            }
            if kind == QuestionKind::QValue {
                <div class="field"><label for="exercise-action">{t("exercise-action-label")}</label>
                    <select id="exercise-action" onchange={on_action}>
                        { for Action::ALL.iter().map(|a| html! {
                            <option value={a.name()} selected={*a == m.action}>{t(a.label())}</option>
                        }) }
                    </select>
                </div>
            }
            if kind != QuestionKind::Arrow {
                <div class="field"><label for="exercise-decimals">{t("exercise-decimals-label")}</label>
                    <select id="exercise-decimals" onchange={on_decimals}>
                        { for (0..=MAX_VIEW_DECIMALS).map(|d| html! {
                            <option value={d.to_string()} selected={d == m.decimals}>{d}</option>
                        }) }
                    </select>
                </div>
            }
        </div>
    };
    let question = match (&m.exercise, &m.problem) {
        (_, Some(problem)) => html! { <p class="notice error" role="alert">{problem.render(lang)}</p> },
        (None, None) => html! { <p class="hint">{t("exercise-pick")}</p> },
        (Some(e), None) => {
            let decimals = usize::from(e.question().decimals);
            let answer_box = if e.question().ask == Ask::GreedyAction {
                html! {
                    <div class="exercise-arrows" role="group" aria-labelledby="exercise-prompt">
                        { for Action::ALL.iter().map(|&a| {
                            let glyph = match a {
                                Action::Up => "↑",
                                Action::Right => "→",
                                Action::Down => "↓",
                                Action::Left => "←",
                            };
                            html! {
                                <button type="button" class="exercise-arrow" aria-label={t(a.label())}
                                    title={t(a.label())} onclick={send(ExerciseMsg::Predict(a))}>{glyph}</button>
                            }
                        }) }
                    </div>
                }
            } else {
                html! {
                    <form class="exercise-answer" onsubmit={on_submit}>
                        <label for="exercise-answer">{t("exercise-answer-label")}</label>
                        <input type="text" id="exercise-answer" inputmode="decimal" autocomplete="off"
                            aria-describedby="exercise-prompt" value={m.answer.clone()} oninput={on_answer} />
                        <button type="submit" class="primary">{t("exercise-check")}</button>
                    </form>
                }
            };
            let verdict = m.checked.as_ref().map(|c| {
                let v = &c.verdict;
                let what = e.quantity(&label);
                let answer = match e.question().ask {
                    Ask::GreedyAction => Action::parse(&c.answer)
                        .map(|a| tr(lang, a.label()))
                        .unwrap_or_else(|| c.answer.clone()),
                    _ => localise_number(lang, &c.answer),
                };
                let head = if v.correct {
                    Text::new("exercise-correct")
                        .arg("what", what.as_str())
                        .arg("expected", expected_in(lang, &v.expected, decimals))
                } else {
                    Text::new("exercise-wrong")
                        .arg("what", what.as_str())
                        .arg("answer", answer)
                };
                let reasons: Vec<String> = if v.correct {
                    Vec::new()
                } else if v.findings.is_empty() {
                    vec![tr(lang, "exercise-why-unknown")]
                } else {
                    v.findings.iter().map(|f| why(lang, e, f.diagnosis, &f.value)).collect()
                };
                let names: Vec<&str> = v.diagnosis.iter().map(|d| d.name()).collect();
                html! {
                    <div class={classes!("exercise-verdict", if v.correct { "correct" } else { "wrong" })}
                        data-correct={v.correct.to_string()} data-diagnosis={names.join(" ")}>
                        <p class="exercise-verdict-head">{head.render(lang)}</p>
                        { for reasons.into_iter().map(|r| html! { <p>{r}</p> }) }
                    </div>
                }
            });
            let worked = e.worked().to_text(&label, decimals + 2);
            html! {
                <>
                    <p class="exercise-prompt" id="exercise-prompt">{prompt(lang, e, &label)}</p>
                    {answer_box}
                    if let Some(err) = &m.answer_error {
                        <p class="notice error" role="alert">{err.render(lang)}</p>
                    }
                    <div class="exercise-result" role="status" aria-live="polite">
                        { verdict.unwrap_or_default() }
                    </div>
                    <button type="button" aria-expanded={m.show_worked.to_string()} aria-controls="exercise-worked"
                        onclick={send(ExerciseMsg::ToggleWorked)}>
                        {t(if m.show_worked { "exercise-hide-worked" } else { "exercise-show-worked" })}
                    </button>
                    if m.show_worked {
                        <div id="exercise-worked" class="exercise-worked">
                            <h3>{t("exercise-worked-title")}</h3>
                            <pre>{worked}</pre>
                            <p>{Text::new("exercise-correct").arg("what", e.quantity(&label)).arg("expected", expected_in(lang, e.expected(), decimals)).render(lang)}</p>
                        </div>
                    }
                </>
            }
        }
    };
    let puzzle_part = (!puzzles.is_empty()).then(|| {
        let outcome = m.puzzle_outcome.as_ref().map(|r| match r {
            Ok(o) => {
                let asked_impossible = m.puzzle_not_possible;
                html! { <p data-achieved={o.achieved.to_string()}>{puzzle_words(lang, g, coords, o, asked_impossible)}</p> }
            }
            Err(e) => html! { <p class="notice error" role="alert">{e.render(lang)}</p> },
        });
        html! {
            <section class="exercise-puzzle" aria-labelledby="exercise-puzzle-title">
                <h3 id="exercise-puzzle-title">{t("exercise-puzzle-title")}</h3>
                <div class="field"><label for="exercise-puzzle">{t("exercise-puzzle-label")}</label>
                    <select id="exercise-puzzle" onchange={on_puzzle}>
                        <option value="" selected={puzzle.is_none()}>{t("exercise-puzzle-none")}</option>
                        { for puzzles.iter().map(|p| html! {
                            <option value={p.id} selected={puzzle.is_some_and(|q| q.id == p.id)}>{t(exercise_mode::puzzle_title(p.id))}</option>
                        }) }
                    </select>
                </div>
                if puzzle.is_some() {
                    <p class="hint">{t("exercise-puzzle-hint")}</p>
                    <div class="buttons">
                        <button type="button" class="primary" onclick={send(ExerciseMsg::CheckPuzzle { not_possible: false })}>{t("exercise-puzzle-check")}</button>
                        <button type="button" onclick={send(ExerciseMsg::CheckPuzzle { not_possible: true })}>{t("exercise-puzzle-not-possible")}</button>
                    </div>
                    <div role="status" aria-live="polite">{ outcome.unwrap_or_default() }</div>
                }
            </section>
        }
    });
    html! {
        <section class="exercise-panel" aria-labelledby="exercise-title">
            <div class="exercise-head">
                <h2 id="exercise-title">{t("exercise-title")}</h2>
                <button type="button" onclick={send(ExerciseMsg::Close)}>{t("exercise-close")}</button>
            </div>
            {controls}
            {question}
            <p class="exercise-score" data-answered={m.score.answered.to_string()} data-correct={m.score.correct.to_string()}>
                {Text::new("exercise-score").arg("correct", m.score.correct).arg("answered", m.score.answered).render(lang)}
                {" "}
                <button type="button" class="link" onclick={send(ExerciseMsg::ResetScore)}>{t("exercise-reset-score")}</button>
            </p>
            { puzzle_part.unwrap_or_default() }
            if m.question.is_some() {
                <div class="buttons">
                    <button type="button" onclick={props.on_copy_link.reform(|_| ())}>{t("exercise-copy-link")}</button>
                </div>
                if let Some(link) = &props.share_link {
                    <label class="inline exercise-link" for="exercise-link">{t("exercise-link-label")}
                        <input type="text" id="exercise-link" readonly=true value={link.clone()} ref={link_ref.clone()} />
                    </label>
                    if let Some(copied) = props.link_copied {
                        <p class="hint" role="status">{t(if copied { "editor-link-copied" } else { "editor-link-select" })}</p>
                    }
                }
            }
        </section>
    }
}
