#!/usr/bin/env bash
# End-to-end test of the command line: bvh check, library import (twice),
# library info, and broken files that must exit 2 naming file and line.
# Usage: cli.sh MOTIONSKETCH SHARED_DIR TEST_DATA_DIR
set -uo pipefail
exe=$1 shared=$2
data="$shared/data/bandai-namco-1/data"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail=0
check() { if eval "$2"; then echo "ok: $1"; else echo "FAIL: $1"; fail=1; fi; }

# Broken BVH files, written here: each must exit 2 with "file:line:" on stderr, within a second.
good='HIERARCHY
ROOT Hips
{
  OFFSET 0 0 0
  CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation
  End Site
  {
    OFFSET 0 10 0
  }
}
MOTION
Frames: 2
Frame Time: 0.0333
0 0 0 0 0 0
1 1 1 1 1 1'
printf '%s\n' "$good" > "$tmp/good.bvh"
printf '%s\n' "${good/Frames: 2/Frames: 5}" > "$tmp/truncated.bvh"
printf '%s\n' "${good/1 1 1 1 1 1/1 1 1}" > "$tmp/short.bvh"
printf '%s\n' "${good/Zrotation/Qrotation}" > "$tmp/channel.bvh"
printf '%s\n' "${good/1 1 1 1 1 1/1 x 1 1 1 1}" > "$tmp/nonnumeric.bvh"
printf '%s\n' "${good/Frames: 2/Frames: -2}" > "$tmp/negative.bvh"
printf '%s\n' "${good/1 1 1 1 1 1/1 1 nan 1 1 1}" > "$tmp/nan.bvh"
head -c 100 "$tmp/good.bvh" > "$tmp/cut.bvh"
check "good file passes" "$exe bvh check $tmp/good.bvh >/dev/null 2>&1"
for f in truncated short channel nonnumeric negative nan cut; do
  start=$(date +%s%N)
  $exe bvh check "$tmp/$f.bvh" >/dev/null 2>"$tmp/err"
  rc=$?
  took=$(( ($(date +%s%N) - start) / 1000000 ))
  check "$f.bvh exits 2 naming file and line ($(head -c 120 "$tmp/err"))" "[ $rc -eq 2 ] && grep -q \"$tmp/$f.bvh:[0-9]\" $tmp/err && [ $took -lt 1000 ]"
done

if [ ! -d "$data" ]; then
  echo "skipping the real-data part: no shared data at $data"
  [ $fail -eq 0 ] && exit 77 || exit 1
fi

# expect NAME JSON PYTHON_EXPR EXPECTED: the expression over j must print EXPECTED.
expect() {
  got=$(printf '%s' "$2" | python3 -c "import json,sys; j=json.load(sys.stdin); print($3)" 2>&1)
  if [ "$got" = "$4" ]; then echo "ok: $1"; else echo "FAIL: $1 (got '$got', expected '$4')"; fail=1; fi
}
out=$($exe bvh check "$data"/*.bvh --json)
expect "bvh check: 174 files ok" "$out" 'sum(f["ok"] for f in j["files"])' 174
expect "bvh check: 22 joints each (27 with end sites)" "$out" 'sorted(set(f["joints"] + f["end_sites"] for f in j["files"])), sorted(set(f["joints"] for f in j["files"]))' '[27] [22]'
expect "bvh check: 31914 frames" "$out" 'sum(f["frames"] for f in j["files"])' 31914
imp=$($exe library import "$data" --db "$tmp/lib.sqlite" --json)
expect "import: 174 clips, 31914 frames" "$imp" 'j["imported"], j["frames"], len(j["failed"])' '174 31914 0'
imp2=$($exe library import "$data" --db "$tmp/lib.sqlite" --json)
expect "import again: 0 imported, 174 skipped" "$imp2" 'j["imported"], j["skipped"]' '0 174'
info=$(MOTIONSKETCH_DB="$tmp/lib.sqlite" $exe library info --json)
expect "info via MOTIONSKETCH_DB" "$info" 'j["clips"], j["frames"], j["skeletons"]' '174 31914 1'
$exe library import "$tmp/truncated.bvh" --db "$tmp/lib.sqlite" --json > "$tmp/imp3" 2>/dev/null
check "import lists a failed file with its error" "grep -q 'truncated.bvh:' $tmp/imp3"
# Key poses and concatenation (docs/keys.md).
walk=dataset-1_walk_normal_001 bow=dataset-1_bow_normal_001
kx=$($exe keys extract $bow --db "$tmp/lib.sqlite" --max-error 2 --json)
expect "keys extract: a bow kept in at most a quarter of its frames, ends kept" "$kx" \
  '4 * len(j["keys"]) <= j["frames"], j["keys"][0], j["keys"][-1] == j["frames"] - 1, j["max_error_cm"] <= 2' 'True 0 True True'
keys=$(printf '%s' "$kx" | python3 -c 'import json,sys; print(",".join(map(str, json.load(sys.stdin)["keys"])))')
kb=$($exe keys build "$data/$bow.bvh" --keys "$keys" --out "$tmp/bow_keys.bvh" --json)
expect "keys build from a BVH path: same frames, within 2.5 cm" "$kb" 'j["frames"], j["max_error_cm"] <= 2.5' '138 True'
expect "keys build wrote a BVH of 138 frames" "$($exe bvh check "$tmp/bow_keys.bvh" --json)" 'j["files"][0]["frames"]' 138
cc=$($exe concat $walk $bow --sequence 0,1,0 --blend 10 --db "$tmp/lib.sqlite" --out "$tmp/aba.bvh" --json)
expect "concat A B A: frames summed less 10 per seam, two seams" "$cc" 'j["frames"], j["seams"]' '508 [185, 313]'
$exe concat "$data/$walk.bvh" "$tmp/good.bvh" --out "$tmp/x.bvh" 2>"$tmp/err"
rc=$?
check "concat of two skeletons exits 2 ($(head -c 100 "$tmp/err"))" "[ $rc -eq 2 ] && grep -q skeleton $tmp/err"
$exe keys build $walk --db "$tmp/lib.sqlite" --keys 0,40,20 --out "$tmp/x.bvh" 2>"$tmp/err"
rc=$?
check "keys build with keys out of order exits 2 naming --keys" "[ $rc -eq 2 ] && grep -q -- --keys $tmp/err"
$exe concat $walk --sequence 0,3 --db "$tmp/lib.sqlite" --out "$tmp/x.bvh" 2>"$tmp/err"
rc=$?
check "concat with an id beyond the table exits 2 naming --sequence" "[ $rc -eq 2 ] && grep -q -- --sequence $tmp/err"
# script: the paper's example; automatic walk and take; bad scene and unknown characters exit 2.
cat > "$tmp/s.scene.json" <<'SCENE'
{"format": "motionsketch.scene", "version": 1,
 "characters": [{"name": "Jack", "position": [0, 0, 0]}, {"name": "Neo", "position": [4, 0, 0], "facing_deg": -90}],
 "objects": [{"name": "red bottle", "position": [1.5, 0.9, 0.3], "size": 0.25, "weight": 0.5}]}
SCENE
sc=$($exe script --scene "$tmp/s.scene.json" --db "$tmp/lib.sqlite" --json \
     --text "Neo waves to Jack. At the same time, Jack takes the red bottle. Jack hits Neo with it. Jack thinks.")
expect "script: frames" "$sc" '[(q["agent"], q["verb"], q["target"], q["instrument"]) for q in j["query_frames"]]' \
  "[('Neo', 'wave', 'Jack', None), ('Jack', 'take', 'red bottle', None), ('Jack', 'hit', 'Neo', 'red bottle')]"
expect "script: constraints" "$sc" 'sorted((c["type"], c.get("a", c.get("before")), c.get("b", c.get("after"))) for c in j["constraints"])' \
  "[('serial', 0, 2), ('serial', 1, 2), ('sync', 0, 1)]"
expect "script: Jack walks to Neo before the blow" "$sc" 'any(e["automatic"] and e["verb"] == "walk" and e["for_query"] == 2 for e in j["timetable"])' True
expect "script: the take is procedural" "$sc" '[(e["procedural"], e["clip"]) for e in j["timetable"] if e["for_query"] == 1 and not e["automatic"]]' "[(True, None)]"
expect "script: think unhandled" "$sc" '[u["verb"] for u in j["unhandled"]]' "['think']"
$exe script --scene "$tmp/s.scene.json" --db "$tmp/lib.sqlite" --json --text "Morpheus waves." >/dev/null 2>"$tmp/err"
rc=$?
check "script: unknown character exits 2 naming it" "[ $rc = 2 ] && grep -q Morpheus $tmp/err"
echo '{"format": "motionsketch.scene", "version": 1, "characters": [{"name": "A", "position": [0, 0]}]}' >"$tmp/bad.scene.json"
$exe script --scene "$tmp/bad.scene.json" --db "$tmp/lib.sqlite" --json --text "A waves." >/dev/null 2>"$tmp/err"
rc=$?
check "script: malformed scene exits 2 naming the field" "[ $rc = 2 ] && grep -q 'characters.0..position' $tmp/err"
exit $fail
