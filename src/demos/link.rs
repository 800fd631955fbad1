//! Demonstrations in a share link: the compact text of the `;demos=` extra
//! of a `#v1:` fragment ([`crate::share`]), so a link reproduces a layout
//! *and* the demonstrations made on it.
//!
//! ```text
//! demos      = trajectory ("_" trajectory)*
//! trajectory = ROW "." COL "-" step+ ["."]
//! step       = ACTION [MOVE]
//! ```
//!
//! `ROW.COL` is the first cell (0-based, row 0 at the top, as in the file
//! format). Each step is its action, `U`, `R`, `D` or `L`, alone when the
//! agent moved one cell that way, else followed by where it did go: `u`,
//! `r`, `d`, `l` (one cell that way: the noise turned it) or `s` (it stayed:
//! a wall, the edge, or the `stay` noise). The cell after the last step is
//! the trajectory's end; a trailing `.` says the end is unknown (a file's
//! trajectory cut off without its end cell). So `4.0-UURRs` is up, up,
//! right, then right into a wall. Every character is one of RFC 3986's
//! unreserved ones, so the link carries it unescaped, about one character
//! a step.
//!
//! Decoding checks only the text ([`decode`]); the cells are checked
//! against the layout afterwards ([`Demonstrations::validate`]), like a
//! loaded file. Errors are located (trajectory and character, from 1).

use super::{Demonstrations, Step, Trajectory, MAX_TOTAL_STEPS, MAX_TRAJECTORIES, MAX_TRAJECTORY_STEPS};
use crate::gridworld::Action;
use thiserror::Error;

/// The key of the extra in a `#v1:` fragment.
pub const KEY: &str = "demos";
/// Longest `demos` text a link may carry (characters): with the layout and
/// the other settings it stays well inside [`crate::share::MAX_FRAGMENT_LEN`].
pub const MAX_LINK_CHARS: usize = 100_000;

/// Why a link's demonstrations cannot be read, or made.
#[derive(Debug, Error, Clone, PartialEq)]
pub enum LinkError {
    #[error("the demonstrations need {chars} characters; a link carries at most {max}: save them as a file instead", max = MAX_LINK_CHARS)]
    TooLong { chars: usize },
    #[error("{count} trajectories; at most {max} are allowed", max = MAX_TRAJECTORIES)]
    TooManyTrajectories { count: usize },
    #[error("trajectory {trajectory}, character {at}: {problem}")]
    Bad {
        trajectory: usize,
        at: usize,
        problem: LinkProblem,
    },
    #[error("trajectory {trajectory} moves from row {}, col {} to row {}, col {}, which is not a neighbouring cell", .from.0, .from.1, .to.0, .to.1)]
    NotANeighbour {
        trajectory: usize,
        from: (usize, usize),
        to: (usize, usize),
    },
}

/// What is wrong at one place of the text.
#[derive(Debug, Error, Clone, Copy, PartialEq, Eq)]
pub enum LinkProblem {
    #[error("expected the start cell as ROW.COL-")]
    Start,
    #[error("expected an action U, R, D or L")]
    Action,
    #[error("the trajectory has no step")]
    NoStep,
    #[error("the trajectory leaves the grid (above row 0 or left of column 0)")]
    OffGrid,
    #[error("the trajectory is longer than {max} steps", max = MAX_TRAJECTORY_STEPS)]
    TooLong,
    #[error("more than {max} steps in all", max = MAX_TOTAL_STEPS)]
    TooManySteps,
}

fn action_letter(a: Action) -> char {
    match a {
        Action::Up => 'U',
        Action::Right => 'R',
        Action::Down => 'D',
        Action::Left => 'L',
    }
}

/// The displacement's letter: `u r d l` or `s`; `None` when it is not one
/// cell or none.
fn move_letter(from: (usize, usize), to: (usize, usize)) -> Option<char> {
    let dr = to.0 as isize - from.0 as isize;
    let dc = to.1 as isize - from.1 as isize;
    Some(match (dr, dc) {
        (0, 0) => 's',
        (-1, 0) => 'u',
        (0, 1) => 'r',
        (1, 0) => 'd',
        (0, -1) => 'l',
        _ => return None,
    })
}

/// The compact text of `demos` (see the module docs). Consecutive cells
/// must be neighbours or equal, as they are on any gridworld after
/// [`Demonstrations::validate`].
pub fn encode(demos: &Demonstrations) -> Result<String, LinkError> {
    if demos.len() > MAX_TRAJECTORIES {
        return Err(LinkError::TooManyTrajectories { count: demos.len() });
    }
    let mut out = String::new();
    for (t, trajectory) in demos.trajectories.iter().enumerate() {
        let Some(first) = trajectory.steps.first() else {
            continue;
        };
        if !out.is_empty() {
            out.push('_');
        }
        out.push_str(&format!("{}.{}-", first.row, first.col));
        let nexts = trajectory
            .steps
            .iter()
            .skip(1)
            .map(Step::cell)
            .map(Some)
            .chain([trajectory.end]);
        for (step, next) in trajectory.steps.iter().zip(nexts) {
            out.push(action_letter(step.action));
            let Some(next) = next else {
                break;
            };
            let letter = move_letter(step.cell(), next).ok_or(LinkError::NotANeighbour {
                trajectory: t + 1,
                from: step.cell(),
                to: next,
            })?;
            let (dr, dc) = step.action.delta();
            let straight = match letter {
                'u' => (dr, dc) == (-1, 0),
                'r' => (dr, dc) == (0, 1),
                'd' => (dr, dc) == (1, 0),
                'l' => (dr, dc) == (0, -1),
                _ => false,
            };
            if !straight {
                out.push(letter);
            }
        }
        if trajectory.end.is_none() {
            out.push('.');
        }
        if out.len() > MAX_LINK_CHARS {
            return Err(LinkError::TooLong { chars: out.len() });
        }
    }
    Ok(out)
}

/// Reads the compact text (the cells are not yet checked against a layout).
pub fn decode(text: &str) -> Result<Demonstrations, LinkError> {
    if text.len() > MAX_LINK_CHARS {
        return Err(LinkError::TooLong { chars: text.len() });
    }
    let mut trajectories = Vec::new();
    if text.is_empty() {
        return Ok(Demonstrations { trajectories });
    }
    let mut total = 0usize;
    for (t, part) in text.split('_').enumerate() {
        if t >= MAX_TRAJECTORIES {
            return Err(LinkError::TooManyTrajectories {
                count: text.split('_').count(),
            });
        }
        let bad = |at: usize, problem| LinkError::Bad {
            trajectory: t + 1,
            at,
            problem,
        };
        let (head, body) = part.split_once('-').ok_or(bad(1, LinkProblem::Start))?;
        let (row, col) = head.split_once('.').ok_or(bad(1, LinkProblem::Start))?;
        let digits = |s: &str| !s.is_empty() && s.len() <= 6 && s.bytes().all(|b| b.is_ascii_digit());
        if !digits(row) || !digits(col) {
            return Err(bad(1, LinkProblem::Start));
        }
        let mut at: (usize, usize) = (row.parse().expect("digits"), col.parse().expect("digits"));
        let offset = head.len() + 2;
        let chars: Vec<char> = body.chars().collect();
        let (body, open_end) = match chars.last() {
            Some('.') => (&chars[..chars.len() - 1], true),
            _ => (&chars[..], false),
        };
        let mut steps = Vec::new();
        let mut i = 0;
        while i < body.len() {
            let action = match body[i] {
                'U' => Action::Up,
                'R' => Action::Right,
                'D' => Action::Down,
                'L' => Action::Left,
                _ => return Err(bad(offset + i, LinkProblem::Action)),
            };
            if steps.len() >= MAX_TRAJECTORY_STEPS {
                return Err(bad(offset + i, LinkProblem::TooLong));
            }
            total += 1;
            if total > MAX_TOTAL_STEPS {
                return Err(bad(offset + i, LinkProblem::TooManySteps));
            }
            steps.push(Step {
                row: at.0,
                col: at.1,
                action,
            });
            let (delta, width) = match body.get(i + 1) {
                Some('u') => ((-1, 0), 2),
                Some('r') => ((0, 1), 2),
                Some('d') => ((1, 0), 2),
                Some('l') => ((0, -1), 2),
                Some('s') => ((0, 0), 2),
                _ => (action.delta(), 1),
            };
            if open_end && i + width >= body.len() {
                // The last step of a trajectory whose end is unknown: no next cell
                // (`0.0-U.` went up from the top row, to wherever it went).
                break;
            }
            let row = at.0 as isize + delta.0;
            let col = at.1 as isize + delta.1;
            if row < 0 || col < 0 {
                return Err(bad(offset + i, LinkProblem::OffGrid));
            }
            at = (row as usize, col as usize);
            i += width;
        }
        if steps.is_empty() {
            return Err(bad(offset, LinkProblem::NoStep));
        }
        trajectories.push(Trajectory {
            steps,
            end: (!open_end).then_some(at),
        });
    }
    Ok(Demonstrations { trajectories })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::demos::{generate, Execution, Generation};
    use crate::gridworld::presets;

    #[test]
    fn the_text_is_compact_and_readable() {
        let d = Demonstrations::new(vec![
            Trajectory {
                steps: vec![
                    Step {
                        row: 4,
                        col: 0,
                        action: Action::Up,
                    },
                    Step {
                        row: 3,
                        col: 0,
                        action: Action::Right,
                    },
                    Step {
                        row: 2,
                        col: 0,
                        action: Action::Right,
                    },
                ],
                end: Some((2, 0)),
            },
            Trajectory {
                steps: vec![Step {
                    row: 0,
                    col: 1,
                    action: Action::Left,
                }],
                end: None,
            },
        ]);
        let text = encode(&d).unwrap();
        // Up went up; right slipped up (noise); right stayed (a wall); the second ends unknown.
        assert_eq!(text, "4.0-URuRs_0.1-L.");
        assert_eq!(decode(&text).unwrap(), d);
    }

    #[test]
    fn noisy_demonstrations_round_trip() {
        let g = presets::find("irl-goal-pit").unwrap().layout();
        let mut config = Generation::optimal(vec![(4, 0), (0, 0), (3, 3)]);
        config.episodes_per_start = 20;
        config.epsilon = 0.3;
        config.seed = 5;
        let d = generate(&g, &config).unwrap();
        let text = encode(&d).unwrap();
        assert!(text.bytes().all(|b| b.is_ascii_alphanumeric() || b"-._~".contains(&b)));
        assert!(
            text.len() < 3 * d.total_steps(),
            "{} characters for {} steps",
            text.len(),
            d.total_steps()
        );
        let back = decode(&text).unwrap();
        assert_eq!(back, d);
        back.validate(&g).unwrap();
        config.execution = Execution::NoiseFree;
        let d = generate(&g, &config).unwrap();
        assert_eq!(decode(&encode(&d).unwrap()).unwrap(), d);
    }

    #[test]
    fn a_trajectory_cut_off_after_a_step_towards_the_edge_round_trips() {
        for (row, col, action) in [(0, 0, Action::Up), (3, 0, Action::Left)] {
            let d = Demonstrations::new(vec![Trajectory {
                steps: vec![
                    Step {
                        row: row + 1,
                        col,
                        action: Action::Up,
                    },
                    Step { row, col, action },
                ],
                end: None,
            }]);
            let text = encode(&d).unwrap();
            assert!(text.ends_with('.'), "{text}");
            assert_eq!(decode(&text), Ok(d), "{text}");
        }
    }

    #[test]
    fn damaged_text_is_a_located_error() {
        let at = |text: &str| match decode(text) {
            Err(LinkError::Bad {
                trajectory,
                at,
                problem,
                ..
            }) => (trajectory, at, problem),
            other => panic!("{text}: {other:?}"),
        };
        assert_eq!(at("x"), (1, 1, LinkProblem::Start));
        assert_eq!(at("4.0-UU_4,0-R"), (2, 1, LinkProblem::Start));
        assert_eq!(at("4.0-UXR"), (1, 6, LinkProblem::Action));
        assert_eq!(at("4.0-"), (1, 5, LinkProblem::NoStep));
        assert_eq!(at("0.0-U"), (1, 5, LinkProblem::OffGrid));
        assert_eq!(at("4.0-Ru.."), (1, 7, LinkProblem::Action));
        assert!(matches!(
            decode(&"U".repeat(MAX_LINK_CHARS + 1)),
            Err(LinkError::TooLong { .. })
        ));
        assert_eq!(decode("").unwrap(), Demonstrations::default());
        // A decoded text that does not fit the layout is caught by validation.
        let g = presets::find("irl-goal-pit").unwrap().layout();
        assert!(decode("4.0-RRRRR").unwrap().validate(&g).is_err(), "(4, 4) is a wall");
    }
}
