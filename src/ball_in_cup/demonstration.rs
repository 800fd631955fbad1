//! The built-in demonstration (placeholder while designing).

use super::maths::Vec2;
use super::physics::CupParams;
use super::primitive::{teach_in, Demonstration, MotorPrimitive};

/// Minimum-jerk step from 0 (u ≤ 0) to 1 (u ≥ 1).
pub fn smooth_step(u: f64) -> f64 {
    let u = u.clamp(0.0, 1.0);
    u * u * u * (10.0 - 15.0 * u + 6.0 * u * u)
}

/// A family of hand paths: `p` = [swing amplitude, swing frequency, swing cycles,
/// lift start, lift duration, lift height, move start, move duration, move distance].
pub fn family(p: &[f64], t: f64) -> Vec2 {
    let (a, w, cycles) = (p[0], p[1], p[2]);
    let swing_end = cycles * std::f64::consts::TAU / w;
    let x_swing = if t < swing_end { a * (w * t).sin() * (std::f64::consts::PI * t / swing_end).sin() } else { 0.0 };
    let y = p[5] * smooth_step((t - p[3]) / p[4]);
    let x = x_swing + p[8] * smooth_step((t - p[6]) / p[7]);
    Vec2::new(x, y)
}

pub fn family_demo(p: &[f64], duration: f64) -> Demonstration {
    let n = (duration * 100.0).round() as usize;
    let times: Vec<f64> = (0..=n).map(|i| i as f64 * 0.01).collect();
    let positions = times.iter().map(|&t| family(p, t)).collect();
    Demonstration::new(times, positions)
}

pub fn default_primitive(params: &CupParams) -> MotorPrimitive {
    let p = [0.1, 4.95, 1.0, 0.8, 0.3, 0.2, 1.0, 0.3, 0.1];
    teach_in(&family_demo(&p, 1.6), super::primitive::BASIS_COUNT, false, params.time_step).expect("valid")
}
