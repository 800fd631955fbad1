//! Drawing in step with the page: work for the next animation frame (charts
//! redraw once per frame however many steps happened since the last one),
//! and a tick that changes when the window is resized.

use std::cell::RefCell;
use std::rc::Rc;
use wasm_bindgen::closure::Closure;
use wasm_bindgen::JsCast;
use yew::prelude::*;

/// A number that changes whenever the window is resized: put it in a
/// drawing effect's dependencies to redraw at the new size.
#[hook]
pub fn use_resize_tick() -> u32 {
    let tick = use_state(|| 0u32);
    {
        let tick = tick.clone();
        use_effect_with((), move |_| {
            let listener = Closure::<dyn Fn()>::new(move || tick.set(tick.wrapping_add(1)));
            let window = web_sys::window();
            if let Some(w) = &window {
                let _ = w.add_event_listener_with_callback("resize", listener.as_ref().unchecked_ref());
            }
            move || {
                if let Some(w) = window {
                    let _ = w.remove_event_listener_with_callback("resize", listener.as_ref().unchecked_ref());
                }
            }
        });
    }
    *tick
}

/// The drawing waiting for the next frame, if any.
pub type Pending = Rc<RefCell<Option<(i32, Closure<dyn FnMut()>)>>>;

/// Runs `draw` at the next animation frame, replacing a drawing still
/// pending. The closure stays in `pending` until the next call replaces it
/// (never dropped while it runs).
pub fn on_next_frame(pending: &Pending, draw: impl FnOnce() + 'static) {
    let Some(window) = web_sys::window() else { return };
    if let Some((id, _old)) = pending.borrow_mut().take() {
        let _ = window.cancel_animation_frame(id);
    }
    let mut draw = Some(draw);
    let closure = Closure::<dyn FnMut()>::new(move || {
        if let Some(f) = draw.take() {
            f();
        }
    });
    if let Ok(id) = window.request_animation_frame(closure.as_ref().unchecked_ref()) {
        *pending.borrow_mut() = Some((id, closure));
    }
}
