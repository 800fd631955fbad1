//! The code's shape, checked: every file under `src/ui/` is about the
//! browser (uses yew or web-sys; logic that does not belongs in the core and
//! is tested natively), event plumbing lives only in the shared hooks, and
//! the core never touches the browser.

use std::fs;
use std::path::{Path, PathBuf};

fn rust_files(dir: &Path) -> Vec<PathBuf> {
    let mut out = Vec::new();
    for entry in fs::read_dir(dir).expect("the folder exists") {
        let path = entry.expect("a readable entry").path();
        if path.is_dir() {
            out.extend(rust_files(&path));
        } else if path.extension().is_some_and(|e| e == "rs") {
            out.push(path);
        }
    }
    out.sort();
    out
}

fn src(sub: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("src").join(sub)
}

#[test]
fn every_file_under_src_ui_uses_yew_or_web_sys() {
    let files = rust_files(&src("ui"));
    assert!(files.len() > 10);
    for f in files {
        let text = fs::read_to_string(&f).unwrap();
        // A folder's mod.rs that only names its modules holds no logic.
        if !text.contains("fn ") {
            continue;
        }
        assert!(
            text.contains("yew::") || text.contains("web_sys"),
            "{} uses neither yew nor web-sys: move its logic to the core",
            f.display()
        );
    }
}

#[test]
fn event_listeners_and_frame_loops_are_written_once_in_the_hooks() {
    for f in rust_files(&src("ui")) {
        if f.ends_with("hooks.rs") {
            continue;
        }
        let text = fs::read_to_string(&f).unwrap();
        for needle in [
            "Closure",
            "add_event_listener",
            "request_animation_frame",
            "set_interval",
        ] {
            assert!(!text.contains(needle), "{} uses {needle}: use ui::hooks", f.display());
        }
    }
}

#[test]
fn the_core_never_touches_the_browser() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("src");
    for f in rust_files(&root) {
        let rel = f.strip_prefix(&root).unwrap();
        if rel.starts_with("ui") || rel.starts_with("bin") || rel == Path::new("main.rs") || rel == Path::new("lib.rs")
        {
            continue;
        }
        let text = fs::read_to_string(&f).unwrap();
        for needle in ["yew::", "web_sys", "wasm_bindgen", "js_sys", "gloo"] {
            assert!(!text.contains(needle), "core file {} uses {needle}", rel.display());
        }
    }
}
