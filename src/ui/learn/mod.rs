//! The Learn view: learning from experience on the current layout.
//!
//! Pick a learner (passive TD or ADP for a fixed policy, Q-learning, SARSA,
//! Dyna-Q, active ADP) and its parameters; `Step` makes one transition and
//! writes its update out with the numbers, `Episode` animates one episode at
//! the speed slider's rate, `Run` trains many episodes fast with a progress
//! bar, `Stop` and `Reset`. The arrow keys drive the agent by hand (the
//! layout's noise still applies). A second learner can run side by side on
//! the same layout and seed.
//!
//! State: everything mutable lives in one [`Lab`] behind a `RefCell`
//! (`use_mut_ref`), changed only by the handlers and the frame loop, which
//! then force a re-render. Long work is chunked: an animation-frame loop (a
//! `Closure` held in a hook, made once per mount) runs about 10 ms of
//! episodes per frame, so the page never freezes.

pub mod board;
pub mod charts;
pub mod controls;
pub mod explain;
pub mod session;
pub mod settings;

use crate::gridworld::{Action, Gridworld};
use crate::report::fmt_value;
use crate::solve::Greedy;
use board::Board;
use charts::{LearnCharts, LearnerSeries};
use controls::{LabSlider, LearnerSettings, WholeField};
use explain::{ExplainStep, ModelTable};
use session::Session;
use settings::{LearnerChoice, Settings};
use std::cell::RefCell;
use std::rc::Rc;
use wasm_bindgen::closure::Closure;
use wasm_bindgen::JsCast;
use web_sys::{HtmlInputElement, HtmlSelectElement};
use yew::prelude::*;

/// Milliseconds of learning per animation frame during `Run`.
pub const FRAME_BUDGET_MS: f64 = 10.0;
/// Most episodes one `Run` may ask for.
pub const MAX_RUN_EPISODES: u64 = 1_000_000;
/// Animation speeds, steps per second.
pub const MIN_SPEED: f64 = 1.0;
pub const MAX_SPEED: f64 = 100.0;
/// The agents' colours (learner 1, learner 2), as in the charts.
pub const AGENT_COLOURS: [&str; 2] = ["#2456a6", "#d66810"];

#[derive(Properties, PartialEq)]
pub struct LearnViewProps {
    /// The current layout with its parameters (from the Plan view).
    pub grid: Rc<Gridworld>,
    /// Value iteration's utilities and greedy policy on it, for comparison.
    pub true_utility: Rc<Vec<f64>>,
    pub true_policy: Rc<Greedy>,
}

/// What the frame loop is doing.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Activity {
    Idle,
    /// Stepping at `speed` steps per second until every learner ends an episode.
    Animate {
        anchor: f64,
    },
    /// Running `target` episodes per learner as fast as the frame budget allows.
    Run {
        target: usize,
        done: usize,
        started: f64,
    },
}

/// The Learn view's state.
pub struct Lab {
    grid: Option<Rc<Gridworld>>,
    true_utility: Rc<Vec<f64>>,
    true_policy: Rc<Greedy>,
    pub settings: Settings,
    /// The learner of the side-by-side panel.
    pub second: Option<LearnerChoice>,
    built: Option<(Rc<Gridworld>, Settings, Option<LearnerChoice>)>,
    pub sessions: Vec<Session>,
    /// Why the learners could not be set up.
    pub error: Option<String>,
    /// A message (error or not) above the grids.
    pub notice: Option<(String, bool)>,
    pub activity: Activity,
    ended: Vec<bool>,
    pub speed: f64,
    pub run_episodes: usize,
    /// Episodes done and asked for by the last Run.
    pub progress: (usize, usize),
    /// Episodes and wall time (ms) of the last finished Run.
    pub last_run: Option<(usize, f64)>,
    frame_id: Option<i32>,
    pub show_q: bool,
    pub show_true: bool,
    pub show_heat: bool,
    /// The heat map shows eligibility traces e(s,a) instead of N(s,a).
    pub show_traces: bool,
    pub selected: Option<usize>,
    pub model_action: Option<Action>,
}

impl Lab {
    fn new() -> Self {
        Lab {
            grid: None,
            true_utility: Rc::new(Vec::new()),
            true_policy: Rc::new(Greedy {
                action: Vec::new(),
                ties: Vec::new(),
            }),
            settings: Settings::default(),
            second: None,
            built: None,
            sessions: Vec::new(),
            error: None,
            notice: None,
            activity: Activity::Idle,
            ended: Vec::new(),
            speed: 8.0,
            run_episodes: 200,
            progress: (0, 0),
            last_run: None,
            frame_id: None,
            show_q: true,
            show_true: false,
            show_heat: false,
            show_traces: false,
            selected: None,
            model_action: None,
        }
    }

    /// Takes the current props; rebuilds the learners if the layout or the
    /// settings changed since they were built.
    fn sync(&mut self, grid: &Rc<Gridworld>, true_utility: &Rc<Vec<f64>>, true_policy: &Rc<Greedy>) {
        self.grid = Some(grid.clone());
        self.true_utility = true_utility.clone();
        self.true_policy = true_policy.clone();
        self.ensure();
    }

    fn ensure(&mut self) {
        let Some(grid) = self.grid.clone() else { return };
        let fresh = match &self.built {
            Some((g, s, second)) => {
                (Rc::ptr_eq(g, &grid) || **g == *grid) && *s == self.settings && *second == self.second
            }
            None => false,
        };
        if !fresh {
            self.rebuild();
        }
    }

    /// Starts every learner over.
    fn rebuild(&mut self) {
        let Some(grid) = self.grid.clone() else { return };
        self.activity = Activity::Idle;
        self.progress = (0, 0);
        self.built = Some((grid.clone(), self.settings.clone(), self.second));
        if self.selected.is_some_and(|s| s >= grid.cells().len()) {
            self.selected = None;
        }
        let mut all = vec![self.settings.clone()];
        if let Some(c) = self.second {
            all.push(self.settings.with_learner(c));
        }
        let mut sessions = Vec::new();
        for s in all {
            match Session::new(&grid, s, &self.true_utility, &self.true_policy) {
                Ok(x) => sessions.push(x),
                Err(e) => {
                    self.error = Some(format!("{}: {e}", s_name(&self.settings)));
                    self.sessions = Vec::new();
                    return;
                }
            }
        }
        self.error = None;
        self.sessions = sessions;
    }

    fn reset(&mut self) {
        self.built = None;
        self.notice = None;
        self.last_run = None;
        self.ensure();
    }

    fn step_all(&mut self) {
        for s in &mut self.sessions {
            s.step();
        }
    }

    /// One frame of the loop; `false` when there is nothing left to do.
    fn frame(&mut self, now: f64) -> bool {
        match self.activity {
            Activity::Idle => false,
            Activity::Animate { anchor } => {
                let period = 1000.0 / self.speed.clamp(MIN_SPEED, MAX_SPEED);
                let due = ((now - anchor) / period).floor().max(0.0) as usize;
                for _ in 0..due.min(1000) {
                    for (i, s) in self.sessions.iter_mut().enumerate() {
                        if !self.ended.get(i).copied().unwrap_or(true) && s.step().end.is_some() {
                            self.ended[i] = true;
                        }
                    }
                    if self.ended.iter().all(|&e| e) {
                        self.activity = Activity::Idle;
                        return false;
                    }
                }
                self.activity = Activity::Animate {
                    anchor: anchor + due as f64 * period,
                };
                true
            }
            Activity::Run {
                target,
                mut done,
                started,
            } => {
                let t0 = crate::ui::now_ms();
                while done < target {
                    for s in &mut self.sessions {
                        s.run_episode();
                    }
                    done += 1;
                    if crate::ui::now_ms() - t0 >= FRAME_BUDGET_MS {
                        break;
                    }
                }
                self.progress = (done, target);
                if done >= target || self.sessions.is_empty() {
                    self.activity = Activity::Idle;
                    self.last_run = Some((done, crate::ui::now_ms() - started));
                    false
                } else {
                    self.activity = Activity::Run { target, done, started };
                    true
                }
            }
        }
    }

    /// The arrow keys: one step of learner 1 with the action chosen by hand.
    fn drive(&mut self, action: Action) {
        self.ensure();
        self.activity = Activity::Idle;
        let Some(s) = self.sessions.first_mut() else { return };
        match s.step_with(action) {
            Ok(_) => self.notice = None,
            Err(e) => self.notice = Some((format!("Driving by hand: {e}"), true)),
        }
    }
}

fn s_name(s: &Settings) -> &'static str {
    s.learner.short()
}

/// The frame loop's callback, made once per mount.
type Ticker = Rc<RefCell<Option<Closure<dyn FnMut(f64)>>>>;

/// The handles the handlers need: the state, the frame loop and a re-render.
#[derive(Clone)]
struct Ctl {
    lab: Rc<RefCell<Lab>>,
    ticker: Ticker,
    redraw: UseForceUpdateHandle,
}

impl Ctl {
    /// Changes the state and re-renders.
    fn act(&self, f: impl FnOnce(&mut Lab)) {
        f(&mut self.lab.borrow_mut());
        self.schedule();
        self.redraw.force_update();
    }

    fn cb<E>(&self, f: impl Fn(&mut Lab, E) + 'static) -> Callback<E> {
        let ctl = self.clone();
        Callback::from(move |e: E| ctl.act(|lab| f(lab, e)))
    }

    /// Requests the next frame if there is work and none is pending.
    fn schedule(&self) {
        let mut lab = self.lab.borrow_mut();
        if lab.activity == Activity::Idle || lab.frame_id.is_some() {
            return;
        }
        let ticker = self.ticker.borrow();
        if let (Some(w), Some(c)) = (web_sys::window(), ticker.as_ref()) {
            lab.frame_id = w.request_animation_frame(c.as_ref().unchecked_ref()).ok();
        }
    }
}

/// Whether a key press belongs to a form control (which keeps its arrows).
fn typing(e: &KeyboardEvent) -> bool {
    e.target()
        .and_then(|t| t.dyn_into::<web_sys::Element>().ok())
        .map(|el| {
            let tag = el.tag_name().to_ascii_lowercase();
            let kind = el.get_attribute("type").unwrap_or_default();
            tag == "textarea" || tag == "select" || (tag == "input" && !matches!(kind.as_str(), "checkbox" | "button"))
        })
        .unwrap_or(false)
}

fn greedy_of(ties: Vec<Vec<Action>>) -> Greedy {
    let ties: Vec<Vec<usize>> = ties
        .into_iter()
        .map(|t| t.into_iter().map(|a| a.index()).collect())
        .collect();
    Greedy {
        action: ties.iter().map(|t| t.first().copied()).collect(),
        ties,
    }
}

#[component]
pub fn LearnView(props: &LearnViewProps) -> Html {
    let lab = use_mut_ref(Lab::new);
    let redraw = use_force_update();
    let ticker: Ticker = use_mut_ref(|| None);
    let ctl = Ctl {
        lab: lab.clone(),
        ticker: ticker.clone(),
        redraw: redraw.clone(),
    };
    // The frame loop, made once; it reschedules itself while there is work.
    if ticker.borrow().is_none() {
        let ctl2 = ctl.clone();
        let closure = Closure::<dyn FnMut(f64)>::new(move |_t: f64| {
            {
                let mut lab = ctl2.lab.borrow_mut();
                lab.frame_id = None;
                lab.frame(crate::ui::now_ms());
            }
            ctl2.schedule();
            ctl2.redraw.force_update();
        });
        *ticker.borrow_mut() = Some(closure);
    }
    // On unmount: cancel the pending frame, then drop the loop.
    {
        let (lab, ticker) = (lab.clone(), ticker.clone());
        use_effect_with((), move |_| {
            move || {
                let id = lab.borrow_mut().frame_id.take();
                if let (Some(w), Some(id)) = (web_sys::window(), id) {
                    let _ = w.cancel_animation_frame(id);
                }
                lab.borrow_mut().activity = Activity::Idle;
                ticker.borrow_mut().take();
            }
        });
    }
    // The arrow keys drive learner 1, only while this view is mounted.
    {
        let ctl = ctl.clone();
        use_effect_with((), move |_| {
            let listener = Closure::<dyn Fn(KeyboardEvent)>::new(move |e: KeyboardEvent| {
                if e.ctrl_key() || e.meta_key() || e.alt_key() || typing(&e) {
                    return;
                }
                let action = match e.key().as_str() {
                    "ArrowUp" => Action::Up,
                    "ArrowRight" => Action::Right,
                    "ArrowDown" => Action::Down,
                    "ArrowLeft" => Action::Left,
                    _ => return,
                };
                e.prevent_default();
                ctl.act(|lab| lab.drive(action));
            });
            let document = web_sys::window().and_then(|w| w.document());
            if let Some(d) = &document {
                let _ = d.add_event_listener_with_callback("keydown", listener.as_ref().unchecked_ref());
            }
            move || {
                if let Some(d) = document {
                    let _ = d.remove_event_listener_with_callback("keydown", listener.as_ref().unchecked_ref());
                }
            }
        });
    }
    lab.borrow_mut()
        .sync(&props.grid, &props.true_utility, &props.true_policy);
    let l = lab.borrow();
    let g = &props.grid;
    let layout_key = format!(
        "{}{}{}{}",
        l.show_true,
        l.show_heat || l.show_traces,
        l.sessions.len(),
        l.error.is_some()
    );
    // Other grids on the page resize with the layout: let them redraw.
    use_effect_with(layout_key.clone(), |_| {
        if let Some(w) = web_sys::window() {
            if let Ok(ev) = web_sys::Event::new("resize") {
                let _ = w.dispatch_event(&ev);
            }
        }
    });

    let idle = l.activity == Activity::Idle;
    let running = matches!(l.activity, Activity::Run { .. });
    // --- the buttons
    let on_step = ctl.cb(|lab: &mut Lab, _: MouseEvent| {
        lab.ensure();
        if lab.sessions.is_empty() {
            return;
        }
        lab.activity = Activity::Idle;
        lab.notice = None;
        lab.step_all();
    });
    let on_episode = ctl.cb(|lab: &mut Lab, _: MouseEvent| {
        lab.ensure();
        if lab.sessions.is_empty() {
            return;
        }
        lab.notice = None;
        lab.ended = vec![false; lab.sessions.len()];
        let period = 1000.0 / lab.speed.clamp(MIN_SPEED, MAX_SPEED);
        // The first step right away.
        lab.activity = Activity::Animate {
            anchor: crate::ui::now_ms() - period,
        };
    });
    let on_run = ctl.cb(|lab: &mut Lab, _: MouseEvent| {
        lab.ensure();
        if lab.sessions.is_empty() {
            return;
        }
        lab.notice = None;
        lab.last_run = None;
        lab.progress = (0, lab.run_episodes);
        lab.activity = Activity::Run {
            target: lab.run_episodes,
            done: 0,
            started: crate::ui::now_ms(),
        };
    });
    let on_stop = ctl.cb(|lab: &mut Lab, _: MouseEvent| {
        if let Activity::Run { done, started, .. } = lab.activity {
            lab.last_run = Some((done, crate::ui::now_ms() - started));
        }
        lab.activity = Activity::Idle;
    });
    let on_reset = ctl.cb(|lab: &mut Lab, _: MouseEvent| lab.reset());
    let on_settings = ctl.cb(|lab: &mut Lab, s: Settings| {
        lab.settings = s;
        lab.reset();
    });
    let on_invalid = ctl.cb(|lab: &mut Lab, m: String| lab.notice = Some((m, true)));
    let on_speed = ctl.cb(|lab: &mut Lab, v: f64| lab.speed = v.clamp(MIN_SPEED, MAX_SPEED));
    let on_run_episodes = ctl.cb(|lab: &mut Lab, v: u64| lab.run_episodes = v as usize);
    let toggle = |id: &'static str, label: &'static str, checked: bool, set: fn(&mut Lab, bool)| {
        let cb = ctl.cb(move |lab: &mut Lab, e: Event| {
            let input: HtmlInputElement = e.target_unchecked_into();
            set(lab, input.checked());
        });
        html! {
            <label class="toggle"><input type="checkbox" id={id} checked={checked} onchange={cb} />{label}</label>
        }
    };
    let on_second = ctl.cb(|lab: &mut Lab, e: Event| {
        let select: HtmlSelectElement = e.target_unchecked_into();
        if let Some(c) = LearnerChoice::parse(&select.value()) {
            lab.second = Some(c);
            lab.reset();
        }
    });
    let on_select = ctl.cb(|lab: &mut Lab, s: usize| lab.selected = Some(s));
    let on_model_action = ctl.cb(|lab: &mut Lab, a: Action| lab.model_action = Some(a));

    // --- the learners' panels
    let decimals = 2;
    let panels = l.sessions.iter().enumerate().map(|(i, s)| {
        let agent = &s.agent;
        let title = format!("Learner {}: {}", i + 1, s.settings.learner.short());
        let utility = Rc::new(agent.utility());
        let greedy = Rc::new(greedy_of(agent.greedy_ties()));
        let q = l.show_q.then(|| Rc::new(agent.q_values()));
        // The heat map: traces e(s,a) (per action for control, the state's
        // trace on all four for TD), else visit counts N(s,a).
        let traces = l.show_traces.then(|| {
            agent
                .action_traces()
                .or_else(|| agent.state_traces().map(|e| e.into_iter().map(|x| [x; 4]).collect()))
        });
        let (visits, heat_decimals, heat_kind) = match traces {
            Some(Some(t)) => (Some(Rc::new(t)), 2usize, "traces"),
            Some(None) => (Some(Rc::new(vec![[0.0; 4]; g.cells().len()])), 2, "traces-off"),
            None => (
                l.show_heat
                    .then(|| Rc::new(agent.visits().iter().map(|n| n.map(|c| c as f64)).collect::<Vec<_>>())),
                0,
                "visits",
            ),
        };
        let eps = agent.epsilon();
        let rms = s.rms.last().copied();
        let returns = agent.returns();
        let tail = &returns[returns.len().saturating_sub(20)..];
        let mean = (!tail.is_empty()).then(|| tail.iter().sum::<f64>() / tail.len() as f64);
        let plural = |n: u64, word: &str| format!("{n} {word}{}", if n == 1 { "" } else { "s" });
        let mut status = format!(
            "{}, {}",
            plural(agent.episodes() as u64, "episode"),
            plural(agent.steps(), "step")
        );
        if agent.episode_steps() > 0 {
            status.push_str(&format!(" (episode {}: step {})", agent.episodes() + 1, agent.episode_steps()));
        }
        if !s.settings.learner.passive() && eps > 0.0 {
            status.push_str(&format!(", ε = {}", fmt_value(eps, 3)));
        }
        if let Some(m) = mean {
            status.push_str(&format!(
                ", mean return of the last {} = {}",
                plural(tail.len() as u64, "episode"),
                fmt_value(m, 3)
            ));
        }
        if let (Some(r), Some(reference)) = (rms, &s.reference) {
            status.push_str(&format!(", RMS(U − {}) = {}", reference.name, fmt_value(r, 3)));
        }
        let last100 = &returns[returns.len().saturating_sub(100)..];
        let mean100 = if last100.is_empty() {
            String::new()
        } else {
            (last100.iter().sum::<f64>() / last100.len() as f64).to_string()
        };
        let select = if i == 0 { on_select.clone() } else { Callback::noop() };
        html! {
            <section class={classes!("learner-panel", format!("learner-{}", i + 1))} aria-label={title.clone()}
                data-learner={s.settings.learner.id()} data-episodes={agent.episodes().to_string()}
                data-steps={agent.steps().to_string()} data-rms={rms.map(|r| r.to_string()).unwrap_or_default()} data-mean-return={mean100}>
                <h2 class="panel-title"><span class="swatch" style={format!("background: {}", AGENT_COLOURS[i % 2])}></span>
                    {title.clone()}<span class="panel-settings">{format!(" — {}", s.settings.describe())}</span></h2>
                <Board grid={g.clone()} utility={utility} greedy={greedy} decimals={decimals} q={q}
                    selected={if i == 0 { l.selected } else { None }} on_select={select}
                    agent={s.position} previous={s.previous} heat={visits} heat_decimals={heat_decimals}
                    heat_kind={heat_kind} colour={AGENT_COLOURS[i % 2]}
                    label={AttrValue::from(format!("{title}: learned values on {}", g.name()))}
                    layout={layout_key.clone()} />
                <p class="status learner-status" role="status">{status}</p>
                if heat_kind == "traces-off" {
                    <p class="notice">{"This learner keeps no eligibility traces: choose traces with λ > 0 under Eligibility traces to see e(s,a)."}</p>
                }
            </section>
        }
    });
    let truth_panel = l.sessions.first().and_then(|s| s.reference.as_ref()).filter(|_| l.show_true).map(|r| {
        html! {
            <section class="learner-panel true-panel" aria-label="True values">
                <h2 class="panel-title">{format!("True values {} (solved with the model)", r.name)}</h2>
                <GridViewTrue grid={g.clone()} utility={r.utility.clone()} greedy={r.greedy.clone()} />
                <p class="status">{"What the learner should approach: value iteration or policy evaluation on the true P."}</p>
            </section>
        }
    });
    // --- explain panels, the learned model, charts
    let explains = l.sessions.iter().enumerate().map(|(i, s)| {
        let truth = s.last.as_ref().and_then(|(rec, _)| explain::truth(s, rec));
        html! {
            <ExplainStep grid={g.clone()} title={format!("Learner {}", i + 1)} choice={s.settings.learner}
                record={s.last} traces={s.agent.config().traces.is_some()} truth={truth} />
        }
    });
    let model_table = l.sessions.first().and_then(|s| {
        let agent = &s.agent;
        let cell = l
            .selected
            .filter(|&c| agent.env().is_open(c))
            .or_else(|| s.last.map(|(r, _)| r.transition.state))
            .or_else(|| agent.env().start())
            .or_else(|| agent.env().open_cells().first().copied())?;
        let action = l
            .model_action
            .or_else(|| s.last.map(|(r, _)| r.transition.action))
            .unwrap_or(Action::Up);
        let p_hat = agent.p_hat(cell, action)?;
        let p_true = agent.env().true_p(cell, action).unwrap_or_default();
        let count = agent.visits().get(cell).map(|n| n[action.index()]).unwrap_or(0);
        Some(html! {
            <ModelTable grid={g.clone()} state={cell} action={action} p_hat={p_hat} p_true={p_true} count={count}
                on_action={on_model_action.clone()} />
        })
    });
    let series: Vec<LearnerSeries> = l
        .sessions
        .iter()
        .enumerate()
        .map(|(i, s)| LearnerSeries {
            label: format!("{}: {}", i + 1, s.settings.learner.short()).into(),
            returns: Rc::new(s.agent.returns().to_vec()),
            rms: Rc::new(s.rms.clone()),
        })
        .collect();
    let reference = l
        .sessions
        .first()
        .and_then(|s| s.reference.as_ref())
        .map(|r| r.name)
        .unwrap_or("U*");
    // --- progress and run status
    let (done, target) = l.progress;
    let run_text = match (l.activity, l.last_run) {
        (Activity::Run { done, target, .. }, _) => format!("Running: episode {done} of {target}"),
        (Activity::Animate { .. }, _) => "Animating one episode…".to_string(),
        (_, Some((n, ms))) => format!("Ran {n} episodes in {ms:.0} ms"),
        _ => "Idle".to_string(),
    };
    let run_ms = l.last_run.map(|(_, ms)| format!("{ms:.1}")).unwrap_or_default();
    let compare_on = l.second.is_some();
    let on_compare = ctl.cb(|lab: &mut Lab, e: Event| {
        let input: HtmlInputElement = e.target_unchecked_into();
        lab.second = input.checked().then(|| {
            if lab.settings.learner == LearnerChoice::Sarsa {
                LearnerChoice::QLearning
            } else {
                LearnerChoice::Sarsa
            }
        });
        lab.reset();
    });
    // SARSA and Q(λ) choose their next action themselves.
    let chooses_ahead = l.settings.learner == LearnerChoice::Sarsa
        || (l.settings.learner == LearnerChoice::QLearning && l.settings.traces != settings::TraceChoice::Off);
    let by_hand_ok = !chooses_ahead;
    html! {
        <section class="learn" aria-label="Learning from experience" data-running={(!idle).to_string()}>
            <div class="learn-layout">
                <div class="learn-main">
                    if let Some(e) = &l.error {
                        <div class="notice error" role="alert">{e.clone()}</div>
                    }
                    if let Some((m, err)) = &l.notice {
                        <div class={classes!("notice", err.then_some("error"))} role="alert">{m.clone()}</div>
                    }
                    <div class={classes!("learn-boards", (l.sessions.len() + usize::from(truth_panel.is_some()) > 1).then_some("split"))}>
                        { for panels }
                        { for truth_panel }
                    </div>
                    <p class="hint drive-hint">{
                        if by_hand_ok {
                            "Arrow keys: drive learner 1 yourself — the layout's noise still applies, and it learns from your moves."
                        } else {
                            "Arrow keys drive TD, ADP, Q-learning (without traces) and Dyna-Q; SARSA picks its next action itself."
                        }
                    }</p>
                    <div class="below learn-below">
                        { for explains }
                        { for model_table }
                        <LearnCharts series={Rc::new(series)} reference={reference} />
                    </div>
                </div>
                <aside class="side learn-side">
                    <section class="stepper learn-run" aria-label="Training">
                        <div class="buttons">
                            <button type="button" onclick={on_step} disabled={!idle}>{"Step"}</button>
                            <button type="button" onclick={on_episode} disabled={!idle}>{"Episode"}</button>
                            <button type="button" onclick={on_run} disabled={!idle}>{"Run"}</button>
                            <button type="button" onclick={on_stop} disabled={idle}>{"Stop"}</button>
                            <button type="button" onclick={on_reset}>{"Reset"}</button>
                        </div>
                        <WholeField id="run-episodes" label="Episodes per Run" value={l.run_episodes as u64} min={1}
                            max={MAX_RUN_EPISODES} on_value={on_run_episodes} on_invalid={on_invalid.clone()} />
                        <div class="param progress-param">
                            <label for="train-progress">{"Training progress"}</label>
                            <progress id="train-progress" max={target.max(1).to_string()} value={done.to_string()}
                                data-done={done.to_string()} data-target={target.to_string()} data-run-ms={run_ms}
                                data-finished={(target > 0 && done >= target && !running).to_string()}></progress>
                            <output class="run-status" for="train-progress">{run_text}</output>
                        </div>
                        <LabSlider id="learn-speed" label="Speed (steps per second)" min={MIN_SPEED} max={MAX_SPEED}
                            step={1.0} value={l.speed} on_value={on_speed} on_invalid={on_invalid.clone()} />
                        <div class="toggles">
                            { toggle("show-q", "Show Q-values (triangles)", l.show_q, |lab, v| lab.show_q = v) }
                            { toggle("show-true", "Show the true values", l.show_true, |lab, v| lab.show_true = v) }
                            { toggle("show-visits", "Visit counts N(s,a) (heat map)", l.show_heat, |lab, v| lab.show_heat = v) }
                            { toggle("show-traces", "Eligibility traces e(s,a) (heat map; set λ)", l.show_traces, |lab, v| lab.show_traces = v) }
                            <label class="toggle"><input type="checkbox" id="compare" checked={compare_on} onchange={on_compare} />
                                {"Side by side: a second learner"}</label>
                        </div>
                        if let Some(second) = l.second {
                            <div class="param">
                                <label for="second-learner">{"Second learner"}</label>
                                <select id="second-learner" onchange={on_second}>
                                    { for LearnerChoice::ALL.iter().map(|&x| html! {
                                        <option value={x.id()} selected={x == second}>{x.label()}</option>
                                    }) }
                                </select>
                            </div>
                        }
                    </section>
                    <LearnerSettings settings={l.settings.clone()} on_change={on_settings} on_invalid={on_invalid} />
                </aside>
            </div>
        </section>
    }
}

#[derive(Properties, PartialEq)]
struct TrueProps {
    grid: Rc<Gridworld>,
    utility: Rc<Vec<f64>>,
    greedy: Rc<Greedy>,
}

/// The true values beside the learned ones (no selection).
#[component]
fn GridViewTrue(props: &TrueProps) -> Html {
    use crate::ui::components::grid_view::GridView;
    html! {
        <div class="learn-grid true-grid">
            <GridView grid={props.grid.clone()} utility={props.utility.clone()} greedy={props.greedy.clone()} decimals={2}
                label={AttrValue::from(format!("{}: true values", props.grid.name()))} />
        </div>
    }
}
