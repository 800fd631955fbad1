//! The diverging colour scale of the grid: negative utilities red, positive
//! green, 0 a light neutral (as CS188 and REINFORCEjs colour them), scaled by
//! the largest |U| on the grid so the terminals take the strongest colours.

/// Neutral colour of U = 0.
pub const NEUTRAL: (u8, u8, u8) = (246, 246, 243);
/// Colour of the most positive utility.
pub const POSITIVE: (u8, u8, u8) = (26, 140, 70);
/// Colour of the most negative utility.
pub const NEGATIVE: (u8, u8, u8) = (200, 40, 35);

/// The largest |U| over the given values (at least a tiny positive number).
pub fn scale(values: impl Iterator<Item = f64>) -> f64 {
    values.filter(|v| v.is_finite()).fold(1e-12, |m, v| m.max(v.abs()))
}

/// Where `value` sits on the scale, in [−1, 1].
pub fn position(value: f64, scale: f64) -> f64 {
    if !value.is_finite() {
        return 0.0;
    }
    (value / scale).clamp(-1.0, 1.0)
}

/// The fill colour for a value, as `rgb(r, g, b)`.
pub fn fill(value: f64, scale: f64) -> String {
    let t = position(value, scale);
    let target = if t >= 0.0 { POSITIVE } else { NEGATIVE };
    // A square root so small values already show their sign.
    let k = t.abs().sqrt();
    let mix = |a: u8, b: u8| (a as f64 + (b as f64 - a as f64) * k).round() as u8;
    let (r, g, b) = (
        mix(NEUTRAL.0, target.0),
        mix(NEUTRAL.1, target.1),
        mix(NEUTRAL.2, target.2),
    );
    format!("rgb({r}, {g}, {b})")
}

/// Whether text on this value's fill should be light.
pub fn light_text(value: f64, scale: f64) -> bool {
    position(value, scale).abs().sqrt() > 0.6
}

/// Levels on each side of 0 of the quantised scale used for drawing.
pub const LEVELS: i32 = 200;

/// The value's level on the quantised scale, −LEVELS..=LEVELS.
pub fn level(value: f64, scale: f64) -> i32 {
    (position(value, scale) * LEVELS as f64).round() as i32
}

/// The fill colour of a quantised level (the same colour as [`fill`] to
/// within 1/200 of the scale).
pub fn fill_level(level: i32) -> String {
    fill(level as f64 / LEVELS as f64, 1.0)
}
