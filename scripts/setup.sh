#!/usr/bin/env bash
# Installs what building, serving and testing RL Lab needs, skipping whatever
# is already there. Usage: scripts/setup.sh build   (wasm target, trunk, wasm-bindgen)
#                          scripts/setup.sh test    (the above + Chromium, chromedriver, wasm-pack, npm packages)
set -euo pipefail
cd "$(dirname "$0")/.."
what=${1:-build}
export PATH="$HOME/.cargo/bin:$PATH"
TRUNK_VERSION=0.21.14
say() { printf '==> %s\n' "$*"; }

# The wasm-bindgen version the lockfile pins (Cargo.toml pins it with `=`).
wb_version() {
  awk '/^name = "wasm-bindgen"$/ { getline; gsub(/version = |"/, ""); print; exit }' Cargo.lock
}

if ! rustup target list --installed | grep -qx wasm32-unknown-unknown; then
  say "adding the wasm32-unknown-unknown target"
  rustup target add wasm32-unknown-unknown
fi

for component in clippy rustfmt; do
  if ! rustup component list --installed 2>/dev/null | grep -q "^$component"; then
    say "adding the $component component"
    rustup component add "$component"
  fi
done

if [ "$(trunk --version 2>/dev/null)" != "trunk $TRUNK_VERSION" ]; then
  say "installing trunk $TRUNK_VERSION (about 13 minutes on 2 cores)"
  cargo install --locked trunk --version "$TRUNK_VERSION"
fi

WB=$(wb_version)
if [ -z "$WB" ]; then echo "setup: cannot read the wasm-bindgen version from Cargo.lock" >&2; exit 1; fi
if [ "$(wasm-bindgen --version 2>/dev/null)" != "wasm-bindgen $WB" ] || ! command -v wasm-bindgen-test-runner >/dev/null; then
  say "installing wasm-bindgen-cli $WB (about 7 minutes)"
  # Not --locked: the registry index here lags the CLI's own lockfile.
  cargo install wasm-bindgen-cli --version "$WB" --force
fi

say "fetching crates"
cargo fetch --quiet

if [ "$what" = test ]; then
  if ! command -v chromium >/dev/null || ! command -v chromedriver >/dev/null; then
    say "installing Debian's chromium and chromium-driver"
    SUDO=""; [ "$(id -u)" = 0 ] || SUDO=sudo
    $SUDO apt-get update -qq
    DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq chromium chromium-driver
  fi
  if ! command -v wasm-pack >/dev/null; then
    say "installing wasm-pack (about 4 minutes)"
    cargo install --locked wasm-pack
  fi
  if [ ! -d tests/e2e/node_modules/playwright-core ] || [ ! -d tests/e2e/node_modules/@axe-core/playwright ]; then
    say "installing the end-to-end test's npm packages"
    (cd tests/e2e && npm ci --no-audit --no-fund)
  fi
fi
