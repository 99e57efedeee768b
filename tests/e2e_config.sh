#!/usr/bin/env bash
# End to end, the per-user settings on a HiDPI screen (X server at 192 dpi: GLFW's content scale 2):
#   1. `snakesim gui --width 640 --height 400` opens a window of 1280×800 pixels with the UI at scale 2;
#      the Controls panel is dragged by its title bar (xdotool); Ctrl+Q quits.
#   2. window.ini holds the unscaled 640×400, imgui.ini the moved panel, both in $XDG_CONFIG_HOME/snakesim;
#      no imgui.ini appears in the working directory.
#   3. `snakesim gui` again, with no size: the same 1280×800 window (not 2560×1600) and the panel where it
#      was left.
# Usage: e2e_config.sh SNAKESIM [WORKDIR]
set -euo pipefail
BIN=$(realpath "$1")
LIB=$(dirname "$(realpath "$0")")/e2e_window_lib.sh
WORK=${2:-$(mktemp -d)}
if [ -z "${E2E_CONFIG_XVFB:-}" ]; then
  # A private server that keeps its root properties between clients (-noreset), at 192 dpi.
  export E2E_CONFIG_XVFB=1
  exec timeout 110 xvfb-run -a -s "-screen 0 1920x1200x24 -noreset" "$0" "$BIN" "$WORK"
fi
rm -rf "$WORK" && mkdir -p "$WORK" && cd "$WORK"
export XDG_CONFIG_HOME="$WORK/config"
CFG="$XDG_CONFIG_HOME/snakesim"
xprop -root -format RESOURCE_MANAGER 8s -set RESOURCE_MANAGER "Xft.dpi: 192"

E2E_NAME=e2e_config
# shellcheck source=tests/e2e_window_lib.sh
source "$LIB"
quit() {
  xdotool key ctrl+q
  for _ in $(seq 80); do kill -0 "$PID" 2>/dev/null || break; sleep 0.1; done
  kill -0 "$PID" 2>/dev/null && fail "Ctrl+Q did not quit"
  wait "$PID" || fail "snakesim exited with status $?"
}
geometry() { xdotool getwindowgeometry "$1" | awk '/Geometry/ { print $2 }'; }

# 1. First start, asked for 640×400 at scale 2.
STATE="$WORK/state1.txt"
"$BIN" gui --dump-state "$STATE" --paused --quit-after 60 --width 640 --height 400 > "$WORK/stdout1.txt" 2>&1 &
PID=$!
trap 'kill $PID 2>/dev/null || true' EXIT
wait_for 20 '[ -n "$(get controls_rect)" ] && [ "$(get controls_rect | cut -d" " -f3)" != 0 ]' "the first frames"
[ "$(get content_scale)" = 2.000 ] || fail "content scale $(get content_scale), expected 2 at 192 dpi"
WID=$(xdotool search --sync --limit 1 --name '^snakesim' | head -1)
[ "$(geometry "$WID")" = 1280x800 ] || fail "window $(geometry "$WID"), expected 1280x800 (640x400 at scale 2)"
[ "$(get display)" = "1280 800" ] || fail "display $(get display)"
read -r CX CY CW _ < <(get controls_rect)
# Drag the panel's title bar (its top 20 px at scale 2) 200 px left and 60 px down.
GX=$((CX + CW / 2)) GY=$((CY + 12))
xdotool mousemove --window "$WID" "$GX" "$GY"
sleep 0.3
xdotool mousedown 1
for k in 1 2 3 4 5; do
  xdotool mousemove --window "$WID" $((GX - 40 * k)) $((GY + 12 * k))
  sleep 0.1
done
# Where the panel lands depends on the frame that saw the press (ImGui 1.86 reads the cursor when it sees
# the button, so a press and a motion in one batch of events start the move late): what is checked is that
# it moved, and that it comes back wherever it was left.
wait_for 10 '[ "$(get controls_rect | cut -d" " -f1)" -lt $((CX - 100)) ]' "the Controls panel to move left (was $CX $CY)"
sleep 0.3
xdotool mouseup 1
sleep 0.3
quit
trap - EXIT
read -r EX EY _ < <(get controls_rect)  # the dump written at exit: where the panel was left

# 2. What was saved, and where.
[ "$(cat "$CFG/window.ini" | tr '\n' ' ')" = "width 640 height 400 " ] ||
  fail "window.ini: $(tr '\n' ' ' < "$CFG/window.ini") (expected the unscaled 640x400)"
[ -f "$CFG/imgui.ini" ] || fail "no imgui.ini in $CFG"
grep -A2 '^\[Window\]\[Controls\]' "$CFG/imgui.ini" | grep -q "^Pos=$EX,$EY\$" ||
  fail "imgui.ini does not hold the moved panel: $(grep -A2 Controls "$CFG/imgui.ini" | tr '\n' ' ')"
[ ! -e "$WORK/imgui.ini" ] || fail "imgui.ini written to the working directory"

# 3. Second start with no size: the saved size and layout.
STATE="$WORK/state2.txt"
"$BIN" gui --dump-state "$STATE" --paused --quit-after 60 > "$WORK/stdout2.txt" 2>&1 &
PID=$!
trap 'kill $PID 2>/dev/null || true' EXIT
wait_for 20 '[ -n "$(get controls_rect)" ] && [ "$(get controls_rect | cut -d" " -f3)" != 0 ]' "the first frames"
WID=$(xdotool search --sync --limit 1 --name '^snakesim' | head -1)
[ "$(geometry "$WID")" = 1280x800 ] || fail "second start: window $(geometry "$WID"), expected the saved 1280x800"
[ "$(get controls_rect | cut -d' ' -f1-2)" = "$EX $EY" ] ||
  fail "second start: Controls panel at $(get controls_rect), expected ($EX, $EY)"
quit
trap - EXIT
echo "e2e_config: PASS: 640x400 asked at scale 2 gave a 1280x800 window; window.ini 640x400; the Controls" \
     "panel moved to ($EX, $EY) and came back there; no imgui.ini in the working directory"
