//! What the Learn view's controls set: the learner and its parameters, and
//! how they become a core [`Config`].

use crate::gridworld::Gridworld;
use crate::i18n::{localise_number, tr, Lang, Text};
use crate::learn::{
    optimal_policy, schedule, Config, EpsilonSchedule, Exploration, ExplorationFunction, FixedPolicy, LearningRate,
    Method, Start, TraceKind, Traces, DEFAULT_STEP_CAP,
};

/// The learners offered.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum LearnerChoice {
    TdOptimal,
    TdRandom,
    QLearning,
    Sarsa,
    DynaQ,
    AdpActive,
    AdpOptimal,
    AdpRandom,
}

impl LearnerChoice {
    pub const ALL: [LearnerChoice; 8] = [
        LearnerChoice::TdOptimal,
        LearnerChoice::TdRandom,
        LearnerChoice::QLearning,
        LearnerChoice::Sarsa,
        LearnerChoice::DynaQ,
        LearnerChoice::AdpActive,
        LearnerChoice::AdpOptimal,
        LearnerChoice::AdpRandom,
    ];
    pub fn id(self) -> &'static str {
        match self {
            LearnerChoice::TdOptimal => "td-optimal",
            LearnerChoice::TdRandom => "td-random",
            LearnerChoice::QLearning => "q-learning",
            LearnerChoice::Sarsa => "sarsa",
            LearnerChoice::DynaQ => "dyna-q",
            LearnerChoice::AdpActive => "adp-active",
            LearnerChoice::AdpOptimal => "adp-optimal",
            LearnerChoice::AdpRandom => "adp-random",
        }
    }
    /// The catalogue id of its name (`learner-<id>`).
    pub fn label(self) -> &'static str {
        match self {
            LearnerChoice::TdOptimal => "learner-td-optimal",
            LearnerChoice::TdRandom => "learner-td-random",
            LearnerChoice::QLearning => "learner-q-learning",
            LearnerChoice::Sarsa => "learner-sarsa",
            LearnerChoice::DynaQ => "learner-dyna-q",
            LearnerChoice::AdpActive => "learner-adp-active",
            LearnerChoice::AdpOptimal => "learner-adp-optimal",
            LearnerChoice::AdpRandom => "learner-adp-random",
        }
    }
    /// The catalogue id of a short name for headings and legends.
    pub fn short(self) -> &'static str {
        match self {
            LearnerChoice::TdOptimal => "learner-short-td-optimal",
            LearnerChoice::TdRandom => "learner-short-td-random",
            LearnerChoice::QLearning => "learner-short-q-learning",
            LearnerChoice::Sarsa => "learner-short-sarsa",
            LearnerChoice::DynaQ => "learner-short-dyna-q",
            LearnerChoice::AdpActive => "learner-short-adp-active",
            LearnerChoice::AdpOptimal => "learner-short-adp-optimal",
            LearnerChoice::AdpRandom => "learner-short-adp-random",
        }
    }
    pub fn parse(id: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|c| c.id() == id)
    }
    /// Learns Q (else U, with Q from a look-ahead).
    pub fn learns_q(self) -> bool {
        matches!(
            self,
            LearnerChoice::QLearning | LearnerChoice::Sarsa | LearnerChoice::DynaQ
        )
    }
    /// Follows a fixed policy.
    pub fn passive(self) -> bool {
        matches!(
            self,
            LearnerChoice::TdOptimal | LearnerChoice::TdRandom | LearnerChoice::AdpOptimal | LearnerChoice::AdpRandom
        )
    }
    /// Uses α.
    pub fn uses_alpha(self) -> bool {
        !matches!(
            self,
            LearnerChoice::AdpActive | LearnerChoice::AdpOptimal | LearnerChoice::AdpRandom
        )
    }
    /// Eligibility traces are supported.
    pub fn supports_traces(self) -> bool {
        matches!(
            self,
            LearnerChoice::TdOptimal | LearnerChoice::TdRandom | LearnerChoice::QLearning | LearnerChoice::Sarsa
        )
    }
    /// Follows the uniform random policy (its true values are U^π, not U*).
    pub fn random_policy(self) -> bool {
        matches!(self, LearnerChoice::TdRandom | LearnerChoice::AdpRandom)
    }
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum RateKind {
    Constant,
    InverseCount,
    Decay,
}

impl RateKind {
    pub const ALL: [RateKind; 3] = [RateKind::Constant, RateKind::InverseCount, RateKind::Decay];
    pub fn id(self) -> &'static str {
        match self {
            RateKind::Constant => "constant",
            RateKind::InverseCount => "inverse",
            RateKind::Decay => "decay",
        }
    }
    /// The catalogue id of its name.
    pub fn label(self) -> &'static str {
        match self {
            RateKind::Constant => "rate-constant",
            RateKind::InverseCount => "rate-inverse",
            RateKind::Decay => "rate-decay",
        }
    }
    pub fn parse(id: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|c| c.id() == id)
    }
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ExploreKind {
    EpsilonGreedy,
    Function,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum TraceChoice {
    Off,
    Accumulating,
    Replacing,
}

impl TraceChoice {
    pub const ALL: [TraceChoice; 3] = [TraceChoice::Off, TraceChoice::Accumulating, TraceChoice::Replacing];
    pub fn id(self) -> &'static str {
        match self {
            TraceChoice::Off => "off",
            TraceChoice::Accumulating => "accumulating",
            TraceChoice::Replacing => "replacing",
        }
    }
    /// The catalogue id of its name.
    pub fn label(self) -> &'static str {
        match self {
            TraceChoice::Off => "traces-off",
            TraceChoice::Accumulating => "traces-accumulating",
            TraceChoice::Replacing => "traces-replacing",
        }
    }
    pub fn parse(id: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|c| c.id() == id)
    }
}

/// Everything that defines a learner's run (a change starts it over).
#[derive(Debug, Clone, PartialEq)]
pub struct Settings {
    pub learner: LearnerChoice,
    pub rate: RateKind,
    pub alpha: f64,
    /// α(N) = c/(d + N): AIMA's 60/(59 + N) by default.
    pub c: f64,
    pub d: f64,
    pub explore: ExploreKind,
    pub eps_start: f64,
    pub eps_end: f64,
    pub eps_episodes: usize,
    pub r_plus: f64,
    pub n_e: u64,
    pub traces: TraceChoice,
    pub lambda: f64,
    pub planning: usize,
    pub step_cap: usize,
    pub seed: u64,
    pub random_start: bool,
    pub initial: f64,
}

impl Default for Settings {
    fn default() -> Self {
        let f = schedule::DEFAULT_EXPLORATION_FUNCTION;
        Settings {
            learner: LearnerChoice::QLearning,
            rate: RateKind::Constant,
            alpha: schedule::DEFAULT_ALPHA,
            c: 60.0,
            d: 59.0,
            explore: ExploreKind::EpsilonGreedy,
            eps_start: 1.0,
            eps_end: 0.05,
            eps_episodes: 100,
            r_plus: f.r_plus,
            n_e: f.n_e,
            traces: TraceChoice::Off,
            lambda: 0.9,
            planning: 5,
            step_cap: DEFAULT_STEP_CAP,
            seed: 0,
            random_start: false,
            initial: 0.0,
        }
    }
}

impl Settings {
    /// The same settings for another learner (the side-by-side panel); ADP
    /// acts by its exploration function as AIMA's does.
    pub fn with_learner(&self, learner: LearnerChoice) -> Settings {
        Settings {
            learner,
            explore: if learner == LearnerChoice::AdpActive {
                ExploreKind::Function
            } else {
                self.explore
            },
            ..self.clone()
        }
    }

    pub fn learning_rate(&self) -> LearningRate {
        match self.rate {
            RateKind::Constant => LearningRate::Constant { alpha: self.alpha },
            RateKind::InverseCount => LearningRate::InverseCount,
            RateKind::Decay => LearningRate::Decay { c: self.c, d: self.d },
        }
    }

    pub fn exploration(&self) -> Exploration {
        match self.explore {
            ExploreKind::EpsilonGreedy => Exploration::EpsilonGreedy(EpsilonSchedule {
                start: self.eps_start,
                end: self.eps_end,
                episodes: self.eps_episodes,
            }),
            ExploreKind::Function => Exploration::Function(ExplorationFunction {
                r_plus: self.r_plus,
                n_e: self.n_e,
            }),
        }
    }

    /// The core config on this grid (validated by [`crate::learn::Agent::new`]).
    pub fn config(&self, grid: &Gridworld) -> Config {
        let method = match self.learner {
            LearnerChoice::TdOptimal => Method::Td {
                policy: optimal_policy(grid),
            },
            LearnerChoice::TdRandom => Method::Td {
                policy: FixedPolicy::UniformRandom,
            },
            LearnerChoice::QLearning => Method::QLearning,
            LearnerChoice::Sarsa => Method::Sarsa,
            LearnerChoice::DynaQ => Method::DynaQ {
                planning_steps: self.planning,
            },
            LearnerChoice::AdpActive => Method::Adp { policy: None },
            LearnerChoice::AdpOptimal => Method::Adp {
                policy: Some(optimal_policy(grid)),
            },
            LearnerChoice::AdpRandom => Method::Adp {
                policy: Some(FixedPolicy::UniformRandom),
            },
        };
        let mut config = Config::new(method);
        config.learning_rate = self.learning_rate();
        config.exploration = self.exploration();
        config.traces = match (self.traces, self.learner.supports_traces()) {
            (TraceChoice::Accumulating, true) => Some(Traces {
                lambda: self.lambda,
                kind: TraceKind::Accumulating,
            }),
            (TraceChoice::Replacing, true) => Some(Traces {
                lambda: self.lambda,
                kind: TraceKind::Replacing,
            }),
            _ => None,
        };
        config.start = if self.random_start {
            Start::RandomOpen
        } else {
            Start::Layout
        };
        config.step_cap = self.step_cap;
        config.initial_value = self.initial;
        config.seed = self.seed;
        config
    }

    /// The settings in the notes' notation, for the panel heading, in `lang`.
    pub fn describe(&self, lang: Lang) -> String {
        let v = |x: f64| localise_number(lang, &x.to_string());
        let mut parts = Vec::new();
        if self.learner.uses_alpha() {
            parts.push(localise_number(lang, &self.learning_rate().describe()));
        }
        if !self.learner.passive() {
            parts.push(match self.explore {
                ExploreKind::EpsilonGreedy if self.eps_start == self.eps_end || self.eps_episodes == 0 => {
                    format!("ε = {}", v(self.eps_end))
                }
                ExploreKind::EpsilonGreedy => Text::new("describe-epsilon-decay")
                    .arg("start", v(self.eps_start))
                    .arg("end", v(self.eps_end))
                    .arg("n", self.eps_episodes)
                    .render(lang),
                ExploreKind::Function => format!("f(u, n): R⁺ = {}, Nₑ = {}", v(self.r_plus), self.n_e),
            });
        }
        if self.learner == LearnerChoice::DynaQ {
            parts.push(Text::new("describe-planning").arg("n", self.planning).render(lang));
        }
        if self.learner.supports_traces() && self.traces != TraceChoice::Off {
            parts.push(format!("λ = {} ({})", v(self.lambda), tr(lang, self.traces.label())));
        }
        parts.push(
            Text::new("describe-seed")
                .arg("seed", self.seed.to_string())
                .render(lang),
        );
        parts.join(", ")
    }
}
