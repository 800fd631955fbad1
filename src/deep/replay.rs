//! The replay memory D of Algorithm 1: a ring buffer of the last N
//! transitions (φ_t, a_t, r_t, φ_{t+1}, terminal), from which minibatches are
//! drawn uniformly at random (with replacement, one [`below`] draw each).
//! Once full, each new transition overwrites the oldest.
//!
//! The memory is plain data a view can draw: [`ReplayMemory::get`] returns
//! slot i, [`ReplayMemory::iter`] walks the stored transitions oldest first,
//! and [`ReplayMemory::age`] says how many pushes ago a slot was written.

use crate::rng::{below, LabRng};
use serde::{Deserialize, Serialize};

/// One stored transition, borrowed from the memory.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StoredTransition<'a> {
    /// The slot it occupies (what a minibatch's indices refer to).
    pub slot: usize,
    /// φ_t.
    pub state: &'a [f64],
    pub action: usize,
    pub reward: f64,
    /// φ_{t+1}.
    pub next_state: &'a [f64],
    /// φ_{t+1} is terminal (the target is r alone).
    pub terminal: bool,
}

/// A ring buffer of transitions with observations of a fixed length.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ReplayMemory {
    capacity: usize,
    observation_size: usize,
    /// φ_t of slot i at `[i * observation_size ..]`.
    states: Vec<f64>,
    next_states: Vec<f64>,
    actions: Vec<u32>,
    rewards: Vec<f64>,
    terminal: Vec<bool>,
    /// The slot the next push writes.
    cursor: usize,
    /// Transitions pushed so far (including overwritten ones).
    pushed: u64,
}

impl ReplayMemory {
    /// An empty memory of `capacity` ≥ 1 transitions of `observation_size`
    /// numbers each (storage grows as it fills).
    pub fn new(capacity: usize, observation_size: usize) -> ReplayMemory {
        let capacity = capacity.max(1);
        ReplayMemory {
            capacity,
            observation_size,
            states: Vec::new(),
            next_states: Vec::new(),
            actions: Vec::new(),
            rewards: Vec::new(),
            terminal: Vec::new(),
            cursor: 0,
            pushed: 0,
        }
    }

    /// N.
    pub fn capacity(&self) -> usize {
        self.capacity
    }
    /// Transitions stored now (≤ N).
    pub fn len(&self) -> usize {
        self.actions.len()
    }
    pub fn is_empty(&self) -> bool {
        self.actions.is_empty()
    }
    pub fn is_full(&self) -> bool {
        self.len() == self.capacity
    }
    pub fn observation_size(&self) -> usize {
        self.observation_size
    }
    /// Transitions pushed since the start (overwritten ones included).
    pub fn pushed(&self) -> u64 {
        self.pushed
    }
    /// The slot the next transition will be written to (the oldest one, once full).
    pub fn cursor(&self) -> usize {
        self.cursor
    }

    /// Stores (φ_t, a_t, r_t, φ_{t+1}, terminal), overwriting the oldest
    /// transition when full. Returns its slot.
    pub fn push(&mut self, state: &[f64], action: usize, reward: f64, next_state: &[f64], terminal: bool) -> usize {
        let n = self.observation_size;
        let slot = self.cursor;
        if self.len() < self.capacity {
            self.states.extend_from_slice(&state[..n]);
            self.next_states.extend_from_slice(&next_state[..n]);
            self.actions.push(action as u32);
            self.rewards.push(reward);
            self.terminal.push(terminal);
        } else {
            self.states[slot * n..(slot + 1) * n].copy_from_slice(&state[..n]);
            self.next_states[slot * n..(slot + 1) * n].copy_from_slice(&next_state[..n]);
            self.actions[slot] = action as u32;
            self.rewards[slot] = reward;
            self.terminal[slot] = terminal;
        }
        self.cursor = (self.cursor + 1) % self.capacity;
        self.pushed += 1;
        slot
    }

    /// Slot `slot`'s transition (`None` past [`ReplayMemory::len`]).
    pub fn get(&self, slot: usize) -> Option<StoredTransition<'_>> {
        if slot >= self.len() {
            return None;
        }
        let n = self.observation_size;
        Some(StoredTransition {
            slot,
            state: &self.states[slot * n..(slot + 1) * n],
            action: self.actions[slot] as usize,
            reward: self.rewards[slot],
            next_state: &self.next_states[slot * n..(slot + 1) * n],
            terminal: self.terminal[slot],
        })
    }

    /// How many pushes ago slot `slot` was written (0 = the newest).
    pub fn age(&self, slot: usize) -> Option<usize> {
        (slot < self.len()).then(|| (self.cursor + self.capacity - 1 - slot) % self.capacity)
    }

    /// The stored transitions, oldest first.
    pub fn iter(&self) -> impl Iterator<Item = StoredTransition<'_>> + '_ {
        let len = self.len();
        let start = if len < self.capacity { 0 } else { self.cursor };
        (0..len).filter_map(move |k| self.get((start + k) % len))
    }

    /// The actions of every slot, in slot order (for colouring a scatter).
    pub fn actions(&self) -> impl Iterator<Item = usize> + '_ {
        self.actions.iter().map(|a| *a as usize)
    }
    /// The rewards of every slot, in slot order.
    pub fn rewards(&self) -> &[f64] {
        &self.rewards
    }
    /// Component `k` of φ_t for every slot, in slot order (e.g. θ and θ̇ of
    /// the cart-pole for a scatter of the stored states).
    pub fn state_component(&self, k: usize) -> Vec<f64> {
        let n = self.observation_size;
        if k >= n {
            return Vec::new();
        }
        self.states.chunks_exact(n).map(|s| s[k]).collect()
    }

    /// Draws `batch` slots uniformly with replacement into `out` (nothing
    /// when the memory is empty).
    pub fn sample_into(&self, batch: usize, rng: &mut LabRng, out: &mut Vec<usize>) {
        out.clear();
        if self.is_empty() {
            return;
        }
        let len = self.len();
        out.extend((0..batch).map(|_| below(rng, len)));
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ring_buffer_overwrites_the_oldest() {
        let mut d = ReplayMemory::new(3, 2);
        for k in 0..5 {
            let s = [k as f64, -(k as f64)];
            let s2 = [k as f64 + 1.0, 0.0];
            assert_eq!(d.push(&s, k % 2, k as f64 * 10.0, &s2, k == 4), k % 3);
        }
        assert_eq!((d.len(), d.pushed(), d.is_full()), (3, 5, true));
        // Slots hold pushes 3, 4, 2; oldest first is 2, 3, 4.
        let rewards: Vec<f64> = d.iter().map(|t| t.reward).collect();
        assert_eq!(rewards, vec![20.0, 30.0, 40.0]);
        let t = d.get(1).unwrap();
        assert_eq!(
            (t.state, t.action, t.next_state, t.terminal),
            (&[4.0, -4.0][..], 0, &[5.0, 0.0][..], true)
        );
        assert_eq!((d.age(1), d.age(0), d.age(2)), (Some(0), Some(1), Some(2)));
        assert_eq!(d.get(3), None);
        assert_eq!(d.state_component(0), vec![3.0, 4.0, 2.0]);
    }

    #[test]
    fn sampling_is_uniform_over_the_stored_slots() {
        let mut d = ReplayMemory::new(100, 1);
        for k in 0..4 {
            d.push(&[k as f64], 0, 0.0, &[0.0], false);
        }
        let mut rng = LabRng::new(9);
        let mut counts = [0usize; 4];
        let mut batch = Vec::new();
        for _ in 0..10_000 {
            d.sample_into(4, &mut rng, &mut batch);
            for &i in &batch {
                counts[i] += 1;
            }
        }
        for c in counts {
            assert!((9_500..10_500).contains(&c), "{counts:?}");
        }
        ReplayMemory::new(5, 1).sample_into(4, &mut rng, &mut batch);
        assert!(batch.is_empty());
    }
}
