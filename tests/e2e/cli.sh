#!/usr/bin/env bash
# End-to-end test of the command line: bvh check, library import (twice),
# library info, and broken files that must exit 2 naming file and line.
# Usage: cli.sh MOTIONSKETCH SHARED_DIR TEST_DATA_DIR
set -uo pipefail
exe=$1 shared=$2 testdata=${3:-$(dirname "$0")/../data}
data="$shared/data/bandai-namco-1/data"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail=0
check() { if eval "$2"; then echo "ok: $1"; else echo "FAIL: $1"; fail=1; fi; }

# --help lists the subcommands and the window's flags (the README sends a reader there for --open, --tab, ...).
$exe --help >"$tmp/help" 2>&1; rc=$?
check "--help names the subcommands and the window's flags" \
  "[ $rc -eq 0 ] && grep -q 'retrieve' $tmp/help && grep -q -- '--open' $tmp/help && grep -q -- '--tab' $tmp/help"

# Broken BVH files (bad_bvh_files.sh): each must exit 2 with "file:line:" on stderr.
source "$(dirname "$0")/bad_bvh_files.sh"
write_bvh_cases "$tmp"
check "good file passes" "$exe bvh check $tmp/good.bvh >/dev/null 2>&1"
# (How fast a bad file is refused is measured by bench/bench_bvh_check.sh, not here.)
for f in $BVH_CASES; do
  $exe bvh check "$tmp/$f.bvh" >/dev/null 2>"$tmp/err"
  rc=$?
  check "$f.bvh exits 2 naming file and line ($(head -c 120 "$tmp/err"))" "[ $rc -eq 2 ] && grep -q \"$tmp/$f.bvh:[0-9]\" $tmp/err"
done

# Reliability of inputs and outputs (issue 21) that need no shared data.
printf '%s\n' "${good/Frames: 2/Frames: 2000000}" > "$tmp/long.bvh"
$exe bvh check "$tmp/long.bvh" >/dev/null 2>"$tmp/err"; rc=$?
check "a 2,000,000-frame BVH is refused from its header, naming the limit" "[ $rc -eq 2 ] && grep -q 'long.bvh:[0-9]*:.*limit of 200000 frames' $tmp/err"
$exe library info --db "" >/dev/null 2>"$tmp/err"; rc=$?
check "--db '' is an error, not the default library" "[ $rc -eq 2 ] && grep -q 'empty library path' $tmp/err"
$exe library info --db "$tmp/typo.sqlite" >/dev/null 2>"$tmp/err"; rc=$?
check "a mistyped --db is an error and creates nothing" "[ $rc -eq 2 ] && [ ! -e $tmp/typo.sqlite ] && grep -q 'no motionsketch library' $tmp/err"
: > "$tmp/empty.sqlite"
$exe library info --db "$tmp/empty.sqlite" >/dev/null 2>&1; rc=$?
check "an empty file is not a library for info (exit 2, still empty)" "[ $rc -eq 2 ] && [ ! -s $tmp/empty.sqlite ]"
python3 -c "import sqlite3,sys; c=sqlite3.connect(sys.argv[1]); c.execute('create table t(x)'); c.execute('insert into t values(1)'); c.commit()" "$tmp/foreign.sqlite"
cp "$tmp/foreign.sqlite" "$tmp/foreign.orig"
for cmd in "library info" "library import $tmp/good.bvh" "library init"; do
  $exe $cmd --db "$tmp/foreign.sqlite" >/dev/null 2>"$tmp/err"; rc=$?
  check "foreign SQLite file: '$cmd' exits 2, file unchanged" "[ $rc -eq 2 ] && grep -q 'not a motionsketch library' $tmp/err && cmp -s $tmp/foreign.sqlite $tmp/foreign.orig"
done
$exe library init --db "$tmp/newer.sqlite" --json >/dev/null
python3 -c "import sqlite3,sys; c=sqlite3.connect(sys.argv[1]); c.execute('pragma user_version=99'); c.commit()" "$tmp/newer.sqlite"
cp "$tmp/newer.sqlite" "$tmp/newer.orig"
for cmd in "library info" "library import $tmp/good.bvh"; do
  $exe $cmd --db "$tmp/newer.sqlite" >/dev/null 2>"$tmp/err"; rc=$?
  check "newer library: '$cmd' exits 2, file unchanged" "[ $rc -eq 2 ] && grep -q 'made by a newer motionsketch' $tmp/err && cmp -s $tmp/newer.sqlite $tmp/newer.orig"
done
python3 -c "import sqlite3,sys; c=sqlite3.connect(sys.argv[1]); c.execute('alter table clips drop column labels'); c.commit()" "$tmp/newer.orig"
python3 -c "import sqlite3,sys; c=sqlite3.connect(sys.argv[1]); c.execute('pragma user_version=2'); c.commit()" "$tmp/newer.orig"
$exe library import "$tmp/good.bvh" --db "$tmp/newer.orig" >/dev/null 2>"$tmp/err"; rc=$?
check "a clips table lacking a column: import exits 2 naming it" "[ $rc -eq 2 ] && grep -q \"lacks column 'labels'\" $tmp/err"
deep=$(python3 -c "print('{\"format\": \"motionsketch.sketch\", \"version\": 1, \"x\": ' + '['*100000 + ']'*100000 + '}')")
printf '%s' "$deep" > "$tmp/deep.msketch.json"
for cmd in "retrieve" "refine --out $tmp/deep.bvh"; do
  $exe $cmd "$tmp/deep.msketch.json" --db "$tmp/newer.sqlite" >/dev/null 2>"$tmp/err"; rc=$?
  check "$cmd: a sketch nested 100,000 deep exits 2 naming the file" "[ $rc -eq 2 ] && grep -q 'deep.msketch.json.*deeper than 64' $tmp/err"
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
kxs=$($exe keys extract $bow --db "$tmp/lib.sqlite" --tangents captured-sides --json)
keys=$(printf '%s' "$kxs" | python3 -c 'import json,sys; print(",".join(map(str, json.load(sys.stdin)["keys"])))')
kbs=$($exe keys build "$data/$bow.bvh" --keys "$keys" --tangents captured-sides --out "$tmp/bow_keys.bvh" --json)
expect "keys extract/build with the first version's tangents: within the tolerance" "$kbs" 'j["max_error_cm"] <= 2' True
$exe keys extract $bow --db "$tmp/lib.sqlite" --tangents linear >/dev/null 2>"$tmp/err"
rc=$?
check "keys extract with unknown tangents exits 2 naming --tangents" "[ $rc -eq 2 ] && grep -q -- --tangents $tmp/err"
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

# A folder holding a different file of a library clip's name: refused, then --replace.
mkdir -p "$tmp/other"
cp "$data/dataset-1_walk_normal_001.bvh" "$tmp/other/dataset-1_bow_active_001.bvh"
cp "$tmp/lib.sqlite" "$tmp/lib2.sqlite"
$exe library import "$tmp/other" --db "$tmp/lib2.sqlite" --json >"$tmp/clash" 2>"$tmp/err"; rc=$?
expect "a clashing clip name is refused, nothing replaced" "$(cat $tmp/clash)" 'j["imported"], j["name_clashes"], j["failed"][0]["name_clash"]' '0 1 True'
check "  ... with exit 2 and a message" "[ $rc -eq 2 ] && grep -q 'already in the library' $tmp/err"
info=$($exe library info --db "$tmp/lib2.sqlite" --json)
expect "  ... the library keeps its 31914 frames" "$info" 'j["frames"]' 31914
rep=$($exe library import "$tmp/other" --db "$tmp/lib2.sqlite" --replace --json 2>/dev/null)
expect "--replace replaces it" "$rep" 'j["imported"], j["replaced"]' '1 1'
# A read-only library can be listed (as an unprivileged user when run as root) and is not changed.
cp "$tmp/lib.sqlite" "$tmp/ro.sqlite"; chmod 444 "$tmp/ro.sqlite"; cp "$tmp/ro.sqlite" "$tmp/ro.orig"
chmod 755 "$tmp"
asuser=""
[ "$(id -u)" = 0 ] && command -v setpriv >/dev/null && asuser="setpriv --reuid=65534 --regid=65534 --clear-groups"
ro=$($asuser $exe library info --db "$tmp/ro.sqlite" --json 2>"$tmp/err")
expect "a read-only library is listed" "$ro" 'j["clips"]' 174
check "  ... and left unchanged" "cmp -s $tmp/ro.sqlite $tmp/ro.orig"
# Exports: the source clip's own hierarchy; devices refused; symlinks written through.
sketch="$testdata/../ui/data/wave.msketch.json"
seg="--clip dataset-1_bow_normal_001 --start 10 --end 60"
$exe refine "$sketch" --db "$tmp/lib.sqlite" $seg --out "$tmp/own.bvh" --json >/dev/null 2>"$tmp/err"
check "refine --out keeps the source clip's End Sites (10 cm head)" "grep -A2 'End Site' $tmp/own.bvh | grep -q 'OFFSET 10 0 0'"
hips=$(awk '/JOINT Hips/{getline; getline; print; exit}' "$data/dataset-1_bow_normal_001.bvh" | tr -s ' \t' ' ')
check "  ... and its own Hips OFFSET ($hips)" "awk '/JOINT Hips/{getline; getline; print; exit}' $tmp/own.bvh | tr -s ' \t' ' ' | grep -qF \"$hips\""
$exe refine "$sketch" --db "$tmp/lib.sqlite" $seg --bvh-layout common --out "$tmp/common.bvh" >/dev/null 2>&1
check "--bvh-layout common: 6 channels on the root (joint_Root folded into Hips), 3 on the 20 others" "[ \$(grep -c 'CHANNELS 6' $tmp/common.bvh) -eq 1 ] && [ \$(grep -c 'CHANNELS 3' $tmp/common.bvh) -eq 20 ] && grep -q 'ROOT Hips' $tmp/common.bvh"
$exe refine "$sketch" --db "$tmp/lib.sqlite" $seg --out /dev/full >/dev/null 2>"$tmp/err"; rc=$?
check "refine --out /dev/full is refused and the device stays" "[ $rc -eq 2 ] && [ -c /dev/full ] && grep -q 'not a regular file' $tmp/err"
mkfifo "$tmp/fifo.bvh"
$exe refine "$sketch" --db "$tmp/lib.sqlite" $seg --out "$tmp/fifo.bvh" >/dev/null 2>&1; rc=$?
check "refine --out FIFO is refused and the FIFO stays" "[ $rc -eq 2 ] && [ -p $tmp/fifo.bvh ]"
echo old > "$tmp/target.bvh"; ln -s target.bvh "$tmp/link.bvh"
$exe refine "$sketch" --db "$tmp/lib.sqlite" $seg --out "$tmp/link.bvh" >/dev/null 2>&1
check "refine --out a symlink writes its target and keeps the link" "[ -L $tmp/link.bvh ] && grep -q HIERARCHY $tmp/target.bvh"
# The motion's duration (--duration on retrieve and refine, "duration" in the sketch; docs/retrieval.md).
$exe retrieve "$sketch" --db "$tmp/lib.sqlite" --duration 0 >/dev/null 2>"$tmp/err"; rc=$?
check "retrieve --duration 0 exits 2 naming --duration" "[ $rc -eq 2 ] && grep -q -- '--duration' $tmp/err"
spans() {  # the results' durations in seconds (30 fps library), one line
  python3 -c 'import json,sys; print(" ".join("%.2f" % ((r["end_frame"] - r["start_frame"]) / 30) for r in json.load(sys.stdin)["results"]))'
}
within() {  # within LO HI "durations": every one in [LO, HI] and at least one
  python3 -c 'import sys; lo, hi, v = float(sys.argv[1]), float(sys.argv[2]), [float(x) for x in sys.argv[3].split()]; sys.exit(0 if v and all(lo - 0.04 <= x <= hi + 0.04 for x in v) else 1)' "$@"
}
d1=$($exe retrieve "$sketch" --db "$tmp/lib.sqlite" --duration 1.0 --json 2>/dev/null | spans)
check "retrieve --duration 1.0: every result lasts 0.5-2 s ($d1)" "within 0.5 2 '$d1'"
python3 -c 'import json,sys; d=json.load(open(sys.argv[1])); d["duration"]=1.0; json.dump(d, open(sys.argv[2], "w"))' "$sketch" "$tmp/timed.msketch.json"
d2=$($exe retrieve "$tmp/timed.msketch.json" --db "$tmp/lib.sqlite" --json 2>/dev/null | spans)
check "a sketch's \"duration\": 1.0 is searched for ($d2)" "within 0.5 2 '$d2'"
d3=$($exe retrieve "$tmp/timed.msketch.json" --db "$tmp/lib.sqlite" --duration 4 --json 2>/dev/null | spans)
check "  ... and --duration 4 overrides it ($d3)" "within 2 8 '$d3'"
$exe retrieve "$sketch" --db "$tmp/lib.sqlite" --duration 30 >/dev/null 2>"$tmp/err"; rc=$?
check "retrieve --duration 30 (beyond the 10 s searched) exits 2 naming duration" "[ $rc -eq 2 ] && grep -q 'duration: 30 s is longer than any segment searched' $tmp/err"
python3 -c 'import json,sys; d=json.load(open(sys.argv[1])); d["duration"]="fast"; json.dump(d, open(sys.argv[2], "w"))' "$sketch" "$tmp/badtime.msketch.json"
$exe retrieve "$tmp/badtime.msketch.json" --db "$tmp/lib.sqlite" >/dev/null 2>"$tmp/err"; rc=$?
check "a bad \"duration\" exits 2 naming the field" "[ $rc -eq 2 ] && grep -q 'badtime.msketch.json.*duration.*seconds' $tmp/err"
rt=$($exe refine "$sketch" --db "$tmp/lib.sqlite" $seg --duration 2.0 --out "$tmp/slow.bvh" --json 2>/dev/null)
expect "refine --duration 2.0 retimes the 1.67 s segment to 2 s" "$rt" 'j["duration"]["retimed"], round(j["duration"]["seconds"], 2)' 'True 2.0'
check "  ... 61 frames written" "grep -q 'Frames: 61' $tmp/slow.bvh"
rt=$($exe refine "$sketch" --db "$tmp/lib.sqlite" $seg --duration 5 --out "$tmp/kept.bvh" --json 2>"$tmp/err")
expect "refine --duration 5 (3x) keeps the segment's timing and says so" "$rt" 'j["duration"]["retimed"], round(j["duration"]["seconds"], 2)' 'False 1.67'
check "  ... on stderr, 51 frames written" "grep -q 'kept at 1.67 s' $tmp/err && grep -q 'Frames: 51' $tmp/kept.bvh"
exit $fail
