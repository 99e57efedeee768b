#!/usr/bin/env bash
# Sets up, builds and starts snakesim: the interactive window when there is a display, the default
# scenario headless when there is none. Extra arguments go to snakesim (bash scripts/run.sh run case1_sine).
# Installs only what the executable needs (scripts/setup.sh --run) and builds only the `snakesim` target;
# scripts/test.sh adds the rest (the tests, the Python module). The build log is build.log.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh --run
start=$(date +%s)
{ bash scripts/build.sh --target snakesim > build.log 2>&1; } ||
  { tail -40 build.log; echo "build failed: see build.log"; exit 1; }
echo "run: built build/app/snakesim in $(($(date +%s) - start)) s (log: build.log)"
exec ./build/app/snakesim "$@"
