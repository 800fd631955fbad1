//! exp, ln, expm1 and tanh in plain f64 arithmetic (and the portable sin and
//! cos of [`crate::cartpole::trig`]), so that code whose results must replay
//! bit for bit — a seeded learning run on the command line and the same run
//! in the browser — computes the same bits on every platform.
//!
//! `f64::exp` and friends call the platform's libm: glibc natively, Rust's
//! port of musl/FreeBSD on wasm32, and the two round differently in the last
//! bit for some arguments; after a few hundred updates of a policy that one
//! ulp is another action, and the runs part. These functions are FreeBSD
//! msun's algorithms (`e_exp.c`, `e_log.c`, `s_expm1.c`, `s_tanh.c`), written
//! out here in Rust with msun's constants; only +, −, ×, ÷ and bit
//! manipulation are used (each IEEE-754 correctly rounded, so the same on
//! every target; Rust never fuses a multiply and an add on its own).
//!
//! The algorithms, in the notes' style:
//! - **exp**: x = k ln 2 + r with |r| ≤ ln 2 / 2 (ln 2 split into a high part
//!   with trailing zero bits, so k · ln2_hi is exact, and a low part);
//!   e^r = 1 + 2r / (R(r) − r) with R(r) = r (e^r + 1)/(e^r − 1) ≈ 2 + P(r²) a
//!   degree-5 Remez polynomial; e^x = 2^k e^r. Error < 1 ulp.
//! - **ln**: x = 2^k (1 + f) with √2/2 < 1 + f < √2; s = f/(2 + f), so
//!   ln(1 + f) = 2s + 2s³/3 + 2s⁵/5 + … = f − (f²/2 − s (f²/2 + R(s²))),
//!   R a degree-7 Remez polynomial; ln x = k ln 2 + ln(1 + f). Error < 1 ulp.
//! - **expm1** (e^x − 1 without the cancellation near 0): the same reduction,
//!   and a rational approximation in r²/2 on the reduced range.
//! - **tanh**: msun's 1 − 2/(expm1(2|x|) + 2) for 0.55 ≤ |x| < 22, ±1
//!   beyond, x itself for |x| < 2⁻²⁸; for 2⁻²⁸ ≤ |x| < 0.55 (where msun's
//!   −t/(t + 2), t = expm1(−2|x|), is off by up to 2 ulps) the Taylor series
//!   x − x³/3 + 2x⁵/15 − … to x³⁹; odd in x.
//!
//! Origin: FreeBSD /usr/src/lib/msun/src/{e_exp.c, e_log.c, s_expm1.c,
//! s_tanh.c}:
//!
//! ```text
//! Copyright (C) 1993 by Sun Microsystems, Inc. All rights reserved.
//! (e_exp.c: Copyright (C) 2004 by Sun Microsystems, Inc.)
//! Developed at SunPro, a Sun Microsystems, Inc. business.
//! Permission to use, copy, modify, and distribute this
//! software is freely granted, provided that this notice
//! is preserved.
//! ```
#![allow(
    clippy::excessive_precision,
    clippy::unreadable_literal,
    clippy::approx_constant // msun's constants, exactly as msun writes them
)]

pub use crate::cartpole::trig::{cos, sin};

/// ln 2, high part: its last 32 bits are zero, so k · LN2_HI is exact for |k| < 2^11.
const LN2_HI: f64 = 6.93147180369123816490e-01; /* 0x3fe62e42, 0xfee00000 */
/// ln 2 − LN2_HI.
const LN2_LO: f64 = 1.90821492927058770002e-10; /* 0x3dea39ef, 0x35793c76 */
/// 1 / ln 2.
const INV_LN2: f64 = 1.44269504088896338700e+00; /* 0x3ff71547, 0x652b82fe */
/// exp overflows above this (ln of the largest double).
const EXP_OVERFLOW: f64 = 7.09782712893383973096e+02; /* 0x40862E42, 0xFEFA39EF */
/// exp underflows to 0 below this (ln of half the smallest subnormal).
const EXP_UNDERFLOW: f64 = -7.45133219101941108420e+02; /* 0xc0874910, 0xD52D3051 */
/// 2^-1000, for scaling results into the subnormal range.
const TWO_M1000: f64 = 9.33263618503218878990e-302; /* 0x01700000, 0 */
/// 2^54, for scaling subnormal arguments of ln.
const TWO54: f64 = 1.80143985094819840000e+16; /* 0x43500000, 0 */

// exp: R(r²) = r (e^r + 1)/(e^r − 1) ≈ 2 + P1 r² + … + P5 r¹⁰ on [0, 0.347²].
const P1: f64 = 1.66666666666666019037e-01; /* 0x3FC55555, 0x5555553E */
const P2: f64 = -2.77777777770155933842e-03; /* 0xBF66C16C, 0x16BEBD93 */
const P3: f64 = 6.61375632143793436117e-05; /* 0x3F11566A, 0xAF25DE2C */
const P4: f64 = -1.65339022054652515390e-06; /* 0xBEBBBD41, 0xC5D26BF1 */
const P5: f64 = 4.13813679705723846039e-08; /* 0x3E663769, 0x72BEA4D0 */

// ln: R(z) = Lg1 s² + … + Lg7 s¹⁴ ≈ 2s³/3 + 2s⁵/5 + … over s in [0, 0.1716].
const LG1: f64 = 6.666666666666735130e-01; /* 3FE55555 55555593 */
const LG2: f64 = 3.999999999940941908e-01; /* 3FD99999 9997FA04 */
const LG3: f64 = 2.857142874366239149e-01; /* 3FD24924 94229359 */
const LG4: f64 = 2.222219843214978396e-01; /* 3FCC71C5 1D8E78AF */
const LG5: f64 = 1.818357216161805012e-01; /* 3FC74664 96CB03DE */
const LG6: f64 = 1.531383769920937332e-01; /* 3FC39A09 D078C69F */
const LG7: f64 = 1.479819860511658591e-01; /* 3FC2F112 DF3E5244 */

// expm1: the scaled coefficients of its rational approximation in z = r²/2.
const Q1: f64 = -3.33333333333331316428e-02; /* BFA11111 111110F4 */
const Q2: f64 = 1.58730158725481460165e-03; /* 3F5A01A0 19FE5585 */
const Q3: f64 = -7.93650757867487942473e-05; /* BF14CE19 9EAADBB7 */
const Q4: f64 = 4.00821782732936239552e-06; /* 3ED0CFCA 86E65239 */
const Q5: f64 = -2.01099218183624371326e-07; /* BE8AFDB7 6E09C32D */

// tanh for |x| < 0.55: its Taylor series x + c3 x³ + … + c39 x³⁹ (the
// coefficients 2^2n (2^2n − 1) B_2n / (2n)!, rounded to double); the first
// omitted term is below 10⁻¹⁸ of the sum there. This replaces msun's
// −t/(t + 2), t = expm1(−2|x|), on that range, which is off by up to 2 ulps.
const TANH_SERIES: [f64; 19] = [
    -3.33333333333333333333e-1,
    1.33333333333333333333e-1,
    -5.3968253968253968254e-2,
    2.18694885361552028219e-2,
    -8.86323552990219656886e-3,
    3.59212803657248101693e-3,
    -1.45583438705131826825e-3,
    5.90027440945585981378e-4,
    -2.39129114243552481486e-4,
    9.6915379569294503256e-5,
    -3.92783238833168340534e-5,
    1.59189050693289647407e-5,
    -6.45168921565543076319e-6,
    2.61477115129075455426e-6,
    -1.05972683201046543509e-6,
    4.29491107827380585482e-7,
    -1.74066189635716477799e-7,
    7.05463694640096832521e-8,
    -2.85913666230525390833e-8,
];

/// The high 32 bits of x.
#[inline(always)]
fn high_word(x: f64) -> u32 {
    (x.to_bits() >> 32) as u32
}

/// The low 32 bits of x.
#[inline(always)]
fn low_word(x: f64) -> u32 {
    x.to_bits() as u32
}

/// The double with these high and low words.
#[inline(always)]
fn from_words(high: u32, low: u32) -> f64 {
    f64::from_bits(((high as u64) << 32) | low as u64)
}

/// x with its high word replaced.
#[inline(always)]
fn with_high_word(x: f64, high: u32) -> f64 {
    from_words(high, low_word(x))
}

/// 2^k as a double, for −1022 ≤ k ≤ 1023.
#[inline(always)]
fn two_to(k: i32) -> f64 {
    from_words((0x3ff + k) as u32 * (1 << 20), 0)
}

/// e^x, the same bits on every platform (FreeBSD msun's `e_exp.c`).
pub fn exp(x: f64) -> f64 {
    let hx_signed = high_word(x);
    let negative = hx_signed >> 31 != 0;
    let hx = hx_signed & 0x7fff_ffff;

    // Non-finite, overflowing and underflowing arguments.
    if hx >= 0x4086_2E42 {
        if hx >= 0x7ff0_0000 {
            if (hx & 0xfffff) | low_word(x) != 0 {
                return x + x; // NaN
            }
            return if negative { 0.0 } else { x }; // e^+∞ = +∞, e^−∞ = 0
        }
        if x > EXP_OVERFLOW {
            return f64::INFINITY;
        }
        if x < EXP_UNDERFLOW {
            return 0.0;
        }
    }

    // Argument reduction: x = k ln 2 + (hi − lo).
    let (hi, lo, k);
    let r;
    if hx > 0x3fd6_2e42 {
        // |x| > ln 2 / 2
        if hx < 0x3FF0_A2B2 {
            // and |x| < 1.5 ln 2: k = ±1
            if negative {
                hi = x + LN2_HI;
                lo = -LN2_LO;
                k = -1;
            } else {
                hi = x - LN2_HI;
                lo = LN2_LO;
                k = 1;
            }
        } else {
            let half = if negative { -0.5 } else { 0.5 };
            k = (INV_LN2 * x + half) as i32;
            let t = k as f64;
            hi = x - t * LN2_HI; // exact
            lo = t * LN2_LO;
        }
        r = hi - lo;
    } else if hx < 0x3e30_0000 {
        // |x| < 2^-28: e^x = 1 + x to within half an ulp.
        return 1.0 + x;
    } else {
        k = 0;
        hi = 0.0;
        lo = 0.0;
        r = x;
    }

    // e^r = 1 + 2r/(R − r) = 1 + r + r c/(2 − c), c = r − r² P(r²).
    let t = r * r;
    let c = r - t * (P1 + t * (P2 + t * (P3 + t * (P4 + t * P5))));
    if k == 0 {
        return 1.0 - ((r * c) / (c - 2.0) - r);
    }
    let y = 1.0 - ((lo - (r * c) / (2.0 - c)) - hi);
    if k >= -1021 {
        if k == 1024 {
            return y * 2.0 * f64::from_bits(0x7fe0_0000_0000_0000); // 2^1023
        }
        y * two_to(k)
    } else {
        y * two_to(k + 1000) * TWO_M1000
    }
}

/// The natural logarithm ln x, the same bits on every platform (FreeBSD
/// msun's `e_log.c`): −∞ at 0, NaN below 0, +∞ at +∞.
pub fn ln(x: f64) -> f64 {
    let mut hx = high_word(x) as i32;
    let lx = low_word(x);
    let mut x = x;
    let mut k: i32 = 0;
    if hx < 0x0010_0000 {
        // x < 2^-1022: zero, negative, or subnormal.
        if ((hx & 0x7fff_ffff) as u32 | lx) == 0 {
            return f64::NEG_INFINITY;
        }
        if hx < 0 {
            return f64::NAN;
        }
        k -= 54;
        x *= TWO54;
        hx = high_word(x) as i32;
    }
    if hx >= 0x7ff0_0000 {
        return x + x; // +∞ or NaN
    }
    k += (hx >> 20) - 1023;
    hx &= 0x000f_ffff;
    // Normalise x or x/2 into [√2/2, √2).
    let i = (hx + 0x95f64) & 0x10_0000;
    x = with_high_word(x, (hx | (i ^ 0x3ff0_0000)) as u32);
    k += i >> 20;
    let f = x - 1.0;
    let dk = k as f64;
    if (0x000f_ffff & (2 + hx)) < 3 {
        // −2^-20 ≤ f < 2^-20
        if f == 0.0 {
            return if k == 0 { 0.0 } else { dk * LN2_HI + dk * LN2_LO };
        }
        let r = f * f * (0.5 - 0.33333333333333333 * f);
        return if k == 0 {
            f - r
        } else {
            dk * LN2_HI - ((r - dk * LN2_LO) - f)
        };
    }
    let s = f / (2.0 + f);
    let z = s * s;
    let w = z * z;
    let t1 = w * (LG2 + w * (LG4 + w * LG6));
    let t2 = z * (LG1 + w * (LG3 + w * (LG5 + w * LG7)));
    let r = t2 + t1;
    let far = ((hx - 0x6147a) | (0x6b851 - hx)) > 0;
    if far {
        let hfsq = 0.5 * f * f;
        if k == 0 {
            f - (hfsq - s * (hfsq + r))
        } else {
            dk * LN2_HI - ((hfsq - (s * (hfsq + r) + dk * LN2_LO)) - f)
        }
    } else if k == 0 {
        f - s * (f - r)
    } else {
        dk * LN2_HI - ((s * (f - r) - dk * LN2_LO) - f)
    }
}

/// e^x − 1, accurate near 0, the same bits on every platform (FreeBSD
/// msun's `s_expm1.c`).
pub fn expm1(x: f64) -> f64 {
    let hx_signed = high_word(x);
    let negative = hx_signed >> 31 != 0;
    let hx = hx_signed & 0x7fff_ffff;

    // Huge and non-finite arguments.
    if hx >= 0x4043_687A {
        // |x| ≥ 56 ln 2
        if hx >= 0x4086_2E42 {
            if hx >= 0x7ff0_0000 {
                if (hx & 0xfffff) | low_word(x) != 0 {
                    return x + x; // NaN
                }
                return if negative { -1.0 } else { x };
            }
            if x > EXP_OVERFLOW {
                return f64::INFINITY;
            }
        }
        if negative {
            return -1.0; // e^x < 2^-56: −1 to within half an ulp
        }
    }

    // Argument reduction.
    let k: i32;
    let (r, c);
    if hx > 0x3fd6_2e42 {
        // |x| > ln 2 / 2
        let (hi, lo);
        if hx < 0x3FF0_A2B2 {
            if negative {
                hi = x + LN2_HI;
                lo = -LN2_LO;
                k = -1;
            } else {
                hi = x - LN2_HI;
                lo = LN2_LO;
                k = 1;
            }
        } else {
            let half = if negative { -0.5 } else { 0.5 };
            k = (INV_LN2 * x + half) as i32;
            let t = k as f64;
            hi = x - t * LN2_HI;
            lo = t * LN2_LO;
        }
        r = hi - lo;
        c = (hi - r) - lo;
    } else if hx < 0x3c90_0000 {
        return x; // |x| < 2^-54
    } else {
        k = 0;
        r = x;
        c = 0.0;
    }

    // r is now in the primary range.
    let hfx = 0.5 * r;
    let hxs = r * hfx;
    let r1 = 1.0 + hxs * (Q1 + hxs * (Q2 + hxs * (Q3 + hxs * (Q4 + hxs * Q5))));
    let t = 3.0 - r1 * hfx;
    let mut e = hxs * ((r1 - t) / (6.0 - r * t));
    if k == 0 {
        return r - (r * e - hxs);
    }
    e = r * (e - c) - c;
    e -= hxs;
    if k == -1 {
        return 0.5 * (r - e) - 0.5;
    }
    if k == 1 {
        return if r < -0.25 {
            -2.0 * (e - (r + 0.5))
        } else {
            1.0 + 2.0 * (r - e)
        };
    }
    if k <= -2 || k > 56 {
        let mut y = 1.0 - (e - r);
        if k == 1024 {
            y = y * 2.0 * f64::from_bits(0x7fe0_0000_0000_0000);
        } else {
            y *= two_to(k);
        }
        return y - 1.0;
    }
    if k < 20 {
        let t = from_words(0x3ff0_0000 - (0x20_0000 >> k), 0); // 1 − 2^-k
        (t - (e - r)) * two_to(k)
    } else {
        let t = from_words(((0x3ff - k) << 20) as u32, 0); // 2^-k
        ((r - (e + t)) + 1.0) * two_to(k)
    }
}

/// tanh x, the same bits on every platform (FreeBSD msun's `s_tanh.c`).
pub fn tanh(x: f64) -> f64 {
    let jx = high_word(x);
    let ix = jx & 0x7fff_ffff;
    let negative = jx >> 31 != 0;
    if ix >= 0x7ff0_0000 {
        // ±∞ → ±1, NaN → NaN
        return if negative { 1.0 / x - 1.0 } else { 1.0 / x + 1.0 };
    }
    let z = if ix < 0x4036_0000 {
        // |x| < 22
        if ix < 0x3e30_0000 {
            return x; // |x| < 2^-28
        }
        if ix >= 0x3fe1_9999 {
            // |x| ≥ 0.55
            let t = expm1(2.0 * x.abs());
            1.0 - 2.0 / (t + 2.0)
        } else {
            // x + x z P(z), z = x², by Horner from the highest power.
            let a = x.abs();
            let z = a * a;
            let p = TANH_SERIES.iter().rev().fold(0.0, |acc, c| acc * z + c);
            a + a * (z * p)
        }
    } else {
        1.0 // |x| ≥ 22: tanh x rounds to ±1
    };
    if negative {
        -z
    } else {
        z
    }
}

/// The logistic function σ(z) = 1/(1 + e^−z), portable.
#[inline]
pub fn sigmoid(z: f64) -> f64 {
    1.0 / (1.0 + exp(-z))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The distance in ulps between two doubles of the same sign.
    fn ulps(a: f64, b: f64) -> u64 {
        if a == b || (a.is_nan() && b.is_nan()) {
            return 0;
        }
        // Map the bit patterns onto a monotone integer line.
        let key = |x: f64| {
            let b = x.to_bits() as i64;
            if b < 0 {
                i64::MIN - b
            } else {
                b
            }
        };
        key(a).abs_diff(key(b))
    }

    /// Arguments spread over [low, high]: an even grid plus xoshiro-style
    /// scrambled points (a fixed LCG, so the set is the same every run).
    fn arguments(low: f64, high: f64, n: usize) -> Vec<f64> {
        let mut state = 0x9E37_79B9_7F4A_7C15u64;
        let mut out = Vec::with_capacity(2 * n + 1);
        for i in 0..=n {
            out.push(low + (high - low) * i as f64 / n as f64);
        }
        for _ in 0..n {
            state = state
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            let u = (state >> 11) as f64 / (1u64 << 53) as f64;
            out.push(low + (high - low) * u);
        }
        out
    }

    fn check(name: &str, ours: fn(f64) -> f64, theirs: fn(f64) -> f64, xs: &[f64], max_ulps: u64) -> usize {
        let mut differ = 0;
        for &x in xs {
            let (a, b) = (ours(x), theirs(x));
            let d = ulps(a, b);
            assert!(d <= max_ulps, "{name}({x:e}) = {a:e}, std {b:e}: {d} ulps");
            differ += (d != 0) as usize;
        }
        differ
    }

    #[test]
    fn exp_agrees_with_std_to_an_ulp() {
        let mut xs = arguments(-745.0, 709.7, 200_000);
        xs.extend(arguments(-2.0, 2.0, 200_000));
        xs.extend(arguments(-1e-6, 1e-6, 10_000));
        // glibc's exp is correctly rounded almost always; msun's is within
        // an ulp, and about one result in ten is the other neighbour.
        let differ = check("exp", exp, f64::exp, &xs, 1);
        assert!(differ < xs.len() / 5, "{differ} of {}", xs.len());
    }

    #[test]
    fn ln_agrees_with_std_to_an_ulp() {
        let mut xs = arguments(1e-300, 1e300, 100_000);
        xs.extend(arguments(0.0, 4.0, 200_000));
        xs.extend(arguments(0.999, 1.001, 100_000));
        // Every binade, including the subnormal ones.
        xs.extend((-1074..1024).map(|e| 1.37 * 2f64.powi(e)));
        xs.retain(|&x| x > 0.0);
        let differ = check("ln", ln, f64::ln, &xs, 1);
        assert!(differ < xs.len() / 20, "{differ} of {}", xs.len());
    }

    #[test]
    fn expm1_and_tanh_agree_with_std_to_an_ulp() {
        let mut xs = arguments(-40.0, 40.0, 200_000);
        xs.extend(arguments(-1.0, 1.0, 200_000));
        xs.extend(arguments(-1e-9, 1e-9, 10_000));
        xs.extend(arguments(-745.0, 709.0, 10_000));
        check("expm1", expm1, f64::exp_m1, &xs, 1);
        // glibc's tanh is itself up to 2 ulps from the correctly rounded
        // value (1803 of 10 000 arguments in [−3, 3] not correctly rounded,
        // against mpmath at 120 bits, measured once); ours is within 1 ulp
        // of it (775 of the 10 000 not correctly rounded, none off by 2), so
        // the two may differ by 2, and the table below checks ours against
        // the truth.
        check("tanh", tanh, f64::tanh, &xs, 2);
    }

    /// A golden table, unavoidably: tanh x correctly rounded, computed with
    /// mpmath at 120 bits (the arguments where msun's and glibc's tanh are
    /// off by 2 ulps, the branch boundaries, and random points).
    const TANH_TRUTH: [(f64, f64); 48] = [
        (-0.11331933520833104, -0.11283675902165324),
        (0.9996000000000009, 0.761426115036489),
        (1e-05, 9.999999999666668e-06),
        (0.3, 0.2913126124515909),
        (0.5493, 0.49999539173530155),
        (0.55, 0.5005202111902353),
        (0.5500000000000002, 0.5005202111902354),
        (0.7, 0.6043677771171635),
        (1.0, 0.7615941559557649),
        (2.5, 0.9866142981514303),
        (10.0, 0.9999999958776927),
        (21.9, 1.0),
        (3.593794967370198, 0.9984893245002237),
        (1.6948627527666884, 0.934763768716292),
        (-2.697965850743299, -0.9909709602934593),
        (-0.5349135358107996, -0.48912805648119595),
        (-3.3102459299962774, -0.9973379973601262),
        (-0.005623697607991968, -0.005623638323769018),
        (0.6994717927281975, 0.6040323960170281),
        (-0.03291540315969696, -0.03290352119894212),
        (0.013976207715656856, 0.013975297775454367),
        (-3.5906437414828303, -0.9984797807347418),
        (-1.3321912532120452, -0.8697838686882827),
        (0.009836400009875868, 0.009836082782628855),
        (-0.008679784534143547, -0.008679566566268086),
        (-0.3354941549181714, -0.32344884594848633),
        (-1.1693649072547083, -0.8240684686291225),
        (1.2555528657832462, 0.8498334300050688),
        (-0.042481919469024756, -0.042456382006388474),
        (-0.5547197193126513, -0.5040491814042825),
        (-1.274046281177169, -0.8548905334487696),
        (-0.9857094038351318, -0.7555268509280408),
        (2.416338274632664, 0.984195538220215),
        (1.371530783978154, 0.8790405901857022),
        (0.5229672005216922, 0.4799868573794674),
        (-2.5241550426557673, -0.9872415637185815),
        (-0.02680097116950239, -0.026794556037779953),
        (1.1033254704630877, 0.8016903593528734),
        (2.128361721140256, 0.9720585903979523),
        (1.483324347463116, 0.9020889592927602),
        (-0.05575811197979954, -0.05570040037046662),
        (0.10884998255405197, 0.10842211382174007),
        (0.0923971951038807, 0.0921351508603319),
        (0.7113180086735755, 0.6115026563670676),
        (-2.3382744378456457, -0.9815496088165461),
        (0.46273288505007515, 0.43230896761450555),
        (1.4131022032393388, 0.8881510878022046),
        (0.018913372844521863, 0.018911117963869243),
    ];

    #[test]
    fn tanh_is_within_an_ulp_of_the_truth() {
        for (x, want) in TANH_TRUTH {
            assert!(ulps(tanh(x), want) <= 1, "tanh({x}) = {}, truth {want}", tanh(x));
        }
    }

    #[test]
    fn special_values() {
        // exp
        assert_eq!(exp(0.0), 1.0);
        assert_eq!(exp(-0.0), 1.0);
        assert_eq!(exp(f64::INFINITY), f64::INFINITY);
        assert_eq!(exp(f64::NEG_INFINITY), 0.0);
        assert!(exp(f64::NAN).is_nan());
        assert_eq!(exp(710.0), f64::INFINITY);
        assert_eq!(exp(-746.0), 0.0);
        assert_eq!(exp(1e-300), 1.0);
        assert!(ulps(exp(1.0), std::f64::consts::E) <= 1); // msun's e is one ulp high
        assert_eq!(exp(709.78), 709.78f64.exp());
        assert_eq!(exp(-740.0), (-740.0f64).exp()); // subnormal result
                                                    // ln
        assert_eq!(ln(1.0), 0.0);
        assert_eq!(ln(0.0), f64::NEG_INFINITY);
        assert_eq!(ln(-0.0), f64::NEG_INFINITY);
        assert!(ln(-1.0).is_nan() && ln(f64::NAN).is_nan() && ln(f64::NEG_INFINITY).is_nan());
        assert_eq!(ln(f64::INFINITY), f64::INFINITY);
        assert_eq!(ln(std::f64::consts::E), 1.0);
        assert_eq!(ln(f64::MAX), f64::MAX.ln());
        assert_eq!(ln(f64::MIN_POSITIVE), f64::MIN_POSITIVE.ln());
        assert_eq!(ln(5e-324), 5e-324f64.ln()); // the smallest subnormal
                                                // expm1
        assert_eq!(expm1(0.0), 0.0);
        assert_eq!(expm1(-0.0).to_bits(), (-0.0f64).to_bits());
        assert_eq!(expm1(f64::INFINITY), f64::INFINITY);
        assert_eq!(expm1(f64::NEG_INFINITY), -1.0);
        assert_eq!(expm1(-100.0), -1.0);
        assert_eq!(expm1(1e-300), 1e-300);
        assert!(expm1(f64::NAN).is_nan());
        // tanh
        assert_eq!(tanh(0.0), 0.0);
        assert_eq!(tanh(-0.0).to_bits(), (-0.0f64).to_bits());
        assert_eq!(tanh(f64::INFINITY), 1.0);
        assert_eq!(tanh(f64::NEG_INFINITY), -1.0);
        assert_eq!(tanh(30.0), 1.0);
        assert_eq!(tanh(-1e300), -1.0);
        assert_eq!(tanh(1e-300), 1e-300);
        assert!(tanh(f64::NAN).is_nan());
        // Odd and even symmetries hold exactly.
        for x in arguments(0.0, 25.0, 1000) {
            assert_eq!(tanh(-x), -tanh(x));
        }
        // sigmoid
        assert_eq!(sigmoid(0.0), 0.5);
        assert_eq!(sigmoid(1000.0), 1.0);
        assert_eq!(sigmoid(-1000.0), 0.0);
    }

    #[test]
    fn exp_and_ln_are_inverse_to_a_few_ulps() {
        for x in arguments(-700.0, 700.0, 20_000) {
            let back = ln(exp(x));
            assert!((back - x).abs() <= 4.0 * f64::EPSILON * x.abs().max(1.0), "{x}: {back}");
        }
    }
}
