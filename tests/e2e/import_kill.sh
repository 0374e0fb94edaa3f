#!/usr/bin/env bash
# kill -9 at random moments during `library import` of the Bandai Namco
# folder: after each kill the library passes PRAGMA integrity_check and
# foreign_key_check and keeps every clip it had; a final import completes
# it to exactly 174 clips and 31,914 frames.
# Usage: import_kill.sh MOTIONSKETCH SHARED_DIR [KILLS]
set -uo pipefail
exe=$1 shared=$2 kills=${3:-6}
data="$shared/data/bandai-namco-1/data"
if [ ! -d "$data" ]; then echo "skipping: no shared data at $data"; exit 77; fi
tmp=$(mktemp -d)
full="$tmp/full"
trap 'mountpoint -q "$full" 2>/dev/null && umount "$full"; rm -rf "$tmp"' EXIT
db="$tmp/lib.sqlite"
fail=0
check() { if eval "$2"; then echo "ok: $1"; else echo "FAIL: $1"; fail=1; fi; }
dbcheck() {  # prints "integrity fk_violations clips"
  python3 - "$1" <<'PY'
import sqlite3, sys
c = sqlite3.connect(sys.argv[1])
ok = c.execute("pragma integrity_check").fetchone()[0]
fk = len(c.execute("pragma foreign_key_check").fetchall())
try:
    n = c.execute("select count(*) from clips").fetchone()[0]
except sqlite3.Error:
    n = 0
print(ok, fk, n)
PY
}
# Time of one whole import, to spread the kills over it.
start=$(date +%s%N)
$exe library import "$data" --db "$tmp/timing.sqlite" --threads 2 >/dev/null 2>&1
full_ms=$(( ($(date +%s%N) - start) / 1000000 ))
echo "a whole import takes ${full_ms} ms"
prev=0
for i in $(seq 1 "$kills"); do
  # A moment within the first 90% of what the import still has to do.
  delay_ms=$(( (RANDOM * 32768 + RANDOM) % (full_ms * 9 / 10 + 1) ))
  $exe library import "$data" --db "$db" --threads 2 >/dev/null 2>&1 &
  pid=$!
  sleep "$(printf '%d.%03d' $((delay_ms / 1000)) $((delay_ms % 1000)))"
  kill -9 $pid 2>/dev/null
  wait $pid 2>/dev/null
  if [ -e "$db" ]; then
    read -r ok fk n < <(dbcheck "$db")
  else
    ok=ok fk=0 n=0
  fi
  check "kill $i after ${delay_ms} ms: integrity $ok, $fk foreign-key errors, $n clips kept (had $prev)" \
    "[ '$ok' = ok ] && [ $fk -eq 0 ] && [ $n -ge $prev ]"
  prev=$n
done
out=$($exe library import "$data" --db "$db" --json 2>/dev/null)
got=$(printf '%s' "$out" | python3 -c 'import json,sys; j=json.load(sys.stdin); print(j["imported"] + j["skipped"], len(j["failed"]))')
check "the final import finishes the job ($got = 174 clips seen, 0 failed)" "[ '$got' = '174 0' ]"
info=$($exe library info --db "$db" --json)
got=$(printf '%s' "$info" | python3 -c 'import json,sys; j=json.load(sys.stdin); print(j["clips"], j["frames"])')
check "library: exactly 174 clips and 31914 frames ($got)" "[ '$got' = '174 31914' ]"
read -r ok fk n < <(dbcheck "$db")
check "final integrity $ok, $fk foreign-key errors" "[ '$ok' = ok ] && [ $fk -eq 0 ]"

# A full disk (a 3 MB tmpfs, where root may mount one): the counts are honest
# (every clip reported imported is in the library), no foreign-key errors.
mkdir -p "$full"
if mount -t tmpfs -o size=3m tmpfs "$full" 2>/dev/null; then
  out=$($exe library import "$data" --db "$full/lib.sqlite" --no-histograms --json 2>"$tmp/full.err")
  read -r imported failed fkerr < <(printf '%s' "$out" | python3 -c 'import json,sys; j=json.load(sys.stdin); print(j["imported"], len(j["failed"]), sum("FOREIGN KEY" in f["error"] for f in j["failed"]))')
  read -r ok fk n < <(dbcheck "$full/lib.sqlite")
  check "full disk: $imported reported imported = $n clips in the library, $failed failed, $fkerr foreign-key errors" \
    "[ $imported -eq $n ] && [ $failed -gt 0 ] && [ $fkerr -eq 0 ] && [ '$ok' = ok ] && [ $fk -eq 0 ]"
  for k in 1 2 3 4 5 6; do umount "$full" 2>/dev/null && break; sleep 0.5; done
else
  echo "skipping the full-disk part: cannot mount a tmpfs here"
fi
exit $fail
