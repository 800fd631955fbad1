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
//! adjacent       Q(s, a) − R(s) = n (Σ − v_a) + (1 − n k) v_a,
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
//! no bounds check and no branch, a loop the compiler vectorises (SSE2
//! natively, `simd128` in wasm). The NaNs never reach U: walls and terminals
//! take their fixed value, and an open cell always has its own finite w.
//!
//! Why this shape (measured with `make bench-wasm` and `perf`; see the README's
//! speed section): the former loop called `backup` for every cell through
//! the destination table, with `f64::max` (whose NaN rule costs four
//! instructions on x86 and a call-free but long sequence in wasm) in both the
//! max over actions and the residual; the residual's `f64::max` chain
//! through memory was the largest cost natively. Maxima here are plain
//! comparisons ([`larger`]); the residual is reduced over a finished row in
//! [`RESIDUAL_LANES`] independent lanes.
//!
//! [`GridModel::q_all`] and [`Model::backup`] use the same kernels on values
//! gathered through the destination table, so a sweep's U(s) equals
//! `backup(s, U)` and max_a `q_all(s, U)[a]` bit for bit, and the generic
//! [`crate::mdp::Mdp`] compiled from the same grid (`Gridworld::to_mdp`)
//! stays the reference the tests compare against.

use super::{Action, Cell, Gridworld, NoiseModel, RewardConvention};
use crate::mdp::{Model, Outcome};
use std::hint::select_unpredictable;

const KIND_OPEN: u8 = 0;
const KIND_TERMINAL: u8 = 1;
const KIND_WALL: u8 = 2;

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

    fn noise_parameters(&self) -> NoiseParameters {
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
    fn neighbourhood(&self, s: usize, u: &[f64]) -> Neighbourhood {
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
            let out = &mut next[span.clone()];
            sweep_row::<K>(&p, above, here, below, &self.kind[span.clone()], &self.fixed[span.clone()], out);
            residual_lanes(out, &u[span], &mut lanes);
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
        for c in 0..out.len() {
            let w = if TRANSITION { landing[c] + g * u[c] } else { g * u[c] };
            out[c] = if kind[c] == KIND_WALL { f64::NAN } else { w };
        }
    }
}

/// One row of the sweep: `above`, `here` and `below` are the padded w of
/// the rows around it (`cols + 2` long), `kind`, `fixed` and `out` the row's
/// own cells.
#[inline(always)]
fn sweep_row<K: Kernel>(
    p: &NoiseParameters,
    above: &[f64],
    here: &[f64],
    below: &[f64],
    kind: &[u8],
    fixed: &[f64],
    out: &mut [f64],
) {
    let cols = out.len();
    // Equal-length views, so the loop below needs no bounds checks.
    let (up, down) = (&above[1..=cols], &below[1..=cols]);
    let (left, centre, right) = (&here[..cols], &here[1..=cols], &here[2..cols + 2]);
    let (kind, fixed) = (&kind[..cols], &fixed[..cols]);
    for c in 0..cols {
        let h = centre[c];
        // A NaN w marks a wall or the edge: the move is blocked.
        let open = [!up[c].is_nan(), !right[c].is_nan(), !down[c].is_nan(), !left[c].is_nan()];
        let nb = Neighbourhood {
            here: h,
            v: [
                select_unpredictable(open[0], up[c], h),
                select_unpredictable(open[1], right[c], h),
                select_unpredictable(open[2], down[c], h),
                select_unpredictable(open[3], left[c], h),
            ],
            open,
        };
        let best = K::best(p, &nb);
        // A select, not a branch: walls and terminals keep their fixed value.
        // (As a branch the compiler moves the whole backup into it and can
        // no longer vectorise the loop.)
        out[c] = select_unpredictable(kind[c] == KIND_OPEN, fixed[c] + best, fixed[c]);
    }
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

/// max(a, b) as one comparison (b when either is NaN). `f64::max` returns
/// the other operand when one is NaN, a rule that costs extra instructions
/// in native code and a longer sequence in wasm; the values compared here
/// are never NaN.
#[inline(always)]
fn larger(a: f64, b: f64) -> f64 {
    if a > b {
        a
    } else {
        b
    }
}

/// 1 − n, n/2 and n.
struct NoiseParameters {
    intended: f64,
    side: f64,
    noise: f64,
}

/// What a backup of one open cell reads: w(s), the v_a of the four actions
/// (`Up, Right, Down, Left`; w(s) when blocked) and which moves are open.
struct Neighbourhood {
    here: f64,
    v: [f64; 4],
    open: [bool; 4],
}

/// A noise model's Q(s, a) − R(s) (the module docs' equations).
trait Kernel {
    fn q(p: &NoiseParameters, nb: &Neighbourhood) -> [f64; 4];
    /// max_a of [`Kernel::q`], bit for bit (a model may take a shortcut
    /// that gives the same bits).
    #[inline(always)]
    fn best(p: &NoiseParameters, nb: &Neighbourhood) -> f64 {
        let q = Self::q(p, nb);
        larger(larger(q[0], q[1]), larger(q[2], q[3]))
    }
}

struct Perpendicular;
struct Stay;
struct Adjacent;

impl Kernel for Perpendicular {
    #[inline(always)]
    fn q(p: &NoiseParameters, nb: &Neighbourhood) -> [f64; 4] {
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
    fn best(p: &NoiseParameters, nb: &Neighbourhood) -> f64 {
        let v = nb.v;
        let (sideways, vertical) = (v[3] + v[1], v[0] + v[2]);
        let up_down = p.intended * larger(v[0], v[2]) + p.side * sideways;
        let left_right = p.intended * larger(v[1], v[3]) + p.side * vertical;
        larger(up_down, left_right)
    }
}

impl Kernel for Stay {
    #[inline(always)]
    fn q(p: &NoiseParameters, nb: &Neighbourhood) -> [f64; 4] {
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
    fn best(p: &NoiseParameters, nb: &Neighbourhood) -> f64 {
        let v = nb.v;
        p.intended * larger(larger(v[0], v[1]), larger(v[2], v[3])) + p.noise * nb.here
    }
}

impl Kernel for Adjacent {
    /// Not monotone in v_a (1 − n k may be below n), so all four are computed.
    #[inline(always)]
    fn q(p: &NoiseParameters, nb: &Neighbourhood) -> [f64; 4] {
        let (v, o) = (nb.v, nb.open);
        // Σ = w(s) + the open neighbours' w; k = how many are open.
        let sum = nb.here
            + select_unpredictable(o[0], v[0], 0.0)
            + select_unpredictable(o[1], v[1], 0.0)
            + select_unpredictable(o[2], v[2], 0.0)
            + select_unpredictable(o[3], v[3], 0.0);
        let k = o[0] as u8 + o[1] as u8 + o[2] as u8 + o[3] as u8;
        let rest = 1.0 - p.noise * f64::from(k);
        [
            p.noise * (sum - v[0]) + rest * v[0],
            p.noise * (sum - v[1]) + rest * v[1],
            p.noise * (sum - v[2]) + rest * v[2],
            p.noise * (sum - v[3]) + rest * v[3],
        ]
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
                for k in 0..4 {
                    let c = d[k] as usize;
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
        match (self.noise_model, self.transition) {
            (NoiseModel::Perpendicular, false) => self.sweep::<Perpendicular, false>(current, next),
            (NoiseModel::Perpendicular, true) => self.sweep::<Perpendicular, true>(current, next),
            (NoiseModel::Stay, false) => self.sweep::<Stay, false>(current, next),
            (NoiseModel::Stay, true) => self.sweep::<Stay, true>(current, next),
            (NoiseModel::Adjacent, false) => self.sweep::<Adjacent, false>(current, next),
            (NoiseModel::Adjacent, true) => self.sweep::<Adjacent, true>(current, next),
        }
    }
}
