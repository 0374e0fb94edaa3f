#!/usr/bin/env bash
# End-to-end: Cancel during Apply stops the refinement itself (issue 25).
# Opens the wave sketch with the best result applied (--apply-result 0; that
# first refinement runs while the window opens), clicks Unapply, then Apply,
# and clicks Cancel as soon as it is drawn: tests/e2e/x_pixels.py watches
# the button's place on the screen (the refinement lasts about half a second
# on an idle machine, too short for a screenshot file or a log line). The
# refinement job must then end on its own cancel (the log's "refinement
# stopped on cancel after N ms"), and no refined motion may be installed.
# When the refinement still wins the race, Unapply and Apply are tried again
# (3 attempts); losing all of them fails.
# Screenshots in OUT_DIR. Skips (77) without the shared motion data.
# Usage: gui_cancel.sh MOTIONSKETCH SHARED_DIR TEST_DATA_DIR [OUT_DIR]
APP=$1 SHARED=$2 DATA=$3 OUTDIR=${4:-}
source "$(dirname "$0")/gui_lib.sh"
need import
start_xvfb
private_workdir
LOG=$WORK/app.log
import_shared_library
cp "$DATA/wave.msketch.json" "$WORK/wave.msketch.json"
"$APP" --db "$DB" --open "$WORK/wave.msketch.json" --apply-result 0 --recovery-file "$WORK/rec.json" \
  --width 1024 --height 600 >"$LOG" 2>&1 &
APP_PID=$!
wait_window
PIXELS=(python3 "$(dirname "$0")/x_pixels.py")

# This window's layout (step 5, Find motion): Apply right of Find motion;
# Cancel right of the progress bar on the next line, where Unapply's line
# starts once the motion is refined. Rectangles: x0 y0 x1 y1.
APPLY_X=150 APPLY_Y=233 APPLY_BOX="140 228 170 238"
CANCEL_X=231 CANCEL_Y=264 CANCEL_BOX="225 258 240 270"
UNAPPLY_X=52 UNAPPLY_Y=264
refined() { grep -c "Refined motion:" "$LOG"; }

wait_log "Refined motion:" 120 || fail "the start-up Apply did not refine within 120 s"
shot cancel_0_applied
count() { grep -c "$1" "$LOG"; }
cancelled=
for attempt in 1 2 3; do
  before=$(refined) presses=$(count "Apply cancelled")
  if ! "${PIXELS[@]}" wait-button $APPLY_BOX 0 >/dev/null; then  # applied: Unapply first
    xdotool mousemove --sync "$UNAPPLY_X" "$UNAPPLY_Y" click 1
    "${PIXELS[@]}" wait-button $APPLY_BOX 10 >/dev/null || fail "Unapply did not bring back the Apply button"
  fi
  "${PIXELS[@]}" wait-button $CANCEL_BOX 0 >/dev/null && fail "a button is at Cancel's place before Apply"
  # The watcher starts before Apply is clicked and clicks Cancel the moment it shows.
  coproc WATCH { "${PIXELS[@]}" click-when-button $CANCEL_BOX "$CANCEL_X" "$CANCEL_Y" 10; }
  read -r -t 20 ready <&"${WATCH[0]}"; [ "$ready" = ready ] || fail "the pixel watcher did not start"
  xdotool mousemove --sync "$APPLY_X" "$APPLY_Y" click 1
  read -r -t 20 drawn <&"${WATCH[0]}"
  wait "$WATCH_PID" || fail "Apply drew no Cancel button within 10 s"
  # Until the job ends: on the cancel (its log line), or refined (Cancel came late).
  for _ in $(seq 1 200); do
    grep -q "refinement stopped on cancel" "$LOG" && break
    [ "$(refined)" -gt "$before" ] && break
    sleep 0.05
  done
  if grep -q "refinement stopped on cancel" "$LOG"; then
    echo "attempt $attempt: Cancel $drawn; the job stopped on it"
    cancelled=1
    break
  fi
  # Lost the race: refined first, or (rarely) the job ended between the click and its frame.
  echo "attempt $attempt: the refinement ended before Cancel landed (Cancel $drawn;" \
    "pressed: $([ "$(count "Apply cancelled")" -gt "$presses" ] && echo yes || echo no)); again"
done
[ -n "$cancelled" ] || fail "3 attempts: the refinement always ended before Cancel was clicked"
shot cancel_1_cancelled
grep -q "Apply cancelled" "$LOG" || fail "the Cancel button was not pressed (no 'Apply cancelled' message)"
sleep 0.5  # (a refined motion would be installed within a frame)
[ "$(refined)" -gt "$before" ] && fail "a refined motion was installed after Cancel"
grep "refinement stopped on cancel" "$LOG"
# The window after Cancel: the motion as found, Apply offered again.
"${PIXELS[@]}" wait-button $APPLY_BOX 5 >/dev/null || fail "no Apply button after Cancel"
shot cancel_2_after
quit_app
echo "PASS"
