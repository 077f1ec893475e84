#!/usr/bin/env bash
# Set up, build www/pkg and serve www/ on 127.0.0.1 (PORT, default 8080).
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/setup.sh
./scripts/build.sh
exec node scripts/serve.mjs "${PORT:-8080}"
