#!/usr/bin/env bash
# Build the wasm package into www/pkg: release build, wasm-bindgen --target web, then
# wasm-opt from the binaryen npm package (see README, "Download size", for why -O1).
set -euo pipefail
cd "$(dirname "$0")/.."
cargo build --release --target wasm32-unknown-unknown --lib --features js
rm -rf www/pkg/snippets  # wasm-bindgen adds snippets but never removes a stale one
wasm-bindgen --target web --out-dir www/pkg --out-name inbetween \
  --remove-name-section --remove-producers-section \
  target/wasm32-unknown-unknown/release/inbetween.wasm
# Every method checks its receiver in JS before wasm sees it (see the script for why).
node scripts/glue.mjs www/pkg/inbetween.js
# -O1 measured the smallest gzipped: -Oz and -Os make the file 9 % smaller but its gzip
# 4 % larger, as they undo the repetition gzip thrives on.
# The features are those rustc emits for wasm32-unknown-unknown, no more.
node node_modules/binaryen/bin/wasm-opt -O1 \
  --enable-bulk-memory --enable-nontrapping-float-to-int --enable-sign-ext \
  --enable-mutable-globals --enable-reference-types --enable-multivalue \
  www/pkg/inbetween_bg.wasm -o www/pkg/inbetween_bg.wasm
# The JS glue minified (its doc comments live on in inbetween.d.ts): 6.7 -> 3.5 KB gzipped.
# The snippets are the binding's JS modules (src/wasm/boundary.js), at their source path.
for js in www/pkg/inbetween.js $(find www/pkg/snippets -name '*.js'); do
  node_modules/.bin/esbuild "$js" --minify --format=esm --log-level=warning \
    --outfile="$js" --allow-overwrite
done
