# Shell functions shared by the window tests (e2e_gui.sh, e2e_config.sh), sourced after they set
#   E2E_NAME  the test's name, for messages
#   STATE     the app's --dump-state file (may not exist yet)
#   PID       the app's process id (before wait_for is called)
# fail MESSAGE: print it (and the last state dump) and exit 1.
fail() {
  echo "$E2E_NAME: FAIL: $*" >&2
  [ -f "${STATE:-/nonexistent}" ] && sed 's/^/  state: /' "$STATE" >&2
  exit 1
}
# get KEY: the value of KEY in the state dump ("" if absent).
get() { awk -v k="$1" '$1 == k { $1 = ""; sub(/^ /, ""); print; exit }' "$STATE" 2>/dev/null; }
# wait_for SECONDS 'shell condition' description: poll every 0.1 s; fail on timeout or if the app exited.
wait_for() {
  local deadline=$((SECONDS + $1))
  until eval "$2" 2>/dev/null; do
    [ $SECONDS -lt $deadline ] || fail "timed out after $1 s waiting for: $3"
    kill -0 "$PID" 2>/dev/null || fail "snakesim exited while waiting for: $3"
    sleep 0.1
  done
}
