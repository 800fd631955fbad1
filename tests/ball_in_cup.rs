//! Ball-in-a-cup: the physics against conservation laws and the free-fall
//! parabola, the motor primitives against their demonstrations and goals, the
//! notes' reward, the learners' updates against hand-computed numbers, the
//! learning itself (PoWER versus finite differences from the built-in
//! demonstration), determinism, and the `rl-lab ball-in-cup` command line.

mod common;

use common::{rl_lab, CliRun};

use rl_lab::ball_in_cup::finite_difference::least_squares_gradient;
use rl_lab::ball_in_cup::physics::{self, CupParams, CupParamsError, CupState};
use rl_lab::ball_in_cup::power::{power_update, WeightedRollout};
use rl_lab::ball_in_cup::primitive::{teach_in, Demonstration, PrimitiveBasis, PrimitiveError, PrimitiveShape};
use rl_lab::ball_in_cup::search::ROLLOUT_BUDGET;
use rl_lab::ball_in_cup::{
    BallInCup, CatchReward, FiniteDifferenceSearchConfig, MotorPrimitive, PolicySearch, PowerSearch, PowerSearchConfig,
    SearchConfig, SearchError, SearchMethod, SearchState, SetupError, TaskError, TaskSetup, Vec2,
};
use rl_lab::i18n::{Lang, Localize, Text};
use rl_lab::rng::{uniform, LabRng};

fn task() -> BallInCup {
    BallInCup::standard()
}

fn still(p: &CupParams, s: &mut CupState, steps: usize) -> Vec<CupState> {
    (0..steps)
        .map(|_| {
            physics::step(p, s, Vec2::ZERO);
            *s
        })
        .collect()
}

// ---------------------------------------------------------------- physics

#[test]
fn the_string_keeps_its_length_while_taut() {
    // The built-in demonstration swings, pulls, lets the string go slack and
    // snap taut again: every taut step sits on |b − h| = L.
    let t = task();
    let l = t.params().string_length;
    let trace = t.simulate(&t.initial_theta(), 1).unwrap();
    let (mut taut, mut slack) = (0, 0);
    for i in 0..trace.times.len() {
        let d = (trace.ball[i] - trace.hand[i]).norm();
        if trace.taut[i] {
            taut += 1;
            assert!((d - l).abs() < 1e-9, "t = {}: |b − h| = {d}", trace.times[i]);
        } else {
            slack += 1;
            assert!(d <= l + 1e-9, "t = {}: slack but |b − h| = {d}", trace.times[i]);
        }
    }
    assert!(taut > 100 && slack > 100, "taut {taut}, slack {slack}");
    assert!(!trace.snaps.is_empty());
}

#[test]
fn free_flight_is_a_parabola() {
    let p = CupParams::default();
    let mut s = p.hanging_start(Vec2::ZERO);
    let (b0, v0) = (Vec2::new(0.2, -0.2), Vec2::new(-0.3, 0.5));
    s.ball = b0;
    s.ball_velocity = v0;
    s.taut = false;
    let states = still(&p, &mut s, 200);
    for (k, st) in states.iter().enumerate() {
        let t = (k + 1) as f64 * p.time_step;
        let want = Vec2::new(b0.x + v0.x * t, b0.y + v0.y * t - 0.5 * p.gravity * t * t);
        assert!((st.ball - want).norm() < 1e-12, "t = {t}: {:?} vs {want:?}", st.ball);
        assert!(!st.taut);
        let v = Vec2::new(v0.x, v0.y - p.gravity * t);
        assert!((st.ball_velocity - v).norm() < 1e-12);
    }
}

#[test]
fn the_energy_of_a_taut_pendulum_does_not_drift_over_10_s() {
    let p = CupParams::default();
    let l = p.string_length;
    let mut s = p.hanging_start(Vec2::ZERO);
    // Released at rest 60° from the vertical: the string stays taut (tension m g cos 60° at the top).
    let angle: f64 = 60f64.to_radians();
    s.ball = Vec2::new(l * angle.sin(), -l * angle.cos());
    let e0 = p.ball_energy(&s);
    let scale = p.ball_mass * p.gravity * l;
    let steps = (10.0 / p.time_step).round() as usize;
    let states = still(&p, &mut s, steps);
    let energies: Vec<f64> = states.iter().map(|st| p.ball_energy(st)).collect();
    let worst = energies.iter().map(|e| (e - e0).abs()).fold(0.0, f64::max) / scale;
    // RATTLE's error is O(τ_s²) and bounded: (ω τ_s)² ≈ 2.5e-5 for ω = √(g/L).
    assert!(worst < 1e-4, "max |ΔE| / (m g L) = {worst}");
    // No secular drift: the mean energy of the first and of the last second agree.
    let per_second = steps / 10;
    let mean = |a: &[f64]| a.iter().sum::<f64>() / a.len() as f64;
    let drift = (mean(&energies[steps - per_second..]) - mean(&energies[..per_second])).abs() / scale;
    assert!(drift < 1e-6, "drift {drift}");
    assert!(states.iter().all(|st| st.taut));
    // It swings: it comes back to the other side at the same height.
    let highest_left = states
        .iter()
        .filter(|st| st.ball.x < 0.0)
        .map(|st| st.ball.y)
        .fold(f64::MIN, f64::max);
    assert!((highest_left - (-l * angle.cos())).abs() < 1e-3, "{highest_left}");
}

#[test]
fn snapping_taut_removes_the_outward_speed_and_its_energy() {
    let p = CupParams::default();
    let mut s = p.hanging_start(Vec2::ZERO);
    // Straight below the anchor, 10 cm of slack, falling at 1 m/s.
    s.ball = Vec2::new(0.0, -0.3);
    s.ball_velocity = Vec2::new(0.0, -1.0);
    s.taut = false;
    let before = p.ball_energy(&s);
    let mut snapped = None;
    for _ in 0..200 {
        let r = physics::step(&p, &mut s, Vec2::ZERO);
        if r.snapped {
            snapped = Some(r);
            break;
        }
    }
    let r = snapped.expect("the string snaps taut");
    // v² = 1 + 2 g · 0.1 just before the jerk; all of it is radial and removed.
    let v = (1.0f64 + 2.0 * p.gravity * 0.1).sqrt();
    assert!(
        (r.string_impulse - p.ball_mass * v).abs() < 0.01 * p.ball_mass * v,
        "{r:?}"
    );
    assert!(s.ball_velocity.norm() < 0.02, "{:?}", s.ball_velocity);
    let lost = before - p.ball_energy(&s);
    assert!(
        (lost - 0.5 * p.ball_mass * v * v).abs() < 0.02 * p.ball_mass * v * v,
        "lost {lost}"
    );
}

#[test]
fn a_ball_through_the_opening_is_caught_and_one_on_the_outside_falls() {
    let p = CupParams::default();
    for (x, inside) in [
        (0.0, true),
        (0.03, true),
        (p.cup_inner_radius + p.cup_wall + 0.01, false),
    ] {
        let mut s = p.hanging_start(Vec2::ZERO);
        s.ball = Vec2::new(x, 0.3);
        s.taut = false;
        let mut contact = false;
        for _ in 0..3000 {
            contact |= physics::step(&p, &mut s, Vec2::ZERO).contact;
        }
        let rel = s.ball;
        let in_cup = rel.x.abs() < p.cup_inner_radius && rel.y > 0.0 && rel.y < p.cup_depth;
        assert_eq!(in_cup, inside, "dropped at x = {x}: ended at {rel:?}");
        assert!(contact || !inside);
    }
}

#[test]
fn a_ball_thrown_at_the_outside_of_a_side_wall_bounces_off_and_is_not_caught() {
    let p = CupParams::default();
    let outer_face = p.wall_centre() + 0.5 * p.cup_wall;
    for (side, speed) in [(1.0, 2.0), (-1.0, 2.0), (1.0, 4.0)] {
        // Level with the middle of the wall, 20 cm out, moving at the cup;
        // the string (0.4 m) is slack.
        let mut s = p.hanging_start(Vec2::ZERO);
        s.ball = Vec2::new(side * 0.2, 0.06);
        s.ball_velocity = Vec2::new(-side * speed, 0.0);
        s.taut = false;
        let mut first_contact = None;
        for k in 0..3000 {
            let before = s.ball_velocity;
            let report = physics::step(&p, &mut s, Vec2::ZERO);
            let rel = s.ball;
            assert!(
                !(rel.x.abs() < p.cup_inner_radius && rel.y > 0.0 && rel.y < p.cup_depth),
                "side {side}, {speed} m/s: inside the cup at step {k}: {rel:?}"
            );
            if report.contact && first_contact.is_none() {
                first_contact = Some((k, rel, before, s.ball_velocity));
            }
        }
        let (k, at, before, after) = first_contact.unwrap_or_else(|| panic!("side {side}: no contact"));
        // It touched the outside face, below the rim, and came back at e times its speed or less.
        assert!(
            side * at.x >= outer_face && at.y > 0.0 && at.y < p.cup_depth,
            "step {k}: {at:?}"
        );
        assert!(
            side * after.x > 0.0,
            "step {k}: moving away after the bounce: {before:?} → {after:?}"
        );
        assert!(
            after.x.abs() <= p.restitution * before.x.abs() + 1e-9,
            "{before:?} → {after:?}"
        );
        // It fell: 3 s later it swings on the string below the cup's bottom.
        assert!(s.ball.y < 0.0, "ended at {:?}", s.ball);
    }
}

#[test]
fn every_parameter_is_validated() {
    let d = CupParams::default();
    let bad = [
        CupParams { gravity: -1.0, ..d },
        CupParams {
            string_length: 0.0,
            ..d
        },
        CupParams {
            ball_radius: f64::NAN,
            ..d
        },
        CupParams { ball_mass: 0.0, ..d },
        CupParams {
            cup_inner_radius: -0.1,
            ..d
        },
        CupParams { cup_depth: 2.0, ..d },
        CupParams { cup_wall: 0.0, ..d },
        CupParams { restitution: 1.5, ..d },
        CupParams {
            contact_friction: -0.1,
            ..d
        },
        CupParams { time_step: 0.0, ..d },
        CupParams {
            duration: f64::INFINITY,
            ..d
        },
        CupParams {
            max_hand_acceleration: 0.0,
            ..d
        },
    ];
    for p in bad {
        assert!(matches!(p.validate(), Err(CupParamsError::OutOfRange { .. })), "{p:?}");
    }
    assert!(matches!(
        CupParams { ball_radius: 0.06, ..d }.validate(),
        Err(CupParamsError::BallTooBig { .. })
    ));
    assert!(matches!(
        CupParams {
            string_length: 0.1,
            ..d
        }
        .validate(),
        Err(CupParamsError::StringTooShort { .. })
    ));
    assert!(matches!(
        CupParams {
            time_step: 1e-5,
            duration: 20.0,
            ..d
        }
        .validate(),
        Err(CupParamsError::TooManySteps { .. })
    ));
    let e = CupParams { ball_mass: 0.0, ..d }.validate().unwrap_err().to_string();
    assert!(e.contains("ball_mass") && e.contains("kg"), "{e}");
    // A task refuses bad parameters with a typed error instead of panicking.
    let prim = task().initial_primitive().clone();
    assert!(matches!(
        BallInCup::new(CupParams { gravity: -9.81, ..d }, CatchReward::default(), prim.clone()),
        Err(TaskError::Params(_))
    ));
    assert!(BallInCup::new(
        d,
        CatchReward {
            alpha: 0.0,
            shaping: 0.0
        },
        prim
    )
    .is_err());
}

/// `text` in English, Slovenian and German: every id found (no id falls
/// back to itself), and the three languages different.
fn in_three_languages(text: &Text) -> [String; 3] {
    let all = [Lang::En, Lang::Sl, Lang::De].map(|l| text.render(l));
    for s in &all {
        assert!(!s.contains("error-") && !s.contains('{'), "an id was not found: {s}");
    }
    assert!(all[0] != all[1] && all[0] != all[2] && all[1] != all[2], "{all:?}");
    all
}

#[test]
fn parameter_errors_name_the_field_and_its_units_in_every_language() {
    let d = CupParams::default();
    // (a bad set, the parameter's name in en, sl, de, its unit)
    let cases: [(CupParams, [&str; 3], &str); 12] = [
        (
            CupParams { gravity: -1.0, ..d },
            ["gravity g", "težni pospešek g", "Schwerebeschleunigung g"],
            "m/s²",
        ),
        (
            CupParams {
                string_length: 0.0,
                ..d
            },
            ["the string's length L", "dolžina vrvice L", "Schnurlänge L"],
            "] m",
        ),
        (
            CupParams { ball_radius: 0.0, ..d },
            ["the ball's radius r_b", "polmer žogice r_b", "Ballradius r_b"],
            "] m",
        ),
        (
            CupParams { ball_mass: 0.0, ..d },
            ["the ball's mass m", "masa žogice m", "Ballmasse m"],
            "kg",
        ),
        (
            CupParams {
                cup_inner_radius: 2.0,
                ..d
            },
            ["the cup's opening r_in", "odprtina lončka r_in", "Becheröffnung r_in"],
            "] m",
        ),
        (
            CupParams { cup_depth: 2.0, ..d },
            ["the cup's depth H", "globina lončka H", "Bechertiefe H"],
            "] m",
        ),
        (
            CupParams { cup_wall: 0.2, ..d },
            [
                "the cup's wall thickness w",
                "debelina stene lončka w",
                "Wandstärke des Bechers w",
            ],
            "] m",
        ),
        (
            CupParams { restitution: 1.5, ..d },
            ["the restitution e", "koeficient odboja e", "Stoßzahl e"],
            "[0, 1]",
        ),
        (
            CupParams {
                contact_friction: -0.1,
                ..d
            },
            ["the contact friction μ", "trenje ob stiku μ", "Kontaktreibung μ"],
            "[0, 1]",
        ),
        (
            CupParams { time_step: 0.0, ..d },
            ["the time step τ_s", "časovni korak τ_s", "Zeitschritt τ_s"],
            "] s",
        ),
        (
            CupParams { duration: 30.0, ..d },
            ["the rollout's length T", "dolžina poskusa T", "Länge des Durchlaufs T"],
            "] s",
        ),
        (
            CupParams {
                max_hand_acceleration: 0.0,
                ..d
            },
            [
                "acceleration limit a_max",
                "pospeška roke a_max",
                "Beschleunigungsgrenze der Hand a_max",
            ],
            "m/s²",
        ),
    ];
    for (params, names, unit) in cases {
        let e = params.validate().unwrap_err();
        let CupParamsError::OutOfRange { name, .. } = e else {
            panic!("{e:?}")
        };
        let all = in_three_languages(&e.text());
        for (s, label) in all.iter().zip(names) {
            assert!(
                s.contains(label) && s.contains(name) && s.contains(unit),
                "{s}: {label}, {name}, {unit}"
            );
        }
        assert_eq!(e.to_string(), all[0], "Display is the English text");
    }
    // The cross-parameter rules, with their numbers in each language's notation.
    let e = CupParams { ball_radius: 0.06, ..d }.validate().unwrap_err();
    let [en, sl, de] = in_three_languages(&e.text());
    assert_eq!(
        en,
        "the ball (radius 0.06 m) must be smaller than the cup's opening (inner half-width 0.055 m)"
    );
    assert!(sl.contains("0,06 m") && sl.contains("0,055 m"), "{sl}");
    assert!(de.contains("0,06 m") && de.contains("0,055 m"), "{de}");
    let e = CupParams {
        string_length: 0.1,
        ..d
    }
    .validate()
    .unwrap_err();
    let [en, sl, de] = in_three_languages(&e.text());
    assert!(
        en.starts_with("the string (0.1 m) must be longer") && en.contains("(0.14 m)"),
        "{en}"
    );
    assert!(sl.contains("(0,1 m)") && de.contains("(0,1 m)"), "{sl} / {de}");
    let e = CupParams {
        time_step: 1e-5,
        duration: 20.0,
        ..d
    }
    .validate()
    .unwrap_err();
    let [en, ..] = in_three_languages(&e.text());
    assert!(
        en.contains("20 s") && en.contains("0.00001 s") && en.contains("200000"),
        "{en}"
    );
    // The reward's α goes through the same error.
    let e = CatchReward {
        alpha: 0.0,
        shaping: 0.0,
    }
    .validate()
    .unwrap_err();
    let [en, sl, de] = in_three_languages(&e.text());
    assert!(en.contains("the reward's width α") && en.contains("m⁻²"), "{en}");
    assert!(
        sl.contains("širina nagrade α") && de.contains("Breite der Belohnung α"),
        "{sl} / {de}"
    );
}

#[test]
fn primitive_search_task_and_file_errors_render_in_every_language() {
    let p = Vec2::ZERO;
    let e = teach_in(
        &Demonstration::new(vec![0.0, 0.5, 0.5], vec![p, p, p]),
        10,
        false,
        0.001,
    )
    .unwrap_err();
    let [en, sl, de] = in_three_languages(&e.text());
    assert_eq!(
        en,
        "demonstration sample 2: times must increase (t = 0.5 s after 0.5 s)"
    );
    assert!(sl.contains("t = 0,5 s") && de.contains("t = 0,5 s"), "{sl} / {de}");
    // θ of the wrong length, with and without the goal.
    let t = task();
    let e = t.evaluate(&[0.0; 3]).unwrap_err();
    let [en, ..] = in_three_languages(&e.text());
    assert_eq!(en, "bad motor primitive: θ needs 20 numbers (2 × 10 weights), got 3");
    let shape = PrimitiveShape {
        learn_goal: true,
        ..*t.shape()
    };
    let e = MotorPrimitive::from_theta(shape, &[0.0; 3], Vec2::ZERO).unwrap_err();
    let [en, sl, de] = in_three_languages(&e.text());
    assert_eq!(en, "θ needs 22 numbers (2 × 10 weights + 2 goal coordinates), got 3");
    assert!(sl.contains("uteži + 2 koordinati cilja") && de.contains("Gewichte + 2 Zielkoordinaten"));
    let e = TaskError::from(
        CupParams {
            ball_mass: 0.0,
            ..CupParams::default()
        }
        .validate()
        .unwrap_err(),
    );
    let [en, sl, de] = in_three_languages(&e.text());
    assert!(
        en.starts_with("bad ball-in-a-cup parameter: the ball's mass m (ball_mass)"),
        "{en}"
    );
    assert!(
        sl.contains("masa žogice m") && de.contains("Ballmasse m") && de.contains("kg"),
        "{de}"
    );
    // The learners' settings.
    let config = SearchConfig {
        finite_difference: FiniteDifferenceSearchConfig {
            step_size: 0.0,
            perturbations: 0,
        },
        ..SearchConfig::default()
    };
    let e = PolicySearch::new(t.clone(), SearchMethod::FiniteDifference, config, 0).unwrap_err();
    let [en, sl, de] = in_three_languages(&e.text());
    assert_eq!(en, "search setting the step size α (step_size) = 0 is out of range");
    assert!(
        sl.contains("velikost koraka α") && de.contains("Schrittweite α"),
        "{sl} / {de}"
    );
    let e = SearchError::Perturbations {
        value: 5,
        dimension: 20,
    };
    let [en, ..] = in_three_languages(&e.text());
    assert!(en.contains("(20)") && en.ends_with("got 5"), "{en}");
    // The parameter file: the serde message stays as serde wrote it.
    let e = TaskSetup::from_json("{\"phyiscs\": {}}").unwrap_err();
    let [en, sl, ..] = in_three_languages(&e.text());
    assert!(en.contains("not valid JSON") && en.contains("phyiscs"), "{en}");
    assert!(sl.contains("phyiscs"), "{sl}");
    let e = SetupError::PrimitiveAndDemonstration;
    let [en, ..] = in_three_languages(&e.text());
    assert_eq!(en, "give either \"primitive\" or \"demonstration\", not both");
}

// ------------------------------------------------------- motor primitives

/// A smooth two-axis hand path within the acceleration limit.
fn smooth_path(t: f64) -> Vec2 {
    Vec2::new(
        0.15 * (3.0 * t).sin() + 0.05 * (7.0 * t).sin() * t,
        0.1 * (1.0 - (4.0 * t).cos()) - 0.05 * t,
    )
}

/// The primitive's path (clipped, as in a rollout) against the truth over [0, τ].
fn rms_and_max_error(params: &CupParams, prim: &MotorPrimitive, truth: impl Fn(f64) -> Vec2) -> (f64, f64) {
    let basis = PrimitiveBasis::for_rollout(prim.shape, params).unwrap();
    let path = basis.hand_trajectory(params, prim, 1);
    let (mut sum, mut max, mut n) = (0.0, 0.0f64, 0);
    for (time, pos) in path.times.iter().zip(&path.positions) {
        if *time > prim.shape.duration {
            break;
        }
        let e = (*pos - truth(*time)).norm();
        sum += e * e;
        max = max.max(e);
        n += 1;
    }
    ((sum / n as f64).sqrt(), max)
}

#[test]
fn teach_in_reproduces_a_demonstrated_trajectory() {
    let params = CupParams::default();
    let times: Vec<f64> = (0..=150).map(|i| i as f64 / 100.0).collect();
    let demo = Demonstration::new(times.clone(), times.iter().map(|&t| smooth_path(t)).collect());
    let prim = teach_in(&demo, 20, false, params.time_step).unwrap();
    assert_eq!(prim.shape.duration, 1.5);
    assert_eq!(prim.goal, smooth_path(1.5));
    let (rms, max) = rms_and_max_error(&params, &prim, smooth_path);
    assert!(rms < 0.002 && max < 0.006, "rms {rms} m, max {max} m");
    // Fewer basis functions fit less well, but still follow the path.
    let coarse = teach_in(&demo, 10, false, params.time_step).unwrap();
    let (rms10, _) = rms_and_max_error(&params, &coarse, smooth_path);
    assert!(rms10 > rms && rms10 < 0.01, "K = 10: rms {rms10}, K = 20: rms {rms}");
}

#[test]
fn teach_in_copes_with_a_jittery_mouse_trace() {
    // Irregular sample times (a mouse reports when it moves) and ±2 mm of jitter.
    let params = CupParams::default();
    let mut rng = LabRng::new(11);
    let (mut times, mut positions) = (Vec::new(), Vec::new());
    let mut t = 0.0;
    while t < 1.5 {
        times.push(t + 3.0);
        let p = smooth_path(t);
        positions.push(Vec2::new(
            p.x + uniform(&mut rng, -0.002, 0.002),
            p.y + uniform(&mut rng, -0.002, 0.002),
        ));
        t += uniform(&mut rng, 0.008, 0.025);
    }
    let demo = Demonstration::new(times, positions);
    let prim = teach_in(&demo, 15, false, params.time_step).unwrap();
    let (rms, max) = rms_and_max_error(&params, &prim, smooth_path);
    assert!(rms < 0.004 && max < 0.015, "rms {rms} m, max {max} m");
}

#[test]
fn the_built_in_demonstration_is_fitted_closely() {
    use rl_lab::ball_in_cup::demonstration::SwingDemonstration;
    let demo = SwingDemonstration::default();
    let t = task();
    let (rms, max) = rms_and_max_error(t.params(), t.initial_primitive(), |time| demo.position(time));
    // K = 10 basis functions 0.18 s apart smooth the 0.22 s pull up a little.
    assert!(rms < 0.02 && max < 0.05, "rms {rms} m, max {max} m");
}

#[test]
fn a_primitive_converges_to_its_goal_whatever_its_weights() {
    let params = CupParams {
        duration: 6.0,
        ..CupParams::default()
    };
    let shape = PrimitiveShape {
        duration: 1.5,
        basis_count: 10,
        start: Vec2::new(0.1, -0.1),
        learn_goal: true,
    };
    let basis = PrimitiveBasis::for_rollout(shape, &params).unwrap();
    let mut rng = LabRng::new(5);
    for _ in 0..10 {
        let mut theta: Vec<f64> = (0..20).map(|_| uniform(&mut rng, -30.0, 30.0)).collect();
        let goal = Vec2::new(uniform(&mut rng, -0.3, 0.3), uniform(&mut rng, -0.3, 0.3));
        theta.extend([goal.x, goal.y]);
        let prim = MotorPrimitive::from_theta(shape, &theta, Vec2::ZERO).unwrap();
        let path = basis.hand_trajectory(&params, &prim, 1);
        // At 4τ = 6 s the forcing has faded (x = 10⁻⁸) and the critically damped system has settled.
        let end = *path.positions.last().unwrap();
        assert!((end - goal).norm() < 1e-3, "{end:?} vs {goal:?}");
        // The weights did move the hand on the way.
        let mid = path.positions[path.positions.len() / 8];
        assert!((mid - goal).norm() > 1e-3);
    }
}

#[test]
fn basis_functions_peak_at_evenly_spaced_times() {
    let t = task();
    let curves = t.basis_curves(1);
    let k = t.shape().basis_count;
    assert_eq!(curves.curves.len(), k);
    let tau = t.shape().duration;
    for (i, c) in curves.curves.iter().enumerate().take(k - 1) {
        let (arg, _) = c
            .iter()
            .enumerate()
            .fold((0, f64::MIN), |a, (j, &v)| if v > a.1 { (j, v) } else { a });
        let peak = curves.times[arg];
        let centre = i as f64 * tau / (k - 1) as f64;
        assert!(
            (peak - centre).abs() < 0.06,
            "basis {i}: peak at {peak} s, centre {centre} s"
        );
    }
}

#[test]
fn demonstrations_and_thetas_are_validated() {
    let p = Vec2::ZERO;
    let cases = [
        (Demonstration::new(vec![0.0], vec![p]), "at least 2"),
        (Demonstration::new(vec![0.0, 1.0], vec![p]), "as many positions"),
        (Demonstration::new(vec![0.0, 0.5, 0.5], vec![p, p, p]), "increase"),
        (Demonstration::new(vec![0.0, f64::NAN], vec![p, p]), "finite"),
        (Demonstration::new(vec![0.0, 0.05], vec![p, p]), "between 0.1 and 10"),
    ];
    for (demo, words) in cases {
        let e = teach_in(&demo, 10, false, 0.001).unwrap_err().to_string();
        assert!(e.contains(words), "{e}");
    }
    let good = Demonstration::new(vec![0.0, 1.0], vec![p, Vec2::new(0.1, 0.0)]);
    assert_eq!(teach_in(&good, 1, false, 0.001), Err(PrimitiveError::BasisCount(1)));
    let t = task();
    assert!(matches!(
        t.evaluate(&[0.0; 3]),
        Err(TaskError::Primitive(PrimitiveError::ThetaLength { .. }))
    ));
    let mut theta = t.initial_theta();
    theta[4] = f64::INFINITY;
    assert!(t.evaluate(&theta).is_err());
    assert_eq!(t.score(&theta).reward, 0.0);
}

// ----------------------------------------------------------------- reward

#[test]
fn the_reward_is_the_notes_formula_at_the_first_downward_crossing() {
    let t = task();
    let trace = t.simulate(&t.initial_theta(), 1).unwrap();
    let c = trace
        .trial
        .crossing
        .expect("the demonstration brings the ball over the rim");
    let alpha = t.reward().alpha;
    let want = (-alpha * (c.cup.x - c.ball.x).powi(2) - alpha * (c.cup.y - c.ball.y).powi(2)).exp();
    assert!((c.reward - want).abs() < 1e-12);
    assert_eq!(trace.trial.reward, c.reward);
    // The demonstration misses: it passes the rim line about 17 cm to the left.
    assert!(!c.caught && !trace.trial.caught);
    assert!((c.ball.x - c.cup.x + 0.17).abs() < 0.02, "{c:?}");
    assert!(c.reward > 0.01 && c.reward < 0.2);
    // t_c is the first sample at or below the rim line after one above it.
    let depth = t.params().cup_depth;
    let height = |i: usize| trace.ball[i].y - (trace.hand[i].y + depth);
    assert!((trace.times[c.step] - c.time).abs() < 1e-9);
    assert!(height(c.step) <= 0.0 && height(c.step - 1) > 0.0);
    assert!((0..c.step).all(|i| !(i > 0 && height(i - 1) > 0.0 && height(i) <= 0.0)));
    // At t_c the second term is at most one step's fall.
    assert!((c.cup.y - c.ball.y).abs() < 0.01);
    // `evaluate` stops at t_c with the same numbers.
    assert_eq!(t.evaluate(&t.initial_theta()).unwrap(), trace.trial);
    let f = c.formula();
    assert!(
        f.starts_with(&format!("r(t_c = {:.3} s) = exp(−100·((−0.", c.time)),
        "{f}"
    );
    assert!(f.ends_with(&format!(" = {:.4}", c.reward)), "{f}");
}

#[test]
fn the_reward_at_known_positions() {
    let r = CatchReward::default();
    let cup = Vec2::new(0.1, 0.45);
    assert_eq!(r.at(cup, cup), 1.0);
    for (dx, dy) in [(0.1, 0.0), (0.0, -0.05), (0.03, 0.04), (-0.2, 0.0)] {
        let ball = Vec2::new(cup.x + dx, cup.y + dy);
        let want = (-100.0 * (dx * dx + dy * dy)).exp();
        assert!((r.at(cup, ball) - want).abs() < 1e-14, "{dx} {dy}");
    }
    // α = 100 m⁻²: 10 cm off is e⁻¹.
    assert!((r.at(cup, Vec2::new(0.2, 0.45)) - (-1.0f64).exp()).abs() < 1e-14);
    // The shaping term is off by default and adds β exp(−α d²) when on.
    let t = task();
    let theta = t.initial_theta();
    let plain = t.evaluate(&theta).unwrap();
    let shaped = BallInCup::new(
        *t.params(),
        CatchReward {
            shaping: 0.5,
            ..CatchReward::default()
        },
        t.initial_primitive().clone(),
    )
    .unwrap()
    .evaluate(&theta)
    .unwrap();
    let bonus = 0.5 * (-100.0 * plain.closest * plain.closest).exp();
    assert!((shaped.reward - plain.reward - bonus).abs() < 1e-12);
}

// --------------------------------------------------------------- learners

#[test]
fn the_least_squares_gradient_equals_the_true_gradient_of_a_quadratic() {
    // J(θ) = c + bᵀθ + ½ θᵀAθ, at θ_i: ∇J = b + Aθ_i.
    let n = 6;
    let mut rng = LabRng::new(2);
    let a: Vec<Vec<f64>> = {
        let m: Vec<Vec<f64>> = (0..n)
            .map(|_| (0..n).map(|_| uniform(&mut rng, -1.0, 1.0)).collect())
            .collect();
        (0..n).map(|i| (0..n).map(|j| m[i][j] + m[j][i]).collect()).collect()
    };
    let b: Vec<f64> = (0..n).map(|_| uniform(&mut rng, -2.0, 2.0)).collect();
    let j = |t: &[f64]| {
        let quad: f64 = (0..n).map(|i| (0..n).map(|k| t[i] * a[i][k] * t[k]).sum::<f64>()).sum();
        3.0 + b.iter().zip(t).map(|(b, t)| b * t).sum::<f64>() + 0.5 * quad
    };
    let theta: Vec<f64> = (0..n).map(|_| uniform(&mut rng, -1.0, 1.0)).collect();
    let truth: Vec<f64> = (0..n)
        .map(|i| b[i] + (0..n).map(|k| a[i][k] * theta[k]).sum::<f64>())
        .collect();
    let dj = |deltas: &[Vec<f64>]| -> Vec<f64> {
        deltas
            .iter()
            .map(|d| j(&theta.iter().zip(d).map(|(t, d)| t + d).collect::<Vec<_>>()) - j(&theta))
            .collect()
    };
    // Mirrored perturbations ±Δθ_p: the quadratic term is even and drops out
    // of ΔΘᵀΔĴ, so the fit is the gradient exactly (to rounding).
    let half: Vec<Vec<f64>> = (0..n)
        .map(|_| (0..n).map(|_| uniform(&mut rng, -0.5, 0.5)).collect())
        .collect();
    let mirrored: Vec<Vec<f64>> = half
        .iter()
        .cloned()
        .chain(half.iter().map(|d| d.iter().map(|v| -v).collect()))
        .collect();
    let g = least_squares_gradient(&mirrored, &dj(&mirrored)).unwrap();
    for (g, t) in g.iter().zip(&truth) {
        assert!((g - t).abs() < 1e-9, "{g} vs {t}");
    }
    // One-sided perturbations of size σ: the error is O(σ) and shrinks with σ.
    let err = |sigma: f64, rng: &mut LabRng| {
        let deltas: Vec<Vec<f64>> = (0..3 * n)
            .map(|_| (0..n).map(|_| sigma * uniform(rng, -1.0, 1.0)).collect())
            .collect();
        let g = least_squares_gradient(&deltas, &dj(&deltas)).unwrap();
        g.iter().zip(&truth).map(|(g, t)| (g - t).powi(2)).sum::<f64>().sqrt()
    };
    let (coarse, fine) = (err(0.1, &mut rng), err(0.001, &mut rng));
    assert!(
        fine < 1e-2 && fine < coarse / 10.0,
        "σ = 0.1: {coarse}, σ = 0.001: {fine}"
    );
    // Fewer perturbations than parameters: ΔΘᵀΔΘ is singular.
    assert!(least_squares_gradient(&half[..n - 1], &dj(&half[..n - 1])).is_none());
}

fn rollout(index: usize, theta: Vec<f64>, reward: f64, t_c: f64) -> WeightedRollout {
    WeightedRollout {
        index,
        theta,
        reward,
        weight: t_c * reward,
    }
}

#[test]
fn the_power_update_equals_a_hand_computed_example() {
    // θ = (1, 1); rollouts θ_1 = (2, 1), J = 0.5, t_c = 1 s → q = 0.5;
    // θ_2 = (1, 3), J = 0.25, t_c = 1.2 s → q = 0.3; θ_3 with J = 0 has no say.
    // θ' = θ + (0.5·(1, 0) + 0.3·(0, 2) + 0·…) / 0.8 = (1.625, 1.75).
    let theta = vec![1.0, 1.0];
    let rollouts = [
        rollout(0, vec![2.0, 1.0], 0.5, 1.0),
        rollout(1, vec![1.0, 3.0], 0.25, 1.2),
        rollout(2, vec![9.0, -9.0], 0.0, 2.0),
    ];
    let new = power_update(&theta, &rollouts).unwrap();
    assert!(
        (new[0] - 1.625).abs() < 1e-15 && (new[1] - 1.75).abs() < 1e-15,
        "{new:?}"
    );
    // It is the q-weighted mean of the rollouts' θ: "reward-weighted imitation".
    assert_eq!(power_update(&[5.0, -5.0], &rollouts), Some(new));
    assert_eq!(power_update(&theta, &rollouts[2..]), None);

    // The search keeps the σ best rollouts so far and updates after each one.
    let mut s = PowerSearch::new(PowerSearchConfig { best_rollouts: 2 }, theta.clone(), vec![1.0, 1.0]).unwrap();
    s.observe(rollouts[2].clone());
    assert_eq!(s.theta(), &theta[..]);
    s.observe(rollouts[1].clone());
    assert_eq!(s.theta(), &[1.0, 3.0][..]);
    s.observe(rollouts[0].clone());
    assert_eq!(s.best().iter().map(|r| r.index).collect::<Vec<_>>(), vec![0, 1]);
    assert!((s.theta()[0] - 1.625).abs() < 1e-15 && (s.theta()[1] - 1.75).abs() < 1e-15);
}

#[test]
fn power_weights_each_rollout_by_t_c_times_its_return() {
    let mut run = PolicySearch::new(task(), SearchMethod::Power, SearchConfig::default(), 4).unwrap();
    run.train(30);
    let SearchState::Power(s) = run.state() else {
        panic!("a PoWER run")
    };
    assert_eq!(s.best().len(), 5);
    for b in s.best() {
        let r = &run.rollouts()[b.index];
        assert_eq!(b.theta, r.theta);
        let t_c = r.trial.crossing_time().unwrap_or(run.task().params().duration);
        assert_eq!(b.weight, t_c * r.trial.reward);
    }
    // The best so far, best first, and no rollout outside them is better.
    let worst_kept = s.best().last().unwrap().reward;
    let kept: Vec<usize> = s.best().iter().map(|b| b.index).collect();
    assert!(run
        .rollouts()
        .iter()
        .filter(|r| !kept.contains(&r.index))
        .all(|r| r.trial.reward <= worst_kept));
    assert_eq!(run.last_update_rollouts().len(), 5);
}

/// Rollouts to the first catch for `method` on seeds 0–9, within the default budget.
fn rollouts_to_first_catch(method: SearchMethod) -> Vec<Option<usize>> {
    let t = task();
    (0..10)
        .map(|seed| {
            let mut run = PolicySearch::new(t.clone(), method, SearchConfig::default(), seed).unwrap();
            let mut first = None;
            while run.rollouts().len() < ROLLOUT_BUDGET && first.is_none() {
                run.step_rollout();
                first = run.first_catch();
            }
            first
        })
        .collect()
}

/// The median with "no catch" counted as worse than any catch.
fn median(v: &[Option<usize>]) -> usize {
    let mut s: Vec<usize> = v.iter().map(|f| f.unwrap_or(usize::MAX)).collect();
    s.sort();
    s[s.len() / 2]
}

#[test]
fn power_catches_within_the_budget_and_needs_fewer_rollouts_than_finite_differences() {
    let power = rollouts_to_first_catch(SearchMethod::Power);
    let fd = rollouts_to_first_catch(SearchMethod::FiniteDifference);
    println!("rollouts to the first catch, seeds 0–9 (budget {ROLLOUT_BUDGET}):");
    println!("  PoWER:              {power:?}, median {}", median(&power));
    println!("  finite differences: {fd:?}, median {}", median(&fd));
    let caught = power.iter().filter(|f| f.is_some()).count();
    assert!(caught >= 8, "PoWER caught on {caught} of 10 seeds: {power:?}");
    assert!(
        median(&power) < median(&fd),
        "PoWER {power:?} vs finite differences {fd:?}"
    );
}

#[test]
fn a_catch_is_a_ball_inside_the_cup() {
    // The first catch of a PoWER run, replayed in full: the ball passes the
    // rim line between the walls and is still in the cup at the end.
    let mut run = PolicySearch::new(task(), SearchMethod::Power, SearchConfig::default(), 0).unwrap();
    run.train(60);
    let first = run.first_catch().expect("seed 0 catches within 60 rollouts");
    let r = &run.rollouts()[first];
    let p = *run.task().params();
    let c = r.trial.crossing.unwrap();
    assert!(c.caught && (c.ball.x - c.cup.x).abs() < p.cup_inner_radius);
    assert!(r.trial.reward >= (-100.0 * p.cup_inner_radius * p.cup_inner_radius).exp());
    let trace = run.task().simulate(&r.theta, 1).unwrap();
    let (hand, ball) = (*trace.hand.last().unwrap(), *trace.ball.last().unwrap());
    let rel = ball - hand;
    assert!(
        rel.x.abs() < p.cup_inner_radius && rel.y > 0.0 && rel.y < p.cup_depth,
        "{rel:?}"
    );
}

#[test]
fn the_same_seed_replays_the_same_run_whatever_the_chunks() {
    for method in SearchMethod::ALL {
        let mut a = PolicySearch::new(task(), method, SearchConfig::default(), 7).unwrap();
        let mut b = a.clone();
        a.train(50);
        let mut n = 0;
        while n < 50 {
            n += b.step_update(50 - n);
        }
        assert_eq!(a.returns(), b.returns(), "{}", method.name());
        assert_eq!(a.theta(), b.theta());
        assert_eq!(a.first_catch(), b.first_catch());
        assert_eq!(a.best(), b.best());
        let mut c = PolicySearch::new(task(), method, SearchConfig::default(), 8).unwrap();
        c.train(50);
        assert_ne!(a.returns(), c.returns(), "{}", method.name());
        // Rollout 0 is the demonstration itself.
        assert_eq!(a.rollouts()[0].theta, task().initial_theta());
    }
}

#[test]
fn updates_come_in_the_documented_sizes() {
    let t = task();
    let n = t.dimension();
    let mut fd = PolicySearch::new(t.clone(), SearchMethod::FiniteDifference, SearchConfig::default(), 1).unwrap();
    assert_eq!(fd.step_update(1000), 1 + n);
    assert_eq!(fd.last_update_rollouts().len(), 1 + n);
    assert_eq!(fd.step_update(1000), 1 + n);
    assert_eq!(fd.updates(), 2);
    let mut power = PolicySearch::new(t.clone(), SearchMethod::Power, SearchConfig::default(), 1).unwrap();
    assert_eq!(power.step_update(1000), 1);
    assert_eq!(power.updates(), 1);
    let mut reinforce = PolicySearch::new(t, SearchMethod::Reinforce, SearchConfig::default(), 1).unwrap();
    assert_eq!(reinforce.step_update(1000), 11);
    assert_eq!(reinforce.step_update(1000), 10);
    assert_eq!(reinforce.last_update_rollouts().len(), 10);
}

#[test]
fn search_settings_are_validated() {
    let t = task();
    let mut c = SearchConfig::default();
    c.finite_difference = FiniteDifferenceSearchConfig {
        perturbations: t.dimension() - 1,
        ..c.finite_difference
    };
    assert!(matches!(
        PolicySearch::new(t.clone(), SearchMethod::FiniteDifference, c, 0),
        Err(SearchError::Perturbations { .. })
    ));
    let c = SearchConfig {
        weight_exploration: 0.0,
        ..SearchConfig::default()
    };
    assert!(matches!(
        PolicySearch::new(t.clone(), SearchMethod::Power, c, 0),
        Err(SearchError::Exploration { .. })
    ));
    let mut c = SearchConfig::default();
    c.power.best_rollouts = 0;
    assert!(PolicySearch::new(t.clone(), SearchMethod::Power, c, 0).is_err());
    let mut c = SearchConfig::default();
    c.reinforce.batch = 1;
    assert!(PolicySearch::new(t.clone(), SearchMethod::Reinforce, c, 0).is_err());
    assert!(matches!(
        PolicySearch::from_theta(t, SearchMethod::Power, SearchConfig::default(), 0, vec![0.0; 3]),
        Err(SearchError::Theta { .. })
    ));
}

#[test]
fn the_parameter_file_is_checked() {
    let (t, theta) = TaskSetup::default().build().unwrap();
    assert_eq!(theta, task().initial_theta());
    assert_eq!(t.params(), task().params());
    let e = TaskSetup::from_json(r#"{"physics": {"strng_length": 0.4}}"#).unwrap_err();
    assert!(
        matches!(e, SetupError::Json(_)) && e.to_string().contains("strng_length"),
        "{e}"
    );
    let s = TaskSetup::from_json(r#"{"physics": {"string_length": -1}}"#).unwrap();
    assert!(s.build().unwrap_err().to_string().contains("string_length"));
    let s = TaskSetup::from_json(r#"{"theta": [1, 2, 3]}"#).unwrap();
    assert!(s.build().unwrap_err().to_string().contains("θ needs 20 numbers"));
    let demo = r#"{"times": [0, 0.5, 1.0], "positions": [{"x": 0, "y": 0}, {"x": 0.1, "y": 0}, {"x": 0, "y": 0}]}"#;
    let s = TaskSetup::from_json(&format!(
        r#"{{"demonstration": {demo}, "basis_count": 4, "learn_goal": true}}"#
    ))
    .unwrap();
    let (t, theta) = s.build().unwrap();
    assert_eq!(theta.len(), 10);
    assert_eq!(t.shape().duration, 1.0);
    let prim = serde_json::to_string(task().initial_primitive()).unwrap();
    let both = format!(r#"{{"demonstration": {demo}, "primitive": {prim}}}"#);
    assert_eq!(
        TaskSetup::from_json(&both).unwrap().build().unwrap_err(),
        SetupError::PrimitiveAndDemonstration
    );
    // A primitive written out and read back is the same task.
    let (t2, theta2) = TaskSetup::from_json(&format!(r#"{{"primitive": {prim}}}"#))
        .unwrap()
        .build()
        .unwrap();
    assert_eq!(theta2, task().initial_theta());
    assert_eq!(t2.evaluate(&theta2), task().evaluate(&theta2));
}

// ------------------------------------------------------------------- CLI

fn temp_file(name: &str, text: &str) -> std::path::PathBuf {
    let path = std::env::temp_dir().join(format!("rl-lab-ball-in-cup-{}-{name}", std::process::id()));
    std::fs::write(&path, text).unwrap();
    path
}

#[test]
fn cli_simulate_json() {
    let CliRun { code, out, err } = rl_lab(&["ball-in-cup", "simulate", "--format", "json"]);
    assert_eq!(code, 0, "{err}");
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert_eq!(v["caught"], false);
    // serde_json's default float parsing may be an ulp off: compare the printed text.
    let want = task().evaluate(&task().initial_theta()).unwrap();
    let printed = |x: f64| serde_json::to_string(&x).unwrap();
    assert!(out.contains(&format!("\"reward\":{},", printed(want.reward))), "{out}");
    assert!(out.contains(&format!("\"t_c\":{},", printed(want.crossing_time().unwrap()))));
    assert_eq!(v["times"].as_array().unwrap().len(), 201);
    assert_eq!(v["hand"][0], serde_json::json!([0.0, 0.0]));
    assert_eq!(v["ball"][0], serde_json::json!([0.0, -0.4]));
    assert_eq!(v["ball"].as_array().unwrap().len(), 201);
    assert!(v["crossing"]["cup"]["x"].is_f64());
    // A θ that never brings the ball up: t_c is null.
    let flat = temp_file("flat.json", &format!("{{\"theta\": {:?}}}", vec![0.0; 20]));
    let CliRun { code, out, err: _ } = rl_lab(&[
        "ball-in-cup",
        "simulate",
        "--params",
        flat.to_str().unwrap(),
        "--format",
        "json",
    ]);
    assert_eq!(code, 0);
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert!(v["t_c"].is_null() && v["reward"] == 0.0 && v["caught"] == false);
    let CliRun { code, out, err: _ } = rl_lab(&["ball-in-cup", "simulate"]);
    assert_eq!(code, 0);
    assert!(out.contains("r(t_c = ") && out.contains("missed"), "{out}");
}

#[test]
fn cli_train_json_is_deterministic_and_its_params_replay_the_best_rollout() {
    let args = [
        "ball-in-cup",
        "train",
        "--learner",
        "power",
        "--rollouts",
        "40",
        "--seed",
        "3",
        "--format",
        "json",
    ];
    let CliRun { code, out, err } = rl_lab(&args);
    assert_eq!(code, 0, "{err}");
    assert_eq!(rl_lab(&args).out, out);
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    let returns: Vec<f64> = v["returns"]
        .as_array()
        .unwrap()
        .iter()
        .map(|r| r.as_f64().unwrap())
        .collect();
    assert_eq!(returns.len(), 40);
    let best = v["best_return"].as_f64().unwrap();
    assert_eq!(best, returns.iter().cloned().fold(f64::MIN, f64::max));
    let first = v["first_catch"]
        .as_u64()
        .expect("PoWER catches within 40 rollouts on seed 3") as usize;
    assert!(first < 40);
    // The same run through the library.
    let mut run = PolicySearch::new(task(), SearchMethod::Power, SearchConfig::default(), 3).unwrap();
    run.train(40);
    // (compared as printed: serde_json's default float parsing may be an ulp off)
    assert!(out.contains(&format!(
        "\"returns\":{},",
        serde_json::to_string(&run.returns()).unwrap()
    )));
    assert_eq!(run.first_catch(), Some(first));
    // `params` is the best rollout's θ: simulating it gives the best return.
    let params = serde_json::to_string(&v["params"]).unwrap();
    let file = temp_file("best.json", &format!("{{\"theta\": {params}}}"));
    let CliRun { code, out, err: _ } = rl_lab(&[
        "ball-in-cup",
        "simulate",
        "--params",
        file.to_str().unwrap(),
        "--format",
        "json",
    ]);
    assert_eq!(code, 0);
    let sim: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert_eq!(sim["reward"].as_f64().unwrap(), best);
    // Finite differences too, and another seed gives another run.
    let fd = [
        "ball-in-cup",
        "train",
        "--learner",
        "finite-difference",
        "--rollouts",
        "30",
        "--format",
        "json",
    ];
    let CliRun { code, out: a, err: _ } = rl_lab(&fd);
    assert_eq!(code, 0);
    assert_eq!(rl_lab(&fd).out, a);
    let v: serde_json::Value = serde_json::from_str(&a).unwrap();
    assert_eq!(v["returns"].as_array().unwrap().len(), 30);
    assert_eq!(v["params"].as_array().unwrap().len(), 20);
    let CliRun {
        code: _,
        out: other,
        err: _,
    } = rl_lab(&[
        "ball-in-cup",
        "train",
        "--learner",
        "power",
        "--rollouts",
        "40",
        "--seed",
        "4",
        "--format",
        "json",
    ]);
    assert_ne!(other, rl_lab(&args).out);
    let CliRun {
        code,
        out: table,
        err: _,
    } = rl_lab(&["ball-in-cup", "train", "--learner", "reinforce", "--rollouts", "20"]);
    assert_eq!(code, 0);
    assert!(table.contains("best return"), "{table}");
}

#[test]
fn cli_errors_are_one_line_without_a_panic() {
    let bad_json = temp_file("bad.json", "{\"physics\": {\"gravity\": -1}}");
    let typo = temp_file("typo.json", "{\"phyiscs\": {}}");
    let cases: Vec<Vec<String>> = vec![
        vec!["simulate".into(), "--params".into(), "/nonexistent/params.json".into()],
        vec!["simulate".into(), "--params".into(), bad_json.to_str().unwrap().into()],
        vec!["simulate".into(), "--params".into(), typo.to_str().unwrap().into()],
        vec!["simulate".into(), "--stride".into(), "0".into()],
        vec![
            "train".into(),
            "--learner".into(),
            "power".into(),
            "--rollouts".into(),
            "0".into(),
        ],
    ];
    for case in cases {
        let mut args = vec!["ball-in-cup".to_string()];
        args.extend(case);
        let refs: Vec<&str> = args.iter().map(String::as_str).collect();
        let CliRun { code, out, err } = rl_lab(&refs);
        assert_eq!(code, 1, "{args:?}: {out} {err}");
        assert_eq!(err.trim().lines().count(), 1, "{args:?}: {err}");
        assert!(err.starts_with("rl-lab: error: ") && !err.contains("panicked"), "{err}");
    }
    let CliRun { code, out: _, err: _ } = rl_lab(&["ball-in-cup", "train"]);
    assert_eq!(code, 2);
    let CliRun { code, out: _, err: _ } = rl_lab(&["ball-in-cup", "train", "--learner", "magic"]);
    assert_eq!(code, 2);
}

/// The Policy search view with a swing dragged in (wider and slower than the
/// built-in one), a longer rollout, seed 5 and `steps` rollouts of PoWER and
/// finite differences: a run as a student makes it in the browser.
fn a_taught_view(steps: usize) -> rl_lab::ball_in_cup::lab::PolicySearchLab {
    use rl_lab::ball_in_cup::demonstration::SwingDemonstration;
    use rl_lab::ball_in_cup::fields::PsField;
    use rl_lab::ball_in_cup::lab::{PolicySearchLab, PolicySearchMsg};
    use rl_lab::lab::Lab;
    let mut lab = PolicySearchLab::new();
    let swing = SwingDemonstration {
        swing_amplitude: 0.23,
        duration: 1.7,
        ..SwingDemonstration::default()
    };
    lab.apply(
        PolicySearchMsg::DragStart {
            at: Vec2::ZERO,
            time_ms: 0.0,
        },
        0.0,
    );
    let mut ms = 0.0;
    while ms / 1000.0 < swing.duration {
        ms += 1000.0 / 60.0;
        let at = swing.position((ms / 1000.0).min(swing.duration));
        lab.apply(PolicySearchMsg::DragMove { at, time_ms: ms }, ms);
    }
    lab.apply(PolicySearchMsg::DragEnd { time_ms: ms }, ms);
    assert!(lab.taught, "{:?}", lab.notice);
    lab.apply(PolicySearchMsg::SetField(PsField::Duration, 2.4), 0.0);
    lab.apply(PolicySearchMsg::SetSeed(5), 0.0);
    assert!(lab.notice.is_none(), "{:?}", lab.notice);
    for _ in 0..steps {
        lab.apply(PolicySearchMsg::StepRollout, 0.0);
    }
    lab
}

#[test]
fn cli_train_replays_the_view_s_run_file_with_a_taught_demonstration() {
    let lab = a_taught_view(25);
    let file = temp_file("run.json", &lab.run_file().to_json());
    let path = file.to_str().unwrap();
    for method in [SearchMethod::Power, SearchMethod::FiniteDifference] {
        let args = [
            "ball-in-cup",
            "train",
            "--learner",
            method.name(),
            "--params",
            path,
            "--format",
            "json",
        ];
        let CliRun { code, out, err } = rl_lab(&args);
        assert_eq!(code, 0, "{err}");
        let page = lab.run(method).unwrap().search.returns();
        assert_eq!(page.len(), 25);
        // The page's returns, number for number (compared as printed).
        assert!(
            out.contains(&format!("\"returns\":{},", serde_json::to_string(&page).unwrap())),
            "{method:?}: {out}"
        );
        let v: serde_json::Value = serde_json::from_str(&out).unwrap();
        assert_eq!((v["seed"].as_u64(), v["rollouts"].as_u64()), (Some(5), Some(25)));
        // The flags win over the file.
        let more = rl_lab(&[&args[..], &["--rollouts", "30", "--seed", "6"]].concat());
        let v: serde_json::Value = serde_json::from_str(&more.out).unwrap();
        assert_eq!((v["seed"].as_u64(), v["rollouts"].as_u64()), (Some(6), Some(30)));
    }
    // The demonstration matters: the built-in one with the same seed is another run.
    let builtin = rl_lab(&[
        "ball-in-cup",
        "train",
        "--learner",
        "power",
        "--seed",
        "5",
        "--rollouts",
        "25",
        "--format",
        "json",
    ]);
    let page = lab.run(SearchMethod::Power).unwrap().search.returns();
    assert!(!builtin.out.contains(&serde_json::to_string(&page).unwrap()));
    // `simulate` runs the taught θ₀ on the file's toy: J(θ₀) and T as the page shows them.
    let CliRun { code, out, err } = rl_lab(&["ball-in-cup", "simulate", "--params", path, "--format", "json"]);
    assert_eq!(code, 0, "{err}");
    let printed = serde_json::to_string(&lab.start_return).unwrap();
    assert!(out.contains(&format!("\"reward\":{printed},")), "{out}");
    let sim: serde_json::Value = serde_json::from_str(&out).unwrap();
    let last = sim["times"].as_array().unwrap().last().unwrap().as_f64().unwrap();
    assert!((last - 2.4).abs() < 1e-9, "{last}");
    // A run file of a newer version is refused in one line.
    let newer = temp_file(
        "newer.json",
        &lab.run_file().to_json().replacen("\"version\": 1", "\"version\": 2", 1),
    );
    let CliRun { code, out: _, err } = rl_lab(&["ball-in-cup", "simulate", "--params", newer.to_str().unwrap()]);
    assert_eq!(code, 1);
    assert!(err.contains("the file is version 2 of the parameter format"), "{err}");
}
