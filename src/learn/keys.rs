//! The Learn view's keyboard shortcuts: one table, read both by the key
//! handler ([`command_for`]) and by the help overlay ([`SHORTCUTS`]); the
//! keys mean what they mean on the Plan view (Space steps, Enter runs,
//! R resets, Q shows Q, F is presenter mode, `?` this list), and the arrows
//! drive learner 1.

use crate::gridworld::Action;
pub use crate::shortcuts::KeyPress;
use crate::shortcuts::{close_row, find, help_row, presenter_row, Mods, Shortcut};

/// What a shortcut does.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum LearnCommand {
    /// One transition of every learner.
    Step,
    Episode,
    /// Run the set number of episodes, or stop the run.
    ToggleRun,
    Reset,
    ToggleQ,
    /// One step of learner 1 with this action (the arrow keys).
    Drive(Action),
    TogglePresenter,
    ToggleHelp,
    CloseOverlays,
}

/// Every shortcut of the Learn view, in the overlay's order.
pub const SHORTCUTS: &[Shortcut<LearnCommand>] = &[
    Shortcut {
        keys: "Space",
        what: "keys-learn-step",
        command: LearnCommand::Step,
        matches: &[(" ", Mods::None)],
    },
    Shortcut {
        keys: "E",
        what: "keys-learn-episode",
        command: LearnCommand::Episode,
        matches: crate::letter!("e", "E"),
    },
    Shortcut {
        keys: "Enter",
        what: "keys-learn-run",
        command: LearnCommand::ToggleRun,
        matches: &[("Enter", Mods::None)],
    },
    Shortcut {
        keys: "R",
        what: "keys-learn-reset",
        command: LearnCommand::Reset,
        matches: crate::letter!("r", "R"),
    },
    Shortcut {
        keys: "Q",
        what: "keys-q",
        command: LearnCommand::ToggleQ,
        matches: crate::letter!("q", "Q"),
    },
    Shortcut {
        keys: "← ↑ → ↓",
        what: "keys-learn-drive",
        command: LearnCommand::Drive(Action::Up),
        matches: &[],
    },
    presenter_row(LearnCommand::TogglePresenter),
    help_row(LearnCommand::ToggleHelp),
    close_row(LearnCommand::CloseOverlays),
];

/// The command of a key press.
pub fn command_for(press: &KeyPress) -> Option<LearnCommand> {
    let drive = press.arrow().map(|arrow| match arrow {
        (-1, _) => Action::Up,
        (1, _) => Action::Down,
        (_, -1) => Action::Left,
        _ => Action::Right,
    });
    drive.map(LearnCommand::Drive).or_else(|| find(SHORTCUTS, press))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_row_of_the_overlay_has_a_key_that_does_it() {
        for (press, command) in crate::shortcuts::listed(SHORTCUTS) {
            assert_eq!(command_for(&press), Some(command), "{press:?}");
        }
        for s in SHORTCUTS {
            assert!(
                !s.matches.is_empty() || matches!(s.command, LearnCommand::Drive(_)),
                "{}",
                s.keys
            );
        }
        let arrows = [
            ("ArrowUp", Action::Up),
            ("ArrowDown", Action::Down),
            ("ArrowLeft", Action::Left),
            ("ArrowRight", Action::Right),
        ];
        for (key, action) in arrows {
            assert_eq!(command_for(&KeyPress::plain(key)), Some(LearnCommand::Drive(action)));
        }
    }

    #[test]
    fn the_keys_mean_what_they_mean_on_the_plan_view() {
        use crate::plan::keys::{command_for as plan, PlanCommand};
        let same = [
            (" ", LearnCommand::Step, PlanCommand::Step),
            ("Enter", LearnCommand::ToggleRun, PlanCommand::ToggleRun),
            ("r", LearnCommand::Reset, PlanCommand::Reset),
            ("q", LearnCommand::ToggleQ, PlanCommand::ToggleQ),
            ("f", LearnCommand::TogglePresenter, PlanCommand::TogglePresenter),
            ("?", LearnCommand::ToggleHelp, PlanCommand::ToggleHelp),
            ("Escape", LearnCommand::CloseOverlays, PlanCommand::CloseOverlays),
        ];
        for (key, learn, p) in same {
            assert_eq!(command_for(&KeyPress::plain(key)), Some(learn), "{key:?}");
            assert_eq!(plan(&KeyPress::plain(key), false), Some(p), "{key:?}");
        }
        // Learn has no editor: E runs an episode there.
        assert_eq!(command_for(&KeyPress::plain("e")), Some(LearnCommand::Episode));
    }
}
