//! The ball-in-a-cup toy in the vertical plane: a cup carried by a hand, a
//! ball on a string tied to the cup's bottom.
//!
//! **Geometry** (cup frame, origin at the hand = the middle of the cup's
//! bottom, x to the right, y up; the cup does not tilt). The cup is a U of
//! three walls of thickness w: the bottom from (−R, 0) to (R, 0) and the two
//! side walls from (±R, 0) up to the rim (±R, H), where R = r_in + w/2 is the
//! radius to the walls' middle, r_in the opening's inner half-width and H the
//! depth. Each wall is a capsule (a segment thickened by w/2, so the rim's top
//! is rounded): the ball, of radius r_b, touches a wall when its centre is
//! closer than r_b + w/2 to the segment. The string, of length L, is tied at
//! the origin (it passes through the bottom; the string itself never collides
//! with anything). The rim line is y = H; its middle (0, H) is the cup
//! position (x_c, y_c) of the reward.
//!
//! **Hand.** The hand is position-controlled (a robot arm's stiff controller,
//! or a student's mouse): its acceleration a_h is whatever the motor
//! primitive asks, clipped to |a_h,x|, |a_h,y| ≤ a_max, and the ball's pull on
//! it is ignored (the cup's mass does not enter). Over one step of τ_s the
//! acceleration is constant: h ← h + ḣ τ_s + ½ a_h τ_s², ḣ ← ḣ + a_h τ_s.
//!
//! **Ball and string.** The ball is a point mass m (with radius r_b for
//! contacts) under gravity g = (0, −g); the string is inextensible and can
//! only pull: |b − h| ≤ L. One step is RATTLE (Andersen 1983), velocity
//! Verlet with the constraint solved exactly, which is symplectic and
//! time-reversible, so the energy of a taut pendulum under a still hand
//! oscillates by O(τ_s²) instead of drifting:
//!
//! ```text
//! b* = b + τ_s v + ½ τ_s² g                       (free flight, exact parabola)
//! if |b* − h'| ≤ L:  b' = b*,  v' = v + τ_s g    (slack)
//! else:              b' = b* − c n,  |b' − h'| = L,  n = (b − h)/|b − h|  (taut: c ≥ 0)
//!                    v̂  = v + τ_s g − (c/τ_s) n
//!                    u  = (v̂ − ḣ')·n',  n' = (b' − h')/L
//!                    v' = v̂ − max(u, 0) n'        (no outward speed relative to the hand)
//! ```
//!
//! The string pulls only (c ≥ 0, and u is removed only when outward), so it
//! goes slack by itself when the tension would turn negative. When it
//! **snaps taut** after free flight, the same two corrections remove the
//! ball's outward speed relative to the hand in one step: an inelastic jerk
//! with impulse m (c/τ_s + u) ([`StepReport::string_impulse`]), which takes
//! kinetic energy out as a real string's jerk does.
//!
//! **Contacts** (after the string step, in the cup's frame): a ball closer
//! than r_b + w/2 to a wall is pushed out along the normal n, and if it moves
//! into the wall, relative to the cup, its normal speed is reversed and
//! scaled by the restitution e and its tangential speed scaled by (1 − μ):
//! v_rel ← (1 − μ) v_t − e v_n n. So a ball that comes down through the
//! opening lands on the bottom and stays (e < 1), and one that hits the
//! outside or the rim bounces off and falls (it hangs on the string).
//!
//! The step τ_s = 1 ms keeps the relative motion per step (at most a few
//! millimetres at the speeds of a swing) well below r_b + w/2, so no contact
//! is skipped.

use super::maths::Vec2;
use serde::{Deserialize, Serialize};
use thiserror::Error;

/// g in m/s² (standard gravity).
pub const GRAVITY: f64 = 9.81;
/// L, the string's length in m: 40 cm, as on Kober & Peters' (2009) robot
/// ball-in-a-cup.
pub const STRING_LENGTH: f64 = 0.40;
/// r_b, the ball's radius in m (a 3.6 cm wooden ball of the toy).
pub const BALL_RADIUS: f64 = 0.018;
/// m, the ball's mass in kg (a 3.6 cm beech ball weighs about 18 g).
pub const BALL_MASS: f64 = 0.018;
/// r_in, the inner half-width of the cup's opening in m (an 11 cm cup).
pub const CUP_INNER_RADIUS: f64 = 0.055;
/// H, the cup's depth from the bottom to the rim in m.
pub const CUP_DEPTH: f64 = 0.10;
/// w, the cup's wall thickness in m.
pub const CUP_WALL: f64 = 0.004;
/// e, the ball's restitution on the cup (a wooden ball on a plastic cup).
pub const RESTITUTION: f64 = 0.3;
/// μ, the fraction of the tangential speed relative to the cup lost in a contact.
pub const CONTACT_FRICTION: f64 = 0.2;
/// τ_s, the simulation's time step in s.
pub const TIME_STEP: f64 = 0.001;
/// T, the length of a rollout in s.
pub const DURATION: f64 = 2.0;
/// a_max, the hand's acceleration limit per axis in m/s² (a brisk human or
/// robot wrist: about 3 g).
pub const MAX_HAND_ACCELERATION: f64 = 30.0;

/// Upper bounds that keep an edited parameter set physically sane.
pub const MAX_GRAVITY: f64 = 100.0;
pub const MAX_LENGTH: f64 = 5.0;
pub const MAX_MASS: f64 = 10.0;
pub const MAX_TIME_STEP: f64 = 0.01;
pub const MAX_DURATION: f64 = 20.0;
pub const MAX_ACCELERATION: f64 = 1000.0;
/// A rollout has at most this many steps (T / τ_s).
pub const MAX_ROLLOUT_STEPS: usize = 200_000;

/// Every physical parameter of the toy and of a rollout. `Default` is the
/// constants above.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct CupParams {
    /// g (m/s²), in [0, 100].
    pub gravity: f64,
    /// L (m), in (0, 5]; longer than the cup is deep plus the ball's diameter,
    /// so the hanging ball is clear of the cup.
    pub string_length: f64,
    /// r_b (m), in (0, r_in): the ball fits through the opening.
    pub ball_radius: f64,
    /// m (kg), in (0, 10]: only energies and impulses depend on it.
    pub ball_mass: f64,
    /// r_in (m), in (r_b, 1].
    pub cup_inner_radius: f64,
    /// H (m), in (0, 1].
    pub cup_depth: f64,
    /// w (m), in (0, 0.1].
    pub cup_wall: f64,
    /// e, in [0, 1].
    pub restitution: f64,
    /// μ, in [0, 1].
    pub contact_friction: f64,
    /// τ_s (s), in (0, 0.01].
    pub time_step: f64,
    /// T (s), in (0, 20], at most 200 000 steps.
    pub duration: f64,
    /// a_max (m/s²), in (0, 1000].
    pub max_hand_acceleration: f64,
}

impl Default for CupParams {
    fn default() -> Self {
        CupParams {
            gravity: GRAVITY,
            string_length: STRING_LENGTH,
            ball_radius: BALL_RADIUS,
            ball_mass: BALL_MASS,
            cup_inner_radius: CUP_INNER_RADIUS,
            cup_depth: CUP_DEPTH,
            cup_wall: CUP_WALL,
            restitution: RESTITUTION,
            contact_friction: CONTACT_FRICTION,
            time_step: TIME_STEP,
            duration: DURATION,
            max_hand_acceleration: MAX_HAND_ACCELERATION,
        }
    }
}

/// Why a parameter set was rejected. Its words are the catalogue's
/// (`error-cup-*` in `static/i18n/*/errors.ftl`): [`crate::i18n::Localize`]
/// in the user's language, `Display` in English.
#[derive(Debug, Error, Clone, PartialEq)]
pub enum CupParamsError {
    /// `name` is the field's name in [`CupParams`] (or the reward's `alpha`,
    /// `shaping`), `range` its range with its unit.
    OutOfRange {
        name: &'static str,
        range: &'static str,
        value: f64,
    },
    BallTooBig {
        ball_radius: f64,
        cup_inner_radius: f64,
    },
    StringTooShort {
        string_length: f64,
        needed: f64,
    },
    TooManySteps {
        duration: f64,
        time_step: f64,
        max: usize,
    },
}

/// The catalogue's name of a parameter of [`CupParams`] or of the reward
/// (the field's own name when it is none of them).
pub fn parameter_label(name: &'static str) -> crate::i18n::Text {
    use crate::i18n::Text;
    let id = match name {
        "gravity" => "error-cup-name-gravity",
        "string_length" => "error-cup-name-string-length",
        "ball_radius" => "error-cup-name-ball-radius",
        "ball_mass" => "error-cup-name-ball-mass",
        "cup_inner_radius" => "error-cup-name-cup-inner-radius",
        "cup_depth" => "error-cup-name-cup-depth",
        "cup_wall" => "error-cup-name-cup-wall",
        "restitution" => "error-cup-name-restitution",
        "contact_friction" => "error-cup-name-contact-friction",
        "time_step" => "error-cup-name-time-step",
        "duration" => "error-cup-name-duration",
        "max_hand_acceleration" => "error-cup-name-max-hand-acceleration",
        "alpha" => "error-cup-name-alpha",
        "shaping" => "error-cup-name-shaping",
        other => return Text::verbatim(other),
    };
    Text::new(id)
}

impl crate::i18n::Localize for CupParamsError {
    fn text(&self) -> crate::i18n::Text {
        use crate::i18n::Text;
        match self {
            CupParamsError::OutOfRange { name, range, value } => Text::new("error-cup-range")
                .arg("label", parameter_label(name))
                .arg("name", *name)
                .arg("range", *range)
                .val("value", *value),
            CupParamsError::BallTooBig {
                ball_radius,
                cup_inner_radius,
            } => Text::new("error-cup-ball-big")
                .val("ball", *ball_radius)
                .val("opening", *cup_inner_radius),
            CupParamsError::StringTooShort { string_length, needed } => Text::new("error-cup-string-short")
                .val("length", *string_length)
                .val("needed", *needed),
            CupParamsError::TooManySteps {
                duration,
                time_step,
                max,
            } => Text::new("error-cup-too-many-steps")
                .val("duration", *duration)
                .val("step", *time_step)
                .arg("max", *max),
        }
    }
}

crate::english_display!(CupParamsError);

pub(crate) fn check<E: From<CupParamsError>>(
    name: &'static str,
    value: f64,
    low_open: bool,
    low: f64,
    high: f64,
    range: &'static str,
) -> Result<(), E> {
    let above = if low_open { value > low } else { value >= low };
    if value.is_finite() && above && value <= high {
        Ok(())
    } else {
        Err(CupParamsError::OutOfRange { name, range, value }.into())
    }
}

impl CupParams {
    /// Checks every parameter against its documented range.
    pub fn validate(&self) -> Result<(), CupParamsError> {
        check::<CupParamsError>("gravity", self.gravity, false, 0.0, MAX_GRAVITY, "[0, 100] m/s²")?;
        check::<CupParamsError>("string_length", self.string_length, true, 0.0, MAX_LENGTH, "(0, 5] m")?;
        check::<CupParamsError>("ball_radius", self.ball_radius, true, 0.0, 1.0, "(0, 1] m")?;
        check::<CupParamsError>("ball_mass", self.ball_mass, true, 0.0, MAX_MASS, "(0, 10] kg")?;
        check::<CupParamsError>("cup_inner_radius", self.cup_inner_radius, true, 0.0, 1.0, "(0, 1] m")?;
        check::<CupParamsError>("cup_depth", self.cup_depth, true, 0.0, 1.0, "(0, 1] m")?;
        check::<CupParamsError>("cup_wall", self.cup_wall, true, 0.0, 0.1, "(0, 0.1] m")?;
        check::<CupParamsError>("restitution", self.restitution, false, 0.0, 1.0, "[0, 1]")?;
        check::<CupParamsError>("contact_friction", self.contact_friction, false, 0.0, 1.0, "[0, 1]")?;
        check::<CupParamsError>("time_step", self.time_step, true, 0.0, MAX_TIME_STEP, "(0, 0.01] s")?;
        check::<CupParamsError>("duration", self.duration, true, 0.0, MAX_DURATION, "(0, 20] s")?;
        check::<CupParamsError>(
            "max_hand_acceleration",
            self.max_hand_acceleration,
            true,
            0.0,
            MAX_ACCELERATION,
            "(0, 1000] m/s²",
        )?;
        if self.ball_radius >= self.cup_inner_radius {
            return Err(CupParamsError::BallTooBig {
                ball_radius: self.ball_radius,
                cup_inner_radius: self.cup_inner_radius,
            });
        }
        let needed = self.cup_depth + 2.0 * self.ball_radius + self.cup_wall;
        if self.string_length <= needed {
            return Err(CupParamsError::StringTooShort {
                string_length: self.string_length,
                needed,
            });
        }
        if self.steps() > MAX_ROLLOUT_STEPS {
            return Err(CupParamsError::TooManySteps {
                duration: self.duration,
                time_step: self.time_step,
                max: MAX_ROLLOUT_STEPS,
            });
        }
        Ok(())
    }

    /// The steps of a rollout, round(T / τ_s) (at least 1; more than
    /// [`MAX_ROLLOUT_STEPS`] are counted as one more, and so are infinitely
    /// many: a τ_s of 5e-324 makes T / τ_s overflow).
    pub fn steps(&self) -> usize {
        let n = (self.duration / self.time_step).round();
        if n >= 1.0 {
            // `as` saturates: ∞ becomes usize::MAX.
            (n as usize).min(MAX_ROLLOUT_STEPS + 1)
        } else {
            1
        }
    }

    /// R, the distance from the cup's axis to the middle of a side wall.
    pub fn wall_centre(&self) -> f64 {
        self.cup_inner_radius + 0.5 * self.cup_wall
    }

    /// The three wall segments in the cup frame (bottom, left, right), each
    /// thickened by w/2: what a UI draws as the U.
    pub fn cup_walls(&self) -> [Segment; 3] {
        let r = self.wall_centre();
        let h = self.cup_depth;
        [
            Segment {
                from: Vec2::new(-r, 0.0),
                to: Vec2::new(r, 0.0),
            },
            Segment {
                from: Vec2::new(-r, 0.0),
                to: Vec2::new(-r, h),
            },
            Segment {
                from: Vec2::new(r, 0.0),
                to: Vec2::new(r, h),
            },
        ]
    }

    /// The cup's outline in the cup frame, for drawing: the U's outer edge
    /// from the top of the left rim down, across and up to the right rim,
    /// then back along the inner edge (a closed polygon).
    pub fn cup_outline(&self) -> Vec<Vec2> {
        let (ri, ro, h) = (
            self.cup_inner_radius,
            self.cup_inner_radius + self.cup_wall,
            self.cup_depth,
        );
        let half = 0.5 * self.cup_wall;
        vec![
            Vec2::new(-ro, h),
            Vec2::new(-ro, -half),
            Vec2::new(ro, -half),
            Vec2::new(ro, h),
            Vec2::new(ri, h),
            Vec2::new(ri, half),
            Vec2::new(-ri, half),
            Vec2::new(-ri, h),
        ]
    }

    /// The rim's middle (x_c, y_c) for a hand at `hand`.
    pub fn rim_centre(&self, hand: Vec2) -> Vec2 {
        Vec2::new(hand.x, hand.y + self.cup_depth)
    }

    /// The ball hanging at rest under a hand at rest at `hand`, with the
    /// string taut.
    pub fn hanging_start(&self, hand: Vec2) -> CupState {
        CupState {
            time: 0.0,
            hand,
            hand_velocity: Vec2::ZERO,
            ball: Vec2::new(hand.x, hand.y - self.string_length),
            ball_velocity: Vec2::ZERO,
            taut: true,
        }
    }

    /// The ball's energy ½ m |v|² + m g y (J), y measured from y = 0.
    pub fn ball_energy(&self, s: &CupState) -> f64 {
        let v = s.ball_velocity;
        self.ball_mass * (0.5 * v.dot(v) + self.gravity * s.ball.y)
    }

    /// The hand's acceleration clipped to ±a_max per axis.
    #[inline]
    pub fn clip_acceleration(&self, a: Vec2) -> Vec2 {
        let m = self.max_hand_acceleration;
        Vec2::new(a.x.clamp(-m, m), a.y.clamp(-m, m))
    }
}

/// A straight wall segment (its middle line; the wall is w thick).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Segment {
    pub from: Vec2,
    pub to: Vec2,
}

impl Segment {
    /// The point of the segment closest to `p`.
    fn closest(&self, p: Vec2) -> Vec2 {
        let d = self.to - self.from;
        let len2 = d.dot(d);
        let t = if len2 > 0.0 {
            ((p - self.from).dot(d) / len2).clamp(0.0, 1.0)
        } else {
            0.0
        };
        self.from + d.scale(t)
    }
}

/// Where everything is at one instant.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct CupState {
    /// t (s) since the start of the rollout.
    pub time: f64,
    /// h, the hand = the middle of the cup's bottom = the string's anchor (m).
    pub hand: Vec2,
    /// ḣ (m/s).
    pub hand_velocity: Vec2,
    /// b, the ball's centre (m).
    pub ball: Vec2,
    /// v (m/s).
    pub ball_velocity: Vec2,
    /// The string pulled during the last step.
    pub taut: bool,
}

/// What happened during one [`step`].
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct StepReport {
    /// The string's impulse on the ball over the step, m (c/τ_s + max(u, 0)) (N·s); 0 when slack.
    pub string_impulse: f64,
    /// The string went from slack to taut in this step (a jerk).
    pub snapped: bool,
    /// The ball touched the cup.
    pub contact: bool,
}

/// Advances `s` by one step τ_s with the hand's acceleration `hand_acceleration`
/// (already clipped by the caller if it should be; see [`CupParams::clip_acceleration`]).
#[inline]
pub fn step(p: &CupParams, s: &mut CupState, hand_acceleration: Vec2) -> StepReport {
    let dt = p.time_step;
    let g = Vec2::new(0.0, -p.gravity);
    let a = hand_acceleration;
    // The hand, with constant acceleration over the step.
    let hand = s.hand + s.hand_velocity.scale(dt) + a.scale(0.5 * dt * dt);
    let hand_velocity = s.hand_velocity + a.scale(dt);
    // Free flight: the exact parabola over the step.
    let free = s.ball + s.ball_velocity.scale(dt) + g.scale(0.5 * dt * dt);
    let d = free - hand;
    let len = p.string_length;
    let mut report = StepReport::default();
    let (ball, ball_velocity, taut) = if d.dot(d) <= len * len {
        (free, s.ball_velocity + g.scale(dt), false)
    } else {
        // Taut: pull back along the old string direction n onto |b − h'| = L.
        let old = s.ball - s.hand;
        let old_len = old.norm();
        let n = if old_len > 0.0 {
            old.scale(1.0 / old_len)
        } else {
            d.scale(1.0 / d.norm())
        };
        let dn = d.dot(n);
        let disc = dn * dn - (d.dot(d) - len * len);
        let ball = if dn > 0.0 && disc >= 0.0 {
            free - n.scale(dn - disc.sqrt())
        } else {
            // The step turned the string by more than the circle allows
            // along n (never at sane step sizes): project radially.
            hand + d.scale(len / d.norm())
        };
        let correction = free - ball;
        let v_hat = s.ball_velocity + g.scale(dt) - correction.scale(1.0 / dt);
        let n_new = (ball - hand).scale(1.0 / len);
        let u = (v_hat - hand_velocity).dot(n_new);
        let v = if u > 0.0 { v_hat - n_new.scale(u) } else { v_hat };
        report.string_impulse = p.ball_mass * (correction.norm() / dt + u.max(0.0));
        report.snapped = !s.taut;
        (ball, v, true)
    };
    s.time += dt;
    s.hand = hand;
    s.hand_velocity = hand_velocity;
    s.ball = ball;
    s.ball_velocity = ball_velocity;
    s.taut = taut;
    report.contact = resolve_contacts(p, s);
    report
}

/// Pushes the ball out of the cup's walls and bounces it; true on contact.
fn resolve_contacts(p: &CupParams, s: &mut CupState) -> bool {
    let reach = p.ball_radius + 0.5 * p.cup_wall;
    let mut rel = s.ball - s.hand;
    // Quick reject: the ball is nowhere near the cup.
    let r = p.wall_centre();
    if rel.x.abs() > r + reach || rel.y < -reach || rel.y > p.cup_depth + reach {
        return false;
    }
    let mut touched = false;
    for wall in p.cup_walls() {
        let q = wall.closest(rel);
        let off = rel - q;
        let dist2 = off.dot(off);
        if dist2 >= reach * reach {
            continue;
        }
        touched = true;
        let dist = dist2.sqrt();
        // The normal from the wall to the ball (straight up for a ball exactly on the segment).
        let n = if dist > 1e-12 {
            off.scale(1.0 / dist)
        } else {
            Vec2::new(0.0, 1.0)
        };
        rel = q + n.scale(reach);
        let v_rel = s.ball_velocity - s.hand_velocity;
        let vn = v_rel.dot(n);
        if vn < 0.0 {
            let tangential = v_rel - n.scale(vn);
            let bounced = tangential.scale(1.0 - p.contact_friction) - n.scale(p.restitution * vn);
            s.ball_velocity = s.hand_velocity + bounced;
        }
    }
    s.ball = s.hand + rel;
    touched
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_time_step_so_small_that_t_over_it_overflows_is_too_many_steps() {
        let p = CupParams {
            time_step: 5e-324,
            ..CupParams::default()
        };
        assert_eq!(p.steps(), MAX_ROLLOUT_STEPS + 1);
        assert!(
            matches!(p.validate(), Err(CupParamsError::TooManySteps { .. })),
            "{:?}",
            p.validate()
        );
    }

    #[test]
    fn defaults_validate_and_hang_clear_of_the_cup() {
        let p = CupParams::default();
        assert_eq!(p.validate(), Ok(()));
        assert_eq!(p.steps(), 2000);
        let mut s = p.hanging_start(Vec2::ZERO);
        for _ in 0..1000 {
            let r = step(&p, &mut s, Vec2::ZERO);
            assert!(!r.contact);
        }
        assert!((s.ball.y + p.string_length).abs() < 1e-12, "{:?}", s.ball);
        assert!(s.ball.x.abs() < 1e-12);
    }

    #[test]
    fn a_ball_dropped_into_the_cup_settles_on_the_bottom() {
        let p = CupParams::default();
        let mut s = p.hanging_start(Vec2::ZERO);
        s.ball = Vec2::new(0.01, 0.3);
        s.taut = false;
        for _ in 0..3000 {
            step(&p, &mut s, Vec2::ZERO);
        }
        let rest = p.ball_radius + 0.5 * p.cup_wall;
        assert!((s.ball.y - rest).abs() < 1e-3, "{:?}", s.ball);
        assert!(s.ball_velocity.norm() < 0.05, "{:?}", s.ball_velocity);
    }

    #[test]
    fn a_ball_dropped_on_the_rim_stays_outside() {
        let p = CupParams::default();
        let mut s = p.hanging_start(Vec2::ZERO);
        // Just outside the right wall's middle line: it glances off the rim outwards.
        s.ball = Vec2::new(p.wall_centre() + 0.01, 0.3);
        s.taut = false;
        let mut touched = false;
        for _ in 0..3000 {
            touched |= step(&p, &mut s, Vec2::ZERO).contact;
        }
        assert!(touched);
        assert!(s.ball.y < 0.0, "{:?}", s.ball);
    }
}
