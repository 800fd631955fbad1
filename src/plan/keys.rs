//! The Plan view's keyboard shortcuts: one table, read both by the key
//! handler ([`command_for`]) and by the help overlay ([`SHORTCUTS`]), so the
//! overlay can never list a key that does nothing.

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
}

/// When a shortcut works.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Only {
    Always,
    /// While stepping through policy iteration.
    PolicyIteration,
}

/// One row of the table.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Shortcut {
    /// The keys as the overlay prints them.
    pub keys: &'static str,
    /// What the row does (its catalogue id), as the overlay prints it.
    pub what: &'static str,
    pub command: PlanCommand,
    pub only: Only,
    /// The `KeyboardEvent.key` values (and whether Shift / Ctrl are held) that trigger it.
    matches: &'static [(&'static str, Mods)],
}

/// The modifiers a key needs.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Mods {
    None,
    Shift,
    Ctrl,
    CtrlShift,
    /// Shift may be held or not (characters typed with Shift on some layouts: `?`).
    Any,
}

/// Every shortcut of the Plan view, in the overlay's order.
pub const SHORTCUTS: &[Shortcut] = &[
    Shortcut {
        keys: "Space",
        what: "keys-step",
        command: PlanCommand::Step,
        only: Only::Always,
        matches: &[(" ", Mods::None)],
    },
    Shortcut {
        keys: "Shift+Space or .",
        what: "keys-step-state",
        command: PlanCommand::StepState,
        only: Only::Always,
        matches: &[(" ", Mods::Shift), (".", Mods::Any)],
    },
    Shortcut {
        keys: "Backspace",
        what: "keys-back",
        command: PlanCommand::Back,
        only: Only::Always,
        matches: &[("Backspace", Mods::None)],
    },
    Shortcut {
        keys: "Enter",
        what: "keys-run",
        command: PlanCommand::ToggleRun,
        only: Only::Always,
        matches: &[("Enter", Mods::None)],
    },
    Shortcut {
        keys: "R",
        what: "keys-reset",
        command: PlanCommand::Reset,
        only: Only::Always,
        matches: &[("r", Mods::None), ("R", Mods::Shift)],
    },
    Shortcut {
        keys: "V",
        what: "keys-evaluate",
        command: PlanCommand::Evaluate,
        only: Only::PolicyIteration,
        matches: &[("v", Mods::None), ("V", Mods::Shift)],
    },
    Shortcut {
        keys: "I",
        what: "keys-improve",
        command: PlanCommand::Improve,
        only: Only::PolicyIteration,
        matches: &[("i", Mods::None), ("I", Mods::Shift)],
    },
    Shortcut {
        keys: "Q",
        what: "keys-q",
        command: PlanCommand::ToggleQ,
        only: Only::Always,
        matches: &[("q", Mods::None), ("Q", Mods::Shift)],
    },
    Shortcut {
        keys: "F",
        what: "keys-presenter",
        command: PlanCommand::TogglePresenter,
        only: Only::Always,
        matches: &[("f", Mods::None), ("F", Mods::Shift)],
    },
    Shortcut {
        keys: "E",
        what: "keys-edit",
        command: PlanCommand::ToggleEdit,
        only: Only::Always,
        matches: &[("e", Mods::None), ("E", Mods::Shift)],
    },
    Shortcut {
        keys: "Ctrl+Z",
        what: "keys-undo",
        command: PlanCommand::Undo,
        only: Only::Always,
        matches: &[("z", Mods::Ctrl)],
    },
    Shortcut {
        keys: "Ctrl+Shift+Z or Ctrl+Y",
        what: "keys-redo",
        command: PlanCommand::Redo,
        only: Only::Always,
        matches: &[("Z", Mods::CtrlShift), ("z", Mods::CtrlShift), ("y", Mods::Ctrl)],
    },
    Shortcut {
        keys: "← ↑ → ↓",
        what: "keys-move",
        command: PlanCommand::Move(0, 0),
        only: Only::Always,
        matches: &[],
    },
    Shortcut {
        keys: "?",
        what: "keys-help",
        command: PlanCommand::ToggleHelp,
        only: Only::Always,
        matches: &[("?", Mods::Any)],
    },
    Shortcut {
        keys: "Esc",
        what: "keys-close",
        command: PlanCommand::CloseOverlays,
        only: Only::Always,
        matches: &[("Escape", Mods::Any)],
    },
];

fn mods_match(m: Mods, press: &KeyPress) -> bool {
    match m {
        Mods::None => !press.shift && !press.ctrl,
        Mods::Shift => press.shift && !press.ctrl,
        Mods::Ctrl => press.ctrl && !press.shift,
        Mods::CtrlShift => press.ctrl && press.shift,
        Mods::Any => !press.ctrl,
    }
}

/// The shortcuts that work now (the overlay's rows).
pub fn active(policy_iteration: bool) -> impl Iterator<Item = &'static Shortcut> {
    SHORTCUTS
        .iter()
        .filter(move |s| s.only == Only::Always || policy_iteration)
}

/// The command of a key press (`policy_iteration`: stepping through policy
/// iteration, where V and I are Evaluate and Improve).
pub fn command_for(press: &KeyPress, policy_iteration: bool) -> Option<PlanCommand> {
    if press.alt {
        return None;
    }
    if !press.ctrl && !press.shift {
        let arrow = match press.key.as_str() {
            "ArrowUp" => Some((-1, 0)),
            "ArrowDown" => Some((1, 0)),
            "ArrowLeft" => Some((0, -1)),
            "ArrowRight" => Some((0, 1)),
            _ => None,
        };
        if let Some((dr, dc)) = arrow {
            return Some(PlanCommand::Move(dr, dc));
        }
    }
    active(policy_iteration)
        .find(|s| s.matches.iter().any(|(k, m)| *k == press.key && mods_match(*m, press)))
        .map(|s| s.command)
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
            let pi = s.only == Only::PolicyIteration;
            assert!(!s.matches.is_empty(), "{}", s.keys);
            for (k, m) in s.matches {
                let press = match m {
                    Mods::None | Mods::Any => with(k, false, false),
                    Mods::Shift => with(k, true, false),
                    Mods::Ctrl => with(k, false, true),
                    Mods::CtrlShift => with(k, true, true),
                };
                assert_eq!(command_for(&press, pi), Some(s.command), "{} ({k:?})", s.keys);
            }
        }
    }

    #[test]
    fn evaluate_and_improve_work_only_in_policy_iteration_and_e_stays_edit() {
        assert_eq!(command_for(&KeyPress::plain("i"), false), None);
        assert_eq!(command_for(&KeyPress::plain("v"), false), None);
        assert_eq!(command_for(&KeyPress::plain("i"), true), Some(PlanCommand::Improve));
        assert_eq!(command_for(&KeyPress::plain("v"), true), Some(PlanCommand::Evaluate));
        assert_eq!(command_for(&KeyPress::plain("e"), true), Some(PlanCommand::ToggleEdit));
        assert!(active(false).all(|s| s.only == Only::Always));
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
