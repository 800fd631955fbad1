//! Work for the next animation frame: charts redraw once per frame however
//! many steps happened since the last one.

use std::cell::RefCell;
use std::rc::Rc;
use wasm_bindgen::closure::Closure;
use wasm_bindgen::JsCast;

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
