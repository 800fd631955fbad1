//! Pairs of `f64` in one wasm `v128`: the 16-byte loads and stores the
//! simd128 kernels (the sweep's cell pairs in [`crate::gridworld::GridModel`],
//! the network's [`crate::nn::dot`], [`crate::nn::axpy`] and
//! [`crate::nn::affine_into`], and Adam's step) share.
//!
//! Why not `f64x2(s[c], s[c + 1])`: V8 compiles that to two 8-byte loads and
//! a lane insert, which was the hottest part of the sweep's loop in its
//! profile (`node --perf-prof`); one `v128.load` is one instruction. The
//! loads are `unsafe` only because they take a raw pointer: each is given a
//! live slice of exactly two `f64`, checked by the slicing.

use core::arch::wasm32::{v128, v128_load, v128_store};

/// Elements c and c + 1 of `s`, in one 16-byte load.
#[inline(always)]
pub fn load(s: &[f64], c: usize) -> v128 {
    let two = &s[c..c + 2];
    // SAFETY: `two` is a live slice of exactly two f64, so its pointer is
    // valid for reading 16 bytes, and `v128_load` has no alignment
    // requirement (it is a 1-aligned load).
    unsafe { v128_load(two.as_ptr().cast()) }
}

/// Stores `value` into elements c and c + 1 of `s`, in one 16-byte store.
#[inline(always)]
pub fn store(s: &mut [f64], c: usize, value: v128) {
    let two = &mut s[c..c + 2];
    // SAFETY: `two` is a live, exclusive slice of exactly two f64, so its
    // pointer is valid for writing 16 bytes, and `v128_store` has no
    // alignment requirement.
    unsafe { v128_store(two.as_mut_ptr().cast(), value) }
}
