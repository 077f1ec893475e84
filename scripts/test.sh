#!/usr/bin/env bash
# Every test suite; exits non-zero on the first failure.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/setup.sh --browser

step() { printf '\n\033[1m== %s\033[0m\n' "$*" >&2; }

step "import layers (scripts/layers.mjs)"
node scripts/layers.mjs
step "rustfmt"
cargo fmt --check
step "clippy (native)"
cargo clippy --all-targets -- -D warnings
step "clippy (wasm32)"
cargo clippy --lib --tests --target wasm32-unknown-unknown --features js -- -D warnings  # benches are native tools
step "the core alone on wasm32 (what a Rust user gets: no JS dependency)"
cargo clippy --lib --target wasm32-unknown-unknown -- -D warnings
step "cargo doc (no warnings)"
RUSTDOCFLAGS="-D warnings" cargo doc --no-deps
step "native unit and integration tests"
cargo test
step "wasm tests in headless Chromium"
CHROMEDRIVER=$(command -v chromedriver) WASM_BINDGEN_USE_BROWSER=1 \
  cargo test --target wasm32-unknown-unknown --features js
step "wasm tests in Node"
cargo test --target wasm32-unknown-unknown --features js
step "the crate as crates.io would take it (cargo package: packed, then built from the pack)"
cargo package --allow-dirty --quiet
step "build www/pkg"
./scripts/build.sh
step "Node tests of the JS API, and browser end-to-end tests"
node --test --test-concurrency=1 tests/js/*.test.mjs
