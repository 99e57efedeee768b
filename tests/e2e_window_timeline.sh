#!/usr/bin/env bash
# End to end in a real window (a private Xvfb through xvfb-run -a, or $DISPLAY), the timeline of issue 13:
#   1. a live run paused with Space, scrubbed back with Left (0.1 s a press), then G ("resume from here"):
#      the run is at the row shown (steps = 10 × timeline_row: the record keeps a row every 10 ms of the
#      1 kHz run, docs/live_sessions.md), and its head is the one a headless
#      `snakesim run` of the same scenario has at that step (trace.csv row k) to 1e-9 m: the resimulation of
#      the recorded inputs is the headless run;
#   2. `snakesim replay DIR` opens an exported trace: the record has its rows, Right moves the instant shown,
#      and the head shown is the trace's at that row;
#   3. V records the window: a second V writes a timestamped MP4 into $XDG_DATA_HOME/snakesim whose frame
#      count (ffprobe) is the one the log gives, and whose duration is the simulated span it shows (1x).
# Usage: e2e_window_timeline.sh SNAKESIM [WORKDIR]
set -euo pipefail
BIN=$(realpath "$1")
LIB=$(dirname "$(realpath "$0")")/e2e_window_lib.sh
WORK=${2:-$(mktemp -d)}
if [ -z "${DISPLAY:-}" ]; then
  exec timeout 170 xvfb-run -a -s "-screen 0 1600x1000x24" "$0" "$BIN" "$WORK"
fi
rm -rf "$WORK" && mkdir -p "$WORK" && cd "$WORK"
export XDG_CONFIG_HOME="$WORK/config" XDG_DATA_HOME="$WORK/data"
STATE="$WORK/state.txt"
E2E_NAME=e2e_window_timeline
# shellcheck source=tests/e2e_window_lib.sh
source "$LIB"
gt() { awk -v a="$1" -v b="$2" 'BEGIN { exit !(a > b) }'; }
# row_of FILE K: the trace.csv data row K (0-based) as "x_h y_h theta_1".
row_of() { awk -F, -v k="$2" 'NR == k + 2 { printf "%.9f %.9f %.9f\n", $2, $3, $4; exit }' "$1"; }
# close A B: the two "x y θ" triples agree to 2e-9.
close() {
  awk -v a="$1" -v b="$2" 'BEGIN { split(a, p, " "); split(b, q, " ");
    for (i = 1; i <= 3; ++i) { d = p[i] - q[i]; if (d < 0) d = -d; if (d > 2e-9 || p[i] == "") exit 1 } }'
}

# 1. Scrub back and resume.
"$BIN" gui --dump-state "$STATE" --quit-after 120 --width 1280 --height 800 > "$WORK/gui.txt" 2>&1 &
PID=$!
trap 'kill $PID 2>/dev/null || true' EXIT
wait_for 30 '[ -f "$STATE" ] && gt "$(get t)" 2.0' "the run to reach t = 2 s"
WID=$(xdotool search --sync --limit 1 --name '^snakesim' | head -1)
[ -n "$WID" ] || fail "no snakesim window"
xdotool mousemove --window "$WID" 400 300
sleep 0.2
xdotool key space
wait_for 5 '[ "$(get playing)" = 0 ]' "Space to pause"
T_PAUSED=$(get t)
# One press a frame at least (ImGui 1.86 has no input queue): each waits for the instant shown to move.
press() {
  local before
  before=$(get shown_t)
  xdotool key "$1"
  wait_for 10 '[ "$(get shown_t)" != "$before" ]' "$1 to move the instant shown from $before"
}
for _ in 1 2 3 4 5 6 7 8; do press Left; done
[ "$(get timeline_row)" != -1 ] || fail "Left did not scrub back"
gt "$T_PAUSED" "$(awk -v t="$(get shown_t)" 'BEGIN { print t + 0.7 }')" || fail "8 x Left did not go back ~0.8 s"
J=$(get timeline_row)
K=$((J * 10))
SHOWN_T=$(get shown_t)
xdotool key g
wait_for 60 '[ "$(get steps)" = "$K" ] && [ "$(get timeline_row)" = -1 ]' "G to resume from row $J (step $K)"
grep -q "resumed from" "$STATE" || fail "no 'resumed from' message"
HEAD=$(get head_exact)
xdotool key ctrl+q
wait_for 10 '! kill -0 $PID 2>/dev/null' "Ctrl+Q to quit" || true
wait "$PID" || true
# The headless run of the same inputs (the default scenario, nothing steered).
"$BIN" run default --duration 3 --out "$WORK/headless" > "$WORK/run.txt" 2>&1 || fail "snakesim run failed: $(cat "$WORK/run.txt")"
WANT=$(row_of "$WORK/headless/trace.csv" "$K")
close "$HEAD" "$WANT" || fail "resumed head ($HEAD) is not the headless run's at step $K ($WANT)"
echo "$E2E_NAME: paused at t = $T_PAUSED, scrubbed to t = $SHOWN_T (row $K), resumed: head $HEAD = headless"

# 2. Replay an exported trace.
"$BIN" run default --duration 4 --out "$WORK/rec" > "$WORK/run2.txt" 2>&1 || fail "run for the replay failed"
rm -f "$STATE"
"$BIN" replay "$WORK/rec" --paused --dump-state "$STATE" --quit-after 60 > "$WORK/replay.txt" 2>&1 &
PID=$!
wait_for 30 '[ -f "$STATE" ] && [ "$(get rows)" = 4000 ] && [ "$(get timeline_row)" = 0 ]' "replay to load 4000 rows"
WID=$(xdotool search --sync --limit 1 --name '^snakesim' | head -1)
xdotool mousemove --window "$WID" 400 300
sleep 0.2
for _ in 1 2 3; do press Right; done
wait_for 5 'R=$(get timeline_row); [ "$R" -ge 299 ] && [ "$R" -le 301 ]' "3 x Right to show t = 0.3 s"
R=$(get timeline_row)
WANT=$(row_of "$WORK/rec/trace.csv" "$R")
close "$(get shown_head)" "$WANT" || fail "replay shows head $(get shown_head), the trace has $WANT at row $R"
xdotool key space
wait_for 10 'gt "$(get shown_t)" 1.0' "Space to play the replay"
xdotool key ctrl+q
wait_for 10 '! kill -0 $PID 2>/dev/null' "Ctrl+Q to quit the replay"
echo "$E2E_NAME: replay opened $WORK/rec (4000 rows), row $R shows the trace's head; playing moves on"

# 3. V twice: a video of the window in the export folder.
rm -f "$STATE"
"$BIN" gui --dump-state "$STATE" --quit-after 60 --width 640 --height 400 > "$WORK/gui3.txt" 2>&1 &
PID=$!
wait_for 30 '[ -f "$STATE" ] && gt "$(get t)" 0.3' "the run to start"
WID=$(xdotool search --sync --limit 1 --name '^snakesim' | head -1)
xdotool mousemove --window "$WID" 300 200
sleep 0.2
xdotool key v
wait_for 10 'grep -q "^message recording " "$STATE"' "V to start recording"
sleep 1.5
xdotool key v
wait_for 20 'grep -q "^message video: .* MB, " "$STATE"' "V to stop recording (and ffmpeg to finish)"
LINE=$(grep "^message video: .* MB, " "$STATE" | tail -1)
MP4=$(echo "$LINE" | awk '{ print $3 }')
N=$(echo "$LINE" | sed -E 's/.* ([0-9]+) frames = .*/\1/')
SPAN=$(echo "$LINE" | sed -E 's/.*: ([0-9.]+) s of simulated time.*/\1/')
case "$MP4" in "$XDG_DATA_HOME"/snakesim/snakesim-*.mp4) ;; *) fail "video at $MP4, not in $XDG_DATA_HOME/snakesim" ;; esac
[ -f "$MP4" ] || fail "no $MP4"
GOT=$(ffprobe -v error -count_frames -select_streams v:0 -show_entries stream=nb_read_frames -of csv=p=0 "$MP4")
[ "$GOT" = "$N" ] && [ "$N" -gt 0 ] || fail "$MP4 has $GOT frames, the log says $N"
# The video's duration is the simulated span it shows at 1x (frames at 30 fps from the simulation's time).
DUR=$(ffprobe -v error -show_entries format=duration -of csv=p=0 "$MP4")
awk -v d="$DUR" -v s="$SPAN" 'BEGIN { e = d - s; if (e < 0) e = -e; exit !(e <= 0.07 && s > 0.3) }' ||
  fail "$MP4 lasts $DUR s for $SPAN s of simulated time at 1x"
xdotool key ctrl+q
wait_for 10 '! kill -0 $PID 2>/dev/null' "Ctrl+Q to quit"
echo "$E2E_NAME: V, V wrote $MP4 ($N frames, $DUR s for $SPAN s simulated)"
