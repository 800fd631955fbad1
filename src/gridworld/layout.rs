//! The layout text format and its JSON form.
//!
//! ```text
//! ; AIMA's 4 × 3 world (Russell & Norvig, Figure 17.1)
//! name: AIMA 4x3
//! gamma: 1
//! noise: 0.2
//! noise_model: perpendicular
//! living_reward: -0.04
//! reward_convention: state
//! .  .  .  +1
//! .  #  .  -1
//! S  .  .  .
//! ```
//!
//! - Lines starting with `;` are comments; blank lines are ignored.
//! - Header lines `key: value` come before the grid. Keys: `name`, `gamma`,
//!   `noise`, `noise_model` (`perpendicular|stay|adjacent`), `living_reward`,
//!   `reward_convention` (`state|transition`). Missing keys take CS188's
//!   defaults (γ = 0.9, noise 0.2 perpendicular, living reward 0, state).
//! - Then one line per grid row, top row first, cells separated by white
//!   space: `.` open, `#` wall, `S` start (open), a number (`+1`, `-100`,
//!   `0.5`) a terminal with that reward, `r` and a number (`r-1`, `r+0.5`) an
//!   open, non-terminal cell with its own reward.
//!
//! The JSON form carries the same fields, with the grid as rows of the same
//! cell tokens: `{"name": …, "gamma": …, "noise": …, "noise_model": …,
//! "living_reward": …, "reward_convention": …, "grid": [[".", "#", "+1"], …]}`.

use super::{Cell, GridError, Gridworld, NoiseModel, Params, RewardConvention, MAX_SIDE};
use crate::i18n::{Localize, Text};
use serde::{Deserialize, Serialize};
use thiserror::Error;

/// The header keys, in the order the printer writes them.
pub const KEYS: [&str; 6] = [
    "name",
    "gamma",
    "noise",
    "noise_model",
    "living_reward",
    "reward_convention",
];

/// A parse error with its 1-based line and column.
#[derive(Debug, Error, Clone, PartialEq)]
pub struct ParseError {
    pub line: usize,
    pub column: usize,
    pub kind: ParseErrorKind,
}

#[derive(Debug, Error, Clone, PartialEq)]
pub enum ParseErrorKind {
    UnknownToken(String),
    BadNumber(String),
    UnknownKey(String),
    DuplicateKey(String),
    UnknownValue {
        key: &'static str,
        value: String,
        expected: &'static str,
    },
    HeaderAfterGrid(String),
    Ragged {
        found: usize,
        expected: usize,
    },
    NoGrid,
    TooLarge,
    Grid(GridError),
}

impl Localize for ParseError {
    fn text(&self) -> Text {
        Text::new("error-at-line")
            .arg("line", self.line)
            .arg("column", self.column)
            .arg("error", self.kind.text())
    }
}

impl Localize for ParseErrorKind {
    fn text(&self) -> Text {
        match self {
            // Quoted, never echoed whole: a 100 000-character token would widen the page.
            ParseErrorKind::UnknownToken(t) => {
                Text::new("error-unknown-token").arg("token", crate::number::excerpt(t, 24))
            }
            ParseErrorKind::BadNumber(t) => Text::new("error-bad-number").arg("text", t.as_str()),
            ParseErrorKind::UnknownKey(k) => Text::new("error-unknown-key").arg("key", k.as_str()),
            ParseErrorKind::DuplicateKey(k) => Text::new("error-duplicate-key").arg("key", k.as_str()),
            ParseErrorKind::UnknownValue { key, value, expected } => Text::new("error-unknown-value")
                .arg("key", *key)
                .arg("value", value.as_str())
                .arg("expected", *expected),
            ParseErrorKind::HeaderAfterGrid(k) => Text::new("error-header-after-grid").arg("key", k.as_str()),
            ParseErrorKind::Ragged { found, expected } => Text::new("error-ragged")
                .arg("found", *found)
                .arg("expected", *expected),
            ParseErrorKind::NoGrid => Text::new("error-no-grid"),
            ParseErrorKind::TooLarge => Text::new("error-too-large").arg("max", MAX_SIDE),
            ParseErrorKind::Grid(e) => e.text(),
        }
    }
}

impl Localize for JsonError {
    fn text(&self) -> Text {
        match self {
            JsonError::Syntax(e) => Text::new("error-json-syntax").arg("detail", e.to_string()),
            JsonError::Cell { row, col, kind } => Text::new("error-json-cell")
                .arg("row", *row)
                .arg("col", *col)
                .arg("error", kind.text()),
            JsonError::Ragged { row, found, expected } => Text::new("error-json-ragged")
                .arg("row", *row)
                .arg("found", *found)
                .arg("expected", *expected),
            JsonError::Grid(e) => e.text(),
        }
    }
}

crate::english_display!(ParseError, ParseErrorKind, JsonError);

impl ParseErrorKind {
    fn at(self, line: usize, column: usize) -> ParseError {
        ParseError {
            line,
            column,
            kind: self,
        }
    }
}

/// Parses the cell token `token`.
pub fn parse_cell(token: &str) -> Result<Cell, ParseErrorKind> {
    match token {
        "." => return Ok(Cell::Open),
        "#" => return Ok(Cell::Wall),
        "S" => return Ok(Cell::Start),
        _ => {}
    }
    if let Some(rest) = token.strip_prefix('r') {
        return parse_number(rest).map(Cell::Reward);
    }
    let first = token.chars().next().unwrap_or(' ');
    if first.is_ascii_digit() || first == '+' || first == '-' || first == '.' {
        return parse_number(token).map(Cell::Terminal);
    }
    Err(ParseErrorKind::UnknownToken(token.to_string()))
}

fn parse_number(text: &str) -> Result<f64, ParseErrorKind> {
    let ok_chars = !text.is_empty()
        && text
            .chars()
            .all(|c| c.is_ascii_digit() || matches!(c, '+' | '-' | '.' | 'e' | 'E'));
    match text.parse::<f64>() {
        Ok(v) if ok_chars && v.is_finite() => Ok(v),
        _ => Err(ParseErrorKind::BadNumber(text.to_string())),
    }
}

/// The token the printer writes for a cell.
pub fn cell_token(cell: Cell) -> String {
    match cell {
        Cell::Open => ".".into(),
        Cell::Wall => "#".into(),
        Cell::Start => "S".into(),
        Cell::Terminal(r) => format!("{r:+}"),
        Cell::Reward(r) => format!("r{r:+}"),
    }
}

fn is_header(line: &str) -> Option<(&str, &str)> {
    let (key, value) = line.split_once(':')?;
    let key = key.trim();
    if !key.is_empty()
        && key.chars().all(|c| c.is_ascii_alphanumeric() || c == '_')
        && key.chars().next()?.is_ascii_alphabetic()
    {
        Some((key, value))
    } else {
        None
    }
}

/// 1-based column of byte offset `offset` in `line` (counted in characters).
fn column_of(line: &str, offset: usize) -> usize {
    line[..offset].chars().count() + 1
}

/// Parses a layout in the text format.
pub fn parse(text: &str) -> Result<Gridworld, ParseError> {
    let mut params = Params::default();
    let mut name = String::new();
    let mut seen: Vec<&str> = Vec::new();
    let mut cells: Vec<Cell> = Vec::new();
    let mut cols = 0usize;
    let mut rows = 0usize;
    let mut first_grid_line = 0usize;
    let mut last_line = 0usize;
    for (index, raw) in text.lines().enumerate() {
        let line_no = index + 1;
        last_line = line_no;
        let line = raw.trim_end_matches('\r');
        let trimmed = line.trim();
        if trimmed.is_empty() || trimmed.starts_with(';') {
            continue;
        }
        let indent = line.len() - line.trim_start().len();
        if let Some((key, value)) = is_header(trimmed) {
            let column = column_of(line, indent);
            if rows > 0 {
                return Err(ParseErrorKind::HeaderAfterGrid(key.to_string()).at(line_no, column));
            }
            let value_offset = indent + key.len() + (trimmed[key.len()..].find(':').unwrap_or(0)) + 1;
            let value_column = column_of(line, value_offset + (value.len() - value.trim_start().len()));
            let value = value.trim();
            let known = KEYS.iter().find(|k| **k == key).copied();
            let Some(key) = known else {
                return Err(ParseErrorKind::UnknownKey(key.to_string()).at(line_no, column));
            };
            if seen.contains(&key) {
                return Err(ParseErrorKind::DuplicateKey(key.to_string()).at(line_no, column));
            }
            seen.push(key);
            let number = || parse_number(value).map_err(|k| k.at(line_no, value_column));
            let range = |e: GridError| ParseErrorKind::Grid(e).at(line_no, value_column);
            match key {
                "name" => name = value.to_string(),
                "gamma" => {
                    params.discount = number()?;
                    if !(0.0..=1.0).contains(&params.discount) {
                        return Err(range(GridError::Discount(params.discount)));
                    }
                }
                "noise" => {
                    params.noise = number()?;
                    if !(0.0..=1.0).contains(&params.noise) {
                        return Err(range(GridError::Noise(params.noise)));
                    }
                }
                "living_reward" => {
                    params.living_reward = number()?;
                    if params.living_reward.abs() > super::MAX_ABS_REWARD {
                        return Err(range(GridError::LivingReward(params.living_reward)));
                    }
                }
                "noise_model" => {
                    params.noise_model = NoiseModel::parse(value).ok_or_else(|| {
                        ParseErrorKind::UnknownValue {
                            key: "noise_model",
                            value: value.to_string(),
                            expected: "perpendicular, stay or adjacent",
                        }
                        .at(line_no, value_column)
                    })?
                }
                "reward_convention" => {
                    params.convention = RewardConvention::parse(value).ok_or_else(|| {
                        ParseErrorKind::UnknownValue {
                            key: "reward_convention",
                            value: value.to_string(),
                            expected: "state or transition",
                        }
                        .at(line_no, value_column)
                    })?
                }
                _ => unreachable!("KEYS lists every key handled here"),
            }
            continue;
        }
        // A grid row.
        let mut count = 0;
        let mut offset = 0;
        for token in line.split_whitespace() {
            let start = offset + line[offset..].find(token).unwrap_or(0);
            offset = start + token.len();
            let cell = parse_cell(token).map_err(|k| k.at(line_no, column_of(line, start)))?;
            cells.push(cell);
            count += 1;
            if count > MAX_SIDE {
                return Err(ParseErrorKind::TooLarge.at(line_no, column_of(line, start)));
            }
        }
        if rows == 0 {
            cols = count;
            first_grid_line = line_no;
        } else if count != cols {
            return Err(ParseErrorKind::Ragged {
                found: count,
                expected: cols,
            }
            .at(line_no, column_of(line, indent)));
        }
        rows += 1;
        if rows > MAX_SIDE {
            return Err(ParseErrorKind::TooLarge.at(line_no, 1));
        }
    }
    if rows == 0 {
        return Err(ParseErrorKind::NoGrid.at(last_line.max(1), 1));
    }
    Gridworld::new(name, rows, cols, cells, params).map_err(|e| {
        // Point at the cell the error names where it names one, else at the grid's first line.
        let (line, column) = match &e {
            GridError::MultipleStarts { second: (r, c), .. } | GridError::BadReward { at: (r, c), .. } => {
                locate_cell(text, first_grid_line, *r, *c)
            }
            GridError::AdjacentNoise { .. } => header_line(text, "noise").unwrap_or((first_grid_line, 1)),
            _ => (first_grid_line, 1),
        };
        ParseErrorKind::Grid(e).at(line, column)
    })
}

/// Line and column of grid cell (row, col), given the grid's first line.
fn locate_cell(text: &str, first_grid_line: usize, row: usize, col: usize) -> (usize, usize) {
    let mut seen_rows = 0;
    for (index, line) in text.lines().enumerate().skip(first_grid_line - 1) {
        let trimmed = line.trim();
        if trimmed.is_empty() || trimmed.starts_with(';') {
            continue;
        }
        if seen_rows == row {
            let mut offset = 0;
            for (k, token) in line.split_whitespace().enumerate() {
                let start = offset + line[offset..].find(token).unwrap_or(0);
                offset = start + token.len();
                if k == col {
                    return (index + 1, column_of(line, start));
                }
            }
            return (index + 1, 1);
        }
        seen_rows += 1;
    }
    (first_grid_line, 1)
}

fn header_line(text: &str, key: &str) -> Option<(usize, usize)> {
    text.lines().enumerate().find_map(|(i, line)| {
        let (k, _) = is_header(line.trim())?;
        (k == key).then(|| (i + 1, line.len() - line.trim_start().len() + 1))
    })
}

/// Prints a layout in the text format; `parse(&print(g)) == g`.
pub fn print(grid: &Gridworld) -> String {
    let p = grid.params();
    let mut out = String::new();
    if !grid.name().is_empty() {
        out.push_str(&format!("name: {}\n", grid.name()));
    }
    out.push_str(&format!("gamma: {}\n", p.discount));
    out.push_str(&format!("noise: {}\n", p.noise));
    out.push_str(&format!("noise_model: {}\n", p.noise_model.name()));
    out.push_str(&format!("living_reward: {}\n", p.living_reward));
    out.push_str(&format!("reward_convention: {}\n", p.convention.name()));
    let tokens: Vec<String> = grid.cells().iter().map(|&c| cell_token(c)).collect();
    let cols = grid.cols();
    let widths: Vec<usize> = (0..cols)
        .map(|c| {
            (0..grid.rows())
                .map(|r| tokens[r * cols + c].chars().count())
                .max()
                .unwrap_or(1)
        })
        .collect();
    for r in 0..grid.rows() {
        let mut line = String::new();
        for c in 0..cols {
            let t = &tokens[r * cols + c];
            if c + 1 == cols {
                line.push_str(t);
            } else {
                line.push_str(&format!("{t:<w$} ", w = widths[c]));
            }
        }
        out.push_str(line.trim_end());
        out.push('\n');
    }
    out
}

/// The JSON form of a layout.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LayoutJson {
    #[serde(default)]
    pub name: String,
    pub gamma: f64,
    pub noise: f64,
    pub noise_model: NoiseModel,
    pub living_reward: f64,
    pub reward_convention: RewardConvention,
    pub grid: Vec<Vec<String>>,
}

/// Why a JSON layout could not be read.
#[derive(Debug, Error)]
pub enum JsonError {
    Syntax(#[from] serde_json::Error),
    Cell {
        row: usize,
        col: usize,
        kind: ParseErrorKind,
    },
    Ragged {
        row: usize,
        found: usize,
        expected: usize,
    },
    Grid(#[from] GridError),
}

impl From<&Gridworld> for LayoutJson {
    fn from(g: &Gridworld) -> Self {
        let p = g.params();
        LayoutJson {
            name: g.name().to_string(),
            gamma: p.discount,
            noise: p.noise,
            noise_model: p.noise_model,
            living_reward: p.living_reward,
            reward_convention: p.convention,
            grid: (0..g.rows())
                .map(|r| (0..g.cols()).map(|c| cell_token(g.cell(r, c))).collect())
                .collect(),
        }
    }
}

impl TryFrom<LayoutJson> for Gridworld {
    type Error = JsonError;
    fn try_from(j: LayoutJson) -> Result<Self, JsonError> {
        let rows = j.grid.len();
        let cols = j.grid.first().map_or(0, |r| r.len());
        let mut cells = Vec::with_capacity(rows * cols);
        for (r, row) in j.grid.iter().enumerate() {
            if row.len() != cols {
                return Err(JsonError::Ragged {
                    row: r + 1,
                    found: row.len(),
                    expected: cols,
                });
            }
            for (c, token) in row.iter().enumerate() {
                cells.push(parse_cell(token.trim()).map_err(|kind| JsonError::Cell {
                    row: r + 1,
                    col: c + 1,
                    kind,
                })?);
            }
        }
        let params = Params {
            discount: j.gamma,
            noise: j.noise,
            noise_model: j.noise_model,
            living_reward: j.living_reward,
            convention: j.reward_convention,
        };
        Ok(Gridworld::new(j.name, rows, cols, cells, params)?)
    }
}

/// The layout as pretty JSON.
pub fn to_json(grid: &Gridworld) -> String {
    serde_json::to_string_pretty(&LayoutJson::from(grid)).expect("a LayoutJson of finite numbers always serialises")
}

/// Reads a layout from its JSON form.
pub fn from_json(text: &str) -> Result<Gridworld, JsonError> {
    let j: LayoutJson = serde_json::from_str(text)?;
    Gridworld::try_from(j)
}

#[cfg(test)]
mod tests {
    #[test]
    fn an_endless_unknown_token_is_quoted_short() {
        let long = "q".repeat(100_000);
        let text = crate::i18n::Localize::text(&ParseErrorKind::UnknownToken(long)).render(crate::i18n::Lang::En);
        assert!(text.chars().count() < 200, "{} characters", text.chars().count());
        assert!(text.contains("qqq…"), "{text}");
    }

    use super::*;

    const AIMA: &str =
        "; AIMA\nname: AIMA 4x3\ngamma: 1\nnoise: 0.2\nliving_reward: -0.04\n. . . +1\n. # . -1\nS . . .\n";

    #[test]
    fn parses_header_and_grid() {
        let g = parse(AIMA).unwrap();
        assert_eq!((g.rows(), g.cols()), (3, 4));
        assert_eq!(g.name(), "AIMA 4x3");
        assert_eq!(g.params().discount, 1.0);
        assert_eq!(g.params().living_reward, -0.04);
        assert_eq!(g.cell(0, 3), Cell::Terminal(1.0));
        assert_eq!(g.cell(1, 1), Cell::Wall);
        assert_eq!(g.start(), Some((2, 0)));
    }

    #[test]
    fn round_trips_text_and_json() {
        let g = parse("name: x\nreward_convention: transition\nnoise_model: stay\n. r-1 #\nS 0.5 -100\n").unwrap();
        assert_eq!(parse(&print(&g)).unwrap(), g);
        assert_eq!(from_json(&to_json(&g)).unwrap(), g);
    }

    fn err(text: &str) -> ParseError {
        parse(text).unwrap_err()
    }

    #[test]
    fn error_messages_name_line_and_column() {
        let e = err("gamma: 0.9\n. . .\n. .\n");
        assert_eq!((e.line, e.column), (3, 1));
        assert_eq!(
            e.to_string(),
            "line 3, column 1: ragged rows: this row has 2 cells but the first row has 3"
        );

        let e = err(". x .\n");
        assert_eq!((e.line, e.column), (1, 3));
        assert!(e.to_string().starts_with("line 1, column 3: unknown cell `x`"), "{e}");

        let e = err(". +1e .\n");
        assert_eq!(
            e.to_string(),
            "line 1, column 3: bad number `+1e`: expected a finite number such as 1, -0.04 or +100"
        );

        let e = err("colour: red\n. .\n");
        assert_eq!((e.line, e.column), (1, 1));
        assert!(e.to_string().contains("unknown key `colour`"), "{e}");

        let e = err("gamma: 1.5\n. .\n");
        assert_eq!(
            e.to_string(),
            "line 1, column 8: discount γ = 1.5 is out of range: it must lie in [0, 1]"
        );

        let e = err("; only walls\n# #\n+1 #\n");
        assert_eq!(e.line, 2);
        assert!(e.to_string().contains("no open cell"), "{e}");

        let e = err("; nothing\n\n");
        assert!(e.to_string().contains("no grid"), "{e}");

        let e = err("noise_model: sideways\n. .\n");
        assert_eq!(
            e.to_string(),
            "line 1, column 14: unknown noise_model `sideways`: expected perpendicular, stay or adjacent"
        );

        let e = err("S . S\n");
        assert_eq!((e.line, e.column), (1, 5));

        let e = err(". .\ngamma: 0.5\n");
        assert!(e.to_string().contains("after the grid"), "{e}");

        let e = err("noise: nan\n. .\n");
        assert!(e.to_string().contains("bad number `nan`"), "{e}");

        let e = err(". r .\n");
        assert!(e.to_string().contains("bad number ``"), "{e}");
    }

    #[test]
    fn json_errors_are_clear() {
        let e = from_json("{\"gamma\": 2}").unwrap_err();
        assert!(e.to_string().starts_with("not a layout in JSON form"), "{e}");
        let mut j = LayoutJson::from(&parse(AIMA).unwrap());
        j.grid[1][2] = "?".into();
        let e = Gridworld::try_from(j).unwrap_err();
        assert!(e.to_string().starts_with("row 2, column 3: unknown cell `?`"), "{e}");
    }
}
