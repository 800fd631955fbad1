//! The browser tests' page: every test mounts the app into a page as a
//! first visit finds it — no autosaved layout, no link in the address bar —
//! since the tests share one page and the app saves as it goes.
#![cfg(target_arch = "wasm32")]

use std::time::Duration;
use web_sys::Element;

/// Forgets what earlier tests left (localStorage, the address's `#…`),
/// mounts the app into a new root and lets yew render.
pub async fn mount_fresh() -> Element {
    let window = web_sys::window().expect("the tests run in a page");
    if let Ok(Some(storage)) = window.local_storage() {
        storage.clear().expect("localStorage can be cleared");
    }
    if let Ok(history) = window.history() {
        let path = window.location().pathname().unwrap_or_default();
        history
            .replace_state_with_url(&wasm_bindgen::JsValue::NULL, "", Some(&path))
            .expect("the address can lose its #fragment");
    }
    let document = window.document().expect("a page has a document");
    let root = document.create_element("div").expect("a div");
    document.body().expect("a body").append_child(&root).expect("append");
    // The whole app in one module speaks the whole catalogue.
    rl_lab::i18n::use_catalogue(&rl_lab::i18n::RESOURCES);
    yew::Renderer::<rl_lab::ui::OneModuleApp>::with_root(root.clone()).render();
    yew::scheduler::flush().await;
    root
}

/// Waits (timers and animation frames run meanwhile) until `done` holds;
/// panics after ~10 s.
pub async fn wait_until(done: impl Fn() -> bool) {
    for _ in 0..1000 {
        if done() {
            return;
        }
        yew::platform::time::sleep(Duration::from_millis(10)).await;
        yew::scheduler::flush().await;
    }
    panic!("timed out");
}

/// Waits until the Plan view's live solve has settled (its status says
/// `data-refining="false"`).
pub async fn plan_settled(root: &Element) {
    wait_until(|| {
        root.query_selector("[data-refining]")
            .ok()
            .flatten()
            .and_then(|status| status.get_attribute("data-refining"))
            .as_deref()
            == Some("false")
    })
    .await;
}
