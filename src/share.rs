//! Share links: a layout (with its parameters) in the URL fragment.
//!
//! The fragment is `#v1:` followed by the layout's text format,
//! percent-encoded (RFC 3986 unreserved characters stay as they are). It is
//! versioned so later formats can be told apart, bounded in length, and
//! decoding anything else is a typed error with a message, never a panic.

use crate::gridworld::{layout, Gridworld};
use thiserror::Error;

/// The prefix of the current fragment format.
pub const PREFIX: &str = "v1:";
/// Longest fragment accepted (characters after `#`).
pub const MAX_FRAGMENT_LEN: usize = 200_000;

#[derive(Debug, Error, Clone, PartialEq)]
pub enum ShareError {
    TooLong(usize),
    UnknownFormat,
    BadEscape(usize),
    NotUtf8,
    Layout(#[from] layout::ParseError),
}

impl crate::i18n::Localize for ShareError {
    fn text(&self) -> crate::i18n::Text {
        use crate::i18n::Text;
        match self {
            ShareError::TooLong(n) => Text::new("error-link-too-long")
                .arg("length", *n)
                .arg("max", MAX_FRAGMENT_LEN),
            ShareError::UnknownFormat => Text::new("error-link-format").arg("prefix", PREFIX),
            ShareError::BadEscape(at) => Text::new("error-link-escape").arg("at", *at),
            ShareError::NotUtf8 => Text::new("error-link-utf8"),
            ShareError::Layout(e) => Text::new("error-link-layout").arg("error", e.text()),
        }
    }
}

crate::english_display!(ShareError);

/// Percent-encodes everything but RFC 3986's unreserved characters.
fn escape(text: &str, out: &mut String) {
    for b in text.bytes() {
        if b.is_ascii_alphanumeric() || matches!(b, b'-' | b'.' | b'_' | b'~') {
            out.push(b as char);
        } else {
            out.push_str(&format!("%{b:02X}"));
        }
    }
}

/// The fragment (without `#`) that reproduces `grid`.
pub fn encode(grid: &Gridworld) -> String {
    encode_with(grid, &[])
}

/// The fragment with extra `;key=value` settings after the layout (the
/// view's mode and options); keys and values are escaped like the layout.
pub fn encode_with(grid: &Gridworld, extras: &[(&str, String)]) -> String {
    let text = layout::print(grid);
    let mut out = String::with_capacity(PREFIX.len() + text.len() * 2);
    out.push_str(PREFIX);
    escape(&text, &mut out);
    for (k, v) in extras {
        out.push(';');
        escape(k, &mut out);
        out.push('=');
        escape(v, &mut out);
    }
    out
}

/// Reads a fragment (with or without the leading `#`).
pub fn decode(fragment: &str) -> Result<Gridworld, ShareError> {
    decode_with(fragment).map(|(g, _)| g)
}

/// Reads a fragment and its extra settings.
pub fn decode_with(fragment: &str) -> Result<(Gridworld, Vec<(String, String)>), ShareError> {
    let fragment = fragment.strip_prefix('#').unwrap_or(fragment);
    if fragment.len() > MAX_FRAGMENT_LEN {
        return Err(ShareError::TooLong(fragment.len()));
    }
    let body = fragment.strip_prefix(PREFIX).ok_or(ShareError::UnknownFormat)?;
    let mut parts = body.split(';');
    let grid = layout::parse(&unescape(parts.next().unwrap_or(""))?)?;
    let mut extras = Vec::new();
    for part in parts {
        let (k, v) = part.split_once('=').unwrap_or((part, ""));
        extras.push((unescape(k)?, unescape(v)?));
    }
    Ok((grid, extras))
}

/// The value of one `;key=value` setting of a fragment, read without
/// parsing the layout (the language or the embed mode is wanted before the
/// layout is); `None` when absent or damaged.
pub fn extra(fragment: &str, key: &str) -> Option<String> {
    let fragment = fragment.strip_prefix('#').unwrap_or(fragment);
    if fragment.len() > MAX_FRAGMENT_LEN {
        return None;
    }
    fragment.split(';').skip(1).find_map(|part| {
        let (k, v) = part.split_once('=').unwrap_or((part, ""));
        (unescape(k).ok()? == key).then(|| unescape(v).ok()).flatten()
    })
}

fn unescape(body: &str) -> Result<String, ShareError> {
    let bytes = body.as_bytes();
    let mut out = Vec::with_capacity(bytes.len());
    let mut i = 0;
    while i < bytes.len() {
        if bytes[i] == b'%' {
            let hex = bytes
                .get(i + 1..i + 3)
                .ok_or(ShareError::BadEscape(PREFIX.len() + i + 1))?;
            let text = std::str::from_utf8(hex).map_err(|_| ShareError::BadEscape(PREFIX.len() + i + 1))?;
            let value = u8::from_str_radix(text, 16).map_err(|_| ShareError::BadEscape(PREFIX.len() + i + 1))?;
            out.push(value);
            i += 3;
        } else {
            out.push(bytes[i]);
            i += 1;
        }
    }
    String::from_utf8(out).map_err(|_| ShareError::NotUtf8)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::gridworld::presets::PRESETS;

    #[test]
    fn one_setting_is_read_without_the_layout() {
        let f = encode_with(&PRESETS[0].layout(), &[("lang", "sl".into()), ("embed", "grid".into())]);
        assert_eq!(extra(&f, "lang").as_deref(), Some("sl"));
        assert_eq!(extra(&format!("#{f}"), "embed").as_deref(), Some("grid"));
        assert_eq!(extra(&f, "mode"), None);
        assert_eq!(extra("#v1:garbage;lang=de", "lang").as_deref(), Some("de"));
        assert_eq!(extra("", "lang"), None);
    }

    #[test]
    fn every_preset_round_trips() {
        for p in PRESETS {
            let g = p.layout();
            let f = encode(&g);
            assert!(f.starts_with("v1:"));
            assert_eq!(decode(&f).unwrap(), g, "{}", p.id);
            assert_eq!(decode(&format!("#{f}")).unwrap(), g);
        }
    }

    #[test]
    fn extras_round_trip() {
        let g = PRESETS[0].layout();
        let f = encode_with(
            &g,
            &[("mode", "value-iteration".into()), ("odd key;=", "a=b;c%".into())],
        );
        let (back, extras) = decode_with(&f).unwrap();
        assert_eq!(back, g);
        assert_eq!(
            extras,
            vec![
                ("mode".to_string(), "value-iteration".to_string()),
                ("odd key;=".to_string(), "a=b;c%".to_string())
            ]
        );
    }

    #[test]
    fn damaged_links_are_errors_with_messages() {
        assert_eq!(decode("#hello"), Err(ShareError::UnknownFormat));
        assert_eq!(decode("v1:%4"), Err(ShareError::BadEscape(4)));
        assert_eq!(decode("v1:%zz"), Err(ShareError::BadEscape(4)));
        assert_eq!(decode("v1:%FF%FE"), Err(ShareError::NotUtf8));
        let long = format!("v1:{}", "a".repeat(MAX_FRAGMENT_LEN));
        assert!(matches!(decode(&long), Err(ShareError::TooLong(_))));
        let e = decode("v1:.%20x").unwrap_err();
        assert_eq!(e.to_string(), "the link's layout is invalid: line 1, column 3: unknown cell `x`: expected `.` (open), `#` (wall), `S` (start), a number such as `+1` (terminal reward) or `r` and a number such as `r-1` (reward cell)");
    }
}
