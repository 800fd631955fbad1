//! Typed numbers: the one parser behind every number a person types into
//! RL Lab (the typed twin of each slider, the whole-number fields), and the
//! short way numbers are quoted back in messages.
//!
//! Accepted: an optional sign (`-`, `+` or the typographic minus `−`), digits
//! with one decimal point (`.`, or `,` as in German and Slovenian, where the
//! text has no `.`), an optional exponent; surrounding white space is
//! ignored. A value must be finite and lie in the field's range, with its
//! unit; whole-number fields refuse fractions instead of rounding them.

use std::fmt;
use thiserror::Error;

/// What a field accepts.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct NumberSpec {
    pub min: f64,
    pub max: f64,
    /// The minimum itself is excluded: (min, max].
    pub min_exclusive: bool,
    /// Only whole numbers.
    pub whole: bool,
    /// The unit as printed after a number ("°", " m", " kg"); empty for none.
    pub unit: &'static str,
}

impl NumberSpec {
    /// A real number in [min, max].
    pub const fn range(min: f64, max: f64) -> NumberSpec {
        NumberSpec {
            min,
            max,
            min_exclusive: false,
            whole: false,
            unit: "",
        }
    }
    /// A whole number in [min, max].
    pub const fn whole(min: f64, max: f64) -> NumberSpec {
        NumberSpec {
            min,
            max,
            min_exclusive: false,
            whole: true,
            unit: "",
        }
    }
    pub const fn with_unit(self, unit: &'static str) -> NumberSpec {
        NumberSpec { unit, ..self }
    }
    pub const fn min_exclusive(self) -> NumberSpec {
        NumberSpec {
            min_exclusive: true,
            ..self
        }
    }
    /// Whether `v` is allowed.
    pub fn admits(&self, v: f64) -> bool {
        let above = if self.min_exclusive {
            v > self.min
        } else {
            v >= self.min
        };
        v.is_finite() && above && v <= self.max && (!self.whole || v.fract() == 0.0)
    }
    /// The range as a person writes it: "[0, 1]", "(0°, 90°]".
    pub fn describe(&self) -> String {
        format!(
            "{}{}{u}, {}{u}]",
            if self.min_exclusive { "(" } else { "[" },
            short(self.min),
            short(self.max),
            u = self.unit
        )
    }
}

/// Why a typed number was refused.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum NumberError {
    Empty,
    NotANumber { text: String, whole: bool },
    NotWhole { value: f64 },
    OutOfRange { value: f64, spec: NumberSpec },
}

impl crate::i18n::Localize for NumberError {
    fn text(&self) -> crate::i18n::Text {
        use crate::i18n::Text;
        match self {
            NumberError::Empty => Text::new("error-number-empty"),
            NumberError::NotANumber { text, whole: false } => Text::new("error-number-nan").arg("text", text.as_str()),
            NumberError::NotANumber { text, whole: true } => {
                Text::new("error-number-not-whole-text").arg("text", text.as_str())
            }
            NumberError::NotWhole { value } => Text::new("error-number-not-whole").short("value", *value),
            NumberError::OutOfRange { value, spec } => Text::new("error-number-range")
                .short("value", *value)
                .arg("unit", spec.unit)
                .arg("range", spec.describe()),
        }
    }
}

crate::english_display!(NumberError);

/// Reads `text` as a number `spec` admits.
pub fn parse_number(text: &str, spec: &NumberSpec) -> Result<f64, NumberError> {
    let t = text.trim();
    if t.is_empty() {
        return Err(NumberError::Empty);
    }
    let s = normalise(t);
    // Rust's parser also takes "inf" and "NaN": a person typing them did not mean a value.
    let looks_numeric = s
        .chars()
        .all(|c| c.is_ascii_digit() || matches!(c, '.' | '-' | '+' | 'e' | 'E'))
        && s.chars().any(|c| c.is_ascii_digit());
    let v: f64 = match s.parse() {
        Ok(v) if looks_numeric => v,
        _ => {
            return Err(NumberError::NotANumber {
                text: excerpt(t, 24),
                whole: spec.whole,
            })
        }
    };
    if !v.is_finite() {
        return Err(NumberError::OutOfRange { value: v, spec: *spec });
    }
    if spec.whole && v.fract() != 0.0 {
        return Err(NumberError::NotWhole { value: v });
    }
    // A fraction f64 cannot hold (1.0000000000000001, 1e-400) is still a fraction.
    if spec.whole && whole_value(&s) == Whole::Fraction {
        return Err(NumberError::NotANumber {
            text: excerpt(t, 24),
            whole: true,
        });
    }
    if !spec.admits(v) {
        return Err(NumberError::OutOfRange { value: v, spec: *spec });
    }
    Ok(v)
}

/// Reads `text` as a whole number in [min, max], exactly (seeds and counts
/// beyond 2⁵³ keep every digit).
pub fn parse_whole(text: &str, min: u64, max: u64) -> Result<u64, NumberError> {
    let t = text.trim();
    if t.is_empty() {
        return Err(NumberError::Empty);
    }
    let out_of_range = |value: f64| NumberError::OutOfRange {
        value,
        spec: NumberSpec::whole(min as f64, max as f64),
    };
    // (`u64`'s parser takes one leading `+` itself.)
    match t.parse::<u64>() {
        Ok(v) if (min..=max).contains(&v) => Ok(v),
        Ok(v) => Err(out_of_range(v as f64)),
        // Another spelling of a whole number (7.0, 1e3, −0) is that number,
        // exactly; a negative or too large one is out of range.
        Err(_) => match parse_number(t, &NumberSpec::whole(f64::MIN, f64::MAX)) {
            Ok(v) => match whole_value(&normalise(t)) {
                Whole::Exact(n) if (min..=max).contains(&n) => Ok(n),
                _ => Err(out_of_range(v)),
            },
            Err(NumberError::NotANumber { text, .. }) => Err(NumberError::NotANumber { text, whole: true }),
            Err(e) => Err(e),
        },
    }
}

/// The typed text with the typographic minus and a lone decimal comma
/// made Rust's `-` and `.`.
fn normalise(t: &str) -> String {
    let s = t.replace(['−', '–'], "-");
    if !s.contains('.') && s.matches(',').count() == 1 {
        s.replace(',', ".")
    } else {
        s
    }
}

/// What whole number a decimal spelling is, digit for digit (f64 rounds
/// 1.0000000000000001 to 1 and 1e-400 to 0).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Whole {
    /// In 0..=u64::MAX.
    Exact(u64),
    /// A whole number below 0 or above u64::MAX.
    Outside,
    /// Not a whole number, or not a decimal spelling.
    Fraction,
}

/// `s`: an optional sign, digits with at most one `.`, an optional exponent.
fn whole_value(s: &str) -> Whole {
    let (negative, unsigned) = match s.as_bytes().first() {
        Some(b'-') => (true, &s[1..]),
        Some(b'+') => (false, &s[1..]),
        _ => (false, s),
    };
    let (mantissa, exponent) = match unsigned.split_once(['e', 'E']) {
        Some((m, e)) => (m, e),
        None => (unsigned, "0"),
    };
    let (int, frac) = mantissa.split_once('.').unwrap_or((mantissa, ""));
    let digits = format!("{int}{frac}");
    if digits.is_empty() || !digits.bytes().all(|b| b.is_ascii_digit()) {
        return Whole::Fraction;
    }
    let significant = digits.trim_start_matches('0');
    if significant.is_empty() {
        return Whole::Exact(0);
    }
    let kept = significant.trim_end_matches('0');
    let trailing_zeros = (significant.len() - kept.len()) as i64;
    // value = kept × 10^shift.
    let exponent = match exponent.parse::<i64>() {
        Ok(e) => e.clamp(-1_000_000, 1_000_000),
        Err(_) if exponent.starts_with('-') => -1_000_000,
        Err(_) => 1_000_000,
    };
    let shift = exponent - frac.len() as i64 + trailing_zeros;
    if shift < 0 {
        return Whole::Fraction;
    }
    if negative || kept.len() as i64 + shift > 20 {
        return Whole::Outside;
    }
    match format!("{kept}{}", "0".repeat(shift as usize)).parse::<u64>() {
        Ok(n) => Whole::Exact(n),
        Err(_) => Whole::Outside,
    }
}

/// A number for a message: at most 6 significant digits, no trailing zeros,
/// scientific notation outside [10⁻⁴, 10⁷): 0.9, −0.04, 12.5664, 1e+308.
pub fn short(v: f64) -> String {
    if v.is_nan() {
        return "NaN".into();
    }
    if v.is_infinite() {
        return if v > 0.0 { "∞" } else { "−∞" }.into();
    }
    if v == 0.0 {
        return "0".into();
    }
    let a = v.abs();
    let text = if !(1e-4..1e7).contains(&a) {
        let s = format!("{v:.3e}");
        let (mantissa, exp) = s.split_once('e').unwrap_or((&s, "0"));
        let mantissa = trim_zeros(mantissa);
        let exp: i32 = exp.parse().unwrap_or(0);
        format!("{mantissa}e{}{}", if exp >= 0 { "+" } else { "" }, exp)
    } else {
        let digits = (6 - 1 - a.log10().floor() as i32).clamp(0, 10) as usize;
        trim_zeros(&format!("{v:.digits$}"))
    };
    match text.strip_prefix('-') {
        Some(rest) => format!("−{rest}"),
        None => text,
    }
}

fn trim_zeros(s: &str) -> String {
    if s.contains('.') {
        s.trim_end_matches('0').trim_end_matches('.').to_string()
    } else {
        s.to_string()
    }
}

/// A value as a typed field shows it: at most 6 decimals, no trailing zeros
/// ("0.02", "1", "-0.04").
pub fn shown(v: f64) -> String {
    format!("{}", (v * 1e6).round() / 1e6)
}

/// At most `max` characters of `text`, with "…" when cut: long input is
/// quoted, never echoed whole.
pub fn excerpt(text: &str, max: usize) -> String {
    if text.chars().count() <= max {
        text.to_string()
    } else {
        let cut: String = text.chars().take(max.saturating_sub(1)).collect();
        format!("{cut}…")
    }
}

impl fmt::Display for NumberSpec {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.describe())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const UNIT: NumberSpec = NumberSpec::range(0.0, 1.0);

    #[test]
    fn accepts_the_ways_people_type_numbers() {
        assert_eq!(parse_number(" 0.9 ", &UNIT), Ok(0.9));
        assert_eq!(parse_number("0,25", &UNIT), Ok(0.25));
        assert_eq!(parse_number("1e-2", &UNIT), Ok(0.01));
        let signed = NumberSpec::range(-10.0, 10.0);
        assert_eq!(parse_number("−0.04", &signed), Ok(-0.04));
        assert_eq!(parse_number("-2", &signed), Ok(-2.0));
        assert_eq!(parse_number("+3", &signed), Ok(3.0));
    }

    #[test]
    fn refuses_with_a_reason() {
        assert_eq!(parse_number("", &UNIT), Err(NumberError::Empty));
        assert!(matches!(
            parse_number("abc", &UNIT),
            Err(NumberError::NotANumber { .. })
        ));
        assert!(matches!(
            parse_number("inf", &UNIT),
            Err(NumberError::NotANumber { .. })
        ));
        assert!(matches!(
            parse_number("NaN", &UNIT),
            Err(NumberError::NotANumber { .. })
        ));
        assert!(matches!(
            parse_number("1.2.3", &UNIT),
            Err(NumberError::NotANumber { .. })
        ));
        let e = parse_number("1.5", &UNIT).unwrap_err();
        assert_eq!(e.to_string(), "1.5 is out of range: it must lie in [0, 1]");
        let steps = NumberSpec::whole(1.0, 100_000.0);
        assert_eq!(
            parse_number("1.5", &steps).unwrap_err().to_string(),
            "1.5 is not a whole number"
        );
        let angle = NumberSpec::range(0.0, 90.0).with_unit("°").min_exclusive();
        assert_eq!(
            parse_number("720", &angle).unwrap_err().to_string(),
            "720° is out of range: it must lie in (0°, 90°]"
        );
        assert!(parse_number("0", &angle).is_err());
    }

    #[test]
    fn long_and_huge_input_is_quoted_short() {
        let e = parse_number("1e308", &UNIT).unwrap_err().to_string();
        assert_eq!(e, "1e+308 is out of range: it must lie in [0, 1]");
        let junk = "x".repeat(10_000);
        let e = parse_number(&junk, &UNIT).unwrap_err().to_string();
        assert!(e.chars().count() < 50, "{e}");
    }

    #[test]
    fn whole_numbers_keep_every_digit() {
        assert_eq!(parse_whole("18446744073709551615", 0, u64::MAX), Ok(u64::MAX));
        assert_eq!(parse_whole(" 7 ", 0, 10), Ok(7));
        assert_eq!(
            parse_whole("seven", 0, 10).unwrap_err().to_string(),
            "`seven` is not a whole number"
        );
        assert_eq!(
            parse_whole("1.5", 1, 10).unwrap_err().to_string(),
            "1.5 is not a whole number"
        );
        assert_eq!(
            parse_whole("0", 1, 10).unwrap_err().to_string(),
            "0 is out of range: it must lie in [1, 10]"
        );
        assert!(parse_whole("-3", 1, 10).is_err());
    }

    #[test]
    fn a_whole_number_field_refuses_a_fraction_too_fine_or_too_small_for_f64() {
        let steps = NumberSpec::whole(0.0, 100_000.0);
        let tiny = format!("0.{}1", "0".repeat(400));
        for text in ["1.0000000000000001", tiny.as_str(), "1e-400", "12345678901234567.5"] {
            let e = parse_number(text, &steps).unwrap_err();
            assert!(
                matches!(e, NumberError::NotANumber { whole: true, .. }),
                "{text}: {e:?}"
            );
            assert!(e.to_string().ends_with("is not a whole number"), "{e}");
            assert!(parse_whole(text, 0, 100_000).is_err(), "{text}");
        }
        // Whole numbers however spelt.
        for (text, n) in [
            ("7.0", 7.0),
            ("1e3", 1000.0),
            ("100e-2", 1.0),
            ("0.5e1", 5.0),
            ("-0", 0.0),
            ("0e-400", 0.0),
        ] {
            assert_eq!(parse_number(text, &steps), Ok(n), "{text}");
        }
    }

    #[test]
    fn parse_whole_reads_every_spelling_parse_number_reads_as_a_whole_number() {
        assert_eq!(parse_whole("7.0", 0, 10), Ok(7));
        assert_eq!(parse_whole("1e3", 0, 10_000), Ok(1000));
        assert_eq!(parse_whole("-0", 0, 10), Ok(0));
        assert_eq!(parse_whole("1.8446744073709551615e19", 0, u64::MAX), Ok(u64::MAX));
        assert_eq!(
            parse_whole("1e3", 0, 10).unwrap_err().to_string(),
            "1000 is out of range: it must lie in [0, 10]"
        );
        assert!(parse_whole("1e20", 0, u64::MAX).is_err());
        assert!(parse_whole("-1e0", 0, 10).is_err());
    }

    #[test]
    fn parse_whole_refuses_a_doubled_sign() {
        assert!(matches!(
            parse_whole("++5", 0, 10),
            Err(NumberError::NotANumber { whole: true, .. })
        ));
        assert_eq!(parse_whole("+5", 0, 10), Ok(5));
    }

    #[test]
    fn short_numbers() {
        assert_eq!(short(0.9), "0.9");
        assert_eq!(short(-0.04), "−0.04");
        assert_eq!(short(4.0 * std::f64::consts::PI), "12.5664");
        assert_eq!(short(100_000.0), "100000");
        assert_eq!(short(1e308), "1e+308");
        assert_eq!(short(2.5e-7), "2.5e-7");
        assert_eq!(short(0.0), "0");
    }
}
