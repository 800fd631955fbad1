//! The diverging colour scale of the grid: negative utilities red, positive
//! green, 0 a light neutral (as CS188 and REINFORCEjs colour them), scaled by
//! the largest |U| on the grid so the terminals take the strongest colours.

//!
//! Two schemes: [`Scheme::RedGreen`] (the default) and
//! [`Scheme::BlueOrange`], a diverging blue–orange scale that people who do
//! not tell red from green can read (ColorBrewer's PuOr/RdBu ends), with a
//! perceptually uniform heat map (viridis) instead of the blue ramp. The
//! scheme is the page's choice, kept per thread ([`set_scheme`]): the draw
//! functions, the legend and the exports all read it.

use std::cell::Cell;

/// Neutral colour of U = 0.
pub const NEUTRAL: (u8, u8, u8) = (246, 246, 243);
/// Colour of the most positive utility.
pub const POSITIVE: (u8, u8, u8) = (26, 140, 70);
/// Colour of the most negative utility.
pub const NEGATIVE: (u8, u8, u8) = (200, 40, 35);
/// The colour-blind-safe scheme's ends: blue for positive, orange for negative.
pub const SAFE_POSITIVE: (u8, u8, u8) = (33, 102, 172);
pub const SAFE_NEGATIVE: (u8, u8, u8) = (179, 88, 6);

/// The colour scheme of values and heat maps.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub enum Scheme {
    /// Red for negative, green for positive (CS188's colours).
    #[default]
    RedGreen,
    /// Orange for negative, blue for positive; viridis heat maps.
    BlueOrange,
}

impl Scheme {
    pub const ALL: [Scheme; 2] = [Scheme::RedGreen, Scheme::BlueOrange];
    pub fn id(self) -> &'static str {
        match self {
            Scheme::RedGreen => "red-green",
            Scheme::BlueOrange => "blue-orange",
        }
    }
    /// The catalogue id of its name.
    pub fn label(self) -> &'static str {
        match self {
            Scheme::RedGreen => "palette-red-green",
            Scheme::BlueOrange => "palette-blue-orange",
        }
    }
    pub fn parse(id: &str) -> Option<Scheme> {
        Scheme::ALL.into_iter().find(|s| s.id() == id)
    }
    /// The colours of the most negative and the most positive value.
    pub fn ends(self) -> ((u8, u8, u8), (u8, u8, u8)) {
        match self {
            Scheme::RedGreen => (NEGATIVE, POSITIVE),
            Scheme::BlueOrange => (SAFE_NEGATIVE, SAFE_POSITIVE),
        }
    }
}

thread_local! {
    static SCHEME: Cell<Scheme> = const { Cell::new(Scheme::RedGreen) };
}

/// The scheme the page draws with.
pub fn scheme() -> Scheme {
    SCHEME.with(Cell::get)
}

/// Picks the scheme (the page's colour setting).
pub fn set_scheme(s: Scheme) {
    SCHEME.with(|c| c.set(s));
}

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

/// The fill colour for a value, as (r, g, b).
pub fn fill_rgb(value: f64, scale: f64) -> (u8, u8, u8) {
    let t = position(value, scale);
    let (negative, positive) = scheme().ends();
    let target = if t >= 0.0 { positive } else { negative };
    // A square root so small values already show their sign.
    let k = t.abs().sqrt();
    let mix = |a: u8, b: u8| (a as f64 + (b as f64 - a as f64) * k).round() as u8;
    (
        mix(NEUTRAL.0, target.0),
        mix(NEUTRAL.1, target.1),
        mix(NEUTRAL.2, target.2),
    )
}

/// The fill colour for a value, as `rgb(r, g, b)`.
pub fn fill(value: f64, scale: f64) -> String {
    let (r, g, b) = fill_rgb(value, scale);
    format!("rgb({r}, {g}, {b})")
}

thread_local! {
    /// Per level of the current scheme: is white text the more legible?
    static LIGHT: std::cell::RefCell<Option<(Scheme, Vec<bool>)>> = const { std::cell::RefCell::new(None) };
}

/// Whether text on this value's fill should be light: the ink (white or
/// #1d1d1f) with the higher WCAG contrast on the (quantised) fill.
pub fn light_text(value: f64, scale: f64) -> bool {
    let index = (level(value, scale) + LEVELS) as usize;
    LIGHT.with(|cache| {
        let mut cache = cache.borrow_mut();
        let s = scheme();
        if cache.as_ref().is_none_or(|(k, _)| *k != s) {
            let table = (-LEVELS..=LEVELS)
                .map(|l| {
                    let f = fill_rgb(l as f64 / LEVELS as f64, 1.0);
                    contrast((255, 255, 255), f) > contrast(DARK_INK, f)
                })
                .collect();
            *cache = Some((s, table));
        }
        cache.as_ref().map(|(_, t)| t[index]).unwrap_or(false)
    })
}

/// The dark ink of values and labels.
pub const DARK_INK: (u8, u8, u8) = (29, 29, 31);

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

/// Viridis at t ∈ [0, 1] (matplotlib's, at five stops, linearly between
/// them): dark purple to yellow, lightness rising evenly.
pub fn viridis(t: f64) -> (u8, u8, u8) {
    const STOPS: [(f64, f64, f64); 5] = [
        (68.0, 1.0, 84.0),
        (59.0, 82.0, 139.0),
        (33.0, 145.0, 140.0),
        (94.0, 201.0, 98.0),
        (253.0, 231.0, 37.0),
    ];
    let t = if t.is_finite() { t.clamp(0.0, 1.0) } else { 0.0 };
    let x = t * 4.0;
    let i = (x.floor() as usize).min(3);
    let f = x - i as f64;
    let (a, b) = (STOPS[i], STOPS[i + 1]);
    let mix = |p: f64, q: f64| (p + (q - p) * f).round() as u8;
    (mix(a.0, b.0), mix(a.1, b.1), mix(a.2, b.2))
}

/// WCAG's relative luminance of an sRGB colour.
pub fn luminance((r, g, b): (u8, u8, u8)) -> f64 {
    let lin = |c: u8| {
        let c = c as f64 / 255.0;
        if c <= 0.03928 {
            c / 12.92
        } else {
            ((c + 0.055) / 1.055).powf(2.4)
        }
    };
    0.2126 * lin(r) + 0.7152 * lin(g) + 0.0722 * lin(b)
}

/// WCAG's contrast ratio of two colours (1 to 21).
pub fn contrast(a: (u8, u8, u8), b: (u8, u8, u8)) -> f64 {
    let (la, lb) = (luminance(a), luminance(b));
    (la.max(lb) + 0.05) / (la.min(lb) + 0.05)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The value's text (dark #1d1d1f or white, as [`light_text`] says) has
    /// at least WCAG's 3 : 1 for large text on every fill of both schemes
    /// (the values are bold and at least 14 px on a readable grid).
    #[test]
    fn text_on_every_fill_has_large_text_contrast_in_both_schemes() {
        for s in Scheme::ALL {
            set_scheme(s);
            for level in -LEVELS..=LEVELS {
                let v = level as f64 / LEVELS as f64;
                let ink = if light_text(v, 1.0) { (255, 255, 255) } else { DARK_INK };
                let c = contrast(ink, fill_rgb(v, 1.0));
                assert!(c >= 3.0, "{s:?} at {v}: contrast {c:.2}");
            }
        }
        set_scheme(Scheme::RedGreen);
    }

    /// In the colour-blind-safe scheme the two ends differ in lightness, not
    /// only in hue, and the heat map's lightness rises monotonically.
    #[test]
    fn the_safe_scheme_tells_the_ends_apart_by_lightness_and_viridis_rises() {
        let (n, p) = Scheme::BlueOrange.ends();
        assert!((luminance(n) - luminance(p)).abs() > 0.02 || contrast(n, p) > 1.1);
        let mut last = -1.0;
        for k in 0..=20 {
            let l = luminance(viridis(k as f64 / 20.0));
            assert!(l > last, "viridis at {k}/20");
            last = l;
        }
        assert_eq!(Scheme::parse("blue-orange"), Some(Scheme::BlueOrange));
        assert_eq!(Scheme::parse("x"), None);
    }
}
