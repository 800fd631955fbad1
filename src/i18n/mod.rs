//! The user's language: every word RL Lab shows comes from a Project Fluent
//! catalogue (`static/i18n/<lang>/*.ftl`, embedded at build time) in
//! English, Slovenian or German, through [`tr`] or a [`Text`] (a message id
//! with its arguments, rendered when shown, so a stored notice follows a
//! language switch).
//!
//! - Numbers are written with the language's decimal separator and a real
//!   minus sign ([`fmt_num`]: 0.75 in English, 0,75 in Slovenian and German);
//!   machine-readable attributes (`data-*`) never go through here.
//! - Plurals use Fluent's CLDR rules (Slovenian has one, two, few, other).
//! - A message missing in a language falls back to English, and a message
//!   missing everywhere shows its id — never a blank — while the tests make
//!   sure neither happens (every id exists in every language, with the same
//!   arguments).
//! - The Slovenian terms are the notes' own: spodbujevano učenje
//!   (reinforcement learning), koristnost (utility), strategija (policy),
//!   nagrada (reward), znižana nagrada (discounted reward).
//!
//! Fluent is written here once (the crate `fluent-bundle`): a bundle per
//! language, built on first use, Unicode isolation marks off (the text is
//! not mixed-direction, and tests compare strings).

use fluent_bundle::{FluentArgs, FluentBundle, FluentResource, FluentValue};
use std::borrow::Cow;
use std::cell::{Cell, RefCell};

/// The languages RL Lab speaks.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub enum Lang {
    #[default]
    En,
    Sl,
    De,
}

impl Lang {
    pub const ALL: [Lang; 3] = [Lang::En, Lang::Sl, Lang::De];

    /// The BCP 47 code (`<html lang>`, `;lang=` in share links).
    pub fn code(self) -> &'static str {
        match self {
            Lang::En => "en",
            Lang::Sl => "sl",
            Lang::De => "de",
        }
    }

    /// The language's own name, for the picker.
    pub fn name(self) -> &'static str {
        match self {
            Lang::En => "English",
            Lang::Sl => "Slovenščina",
            Lang::De => "Deutsch",
        }
    }

    /// A code as the browser or a link gives it ("de-AT", "sl", "en_GB").
    pub fn parse(code: &str) -> Option<Lang> {
        let primary = code.trim().split(['-', '_']).next().unwrap_or("").to_ascii_lowercase();
        Lang::ALL.into_iter().find(|l| l.code() == primary)
    }

    /// The first of the browser's preferred languages RL Lab speaks, else English.
    pub fn preferred<'a>(codes: impl IntoIterator<Item = &'a str>) -> Lang {
        codes.into_iter().find_map(Lang::parse).unwrap_or_default()
    }

    /// The decimal separator.
    pub fn decimal_separator(self) -> char {
        match self {
            Lang::En => '.',
            Lang::Sl | Lang::De => ',',
        }
    }

    /// Its place in [`Lang::ALL`].
    pub fn index(self) -> usize {
        match self {
            Lang::En => 0,
            Lang::Sl => 1,
            Lang::De => 2,
        }
    }
}

/// The catalogue files, per language, in the order they are loaded.
pub const FILES: [&str; 9] = [
    "app.ftl",
    "errors.ftl",
    "plan.ftl",
    "learn.ftl",
    "cartpole.ftl",
    "demos.ftl",
    "exercise.ftl",
    "policy_search.ftl",
    "deep.ftl",
];

/// One message file in one language: (language, file, content).
pub type Resource = (Lang, &'static str, &'static str);

/// A catalogue file in the three languages.
macro_rules! in_three {
    ($file:literal) => {
        [
            (Lang::En, $file, include_str!(concat!("../../static/i18n/en/", $file))),
            (Lang::Sl, $file, include_str!(concat!("../../static/i18n/sl/", $file))),
            (Lang::De, $file, include_str!(concat!("../../static/i18n/de/", $file))),
        ]
    };
}

/// Files in three languages, one after the other.
macro_rules! flat {
    ($($file:ident),* $(,)?) => { [$($file[0], $file[1], $file[2]),*] };
}

const APP: [Resource; 3] = in_three!("app.ftl");
const ERRORS: [Resource; 3] = in_three!("errors.ftl");
const PLAN: [Resource; 3] = in_three!("plan.ftl");
const LEARN: [Resource; 3] = in_three!("learn.ftl");
const CARTPOLE: [Resource; 3] = in_three!("cartpole.ftl");
const DEMOS: [Resource; 3] = in_three!("demos.ftl");
const EXERCISE: [Resource; 3] = in_three!("exercise.ftl");
const POLICY_SEARCH: [Resource; 3] = in_three!("policy_search.ftl");
const DEEP: [Resource; 3] = in_three!("deep.ftl");

/// The whole catalogue, in [`FILES`]' order.
pub const RESOURCES: [Resource; 27] = flat![APP, ERRORS, PLAN, LEARN, CARTPOLE, DEMOS, EXERCISE, POLICY_SEARCH, DEEP];

/// The files the page's own module speaks: the app's frame, the errors,
/// the Plan view and its exercises (each other view's module brings the
/// whole catalogue: [`use_catalogue`]).
pub const PAGE_FILES: [&str; 4] = ["app.ftl", "errors.ftl", "plan.ftl", "exercise.ftl"];

/// [`PAGE_FILES`] in the three languages. `tests/shape.rs` checks that the
/// page's code names no message outside them.
pub const PAGE_RESOURCES: [Resource; 12] = flat![APP, ERRORS, PLAN, EXERCISE];

/// What the page's module embeds: [`PAGE_FILES`] in English. The page
/// fetches them in Slovenian or German the first time a reader chooses that
/// language ([`add_files`]), which keeps 15 KB of the other two languages
/// out of every first visit (README, "Bundle").
pub const PAGE_ENGLISH: [Resource; 4] = [APP[0], ERRORS[0], PLAN[0], EXERCISE[0]];

/// The files a module speaks before [`use_catalogue`] says otherwise: the
/// page's English ones in the browser, every file natively (the command
/// line, the tests).
#[cfg(target_arch = "wasm32")]
const DEFAULT_RESOURCES: &[Resource] = &PAGE_ENGLISH;
#[cfg(not(target_arch = "wasm32"))]
const DEFAULT_RESOURCES: &[Resource] = &RESOURCES;

/// An argument of a message.
#[derive(Debug, Clone, PartialEq)]
pub enum Arg {
    /// Shown as it is (a layout's name, a cell's coordinates, a formula).
    Str(String),
    /// A count: selects plural forms.
    Int(i64),
    /// A number with this many decimals, in the language's notation.
    Num { value: f64, decimals: usize },
    /// A number in the short form of messages ([`crate::number::short`]),
    /// in the language's notation.
    Short(f64),
    /// A number as Rust prints it (every digit it needs), in the language's notation.
    Val(f64),
    /// A number in scientific notation with this many decimals ("4.8e-7").
    Sci { value: f64, decimals: usize },
    /// Another message, rendered in the same language.
    Text(Box<Text>),
}

impl From<&str> for Arg {
    fn from(s: &str) -> Arg {
        Arg::Str(s.to_string())
    }
}
impl From<String> for Arg {
    fn from(s: String) -> Arg {
        Arg::Str(s)
    }
}
impl From<usize> for Arg {
    fn from(n: usize) -> Arg {
        Arg::Int(n as i64)
    }
}
impl From<u64> for Arg {
    fn from(n: u64) -> Arg {
        Arg::Int(n as i64)
    }
}
impl From<i64> for Arg {
    fn from(n: i64) -> Arg {
        Arg::Int(n)
    }
}
impl From<u32> for Arg {
    fn from(n: u32) -> Arg {
        Arg::Int(n as i64)
    }
}
impl From<Text> for Arg {
    fn from(t: Text) -> Arg {
        Arg::Text(Box::new(t))
    }
}

/// A message to show: its id in the catalogue and its arguments. Rendered
/// in the user's language when shown ([`Text::render`]).
#[derive(Debug, Clone, PartialEq)]
pub struct Text {
    pub id: Cow<'static, str>,
    pub args: Vec<(&'static str, Arg)>,
    /// Shown as it is, not looked up (user data: a file name, a layout's name).
    pub verbatim: bool,
}

impl Text {
    /// The message `id`.
    pub fn new(id: &'static str) -> Text {
        Text {
            id: Cow::Borrowed(id),
            args: Vec::new(),
            verbatim: false,
        }
    }

    /// Text shown as it is, in every language.
    pub fn verbatim(text: impl Into<String>) -> Text {
        Text {
            id: Cow::Owned(text.into()),
            args: Vec::new(),
            verbatim: true,
        }
    }

    /// With the argument `name`.
    pub fn arg(mut self, name: &'static str, value: impl Into<Arg>) -> Text {
        self.args.push((name, value.into()));
        self
    }

    /// With the number argument `name`, written with `decimals` decimals.
    pub fn num(mut self, name: &'static str, value: f64, decimals: usize) -> Text {
        self.args.push((name, Arg::Num { value, decimals }));
        self
    }

    /// With the number argument `name` in the short form of messages.
    pub fn short(mut self, name: &'static str, value: f64) -> Text {
        self.args.push((name, Arg::Short(value)));
        self
    }

    /// With the number argument `name` as Rust prints it (every digit).
    pub fn val(mut self, name: &'static str, value: f64) -> Text {
        self.args.push((name, Arg::Val(value)));
        self
    }

    /// With the number argument `name` in scientific notation.
    pub fn sci(mut self, name: &'static str, value: f64, decimals: usize) -> Text {
        self.args.push((name, Arg::Sci { value, decimals }));
        self
    }

    /// Nothing (an optional part of a message that is absent).
    pub fn empty() -> Text {
        Text::verbatim("")
    }

    /// The message in `lang`.
    pub fn render(&self, lang: Lang) -> String {
        if self.verbatim {
            return self.id.to_string();
        }
        format(lang, &self.id, &self.args)
    }
}

/// The English text (the command line's, and the tests').
impl std::fmt::Display for Text {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.render(Lang::En))
    }
}

impl From<&'static str> for Text {
    fn from(id: &'static str) -> Text {
        Text::new(id)
    }
}

/// Something that says what it is to a person, in any language: errors and
/// notices of the core. Their `Display` is the English text
/// ([`english_display!`]), which the command line prints.
pub trait Localize {
    fn text(&self) -> Text;
}

/// `Display` as the English text of [`Localize::text`], so an error's
/// English words live only in the catalogue.
#[macro_export]
macro_rules! english_display {
    ($($t:ty),* $(,)?) => {$(
        impl std::fmt::Display for $t {
            fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                f.write_str(&$crate::i18n::Localize::text(self).render($crate::i18n::Lang::En))
            }
        }
    )*};
}

/// A number with `decimals` decimals in `lang`'s notation: "0.75", "0,75",
/// "-0,040" (no "-0.00"; the sign as Rust writes it — texts that want the
/// typographic minus use [`with_minus`]).
pub fn fmt_num(lang: Lang, value: f64, decimals: usize) -> String {
    let mut s = String::new();
    push_num(&mut s, lang, value, decimals);
    s
}

/// Appends [`fmt_num`]'s text to `out`.
pub fn push_num(out: &mut String, lang: Lang, value: f64, decimals: usize) {
    crate::decimal::push_fixed(out, value, decimals, lang.decimal_separator());
}

/// Appends [`fmt_num`]'s text with a typographic minus sign (U+2212) for a
/// negative number, as a number is set on the grid and in charts ("−0.04",
/// not "-0.04"); machine-readable attributes keep [`push_num`]'s.
pub fn push_num_set(out: &mut String, lang: Lang, value: f64, decimals: usize) {
    let start = out.len();
    push_num(out, lang, value, decimals);
    if out[start..].starts_with('-') {
        out.replace_range(start..start + 1, "−");
    }
}

/// A number in the short form of messages, in `lang`'s notation.
pub fn fmt_short(lang: Lang, value: f64) -> String {
    localise_number(lang, &crate::number::short(value))
}

/// Replaces the decimal point of a formatted number by `lang`'s.
pub fn localise_number(lang: Lang, s: &str) -> String {
    let sep = lang.decimal_separator();
    if sep == '.' {
        s.to_string()
    } else {
        s.replace('.', &sep.to_string())
    }
}

/// A formatted number with a leading hyphen-minus made a real minus sign.
pub fn with_minus(s: &str) -> String {
    match s.strip_prefix('-') {
        Some(rest) => format!("−{rest}"),
        None => s.to_string(),
    }
}

type Bundle = FluentBundle<FluentResource>;

thread_local! {
    /// The bundles, each built on its language's first use (a bundle is not
    /// `Sync`): a page in English never parses the other catalogues.
    static BUNDLES: RefCell<[Option<Bundle>; Lang::ALL.len()]> = const { RefCell::new([const { None }; Lang::ALL.len()]) };
    /// The files the bundles are built from.
    static CATALOGUE: Cell<&'static [Resource]> = const { Cell::new(DEFAULT_RESOURCES) };
    /// Told of a message found in no language (the page logs it to the console).
    static ON_MISSING: Cell<Option<fn(&str)>> = const { Cell::new(None) };
}

/// The files this module speaks from now on (a view's module: the whole
/// catalogue, [`RESOURCES`]); the bundles are built again from them.
pub fn use_catalogue(files: &'static [Resource]) {
    CATALOGUE.with(|c| c.set(files));
    BUNDLES.with(|b| *b.borrow_mut() = [const { None }; Lang::ALL.len()]);
}

/// Whether this module has any catalogue file in `lang` (the page has only
/// English until it fetches another language's files: [`add_files`]).
pub fn speaks(lang: Lang) -> bool {
    CATALOGUE.with(|c| c.get().iter().any(|r| r.0 == lang))
}

/// Catalogue files fetched at run time that are not catalogue files, or
/// not all of one.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum CatalogueError {
    /// Not Fluent (a server's error page): the line of its first error, from 1.
    #[error("{file} is not a catalogue file (line {line})")]
    Syntax { file: String, line: usize },
    /// Fluent, but without messages the module's English files have (an
    /// empty answer, a download cut off between two messages, an old copy).
    #[error("{file} lacks {count} of its messages ({first} among them)")]
    Incomplete { file: String, count: usize, first: String },
    /// Every message there, but the text stops inside its last line (a
    /// download cut off in the last message, which would show it cut).
    #[error("{file} ends in the middle of a line")]
    CutShort { file: String },
}

impl Localize for CatalogueError {
    fn text(&self) -> Text {
        match self {
            CatalogueError::Syntax { file, line } => Text::new("lang-file-invalid")
                .arg("file", file.as_str())
                .arg("line", *line),
            CatalogueError::Incomplete { file, count, first } => Text::new("lang-file-incomplete")
                .arg("file", file.as_str())
                .arg("count", *count)
                .arg("first", first.as_str()),
            CatalogueError::CutShort { file } => Text::new("lang-file-cut").arg("file", file.as_str()),
        }
    }
}

/// Adds `lang`'s catalogue `files` (each a name, where it was fetched
/// from, and its text), fetched at run time: the page's files in the
/// reader's language (one file, `page.ftl`, made of [`PAGE_FILES`]). Every
/// file is read first; if one is not a catalogue file, or together they
/// lack a message the module speaks in English, or one stops inside a line
/// (every catalogue file ends with a line break, so a download cut inside
/// the last message is caught too) ([`CatalogueError`]), nothing is added. A language this module speaks already is left as it is.
///
/// The texts stay for the page's life (a [`Resource`] borrows its text for
/// `'static`, as the embedded ones do): each language is added at most
/// once, so that is at most the page's files in two languages.
pub fn add_files(lang: Lang, files: Vec<(&'static str, String, String)>) -> Result<(), CatalogueError> {
    if speaks(lang) {
        return Ok(());
    }
    let mut has = Vec::new();
    for (_, from, text) in &files {
        let resource = match FluentResource::try_new(text.clone()) {
            Ok(r) => r,
            Err((_, errors)) => {
                let at = errors.first().map_or(0, |e| e.pos.start);
                let line = text.as_bytes()[..at.min(text.len())]
                    .iter()
                    .filter(|&&b| b == b'\n')
                    .count()
                    + 1;
                return Err(CatalogueError::Syntax {
                    file: from.clone(),
                    line,
                });
            }
        };
        has.extend(ids_of_resource(&resource));
    }
    let english: Vec<String> = CATALOGUE.with(|c| {
        c.get()
            .iter()
            .filter(|r| r.0 == Lang::En)
            .flat_map(|r| ids_in(r.2))
            .collect()
    });
    // (The page speaks a few hundred messages: no need to sort them.)
    let lacking: Vec<String> = english.into_iter().filter(|id| !has.contains(id)).collect();
    if let Some(first) = lacking.first() {
        return Err(CatalogueError::Incomplete {
            file: files.iter().map(|f| f.1.as_str()).collect::<Vec<_>>().join(", "),
            count: lacking.len(),
            first: first.clone(),
        });
    }
    if let Some((_, from, _)) = files.iter().find(|(_, _, text)| !text.ends_with('\n')) {
        return Err(CatalogueError::CutShort { file: from.clone() });
    }
    CATALOGUE.with(|c| {
        let mut all = c.get().to_vec();
        all.extend(
            files
                .into_iter()
                .map(|(file, _, text)| -> Resource { (lang, file, text.leak()) }),
        );
        c.set(all.leak());
    });
    BUNDLES.with(|b| b.borrow_mut()[lang.index()] = None);
    Ok(())
}

/// `report` is told the id of every message found in no language (shown as
/// its id): the page sends it to the console, where the tests look.
pub fn on_missing(report: fn(&str)) {
    ON_MISSING.with(|m| m.set(Some(report)));
}

fn build(lang: Lang) -> Bundle {
    let id: unic_langid::LanguageIdentifier = lang.code().parse().expect("the three codes are valid language ids");
    let mut bundle = FluentBundle::new(vec![id]);
    bundle.set_use_isolating(false);
    for &(l, file, text) in CATALOGUE.with(Cell::get) {
        if l == lang {
            // A resource with a syntax error keeps the messages it could read;
            // the catalogue tests fail on any such error.
            let resource = FluentResource::try_new(text.to_string()).unwrap_or_else(|(partial, _)| partial);
            let _ = (file, bundle.add_resource(resource));
        }
    }
    bundle
}

fn with_bundle<R>(lang: Lang, f: impl FnOnce(&Bundle) -> R) -> R {
    BUNDLES.with(|b| {
        let mut b = b.borrow_mut();
        f(b[lang.index()].get_or_insert_with(|| build(lang)))
    })
}

/// The message `id` in `lang` (English when `lang` lacks it, the id when
/// every language does).
pub fn tr(lang: Lang, id: &str) -> String {
    format(lang, id, &[])
}

/// The message `id` in `lang` with `args`.
pub fn format(lang: Lang, id: &str, args: &[(&'static str, Arg)]) -> String {
    let mut fluent_args = FluentArgs::new();
    for (name, value) in args {
        let v: FluentValue = match value {
            Arg::Str(s) => FluentValue::from(s.clone()),
            Arg::Int(n) => FluentValue::from(*n),
            Arg::Num { value, decimals } => FluentValue::from(fmt_num(lang, *value, *decimals)),
            Arg::Short(value) => FluentValue::from(fmt_short(lang, *value)),
            Arg::Val(value) => FluentValue::from(localise_number(lang, &value.to_string())),
            Arg::Sci { value, decimals } => FluentValue::from(localise_number(lang, &format!("{value:.decimals$e}"))),
            Arg::Text(t) => FluentValue::from(t.render(lang)),
        };
        fluent_args.set(*name, v);
    }
    let found = with_bundle(lang, |b| format_in(b, id, &fluent_args));
    match found {
        Some(s) => s,
        None => match (lang != Lang::En)
            .then(|| with_bundle(Lang::En, |b| format_in(b, id, &fluent_args)))
            .flatten()
        {
            Some(s) => s,
            None => {
                if let Some(report) = ON_MISSING.with(Cell::get) {
                    report(id);
                }
                id.to_string()
            }
        },
    }
}

/// `id` (or `id.attribute`) formatted in `bundle`, if it has it.
fn format_in(bundle: &Bundle, id: &str, args: &FluentArgs) -> Option<String> {
    let (name, attribute) = match id.split_once('.') {
        Some((n, a)) => (n, Some(a)),
        None => (id, None),
    };
    let message = bundle.get_message(name)?;
    let pattern = match attribute {
        Some(a) => message.get_attribute(a)?.value(),
        None => message.value()?,
    };
    let mut errors = Vec::new();
    let text = bundle.format_pattern(pattern, Some(args), &mut errors);
    Some(text.into_owned())
}

/// Every message id (with its attributes as `id.attribute`) of `lang`'s
/// catalogue, for the tests and the catalogue checks.
pub fn ids(lang: Lang) -> Vec<String> {
    ids_of(&RESOURCES, lang)
}

/// Every message id of `lang` in `files` (e.g. [`PAGE_RESOURCES`]).
pub fn ids_of(files: &[Resource], lang: Lang) -> Vec<String> {
    let mut out: Vec<String> = files.iter().filter(|r| r.0 == lang).flat_map(|r| ids_in(r.2)).collect();
    out.sort();
    out
}

/// The message ids (and `id.attribute`s) of one file's text.
fn ids_in(text: &str) -> Vec<String> {
    match FluentResource::try_new(text.to_string()) {
        Ok(r) | Err((r, _)) => ids_of_resource(&r),
    }
}

/// The message ids (and `id.attribute`s) of a parsed file.
fn ids_of_resource(resource: &FluentResource) -> Vec<String> {
    let mut out = Vec::new();
    for entry in resource.entries() {
        if let fluent_syntax::ast::Entry::Message(m) = entry {
            out.push(m.id.name.to_string());
            for a in &m.attributes {
                out.push(format!("{}.{}", m.id.name, a.id.name));
            }
        }
    }
    out
}

#[cfg(test)]
mod tests;
