//! `rl-lab exercise`: check a student's Bellman update, print exercise sheets.
//!
//! - `check FILE|--preset NAME --cell ROW,COL (--sweep K | --fixed-point)
//!   [--action A] [--policy optimal|random] --answer X [--decimals D]
//!   [--tolerance T] [--format json]` prints `{"correct": bool, "expected": v,
//!   "diagnosis": ["…"], "explanation": "…"}`. `--sweep K` asks for U_K (or
//!   Q_K with `--action`) after K synchronous sweeps from U₀ = 0: value
//!   iteration, or iterative evaluation of the uniform random policy with
//!   `--policy random`; `--fixed-point` for the converged value (U*, or the
//!   exact U^π). An action name as the answer (`--answer up`, no `--action`)
//!   answers "which way does the greedy arrow point?"; `expected` is then
//!   the arrow drawn (the first of tied actions in up, right, down, left).
//!   ROW,COL are 0-based from the top; the explanation names cells in AIMA's
//!   (column, row) from the bottom left, as the notes do.
//! - `sheet FILE|--preset NAME [--sweeps K] [--cells ROW,COL;…] [--solutions]
//!   [--decimals D] --format latex|markdown` prints a sheet.

use crate::cli::{load_layout, Failure, LayoutArgs};
use clap::{ArgGroup, Subcommand, ValueEnum};
use rl_lab::exercise::sheet::{Sheet, SheetOptions};
use rl_lab::exercise::{Answer, Ask, Exercise, Expected, PolicySpec, Question, Solver, Stage};
use rl_lab::gridworld::Action;
use serde::Serialize;

#[derive(clap::Args)]
pub struct ExerciseArgs {
    #[command(subcommand)]
    command: ExerciseCommand,
}

#[derive(Subcommand)]
enum ExerciseCommand {
    /// Check an answer to "what is U_k(s) / Q_k(s, a) / U*(s) / the greedy arrow?" and diagnose the mistake.
    Check(CheckArgs),
    /// Print an exercise sheet (questions, or solutions with worked updates) for a layout.
    Sheet(SheetArgs),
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

#[derive(clap::Args)]
#[command(group(ArgGroup::new("stage").required(true).args(["sweep", "fixed_point"])))]
struct CheckArgs {
    #[command(flatten)]
    layout: LayoutArgs,
    /// The cell asked about: ROW,COL, 0-based from the top left.
    #[arg(long)]
    cell: String,
    /// The sweep K: U_K after K synchronous sweeps from U₀ = 0.
    #[arg(long)]
    sweep: Option<usize>,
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
    /// Decimals the answer is given to (the tolerance is half a unit of the last one).
    #[arg(long, default_value_t = 2)]
    decimals: u8,
    /// The tolerance instead of half a unit of the last decimal.
    #[arg(long)]
    tolerance: Option<f64>,
    #[arg(long, value_enum, default_value = "text")]
    format: CheckFormat,
}

#[derive(clap::Args)]
struct SheetArgs {
    #[command(flatten)]
    layout: LayoutArgs,
    /// Ask for U_1 … U_K of value iteration (0: none).
    #[arg(long, default_value_t = 2)]
    sweeps: usize,
    /// The cells: ROW,COL;ROW,COL;… (0-based from the top); default every
    /// non-terminal open cell (the start only on grids with more than 12).
    #[arg(long)]
    cells: Option<String>,
    /// Print the solutions (answers, worked updates, value tables).
    #[arg(long)]
    solutions: bool,
    /// Decimals of the answers.
    #[arg(long, default_value_t = 4)]
    decimals: u8,
    #[arg(long, value_enum)]
    format: SheetFormat,
}

#[derive(Serialize)]
struct CheckJson<'a> {
    correct: bool,
    expected: serde_json::Value,
    diagnosis: Vec<&'static str>,
    explanation: &'a str,
}

pub fn run(args: ExerciseArgs) -> Result<(), Failure> {
    match args.command {
        ExerciseCommand::Check(a) => run_check(a),
        ExerciseCommand::Sheet(a) => run_sheet(a),
    }
}

/// "2,0" → (2, 0).
fn parse_cell(text: &str) -> Result<(usize, usize), Failure> {
    let bad = || {
        Failure(format!(
            "bad cell `{text}`: write ROW,COL, 0-based from the top left, e.g. 2,0"
        ))
    };
    let (r, c) = text.trim().split_once(',').ok_or_else(bad)?;
    Ok((
        r.trim().parse().map_err(|_| bad())?,
        c.trim().parse().map_err(|_| bad())?,
    ))
}

fn action_of(a: ActionArg) -> Action {
    match a {
        ActionArg::Up => Action::Up,
        ActionArg::Right => Action::Right,
        ActionArg::Down => Action::Down,
        ActionArg::Left => Action::Left,
    }
}

fn run_check(args: CheckArgs) -> Result<(), Failure> {
    let grid = load_layout(&args.layout)?;
    let (row, col) = parse_cell(&args.cell)?;
    let answer = Answer::parse(&args.answer)?;
    let ask = match (args.action, answer) {
        (Some(a), Answer::Number(_)) => Ask::QValue(action_of(a)),
        (Some(_), Answer::Action(_)) => {
            return Err(Failure(
                "--action asks for Q(s, a), a number: give --answer a number".into(),
            ))
        }
        (None, Answer::Number(_)) => Ask::Utility,
        (None, Answer::Action(_)) => Ask::GreedyAction,
    };
    let stage = match args.sweep {
        Some(k) => Stage::Sweep(k),
        None => Stage::FixedPoint,
    };
    let solver = match args.policy {
        PolicyArg::Optimal => Solver::ValueIteration,
        PolicyArg::Random => Solver::Evaluation(PolicySpec::Random),
    };
    let question = Question {
        row,
        col,
        ask,
        solver,
        stage,
        decimals: args.decimals,
        tolerance: args.tolerance,
    };
    let exercise = Exercise::new(grid, question)?;
    let verdict = exercise.check(&answer)?;
    match args.format {
        CheckFormat::Json => {
            let expected = match &verdict.expected {
                Expected::Number(x) => serde_json::json!(x),
                Expected::Actions(a) => serde_json::json!(a.first().map(|a| a.name())),
            };
            let out = CheckJson {
                correct: verdict.correct,
                expected,
                diagnosis: verdict.diagnosis.iter().map(|d| d.name()).collect(),
                explanation: &verdict.explanation,
            };
            println!("{}", serde_json::to_string(&out).map_err(|e| Failure(e.to_string()))?);
        }
        CheckFormat::Text => {
            let label = rl_lab::exercise::aima_label(exercise.grid());
            println!("{}", exercise.prompt(&label));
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

fn run_sheet(args: SheetArgs) -> Result<(), Failure> {
    let grid = load_layout(&args.layout)?;
    let cells = match &args.cells {
        None => None,
        Some(text) => Some(
            text.split(';')
                .filter(|c| !c.trim().is_empty())
                .map(parse_cell)
                .collect::<Result<Vec<_>, _>>()?,
        ),
    };
    if cells.as_ref().is_some_and(|c| c.is_empty()) {
        return Err(Failure("--cells names no cell: write ROW,COL;ROW,COL;…".into()));
    }
    let sheet = Sheet::new(
        grid,
        SheetOptions {
            sweeps: args.sweeps,
            cells,
            decimals: args.decimals,
        },
    )?;
    match args.format {
        SheetFormat::Markdown => print!("{}", sheet.to_markdown(args.solutions)),
        SheetFormat::Latex => print!("{}", sheet.to_latex(args.solutions)),
    }
    Ok(())
}
