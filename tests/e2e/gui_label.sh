#!/usr/bin/env bash
# End-to-end at 1024x600: a stick figure drawn with the mouse in another
# style than gui_newuser.sh's (a stroke per limb from the body out, the
# character's left hand raised to touch the head's ring, the right arm bent
# back across the body, each leg from the root), labelled by "Suggest
# missing joints" from its strokes; at most two joints more than 10 canvas
# px from where they were drawn (the strokes' ends and corners as saved).
# Screenshots in OUT_DIR for a person to look at.
# Usage: gui_label.sh MOTIONSKETCH [OUT_DIR]
APP=$1 OUTDIR=${2:-}
source "$(dirname "$0")/gui_lib.sh"
start_blank_session

# The canvas's paper lies at x 321..751, y 159..429 in this window: the head a circle of radius 18.
drag $(ring 536 182 18)
drag $(seg 536,218 536,300)                   # the body, neck to root
drag $(seg 536,236 572,222 556,204)           # the left arm (screen right) raised, the hand on the head's ring
drag $(seg 536,236 506,262 562,276)           # the right arm bent back across the body
drag $(seg 536,300 550,340 556,384)           # the left leg from the root
drag $(seg 536,300 520,342 512,384)           # the right leg from the root
xdotool mousemove 1000 590; sleep 0.3
shot label_drawn
# Step 3, then Suggest (positions of the 1024x600 layout with step 1 open).
xdotool mousemove --sync 165 342; sleep 0.2; xdotool click 1; sleep 0.6
xdotool mousemove --sync 98 284; sleep 0.2; xdotool click 1; sleep 0.6
xdotool mousemove 1000 590; sleep 0.3
shot label_suggested
grep -q "Placed 16 joints" "$LOG" || fail "Suggest did not place the 16 joints: $(grep -i 'joint\|hands' "$LOG" | tail -2)"
xdotool key ctrl+s; sleep 1
cp "$SAVED" "$OUTDIR/label_figure.msketch.json" 2>/dev/null
python3 - "$SAVED" <<'PY' || fail "more than two joints to correct"
import json, sys
t = json.load(open(sys.argv[1]))["tpose"]
j, st = t["joints"], [[p[:2] for p in s["points"]] for s in t["strokes"]]
head, body, larm, rarm, lleg, rleg = st  # in the order drawn
d = lambda a, b: ((a[0] - b[0]) ** 2 + (a[1] - b[1]) ** 2) ** 0.5
def corner(ps):  # the point farthest from the chord of the polyline
    a, b = ps[0], ps[-1]
    l = d(a, b) or 1
    return max(ps, key=lambda p: abs((b[0] - a[0]) * (a[1] - p[1]) - (a[0] - p[0]) * (b[1] - a[1])) / l)
mean = lambda ps: (sum(p[0] for p in ps) / len(ps), sum(p[1] for p in ps) / len(ps))
meant = {"head": mean(head), "neck": body[0], "root": body[-1], "l_elbow": corner(larm), "l_wrist": larm[-1],
         "r_elbow": corner(rarm), "r_wrist": rarm[-1], "l_knee": corner(lleg), "l_ankle": lleg[-1],
         "r_knee": corner(rleg), "r_ankle": rleg[-1]}
off = {n: d(j[n], m) for n, m in meant.items()}
wrong = [n for n, v in off.items() if v > 10]
print("offsets (canvas px): " + ", ".join("%s %.0f" % (n, v) for n, v in off.items()) + "; to correct: %s" % wrong)
assert len(wrong) <= 2, wrong
PY
echo "labelled with at most two corrections: ok"
quit_app || fail "the program did not quit"
echo "PASS"
