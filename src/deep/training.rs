//! The deep learners' training protocol, one definition for the command line
//! (`rl-lab cartpole train --learner dqn|reinforce-nn`, `rl-lab catch
//! train`) and the Deep RL view ([`super::lab`]).
//!
//! **Checks.** After every [`CHECK_EVERY`] training episodes (and at the
//! episode budget) the greedy policy plays evaluation episodes from starts
//! drawn from `LabRng::new(seed ^ EVALUATION_SEED_SALT)`, the same starts at
//! every check. Its score is the mean episode length (the cart-pole) or the
//! catch rate (Catch). When the first [`QUICK_EVAL`] episodes already fall
//! short of the goal the check stops there; otherwise all [`EVAL_EPISODES`]
//! decide. The goal is Gymnasium's CartPole-v1 threshold, a mean length of
//! [`BALANCED_MEAN_LENGTH`], or a catch rate of [`CATCH_GOAL`].
//!
//! **What is returned.** A deep Q-network can balance the pole mid-run and
//! then forget it (the greedy policy collapses as the replay memory fills
//! with balanced states only). So, as practitioners do (Stable-Baselines3's
//! `EvalCallback` keeps the best model), training stops at the first check
//! that meets the goal, and a run that never meets it hands back the
//! network of its best check ([`Best`]), not the last one — unless the
//! caller asks for the last ([`Keep::Last`]). Either way the result says
//! which episode the network came from.

use super::catch;
use super::dqn::Dqn;
use super::reinforce_nn::ReinforceNn;
use super::{DeepError, Environment};
use crate::cartpole::EVALUATION_SEED_SALT;
use crate::nn::Network;
use crate::rng::LabRng;
use serde::Serialize;

/// Training episodes between checks of the greedy policy.
pub const CHECK_EVERY: usize = 10;
/// Evaluation episodes of a full check, and of the quick look first.
pub const EVAL_EPISODES: usize = 100;
pub const QUICK_EVAL: usize = 10;
/// Mean evaluation length at which the cart-pole counts as balanced
/// (Gymnasium's CartPole-v1 threshold).
pub const BALANCED_MEAN_LENGTH: f64 = 475.0;
/// Catch rate at which Catch counts as solved.
pub const CATCH_GOAL: f64 = 0.9;

/// What a check found.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct CheckResult {
    /// Training episodes when it ran.
    pub episode: usize,
    /// Evaluation episodes played (10 when the quick look fell short, else 100).
    pub evaluated: usize,
    /// Mean length (cart-pole) or catch rate (Catch).
    pub score: f64,
    pub passed: bool,
}

/// The best check so far and the network it checked.
#[derive(Debug, Clone, PartialEq)]
pub struct Best {
    pub check: CheckResult,
    pub network: Network,
}

impl Best {
    /// Keeps `check` and `network` in `best` when the check scores higher
    /// than the best so far (the first of equal scores stays).
    pub fn offer(best: &mut Option<Best>, check: CheckResult, network: &Network) {
        if best.as_ref().is_none_or(|b| check.score > b.check.score) {
            *best = Some(Best {
                check,
                network: network.clone(),
            });
        }
    }
}

/// Which network a run hands back when it never meets the goal.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Keep {
    /// The network of the best check (the default).
    Best,
    /// The last network, trained on to the budget without checks.
    Last,
}

/// Why the returned network is the one it is.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Returned {
    /// The first check that met the goal.
    Solved,
    /// No check met the goal: the best-scoring check's network.
    BestCheck,
    /// The network after the last training episode.
    Last,
}

/// The network a run returned: why, and from which training episode.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct ReturnedNetwork {
    pub reason: Returned,
    /// Training episodes the network had seen.
    pub episode: usize,
    /// The check it passed or scored best in (`None` for the last network).
    pub check: Option<CheckResult>,
}

/// One training episode, as the protocol reports it.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Played {
    pub length: usize,
    /// Σ_t r_t.
    #[serde(rename = "return")]
    pub return_: f64,
}

/// A learner the protocol can train and check.
pub trait Trainee {
    /// Trains `n` more episodes; returns each one's length and return.
    fn train(&mut self, n: usize) -> Vec<Played>;
    /// Training episodes so far.
    fn episodes(&self) -> usize;
    /// The score of one greedy evaluation episode from a start drawn from
    /// `rng`: its length (cart-pole) or 1 for a catch, 0 for a miss.
    fn score_one(&self, rng: &mut LabRng) -> f64;
    fn network(&self) -> &Network;
    fn set_network(&mut self, network: Network) -> Result<(), DeepError>;
}

/// How a run is scored: by episode length (the cart-pole) or by catches.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Scoring {
    /// The mean length; `max_steps` caps an evaluation episode.
    Length { max_steps: usize },
    /// The catch rate of Catch games.
    Catches,
}

impl Scoring {
    /// The check's goal: a mean length of 475 (at most the step limit), or
    /// a catch rate of 0.9.
    pub fn goal(self) -> f64 {
        match self {
            Scoring::Length { max_steps } => BALANCED_MEAN_LENGTH.min(max_steps as f64),
            Scoring::Catches => CATCH_GOAL,
        }
    }
    fn max_steps(self) -> usize {
        match self {
            Scoring::Length { max_steps } => max_steps,
            Scoring::Catches => catch::GAME_STEPS + 1,
        }
    }
    /// The score of an evaluation episode of this `length` and `return_`.
    pub fn score(self, length: usize, return_: f64) -> f64 {
        match self {
            Scoring::Length { .. } => length as f64,
            Scoring::Catches => f64::from(u8::from(return_ > 0.0)),
        }
    }
}

impl<T: Trainee + ?Sized> Trainee for Box<T> {
    fn train(&mut self, n: usize) -> Vec<Played> {
        (**self).train(n)
    }
    fn episodes(&self) -> usize {
        (**self).episodes()
    }
    fn score_one(&self, rng: &mut LabRng) -> f64 {
        (**self).score_one(rng)
    }
    fn network(&self) -> &Network {
        (**self).network()
    }
    fn set_network(&mut self, network: Network) -> Result<(), DeepError> {
        (**self).set_network(network)
    }
}

/// A deep learner with its scoring is a [`Trainee`]: DQN and REINFORCE
/// with a network have the same training, rollout and network calls.
macro_rules! trainee_for {
    ($($learner:ident),*) => {$(
        impl<E: Environment + Clone> Trainee for ($learner<E>, Scoring) {
            fn train(&mut self, n: usize) -> Vec<Played> {
                self.0
                    .train_episodes(n)
                    .iter()
                    .map(|e| Played {
                        length: e.length,
                        return_: e.return_,
                    })
                    .collect()
            }
            fn episodes(&self) -> usize {
                self.0.episodes().len()
            }
            fn score_one(&self, rng: &mut LabRng) -> f64 {
                let r = self.0.greedy_rollout(rng, self.1.max_steps());
                self.1.score(r.actions.len(), r.total_reward())
            }
            fn network(&self) -> &Network {
                self.0.network()
            }
            fn set_network(&mut self, network: Network) -> Result<(), DeepError> {
                self.0.set_network(network)
            }
        }
    )*};
}

trainee_for!(Dqn, ReinforceNn);

/// One check of the greedy policy after `episode` training episodes: the
/// quick look, then (if it reaches `goal`) all [`EVAL_EPISODES`].
pub fn check(trainee: &impl Trainee, seed: u64, goal: f64) -> CheckResult {
    let mut rng = LabRng::new(seed ^ EVALUATION_SEED_SALT);
    let mut scores = Vec::with_capacity(EVAL_EPISODES);
    loop {
        scores.push(trainee.score_one(&mut rng));
        let k = scores.len();
        let mean = scores.iter().sum::<f64>() / k as f64;
        if (k == QUICK_EVAL && mean < goal) || k >= EVAL_EPISODES {
            return CheckResult {
                episode: trainee.episodes(),
                evaluated: k,
                score: mean,
                passed: k >= EVAL_EPISODES && mean >= goal,
            };
        }
    }
}

/// Where a run is, told to the caller after every chunk of training.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Progress {
    pub episodes: usize,
    pub budget: usize,
    pub last_check: Option<CheckResult>,
    pub best: Option<CheckResult>,
}

/// What a run of [`train_checked`] did.
#[derive(Debug, Clone, PartialEq)]
pub struct TrainedRun {
    /// Every training episode.
    pub played: Vec<Played>,
    /// Every check, in order.
    pub checks: Vec<CheckResult>,
    pub returned: ReturnedNetwork,
    /// Stopped by the caller (`go_on` returned false) before the budget.
    pub interrupted: bool,
}

/// Trains `trainee` for at most `budget` episodes by the protocol above and
/// leaves in it the network the protocol returns. `go_on` hears the
/// progress after every chunk of [`CHECK_EVERY`] episodes and stops the run
/// by returning false (the run then returns as at the budget: the best
/// check's network, or the last one).
pub fn train_checked(
    trainee: &mut impl Trainee,
    budget: usize,
    seed: u64,
    scoring: Scoring,
    keep: Keep,
    mut go_on: impl FnMut(&Progress) -> bool,
) -> Result<TrainedRun, DeepError> {
    let goal = scoring.goal();
    let mut played = Vec::with_capacity(budget.min(100_000));
    let mut checks: Vec<CheckResult> = Vec::new();
    let mut best: Option<Best> = None;
    let mut interrupted = false;
    while played.len() < budget {
        let chunk = CHECK_EVERY.min(budget - played.len());
        played.extend(trainee.train(chunk));
        if keep == Keep::Best {
            let c = check(trainee, seed, goal);
            checks.push(c);
            Best::offer(&mut best, c, trainee.network());
            if c.passed {
                return Ok(TrainedRun {
                    played,
                    checks,
                    returned: ReturnedNetwork {
                        reason: Returned::Solved,
                        episode: c.episode,
                        check: Some(c),
                    },
                    interrupted: false,
                });
            }
        }
        let progress = Progress {
            episodes: played.len(),
            budget,
            last_check: checks.last().copied(),
            best: best.as_ref().map(|b| b.check),
        };
        if !go_on(&progress) {
            interrupted = played.len() < budget;
            break;
        }
    }
    let returned = match best {
        Some(b) if keep == Keep::Best => {
            let r = ReturnedNetwork {
                reason: Returned::BestCheck,
                episode: b.check.episode,
                check: Some(b.check),
            };
            trainee.set_network(b.network)?;
            r
        }
        _ => ReturnedNetwork {
            reason: Returned::Last,
            episode: trainee.episodes(),
            check: None,
        },
    };
    Ok(TrainedRun {
        played,
        checks,
        returned,
        interrupted,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::deep::{Catch, DqnConfig};

    /// A trainee whose checks score a fixed sequence (to test the protocol
    /// without training).
    struct Scripted {
        episodes: usize,
        /// The score every evaluation episode of check i gets.
        scores: Vec<f64>,
        networks: Vec<Network>,
        current: Network,
    }

    impl Trainee for Scripted {
        fn train(&mut self, n: usize) -> Vec<Played> {
            self.episodes += n;
            let i = (self.episodes / CHECK_EVERY)
                .saturating_sub(1)
                .min(self.networks.len() - 1);
            self.current = self.networks[i].clone();
            let one = Played {
                length: 1,
                return_: 1.0,
            };
            vec![one; n]
        }
        fn episodes(&self) -> usize {
            self.episodes
        }
        fn score_one(&self, _: &mut LabRng) -> f64 {
            let i = (self.episodes / CHECK_EVERY)
                .saturating_sub(1)
                .min(self.scores.len() - 1);
            self.scores[i]
        }
        fn network(&self) -> &Network {
            &self.current
        }
        fn set_network(&mut self, network: Network) -> Result<(), DeepError> {
            self.current = network;
            Ok(())
        }
    }

    fn scripted(scores: &[f64]) -> Scripted {
        use crate::nn::Activation;
        let networks = (0..scores.len())
            .map(|i| {
                Network::new(
                    &[1, 1],
                    Activation::Identity,
                    Activation::Identity,
                    &mut LabRng::new(i as u64),
                )
                .unwrap()
            })
            .collect::<Vec<_>>();
        Scripted {
            episodes: 0,
            scores: scores.to_vec(),
            current: networks[0].clone(),
            networks,
        }
    }

    #[test]
    fn a_run_that_forgets_returns_the_network_of_its_best_check_and_says_which() {
        // Scores of the checks at 10, 20, 30, 40: best at 20, then collapse.
        let mut t = scripted(&[100.0, 400.0, 30.0, 20.0]);
        let scoring = Scoring::Length { max_steps: 500 };
        let out = train_checked(&mut t, 40, 0, scoring, Keep::Best, |_| true).unwrap();
        assert_eq!(out.returned.reason, Returned::BestCheck);
        assert_eq!(out.returned.episode, 20);
        assert_eq!(out.returned.check.unwrap().score, 400.0);
        assert!(t.current == t.networks[1], "the network of the check at episode 20");
        assert_eq!(out.checks.len(), 4);
        // Keep::Last trains to the budget without checks and keeps the last.
        let mut t = scripted(&[100.0, 400.0, 30.0, 20.0]);
        let out = train_checked(&mut t, 40, 0, scoring, Keep::Last, |_| true).unwrap();
        assert_eq!(out.returned.reason, Returned::Last);
        assert!(out.checks.is_empty());
        assert!(t.current == t.networks[3]);
    }

    #[test]
    fn a_run_stops_at_the_first_check_that_meets_the_goal() {
        let mut t = scripted(&[100.0, 480.0, 500.0]);
        let out = train_checked(&mut t, 1000, 0, Scoring::Length { max_steps: 500 }, Keep::Best, |_| {
            true
        })
        .unwrap();
        assert_eq!(out.returned.reason, Returned::Solved);
        assert_eq!(out.returned.episode, 20);
        assert_eq!(out.played.len(), 20);
        // A quick look that falls short plays 10 episodes; a pass plays 100.
        assert_eq!(out.checks[0].evaluated, QUICK_EVAL);
        assert_eq!(out.checks[1].evaluated, EVAL_EPISODES);
    }

    #[test]
    fn an_interrupted_run_returns_its_best_so_far_and_says_it_was_interrupted() {
        let mut t = scripted(&[100.0, 300.0, 30.0, 20.0]);
        let mut calls = 0;
        let out = train_checked(&mut t, 40, 0, Scoring::Length { max_steps: 500 }, Keep::Best, |_| {
            calls += 1;
            calls < 3
        })
        .unwrap();
        assert!(out.interrupted);
        assert_eq!(out.played.len(), 30);
        assert_eq!(out.returned.episode, 20);
    }

    #[test]
    fn the_protocol_on_a_real_learner_equals_its_checks_played_directly() {
        let config = DqnConfig {
            seed: 5,
            learning_starts: 50,
            network: crate::deep::Architecture {
                hidden: vec![8],
                ..DqnConfig::catch().network
            },
            ..DqnConfig::catch()
        };
        let mut t = (Dqn::new(Catch::new(), config.clone()).unwrap(), Scoring::Catches);
        let out = train_checked(&mut t, 20, 5, Scoring::Catches, Keep::Best, |_| true).unwrap();
        // The same learner trained directly gives the same last check.
        let mut direct = Dqn::new(Catch::new(), config).unwrap();
        direct.train_episodes(20);
        let mut rng = LabRng::new(5 ^ EVALUATION_SEED_SALT);
        let quick: f64 = direct
            .evaluate(QUICK_EVAL, &mut rng, catch::GAME_STEPS + 1)
            .iter()
            .map(|e| f64::from(u8::from(e.return_ > 0.0)))
            .sum::<f64>()
            / QUICK_EVAL as f64;
        let last = *out.checks.last().unwrap();
        assert_eq!(last.episode, 20);
        if last.evaluated == QUICK_EVAL {
            assert_eq!(last.score, quick);
        }
    }
}
