//! The learners' random numbers: xoshiro256++ (Blackman & Vigna) seeded
//! through SplitMix64, and the draws built on it.
//!
//! `rand`'s `SmallRng` is a different generator on 32-bit targets (wasm32)
//! than on 64-bit ones, and its range sampling depends on the width of
//! `usize`; the gridworld learners ([`crate::learn`]) and the cart-pole
//! learners ([`crate::cartpole`]) use this generator and these draws, which
//! read only `next_u64`, so one seed gives one run on every platform (a run
//! made on the page replays in `rl-lab learn` and `rl-lab cartpole train`).

use rand::{rand_core, RngCore, SeedableRng};

/// 2^-53: the spacing of the doubles [`unit`] returns.
const UNIT_SCALE: f64 = 1.0 / (1u64 << 53) as f64;

/// xoshiro256++: 256 bits of state, period 2^256 − 1.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct LabRng {
    s: [u64; 4],
}

fn splitmix64(state: &mut u64) -> u64 {
    *state = state.wrapping_add(0x9E37_79B9_7F4A_7C15);
    let mut z = *state;
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^ (z >> 31)
}

impl LabRng {
    /// The generator for `seed` (its state is four SplitMix64 outputs, never
    /// all zero).
    pub fn new(seed: u64) -> Self {
        let mut x = seed;
        let s = [
            splitmix64(&mut x),
            splitmix64(&mut x),
            splitmix64(&mut x),
            splitmix64(&mut x),
        ];
        if s == [0; 4] {
            return LabRng { s: [1, 2, 3, 4] };
        }
        LabRng { s }
    }
}

impl RngCore for LabRng {
    #[inline(always)]
    fn next_u64(&mut self) -> u64 {
        let s = &mut self.s;
        let result = s[0].wrapping_add(s[3]).rotate_left(23).wrapping_add(s[0]);
        let t = s[1] << 17;
        s[2] ^= s[0];
        s[3] ^= s[1];
        s[1] ^= s[2];
        s[0] ^= s[3];
        s[2] ^= t;
        s[3] = s[3].rotate_left(45);
        result
    }
    #[inline]
    fn next_u32(&mut self) -> u32 {
        (self.next_u64() >> 32) as u32
    }
    fn fill_bytes(&mut self, dst: &mut [u8]) {
        rand_core::impls::fill_bytes_via_next(self, dst)
    }
}

impl SeedableRng for LabRng {
    type Seed = [u8; 32];
    fn from_seed(seed: [u8; 32]) -> Self {
        let mut s = [0u64; 4];
        for (i, word) in s.iter_mut().enumerate() {
            let mut bytes = [0u8; 8];
            bytes.copy_from_slice(&seed[i * 8..i * 8 + 8]);
            *word = u64::from_le_bytes(bytes);
        }
        if s == [0; 4] {
            return LabRng::new(0);
        }
        LabRng { s }
    }
    fn seed_from_u64(seed: u64) -> Self {
        LabRng::new(seed)
    }
}

/// A uniform double in [0, 1) from the top 53 bits of one `next_u64`.
#[inline(always)]
pub fn unit<R: RngCore + ?Sized>(rng: &mut R) -> f64 {
    (rng.next_u64() >> 11) as f64 * UNIT_SCALE
}

/// A uniform integer in 0..n (n ≥ 1) from one `next_u64` by multiply-shift
/// (bias below n / 2^64, far under anything a run could show).
#[inline(always)]
pub fn below<R: RngCore + ?Sized>(rng: &mut R, n: usize) -> usize {
    below_u64(rng, n as u64) as usize
}

/// A uniform double in [low, high) (`low` when the range is empty), from one
/// `next_u64`.
#[inline(always)]
pub fn uniform<R: RngCore + ?Sized>(rng: &mut R, low: f64, high: f64) -> f64 {
    low + (high - low) * unit(rng)
}

/// True with probability `p` (clamped to [0, 1]), from one `next_u64`.
#[inline(always)]
pub fn chance<R: RngCore + ?Sized>(rng: &mut R, p: f64) -> bool {
    unit(rng) < p
}

/// [`below`] for a 64-bit n (counts), the same on 32-bit targets.
#[inline(always)]
pub fn below_u64<R: RngCore + ?Sized>(rng: &mut R, n: u64) -> u64 {
    ((rng.next_u64() as u128 * n as u128) >> 64) as u64
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reference_output_of_xoshiro256plusplus() {
        // State (1, 2, 3, 4): the reference implementation's first outputs.
        let mut r = LabRng { s: [1, 2, 3, 4] };
        let want = [41943041u64, 58720359, 3588806011781223, 3591011842654386];
        for w in want {
            assert_eq!(r.next_u64(), w);
        }
    }

    #[test]
    fn draws_stay_in_range_and_cover_it() {
        let mut r = LabRng::new(7);
        let mut seen = [0usize; 4];
        for _ in 0..10_000 {
            let u = unit(&mut r);
            assert!((0.0..1.0).contains(&u));
            seen[below(&mut r, 4)] += 1;
        }
        for c in seen {
            assert!((2300..2700).contains(&c), "{seen:?}");
        }
        assert_eq!(LabRng::new(3), LabRng::seed_from_u64(3));
        assert_ne!(LabRng::new(3).next_u64(), LabRng::new(4).next_u64());
    }
}
