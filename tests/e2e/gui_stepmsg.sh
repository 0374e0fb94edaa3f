#!/usr/bin/env bash
# End-to-end at 1024x600: step 3's word about what its buttons did (a flip, what Suggest placed) shows right under
# them, in view, with its dismiss button, and a small figure beside Facing says which side is the character's
# left; below the joint list both were out of the window's view. walk48's walk, labelled, flipped. Screenshots in
# OUT_DIR for a person to look at.
# Usage: gui_stepmsg.sh MOTIONSKETCH DATA_DIR [OUT_DIR]
APP=$1 DATA=$2 OUTDIR=${3:-}
source "$(dirname "$0")/gui_lib.sh"
start_blank_session
cp "$DATA/walk48/mouse_walk1_suggested.msketch.json" "$WORK/walk.msketch.json"
# The step message's dismiss button: ImGui's blue in the panel's right column (x 262..270), below the Flip row;
# nothing else there is button-coloured while step 3 is open.
dismiss_in_view() { xdotool mousemove 1000 440; sleep 0.4; $PIX button-row 262 356 270 556 >/dev/null; }

open_sketch "$WORK/walk.msketch.json"
grep -q "Opened .*walk.msketch.json" "$LOG" || fail "the walk sketch did not open"
# Open puts the labelled sketch on step 3 (with steps 1 and 2 shut): its Initial posture button.
xdotool mousemove --sync 138 222; sleep 0.2; xdotool click 1; sleep 0.6
dismiss_in_view && fail "a step message is in view before anything was done: this check needs none"
# The small figure saying which side is the character's left, beside Facing at the panel's right: its blue (the
# character's left arm and leg, 90 200 255) and orange (its right, 255 160 90) in view.
BLUE=$($PIX colour 226 334 284 362 90 200 255); ORANGE=$($PIX colour 226 334 284 362 255 160 90)
shot stepmsg_sides
[ "$BLUE" -ge 3 ] && [ "$ORANGE" -ge 3 ] ||
  fail "no small figure of the character's sides beside Facing at 1024x600 ($BLUE blue, $ORANGE orange pixels)"
echo "the sides' small figure is in view beside Facing: ok"
xdotool mousemove --sync 176 346; sleep 0.2; xdotool click 1; sleep 0.8  # Flip (the figure faces you)
grep -q "Flipped the .*: it faces away from you" "$LOG" || fail "Flip did not turn the walk's first figure round"
shot stepmsg_flipped
dismiss_in_view || fail "after Flip, step 3's message (and its dismiss button) is not in view at 1024x600"
echo "the flip's word is in view under step 3's buttons: ok"
xdotool mousemove --sync 98 284; sleep 0.2; xdotool click 1; sleep 0.8  # Suggest missing joints: all placed
shot stepmsg_suggest
dismiss_in_view || fail "after Suggest, step 3's message is not in view at 1024x600"
echo "Suggest's word is in view: ok"
quit_app || fail "the program did not quit"
echo "PASS"
