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

/// The string literals of a line outside comments.
fn literals(line: &str) -> Vec<String> {
    let code = match line.find("//") {
        // A `//` inside a string (a URL) is rare here; lines with one are checked whole.
        Some(i) if !line[..i].contains('"') => &line[..i],
        _ => line,
    };
    let mut out = Vec::new();
    let mut chars = code.char_indices().peekable();
    while let Some((i, c)) = chars.next() {
        if c != '"' {
            continue;
        }
        let mut end = None;
        let mut escaped = false;
        for (j, d) in chars.by_ref() {
            if escaped {
                escaped = false;
            } else if d == '\\' {
                escaped = true;
            } else if d == '"' {
                end = Some(j);
                break;
            }
        }
        if let Some(j) = end {
            out.push(code[i + 1..j].to_string());
        }
    }
    out
}

/// Whether a literal reads as words a person would see (English prose),
/// not an id, a class, a key name, a CSS value or a format pattern.
fn reads_as_prose(s: &str) -> bool {
    // Format placeholders are filled in from elsewhere.
    let mut plain = String::new();
    let mut depth = 0;
    for c in s.chars() {
        match c {
            '{' => depth += 1,
            '}' if depth > 0 => depth -= 1,
            _ if depth == 0 => plain.push(c),
            _ => {}
        }
    }
    let s = plain.as_str();
    // CSS.
    if s.contains("px") || s.trim_end().ends_with(';') || s.contains("gradient(") || s.starts_with("--") {
        return false;
    }
    const TECHNICAL: &[&str] = &[
        "ArrowUp",
        "ArrowDown",
        "ArrowLeft",
        "ArrowRight",
        "Backspace",
        "Enter",
        "Escape",
        "Home",
        "End",
        "PageUp",
        "PageDown",
        "Shift+Space .",
        "Space",
    ];
    if TECHNICAL.contains(&s) || s.contains("sans-serif") || s.contains("system-ui") || s.starts_with('#') {
        return false;
    }
    let words: Vec<&str> = s
        .split(|c: char| !c.is_alphabetic())
        .filter(|w| w.chars().count() >= 3)
        .collect();
    let capitalised = words.iter().any(|w| {
        let mut cs = w.chars();
        cs.next().is_some_and(|c| c.is_uppercase()) && cs.all(|c| c.is_lowercase())
    });
    (words.len() >= 2 && s.contains(' ')) || capitalised
}

#[test]
fn the_ui_shows_no_english_that_bypasses_the_catalogue() {
    let mut found = Vec::new();
    for f in rust_files(&src("ui")) {
        let text = fs::read_to_string(&f).unwrap();
        for (n, line) in text.lines().enumerate() {
            let t = line.trim_start();
            // Comments, developer messages (the console, draw errors), class lists and
            // values marked machine-readable are not shown as words.
            let skip = [
                "console::",
                "class=",
                "classes!(",
                "report(",
                "#[error(",
                "// machine-readable",
            ];
            if t.starts_with("//") || skip.iter().any(|k| line.contains(k)) {
                continue;
            }
            for lit in literals(line) {
                if reads_as_prose(&lit) {
                    found.push(format!("{}:{}: \"{lit}\"", f.display(), n + 1));
                }
            }
        }
    }
    assert!(
        found.is_empty(),
        "user-visible text outside the catalogue (use i18n::tr):\n{}",
        found.join("\n")
    );
}

/// Every message id the code names (`tr(lang, "id")`, `Text::new("id")`, a
/// `label()` of the catalogue) exists in the English catalogue (the i18n
/// tests then check it exists in every language).
#[test]
fn every_message_id_in_the_code_exists() {
    let ids: std::collections::BTreeSet<String> = rl_lab::i18n::ids(rl_lab::i18n::Lang::En).into_iter().collect();
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("src");
    let mut missing = Vec::new();
    for f in rust_files(&root) {
        let text = fs::read_to_string(&f).unwrap();
        for pattern in [
            "Text::new(\"",
            "tr(lang, \"",
            "tr(l, \"",
            "t(\"",
            "tr(lang, if ",
            "Text::new(if ",
        ] {
            let mut rest = text.as_str();
            while let Some(i) = rest.find(pattern) {
                // `t("` only as a call of its own, not the end of another name (`report("`).
                let before = rest[..i].chars().next_back();
                let own_call = before.is_none_or(|c| !(c.is_alphanumeric() || c == '_'));
                rest = &rest[i + pattern.len()..];
                if !own_call {
                    continue;
                }
                // The literal right after the pattern (or the branches of an `if`).
                let window: String = rest.chars().take(160).collect();
                let candidates = if pattern.ends_with("if ") {
                    literals(&window)
                } else {
                    literals(&format!("\"{window}")).into_iter().take(1).collect()
                };
                for id in candidates {
                    if id.contains('-') && !id.contains(' ') && !ids.contains(&id) {
                        missing.push(format!("{}: {id}", f.display()));
                    }
                }
            }
        }
    }
    assert!(
        missing.is_empty(),
        "message ids missing from static/i18n/en:\n{}",
        missing.join("\n")
    );
}

/// The page's own module speaks only `i18n::PAGE_RESOURCES` (the other
/// views' modules bring the whole catalogue): every message id written in
/// the files the page is built from is in it. Those files are all of `src/`
/// but the other views' own (their core folders, their UI folders and
/// drawings, the modules' side `ui/guest.rs`) and the command line. An id
/// made at run time escapes this check; the page logs any message it cannot
/// find to the console, which the e2e tests watch.
#[test]
fn the_page_speaks_every_message_its_code_names() {
    use rl_lab::i18n::{ids, ids_of, Lang, PAGE_RESOURCES};
    let all: std::collections::BTreeSet<String> = ids(Lang::En).into_iter().collect();
    let page: std::collections::BTreeSet<String> = ids_of(&PAGE_RESOURCES, Lang::En).into_iter().collect();
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("src");
    let elsewhere = [
        "bin",
        "learn",
        "cartpole",
        "demos",
        "deep",
        "irl",
        "nn",
        "ball_in_cup",
        "workloads.rs",
        "ui/learn",
        "ui/cartpole",
        "ui/demos",
        "ui/deep",
        "ui/policy_search",
        "ui/guest.rs",
        "ui/draw/learning.rs",
        "ui/draw/cartpole.rs",
        "ui/draw/deep.rs",
        "ui/draw/demos.rs",
        "ui/draw/policy_search.rs",
    ];
    let mut files = 0;
    let mut missing = Vec::new();
    for f in rust_files(&root) {
        let rel = f.strip_prefix(&root).unwrap();
        if elsewhere.iter().any(|e| rel.starts_with(e)) {
            continue;
        }
        files += 1;
        let text = fs::read_to_string(&f).unwrap();
        for (n, line) in text.lines().enumerate() {
            if line.trim_start().starts_with("//") {
                continue;
            }
            for lit in literals(line) {
                if all.contains(&lit) && !page.contains(&lit) {
                    missing.push(format!("{}:{}: {lit}", rel.display(), n + 1));
                }
            }
        }
    }
    assert!(files > 50, "only {files} files of the page were read");
    assert!(
        missing.is_empty(),
        "the page names messages outside PAGE_RESOURCES (move them to app.ftl, or the code to its view):\n{}",
        missing.join("\n")
    );
}

/// The stylesheet's blocks are closed: an unclosed `@media {` (a merge that
/// lost one `}`) silently puts every later rule inside the media query.
#[test]
fn the_stylesheet_closes_every_block() {
    let css = fs::read_to_string(Path::new(env!("CARGO_MANIFEST_DIR")).join("static/style.css")).unwrap();
    let mut depth = 0i32;
    let mut in_comment = false;
    let chars: Vec<char> = css.chars().collect();
    let mut line = 1;
    let mut i = 0;
    while i < chars.len() {
        let (c, next) = (chars[i], chars.get(i + 1).copied());
        if c == '\n' {
            line += 1;
        }
        if in_comment {
            if c == '*' && next == Some('/') {
                in_comment = false;
                i += 1;
            }
        } else if c == '/' && next == Some('*') {
            in_comment = true;
            i += 1;
        } else if c == '{' {
            depth += 1;
        } else if c == '}' {
            depth -= 1;
            assert!(depth >= 0, "static/style.css:{line}: a `}}` closes nothing");
        } else if c == '@' && depth > 0 && css[css.char_indices().nth(i).unwrap().0..].starts_with("@media") {
            panic!("static/style.css:{line}: an @media inside another block (one above is not closed)");
        }
        i += 1;
    }
    assert_eq!(depth, 0, "static/style.css: {depth} block(s) not closed");
}

/// The trunk hook that joins the page's catalogue files into the one file
/// the page fetches (`scripts/page-catalogue.sh`) names `i18n::PAGE_FILES`,
/// in their order.
#[test]
fn the_page_catalogue_hook_joins_the_page_files() {
    let script = fs::read_to_string(Path::new(env!("CARGO_MANIFEST_DIR")).join("scripts/page-catalogue.sh")).unwrap();
    let line = script
        .lines()
        .find(|l| l.trim_start().starts_with("for file in "))
        .expect("the script's list of files");
    let listed: Vec<&str> = line
        .trim()
        .trim_start_matches("for file in ")
        .trim_end_matches("; do")
        .split_whitespace()
        .collect();
    assert_eq!(listed, rl_lab::i18n::PAGE_FILES);
}
