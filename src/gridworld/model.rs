//! [`GridModel`]: a gridworld compiled for fast solving.
//!
//! State = cell index (row-major). Rewards are split into the part paid in s
//! (R(s), the state convention) and the part paid on entering s' (r(s'), the
//! transition convention), so that for an open cell
//!
//! ```text
//! Q(s, a) = R(s) + Σ_{s'} P(s'|s, a) w(s'),    w(s') = r(s') + γ U(s'),
//! ```
//!
//! and the noise models of [`super`] become, with v_a = w(destination of a)
//! (w(s) when the move is blocked) and n the noise:
//!
//! ```text
//! perpendicular  Q(s, a) − R(s) = (1 − n) v_a + n/2 (v_{a−1} + v_{a+1})
//! stay           Q(s, a) − R(s) = (1 − n) v_a + n w(s)
//! adjacent       Q(s, a) − R(s) = n (Σ − v_a) + (1 − n k) v_a = n Σ + (1 − n k − n) v_a,
//!                Σ = w(s) + Σ_{open neighbours s'} w(s'),  k = number of open neighbours
//! ```
//!
//! **The sweep** ([`Model::sweep_into`]) computes U_{k+1}(s) = R(s) + max_a (…)
//! row by row. Each row's w is computed once into a padded buffer (one cell of
//! padding on each side; a whole padding row above the first row and below
//! the last), where cells that cannot be entered — walls and the padding —
//! hold NaN: a move whose w is NaN is blocked and leaves the agent in s, so
//! v_a = w(s). Every cell of a row then reads its four neighbours at fixed
//! offsets in three buffers that stay in the L1 cache, with no index table,
//! no bounds check and no branch. Natively the compiler vectorises that loop
//! (SSE2, two cells at a time); on wasm32 with `simd128` (enabled for every
//! wasm32 build in `.cargo/config.toml`) the pairs are written out with
//! `core::arch::wasm32`'s `f64x2`, because the page's profile (opt-level
//! "s") turns the compiler's vectorisers off. Both run the same kernel code
//! (generic over `Lanes`: `f64` or `f64x2`), lane by lane the same IEEE
//! operations, so the browser computes the command line's bits. The NaNs
//! never reach U: walls and terminals take their fixed value, and an open
//! cell always has its own finite w.
//!
//! Why this shape (measured with `make bench-wasm`, `perf` natively and
//! `node --perf-prof` for V8's code): the former loop called `backup` for
//! every cell (not inlined) through the destination table, with `f64::max`
//! in the max over actions and in the residual. Natively `f64::max`'s NaN
//! rule is four instructions, and the residual's chain of them through a
//! stack slot took most of the samples; in wasm `f64::max` is a call to
//! `fmax` (wasm's `f64.max` propagates NaN, Rust's ignores it). At opt-level
//! "s" `array::map` and closures were not inlined either (a call per cell)
//! and nothing was vectorised: the page's sweep was 8–15× slower than native.
//! Maxima here are plain comparisons ([`crate::mdp::larger`], `f64x2.pmax`),
//! the residual is reduced in independent lanes, the kernels are written
//! without `map`, and the wasm pairs use one 16-byte load per operand and a
//! bytewise mask for the cell kinds (V8's code for two 8-byte loads and for
//! a mask built from scalars was the hottest part of the loop).
//!
//! [`GridModel::q_all`] and [`Model::backup`] use the same kernels on values
//! gathered through the destination table, so a sweep's U(s) equals
//! `backup(s, U)` and max_a `q_all(s, U)[a]` bit for bit, and the generic
//! [`crate::mdp::Mdp`] compiled from the same grid (`Gridworld::to_mdp`)
//! stays the reference the tests compare against.

use super::{Action, Cell, Gridworld, NoiseModel, RewardConvention};
use crate::mdp::{larger, Model, Outcome};
use std::hint::select_unpredictable;
use std::ops::{Add, Mul, Sub};
use std::sync::atomic::{AtomicBool, Ordering};

const KIND_OPEN: u8 = 0;
const KIND_TERMINAL: u8 = 1;
const KIND_WALL: u8 = 2;

/// Whether a native sweep may use wider vectors than the build's baseline
/// CPU when the CPU has them (AVX2 on x86-64, detected at run time).
static WIDE_NATIVE: AtomicBool = AtomicBool::new(true);

/// Lets native sweeps use AVX2 when the CPU has it (the default), or keeps
/// them to the build's baseline (SSE2 on x86-64: two `f64` lanes, as wasm's
/// simd128). Both compute the same bits (`tests/wide_sweep.rs`); `make
/// bench-wasm` times both, to compare the browser with native code of the
/// same vector width. No effect on wasm32.
pub fn set_wide_native(on: bool) {
    WIDE_NATIVE.store(on, Ordering::Relaxed);
}

/// Independent maxima the residual of a row is reduced in (so the reduction
/// is not one serial chain and vectorises).
const RESIDUAL_LANES: usize = 4;

/// A gridworld compiled for fast solving: state = cell index, the four
/// destinations of every cell precomputed, rewards split into the part paid
/// in s (state convention) and the part paid on landing in s' (transition
/// convention):
///
/// Q(s, a) = base(s) + Σ_{s'} P(s'|s, a) [landing(s') + γ U(s')].
#[derive(Debug, Clone, PartialEq)]
pub struct GridModel {
    rows: usize,
    cols: usize,
    discount: f64,
    noise: f64,
    noise_model: NoiseModel,
    /// Transition convention: rewards are paid on entering a cell.
    transition: bool,
    kind: Vec<u8>,
    /// Destination cell of each action (the cell itself when blocked).
    destination: Vec<[u32; 4]>,
    /// Number of open neighbours (for the adjacent model).
    open_count: Vec<u8>,
    base: Vec<f64>,
    landing: Vec<f64>,
    terminal: Vec<f64>,
    /// What a backup adds to max_a: base(s) for an open cell; for the others
    /// their fixed utility, terminal(s) (0 for walls).
    fixed: Vec<f64>,
}

impl GridModel {
    pub fn new(grid: &Gridworld) -> Self {
        let n = grid.cells.len();
        let state = grid.params.convention == RewardConvention::State;
        let mut model = GridModel {
            rows: grid.rows,
            cols: grid.cols,
            discount: grid.params.discount,
            noise: grid.params.noise,
            noise_model: grid.params.noise_model,
            transition: !state,
            kind: Vec::with_capacity(n),
            destination: Vec::with_capacity(n),
            open_count: Vec::with_capacity(n),
            base: Vec::with_capacity(n),
            landing: Vec::with_capacity(n),
            terminal: Vec::with_capacity(n),
            fixed: Vec::with_capacity(n),
        };
        for i in 0..n {
            let (row, col) = grid.position(i);
            let cell = grid.cells[i];
            let kind = match cell {
                Cell::Wall => KIND_WALL,
                Cell::Terminal(_) => KIND_TERMINAL,
                _ => KIND_OPEN,
            };
            model.kind.push(kind);
            let mut dest = [i as u32; 4];
            for a in Action::ALL {
                let (r, c) = grid.destination(row, col, a);
                dest[a.index()] = grid.index(r, c) as u32;
            }
            model
                .open_count
                .push(dest.iter().filter(|&&d| d as usize != i).count() as u8);
            model.destination.push(dest);
            let reward = if cell.is_wall() {
                0.0
            } else {
                grid.cell_reward(row, col)
            };
            let is_terminal = cell.is_terminal();
            let base = if state && !is_terminal && !cell.is_wall() {
                reward
            } else {
                0.0
            };
            let terminal = if is_terminal && state { reward } else { 0.0 };
            model.base.push(base);
            model.landing.push(if state || cell.is_wall() { 0.0 } else { reward });
            model.terminal.push(terminal);
            model.fixed.push(if kind == KIND_OPEN { base } else { terminal });
        }
        model
    }

    pub fn rows(&self) -> usize {
        self.rows
    }
    pub fn cols(&self) -> usize {
        self.cols
    }
    pub fn is_wall(&self, s: usize) -> bool {
        self.kind[s] == KIND_WALL
    }
    /// Open cell: a state where the agent chooses actions.
    pub fn is_open(&self, s: usize) -> bool {
        self.kind[s] == KIND_OPEN
    }
    pub fn destination(&self, s: usize, action: Action) -> usize {
        self.destination[s][action.index()] as usize
    }
    /// R(s) paid on leaving s in the state convention (0 in the transition one).
    pub fn state_reward(&self, s: usize) -> f64 {
        self.base[s]
    }
    /// r(s') paid on entering s' in the transition convention (0 in the state one).
    pub fn landing_reward(&self, s: usize) -> f64 {
        self.landing[s]
    }

    fn noise_parameters(&self) -> NoiseParameters<f64> {
        NoiseParameters {
            intended: 1.0 - self.noise,
            side: self.noise * 0.5,
            noise: self.noise,
        }
    }

    /// w(c) = landing(c) + γ U(c), the value of entering c. (In the state
    /// convention landing is 0 and is not read, here and in the sweep alike.)
    #[inline(always)]
    fn entry_value(&self, c: usize, u: &[f64]) -> f64 {
        if self.transition {
            self.landing[c] + self.discount * u[c]
        } else {
            self.discount * u[c]
        }
    }

    /// The kernels' inputs for cell s, gathered through the destination table.
    #[inline(always)]
    fn neighbourhood(&self, s: usize, u: &[f64]) -> Neighbourhood<f64> {
        let d = &self.destination[s];
        let (s0, s1, s2, s3) = (d[0] as usize, d[1] as usize, d[2] as usize, d[3] as usize);
        Neighbourhood {
            here: self.entry_value(s, u),
            v: [
                self.entry_value(s0, u),
                self.entry_value(s1, u),
                self.entry_value(s2, u),
                self.entry_value(s3, u),
            ],
            open: [s0 != s, s1 != s, s2 != s, s3 != s],
        }
    }

    /// All four Q(s, a) of an open cell in one pass.
    #[inline(always)]
    pub fn q_all(&self, s: usize, u: &[f64]) -> [f64; 4] {
        let nb = self.neighbourhood(s, u);
        let p = self.noise_parameters();
        let b = self.base[s];
        let q = match self.noise_model {
            NoiseModel::Perpendicular => Perpendicular::q(&p, &nb),
            NoiseModel::Stay => Stay::q(&p, &nb),
            NoiseModel::Adjacent => Adjacent::q(&p, &nb),
        };
        [b + q[0], b + q[1], b + q[2], b + q[3]]
    }

    /// One synchronous sweep with the kernel and convention fixed (see the
    /// module docs): `next[s] = backup(s, u)`, returns max_s |next[s] − u[s]|.
    #[inline(always)]
    fn sweep<K: Kernel, const TRANSITION: bool>(&self, u: &[f64], next: &mut [f64]) -> f64 {
        let (rows, cols) = (self.rows, self.cols);
        let u = &u[..rows * cols];
        let next = &mut next[..rows * cols];
        let p = self.noise_parameters();
        // w of the row above, this row and the row below, padded with NaN.
        let mut buffers = [
            vec![f64::NAN; cols + 2],
            vec![f64::NAN; cols + 2],
            vec![f64::NAN; cols + 2],
        ];
        self.entry_row::<TRANSITION>(0, u, &mut buffers[1]);
        let mut lanes = [0.0; RESIDUAL_LANES];
        for r in 0..rows {
            if r + 1 < rows {
                self.entry_row::<TRANSITION>(r + 1, u, &mut buffers[2]);
            } else {
                buffers[2].fill(f64::NAN);
            }
            let span = r * cols..(r + 1) * cols;
            let [above, here, below] = &buffers;
            let row = Row::new(above, here, below, &self.kind[span.clone()], &self.fixed[span.clone()]);
            sweep_row::<K>(&p, &row, &u[span.clone()], &mut next[span], &mut lanes);
            // This row becomes the one above, the one below this one.
            buffers.rotate_left(1);
        }
        lanes.into_iter().fold(0.0, larger)
    }

    #[inline(always)]
    /// Row r's w(c) = [landing(c) +] γ U(c) into `out[1..=cols]`; NaN for walls.
    fn entry_row<const TRANSITION: bool>(&self, r: usize, u: &[f64], out: &mut [f64]) {
        let span = r * self.cols..(r + 1) * self.cols;
        let g = self.discount;
        let out = &mut out[1..=self.cols];
        let (kind, u, landing) = (&self.kind[span.clone()], &u[span.clone()], &self.landing[span]);
        let done = wide::entry_pairs::<TRANSITION>(g, kind, u, landing, out);
        for c in done..out.len() {
            let w = if TRANSITION { landing[c] + g * u[c] } else { g * u[c] };
            out[c] = if kind[c] == KIND_WALL { f64::NAN } else { w };
        }
    }
}

/// One row of the sweep: `out[c] = backup(c)` from `row`, with max
/// |out − old| folded into `lanes`.
#[inline(always)]
fn sweep_row<K: Kernel>(
    p: &NoiseParameters<f64>,
    row: &Row,
    old: &[f64],
    out: &mut [f64],
    lanes: &mut [f64; RESIDUAL_LANES],
) {
    let cols = row.kind.len();
    let out = &mut out[..cols];
    // Two cells at a time with wasm's simd128 (0 cells elsewhere), the rest
    // one at a time (which the compiler vectorises natively).
    let (done, residual) = wide::sweep_pairs::<K>(p, row, old, out);
    lanes[0] = larger(lanes[0], residual);
    // Indexing seven equal-length views reads better than a seven-way zip.
    #[allow(clippy::needless_range_loop)]
    for c in done..cols {
        let best = best_lanes::<K, f64>(p, row.up[c], row.right[c], row.down[c], row.left[c], row.centre[c]);
        // A select, not a branch: walls and terminals keep their fixed value.
        // (As a branch the compiler moves the whole backup into it and can
        // no longer vectorise the loop.)
        out[c] = select_unpredictable(row.kind[c] == KIND_OPEN, row.fixed[c] + best, row.fixed[c]);
    }
    residual_lanes(&out[done..], &old[done..cols], lanes);
}

/// The views of one row a sweep reads, all `cols` long: the w above, below,
/// left of, at and right of each cell, and the cells' kinds and fixed values.
struct Row<'a> {
    up: &'a [f64],
    down: &'a [f64],
    left: &'a [f64],
    centre: &'a [f64],
    right: &'a [f64],
    kind: &'a [u8],
    fixed: &'a [f64],
}

impl<'a> Row<'a> {
    /// `above`, `here` and `below` are the padded w of the row and of the
    /// rows around it (`cols + 2` long), `kind` and `fixed` the row's cells.
    /// Equal-length views, so the loops over them need no bounds checks.
    #[inline(always)]
    fn new(above: &'a [f64], here: &'a [f64], below: &'a [f64], kind: &'a [u8], fixed: &'a [f64]) -> Self {
        let cols = kind.len();
        Row {
            up: &above[1..=cols],
            down: &below[1..=cols],
            left: &here[..cols],
            centre: &here[1..=cols],
            right: &here[2..cols + 2],
            kind,
            fixed: &fixed[..cols],
        }
    }
}

/// max_a (Q(s, a) − R(s)) from the w of the four neighbours (NaN where the
/// move is blocked) and of the cell itself, for one cell or a pair of them.
#[inline(always)]
fn best_lanes<K: Kernel, L: Lanes>(p: &NoiseParameters<L>, up: L, right: L, down: L, left: L, here: L) -> L {
    // A NaN w marks a wall or the edge: the move is blocked.
    let open = [up.entered(), right.entered(), down.entered(), left.entered()];
    let nb = Neighbourhood {
        here,
        v: [
            L::select(open[0], up, here),
            L::select(open[1], right, here),
            L::select(open[2], down, here),
            L::select(open[3], left, here),
        ],
        open,
    };
    K::best(p, &nb)
}

/// Folds max |new − old| of one row into `lanes`.
#[inline(always)]
fn residual_lanes(new: &[f64], old: &[f64], lanes: &mut [f64; RESIDUAL_LANES]) {
    let mut new_chunks = new.chunks_exact(RESIDUAL_LANES);
    let mut old_chunks = old.chunks_exact(RESIDUAL_LANES);
    for (n, o) in (&mut new_chunks).zip(&mut old_chunks) {
        for k in 0..RESIDUAL_LANES {
            lanes[k] = larger(lanes[k], (n[k] - o[k]).abs());
        }
    }
    for (n, o) in new_chunks.remainder().iter().zip(old_chunks.remainder()) {
        lanes[0] = larger(lanes[0], (n - o).abs());
    }
}

/// The arithmetic of the kernels, on one cell (`f64`) or on a pair of
/// neighbouring cells (wasm's simd128 `f64x2`). Every operation rounds each
/// lane exactly as the `f64` operation does, so both give the same bits.
trait Lanes: Copy + Add<Output = Self> + Sub<Output = Self> + Mul<Output = Self> {
    /// Which lanes hold a number (a move that is not blocked).
    type Mask: Copy;
    fn splat(x: f64) -> Self;
    /// a > b ? a : b in every lane (see [`crate::mdp::larger`]).
    fn larger(self, b: Self) -> Self;
    /// a < b ? a : b in every lane.
    fn smaller(self, b: Self) -> Self;
    /// The lanes that are ≥ 0.
    fn non_negative(self) -> Self::Mask;
    /// The lanes that are not NaN.
    fn entered(self) -> Self::Mask;
    /// `a` where `mask` is set, else `b`.
    fn select(mask: Self::Mask, a: Self, b: Self) -> Self;
}

impl Lanes for f64 {
    type Mask = bool;
    #[inline(always)]
    fn splat(x: f64) -> Self {
        x
    }
    #[inline(always)]
    fn larger(self, b: Self) -> Self {
        larger(self, b)
    }
    #[inline(always)]
    fn smaller(self, b: Self) -> Self {
        if self < b {
            self
        } else {
            b
        }
    }
    #[inline(always)]
    fn non_negative(self) -> bool {
        self >= 0.0
    }
    #[inline(always)]
    fn entered(self) -> bool {
        !self.is_nan()
    }
    #[inline(always)]
    fn select(mask: bool, a: Self, b: Self) -> Self {
        select_unpredictable(mask, a, b)
    }
}

/// The pair-of-cells sweep for wasm32 with simd128: at opt-level "s" (the
/// page's profile) the compiler does not vectorise loops, so the pairs are
/// written out with `core::arch::wasm32`'s safe `f64x2` operations.
#[cfg(all(target_arch = "wasm32", target_feature = "simd128"))]
mod wide {
    use super::{best_lanes, Kernel, Lanes, NoiseParameters, Row, KIND_OPEN, KIND_WALL};
    use core::arch::wasm32::*;
    use std::ops::{Add, Mul, Sub};

    /// Two f64 lanes.
    #[derive(Clone, Copy)]
    pub(super) struct F64x2(v128);

    impl Add for F64x2 {
        type Output = Self;
        #[inline(always)]
        fn add(self, b: Self) -> Self {
            F64x2(f64x2_add(self.0, b.0))
        }
    }
    impl Sub for F64x2 {
        type Output = Self;
        #[inline(always)]
        fn sub(self, b: Self) -> Self {
            F64x2(f64x2_sub(self.0, b.0))
        }
    }
    impl Mul for F64x2 {
        type Output = Self;
        #[inline(always)]
        fn mul(self, b: Self) -> Self {
            F64x2(f64x2_mul(self.0, b.0))
        }
    }
    impl Lanes for F64x2 {
        type Mask = v128;
        #[inline(always)]
        fn splat(x: f64) -> Self {
            F64x2(f64x2_splat(x))
        }
        /// `pmax(b, a)` is `b < a ? a : b`, which is `a > b ? a : b`.
        #[inline(always)]
        fn larger(self, b: Self) -> Self {
            F64x2(f64x2_pmax(b.0, self.0))
        }
        /// `pmin(b, a)` is `a < b ? a : b`.
        #[inline(always)]
        fn smaller(self, b: Self) -> Self {
            F64x2(f64x2_pmin(b.0, self.0))
        }
        #[inline(always)]
        fn non_negative(self) -> v128 {
            f64x2_ge(self.0, f64x2_splat(0.0))
        }
        /// x == x exactly when x is not NaN.
        #[inline(always)]
        fn entered(self) -> v128 {
            f64x2_eq(self.0, self.0)
        }
        #[inline(always)]
        fn select(mask: v128, a: Self, b: Self) -> Self {
            F64x2(v128_bitselect(a.0, b.0, mask))
        }
    }

    /// Cells c and c + 1 of `s`.
    #[inline(always)]
    fn pair(s: &[f64], c: usize) -> F64x2 {
        F64x2(crate::pairs::load(s, c))
    }

    /// Stores `value` into cells c and c + 1 of `s`.
    #[inline(always)]
    fn store_pair(s: &mut [f64], c: usize, value: F64x2) {
        crate::pairs::store(s, c, value.0)
    }

    /// All ones in the lane of each of cells c and c + 1 whose kind is `kind`.
    #[inline(always)]
    fn kind_mask(kinds: &[u8], c: usize, kind: u8) -> v128 {
        // Both bytes in every 16-bit lane, compared bytewise, then byte 0's
        // answer spread over lane 0 and byte 1's over lane 1.
        let bytes = u16x8_splat(u16::from_le_bytes([kinds[c], kinds[c + 1]]));
        let equal = i8x16_eq(bytes, u8x16_splat(kind));
        i8x16_shuffle::<0, 0, 0, 0, 0, 0, 0, 0, 1, 1, 1, 1, 1, 1, 1, 1>(equal, equal)
    }

    /// Sweeps cells (0, 1), (2, 3), … of the row into `out`; returns how many
    /// it did and max |out − old| over them.
    #[inline(always)]
    pub(super) fn sweep_pairs<K: Kernel>(
        p: &NoiseParameters<f64>,
        row: &Row,
        old: &[f64],
        out: &mut [f64],
    ) -> (usize, f64) {
        let p2 = NoiseParameters {
            intended: F64x2::splat(p.intended),
            side: F64x2::splat(p.side),
            noise: F64x2::splat(p.noise),
        };
        let mut residual = F64x2::splat(0.0);
        let pairs = out.len() / 2;
        for k in 0..pairs {
            let c = 2 * k;
            let best = best_lanes::<K, F64x2>(
                &p2,
                pair(row.up, c),
                pair(row.right, c),
                pair(row.down, c),
                pair(row.left, c),
                pair(row.centre, c),
            );
            let fixed = pair(row.fixed, c);
            let value = F64x2::select(kind_mask(row.kind, c, KIND_OPEN), fixed + best, fixed);
            store_pair(out, c, value);
            residual = residual.larger(F64x2(f64x2_abs((value - pair(old, c)).0)));
        }
        let residual = crate::mdp::larger(f64x2_extract_lane::<0>(residual.0), f64x2_extract_lane::<1>(residual.0));
        (2 * pairs, residual)
    }

    /// Row r's w into `out` for cells (0, 1), (2, 3), … (see
    /// `GridModel::entry_row`); returns how many it did.
    #[inline(always)]
    pub(super) fn entry_pairs<const TRANSITION: bool>(
        discount: f64,
        kind: &[u8],
        u: &[f64],
        landing: &[f64],
        out: &mut [f64],
    ) -> usize {
        let (g, nan) = (F64x2::splat(discount), F64x2::splat(f64::NAN));
        let pairs = out.len() / 2;
        for k in 0..pairs {
            let c = 2 * k;
            let w = if TRANSITION {
                pair(landing, c) + g * pair(u, c)
            } else {
                g * pair(u, c)
            };
            store_pair(out, c, F64x2::select(kind_mask(kind, c, KIND_WALL), nan, w));
        }
        2 * pairs
    }
}

/// Elsewhere the one-cell loop does every cell.
#[cfg(not(all(target_arch = "wasm32", target_feature = "simd128")))]
mod wide {
    use super::{Kernel, NoiseParameters, Row};

    #[inline(always)]
    pub(super) fn sweep_pairs<K: Kernel>(_: &NoiseParameters<f64>, _: &Row, _: &[f64], _: &mut [f64]) -> (usize, f64) {
        (0, 0.0)
    }

    #[inline(always)]
    pub(super) fn entry_pairs<const TRANSITION: bool>(_: f64, _: &[u8], _: &[f64], _: &[f64], _: &mut [f64]) -> usize {
        0
    }
}

/// 1 − n, n/2 and n.
struct NoiseParameters<L> {
    intended: L,
    side: L,
    noise: L,
}

/// What a backup of one open cell reads: w(s), the v_a of the four actions
/// (`Up, Right, Down, Left`; w(s) when blocked) and which moves are open.
struct Neighbourhood<L: Lanes> {
    here: L,
    v: [L; 4],
    open: [L::Mask; 4],
}

/// A noise model's Q(s, a) − R(s) (the module docs' equations).
trait Kernel {
    fn q<L: Lanes>(p: &NoiseParameters<L>, nb: &Neighbourhood<L>) -> [L; 4];
    /// max_a of [`Kernel::q`], bit for bit (a model may take a shortcut
    /// that gives the same bits).
    #[inline(always)]
    fn best<L: Lanes>(p: &NoiseParameters<L>, nb: &Neighbourhood<L>) -> L {
        let q = Self::q(p, nb);
        q[0].larger(q[1]).larger(q[2].larger(q[3]))
    }
}

struct Perpendicular;
struct Stay;
struct Adjacent;

impl Kernel for Perpendicular {
    #[inline(always)]
    fn q<L: Lanes>(p: &NoiseParameters<L>, nb: &Neighbourhood<L>) -> [L; 4] {
        let v = nb.v;
        // Up and Down slip to Left or Right, Right and Left to Up or Down.
        let (sideways, vertical) = (v[3] + v[1], v[0] + v[2]);
        [
            p.intended * v[0] + p.side * sideways,
            p.intended * v[1] + p.side * vertical,
            p.intended * v[2] + p.side * sideways,
            p.intended * v[3] + p.side * vertical,
        ]
    }
    /// x ↦ (1 − n) x + c is non-decreasing in floating point too, so
    /// max(q_Up, q_Down) = (1 − n) max(v_Up, v_Down) + n/2 (v_Left + v_Right).
    #[inline(always)]
    fn best<L: Lanes>(p: &NoiseParameters<L>, nb: &Neighbourhood<L>) -> L {
        let v = nb.v;
        let (sideways, vertical) = (v[3] + v[1], v[0] + v[2]);
        let up_down = p.intended * v[0].larger(v[2]) + p.side * sideways;
        let left_right = p.intended * v[1].larger(v[3]) + p.side * vertical;
        up_down.larger(left_right)
    }
}

impl Kernel for Stay {
    #[inline(always)]
    fn q<L: Lanes>(p: &NoiseParameters<L>, nb: &Neighbourhood<L>) -> [L; 4] {
        let (v, stay) = (nb.v, p.noise * nb.here);
        [
            p.intended * v[0] + stay,
            p.intended * v[1] + stay,
            p.intended * v[2] + stay,
            p.intended * v[3] + stay,
        ]
    }
    /// Non-decreasing in v_a, so the best action is the largest v_a.
    #[inline(always)]
    fn best<L: Lanes>(p: &NoiseParameters<L>, nb: &Neighbourhood<L>) -> L {
        let v = nb.v;
        p.intended * v[0].larger(v[1]).larger(v[2].larger(v[3])) + p.noise * nb.here
    }
}

impl Kernel for Adjacent {
    /// Q(s, a) − R(s) = n Σ + (1 − n k − n) v_a: n(Σ − v_a) + (1 − n k) v_a
    /// with the v_a terms gathered.
    #[inline(always)]
    fn q<L: Lanes>(p: &NoiseParameters<L>, nb: &Neighbourhood<L>) -> [L; 4] {
        let (base, slope) = Self::parts(p, nb);
        let v = nb.v;
        [
            base + slope * v[0],
            base + slope * v[1],
            base + slope * v[2],
            base + slope * v[3],
        ]
    }
    /// Linear in v_a with one slope per cell, so the best action has the
    /// largest v_a where the slope is ≥ 0 and the smallest where it is
    /// negative (1 − n k < n): the same bits as the max of [`Kernel::q`].
    #[inline(always)]
    fn best<L: Lanes>(p: &NoiseParameters<L>, nb: &Neighbourhood<L>) -> L {
        let (base, slope) = Self::parts(p, nb);
        let v = nb.v;
        let largest = v[0].larger(v[1]).larger(v[2].larger(v[3]));
        let smallest = v[0].smaller(v[1]).smaller(v[2].smaller(v[3]));
        base + slope * L::select(slope.non_negative(), largest, smallest)
    }
}

impl Adjacent {
    /// n Σ and the slope 1 − n k − n, with Σ = w(s) + the open neighbours'
    /// w and k how many neighbours are open.
    #[inline(always)]
    fn parts<L: Lanes>(p: &NoiseParameters<L>, nb: &Neighbourhood<L>) -> (L, L) {
        let (v, o) = (nb.v, nb.open);
        let (zero, one) = (L::splat(0.0), L::splat(1.0));
        let sum = nb.here
            + L::select(o[0], v[0], zero)
            + L::select(o[1], v[1], zero)
            + L::select(o[2], v[2], zero)
            + L::select(o[3], v[3], zero);
        let k = L::select(o[0], one, zero)
            + L::select(o[1], one, zero)
            + L::select(o[2], one, zero)
            + L::select(o[3], one, zero);
        (p.noise * sum, one - p.noise * k - p.noise)
    }
}

impl Model for GridModel {
    fn num_states(&self) -> usize {
        self.kind.len()
    }
    fn num_actions(&self) -> usize {
        4
    }
    fn discount(&self) -> f64 {
        self.discount
    }
    /// Terminals, and walls (unreachable, utility 0), are absorbing.
    fn is_terminal(&self, s: usize) -> bool {
        self.kind[s] != KIND_OPEN
    }
    fn terminal_utility(&self, s: usize) -> f64 {
        self.terminal[s]
    }
    fn for_each_outcome(&self, s: usize, a: usize, f: &mut dyn FnMut(Outcome)) {
        let n = self.noise;
        let action = Action::from_index(a);
        let d = self.destination[s];
        let intended = d[a] as usize;
        let mut list: [(usize, f64); 5] = [(usize::MAX, 0.0); 5];
        let mut len = 0;
        let mut add = |cell: usize, p: f64| {
            if p <= 0.0 {
                return;
            }
            if let Some(entry) = list[..len].iter_mut().find(|(c, _)| *c == cell) {
                entry.1 += p;
            } else {
                list[len] = (cell, p);
                len += 1;
            }
        };
        match self.noise_model {
            NoiseModel::Perpendicular => {
                add(intended, 1.0 - n);
                add(d[action.turn_left().index()] as usize, n / 2.0);
                add(d[action.turn_right().index()] as usize, n / 2.0);
            }
            NoiseModel::Stay => {
                add(intended, 1.0 - n);
                add(s, n);
            }
            NoiseModel::Adjacent => {
                add(intended, 1.0 - n * self.open_count[s] as f64);
                if s != intended {
                    add(s, n);
                }
                for c in d {
                    let c = c as usize;
                    if c != s && c != intended {
                        add(c, n);
                    }
                }
            }
        }
        for &(next, probability) in &list[..len] {
            f(Outcome {
                next,
                probability,
                reward: self.base[s] + self.landing[next],
            });
        }
    }
    fn q_value(&self, s: usize, a: usize, u: &[f64]) -> f64 {
        self.q_all(s, u)[a]
    }
    fn backup(&self, s: usize, u: &[f64]) -> f64 {
        if self.kind[s] != KIND_OPEN {
            return self.terminal[s];
        }
        let nb = self.neighbourhood(s, u);
        let p = self.noise_parameters();
        let best = match self.noise_model {
            NoiseModel::Perpendicular => Perpendicular::best(&p, &nb),
            NoiseModel::Stay => Stay::best(&p, &nb),
            NoiseModel::Adjacent => Adjacent::best(&p, &nb),
        };
        self.base[s] + best
    }
    fn sweep_into(&self, current: &[f64], next: &mut [f64]) -> f64 {
        #[cfg(target_arch = "x86_64")]
        if WIDE_NATIVE.load(Ordering::Relaxed) && std::is_x86_feature_detected!("avx2") {
            // SAFETY: `sweep_avx2` only needs the CPU to have AVX2, which
            // was detected at run time on this very line.
            return unsafe { self.sweep_avx2(current, next) };
        }
        self.sweep_any(current, next)
    }
}

impl GridModel {
    /// [`Model::sweep_into`] compiled for whatever CPU the build targets.
    #[inline(always)]
    fn sweep_any(&self, current: &[f64], next: &mut [f64]) -> f64 {
        match (self.noise_model, self.transition) {
            (NoiseModel::Perpendicular, false) => self.sweep::<Perpendicular, false>(current, next),
            (NoiseModel::Perpendicular, true) => self.sweep::<Perpendicular, true>(current, next),
            (NoiseModel::Stay, false) => self.sweep::<Stay, false>(current, next),
            (NoiseModel::Stay, true) => self.sweep::<Stay, true>(current, next),
            (NoiseModel::Adjacent, false) => self.sweep::<Adjacent, false>(current, next),
            (NoiseModel::Adjacent, true) => self.sweep::<Adjacent, true>(current, next),
        }
    }

    /// The same sweep compiled with AVX2 (x86-64's baseline is SSE2), so the
    /// one-cell loop is vectorised four cells at a time: the same IEEE
    /// operations lane by lane (Rust never fuses a multiply and an add by
    /// itself), so the same bits. `make bench-wasm`, 1000 × 1000
    /// perpendicular on this project's machine: 1.56 ms, 2.91 ms with SSE2.
    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2")]
    fn sweep_avx2(&self, current: &[f64], next: &mut [f64]) -> f64 {
        self.sweep_any(current, next)
    }
}
