//! Chart data: what a learning curve is drawn from, computed in the core so
//! it is tested natively and shared by every chart of every view.
//!
//! - the trailing moving average m_i = (1/w') Σ_{j=i−w'+1}^{i} x_j with
//!   w' = min(w, i + 1) (fewer points at the start);
//! - thinning: the indices of at most [`MAX_POINTS`] evenly spaced points
//!   (every k-th and the last), so a million-episode curve draws as fast as
//!   a short one;
//! - bucket means for long traces ([`downsample`]);
//! - the x ticks of a chart over episodes ([`integer_ticks`]): whole
//!   numbers, each once (a float axis over 1..3 labelled `{:.0}` reads
//!   "1 1 1 2 2");
//! - the font size a caption fits its canvas at ([`fitted_font`]).

/// Most points a curve is drawn with; longer series are thinned evenly.
pub const MAX_POINTS: usize = 800;

/// The trailing moving average: entry i is the mean of values[i+1−w ..= i]
/// (fewer at the start).
pub fn moving_average(values: &[f64], window: usize) -> Vec<f64> {
    let w = window.max(1);
    let mut out = Vec::with_capacity(values.len());
    let mut sum = 0.0;
    for (i, &v) in values.iter().enumerate() {
        sum += v;
        if i >= w {
            sum -= values[i - w];
        }
        out.push(sum / (i + 1).min(w) as f64);
    }
    out
}

/// The moving-average window for `n` episodes: n/20, between 5 and 500.
pub fn window_for(n: usize) -> usize {
    (n / 20).clamp(5, 500)
}

/// The indices drawn of a series of `n` points: all of them up to
/// [`MAX_POINTS`], else every k-th and the last.
pub fn thinned(n: usize) -> Vec<usize> {
    if n <= MAX_POINTS {
        return (0..n).collect();
    }
    let k = n.div_ceil(MAX_POINTS);
    let mut idx: Vec<usize> = (0..n).step_by(k).collect();
    if idx.last() != Some(&(n - 1)) {
        idx.push(n - 1);
    }
    idx
}

/// At most `n` points of a long series: the mean of each bucket, placed at
/// the bucket's middle index. Short series (or `n = 0`) come back whole.
pub fn downsample(values: &[f64], n: usize) -> Vec<(f64, f64)> {
    if values.len() <= n || n == 0 {
        return values.iter().enumerate().map(|(i, &v)| (i as f64, v)).collect();
    }
    let bucket = values.len().div_ceil(n);
    values
        .chunks(bucket)
        .enumerate()
        .map(|(k, c)| {
            let mid = (k * bucket) as f64 + (c.len() as f64 - 1.0) / 2.0;
            (mid, c.iter().sum::<f64>() / c.len() as f64)
        })
        .collect()
}

/// The mean of the last `k` values (`None` when there are none).
pub fn tail_mean(values: &[f64], k: usize) -> Option<f64> {
    let tail = &values[values.len().saturating_sub(k)..];
    (!tail.is_empty()).then(|| tail.iter().sum::<f64>() / tail.len() as f64)
}

/// The range [lo, hi] of the finite values, padded by 6 % (and widened to a
/// unit range when they are all equal); (0, 1) when there are none.
/// `floor_zero` keeps 0 inside the range.
pub fn padded_range<'a>(series: impl Iterator<Item = &'a [f64]>, floor_zero: bool) -> (f64, f64) {
    let mut lo = f64::INFINITY;
    let mut hi = f64::NEG_INFINITY;
    for s in series {
        for &v in s.iter().filter(|v| v.is_finite()) {
            lo = lo.min(v);
            hi = hi.max(v);
        }
    }
    if !lo.is_finite() {
        return (0.0, 1.0);
    }
    if floor_zero {
        lo = lo.min(0.0);
    }
    if (hi - lo).abs() < 1e-12 {
        lo -= 0.5;
        hi += 0.5;
    }
    let pad = (hi - lo) * 0.06;
    (if floor_zero && lo >= 0.0 { 0.0 } else { lo - pad }, hi + pad)
}

/// The x ticks of a chart whose axis runs over the whole numbers
/// `first..=last` (episodes): multiples of a step of 1, 2 or 5 × 10^k, the
/// smallest that gives at most `most` ticks; every tick a whole number,
/// each once, within the range. When no multiple of that step falls in the
/// range (a short range and `most` = 1), the one tick is `first`.
pub fn integer_ticks(first: usize, last: usize, most: usize) -> Vec<usize> {
    let most = most.max(1);
    if last <= first {
        return vec![first];
    }
    let multiples = |step: usize| (first.div_ceil(step)..=last / step).map(move |k| k * step);
    let mut base = 1usize;
    loop {
        for m in [1, 2, 5] {
            let step = base.saturating_mul(m);
            let count = (last / step + 1).saturating_sub(first.div_ceil(step));
            if count <= most {
                let ticks: Vec<usize> = multiples(step).collect();
                return if ticks.is_empty() { vec![first] } else { ticks };
            }
        }
        base = base.saturating_mul(10);
    }
}

/// How many x ticks fit an axis `width` CSS pixels long: one per 70 px,
/// between 3 and 10 (with at most 2, an axis over 1..=15 gets only "10").
pub fn ticks_for_width(width: f64) -> usize {
    if width.is_finite() {
        ((width / 70.0) as usize).clamp(3, 10)
    } else {
        3
    }
}

/// The font size at which a caption `width_at_size` wide at font size
/// `size` fits in `available` (text width grows in proportion to the font
/// size): `size` when it fits, smaller when not, never below `min`. When it
/// does not fit even at `min` the caller shortens the text.
pub fn fitted_font(size: f64, width_at_size: f64, available: f64, min: f64) -> f64 {
    if width_at_size.is_nan() || width_at_size <= 0.0 || width_at_size <= available {
        return size;
    }
    (size * available.max(0.0) / width_at_size)
        .floor()
        .clamp(min.min(size), size)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn x_ticks_are_whole_numbers_each_once_within_the_range() {
        // The few-points case that read "1 1 1 2 2".
        assert_eq!(integer_ticks(1, 2, 10), vec![1, 2]);
        assert_eq!(integer_ticks(1, 3, 10), vec![1, 2, 3]);
        assert_eq!(integer_ticks(1, 5, 10), vec![1, 2, 3, 4, 5]);
        assert_eq!(integer_ticks(0, 10, 10), vec![0, 2, 4, 6, 8, 10]);
        assert_eq!(integer_ticks(1, 1, 10), vec![1]);
        assert_eq!(integer_ticks(3, 0, 10), vec![3]);
        assert_eq!(integer_ticks(1, 4, 1), vec![1]);
        assert_eq!(integer_ticks(0, 1000, 5), vec![0, 500, 1000]);
        assert_eq!(
            integer_ticks(1, 1_000_000, 10),
            (1..=10).map(|k| k * 100_000).collect::<Vec<_>>()
        );
        assert_eq!(
            integer_ticks(1, 1_000_000, 9),
            (1..=5).map(|k| k * 200_000).collect::<Vec<_>>()
        );
        for first in 0..4 {
            for last in first..300 {
                for most in 1..12 {
                    let t = integer_ticks(first, last, most);
                    assert!(!t.is_empty() && t.len() <= most, "{first}..{last} ({most}): {t:?}");
                    assert!(t.windows(2).all(|w| w[0] < w[1]), "{t:?}");
                    assert!(t.iter().all(|&x| (first..=last).contains(&x)), "{t:?}");
                    // Evenly spaced.
                    assert!(t.windows(3).all(|w| w[1] - w[0] == w[2] - w[1]), "{t:?}");
                }
            }
        }
        assert_eq!(ticks_for_width(320.0), 4);
        assert_eq!(ticks_for_width(100.0), 3);
        assert_eq!(ticks_for_width(5000.0), 10);
        assert_eq!(ticks_for_width(f64::NAN), 3);
        // A narrow chart of 15 episodes (seen at 320 px: only "10").
        assert_eq!(integer_ticks(1, 15, ticks_for_width(208.0)), vec![5, 10, 15]);
    }

    #[test]
    fn a_caption_shrinks_to_fit_but_not_below_the_minimum() {
        assert_eq!(fitted_font(16.0, 200.0, 300.0, 9.0), 16.0);
        assert_eq!(fitted_font(16.0, 400.0, 300.0, 9.0), 12.0);
        assert_eq!(fitted_font(16.0, 4000.0, 300.0, 9.0), 9.0);
        assert_eq!(fitted_font(16.0, 0.0, 300.0, 9.0), 16.0);
        assert_eq!(fitted_font(16.0, f64::NAN, 300.0, 9.0), 16.0);
        assert_eq!(fitted_font(8.0, 400.0, 300.0, 9.0), 8.0);
    }

    #[test]
    fn the_moving_average_is_the_trailing_mean() {
        assert_eq!(moving_average(&[1.0, 3.0, 5.0, 7.0], 2), vec![1.0, 2.0, 4.0, 6.0]);
        assert_eq!(moving_average(&[2.0, 4.0], 10), vec![2.0, 3.0]);
        assert!(moving_average(&[], 3).is_empty());
        // Against the definition, on a longer series.
        let v: Vec<f64> = (0..200).map(|i| ((i * 37) % 11) as f64 - 5.0).collect();
        let w = 7;
        for (i, m) in moving_average(&v, w).iter().enumerate() {
            let from = (i + 1).saturating_sub(w);
            let want = v[from..=i].iter().sum::<f64>() / (i + 1 - from) as f64;
            assert!((m - want).abs() < 1e-12, "{i}");
        }
    }

    #[test]
    fn thinning_keeps_at_most_max_points_and_the_ends() {
        assert_eq!(thinned(5), vec![0, 1, 2, 3, 4]);
        for n in [MAX_POINTS + 1, 10_000, 1_000_003] {
            let idx = thinned(n);
            assert!(idx.len() <= MAX_POINTS + 1, "{n}: {}", idx.len());
            assert_eq!(idx[0], 0);
            assert_eq!(*idx.last().unwrap(), n - 1);
            assert!(idx.windows(2).all(|w| w[0] < w[1]));
        }
    }

    #[test]
    fn downsampling_averages_buckets() {
        let v: Vec<f64> = (0..10).map(f64::from).collect();
        assert_eq!(downsample(&v, 20).len(), 10);
        let d = downsample(&v, 5);
        assert_eq!(d, vec![(0.5, 0.5), (2.5, 2.5), (4.5, 4.5), (6.5, 6.5), (8.5, 8.5)]);
    }

    #[test]
    fn ranges_are_padded_and_never_empty() {
        assert_eq!(padded_range(std::iter::empty(), false), (0.0, 1.0));
        let (lo, hi) = padded_range([&[2.0, 2.0][..]].into_iter(), false);
        assert!(lo < 2.0 && hi > 2.0);
        let (lo, _) = padded_range([&[3.0, 5.0, f64::NAN][..]].into_iter(), true);
        assert_eq!(lo, 0.0);
        assert_eq!(tail_mean(&[1.0, 2.0, 3.0], 2), Some(2.5));
        assert_eq!(tail_mean(&[], 2), None);
    }
}
