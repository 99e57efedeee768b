#!/usr/bin/env bash
# End to end in a real window (a private Xvfb through xvfb-run -a, or $DISPLAY), issue 25's live session:
#   1. a session at 20x with a small record cap (--record-cap 6): the record is in $XDG_CACHE_HOME/snakesim,
#      du agrees with the state dump, and the cap dropped its oldest segment; without keyframes
#      (--keyframe-period 0) G resimulates from t = 0 in the background: the window keeps drawing (the
#      progress shows for many frames), the resume's own work never takes more than 50 ms of a frame and
#      no frame of the resume is longer than 200 ms; the resumed run is at the step shown;
#   2. every quick key press counts: three Left 12 ms apart move the instant shown 0.3 s, two [ quarter
#      the speed;
#   3. Ctrl+Q with over a minute not exported asks (the window stays), Q quits; SIGTERM exports the session
#      (sigterm-*/ in the export folder) and ends.
# The one-hour session at 20x of the issue is this one with the same per-step costs, scaled down (a 6 MB cap
# instead of 1 GB, a minute instead of an hour): the record's size per simulated hour is the bench's
# record_mb_per_sim_hour, the resume from 1 s back with keyframes its resume_ms_after_1h.
# Usage: e2e_window_live.sh SNAKESIM [WORKDIR]
set -euo pipefail
BIN=$(realpath "$1")
LIB=$(dirname "$(realpath "$0")")/e2e_window_lib.sh
WORK=${2:-$(mktemp -d)}
if [ -z "${DISPLAY:-}" ]; then
  exec timeout 280 xvfb-run -a -s "-screen 0 1600x1000x24" "$0" "$BIN" "$WORK"
fi
rm -rf "$WORK" && mkdir -p "$WORK" && cd "$WORK"
export XDG_CONFIG_HOME="$WORK/config" XDG_DATA_HOME="$WORK/data" XDG_CACHE_HOME="$WORK/cache"
STATE="$WORK/state.txt"
E2E_NAME=e2e_window_live
# shellcheck source=tests/e2e_window_lib.sh
source "$LIB"
gt() { awk -v a="$1" -v b="$2" 'BEGIN { exit !(a > b) }'; }
near() { awk -v a="$1" -v b="$2" -v e="$3" 'BEGIN { d = a - b; if (d < 0) d = -d; exit !(d <= e) }'; }

# 1. The record under its cap, and a resume that never blocks a frame.
"$BIN" gui --dump-state "$STATE" --quit-after 200 --width 1280 --height 800 --record-cap 6 \
  --keyframe-period 0 > "$WORK/gui.txt" 2>&1 &
PID=$!
trap 'kill $PID 2>/dev/null || true' EXIT
wait_for 30 '[ -f "$STATE" ] && gt "$(get t)" 0.5' "the run to start"
WID=$(xdotool search --sync --limit 1 --name '^snakesim' | head -1)
[ -n "$WID" ] || fail "no snakesim window"
xdotool mousemove --window "$WID" 500 300
sleep 0.2
for _ in 1 2 3 4 5; do xdotool key bracketright; sleep 0.1; done  # 1x -> 20x (capped)
wait_for 5 '[ "$(get speed)" = 20 ]' "] to reach 20x"
# 8192 rows a segment, one row every 10 ms: the cap (6 MB, one segment of 5.4 MB) drops the first at 164 s.
wait_for 150 '[ "$(get record_first_row)" = 8192 ]' "the cap to drop the record's oldest segment"
DIR=$(get record_dir)
case "$DIR" in "$XDG_CACHE_HOME"/snakesim/record-*) ;; *) fail "the record is in $DIR, not in $XDG_CACHE_HOME/snakesim" ;; esac
DU=$(du -sb "$DIR" | awk '{ print $1 / 1e6 }')
near "$DU" "$(get record_mb)" 0.7 || fail "du says $DU MB, the dump $(get record_mb) MB"
gt 6.01 "$(get record_mb)" || fail "the record ($(get record_mb) MB) is over its 6 MB cap"
xdotool key space
wait_for 5 '[ "$(get playing)" = 0 ]' "Space to pause"
T_PAUSED=$(get t)
xdotool key Left
wait_for 10 '[ "$(get timeline_row)" != -1 ]' "Left to scrub back"
J=$(get timeline_row)
xdotool key g
wait_for 10 '[ "$(get resuming)" = 1 ]' "G to start the resume"
wait_for 120 '[ "$(get resuming)" = 0 ]' "the resume to finish"
FRAMES=$(get resume_frames)
MAXMS=$(get resume_frame_ms_max)
BLOCKMS=$(get resume_block_ms_max)
[ "$FRAMES" -ge 10 ] || fail "only $FRAMES frames were drawn during the resume (the window froze?)"
# What the resume blocks of a frame (starting, polling, taking its result) stays under 50 ms. The whole frame
# also draws, on llvmpipe, which shares the two cores with the resume's thread (40 ms a frame at 20x without
# a resume on this 2-core machine, up to 100 ms measured during one while two builds ran): it is held to
# 200 ms, so that a busy machine does not fail the test, and printed.
gt 50 "$BLOCKMS" || fail "the resume blocked a frame for $BLOCKMS ms (> 50 ms)"
gt 200 "$MAXMS" || fail "the longest frame of the resume took $MAXMS ms (> 200 ms)"
grep -q "^message resumed from" "$STATE" || fail "no 'resumed from' message"
STEPS=$(get steps)
[ "$STEPS" = "$((J * 10))" ] || fail "resumed at step $STEPS, the row shown was $J (step $((J * 10)))"
echo "$E2E_NAME: record in $DIR, $(get record_mb) MB (du $DU MB) under the 6 MB cap from row 8192;" \
  "paused at t = $T_PAUSED, resumed from t = 0 to step $STEPS in $FRAMES frames, the longest $MAXMS ms (of it the resume's own work at most $BLOCKMS ms)"

# 2. Quick key presses: three Left 12 ms apart go back 0.3 s; two [ quarter the speed.
BEFORE=$(get t)
xdotool key --delay 12 Left Left Left
wait_for 10 'near "$(get shown_t)" "$(awk -v t="$BEFORE" "BEGIN { print t - 0.3 }")" 0.0105' \
  "three quick Left to show t = $BEFORE - 0.3 s (shown $(get shown_t))"
xdotool key --delay 12 bracketleft bracketleft
wait_for 10 '[ "$(get speed)" = 5 ]' "two quick [ to quarter 20x (speed $(get speed))"
echo "$E2E_NAME: three quick Left moved the instant shown to $(get shown_t) (from $BEFORE); two [ gave $(get speed)x"

# 3. Quitting: Ctrl+Q asks (more than a minute not exported), Q quits.
gt "$(get unsaved_s)" 60 || fail "only $(get unsaved_s) s unsaved"
xdotool key ctrl+q
sleep 1.5
kill -0 "$PID" 2>/dev/null || fail "Ctrl+Q quit a session of $(get t) s without asking"
xdotool key q
wait_for 10 '! kill -0 $PID 2>/dev/null' "Q in the dialog to quit"
wait "$PID" || true
[ ! -d "$DIR" ] || fail "the record's folder $DIR is still there after quitting"
# SIGTERM: the session is exported and the window ends.
rm -f "$STATE"
"$BIN" gui --dump-state "$STATE" --quit-after 120 --width 800 --height 500 > "$WORK/gui2.txt" 2>&1 &
PID=$!
wait_for 30 '[ -f "$STATE" ] && gt "$(get t)" 0.2' "the second run to start"
WID=$(xdotool search --sync --limit 1 --name '^snakesim' | head -1)
xdotool mousemove --window "$WID" 400 300
sleep 0.2
for _ in 1 2 3 4 5; do xdotool key bracketright; sleep 0.1; done
wait_for 60 'gt "$(get t)" 65' "the second run to pass 65 s"
kill -TERM "$PID"
wait_for 20 '! kill -0 $PID 2>/dev/null' "SIGTERM to end the window"
wait "$PID" || true
OUT=$(ls -d "$XDG_DATA_HOME"/snakesim/sigterm-* 2>/dev/null | head -1)
[ -n "$OUT" ] && [ -s "$OUT/trace.csv" ] && [ -s "$OUT/metrics.json" ] && [ -s "$OUT/scenario.json" ] ||
  fail "SIGTERM left no export in $XDG_DATA_HOME/snakesim ($(cat "$WORK/gui2.txt"))"
grep -q "SIGTERM: exported" "$WORK/gui2.txt" || fail "no SIGTERM message: $(cat "$WORK/gui2.txt")"
echo "$E2E_NAME: Ctrl+Q asked, Q quit; SIGTERM exported $OUT"
