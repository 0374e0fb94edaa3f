#!/usr/bin/env bash
# End-to-end: Cancel during Apply stops the refinement itself (issue 25).
# Opens the wave sketch and applies the best result (--apply-result 0);
# while "Refining the motion to your sketch..." shows, the Cancel button is
# clicked with xdotool. The refinement job must then end on its own cancel
# (the log's "refinement stopped on cancel after N ms"), no refined motion
# may be installed.
# Screenshots in OUT_DIR. Skips (77) without the shared motion data.
# Usage: gui_cancel.sh MOTIONSKETCH SHARED_DIR TEST_DATA_DIR [OUT_DIR]
APP=$1 SHARED=$2 DATA=$3 OUTDIR=${4:-}
source "$(dirname "$0")/gui_lib.sh"
need import
[ -d "$SHARED/data/bandai-namco-1/data" ] || { echo "SKIP: shared motion data absent"; exit 77; }
start_xvfb
private_workdir
LOG=$WORK/app.log
DB=$WORK/library.sqlite
cp "$DATA/wave.msketch.json" "$WORK/wave.msketch.json"
"$APP" library import "$SHARED/data/bandai-namco-1/data" --db "$DB" >/dev/null 2>&1 || fail "library import failed"
"$APP" --db "$DB" --open "$WORK/wave.msketch.json" --apply-result 0 --recovery-file "$WORK/rec.json" \
  --width 1024 --height 600 >"$LOG" 2>&1 &
APP_PID=$!
wait_window
shot() { import -window root "$OUTDIR/$1.png" 2>/dev/null || fail "screenshot $1"; echo "screenshot $OUTDIR/$1.png"; }

# The Cancel button sits right of the progress bar in step 5 (this window's layout).
CANCEL_X=231 CANCEL_Y=264
for _ in $(seq 1 300); do
  grep -q "Refining .* to the sketch" "$LOG" && break
  sleep 0.05
done
grep -q "Refining .* to the sketch" "$LOG" || fail "Apply did not start a refinement"
# (The refinement takes about 2-4 s here: the click comes first, the screenshots after.)
xdotool mousemove --sync "$CANCEL_X" "$CANCEL_Y"; xdotool click 1
if grep -q "Refined motion:" "$LOG" && ! grep -q "Apply cancelled" "$LOG"; then
  echo "SKIP: the refinement finished before Cancel could be clicked"; exit 77
fi
for _ in $(seq 1 100); do
  grep -q "refinement stopped on cancel" "$LOG" && break
  grep -q "Refined motion:" "$LOG" && break
  sleep 0.1
done
shot cancel_1_cancelled
grep -q "Apply cancelled" "$LOG" || fail "the Cancel button was not pressed (no 'Apply cancelled' message)"
grep -q "refinement stopped on cancel" "$LOG" || fail "the refinement job did not stop on Cancel"
grep -q "Refined motion:" "$LOG" && fail "a refined motion was installed after Cancel"
grep "refinement stopped on cancel" "$LOG"
# The window after Cancel: the motion as found, Apply offered again.
shot cancel_2_after
xdotool key ctrl+q; sleep 0.5
for _ in $(seq 1 50); do kill -0 $APP_PID 2>/dev/null || break; sleep 0.1; done
kill -0 $APP_PID 2>/dev/null && { xdotool key Right Return; sleep 0.5; }
APP_PID=
echo "PASS"
