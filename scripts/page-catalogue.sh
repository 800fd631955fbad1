#!/bin/sh
# Trunk post-build hook: each language's catalogue files of the page's own
# module (i18n::PAGE_FILES: app, errors, plan, exercise) in one file,
# dist/i18n/<lang>/page.ftl. The page embeds them in English and fetches
# this file when a reader chooses Slovenian or German (src/ui/language.rs):
# one request, and gzipped 1 KB smaller than the four files one by one.
# tests/shape.rs checks that the list below is i18n::PAGE_FILES.
set -eu
dir="${TRUNK_STAGING_DIR:?run by trunk}/i18n"
for lang in "$dir"/*/; do
  for file in app.ftl errors.ftl plan.ftl exercise.ftl; do
    cat "$lang$file"
    echo
  done > "${lang}page.ftl"
done
