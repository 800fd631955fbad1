//! A chart's value axis, for the charts drawn without plotters (the Plan
//! view's, `ui::draw::chart`): where a value lands and where the ticks go.
//!
//! - A linear axis over [lo, hi] puts v at the fraction
//!   f(v) = (v − lo) / (hi − lo) of its length; a log axis at
//!   f(v) = (log₁₀ v − log₁₀ lo) / (log₁₀ hi − log₁₀ lo). f is clamped to
//!   [0, 1], so no value (∞ and NaN included) is drawn outside the plot.
//! - A linear axis is ticked at the multiples of a step of 1, 2 or 5 × 10^k,
//!   the smallest step that gives at most `most` ticks, and labelled with
//!   the decimals that step needs (a step of 0.05 → 2); a log axis at the powers of
//!   ten (every m-th when there are more than `most`), or at 1, 2 and 5 ×
//!   10^k when its range holds fewer than two powers.
//! - Axes are made from any numbers: an empty, reversed or non-finite range
//!   becomes a valid one ([`Axis::linear`], [`Axis::log`]).
//!
//! Plotters draws the other views' charts. The Plan view is in the page's
//! own module, which every first visit loads, and there plotters cost 35 KB
//! of the gzipped bundle (README, "Bundle"), for two line charts: that is
//! why these few lines are RL Lab's own.

/// How an axis maps values to its length.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Scale {
    Linear,
    /// Base ten; the range is positive.
    Log,
}

/// A value axis over `lo < hi` (finite; positive for [`Scale::Log`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Axis {
    lo: f64,
    hi: f64,
    scale: Scale,
}

/// Where an axis is ticked, and how many decimals its labels need.
#[derive(Debug, Clone, PartialEq)]
pub struct Ticks {
    pub values: Vec<f64>,
    /// Decimals of a linear axis's labels (a log axis's are written 1e-3).
    pub decimals: usize,
}

impl Axis {
    /// A linear axis over `lo..hi`, within ±10³⁰⁰: a range narrower than
    /// 10⁻⁹ of its size (an equal pair) is widened by 1 (or a tenth of its
    /// value) either side, a reversed pair swapped, a non-finite end
    /// replaced by the other ± 1 (0..1 when both are).
    pub fn linear(lo: f64, hi: f64) -> Axis {
        let (lo, hi) = match (lo.is_finite(), hi.is_finite()) {
            (true, true) => (lo.min(hi), lo.max(hi)),
            (true, false) => (lo, lo + 1.0),
            (false, true) => (hi - 1.0, hi),
            (false, false) => (0.0, 1.0),
        };
        // Within ±10³⁰⁰, so that hi − lo is finite.
        let (lo, hi) = (lo.clamp(-1e300, 1e300), hi.clamp(-1e300, 1e300));
        let (lo, hi) = if hi - lo > 1e-9 * lo.abs().max(1.0) {
            (lo, hi)
        } else {
            let pad = (lo.abs() / 10.0).max(1.0);
            (lo - pad, hi + pad)
        };
        Axis {
            lo,
            hi,
            scale: Scale::Linear,
        }
    }

    /// A log axis over `lo..hi`, within 10⁻³⁰⁰..10³⁰⁰: an end that is not
    /// positive and finite is replaced by the other ÷ or × 10 (10⁻⁶..1 when
    /// both are), an equal pair is widened ten times either side.
    pub fn log(lo: f64, hi: f64) -> Axis {
        let ok = |v: f64| v.is_finite() && v > 0.0;
        let (lo, hi) = match (ok(lo), ok(hi)) {
            (true, true) => (lo.min(hi), lo.max(hi)),
            (true, false) => (lo, lo * 10.0),
            (false, true) => (hi / 10.0, hi),
            (false, false) => (1e-6, 1.0),
        };
        // Within 10^±300, so that log₁₀ and the ticks stay finite.
        let (lo, hi) = (lo.clamp(1e-300, 1e300), hi.clamp(1e-300, 1e300));
        let (lo, hi) = if hi > lo * (1.0 + 1e-9) {
            (lo, hi)
        } else {
            (lo / 10.0, hi * 10.0)
        };
        Axis {
            lo,
            hi,
            scale: Scale::Log,
        }
    }

    /// The range (lo, hi).
    pub fn range(&self) -> (f64, f64) {
        (self.lo, self.hi)
    }

    pub fn scale(&self) -> Scale {
        self.scale
    }

    /// f(v): where `v` lands along the axis, from 0 (lo) to 1 (hi), clamped
    /// (NaN lands at 0).
    pub fn fraction(&self, v: f64) -> f64 {
        let f = match self.scale {
            Scale::Linear => (v - self.lo) / (self.hi - self.lo),
            Scale::Log => {
                if v <= 0.0 {
                    0.0
                } else {
                    (v.log10() - self.lo.log10()) / (self.hi.log10() - self.lo.log10())
                }
            }
        };
        if f.is_nan() {
            0.0
        } else {
            f.clamp(0.0, 1.0)
        }
    }

    /// At most `most` ticks (at least one is asked for), each within the
    /// range (none on a linear axis where no multiple of the step falls:
    /// 0.71..0.74 with one tick).
    pub fn ticks(&self, most: usize) -> Ticks {
        let most = most.max(1);
        match self.scale {
            Scale::Linear => linear_ticks(self.lo, self.hi, most),
            Scale::Log => Ticks {
                values: log_ticks(self.lo, self.hi, most),
                decimals: 0,
            },
        }
    }
}

/// The multiples of the smallest step 1, 2 or 5 × 10^k giving at most `most`
/// ticks in [lo, hi].
fn linear_ticks(lo: f64, hi: f64, most: usize) -> Ticks {
    let rough = (hi - lo) / most as f64;
    let mut k = rough.log10().floor() as i32;
    loop {
        for m in [1.0, 2.0, 5.0] {
            let step = m * 10f64.powi(k);
            // A little slack: 0.74 / 0.01 is 73.99999999999999.
            let first = (lo / step - 1e-9).ceil() as i64;
            let last = (hi / step + 1e-9).floor() as i64;
            let count = (last - first + 1).max(0) as usize;
            if count <= most {
                let values = (first..=last).map(|i| (i as f64 * step).clamp(lo, hi)).collect();
                return Ticks {
                    values,
                    decimals: (-k).max(0) as usize,
                };
            }
        }
        k += 1;
    }
}

/// The powers of ten in [lo, hi] (every m-th when more than `most`), else
/// 1, 2 and 5 × 10^k there.
fn log_ticks(lo: f64, hi: f64, most: usize) -> Vec<f64> {
    // A little slack so 10^k computed as powi is not lost at an end.
    let (lo_e, hi_e) = (lo * (1.0 - 1e-12), hi * (1.0 + 1e-12));
    let (first, last) = (lo.log10().ceil() as i32, hi.log10().floor() as i32);
    let powers: Vec<i32> = (first..=last)
        .filter(|&k| (lo_e..=hi_e).contains(&10f64.powi(k)))
        .collect();
    if powers.len() >= 2 {
        let every = powers.len().div_ceil(most);
        return powers
            .iter()
            .filter(|&&k| ((k - powers[0]) as usize).is_multiple_of(every))
            .map(|&k| 10f64.powi(k))
            .collect();
    }
    let mut out = Vec::new();
    for k in (first - 1)..=(last + 1) {
        for m in [1.0, 2.0, 5.0] {
            let v = m * 10f64.powi(k);
            if (lo_e..=hi_e).contains(&v) {
                out.push(v);
            }
        }
    }
    if out.is_empty() {
        // Less than a factor 2 between the ends, between two of those: the ends.
        out = vec![lo, hi];
    }
    out.truncate(most);
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    fn close(a: &[f64], b: &[f64]) -> bool {
        a.len() == b.len() && a.iter().zip(b).all(|(x, y)| (x - y).abs() <= 1e-12 * y.abs().max(1.0))
    }

    #[test]
    fn a_linear_axis_maps_its_ends_and_middle_and_clamps_the_rest() {
        let a = Axis::linear(-2.0, 6.0);
        assert_eq!(a.fraction(-2.0), 0.0);
        assert_eq!(a.fraction(6.0), 1.0);
        assert_eq!(a.fraction(2.0), 0.5);
        assert_eq!(a.fraction(100.0), 1.0);
        assert_eq!(a.fraction(f64::NEG_INFINITY), 0.0);
        assert_eq!(a.fraction(f64::NAN), 0.0);
    }

    #[test]
    fn a_log_axis_maps_decades_evenly() {
        let a = Axis::log(1e-6, 1.0);
        assert!((a.fraction(1e-3) - 0.5).abs() < 1e-12);
        assert!((a.fraction(1e-4) - 2.0 / 6.0).abs() < 1e-12);
        assert_eq!(a.fraction(0.0), 0.0);
        assert_eq!(a.fraction(-1.0), 0.0);
        assert_eq!(a.fraction(1e9), 1.0);
    }

    #[test]
    fn any_numbers_make_a_valid_axis() {
        for (lo, hi) in [
            (0.0, 0.0),
            (5.0, 5.0),
            (3.0, -1.0),
            (f64::NAN, 1.0),
            (0.0, f64::INFINITY),
            (f64::NAN, f64::NAN),
            (1e300, 1e300),
            (-f64::MAX, f64::MAX),
            (f64::MAX, f64::MAX),
            (1e308, f64::NAN),
            (5e-324, 5e-324),
            (0.0, 1e-323),
            (-0.0, 0.0),
        ] {
            let (l, h) = Axis::linear(lo, hi).range();
            assert!(
                l.is_finite() && h.is_finite() && l < h,
                "linear {lo}..{hi} gave {l}..{h}"
            );
            let (l, h) = Axis::log(lo, hi).range();
            assert!(l > 0.0 && h.is_finite() && l < h, "log {lo}..{hi} gave {l}..{h}");
            let axis = Axis::log(lo, hi);
            assert!(axis.ticks(10).values.len() <= 10);
            assert!(Axis::linear(lo, hi).ticks(10).values.len() <= 10);
        }
        assert_eq!(Axis::linear(3.0, -1.0).range(), (-1.0, 3.0));
        assert_eq!(Axis::linear(5.0, 5.0).range(), (4.0, 6.0));
    }

    #[test]
    fn linear_ticks_are_one_two_five_steps_with_their_decimals() {
        let t = Axis::linear(0.0, 1.0).ticks(6);
        assert!(close(&t.values, &[0.0, 0.2, 0.4, 0.6, 0.8, 1.0]), "{t:?}");
        assert_eq!(t.decimals, 1);
        let t = Axis::linear(-0.13, 1.07).ticks(5);
        assert!(close(&t.values, &[0.0, 0.5, 1.0]), "{t:?}");
        let t = Axis::linear(0.0, 1000.0).ticks(4);
        assert!(close(&t.values, &[0.0, 500.0, 1000.0]), "{t:?}");
        assert_eq!(t.decimals, 0);
        let t = Axis::linear(0.71, 0.74).ticks(4);
        assert!(close(&t.values, &[0.71, 0.72, 0.73, 0.74]), "{t:?}");
        assert_eq!(t.decimals, 2);
    }

    #[test]
    fn ticks_stay_within_the_range_and_the_count() {
        for (lo, hi) in [
            (0.0, 1.0),
            (-3.7, 12.2),
            (0.001, 0.0013),
            (-1e6, 1e6),
            (4.0, 6.0),
            (-1e300, 1e300),
        ] {
            for most in 1..12 {
                let t = Axis::linear(lo, hi).ticks(most);
                assert!(
                    !t.values.is_empty() && t.values.len() <= most,
                    "{lo}..{hi} at most {most}: {t:?}"
                );
                assert!(t.values.iter().all(|v| (lo - 1e-9..=hi + 1e-9).contains(v)), "{t:?}");
            }
        }
        for (lo, hi) in [(1e-16, 1.0), (1e-7, 2e-3), (0.15, 0.6), (3.0, 4.0), (1e-3, 1e3)] {
            for most in 1..12 {
                let t = Axis::log(lo, hi).ticks(most);
                assert!(t.values.len() <= most, "{lo}..{hi} at most {most}: {t:?}");
                assert!(t.values.iter().all(|v| (lo * 0.999..=hi * 1.001).contains(v)), "{t:?}");
            }
        }
    }

    #[test]
    fn log_ticks_are_decades_or_one_two_five() {
        let t = Axis::log(5e-7, 2.0).ticks(10);
        assert!(close(&t.values, &[1e-6, 1e-5, 1e-4, 1e-3, 1e-2, 1e-1, 1.0]), "{t:?}");
        // Seven decades, at most four ticks: every second one.
        let t = Axis::log(5e-7, 2.0).ticks(4);
        assert!(close(&t.values, &[1e-6, 1e-4, 1e-2, 1.0]), "{t:?}");
        // Within one decade.
        let t = Axis::log(0.15, 0.6).ticks(5);
        assert!(close(&t.values, &[0.2, 0.5]), "{t:?}");
    }
}
