//! The page's languages: its module embeds its catalogue files in English
//! only ([`crate::i18n::PAGE_ENGLISH`]) and fetches them in Slovenian or
//! German the first time a reader chooses that language, or opens the page
//! in it (the browser's language, a saved choice, a share link's `;lang=`).
//! The four files come as one, `i18n/<lang>/page.ftl` beside `index.html`
//! (trunk copies `static/i18n`, and `scripts/page-catalogue.sh` joins them),
//! revalidated with the server (`cache: "no-cache"`: a new page never reads
//! an old copy's file).
//!
//! - At start-up the page waits for them up to [`START_WAIT_MS`], so it
//!   opens in its language; on a slower connection it opens in English,
//!   says the language is on its way, and switches when it comes.
//! - A choice made while its language is on its way waits for the same
//!   fetch ([`load`] tells everyone waiting).
//! - A file that cannot be fetched, or is not a complete catalogue file
//!   ([`i18n::add_files`]), leaves the page in the language it was in, and
//!   the page says why ([`Failure`]); choosing the language again fetches
//!   it again.

use super::hooks::js_error_text;
use crate::i18n::{self, Lang, Localize, Text};
use std::cell::{Cell, RefCell};
use wasm_bindgen::{JsCast, JsValue};
use wasm_bindgen_futures::JsFuture;

/// How long the page waits at start-up for its language's files before it
/// opens in English (and switches when they come).
pub const START_WAIT_MS: u32 = 1500;

/// A language that could not be loaded, and why.
#[derive(Debug, Clone, PartialEq)]
pub struct Failure {
    pub lang: Lang,
    pub reason: Text,
}

impl Failure {
    /// What the page says, in `current`, the language it stays in.
    pub fn render(&self, current: Lang) -> String {
        Text::new("lang-load-failed")
            .arg("language", self.lang.name())
            .arg("error", self.reason.clone())
            .arg("current", current.name())
            .render(current)
    }
}

/// Those waiting for a language's files: each told once, when they are
/// added or could not be.
type Waiting = Vec<Box<dyn FnOnce(Result<(), Failure>)>>;

thread_local! {
    /// Who waits for each language's files while they are on their way.
    static WAITING: RefCell<[Option<Waiting>; Lang::ALL.len()]> = const { RefCell::new([const { None }; Lang::ALL.len()]) };
    /// The language the page was asked to open in ([`begin`]).
    static WANTED: Cell<Option<Lang>> = const { Cell::new(None) };
    /// That language, if it could not be loaded before the page opened.
    static AT_START: RefCell<Option<Failure>> = const { RefCell::new(None) };
}

/// Where `lang`'s page files are, relative to the page: the four in one
/// (`scripts/page-catalogue.sh` writes it).
fn path(lang: Lang) -> String {
    format!("i18n/{}/page.ftl", lang.code())
}

/// Makes `lang` one the page speaks, then tells `done`: at once for English
/// or a language fetched before; else once its page files are fetched and
/// added, or why they could not be. A fetch on its way is waited for, not
/// made again; once it is done, a language that failed is fetched again
/// when asked for again.
pub fn load(lang: Lang, done: impl FnOnce(Result<(), Failure>) + 'static) {
    if i18n::speaks(lang) {
        done(Ok(()));
        return;
    }
    let first = WAITING.with(|w| {
        let mut w = w.borrow_mut();
        let waiting = &mut w[lang.index()];
        let first = waiting.is_none();
        waiting.get_or_insert_with(Vec::new).push(Box::new(done));
        first
    });
    if first {
        wasm_bindgen_futures::spawn_local(async move {
            let loaded = fetch_and_add(lang).await;
            let waiting = WAITING
                .with(|w| w.borrow_mut()[lang.index()].take())
                .unwrap_or_default();
            for done in waiting {
                done(loaded.clone());
            }
        });
    }
}

/// Fetches `lang`'s page files and adds them.
async fn fetch_and_add(lang: Lang) -> Result<(), Failure> {
    let path = path(lang);
    let text = fetch_text(&path).await.map_err(|reason| Failure {
        lang,
        reason: Text::verbatim(reason),
    })?;
    i18n::add_files(lang, vec![("page.ftl", path, text)]).map_err(|e| Failure { lang, reason: e.text() })
}

/// Fetches the file at `path` (relative to the page), revalidated with the
/// server, or says why it could not.
async fn fetch_text(path: &str) -> Result<String, String> {
    let failed = |e: JsValue| format!("{path}: {}", js_error_text(&e));
    let window = web_sys::window().ok_or("no window")?;
    let init = web_sys::RequestInit::new();
    init.set_cache(web_sys::RequestCache::NoCache);
    let response: web_sys::Response = JsFuture::from(window.fetch_with_str_and_init(path, &init))
        .await
        .map_err(failed)?
        .dyn_into()
        .map_err(failed)?;
    if !response.ok() {
        return Err(format!("{path}: HTTP {} {}", response.status(), response.status_text())
            .trim_end()
            .to_string());
    }
    let text = JsFuture::from(response.text().map_err(failed)?).await.map_err(failed)?;
    Ok(text.as_string().unwrap_or_default())
}

/// The page opens in `lang` ([`wanted_at_start`] from now on): its files
/// are fetched, `opened` is called once they are there or could not be
/// (the caller opens the page then, or sooner), and a failure is kept for
/// the page to show ([`failed_at_start`]).
pub fn begin(lang: Lang, opened: impl FnOnce() + 'static) {
    WANTED.with(|w| w.set(Some(lang)));
    load(lang, move |loaded| {
        if let Err(f) = loaded {
            AT_START.with(|s| *s.borrow_mut() = Some(f));
        }
        opened();
    });
}

/// The language the page was asked to open in, if [`begin`] was told.
pub fn wanted_at_start() -> Option<Lang> {
    WANTED.with(Cell::get)
}

/// The start-up language's failure, once (the page shows it).
pub fn failed_at_start() -> Option<Failure> {
    AT_START.with(|s| s.borrow_mut().take())
}
