#!/usr/bin/env bash
# `make bench-wasm`: builds the workloads of src/workloads.rs
# (examples/bench_workloads.rs) natively and for wasm32 with both the release
# profile (opt-level 3, LTO) and the page's wasm-release profile (opt-level
# "s"), then times them natively, in Node and in headless Chromium and prints
# one table (scripts/bench-wasm.mjs). Extra arguments go to the .mjs script:
#   scripts/bench-wasm.sh --filter 200x200    only the workloads whose name contains it
#   scripts/bench-wasm.sh --rounds 5          the fastest over 5 rounds (default 3)
#   scripts/bench-wasm.sh --no-chromium       Node only
set -euo pipefail
cd "$(dirname "$0")/.."
export PATH="$HOME/.cargo/bin:$PATH"
if ! rustup target list --installed | grep -qx wasm32-unknown-unknown; then
  rustup target add wasm32-unknown-unknown
fi
target_dir=$(cargo metadata --format-version 1 --no-deps |
  node -e 'process.stdout.write(JSON.parse(require("fs").readFileSync(0, "utf8")).target_directory)')
cargo build --quiet --release --example bench_workloads
cargo build --quiet --release --example bench_workloads --target wasm32-unknown-unknown
cargo build --quiet --profile wasm-release --example bench_workloads --target wasm32-unknown-unknown
wasm="$target_dir/wasm32-unknown-unknown"
node scripts/bench-wasm.mjs "$target_dir/release/examples/bench_workloads" \
  "release=$wasm/release/examples/bench_workloads.wasm" \
  "wasm-release=$wasm/wasm-release/examples/bench_workloads.wasm" "$@"
