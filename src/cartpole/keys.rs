//! The cart-pole view's keyboard shortcuts: one table, read both by the key
//! handler ([`command_for`]) and by the help overlay ([`SHORTCUTS`]). ← and →
//! push the cart; Space pauses, as it steps on the other views; F is
//! presenter mode and `?` this list, as everywhere.

use crate::cartpole::Action;
pub use crate::shortcuts::KeyPress;
use crate::shortcuts::{close_row, find, help_row, presenter_row, Mods, Shortcut};

/// What a shortcut does.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum CartpoleCommand {
    /// Push the cart left or right (the student's turn).
    Push(Action),
    TogglePause,
    NewEpisode,
    /// Train the chosen learners, or stop training.
    ToggleTrain,
    TogglePresenter,
    ToggleHelp,
    CloseOverlays,
}

/// Every shortcut of the cart-pole view, in the overlay's order.
pub const SHORTCUTS: &[Shortcut<CartpoleCommand>] = &[
    Shortcut {
        keys: "←",
        what: "keys-cp-left",
        command: CartpoleCommand::Push(Action::Left),
        matches: &[("ArrowLeft", Mods::None)],
    },
    Shortcut {
        keys: "→",
        what: "keys-cp-right",
        command: CartpoleCommand::Push(Action::Right),
        matches: &[("ArrowRight", Mods::None)],
    },
    Shortcut {
        keys: "Space",
        what: "keys-cp-pause",
        command: CartpoleCommand::TogglePause,
        matches: &[(" ", Mods::None)],
    },
    Shortcut {
        keys: "N",
        what: "keys-cp-new",
        command: CartpoleCommand::NewEpisode,
        matches: crate::letter!("n", "N"),
    },
    Shortcut {
        keys: "Enter",
        what: "keys-cp-train",
        command: CartpoleCommand::ToggleTrain,
        matches: &[("Enter", Mods::None)],
    },
    presenter_row(CartpoleCommand::TogglePresenter),
    help_row(CartpoleCommand::ToggleHelp),
    close_row(CartpoleCommand::CloseOverlays),
];

/// The command of a key press.
pub fn command_for(press: &KeyPress) -> Option<CartpoleCommand> {
    find(SHORTCUTS, press)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_row_of_the_overlay_has_a_key_that_does_it() {
        for s in SHORTCUTS {
            assert!(!s.matches.is_empty(), "{}", s.keys);
        }
        for (press, command) in crate::shortcuts::listed(SHORTCUTS) {
            assert_eq!(command_for(&press), Some(command), "{press:?}");
        }
        assert_eq!(command_for(&KeyPress::plain("ArrowUp")), None);
        assert_eq!(command_for(&crate::shortcuts::Mods::Shift.example("ArrowLeft")), None);
    }
}
