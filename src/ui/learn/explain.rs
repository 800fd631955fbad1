//! The Learn view's explain panels: one learner's last step and its update
//! written out (the texts come from [`crate::learn::explain`]), and the
//! learned model P̂(s′|s, a) beside the true P for the model-based learners.

use crate::gridworld::{Action, Gridworld};
use crate::i18n::{fmt_num, tr, Text};
use crate::learn::explain::{action_name, at, explain, num, Truth};
use crate::learn::settings::LearnerChoice;
use crate::learn::{StepRecord, Update};
use crate::ui::hooks::use_lang;
use yew::prelude::*;

#[derive(Properties, PartialEq)]
pub struct ExplainStepProps {
    pub grid: std::rc::Rc<Gridworld>,
    pub title: AttrValue,
    pub choice: LearnerChoice,
    pub record: Option<(StepRecord, bool)>,
    pub traces: bool,
    /// The true value of the entry updated (U*(s), Q*(s,a) or U^π(s)), with its name.
    pub truth: Option<Truth>,
}

/// The explain panel of one learner's last step.
#[component]
pub fn ExplainStep(props: &ExplainStepProps) -> Html {
    let lang = use_lang();
    let label = Text::new("learn-explain-label")
        .arg("title", props.title.as_str())
        .render(lang);
    let Some((rec, by_hand)) = props.record else {
        return html! {
            <section class="explain learn-explain" aria-label={label}>
                <h2>{Text::new("learn-explain-none").arg("title", props.title.as_str()).render(lang)}</h2>
                <p class="hint">{tr(lang, "learn-explain-hint")}</p>
            </section>
        };
    };
    let e = explain(&props.grid, props.choice, &rec, by_hand, props.traces, lang);
    let tr = rec.transition;
    let (kind, target, old, new, alpha) = match rec.update {
        Update::Value {
            target,
            old,
            new,
            alpha,
            ..
        } => ("value", target, old, new, alpha),
        Update::Model { p_hat, .. } => ("model", p_hat, f64::NAN, f64::NAN, f64::NAN),
    };
    html! {
        <section class="explain learn-explain" aria-label={label}
            data-kind={kind} data-state={tr.state.to_string()} data-action={tr.action.name()}
            data-next={tr.next.to_string()} data-reward={tr.reward.to_string()} data-target={target.to_string()}
            data-old={old.to_string()} data-new={new.to_string()} data-alpha={alpha.to_string()}
            data-by-hand={by_hand.to_string()}>
            <h2>{Text::new("learn-explain-heading").arg("title", props.title.as_str()).render(lang)}</h2>
            <p class="transition">{e.transition}</p>
            <p class="rule">{e.rule}</p>
            <p class="equation update-numbers">{e.numbers}</p>
            { for e.notes.iter().map(|n| html! { <p class="note">{n.clone()}</p> }) }
            if let Some(t) = &props.truth {
                <p class="truth">{Text::new("learn-truth").arg("name", t.name.as_str()).arg("value", num(lang, t.value)).render(lang)}</p>
            }
        </section>
    }
}

#[derive(Properties, PartialEq)]
pub struct ModelTableProps {
    pub grid: std::rc::Rc<Gridworld>,
    pub state: usize,
    pub action: Action,
    /// P̂(s′|s, a) learned so far.
    pub p_hat: Vec<(usize, f64)>,
    /// The true P(s′|s, a).
    pub p_true: Vec<(usize, f64)>,
    /// N(s, a).
    pub count: u64,
    pub on_action: Callback<Action>,
}

/// P̂(s′|s, a) beside the true P(s′|s, a) for one cell and action.
#[component]
pub fn ModelTable(props: &ModelTableProps) -> Html {
    let g = &props.grid;
    let mut next: Vec<usize> = props.p_true.iter().map(|x| x.0).collect();
    for &(s, _) in &props.p_hat {
        if !next.contains(&s) {
            next.push(s);
        }
    }
    let find = |v: &[(usize, f64)], s: usize| v.iter().find(|x| x.0 == s).map(|x| x.1).unwrap_or(0.0);
    let on_change = {
        let on_action = props.on_action.clone();
        Callback::from(move |e: Event| {
            let select: web_sys::HtmlSelectElement = e.target_unchecked_into();
            if let Some(a) = Action::parse(&select.value()) {
                on_action.emit(a);
            }
        })
    };
    let here = at(g, props.state);
    let lang = use_lang();
    html! {
        <section class="explain model-table" aria-label={tr(lang, "learn-model-label")}>
            <h2>{Text::new("learn-model-heading").arg("cell", here.as_str()).render(lang)}</h2>
            <div class="param">
                <label for="model-action">{tr(lang, "learn-model-action")}</label>
                <select id="model-action" onchange={on_change}>
                    { for [Action::Up, Action::Right, Action::Down, Action::Left].iter().map(|&a| html! {
                        <option value={a.name()} selected={a == props.action}>{action_name(lang, a)}</option>
                    }) }
                </select>
            </div>
            <p class="hint">{format!("N({here},{}) = {}", action_name(lang, props.action), props.count)}</p>
            <table class="p-table">
                <thead><tr><th scope="col">{"s′"}</th><th scope="col">{"P̂(s′|s,a)"}</th><th scope="col">{"P(s′|s,a)"}</th></tr></thead>
                <tbody>
                    { for next.iter().map(|&s2| html! {
                        <tr data-next={s2.to_string()}>
                            <th scope="row">{at(g, s2)}</th>
                            <td class="p-hat">{fmt_num(lang, find(&props.p_hat, s2), 3)}</td>
                            <td class="p-true">{fmt_num(lang, find(&props.p_true, s2), 3)}</td>
                        </tr>
                    }) }
                </tbody>
            </table>
        </section>
    }
}
