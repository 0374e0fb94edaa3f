#!/usr/bin/env bash
# End-to-end at 1024x600: a side-view figure, labelled, faces neither way on the screen; step 3 says "side on"
# and still offers Flip, which swaps its left and right. walk48's jump in the air, as Suggest labelled it, has
# its arms' sides the other way round from its drawer's: Flip is the one click that puts them right.
# Screenshots in OUT_DIR for a person to look at.
# Usage: gui_sideon.sh MOTIONSKETCH DATA_DIR [OUT_DIR]
APP=$1 DATA=$2 OUTDIR=${3:-}
source "$(dirname "$0")/gui_lib.sh"
start_blank_session
cp "$DATA/walk48/mouse_jump3_suggested.msketch.json" "$WORK/jump.msketch.json"
cp "$WORK/jump.msketch.json" "$WORK/before.msketch.json"

open_sketch "$WORK/jump.msketch.json"
grep -q "Opened .*jump.msketch.json" "$LOG" || fail "the jump sketch did not open"
# Open puts the labelled sketch on step 3 (with steps 1 and 2 shut): its Closing posture button.
xdotool mousemove --sync 75 253; sleep 0.2; xdotool click 1; sleep 0.6
xdotool mousemove 1000 440; sleep 0.4
shot sideon_before
# "Facing: side on" and its Flip button on the row at y 346: the button is ImGui's blue between x 126 and 160.
$PIX button-row 128 338 158 354 >/dev/null ||
  fail "no Flip button beside the side-view figure's facing (step 3, closing posture)"
xdotool mousemove --sync 143 346; sleep 0.2; xdotool click 1; sleep 0.6
shot sideon_flipped
grep -q "Flipped the .*: its left and right swapped" "$LOG" || fail "Flip on the side-view figure did not swap its sides"
xdotool key ctrl+s; sleep 1.0
python3 -c "
import json, sys
a = json.load(open(sys.argv[1]))['closing']['joints']; b = json.load(open(sys.argv[2]))['closing']['joints']
sys.exit(0 if b['l_wrist'] == a['r_wrist'] and b['r_knee'] == a['l_knee'] else 1)" \
  "$WORK/before.msketch.json" "$WORK/jump.msketch.json" || fail "the saved figure's left and right are not swapped"
echo "a side-view figure says side on and flips: ok"
quit_app || fail "the program did not quit"
echo "PASS"
