//! Gridworlds: a rows × cols grid of cells compiled into a finite MDP.
//!
//! Coordinates are `(row, col)`, row 0 at the top. Actions are
//! `Up, Right, Down, Left` in that order everywhere. A move into a wall or off
//! the grid leaves the agent where it is.
//!
//! **Noise models** (n = noise):
//! - `perpendicular` (the treasure-hunt notes' 80/10/10, AIMA, CS188): the
//!   intended direction with 1 − n, each perpendicular direction with n/2.
//! - `stay` (the 3 × 2 robot world, "in 20 % of the cases the robot fails to
//!   move"): the intended direction with 1 − n, stay with n.
//! - `adjacent` (the second robot-world exercise): with d the intended
//!   destination (the cell itself when the move is blocked), every cell of
//!   {s} ∪ {open in-grid neighbours of s} other than d gets n, and d gets the
//!   rest, 1 − n · (number of open neighbours). Invalid where that is negative.
//!
//! **Reward conventions**:
//! - `state` (AIMA, CS188, the treasure-hunt notes):
//!   U(s) = R(s) + γ max_a Σ_{s'} P(s'|s,a) U(s'), with R(s) the living reward
//!   (or the cell's own reward), and U(t) = R(t), the reward of terminal t.
//! - `transition` (Sutton & Barto, the robot-world notes):
//!   U(s) = max_a Σ_{s'} P(s'|s,a) [r(s') + γ U(s')], r(s') the terminal's
//!   reward when s' is terminal, else the cell's own reward if it has one,
//!   else the living reward; U(t) = 0.
//!
//! Both compile to the general form of [`crate::mdp`]:
//! r(s, a, s') = R(s) in the state convention and r(s') in the transition one.

pub mod coords;
pub mod edit;
pub mod layout;
mod model;
pub mod presets;

pub use model::{set_wide_native, GridModel};

use crate::mdp::{Mdp, MdpError, Model};
use serde::{Deserialize, Serialize};
use std::fmt;
use thiserror::Error;

/// Largest grid side the app and the parser accept.
pub const MAX_SIDE: usize = 1000;
/// Largest |reward| accepted anywhere (keeps utilities well inside f64 range).
pub const MAX_ABS_REWARD: f64 = 1e6;

/// A move on the grid. The order `Up, Right, Down, Left` is used for arrays,
/// JSON and tie-breaks.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize, PartialOrd, Ord)]
#[serde(rename_all = "lowercase")]
pub enum Action {
    Up,
    Right,
    Down,
    Left,
}

impl Action {
    pub const ALL: [Action; 4] = [Action::Up, Action::Right, Action::Down, Action::Left];

    pub fn index(self) -> usize {
        self as usize
    }
    pub fn from_index(i: usize) -> Action {
        Action::ALL[i % 4]
    }
    /// (Δrow, Δcol) with row 0 at the top.
    pub fn delta(self) -> (isize, isize) {
        match self {
            Action::Up => (-1, 0),
            Action::Right => (0, 1),
            Action::Down => (1, 0),
            Action::Left => (0, -1),
        }
    }
    /// The direction a quarter turn to the left of this one (counter-clockwise).
    pub fn turn_left(self) -> Action {
        Action::from_index(self.index() + 3)
    }
    /// The direction a quarter turn to the right of this one (clockwise).
    pub fn turn_right(self) -> Action {
        Action::from_index(self.index() + 1)
    }
    /// The catalogue id of its name in the user's language.
    pub fn label(self) -> &'static str {
        match self {
            Action::Up => "action-up",
            Action::Right => "action-right",
            Action::Down => "action-down",
            Action::Left => "action-left",
        }
    }
    pub fn name(self) -> &'static str {
        match self {
            Action::Up => "up",
            Action::Right => "right",
            Action::Down => "down",
            Action::Left => "left",
        }
    }
    pub fn arrow(self) -> char {
        match self {
            Action::Up => '↑',
            Action::Right => '→',
            Action::Down => '↓',
            Action::Left => '←',
        }
    }
    pub fn parse(s: &str) -> Option<Action> {
        Action::ALL.into_iter().find(|a| a.name() == s)
    }
}

impl fmt::Display for Action {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

/// One cell of the grid.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub enum Cell {
    /// An open cell; its reward is the living reward.
    Open,
    Wall,
    /// An open cell where episodes start.
    Start,
    /// An absorbing cell with its reward.
    Terminal(f64),
    /// An open, non-terminal cell with its own reward (REINFORCEjs's −1 cells).
    Reward(f64),
}

impl Cell {
    pub fn is_wall(self) -> bool {
        matches!(self, Cell::Wall)
    }
    pub fn is_terminal(self) -> bool {
        matches!(self, Cell::Terminal(_))
    }
    /// Open, start or reward cell: a state in which the agent acts.
    pub fn is_open(self) -> bool {
        matches!(self, Cell::Open | Cell::Start | Cell::Reward(_))
    }
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize, Default)]
#[serde(rename_all = "lowercase")]
pub enum NoiseModel {
    #[default]
    Perpendicular,
    Stay,
    Adjacent,
}

impl NoiseModel {
    pub const ALL: [NoiseModel; 3] = [NoiseModel::Perpendicular, NoiseModel::Stay, NoiseModel::Adjacent];
    pub fn name(self) -> &'static str {
        match self {
            NoiseModel::Perpendicular => "perpendicular",
            NoiseModel::Stay => "stay",
            NoiseModel::Adjacent => "adjacent",
        }
    }
    pub fn parse(s: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|m| m.name() == s)
    }
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize, Default)]
#[serde(rename_all = "lowercase")]
pub enum RewardConvention {
    #[default]
    State,
    Transition,
}

impl RewardConvention {
    pub const ALL: [RewardConvention; 2] = [RewardConvention::State, RewardConvention::Transition];
    pub fn name(self) -> &'static str {
        match self {
            RewardConvention::State => "state",
            RewardConvention::Transition => "transition",
        }
    }
    pub fn parse(s: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|m| m.name() == s)
    }
}

/// The parameters a layout carries.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Params {
    /// γ ∈ [0, 1].
    pub discount: f64,
    /// n ∈ [0, 1] (for `adjacent`, at most [`Gridworld::max_noise`]).
    pub noise: f64,
    pub noise_model: NoiseModel,
    /// R(s) of an open cell without its own reward.
    pub living_reward: f64,
    pub convention: RewardConvention,
}

impl Default for Params {
    /// CS188's defaults: γ = 0.9, noise 0.2 (80/10/10), living reward 0.
    fn default() -> Self {
        Params {
            discount: 0.9,
            noise: 0.2,
            noise_model: NoiseModel::Perpendicular,
            living_reward: 0.0,
            convention: RewardConvention::State,
        }
    }
}

/// Why a gridworld is invalid. Positions are 0-based `(row, col)`.
#[derive(Debug, Error, Clone, PartialEq)]
pub enum GridError {
    Empty,
    /// Bigger than `max` × `max` (the core's limit, or the editor's).
    TooLarge {
        rows: usize,
        cols: usize,
        max: usize,
    },
    WrongCellCount {
        expected: usize,
        got: usize,
    },
    NoOpenCell,
    MultipleStarts {
        first: (usize, usize),
        second: (usize, usize),
    },
    BadReward {
        at: (usize, usize),
        value: f64,
    },
    Discount(f64),
    Noise(f64),
    LivingReward(f64),
    AdjacentNoise {
        noise: f64,
        at: (usize, usize),
        count: usize,
        max: f64,
    },
}

impl crate::i18n::Localize for GridError {
    fn text(&self) -> crate::i18n::Text {
        use crate::i18n::Text;
        let max_reward = MAX_ABS_REWARD as i64;
        match self {
            GridError::Empty => Text::new("error-grid-empty"),
            GridError::TooLarge { rows, cols, max } => Text::new("error-grid-too-large")
                .arg("rows", *rows)
                .arg("cols", *cols)
                .arg("max", *max),
            GridError::WrongCellCount { expected, got } => Text::new("error-grid-cell-count")
                .arg("expected", *expected)
                .arg("got", *got),
            GridError::NoOpenCell => Text::new("error-grid-no-open"),
            GridError::MultipleStarts { first, second } => Text::new("error-grid-two-starts")
                .arg("r1", first.0 + 1)
                .arg("c1", first.1 + 1)
                .arg("r2", second.0 + 1)
                .arg("c2", second.1 + 1),
            GridError::BadReward { at, value } => Text::new("error-grid-bad-reward")
                .val("value", *value)
                .arg("row", at.0 + 1)
                .arg("col", at.1 + 1)
                .arg("max", max_reward),
            GridError::Discount(v) => Text::new("error-grid-discount").val("value", *v),
            GridError::Noise(v) => Text::new("error-grid-noise").val("value", *v),
            GridError::LivingReward(v) => Text::new("error-grid-living-reward")
                .val("value", *v)
                .arg("max", max_reward),
            GridError::AdjacentNoise { noise, at, count, max } => Text::new("error-grid-adjacent-noise")
                .val("noise", *noise)
                .arg("row", at.0 + 1)
                .arg("col", at.1 + 1)
                .arg("count", *count)
                .val("taken", *noise * *count as f64)
                .val("max", *max),
        }
    }
}

crate::english_display!(GridError);

/// A gridworld layout with its parameters: what a layout file describes.
#[derive(Debug, Clone, PartialEq)]
pub struct Gridworld {
    name: String,
    rows: usize,
    cols: usize,
    cells: Vec<Cell>,
    params: Params,
}

impl Gridworld {
    /// Builds and validates a gridworld. `cells` is row-major, top row first.
    pub fn new(
        name: impl Into<String>,
        rows: usize,
        cols: usize,
        cells: Vec<Cell>,
        params: Params,
    ) -> Result<Self, GridError> {
        let grid = Gridworld {
            name: sanitise_name(&name.into()),
            rows,
            cols,
            cells,
            params,
        };
        grid.validate()?;
        Ok(grid)
    }

    fn validate(&self) -> Result<(), GridError> {
        if self.rows == 0 || self.cols == 0 {
            return Err(GridError::Empty);
        }
        if self.rows > MAX_SIDE || self.cols > MAX_SIDE {
            return Err(GridError::TooLarge {
                rows: self.rows,
                cols: self.cols,
                max: MAX_SIDE,
            });
        }
        if self.cells.len() != self.rows * self.cols {
            return Err(GridError::WrongCellCount {
                expected: self.rows * self.cols,
                got: self.cells.len(),
            });
        }
        let mut start = None;
        for (i, cell) in self.cells.iter().enumerate() {
            let at = (i / self.cols, i % self.cols);
            match *cell {
                Cell::Start => {
                    if let Some(first) = start {
                        return Err(GridError::MultipleStarts { first, second: at });
                    }
                    start = Some(at);
                }
                Cell::Terminal(value) | Cell::Reward(value) if !valid_reward(value) => {
                    return Err(GridError::BadReward { at, value });
                }
                _ => {}
            }
        }
        if !self.cells.iter().any(|c| c.is_open()) {
            return Err(GridError::NoOpenCell);
        }
        validate_params(&self.params)?;
        if self.params.noise_model == NoiseModel::Adjacent {
            let max = self.max_noise_adjacent();
            if self.params.noise > max + 1e-12 {
                // Name the first cell where the intended move's probability goes negative.
                let (at, count) = (0..self.cells.len())
                    .filter(|&i| self.cells[i].is_open())
                    .map(|i| {
                        (
                            (i / self.cols, i % self.cols),
                            self.open_neighbours(i / self.cols, i % self.cols),
                        )
                    })
                    .find(|&(_, count)| self.params.noise * count as f64 > 1.0 + 1e-12)
                    .unwrap_or(((0, 0), 0));
                return Err(GridError::AdjacentNoise {
                    noise: self.params.noise,
                    at,
                    count,
                    max,
                });
            }
        }
        Ok(())
    }

    pub fn name(&self) -> &str {
        &self.name
    }
    pub fn rows(&self) -> usize {
        self.rows
    }
    pub fn cols(&self) -> usize {
        self.cols
    }
    pub fn cells(&self) -> &[Cell] {
        &self.cells
    }
    pub fn cell(&self, row: usize, col: usize) -> Cell {
        self.cells[row * self.cols + col]
    }
    pub fn params(&self) -> &Params {
        &self.params
    }
    pub fn index(&self, row: usize, col: usize) -> usize {
        row * self.cols + col
    }
    pub fn position(&self, index: usize) -> (usize, usize) {
        (index / self.cols, index % self.cols)
    }
    /// The start cell, if the layout marks one.
    pub fn start(&self) -> Option<(usize, usize)> {
        self.cells
            .iter()
            .position(|c| matches!(c, Cell::Start))
            .map(|i| self.position(i))
    }

    /// The same grid under other parameters.
    pub fn with_params(&self, params: Params) -> Result<Self, GridError> {
        Gridworld::new(self.name.clone(), self.rows, self.cols, self.cells.clone(), params)
    }
    /// The same grid with another name.
    pub fn with_name(mut self, name: &str) -> Self {
        self.name = sanitise_name(name);
        self
    }
    /// The same parameters on other cells (for the editor).
    pub fn with_cells(&self, rows: usize, cols: usize, cells: Vec<Cell>) -> Result<Self, GridError> {
        Gridworld::new(self.name.clone(), rows, cols, cells, self.params)
    }

    /// The cell reached from (row, col) by moving in `action`'s direction:
    /// the cell itself when the move hits a wall or the edge.
    pub fn destination(&self, row: usize, col: usize, action: Action) -> (usize, usize) {
        let (dr, dc) = action.delta();
        let r = row as isize + dr;
        let c = col as isize + dc;
        if r < 0 || c < 0 || r >= self.rows as isize || c >= self.cols as isize {
            return (row, col);
        }
        let (r, c) = (r as usize, c as usize);
        if self.cell(r, c).is_wall() {
            (row, col)
        } else {
            (r, c)
        }
    }

    /// Number of in-grid, non-wall neighbours of (row, col).
    pub fn open_neighbours(&self, row: usize, col: usize) -> usize {
        Action::ALL
            .into_iter()
            .filter(|&a| self.destination(row, col, a) != (row, col))
            .count()
    }

    /// The largest noise the current noise model allows on this grid.
    pub fn max_noise(&self) -> f64 {
        match self.params.noise_model {
            NoiseModel::Adjacent => self.max_noise_adjacent(),
            _ => 1.0,
        }
    }

    fn max_noise_adjacent(&self) -> f64 {
        let most = (0..self.cells.len())
            .filter(|&i| self.cells[i].is_open())
            .map(|i| self.open_neighbours(i / self.cols, i % self.cols))
            .max()
            .unwrap_or(0);
        if most == 0 {
            1.0
        } else {
            1.0 / most as f64
        }
    }

    /// P(s'|s, a) for an open cell as a list of (destination cell, probability),
    /// duplicates merged, in a fixed order: the intended destination first,
    /// then the others in the noise model's order.
    pub fn transition(&self, row: usize, col: usize, action: Action) -> Vec<((usize, usize), f64)> {
        let n = self.params.noise;
        let here = (row, col);
        let intended = self.destination(row, col, action);
        let mut list: Vec<((usize, usize), f64)> = Vec::with_capacity(5);
        let mut add = |cell: (usize, usize), p: f64| {
            if p <= 0.0 {
                return;
            }
            if let Some(entry) = list.iter_mut().find(|(c, _)| *c == cell) {
                entry.1 += p;
            } else {
                list.push((cell, p));
            }
        };
        match self.params.noise_model {
            NoiseModel::Perpendicular => {
                add(intended, 1.0 - n);
                add(self.destination(row, col, action.turn_left()), n / 2.0);
                add(self.destination(row, col, action.turn_right()), n / 2.0);
            }
            NoiseModel::Stay => {
                add(intended, 1.0 - n);
                add(here, n);
            }
            NoiseModel::Adjacent => {
                let others: Vec<(usize, usize)> = std::iter::once(here)
                    .chain(
                        Action::ALL
                            .into_iter()
                            .map(|a| self.destination(row, col, a))
                            .filter(|&d| d != here),
                    )
                    .filter(|&c| c != intended)
                    .collect();
                add(intended, 1.0 - n * others.len() as f64);
                for c in others {
                    add(c, n);
                }
            }
        }
        list
    }

    /// R(s) of a non-terminal cell: its own reward, else the living reward.
    pub fn cell_reward(&self, row: usize, col: usize) -> f64 {
        match self.cell(row, col) {
            Cell::Reward(r) | Cell::Terminal(r) => r,
            _ => self.params.living_reward,
        }
    }

    /// Compiles the grid into the structure-aware model the solvers use.
    pub fn model(&self) -> GridModel {
        GridModel::new(self)
    }

    /// Compiles the grid into a generic sparse [`Mdp`]; state = cell index
    /// (row-major); walls are unreachable absorbing states of utility 0.
    pub fn to_mdp(&self) -> Result<Mdp, MdpError> {
        let model = self.model();
        let mut transitions = Vec::with_capacity(self.cells.len() * 4);
        let mut terminal = Vec::with_capacity(self.cells.len());
        for s in 0..self.cells.len() {
            terminal.push(if model.is_terminal(s) {
                Some(model.terminal_utility(s))
            } else {
                None
            });
            for a in 0..4 {
                let mut list = Vec::new();
                if !model.is_terminal(s) {
                    model.for_each_outcome(s, a, &mut |o| list.push(o));
                }
                transitions.push(list);
            }
        }
        Mdp::new(self.cells.len(), 4, self.params.discount, transitions, terminal)
    }
}

fn valid_reward(value: f64) -> bool {
    value.is_finite() && value.abs() <= MAX_ABS_REWARD
}

/// Validates the parameter ranges that do not depend on the cells.
pub fn validate_params(p: &Params) -> Result<(), GridError> {
    if !(0.0..=1.0).contains(&p.discount) {
        return Err(GridError::Discount(p.discount));
    }
    if !(0.0..=1.0).contains(&p.noise) {
        return Err(GridError::Noise(p.noise));
    }
    if !valid_reward(p.living_reward) {
        return Err(GridError::LivingReward(p.living_reward));
    }
    Ok(())
}

fn sanitise_name(name: &str) -> String {
    let cleaned: String = name.chars().map(|c| if c.is_control() { ' ' } else { c }).collect();
    cleaned.trim().chars().take(200).collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn grid(text: &str) -> Gridworld {
        layout::parse(text).unwrap()
    }

    #[test]
    fn transitions_sum_to_one_for_every_model() {
        for model in NoiseModel::ALL {
            let g = grid(&format!(
                "noise: 0.2\nnoise_model: {}\n. . . +1\n. # . -1\nS . . .\n",
                model.name()
            ));
            let m = g.model();
            for s in 0..m.num_states() {
                if m.is_terminal(s) {
                    continue;
                }
                for a in 0..4 {
                    let mut sum = 0.0;
                    m.for_each_outcome(s, a, &mut |o| sum += o.probability);
                    assert!((sum - 1.0).abs() < 1e-12, "{model:?} s={s} a={a} sum={sum}");
                    let (r, c) = g.position(s);
                    let t: f64 = g.transition(r, c, Action::from_index(a)).iter().map(|x| x.1).sum();
                    assert!((t - 1.0).abs() < 1e-12);
                }
            }
        }
    }

    #[test]
    fn perpendicular_outcomes_match_the_notes() {
        // AIMA (1,1) = bottom-left = row 2, col 0. Up: 0.8 to (1,2) i.e. row 1 col 0,
        // 0.1 stays (left is the edge), 0.1 to (2,1) i.e. row 2 col 1.
        let g = grid("noise: 0.2\n. . . +1\n. # . -1\nS . . .\n");
        let t = g.transition(2, 0, Action::Up);
        assert_eq!(t, vec![((1, 0), 0.8), ((2, 0), 0.1), ((2, 1), 0.1)]);
        // Left from the corner: 0.9 stay + 0.1 up (the Dresden notes' "left [0.9 U(0,0) + 0.1 U(0,1)]").
        let t = g.transition(2, 0, Action::Left);
        assert_eq!(t.len(), 2);
        assert_eq!(t[0].0, (2, 0));
        assert!((t[0].1 - 0.9).abs() < 1e-12);
        assert_eq!(t[1], ((1, 0), 0.1));
    }

    #[test]
    fn adjacent_outcomes_match_the_robot_world() {
        // Robot world: s21 (bottom middle) up -> s22 with 0.7, s21, s11, s31 0.1 each.
        let g = grid("noise: 0.1\nnoise_model: adjacent\n. . 100\nS . .\n");
        let mut t = g.transition(1, 1, Action::Up);
        t.sort_by_key(|a| a.0);
        let expect = [((0, 1), 0.7), ((1, 0), 0.1), ((1, 1), 0.1), ((1, 2), 0.1)];
        for (got, want) in t.iter().zip(expect) {
            assert_eq!(got.0, want.0);
            assert!((got.1 - want.1).abs() < 1e-12);
        }
        // s31 up: s32 0.8, s31 0.1, s21 0.1.
        let t = g.transition(1, 2, Action::Up);
        assert_eq!(t.len(), 3);
        assert!((t[0].1 - 0.8).abs() < 1e-12 && t[0].0 == (0, 2));
    }

    #[test]
    fn adjacent_noise_too_large_is_an_error() {
        let err = layout::parse("noise: 0.3\nnoise_model: adjacent\n. . .\n. . .\n. . .\n").unwrap_err();
        let msg = err.to_string();
        assert!(msg.contains("too large for the adjacent model"), "{msg}");
        assert!(msg.contains("row 2, column 2"), "{msg}");
        assert!(msg.contains("at most 0.25"), "{msg}");
    }

    #[test]
    fn fast_q_matches_generic_outcomes() {
        for model in NoiseModel::ALL {
            for conv in RewardConvention::ALL {
                let g = grid(&format!(
                    "noise: 0.2\nnoise_model: {}\nreward_convention: {}\nliving_reward: -0.5\ngamma: 0.9\n. r-2 . +1\n. # . -1\nS . . .\n",
                    model.name(),
                    conv.name()
                ));
                let m = g.model();
                let u: Vec<f64> = (0..m.num_states()).map(|i| (i as f64 * 0.37).sin() * 3.0).collect();
                for s in 0..m.num_states() {
                    if m.is_terminal(s) {
                        continue;
                    }
                    let fast = m.q_all(s, &u);
                    for (a, &fq) in fast.iter().enumerate() {
                        let mut slow = 0.0;
                        m.for_each_outcome(s, a, &mut |o| slow += o.probability * (o.reward + 0.9 * u[o.next]));
                        assert!(
                            (fq - slow).abs() < 1e-12,
                            "{model:?} {conv:?} s={s} a={a}: {fq} vs {slow}"
                        );
                    }
                }
            }
        }
    }

    #[test]
    fn validation_errors() {
        let p = Params::default();
        assert_eq!(Gridworld::new("x", 0, 3, vec![], p).unwrap_err(), GridError::Empty);
        assert_eq!(
            Gridworld::new("x", 1, 2, vec![Cell::Wall, Cell::Terminal(1.0)], p).unwrap_err(),
            GridError::NoOpenCell
        );
        let err = Gridworld::new("x", 1, 2, vec![Cell::Start, Cell::Start], p).unwrap_err();
        assert!(matches!(err, GridError::MultipleStarts { .. }));
        let err = Gridworld::new("x", 1, 1, vec![Cell::Open], Params { discount: 1.5, ..p }).unwrap_err();
        assert_eq!(
            err.to_string(),
            "discount γ = 1.5 is out of range: it must lie in [0, 1]"
        );
        let err = Gridworld::new("x", 1, 2, vec![Cell::Open, Cell::Terminal(f64::NAN)], p).unwrap_err();
        assert!(matches!(err, GridError::BadReward { .. }));
    }
}
