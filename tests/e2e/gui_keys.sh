#!/usr/bin/env bash
# End-to-end: the Keys tab tried as a new user would, under Xvfb. Opens a
# walk from the library (filter box, click), sees its key poses (at most a
# quarter of its frames), selects a key in the strip, drags its left hand up
# in the key view (the hand follows the pointer, the motion is rebuilt),
# undoes and redoes the drag with Ctrl+Z / Ctrl+Shift+Z, plays the changed
# walk (the 3D view moves), saves it under a new name, and checks with the
# command line that the library holds the new clip and that it differs from
# the walk it came from. After saving the sketch, undo and redo of the drag
# leave it saved (Quit does not ask). Screenshots in OUT_DIR.
# Usage: gui_keys.sh MOTIONSKETCH SHARED_DIR [OUT_DIR]
APP=$1 SHARED=$2 OUTDIR=${3:-}
source "$(dirname "$0")/gui_lib.sh"
need import
DATA=$SHARED/data/bandai-namco-1/data
[ -f "$DATA/dataset-1_walk_normal_001.bvh" ] || { echo "SKIP: shared motion data absent"; exit 77; }
start_xvfb
private_workdir
LOG=$WORK/app.log
DB=$WORK/library.sqlite
# A small library: two walks and a bow (importing the whole folder is not needed here).
mkdir -p "$WORK/clips"
for c in walk_normal_001 walk_happy_001 bow_normal_001; do ln -s "$DATA/dataset-1_$c.bvh" "$WORK/clips/"; done
"$APP" library import "$WORK/clips" --db "$DB" --no-histograms >/dev/null 2>&1 || fail "library import failed"
before=$("$APP" library info --db "$DB" --json | python3 -c 'import json,sys; print(json.load(sys.stdin)["clips"])')

"$APP" --db "$DB" --tab keys --print-key-view --recovery-file "$WORK/rec.json" --save-path "$WORK/keys.msketch.json" \
  --width 1600 --height 900 >"$LOG" 2>&1 &
APP_PID=$!
wait_window
shot() { import -window root "$OUTDIR/$1.png" || fail "screenshot $1"; echo "screenshot $OUTDIR/$1.png"; }
wait_log() {  # until the log has a line matching $1 (30 s)
  for _ in $(seq 1 300); do
    grep -q -- "$1" "$LOG" && return 0
    kill -0 $APP_PID 2>/dev/null || fail "the program exited"
    sleep 0.1
  done
  fail "nothing like '$1' in the log within 30 s"
}
# The newest "key view:" line's screen place of a joint: "X Y".
joint_at() { grep "^key view: key $1 " "$LOG" | tail -1 | sed -n "s/.*  $2 \([0-9-]*\) \([0-9-]*\).*/\1 \2/p"; }
shot keys_0_tab

# Open the walk: type into the filter box, click the one clip left in the list.
xdotool mousemove --sync 160 198 click 1; sleep 0.5
xdotool type --delay 20 "walk_normal"; sleep 0.8
xdotool mousemove --sync 110 229 click 1
wait_log "Keys: dataset-1_walk_normal_001: [0-9]* key poses of"
LINE=$(grep "Keys: dataset-1_walk_normal_001: [0-9]* key poses" "$LOG" | tail -1)
echo "$LINE"
read -r KEYS FRAMES <<<"$(echo "$LINE" | sed -n 's/.*: \([0-9]*\) key poses of \([0-9]*\) frames.*/\1 \2/p')"
[ -n "$KEYS" ] && [ $((KEYS * 4)) -le "$FRAMES" ] || fail "expected at most a quarter of the frames as keys: $LINE"
sleep 0.5
shot keys_1_opened

# Select the fourth key in the strip of thumbnails.
xdotool mousemove --sync 549 105 click 1
wait_log "Keys: key 4 of $KEYS selected"
wait_log "^key view: key 4 "
sleep 0.5
read -r WX WY <<<"$(joint_at 4 l_wrist)"
[ -n "$WY" ] || fail "no left wrist on screen in key 4: $(grep '^key view' "$LOG" | tail -1)"
echo "left wrist of key 4 at $WX $WY"

# Drag the left hand up 90 pixels (press, move in steps, release).
xdotool mousemove --sync "$WX" "$WY"; sleep 0.3
xdotool mousedown 1; sleep 0.2
for i in $(seq 1 18); do xdotool mousemove "$WX" $((WY - 5 * i)); sleep 0.04; done
sleep 0.3; xdotool mouseup 1
wait_log "Keys: dragged the left wrist of key 4"
grep "Keys: dragged the left wrist" "$LOG" | tail -1
sleep 0.5
read -r DX DY <<<"$(joint_at 4 l_wrist)"
echo "left wrist after the drag at $DX $DY"
[ "$DY" -lt $((WY - 60)) ] || fail "the hand did not follow the pointer up (from $WY to $DY)"
shot keys_2_dragged

# Undo and redo the drag.
xdotool key ctrl+z
wait_log "Keys: undid Drag left wrist"
sleep 0.5
read -r UX UY <<<"$(joint_at 4 l_wrist)"
[ "$UY" -ge $((WY - 2)) ] && [ "$UY" -le $((WY + 2)) ] || fail "Ctrl+Z did not bring the hand back (at $UY, was $WY)"
xdotool key ctrl+shift+z
wait_log "Keys: redid Drag left wrist"
sleep 0.5
read -r RX RY <<<"$(joint_at 4 l_wrist)"
[ "$RY" -ge $((DY - 2)) ] && [ "$RY" -le $((DY + 2)) ] || fail "Ctrl+Shift+Z did not raise the hand again (at $RY, was $DY)"
echo "undo / redo: the hand back at $UY, raised again at $RY"

# Play the changed walk: the 3D view moves.
xdotool mousemove --sync 1180 824 click 1   # Play, under the 3D view
wait_log "Keys: playing dataset-1_walk_normal_001"
sleep 0.4; shot keys_3_playing_a
sleep 0.8; shot keys_3_playing_b
python3 - "$OUTDIR/keys_3_playing_a.png" "$OUTDIR/keys_3_playing_b.png" <<'PY' || fail "playing did not move the figure in the 3D view"
import sys, zlib, struct
def rows(path):
    data = open(path, 'rb').read(); pos, idat = 8, b''
    while pos < len(data):
        n, t = struct.unpack('>I4s', data[pos:pos + 8]); body = data[pos + 8:pos + 8 + n]; pos += 12 + n
        if t == b'IHDR': w, h, depth, ctype = struct.unpack('>IIBB', body[:10])
        elif t == b'IDAT': idat += body
    raw = zlib.decompress(idat); bpp = 3 if ctype == 2 else 4; stride = w * bpp; out = []; prev = bytearray(stride)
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
        out.append(line); prev = line
    return out, bpp
(a, bpp), (b, _) = rows(sys.argv[1]), rows(sys.argv[2])
# The 3D view's figure area (x 1160..1580, y 160..760).
changed = sum(1 for y in range(160, 760, 3) for x in range(1160, 1580, 3) if a[y][x * bpp:x * bpp + 3] != b[y][x * bpp:x * bpp + 3])
print("3D view pixels changed while playing:", changed)
sys.exit(0 if changed > 200 else 1)
PY
xdotool key space; sleep 0.3

# Save under a new name.
read -r NX NY <<<"160 509"
xdotool mousemove --sync "$NX" "$NY" click 1; sleep 0.4
xdotool key ctrl+a; sleep 0.3
xdotool type --delay 30 "walk_raised_hand"; sleep 1.0
xdotool mousemove --sync 65 540 click 1   # Save to library (the name field keeps what was typed)
wait_log 'Keys: saved "walk_raised'
grep 'Keys: saved' "$LOG" | tail -1
# The name as saved (on a loaded machine a typed character can arrive late; the name is new all the same).
NAME=$(sed -n 's/.*Keys: saved "\(walk_raised[^"]*\)".*/\1/p' "$LOG" | tail -1)
[ -n "$NAME" ] || fail "no saved name in the log"
[ "$NAME" = walk_raised_hand ] || echo "note: saved as $NAME (typed walk_raised_hand)"
sleep 0.5
shot keys_4_saved
# Ctrl+S: the sketch is saved with the edited keys.
xdotool key ctrl+s
for _ in $(seq 1 50); do [ -s "$WORK/keys.msketch.json" ] && break; sleep 0.1; done
python3 - "$WORK/keys.msketch.json" "$KEYS" <<'PY' || fail "the sketch was not saved with the edited keys"
import json, sys
k = json.load(open(sys.argv[1]))["keys"]
print("sketch saved with %d keys of %s, key %d selected" % (len(k["frames"]), k["clip"], k["selected"] + 1))
sys.exit(0 if k["clip"] == "dataset-1_walk_normal_001" and len(k["frames"]) == int(sys.argv[2]) and k["selected"] == 3 else 1)
PY
grep -qiE "failed|refused|cannot" "$LOG" && fail "errors in the log"
# "Unsaved" is the keys' content: the drag undone differs from the file, redone it is the file again, and
# Quit then does not ask.
key_and_wait() {  # KEY LOG_LINE: press, wait for one more such line
  local n
  n=$(grep -c "$2" "$LOG")
  xdotool key "$1"
  for _ in $(seq 1 50); do [ "$(grep -c "$2" "$LOG")" -gt "$n" ] && return 0; sleep 0.1; done
  fail "no '$2' after $1"
}
key_and_wait ctrl+z "Keys: undid Drag left wrist"
key_and_wait ctrl+shift+z "Keys: redid Drag left wrist"
sleep 0.3
if ! quit_without_asking; then
  shot keys_5_quit_asked
  fail "Quit asked about unsaved changes though undo and redo brought back the saved keys"
fi
echo "undo and redo back to the saved keys: Quit does not ask"

# The library holds the new clip, and it is the walk with the hand raised.
after=$("$APP" library info --db "$DB" --json | python3 -c 'import json,sys; print(json.load(sys.stdin)["clips"])')
[ "$after" -eq $((before + 1)) ] || fail "the library has $after clips, expected $((before + 1))"
"$APP" keys extract "$NAME" --db "$DB" --json >"$WORK/x.json" || fail "the library has no clip $NAME"
SAVED=$WORK/keys/$NAME.bvh
[ -f "$SAVED" ] || fail "no BVH at $SAVED"
python3 - "$DATA/dataset-1_walk_normal_001.bvh" "$SAVED" <<'PY' || fail "the saved clip does not differ from the walk as it should"
import sys
def frames(p):
    t = open(p).read().split("MOTION")[1].split("\n")
    return [list(map(float, l.split())) for l in t[3:] if l.strip()]
a, b = frames(sys.argv[1]), frames(sys.argv[2])
assert len(a) == len(b), ("frame counts", len(a), len(b))
diff = [max(min(abs(x - y), abs(abs(x - y) - 360)) for x, y in zip(fa, fb)) for fa, fb in zip(a, b)]
print("saved clip: %d frames; largest channel change %.1f; frames changed by more than 5: %d" %
      (len(b), max(diff), sum(d > 5 for d in diff)))
sys.exit(0 if max(diff) > 10 and sum(d > 5 for d in diff) < len(b) else 1)
PY
echo "screenshots in $OUTDIR"
echo "PASS"
