#!/usr/bin/env bash
# End to end in a real window (X server: $DISPLAY, or a private Xvfb through xvfb-run -a):
#   start `snakesim gui`, let it run, pause with Space, hover joint 5 and click it (xdotool), resume,
#   steer left with A+W held, export with Ctrl+E, screenshot with F12 and with `import`, quit with Ctrl+Q;
#   then check from the app's state dump and export that joint 5 failed, the robot kept moving, the
#   reference turned left, and the screenshots are not blank (and show the failed joint's red).
# Usage: e2e_gui.sh SNAKESIM [WORKDIR]
set -euo pipefail
BIN=$(realpath "$1")
LIB=$(dirname "$(realpath "$0")")/e2e_window_lib.sh
WORK=${2:-$(mktemp -d)}
if [ -z "${DISPLAY:-}" ]; then
  exec timeout 90 xvfb-run -a -s "-screen 0 1280x800x24" "$0" "$BIN" "$WORK"
fi
rm -rf "$WORK" && mkdir -p "$WORK" && cd "$WORK"
export XDG_CONFIG_HOME="$WORK/config"  # a fresh layout, nothing from the user's
export XDG_DATA_HOME="$WORK/data"      # where Ctrl+E and F12 write (timestamped names)
OUT="$XDG_DATA_HOME/snakesim"
STATE="$WORK/state.txt"
JOINT=5

E2E_NAME=e2e_gui
# shellcheck source=tests/e2e_window_lib.sh
source "$LIB"
t_now() { get t; }
gt() { awk -v a="$1" -v b="$2" 'BEGIN { exit !(a > b) }'; }

"$BIN" gui --dump-state "$STATE" --quit-after 60 --width 1280 --height 800 > "$WORK/stdout.txt" 2>&1 &
PID=$!
trap 'kill $PID 2>/dev/null || true' EXIT

wait_for 20 '[ -f "$STATE" ] && gt "$(t_now)" 1.0' "the run to pass t = 1 s"
WID=$(xdotool search --sync --limit 1 --name '^snakesim' | head -1)
[ -n "$WID" ] || fail "no snakesim window"
# Keys go to the window under the pointer (no window manager: focus follows the pointer).
xdotool mousemove --window "$WID" 300 120
xdotool windowfocus "$WID" 2>/dev/null || true
sleep 0.2
xdotool key space
wait_for 5 '[ "$(get playing)" = 0 ]' "Space to pause"
sleep 0.3  # a few paused frames: the dump holds the joints' final positions
read -r X Y < <(awk -v k="$JOINT" '$1 == "joint" && $2 == k { printf "%d %d\n", $3 + 0.5, $4 + 0.5 }' "$STATE")
[ -n "${X:-}" ] || fail "no screen position for joint $JOINT"
xdotool mousemove --window "$WID" "$X" "$Y"
wait_for 5 '[ "$(get hovered_joint)" = $JOINT ]' "hovering joint $JOINT at ($X, $Y)"
xdotool click 1
wait_for 5 '[ "$(get failed | cut -d" " -f$JOINT)" = 1 ]' "the click to fail joint $JOINT"

# Resume, then steer: hold A (turn left) and W (faster) for a second.
xdotool mousemove --window "$WID" 300 120
xdotool key space
wait_for 5 '[ "$(get playing)" = 1 ]' "Space to resume"
T0=$(t_now)
read -r HX0 HY0 _ < <(get head)
read -r _ _ RTH0 < <(get reference)
xdotool keydown a keydown w
sleep 1.0
xdotool keyup a keyup w
wait_for 5 '[ "$(get reference_mode)" = operator ]' "the steering keys to take over as operator"
T_END=$(awk -v t="$T0" 'BEGIN { print t + 2.5 }')
wait_for 20 'gt "$(t_now)" "$T_END"' "2.5 s more of simulation"

read -r HX1 HY1 _ < <(get head)
read -r _ _ RTH1 < <(get reference)
[ "$(get failed | cut -d' ' -f$JOINT)" = 1 ] || fail "joint $JOINT is no longer failed"
[ "$(get diverged)" = 0 ] || fail "the run diverged"
MOVED=$(awk -v a="$HX0" -v b="$HY0" -v c="$HX1" -v d="$HY1" 'BEGIN { print sqrt((c-a)^2 + (d-b)^2) }')
gt "$MOVED" 0.01 || fail "the head moved only $MOVED m after joint $JOINT failed"
TURN=$(awk -v a="$RTH0" -v b="$RTH1" 'BEGIN { print b - a }')
gt "$TURN" 0.1 || fail "the reference heading changed by $TURN rad (expected a left turn)"

# Export, the app's screenshot, and one of the whole screen.
xdotool key ctrl+e
xdotool key F12
wait_for 10 'ls "$OUT"/session-*/metrics.json > /dev/null && ls "$OUT"/snakesim-*.png > /dev/null' \
  "the export and the F12 screenshot in $OUT"
import -window root "$WORK/screen.png"
xdotool key ctrl+q
for _ in $(seq 50); do kill -0 "$PID" 2>/dev/null || break; sleep 0.1; done
kill -0 "$PID" 2>/dev/null && fail "Ctrl+Q did not quit"
wait "$PID" || fail "snakesim exited with status $?"
trap - EXIT

# The export: the failed joint's column is 1 in the last row, and there is a row per control step.
EXPORT=$(ls -d "$OUT"/session-* | head -1)
COL=$(head -1 "$EXPORT"/trace.csv | tr ',' '\n' | grep -n "^failed_$JOINT\$" | cut -d: -f1)
[ -n "$COL" ] || fail "trace.csv has no failed_$JOINT column"
LAST=$(tail -1 "$EXPORT"/trace.csv | cut -d, -f"$COL")
[ "$LAST" = 1 ] || fail "failed_$JOINT = $LAST in the exported trace's last row"
grep -q '"control_steps"' "$EXPORT"/metrics.json || fail "metrics.json has no control_steps"

# Not blank, and the failed joint's red is on screen (pixels within 12 % of rgb(235, 50, 50)).
red_pixels() {
  convert "$1" -alpha off -fuzz 12% -fill black +opaque 'rgb(235,50,50)' -fill white -opaque 'rgb(235,50,50)' \
    -colorspace Gray -format '%[fx:round(mean*w*h)]' info:
}
for png in "$WORK/screen.png" "$OUT"/snakesim-*.png; do
  SD=$(convert "$png" -colorspace Gray -format '%[fx:standard_deviation]' info:)
  RED=$(red_pixels "$png")
  echo "e2e_gui: $png: grey standard deviation $SD, $RED failed-red pixels"
  gt "$SD" 0.03 || fail "$png looks blank (grey standard deviation $SD)"
  gt "$RED" 40 || fail "$png shows no failed (red) joint: $RED red pixels"
done
echo "e2e_gui: PASS: joint $JOINT failed by a click, head moved $MOVED m after it, reference turned $TURN rad;" \
     "frame $(get frame_ms) ms (ui $(get ui_ms) ms, present $(get present_ms) ms, sim $(get sim_ms) ms)"
