//! The Learn view's module (wasm32): the page fetches it the first time the
//! tab is opened (`rl_lab::ui::lazy`) and it mounts the view beside the app
//! (`rl_lab::ui::guest`). trunk builds it (`index.html`).

#[cfg(target_arch = "wasm32")]
rl_lab::view_module_exports!(rl_lab::ui::learn::LearnModule);

#[cfg(not(target_arch = "wasm32"))]
fn main() {
    eprintln!("rl-lab-learn is a module of the browser app: build and serve it with `make serve` (see README.md).");
    std::process::exit(2);
}
