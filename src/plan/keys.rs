//! The Plan view's keyboard shortcuts: one table, read both by the key
//! handler ([`command_for`]) and by the help overlay ([`SHORTCUTS`]), so the
//! overlay can never list a key that does nothing (the shared machinery is
//! [`crate::shortcuts`]).

pub use crate::shortcuts::KeyPress;
use crate::shortcuts::{close_row, find, help_row, presenter_row, Mods, Shortcut};

/// What a shortcut does.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum PlanCommand {
    Step,
    StepState,
    Back,
    ToggleRun,
    Reset,
    Evaluate,
    Improve,
    ToggleQ,
    TogglePresenter,
    ToggleEdit,
    ToggleHelp,
    CloseOverlays,
    Undo,
    Redo,
    /// Move the selection by (Δrow, Δcol).
    Move(i8, i8),
}

/// When a shortcut works.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Only {
    Always,
    /// While stepping through policy iteration.
    PolicyIteration,
}

impl PlanCommand {
    /// When the command's key works.
    pub fn only(self) -> Only {
        match self {
            PlanCommand::Evaluate | PlanCommand::Improve => Only::PolicyIteration,
            _ => Only::Always,
        }
    }
}

/// Every shortcut of the Plan view, in the overlay's order.
pub const SHORTCUTS: &[Shortcut<PlanCommand>] = &[
    Shortcut {
        keys: "Space",
        what: "keys-step",
        command: PlanCommand::Step,
        matches: &[(" ", Mods::None)],
    },
    Shortcut {
        keys: "Shift+Space or .",
        what: "keys-step-state",
        command: PlanCommand::StepState,
        matches: &[(" ", Mods::Shift), (".", Mods::Any)],
    },
    Shortcut {
        keys: "Backspace",
        what: "keys-back",
        command: PlanCommand::Back,
        matches: &[("Backspace", Mods::None)],
    },
    Shortcut {
        keys: "Enter",
        what: "keys-run",
        command: PlanCommand::ToggleRun,
        matches: &[("Enter", Mods::None)],
    },
    Shortcut {
        keys: "R",
        what: "keys-reset",
        command: PlanCommand::Reset,
        matches: crate::letter!("r", "R"),
    },
    Shortcut {
        keys: "V",
        what: "keys-evaluate",
        command: PlanCommand::Evaluate,
        matches: crate::letter!("v", "V"),
    },
    Shortcut {
        keys: "I",
        what: "keys-improve",
        command: PlanCommand::Improve,
        matches: crate::letter!("i", "I"),
    },
    Shortcut {
        keys: "Q",
        what: "keys-q",
        command: PlanCommand::ToggleQ,
        matches: crate::letter!("q", "Q"),
    },
    presenter_row(PlanCommand::TogglePresenter),
    Shortcut {
        keys: "E",
        what: "keys-edit",
        command: PlanCommand::ToggleEdit,
        matches: crate::letter!("e", "E"),
    },
    Shortcut {
        keys: "Ctrl+Z",
        what: "keys-undo",
        command: PlanCommand::Undo,
        matches: &[("z", Mods::Ctrl)],
    },
    Shortcut {
        keys: "Ctrl+Shift+Z or Ctrl+Y",
        what: "keys-redo",
        command: PlanCommand::Redo,
        matches: &[("Z", Mods::CtrlShift), ("z", Mods::CtrlShift), ("y", Mods::Ctrl)],
    },
    Shortcut {
        keys: "← ↑ → ↓",
        what: "keys-move",
        command: PlanCommand::Move(0, 0),
        matches: &[],
    },
    help_row(PlanCommand::ToggleHelp),
    close_row(PlanCommand::CloseOverlays),
];

/// The shortcuts that work now (the overlay's rows).
pub fn active(policy_iteration: bool) -> impl Iterator<Item = &'static Shortcut<PlanCommand>> {
    SHORTCUTS
        .iter()
        .filter(move |s| s.command.only() == Only::Always || policy_iteration)
}

/// The command of a key press (`policy_iteration`: stepping through policy
/// iteration, where V and I are Evaluate and Improve).
pub fn command_for(press: &KeyPress, policy_iteration: bool) -> Option<PlanCommand> {
    if let Some((dr, dc)) = press.arrow() {
        return Some(PlanCommand::Move(dr, dc));
    }
    find(active(policy_iteration), press)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn with(key: &str, shift: bool, ctrl: bool) -> KeyPress {
        KeyPress {
            key: key.into(),
            shift,
            ctrl,
            alt: false,
        }
    }

    #[test]
    fn every_row_of_the_overlay_has_a_key_that_does_it() {
        for s in SHORTCUTS {
            if let PlanCommand::Move(..) = s.command {
                for k in ["ArrowUp", "ArrowDown", "ArrowLeft", "ArrowRight"] {
                    assert!(matches!(
                        command_for(&KeyPress::plain(k), false),
                        Some(PlanCommand::Move(..))
                    ));
                }
                continue;
            }
            assert!(!s.matches.is_empty(), "{}", s.keys);
        }
        for (press, command) in crate::shortcuts::listed(SHORTCUTS) {
            let pi = command.only() == Only::PolicyIteration;
            assert_eq!(command_for(&press, pi), Some(command), "{press:?}");
        }
    }

    #[test]
    fn evaluate_and_improve_work_only_in_policy_iteration_and_e_stays_edit() {
        assert_eq!(command_for(&KeyPress::plain("i"), false), None);
        assert_eq!(command_for(&KeyPress::plain("v"), false), None);
        assert_eq!(command_for(&KeyPress::plain("i"), true), Some(PlanCommand::Improve));
        assert_eq!(command_for(&KeyPress::plain("v"), true), Some(PlanCommand::Evaluate));
        assert_eq!(command_for(&KeyPress::plain("e"), true), Some(PlanCommand::ToggleEdit));
        assert!(active(false).all(|s| s.command.only() == Only::Always));
        assert!(active(true).any(|s| s.command == PlanCommand::Improve));
    }

    #[test]
    fn modifiers_pick_the_right_command() {
        assert_eq!(command_for(&with(" ", false, false), false), Some(PlanCommand::Step));
        assert_eq!(
            command_for(&with(" ", true, false), false),
            Some(PlanCommand::StepState)
        );
        assert_eq!(command_for(&with("z", false, true), false), Some(PlanCommand::Undo));
        assert_eq!(command_for(&with("Z", true, true), false), Some(PlanCommand::Redo));
        assert_eq!(command_for(&with("y", false, true), false), Some(PlanCommand::Redo));
        // Ctrl+R is the browser's reload, not Reset.
        assert_eq!(command_for(&with("r", false, true), false), None);
        let alt = KeyPress {
            alt: true,
            ..KeyPress::plain("r")
        };
        assert_eq!(command_for(&alt, false), None);
    }
}
