//! "Explain this step": the last transition (s, a, r, s′) and its update
//! written out with its numbers, e.g.
//!
//! ```text
//! Q(1,1),up ← −0.120 + 0.500·(−0.040 + 1·0.660 − (−0.120)) = 0.250
//! ```
//!
//! (the view shows, for the model-based learners, P̂(s′|s, a) beside the true P).

use super::session::Session;
use super::settings::LearnerChoice;
use super::{StepRecord, Update};
use crate::gridworld::coords::CoordStyle;
use crate::gridworld::Gridworld;
use crate::report::fmt_value;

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
pub fn explain(g: &Gridworld, choice: LearnerChoice, rec: &StepRecord, by_hand: bool, traces: bool) -> Explained {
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
                    LearnerChoice::Sarsa => "Q(s′,a′)",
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

/// The true value of the entry a step updated: U*(s), Q*(s,a) or U^π(s).
#[derive(Debug, Clone, PartialEq)]
pub struct Truth {
    pub name: String,
    pub value: f64,
}

/// The true value of the entry `rec` updated, with its name.
pub fn truth(session: &Session, rec: &StepRecord) -> Option<Truth> {
    let r = session.reference.as_ref()?;
    let g_env = session.agent.env();
    let s = rec.transition.state;
    if session.settings.learner.learns_q() && r.name == "U*" {
        let q = g_env.model().q_all(s, &r.utility)[rec.transition.action.index()];
        Some(Truth {
            name: format!("Q*(s,{})", rec.transition.action.name()),
            value: q,
        })
    } else {
        let name = if r.name == "U*" { "U*(s)" } else { "U^π(s)" };
        Some(Truth {
            name: name.to_string(),
            value: r.utility[s],
        })
    }
}
