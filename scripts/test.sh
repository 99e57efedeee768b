#!/usr/bin/env bash
# Sets up, builds and runs every test (GoogleTest under ctest, the window tests under Xvfb, the Python tests,
# the docs site, the package). Installs every package (scripts/setup.sh) and requires every optional part
# (SNAKESIM_PYTHON=ON, SNAKESIM_TESTS=ON), so that a missing package fails instead of leaving tests out.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
bash scripts/build.sh -DSNAKESIM_PYTHON=ON -DSNAKESIM_TESTS=ON
cd build
ctest --output-on-failure -j"$(nproc)" --timeout 900
