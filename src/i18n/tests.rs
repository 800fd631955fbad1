use super::*;
use fluent_syntax::ast;
use std::collections::{BTreeMap, BTreeSet};

/// Every message's variables (`$name`), by id, in `lang`.
fn variables(lang: Lang) -> BTreeMap<String, BTreeSet<String>> {
    fn walk_pattern(p: &ast::Pattern<&str>, out: &mut BTreeSet<String>) {
        for el in &p.elements {
            if let ast::PatternElement::Placeable { expression } = el {
                walk_expr(expression, out);
            }
        }
    }
    fn walk_inline(e: &ast::InlineExpression<&str>, out: &mut BTreeSet<String>) {
        match e {
            ast::InlineExpression::VariableReference { id } => {
                out.insert(id.name.to_string());
            }
            ast::InlineExpression::FunctionReference { arguments, .. } => {
                for a in &arguments.positional {
                    walk_inline(a, out);
                }
            }
            ast::InlineExpression::Placeable { expression } => walk_expr(expression, out),
            _ => {}
        }
    }
    fn walk_expr(e: &ast::Expression<&str>, out: &mut BTreeSet<String>) {
        match e {
            ast::Expression::Select { selector, variants } => {
                walk_inline(selector, out);
                for v in variants {
                    walk_pattern(&v.value, out);
                }
            }
            ast::Expression::Inline(i) => walk_inline(i, out),
        }
    }
    let mut out = BTreeMap::new();
    for (l, _, text) in RESOURCES {
        if l != lang {
            continue;
        }
        let resource = fluent_syntax::parser::parse(text).expect("checked by every_file_parses");
        for entry in resource.body {
            if let ast::Entry::Message(m) = entry {
                let mut vars = BTreeSet::new();
                if let Some(v) = &m.value {
                    walk_pattern(v, &mut vars);
                }
                out.insert(m.id.name.to_string(), vars);
                for a in &m.attributes {
                    let mut vars = BTreeSet::new();
                    walk_pattern(&a.value, &mut vars);
                    out.insert(format!("{}.{}", m.id.name, a.id.name), vars);
                }
            }
        }
    }
    out
}

#[test]
fn every_file_parses() {
    for (lang, file, text) in RESOURCES {
        if let Err((_, errors)) = fluent_syntax::parser::parse(text) {
            panic!("{}/{file}: {errors:?}", lang.code());
        }
    }
    // Every language has every file.
    for lang in Lang::ALL {
        for file in FILES {
            assert!(
                RESOURCES.iter().any(|(l, f, _)| *l == lang && *f == file),
                "{}/{file} is missing",
                lang.code()
            );
        }
    }
}

#[test]
fn every_message_is_in_every_language_with_the_same_arguments() {
    let en = variables(Lang::En);
    assert!(en.len() > 5);
    for lang in [Lang::Sl, Lang::De] {
        let other = variables(lang);
        for (id, vars) in &en {
            match other.get(id) {
                None => panic!("{} lacks `{id}`", lang.code()),
                Some(v) => assert_eq!(
                    v,
                    vars,
                    "`{id}` in {} uses other arguments than in English",
                    lang.code()
                ),
            }
        }
        for id in other.keys() {
            assert!(en.contains_key(id), "{} has `{id}`, which English lacks", lang.code());
        }
    }
    // No id is defined twice.
    for lang in Lang::ALL {
        let all = ids(lang);
        let unique: BTreeSet<&String> = all.iter().collect();
        assert_eq!(all.len(), unique.len(), "a duplicate id in {}", lang.code());
    }
}

#[test]
fn messages_render_with_their_arguments_and_fall_back() {
    assert_eq!(tr(Lang::En, "tab-learn"), "Learn: TD & Q-learning");
    assert_eq!(tr(Lang::Sl, "language"), "Jezik");
    // An unknown id shows itself rather than nothing.
    assert_eq!(tr(Lang::De, "no-such-message"), "no-such-message");
    assert_eq!(Text::verbatim("AIMA 4x3").render(Lang::Sl), "AIMA 4x3");
}

#[test]
fn numbers_use_the_language_s_decimal_separator_and_a_real_minus() {
    assert_eq!(fmt_num(Lang::En, 0.75, 2), "0.75");
    assert_eq!(fmt_num(Lang::Sl, 0.75, 2), "0,75");
    assert_eq!(fmt_num(Lang::De, -0.04, 3), "-0,040");
    assert_eq!(with_minus(&fmt_num(Lang::Sl, -0.04, 3)), "−0,040");
    assert_eq!(fmt_num(Lang::En, -0.0001, 2), "0.00");
    assert_eq!(fmt_short(Lang::De, 12.5), "12,5");
}

#[test]
fn languages_parse_from_browser_codes() {
    assert_eq!(Lang::parse("de-AT"), Some(Lang::De));
    assert_eq!(Lang::parse("sl_SI"), Some(Lang::Sl));
    assert_eq!(Lang::parse("fr"), None);
    assert_eq!(Lang::preferred(["fr-FR", "de-DE", "en"]), Lang::De);
    assert_eq!(Lang::preferred(["fr"]), Lang::En);
    for l in Lang::ALL {
        assert_eq!(Lang::parse(l.code()), Some(l));
    }
}

#[test]
fn every_preset_has_a_title_and_the_english_one_is_its_file_s_name() {
    let en: BTreeSet<String> = ids(Lang::En).into_iter().collect();
    for p in crate::gridworld::presets::PRESETS {
        assert!(en.contains(&p.title_id()), "no `{}`", p.title_id());
        assert_eq!(tr(Lang::En, &p.title_id()), p.name());
    }
}

/// The page's module: English embedded, Slovenian added when fetched.
#[test]
fn a_language_fetched_later_is_spoken_from_then_on_and_a_bad_file_adds_nothing() {
    use_catalogue(&PAGE_ENGLISH);
    assert!(speaks(Lang::En));
    assert!(!speaks(Lang::Sl));
    // Until then, Slovenian falls back to English.
    assert_eq!(tr(Lang::Sl, "view-load-retry"), "Try again");
    // What the page fetches: its files in one (scripts/page-catalogue.sh).
    let page_file = |lang: Lang| -> String {
        PAGE_RESOURCES
            .iter()
            .filter(|r| r.0 == lang)
            .map(|r| format!("{}\n", r.2))
            .collect()
    };
    let fetched = |text: String| vec![("page.ftl", "i18n/sl/page.ftl".to_string(), text)];
    let good = page_file(Lang::Sl);
    // A server's error page: nothing is added.
    let err = add_files(
        Lang::Sl,
        fetched("ok = fine\n<!DOCTYPE html>\n<p>Not found</p>\n".into()),
    )
    .unwrap_err();
    assert_eq!(
        err,
        CatalogueError::Syntax {
            file: "i18n/sl/page.ftl".into(),
            line: 2
        }
    );
    assert_eq!(
        err.text().render(Lang::En),
        "i18n/sl/page.ftl is not a catalogue file (line 2)"
    );
    assert!(!speaks(Lang::Sl));
    assert_eq!(tr(Lang::Sl, "view-load-retry"), "Try again");
    // An empty answer, and one cut off after its first file.
    let english = ids_of(&PAGE_ENGLISH, Lang::En).len();
    let first_file = PAGE_RESOURCES
        .iter()
        .find(|r| r.0 == Lang::Sl)
        .map(|r| r.2.to_string())
        .unwrap();
    for text in [String::new(), first_file] {
        match add_files(Lang::Sl, fetched(text)).unwrap_err() {
            CatalogueError::Incomplete { file, count, .. } => {
                assert_eq!(file, "i18n/sl/page.ftl");
                assert!(count > 0 && count <= english, "{count} of {english}");
            }
            other => panic!("{other:?}"),
        }
        assert!(!speaks(Lang::Sl));
    }
    let files = fetched(good);
    // The real files: Slovenian from then on.
    add_files(Lang::Sl, files.clone()).unwrap();
    assert!(speaks(Lang::Sl));
    assert_eq!(tr(Lang::Sl, "view-load-retry"), "Poskusi znova");
    let catalogue_len = CATALOGUE.with(|c| c.get().len());
    // Added again (a second fetch that raced the first): nothing changes.
    add_files(Lang::Sl, files).unwrap();
    assert_eq!(CATALOGUE.with(|c| c.get().len()), catalogue_len);
    // German is still not spoken.
    assert!(!speaks(Lang::De));
    assert_eq!(tr(Lang::De, "view-load-retry"), "Try again");
}

/// A download cut inside the last message has every id: the cut is caught
/// by the line it stops in.
#[test]
fn a_catalogue_file_cut_inside_its_last_message_is_refused() {
    use_catalogue(&PAGE_ENGLISH);
    let whole: String = PAGE_RESOURCES
        .iter()
        .filter(|r| r.0 == Lang::Sl)
        .map(|r| format!("{}\n", r.2))
        .collect();
    let last_line = whole.trim_end().rsplit('\n').next().unwrap();
    let (id, value) = last_line.split_once(" = ").unwrap();
    let cut = &whole[..whole.trim_end().len() - value.len() / 2];
    let err = add_files(
        Lang::Sl,
        vec![("page.ftl", "i18n/sl/page.ftl".to_string(), cut.to_string())],
    )
    .unwrap_err();
    assert_eq!(
        err,
        CatalogueError::CutShort {
            file: "i18n/sl/page.ftl".into()
        },
        "`{id}` cut"
    );
    assert_eq!(
        err.text().render(Lang::En),
        "i18n/sl/page.ftl ends in the middle of a line: the download was cut short"
    );
    assert!(!speaks(Lang::Sl));
    assert_eq!(tr(Lang::Sl, id), tr(Lang::En, id));
}

#[test]
fn numbers_set_on_the_grid_carry_a_minus_sign_not_a_hyphen() {
    let mut s = String::new();
    super::push_num_set(&mut s, Lang::En, -10.8249, 2);
    assert_eq!(s, "−10.82");
    s.clear();
    super::push_num_set(&mut s, Lang::Sl, -0.04, 3);
    assert_eq!(s, "−0,040");
    s.clear();
    super::push_num_set(&mut s, Lang::En, 0.5, 1);
    assert_eq!(s, "0.5");
    // A number that rounds to zero has no sign at all.
    s.clear();
    super::push_num_set(&mut s, Lang::En, -0.0001, 2);
    assert_eq!(s, "0.00");
}
