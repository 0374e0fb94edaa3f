#!/usr/bin/env bash
# End-to-end at 1024x600: a joint lying on top of another is picked in step 3's list, then dragged out from under
# it. walk59's side-view run as Suggest labelled it puts the initial posture's neck exactly on its left shoulder
# (where the arms start); a press there grabbed the shoulder whatever the user did, so the neck could not be moved.
# Clicking "neck" in the list and then dragging from that spot must move the neck and leave the shoulder.
# Screenshots in OUT_DIR for a person to look at.
# Usage: gui_stack.sh MOTIONSKETCH DATA_DIR [OUT_DIR]
APP=$1 DATA=$2 OUTDIR=${3:-}
source "$(dirname "$0")/gui_lib.sh"
start_blank_session
cp "$DATA/walk59/mouse_run2_suggested.msketch.json" "$WORK/run.msketch.json"
click_at() {
  xdotool mousemove --sync "$1" "$2"; sleep 0.15; xdotool mousedown 1; sleep 0.15; xdotool mouseup 1; sleep 0.6
}

open_sketch "$WORK/run.msketch.json"
grep -q "Opened .*run.msketch.json" "$LOG" || fail "the run sketch did not open"
# Open puts the labelled sketch on step 3 (with steps 1 and 2 shut): its Initial posture button.
click_at 138 222
read -r NX NY < <(initial_joint_on_screen "$WORK/run.msketch.json" neck)
read -r LX LY < <(initial_joint_on_screen "$WORK/run.msketch.json" l_shoulder)
echo "neck at $NX,$NY, left shoulder at $LX,$LY (screen px)"
[ $(( (NX - LX) * (NX - LX) + (NY - LY) * (NY - LY) )) -le 4 ] ||
  fail "this check needs the neck on the left shoulder (are they in the data as Suggest put them?)"
cp "$WORK/run.msketch.json" "$WORK/before.msketch.json"
# "neck" in the joint list: its first row (root, spine, neck), the first green text below the Facing line.
xdotool mousemove 1000 440; sleep 0.4
ROW=$(python3 "$(dirname "$0")/x_pixels.py" colour-row 14 330 60 590 115 217 140 60) || fail "no joint list in step 3"
click_at 205 $((ROW + 5))
shot stack_picked
drag $(seg $NX,$NY $NX,$((NY - 14)))
xdotool mousemove 1000 440; sleep 0.4
shot stack_after
xdotool key ctrl+s; sleep 1.0
grep -q "Saved .*run.msketch.json" "$LOG" || fail "Ctrl+S did not save the sketch"
N=$(initial_joint_moved "$WORK/before.msketch.json" "$WORK/run.msketch.json" neck)
L=$(initial_joint_moved "$WORK/before.msketch.json" "$WORK/run.msketch.json" l_shoulder)
echo "moved: neck $N px, left shoulder $L px"
python3 -c "import sys; sys.exit(0 if float('$N') > 10 else 1)" ||
  fail "after clicking neck in the list, a drag from the shoulder it lies on did not move it ($N px; shoulder $L px)"
python3 -c "import sys; sys.exit(0 if float('$L') < 1 else 1)" ||
  fail "after clicking neck in the list, the drag moved the left shoulder $L px"
echo "a joint picked in the list is grabbed from under another: ok"
quit_app || fail "the program did not quit"
echo "PASS"
