#!/usr/bin/env bash
# End-to-end: the Glove tab tried as a new user would, under Xvfb. The
# virtual glove's index-finger sliders raise the puppet's arm (the 3D view
# changes); on the Tables page a coefficient edit moves the figure, the
# tables are saved as JSON (the edit in the file) and Undo brings the figure
# back; on the Learn page three pairs (hand pose + library frame) are added
# and a table learnt (the fit report shown); then a take is recorded while
# the tracker is lowered, stopped, saved into the library (a valid BVH, one
# clip more) and used as the Search tab's query (clips ranked for it). The
# figure dragged down in the 3D view lowers the tracker.
# Screenshots in OUT_DIR.
# Usage: gui_glove.sh MOTIONSKETCH SHARED_DIR [OUT_DIR]
APP=$1 SHARED=$2 OUTDIR=${3:-}
T0=$(date +%s.%N); tick() { echo "[$(python3 -c "print(round($(date +%s.%N)-$T0,1))") s] $*"; }
source "$(dirname "$0")/gui_lib.sh"
need import
need convert
start_xvfb
private_workdir
LOG=$WORK/app.log
DB=$WORK/library.sqlite
[ -d "$SHARED/data/bandai-namco-1/data" ] || { echo "SKIP: shared motion data absent (the take is searched against it)"; exit 77; }
"$APP" library import "$SHARED/data/bandai-namco-1/data" --db "$DB" >/dev/null 2>&1 || fail "library import failed"
before=$("$APP" library info --db "$DB" --json | python3 -c 'import json,sys; print(json.load(sys.stdin)["clips"])')

"$APP" --db "$DB" --recovery-file "$WORK/rec.json" --width 1600 --height 900 --tab glove >"$LOG" 2>&1 &
APP_PID=$!
tick start; wait_window; tick window
shot() { import -window root "$OUTDIR/$1.png" 2>/dev/null || fail "screenshot $1"; }
# Move, let a frame see the hover, then click (a press in the same frame as the move can be lost).
click() { xdotool mousemove "$1" "$2"; sleep 0.15; xdotool click 1; sleep 0.35; }
# Ctrl+click on an ImGui slider types its value.
set_slider() {
  xdotool mousemove "$1" "$2" keydown ctrl click 1 keyup ctrl; sleep 0.3
  xdotool key ctrl+a; xdotool type -- "$3"; sleep 0.3; xdotool key Return; sleep 0.4
}
# A digest of the 3D view's figure area (x 1160..1580, y 150..760) of a screenshot.
view_crop() { convert "$1" -crop 420x610+1160+150 +repage rgb:- | md5sum | cut -d' ' -f1; }
shot glove_start
click 132 402           # index, base joint: the slider's right end (90)
click 264 402           # index, tip joint
sleep 0.6
shot glove_index_curled
[ "$(view_crop "$OUTDIR/glove_start.png")" != "$(view_crop "$OUTDIR/glove_index_curled.png")" ] ||
  fail "curling the index finger did not move the figure in the 3D view"

# Tables page (puppet mode): UpperArm_L x, its initial value to 100 degrees (the curled index's -180 + 100).
# (The table buttons take two rows in the 330 px panel: Redo wraps.)
click 111 111
sleep 0.5
shot glove_tables
set_slider 112 701 100
sleep 0.4
shot glove_table_edited
[ "$(view_crop "$OUTDIR/glove_tables.png")" != "$(view_crop "$OUTDIR/glove_table_edited.png")" ] ||
  fail "editing the table's initial value did not move the figure"
TABLES=$WORK/tables.mapping.json
set_slider 112 769 "$TABLES"   # the file field (Ctrl+click types into it too)
click 89 800            # Save
[ -f "$TABLES" ] || fail "the tables were not saved to $TABLES"
python3 - "$TABLES" <<'PY' || fail "the saved tables do not hold the edit"
import json, sys
m = json.load(open(sys.argv[1]))
assert m["format"] == "motionsketch.puppet_mapping" and len(m["tables"]) == 2, m.keys()
assert m["tables"][0]["rows"]["UpperArm_L"]["x"][10] == 100, m["tables"][0]["rows"]["UpperArm_L"]
PY
click 240 209           # Undo
sleep 0.4
shot glove_table_undone
[ "$(view_crop "$OUTDIR/glove_tables.png")" == "$(view_crop "$OUTDIR/glove_table_undone.png")" ] ||
  fail "Undo did not bring the figure back"

# Learn page: three pairs (open hand / frame 0, index curled / frame 60, fist / frame 120), then learn.
click 172 111
sleep 0.4
click 53 447            # Open hand
click 44 478            # Add pair
set_slider 119 240 60   # target frame 60
click 132 323; click 264 323   # index curled
click 44 478            # Add pair
set_slider 119 240 120
click 123 447           # Fist
click 44 478            # Add pair
shot glove_pairs
click 54 540            # Learn table
sleep 0.5
shot glove_learnt; tick learnt
grep -q "Pair 3 added" "$LOG" || fail "three pairs were not added"
grep -q "Learnt table \"limbs\": 3 pairs: RMS [0-9.]* deg, max [0-9.]* deg" "$LOG" || fail "no fit report after learning"

# Perform page, marionette: record while lowering the tracker, save, search.
click 43 111
xdotool mousemove 700 700; sleep 0.2; xdotool key t; sleep 0.4   # T: the next table (puppet mode)
grep -q "Table: spread" "$LOG" || fail "the T key did not switch to the next table"
click 105 142           # Marionette
click 53 526            # Open hand
sleep 0.6
# The figure dragged down in the 3D view (a press on it grabs the tracker; the plane faces the camera).
xdotool mousemove 1359 357; sleep 0.2; xdotool mousedown 1; sleep 0.2
for i in 1 2 3 4 5 6; do xdotool mousemove 1359 $((357 + 15 * i)); sleep 0.1; done
xdotool mouseup 1; sleep 0.4
shot glove_dragged
dragged=$(grep -o "Tracker dragged to [-0-9]*, [0-9]*, [-0-9]* cm" "$LOG" | tail -1)
[ -n "$dragged" ] || fail "dragging the figure did not move the tracker"
y=$(echo "$dragged" | sed 's/.*to [-0-9]*, \([0-9]*\),.*/\1/')
[ "$y" -lt 100 ] || fail "dragging the figure down left the tracker at $y cm (from 110): $dragged"
click 40 313            # Record
sleep 1.5
set_slider 119 615 45   # lower the tracker to 45 cm: the figure squats
sleep 1.5
click 40 313            # Stop
shot glove_stopped; tick stopped
grep -q "error" "$LOG" && fail "errors while recording: $(cat "$LOG")"
click 80 407            # Save take to library
sleep 1.5
shot glove_saved
click 235 407           # Search with this take
sleep 3
shot glove_search; tick searched
kill $APP_PID 2>/dev/null; wait $APP_PID 2>/dev/null; APP_PID=
take=$(dirname "$DB")/takes/glove_take.bvh
[ -f "$take" ] || fail "no take written at $take: $(cat "$LOG")"
"$APP" bvh check "$take" --json | python3 -c 'import json,sys; f=json.load(sys.stdin)["files"][0]; assert f["ok"] and f["joints"] == 22 and f["frames"] >= 60, f' ||
  fail "the take is not a 22-joint BVH of 2 s or more"
after=$("$APP" library info --db "$DB" --json | python3 -c 'import json,sys; print(json.load(sys.stdin)["clips"])')
[ "$after" -eq $((before + 1)) ] || fail "the library has $after clips, expected $((before + 1))"
grep -q "Saved the take \"glove_take\"" "$LOG" || fail "no save message: $(cat "$LOG")"
grep -q "Search: [0-9]* clips ranked for take .*glove_take.bvh" "$LOG" || fail "the Search tab did not rank clips for the take: $(cat "$LOG")"
echo "screenshots in $OUTDIR"
echo "PASS"
