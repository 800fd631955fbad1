//! "Explain this step": the last transition (s, a, r, s′) and its update
//! written out with its numbers, in the user's language, e.g.
//!
//! ```text
//! Q(1,1),up ← −0.120 + 0.500·(−0.040 + 1·0.660 − (−0.120)) = 0.250
//! ```
//!
//! (the view shows, for the model-based learners, P̂(s′|s, a) beside the true P).

use super::session::{ReferenceKind, Session};
use super::settings::LearnerChoice;
use super::{StepRecord, Update};
use crate::gridworld::coords::CoordStyle;
use crate::gridworld::{Action, Gridworld};
use crate::i18n::{fmt_num, localise_number, tr, with_minus, Lang, Text};
use crate::report::fmt_value;

/// Decimals of the explain texts.
pub const DECIMALS: usize = 3;

/// A number with a real minus sign, in `lang`'s notation.
pub fn num(lang: Lang, v: f64) -> String {
    with_minus(&fmt_num(lang, v, DECIMALS))
}

/// A parameter without trailing zeros: 1, 0.9, 0.333.
pub fn short(lang: Lang, v: f64) -> String {
    let s = fmt_value(v, 3);
    let s = if s.contains('.') {
        s.trim_end_matches('0').trim_end_matches('.').to_string()
    } else {
        s
    };
    with_minus(&localise_number(lang, &s))
}

/// A number as a term of a sum: negatives in parentheses.
fn term(lang: Lang, v: f64) -> String {
    let s = num(lang, v);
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

/// An action's name in `lang` ("up", "gor", "hoch").
pub fn action_name(lang: Lang, a: Action) -> String {
    tr(lang, a.label())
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

/// What the noise did to a step: the agent tried one direction and went
/// another ([`Slip::To`]), or slipped into a wall or the edge and stayed.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Slip {
    To(Action),
    Stayed,
}

/// The slip in `t`, if the agent did not end where its action leads
/// ([`Gridworld::destination`]); `None` on a terminal's exit step.
pub fn slip(g: &Gridworld, t: &crate::learn::env::Transition) -> Option<Slip> {
    let (r, c) = g.position(t.state);
    if g.cell(r, c).is_terminal() || t.next >= g.cells().len() {
        return None;
    }
    let went = g.position(t.next);
    if went == g.destination(r, c, t.action) {
        return None;
    }
    if went == (r, c) {
        return Some(Slip::Stayed);
    }
    Action::ALL
        .into_iter()
        .find(|&a| a != t.action && g.destination(r, c, a) == went)
        .map(Slip::To)
}

/// Explains `rec` made by a learner of kind `choice` on `g` (γ `discount`), in `lang`.
pub fn explain(
    g: &Gridworld,
    choice: LearnerChoice,
    rec: &StepRecord,
    by_hand: bool,
    traces: bool,
    lang: Lang,
) -> Explained {
    let tr_ = &rec.transition;
    let gamma = g.params().discount;
    let (s, s2) = (at(g, tr_.state), at(g, tr_.next));
    let a = action_name(lang, tr_.action);
    let how = if by_hand {
        Text::new("why-by-hand")
    } else if choice.passive() {
        if choice.random_policy() {
            Text::new("why-random-policy")
        } else {
            Text::new("why-policy")
        }
    } else if rec.epsilon > 0.0 {
        Text::new(if rec.explored {
            "why-explored"
        } else {
            "why-greedy-epsilon"
        })
        .num("epsilon", rec.epsilon, 2)
    } else if rec.explored {
        Text::new("why-optimistic")
    } else {
        Text::new("why-greedy")
    };
    let mut transition = Text::new("explain-transition")
        .arg("episode", rec.episode + 1)
        .arg("step", rec.t + 1)
        .arg("s", s.as_str())
        .arg("a", a.as_str())
        .arg("how", how)
        .arg("r", num(lang, tr_.reward))
        .arg("next", s2.as_str())
        .render(lang);
    match slip(g, tr_) {
        Some(Slip::To(went)) => transition.push_str(
            &Text::new("explain-slip")
                .arg("tried", a.as_str())
                .arg("went", action_name(lang, went).as_str())
                .render(lang),
        ),
        Some(Slip::Stayed) => {
            transition.push_str(&Text::new("explain-slip-stayed").arg("tried", a.as_str()).render(lang))
        }
        None => {}
    }
    if tr_.done {
        transition.push_str(
            &Text::new("explain-terminal")
                .arg("next", s2.as_str())
                .arg("value", num(lang, tr_.terminal_reward))
                .render(lang),
        );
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
                    LearnerChoice::Sarsa => "Q(s′,a′)",
                    _ => "maxₐ′ Q(s′,a′)",
                };
                (format!("Q{s},{a}"), "Q(s,a)", next_sym)
            } else {
                (format!("U{s}"), "U(s)", "U(s′)")
            };
            let next_sym = if tr_.done { "U(t)" } else { next_sym };
            let next_value = if tr_.done {
                tr_.terminal_reward
            } else if gamma != 0.0 {
                (target - tr_.reward) / gamma
            } else {
                0.0
            };
            notes.push(
                Text::new("explain-target")
                    .arg("next", next_sym)
                    .arg("target", num(lang, target))
                    .arg("alpha", short(lang, alpha))
                    .arg("count", count)
                    .render(lang),
            );
            if traces {
                let delta = target - old;
                let rule = Text::new("explain-traces-rule")
                    .arg("next", next_sym)
                    .arg("entry", entry_name)
                    .render(lang);
                let numbers = format!(
                    "δ = {} + {}·{} − {} = {}; {entry}: {} → {}",
                    num(lang, tr_.reward),
                    short(lang, gamma),
                    term(lang, next_value),
                    term(lang, old),
                    num(lang, delta),
                    num(lang, old),
                    num(lang, new)
                );
                (rule, numbers)
            } else {
                let rule = format!("{entry_name} ← {entry_name} + α·(r + γ·{next_sym} − {entry_name})");
                let numbers = format!(
                    "{entry} ← {} + {}·({} + {}·{} − {}) = {}",
                    num(lang, old),
                    short(lang, alpha),
                    num(lang, tr_.reward),
                    short(lang, gamma),
                    term(lang, next_value),
                    term(lang, old),
                    num(lang, new)
                );
                (rule, numbers)
            }
        }
        Update::Model {
            count,
            count_next,
            p_hat,
        } => (
            tr(lang, "explain-model-rule"),
            format!(
                "N({s},{a}) = {count}, N({s},{a},{s2}) = {count_next}, P̂({s2}|{s},{a}) = {count_next}/{count} = {}",
                fmt_num(lang, p_hat, 3)
            ),
        ),
    };
    if rec.planning_updates > 0 {
        notes.push(
            Text::new("explain-planning")
                .arg("n", rec.planning_updates)
                .render(lang),
        );
    }
    if let Some(end) = rec.end {
        notes.push(
            Text::new(if end.terminal {
                "explain-end-terminal"
            } else {
                "explain-end-cap"
            })
            .arg("episode", end.episode + 1)
            .arg("steps", end.steps)
            .arg("return", num(lang, end.return_))
            .render(lang),
        );
    }
    Explained {
        transition,
        rule,
        numbers,
        notes,
    }
}

/// The true value of the entry a step updated: U*(s), Q*(s,a) or U^π(s).
#[derive(Debug, Clone, PartialEq)]
pub struct Truth {
    /// Its name in symbols, e.g. "Q*(s,up)".
    pub name: String,
    pub value: f64,
}

/// The true value of the entry `rec` updated, with its name.
pub fn truth(session: &Session, rec: &StepRecord, lang: Lang) -> Option<Truth> {
    let r = session.reference.as_ref()?;
    let g_env = session.agent.env();
    let s = rec.transition.state;
    let optimal = r.kind == ReferenceKind::Optimal;
    if session.settings.learner.learns_q() && optimal {
        let q = g_env.model().q_all(s, &r.utility)[rec.transition.action.index()];
        Some(Truth {
            name: format!("Q*(s,{})", action_name(lang, rec.transition.action)),
            value: q,
        })
    } else {
        let name = if optimal { "U*(s)" } else { "U^π(s)" };
        Some(Truth {
            name: name.to_string(),
            value: r.utility[s],
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::gridworld::presets;
    use crate::learn::env::Transition;

    fn step(g: &Gridworld, from: (usize, usize), action: Action, to: (usize, usize)) -> Transition {
        Transition {
            state: g.index(from.0, from.1),
            action,
            reward: -0.04,
            next: g.index(to.0, to.1),
            done: false,
            terminal_reward: 0.0,
        }
    }

    #[test]
    fn a_slip_is_named_by_where_the_agent_went() {
        let g = presets::find("aima-4x3").unwrap().layout();
        // From the start (row 3, col 1, top first): up leads to (2, 1).
        assert_eq!(slip(&g, &step(&g, (2, 0), Action::Up, (1, 0))), None);
        assert_eq!(
            slip(&g, &step(&g, (2, 0), Action::Up, (2, 1))),
            Some(Slip::To(Action::Right))
        );
        // Slipping left runs into the edge: it stays.
        assert_eq!(slip(&g, &step(&g, (2, 0), Action::Up, (2, 0))), Some(Slip::Stayed));
        // Bumping into the edge on purpose is no slip.
        assert_eq!(slip(&g, &step(&g, (2, 0), Action::Left, (2, 0))), None);
    }
}
