//! RL Lab: reinforcement learning you can watch.
//!
//! The core (MDPs, gridworlds, solvers) is plain Rust with no web
//! dependency; the web UI lives in [`ui`], compiled only for wasm32.

pub mod axes;
pub mod ball_in_cup;
pub mod cartpole;
pub mod decimal;
pub mod deep;
pub mod demos;
pub mod exercise;
pub mod gridworld;
pub mod i18n;
pub mod irl;
pub mod lab;
pub mod learn;
pub mod math;
pub mod mdp;
pub mod nn;
pub mod notice;
pub mod number;
#[cfg(all(target_arch = "wasm32", target_feature = "simd128"))]
pub mod pairs;
pub mod palette;
pub mod plan;
pub mod report;
pub mod rng;
pub mod saved;
pub mod series;
pub mod share;
pub mod shortcuts;
pub mod solve;
pub mod view_module;
pub mod workloads;

#[cfg(target_arch = "wasm32")]
pub mod ui;

/// The whole of a view module's entry, `src/bin/rl-lab-<view>.rs`
/// (`view_module`): in the browser its exports `mount` and `update`
/// (`ui::guest`) and its `main` (the whole catalogue, the panic banner);
/// natively a `main` that says the module belongs to the browser app.
#[macro_export]
macro_rules! view_module_exports {
    ($view:ty) => {
        #[cfg(target_arch = "wasm32")]
        #[wasm_bindgen::prelude::wasm_bindgen]
        pub fn mount(root: web_sys::Element, props: &str, host: js_sys::Function) -> Result<(), wasm_bindgen::JsValue> {
            $crate::ui::guest::mount::<$view>(root, props, host)
        }

        #[cfg(target_arch = "wasm32")]
        #[wasm_bindgen::prelude::wasm_bindgen]
        pub fn update(props: &str) -> Result<(), wasm_bindgen::JsValue> {
            $crate::ui::guest::update(props)
        }

        #[cfg(target_arch = "wasm32")]
        fn main() {
            $crate::ui::start_module(&$crate::i18n::RESOURCES);
        }

        #[cfg(not(target_arch = "wasm32"))]
        fn main() {
            eprintln!(
                "{} is a module of the browser app: build and serve it with `make serve` (see README.md).",
                env!("CARGO_BIN_NAME")
            );
            std::process::exit(2);
        }
    };
}
