//! The Deep RL lab replayed natively, exactly as the page drives it: messages
//! at page times, frames with a fake clock.

use super::*;
use crate::deep::reinforce_nn::ReinforceNnConfig;
use crate::deep::settings::{DeepField, DeepMethod, DeepToggle, TaskKind};
use crate::deep::Architecture;
use crate::deep::CartPoleTask;
use crate::gridworld::presets;
use crate::i18n::Lang;
use std::cell::Cell;

/// A clock that advances `step` ms each time it is read.
fn ticking(step: f64) -> impl Fn() -> f64 {
    let t = Cell::new(0.0);
    move || {
        t.set(t.get() + step);
        t.get()
    }
}

/// Runs frames 16 ms apart (reading `clock` for the budget) while the lab is
/// training; returns the frames run.
fn train_to_end(lab: &mut DeepLab, clock: &dyn Fn() -> f64) -> usize {
    let mut frames = 0;
    let mut now = 0.0;
    while lab.training() {
        now += 16.0;
        lab.frame(now, clock);
        frames += 1;
        assert!(frames < 200_000, "training never ends");
    }
    frames
}

/// A small Catch DQN (fast in a debug build).
fn catch_lab(limit: usize) -> DeepLab {
    let mut lab = DeepLab::new();
    lab.apply(DeepMsg::SetTask(TaskKind::Catch), 0.0);
    lab.apply(DeepMsg::Set(DeepField::HiddenUnits, 16.0), 0.0);
    lab.apply(DeepMsg::Set(DeepField::LearningStarts, 50.0), 0.0);
    lab.apply(DeepMsg::SetLimit(limit), 0.0);
    lab.apply(DeepMsg::SetSeed(7), 0.0);
    assert_eq!(lab.notice, None);
    lab
}

/// The check of the protocol, played directly: the mean of the first 10
/// evaluation episodes, and of all 100 when those reach the goal.
fn direct_check(scores: impl Fn(usize) -> Vec<f64>, goal: f64) -> (usize, f64) {
    let quick = scores(QUICK_EVAL);
    let mean = |v: &[f64]| v.iter().sum::<f64>() / v.len() as f64;
    if mean(&quick) < goal {
        return (QUICK_EVAL, mean(&quick));
    }
    (EVAL_EPISODES, mean(&scores(EVAL_EPISODES)))
}

#[test]
fn training_in_frames_is_the_cores_run_of_the_same_seed() {
    let mut lab = catch_lab(40);
    lab.apply(DeepMsg::Train, 0.0);
    let frames = train_to_end(&mut lab, &ticking(1.0));
    assert!(frames > 3, "the run took several frames: {frames}");
    let run = lab.run.as_ref().unwrap();
    assert_eq!(run.status, RunStatus::OutOfEpisodes);
    assert_eq!(run.episodes(), 40);

    // The same config trained directly, 10 episodes at a time, as the CLI does.
    let config = DqnConfig {
        seed: 7,
        learning_starts: 50,
        network: Architecture {
            hidden: vec![16],
            ..DqnConfig::catch().network
        },
        ..DqnConfig::catch()
    };
    let mut dqn = Dqn::new(Task::Catch(Catch::new()), config).unwrap();
    // The network kept is the best check's (or the last one's): trained
    // directly to that episode, the same weights.
    let kept_at = run.returned.map_or(40, |r| r.episode);
    let mut kept = None;
    for chunk in 1..=4 {
        dqn.train_episodes(10);
        if chunk * 10 == kept_at {
            kept = Some(dqn.network().clone());
        }
    }
    let mine = run.agent.dqn().unwrap();
    assert_eq!(mine.episodes(), dqn.episodes());
    assert!(
        Some(mine.network()) == kept.as_ref(),
        "the same weights as the direct run at episode {kept_at}"
    );
    assert!(mine.replay() == dqn.replay());
    let status = lab.status().render(Lang::En);
    match run.returned {
        Some(r) => assert!(status.contains(&format!("from episode {}", r.episode)), "{status}"),
        None => assert!(!status.contains("from episode"), "{status}"),
    }
    // The last check is the protocol's, played on the evaluation starts.
    let catch_rate = |n: usize| -> Vec<f64> {
        let mut rng = LabRng::new(7 ^ EVALUATION_SEED_SALT);
        dqn.evaluate(n, &mut rng, 10)
            .iter()
            .map(|e| f64::from(u8::from(e.return_ > 0.0)))
            .collect()
    };
    let (evaluated, score) = direct_check(catch_rate, CATCH_GOAL);
    let check = run.last_check.unwrap();
    assert_eq!((check.episode, check.evaluated, check.score), (40, evaluated, score));
    assert_eq!(check.passed, score >= CATCH_GOAL && evaluated == EVAL_EPISODES);
}

#[test]
fn the_cartpole_run_is_the_command_lines_and_checks_every_ten_episodes() {
    let mut lab = DeepLab::new();
    lab.apply(DeepMsg::Set(DeepField::HiddenUnits, 8.0), 0.0);
    lab.apply(DeepMsg::Set(DeepField::LearningStarts, 100.0), 0.0);
    lab.apply(DeepMsg::SetLimit(20), 0.0);
    lab.apply(DeepMsg::SetSeed(3), 0.0);
    lab.apply(DeepMsg::Train, 0.0);
    // Watch the checks as they happen: one at 10 episodes and one at 20.
    let clock = ticking(1.0);
    let mut now = 0.0;
    let mut checked_at = Vec::new();
    while lab.training() {
        now += 16.0;
        lab.frame(now, &clock);
        let c = lab.run.as_ref().unwrap().last_check.map(|c| c.episode);
        if let Some(e) = c.filter(|e| checked_at.last() != Some(e)) {
            checked_at.push(e);
        }
    }
    assert_eq!(checked_at, vec![10, 20]);
    // `rl-lab cartpole train --learner dqn` with the same config: the same weights.
    let config = DqnConfig {
        seed: 3,
        learning_starts: 100,
        network: Architecture {
            hidden: vec![8],
            ..DqnConfig::cartpole().network
        },
        ..DqnConfig::cartpole()
    };
    let mut dqn = Dqn::new(CartPoleTask::new(Params::default()).unwrap(), config).unwrap();
    dqn.train_episodes(20);
    let run = lab.run.as_ref().unwrap();
    assert!(run.agent.network() == dqn.network());
    let lengths = |n: usize| -> Vec<f64> {
        let mut rng = LabRng::new(3 ^ EVALUATION_SEED_SALT);
        dqn.evaluate(n, &mut rng, 500).iter().map(|e| e.length as f64).collect()
    };
    let (evaluated, mean) = direct_check(lengths, BALANCED_MEAN_LENGTH);
    let check = run.last_check.unwrap();
    assert_eq!((check.evaluated, check.score), (evaluated, mean));
    assert!(!check.passed, "an 8-unit network does not balance after 20 episodes");
    assert_eq!(run.status, RunStatus::OutOfEpisodes);
    let status = lab.status().render(Lang::En);
    assert!(status.contains("20"), "{status}");
}

#[test]
fn stop_and_train_again_continue_the_same_run() {
    let mut whole = catch_lab(30);
    whole.apply(DeepMsg::Train, 0.0);
    train_to_end(&mut whole, &ticking(1.0));

    let mut lab = catch_lab(30);
    lab.apply(DeepMsg::Train, 0.0);
    let clock = ticking(1.0);
    let mut now = 0.0;
    for _ in 0..3 {
        now += 16.0;
        lab.frame(now, &clock);
    }
    lab.apply(DeepMsg::Stop, now);
    let run = lab.run.as_ref().unwrap();
    assert_eq!(run.status, RunStatus::Stopped);
    let stopped_at = run.steps();
    assert!(stopped_at > 0 && run.episodes() < 30);
    assert!(!lab.training());
    // Frames while stopped change nothing.
    lab.frame(now + 16.0, &clock);
    assert_eq!(lab.run.as_ref().unwrap().steps(), stopped_at);
    lab.apply(DeepMsg::Train, now + 1000.0);
    assert!(lab.training());
    train_to_end(&mut lab, &clock);
    let (a, b) = (lab.run.as_ref().unwrap(), whole.run.as_ref().unwrap());
    assert_eq!(a.agent.episodes(), b.agent.episodes());
    assert!(a.agent.network() == b.agent.network());
    // A raised limit continues a finished run; another seed starts a new one.
    lab.apply(DeepMsg::SetLimit(35), 0.0);
    lab.apply(DeepMsg::Train, 0.0);
    train_to_end(&mut lab, &clock);
    assert_eq!(lab.run.as_ref().unwrap().episodes(), 35);
    lab.apply(DeepMsg::SetSeed(8), 0.0);
    assert!(lab.stale());
    lab.apply(DeepMsg::Train, 0.0);
    assert_eq!(lab.run.as_ref().unwrap().episodes(), 0);
    assert_eq!(lab.run.as_ref().unwrap().settings.seed, 8);
}

#[test]
fn a_frame_keeps_to_its_budget_and_the_speed_to_its_rate() {
    let mut lab = catch_lab(10_000);
    lab.apply(DeepMsg::Train, 0.0);
    // A clock that advances 0.5 ms a read: a frame stops near 12 ms.
    let t = Cell::new(0.0);
    let clock = || {
        t.set(t.get() + 0.5);
        t.get()
    };
    for k in 1..=5 {
        let before = t.get();
        lab.frame(16.0 * k as f64, &clock);
        let spent = t.get() - before;
        assert!(spent <= TRAIN_BUDGET_MS + 3.0, "frame {k}: {spent} ms");
    }
    // 100 steps a second, frames 20 ms apart for 2 s: about 200 steps.
    let mut lab = catch_lab(10_000);
    lab.apply(DeepMsg::SetSpeed(100.0), 0.0);
    lab.apply(DeepMsg::Train, 0.0);
    let clock = ticking(0.001);
    for k in 0..=100 {
        lab.frame(20.0 * k as f64, &clock);
    }
    let steps = lab.run.as_ref().unwrap().steps();
    assert!((195..=205).contains(&steps), "{steps} steps in 2 s at 100 steps/s");
}

#[test]
fn watching_plays_the_current_greedy_policy_at_real_time() {
    let mut lab = DeepLab::new();
    lab.apply(DeepMsg::Set(DeepField::HiddenUnits, 8.0), 0.0);
    lab.apply(DeepMsg::Set(DeepField::LearningStarts, 50.0), 0.0);
    lab.apply(DeepMsg::SetLimit(3), 0.0);
    lab.apply(DeepMsg::Train, 0.0);
    train_to_end(&mut lab, &ticking(1.0));
    lab.apply(DeepMsg::Watch, 0.0);
    assert!(lab.busy());
    // Frames 20 ms apart at τ = 0.02 s: one step a frame (the first starts the clock).
    let mut now = 100.0;
    let mut last_obs = lab.watch.as_ref().unwrap().observation().to_vec();
    for k in 0..6 {
        lab.frame(now, &|| 0.0);
        now += 20.0;
        let w = lab.watch.as_ref().unwrap();
        if w.end.is_some() {
            break;
        }
        assert_eq!(w.steps, k);
        if k > 0 {
            let greedy = lab.run.as_ref().unwrap().agent.greedy(&last_obs);
            assert_eq!(w.action, Some(greedy), "step {k} takes the greedy action");
        }
        last_obs = w.observation().to_vec();
    }
    lab.apply(DeepMsg::StopWatching, now);
    assert!(lab.watch.is_none());
}

#[test]
fn an_exported_network_imports_with_the_same_outputs_and_bad_files_say_where() {
    let mut lab = catch_lab(20);
    lab.apply(DeepMsg::Train, 0.0);
    train_to_end(&mut lab, &ticking(1.0));
    let json = lab.network_json().unwrap();
    assert_eq!(lab.network_file_name(), "rl-lab-dqn-catch-network.json");

    let mut other = catch_lab(20);
    other.apply(
        DeepMsg::ImportNetwork {
            name: "net.json".into(),
            text: json.clone(),
        },
        0.0,
    );
    let notice = other.notice.clone().unwrap();
    assert!(!notice.is_error(), "{}", notice.text.render(Lang::En));
    assert!(notice.text.render(Lang::En).contains("net.json"));
    let run = other.run.as_ref().unwrap();
    assert_eq!(run.status, RunStatus::Stopped);
    assert_eq!(run.imported.as_deref(), Some("net.json"));
    for (r, c, p) in [(0, 0, 2), (4, 3, 1), (8, 4, 4)] {
        let screen = Catch::screen_of(r, c, p);
        assert_eq!(other.outputs_at(&screen), lab.outputs_at(&screen));
    }
    assert_eq!(other.network_json().unwrap(), json, "the round trip is exact");

    // Bad files: a located, translated message, and nothing changes.
    let cases: [(&str, &str, &str); 4] = [
        ("[1, 2", "deep-import-not-json", "line 1"),
        (
            r#"{"format": "rl-lab-q-table", "version": 1}"#,
            "deep-import-not-network",
            "rl-lab-q-table",
        ),
        (
            r#"{"format": "rl-lab-network", "version": 9, "layers": []}"#,
            "deep-import-version",
            "9",
        ),
        (
            r#"{"format": "rl-lab-network", "version": 1, "layers": [{"inputs": 2, "outputs": 1, "activation": "relu", "weights": [1], "biases": [0]}]}"#,
            "deep-import-layer",
            "1",
        ),
    ];
    for (text, id, detail) in cases {
        other.apply(
            DeepMsg::ImportNetwork {
                name: "bad.json".into(),
                text: text.into(),
            },
            0.0,
        );
        let n = other.notice.clone().unwrap();
        assert!(n.is_error());
        assert_eq!(n.text.id, id, "{text}");
        for lang in Lang::ALL {
            let shown = n.text.render(lang);
            assert!(
                shown.contains("bad.json") && shown.contains(detail),
                "{lang:?}: {shown}"
            );
            assert!(!shown.contains('{'), "{shown}");
        }
        assert_eq!(other.network_json().unwrap(), json, "the network is kept");
    }
    // The cart-pole's network does not fit Catch.
    let cart = Network::new(
        &[4, 8, 2],
        crate::nn::Activation::Relu,
        crate::nn::Activation::Identity,
        &mut LabRng::new(1),
    )
    .unwrap();
    other.apply(
        DeepMsg::ImportNetwork {
            name: "cart.json".into(),
            text: cart.to_json(),
        },
        0.0,
    );
    let n = other.notice.clone().unwrap();
    assert_eq!(n.text.id, "deep-import-network-shape");
    let en = n.text.render(Lang::En);
    assert!(en.contains("4") && en.contains("50"), "{en}");
}

#[test]
fn the_gridworld_q_table_goes_out_and_comes_back_and_checks_the_layout() {
    let g = Rc::new(presets::find("aima-4x3").unwrap().layout());
    let mut lab = DeepLab::new();
    lab.apply(DeepMsg::Layout(g.clone()), 0.0);
    lab.apply(DeepMsg::SetTask(TaskKind::Gridworld), 0.0);
    assert_eq!(lab.settings.dqn.discount, g.params().discount);
    lab.apply(DeepMsg::Set(DeepField::HiddenUnits, 16.0), 0.0);
    lab.apply(DeepMsg::SetLimit(30), 0.0);
    lab.apply(DeepMsg::Train, 0.0);
    train_to_end(&mut lab, &ticking(1.0));
    let run = lab.run.as_ref().unwrap();
    assert_eq!(run.status, RunStatus::OutOfEpisodes);
    let shot = lab.snapshot();
    let values = shot.grid.clone().expect("the network's Q per cell");
    assert!(shot.heat.is_some() && shot.td_errors.is_some());
    let json = lab.q_table_json().unwrap();
    assert_eq!(lab.q_table_file_name(), "rl-lab-dqn-aima-4x3-q-table.json");
    lab.apply(
        DeepMsg::ImportQTable {
            name: "q.json".into(),
            text: json,
        },
        0.0,
    );
    let imported = lab.imported_q.clone().expect("imported");
    assert_eq!(imported.values, values);
    // Value iteration's answer is there to compare with: U(0, 3) is the +1 terminal.
    let truth = lab.truth().unwrap();
    assert_eq!(truth.utility[g.index(0, 3)], 1.0);
    // A table of another layout is refused, with both sizes.
    let cliff = presets::find("cliff-walking").unwrap().layout();
    let other = QTable::from_cells(cliff.rows(), cliff.cols(), &vec![None; cliff.cells().len()]);
    lab.apply(
        DeepMsg::ImportQTable {
            name: "cliff.json".into(),
            text: other.to_json(),
        },
        0.0,
    );
    let n = lab.notice.clone().unwrap();
    assert_eq!(n.text.id, "q-table-size");
    let en = n.text.render(Lang::En);
    assert!(
        en.contains("cliff.json") && en.contains("3") && en.contains("4"),
        "{en}"
    );
    assert_eq!(lab.imported_q, Some(imported), "the table shown is kept");
}

#[test]
fn a_new_layout_waits_while_a_gridworld_run_has_progress() {
    let g = Rc::new(presets::find("aima-4x3").unwrap().layout());
    let cliff = Rc::new(presets::find("cliff-walking").unwrap().layout());
    let mut lab = DeepLab::new();
    lab.apply(DeepMsg::Layout(g.clone()), 0.0);
    lab.apply(DeepMsg::SetTask(TaskKind::Gridworld), 0.0);
    lab.apply(DeepMsg::SetLimit(5), 0.0);
    lab.apply(DeepMsg::Train, 0.0);
    train_to_end(&mut lab, &ticking(1.0));
    lab.apply(DeepMsg::Layout(cliff.clone()), 0.0);
    assert_eq!(lab.pending_layout(), Some(&cliff));
    assert_eq!(lab.grid(), Some(&g));
    assert!(lab.run.is_some());
    lab.apply(DeepMsg::UseNewLayout, 0.0);
    assert_eq!(lab.grid(), Some(&cliff));
    assert!(lab.run.is_none());
    assert_eq!(lab.truth().unwrap().utility.len(), cliff.cells().len());
}

#[test]
fn refused_settings_keep_the_old_value_and_say_why_in_every_language() {
    let mut lab = DeepLab::new();
    lab.apply(DeepMsg::Set(DeepField::BatchSize, 0.0), 0.0);
    let n = lab.notice.clone().unwrap();
    assert!(n.is_error());
    assert_eq!(lab.settings.dqn.batch_size, 64);
    for lang in Lang::ALL {
        let text = n.text.render(lang);
        assert!(text.contains("[1, 512]"), "{lang:?}: {text}");
    }
    // REINFORCE is not offered on the gridworld.
    lab.apply(DeepMsg::SetTask(TaskKind::Gridworld), 0.0);
    lab.apply(DeepMsg::SetMethod(DeepMethod::Reinforce), 0.0);
    assert_eq!(lab.settings.method, DeepMethod::Dqn);
    assert_eq!(lab.notice.as_ref().unwrap().text.id, "deep-method-not-offered");
    // A replay memory of one-hot states too large for the page.
    let mut text = String::from("name: big\ngamma: 0.9\n");
    for r in 0..30 {
        let row: Vec<&str> = (0..30).map(|c| if (r, c) == (0, 29) { "+1" } else { "." }).collect();
        text.push_str(&row.join(" "));
        text.push('\n');
    }
    let big = Rc::new(crate::gridworld::layout::parse(&text).unwrap());
    lab.apply(DeepMsg::Layout(big.clone()), 0.0);
    let cells = big.cells().len();
    assert!(lab.settings.dqn.replay_capacity * cells <= MAX_REPLAY_NUMBERS);
    lab.apply(DeepMsg::Set(DeepField::ReplayCapacity, 200_000.0), 0.0);
    if cells > MAX_REPLAY_NUMBERS / 200_000 {
        assert_eq!(lab.notice.as_ref().unwrap().text.id, "deep-replay-too-big");
    }
    // Defaults come back.
    lab.apply(DeepMsg::Set(DeepField::LearningRate, 0.5), 0.0);
    assert_eq!(lab.settings.dqn.learning_rate, 0.5);
    lab.apply(DeepMsg::ResetSettings, 0.0);
    assert_eq!(lab.settings.dqn.learning_rate, 1e-3);
}

#[test]
fn reinforce_trains_whole_episodes_and_shows_its_policy() {
    let mut lab = DeepLab::new();
    lab.apply(DeepMsg::SetMethod(DeepMethod::Reinforce), 0.0);
    assert_eq!(lab.settings.limit, 1000);
    lab.apply(DeepMsg::SetLimit(12), 0.0);
    lab.apply(DeepMsg::Train, 0.0);
    train_to_end(&mut lab, &ticking(1.0));
    let run = lab.run.as_ref().unwrap();
    assert_eq!(run.episodes(), 12);
    let mut direct = ReinforceNn::new(
        CartPoleTask::new(Params::default()).unwrap(),
        ReinforceNnConfig::cartpole(),
    )
    .unwrap();
    // The network kept: the best check's (at 10 or 12 episodes), trained
    // directly to that episode.
    let kept_at = run.returned.map_or(12, |r| r.episode);
    direct.train_episodes(kept_at);
    assert!(run.agent.network() == direct.network());
    let shot = lab.snapshot();
    assert!(shot.scatter.is_none() && shot.td_errors.is_none(), "no replay memory");
    let phase = shot.phase.as_ref().unwrap();
    assert_eq!(phase.values.len(), PHASE_CELLS * PHASE_CELLS);
    // π sums to 1 in every cell.
    assert!(phase.values.iter().all(|p| (p.iter().sum::<f64>() - 1.0).abs() < 1e-12));
}

#[test]
fn pictures_are_retaken_while_training_at_most_every_period() {
    let mut lab = catch_lab(10_000);
    lab.apply(DeepMsg::Toggle(DeepToggle::StopWhenSolved, false), 0.0);
    lab.apply(DeepMsg::Train, 0.0);
    let clock = ticking(0.2);
    let mut versions = Vec::new();
    // Frames 10 ms apart for 2.4 periods: the first frame takes a snapshot,
    // then one follows every PICTURE_PERIOD_MS.
    let frames = (2.4 * PICTURE_PERIOD_MS / 10.0) as usize;
    for k in 1..=frames {
        lab.frame(10.0 * k as f64, &clock);
        versions.push(lab.picture_version);
    }
    let taken = versions.last().unwrap() - versions.first().unwrap();
    assert_eq!(taken, 2, "{versions:?}");
    // Between snapshots, training frames do not ask the page to re-render.
    let v = lab.version;
    let changed = lab.frame(10.0 * (frames + 1) as f64, &clock);
    assert!(lab.training());
    assert!(!changed && lab.version == v);
    let shot = lab.snapshot();
    assert!(!shot.curves.returns.is_empty());
    assert_eq!(shot.layers.len(), 2);
    let heat = shot.heat.as_ref().unwrap();
    assert_eq!((heat.rows, heat.cols), (catch::ROWS, catch::COLUMNS));
    let frame = lab.catch_frame().unwrap();
    assert_eq!(frame.outputs.as_ref().map(Vec::len), Some(3));
}

#[test]
fn the_replay_note_shows_the_target_the_run_computes() {
    let mut lab = DeepLab::new();
    // The default: Double DQN, with the terminal case y = r.
    assert!(lab.settings.dqn.double);
    let note = lab.replay_note().render(Lang::En);
    assert!(
        note.contains("argmax Q(s′, a′; θ); θ⁻") && note.contains("y = r when s′ is terminal"),
        "{note}"
    );
    // Vanilla DQN: the max over the target network.
    lab.apply(DeepMsg::Toggle(DeepToggle::Double, false), 0.0);
    assert!(!lab.settings.dqn.double);
    let note = lab.replay_note().render(Lang::En);
    assert!(
        note.contains("γ max Q(s′, a′; θ⁻)") && note.contains("y = r when s′ is terminal"),
        "{note}"
    );
    assert!(!note.contains("argmax"), "{note}");
}

#[test]
fn a_solved_status_gives_the_measured_score_beside_the_goal() {
    // A one-layer Catch network that catches every ball (Q(left) = paddle −
    // ball − ½, Q(stay) = 0, Q(right) = ball − paddle − ½, by columns):
    // solved at the first check with a catch rate of 100 %, and the status
    // says 100 %, beside the goal of 90 %.
    let (rows, cols) = (catch::ROWS, catch::COLUMNS);
    let mut w = vec![0.0; 3 * rows * cols];
    for r in 0..rows {
        for c in 0..cols {
            let sign = if r + 1 == rows { 1.0 } else { -1.0 };
            w[r * cols + c] = sign * c as f64;
            w[2 * rows * cols + r * cols + c] = -sign * c as f64;
        }
    }
    let list = |v: &[f64]| v.iter().map(|x| format!("{x:?}")).collect::<Vec<_>>().join(",");
    let text = format!(
        r#"{{"format":"rl-lab-network","version":1,"layers":[{{"inputs":{},"outputs":3,"activation":"identity","weights":[{}],"biases":[-0.5,0.0,-0.5]}}]}}"#,
        rows * cols,
        list(&w)
    );
    let mut lab = DeepLab::new();
    lab.apply(DeepMsg::SetTask(TaskKind::Catch), 0.0);
    lab.apply(
        DeepMsg::ImportNetwork {
            name: "perfect.json".into(),
            text,
        },
        0.0,
    );
    lab.apply(DeepMsg::Train, 0.0);
    train_to_end(&mut lab, &ticking(1.0));
    let run = lab.run.as_ref().unwrap();
    assert_eq!(run.status, RunStatus::Solved, "{:?}", run.last_check);
    let status = lab.status().render(Lang::En);
    assert!(status.contains("caught 100 % of 100 balls (goal 90 %)"), "{status}");
}
