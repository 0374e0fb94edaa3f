#!/usr/bin/env bash
# End-to-end: the Search tab's Search button runs on a worker. The library's
# stored histograms are deleted first, so the search must compute them (the
# index build, 174 clips): the tab shows a progress bar while the window keeps
# drawing, then the ranked clips. Screenshots in OUT_DIR.
# Usage: gui_search.sh MOTIONSKETCH SHARED_DIR [OUT_DIR]
APP=$1 SHARED=$2 OUTDIR=${3:-}
source "$(dirname "$0")/gui_lib.sh"
need import
need sqlite3
start_xvfb
private_workdir
LOG=$WORK/app.log
import_shared_library
sqlite3 "$DB" "DELETE FROM clip_data WHERE kind LIKE 'histogram%'" || fail "could not drop the stored histograms"

"$APP" --db "$DB" --recovery-file "$WORK/rec.json" --width 1600 --height 900 --tab search >"$LOG" 2>&1 &
APP_PID=$!
wait_window
click() { xdotool mousemove "$1" "$2" click 1; sleep 0.4; }
# Under load a click can land before the combo's list is drawn: pick the
# clip again (up to 3 times) while the program says no clip is picked.
for try in 1 2 3; do
  click 164 163; sleep 1   # the query clip's combo
  click 164 190; sleep 1   # its first clip
  shot before_search
  click 164 256            # Search
  shot search_running
  sleep 0.5
  [ "$(grep -c 'Pick a query clip first' "$LOG")" -lt "$try" ] && break
done
for _ in $(seq 1 300); do grep -q "Search: [0-9]* clips ranked" "$LOG" && break; sleep 0.1; done
sleep 0.5
shot search_done
kill $APP_PID 2>/dev/null; wait $APP_PID 2>/dev/null; APP_PID=
grep -q "Search: 50 clips ranked for dataset-1_" "$LOG" || fail "the Search button ranked no clips: $(cat "$LOG")"
stored=$(sqlite3 "$DB" "SELECT count(*) FROM clip_data WHERE kind = 'histogram32-default'")
[ "$stored" -ge 170 ] || fail "the search stored histograms of $stored clips, expected every clip's"
# The left panel below the Search button (y 330..700): empty before Search
# is pressed (a fast search may already be done at the search_running shot),
# the ranked list and histograms after.
read -r _ _ STD_RUN COL_RUN <<<"$(python3 "$(dirname "$0")/png_stats.py" "$OUTDIR/before_search.png" 0 330 330 700)"
read -r _ _ STD_DONE COL_DONE <<<"$(python3 "$(dirname "$0")/png_stats.py" "$OUTDIR/search_done.png" 0 330 330 700)"
echo "left panel before the search: stddev $STD_RUN, $COL_RUN colours; with the results: stddev $STD_DONE, $COL_DONE colours"
[ "$COL_DONE" -gt $((COL_RUN + 20)) ] || fail "the results did not appear in the Search tab"
echo "screenshots in $OUTDIR"
echo "PASS"
