# Shared helpers for the GUI end-to-end tests (sourced). Starts a private
# Xvfb on a free display; exits 77 (skip) when no X server can be started.
set -u
need() { command -v "$1" >/dev/null 2>&1 || { echo "SKIP: $1 not installed"; exit 77; }; }
need Xvfb
need xdotool
need python3
PIX="python3 $(dirname "${BASH_SOURCE[0]}")/x_pixels.py"  # x_pixels.py: pixels of the screen, buttons on it

# MS_XVFB_DISPLAY=N (or :N) starts it on display N instead (runs beside others that keep to their own numbers).
start_xvfb() {
  # -displayfd lets the server pick a free display (no race with other servers).
  local fifo at=()
  [ -n "${MS_XVFB_DISPLAY:-}" ] && at=(":${MS_XVFB_DISPLAY#:}")
  fifo=$(mktemp -u)
  mkfifo "$fifo"
  # -noreset: a program started right after the last one quit must not meet a resetting server.
  Xvfb "${at[@]}" -displayfd 3 -screen 0 1600x900x24 -nolisten tcp -noreset 3>"$fifo" >/dev/null 2>&1 &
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

# The Bandai Namco clips of the shared data ($SHARED) imported into $DB
# (library.sqlite in $WORK; extra arguments go to `library import`); skips
# (77) when the folder is absent. Needs private_workdir first.
import_shared_library() {
  [ -d "$SHARED/data/bandai-namco-1/data" ] || { echo "SKIP: shared motion data absent"; exit 77; }
  DB=$WORK/library.sqlite
  "$APP" library import "$SHARED/data/bandai-namco-1/data" --db "$DB" "$@" >/dev/null 2>&1 || fail "library import failed"
}

# A screenshot of the whole screen as $OUTDIR/NAME.png.
shot() { import -window root "$OUTDIR/$1.png" 2>/dev/null || fail "screenshot $1"; echo "screenshot $OUTDIR/$1.png"; }

# Waits until $LOG has a line matching PATTERN (grep -E), at most SECONDS
# (default 30); returns 1 on timeout, fails when the program exited.
wait_log() {
  local n=$(( ${2:-30} * 20 ))
  for _ in $(seq 1 $n); do
    grep -qE "$1" "$LOG" && return 0
    kill -0 $APP_PID 2>/dev/null || fail "the program exited while waiting for '$1'"
    sleep 0.05
  done
  return 1
}

# Ctrl+Q when nothing is unsaved: succeeds once the program has quit by itself within 5 s, fails (leaving it
# running, for a screenshot) if it asked instead.
quit_without_asking() {
  xdotool key ctrl+q
  for _ in $(seq 1 50); do kill -0 $APP_PID 2>/dev/null || { wait $APP_PID 2>/dev/null; APP_PID=; return 0; }; sleep 0.1; done
  return 1
}

# One pen stroke with the mouse: press at (x0, y0), STEPS moves of (dx, dy)
# screen pixels 20 ms apart, release.
draw_stroke() {
  local x=$1 y=$2
  xdotool mousemove --sync $x $y; sleep 0.2
  xdotool mousedown 1; sleep 0.1
  for i in $(seq 1 $5); do xdotool mousemove $((x + i * $3)) $((y + i * $4)); sleep 0.02; done
  sleep 0.1; xdotool mouseup 1; sleep 0.3
}

# "x,y" points every 4 px along the polyline through the given "x,y" corners (for drag).
seg() {
  python3 -c "
import sys, math
c = [tuple(map(float, a.split(','))) for a in sys.argv[1:]]
out = [c[0]]
for (x0, y0), (x1, y1) in zip(c, c[1:]):
    n = max(1, int(math.hypot(x1 - x0, y1 - y0) / 4))
    out += [(x0 + (x1 - x0) * k / n, y0 + (y1 - y0) * k / n) for k in range(1, n + 1)]
print(' '.join('%d,%d' % p for p in out))" "$@"
}

# "x,y" points round a head: a circle of radius R drawn clockwise from its top (X, Y) (for drag).
ring() {
  python3 -c "import math; print(' '.join('%d,%d' % ($1 + $3 * math.sin(i * math.pi / 12), $2 + $3 * (1 - math.cos(i * math.pi / 12))) for i in range(26)))"
}

# One pen stroke through "x,y" points (screen pixels): press at the first, move through the rest, release.
drag() {
  local first=1 p
  for p in "$@"; do
    if [ $first = 1 ]; then xdotool mousemove --sync ${p%,*} ${p#*,}; sleep 0.15; xdotool mousedown 1; sleep 0.08; first=0
    else xdotool mousemove ${p%,*} ${p#*,}; sleep 0.02; fi
  done
  sleep 0.1; xdotool mouseup 1; sleep 0.3
}

# File > Open (Ctrl+O) of FILE: its path typed into the dialog's field, Enter.
open_sketch() {
  xdotool key ctrl+o; sleep 0.8
  xdotool key ctrl+a; xdotool type --delay 20 "$1"; sleep 0.2
  xdotool key Return; sleep 1.2
}

# The screen pixel "x y" of JOINT of FILE's initial posture, in the 1024x600 window's default view of the paper
# (canvas px = (800, 102.34) + (screen - (536, 187)) * 3.7165).
initial_joint_on_screen() {
  python3 -c "
import json, sys
j = json.load(open(sys.argv[1]))['initial']['joints'][sys.argv[2]]
print('%d %d' % (round(536 + (j[0] - 800) / 3.7165), round(187 + (j[1] - 102.34) / 3.7165)))" "$1" "$2"
}

# How far (screen px in that view) JOINT of the initial posture is in FILE_B from where it is in FILE_A.
initial_joint_moved() {
  python3 -c "
import json, sys, math
a = json.load(open(sys.argv[1]))['initial']['joints'][sys.argv[3]]
b = json.load(open(sys.argv[2]))['initial']['joints'][sys.argv[3]]
print('%.1f' % (math.dist(a, b) / 3.7165))" "$@"
}

# The start of the tests at 1024x600 on an empty library: a private X server (start_xvfb) and work folder
# (private_workdir), then the program in its window (start_blank_1024x600). ($PIX reads the screen's pixels.)
start_blank_session() {
  start_xvfb
  private_workdir
  start_blank_1024x600
}

# The program ($APP) on an empty library in a 1024x600 window, saving to $SAVED
# ($WORK/figure.msketch.json), its output in $LOG; returns once its window is up.
start_blank_1024x600() {
  SAVED=$WORK/figure.msketch.json
  LOG=$WORK/app.log
  "$APP" --db "$WORK/empty.sqlite" --save-path "$SAVED" --recovery-file "$WORK/recovery.msketch.json" \
    --width 1024 --height 600 >>"$LOG" 2>&1 &
  APP_PID=$!
  wait_window
}

# Ctrl+Q, answering "Discard" when the program asks about unsaved changes;
# returns 1 when it still runs after that (cleanup kills it).
quit_app() {
  xdotool key ctrl+q
  for _ in $(seq 1 20); do kill -0 $APP_PID 2>/dev/null || { APP_PID=; return 0; }; sleep 0.1; done
  xdotool key Right Return
  for _ in $(seq 1 50); do kill -0 $APP_PID 2>/dev/null || { APP_PID=; return 0; }; sleep 0.1; done
  return 1
}
