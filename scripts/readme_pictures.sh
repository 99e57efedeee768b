#!/usr/bin/env bash
# Regenerates the README's pictures in screenshots/readme/ with the headless renderer (OSMesa: no display
# needed), through the same commands a user has:
#   app.png      snakesim render: the default scenario at t = 30 s, all panels
#   case2.png    snakesim render: Case 2 (right turn, joint 5 free from t = 0) at t = 70 s, after the turn
#   session.png  snakesim script tests/scripts/readme_session.txt: steered left, joint 4 clicked, friction on
#   figure.png   snakesim plot: the paper's panels of a case1_right_turn run (snakesim run)
# Usage: scripts/readme_pictures.sh [SNAKESIM]   (default: build/app/snakesim, built if missing)
set -euo pipefail
cd "$(dirname "$0")/.."
BIN=${1:-build/app/snakesim}
if [ ! -x "$BIN" ]; then
  bash scripts/build.sh
  BIN=build/app/snakesim
fi
OUT=screenshots/readme
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
mkdir -p "$OUT"

"$BIN" render default --at 30 --panels all --out "$OUT/app.png"
"$BIN" render case2_right_turn --at 70 --panels all --open steering,joints --out "$OUT/case2.png"
"$BIN" script tests/scripts/readme_session.txt --headless --out "$TMP/session" > /dev/null
cp "$TMP/session/session.png" "$OUT/session.png"
"$BIN" run case1_right_turn --out "$TMP/case1" > /dev/null
"$BIN" plot "$TMP/case1/trace.csv" --size 1400x1000 --title "case1_right_turn (Box2D plant, EKF, seed 1)" \
  --out "$OUT/figure.png"

for f in "$OUT"/*.png; do
  echo "$f: $(($(stat -c %s "$f") / 1024)) KB"
done
