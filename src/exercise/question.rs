//! What an exercise asks, and its compact code for share links.
//!
//! A [`Question`] names a cell (row, col) (0-based from the top), what is
//! asked about it ([`Ask`]: U, Q(s, a) or the greedy arrow), how the values
//! are computed ([`Solver`]: value iteration, or evaluation of a policy) and
//! when ([`Stage`]: after sweep k from U₀ = 0, or at the fixed point), with
//! the decimals the answer is given to and the tolerance it is checked with
//! (default: half a unit of the last decimal).
//!
//! **Code** (what a share link carries after the layout, see
//! [`super::Exercise::to_fragment`]): fields separated by `~`, only URL-safe
//! characters (RFC 3986 unreserved), so a link needs no escaping:
//!
//! ```text
//! u~2_0~vi~k2~d2            U₂ of cell (2, 0) by value iteration, 2 decimals
//! q-up~2_0~vi~fp~d3~t0.01   Q*((2,0), up), 3 decimals, tolerance 0.01
//! a~1_1~pe-random~k3~d0     the greedy arrow after 3 sweeps evaluating the random policy
//! u~0_0~pe-rdx.l~fp~d2      U^π for the given arrows (row-major; x = none, . = wall/terminal)
//! ```

use super::ExerciseError;
use crate::gridworld::Action;
use crate::number::{parse_number, NumberSpec};
use serde::{Deserialize, Serialize};

pub use super::worked::Stage;

/// Most decimals a question may ask for.
pub const MAX_DECIMALS: u8 = 10;
/// Largest sweep a question may ask about.
pub const MAX_SWEEP: usize = 1000;
/// Longest question code accepted (a given policy has one letter a cell).
pub const MAX_CODE_LEN: usize = 1_000_100;

/// What is asked about the cell.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Ask {
    /// U(s).
    Utility,
    /// Q(s, a) of this action.
    QValue(Action),
    /// The greedy action π(s) = argmax_a Q(s, a) ("predict the arrow").
    GreedyAction,
}

/// The policy a question evaluates.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum PolicySpec {
    /// The greedy policy of U* (ties: the first in up, right, down, left).
    Optimal,
    /// π(a|s) = 1/4 for every action.
    Random,
    /// π(s) for every cell, row-major; `None` for walls and terminals.
    Arrows(Vec<Option<Action>>),
}

/// How the values are computed.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Solver {
    /// U_{k+1}(s) = max_a Σ P [r + γ U_k(s')] (synchronous sweeps).
    ValueIteration,
    /// U^π_{k+1}(s) = Σ_a π(a|s) Σ P [r + γ U^π_k(s')], or the exact U^π.
    Evaluation(PolicySpec),
}

/// One question about one cell.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Question {
    /// 0-based from the top.
    pub row: usize,
    /// 0-based from the left.
    pub col: usize,
    pub ask: Ask,
    pub solver: Solver,
    pub stage: Stage,
    /// Decimals the answer is given to.
    pub decimals: u8,
    /// The tolerance of the check; `None`: half a unit of the last decimal.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub tolerance: Option<f64>,
}

impl Question {
    /// U_k(s) after `k` synchronous sweeps of value iteration from U₀ = 0.
    pub fn utility(row: usize, col: usize, k: usize) -> Self {
        Question {
            row,
            col,
            ask: Ask::Utility,
            solver: Solver::ValueIteration,
            stage: Stage::Sweep(k),
            decimals: 2,
            tolerance: None,
        }
    }

    /// U*(s), the fixed point.
    pub fn optimal_utility(row: usize, col: usize) -> Self {
        Question {
            stage: Stage::FixedPoint,
            ..Question::utility(row, col, 1)
        }
    }

    /// The same question with other decimals.
    pub fn with_decimals(mut self, decimals: u8) -> Self {
        self.decimals = decimals;
        self
    }

    /// The tolerance the check uses: the stated one, or 0.5 · 10^−decimals.
    pub fn tolerance(&self) -> f64 {
        self.tolerance
            .unwrap_or_else(|| 0.5 * 10f64.powi(-i32::from(self.decimals.min(MAX_DECIMALS))))
    }

    /// The question's code (see the module docs).
    pub fn to_code(&self) -> String {
        let ask = match self.ask {
            Ask::Utility => "u".to_string(),
            Ask::QValue(a) => format!("q-{}", a.name()),
            Ask::GreedyAction => "a".to_string(),
        };
        let solver = match &self.solver {
            Solver::ValueIteration => "vi".to_string(),
            Solver::Evaluation(PolicySpec::Optimal) => "pe-optimal".to_string(),
            Solver::Evaluation(PolicySpec::Random) => "pe-random".to_string(),
            Solver::Evaluation(PolicySpec::Arrows(arrows)) => {
                let letters: String = arrows
                    .iter()
                    .map(|a| match a {
                        Some(Action::Up) => 'u',
                        Some(Action::Right) => 'r',
                        Some(Action::Down) => 'd',
                        Some(Action::Left) => 'l',
                        None => '.',
                    })
                    .collect();
                format!("pe-{letters}")
            }
        };
        let stage = match self.stage {
            Stage::Sweep(k) => format!("k{k}"),
            Stage::FixedPoint => "fp".to_string(),
        };
        let mut code = format!("{ask}~{}_{}~{solver}~{stage}~d{}", self.row, self.col, self.decimals);
        if let Some(t) = self.tolerance {
            code.push_str(&format!("~t{t}"));
        }
        code
    }

    /// Reads a code; every malformed part is an error that names it.
    pub fn from_code(code: &str) -> Result<Self, ExerciseError> {
        if code.len() > MAX_CODE_LEN {
            return Err(ExerciseError::BadCode(format!(
                "it is {} characters long (at most {MAX_CODE_LEN})",
                code.len()
            )));
        }
        let bad = |what: &str| ExerciseError::BadCode(what.to_string());
        let parts: Vec<&str> = code.split('~').collect();
        if !(5..=6).contains(&parts.len()) {
            return Err(bad("expected 5 or 6 fields separated by `~`"));
        }
        let ask = match parts[0] {
            "u" => Ask::Utility,
            "a" => Ask::GreedyAction,
            other => match other.strip_prefix("q-").and_then(Action::parse) {
                Some(a) => Ask::QValue(a),
                None => return Err(bad(&format!("unknown question kind `{other}` (u, q-up…q-left or a)"))),
            },
        };
        let (row, col) = parts[1]
            .split_once('_')
            .and_then(|(r, c)| Some((parse_count(r)?, parse_count(c)?)))
            .ok_or_else(|| bad(&format!("bad cell `{}` (expected ROW_COL)", parts[1])))?;
        let solver = match parts[2] {
            "vi" => Solver::ValueIteration,
            "pe-optimal" => Solver::Evaluation(PolicySpec::Optimal),
            "pe-random" => Solver::Evaluation(PolicySpec::Random),
            other => match other.strip_prefix("pe-") {
                Some(letters) => {
                    let arrows: Option<Vec<Option<Action>>> = letters
                        .chars()
                        .map(|c| match c {
                            'u' => Some(Some(Action::Up)),
                            'r' => Some(Some(Action::Right)),
                            'd' => Some(Some(Action::Down)),
                            'l' => Some(Some(Action::Left)),
                            '.' | 'x' => Some(None),
                            _ => None,
                        })
                        .collect();
                    Solver::Evaluation(PolicySpec::Arrows(
                        arrows.ok_or_else(|| bad("a policy's arrows are the letters u, r, d, l and `.`"))?,
                    ))
                }
                None => {
                    return Err(bad(&format!(
                        "unknown solver `{other}` (vi, pe-optimal, pe-random or pe-ARROWS)"
                    )))
                }
            },
        };
        let stage = match parts[3] {
            "fp" => Stage::FixedPoint,
            other => Stage::Sweep(
                other
                    .strip_prefix('k')
                    .and_then(parse_count)
                    .ok_or_else(|| bad(&format!("bad stage `{other}` (kK or fp)")))?,
            ),
        };
        let decimals = parts[4]
            .strip_prefix('d')
            .and_then(|d| d.parse::<u8>().ok())
            .ok_or_else(|| bad(&format!("bad decimals `{}` (dD)", parts[4])))?;
        let tolerance = match parts.get(5) {
            None => None,
            Some(t) => Some(
                t.strip_prefix('t')
                    .and_then(|t| t.parse::<f64>().ok())
                    .ok_or_else(|| bad(&format!("bad tolerance `{t}` (tT)")))?,
            ),
        };
        let q = Question {
            row,
            col,
            ask,
            solver,
            stage,
            decimals,
            tolerance,
        };
        q.validate_shape()?;
        Ok(q)
    }

    /// The checks that do not need the layout.
    pub fn validate_shape(&self) -> Result<(), ExerciseError> {
        match self.stage {
            Stage::Sweep(0) => return Err(ExerciseError::SweepZero),
            Stage::Sweep(k) if k > MAX_SWEEP => return Err(ExerciseError::SweepTooLarge { sweep: k }),
            _ => {}
        }
        if self.decimals > MAX_DECIMALS {
            return Err(ExerciseError::Decimals(self.decimals));
        }
        if let Some(t) = self.tolerance {
            if !(t.is_finite() && t >= 0.0) {
                return Err(ExerciseError::Tolerance(t));
            }
        }
        Ok(())
    }
}

/// A non-negative count of at most 7 digits.
fn parse_count(s: &str) -> Option<usize> {
    if s.is_empty() || s.len() > 7 || !s.bytes().all(|b| b.is_ascii_digit()) {
        return None;
    }
    s.parse().ok()
}

/// What a student answers.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Answer {
    Number(f64),
    Action(Action),
}

impl Answer {
    /// "0.75", "-3", "−3", "3,01" (a decimal comma, as German and Slovenian
    /// write it: [`crate::number::parse_number`]'s rules), "up" (an action
    /// name answers the greedy-action question).
    pub fn parse(text: &str) -> Result<Self, ExerciseError> {
        let t = text.trim();
        if let Some(a) = Action::parse(&t.to_ascii_lowercase()) {
            return Ok(Answer::Action(a));
        }
        match parse_number(t, &NumberSpec::range(f64::MIN, f64::MAX)) {
            Ok(x) => Ok(Answer::Number(x)),
            Err(_) => Err(ExerciseError::BadAnswer(text.chars().take(40).collect())),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_default_tolerance_is_half_a_unit_of_the_last_decimal() {
        assert_eq!(Question::utility(0, 0, 1).tolerance(), 0.005);
        assert_eq!(Question::utility(0, 0, 1).with_decimals(0).tolerance(), 0.5);
        let stated = Question {
            tolerance: Some(0.1),
            ..Question::utility(0, 0, 1)
        };
        assert_eq!(stated.tolerance(), 0.1);
    }

    #[test]
    fn codes_round_trip_and_are_url_safe() {
        let questions = [
            Question::utility(2, 0, 2),
            Question::optimal_utility(11, 7).with_decimals(10),
            Question {
                ask: Ask::QValue(Action::Left),
                solver: Solver::Evaluation(PolicySpec::Arrows(vec![Some(Action::Up), None, Some(Action::Right)])),
                tolerance: Some(1e-3),
                ..Question::utility(0, 1, 999)
            },
            Question {
                ask: Ask::GreedyAction,
                solver: Solver::Evaluation(PolicySpec::Random),
                ..Question::utility(3, 3, 1)
            },
        ];
        for q in questions {
            let code = q.to_code();
            assert!(
                code.bytes().all(|b| b.is_ascii_alphanumeric() || b"-._~".contains(&b)),
                "{code}"
            );
            assert_eq!(Question::from_code(&code).unwrap(), q, "{code}");
        }
        assert_eq!(Question::utility(2, 0, 2).to_code(), "u~2_0~vi~k2~d2");
    }

    #[test]
    fn codes_out_of_range_are_errors() {
        assert_eq!(Question::from_code("u~2_0~vi~k0~d2"), Err(ExerciseError::SweepZero));
        assert_eq!(
            Question::from_code("u~2_0~vi~k1001~d2"),
            Err(ExerciseError::SweepTooLarge { sweep: 1001 })
        );
        assert_eq!(Question::from_code("u~2_0~vi~k1~d11"), Err(ExerciseError::Decimals(11)));
        assert!(matches!(
            Question::from_code("u~2_0~vi~k1~d1~tinf"),
            Err(ExerciseError::Tolerance(_))
        ));
        assert!(matches!(
            Question::from_code("u~+2_0~vi~k1~d1"),
            Err(ExerciseError::BadCode(_))
        ));
    }
}
