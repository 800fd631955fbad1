//! "Explain this update": one state's backup written out with its numbers,
//! in the notes' notation and the layout's reward convention, e.g.
//!
//! ```text
//! U(1,1) = R(1,1) + γ · max{ up: 0.8·U(1,2) + 0.1·U(1,1) + 0.1·U(2,1) = …, … }
//! ```
//!
//! with every U(·) replaced by its value at that sweep, each action's total,
//! the maximum highlighted and the resulting value. Hovering a term
//! highlights that successor on the grid.

use crate::gridworld::coords::CoordStyle;
use crate::gridworld::{Action, Gridworld, RewardConvention};
use crate::i18n::{fmt_num, tr, Lang, Text};
use crate::plan::Combine;
use crate::solve::BackupRecord;
use crate::ui::hooks::use_lang;
use std::rc::Rc;
use yew::prelude::*;

/// A value for a product term: negatives in parentheses, "0.1·(−0.08)".
fn term_value(lang: Lang, v: f64, d: usize) -> String {
    let s = fmt_num(lang, v, d);
    if s.starts_with('-') {
        format!("({s})")
    } else {
        s
    }
}

#[derive(Properties, PartialEq)]
pub struct ExplainProps {
    pub grid: Rc<Gridworld>,
    pub record: Rc<BackupRecord>,
    pub combine: Combine,
    pub coords: CoordStyle,
    pub show_equation: bool,
    /// Where the numbers come from ("sweep 3", "at convergence").
    pub context: Text,
    #[prop_or_default]
    pub on_hover: Callback<Option<usize>>,
}

/// The general Bellman equation of the mode, as HTML.
fn equation(convention: RewardConvention, combine: Combine) -> Html {
    let sum = html! { <>{"Σ"}<sub>{"s′"}</sub></> };
    match (convention, combine) {
        (RewardConvention::State, Combine::Max) => html! {
            <>{"U"}<sub>{"k+1"}</sub>{"(s) = R(s) + γ · max"}<sub>{"a"}</sub>{" "}{sum}{" P(s′ | s, a) · U"}<sub>{"k"}</sub>{"(s′)"}</>
        },
        (RewardConvention::Transition, Combine::Max) => html! {
            <>{"U"}<sub>{"k+1"}</sub>{"(s) = max"}<sub>{"a"}</sub>{" "}{sum}{" P(s′ | s, a) · [ r(s′) + γ · U"}<sub>{"k"}</sub>{"(s′) ]"}</>
        },
        (RewardConvention::State, Combine::Policy(_)) => html! {
            <>{"U"}<sup>{"π"}</sup><sub>{"k+1"}</sub>{"(s) = R(s) + γ · "}{sum}{" P(s′ | s, π(s)) · U"}<sup>{"π"}</sup><sub>{"k"}</sub>{"(s′)"}</>
        },
        (RewardConvention::Transition, Combine::Policy(_)) => html! {
            <>{"U"}<sup>{"π"}</sup><sub>{"k+1"}</sub>{"(s) = "}{sum}{" P(s′ | s, π(s)) · [ r(s′) + γ · U"}<sup>{"π"}</sup><sub>{"k"}</sub>{"(s′) ]"}</>
        },
        (RewardConvention::State, Combine::Average) => html! {
            <>{"U"}<sup>{"π"}</sup><sub>{"k+1"}</sub>{"(s) = R(s) + γ · ¼ Σ"}<sub>{"a"}</sub>{" "}{sum}{" P(s′ | s, a) · U"}<sup>{"π"}</sup><sub>{"k"}</sub>{"(s′)"}</>
        },
        (RewardConvention::Transition, Combine::Average) => html! {
            <>{"U"}<sup>{"π"}</sup><sub>{"k+1"}</sub>{"(s) = ¼ Σ"}<sub>{"a"}</sub>{" "}{sum}{" P(s′ | s, a) · [ r(s′) + γ · U"}<sup>{"π"}</sup><sub>{"k"}</sub>{"(s′) ]"}</>
        },
    }
}

#[component]
pub fn ExplainPanel(props: &ExplainProps) -> Html {
    let g = &props.grid;
    let rec = &props.record;
    let d = 4;
    let lang = use_lang();
    let at = |s: usize| {
        let (r, c) = g.position(s);
        props.coords.format(g, r, c)
    };
    let here = at(rec.state);
    let convention = g.params().convention;
    let gamma = rec.discount;
    if rec.terminal {
        let (r, c) = g.position(rec.state);
        let reward = g.cell_reward(r, c);
        return html! {
            <section class="explain" aria-label={tr(lang, "explain-label")}>
                <h2>{Text::new("explain-terminal-heading").arg("cell", here.as_str()).render(lang)}</h2>
                <p class="explain-result">{match convention {
                    RewardConvention::State => format!("U{here} = R{here} = {}", fmt_num(lang, reward, d)),
                    RewardConvention::Transition => Text::new("explain-terminal-transition")
                        .arg("cell", here.as_str())
                        .arg("reward", fmt_num(lang, reward, d))
                        .render(lang),
                }}</p>
            </section>
        };
    }
    let shown: Vec<&crate::solve::ActionRecord> = match props.combine {
        Combine::Policy(a) => rec.actions.iter().filter(|x| x.action == a).collect(),
        _ => rec.actions.iter().collect(),
    };
    let state_reward = rec
        .actions
        .first()
        .and_then(|a| a.outcomes.first())
        .map(|o| o.reward)
        .unwrap_or(0.0);
    let hover = props.on_hover.clone();
    let term = |s: usize, text: String| {
        let enter = {
            let hover = hover.clone();
            Callback::from(move |_: MouseEvent| hover.emit(Some(s)))
        };
        let leave = {
            let hover = hover.clone();
            Callback::from(move |_: MouseEvent| hover.emit(None))
        };
        html! { <span class="term" data-state={s.to_string()} onmouseenter={enter} onmouseleave={leave}>{text}</span> }
    };
    let best = |a: usize| match props.combine {
        Combine::Max => rec.best.contains(&a),
        Combine::Policy(p) => p == a,
        Combine::Average => false,
    };
    // Each action's total: Σ P U(s') (state convention) or Σ P [r + γ U(s')] (transition).
    let total = |x: &crate::solve::ActionRecord| match convention {
        RewardConvention::State => x.outcomes.iter().map(|o| o.probability * o.utility).sum::<f64>(),
        RewardConvention::Transition => x.q,
    };
    let lines = shown.iter().map(|x| {
        let name = Action::from_index(x.action).name();
        let symbolic: Html = x
            .outcomes
            .iter()
            .enumerate()
            .map(|(k, o)| {
                let plus = if k > 0 { " + " } else { "" };
                let text = match convention {
                    RewardConvention::State => format!("{plus}{}·U{}", fmt_num(lang, o.probability, 2), at(o.next)),
                    RewardConvention::Transition => format!("{plus}{}·[r{} + γ·U{}]", fmt_num(lang, o.probability, 2), at(o.next), at(o.next)),
                };
                term(o.next, text)
            })
            .collect();
        let numeric: Html = x
            .outcomes
            .iter()
            .enumerate()
            .map(|(k, o)| {
                let plus = if k > 0 { " + " } else { "" };
                let text = match convention {
                    RewardConvention::State => format!("{plus}{}·{}", fmt_num(lang, o.probability, 2), term_value(lang, o.utility, d)),
                    RewardConvention::Transition => format!(
                        "{plus}{}·[{} + {}·{}]",
                        fmt_num(lang, o.probability, 2),
                        fmt_num(lang, o.reward, d),
                        fmt_num(lang, gamma, 2),
                        term_value(lang, o.utility, d)
                    ),
                };
                term(o.next, text)
            })
            .collect();
        let is_best = best(x.action);
        html! {
            <li class={classes!("explain-action", is_best.then_some("best"))} data-action={name}
                data-total={total(x).to_string()} data-q={x.q.to_string()}>
                <span class="action-name">{format!("{}:", tr(lang, Action::from_index(x.action).label()))}</span>
                <span class="symbolic">{symbolic}</span>
                <span class="numeric">{" = "}{numeric}{" = "}<strong>{fmt_num(lang, total(x), d)}</strong></span>
                if is_best { <span class="best-mark">{match props.combine { Combine::Max => " ← max", _ => " ← π(s)" }}</span> }
            </li>
        }
    });
    let inner = match props.combine {
        Combine::Max => shown.iter().map(|x| total(x)).fold(f64::NEG_INFINITY, f64::max),
        Combine::Policy(_) => shown.first().map(|x| total(x)).unwrap_or(0.0),
        Combine::Average => shown.iter().map(|x| total(x)).sum::<f64>() / shown.len().max(1) as f64,
    };
    let value = match convention {
        RewardConvention::State => state_reward + gamma * inner,
        RewardConvention::Transition => inner,
    };
    let combine_word = match props.combine {
        Combine::Max => "max".to_string(),
        Combine::Policy(_) => "π(s)".to_string(),
        Combine::Average => tr(lang, "explain-average"),
    };
    let opening = match convention {
        RewardConvention::State => format!("U{here} = R{here} + γ · {combine_word}{{"),
        RewardConvention::Transition => format!("U{here} = {combine_word}{{"),
    };
    let result = match convention {
        RewardConvention::State => format!(
            "U{here} = {} + {} · {} = {}",
            fmt_num(lang, state_reward, d),
            fmt_num(lang, gamma, 2),
            term_value(lang, inner, d),
            fmt_num(lang, value, d)
        ),
        RewardConvention::Transition => format!("U{here} = {}", fmt_num(lang, value, d)),
    };
    html! {
        <section class="explain" aria-label={tr(lang, "explain-label")} data-value={value.to_string()}>
            <h2>{Text::new("explain-heading").arg("cell", here.as_str()).render(lang)}<span class="explain-context">{format!(" — {}", props.context.render(lang))}</span></h2>
            if props.show_equation { <p class="equation" aria-label={tr(lang, "explain-equation")}>{equation(convention, props.combine)}</p> }
            <p class="explain-open">{opening}</p>
            <ul class="explain-actions">{ for lines }</ul>
            <p class="explain-close">{"}"}</p>
            <p class="explain-result"><strong>{result}</strong></p>
        </section>
    }
}
