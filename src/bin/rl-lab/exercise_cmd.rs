//! `rl-lab exercise`: check one student's Bellman update and name the
//! mistake, grade a class's CSV of answers, print exercise sheets.
//!
//! - `check FILE|--preset NAME --cell CELL (--sweep K | --fixed-point)
//!   [--action A] [--policy optimal|random] --answer X [--decimals D]
//!   [--tolerance T] [--format text|json]` grades one answer. `--sweep K`
//!   asks for U_K (or Q_K with `--action`) after K synchronous sweeps from
//!   U₀ = 0: value iteration, or iterative evaluation of the uniform random
//!   policy with `--policy random`; `--fixed-point` for the converged value
//!   (U*, or the exact U^π). An action name as the answer (`--answer up`,
//!   no `--action`) answers "which way does the greedy arrow point?". The
//!   JSON echoes the question (`question`, `cell` with 0-based `row`/`col`,
//!   `sweep` or `fixed_point`, `action`, `policy`, `answer`) beside
//!   `correct`, `expected`, `diagnosis` and `findings` (each diagnosed
//!   mistake with the number it gives).
//! - `grade FILE|--preset NAME --answers ANSWERS.csv [--decimals D]
//!   [--tolerance T] [--format csv|json]` grades every row of a CSV of
//!   answers by the same code path as `check` (see [`grade`]).
//! - `sheet FILE|--preset NAME [--sweeps K] [--cells CELL;CELL;…]
//!   [--solutions] [--decimals D] --format latex|markdown` prints a sheet.
//!
//! Cells are read and written in the run's `--coords` notation (the notes'
//! (column,row) from the bottom left by default): a label a sheet, a table
//! or an explanation prints — "U₂(3,3)", "(3,3)" or "3,3" — names the same
//! cell when typed back. Answers are graded at the decimals sheets print
//! ([`DEFAULT_DECIMALS`]) unless `--decimals` or `--tolerance` says
//! otherwise; a decimal comma ("3,01") is read as a decimal point.

mod grade;

use crate::cli::{coords, load_layout, parse_cell, Failure, LayoutArgs};
use clap::{ArgGroup, Subcommand, ValueEnum};
use rl_lab::exercise::grade::{Graded, Grader, PolicyChoice, Submission};
use rl_lab::exercise::question::{MAX_DECIMALS, MAX_SWEEP};
use rl_lab::exercise::sheet::{Sheet, SheetOptions};
use rl_lab::exercise::{Answer, Expected, Stage, DEFAULT_DECIMALS};
use rl_lab::gridworld::{Action, Gridworld};
use serde::Serialize;

/// How cells are written, for the help of `check` and `grade`.
pub(crate) const CELL_NOTATION: &str = "\
CELLS are written as the sheets, tables and explanations print them, in the notation of
`rl-lab --coords` (default `notes`: (column,row), 1-based from the bottom left, as in the
lecture notes; `zero`: the same 0-based; `rowcol`: (row,column), 1-based from the top).
A sheet's label can be copied verbatim: U₂(3,3), π*(3,1), (3,3) and 3,3 all name cell (3,3).";

/// The question kinds, for the help of `check` and `grade`.
pub(crate) const QUESTION_KINDS: &str = "\
QUESTIONS (value iteration from U₀ = 0; --policy random: evaluation of the uniform random policy):
  U_K(s)       a number, --sweep K               (U^π_K with --policy random)
  Q_K(s, a)    a number, --sweep K --action A    (A: up, right, down, left)
  the arrow    an action name as the answer, --sweep K (the arrow after sweep K) or --fixed-point
  U*(s)        a number, --fixed-point           (the exact U^π with --policy random)";

const GRADING_DEFAULT: &str = "\
GRADING: an answer is right within half a unit of its last decimal; by default 4 decimals
(±0.00005), the decimals the sheets print. --decimals D or --tolerance T changes that.
Numbers may use a decimal comma (3,0120) or the typographic minus (−0.08).";

#[derive(clap::Args)]
pub struct ExerciseArgs {
    #[command(subcommand)]
    command: ExerciseCommand,
}

#[derive(Subcommand)]
enum ExerciseCommand {
    /// Check an answer to "what is U_k(s) / Q_k(s, a) / U*(s) / the greedy arrow?" and diagnose the mistake.
    #[command(after_help = check_help())]
    Check(CheckArgs),
    /// Grade a CSV of answers (one row per student and question) as `check` grades one.
    #[command(after_help = grade::help())]
    Grade(grade::GradeArgs),
    /// Print an exercise sheet (questions, or solutions with worked updates) for a layout.
    Sheet(SheetArgs),
}

fn check_help() -> String {
    format!("{CELL_NOTATION}\n\n{QUESTION_KINDS}\n\n{GRADING_DEFAULT}")
}

#[derive(ValueEnum, Clone, Copy, Debug, PartialEq)]
enum ActionArg {
    Up,
    Right,
    Down,
    Left,
}

#[derive(ValueEnum, Clone, Copy, Debug, PartialEq)]
enum PolicyArg {
    /// Value iteration (the optimal utilities).
    Optimal,
    /// Evaluation of the uniform random policy.
    Random,
}

#[derive(ValueEnum, Clone, Copy, Debug, PartialEq)]
enum CheckFormat {
    Text,
    Json,
}

#[derive(ValueEnum, Clone, Copy, Debug, PartialEq)]
enum SheetFormat {
    Latex,
    Markdown,
}

/// How answers are graded: the decimals, or a tolerance.
#[derive(clap::Args, Clone, Copy, Debug)]
pub(crate) struct GradingArgs {
    /// Decimals the answers are given to: right within half a unit of the last one.
    #[arg(long, default_value_t = i64::from(DEFAULT_DECIMALS), allow_negative_numbers = true)]
    decimals: i64,
    /// The tolerance instead of half a unit of the last decimal.
    #[arg(long, allow_negative_numbers = true)]
    tolerance: Option<f64>,
}

impl GradingArgs {
    /// The decimals, checked.
    fn decimals(&self) -> Result<u8, Failure> {
        decimals_of(self.decimals)
    }

    /// A grader of this layout at these decimals, writing cells in `--coords`.
    pub(crate) fn grader(&self, grid: Gridworld) -> Result<Grader, Failure> {
        Ok(Grader::new(grid, coords(), self.decimals()?, self.tolerance))
    }
}

fn decimals_of(d: i64) -> Result<u8, Failure> {
    u8::try_from(d).ok().filter(|&d| d <= MAX_DECIMALS).ok_or_else(|| {
        Failure(format!(
            "--decimals {d}: give a whole number of decimals from 0 to {MAX_DECIMALS}"
        ))
    })
}

#[derive(clap::Args)]
#[command(group(ArgGroup::new("stage").required(true).args(["sweep", "fixed_point"])))]
struct CheckArgs {
    #[command(flatten)]
    layout: LayoutArgs,
    /// The cell asked about, as a sheet prints it: (3,3), 3,3 or U₂(3,3) in the --coords notation.
    #[arg(long, allow_hyphen_values = true)]
    cell: String,
    /// The sweep K: U_K after K synchronous sweeps from U₀ = 0.
    #[arg(long, allow_negative_numbers = true)]
    sweep: Option<i64>,
    /// The converged value (U*, or the exact U^π with --policy random).
    #[arg(long)]
    fixed_point: bool,
    /// Ask for Q(s, a) of this action instead of U(s).
    #[arg(long, value_enum)]
    action: Option<ActionArg>,
    #[arg(long, value_enum, default_value = "optimal")]
    policy: PolicyArg,
    /// The student's number (or an action name for the greedy-arrow question).
    #[arg(long, allow_hyphen_values = true)]
    answer: String,
    #[command(flatten)]
    grading: GradingArgs,
    #[arg(long, value_enum, default_value = "text")]
    format: CheckFormat,
}

#[derive(clap::Args)]
struct SheetArgs {
    #[command(flatten)]
    layout: LayoutArgs,
    /// Ask for U_1 … U_K of value iteration (0: none).
    #[arg(long, default_value_t = 2, allow_negative_numbers = true)]
    sweeps: i64,
    /// The cells, each once, separated by `;`: (1,1);(3,2) in the --coords notation;
    /// default every non-terminal open cell (the start only on grids with more than 12).
    #[arg(long, allow_hyphen_values = true)]
    cells: Option<String>,
    /// Print the solutions (answers, worked updates, value tables).
    #[arg(long)]
    solutions: bool,
    /// Decimals of the answers (what `check` and `grade` grade at by default).
    #[arg(long, default_value_t = i64::from(DEFAULT_DECIMALS), allow_negative_numbers = true)]
    decimals: i64,
    #[arg(long, value_enum)]
    format: SheetFormat,
}

/// A mistake the answer matches and the number (or arrow) it gives.
#[derive(Serialize)]
pub(crate) struct FindingJson {
    kind: &'static str,
    value: serde_json::Value,
}

/// One graded answer as the JSON of `check` and of each `grade` row has it.
#[derive(Serialize)]
pub(crate) struct RecordJson {
    correct: bool,
    expected: serde_json::Value,
    diagnosis: Vec<&'static str>,
    findings: Vec<FindingJson>,
    /// "U₂(3,3)", "Q₂((3,3), up)", "π(3,3)".
    question: String,
    /// "(3,3)" in the `--coords` notation, with 0-based `row`/`col` from the top.
    cell: String,
    row: usize,
    col: usize,
    sweep: Option<usize>,
    fixed_point: bool,
    action: Option<&'static str>,
    policy: &'static str,
    answer: serde_json::Value,
    decimals: u8,
    tolerance: f64,
    /// The verdict and what each diagnosis means.
    summary: String,
    /// `summary` and the worked update (`check` only).
    #[serde(skip_serializing_if = "Option::is_none")]
    explanation: Option<String>,
}

/// What an expected value or a mistake's value is in JSON: the number, or
/// the arrow drawn (the first of tied actions; `prefer` if it is among them).
fn value_json(v: &Expected, prefer: Option<Action>) -> serde_json::Value {
    match v {
        Expected::Number(x) => serde_json::json!(x),
        Expected::Actions(a) => {
            let shown = prefer.filter(|p| a.contains(p)).or(a.first().copied());
            serde_json::json!(shown.map(|a| a.name()))
        }
    }
}

fn answer_action(answer: &Answer) -> Option<Action> {
    match answer {
        Answer::Action(a) => Some(*a),
        Answer::Number(_) => None,
    }
}

impl RecordJson {
    pub(crate) fn new(sub: &Submission, graded: &Graded, explanation: bool) -> Self {
        let v = &graded.verdict;
        let q = &graded.question;
        let prefer = answer_action(&sub.answer);
        RecordJson {
            correct: v.correct,
            expected: value_json(&v.expected, None),
            diagnosis: v.diagnosis.iter().map(|d| d.name()).collect(),
            findings: v
                .findings
                .iter()
                .map(|f| FindingJson {
                    kind: f.diagnosis.name(),
                    value: value_json(&f.value, prefer),
                })
                .collect(),
            question: graded.quantity.clone(),
            cell: graded.cell.clone(),
            row: q.row,
            col: q.col,
            sweep: match q.stage {
                Stage::Sweep(k) => Some(k),
                Stage::FixedPoint => None,
            },
            fixed_point: q.stage == Stage::FixedPoint,
            action: sub.action.map(|a| a.name()),
            policy: sub.policy.name(),
            answer: match sub.answer {
                Answer::Number(x) => serde_json::json!(x),
                Answer::Action(a) => serde_json::json!(a.name()),
            },
            decimals: q.decimals,
            tolerance: q.tolerance(),
            summary: v.summary.clone(),
            explanation: explanation.then(|| v.explanation.clone()),
        }
    }
}

/// Decimals of the numbers in `grade`'s CSV (the JSON has them in full).
const CSV_DECIMALS: usize = 10;

/// A value as the CSV writes it: the number to [`CSV_DECIMALS`] decimals
/// without trailing zeros (0.6728, not 0.6728000000000001), or the arrow's name.
pub(crate) fn value_text(v: &Expected, prefer: Option<Action>) -> String {
    match v {
        Expected::Number(x) => {
            let s = format!("{x:.CSV_DECIMALS$}");
            let s = s.trim_end_matches('0').trim_end_matches('.');
            if s == "-0" {
                "0".to_string()
            } else {
                s.to_string()
            }
        }
        Expected::Actions(_) => value_json(v, prefer).as_str().unwrap_or_default().to_string(),
    }
}

pub fn run(args: ExerciseArgs) -> Result<(), Failure> {
    match args.command {
        ExerciseCommand::Check(a) => run_check(a),
        ExerciseCommand::Grade(a) => grade::run(a),
        ExerciseCommand::Sheet(a) => run_sheet(a),
    }
}

fn action_of(a: ActionArg) -> Action {
    match a {
        ActionArg::Up => Action::Up,
        ActionArg::Right => Action::Right,
        ActionArg::Down => Action::Down,
        ActionArg::Left => Action::Left,
    }
}

/// `--sweep K` or `--fixed-point` (clap makes it one of them).
fn stage_of(sweep: Option<i64>) -> Result<Stage, Failure> {
    match sweep {
        None => Ok(Stage::FixedPoint),
        Some(k) => usize::try_from(k).map(Stage::Sweep).map_err(|_| {
            Failure(format!(
                "--sweep {k}: a sweep is a whole number from 1 to {MAX_SWEEP} (U_K after K sweeps from U₀ = 0)"
            ))
        }),
    }
}

/// Grades one submission as `check` and `grade` both do; errors in the
/// user's notation.
pub(crate) fn grade_one(grader: &mut Grader, sub: &Submission) -> Result<Graded, String> {
    grader.grade(sub).map_err(|e| grader.message(&e))
}

fn run_check(args: CheckArgs) -> Result<(), Failure> {
    let grid = load_layout(&args.layout)?;
    let (row, col) = parse_cell(&grid, "--cell", &args.cell)?;
    let sub = Submission {
        row,
        col,
        stage: stage_of(args.sweep)?,
        action: args.action.map(action_of),
        policy: match args.policy {
            PolicyArg::Optimal => PolicyChoice::Optimal,
            PolicyArg::Random => PolicyChoice::Random,
        },
        answer: Answer::parse(&args.answer)?,
    };
    let mut grader = args.grading.grader(grid)?;
    let graded = grade_one(&mut grader, &sub).map_err(Failure)?;
    match args.format {
        CheckFormat::Json => {
            let out = RecordJson::new(&sub, &graded, true);
            println!("{}", serde_json::to_string(&out).map_err(|e| Failure(e.to_string()))?);
        }
        CheckFormat::Text => {
            let verdict = &graded.verdict;
            println!("{}", graded.prompt);
            println!(
                "Your answer: {} — {}",
                args.answer.trim(),
                if verdict.correct { "correct" } else { "not correct" }
            );
            let names: Vec<&str> = verdict.diagnosis.iter().map(|d| d.name()).collect();
            println!("Diagnosis: {}\n", names.join(", "));
            println!("{}", verdict.explanation);
        }
    }
    Ok(())
}

/// `--cells` read in the `--coords` notation; a cell named twice is refused.
fn sheet_cells(grid: &Gridworld, text: &str) -> Result<Vec<(usize, usize)>, Failure> {
    let mut cells: Vec<(usize, usize)> = Vec::new();
    let mut typed: Vec<&str> = Vec::new();
    for t in text.split(';').map(str::trim).filter(|c| !c.is_empty()) {
        let cell = parse_cell(grid, "--cells", t)?;
        if let Some(i) = cells.iter().position(|&c| c == cell) {
            let same = if typed[i] == t {
                format!("{t} is named twice")
            } else {
                format!("{} and {t} name the same cell", typed[i])
            };
            return Err(Failure(format!(
                "--cells: {same}, {}: name each cell once",
                crate::cli::cell_label(grid, cell.0, cell.1)
            )));
        }
        cells.push(cell);
        typed.push(t);
    }
    if cells.is_empty() {
        return Err(Failure(format!(
            "--cells names no cell: write them as the sheet prints them, separated by `;`, e.g. {};{}",
            crate::cli::cell_label(grid, grid.rows() - 1, 0),
            crate::cli::cell_label(grid, grid.rows() - 1, grid.cols().min(2) - 1)
        )));
    }
    Ok(cells)
}

fn run_sheet(args: SheetArgs) -> Result<(), Failure> {
    let grid = load_layout(&args.layout)?;
    let cells = match &args.cells {
        None => None,
        Some(text) => Some(sheet_cells(&grid, text)?),
    };
    let sweeps = usize::try_from(args.sweeps)
        .map_err(|_| Failure(format!("--sweeps {}: give a whole number of sweeps ≥ 0", args.sweeps)))?;
    let style = coords();
    let label = |r, c| style.format(&grid, r, c);
    let sheet = Sheet::new(
        grid.clone(),
        SheetOptions {
            sweeps,
            cells,
            decimals: decimals_of(args.decimals)?,
            coords: style,
        },
    )
    .map_err(|e| Failure(e.message_with(&label)))?;
    match args.format {
        SheetFormat::Markdown => print!("{}", sheet.to_markdown(args.solutions)),
        SheetFormat::Latex => print!("{}", sheet.to_latex(args.solutions)),
    }
    Ok(())
}
