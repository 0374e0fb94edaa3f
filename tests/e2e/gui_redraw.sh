#!/usr/bin/env bash
# End-to-end: editing by redrawing (issue 5) in the real window under Xvfb.
# Opens a sketch with bound trajectory lines, applies the best Find-motion
# result (--apply-result 0: retrieval + refinement), overdraws the middle of
# the left-wrist line with xdotool (press, move, release), and checks that
# the refined motion changed (--dump-motion writes each motion shown as BVH),
# that Ctrl+Z brings back the previous motion byte for byte and Ctrl+Shift+Z
# the edited one, that the edit changed only the frames it reported (the
# rest of the motion kept), that the refinement did not block the window,
# and that the sketch saved with Ctrl+S brings the edited motion back when
# the program opens it again.
# Usage: gui_redraw.sh MOTIONSKETCH SHARED_DIR TEST_DATA_DIR [OUT_DIR]
APP=$1 SHARED=$2 DATA=$3 OUTDIR=${4:-}
source "$(dirname "$0")/gui_lib.sh"
need import
start_xvfb
private_workdir
LOG=$WORK/app.log
import_shared_library
MOTION=$WORK/motion.bvh
SKETCH=$WORK/wave.msketch.json  # a copy: Ctrl+S below saves over it
cp "$DATA/wave.msketch.json" "$SKETCH"
cp "$SKETCH" "$WORK/original.msketch.json"

"$APP" --db "$DB" --open "$SKETCH" --apply-result 0 --dump-motion "$MOTION" --print-canvas-view \
  --recovery-file "$WORK/rec.json" --width 1600 --height 900 >"$LOG" 2>&1 &
APP_PID=$!
wait_window

writes() { grep -c "Motion written to" "$LOG"; }
wait_writes() {  # until the log has N motion writes (60 s)
  for _ in $(seq 1 600); do
    [ "$(writes)" -ge "$1" ] && { sleep 0.2; return 0; }
    kill -0 $APP_PID 2>/dev/null || fail "the program exited"
    sleep 0.1
  done
  fail "no refined motion #$1 within 60 s"
}

wait_writes 1
grep -q "Refined motion:" "$LOG" || fail "no refinement reported"
cp "$MOTION" "$WORK/m0.bvh"
"$APP" bvh check "$WORK/m0.bvh" >/dev/null || fail "the dumped motion is not a valid BVH"
shot redraw_0_applied

# Screen points of an overdraw: the wrist line from 25% to 75% of its points,
# raised by up to 90 canvas pixels in the middle.
read -r OX OY SX SY <<<"$(sed -n 's/^canvas view: screen = (\(.*\), \(.*\)) + canvas \* (\(.*\), \(.*\))$/\1 \2 \3 \4/p' "$LOG" | head -1)"
[ -n "$SY" ] || fail "no canvas view printed"
python3 - "$SKETCH" "$OX" "$OY" "$SX" "$SY" >"$WORK/stroke.txt" <<'PY'
import json, math, sys
d = json.load(open(sys.argv[1])); ox, oy, sx, sy = map(float, sys.argv[2:])
line = next(t["points"] for t in d["trajectories"] if t["joint"] == "l_wrist")
i0, i1 = len(line) // 4, 3 * len(line) // 4
for k in range(0, 25):
    u = k / 24; i = i0 + u * (i1 - i0)
    a, b = line[int(math.floor(i))], line[min(int(math.floor(i)) + 1, len(line) - 1)]
    f = i - math.floor(i)
    x, y = a[0] + f * (b[0] - a[0]), a[1] + f * (b[1] - a[1]) - 90 * math.sin(math.pi * u)
    print(round(ox + sx * x), round(oy + sy * y))
PY
read -r X Y <<<"$(head -1 "$WORK/stroke.txt")"
xdotool mousemove --sync "$X" "$Y"; sleep 0.2
xdotool mousedown 1; sleep 0.1
T0=$(date +%s.%N)
while read -r X Y; do xdotool mousemove "$X" "$Y"; sleep 0.02; done <"$WORK/stroke.txt"
sleep 0.1; xdotool mouseup 1
wait_writes 2
T1=$(date +%s.%N)
echo "overdraw -> new motion in $(python3 -c "print(round($T1 - $T0, 2))") s (incl. the 0.6 s stroke)"
cp "$MOTION" "$WORK/m1.bvh"
shot redraw_1_overdrawn
# The window kept drawing frames while the refinement ran on the worker.
LAST=$(grep "Refined motion:" "$LOG" | tail -1)
echo "$LAST"
FRAMES=$(echo "$LAST" | sed -n 's/.* \([0-9]*\) frames drawn meanwhile.*/\1/p')
[ -n "$FRAMES" ] && [ "$FRAMES" -ge 1 ] || fail "no frame was drawn while refining: $LAST"
python3 - "$WORK/m0.bvh" "$WORK/m1.bvh" <<'PY' || fail "the overdraw did not change the motion"
import sys
def frames(p):
    t = open(p).read().split("MOTION")[1].split("\n")
    return [list(map(float, l.split())) for l in t[3:] if l.strip()]
a, b = frames(sys.argv[1]), frames(sys.argv[2])
assert len(a) == len(b), (len(a), len(b))
# Channels are cm and degrees; an angle that wraps round is no change.
diff = max(min(abs(x - y), abs(abs(x - y) - 360)) for fa, fb in zip(a, b) for x, y in zip(fa, fb))
print("largest channel change after the overdraw: %.2f" % diff)
sys.exit(0 if diff > 1.0 else 1)
PY
# The edit changed the motion where the stroke is and kept the rest: the
# status line names the changed frames, and only as many frames, in one run,
# differ between the two motions.
RANGE=$(echo "$LAST" | sed -n 's/.*the edit changed frames \([0-9]*\)-\([0-9]*\), the rest kept.*/\1 \2/p')
[ -n "$RANGE" ] || fail "the status line does not say which frames the edit changed: $LAST"
python3 - "$WORK/m0.bvh" "$WORK/m1.bvh" $RANGE <<'PY' || fail "the overdraw changed frames outside the range it reported"
import sys
def frames(p):
    t = open(p).read().split("MOTION")[1].split("\n")
    return [l.split() for l in t[3:] if l.strip()]
a, b = frames(sys.argv[1]), frames(sys.argv[2])
first, last = int(sys.argv[3]), int(sys.argv[4])
changed = [i for i, (fa, fb) in enumerate(zip(a, b)) if fa != fb]
print("frames changed: %d of %d, in one run: %s; reported %d-%d" %
      (len(changed), len(a), changed == list(range(changed[0], changed[-1] + 1)), first, last))
sys.exit(0 if changed and len(changed) <= last - first + 1 < len(a) and
         changed == list(range(changed[0], changed[-1] + 1)) else 1)
PY

xdotool key ctrl+z
wait_writes 3
cmp -s "$MOTION" "$WORK/m0.bvh" || fail "Ctrl+Z did not restore the previous motion"
echo "undo: motion restored"
shot redraw_2_undone
xdotool key ctrl+shift+z
wait_writes 4
cmp -s "$MOTION" "$WORK/m1.bvh" || fail "Ctrl+Shift+Z did not bring back the edited motion"
echo "redo: edited motion back"
# Both restorations came from the kept motions, not from refining again.
[ "$(grep -c 'Refined motion:' "$LOG")" = 2 ] || fail "undo / redo refined again: $(grep 'Refined motion:' "$LOG")"
# Ctrl+S saves the sketch with the overdrawn (raised) wrist line.
xdotool key ctrl+s; sleep 1
python3 - "$WORK/original.msketch.json" "$SKETCH" <<'PY' || fail "the saved sketch does not hold the overdrawn line"
import json, sys
a = next(t for t in json.load(open(sys.argv[1]))["trajectories"] if t["joint"] == "l_wrist")["points"]
b = next(t for t in json.load(open(sys.argv[2]))["trajectories"] if t["joint"] == "l_wrist")["points"]
print("wrist line: %d points before, %d after; top %.0f -> %.0f" % (len(a), len(b), min(p[1] for p in a), min(p[1] for p in b)))
sys.exit(0 if min(p[1] for p in b) < min(p[1] for p in a) - 40 else 1)
PY
# The sketch was saved with its motion: the program, closed and started
# again on the saved sketch, shows the edited motion at once, byte for byte,
# without refining anything.
python3 - "$SKETCH" <<'PY' || fail "the saved sketch holds no motion"
import json, os, sys
m = json.load(open(sys.argv[1])).get("motion")
assert m, "no motion key"
print("saved motion: %s frames %d-%d, %d frames, positions of %s; sketch file %d KB" %
      (m["clip"], m["start_frame"], m["end_frame"], len(m["frames"]), m["position_joints"], os.path.getsize(sys.argv[1]) // 1024))
PY
kill $APP_PID; wait $APP_PID 2>/dev/null
LOG=$WORK/app_reopened.log
MOTION=$WORK/reopened.bvh
"$APP" --db "$DB" --open "$SKETCH" --dump-motion "$MOTION" --recovery-file "$WORK/rec2.json" \
  --width 1600 --height 900 >"$LOG" 2>&1 &
APP_PID=$!
wait_window
wait_writes 1
grep -q "Showing the motion saved with the sketch" "$LOG" || fail "the saved motion was not shown"
cmp -s "$MOTION" "$WORK/m1.bvh" || fail "the motion shown after opening the sketch again is not the edited one"
[ "$(grep -c 'Refined motion:' "$LOG")" = 0 ] || fail "opening the sketch refined again: $(grep 'Refined motion:' "$LOG")"
echo "reopened: the edited motion shows again, byte for byte, nothing refined"
shot redraw_3_reopened
echo "screenshots in $OUTDIR"
echo "PASS"
