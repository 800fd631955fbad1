//! The page's languages: its module embeds its catalogue files in English
//! only ([`crate::i18n::PAGE_ENGLISH`]) and fetches them in Slovenian or
//! German the first time a reader chooses that language — at start-up too,
//! before the page is shown, when the browser, a saved choice or a share
//! link asks for one. The files are `i18n/<lang>/<file>.ftl` beside
//! `index.html` (trunk copies `static/i18n`). A file that cannot be fetched,
//! or is not a catalogue file, leaves the page in the language it was in,
//! and the page says why ([`Failure`]).

use crate::i18n::{self, Lang, Localize, Text, PAGE_FILES};
use std::cell::RefCell;
use wasm_bindgen::{JsCast, JsValue};
use wasm_bindgen_futures::JsFuture;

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

/// Makes `lang` one the page speaks: nothing to do for English or a
/// language fetched before; else its page files are fetched and added.
pub async fn load(lang: Lang) -> Result<(), Failure> {
    if i18n::speaks(lang) {
        return Ok(());
    }
    let failure = |reason: String| Failure {
        lang,
        reason: Text::verbatim(reason),
    };
    let window = web_sys::window().ok_or_else(|| failure("no window".into()))?;
    let paths: Vec<String> = PAGE_FILES.iter().map(|f| format!("i18n/{}/{f}", lang.code())).collect();
    // All four on their way at once (a relative URL is the document's).
    let requests: Vec<js_sys::Promise> = paths.iter().map(|p| window.fetch_with_str(p)).collect();
    let mut files = Vec::new();
    for ((&file, path), request) in PAGE_FILES.iter().zip(paths).zip(requests) {
        let text = text_of(request, &path).await.map_err(failure)?;
        files.push((file, path, text));
    }
    i18n::add_files(lang, files).map_err(|e| Failure { lang, reason: e.text() })
}

/// The text of a fetched file, or why there is none.
async fn text_of(request: js_sys::Promise, path: &str) -> Result<String, String> {
    let response: web_sys::Response = JsFuture::from(request)
        .await
        .map_err(|e| format!("{path}: {}", js_error(&e)))?
        .dyn_into()
        .map_err(|_| format!("{path}: no response"))?;
    if !response.ok() {
        return Err(format!("{path}: HTTP {} {}", response.status(), response.status_text())
            .trim_end()
            .to_string());
    }
    let text = response.text().map_err(|e| format!("{path}: {}", js_error(&e)))?;
    let text = JsFuture::from(text)
        .await
        .map_err(|e| format!("{path}: {}", js_error(&e)))?;
    Ok(text.as_string().unwrap_or_default())
}

/// A browser's error as a person reads it ("Failed to fetch").
fn js_error(e: &JsValue) -> String {
    e.dyn_ref::<js_sys::Error>()
        .map(|e| String::from(e.message()))
        .or_else(|| e.as_string())
        .unwrap_or_else(|| format!("{e:?}"))
}

thread_local! {
    /// The language asked for at start-up that could not be loaded (the
    /// page opens in English and says so).
    static AT_START: RefCell<Option<Failure>> = const { RefCell::new(None) };
}

/// Loads the language the page opens in, before the page is shown.
pub async fn load_at_start(lang: Lang) {
    if let Err(f) = load(lang).await {
        AT_START.with(|s| *s.borrow_mut() = Some(f));
    }
}

/// The start-up language's failure, once (the page shows it).
pub fn failed_at_start() -> Option<Failure> {
    AT_START.with(|s| s.borrow_mut().take())
}
