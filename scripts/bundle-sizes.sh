#!/usr/bin/env bash
# What the page's wasm is made of (scripts/bundle-sizes.mjs): builds the
# page's own module (rl-lab-web: the app's frame and the Plan view) with its
# profile (wasm-release) but keeping the function names, then sums the code
# by crate. Extra arguments go to the .mjs script
# (--depth 2: rl_lab by module two levels down; --top N rows).
set -euo pipefail
cd "$(dirname "$0")/.."
export PATH="$HOME/.cargo/bin:$PATH"
target_dir=$(cargo metadata --format-version 1 --no-deps |
  node -e 'process.stdout.write(JSON.parse(require("fs").readFileSync(0, "utf8")).target_directory)')
CARGO_PROFILE_WASM_RELEASE_STRIP=false cargo build --quiet --profile wasm-release \
  --target wasm32-unknown-unknown --bin rl-lab-web
node scripts/bundle-sizes.mjs "$target_dir/wasm32-unknown-unknown/wasm-release/rl-lab-web.wasm" "$@"
# The catalogues, raw and gzipped: the page's files in English (embedded in
# its data section: i18n::PAGE_ENGLISH), the same files in Slovenian and
# German (joined as the page fetches them when a reader chooses the
# language) and the whole catalogue (embedded in each view's module).
page_files() { for l in "$@"; do printf 'static/i18n/%s/%s.ftl ' $l app $l errors $l plan $l exercise; done; }
# shellcheck disable=SC2046
echo "Fluent catalogue files of the page, English (embedded): $(cat $(page_files en) | wc -c) bytes, $(cat $(page_files en) | gzip -9 | wc -c) gzipped"
# shellcheck disable=SC2046
echo "the same in Slovenian and German, as the one file each the page fetches when chosen (scripts/page-catalogue.sh): $(for f in $(page_files sl); do cat "$f"; echo; done | gzip -9 | wc -c) and $(for f in $(page_files de); do cat "$f"; echo; done | gzip -9 | wc -c) gzipped"
echo "Fluent catalogues static/i18n/*/*.ftl: $(cat static/i18n/*/*.ftl | wc -c) bytes, $(cat static/i18n/*/*.ftl | gzip -9 | wc -c) gzipped"
