#!/usr/bin/env bash
# End-to-end: the real program under Xvfb, driven like a person would.
# Draws a stroke with xdotool (press, move, release), saves with Ctrl+S and
# checks the file holds the stroke with sensible points; Ctrl+Z removes it;
# a process killed with -9 offers its autosave on the next start.
# Usage: gui_draw.sh MOTIONSKETCH
APP=$1
source "$(dirname "$0")/gui_lib.sh"
start_xvfb
private_workdir
SAVED=$WORK/drawn.msketch.json
LOG=$WORK/app.log
ARGS=(--db "$WORK/empty.sqlite" --save-path "$SAVED" --recovery-file "$WORK/recovery.msketch.json" --autosave-seconds 30
      --width 1600 --height 900)

start_app() {
  "$APP" "${ARGS[@]}" >>"$LOG" 2>&1 &
  APP_PID=$!
  wait_window
}

# Prints the stroke summary of a saved sketch; fails on malformed points.
check_doc() {
  python3 - "$1" <<'PY'
import json, sys
d = json.load(open(sys.argv[1]))
assert d["format"] == "motionsketch.sketch", d.get("format")
W, H = d["canvas"]["width"], d["canvas"]["height"]
strokes = [s for f in ("tpose", "initial", "closing") for s in d.get(f, {}).get("strokes", [])]
for s in strokes:
    pts = s["points"]
    xs = [p[0] for p in pts]; ys = [p[1] for p in pts]; ts = [p[2] for p in pts]
    assert all(0 <= x <= W and 0 <= y <= H for x, y in zip(xs, ys)), "points outside the canvas"
    assert all(b >= a for a, b in zip(ts, ts[1:])), "time goes backwards"
    assert all(0 <= p[3] <= 1 for p in pts), "pressure out of range"
    print("stroke", len(pts), round(max(xs) - min(xs), 1), round(max(ys) - min(ys), 1), round(ts[-1], 3),
          "dir", 1 if xs[-1] > xs[0] else -1)
print("strokes", len(strokes))
PY
}

start_app
draw_stroke 600 400 8 3 30
xdotool key ctrl+s; sleep 1
[ -f "$SAVED" ] || fail "Ctrl+S did not write $SAVED"
OUT=$(check_doc "$SAVED") || fail "saved document is malformed: $OUT"
echo "$OUT"
echo "$OUT" | grep -q '^strokes 1$' || fail "expected exactly one stroke after drawing"
read -r _ N DX DY T DIRW DIR <<<"$(echo "$OUT" | grep '^stroke ')"
[ "$N" -ge 10 ] || fail "stroke has only $N points"
python3 -c "import sys; dx,dy=float('$DX'),float('$DY'); sys.exit(0 if dx > 150 and dx > 2*dy else 1)" ||
  fail "stroke extent $DX x $DY canvas px does not match a 240 x 90 screen-pixel drag"
[ "$DIR" = 1 ] || fail "stroke runs against the drawing direction"
python3 -c "import sys; sys.exit(0 if float('$T') > 0.2 else 1)" || fail "stroke time $T s is too short for a 0.6 s drag"

xdotool key ctrl+z; sleep 0.5
xdotool key ctrl+s; sleep 1
OUT=$(check_doc "$SAVED") || fail "document malformed after undo: $OUT"
echo "$OUT" | grep -q '^strokes 0$' || fail "undo did not remove the stroke: $OUT"
echo "undo: ok"

# Crash recovery: draw, kill -9 within a second of pen-up, restart. The
# autosave interval is 30 s here: only the save at pen-up can keep the stroke.
draw_stroke 500 500 6 -2 25
for _ in $(seq 1 10); do [ -f "$WORK/recovery.msketch.json" ] && break; sleep 0.1; done
[ -f "$WORK/recovery.msketch.json" ] || fail "no autosave written within 1 s of pen-up"
kill -9 $APP_PID; wait $APP_PID 2>/dev/null; APP_PID=
start_app
grep -q "Recovery file found" "$LOG" || fail "the restarted program did not offer the recovery file"
xdotool mousemove 800 450; xdotool key Return; sleep 0.5
xdotool key ctrl+s; sleep 1
OUT=$(check_doc "$SAVED") || fail "recovered document malformed: $OUT"
echo "$OUT" | grep -q '^strokes 1$' || fail "recovery did not bring back the stroke: $OUT"
echo "recovery: ok"

# Quitting with unsaved changes prompts instead of quitting; once saved, it quits.
draw_stroke 650 350 5 5 15
xdotool key ctrl+q; sleep 1.5
kill -0 $APP_PID 2>/dev/null || fail "the program quit with unsaved changes without asking"
xdotool key ctrl+s
for _ in $(seq 1 50); do kill -0 $APP_PID 2>/dev/null || break; sleep 0.1; done
kill -0 $APP_PID 2>/dev/null && fail "the program did not quit after the changes were saved"
wait $APP_PID; RC=$?; APP_PID=
[ $RC = 0 ] || fail "exit status $RC after quitting"
OUT=$(check_doc "$SAVED") || fail "document malformed after quit: $OUT"
echo "$OUT" | grep -q '^strokes 2$' || fail "the stroke drawn before quitting was not saved: $OUT"
[ -f "$WORK/recovery.msketch.json" ] && fail "a clean quit left the recovery file behind"
echo "quit prompt: ok"

# A crash mid-stroke: the stroke being drawn is autosaved every second while
# the pen is down (--autosave-seconds 1). Kill -9 with the button still held,
# 1.3 s after the last move of a 3 s stroke, restart: the whole stroke is back.
LIVE_ARGS=(--db "$WORK/empty.sqlite" --save-path "$WORK/live.msketch.json"
           --recovery-file "$WORK/live-recovery.msketch.json" --autosave-seconds 1 --width 1600 --height 900)
"$APP" "${LIVE_ARGS[@]}" >>"$LOG" 2>&1 &
APP_PID=$!
wait_window
xdotool mousemove --sync 450 300; sleep 0.2
xdotool mousedown 1; sleep 0.1
for i in $(seq 1 120); do xdotool mousemove $((450 + i * 5)) $((300 + i)); sleep 0.025; done
sleep 1.3
import -window root "$WORK/live_before_kill.png" 2>/dev/null && [ -n "${SHOTS:-}" ] && cp "$WORK/live_before_kill.png" "$SHOTS/"
kill -9 $APP_PID; wait $APP_PID 2>/dev/null; APP_PID=
xdotool mouseup 1
[ -f "$WORK/live-recovery.msketch.json" ] || fail "no recovery file written while the pen was down"
"$APP" "${LIVE_ARGS[@]}" >>"$LOG" 2>&1 &
APP_PID=$!
wait_window
grep -q "Recovery file found: $WORK/live-recovery.msketch.json" "$LOG" || fail "no recovery offered after a crash mid-stroke"
xdotool mousemove 800 450; xdotool key Return; sleep 0.8
import -window root "$WORK/live_recovered.png" 2>/dev/null && [ -n "${SHOTS:-}" ] && cp "$WORK/live_recovered.png" "$SHOTS/"
xdotool key ctrl+s; sleep 1
OUT=$(check_doc "$WORK/live.msketch.json") || fail "the document recovered mid-stroke is malformed: $OUT"
echo "$OUT"
echo "$OUT" | grep -q '^strokes 1$' || fail "the stroke drawn when the program was killed was not recovered: $OUT"
read -r _ N DX DY T DIRW DIR <<<"$(echo "$OUT" | grep '^stroke ')"
[ "$N" -ge 100 ] || fail "the recovered stroke has only $N of about 121 points"
python3 -c "import sys; sys.exit(0 if float('$DX') > 1000 else 1)" ||
  fail "the recovered stroke spans $DX canvas px: the end of the 600 screen-pixel drag was lost"
kill $APP_PID 2>/dev/null; wait $APP_PID 2>/dev/null; APP_PID=
echo "crash mid-stroke: ok"

# Layout and dialogs: drag the splitter between canvas and 3D view 100 px to
# the left (the 3D view widens), Save As through the folder browser by typing
# a name, and quit: the layout file keeps the wider 3D view.
ARGS+=(--open "$SAVED")
start_app
# Default layout at 1600 px: left 330, the 3D view 36% of the remaining 1270 px.
SPLIT_X=$((1600 - 1270 * 36 / 100))
xdotool mousemove --sync $SPLIT_X 500; sleep 0.3
xdotool mousedown 1; sleep 0.2
for i in $(seq 1 10); do xdotool mousemove $((SPLIT_X - 10 * i)) 500; sleep 0.05; done
sleep 0.2; xdotool mouseup 1; sleep 0.3
xdotool key ctrl+shift+s; sleep 1
import -window root "$WORK/save_as.png" 2>/dev/null && [ -n "${SHOTS:-}" ] && cp "$WORK/save_as.png" "$SHOTS/"
xdotool key ctrl+a; xdotool type --delay 60 second; sleep 0.3
xdotool keydown Return; sleep 0.15; xdotool keyup Return; sleep 1
[ -f "$WORK/second.msketch.json" ] || fail "Save As through the dialog did not write second.msketch.json"
OUT=$(check_doc "$WORK/second.msketch.json") || fail "the saved-as document is malformed: $OUT"
echo "$OUT" | grep -q '^strokes 2$' || fail "the saved-as document lost strokes: $OUT"
echo "save as dialog: ok"
quit_without_asking || fail "the program did not quit"
python3 - "$XDG_CONFIG_HOME/motionsketch/gui.json" <<'PY' || fail "the splitter drag was not kept in the layout file"
import json, sys
j = json.load(open(sys.argv[1]))
print("layout: right_fraction %.3f (default 0.360)" % j["right_fraction"])
sys.exit(0 if j["right_fraction"] > 0.40 else 1)
PY
echo "splitter layout: ok"
echo "PASS"
