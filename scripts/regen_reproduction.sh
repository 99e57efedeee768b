#!/usr/bin/env bash
# Regenerates everything under docs/reproduction with the current build (scripts/reproduction.py: one entry
# per page; `python3 scripts/reproduction.py list` shows them): the report of `snakesim reproduce`, the
# failure atlases, and the tables of controllers.md and self_collision.md. Takes tens of minutes on two
# cores. Then reread the pages' prose against the new numbers and commit; the ctest test reproduction_sample
# compares a sample of them with the binary.
#   bash scripts/regen_reproduction.sh [BUILD_DIR] [--only NAME,...] [--jobs N]
set -euo pipefail
cd "$(dirname "$0")/.."
build=build
if [[ $# -gt 0 && $1 != -* ]]; then build=$1; shift; fi
cmake --build "$build" -j"$(nproc)" --target snakesim
/usr/bin/python3 scripts/reproduction.py regen --exe "$build/app/snakesim" "$@"
