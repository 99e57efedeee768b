#!/usr/bin/env bash
# `snakesim reproduce --quick` end to end: every section of the report is there, every paper scenario has
# its row and figure, each figure is a real picture (many colours), and the CSVs have one row per run.
# Usage: e2e_reproduce.sh SNAKESIM SOURCE_DIR [WORKDIR]
set -euo pipefail
BIN=$(realpath "$1")
SRC=$(realpath "$2")
WORK=${3:-$(mktemp -d)}
rm -rf "$WORK"
fail() { echo "e2e_reproduce: FAIL: $*"; exit 1; }
timeout 300 "$BIN" reproduce --quick --out "$WORK" --jobs 2 > "$WORK.stdout"
R="$WORK/report.md"
[ -f "$R" ] || fail "no report.md"
for section in "## Summary" "## Case by case" "## Seed spread" "## Initial shape" "## Fig. 3" "## Fig. 11" \
               "## Section VI" "## Table I's literal J = 0.22" "## All runs" "Quick mode"; do
  grep -qF "$section" "$R" || fail "report.md lacks '$section'"
done
grep -q "reproduces the paper's numbers more closely" "$R" || fail "no verdict on J"
for f in "$SRC"/assets/scenarios/paper/*.json; do
  name=$(basename "$f" .json)
  grep -q "^### $name\$" "$R" || fail "report.md has no section for $name"
  grep -q "^| $name | " "$WORK/summary.md" || fail "summary.md has no row for $name"
  png="$WORK/fig/$name.png"
  [ -f "$png" ] || fail "no figure $png"
  grep -qF "(fig/$name.png)" "$R" || fail "report.md does not show fig/$name.png"
done
for png in "$WORK"/fig/*.png; do
  colours=$(identify -format '%k' "$png")
  [ "$colours" -ge 50 ] || fail "$png has only $colours colours (blank?)"
done
[ "$(ls "$WORK"/fig/fig{3,11,14}_*.png | wc -l)" -eq 3 ] || fail "Fig. 3, 11 or 14 missing"
# The quick sweep has three values; table.csv one row per scenario and plant (+ the two J = 0.22 runs).
[ "$(($(wc -l < "$WORK/sweep.csv") - 1))" -eq 3 ] || fail "sweep.csv should have 3 rows"
scenarios=$(ls "$SRC"/assets/scenarios/paper/*.json | wc -l)
rows=$(($(wc -l < "$WORK/table.csv") - 1))
# Every scenario on both plants but the servo one (Box2D only), plus the two J = 0.22 runs.
expected=$((2 * scenarios - 1 + 2))
[ "$rows" -eq "$expected" ] || fail "table.csv has $rows rows, expected $expected"
grep -q "^section6_physics_engine,box2d," "$WORK/table.csv" || fail "Section VI not run on box2d"
! grep -q "^section6_physics_engine,model," "$WORK/table.csv" || fail "servo scenario run on the model plant"
grep -q ",1,[0-9.]*$" "$WORK/table.csv" && fail "a run diverged: $(grep ',1,[0-9.]*$' "$WORK/table.csv")"
echo "e2e_reproduce: PASS ($(grep -c . "$WORK/table.csv") table lines, $(ls "$WORK"/fig | wc -l) figures)"
