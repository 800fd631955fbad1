//! The one shape of a view's state: a [`Lab`] takes messages and, while it
//! has long work (an animation, a training run), advances it one animation
//! frame at a time. Every view of the app (Plan, Learn, Cart-pole, …) keeps
//! its state in a `Lab` of the core — plain Rust, tested natively — and the
//! web UI only turns events into messages and the state into pixels
//! (`ui::hooks::use_lab` mounts one).
//!
//! A lab never reads a clock or touches the browser: the time comes in with
//! each message and frame, and `clock` (for work budgets inside a frame) is
//! passed in, so the same run replays in a native test.

/// A view's state machine.
pub trait Lab {
    /// What the view can ask for.
    type Msg;

    /// Applies one message at page time `now_ms` (milliseconds).
    fn apply(&mut self, msg: Self::Msg, now_ms: f64);

    /// Whether [`Lab::frame`] has work to do (the UI runs animation frames
    /// only while it has).
    fn busy(&self) -> bool {
        false
    }

    /// One animation frame at `now_ms`: advances long work within its own
    /// time budget, reading the time through `clock`. Returns whether the
    /// state changed (the view re-renders then).
    fn frame(&mut self, now_ms: f64, clock: &dyn Fn() -> f64) -> bool {
        let _ = (now_ms, clock);
        false
    }
}
