//! State features φ(s) and the linear reward R_θ(s) = θ · φ(s) that the
//! inverse-RL methods fit.
//!
//! - **one-hot** (the default): one feature per non-wall cell, φ_k(s) = 1 if
//!   s is cell k; then θ_k is R(k) itself and any state reward can be
//!   represented, so the methods can only be limited by the demonstrations.
//! - **hand-made**, for a handful of weights that generalise to cells no
//!   demonstration visited: for each terminal t (in row-major order)
//!   "at terminal t" (1 on t) and "distance to terminal t" (the fewest
//!   moves from s to t through open cells, divided by the largest such
//!   distance on the grid, so in [0, 1]; 1 where t cannot be reached), then
//!   "next to a wall or the edge" (1 if some move from s is blocked) and
//!   "constant" (1 on every cell: a living reward).
//!
//! Walls have no features (R = 0; they are never entered).

use crate::gridworld::{Action, Gridworld};
use serde::{Deserialize, Serialize};
use std::collections::VecDeque;

/// Which features to use.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "kebab-case")]
pub enum FeatureSet {
    #[default]
    OneHot,
    HandMade,
}

impl FeatureSet {
    pub const ALL: [FeatureSet; 2] = [FeatureSet::OneHot, FeatureSet::HandMade];
    pub fn name(self) -> &'static str {
        match self {
            FeatureSet::OneHot => "one-hot",
            FeatureSet::HandMade => "hand-made",
        }
    }
    pub fn parse(s: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|f| f.name() == s)
    }
}

/// φ(s) for every cell, stored sparsely (a cell's non-zero features).
#[derive(Debug, Clone, PartialEq)]
pub struct Features {
    set: FeatureSet,
    names: Vec<String>,
    /// `offsets[s]..offsets[s + 1]` index `index` and `value`.
    offsets: Vec<usize>,
    index: Vec<u32>,
    value: Vec<f64>,
}

impl Features {
    /// The features of `set` on `grid`.
    pub fn new(grid: &Gridworld, set: FeatureSet) -> Self {
        let n = grid.cells().len();
        let mut rows: Vec<Vec<(u32, f64)>> = vec![Vec::new(); n];
        let mut names = Vec::new();
        match set {
            FeatureSet::OneHot => {
                for (s, row) in rows.iter_mut().enumerate() {
                    if !grid.cells()[s].is_wall() {
                        let (r, c) = grid.position(s);
                        row.push((names.len() as u32, 1.0));
                        names.push(format!("cell row {r}, col {c}"));
                    }
                }
            }
            FeatureSet::HandMade => {
                let terminals: Vec<usize> = (0..n).filter(|&s| grid.cells()[s].is_terminal()).collect();
                for &t in &terminals {
                    let (r, c) = grid.position(t);
                    let at = names.len() as u32;
                    names.push(format!("at terminal row {r}, col {c}"));
                    rows[t].push((at, 1.0));
                    let distance = distances_to(grid, t);
                    let far = distance.iter().flatten().copied().max().unwrap_or(0).max(1) as f64;
                    let k = names.len() as u32;
                    names.push(format!("distance to terminal row {r}, col {c}"));
                    for (s, row) in rows.iter_mut().enumerate() {
                        if grid.cells()[s].is_wall() {
                            continue;
                        }
                        let d = distance[s].map_or(1.0, |d| d as f64 / far);
                        if d != 0.0 {
                            row.push((k, d));
                        }
                    }
                }
                let wall = names.len() as u32;
                names.push("next to a wall or the edge".into());
                let constant = names.len() as u32;
                names.push("constant".into());
                for (s, row) in rows.iter_mut().enumerate() {
                    if grid.cells()[s].is_wall() {
                        continue;
                    }
                    let (r, c) = grid.position(s);
                    if Action::ALL.into_iter().any(|a| grid.destination(r, c, a) == (r, c)) {
                        row.push((wall, 1.0));
                    }
                    row.push((constant, 1.0));
                }
            }
        }
        let mut offsets = Vec::with_capacity(n + 1);
        let mut index = Vec::new();
        let mut value = Vec::new();
        offsets.push(0);
        for row in rows {
            for (k, v) in row {
                index.push(k);
                value.push(v);
            }
            offsets.push(index.len());
        }
        Features {
            set,
            names,
            offsets,
            index,
            value,
        }
    }

    pub fn set(&self) -> FeatureSet {
        self.set
    }
    /// The number of features K.
    pub fn len(&self) -> usize {
        self.names.len()
    }
    pub fn is_empty(&self) -> bool {
        self.names.is_empty()
    }
    /// What each feature means, for a legend.
    pub fn names(&self) -> &[String] {
        &self.names
    }
    /// The non-zero φ_k(s) of cell `s` as (k, φ_k(s)).
    pub fn of(&self, s: usize) -> impl Iterator<Item = (usize, f64)> + '_ {
        let range = self.offsets[s]..self.offsets[s + 1];
        self.index[range.clone()]
            .iter()
            .zip(&self.value[range])
            .map(|(&k, &v)| (k as usize, v))
    }
    /// R_θ(s) = θ · φ(s) for every cell.
    pub fn reward(&self, theta: &[f64]) -> Vec<f64> {
        (0..self.offsets.len() - 1)
            .map(|s| self.of(s).map(|(k, v)| theta[k] * v).sum())
            .collect()
    }
    /// Σ_s w(s) φ(s): the feature expectations of a state-visitation w.
    pub fn expectations(&self, weight: &[f64]) -> Vec<f64> {
        let mut out = vec![0.0; self.len()];
        for (s, &w) in weight.iter().enumerate() {
            if w != 0.0 {
                for (k, v) in self.of(s) {
                    out[k] += w * v;
                }
            }
        }
        out
    }
}

/// The fewest moves from every cell to `target`, through open cells
/// (moves as the noise-free actions go; other terminals end a path).
fn distances_to(grid: &Gridworld, target: usize) -> Vec<Option<usize>> {
    let n = grid.cells().len();
    let mut distance = vec![None; n];
    distance[target] = Some(0);
    let mut queue = VecDeque::from([target]);
    while let Some(t) = queue.pop_front() {
        let d = distance[t].expect("queued cells have a distance");
        let (r, c) = grid.position(t);
        // Predecessors of t: open cells s with a move into t (moves are symmetric on a grid).
        for a in Action::ALL {
            let (pr, pc) = grid.destination(r, c, a);
            let p = grid.index(pr, pc);
            if p != t && distance[p].is_none() {
                distance[p] = Some(d + 1);
                if grid.cells()[p].is_open() {
                    queue.push_back(p);
                }
            }
        }
    }
    distance
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::gridworld::presets;

    #[test]
    fn one_hot_reward_is_theta() {
        let g = presets::find("aima-4x3").unwrap().layout();
        let f = Features::new(&g, FeatureSet::OneHot);
        assert_eq!(f.len(), 11);
        let theta: Vec<f64> = (0..11).map(|k| k as f64).collect();
        let r = f.reward(&theta);
        assert_eq!(r[g.index(1, 1)], 0.0);
        assert_eq!(r[g.index(0, 0)], 0.0);
        assert_eq!(r[g.index(2, 3)], 10.0);
        assert_eq!(f.expectations(&r)[10], 10.0);
    }

    #[test]
    fn hand_made_distances() {
        let g = presets::find("aima-4x3").unwrap().layout();
        let f = Features::new(&g, FeatureSet::HandMade);
        assert_eq!(f.len(), 2 * 2 + 2);
        assert_eq!(f.names()[1], "distance to terminal row 0, col 3");
        // From the start (2, 0) to +1 at (0, 3): 5 moves; the farthest cell from
        // +1 is the start, so its normalised distance is 1.
        let start: Vec<(usize, f64)> = f.of(g.index(2, 0)).collect();
        assert!(start.contains(&(1, 1.0)), "{start:?}");
        let near: Vec<(usize, f64)> = f.of(g.index(0, 2)).collect();
        assert!(near.contains(&(1, 0.2)), "{near:?}");
        assert!(near.contains(&(4, 1.0)) && near.contains(&(5, 1.0)));
        assert!(f.of(g.index(1, 1)).next().is_none(), "walls have no features");
    }
}
