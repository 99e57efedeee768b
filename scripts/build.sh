#!/usr/bin/env bash
# Configures and builds snakesim (Release, -O2) in ./build.
#   bash scripts/build.sh                       everything the installed packages allow (the optional parts,
#                                               SNAKESIM_PYTHON and SNAKESIM_TESTS, are AUTO: CMakeLists.txt)
#   bash scripts/build.sh --target snakesim     the executable and its libraries only (scripts/run.sh)
#   bash scripts/build.sh -DOPTION=VALUE ...    configure options (before any --target)
set -euo pipefail
cd "$(dirname "$0")/.."
configure=() build=()
while [ $# -gt 0 ]; do
  case "$1" in
    --target) build+=(--target "$2"); shift 2 ;;
    *) configure+=("$1"); shift ;;
  esac
done
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release "${configure[@]}"
cmake --build build -j"$(nproc)" "${build[@]}"
