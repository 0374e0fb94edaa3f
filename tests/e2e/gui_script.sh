#!/usr/bin/env bash
# End-to-end: the Script tab as a person uses it. The program opens on the
# Script tab; xdotool clicks into the script box, types a script, presses
# "Make animation"; the log must report the query frames and the timetable,
# the screenshot must show the Gantt chart and the figures.
# Usage: gui_script.sh MOTIONSKETCH SHARED_DIR [OUT_DIR]
APP=$1 SHARED=$2 OUTDIR=${3:-}
source "$(dirname "$0")/gui_lib.sh"
start_xvfb
private_workdir
LOG=$WORK/app.log
import_shared_library --no-histograms

"$APP" --db "$DB" --tab script --recovery-file "$WORK/rec.json" --width 1600 --height 900 >"$LOG" 2>&1 &
APP_PID=$!
wait_window
shot script_0_open

# The script box (left panel, under the tab's words): select all, type anew.
xdotool mousemove --sync 160 215 click 1; sleep 0.8
# Quick taps, as xdotool sends them: the program must see each one even when
# a frame is slow (app/gui_key_queue.h).
xdotool key ctrl+a; sleep 0.6
xdotool key Delete; sleep 0.6
xdotool type --delay 15 "Jack walks to Neo. Jack punches Neo angrily. Neo thinks."
sleep 1
# "Make animation" under the box; wait for the report it adds (the tab may
# have made the default script's animation at start-up).
before=$(grep -c "Script: [0-9]* query frames" "$LOG")
xdotool mousemove --sync 68 293 click 1
for _ in $(seq 1 300); do
  [ "$(grep -c "Script: [0-9]* query frames" "$LOG")" -gt "$before" ] && break
  kill -0 $APP_PID 2>/dev/null || fail "the program exited"
  sleep 0.1
done
LINE=$(grep "Script: [0-9]* query frames" "$LOG" | tail -1)
[ -n "$LINE" ] || fail "pressing Make animation reported nothing"
echo "$LINE"
echo "$LINE" | grep -q "Script: 2 query frames" || fail "expected 2 query frames (walk, punch): $LINE"
echo "$LINE" | grep -q "1 not made into motion" || fail "expected 'think' not made into motion: $LINE"
sleep 1.5
shot script_1_made
read -r W H STD COLOURS <<<"$(png_stats "$OUTDIR/script_1_made.png")"
python3 -c "import sys; sys.exit(0 if float('$STD') > 20 and int('$COLOURS') > 200 else 1)" ||
  fail "the screenshot looks blank (stddev $STD, $COLOURS colours)"
# The Gantt chart's bars: orange (from the text) in the left panel's lower half.
python3 - "$OUTDIR/script_1_made.png" <<'PY' || fail "no timetable bars in the Script tab"
import sys, zlib, struct
def read_png(path):
    data = open(path, 'rb').read(); pos = 8; chunks = []
    while pos < len(data):
        n, = struct.unpack('>I', data[pos:pos+4]); t = data[pos+4:pos+8]; chunks.append((t, data[pos+8:pos+8+n])); pos += 12 + n
    ihdr = next(c for t, c in chunks if t == b'IHDR'); w, h, depth, ctype = struct.unpack('>IIBB', ihdr[:10])
    raw = zlib.decompress(b''.join(c for t, c in chunks if t == b'IDAT')); bpp = 4 if ctype == 6 else 3
    rows = []; prev = bytearray(w * bpp); i = 0
    for y in range(h):
        f = raw[i]; line = bytearray(raw[i+1:i+1+w*bpp]); i += 1 + w * bpp
        for x in range(len(line)):
            a = line[x-bpp] if x >= bpp else 0; b = prev[x]; c = prev[x-bpp] if x >= bpp else 0
            if f == 1: line[x] = (line[x] + a) & 255
            elif f == 2: line[x] = (line[x] + b) & 255
            elif f == 3: line[x] = (line[x] + (a + b) // 2) & 255
            elif f == 4:
                p = a + b - c; pa, pb, pc = abs(p-a), abs(p-b), abs(p-c)
                line[x] = (line[x] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
        rows.append(line); prev = line
    return w, h, bpp, rows
w, h, bpp, rows = read_png(sys.argv[1])
orange = sum(1 for y in range(h // 2, h) for x in range(0, 330)
             if (lambda p: p[0] > 200 and 120 < p[1] < 180 and p[2] < 90)(rows[y][x*bpp:x*bpp+3]))
print("orange timetable pixels:", orange)
sys.exit(0 if orange > 200 else 1)
PY
kill $APP_PID 2>/dev/null
wait $APP_PID 2>/dev/null
echo "gui_script: ok"
