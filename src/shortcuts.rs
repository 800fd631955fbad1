//! Keyboard shortcuts, the same way on every view: a view has one table of
//! [`Shortcut`]s, read both by its key handler ([`find`]) and by its help
//! overlay (`?`), so the overlay can never list a key that does nothing.
//! The tables are the Plan view's ([`crate::plan::keys`]), the Learn view's
//! ([`crate::learn::keys`]) and the cart-pole's ([`crate::cartpole::keys`]).
//!
//! Whether the focused control takes the key itself (Space on a button, a
//! letter in a text field) is decided before a table is read, in the browser
//! code (`ui::hooks::uses_key`).

/// A key as the browser reports it (`KeyboardEvent.key`) with its modifiers.
#[derive(Debug, Clone, PartialEq, Eq, Default)]
pub struct KeyPress {
    pub key: String,
    pub shift: bool,
    /// Ctrl, or ⌘ on a Mac.
    pub ctrl: bool,
    pub alt: bool,
}

impl KeyPress {
    pub fn plain(key: &str) -> KeyPress {
        KeyPress {
            key: key.to_string(),
            ..KeyPress::default()
        }
    }

    /// The arrow key pressed without modifiers, as (Δrow, Δcol).
    pub fn arrow(&self) -> Option<(i8, i8)> {
        if self.ctrl || self.shift || self.alt {
            return None;
        }
        match self.key.as_str() {
            "ArrowUp" => Some((-1, 0)),
            "ArrowDown" => Some((1, 0)),
            "ArrowLeft" => Some((0, -1)),
            "ArrowRight" => Some((0, 1)),
            _ => None,
        }
    }
}

/// The modifiers a key needs.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Mods {
    None,
    Shift,
    Ctrl,
    CtrlShift,
    /// Shift may be held or not (characters typed with Shift on some layouts: `?`).
    Any,
}

impl Mods {
    fn matches(self, press: &KeyPress) -> bool {
        match self {
            Mods::None => !press.shift && !press.ctrl,
            Mods::Shift => press.shift && !press.ctrl,
            Mods::Ctrl => press.ctrl && !press.shift,
            Mods::CtrlShift => press.ctrl && press.shift,
            Mods::Any => !press.ctrl,
        }
    }

    /// A key press that these modifiers accept (for tests of the tables).
    pub fn example(self, key: &str) -> KeyPress {
        let (shift, ctrl) = match self {
            Mods::None | Mods::Any => (false, false),
            Mods::Shift => (true, false),
            Mods::Ctrl => (false, true),
            Mods::CtrlShift => (true, true),
        };
        KeyPress {
            key: key.to_string(),
            shift,
            ctrl,
            alt: false,
        }
    }
}

/// One row of a view's table.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Shortcut<C: 'static> {
    /// The keys as the overlay prints them.
    pub keys: &'static str,
    /// What the row does (its catalogue id), as the overlay prints it.
    pub what: &'static str,
    pub command: C,
    /// The `KeyboardEvent.key` values (and the modifiers they need) that
    /// trigger it; empty for a row the view matches itself (the arrows).
    pub matches: &'static [(&'static str, Mods)],
}

/// A letter key, typed with or without Shift (`"r"` and `"R"`).
#[macro_export]
macro_rules! letter {
    ($lower:literal, $upper:literal) => {
        &[
            ($lower, $crate::shortcuts::Mods::None),
            ($upper, $crate::shortcuts::Mods::Shift),
        ]
    };
}

/// The rows every view has, with the view's own command: F (presenter
/// mode), `?` (this list) and Esc (close it).
pub const fn presenter_row<C>(command: C) -> Shortcut<C> {
    Shortcut {
        keys: "F",
        what: "keys-presenter",
        command,
        matches: &[("f", Mods::None), ("F", Mods::Shift)],
    }
}

/// `?`: the list of the view's shortcuts (see [`presenter_row`]).
pub const fn help_row<C>(command: C) -> Shortcut<C> {
    Shortcut {
        keys: "?",
        what: "keys-help",
        command,
        matches: &[("?", Mods::Any)],
    }
}

/// Esc: close the list (see [`presenter_row`]).
pub const fn close_row<C>(command: C) -> Shortcut<C> {
    Shortcut {
        keys: "Esc",
        what: "keys-close",
        command,
        matches: &[("Escape", Mods::Any)],
    }
}

/// The command of the first row among `rows` that `press` triggers (Alt is
/// never a shortcut: it types characters on many layouts).
pub fn find<'a, C: Copy + 'static>(rows: impl IntoIterator<Item = &'a Shortcut<C>>, press: &KeyPress) -> Option<C> {
    if press.alt {
        return None;
    }
    rows.into_iter()
        .find(|s| s.matches.iter().any(|(k, m)| *k == press.key && m.matches(press)))
        .map(|s| s.command)
}

/// Every key press a table lists, with the command it must give (for the
/// tables' tests: every row of an overlay does what it says).
pub fn listed<C: Copy + 'static>(rows: &[Shortcut<C>]) -> impl Iterator<Item = (KeyPress, C)> + '_ {
    rows.iter()
        .flat_map(|s| s.matches.iter().map(move |(k, m)| (m.example(k), s.command)))
}

#[cfg(test)]
mod tests {
    use super::*;

    const TABLE: &[Shortcut<u8>] = &[
        Shortcut {
            keys: "Space",
            what: "a",
            command: 1,
            matches: &[(" ", Mods::None)],
        },
        Shortcut {
            keys: "Shift+Space",
            what: "b",
            command: 2,
            matches: &[(" ", Mods::Shift)],
        },
        Shortcut {
            keys: "R",
            what: "c",
            command: 3,
            matches: letter!("r", "R"),
        },
    ];

    #[test]
    fn modifiers_pick_the_row() {
        assert_eq!(find(TABLE, &KeyPress::plain(" ")), Some(1));
        assert_eq!(find(TABLE, &Mods::Shift.example(" ")), Some(2));
        assert_eq!(find(TABLE, &Mods::Shift.example("R")), Some(3));
        // Ctrl+R is the browser's reload; Alt types characters.
        assert_eq!(find(TABLE, &Mods::Ctrl.example("r")), None);
        let alt = KeyPress {
            alt: true,
            ..KeyPress::plain("r")
        };
        assert_eq!(find(TABLE, &alt), None);
        for (press, command) in listed(TABLE) {
            assert_eq!(find(TABLE, &press), Some(command));
        }
    }

    #[test]
    fn arrows_only_without_modifiers() {
        assert_eq!(KeyPress::plain("ArrowLeft").arrow(), Some((0, -1)));
        assert_eq!(Mods::Shift.example("ArrowLeft").arrow(), None);
        assert_eq!(KeyPress::plain("a").arrow(), None);
    }
}
