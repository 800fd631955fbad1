//! Ball-in-a-cup: policy search for robots (the robot-learning notes).

pub mod demonstration;
pub mod maths;
pub mod physics;
pub mod primitive;
pub mod reward;
pub mod task;

pub use maths::Vec2;
pub use physics::{CupParams, CupParamsError, CupState};
pub use primitive::{Demonstration, MotorPrimitive, PrimitiveBasis, PrimitiveError, PrimitiveShape};
pub use reward::{CatchReward, Crossing};
pub use task::{BallInCup, TaskError, Trial, TrialTrace};
pub mod finite_difference;
pub mod power;
pub mod reinforce;
pub mod search;

pub use finite_difference::{FiniteDifferenceSearch, FiniteDifferenceSearchConfig};
pub use power::{PowerSearch, PowerSearchConfig};
pub use reinforce::{ReinforceSearch, ReinforceSearchConfig};
pub use search::{PolicySearch, RolloutRecord, SearchConfig, SearchError, SearchMethod, SearchState};
pub mod setup;
pub use setup::{SetupError, TaskSetup};
