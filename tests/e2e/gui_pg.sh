#!/usr/bin/env bash
# End-to-end: the real program under Xvfb with its library on a PostgreSQL
# server that cannot be reached. The window opens, the error is posted (the
# URI shown without its password), and the drawing works and is kept: a
# stroke drawn with xdotool is saved with Ctrl+S.
# Usage: gui_pg.sh MOTIONSKETCH
APP=$1
source "$(dirname "$0")/gui_lib.sh"
if "$APP" library info --db postgresql://127.0.0.1:1/x 2>&1 | grep -q "built without PostgreSQL"; then
  echo "SKIP: this motionsketch was built without PostgreSQL"; exit 77
fi
start_xvfb
private_workdir
SAVED=$WORK/drawn.msketch.json
LOG=$WORK/app.log
# Port 1 on loopback: nothing listens there.
"$APP" --db "postgresql://artist:Gui-Secret-7@127.0.0.1:1/studio" --save-path "$SAVED" \
  --recovery-file "$WORK/recovery.msketch.json" --width 1600 --height 900 >>"$LOG" 2>&1 &
APP_PID=$!
wait_window
grep -q "the library server is unreachable" "$LOG" || fail "no 'unreachable' message posted"
grep -q "Gui-Secret-7" "$LOG" && fail "the password was shown"
xdotool mousemove --sync 600 400; sleep 0.2
xdotool mousedown 1; sleep 0.1
for i in $(seq 1 30); do xdotool mousemove $((600 + i * 8)) $((400 + i * 3)); sleep 0.02; done
sleep 0.1; xdotool mouseup 1; sleep 0.3
xdotool key ctrl+s; sleep 1
[ -f "$SAVED" ] || fail "Ctrl+S did not write $SAVED"
n=$(python3 -c "import json,sys; d=json.load(open(sys.argv[1])); print(sum(len(d.get(f,{}).get('strokes',[])) for f in ('tpose','initial','closing')))" "$SAVED")
[ "$n" = 1 ] || fail "expected the one stroke drawn to be kept, found $n"
kill -0 $APP_PID 2>/dev/null || fail "the program exited"
echo "ok: unreachable library posted without the password; the drawing was kept and saved"
exit 0
