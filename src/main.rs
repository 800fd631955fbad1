//! The web app's entry point (built by trunk for wasm32).

#[cfg(target_arch = "wasm32")]
fn main() {
    rl_lab::ui::start();
}

#[cfg(not(target_arch = "wasm32"))]
fn main() {
    eprintln!("rl-lab-web is the browser app: build and serve it with `make serve` (see README.md).");
    std::process::exit(2);
}
