//! The Learn view's live charts: return per episode (with its moving
//! average) and the RMS error against the true values, one curve per
//! learner. Drawing waits for the next animation frame, so a run redraws
//! them at most once per frame.

use crate::i18n::{tr, Text};
use crate::series::window_for;
use crate::ui::draw::learning::{draw_returns, draw_rms, Curve, COLOURS};
use crate::ui::draw::Labels;
use crate::ui::hooks::{now_ms, use_lang, use_next_frame, use_size};
use std::rc::Rc;
use web_sys::HtmlCanvasElement;
use yew::prelude::*;

/// One learner's series.
#[derive(Debug, Clone, PartialEq)]
pub struct LearnerSeries {
    pub label: AttrValue,
    pub returns: Rc<Vec<f64>>,
    pub rms: Rc<Vec<f64>>,
}

#[derive(Properties, PartialEq)]
pub struct LearnChartsProps {
    pub series: Rc<Vec<LearnerSeries>>,
    /// The name of the values the RMS error is measured against.
    pub reference: AttrValue,
}

#[component]
pub fn LearnCharts(props: &LearnChartsProps) -> Html {
    let section = use_node_ref();
    let returns = use_node_ref();
    let rms = use_node_ref();
    let next_frame = use_next_frame();
    let lang = use_lang();
    let size_tick = use_size(section.clone());
    {
        let (section, returns, rms) = (section.clone(), returns.clone(), rms.clone());
        use_effect_with(
            (props.series.clone(), props.reference.clone(), size_tick, lang),
            move |(series, reference, _, lang)| {
                let (series, reference, lang) = (series.clone(), reference.clone(), *lang);
                next_frame.schedule(move || {
                    let longest = series.iter().map(|s| s.returns.len()).max().unwrap_or(0);
                    let returns_title = Text::new("chart-returns-title")
                        .arg("window", window_for(longest))
                        .render(lang);
                    let rms_title = Text::new("chart-rms-title")
                        .arg("reference", reference.as_str())
                        .render(lang);
                    let x = tr(lang, "chart-episode");
                    let t0 = now_ms();
                    let curves = |pick: fn(&LearnerSeries) -> &[f64]| -> Vec<Curve> {
                        series
                            .iter()
                            .enumerate()
                            .map(|(i, s)| Curve {
                                label: s.label.as_str(),
                                values: pick(s),
                                colour: COLOURS[i % 2],
                            })
                            .collect()
                    };
                    if let Some(el) = returns.cast::<HtmlCanvasElement>() {
                        if let Err(e) = draw_returns(
                            &el,
                            &curves(|s| s.returns.as_slice()),
                            Labels {
                                title: &returns_title,
                                x: &x,
                            },
                        ) {
                            web_sys::console::error_1(&format!("drawing the return chart failed: {e}").into());
                        }
                    }
                    if let Some(el) = rms.cast::<HtmlCanvasElement>() {
                        if let Err(e) = draw_rms(
                            &el,
                            &curves(|s| s.rms.as_slice()),
                            Labels {
                                title: &rms_title,
                                x: &x,
                            },
                        ) {
                            web_sys::console::error_1(&format!("drawing the RMS chart failed: {e}").into());
                        }
                    }
                    if let Some(el) = section.cast::<web_sys::Element>() {
                        let _ = el.set_attribute("data-draw-ms", &format!("{:.2}", now_ms() - t0));
                        let n = series.first().map(|s| s.returns.len()).unwrap_or(0);
                        let _ = el.set_attribute("data-drawn-points", &n.to_string());
                    }
                });
            },
        );
    }
    let n = props.series.first().map(|s| s.returns.len()).unwrap_or(0);
    html! {
        <section class="charts learn-charts" aria-label={tr(lang, "chart-learning-curves")} ref={section}>
            <canvas ref={returns} class="chart" id="returns-chart" role="img" data-points={n.to_string()}
                aria-label={Text::new("chart-returns-label").arg("n", n).render(lang)}></canvas>
            <canvas ref={rms} class="chart" id="rms-chart" role="img" data-points={n.to_string()}
                aria-label={Text::new("chart-rms-label").arg("reference", props.reference.as_str()).arg("n", n).render(lang)}></canvas>
        </section>
    }
}
