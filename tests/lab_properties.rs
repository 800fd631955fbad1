//! Every view's state machine under seeded random use (issue "Right answers
//! off the tested path"): sequences of messages drawn from all of a lab's
//! message variants — extreme and invalid numbers, random and broken
//! layouts, cells out of range, garbage files — interleaved with frames of a
//! fake clock that moves 1 ms each time it is read. After every message (and
//! every batch of frames) the lab must not panic, must claim convergence,
//! optimality or a solve only when a direct core computation agrees, and must
//! show the values that computation gives where that is cheap; the Plan
//! view's Back must return exactly to the state before the step.
//!
//! The runner is seeded (no file persistence), so a failure replays; proptest
//! shrinks it to a minimal message sequence, printed with the failure.
//! `LAB_CASES=1000 cargo test --test lab_properties` searches further (the
//! same seed, more cases per lab). Two paths the random runs reach seldom
//! are spelled out as tests of their own.
// Native only: proptest is a native-only dev-dependency.
#![cfg(not(target_arch = "wasm32"))]

use proptest::prelude::*;
use proptest::test_runner::{Config, RngAlgorithm, TestCaseError, TestRng, TestRunner};
use std::cell::Cell;
use std::fmt::Debug;

/// The runner's seed: the same cases on every run.
const SEED: [u8; 32] = *b"rl-lab: lab properties, seeded!!";

/// Runs `test` on `cases` cases of `strategy` with the seeded runner; a
/// failure panics with the minimal failing input.
fn check<S>(cases: u32, strategy: S, test: impl Fn(S::Value) -> Result<(), TestCaseError>)
where
    S: Strategy,
    S::Value: Debug,
{
    let cases = std::env::var("LAB_CASES")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(cases);
    let config = Config {
        cases,
        failure_persistence: None,
        max_shrink_iters: 4096,
        ..Config::default()
    };
    let mut runner = TestRunner::new_with_rng(config, TestRng::from_seed(RngAlgorithm::ChaCha, &SEED));
    if let Err(e) = runner.run(&strategy, test) {
        panic!("{e}");
    }
}

/// One thing the page does: a message, the same message n times (a
/// student pressing Step again and again), or up to n animation frames.
#[derive(Debug, Clone)]
enum Op<M> {
    Do(M),
    Repeat(M, usize),
    Frames(usize),
}

impl<M: Clone> Op<M> {
    /// The messages of the op, in order (none for frames).
    fn messages(&self) -> Vec<M> {
        match self {
            Op::Do(m) => vec![m.clone()],
            Op::Repeat(m, n) => vec![m.clone(); *n],
            Op::Frames(_) => Vec::new(),
        }
    }
}

/// Messages, repeated messages (drawn from `repeated`) and frames, at most
/// `max_len` ops; a message repeated at most `max_repeat` times, at most
/// `max_frames` frames at once.
fn ops<M: Debug + Clone + 'static>(
    msg: impl Strategy<Value = M> + 'static,
    repeated: impl Strategy<Value = M> + 'static,
    max_len: usize,
    max_repeat: usize,
    max_frames: usize,
) -> impl Strategy<Value = Vec<Op<M>>> {
    let op = prop_oneof![
        6 => msg.prop_map(Op::Do),
        2 => (repeated, 2..=max_repeat).prop_map(|(m, n)| Op::Repeat(m, n)),
        2 => (1..=max_frames).prop_map(Op::Frames),
    ];
    proptest::collection::vec(op, 1..=max_len)
}

/// The page's time and the budget clock: every read of the clock moves it 1 ms.
struct Time {
    now: Cell<f64>,
    clock: Cell<f64>,
}

impl Time {
    fn new() -> Time {
        Time {
            now: Cell::new(0.0),
            clock: Cell::new(0.0),
        }
    }
    /// The page time of the next message or frame (16 ms later).
    fn tick(&self) -> f64 {
        self.now.set(self.now.get() + 16.0);
        self.now.get()
    }
    fn read(&self) -> f64 {
        self.clock.set(self.clock.get() + 1.0);
        self.clock.get()
    }
}

/// Runs up to `n` frames while `lab` is busy.
fn frames<L: rl_lab::lab::Lab>(lab: &mut L, time: &Time, n: usize) {
    for _ in 0..n {
        if !lab.busy() {
            return;
        }
        let now = time.tick();
        lab.frame(now, &|| time.read());
    }
}

/// Numbers a typed field or a slider may send: ordinary, extreme and invalid.
fn wild() -> impl Strategy<Value = f64> {
    prop_oneof![
        Just(f64::NAN),
        Just(f64::INFINITY),
        Just(f64::NEG_INFINITY),
        Just(1e300),
        Just(-1e300),
        Just(1e-300),
        Just(0.0),
        Just(-0.0),
        Just(1.0),
        Just(-1.0),
        Just(-0.5),
        -3.0..3.0f64,
    ]
}

/// Short garbage: what a damaged file or link may hold.
fn garbage() -> impl Strategy<Value = String> {
    prop_oneof![
        Just(String::new()),
        Just("{".to_string()),
        Just("{\"format\": 1}".to_string()),
        Just("null".to_string()),
        Just("[]".to_string()),
        Just("\u{feff}\0\u{fffd}".to_string()),
        "\\PC{0,40}",
    ]
}

// ------------------------------------------------------------------ layouts

/// A random small layout in the text format: a few headers (wild values
/// included) and 1–4 × 1–5 cells.
fn layout_text() -> impl Strategy<Value = String> {
    let cell = prop_oneof![
        6 => Just("."),
        2 => Just("#"),
        1 => Just("S"),
        2 => Just("+1"),
        1 => Just("-1"),
        1 => Just("r-0.5"),
        1 => Just("r+2"),
        1 => Just("10"),
        1 => Just("0"),
    ];
    let gamma = prop_oneof![
        Just("0"),
        Just("0.5"),
        Just("0.9"),
        Just("0.99"),
        Just("1"),
        Just("1.5"),
        Just("-1"),
        Just("nan"),
        Just("inf"),
        Just("1e300"),
    ];
    let noise = prop_oneof![
        Just("0"),
        Just("0.2"),
        Just("0.5"),
        Just("1"),
        Just("-0.1"),
        Just("nan")
    ];
    let model = prop_oneof![Just("perpendicular"), Just("stay"), Just("adjacent"), Just("sideways")];
    let living = prop_oneof![
        Just("0"),
        Just("-0.04"),
        Just("1"),
        Just("-2"),
        Just("-1e300"),
        Just("inf")
    ];
    let convention = prop_oneof![Just("state"), Just("transition")];
    let headers = (
        proptest::option::of(gamma),
        proptest::option::of(noise),
        proptest::option::of(model),
        proptest::option::of(living),
        proptest::option::of(convention),
    );
    (1..=4usize, 1..=5usize)
        .prop_flat_map(move |(r, c)| {
            (
                proptest::collection::vec(proptest::collection::vec(cell.clone(), c), r),
                headers.clone(),
            )
        })
        .prop_map(|(rows, (g, n, m, l, c))| {
            let mut text = String::new();
            for (key, v) in [
                ("gamma", g),
                ("noise", n),
                ("noise_model", m),
                ("living_reward", l),
                ("reward_convention", c),
            ] {
                if let Some(v) = v {
                    text.push_str(&format!("{key}: {v}\n"));
                }
            }
            for row in rows {
                text.push_str(&row.join(" "));
                text.push('\n');
            }
            text
        })
}

/// A layout text, or a broken one.
fn any_layout_text() -> impl Strategy<Value = String> {
    prop_oneof![
        4 => layout_text(),
        1 => garbage(),
        1 => Just(". . x\n. .\n".to_string()),
        1 => Just("gamma: 0.9\ngamma: 0.8\n. +1\n".to_string()),
    ]
}

/// Random small gridworlds that parse (for the views that take the Plan
/// view's layout).
fn small_grid() -> impl Strategy<Value = rl_lab::gridworld::Gridworld> {
    prop_oneof![
        2 => proptest::sample::select(vec![
            "aima-4x3",
            "robot-world-deterministic",
            "robot-world-stay",
            "robot-world-adjacent",
            "cs188-bridge",
            "sutton-barto-4x4",
            "irl-goal-pit",
            "cs188-discount",
        ])
        .prop_map(|id| rl_lab::gridworld::presets::find(id).unwrap().layout()),
        3 => layout_text().prop_filter_map("a layout that parses", |t| rl_lab::gridworld::layout::parse(&t).ok()),
    ]
}

// ------------------------------------------------------------------ the Plan view

mod plan {
    use super::*;
    use rl_lab::gridworld::coords::CoordStyle;
    use rl_lab::gridworld::edit::Edge;
    use rl_lab::gridworld::{presets, Action, GridModel, NoiseModel, RewardConvention};
    use rl_lab::i18n::{Lang, Text};
    use rl_lab::lab::Lab;
    use rl_lab::mdp::Model;
    use rl_lab::plan::{ExerciseMsg, Mode, PlanLab, PlanMsg, QuestionKind, StepChoice, StepKind, Tool};
    use rl_lab::solve::lecture::Algorithm;
    use rl_lab::solve::value_iteration::backup_with;
    use rl_lab::solve::{self, Convergence, Policy, Stopping};

    thread_local!(static SOLVE_CLOCK: Cell<f64> = const { Cell::new(0.0) });
    /// The lab's solve-timing clock: 1 ms a read.
    fn ticking() -> f64 {
        SOLVE_CLOCK.with(|t| {
            t.set(t.get() + 1.0);
            t.get()
        })
    }

    fn step_choice() -> impl Strategy<Value = StepChoice> {
        proptest::sample::select(StepChoice::ALL.to_vec())
    }

    fn exercise() -> impl Strategy<Value = ExerciseMsg> {
        let action = proptest::sample::select(vec![Action::Up, Action::Right, Action::Down, Action::Left]);
        prop_oneof![
            Just(ExerciseMsg::Open),
            Just(ExerciseMsg::Close),
            proptest::sample::select(vec![
                QuestionKind::Utility,
                QuestionKind::QValue,
                QuestionKind::Arrow,
                QuestionKind::FixedPoint
            ])
            .prop_map(ExerciseMsg::SetKind),
            (0..30usize).prop_map(ExerciseMsg::SetSweep),
            action.clone().prop_map(ExerciseMsg::SetAction),
            (0..12u8).prop_map(ExerciseMsg::SetDecimals),
            prop_oneof![garbage(), wild().prop_map(|v| v.to_string())].prop_map(ExerciseMsg::EditAnswer),
            Just(ExerciseMsg::Check),
            action.prop_map(ExerciseMsg::Predict),
            Just(ExerciseMsg::ToggleWorked),
            Just(ExerciseMsg::ResetScore),
            proptest::option::of(prop_oneof![Just("bridge".to_string()), garbage()]).prop_map(ExerciseMsg::SetPuzzle),
            any::<bool>().prop_map(|not_possible| ExerciseMsg::CheckPuzzle { not_possible }),
        ]
    }

    fn step_kind() -> impl Strategy<Value = StepKind> {
        proptest::sample::select(vec![
            StepKind::Sweep,
            StepKind::State,
            StepKind::Back,
            StepKind::Evaluate,
            StepKind::Improve,
        ])
    }

    fn msg() -> impl Strategy<Value = PlanMsg> {
        let cell = 0..40usize;
        let discount = prop_oneof![Just(1.0), Just(0.0), Just(0.9), Just(0.99), 0.0..1.0f64, wild()];
        let noise = prop_oneof![Just(0.0), Just(0.2), Just(0.5), Just(1.0), wild()];
        let ids: Vec<String> = presets::PRESETS
            .iter()
            .map(|p| p.id.to_string())
            .chain(["no-such-preset".to_string(), String::new()])
            .collect();
        let stepping = prop_oneof![
            step_kind().prop_map(PlanMsg::Step),
            prop_oneof![Just(Mode::Live), step_choice().prop_map(Mode::Step)].prop_map(PlanMsg::SetMode),
            Just(PlanMsg::Reset),
            Just(PlanMsg::ToggleRun),
            prop_oneof![Just(60.0), wild()].prop_map(PlanMsg::SetSpeed),
            proptest::option::of(0..20usize).prop_map(PlanMsg::ScrubHistory),
        ];
        let params = prop_oneof![
            discount.prop_map(PlanMsg::SetDiscount),
            noise.prop_map(PlanMsg::SetNoise),
            proptest::sample::select(vec![NoiseModel::Perpendicular, NoiseModel::Stay, NoiseModel::Adjacent])
                .prop_map(PlanMsg::SetNoiseModel),
            prop_oneof![Just(-0.04), wild()].prop_map(PlanMsg::SetLivingReward),
            proptest::sample::select(vec![RewardConvention::State, RewardConvention::Transition])
                .prop_map(PlanMsg::SetConvention),
            (0..12usize).prop_map(PlanMsg::SetDecimals),
            Just(PlanMsg::Invalid(Text::new("notice-save-no-name"))),
        ];
        let view = prop_oneof![
            cell.clone().prop_map(PlanMsg::ClickCell),
            (-2..=2isize, -2..=2isize).prop_map(|(r, c)| PlanMsg::MoveSelection(r, c)),
            proptest::option::of(cell.clone()).prop_map(PlanMsg::Hover),
            Just(PlanMsg::ToggleQ),
            Just(PlanMsg::ToggleEquation),
            proptest::sample::select(vec![CoordStyle::AimaXy, CoordStyle::ZeroXy, CoordStyle::RowCol])
                .prop_map(PlanMsg::SetCoords),
            Just(PlanMsg::ToggleHelp),
            Just(PlanMsg::CloseOverlays),
            exercise().prop_map(PlanMsg::Exercise),
        ];
        let edge = proptest::sample::select(Edge::ALL.to_vec());
        let editing = prop_oneof![
            Just(PlanMsg::ToggleEdit),
            proptest::sample::select(Tool::ALL.to_vec()).prop_map(PlanMsg::SetTool),
            wild().prop_map(PlanMsg::SetTerminalValue),
            wild().prop_map(PlanMsg::SetRewardValue),
            cell.clone().prop_map(PlanMsg::PaintStart),
            cell.clone().prop_map(PlanMsg::PaintEnter),
            Just(PlanMsg::PaintEnd),
            Just(PlanMsg::Undo),
            Just(PlanMsg::Redo),
            edge.clone().prop_map(PlanMsg::AddLine),
            edge.prop_map(PlanMsg::RemoveLine),
            (0..7usize, 0..7usize).prop_map(|(r, c)| PlanMsg::Resize(r, c)),
            any_layout_text().prop_map(PlanMsg::EditText),
            Just(PlanMsg::ApplyText),
            (
                proptest::sample::select(vec!["grid.txt", "grid.json", "GRID.JSON", ""]),
                prop_oneof![any_layout_text(), garbage()]
            )
                .prop_map(|(name, text)| PlanMsg::ImportFile {
                    name: name.to_string(),
                    text
                }),
        ];
        let files = prop_oneof![
            prop_oneof![Just("mine".to_string()), Just("  ".to_string()), garbage()].prop_map(PlanMsg::SaveLayout),
            any::<bool>().prop_map(PlanMsg::ConfirmReplace),
            (0..4usize).prop_map(PlanMsg::LoadLayout),
            (0..4usize, garbage()).prop_map(|(k, n)| PlanMsg::RenameLayout(k, n)),
            (0..4usize).prop_map(PlanMsg::DeleteLayout),
            prop_oneof![garbage(), Just("#v2.".to_string()), Just("#".to_string())].prop_map(PlanMsg::OpenLink),
            Just(PlanMsg::MakeLink),
            any::<bool>().prop_map(PlanMsg::LinkCopied),
            Just(PlanMsg::BackupFailed),
        ];
        prop_oneof![
            8 => stepping,
            3 => params,
            1 => proptest::sample::select(ids).prop_map(PlanMsg::SelectPreset),
            2 => view,
            3 => editing,
            1 => files,
        ]
    }

    fn bits(u: &[f64]) -> Vec<u64> {
        u.iter().map(|v| v.to_bits()).collect()
    }

    /// The policy a stepping algorithm backs up (None: the max).
    fn backup_policy(lab: &PlanLab) -> Option<Policy> {
        let lecture = &lab.stepping.lecture;
        match lecture.algorithm() {
            Algorithm::PolicyEvaluation(Policy::UniformRandom) => Some(Policy::UniformRandom),
            Algorithm::PolicyEvaluation(_) | Algorithm::PolicyIteration => {
                Some(Policy::Deterministic(lecture.policy().to_vec()))
            }
            _ => None,
        }
    }

    /// max_s |T U(s) − U(s)| over the states a sweep backs up (T: the
    /// optimal or the policy's backup).
    fn bellman_residual(model: &GridModel, policy: Option<&Policy>, u: &[f64]) -> f64 {
        (0..model.num_states())
            .filter(|&s| !model.is_terminal(s) || model.terminal_utility(s) != 0.0)
            .map(|s| (backup_with(model, policy, s, u) - u[s]).abs())
            .fold(0.0, f64::max)
    }

    /// Policy iteration's claim "the policy is optimal", checked directly: π
    /// is greedy with respect to U, and U is U^π (exact evaluation) within 1e-6.
    fn policy_is_optimal(lab: &PlanLab) -> Result<(), String> {
        let model = &*lab.problem.model;
        let u = lab.stepping.lecture.utility();
        let pi = lab.stepping.lecture.policy().to_vec();
        for s in (0..model.num_states()).filter(|&s| !model.is_terminal(s)) {
            let qs: Vec<f64> = (0..4).map(|a| model.q_value(s, a, u)).collect();
            let (_, best) = solve::backup::arg_max(&qs);
            let a = pi[s].unwrap_or(0);
            if !best.contains(&a) {
                return Err(format!("π({s}) = {a} is not greedy: Q = {qs:?}"));
            }
        }
        let policy = Policy::Deterministic(pi);
        let exact = match solve::evaluate_exact(model, &policy) {
            Ok(v) => v,
            Err(_) => {
                solve::evaluate_iterative(model, &policy, u.to_vec(), &Stopping::default())
                    .map_err(|e| format!("U^π cannot be computed: {e:?}"))?
                    .utility
            }
        };
        close(u, &exact)
    }

    /// U equals U^π within 1e-6 (relative above 1).
    fn close(u: &[f64], exact: &[f64]) -> Result<(), String> {
        for s in 0..u.len() {
            let scale = exact[s].abs().max(1.0);
            // (NaN fails too.)
            let near = (u[s] - exact[s]).abs() <= 1e-6 * scale;
            if !near {
                return Err(format!("U({s}) = {} but U^π({s}) = {}", u[s], exact[s]));
            }
        }
        Ok(())
    }

    /// The stepping view's claims, checked with the core.
    fn check_stepping(lab: &PlanLab) -> Result<(), String> {
        let Some(choice) = lab.step_choice() else { return Ok(()) };
        let lecture = &lab.stepping.lecture;
        let model = &*lab.problem.model;
        let status = lab.stepping.status().render(Lang::En);
        let event = lab.stepping.last_event.render(Lang::En);
        let claims_converged = status.contains("converged");
        if claims_converged != lecture.is_converged() {
            return Err(format!("status `{status}` and is_converged {}", lecture.is_converged()));
        }
        let why = |e: String| format!("status `{status}`, event `{event}`: {e}");
        if lab.stepping.last_event.id == "event-evaluated" {
            // "U = U^π (exact solve)".
            let policy = Policy::Deterministic(lecture.policy().to_vec());
            if let Ok(exact) = solve::evaluate_exact(model, &policy) {
                close(lecture.utility(), &exact).map_err(why)?;
            }
        }
        let claims_optimal = event.contains("optimal") || event.contains("Converged");
        if !(claims_converged || claims_optimal) {
            return Ok(());
        }
        let u = lecture.utility();
        let threshold = Stopping::default().threshold(model.discount());
        match choice {
            StepChoice::PolicyIteration => policy_is_optimal(lab).map_err(why),
            StepChoice::PrioritizedSweeping => {
                // No Bellman error above the threshold (terminals at their value).
                let t = threshold.min(Stopping::default().tolerance);
                for s in 0..model.num_states() {
                    if model.is_terminal(s) && model.terminal_utility(s) == u[s] {
                        continue;
                    }
                    let err = (model.backup(s, u) - u[s]).abs();
                    let below = err <= t;
                    if !below {
                        return Err(why(format!("Bellman error {err} at {s} above {t}")));
                    }
                }
                Ok(())
            }
            _ => {
                let policy = backup_policy(lab);
                let r = bellman_residual(model, policy.as_ref(), u);
                if r <= threshold * (1.0 + 1e-9) {
                    Ok(())
                } else {
                    Err(why(format!("‖TU − U‖ = {r} is not below the threshold {threshold}")))
                }
            }
        }
    }

    /// The live view: once settled, the values (and the word "converged")
    /// are those of value iteration from U = 0 on the current layout.
    fn check_live(
        lab: &PlanLab,
        cache: &mut Option<(rl_lab::gridworld::Gridworld, rl_lab::plan::Solved)>,
    ) -> Result<(), String> {
        if lab.stepping.mode != Mode::Live || lab.problem.refining().is_some() {
            return Ok(());
        }
        let grid = &*lab.problem.grid;
        if cache.as_ref().is_none_or(|(g, _)| g != grid) {
            *cache = Some((grid.clone(), rl_lab::plan::solve_live(&lab.problem.model)));
        }
        let fresh = &cache.as_ref().unwrap().1;
        let solved = &lab.problem.solved;
        let status = lab.problem.status().render(Lang::En);
        if status.contains("converged after") != (fresh.convergence == Convergence::Converged) {
            return Err(format!("status `{status}`, a fresh solve: {:?}", fresh.convergence));
        }
        if solved.convergence != fresh.convergence || bits(&solved.utility) != bits(&fresh.utility) {
            return Err(format!(
                "shown {:?} {:?}, a fresh solve {:?} {:?}",
                solved.convergence, solved.utility, fresh.convergence, fresh.utility
            ));
        }
        if !lab.exercise.open && bits(&lab.display.utility) != bits(&fresh.utility) {
            return Err(format!(
                "the grid shows {:?}, not U {:?}",
                lab.display.utility, fresh.utility
            ));
        }
        Ok(())
    }

    /// What a Back must give back: the lecture as it was (compared through
    /// its Debug text: every f64 to the last bit).
    fn lecture_state(lab: &PlanLab) -> String {
        format!("{:?}", lab.stepping.lecture)
    }

    /// Applies one message and checks what it must keep.
    fn apply_checked(lab: &mut PlanLab, msg: PlanMsg, time: &Time) -> Result<(), String> {
        let stepping = matches!(msg, PlanMsg::Step(k) if k != StepKind::Back);
        let edit = matches!(
            msg,
            PlanMsg::AddLine(_) | PlanMsg::RemoveLine(_) | PlanMsg::Resize(..) | PlanMsg::ApplyText
        );
        let link = msg == PlanMsg::MakeLink;
        let before = lecture_state(lab);
        let grid_before = (*lab.problem.grid).clone();
        lab.apply(msg, time.tick());
        // The share link opens the layout it was made of.
        if link {
            let fragment = lab.share_link.clone().unwrap_or_default();
            let opened = PlanLab::from_fragment(&fragment, || 0.0);
            // (It carries the decimals, the Q view and the coordinates.)
            let (a, b) = (opened.prefs, lab.prefs);
            if *opened.problem.grid != *lab.problem.grid
                || (a.decimals, a.show_q, a.coords) != (b.decimals, b.show_q, b.coords)
            {
                return Err(format!("the link {fragment} opens {:?}", opened.problem.grid));
            }
        }
        // Back after a step that did some work gives the lecture back
        // exactly. (A step with nothing left to do may only find that the
        // run has converged: that claim is checked below.)
        let work = |state: &str| state.replace("converged: true", "converged: false");
        if stepping && work(&lecture_state(lab)) != work(&before) {
            let mut undone = lab.clone();
            undone.apply(PlanMsg::Step(StepKind::Back), time.tick());
            let after = lecture_state(&undone);
            if after != before {
                return Err(format!("Back after the step gives\n{after}\nnot\n{before}"));
            }
        }
        // Undo after an edit that changed the layout gives it back.
        if edit && *lab.problem.grid != grid_before {
            let mut undone = lab.clone();
            undone.apply(PlanMsg::Undo, time.tick());
            if *undone.problem.grid != grid_before {
                return Err("Undo after the edit does not give the layout back".into());
            }
        }
        check_stepping(lab)
    }

    fn run((first, ops): (Option<StepChoice>, Vec<Op<PlanMsg>>)) -> Result<(), TestCaseError> {
        let time = Time::new();
        let mut lab = PlanLab::with_clock(ticking);
        if let Some(choice) = first {
            lab.apply(PlanMsg::SetMode(Mode::Step(choice)), time.tick());
        }
        let mut cache = None;
        for (i, op) in ops.into_iter().enumerate() {
            let fail = |e: String| TestCaseError::fail(format!("op {i} ({op:?}): {e}"));
            for msg in op.messages() {
                apply_checked(&mut lab, msg, &time).map_err(fail)?;
                check_live(&lab, &mut cache).map_err(fail)?;
            }
            if let Op::Frames(n) = op {
                frames(&mut lab, &time, n);
                check_stepping(&lab).map_err(fail)?;
                check_live(&lab, &mut cache).map_err(fail)?;
            }
            let n = lab.problem.grid.cells().len();
            prop_assert!(lab.selected.is_none_or(|s| s < n), "op {}: selection out of range", i);
        }
        Ok(())
    }

    #[test]
    fn plan_claims_convergence_and_optimality_only_when_the_core_agrees_and_back_undoes_exactly() {
        let steps = prop_oneof![
            4 => prop_oneof![Just(StepKind::Sweep), Just(StepKind::State)],
            1 => step_kind(),
        ];
        check(
            128,
            (
                proptest::option::of(step_choice()),
                ops(msg(), steps.prop_map(PlanMsg::Step), 40, 60, 30),
            ),
            run,
        );
    }
}

// ------------------------------------------------------------------ the Learn view

mod learn {
    use super::*;
    use rl_lab::gridworld::{Action, Gridworld};
    use rl_lab::i18n::{Lang, Text};
    use rl_lab::lab::Lab;
    use rl_lab::learn::lab::{Activity, LearnLab, LearnMsg, LearnToggle, QLoad};
    use rl_lab::learn::session::ReferenceKind;
    use rl_lab::learn::settings::{ExploreKind, LearnerChoice, RateKind, Settings, TraceChoice};
    use rl_lab::solve::{self, Policy, Stopping, SweepMode};
    use std::rc::Rc;

    /// A Q-table file's text that the runner replaces with learner 1's own
    /// table (a file that fits the layout).
    const OWN_TABLE: &str = "<learner 1's own Q table>";

    fn action() -> impl Strategy<Value = Action> {
        proptest::sample::select(vec![Action::Up, Action::Right, Action::Down, Action::Left])
    }

    fn learner() -> impl Strategy<Value = LearnerChoice> {
        proptest::sample::select(LearnerChoice::ALL.to_vec())
    }

    /// Settings with a few fields changed, wild values included.
    fn settings() -> impl Strategy<Value = Settings> {
        (
            learner(),
            proptest::sample::select(vec![RateKind::Constant, RateKind::InverseCount, RateKind::Decay]),
            prop_oneof![Just(0.5), wild()],
            prop_oneof![Just(0.1), wild()],
            any::<bool>(),
            proptest::sample::select(TraceChoice::ALL.to_vec()),
            prop_oneof![Just(0.9), wild()],
            prop_oneof![Just(5usize), 0..60usize],
            prop_oneof![Just(1000usize), 0..50usize],
            (any::<u64>(), any::<bool>(), prop_oneof![Just(0.0), wild()]),
        )
            .prop_map(
                |(
                    learner,
                    rate,
                    alpha,
                    eps,
                    function,
                    traces,
                    lambda,
                    planning,
                    step_cap,
                    (seed, random_start, initial),
                )| {
                    let mut s = Settings::default().with_learner(learner);
                    s.rate = rate;
                    s.alpha = alpha;
                    s.eps_start = eps;
                    if function {
                        s.explore = ExploreKind::Function;
                    }
                    s.traces = traces;
                    s.lambda = lambda;
                    s.planning = planning;
                    s.step_cap = step_cap;
                    s.seed = seed;
                    s.random_start = random_start;
                    s.initial = initial;
                    s
                },
            )
    }

    fn msg() -> impl Strategy<Value = LearnMsg> {
        let toggle = proptest::sample::select(vec![
            LearnToggle::QValues,
            LearnToggle::TrueValues,
            LearnToggle::Visits,
            LearnToggle::Traces,
        ]);
        let how = proptest::sample::select(vec![QLoad::Compare, QLoad::Continue]);
        prop_oneof![
            2 => small_grid().prop_map(|g| LearnMsg::Layout(Rc::new(g))),
            1 => Just(LearnMsg::UseNewLayout),
            6 => Just(LearnMsg::Step),
            2 => Just(LearnMsg::Episode),
            2 => Just(LearnMsg::Run),
            1 => Just(LearnMsg::Stop),
            1 => Just(LearnMsg::Reset),
            2 => settings().prop_map(LearnMsg::SetSettings),
            1 => Just(LearnMsg::Invalid(Text::new("learn-idle"))),
            1 => prop_oneof![Just(100.0), wild()].prop_map(LearnMsg::SetSpeed),
            1 => prop_oneof![Just(0usize), Just(usize::MAX), 1..30usize].prop_map(LearnMsg::SetRunEpisodes),
            1 => (toggle, any::<bool>()).prop_map(|(t, on)| LearnMsg::Toggle(t, on)),
            1 => any::<bool>().prop_map(LearnMsg::SetCompare),
            1 => learner().prop_map(LearnMsg::SetSecond),
            1 => prop_oneof![0..40usize, Just(usize::MAX)].prop_map(LearnMsg::Select),
            1 => action().prop_map(LearnMsg::ModelAction),
            2 => action().prop_map(LearnMsg::Drive),
            2 => (prop_oneof![Just(OWN_TABLE.to_string()), garbage()], how).prop_map(|(text, how)| LearnMsg::LoadQTable {
                name: "q.json".into(),
                text,
                how
            }),
            1 => Just(LearnMsg::ClearLoadedQ),
            1 => (garbage(), garbage()).prop_map(|(name, reason)| LearnMsg::FileError { name, reason }),
        ]
    }

    fn bits(u: &[f64]) -> Vec<u64> {
        u.iter().map(|v| v.to_bits()).collect()
    }

    /// The learners' claims, checked with the core: a learner is measured
    /// against U* only when value iteration converged on its layout (and
    /// against that U*), against U^π of the random policy only when that
    /// evaluation converged; the settings shown are the learners' unless
    /// the page says they wait for a reset.
    fn check(lab: &LearnLab) -> Result<(), String> {
        let Some(grid) = lab.grid() else {
            return if lab.sessions.is_empty() {
                Ok(())
            } else {
                Err("learners without a layout".into())
            };
        };
        let model = grid.model();
        for (i, s) in lab.sessions.iter().enumerate() {
            let status = lab.status(i, Lang::En);
            let Some(r) = &s.reference else {
                if status.contains("RMS") {
                    return Err(format!("learner {i}: `{status}` without a reference"));
                }
                continue;
            };
            let (converged, utility) = match r.kind {
                ReferenceKind::Optimal => {
                    let stopping = Stopping {
                        tolerance: 1e-10,
                        ..Stopping::default()
                    };
                    let sol = solve::value_iteration::solve(&model, SweepMode::Synchronous, &stopping);
                    (sol.converged(), sol.utility)
                }
                ReferenceKind::RandomPolicy => match solve::evaluate_iterative(
                    &model,
                    &Policy::UniformRandom,
                    vec![0.0; grid.cells().len()],
                    &Stopping::default(),
                ) {
                    Ok(sol) => (sol.converged(), sol.utility),
                    Err(_) => (false, Vec::new()),
                },
            };
            if !converged {
                return Err(format!(
                    "learner {i} is measured against a {:?} that did not converge: `{status}`",
                    r.kind
                ));
            }
            if bits(&r.utility) != bits(&utility) {
                return Err(format!(
                    "learner {i}'s reference {:?} is not the core's {utility:?}",
                    r.utility
                ));
            }
            if s.agent.env().open_cells().len() != grid.cells().iter().filter(|c| c.is_open()).count() {
                return Err(format!("learner {i} learns on another layout"));
            }
        }
        if !lab.settings_pending {
            if let Some(s) = lab.sessions.first() {
                // (Through Debug: a NaN typed in is the same NaN.)
                if format!("{:?}", s.settings) != format!("{:?}", lab.settings) {
                    return Err(format!(
                        "learner 1 runs {:?}, the page shows {:?}",
                        s.settings, lab.settings
                    ));
                }
            }
            if lab.setup_error.is_none() && lab.sessions.len() != 1 + usize::from(lab.second.is_some()) {
                return Err(format!(
                    "{} learners, side by side {:?}",
                    lab.sessions.len(),
                    lab.second
                ));
            }
        }
        if lab.pending_layout().is_some_and(|p| **p == **grid) {
            return Err("a pending layout that is the layout".into());
        }
        if let Some(q) = &lab.loaded_q {
            if q.q.len() != grid.cells().len() {
                return Err("a loaded Q table that does not fit the layout".into());
            }
        }
        if lab.progress.done > lab.progress.target {
            return Err(format!("{:?}", lab.progress));
        }
        if let Activity::Run { done, target, .. } = lab.activity {
            if done > target {
                return Err(format!("{:?}", lab.activity));
            }
        }
        Ok(())
    }

    fn run((first, ops): (Gridworld, Vec<Op<LearnMsg>>)) -> Result<(), TestCaseError> {
        let time = Time::new();
        let mut lab = LearnLab::new();
        lab.apply(LearnMsg::Layout(Rc::new(first)), time.tick());
        for (i, op) in ops.into_iter().enumerate() {
            let fail = |e: String| TestCaseError::fail(format!("op {i} ({op:?}): {e}"));
            for mut msg in op.messages() {
                let mut own = false;
                if let LearnMsg::LoadQTable { text, how, .. } = &mut msg {
                    if text == OWN_TABLE {
                        *text = lab.q_table_json(0).unwrap_or_default();
                        own = *how == QLoad::Compare && !lab.sessions.is_empty();
                    }
                }
                lab.apply(msg, time.tick());
                // Learner 1's own table always loads to compare with.
                let loaded = lab.notice.as_ref().map(|n| n.text.id.to_string());
                prop_assert!(
                    !own || loaded.as_deref() == Some("learn-q-loaded"),
                    "op {}: its own Q table refused: {:?}",
                    i,
                    lab.notice
                );
                check(&lab).map_err(fail)?;
            }
            if let Op::Frames(n) = op {
                frames(&mut lab, &time, n);
                check(&lab).map_err(fail)?;
            }
        }
        Ok(())
    }

    #[test]
    fn learn_measures_against_true_values_only_where_the_core_computes_them_and_shows_the_settings_it_runs() {
        super::check(
            64,
            (
                small_grid(),
                ops(
                    msg(),
                    prop_oneof![Just(LearnMsg::Step), action().prop_map(LearnMsg::Drive)],
                    40,
                    40,
                    20,
                ),
            ),
            run,
        );
    }
}

// ------------------------------------------------------------------ the Cart-pole view

mod cartpole {
    use super::*;
    use rl_lab::cartpole::fields::{Field, FIELDS};
    use rl_lab::cartpole::lab::{CartpoleLab, CartpoleMsg, SPEEDS};
    use rl_lab::cartpole::training::{LabLearner, RunStatus, EVAL_EPISODES};
    use rl_lab::cartpole::{Action, Integrator, Learner, RewardMode, EVALUATION_SEED_SALT};
    use rl_lab::i18n::Text;
    use rl_lab::lab::Lab;
    use rl_lab::rng::LabRng;

    fn learner() -> impl Strategy<Value = LabLearner> {
        proptest::sample::select(vec![
            LabLearner::Boxes,
            LabLearner::Reinforce,
            LabLearner::FiniteDifference,
            LabLearner::ImitationPlay,
            LabLearner::ImitationDemo,
        ])
    }

    fn field_value() -> impl Strategy<Value = (Field, f64)> {
        let field = proptest::sample::select(FIELDS.iter().map(|f| f.field).collect::<Vec<_>>());
        // Small step limits make "balanced to the limit" reachable.
        let value = prop_oneof![
            wild(),
            Just(5.0),
            Just(2.0),
            Just(20.0),
            Just(100_000.0),
            Just(100_001.0),
            0.0..100.0f64
        ];
        prop_oneof![
            3 => (field, value),
            1 => prop_oneof![Just(1.0), Just(3.0), Just(8.0)].prop_map(|v| (Field::MaxSteps, v)),
        ]
    }

    fn msg() -> impl Strategy<Value = CartpoleMsg> {
        let action = proptest::sample::select(vec![Action::Left, Action::Right]);
        prop_oneof![
            3 => action.prop_map(CartpoleMsg::Push),
            1 => Just(CartpoleMsg::TogglePause),
            1 => prop_oneof![proptest::sample::select(SPEEDS.to_vec()), wild()].prop_map(CartpoleMsg::SetSpeed),
            1 => Just(CartpoleMsg::NewEpisode),
            3 => field_value().prop_map(|(f, v)| CartpoleMsg::SetParam(f, v)),
            1 => Just(CartpoleMsg::Invalid(Text::new("cp-imitation-nothing"))),
            1 => proptest::sample::select(vec![Integrator::Euler, Integrator::SemiImplicitEuler])
                .prop_map(CartpoleMsg::SetIntegrator),
            1 => proptest::sample::select(vec![RewardMode::PlusOnePerStep, RewardMode::MinusOneOnFailure])
                .prop_map(CartpoleMsg::SetReward),
            1 => Just(CartpoleMsg::ResetDefaults),
            2 => (0..3usize, proptest::option::of(learner())).prop_map(|(s, l)| CartpoleMsg::SetLearner(s, l)),
            1 => any::<u64>().prop_map(CartpoleMsg::SetSeed),
            2 => prop_oneof![Just(0usize), Just(2_000_000), 1..40usize].prop_map(CartpoleMsg::SetLimit),
            1 => Just(CartpoleMsg::BadSetting(Text::new("cp-imitation-nothing"))),
            3 => Just(CartpoleMsg::Train),
            1 => Just(CartpoleMsg::Stop),
            1 => (0..3usize).prop_map(CartpoleMsg::Watch),
            1 => (0..3usize).prop_map(CartpoleMsg::WatchFailure),
            1 => Just(CartpoleMsg::ClearPlay),
        ]
    }

    /// "Solved" (every evaluation episode balanced to the limit) only with a
    /// passing evaluation recorded, on the run's own physics, that the
    /// learner passes again when evaluated directly; a training run trains
    /// on the physics shown; no run past its episode limit.
    fn check(lab: &CartpoleLab) -> Result<(), String> {
        for (slot, r) in lab.runs.iter().enumerate() {
            let Some(r) = r else { continue };
            let what = format!("run {slot} ({:?}, {:?})", r.kind, r.status);
            if r.status == RunStatus::Solved {
                let Some(e) = &r.evaluation else {
                    return Err(format!("{what}: solved without an evaluation"));
                };
                if !e.all_succeeded() || r.solved.is_none() {
                    return Err(format!("{what}: solved, but the evaluation says {e:?}"));
                }
                if e.lengths.iter().any(|&n| n != r.params.max_steps) {
                    return Err(format!(
                        "{what}: solved at lengths {:?}, the limit is {}",
                        e.lengths, r.params.max_steps
                    ));
                }
                if let Some(l) = r.learner() {
                    let again = l.evaluate(EVAL_EPISODES, &mut LabRng::new(r.seed ^ EVALUATION_SEED_SALT));
                    if !again.all_succeeded() {
                        return Err(format!("{what}: solved, but a direct evaluation gives {again:?}"));
                    }
                }
            }
            if r.status == RunStatus::Training && r.params != lab.params {
                return Err(format!(
                    "{what}: trains on {:?}, the page shows {:?}",
                    r.params, lab.params
                ));
            }
            if r.learner().is_some() && r.episodes() > r.limit {
                return Err(format!("{what}: {} episodes, limit {}", r.episodes(), r.limit));
            }
            if r.status == RunStatus::OutOfEpisodes && r.learner().is_some() && r.episodes() < r.limit {
                return Err(format!("{what}: out of episodes after {} of {}", r.episodes(), r.limit));
            }
        }
        if lab.params.validate().is_err() {
            return Err(format!("invalid physics kept: {:?}", lab.params));
        }
        Ok(())
    }

    fn run(ops: Vec<Op<CartpoleMsg>>) -> Result<(), TestCaseError> {
        let time = Time::new();
        let mut lab = CartpoleLab::new();
        for (i, op) in ops.into_iter().enumerate() {
            let fail = |e: String| TestCaseError::fail(format!("op {i} ({op:?}): {e}"));
            for msg in op.messages() {
                lab.apply(msg, time.tick());
                check(&lab).map_err(fail)?;
            }
            if let Op::Frames(n) = op {
                frames(&mut lab, &time, n);
                check(&lab).map_err(fail)?;
            }
        }
        Ok(())
    }

    #[test]
    fn cartpole_says_solved_only_with_a_passing_evaluation_of_its_own_physics() {
        super::check(
            64,
            ops(
                msg(),
                proptest::sample::select(vec![CartpoleMsg::Train, CartpoleMsg::Push(Action::Left)]),
                40,
                10,
                30,
            ),
            run,
        );
    }
}

// ------------------------------------------------------------------ the Demonstrations view

mod demos {
    use super::*;
    use rl_lab::demos::lab::{DemosLab, DemosMsg, ExpertChoice, InputMode};
    use rl_lab::demos::Execution;
    use rl_lab::gridworld::{Action, Gridworld};
    use rl_lab::i18n::{Lang, Text};
    use rl_lab::irl::{FeatureSet, IrlMethod};
    use rl_lab::lab::Lab;
    use rl_lab::solve::{self, Stopping, SweepMode};
    use std::rc::Rc;

    /// File and link texts the runner replaces with the lab's own.
    const OWN_FILE: &str = "<the demonstrations file>";
    const OWN_LINK: &str = "<the share link>";

    fn action() -> impl Strategy<Value = Action> {
        proptest::sample::select(vec![Action::Up, Action::Right, Action::Down, Action::Left])
    }

    fn msg() -> impl Strategy<Value = DemosMsg> {
        let arrows = proptest::collection::vec(proptest::option::of(action()), 0..50).prop_map(|a| Some(Rc::new(a)));
        prop_oneof![
            2 => small_grid().prop_map(|g| DemosMsg::Layout(Rc::new(g))),
            1 => Just(DemosMsg::UseNewLayout),
            1 => prop_oneof![Just(OWN_LINK.to_string()), garbage()].prop_map(DemosMsg::OpenLink),
            1 => prop_oneof![Just(None), arrows].prop_map(DemosMsg::LecturerArrows),
            8 => action().prop_map(DemosMsg::Key),
            2 => prop_oneof![0..50usize, Just(usize::MAX)].prop_map(DemosMsg::ClickCell),
            1 => (0..50usize).prop_map(DemosMsg::MoveStart),
            1 => (0..8usize, 0..8usize).prop_map(DemosMsg::SetStart),
            1 => proptest::sample::select(vec![InputMode::Keys, InputMode::Click]).prop_map(DemosMsg::SetInput),
            1 => proptest::sample::select(vec![Execution::LayoutNoise, Execution::NoiseFree]).prop_map(DemosMsg::SetExecution),
            2 => Just(DemosMsg::EndPath),
            1 => Just(DemosMsg::UndoMove),
            1 => Just(DemosMsg::DiscardPath),
            1 => Just(DemosMsg::RemoveLast),
            1 => Just(DemosMsg::Clear),
            1 => prop_oneof![Just(0usize), Just(usize::MAX), 1..60usize].prop_map(DemosMsg::SetStepCap),
            1 => any::<u64>().prop_map(DemosMsg::SetSeed),
            1 => proptest::sample::select(vec![ExpertChoice::Optimal, ExpertChoice::Lecturer, ExpertChoice::Random])
                .prop_map(DemosMsg::SetExpert),
            1 => wild().prop_map(DemosMsg::SetEpsilon),
            1 => prop_oneof![Just("0,0; 1,1".to_string()), Just("9,9".to_string()), garbage()].prop_map(DemosMsg::SetStarts),
            1 => Just(DemosMsg::AddStart),
            1 => Just(DemosMsg::AllStarts),
            1 => prop_oneof![Just(0usize), Just(usize::MAX), 1..8usize].prop_map(DemosMsg::SetEpisodes),
            1 => any::<u64>().prop_map(DemosMsg::SetGenerateSeed),
            3 => Just(DemosMsg::Generate),
            2 => (
                proptest::sample::select(vec!["demos.json", "demos.txt", ""]),
                prop_oneof![Just(OWN_FILE.to_string()), garbage()]
            )
                .prop_map(|(name, text)| DemosMsg::Load {
                    name: name.to_string(),
                    text
                }),
            1 => Just(DemosMsg::MakeLink),
            1 => any::<bool>().prop_map(DemosMsg::LinkCopied),
            2 => Just(DemosMsg::Walk),
            1 => Just(DemosMsg::StopWalk),
            1 => wild().prop_map(DemosMsg::SetSpeed),
            1 => proptest::sample::select(IrlMethod::ALL.to_vec()).prop_map(DemosMsg::SetMethod),
            1 => proptest::sample::select(FeatureSet::ALL.to_vec()).prop_map(DemosMsg::SetFeatures),
            3 => Just(DemosMsg::IrlStep),
            2 => Just(DemosMsg::IrlRun),
            1 => Just(DemosMsg::IrlStop),
            1 => Just(DemosMsg::IrlReset),
            1 => Just(DemosMsg::Invalid(Text::new("demos-irl-idle"))),
        ]
    }

    fn bits(u: &[f64]) -> Vec<u64> {
        u.iter().map(|v| v.to_bits()).collect()
    }

    /// U* is named (compared with, shown) only when value iteration
    /// converged on the layout, and it is value iteration's U*; the
    /// demonstrations fit the layout.
    fn check(lab: &DemosLab) -> Result<(), String> {
        let Some(grid) = lab.grid() else { return Ok(()) };
        let model = grid.model();
        let stopping = Stopping {
            tolerance: 1e-10,
            ..Stopping::default()
        };
        let sol = solve::value_iteration::solve(&model, SweepMode::Synchronous, &stopping);
        if let Some(status) = lab.value_status() {
            let claims_optimal = !matches!(&*status.id, "demos-value-not-converged" | "demos-value-diverging");
            if claims_optimal != sol.converged() {
                return Err(format!(
                    "`{}` but value iteration: {:?}",
                    status.render(Lang::En),
                    sol.convergence
                ));
            }
        }
        if bits(lab.true_utility()) != bits(&sol.utility) {
            return Err(format!(
                "U* shown {:?}, value iteration {:?}",
                lab.true_utility(),
                sol.utility
            ));
        }
        if let Err(e) = lab.demonstrations().validate(grid) {
            return Err(format!("demonstrations that do not fit the layout: {e:?}"));
        }
        let (seen, open) = lab.coverage();
        if seen > open {
            return Err(format!("{seen} of {open} open cells seen"));
        }
        Ok(())
    }

    fn run((first, ops): (Gridworld, Vec<Op<DemosMsg>>)) -> Result<(), TestCaseError> {
        let time = Time::new();
        let mut lab = DemosLab::new();
        lab.apply(DemosMsg::Layout(Rc::new(first)), time.tick());
        for (i, op) in ops.into_iter().enumerate() {
            let fail = |e: String| TestCaseError::fail(format!("op {i} ({op:?}): {e}"));
            for mut msg in op.messages() {
                match &mut msg {
                    DemosMsg::Load { text, .. } if text == OWN_FILE => *text = lab.file_text(),
                    DemosMsg::OpenLink(text) if text == OWN_LINK => *text = lab.fragment().unwrap_or_default(),
                    _ => {}
                }
                lab.apply(msg, time.tick());
                check(&lab).map_err(fail)?;
            }
            if let Op::Frames(n) = op {
                frames(&mut lab, &time, n);
                check(&lab).map_err(fail)?;
            }
        }
        Ok(())
    }

    #[test]
    fn demonstrations_name_u_star_only_where_value_iteration_converged() {
        let grid = small_grid();
        super::check(
            64,
            (grid, ops(msg(), action().prop_map(DemosMsg::Key), 40, 20, 20)),
            run,
        );
    }

    /// The minimal case the property found on layouts of noise 1.
    #[test]
    fn a_noise_free_recording_fits_a_layout_of_noise_one() {
        let grid = rl_lab::gridworld::layout::parse("gamma: 0.9\nnoise: 1\n+1 +1\nS +1\n").unwrap();
        let ops = vec![
            Op::Do(DemosMsg::SetExecution(Execution::NoiseFree)),
            Op::Do(DemosMsg::Key(Action::Up)),
        ];
        run((grid, ops)).unwrap();
    }
}

// ------------------------------------------------------------------ the Deep RL view

mod deep {
    use super::*;
    use rl_lab::cartpole::training::RunStatus;
    use rl_lab::deep::lab::{DeepLab, DeepMsg, BALANCED_MEAN_LENGTH, CATCH_GOAL, EVAL_EPISODES, SPEEDS};
    use rl_lab::deep::settings::{DeepField, DeepMethod, DeepToggle, TaskKind};
    use rl_lab::deep::Features;
    use rl_lab::gridworld::Gridworld;
    use rl_lab::i18n::Text;
    use rl_lab::lab::Lab;
    use rl_lab::solve::{self, Stopping, SweepMode};
    use std::rc::Rc;

    /// File texts the runner replaces: the lab's own network and Q table.
    const OWN_NETWORK: &str = "<the lab's own network>";
    const OWN_Q_TABLE: &str = "<the lab's own Q table>";

    /// A one-layer Catch network that catches every ball: Q(left) =
    /// paddle − ball − ½, Q(stay) = 0, Q(right) = ball − paddle − ½ (columns).
    fn perfect_catch() -> String {
        let (rows, cols) = (rl_lab::deep::catch::ROWS, rl_lab::deep::catch::COLUMNS);
        let mut w = vec![0.0; 3 * rows * cols];
        for r in 0..rows {
            for c in 0..cols {
                let p = r * cols + c;
                let sign = if r + 1 == rows { 1.0 } else { -1.0 };
                w[p] = sign * c as f64;
                w[2 * rows * cols + p] = -sign * c as f64;
            }
        }
        net(rows * cols, 3, &w, &[-0.5, 0.0, -0.5])
    }

    /// A Catch network that always moves left (it misses most balls).
    fn lefty_catch() -> String {
        let n = rl_lab::deep::catch::PIXELS;
        net(n, 3, &vec![0.0; 3 * n], &[1.0, 0.0, 0.0])
    }

    fn net(inputs: usize, outputs: usize, w: &[f64], b: &[f64]) -> String {
        let list = |v: &[f64]| v.iter().map(|x| format!("{x:?}")).collect::<Vec<_>>().join(",");
        format!(
            r#"{{"format":"rl-lab-network","version":1,"layers":[{{"inputs":{inputs},"outputs":{outputs},"activation":"identity","weights":[{}],"biases":[{}]}}]}}"#,
            list(w),
            list(b)
        )
    }

    fn field() -> impl Strategy<Value = DeepField> {
        proptest::sample::select(vec![
            DeepField::HiddenLayers,
            DeepField::HiddenUnits,
            DeepField::LearningRate,
            DeepField::Discount,
            DeepField::BatchSize,
            DeepField::ReplayCapacity,
            DeepField::LearningStarts,
            DeepField::TargetSync,
            DeepField::EpsilonEnd,
            DeepField::EpsilonSteps,
            DeepField::EpisodesPerUpdate,
            DeepField::BaselineRate,
        ])
    }

    fn msg() -> impl Strategy<Value = DeepMsg> {
        let toggle = proptest::sample::select(vec![
            DeepToggle::Double,
            DeepToggle::Huber,
            DeepToggle::Baseline,
            DeepToggle::Standardise,
            DeepToggle::StopWhenSolved,
            DeepToggle::RandomStart,
        ]);
        let network = prop_oneof![
            Just(OWN_NETWORK.to_string()),
            Just(perfect_catch()),
            Just(lefty_catch()),
            garbage()
        ];
        prop_oneof![
            1 => small_grid().prop_map(|g| DeepMsg::Layout(Rc::new(g))),
            1 => Just(DeepMsg::UseNewLayout),
            1 => proptest::sample::select(TaskKind::ALL.to_vec()).prop_map(DeepMsg::SetTask),
            1 => proptest::sample::select(DeepMethod::ALL.to_vec()).prop_map(DeepMsg::SetMethod),
            1 => proptest::sample::select(vec![Features::OneHot, Features::Coordinates]).prop_map(DeepMsg::SetFeatures),
            2 => (field(), prop_oneof![wild(), Just(2.0), Just(8.0), Just(16.0), Just(1e9)]).prop_map(|(f, v)| DeepMsg::Set(f, v)),
            1 => (toggle, any::<bool>()).prop_map(|(t, on)| DeepMsg::Toggle(t, on)),
            1 => any::<u64>().prop_map(DeepMsg::SetSeed),
            1 => prop_oneof![Just(0usize), Just(usize::MAX), 1..40usize].prop_map(DeepMsg::SetLimit),
            1 => prop_oneof![proptest::sample::select(SPEEDS.to_vec()), wild()].prop_map(DeepMsg::SetSpeed),
            1 => Just(DeepMsg::ResetSettings),
            1 => Just(DeepMsg::Invalid(Text::new("deep-status-idle"))),
            3 => Just(DeepMsg::Train),
            1 => Just(DeepMsg::Stop),
            1 => Just(DeepMsg::Reset),
            1 => Just(DeepMsg::Watch),
            1 => Just(DeepMsg::StopWatching),
            2 => (garbage(), network).prop_map(|(name, text)| DeepMsg::ImportNetwork { name, text }),
            1 => prop_oneof![Just(OWN_Q_TABLE.to_string()), garbage()]
                .prop_map(|text| DeepMsg::ImportQTable { name: "q.json".into(), text }),
            1 => Just(DeepMsg::ClearImportedQ),
            1 => (garbage(), garbage()).prop_map(|(name, reason)| DeepMsg::FileError { name, reason }),
        ]
    }

    /// What the test remembers between messages: whether a network was
    /// loaded into the run since its last check.
    #[derive(Default)]
    struct Seen {
        imported_since_check: bool,
    }

    /// "Solved" / "balanced" only with a passing check of the network the
    /// run has (a full evaluation at the goal, recorded when it was solved);
    /// Q* only where value iteration converged on the layout.
    fn check(lab: &DeepLab, seen: &Seen) -> Result<(), String> {
        let status = lab.status();
        if let Some(r) = &lab.run {
            let claims = matches!(&*status.id, "deep-status-solved" | "deep-status-balanced");
            if claims != (r.status == RunStatus::Solved) {
                return Err(format!("status {} for a run {:?}", status.id, r.status));
            }
            if claims {
                let Some(c) = r.last_check else {
                    return Err(format!("{}: no check recorded", status.id));
                };
                let goal = match r.settings.task {
                    TaskKind::CartPole => BALANCED_MEAN_LENGTH,
                    _ => CATCH_GOAL,
                };
                if !c.passed || c.evaluated != EVAL_EPISODES || c.score < goal {
                    return Err(format!("{}: the last check {c:?}", status.id));
                }
                if r.solved.is_none_or(|s| s.episodes != c.episode) {
                    return Err(format!("{}: solved {:?}, the last check {c:?}", status.id, r.solved));
                }
                if seen.imported_since_check {
                    return Err(format!(
                        "{}: a network was loaded into the run after its passing check ({:?})",
                        status.id, r.imported
                    ));
                }
            }
        }
        if let Some(grid) = lab.grid() {
            let stopping = Stopping {
                tolerance: 1e-10,
                ..Stopping::default()
            };
            let converged = solve::value_iteration::solve(&grid.model(), SweepMode::Synchronous, &stopping).converged();
            if lab.truth().is_some() != converged {
                return Err(format!(
                    "Q* shown: {}, value iteration converged: {converged}",
                    lab.truth().is_some()
                ));
            }
        }
        Ok(())
    }

    fn apply(lab: &mut DeepLab, msg: DeepMsg, time: &Time, seen: &mut Seen) {
        let last_check = lab.run.as_ref().and_then(|r| r.last_check);
        let imports = matches!(msg, DeepMsg::ImportNetwork { .. });
        lab.apply(msg, time.tick());
        if imports
            && lab
                .notice
                .as_ref()
                .is_some_and(|n| n.text.id == "deep-import-network-done")
        {
            seen.imported_since_check = true;
        }
        if lab.run.as_ref().and_then(|r| r.last_check) != last_check {
            seen.imported_since_check = false;
        }
    }

    fn run((task, grid, ops): (TaskKind, Gridworld, Vec<Op<DeepMsg>>)) -> Result<(), TestCaseError> {
        let time = Time::new();
        let mut lab = DeepLab::new();
        let mut seen = Seen::default();
        lab.apply(DeepMsg::Layout(Rc::new(grid)), time.tick());
        lab.apply(DeepMsg::SetTask(task), time.tick());
        for (i, op) in ops.into_iter().enumerate() {
            let fail = |e: String| TestCaseError::fail(format!("op {i} ({op:?}): {e}"));
            for mut msg in op.messages() {
                match &mut msg {
                    DeepMsg::ImportNetwork { text, .. } if text == OWN_NETWORK => {
                        *text = lab.network_json().unwrap_or_default()
                    }
                    DeepMsg::ImportQTable { text, .. } if text == OWN_Q_TABLE => {
                        *text = lab.q_table_json().unwrap_or_default()
                    }
                    _ => {}
                }
                apply(&mut lab, msg, &time, &mut seen);
                check(&lab, &seen).map_err(fail)?;
            }
            if let Op::Frames(n) = op {
                let last_check = lab.run.as_ref().and_then(|r| r.last_check);
                frames(&mut lab, &time, n);
                if lab.run.as_ref().and_then(|r| r.last_check) != last_check {
                    seen.imported_since_check = false;
                }
                check(&lab, &seen).map_err(fail)?;
            }
        }
        Ok(())
    }

    /// The path the random runs seldom take: a run solved with one network,
    /// then another network loaded into it.
    #[test]
    fn deep_rl_forgets_a_solve_when_another_network_is_loaded() {
        let aima = rl_lab::gridworld::presets::find("aima-4x3").unwrap().layout();
        let import = |text: String| {
            Op::Do(DeepMsg::ImportNetwork {
                name: "net.json".into(),
                text,
            })
        };
        let ops = vec![
            import(perfect_catch()),
            Op::Do(DeepMsg::Train),
            Op::Frames(200),
            import(lefty_catch()),
        ];
        run((TaskKind::Catch, aima, ops)).unwrap();
    }

    #[test]
    fn a_perfect_catch_network_is_solved_at_the_first_check() {
        let aima = rl_lab::gridworld::presets::find("aima-4x3").unwrap().layout();
        let time = Time::new();
        let mut lab = DeepLab::new();
        lab.apply(DeepMsg::Layout(Rc::new(aima)), time.tick());
        lab.apply(DeepMsg::SetTask(TaskKind::Catch), time.tick());
        lab.apply(
            DeepMsg::ImportNetwork {
                name: "net.json".into(),
                text: perfect_catch(),
            },
            time.tick(),
        );
        lab.apply(DeepMsg::Train, time.tick());
        frames(&mut lab, &time, 200);
        let r = lab.run.as_ref().unwrap();
        assert_eq!(r.status, RunStatus::Solved, "{:?}", r.last_check);
        assert_eq!(r.last_check.map(|c| c.score), Some(1.0));
    }

    #[test]
    fn deep_rl_says_solved_only_with_a_passing_check_of_the_network_it_has() {
        super::check(
            48,
            (
                proptest::sample::select(TaskKind::ALL.to_vec()),
                small_grid(),
                ops(msg(), Just(DeepMsg::Train), 40, 3, 40),
            ),
            run,
        );
    }
}

// ------------------------------------------------------------------ the Policy search view

mod policy_search {
    use super::*;
    use rl_lab::ball_in_cup::fields::PsField;
    use rl_lab::ball_in_cup::lab::{PolicySearchLab, PolicySearchMsg, RunStatus, Shown, PACES};
    use rl_lab::ball_in_cup::maths::Vec2;
    use rl_lab::ball_in_cup::search::SearchMethod;
    use rl_lab::i18n::Text;
    use rl_lab::lab::Lab;

    /// A run file's text the runner replaces with the lab's own.
    const OWN_RUN: &str = "<the lab's run file>";

    fn method() -> impl Strategy<Value = SearchMethod> {
        proptest::sample::select(SearchMethod::ALL.to_vec())
    }

    fn field() -> impl Strategy<Value = PsField> {
        proptest::sample::select(vec![
            PsField::Budget,
            PsField::WeightExploration,
            PsField::PowerBest,
            PsField::FdStep,
            PsField::FdPerturbations,
            PsField::ReinforceStep,
            PsField::ReinforceBatch,
            PsField::RewardAlpha,
            PsField::Shaping,
            PsField::Gravity,
            PsField::StringLength,
            PsField::BallRadius,
            PsField::BallMass,
            PsField::CupRadius,
            PsField::CupDepth,
            PsField::CupWall,
            PsField::Restitution,
            PsField::Friction,
        ])
    }

    fn point() -> impl Strategy<Value = Vec2> {
        (prop_oneof![-1.0..1.0f64, wild()], prop_oneof![-1.0..1.0f64, wild()]).prop_map(|(x, y)| Vec2 { x, y })
    }

    fn msg() -> impl Strategy<Value = PolicySearchMsg> {
        let shown = prop_oneof![
            Just(Shown::Start),
            method().prop_map(Shown::Best),
            method().prop_map(Shown::Latest),
            (method(), prop_oneof![0..30usize, Just(usize::MAX)]).prop_map(|(m, k)| Shown::Rollout(m, k)),
        ];
        let time = prop_oneof![0.0..3000.0f64, wild()];
        prop_oneof![
            3 => Just(PolicySearchMsg::Train),
            1 => Just(PolicySearchMsg::Stop),
            3 => Just(PolicySearchMsg::StepRollout),
            2 => Just(PolicySearchMsg::StepUpdate),
            1 => Just(PolicySearchMsg::Reset),
            2 => (method(), any::<bool>()).prop_map(|(m, on)| PolicySearchMsg::SetLearner(m, on)),
            1 => any::<u64>().prop_map(PolicySearchMsg::SetSeed),
            3 => (field(), prop_oneof![wild(), Just(3.0), Just(10.0), Just(1e6), 0.0..1.0f64])
                .prop_map(|(f, v)| PolicySearchMsg::SetField(f, v)),
            1 => Just(PolicySearchMsg::BadInput(Text::new("ps-need-a-learner"))),
            1 => Just(PolicySearchMsg::DefaultSettings),
            1 => prop_oneof![proptest::sample::select(PACES.to_vec()), wild()].prop_map(PolicySearchMsg::SetPace),
            2 => shown.prop_map(PolicySearchMsg::Show),
            1 => wild().prop_map(PolicySearchMsg::SetSpeed),
            1 => Just(PolicySearchMsg::TogglePlay),
            1 => Just(PolicySearchMsg::Restart),
            1 => wild().prop_map(PolicySearchMsg::Seek),
            1 => Just(PolicySearchMsg::SeekCrossing),
            1 => method().prop_map(PolicySearchMsg::SetUpdateLearner),
            1 => (point(), time.clone()).prop_map(|(at, time_ms)| PolicySearchMsg::DragStart { at, time_ms }),
            2 => (point(), time.clone()).prop_map(|(at, time_ms)| PolicySearchMsg::DragMove { at, time_ms }),
            1 => time.prop_map(|time_ms| PolicySearchMsg::DragEnd { time_ms }),
            1 => Just(PolicySearchMsg::DragCancel),
            1 => Just(PolicySearchMsg::UseBuiltIn),
            1 => prop_oneof![Just(OWN_RUN.to_string()), garbage()]
                .prop_map(|text| PolicySearchMsg::LoadRun { name: "run.json".into(), text }),
            1 => (garbage(), garbage()).prop_map(|(name, reason)| PolicySearchMsg::FileError { name, reason }),
        ]
    }

    /// "First catch at rollout k" only for a rollout that catches (and no
    /// earlier one), checked by simulating it again; the best J is the
    /// largest; "done" only at the budget; the animation plays the rollout
    /// it names; a training run is a run of the settings shown.
    fn check(lab: &PolicySearchLab) -> Result<(), String> {
        for r in &lab.runs {
            let what = format!("{:?} ({:?})", r.method(), r.status);
            let rollouts = r.search.rollouts();
            if let Some(k) = r.search.first_catch() {
                let Some(record) = rollouts.get(k) else {
                    return Err(format!("{what}: first catch at rollout {k} of {}", rollouts.len()));
                };
                let again = r
                    .search
                    .task()
                    .evaluate(&record.theta)
                    .map_err(|e| format!("{what}: {e:?}"))?;
                if !record.trial.caught || !again.caught || rollouts[..k].iter().any(|x| x.trial.caught) {
                    return Err(format!("{what}: first catch at rollout {k}, simulated again {again:?}"));
                }
            } else if let Some(x) = rollouts.iter().find(|x| x.trial.caught) {
                return Err(format!("{what}: no catch said, rollout {} caught", x.index));
            }
            let best = rollouts
                .iter()
                .map(|x| x.trial.reward)
                .fold(f64::NEG_INFINITY, f64::max);
            if r.best_return()
                .map_or(!rollouts.is_empty(), |b| b.to_bits() != best.to_bits())
            {
                return Err(format!(
                    "{what}: best J {:?}, the rollouts' largest {best}",
                    r.best_return()
                ));
            }
            if r.status == RunStatus::Done && r.rollouts() < r.budget {
                return Err(format!("{what}: done after {} of {}", r.rollouts(), r.budget));
            }
            if r.rollouts() > r.budget && r.status != RunStatus::Done {
                return Err(format!("{what}: {} rollouts of {}", r.rollouts(), r.budget));
            }
        }
        if lab.training() && lab.runs_stale() {
            return Err("training runs of other settings than those shown".into());
        }
        let shown = &lab.animation.shown;
        if let (Some(k), Some(m)) = (shown.rollout, shown.shown.method()) {
            let Some(record) = lab.run(m).and_then(|r| r.search.rollouts().get(k)) else {
                return Err(format!("the animation names {m:?}'s rollout {k}, which is not there"));
            };
            if record.theta != shown.theta || format!("{:?}", record.trial) != format!("{:?}", shown.trial()) {
                return Err(format!(
                    "the animation names {m:?}'s rollout {k} (J = {}) but plays J = {}",
                    record.trial.reward,
                    shown.trial().reward
                ));
            }
        }
        Ok(())
    }

    fn run(ops: Vec<Op<PolicySearchMsg>>) -> Result<(), TestCaseError> {
        let time = Time::new();
        let mut lab = PolicySearchLab::new();
        for (i, op) in ops.into_iter().enumerate() {
            let fail = |e: String| TestCaseError::fail(format!("op {i} ({op:?}): {e}"));
            for mut msg in op.messages() {
                if let PolicySearchMsg::LoadRun { text, .. } = &mut msg {
                    if text == OWN_RUN {
                        *text = lab.run_file().to_json();
                    }
                }
                lab.apply(msg, time.tick());
                check(&lab).map_err(fail)?;
            }
            if let Op::Frames(n) = op {
                frames(&mut lab, &time, n);
                check(&lab).map_err(fail)?;
            }
        }
        Ok(())
    }

    #[test]
    fn policy_search_claims_a_catch_only_for_a_rollout_that_catches_and_plays_the_rollout_it_names() {
        super::check(
            64,
            ops(
                msg(),
                prop_oneof![Just(PolicySearchMsg::StepRollout), Just(PolicySearchMsg::StepUpdate)],
                40,
                20,
                20,
            ),
            run,
        );
    }
}
