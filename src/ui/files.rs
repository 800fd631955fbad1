//! Files in and out of the browser: downloads (text, JSON, SVG, CSV, LaTeX,
//! PNG), `localStorage`, the clipboard and the address bar, and the file a
//! file input was given ([`chosen_file`]; reading it is
//! [`crate::ui::hooks::use_file_reading`]).

use wasm_bindgen::{JsCast, JsValue};
use web_sys::{Blob, BlobPropertyBag, HtmlAnchorElement, Url};

/// The file chosen in a file input's `change` event. The input is cleared,
/// so that choosing the same file again is a change too.
pub fn chosen_file(e: &web_sys::Event) -> Option<web_sys::File> {
    let input: web_sys::HtmlInputElement = e.target()?.dyn_into().ok()?;
    let file = input.files().and_then(|f| f.get(0));
    input.set_value("");
    file
}

/// Offers `content` as a download named `name`.
pub fn download_text(name: &str, mime: &str, content: &str) -> Result<(), JsValue> {
    let parts = js_sys::Array::of1(&JsValue::from_str(content));
    let options = BlobPropertyBag::new();
    options.set_type(mime);
    let blob = Blob::new_with_str_sequence_and_options(&parts, &options)?;
    let url = Url::create_object_url_with_blob(&blob)?;
    let result = download_url(name, &url);
    Url::revoke_object_url(&url)?;
    result
}

/// Offers the resource at `url` (an object or data URL) as a download.
pub fn download_url(name: &str, url: &str) -> Result<(), JsValue> {
    let document = web_sys::window().and_then(|w| w.document()).ok_or("no document")?;
    let a: HtmlAnchorElement = document.create_element("a")?.dyn_into()?;
    a.set_href(url);
    a.set_download(name);
    let body = document.body().ok_or("no body")?;
    body.append_child(&a)?;
    a.click();
    body.remove_child(&a)?;
    Ok(())
}

fn storage() -> Option<web_sys::Storage> {
    web_sys::window().and_then(|w| w.local_storage().ok().flatten())
}

pub fn storage_get(key: &str) -> Option<String> {
    storage().and_then(|s| s.get_item(key).ok().flatten())
}

/// Writes `key` unless the page is an embedded slide: `;embed=` in the
/// address the page opened with (read once, before the link leaves the
/// address bar) means the lecturer's session is not this page's to change —
/// its layout, tab, score, colours and language included. Returns whether
/// the value was written.
pub fn storage_set(key: &str, value: &str) -> bool {
    if embedded_at_start() {
        return false;
    }
    storage().is_some_and(|s| s.set_item(key, value).is_ok())
}

/// Whether the page was opened with `;embed=`: read from the address on the
/// first call, and the same for the page's life.
pub fn embedded_at_start() -> bool {
    thread_local! {
        static EMBEDDED: bool = web_sys::window()
            .and_then(|w| w.location().hash().ok())
            .is_some_and(|hash| crate::share::extra(&hash, "embed").is_some());
    }
    EMBEDDED.with(|e| *e)
}

/// Puts `text` on the clipboard with the asynchronous clipboard API and
/// calls `done` with whether the browser allowed it (if not, the page
/// offers the text selected for Ctrl+C).
pub fn copy_to_clipboard(text: String, done: impl FnOnce(bool) + 'static) {
    let Some(window) = web_sys::window() else {
        return done(false);
    };
    let promise = window.navigator().clipboard().write_text(&text);
    yew::platform::spawn_local(async move {
        done(wasm_bindgen_futures::JsFuture::from(promise).await.is_ok());
    });
}

/// The page's address without its `#` part.
pub fn page_address() -> String {
    web_sys::window()
        .and_then(|w| w.location().href().ok())
        .map(|h| h.split('#').next().unwrap_or("").to_string())
        .unwrap_or_default()
}

/// The page's own address with `fragment` and the language as its `#` part.
pub fn share_url(fragment: &str, lang: crate::i18n::Lang) -> String {
    format!("{}#{fragment};lang={}", page_address(), lang.code())
}

/// Shows `url` (same page) in the address bar, without a reload or a new
/// history entry; nothing when it is there already.
pub fn show_address(url: &str) {
    let Some(window) = web_sys::window() else { return };
    if window.location().href().ok().as_deref() == Some(url) {
        return;
    }
    if let Ok(history) = window.history() {
        let _ = history.replace_state_with_url(&JsValue::NULL, "", Some(url));
    }
}

/// Registers the service worker `sw.js` beside the page (static/sw.js: it
/// caches the whole build on the first visit, so the app opens and every
/// tab works offline after one visit). Not in an embedded slide (which
/// writes nothing of the browser's), nor where the browser has no service
/// workers (the page then works online only). A failed registration is
/// reported on the console as a warning, never as an error.
pub fn register_service_worker() {
    if embedded_at_start() {
        return;
    }
    let Some(window) = web_sys::window() else { return };
    let navigator = window.navigator();
    let Ok(container) = js_sys::Reflect::get(&navigator, &JsValue::from_str("serviceWorker")) else {
        return;
    };
    if container.is_undefined() || container.is_null() {
        return;
    }
    let Ok(register) = js_sys::Reflect::get(&container, &JsValue::from_str("register")) else {
        return;
    };
    let Ok(register) = register.dyn_into::<js_sys::Function>() else {
        return;
    };
    let Ok(promise) = register.call1(&container, &JsValue::from_str("./sw.js")) else {
        return;
    };
    let Ok(promise) = promise.dyn_into::<js_sys::Promise>() else {
        return;
    };
    wasm_bindgen_futures::spawn_local(async move {
        if let Err(e) = wasm_bindgen_futures::JsFuture::from(promise).await {
            web_sys::console::warn_2(&"RL Lab: no offline copy:".into(), &e);
        }
    });
}
