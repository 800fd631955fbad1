//! The Demonstrations lab, replayed natively as the page drives it: the
//! same messages, frames with a fake clock.

use super::*;
use crate::demos::{generate, Generation, Trajectory};
use crate::gridworld::presets;
use crate::i18n::Lang;
use crate::irl::Progress;
use std::cell::Cell;

fn goal_pit() -> Rc<Gridworld> {
    Rc::new(presets::find("irl-goal-pit").unwrap().layout())
}

fn lab_on(grid: &Rc<Gridworld>) -> DemosLab {
    let mut lab = DemosLab::new();
    lab.apply(DemosMsg::Layout(grid.clone()), 0.0);
    lab
}

/// A clock that advances 1 ms each time it is read.
fn ticking() -> impl Fn() -> f64 {
    let t = Cell::new(0.0);
    move || {
        t.set(t.get() + 1.0);
        t.get()
    }
}

/// Runs frames until the lab is idle (at most `cap`); the frames run.
fn settle(lab: &mut DemosLab, clock: &dyn Fn() -> f64, cap: usize) -> usize {
    let mut frames = 0;
    let mut t = 0.0;
    while lab.busy() {
        t += 16.0;
        lab.frame(t, clock);
        frames += 1;
        assert!(frames < cap, "still busy after {cap} frames");
    }
    frames
}

/// What a student presses to walk from the left room of `irl-goal-pit`
/// to the goal door (2, 4): to row 2, then right — until the
/// demonstration is stored (the noise may push the agent about).
fn student_keys(lab: &mut DemosLab) {
    let before = lab.demonstrations().len();
    for _ in 0..100 {
        let at = lab.recording().map_or(lab.start(), |(_, at)| at);
        let key = if at.0 > 2 {
            Action::Up
        } else if at.0 < 2 {
            Action::Down
        } else {
            Action::Right
        };
        lab.apply(DemosMsg::Key(key), 0.0);
        if lab.demonstrations().len() > before {
            return;
        }
    }
    panic!("no demonstration was stored");
}

#[test]
fn recording_with_a_seed_replays() {
    let g = goal_pit();
    let record = |seed: u64| {
        let mut lab = lab_on(&g);
        lab.apply(DemosMsg::SetSeed(seed), 0.0);
        for start in [(4, 0), (0, 0), (3, 1)] {
            lab.apply(DemosMsg::SetStart(start), 0.0);
            student_keys(&mut lab);
        }
        lab.demonstrations().clone()
    };
    let d = record(7);
    assert_eq!(d.len(), 3, "three demonstrations stored");
    d.validate(&g).unwrap();
    assert!(
        d.trajectories.iter().all(|t| t.end == Some((2, 4))),
        "each reached the goal door"
    );
    assert_eq!(d, record(7), "the same seed and keys give the same demonstrations");
    // The lab's recorder is the core's: the same keys on a Recorder with the seed.
    let mut r = Recorder::new(&g, Execution::LayoutNoise, DEFAULT_STEP_CAP, 7).unwrap();
    for t in &d.trajectories {
        r.begin(t.steps[0].cell()).unwrap();
        for s in &t.steps {
            r.act(s.action).unwrap();
        }
    }
    assert_eq!(r.demonstrations(), &d);
    // Under noise some seed slips off the straight path (so the seed matters).
    let slipped = (0..10).any(|seed| record(seed) != record(seed + 1));
    assert!(slipped);
}

#[test]
fn noise_free_recording_and_clicking_a_path() {
    let g = goal_pit();
    let mut lab = lab_on(&g);
    lab.apply(DemosMsg::SetExecution(Execution::NoiseFree), 0.0);
    for key in [Action::Up, Action::Up, Action::Right, Action::Right, Action::Right] {
        lab.apply(DemosMsg::Key(key), 0.0);
    }
    assert_eq!(lab.recording().map(|(_, at)| at), Some((2, 3)));
    lab.apply(DemosMsg::Key(Action::Right), 0.0);
    let d = lab.demonstrations();
    assert_eq!(d.len(), 1);
    let cells: Vec<(usize, usize)> = d.trajectories[0].cells().collect();
    assert_eq!(cells, vec![(4, 0), (3, 0), (2, 0), (2, 1), (2, 2), (2, 3), (2, 4)]);
    assert!(lab
        .notice
        .as_ref()
        .unwrap()
        .text
        .render(Lang::En)
        .contains("reached the terminal"));
    // Click mode: a path cell by cell; a non-neighbour is refused with a message.
    lab.apply(DemosMsg::SetInput(InputMode::Click), 0.0);
    lab.apply(DemosMsg::ClickCell(g.index(0, 0)), 0.0);
    assert_eq!(lab.start(), (0, 0));
    lab.apply(DemosMsg::ClickCell(g.index(0, 1)), 0.0);
    lab.apply(DemosMsg::ClickCell(g.index(2, 1)), 0.0);
    assert!(lab.notice.as_ref().is_some_and(|n| n.is_error()));
    lab.apply(DemosMsg::ClickCell(g.index(1, 1)), 0.0);
    lab.apply(DemosMsg::EndPath, 0.0);
    assert_eq!(lab.demonstrations().len(), 2);
    assert_eq!(lab.demonstrations().trajectories[1].end, Some((1, 1)));
    // The counts and the clone follow.
    assert_eq!(lab.counts().visits[g.index(2, 4)], 1);
    let bc = lab.clone_policy().unwrap();
    assert_eq!(bc.action(g.index(0, 0)), Some(Action::Right));
    assert_eq!(bc.action(g.index(1, 6)), None, "the right room was never shown");
}

#[test]
fn generate_is_the_core_generator_with_the_same_settings() {
    let g = goal_pit();
    let mut lab = lab_on(&g);
    lab.apply(DemosMsg::SetStarts("4,0; 0,3".into()), 0.0);
    lab.apply(DemosMsg::SetEpsilon(0.2), 0.0);
    lab.apply(DemosMsg::SetEpisodes(3), 0.0);
    lab.apply(DemosMsg::SetGenerateSeed(11), 0.0);
    lab.apply(DemosMsg::Generate, 0.0);
    let mut config = Generation::optimal(vec![(4, 0), (0, 3)]);
    config.epsilon = 0.2;
    config.episodes_per_start = 3;
    config.seed = 11;
    let want = generate(&g, &config).unwrap();
    assert_eq!(lab.demonstrations(), &want);
    assert_eq!(lab.generate.seed, 12, "the next batch gets the next seed");
    // A second batch is added to the first.
    lab.apply(DemosMsg::Generate, 0.0);
    assert_eq!(lab.demonstrations().len(), 12);
    config.seed = 12;
    assert_eq!(
        lab.demonstrations().trajectories[6..],
        generate(&g, &config).unwrap().trajectories[..]
    );
    // The lecturer's arrows: refused until the Plan view has them, then followed.
    lab.apply(DemosMsg::SetExpert(ExpertChoice::Lecturer), 0.0);
    lab.apply(DemosMsg::Generate, 0.0);
    assert!(lab.notice.as_ref().unwrap().is_error());
    assert_eq!(lab.demonstrations().len(), 12);
    let arrows: Vec<Option<Action>> = g.cells().iter().map(|c| c.is_open().then_some(Action::Right)).collect();
    lab.apply(DemosMsg::LecturerArrows(Some(Rc::new(arrows))), 0.0);
    lab.apply(DemosMsg::SetEpsilon(0.0), 0.0);
    lab.apply(DemosMsg::SetExecution(Execution::NoiseFree), 0.0);
    lab.apply(DemosMsg::SetStarts("2,0".into()), 0.0);
    lab.apply(DemosMsg::SetEpisodes(1), 0.0);
    lab.apply(DemosMsg::Generate, 0.0);
    let last = lab.demonstrations().trajectories.last().unwrap();
    assert!(last.steps.iter().all(|s| s.action == Action::Right));
    assert_eq!(last.end, Some((2, 4)));
}

#[test]
fn an_irl_run_in_frames_equals_run_to_convergence() {
    let g = goal_pit();
    for method in IrlMethod::ALL {
        let mut lab = lab_on(&g);
        lab.apply(DemosMsg::SetStarts("4,0; 0,0; 3,3".into()), 0.0);
        lab.apply(DemosMsg::SetEpisodes(4), 0.0);
        lab.apply(DemosMsg::Generate, 0.0);
        lab.apply(DemosMsg::SetMethod(method), 0.0);
        lab.apply(DemosMsg::IrlRun, 100.0);
        let clock = ticking();
        let frames = settle(&mut lab, &clock, 100_000);
        let mut direct = IrlRun::new(&g, lab.demonstrations(), &IrlConfig::new(method)).unwrap();
        let progress = direct.run_to_convergence();
        let run = lab.irl().unwrap();
        assert_eq!(run.progress(), progress, "{method:?}");
        assert_eq!(run.history(), direct.history(), "{method:?}: the same iterations");
        assert_eq!(
            run.reward(),
            direct.reward(),
            "{method:?}: the same reward, bit for bit"
        );
        if method == IrlMethod::MaxEnt {
            // The 1 ms clock and the 10 ms budget: several frames.
            assert!(frames > 1, "{frames} frames");
        }
        let summary = lab.last_run.unwrap();
        assert_eq!(summary.iterations, direct.iterations());
        // The plan is value iteration's on the inferred reward, compared at the start.
        let want = plan(&g, &direct.reward(), direct.horizon()).unwrap();
        assert_eq!(lab.planned().unwrap().policy, want.policy);
        let c = compare(&g, &want.policy, lab.start()).unwrap();
        assert_eq!(lab.comparison(), Some(&c));
        assert!(lab.value_status().unwrap().render(Lang::En).contains("U*"));
    }
}

#[test]
fn stepping_irl_one_iteration_at_a_time() {
    let g = goal_pit();
    let mut lab = lab_on(&g);
    lab.apply(DemosMsg::IrlStep, 0.0);
    assert!(lab.notice.as_ref().unwrap().is_error(), "no demonstrations yet");
    assert!(lab.idle());
    lab.apply(DemosMsg::Generate, 0.0);
    let mut direct = IrlRun::new(&g, lab.demonstrations(), &IrlConfig::new(IrlMethod::MaxEnt)).unwrap();
    for k in 1..=3 {
        lab.apply(DemosMsg::IrlStep, 0.0);
        settle(&mut lab, &ticking(), 10);
        direct.step();
        let run = lab.irl().unwrap();
        assert_eq!(run.iterations(), k);
        assert_eq!(run.learner_visitation(), direct.learner_visitation());
        assert_eq!(run.visitation_difference(), direct.visitation_difference());
        assert!(lab.iteration_ms.unwrap() > 0.0);
        assert!(lab.planned().is_some());
    }
    let status = lab.irl_status().render(Lang::En);
    assert!(status.contains("iteration 3"), "{status}");
    // New demonstrations start inverse RL over.
    lab.apply(DemosMsg::SetStart((0, 0)), 0.0);
    lab.apply(DemosMsg::Key(Action::Right), 0.0);
    lab.apply(DemosMsg::EndPath, 0.0);
    assert!(lab.irl().is_none() && lab.planned().is_none());
}

#[test]
fn inverse_rl_finds_the_goal_where_the_clone_was_never_shown() {
    // The issue's picture: a student demonstrates a few paths from the left
    // room; BC knows nothing in the right room, π̂ reaches the goal from it.
    let g = goal_pit();
    let mut lab = lab_on(&g);
    lab.apply(DemosMsg::SetSeed(3), 0.0);
    for start in [(4, 0), (0, 0), (0, 3), (3, 1)] {
        lab.apply(DemosMsg::SetStart(start), 0.0);
        student_keys(&mut lab);
    }
    assert_eq!(lab.demonstrations().len(), 4);
    lab.apply(DemosMsg::IrlRun, 0.0);
    settle(&mut lab, &ticking(), 100_000);
    assert_eq!(lab.irl().unwrap().progress(), Progress::Converged);
    let shown = lab.reward_shown().unwrap();
    let goal = g.index(2, 4);
    assert_eq!(shown[goal], Some(1.0), "the inferred reward is highest at the goal");
    let bc = lab.clone_policy().unwrap();
    let policy = &lab.planned().unwrap().policy;
    for s in 0..g.cells().len() {
        let (r, c) = g.position(s);
        if c > 4 && g.cells()[s].is_open() {
            assert_eq!(bc.action(s), None);
            let walk = walk_policy(&g, policy, (r, c), 100, Execution::NoiseFree, 0).unwrap();
            assert_eq!(walk.end, CloneEnd::Terminal { at: (2, 4) }, "π̂ from ({r}, {c})");
        }
    }
    // Run the clone from the right room: lost at once; π̂ reaches the goal.
    lab.apply(DemosMsg::SetStart((3, 7)), 0.0);
    lab.apply(DemosMsg::Walk, 1000.0);
    lab.frame(1000.0, &|| 0.0);
    let w = lab.walks.clone().unwrap();
    assert_eq!(w.clone.end, CloneEnd::Unseen { at: (3, 7), steps: 0 });
    assert!(matches!(
        w.planned.as_ref().unwrap().end,
        CloneEnd::Terminal { at: (2, 4) }
    ));
    assert_eq!(w.shown, 0, "the start first");
    let mut t = 1000.0;
    while lab.busy() {
        t += 1000.0 / lab.speed;
        lab.frame(t, &|| 0.0);
    }
    assert!(lab.walks.as_ref().unwrap().finished());
    assert!(lab
        .walk_status(false)
        .unwrap()
        .render(Lang::En)
        .contains("no demonstration here"));
    assert!(lab.walk_status(true).unwrap().render(Lang::En).contains("reached"));
}

#[test]
fn the_clone_gets_lost_when_the_noise_pushes_it_off_the_path() {
    let g = goal_pit();
    let mut lab = lab_on(&g);
    lab.apply(DemosMsg::SetExecution(Execution::NoiseFree), 0.0);
    lab.apply(DemosMsg::Generate, 0.0);
    lab.apply(DemosMsg::SetExecution(Execution::LayoutNoise), 0.0);
    let mut lost = 0;
    for _ in 0..20 {
        lab.apply(DemosMsg::Walk, 0.0);
        if matches!(lab.walks.as_ref().unwrap().clone.end, CloneEnd::Unseen { .. }) {
            lost += 1;
        }
        lab.apply(DemosMsg::StopWalk, 0.0);
    }
    assert!(lost >= 5, "{lost} of 20 noisy runs of the clone got lost");
    // Each run has its own seed (the seed plus the run number).
    assert_eq!(lab.walks.as_ref().unwrap().seed, 19);
}

#[test]
fn the_share_extra_round_trips() {
    let g = goal_pit();
    let mut lab = lab_on(&g);
    lab.apply(DemosMsg::SetStarts("4,0; 1,1".into()), 0.0);
    lab.apply(DemosMsg::SetEpsilon(0.3), 0.0);
    lab.apply(DemosMsg::Generate, 0.0);
    lab.apply(DemosMsg::Key(Action::Up), 0.0);
    lab.apply(DemosMsg::EndPath, 0.0);
    lab.apply(DemosMsg::MakeLink, 0.0);
    let fragment = lab.share_link.clone().unwrap();
    assert_eq!(fragment, lab.fragment().unwrap());
    assert_eq!(crate::share::extra(&fragment, "tab").as_deref(), Some("demos"));
    // A fresh page: the Plan view reads the layout, this view the demonstrations.
    let opened = Rc::new(crate::share::decode(&format!("#{fragment}")).unwrap());
    assert_eq!(*opened, *g);
    let mut fresh = DemosLab::from_fragment(&format!("#{fragment}"));
    fresh.apply(DemosMsg::Layout(opened), 0.0);
    assert_eq!(fresh.demonstrations(), lab.demonstrations());
    assert!(!fresh.notice.as_ref().unwrap().is_error());
    // And the Plan view opens the same link on its layout.
    let plan = crate::plan::PlanLab::from_fragment(&fragment, || 0.0);
    assert_eq!(**plan.grid(), *g);
    // A link cut inside its demonstrations opens none of them, and says so.
    let at = fragment.find(";demos=").unwrap() + 12;
    let mut cut = DemosLab::from_fragment(&format!("#{}", &fragment[..at]));
    cut.apply(DemosMsg::Layout(g.clone()), 0.0);
    assert!(cut.demonstrations().is_empty());
    let notice = cut.notice.as_ref().expect("the damage is said").text.render(Lang::En);
    assert!(notice.contains("damaged"), "{notice}");
}

#[test]
fn bad_input_gives_a_message_and_loses_nothing() {
    let g = goal_pit();
    let mut lab = lab_on(&g);
    lab.apply(DemosMsg::Generate, 0.0);
    let before = lab.demonstrations().clone();
    assert_eq!(before.len(), 5);
    let error = |lab: &DemosLab| {
        let n = lab.notice.as_ref().expect("a message");
        assert!(n.is_error());
        n.text.render(Lang::En)
    };
    // A file whose second trajectory walks into a wall: located, nothing lost.
    let bad = r#"{"demonstrations": [[{"row": 4, "col": 0, "action": "up"}, {"row": 3, "col": 0}],
        [{"row": 2, "col": 3, "action": "down"}, {"row": 3, "col": 3, "action": "right"}, {"row": 3, "col": 4}]]}"#;
    lab.apply(
        DemosMsg::Load {
            name: "bad.json".into(),
            text: bad.into(),
        },
        0.0,
    );
    let text = error(&lab);
    assert!(
        text.contains("bad.json") && text.contains("trajectory 2, step 3"),
        "{text}"
    );
    assert_eq!(lab.demonstrations(), &before);
    lab.apply(
        DemosMsg::Load {
            name: "x.json".into(),
            text: "{\"demonstrations\": [".into(),
        },
        0.0,
    );
    assert!(error(&lab).contains("line 1"));
    assert_eq!(lab.demonstrations(), &before);
    // Typed start cells that are not cells, or not open.
    let starts = lab.generate.starts.clone();
    lab.apply(DemosMsg::SetStarts("4;0".into()), 0.0);
    assert!(error(&lab).contains("4;0") || error(&lab).contains("\u{201c}4\u{201d}"));
    lab.apply(DemosMsg::SetStarts("1,2".into()), 0.0);
    assert!(error(&lab).contains("wall"));
    lab.apply(DemosMsg::SetStarts("9,9".into()), 0.0);
    assert!(error(&lab).contains("outside"));
    assert_eq!(lab.generate.starts, starts);
    // A click on a wall or a terminal does not move the start.
    lab.apply(DemosMsg::MoveStart(g.index(0, 4)), 0.0);
    assert!(error(&lab).contains("wall"));
    lab.apply(DemosMsg::MoveStart(g.index(2, 4)), 0.0);
    assert!(error(&lab).contains("terminal"));
    assert_eq!(lab.start(), (4, 0));
    // A damaged link: a message, and the view opens without demonstrations.
    let mut linked = DemosLab::from_fragment("#v1:x;demos=4.0-UXR");
    assert!(error(&linked).contains("character 6"));
    linked.apply(DemosMsg::Layout(g.clone()), 0.0);
    assert!(linked.demonstrations().is_empty());
    // A link whose demonstrations do not fit its layout.
    let mut linked = DemosLab::from_fragment("#v1:x;demos=4.0-RRRRR");
    linked.apply(DemosMsg::Layout(g.clone()), 0.0);
    assert!(error(&linked).contains("wall"), "{}", error(&linked));
    // A new layout the demonstrations do not fit waits; they are kept.
    let aima = Rc::new(presets::find("aima-4x3").unwrap().layout());
    lab.apply(DemosMsg::Layout(aima.clone()), 0.0);
    assert!(error(&lab).contains("do not fit"));
    assert_eq!(lab.pending_layout(), Some(&aima));
    assert_eq!(**lab.grid().unwrap(), *g);
    assert_eq!(lab.demonstrations(), &before);
    lab.apply(DemosMsg::UseNewLayout, 0.0);
    assert_eq!(**lab.grid().unwrap(), *aima);
    assert!(lab.demonstrations().is_empty());
    // A new layout they do fit (only γ changed) keeps them.
    let mut lab = lab_on(&g);
    lab.apply(DemosMsg::Generate, 0.0);
    let mut params = *g.params();
    params.discount = 0.95;
    lab.apply(DemosMsg::Layout(Rc::new(g.with_params(params).unwrap())), 0.0);
    assert_eq!(lab.demonstrations(), &before);
    assert!(!lab.notice.as_ref().unwrap().is_error());
}

#[test]
fn every_text_the_lab_makes_is_in_the_catalogue() {
    // The ids the lab uses render to something other than themselves.
    let g = goal_pit();
    let mut lab = lab_on(&g);
    let check = |t: &Text| {
        for lang in Lang::ALL {
            let s = t.render(lang);
            assert!(!s.starts_with("demos-"), "{s} is not in the {} catalogue", lang.code());
        }
    };
    check(&lab.summary());
    check(&lab.record_status());
    check(&lab.irl_status());
    check(&lab.value_status().unwrap());
    lab.apply(DemosMsg::Generate, 0.0);
    check(&lab.notice.clone().unwrap().text);
    lab.apply(DemosMsg::Walk, 0.0);
    check(&lab.walk_status(false).unwrap());
    lab.apply(DemosMsg::IrlStep, 0.0);
    lab.frame(0.0, &ticking());
    check(&lab.irl_status());
    for e in [ExpertChoice::Optimal, ExpertChoice::Lecturer, ExpertChoice::Random] {
        check(&Text::new(e.label()));
    }
    for m in IrlMethod::ALL {
        check(&Text::new(method_label(m)));
    }
    for f in FeatureSet::ALL {
        check(&Text::new(features_label(f)));
    }
    let t = Trajectory::default();
    assert!(t.steps.is_empty());
}

#[test]
fn another_grid_starts_from_its_own_start_the_same_grid_keeps_the_chosen_one() {
    let aima = Rc::new(presets::find("aima-4x3").unwrap().layout());
    let mut lab = lab_on(&aima);
    assert_eq!(lab.start(), (2, 0));
    // (2, 0) is open on the goal-and-pit grid too, but that grid's start is (4, 0).
    lab.apply(DemosMsg::Layout(goal_pit()), 0.0);
    assert_eq!(lab.start(), (4, 0));
    assert_eq!(lab.generate.starts, vec![(4, 0)]);
    lab.apply(DemosMsg::SetStart((0, 1)), 0.0);
    lab.apply(DemosMsg::AddStart, 0.0);
    // Only the noise changed: the chosen start cells stay.
    let g = goal_pit();
    let mut params = *g.params();
    params.noise = 0.1;
    lab.apply(DemosMsg::Layout(Rc::new(g.with_params(params).unwrap())), 0.0);
    assert_eq!(lab.start(), (0, 1));
    assert_eq!(lab.generate.starts, vec![(4, 0), (0, 1)]);
}

#[test]
fn the_fast_comparison_agrees_with_the_exact_one() {
    // A 30 × 30 grid (the benchmark's): above MAX_EXACT_COMPARISON open cells.
    let n = 30;
    let cells = (0..n * n)
        .map(|i| {
            let (r, c) = (i / n, i % n);
            if (r, c) == (0, n - 1) {
                crate::gridworld::Cell::Terminal(1.0)
            } else if (r, c) == (1, n - 1) {
                crate::gridworld::Cell::Terminal(-1.0)
            } else if i % 7 == 3 && r > 1 {
                crate::gridworld::Cell::Wall
            } else {
                crate::gridworld::Cell::Open
            }
        })
        .collect();
    let params = crate::gridworld::Params {
        living_reward: -0.04,
        ..crate::gridworld::Params::default()
    };
    let g = Rc::new(Gridworld::new("30x30".to_string(), n, n, cells, params).unwrap());
    let lab = lab_on(&g);
    let policy: Vec<Option<Action>> = lab
        .optimal()
        .action
        .iter()
        .enumerate()
        .map(|(s, a)| a.filter(|_| g.cells()[s].is_open()).map(Action::from_index))
        .collect();
    for start in [(29, 0), (5, 5), (2, 28)] {
        let exact = compare(&g, &policy, start).unwrap();
        let fast = compare_at(&g, &policy, start, lab.true_utility()).unwrap();
        assert_eq!(fast.optimal, lab.true_utility()[g.index(start.0, start.1)]);
        assert!((fast.optimal - exact.optimal).abs() < 1e-8, "{fast:?} {exact:?}");
        assert!(
            (fast.value.unwrap() - exact.value.unwrap()).abs() < 1e-8,
            "{fast:?} {exact:?}"
        );
    }
    // A policy that only goes left (into the walls and the edge): below U* (γ < 1: still a value).
    let stuck: Vec<Option<Action>> = g.cells().iter().map(|c| c.is_open().then_some(Action::Left)).collect();
    let fast = compare_at(&g, &stuck, (5, 5), lab.true_utility()).unwrap();
    assert!(fast.value.unwrap() < fast.optimal);
}

#[test]
fn a_link_opened_in_the_running_page_brings_its_demonstrations_with_its_layout() {
    let g = goal_pit();
    let mut source = lab_on(&g);
    source.apply(DemosMsg::Generate, 0.0);
    let fragment = source.fragment().unwrap();
    // A page on AIMA's grid with demonstrations of its own.
    let aima = Rc::new(presets::find("aima-4x3").unwrap().layout());
    let mut lab = lab_on(&aima);
    lab.apply(DemosMsg::Key(Action::Up), 0.0);
    lab.apply(DemosMsg::EndPath, 0.0);
    lab.apply(DemosMsg::OpenLink(format!("#{fragment}")), 0.0);
    assert_eq!(
        lab.demonstrations().len(),
        1,
        "nothing changes before the link's layout arrives"
    );
    lab.apply(DemosMsg::Layout(Rc::new(crate::share::decode(&fragment).unwrap())), 0.0);
    assert_eq!(lab.demonstrations(), source.demonstrations());
    assert!(lab.pending_layout().is_none());
    assert!(!lab.notice.as_ref().unwrap().is_error());
    // The same layout again with another link: applied at once with it.
    let mut other = lab_on(&g);
    other.apply(DemosMsg::SetGenerateSeed(4), 0.0);
    other.apply(DemosMsg::Generate, 0.0);
    lab.apply(DemosMsg::OpenLink(other.fragment().unwrap()), 0.0);
    lab.apply(DemosMsg::Layout(g.clone()), 0.0);
    assert_eq!(lab.demonstrations(), other.demonstrations());
    // A damaged one says so and keeps what there is.
    lab.apply(DemosMsg::OpenLink("#v1:x;demos=4.0-Q".into()), 0.0);
    assert!(lab.notice.as_ref().unwrap().is_error());
    lab.apply(DemosMsg::Layout(g.clone()), 0.0);
    assert_eq!(lab.demonstrations(), other.demonstrations());
    // So does one whose demonstrations do not fit its layout (AIMA's here):
    // the layout change goes on as any other, nothing is lost.
    lab.apply(DemosMsg::OpenLink(format!("#{fragment}")), 0.0);
    lab.apply(DemosMsg::Layout(aima.clone()), 0.0);
    let n = lab.notice.as_ref().unwrap();
    assert!(n.is_error() && n.text.render(Lang::En).contains("link"), "{:?}", n);
    assert_eq!(lab.demonstrations(), other.demonstrations());
    assert_eq!(lab.pending_layout(), Some(&aima));
}

#[test]
fn a_u_star_that_did_not_converge_is_said_to_be_none() {
    // AIMA 4 x 3 with γ = 1 and living reward +0.5: staying forever pays, so
    // value iteration never converges (the sweep cap stops it at U ≈ 5·10⁴).
    let base = presets::find("aima-4x3").unwrap().layout();
    let params = crate::gridworld::Params {
        discount: 1.0,
        living_reward: 0.5,
        ..*base.params()
    };
    let paying = Rc::new(base.with_params(params).unwrap());
    let lab = lab_on(&paying);
    let status = lab.value_status().unwrap().render(Lang::En);
    assert!(!status.contains("U* ="), "no U* is claimed: {status}");
    assert!(
        status.contains("did not converge") || status.contains("without bound"),
        "{status}"
    );
    // The layout's own parameters converge, and U* is given.
    let lab = lab_on(&Rc::new(base));
    let status = lab.value_status().unwrap().render(Lang::En);
    assert!(status.contains("U* = "), "{status}");
}
