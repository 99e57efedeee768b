#!/usr/bin/env bash
# End to end in a real window (a private Xvfb through xvfb-run -a, or $DISPLAY), the keys, layout and exports
# of issue 13:
#   1. Tab hides the control panel and Space still pauses (Tab never moves the keyboard into a field);
#   2. resized to 800x500 and to 1600x1000 (xdotool windowsize), every panel stays inside the window and the
#      docked control panel keeps to the right edge (read from the state dump);
#   3. the control panel dragged away by its title bar comes back to its default place with L (Reset layout);
#   4. Ctrl+E twice writes two folders, at the absolute paths the log prints, under $XDG_DATA_HOME/snakesim.
# Usage: e2e_window_ux.sh SNAKESIM [WORKDIR]
set -euo pipefail
BIN=$(realpath "$1")
LIB=$(dirname "$(realpath "$0")")/e2e_window_lib.sh
WORK=${2:-$(mktemp -d)}
if [ -z "${DISPLAY:-}" ]; then
  exec timeout 110 xvfb-run -a -s "-screen 0 1920x1200x24" "$0" "$BIN" "$WORK"
fi
rm -rf "$WORK" && mkdir -p "$WORK" && cd "$WORK"
export XDG_CONFIG_HOME="$WORK/config"  # a fresh layout
export XDG_DATA_HOME="$WORK/data"      # where Ctrl+E and F12 write
STATE="$WORK/state.txt"

E2E_NAME=e2e_window_ux
# shellcheck source=tests/e2e_window_lib.sh
source "$LIB"
gt() { awk -v a="$1" -v b="$2" 'BEGIN { exit !(a > b) }'; }
# inside NAME: the panel NAME_rect (x y w h) lies within the display (1 px of slack).
inside() {
  local r d
  r=$(get "$1_rect")
  d=$(get display)
  awk -v r="$r" -v d="$d" 'BEGIN { split(r, a, " "); split(d, b, " ");
    exit !(a[3] > 0 && a[4] > 0 && a[1] >= -1 && a[2] >= -1 && a[1] + a[3] <= b[1] + 1 && a[2] + a[4] <= b[2] + 1) }'
}
all_inside() { inside controls && inside plots && inside toolbar; }
# The control panel's right edge is the display's.
docked_right() {
  awk -v r="$(get controls_rect)" -v d="$(get display)" 'BEGIN { split(r, a, " "); split(d, b, " ");
    x = a[1] + a[3] - b[1]; exit !(x > -2 && x < 2) }'
}

"$BIN" gui --dump-state "$STATE" --quit-after 90 --width 1280 --height 800 > "$WORK/stdout.txt" 2>&1 &
PID=$!
trap 'kill $PID 2>/dev/null || true' EXIT
wait_for 20 '[ -f "$STATE" ] && gt "$(get t)" 0.3' "the run to start"
WID=$(xdotool search --sync --limit 1 --name '^snakesim' | head -1)
[ -n "$WID" ] || fail "no snakesim window"
xdotool mousemove --window "$WID" 300 200  # focus follows the pointer (no window manager)
sleep 0.2

# 1. Tab, then Space: paused; Tab shows the panel again and Space resumes.
xdotool key Tab
wait_for 5 '[ "$(get controls_rect | cut -d" " -f3)" = 0 ]' "Tab to hide the control panel"
xdotool key space
wait_for 5 '[ "$(get playing)" = 0 ]' "Space to pause after Tab"
xdotool key Tab
wait_for 5 '[ "$(get controls_rect | cut -d" " -f3)" != 0 ]' "Tab to show the control panel again"
xdotool key space
wait_for 5 '[ "$(get playing)" = 1 ]' "Space to resume after a second Tab"
# (Two Tabs within one frame are one press to ImGui 1.86, which has no input queue: a frame between them.)
xdotool key Tab
wait_for 5 '[ "$(get controls_rect | cut -d" " -f3)" = 0 ]' "Tab to hide the control panel again"
xdotool key Tab space
wait_for 5 '[ "$(get controls_rect | cut -d" " -f3)" != 0 ] && [ "$(get playing)" = 0 ]' \
  "Tab to show the panel and Space to pause in one go"

# 2. Resizes: every panel inside, the control panel docked to the right edge.
for size in "800 500" "1600 1000" "800 500" "1280 800"; do
  read -r W H <<< "$size"
  xdotool windowsize "$WID" "$W" "$H"
  wait_for 10 '[ "$(get display)" = "$W $H" ]' "the window to become ${W}x$H"
  sleep 0.4  # a few frames at the new size
  all_inside || fail "at ${W}x$H a panel is outside the window: controls $(get controls_rect), plots" \
    "$(get plots_rect), toolbar $(get toolbar_rect)"
  docked_right || fail "at ${W}x$H the control panel left the right edge: $(get controls_rect)"
  echo "e2e_window_ux: ${W}x$H: controls $(get controls_rect), plots $(get plots_rect), toolbar $(get toolbar_rect)"
done
read -r DX DY DW DH < <(get controls_rect)

# 3. Drag the control panel 300 px left by its title bar, then L restores it.
GX=$((DX + DW / 2)) GY=$((DY + 8))
xdotool mousemove --window "$WID" "$GX" "$GY"
sleep 0.3
xdotool mousedown 1
for k in 1 2 3 4 5 6; do
  xdotool mousemove --window "$WID" $((GX - 50 * k)) "$GY"
  sleep 0.1
done
wait_for 10 '[ "$(get controls_rect | cut -d" " -f1)" -lt $((DX - 100)) ]' "the control panel to move left"
sleep 0.2
xdotool mouseup 1
sleep 0.3
MOVED=$(get controls_rect)
xdotool mousemove --window "$WID" 300 200
sleep 0.2
xdotool key l
wait_for 5 '[ "$(get controls_rect)" = "$DX $DY $DW $DH" ]' "L to restore the control panel (moved to $MOVED)"
all_inside || fail "after L a panel is outside the window"

# 4. Ctrl+E twice: two folders, absolute paths in the log.
xdotool key ctrl+e
sleep 0.3
xdotool key ctrl+e
wait_for 10 '[ "$(grep -c "^message exported " "$STATE")" -ge 2 ]' "two exports in the log"
mapfile -t DIRS < <(grep '^message exported ' "$STATE" | sed 's/^message exported \(.*\)\/ (trace.csv.*$/\1/')
[ "${#DIRS[@]}" = 2 ] || fail "expected 2 exports, got ${#DIRS[@]}: ${DIRS[*]}"
[ "${DIRS[0]}" != "${DIRS[1]}" ] || fail "both exports went to ${DIRS[0]}"
for d in "${DIRS[@]}"; do
  case "$d" in "$XDG_DATA_HOME"/snakesim/session-*) ;; *) fail "export to $d, not under $XDG_DATA_HOME/snakesim" ;; esac
  [ -s "$d/trace.csv" ] && [ -s "$d/metrics.json" ] || fail "no trace.csv + metrics.json in $d"
done
[ ! -e "$WORK/snakesim-session" ] || fail "an export went to the working directory"

xdotool key ctrl+q
for _ in $(seq 50); do kill -0 "$PID" 2>/dev/null || break; sleep 0.1; done
kill -0 "$PID" 2>/dev/null && fail "Ctrl+Q did not quit"
wait "$PID" || fail "snakesim exited with status $?"
trap - EXIT
echo "e2e_window_ux: PASS: Tab then Space paused; every panel inside at 800x500 and 1600x1000, controls docked;" \
     "L restored the dragged panel; Ctrl+E twice wrote ${DIRS[0]} and ${DIRS[1]}"
