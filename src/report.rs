//! Results on a grid as a person reads them: the JSON object the command
//! line prints, a text table, CSV and a LaTeX `tabular`. The web app's exports
//! use the same functions, so a handout made from the page and one made
//! from `rl-lab solve` agree.

use crate::gridworld::coords::CoordStyle;
use crate::gridworld::{Action, Cell, GridModel, Gridworld, RewardConvention};
use crate::i18n::{localise_number, tr, Lang, Text};
use crate::solve::{self, Solution};
use serde::Serialize;
use std::fmt::Write;

/// Q(s, a) of one cell, by action name.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct CellQ {
    pub up: f64,
    pub right: f64,
    pub down: f64,
    pub left: f64,
}

impl CellQ {
    pub fn get(&self, a: Action) -> f64 {
        match a {
            Action::Up => self.up,
            Action::Right => self.right,
            Action::Down => self.down,
            Action::Left => self.left,
        }
    }
}

/// What `rl-lab solve --format json` prints. Rows are top first.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct GridReport {
    pub rows: usize,
    pub cols: usize,
    /// U per cell; `None` (JSON null) for walls.
    pub utilities: Vec<Vec<Option<f64>>>,
    /// π per cell; `None` for walls and terminals.
    pub policy: Vec<Vec<Option<Action>>>,
    /// Q per cell; `None` for walls and terminals.
    pub q_values: Vec<Vec<Option<CellQ>>>,
    pub sweeps: usize,
    pub residual: f64,
    pub converged: bool,
    /// Tied greedy actions per cell (not in the JSON; used by the table).
    #[serde(skip)]
    pub ties: Vec<Vec<Vec<Action>>>,
}

impl GridReport {
    /// The report of utilities `utility` on `grid`, with the greedy policy
    /// and the Q values they imply.
    pub fn new(grid: &Gridworld, model: &GridModel, solution: &Solution) -> Self {
        let u = &solution.utility;
        let greedy = solve::greedy(model, u);
        let (rows, cols) = (grid.rows(), grid.cols());
        let at = |r: usize, c: usize| grid.index(r, c);
        let utilities = grid_of(rows, cols, at, |s| (!model.is_wall(s)).then(|| u[s]));
        let policy = grid_of(rows, cols, at, |s| greedy.action[s].map(Action::from_index));
        let q_values = grid_of(rows, cols, at, |s| {
            model.is_open(s).then(|| {
                let q = model.q_all(s, u);
                CellQ {
                    up: q[0],
                    right: q[1],
                    down: q[2],
                    left: q[3],
                }
            })
        });
        let ties = (0..rows)
            .map(|r| {
                (0..cols)
                    .map(|c| greedy.ties[at(r, c)].iter().map(|&a| Action::from_index(a)).collect())
                    .collect()
            })
            .collect();
        GridReport {
            rows,
            cols,
            utilities,
            policy,
            q_values,
            sweeps: solution.sweeps,
            residual: solution.residual,
            converged: solution.converged(),
            ties,
        }
    }

    pub fn to_json(&self) -> String {
        serde_json::to_string(self).expect("a report of numbers and strings always serialises")
    }

    /// The grid as a person reads it: values with arrows, `#####` walls,
    /// terminals in brackets, `S` after the start cell's value. Columns and
    /// rows are headed in `coords`' notation, so the cell under "x 3" in the
    /// row "y 3" is (3,3) — the label a sheet prints, and `--cell` reads.
    /// Under the transition convention a terminal's U is 0 and its reward
    /// comes on entering: it shows that reward, `[r = −100.000]`, so a cliff
    /// and a goal do not look alike.
    pub fn to_table(&self, grid: &Gridworld, decimals: usize, coords: CoordStyle) -> String {
        let transition = grid.params().convention == RewardConvention::Transition;
        let cells: Vec<Vec<String>> = (0..self.rows)
            .map(|r| {
                (0..self.cols)
                    .map(|c| match grid.cell(r, c) {
                        Cell::Wall => "#####".to_string(),
                        Cell::Terminal(_) if transition => {
                            format!("[r = {}]", fmt_value(grid.cell_reward(r, c), decimals))
                        }
                        Cell::Terminal(_) => format!("[{}]", fmt_value(self.utilities[r][c].unwrap_or(0.0), decimals)),
                        cell => {
                            let arrows: String = self.ties[r][c].iter().map(|a| a.arrow()).collect();
                            let start = if cell == Cell::Start { " S" } else { "" };
                            format!(
                                "{} {arrows}{start}",
                                fmt_value(self.utilities[r][c].unwrap_or(0.0), decimals)
                            )
                        }
                    })
                    .collect()
            })
            .collect();
        let width = cells
            .iter()
            .flatten()
            .map(|s| s.chars().count())
            .max()
            .unwrap_or(5)
            .max(6);
        let (col_head, row_head) = headings(grid, coords);
        let label_width = row_head.iter().map(|h| h.chars().count()).max().unwrap_or(0);
        let mut out = String::new();
        let _ = write!(out, "{:label_width$}", "");
        for head in &col_head {
            let _ = write!(out, "  {head:<width$}");
        }
        out.truncate(out.trim_end().len());
        out.push('\n');
        for (row, head) in cells.iter().zip(&row_head) {
            let _ = write!(out, "{head:<label_width$}");
            for cell in row {
                let pad = width - cell.chars().count();
                let _ = write!(out, "  {cell}{}", " ".repeat(pad));
            }
            out.truncate(out.trim_end().len());
            out.push('\n');
        }
        if transition && grid.cells().iter().any(|c| c.is_terminal()) {
            out.push_str(
                "\n[r = …]: a terminal's reward, paid on entering it (transition convention; its own U is 0)\n",
            );
        }
        out
    }

    /// Every cell as CSV, one line each, top row first, with a header:
    /// `cell` (its label in `coords`' notation), `row` and `col` (0-based
    /// from the top), `type` (open, start, wall, terminal), `utility` (empty
    /// for walls), `policy` (the greedy action; ties joined with `|`; empty
    /// for walls and terminals) and the four Q values.
    pub fn to_csv(&self, grid: &Gridworld, coords: CoordStyle) -> String {
        let mut out = String::from("cell,row,col,type,utility,policy,q_up,q_right,q_down,q_left\n");
        for r in 0..self.rows {
            for c in 0..self.cols {
                let kind = match grid.cell(r, c) {
                    Cell::Wall => "wall",
                    Cell::Start => "start",
                    Cell::Terminal(_) => "terminal",
                    _ => "open",
                };
                let utility = self.utilities[r][c].map(|v| format!("{v}")).unwrap_or_default();
                let policy = self.ties[r][c].iter().map(|a| a.name()).collect::<Vec<_>>().join("|");
                let q = match self.q_values[r][c] {
                    Some(q) => format!("{},{},{},{}", q.up, q.right, q.down, q.left),
                    None => ",,,".to_string(),
                };
                let _ = writeln!(
                    out,
                    "\"{}\",{r},{c},{kind},{utility},{policy},{q}",
                    coords.format(grid, r, c)
                );
            }
        }
        out
    }

    /// Utilities and arrows as a LaTeX `tabular`; walls shaded with `\rule`.
    pub fn to_latex(&self, grid: &Gridworld, decimals: usize) -> String {
        let mut out = String::new();
        let _ = writeln!(out, "% {} (rl-lab)", latex_escape(grid.name()));
        let _ = writeln!(out, "\\begin{{tabular}}{{|{}}}", "c|".repeat(self.cols));
        out.push_str("\\hline\n");
        for r in 0..self.rows {
            let row: Vec<String> = (0..self.cols)
                .map(|c| match grid.cell(r, c) {
                    Cell::Wall => "\\rule{2.5em}{1em}".to_string(),
                    // Numbers in math mode: "$-0.04$" sets a minus sign, not a hyphen.
                    Cell::Terminal(_) => format!(
                        "$\\mathbf{{{}}}$",
                        fmt_value(self.utilities[r][c].unwrap_or(0.0), decimals)
                    ),
                    _ => {
                        let arrows: Vec<&str> = self.ties[r][c].iter().map(|a| latex_arrow(*a)).collect();
                        format!(
                            "${}$ ${}$",
                            fmt_value(self.utilities[r][c].unwrap_or(0.0), decimals),
                            arrows.join("")
                        )
                    }
                })
                .collect();
            let _ = writeln!(out, "{} \\\\ \\hline", row.join(" & "));
        }
        out.push_str("\\end{tabular}\n");
        out
    }
}

impl GridReport {
    /// The grid as an SVG picture for slides: cells coloured by utility,
    /// optionally with the values and the greedy arrows (all ties).
    pub fn to_svg(&self, grid: &Gridworld, values: bool, arrows: bool, decimals: usize) -> String {
        const CELL: f64 = 80.0;
        const GAP: f64 = 3.0;
        let (w, h) = (self.cols as f64 * CELL + GAP, self.rows as f64 * CELL + GAP);
        let scale = crate::palette::scale(self.utilities.iter().flatten().flatten().copied());
        let mut out = String::new();
        let _ = writeln!(
            out,
            r#"<svg xmlns="http://www.w3.org/2000/svg" width="{w}" height="{h}" viewBox="0 0 {w} {h}" font-family="sans-serif">"#
        );
        let _ = writeln!(out, "<title>{}</title>", xml_escape(grid.name()));
        let _ = writeln!(out, r##"<rect width="{w}" height="{h}" fill="#2e3035"/>"##);
        for r in 0..self.rows {
            for c in 0..self.cols {
                let cell = grid.cell(r, c);
                if cell.is_wall() {
                    continue;
                }
                let (x, y, s) = (GAP + c as f64 * CELL, GAP + r as f64 * CELL, CELL - GAP);
                let u = self.utilities[r][c].unwrap_or(0.0);
                let ink = if crate::palette::light_text(u, scale) {
                    "#ffffff"
                } else {
                    "#1d1d1f"
                };
                let _ = writeln!(
                    out,
                    r#"<rect x="{x}" y="{y}" width="{s}" height="{s}" fill="{}"/>"#,
                    crate::palette::fill(u, scale)
                );
                if let Cell::Terminal(reward) = cell {
                    let _ = writeln!(
                        out,
                        r#"<rect x="{}" y="{}" width="{}" height="{}" fill="none" stroke="{ink}" stroke-opacity="0.6" stroke-width="2.5"/>"#,
                        x + s * 0.08,
                        y + s * 0.08,
                        s * 0.84,
                        s * 0.84
                    );
                    let _ = writeln!(
                        out,
                        r#"<text x="{}" y="{}" font-size="11" font-weight="700" text-anchor="middle" fill="{ink}">{reward:+}</text>"#,
                        x + s / 2.0,
                        y + s * 0.82
                    );
                }
                if arrows {
                    for a in &self.ties[r][c] {
                        let pts: [(f64, f64); 3] = match a {
                            Action::Up => [(50.0, 5.0), (39.0, 19.0), (61.0, 19.0)],
                            Action::Right => [(95.0, 50.0), (81.0, 39.0), (81.0, 61.0)],
                            Action::Down => [(50.0, 95.0), (39.0, 81.0), (61.0, 81.0)],
                            Action::Left => [(5.0, 50.0), (19.0, 39.0), (19.0, 61.0)],
                        };
                        let p: Vec<String> = pts
                            .iter()
                            .map(|(px, py)| format!("{:.1},{:.1}", x + px * s / 100.0, y + py * s / 100.0))
                            .collect();
                        let _ = writeln!(
                            out,
                            r#"<polygon points="{}" fill="{ink}" fill-opacity="0.85"/>"#,
                            p.join(" ")
                        );
                    }
                }
                if cell == Cell::Start {
                    let _ = writeln!(
                        out,
                        r#"<text x="{}" y="{}" font-size="11" font-weight="700" fill="{ink}">S</text>"#,
                        x + 5.0,
                        y + 13.0
                    );
                }
                if values {
                    let _ = writeln!(
                        out,
                        r#"<text x="{}" y="{}" font-size="17" font-weight="650" text-anchor="middle" dominant-baseline="middle" fill="{ink}">{}</text>"#,
                        x + s / 2.0,
                        y + s / 2.0,
                        fmt_value(u, decimals)
                    );
                }
            }
        }
        out.push_str("</svg>\n");
        out
    }
}

fn xml_escape(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

fn grid_of<T>(rows: usize, cols: usize, at: impl Fn(usize, usize) -> usize, f: impl Fn(usize) -> T) -> Vec<Vec<T>> {
    (0..rows).map(|r| (0..cols).map(|c| f(at(r, c))).collect()).collect()
}

fn latex_arrow(a: Action) -> &'static str {
    match a {
        Action::Up => "\\uparrow",
        Action::Right => "\\rightarrow",
        Action::Down => "\\downarrow",
        Action::Left => "\\leftarrow",
    }
}

/// Column and row headings of a table in `coords`' notation: "x 1" … and
/// "y 3" … (the notes' (x,y) from the bottom left), or "col 1" and "row 1".
fn headings(grid: &Gridworld, coords: CoordStyle) -> (Vec<String>, Vec<String>) {
    let (rows, cols) = (grid.rows(), grid.cols());
    match coords {
        CoordStyle::AimaXy => (
            (0..cols).map(|c| format!("x {}", c + 1)).collect(),
            (0..rows).map(|r| format!("y {}", rows - r)).collect(),
        ),
        CoordStyle::ZeroXy => (
            (0..cols).map(|c| format!("x {c}")).collect(),
            (0..rows).map(|r| format!("y {}", rows - 1 - r)).collect(),
        ),
        CoordStyle::RowCol => (
            (0..cols).map(|c| format!("col {}", c + 1)).collect(),
            (0..rows).map(|r| format!("row {}", r + 1)).collect(),
        ),
    }
}

fn latex_escape(s: &str) -> String {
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
            _ => out.push(ch),
        }
    }
    out
}

/// The cells' spoken labels (their accessible names on the page: "row 3,
/// column 1, start: utility 0.705, best action up") in one language: the
/// messages (`cell-*` in the catalogue) formatted once with markers in their
/// slots, and filled in per cell. The page rewrites a 30 × 30 grid's 900
/// labels on every slider move, and three Fluent formats a cell were among
/// the largest costs in a CPU profile of that redraw.
#[derive(Debug, Clone)]
pub struct CellLabels {
    lang: Lang,
    wall: Template,
    terminal: Template,
    open: Template,
    hidden: Template,
    own_reward: Template,
    own_start: String,
    best: Template,
    or: String,
    actions: [String; 4],
}

/// A message with its slots (`\u{1}`, `\u{2}`, … in the formatted text) as pieces.
#[derive(Debug, Clone)]
struct Template(Vec<Piece>);

#[derive(Debug, Clone)]
enum Piece {
    Text(String),
    Slot(usize),
}

impl Template {
    /// `id` formatted with slot k's marker (char k + 1) as argument `args[k]`.
    fn new(lang: Lang, id: &'static str, args: &[&'static str]) -> Template {
        let markers: Vec<String> = (0..args.len()).map(|k| char::from(k as u8 + 1).to_string()).collect();
        let text = args
            .iter()
            .zip(&markers)
            .fold(Text::new(id), |t, (name, m)| t.arg(name, m.clone()))
            .render(lang);
        let mut pieces = Vec::new();
        let mut literal = String::new();
        for ch in text.chars() {
            match (ch as usize).checked_sub(1).filter(|k| *k < args.len()) {
                Some(k) => {
                    if !literal.is_empty() {
                        pieces.push(Piece::Text(std::mem::take(&mut literal)));
                    }
                    pieces.push(Piece::Slot(k));
                }
                None => literal.push(ch),
            }
        }
        if !literal.is_empty() {
            pieces.push(Piece::Text(literal));
        }
        Template(pieces)
    }

    fn fill(&self, out: &mut String, values: &[&str]) {
        for piece in &self.0 {
            match piece {
                Piece::Text(t) => out.push_str(t),
                Piece::Slot(k) => out.push_str(values[*k]),
            }
        }
    }
}

impl CellLabels {
    pub fn new(lang: Lang) -> CellLabels {
        CellLabels {
            lang,
            wall: Template::new(lang, "cell-wall", &["row", "col"]),
            terminal: Template::new(lang, "cell-terminal", &["row", "col", "reward", "u"]),
            open: Template::new(lang, "cell-open", &["row", "col", "own", "u", "best"]),
            hidden: Template::new(lang, "cell-open-hidden", &["row", "col", "own", "best"]),
            own_reward: Template::new(lang, "cell-own-reward", &["reward"]),
            own_start: tr(lang, "cell-own-start"),
            best: Template::new(lang, "cell-best", &["actions"]),
            or: format!(" {} ", tr(lang, "word-or")),
            actions: std::array::from_fn(|a| tr(lang, Action::from_index(a).label())),
        }
    }

    /// The label of the cell at (`r`, `c`) with utility `value` (NaN:
    /// hidden) and best actions `ties`.
    pub fn label(&self, g: &Gridworld, r: usize, c: usize, value: f64, ties: &[usize]) -> String {
        let mut out = String::new();
        self.write_label(&mut out, &mut LabelScratch::default(), g, r, c, value, ties);
        out
    }

    /// Writes [`CellLabels::label`] into `out` (cleared first), with the
    /// pieces formatted in `scratch`: no allocation once the buffers have
    /// grown to a label's size.
    #[allow(clippy::too_many_arguments)]
    pub fn write_label(
        &self,
        out: &mut String,
        scratch: &mut LabelScratch,
        g: &Gridworld,
        r: usize,
        c: usize,
        value: f64,
        ties: &[usize],
    ) {
        use std::fmt::Write;
        let lang = self.lang;
        out.clear();
        let LabelScratch { row, col, own, u, best } = scratch;
        for s in [&mut *row, &mut *col, &mut *own, &mut *u, &mut *best] {
            s.clear();
        }
        let _ = write!(row, "{}", r + 1);
        let _ = write!(col, "{}", c + 1);
        let signed = |out: &mut String, v: f64| {
            let _ = write!(out, "{v:+}");
            if lang.decimal_separator() != '.' {
                *out = localise_number(lang, out);
            }
        };
        match g.cell(r, c) {
            Cell::Wall => self.wall.fill(out, &[row.as_str(), col.as_str()]),
            Cell::Terminal(reward) => {
                signed(own, reward);
                crate::i18n::push_num(u, lang, value, 3);
                self.terminal
                    .fill(out, &[row.as_str(), col.as_str(), own.as_str(), u.as_str()]);
            }
            cell => {
                match cell {
                    Cell::Reward(rw) => {
                        signed(u, rw);
                        self.own_reward.fill(own, &[u.as_str()]);
                        u.clear();
                    }
                    Cell::Start => own.push_str(&self.own_start),
                    _ => {}
                }
                if !ties.is_empty() {
                    // The names joined by " or ", in `u` for the moment.
                    for (k, &a) in ties.iter().enumerate() {
                        if k > 0 {
                            u.push_str(&self.or);
                        }
                        u.push_str(&self.actions[a % 4]);
                    }
                    self.best.fill(best, &[u.as_str()]);
                    u.clear();
                }
                if value.is_nan() {
                    self.hidden
                        .fill(out, &[row.as_str(), col.as_str(), own.as_str(), best.as_str()]);
                } else {
                    crate::i18n::push_num(u, lang, value, 3);
                    self.open.fill(
                        out,
                        &[row.as_str(), col.as_str(), own.as_str(), u.as_str(), best.as_str()],
                    );
                }
            }
        }
    }
}

/// Reused buffers for [`CellLabels::write_label`].
#[derive(Debug, Default)]
pub struct LabelScratch {
    row: String,
    col: String,
    own: String,
    u: String,
    best: String,
}

/// A file-name-friendly form of a name, for downloads: ASCII letters and
/// digits in lower case, every other run of characters one `-`
/// ("Cliff walking (Example 6.6)" → "cliff-walking-example-6-6"), and
/// `fallback` when nothing is left.
pub fn file_stem(name: &str, fallback: &str) -> String {
    let mapped: String = name
        .chars()
        .map(|c| {
            if c.is_ascii_alphanumeric() {
                c.to_ascii_lowercase()
            } else {
                '-'
            }
        })
        .collect();
    let stem = mapped
        .split('-')
        .filter(|p| !p.is_empty())
        .collect::<Vec<_>>()
        .join("-");
    if stem.is_empty() {
        fallback.to_string()
    } else {
        stem
    }
}

/// A value with `decimals` places; never prints `-0.00`.
pub fn fmt_value(v: f64, decimals: usize) -> String {
    crate::decimal::fixed(v, decimals)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::gridworld::presets;
    use crate::i18n::fmt_num;
    use crate::solve::{value_iteration, Stopping, SweepMode};

    /// The label as the catalogue's messages give it, one Fluent format per
    /// message: what [`CellLabels`] must print.
    fn label_by_fluent(g: &Gridworld, r: usize, c: usize, value: f64, ties: &[usize], lang: Lang) -> String {
        let (row, col) = (r + 1, c + 1);
        let u = fmt_num(lang, value, 3);
        let signed = |v: f64| localise_number(lang, &format!("{v:+}"));
        match g.cell(r, c) {
            Cell::Wall => Text::new("cell-wall").arg("row", row).arg("col", col).render(lang),
            Cell::Terminal(reward) => Text::new("cell-terminal")
                .arg("row", row)
                .arg("col", col)
                .arg("reward", signed(reward))
                .arg("u", u)
                .render(lang),
            cell => {
                let own = match cell {
                    Cell::Reward(rw) => Text::new("cell-own-reward").arg("reward", signed(rw)),
                    Cell::Start => Text::new("cell-own-start"),
                    _ => Text::empty(),
                };
                let best = if ties.is_empty() {
                    Text::empty()
                } else {
                    let or = format!(" {} ", tr(lang, "word-or"));
                    let names: Vec<String> = ties.iter().map(|&a| tr(lang, Action::from_index(a).label())).collect();
                    Text::new("cell-best").arg("actions", names.join(&or))
                };
                Text::new(if value.is_nan() {
                    "cell-open-hidden"
                } else {
                    "cell-open"
                })
                .arg("row", row)
                .arg("col", col)
                .arg("own", own)
                .arg("u", u)
                .arg("best", best)
                .render(lang)
            }
        }
    }

    #[test]
    fn file_stems_keep_letters_and_digits_and_fall_back_when_nothing_is_left() {
        assert_eq!(file_stem("AIMA 4x3", "layout"), "aima-4x3");
        assert_eq!(
            file_stem("Cliff walking (Example 6.6)", "layout"),
            "cliff-walking-example-6-6"
        );
        assert_eq!(file_stem("  Größe — 2 ", "layout"), "gr-e-2");
        assert_eq!(file_stem("", "layout"), "layout");
        assert_eq!(file_stem("***", "gridworld"), "gridworld");
    }

    #[test]
    fn the_cells_labels_are_the_catalogues_messages_in_every_language() {
        // Every kind of cell: wall, terminals, a reward cell, the start, plain.
        let g = crate::gridworld::layout::parse("S . r-2 +1\n. # . -1\n. . . .").unwrap();
        let big = crate::gridworld::layout::parse(&format!("{}\n", vec!["."; 1000].join(" "))).unwrap();
        let ties: [&[usize]; 4] = [&[], &[0], &[1, 3], &[0, 1, 2, 3]];
        for lang in Lang::ALL {
            let labels = CellLabels::new(lang);
            for r in 0..g.rows() {
                for c in 0..g.cols() {
                    for (k, t) in ties.iter().enumerate() {
                        for value in [0.705, -1.0, f64::NAN, -0.0004, 12.5] {
                            let t: &[usize] = if g.cell(r, c).is_open() { t } else { &[] };
                            let want = label_by_fluent(&g, r, c, value, t, lang);
                            assert_eq!(labels.label(&g, r, c, value, t), want, "{lang:?} ({r}, {c}) ties {k}");
                        }
                    }
                }
            }
            // Column 1000: numbers as Fluent prints them.
            assert_eq!(
                labels.label(&big, 0, 999, 0.5, &[2]),
                label_by_fluent(&big, 0, 999, 0.5, &[2], lang)
            );
        }
    }

    #[test]
    fn table_csv_and_latex_of_aima() {
        let g = presets::find("aima-4x3").unwrap().layout();
        let m = g.model();
        let s = value_iteration::solve(&m, SweepMode::Synchronous, &Stopping::default());
        let r = GridReport::new(&g, &m, &s);
        let table = r.to_table(&g, 3, CoordStyle::RowCol);
        assert!(table.contains("0.705 ↑ S"), "{table}");
        assert!(table.contains("#####"), "{table}");
        assert!(table.contains("[1.000]") && table.contains("[-1.000]"), "{table}");
        assert!(
            table.starts_with("       col 1") && table.contains("\nrow 3  0.705"),
            "{table}"
        );
        // The notes' notation: the start is (1,1), in column x 1 of row y 1.
        let notes = r.to_table(&g, 3, CoordStyle::AimaXy);
        assert!(
            notes.starts_with("     x 1") && notes.contains("\ny 1  0.705 ↑ S"),
            "{notes}"
        );
        assert!(notes.lines().nth(1).unwrap().starts_with("y 3"), "{notes}");
        let csv = r.to_csv(&g, CoordStyle::AimaXy);
        assert_eq!(csv.lines().count(), 1 + 12);
        assert!(
            csv.starts_with("cell,row,col,type,utility,policy,q_up,q_right,q_down,q_left\n"),
            "{csv}"
        );
        let start = csv.lines().find(|l| l.starts_with("\"(1,1)\"")).unwrap();
        assert!(
            start.starts_with("\"(1,1)\",2,0,start,0.705") && start.contains(",up,"),
            "{start}"
        );
        let wall = csv.lines().find(|l| l.contains(",wall,")).unwrap();
        assert_eq!(wall, "\"(2,2)\",1,1,wall,,,,,,");
        let tex = r.to_latex(&g, 2);
        assert!(tex.contains("\\begin{tabular}{|c|c|c|c|}"), "{tex}");
        assert!(tex.contains("$0.71$ $\\uparrow$"), "{tex}");
        assert!(tex.contains("$\\mathbf{-1.00}$"), "a minus sign, in math mode: {tex}");
        // Under the transition convention terminals show their rewards.
        let cliff = presets::find("cliff-walking").unwrap().layout();
        assert_eq!(cliff.params().convention, RewardConvention::Transition);
        let cm = cliff.model();
        let cs = value_iteration::solve(&cm, SweepMode::Synchronous, &Stopping::default());
        let ct = GridReport::new(&cliff, &cm, &cs).to_table(&cliff, 3, CoordStyle::AimaXy);
        assert!(ct.contains("[r = -100.000]"), "{ct}");
        assert!(
            !ct.contains("[0.000]"),
            "the cliff and the goal do not look alike: {ct}"
        );
        assert_eq!(fmt_value(-0.0001, 2), "0.00");
        let svg = r.to_svg(&g, true, true, 2);
        assert!(svg.starts_with("<svg xmlns=\"http://www.w3.org/2000/svg\""), "{svg}");
        assert!(svg.contains(">0.71</text>") && svg.contains("<polygon"));
        assert_eq!(svg.matches("<rect").count(), 1 + 11 + 2);
        let bare = r.to_svg(&g, false, false, 2);
        assert!(!bare.contains(">0.71</text>") && !bare.contains("<polygon"));
    }
}
