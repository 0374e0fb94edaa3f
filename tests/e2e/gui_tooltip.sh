#!/usr/bin/env bash
# End-to-end at 1024x600: a button's tooltip does not open over the canvas after the button is pressed while the
# pointer rests on it. In walk59's walk-through the pointer stayed on Suggest missing joints after the press, and
# its tooltip lay across the paper over the figures' hips, the joints to check first; Flip's likewise over the arms
# and legs. After each press the pointer waits 1.5 s on the button; the paper beside it must show no tooltip (the
# tooltip's near-black, 34 34 33, on the light paper). Screenshots in OUT_DIR for a person to look at.
# Usage: gui_tooltip.sh MOTIONSKETCH DATA_DIR [OUT_DIR]
APP=$1 DATA=$2 OUTDIR=${3:-}
source "$(dirname "$0")/gui_lib.sh"
start_blank_session
# walk59's wave with its joints taken off: Suggest has every figure to read.
python3 -c "
import json, sys
d = json.load(open(sys.argv[1]))
for f in ('tpose', 'initial', 'closing'): d[f]['joints'] = {}
json.dump(d, open(sys.argv[2], 'w'))" "$DATA/walk59/mouse_wave3_suggested.msketch.json" "$WORK/wave.msketch.json"
press_and_rest() {  # press at X Y and leave the pointer there 1.5 s
  xdotool mousemove --sync "$1" "$2"; sleep 0.3; xdotool mousedown 1; sleep 0.15; xdotool mouseup 1; sleep 1.5
}
open_sketch "$WORK/wave.msketch.json"
grep -q "Opened .*wave.msketch.json" "$LOG" || fail "the wave sketch did not open"
# (Open puts the drawn sketch on step 3, with steps 1 and 2 shut.)
press_and_rest 98 284  # Suggest missing joints
shot tooltip_suggest
grep -q "Placed joints from your strokes" "$LOG" || fail "Suggest did not place the joints (is it at 98,284?)"
DARK=$($PIX colour 330 290 700 314 34 34 33 12)
echo "tooltip pixels over the paper after Suggest: $DARK"
[ "$DARK" -lt 50 ] || fail "after Suggest, its tooltip lies over the paper ($DARK tooltip pixels)"
echo "no tooltip over the paper after Suggest: ok"
press_and_rest 176 346  # Flip, on the Facing line
shot tooltip_flip
grep -q "Flipped" "$LOG" || fail "Flip was not pressed (is it at 176,346?)"
DARK=$($PIX colour 330 352 700 376 34 34 33 12)
echo "tooltip pixels over the paper after Flip: $DARK"
[ "$DARK" -lt 50 ] || fail "after Flip, its tooltip lies over the paper ($DARK tooltip pixels)"
echo "no tooltip over the paper after Flip: ok"
# The tooltip still helps before a press: the pointer off the button and back on it shows it again.
xdotool mousemove --sync 98 500; sleep 0.4
xdotool mousemove --sync 98 284; sleep 1.5
shot tooltip_again
DARK=$($PIX colour 330 290 700 314 34 34 33 12)
echo "tooltip pixels over the paper with the pointer back on Suggest: $DARK"
[ "$DARK" -ge 50 ] || fail "Suggest's tooltip did not come back once the pointer left and returned ($DARK pixels)"
echo "the tooltip comes back on a new hover: ok"
quit_app || fail "the program did not quit"
echo "PASS"
