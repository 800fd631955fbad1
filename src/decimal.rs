//! Fixed-decimal formatting, fast: the digits of `format!("{v:.d}")`
//! (without the minus of a number that rounds to zero) written straight into
//! a buffer, with the reader's decimal separator.
//!
//! A 30 × 30 grid prints about 2 700 numbers a redraw (the values on the
//! canvas and in the cells' labels). core's exact formatter (Grisu with a
//! Dragon4 fallback, then padding through `fmt::Formatter`) was a tenth of
//! the page's time while γ is dragged (a Chromium profile, 24 December), so
//! the common case takes a shorter road:
//!
//! The computed x = fl(|v| · 10^d) (10^d exact for d ≤ 15) is one correctly
//! rounded product, so the exact x* = |v| · 10^d lies within |x| · 2⁻⁵³ of it. Unless x's fractional part f is within that
//! error of ½, x* rounds to the same integer n as x does (n = ⌊x⌋ + [f > ½]),
//! and the printed number is n's digits with the point d places from the
//! right. Near ½ (where core's rule, round half to even on the exact binary
//! value, decides), for large numbers (x ≥ 2⁵²) and for NaN and ±∞, the
//! number goes through core's formatter as before; the tests compare both
//! roads on over a million values, halves and their neighbours included.

use std::fmt::Write;

/// The largest number of decimals the fast road takes (10^d exact in f64).
const MAX_DECIMALS: usize = 15;

/// Appends `v` with `decimals` places and `sep` as the decimal point; a
/// number that rounds to zero is printed without a minus ("0.000", not
/// "-0.000").
pub fn push_fixed(out: &mut String, v: f64, decimals: usize, sep: char) {
    if let Some(n) = fast_digits(v, decimals) {
        let negative = v < 0.0 && n > 0;
        if negative {
            out.push('-');
        }
        let scale = 10u64.pow(decimals as u32);
        let (whole, frac) = (n / scale, n % scale);
        let _ = write!(out, "{whole}");
        if decimals > 0 {
            out.push(sep);
            let _ = write!(out, "{frac:0decimals$}");
        }
        return;
    }
    let start = out.len();
    let _ = write!(out, "{v:.decimals$}");
    // "-0.000": the minus of a number that rounds to zero is dropped.
    let printed = &out[start..];
    if printed.starts_with('-') && printed[1..].chars().all(|c| c == '0' || c == '.') {
        out.remove(start);
    }
    if sep != '.' {
        if let Some(p) = out[start..].find('.') {
            out.replace_range(start + p..start + p + 1, sep.encode_utf8(&mut [0; 4]));
        }
    }
}

/// `v` with `decimals` places and a decimal point (see [`push_fixed`]).
pub fn fixed(v: f64, decimals: usize) -> String {
    let mut s = String::new();
    push_fixed(&mut s, v, decimals, '.');
    s
}

/// n = |v| · 10^d rounded to the nearest integer, when the rounding of the
/// product cannot have changed which integer that is.
fn fast_digits(v: f64, decimals: usize) -> Option<u64> {
    if decimals > MAX_DECIMALS || !v.is_finite() {
        return None;
    }
    let x = v.abs() * 10f64.powi(decimals as i32);
    // Below 2⁵² every f64 has a fractional part that is exactly representable.
    if x >= 4_503_599_627_370_496.0 {
        return None;
    }
    let floor = x.floor();
    let f = x - floor;
    // |x − x*| ≤ x · 2⁻⁵³; the margin is eight times that.
    let margin = x * 4.0 * f64::EPSILON;
    if (f - 0.5).abs() <= margin {
        return None;
    }
    Some(floor as u64 + u64::from(f > 0.5))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::rng::{below, chance, uniform, LabRng};

    /// What core prints, with the minus of a zero dropped.
    fn reference(v: f64, d: usize) -> String {
        let s = format!("{v:.d$}");
        if s.starts_with('-') && s[1..].chars().all(|c| c == '0' || c == '.') {
            s[1..].to_string()
        } else {
            s
        }
    }

    fn check(v: f64, d: usize) {
        assert_eq!(fixed(v, d), reference(v, d), "{v:e} to {d} places");
    }

    #[test]
    fn the_fast_road_prints_what_core_prints_on_random_values_of_every_size() {
        let mut rng = LabRng::new(11);
        for _ in 0..400_000 {
            // Magnitudes from 1e-12 to 1e17, both signs, 0 to 8 places.
            let exponent = uniform(&mut rng, -12.0, 17.0);
            let v = 10f64.powf(exponent) * if chance(&mut rng, 0.5) { -1.0 } else { 1.0 };
            check(v, below(&mut rng, 9));
        }
        // Values as the grid shows them: utilities in [−2, 2], nearly all
        // of them on the fast road.
        let mut fast = 0;
        for _ in 0..400_000 {
            let (v, d) = (uniform(&mut rng, -2.0, 2.0), below(&mut rng, 5));
            check(v, d);
            fast += usize::from(fast_digits(v, d).is_some());
        }
        assert!(fast > 399_000, "{fast} of 400 000 on the fast road");
    }

    #[test]
    fn ties_and_big_numbers_leave_the_fast_road() {
        assert_eq!(fast_digits(0.125, 2), None);
        assert_eq!(fast_digits(2.5, 0), None);
        assert_eq!(fast_digits(1e16, 1), None);
        assert_eq!(fast_digits(f64::NAN, 1), None);
        assert_eq!(fast_digits(0.705_31, 3), Some(705));
        assert_eq!(fast_digits(-0.999_6, 3), Some(1000));
    }

    #[test]
    fn halves_and_their_neighbours_round_as_core_rounds_them() {
        // k + ½ at d places and the f64s a few steps either side of it: the
        // ties (exact ones round half to even) and the near-ties.
        for d in 0..=6 {
            let scale = 10f64.powi(d as i32);
            for k in -3000i64..3000 {
                let half = (k as f64 + 0.5) / scale;
                let mut v = half;
                for _ in 0..4 {
                    v = v.next_down();
                }
                for _ in 0..9 {
                    check(v, d);
                    v = v.next_up();
                }
            }
        }
        // Exact binary halves: 0.125, 0.375, 2.5, …
        for v in [
            0.125,
            0.375,
            0.625,
            2.5,
            3.5,
            -0.5,
            -1.5,
            1e15 + 0.5,
            0.5,
            4503599627370495.5,
        ] {
            for d in 0..4 {
                check(v, d);
            }
        }
    }

    #[test]
    fn zeros_integers_extremes_and_non_numbers_match_core() {
        for v in [
            0.0,
            -0.0,
            1e-300,
            -1e-300,
            f64::MIN_POSITIVE,
            -0.0004,
            -0.0005,
            -0.0006,
            1.0,
            -1.0,
            100.0,
            -100.0,
            9.9995,
            0.99999999,
            4503599627370496.0,
            1e300,
            -1e300,
            f64::MAX,
            f64::NAN,
            f64::INFINITY,
            f64::NEG_INFINITY,
        ] {
            for d in [0, 1, 2, 3, 4, 9, 15, 16, 20] {
                check(v, d);
            }
        }
    }

    #[test]
    fn the_separator_replaces_the_point_on_both_roads() {
        let mut s = String::new();
        push_fixed(&mut s, -0.70531, 3, ',');
        s.push(' ');
        // Beyond the fast road: core's digits, the separator replaced.
        push_fixed(&mut s, 1e20, 2, ',');
        s.push(' ');
        push_fixed(&mut s, 2.5, 0, ',');
        assert_eq!(s, "-0,705 100000000000000000000,00 2");
    }
}
