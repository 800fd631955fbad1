#!/usr/bin/env bash
# What the page's wasm is made of (scripts/bundle-sizes.mjs): builds the web
# app with the page's profile (wasm-release) but keeping the function names,
# then sums the code by crate. Extra arguments go to the .mjs script
# (--depth 2: rl_lab by module two levels down; --top N rows).
set -euo pipefail
cd "$(dirname "$0")/.."
export PATH="$HOME/.cargo/bin:$PATH"
target_dir=$(cargo metadata --format-version 1 --no-deps |
  node -e 'process.stdout.write(JSON.parse(require("fs").readFileSync(0, "utf8")).target_directory)')
CARGO_PROFILE_WASM_RELEASE_STRIP=false cargo build --quiet --profile wasm-release \
  --target wasm32-unknown-unknown --bin rl-lab-web
node scripts/bundle-sizes.mjs "$target_dir/wasm32-unknown-unknown/wasm-release/rl-lab-web.wasm" "$@"
# The catalogues (embedded in the data section), raw and gzipped.
echo "Fluent catalogues static/i18n/*/*.ftl: $(cat static/i18n/*/*.ftl | wc -c) bytes, $(cat static/i18n/*/*.ftl | gzip -9 | wc -c) gzipped"
