//! The Deep RL view's settings ([`DeepSettings`]): the task
//! ([`TaskKind`]: the cart-pole, the Plan view's gridworld, Catch), the
//! learner ([`DeepMethod`]: DQN, or REINFORCE with a network), the
//! gridworld's input features, the seed, the episode limit and the stopping
//! rule, and the learner's hyper-parameters as typed numbers
//! ([`DeepField`], each with its range) and switches ([`DeepToggle`]). The
//! defaults are the core's tuned configs ([`DqnConfig::cartpole`],
//! [`DqnConfig::catch`], [`DqnConfig::gridworld`] with the layout's γ,
//! [`ReinforceNnConfig::cartpole`], [`ReinforceNnConfig::catch`]) and the
//! command line's episode budgets.

use super::reinforce_nn::{BaselineConfig, ReinforceNnConfig};
use super::{Architecture, DqnConfig, Features};
use crate::gridworld::Gridworld;
use crate::nn::Loss;
use crate::number::NumberSpec;

/// Most numbers the replay memory may hold per stored state side (N × n_0):
/// with φ_t and φ_{t+1} in f64, 2 × 4·10⁶ × 8 bytes = 64 MB.
pub const MAX_REPLAY_NUMBERS: usize = 4_000_000;

/// The task the network learns.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum TaskKind {
    CartPole,
    Gridworld,
    Catch,
}

impl TaskKind {
    pub const ALL: [TaskKind; 3] = [TaskKind::CartPole, TaskKind::Gridworld, TaskKind::Catch];
    pub fn id(self) -> &'static str {
        match self {
            TaskKind::CartPole => "cartpole",
            TaskKind::Gridworld => "gridworld",
            TaskKind::Catch => "catch",
        }
    }
    /// The catalogue id of its name.
    pub fn label(self) -> &'static str {
        match self {
            TaskKind::CartPole => "deep-task-cartpole",
            TaskKind::Gridworld => "deep-task-gridworld",
            TaskKind::Catch => "deep-task-catch",
        }
    }
    pub fn parse(id: &str) -> Option<TaskKind> {
        TaskKind::ALL.into_iter().find(|t| t.id() == id)
    }
}

/// The learning method.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum DeepMethod {
    Dqn,
    /// REINFORCE with a network policy (cart-pole and Catch).
    Reinforce,
}

impl DeepMethod {
    pub const ALL: [DeepMethod; 2] = [DeepMethod::Dqn, DeepMethod::Reinforce];
    pub fn id(self) -> &'static str {
        match self {
            DeepMethod::Dqn => "dqn",
            DeepMethod::Reinforce => "reinforce-nn",
        }
    }
    pub fn label(self) -> &'static str {
        match self {
            DeepMethod::Dqn => "deep-method-dqn",
            DeepMethod::Reinforce => "deep-method-reinforce",
        }
    }
    pub fn parse(id: &str) -> Option<DeepMethod> {
        DeepMethod::ALL.into_iter().find(|m| m.id() == id)
    }
    /// The method's short name (the same in every language).
    pub fn short(self) -> &'static str {
        match self {
            DeepMethod::Dqn => "DQN",
            DeepMethod::Reinforce => "REINFORCE",
        }
    }
    /// Whether it is offered on `task` (REINFORCE is for the cart-pole and Catch).
    pub fn offered(self, task: TaskKind) -> bool {
        !(self == DeepMethod::Reinforce && task == TaskKind::Gridworld)
    }
}

/// Everything that defines a run.
#[derive(Debug, Clone, PartialEq)]
pub struct DeepSettings {
    pub task: TaskKind,
    pub method: DeepMethod,
    /// The gridworld's input features.
    pub features: Features,
    /// Gridworld episodes start in a random open cell (else the layout's start).
    pub random_start: bool,
    /// DQN's hyper-parameters (its `seed` is `seed` below).
    pub dqn: DqnConfig,
    /// REINFORCE's (its `seed` is `seed` below).
    pub reinforce: ReinforceNnConfig,
    pub seed: u64,
    /// Training episodes at most.
    pub limit: usize,
    /// Stop when the greedy policy balances the cart-pole or solves Catch.
    pub stop_when_solved: bool,
}

impl DeepSettings {
    /// The working defaults of `task` and `method` (a gridworld's γ is its layout's).
    pub fn defaults(task: TaskKind, method: DeepMethod, grid: Option<&Gridworld>) -> DeepSettings {
        let (mut dqn, reinforce) = match task {
            TaskKind::CartPole => (DqnConfig::cartpole(), ReinforceNnConfig::cartpole()),
            TaskKind::Catch => (DqnConfig::catch(), ReinforceNnConfig::catch()),
            TaskKind::Gridworld => (
                DqnConfig::gridworld(grid.map_or(1.0, |g| g.params().discount)),
                ReinforceNnConfig::cartpole(),
            ),
        };
        if let Some(g) = grid.filter(|_| task == TaskKind::Gridworld) {
            // One-hot inputs on a large layout: keep the memory within bounds.
            let inputs = g.cells().len().max(1);
            dqn.replay_capacity = dqn.replay_capacity.min(MAX_REPLAY_NUMBERS / inputs).max(1);
        }
        let method = if method.offered(task) { method } else { DeepMethod::Dqn };
        DeepSettings {
            task,
            method,
            features: Features::OneHot,
            random_start: true,
            dqn,
            reinforce,
            seed: 0,
            limit: default_limit(task, method),
            stop_when_solved: true,
        }
    }

    /// Whether `other` trains the same learner (the limit and the stopping
    /// rule may differ: a stopped run continues under them).
    pub fn same_learner(&self, other: &DeepSettings) -> bool {
        DeepSettings {
            limit: 0,
            stop_when_solved: false,
            ..self.clone()
        } == DeepSettings {
            limit: 0,
            stop_when_solved: false,
            ..other.clone()
        }
    }

    /// The architecture the method's network has.
    pub fn network(&self) -> &Architecture {
        match self.method {
            DeepMethod::Dqn => &self.dqn.network,
            DeepMethod::Reinforce => &self.reinforce.network,
        }
    }
    pub(crate) fn network_mut(&mut self) -> &mut Architecture {
        match self.method {
            DeepMethod::Dqn => &mut self.dqn.network,
            DeepMethod::Reinforce => &mut self.reinforce.network,
        }
    }

    /// The checks of the greedy policy apply (the cart-pole and Catch).
    pub fn checks(&self) -> bool {
        self.stop_when_solved && self.task != TaskKind::Gridworld
    }
}

/// The default episode limit: the command line's default budgets.
pub fn default_limit(task: TaskKind, method: DeepMethod) -> usize {
    match (task, method) {
        (TaskKind::CartPole, DeepMethod::Dqn) => 500,
        (TaskKind::CartPole, DeepMethod::Reinforce) => 1000,
        (TaskKind::Catch, DeepMethod::Dqn) => 500,
        (TaskKind::Catch, DeepMethod::Reinforce) => 2000,
        (TaskKind::Gridworld, _) => 1000,
    }
}

/// A number setting of the learners.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum DeepField {
    HiddenLayers,
    HiddenUnits,
    LearningRate,
    Discount,
    BatchSize,
    ReplayCapacity,
    LearningStarts,
    TargetSync,
    EpsilonEnd,
    EpsilonSteps,
    EpisodesPerUpdate,
    BaselineRate,
}

impl DeepField {
    /// DQN's settings, in the order shown.
    pub const DQN: [DeepField; 10] = [
        DeepField::HiddenLayers,
        DeepField::HiddenUnits,
        DeepField::LearningRate,
        DeepField::Discount,
        DeepField::BatchSize,
        DeepField::ReplayCapacity,
        DeepField::LearningStarts,
        DeepField::TargetSync,
        DeepField::EpsilonEnd,
        DeepField::EpsilonSteps,
    ];
    /// REINFORCE's.
    pub const REINFORCE: [DeepField; 6] = [
        DeepField::HiddenLayers,
        DeepField::HiddenUnits,
        DeepField::LearningRate,
        DeepField::Discount,
        DeepField::EpisodesPerUpdate,
        DeepField::BaselineRate,
    ];

    /// The field's id (HTML ids: `deep-<id>`).
    pub fn id(self) -> &'static str {
        match self {
            DeepField::HiddenLayers => "hidden-layers",
            DeepField::HiddenUnits => "hidden-units",
            DeepField::LearningRate => "learning-rate",
            DeepField::Discount => "discount",
            DeepField::BatchSize => "batch-size",
            DeepField::ReplayCapacity => "replay-capacity",
            DeepField::LearningStarts => "learning-starts",
            DeepField::TargetSync => "target-sync",
            DeepField::EpsilonEnd => "epsilon-end",
            DeepField::EpsilonSteps => "epsilon-steps",
            DeepField::EpisodesPerUpdate => "episodes-per-update",
            DeepField::BaselineRate => "baseline-rate",
        }
    }

    /// The catalogue id of its label.
    pub fn label(self) -> &'static str {
        match self {
            DeepField::HiddenLayers => "deep-field-hidden-layers",
            DeepField::HiddenUnits => "deep-field-hidden-units",
            DeepField::LearningRate => "deep-field-learning-rate",
            DeepField::Discount => "deep-field-discount",
            DeepField::BatchSize => "deep-field-batch-size",
            DeepField::ReplayCapacity => "deep-field-replay-capacity",
            DeepField::LearningStarts => "deep-field-learning-starts",
            DeepField::TargetSync => "deep-field-target-sync",
            DeepField::EpsilonEnd => "deep-field-epsilon-end",
            DeepField::EpsilonSteps => "deep-field-epsilon-steps",
            DeepField::EpisodesPerUpdate => "deep-field-episodes-per-update",
            DeepField::BaselineRate => "deep-field-baseline-rate",
        }
    }

    /// What a typed value may be.
    pub fn spec(self) -> NumberSpec {
        match self {
            DeepField::HiddenLayers => NumberSpec::whole(0.0, 3.0),
            DeepField::HiddenUnits => NumberSpec::whole(1.0, 256.0),
            DeepField::LearningRate | DeepField::BaselineRate => NumberSpec::range(0.0, 1.0).min_exclusive(),
            DeepField::Discount | DeepField::EpsilonEnd => NumberSpec::range(0.0, 1.0),
            DeepField::BatchSize => NumberSpec::whole(1.0, 512.0),
            DeepField::ReplayCapacity => NumberSpec::whole(1.0, 200_000.0),
            DeepField::LearningStarts => NumberSpec::whole(0.0, 100_000.0),
            DeepField::TargetSync => NumberSpec::whole(1.0, 100_000.0),
            DeepField::EpsilonSteps => NumberSpec::whole(0.0, 1_000_000.0),
            DeepField::EpisodesPerUpdate => NumberSpec::whole(1.0, 100.0),
        }
    }

    /// A whole-number field.
    pub fn whole(self) -> bool {
        self.spec().whole
    }

    pub fn get(self, s: &DeepSettings) -> f64 {
        let net = s.network();
        match self {
            DeepField::HiddenLayers => net.hidden.len() as f64,
            DeepField::HiddenUnits => net.hidden.first().copied().unwrap_or(0) as f64,
            DeepField::LearningRate => match s.method {
                DeepMethod::Dqn => s.dqn.learning_rate,
                DeepMethod::Reinforce => s.reinforce.learning_rate,
            },
            DeepField::Discount => match s.method {
                DeepMethod::Dqn => s.dqn.discount,
                DeepMethod::Reinforce => s.reinforce.discount,
            },
            DeepField::BatchSize => s.dqn.batch_size as f64,
            DeepField::ReplayCapacity => s.dqn.replay_capacity as f64,
            DeepField::LearningStarts => s.dqn.learning_starts as f64,
            DeepField::TargetSync => s.dqn.target_sync as f64,
            DeepField::EpsilonEnd => s.dqn.epsilon.end,
            DeepField::EpsilonSteps => s.dqn.epsilon.steps as f64,
            DeepField::EpisodesPerUpdate => s.reinforce.episodes_per_update as f64,
            DeepField::BaselineRate => s.reinforce.baseline.as_ref().map_or(0.0, |b| b.learning_rate),
        }
    }

    /// `s` with the field set to `v` (admitted by [`DeepField::spec`]).
    pub(crate) fn set(self, s: &mut DeepSettings, v: f64) {
        let n = v.round().max(0.0) as usize;
        match self {
            DeepField::HiddenLayers => {
                let units = s.network().hidden.first().copied().unwrap_or(32);
                s.network_mut().hidden = vec![units; n];
            }
            DeepField::HiddenUnits => {
                let layers = s.network().hidden.len().max(1);
                s.network_mut().hidden = vec![n.max(1); layers];
            }
            DeepField::LearningRate => match s.method {
                DeepMethod::Dqn => s.dqn.learning_rate = v,
                DeepMethod::Reinforce => s.reinforce.learning_rate = v,
            },
            DeepField::Discount => match s.method {
                DeepMethod::Dqn => s.dqn.discount = v,
                DeepMethod::Reinforce => s.reinforce.discount = v,
            },
            DeepField::BatchSize => s.dqn.batch_size = n,
            DeepField::ReplayCapacity => s.dqn.replay_capacity = n,
            DeepField::LearningStarts => s.dqn.learning_starts = n,
            DeepField::TargetSync => s.dqn.target_sync = n,
            DeepField::EpsilonEnd => s.dqn.epsilon.end = v,
            DeepField::EpsilonSteps => s.dqn.epsilon.steps = n as u64,
            DeepField::EpisodesPerUpdate => s.reinforce.episodes_per_update = n,
            DeepField::BaselineRate => {
                if let Some(b) = s.reinforce.baseline.as_mut() {
                    b.learning_rate = v;
                }
            }
        }
    }
}

/// An on/off setting.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum DeepToggle {
    /// Double DQN's target.
    Double,
    /// Huber loss (off: squared error).
    Huber,
    /// REINFORCE's learned baseline V(s).
    Baseline,
    /// REINFORCE: standardise the advantages of an update.
    Standardise,
    /// Stop at the goal (balanced / solved).
    StopWhenSolved,
    /// Gridworld episodes start in random open cells.
    RandomStart,
}

impl DeepToggle {
    pub fn get(self, s: &DeepSettings) -> bool {
        match self {
            DeepToggle::Double => s.dqn.double,
            DeepToggle::Huber => matches!(s.dqn.loss, Loss::Huber { .. }),
            DeepToggle::Baseline => s.reinforce.baseline.is_some(),
            DeepToggle::Standardise => s.reinforce.standardise,
            DeepToggle::StopWhenSolved => s.stop_when_solved,
            DeepToggle::RandomStart => s.random_start,
        }
    }
    pub(crate) fn set(self, s: &mut DeepSettings, on: bool) {
        match self {
            DeepToggle::Double => s.dqn.double = on,
            DeepToggle::Huber => {
                s.dqn.loss = if on {
                    Loss::Huber { delta: 1.0 }
                } else {
                    Loss::SquaredError
                }
            }
            DeepToggle::Baseline => {
                s.reinforce.baseline = on.then(|| BaselineConfig {
                    network: s.reinforce.network.clone(),
                    learning_rate: s.reinforce.learning_rate,
                })
            }
            DeepToggle::Standardise => s.reinforce.standardise = on,
            DeepToggle::StopWhenSolved => s.stop_when_solved = on,
            DeepToggle::RandomStart => s.random_start = on,
        }
    }
}
