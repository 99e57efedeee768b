#!/usr/bin/env bash
# Sets up, builds and starts snakesim: the interactive window when there is a display, the default
# scenario headless when there is none. Extra arguments go to snakesim.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
bash scripts/build.sh > build.log 2>&1 || { tail -40 build.log; echo "build failed: see build.log"; exit 1; }
exec ./build/app/snakesim "$@"
