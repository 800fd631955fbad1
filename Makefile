# RL Lab — the two commands: `make serve` (build and serve the app) and
# `make test` (every test). Both install what they need first.
SHELL := /bin/bash
export PATH := $(HOME)/.cargo/bin:$(PATH)
CHROMEDRIVER ?= /usr/bin/chromedriver

.PHONY: serve test dist setup setup-test lint test-native test-wasm test-e2e bench bench-wasm cli

## Build and serve the app at http://127.0.0.1:8080 (rebuilds on change).
serve: setup
	trunk serve --offline

## Build the static site into dist/ (relative paths: works from any sub-folder).
dist: setup
	trunk build --release --offline

## Run every test: formatting and clippy (native and wasm32), native cargo
## tests, wasm-bindgen tests in headless Chromium, and the end-to-end tests
## against the release build.
test: setup-test lint test-native test-wasm dist cli test-e2e

lint:
	cargo fmt --check
	cargo clippy --all-targets -- -D warnings
	cargo clippy --target wasm32-unknown-unknown --all-targets -- -D warnings

test-native:
	cargo test

test-wasm:
	wasm-pack test --headless --chrome --mode no-install --chromedriver $(CHROMEDRIVER) -- --test web --test web_learn --test web_cartpole --test web_draw --test web_demos --test web_policy_search --test web_deep

test-e2e:
	cd tests/e2e && node --test --test-concurrency=1

## The benchmarks quoted in the README.
bench:
	cargo bench

## The same workloads natively and compiled to wasm32 (Node and headless
## Chromium), side by side: scripts/bench-wasm.sh, `BENCH_ARGS="--filter 200x200"`.
bench-wasm:
	scripts/bench-wasm.sh $(BENCH_ARGS)

## The command line, built natively.
cli:
	cargo build --release --bin rl-lab

setup:
	scripts/setup.sh build

setup-test:
	scripts/setup.sh test
