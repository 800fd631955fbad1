//! The Plan view's exports for slides and handouts: the layout as text or
//! JSON, the utilities as CSV and LaTeX (the command line's own writers),
//! the grid as SVG and as a PNG drawn at 120 px a cell.

use super::editor::Export;
use crate::gridworld::layout;
use crate::plan::PlanLab;
use crate::report::GridReport;
use crate::solve;
use crate::ui::{draw, files};
use wasm_bindgen::JsCast;

/// Offers the current layout or its results as a file.
pub fn export(
    lab: &PlanLab,
    what: Export,
    annotated: bool,
    lang: crate::i18n::Lang,
) -> Result<(), wasm_bindgen::JsValue> {
    let g = &lab.problem.grid;
    let stem = crate::report::file_stem(g.name(), "layout");
    let decimals = lab.prefs.decimals;
    let solution = solve::Solution {
        utility: (*lab.display.utility).clone(),
        sweeps: lab.problem.solved.sweeps,
        residual: lab.problem.solved.residual,
        convergence: lab.problem.solved.convergence,
    };
    let report = GridReport::new(g, &lab.problem.model, &solution);
    match what {
        Export::Text => files::download_text(&format!("{stem}.txt"), "text/plain", &layout::print(g)),
        Export::Json => files::download_text(&format!("{stem}.json"), "application/json", &layout::to_json(g)),
        Export::Csv => files::download_text(
            &format!("{stem}-utilities.csv"),
            "text/csv",
            &report.to_csv(g, lab.prefs.coords),
        ),
        Export::Latex => files::download_text(
            &format!("{stem}-utilities.tex"),
            "text/x-tex",
            &report.to_latex(g, decimals),
        ),
        Export::Svg => files::download_text(
            &format!("{stem}.svg"),
            "image/svg+xml",
            &report.to_svg(g, annotated, annotated, decimals),
        ),
        Export::Png => {
            let document = web_sys::window().and_then(|w| w.document()).ok_or("no document")?;
            let canvas: web_sys::HtmlCanvasElement = document.create_element("canvas")?.dyn_into()?;
            let no_ties: Vec<Vec<usize>> = vec![Vec::new(); g.cells().len()];
            let pic = draw::grid::GridPicture {
                grid: g,
                utility: &lab.display.utility,
                ties: if annotated { &lab.display.greedy.ties } else { &no_ties },
                decimals,
                current: None,
                successors: &[],
                selected: None,
                hover: None,
                changed: &[],
                q: None,
                values: annotated,
                lang,
            };
            draw::grid::draw_grid_export(&canvas, &pic, 120.0)
                .map_err(|e| wasm_bindgen::JsValue::from_str(&e.to_string()))?;
            let url = canvas.to_data_url_with_type("image/png")?;
            files::download_url(&format!("{stem}.png"), &url)
        }
    }
}
