//! Golden tables: runs recorded natively once, which a test replays — here
//! in `cargo test` and in the browser (tests/web_cartpole.rs) — so a seed is
//! one run on every platform. They are printouts, not published numbers:
//! each says which command recorded it.

use rl_lab::cartpole::LearnerKind;

/// The first 12 training episodes of each cart-pole learner from
/// `LabRng::new(GOLDEN_SEED)` (`AnyLearner::train_episodes(12, …)`).
pub const GOLDEN_SEED: u64 = 2024;
pub const GOLDEN_LENGTHS: [(LearnerKind, [usize; 12]); 4] = [
    (LearnerKind::Boxes, [19, 19, 44, 26, 13, 13, 18, 31, 20, 15, 25, 28]),
    (LearnerKind::Reinforce, [14, 42, 18, 12, 24, 42, 24, 21, 46, 15, 11, 20]),
    (
        LearnerKind::FiniteDifference,
        [10, 10, 23, 9, 10, 10, 9, 136, 26, 9, 57, 71],
    ),
    (
        LearnerKind::Imitation,
        [500, 203, 500, 500, 500, 500, 500, 500, 500, 500, 500, 500],
    ),
];

/// BOXES from seed 0: the sums of each block of 500 training-episode lengths
/// over 6000 episodes (`rl-lab cartpole train --learner boxes --episodes
/// 6000 --seed 0`). Some 500 000 physics steps and their box boundaries:
/// with the system's sin/cos instead of `cartpole::trig` the last four
/// blocks differed in the browser.
pub const BOXES_BLOCKS_SEED_0: [usize; 12] = [
    34243, 59601, 60019, 57190, 69226, 75441, 79380, 89520, 91819, 85006, 96098, 89340,
];

/// Training episodes until 100 of 100 evaluation episodes reach 500 steps,
/// evaluated every 10 episodes (`cargo run --release --example
/// cartpole_learning -- <learner> seeds=S..S+1 chunk=10`): (learner, seed, episodes).
pub const EPISODES_TO_SOLVE: [(LearnerKind, u64, usize); 4] = [
    (LearnerKind::Reinforce, 0, 180),
    (LearnerKind::Reinforce, 3, 440),
    (LearnerKind::FiniteDifference, 3, 200),
    (LearnerKind::Boxes, 0, 5610),
];
