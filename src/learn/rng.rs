//! The learners' random numbers live in [`crate::rng`] (the cart-pole learners
//! share them); this module keeps the `learn::rng` paths working.

pub use crate::rng::{below, below_u64, chance, uniform, unit, LabRng};
