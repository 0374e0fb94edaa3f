#!/usr/bin/env bash
# End-to-end at 1024x600, the five steps in view: with step 3 open its joint
# list fills the left panel and steps 4 and 5 are below its bottom; a click
# on step 3's own header folds it shut, and the headers of steps 4 and 5 are
# then in view right under it; a click on step 4's header opens step 4. A
# double-click on a header presses nothing that came under the pointer.
# Screenshots in OUT_DIR for a person to look at.
# Usage: gui_fold.sh MOTIONSKETCH DATA_DIR [OUT_DIR]
APP=$1 DATA=$2 OUTDIR=${3:-}
source "$(dirname "$0")/gui_lib.sh"
start_blank_session
# A step header is a button-coloured row across the panel (x 50..280); the headers are 31 px apart from y 67.
header_at() { xdotool mousemove 1000 440; sleep 0.4; $PIX button-row 50 $(($1 - 9)) 280 $(($1 + 9)) >/dev/null; }

open_sketch "$DATA/walk39/mouse_run2_suggested.msketch.json"
grep -q "Opened .*mouse_run2_suggested" "$LOG" || fail "the run sketch did not open"
shot fold_opened
header_at 140 || fail "Open did not land on step 3 (no step 3 header right under steps 1 and 2)"
header_at 171 && fail "Open did not land on step 3 (step 4's header right under step 3's)"
echo "Open lands on step 3: ok"
# A double-click on step 3's header with step 1 open (step 1's header first, then a pause longer than a
# double-click): the first click opens step 3, which brings its Flip under the pointer; the second must not press it.
xdotool mousemove --sync 165 78; sleep 0.2; xdotool click 1; sleep 1.0  # step 1's header
header_at 342 || fail "step 1 opened, no step 3 header at y 342 to double-click"
xdotool mousemove --sync 165 342; sleep 0.2; xdotool click --repeat 2 --delay 120 1; sleep 0.6
shot fold_step3_open
grep -q "Flipped" "$LOG" && fail "the second click of a double-click on step 3's header pressed Flip"
echo "a double-click on a step's header presses nothing under it: ok"
header_at 171 && fail "step 4's header is in view under step 3 already: this check needs step 3's list below it"
xdotool mousemove --sync 165 140; sleep 0.2; xdotool click 1; sleep 0.6  # step 3's own header
shot fold_step3_folded
header_at 171 || fail "after a click on step 3's header, no step 4 header under it (step 3 did not fold)"
header_at 202 || fail "after a click on step 3's header, no step 5 header in view"
echo "the open step folds on its header: ok"
xdotool mousemove --sync 165 171; sleep 0.2; xdotool click 1; sleep 0.6  # step 4's header
shot fold_step4
header_at 202 && fail "step 4 did not open under its header (step 5's header right under it)"
echo "another step's header opens it: ok"
quit_app || fail "the program did not quit"
echo "PASS"
