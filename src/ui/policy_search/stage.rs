//! The stage: the animation canvas (drag the cup on it to teach a swing,
//! with a mouse, a pen or a finger: pointer events, `touch-action: none`),
//! the animation's controls (play, speed, which rollout, time), the reward
//! formula at t_c with its numbers, and the starting policy.

use crate::ball_in_cup::lab::{method_label, PolicySearchLab, PolicySearchMsg, Shown, SPEEDS};
use crate::ball_in_cup::{SearchMethod, Vec2};
use crate::i18n::{tr, Lang};
use crate::number::NumberSpec;
use crate::ui::hooks::{use_lang, LabHandle};
use crate::ui::widgets::{NumberSlider, WholeField};
use web_sys::{HtmlCanvasElement, HtmlSelectElement};
use yew::prelude::*;

#[derive(Properties, PartialEq)]
pub struct StageProps {
    pub lab: LabHandle<PolicySearchLab>,
    pub canvas: NodeRef,
    /// The canvas's CSS size (for the viewport attributes).
    pub size: (i32, i32),
}

/// The pointer's position on the canvas in metres.
fn world(lab: &LabHandle<PolicySearchLab>, canvas: &NodeRef, e: &PointerEvent) -> Option<Vec2> {
    let el = canvas.cast::<HtmlCanvasElement>()?;
    let rect = el.get_bounding_client_rect();
    let v = lab.borrow().viewport(rect.width(), rect.height());
    Some(v.to_world(e.client_x() as f64 - rect.left(), e.client_y() as f64 - rect.top()))
}

fn shown_value(s: Shown) -> &'static str {
    s.kind()
}

#[component]
pub fn Stage(props: &StageProps) -> Html {
    let lang = use_lang();
    let handle = &props.lab;
    let on_msg = handle.dispatch.clone();
    let m = handle.borrow();
    let a = &m.animation;
    let f = m.stage();
    let dragging = m.drag.is_some();

    // Teaching by dragging the cup.
    let on_down = {
        let (lab, canvas, on_msg) = (handle.clone(), props.canvas.clone(), on_msg.clone());
        Callback::from(move |e: PointerEvent| {
            if e.button() != 0 {
                return;
            }
            e.prevent_default();
            if let Some(el) = canvas.cast::<web_sys::Element>() {
                let _ = el.set_pointer_capture(e.pointer_id());
            }
            if let Some(at) = world(&lab, &canvas, &e) {
                on_msg.emit(PolicySearchMsg::DragStart {
                    at,
                    time_ms: e.time_stamp(),
                });
            }
        })
    };
    let on_move = {
        let (lab, canvas, on_msg) = (handle.clone(), props.canvas.clone(), on_msg.clone());
        Callback::from(move |e: PointerEvent| {
            if !dragging {
                return;
            }
            e.prevent_default();
            if let Some(at) = world(&lab, &canvas, &e) {
                on_msg.emit(PolicySearchMsg::DragMove {
                    at,
                    time_ms: e.time_stamp(),
                });
            }
        })
    };
    let on_up = {
        let (canvas, on_msg) = (props.canvas.clone(), on_msg.clone());
        Callback::from(move |e: PointerEvent| {
            if !dragging {
                return;
            }
            if let Some(el) = canvas.cast::<web_sys::Element>() {
                let _ = el.release_pointer_capture(e.pointer_id());
            }
            on_msg.emit(PolicySearchMsg::DragEnd {
                time_ms: e.time_stamp(),
            });
        })
    };
    let on_cancel = {
        let on_msg = on_msg.clone();
        Callback::from(move |_: PointerEvent| {
            if dragging {
                on_msg.emit(PolicySearchMsg::DragCancel);
            }
        })
    };

    // Which rollout is shown.
    let method = a
        .shown
        .shown
        .method()
        .unwrap_or_else(|| m.methods.first().copied().unwrap_or(SearchMethod::Power));
    let index = match a.shown.shown {
        Shown::Rollout(_, k) => k,
        _ => a.shown.rollout.unwrap_or(0),
    };
    let on_show = {
        let on_msg = on_msg.clone();
        Callback::from(move |e: Event| {
            let select: HtmlSelectElement = e.target_unchecked_into();
            on_msg.emit(PolicySearchMsg::Show(match select.value().as_str() {
                "best" => Shown::Best(method),
                "latest" => Shown::Latest(method),
                "rollout" => Shown::Rollout(method, index),
                _ => Shown::Start,
            }));
        })
    };
    let kind = a.shown.shown;
    let on_learner = {
        let on_msg = on_msg.clone();
        Callback::from(move |e: Event| {
            let select: HtmlSelectElement = e.target_unchecked_into();
            let m = SearchMethod::from_name(&select.value()).unwrap_or(SearchMethod::Power);
            on_msg.emit(PolicySearchMsg::Show(match kind {
                Shown::Start | Shown::Best(_) => Shown::Best(m),
                Shown::Latest(_) => Shown::Latest(m),
                Shown::Rollout(_, k) => Shown::Rollout(m, k),
            }));
        })
    };
    let on_speed = on_msg.reform(|e: Event| {
        let select: HtmlSelectElement = e.target_unchecked_into();
        PolicySearchMsg::SetSpeed(select.value().parse().unwrap_or(1.0))
    });
    let duration = a.shown.duration();
    let crossing = a.shown.trial().crossing_time();
    let (width, height) = props.size;
    let v = m.viewport(width as f64, height as f64);
    let label = m.stage_label().render(lang);
    let learners: Vec<SearchMethod> = SearchMethod::ALL
        .into_iter()
        .filter(|x| m.methods.contains(x) || m.run(*x).is_some())
        .collect();
    let max_index = m.run(method).map_or(0, |r| r.rollouts().saturating_sub(1)) as u64;
    html! {
        <div class="ps-stage">
            <canvas ref={props.canvas.clone()} class={classes!("ps-stage-canvas", dragging.then_some("dragging"))}
                role="img" aria-label={label} style="touch-action: none;"
                data-time={f.time.to_string()} data-cup-x={f.hand.x.to_string()} data-cup-y={f.hand.y.to_string()}
                data-ball-x={f.ball.x.to_string()} data-ball-y={f.ball.y.to_string()}
                data-inside={f.inside.to_string()} data-taut={f.taut.to_string()}
                data-caught={a.shown.trial().caught.to_string()}
                data-crossed={f.crossing.is_some().to_string()}
                data-source={kind.kind()} data-learner={kind.method().map_or("", |m| m.name())}
                data-rollout={a.shown.rollout.map(|k| k.to_string()).unwrap_or_default()}
                data-playing={a.playing.to_string()} data-dragging={dragging.to_string()}
                data-scale={v.scale.to_string()} data-origin-x={v.origin_x.to_string()} data-origin-y={v.origin_y.to_string()}
                onpointerdown={on_down} onpointermove={on_move} onpointerup={on_up} onpointercancel={on_cancel}></canvas>
            <p class="hint ps-teach-hint">{tr(lang, "ps-teach-hint")}</p>
            <div class="buttons ps-anim-controls">
                <button type="button" class="primary" aria-pressed={a.playing.to_string()}
                    onclick={on_msg.reform(|_| PolicySearchMsg::TogglePlay)}>
                    { tr(lang, if a.playing { "ps-pause" } else { "ps-play" }) }</button>
                <button type="button" onclick={on_msg.reform(|_| PolicySearchMsg::Restart)}>{tr(lang, "ps-restart")}</button>
                <button type="button" disabled={crossing.is_none()} onclick={on_msg.reform(|_| PolicySearchMsg::SeekCrossing)}>
                    {tr(lang, "ps-seek-crossing")}</button>
                <label class="ps-inline" for="ps-speed">{tr(lang, "ps-speed")}</label>
                <select id="ps-speed" onchange={on_speed}>
                    { for SPEEDS.iter().map(|&s| html! {
                        <option value={s.to_string()} selected={s == a.speed}>{super::speed_text(lang, s)}</option>
                    }) }
                </select>
            </div>
            <div class="ps-show">
                <div class="param">
                    <label for="ps-show">{tr(lang, "ps-show")}</label>
                    <select id="ps-show" onchange={on_show}>
                        { for [("start", "ps-show-start"), ("best", "ps-show-best"), ("latest", "ps-show-latest"), ("rollout", "ps-show-rollout")]
                            .into_iter().map(|(value, id)| html! {
                                <option value={value} selected={shown_value(kind) == value}>{tr(lang, id)}</option>
                            }) }
                    </select>
                </div>
                <div class="param">
                    <label for="ps-show-learner">{tr(lang, "ps-show-learner")}</label>
                    <select id="ps-show-learner" onchange={on_learner} disabled={kind == Shown::Start}>
                        { for learners.iter().map(|&x| html! {
                            <option value={x.name()} selected={x == method}>{tr(lang, method_label(x))}</option>
                        }) }
                    </select>
                </div>
                if let Shown::Rollout(rm, _) = kind {
                    <RolloutField method={rm} index={index} max={max_index} on_msg={on_msg.clone()} />
                }
            </div>
            // A time past the end is the end (the lab clamps it).
            <NumberSlider id="ps-time" label={tr(lang, "ps-time")} min={0.0} max={duration} step={0.001}
                value={a.time} spec={NumberSpec::range(0.0, 1e6)} unit=" s"
                on_value={on_msg.reform(PolicySearchMsg::Seek)} on_invalid={on_msg.reform(PolicySearchMsg::BadInput)} />
            { formula(&m, lang) }
            <p class="ps-start-line">
                {m.start_line().render(lang)}{" "}
                <button type="button" disabled={!m.taught} onclick={on_msg.reform(|_| PolicySearchMsg::UseBuiltIn)}>
                    {tr(lang, "ps-use-builtin")}</button>
            </p>
        </div>
    }
}

/// The reward formula of the shown rollout with its numbers at t_c.
fn formula(m: &PolicySearchLab, lang: Lang) -> Html {
    let reached = m.stage().crossing.is_some();
    html! {
        <div class={classes!("ps-formula", reached.then_some("reached"))} aria-label={tr(lang, "ps-formula-heading")}>
            <h2>{tr(lang, "ps-formula-heading")}</h2>
            <p class="ps-formula-general">{tr(lang, "ps-formula-general")}</p>
            <p class="equation ps-equation">{m.formula().render(lang)}</p>
            <p class="ps-formula-note">{m.formula_note().render(lang)}</p>
        </div>
    }
}

#[derive(Properties, PartialEq)]
pub struct RolloutFieldProps {
    pub method: SearchMethod,
    pub index: usize,
    pub max: u64,
    pub on_msg: Callback<PolicySearchMsg>,
}

/// The rollout number: a component of its own, re-rendered only when its
/// numbers change (a re-render puts the typed value back).
#[component]
pub fn RolloutField(props: &RolloutFieldProps) -> Html {
    let lang = use_lang();
    let m = props.method;
    html! {
        <WholeField id="ps-show-index" label={tr(lang, "ps-show-index")} value={props.index as u64} min={0} max={props.max}
            on_value={props.on_msg.reform(move |k: u64| PolicySearchMsg::Show(Shown::Rollout(m, k as usize)))}
            on_invalid={props.on_msg.reform(PolicySearchMsg::BadInput)} />
    }
}
