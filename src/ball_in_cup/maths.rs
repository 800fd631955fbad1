//! The few numerical helpers of the ball-in-a-cup module: a 2-D vector, the
//! portable-maths switch points, a Gaussian draw, and a small dense linear
//! solver for the least-squares fits (teach-in, the finite-difference
//! gradient).
//!
//! **Portability.** A learning run must replay bit for bit from its seed in
//! the browser (wasm32) and on the command line. `+ − × ÷` and `sqrt` are
//! correctly rounded everywhere; the platforms' `exp`, `ln` and `cos` are not
//! (glibc and wasm32's libm differ in the last bit for some arguments). So
//! `cos` comes from [`crate::cartpole::trig`] and `exp` and `ln` from
//! [`crate::math`] (FreeBSD's msun in plain f64 arithmetic, bit-identical
//! everywhere), through the two functions [`exp`] and [`ln`] below, the
//! module's only calls of a transcendental function.

use crate::rng::unit;
use rand::RngCore;
use serde::{Deserialize, Serialize};

/// eˣ, portable ([`crate::math::exp`]): the module's one exponential (basis
/// functions, phase, reward).
#[inline]
pub fn exp(x: f64) -> f64 {
    crate::math::exp(x)
}

/// ln x, portable ([`crate::math::ln`]): the module's one logarithm (the
/// Gaussian draw).
#[inline]
pub fn ln(x: f64) -> f64 {
    crate::math::ln(x)
}

/// A standard normal draw by Box–Muller from two [`unit`] draws (two
/// `next_u64`), with the portable cosine.
pub fn standard_normal<R: RngCore + ?Sized>(rng: &mut R) -> f64 {
    // u1 in (0, 1] so that ln u1 is finite.
    let u1 = 1.0 - unit(rng);
    let u2 = unit(rng);
    (-2.0 * ln(u1)).sqrt() * crate::cartpole::trig::cos(std::f64::consts::TAU * u2)
}

/// A point or a velocity in the vertical plane: x to the right, y up (m, m/s).
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct Vec2 {
    pub x: f64,
    pub y: f64,
}

impl Vec2 {
    pub const ZERO: Vec2 = Vec2 { x: 0.0, y: 0.0 };

    #[inline]
    pub const fn new(x: f64, y: f64) -> Vec2 {
        Vec2 { x, y }
    }
    #[inline]
    pub fn dot(self, o: Vec2) -> f64 {
        self.x * o.x + self.y * o.y
    }
    #[inline]
    pub fn norm(self) -> f64 {
        self.dot(self).sqrt()
    }
    #[inline]
    pub fn scale(self, k: f64) -> Vec2 {
        Vec2::new(self.x * k, self.y * k)
    }
    pub fn is_finite(self) -> bool {
        self.x.is_finite() && self.y.is_finite()
    }
    /// `[x, y]`, the command line's JSON form.
    pub fn to_array(self) -> [f64; 2] {
        [self.x, self.y]
    }
}

impl std::ops::Add for Vec2 {
    type Output = Vec2;
    #[inline]
    fn add(self, o: Vec2) -> Vec2 {
        Vec2::new(self.x + o.x, self.y + o.y)
    }
}

impl std::ops::Sub for Vec2 {
    type Output = Vec2;
    #[inline]
    fn sub(self, o: Vec2) -> Vec2 {
        Vec2::new(self.x - o.x, self.y - o.y)
    }
}

/// Solves the n × n system A x = b (A row-major, `a.len() == n * n`) by
/// Gaussian elimination with partial pivoting; `None` when A is (numerically)
/// singular or the result is not finite.
pub fn solve_dense(mut a: Vec<f64>, mut b: Vec<f64>) -> Option<Vec<f64>> {
    let n = b.len();
    if a.len() != n * n || n == 0 {
        return None;
    }
    let scale = a.iter().map(|v| v.abs()).fold(0.0, f64::max);
    if !(scale > 0.0 && scale.is_finite()) {
        return None;
    }
    for col in 0..n {
        let pivot = (col..n).max_by(|&p, &q| a[p * n + col].abs().total_cmp(&a[q * n + col].abs()))?;
        if a[pivot * n + col].abs() <= 1e-12 * scale {
            return None;
        }
        if pivot != col {
            for k in 0..n {
                a.swap(col * n + k, pivot * n + k);
            }
            b.swap(col, pivot);
        }
        for row in col + 1..n {
            let f = a[row * n + col] / a[col * n + col];
            if f != 0.0 {
                for k in col..n {
                    a[row * n + k] -= f * a[col * n + k];
                }
                b[row] -= f * b[col];
            }
        }
    }
    let mut x = vec![0.0; n];
    for i in (0..n).rev() {
        let s: f64 = (i + 1..n).map(|k| a[i * n + k] * x[k]).sum();
        x[i] = (b[i] - s) / a[i * n + i];
    }
    x.iter().all(|v| v.is_finite()).then_some(x)
}

/// The least-squares solution of X β ≈ y with a ridge term, from the normal
/// equations (XᵀX + λ I) β = Xᵀ y. `rows` are the rows of X (all of length
/// n); `None` when the system is singular.
pub fn least_squares(rows: &[Vec<f64>], y: &[f64], ridge: f64) -> Option<Vec<f64>> {
    let n = rows.first()?.len();
    let mut a = vec![0.0; n * n];
    let mut b = vec![0.0; n];
    for (row, &target) in rows.iter().zip(y) {
        debug_assert_eq!(row.len(), n);
        for i in 0..n {
            if row[i] == 0.0 {
                continue;
            }
            for k in 0..n {
                a[i * n + k] += row[i] * row[k];
            }
            b[i] += row[i] * target;
        }
    }
    for i in 0..n {
        a[i * n + i] += ridge;
    }
    solve_dense(a, b)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::rng::LabRng;

    #[test]
    fn solves_a_known_system() {
        // [[2, 1], [1, 3]] x = [3, 5] → x = (0.8, 1.4).
        let x = solve_dense(vec![2.0, 1.0, 1.0, 3.0], vec![3.0, 5.0]).unwrap();
        assert!((x[0] - 0.8).abs() < 1e-12 && (x[1] - 1.4).abs() < 1e-12);
        assert!(solve_dense(vec![1.0, 2.0, 2.0, 4.0], vec![1.0, 2.0]).is_none());
        assert!(solve_dense(vec![0.0; 4], vec![1.0, 2.0]).is_none());
    }

    #[test]
    fn least_squares_recovers_an_exact_line() {
        let rows: Vec<Vec<f64>> = (0..10).map(|i| vec![1.0, i as f64]).collect();
        let y: Vec<f64> = (0..10).map(|i| 2.0 - 0.5 * i as f64).collect();
        let beta = least_squares(&rows, &y, 0.0).unwrap();
        assert!((beta[0] - 2.0).abs() < 1e-10 && (beta[1] + 0.5).abs() < 1e-10);
    }

    #[test]
    fn normal_draws_have_mean_zero_and_unit_variance() {
        let mut rng = LabRng::new(3);
        let n = 100_000;
        let draws: Vec<f64> = (0..n).map(|_| standard_normal(&mut rng)).collect();
        let mean = draws.iter().sum::<f64>() / n as f64;
        let var = draws.iter().map(|d| (d - mean) * (d - mean)).sum::<f64>() / n as f64;
        assert!(mean.abs() < 0.01, "{mean}");
        assert!((var - 1.0).abs() < 0.02, "{var}");
    }
}
