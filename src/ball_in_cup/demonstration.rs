//! The built-in demonstration, the default starting policy: a recorded swing
//! that brings the ball up over the rim but does not catch it.
//!
//! The hand (the cup's bottom, starting at the origin) does three things,
//! each a smooth curve:
//!
//! ```text
//! x(t) = A sin(ω t) sin(π t / T_s)              for t < T_s = n · 2π/ω   (the swing)
//!      + D s((t − t_d) / d_d)                                            (the shift)
//! y(t) = Δy s((t − t_l) / d_l)                                           (the pull up)
//! s(u) = 10u³ − 15u⁴ + 6u⁵ on [0, 1] (0 before, 1 after): a minimum-jerk step
//! ```
//!
//! With A = 20 cm, ω = 6.2 rad/s (a little above the hanging ball's
//! √(g/L) = 4.95 rad/s) and n = 1.5 back-and-forth cycles the ball swings
//! higher and higher; the pull up of Δy = 35 cm from t_l = 0.8 s (in 0.22 s)
//! throws it over the hand, and the shift of D = −20 cm from t_d = 0.85 s
//! (in 0.35 s) carries the cup towards where it comes down — but too far: the
//! ball passes the rim line about 17 cm to the left of the rim's middle,
//! r(t_c) ≈ 0.05. (The shift that catches is about −15 cm; learning has to
//! find that, and the timing, from rollouts.)
//!
//! The demonstration is "recorded" at 100 Hz for τ = 1.6 s and turned into
//! the primitive by [`teach_in`] with K = 10 basis functions per axis, exactly
//! as a student's mouse drag is. The sines are the portable
//! [`crate::cartpole::trig::sin`], so θ_0 is the same on every platform.

use super::maths::Vec2;
use super::physics::CupParams;
use super::primitive::{teach_in, Demonstration, MotorPrimitive, BASIS_COUNT};
use crate::cartpole::trig::sin;
use serde::{Deserialize, Serialize};
use std::f64::consts::{PI, TAU};

/// The recording's sample rate (Hz).
pub const SAMPLE_RATE: f64 = 100.0;
/// τ of the demonstration (s).
pub const DURATION: f64 = 1.6;

/// The minimum-jerk step s(u): 0 for u ≤ 0, 1 for u ≥ 1.
pub fn smooth_step(u: f64) -> f64 {
    let u = u.clamp(0.0, 1.0);
    u * u * u * (10.0 + u * (-15.0 + 6.0 * u))
}

/// The swing's numbers (m, s, rad/s); `Default` is the built-in demonstration.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct SwingDemonstration {
    /// A (m).
    pub swing_amplitude: f64,
    /// ω (rad/s).
    pub swing_frequency: f64,
    /// n, back-and-forth cycles.
    pub swing_cycles: f64,
    /// t_l (s).
    pub lift_start: f64,
    /// d_l (s).
    pub lift_duration: f64,
    /// Δy (m).
    pub lift_height: f64,
    /// t_d (s).
    pub shift_start: f64,
    /// d_d (s).
    pub shift_duration: f64,
    /// D (m).
    pub shift: f64,
    /// τ (s).
    pub duration: f64,
}

impl Default for SwingDemonstration {
    fn default() -> Self {
        SwingDemonstration {
            swing_amplitude: 0.2,
            swing_frequency: 6.2,
            swing_cycles: 1.5,
            lift_start: 0.8,
            lift_duration: 0.22,
            lift_height: 0.35,
            shift_start: 0.85,
            shift_duration: 0.35,
            shift: -0.2,
            duration: DURATION,
        }
    }
}

impl SwingDemonstration {
    /// The hand's position at t.
    pub fn position(&self, t: f64) -> Vec2 {
        let swing_end = self.swing_cycles * TAU / self.swing_frequency;
        let swing = if t < swing_end {
            self.swing_amplitude * sin(self.swing_frequency * t) * sin(PI * t / swing_end)
        } else {
            0.0
        };
        Vec2::new(
            swing + self.shift * smooth_step((t - self.shift_start) / self.shift_duration),
            self.lift_height * smooth_step((t - self.lift_start) / self.lift_duration),
        )
    }

    /// The recording: samples at 100 Hz from 0 to τ.
    pub fn record(&self) -> Demonstration {
        let n = (self.duration * SAMPLE_RATE).round() as usize;
        let times: Vec<f64> = (0..=n).map(|i| i as f64 / SAMPLE_RATE).collect();
        let positions = times.iter().map(|&t| self.position(t)).collect();
        Demonstration::new(times, positions)
    }
}

/// The default starting policy: the built-in demonstration taught in with
/// K = 10 basis functions per axis (goal not learned).
pub fn default_primitive(params: &CupParams) -> MotorPrimitive {
    // The recording is valid (2+ increasing samples over 1.6 s) and
    // τ_s ≤ 0.01 s ≤ τ / 10 for any valid `params`.
    teach_in(
        &SwingDemonstration::default().record(),
        BASIS_COUNT,
        false,
        params.time_step,
    )
    .expect("the built-in demonstration fits")
}
