//! The Demonstrations view's words for what can go wrong: every error of
//! [`crate::demos`], [`crate::demos::link`] and [`crate::irl`] as a
//! catalogue [`Text`] (`static/i18n/*/demos.ftl`), with the same location
//! (trajectory, step, line, column, cell) the error carries, so a student
//! reads "trajectory 2, step 5: …" in their own language.
//!
//! The few errors whose detail is free English text from a lower layer (a
//! JSON parser's message, a layout error) keep that detail verbatim inside a
//! translated sentence.

use super::link::{LinkError, LinkProblem};
use super::{DemoError, RecordError, StepProblem};
use crate::gridworld::Action;
use crate::i18n::Text;
use crate::irl::IrlError;

/// "row 2, col 0" (0-based, as in the file format).
pub fn cell(cell: (usize, usize)) -> Text {
    Text::new("demos-cell").arg("row", cell.0).arg("col", cell.1)
}

/// A reward with its sign: "+1", "−1", "0" (in the language's notation).
pub fn signed(value: f64) -> Text {
    Text::new("demos-signed")
        .arg("sign", if value > 0.0 { "+" } else { "" })
        .short("value", value)
}

/// An action's name.
pub fn action(a: Action) -> Text {
    Text::new(match a {
        Action::Up => "demos-action-up",
        Action::Right => "demos-action-right",
        Action::Down => "demos-action-down",
        Action::Left => "demos-action-left",
    })
}

/// The kind of a JSON value, as the file errors name it.
fn json_kind(kind: &str) -> Text {
    match kind {
        "null" => Text::new("demos-json-null"),
        "a true/false value" => Text::new("demos-json-bool"),
        "a number" => Text::new("demos-json-number"),
        "a string" => Text::new("demos-json-string"),
        "an array" => Text::new("demos-json-array"),
        "an object" => Text::new("demos-json-object"),
        other => Text::verbatim(other),
    }
}

/// A demonstration (file or set) error.
pub fn demo_error(e: &DemoError) -> Text {
    match e {
        DemoError::NotJson { line, column, message } => Text::new("demos-err-not-json")
            .arg("line", *line)
            .arg("column", *column)
            .arg("message", message.as_str()),
        DemoError::TooLarge { bytes } => Text::new("demos-err-too-large")
            .arg("bytes", *bytes)
            .arg("max", super::file::MAX_FILE_BYTES),
        DemoError::Shape(detail) => Text::new("demos-err-shape").arg("detail", detail.as_str()),
        DemoError::NotAnArray { trajectory, found } => Text::new("demos-err-not-array")
            .arg("trajectory", *trajectory)
            .arg("found", json_kind(found)),
        DemoError::EmptyTrajectory { trajectory } => {
            Text::new("demos-err-empty-trajectory").arg("trajectory", *trajectory)
        }
        DemoError::LongTrajectory { trajectory, steps } => Text::new("demos-err-long-trajectory")
            .arg("trajectory", *trajectory)
            .arg("steps", *steps)
            .arg("max", super::MAX_TRAJECTORY_STEPS),
        DemoError::TooManyTrajectories { count } => Text::new("demos-err-too-many-trajectories")
            .arg("count", *count)
            .arg("max", super::MAX_TRAJECTORIES),
        DemoError::TooManySteps { count } => Text::new("demos-err-too-many-steps")
            .arg("count", *count)
            .arg("max", super::MAX_TOTAL_STEPS),
        DemoError::Step {
            trajectory,
            step,
            problem,
        } => Text::new("demos-err-step")
            .arg("trajectory", *trajectory)
            .arg("step", *step)
            .arg("problem", step_problem(problem)),
        DemoError::Empty => Text::new("demos-err-empty"),
        DemoError::Setting(detail) => Text::verbatim(detail.as_str()),
    }
}

/// What is wrong with one step of a file or set.
pub fn step_problem(p: &StepProblem) -> Text {
    match p {
        StepProblem::NotAnObject(kind) => Text::new("demos-step-not-object").arg("found", json_kind(kind)),
        StepProblem::Missing(field) => Text::new("demos-step-missing").arg("field", *field),
        StepProblem::BadIndex { field, value } => Text::new("demos-step-bad-index")
            .arg("field", *field)
            .arg("value", value.as_str()),
        StepProblem::UnknownAction(a) => Text::new("demos-step-unknown-action").arg("value", a.as_str()),
        StepProblem::UnknownKey(k) => Text::new("demos-step-unknown-key").arg("key", k.as_str()),
        StepProblem::EndNotLast => Text::new("demos-step-end-not-last"),
        StepProblem::OutsideGrid { row, col, rows, cols } => Text::new("demos-step-outside")
            .arg("cell", cell((*row, *col)))
            .arg("rows", *rows)
            .arg("cols", *cols),
        StepProblem::Wall { row, col } => Text::new("demos-step-wall").arg("cell", cell((*row, *col))),
        StepProblem::TerminalAction { row, col } => {
            Text::new("demos-step-terminal-action").arg("cell", cell((*row, *col)))
        }
        StepProblem::Unreachable { from, action: a, to } => Text::new("demos-step-unreachable")
            .arg("action", action(*a))
            .arg("from", cell(*from))
            .arg("to", cell(*to)),
    }
}

/// A recorder error.
pub fn record_error(e: &RecordError) -> Text {
    match e {
        RecordError::NotRecording => Text::new("demos-rec-err-not-recording"),
        RecordError::Cell(detail) => Text::verbatim(detail.as_str()),
        RecordError::NotAdjacent { from, to } => Text::new("demos-rec-err-not-adjacent")
            .arg("to", cell(*to))
            .arg("from", cell(*from)),
        RecordError::Full => Text::new("demos-rec-err-full").arg("max", super::MAX_TRAJECTORIES),
    }
}

/// A share-link error.
pub fn link_error(e: &LinkError) -> Text {
    match e {
        LinkError::TooLong { chars } => Text::new("demos-link-err-too-long")
            .arg("chars", *chars)
            .arg("max", super::link::MAX_LINK_CHARS),
        LinkError::TooManyTrajectories { count } => Text::new("demos-err-too-many-trajectories")
            .arg("count", *count)
            .arg("max", super::MAX_TRAJECTORIES),
        LinkError::Bad {
            trajectory,
            at,
            problem,
        } => Text::new("demos-link-err-bad")
            .arg("trajectory", *trajectory)
            .arg("at", *at)
            .arg(
                "problem",
                Text::new(match problem {
                    LinkProblem::Start => "demos-link-problem-start",
                    LinkProblem::Action => "demos-link-problem-action",
                    LinkProblem::NoStep => "demos-link-problem-no-step",
                    LinkProblem::OffGrid => "demos-link-problem-off-grid",
                    LinkProblem::TooLong => "demos-link-problem-too-long",
                    LinkProblem::TooManySteps => "demos-link-problem-too-many-steps",
                }),
            ),
        LinkError::NotANeighbour { trajectory, from, to } => Text::new("demos-link-err-not-neighbour")
            .arg("trajectory", *trajectory)
            .arg("from", cell(*from))
            .arg("to", cell(*to)),
    }
}

/// An inverse-RL error.
pub fn irl_error(e: &IrlError) -> Text {
    match e {
        IrlError::Demonstrations(d) => demo_error(d),
        IrlError::NoDemonstrations => Text::new("demos-irl-err-no-demos"),
        IrlError::PolicyTable { horizon, open, entries } => Text::new("demos-irl-err-table")
            .arg("horizon", *horizon)
            .arg("open", *open)
            .arg("entries", *entries),
        IrlError::RewardRange { at, value } => Text::new("demos-irl-err-reward-range")
            .arg("cell", cell(*at))
            .short("value", *value),
        other => Text::verbatim(other.to_string()),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::i18n::Lang;

    #[test]
    fn located_errors_keep_their_place_in_every_language() {
        let e = DemoError::Step {
            trajectory: 2,
            step: 5,
            problem: StepProblem::Wall { row: 1, col: 1 },
        };
        assert_eq!(
            demo_error(&e).render(Lang::En),
            "trajectory 2, step 5: row 1, col 1 is a wall"
        );
        for lang in [Lang::Sl, Lang::De] {
            let text = demo_error(&e).render(lang);
            assert!(text.contains('2') && text.contains('5') && text.contains('1'), "{text}");
            assert_ne!(text, demo_error(&e).render(Lang::En));
        }
        let e = LinkError::Bad {
            trajectory: 1,
            at: 6,
            problem: LinkProblem::Action,
        };
        assert_eq!(
            link_error(&e).render(Lang::En),
            "trajectory 1, character 6: expected an action U, R, D or L"
        );
    }
}
