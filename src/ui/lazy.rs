//! The page's side of [`crate::view_module`]: a view's module is fetched
//! the first time its tab is opened, mounted beside the app (in `#views`,
//! not inside the app's own tree: two copies of yew must not share
//! elements, since each finds its event handlers by ids it gave the
//! elements), and kept in step with the page's props from then on.
//!
//! While a module is on its way the tab shows a notice that says so; if it
//! cannot be fetched (the server is gone, the page was opened from a copy
//! without it) the notice says why and offers to try again. The modules
//! are `rl-lab-<view>.js` and `rl-lab-<view>_bg.wasm` beside `index.html`
//! (trunk builds them: `index.html`'s `data-type="worker"` links, which put
//! them in `dist/` without loading them).

use super::{Tab, ViewsProps};
use crate::i18n::{tr, Text};
use crate::view_module::{Props, ViewEvent, ViewProps};
use std::cell::RefCell;
use std::rc::Rc;
use wasm_bindgen::prelude::*;
use yew::prelude::*;

#[wasm_bindgen(inline_js = r#"
export function load_module(name) {
  const url = (file) => new URL(file, document.baseURI).href;
  return import(url(name + '.js')).then(async (m) => {
    await m.default({ module_or_path: url(name + '_bg.wasm') });
    return m;
  });
}
export function mount_module(m, root, props, host) { m.mount(root, props, host); }
export function update_module(m, props) { m.update(props); }
"#)]
extern "C" {
    fn load_module(name: &str) -> js_sys::Promise;
    #[wasm_bindgen(catch)]
    fn mount_module(
        module: &JsValue,
        root: &web_sys::Element,
        props: &str,
        host: &js_sys::Function,
    ) -> Result<(), JsValue>;
    #[wasm_bindgen(catch)]
    fn update_module(module: &JsValue, props: &str) -> Result<(), JsValue>;
}

/// The module of a tab (its files' name), `None` for the Plan view, which
/// is in the page's own module.
pub fn module_name(tab: Tab) -> Option<&'static str> {
    match tab {
        Tab::Plan => None,
        Tab::Learn => Some("rl-lab-learn"),
        Tab::CartPole => Some("rl-lab-cartpole"),
        Tab::Demos => Some("rl-lab-demos"),
        Tab::Deep => Some("rl-lab-deep"),
        Tab::PolicySearch => Some("rl-lab-policy-search"),
    }
}

/// Where a tab's module is.
#[derive(Debug, Clone, PartialEq)]
pub enum Status {
    /// Being fetched.
    Loading,
    /// Mounted and following the page.
    Ready,
    /// Could not be fetched or started: why.
    Failed(String),
}

struct Slot {
    tab: Tab,
    status: Status,
    module: JsValue,
    /// What the module was sent last (compared before any JSON is written).
    sent: Option<Props>,
    /// The layout it was sent last (a hidden view does not follow the
    /// layout: it gets it when shown again), printed once.
    layout: Option<SentLayout>,
}

struct SentLayout {
    grid: Rc<crate::gridworld::Gridworld>,
    text: String,
}

/// The page as the modules last heard of it (a module that arrives is
/// mounted with it).
struct PageState {
    shown: Tab,
    props: Rc<Props>,
    /// Where the views' events go.
    host: Callback<ViewEvent>,
}

thread_local! {
    static SLOTS: RefCell<Vec<Slot>> = const { RefCell::new(Vec::new()) };
    static PAGE: RefCell<Option<PageState>> = const { RefCell::new(None) };
    /// The one function every module calls with its events.
    static HOST: js_sys::Function = super::hooks::js_function(|json: String| {
        let host = PAGE.with(|p| p.borrow().as_ref().map(|page| page.host.clone()));
        match (ViewEvent::read(&json), host) {
            (Ok(event), Some(host)) => host.emit(event),
            (Err(e), _) => web_sys::console::warn_1(&format!("RL Lab: {e}").into()),
            (Ok(_), None) => {}
        }
    });
}

/// The tab's module's status, `None` before it was asked for.
pub fn status(tab: Tab) -> Option<Status> {
    SLOTS.with(|s| s.borrow().iter().find(|x| x.tab == tab).map(|x| x.status.clone()))
}

/// The JSON for `slot`'s module from the page's props, if they changed for
/// it (the layout printed only when it changed and only for the shown view).
fn props_for(slot: &mut Slot, shown: Tab, props: &Props) -> Option<String> {
    let visible = slot.tab == shown;
    let current = slot
        .layout
        .as_ref()
        .is_some_and(|sent| !visible || Rc::ptr_eq(&sent.grid, &props.layout));
    if !current {
        slot.layout = Some(SentLayout {
            grid: props.layout.clone(),
            text: crate::gridworld::layout::print(&props.layout),
        });
    }
    let sent = slot.layout.as_ref()?;
    let props = Props {
        visible,
        layout: sent.grid.clone(),
        ..props.clone()
    };
    if slot.sent.as_ref() == Some(&props) {
        return None;
    }
    let json = ViewProps::with_layout(&props, sent.text.clone()).to_json();
    slot.sent = Some(props);
    Some(json)
}

/// Sends every mounted module the page's props, if they changed for it
/// (the calls are made after the slots are let go: a module's render may
/// send an event back to the page).
fn sync(shown: Tab, props: &Rc<Props>, host: &Callback<ViewEvent>) {
    PAGE.with(|p| {
        *p.borrow_mut() = Some(PageState {
            shown,
            props: props.clone(),
            host: host.clone(),
        })
    });
    let due: Vec<(JsValue, String)> = SLOTS.with(|slots| {
        let Ok(mut slots) = slots.try_borrow_mut() else {
            return Vec::new();
        };
        slots
            .iter_mut()
            .filter(|s| s.status == Status::Ready)
            .filter_map(|slot| Some((slot.module.clone(), props_for(slot, shown, props)?)))
            .collect()
    });
    for (module, json) in due {
        if let Err(e) = update_module(&module, &json) {
            web_sys::console::error_1(&e);
        }
    }
}

/// Fetches the tab's module unless it is here or on its way (a failed one is
/// tried again); `done` once it is mounted or has failed. Whether it started.
fn load(tab: Tab, done: Callback<()>) -> bool {
    let Some(name) = module_name(tab) else { return false };
    let fresh = SLOTS.with(|s| {
        let mut slots = s.borrow_mut();
        match slots.iter_mut().find(|x| x.tab == tab) {
            Some(slot) if matches!(slot.status, Status::Failed(_)) => {
                slot.status = Status::Loading;
                true
            }
            Some(_) => false,
            None => {
                slots.push(Slot {
                    tab,
                    status: Status::Loading,
                    module: JsValue::UNDEFINED,
                    sent: None,
                    layout: None,
                });
                true
            }
        }
    });
    if !fresh {
        return false;
    }
    wasm_bindgen_futures::spawn_local(async move {
        let status = match wasm_bindgen_futures::JsFuture::from(load_module(name)).await {
            Ok(module) => match mount(tab, &module) {
                Ok(()) => Status::Ready,
                Err(e) => Status::Failed(super::hooks::js_error_text(&e)),
            },
            Err(e) => Status::Failed(super::hooks::js_error_text(&e)),
        };
        if let Status::Failed(why) = &status {
            web_sys::console::error_1(&format!("RL Lab: the {name} module: {why}").into());
        }
        SLOTS.with(|s| {
            if let Some(slot) = s.borrow_mut().iter_mut().find(|x| x.tab == tab) {
                slot.status = status;
            }
        });
        done.emit(());
    });
    true
}

/// Mounts an arrived module into a new element of `#views` with the page's
/// latest props.
fn mount(tab: Tab, module: &JsValue) -> Result<(), JsValue> {
    let document = web_sys::window()
        .and_then(|w| w.document())
        .ok_or(MountError::NoDocument)?;
    let root = document.create_element("div")?;
    root.set_class_name("view-module");
    root.set_attribute("data-view", tab.id())?;
    match document.get_element_by_id("views") {
        Some(views) => views.append_child(&root)?,
        None => document.body().ok_or(MountError::NoDocument)?.append_child(&root)?,
    };
    let (shown, props) = PAGE
        .with(|p| p.borrow().as_ref().map(|page| (page.shown, page.props.clone())))
        .ok_or(MountError::NoProps)?;
    let mut slot = Slot {
        tab,
        status: Status::Ready,
        module: module.clone(),
        sent: None,
        layout: None,
    };
    // A slot that was sent nothing always gets props.
    let json = props_for(&mut slot, shown, &props).ok_or(MountError::NoProps)?;
    HOST.with(|host| mount_module(module, &root, &json, host))?;
    SLOTS.with(|s| {
        if let Some(x) = s.borrow_mut().iter_mut().find(|x| x.tab == tab) {
            x.module = slot.module;
            x.sent = slot.sent;
            x.layout = slot.layout;
        }
    });
    Ok(())
}

/// What can stop an arrived module from being mounted (besides its own
/// refusal, which comes back as the module's error).
#[derive(Debug, thiserror::Error)]
enum MountError {
    #[error("the page has no document")]
    NoDocument,
    #[error("the page's props are not set yet")]
    NoProps,
}

impl From<MountError> for JsValue {
    fn from(e: MountError) -> JsValue {
        JsValue::from_str(&e.to_string())
    }
}

/// The views that are not Plan, each in its module: fetched when first
/// shown, then kept in step. Renders the notice of a module on its way or
/// one that failed; a mounted module renders itself beside the app.
#[component]
pub fn LazyViews(p: &ViewsProps) -> Html {
    let l = p.props.lang;
    let refresh = use_force_update();
    let done = Callback::from(move |()| refresh.force_update());
    {
        let (shown, props, host) = (p.shown, p.props.clone(), p.host.clone());
        use_effect(move || sync(shown, &props, &host));
    }
    {
        let done = done.clone();
        // The notice that the module is on its way, at once.
        use_effect_with(p.shown, move |&shown| {
            if load(shown, done.clone()) {
                done.emit(());
            }
        });
    }
    let tab = p.shown;
    let (state, body) = match status(tab) {
        None | Some(Status::Ready) => return Html::default(),
        Some(Status::Loading) => (
            "loading",
            html! {
                <p class="notice loading" role="status">
                    {Text::new("view-loading").arg("view", tr(l, tab.label())).render(l)}</p>
            },
        ),
        Some(Status::Failed(why)) => {
            let retry = Callback::from(move |_: MouseEvent| {
                if load(tab, done.clone()) {
                    done.emit(());
                }
            });
            (
                "failed",
                html! {
                    <div class="notice error" role="alert">
                        <p>{Text::new("view-load-failed").arg("view", tr(l, tab.label())).arg("error", why).render(l)}</p>
                        <button type="button" onclick={retry}>{tr(l, "view-load-retry")}</button>
                    </div>
                },
            )
        }
    };
    html! {
        <main class="views">
            // machine-readable: the module's state, for the tests
            <div class="tabpanel" role="tabpanel" id={format!("panel-{}", tab.id())}
                aria-labelledby={format!("tab-{}", tab.id())} data-module={state}>
                <div class="layout">{body}</div>
            </div>
        </main>
    }
}
