//! The learning task: the toy ([`CupParams`]), the reward ([`CatchReward`])
//! and a motor primitive's shape, so that a parameter vector θ gives one
//! deterministic rollout and its return J(θ) = r(t_c).
//!
//! A rollout starts with the hand at the primitive's start, at rest, and the
//! ball hanging still under it; each step the primitive's acceleration
//! (clipped to a_max) drives the hand and [`physics::step`] moves the ball.
//! [`BallInCup::evaluate`] stops at t_c, since nothing after it changes the
//! return (what the learners call, about 0.1 ms); [`BallInCup::simulate`] runs the whole
//! duration T and records the trajectory for drawing.

use super::maths::Vec2;
use super::physics::{self, CupParams, CupParamsError, CupState};
use super::primitive::{BasisCurves, HandTrajectory, MotorPrimitive, PrimitiveBasis, PrimitiveError, PrimitiveShape};
use super::reward::{CatchReward, Crossing};
use serde::{Deserialize, Serialize};
use thiserror::Error;

/// Why a task could not be built or a θ not run.
#[derive(Debug, Error, Clone, PartialEq)]
pub enum TaskError {
    Params(#[from] CupParamsError),
    Primitive(#[from] PrimitiveError),
}

impl crate::i18n::Localize for TaskError {
    fn text(&self) -> crate::i18n::Text {
        use crate::i18n::Text;
        match self {
            TaskError::Params(e) => Text::new("error-task-params").arg("error", e.text()),
            TaskError::Primitive(e) => Text::new("error-task-primitive").arg("error", e.text()),
        }
    }
}

crate::english_display!(TaskError);

/// What a rollout scored.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Trial {
    /// J = r(t_c) (+ the shaping bonus when β > 0).
    pub reward: f64,
    /// The ball came down through the opening at t_c.
    pub caught: bool,
    /// The first downward crossing of the rim line, if any.
    pub crossing: Option<Crossing>,
    /// The closest the ball came to the rim's middle before t_c (m).
    pub closest: f64,
}

impl Trial {
    /// t_c (s), if the ball crossed.
    pub fn crossing_time(&self) -> Option<f64> {
        self.crossing.map(|c| c.time)
    }
}

/// A whole rollout for drawing: every `stride`-th state from t = 0 to T.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct TrialTrace {
    pub trial: Trial,
    /// τ_s × stride (s).
    pub sample_interval: f64,
    pub times: Vec<f64>,
    /// The hand = the middle of the cup's bottom (m).
    pub hand: Vec<Vec2>,
    /// The ball's centre (m).
    pub ball: Vec<Vec2>,
    /// The string was taut at that sample.
    pub taut: Vec<bool>,
    /// Times (s) at which the string snapped taut, with the impulse (N·s).
    pub snaps: Vec<(f64, f64)>,
    /// The ball's energy ½ m |v|² + m g y at each sample (J).
    pub ball_energy: Vec<f64>,
}

/// The task: validated parameters and the primitive's precomputed basis.
#[derive(Debug, Clone, PartialEq)]
pub struct BallInCup {
    params: CupParams,
    reward: CatchReward,
    basis: PrimitiveBasis,
    /// The starting policy; its goal is used when the goal is not part of θ.
    initial: MotorPrimitive,
}

impl BallInCup {
    /// The task with `params` and `reward`, learning the parameters of
    /// `initial`'s shape from θ_0 = `initial.theta()`.
    pub fn new(params: CupParams, reward: CatchReward, initial: MotorPrimitive) -> Result<BallInCup, TaskError> {
        params.validate()?;
        reward.validate()?;
        initial.validate()?;
        let basis = PrimitiveBasis::for_rollout(initial.shape, &params)?;
        Ok(BallInCup {
            params,
            reward,
            basis,
            initial,
        })
    }

    /// The default task: default toy and reward, the built-in demonstration
    /// as the starting policy ([`super::demonstration::default_primitive`]).
    pub fn standard() -> BallInCup {
        let params = CupParams::default();
        // The defaults are valid (checked by the tests).
        BallInCup::new(
            params,
            CatchReward::default(),
            super::demonstration::default_primitive(&params),
        )
        .expect("the default task is valid")
    }

    pub fn params(&self) -> &CupParams {
        &self.params
    }
    pub fn reward(&self) -> &CatchReward {
        &self.reward
    }
    pub fn shape(&self) -> &PrimitiveShape {
        &self.basis.shape
    }
    pub fn basis(&self) -> &PrimitiveBasis {
        &self.basis
    }
    pub fn initial_primitive(&self) -> &MotorPrimitive {
        &self.initial
    }
    /// θ_0, the starting policy's parameters.
    pub fn initial_theta(&self) -> Vec<f64> {
        self.initial.theta()
    }
    /// The number of policy parameters.
    pub fn dimension(&self) -> usize {
        self.basis.shape.theta_len()
    }

    /// The primitive of θ (checked).
    pub fn primitive(&self, theta: &[f64]) -> Result<MotorPrimitive, TaskError> {
        Ok(MotorPrimitive::from_theta(self.basis.shape, theta, self.initial.goal)?)
    }

    /// J(θ) and the numbers at t_c; stops at t_c.
    pub fn evaluate(&self, theta: &[f64]) -> Result<Trial, TaskError> {
        let p = self.primitive(theta)?;
        Ok(self.run(&p, None))
    }

    /// The whole rollout of θ, every `stride`-th step recorded.
    pub fn simulate(&self, theta: &[f64], stride: usize) -> Result<TrialTrace, TaskError> {
        let p = self.primitive(theta)?;
        let stride = stride.max(1);
        let mut trace = TrialTrace {
            trial: Trial {
                reward: 0.0,
                caught: false,
                crossing: None,
                closest: f64::INFINITY,
            },
            sample_interval: self.params.time_step * stride as f64,
            times: Vec::new(),
            hand: Vec::new(),
            ball: Vec::new(),
            taut: Vec::new(),
            snaps: Vec::new(),
            ball_energy: Vec::new(),
        };
        let trial = self.run(&p, Some((&mut trace, stride)));
        trace.trial = trial;
        Ok(trace)
    }

    /// J for a θ the learners made: like [`BallInCup::evaluate`], but a θ that
    /// fails the checks (a weight beyond ±10⁶, say) scores 0 instead of
    /// failing, as a robot's safety stop would.
    pub fn score(&self, theta: &[f64]) -> Trial {
        match self.evaluate(theta) {
            Ok(t) => t,
            Err(_) => Trial {
                reward: 0.0,
                caught: false,
                crossing: None,
                closest: f64::INFINITY,
            },
        }
    }

    /// The hand path θ produces (clipped as in a rollout), every `stride`-th step.
    pub fn hand_trajectory(&self, theta: &[f64], stride: usize) -> Result<HandTrajectory, TaskError> {
        let p = self.primitive(theta)?;
        Ok(self.basis.hand_trajectory(&self.params, &p, stride))
    }

    /// The basis functions over the rollout's time, every `stride`-th step.
    pub fn basis_curves(&self, stride: usize) -> BasisCurves {
        self.basis.curves(stride)
    }

    /// The rollout; with a trace, records every `stride`-th step and runs to
    /// T, otherwise stops at t_c.
    fn run(&self, primitive: &MotorPrimitive, mut trace: Option<(&mut TrialTrace, usize)>) -> Trial {
        let p = &self.params;
        let mut s: CupState = p.hanging_start(primitive.shape.start);
        let mut height = s.ball.y - p.rim_centre(s.hand).y;
        let mut closest = (s.ball - p.rim_centre(s.hand)).norm();
        let mut crossing: Option<Crossing> = None;
        let steps = self.basis.steps;
        let record = |t: &mut TrialTrace, s: &CupState| {
            t.times.push(s.time);
            t.hand.push(s.hand);
            t.ball.push(s.ball);
            t.taut.push(s.taut);
            t.ball_energy.push(p.ball_energy(s));
        };
        if let Some((t, _)) = trace.as_mut() {
            record(t, &s);
        }
        for k in 0..steps {
            let a = self.basis.hand_acceleration(p, primitive, k, s.hand, s.hand_velocity);
            let report = physics::step(p, &mut s, a);
            let cup = p.rim_centre(s.hand);
            let new_height = s.ball.y - cup.y;
            if crossing.is_none() {
                closest = closest.min((s.ball - cup).norm());
                if height > 0.0 && new_height <= 0.0 {
                    let reward = self.reward.at(cup, s.ball);
                    crossing = Some(Crossing {
                        time: s.time,
                        step: k + 1,
                        cup,
                        ball: s.ball,
                        alpha: self.reward.alpha,
                        reward,
                        caught: (s.ball.x - cup.x).abs() < p.cup_inner_radius,
                    });
                }
            }
            height = new_height;
            match trace.as_mut() {
                Some((t, stride)) => {
                    if report.snapped {
                        t.snaps.push((s.time, report.string_impulse));
                    }
                    if (k + 1) % *stride == 0 || k + 1 == steps {
                        record(t, &s);
                    }
                }
                None => {
                    if crossing.is_some() {
                        break;
                    }
                }
            }
        }
        let base = crossing.map_or(0.0, |c| c.reward);
        Trial {
            reward: base + self.reward.shaping_bonus(closest),
            caught: crossing.is_some_and(|c| c.caught),
            crossing,
            closest,
        }
    }
}
