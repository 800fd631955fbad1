//! The hooks every view shares, so no view writes its own event plumbing:
//!
//! - [`use_lab`]: mounts a core [`Lab`] (the view's state machine) in a
//!   component — messages in through one `Callback`, a re-render after each,
//!   and an animation-frame loop that runs [`Lab::frame`] while the lab is
//!   busy (gloo-render's `request_animation_frame`);
//! - [`use_event_listener`]: a listener on the document or the window for as
//!   long as the component is mounted and `enabled` (gloo-events);
//! - [`use_size`]: an element's CSS size (a ResizeObserver), for drawing
//!   effects: it changes with the window, the layout and a tab switch;
//! - [`use_next_frame`]: drawing deferred to the next animation frame, a newer
//!   request replacing a pending one;
//! - [`use_file_reading`]: the text of a file the user chose or dropped
//!   (gloo-file's `read_as_text`), one at a time;
//! - [`uses_key`]: the one rule for when a key belongs to the focused control
//!   rather than to a shortcut;
//! - [`js_function`]: a Rust function JavaScript can call for as long as the
//!   page lives (a view's module sends its events through one).

use crate::lab::Lab;
use gloo_events::{EventListener, EventListenerOptions};
use gloo_render::{request_animation_frame, AnimationFrame};
use std::cell::RefCell;
use std::rc::Rc;
use wasm_bindgen::closure::Closure;
use wasm_bindgen::JsCast;
use yew::prelude::*;

/// A JavaScript error (or thrown value) as a person reads it ("Failed to
/// fetch").
pub fn js_error_text(e: &wasm_bindgen::JsValue) -> String {
    use wasm_bindgen::JsCast;
    e.dyn_ref::<js_sys::Error>()
        .map(|e| String::from(e.message()))
        .or_else(|| e.as_string())
        .unwrap_or_else(|| format!("{e:?}"))
}

/// A JavaScript function that calls `f` with its one argument as text; it
/// lives as long as the page (made once, for a page-wide channel).
pub fn js_function(f: impl Fn(String) + 'static) -> js_sys::Function {
    Closure::<dyn Fn(String)>::new(f).into_js_value().unchecked_into()
}

/// Files chosen or dropped by the user, read as text one at a time: a new
/// read cancels the one under way, and so does the component going away.
#[derive(Clone)]
pub struct FileReading(Rc<RefCell<Option<gloo_file::callbacks::FileReader>>>);

impl FileReading {
    /// Reads `file` as text; `done` gets the file's name and its text, or
    /// the browser's reason it could not be read.
    pub fn read(&self, file: web_sys::File, done: impl FnOnce(String, Result<String, String>) + 'static) {
        let name = file.name();
        let blob = gloo_file::Blob::from(file);
        let reader =
            gloo_file::callbacks::read_as_text(&blob, move |result| done(name, result.map_err(|e| e.to_string())));
        *self.0.borrow_mut() = Some(reader);
    }
}

/// A [`FileReading`] for this component.
#[hook]
pub fn use_file_reading() -> FileReading {
    FileReading(use_mut_ref(|| None))
}

/// Milliseconds since the page loaded (`performance.now()`), 0 if unavailable.
pub fn now_ms() -> f64 {
    web_sys::window()
        .and_then(|w| w.performance())
        .map(|p| p.now())
        .unwrap_or(0.0)
}

/// A mounted lab: read it with `borrow()` while rendering, change it only
/// through `dispatch`. Handles compare equal while the lab is unchanged, so a
/// view given one re-renders only when its lab changed.
pub struct LabHandle<L: Lab> {
    lab: Rc<RefCell<L>>,
    /// Changes with every message and every frame that changed the lab.
    pub version: u64,
    pub dispatch: Callback<L::Msg>,
}

impl<L: Lab> Clone for LabHandle<L> {
    fn clone(&self) -> Self {
        LabHandle {
            lab: self.lab.clone(),
            version: self.version,
            dispatch: self.dispatch.clone(),
        }
    }
}

impl<L: Lab> PartialEq for LabHandle<L> {
    fn eq(&self, other: &Self) -> bool {
        Rc::ptr_eq(&self.lab, &other.lab) && self.version == other.version
    }
}

impl<L: Lab> LabHandle<L> {
    pub fn borrow(&self) -> std::cell::Ref<'_, L> {
        self.lab.borrow()
    }
    /// The lab itself, for a handler that reads it when it runs (an export).
    pub fn shared(&self) -> Rc<RefCell<L>> {
        self.lab.clone()
    }
}

/// Mounts the lab `init` makes, for the life of the component (the root,
/// so that a view's state and its running work outlive a tab switch).
#[hook]
pub fn use_lab<L, F>(init: F) -> LabHandle<L>
where
    L: Lab + 'static,
    L::Msg: 'static,
    F: FnOnce() -> L,
{
    let lab = use_mut_ref(init);
    let version = use_mut_ref(|| 0u64);
    let update = use_force_update();
    let dispatch = {
        let (lab, version, update) = (lab.clone(), version.clone(), update.clone());
        use_callback((), move |msg: L::Msg, _| {
            // Every borrow ends before a render, so this always succeeds; a
            // message that found the lab busy would be dropped, not panic.
            if let Ok(mut l) = lab.try_borrow_mut() {
                l.apply(msg, now_ms());
                *version.borrow_mut() += 1;
            }
            update.force_update();
        })
    };
    let busy = lab.borrow().busy();
    {
        let (lab, version, update) = (lab.clone(), version.clone(), update.clone());
        use_frame_loop(busy, move |t| {
            let changed = match lab.try_borrow_mut() {
                Ok(mut l) => l.frame(t, &now_ms),
                Err(_) => false,
            };
            let busy = lab.try_borrow().map(|l| l.busy()).unwrap_or(true);
            if changed {
                *version.borrow_mut() += 1;
            }
            // A re-render also when the work ends, so the loop starts again next time.
            if changed || !busy {
                update.force_update();
            }
            busy
        });
    }
    let v = *version.borrow();
    LabHandle {
        lab,
        version: v,
        dispatch,
    }
}

type FrameSlot = Rc<RefCell<Option<AnimationFrame>>>;
/// The newest frame callback of a [`use_frame_loop`].
type OnFrame = Rc<RefCell<Option<Rc<dyn Fn(f64) -> bool>>>>;

/// Calls `on_frame(t)` on every animation frame while `active` and until it
/// returns false (the loop starts again when `active` turns true).
#[hook]
pub fn use_frame_loop<F>(active: bool, on_frame: F)
where
    F: Fn(f64) -> bool + 'static,
{
    let on_frame = Rc::new(on_frame);
    let latest = use_mut_ref(|| None::<Rc<dyn Fn(f64) -> bool>>);
    *latest.borrow_mut() = Some(on_frame);
    use_effect_with(active, move |&active| {
        let slot: FrameSlot = Rc::new(RefCell::new(None));
        fn schedule(slot: FrameSlot, latest: OnFrame) {
            let next = slot.clone();
            let frame = request_animation_frame(move |t| {
                let f = latest.borrow().clone();
                let more = f.map(|f| f(t)).unwrap_or(false);
                if more {
                    schedule(next, latest);
                } else {
                    next.borrow_mut().take();
                }
            });
            *slot.borrow_mut() = Some(frame);
        }
        if active {
            schedule(slot.clone(), latest);
        }
        // Dropping the pending frame cancels it.
        move || drop(slot.borrow_mut().take())
    });
}

/// Where a listener listens.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Target {
    Document,
    Window,
}

/// Calls `handler` for `event` on the document or the window while the
/// component is mounted and `enabled`. The newest `handler` is called (it
/// may change every render without re-registering).
#[hook]
pub fn use_event_listener<E, F>(target: Target, event: &'static str, enabled: bool, handler: F)
where
    E: JsCast + 'static,
    F: Fn(E) + 'static,
{
    let latest = use_mut_ref(|| None::<Rc<dyn Fn(E)>>);
    *latest.borrow_mut() = Some(Rc::new(handler));
    use_effect_with((target, event, enabled), move |&(target, event, enabled)| {
        let listener = enabled
            .then(|| {
                let window: web_sys::Window = web_sys::window()?;
                let on = move |e: &web_sys::Event| {
                    let f = latest.borrow().clone();
                    if let (Some(f), Ok(e)) = (f, e.clone().dyn_into::<E>()) {
                        f(e);
                    }
                };
                let target: web_sys::EventTarget = match target {
                    Target::Document => window.document()?.into(),
                    Target::Window => window.into(),
                };
                // Not passive: the handlers may call preventDefault (a shortcut's key).
                Some(EventListener::new_with_options(
                    &target,
                    event,
                    EventListenerOptions::enable_prevent_default(),
                    on,
                ))
            })
            .flatten();
        move || drop(listener)
    });
}

/// The CSS size (width, height) of the element `node` refers to, rounded to
/// whole pixels: it changes when the window is resized, the layout around the
/// element changes, or the element is shown or hidden (a tab switch). Put it
/// in a drawing effect's dependencies, so every canvas redraws at its size.
#[hook]
pub fn use_size(node: NodeRef) -> (i32, i32) {
    let size = use_state_eq(|| (0, 0));
    {
        let size = size.clone();
        use_effect_with(node, move |node| {
            let observer = node.cast::<web_sys::Element>().and_then(|el| {
                let callback = Closure::<dyn FnMut(js_sys::Array)>::new(move |entries: js_sys::Array| {
                    if let Ok(entry) = entries.get(0).dyn_into::<web_sys::ResizeObserverEntry>() {
                        let r = entry.content_rect();
                        size.set((r.width().round() as i32, r.height().round() as i32));
                    }
                });
                let observer = web_sys::ResizeObserver::new(callback.as_ref().unchecked_ref()).ok()?;
                observer.observe(&el);
                Some((observer, callback))
            });
            move || {
                if let Some((observer, _callback)) = observer {
                    observer.disconnect();
                }
            }
        });
    }
    *size
}

/// Drawing deferred to the next animation frame.
#[derive(Clone)]
pub struct NextFrame(FrameSlot);

impl NextFrame {
    /// Runs `draw` at the next animation frame, replacing a drawing still pending.
    pub fn schedule(&self, draw: impl FnOnce() + 'static) {
        let slot = self.0.clone();
        let frame = request_animation_frame(move |_| {
            draw();
            slot.borrow_mut().take();
        });
        // Replacing the pending frame cancels it.
        let old = self.0.borrow_mut().replace(frame);
        drop(old);
    }
}

/// A [`NextFrame`] whose pending drawing is cancelled when the component goes away.
#[hook]
pub fn use_next_frame() -> NextFrame {
    let slot: FrameSlot = (*use_memo((), |_| Rc::new(RefCell::new(None)))).clone();
    {
        let slot = slot.clone();
        use_effect_with((), move |_| move || drop(slot.borrow_mut().take()));
    }
    NextFrame(slot)
}

/// The user's language, provided by the root component.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct LangContext(pub crate::i18n::Lang);

/// The user's language (English outside the app, e.g. in a test).
#[hook]
pub fn use_lang() -> crate::i18n::Lang {
    use_context::<LangContext>().map(|c| c.0).unwrap_or_default()
}

/// What kind of control has the focus, for [`uses_key`].
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Focus {
    /// A text field, a number field, a text area, an editable element: every key types.
    Text,
    /// A drop-down list: letters and digits pick, arrows, Space, Enter, Home/End and
    /// Page Up/Down move.
    Select,
    /// A slider: arrows, Home/End and Page Up/Down move it.
    Range,
    /// A checkbox: Space ticks it.
    Checkbox,
    /// A radio button: Space picks, arrows move between the buttons of its group.
    Radio,
    /// A button or a link: Space and Enter press it.
    Button,
    /// Anything else (the page, a grid cell): no key is taken.
    Other,
}

/// Whether a control of kind `focus` uses `key` itself, so that a shortcut
/// must not fire. Modifier combinations (Ctrl+Z in a text field) count as
/// the control's too, except in [`Focus::Other`] and on buttons.
pub fn focus_uses_key(focus: Focus, key: &str, ctrl: bool) -> bool {
    let arrow = matches!(key, "ArrowUp" | "ArrowDown" | "ArrowLeft" | "ArrowRight");
    let paging = matches!(key, "Home" | "End" | "PageUp" | "PageDown");
    let printable = key.chars().count() == 1;
    match focus {
        Focus::Text => true,
        Focus::Select => !ctrl && (printable || arrow || paging || key == "Enter"),
        Focus::Range => !ctrl && (arrow || paging),
        Focus::Checkbox => !ctrl && key == " ",
        Focus::Radio => !ctrl && (key == " " || arrow),
        Focus::Button => !ctrl && (key == " " || key == "Enter"),
        Focus::Other => false,
    }
}

/// The kind of the focused element `el`.
pub fn focus_of(el: &web_sys::Element) -> Focus {
    let tag = el.tag_name().to_ascii_lowercase();
    let kind = el.get_attribute("type").unwrap_or_default().to_ascii_lowercase();
    let role = el.get_attribute("role").unwrap_or_default();
    if el
        .get_attribute("contenteditable")
        .is_some_and(|v| v.is_empty() || v == "true")
    {
        return Focus::Text;
    }
    match tag.as_str() {
        "textarea" => Focus::Text,
        "select" => Focus::Select,
        "button" | "summary" => Focus::Button,
        "a" if el.has_attribute("href") => Focus::Button,
        "input" => match kind.as_str() {
            "range" => Focus::Range,
            "checkbox" => Focus::Checkbox,
            "radio" => Focus::Radio,
            "button" | "submit" | "reset" | "file" | "color" | "image" => Focus::Button,
            _ => Focus::Text,
        },
        _ if role == "button" || role == "tab" => Focus::Button,
        _ => Focus::Other,
    }
}

/// The key press of `e` for a view's shortcut table, or `None` when the
/// focused control uses the key itself ([`uses_key`]).
pub fn shortcut_press(e: &KeyboardEvent) -> Option<crate::shortcuts::KeyPress> {
    (!uses_key(e)).then(|| crate::shortcuts::KeyPress {
        key: e.key(),
        shift: e.shift_key(),
        ctrl: e.ctrl_key() || e.meta_key(),
        alt: e.alt_key(),
    })
}

/// Whether the element a key event went to uses the key itself.
pub fn uses_key(e: &KeyboardEvent) -> bool {
    let focus = e
        .target()
        .and_then(|t| t.dyn_into::<web_sys::Element>().ok())
        .map(|el| focus_of(&el))
        .unwrap_or(Focus::Other);
    focus_uses_key(focus, &e.key(), e.ctrl_key() || e.meta_key())
}
