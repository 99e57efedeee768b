#!/usr/bin/env bash
# Regenerates the pictures of the README and docs/window.md in docs/img/ with the headless renderer (OSMesa: no display
# needed), through the same commands a user has:
#   app.png      snakesim render: the default scenario at t = 30 s, all panels
#   case2.png    snakesim render: Case 2 (right turn, joint 5 free from t = 0) at t = 70 s, after the turn
#   session.png  snakesim script tests/scripts/readme_session.txt: steered left, joint 4 clicked, friction on
#   world.png    snakesim script tests/scripts/readme_world.txt: the peg field, link 6 dragged (issue 14)
#   figure.png   snakesim plot: the paper's panels of a case1_right_turn run (snakesim run)
#   click_fail.gif  snakesim script tests/scripts/readme_click_fail.txt --video: joint 5 failed by a click,
#                the MP4 made into a GIF by ffmpeg (palettegen + paletteuse, 8 fps, 560 px wide, ≤ 2 MB)
# Usage: scripts/readme_pictures.sh [SNAKESIM]   (default: build/app/snakesim, built if missing)
set -euo pipefail
cd "$(dirname "$0")/.."
BIN=${1:-build/app/snakesim}
if [ ! -x "$BIN" ]; then
  bash scripts/build.sh
  BIN=build/app/snakesim
fi
OUT=docs/img
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
mkdir -p "$OUT"

"$BIN" render default --at 30 --panels all --out "$OUT/app.png"
"$BIN" render case2_right_turn --at 70 --panels all --open steering,joints --out "$OUT/case2.png"
"$BIN" script tests/scripts/readme_session.txt --headless --out "$TMP/session" > /dev/null
cp "$TMP/session/session.png" "$OUT/session.png"
"$BIN" script tests/scripts/readme_world.txt --headless --out "$TMP/world" > /dev/null
cp "$TMP/world/world.png" "$OUT/world.png"
"$BIN" run case1_right_turn --out "$TMP/case1" > /dev/null
"$BIN" plot "$TMP/case1/trace.csv" --size 1400x1000 --title "case1_right_turn (Box2D plant, EKF, seed 1)" \
  --out "$OUT/figure.png"

# The animated GIF: the script's frames as an MP4 (30 fps), then a two-pass palette GIF.
"$BIN" script tests/scripts/readme_click_fail.txt --size 960x600 --video "$TMP/click_fail.mp4" > /dev/null
GIF_FILTER="fps=8,scale=560:-1:flags=lanczos"
ffmpeg -v error -y -i "$TMP/click_fail.mp4" -vf "$GIF_FILTER,palettegen=max_colors=64:stats_mode=diff" "$TMP/palette.png"
ffmpeg -v error -y -i "$TMP/click_fail.mp4" -i "$TMP/palette.png" \
  -lavfi "$GIF_FILTER [x]; [x][1:v] paletteuse=dither=bayer:bayer_scale=5:diff_mode=rectangle" "$OUT/click_fail.gif"
size=$(stat -c %s "$OUT/click_fail.gif")
[ "$size" -le 2000000 ] || { echo "click_fail.gif is $size bytes (> 2 MB)" >&2; exit 1; }

for f in "$OUT"/*.png "$OUT"/*.gif; do
  echo "$f: $(($(stat -c %s "$f") / 1024)) KB"
done
