//! Every parser and link under hostile input (issue "Right answers off the
//! tested path"): layout text and JSON, share links, demonstration files and
//! links, saved Q tables and networks, the saved page state, exercise codes,
//! the Policy search view's run files, typed numbers and the Fluent
//! catalogue files fetched at run time.
//!
//! For each parser, with a fixed seed (runs replay) and small inputs:
//! - arbitrary text never panics, returns within a bound, and a refusal is a
//!   message; what it accepts prints back to the same thing;
//! - valid values print and parse back to themselves, bit for bit where the
//!   format promises it;
//! - a valid printed value cut, flipped or with characters inserted is
//!   refused with a message, or (formats without an integrity check) read as
//!   something that itself round-trips; a `v2:` share link is refused on
//!   every cut and every changed byte of its checked part.
// Native only: proptest is a native-only dev-dependency.
#![cfg(not(target_arch = "wasm32"))]

use proptest::collection::vec;
use proptest::prelude::*;
use proptest::sample::select;
use proptest::test_runner::{Config as ProptestConfig, RngAlgorithm, TestCaseError, TestRng, TestRunner};
use rl_lab::ball_in_cup::fields::{built_in_demonstration, Settings, SEARCH_FIELDS, TASK_FIELDS};
use rl_lab::ball_in_cup::run_file;
use rl_lab::ball_in_cup::SearchMethod;
use rl_lab::demos::{
    file as demo_file, link as demo_link, words, DemoError, Demonstrations, Step, StepProblem, Trajectory,
};
use rl_lab::exercise::{Ask, PolicySpec, Question, Solver, Stage};
use rl_lab::gridworld::presets::PRESETS;
use rl_lab::gridworld::{layout, Action, Cell, Gridworld, NoiseModel, Params, RewardConvention};
use rl_lab::i18n::{self, Arg, Lang, Localize, Text};
use rl_lab::learn::q_table::{QTable, QTableError};
use rl_lab::nn::{Activation, Network, NnError};
use rl_lab::number::{parse_number, parse_whole, NumberSpec};
use rl_lab::rng::LabRng;
use rl_lab::saved::{self, Saved, SavedLayout};
use rl_lab::share;
use serde_json::{json, Value};
use std::fmt::Debug;
use std::time::{Duration, Instant};

/// The seed of every property (32 bytes for ChaCha).
const SEED: [u8; 32] = *b"rl-lab parsers_fuzz.rs seed 0001";
/// Longer than any parse of these small inputs may take (a hang, not a slow machine).
const TIME_LIMIT: Duration = Duration::from_secs(5);

/// Runs `test` on `cases` values of `strategy` from the fixed seed; a
/// failure (or a panic inside `test`) is shrunk and reported.
fn check<S: Strategy>(cases: u32, strategy: S, test: impl Fn(S::Value) -> Result<(), TestCaseError>)
where
    S::Value: Debug,
{
    let config = ProptestConfig {
        cases,
        failure_persistence: None,
        ..ProptestConfig::default()
    };
    let mut runner = TestRunner::new_with_rng(config, TestRng::from_seed(RngAlgorithm::ChaCha, &SEED));
    if let Err(e) = runner.run(&strategy, test) {
        panic!("{e}");
    }
}

/// `f()`, failing the case when it takes longer than [`TIME_LIMIT`].
fn timed<T>(what: &str, f: impl FnOnce() -> T) -> Result<T, TestCaseError> {
    let start = Instant::now();
    let out = f();
    let took = start.elapsed();
    prop_assert!(took < TIME_LIMIT, "{what} took {took:?}");
    Ok(out)
}

/// A refusal says something: its `Display` is not blank.
fn says_something(e: &impl std::fmt::Display) -> Result<(), TestCaseError> {
    let s = e.to_string();
    prop_assert!(!s.trim().is_empty(), "an empty error message");
    Ok(())
}

/// A refusal shown on the page: a message in every language, every
/// argument filled in, never its bare id.
fn says_in_every_language(text: &Text) -> Result<(), TestCaseError> {
    for lang in Lang::ALL {
        let s = text.render(lang);
        prop_assert!(!s.trim().is_empty(), "{lang:?}: an empty message for {text:?}");
        prop_assert!(
            text.verbatim || s != text.id,
            "{lang:?}: `{}` is not in the catalogue",
            text.id
        );
        // Fluent writes a variable nobody gave as `{$name}`; user text may hold `{$` too.
        prop_assert!(
            s.matches("{$").count() <= quoted(text, lang).matches("{$").count(),
            "{lang:?}: an argument is missing: {s}"
        );
    }
    Ok(())
}

/// The text of `text`'s arguments (what it quotes from the input).
fn quoted(text: &Text, lang: Lang) -> String {
    if text.verbatim {
        return text.id.to_string();
    }
    text.args
        .iter()
        .map(|(_, a)| match a {
            Arg::Str(s) => s.clone(),
            Arg::Text(t) => t.render(lang),
            _ => String::new(),
        })
        .collect()
}

fn localized_error(e: &(impl Localize + std::fmt::Display)) -> Result<(), TestCaseError> {
    says_something(e)?;
    says_in_every_language(&e.text())
}

// ---------------------------------------------------------------- strategies

/// Characters a hostile text is made of: the formats' own punctuation,
/// look-alikes (the typographic minus, a byte-order mark, a line separator)
/// and anything else.
fn hostile_char() -> impl Strategy<Value = char> {
    prop_oneof![
        3 => select(vec![
            '.', '#', 'S', 'r', '+', '-', 'e', 'E', '0', '1', '9', ':', ';', ' ', '\t', '\n', '\r', '%', '=', '~', '_',
            '{', '}', '[', ']', '"', ',', '$', '*', 'u', 'U', 'x', 'k', 'd', 't', 'q',
        ]),
        1 => select(vec!['−', '–', '∞', 'é', '\u{0}', '\u{feff}', '\u{2028}', '\u{85}', '٣', '𝟙', '\u{7f}']),
        2 => any::<char>(),
    ]
}

fn hostile_string(max: usize) -> impl Strategy<Value = String> {
    vec(hostile_char(), 0..max).prop_map(String::from_iter)
}

/// Number spellings a parser must take or refuse cleanly.
fn number_spelling() -> impl Strategy<Value = String> {
    prop_oneof![
        select(vec![
            "NaN",
            "nan",
            "inf",
            "+inf",
            "-inf",
            "infinity",
            "Infinity",
            "1e400",
            "-1e400",
            "1e-400",
            "+1e308",
            "-0",
            "+0",
            "0x10",
            "1_000",
            "1,5",
            "1.5.5",
            ".5",
            "5.",
            "1e",
            "e1",
            "+-1",
            "--1",
            "−1",
            "٣",
            "1e+",
            "00001",
            "",
            "+",
            "-",
            ".",
            "1e309",
            "4.9e-324",
            "2.2250738585072014e-308",
        ])
        .prop_map(str::to_string),
        (1usize..400).prop_map(|n| "9".repeat(n)),
        (1usize..400).prop_map(|n| format!("0.{}1", "0".repeat(n))),
        any::<f64>().prop_map(|v| format!("{v}")),
        any::<f64>().prop_map(|v| format!("{v:e}")),
        any::<i64>().prop_map(|v| v.to_string()),
        any::<u64>().prop_map(|v| v.to_string()),
    ]
}

/// A finite f64 with |v| ≤ `max`, drawn over its bit patterns (so tiny,
/// subnormal and round values all come up), with either sign.
fn float_up_to(max: f64) -> impl Strategy<Value = f64> {
    let top = max.to_bits();
    prop_oneof![
        4 => (0..=top, any::<bool>()).prop_map(|(bits, negative)| {
            let v = f64::from_bits(bits);
            if negative {
                -v
            } else {
                v
            }
        }),
        2 => -max..=max,
        1 => select(vec![0.0, -0.0, max, -max, 5e-324, f64::MIN_POSITIVE, 0.1, 1.0 / 3.0, -0.04]),
    ]
}

/// A probability in [0, 1] (−0 included).
fn unit_float() -> impl Strategy<Value = f64> {
    prop_oneof![
        3 => (0..=1f64.to_bits()).prop_map(f64::from_bits),
        2 => 0.0..=1.0f64,
        1 => select(vec![0.0, -0.0, 1.0, 0.5, 0.2, 0.9, 5e-324]),
    ]
}

/// Any finite f64.
fn finite_float() -> impl Strategy<Value = f64> {
    prop_oneof![
        3 => any::<u64>().prop_map(f64::from_bits).prop_filter("finite", |v| v.is_finite()),
        1 => select(vec![0.0, -0.0, 1.0, -1.0, f64::MAX, f64::MIN, 5e-324, -5e-324, f64::MIN_POSITIVE]),
    ]
}

fn cell() -> impl Strategy<Value = Cell> {
    prop_oneof![
        5 => Just(Cell::Open),
        2 => Just(Cell::Wall),
        1 => Just(Cell::Start),
        2 => float_up_to(1e6).prop_map(Cell::Terminal),
        2 => float_up_to(1e6).prop_map(Cell::Reward),
    ]
}

fn params() -> impl Strategy<Value = Params> {
    (
        unit_float(),
        unit_float(),
        select(NoiseModel::ALL.to_vec()),
        float_up_to(1e6),
        select(RewardConvention::ALL.to_vec()),
    )
        .prop_map(|(discount, noise, noise_model, living_reward, convention)| Params {
            discount,
            noise,
            noise_model,
            living_reward,
            convention,
        })
}

/// A valid gridworld of up to 6 × 6 cells with random cells, parameters and
/// name (made valid: one start at most, an open cell, the adjacent model's
/// noise within its bound).
fn gridworld() -> impl Strategy<Value = Gridworld> {
    (1usize..=6, 1usize..=6)
        .prop_flat_map(|(rows, cols)| {
            (
                Just(rows),
                Just(cols),
                vec(cell(), rows * cols),
                params(),
                hostile_string(24),
            )
        })
        .prop_filter_map("a valid grid", |(rows, cols, mut cells, mut params, name)| {
            let mut seen_start = false;
            for c in &mut cells {
                if *c == Cell::Start {
                    if seen_start {
                        *c = Cell::Open;
                    }
                    seen_start = true;
                }
            }
            if !cells.iter().any(|c| c.is_open()) {
                cells[0] = Cell::Open;
            }
            let probe = Gridworld::new(name.clone(), rows, cols, cells.clone(), params).ok();
            match probe {
                Some(g) => Some(g),
                None if params.noise_model == NoiseModel::Adjacent => {
                    params.noise = 0.0;
                    let g = Gridworld::new(name.clone(), rows, cols, cells.clone(), params).ok()?;
                    params.noise = g.max_noise() * 0.5;
                    Gridworld::new(name, rows, cols, cells, params).ok()
                }
                None => None,
            }
        })
}

/// Everything of a grid, floats as bits: equal means the same layout bit for bit.
fn grid_bits(g: &Gridworld) -> impl PartialEq + Debug {
    let p = g.params();
    let cells: Vec<(u8, u64)> = g
        .cells()
        .iter()
        .map(|c| match *c {
            Cell::Open => (0, 0),
            Cell::Wall => (1, 0),
            Cell::Start => (2, 0),
            Cell::Terminal(r) => (3, r.to_bits()),
            Cell::Reward(r) => (4, r.to_bits()),
        })
        .collect();
    (
        g.name().to_string(),
        g.rows(),
        g.cols(),
        cells,
        [p.discount.to_bits(), p.noise.to_bits(), p.living_reward.to_bits()],
        p.noise_model,
        p.convention,
    )
}

/// One edit of a text's bytes (positions are taken modulo the length).
#[derive(Debug, Clone)]
enum Edit {
    Truncate(usize),
    Flip(usize, u8),
    Set(usize, u8),
    Insert(usize, String),
    Delete(usize, usize),
}

fn edits() -> impl Strategy<Value = Vec<Edit>> {
    let insertion = prop_oneof![
        select(vec![
            "0", "9", "-", "+", ".", "e", "#", "S", "r", "\n", "\r\n", " ", ";", "%", "%2", "%0A", "=", "{", "}", "[",
            "]", "\"", ",", ":", "null", "NaN", "1e999", "-0", "é", "∞", "−", "\u{0}", "\u{feff}", "~", "_", "u", "U",
            "x", ";check=", "v1:", "v2:",
        ])
        .prop_map(str::to_string),
        hostile_string(4),
    ];
    vec(
        prop_oneof![
            any::<usize>().prop_map(Edit::Truncate),
            (any::<usize>(), 0u8..8).prop_map(|(p, b)| Edit::Flip(p, 1 << b)),
            (any::<usize>(), any::<u8>()).prop_map(|(p, b)| Edit::Set(p, b)),
            (any::<usize>(), insertion).prop_map(|(p, s)| Edit::Insert(p, s)),
            (any::<usize>(), 1usize..8).prop_map(|(p, n)| Edit::Delete(p, n)),
        ],
        1..4,
    )
}

/// `text` with `edits` applied to its bytes; bytes that are no longer UTF-8
/// become U+FFFD (what a browser or a file reader hands over).
fn edited(text: &str, edits: &[Edit]) -> String {
    let mut b = text.as_bytes().to_vec();
    for e in edits {
        let n = b.len();
        match e {
            Edit::Truncate(p) => b.truncate(p % (n + 1)),
            Edit::Flip(p, mask) if n > 0 => b[p % n] ^= mask,
            Edit::Set(p, v) if n > 0 => b[p % n] = *v,
            Edit::Insert(p, s) => {
                let i = p % (n + 1);
                b.splice(i..i, s.bytes());
            }
            Edit::Delete(p, len) => {
                let i = p % (n + 1);
                b.drain(i..(i + len).min(n));
            }
            _ => {}
        }
    }
    String::from_utf8_lossy(&b).into_owned()
}

/// JSON values a reader must take or refuse cleanly.
fn hostile_json() -> impl Strategy<Value = Value> {
    prop_oneof![
        3 => select(vec![
            Value::Null,
            json!(true),
            json!(-0.0),
            json!(0),
            json!(1),
            json!(-1),
            json!(1.5),
            json!(2.0),
            json!(1e308),
            json!(-1e308),
            json!(5e-324),
            json!(1e-300),
            json!(1e-9),
            json!(u64::MAX),
            json!(i64::MIN),
            json!(4096),
            json!(1_000_000_000u64),
            json!(""),
            json!("NaN"),
            json!("inf"),
            json!("up"),
            json!("."),
            json!("+1e400"),
            json!("rl-lab-network"),
            json!("rl-lab-q-table"),
            json!([]),
            json!({}),
            json!([[]]),
            json!([null]),
            json!([1, 2, 3, 4]),
            json!([[[0.0, 0.0, 0.0, 0.0]]]),
            json!({"row": 0, "col": 0}),
        ]),
        1 => finite_float().prop_map(|v| json!(v)),
        1 => any::<i64>().prop_map(|v| json!(v)),
        1 => hostile_string(12).prop_map(Value::String),
    ]
}

/// Random JSON documents (nested up to a few levels).
fn json_soup() -> impl Strategy<Value = Value> {
    hostile_json().prop_recursive(4, 48, 6, |inner| {
        prop_oneof![
            vec(inner.clone(), 0..6).prop_map(Value::Array),
            vec(
                (
                    prop_oneof![
                        select(vec![
                            "format",
                            "version",
                            "name",
                            "gamma",
                            "noise",
                            "noise_model",
                            "living_reward",
                            "reward_convention",
                            "grid",
                            "demonstrations",
                            "row",
                            "col",
                            "action",
                            "rows",
                            "cols",
                            "actions",
                            "q",
                            "layers",
                            "inputs",
                            "outputs",
                            "activation",
                            "weights",
                            "biases",
                            "current",
                            "layouts",
                            "preset",
                            "mode",
                            "physics",
                            "search",
                            "demonstration",
                            "times",
                            "positions",
                            "theta",
                            "primitive",
                            "time_step",
                            "duration",
                        ])
                        .prop_map(str::to_string),
                        hostile_string(6),
                    ],
                    inner
                ),
                0..6
            )
            .prop_map(|kv| Value::Object(kv.into_iter().collect())),
        ]
    })
}

/// Text a JSON reader may be handed: random documents, deep nesting,
/// non-JSON number spellings, or any string.
fn json_text() -> impl Strategy<Value = String> {
    prop_oneof![
        3 => json_soup().prop_map(|v| v.to_string()),
        1 => (1usize..3000, select(vec!["[", "{\"a\":", "[{\"q\":", "{\"layers\":["])).prop_map(|(n, open)| open.repeat(n)),
        1 => (1usize..200).prop_map(|n| format!("{}1{}", "[".repeat(n), "]".repeat(n))),
        1 => number_spelling(),
        1 => hostile_string(64),
    ]
}

/// One edit of a JSON document: a value replaced, a key removed or added.
#[derive(Debug, Clone)]
enum JsonEdit {
    Replace(usize, Value),
    Remove(usize),
    AddKey(usize, String, Value),
}

fn json_edits() -> impl Strategy<Value = Vec<JsonEdit>> {
    vec(
        prop_oneof![
            3 => (any::<usize>(), hostile_json()).prop_map(|(p, v)| JsonEdit::Replace(p, v)),
            1 => any::<usize>().prop_map(JsonEdit::Remove),
            1 => (any::<usize>(), hostile_string(6), hostile_json()).prop_map(|(p, k, v)| JsonEdit::AddKey(p, k, v)),
        ],
        1..4,
    )
}

/// Every JSON pointer of `v` (the root first).
fn pointers(v: &Value, at: String, out: &mut Vec<String>) {
    out.push(at.clone());
    match v {
        Value::Array(a) => {
            for (i, x) in a.iter().enumerate() {
                pointers(x, format!("{at}/{i}"), out);
            }
        }
        Value::Object(m) => {
            for (k, x) in m {
                pointers(x, format!("{at}/{}", k.replace('~', "~0").replace('/', "~1")), out);
            }
        }
        _ => {}
    }
}

fn json_edited(v: &Value, edits: &[JsonEdit]) -> Value {
    let mut v = v.clone();
    for e in edits {
        let mut all = Vec::new();
        pointers(&v, String::new(), &mut all);
        let pick = |p: usize| all[p % all.len()].clone();
        match e {
            JsonEdit::Replace(p, new) => {
                if let Some(x) = v.pointer_mut(&pick(*p)) {
                    *x = new.clone();
                }
            }
            JsonEdit::Remove(p) => {
                let at = pick(*p);
                if let Some((parent, last)) = at.rsplit_once('/') {
                    let key = last.replace("~1", "/").replace("~0", "~");
                    match v.pointer_mut(parent) {
                        Some(Value::Object(m)) => {
                            m.remove(&key);
                        }
                        Some(Value::Array(a)) => {
                            if let Ok(i) = key.parse::<usize>() {
                                if i < a.len() {
                                    a.remove(i);
                                }
                            }
                        }
                        _ => {}
                    }
                }
            }
            JsonEdit::AddKey(p, key, new) => {
                if let Some(Value::Object(m)) = v.pointer_mut(&pick(*p)) {
                    m.insert(key.clone(), new.clone());
                }
            }
        }
    }
    v
}

// ------------------------------------------------------------ layout (text)

/// Lines that look like a layout: headers, rows of cell tokens, comments.
fn layout_soup() -> impl Strategy<Value = String> {
    let key = prop_oneof![
        4 => select(layout::KEYS.to_vec()).prop_map(str::to_string),
        1 => hostile_string(6),
    ];
    let value = prop_oneof![
        number_spelling(),
        select(vec![
            "perpendicular",
            "stay",
            "adjacent",
            "state",
            "transition",
            "sideways",
            ""
        ])
        .prop_map(str::to_string),
        hostile_string(12),
    ];
    let token = prop_oneof![
        4 => select(vec![".", "#", "S", "+1", "-1", "r-1", "r+0.5", "r", "rr1", "0", "-100"]).prop_map(str::to_string),
        2 => number_spelling(),
        1 => number_spelling().prop_map(|n| format!("r{n}")),
        1 => hostile_string(4),
    ];
    let line = prop_oneof![
        2 => (key, select(vec![":", " : ", ":  "]), value).prop_map(|(k, sep, v)| format!("{k}{sep}{v}")),
        4 => (vec(token, 0..8), select(vec![" ", "  ", "\t", " \u{a0}"])).prop_map(|(t, sep)| t.join(sep)),
        1 => hostile_string(20).prop_map(|s| format!(";{s}")),
        1 => hostile_string(30),
    ];
    (vec(line, 0..10), select(vec!["\n", "\r\n", "\r"])).prop_map(|(lines, nl)| lines.join(nl))
}

/// What a parser accepted is a layout: it prints and reads back to itself.
fn reprints(g: &Gridworld) -> Result<(), TestCaseError> {
    let text = layout::print(g);
    let again = layout::parse(&text).map_err(|e| TestCaseError::fail(format!("{e} in the printed\n{text}")))?;
    prop_assert_eq!(grid_bits(&again), grid_bits(g), "printed as\n{}", text);
    let json = layout::to_json(g);
    let again = layout::from_json(&json).map_err(|e| TestCaseError::fail(format!("{e} in the JSON\n{json}")))?;
    prop_assert_eq!(grid_bits(&again), grid_bits(g), "as JSON\n{}", json);
    Ok(())
}

fn parse_layout(text: &str) -> Result<(), TestCaseError> {
    match timed("layout::parse", || layout::parse(text))? {
        Ok(g) => reprints(&g),
        Err(e) => {
            // The place named is in the text.
            prop_assert!(e.line >= 1 && e.column >= 1, "{e:?}");
            prop_assert!(e.line <= text.lines().count().max(1), "line {} of {text:?}", e.line);
            if let Some(line) = text.lines().nth(e.line - 1) {
                prop_assert!(e.column <= line.chars().count() + 1, "{e:?} in {line:?}");
            }
            localized_error(&e)
        }
    }
}

#[test]
fn layout_text_parser_takes_or_refuses_any_text_and_what_it_takes_reprints_to_itself() {
    check(256, prop_oneof![3 => layout_soup(), 1 => hostile_string(200)], |text| {
        parse_layout(&text)
    });
}

#[test]
fn layouts_print_and_parse_back_bit_for_bit() {
    check(256, gridworld(), |g| reprints(&g));
}

#[test]
fn an_edited_layout_text_is_refused_with_a_message_or_read_as_a_layout_that_reprints() {
    check(256, (gridworld(), edits()), |(g, e)| {
        parse_layout(&edited(&layout::print(&g), &e))
    });
}

// ------------------------------------------------------------ layout (JSON)

fn parse_layout_json(text: &str) -> Result<(), TestCaseError> {
    match timed("layout::from_json", || layout::from_json(text))? {
        Ok(g) => reprints(&g),
        Err(e) => localized_error(&e),
    }
}

#[test]
fn layout_json_reader_takes_or_refuses_any_text() {
    check(256, json_text(), |text| parse_layout_json(&text));
}

#[test]
fn an_edited_layout_json_is_refused_with_a_message_or_read_as_a_layout_that_reprints() {
    check(256, (gridworld(), edits(), json_edits()), |(g, e, je)| {
        let json = layout::to_json(&g);
        parse_layout_json(&edited(&json, &e))?;
        let value: Value = serde_json::from_str(&json).unwrap();
        parse_layout_json(&json_edited(&value, &je).to_string())
    });
}

// --------------------------------------------------------------- share links

fn extras() -> impl Strategy<Value = Vec<(String, String)>> {
    vec(
        (
            prop_oneof![
                select(vec![
                    "mode", "decimals", "q", "exercise", "demos", "tab", "lang", "embed", "check", ""
                ])
                .prop_map(str::to_string),
                hostile_string(6),
            ],
            hostile_string(12),
        ),
        0..4,
    )
}

fn encode_with(g: &Gridworld, extras: &[(String, String)]) -> String {
    let pairs: Vec<(&str, String)> = extras.iter().map(|(k, v)| (k.as_str(), v.clone())).collect();
    share::encode_with(g, &pairs)
}

/// What a link opens: its layout and its settings.
type Opened = (Gridworld, Vec<(String, String)>);

fn decode_share(fragment: &str) -> Result<Option<Opened>, TestCaseError> {
    let out = timed("share::decode_with", || share::decode_with(fragment))?;
    for key in ["lang", "demos", "mode", "check", ""] {
        timed("share::extra", || share::extra(fragment, key))?;
        timed("share::checked_extra", || share::checked_extra(fragment, key))?;
    }
    match out {
        Ok(opened) => {
            reprints(&opened.0)?;
            Ok(Some(opened))
        }
        Err(e) => {
            localized_error(&e)?;
            if let share::ShareError::BadEscape(at) = e {
                // The character named is the escape's `%`.
                let f = fragment.strip_prefix('#').unwrap_or(fragment);
                prop_assert_eq!(f.chars().nth(at - 1), Some('%'), "{:?} in {:?}", e, f);
            }
            Ok(None)
        }
    }
}

#[test]
fn share_links_take_or_refuse_any_fragment() {
    let fragment = prop_oneof![
        (
            select(vec!["", "#", "v1:", "#v1:", "v2:", "#v2:", "v3:", "V2:"]),
            hostile_string(60),
            prop_oneof![
                Just(String::new()),
                (any::<u64>(), any::<u32>()).prop_map(|(n, c)| format!(";check={n}.{c:08x}")),
                hostile_string(20).prop_map(|s| format!(";check={s}")),
            ],
        )
            .prop_map(|(p, body, check)| format!("{p}{body}{check}")),
        (layout_soup(), extras()).prop_map(|(text, extras)| {
            // A layout that may not parse, escaped into a v1 link, and its v2 form.
            let mut f = String::from("v1:");
            for b in text.bytes() {
                f.push_str(&format!("%{b:02X}"));
            }
            for (k, v) in extras {
                f.push_str(&format!(";{k}={v}"));
            }
            f
        }),
    ];
    check(256, fragment, |f| decode_share(&f).map(|_| ()));
}

#[test]
fn share_links_round_trip_the_layout_and_every_setting_bit_for_bit() {
    check(128, (gridworld(), extras()), |(g, extras)| {
        let f = encode_with(&g, &extras);
        prop_assert!(f.starts_with("v2:"));
        let (back, got) = share::decode_with(&f).map_err(|e| TestCaseError::fail(e.to_string()))?;
        prop_assert_eq!(grid_bits(&back), grid_bits(&g));
        prop_assert_eq!(&got, &extras);
        for (k, _) in &extras {
            let first = extras.iter().find(|(k2, _)| k2 == k).map(|(_, v)| v.clone());
            let want = if k == "check" { None } else { first };
            prop_assert_eq!(share::extra(&f, k), want, "setting `{}`", k);
        }
        Ok(())
    });
}

/// What a damaged `v2:` link must never do: open (a grid, or a setting of
/// its checked part other than the one it was made with).
fn refused(original: &str, damaged: &str, settings: &[(String, String)]) -> Result<(), TestCaseError> {
    if let Some((g, _)) = decode_share(damaged)? {
        return Err(TestCaseError::fail(format!(
            "the damaged link {damaged:?} (made as {original:?}) opened {:?}",
            g.name()
        )));
    }
    for (k, v) in settings {
        let got = share::checked_extra(damaged, k);
        prop_assert!(
            got.is_none() || got.as_ref() == Some(v),
            "the damaged link {damaged:?} gave `{k}` = {got:?}, made with {v:?}"
        );
    }
    Ok(())
}

/// The cuts and changed bytes (`(position, new byte)`, positions modulo the
/// length of the checked part) of `f`: refused. A change in the check itself
/// opens nothing but the link that was made.
fn cuts_and_changes_are_refused(
    f: &str,
    settings: &[(String, String)],
    cuts: impl IntoIterator<Item = usize>,
    changes: impl IntoIterator<Item = (usize, u8)>,
) -> Result<(), TestCaseError> {
    let check_at = f.rfind(";check=").expect("a v2 link has its check");
    for cut in cuts {
        refused(f, &f[..cut % f.len()], settings)?;
    }
    let made = share::decode_with(f).map_err(|e| TestCaseError::fail(e.to_string()))?;
    for (i, new) in changes {
        let mut changed = f.as_bytes().to_vec();
        let i = i % f.len();
        if changed[i] == new {
            continue;
        }
        changed[i] = new;
        let changed = String::from_utf8(changed).expect("ASCII");
        if i < check_at {
            refused(f, &changed, settings)?;
        } else if let Some((g, extras)) = decode_share(&changed)? {
            prop_assert_eq!(grid_bits(&g), grid_bits(&made.0), "{}", changed);
            prop_assert_eq!(&extras, &made.1, "{}", changed);
        }
    }
    Ok(())
}

#[test]
fn every_cut_and_every_changed_byte_of_a_preset_s_v2_link_is_refused() {
    let settings = vec![
        ("mode".to_string(), "value-iteration".to_string()),
        ("tab".to_string(), "demos".to_string()),
        ("demos".to_string(), "2.0-UURRs_0.1-L.".to_string()),
        ("exercise".to_string(), "u~2_0~vi~k2~d2".to_string()),
    ];
    let replacements = |b: u8| {
        [
            b ^ 0x01,
            b ^ 0x02,
            b ^ 0x20,
            b'0',
            b'1',
            b'f',
            b'+',
            b'%',
            b';',
            b'=',
            b'.',
            b'A',
            b'a',
            b'x',
        ]
        .into_iter()
        .filter(u8::is_ascii)
    };
    for p in PRESETS {
        let f = encode_with(&p.layout(), &settings);
        let changes: Vec<(usize, u8)> = f
            .bytes()
            .enumerate()
            .flat_map(|(i, b)| replacements(b).map(move |new| (i, new)))
            .collect();
        cuts_and_changes_are_refused(&f, &settings, 0..f.len(), changes).unwrap_or_else(|e| panic!("{}: {e}", p.id));
    }
}

#[test]
fn a_random_v2_link_cut_anywhere_or_changed_anywhere_in_its_checked_part_is_refused() {
    let ascii = prop_oneof![0u8..0x80, select(b"%;=.0123456789abcdefABCDEF+-".to_vec())];
    check(
        128,
        (
            gridworld(),
            extras(),
            vec(any::<usize>(), 1..24),
            vec((any::<usize>(), ascii), 1..48),
        ),
        |(g, extras, cuts, changes)| cuts_and_changes_are_refused(&encode_with(&g, &extras), &extras, cuts, changes),
    );
}

#[test]
fn an_edited_v1_link_is_refused_with_a_message_or_opens_a_layout_that_reprints() {
    check(256, (gridworld(), extras(), edits()), |(g, extras, e)| {
        // A v1 link as links made before the check carried it (which had no `check`).
        let extras: Vec<_> = extras.into_iter().filter(|(k, _)| k != "check").collect();
        let v2 = encode_with(&g, &extras);
        let v1 = format!("v1:{}", &v2[3..v2.rfind(";check=").unwrap()]);
        let (back, _) = share::decode_with(&v1).map_err(|e| TestCaseError::fail(e.to_string()))?;
        prop_assert_eq!(grid_bits(&back), grid_bits(&g));
        decode_share(&edited(&v1, &e)).map(|_| ())
    });
}

// ------------------------------------------------------- demonstration files

fn action() -> impl Strategy<Value = Action> {
    select(Action::ALL.to_vec())
}

fn trajectory(max_index: usize) -> impl Strategy<Value = Trajectory> {
    (
        vec(
            (0..=max_index, 0..=max_index, action()).prop_map(|(row, col, action)| Step { row, col, action }),
            1..6,
        ),
        proptest::option::of((0..=max_index, 0..=max_index)),
    )
        .prop_map(|(steps, end)| Trajectory { steps, end })
}

fn parse_demo_file(text: &str) -> Result<(), TestCaseError> {
    match timed("demos::file::parse", || demo_file::parse(text))? {
        Ok(d) => {
            let again = demo_file::parse(&demo_file::to_json(&d)).map_err(|e| TestCaseError::fail(e.to_string()))?;
            prop_assert_eq!(again, d);
            Ok(())
        }
        Err(e) => {
            if let DemoError::Step {
                problem: StepProblem::BadIndex { value, .. },
                ..
            } = &e
            {
                // "expected a whole number ≥ 0" is not said of one.
                let whole = value
                    .parse::<f64>()
                    .is_ok_and(|x| x.fract() == 0.0 && (0.0..9e15).contains(&x));
                prop_assert!(!whole, "{}", e);
            }
            says_something(&e)?;
            says_in_every_language(&words::demo_error(&e))
        }
    }
}

#[test]
fn demonstration_files_are_read_or_refused_whatever_the_text() {
    check(256, json_text(), |text| parse_demo_file(&text));
}

#[test]
fn demonstrations_write_and_read_back_the_same() {
    check(256, vec(trajectory(usize::MAX), 0..5), |t| {
        let d = Demonstrations::new(t);
        let back = demo_file::parse(&demo_file::to_json(&d)).map_err(|e| TestCaseError::fail(e.to_string()))?;
        prop_assert_eq!(back, d);
        Ok(())
    });
}

#[test]
fn an_edited_demonstration_file_is_refused_with_a_message_or_read_as_a_set_that_round_trips() {
    check(256, (vec(trajectory(20), 1..4), edits(), json_edits()), |(t, e, je)| {
        let text = demo_file::to_json(&Demonstrations::new(t));
        parse_demo_file(&edited(&text, &e))?;
        let value: Value = serde_json::from_str(&text).unwrap();
        parse_demo_file(&json_edited(&value, &je).to_string())
    });
}

// ------------------------------------------------------- demonstration links

/// A demonstration whose cells are neighbours (or the same cell), as on
/// any layout: a start and moves of at most one cell.
fn walked_trajectory() -> impl Strategy<Value = Trajectory> {
    (
        (0usize..1000, 0usize..1000),
        vec(
            (action(), select(vec![(0i64, 0i64), (-1, 0), (1, 0), (0, -1), (0, 1)])),
            1..12,
        ),
        any::<bool>(),
    )
        .prop_map(|(start, moves, ended)| {
            let mut at = start;
            let mut steps = Vec::new();
            for (action, (dr, dc)) in moves {
                steps.push(Step {
                    row: at.0,
                    col: at.1,
                    action,
                });
                at = ((at.0 as i64 + dr).max(0) as usize, (at.1 as i64 + dc).max(0) as usize);
            }
            Trajectory {
                steps,
                end: ended.then_some(at),
            }
        })
}

fn decode_demo_link(text: &str) -> Result<(), TestCaseError> {
    match timed("demos::link::decode", || demo_link::decode(text))? {
        Ok(d) => {
            let again = demo_link::encode(&d).map_err(|e| TestCaseError::fail(e.to_string()))?;
            prop_assert_eq!(demo_link::decode(&again), Ok(d));
            Ok(())
        }
        Err(e) => {
            says_something(&e)?;
            says_in_every_language(&words::link_error(&e))
        }
    }
}

#[test]
fn demonstration_links_are_read_or_refused_whatever_the_text() {
    let soup = vec(
        prop_oneof![
            select(vec![
                "U", "R", "D", "L", "u", "r", "d", "l", "s", ".", "-", "_", "0", "4.0-", "999999", "1234567"
            ])
            .prop_map(str::to_string),
            hostile_string(3),
        ],
        0..30,
    )
    .prop_map(|parts| parts.concat());
    check(256, soup, |text| decode_demo_link(&text));
}

#[test]
fn demonstration_links_encode_and_decode_back_the_same() {
    check(256, vec(walked_trajectory(), 0..5), |t| {
        let d = Demonstrations::new(t);
        let text = demo_link::encode(&d).map_err(|e| TestCaseError::fail(e.to_string()))?;
        prop_assert_eq!(demo_link::decode(&text), Ok(d));
        Ok(())
    });
}

#[test]
fn an_edited_demonstration_link_is_refused_with_a_message_or_read_as_a_set_that_round_trips() {
    check(256, (vec(walked_trajectory(), 1..4), edits()), |(t, e)| {
        let text = demo_link::encode(&Demonstrations::new(t)).map_err(|e| TestCaseError::fail(e.to_string()))?;
        decode_demo_link(&edited(&text, &e))
    });
}

// ----------------------------------------------------------------- Q tables

fn q_table() -> impl Strategy<Value = QTable> {
    (1usize..=5, 1usize..=5)
        .prop_flat_map(|(rows, cols)| {
            (
                Just(rows),
                Just(cols),
                vec(
                    proptest::option::of(proptest::array::uniform4(finite_float())),
                    rows * cols,
                ),
            )
        })
        .prop_map(|(rows, cols, cells)| QTable::from_cells(rows, cols, &cells))
}

fn q_bits(t: &QTable) -> impl PartialEq + Debug {
    let cells: Vec<Option<[u64; 4]>> = t.cells().iter().map(|c| c.map(|q| q.map(f64::to_bits))).collect();
    (t.rows, t.cols, t.format.clone(), t.version, t.actions.clone(), cells)
}

fn read_q_table(text: &str) -> Result<(), TestCaseError> {
    match timed("QTable::from_json", || QTable::from_json(text))? {
        Ok(t) => {
            prop_assert_eq!(t.cells().len(), t.rows * t.cols);
            let again = QTable::from_json(&t.to_json()).map_err(|e| TestCaseError::fail(e.to_string()))?;
            prop_assert_eq!(q_bits(&again), q_bits(&t));
            Ok(())
        }
        Err(e) => {
            if let QTableError::Version(v) = e {
                // The version named is the one the file gives.
                let value: Value = serde_json::from_str(text).expect("JSON, read before its version");
                prop_assert_eq!(value["version"].as_u64(), Some(v), "{}", text);
            }
            says_something(&e)?;
            says_in_every_language(&e.text("q.json"))
        }
    }
}

#[test]
fn q_tables_are_read_or_refused_whatever_the_text() {
    check(256, json_text(), |text| read_q_table(&text));
}

#[test]
fn q_tables_save_and_read_back_bit_for_bit() {
    check(256, q_table(), |t| {
        let back = QTable::from_json(&t.to_json()).map_err(|e| TestCaseError::fail(e.to_string()))?;
        prop_assert_eq!(q_bits(&back), q_bits(&t));
        Ok(())
    });
}

#[test]
fn an_edited_q_table_is_refused_with_a_message_or_read_as_a_table_that_round_trips() {
    check(256, (q_table(), edits(), json_edits()), |(t, e, je)| {
        let text = t.to_json();
        read_q_table(&edited(&text, &e))?;
        let value: Value = serde_json::from_str(&text).unwrap();
        read_q_table(&json_edited(&value, &je).to_string())
    });
}

// ----------------------------------------------------------------- networks

fn network() -> impl Strategy<Value = Network> {
    (
        vec(1usize..=5, 2..=4),
        select(Activation::ALL.to_vec()),
        select(Activation::ALL.to_vec()),
        any::<u64>(),
        vec(finite_float(), 0..8),
    )
        .prop_map(|(sizes, hidden, output, seed, extremes)| {
            let mut n = Network::new(&sizes, hidden, output, &mut LabRng::new(seed)).expect("small sizes");
            // Some parameters anywhere in f64's range, the others as drawn.
            for (k, v) in extremes.into_iter().enumerate() {
                let layer = &mut n.layers[k % sizes.len().saturating_sub(1).max(1)];
                let i = (k * 7) % layer.weights.len();
                layer.weights[i] = v;
                let j = k % layer.biases.len();
                layer.biases[j] = -v;
            }
            n
        })
}

fn network_bits(n: &Network) -> impl PartialEq + Debug {
    n.layers
        .iter()
        .map(|l| {
            (
                l.inputs,
                l.outputs,
                l.activation,
                l.weights.iter().map(|w| w.to_bits()).collect::<Vec<_>>(),
                l.biases.iter().map(|b| b.to_bits()).collect::<Vec<_>>(),
            )
        })
        .collect::<Vec<_>>()
}

fn read_network(text: &str) -> Result<(), TestCaseError> {
    match timed("Network::from_json", || Network::from_json(text))? {
        Ok(n) => {
            prop_assert_eq!(n.validate(), Ok(()));
            let again = Network::from_json(&n.to_json()).map_err(|e| TestCaseError::fail(e.to_string()))?;
            prop_assert_eq!(network_bits(&again), network_bits(&n));
            Ok(())
        }
        Err(e) => {
            if let NnError::Version(v) = e {
                let value: Value = serde_json::from_str(text).expect("JSON, read before its version");
                prop_assert_eq!(value["version"].as_u64(), Some(u64::from(v)), "{}", text);
            }
            says_something(&e)
        }
    }
}

#[test]
fn networks_are_read_or_refused_whatever_the_text() {
    check(256, json_text(), |text| read_network(&text));
}

#[test]
fn networks_save_and_read_back_bit_for_bit() {
    check(256, network(), |n| {
        let back = Network::from_json(&n.to_json()).map_err(|e| TestCaseError::fail(e.to_string()))?;
        prop_assert_eq!(network_bits(&back), network_bits(&n));
        Ok(())
    });
}

#[test]
fn an_edited_network_is_refused_with_a_message_or_read_as_a_network_that_round_trips() {
    check(256, (network(), edits(), json_edits()), |(n, e, je)| {
        let text = n.to_json();
        read_network(&edited(&text, &e))?;
        let value: Value = serde_json::from_str(&text).unwrap();
        read_network(&json_edited(&value, &je).to_string())
    });
}

// ------------------------------------------------------- saved page state

fn saved_state() -> impl Strategy<Value = Saved> {
    (
        hostile_string(12),
        gridworld(),
        vec((hostile_string(12), gridworld()), 0..3),
        proptest::option::of(hostile_string(12)),
    )
        .prop_map(|(preset, current, layouts, mode)| Saved {
            preset,
            current,
            layouts: layouts
                .into_iter()
                .map(|(name, grid)| SavedLayout { name, grid })
                .collect(),
            mode,
        })
}

fn saved_bits(s: &Saved) -> impl PartialEq + Debug {
    (
        s.preset.clone(),
        grid_bits(&s.current),
        s.layouts
            .iter()
            .map(|l| (l.name.clone(), grid_bits(&l.grid)))
            .collect::<Vec<_>>(),
        s.mode.clone(),
    )
}

fn read_saved(text: &str) -> Result<(), TestCaseError> {
    match timed("saved::decode", || saved::decode(text))? {
        Ok(s) => {
            let again = saved::decode(&saved::encode(&s)).map_err(|e| TestCaseError::fail(e.to_string()))?;
            prop_assert_eq!(saved_bits(&again), saved_bits(&s));
            Ok(())
        }
        Err(e) => localized_error(&e),
    }
}

#[test]
fn the_saved_state_is_read_or_refused_whatever_the_text() {
    check(256, json_text(), |text| read_saved(&text));
}

#[test]
fn the_saved_state_writes_and_reads_back_bit_for_bit() {
    check(128, saved_state(), |s| {
        let back = saved::decode(&saved::encode(&s)).map_err(|e| TestCaseError::fail(e.to_string()))?;
        prop_assert_eq!(saved_bits(&back), saved_bits(&s));
        Ok(())
    });
}

#[test]
fn an_edited_saved_state_is_refused_with_a_message_or_read_as_a_state_that_round_trips() {
    check(128, (saved_state(), edits(), json_edits()), |(s, e, je)| {
        let text = saved::encode(&s);
        read_saved(&edited(&text, &e))?;
        let value: Value = serde_json::from_str(&text).unwrap();
        read_saved(&json_edited(&value, &je).to_string())
    });
}

// ----------------------------------------------------------- exercise codes

fn question() -> impl Strategy<Value = Question> {
    let ask = prop_oneof![
        Just(Ask::Utility),
        Just(Ask::GreedyAction),
        action().prop_map(Ask::QValue)
    ];
    let solver = prop_oneof![
        Just(Solver::ValueIteration),
        Just(Solver::Evaluation(PolicySpec::Optimal)),
        Just(Solver::Evaluation(PolicySpec::Random)),
        vec(proptest::option::of(action()), 0..30).prop_map(|a| Solver::Evaluation(PolicySpec::Arrows(a))),
    ];
    let stage = prop_oneof![Just(Stage::FixedPoint), (1usize..=1000).prop_map(Stage::Sweep)];
    let tolerance = proptest::option::of(finite_float().prop_map(f64::abs));
    (0usize..1000, 0usize..1000, ask, solver, stage, 0u8..=10, tolerance).prop_map(
        |(row, col, ask, solver, stage, decimals, tolerance)| Question {
            row,
            col,
            ask,
            solver,
            stage,
            decimals,
            tolerance,
        },
    )
}

fn question_bits(q: &Question) -> impl PartialEq + Debug {
    (
        q.row,
        q.col,
        q.ask,
        q.solver.clone(),
        q.stage,
        q.decimals,
        q.tolerance.map(f64::to_bits),
    )
}

fn read_code(code: &str) -> Result<(), TestCaseError> {
    match timed("Question::from_code", || Question::from_code(code))? {
        Ok(q) => {
            prop_assert_eq!(q.validate_shape(), Ok(()));
            let again = Question::from_code(&q.to_code()).map_err(|e| TestCaseError::fail(e.to_string()))?;
            prop_assert_eq!(question_bits(&again), question_bits(&q));
            Ok(())
        }
        Err(e) => localized_error(&e),
    }
}

#[test]
fn exercise_codes_are_read_or_refused_whatever_the_text() {
    let field = prop_oneof![
        select(vec![
            "u",
            "a",
            "q-up",
            "q-left",
            "q-",
            "vi",
            "pe-optimal",
            "pe-random",
            "pe-urdl.x",
            "pe-",
            "k1",
            "k0",
            "k1000",
            "k1001",
            "k9999999",
            "k99999999",
            "fp",
            "d0",
            "d10",
            "d11",
            "d255",
            "d256",
            "t0.01",
            "tinf",
            "tNaN",
            "t-0",
            "t-1",
            "t1e400",
            "2_0",
            "0_0",
            "9999999_1",
            "99999999_1",
            "_",
            "",
        ])
        .prop_map(str::to_string),
        number_spelling().prop_map(|n| format!("t{n}")),
        number_spelling().prop_map(|n| format!("k{n}")),
        hostile_string(6),
    ];
    check(256, vec(field, 0..8).prop_map(|f| f.join("~")), |code| read_code(&code));
}

#[test]
fn exercise_codes_print_and_read_back_bit_for_bit() {
    check(256, question(), |q| {
        let code = q.to_code();
        prop_assert!(
            code.bytes().all(|b| b.is_ascii_alphanumeric() || b"-._~".contains(&b)),
            "{}",
            code
        );
        let back = Question::from_code(&code).map_err(|e| TestCaseError::fail(e.to_string()))?;
        prop_assert_eq!(question_bits(&back), question_bits(&q));
        Ok(())
    });
}

#[test]
fn an_edited_exercise_code_is_refused_with_a_message_or_read_as_a_question_that_round_trips() {
    check(256, (question(), edits()), |(q, e)| {
        read_code(&edited(&q.to_code(), &e))
    });
}

// ---------------------------------------------------------------- run files

/// The Policy search view's settings: each field anywhere in its slider's
/// range, any seed and budget; kept when they make a task.
fn run_settings() -> impl Strategy<Value = (Settings, Vec<SearchMethod>, Option<usize>)> {
    let fields: Vec<_> = SEARCH_FIELDS.iter().chain(TASK_FIELDS.iter()).copied().collect();
    (
        vec((select(fields), 0.0..=1.0f64), 0..6),
        any::<u64>(),
        1usize..=10_000,
        1u8..8,
        proptest::option::of(0usize..100_000),
    )
        .prop_filter_map("settings that make a task", |(edits, seed, budget, mask, rollouts)| {
            let mut s = Settings {
                seed,
                budget,
                ..Settings::default()
            };
            for (spec, t) in edits {
                let mut v = spec.slider_min + t * (spec.slider_max - spec.slider_min);
                if spec.whole {
                    v = v.round();
                }
                s = s.with(spec.field, v);
            }
            s.build_task(&built_in_demonstration()).ok()?;
            let methods: Vec<SearchMethod> = SearchMethod::ALL
                .into_iter()
                .enumerate()
                .filter(|(i, _)| mask & (1 << i) != 0)
                .map(|(_, m)| m)
                .collect();
            Some((s, methods, rollouts))
        })
}

fn read_run(text: &str) -> Result<(), TestCaseError> {
    match timed("run_file::read", || run_file::read(text))? {
        Ok(run) => {
            let again = run_file::write(&run.settings, &run.demonstration, &run.methods, None).to_json();
            let back = run_file::read(&again).map_err(|e| TestCaseError::fail(e.to_string()))?;
            prop_assert_eq!(back, run);
            Ok(())
        }
        Err(e) => localized_error(&e),
    }
}

/// The numbers of a run file a hand edit may set to anything.
const RUN_FILE_NUMBERS: [&str; 22] = [
    "/physics/gravity",
    "/physics/string_length",
    "/physics/ball_radius",
    "/physics/ball_mass",
    "/physics/cup_inner_radius",
    "/physics/cup_depth",
    "/physics/cup_wall",
    "/physics/restitution",
    "/physics/contact_friction",
    "/physics/time_step",
    "/physics/duration",
    "/physics/max_hand_acceleration",
    "/reward/alpha",
    "/reward/shaping",
    "/basis_count",
    "/search/budget",
    "/search/rollouts",
    "/search/config/weight_exploration",
    "/search/config/finite_difference/perturbations",
    "/search/config/power/best_rollouts",
    "/search/config/reinforce/batch",
    "/demonstration/times/1",
];

fn hostile_number() -> impl Strategy<Value = Value> {
    prop_oneof![
        3 => select(vec![
            json!(0),
            json!(-0.0),
            json!(1),
            json!(2),
            json!(-1),
            json!(1e-9),
            json!(1e-300),
            json!(5e-324),
            json!(1e-4),
            json!(0.01),
            json!(0.011),
            json!(10),
            json!(20),
            json!(50),
            json!(51),
            json!(1000),
            json!(10_000),
            json!(10_001),
            json!(1e6),
            json!(1e308),
            json!(u64::MAX),
            Value::Null,
            json!("1"),
        ]),
        1 => finite_float().prop_map(|v| json!(v)),
    ]
}

#[test]
fn run_files_with_any_number_anywhere_are_read_or_refused_in_bounded_time() {
    let (settings, methods) = (Settings::default(), SearchMethod::ALL.to_vec());
    let text = run_file::write(&settings, &built_in_demonstration(), &methods, Some(12)).to_json();
    let value: Value = serde_json::from_str(&text).unwrap();
    check(
        256,
        vec((select(RUN_FILE_NUMBERS.to_vec()), hostile_number()), 1..4),
        |sets| {
            let mut v = value.clone();
            for (at, n) in sets {
                if let Some(x) = v.pointer_mut(at) {
                    *x = n;
                }
            }
            read_run(&v.to_string())
        },
    );
}

#[test]
fn run_files_are_read_or_refused_whatever_the_text() {
    check(128, json_text(), |text| read_run(&text));
}

#[test]
fn run_files_write_and_read_back_the_same_settings() {
    check(64, run_settings(), |(settings, methods, rollouts)| {
        let demo = built_in_demonstration();
        let text = run_file::write(&settings, &demo, &methods, rollouts).to_json();
        let run = run_file::read(&text).map_err(|e| TestCaseError::fail(e.to_string()))?;
        prop_assert_eq!(run.settings, settings);
        prop_assert_eq!(&run.demonstration, &demo);
        prop_assert_eq!(&run.methods, &methods);
        // Every number exactly: written again, the same text.
        prop_assert_eq!(
            run_file::write(&run.settings, &run.demonstration, &run.methods, rollouts).to_json(),
            text
        );
        Ok(())
    });
}

#[test]
fn an_edited_run_file_is_refused_with_a_message_or_read_as_a_run_that_round_trips() {
    check(
        96,
        (run_settings(), edits(), json_edits()),
        |((settings, methods, rollouts), e, je)| {
            let text = run_file::write(&settings, &built_in_demonstration(), &methods, rollouts).to_json();
            read_run(&edited(&text, &e))?;
            let value: Value = serde_json::from_str(&text).unwrap();
            read_run(&json_edited(&value, &je).to_string())
        },
    );
}

// ------------------------------------------------------------ typed numbers

fn number_spec() -> impl Strategy<Value = NumberSpec> {
    select(vec![
        NumberSpec::range(0.0, 1.0),
        NumberSpec::range(-1e6, 1e6),
        NumberSpec::range(f64::MIN, f64::MAX),
        NumberSpec::whole(1.0, 100_000.0),
        NumberSpec::range(0.0, 90.0).with_unit("°").min_exclusive(),
    ])
}

#[test]
fn typed_numbers_are_read_or_refused_whatever_the_text() {
    let text = prop_oneof![
        3 => number_spelling(),
        1 => (number_spelling(), select(vec![" ", "\t", "\u{a0}", ""]), select(vec!["", " ", "x", "%"]))
            .prop_map(|(n, pad, tail)| format!("{pad}{n}{tail}")),
        1 => hostile_string(40),
    ];
    check(256, (text, number_spec()), |(text, spec)| {
        match timed("parse_number", || parse_number(&text, &spec))? {
            Ok(v) => prop_assert!(spec.admits(v), "{text:?} gave {v}, outside {spec}"),
            Err(e) => localized_error(&e)?,
        }
        match timed("parse_whole", || parse_whole(&text, 0, u64::MAX))? {
            Ok(n) => {
                // A whole number read exactly is the number the one parser reads.
                if n <= 1 << 53 {
                    prop_assert_eq!(
                        parse_number(&text, &NumberSpec::whole(0.0, u64::MAX as f64)),
                        Ok(n as f64),
                        "{:?}",
                        text
                    );
                }
            }
            Err(e) => {
                localized_error(&e)?;
                // What the one parser reads as a whole number in range is not refused.
                if let Ok(v) = parse_number(&text, &NumberSpec::whole(0.0, (1u64 << 53) as f64)) {
                    return Err(TestCaseError::fail(format!(
                        "parse_whole refused {text:?} ({e}), which parse_number reads as {v}"
                    )));
                }
            }
        }
        Ok(())
    });
}

#[test]
fn typed_numbers_read_back_every_way_they_are_written_bit_for_bit() {
    check(256, (finite_float(), any::<u64>()), |(v, n)| {
        let spec = NumberSpec::range(f64::MIN, f64::MAX);
        let minus = |s: String| s.replacen('-', "−", 1);
        for text in [
            format!("{v}"),
            format!("{v:e}"),
            format!("  {v}\t"),
            format!("{v}").replace('.', ","),
            minus(format!("{v}")),
            minus(format!("{v:e}")),
        ] {
            let got = parse_number(&text, &spec).map_err(|e| TestCaseError::fail(format!("{text:?}: {e}")))?;
            prop_assert_eq!(got.to_bits(), v.to_bits(), "{:?}", text);
        }
        prop_assert_eq!(parse_whole(&n.to_string(), 0, u64::MAX), Ok(n));
        prop_assert_eq!(parse_whole(&format!(" +{n} "), 0, u64::MAX), Ok(n));
        Ok(())
    });
}

// ------------------------------------------------------- catalogue files

/// The Slovenian page file as the page fetches it (scripts/page-catalogue.sh).
fn slovenian_page_file() -> String {
    i18n::PAGE_RESOURCES
        .iter()
        .filter(|r| r.0 == Lang::Sl)
        .map(|r| format!("{}\n", r.2))
        .collect()
}

fn fetched(text: String) -> Vec<(&'static str, String, String)> {
    vec![("page.ftl", "i18n/sl/page.ftl".to_string(), text)]
}

/// Every message of the page, rendered in `lang`.
fn page_messages(lang: Lang) -> Vec<(String, String)> {
    i18n::ids_of(&i18n::PAGE_ENGLISH, Lang::En)
        .into_iter()
        .map(|id| {
            let text = i18n::tr(lang, &id);
            (id, text)
        })
        .collect()
}

/// A refused file added nothing: the page speaks English as before, and
/// Slovenian still falls back to it.
fn nothing_added(english: &[(String, String)]) -> Result<(), TestCaseError> {
    prop_assert!(!i18n::speaks(Lang::Sl));
    prop_assert_eq!(&page_messages(Lang::En), english);
    prop_assert_eq!(&page_messages(Lang::Sl), english);
    Ok(())
}

#[test]
fn a_catalogue_file_of_garbage_is_refused_with_a_message_and_english_keeps_working() {
    i18n::use_catalogue(&i18n::PAGE_ENGLISH);
    let english = page_messages(Lang::En);
    let fluentish = vec(
        prop_oneof![
            select(vec![
                "lang-file-invalid = x\n",
                "-term = t\n",
                "a = { $x }\n",
                "b = { NUMBER($x) }\n",
                "c = { $n ->\n  [one] one\n *[other] many\n}\n",
                "  .attr = v\n",
                "# comment\n",
                "<!DOCTYPE html>\n",
                "{\n",
                "}\n",
                "= no id\n",
                "\n",
            ])
            .prop_map(str::to_string),
            hostile_string(24),
        ],
        0..10,
    )
    .prop_map(|parts| parts.concat());
    check(256, prop_oneof![fluentish, hostile_string(200)], |text| {
        i18n::use_catalogue(&i18n::PAGE_ENGLISH);
        let e = timed("add_files", || i18n::add_files(Lang::Sl, fetched(text.clone())))?
            .err()
            .ok_or_else(|| TestCaseError::fail("garbage was taken as the Slovenian catalogue"))?;
        localized_error(&e)?;
        nothing_added(&english)
    });
}

#[test]
fn a_catalogue_file_cut_short_is_refused_or_speaks_every_message_as_the_whole_file() {
    i18n::use_catalogue(&i18n::PAGE_ENGLISH);
    let english = page_messages(Lang::En);
    let whole = slovenian_page_file();
    i18n::add_files(Lang::Sl, fetched(whole.clone())).expect("the real file");
    let slovenian = page_messages(Lang::Sl);
    let line_ends: Vec<usize> = whole.match_indices('\n').map(|(i, _)| i + 1).collect();
    let len = whole.len();
    // Cut at a line's end, in the last few lines, or anywhere.
    let cut_at = prop_oneof![
        select(line_ends),
        (1usize..200).prop_map(move |k| len - k),
        any::<usize>()
    ];
    check(256, cut_at, |p| {
        let mut cut = p % len;
        while !whole.is_char_boundary(cut) {
            cut -= 1;
        }
        i18n::use_catalogue(&i18n::PAGE_ENGLISH);
        match i18n::add_files(Lang::Sl, fetched(whole[..cut].to_string())) {
            Err(e) => {
                localized_error(&e)?;
                nothing_added(&english)
            }
            Ok(()) => {
                prop_assert_eq!(&page_messages(Lang::Sl), &slovenian, "cut at byte {} of {}", cut, len);
                Ok(())
            }
        }
    });
}

#[test]
fn a_complete_catalogue_file_with_hostile_messages_renders_every_message_in_bounded_time() {
    let whole = slovenian_page_file();
    // Messages that refer to themselves, to each other in a chain that
    // doubles at each step, to nothing, or take arguments nobody gives.
    let hostile = select(vec![
        "{ lang-file-invalid }",
        "{ $file }{ $line }{ $nobody }",
        "{ -no-such-term }",
        "{ NO_SUCH_FUNCTION() }",
        "{ NUMBER($line, minimumFractionDigits: 999) }",
        "{ laugh-0 }{ laugh-0 }{ laugh-0 }{ laugh-0 }",
        "{ \"\\u0000\" }",
    ]);
    check(64, vec((any::<usize>(), hostile), 1..4), |replacements| {
        let mut text = whole.clone();
        for (p, value) in &replacements {
            let ids: Vec<usize> = text.match_indices("\n").map(|(i, _)| i + 1).collect();
            let at = ids[p % ids.len()];
            let line_end = text[at..].find('\n').map_or(text.len(), |e| at + e);
            let line = &text[at..line_end];
            if let Some((id, _)) = line.split_once(" = ") {
                if !id.starts_with(' ') && !id.starts_with('#') {
                    let new = format!("{id} = {value}");
                    text.replace_range(at..line_end, &new);
                }
            }
        }
        // A chain of 30 messages, each four times the one after it.
        for k in 0..30 {
            text.push_str(&format!(
                "laugh-{k} = {{ laugh-{n} }}{{ laugh-{n} }}{{ laugh-{n} }}{{ laugh-{n} }}\n",
                n = k + 1
            ));
        }
        text.push_str("laugh-30 = ha\n");
        i18n::use_catalogue(&i18n::PAGE_ENGLISH);
        match i18n::add_files(Lang::Sl, fetched(text)) {
            Ok(()) => {
                let rendered = timed("rendering every message", || page_messages(Lang::Sl))?;
                for (id, s) in rendered {
                    prop_assert!(s.len() < 100_000, "`{}` rendered {} bytes", id, s.len());
                }
                Ok(())
            }
            Err(e) => localized_error(&e),
        }
    });
}
