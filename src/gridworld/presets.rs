//! The preset layouts, embedded from `static/layouts/*.txt` so the command
//! line and the web app carry the same files.

use super::{layout, Gridworld};

/// A preset: its command-line name and its layout text.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Preset {
    /// The name `--preset` takes (the file name without `.txt`).
    pub id: &'static str,
    pub text: &'static str,
}

macro_rules! presets {
    ($($id:literal),* $(,)?) => {
        &[$(Preset { id: $id, text: include_str!(concat!("../../static/layouts/", $id, ".txt")) }),*]
    };
}

/// Every preset, in the order the UI lists them.
pub const PRESETS: &[Preset] = presets![
    "aima-4x3",
    "treasure-hunt",
    "robot-world-deterministic",
    "robot-world-stay",
    "robot-world-adjacent",
    "cs188-book",
    "cs188-bridge",
    "cs188-cliff",
    "cs188-discount",
    "cs188-maze",
    "sutton-barto-4x4",
    "cliff-walking",
    "irl-goal-pit",
];

/// The layout the app opens with.
pub const DEFAULT_PRESET: &str = "aima-4x3";

impl Preset {
    /// The layout's `name:` header, read without parsing the grid (the
    /// layout picker lists it on every render).
    /// The catalogue id of the preset's title in the layout list.
    pub fn title_id(&self) -> String {
        format!("preset-{}", self.id)
    }

    pub fn name(&self) -> &'static str {
        self.text
            .lines()
            .find_map(|l| l.trim().strip_prefix("name:"))
            .map(str::trim)
            .unwrap_or(self.id)
    }

    /// The parsed layout. Presets are parsed in the tests, so this cannot fail
    /// on a released build.
    pub fn layout(&self) -> Gridworld {
        layout::parse(self.text).unwrap_or_else(|e| panic!("preset {} does not parse: {e}", self.id))
    }
}

/// Finds a preset by its id.
pub fn find(id: &str) -> Option<&'static Preset> {
    PRESETS.iter().find(|p| p.id == id)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_preset_parses_and_round_trips() {
        for p in PRESETS {
            let g = layout::parse(p.text).unwrap_or_else(|e| panic!("{}: {e}", p.id));
            assert!(!g.name().is_empty(), "{} has no name", p.id);
            assert_eq!(p.name(), g.name());
            assert_eq!(layout::parse(&layout::print(&g)).unwrap(), g, "{}", p.id);
        }
        assert!(find(DEFAULT_PRESET).is_some());
    }
}
