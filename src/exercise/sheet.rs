//! Exercise sheets: a layout's questions with their answers, as Markdown or
//! as a LaTeX document, in a student version (blanks) and a solutions
//! version (the answers, each update worked out, the value tables).
//!
//! A sheet asks, for each chosen cell s (default: every non-terminal open
//! cell when there are at most [`MAX_DEFAULT_CELLS`], else the start):
//! 1. U₁(s), …, U_K(s) of synchronous value iteration from U₀ = 0;
//! 2. U*(s), the solution of the Bellman equation (solved as the notes do:
//!    the equation of π*(s), e.g. U*(3,1) = 0.8·[100 + 0.9·U*(3,2)] + 0.2·[0 +
//!    0.9·U*(3,1)] for the robot world);
//! 3. π*(s), the optimal action.
//!
//! Every answer is an [`Exercise`]'s expected value, so a sheet and the
//! checker agree. Cells are written in the sheet's [`CoordStyle`]; by
//! default as AIMA and the robot-world notes do: (column, row), 1-based
//! from the bottom left (the notes' s31 is (3,1)). The tables' row and
//! column headings count the same way, and every label a sheet prints
//! ("U₂(3,1)", "(3,1)") reads back to its cell with
//! [`CoordStyle::parse_cell`]. Answers are printed to
//! [`DEFAULT_DECIMALS`](super::DEFAULT_DECIMALS) decimals unless asked otherwise.

use super::check::{Exercise, Expected};
use super::question::{Ask, Question, Solver, Stage};
use super::worked::{short, style_label, Combine, WorkedUpdate};
use super::{ExerciseError, DEFAULT_DECIMALS};
use crate::gridworld::coords::CoordStyle;
use crate::gridworld::{Cell, Gridworld, NoiseModel, RewardConvention};
use crate::report::fmt_value;
use crate::solve;
use serde::Serialize;
use std::fmt::Write;

/// Default cells: every non-terminal open cell up to this many, else the start.
pub const MAX_DEFAULT_CELLS: usize = 12;
/// Most cells one sheet asks about.
pub const MAX_SHEET_CELLS: usize = 200;
/// Most sweeps a sheet asks about.
pub const MAX_SHEET_SWEEPS: usize = 20;

/// What a sheet contains.
#[derive(Debug, Clone, PartialEq)]
pub struct SheetOptions {
    /// U₁ … U_K are asked (0: no value-iteration questions).
    pub sweeps: usize,
    /// (row, col), 0-based from the top, each at most once; `None`: the default cells.
    pub cells: Option<Vec<(usize, usize)>>,
    /// Decimals of the answers.
    pub decimals: u8,
    /// How the sheet writes cells.
    pub coords: CoordStyle,
}

impl Default for SheetOptions {
    fn default() -> Self {
        SheetOptions {
            sweeps: 2,
            cells: None,
            decimals: DEFAULT_DECIMALS,
            coords: CoordStyle::AimaXy,
        }
    }
}

/// One part of a sheet: an instruction and its questions.
#[derive(Debug, Clone, PartialEq)]
pub struct Part {
    pub title: &'static str,
    pub exercises: Vec<Exercise>,
}

/// A sheet, built; render it with [`Sheet::to_markdown`] or [`Sheet::to_latex`].
#[derive(Debug, Clone, PartialEq)]
pub struct Sheet {
    grid: Gridworld,
    options: SheetOptions,
    cells: Vec<(usize, usize)>,
    parts: Vec<Part>,
}

/// One answer of a sheet, as the solutions print it.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SheetAnswer {
    /// "U₂(1,1)", "U*(3,1)", "π*(3,1)".
    pub quantity: String,
    pub row: usize,
    pub col: usize,
    pub expected: Expected,
}

impl Sheet {
    /// Builds the questions and their answers.
    pub fn new(grid: Gridworld, options: SheetOptions) -> Result<Self, ExerciseError> {
        if options.sweeps > MAX_SHEET_SWEEPS {
            return Err(ExerciseError::SheetSweeps(options.sweeps));
        }
        let cells = match &options.cells {
            Some(c) => c.clone(),
            None => default_cells(&grid),
        };
        if cells.len() > MAX_SHEET_CELLS {
            return Err(ExerciseError::SheetCells(cells.len()));
        }
        for (i, &(row, col)) in cells.iter().enumerate() {
            if cells[..i].contains(&(row, col)) {
                return Err(ExerciseError::SheetDuplicateCell { row, col });
            }
        }
        let question = |row, col, ask, stage| Question {
            row,
            col,
            ask,
            solver: Solver::ValueIteration,
            stage,
            decimals: options.decimals,
            tolerance: None,
        };
        let mut sweeps = Vec::new();
        let mut fixed = Vec::new();
        let mut arrows = Vec::new();
        for &(row, col) in &cells {
            for k in 1..=options.sweeps {
                sweeps.push(Exercise::new(
                    grid.clone(),
                    question(row, col, Ask::Utility, Stage::Sweep(k)),
                )?);
            }
            fixed.push(Exercise::new(
                grid.clone(),
                question(row, col, Ask::Utility, Stage::FixedPoint),
            )?);
            if !grid.cell(row, col).is_terminal() {
                arrows.push(Exercise::new(
                    grid.clone(),
                    question(row, col, Ask::GreedyAction, Stage::FixedPoint),
                )?);
            }
        }
        let mut parts = Vec::new();
        if !sweeps.is_empty() {
            parts.push(Part {
                title: "Value iteration by hand",
                exercises: sweeps,
            });
        }
        parts.push(Part {
            title: "The utilities of the optimal policy",
            exercises: fixed,
        });
        if !arrows.is_empty() {
            parts.push(Part {
                title: "The optimal policy",
                exercises: arrows,
            });
        }
        Ok(Sheet {
            grid,
            options,
            cells,
            parts,
        })
    }

    pub fn parts(&self) -> &[Part] {
        &self.parts
    }

    /// Every answer, in the order of the sheet.
    pub fn answers(&self) -> Vec<SheetAnswer> {
        let label = self.label();
        self.parts
            .iter()
            .flat_map(|p| p.exercises.iter())
            .map(|e| SheetAnswer {
                quantity: sheet_quantity(e, &label),
                row: e.question().row,
                col: e.question().col,
                expected: e.expected().clone(),
            })
            .collect()
    }

    fn decimals(&self) -> usize {
        usize::from(self.options.decimals)
    }

    /// Cells as the sheet writes them.
    fn label(&self) -> impl Fn(usize) -> String + '_ {
        style_label(&self.grid, self.options.coords)
    }

    /// The sheet as Markdown.
    pub fn to_markdown(&self, solutions: bool) -> String {
        let g = &self.grid;
        let style = self.options.coords;
        let label = self.label();
        let d = self.decimals();
        let mut out = String::new();
        let kind = if solutions { "solutions" } else { "exercises" };
        let _ = writeln!(out, "# {} — {kind}\n", g.name());
        out.push_str(&setting_text(g, style, false));
        out.push_str("\n\n");
        out.push_str(&markdown_layout(g, style));
        out.push('\n');
        let mut n = 0;
        for (i, part) in self.parts.iter().enumerate() {
            let _ = writeln!(out, "## {}. {}\n", i + 1, part.title);
            out.push_str(&self.instruction(part, false));
            out.push_str("\n\n");
            for e in &part.exercises {
                n += 1;
                let q = sheet_quantity(e, &label);
                if solutions {
                    let _ = writeln!(out, "{n}. Answer: **{q} = {}**\n", e.expected().show(d));
                    let _ = writeln!(out, "    ```text");
                    for line in self.worked(e).to_text(&label, d).lines() {
                        let _ = writeln!(out, "    {line}");
                    }
                    let _ = writeln!(out, "    ```\n");
                } else {
                    let _ = writeln!(out, "{n}. {q} = ______\n");
                }
            }
        }
        if solutions {
            let _ = writeln!(out, "## Tables\n");
            for (title, utility) in self.tables(false) {
                let _ = writeln!(out, "{title}:\n");
                out.push_str(&markdown_values(g, style, &utility, d));
                out.push('\n');
            }
        }
        out
    }

    /// The sheet as a LaTeX document (article class, amsmath).
    pub fn to_latex(&self, solutions: bool) -> String {
        let g = &self.grid;
        let style = self.options.coords;
        let label = self.label();
        let d = self.decimals();
        let mut out = String::new();
        let kind = if solutions { "Solutions" } else { "Exercises" };
        out.push_str("\\documentclass{article}\n\\usepackage{amsmath}\n\\usepackage{amssymb}\n");
        let _ = writeln!(out, "\\title{{{} --- {kind}}}", latex_escape(g.name()));
        out.push_str("\\date{}\n\\begin{document}\n\\maketitle\n\n");
        out.push_str(&setting_text(g, style, true));
        out.push_str("\n\n");
        out.push_str(&latex_layout(g, style));
        out.push('\n');
        for part in &self.parts {
            let _ = writeln!(out, "\\section{{{}}}", latex_escape(part.title));
            out.push_str(&self.instruction(part, true));
            out.push_str("\n\\begin{enumerate}\n");
            for e in &part.exercises {
                let q = latex_quantity(e, &label);
                if solutions {
                    let answer = match e.expected() {
                        Expected::Number(x) => fmt_value(*x, d),
                        Expected::Actions(a) => format!(
                            "\\text{{{}}}",
                            a.iter().map(|a| a.name()).collect::<Vec<_>>().join(" or ")
                        ),
                    };
                    let _ = writeln!(out, "\\item ${q} = {answer}$");
                    out.push_str(&self.worked(e).to_latex(&label, d));
                } else {
                    let _ = writeln!(out, "\\item ${q} = \\underline{{\\hspace{{6em}}}}$");
                }
            }
            out.push_str("\\end{enumerate}\n\n");
        }
        if solutions {
            out.push_str("\\section{Tables}\n");
            for (title, utility) in self.tables(true) {
                let _ = writeln!(out, "{title}:\n");
                out.push_str(&latex_values(g, style, &utility, d));
                out.push('\n');
            }
        }
        out.push_str("\\end{document}\n");
        out
    }

    /// What a part asks, in words.
    fn instruction(&self, part: &Part, latex: bool) -> String {
        let k = self.options.sweeps;
        let d = self.options.decimals;
        let m = |text: &str, tex: &str| if latex { format!("${tex}$") } else { text.to_string() };
        let sweeps = if k == 1 {
            "after sweep 1".to_string()
        } else {
            format!("after sweeps 1 to {k}")
        };
        match part.exercises.first().map(|e| (e.question().ask, e.question().stage)) {
            Some((Ask::Utility, Stage::Sweep(_))) => format!(
                "Value iteration starts from {} in every cell and computes each sweep's values from the previous sweep's only (synchronously). Give the utilities {sweeps}, to {d} decimals.",
                m("U₀ = 0", "U_0 = 0")
            ),
            Some((Ask::Utility, Stage::FixedPoint)) => format!(
                "Write the Bellman equation of each cell under its best action and solve the equations: what are the utilities {} of the states, to {d} decimals?",
                m("U*", "U^*")
            ),
            _ => format!(
                "Which action does the optimal policy {} choose in each cell (up, right, down or left)?",
                m("π*", "\\pi^*")
            ),
        }
    }

    /// The update a solution shows: sweep k's update; at the fixed point the
    /// equation of π*(s), as the notes solve it; for an arrow, the argmax.
    fn worked(&self, e: &Exercise) -> WorkedUpdate {
        let w = e.worked();
        if e.question().ask == Ask::Utility && e.question().stage == Stage::FixedPoint && !w.terminal {
            if let Some(&best) = w.best.first() {
                let model = self.grid.model();
                let record = solve::record(&model, e.state(), e.read_values());
                return WorkedUpdate::new(&self.grid, &record, Combine::Policy(best), Stage::FixedPoint, false);
            }
        }
        w.clone()
    }

    /// The value tables of the solutions: U₁ … U_K and U*.
    fn tables(&self, latex: bool) -> Vec<(String, Vec<f64>)> {
        let model = self.grid.model();
        let mut out = Vec::new();
        for k in 1..=self.options.sweeps {
            let name = if latex {
                format!("$U_{{{k}}}$")
            } else {
                format!("U{}", super::worked::subscript(k))
            };
            out.push((
                format!("{name} (after sweep {k})"),
                solve::value_iteration::sweeps(&model, k).utility,
            ));
        }
        if let Some(e) = self
            .parts
            .iter()
            .flat_map(|p| p.exercises.iter())
            .find(|e| e.question().stage == Stage::FixedPoint && e.question().ask == Ask::Utility)
        {
            let name = if latex { "$U^*$" } else { "U*" };
            out.push((format!("{name} (the fixed point)"), e.read_values().to_vec()));
        }
        out
    }

    /// The cells the sheet asks about.
    pub fn cells(&self) -> &[(usize, usize)] {
        &self.cells
    }
}

fn default_cells(grid: &Gridworld) -> Vec<(usize, usize)> {
    let open: Vec<(usize, usize)> = (0..grid.cells().len())
        .map(|i| grid.position(i))
        .filter(|&(r, c)| grid.cell(r, c).is_open())
        .collect();
    if open.len() <= MAX_DEFAULT_CELLS {
        open
    } else {
        vec![grid.start().unwrap_or(open[0])]
    }
}

/// "U₂(1,1)", "U*(3,1)", "π*(3,1)".
fn sheet_quantity(e: &Exercise, label: &dyn Fn(usize) -> String) -> String {
    match (e.question().ask, e.question().stage) {
        (Ask::GreedyAction, Stage::FixedPoint) => format!("π*{}", label(e.state())),
        _ => e.quantity(label),
    }
}

/// "U_{2}(1,1)", "U^{*}(3,1)", "\pi^{*}(3,1)".
fn latex_quantity(e: &Exercise, label: &dyn Fn(usize) -> String) -> String {
    let here = label(e.state());
    match (e.question().ask, e.question().stage) {
        (Ask::Utility, Stage::Sweep(k)) => format!("U_{{{k}}}{here}"),
        (Ask::Utility, Stage::FixedPoint) => format!("U^{{*}}{here}"),
        (Ask::GreedyAction, Stage::FixedPoint) => format!("\\pi^{{*}}{here}"),
        (Ask::GreedyAction, Stage::Sweep(k)) => format!("\\pi_{{{k}}}{here}"),
        (Ask::QValue(a), Stage::Sweep(k)) => format!("Q_{{{k}}}({here}, \\text{{{}}})", a.name()),
        (Ask::QValue(a), Stage::FixedPoint) => format!("Q^{{*}}({here}, \\text{{{}}})", a.name()),
    }
}

/// The layout's parameters in words (LaTeX: with its math).
fn setting_text(g: &Gridworld, style: CoordStyle, latex: bool) -> String {
    let p = g.params();
    let n = p.noise;
    let moves = if n == 0.0 {
        "every move goes where it is meant to".to_string()
    } else {
        match p.noise_model {
            NoiseModel::Perpendicular => format!(
                "a move goes where it is meant to with probability {}, and to each side (perpendicular) with {}",
                short(1.0 - n),
                short(n / 2.0)
            ),
            NoiseModel::Stay => format!(
                "a move goes where it is meant to with probability {}; with {} the agent stays where it is",
                short(1.0 - n),
                short(n)
            ),
            NoiseModel::Adjacent => format!(
                "a move lands in the current cell or any other adjacent open cell with probability {} each, and in the intended cell with the rest",
                short(n)
            ),
        }
    };
    let label = style_label(g, style);
    let m = |text: &str, tex: &str| if latex { format!("${tex}$") } else { text.to_string() };
    let esc = |t: &str| if latex { latex_escape(t) } else { t.to_string() };
    // A number in the text: in LaTeX in math mode, so that −0.04 is set with
    // a minus sign, not a hyphen.
    let num = |v: f64| m(&short(v), &short(v));
    let terminals: Vec<String> = (0..g.cells().len())
        .filter_map(|i| match g.cells()[i] {
            Cell::Terminal(v) => Some(format!("{} at {}", num(v), esc(&label(i)))),
            _ => None,
        })
        .collect();
    let terminals = if terminals.is_empty() {
        "none".to_string()
    } else {
        terminals.join(", ")
    };
    let own = g.cells().iter().any(|c| matches!(c, Cell::Reward(_)));
    let rewards =
        match p.convention {
            RewardConvention::State => format!(
                "{} {}{}{} a terminal t ends the episode with {} (terminals: {}). The Bellman equation: {}.",
                esc("Every non-terminal cell s has the reward"),
                m(
                    &format!("R(s) = {}", short(p.living_reward)),
                    &format!("R(s) = {}", short(p.living_reward))
                ),
                esc(if own {
                    " (the cells marked r… have their own)"
                } else {
                    ""
                }),
                esc(", collected when the agent is in it;"),
                m("U(t) = R(t)", "U(t) = R(t)"),
                terminals,
                m(
                    "U(s) = R(s) + γ max_a Σ_s' P(s'|s,a) U(s')",
                    "U(s) = R(s) + \\gamma \\max_a \\sum_{s'} P(s' \\mid s,a)\\, U(s')"
                )
            ),
            RewardConvention::Transition => {
                format!(
            "{}{}{} {} {}{}{}. The Bellman equation: {}.",
            esc("A move into a cell s' pays its reward r(s'): a terminal's reward ends the episode (terminals: "),
            terminals,
            esc("), and"),
            m("U(t) = 0", "U(t) = 0"),
            esc("; a move into any other cell pays the living reward "),
            num(p.living_reward),
            esc(if own { " (the cells marked r… pay their own)" } else { "" }),
            m(
                "U(s) = max_a Σ_s' P(s'|s,a) [r(s') + γ U(s')]",
                "U(s) = \\max_a \\sum_{s'} P(s' \\mid s,a)\\,[r(s') + \\gamma U(s')]"
            )
        )
            }
        }
        .replace("  ", " ")
        .replace(" ;", ";");
    let discount = m(
        &format!("γ = {}", short(p.discount)),
        &format!("\\gamma = {}", short(p.discount)),
    );
    format!(
        "The discount is {discount}. {} {} {}",
        esc(&format!(
            "{}; a move into a wall (#) or off the grid leaves the agent where it is.",
            capitalise(&moves)
        )),
        rewards,
        esc(match style {
            CoordStyle::AimaXy =>
                "Cells are written (column, row), counted from 1 at the bottom left (the notes' s31 is (3,1)).",
            CoordStyle::ZeroXy => "Cells are written (column, row), counted from 0 at the bottom left.",
            CoordStyle::RowCol => "Cells are written (row, column), counted from 1 at the top left.",
        })
    )
}

fn capitalise(s: &str) -> String {
    let mut c = s.chars();
    match c.next() {
        Some(f) => f.to_uppercase().collect::<String>() + c.as_str(),
        None => String::new(),
    }
}

/// The token of a cell in the sheet's picture of the layout.
fn cell_text(cell: Cell) -> String {
    match cell {
        Cell::Open => String::new(),
        Cell::Wall => "#".into(),
        Cell::Start => "S".into(),
        Cell::Terminal(v) => {
            if v > 0.0 {
                format!("+{}", short(v))
            } else {
                short(v)
            }
        }
        Cell::Reward(v) => format!("r{}", short(v)),
    }
}

fn markdown_layout(g: &Gridworld, style: CoordStyle) -> String {
    markdown_table(g, style, |r, c| cell_text(g.cell(r, c)))
}

fn markdown_values(g: &Gridworld, style: CoordStyle, u: &[f64], d: usize) -> String {
    markdown_table(g, style, |r, c| match g.cell(r, c) {
        Cell::Wall => "#".into(),
        _ => fmt_value(u[g.index(r, c)], d),
    })
}

/// A column's heading in `style`: the number a cell label of that column has.
fn column_heading(style: CoordStyle, c: usize) -> usize {
    match style {
        CoordStyle::AimaXy | CoordStyle::RowCol => c + 1,
        CoordStyle::ZeroXy => c,
    }
}

/// A row's heading in `style`: the number a cell label of that row has.
fn row_heading(g: &Gridworld, style: CoordStyle, r: usize) -> usize {
    match style {
        CoordStyle::AimaXy => g.rows() - r,
        CoordStyle::ZeroXy => g.rows() - 1 - r,
        CoordStyle::RowCol => r + 1,
    }
}

/// A table headed with the sheet's coordinates (the notes': columns 1.. from
/// the left, rows 1.. from the bottom).
fn markdown_table(g: &Gridworld, style: CoordStyle, text: impl Fn(usize, usize) -> String) -> String {
    let mut out = String::from("| |");
    for c in 0..g.cols() {
        let _ = write!(out, " {} |", column_heading(style, c));
    }
    out.push_str("\n|---|");
    out.push_str(&"---|".repeat(g.cols()));
    out.push('\n');
    for r in 0..g.rows() {
        let _ = write!(out, "| **{}** |", row_heading(g, style, r));
        for c in 0..g.cols() {
            let _ = write!(out, " {} |", text(r, c));
        }
        out.push('\n');
    }
    out
}

/// The layout's picture; numbers in math mode ("$-1$": a minus sign).
fn latex_layout(g: &Gridworld, style: CoordStyle) -> String {
    latex_table(g, style, |r, c| match g.cell(r, c) {
        Cell::Terminal(_) | Cell::Reward(_) => {
            let t = cell_text(g.cell(r, c));
            match t.strip_prefix('r') {
                Some(v) => format!("r${v}$"),
                None => format!("${t}$"),
            }
        }
        cell => latex_escape(&cell_text(cell)),
    })
}

/// The values; numbers in math mode ("$-0.0400$": a minus sign).
fn latex_values(g: &Gridworld, style: CoordStyle, u: &[f64], d: usize) -> String {
    latex_table(g, style, |r, c| match g.cell(r, c) {
        Cell::Wall => "\\#".into(),
        _ => format!("${}$", fmt_value(u[g.index(r, c)], d)),
    })
}

fn latex_table(g: &Gridworld, style: CoordStyle, text: impl Fn(usize, usize) -> String) -> String {
    let mut out = String::new();
    let _ = writeln!(
        out,
        "\\begin{{center}}\n\\begin{{tabular}}{{r|{}}}",
        "c|".repeat(g.cols())
    );
    let header: Vec<String> = (0..g.cols()).map(|c| column_heading(style, c).to_string()).collect();
    let _ = writeln!(out, " & {} \\\\ \\hline", header.join(" & "));
    for r in 0..g.rows() {
        let row: Vec<String> = (0..g.cols()).map(|c| text(r, c)).collect();
        let _ = writeln!(out, "{} & {} \\\\ \\hline", row_heading(g, style, r), row.join(" & "));
    }
    out.push_str("\\end{tabular}\n\\end{center}\n");
    out
}

/// Text for LaTeX: the special characters escaped, the notes' Greek letters
/// and symbols as math.
pub fn latex_escape(s: &str) -> String {
    let mut out = String::new();
    for ch in s.chars() {
        match ch {
            '&' | '%' | '$' | '#' | '_' | '{' | '}' => {
                out.push('\\');
                out.push(ch)
            }
            '\\' => out.push_str("\\textbackslash{}"),
            '~' => out.push_str("\\textasciitilde{}"),
            '^' => out.push_str("\\textasciicircum{}"),
            'γ' => out.push_str("$\\gamma$"),
            'π' => out.push_str("$\\pi$"),
            'Σ' => out.push_str("$\\Sigma$"),
            '×' => out.push_str("$\\times$"),
            '·' => out.push_str("$\\cdot$"),
            '→' => out.push_str("$\\rightarrow$"),
            '←' => out.push_str("$\\leftarrow$"),
            '′' => out.push('\''),
            '−' => out.push('-'),
            '…' => out.push_str("\\ldots{}"),
            '—' => out.push_str("---"),
            '–' => out.push_str("--"),
            '¼' => out.push_str("$\\frac14$"),
            '₀'..='₉' => {
                let _ = write!(out, "$_{}$", ch as u32 - '₀' as u32);
            }
            c if c.is_ascii() || c.is_alphabetic() => out.push(c),
            _ => out.push('?'),
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn latex_text_is_escaped() {
        assert_eq!(latex_escape("80 % & #1_a {x}"), "80 \\% \\& \\#1\\_a \\{x\\}");
        assert_eq!(latex_escape("γ = 0.9, U₀"), "$\\gamma$ = 0.9, U$_0$");
        assert_eq!(
            latex_escape("a~b^c\\"),
            "a\\textasciitilde{}b\\textasciicircum{}c\\textbackslash{}"
        );
    }
}
