//! One Bellman backup written out, Q values and the greedy policy.
//!
//! Q(s, a) = Σ_{s'} P(s'|s, a) [r(s, a, s') + γ U(s')],
//! U(s) ← max_a Q(s, a),  π(s) = argmax_a Q(s, a).
//!
//! **Tie-break.** Actions whose Q is within [`TIE_TOLERANCE`] · max(1, |max Q|)
//! of the maximum are tied; the greedy policy takes the first of them in the
//! order `Up, Right, Down, Left` (action index order for a generic MDP), and
//! [`Greedy::ties`] keeps the whole set.

use crate::mdp::Model;
use serde::Serialize;

/// Relative tolerance under which two Q values count as tied.
pub const TIE_TOLERANCE: f64 = 1e-9;

/// One term of a backup: P(s'|s, a) [r + γ U(s')].
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct OutcomeRecord {
    pub next: usize,
    pub probability: f64,
    pub reward: f64,
    /// U(s') as it was when the backup was made.
    pub utility: f64,
}

/// One action's part of a backup.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ActionRecord {
    pub action: usize,
    pub outcomes: Vec<OutcomeRecord>,
    /// Q(s, a) = Σ P (r + γ U(s')).
    pub q: f64,
}

/// A whole backup of one state, with every number that went into it.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct BackupRecord {
    pub state: usize,
    pub discount: f64,
    pub terminal: bool,
    /// Empty for a terminal.
    pub actions: Vec<ActionRecord>,
    /// The new U(s): max_a Q(s, a), or U(t) for a terminal.
    pub value: f64,
    /// The arg-max set (action indices).
    pub best: Vec<usize>,
}

/// Writes out the backup of `state` against `utility`.
pub fn record(model: &impl Model, state: usize, utility: &[f64]) -> BackupRecord {
    let discount = model.discount();
    if model.is_terminal(state) {
        return BackupRecord {
            state,
            discount,
            terminal: true,
            actions: Vec::new(),
            value: model.terminal_utility(state),
            best: Vec::new(),
        };
    }
    let actions: Vec<ActionRecord> = (0..model.num_actions())
        .map(|a| {
            let mut outcomes = Vec::new();
            model.for_each_outcome(state, a, &mut |o| {
                outcomes.push(OutcomeRecord {
                    next: o.next,
                    probability: o.probability,
                    reward: o.reward,
                    utility: utility[o.next],
                })
            });
            let q = outcomes
                .iter()
                .map(|o| o.probability * (o.reward + discount * o.utility))
                .sum();
            ActionRecord { action: a, outcomes, q }
        })
        .collect();
    let qs: Vec<f64> = actions.iter().map(|a| a.q).collect();
    let (value, best) = arg_max(&qs);
    BackupRecord {
        state,
        discount,
        terminal: false,
        actions,
        value,
        best,
    }
}

/// The maximum and the tie set of a list of Q values.
pub fn arg_max(qs: &[f64]) -> (f64, Vec<usize>) {
    let max = qs.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    let slack = TIE_TOLERANCE * max.abs().max(1.0);
    let best = (0..qs.len()).filter(|&a| qs[a] >= max - slack).collect();
    (max, best)
}

/// Q(s, a) for every state (`None` for terminals).
pub fn q_values(model: &impl Model, utility: &[f64]) -> Vec<Option<Vec<f64>>> {
    (0..model.num_states())
        .map(|s| {
            (!model.is_terminal(s)).then(|| (0..model.num_actions()).map(|a| model.q_value(s, a, utility)).collect())
        })
        .collect()
}

/// The greedy policy of U with its ties.
#[derive(Debug, Clone, PartialEq)]
pub struct Greedy {
    /// π(s): the first tied action, `None` for terminals.
    pub action: Vec<Option<usize>>,
    /// Every tied action of each state (empty for terminals).
    pub ties: Vec<Vec<usize>>,
}

/// π(s) = argmax_a Q(s, a) with the documented tie-break.
pub fn greedy(model: &impl Model, utility: &[f64]) -> Greedy {
    let mut action = Vec::with_capacity(model.num_states());
    let mut ties = Vec::with_capacity(model.num_states());
    let mut qs = vec![0.0; model.num_actions()];
    for s in 0..model.num_states() {
        if model.is_terminal(s) {
            action.push(None);
            ties.push(Vec::new());
            continue;
        }
        for (a, q) in qs.iter_mut().enumerate() {
            *q = model.q_value(s, a, utility);
        }
        let (_, best) = arg_max(&qs);
        action.push(best.first().copied());
        ties.push(best);
    }
    Greedy { action, ties }
}
