//! The ball-in-a-cup reward of the robot-learning notes (Kober & Peters):
//!
//! ```text
//! r(t_c) = exp(−α (x_c − x_b)² − α (y_c − y_b)²)
//! r(t)   = 0 otherwise
//! ```
//!
//! where t_c is the moment the ball crosses the cup's rim *downward*, (x_c, y_c)
//! the cup's position — here the middle of the rim — and (x_b, y_b) the
//! ball's centre. Only the **first** downward crossing counts, so the return
//! of a rollout is J = r(t_c), or 0 if the ball never comes down past the rim
//! line. "Downward" is relative to the cup: the ball's height above the rim
//! line, y_b − y_c, goes from > 0 at step k − 1 to ≤ 0 at step k, and t_c = t_k
//! (the positions are those of step k, no interpolation, so the numbers shown
//! are those of a drawn frame).
//!
//! In the notes' 3-D robot task x and y are both horizontal. In this vertical
//! plane x is horizontal and y is the height, and at t_c the ball is at the
//! rim's height up to one step's fall, so the second term is nearly 0 (it is
//! kept, with the numbers, so the formula reads as in the notes): the reward
//! is how far from the rim's middle the ball passes the rim line.
//!
//! The ball is **caught** when at t_c its centre is between the cup's inner
//! walls, |x_b − x_c| < r_in: it is then inside, below the rim, moving down
//! (the walls' contacts keep it in). With the default α = 100 m⁻² and
//! r_in = 5.5 cm, a catch scores at least exp(−0.3) ≈ 0.74.
//!
//! **Shaping** (off by default): J = r(t_c) + β exp(−α d²), with d the
//! closest the ball came to the rim's middle before t_c (or in the whole
//! rollout if it never crossed). With β > 0 a rollout that never brings the
//! ball over the rim still scores how near it came; β = 0 is the notes'
//! reward exactly.

use super::maths::{exp, Vec2};
use super::physics::{check, CupParamsError};
use serde::{Deserialize, Serialize};

/// α (m⁻²): a ball passing the rim line 10 cm from the middle scores e⁻¹.
pub const ALPHA: f64 = 100.0;
/// β, the shaping term's weight: 0, the notes' reward.
pub const SHAPING: f64 = 0.0;

/// The reward's parameters.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct CatchReward {
    /// α (m⁻²), in (0, 10⁶].
    pub alpha: f64,
    /// β, in [0, 1].
    pub shaping: f64,
}

impl Default for CatchReward {
    fn default() -> Self {
        CatchReward {
            alpha: ALPHA,
            shaping: SHAPING,
        }
    }
}

impl CatchReward {
    pub fn validate(&self) -> Result<(), CupParamsError> {
        check::<CupParamsError>("alpha", self.alpha, true, 0.0, 1e6, "(0, 1e6] m⁻²")?;
        check::<CupParamsError>("shaping", self.shaping, false, 0.0, 1.0, "[0, 1]")?;
        Ok(())
    }

    /// r = exp(−α (x_c − x_b)² − α (y_c − y_b)²).
    pub fn at(&self, cup: Vec2, ball: Vec2) -> f64 {
        let (dx, dy) = (cup.x - ball.x, cup.y - ball.y);
        exp(-self.alpha * dx * dx - self.alpha * dy * dy)
    }

    /// The shaping bonus β exp(−α d²) for a closest approach d (m).
    pub fn shaping_bonus(&self, closest: f64) -> f64 {
        if self.shaping == 0.0 {
            0.0
        } else {
            self.shaping * exp(-self.alpha * closest * closest)
        }
    }
}

/// The numbers at t_c, for showing the formula with them.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Crossing {
    /// t_c (s).
    pub time: f64,
    /// The simulation step k of t_c.
    pub step: usize,
    /// (x_c, y_c), the rim's middle (m).
    pub cup: Vec2,
    /// (x_b, y_b), the ball's centre (m).
    pub ball: Vec2,
    /// α (m⁻²).
    pub alpha: f64,
    /// r(t_c).
    pub reward: f64,
    /// |x_b − x_c| < r_in.
    pub caught: bool,
}

impl Crossing {
    /// The formula with the numbers, e.g.
    /// `r(t_c = 1.484 s) = exp(−100·((−0.1998) − (−0.3727))² − 100·(0.4482 − 0.4481)²) = 0.0503`.
    pub fn formula(&self) -> String {
        // Negative numbers in parentheses, with a real minus sign.
        let n = |v: f64| {
            if v < 0.0 {
                format!("(−{:.4})", -v)
            } else {
                format!("{v:.4}")
            }
        };
        format!(
            "r(t_c = {:.3} s) = exp(−{}·({} − {})² − {}·({} − {})²) = {:.4}",
            self.time,
            self.alpha,
            n(self.cup.x),
            n(self.ball.x),
            self.alpha,
            n(self.cup.y),
            n(self.ball.y),
            self.reward
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reward_at_known_positions() {
        let r = CatchReward::default();
        assert_eq!(r.at(Vec2::new(0.3, 0.2), Vec2::new(0.3, 0.2)), 1.0);
        // 10 cm off horizontally at α = 100: e^-1.
        let e1 = r.at(Vec2::new(0.0, 0.0), Vec2::new(0.1, 0.0));
        assert!((e1 - (-1.0f64).exp()).abs() < 1e-15);
        // 3 cm and 4 cm: α·0.0025 = 0.25.
        let q = r.at(Vec2::new(0.0, 0.0), Vec2::new(0.03, -0.04));
        assert!((q - (-0.25f64).exp()).abs() < 1e-15);
        assert_eq!(r.shaping_bonus(0.0), 0.0);
    }
}
