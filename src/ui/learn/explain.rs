//! "Explain this step": the last transition (s, a, r, s′) and its update
//! written out with its numbers, e.g.
//!
//! ```text
//! Q(1,1),up ← −0.120 + 0.500·(−0.040 + 1·0.660 − (−0.120)) = 0.250
//! ```
//!
//! and, for the model-based learners, P̂(s′|s, a) beside the true P.

use super::session::Session;
use super::settings::Choice;
use crate::gridworld::{Action, Gridworld};
use crate::learn::{StepRecord, Update};
use crate::report::fmt_value;
use crate::ui::format::CoordStyle;
use yew::prelude::*;

/// Decimals of the explain texts.
pub const DECIMALS: usize = 3;

/// A number with a real minus sign.
pub fn num(v: f64) -> String {
    fmt_value(v, DECIMALS).replace('-', "−")
}

/// A parameter without trailing zeros: 1, 0.9, 0.333.
pub fn short(v: f64) -> String {
    let s = fmt_value(v, 3);
    let s = if s.contains('.') {
        s.trim_end_matches('0').trim_end_matches('.').to_string()
    } else {
        s
    };
    s.replace('-', "−")
}

/// A number as a term of a sum: negatives in parentheses.
fn term(v: f64) -> String {
    let s = num(v);
    if s.starts_with('−') {
        format!("({s})")
    } else {
        s
    }
}

/// The cell's name in AIMA's (x, y) coordinates.
pub fn at(g: &Gridworld, s: usize) -> String {
    let (r, c) = g.position(s);
    CoordStyle::AimaXy.format(g, r, c)
}

/// The texts of one step's explanation.
#[derive(Debug, Clone, PartialEq)]
pub struct Explained {
    /// "Episode 3, step 5: s = (1,1), a = up (greedy), r = −0.04, s′ = (1,2)".
    pub transition: String,
    /// The rule in symbols.
    pub rule: String,
    /// The rule with the numbers.
    pub numbers: String,
    /// What else happened (traces, planning, the end of the episode).
    pub notes: Vec<String>,
}

/// Explains `rec` made by a learner of kind `choice` on `g` (γ `discount`).
pub fn explain(g: &Gridworld, choice: Choice, rec: &StepRecord, by_hand: bool, traces: bool) -> Explained {
    let tr = &rec.transition;
    let gamma = g.params().discount;
    let (s, s2) = (at(g, tr.state), at(g, tr.next));
    let a = tr.action.name();
    let how = if by_hand {
        "by hand".to_string()
    } else if choice.passive() {
        if choice.random_policy() {
            "π: random".to_string()
        } else {
            "π(s)".to_string()
        }
    } else if rec.epsilon > 0.0 {
        if rec.explored {
            format!("explored, ε = {}", fmt_value(rec.epsilon, 2))
        } else {
            format!("greedy, ε = {}", fmt_value(rec.epsilon, 2))
        }
    } else if rec.explored {
        "optimistic: N(s,a) < Nₑ".to_string()
    } else {
        "greedy".to_string()
    };
    let mut transition = format!(
        "Episode {}, step {}: s = {s}, a = {a} ({how}), r = {}, s′ = {s2}",
        rec.episode + 1,
        rec.t + 1,
        num(tr.reward)
    );
    if tr.done {
        transition.push_str(&format!(" — a terminal, U{s2} = {}", num(tr.terminal_reward)));
    }
    let mut notes = Vec::new();
    let (rule, numbers) = match rec.update {
        Update::Value {
            target,
            old,
            new,
            alpha,
            count,
        } => {
            let (entry, entry_name, next_sym) = if choice.learns_q() {
                let next_sym = match choice {
                    Choice::Sarsa => "Q(s′,a′)",
                    _ => "maxₐ′ Q(s′,a′)",
                };
                (format!("Q{s},{a}"), "Q(s,a)", next_sym)
            } else {
                (format!("U{s}"), "U(s)", "U(s′)")
            };
            let next_sym = if tr.done { "U(t)" } else { next_sym };
            let next_value = if tr.done {
                tr.terminal_reward
            } else if gamma != 0.0 {
                (target - tr.reward) / gamma
            } else {
                0.0
            };
            notes.push(format!(
                "target r + γ·{next_sym} = {}; α = {} at N = {count}",
                num(target),
                short(alpha)
            ));
            if traces {
                let delta = target - old;
                let rule = format!(
                    "δ = r + γ·{next_sym} − {entry_name}; every entry x moves by α·δ·e(x), e the eligibility trace"
                );
                let numbers = format!(
                    "δ = {} + {}·{} − {} = {}; {entry}: {} → {}",
                    num(tr.reward),
                    short(gamma),
                    term(next_value),
                    term(old),
                    num(delta),
                    num(old),
                    num(new)
                );
                (rule, numbers)
            } else {
                let rule = format!("{entry_name} ← {entry_name} + α·(r + γ·{next_sym} − {entry_name})");
                let numbers = format!(
                    "{entry} ← {} + {}·({} + {}·{} − {}) = {}",
                    num(old),
                    short(alpha),
                    num(tr.reward),
                    short(gamma),
                    term(next_value),
                    term(old),
                    num(new)
                );
                (rule, numbers)
            }
        }
        Update::Model {
            count,
            count_next,
            p_hat,
        } => (
            "N(s,a) and N(s,a,s′) count the transition; P̂(s′|s,a) = N(s,a,s′)/N(s,a); U is solved from P̂ and r̂ after each episode"
                .to_string(),
            format!(
                "N({s},{a}) = {count}, N({s},{a},{s2}) = {count_next}, P̂({s2}|{s},{a}) = {count_next}/{count} = {}",
                fmt_value(p_hat, 3)
            ),
        ),
    };
    if rec.planning_updates > 0 {
        notes.push(format!(
            "then {} planning updates from the learned model",
            rec.planning_updates
        ));
    }
    if let Some(end) = rec.end {
        notes.push(format!(
            "episode {} ended after {} steps ({}), return G = {}",
            end.episode + 1,
            end.steps,
            if end.terminal {
                "reached a terminal"
            } else {
                "hit the step cap"
            },
            num(end.return_)
        ));
    }
    Explained {
        transition,
        rule,
        numbers,
        notes,
    }
}

#[derive(Properties, PartialEq)]
pub struct ExplainStepProps {
    pub grid: std::rc::Rc<Gridworld>,
    pub title: AttrValue,
    pub choice: Choice,
    pub record: Option<(StepRecord, bool)>,
    pub traces: bool,
    /// The true value of the entry updated (U*(s), Q*(s,a) or U^π(s)), with its name.
    pub truth: Option<(AttrValue, f64)>,
}

/// The explain panel of one learner's last step.
#[component]
pub fn ExplainStep(props: &ExplainStepProps) -> Html {
    let Some((rec, by_hand)) = props.record else {
        return html! {
            <section class="explain learn-explain" aria-label={format!("Last step of {}", props.title)}>
                <h2>{format!("{}: no step yet", props.title)}</h2>
                <p class="hint">{"Press Step (or drive the agent with the arrow keys) to see one transition and its update."}</p>
            </section>
        };
    };
    let e = explain(&props.grid, props.choice, &rec, by_hand, props.traces);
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
        <section class="explain learn-explain" aria-label={format!("Last step of {}", props.title)}
            data-kind={kind} data-state={tr.state.to_string()} data-action={tr.action.name()}
            data-next={tr.next.to_string()} data-reward={tr.reward.to_string()} data-target={target.to_string()}
            data-old={old.to_string()} data-new={new.to_string()} data-alpha={alpha.to_string()}
            data-by-hand={by_hand.to_string()}>
            <h2>{format!("{}: the last step", props.title)}</h2>
            <p class="transition">{e.transition}</p>
            <p class="rule">{e.rule}</p>
            <p class="equation update-numbers">{e.numbers}</p>
            { for e.notes.iter().map(|n| html! { <p class="note">{n.clone()}</p> }) }
            if let Some((name, v)) = &props.truth {
                <p class="truth">{format!("true {name} = {}", num(*v))}</p>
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
    html! {
        <section class="explain model-table" aria-label="Learned model">
            <h2>{format!("The learned model P̂(s′ | {here}, a)")}</h2>
            <div class="param">
                <label for="model-action">{"Action a"}</label>
                <select id="model-action" onchange={on_change}>
                    { for [Action::Up, Action::Right, Action::Down, Action::Left].iter().map(|&a| html! {
                        <option value={a.name()} selected={a == props.action}>{a.name()}</option>
                    }) }
                </select>
            </div>
            <p class="hint">{format!("N({here},{}) = {}", props.action.name(), props.count)}</p>
            <table class="p-table">
                <thead><tr><th scope="col">{"s′"}</th><th scope="col">{"P̂(s′|s,a)"}</th><th scope="col">{"P(s′|s,a)"}</th></tr></thead>
                <tbody>
                    { for next.iter().map(|&s2| html! {
                        <tr data-next={s2.to_string()}>
                            <th scope="row">{at(g, s2)}</th>
                            <td class="p-hat">{fmt_value(find(&props.p_hat, s2), 3)}</td>
                            <td class="p-true">{fmt_value(find(&props.p_true, s2), 3)}</td>
                        </tr>
                    }) }
                </tbody>
            </table>
        </section>
    }
}

/// The true value of the entry `rec` updated, with its name.
pub fn truth(session: &Session, rec: &StepRecord) -> Option<(AttrValue, f64)> {
    let r = session.reference.as_ref()?;
    let g_env = session.agent.env();
    let s = rec.transition.state;
    if session.settings.learner.learns_q() && r.name == "U*" {
        let q = g_env.model().q_all(s, &r.utility)[rec.transition.action.index()];
        Some((format!("Q*(s,{})", rec.transition.action.name()).into(), q))
    } else {
        let name = if r.name == "U*" { "U*(s)" } else { "U^π(s)" };
        Some((name.into(), r.utility[s]))
    }
}
