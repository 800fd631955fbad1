//! `rl-lab exercise grade`: grade a class's CSV of answers against one
//! layout, each row exactly as `rl-lab exercise check` grades one answer
//! (the same [`Grader`], the same JSON record).
//!
//! The input: a header row, then one answer a row. Columns (any order, any
//! case; others are ignored): `student`, `cell` (as a sheet prints it, in
//! the `--coords` notation), `sweep` or `fixed_point` (true/1/yes), `answer`
//! (a number, a decimal comma allowed, or an action name for the arrow),
//! optionally `action` (for Q(s, a)) and `policy` (optimal|random). The
//! separator is the header's: `,`, `;` (as spreadsheets write CSV where the
//! decimal mark is a comma) or a tab. `-` reads standard input. A cell
//! the separator split — `(3,3)` unquoted in a comma-separated file — is
//! joined again (a field with an open `(` runs to its `)`); a row with more
//! fields than the header is refused with a hint to quote.
//!
//! The output (stdout, CSV with the input's separator, or JSON): per row
//! its number in the file (`input_row`: the header is row 1, as a
//! spreadsheet counts), the input fields as given, then `question`, 0-based
//! `row`/`col`, `expected`, `correct`, `diagnosis` (names joined by `;`),
//! `diagnosis_value` (the number each named mistake gives, in the same
//! order) and `error`. A row that cannot be graded — a cell outside the
//! grid, a bad number, a missing field — gets its located error ("row 7:
//! cell (9,9) is outside the 4 × 3 grid …") in its own output row; the
//! other rows are graded. On stderr: per question, how many answers were
//! right and the most common mistakes.

use super::{grade_one, value_text, GradingArgs, RecordJson, CELL_NOTATION, QUESTION_KINDS};
use crate::cli::{coords, load_layout, Failure, LayoutArgs};
use clap::ValueEnum;
use rl_lab::exercise::grade::{read_submission, Fields, Graded, Grader, Submission, Tally};
use rl_lab::exercise::Answer;
use serde::Serialize;
use std::io::{Read, Write};
use std::path::PathBuf;

/// The columns a CSV of answers must have (one of `sweep`, `fixed_point`).
const REQUIRED: &str = "student, cell, sweep or fixed_point, and answer (action and policy are optional)";

pub(super) fn help() -> String {
    format!(
        "ANSWERS.csv: a header row, then one answer a row. Columns (any order, any case):\n  \
         student       who answered (echoed)\n  \
         cell          the cell, as the sheet prints it\n  \
         sweep         K for U_K / Q_K (leave empty at the fixed point)\n  \
         fixed_point   true, 1 or yes for U* (or the exact U^π)\n  \
         answer        the number (3.0120 or 3,0120) or, for the arrow, up/right/down/left\n  \
         action        optional: the action of a Q_K(s, a) question\n  \
         policy        optional: optimal (default) or random\n\
         Separated by `,`, `;` or tabs (the header's); `-` reads standard input. In a comma-separated\n\
         file (3,3) and U₂(3,3) may stay unquoted (a field with an open `(` runs to its `)`); a bare\n\
         3,3 needs quotes.\n\n\
         OUTPUT (stdout): per row input_row (the header is row 1), the input fields, question, row,\n\
         col (0-based from the top), expected, correct, diagnosis (`;`-joined), diagnosis_value (what\n\
         each named mistake gives) and error (a row that cannot be graded says why, e.g. \"row 7: cell\n\
         (9,9) is outside the 4 × 3 grid …\"). On stderr: per question, how many were right and the\n\
         most common mistakes.\n\n\
         {CELL_NOTATION}\n\n{QUESTION_KINDS}\n\n{}",
        super::GRADING_DEFAULT
    )
}

#[derive(ValueEnum, Clone, Copy, Debug, PartialEq)]
enum GradeFormat {
    Csv,
    Json,
}

#[derive(clap::Args)]
pub struct GradeArgs {
    #[command(flatten)]
    layout: LayoutArgs,
    /// The CSV of answers (`-`: standard input); its columns are listed below.
    #[arg(long)]
    answers: PathBuf,
    #[command(flatten)]
    grading: GradingArgs,
    #[arg(long, value_enum, default_value = "csv")]
    format: GradeFormat,
}

/// Where each known column is in the header.
#[derive(Debug, Default)]
struct Columns {
    student: Option<usize>,
    cell: Option<usize>,
    sweep: Option<usize>,
    fixed_point: Option<usize>,
    action: Option<usize>,
    policy: Option<usize>,
    answer: Option<usize>,
}

impl Columns {
    fn of(header: &csv::StringRecord, shown: &str) -> Result<Self, Failure> {
        let mut c = Columns::default();
        for (i, name) in header.iter().enumerate() {
            let name = name.trim().to_ascii_lowercase().replace(['-', ' '], "_");
            let slot = match name.as_str() {
                "student" => &mut c.student,
                "cell" => &mut c.cell,
                "sweep" => &mut c.sweep,
                "fixed_point" => &mut c.fixed_point,
                "action" => &mut c.action,
                "policy" => &mut c.policy,
                "answer" => &mut c.answer,
                _ => continue,
            };
            slot.get_or_insert(i);
        }
        let missing: Vec<&str> = [
            ("student", c.student.is_none()),
            ("cell", c.cell.is_none()),
            ("sweep or fixed_point", c.sweep.is_none() && c.fixed_point.is_none()),
            ("answer", c.answer.is_none()),
        ]
        .into_iter()
        .filter_map(|(name, gone)| gone.then_some(name))
        .collect();
        if !missing.is_empty() {
            let has: Vec<&str> = header.iter().map(str::trim).collect();
            return Err(Failure(format!(
                "{shown}: the header has no {} column (it has: {}); a CSV of answers needs {REQUIRED}",
                missing.join(", no "),
                if has.iter().all(|h| h.is_empty()) {
                    "nothing".to_string()
                } else {
                    has.join(", ")
                }
            )));
        }
        Ok(c)
    }

    fn field<'r>(&self, record: &'r csv::StringRecord, at: Option<usize>) -> Option<&'r str> {
        at.and_then(|i| record.get(i))
    }

    fn fields<'r>(&self, record: &'r csv::StringRecord) -> Fields<'r> {
        Fields {
            cell: self.field(record, self.cell),
            sweep: self.field(record, self.sweep),
            fixed_point: self.field(record, self.fixed_point),
            action: self.field(record, self.action),
            policy: self.field(record, self.policy),
            answer: self.field(record, self.answer),
        }
    }
}

/// The input fields of a row, as given (empty where the row has none).
#[derive(Debug, Clone, Serialize)]
struct Input {
    student: String,
    cell: String,
    sweep: String,
    fixed_point: String,
    action: String,
    policy: String,
    answer: String,
}

impl Input {
    fn of(columns: &Columns, record: &csv::StringRecord) -> Self {
        let get = |at| columns.field(record, at).unwrap_or("").to_string();
        Input {
            student: get(columns.student),
            cell: get(columns.cell),
            sweep: get(columns.sweep),
            fixed_point: get(columns.fixed_point),
            action: get(columns.action),
            policy: get(columns.policy),
            answer: get(columns.answer),
        }
    }
}

/// One row's result.
enum Outcome {
    Graded(Box<(Submission, Graded)>),
    Error(String),
}

struct Row {
    /// The row's number in the file (the header is 1).
    number: u64,
    input: Input,
    outcome: Outcome,
}

/// A row of the JSON output.
#[derive(Serialize)]
struct RowJson<'a> {
    input_row: u64,
    student: &'a str,
    input: &'a Input,
    #[serde(flatten, skip_serializing_if = "Option::is_none")]
    record: Option<RecordJson>,
    #[serde(skip_serializing_if = "Option::is_none")]
    error: Option<&'a str>,
}

#[derive(Serialize)]
struct QuestionJson<'a> {
    question: &'a str,
    answers: usize,
    right: usize,
    /// Each diagnosis and how many wrong answers it names, most common first.
    mistakes: Vec<MistakeCount>,
}

#[derive(Serialize)]
struct MistakeCount {
    kind: &'static str,
    count: usize,
}

/// The separator the header uses: the most frequent of `,`, `;` and tab
/// outside quotes (`,` when none is).
fn sniff_delimiter(text: &str) -> u8 {
    let header = text.lines().next().unwrap_or("");
    let mut counts = [(b',', 0usize), (b';', 0), (b'\t', 0)];
    let mut quoted = false;
    for b in header.bytes() {
        if b == b'"' {
            quoted = !quoted;
        } else if !quoted {
            for (d, n) in counts.iter_mut() {
                if *d == b {
                    *n += 1;
                }
            }
        }
    }
    counts
        .iter()
        .fold((b',', 0), |best, &(d, n)| if n > best.1 { (d, n) } else { best })
        .0
}

fn read_input(path: &PathBuf) -> Result<(String, String), Failure> {
    let shown = path.display().to_string();
    let mut text = String::new();
    if shown == "-" {
        std::io::stdin()
            .read_to_string(&mut text)
            .map_err(|e| Failure(format!("cannot read the answers from standard input: {e}")))?;
    } else {
        let bytes = std::fs::read(path).map_err(|e| Failure(format!("cannot read {shown}: {e}")))?;
        text = String::from_utf8(bytes).map_err(|e| {
            Failure(format!(
                "{shown} is not UTF-8 text (byte {}): save the spreadsheet as CSV UTF-8",
                e.utf8_error().valid_up_to()
            ))
        })?;
    }
    // A spreadsheet's "CSV UTF-8" starts with a byte-order mark.
    let text = text.strip_prefix('\u{feff}').map(str::to_string).unwrap_or(text);
    Ok((shown, text))
}

/// The record with a cell the separator split — `(3,3)` unquoted in a
/// comma-separated file reads as `(3` and `3)` — joined again: a field with
/// an unclosed `(` takes the fields after it until its `)`.
fn mend(record: &csv::StringRecord, delimiter: u8) -> csv::StringRecord {
    let depth = |t: &str| t.matches('(').count() as i64 - t.matches(')').count() as i64;
    let mut out = csv::StringRecord::new();
    let mut open: Option<String> = None;
    for field in record.iter() {
        let joined = match open.take() {
            Some(mut so_far) => {
                so_far.push(char::from(delimiter));
                so_far.push_str(field);
                so_far
            }
            None => field.to_string(),
        };
        if depth(&joined) > 0 {
            open = Some(joined);
        } else {
            out.push_field(&joined);
        }
    }
    if let Some(rest) = open {
        out.push_field(&rest);
    }
    out
}

/// Grades every row.
fn grade_rows(text: &str, shown: &str, grader: &mut Grader) -> Result<Vec<Row>, Failure> {
    let delimiter = sniff_delimiter(text);
    let mut reader = csv::ReaderBuilder::new()
        .delimiter(delimiter)
        .flexible(true)
        .trim(csv::Trim::All)
        .from_reader(text.as_bytes());
    let header = reader
        .headers()
        .map_err(|e| Failure(format!("{shown}: cannot read the header: {e}")))?
        .clone();
    if header.iter().all(|h| h.is_empty()) {
        return Err(Failure(format!(
            "{shown} is empty: it needs a header row with {REQUIRED}, then one answer a row"
        )));
    }
    let columns = Columns::of(&header, shown)?;
    // The line a record starts on, counted here: the reader's own count
    // misses blank lines and `\r\n` line ends, and a record's position may
    // be the line end before it.
    let newlines: Vec<usize> = text.match_indices('\n').map(|(i, _)| i).collect();
    let line_of = |byte: u64| {
        let mut at = usize::try_from(byte).unwrap_or(text.len()).min(text.len());
        while text.as_bytes().get(at).is_some_and(|b| matches!(b, b'\r' | b'\n')) {
            at += 1;
        }
        newlines.partition_point(|&i| i < at) as u64 + 1
    };
    let grid = grader.grid().clone();
    let style = coords();
    let mut rows = Vec::new();
    let mut record = csv::StringRecord::new();
    loop {
        let number = line_of(reader.position().byte());
        match reader.read_record(&mut record) {
            Ok(false) => break,
            Ok(true) => {}
            Err(e) => {
                // A broken record (say, bad quoting) is that row's error.
                let at = e.position().map_or(number, |p| line_of(p.byte()));
                rows.push(Row {
                    number: at,
                    input: Input::of(&columns, &csv::StringRecord::new()),
                    outcome: Outcome::Error(format!("row {at}: {e}")),
                });
                continue;
            }
        }
        let number = record.position().map_or(number, |p| line_of(p.byte()));
        let record = mend(&record, delimiter);
        let input = Input::of(&columns, &record);
        let extra = record.iter().skip(header.len()).any(|f| !f.is_empty());
        let outcome = match read_submission(&grid, style, &columns.fields(&record)) {
            _ if extra => Outcome::Error(format!(
                "row {number}: the row has {} fields, the header {}: put a cell written with a comma in quotes, \"3,3\", or separate the fields with `;`",
                record.len(),
                header.len()
            )),
            Err(e) if record.len() < header.len() => Outcome::Error(format!(
                "row {number}: {e} (the row has {} of the header's {} fields)",
                record.len(),
                header.len()
            )),
            Err(e) => Outcome::Error(format!("row {number}: {e}")),
            Ok(sub) => match grade_one(grader, &sub) {
                Ok(graded) => Outcome::Graded(Box::new((sub, graded))),
                Err(e) => Outcome::Error(format!("row {number}: {e}")),
            },
        };
        rows.push(Row { number, input, outcome });
    }
    Ok(rows)
}

const CSV_HEADER: [&str; 16] = [
    "input_row",
    "student",
    "cell",
    "sweep",
    "fixed_point",
    "action",
    "policy",
    "answer",
    "question",
    "row",
    "col",
    "expected",
    "correct",
    "diagnosis",
    "diagnosis_value",
    "error",
];

fn csv_row(row: &Row) -> Vec<String> {
    let i = &row.input;
    let mut out = vec![
        row.number.to_string(),
        i.student.clone(),
        i.cell.clone(),
        i.sweep.clone(),
        i.fixed_point.clone(),
        i.action.clone(),
        i.policy.clone(),
        i.answer.clone(),
    ];
    match &row.outcome {
        Outcome::Graded(b) => {
            let (sub, g) = b.as_ref();
            let v = &g.verdict;
            let prefer = match sub.answer {
                Answer::Action(a) => Some(a),
                Answer::Number(_) => None,
            };
            let names: Vec<&str> = v.diagnosis.iter().map(|d| d.name()).collect();
            let values: Vec<String> = v.findings.iter().map(|f| value_text(&f.value, prefer)).collect();
            out.extend([
                g.quantity.clone(),
                g.question.row.to_string(),
                g.question.col.to_string(),
                value_text(&v.expected, None),
                v.correct.to_string(),
                names.join(";"),
                values.join(";"),
                String::new(),
            ]);
        }
        Outcome::Error(e) => {
            out.extend(std::iter::repeat_n(String::new(), 7));
            out.push(e.clone());
        }
    }
    out
}

pub fn run(args: GradeArgs) -> Result<(), Failure> {
    let started = std::time::Instant::now();
    let grid = load_layout(&args.layout)?;
    let mut grader = args.grading.grader(grid)?;
    let (shown, text) = read_input(&args.answers)?;
    let rows = grade_rows(&text, &shown, &mut grader)?;
    let mut tally = Tally::default();
    for row in &rows {
        if let Outcome::Graded(b) = &row.outcome {
            tally.add(&b.1);
        }
    }
    let stdout = std::io::stdout();
    match args.format {
        GradeFormat::Csv => {
            let mut w = csv::WriterBuilder::new()
                .delimiter(sniff_delimiter(&text))
                .from_writer(stdout.lock());
            w.write_record(CSV_HEADER)?;
            for row in &rows {
                w.write_record(csv_row(row))?;
            }
            w.flush()?;
        }
        GradeFormat::Json => {
            let out_rows: Vec<RowJson> = rows
                .iter()
                .map(|row| {
                    let (record, error) = match &row.outcome {
                        Outcome::Graded(b) => (Some(RecordJson::new(&b.0, &b.1, false)), None),
                        Outcome::Error(e) => (None, Some(e.as_str())),
                    };
                    RowJson {
                        input_row: row.number,
                        student: &row.input.student,
                        input: &row.input,
                        record,
                        error,
                    }
                })
                .collect();
            let questions: Vec<QuestionJson> = tally
                .questions()
                .iter()
                .map(|q| QuestionJson {
                    question: &q.question,
                    answers: q.answers,
                    right: q.right,
                    mistakes: q
                        .common_mistakes()
                        .into_iter()
                        .map(|(d, count)| MistakeCount { kind: d.name(), count })
                        .collect(),
                })
                .collect();
            let v = serde_json::json!({ "rows": out_rows, "questions": questions });
            let mut out = stdout.lock();
            writeln!(out, "{v}")?;
        }
    }
    // The summary, for the person who ran it.
    let failed: Vec<String> = rows
        .iter()
        .filter(|r| matches!(r.outcome, Outcome::Error(_)))
        .map(|r| r.number.to_string())
        .collect();
    let graded = rows.len() - failed.len();
    eprintln!(
        "graded {graded} of {} ({}) in {:.2} s",
        crate::cli::count_of(rows.len(), "answer"),
        crate::cli::count_of(tally.questions().len(), "question"),
        started.elapsed().as_secs_f64()
    );
    for q in tally.questions() {
        eprintln!("  {}", q.summary());
    }
    if !failed.is_empty() {
        eprintln!(
            "{} row{} not graded (see {} error column): row{} {}",
            failed.len(),
            if failed.len() == 1 { "" } else { "s" },
            if failed.len() == 1 { "its" } else { "their" },
            if failed.len() == 1 { "" } else { "s" },
            failed.join(", ")
        );
    }
    Ok(())
}
