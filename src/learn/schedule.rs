//! Learning-rate schedules α(N), the ε schedule of ε-greedy exploration and
//! the exploration function f(u, n).
//!
//! - α(N): constant α; 1/N (the running mean of the targets); c/(d + N)
//!   (AIMA's α(N) = 60/(59 + N); with d = c it is c/(c + N)), with c > 0 and
//!   d + 1 ≥ c so that the first update has α(1) = c/(d + 1) ≤ 1. N is the entry's update
//!   count including the current update, so N ≥ 1 (1/N starts at α = 1).
//! - ε-greedy (the Dresden notes): a = argmax_a Q(s, a) with probability
//!   1 − ε, a uniformly random action with probability ε; ε decays linearly
//!   from `start` in episode 0 to `end` in episode `episodes` and stays there:
//!   ε_k = start + (end − start) · min(k, E)/E (ε_k = end when E = 0).
//! - Exploration function (the treasure-hunt notes):
//!   f(u, n) = R⁺ if n < N_e, else u; the agent takes argmax_a f(Q(s,a), N(s,a)).

use super::LearnError;
use serde::{Deserialize, Serialize};

/// Default constant α.
pub const DEFAULT_ALPHA: f64 = 0.1;
/// Default ε schedule: 1 → 0.05 over 500 episodes.
pub const DEFAULT_EPSILON: EpsilonSchedule = EpsilonSchedule {
    start: 1.0,
    end: 0.05,
    episodes: 500,
};
/// AIMA's exploration function for the 4 × 3 world: R⁺ = 2, N_e = 5.
pub const DEFAULT_EXPLORATION_FUNCTION: ExplorationFunction = ExplorationFunction { r_plus: 2.0, n_e: 5 };
/// Largest |R⁺| accepted.
pub const MAX_ABS_R_PLUS: f64 = 1e6;

/// α as a function of the update count N of the entry being updated.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case", tag = "kind")]
pub enum LearningRate {
    /// α(N) = α.
    Constant { alpha: f64 },
    /// α(N) = 1/N.
    InverseCount,
    /// α(N) = c/(d + N).
    Decay { c: f64, d: f64 },
}

impl Default for LearningRate {
    fn default() -> Self {
        LearningRate::Constant { alpha: DEFAULT_ALPHA }
    }
}

impl LearningRate {
    /// α(N) for an entry on its N-th update (N = 0 is read as 1).
    #[inline(always)]
    pub fn alpha(&self, n: u64) -> f64 {
        let n = n.max(1) as f64;
        match *self {
            LearningRate::Constant { alpha } => alpha,
            LearningRate::InverseCount => 1.0 / n,
            LearningRate::Decay { c, d } => c / (d + n),
        }
    }

    pub fn validate(&self) -> Result<(), LearnError> {
        match *self {
            LearningRate::Constant { alpha } if !(alpha > 0.0 && alpha <= 1.0) => Err(LearnError::Alpha(alpha)),
            LearningRate::Decay { c, .. } if !(c > 0.0 && c.is_finite()) => Err(LearnError::DecayConstant(c)),
            LearningRate::Decay { c, d } if !(d.is_finite() && d + 1.0 >= c) => Err(LearnError::DecayOffset { c, d }),
            _ => Ok(()),
        }
    }

    /// Reads `0.1`, `1/N` or `C/(D+N)` (e.g. AIMA's `60/(59+N)`; N or n,
    /// spaces allowed) and validates it.
    pub fn parse(text: &str) -> Result<Self, LearnError> {
        let s: String = text
            .chars()
            .filter(|c| !c.is_whitespace())
            .collect::<String>()
            .to_lowercase();
        let syntax = || LearnError::RateSyntax(text.trim().to_string());
        let rate = if s == "1/n" {
            LearningRate::InverseCount
        } else if let Some((num, den)) = s.split_once('/') {
            let inner = den
                .strip_prefix('(')
                .and_then(|d| d.strip_suffix(')'))
                .and_then(|d| d.strip_suffix("+n"))
                .ok_or_else(syntax)?;
            let c: f64 = num.parse().map_err(|_| syntax())?;
            let d: f64 = inner.parse().map_err(|_| syntax())?;
            LearningRate::Decay { c, d }
        } else {
            LearningRate::Constant {
                alpha: s.parse().map_err(|_| syntax())?,
            }
        };
        rate.validate()?;
        Ok(rate)
    }

    /// The schedule in the notes' notation, e.g. `α = 0.1`, `α(N) = 1/N`.
    pub fn describe(&self) -> String {
        match *self {
            LearningRate::Constant { alpha } => format!("α = {alpha}"),
            LearningRate::InverseCount => "α(N) = 1/N".to_string(),
            LearningRate::Decay { c, d } => format!("α(N) = {c}/({d} + N)"),
        }
    }
}

/// ε decaying linearly from `start` to `end` over `episodes` episodes.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct EpsilonSchedule {
    pub start: f64,
    pub end: f64,
    pub episodes: usize,
}

impl EpsilonSchedule {
    /// The same ε in every episode.
    pub fn constant(epsilon: f64) -> Self {
        EpsilonSchedule {
            start: epsilon,
            end: epsilon,
            episodes: 0,
        }
    }

    /// ε_k for episode k (0-based).
    pub fn epsilon(&self, episode: usize) -> f64 {
        if self.episodes == 0 || episode >= self.episodes {
            return self.end;
        }
        self.start + (self.end - self.start) * (episode as f64 / self.episodes as f64)
    }

    pub fn validate(&self) -> Result<(), LearnError> {
        for (which, value) in [("start", self.start), ("end", self.end)] {
            if !(0.0..=1.0).contains(&value) {
                return Err(LearnError::Epsilon { which, value });
            }
        }
        Ok(())
    }

    /// Reads `0.1` (constant) or `START..END` (decaying over `episodes`).
    pub fn parse(text: &str, episodes: usize) -> Result<Self, LearnError> {
        let s = text.trim();
        let syntax = || LearnError::EpsilonSyntax(s.to_string());
        let schedule = match s.split_once("..") {
            Some((a, b)) => EpsilonSchedule {
                start: a.trim().parse().map_err(|_| syntax())?,
                end: b.trim().parse().map_err(|_| syntax())?,
                episodes,
            },
            None => EpsilonSchedule::constant(s.parse().map_err(|_| syntax())?),
        };
        schedule.validate()?;
        Ok(schedule)
    }
}

/// f(u, n) = R⁺ if n < N_e, else u.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct ExplorationFunction {
    /// R⁺: an optimistic value for actions tried fewer than N_e times.
    pub r_plus: f64,
    /// N_e: how often each action should be tried in each state.
    pub n_e: u64,
}

impl ExplorationFunction {
    #[inline(always)]
    pub fn f(&self, u: f64, n: u64) -> f64 {
        if n < self.n_e {
            self.r_plus
        } else {
            u
        }
    }

    pub fn validate(&self) -> Result<(), LearnError> {
        if !(self.r_plus.is_finite() && self.r_plus.abs() <= MAX_ABS_R_PLUS) {
            return Err(LearnError::OptimisticReward(self.r_plus));
        }
        Ok(())
    }
}

/// How an acting learner chooses its actions.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Exploration {
    /// ε-greedy with a decaying ε.
    EpsilonGreedy(EpsilonSchedule),
    /// argmax_a f(Q(s,a), N(s,a)); for ADP, f also enters value iteration.
    Function(ExplorationFunction),
}

impl Default for Exploration {
    fn default() -> Self {
        Exploration::EpsilonGreedy(DEFAULT_EPSILON)
    }
}

impl Exploration {
    pub fn validate(&self) -> Result<(), LearnError> {
        match self {
            Exploration::EpsilonGreedy(e) => e.validate(),
            Exploration::Function(f) => f.validate(),
        }
    }
    /// ε in episode k (0 under the exploration function).
    pub fn epsilon(&self, episode: usize) -> f64 {
        match self {
            Exploration::EpsilonGreedy(e) => e.epsilon(episode),
            Exploration::Function(_) => 0.0,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parses_the_three_rates() {
        assert_eq!(LearningRate::parse("0.5"), Ok(LearningRate::Constant { alpha: 0.5 }));
        assert_eq!(LearningRate::parse(" 1/N "), Ok(LearningRate::InverseCount));
        assert_eq!(
            LearningRate::parse("60/(60 + n)"),
            Ok(LearningRate::Decay { c: 60.0, d: 60.0 })
        );
        // AIMA's own schedule (Fig. 22.2): α(1) = 1, α(61) = 1/2.
        let aima = LearningRate::parse("60/(59+N)").unwrap();
        assert_eq!(aima, LearningRate::Decay { c: 60.0, d: 59.0 });
        assert_eq!((aima.alpha(1), aima.alpha(61)), (1.0, 0.5));
        assert_eq!(aima.describe(), "α(N) = 60/(59 + N)");
        assert_eq!(
            LearningRate::parse("60/(50+N)"),
            Err(LearnError::DecayOffset { c: 60.0, d: 50.0 }),
            "α(1) = 60/51 > 1"
        );
        assert_eq!(LearningRate::parse("1.5"), Err(LearnError::Alpha(1.5)));
        assert_eq!(LearningRate::parse("0"), Err(LearnError::Alpha(0.0)));
        assert!(matches!(LearningRate::parse("fast"), Err(LearnError::RateSyntax(_))));
        assert_eq!(LearningRate::parse("-2/(-2+N)"), Err(LearnError::DecayConstant(-2.0)));
    }

    #[test]
    fn parses_epsilon() {
        assert_eq!(EpsilonSchedule::parse("0.1", 9), Ok(EpsilonSchedule::constant(0.1)));
        let e = EpsilonSchedule::parse("1..0.05", 100).unwrap();
        assert_eq!((e.start, e.end, e.episodes), (1.0, 0.05, 100));
        assert!(matches!(
            EpsilonSchedule::parse("1..2", 100),
            Err(LearnError::Epsilon { which: "end", .. })
        ));
        assert!(matches!(
            EpsilonSchedule::parse("x", 1),
            Err(LearnError::EpsilonSyntax(_))
        ));
    }

    #[test]
    fn exploration_function_is_optimistic_until_n_e() {
        let f = ExplorationFunction { r_plus: 2.0, n_e: 5 };
        assert_eq!(f.f(-3.0, 0), 2.0);
        assert_eq!(f.f(-3.0, 4), 2.0);
        assert_eq!(f.f(-3.0, 5), -3.0);
        assert!(ExplorationFunction {
            r_plus: f64::NAN,
            n_e: 1
        }
        .validate()
        .is_err());
    }
}
