//! Ball-in-a-cup: policy search for robots, as the robot-learning notes end
//! (Kober & Peters 2009). A hand moves a cup in the vertical plane; a ball
//! hangs from the cup's bottom on a string; the task is to swing the ball up
//! and catch it in the cup.
//!
//! - [`physics`]: the toy — a 40 cm string (taut: an exact pendulum
//!   constraint, with the inelastic jerk when it snaps taut; slack: free
//!   flight), a U-shaped cup whose rim and walls the ball bounces off, the
//!   hand's acceleration limit; RATTLE integration at τ_s = 1 ms.
//! - [`primitive`]: dynamic movement primitives (Ijspeert/Schaal), one per
//!   hand axis, with K Gaussian basis functions over a phase; the policy
//!   parameters θ are their weights (optionally the goal); [`primitive::teach_in`]
//!   fits θ to a demonstration by least squares (kinesthetic teach-in).
//! - [`demonstration`]: the built-in demonstration, a swing that brings the
//!   ball over the rim but misses the cup — the default starting policy.
//! - [`reward`]: r(t_c) = exp(−α(x_c − x_b)² − α(y_c − y_b)²) at the first
//!   downward crossing of the rim line, 0 otherwise.
//! - [`task`]: θ → one deterministic rollout → J(θ) ([`BallInCup`]).
//! - [`finite_difference`], [`power`], [`reinforce`]: the learners —
//!   θ_{i+1} = θ_i + α ∇_θ J with ∇_θ J ≈ (ΔΘᵀΔΘ)⁻¹ΔΘᵀΔĴ; PoWER's
//!   reward-weighted recombination of the best rollouts so far; episodic
//!   REINFORCE with parameter exploration.
//! - [`search`]: a run of any of them ([`PolicySearch`]), advanced one
//!   rollout or one update at a time, with the history a UI plots.
//! - [`setup`]: the JSON parameter file of the command line; [`run_file`]:
//!   the view's runs written as one (downloaded and loaded by the page,
//!   replayed by `rl-lab ball-in-cup train --params`).
//! - [`lab`]: the Policy-search view's state ([`lab::PolicySearchLab`]):
//!   the learners side by side in frames, the animation, the teach-in by
//!   dragging the cup; [`fields`]: its editable settings.
//!
//! **For a UI.** Build the task with [`BallInCup::standard`] (or
//! [`TaskSetup::build`], or [`BallInCup::new`] with edited [`CupParams`], a
//! [`CatchReward`] and a [`MotorPrimitive`] from [`primitive::teach_in`] of the
//! student's mouse drag, a [`Demonstration`] of times and positions). Draw:
//! [`BallInCup::simulate`] (hand, ball, taut flags, snaps, t_c), the cup's
//! U from [`CupParams::cup_outline`] around each hand position,
//! [`BallInCup::basis_curves`] and [`BallInCup::hand_trajectory`] for the
//! primitive, [`Crossing::formula`] for the reward with its numbers. Learn:
//! [`PolicySearch::new`] per method with the same seed, then
//! [`PolicySearch::step_rollout`] / [`PolicySearch::step_update`] between
//! frames; read [`PolicySearch::returns`], [`PolicySearch::first_catch`],
//! [`PolicySearch::best`] and [`PolicySearch::last_update_rollouts`]
//! (re-simulate their θ to draw them faintly). A rollout takes about 0.1 ms
//! natively (`cargo bench --bench ball_in_cup`), so a 200-rollout run fits
//! in a few frames.
//!
//! Nothing here reads a clock or does I/O; every random draw comes from the
//! seeded [`crate::rng::LabRng`], and every `exp`, `ln` and `cos` is the
//! portable one ([`maths`]), so a seed replays bit for bit natively and in
//! the browser.

pub mod demonstration;
pub mod fields;
pub mod finite_difference;
pub mod lab;
pub mod maths;
pub mod physics;
pub mod power;
pub mod primitive;
pub mod reinforce;
pub mod reward;
pub mod run_file;
pub mod search;
pub mod setup;
pub mod task;

pub use finite_difference::{FiniteDifferenceSearch, FiniteDifferenceSearchConfig};
pub use maths::Vec2;
pub use physics::{CupParams, CupParamsError, CupState};
pub use power::{PowerSearch, PowerSearchConfig};
pub use primitive::{Demonstration, MotorPrimitive, PrimitiveBasis, PrimitiveError, PrimitiveShape};
pub use reinforce::{ReinforceSearch, ReinforceSearchConfig};
pub use reward::{CatchReward, Crossing};
pub use search::{PolicySearch, RolloutRecord, SearchConfig, SearchError, SearchMethod, SearchState};
pub use setup::{SearchSetup, SetupError, TaskSetup};
pub use task::{BallInCup, TaskError, Trial, TrialTrace};
