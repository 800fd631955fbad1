//! Inside inverse RL: the expert's state-visitation frequencies μ̃(s), the
//! learner's μ(s) (MaxEnt's soft-optimal policy, or the projection
//! method's mixture) and their difference — the gradient of MaxEnt's
//! objective with one-hot features, ∇ℓ = μ̃ − μ − λθ — side by side, and
//! the learning curve (MaxEnt's log-likelihood of the demonstrated actions,
//! the projection's distance).

use super::board::Board;
use super::chart::ObjectiveChart;
use super::{no_arrows, value_labels};
use crate::demos::lab::DemosLab;
use crate::i18n::{fmt_short, tr, Text};
use crate::irl::IrlMethod;
use crate::ui::hooks::{use_lang, LabHandle};
use std::rc::Rc;
use yew::prelude::*;

#[derive(Properties, PartialEq)]
pub struct InsideProps {
    pub lab: LabHandle<DemosLab>,
}

#[component]
pub fn InsideSection(props: &InsideProps) -> Html {
    let lang = use_lang();
    let lab = props.lab.borrow();
    let Some(g) = lab.grid().cloned() else { return html! {} };
    let n = g.cells().len();
    let method = lab.irl_config.method;
    let explain = match method {
        IrlMethod::MaxEnt => "demos-irl-explain-maxent",
        IrlMethod::Projection => "demos-irl-explain-projection",
    };
    let run = lab.irl();
    let version = lab.demos_version;
    let boards = run.map(|run| {
        let maps: [(&'static str, &'static str, &'static str, Vec<f64>); 3] = [
            (
                "demos-expert-visits",
                "demos-what-expert",
                "demos-expert",
                run.expert_visitation().to_vec(),
            ),
            (
                "demos-learner-visits",
                "demos-what-learner",
                "demos-learner",
                run.learner_visitation().to_vec(),
            ),
            (
                "demos-visits-difference",
                "demos-what-difference",
                "demos-difference",
                run.visitation_difference(),
            ),
        ];
        let arrows = Rc::new(no_arrows(n));
        maps.into_iter()
            .map(|(title, what, class, values)| {
                let labels = value_labels(lang, version, &g, what, &values, &[]);
                let data = Rc::new(vec![(
                    "data-value",
                    values.iter().map(|v| v.to_string()).collect::<Vec<String>>(),
                )]);
                let label = Text::new("demos-visits-label")
                    .arg("name", Text::verbatim(g.name()))
                    .arg("what", Text::new(title))
                    .render(lang);
                html! {
                    <section class={classes!("demos-board", class)} aria-label={tr(lang, title)}>
                        <h3>{tr(lang, title)}</h3>
                        <Board grid={g.clone()} utility={Rc::new(values)} greedy={arrows.clone()} decimals={2}
                            label={AttrValue::from(label)} cell_labels={labels} cell_data={data} />
                    </section>
                }
            })
            .collect::<Html>()
    });
    let history: Vec<f64> = lab.chart_values();
    let (title, x_label) = (
        tr(
            lang,
            match method {
                IrlMethod::MaxEnt => "demos-chart-title-maxent",
                IrlMethod::Projection => "demos-chart-title-projection",
            },
        ),
        tr(lang, "demos-chart-x"),
    );
    let chart_label = Text::new("demos-chart-label")
        .arg("title", title.as_str())
        .arg("n", history.len())
        .arg(
            "last",
            history
                .last()
                .map(|&v| fmt_short(lang, v))
                .unwrap_or_else(|| "—".into()),
        )
        .render(lang);
    html! {
        <section class="demos-inside" aria-labelledby="demos-inside-title">
            <h2 id="demos-inside-title">{tr(lang, "demos-inside-title")}</h2>
            <p class="demos-explain">{tr(lang, explain)}</p>
            if let Some(boards) = boards {
                <div class="demos-boards demos-triple">{boards}</div>
            } else {
                <p class="hint">{tr(lang, "demos-inside-empty")}</p>
            }
            <ObjectiveChart values={Rc::new(history)} title={title} x_label={x_label} label={chart_label} />
        </section>
    }
}
