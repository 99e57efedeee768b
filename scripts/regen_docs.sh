#!/usr/bin/env bash
# Regenerates what the documentation takes from the program itself: the command-line pages (docs/cli/, one
# per subcommand, and the site's nav in mkdocs.yml), the Python reference (docs/python-api.md) and the
# module's type stubs (python/snakesim/_snakesim.pyi). Run it after adding or changing a subcommand, an
# option or a Python function, and commit the result; the ctest test docs_generated fails until then.
#   bash scripts/regen_docs.sh [BUILD_DIR]      (default ./build; builds snakesim and the Python module first)
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
cmake --build "$build" -j"$(nproc)" --target snakesim snakesim_python
/usr/bin/python3 scripts/gen_docs.py --exe "$build/app/snakesim" --python-dir "$build/python"
