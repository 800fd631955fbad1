//! A view in a module of its own: the module's side of
//! [`crate::view_module`].
//!
//! Each view but Plan implements [`GuestView`] (its lab, how the lab starts
//! and how the view renders from the page's [`Props`]); its module's entry
//! (`src/bin/rl-lab-<view>.rs`: one [`crate::view_module_exports!`]) exports
//! `mount` and `update`, which the page calls (`ui::lazy`). [`GuestApp`] is
//! the module's root: it owns the lab, so the view's state and its running
//! work outlive a tab switch, and renders the view only while its tab is
//! shown, in the page's language, colours and presenter mode.
//!
//! [`InlineViews`] renders the same [`GuestApp`]s inside the page's own
//! module: the browser tests mount the whole app that way (`ui::OneModuleApp`),
//! with no module to fetch.

use super::hooks::{use_lab, LabHandle, LangContext};
use super::{Tab, ViewsProps};
use crate::lab::Lab;
use crate::view_module::{Props, ViewEvent, ViewProps};
use std::cell::RefCell;
use std::rc::Rc;
use yew::prelude::*;

/// A view that lives in a module of its own.
pub trait GuestView: 'static {
    /// The view's state.
    type L: Lab + 'static;
    /// Its tab (the panel's id and label).
    const TAB: Tab;
    /// The lab when the module starts (the page's props at that moment: the
    /// link it was opened with, the Plan view's layout).
    fn start(props: &Props) -> Self::L;
    /// The view.
    fn view(lab: &LabHandle<Self::L>, props: &Props, host: &Callback<ViewEvent>) -> Html;
    /// A link opened in the page after the module started.
    fn open_link(lab: &LabHandle<Self::L>, fragment: &str) {
        let _ = (lab, fragment);
    }
}

#[derive(Properties, Clone, PartialEq)]
pub struct GuestAppProps {
    pub props: Rc<Props>,
    /// What the view tells the page.
    pub host: Callback<ViewEvent>,
}

/// A view's module's root.
#[component]
pub fn GuestApp<G: GuestView>(p: &GuestAppProps) -> Html {
    let lab = {
        let start = p.props.clone();
        use_lab(move || G::start(&start))
    };
    // Links opened in the page after the start.
    {
        let seen = use_mut_ref(|| p.props.link.seq);
        let (lab, link) = (lab.clone(), p.props.link.clone());
        use_effect_with(link, move |link| {
            if *seen.borrow() != link.seq {
                *seen.borrow_mut() = link.seq;
                G::open_link(&lab, &link.fragment);
            }
        });
    }
    let props = &p.props;
    // The colours of values and heat maps, for this module's drawing.
    crate::palette::set_scheme(props.scheme);
    if !props.visible {
        return Html::default();
    }
    let tab = G::TAB;
    html! {
        <ContextProvider<LangContext> context={LangContext(props.lang)}>
        <div class={classes!("app-view", props.presenter.then_some("presenter"))}>
            // Keyed by the colours: a new scheme redraws every canvas.
            <main class="views" key={props.scheme.id()} data-palette={props.scheme.id()}>
                <div class="tabpanel" role="tabpanel" id={format!("panel-{}", tab.id())}
                    aria-labelledby={format!("tab-{}", tab.id())}>
                    { G::view(&lab, props, &p.host) }
                </div>
            </main>
        </div>
        </ContextProvider<LangContext>>
    }
}

/// Gives the mounted app new props.
type Updater = Box<dyn FnMut(Rc<Props>)>;

thread_local! {
    /// The mounted app's updater (one view per module).
    static MOUNTED: RefCell<Option<Updater>> = const { RefCell::new(None) };
}

/// `update` before `mount`.
#[derive(Debug, thiserror::Error)]
#[error("the view's module is not mounted yet")]
struct NotMounted;

fn js_error(e: impl std::fmt::Display) -> wasm_bindgen::JsValue {
    wasm_bindgen::JsValue::from_str(&e.to_string())
}

/// The module's `mount(root, props, host)`: renders `G` into `root` with
/// the page's props (JSON of [`ViewProps`]); the view's events go to
/// `host` as JSON of [`ViewEvent`].
pub fn mount<G: GuestView>(
    root: web_sys::Element,
    props: &str,
    host: js_sys::Function,
) -> Result<(), wasm_bindgen::JsValue> {
    let props = Rc::new(ViewProps::read(props).map_err(js_error)?);
    let host = Callback::from(move |e: ViewEvent| {
        let _ = host.call1(&wasm_bindgen::JsValue::NULL, &e.to_json().into());
    });
    let app_props = GuestAppProps {
        props,
        host: host.clone(),
    };
    let mut handle = yew::Renderer::<GuestApp<G>>::with_root_and_props(root, app_props).render();
    MOUNTED.with(|m| {
        *m.borrow_mut() = Some(Box::new(move |props| {
            handle.update(GuestAppProps {
                props,
                host: host.clone(),
            })
        }))
    });
    Ok(())
}

/// The module's `update(props)`: the page's new props; a message that does
/// not read is refused and the view keeps the props it had.
pub fn update(props: &str) -> Result<(), wasm_bindgen::JsValue> {
    let props = Rc::new(ViewProps::read(props).map_err(js_error)?);
    MOUNTED.with(|m| match m.borrow_mut().as_mut() {
        Some(update) => {
            update(props);
            Ok(())
        }
        None => Err(js_error(NotMounted)),
    })
}

/// The views that are not Plan, rendered inside the page's own module (no
/// module to fetch): each starts the first time its tab is shown and stays.
#[component]
pub fn InlineViews(p: &ViewsProps) -> Html {
    let opened = use_mut_ref(Vec::<Tab>::new);
    if p.shown != Tab::Plan && !opened.borrow().contains(&p.shown) {
        opened.borrow_mut().push(p.shown);
    }
    let for_tab = |tab: Tab| {
        Rc::new(Props {
            visible: tab == p.shown,
            ..(*p.props).clone()
        })
    };
    let opened = opened.borrow();
    let views = opened.iter().map(|&tab| {
        let (props, host) = (for_tab(tab), p.host.clone());
        match tab {
            Tab::Plan => Html::default(),
            Tab::Learn => html! { <GuestApp<super::learn::LearnModule> key={tab.id()} {props} {host} /> },
            Tab::CartPole => html! { <GuestApp<super::cartpole::CartpoleModule> key={tab.id()} {props} {host} /> },
            Tab::Demos => html! { <GuestApp<super::demos::DemosModule> key={tab.id()} {props} {host} /> },
            Tab::Deep => html! { <GuestApp<super::deep::DeepModule> key={tab.id()} {props} {host} /> },
            Tab::PolicySearch => html! {
                <GuestApp<super::policy_search::PolicySearchModule> key={tab.id()} {props} {host} />
            },
        }
    });
    views.collect::<Html>()
}
