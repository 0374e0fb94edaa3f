#!/usr/bin/env bash
# End-to-end test of `motionsketch puppet`: replays written here (lowering the
# tracker, curling a finger, a walk, raw device reports) through the real
# executable; the takes must be valid BVH on the 22-joint skeleton, the JSON
# must carry the contract's keys, bad input must exit 2 naming file and line.
# Usage: puppet_cli.sh MOTIONSKETCH
set -uo pipefail
exe=$1
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail=0
check() { if eval "$2"; then echo "ok: $1"; else echo "FAIL: $1"; fail=1; fi; }
export MOTIONSKETCH_DB="$tmp/none.sqlite"  # no library: the skeleton comes from shared data or is built in

python3 - "$tmp" <<'PY'
import json, sys
d = sys.argv[1]
def write(name, f, seconds=3.5, rate=60):
    with open(f"{d}/{name}.glove.jsonl", "w") as out:
        for i in range(int(seconds * rate) + 1):
            t = i / rate
            fingers, pos, euler = f(t)
            out.write(json.dumps({"t": t, "fingers": fingers, "tracker": {"pos": pos, "euler": euler}}) + "\n")
write("lower", lambda t: ([0] * 10, [0, 150 - 110 * min(1, t / 2), 0], [0, 0, 0]))
write("curl", lambda t: ([0, 0] + [90 * min(1, t)] * 2 + [0] * 6, [0, 150, 0], [0, 0, 0]))
write("walk", lambda t: ([0] * 10, [0, 92, 10], [0, 0, 0]))
with open(f"{d}/bad.glove.jsonl", "w") as out:
    out.write('{"t": 0}\n{"t": 0.1, "fingers": [1, 2]}\n')
with open(f"{d}/raw.glove.jsonl", "w") as out:
    rep = "".join("%04x" % 2048 for _ in range(32))
    out.write('{"t": 0, "hid": "%s"}\n{"t": 0.5, "hid": "0102"}\n{"t": 1.0, "usb": "4c59"}\n' % rep)
PY

for mode in marionette puppet walk; do
  for f in lower curl walk; do
    out="$tmp/${f}_$mode.bvh"
    json=$($exe puppet --replay "$tmp/$f.glove.jsonl" --mode $mode --out "$out" --json 2>"$tmp/err")
    rc=$?
    check "$mode $f exits 0" "[ $rc -eq 0 ]"
    check "$mode $f JSON has frames, out, timing_ms.per_frame" \
      "echo '$json' | python3 -c 'import json,sys; j=json.load(sys.stdin); assert j[\"frames\"]>=100 and j[\"out\"]==\"$out\" and j[\"timing_ms\"][\"per_frame\"]>=0 and j[\"samples\"]>200'"
    check "$mode $f take is a 22-joint BVH" \
      "$exe bvh check '$out' --json | python3 -c 'import json,sys; f=json.load(sys.stdin)[\"files\"][0]; assert f[\"ok\"] and f[\"joints\"]==22'"
  done
done
json=$($exe puppet --replay "$tmp/lower.glove.jsonl" --mode marionette --limbs kinematic --out "$tmp/k.bvh" --json)
check "kinematic limbs selectable" "echo '$json' | grep -q '\"limbs\":\"kinematic\"'"

$exe puppet --replay "$tmp/bad.glove.jsonl" --out "$tmp/bad.bvh" 2>"$tmp/err" >/dev/null
rc=$?
check "bad replay line exits 2" "[ $rc -eq 2 ]"
check "bad replay line is named file:line" "grep -q 'bad.glove.jsonl:2:' '$tmp/err'"
check "no take written for a bad replay" "[ ! -e '$tmp/bad.bvh' ]"
$exe puppet --replay "$tmp/missing.glove.jsonl" --out "$tmp/m.bvh" 2>/dev/null >/dev/null
check "missing replay exits 2" "[ $? -eq 2 ]"
$exe puppet --replay "$tmp/lower.glove.jsonl" --mode sideways --out "$tmp/m.bvh" 2>/dev/null >/dev/null
check "unknown mode exits 2" "[ $? -eq 2 ]"
json=$($exe puppet --replay "$tmp/raw.glove.jsonl" --out "$tmp/raw.bvh" --json)
check "raw reports: one glove report read, one skipped, garbage counted" \
  "echo '$json' | python3 -c 'import json,sys; j=json.load(sys.stdin); assert j[\"glove_reports\"]==1 and j[\"reports_skipped\"]>=1, j'"
$exe puppet --help >/dev/null
check "--help exits 0" "[ $? -eq 0 ]"
exit $fail
