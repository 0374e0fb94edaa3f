#!/usr/bin/env bash
# End-to-end at 1024x600: a press on a placed joint grabs that joint, even when another is a few pixels away.
# walk48's side-view crouch as Suggest labelled it puts both shoulders down the arms, 7 screen px apart, l_ before
# r_ in joint order; a drag from the left shoulder's own ring up to where the arms meet the body must move the
# left shoulder and leave the right one where it was. And a joint's name the crowd pushes away from its ring is
# joined to it by a line. Screenshots in OUT_DIR for a person to look at.
# Usage: gui_pick.sh MOTIONSKETCH DATA_DIR [OUT_DIR]
APP=$1 DATA=$2 OUTDIR=${3:-}
source "$(dirname "$0")/gui_lib.sh"
start_blank_session
cp "$DATA/walk48/mouse_jump3_suggested.msketch.json" "$WORK/jump.msketch.json"

open_sketch "$WORK/jump.msketch.json"
grep -q "Opened .*jump.msketch.json" "$LOG" || fail "the jump sketch did not open"
# Open puts the labelled sketch on step 3 (with steps 1 and 2 shut): its Initial posture button.
xdotool mousemove --sync 138 222; sleep 0.2; xdotool click 1; sleep 0.6
shot pick_before
# The crowd also pushes the root's name 20 px right of its ring: a thin grey line joins them (x 482..492 on the
# ring's row, paper-coloured without it).
xdotool mousemove 1000 440; sleep 0.4
LEADER=$($PIX colour 482 335 492 336 135 140 154)
[ "$LEADER" -ge 3 ] || fail "no line joins the crouch's root to its name pushed aside ($LEADER grey pixels)"
echo "a name pushed away from its ring is joined to it: ok"
read -r LX LY < <(initial_joint_on_screen "$WORK/jump.msketch.json" l_shoulder)
read -r RX RY < <(initial_joint_on_screen "$WORK/jump.msketch.json" r_shoulder)
echo "left shoulder at $LX,$LY, right shoulder at $RX,$RY (screen px)"
[ $(( (LX - RX) * (LX - RX) + (LY - RY) * (LY - RY) )) -le 100 ] ||
  fail "this check needs the two shoulders within 10 px of each other (are they in the data as Suggest put them?)"
cp "$WORK/jump.msketch.json" "$WORK/before.msketch.json"
drag $(seg $LX,$LY $LX,$((LY - 40)))
shot pick_after
xdotool key ctrl+s; sleep 1.0
grep -q "Saved .*jump.msketch.json" "$LOG" || fail "Ctrl+S did not save the sketch"
L=$(initial_joint_moved "$WORK/before.msketch.json" "$WORK/jump.msketch.json" l_shoulder)
R=$(initial_joint_moved "$WORK/before.msketch.json" "$WORK/jump.msketch.json" r_shoulder)
echo "moved: left shoulder $L px, right shoulder $R px"
python3 -c "import sys; sys.exit(0 if float('$L') > 30 else 1)" ||
  fail "a drag from the left shoulder's ring did not move the left shoulder (it moved $L px; the right $R px)"
python3 -c "import sys; sys.exit(0 if float('$R') < 1 else 1)" ||
  fail "a drag from the left shoulder's ring moved the right shoulder $R px"
echo "a press grabs the joint it is on: ok"
quit_app || fail "the program did not quit"
echo "PASS"
