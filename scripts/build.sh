#!/usr/bin/env bash
# Build the wasm package into www/pkg: release build, wasm-bindgen --target web.
set -euo pipefail
cd "$(dirname "$0")/.."
cargo build --release --target wasm32-unknown-unknown --lib
wasm-bindgen --target web --out-dir www/pkg --out-name inbetween \
  --remove-name-section --remove-producers-section \
  target/wasm32-unknown-unknown/release/inbetween.wasm
