//! The web UI (wasm32 only): a thin yew face over the core.
//!
//! - [`App`]: the root; it owns the tabs, presenter mode, the language, the
//!   colours and the Plan view's state (a core [`crate::lab::Lab`] mounted
//!   with [`hooks::use_lab`]);
//! - the other views, each a module of its own ([`crate::view_module`]):
//!   [`lazy`] fetches a view's module the first time its tab is opened and
//!   keeps it in step with the page; [`guest`] is the module's side, whose
//!   root owns the view's lab, so the view's state outlives a tab switch and
//!   its running work (a training run) keeps going while another tab is
//!   shown. [`Page`] is the app as served; [`OneModuleApp`] the same app
//!   with every view in one module (the browser tests);
//! - one folder per view — [`plan`], [`learn`], [`cartpole`], [`demos`], [`deep`],
//!   [`policy_search`] — whose component gets its lab's handle and renders
//!   it (only the shown view is in the page);
//! - [`hooks`]: the shared hooks (the lab, event listeners, animation
//!   frames, element sizes, the focus rule for shortcuts);
//! - [`widgets`]: components every view uses (grid, slider, number field,
//!   notice); [`draw`]: the pure `draw_*` functions; [`batch`]: batched
//!   DOM/canvas writes; [`files`]: downloads and `localStorage`.

pub mod batch;
pub mod cartpole;
pub mod deep;
pub mod demos;
pub mod draw;
pub mod files;
pub mod guest;
pub mod hooks;
pub mod language;
pub mod lazy;
pub mod learn;
pub mod plan;
pub mod policy_search;
pub mod widgets;

pub use crate::palette;
pub use hooks::now_ms;

use crate::i18n::{tr, Lang, Text};
use crate::view_module::{Link, Props, ViewEvent};
use hooks::{use_lab, LangContext};
use std::rc::Rc;
use wasm_bindgen::JsCast;
use yew::prelude::*;

/// The app's views.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Tab {
    /// Value and policy iteration on a known model.
    Plan,
    /// Learning from experience: TD, Q-learning, SARSA, ADP.
    Learn,
    /// The cart-pole.
    CartPole,
    /// Learning from demonstrations: behaviour cloning and inverse RL.
    Demos,
    /// Deep RL: DQN and REINFORCE with a network.
    Deep,
    /// Policy search for robots: ball-in-a-cup.
    PolicySearch,
}

impl Tab {
    pub const ALL: [Tab; 6] = [
        Tab::Plan,
        Tab::Learn,
        Tab::CartPole,
        Tab::Demos,
        Tab::Deep,
        Tab::PolicySearch,
    ];
    /// The tab's label in the catalogue.
    pub fn label(self) -> &'static str {
        match self {
            Tab::Plan => "tab-plan",
            Tab::Learn => "tab-learn",
            Tab::CartPole => "tab-cartpole",
            Tab::Demos => "tab-demos",
            Tab::Deep => "tab-deep",
            Tab::PolicySearch => "tab-policy-search",
        }
    }
    pub fn id(self) -> &'static str {
        match self {
            Tab::Plan => "plan",
            Tab::Learn => "learn",
            Tab::CartPole => "cartpole",
            Tab::Demos => "demos",
            Tab::Deep => "deep",
            Tab::PolicySearch => "policy-search",
        }
    }
    /// The tab a share link's `;tab=` names.
    pub fn parse(id: &str) -> Option<Tab> {
        Tab::ALL.into_iter().find(|t| t.id() == id)
    }
}

/// What the page gives the views that are not Plan ([`lazy::LazyViews`],
/// each in its own module, or [`guest::InlineViews`], in the page's).
#[derive(Properties, PartialEq, Clone)]
pub struct ViewsProps {
    /// The tab shown.
    pub shown: Tab,
    /// The page's state the views follow.
    pub props: Rc<Props>,
    /// Where the views' events go.
    pub host: Callback<ViewEvent>,
}

/// The page: the app's frame and the Plan view in this module, every other
/// view fetched as a module of its own when its tab is first opened.
pub type Page = App<lazy::LazyViews>;

/// The whole app in one module (the browser tests mount it: no module to fetch).
pub type OneModuleApp = App<guest::InlineViews>;

/// The app's root: the tabs, presenter mode, the language and colours, and
/// the Plan view's lab; `V` provides the other views.
#[component]
pub fn App<V>() -> Html
where
    V: BaseComponent<Properties = ViewsProps>,
{
    let tab = use_state(start_tab);
    let embed = use_state(start_embed);
    let presenter = use_state(|| false);
    // The language shown: the one the page was asked to open in, once it
    // speaks it (`start` waited a moment for its files), else English.
    let wanted = *use_state(|| language::wanted_at_start().unwrap_or_else(start_lang));
    let lang = use_state(|| Some(wanted).filter(|&l| crate::i18n::speaks(l)).unwrap_or_default());
    // A language on its way, or one that could not be loaded: the start-up
    // language still on its way, or failed.
    let lang_status = use_state(|| {
        language::failed_at_start()
            .map(LangStatus::Failed)
            .or_else(|| (!crate::i18n::speaks(wanted)).then_some(LangStatus::Loading(wanted)))
    });
    // The latest choice (a slower fetch of an earlier one does not override it).
    let lang_choice = use_mut_ref(|| 0u32);
    // The language shown, for code that runs later (a failed fetch puts the
    // picker back at it).
    let shown = use_mut_ref(|| *lang);
    // The colours of values and heat maps (red–green, or blue–orange for
    // colour-blind readers), kept between visits.
    let scheme = use_state(|| {
        let s = files::storage_get(PALETTE_KEY)
            .and_then(|v| crate::palette::Scheme::parse(&v))
            .unwrap_or_default();
        crate::palette::set_scheme(s);
        s
    });
    let on_scheme = {
        let scheme = scheme.clone();
        Callback::from(move |e: Event| {
            let select: web_sys::HtmlSelectElement = e.target_unchecked_into();
            if let Some(s) = crate::palette::Scheme::parse(&select.value()) {
                files::storage_set(PALETTE_KEY, s.id());
                crate::palette::set_scheme(s);
                scheme.set(s);
            }
        })
    };
    // The page's language for the browser and screen readers, and in the picker.
    {
        let shown = shown.clone();
        use_effect_with(*lang, move |lang| {
            *shown.borrow_mut() = *lang;
            if let Some(root) = web_sys::window()
                .and_then(|w| w.document())
                .and_then(|d| d.document_element())
            {
                let _ = root.set_attribute("lang", lang.code());
            }
            show_in_picker(*lang);
        });
    }
    // A language chosen (in the picker or by a link): shown at once when the
    // page speaks it, else once its files are fetched.
    let choose_lang = {
        let (lang, status, choice) = (lang.clone(), lang_status.clone(), lang_choice.clone());
        Callback::from(move |l: Lang| {
            let n = {
                let mut c = choice.borrow_mut();
                *c += 1;
                *c
            };
            if crate::i18n::speaks(l) {
                files::storage_set(LANG_KEY, l.code());
                status.set(None);
                lang.set(l);
                // The shown language again: the effect above does not run.
                show_in_picker(l);
                return;
            }
            status.set(Some(LangStatus::Loading(l)));
            let (lang, status, choice, shown) = (lang.clone(), status.clone(), choice.clone(), shown.clone());
            language::load(l, move |loaded| {
                if *choice.borrow() != n {
                    return;
                }
                match loaded {
                    // (An earlier fetch of the same language may have
                    // brought it while this one failed.)
                    Err(failure) if !crate::i18n::speaks(l) => {
                        status.set(Some(LangStatus::Failed(failure)));
                        show_in_picker(*shown.borrow());
                    }
                    _ => {
                        files::storage_set(LANG_KEY, l.code());
                        status.set(None);
                        lang.set(l);
                    }
                }
            });
        })
    };
    // The start-up language, if the page opened before its files came: the
    // same fetch, waited for here.
    {
        let resume = match *lang_status {
            Some(LangStatus::Loading(l)) => Some(l),
            _ => None,
        };
        let choose = choose_lang.clone();
        use_effect_with((), move |_| {
            if let Some(l) = resume {
                choose.emit(l);
            }
        });
    }
    let on_lang = {
        let choose = choose_lang.clone();
        Callback::from(move |e: Event| {
            let select: web_sys::HtmlSelectElement = e.target_unchecked_into();
            if let Some(l) = Lang::parse(&select.value()) {
                choose.emit(l);
            }
        })
    };
    let l = *lang;
    let plan = use_lab(plan::start);
    // The link the page was opened with, then each one pasted into its
    // address bar (the Demonstrations view opens its own).
    let link = use_state(|| {
        Rc::new(Link {
            seq: 0,
            fragment: web_sys::window()
                .and_then(|w| w.location().hash().ok())
                .unwrap_or_default(),
        })
    });
    // Embedded in a slide: the deck drives the Plan view with postMessage
    // (`crate::plan::embed` lists the commands) and hears back.
    {
        let (plan, lang) = (plan.clone(), *lang);
        hooks::use_event_listener(
            hooks::Target::Window,
            "message",
            embed.is_some(),
            move |e: web_sys::MessageEvent| {
                let text = js_sys::JSON::stringify(&e.data())
                    .ok()
                    .and_then(|s| s.as_string())
                    .unwrap_or_default();
                let Ok(data) = serde_json::from_str::<serde_json::Value>(&text) else {
                    return;
                };
                let parsed = crate::plan::embed::parse(&data, &plan.borrow());
                let reply = match parsed {
                    None => return,
                    Some(Ok(command)) => {
                        for m in command.msgs {
                            plan.dispatch.emit(m);
                        }
                        crate::plan::embed::reply(&command.name, Ok(()), &plan.borrow(), lang)
                    }
                    Some(Err(err)) => {
                        let name = data["type"].as_str().unwrap_or_default();
                        crate::plan::embed::reply(name, Err(&err), &plan.borrow(), lang)
                    }
                };
                if let (Some(source), Ok(value)) = (e.source(), js_sys::JSON::parse(&reply.to_string())) {
                    // The reply says where the view is: nothing private, so to any origin.
                    let window: web_sys::Window = source.unchecked_into();
                    let _ = window.post_message(&value, "*");
                }
            },
        );
    }
    // A click in the slide's frame gives it the keyboard (some browsers
    // leave the focus with the deck when the click lands on no control).
    hooks::use_event_listener(
        hooks::Target::Window,
        "pointerdown",
        embed.is_some(),
        |_: web_sys::Event| {
            if let Some(w) = web_sys::window() {
                let _ = w.focus();
            }
        },
    );
    // A link pasted into the address bar of the open page is opened in place.
    {
        let (plan, link, tab, choose_lang) = (plan.clone(), link.clone(), tab.clone(), choose_lang.clone());
        hooks::use_event_listener(hooks::Target::Window, "hashchange", true, move |_: web_sys::Event| {
            let hash = web_sys::window()
                .and_then(|w| w.location().hash().ok())
                .unwrap_or_default();
            if hash.trim_start_matches('#').is_empty() {
                return;
            }
            if let Some(l) = crate::share::extra(&hash, "lang").and_then(|v| Lang::parse(&v)) {
                choose_lang.emit(l);
            }
            // The link's view (`;tab=`, the Plan view if none) opens it.
            let to = crate::share::extra(&hash, "tab")
                .and_then(|id| Tab::parse(&id))
                .unwrap_or(Tab::Plan);
            tab.set(to);
            plan.dispatch.emit(crate::plan::PlanMsg::OpenLink(hash.clone()));
            link.set(Rc::new(Link {
                seq: link.seq + 1,
                fragment: hash,
            }));
            files::show_address(&files::page_address());
        });
    }
    let layout = plan.borrow().grid().clone();
    let on_presenter = {
        let presenter = presenter.clone();
        Callback::from(move |on: bool| presenter.set(on))
    };
    // F toggles presenter mode on every view but Plan, whose key handler has
    // it (the Learn and cart-pole tables list it for their overlays and leave
    // it to this one: one owner of the key, whichever module a view is in).
    {
        let (presenter, on) = (*presenter, on_presenter.clone());
        hooks::use_event_listener(
            hooks::Target::Document,
            "keydown",
            *tab != Tab::Plan && embed.is_none(),
            move |e: web_sys::KeyboardEvent| {
                let presenter_key = hooks::shortcut_press(&e)
                    .and_then(|press| crate::shortcuts::find(&[crate::shortcuts::presenter_row(())], &press));
                if presenter_key.is_some() {
                    e.prevent_default();
                    on.emit(!presenter);
                }
            },
        );
    }
    // A reload comes back to the tab the user was on.
    {
        let embedded = embed.is_some();
        use_effect_with(*tab, move |tab| {
            if !embedded {
                files::storage_set(TAB_KEY, tab.id());
            }
        });
    }
    let tabs = Tab::ALL.iter().map(|&t| {
        let set = tab.clone();
        let selected = *tab == t;
        html! {
            <button type="button" role="tab" id={format!("tab-{}", t.id())} aria-selected={selected.to_string()}
                aria-controls={selected.then(|| format!("panel-{}", t.id()))}
                class={classes!("tab", selected.then_some("selected"))}
                onclick={Callback::from(move |_| set.set(t))}>{tr(l, t.label())}</button>
        }
    });
    let subtitle = match *tab {
        Tab::CartPole => tr(l, "app-subtitle-cartpole"),
        Tab::Deep => tr(l, "app-subtitle-deep"),
        Tab::PolicySearch => tr(l, "app-subtitle-policy-search"),
        _ => plan.borrow().title(l),
    };
    // The other views follow the page: its language, colours, presenter
    // mode, the Plan view's layout, preset and arrows, and its links.
    let props = {
        let p = plan.borrow();
        // The lecturer's arrows, while the Plan view evaluates them (only the
        // Demonstrations view shows them, and only while it is shown).
        let evaluating = p.step_choice() == Some(crate::plan::StepChoice::EvaluateCustom);
        let arrows = (*tab == Tab::Demos && evaluating).then(|| {
            Rc::new(
                p.stepping
                    .lecture
                    .policy()
                    .iter()
                    .map(|a| a.map(crate::gridworld::Action::from_index))
                    .collect(),
            )
        });
        Rc::new(Props {
            visible: false,
            lang: l,
            scheme: *scheme,
            presenter: *presenter,
            layout,
            preset: p.problem.preset.clone(),
            arrows,
            link: Rc::clone(&link),
        })
    };
    // The same callback every render, so props that did not change leave
    // the other views alone.
    let host = use_callback(plan.dispatch.clone(), |e: ViewEvent, dispatch| match e {
        ViewEvent::Preset { id } => dispatch.emit(crate::plan::PlanMsg::SelectPreset(id)),
    });
    let others = html! { <V shown={*tab} props={props} host={host} /> };
    let loading = match &*lang_status {
        Some(LangStatus::Loading(x)) => Text::new("lang-loading").arg("language", x.name()).render(l),
        _ => String::new(),
    };
    let failed = match &*lang_status {
        Some(LangStatus::Failed(f)) => html! { <p class="lang-status error" role="alert">{f.render(l)}</p> },
        _ => html! {},
    };
    if let Some(embed) = *embed {
        return html! {
            <ContextProvider<LangContext> context={LangContext(l)}>
            <div class={classes!("app", "embedded", presenter.then_some("presenter"))}>
                {failed}
                <main class="views">
                    <plan::PlanView lab={plan.clone()} presenter={*presenter} on_presenter={on_presenter} embed={Some(embed)} />
                </main>
            </div>
            </ContextProvider<LangContext>>
        };
    }
    html! {
        <ContextProvider<LangContext> context={LangContext(l)}>
        <div class={classes!("app", presenter.then_some("presenter"), (*tab != Tab::Plan).then_some("other-view"))}>
            <header class="top">
                <h1>{tr(l, "app-title")}</h1>
                <nav class="tabs" role="tablist" aria-label={tr(l, "tabs-label")}>{ for tabs }</nav>
                <p class="subtitle">{subtitle}</p>
                <button type="button" class="presenter-toggle" aria-pressed={presenter.to_string()}
                    onclick={let on = on_presenter.clone(); let now = *presenter; Callback::from(move |_| on.emit(!now))}>
                    {tr(l, "presenter-button")}</button>
                <div class="param lang-picker palette-picker">
                    <label for="palette">{tr(l, "palette")}</label>
                    <select id="palette" onchange={on_scheme}>
                        { for crate::palette::Scheme::ALL.iter().map(|&s| html! {
                            <option value={s.id()} selected={s == *scheme}>{tr(l, s.label())}</option>
                        }) }
                    </select>
                </div>
                <div class="param lang-picker">
                    <label for="language">{tr(l, "language")}</label>
                    <select id="language" onchange={on_lang}>
                        { for Lang::ALL.iter().map(|&x| html! {
                            <option value={x.code()} selected={x == l} lang={x.code()}>{x.name()}</option>
                        }) }
                    </select>
                </div>
                // Always in the page, so that screen readers hear it change.
                <p class="lang-status" role="status">{loading}</p>
                {failed.clone()}
            </header>
            if *tab == Tab::Plan {
                // Keyed by the colours: a new scheme redraws every canvas.
                <main class="views" key={scheme.id()} data-palette={scheme.id()}>
                    <div class="tabpanel" role="tabpanel" id="panel-plan" aria-labelledby="tab-plan">
                        <plan::PlanView lab={plan.clone()} presenter={*presenter} on_presenter={on_presenter} />
                    </div>
                </main>
            }
            {others}
        </div>
        </ContextProvider<LangContext>>
    }
}

/// The language picker's news.
#[derive(Debug, Clone, PartialEq)]
enum LangStatus {
    /// The language's files are on their way.
    Loading(Lang),
    /// They could not be loaded.
    Failed(language::Failure),
}

/// The picker at `lang`: a `<select>` keeps what the reader picked (a
/// language that could not be loaded) until told otherwise, and yew's
/// `selected` attribute no longer moves it once the reader has.
fn show_in_picker(lang: Lang) {
    if let Some(select) = web_sys::window()
        .and_then(|w| w.document())
        .and_then(|d| d.get_element_by_id("language"))
        .and_then(|e| e.dyn_into::<web_sys::HtmlSelectElement>().ok())
    {
        if select.value() != lang.code() {
            select.set_value(lang.code());
        }
    }
}

/// The `localStorage` key of the tab last shown.
pub const TAB_KEY: &str = "rl-lab.tab";

/// The tab at start-up: a share link's `;tab=` (the Plan view for a link
/// without one), else the tab last shown, else Plan.
fn start_tab() -> Tab {
    let hash = web_sys::window()
        .and_then(|w| w.location().hash().ok())
        .unwrap_or_default();
    if !hash.trim_start_matches('#').is_empty() {
        return crate::share::extra(&hash, "tab")
            .and_then(|id| Tab::parse(&id))
            .unwrap_or(Tab::Plan);
    }
    files::storage_get(TAB_KEY)
        .and_then(|id| Tab::parse(&id))
        .unwrap_or(Tab::Plan)
}

/// `;embed=grid|stepper` in the link the page was opened with.
fn start_embed() -> Option<crate::plan::embed::Embed> {
    // Fixes the no-writes rule of an embedded page before anything is written.
    files::embedded_at_start();
    let hash = web_sys::window()
        .and_then(|w| w.location().hash().ok())
        .unwrap_or_default();
    crate::share::extra(&hash, "embed").and_then(|v| crate::plan::embed::Embed::parse(&v))
}

/// The `localStorage` key of the chosen language.
pub const LANG_KEY: &str = "rl-lab.lang";

/// The `localStorage` key of the chosen colours.
pub const PALETTE_KEY: &str = "rl-lab.palette";

/// The language at start-up: a share link's `;lang=`, else the saved
/// choice, else the browser's preferred languages, else English.
fn start_lang() -> Lang {
    let window = web_sys::window();
    let hash = window
        .as_ref()
        .and_then(|w| w.location().hash().ok())
        .unwrap_or_default();
    if let Some(l) = crate::share::extra(&hash, "lang").and_then(|v| Lang::parse(&v)) {
        // Kept: the link leaves the address bar once applied (not by an
        // embedded slide, which writes nothing).
        files::storage_set(LANG_KEY, l.code());
        return l;
    }
    if let Some(l) = files::storage_get(LANG_KEY).and_then(|v| Lang::parse(&v)) {
        return l;
    }
    let codes: Vec<String> = window
        .map(|w| w.navigator().languages().iter().filter_map(|v| v.as_string()).collect())
        .unwrap_or_default();
    Lang::preferred(codes.iter().map(String::as_str))
}

/// Shows a banner with the error at the top of the page; the page never goes
/// blank on a panic.
pub fn show_error_banner(message: &str) {
    let Some(document) = web_sys::window().and_then(|w| w.document()) else {
        return;
    };
    let banner = match document.get_element_by_id("fatal-error") {
        Some(el) => el,
        None => {
            let Ok(el) = document.create_element("div") else { return };
            el.set_id("fatal-error");
            let _ = el.set_attribute("role", "alert");
            if let Some(body) = document.body() {
                let _ = body.insert_before(&el, body.first_child().as_ref());
            }
            el
        }
    };
    banner.set_text_content(Some(
        &crate::i18n::Text::new("app-crashed")
            .arg("message", message)
            .render(start_lang()),
    ));
}

/// What the page and every view's module set up first: the catalogue files
/// the module speaks, a message found in none of them logged to the console
/// (where the tests look), and a panic shown in the banner (and logged)
/// instead of a dead page.
pub fn start_module(catalogue: &'static [crate::i18n::Resource]) {
    crate::i18n::use_catalogue(catalogue);
    crate::i18n::on_missing(|id| {
        web_sys::console::error_1(&format!("RL Lab: the message {id} is in no catalogue file of this module").into())
    });
    yew::set_custom_panic_hook(Box::new(|info| {
        console_error_panic_hook::hook(info);
        show_error_banner(&info.to_string());
    }));
}

/// Sets up the page's module and mounts the page into `#app` (or the
/// body): at once in English or a language the page embeds, else once the
/// page's files in that language are fetched, or after
/// [`language::START_WAIT_MS`] (the page then opens in English and
/// switches when they come).
pub fn start() {
    start_module(&crate::i18n::PAGE_ENGLISH);
    files::register_service_worker();
    let mounted = Rc::new(std::cell::Cell::new(false));
    let open = move || {
        if !mounted.replace(true) {
            mount_page();
        }
    };
    let lang = start_lang();
    if !crate::i18n::speaks(lang) {
        gloo_timers::callback::Timeout::new(language::START_WAIT_MS, open.clone()).forget();
    }
    language::begin(lang, open);
}

fn mount_page() {
    let root = web_sys::window()
        .and_then(|w| w.document())
        .and_then(|d| d.get_element_by_id("app"))
        .and_then(|e| e.dyn_into::<web_sys::Element>().ok());
    match root {
        Some(root) => {
            yew::Renderer::<Page>::with_root(root).render();
        }
        None => {
            yew::Renderer::<Page>::new().render();
        }
    }
}
