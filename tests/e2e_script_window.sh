#!/usr/bin/env bash
# One drawing path, two contexts: the click-to-fail script replayed in a real GLFW window (Xvfb) must give
# the picture the headless OSMesa renderer gives (screenshots/script_click_fail.png), within the screenshot
# tests' tolerance (pixels differing by more than 24/255 in a channel: at most 0.5 %).
# Usage: e2e_script_window.sh SNAKESIM SOURCE_DIR [WORKDIR]
set -euo pipefail
BIN=$(realpath "$1")
SRC=$(realpath "$2")
WORK=${3:-$(mktemp -d)}
if [ -z "${DISPLAY:-}" ]; then
  exec timeout 60 xvfb-run -a -s "-screen 0 1280x800x24" "$0" "$BIN" "$SRC" "$WORK"
fi
rm -rf "$WORK" && mkdir -p "$WORK"
export XDG_CONFIG_HOME="$WORK/config"
timeout 40 "$BIN" script "$SRC/tests/scripts/click_fail.txt" --out "$WORK" --size 1280x800
REF="$SRC/screenshots/script_click_fail.png"
[ -f "$WORK/click_fail.png" ] || { echo "e2e_script_window: FAIL: no screenshot"; exit 1; }
# Pixels whose largest channel difference exceeds 24/255 (≈ 9.4 %).
DIFF=$(compare -metric AE -fuzz 9.4% "$REF" "$WORK/click_fail.png" "$WORK/diff.png" 2>&1 || true)
TOTAL=$((1280 * 800))
echo "e2e_script_window: $DIFF of $TOTAL pixels differ from the headless reference"
awk -v d="$DIFF" -v n="$TOTAL" 'BEGIN { exit !(d + 0 == d && d <= 0.005 * n) }' ||
  { echo "e2e_script_window: FAIL: the window's frame differs from the headless one (see $WORK/diff.png)"; exit 1; }
grep -q '^t,' "$WORK/trace.csv" || { echo "e2e_script_window: FAIL: no trace.csv"; exit 1; }
echo "e2e_script_window: PASS"
