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
    #[error("the link is too long ({0} characters; at most {MAX_FRAGMENT_LEN})")]
    TooLong(usize),
    #[error("the link is not an RL Lab layout link (it should start with #{PREFIX})")]
    UnknownFormat,
    #[error("the link is damaged: bad percent-escape at character {0}")]
    BadEscape(usize),
    #[error("the link is damaged: its text is not valid UTF-8")]
    NotUtf8,
    #[error("the link's layout is invalid: {0}")]
    Layout(#[from] layout::ParseError),
}

/// The fragment (without `#`) that reproduces `grid`.
pub fn encode(grid: &Gridworld) -> String {
    let text = layout::print(grid);
    let mut out = String::with_capacity(PREFIX.len() + text.len() * 2);
    out.push_str(PREFIX);
    for b in text.bytes() {
        if b.is_ascii_alphanumeric() || matches!(b, b'-' | b'.' | b'_' | b'~') {
            out.push(b as char);
        } else {
            out.push_str(&format!("%{b:02X}"));
        }
    }
    out
}

/// Reads a fragment (with or without the leading `#`).
pub fn decode(fragment: &str) -> Result<Gridworld, ShareError> {
    let fragment = fragment.strip_prefix('#').unwrap_or(fragment);
    if fragment.len() > MAX_FRAGMENT_LEN {
        return Err(ShareError::TooLong(fragment.len()));
    }
    let body = fragment.strip_prefix(PREFIX).ok_or(ShareError::UnknownFormat)?;
    let bytes = body.as_bytes();
    let mut out = Vec::with_capacity(bytes.len());
    let mut i = 0;
    while i < bytes.len() {
        if bytes[i] == b'%' {
            let hex = bytes.get(i + 1..i + 3).ok_or(ShareError::BadEscape(PREFIX.len() + i + 1))?;
            let text = std::str::from_utf8(hex).map_err(|_| ShareError::BadEscape(PREFIX.len() + i + 1))?;
            let value = u8::from_str_radix(text, 16).map_err(|_| ShareError::BadEscape(PREFIX.len() + i + 1))?;
            out.push(value);
            i += 3;
        } else {
            out.push(bytes[i]);
            i += 1;
        }
    }
    let text = String::from_utf8(out).map_err(|_| ShareError::NotUtf8)?;
    Ok(layout::parse(&text)?)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::gridworld::presets::PRESETS;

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
