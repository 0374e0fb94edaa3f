#!/usr/bin/env bash
# End-to-end: screenshots of the real program under Xvfb. Each side tab with
# a sketch and the real library open must give a picture that is not blank;
# a broken and a foreign sketch file must open with an error in the window
# (exit 0, no crash), and the error must name the file and field.
# Usage: gui_screens.sh MOTIONSKETCH SHARED_DIR TEST_DATA_DIR [OUT_DIR]
APP=$1 SHARED=$2 DATA=$3 OUTDIR=${4:-}
source "$(dirname "$0")/gui_lib.sh"
start_xvfb
private_workdir
LOG=$WORK/app.log
DB=$WORK/library.sqlite
if [ -d "$SHARED/data/bandai-namco-1/data" ]; then
  "$APP" library import "$SHARED/data/bandai-namco-1/data" --db "$DB" >/dev/null 2>&1 || fail "library import failed"
else
  echo "note: shared motion data absent; screenshots use an empty library"
fi

shot() {  # name, then program arguments
  local name=$1; shift
  "$APP" --db "$DB" --recovery-file "$WORK/rec.json" --width 1600 --height 900 --screenshot "$OUTDIR/$name.png" \
    --quit-after-frames 8 "$@" >"$LOG" 2>&1
  local rc=$?
  [ $rc = 0 ] || fail "$name: exit status $rc"
  [ -f "$OUTDIR/$name.png" ] || fail "$name: no screenshot written"
  read -r W H STD COLOURS <<<"$(png_stats "$OUTDIR/$name.png")"
  echo "$name: ${W}x${H} stddev $STD, $COLOURS colours"
  [ "$W" = 1600 ] && [ "$H" = 900 ] || fail "$name: screenshot is ${W}x${H}, expected the 1600x900 window"
  python3 -c "import sys; sys.exit(0 if float('$STD') > 20 and int('$COLOURS') > 200 else 1)" ||
    fail "$name: screenshot looks blank (stddev $STD, $COLOURS colours)"
}

for tab in sketch glove script search; do
  shot "tab_$tab" --open "$DATA/wave.msketch.json" --tab $tab
done
if [ -d "$SHARED/data/bandai-namco-1/data" ]; then
  # The Search tab ranks clips for a query and shows walks first for a walk.
  shot search_walk --tab search --search-query dataset-1_walk_normal_001
  grep -q "Search: [0-9]* clips ranked for dataset-1_walk_normal_001" "$LOG" || fail "the Search tab did not rank clips: $(cat "$LOG")"
  # A take outside the library (a BVH file) as the query: walks come first.
  shot search_take --tab search --search-query "$SHARED/data/bandai-namco-1/data/dataset-1_walk_happy_001.bvh"
  grep -q "Search: [0-9]* clips ranked for take .*dataset-1_walk_happy_001.bvh" "$LOG" ||
    fail "the Search tab did not rank clips for a take file: $(cat "$LOG")"
  # A broken take names the file.
  printf 'HIERARCHY\nROOT Hips\n{\n' >"$WORK/broken_take.bvh"
  shot search_broken_take --tab search --search-query "$WORK/broken_take.bvh"
  grep -q "Search: .*broken_take.bvh" "$LOG" || fail "a broken take gave no error naming it: $(cat "$LOG")"
  # Three frames of a clip, as key poses, are found at least in that clip.
  shot keypose_walk --tab search --key-poses dataset-1_walk_normal_001:10,40,70
  grep -q "Key-pose search: [1-9][0-9]* clips hold the 3 key poses in order" "$LOG" ||
    fail "the key-pose match found nothing for a clip's own frames: $(cat "$LOG")"
  # The sketch's initial and closing figures as key poses: Find motion on the
  # sketch, its best result's end frames, matched at least in that clip.
  shot keypose_sketch --tab search --open "$DATA/wave.msketch.json" --key-poses sketch
  grep -q "Key-pose search: [1-9][0-9]* clips hold the 2 key poses in order" "$LOG" ||
    fail "key poses from the sketch figures found nothing: $(cat "$LOG")"
fi
shot new_sketch --export-canvas "$OUTDIR/new_canvas.png"
# The canvas must show the sketch's figures: the exported canvas of the
# opened sketch has far more distinct colours (ink of three layers,
# joints, trajectories) than the empty paper of a new sketch.
shot canvas_export --open "$DATA/wave.msketch.json" --export-canvas "$OUTDIR/wave_canvas.png" --export-exr "$OUTDIR/view.exr"
read -r CW CH _ WAVE_COLOURS <<<"$(png_stats "$OUTDIR/wave_canvas.png")"
read -r _ _ _ NEW_COLOURS <<<"$(png_stats "$OUTDIR/new_canvas.png")"
echo "canvas export: ${CW}x${CH}, $WAVE_COLOURS colours with the sketch, $NEW_COLOURS on empty paper"
[ "$CW" -lt 1600 ] && [ "$CW" -gt 300 ] || fail "canvas export is ${CW} wide: not the canvas panel"
[ "$WAVE_COLOURS" -gt $((NEW_COLOURS * 2)) ] || fail "the opened sketch's ink does not show on the canvas"
python3 -c "import sys; d=open('$OUTDIR/view.exr','rb').read(); sys.exit(0 if d[:4]==b'\x76\x2f\x31\x01' and all(c in d for c in (b'jointId', b'Z\0', b'R\0', b'A\0')) else 1)" ||
  fail "the 3D view EXR is missing or lacks its channels"
# A sketch whose closing figure lies 2.5 canvas widths right of the canvas
# (a dash drawn from its start pose's place) opens with every joint of its
# three figures inside the canvas panel.
python3 - "$DATA/wave.msketch.json" "$WORK/far.msketch.json" <<'PY'
import json, sys
d = json.load(open(sys.argv[1]))
dx = 2.5 * d["canvas"]["width"]
for name, p in d["closing"]["joints"].items():
    p[0] += dx
for st in d["closing"].get("strokes", []):
    for p in st["points"]:
        p[0] += dx
json.dump(d, open(sys.argv[2], "w"))
PY
shot far_drawing --open "$WORK/far.msketch.json" --print-canvas-view
grep -q "the drawing reaches beyond the canvas" "$LOG" || fail "the far drawing was not fitted: $(cat "$LOG")"
python3 - "$WORK/far.msketch.json" "$LOG" <<'PY' || fail "a joint of the far drawing lies outside the canvas panel: $(grep 'canvas view' "$LOG")"
import json, re, sys
d = json.load(open(sys.argv[1]))
m = re.search(r"canvas view: screen = \(([-\d.]+), ([-\d.]+)\) \+ canvas \* \(([-\d.]+), ([-\d.]+)\)", open(sys.argv[2]).read())
x0, y0, sx, sy = map(float, m.groups())
xs = [x0 + sx * p[0] for f in ("tpose", "initial", "closing") for p in d[f]["joints"].values()]
ys = [y0 + sy * p[1] for f in ("tpose", "initial", "closing") for p in d[f]["joints"].values()]
print("far drawing on screen: x %.0f..%.0f, y %.0f..%.0f" % (min(xs), max(xs), min(ys), max(ys)))
# The canvas panel lies between the workflow column and the 3D view of the 1600x900 window.
sys.exit(0 if min(xs) > 320 and max(xs) < 1140 and min(ys) > 20 and max(ys) < 880 else 1)
PY
shot broken --open "$DATA/broken.msketch.json"
grep -q "broken.msketch.json" "$LOG" && grep -q "initial.joints.l_knee" "$LOG" ||
  fail "the broken file's error does not name the file and field: $(cat "$LOG")"
shot foreign --open "$DATA/foreign.msketch.json"
grep -q "Could not open" "$LOG" || fail "a foreign JSON file was not reported"
shot missing --open "$WORK/does-not-exist.msketch.json"
grep -q "does-not-exist" "$LOG" || fail "a missing file was not reported"
echo "screenshots in $OUTDIR"
echo "PASS"
