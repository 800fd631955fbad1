//! One word per idea: each concept has one term per language across all
//! catalogue files (`static/i18n/<lang>/*.ftl`), the lecture notes' own where
//! they give one (the pole-cart notes' Slovenian terms: *spodbujevano
//! učenje*, *celotna nagrada*, *znižana nagrada*, *strategija*,
//! *koristnost*). A synonym that crept in on one tab fails the test, with
//! the file and line where it is.

use std::path::Path;

/// A concept: the term a language uses for it, and the words it must not
/// be called (lower case; matched as substrings of the message values, or
/// at a message's start for a word written "^word").
struct Concept {
    what: &'static str,
    term: &'static str,
    not: &'static [&'static str],
}

const SLOVENIAN: &[Concept] = &[
    Concept {
        what: "reinforcement learning",
        term: "spodbujevano učenje",
        not: &["spodbujevalno", "okrepitveno učenje", "ojačitveno učenje"],
    },
    Concept {
        what: "return (cumulative reward)",
        term: "celotna nagrada",
        // ("^…": only at the start of a message, where no "celotna" or
        // "znižana" stands before it.)
        not: &["izkupiček", "izkupička", "donos", "^nagrada na epizodo"],
    },
    Concept {
        what: "discounted return",
        term: "znižana nagrada",
        not: &["diskontirana nagrada"],
    },
    Concept {
        what: "delayed reward",
        term: "zakasnjena nagrada",
        not: &["zapoznela nagrada"],
    },
    Concept {
        what: "discount factor",
        term: "faktor zniževanja",
        not: &["faktor znižanja", "diskontni faktor"],
    },
    Concept {
        what: "policy",
        term: "strategij",
        not: &["politika", "politike", "pravilnik"],
    },
    Concept {
        what: "utility",
        term: "koristnost",
        not: &["uporabnost"],
    },
];

const GERMAN: &[Concept] = &[
    Concept {
        what: "return",
        term: "ertrag",
        not: &["rückgabe", "gesamtbelohnung"],
    },
    Concept {
        what: "discount factor",
        term: "diskontfaktor",
        not: &["abzinsungsfaktor", "discount-faktor"],
    },
    Concept {
        what: "policy",
        term: "strategie",
        not: &["politik", "richtlinie"],
    },
];

const ENGLISH: &[Concept] = &[
    Concept {
        what: "return",
        term: "return",
        not: &["cumulative reward", "total reward"],
    },
    Concept {
        what: "utility",
        term: "utility",
        not: &["value function"],
    },
];

/// Every message line of a language: (file, line number, lower-cased text),
/// message ids and comments left out.
fn lines(lang: &str) -> Vec<(String, usize, String)> {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("static/i18n").join(lang);
    let mut out = Vec::new();
    let mut files: Vec<_> = std::fs::read_dir(&dir).unwrap().map(|e| e.unwrap().path()).collect();
    files.sort();
    for path in files.into_iter().filter(|p| p.extension().is_some_and(|e| e == "ftl")) {
        let name = path.file_name().unwrap().to_string_lossy().into_owned();
        for (i, line) in std::fs::read_to_string(&path).unwrap().lines().enumerate() {
            if line.trim_start().starts_with('#') {
                continue;
            }
            let value = match line.split_once(" = ") {
                Some((id, v)) if !id.starts_with(' ') => v,
                _ => line,
            };
            out.push((name.clone(), i + 1, value.to_lowercase()));
        }
    }
    out
}

fn check(lang: &str, concepts: &[Concept]) {
    let lines = lines(lang);
    assert!(!lines.is_empty(), "no catalogue lines for {lang}");
    let mut found = Vec::new();
    for c in concepts {
        assert!(
            lines.iter().any(|(_, _, v)| v.contains(c.term)),
            "{lang}: the term for {} (`{}`) is used nowhere",
            c.what,
            c.term
        );
        for (file, line, v) in &lines {
            for word in c.not {
                let hit = match word.strip_prefix('^') {
                    Some(start) => v.starts_with(start),
                    None => v.contains(word),
                };
                if hit {
                    found.push(format!(
                        "{lang}/{file}:{line}: `{word}` for {} (use `{}`)",
                        c.what, c.term
                    ));
                }
            }
        }
    }
    assert!(found.is_empty(), "one word per idea:\n{}", found.join("\n"));
}

#[test]
fn slovenian_uses_one_term_per_concept_the_notes_own() {
    check("sl", SLOVENIAN);
}

#[test]
fn german_uses_one_term_per_concept() {
    check("de", GERMAN);
}

#[test]
fn english_uses_one_term_per_concept() {
    check("en", ENGLISH);
}

#[test]
fn the_deep_rl_subtitle_names_both_of_its_learners_in_every_language() {
    // The page's header is the same whichever learner the view has chosen.
    for lang in ["en", "sl", "de"] {
        let subtitle = lines(lang)
            .into_iter()
            .find(|(file, _, v)| file == "app.ftl" && v.contains("mnih"))
            .map(|(_, _, v)| v)
            .unwrap_or_default();
        assert!(
            subtitle.contains("dqn") && subtitle.contains("reinforce"),
            "{lang}: {subtitle}"
        );
    }
}
