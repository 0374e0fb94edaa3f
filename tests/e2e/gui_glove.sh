#!/usr/bin/env bash
# End-to-end: the Glove tab tried as a new user would, under Xvfb. The
# virtual glove's index-finger sliders raise the puppet's arm (the 3D view
# changes), a take is recorded while the tracker is lowered, stopped, saved
# into the library (a valid BVH, one clip more) and used as the Search tab's
# query (clips ranked for it). Screenshots in OUT_DIR.
# Usage: gui_glove.sh MOTIONSKETCH SHARED_DIR [OUT_DIR]
APP=$1 SHARED=$2 OUTDIR=${3:-}
source "$(dirname "$0")/gui_lib.sh"
need import
start_xvfb
private_workdir
LOG=$WORK/app.log
DB=$WORK/library.sqlite
[ -d "$SHARED/data/bandai-namco-1/data" ] || { echo "SKIP: shared motion data absent (the take is searched against it)"; exit 77; }
"$APP" library import "$SHARED/data/bandai-namco-1/data" --db "$DB" >/dev/null 2>&1 || fail "library import failed"
before=$("$APP" library info --db "$DB" --json | python3 -c 'import json,sys; print(json.load(sys.stdin)["clips"])')

"$APP" --db "$DB" --recovery-file "$WORK/rec.json" --width 1600 --height 900 --tab glove >"$LOG" 2>&1 &
APP_PID=$!
wait_window
shot() { import -window root "$OUTDIR/$1.png" 2>/dev/null || fail "screenshot $1"; }
click() { xdotool mousemove "$1" "$2" click 1; sleep 0.4; }
# Ctrl+click on an ImGui slider types its value.
set_slider() {
  xdotool mousemove "$1" "$2" keydown ctrl click 1 keyup ctrl; sleep 0.3
  xdotool key ctrl+a; xdotool type "$3"; xdotool key Return; sleep 0.5
}
view_crop() { python3 - "$1" <<'PY'
import sys, zlib, struct
# Mean brightness of the 3D view's figure area (x 1160..1580, y 150..760) of a PNG screenshot.
data = open(sys.argv[1], 'rb').read()
pos, w, h, idat = 8, 0, 0, b''
while pos < len(data):
    n, t = struct.unpack('>I4s', data[pos:pos + 8]); body = data[pos + 8:pos + 8 + n]; pos += 12 + n
    if t == b'IHDR': w, h, depth, ctype = struct.unpack('>IIBB', body[:10])
    elif t == b'IDAT': idat += body
raw = zlib.decompress(idat); bpp = 3 if ctype == 2 else 4; stride = w * bpp
rows, prev = [], bytearray(stride)
for y in range(h):
    f = raw[y * (stride + 1)]; line = bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
    for i in range(stride):
        a = line[i - bpp] if i >= bpp else 0; b = prev[i]; c = prev[i - bpp] if i >= bpp else 0
        if f == 1: line[i] = (line[i] + a) & 255
        elif f == 2: line[i] = (line[i] + b) & 255
        elif f == 3: line[i] = (line[i] + (a + b) // 2) & 255
        elif f == 4:
            p = a + b - c; pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
            line[i] = (line[i] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
    rows.append(line); prev = line
print(' '.join(str(sum(rows[y][x * bpp + 1] for x in range(1160, 1580, 4)) ) for y in range(150, 760, 10)))
PY
}
shot glove_start
click 132 407           # index, base joint: the slider's right end (90)
click 264 407           # index, tip joint
sleep 1
shot glove_index_curled
[ "$(view_crop "$OUTDIR/glove_start.png")" != "$(view_crop "$OUTDIR/glove_index_curled.png")" ] ||
  fail "curling the index finger did not move the figure in the 3D view"
click 40 318            # Record
sleep 1.5
set_slider 119 620 45   # lower the tracker to 45 cm: the figure squats
sleep 1.5
click 40 318            # Stop
shot glove_stopped
grep -q "error" "$LOG" && fail "errors while recording: $(cat "$LOG")"
click 85 410            # Save take to library
sleep 1.5
shot glove_saved
click 250 410           # Search with this take
sleep 3
shot glove_search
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
