#!/usr/bin/env bash
# End-to-end at 1024x600: a T-pose and a walker's first posture drawn with
# the mouse (its arms one caret from a point on the body line, hanging
# forward and back), then step 3 with the posture on show and ONE press of
# "Suggest missing joints": both figures are labelled, the T-pose first, and
# the posture's shoulders sit where its arms leave the body, its elbows
# halfway down them. Ctrl+Z takes both back. Screenshots in OUT_DIR.
# Usage: gui_suggest_all.sh MOTIONSKETCH [OUT_DIR]
APP=$1 OUTDIR=${2:-}
source "$(dirname "$0")/gui_lib.sh"
start_blank_session

# The canvas's paper lies at x 321..751, y 159..429 in this window. The T-pose (step 1 is open):
drag $(ring 536 170 20)
drag $(seg 536,212 536,290)
drag $(seg 450,232 536,230 622,233)
drag $(seg 515,345 536,290 557,345)
# Step 2 (its header under step 1's panel, which on an empty library has one line more), the initial posture
# on the left of the paper.
xdotool mousemove --sync 170 311; sleep 0.2; xdotool click 1; sleep 0.6
drag $(ring 420 173 19)
drag $(seg 420,213 422,290)
drag $(seg 405,262 414,246 421,230 430,247 440,262)
drag $(seg 398,345 409,318 422,290 433,318 447,343)
# Step 3 (under step 2's panel); the initial posture is on show. One press of Suggest.
xdotool mousemove --sync 170 342; sleep 0.2; xdotool click 1; sleep 0.6
xdotool mousemove --sync 98 284; sleep 0.2; xdotool click 1; sleep 0.8
xdotool mousemove 1000 590; sleep 0.3
shot suggest_all
grep -q "Placed joints from your strokes: 16 on the T-pose, 16 on the initial posture" "$LOG" ||
  fail "one press did not label both figures: $(grep -i 'placed\|joint' "$LOG" | tail -2)"
echo "one press labelled both figures: ok"
xdotool key ctrl+s; sleep 1
python3 - "$SAVED" <<'PY' || fail "the posture's arms are not where they were drawn"
import json, sys
d = json.load(open(sys.argv[1]))
t, j = d["tpose"]["joints"], d["initial"]["joints"]
need = ["root", "spine", "neck", "head", "l_shoulder", "l_elbow", "l_wrist", "r_shoulder", "r_elbow", "r_wrist",
        "l_hip", "l_knee", "l_ankle", "r_hip", "r_knee", "r_ankle"]
assert not [n for n in need if n not in t], "T-pose"
assert not [n for n in need if n not in j], "initial posture"
arms = [[p[:2] for p in s["points"]] for s in d["initial"]["strokes"]][2]
apex = min(arms, key=lambda p: p[1])
ends = sorted([arms[0], arms[-1]])  # screen left first: the character's right hand
d2 = lambda a, b: ((a[0] - b[0]) ** 2 + (a[1] - b[1]) ** 2) ** 0.5
mid = lambda a, b: ((a[0] + b[0]) / 2, (a[1] + b[1]) / 2)
off = {"l_shoulder": d2(j["l_shoulder"], apex), "r_shoulder": d2(j["r_shoulder"], apex),
       "l_elbow": d2(j["l_elbow"], mid(apex, ends[1])), "r_elbow": d2(j["r_elbow"], mid(apex, ends[0])),
       "l_wrist": d2(j["l_wrist"], ends[1]), "r_wrist": d2(j["r_wrist"], ends[0])}
print("offsets (canvas px): " + ", ".join("%s %.0f" % kv for kv in off.items()))
assert max(off.values()) <= 10, off
PY
echo "the caret arms read where they were drawn: ok"
xdotool key ctrl+z; sleep 0.6
grep -q "Undid Suggest joints" "$LOG" || fail "Ctrl+Z did not undo the suggestion"
xdotool key ctrl+s; sleep 1
python3 -c "
import json, sys
d = json.load(open('$SAVED'))
assert not d['tpose']['joints'] and not d['initial']['joints'], 'one undo takes both figures back'
" || fail "one Ctrl+Z did not take both figures' joints back"
echo "one undo takes both back: ok"
