#!/usr/bin/env bash
# End-to-end: nothing lost. A stroke is drawn; File > New (Ctrl+N) asks
# (Save / Discard / Cancel) and Cancel keeps the stroke; Open of another
# sketch asks too; undoing back to the saved state quits without asking.
# Usage: gui_unsaved.sh MOTIONSKETCH TEST_DATA_DIR [OUT_DIR]
APP=$1 DATA=$2 OUTDIR=${3:-}
source "$(dirname "$0")/gui_lib.sh"
start_xvfb
private_workdir
SAVED=$WORK/kept.msketch.json
LOG=$WORK/app.log
ARGS=(--db "$WORK/empty.sqlite" --save-path "$SAVED" --recovery-file "$WORK/recovery.msketch.json" --width 1600 --height 900)
start_app() {
  "$APP" "${ARGS[@]}" "$@" >>"$LOG" 2>&1 &
  APP_PID=$!
  wait_window
}
strokes() { python3 -c "import json,sys; d=json.load(open(sys.argv[1])); print(sum(len(d.get(f,{}).get('strokes',[])) for f in ('tpose','initial','closing')))" "$1"; }
asked() { grep -c "unsaved changes: asking before $1" "$LOG"; }

start_app
draw_stroke 600 400 8 3 30
xdotool key ctrl+n; sleep 1
[ "$(asked 'starting a new sketch')" = 1 ] || fail "Ctrl+N with an unsaved stroke did not ask"
import -window root "$OUTDIR/unsaved_new_prompt.png" 2>/dev/null
xdotool key Escape; sleep 0.6  # Cancel
xdotool key ctrl+s; sleep 1
[ -f "$SAVED" ] || fail "Ctrl+S after Cancel wrote nothing"
[ "$(strokes "$SAVED")" = 1 ] || fail "the stroke did not survive Cancel: $(strokes "$SAVED") strokes saved"
echo "new asks, cancel keeps the stroke: ok"

# Saved: New runs at once. Then a stroke, and Open of another sketch asks.
xdotool key ctrl+n; sleep 0.6
[ "$(asked 'starting a new sketch')" = 1 ] || fail "Ctrl+N asked although everything was saved"
draw_stroke 500 300 6 4 20
xdotool key ctrl+o; sleep 1
xdotool key ctrl+a; xdotool type --delay 40 "$DATA/wave.msketch.json"; sleep 0.2
xdotool key Return; sleep 1
[ "$(asked 'opening wave.msketch.json')" = 1 ] || fail "Open with an unsaved stroke did not ask"
import -window root "$OUTDIR/unsaved_open_prompt.png" 2>/dev/null
# Nothing opens before the answer, nor on Cancel (Esc): the sketch and its step stay.
xdotool mousemove 0 0
grep -q "Opened .*wave.msketch.json" "$LOG" && fail "Open replaced the sketch before the answer"
xdotool key Escape; sleep 0.5
grep -q "Opened .*wave.msketch.json" "$LOG" && fail "Cancel at the Open prompt still opened"
echo "open asks: ok"

# Undo back to the saved (empty) sketch: Quit does not ask.
xdotool key ctrl+z; sleep 0.4
quit_without_asking || fail "Quit asked although undo went back to the saved sketch"
[ "$(asked quitting)" = 0 ] || fail "Quit asked about changes that were undone"
echo "quit after undo to the saved state: ok"
echo "PASS"
