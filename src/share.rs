//! Share links: a layout (with its parameters) in the URL fragment.
//!
//! The fragment is `#v2:` followed by the layout's text format,
//! percent-encoded (RFC 3986 unreserved characters stay as they are), the
//! view's `;key=value` settings, and last a check, `;check=LEN.CRC`: the
//! length in bytes of everything before it (from `v2:` on) and its CRC-32
//! (IEEE 802.3, as zlib computes it) in 8 hex digits. A link cut short, or
//! changed in transit, fails the check and is refused with a message, so it
//! never opens a different grid. Settings added by hand after the check
//! (`;embed=grid`, `;lang=sl`) are read but not checked.
//!
//! Links of the first format, `#v1:` without a check, still open as they
//! always did. Every fragment is bounded in length, and decoding anything
//! else is a typed error with a message, never a panic.
//!
//! The CRC is the bitwise form written here (a dozen lines) rather than a
//! crate: a link is at most a few kilobytes, where a table buys nothing.

use crate::gridworld::{layout, Gridworld};
use thiserror::Error;

/// The prefix of the current fragment format.
pub const PREFIX: &str = "v2:";
/// The prefix of the first format (no check), still read.
pub const PREFIX_V1: &str = "v1:";
/// The key of the check segment.
const CHECK_KEY: &str = "check";
/// Longest fragment accepted (characters after `#`).
pub const MAX_FRAGMENT_LEN: usize = 200_000;

#[derive(Debug, Error, Clone, PartialEq)]
pub enum ShareError {
    TooLong(usize),
    UnknownFormat,
    BadEscape(usize),
    NotUtf8,
    Layout(#[from] layout::ParseError),
    /// A `v2:` link without its check: cut short.
    CutShort,
    /// A `v2:` link whose check does not match: `length` bytes where the
    /// link was made with `made`, or the same length with other bytes.
    Damaged {
        length: usize,
        made: usize,
    },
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
            ShareError::CutShort => Text::new("error-link-cut"),
            ShareError::Damaged { length, made } if length < made => Text::new("error-link-shorter")
                .arg("length", *length)
                .arg("made", *made),
            ShareError::Damaged { .. } => Text::new("error-link-changed"),
        }
    }
}

crate::english_display!(ShareError);

/// CRC-32 (IEEE 802.3, reflected, polynomial 0xEDB88320): zlib's `crc32`.
pub fn crc32(bytes: &[u8]) -> u32 {
    let mut crc = !0u32;
    for &b in bytes {
        crc ^= u32::from(b);
        for _ in 0..8 {
            let mask = (crc & 1).wrapping_neg();
            crc = (crc >> 1) ^ (0xEDB8_8320 & mask);
        }
    }
    !crc
}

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
    let check = format!(";{CHECK_KEY}={}.{:08x}", out.len(), crc32(out.as_bytes()));
    out.push_str(&check);
    out
}

/// The checked part of a `v2:` fragment (from `v2:` to before its check)
/// and what follows the check (settings added by hand, with their `;`).
fn verify(fragment: &str) -> Result<(&str, &str), ShareError> {
    let marker = format!(";{CHECK_KEY}=");
    let Some(at) = fragment.rfind(&marker) else {
        return Err(ShareError::CutShort);
    };
    let checked = &fragment[..at];
    let after = &fragment[at + marker.len()..];
    let (check, rest) = match after.find(';') {
        Some(i) => (&after[..i], &after[i..]),
        None => (after, ""),
    };
    let damaged = ShareError::Damaged {
        length: checked.len(),
        made: check
            .split_once('.')
            .and_then(|(n, _)| n.parse().ok())
            .unwrap_or(usize::MAX),
    };
    let (len, crc) = check.split_once('.').ok_or(damaged.clone())?;
    let ok = len.parse::<usize>().ok() == Some(checked.len())
        && crc.len() == 8
        && u32::from_str_radix(crc, 16).ok() == Some(crc32(checked.as_bytes()));
    if ok {
        Ok((checked, rest))
    } else {
        Err(damaged)
    }
}

/// Reads a fragment (with or without the leading `#`).
pub fn decode(fragment: &str) -> Result<Gridworld, ShareError> {
    decode_with(fragment).map(|(g, _)| g)
}

/// The body of a fragment (the layout and the settings made with it, after
/// the prefix) and the settings added after its check, once the fragment
/// is known to be whole: a `v2:` link that passes its check, or a `v1:`
/// link. A `v1:` link that carries a check is a `v2:` link whose `2` was
/// changed, and is refused like any other changed byte.
fn body_of(fragment: &str) -> Result<(&str, &str), ShareError> {
    if fragment.len() > MAX_FRAGMENT_LEN {
        return Err(ShareError::TooLong(fragment.len()));
    }
    if fragment.starts_with(PREFIX) {
        let (checked, rest) = verify(fragment)?;
        return Ok((&checked[PREFIX.len()..], rest));
    }
    let body = fragment.strip_prefix(PREFIX_V1).ok_or(ShareError::UnknownFormat)?;
    let carries_check = body
        .split(';')
        .skip(1)
        .any(|part| part.split_once('=').map_or(part, |(k, _)| k) == CHECK_KEY);
    if carries_check {
        return Err(ShareError::Damaged {
            length: fragment.len(),
            made: fragment.len(),
        });
    }
    Ok((body, ""))
}

/// Reads a fragment and its extra settings.
pub fn decode_with(fragment: &str) -> Result<(Gridworld, Vec<(String, String)>), ShareError> {
    let fragment = fragment.strip_prefix('#').unwrap_or(fragment);
    let (body, unchecked) = body_of(fragment)?;
    // Where a part (a slice of the fragment) starts in it, for a located error.
    let start_of = |part: &str| (part.as_ptr() as usize).wrapping_sub(fragment.as_ptr() as usize);
    let unescape_part = |part: &str| unescape(part).map_err(|e| e.located(fragment, start_of(part)));
    let mut parts = body.split(';');
    let grid = layout::parse(&unescape_part(parts.next().unwrap_or(""))?)?;
    let mut extras = Vec::new();
    for part in parts.chain(unchecked.split(';').skip(1)) {
        let (k, v) = part.split_once('=').unwrap_or((part, ""));
        extras.push((unescape_part(k)?, unescape_part(v)?));
    }
    Ok((grid, extras))
}

/// The value of one `;key=value` setting of a fragment, read without
/// parsing the layout (the language or the embed mode is wanted before the
/// layout is); `None` when absent or when its escapes are damaged.
///
/// It is read from a link that fails its check too: the language, the view
/// and the embed mode say how the page shows the link's error (an embedded
/// slide writes nothing even when its link is damaged). What a link
/// *carries* — demonstrations, an exercise — is read with
/// [`checked_extra`], never from a damaged link.
pub fn extra(fragment: &str, key: &str) -> Option<String> {
    let fragment = fragment.strip_prefix('#').unwrap_or(fragment);
    if fragment.len() > MAX_FRAGMENT_LEN {
        return None;
    }
    if key == CHECK_KEY {
        return None;
    }
    find_setting(fragment.split(';').skip(1), key)
}

/// The value of one `;key=value` setting of a whole link: of a `v2:` link
/// that passes its check (its checked settings, then those added after the
/// check) or of a `v1:` link; `None` when absent, or when the link is cut
/// short or changed (a part of it is never taken for the whole).
pub fn checked_extra(fragment: &str, key: &str) -> Option<String> {
    let fragment = fragment.strip_prefix('#').unwrap_or(fragment);
    if key == CHECK_KEY {
        return None;
    }
    let (body, unchecked) = body_of(fragment).ok()?;
    find_setting(body.split(';').skip(1).chain(unchecked.split(';').skip(1)), key)
}

fn find_setting<'a>(mut parts: impl Iterator<Item = &'a str>, key: &str) -> Option<String> {
    parts.find_map(|part| {
        let (k, v) = part.split_once('=').unwrap_or((part, ""));
        (unescape(k).ok()? == key).then(|| unescape(v).ok()).flatten()
    })
}

impl ShareError {
    /// A [`ShareError::BadEscape`] at byte `at` of a part that starts at
    /// byte `start` of `fragment`, as the character of the fragment it is
    /// (counted from 1, as a person counts them in the link).
    fn located(self, fragment: &str, start: usize) -> ShareError {
        match self {
            ShareError::BadEscape(at) => ShareError::BadEscape(
                fragment
                    .get(..start.wrapping_add(at))
                    .map_or(at, |before| before.chars().count())
                    + 1,
            ),
            other => other,
        }
    }
}

/// Undoes [`escape`]; a bad escape is [`ShareError::BadEscape`] at the
/// byte offset of its `%` in `body` (see [`ShareError::located`]).
fn unescape(body: &str) -> Result<String, ShareError> {
    let bytes = body.as_bytes();
    let mut out = Vec::with_capacity(bytes.len());
    let mut i = 0;
    while i < bytes.len() {
        if bytes[i] == b'%' {
            let hex = bytes.get(i + 1..i + 3).ok_or(ShareError::BadEscape(i))?;
            let text = std::str::from_utf8(hex).map_err(|_| ShareError::BadEscape(i))?;
            // (`from_str_radix` would take a sign: `%+1`.)
            if !text.bytes().all(|b| b.is_ascii_hexdigit()) {
                return Err(ShareError::BadEscape(i));
            }
            let value = u8::from_str_radix(text, 16).map_err(|_| ShareError::BadEscape(i))?;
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
            assert!(f.starts_with("v2:"));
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
    fn crc32_is_zlibs() {
        // zlib.crc32(b"123456789") and zlib.crc32(b"") (the CRC-32 check values).
        assert_eq!(crc32(b"123456789"), 0xCBF4_3926);
        assert_eq!(crc32(b""), 0);
    }

    #[test]
    fn a_link_cut_at_any_length_is_refused_not_opened_as_another_grid() {
        for p in PRESETS {
            let g = p.layout();
            let f = encode_with(&g, &[("mode", "value-iteration".into())]);
            for cut in 0..f.len() {
                let short = &f[..cut];
                assert!(
                    decode_with(short).is_err(),
                    "{}: cut to {cut} of {} opened: {short}",
                    p.id,
                    f.len()
                );
            }
            assert_eq!(decode(&f).unwrap(), g);
        }
    }

    #[test]
    fn a_changed_byte_anywhere_in_the_checked_part_is_refused() {
        let g = PRESETS[0].layout();
        let f = encode_with(&g, &[("decimals", "3".into())]);
        let check = f.rfind(";check=").unwrap();
        for i in PREFIX.len()..check {
            let mut bytes = f.clone().into_bytes();
            bytes[i] = if bytes[i] == b'A' { b'B' } else { b'A' };
            let changed = String::from_utf8(bytes).unwrap();
            assert!(decode_with(&changed).is_err(), "byte {i} changed and opened: {changed}");
        }
    }

    #[test]
    fn settings_added_by_hand_after_the_check_are_read_and_v1_links_still_open() {
        let g = PRESETS[0].layout();
        let f = format!("{};embed=grid;lang=sl", encode(&g));
        let (back, extras) = decode_with(&f).unwrap();
        assert_eq!(back, g);
        assert!(extras.contains(&("embed".into(), "grid".into())) && extras.contains(&("lang".into(), "sl".into())));
        assert_eq!(extra(&f, "embed").as_deref(), Some("grid"));
        // The first format, as links made before the check carried it.
        let text = layout::print(&g);
        let mut v1 = String::from("v1:");
        escape(&text, &mut v1);
        v1.push_str(";mode=value-iteration");
        let (old, extras) = decode_with(&v1).unwrap();
        assert_eq!(old, g);
        assert_eq!(extras, vec![("mode".to_string(), "value-iteration".to_string())]);
    }

    #[test]
    fn a_v2_link_whose_2_is_changed_to_1_is_refused() {
        let g = PRESETS[0].layout();
        let f = encode_with(&g, &[("mode", "value-iteration".into())]);
        let changed = f.replacen("v2:", "v1:", 1);
        let e = decode_with(&changed).unwrap_err();
        assert!(matches!(e, ShareError::Damaged { .. }), "{e:?}");
        assert_eq!(
            e.to_string(),
            crate::i18n::tr(crate::i18n::Lang::En, "error-link-changed")
        );
        assert_eq!(checked_extra(&changed, "mode"), None);
    }

    #[test]
    fn a_setting_a_link_carries_is_read_only_from_a_whole_link() {
        let g = PRESETS[0].layout();
        let f = encode_with(&g, &[("demos", "2.0-UURR".into())]);
        assert_eq!(checked_extra(&f, "demos").as_deref(), Some("2.0-UURR"));
        assert_eq!(checked_extra(&format!("#{f}"), "demos").as_deref(), Some("2.0-UURR"));
        // Cut inside the demonstrations, or with one of them changed.
        let cut = &f[..f.find("UURR").unwrap() + 2];
        assert_eq!(checked_extra(cut, "demos"), None);
        assert_eq!(checked_extra(&f.replacen("UURR", "UURD", 1), "demos"), None);
        // Settings added by hand after the check, and v1 links, as before.
        let added = format!("{f};lang=sl");
        assert_eq!(checked_extra(&added, "lang").as_deref(), Some("sl"));
        assert_eq!(checked_extra(&added, "demos").as_deref(), Some("2.0-UURR"));
        assert_eq!(checked_extra("v1:.;demos=2.0-U", "demos").as_deref(), Some("2.0-U"));
        assert_eq!(checked_extra(&f, "check"), None);
        // `extra` still reads how to show a damaged link.
        assert_eq!(extra(&format!("{cut};lang=sl"), "lang").as_deref(), Some("sl"));
    }

    #[test]
    fn a_bad_escape_is_located_at_its_percent_sign_in_the_link() {
        // Counted in characters, in the settings too.
        assert_eq!(decode("v1:é%"), Err(ShareError::BadEscape(5)));
        assert_eq!(decode("#v1:.;mode=%zz"), Err(ShareError::BadEscape(11)));
        assert_eq!(decode("v1:.;k%4=v"), Err(ShareError::BadEscape(7)));
        // A sign is not a hex digit.
        assert_eq!(decode("v1:%+2"), Err(ShareError::BadEscape(4)));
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
