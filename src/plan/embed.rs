//! Embedding the Plan view in a slide deck: the link option `;embed=grid`
//! (only the grid) or `;embed=stepper` (the grid and the stepping buttons),
//! and the `postMessage` interface a deck drives it with.
//!
//! A command is a JSON object with a `type`:
//!
//! | command | does |
//! |---|---|
//! | `{"type": "step"}` | one sweep (policy iteration: the next phase) |
//! | `{"type": "step-state"}` | one state's backup |
//! | `{"type": "back"}` | undoes the last step |
//! | `{"type": "reset"}` | back to U = 0 |
//! | `{"type": "run"}` | Run / Pause |
//! | `{"type": "set", "gamma": 0.9, "noise": 0.2, "livingReward": -0.04}` | any of the three |
//! | `{"type": "select", "row": 2, "col": 0}` | selects a cell (0-based from the top) |
//! | `{"type": "state"}` | nothing; the reply says where the view is |
//!
//! Every command with a `type` gets a reply (see [`reply`]):
//! `{"type": "rl-lab", "command": "step", "ok": true, "sweeps": 3, "mode":
//! "value-iteration", "status": "…", "gamma": 0.9, "noise": 0.2,
//! "livingReward": -0.04, "converged": false}`, or `"ok": false` with an
//! `"error"` in English. Messages without a `type` string are not for the
//! app (browser extensions post them too) and are ignored.

use super::{Mode, PlanLab, PlanMsg, StepChoice, StepKind};
use crate::i18n::Lang;
use serde_json::{json, Value};
use thiserror::Error;

/// What an embedded view shows.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Embed {
    /// Only the grid (with its status line).
    Grid,
    /// The grid and the stepping buttons.
    Stepper,
}

impl Embed {
    /// `;embed=grid` or `;embed=stepper`.
    pub fn parse(v: &str) -> Option<Self> {
        match v {
            "grid" => Some(Embed::Grid),
            "stepper" => Some(Embed::Stepper),
            _ => None,
        }
    }
}

/// Why a command was refused.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum CommandError {
    #[error("unknown command type `{0}`: use step, step-state, back, reset, run, set, select or state")]
    Unknown(String),
    #[error("`{field}` must be a number")]
    NotANumber { field: &'static str },
    #[error("`set` needs at least one of gamma, noise, livingReward")]
    NothingToSet,
    /// A value the view's own field would refuse (γ = 1.5, noise −1): the
    /// view's message, and nothing changed.
    #[error("{0}; nothing was changed")]
    OutOfRange(String),
    #[error("`select` needs row and col, whole numbers inside the grid")]
    BadCell,
}

/// A command from the deck, read: its name and the messages it makes.
#[derive(Debug, Clone, PartialEq)]
pub struct Command {
    pub name: String,
    pub msgs: Vec<PlanMsg>,
}

/// Reads a posted message: `None` when it is not for the app (no `type`).
pub fn parse(data: &Value, lab: &PlanLab) -> Option<Result<Command, CommandError>> {
    let name = data.get("type")?.as_str()?.to_string();
    let number = |field: &'static str| -> Result<Option<f64>, CommandError> {
        match data.get(field) {
            None | Some(Value::Null) => Ok(None),
            Some(v) => v.as_f64().map(Some).ok_or(CommandError::NotANumber { field }),
        }
    };
    let msgs = (|| {
        Ok(match name.as_str() {
            "step" => stepping(lab, PlanMsg::Step(StepKind::Sweep)),
            "step-state" => stepping(lab, PlanMsg::Step(StepKind::State)),
            "back" => vec![PlanMsg::Step(StepKind::Back)],
            "reset" => vec![PlanMsg::Reset],
            "run" => stepping(lab, PlanMsg::ToggleRun),
            "state" => Vec::new(),
            "set" => {
                let mut msgs = Vec::new();
                if let Some(g) = number("gamma")? {
                    msgs.push(PlanMsg::SetDiscount(g));
                }
                if let Some(n) = number("noise")? {
                    msgs.push(PlanMsg::SetNoise(n));
                }
                if let Some(r) = number("livingReward")? {
                    msgs.push(PlanMsg::SetLivingReward(r));
                }
                if msgs.is_empty() {
                    return Err(CommandError::NothingToSet);
                }
                // All or nothing: the parameters as they would be, checked
                // as the view's fields check them, before any is applied.
                let mut p = *lab.grid().params();
                for m in &msgs {
                    match *m {
                        PlanMsg::SetDiscount(g) => p.discount = g,
                        PlanMsg::SetNoise(n) => p.noise = n,
                        PlanMsg::SetLivingReward(r) => p.living_reward = r,
                        _ => {}
                    }
                }
                if let Err(e) = lab.grid().with_params(p) {
                    return Err(CommandError::OutOfRange(e.to_string()));
                }
                msgs
            }
            "select" => {
                let g = lab.grid();
                let whole = |f: &str| data.get(f).and_then(Value::as_u64).map(|v| v as usize);
                match (whole("row"), whole("col")) {
                    (Some(r), Some(c)) if r < g.rows() && c < g.cols() => vec![PlanMsg::ClickCell(g.index(r, c))],
                    _ => return Err(CommandError::BadCell),
                }
            }
            other => return Err(CommandError::Unknown(other.to_string())),
        })
    })();
    Some(msgs.map(|msgs| Command { name, msgs }))
}

/// `msg`, first switching the live view to stepping value iteration from
/// U = 0 (a deck that says "step" means the lecture's algorithm).
fn stepping(lab: &PlanLab, msg: PlanMsg) -> Vec<PlanMsg> {
    if lab.stepping.mode == Mode::Live {
        vec![PlanMsg::SetMode(Mode::Step(StepChoice::ValueIteration)), msg]
    } else {
        vec![msg]
    }
}

/// The reply to a command: where the view is now, or why it was refused.
pub fn reply(command: &str, result: Result<(), &CommandError>, lab: &PlanLab, lang: Lang) -> Value {
    let p = lab.grid().params();
    let mode = match lab.stepping.mode {
        Mode::Live => "live".to_string(),
        Mode::Step(c) => c.id().to_string(),
    };
    let (sweeps, converged, status) = match lab.stepping.mode {
        Mode::Live => (
            lab.problem.solved.sweeps,
            lab.problem.solved.convergence == crate::solve::Convergence::Converged,
            lab.problem.status().render(lang),
        ),
        Mode::Step(_) => (
            lab.stepping.lecture.sweeps(),
            lab.stepping.lecture.is_converged(),
            lab.stepping.status().render(lang),
        ),
    };
    let mut out = json!({
        "type": "rl-lab",
        "command": command,
        "ok": result.is_ok(),
        "mode": mode,
        "sweeps": sweeps,
        "converged": converged,
        "status": status,
        "gamma": p.discount,
        "noise": p.noise,
        "livingReward": p.living_reward,
    });
    if let Err(e) = result {
        out["error"] = Value::String(e.to_string());
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::lab::Lab;

    fn run(lab: &mut PlanLab, data: Value) -> Value {
        let cmd = parse(&data, lab).expect("a command");
        match cmd {
            Ok(c) => {
                for m in c.msgs {
                    lab.apply(m, 0.0);
                }
                reply(&c.name, Ok(()), lab, Lang::En)
            }
            Err(e) => reply(data["type"].as_str().unwrap(), Err(&e), lab, Lang::En),
        }
    }

    #[test]
    fn a_deck_steps_value_iteration_backs_and_sets_gamma() {
        let mut lab = PlanLab::new();
        // The live view steps value iteration from U = 0 when told to step.
        let r = run(&mut lab, json!({"type": "step"}));
        assert_eq!(r["ok"], true);
        assert_eq!(r["sweeps"], 1);
        assert_eq!(r["mode"], "value-iteration");
        run(&mut lab, json!({"type": "step"}));
        let r = run(&mut lab, json!({"type": "back"}));
        assert_eq!(r["sweeps"], 1);
        let r = run(&mut lab, json!({"type": "set", "gamma": 0.9}));
        assert_eq!(r["gamma"], 0.9);
        let r = run(&mut lab, json!({"type": "reset"}));
        assert_eq!(r["sweeps"], 0);
        // U₁ = R(s) = −0.04 at the start after one sweep (AIMA's grid).
        run(&mut lab, json!({"type": "step"}));
        let start = lab.grid().index(2, 0);
        assert!((lab.display.utility[start] + 0.04).abs() < 1e-12);
    }

    #[test]
    fn bad_commands_are_refused_with_a_reason_and_change_nothing() {
        let mut lab = PlanLab::new();
        let before = *lab.grid().params();
        // Out of range: refused with the field's reason, nothing changed.
        for (field, value, reason) in [
            ("gamma", 1.5, "discount"),
            ("noise", -1.0, "noise"),
            ("livingReward", 1e9, "living reward"),
        ] {
            let r = run(&mut lab, json!({"type": "set", field: value}));
            assert_eq!(r["ok"], false, "{field} = {value}");
            let error = r["error"].as_str().unwrap();
            assert!(
                error.contains(reason) && error.ends_with("nothing was changed"),
                "{error}"
            );
            assert_eq!(r["gamma"], before.discount);
        }
        // One bad value of several: none is applied.
        let r = run(&mut lab, json!({"type": "set", "noise": 0.1, "gamma": 2.0}));
        assert_eq!(r["ok"], false);
        assert_eq!(r["noise"], lab.grid().params().noise);
        assert_ne!(r["noise"], 0.1);
        let r = run(&mut lab, json!({"type": "set", "gamma": "high"}));
        assert_eq!(r["ok"], false);
        assert!(r["error"].as_str().unwrap().contains("gamma"));
        let r = run(&mut lab, json!({"type": "fly"}));
        assert!(r["error"].as_str().unwrap().contains("unknown command"));
        let r = run(&mut lab, json!({"type": "select", "row": 9, "col": 0}));
        assert_eq!(r["ok"], false);
        assert_eq!(*lab.grid().params(), before);
        // Not for the app at all: no reply.
        assert!(parse(&json!({"source": "react-devtools"}), &lab).is_none());
        assert!(parse(&json!("hello"), &lab).is_none());
    }

    #[test]
    fn embed_modes_parse() {
        assert_eq!(Embed::parse("grid"), Some(Embed::Grid));
        assert_eq!(Embed::parse("stepper"), Some(Embed::Stepper));
        assert_eq!(Embed::parse("slides"), None);
    }
}
