# Shared helpers for the GUI end-to-end tests (sourced). Starts a private
# Xvfb on a free display; exits 77 (skip) when no X server can be started.
set -u
need() { command -v "$1" >/dev/null 2>&1 || { echo "SKIP: $1 not installed"; exit 77; }; }
need Xvfb
need xdotool
need python3

start_xvfb() {
  # -displayfd lets the server pick a free display (no race with other servers).
  local fifo
  fifo=$(mktemp -u)
  mkfifo "$fifo"
  # -noreset: a program started right after the last one quit must not meet a resetting server.
  Xvfb -displayfd 3 -screen 0 1600x900x24 -nolisten tcp -noreset 3>"$fifo" >/dev/null 2>&1 &
  XVFB_PID=$!
  local d=""
  read -r -t 10 d <"$fifo"
  rm -f "$fifo"
  if [ -z "$d" ] || ! kill -0 $XVFB_PID 2>/dev/null; then
    echo "SKIP: could not start an X server (Xvfb)"
    exit 77
  fi
  export DISPLAY=:$d
}

# A private work folder ($WORK) with its own HOME and XDG folders, so the
# program under test never reads or writes the user's settings or library;
# OUTDIR (screenshots) defaults to a folder inside it.
private_workdir() {
  WORK=$(mktemp -d)
  export HOME=$WORK/home XDG_CONFIG_HOME=$WORK/config XDG_STATE_HOME=$WORK/state
  mkdir -p "$HOME"
  [ -n "${OUTDIR:-}" ] || OUTDIR=$WORK/shots
  mkdir -p "$OUTDIR"
}

cleanup() {
  [ -n "${APP_PID:-}" ] && kill -9 $APP_PID 2>/dev/null
  [ -n "${XVFB_PID:-}" ] && kill $XVFB_PID 2>/dev/null
  [ -n "${WORK:-}" ] && rm -rf "$WORK"
}
trap cleanup EXIT

fail() { echo "FAIL: $*"; [ -f "${LOG:-/dev/null}" ] && { echo "--- program log"; cat "$LOG"; }; exit 1; }

# Waits until the program's window exists; sets WID.
wait_window() {
  for _ in $(seq 1 100); do
    WID=$(xdotool search --name '^motionsketch$' 2>/dev/null | head -1)
    [ -n "$WID" ] && { sleep 1.0; return 0; }
    kill -0 $APP_PID 2>/dev/null || fail "the program exited before its window appeared"
    sleep 0.1
  done
  fail "no motionsketch window after 10 s"
}

# Pixel statistics of a PNG: prints "width height stddev distinct_colours".
png_stats() {
  python3 "$(dirname "${BASH_SOURCE[0]}")/png_stats.py" "$@"
}
