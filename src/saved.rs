//! What the web app keeps in `localStorage`: the current layout (with its
//! parameters) and the student's named layouts, as versioned JSON.
//!
//! A stored value that is not valid JSON, has another `version`, or holds an
//! invalid layout is a typed [`StorageError`]; the app then shows a notice,
//! falls back to the default and keeps the unreadable text under a backup key
//! (it never deletes it).

use crate::gridworld::layout::{JsonError, LayoutJson};
use crate::gridworld::Gridworld;
use serde::{Deserialize, Serialize};
use thiserror::Error;

/// The format version written now.
pub const VERSION: u32 = 1;
/// The `localStorage` key of the saved state.
pub const KEY: &str = "rl-lab.state";
/// Prefix of the keys unreadable values are kept under.
pub const BACKUP_PREFIX: &str = "rl-lab.state.unreadable.";
/// At most this many named layouts.
pub const MAX_LAYOUTS: usize = 200;

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
struct SavedJson {
    version: u32,
    #[serde(default)]
    preset: String,
    current: LayoutJson,
    #[serde(default)]
    layouts: Vec<NamedJson>,
    /// The algorithm the Plan view was stepping (`value-iteration`, …);
    /// absent when it was solving live.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    mode: Option<String>,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
struct NamedJson {
    name: String,
    layout: LayoutJson,
}

/// One of "My layouts".
#[derive(Debug, Clone, PartialEq)]
pub struct SavedLayout {
    pub name: String,
    pub grid: Gridworld,
}

/// The saved state, validated.
#[derive(Debug, Clone, PartialEq)]
pub struct Saved {
    /// The preset the current layout came from ("" if edited or imported).
    pub preset: String,
    pub current: Gridworld,
    /// "My layouts".
    pub layouts: Vec<SavedLayout>,
    /// The algorithm being stepped (a `StepChoice` id), `None` when live:
    /// a reload comes back to it.
    pub mode: Option<String>,
}

#[derive(Debug, Error)]
pub enum StorageError {
    Corrupt(#[from] serde_json::Error),
    Version { found: u32 },
    Layout { which: String, error: JsonError },
}

impl crate::i18n::Localize for StorageError {
    fn text(&self) -> crate::i18n::Text {
        use crate::i18n::Text;
        match self {
            StorageError::Corrupt(e) => Text::new("error-saved-corrupt").arg("detail", e.to_string()),
            StorageError::Version { found } => Text::new("error-saved-version")
                .arg("found", *found)
                .arg("reads", VERSION),
            StorageError::Layout { which, error } => Text::new("error-saved-layout")
                .arg(
                    "which",
                    if which.is_empty() {
                        Text::new("error-saved-current")
                    } else {
                        Text::verbatim(which.clone())
                    },
                )
                .arg("error", error.text()),
        }
    }
}

crate::english_display!(StorageError);

/// The JSON text to store.
pub fn encode(saved: &Saved) -> String {
    let json = SavedJson {
        version: VERSION,
        preset: saved.preset.clone(),
        current: LayoutJson::from(&saved.current),
        layouts: saved
            .layouts
            .iter()
            .take(MAX_LAYOUTS)
            .map(|l| NamedJson {
                name: l.name.clone(),
                layout: LayoutJson::from(&l.grid),
            })
            .collect(),
        mode: saved.mode.clone(),
    };
    serde_json::to_string(&json).expect("saved layouts of finite numbers always serialise")
}

/// Reads a stored value.
pub fn decode(text: &str) -> Result<Saved, StorageError> {
    // Read the version first, so another format is reported as such.
    #[derive(Deserialize)]
    struct Probe {
        version: u32,
    }
    let probe: Probe = serde_json::from_str(text)?;
    if probe.version != VERSION {
        return Err(StorageError::Version { found: probe.version });
    }
    let json: SavedJson = serde_json::from_str(text)?;
    let current = Gridworld::try_from(json.current).map_err(|error| StorageError::Layout {
        which: String::new(),
        error,
    })?;
    let mut layouts = Vec::new();
    for named in json.layouts.into_iter().take(MAX_LAYOUTS) {
        let g = Gridworld::try_from(named.layout).map_err(|error| StorageError::Layout {
            which: format!("`{}`", named.name),
            error,
        })?;
        layouts.push(SavedLayout {
            name: named.name,
            grid: g,
        });
    }
    Ok(Saved {
        preset: json.preset,
        current,
        layouts,
        mode: json.mode,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::gridworld::presets::PRESETS;

    fn sample() -> Saved {
        Saved {
            preset: "aima-4x3".into(),
            current: PRESETS[0].layout(),
            layouts: vec![
                SavedLayout {
                    name: "maze".into(),
                    grid: PRESETS[9].layout(),
                },
                SavedLayout {
                    name: "bridge".into(),
                    grid: PRESETS[6].layout(),
                },
            ],
            mode: Some("policy-iteration".into()),
        }
    }

    #[test]
    fn round_trips() {
        let s = sample();
        assert_eq!(decode(&encode(&s)).unwrap(), s);
    }

    #[test]
    fn corrupt_other_version_and_invalid_layouts_are_errors() {
        let e = decode("{not json").unwrap_err();
        assert!(e.to_string().starts_with("the saved layout is not readable"), "{e}");
        let old = encode(&sample()).replacen("\"version\":1", "\"version\":0", 1);
        let e = decode(&old).unwrap_err();
        assert_eq!(
            e.to_string(),
            "the saved layout was written by another version of RL Lab (format 0, this one reads 1)"
        );
        let bad = encode(&sample()).replacen("\"gamma\":1.0", "\"gamma\":7.0", 1);
        let e = decode(&bad).unwrap_err();
        assert!(e.to_string().contains("discount γ = 7 is out of range"), "{e}");
        assert!(decode("").is_err());
        assert!(decode("null").is_err());
    }
}
