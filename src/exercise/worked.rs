//! One Bellman update worked out term by term, in the notes' notation, as
//! plain text (Unicode) or LaTeX: what a student should have written.
//!
//! State convention (AIMA, CS188, the treasure-hunt notes):
//!
//! ```text
//! U₂(1,1) = R(1,1) + γ · max{
//!     up:    0.8·U₁(1,2) + 0.1·U₁(1,1) + 0.1·U₁(2,1) = 0.8·(-0.04) + … = -0.0400  ← max
//!     …
//! }
//!   = -0.04 + 1 · (-0.0400) = -0.0800
//! ```
//!
//! Transition convention (Sutton & Barto, the robot-world notes):
//! `U₂(3,1) = max{ up: 0.8·[r(3,2) + γ·U₁(3,2)] + 0.2·[r(3,1) + γ·U₁(3,1)] = … }`.
//!
//! The numbers come from a [`BackupRecord`] (`crate::solve::backup`), the
//! same record the app's explain panel renders, so a sheet, the command line
//! and the page write one update the same way. Each action's *total* is
//! Σ P(s'|s,a) U(s') in the state convention (U(s) = R(s) + γ · that) and
//! Q(s, a) = Σ P(s'|s,a) [r(s') + γ U(s')] in the transition one.
//!
//! Cells are named by a label function, so the caller picks the coordinates;
//! [`aima_label`] writes AIMA's (column, row), 1-based from the bottom left
//! (the robot-world notes' s31 is (3,1)), [`style_label`] any
//! [`CoordStyle`].

use crate::gridworld::coords::CoordStyle;
use crate::gridworld::{Action, Gridworld, RewardConvention};
use crate::report::fmt_value;
use crate::solve::{ActionRecord, BackupRecord, OutcomeRecord};
use serde::{Deserialize, Serialize};

/// Decimal places of probabilities, γ and rewards in a worked update (they
/// are printed as short as they are exact: 0.8, 0.9, -0.04).
const SHORT_DECIMALS: usize = 6;

/// How the actions' values combine into the number asked for.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Combine {
    /// U(s) = max_a (value iteration, the fixed point).
    Max,
    /// U^π(s) with π(s) = a (evaluation of a deterministic policy).
    Policy(Action),
    /// U^π(s) for the uniform random policy: the average over the actions.
    Average,
    /// Q(s, a) of one action.
    Single(Action),
    /// π(s) = argmax_a Q(s, a): all four written out, the maximisers marked.
    Argmax,
}

/// Which values an update reads and which it produces.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Stage {
    /// Sweep k: U_k from U_{k−1} (an arrow after sweep k reads U_k itself).
    Sweep(usize),
    /// The fixed point: U* (or U^π) on both sides.
    FixedPoint,
}

/// One action's line of a worked update.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct WorkedLine {
    pub action: Action,
    /// P(s'|s,a), r and U(s') of each successor.
    pub terms: Vec<OutcomeRecord>,
    /// Σ P U(s') (state convention) or Σ P [r + γ U(s')] (transition).
    pub total: f64,
    /// Q(s, a).
    pub q: f64,
    /// The maximum, π(s), or the asked action.
    pub marked: bool,
}

/// A whole update with every number in it.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct WorkedUpdate {
    pub state: usize,
    pub convention: RewardConvention,
    pub discount: f64,
    pub combine: Combine,
    pub stage: Stage,
    /// U^π rather than U (policy evaluation).
    pub evaluation: bool,
    /// A terminal: U(t) = R(t) (state convention) or 0 (transition).
    pub terminal: bool,
    /// R(s) in the state convention (the terminal's reward for a terminal), 0 otherwise.
    pub state_reward: f64,
    /// A terminal's own reward (0 for other cells).
    pub terminal_reward: f64,
    /// The lines shown (one for [`Combine::Policy`] and [`Combine::Single`]).
    pub lines: Vec<WorkedLine>,
    /// The combined totals: max, π's, the average, or the one action's.
    pub inner: f64,
    /// The number the update gives (for [`Combine::Argmax`], the largest Q).
    pub value: f64,
    /// The maximisers (for [`Combine::Max`] and [`Combine::Argmax`]).
    pub best: Vec<Action>,
}

impl WorkedUpdate {
    /// The update of a record: `record` holds the values read (U_{k−1} for
    /// sweep k, U_k for an arrow after sweep k, U* at the fixed point).
    pub fn new(grid: &Gridworld, record: &BackupRecord, combine: Combine, stage: Stage, evaluation: bool) -> Self {
        let convention = grid.params().convention;
        let (row, col) = grid.position(record.state);
        if record.terminal {
            let reward = grid.cell_reward(row, col);
            return WorkedUpdate {
                state: record.state,
                convention,
                discount: record.discount,
                combine,
                stage,
                evaluation,
                terminal: true,
                state_reward: if convention == RewardConvention::State {
                    reward
                } else {
                    0.0
                },
                terminal_reward: reward,
                lines: Vec::new(),
                inner: 0.0,
                value: record.value,
                best: Vec::new(),
            };
        }
        let total = |x: &ActionRecord| match convention {
            RewardConvention::State => x.outcomes.iter().map(|o| o.probability * o.utility).sum::<f64>(),
            RewardConvention::Transition => x.q,
        };
        let best: Vec<Action> = record.best.iter().map(|&a| Action::from_index(a)).collect();
        let shown: Vec<&ActionRecord> = match combine {
            Combine::Policy(a) | Combine::Single(a) => {
                record.actions.iter().filter(|x| x.action == a.index()).collect()
            }
            _ => record.actions.iter().collect(),
        };
        let lines: Vec<WorkedLine> = shown
            .iter()
            .map(|x| {
                let action = Action::from_index(x.action);
                WorkedLine {
                    action,
                    terms: x.outcomes.clone(),
                    total: total(x),
                    q: x.q,
                    marked: match combine {
                        Combine::Max | Combine::Argmax => best.contains(&action),
                        Combine::Policy(_) | Combine::Single(_) => true,
                        Combine::Average => false,
                    },
                }
            })
            .collect();
        let inner = match combine {
            Combine::Max | Combine::Argmax => lines.iter().map(|l| l.total).fold(f64::NEG_INFINITY, f64::max),
            Combine::Policy(_) | Combine::Single(_) => lines.first().map(|l| l.total).unwrap_or(0.0),
            Combine::Average => lines.iter().map(|l| l.total).sum::<f64>() / lines.len().max(1) as f64,
        };
        // R(s): every outcome of a state-convention backup carries it.
        let state_reward = match convention {
            RewardConvention::State => record
                .actions
                .first()
                .and_then(|a| a.outcomes.first())
                .map(|o| o.reward)
                .unwrap_or(0.0),
            RewardConvention::Transition => 0.0,
        };
        let value = match convention {
            RewardConvention::State => state_reward + record.discount * inner,
            RewardConvention::Transition => inner,
        };
        WorkedUpdate {
            state: record.state,
            convention,
            discount: record.discount,
            combine,
            stage,
            evaluation,
            terminal: false,
            state_reward,
            terminal_reward: 0.0,
            lines,
            inner,
            value,
            best,
        }
    }

    /// The update as plain text (Unicode subscripts, one action a line).
    pub fn to_text(&self, label: &dyn Fn(usize) -> String, decimals: usize) -> String {
        self.render(&TextStyle, label, decimals)
    }

    /// The update as a LaTeX `align*` environment (needs amsmath).
    pub fn to_latex(&self, label: &dyn Fn(usize) -> String, decimals: usize) -> String {
        self.render(&LatexStyle, label, decimals)
    }

    fn render(&self, style: &dyn Style, label: &dyn Fn(usize) -> String, d: usize) -> String {
        let rows = self.rows(style, label, d);
        style.join(&rows)
    }

    /// The update as rows: the head names the quantity, the following rows
    /// list the actions or continue with "=".
    fn rows(&self, style: &dyn Style, label: &dyn Fn(usize) -> String, d: usize) -> Vec<(Row, String)> {
        let here = label(self.state);
        let eq = style.eq();
        let lhs_u = style.utility(self.evaluation, self.stage, false);
        if self.terminal {
            let right = match self.convention {
                RewardConvention::State => format!("R{here} {eq} {}", fmt_value(self.value, d)),
                RewardConvention::Transition => format!(
                    "0 {}",
                    style.words(&format!(
                        "(a terminal: its reward {} is paid on entering it)",
                        short(self.terminal_reward)
                    ))
                ),
            };
            return vec![(Row::Head, format!("{lhs_u}{here} {eq} {right}"))];
        }
        let argmax = self.combine == Combine::Argmax;
        // An arrow after sweep k reads U_k itself; an update of sweep k reads U_{k−1}.
        let rhs_u = style.utility(self.evaluation, self.stage, !argmax);
        let lhs = match self.combine {
            Combine::Single(a) => format!("{}{}", style.q(self.stage), style.q_args(&here, a)),
            Combine::Argmax => style.pi(&here, self.stage == Stage::FixedPoint && !self.evaluation),
            _ => format!("{lhs_u}{here}"),
        };
        let state = self.convention == RewardConvention::State;
        let symbolic = |line: &WorkedLine| -> String {
            line.terms
                .iter()
                .map(|o| {
                    let p = short(o.probability);
                    let next = label(o.next);
                    if state {
                        format!("{p}{}{rhs_u}{next}", style.dot())
                    } else {
                        format!(
                            "{p}{}[r{next} + {}{}{rhs_u}{next}]",
                            style.dot(),
                            style.gamma(),
                            style.dot()
                        )
                    }
                })
                .collect::<Vec<_>>()
                .join(" + ")
        };
        let numeric = |line: &WorkedLine| -> String {
            line.terms
                .iter()
                .map(|o| {
                    let p = short(o.probability);
                    if state {
                        format!("{p}{}{}", style.dot(), factor(o.utility, d))
                    } else {
                        format!(
                            "{p}{}[{} + {}{}{}]",
                            style.dot(),
                            short(o.reward),
                            short(self.discount),
                            style.dot(),
                            factor(o.utility, d)
                        )
                    }
                })
                .collect::<Vec<_>>()
                .join(" + ")
        };
        let mut rows = Vec::new();
        match self.combine {
            Combine::Policy(_) | Combine::Single(_) => {
                let line = &self.lines[0];
                if state {
                    rows.push((
                        Row::Head,
                        format!(
                            "{lhs} {eq} R{here} + {}{}[{}]",
                            style.gamma(),
                            style.dot(),
                            symbolic(line)
                        ),
                    ));
                    rows.push((
                        Row::Continue,
                        format!(
                            "{eq} {} + {}{}[{}]",
                            short(self.state_reward),
                            short(self.discount),
                            style.dot(),
                            numeric(line)
                        ),
                    ));
                } else {
                    rows.push((Row::Head, format!("{lhs} {eq} {}", symbolic(line))));
                    rows.push((Row::Continue, format!("{eq} {}", numeric(line))));
                }
            }
            Combine::Max | Combine::Average | Combine::Argmax => {
                let word = match self.combine {
                    Combine::Max => style.max(),
                    Combine::Argmax => style.argmax(),
                    _ => style.average(),
                };
                let opening = if state && !argmax {
                    format!(
                        "{eq} R{here} + {}{}{word}{}",
                        style.gamma(),
                        style.dot(),
                        style.lbrace()
                    )
                } else {
                    format!("{eq} {word}{}", style.lbrace())
                };
                rows.push((Row::Head, format!("{lhs} {opening}")));
                for line in &self.lines {
                    let mark = match (line.marked, self.combine) {
                        (true, Combine::Max) | (true, Combine::Argmax) => style.mark("max"),
                        _ => String::new(),
                    };
                    rows.push((
                        Row::Action,
                        format!(
                            "{}{}{}= {} = {}{mark}",
                            style.action_label(line.action.name()),
                            symbolic(line),
                            style.action_break(),
                            numeric(line),
                            fmt_value(line.total, d)
                        ),
                    ));
                }
                rows.push((Row::Close, style.rbrace().to_string()));
            }
        }
        let result = if argmax {
            let names: Vec<&str> = self.best.iter().map(|a| a.name()).collect();
            if names.len() > 1 {
                style.words(&format!(
                    "{} (tied: the arrow drawn is the first in the order up, right, down, left)",
                    names.join(", ")
                ))
            } else {
                style.words(&names.join(""))
            }
        } else if state {
            format!(
                "{} + {}{}{} = {}",
                short(self.state_reward),
                short(self.discount),
                style.dot(),
                factor(self.inner, d),
                fmt_value(self.value, d)
            )
        } else {
            fmt_value(self.value, d)
        };
        rows.push((Row::Continue, format!("{eq} {result}")));
        rows
    }
}

/// AIMA's coordinates: "(column,row)", 1-based from the bottom left (the
/// robot-world notes' s31 is "(3,1)"; the app's default coordinate style).
pub fn aima_label(grid: &Gridworld) -> impl Fn(usize) -> String + '_ {
    style_label(grid, CoordStyle::AimaXy)
}

/// Cells as `style` writes them, "(3,3)": what [`CoordStyle::parse_cell`]
/// reads back, so a label copied from a sheet or an explanation names its cell.
pub fn style_label(grid: &Gridworld, style: CoordStyle) -> impl Fn(usize) -> String + '_ {
    move |s| {
        let (r, c) = grid.position(s);
        style.format(grid, r, c)
    }
}

/// A probability, γ or reward as short as it is exact: 0.8, 0.9, -0.04, 100.
pub fn short(v: f64) -> String {
    let s = fmt_value(v, SHORT_DECIMALS);
    if s.contains('.') {
        s.trim_end_matches('0').trim_end_matches('.').to_string()
    } else {
        s
    }
}

/// A value used as a factor: negatives in parentheses, "0.1·(-0.0400)".
fn factor(v: f64, d: usize) -> String {
    let s = fmt_value(v, d);
    if s.starts_with('-') {
        format!("({s})")
    } else {
        s
    }
}

/// Digits as Unicode subscripts: 12 → "₁₂".
pub fn subscript(k: usize) -> String {
    k.to_string()
        .chars()
        .map(|c| char::from_u32(0x2080 + c.to_digit(10).unwrap_or(0)).unwrap_or(c))
        .collect()
}

/// The kind of a row of a worked update.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Row {
    /// "U₂(1,1) = …": names the quantity.
    Head,
    /// One action's line inside the braces.
    Action,
    /// The closing brace.
    Close,
    /// "= …": the next step of the arithmetic.
    Continue,
}

/// The pieces that differ between the text and the LaTeX rendering.
trait Style {
    fn join(&self, rows: &[(Row, String)]) -> String;
    /// The "=" of the head and continuation rows (LaTeX: the alignment point).
    fn eq(&self) -> &'static str;
    fn dot(&self) -> &'static str;
    fn gamma(&self) -> &'static str;
    fn lbrace(&self) -> &'static str;
    fn rbrace(&self) -> &'static str;
    fn max(&self) -> String;
    fn argmax(&self) -> String;
    fn average(&self) -> String;
    fn mark(&self, what: &str) -> String;
    fn action_label(&self, name: &str) -> String;
    /// Between an action's terms and their numbers: a space in text, a new
    /// aligned line in LaTeX (one line of both runs past a page's margin).
    fn action_break(&self) -> &'static str {
        " "
    }
    fn words(&self, w: &str) -> String;
    /// U_k, U^π_k, U* or U^π; `read` names the values read (sweep k − 1).
    fn utility(&self, evaluation: bool, stage: Stage, read: bool) -> String;
    fn q(&self, stage: Stage) -> String;
    fn q_args(&self, here: &str, a: Action) -> String;
    /// π(s), or π*(s) for the optimal policy.
    fn pi(&self, here: &str, optimal: bool) -> String;
}

struct TextStyle;

impl Style for TextStyle {
    fn join(&self, rows: &[(Row, String)]) -> String {
        let mut out = String::new();
        for (i, (kind, text)) in rows.iter().enumerate() {
            if i > 0 {
                out.push('\n');
            }
            out.push_str(match kind {
                Row::Head => "",
                Row::Action => "    ",
                Row::Close | Row::Continue => "  ",
            });
            out.push_str(text);
        }
        out
    }
    fn eq(&self) -> &'static str {
        "="
    }
    fn dot(&self) -> &'static str {
        "·"
    }
    fn gamma(&self) -> &'static str {
        "γ"
    }
    fn lbrace(&self) -> &'static str {
        "{"
    }
    fn rbrace(&self) -> &'static str {
        "}"
    }
    fn max(&self) -> String {
        "max".into()
    }
    fn argmax(&self) -> String {
        "argmax".into()
    }
    fn average(&self) -> String {
        "¼ Σ_a".into()
    }
    fn mark(&self, what: &str) -> String {
        format!("  ← {what}")
    }
    fn action_label(&self, name: &str) -> String {
        format!("{:<7}", format!("{name}:"))
    }
    fn words(&self, w: &str) -> String {
        w.to_string()
    }
    fn utility(&self, evaluation: bool, stage: Stage, read: bool) -> String {
        let pi = if evaluation { "^π" } else { "" };
        match stage {
            Stage::Sweep(k) => format!("U{pi}{}", subscript(if read { k.saturating_sub(1) } else { k })),
            Stage::FixedPoint if evaluation => "U^π".into(),
            Stage::FixedPoint => "U*".into(),
        }
    }
    fn q(&self, stage: Stage) -> String {
        match stage {
            Stage::Sweep(k) => format!("Q{}", subscript(k)),
            Stage::FixedPoint => "Q".into(),
        }
    }
    fn q_args(&self, here: &str, a: Action) -> String {
        format!("({here}, {})", a.name())
    }
    fn pi(&self, here: &str, optimal: bool) -> String {
        format!("π{}{here}", if optimal { "*" } else { "" })
    }
}

struct LatexStyle;

impl Style for LatexStyle {
    fn join(&self, rows: &[(Row, String)]) -> String {
        let body: Vec<&str> = rows.iter().map(|(_, t)| t.as_str()).collect();
        format!("\\begin{{align*}}\n{}\n\\end{{align*}}\n", body.join(" \\\\\n"))
    }
    fn eq(&self) -> &'static str {
        "&="
    }
    fn dot(&self) -> &'static str {
        "\\cdot "
    }
    fn gamma(&self) -> &'static str {
        "\\gamma "
    }
    fn lbrace(&self) -> &'static str {
        "\\{"
    }
    fn rbrace(&self) -> &'static str {
        "&\\}"
    }
    fn max(&self) -> String {
        "\\max".into()
    }
    fn argmax(&self) -> String {
        "\\operatorname{argmax}".into()
    }
    fn average(&self) -> String {
        "\\tfrac14 \\sum_a".into()
    }
    fn mark(&self, _what: &str) -> String {
        " \\quad\\leftarrow \\max".into()
    }
    fn action_label(&self, name: &str) -> String {
        format!("&\\quad\\text{{{name}: }} ")
    }
    fn action_break(&self) -> &'static str {
        " \\\\\n&\\qquad "
    }
    fn words(&self, w: &str) -> String {
        format!("\\text{{{}}}", super::sheet::latex_escape(w))
    }
    fn utility(&self, evaluation: bool, stage: Stage, read: bool) -> String {
        let pi = if evaluation { "^{\\pi}" } else { "" };
        match stage {
            Stage::Sweep(k) => format!("U{pi}_{{{}}}", if read { k.saturating_sub(1) } else { k }),
            Stage::FixedPoint if evaluation => "U^{\\pi}".into(),
            Stage::FixedPoint => "U^{*}".into(),
        }
    }
    fn q(&self, stage: Stage) -> String {
        match stage {
            Stage::Sweep(k) => format!("Q_{{{k}}}"),
            Stage::FixedPoint => "Q".into(),
        }
    }
    fn q_args(&self, here: &str, a: Action) -> String {
        format!("({here}, \\text{{{}}})", a.name())
    }
    fn pi(&self, here: &str, optimal: bool) -> String {
        format!("\\pi{}{here}", if optimal { "^{*}" } else { "" })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::gridworld::layout;
    use crate::solve;

    #[test]
    fn numbers_are_written_short() {
        assert_eq!(short(1.0 - 0.3), "0.7");
        assert_eq!(short(100.0), "100");
        assert_eq!(short(-0.04), "-0.04");
        assert_eq!(short(-0.0), "0");
        assert_eq!(subscript(12), "₁₂");
        assert_eq!(factor(-0.5, 2), "(-0.50)");
    }

    #[test]
    fn terminals_are_written_in_both_conventions() {
        for (convention, want) in [
            ("state", "U₂(2,1) = R(2,1) = 5.00"),
            (
                "transition",
                "U₂(2,1) = 0 (a terminal: its reward 5 is paid on entering it)",
            ),
        ] {
            let g = layout::parse(&format!("reward_convention: {convention}\n. 5\n")).unwrap();
            let m = g.model();
            let u = solve::value_iteration::sweeps(&m, 1).utility;
            let rec = solve::record(&m, 1, &u);
            let w = WorkedUpdate::new(&g, &rec, Combine::Max, Stage::Sweep(2), false);
            assert_eq!(w.to_text(&aima_label(&g), 2), want);
        }
    }

    #[test]
    fn a_policy_update_is_one_line_and_the_average_four() {
        let g = layout::parse("noise: 0\ngamma: 0.5\nliving_reward: -1\n. 10\n").unwrap();
        let m = g.model();
        let u = vec![2.0, 10.0];
        let rec = solve::record(&m, 0, &u);
        let w = WorkedUpdate::new(&g, &rec, Combine::Policy(Action::Right), Stage::FixedPoint, true);
        assert_eq!(w.value, -1.0 + 0.5 * 10.0);
        assert_eq!(
            w.to_text(&aima_label(&g), 1),
            "U^π(1,1) = R(1,1) + γ·[1·U^π(2,1)]\n  = -1 + 0.5·[1·10.0]\n  = -1 + 0.5·10.0 = 4.0"
        );
        let w = WorkedUpdate::new(&g, &rec, Combine::Average, Stage::Sweep(3), true);
        assert_eq!(w.lines.len(), 4);
        assert_eq!(w.value, -1.0 + 0.5 * (10.0 + 2.0 + 2.0 + 2.0) / 4.0);
        assert!(w
            .to_text(&aima_label(&g), 1)
            .starts_with("U^π₃(1,1) = R(1,1) + γ·¼ Σ_a{"));
    }
}
