#!/bin/bash
# The documentation site builds with `mkdocs build --strict`: a broken link, a missing image or a page in the
# nav that does not exist fails (mkdocs.yml; docs/contributing.md).
#   tests/docs/test_docs_site.sh SOURCE_DIR SITE_DIR
# Without mkdocs it fails naming the package (skips, exit 77, only under SNAKESIM_ALLOW_MISSING_PACKAGES=1).
set -uo pipefail
src=$1 site=$2
if ! command -v mkdocs > /dev/null; then
  msg="mkdocs is missing: install the Debian package 'mkdocs' (apt-get install mkdocs, or bash scripts/setup.sh)"
  [[ ${SNAKESIM_ALLOW_MISSING_PACKAGES:-} == 1 ]] && { echo "SKIP: $msg (SNAKESIM_ALLOW_MISSING_PACKAGES=1)"; exit 77; }
  echo "FAIL: $msg (SNAKESIM_ALLOW_MISSING_PACKAGES=1 skips instead)"
  exit 1
fi
cd "$src" || exit 1
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
log=$tmp/log
config=mkdocs.yml
# The runs of a local `snakesim reproduce --out docs/reproduction` (docs/reproduction/runs/, not committed,
# hundreds of MB of traces) stay out of the site: the site is built from a copy of docs/ without them.
if [[ -d docs/reproduction/runs ]]; then
  tar -C "$src" --exclude=docs/reproduction/runs -cf - docs mkdocs.yml CHANGELOG.md | tar -C "$tmp" -xf -
  config=$tmp/mkdocs.yml
fi
if ! mkdocs build --strict --clean -f "$config" -d "$site" > "$log" 2>&1; then
  cat "$log"
  echo "FAIL: mkdocs build --strict (the warnings above)"
  exit 1
fi
cat "$log"
# Every page of the nav was built (a page mkdocs skips silently would not be caught above).
for p in index getting-started window command-line python python-api file-formats failures reproduction cluster \
  performance contributing; do
  [[ -f $site/$p/index.html || ( $p == index && -f $site/index.html ) ]] || { echo "FAIL: $site has no page $p"; exit 1; }
done
echo "docs site: $(find "$site" -name '*.html' | wc -l) pages in $site"
