# Shared helpers for the GUI end-to-end tests (sourced). Starts a private
# Xvfb on a free display; exits 77 (skip) when no X server can be started.
set -u
need() { command -v "$1" >/dev/null 2>&1 || { echo "SKIP: $1 not installed"; exit 77; }; }
need Xvfb
need xdotool
need python3

start_xvfb() {
  local d
  for d in $(seq 91 130); do
    [ -e /tmp/.X11-unix/X$d ] || [ -e /tmp/.X$d-lock ] && continue
    Xvfb :$d -screen 0 1600x900x24 -nolisten tcp >/dev/null 2>&1 &
    XVFB_PID=$!
    for _ in $(seq 1 50); do
      [ -e /tmp/.X11-unix/X$d ] && break
      sleep 0.1
    done
    if kill -0 $XVFB_PID 2>/dev/null && [ -e /tmp/.X11-unix/X$d ]; then
      export DISPLAY=:$d
      return 0
    fi
  done
  echo "SKIP: could not start an X server (Xvfb)"
  exit 77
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
  python3 "$(dirname "${BASH_SOURCE[0]}")/png_stats.py" "$1"
}
