//! Model-based learning, adaptive dynamic programming (the treasure-hunt
//! notes' "Basic Reinforcement Learning Procedure"; AIMA's ADP agents):
//!
//! 1. start with a policy (here: greedy on the current estimate, or a fixed one);
//! 2. try it: run an episode;
//! 3. improve the model from the experience:
//!    `P̂(s'|s,a) = N(s,a,s') / N(s,a)`, `r̂(s,a,s')` = the mean reward seen;
//! 4. update the utilities and the policy, and repeat from 2: value iteration
//!    on the learned model after each episode, warm-started from the last U,
//!
//! ```text
//! U⁺(s) ← max_a f( Q̂(s,a), N(s,a) ),   Q̂(s,a) = Σ_{s'} P̂(s'|s,a) [r̂(s,a,s') + γ U⁺(s')]
//! f(u, n) = R⁺ if n < N_e, else u
//! ```
//!
//! so actions tried fewer than N_e times look worth R⁺ and get tried. The
//! notes write f around Σ P U⁺ inside R(s) + γ max_a f(…); here f wraps the
//! whole Q̂ so one rule serves both reward conventions (in the state
//! convention that is the notes' rule with an R⁺ that includes R(s)). An
//! untried action has Q̂ = 0 (no outcomes yet); a terminal has U(t) as
//! observed (R(t), or 0 in the transition convention). Without the
//! exploration function (ε-greedy acting) it is plain value iteration on the
//! learned model. With a fixed policy (passive ADP) step 4 evaluates it
//! instead: U(s) ← Q̂(s, π(s)) (or the mean over actions for the random policy).
//!
//! Within an episode the agent acts on argmax_a f(Q̂(s,a), N(s,a)) with the
//! counts as they stand and U⁺ from the last solve.

use super::agent::Update;
use super::env::Transition;
use super::schedule::ExplorationFunction;
use super::FixedPolicy;
use crate::gridworld::Action;
use crate::mdp::{Model, Outcome};
use crate::rng::below_u64;
use crate::solve::{Convergence, Stopping, SweepMode, ValueIteration};
use rand::RngCore;
use serde::Serialize;

/// Value iteration on the learned model stops at this max-norm change …
pub const ADP_TOLERANCE: f64 = 1e-6;
/// … or after this many sweeps.
pub const ADP_MAX_SWEEPS: usize = 10_000;

/// What one (s, a) led to.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Seen {
    pub next: usize,
    /// N(s, a, s').
    pub count: u64,
    pub reward_sum: f64,
}

/// The counts behind P̂ and r̂ (ADP's model, Dyna-Q's model).
#[derive(Debug, Clone, PartialEq)]
pub struct CountModel {
    /// N(s, a).
    counts: Vec<[u64; 4]>,
    /// `seen[s * 4 + a]`: the s' observed, in order of first sight.
    seen: Vec<Vec<Seen>>,
    /// U(t) of every terminal observed.
    terminal: Vec<Option<f64>>,
    /// The (s * 4 + a) tried at least once, in order of first try.
    tried: Vec<u32>,
}

impl CountModel {
    pub fn new(num_states: usize) -> Self {
        CountModel {
            counts: vec![[0; 4]; num_states],
            seen: vec![Vec::new(); num_states * 4],
            terminal: vec![None; num_states],
            tried: Vec::new(),
        }
    }

    pub fn num_states(&self) -> usize {
        self.counts.len()
    }
    /// N(s, a) for every state.
    pub fn counts(&self) -> &[[u64; 4]] {
        &self.counts
    }
    pub fn count(&self, s: usize, a: Action) -> u64 {
        self.counts[s][a.index()]
    }
    /// The outcomes observed for (s, a) with their counts.
    pub fn seen(&self, s: usize, a: Action) -> &[Seen] {
        &self.seen[s * 4 + a.index()]
    }
    /// The terminals observed, with U(t).
    pub fn terminal(&self, s: usize) -> Option<f64> {
        self.terminal[s]
    }
    pub(crate) fn tried(&self) -> &[u32] {
        &self.tried
    }

    /// P̂(s'|s, a) = N(s,a,s') / N(s,a) for the s' seen (empty if untried).
    pub fn p_hat(&self, s: usize, a: Action) -> Vec<(usize, f64)> {
        let n = self.count(s, a) as f64;
        self.seen(s, a).iter().map(|o| (o.next, o.count as f64 / n)).collect()
    }

    /// Counts one transition; returns (N(s,a), N(s,a,s')) after it.
    pub fn record(&mut self, tr: &Transition) -> (u64, u64) {
        let (s, a) = (tr.state, tr.action.index());
        if tr.done {
            self.terminal[tr.next] = Some(tr.terminal_reward);
        }
        if self.counts[s][a] == 0 {
            self.tried.push((s * 4 + a) as u32);
        }
        self.counts[s][a] += 1;
        let list = &mut self.seen[s * 4 + a];
        let entry = match list.iter().position(|o| o.next == tr.next) {
            Some(i) => &mut list[i],
            None => {
                list.push(Seen {
                    next: tr.next,
                    count: 0,
                    reward_sum: 0.0,
                });
                let last = list.len() - 1;
                &mut list[last]
            }
        };
        entry.count += 1;
        entry.reward_sum += tr.reward;
        (self.counts[s][a], entry.count)
    }

    /// A transition drawn from P̂(·|s, a) with the mean reward; (s, a) must
    /// have been tried.
    pub(crate) fn sample<R: RngCore + ?Sized>(&self, s: usize, a: usize, rng: &mut R) -> Transition {
        let list = &self.seen[s * 4 + a];
        let mut k = below_u64(rng, self.counts[s][a]);
        let mut pick = list[list.len() - 1];
        for o in list {
            if k < o.count {
                pick = *o;
                break;
            }
            k -= o.count;
        }
        let terminal = self.terminal[pick.next];
        Transition {
            state: s,
            action: Action::from_index(a),
            reward: pick.reward_sum / pick.count as f64,
            next: pick.next,
            done: terminal.is_some(),
            terminal_reward: terminal.unwrap_or(0.0),
        }
    }

    /// Q̂(s, a) = Σ P̂ [r̂ + γ U(s')]; 0 for an untried action.
    #[inline]
    pub fn q_hat(&self, s: usize, a: usize, discount: f64, utility: &[f64]) -> f64 {
        let n = self.counts[s][a];
        if n == 0 {
            return 0.0;
        }
        let mut sum = 0.0;
        for o in &self.seen[s * 4 + a] {
            let v = self.terminal[o.next].unwrap_or(utility[o.next]);
            sum += o.reward_sum + o.count as f64 * discount * v;
        }
        sum / n as f64
    }
}

/// How the last solve of the learned model ended.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct SolveSummary {
    pub sweeps: usize,
    pub residual: f64,
    pub convergence: Convergence,
}

/// The learned model as the solvers see it.
struct Learned<'a> {
    model: &'a CountModel,
    discount: f64,
    explore: Option<ExplorationFunction>,
    policy: Option<&'a FixedPolicy>,
}

impl Model for Learned<'_> {
    fn num_states(&self) -> usize {
        self.model.num_states()
    }
    fn num_actions(&self) -> usize {
        4
    }
    fn discount(&self) -> f64 {
        self.discount
    }
    fn is_terminal(&self, s: usize) -> bool {
        self.model.terminal[s].is_some()
    }
    fn terminal_utility(&self, s: usize) -> f64 {
        self.model.terminal[s].unwrap_or(0.0)
    }
    fn for_each_outcome(&self, s: usize, a: usize, f: &mut dyn FnMut(Outcome)) {
        let n = self.model.counts[s][a] as f64;
        for o in &self.model.seen[s * 4 + a] {
            f(Outcome {
                next: o.next,
                probability: o.count as f64 / n,
                reward: o.reward_sum / o.count as f64,
            });
        }
    }
    fn q_value(&self, s: usize, a: usize, utility: &[f64]) -> f64 {
        self.model.q_hat(s, a, self.discount, utility)
    }
    fn backup(&self, s: usize, utility: &[f64]) -> f64 {
        if let Some(u) = self.model.terminal[s] {
            return u;
        }
        let q = |a: usize| self.model.q_hat(s, a, self.discount, utility);
        match (self.policy, self.explore) {
            (Some(FixedPolicy::Deterministic(p)), _) => q(p[s].map_or(0, Action::index)),
            (Some(FixedPolicy::UniformRandom), _) => (0..4).map(q).sum::<f64>() / 4.0,
            (None, Some(f)) => (0..4)
                .map(|a| f.f(q(a), self.model.counts[s][a]))
                .fold(f64::NEG_INFINITY, crate::mdp::larger),
            (None, None) => (0..4).map(q).fold(f64::NEG_INFINITY, crate::mdp::larger),
        }
    }
}

/// The ADP learner: counts, the learned model's U (U⁺ under the
/// exploration function), and the last solve.
#[derive(Debug, Clone, PartialEq)]
pub struct AdpLearner {
    discount: f64,
    model: CountModel,
    utility: Vec<f64>,
    explore: Option<ExplorationFunction>,
    policy: Option<FixedPolicy>,
    last_solve: Option<SolveSummary>,
}

impl AdpLearner {
    /// Active ADP when `policy` is `None` (with `explore` in value iteration
    /// if given), passive evaluation of `policy` otherwise.
    pub fn new(
        num_states: usize,
        discount: f64,
        explore: Option<ExplorationFunction>,
        policy: Option<FixedPolicy>,
    ) -> Self {
        AdpLearner {
            discount,
            model: CountModel::new(num_states),
            utility: vec![0.0; num_states],
            explore,
            policy,
            last_solve: None,
        }
    }

    pub fn model(&self) -> &CountModel {
        &self.model
    }
    /// U of the last solve (U⁺ under the exploration function).
    pub fn utility(&self) -> &[f64] {
        &self.utility
    }
    pub fn last_solve(&self) -> Option<&SolveSummary> {
        self.last_solve.as_ref()
    }
    pub fn policy(&self) -> Option<&FixedPolicy> {
        self.policy.as_ref()
    }
    /// P̂(s'|s, a).
    pub fn p_hat(&self, s: usize, a: Action) -> Vec<(usize, f64)> {
        self.model.p_hat(s, a)
    }
    /// Q̂(s, a) against the current U.
    pub fn q_hat(&self, s: usize, a: usize) -> f64 {
        self.model.q_hat(s, a, self.discount, &self.utility)
    }
    /// All four Q̂(s, ·).
    pub fn q_all(&self, s: usize) -> [f64; 4] {
        [self.q_hat(s, 0), self.q_hat(s, 1), self.q_hat(s, 2), self.q_hat(s, 3)]
    }
    /// argmax_a f(Q̂(s,a), N(s,a)) (plain argmax without the exploration
    /// function), first maximum.
    pub fn act(&self, s: usize) -> usize {
        let mut q = self.q_all(s);
        if let Some(f) = self.explore {
            for (a, v) in q.iter_mut().enumerate() {
                *v = f.f(*v, self.model.counts[s][a]);
            }
        }
        super::control::first_max(&q)
    }
    /// Whether `a` in s still counts as exploring (N(s,a) < N_e).
    pub fn is_exploring(&self, s: usize, a: usize) -> bool {
        self.explore.is_some_and(|f| self.model.counts[s][a] < f.n_e)
    }

    /// Step 3: count one transition.
    pub fn observe(&mut self, tr: &Transition) -> Update {
        let (count, count_next) = self.model.record(tr);
        Update::Model {
            count,
            count_next,
            p_hat: count_next as f64 / count as f64,
        }
    }

    /// Step 4: value iteration on the learned model, from the last U.
    pub fn solve(&mut self) -> SolveSummary {
        let learned = Learned {
            model: &self.model,
            discount: self.discount,
            explore: if self.policy.is_some() { None } else { self.explore },
            policy: self.policy.as_ref(),
        };
        let mut vi = ValueIteration::from_utility(std::mem::take(&mut self.utility), SweepMode::Synchronous);
        let convergence = vi.run(
            &learned,
            &Stopping {
                tolerance: ADP_TOLERANCE,
                max_sweeps: ADP_MAX_SWEEPS,
            },
        );
        let summary = SolveSummary {
            sweeps: vi.sweeps(),
            residual: vi.residual(),
            convergence,
        };
        self.utility = vi.into_utility();
        self.last_solve = Some(summary);
        summary
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn tr(s: usize, a: Action, r: f64, next: usize, done: bool) -> Transition {
        Transition {
            state: s,
            action: a,
            reward: r,
            next,
            done,
            terminal_reward: if done { 1.0 } else { 0.0 },
        }
    }

    #[test]
    fn counts_give_p_hat_and_the_solve_uses_them() {
        // State 0 --Right--> 1 (3 times) or stays (1 time); 1 --Up--> terminal 2.
        let mut adp = AdpLearner::new(3, 0.5, None, None);
        for _ in 0..3 {
            adp.observe(&tr(0, Action::Right, -1.0, 1, false));
        }
        let u = adp.observe(&tr(0, Action::Right, -1.0, 0, false));
        assert_eq!(
            u,
            Update::Model {
                count: 4,
                count_next: 1,
                p_hat: 0.25
            }
        );
        adp.observe(&tr(1, Action::Up, 0.0, 2, true));
        assert_eq!(adp.p_hat(0, Action::Right), vec![(1, 0.75), (0, 0.25)]);
        assert!(adp.p_hat(0, Action::Up).is_empty());
        let s = adp.solve();
        assert_eq!(s.convergence, Convergence::Converged);
        // U(1) = 0 + 0.5 · 1; U(0) = max(untried 0, -1 + 0.5 (0.75 U(1) + 0.25 U(0))) = 0.
        let u = adp.utility();
        assert!((u[1] - 0.5).abs() < 1e-9 && u[0].abs() < 1e-9 && u[2] == 1.0, "{u:?}");
        assert!((adp.q_hat(0, 1) - (-1.0 + 0.5 * 0.75 * 0.5)).abs() < 1e-9);
    }

    #[test]
    fn the_exploration_function_makes_untried_actions_worth_r_plus() {
        let f = ExplorationFunction { r_plus: 5.0, n_e: 2 };
        let mut adp = AdpLearner::new(2, 0.9, Some(f), None);
        adp.observe(&tr(0, Action::Up, 0.0, 1, true));
        adp.solve();
        // Every action of state 0 has N < 2, so U⁺(0) = R⁺.
        assert_eq!(adp.utility()[0], 5.0);
        assert_eq!(adp.act(0), 0);
        adp.observe(&tr(0, Action::Up, 0.0, 1, true));
        assert!(!adp.is_exploring(0, 0) && adp.is_exploring(0, 1));
        assert_eq!(adp.act(0), 1, "Up is known now; Right still looks worth R⁺");
    }
}
