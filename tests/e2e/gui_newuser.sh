#!/usr/bin/env bash
# End-to-end, a new user's walk at 1024x600: a stick figure drawn with the
# mouse on the T-pose layer, step 3, "Suggest missing joints" labels all 16
# joints from the strokes (the character's left on the screen's right),
# at most two of them off the drawing's visible places; Flip turns the
# figure's facing round and Ctrl+Z brings it back;
# Save As confirms on a quick Enter tap; Export goes through the folder
# browser. Screenshots in OUT_DIR for a person to look at.
# Usage: gui_newuser.sh MOTIONSKETCH [OUT_DIR]
APP=$1 OUTDIR=${2:-}
source "$(dirname "$0")/gui_lib.sh"
start_blank_session
import -window root "$OUTDIR/newuser_1024x600.png" 2>/dev/null

# The canvas's paper lies at x 321..751, y 159..429 in this window: a figure in its middle.
drag $(ring 536 184 16)
drag $(python3 -c "print(' '.join('536,%d' % y for y in range(216, 276, 4)))")
drag $(python3 -c "print(' '.join('%d,230' % x for x in range(470, 604, 6)))")
drag 514,345 519,330 524,315 529,300 533,285 536,275 539,285 543,300 548,315 553,330 558,345
# Step 3, then Suggest (positions of the 1024x600 layout with step 1 open).
xdotool mousemove --sync 165 342; sleep 0.2; xdotool click 1; sleep 0.6
xdotool mousemove --sync 98 284; sleep 0.2; xdotool click 1; sleep 0.6
xdotool mousemove 1000 590; sleep 0.3
import -window root "$OUTDIR/newuser_suggested.png" 2>/dev/null
grep -q "Placed 16 joints" "$LOG" || fail "Suggest did not place the 16 joints of the T-pose: $(grep -i 'joint\|hands' "$LOG" | tail -2)"
xdotool key ctrl+s; sleep 1
python3 - "$SAVED" <<'PY' || fail "the suggested T-pose joints are not where the figure's parts are"
import json, sys
j = json.load(open(sys.argv[1]))["tpose"]["joints"]
need = ["root", "spine", "neck", "head", "l_shoulder", "l_elbow", "l_wrist", "r_shoulder", "r_elbow", "r_wrist",
        "l_hip", "l_knee", "l_ankle", "r_hip", "r_knee", "r_ankle"]
missing = [n for n in need if n not in j]
assert not missing, missing
x = lambda n: j[n][0]
y = lambda n: j[n][1]
print("head y %.0f  wrists x %.0f / %.0f  ankles y %.0f / %.0f  root y %.0f" % (y("head"), x("l_wrist"), x("r_wrist"), y("l_ankle"), y("r_ankle"), y("root")))
assert x("l_wrist") > x("root") > x("r_wrist"), "the character's left hand on the screen's right"
assert x("l_ankle") > x("r_ankle")
assert y("head") < y("neck") < y("spine") < y("root") < y("l_knee") < y("l_ankle"), "head to feet, top to bottom"
assert abs(y("l_wrist") - y("r_wrist")) < 0.05 * (y("l_ankle") - y("head")), "T-pose hands level"
PY
echo "suggest on the T-pose: ok"
# At most two corrections: the joints with a place a person can see on this ink as saved (the head circle's
# centre, the body line's top, where the body meets the legs, the lines' ends, the legs' middles), each within
# 10 canvas px of it. Shoulders, elbows and hips on straight lines have no drawn place: only their order is
# checked above.
python3 - "$SAVED" <<'PY' || fail "more than two joints to correct on the drawn T-pose"
import json, sys
t = json.load(open(sys.argv[1]))["tpose"]
j, st = t["joints"], [[p[:2] for p in s["points"]] for s in t["strokes"]]
head, body, arms, legs = st  # in the order drawn
mean = lambda ps: (sum(p[0] for p in ps) / len(ps), sum(p[1] for p in ps) / len(ps))
apex = min(range(len(legs)), key=lambda i: legs[i][1])
def half(ps):  # the point halfway along the polyline
    seg = [((ps[i + 1][0] - ps[i][0]) ** 2 + (ps[i + 1][1] - ps[i][1]) ** 2) ** 0.5 for i in range(len(ps) - 1)]
    left = sum(seg) / 2
    for i, l in enumerate(seg):
        if left <= l:
            u = left / l if l else 0
            return (ps[i][0] + u * (ps[i + 1][0] - ps[i][0]), ps[i][1] + u * (ps[i + 1][1] - ps[i][1]))
        left -= l
    return ps[-1]
meant = {"head": [mean(head)], "neck": [min(body, key=lambda p: p[1])],
         "root": [max(body, key=lambda p: p[1]), legs[apex]],  # the body's end or the legs' apex: either is fine
         "l_wrist": [max(arms)], "r_wrist": [min(arms)], "l_ankle": [max(legs[0], legs[-1])],
         "r_ankle": [min(legs[0], legs[-1])]}
left, right = (legs[apex:], legs[:apex + 1]) if legs[-1][0] > legs[0][0] else (legs[:apex + 1], legs[apex:])
meant["l_knee"], meant["r_knee"] = [half(left)], [half(right)]
d = lambda a, b: ((a[0] - b[0]) ** 2 + (a[1] - b[1]) ** 2) ** 0.5
off = {n: min(d(j[n], m) for m in ms) for n, ms in meant.items()}
wrong = [n for n, v in off.items() if v > 10]
print("body end %s, legs' apex %s, root at %s" % (max(body, key=lambda p: p[1]), legs[apex], j["root"]))
print("offsets (canvas px): " + ", ".join("%s %.0f" % (n, v) for n, v in off.items()) + "; to correct: %s" % wrong)
assert len(wrong) <= 2, wrong
PY
echo "at most two corrections: ok"

# Facing: the program says it reads the figure facing you; Flip swaps left and right (undoable).
import -window root "$OUTDIR/newuser_facing.png" 2>/dev/null
xdotool mousemove --sync 176 346; sleep 0.2; xdotool click 1; sleep 0.6
xdotool mousemove 1000 590; sleep 0.3
import -window root "$OUTDIR/newuser_flipped.png" 2>/dev/null
grep -q "Flipped the .*: it faces away from you" "$LOG" || fail "Flip did not turn the figure away"
xdotool key ctrl+s; sleep 1
sides() { python3 -c "import json,sys; j=json.load(open(sys.argv[1]))['tpose']['joints']; print('front' if j['l_wrist'][0] > j['r_wrist'][0] and j['l_ankle'][0] > j['r_ankle'][0] else 'back')" "$SAVED"; }
[ "$(sides)" = back ] || fail "after Flip the character's left is still on the screen's right"
xdotool key ctrl+z; sleep 0.6; xdotool key ctrl+s; sleep 1
[ "$(sides)" = front ] || fail "Ctrl+Z did not undo the flip"
echo "facing flip and undo: ok"

# Save As: the name typed, a quick tap of Enter confirms.
xdotool key ctrl+shift+s; sleep 0.8
xdotool key ctrl+a; xdotool type --delay 40 "$WORK/again"; sleep 0.2
xdotool key Return; sleep 1
[ -f "$WORK/again.msketch.json" ] || fail "Save As did not confirm on Enter"
echo "save as on Enter: ok"

# Export: File > Export canvas PNG... opens the folder browser.
xdotool mousemove --sync 24 12; xdotool click 1; sleep 0.5
xdotool mousemove --sync 80 131; xdotool click 1; sleep 0.8
import -window root "$OUTDIR/newuser_export.png" 2>/dev/null
xdotool key ctrl+a; xdotool type --delay 40 "$WORK/canvas.png"; sleep 0.2
xdotool key Return; sleep 1.2
[ -f "$WORK/canvas.png" ] || fail "Export through the browser wrote no canvas.png"
echo "export through the browser: ok"
quit_without_asking || fail "the program did not quit (everything was saved)"
echo "PASS"
