#!/usr/bin/env bash
# End-to-end at 1024x600, feedback that does not go stale: the status line's
# "New sketch: draw the T-pose" goes with the first stroke, "Saved ..." goes
# with the next edit and does not come back on a step change; a failed open
# keeps the sketch, and its Dismiss clears the red word from the status line
# and the canvas header too; New after a view fitted to a drawing beyond the
# paper shows the whole paper. Screenshots in OUT_DIR for a person to look at.
# Usage: gui_messages.sh MOTIONSKETCH DATA_DIR [OUT_DIR]
APP=$1 DATA=$2 OUTDIR=${3:-}
source "$(dirname "$0")/gui_lib.sh"
start_blank_session
# The status line's message: x 0..585 (the counts start right of it), y 571..591.
status() { xdotool mousemove 1000 440; sleep 0.5; $PIX text 4 571 585 591; }
right() { status | cut -d' ' -f1; }
red() { status | cut -d' ' -f2; }

xdotool key ctrl+n; sleep 0.6
shot messages_new
new=$(right)
grep -q "New sketch: draw the T-pose" "$LOG" || fail "no 'New sketch' word after Ctrl+N"
drag $(seg 450,220 520,300)
shot messages_stroke
[ "$(right)" != "$new" ] || fail "the status line still says 'New sketch: draw the T-pose' after a stroke"
echo "new sketch word goes with the first stroke: ok"

xdotool key ctrl+s; sleep 1
[ -f "$SAVED" ] || fail "Ctrl+S did not save to $SAVED"
saved=$(right)
[ "$saved" != "$new" ] || fail "the status line did not change on save"
drag $(seg 460,320 520,360)
shot messages_edited
[ "$(right)" != "$saved" ] || fail "'Saved ...' stays on the status line after an edit"
xdotool mousemove --sync 170 311; sleep 0.2; xdotool click 1; sleep 0.6  # step 2's header (step 1 open)
shot messages_step2
xdotool mousemove 1000 440; sleep 0.4
$PIX button-row 50 100 280 118 >/dev/null || fail "step 2 did not open (its header is not right under step 1's)"
[ "$(right)" != "$saved" ] || fail "'Saved ...' came back on the status line on a step change (the sketch changed)"
echo "saved word goes with the next edit: ok"

# A failed open: the sketch stays (its strokes, its file), the error is red until dismissed.
xdotool key ctrl+s; sleep 1
xdotool key ctrl+o; sleep 0.8
xdotool key ctrl+a; xdotool type --delay 30 "$DATA/broken.msketch.json"; sleep 0.2
xdotool key Return; sleep 1
shot messages_open_failed
grep -q "Could not open" "$LOG" || fail "the broken file did not fail to open"
[ "$(red)" -gt 10 ] || fail "no red error on the status line after a failed open"
# Its Dismiss: the first button-coloured row at the left panel's edge, under the error text.
y=$($PIX button-row 14 60 40 420) || fail "no Dismiss button in the left panel"
xdotool mousemove --sync 40 $((y + 8)); sleep 0.2; xdotool click 1; sleep 0.6
shot messages_dismissed
[ "$(red)" -eq 0 ] || fail "the status line still shows the open error after Dismiss"
read -r r g b < <($PIX mean 545 38 745 58)  # where the red error badge sat, right of the layer badge
[ $((r - b)) -lt 30 ] || fail "the canvas header still shows the open error after Dismiss (mean $r $g $b)"
echo "open error dismissed everywhere: ok"

# A sketch whose arms reach above the paper opens fitted to the drawing (the paper's
# bottom then below the window's); a New after it shows the whole paper again.
xdotool key ctrl+o; sleep 0.8
xdotool key ctrl+a; xdotool type --delay 30 "$DATA/walk35/mouse_jump2_suggested.msketch.json"; sleep 0.2
xdotool key Return; sleep 1.2
grep -q "reaches beyond the canvas" "$LOG" || fail "the sketch beyond the paper did not open fitted"
shot messages_fitted
xdotool key ctrl+n; sleep 0.8
shot messages_new_after_fit
read -r r g b < <($PIX mean 330 445 740 550)  # under the paper of the 1024x600 layout: the panel's dark grey
[ "$r" -lt 120 ] || fail "after New the paper still fills the panel below its place (mean $r $g $b): the old view"
read -r r g b < <($PIX mean 330 170 740 420)
[ "$r" -gt 200 ] || fail "after New no paper at its place (mean $r $g $b)"
echo "new sketch shows the whole paper: ok"
quit_without_asking || fail "the program did not quit (everything was saved)"
echo "PASS"
