//! The Policy-search lab replayed natively, message by message and frame by
//! frame with a fake clock, as the page drives it.

use super::*;
use crate::ball_in_cup::demonstration::SwingDemonstration;
use crate::ball_in_cup::search::SearchConfig;
use crate::i18n::{ids, Arg, Lang};
use std::cell::Cell;

/// A clock that advances `step` ms each time it is read.
fn ticking(step: f64) -> impl Fn() -> f64 {
    let t = Cell::new(0.0);
    move || {
        t.set(t.get() + step);
        t.get()
    }
}

/// Every id in `text` (and in the texts among its arguments) is in the English catalogue.
fn assert_in_catalogue(text: &Text) {
    if text.verbatim {
        return;
    }
    let known = ids(Lang::En);
    assert!(
        known.iter().any(|k| *k == text.id),
        "`{}` is not in the catalogue",
        text.id
    );
    for (_, a) in &text.args {
        if let Arg::Text(t) = a {
            assert_in_catalogue(t);
        }
    }
}

fn en(text: &Text) -> String {
    assert_in_catalogue(text);
    text.render(Lang::En)
}

/// Trains to the end in frames 16 ms apart, the clock ticking 0.05 ms a read
/// (a rollout "takes" 0.1 ms: about 100 rollouts a frame).
fn train_to_end(lab: &mut PolicySearchLab) -> usize {
    let clock = ticking(0.05);
    lab.apply(PolicySearchMsg::Train, 0.0);
    let mut frames = 0;
    let mut t = 0.0;
    while lab.training() {
        lab.frame(t, &clock);
        t += 16.0;
        frames += 1;
        assert!(frames < 100_000);
    }
    frames
}

#[test]
fn the_default_lab_is_the_core_s_standard_task() {
    let lab = PolicySearchLab::new();
    assert_eq!(lab.task, BallInCup::standard());
    assert_eq!(lab.task.params().duration, 2.0);
    assert!(!lab.taught);
    assert_eq!(lab.methods, vec![SearchMethod::Power, SearchMethod::FiniteDifference]);
    assert!(!lab.busy(), "nothing moves until asked");
    // The stage shows the starting policy at t = 0: the ball hanging under the cup.
    let f = lab.stage();
    assert_eq!(f.hand, Vec2::ZERO);
    assert!((f.ball.y + lab.task.params().string_length).abs() < 1e-12);
    assert!(!f.inside);
    let label = en(&lab.stage_label());
    assert!(
        label.starts_with("Ball-in-a-cup animation of the starting policy (the built-in demonstration, J = 0.0"),
        "{label}"
    );
    assert!(
        label.contains("t = 0.00 s of 2.00 s; cup at (0.000, 0.000) m, ball at (0.000, -0.400) m; string taut"),
        "{label}"
    );
    assert!(label.contains("Missed: at t_c = "), "{label}");
    assert!(en(&lab.status()).contains("seed 0"));
}

#[test]
fn a_run_in_frames_equals_the_core_s_own_run_for_the_same_seed() {
    let mut lab = PolicySearchLab::new();
    lab.apply(PolicySearchMsg::SetSeed(3), 0.0);
    lab.apply(PolicySearchMsg::SetField(PsField::Budget, 120.0), 0.0);
    lab.apply(PolicySearchMsg::SetLearner(SearchMethod::Reinforce, true), 0.0);
    assert!(lab.notice.is_none());
    let frames = train_to_end(&mut lab);
    assert!(frames >= 2, "the work is spread over frames ({frames})");
    assert_eq!(lab.runs.len(), 3);
    for r in &lab.runs {
        assert_eq!(r.status, RunStatus::Done);
        let mut core = PolicySearch::new(BallInCup::standard(), r.method(), SearchConfig::default(), 3).unwrap();
        core.train(120);
        assert_eq!(r.search.returns(), core.returns(), "{:?}", r.method());
        assert_eq!(r.search.first_catch(), core.first_catch());
        assert_eq!(r.search.theta(), core.theta());
        assert_eq!(r.catch_compute_ms.is_some(), core.first_catch().is_some());
        assert!(r.compute_ms > 0.0);
    }
    // PoWER catches from the built-in demonstration within 120 rollouts on this seed.
    let power = lab.run(SearchMethod::Power).unwrap();
    assert!(power.search.first_catch().is_some());
    let wall = power.catch_wall_ms.unwrap();
    assert!(wall > 0.0 && wall <= lab.wall_ms + 1e-9);
    // The run is over: the animation shows PoWER's best rollout (it was showing the latest).
    assert_eq!(lab.animation.shown.shown, Shown::Best(SearchMethod::Power));
    assert_eq!(lab.animation.shown.rollout, Some(power.search.best().unwrap().index));
    assert!(en(&lab.status()).starts_with("Done: 120 rollouts each (seed 3)."));
    let line = en(&lab.run_line(power));
    assert!(line.contains("first catch at rollout"), "{line}");
    let curves = en(&lab.curves_label());
    assert!(
        curves.starts_with("Return per rollout, 3 learners: 120 of 120 rollouts"),
        "{curves}"
    );
}

#[test]
fn one_rollout_and_one_update_step_the_same_run() {
    let mut lab = PolicySearchLab::new();
    lab.apply(PolicySearchMsg::StepRollout, 0.0);
    assert_eq!(lab.runs.len(), 2);
    assert!(lab.runs.iter().all(|r| r.rollouts() == 1));
    // Rollout 0 of every run is θ_0 itself.
    let j0 = lab.task.evaluate(&lab.task.initial_theta()).unwrap().reward;
    assert!(lab.runs.iter().all(|r| r.search.returns() == vec![j0]));
    assert_eq!(lab.animation.shown.shown, Shown::Latest(SearchMethod::Power));
    lab.apply(PolicySearchMsg::StepUpdate, 0.0);
    // Finite differences' first update: 1 + p = 21 rollouts; PoWER updates after every rollout.
    assert_eq!(lab.run(SearchMethod::FiniteDifference).unwrap().rollouts(), 21);
    assert_eq!(lab.run(SearchMethod::Power).unwrap().rollouts(), 2);
    let fd = en(&lab.update_label(SearchMethod::FiniteDifference));
    assert!(fd.starts_with("finite differences's update 1 used 21 rollouts"), "{fd}");
    assert_eq!(lab.update_rollouts(SearchMethod::FiniteDifference).len(), 21);
    // Train continues these runs: the whole is the core's run.
    lab.apply(PolicySearchMsg::SetField(PsField::Budget, 60.0), 0.0);
    train_to_end(&mut lab);
    for r in &lab.runs {
        let mut core = PolicySearch::new(BallInCup::standard(), r.method(), SearchConfig::default(), 0).unwrap();
        core.train(60);
        assert_eq!(r.search.returns(), core.returns());
    }
    // At the budget, Train says so and changes nothing.
    lab.apply(PolicySearchMsg::Train, 0.0);
    assert!(!lab.training());
    assert!(en(&lab.notice.as_ref().unwrap().text).contains("budget of 60 rollouts"));
}

#[test]
fn stop_stops_and_train_continues_the_same_run() {
    let mut lab = PolicySearchLab::new();
    lab.apply(PolicySearchMsg::SetField(PsField::Budget, 80.0), 0.0);
    let clock = ticking(0.5);
    lab.apply(PolicySearchMsg::Train, 0.0);
    lab.frame(16.0, &clock);
    lab.apply(PolicySearchMsg::Stop, 20.0);
    let n = lab.runs[0].rollouts();
    assert!(n > 0 && n < 80, "{n}");
    lab.frame(32.0, &clock);
    assert_eq!(lab.runs[0].rollouts(), n, "no training after Stop");
    assert!(en(&lab.status()).starts_with(&format!("Stopped after {n} of 80 rollouts each")));
    train_to_end(&mut lab);
    let mut core = PolicySearch::new(BallInCup::standard(), SearchMethod::Power, SearchConfig::default(), 0).unwrap();
    core.train(80);
    assert_eq!(lab.runs[0].search.returns(), core.returns());
    // A new seed makes the runs stale: Train starts new ones.
    lab.apply(PolicySearchMsg::SetSeed(1), 0.0);
    assert!(lab.runs_stale());
    train_to_end(&mut lab);
    assert!(!lab.runs_stale());
    let mut core = PolicySearch::new(BallInCup::standard(), SearchMethod::Power, SearchConfig::default(), 1).unwrap();
    core.train(80);
    assert_eq!(lab.runs[0].search.returns(), core.returns());
    lab.apply(PolicySearchMsg::Reset, 0.0);
    assert!(lab.runs.is_empty());
    assert_eq!(lab.animation.shown.shown, Shown::Start);
}

#[test]
fn a_slower_pace_trains_that_many_rollouts_per_second() {
    let mut lab = PolicySearchLab::new();
    lab.apply(PolicySearchMsg::SetPace(30.0), 0.0);
    lab.apply(PolicySearchMsg::Train, 0.0);
    let clock = ticking(0.01);
    // 60 frames 1/60 s apart: one second.
    for k in 0..=60 {
        lab.frame(k as f64 * 1000.0 / 60.0, &clock);
    }
    for r in &lab.runs {
        assert!((29..=31).contains(&r.rollouts()), "{}", r.rollouts());
    }
    // Train switched the animation to PoWER's latest rollout, which exists now.
    assert_eq!(lab.animation.shown.shown, Shown::Latest(SearchMethod::Power));
    assert!(lab.animation.shown.rollout.is_some());
}

/// Drags the built-in swing at 60 events a second, `speed` × real time,
/// with the pointer starting at `grab` (m).
fn drag_the_swing(lab: &mut PolicySearchLab, speed: f64, grab: Vec2) -> SwingDemonstration {
    let swing = SwingDemonstration::default();
    let t0 = 5_000.0;
    let clock = ticking(0.01);
    lab.apply(PolicySearchMsg::DragStart { at: grab, time_ms: t0 }, t0);
    let mut k = 1;
    loop {
        let page_ms = k as f64 * 1000.0 / 60.0;
        let t = (page_ms / 1000.0 * speed).min(swing.duration);
        let at = grab + swing.position(t);
        lab.apply(
            PolicySearchMsg::DragMove {
                at,
                time_ms: t0 + page_ms,
            },
            t0 + page_ms,
        );
        lab.frame(t0 + page_ms, &clock);
        if t >= swing.duration {
            break;
        }
        k += 1;
    }
    let end = t0 + swing.duration / speed * 1000.0;
    lab.apply(PolicySearchMsg::DragEnd { time_ms: end }, end);
    swing
}

#[test]
fn the_teach_in_from_a_synthetic_drag_reproduces_that_motion() {
    let mut lab = PolicySearchLab::new();
    // Slowed down to half speed: the student has 3.2 s for the 1.6 s swing.
    lab.apply(PolicySearchMsg::SetSpeed(0.5), 0.0);
    let swing = drag_the_swing(&mut lab, 0.5, Vec2::new(0.31, -0.07));
    assert!(lab.taught);
    assert!(lab.drag.is_none());
    let text = en(&lab.notice.as_ref().unwrap().text);
    assert!(text.starts_with("Your demonstration (1.60 s, "), "{text}");
    // The demonstration is the dragged motion, in demonstration time, from the cup's start.
    let d = &lab.demonstration;
    assert!((d.duration() - 1.6).abs() < 1e-9, "{}", d.duration());
    for (t, p) in d.times.iter().zip(&d.positions) {
        assert!((*p - swing.position(*t)).norm() < 1e-9, "t = {t}: {p:?}");
    }
    // θ_0 reproduces the motion as closely as the built-in fit does …
    let path = lab.task.hand_trajectory(&lab.task.initial_theta(), 1).unwrap();
    let (mut worst, mut sum, mut n) = (0.0f64, 0.0, 0);
    for (t, p) in path
        .times
        .iter()
        .zip(&path.positions)
        .filter(|(t, _)| **t <= swing.duration)
    {
        let e = (*p - swing.position(*t)).norm();
        worst = worst.max(e);
        sum += e * e;
        n += 1;
    }
    let rms = (sum / n as f64).sqrt();
    assert!(rms < 0.02 && worst < 0.05, "rms {rms} m, max {worst} m");
    // … and is, within a few millimetres, the built-in demonstration's primitive.
    let standard = BallInCup::standard();
    let builtin = standard.hand_trajectory(&standard.initial_theta(), 1).unwrap();
    assert_eq!(path.positions.len(), builtin.positions.len());
    let gap = path
        .positions
        .iter()
        .zip(&builtin.positions)
        .map(|(a, b)| (*a - *b).norm())
        .fold(0.0, f64::max);
    assert!(gap < 0.005, "{gap} m from the built-in primitive");
    assert_eq!(lab.task.params().duration, 2.0);
    // The taught start is shown, playing, and Train learns from it.
    assert_eq!(lab.animation.shown.shown, Shown::Start);
    assert!(lab.animation.playing);
    assert!(en(&lab.start_line()).starts_with("Starting policy θ₀: your demonstration (1.60 s"));
    lab.apply(PolicySearchMsg::SetField(PsField::Budget, 100.0), 0.0);
    train_to_end(&mut lab);
    let power = lab.run(SearchMethod::Power).unwrap();
    assert!(
        power.search.first_catch().is_some(),
        "PoWER catches from the taught swing"
    );
    // The built-in demonstration again.
    lab.apply(PolicySearchMsg::UseBuiltIn, 0.0);
    assert!(!lab.taught && lab.runs.is_empty());
    assert_eq!(lab.task, BallInCup::standard());
}

#[test]
fn the_ball_swings_under_the_dragged_cup_while_teaching() {
    let mut lab = PolicySearchLab::new();
    let clock = ticking(0.01);
    lab.apply(
        PolicySearchMsg::DragStart {
            at: Vec2::new(0.0, 0.2),
            time_ms: 1000.0,
        },
        1000.0,
    );
    assert!(lab.busy());
    // Jerk the cup 10 cm to the right and hold it there for a second.
    for k in 1..=60 {
        let t = 1000.0 + k as f64 * 1000.0 / 60.0;
        lab.apply(
            PolicySearchMsg::DragMove {
                at: Vec2::new(0.1, 0.2),
                time_ms: t,
            },
            t,
        );
        lab.frame(t, &clock);
    }
    let d = lab.drag.as_ref().unwrap();
    assert!((d.state.time - 1.0).abs() < 0.02, "{}", d.state.time);
    let f = lab.stage();
    assert!((f.hand.x - 0.1).abs() < 0.005, "the cup followed: {:?}", f.hand);
    assert!(
        f.ball.x.abs() > 0.002 || (f.ball.x - 0.1).abs() > 0.002,
        "the ball swings: {:?}",
        f.ball
    );
    assert!(en(&lab.stage_label()).starts_with("Teaching: t = 1.00 s; cup at (0.100, 0.000) m"));
    // Cancelled: nothing changes.
    lab.apply(PolicySearchMsg::DragCancel, 2000.0);
    assert!(lab.drag.is_none() && !lab.taught);
    assert_eq!(lab.task, BallInCup::standard());
}

#[test]
fn a_click_or_a_too_short_drag_keeps_the_starting_policy() {
    let mut lab = PolicySearchLab::new();
    lab.apply(
        PolicySearchMsg::DragStart {
            at: Vec2::ZERO,
            time_ms: 0.0,
        },
        0.0,
    );
    lab.apply(PolicySearchMsg::DragEnd { time_ms: 300.0 }, 300.0);
    assert!(!lab.taught);
    let n = lab.notice.clone().unwrap();
    assert!(!n.is_error());
    assert!(en(&n.text).starts_with("To teach a swing, hold the mouse button"));
    // 50 ms of drag: too short for a primitive (at least 0.1 s).
    lab.apply(
        PolicySearchMsg::DragStart {
            at: Vec2::ZERO,
            time_ms: 0.0,
        },
        0.0,
    );
    lab.apply(
        PolicySearchMsg::DragMove {
            at: Vec2::new(0.1, 0.0),
            time_ms: 50.0,
        },
        50.0,
    );
    lab.apply(PolicySearchMsg::DragEnd { time_ms: 50.0 }, 50.0);
    let n = lab.notice.clone().unwrap();
    assert!(n.is_error());
    assert_eq!(
        en(&n.text),
        "The demonstration lasted 0.05 s; it must last at least 0.1 s. The starting policy is as it was."
    );
    assert!(!lab.taught);
    assert_eq!(lab.task, BallInCup::standard());
}

#[test]
fn bad_parameters_are_refused_with_a_reason_and_the_old_value_kept() {
    let mut lab = PolicySearchLab::new();
    let before = lab.settings;
    let refused = |lab: &mut PolicySearchLab, field: PsField, v: f64| -> String {
        lab.apply(PolicySearchMsg::SetField(field, v), 0.0);
        let n = lab.notice.clone().expect("a refusal");
        assert!(n.is_error());
        en(&n.text)
    };
    assert_eq!(
        refused(&mut lab, PsField::Budget, 0.0),
        "Rollout budget = 0 is refused: it must lie in [1, 10000]. It stays 200."
    );
    assert_eq!(
        refused(&mut lab, PsField::WeightExploration, -1.0),
        "Exploration σ of a weight (m) = −1 m is refused: it must lie in (0 m, 1000 m]. It stays 2 m."
    );
    assert_eq!(
        refused(&mut lab, PsField::StringLength, 0.1),
        "String length L (m) = 0.1 m is refused: the string must be longer than the cup's depth plus the \
         ball's diameter (0.14 m), so that the ball hangs clear of the cup. It stays 0.4 m."
    );
    assert_eq!(
        refused(&mut lab, PsField::CupRadius, 0.01),
        "Cup opening r_in (m, half-width) = 0.01 m is refused: the opening must be wider than the ball \
         (radius 0.018 m). It stays 0.055 m."
    );
    assert_eq!(
        refused(&mut lab, PsField::FdPerturbations, 5.0),
        "Finite differences: perturbations p per update = 5 is refused: finite differences need at least as \
         many perturbations as parameters (n = 20) and at most 1000. It stays 20."
    );
    assert!(refused(&mut lab, PsField::BasisCount, 60.0).contains("it must lie in [2, 50]"));
    assert!(refused(&mut lab, PsField::PowerBest, 2.5).contains("it must lie in [1, 1000]"));
    assert!(refused(&mut lab, PsField::RewardAlpha, f64::NAN).contains("Reward width α"));
    assert_eq!(lab.settings, before, "every refusal kept the settings");
    assert_eq!(lab.task, BallInCup::standard());
    // In Slovenian and German the numbers have decimal commas.
    lab.apply(PolicySearchMsg::SetField(PsField::StringLength, 0.1), 0.0);
    let text = &lab.notice.as_ref().unwrap().text;
    assert!(text.render(Lang::De).contains("0,1"), "{}", text.render(Lang::De));
    assert!(text.render(Lang::Sl).contains("0,4"), "{}", text.render(Lang::Sl));
    // A valid value clears the message and rebuilds the task.
    lab.apply(PolicySearchMsg::SetField(PsField::StringLength, 0.45), 0.0);
    assert!(lab.notice.is_none());
    assert_eq!(lab.task.params().string_length, 0.45);
    // More basis functions than p allows: p follows n = 2K, with a note.
    lab.apply(PolicySearchMsg::SetField(PsField::FdPerturbations, 30.0), 0.0);
    assert_eq!(lab.settings.get(PsField::FdPerturbations), 30.0);
    lab.apply(PolicySearchMsg::SetField(PsField::BasisCount, 20.0), 0.0);
    assert_eq!(lab.task.dimension(), 40);
    assert_eq!(lab.settings.get(PsField::FdPerturbations), 40.0);
    assert!(en(&lab.notice.as_ref().unwrap().text).contains("p = n = 40"));
    // The last learner cannot be switched off.
    lab.apply(PolicySearchMsg::SetLearner(SearchMethod::FiniteDifference, false), 0.0);
    lab.apply(PolicySearchMsg::SetLearner(SearchMethod::Power, false), 0.0);
    assert_eq!(lab.methods, vec![SearchMethod::Power]);
    assert!(en(&lab.notice.as_ref().unwrap().text).starts_with("At least one learner"));
    lab.apply(PolicySearchMsg::DefaultSettings, 0.0);
    assert_eq!(lab.settings, Settings::default());
    assert_eq!(lab.task, BallInCup::standard());
}

/// The name [`CupParams::validate`] or [`CatchReward::validate`] reports for a task field.
fn core_name(field: PsField) -> &'static str {
    match field {
        PsField::RewardAlpha => "alpha",
        PsField::Shaping => "shaping",
        PsField::Gravity => "gravity",
        PsField::StringLength => "string_length",
        PsField::BallRadius => "ball_radius",
        PsField::BallMass => "ball_mass",
        PsField::CupRadius => "cup_inner_radius",
        PsField::CupDepth => "cup_depth",
        PsField::CupWall => "cup_wall",
        PsField::Restitution => "restitution",
        PsField::Friction => "contact_friction",
        PsField::MaxAcceleration => "max_hand_acceleration",
        PsField::TimeStep => "time_step",
        PsField::Duration => "duration",
        other => panic!("{other:?} is not a task field"),
    }
}

#[test]
fn the_fields_admit_what_the_core_admits() {
    use crate::ball_in_cup::fields::TASK_FIELDS;
    use crate::ball_in_cup::physics::CupParamsError;
    let d = Settings::default();
    for spec in &TASK_FIELDS {
        let name = core_name(spec.field);
        let out_of_range = |v: f64| {
            let s = d.with(spec.field, v);
            matches!(
                s.physics.validate().and(s.reward.validate()),
                Err(CupParamsError::OutOfRange { name: n, .. }) if n == name
            )
        };
        let probes = [
            spec.min,
            spec.min - 1e-9,
            spec.min + 1e-9,
            spec.max,
            spec.max - 1e-9,
            spec.max + 1e-9,
            spec.max * 2.0,
            -1.0,
            f64::NAN,
            f64::INFINITY,
        ];
        for v in probes {
            assert_eq!(spec.admits(v), !out_of_range(v), "{} = {v}", spec.id);
        }
        // The slider stays inside what is admitted, and the default is on it.
        assert!(
            spec.admits(spec.slider_max) && spec.slider_min >= spec.min,
            "{}",
            spec.id
        );
        let v = d.get(spec.field);
        assert!(
            spec.admits(v) && (spec.slider_min..=spec.slider_max).contains(&v),
            "{} = {v}",
            spec.id
        );
    }
}

#[test]
fn a_bad_physical_parameter_is_refused_in_its_units_and_the_old_value_kept() {
    let mut lab = PolicySearchLab::new();
    let before = lab.settings;
    let mut refused = |field: PsField, v: f64| -> Text {
        lab.apply(PolicySearchMsg::SetField(field, v), 0.0);
        let n = lab.notice.clone().expect("a refusal");
        assert!(n.is_error());
        assert_in_catalogue(&n.text);
        assert_eq!(lab.settings, before, "{field:?} = {v} kept the settings");
        assert_eq!(lab.task, BallInCup::standard());
        n.text
    };
    let t = refused(PsField::Gravity, -1.0);
    assert_eq!(
        t.render(Lang::En),
        "Gravity g (m/s²) = −1 m/s² is refused: it must lie in [0 m/s², 100 m/s²]. It stays 9.81 m/s²."
    );
    assert!(t.render(Lang::De).contains("Schwerebeschleunigung g") && t.render(Lang::De).contains("9,81 m/s²"));
    assert!(t.render(Lang::Sl).contains("Težni pospešek g") && t.render(Lang::Sl).contains("9,81 m/s²"));
    let t = refused(PsField::BallMass, 0.0);
    assert_eq!(
        t.render(Lang::En),
        "Ball mass m (kg) = 0 kg is refused: it must lie in (0 kg, 10 kg]. It stays 0.018 kg."
    );
    assert!(t.render(Lang::Sl).contains("0,018 kg") && t.render(Lang::De).contains("0,018 kg"));
    // (field, a value out of its own range, the range and the old value as the message writes them)
    for (field, bad, range, kept) in [
        (PsField::BallRadius, 0.0, "(0 m, 1 m]", "0.018 m."),
        (PsField::CupDepth, 1.5, "(0 m, 1 m]", "0.1 m."),
        (PsField::CupWall, 0.2, "(0 m, 0.1 m]", "0.004 m."),
        (PsField::Restitution, 1.5, "[0, 1]", "0.3."),
        (PsField::Friction, -0.5, "[0, 1]", "0.2."),
    ] {
        let en = refused(field, bad).render(Lang::En);
        assert!(en.contains(&format!("it must lie in {range}. It stays {kept}")), "{en}");
    }
    // Values in range that break a rule between parameters: the core's reason.
    assert_eq!(
        refused(PsField::BallRadius, 0.06).render(Lang::En),
        "Ball radius r_b (m) = 0.06 m is refused: the opening must be wider than the ball (radius 0.06 m). \
         It stays 0.018 m."
    );
    let en = refused(PsField::CupDepth, 0.5).render(Lang::En);
    assert!(
        en.contains("the string must be longer") && en.contains("(0.54 m)"),
        "{en}"
    );
    // A good value is taken, and the task is rebuilt with it.
    for (field, v) in [
        (PsField::Gravity, 3.7),
        (PsField::BallRadius, 0.02),
        (PsField::BallMass, 0.05),
        (PsField::CupDepth, 0.12),
        (PsField::CupWall, 0.006),
        (PsField::Restitution, 0.5),
        (PsField::Friction, 0.4),
    ] {
        lab.apply(PolicySearchMsg::SetField(field, v), 0.0);
        assert!(lab.notice.is_none(), "{field:?} = {v}: {:?}", lab.notice);
        assert_eq!(lab.settings.get(field), v);
    }
    let p = lab.task.params();
    assert_eq!(
        (
            p.gravity,
            p.ball_radius,
            p.ball_mass,
            p.cup_depth,
            p.cup_wall,
            p.restitution,
            p.contact_friction
        ),
        (3.7, 0.02, 0.05, 0.12, 0.006, 0.5, 0.4)
    );
}

#[test]
fn a_refusal_for_any_other_reason_says_the_core_s_reason_in_the_user_s_language() {
    use crate::ball_in_cup::fields::refusal;
    use crate::ball_in_cup::physics::CupParamsError;
    let reason = SettingsError::Physics(CupParamsError::TooManySteps {
        duration: 2.0,
        time_step: 1e-6,
        max: 200_000,
    });
    let t = refusal(PsField::StringLength, 0.5, 0.4, Some(&reason));
    assert_in_catalogue(&t);
    assert_eq!(
        t.render(Lang::En),
        "String length L (m) = 0.5 m is refused: a rollout of 2 s at a step of 0.000001 s has more than \
         200000 steps. It stays 0.4 m."
    );
    assert!(
        t.render(Lang::Sl).contains("poskus dolžine 2 s s korakom 0,000001 s"),
        "{}",
        t.render(Lang::Sl)
    );
    assert!(
        t.render(Lang::De).contains("mit einem Schritt von 0,000001 s"),
        "{}",
        t.render(Lang::De)
    );
}

#[test]
fn a_demonstration_that_cannot_be_fitted_says_why_and_keeps_the_starting_policy() {
    let mut lab = PolicySearchLab::new();
    let p = Vec2::new(0.0, 0.0);
    // Two samples at the same time (a mouse that sent two events in one ms).
    let demo = Demonstration::new(vec![0.0, 0.2, 0.2, 0.5], vec![p, p, Vec2::new(0.1, 0.0), p]);
    lab.teach(demo, true);
    let n = lab.notice.clone().expect("a message");
    assert!(n.is_error());
    assert_in_catalogue(&n.text);
    assert_eq!(
        n.text.render(Lang::En),
        "The demonstration could not be fitted: demonstration sample 2: times must increase (t = 0.2 s after \
         0.2 s). The starting policy is as it was."
    );
    assert!(n
        .text
        .render(Lang::Sl)
        .contains("časi morajo naraščati (t = 0,2 s po 0,2 s)"));
    assert!(n
        .text
        .render(Lang::De)
        .contains("die Zeiten müssen zunehmen (t = 0,2 s nach 0,2 s)"));
    assert_eq!(lab.task, BallInCup::standard());
    assert!(!lab.taught);
}

#[test]
fn the_animation_plays_at_real_time_or_slowed_down_and_stops_at_the_end() {
    let mut lab = PolicySearchLab::new();
    lab.apply(PolicySearchMsg::TogglePlay, 0.0);
    assert!(lab.busy());
    // 51 frames 20 ms apart (the first only starts the clock): 1 s.
    for k in 0..=50 {
        lab.frame(k as f64 * 20.0, &|| 0.0);
    }
    assert!((lab.animation.time - 1.0).abs() < 1e-9, "{}", lab.animation.time);
    assert_eq!(lab.stage().index, 1000, "one sample a millisecond");
    lab.apply(PolicySearchMsg::SetSpeed(0.25), 1000.0);
    for k in 51..=100 {
        lab.frame(k as f64 * 20.0, &|| 0.0);
    }
    assert!((lab.animation.time - 1.25).abs() < 1e-9, "{}", lab.animation.time);
    // At t_c the formula's numbers are on the stage.
    lab.apply(PolicySearchMsg::SeekCrossing, 0.0);
    let c = lab.animation.shown.trial().crossing.unwrap();
    let f = lab.stage();
    assert_eq!(f.crossing, Some(c));
    assert_eq!((f.hand.x, f.ball), (c.cup.x, c.ball));
    assert!(!lab.animation.playing);
    // Played to the end, it stops there (not training: no loop).
    lab.apply(PolicySearchMsg::SetSpeed(2.0), 0.0);
    lab.apply(PolicySearchMsg::TogglePlay, 0.0);
    let mut t = 0.0;
    while lab.busy() {
        lab.frame(t, &|| 0.0);
        t += 20.0;
        assert!(t < 10_000.0);
    }
    assert_eq!(lab.animation.time, lab.animation.shown.duration());
    assert!((lab.animation.time - 2.0).abs() < 1e-9);
    lab.apply(PolicySearchMsg::Seek(0.5), 0.0);
    assert!((lab.stage().time - 0.5).abs() < 1e-12);
}

#[test]
fn the_best_rollout_after_a_catch_shows_the_ball_in_the_cup() {
    let mut lab = PolicySearchLab::new();
    lab.apply(PolicySearchMsg::SetLearner(SearchMethod::FiniteDifference, false), 0.0);
    lab.apply(PolicySearchMsg::SetField(PsField::Budget, 60.0), 0.0);
    train_to_end(&mut lab);
    lab.apply(PolicySearchMsg::Show(Shown::Best(SearchMethod::Power)), 0.0);
    let shown = &lab.animation.shown;
    assert!(shown.trial().caught);
    lab.apply(PolicySearchMsg::Seek(f64::INFINITY), 0.0);
    lab.apply(PolicySearchMsg::Seek(2.0), 0.0);
    let f = lab.stage();
    assert!(f.inside, "at the end the ball lies in the cup: {f:?}");
    let label = en(&lab.stage_label());
    assert!(label.contains("PoWER's best rollout (rollout "), "{label}");
    assert!(label.contains("the ball is in the cup. Caught at t_c = "), "{label}");
    assert!(en(&lab.formula_note()).starts_with("Caught: the ball came down "));
    // Any rollout can be shown; an index beyond the run falls back to θ_0.
    lab.apply(PolicySearchMsg::Show(Shown::Rollout(SearchMethod::Power, 0)), 0.0);
    assert_eq!(lab.animation.shown.rollout, Some(0));
    assert_eq!(lab.animation.shown.theta, lab.task.initial_theta());
    lab.apply(PolicySearchMsg::Show(Shown::Rollout(SearchMethod::Power, 999)), 0.0);
    assert_eq!(lab.animation.shown.rollout, None);
    assert!(en(&lab.stage_label()).contains("PoWER has no rollouts yet"));
}

#[test]
fn the_formula_is_the_core_s_with_the_language_s_numbers() {
    let lab = PolicySearchLab::new();
    let c = lab
        .animation
        .shown
        .trial()
        .crossing
        .expect("the demonstration crosses the rim line");
    let text = lab.formula();
    assert_eq!(en(&text), c.formula());
    let de = text.render(Lang::De);
    assert!(de.starts_with("r(t_c = 1,"), "{de}");
    assert!(de.contains("(−0,"), "{de}");
    assert_eq!(text.render(Lang::Sl), de, "the same notation in Slovenian and German");
    // A made-up crossing with positive and negative coordinates.
    let c = Crossing {
        time: 1.25,
        step: 1250,
        cup: Vec2::new(0.1, 0.45),
        ball: Vec2::new(-0.02, 0.4499),
        alpha: 100.0,
        reward: 0.2369,
        caught: false,
    };
    assert_eq!(en(&formula_text(&c)), c.formula());
    assert!(en(&lab.formula_note()).starts_with("Missed: the ball came down 17."));
}

#[test]
fn the_viewport_maps_metres_to_pixels_and_back() {
    let v = Viewport::fit(800.0, 600.0, 0.4, Vec2::ZERO);
    // 1.6 m across (0.8 m each side), 1.32 m high: the height decides.
    assert!((v.scale - 600.0 / 1.32).abs() < 1e-9);
    let p = Vec2::new(-0.3, 0.25);
    let (x, y) = v.to_px(p);
    assert!((v.to_world(x, y) - p).norm() < 1e-12);
    // y up: a higher point is nearer the top.
    assert!(v.to_px(Vec2::new(0.0, 0.5)).1 < v.to_px(Vec2::ZERO).1);
    // The whole box is on the canvas.
    let (left, _) = v.to_px(Vec2::new(-0.8, 0.0));
    let (right, _) = v.to_px(Vec2::new(0.8, 0.0));
    assert!(left >= -1e-9 && right <= 800.0 + 1e-9);
    // A 0 × 0 canvas, a point-sized box or a box of NaN still map (no division by zero, no NaN).
    for z in [
        Viewport::fit(0.0, 0.0, 0.4, Vec2::ZERO),
        Viewport::fit_box(100.0, 100.0, Vec2::new(0.2, 0.2), Vec2::new(0.2, 0.2)),
        Viewport::fit_box(100.0, 100.0, Vec2::new(f64::NAN, 0.0), Vec2::new(1.0, f64::INFINITY)),
    ] {
        assert!(z.scale > 0.0 && z.scale.is_finite() && z.origin_x.is_finite() && z.origin_y.is_finite());
    }
}

#[test]
fn the_time_step_and_the_rollout_length_are_fields_the_task_follows() {
    let mut lab = PolicySearchLab::new();
    let refused = |lab: &mut PolicySearchLab, field: PsField, v: f64| -> String {
        let before = (lab.settings, lab.task.clone());
        lab.apply(PolicySearchMsg::SetField(field, v), 0.0);
        let n = lab.notice.clone().expect("a refusal");
        assert!(n.is_error());
        assert_eq!(
            (lab.settings, lab.task.clone()),
            before,
            "{field:?} = {v} changed nothing"
        );
        en(&n.text)
    };
    assert_eq!(
        refused(&mut lab, PsField::Duration, 25.0),
        "Rollout length T (s) = 25 s is refused: it must lie in (0 s, 20 s]. It stays 2 s."
    );
    assert_eq!(
        refused(&mut lab, PsField::TimeStep, 0.02),
        "Time step τ_s (s) = 0.02 s is refused: it must lie in (0 s, 0.01 s]. It stays 0.001 s."
    );
    // In range on its own, but too many steps for the rollout: the core's reason.
    assert_eq!(
        refused(&mut lab, PsField::TimeStep, 0.000001),
        "Time step τ_s (s) = 1e-6 s is refused: a rollout of 2 s at a step of 0.000001 s has more than \
         200000 steps. It stays 0.001 s."
    );
    // A longer rollout: the task, the shown rollout and the start line follow.
    lab.apply(PolicySearchMsg::SetField(PsField::Duration, 3.0), 0.0);
    assert!(lab.notice.is_none());
    assert_eq!(lab.task.params().duration, 3.0);
    assert!((lab.animation.shown.duration() - 3.0).abs() < 1e-9);
    assert!(en(&lab.start_line()).contains("a rollout lasts 3.00 s"));
    // A coarser step: the teach-in and the rollouts use it.
    lab.apply(PolicySearchMsg::SetField(PsField::TimeStep, 0.002), 0.0);
    assert_eq!(lab.task.params().time_step, 0.002);
    assert_eq!(lab.task.params().steps(), 1500);
    assert_ne!(lab.task.initial_theta(), BallInCup::standard().initial_theta());
    // A new demonstration sets T to its length + 0.4 s again; the step stays.
    drag_the_swing(&mut lab, 1.0, Vec2::ZERO);
    assert!(lab.taught);
    assert!((lab.task.params().duration - 2.0).abs() < 1e-9);
    assert_eq!(lab.task.params().time_step, 0.002);
    // Default settings: T follows the demonstration, τ_s is 1 ms again.
    lab.apply(PolicySearchMsg::SetField(PsField::Duration, 4.0), 0.0);
    lab.apply(PolicySearchMsg::DefaultSettings, 0.0);
    assert_eq!(lab.task.params().time_step, 0.001);
    assert!((lab.task.params().duration - (lab.demonstration.duration() + 0.4)).abs() < 1e-12);
}

/// A lab that differs from the default in every part a run file holds: a
/// taught swing, τ_s, T, K, a learner's setting, the learners, the seed and
/// the budget; with `steps` rollouts of each learner run.
fn a_changed_lab(steps: usize) -> PolicySearchLab {
    let mut lab = PolicySearchLab::new();
    drag_the_swing(&mut lab, 1.0, Vec2::new(0.05, 0.02));
    for (field, v) in [
        (PsField::TimeStep, 0.002),
        (PsField::Duration, 2.3),
        (PsField::BasisCount, 8.0),
        (PsField::PowerBest, 3.0),
        (PsField::Gravity, 9.5),
        (PsField::Budget, 50.0),
    ] {
        lab.apply(PolicySearchMsg::SetField(field, v), 0.0);
        assert!(lab.notice.is_none(), "{field:?} = {v}: {:?}", lab.notice);
    }
    lab.apply(PolicySearchMsg::SetSeed(7), 0.0);
    lab.apply(PolicySearchMsg::SetLearner(SearchMethod::Reinforce, true), 0.0);
    for _ in 0..steps {
        lab.apply(PolicySearchMsg::StepRollout, 0.0);
    }
    lab
}

#[test]
fn the_run_file_round_trips_everything_that_defines_the_runs() {
    let mut lab = a_changed_lab(12);
    assert!(lab.taught);
    let file = lab.run_file();
    assert_eq!(file.version, Some(crate::ball_in_cup::setup::SETUP_VERSION));
    assert_eq!(file.demonstration.as_ref(), Some(&lab.demonstration));
    assert_eq!(file.physics.time_step, 0.002);
    assert_eq!(file.physics.duration, 2.3);
    assert_eq!(file.basis_count, Some(8));
    let search = file.search.clone().unwrap();
    assert_eq!((search.seed, search.budget, search.rollouts), (7, Some(50), Some(12)));
    assert_eq!(search.learners, SearchMethod::ALL.to_vec());
    assert_eq!(search.config.power.best_rollouts, 3);
    let text = file.to_json();
    assert_eq!(crate::ball_in_cup::setup::TaskSetup::from_json(&text).unwrap(), file);
    // Loaded into a fresh view: the same setup, the same task, and Train makes the same runs.
    let mut other = PolicySearchLab::new();
    other.apply(
        PolicySearchMsg::LoadRun {
            name: "run.json".into(),
            text: text.clone(),
        },
        0.0,
    );
    let notice = other.notice.clone().expect("a note");
    assert!(!notice.is_error());
    assert_eq!(
        en(&notice.text),
        "Loaded the run run.json: its demonstration (1.60 s), seed 7, a rollout lasts 2.30 s. Press Train to replay it."
    );
    assert!(other.taught);
    assert_eq!(other.setup(), lab.setup());
    assert_eq!(other.task, lab.task);
    assert!(other.runs.is_empty());
    for _ in 0..12 {
        other.apply(PolicySearchMsg::StepRollout, 0.0);
    }
    for m in SearchMethod::ALL {
        assert_eq!(
            other.run(m).unwrap().search.returns(),
            lab.run(m).unwrap().search.returns(),
            "{m:?}"
        );
    }
    // The loaded view writes the same file again.
    assert_eq!(other.run_file().to_json(), text);
    // A stale run (a setting changed since) is not claimed: only the budget is written.
    lab.apply(PolicySearchMsg::SetSeed(8), 0.0);
    assert!(lab.runs_stale());
    assert_eq!(lab.run_file().search.unwrap().rollouts, None);
    // The built-in demonstration reads back as the built-in one.
    let plain = PolicySearchLab::new();
    let mut back = a_changed_lab(0);
    back.apply(
        PolicySearchMsg::LoadRun {
            name: "plain.json".into(),
            text: plain.run_file().to_json(),
        },
        0.0,
    );
    assert!(!back.taught);
    assert_eq!(back.setup(), plain.setup());
    assert_eq!(back.task, BallInCup::standard());
}

#[test]
fn the_run_file_builds_the_page_s_task_and_replays_its_runs() {
    use crate::ball_in_cup::setup::TaskSetup;
    let lab = a_changed_lab(30);
    // What `rl-lab ball-in-cup train --params FILE` does with the downloaded file.
    let setup = TaskSetup::from_json(&lab.run_file().to_json()).unwrap();
    let (task, theta) = setup.build().unwrap();
    assert_eq!(task, lab.task);
    let search = setup.search_or_default();
    assert_eq!(search.rollouts_to_run(), 30);
    for m in SearchMethod::ALL {
        let mut run = PolicySearch::from_theta(task.clone(), m, search.config, search.seed, theta.clone()).unwrap();
        run.train(search.rollouts_to_run());
        assert_eq!(run.returns(), lab.run(m).unwrap().search.returns(), "{m:?}");
    }
}

#[test]
fn a_bad_run_file_is_refused_with_the_reason_and_the_view_is_kept() {
    let mut lab = a_changed_lab(5);
    let good: serde_json::Value = serde_json::from_str(&lab.run_file().to_json()).unwrap();
    let with = |path: &[&str], v: serde_json::Value| {
        let mut f = good.clone();
        let (last, parents) = path.split_last().unwrap();
        let mut at = &mut f;
        for k in parents {
            at = &mut at[*k];
        }
        at[*last] = v;
        f.to_string()
    };
    let snapshot = |lab: &PolicySearchLab| {
        (
            lab.setup(),
            lab.taught,
            lab.task.clone(),
            lab.runs.iter().map(|r| r.search.returns()).collect::<Vec<_>>(),
        )
    };
    let before = snapshot(&lab);
    let primitive = serde_json::to_value(lab.task.initial_primitive()).unwrap();
    let mut without_demo = good.clone();
    without_demo.as_object_mut().unwrap().remove("demonstration");
    let mut with_primitive = without_demo.clone();
    with_primitive["primitive"] = primitive;
    let cases: Vec<(String, &str)> = vec![
        (
            r#"{"version": 1, "physics": {"gravity": "#.into(),
            "is not valid JSON for ball-in-a-cup: EOF while parsing",
        ),
        (with(&["physics", "gravty"], 9.8.into()), "unknown field `gravty`"),
        (
            with(&["version"], 2.into()),
            "the file is version 2 of the parameter format; this RL Lab reads version 1",
        ),
        (with_primitive.to_string(), "it gives a motor primitive (\"primitive\")"),
        (
            with(&["theta"], serde_json::json!(vec![0.0; 16])),
            "it gives a θ to start from",
        ),
        (with(&["learn_goal"], true.into()), "it learns the goal too"),
        (
            with(&["search", "budget"], 0.into()),
            "its rollout budget 0 is not in [1, 10000]",
        ),
        (
            with(&["physics", "gravity"], (-1.0).into()),
            "gravity g (gravity) must lie in [0, 100] m/s², got -1",
        ),
        (
            with(&["physics", "duration"], 0.into()),
            "the rollout's length T (duration)",
        ),
        (
            with(&["search", "config", "power", "best_rollouts"], 0.into()),
            "PoWER's best rollouts σ",
        ),
        (
            with(&["demonstration", "times"], serde_json::json!([0.0, 0.05])),
            "a demonstration needs as many positions as times",
        ),
        (
            with(&["search", "learners"], serde_json::json!(["power", "magic"])),
            "unknown variant `magic`",
        ),
    ];
    for (text, want) in cases {
        lab.apply(
            PolicySearchMsg::LoadRun {
                name: "bad.json".into(),
                text: text.clone(),
            },
            0.0,
        );
        let n = lab.notice.clone().expect("a refusal");
        assert!(n.is_error(), "{text}");
        let words = en(&n.text);
        assert!(
            words.starts_with("bad.json was not loaded: ") && words.ends_with(". The view is as it was."),
            "{words}"
        );
        assert!(words.contains(want), "want `{want}` in: {words}");
        assert!(n.text.render(Lang::Sl).contains("ni bila naložena"));
        assert!(n.text.render(Lang::De).contains("wurde nicht geladen"));
        assert_eq!(snapshot(&lab), before, "{text}: the view is kept");
    }
    // A file the browser could not read: its reason, nothing changed.
    lab.apply(
        PolicySearchMsg::FileError {
            name: "x.json".into(),
            reason: "NotReadableError".into(),
        },
        0.0,
    );
    assert_eq!(en(&lab.notice.clone().unwrap().text), "x.json: NotReadableError");
    assert_eq!(snapshot(&lab), before);
}

#[test]
fn fresh_runs_do_not_keep_showing_a_rollout_of_the_runs_they_replace() {
    let mut lab = PolicySearchLab::new();
    lab.apply(PolicySearchMsg::StepRollout, 0.0);
    lab.apply(PolicySearchMsg::StepRollout, 0.0);
    assert_eq!(lab.animation.shown.rollout, Some(1), "the latest of two rollouts");
    // Another seed: Train starts fresh runs, with no rollouts yet.
    lab.apply(PolicySearchMsg::SetSeed(1), 0.0);
    lab.apply(PolicySearchMsg::Train, 0.0);
    let m = lab.animation.shown.shown.method().unwrap();
    assert_eq!(lab.run(m).unwrap().rollouts(), 0);
    assert_eq!(
        lab.animation.shown.rollout, None,
        "no rollout 1 of the new runs to name"
    );
    assert_eq!(lab.animation.shown.theta, lab.task.initial_theta());
}
